"""Tiny datasets written in the test (the repository holds no data files), one module for all tests.

- `make_tiny_dataset`: labelme polygons (an overlapping rectangle and disc) over noise, with depth;
  a tiny model learns it in a few steps (training, the torch dataset, `gtd-data`).
- `make_mask_dataset`: masks written directly, image colours encoding them, an ignore strip and one
  odd-sized test image (evaluation).
- `make_image_dataset`: unlabelled images, as `gtd-annotate` starts from (annotation).
- `make_checkpoint`: the one checkpoint factory (a tiny network saved as gtd-train saves it).
- `load_bench`: a `bench/` script imported as a module, for the tests of the bench scripts.

`tests/conftest.py` turns them into fixtures: `tiny_dataset`, `labelled_dataset` (fresh copies of
datasets built once per session) and `checkpoint_factory`.
"""

from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gtd.dataset import DatasetInfo, create_dataset, random_split, write_sample, write_splits
from gtd.io import write_png
from gtd.labelme import doc_from_polygons

if TYPE_CHECKING:
    from torch import nn


def make_tiny_dataset(
    root: str | os.PathLike[str],
    *,
    n: int = 6,
    height: int = 48,
    width: int = 64,
    seed: int = 0,
    depth: bool = True,
) -> Path:
    """Write a small labelled gtd-v1 dataset of random overlapping polygons; returns its root.

    Each image gets a bright rectangle (large_wrap) and a disc (pinch) that partly overlap, on
    a dark noisy background, so a tiny model can learn it in a few steps.
    """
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


MASK_TRAIN_IDS = [f"tr{i}" for i in range(5)]
MASK_TEST_IDS = ["te0", "te1", "te2"]
MASK_VAL_IDS = ["va0", "va1", "va2", "va3"]


def _mask_sample(
    rng: np.random.Generator, h: int, w: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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


def make_mask_dataset(root: Path, *, seed: int = 0, odd_size_test: bool = True) -> Path:
    """Write a tiny dataset: 5 train, 4 val and 3 test images of 12x16 (one test image 10x14)."""
    rng = np.random.default_rng(seed)
    create_dataset(root, DatasetInfo(name="tiny"))
    for sid in MASK_TRAIN_IDS + MASK_TEST_IDS + MASK_VAL_IDS:
        h, w = (10, 14) if (odd_size_test and sid == "te2") else (12, 16)
        image, masks, ignore = _mask_sample(rng, h, w)
        write_sample(root, sid, image=image, masks=masks, ignore=ignore)
    write_splits(root, {"train": MASK_TRAIN_IDS, "val": MASK_VAL_IDS, "test": MASK_TEST_IDS})
    return root


IMAGE_HEIGHT, IMAGE_WIDTH = 60, 80


def make_image(seed: int, *, height: int = IMAGE_HEIGHT, width: int = IMAGE_WIDTH) -> np.ndarray:
    """A small RGB image: a smooth gradient with some seeded noise, (H, W, 3) uint8."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:height, 0:width]
    base = np.stack(
        [xx * 255 // max(width - 1, 1), yy * 255 // max(height - 1, 1), np.full_like(xx, 90)], -1
    )
    return np.clip(base + rng.integers(-20, 20, base.shape), 0, 255).astype(np.uint8)


def make_image_dataset(folder: Path, ids: tuple[str, ...] = ("img_a", "img_b", "img_c")) -> Path:
    """Write a folder of unlabelled PNG images (in images/) and turn it into a gtd-v1 dataset the way
    `gtd-annotate` does (`annotate.server.prepare_root`)."""
    from annotate.server import prepare_root  # only the annotation tests need it

    (folder / "images").mkdir(parents=True)
    for i, image_id in enumerate(ids):
        write_png(folder / "images" / f"{image_id}.png", make_image(i))
    root, _ = prepare_root(folder)
    return root


def png_size_bomb(width: int, height: int, *, rows: int = 1) -> bytes:
    """A PNG whose header claims `width` x `height` 8-bit grey pixels but whose data is a real
    zlib stream of zeros for the first `rows` rows only: what a size bomb looks like before
    decoding (enough for a decoder to start allocating)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data))
            + kind
            + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
        )

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    idat = zlib.compress(b"\x00" * ((width + 1) * rows), 9)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat) + chunk(b"IEND", b"")


FAST_MODEL = "lraspp_mobilenet_v3"
"""The network the tests build: the smallest registered one."""


def make_checkpoint(
    path: str | os.PathLike[str],
    *,
    name: str = FAST_MODEL,
    in_channels: int = 3,
    seed: int | None = 0,
    model_kwargs: dict[str, Any] | None = None,
    spread_logits: bool = False,
    randomize_batchnorm: bool = False,
    **save_kwargs: Any,
) -> nn.Module:
    """Build a tiny network with seeded random weights, save it as gtd-train does; returns it (eval mode).

    Args:
        path: the checkpoint file to write.
        name: a registered model name.
        in_channels: 3 (RGB) or 4 (RGB-D).
        seed: torch's seed for the weights (None: leave the global generator as it is).
        model_kwargs: stored builder options (default: `in_channels` when it is not 3).
        spread_logits: scale the 6-channel head so probabilities cover [0, 1] (random heads give
            logits near 0, where float32 hides small errors: parity and size tests need this).
        randomize_batchnorm: give BatchNorm non-trivial running means (export parity tests).
        **save_kwargs: passed to `models.save_checkpoint` (thresholds, input_size, config ...).
    """
    import torch
    from torch import nn

    from models import build_model, save_checkpoint

    if seed is not None:
        torch.manual_seed(seed)
    model = build_model(name, in_channels=in_channels)
    for m in model.modules():
        if randomize_batchnorm and isinstance(m, nn.BatchNorm2d):
            assert m.running_mean is not None
            m.running_mean.normal_(0, 0.1)
        if spread_logits and isinstance(m, nn.Conv2d) and m.out_channels == 6:
            m.weight.data.mul_(20)
    if model_kwargs is None:
        model_kwargs = {} if in_channels == 3 else {"in_channels": in_channels}
    save_checkpoint(
        path, model=model.eval(), model_name=name, model_kwargs=model_kwargs, **save_kwargs
    )
    return model


BENCH = Path(__file__).resolve().parents[1] / "bench"


def load_bench(name: str) -> Any:
    """The script `bench/NAME.py` imported as module NAME (bench/ is scripts, not a package)."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module
