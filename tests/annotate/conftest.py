"""Fixtures for the annotation tool: a tiny image dataset made in the test, a live server, and one
headless Chromium per test module."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.annotate.browser import CHROMIUM, CHROMIUM_ARGS
from tests.annotate.live_server import Live, serving
from tests.tiny_data import make_image_dataset


@pytest.fixture
def dataset(tmp_path: Path) -> Path:
    return make_image_dataset(tmp_path / "ds")


@pytest.fixture
def live(dataset: Path) -> Iterator[Live]:
    with serving(dataset) as server:
        yield server


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian's chromium is not installed (apt-get install -y chromium)")
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="playwright is not installed (pip install playwright)"
    )
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield browser
        browser.close()
