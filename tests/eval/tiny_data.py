"""A tiny gtd-v1 dataset written in the test (no data files in the repository)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gtd.dataset import DatasetInfo, create_dataset, write_sample, write_splits

TRAIN_IDS = [f"tr{i}" for i in range(5)]
TEST_IDS = ["te0", "te1", "te2"]
VAL_IDS = ["va0", "va1", "va2", "va3"]


def _sample(rng: np.random.Generator, h: int, w: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An image whose colour channels encode the masks (so a model can learn them quickly)."""
    masks = np.zeros((6, h, w), bool)
    for k in range(5):  # type 5 (tripod) never appears: exercises the empty-class rule
        r0, c0 = rng.integers(0, h // 2), rng.integers(0, w // 2)
        masks[k, r0 : r0 + rng.integers(2, h // 2 + 1), c0 : c0 + rng.integers(2, w // 2 + 1)] = (
            True
        )
    image = rng.integers(0, 60, (h, w, 3), dtype=np.uint8)
    image[..., 0] += (masks[0] | masks[2]).astype(np.uint8) * 150
    image[..., 1] += (masks[1] | masks[3]).astype(np.uint8) * 150
    image[..., 2] += masks[4].astype(np.uint8) * 150
    ignore = np.zeros((h, w), bool)
    ignore[0, :3] = True
    return image, masks, ignore


def make_dataset(root: Path, *, seed: int = 0, odd_size_test: bool = True) -> Path:
    """Write a tiny dataset: 5 train, 4 val and 3 test images of 12x16 (one test image 10x14)."""
    rng = np.random.default_rng(seed)
    create_dataset(root, DatasetInfo(name="tiny"))
    for sid in TRAIN_IDS + TEST_IDS + VAL_IDS:
        h, w = (10, 14) if (odd_size_test and sid == "te2") else (12, 16)
        image, masks, ignore = _sample(rng, h, w)
        write_sample(root, sid, image=image, masks=masks, ignore=ignore)
    write_splits(root, {"train": TRAIN_IDS, "val": VAL_IDS, "test": TEST_IDS})
    return root
