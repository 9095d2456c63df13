"""Benchmark: gtd-annotate with 1,000 polygons in headless Chromium, and assisted-polygon latency.

    python bench/bench_annotate.py [--polygons 1000] [--moves 40] [--repeats 5]

Page (Debian's chromium driven by Playwright, 1200x800 viewport, a 640x480 image):
  - time to render: openImage -> two animation frames, with 10 polygons (baseline) and with
    --polygons polygons, and the time of one full repaint of each; the ratio of the two;
  - frame time while dragging one vertex among --polygons polygons, with the cached layer (what
    the page does) and without it (every frame repaints everything, the page before this change),
    measured in this run; the ratio.
Server (POST /api/assist/ID over HTTP, a 640x480 image with one object, box 240x260 and the
whole image): median latency of GrabCut at the working size the server uses, against GrabCut
at full resolution measured in this run.

Numbers depend on the machine's load; only the ratios measured in one run compare.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from annotate import assist
from gtd.io import write_png
from tests.annotate.browser import CHROMIUM, CHROMIUM_ARGS
from tests.annotate.live_server import grid_doc, serving
from tests.tiny_data import make_image_dataset

HEIGHT, WIDTH = 480, 640


def _object_image() -> np.ndarray:
    rng = np.random.default_rng(0)
    image = np.clip(rng.normal(100, 18, (HEIGHT, WIDTH, 3)), 0, 255).astype(np.uint8)
    obj = np.zeros((HEIGHT, WIDTH), np.uint8)
    cv2.circle(obj, (320, 240), 100, 1, -1)
    cv2.rectangle(obj, (300, 100), (340, 150), 1, -1)
    image[obj > 0] = np.clip(rng.normal((200, 110, 60), 15, (int(obj.sum()), 3)), 0, 255)
    return image


def _page_numbers(root: Path, polygons: int, moves: int) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    out: dict[str, Any] = {}
    with serving(root, max_body=64 << 20) as live, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1200, "height": 800})
        page.goto(live.url)
        page.evaluate("gtdAnnotate.ready")
        for image_id in ("small", "big"):
            times = []
            frames = []
            for _ in range(3):
                r = page.evaluate(
                    """async (id) => {
                        const t0 = performance.now();
                        await gtdAnnotate.openImage(id);
                        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
                        const ms = performance.now() - t0;
                        gtdAnnotate.state.options.layerCache = false;
                        const t1 = performance.now();
                        gtdAnnotate.render();
                        const full = performance.now() - t1;
                        gtdAnnotate.state.options.layerCache = true;
                        return [ms, full];
                    }""",
                    image_id,
                )
                times.append(r[0])
                frames.append(r[1])
            out[f"open_{image_id}"] = statistics.median(times)
            out[f"full_{image_id}"] = statistics.median(frames)
        page.evaluate("gtdAnnotate.setView(1.5, 20, 20)")
        page.keyboard.press("e")
        for cached in (True, False):
            page.evaluate(f"gtdAnnotate.state.options.layerCache = {str(cached).lower()}")
            vertex = page.evaluate("gtdAnnotate.state.shapes[500].points[0]")

            def at(x: float, y: float) -> tuple[float, float]:
                q = page.evaluate(f"gtdAnnotate.imageToClient({x}, {y})")
                return q["x"], q["y"]

            page.mouse.click(*at(*vertex))
            page.evaluate(
                "Object.assign(gtdAnnotate.state.renderStats, {frames: 0, full: 0, maxMs: 0, totalMs: 0})"
            )
            page.mouse.move(*at(*vertex))
            page.mouse.down()
            for k in range(1, moves + 1):
                page.mouse.move(*at(vertex[0] + 0.3 * k, vertex[1] + 0.2 * k))
                page.wait_for_function(f"() => gtdAnnotate.state.renderStats.frames >= {k}")
            page.mouse.up()
            stats = page.evaluate("gtdAnnotate.state.renderStats")
            name = "cached" if cached else "uncached"
            out[f"drag_{name}_mean"] = stats["totalMs"] / stats["frames"]
            out[f"drag_{name}_max"] = stats["maxMs"]
            out[f"drag_{name}_full"] = stats["full"]
            out[f"drag_{name}_frames"] = stats["frames"]
            page.keyboard.press("Control+z")
        browser.close()
    return out


def _assist_numbers(root: Path, repeats: int) -> dict[str, float]:
    image = _object_image()
    out = {}
    boxes = {"box 240x260": [200, 90, 240, 260], "whole image": [0, 0, WIDTH - 1, HEIGHT - 1]}
    with serving(root) as live:
        for name, box in boxes.items():
            live.post_json("/api/assist/object", {"box": box})  # warm up
            times = []
            for _ in range(repeats):
                t = time.perf_counter()
                status, body = live.post_json("/api/assist/object", {"box": box})
                times.append(time.perf_counter() - t)
                assert status == 200, body
            out[f"{name} server"] = 1000 * statistics.median(times)
            clipped = assist.clip_box(box, height=HEIGHT, width=WIDTH)
            times = []
            for _ in range(repeats):
                t = time.perf_counter()
                assist.grabcut_polygon(image, clipped, work_size=10_000)
                times.append(time.perf_counter() - t)
            out[f"{name} full-res"] = 1000 * statistics.median(times)
            out[f"{name} points"] = len(body["points"])
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--polygons", type=int, default=1000)
    p.add_argument("--moves", type=int, default=40)
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args()
    if not Path(CHROMIUM).exists():
        print(f"{CHROMIUM} not found: install Debian's chromium", file=sys.stderr)
        return 2
    tmp = Path(tempfile.mkdtemp(prefix="bench_annotate_"))
    try:
        root = make_image_dataset(tmp / "ds", ids=("big", "object", "small"))
        write_png(root / "images" / "big.png", np.full((HEIGHT, WIDTH, 3), 128, np.uint8))
        write_png(root / "images" / "small.png", np.full((HEIGHT, WIDTH, 3), 128, np.uint8))
        write_png(root / "images" / "object.png", _object_image())
        for image_id, n in (("big", args.polygons), ("small", 10)):
            (root / "labels" / f"{image_id}.json").write_text(
                json.dumps(grid_doc(n, width=WIDTH, height=HEIGHT))
            )
        page = _page_numbers(root, args.polygons, args.moves)
        served = _assist_numbers(root, args.repeats)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    n = args.polygons
    print(f"page: headless Chromium, 1200x800, {WIDTH}x{HEIGHT} image (median of 3 opens)")
    print(
        f"  open + first render: 10 polygons {page['open_small']:.1f} ms, {n} polygons "
        f"{page['open_big']:.1f} ms (ratio {page['open_big'] / page['open_small']:.2f})"
    )
    print(
        f"  one full repaint:    10 polygons {page['full_small']:.2f} ms, {n} polygons "
        f"{page['full_big']:.2f} ms (ratio {page['full_big'] / max(page['full_small'], 1e-3):.1f})"
    )
    for name in ("cached", "uncached"):
        print(
            f"  drag a vertex among {n}, {name:>8} layer: {page[f'drag_{name}_frames']} frames, "
            f"mean {page[f'drag_{name}_mean']:.2f} ms, max {page[f'drag_{name}_max']:.2f} ms, "
            f"{page[f'drag_{name}_full']} full repaints"
        )
    print(
        f"  drag frame time uncached / cached = "
        f"{page['drag_uncached_mean'] / page['drag_cached_mean']:.1f}x"
    )
    print(f"assist (POST /api/assist over HTTP, {WIDTH}x{HEIGHT}, median of {args.repeats}):")
    for name in ("box 240x260", "whole image"):
        print(
            f"  {name}: {served[f'{name} server']:.0f} ms ({served[f'{name} points']:.0f} points); "
            f"GrabCut at full resolution {served[f'{name} full-res']:.0f} ms "
            f"(full-res / served {served[f'{name} full-res'] / served[f'{name} server']:.1f}x)"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
