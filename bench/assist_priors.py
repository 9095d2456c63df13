"""Measure the assist on touching parts of one colour: GrabCut from a box (before) against GrabCut
with a prior (after): a grasp type's probability map, or a brush scribble.

    python bench/assist_priors.py [--frames 5] [--seed 0] [--out docs/results/annotate/assist_priors.txt]

No real photos with hand polygons are available here, so the frames are synthetic with exact
masks: each holds two touching parts of the same colour (a cup on its saucer, a pot and its lid,
a bottle and its cap, a mug and its handle, a box and its lid), with per-pixel noise, shading and
a textured background; the parts are the ground truth. The box is the part's bounding box plus
4 pixels, as a person drags it. Methods, each on every part (10 parts on 5 frames):

  box            GrabCut from the box alone (before)
  box+click      the box and one positive click at the part's innermost pixel (before)
  map            the probability map thresholded at 0.5 in the box (the assist by type, before)
  map+grabcut    the map as GrabCut's prior (after; `"prior": "probs"`)
  scribble       the box and a brush scribble: one stroke along the part and one, marked as
                 background, along the touching part (after; `"scribble"`)

The map is simulated, not a trained model's: the true mask smoothed (Gaussian, sigma 3 px), shifted
by 2 px, with Gaussian noise (sd 0.15) and a false blob of 0.6 on the touching part, so that the map
alone is imperfect in the way a small model's is. IoU is of the returned polygon, rasterised as
`gtd.masks` does, against the part's exact mask.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from annotate import assist
from gtd.masks import rasterize_shape

H, W = 240, 320


def textured_background(rng: np.random.Generator) -> np.ndarray:
    base = rng.uniform(90, 170, 3)
    noise = cv2.GaussianBlur(rng.normal(0, 25, (H, W)).astype(np.float32), (0, 0), 6)
    image = base[None, None, :] + noise[..., None] + rng.normal(0, 6, (H, W, 3))
    return image


def paint(
    image: np.ndarray, mask: np.ndarray, colour: np.ndarray, rng: np.random.Generator
) -> None:
    # One colour for both parts; a vertical shading and pixel noise, as under a lamp.
    yy = np.linspace(-1, 1, H)[:, None, None]
    shaded = colour[None, None, :] * (1 - 0.12 * yy) + rng.normal(0, 7, (H, W, 3))
    image[mask] = shaded[mask]


def frame(kind: str, rng: np.random.Generator) -> tuple[np.ndarray, list[np.ndarray]]:
    """(image (H, W, 3) uint8, [part masks (H, W) bool]) of one two-part object."""
    a = np.zeros((H, W), np.uint8)
    b = np.zeros((H, W), np.uint8)
    cx, cy = W // 2 + int(rng.integers(-20, 20)), H // 2 + int(rng.integers(-10, 10))
    if kind == "cup_saucer":
        cv2.ellipse(b, (cx, cy + 45), (95, 22), 0, 0, 360, 1, -1)
        cv2.rectangle(a, (cx - 38, cy - 45), (cx + 38, cy + 40), 1, -1)
    elif kind == "pot_lid":
        cv2.rectangle(a, (cx - 70, cy - 20), (cx + 70, cy + 70), 1, -1)
        cv2.ellipse(b, (cx, cy - 22), (78, 16), 0, 180, 360, 1, -1)
        cv2.rectangle(b, (cx - 78, cy - 24), (cx + 78, cy - 20), 1, -1)
    elif kind == "bottle_cap":
        cv2.rectangle(a, (cx - 30, cy - 40), (cx + 30, cy + 95), 1, -1)
        cv2.rectangle(b, (cx - 16, cy - 75), (cx + 16, cy - 40), 1, -1)
    elif kind == "mug_handle":
        cv2.rectangle(a, (cx - 45, cy - 50), (cx + 35, cy + 55), 1, -1)
        cv2.ellipse(b, (cx + 35, cy), (32, 34), 0, -90, 90, 1, 14)
    else:  # box_lid
        cv2.rectangle(a, (cx - 85, cy - 15), (cx + 85, cy + 75), 1, -1)
        cv2.rectangle(b, (cx - 92, cy - 45), (cx + 92, cy - 15), 1, -1)
    b[a > 0] = 0
    image = textured_background(rng)
    colour = rng.uniform(40, 230, 3)
    paint(image, (a | b) > 0, colour, rng)
    return np.clip(image, 0, 255).astype(np.uint8), [a.astype(bool), b.astype(bool)]


def box_of(mask: np.ndarray, margin: int = 4) -> tuple[int, int, int, int]:
    ys, xs = np.nonzero(mask)
    x0, y0 = max(int(xs.min()) - margin, 0), max(int(ys.min()) - margin, 0)
    x1, y1 = min(int(xs.max()) + margin, W - 1), min(int(ys.max()) + margin, H - 1)
    return x0, y0, x1 - x0 + 1, y1 - y0 + 1


def innermost(mask: np.ndarray) -> tuple[float, float]:
    d = cv2.distanceTransform(mask.astype(np.uint8), cv2.DIST_L2, 5)
    y, x = np.unravel_index(int(np.argmax(d)), d.shape)
    return float(x), float(y)


def axis_stroke(mask: np.ndarray, radius: float) -> np.ndarray:
    """A stroke (M, 2) (x, y) along the part's long axis, kept inside the part."""
    inner = cv2.erode(mask.astype(np.uint8), np.ones((2 * int(radius) + 3,) * 2, np.uint8)) > 0
    if not inner.any():
        inner = mask
    ys, xs = np.nonzero(inner)
    horizontal = xs.max() - xs.min() >= ys.max() - ys.min()
    cx, cy = innermost(inner)
    if horizontal:
        row = xs[ys == int(cy)]
        pts = [(float(row.min()), cy), (float(row.max()), cy)]
    else:
        col = ys[xs == int(cx)]
        pts = [(cx, float(col.min())), (cx, float(col.max()))]
    return np.array(pts, np.float64)


def simulated_map(mask: np.ndarray, other: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    p = cv2.GaussianBlur(mask.astype(np.float32), (0, 0), 3)
    p = np.roll(p, (2, 2), axis=(0, 1))
    ys, xs = np.nonzero(other)
    k = int(rng.integers(len(xs)))
    blob = np.zeros((H, W), np.float32)
    cv2.circle(blob, (int(xs[k]), int(ys[k])), 10, 0.6, -1)
    p = np.maximum(p, blob * other)
    p = p + rng.normal(0, 0.15, p.shape).astype(np.float32)
    return np.clip(p, 0, 1)


def iou(points: np.ndarray, truth: np.ndarray) -> float:
    m = rasterize_shape(np.asarray(points, float), height=H, width=W)
    return float((m & truth).sum() / (m | truth).sum())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    kinds = ["cup_saucer", "pot_lid", "bottle_cap", "mug_handle", "box_lid"]
    radius = 3.0
    methods: dict[str, Callable[..., np.ndarray]] = {
        "box": lambda im, box, m, o, p: assist.grabcut_polygon(im, box),
        "box+click": lambda im, box, m, o, p: assist.grabcut_polygon(
            im, box, positive=[innermost(m)]
        ),
        "map": lambda im, box, m, o, p: assist.probs_polygon(p, box, threshold=0.5),
        "map+grabcut": lambda im, box, m, o, p: assist.grabcut_polygon(
            im, box, prior=p, prior_threshold=0.5
        ),
        "scribble": lambda im, box, m, o, p: assist.grabcut_polygon(
            im,
            box,
            fixed=assist.scribble_labels(
                [(radius, False, axis_stroke(m, radius)), (radius, True, axis_stroke(o, radius))],
                height=H,
                width=W,
            ),
        ),
    }
    rows = []
    scores: dict[str, list[float]] = {name: [] for name in methods}
    for f in range(args.frames):
        kind = kinds[f % len(kinds)]
        image, parts = frame(kind, rng)
        for j, mask in enumerate(parts):
            other = parts[1 - j]
            prob = simulated_map(mask, other, rng)
            box = box_of(mask)
            row = [f"{f}", f"{kind}:{'ab'[j]}"]
            for name, method in methods.items():
                try:
                    value = iou(method(image, box, mask, other, prob), mask)
                except assist.AssistError:
                    value = 0.0  # nothing found counts as no overlap
                scores[name].append(value)
                row.append(f"{value:.3f}")
            rows.append(row)
    header = ["frame", "part", *methods]
    lines = ["  ".join(f"{h:>12}" for h in header)]
    lines += ["  ".join(f"{c:>12}" for c in row) for row in rows]
    lines.append(
        "  ".join(f"{c:>12}" for c in ["mean", f"{len(rows)} parts"])
        + "  "
        + "  ".join(f"{np.mean(v):>12.3f}" for v in scores.values())
    )
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(
            f"$ python bench/assist_priors.py --frames {args.frames} --seed {args.seed}\n" + text
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
