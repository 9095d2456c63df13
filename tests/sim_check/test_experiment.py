"""gtd-sim-check's command line: outputs, resume, refusals, the settings file."""

import csv
import json

import pytest

# torchvision (and triton with it) must load before any Mesa EGL context exists, or it crashes:
# importing it here, at collection, keeps it ahead of the rendering tests
import models  # noqa: F401
from sim_check import experiment
from sim_check.experiment import code_digest, main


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


TINY = [
    "--hand",
    "gripper",
    "--objects",
    "apple",
    "--trials",
    "1",
    "--max-attempts",
    "1",
    "--n-feasible",
    "1",
    "--oracle-prior",
    "--width",
    "64",
    "--height",
    "48",
    "--snapshots",
    "0",
    "--failure-snapshots",
    "0",
]


def test_settings_come_from_a_file_then_the_options_then_key_value_overrides(tmp_path, capsys):
    settings = tmp_path / "settings.yaml"
    settings.write_text("hand: barrett\ntrials: 3\nattempt:\n  lift: 0.12\n  push_k: 3\n")
    out = tmp_path / "run"
    assert main([*TINY, "--config", str(settings), "--out", str(out), "attempt.hold_s=0.2"]) == 0
    saved = (out / "config.yaml").read_text()
    assert "hand: gripper" in saved and "trials: 1" in saved  # the options win over the file
    assert "lift: 0.12" in saved and "hold_s: 0.2" in saved and "push_k: 3" in saved
    config = json.loads((out / "config.json").read_text())
    # the attempt settings that differ from the defaults identify the experiment
    assert config["attempt"] == {"lift": 0.12, "hold_s": 0.2} and config["push_k"] == 3.0
    capsys.readouterr()
    assert main([*TINY, "--out", str(out), "attempt.hold_s=0.2", "attempt.lift=0.12"]) == 2
    assert "another experiment" in capsys.readouterr().err  # push_k 2 now, not 3
    bad = tmp_path / "bad.yaml"
    bad.write_text("attempt:\n  lfit: 0.1\n")
    assert main([*TINY, "--config", str(bad), "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "lfit" in err and not (tmp_path / "x").exists()
    assert main([*TINY, "--out", str(tmp_path / "x"), "n_feasible=two"]) == 2
    assert "n_feasible" in capsys.readouterr().err


def test_bad_sizes_and_seeds_are_refused_by_name_before_anything_is_written(tmp_path, capsys):
    for flag, value in (
        ("--width", "0"),
        ("--height", "-5"),
        ("--width", "100000"),
        ("--seed", "-1"),
    ):
        out = tmp_path / f"run{value}"
        assert main([*TINY, flag, value, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("error:") and flag in err and "OpenGL" not in err
        assert not out.exists()


def test_a_broken_config_json_or_truncated_results_csv_is_a_named_error(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    cfg = out / "config.json"
    for text in ("{}", "[]", "{not json", '{"hand": "gripper"'):
        cfg.write_text(text)
        assert main([*TINY, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {cfg}:") and "Traceback" not in err, err
        assert main(["--merge", str(out)]) == 2
        assert capsys.readouterr().err.startswith(f"error: {cfg}:")
    cfg.unlink()
    assert main([*TINY, "--out", str(out)]) == 0
    results = out / "results.csv"
    whole = results.read_text()
    for cut in (len(whole) - 7, whole.index("\n") + 20):
        results.write_text(whole[:cut])
        assert main([*TINY, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {results}:") and "truncated" in err, err
    results.write_text(whole)
    assert main([*TINY, "--out", str(out)]) == 0


def test_target_given_is_recorded_and_named_in_the_table(tmp_path, capsys):
    out = tmp_path / "given"
    args = [*TINY[:3], "apple,banana", *TINY[4:], "--clutter", "2", "--target", "given"]
    assert main([*args, "--out", str(out)]) == 0
    assert json.loads((out / "config.json").read_text())["target"] == "given"
    assert "target given" in (out / "table2.md").read_text()
    assert main([*args[:-1], "saliency", "--out", str(out)]) == 2  # another experiment
    assert "target" in capsys.readouterr().err
    assert main([*TINY, "target=nobody", "--out", str(tmp_path / "x")]) == 2
    assert "choose from saliency, given, none" in capsys.readouterr().err
    assert main([*TINY, "--occlusion", "--out", str(tmp_path / "y")]) == 2
    assert "--occlusion needs --clutter 2" in capsys.readouterr().err
    assert main([*TINY, "placement=everywhere", "--out", str(tmp_path / "z")]) == 2
    assert "choose from centre, table" in capsys.readouterr().err


def test_switch_after_and_fallback_are_checked_and_recorded_so_a_run_does_not_resume_as_another(
    tmp_path, capsys
):
    assert main([*TINY, "--switch-after", "-1", "--out", str(tmp_path / "bad")]) == 2
    assert "--switch-after must be >= 0" in capsys.readouterr().err
    out = tmp_path / "paper"
    assert main([*TINY, "--switch-after", "0", "--out", str(out)]) == 0
    assert "switch_after" not in json.loads((out / "config.json").read_text())
    assert main([*TINY, "--switch-after", "2", "--out", str(out)]) == 2  # another experiment
    assert "switch_after" in capsys.readouterr().err
    assert main([*TINY, "fallback=grip", "--out", str(tmp_path / "bad2")]) == 2
    assert "choose from none, power" in capsys.readouterr().err
    assert main([*TINY, "--fallback", "none", "--out", str(out)]) == 2  # another experiment
    assert "fallback" in capsys.readouterr().err


def test_roi_mask_is_checked_and_recorded_so_a_run_does_not_resume_as_another(tmp_path, capsys):
    assert main([*TINY, "roi_mask=depth", "--out", str(tmp_path / "bad")]) == 2
    assert "choose from support, none" in capsys.readouterr().err
    out = tmp_path / "paper"
    assert main([*TINY, "--roi-mask", "none", "--out", str(out)]) == 0
    # a folder without the key (made before the mask) resumes as the paper's ROI
    assert "roi_mask" not in json.loads((out / "config.json").read_text())
    assert main([*TINY, "--out", str(out)]) == 2  # the default, "support", is another experiment
    assert "roi_mask" in capsys.readouterr().err


def test_a_folder_of_other_code_is_not_resumed_and_the_digest_follows_the_sources(
    tmp_path, capsys, monkeypatch
):
    out = tmp_path / "run"
    assert main([*TINY, "--out", str(out)]) == 0
    path = out / "config.json"
    config = json.loads(path.read_text())
    assert config["code"] == code_digest()
    path.write_text(json.dumps({**config, "code": "0" * 16}))
    capsys.readouterr()
    assert main([*TINY, "--out", str(out)]) == 2
    assert f"other code (sources {'0' * 16}, now {code_digest()})" in capsys.readouterr().err
    del config["code"]  # a folder from before the key resumes
    path.write_text(json.dumps(config))
    assert main([*TINY, "--out", str(out)]) == 0
    assert "0 trials run" in capsys.readouterr().out
    assert json.loads(path.read_text())["code"] == code_digest()
    package = tmp_path / "src" / "planner"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("LIFT = 0.1\n")
    monkeypatch.syspath_prepend(str(tmp_path / "src"))
    monkeypatch.setattr(experiment, "CODE_PACKAGES", ("planner",))
    before = code_digest.__wrapped__()
    (package / "__init__.py").write_text("LIFT = 0.12\n")
    assert code_digest.__wrapped__() != before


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
