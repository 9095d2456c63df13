"""Bit-packed grasp-type masks and polygon rasterising that keeps overlaps.

Mask PNGs (`bitpacked-uint8-v1`) are uint8 (H, W): bit k is set where grasp type k applies
(k = 0..5 in taxonomy order), bit 7 marks ignored pixels. Polygon points are (x, y) = (col, row)
with pixel centres at integer coordinates, as in labelme JSON.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import cv2
import numpy as np
import PIL.Image
import PIL.ImageDraw
from scipy.spatial import cKDTree

from gtd.taxonomy import COLOURS, GRASP_TYPES, IGNORE_BIT, NUM_CLASSES, class_index

_LINE_WIDTH = 10  # labelme's width for line-like shapes
_POINT_RADIUS = 5  # labelme's point size
_MAX_ELLIPSE_RADIUS = 4096.0  # Pillow draws this one in under a millisecond, 2^20 in a minute


def pack_masks(masks: np.ndarray, *, ignore: np.ndarray | None = None) -> np.ndarray:
    """Pack (6, H, W) bool masks (and an optional (H, W) ignore mask) into (H, W) uint8.

    Raises:
        ValueError: wrong shapes.
    """
    if masks.ndim != 3 or masks.shape[0] != NUM_CLASSES:
        raise ValueError(f"masks must be ({NUM_CLASSES}, H, W), got {masks.shape}")
    bits = (1 << np.arange(NUM_CLASSES, dtype=np.uint8))[:, None, None]
    packed = (masks.astype(bool) * bits).sum(axis=0, dtype=np.uint8)
    if ignore is not None:
        if ignore.shape != masks.shape[1:]:
            raise ValueError(f"ignore must be {masks.shape[1:]}, got {ignore.shape}")
        packed |= ignore.astype(np.uint8) << IGNORE_BIT
    return packed


def unpack_masks(packed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unpack an (H, W) uint8 mask image into (6, H, W) bool masks and an (H, W) bool ignore mask.

    Raises:
        ValueError: not a 2-D uint8 array.
    """
    if packed.ndim != 2 or packed.dtype != np.uint8:
        raise ValueError(f"packed masks must be (H, W) uint8, got {packed.shape} {packed.dtype}")
    bits = np.arange(NUM_CLASSES, dtype=np.uint8)[:, None, None]
    masks = ((packed[None] >> bits) & 1).astype(bool)
    ignore = ((packed >> IGNORE_BIT) & 1).astype(bool)
    return masks, ignore


def rasterize_shape(
    points: np.ndarray, *, shape_type: str = "polygon", height: int, width: int
) -> np.ndarray:
    """Rasterise one labelme shape to an (H, W) bool mask, as labelme's `shape_to_mask` does.

    labelme draws with Pillow's ImageDraw, outline and fill, pixel centres at integer (x, y):
    polygons and rectangles include their boundary pixels, circles are the ellipse of the box
    centre +- radius, lines and line strips are 10 pixels wide (strips with round joints), a
    point is a disc of radius 5. `points` (which labelme does not rasterise) draws each point as
    a `point`. Drawn here with the same Pillow calls, so the pixels are labelme's.

    Args:
        points: (N, 2) float (x, y) vertices.
        shape_type: labelme shape type: polygon, rectangle (two opposite corners), circle
            (centre, a point on the rim), line, linestrip, point or points.

    Raises:
        ValueError: unknown shape type.
    """
    canvas = PIL.Image.new("1", (width, height), 0)
    draw = PIL.ImageDraw.Draw(canvas)
    xy = [(float(x), float(y)) for x, y in np.asarray(points, np.float64)]
    if shape_type == "polygon":
        draw.polygon(xy, fill=1, outline=1)
    elif shape_type == "rectangle":
        (x0, y0), (x1, y1) = xy[0], xy[1]
        draw.rectangle((min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)), fill=1, outline=1)
    elif shape_type == "circle":
        (cx, cy), (px, py) = xy[0], xy[1]
        _disc(draw, cx, cy, math.hypot(cx - px, cy - py))
    elif shape_type == "line":
        draw.line(xy, fill=1, width=_LINE_WIDTH)
    elif shape_type == "linestrip":
        draw.line(xy, fill=1, width=_LINE_WIDTH, joint="curve")
    elif shape_type in ("point", "points"):
        for cx, cy in xy:
            _disc(draw, cx, cy, _POINT_RADIUS)
    else:
        raise ValueError(f"cannot rasterise shape type {shape_type!r}")
    return np.array(canvas, dtype=bool)


def _disc(draw: PIL.ImageDraw.ImageDraw, cx: float, cy: float, radius: float) -> None:
    """Pillow's ellipse of the box centre +- radius; beyond `_MAX_ELLIPSE_RADIUS` (where
    Pillow's time grows with the square of the radius) a polygon within 0.25 px of it."""
    if radius <= _MAX_ELLIPSE_RADIUS:
        draw.ellipse((cx - radius, cy - radius, cx + radius, cy + radius), fill=1, outline=1)
        return
    n = math.ceil(math.pi / math.acos(1 - 0.25 / radius))  # sagitta of each side <= 0.25 px
    t = np.linspace(0, 2 * math.pi, n, endpoint=False)
    ring = np.stack([cx + radius * np.cos(t), cy + radius * np.sin(t)], axis=1)
    draw.polygon([(float(x), float(y)) for x, y in ring], fill=1, outline=1)


def masks_from_shapes(
    shapes: Iterable[tuple[str, np.ndarray, str]], *, height: int, width: int
) -> np.ndarray:
    """Rasterise labelled shapes into (6, H, W) bool masks, OR-ing each into its class.

    Unlike labelme's `shapes_to_label`, where the last shape wins, overlapping shapes of
    different grasp types all keep their pixels.

    Args:
        shapes: (label, points (N, 2) float (x, y), shape_type) triples; labels are grasp types.

    Raises:
        ValueError: a label that is not a grasp type, or an unknown shape type.
    """
    masks = np.zeros((NUM_CLASSES, height, width), bool)
    for label, points, shape_type in shapes:
        masks[class_index(label)] |= rasterize_shape(
            points, shape_type=shape_type, height=height, width=width
        )
    return masks


_DENSE_PAIRS = 1 << 20  # above this many vertex pairs, find the closest pair with a k-d tree


def _closest_pair(outer: np.ndarray, hole: np.ndarray) -> tuple[int, int]:
    """(i, j) minimising |outer[i] - hole[j]|, the first such pair in row-major order.

    Dense for small contours; a k-d tree bounds time and memory for long ones (a jagged mask
    can have contours of 10^5 vertices, whose dense distance matrix would take 80 GB).
    """
    if len(outer) * len(hole) <= _DENSE_PAIRS:
        d = ((outer[:, None, :] - hole[None, :, :]) ** 2).sum(-1)  # (N, M)
        i, j = np.unravel_index(int(np.argmin(d)), d.shape)
        return int(i), int(j)
    tree = cKDTree(outer)
    dist, _ = tree.query(hole)
    best = float(dist.min())
    candidates: list[tuple[float, int, int]] = []
    for hj in np.flatnonzero(dist <= best + 1e-6).tolist():
        for oi in tree.query_ball_point(hole[hj], best + 1e-6):
            candidates.append((float(((outer[oi] - hole[hj]) ** 2).sum()), int(oi), int(hj)))
    d2 = min(c[0] for c in candidates)
    _, oi, hj = min(c for c in candidates if c[0] == d2)
    return oi, hj


def _bridge(outer: np.ndarray, hole: np.ndarray) -> np.ndarray:
    """Splice `hole` into `outer` through their closest vertices (a zero-width "keyhole" cut)."""
    i, j = _closest_pair(outer, hole)
    return np.concatenate([outer[: i + 1], hole[j:], hole[: j + 1], outer[i:]])


def masks_to_polygons(
    masks: np.ndarray, *, epsilon: float = 1.0, min_area: float = 4.0, holes: bool = True
) -> list[tuple[str, np.ndarray]]:
    """Trace each grasp type's mask into polygons.

    labelme polygons cannot have holes, so each hole (a mug handle's opening, a bowl's inside)
    is joined to its outer contour by a zero-width cut; filling the polygon leaves the hole
    empty except for the one-pixel cut.

    Args:
        masks: (6, H, W) bool.
        epsilon: Douglas-Peucker tolerance in pixels (0 keeps every contour vertex).
        min_area: drop polygons and holes whose area in pixels is smaller.
        holes: keep holes through keyhole cuts; False fills them.

    Returns:
        (label, points (N, 2) float64 (x, y)) pairs, N >= 3, in taxonomy order.
    """
    mode = cv2.RETR_CCOMP if holes else cv2.RETR_EXTERNAL
    polygons: list[tuple[str, np.ndarray]] = []
    for name, mask in zip(GRASP_TYPES, masks, strict=True):
        contours, hierarchy = cv2.findContours(mask.astype(np.uint8), mode, cv2.CHAIN_APPROX_SIMPLE)
        if not contours:
            continue
        simplified = [cv2.approxPolyDP(c, epsilon, True) if epsilon > 0 else c for c in contours]
        parents = hierarchy[0][:, 3]
        for k, contour in enumerate(simplified):
            if parents[k] != -1 or len(contour) < 3 or cv2.contourArea(contour) < min_area:
                continue
            points = contour[:, 0, :].astype(np.float64)
            for h in np.flatnonzero(parents == k):
                hole = simplified[h]
                if len(hole) >= 3 and cv2.contourArea(hole) >= min_area:
                    points = _bridge(points, hole[:, 0, :].astype(np.float64))
            polygons.append((name, points))
    return polygons


def class_pixel_counts(masks: np.ndarray, *, ignore: np.ndarray | None = None) -> np.ndarray:
    """Count labelled pixels per grasp type, skipping ignored pixels. Returns (6,) int64."""
    valid = ~ignore if ignore is not None else np.ones(masks.shape[1:], bool)
    return np.array([(m & valid).sum() for m in masks], np.int64)


def overlay_masks(
    image: np.ndarray,
    masks: np.ndarray,
    *,
    alpha: float = 0.5,
    colours: Sequence[Sequence[int]] | None = None,
) -> np.ndarray:
    """Blend the grasp-type colours of `masks` (6, H, W) over `image` (H, W, 3) uint8; returns a new image."""
    palette = np.asarray(colours if colours is not None else COLOURS, np.float32)
    counts = masks.sum(axis=0, dtype=np.float32)
    colour_sum = np.tensordot(masks.astype(np.float32), palette, axes=(0, 0))  # (H, W, 3)
    labelled = counts > 0
    out = image.astype(np.float32)
    mean_colour = colour_sum[labelled] / counts[labelled, None]
    out[labelled] = (1 - alpha) * out[labelled] + alpha * mean_colour
    return np.clip(out + 0.5, 0, 255).astype(np.uint8)
