"""Fixtures for the eval tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.tiny_data import make_mask_dataset


@pytest.fixture
def tiny_dataset(tmp_path: Path) -> Path:
    return make_mask_dataset(tmp_path / "data")
