"""gtd-sim-check: both methods share scene, budget and pre-filter, CLI outputs, resume, Table 2
arithmetic, shards merged to the one-process bytes."""

import csv
import itertools
import json
import time

import numpy as np
import pytest

import sim_check.grasp.baseline as baseline
import sim_check.grasp.planner as planner
import sim_check.vision.analysis as analysis

# torchvision (and triton with it) must load before any Mesa EGL context exists, or it crashes:
# importing it here, at collection, keeps it ahead of the rendering tests
from models import build_model, save_checkpoint
from sim_check.experiment import (
    EXTRA_FIELDS,
    FIELDS,
    TrialSpec,
    main,
    run_trial,
    seed_kind,
    shard_trials,
    summarise,
    table2_markdown,
    timing,
    wilson,
)

SMALL = ["--width", "320", "--height", "240", "--snapshots", "0"]


def test_baseline_and_ours_share_the_scene_budget_prefilter_and_ranking(monkeypatch):
    calls = []
    real = planner.search

    def spy(scene, candidates, **kw):
        f = kw["prefilter"]
        calls.append(
            (
                kw["method"],
                id(scene),
                scene.state_key(),
                kw["max_attempts"],
                kw["n_feasible"],
                kw["config"],
                type(f),
                f.clearance,
            )
        )
        return real(scene, candidates, **kw)

    monkeypatch.setattr(planner, "search", spy)
    monkeypatch.setattr(baseline, "search", spy)
    spec = TrialSpec("gripper", "tomato_soup_can", 0, 3, True, None, 2, None, 320, 240, 2)
    rows = run_trial(spec)
    assert [c[0] for c in calls] == ["prior", "baseline"]
    assert calls[0][1:] == calls[1][1:]
    assert calls[0][3:5] == (2, 2) and calls[0][6] is planner.TableFilter
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    for r in rows:
        assert set(r) == set(FIELDS) | set(EXTRA_FIELDS)
        assert 1 <= int(r["attempts"]) <= 2 and r["success"] in (0, 1)
        assert r["attempts_total"] <= 2 and r["feasible"] <= 2
        assert r["success_strict"] <= r["success"]
    assert rows[0]["grasp_type"] == "large_wrap"  # the can's mantle dominates the oracle ROI


def test_cli_writes_results_resumes_and_refuses_another_experiment(tmp_path, capsys):
    out = tmp_path / "run"
    args = [
        "--hand",
        "gripper",
        "--objects",
        "tomato_soup_can",
        "--trials",
        "1",
        "--max-attempts",
        "2",
        "--oracle-prior",
        "--out",
        str(out),
        "--seed",
        "100",
        "--width",
        "320",
        "--height",
        "240",
    ]
    assert main(args) == 0
    with (out / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    table = (out / "table2.md").read_text()
    table2, causes = table.split("Where the attempts go")
    assert table2.count("tomato_soup_can") == 1 and "seed 100 (report seed)" in table
    assert causes.count("tomato_soup_can") == 2  # one row per method
    summary = json.loads((out / "summary.json").read_text())
    assert summary["config"]["seed_kind"] == "report"
    for m in ("prior", "baseline"):
        e = summary["methods"][m]
        assert {
            "success",
            "success_ci95",
            "success_strict",
            "attempts_success",
            "attempts_all",
        } <= set(e)
        assert e["success"] == int(rows[m == "baseline"]["success"])
        assert e["success_ci95"][0] <= e["success"] <= e["success_ci95"][1]
    assert (out / "timing.json").is_file() and (out / "config.json").is_file()
    assert len(list((out / "snapshots").glob("*.png"))) == 1
    capsys.readouterr()
    assert main(args) == 0  # resumed: nothing left to run
    assert "0 trials run" in capsys.readouterr().out
    assert main([*args[:1], "barrett", *args[2:]]) == 2
    assert "another experiment" in capsys.readouterr().err
    assert main(["--objects", "teapot", "--oracle-prior", "--out", str(tmp_path / "x")]) == 2
    assert "unknown object 'teapot'" in capsys.readouterr().err
    assert main(["--out", str(tmp_path / "y")]) == 2
    assert "--oracle-prior" in capsys.readouterr().err


def _row(method, obj, trial, success, attempts, **kw):
    row = {
        "method": method,
        "object": obj,
        "trial": trial,
        "success": success,
        "attempts": attempts,
        "attempts_total": attempts,
        "checks": 0,
        "seconds": 1.0,
        "success_strict": 0,
        "first_strict": "",
        "ranked_changed": "",
    }
    return {**row, **kw}


def test_summary_and_table_follow_the_rows():
    rows = [
        _row(
            "prior",
            "apple",
            0,
            1,
            2,
            seconds=1.0,
            success_strict=1,
            first_strict=0,
            ranked_changed=1,
            attempts_total=5,
            checks=4,
        ),
        _row("prior", "apple", 1, 0, 40, seconds=3.0, attempts_total=40, checks=10),
        _row("baseline", "apple", 0, 1, 10, seconds=2.0, first_strict=0, ranked_changed=0),
        _row(
            "baseline",
            "apple",
            1,
            1,
            20,
            seconds=4.0,
            success_strict=1,
            first_strict=1,
            ranked_changed=0,
        ),
    ]
    s = summarise(rows, ["apple"])
    p, b = s["prior"]["apple"], s["baseline"]["mean"]
    assert p["success"] == 0.5 and p["success_strict"] == 0.5 and p["first_strict"] == 0.0
    assert p["attempts_success"] == 2.0 and p["attempts_all"] == 21.0
    assert p["attempts_total"] == 22.5 and p["checks"] == 7.0 and p["ranked_changed"] == 1.0
    assert b["attempts_success"] == 15.0 and b["seconds"] == 3.0 and b["ranked_changed"] == 0.0
    assert b["success"] == 1.0 and b["success_strict"] == 0.5 and b["first_strict"] == 0.5
    assert p["success_ci95"] == pytest.approx([0.0945, 0.9055], abs=1e-4)  # Wilson, 1 of 2
    assert b["success_ci95"] == pytest.approx([0.3424, 1.0], abs=1e-4)  # 2 of 2
    table = table2_markdown(s, hand="shadow", prior="oracle", seed=3, n_feasible=3)
    assert (
        "| apple | 2 | 50.0 % [9, 91] | 100.0 % [34, 100] | 50.0 % [9, 91] | 50.0 % [9, 91] "
        in table
    )
    assert "| 2.0 / 21.0 | 15.0 / 15.0 | 2.0 | 3.0 |" in table
    assert "| ours | 1 of 2 | 100.0 % | 0.0 % | 50.0 % | 22.5 | 7.0 |" in table
    assert "seed 3 (development seed)" in table and "3 held grasp(s)" in table
    assert np.isnan(summarise(rows[1:2], ["apple"])["prior"]["apple"]["attempts_success"])
    with pytest.raises(KeyError):
        summarise([{"object": "apple"}], ["apple"])


def test_timing_reports_the_median_time_to_the_first_feasible_grasp_of_the_plans_that_found_one():
    rows = [
        _row("prior", "apple", 0, 1, 2, seconds=3.0, seconds_per_attempt=0.5, seconds_first=0.4),
        _row("prior", "apple", 1, 1, 5, seconds=5.0, seconds_per_attempt=0.5, seconds_first=2.0),
        _row("prior", "apple", 2, 1, 3, seconds=4.0, seconds_per_attempt=0.5, seconds_first=0.8),
        _row("prior", "apple", 3, 0, 40, seconds=9.0, seconds_per_attempt=0.2, seconds_first=""),
        _row("baseline", "apple", 0, 0, 40, seconds=8.0, seconds_per_attempt=0.2),
    ]
    rows[3]["vision_seconds"] = 1.0
    t = timing(rows)
    assert t["prior"]["seconds_first_median"] == 0.8 and t["prior"]["seconds_first_plans"] == 3
    # over every trial, the failed one counting its whole search (vision apart): 0.4 0.8 2.0 8.0
    assert t["prior"]["seconds_unranked_median"] == pytest.approx(1.4)
    assert t["prior"]["seconds_per_plan_median"] == 4.5
    # rows written before the column existed have no time to the first grasp
    assert "seconds_first_median" not in t["baseline"]


def test_wilson_interval_and_seed_kinds():
    lo, hi = wilson(7, 10)
    assert (round(lo, 4), round(hi, 4)) == (0.3968, 0.8922)
    assert wilson(0, 10)[0] == 0.0 and wilson(10, 10)[1] == pytest.approx(1.0)
    assert [seed_kind(s) for s in (0, 9, 10, 100, 250)] == [
        "development",
        "development",
        "other",
        "report",
        "report",
    ]


def test_a_checkpoint_gives_the_prior_through_the_network(tmp_path, monkeypatch):
    model = build_model("lraspp_mobilenet_v3", num_classes=6)
    path = tmp_path / "tiny.pt"
    save_checkpoint(
        path, model=model, model_name="lraspp_mobilenet_v3", model_kwargs={"num_classes": 6}
    )
    seen = []
    real = analysis.visual_analysis

    def spy(image, probs, **kw):
        result = real(image, probs, **kw)
        seen.append((probs, kw.get("thresholds"), result[0][0]))
        return result

    monkeypatch.setattr(analysis, "visual_analysis", spy)
    spec = TrialSpec("gripper", "apple", 0, 0, False, str(path), 1, None, 160, 120)
    rows = run_trial(spec)
    ((probs, thresholds, omega),) = seen
    # the network's soft maps, not the oracle's 0/1 masks, with the checkpoint's thresholds
    assert probs.shape == (6, 120, 160) and thresholds is not None
    assert not np.isin(probs, (0.0, 1.0)).all()
    assert rows[0]["grasp_type"] == omega.grasp_type
    assert (rows[0]["point_x"], rows[0]["point_y"]) == tuple(omega.point)
    assert rows[0]["vision_seconds"] > 0


def test_shards_partition_the_trials():
    objects = ["apple", "banana", "orange"]
    parts = [shard_trials(objects, 4, (i, 3)) for i in range(3)]
    union = sorted(itertools.chain(*parts))
    assert union == sorted(shard_trials(objects, 4, None)) and len(union) == 12
    assert parts == [shard_trials(objects, 4, (i, 3)) for i in range(3)]  # deterministic


def test_two_shards_merge_to_the_bytes_of_one_process(tmp_path, monkeypatch, capsys):
    # a clock that counts its calls: the seconds columns depend only on the trial's own work
    ticks = itertools.count()
    monkeypatch.setattr(time, "perf_counter", lambda: next(ticks) * 1e-3)
    common = [
        "--hand",
        "gripper",
        "--objects",
        "apple,tomato_soup_can",
        "--trials",
        "1",
        "--max-attempts",
        "2",
        "--n-feasible",
        "2",
        "--oracle-prior",
        *SMALL,
    ]
    one, split = tmp_path / "one", tmp_path / "split"
    assert main([*common, "--out", str(one)]) == 0
    assert main([*common, "--out", str(split), "--shard", "1/2"]) == 0
    assert "--merge" in capsys.readouterr().out
    assert main(["--merge", str(split)]) == 2  # shard 0 is missing
    assert "shards [0] of 2 are missing" in capsys.readouterr().err
    assert main([*common, "--out", str(split), "--shard", "0/2"]) == 0
    assert main(["--merge", str(split)]) == 0
    for name in ("results.csv", "table2.md", "summary.json", "timing.json", "config.json"):
        assert (split / name).read_bytes() == (one / name).read_bytes(), name
    with (split / "shards" / "0-of-2" / "results.csv").open() as f:
        assert {r["object"] for r in csv.DictReader(f)} == {"apple"}
    assert main([*common, "--out", str(split), "--shard", "2/2"]) == 2
    assert "0 <= I < N" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_runs_objects_from_a_file_in_worker_processes(tmp_path):
    """`--objects FILE.yaml`: a mesh object from a file is planned on in spawned workers."""
    import trimesh

    from gtd.objects import OBJECTS

    trimesh.creation.box(extents=(0.05, 0.05, 0.09)).export(tmp_path / "block.obj")
    path = tmp_path / "mine.yaml"
    path.write_text(
        "version: 1\nobjects:\n  - name: block_e\n    mass: 0.15\n    parts:\n"
        "      - {name: body, mesh: block.obj, grasp_types: auto}\n"
    )
    out = tmp_path / "run"
    args = ["--hand", "gripper", "--objects", str(path), "--trials", "2", "--max-attempts", "2"]
    args += ["--oracle-prior", "--workers", "2", "--out", str(out), "--width", "160"]
    args += ["--height", "120"]
    try:
        assert main(args) == 0
    finally:
        OBJECTS.pop("block_e", None)
    with (out / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert {r["object"] for r in rows} == {"block_e"} and len(rows) == 4
