"""The torch `Dataset` over a `gtd-v1` folder, and a `DataLoader` that keeps its errors named."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
from torch.utils.data import DataLoader as _TorchDataLoader
from torch.utils.data import Dataset, default_collate

from gtd.dataset import list_ids, read_info, read_sample, read_split
from gtd.errors import GtdError
from gtd.io import DatasetError
from gtd.taxonomy import NUM_CLASSES


class GTDSegmentation(Dataset[dict[str, Any]]):
    """Samples of a `gtd-v1` dataset, passed through `transforms`.

    Without transforms an item is the raw dict (`id`, `image` (H, W, 3) uint8, `depth` (H, W)
    float32 metres or None, `masks` (6, H, W) bool, `ignore` (H, W) bool); with
    `gtd.transforms.train_transforms`/`eval_transforms` it is tensors (`image` (C, H, W) float,
    `masks` (6, H, W) float, `ignore` (H, W) bool, `id`).

    Args:
        root: dataset folder.
        split: split name (`splits/NAME.txt`), or None for every image.
        transforms: callable on the sample dict.
        require_labels: refuse images with neither mask nor labels (else they count as all-negative).

    Raises:
        DatasetError: invalid dataset.yaml, missing split, or an empty selection.
    """

    def __init__(
        self,
        root: str | os.PathLike[str],
        *,
        split: str | None = "train",
        transforms: Callable[[dict[str, Any]], Any] | None = None,
        require_labels: bool = True,
    ) -> None:
        self.root = Path(root)
        self.info = read_info(self.root)
        self.ids = read_split(self.root, split) if split is not None else list_ids(self.root)
        if not self.ids:
            where = self.root / "splits" / f"{split}.txt" if split else self.root / "images"
            raise DatasetError(where, "no images in this selection")
        self.transforms = transforms
        self.require_labels = require_labels

    def __len__(self) -> int:
        return len(self.ids)

    def __getitem__(self, index: int) -> Any:
        sample_id = self.ids[index]
        s = read_sample(self.root, sample_id, info=self.info)
        h, w = s.image.shape[:2]
        if s.masks is None:
            if self.require_labels:
                raise DatasetError(
                    self.root / "masks" / f"{sample_id}.png", "no mask and no labels for this image"
                )
            s.masks, s.ignore = np.zeros((NUM_CLASSES, h, w), bool), np.zeros((h, w), bool)
        item = {
            "id": sample_id,
            "image": s.image,
            "depth": s.depth,
            "masks": s.masks,
            "ignore": s.ignore,
        }
        return self.transforms(item) if self.transforms is not None else item


class _Carried:
    """A `GtdError` raised in a DataLoader worker, carried to the main process as a value."""

    def __init__(self, error: GtdError) -> None:
        self.error = error


class _CarryErrors(Dataset[Any]):
    def __init__(self, dataset: Dataset[Any]) -> None:
        self.dataset = dataset

    def __len__(self) -> int:
        return len(self.dataset)  # type: ignore[arg-type]

    def __getitem__(self, index: int) -> Any:
        try:
            return self.dataset[index]
        except GtdError as e:  # pickled by GtdError.__reduce__, class and path intact
            return _Carried(e)


class _CarryCollate:
    def __init__(self, collate: Callable[[list[Any]], Any]) -> None:
        self.collate = collate

    def __call__(self, items: list[Any]) -> Any:
        for item in items:
            if isinstance(item, _Carried):
                return item
        return self.collate(items)


class DataLoader(_TorchDataLoader[Any]):
    """torch's `DataLoader`, but a `GtdError` raised by the dataset in a worker process reaches
    the caller as itself (same class, file and reason, so `@command` prints `error: FILE: reason`
    and exits 2), not as torch's "Caught DatasetError in DataLoader worker process 0".

    Options are keywords, as torch's; `source_dataset` is the dataset given (`dataset` is the
    wrapper that carries the errors).
    """

    def __init__(
        self,
        dataset: Dataset[Any],
        *,
        collate_fn: Callable[[list[Any]], Any] | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(
            _CarryErrors(dataset),
            collate_fn=_CarryCollate(collate_fn or default_collate),
            **kwargs,
        )
        self.source_dataset = dataset

    def __iter__(self) -> Iterator[Any]:  # type: ignore[override]
        for batch in super().__iter__():
            if isinstance(batch, _Carried):
                raise batch.error
            yield batch
