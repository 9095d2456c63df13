"""Regions of interest: one `Roi` type, one clip rule, and one rule for a positive pixel.

An ROI is (x, y, w, h) in pixels: columns x..x+w-1 and rows y..y+h-1 (the end is exclusive, as
in OpenCV's `Rect` and NumPy slices `image[y : y + h, x : x + w]`). A probability map's pixel is
positive where `prob > threshold`, as torchmetrics binarises (so 0.5 exactly is negative).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from gtd.errors import GtdError

Roi = tuple[int, int, int, int]
"""(x, y, w, h) in pixels: columns x..x+w-1, rows y..y+h-1."""


def clip_roi(roi: Sequence[float], shape: tuple[int, ...], *, min_size: int = 1) -> Roi:
    """Clip an ROI (x, y, w, h) to an image of `shape` (H, W, ...).

    Fractional boxes (from a client or a detector) are widened to the pixels they touch: columns
    floor(x) .. ceil(x + w) - 1. Integer boxes are kept as they are, then cut to the image.

    Args:
        roi: (x, y, w, h), finite numbers with w, h > 0.
        shape: the image's shape, (H, W, ...).
        min_size: the clipped box must be at least this many pixels wide and high.

    Returns:
        (x, y, w, h) integers with 0 <= x, x + w <= W, 0 <= y, y + h <= H.

    Raises:
        GtdError: not 4 finite numbers, w or h <= 0, or less than `min_size` pixels inside.
    """
    if len(roi) != 4:
        raise GtdError(f"roi must be (x, y, w, h), got {roi!r}")
    try:
        x, y, w, h = (float(v) for v in roi)
    except (TypeError, ValueError):
        raise GtdError(f"roi must be four numbers (x, y, w, h), got {roi!r}") from None
    if not all(math.isfinite(v) and abs(v) < 2**53 for v in (x, y, w, h)):
        raise GtdError(f"roi must be finite numbers, got {roi!r}")
    if not (w > 0 and h > 0):
        raise GtdError(f"roi width and height must be > 0, got {roi!r}")
    height, width = int(shape[0]), int(shape[1])
    x0, y0 = max(math.floor(x), 0), max(math.floor(y), 0)
    x1, y1 = min(math.ceil(x + w), width), min(math.ceil(y + h), height)
    if x1 - x0 < min_size or y1 - y0 < min_size:
        if x1 <= x0 or y1 <= y0:
            raise GtdError(f"roi {tuple(roi)!r} lies outside the {width}x{height} image")
        raise GtdError(
            f"roi {tuple(roi)!r} must cover at least {min_size}x{min_size} pixels of the image"
        )
    return x0, y0, x1 - x0, y1 - y0


def positive(probs: np.ndarray, thresholds: float | Sequence[float] | np.ndarray) -> np.ndarray:
    """Where probability maps count as positive: `probs > thresholds` (torchmetrics' rule).

    Args:
        probs: (6, H, W) or (H, W) probabilities (or a batch (N, 6, H, W)).
        thresholds: one value, or one per class (broadcast over the class axis, -3).

    Returns:
        bool array of `probs`'s shape. The comparison runs in the probabilities' own dtype, as
        torchmetrics compares a tensor with a Python float.
    """
    probs = np.asarray(probs)
    dtype = probs.dtype if np.issubdtype(probs.dtype, np.floating) else np.float64
    thr = np.asarray(thresholds, dtype=dtype)
    if thr.ndim == 1:
        thr = thr[:, None, None]
    return probs > thr


__all__ = ["Roi", "clip_roi", "positive"]
