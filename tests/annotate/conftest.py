"""Fixtures for the annotation tool: a tiny image dataset made in the test and a live server."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.annotate.live_server import Live, serving
from tests.tiny_data import make_image_dataset


@pytest.fixture
def dataset(tmp_path: Path) -> Path:
    return make_image_dataset(tmp_path / "ds")


@pytest.fixture
def live(dataset: Path) -> Iterator[Live]:
    with serving(dataset) as server:
        yield server
