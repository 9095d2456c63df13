"""Fixtures for the eval tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.eval.tiny_data import make_dataset


@pytest.fixture
def tiny_dataset(tmp_path: Path) -> Path:
    return make_dataset(tmp_path / "data")
