"""The shared search: stops at the first feasible grasp, goes on to K held grasps ranked, the
pre-filter, the local search neighbourhood."""

import dataclasses
import itertools
import math

import numpy as np
import pytest

from gtd.objects import OBJECTS
from sim_check.grasp.attempt import AttemptConfig, attempt_key
from sim_check.grasp.geometry import grasp_at, palm_frame
from sim_check.grasp.hands import get_hand
from sim_check.grasp.preshapes import fit_preshape
from sim_check.grasp.scene import TrialScene
from sim_check.grasp.search import Budget, TableFilter, local_search_candidates, search
from tests.sim_check.grasp.grasps import HAS_SHADOW, SOUP_R, side_grasp


def test_search_stops_at_the_first_feasible_grasp_and_counts_attempts():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    air = side_grasp("gripper", shift=(0.0, 0.12, 0.0))
    wide = side_grasp("gripper", shift=(0.0, 0.14, 0.0))
    good = side_grasp("gripper")
    cfg = AttemptConfig()
    res = search(
        scene, iter([air, wide, good, good]), method="prior", budget=Budget(40), config=cfg
    )
    assert res.success and res.attempts == 3 and len(res.tried) == 3
    assert res.best is not None and res.best.success
    # the strict test runs after the search: the plan's first-grasp time excludes it
    assert 0 < res.seconds_first < res.seconds
    res = search(scene, iter([air, wide] * 3), method="prior", budget=Budget(2), config=cfg)
    assert not res.success and res.attempts == 2 and len(res.tried) == 2
    assert np.isnan(res.seconds_first)


def test_an_attempt_already_made_is_skipped_whatever_its_grasp_type_is_called():
    """From the reset scene an attempt ends as it ended: a repeat is not made, nor counted. The
    gripper's pre-shape is one rule for every grasp type, so its power grasp at a pose is its
    large wrap there; the Barrett-like hand's power grasp is its large wrap, not its precision
    grasp."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    air = side_grasp("gripper", shift=(0.0, 0.12, 0.0))
    good = side_grasp("gripper")
    as_power = dataclasses.replace(air, grasp_type="power")
    assert attempt_key(scene, air) == attempt_key(scene, as_power) != attempt_key(scene, good)
    f = TableFilter(scene)
    res = search(scene, iter([air, as_power, air, good]), method="prior", prefilter=f)
    assert res.attempts == 2 and [r.grasp for r in res.tried] == [air, good]
    assert f.checks == 2  # a repeat is not checked either
    barrett = TrialScene(get_hand("barrett"), OBJECTS["tomato_soup_can"])
    as_precision = dataclasses.replace(air, grasp_type="precision")
    assert attempt_key(barrett, air) == attempt_key(barrett, as_power)  # wraps and power
    assert attempt_key(barrett, as_precision) != attempt_key(barrett, as_power)
    # a grasp's own open pose (`Grasp.ctrl`) is part of it: the same pose opened otherwise is
    # another attempt, the type's own pose given explicitly the same one
    own = dataclasses.replace(air, ctrl=scene.hand.preshape("power").ctrl)
    opened = dataclasses.replace(air, ctrl=scene.hand.preshape("pinch").ctrl)
    assert attempt_key(scene, own) == attempt_key(scene, air)
    if scene.hand.preshape("pinch").ctrl != scene.hand.preshape("power").ctrl:
        assert attempt_key(scene, opened) != attempt_key(scene, air)
    # an endless stream of repeats ends instead of spinning
    res = search(scene, itertools.repeat(air), method="prior", max_rejected=5)
    assert not res.success and len(res.tried) == 1


def test_search_goes_on_to_k_held_grasps_counting_every_attempt_and_executes_the_best():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    air = side_grasp("gripper", shift=(0.0, 0.12, 0.0))
    good = side_grasp("gripper")
    low = side_grasp("gripper", shift=(0.0, 0.0, -0.03))  # a grasp low on the can
    cfg = AttemptConfig()
    wide = side_grasp("gripper", shift=(0.0, 0.14, 0.0))
    res = search(
        scene,
        iter([air, low, wide, good, air]),
        method="prior",
        budget=Budget(n_feasible=2),
        config=cfg,
    )
    assert res.attempts == 2 and len(res.tried) == 4 and len(res.feasible) == 2
    assert res.first is res.tried[1]
    # ranked by (fc_margin, epsilon): the executed grasp is the better of the two
    margins = [r.fc_margin for r in res.feasible]
    assert margins == sorted(margins, reverse=True) and res.best is res.feasible[0]
    assert {id(r) for r in res.feasible} == {id(res.tried[1]), id(res.tried[3])}


def test_the_prefilter_skips_palm_into_table_poses_without_an_attempt_and_counts_its_checks():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tuna_fish_can"])
    point = np.array([0.0425, 0.0, 0.0165])
    into_table = grasp_at("precision", point, palm_frame(np.array([-1.0, 0.0, 0.0])), 0.03)
    above = grasp_at(
        "precision", np.array([0.0, 0.0, 0.033]), palm_frame(np.array([0, 0, -1.0])), 0.03
    )
    f = TableFilter(scene)
    res = search(scene, iter([into_table, into_table, above]), method="baseline", prefilter=f)
    assert len(res.tried) == 1 and res.tried[0].grasp is above
    assert (res.checks, res.rejected) == (3, 2)
    # an endless stream of rejected poses ends instead of spinning
    res = search(
        scene,
        itertools.repeat(into_table),
        method="baseline",
        prefilter=TableFilter(scene),
        max_rejected=5,
    )
    assert not res.success and res.tried == () and res.rejected == 5


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_the_shadow_precision_preshape_lifts_the_tuna_can_by_its_rim_from_above():
    """Thumb and fingers hang below the palm on either side of the 8.5 cm can, and the local
    search around the top-down pre-grasp finds a lift within a few attempts (the old fingertip
    pre-shape, fingers straight out, lifted it from none of 350 top-down poses tried)."""
    hand = get_hand("shadow")
    pre = fit_preshape(hand, "precision", None).preshape
    assert pre.top_down
    scene = TrialScene(hand, OBJECTS["tuna_fish_can"])
    top = scene.object_pos() + np.array([0.0, 0.0, 0.033])
    rot = palm_frame(np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    base = grasp_at("precision", top, rot, pre.offset, pre.shift, pre.side)
    candidates = local_search_candidates(base, top, rng=np.random.default_rng(0))
    plan = search(scene, candidates, method="prior", budget=Budget(6))
    assert plan.success, [r.cause for r in plan.tried]


def test_local_search_tries_the_pregrasp_then_nearest_neighbours_without_repeats():
    g = side_grasp("gripper")
    pivot = np.array([SOUP_R, 0.0, 0.05])
    cands = list(local_search_candidates(g, pivot, rng=np.random.default_rng(0)))
    assert np.allclose(cands[0].position, g.position) and np.allclose(cands[0].rotation, g.rotation)
    poses = {tuple(np.round(np.concatenate([c.position, c.rotation.ravel()]), 9)) for c in cands}
    assert len(poses) == len(cands) == 2 * 5**4 - 2 * 5**3  # gamma -90 = 270 degrees once
    # nearest first: the first 9 differ from the pre-grasp by one step in one coordinate
    for c in cands[1:9]:
        angle = math.acos(np.clip((np.trace(g.rotation.T @ c.rotation) - 1) / 2, -1, 1))
        moved = np.linalg.norm(c.position - g.position)
        shifted = angle == pytest.approx(0.0, abs=1e-9) and moved == pytest.approx(0.01)
        turned = angle == pytest.approx(math.radians(15)) or angle == pytest.approx(
            math.radians(45)
        )
        assert shifted or turned
    again = list(local_search_candidates(g, pivot, rng=np.random.default_rng(0)))
    assert all(np.allclose(a.position, b.position) for a, b in zip(cands, again, strict=True))
    kept = list(
        local_search_candidates(
            g, pivot, rng=np.random.default_rng(0), accept=lambda c: c.position[2] > 0.05
        )
    )
    assert kept and all(c.position[2] > 0.05 for c in kept) and len(kept) < len(cands)
