"""`gtd-train`: multi-label grasp-type segmentation training, written out in plain sight.

The loop follows torchvision's segmentation reference: `train_one_epoch`, `evaluate`, `main`.
One process, or `torchrun --nproc_per_node=N gtd-train ...` for DDP (NCCL on GPUs, gloo on CPUs).
A run folder holds `config.yaml` (resolved), `last.pt` and `best.pt` (model checkpoints, see
`models.save_checkpoint`), `state.pt` (optimiser, scheduler, scaler, epoch, history: what `--resume`
needs; random streams are reseeded from (seed, epoch, rank)), `metrics.json` (the best epoch's
evaluation on the val split, which selects best.pt and early stopping), `test_metrics.json` (best.pt
on the test split, once at the end), `history.json` and `tb/` (TensorBoard).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import random
import time
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.distributed as dist
import torch.nn.functional as F
from torch import Tensor, nn
from torch.utils.data import DataLoader as TorchDataLoader
from torch.utils.data import DistributedSampler, RandomSampler, Subset
from tqdm import tqdm

from eval.metrics import MultiLabelMeter
from eval.report import metrics_document
from gtd.command import command
from gtd.command import resolve_device as _resolve_device
from gtd.config import ConfigError, load_config, save_config, to_dict
from gtd.data import DataLoader, GTDSegmentation
from gtd.dataset import dataset_fingerprint
from gtd.errors import CheckFailed, GtdError
from gtd.io import DatasetError, atomic_open, atomic_write_text, remove_stale_temps
from gtd.masks import overlay_masks
from gtd.stats import dataset_stats, pos_weight
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from gtd.transforms import default_normalization, eval_transforms, train_transforms
from models import Predictor, build_model, list_models, predictor_from_model, save_checkpoint
from models.predictor import run_folder_hint
from train.config import NAMED_CONFIGS, DataConfig, TrainConfig


class TrainingError(CheckFailed, RuntimeError):
    """Training cannot go on (e.g. a non-finite loss); the message says why and what was kept."""


# --------------------------------------------------------------------------- distributed helpers


def init_distributed(*, use_cuda: bool) -> tuple[int, int, int]:
    """Start the process group when launched by torchrun; returns (rank, world_size, local_rank)."""
    if int(os.environ.get("WORLD_SIZE", "1")) <= 1:
        return 0, 1, 0
    backend = "nccl" if use_cuda else "gloo"
    dist.init_process_group(backend=backend)
    local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    if backend == "nccl":
        torch.cuda.set_device(local_rank)
    return dist.get_rank(), dist.get_world_size(), local_rank


def resolve_device(name: str, local_rank: int) -> torch.device:
    """'auto' is the local rank's GPU when CUDA is available, else the CPU (`gtd.command`'s rule)."""
    return _resolve_device(name, local_rank=local_rank)


def _all_mean(value: float, device: torch.device) -> float:
    if not (dist.is_available() and dist.is_initialized()):
        return value
    t = torch.tensor([value], dtype=torch.float64, device=device)
    dist.all_reduce(t)
    return float(t.item()) / dist.get_world_size()


# --------------------------------------------------------------------------- loss, optimiser, schedule


def multilabel_loss(
    logits: Tensor,
    masks: Tensor,
    ignore: Tensor,
    *,
    pos_weight: Tensor | None = None,
    dice_weight: float = 0.0,
) -> Tensor:
    """Per-pixel binary cross-entropy over the 6 maps, ignored pixels left out, plus optional Dice.

    Args:
        logits: (B, 6, H, W).
        masks: (B, 6, H, W) float 0/1.
        ignore: (B, H, W) bool.
        pos_weight: (6,) weight of positive pixels per class.
        dice_weight: weight of the soft Dice loss (mean over classes).
    """
    valid = (~ignore).unsqueeze(1).to(logits.dtype)  # (B, 1, H, W)
    pw = pos_weight.view(1, -1, 1, 1) if pos_weight is not None else None
    bce = F.binary_cross_entropy_with_logits(logits, masks, pos_weight=pw, reduction="none")
    loss = (bce * valid).sum() / (valid.sum() * logits.shape[1]).clamp_min(1.0)
    if dice_weight > 0:
        probs = torch.sigmoid(logits) * valid
        target = masks * valid
        inter = (probs * target).sum(dim=(0, 2, 3))
        denom = probs.sum(dim=(0, 2, 3)) + target.sum(dim=(0, 2, 3))
        loss = loss + dice_weight * (1 - (2 * inter + 1) / (denom + 1)).mean()
    return loss


def build_optimizer(cfg: TrainConfig, model: nn.Module) -> torch.optim.Optimizer:
    """SGD or AdamW over the model's parameters; no weight decay on norms and biases.

    With `optim.backbone_lr` below 1 the backbone's parameters (names under `backbone.`) learn at
    that fraction of the learning rate; at 0 they are frozen (their norm layers still track the
    new data's statistics).

    Raises:
        ConfigError: `optim.backbone_lr` is set for a network without a `backbone`.
    """
    named = [(name, p) for name, p in model.named_parameters() if p.requires_grad]
    parts: list[tuple[list[nn.Parameter], float]] = [([p for _, p in named], 1.0)]
    if cfg.optim.backbone_lr != 1:
        backbone = [p for name, p in named if name.startswith("backbone.")]
        if not backbone:
            raise ConfigError(f"optim.backbone_lr: {cfg.model.name} has no backbone to set apart")
        parts = [([p for name, p in named if not name.startswith("backbone.")], 1.0)]
        if cfg.optim.backbone_lr > 0:
            parts.append((backbone, cfg.optim.backbone_lr))
        else:
            for p in backbone:
                p.requires_grad_(False)
    groups: list[dict[str, Any]] = []
    for params, scale in parts:
        lr = cfg.optim.lr * scale
        groups += [
            {
                "params": [p for p in params if p.ndim > 1],
                "weight_decay": cfg.optim.weight_decay,
                "lr": lr,
            },
            {"params": [p for p in params if p.ndim <= 1], "weight_decay": 0.0, "lr": lr},
        ]
    if cfg.optim.name == "sgd":
        return torch.optim.SGD(
            groups, lr=cfg.optim.lr, momentum=cfg.optim.momentum, nesterov=cfg.optim.nesterov
        )
    return torch.optim.AdamW(groups, lr=cfg.optim.lr)


def lr_factor(step: int, *, cfg: TrainConfig, steps_per_epoch: int) -> float:
    """Learning-rate multiplier at optimiser step `step` (scheduled per step, as torchvision's reference)."""
    total = max(1, cfg.epochs * steps_per_epoch)
    warmup = int(cfg.schedule.warmup_epochs * steps_per_epoch)
    if step < warmup:
        return 0.01 + 0.99 * step / warmup
    s = cfg.schedule
    if s.name == "step":
        return float(s.gamma ** (step // max(1, s.step_epochs * steps_per_epoch)))
    t = min(1.0, (step - warmup) / max(1, total - warmup))
    if s.name == "poly":
        return float((1 - t) ** s.power)
    if s.name == "cosine":
        return 0.5 * (1 + math.cos(math.pi * t))
    return 1.0


# --------------------------------------------------------------------------- the loop


def train_one_epoch(
    model: nn.Module,
    criterion: Any,
    optimizer: torch.optim.Optimizer,
    data_loader: TorchDataLoader[Any],
    lr_scheduler: torch.optim.lr_scheduler.LRScheduler,
    device: torch.device,
    epoch: int,
    *,
    scaler: torch.amp.GradScaler | None = None,
    accumulate: int = 1,
    writer: Any = None,
    show_progress: bool = True,
) -> float:
    """Train one epoch; returns the mean loss over its batches (this process's).

    Raises:
        TrainingError: a non-finite loss; nothing of this epoch is saved.
    """
    model.train()
    total, count = 0.0, 0
    n_batches = len(data_loader)
    bar = tqdm(
        data_loader,
        total=n_batches,
        desc=f"epoch {epoch} train",
        disable=not show_progress,
        leave=False,
        dynamic_ncols=True,
    )
    optimizer.zero_grad(set_to_none=True)
    for i, batch in enumerate(bar):
        image = batch["image"].to(device, non_blocking=True)  # (B, C, H, W)
        masks = batch["masks"].to(device, non_blocking=True)  # (B, 6, H, W)
        ignore = batch["ignore"].to(device, non_blocking=True)  # (B, H, W)
        with torch.autocast(device.type, dtype=torch.float16, enabled=scaler is not None):
            logits = model(image)
            loss = criterion(logits.float(), masks, ignore)
        if not torch.isfinite(loss):
            raise TrainingError(
                f"loss became {loss.item()} at epoch {epoch}, batch {i}; stopped. The last good checkpoint "
                "(last.pt of the previous epoch) is kept; try a lower optim.lr"
            )
        scaled = loss / accumulate
        if scaler is not None:
            scaler.scale(scaled).backward()
        else:
            scaled.backward()
        last = i + 1 == n_batches
        if (i + 1) % accumulate == 0 or last:
            if scaler is not None:
                scaler.step(optimizer)
                scaler.update()
            else:
                optimizer.step()
            optimizer.zero_grad(set_to_none=True)
            lr_scheduler.step()
        total += loss.item()
        count += 1
        bar.set_postfix(loss=f"{loss.item():.4f}", lr=f"{optimizer.param_groups[0]['lr']:.2e}")
        if writer is not None:
            step = epoch * n_batches + i
            writer.add_scalar("train/loss", loss.item(), step)
            writer.add_scalar("train/lr", optimizer.param_groups[0]["lr"], step)
    return total / max(1, count)


@torch.inference_mode()
def evaluate(
    predictor: Predictor,
    data_loader: Iterable[list[dict[str, Any]]],
    *,
    thresholds: float | Sequence[float] = 0.5,
    show_progress: bool = True,
    keep_images: int = 0,
) -> tuple[MultiLabelMeter, list[dict[str, Tensor]]]:
    """Run the model over a split; returns the meter (reduced across ranks) and a few predictions.

    The loader yields lists of samples at their own resolution; the model runs through the
    `models.Predictor` contract at the training size (`Predictor.probs_batch`, what gtd-eval and
    every other consumer do) and is scored at the labels' resolution, so the checkpoint's metrics
    are those `gtd-eval` reports for it.
    """
    predictor.module.eval()
    device = torch.device(predictor.device)
    meter = MultiLabelMeter(NUM_CLASSES, thresholds=thresholds)
    kept: list[dict[str, Tensor]] = []
    for batch in tqdm(
        data_loader, desc="evaluate", disable=not show_progress, leave=False, dynamic_ncols=True
    ):
        # same-size runs stack into one forward pass (a dataset may mix image sizes)
        for _, run_items in itertools.groupby(batch, key=lambda it: tuple(it["image"].shape)):
            group = list(run_items)
            image = torch.stack([it["image"] for it in group]).to(device, non_blocking=True)
            masks = torch.stack([it["masks"] for it in group]).to(device)
            ignore = torch.stack([it["ignore"] for it in group]).to(device)
            probs = predictor.probs_batch(image)  # (B, 6, H, W) at label resolution
            meter.update(probs, masks > 0.5, ignore)
            for j in range(min(keep_images - len(kept), image.shape[0])):
                kept.append(
                    {
                        "image": group[j]["image"],
                        "masks": group[j]["masks"],
                        "probs": probs[j].cpu(),
                    }
                )
    meter.reduce_from_all_processes()
    return meter, kept


def _as_list(batch: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return batch


def prediction_grid(
    samples: list[dict[str, Tensor]], *, normalization: dict[str, list[float]], threshold: float
) -> np.ndarray:
    """(H', W', 3) uint8 grid: one row per sample, columns image / ground truth / prediction.

    Validation runs at each image's own size, so rows of photos of different sizes are padded
    with black on the right to the widest row.
    """
    mean = torch.tensor(normalization["mean"][:3]).view(3, 1, 1)
    std = torch.tensor(normalization["std"][:3]).view(3, 1, 1)
    rows = []
    for s in samples:
        image = (
            ((s["image"][:3] * std + mean).clamp(0, 1) * 255)
            .round()
            .byte()
            .permute(1, 2, 0)
            .numpy()
        )
        gt = overlay_masks(image, s["masks"].numpy() > 0.5)
        pred = overlay_masks(image, s["probs"].numpy() > threshold)
        rows.append(np.concatenate([image, gt, pred], axis=1))
    width = max(row.shape[1] for row in rows)
    return np.concatenate([np.pad(r, ((0, 0), (0, width - r.shape[1]), (0, 0))) for r in rows])


# --------------------------------------------------------------------------- run setup


def _load_state(path: Path) -> dict[str, Any]:
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise ConfigError(f"{path}: no training state to resume from") from None
    except Exception as e:  # torch raises UnpicklingError/RuntimeError for foreign content
        raise ConfigError(f"{path}: not a gtd-train state file ({e})") from None


def _seed_everything(seed: int) -> None:
    random.seed(seed)
    torch.manual_seed(seed)


def _check_config(cfg: TrainConfig) -> None:
    """Fail fast, before any work, on values that cannot run."""
    if cfg.model.name not in list_models():
        raise ConfigError(f"model.name {cfg.model.name!r} is not one of {', '.join(list_models())}")
    for key, value in (
        ("epochs", cfg.epochs),
        ("batch_size", cfg.batch_size),
        ("accumulate", cfg.accumulate),
    ):
        if value < 1:
            raise ConfigError(f"{key} must be >= 1, got {value}")
    if cfg.optim.lr <= 0:
        raise ConfigError(f"optim.lr must be > 0, got {cfg.optim.lr}")
    if not 0 <= cfg.optim.backbone_lr <= 1:
        raise ConfigError(f"optim.backbone_lr must be in [0, 1], got {cfg.optim.backbone_lr}")
    if cfg.data.resize not in ("stretch", "letterbox"):
        raise ConfigError(f"data.resize must be stretch or letterbox, got {cfg.data.resize!r}")
    if min(cfg.data.size) < 16:
        raise ConfigError(f"data.size must be at least 16x16, got {cfg.data.size}")
    if cfg.data.val_split in (cfg.data.train_split, cfg.data.test_split):
        raise ConfigError(
            f"data.val_split {cfg.data.val_split!r} is also the train or test split; models are "
            "selected on a split of their own (splits/val.txt; `gtd-data split ROOT` writes it)"
        )
    for key, number in (("steps", cfg.steps), ("steps_per_image", cfg.steps_per_image)):
        if not (math.isfinite(number) and number >= 0):
            raise ConfigError(f"{key} must be >= 0, got {number}")
    if cfg.eval_every < 0:
        raise ConfigError(f"eval_every must be >= 0, got {cfg.eval_every}")
    if isinstance(cfg.loss.pos_weight, list) and len(cfg.loss.pos_weight) != NUM_CLASSES:
        raise ConfigError(
            f"loss.pos_weight must list {NUM_CLASSES} numbers, got {len(cfg.loss.pos_weight)}"
        )


def uses_steps(cfg: TrainConfig) -> bool:
    """Whether `cfg` counts optimiser steps (`steps`, `steps_per_image`) rather than epochs."""
    return cfg.steps > 0 or cfg.steps_per_image > 0


def plan_steps(cfg: TrainConfig, n_train: int) -> tuple[int, int]:
    """(total optimiser steps, steps per validation period) of a steps-based config.

    The total is `steps`, raised to `steps_per_image * n_train` for larger sets; a period is
    `eval_every` steps, or one pass over the train split when that is 0.
    """
    per_pass = max(1, math.ceil(n_train / (cfg.batch_size * cfg.accumulate)))
    total = max(int(cfg.steps), math.ceil(cfg.steps_per_image * n_train), 1)
    period = min(cfg.eval_every or per_pass, total)
    return total, period


# config keys that shape the state a run resumes from: a resumed run must keep them (epochs and
# steps may grow: that extends the run, as `epochs=20` does)
RESUME_KEYS = (
    "model.name",
    "model.options",
    "data.use_depth",
    "optim.name",
    "optim.backbone_lr",  # the parameter groups the optimiser state was saved with
    "eval_every",
    "batch_size",
    "accumulate",
)


def resume_keys(cfg: TrainConfig) -> dict[str, Any]:
    """The `RESUME_KEYS` values of `cfg`, as plain data (what `state.pt` records)."""
    flat = to_dict(cfg)
    values: dict[str, Any] = {}
    for key in RESUME_KEYS:
        node: Any = flat
        for part in key.split("."):
            node = node.get(part) if isinstance(node, dict) else None
        values[key] = node
    return values


def check_resumable(state: Any, cfg: TrainConfig, run_dir: Path) -> None:
    """Refuse a `state.pt` that is not gtd-train's, or one made with another model, input,
    optimiser or step plan than `cfg`.

    Raises:
        ConfigError: "RUN: resumed run was made with ...; start a new run".
    """
    if not isinstance(state, dict) or state.get("format") != "gtd-train-state-v1":
        what = (
            "a model checkpoint"
            if isinstance(state, dict) and "state_dict" in state
            else "not gtd-train's training state"
        )
        raise ConfigError(
            run_dir,
            f"state.pt is {what}, not a resumable training state; start a new run "
            "(--weights FILE starts one from a checkpoint's weights)",
        )
    made = state.get("config")
    if not isinstance(made, dict):
        try:  # states written before they recorded their config: the run's own config.yaml
            made = resume_keys(load_config(TrainConfig, run_dir / "config.yaml"))
        except (GtdError, OSError):
            return
    now = resume_keys(cfg)
    changed = [k for k in RESUME_KEYS if k in made and made[k] != now[k]]
    if changed:
        was = ", ".join(f"{k}={made[k]!r}" for k in changed)
        asked = ", ".join(f"{k}={now[k]!r}" for k in changed)
        raise ConfigError(
            run_dir, f"resumed run was made with {was} (now {asked}); start a new run"
        )


def _sha256_file(path: Path) -> str:
    import hashlib

    digest = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def with_provenance(cfg: TrainConfig, initial_weights: Path | None) -> TrainConfig:
    """`cfg` with what the run starts from filled in: `model.init` (the --weights file) and its
    sha256, `model.weights` cleared when an init checkpoint replaces all weights, and
    `data.fingerprint` (the dataset's image list hash).

    Raises:
        ConfigError: the init file is missing, or its sha256 is not the one the config records.
    """
    model_cfg = cfg.model
    if initial_weights is not None and str(initial_weights) != model_cfg.init:
        model_cfg = replace(model_cfg, init=str(initial_weights), init_sha256=None)
    if model_cfg.init is not None:
        init = Path(model_cfg.init)
        if not init.is_file():
            found = "is a folder, not a checkpoint" if init.is_dir() else "checkpoint not found"
            raise ConfigError(init, f"model.init: {found}{run_folder_hint(init)}")
        digest = _sha256_file(init)
        if model_cfg.init_sha256 is not None and model_cfg.init_sha256 != digest:
            raise ConfigError(
                init,
                f"model.init has sha256 {digest[:12]}..., the config records "
                f"{model_cfg.init_sha256[:12]}...: not the checkpoint this run was made from",
            )
        model_cfg = replace(model_cfg, init_sha256=digest, weights=None)
    fingerprint = dataset_fingerprint(cfg.data.root)
    if cfg.data.fingerprint is not None and cfg.data.fingerprint != fingerprint:
        print(
            f"warning: {cfg.data.root}: the dataset's image list changed since this config was "
            f"written (fingerprint {fingerprint[:12]}..., recorded {cfg.data.fingerprint[:12]}...); "
            "the run will not reproduce the earlier one",
            flush=True,
        )
    return replace(cfg, model=model_cfg, data=replace(cfg.data, fingerprint=fingerprint))


def provenance(cfg: TrainConfig) -> dict[str, Any]:
    """What a checkpoint records about where its weights and data came from."""
    return {
        "init": cfg.model.init,
        "init_sha256": cfg.model.init_sha256,
        "backbone_weights": cfg.model.weights,
        "data_root": cfg.data.root,
        "data_fingerprint": cfg.data.fingerprint,
    }


def recipe_data_roots() -> list[Path]:
    """The data roots the shipped recipes (and the built-in default) name: the only roots
    `gtd-train` renders a synthetic dataset into when they are missing."""
    roots = {DataConfig().root}
    for name in NAMED_CONFIGS:
        try:
            roots.add(load_config(TrainConfig, name, named=NAMED_CONFIGS).data.root)
        except ConfigError:
            continue
    return sorted(Path(r) for r in roots)


def _ensure_data(cfg: TrainConfig, *, is_main: bool) -> None:
    root = Path(cfg.data.root)
    if (root / "dataset.yaml").exists():
        return
    if root.exists() and any(root.iterdir()):
        raise ConfigError(f"{root}: not a gtd-v1 dataset (no dataset.yaml)")
    # a typo (--data data/sytnh) must not render a new dataset: only a recipe's own root is
    # rendered on first use
    recipe_roots = recipe_data_roots()
    if cfg.data.synth_n <= 0 or root.resolve() not in {r.resolve() for r in recipe_roots}:
        found = (
            "is an empty folder, not a gtd-v1 dataset" if root.is_dir() else "data root not found"
        )
        raise ConfigError(
            f"{root}: {found} (only a recipe's own root, "
            f"{', '.join(map(str, recipe_roots))}, is rendered on first use; make this one with "
            f"`gtd-synth --out {root}` or `gtd-data import-labelme SRC {root}`)"
        )
    if is_main:
        from gtd.synth import ensure_synthetic

        print(
            f"{root} is missing: rendering {cfg.data.synth_n} synthetic images first (gtd-synth)",
            flush=True,
        )
        try:
            ensure_synthetic(
                root,
                n=cfg.data.synth_n,
                seed=cfg.seed,
                size=cfg.data.synth_size,
                scene=cfg.data.synth_scene,
                workers=max(1, cfg.data.synth_workers),
            )
        except ValueError as e:
            raise ConfigError(f"data.synth_scene: {e}") from None
    if dist.is_available() and dist.is_initialized():
        dist.barrier()


def build_loaders(
    cfg: TrainConfig, *, rank: int, world_size: int, normalization: dict[str, list[float]]
) -> tuple[TorchDataLoader[Any], TorchDataLoader[Any], torch.Generator]:
    """Train and validation loaders; the train loader's generator is reseeded every epoch."""
    size = tuple(cfg.data.size)
    train_set = GTDSegmentation(
        cfg.data.root,
        split=cfg.data.train_split,
        transforms=train_transforms(
            (size[0], size[1]),
            scale=cfg.data.scale,
            flip=cfg.data.flip,
            jitter=cfg.data.jitter,
            normalization=normalization,
            use_depth=cfg.data.use_depth,
            crop=(cfg.data.crop[0], cfg.data.crop[1]) if cfg.data.crop else None,
            letterbox=cfg.data.resize == "letterbox",
        ),
    )
    # validation at the labels' own resolution: `evaluate` resizes through the Predictor
    val_set = GTDSegmentation(
        cfg.data.root,
        split=cfg.data.val_split,
        transforms=eval_transforms(None, normalization=normalization, use_depth=cfg.data.use_depth),
    )
    if len(train_set) // world_size < 2:  # BatchNorm needs two images per process and step
        raise DatasetError(
            train_set.root / "splits" / f"{cfg.data.train_split}.txt",
            f"{len(train_set)} images cannot feed {world_size} process(es) with at least 2 each",
        )
    generator = torch.Generator()
    workers = cfg.data.workers
    common: dict[str, Any] = {
        "num_workers": workers,
        "pin_memory": torch.cuda.is_available(),
        "persistent_workers": False,
    }
    if world_size > 1:
        sampler: DistributedSampler[Any] = DistributedSampler(
            train_set,
            num_replicas=world_size,
            rank=rank,
            shuffle=True,
            seed=cfg.seed,
            drop_last=True,
        )
        train_loader = DataLoader(
            train_set,
            batch_size=cfg.batch_size,
            sampler=sampler,
            drop_last=True,
            generator=generator,
            **common,
        )
    elif uses_steps(cfg):
        # a validation period of optimiser steps is one "epoch" of the loop: the sampler draws
        # that many batches, passing over the split as often as it takes (reshuffled each pass)
        _, period = plan_steps(cfg, len(train_set))
        n = period * cfg.batch_size * cfg.accumulate
        train_loader = DataLoader(
            train_set,
            batch_size=cfg.batch_size,
            sampler=RandomSampler(train_set, num_samples=n, generator=generator),
            drop_last=True,
            **common,
        )
    else:
        train_loader = DataLoader(
            train_set,
            batch_size=cfg.batch_size,
            shuffle=True,
            drop_last=len(train_set) > cfg.batch_size,
            generator=generator,
            **common,
        )
    if len(train_loader) == 0:
        raise DatasetError(
            train_set.root / "splits" / f"{cfg.data.train_split}.txt",
            f"{len(train_set)} images give no full batch of {cfg.batch_size} per process; lower batch_size",
        )
    # every rank evaluates its own stride of the split without padding, so the reduced counts are exact
    val_part = Subset(val_set, list(range(rank, len(val_set), world_size)))
    val_loader = DataLoader(
        val_part, batch_size=cfg.batch_size, shuffle=False, collate_fn=_as_list, **common
    )
    return train_loader, val_loader, generator


def _pos_weight(cfg: TrainConfig, device: torch.device) -> Tensor | None:
    pw = cfg.loss.pos_weight
    if pw == "none":
        return None
    if pw == "auto":
        pw = pos_weight(dataset_stats(cfg.data.root, split=cfg.data.train_split))
    return torch.tensor(pw, dtype=torch.float32, device=device)


def _default_out(config_name: str) -> str:
    return str(Path("runs") / f"{config_name}-{time.strftime('%Y%m%d-%H%M%S')}")


def _summary(result: dict[str, Any]) -> str:
    cells = " ".join(f"{n}={v:.3f}" for n, v in zip(GRASP_TYPES, result["iou"], strict=True))
    return f"mean IoU {result['mean_iou']:.4f} | {cells}"


def run(
    cfg: TrainConfig,
    *,
    resume: Path | None = None,
    initial_weights: Path | None = None,
    config_name: str = "custom",
) -> dict[str, Any]:
    """Train with `cfg`, or continue the run in `resume`, optionally starting from a checkpoint's weights.

    Returns:
        {"out", "best_mean_iou", "history", "best" (the best epoch's `MultiLabelMeter.compute()`)}.
    """
    rank, world_size, local_rank = init_distributed(
        use_cuda=cfg.device != "cpu" and torch.cuda.is_available()
    )
    is_main = rank == 0
    try:
        return _run(
            cfg,
            resume=resume,
            initial_weights=initial_weights,
            config_name=config_name,
            rank=rank,
            world_size=world_size,
            local_rank=local_rank,
            is_main=is_main,
        )
    finally:
        if dist.is_available() and dist.is_initialized():
            dist.destroy_process_group()


def _run(
    cfg: TrainConfig,
    *,
    resume: Path | None,
    initial_weights: Path | None,
    config_name: str,
    rank: int,
    world_size: int,
    local_rank: int,
    is_main: bool,
) -> dict[str, Any]:
    _check_config(cfg)
    device = resolve_device(cfg.device, local_rank)
    out = Path(cfg.out or _default_out(config_name))
    state: dict[str, Any] | None = None
    if resume is not None:
        _remove_stale(resume, is_main=is_main)
        state = _load_state(resume / "state.pt")
        check_resumable(state, cfg, resume)
    elif (out / "state.pt").exists():
        raise ConfigError(
            f"{out}: already holds a run; continue it with --resume {out} or choose another --out"
        )
    else:
        _remove_stale(out, is_main=is_main)
    if world_size > 1 and uses_steps(cfg):
        raise ConfigError("steps and steps_per_image train one process; use epochs with torchrun")
    _ensure_data(cfg, is_main=is_main)
    if state is None:
        cfg = with_provenance(cfg, initial_weights)
        initial_weights = Path(cfg.model.init) if cfg.model.init else None
    _set_determinism(cfg, device)
    _seed_everything(cfg.seed + rank)

    in_channels = 4 if cfg.data.use_depth else 3
    normalization = default_normalization(in_channels)
    train_loader, val_loader, generator = build_loaders(
        cfg, rank=rank, world_size=world_size, normalization=normalization
    )
    steps_per_epoch = math.ceil(len(train_loader) / cfg.accumulate)
    n_train = len(train_loader.dataset)  # type: ignore[arg-type]
    # the loop counts epochs; a steps-based config's epochs are its validation periods
    loop = cfg
    if uses_steps(cfg):
        total, period = plan_steps(cfg, n_train)
        loop = replace(cfg, epochs=math.ceil(total / period))
    if is_main and steps_per_epoch < 10:
        print(
            f"warning: {'a validation period' if uses_steps(cfg) else 'an epoch'} is only "
            f"{steps_per_epoch} optimiser steps ({n_train} train images, batch_size "
            f"{cfg.batch_size}, accumulate {cfg.accumulate}); {loop.epochs * steps_per_epoch} "
            "steps in all. For a small set use --config own (steps scaled to the dataset), "
            "or raise epochs / lower batch_size",
            flush=True,
        )
    model, net = _build_model(cfg, in_channels, device, world_size)
    optimizer = build_optimizer(cfg, model)
    scheduler = torch.optim.lr_scheduler.LambdaLR(
        optimizer, lambda s: lr_factor(s, cfg=loop, steps_per_epoch=steps_per_epoch)
    )
    scaler = torch.amp.GradScaler("cuda") if cfg.amp and device.type == "cuda" else None
    pw = _pos_weight(cfg, device)

    def criterion(logits: Tensor, masks: Tensor, ignore: Tensor) -> Tensor:
        return multilabel_loss(
            logits, masks, ignore, pos_weight=pw, dice_weight=cfg.loss.dice_weight
        )

    start_epoch, best_iou, stale = 0, -1.0, 0
    history: list[dict[str, Any]] = []
    if state is not None:
        try:
            start_epoch, best_iou, stale, history = _restore_state(
                state, model, optimizer, scheduler, scaler
            )
        except (RuntimeError, KeyError, ValueError, TypeError) as e:
            first = str(e).strip().splitlines()
            raise ConfigError(
                resume,
                "resumed run was made with another model or optimiser (its state does not fit: "
                f"{first[0] if first else type(e).__name__}); start a new run",
            ) from None
    elif initial_weights is not None:
        _load_initial_weights(model, initial_weights, cfg.model.name)

    folder: RunFolder | None = None  # only the main process writes
    if is_main:
        folder = RunFolder(out, cfg, in_channels=in_channels, normalization=normalization)
        length = (
            f"{loop.epochs * steps_per_epoch} steps, validated every {steps_per_epoch}"
            if uses_steps(cfg)
            else f"{cfg.epochs} epochs"
        )
        print(
            f"gtd-train: {cfg.model.name} on {cfg.data.root} ({n_train} train / "
            f"{len(val_loader.dataset)} val images per process), {length}, device {device}, "  # type: ignore[arg-type]
            f"{world_size} process(es); run folder {out}",
            flush=True,
        )
    predictor = predictor_from_model(
        net,
        name=cfg.model.name,
        in_channels=in_channels,
        normalization=normalization,
        thresholds=cfg.threshold,
        input_size=(int(cfg.data.size[0]), int(cfg.data.size[1])),
        resize=cfg.data.resize,
        source=str(out),
    )
    best_result: dict[str, Any] | None = None
    start_result: dict[str, Any] | None = None
    if state is None and (cfg.eval_start or initial_weights is not None):
        # the weights training starts from, on val: what fine-tuning has to beat; they are
        # best.pt until an epoch does better
        meter, _ = evaluate(predictor, val_loader, thresholds=cfg.threshold, show_progress=False)
        start_result = meter.compute()
        best_iou = float(start_result["mean_iou"])
        best_result = start_result
        if folder is not None:
            folder.write_start(start_result, model=model)
    try:
        for epoch in range(start_epoch, loop.epochs):
            t0 = time.perf_counter()
            # every random stream restarts from (seed, epoch, rank), which makes --resume exact
            generator.manual_seed(cfg.seed * 100_003 + epoch)
            torch.manual_seed(cfg.seed * 100_003 + epoch * 1_009 + rank)
            if isinstance(train_loader.sampler, DistributedSampler):
                train_loader.sampler.set_epoch(epoch)
            loss = train_one_epoch(
                net,
                criterion,
                optimizer,
                train_loader,
                scheduler,
                device,
                epoch,
                scaler=scaler,
                accumulate=cfg.accumulate,
                writer=folder.writer if folder is not None else None,
                show_progress=is_main,
            )
            loss = _all_mean(loss, device)
            meter, samples = evaluate(
                predictor,
                val_loader,
                thresholds=cfg.threshold,
                show_progress=is_main,
                keep_images=cfg.log_images if is_main else 0,
            )
            result = meter.compute()
            improved = result["mean_iou"] > best_iou
            best_iou, stale = (result["mean_iou"], 0) if improved else (best_iou, stale + 1)
            history.append(
                {
                    "epoch": epoch,
                    "loss": loss,
                    "mean_iou": result["mean_iou"],
                    "iou": [float(v) for v in result["iou"]],
                    "seconds": time.perf_counter() - t0,
                }
            )
            if folder is not None:
                folder.write_epoch(
                    epoch,
                    loss,
                    result,
                    samples,
                    model=model,
                    improved=improved,
                    history=history,
                    state=_training_state(
                        model, optimizer, scheduler, scaler, epoch, best_iou, stale, history
                    )
                    | {"config": resume_keys(cfg)},
                )
                if improved:
                    best_result = result
            if cfg.early_stopping and stale >= cfg.early_stopping:
                if is_main:
                    print(f"early stopping: no better mean IoU for {stale} epochs", flush=True)
                break
    finally:
        if folder is not None:
            folder.close()
    test_result = _test_best(
        cfg,
        model,
        predictor,
        out,
        device,
        rank=rank,
        world_size=world_size,
        normalization=normalization,
    )
    if is_main:
        print(
            f"checkpoints: {out / 'best.pt'} (best {cfg.data.val_split} mean IoU {best_iou:.4f}), "
            f"{out / 'last.pt'}"
        )
        if start_result is not None:
            start = cfg.model.init or "the initial weights"
            print(f"{cfg.data.val_split} split, start ({start}): {_summary(start_result)}")
            if best_result is not None:
                print(f"{cfg.data.val_split} split, best.pt:  {_summary(best_result)}")
        if test_result is not None:
            print(f"{cfg.data.test_split} split, best.pt: {_summary(test_result)}")
        print(
            f"evaluation: {out / 'metrics.json'} ({cfg.data.val_split})"
            + (f", {out / 'test_metrics.json'} ({cfg.data.test_split})" if test_result else "")
            + f"; TensorBoard: tensorboard --logdir {out / 'tb'}"
        )
    return {
        "out": str(out),
        "best_mean_iou": best_iou,
        "history": history,
        "best": best_result,
        "start": start_result,
        "test": test_result,
    }


def _test_best(
    cfg: TrainConfig,
    model: nn.Module,
    predictor: Predictor,
    out: Path,
    device: torch.device,
    *,
    rank: int,
    world_size: int,
    normalization: dict[str, list[float]],
) -> dict[str, Any] | None:
    """Evaluate best.pt once on the test split (the number to report; nothing is chosen on it) and
    write `test_metrics.json`; None when the dataset has no (or an empty) test split."""
    if dist.is_available() and dist.is_initialized():
        dist.barrier()  # rank 0 writes best.pt; every rank decides on the same files
    split = cfg.data.test_split
    if split is None or not (out / "best.pt").is_file():
        return None
    path = Path(cfg.data.root) / "splits" / f"{split}.txt"
    if not path.is_file() or not path.read_text(encoding="utf-8").strip():
        return None
    from models import read_checkpoint

    best = read_checkpoint(out / "best.pt", map_location=device)
    model.load_state_dict(best["state_dict"])
    # as validation: at the labels' own resolution, the network at its size through the Predictor
    test_set = GTDSegmentation(
        cfg.data.root,
        split=split,
        transforms=eval_transforms(None, normalization=normalization, use_depth=cfg.data.use_depth),
    )
    part = Subset(test_set, list(range(rank, len(test_set), world_size)))
    loader = DataLoader(
        part, batch_size=cfg.batch_size, shuffle=False, num_workers=0, collate_fn=_as_list
    )
    meter, _ = evaluate(predictor, loader, thresholds=cfg.threshold, show_progress=False)
    result = meter.compute()
    if rank == 0:
        doc = metrics_document(
            {cfg.model.name: result},
            meta={
                cfg.model.name: {
                    "epoch": (best.get("metrics") or {}).get("epoch"),
                    "split": split,
                    "data": cfg.data.root,
                    "checkpoint": str(out / "best.pt"),
                    "selected_on": cfg.data.val_split,
                }
            },
        )
        atomic_write_text(out / "test_metrics.json", json.dumps(doc, indent=2) + "\n")
    return result


def _remove_stale(folder: Path, *, is_main: bool) -> None:
    """Delete the temporary files that a killed checkpoint or state write left in `folder`."""
    if not is_main or not folder.is_dir():
        return
    removed = remove_stale_temps(folder)
    if removed:
        print(
            f"{folder}: removed {len(removed)} temporary file(s) of an interrupted write",
            flush=True,
        )


def _set_determinism(cfg: TrainConfig, device: torch.device) -> None:
    if cfg.deterministic:
        torch.use_deterministic_algorithms(True, warn_only=True)
        torch.backends.cudnn.benchmark = False
        os.environ.setdefault("CUBLAS_WORKSPACE_CONFIG", ":4096:8")
    elif device.type == "cuda":
        torch.backends.cudnn.benchmark = True


def _build_model(
    cfg: TrainConfig, in_channels: int, device: torch.device, world_size: int
) -> tuple[nn.Module, nn.Module]:
    """The model on `device`, and the module to call in training (the DDP wrapper when distributed)."""
    model_kwargs = {
        **cfg.model.options,
        **({"weights": cfg.model.weights} if cfg.model.weights else {}),
    }
    model = build_model(
        cfg.model.name, num_classes=NUM_CLASSES, in_channels=in_channels, **model_kwargs
    ).to(device)
    if world_size > 1 and device.type == "cuda":
        model = nn.SyncBatchNorm.convert_sync_batchnorm(model)
    net = model
    if world_size > 1:
        net = nn.parallel.DistributedDataParallel(
            model, device_ids=[device.index] if device.type == "cuda" else None
        )
    return model, net


def _restore_state(
    state: dict[str, Any],
    model: nn.Module,
    optimizer: torch.optim.Optimizer,
    scheduler: Any,
    scaler: Any,
) -> tuple[int, float, int, list[dict[str, Any]]]:
    """Load a `_training_state` into the model, optimiser, scheduler and scaler; returns the epoch
    to start at, the best mean IoU so far, the epochs since it and the history."""
    model.load_state_dict(state["model"])
    optimizer.load_state_dict(state["optimizer"])
    scheduler.load_state_dict(state["scheduler"])
    if scaler is not None and state.get("scaler"):
        scaler.load_state_dict(state["scaler"])
    return state["epoch"] + 1, state["best_iou"], state["stale"], json.loads(state["history"])


def _training_state(
    model: nn.Module,
    optimizer: torch.optim.Optimizer,
    scheduler: Any,
    scaler: Any,
    epoch: int,
    best_iou: float,
    stale: int,
    history: list[dict[str, Any]],
) -> dict[str, Any]:
    # RNG streams are reseeded from (seed, epoch, rank) at every epoch start, so they need no saving
    return {
        "format": "gtd-train-state-v1",
        "model": model.state_dict(),
        "optimizer": optimizer.state_dict(),
        "scheduler": scheduler.state_dict(),
        "scaler": scaler.state_dict() if scaler is not None else None,
        "epoch": epoch,
        "best_iou": best_iou,
        "stale": stale,
        "history": json.dumps(history),
    }


def _log_epoch(
    writer: Any,
    epoch: int,
    loss: float,
    result: dict[str, Any],
    samples: list[dict[str, Tensor]],
    normalization: dict[str, list[float]],
    threshold: float,
) -> None:
    writer.add_scalar("val/mean_iou", result["mean_iou"], epoch)
    writer.add_scalar("train/epoch_loss", loss, epoch)
    for name, v in zip(GRASP_TYPES, result["iou"], strict=True):
        if not math.isnan(v):
            writer.add_scalar(f"val_iou/{name}", v, epoch)
    if samples:
        writer.add_image(
            "val/predictions",
            prediction_grid(samples, normalization=normalization, threshold=threshold),
            epoch,
            dataformats="HWC",
        )


class RunFolder:
    """What the main process writes into a run folder: the resolved config once, then per epoch
    TensorBoard scalars and images, `last.pt`, `best.pt` and `metrics.json` (when the epoch is the
    best so far), `history.json` and `state.pt` (what `--resume` needs), each written atomically.
    """

    def __init__(
        self,
        out: Path,
        cfg: TrainConfig,
        *,
        in_channels: int,
        normalization: dict[str, list[float]],
    ) -> None:
        self.out, self.cfg, self.normalization = out, cfg, normalization
        out.mkdir(parents=True, exist_ok=True)
        save_config(out / "config.yaml", replace(cfg, out=str(out)))
        from torch.utils.tensorboard import SummaryWriter

        self.writer = SummaryWriter(log_dir=str(out / "tb"))
        self._ckpt_common: dict[str, Any] = {
            "model_name": cfg.model.name,
            "model_kwargs": {**cfg.model.options, "in_channels": in_channels},
            "config": to_dict(replace(cfg, out=str(out))),
            "normalization": normalization,
            "thresholds": [cfg.threshold] * NUM_CLASSES,
            "input_size": list(cfg.data.size),
            "extra": {"provenance": provenance(cfg)},
        }

    def write_start(self, result: dict[str, Any], *, model: nn.Module) -> None:
        """Write the starting weights' val evaluation (`start_metrics.json`) and make them best.pt
        (epoch -1), so that a run that never improves on its start keeps its start."""
        cfg, out = self.cfg, self.out
        metrics = {
            "epoch": -1,
            "start": True,
            "mean_iou": float(result["mean_iou"]),
            "per_class_iou": dict(zip(GRASP_TYPES, map(float, result["iou"]), strict=True)),
        }
        save_checkpoint(out / "best.pt", model=model, metrics=metrics, **self._ckpt_common)
        doc = metrics_document(
            {cfg.model.name: result},
            meta={
                cfg.model.name: {
                    "epoch": -1,
                    "split": cfg.data.val_split,
                    "data": cfg.data.root,
                    "weights": cfg.model.init or "initial",
                }
            },
        )
        atomic_write_text(out / "start_metrics.json", json.dumps(doc, indent=2) + "\n")
        atomic_write_text(out / "metrics.json", json.dumps(doc, indent=2) + "\n")
        print(f"start ({cfg.model.init or 'initial weights'}): {_summary(result)}", flush=True)

    def write_epoch(
        self,
        epoch: int,
        loss: float,
        result: dict[str, Any],
        samples: list[dict[str, Tensor]],
        *,
        model: nn.Module,
        improved: bool,
        history: list[dict[str, Any]],
        state: dict[str, Any],
    ) -> None:
        """Write and report epoch `epoch`: `result` is its `MultiLabelMeter.compute()`, `samples`
        the validation images to show, `state` its `_training_state`."""
        cfg, out = self.cfg, self.out
        _log_epoch(self.writer, epoch, loss, result, samples, self.normalization, cfg.threshold)
        metrics = {
            "epoch": epoch,
            "loss": loss,
            "mean_iou": float(result["mean_iou"]),
            "per_class_iou": dict(zip(GRASP_TYPES, map(float, result["iou"]), strict=True)),
        }
        save_checkpoint(out / "last.pt", model=model, metrics=metrics, **self._ckpt_common)
        if improved:
            save_checkpoint(out / "best.pt", model=model, metrics=metrics, **self._ckpt_common)
            doc = metrics_document(
                {cfg.model.name: result},
                meta={
                    cfg.model.name: {
                        "epoch": epoch,
                        "split": cfg.data.val_split,
                        "data": cfg.data.root,
                    }
                },
            )
            atomic_write_text(out / "metrics.json", json.dumps(doc, indent=2) + "\n")
        atomic_write_text(out / "history.json", json.dumps(history, indent=2) + "\n")
        with atomic_open(out / "state.pt") as f:
            torch.save(state, f)
        print(
            f"epoch {epoch}: loss {loss:.4f} | {_summary(result)} | {history[-1]['seconds']:.1f} s",
            flush=True,
        )

    def close(self) -> None:
        """Flush and close TensorBoard."""
        self.writer.close()


# --------------------------------------------------------------------------- command line


def build_parser() -> argparse.ArgumentParser:
    """The `gtd-train` argument parser."""
    p = argparse.ArgumentParser(
        prog="gtd-train",
        description="Train a multi-label grasp-type segmentation network. Without arguments: the quickstart recipe on data/synth.",
        epilog=f"named configs: {', '.join(NAMED_CONFIGS)}; overrides are dotted keys, e.g. optim.lr=0.001 data.size=[240,320]",
    )
    p.add_argument("--config", default=None, help="named config or YAML file (default: quickstart)")
    p.add_argument("--data", default=None, help="dataset root (data.root)")
    p.add_argument(
        "--model", default=None, help=f"network (model.name): {', '.join(list_models())}"
    )
    p.add_argument("--out", default=None, help="run folder (default runs/<config>-<time>)")
    p.add_argument(
        "--resume",
        type=Path,
        default=None,
        help="continue the run in this folder exactly where it stopped",
    )
    p.add_argument(
        "--weights",
        default=None,
        help="initialise the model from a checkpoint (weights only; no optimiser state)",
    )
    p.add_argument("--device", default=None, help="auto, cpu, cuda or cuda:N")
    p.add_argument("overrides", nargs="*", help="key=value config overrides")
    return p


def resolve_config(args: argparse.Namespace) -> tuple[TrainConfig, str]:
    """Merge the config file (or the resumed run's config), the flags and the overrides."""
    overrides = list(args.overrides)
    for flag, key in (
        ("data", "data.root"),
        ("model", "model.name"),
        ("out", "out"),
        ("device", "device"),
    ):
        value = getattr(args, flag)
        if value is not None:
            overrides.append(f"{key}={value}")
    if args.resume is not None:
        if args.config is not None:
            raise ConfigError(
                "--resume takes the run's own config.yaml; pass changes as overrides (e.g. epochs=20)"
            )
        if args.resume.is_file():  # best.pt or last.pt given for the folder holding them
            raise ConfigError(
                args.resume,
                f"is a file; --resume takes the run folder ({args.resume.parent}, holding "
                "config.yaml and state.pt); --weights FILE starts a new run from a checkpoint",
            )
        return load_config(
            TrainConfig, args.resume / "config.yaml", overrides=[*overrides, f"out={args.resume}"]
        ), "resume"
    name = args.config or "quickstart"
    return load_config(TrainConfig, name, overrides=overrides, named=NAMED_CONFIGS), Path(name).stem


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-train`."""
    args = build_parser().parse_args(argv)
    cfg, name = resolve_config(args)
    if args.weights is not None and args.resume is not None:
        raise ConfigError("--weights starts a new run; --resume continues one: use one of them")
    run(
        cfg,
        resume=args.resume,
        initial_weights=Path(args.weights) if args.weights else None,
        config_name=name,
    )
    return 0


def _load_initial_weights(model: nn.Module, path: Path, model_name: str) -> None:
    from models import load_checkpoint

    try:
        _, ckpt = load_checkpoint(path)
    except (OSError, ValueError, RuntimeError) as e:
        raise ConfigError(f"{path}: cannot load weights ({e})") from None
    if ckpt["model_name"] != model_name:
        raise ConfigError(
            f"{path}: holds a {ckpt['model_name']} model, the config trains {model_name}"
        )
    try:
        model.load_state_dict(ckpt["state_dict"])
    except RuntimeError as e:
        raise ConfigError(
            f"{path}: weights do not fit the model ({str(e).splitlines()[0]})"
        ) from None


if __name__ == "__main__":
    raise SystemExit(main())
