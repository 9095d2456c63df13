"""Per-class probability thresholds: the one parser every consumer uses (checkpoints, model cards,
gtd-eval, gtd-analyze, gtd-sim-check, gtd-annotate). Imports numpy only, so light commands stay light.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from gtd.errors import ConfigError
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES

__all__ = ["resolve_thresholds"]


def resolve_thresholds(
    value: Any = None,
    *,
    num_classes: int = NUM_CLASSES,
    class_names: Sequence[str] | None = None,
) -> np.ndarray:
    """Expand a threshold spec into a checked (num_classes,) float64 array.

    Args:
        value: None (0.5 each), one number for every class, `num_classes` numbers in class order,
            or a mapping {class name: number} naming every class.
        num_classes: how many classes.
        class_names: the names a mapping is read with (default the grasp types when
            `num_classes` is 6, else `class_K`).

    Returns:
        (num_classes,) float64, each in [0, 1].

    Raises:
        ValueError: wrong length, missing or unknown names, not numbers, outside [0, 1] or not finite.
    """
    if value is None:
        return np.full(num_classes, 0.5)
    if isinstance(value, Mapping):
        names = list(class_names) if class_names is not None else _names(num_classes)
        missing = [n for n in names if n not in value]
        unknown = [str(k) for k in value if k not in names]
        if missing or unknown:
            detail = "; ".join(
                part
                for part in (
                    f"no threshold for {', '.join(missing)}" if missing else "",
                    f"unknown classes {', '.join(unknown)}" if unknown else "",
                )
                if part
            )
            raise ConfigError(f"thresholds by class name: {detail}")
        value = [value[n] for n in names]
    if isinstance(value, bool | str):
        raise ConfigError(f"thresholds must be numbers, got {value!r}")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ConfigError(f"thresholds must be numbers, got {value!r}") from None
    if arr.ndim == 0:
        arr = np.full(num_classes, float(arr))
    if arr.shape != (num_classes,):
        raise ConfigError(
            f"thresholds must be one number or {num_classes} numbers (one per class); got shape {arr.shape}"
        )
    if not all(math.isfinite(v) and 0.0 <= v <= 1.0 for v in arr.tolist()):
        raise ConfigError(f"thresholds must be finite numbers in [0, 1]; got {arr.tolist()}")
    return arr


def _names(num_classes: int) -> list[str]:
    if num_classes == NUM_CLASSES:
        return list(GRASP_TYPES)
    return [f"class_{k}" for k in range(num_classes)]
