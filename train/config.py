"""The training config: one dataclass tree, loaded from a shipped recipe or a YAML file."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

CONFIG_DIR = Path(__file__).parent / "configs"
NAMED_CONFIGS = {p.stem: p for p in sorted(CONFIG_DIR.glob("*.yaml"))}


@dataclass
class DataConfig:
    root: str = "data/synth"  # gtd-v1 dataset folder
    size: tuple[int, int] = (120, 160)  # (height, width) the network sees, train and eval
    crop: tuple[int, int] | None = None  # train on random (h, w) crops of frames scaled to `size`
    resize: Literal["stretch", "letterbox"] = "stretch"  # frames to `size`: stretched, or fitted
    # with their aspect ratio kept and padded (photos that are not 4:3); checkpoints record it
    train_split: str = "train"
    val_split: str = "val"  # selects best.pt and early stopping; never the test split
    test_split: str | None = "test"  # best.pt is evaluated on it at the end; None = skip
    use_depth: bool = False  # RGB-D input (4 channels)
    workers: int = 2  # DataLoader worker processes
    scale: tuple[float, float] = (0.5, 2.0)  # random scale range of RandomScaleCrop
    flip: float = 0.5  # horizontal flip probability
    jitter: float = 0.3  # colour jitter strength, 0 = off
    synth_n: int = 300  # images rendered by gtd-synth when `root` is missing; 0 = never render
    synth_size: tuple[int, int] = (240, 320)  # (height, width) of those rendered images
    synth_scene: dict[str, Any] = field(
        default_factory=dict
    )  # more gtd.render.SceneConfig fields for them, e.g. {layout: experiment, objects: [ycb]}
    synth_workers: int = 2  # rendering processes (the files do not depend on it)
    fingerprint: str | None = None  # sha256 of the split image lists (filled in by gtd-train)


@dataclass
class ModelConfig:
    name: str = "lraspp_mobilenet_v3"  # one of models.list_models()
    options: dict[str, Any] = field(
        default_factory=dict
    )  # model keyword options, e.g. output_stride
    weights: str | None = (
        None  # backbone init: a local torchvision weights file, or "imagenet" where bundled
    )
    init: str | None = None  # start from this gtd-train checkpoint's weights (--weights sets it)
    init_sha256: str | None = None  # its sha256 (filled in; a rerun checks the file against it)


@dataclass
class OptimConfig:
    name: Literal["sgd", "adamw"] = "sgd"
    lr: float = 0.01
    momentum: float = 0.9  # SGD only
    nesterov: bool = False
    weight_decay: float = 1e-4
    backbone_lr: float = 1.0  # the backbone's lr as a fraction of lr (fine-tuning); 0 freezes it


@dataclass
class ScheduleConfig:
    name: Literal["step", "poly", "cosine", "constant"] = "poly"  # stepped every iteration
    step_epochs: int = 10  # step: multiply the lr by gamma every this many epochs
    gamma: float = 0.1
    power: float = 0.9  # poly: lr * (1 - t)^power
    warmup_epochs: float = 0.0  # linear warm-up from lr/100


@dataclass
class LossConfig:
    pos_weight: Literal["none", "auto"] | list[float] = (
        "none"  # auto = negatives/positives per class
    )
    dice_weight: float = 0.0  # adds dice_weight * soft Dice over the 6 maps


@dataclass
class TrainConfig:
    data: DataConfig = field(default_factory=DataConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    optim: OptimConfig = field(default_factory=OptimConfig)
    schedule: ScheduleConfig = field(default_factory=ScheduleConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    epochs: int = 10
    steps: int = 0  # total optimiser steps instead of epochs; 0 = epochs decide
    steps_per_image: float = 0.0  # > 0: steps = max(steps, steps_per_image * train images)
    eval_every: int = 0  # with steps: optimiser steps between validations; 0 = one pass
    eval_start: bool = False  # evaluate the starting weights on val first (always with model.init)
    batch_size: int = 8  # per process
    accumulate: int = 1  # gradient accumulation steps per optimiser step
    seed: int = 0
    deterministic: bool = False  # torch deterministic algorithms (slower on GPUs)
    amp: bool = (
        True  # float16 autocast + GradScaler on CUDA; ignored on CPUs (bf16 there is 20-30x slower)
    )
    device: str = "auto"  # auto | cpu | cuda | cuda:N
    early_stopping: int = 0  # stop after this many epochs without a better mean IoU; 0 = off
    threshold: float = 0.5  # probability threshold for validation IoU
    log_images: int = 4  # prediction images logged to TensorBoard per evaluation
    out: str | None = None  # run folder; default runs/<config>-<time>
