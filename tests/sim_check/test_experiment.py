"""gtd-sim-check: both methods share scene and budget, CLI outputs, resume, Table 2 arithmetic."""

import csv

import numpy as np
import pytest

import sim_check.baseline as baseline
import sim_check.planner as planner

# torchvision (and triton with it) must load before any Mesa EGL context exists, or it crashes:
# importing it here, at collection, keeps it ahead of the rendering tests
from models import build_model, save_checkpoint
from sim_check.experiment import FIELDS, TrialSpec, main, run_trial, summarise, table2_markdown


def test_baseline_and_ours_share_the_scene_and_the_attempt_budget(monkeypatch):
    calls = []
    real = planner.search

    def spy(scene, candidates, **kw):
        calls.append(
            (kw["method"], id(scene), scene.state_key(), kw["max_attempts"], kw.get("config"))
        )
        return real(scene, candidates, **kw)

    monkeypatch.setattr(planner, "search", spy)
    monkeypatch.setattr(baseline, "search", spy)
    spec = TrialSpec("gripper", "tomato_soup_can", 0, 3, True, None, 2, None, 320, 240)
    rows = run_trial(spec)
    assert [c[0] for c in calls] == ["prior", "baseline"]
    assert calls[0][1:] == calls[1][1:]
    assert calls[0][3] == 2
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    for r in rows:
        assert set(r) == set(FIELDS)
        assert 1 <= int(r["attempts"]) <= 2 and r["success"] in (0, 1)
    assert rows[0]["grasp_type"] == "large_wrap"  # the can's mantle dominates the oracle ROI


def test_cli_writes_results_resumes_and_refuses_another_experiment(tmp_path, capsys):
    out = tmp_path / "run"
    args = ["--hand", "gripper", "--objects", "tomato_soup_can", "--trials", "1", "--max-attempts", "2",
            "--oracle-prior", "--out", str(out), "--width", "320", "--height", "240"]  # fmt: skip
    assert main(args) == 0
    with (out / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    assert (out / "table2.md").read_text().count("tomato_soup_can") == 1
    assert (out / "timing.json").is_file() and (out / "config.json").is_file()
    assert len(list((out / "snapshots").glob("*.png"))) == 1
    capsys.readouterr()
    assert main(args) == 0  # resumed: nothing left to run
    assert "0 trials run" in capsys.readouterr().out
    assert main([*args[:1], "barrett", *args[2:]]) == 2
    assert "another experiment" in capsys.readouterr().err
    assert main(["--objects", "teapot", "--oracle-prior", "--out", str(tmp_path / "x")]) == 2
    assert "unknown objects" in capsys.readouterr().err


def test_summary_and_table_follow_the_rows():
    rows = [
        {
            "method": "prior",
            "object": "apple",
            "trial": 0,
            "success": 1,
            "attempts": 2,
            "seconds": 1.0,
        },
        {
            "method": "prior",
            "object": "apple",
            "trial": 1,
            "success": 0,
            "attempts": 40,
            "seconds": 3.0,
        },
        {
            "method": "baseline",
            "object": "apple",
            "trial": 0,
            "success": 1,
            "attempts": 10,
            "seconds": 2.0,
        },
        {
            "method": "baseline",
            "object": "apple",
            "trial": 1,
            "success": 1,
            "attempts": 20,
            "seconds": 4.0,
        },
    ]
    s = summarise(rows, ["apple"])
    assert s["prior"]["apple"]["success"] == 0.5
    assert s["prior"]["apple"]["attempts"] == 2.0 and s["prior"]["apple"]["attempts_all"] == 21.0
    assert s["baseline"]["mean"]["attempts"] == 15.0 and s["baseline"]["mean"]["seconds"] == 3.0
    table = table2_markdown(s, hand="shadow", prior="oracle")
    assert "| apple | 2 | 50.0 % | 100.0 % | 2.0 | 15.0 | 2.0 | 3.0 |" in table
    assert np.isnan(summarise(rows[1:2], ["apple"])["prior"]["apple"]["attempts"])
    with pytest.raises(KeyError):
        summarise([{"object": "apple"}], ["apple"])


def test_a_checkpoint_gives_the_prior_through_sim_check_analyze(tmp_path):
    model = build_model("lraspp_mobilenet_v3", num_classes=6)
    path = tmp_path / "tiny.pt"
    save_checkpoint(
        path, model=model, model_name="lraspp_mobilenet_v3", model_kwargs={"num_classes": 6}
    )
    spec = TrialSpec("gripper", "apple", 0, 0, False, str(path), 1, None, 160, 120)
    rows = run_trial(spec)
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    assert all(int(r["attempts"]) == 1 for r in rows)
    assert rows[0]["vision_seconds"] > 0
