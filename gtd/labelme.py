"""labelme-schema JSON: our own strict reader and writer (labelme itself is GPL and Qt-heavy).

One JSON per image: `version, flags, shapes[{label, points, group_id, shape_type, flags,
description, mask?}], imagePath, imageData, imageHeight, imageWidth`. Unknown keys, at the top
level and in shapes, round-trip unchanged. Points are (x, y) = (col, row) floats.
"""

from __future__ import annotations

import base64
import json
import os
from dataclasses import dataclass, field
from pathlib import Path, PureWindowsPath
from typing import Any

import numpy as np

from gtd.errors import DatasetError, LabelmeError, LimitError, shown
from gtd.io import (
    atomic_write_text,
    check_image_bytes,
    check_pixels,
    decode_image,
    encode_png,
    load_json,
    read_bytes,
)
from gtd.masks import masks_to_polygons, rasterize_shape
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, class_index

LABELME_VERSION = "5.5.0"

# shape type -> (min points, max points or None)
_POINT_COUNTS: dict[str, tuple[int, int | None]] = {
    "polygon": (3, None),
    "rectangle": (2, 2),
    "circle": (2, 2),
    "line": (2, 2),
    "point": (1, 1),
    "linestrip": (2, None),
    "points": (1, None),
    "mask": (2, 2),
}
# vertices beyond this many pixels from the origin are refused (cv2 draws in int32 at 1/16 px)
MAX_COORDINATE = float(1 << 20)
_SHAPE_KEYS = {"label", "points", "group_id", "shape_type", "flags", "description", "mask"}
_DOC_KEYS = {"version", "flags", "shapes", "imagePath", "imageData", "imageHeight", "imageWidth"}


@dataclass
class Shape:
    """One labelled shape.

    Attributes:
        label: grasp-type name.
        points: (N, 2) float64 (x, y).
        shape_type: labelme shape type.
        mask: for shape_type "mask", the (h, w) bool mask of the box spanned by `points`.
        extra: keys we do not know (and a non-mask shape's `"mask": null`), kept for the round trip.
    """

    label: str
    points: np.ndarray
    shape_type: str = "polygon"
    group_id: int | None = None
    flags: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    mask: np.ndarray | None = None
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class LabelmeDoc:
    """One labelme JSON document (see the module docstring for the schema)."""

    shapes: list[Shape]
    image_path: str
    image_height: int
    image_width: int
    version: str = LABELME_VERSION
    flags: dict[str, Any] = field(default_factory=dict)
    image_data: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def image_file(self, json_path: str | os.PathLike[str]) -> Path:
        """Resolve `imagePath` (POSIX or Windows separators) relative to the JSON's folder."""
        parts = (
            PureWindowsPath(self.image_path).parts
            if "\\" in self.image_path
            else Path(self.image_path).parts
        )
        return Path(json_path).parent.joinpath(*parts)


def parse_labelme(
    obj: Any, *, source: str | os.PathLike[str] = "<labelme>", grasp_labels: bool = True
) -> LabelmeDoc:
    """Validate a decoded labelme JSON object and build a `LabelmeDoc`.

    As strict as labelme 7 (known shape types, point counts, finite coordinates) plus: polygons
    need 3 points and labels must be grasp types.

    Args:
        grasp_labels: False accepts any string label (an import's object labels, which a
            `gtd.label_map.LabelMap` then turns into grasp types).

    Raises:
        LabelmeError: naming `source`, the shape index and the problem.
    """
    if not isinstance(obj, dict):
        raise LabelmeError(source, "top level must be a JSON object")
    for key in ("shapes", "imageHeight", "imageWidth"):
        if key not in obj:
            raise LabelmeError(source, f"missing key {key!r}")
    height, width = obj["imageHeight"], obj["imageWidth"]
    if not (_is_int(height) and _is_int(width) and height > 0 and width > 0):
        raise LabelmeError(
            source,
            f"imageHeight/imageWidth must be positive integers, got {shown(height)}/{shown(width)}",
        )
    try:
        check_pixels(height, width, source=source, what="imageHeight x imageWidth")
    except LimitError as e:
        raise LimitError(source, e.reason) from None
    if not isinstance(obj["shapes"], list):
        raise LabelmeError(source, "'shapes' must be a list")
    image_path = obj.get("imagePath") or ""
    if not isinstance(image_path, str):
        raise LabelmeError(source, "'imagePath' must be a string")
    image_data = obj.get("imageData")
    if image_data is not None and not isinstance(image_data, str):
        raise LabelmeError(source, "'imageData' must be base64 text or null")
    version = obj.get("version", LABELME_VERSION)
    if not isinstance(version, str):
        raise LabelmeError(source, f"'version' must be a string, got {shown(version)}")
    shapes = [
        _parse_shape(
            s, source=source, index=i, height=height, width=width, grasp_labels=grasp_labels
        )
        for i, s in enumerate(obj["shapes"])
    ]
    flags = obj.get("flags") or {}
    if not isinstance(flags, dict):
        raise LabelmeError(source, "'flags' must be an object")
    return LabelmeDoc(
        shapes=shapes,
        image_path=image_path,
        image_height=int(height),
        image_width=int(width),
        version=version,
        flags=flags,
        image_data=image_data,
        extra={k: v for k, v in obj.items() if k not in _DOC_KEYS},
    )


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _parse_shape(
    s: Any,
    *,
    source: str | os.PathLike[str],
    index: int,
    height: int,
    width: int,
    grasp_labels: bool,
) -> Shape:
    where = f"shape {index}"
    if not isinstance(s, dict):
        raise LabelmeError(source, f"{where}: must be an object")
    label = s.get("label")
    if not isinstance(label, str) and not grasp_labels:
        raise LabelmeError(source, f"{where}: label must be a string, got {shown(label)}")
    if not isinstance(label, str) or (grasp_labels and label not in GRASP_TYPES):
        raise LabelmeError(
            source, f"{where}: label {shown(label)} is not a grasp type ({', '.join(GRASP_TYPES)})"
        )
    shape_type = s.get("shape_type") or "polygon"
    if not isinstance(shape_type, str) or shape_type not in _POINT_COUNTS:
        raise LabelmeError(source, f"{where}: unknown shape_type {shown(shape_type)}")
    raw = s.get("points")
    try:
        points = np.asarray(raw, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):  # OverflowError: JSON integers beyond float
        raise LabelmeError(source, f"{where}: points must be a list of [x, y] numbers") from None
    if points.ndim != 2 or points.shape[1] != 2:
        raise LabelmeError(source, f"{where}: points must be a list of [x, y] pairs")
    lo, hi = _POINT_COUNTS[shape_type]
    n = len(points)
    if n < lo or (hi is not None and n > hi):
        want = f"{lo}" if hi == lo else f">= {lo}" if hi is None else f"{lo}-{hi}"
        raise LabelmeError(source, f"{where}: {shape_type} needs {want} points, got {n}")
    if not np.isfinite(points).all():
        raise LabelmeError(source, f"{where}: points must be finite numbers")
    if (np.abs(points) > MAX_COORDINATE).any():
        raise LabelmeError(
            source, f"{where}: points must lie within +-{MAX_COORDINATE:.0f} pixels of the origin"
        )
    group_id = s.get("group_id")
    if group_id is not None and not _is_int(group_id):
        raise LabelmeError(source, f"{where}: group_id must be an integer or null")
    flags = s.get("flags") or {}
    if not isinstance(flags, dict):
        raise LabelmeError(source, f"{where}: flags must be an object")
    description = s.get("description") or ""
    if not isinstance(description, str):
        raise LabelmeError(source, f"{where}: description must be a string")
    mask = None
    extra = {k: v for k, v in s.items() if k not in _SHAPE_KEYS}
    if shape_type == "mask":
        mask = _decode_shape_mask(
            s.get("mask"), source=source, where=where, box=points, height=height, width=width
        )
    elif "mask" in s:
        extra["mask"] = s["mask"]  # labelme >= 5.3 writes "mask": null on every shape; keep it
    return Shape(
        label=label,
        points=points,
        shape_type=shape_type,
        group_id=group_id,
        flags=flags,
        description=description,
        mask=mask,
        extra=extra,
    )


def _decode_shape_mask(
    data: Any,
    *,
    source: str | os.PathLike[str],
    where: str,
    box: np.ndarray,
    height: int,
    width: int,
) -> np.ndarray:
    """Decode a mask shape's PNG after checking its header size against the shape's box.

    labelme writes the mask of the box from points[0] to points[1], both ends included, so the
    PNG may be at most one pixel larger than the box each way, and never larger than the image.
    """
    if not isinstance(data, str):
        raise LabelmeError(source, f"{where}: mask shape needs a base64 PNG in 'mask'")
    try:
        raw = base64.b64decode(data, validate=False)
        mh, mw = check_image_bytes(raw, source=source, what=f"{where}: mask")
    except LimitError as e:
        raise LimitError(source, e.reason) from None
    except (ValueError, DatasetError):
        raise LabelmeError(source, f"{where}: 'mask' is not a base64 image") from None
    (x0, y0), (x1, y1) = np.floor(box).astype(np.int64)
    box_h, box_w = abs(int(y1 - y0)) + 1, abs(int(x1 - x0)) + 1
    if mh > min(box_h + 1, height) or mw > min(box_w + 1, width):
        raise LimitError(
            source,
            f"{where}: mask PNG of {mw}x{mh} is larger than its box of {box_w}x{box_h} "
            f"(or the {width}x{height} image)",
        )
    try:
        image = decode_image(raw, source=source)
    except DatasetError:
        raise LabelmeError(source, f"{where}: 'mask' is not a base64 image") from None
    return image[..., 0] > 0


def read_labelme(path: str | os.PathLike[str], *, grasp_labels: bool = True) -> LabelmeDoc:
    """Read and validate a labelme JSON file (`grasp_labels` as in `parse_labelme`).

    Raises:
        LabelmeError: missing file, invalid JSON or schema problems, naming the file.
    """
    try:
        data = read_bytes(path, what="labelme JSON")
    except LimitError:
        raise
    except DatasetError as e:
        raise LabelmeError(e.path, e.reason) from None
    return parse_labelme(
        load_json(data, source=path, error=LabelmeError), source=path, grasp_labels=grasp_labels
    )


def to_dict(doc: LabelmeDoc) -> dict[str, Any]:
    """Turn a `LabelmeDoc` into the labelme JSON object, unknown keys included."""
    shapes = []
    for s in doc.shapes:
        d: dict[str, Any] = {
            "label": s.label,
            "points": s.points.tolist(),
            "group_id": s.group_id,
            "description": s.description,
            "shape_type": s.shape_type,
            "flags": s.flags,
        }
        if s.mask is not None:
            d["mask"] = base64.b64encode(encode_png(s.mask.astype(np.uint8) * 255)).decode("ascii")
        d.update(s.extra)
        shapes.append(d)
    out: dict[str, Any] = {
        "version": doc.version,
        "flags": doc.flags,
        "shapes": shapes,
        "imagePath": doc.image_path,
        "imageData": doc.image_data,
        "imageHeight": doc.image_height,
        "imageWidth": doc.image_width,
    }
    out.update(doc.extra)
    return out


def write_labelme(path: str | os.PathLike[str], doc: LabelmeDoc) -> None:
    """Write `doc` as labelme JSON, atomically."""
    atomic_write_text(path, json.dumps(to_dict(doc), indent=2, ensure_ascii=False) + "\n")


def doc_from_polygons(
    polygons: list[tuple[str, np.ndarray]], *, image_path: str, height: int, width: int
) -> LabelmeDoc:
    """Build a document of polygon shapes from (label, points (N, 2) (x, y)) pairs."""
    shapes = [Shape(label=label, points=np.asarray(pts, np.float64)) for label, pts in polygons]
    return LabelmeDoc(shapes=shapes, image_path=image_path, image_height=height, image_width=width)


def doc_masks(doc: LabelmeDoc) -> np.ndarray:
    """Rasterise every shape of `doc` into (6, H, W) bool masks, overlaps kept (OR per class)."""
    h, w = doc.image_height, doc.image_width
    masks = np.zeros((NUM_CLASSES, h, w), bool)
    for s in doc.shapes:
        k = class_index(s.label)
        if s.shape_type == "mask" and s.mask is not None:
            (x0, y0), (x1, y1) = np.round(s.points).astype(int)
            mh, mw = s.mask.shape
            if np.array_equal(s.points, np.trunc(s.points)):
                # labelme: integer corners span the patch (both included), cropping the bitmap
                mh, mw = min(mh, y1 - y0 + 1), min(mw, x1 - x0 + 1)
            # the part of the mask's box inside the image (empty when the box lies outside)
            y_lo, x_lo = max(y0, 0), max(x0, 0)
            y_hi, x_hi = max(min(y0 + mh, h), y_lo), max(min(x0 + mw, w), x_lo)
            masks[k, y_lo:y_hi, x_lo:x_hi] |= s.mask[y_lo - y0 : y_hi - y0, x_lo - x0 : x_hi - x0]
        else:
            masks[k] |= rasterize_shape(s.points, shape_type=s.shape_type, height=h, width=w)
    return masks


def doc_ignore(doc: LabelmeDoc) -> np.ndarray:
    """(H, W) bool: the pixels of shapes flagged `iscrowd: true` (COCO crowd regions), which the
    mask PNG marks with the ignore bit."""
    crowd = [s for s in doc.shapes if s.flags.get("iscrowd") is True]
    if not crowd:
        return np.zeros((doc.image_height, doc.image_width), bool)
    sub = LabelmeDoc(
        shapes=crowd, image_path="", image_height=doc.image_height, image_width=doc.image_width
    )
    return np.asarray(doc_masks(sub).any(axis=0))


def check_points_in_image(
    doc: LabelmeDoc, *, source: str | os.PathLike[str], tolerance: float = 1.0
) -> list[str]:
    """List shapes with vertices more than `tolerance` pixels outside the image (labelme clips them)."""
    problems = []
    for i, s in enumerate(doc.shapes):
        x, y = s.points[:, 0], s.points[:, 1]
        if (
            (x < -tolerance).any()
            or (y < -tolerance).any()
            or (x > doc.image_width - 1 + tolerance).any()
            or (y > doc.image_height - 1 + tolerance).any()
        ):
            problems.append(
                f"shape {i} ({s.label}) has points outside the {doc.image_width}x{doc.image_height} image"
            )
    return problems


def labelme_from_masks(
    masks: np.ndarray, *, image_path: str, extra: dict[str, Any] | None = None, epsilon: float = 1.0
) -> LabelmeDoc:
    """labelme polygons traced from the mask contours, one polygon per connected region and type.

    Polygons fill holes and simplify outlines by `epsilon` pixels (labelme has no holes), so they
    approximate the masks; the mask PNG keeps the exact labels.

    Args:
        masks: (6, H, W) bool.
        image_path: labelme `imagePath`, relative to the JSON.
        extra: additional top-level keys (kept by labelme readers).
    """
    _, h, w = masks.shape
    doc = doc_from_polygons(
        masks_to_polygons(masks, epsilon=epsilon), image_path=image_path, height=h, width=w
    )
    if extra:
        doc.extra.update(extra)
    return doc
