"""Dataset statistics: images, labelled pixels and polygons per grasp type, pos_weight."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gtd.dataset import list_ids, read_masks, read_split
from gtd.labelme import read_labelme
from gtd.masks import class_pixel_counts
from gtd.review import filter_by_status
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES


def dataset_stats(
    root: str | os.PathLike[str],
    *,
    split: str | None = None,
    status: Sequence[str] | None = None,
) -> dict[str, Any]:
    """Count images, labelled images, pixels and polygons per grasp type.

    Args:
        split: only the IDs of this split.
        status: only images of these review states (`gtd.review`), e.g. ("accepted",).

    Returns:
        {"images", "labelled_images", "pixels" (valid pixels of labelled images),
         "per_class": {name: {"pixels", "frequency", "images", "polygons"}}}; frequency is the
         share of valid pixels that carry the type (types overlap, so they need not sum to 1).
    """
    root = Path(root)
    ids = read_split(root, split) if split else list_ids(root)
    if status:
        ids = filter_by_status(root, ids, status)
    pixels = np.zeros(NUM_CLASSES, np.int64)
    images_with = np.zeros(NUM_CLASSES, np.int64)
    polygons = np.zeros(NUM_CLASSES, np.int64)
    total = labelled = 0
    for sample_id in ids:
        found = read_masks(root, sample_id)
        if found is None:
            continue
        masks, ignore = found
        labelled += 1
        total += int((~ignore).sum())
        counts = class_pixel_counts(masks, ignore=ignore)
        pixels += counts
        images_with += counts > 0
        label_path = root / "labels" / f"{sample_id}.json"
        if label_path.is_file():
            for s in read_labelme(label_path).shapes:
                polygons[GRASP_TYPES.index(s.label)] += 1
    per_class = {
        name: {
            "pixels": int(pixels[k]),
            "frequency": float(pixels[k] / total) if total else 0.0,
            "images": int(images_with[k]),
            "polygons": int(polygons[k]),
        }
        for k, name in enumerate(GRASP_TYPES)
    }
    return {
        "images": len(ids),
        "labelled_images": labelled,
        "pixels": total,
        "per_class": per_class,
    }


def pos_weight(stats: dict[str, Any], *, max_weight: float = 50.0) -> list[float]:
    """Class-balanced BCE `pos_weight` = negatives / positives per class, clipped to `max_weight`."""
    total = stats["pixels"]
    out = []
    for name in GRASP_TYPES:
        pos = stats["per_class"][name]["pixels"]
        out.append(float(min(max_weight, (total - pos) / pos)) if pos else max_weight)
    return out
