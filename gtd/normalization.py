"""The network input's normalisation: `(x - mean) / std` per channel, and its one check.

x is RGB scaled to [0, 1] and, for RGB-D models, depth in metres as the 4th channel. The mean
and std travel in the checkpoint ("normalization") and in an export's model card; everything
that reads them validates them with `check_normalization`. Imports neither torch nor OpenCV,
so an ONNX Runtime predictor can use it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from gtd.errors import ConfigError

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
DEPTH_MEAN = 1.0
"""Depth normalisation, metres: tabletop scenes sit around 0.5-1.5 m from the camera."""
DEPTH_STD = 0.5


def default_normalization(in_channels: int = 3) -> dict[str, list[float]]:
    """ImageNet mean/std for RGB, plus `DEPTH_MEAN`/`DEPTH_STD` for a 4th (depth) channel."""
    mean, std = list(IMAGENET_MEAN), list(IMAGENET_STD)
    if in_channels == 4:
        mean.append(DEPTH_MEAN)
        std.append(DEPTH_STD)
    return {"mean": mean, "std": std}


def check_normalization(
    normalization: Mapping[str, Sequence[float]], *, in_channels: int
) -> dict[str, list[float]]:
    """Validate a {"mean": [...], "std": [...]} dict and return it as plain float lists.

    Raises:
        ConfigError: missing keys, wrong lengths, non-finite values or std <= 0.
    """
    try:
        mean = [float(v) for v in normalization["mean"]]
        std = [float(v) for v in normalization["std"]]
    except (KeyError, TypeError, ValueError, OverflowError) as exc:
        raise ConfigError(
            f"normalization must be {{'mean': [...], 'std': [...]}} of numbers: {exc}"
        ) from None
    if len(mean) != in_channels or len(std) != in_channels:
        raise ConfigError(
            f"normalization has {len(mean)} means and {len(std)} stds for {in_channels} input channels"
        )
    if not all(math.isfinite(m) for m in mean) or not all(math.isfinite(s) and s > 0 for s in std):
        raise ConfigError(f"normalization needs finite means and positive stds, got {mean}, {std}")
    return {"mean": mean, "std": std}


__all__ = [
    "DEPTH_MEAN",
    "DEPTH_STD",
    "IMAGENET_MEAN",
    "IMAGENET_STD",
    "check_normalization",
    "default_normalization",
]
