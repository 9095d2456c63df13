"""Measure the assist on touching parts of one colour: GrabCut from a box (before) against GrabCut
with a prior (after): a grasp type's probability map, or a brush scribble.

    python bench/assist_priors.py [--frames 5] [--seed 0] [--out docs/results/annotate/assist_priors.txt]
    python bench/assist_priors.py --real --checkpoint CKPT [--index INDEX.yaml] [--out FILE]

Synthetic frames (the default) have exact masks: each holds two touching parts of the same
colour (a cup on its saucer, a pot and its lid, a bottle and its cap, a mug and its handle, a box
and its lid), with per-pixel noise, shading and a textured background; the parts are the ground
truth. `--real` runs on the real-photo set instead (`bench/real_photo_set/index.yaml`, its
`assist` list: 10 parts on 5 photos, each with the touching neighbour of a similar colour),
against the hand polygons, with the map from a real checkpoint (`models.load_predictor`, the map
of the part's first grasp type, thresholded at the checkpoint's threshold for it, as
`gtd-annotate --checkpoint` does). The box is the part's bounding box plus 4 pixels, as a person
drags it. Methods, each on every part:

  box            GrabCut from the box alone (before)
  box+click      the box and one positive click at the part's innermost pixel (before)
  map            the probability map thresholded at 0.5 in the box (the assist by type, before)
  map+grabcut    the map as GrabCut's prior (after; `"prior": "probs"`)
  scribble       the box and a brush scribble: one stroke along the part and one, marked as
                 background, along the touching part (after; `"scribble"`)

On synthetic frames the map is simulated, not a trained model's: the true mask smoothed
(Gaussian, sigma 3 px), shifted by 2 px, with Gaussian noise (sd 0.15) and a false blob of 0.6 on
the touching part, so that the map alone is imperfect in the way a small model's is. The click is
the part's innermost pixel; the scribble strokes run along each part's long axis. IoU is of the
returned polygon, rasterised as `gtd.masks` does, against the part's mask (exact, or the hand
polygon's); an assist that finds nothing counts 0.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import real_photo_set  # bench/real_photo_set.py: the index, photos and labels

from annotate import assist
from gtd.command import command
from gtd.errors import ConfigError
from gtd.io import atomic_write_text, read_image
from gtd.masks import rasterize_shape
from gtd.taxonomy import class_index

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
    """The part's bounding box (x, y, w, h) plus `margin` pixels, inside the image."""
    height, width = mask.shape
    ys, xs = np.nonzero(mask)
    x0, y0 = max(int(xs.min()) - margin, 0), max(int(ys.min()) - margin, 0)
    x1, y1 = min(int(xs.max()) + margin, width - 1), min(int(ys.max()) + margin, height - 1)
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
    blob = np.zeros(mask.shape, np.float32)
    cv2.circle(blob, (int(xs[k]), int(ys[k])), 10, 0.6, -1)
    p = np.maximum(p, blob * other)
    p = p + rng.normal(0, 0.15, p.shape).astype(np.float32)
    return np.clip(p, 0, 1)


def iou(points: np.ndarray, truth: np.ndarray) -> float:
    m = rasterize_shape(np.asarray(points, float), height=truth.shape[0], width=truth.shape[1])
    return float((m & truth).sum() / (m | truth).sum())


@dataclass(frozen=True)
class Case:
    """One part to outline: its image (H, W, 3) uint8, its mask and its neighbour's (H, W) bool,
    the grasp type's probability map (H, W) float32 and the threshold that goes with it."""

    where: str
    part: str
    grasp_type: str
    image: np.ndarray
    mask: np.ndarray
    other: np.ndarray
    prob: np.ndarray
    threshold: float


RADIUS = 3.0  # brush radius of the scribbles, pixels

METHODS: dict[str, Callable[[Case, tuple[int, int, int, int]], np.ndarray]] = {
    "box": lambda c, box: assist.grabcut_polygon(c.image, box),
    "box+click": lambda c, box: assist.grabcut_polygon(c.image, box, positive=[innermost(c.mask)]),
    "map": lambda c, box: assist.probs_polygon(c.prob, box, threshold=c.threshold),
    "map+grabcut": lambda c, box: assist.grabcut_polygon(
        c.image, box, prior=c.prob, prior_threshold=c.threshold
    ),
    "scribble": lambda c, box: assist.grabcut_polygon(
        c.image,
        box,
        fixed=assist.scribble_labels(
            [
                (RADIUS, False, axis_stroke(c.mask, RADIUS)),
                (RADIUS, True, axis_stroke(c.other, RADIUS)),
            ],
            height=c.mask.shape[0],
            width=c.mask.shape[1],
        ),
    ),
}


def synthetic_cases(frames: int, rng: np.random.Generator) -> Iterator[Case]:
    kinds = ["cup_saucer", "pot_lid", "bottle_cap", "mug_handle", "box_lid"]
    for f in range(frames):
        kind = kinds[f % len(kinds)]
        image, parts = frame(kind, rng)
        for j, mask in enumerate(parts):
            other = parts[1 - j]
            yield Case(
                f"{f}",
                f"{kind}:{'ab'[j]}",
                "simulated",
                image,
                mask,
                other,
                simulated_map(mask, other, rng),
                0.5,
            )


def part_shape(doc: dict[str, Any], name: str, *, source: Path) -> dict[str, Any]:
    """The first shape of the part whose `description` is `name` (its first grasp type).

    Raises:
        ConfigError: no such part.
    """
    for shape in doc["shapes"]:
        if shape.get("description") == name:
            return dict(shape)
    raise ConfigError(source, f"{doc['imagePath']}: no part {name!r} in its labels")


def real_cases(index_path: Path, checkpoint: Path) -> Iterator[Case]:
    """The index's `assist` parts with the checkpoint's maps.

    Raises:
        ConfigError: a photo that is not installed, a part that is not labelled.
    """
    from models import load_predictor

    predictor = load_predictor(checkpoint, device="cpu")
    index, photos = real_photo_set.read_index(index_path)
    by_id = {p.id: p for p in photos}
    probs: dict[str, np.ndarray] = {}
    for pair in index.get("assist") or []:
        photo = by_id[pair["photo"]]
        if photo.path is None:
            raise ConfigError(index_path, f"{photo.where} not found ({photo.install})")
        image = read_image(photo.path)
        h, w = image.shape[:2]
        doc = real_photo_set.label_document(photo, index_path, height=h, width=w)

        part, other = (
            part_shape(doc, pair[key], source=index_path) for key in ("part", "neighbour")
        )
        if photo.id not in probs:
            probs[photo.id] = predictor.probs(image)  # (6, H, W) float32
        k = class_index(part["label"])
        yield Case(
            photo.id,
            pair["part"],
            part["label"],
            image,
            rasterize_shape(np.asarray(part["points"]), height=h, width=w),
            rasterize_shape(np.asarray(other["points"]), height=h, width=w),
            probs[photo.id][k],
            float(predictor.thresholds[k]),
        )


def table(cases: Iterator[Case]) -> str:
    """One row per part (the map's grasp type and its peak inside the box, the IoU of every
    method) and the means."""
    rows = []
    scores: dict[str, list[float]] = {name: [] for name in METHODS}
    for case in cases:
        box = box_of(case.mask)
        x, y, w, h = box
        peak = float(case.prob[y : y + h, x : x + w].max())  # the map's best inside the box
        row = [case.where, case.part, case.grasp_type, f"{peak:.3f}"]
        for name, method in METHODS.items():
            try:
                value = iou(method(case, box), case.mask)
            except assist.AssistError:
                value = 0.0  # nothing found counts as no overlap
            scores[name].append(value)
            row.append(f"{value:.3f}")
        rows.append(row)
    header = ["frame", "part", "map of", "map peak", *METHODS]
    lines = ["  ".join(f"{h:>14}" for h in header)]
    lines += ["  ".join(f"{c:>14}" for c in row) for row in rows]
    lines.append(
        "  ".join(f"{c:>14}" for c in ["mean", f"{len(rows)} parts", "", ""])
        + "  "
        + "  ".join(f"{np.mean(v):>14.3f}" for v in scores.values())
    )
    return "\n".join(lines) + "\n"


@command
def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--real", action="store_true", help="the real-photo set's assist parts")
    parser.add_argument("--index", type=Path, default=real_photo_set.DEFAULT_INDEX)
    parser.add_argument(
        "--checkpoint", type=Path, help="with --real: the model whose map is the prior"
    )
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    if args.real:
        if args.checkpoint is None:
            parser.error("--real needs --checkpoint")
        text = table(real_cases(args.index, args.checkpoint))
        digest = hashlib.sha256(args.checkpoint.read_bytes()).hexdigest()
        cmd = (
            f"python bench/assist_priors.py --real --checkpoint {args.checkpoint}"
            f"\n# checkpoint sha256 {digest}"
        )
    else:
        text = table(synthetic_cases(args.frames, np.random.default_rng(args.seed)))
        cmd = f"python bench/assist_priors.py --frames {args.frames} --seed {args.seed}"
    print(text, end="")
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(args.out, f"$ {cmd}\n" + text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
