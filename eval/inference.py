"""Batched inference over a dataset split, and reading another system's saved predictions, feeding
metric accumulators (`MultiLabelMeter`, `ThresholdSweep`, anything with `update(probs, target,
ignore)`).

A model is a `models.Predictor` (a checkpoint or an export folder): batches are normalised by the
dataset's `ToTensor` exactly as `Predictor.preprocess` does, and run through
`Predictor.probs_batch` at the predictor's size rule (default: the size it was trained at).
Metrics are computed at the labels' own resolution: the network's output is resized back to each
image's size (PyTorch: the logits, before the sigmoid), so results do not depend on the inference
size's rounding of thin masks.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
from torch.utils.data import Dataset
from tqdm import tqdm

from gtd.data import DataLoader, GTDSegmentation
from gtd.dataset import read_split
from gtd.errors import ConfigError
from gtd.io import DatasetError, read_json, read_npy, read_npy_header, read_raw
from gtd.masks import unpack_masks
from gtd.taxonomy import NUM_CLASSES
from gtd.transforms import eval_transforms
from models.predictor import Predictor, Size

__all__ = [
    "PredictionSet",
    "Sink",
    "evaluate_model",
    "evaluate_predictions",
    "find_prediction_file",
    "object_set_groups",
    "read_prediction",
    "validation_ids",
]


class Sink(Protocol):
    """An accumulator fed with batches."""

    def update(
        self, probs: torch.Tensor, target: torch.Tensor, ignore: torch.Tensor | None = None
    ) -> None: ...


def _as_list(batch: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return batch


def _groups(items: Sequence[dict[str, Any]], key: str) -> Iterable[list[dict[str, Any]]]:
    """Consecutive runs of items whose `key` tensors share a shape (so they stack into a batch)."""
    run: list[dict[str, Any]] = []
    for item in items:
        if run and tuple(item[key].shape) != tuple(run[0][key].shape):
            yield run
            run = []
        run.append(item)
    if run:
        yield run


def _batches(
    dataset: Dataset[Any],
    *,
    batch_size: int,
    workers: int,
    device: torch.device,
    desc: str,
    progress: bool | None,
) -> Iterable[list[dict[str, Any]]]:
    """Batches of `dataset` in order (lists of items, not collated), behind a tqdm bar."""
    if batch_size < 1:
        raise ConfigError(f"batch size must be at least 1; got {batch_size}")
    loader = DataLoader(
        dataset,
        batch_size=batch_size,
        shuffle=False,
        num_workers=workers,
        collate_fn=_as_list,
        pin_memory=device.type == "cuda",
        persistent_workers=False,
    )
    return tqdm(loader, desc=desc, unit="batch", disable=None if progress is None else not progress)


def evaluate_model(
    predictor: Predictor,
    root: str | os.PathLike[str],
    sinks: Sequence[Sink],
    *,
    split: str | None = "test",
    ids: Sequence[str] | None = None,
    size: Size = "trained",
    batch_size: int = 4,
    workers: int = 0,
    progress: bool | None = None,
    desc: str = "eval",
) -> int:
    """Run a model over a split in batches and feed every sink.

    Args:
        predictor: `models.load_predictor`'s model (its normalisation, channels and device).
        root: `gtd-v1` dataset folder.
        sinks: accumulators updated with (probs, masks, ignore) at label resolution.
        split: split name; ignored when `ids` is given.
        ids: explicit sample IDs (e.g. a validation subset).
        size: network input size: "trained" (default), "native" (each image's own) or (h, w).
        batch_size: images per forward pass (same-size images are batched together).
        workers: DataLoader worker processes.
        progress: tqdm bar; None shows it only on a terminal.
        desc: progress bar label.

    Returns:
        number of images evaluated.

    Raises:
        DatasetError: an invalid dataset, split or sample file.
    """
    device = torch.device(predictor.device)
    transforms = eval_transforms(
        None, normalization=predictor.normalization, use_depth=predictor.in_channels == 4
    )
    dataset = GTDSegmentation(root, split=None if ids is not None else split, transforms=transforms)
    if ids is not None:
        if not ids:
            raise DatasetError(root, "no images selected")
        dataset.ids = list(ids)
    count = 0
    for batch in _batches(
        dataset, batch_size=batch_size, workers=workers, device=device, desc=desc, progress=progress
    ):
        for group in _groups(batch, "image"):
            images = torch.stack([it["image"] for it in group]).to(device, non_blocking=True)
            # Images are at full resolution here (read_sample checks masks match), so the
            # network output is resized back to the image size.
            probs = predictor.probs_batch(images, size=size)  # (B, 6, H, W)
            masks = torch.stack([it["masks"] for it in group]).to(device, non_blocking=True)
            ignore = torch.stack([it["ignore"] for it in group]).to(device, non_blocking=True)
            for sink in sinks:
                sink.update(probs, masks, ignore)
            count += len(group)
    return count


def find_prediction_file(pred_dir: str | os.PathLike[str], sample_id: str) -> Path | None:
    """`DIR/ID.npy` (probabilities) if present, else `DIR/ID.png` (bit-packed masks), else
    gtd-predict's `DIR/ID/probs.npy` or `DIR/ID/masks.png`, else None."""
    folder = Path(pred_dir)
    for path in (
        folder / f"{sample_id}.npy",
        folder / f"{sample_id}.png",
        folder / sample_id / "probs.npy",
        folder / sample_id / "masks.png",
    ):
        if path.is_file():
            return path
    return None


def read_prediction(path: str | os.PathLike[str], *, shape: tuple[int, int]) -> np.ndarray:
    """Read one saved prediction as probabilities.

    Args:
        path: `ID.npy` holding float (6, H, W) probabilities in [0, 1], or `ID.png` holding uint8
            bit-packed masks as in the dataset format (bit k = type k; read as 0/1 probabilities).
        shape: (H, W) the ground truth has.

    Returns:
        (6, H, W) float32.

    Raises:
        DatasetError: unreadable file, wrong shape or dtype, NaN or values outside [0, 1].
    """
    path = Path(path)
    if path.suffix == ".npy":
        declared, dtype, _, _ = read_npy_header(path)  # nothing is allocated before the checks
        if not np.issubdtype(dtype, np.floating):
            raise DatasetError(path, f"probabilities must be float32, got {dtype}")
        if declared != (NUM_CLASSES, *shape):
            raise DatasetError(
                path, f"shape {declared} does not match the ground truth's {(NUM_CLASSES, *shape)}"
            )
        arr = read_npy(path, shape=declared, what="prediction")
        probs = arr.astype(np.float32, copy=False)
        if np.isnan(probs).any():
            raise DatasetError(path, f"{int(np.isnan(probs).sum())} NaN probabilities")
        if probs.min() < 0 or probs.max() > 1:
            raise DatasetError(
                path,
                f"values must be probabilities in [0, 1] (apply a sigmoid); got {probs.min():.4g}..{probs.max():.4g}",
            )
        return probs
    packed = read_raw(path)
    if packed.ndim != 2 or packed.dtype != np.uint8:
        raise DatasetError(
            path, f"mask PNG must be single-channel 8-bit, got {packed.shape} {packed.dtype}"
        )
    if packed.shape != shape:
        raise DatasetError(path, f"size {packed.shape} does not match the ground truth's {shape}")
    masks, _ = unpack_masks(packed)
    return masks.astype(np.float32)


class PredictionSet(Dataset[dict[str, Any]]):
    """Ground truth of a split paired with another system's saved predictions.

    Items: `probs` (6, H, W) float32 tensor, `masks` (6, H, W) bool, `ignore` (H, W) bool, `id`.

    Raises:
        DatasetError: a missing prediction for an ID of the split (all such IDs are counted in the
            message), or an invalid dataset.
    """

    def __init__(
        self,
        pred_dir: str | os.PathLike[str],
        root: str | os.PathLike[str],
        *,
        split: str | None = "test",
        ids: Sequence[str] | None = None,
    ) -> None:
        self.pred_dir = Path(pred_dir)
        if not self.pred_dir.is_dir():
            raise DatasetError(self.pred_dir, "predictions folder not found")
        self.data = GTDSegmentation(root, split=None if ids is not None else split, transforms=None)
        if ids is not None:
            if not ids:
                raise DatasetError(root, "no images selected")
            self.data.ids = list(ids)
        self.files: list[Path] = []
        missing: list[str] = []
        for sample_id in self.data.ids:
            found = find_prediction_file(self.pred_dir, sample_id)
            if found is None:
                missing.append(sample_id)
            else:
                self.files.append(found)
        if missing:
            raise DatasetError(
                self.pred_dir,
                f"no prediction (ID.npy or ID.png) for {len(missing)} of {len(self.data.ids)} images, "
                f"e.g. {missing[0]!r}",
            )

    def __len__(self) -> int:
        return len(self.data)

    def __getitem__(self, index: int) -> dict[str, Any]:
        item = self.data[index]
        probs = read_prediction(self.files[index], shape=item["masks"].shape[1:])
        return {
            "id": item["id"],
            "probs": torch.from_numpy(probs),
            "masks": torch.from_numpy(item["masks"]),
            "ignore": torch.from_numpy(item["ignore"]),
        }


def evaluate_predictions(
    dataset: PredictionSet,
    sinks: Sequence[Sink],
    *,
    batch_size: int = 8,
    workers: int = 0,
    progress: bool | None = None,
    desc: str = "predictions",
) -> int:
    """Feed saved predictions and their ground truth to every sink; returns the image count."""
    device = torch.device("cpu")
    count = 0
    for batch in _batches(
        dataset, batch_size=batch_size, workers=workers, device=device, desc=desc, progress=progress
    ):
        for group in _groups(batch, "probs"):
            probs = torch.stack([it["probs"] for it in group])
            masks = torch.stack([it["masks"] for it in group])
            ignore = torch.stack([it["ignore"] for it in group])
            for sink in sinks:
                sink.update(probs, masks, ignore)
            count += len(group)
    return count


def validation_ids(
    root: str | os.PathLike[str], *, split: str = "train", limit: int | None = 200, seed: int = 0
) -> list[str]:
    """A seeded random subset (at most `limit` IDs, sorted) of a split, for choosing thresholds."""
    ids = read_split(root, split)
    if not ids:
        raise DatasetError(Path(root) / "splits" / f"{split}.txt", "split is empty")
    if limit is not None and len(ids) > limit:
        order = np.random.default_rng(seed).permutation(len(ids))[:limit]
        ids = sorted(ids[i] for i in order)
    return list(ids)


def object_set_groups(root: str | os.PathLike[str], *, split: str) -> dict[str, list[str]]:
    """The sample IDs of a split by the object set each image shows, from the per-image scene
    record `gtd-synth` writes (labels/ID.json: `gtd_synth.object_set`).

    Returns:
        {set name: IDs} in set-name order; {} when no image of the split records its set (a
        dataset from elsewhere, or from a `gtd-synth` that did not record it). Images without a
        record then count as "unknown".

    Raises:
        DatasetError: a missing split or an unreadable label file.
    """
    groups: dict[str, list[str]] = {}
    recorded = False
    for sample_id in read_split(root, split):
        path = Path(root) / "labels" / f"{sample_id}.json"
        name = None
        if path.is_file():
            doc = read_json(path)
            record = doc.get("gtd_synth") if isinstance(doc, dict) else None
            name = record.get("object_set") if isinstance(record, dict) else None
        recorded = recorded or isinstance(name, str)
        groups.setdefault(name if isinstance(name, str) else "unknown", []).append(sample_id)
    return dict(sorted(groups.items())) if recorded else {}
