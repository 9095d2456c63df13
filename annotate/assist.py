"""Pixel work behind the annotation page: assisted polygons (GrabCut or a grasp type's
probability map inside a box), brush edits traced back to polygons, and a colour-mapped depth view.

Everything here is a pure function from arrays to arrays and runs offline: OpenCV's GrabCut
needs no weights. Points are (x, y) image coordinates with pixel centres at integers, the
convention of `gtd.masks`, so a returned polygon rasterises back to the pixels it outlines.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from gtd import roi
from gtd.errors import GtdError
from gtd.masks import masks_to_polygons, rasterize_shape
from gtd.taxonomy import NUM_CLASSES

Box = tuple[int, int, int, int]
"""(x, y, w, h) in whole pixels, inside the image."""

MAX_POINTS = 40
"""Assisted polygons are simplified until they have at most this many vertices."""


WORK_SIZE = 200
"""GrabCut runs on crops at most this many pixels on their longer side (scaled down if larger)."""


NOTHING_FOUND = (
    "nothing was found in the box: add a positive click on the object (or draw a larger box)"
)


class AssistError(ValueError):
    """No object could be found (empty result, degenerate box); the message says why."""


def clip_box(box: Sequence[float], *, height: int, width: int) -> Box:
    """Clip a client's float (x, y, w, h) box to the image by `gtd.roi.clip_roi`'s rule.

    A box dragged up or left (negative w or h) is turned round first.

    Raises:
        AssistError: the box is not 4 finite numbers or covers less than 2x2 pixels of the image.
    """
    try:
        x, y, w, h = (float(v) for v in box)
        turned = (min(x, x + w), min(y, y + h), abs(w), abs(h))
        return roi.clip_roi(turned, (height, width), min_size=2)
    except (TypeError, ValueError, GtdError):
        raise AssistError("the box must be at least 2x2 pixels inside the image") from None


def mask_to_polygon(
    mask: np.ndarray,
    *,
    positive: Sequence[Sequence[float]] = (),
    keep: np.ndarray | None = None,
    max_points: int = MAX_POINTS,
) -> np.ndarray:
    """Outline one object of a bool mask as a polygon of at most `max_points` vertices.

    The object is the connected component under the positive clicks and the `keep` pixels (an
    (H, W) bool mask, e.g. a scribble; all of them, merged through their convex hull when they
    hit several), else the largest one. Holes are filled: an assisted polygon is a starting
    point to edit, and one outline edits best.

    Returns:
        (N, 2) float64 (x, y), 3 <= N <= max_points.

    Raises:
        AssistError: the mask is empty.
    """
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n <= 1:
        raise AssistError(NOTHING_FOUND)
    hit = set()
    height, width = mask.shape
    for x, y in positive:
        k = labels[min(max(round(y), 0), height - 1), min(max(round(x), 0), width - 1)]
        if k > 0:
            hit.add(int(k))
    if keep is not None:
        hit.update(int(k) for k in np.unique(labels[keep & mask.astype(bool)]) if k > 0)
    if hit:
        keep = np.isin(labels, sorted(hit))
    else:
        keep = labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    contours, _ = cv2.findContours(keep.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    contour = np.concatenate(contours) if len(contours) > 1 else contours[0]
    if len(contours) > 1:  # several components hit by clicks: one outline around them all
        contour = cv2.convexHull(contour)
    epsilon = 0.75
    simplified = cv2.approxPolyDP(contour, epsilon, True)
    while len(simplified) > max_points:
        epsilon *= 1.4
        simplified = cv2.approxPolyDP(contour, epsilon, True)
    points = simplified[:, 0, :].astype(np.float64)
    if len(points) < 3:  # a one- or two-pixel-wide sliver: use its bounding box
        x, y, w, h = cv2.boundingRect(contour)
        points = np.array([[x, y], [x + w - 1, y], [x + w - 1, y + h - 1], [x, y + h - 1]], float)
        if w < 2 or h < 2:
            raise AssistError("the object found is thinner than 2 pixels")
    return points


def _paint_clicks(
    mask: np.ndarray,
    points: Sequence[Sequence[float]],
    value: int,
    *,
    radius: int,
    origin: tuple[int, int],
) -> None:
    for x, y in points:
        centre = (round(x) - origin[0], round(y) - origin[1])
        cv2.circle(mask, centre, radius, value, -1)


def _grabcut(
    image: np.ndarray,
    init: np.ndarray,
    *,
    positive: Sequence[Sequence[float]],
    negative: Sequence[Sequence[float]],
    crop: Box,
    iterations: int,
    click_radius: int,
    work_size: int,
) -> np.ndarray:
    """Run GrabCut on the crop from an initial GC_* label mask of the crop; returns the fg mask."""
    x0, y0, cw, ch = crop
    labels = init.copy()
    _paint_clicks(labels, negative, cv2.GC_BGD, radius=click_radius, origin=(x0, y0))
    _paint_clicks(labels, positive, cv2.GC_FGD, radius=click_radius, origin=(x0, y0))
    fgd = (labels == cv2.GC_FGD) | (labels == cv2.GC_PR_FGD)
    if not fgd.any():
        raise AssistError(
            "nothing in the box is marked as the object: add a positive click on the object"
        )
    if fgd.all():
        raise AssistError("nothing around the object is marked as background")
    # GrabCut wants BGR; it models colours only, so the channel order changes nothing else.
    bgr = np.ascontiguousarray(image[y0 : y0 + ch, x0 : x0 + cw, ::-1])
    # Its cost grows with the pixel count: large crops run at a reduced size, and the
    # result is scaled back with linear interpolation of the 0/1 mask (sub-pixel edges kept).
    scale = min(1.0, work_size / max(cw, ch))
    if scale < 1.0:
        size = (max(2, round(cw * scale)), max(2, round(ch * scale)))
        small = cv2.resize(bgr, size, interpolation=cv2.INTER_AREA)
        work = cv2.resize(labels, size, interpolation=cv2.INTER_NEAREST)
        # Clicks must survive the shrink even when smaller than one reduced pixel.
        for pts, value in ((negative, cv2.GC_BGD), (positive, cv2.GC_FGD)):
            for x, y in pts:
                cx = min(int((x - x0) * scale), size[0] - 1)
                cy = min(int((y - y0) * scale), size[1] - 1)
                cv2.circle(work, (cx, cy), max(1, round(click_radius * scale)), value, -1)
    else:
        small, work = bgr, labels
    bgd_model = np.zeros((1, 65), np.float64)
    fgd_model = np.zeros((1, 65), np.float64)
    try:
        rect = (0, 0, 0, 0)  # unused with GC_INIT_WITH_MASK
        cv2.grabCut(small, work, rect, bgd_model, fgd_model, iterations, cv2.GC_INIT_WITH_MASK)
    except cv2.error as e:  # e.g. too few samples of one side to fit its colour model
        raise AssistError(f"GrabCut failed: {e.err}") from None
    fg = ((work == cv2.GC_FGD) | (work == cv2.GC_PR_FGD)).astype(np.float32)
    if scale < 1.0:
        fg = cv2.resize(fg, (cw, ch), interpolation=cv2.INTER_LINEAR)
    out = fg >= 0.5
    # What the user fixed stays fixed at full resolution.
    out[labels == cv2.GC_FGD] = True
    out[labels == cv2.GC_BGD] = False
    return out


def _crop_around(box: Box, *, height: int, width: int) -> Box:
    # GrabCut learns the background from pixels around the box; a margin keeps that sample
    # local (and the run fast) instead of using the whole image.
    x, y, w, h = box
    margin = max(8, round(0.15 * max(w, h)))
    x0, y0 = max(x - margin, 0), max(y - margin, 0)
    x1, y1 = min(x + w + margin, width), min(y + h + margin, height)
    return x0, y0, x1 - x0, y1 - y0


def grabcut_polygon(
    image: np.ndarray,
    box: Box,
    *,
    positive: Sequence[Sequence[float]] = (),
    negative: Sequence[Sequence[float]] = (),
    prior: np.ndarray | None = None,
    prior_threshold: float = 0.5,
    fixed: np.ndarray | None = None,
    iterations: int = 3,
    click_radius: int = 3,
    work_size: int = WORK_SIZE,
    max_points: int = MAX_POINTS,
) -> np.ndarray:
    """The object inside `box` as a polygon, found by GrabCut.

    GrabCut models colours only, so two touching parts of one colour (a red cup on a red
    saucer) look alike to it; a prior says where the object is, and it keeps GrabCut there.

    Args:
        image: (H, W, 3) uint8 RGB.
        box: (x, y, w, h) from `clip_box`; everything outside it is background.
        positive: (x, y) clicks on the object (definitely foreground).
        negative: (x, y) clicks off the object (definitely background).
        prior: optional first guess inside the box: an (H, W) bool mask (probably object where
            true, probably background elsewhere), or an (H, W) float probability map (a grasp
            type's map from the model): pixels >= (1 + prior_threshold) / 2 are fixed to the
            object, pixels < prior_threshold / 2 to the background, and GrabCut decides the
            pixels between (probably object from `prior_threshold` up). Without a prior the whole
            box starts as "probably object".
        fixed: optional (H, W) int8 labels that override everything but the clicks: 1 object,
            0 background, -1 free (`scribble_labels` makes it from brush strokes).
        iterations: GrabCut iterations.
        click_radius: pixels around each click that are fixed to its side.
        work_size: crops whose longer side is larger run at this size (see `WORK_SIZE`).

    Returns:
        (N, 2) float64 (x, y) polygon, 3 <= N <= max_points.

    Raises:
        AssistError: nothing found.
    """
    height, width = image.shape[:2]
    bx, by, bw, bh = box
    crop = _crop_around(box, height=height, width=width)
    x0, y0, cw, ch = crop
    init = np.full((ch, cw), cv2.GC_BGD, np.uint8)
    inner = (slice(by - y0, by - y0 + bh), slice(bx - x0, bx - x0 + bw))
    if prior is None:
        init[inner] = cv2.GC_PR_FGD
        if (init == cv2.GC_BGD).sum() == 0:  # the box is the whole image: its rim is the sample
            init[[0, -1], :] = cv2.GC_PR_BGD
            init[:, [0, -1]] = cv2.GC_PR_BGD
    elif prior.dtype == bool:
        guess = prior[by : by + bh, bx : bx + bw]
        init[inner] = np.where(guess, cv2.GC_PR_FGD, cv2.GC_PR_BGD)
    else:
        p = np.nan_to_num(prior[by : by + bh, bx : bx + bw].astype(np.float32), nan=0.0)
        t = float(prior_threshold)
        labels = np.full(p.shape, cv2.GC_PR_BGD, np.uint8)
        labels[p >= t] = cv2.GC_PR_FGD
        labels[p >= (1.0 + t) / 2] = cv2.GC_FGD
        labels[p < t / 2] = cv2.GC_BGD
        init[inner] = labels
    if fixed is not None:
        f = fixed[y0 : y0 + ch, x0 : x0 + cw]
        init[f == 1] = cv2.GC_FGD
        init[f == 0] = cv2.GC_BGD
    fg = _grabcut(
        image,
        init,
        positive=positive,
        negative=negative,
        crop=crop,
        iterations=iterations,
        click_radius=click_radius,
        work_size=work_size,
    )
    full = np.zeros((height, width), bool)
    full[by : by + bh, bx : bx + bw] = fg[inner]
    keep = None if fixed is None else fixed == 1  # the part scribbled on is the one kept
    return mask_to_polygon(full, positive=positive, keep=keep, max_points=max_points)


def scribble_labels(
    strokes: Sequence[tuple[float, bool, np.ndarray]], *, height: int, width: int
) -> np.ndarray | None:
    """Brush strokes as fixed GrabCut labels: 1 under object strokes, 0 under `erase` strokes.

    Args:
        strokes: (radius in pixels, erase?, path (M, 2) float (x, y)), as `brush_polygons` takes.

    Returns:
        (H, W) int8 with -1 where no stroke passed (later strokes win), or None without strokes.
    """
    if not strokes:
        return None
    out = np.full((height, width), -1, np.int8)
    for radius, erase, path in strokes:
        canvas = np.zeros((height, width), np.uint8)
        _paint_stroke(canvas, radius, path, 1)
        out[canvas > 0] = 0 if erase else 1
    return out


def _paint_stroke(canvas: np.ndarray, radius: float, path: np.ndarray, value: int) -> None:
    shift = 4  # sub-pixel stroke positions
    pts = np.round(np.asarray(path, np.float64) * (1 << shift)).astype(np.int32)
    r = max(round(radius * (1 << shift)), 1 << (shift - 1))
    for p in pts:
        cv2.circle(canvas, (int(p[0]), int(p[1])), r, value, -1, cv2.LINE_8, shift)
    if len(pts) > 1:
        thickness = max(1, round(2 * radius))
        cv2.polylines(canvas, [pts], False, value, thickness, cv2.LINE_8, shift)


def probs_polygon(
    prob: np.ndarray,
    box: Box,
    *,
    threshold: float,
    image: np.ndarray | None = None,
    positive: Sequence[Sequence[float]] = (),
    negative: Sequence[Sequence[float]] = (),
    max_points: int = MAX_POINTS,
) -> np.ndarray:
    """A grasp type's region inside `box` from its probability map, as a polygon.

    Without clicks this is the thresholded map inside the box (the component under no click:
    the largest). With clicks and an `image`, the thresholded map is GrabCut's first guess and the
    clicks refine it.

    Args:
        prob: (H, W) float32 probability of one grasp type.
        threshold: a pixel belongs to the type where prob > threshold (`gtd.roi.positive`).

    Raises:
        AssistError: no pixel of the type in the box (and no click to start from).
    """
    height, width = prob.shape
    bx, by, bw, bh = box
    inside = np.zeros((height, width), bool)
    inside[by : by + bh, bx : bx + bw] = True
    region = roi.positive(prob, threshold) & inside
    if (positive or negative) and image is not None:
        return grabcut_polygon(
            image, box, positive=positive, negative=negative, prior=region, max_points=max_points
        )
    if not region.any():
        raise AssistError(
            f"no pixel in the box reaches the threshold {threshold:.2f}: "
            "add a positive click on the object"
        )
    return mask_to_polygon(region, positive=positive, max_points=max_points)


def brush_polygons(
    points: np.ndarray,
    strokes: Sequence[tuple[float, bool, np.ndarray]],
    *,
    height: int,
    width: int,
    shape_type: str = "polygon",
    epsilon: float = 0.75,
    min_area: float = 4.0,
) -> list[np.ndarray]:
    """Apply brush strokes to a shape and trace the result back into polygons.

    Args:
        points: (N, 2) float (x, y) of the shape being edited.
        strokes: (radius in pixels, erase?, path (M, 2) float (x, y)) in the order drawn; a stroke
            paints (or erases) every pixel within `radius` of its path.
        shape_type: the edited shape's labelme type (rasterised as `gtd.masks` does).
        epsilon: Douglas-Peucker tolerance of the traced outline.

    Returns:
        The polygons ((K, 2) float64 each) covering the result: none if everything was erased,
        several if an erase cut the shape apart; holes are kept through keyhole cuts.
    """
    canvas = rasterize_shape(points, shape_type=shape_type, height=height, width=width)
    canvas = canvas.astype(np.uint8)
    for radius, erase, path in strokes:
        _paint_stroke(canvas, radius, path, 0 if erase else 1)
    stack = np.zeros((NUM_CLASSES, height, width), bool)
    stack[0] = canvas.astype(bool)
    return [p for _, p in masks_to_polygons(stack, epsilon=epsilon, min_area=min_area)]


def depth_colormap(depth: np.ndarray) -> np.ndarray:
    """Colour-map depth for viewing: near is red, far is blue, unknown (0 or not finite) is black.

    The colour range spans the 1st to 99th percentile of the known depths, so a few far or
    spurious pixels do not wash the rest out.

    Args:
        depth: (H, W) float32 metres.

    Returns:
        (H, W, 3) uint8 RGB.
    """
    valid = np.isfinite(depth) & (depth > 0)
    out = np.zeros((*depth.shape, 3), np.uint8)
    if not valid.any():
        return out
    lo, hi = np.percentile(depth[valid], [1, 99])
    span = max(float(hi - lo), 1e-6)
    norm = np.clip((np.where(valid, depth, lo) - lo) / span, 0.0, 1.0)
    grey = np.round(255 * (1.0 - norm)).astype(np.uint8)  # near = 255 = red in TURBO
    bgr = cv2.applyColorMap(grey, cv2.COLORMAP_TURBO)
    out[valid] = bgr[valid][:, ::-1]
    return out


__all__ = [
    "MAX_POINTS",
    "NOTHING_FOUND",
    "WORK_SIZE",
    "AssistError",
    "Box",
    "brush_polygons",
    "clip_box",
    "depth_colormap",
    "grabcut_polygon",
    "mask_to_polygon",
    "probs_polygon",
    "scribble_labels",
]
