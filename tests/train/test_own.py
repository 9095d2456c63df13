"""gtd-train: the small-data recipe (steps, start evaluation, warnings), provenance and
reproduction from a run's config.yaml, and resume compatibility checks."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
import torch
import yaml

from gtd.config import load_config
from gtd.dataset import dataset_fingerprint, list_ids, random_split, write_splits
from tests.tiny_data import make_checkpoint, make_tiny_dataset
from train.config import NAMED_CONFIGS, TrainConfig
from train.train import main, plan_steps

TINY = [
    "model.name=lraspp_mobilenet_v3",
    "model.weights=null",
    "data.size=[48,64]",
    "data.workers=0",
    "data.jitter=0",
    "batch_size=2",
    "optim.name=adamw",
    "optim.lr=0.003",
    "log_images=0",
    "deterministic=true",
]
STEPS = ["steps=4", "steps_per_image=0", "eval_every=2", "epochs=1"]


@pytest.fixture(scope="module")
def tiny_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = make_tiny_dataset(tmp_path_factory.mktemp("data") / "tiny", n=8)
    write_splits(root, random_split(list_ids(root), test_fraction=0.25, val_fraction=0.25))
    return root


@pytest.fixture(scope="module")
def init_ckpt(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("init") / "start.pt"
    make_checkpoint(path, seed=3, model_kwargs={"in_channels": 3}, input_size=(48, 64))
    return path


def _train(root: Path, out: Path, *extra: str, flags: tuple[str, ...] = ()) -> int:
    return main(["--data", str(root), "--out", str(out), *flags, *TINY, *extra])


def test_plan_steps_scales_with_the_dataset() -> None:
    own = load_config(TrainConfig, "own", named=NAMED_CONFIGS)
    assert plan_steps(own, 8) == (own.steps, own.eval_every)  # the floor for tiny sets
    total, period = plan_steps(own, 100)
    assert total == 100 * own.steps_per_image and period == own.eval_every


def test_own_recipe_run_records_provenance_and_reproduces_from_its_config(
    tiny_root: Path, init_ckpt: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run_a = tmp_path / "a"
    assert (
        _train(tiny_root, run_a, *STEPS, flags=("--config", "own", "--weights", str(init_ckpt)))
        == 0
    )
    out = capsys.readouterr().out
    assert "4 steps, validated every 2" in out
    assert f"val split, start ({init_ckpt})" in out and "val split, best.pt" in out
    assert "warning: a validation period is only 2 optimiser steps" in out
    saved = yaml.safe_load((run_a / "config.yaml").read_text())
    digest = __import__("hashlib").sha256(init_ckpt.read_bytes()).hexdigest()
    assert saved["model"]["init"] == str(init_ckpt) and saved["model"]["init_sha256"] == digest
    assert saved["model"]["weights"] is None  # not the recipe's backbone init
    assert saved["data"]["fingerprint"] == dataset_fingerprint(tiny_root)
    ckpt = torch.load(run_a / "last.pt", weights_only=True)
    prov = ckpt["extra"]["provenance"]
    assert (
        prov["init_sha256"] == digest and prov["data_fingerprint"] == saved["data"]["fingerprint"]
    )
    assert ckpt["config"]["model"]["init"] == str(init_ckpt)
    start = json.loads((run_a / "start_metrics.json").read_text())
    assert start["run"]["weights"] == str(init_ckpt)
    history = json.loads((run_a / "history.json").read_text())
    assert len(history) == 2  # 4 steps validated every 2

    # the saved config alone reproduces the run: same init, same data, same weights
    run_b = tmp_path / "b"
    assert main(["--config", str(run_a / "config.yaml"), "--out", str(run_b)]) == 0
    a = torch.load(run_a / "last.pt", weights_only=True)["state_dict"]
    b = torch.load(run_b / "last.pt", weights_only=True)["state_dict"]
    for k in a:
        assert torch.equal(a[k], b[k]), k

    # a changed init file is refused by its recorded sha256
    changed = tmp_path / "changed.yaml"
    saved["model"]["init_sha256"] = "0" * 64
    changed.write_text(yaml.safe_dump(saved))
    assert main(["--config", str(changed), "--out", str(tmp_path / "c")]) == 2
    assert "not the checkpoint this run was made from" in capsys.readouterr().err


def test_epoch_recipes_warn_about_few_steps(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert _train(tiny_root, tmp_path / "r", "epochs=1") == 0
    out = capsys.readouterr().out
    assert "warning: an epoch is only 2 optimiser steps (4 train images" in out
    assert "--config own" in out


@pytest.mark.parametrize(
    "change",
    [
        "data.use_depth=true",
        "model.name=lraspp_mobilenet_v2",
        "optim.name=sgd",
        "optim.backbone_lr=0.5",
    ],
)
def test_resume_with_a_changed_config_is_a_named_error(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], change: str
) -> None:
    run = tmp_path / "r"
    assert _train(tiny_root, run, "epochs=1") == 0
    capsys.readouterr()
    assert main(["--resume", str(run), "epochs=2", change]) == 2
    err = capsys.readouterr().err
    key = change.split("=")[0]
    assert err.startswith(f"error: {run}: resumed run was made with {key}=")
    assert err.rstrip().endswith("start a new run") and "Traceback" not in err


def test_resume_refuses_a_checkpoint_as_state_and_cleans_temporary_files(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "r"
    assert _train(tiny_root, run, "epochs=1") == 0
    stale = run / ".state.pt.abcd1234.tmp"  # what a write killed mid-way leaves
    stale.write_bytes(b"x" * 1000)
    os.utime(stale, (1e9, 1e9))  # long ago, and no writer holds its lock
    (run / "state.pt").write_bytes((run / "last.pt").read_bytes())
    capsys.readouterr()
    assert main(["--resume", str(run), "epochs=2"]) == 2
    captured = capsys.readouterr()
    assert "state.pt is a model checkpoint" in captured.err and "start a new run" in captured.err
    assert not stale.exists() and "removed 1 temporary file" in captured.out


def test_a_steps_run_resumes_and_grows(tiny_root: Path, tmp_path: Path) -> None:
    run = tmp_path / "r"
    assert _train(tiny_root, run, *STEPS) == 0
    assert len(json.loads((run / "history.json").read_text())) == 2
    assert main(["--resume", str(run), "steps=6"]) == 0  # one more validation period
    history = json.loads((run / "history.json").read_text())
    assert [h["epoch"] for h in history] == [0, 1, 2]
