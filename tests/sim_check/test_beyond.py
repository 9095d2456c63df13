"""Cheaper attempts that keep their outcome, attempt causes, the strict test only where
it decides something, clutter scenes, the household set and failure snapshots."""

import csv
import dataclasses
import math

import numpy as np
import pytest

# torchvision (and triton with it) must load before any Mesa EGL context exists (see
# test_experiment.py): importing models here keeps it ahead of the rendering tests
import models  # noqa: F401
from gtd.objects import HOUSEHOLD, OBJECTS, footprint_radius
from sim_check.experiment import main
from sim_check.grasp.attempt import (
    CAUSES,
    AttemptConfig,
    AttemptResult,
    Grip,
    execute,
    push_test,
    strict_test,
)
from sim_check.grasp.geometry import grasp_at, palm_frame
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene
from sim_check.grasp.search import Budget, rank_held, search
from sim_check.report import summarise, table2_markdown
from sim_check.results import EXTRA_FIELDS, FIELDS, parse_pairs, read_results
from sim_check.spec import CLUTTER_SECTOR, clutter, placement

SOUP_R = 0.033


def side_grasp(z: float = 0.05, y: float = 0.0):
    """The gripper's jaws across the soup can from +x at height z."""
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    return grasp_at("large_wrap", np.array([SOUP_R, y, z]), rot, 0.03)  # palm 3 cm off the can


def test_the_early_exit_when_on_ends_the_lift_of_a_lost_grasp():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    grasps = [side_grasp(), side_grasp(z=0.17), side_grasp(y=0.03), side_grasp(y=0.035)]
    full, fast = AttemptConfig(), AttemptConfig(early_exit=True)
    assert not full.early_exit  # off by default: it ended banana lifts that would have held
    causes = []
    for g in grasps:
        a = execute(scene, g, config=full, strict=False)
        b = execute(scene, g, config=fast, strict=False)
        assert a.success == b.success and a.cause == b.cause and b.steps <= a.steps
        assert set(b.phase_steps) == {"approach", "close", "squeeze", "lift", "hold", "push"}
        assert sum(b.phase_steps.values()) == b.steps
        causes.append(b.cause)
        if b.cause == "slipped":  # the lift stopped once the object was lost
            assert b.phase_steps["lift"] + b.phase_steps["hold"] < (
                a.phase_steps["lift"] + a.phase_steps["hold"]
            )
    assert causes[0] == "strict" and causes[1] == "no_contact"  # held (strict not run), air
    assert "slipped" in causes, causes  # a jaw on the rim or the can's edge: touched, not lifted
    assert set(causes) <= set(CAUSES)


def test_the_strict_test_from_the_kept_state_equals_pushing_right_after_the_hold():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    cfg = AttemptConfig(push_k=0.5, push_s=0.3)
    held = execute(scene, side_grasp(), config=cfg, strict=False)
    direct = push_test(scene, config=cfg)  # the scene is where the hold ended
    kept = strict_test(scene, held, config=cfg)
    assert (kept.strict, kept.moved, kept.turned) == direct[:3]  # bit for bit
    now = execute(scene, side_grasp(), config=cfg)
    later = execute(scene, side_grasp(), config=cfg, strict=False)
    assert not later.tested and later.state is not None and math.isnan(later.moved)
    later = strict_test(scene, later, config=cfg)
    assert now.tested and later.tested and now.strict == later.strict
    assert now.moved == pytest.approx(later.moved, abs=1e-9) and now.cause == later.cause
    assert later.cause == ("held" if later.strict else "strict")
    assert later.phase_steps["push"] == now.phase_steps["push"] > 0


def test_search_pushes_every_held_grasp_and_executes_one_that_passed():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    cfg = AttemptConfig(push_s=0.2)
    grasps = [side_grasp(z) for z in (0.03, 0.05, 0.07)]
    res = search(scene, iter(grasps), method="prior", budget=Budget(n_feasible=3), config=cfg)
    assert len(res.feasible) == 3 and res.first is res.tried[0]
    assert all(r.tested for r in res.feasible) and any(r is res.best for r in res.tried)
    passed = [r.strict for r in res.feasible]
    assert passed == sorted(passed, reverse=True)  # those that passed come first


def test_search_stops_at_the_first_held_grasp_that_passes_the_strict_test():
    """With a light push the first grasp passes and ends the search; without the strict test
    the search goes on to K held grasps."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    cfg = AttemptConfig(push_s=0.2, push_k=0.5)
    grasps = [side_grasp(z) for z in (0.03, 0.05, 0.07)]
    res = search(scene, iter(grasps), method="prior", budget=Budget(n_feasible=3), config=cfg)
    assert len(res.tried) == 1 and res.best is res.tried[0] and res.best.strict
    res = search(
        scene, iter(grasps), method="prior", budget=Budget(n_feasible=3), config=cfg, strict=False
    )
    assert len(res.tried) == len(res.feasible) == 3 and not any(r.tested for r in res.tried)


def test_ranking_puts_a_grasp_that_passed_the_strict_test_before_a_larger_margin():
    g = side_grasp()
    weak = AttemptResult(g, True, 0.1, 0.05, 0.01, 3, 10, strict=True, tested=True)
    firm = AttemptResult(g, True, 0.1, 0.4, 0.2, 4, 10, strict=False, tested=True)
    firmer = dataclasses.replace(firm, fc_margin=0.5)
    assert rank_held([firm, weak, firmer]) == (weak, firmer, firm)


def test_clutter_objects_stand_apart_beside_or_behind_the_target():
    for trial in range(5):
        others = clutter(3, "tuna_fish_can", trial, 4, HOUSEHOLD)
        assert len(others) == 3 and len({n for n, _, _ in others}) == 3
        (x0, y0), _ = placement(3, "tuna_fish_can", trial)
        discs = [(x0, y0, footprint_radius(OBJECTS["tuna_fish_can"]))]
        for name, (x, y), _ in others:
            assert name in HOUSEHOLD and name != "tuna_fish_can"
            r = footprint_radius(OBJECTS[name])
            assert all(math.hypot(x - a, y - b) > c + r for a, b, c in discs)
            bearing = math.atan2(y - y0, x - x0)  # the camera looks along -x: +x is its side
            assert abs(bearing) >= CLUTTER_SECTOR - 1e-9
            discs.append((x, y, r))
    assert clutter(3, "apple", 0, 1, HOUSEHOLD) == ()
    assert clutter(3, "apple", 0, 3, HOUSEHOLD) == clutter(3, "apple", 0, 3, HOUSEHOLD)


def test_a_lift_that_takes_another_object_along_fails():
    """Two small balls 4 mm apart along the jaws: the gripper closes across both and lifts the
    pair, which fails in clutter; a soup can with another 14 cm away is held alone."""
    hand, ball = get_hand("gripper"), OBJECTS["small_ball"]
    r = 0.021
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    pair = TrialScene(hand, ball, xy=(0.0, -r - 0.002), others=((ball, (0.0, r + 0.002), 0.0),))
    assert len(pair.other_bodies) == 1 and pair.others_rise() == 0.0
    both = execute(pair, grasp_at("large_wrap", np.array([r, 0.0, r]), rot, 0.03), strict=False)
    assert both.cause == "other_lifted" and not both.success and both.rise > 0.02
    can = OBJECTS["tomato_soup_can"]
    apart = TrialScene(hand, can, others=((can, (-0.1, 0.1), 0.0),))
    alone = execute(apart, side_grasp(), strict=False)
    assert alone.success and alone.cause == "strict" and apart.others_rise() < 0.005


def test_summary_counts_causes_and_reads_rows_without_the_new_columns():
    rows = [
        {
            "method": m,
            "object": "apple",
            "trial": t,
            "success": int(c in ("held", "strict")),
            "success_strict": int(c == "held"),
            "attempts": 3,
            "attempts_total": 3,
            "checks": 0,
            "seconds": 1.0,
            "first_strict": "",
            "ranked_changed": "",
            "cause": c,
            "causes": k,
            "roi_on_target": roi,
        }
        for m, t, c, k, roi in (
            ("prior", 0, "held", "held=1;slipped=2", 1),
            ("prior", 1, "slipped", "no_contact=1;slipped=2", 0),
            ("baseline", 0, "no_contact", "no_contact=3", ""),
            ("baseline", 1, "strict", "strict=1;slipped=2", ""),
        )
    ]
    s = summarise(rows, ["apple"])
    assert s["prior"]["apple"]["causes"] == {"held": 1, "slipped": 1}
    assert s["prior"]["apple"]["attempt_causes"] == {"held": 1, "no_contact": 1, "slipped": 4}
    assert s["prior"]["apple"]["roi_on_target"] == 0.5
    assert math.isnan(s["baseline"]["apple"]["roi_on_target"])
    table = table2_markdown(s, hand="gripper", prior="oracle", clutter=3)
    assert "clutter K = 3" in table and "| apple | ours | 50.0 % | held 1, slipped 1 |" in table
    assert parse_pairs("a=1;b=2") == {"a": 1, "b": 2} and parse_pairs("") == {}
    # rows of a folder written before the new columns: no causes section, nothing breaks
    old = [{k: v for k, v in r.items() if k in FIELDS} for r in rows]
    assert "Where the attempts go" not in table2_markdown(
        summarise(old, ["apple"]), hand="gripper", prior="oracle"
    )


def test_cli_clutter_on_household_objects_writes_causes_roi_and_failure_snapshots(tmp_path):
    out = tmp_path / "run"
    args = ["--hand", "gripper", "--objects", "household", "--clutter", "2", "--trials", "1"]
    args += ["--max-attempts", "1", "--n-feasible", "1", "--oracle-prior", "--out", str(out)]
    args += ["--width", "320", "--height", "240", "--snapshots", "0", "--seed", "3"]
    args += ["--failure-snapshots", "2"]
    assert main([*args[:3], "mug,tea_box", *args[4:]]) == 0
    rows = read_results(out / "results.csv")
    with (out / "results.csv").open() as f:
        assert tuple(csv.DictReader(f).fieldnames or ()) == (*FIELDS, *EXTRA_FIELDS)
    assert {r["object"] for r in rows} == {"mug", "tea_box"} and len(rows) == 4
    for r in rows:
        assert r["cause"] in (*CAUSES, "no_attempt")
        assert sum(parse_pairs(r["causes"]).values()) == int(r["attempts_total"])
        assert (r["roi_on_target"] in ("0", "1")) == (r["method"] == "prior")
    failed = {
        (r["method"], r["object"]) for r in rows if not (int(r["success"]) and r["cause"] == "held")
    }
    pngs = {p.stem for p in (out / "snapshots" / "failures").glob("*.png")}
    assert pngs == {f"{m}_gripper_{o}_00" for m, o in failed}
    table = (out / "table2.md").read_text()
    assert "clutter K = 2" in table and "Ω on target" in table
    assert '"clutter": 2' in (out / "config.json").read_text()
    assert main([*args[:3], "teapot", *args[4:]]) == 2  # unknown names still refused
    assert main([*args[:7], "0", *args[8:]]) == 2  # --clutter 0


def test_ranking_rates_contacts_only_where_they_decide_the_order():
    """A lone grasp, or the one that passed among those that failed, needs no quality; two that
    failed alike are rated (`with_quality`) and ordered by it."""
    g = side_grasp()
    grip = Grip(np.eye(3), -np.eye(3), 0.8, np.zeros(3))
    nan = float("nan")
    lone = AttemptResult(g, True, 0.1, nan, nan, 3, 10, strict=True, tested=True, grip=grip)
    assert rank_held([lone]) == (lone,)
    failed = dataclasses.replace(lone, strict=False)
    other = dataclasses.replace(failed, grip=Grip(np.eye(3), -np.eye(3), 0.8, np.zeros(3)))
    ranked = rank_held([failed, lone, other])
    assert ranked[0] is lone and all(not np.isnan(r.fc_margin) for r in ranked[1:])
