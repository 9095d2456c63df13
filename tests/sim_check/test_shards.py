"""Shards: a partition of the trials, merged to the bytes of one process, and refused when their
settings differ."""

import csv
import importlib.util
import itertools
import time

import pytest

from gtd.shard import Shard
from sim_check.experiment import main
from sim_check.shards import shard_trials

SMALL = ["--width", "320", "--height", "240", "--snapshots", "0"]


def test_shards_partition_the_trials():
    objects = ["apple", "banana", "orange"]
    parts = [shard_trials(objects, 4, Shard(i, 3)) for i in range(3)]
    union = sorted(itertools.chain(*parts))
    assert union == sorted(shard_trials(objects, 4, None)) and len(union) == 12
    assert parts == [shard_trials(objects, 4, Shard(i, 3)) for i in range(3)]  # deterministic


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


TINY = [
    "--hand",
    "gripper",
    "--objects",
    "apple,banana",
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


def test_shards_of_different_settings_are_refused_at_the_run_and_at_the_merge(tmp_path, capsys):
    import json

    out = tmp_path / "run"
    assert main([*TINY, "--trials", "1", "--out", str(out), "--shard", "0/2"]) == 0
    capsys.readouterr()
    assert main([*TINY, "--trials", "2", "--out", str(out), "--shard", "1/2"]) == 2
    err = capsys.readouterr().err
    assert "shard 0/2 ran with other settings" in err and "trials" in err
    assert not (out / "shards" / "1-of-2").exists()
    assert main([*TINY, "--trials", "1", "--out", str(out), "--shard", "1/2"]) == 0
    # a shard folder that another run wrote into: the merge refuses it too
    other = out / "shards" / "1-of-2" / "config.json"
    config = json.loads(other.read_text())
    other.write_text(json.dumps({**config, "trials": 2}))
    capsys.readouterr()
    assert main(["--merge", str(out)]) == 2
    assert "ran with other settings" in capsys.readouterr().err
    other.write_text(json.dumps(config))
    assert main(["--merge", str(out)]) == 0


@pytest.mark.slow
def test_an_engine_runs_the_shards_and_merges_them_to_the_bytes_of_one_process(
    tmp_path, monkeypatch, capsys
):
    ticks = itertools.count()
    monkeypatch.setattr(time, "perf_counter", lambda: next(ticks) * 1e-3)
    args = [*TINY, "--trials", "2"]
    one, engine = tmp_path / "one", tmp_path / "engine"
    assert main([*args, "--out", str(one)]) == 0
    # shard 2 of 3 ran before a preemption; the rerun resumes it and runs the others
    assert main([*args, "--out", str(engine), "--shard", "2/3"]) == 0
    capsys.readouterr()
    assert main([*args, "--out", str(engine), "--executor", "local", "--shards", "3"]) == 0
    out = capsys.readouterr().out
    assert "0 trials run" in out and "merged 3 shards" in out
    for name in ("results.csv", "table2.md", "summary.json", "config.json"):
        assert (engine / name).read_bytes() == (one / name).read_bytes(), name
    assert main([*args, "--out", str(engine), "--shards", "3", "--merge", str(engine)]) == 2
    assert "drop --shard/--merge" in capsys.readouterr().err


@pytest.mark.skipif(
    importlib.util.find_spec("submitit") is None, reason="needs submitit (pip install submitit)"
)
@pytest.mark.slow
def test_submitit_runs_the_shards_as_jobs(tmp_path):
    one, engine = tmp_path / "one", tmp_path / "engine"
    args = [*TINY, "--trials", "1"]
    assert main([*args, "--out", str(one)]) == 0
    jobs = ["--executor", "submitit", "--shards", "2", "--executor-option", "cluster=local"]
    assert main([*args, "--out", str(engine), *jobs]) == 0
    timed = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}

    def rows(root):
        with (root / "results.csv").open() as f:
            return [{k: v for k, v in r.items() if k not in timed} for r in csv.DictReader(f)]

    assert rows(engine) == rows(one) and len(rows(one)) == 4  # wall times aside
    assert (engine / "config.json").read_bytes() == (one / "config.json").read_bytes()
