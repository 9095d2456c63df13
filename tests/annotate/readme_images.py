"""Make the README's picture sequence of the assisted flow (not a test; run by hand):

    python -m gtd.synth --out /tmp/annotate_docs_synth --n 1 --seed 0 --quiet
    python tests/annotate/readme_images.py /tmp/annotate_docs_synth docs/images

Copies image 000000 and its depth into a fresh folder (no labels), serves it, and drives
headless Chromium through: drag a box (Ctrl+B), the GrabCut polygon, a refining click, and the
depth blend view with the polygon duplicated as a second grasp type. Writes the four frames as
OUT/annotate_assist.gif and side by side, half size, as OUT/annotate_assist.png.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from PIL import Image

from tests.annotate.browser import CHROMIUM, CHROMIUM_ARGS
from tests.annotate.live_server import serving

BOX = ((118, 62), (262, 332))  # around the blue bottle of gtd-synth --seed 0, sample 000000
SCALE, OFFSET = 1.2, (6, 6)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("synth", type=Path, help="a gtd-synth folder holding sample 000000")
    p.add_argument("out", type=Path, help="folder for the pictures (docs/images)")
    args = p.parse_args()
    from playwright.sync_api import sync_playwright

    tmp = Path(tempfile.mkdtemp(prefix="annotate_docs_"))
    root = tmp / "photos"
    for sub in ("images", "depth"):
        (root / sub).mkdir(parents=True)
        shutil.copy(args.synth / sub / "000000.png", root / sub / "000000.png")
    shutil.copy(args.synth / "dataset.yaml", root / "dataset.yaml")
    from annotate.store import prepare_root

    prepare_root(root)
    shots = []
    with serving(root) as live, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1200, "height": 800})
        page.goto(live.url)
        page.evaluate("gtdAnnotate.ready")
        page.evaluate(f"gtdAnnotate.setView({SCALE}, {OFFSET[0]}, {OFFSET[1]})")

        def at(x: float, y: float) -> tuple[float, float]:
            q = page.evaluate(f"gtdAnnotate.imageToClient({x}, {y})")
            return q["x"], q["y"]

        rect = page.evaluate(
            "(() => { const r = document.getElementById('canvas').getBoundingClientRect();"
            " return {x: r.left, y: r.top, width: Math.min(r.width, 560), height: Math.min(r.height, 460)}; })()"
        )

        def shot(n: int) -> None:
            page.evaluate("gtdAnnotate.render()")
            path = tmp / f"frame_{n}.png"
            page.screenshot(path=str(path), clip=rect)
            shots.append(path)

        page.keyboard.press("3")  # power
        page.keyboard.press("Control+b")
        page.mouse.move(*at(*BOX[0]))
        page.mouse.down()
        page.mouse.move(*at(*BOX[1]), steps=8)
        shot(1)
        page.mouse.up()
        page.wait_for_function(
            "() => gtdAnnotate.state.shapes.length === 1 && !gtdAnnotate.state.assistPending"
        )
        shot(2)
        page.mouse.click(*at(190, 120))  # the bottle's shoulder: object
        page.keyboard.down("Shift")
        page.mouse.click(*at(160, 318))  # its shadow: background
        page.keyboard.up("Shift")
        page.wait_for_function(
            "() => !gtdAnnotate.state.assistPending && gtdAnnotate.state.assist.negative.length === 1"
        )
        shot(3)
        page.keyboard.press("Enter")
        page.keyboard.press("Control+d")  # the same region as small_wrap, a second grasp type
        page.keyboard.press("v")
        page.wait_for_function("() => gtdAnnotate.state.viewMode === 'depth'")
        page.keyboard.press("v")
        page.wait_for_function("() => gtdAnnotate.state.viewMode === 'blend'")
        page.evaluate("gtdAnnotate.flushSave()")
        shot(4)
        browser.close()
    frames = [Image.open(p).convert("RGB") for p in shots]
    w, h = frames[0].size
    strip = Image.new("RGB", (2 * w + 6, h // 2), (30, 31, 34))
    for k, f in enumerate(frames):
        strip.paste(f.resize((w // 2, h // 2), Image.Resampling.LANCZOS), (k * (w // 2 + 2), 0))
    strip.save(args.out / "annotate_assist.png", optimize=True)
    frames = [f.quantize(colors=128, method=Image.Quantize.MEDIANCUT) for f in frames]
    frames[0].save(
        args.out / "annotate_assist.gif",
        save_all=True,
        append_images=frames[1:],
        duration=[1200, 1600, 1600, 2200],
        loop=0,
        optimize=True,
    )
    shutil.rmtree(tmp, ignore_errors=True)
    for p in (args.out / "annotate_assist.gif", args.out / "annotate_assist.png"):
        print(f"{p}: {p.stat().st_size // 1024} KiB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
