"""Shards run by an engine: the command line each shard gets, engine options, and gtd-synth's N
shards merged to the bytes of one process, resumed after a lost shard, with each engine."""

import importlib.util
from pathlib import Path

import pytest

from gtd.shard import ShardRunner, executor_options, run_shards, shard_argv
from gtd.synth import main

HAS_SUBMITIT = importlib.util.find_spec("submitit") is not None
HAS_RAY = importlib.util.find_spec("ray") is not None
ARGS = ["--n", "5", "--seed", "3", "--size", "64x48", "--quiet"]


def _tree(root: Path) -> dict[str, bytes]:
    subs = ("images", "depth", "masks", "labels", "splits")
    return {
        str(p.relative_to(root)): p.read_bytes()
        for sub in subs
        for p in sorted((root / sub).rglob("*"))
        if p.is_file()
    } | {"dataset.yaml": (root / "dataset.yaml").read_bytes()}


def test_a_shard_runs_the_command_line_without_the_engines_options():
    argv = ["--out", "x", "--executor", "ray", "--shards=4", "--executor-option", "num_cpus=2"]
    assert shard_argv(argv) == ["--out", "x"]
    assert shard_argv(["--executor=local", "--shards", "2", "--n", "3"]) == ["--n", "3"]
    assert executor_options(["timeout_min=60", "slurm_partition=gpu", "x=[1, 2]"]) == {
        "timeout_min": 60,
        "slurm_partition": "gpu",
        "x": [1, 2],
    }
    with pytest.raises(ValueError, match="KEY=VALUE"):
        executor_options(["timeout_min"])
    seen = []

    def fake_main(args):
        seen.append(list(args))
        return 0

    assert run_shards(ShardRunner(fake_main, ("--n", "3")), 3, folder=".") == [0, 0, 0]
    assert seen == [["--n", "3", "--shard", f"{i}/3"] for i in range(3)]
    with pytest.raises(ValueError, match="local takes no"):
        run_shards(ShardRunner(fake_main, ()), 1, folder=".", options={"num_cpus": 2})
    with pytest.raises(ValueError, match="choose from"):
        run_shards(ShardRunner(fake_main, ()), 1, executor="dask", folder=".")


def test_local_shards_merge_to_one_process_and_resume_after_a_lost_shard(tmp_path, capsys):
    one = tmp_path / "a" / "ds"  # same folder name: dataset.yaml records it
    assert main(["--out", str(one), *ARGS]) == 0
    both = tmp_path / "b" / "ds"
    # as if the run was preempted after shard 1 of 3: the rerun renders only what is missing
    assert main(["--out", str(both), *ARGS, "--shard", "1/3"]) == 0
    capsys.readouterr()
    assert main(["--out", str(both), *ARGS, "--executor", "local", "--shards", "3"]) == 0
    out = capsys.readouterr().out
    assert out.count("0 rendered, 2 already there") == 1  # shard 1 resumed with nothing to do
    assert _tree(both) == _tree(one)
    assert main(["--out", str(both), *ARGS, "--shards", "3", "--shard", "0/3"]) == 2
    assert "drop --shard" in capsys.readouterr().err


@pytest.mark.skipif(not HAS_SUBMITIT, reason="needs submitit (pip install submitit)")
@pytest.mark.slow
def test_submitit_shards_merge_to_one_process(tmp_path):
    one = tmp_path / "a" / "ds"
    assert main(["--out", str(one), *ARGS]) == 0
    both = tmp_path / "b" / "ds"
    engine = ["--executor", "submitit", "--shards", "2", "--executor-option", "cluster=local"]
    assert main(["--out", str(both), *ARGS, *engine]) == 0
    assert _tree(both) == _tree(one)
    assert list((both / "submitit").glob("*_log.out"))  # the engine's own logs, beside the data


@pytest.mark.skipif(not HAS_RAY, reason="needs ray (pip install ray)")
@pytest.mark.slow
def test_ray_shards_merge_to_one_process(tmp_path):
    one = tmp_path / "a" / "ds"
    assert main(["--out", str(one), *ARGS]) == 0
    both = tmp_path / "b" / "ds"
    assert main(["--out", str(both), *ARGS, "--executor", "ray", "--shards", "2"]) == 0
    assert _tree(both) == _tree(one)


@pytest.mark.skipif(HAS_RAY, reason="ray is installed")
def test_a_missing_engine_is_named(tmp_path, capsys):
    assert main(["--out", str(tmp_path / "ds"), *ARGS, "--executor", "ray"]) == 2
    assert "pip install ray" in capsys.readouterr().err


@pytest.mark.skipif(not HAS_SUBMITIT, reason="needs submitit (pip install submitit)")
def test_a_preempted_submitit_shard_is_requeued_as_the_same_shard():
    import pickle

    runner = ShardRunner(main, ("--n", "3"))
    again = runner.checkpoint("1/2")  # what submitit calls on preemption or timeout
    assert again.function is runner and again.args == ("1/2",)
    assert pickle.loads(pickle.dumps(runner)) == runner  # shipped by name
