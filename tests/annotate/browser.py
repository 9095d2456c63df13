"""Driving the annotation page in headless Chromium (Debian's `chromium`, through Playwright):
launch options and small helpers shared by the page tests, the benchmark and the README pictures.

The tests set the view to 8 screen pixels per image pixel so that mouse clicks land on exact
image coordinates.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from gtd.io import read_raw
from gtd.masks import unpack_masks

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SCALE, OFFSET = 8, 20
# no brush stroke or assist request in flight, nothing unsaved, no save pending
SETTLED = (
    "() => { const s = gtdAnnotate.state;"
    " return !s.brushPending && !s.assistPending && !s.dirty && !s.saving && !s.saveTimer; }"
)


def open_page(page: Any, url: str) -> None:
    page.goto(url)
    page.evaluate("gtdAnnotate.ready")
    set_view(page)


def set_view(page: Any) -> None:
    page.evaluate(f"gtdAnnotate.setView({SCALE}, {OFFSET}, {OFFSET})")


def client(page: Any, x: float, y: float) -> tuple[float, float]:
    q = page.evaluate(f"gtdAnnotate.imageToClient({x}, {y})")
    return q["x"], q["y"]


def click(page: Any, x: float, y: float) -> None:
    page.mouse.click(*client(page, x, y))


def draw(page: Any, points: list[list[int]], *, close: str = "enter") -> None:
    """Draw a polygon by clicks; close with Enter, a click on the first point, or a double-click."""
    for x, y in points[:-1]:
        click(page, x, y)
    if close == "dblclick":
        page.mouse.dblclick(*client(page, *points[-1]))
        return
    click(page, *points[-1])
    if close == "enter":
        page.keyboard.press("Enter")
    else:
        click(page, *points[0])


def settle(page: Any) -> None:
    page.wait_for_function(SETTLED)


def state(page: Any, expr: str) -> Any:
    return page.evaluate(f"JSON.parse(JSON.stringify(gtdAnnotate.state.{expr}))")


def saved(root: Path, image_id: str = "img_a") -> dict[str, Any]:
    return json.loads((root / "labels" / f"{image_id}.json").read_text())


def mask_counts(root: Path, image_id: str = "img_a") -> tuple[np.ndarray, np.ndarray]:
    masks, _ = unpack_masks(read_raw(root / "masks" / f"{image_id}.png"))
    return masks.sum(axis=(1, 2)), masks
