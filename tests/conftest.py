"""Shared test setup (quiet, single-threaded, headless) and the shared fixtures.

- `tiny_dataset`: a fresh copy of the mask dataset (`tests.tiny_data.make_mask_dataset`: 5 train,
  4 val, 3 test images of 12x16, one test image 10x14), built once per session.
- `labelled_dataset`: a fresh copy of the labelme dataset (`make_tiny_dataset`, 6 images of
  32x24: 3 train, 1 val, 2 test), built once per session.
- `tiny_datasets`: the session cache behind both, for other sizes (`tiny_datasets.labelled(tmp,
  n=8)`).
- `checkpoint_factory`: `checkpoint_factory("best.pt", name=..., **options)` writes a tiny checkpoint into
  the test's folder (`tests.tiny_data.make_checkpoint`) and returns its path.

Tests that take more than about 10 s on one core are marked `slow`; `pytest -m "not slow"` is the
inner loop, CI runs everything (docs/development.md).
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("MPLBACKEND", "Agg")

import pytest
import torch

from tests.tiny_data import make_checkpoint, make_mask_dataset, make_tiny_dataset

torch.set_num_threads(1)


class TinyDatasets:
    """Datasets built once per session and handed out as fresh copies (tests may change them)."""

    def __init__(self, cache: Path) -> None:
        self.cache = cache
        self.built: dict[tuple[str, tuple[tuple[str, Any], ...]], Path] = {}

    def _copy(self, kind: str, make: Callable[..., Path], dest: Path, **kwargs: Any) -> Path:
        key = (kind, tuple(sorted(kwargs.items())))
        if key not in self.built:
            self.built[key] = make(self.cache / f"{kind}{len(self.built)}" / "data", **kwargs)
        shutil.copytree(self.built[key], dest)
        return dest

    def masks(self, dest: Path, **kwargs: Any) -> Path:
        """A copy of `make_mask_dataset(**kwargs)` at `dest`."""
        return self._copy("masks", make_mask_dataset, dest, **kwargs)

    def labelled(self, dest: Path, **kwargs: Any) -> Path:
        """A copy of `make_tiny_dataset(**kwargs)` at `dest`."""
        return self._copy("labelled", make_tiny_dataset, dest, **kwargs)


@pytest.fixture(scope="session")
def tiny_datasets(tmp_path_factory: pytest.TempPathFactory) -> TinyDatasets:
    return TinyDatasets(tmp_path_factory.mktemp("tiny-datasets"))


@pytest.fixture
def tiny_dataset(tiny_datasets: TinyDatasets, tmp_path: Path) -> Path:
    return tiny_datasets.masks(tmp_path / "data")


@pytest.fixture
def labelled_dataset(tiny_datasets: TinyDatasets, tmp_path: Path) -> Path:
    return tiny_datasets.labelled(tmp_path / "tiny", n=6, height=24, width=32)


@pytest.fixture
def checkpoint_factory(tmp_path: Path) -> Callable[..., Path]:
    def make(filename: str = "model.pt", /, **options: Any) -> Path:
        path = tmp_path / filename
        make_checkpoint(path, **options)
        return path

    return make


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Browser tests start Chromium (seconds each): they are slow too."""
    for item in items:
        if item.get_closest_marker("browser") is not None:
            item.add_marker(pytest.mark.slow)
