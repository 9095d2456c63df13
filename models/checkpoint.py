"""Model checkpoints: one plain dict that rebuilds the network on its own, saved atomically and
loaded with `torch.load(weights_only=True)` (so a checkpoint can never run code when opened).

Keys (format version 1):
    format_version  int, `FORMAT_VERSION`
    model_name      a `list_models()` name
    model_kwargs    the `build_model` options (plain values; a backbone `weights` path is dropped:
                    the state dict already holds the weights)
    in_channels     3 (RGB) or 4 (RGB-D); num_classes  int
    state_dict      the model's tensors
    class_names     channel order, `gtd.taxonomy.GRASP_TYPES`
    normalization   {"mean": [C], "std": [C]} applied to RGB/255 (+ depth in metres)
    thresholds      [num_classes] floats for binarising probs (default 0.5)
    config, metrics the training config and results (plain dicts) or None
    extra           plain values/tensors for the caller, or None
    backbone_weights  name of the weights file the backbone started from, or None
    input_size      [h, w] the network was trained at, or None (optional key; older files have
                    the gtd-train config's data.size)
    torch_version, created (UTC ISO time)
Optimizer and scheduler state belong in the trainer's own file, not here.
"""

from __future__ import annotations

import dataclasses
import datetime
import os
import pickle
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from gtd.errors import GtdError, shown
from gtd.io import atomic_open
from gtd.normalization import check_normalization, default_normalization
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from models.factory import build_model, list_models
from models.predictor import run_folder_hint
from models.thresholds import resolve_thresholds

FORMAT_VERSION = 1
REQUIRED_KEYS = (
    "format_version",
    "model_name",
    "model_kwargs",
    "in_channels",
    "num_classes",
    "state_dict",
    "class_names",
    "normalization",
    "thresholds",
    "config",
    "metrics",
)


class CheckpointError(GtdError):
    """A checkpoint file is missing, unsafe, malformed or does not fit its model."""


def class_names_for(num_classes: int) -> list[str]:
    """The grasp types for 6 classes; generic `class_K` names for other heads."""
    if num_classes == NUM_CLASSES:
        return list(GRASP_TYPES)
    return [f"class_{k}" for k in range(num_classes)]


def save_checkpoint(
    path: str | os.PathLike[str],
    *,
    model: nn.Module,
    model_name: str,
    model_kwargs: Mapping[str, Any],
    config: Any = None,
    metrics: Mapping[str, Any] | None = None,
    thresholds: float | Sequence[float] | None = None,
    normalization: Mapping[str, Sequence[float]] | None = None,
    extra: Mapping[str, Any] | None = None,
    input_size: Sequence[int] | None = None,
) -> dict[str, Any]:
    """Write a model checkpoint atomically (temp file + os.replace) and return the dict written.

    Args:
        path: destination file (its directory must exist).
        model: the network (a DDP or torch.compile wrapper is unwrapped).
        model_name: the `build_model` name it was built with.
        model_kwargs: the `build_model` options it was built with (num_classes, in_channels, ...).
        config: the training config, a dict or dataclass of plain values.
        metrics: evaluation results, plain values.
        thresholds: per-class thresholds (one number for all), default 0.5 each.
        normalization: {"mean", "std"}, default `default_normalization(in_channels)`.
        extra: more plain values or tensors.
        input_size: (h, w) the network was trained at, stored as "input_size" (what
            `models.load_predictor` resizes frames to); None records none.

    Raises:
        ValueError: unknown model, inconsistent thresholds/normalization.
        TypeError: a value that `torch.load(weights_only=True)` could not read back.
    """
    if model_name not in list_models():
        raise ValueError(
            f"unknown model {model_name!r}; expected one of {', '.join(list_models())}"
        )
    kwargs = {k: v for k, v in dict(model_kwargs).items() if k != "weights" and v is not None}
    weights = model_kwargs.get("weights")
    num_classes = int(kwargs.get("num_classes", NUM_CLASSES))
    in_channels = int(kwargs.get("in_channels", 3))
    norm = check_normalization(
        normalization if normalization is not None else default_normalization(in_channels),
        in_channels=in_channels,
    )
    ckpt: dict[str, Any] = {
        "format_version": FORMAT_VERSION,
        "model_name": model_name,
        "model_kwargs": _plain(kwargs, "model_kwargs"),
        "in_channels": in_channels,
        "num_classes": num_classes,
        "state_dict": {k: v.detach().cpu() for k, v in _unwrap(model).state_dict().items()},
        "class_names": class_names_for(num_classes),
        "normalization": norm,
        "thresholds": _thresholds(thresholds, num_classes),
        "config": _plain(config, "config"),
        "metrics": _plain(metrics, "metrics"),
        "extra": _plain(extra, "extra"),
        "backbone_weights": Path(weights).name if weights is not None else None,
        "input_size": _input_size(input_size),
        "torch_version": str(torch.__version__),
        "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }
    with atomic_open(path) as f:  # streams: a ResNet-101 checkpoint is ~240 MB
        torch.save(ckpt, f)
    return ckpt


def read_checkpoint(path: str | os.PathLike[str], *, map_location: Any = "cpu") -> dict[str, Any]:
    """Read and validate a checkpoint dict without building the model.

    Raises:
        CheckpointError: missing file, pickled objects, not a torch file, missing keys or
            a newer format; the message names the file.
    """
    path = Path(path)
    if path.is_dir():
        raise CheckpointError(
            path, f"is a folder, expected a checkpoint file{run_folder_hint(path)}"
        )
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint file not found")
    if path.stat().st_size == 0:
        raise CheckpointError(path, "the file is empty (0 bytes): not a checkpoint")
    try:
        ckpt = torch.load(path, map_location=map_location, weights_only=True)
    except pickle.UnpicklingError as exc:
        raise CheckpointError(path, _refusal(str(exc))) from None
    except Exception as exc:  # zip/format errors come as RuntimeError, EOFError, OSError, ...
        detail = " ".join(str(exc).split()) or type(exc).__name__
        if isinstance(exc, EOFError):
            detail = "the file ends early (truncated?)"
        raise CheckpointError(path, f"not a readable torch checkpoint: {detail}") from None
    if not isinstance(ckpt, dict):
        raise CheckpointError(f"{path}: expected a checkpoint dict, found {type(ckpt).__name__}")
    missing = [k for k in REQUIRED_KEYS if k not in ckpt]
    if missing:
        raise CheckpointError(f"{path}: not a GTD model checkpoint: missing {', '.join(missing)}")
    version = ckpt["format_version"]
    if not isinstance(version, int) or not 1 <= version <= FORMAT_VERSION:
        raise CheckpointError(
            f"{path}: checkpoint format version {version!r} is not supported (this code reads 1..{FORMAT_VERSION})"
        )
    if ckpt["model_name"] not in list_models():
        raise CheckpointError(
            f"{path}: unknown model {ckpt['model_name']!r}; expected one of {', '.join(list_models())}"
        )
    if not isinstance(ckpt["state_dict"], dict) or not isinstance(ckpt["model_kwargs"], dict):
        raise CheckpointError(f"{path}: state_dict and model_kwargs must be dicts")
    names = ckpt["class_names"]
    if (
        not isinstance(names, list | tuple)
        or len(names) > MAX_CLASSES
        or not all(isinstance(n, str) for n in names)
    ):
        raise CheckpointError(path, f"class_names must be a list of names, got {shown(names)}")
    # sizes the model is built with: checked before anything of that size is allocated
    for key, default, top in (("in_channels", 3, 4), ("num_classes", NUM_CLASSES, MAX_CLASSES)):
        for where, value in (
            (f"model_kwargs.{key}", ckpt["model_kwargs"].get(key, default)),
            (key, ckpt[key]),
        ):
            if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= top:
                raise CheckpointError(
                    path, f"{where} must be an integer in [1, {top}], got {shown(value)}"
                )
    return ckpt


MAX_CLASSES = 64
"""The most output channels a checkpoint may declare (the grasp types are 6)."""

_GLOBAL = re.compile(r"GLOBAL\s+([\w.]+)")


def _refusal(message: str) -> str:
    """The reason `torch.load(weights_only=True)` refused a file, said plainly.

    torch words it differently across versions ("Unsupported global: GLOBAL x was not an
    allowed global", "Trying to load unsupported GLOBAL x whose module y is blocked", ...);
    whatever the words, a refused GLOBAL means pickled code or objects, and none of it ran.
    """
    found = _GLOBAL.search(message)
    if found:
        return (
            f"refusing to load: the file holds pickled Python code or objects (GLOBAL "
            f"{found.group(1)}), which were not run; a GTD checkpoint holds only plain values and "
            "tensors (read with torch.load(weights_only=True))"
        )
    lines = [ln.strip() for ln in message.splitlines() if ln.strip()]
    detail = next((ln for ln in lines if "nsupported" in ln), lines[-1] if lines else "")
    return (
        "not a readable torch checkpoint: torch.load(weights_only=True) refused it, and nothing "
        f"in it was run ({detail or 'unpickling error'})"
    )


def load_checkpoint(
    path: str | os.PathLike[str], *, map_location: Any = "cpu"
) -> tuple[nn.Module, dict[str, Any]]:
    """Rebuild the model of a checkpoint and load its weights.

    Args:
        path: a file written by `save_checkpoint`.
        map_location: where tensors go (as for torch.load); a device name also moves the model.

    Returns:
        (model in eval mode, the checkpoint dict).

    Raises:
        CheckpointError: see `read_checkpoint`, or weights that do not fit the model.
    """
    ckpt = read_checkpoint(path, map_location=map_location)
    model = model_from_checkpoint(ckpt, source=str(path))
    if isinstance(map_location, str | torch.device):
        model.to(torch.device(map_location))
    return model, ckpt


def model_from_checkpoint(ckpt: Mapping[str, Any], *, source: str = "checkpoint") -> nn.Module:
    """Build the network a checkpoint dict describes and load its state dict (eval mode).

    A `weights` entry in the checkpoint's own `model_kwargs` is ignored: the state dict holds the
    weights, and a file must never make the loader read another file of its choosing (backbone
    weights paths come only from the user's options, e.g. gtd-train's model.weights).

    Raises:
        CheckpointError: bad options or weights that do not fit; the message names `source`.
    """
    kwargs = {k: v for k, v in ckpt["model_kwargs"].items() if k != "weights"}
    try:
        model = build_model(ckpt["model_name"], **kwargs)
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"{source}: cannot rebuild {ckpt['model_name']!r}: {exc}") from None
    try:
        model.load_state_dict(ckpt["state_dict"], strict=True)
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()
        raise CheckpointError(
            f"{source}: weights do not fit {ckpt['model_name']!r} {ckpt['model_kwargs']}: "
            + " ".join(line.strip() for line in first[:3])
        ) from None
    return model.eval()


def blend_weights(
    start: Mapping[str, torch.Tensor], tuned: Mapping[str, torch.Tensor], *, alpha: float
) -> dict[str, torch.Tensor]:
    """Weight-space ensembling of a start and a fine-tuned state dict (WiSE-FT, Wortsman et al.
    2022): every floating-point tensor becomes (1 - alpha) * start + alpha * tuned; other tensors
    (BatchNorm's step counters) are the tuned ones. Fine-tuning on a few photos forgets what the
    start knew about the photos it does not see; the blend keeps part of it at no cost.

    Args:
        start: the state dict training started from.
        tuned: the fine-tuned state dict of the same network.
        alpha: the tuned weights' share in [0, 1] (1: the tuned weights as they are).

    Returns:
        A new state dict (the inputs are not modified).

    Raises:
        ValueError: alpha outside [0, 1], or state dicts whose keys or shapes differ.
    """
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha!r}")
    if start.keys() != tuned.keys():
        extra = sorted(set(start) ^ set(tuned))
        raise ValueError(f"state dicts of different networks (keys {extra[:3]} differ)")
    out: dict[str, torch.Tensor] = {}
    for key, t in tuned.items():
        s = start[key]
        if s.shape != t.shape:
            raise ValueError(f"{key}: shape {tuple(s.shape)} against {tuple(t.shape)}")
        out[key] = torch.lerp(s.to(t), t, alpha) if t.is_floating_point() else t.clone()
    return out


def _unwrap(model: nn.Module) -> nn.Module:
    """The module under DistributedDataParallel (`.module`) or torch.compile (`._orig_mod`)."""
    for attr in ("_orig_mod", "module"):
        inner = getattr(model, attr, None)
        if isinstance(inner, nn.Module):
            return _unwrap(inner)
    return model


def _thresholds(thresholds: float | Sequence[float] | None, num_classes: int) -> list[float]:
    return [float(t) for t in resolve_thresholds(thresholds, num_classes=num_classes)]


def _input_size(size: Sequence[int] | None) -> list[int] | None:
    if size is None:
        return None
    values = [int(v) for v in size]
    if len(values) != 2 or min(values) < 1:
        raise ValueError(f"input_size must be (height, width) of positive integers, got {size!r}")
    return values


def _plain(value: Any, where: str) -> Any:
    """Convert a value to what torch.load(weights_only=True) reads back: None, bool, int, float,
    str, tensors, and lists/dicts of them. Dataclasses become dicts, numpy arrays tensors, paths str.

    Raises:
        TypeError: naming the key path of the first value that cannot be stored.
    """
    if value is None or isinstance(value, torch.Tensor):
        return value
    # Subclasses (TorchVersion, enums, numpy's float64) would be pickled as their class: store
    # the base value.
    for base in (bool, int, float, str):
        if isinstance(value, base):
            return base(value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _plain(dataclasses.asdict(value), where)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return torch.from_numpy(value.copy())
    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str | int):
                raise TypeError(
                    f"{where}: key {k!r} must be a str or int to be stored in a checkpoint"
                )
            out[k] = _plain(v, f"{where}.{k}")
        return out
    if isinstance(value, list | tuple):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    raise TypeError(
        f"{where}: a {type(value).__name__} cannot be stored in a plain checkpoint "
        "(use None, bool, int, float, str, tensors, lists and dicts)"
    )
