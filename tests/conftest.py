"""Shared test setup: quiet, single-threaded, headless."""

import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("MPLBACKEND", "Agg")

import torch

torch.set_num_threads(1)


def make_tiny_dataset(
    root, *, n: int = 6, height: int = 48, width: int = 64, seed: int = 0, depth: bool = True
):
    """Write a small labelled gtd-v1 dataset of random overlapping polygons; returns its root.

    Each image gets a bright rectangle (large_wrap) and a disc (pinch) that partly overlap, on
    a dark noisy background, so a tiny model can learn it in a few steps.
    """
    from pathlib import Path

    import numpy as np

    from gtd.dataset import DatasetInfo, create_dataset, random_split, write_sample, write_splits
    from gtd.labelme import doc_from_polygons

    root = Path(root)
    rng = np.random.default_rng(seed)
    create_dataset(root, DatasetInfo(name="tiny", image_size=[width, height], source="tests"))
    ids = []
    for i in range(n):
        image = rng.integers(0, 40, (height, width, 3), dtype=np.uint8)
        x0, y0 = int(rng.integers(2, width // 2)), int(rng.integers(2, height // 2))
        x1, y1 = x0 + width // 3, y0 + height // 3
        rect = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)
        cx, cy, r = x1, y1, min(width, height) // 6
        angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        disc = np.stack([cx + r * np.cos(angles), cy + r * np.sin(angles)], 1).clip(
            0, [width - 1, height - 1]
        )
        image[y0 : y1 + 1, x0 : x1 + 1] = (200, 60, 60)
        yy, xx = np.mgrid[:height, :width]
        image[(xx - cx) ** 2 + (yy - cy) ** 2 <= r * r] = (60, 200, 200)
        doc = doc_from_polygons(
            [("large_wrap", rect), ("pinch", disc)], image_path="", height=height, width=width
        )
        d = np.full((height, width), 0.8, np.float32) if depth else None
        sample_id = f"img{i:03d}"
        write_sample(root, sample_id, image=image, depth=d, labels=doc)
        ids.append(sample_id)
    write_splits(root, random_split(ids, test_fraction=0.34, seed=seed))
    return root
