"""gtd-train: the loop, checkpoints, exact resume, DDP on CPU, and config errors."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

from gtd.config import ConfigError, load_config
from gtd.dataset import list_ids, random_split, read_split, write_splits
from train.config import NAMED_CONFIGS, TrainConfig
from train.train import (
    TrainingError,
    build_optimizer,
    lr_factor,
    main,
    multilabel_loss,
    prediction_grid,
    run,
    train_one_epoch,
)

TINY = [
    "model.name=lraspp_mobilenet_v3",
    "model.weights=null",  # the default recipe starts from ImageNet MobileNetV2 weights
    "data.size=[48,64]",
    "data.workers=0",
    "data.jitter=0",
    "batch_size=2",
    "optim.name=adamw",
    "optim.lr=0.003",
    "schedule.name=constant",
    "log_images=2",
]


@pytest.fixture(scope="module")
def tiny_root(tmp_path_factory: pytest.TempPathFactory, tiny_datasets: Any) -> Path:
    root = tiny_datasets.labelled(tmp_path_factory.mktemp("data") / "tiny", n=8)
    ids = list_ids(root)  # 4 train, 2 val, 2 test
    write_splits(root, random_split(ids, test_fraction=0.25, val_fraction=0.25, seed=0))
    return root


def _meter_on(root: Path, split: str, model: torch.nn.Module) -> dict:
    from eval.metrics import MultiLabelMeter
    from gtd.data import GTDSegmentation
    from gtd.transforms import eval_transforms

    model.eval()
    meter = MultiLabelMeter(6, thresholds=0.5)
    data = GTDSegmentation(root, split=split, transforms=eval_transforms((48, 64)))
    for item in (data[i] for i in range(len(data))):
        with torch.no_grad():
            probs = torch.sigmoid(model(item["image"][None]))
        meter.update(probs, item["masks"][None] > 0.5, item["ignore"][None])
    return meter.compute()


def _cfg(root: Path, out: Path, *extra: str) -> TrainConfig:
    return load_config(
        TrainConfig, None, overrides=[*TINY, f"data.root={root}", f"out={out}", *extra]
    )


def test_two_epochs_lower_the_loss_and_write_checkpoints(tiny_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "run"
    result = run(_cfg(tiny_root, out, "epochs=2"), config_name="test")
    losses = [h["loss"] for h in result["history"]]
    assert len(losses) == 2 and losses[1] < losses[0]
    for name in ("last.pt", "best.pt", "state.pt", "config.yaml", "metrics.json", "history.json"):
        assert (out / name).is_file(), name
    ckpt = torch.load(out / "best.pt", weights_only=True)
    assert ckpt["model_name"] == "lraspp_mobilenet_v3"
    saved = load_config(TrainConfig, out / "config.yaml")
    assert saved.data.root == str(tiny_root) and saved.epochs == 2
    metrics = json.loads((out / "metrics.json").read_text())
    assert set(metrics["per_class"]) == {
        "large_wrap",
        "small_wrap",
        "power",
        "pinch",
        "precision",
        "tripod",
    }
    assert list((out / "tb").iterdir())


def test_best_is_selected_on_val_and_reported_on_test(tiny_root: Path, tmp_path: Path) -> None:
    """best.pt is the epoch with the best val IoU; test_metrics.json is best.pt on test, once."""
    from models import load_checkpoint

    out = tmp_path / "run"
    result = run(_cfg(tiny_root, out, "epochs=3"), config_name="test")
    val = json.loads((out / "metrics.json").read_text())
    assert val["split"] == "val" and val["run"]["split"] == "val"
    assert val["num_images"] == len(read_split(tiny_root, "val"))
    best_epoch = max(result["history"], key=lambda h: h["mean_iou"])["epoch"]
    assert val["run"]["epoch"] == best_epoch
    model, ckpt = load_checkpoint(out / "best.pt")
    assert ckpt["metrics"]["epoch"] == best_epoch
    assert _meter_on(tiny_root, "val", model)["mean_iou"] == pytest.approx(val["mean_iou"])
    test = json.loads((out / "test_metrics.json").read_text())
    assert test["split"] == "test" and test["run"]["selected_on"] == "val"
    assert test["num_images"] == len(read_split(tiny_root, "test"))
    assert test["run"]["epoch"] == best_epoch
    assert _meter_on(tiny_root, "test", model)["mean_iou"] == pytest.approx(test["mean_iou"])
    assert result["test"]["mean_iou"] == pytest.approx(test["mean_iou"])


def test_a_dataset_without_val_is_refused_with_how_to_add_it(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    old = tmp_path / "old"
    shutil.copytree(tiny_root, old)
    (old / "splits" / "val.txt").unlink()  # as written before val existed
    assert main(["--data", str(old), "--out", str(tmp_path / "r"), *TINY]) == 2
    err = capsys.readouterr().err
    assert "only train/test" in err and f"gtd-data split {old}" in err
    assert (
        main(["--data", str(old), "--out", str(tmp_path / "r"), *TINY, "data.val_split=test"]) == 2
    )
    assert "also the train or test split" in capsys.readouterr().err


@pytest.mark.slow
def test_resume_matches_an_uninterrupted_run(tiny_root: Path, tmp_path: Path) -> None:
    full = tmp_path / "full"
    run(
        _cfg(tiny_root, full, "epochs=2", "deterministic=true", "data.jitter=0.3"),
        config_name="test",
    )
    part = tmp_path / "part"
    run(
        _cfg(tiny_root, part, "epochs=1", "deterministic=true", "data.jitter=0.3"),
        config_name="test",
    )
    assert main(["--resume", str(part), "epochs=2"]) == 0
    a = torch.load(full / "last.pt", weights_only=True)["state_dict"]
    b = torch.load(part / "last.pt", weights_only=True)["state_dict"]
    assert a.keys() == b.keys()
    for k in a:
        assert torch.equal(a[k], b[k]), k


@pytest.mark.slow
def test_ddp_two_processes_on_cpu(tiny_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "ddp"
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OMP_WAIT_POLICY": "PASSIVE"}
    cmd = [
        sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node=2",
        "-m", "train.train", "--data", str(tiny_root), "--out", str(out), "--device", "cpu",
        *TINY, "epochs=1",
    ]  # fmt: skip
    proc = subprocess.run(
        cmd, env=env, capture_output=True, text=True, timeout=300, cwd=Path(__file__).parents[2]
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.count("epoch 0: loss") == 1  # only rank 0 reports and writes
    # rank 0's reduced metrics are those of one process evaluating the whole split
    from models import load_checkpoint

    model, ckpt = load_checkpoint(out / "last.pt")
    expected = _meter_on(tiny_root, "val", model)["mean_iou"]
    assert ckpt["metrics"]["mean_iou"] == pytest.approx(expected, abs=1e-6)
    test = json.loads((out / "test_metrics.json").read_text())  # every rank took its stride
    assert test["mean_iou"] == pytest.approx(_meter_on(tiny_root, "test", model)["mean_iou"])


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["optim.lrr=0.1"], "unknown key 'optim.lrr'"),
        (["optim.backbone_lr=2"], "optim.backbone_lr must be in [0, 1]"),
        (["epochs=two"], "epochs must be int"),
        (["--data", "/nonexistent/gtd", "data.synth_n=0"], "/nonexistent/gtd"),
        (["--model", "resnet9000"], "resnet9000"),
        (["--config", "nope"], "nope"),
    ],
)
def test_bad_configs_fail_before_any_work(
    args: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "never"
    assert main([*args, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_a_checkpoint_for_a_run_folder_is_named(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    run.mkdir()
    (run / "best.pt").write_bytes(b"")
    assert main(["--resume", str(run / "best.pt")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {run / 'best.pt'}: is a file; --resume takes the run folder")
    out = tmp_path / "never"
    assert main(["--data", str(tiny_root), "--out", str(out), "--weights", str(run)]) == 2
    err = capsys.readouterr().err
    assert (
        f"model.init: is a folder, not a checkpoint; it is a gtd-train run folder: pass {run}"
        in err
    )
    assert not out.exists()


def test_config_file_errors_name_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("optim:\n  lr: fast\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*optim\.lr"):
        load_config(TrainConfig, bad)


def test_shipped_configs_load() -> None:
    paper = load_config(TrainConfig, "paper", named=NAMED_CONFIGS)
    assert (paper.optim.name, paper.optim.lr, paper.optim.momentum, paper.schedule.name) == (
        "sgd",
        1e-5,
        0.9,
        "step",
    )
    quick = load_config(TrainConfig, "quickstart", named=NAMED_CONFIGS)
    assert quick.data.root == "data/synth" and quick.model.weights == "imagenet"
    assert (quick.data.val_split, quick.data.test_split) == ("val", "test")
    scratch = load_config(TrainConfig, "scratch", named=NAMED_CONFIGS)
    assert scratch.model.weights is None  # learns from scratch
    sim = load_config(TrainConfig, "sim", named=NAMED_CONFIGS)
    assert sim.data.synth_scene["layout"] == "experiment" and sim.data.crop == (120, 160)
    # the train objects of the object-level split only: never a tune, test or ycb6 object
    from gtd.object_files import load_set
    from gtd.synth import scene_config

    objects = scene_config((240, 320), sim.data.synth_scene).objects
    assert objects == tuple(o.name for o in load_set("train"))
    held_out = {o.name for name in ("tune", "test", "ycb6") for o in load_set(name)}
    assert not set(objects) & held_out
    finetune = load_config(TrainConfig, "finetune", named=NAMED_CONFIGS)
    assert (finetune.model.name, finetune.model.weights) == ("lraspp_mobilenet_v2", "imagenet")


def test_existing_run_is_not_overwritten(
    tiny_root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    run(_cfg(tiny_root, out, "epochs=1"), config_name="test")
    assert main(["--data", str(tiny_root), "--out", str(out), *TINY]) == 2
    assert "--resume" in capsys.readouterr().err


def test_non_finite_loss_stops_with_a_message(tiny_root: Path) -> None:
    class NaNModel(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.w = torch.nn.Parameter(torch.zeros(()))

        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return torch.full((x.shape[0], 6, *x.shape[2:]), float("nan")) * self.w

    from torch.utils.data import DataLoader

    from gtd.data import GTDSegmentation
    from gtd.transforms import eval_transforms

    model = NaNModel()
    opt = torch.optim.SGD(model.parameters(), lr=0.1)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: 1.0)
    loader = DataLoader(
        GTDSegmentation(tiny_root, transforms=eval_transforms((48, 64))), batch_size=2
    )
    with pytest.raises(TrainingError, match="last good checkpoint"):
        train_one_epoch(
            model, multilabel_loss, opt, loader, sched, torch.device("cpu"), 0, show_progress=False
        )


def test_loss_ignores_ignored_pixels() -> None:
    g = torch.Generator().manual_seed(0)
    logits = torch.randn(2, 6, 8, 8, generator=g)
    masks = (torch.rand(2, 6, 8, 8, generator=g) > 0.5).float()
    ignore = torch.zeros(2, 8, 8, dtype=torch.bool)
    ignore[:, :4] = True
    changed = logits.clone()
    changed[:, :, :4] = 100.0  # wild logits where pixels are ignored
    assert torch.allclose(
        multilabel_loss(logits, masks, ignore), multilabel_loss(changed, masks, ignore)
    )
    plain = multilabel_loss(logits, masks, torch.zeros_like(ignore))
    assert torch.allclose(
        plain, torch.nn.functional.binary_cross_entropy_with_logits(logits, masks)
    )
    weighted = multilabel_loss(
        logits, masks, torch.zeros_like(ignore), pos_weight=torch.full((6,), 3.0)
    )
    assert weighted > plain


def test_the_logged_prediction_grid_takes_validation_photos_of_different_sizes() -> None:
    # validation runs at each photo's own size: rows of a mixed-size set differ in width
    g = torch.Generator().manual_seed(0)
    samples = [
        {
            "image": torch.rand(3, h, w, generator=g),
            "masks": (torch.rand(6, h, w, generator=g) > 0.5).float(),
            "probs": torch.rand(6, h, w, generator=g),
        }
        for h, w in ((6, 8), (5, 4))
    ]
    norm = {"mean": [0.0, 0.0, 0.0], "std": [1.0, 1.0, 1.0]}
    grid = prediction_grid(samples, normalization=norm, threshold=0.5)
    assert grid.shape == (11, 24, 3) and grid.dtype == np.uint8
    assert not grid[6:, 12:].any()  # the narrower row padded with black
    assert grid[6:, :12].any()


def test_backbone_lr_sets_the_backbone_apart_and_zero_freezes_it() -> None:
    from models import build_model

    def optimizer(*overrides: str, name: str = "lraspp_mobilenet_v2") -> tuple:
        cfg = load_config(
            TrainConfig, None, overrides=["optim.lr=0.01", f"model.name={name}", *overrides]
        )
        model = build_model(name, num_classes=6)
        return model, build_optimizer(cfg, model)

    model, opt = optimizer()
    assert {g["lr"] for g in opt.param_groups} == {0.01}
    assert sum(len(g["params"]) for g in opt.param_groups) == len(list(model.parameters()))

    model, opt = optimizer("optim.backbone_lr=0.1")
    backbone = {id(p) for p in model.backbone.parameters()}
    for group in opt.param_groups:
        in_backbone = {id(p) in backbone for p in group["params"]}
        assert len(in_backbone) == 1  # a group is all backbone or all head
        assert group["lr"] == pytest.approx(0.001 if in_backbone == {True} else 0.01)

    model, opt = optimizer("optim.backbone_lr=0")
    assert not any(p.requires_grad for p in model.backbone.parameters())
    assert all(p.requires_grad for p in model.classifier.parameters())
    assert not {id(p) for g in opt.param_groups for p in g["params"]} & backbone
    before = [p.detach().clone() for p in model.backbone.parameters()]
    model(torch.rand(2, 3, 48, 64)).sum().backward()
    opt.step()
    assert all(torch.equal(a, b) for a, b in zip(before, model.backbone.parameters(), strict=True))

    with pytest.raises(ConfigError, match="segnet_vgg16 has no backbone"):
        optimizer("optim.backbone_lr=0.5", name="segnet_vgg16")


def test_lr_schedules() -> None:
    cfg = load_config(
        TrainConfig,
        None,
        overrides=[
            "epochs=10",
            "schedule.name=step",
            "schedule.step_epochs=4",
            "schedule.gamma=0.5",
        ],
    )
    assert [lr_factor(s * 10, cfg=cfg, steps_per_epoch=10) for s in (0, 3, 4, 8)] == [
        1.0,
        1.0,
        0.5,
        0.25,
    ]
    cfg = load_config(
        TrainConfig, None, overrides=["epochs=10", "schedule.name=poly", "schedule.power=1.0"]
    )
    assert lr_factor(50, cfg=cfg, steps_per_epoch=10) == pytest.approx(0.5)
    cfg = load_config(
        TrainConfig, None, overrides=["epochs=10", "schedule.name=poly", "schedule.warmup_epochs=1"]
    )
    assert lr_factor(0, cfg=cfg, steps_per_epoch=10) == pytest.approx(0.01)


def test_a_mistyped_data_root_is_an_error_and_nothing_is_rendered(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import gtd.synth

    rendered: list[Path] = []
    monkeypatch.setattr(gtd.synth, "ensure_synthetic", lambda root, **kw: rendered.append(root))
    monkeypatch.chdir(tmp_path)
    typo = tmp_path / "data" / "sytnh"
    assert main(["--data", str(typo), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {typo}: data root not found") and "data/synth" in err
    assert not typo.exists() and not (tmp_path / "run").exists() and rendered == []
    typo.mkdir(parents=True)  # an empty folder is named as one
    assert main(["--data", str(typo), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {typo}: is an empty folder, not a gtd-v1 dataset")
    assert list(typo.iterdir()) == [] and rendered == []
    # the recipe's own root is rendered on first use (rendering stubbed out here)
    from train.train import _ensure_data

    cfg = load_config(TrainConfig, "quickstart", named=NAMED_CONFIGS)
    _ensure_data(cfg, is_main=True)
    assert rendered == [Path("data/synth")]


def test_the_checkpoints_metrics_are_what_gtd_eval_reports(tiny_root: Path, tmp_path: Path) -> None:
    """Training evaluates through the Predictor (training size in, label resolution out), so the
    metrics stored with best.pt equal a gtd-eval run of the checkpoint on the same split."""
    from eval.inference import evaluate_model
    from eval.metrics import MultiLabelMeter
    from models import load_predictor

    out = tmp_path / "run"
    run(_cfg(tiny_root, out, "epochs=1", "data.size=[24,32]"), config_name="test")
    ckpt = torch.load(out / "best.pt", weights_only=True)
    assert ckpt["input_size"] == [24, 32]
    predictor = load_predictor(out / "best.pt")
    assert predictor.input_size == (24, 32)
    meter = MultiLabelMeter(thresholds=0.5)
    n = evaluate_model(
        predictor, tiny_root, [meter], split="val", progress=False
    )  # selects best.pt
    result = meter.compute()
    n_val = len(read_split(tiny_root, "val"))
    assert n == n_val and result["num_pixels"] == n_val * 48 * 64  # at the labels' resolution
    assert ckpt["metrics"]["mean_iou"] == pytest.approx(float(result["mean_iou"]), abs=1e-6)
