"""COCO instance-segmentation JSON import and export for grasp-type labels.

Export writes one annotation per (image, grasp type, polygon) from the labelme shapes, or one
RLE annotation per (image, grasp type) for images that only have mask PNGs, so overlapping
labels survive for CVAT, Label Studio and detectron2. Category ids are taxonomy index + 1.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from gtd.dataset import (
    DatasetInfo,
    create_dataset,
    image_file,
    list_ids,
    read_info,
    read_masks,
    write_sample,
)
from gtd.io import DatasetError, atomic_write_text, read_image
from gtd.labelme import LabelmeDoc, Shape, doc_masks, read_labelme
from gtd.masks import masks_to_polygons, rasterize_shape
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, TAXONOMY, class_index


def rle_encode(mask: np.ndarray) -> dict[str, Any]:
    """Uncompressed COCO RLE of an (H, W) bool mask (column-major runs, starting with zeros)."""
    flat = np.asarray(mask, bool).ravel(order="F")
    change = np.flatnonzero(np.diff(flat.astype(np.int8))) + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    counts = np.diff(bounds).tolist()
    if flat.size and flat[0]:
        counts = [0, *counts]
    return {"size": [int(mask.shape[0]), int(mask.shape[1])], "counts": counts}


def _decode_compressed_counts(s: str) -> list[int]:
    # COCO's compressed RLE: 5-bit groups in printable chars, delta-coded after the second run
    counts: list[int] = []
    i = 0
    while i < len(s):
        x, k, more = 0, 0, True
        while more:
            if i >= len(s):
                raise ValueError("compressed RLE counts end in the middle of a number")
            c = ord(s[i]) - 48
            x |= (c & 0x1F) << (5 * k)
            more = bool(c & 0x20)
            i += 1
            k += 1
            if not more and (c & 0x10):
                x |= -1 << (5 * k)
        if len(counts) > 2:
            x += counts[-2]
        counts.append(x)
    return counts


def rle_decode(rle: dict[str, Any]) -> np.ndarray:
    """Decode a COCO RLE (compressed string or uncompressed list) into an (H, W) bool mask.

    Raises:
        ValueError: counts that do not add up to H * W.
    """
    h, w = rle["size"]
    counts = rle["counts"]
    if isinstance(counts, str | bytes):
        counts = _decode_compressed_counts(
            counts.decode("ascii") if isinstance(counts, bytes) else counts
        )
    counts = np.asarray(counts, np.int64)
    if counts.sum() != h * w or (counts < 0).any():
        raise ValueError(f"RLE counts sum to {counts.sum()}, expected {h * w}")
    values = np.zeros(len(counts), bool)
    values[1::2] = True
    return np.repeat(values, counts).reshape((h, w), order="F")


def _bbox(mask: np.ndarray) -> list[float]:
    rows, cols = np.flatnonzero(mask.any(1)), np.flatnonzero(mask.any(0))
    if not len(rows):
        return [0.0, 0.0, 0.0, 0.0]
    return [
        float(cols[0]),
        float(rows[0]),
        float(cols[-1] - cols[0] + 1),
        float(rows[-1] - rows[0] + 1),
    ]


def export_coco(root: str | os.PathLike[str], out: str | os.PathLike[str]) -> dict[str, int]:
    """Write the dataset's labels as COCO JSON to `out` (atomically); returns counts."""
    root = Path(root)
    info = read_info(root)
    images: list[dict[str, Any]] = []
    annotations: list[dict[str, Any]] = []
    for image_id, sample_id in enumerate(list_ids(root), start=1):
        path = image_file(root, sample_id)
        label_path = root / "labels" / f"{sample_id}.json"
        if label_path.is_file():
            doc = read_labelme(label_path)
            h, w = doc.image_height, doc.image_width
            entries: list[tuple[str, dict[str, Any], np.ndarray]] = []
            for s in doc.shapes:
                if s.shape_type == "polygon":
                    mask = rasterize_shape(s.points, height=h, width=w)
                    entries.append((s.label, {"segmentation": [s.points.ravel().tolist()]}, mask))
                else:
                    mask = _shape_mask(s, h, w)
                    entries.append((s.label, {"segmentation": rle_encode(mask)}, mask))
        else:
            found = read_masks(root, sample_id)
            entries = []
            if found is None:
                h, w = read_image(path).shape[:2]
            else:
                masks, _ = found
                h, w = masks.shape[1:]
                entries = [
                    (name, {"segmentation": rle_encode(m)}, m)
                    for name, m in zip(GRASP_TYPES, masks, strict=True)
                    if m.any()
                ]
        images.append({"id": image_id, "file_name": f"images/{path.name}", "width": w, "height": h})
        for label, seg, mask in entries:
            annotations.append(
                {
                    "id": len(annotations) + 1,
                    "image_id": image_id,
                    "category_id": class_index(label) + 1,
                    **seg,
                    "area": float(mask.sum()),
                    "bbox": _bbox(mask),
                    "iscrowd": 0,
                }
            )
    categories = [
        {"id": t.index + 1, "name": t.name, "supercategory": t.family.value} for t in TAXONOMY
    ]
    coco = {
        "info": {"description": info.name, "version": info.version},
        "licenses": [{"id": 1, "name": info.licence}] if info.licence else [],
        "images": images,
        "annotations": annotations,
        "categories": categories,
    }
    atomic_write_text(out, json.dumps(coco))
    return {"images": len(images), "annotations": len(annotations)}


def _shape_mask(s: Shape, h: int, w: int) -> np.ndarray:
    doc = LabelmeDoc(shapes=[s], image_path="", image_height=h, image_width=w)
    return doc_masks(doc)[class_index(s.label)]


def import_coco(
    coco_json: str | os.PathLike[str],
    root: str | os.PathLike[str],
    *,
    images_dir: str | os.PathLike[str] | None = None,
) -> dict[str, int]:
    """Make (or extend) a `gtd-v1` dataset from COCO JSON whose categories are grasp types.

    Polygons become labelme polygons; RLE masks are traced into polygons while the mask PNG keeps
    the exact pixels. Image files are looked up under `images_dir` (default: the JSON's folder).

    Raises:
        DatasetError: unreadable JSON, unknown categories, missing images, bad segmentations.
    """
    coco_json = Path(coco_json)
    try:
        coco = json.loads(coco_json.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DatasetError(coco_json, "file not found") from None
    except json.JSONDecodeError as e:
        raise DatasetError(coco_json, f"invalid JSON: {e}") from None
    if not isinstance(coco, dict) or not {"images", "annotations", "categories"} <= set(coco):
        raise DatasetError(coco_json, "not COCO: needs 'images', 'annotations' and 'categories'")
    for key in ("images", "annotations", "categories"):
        entries = coco[key]
        if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
            raise DatasetError(coco_json, f"'{key}' must be a list of objects")
    for img in coco["images"]:
        if "id" not in img or not isinstance(img.get("file_name"), str):
            raise DatasetError(coco_json, f"image entry {img} needs 'id' and 'file_name'")
    cat_to_class: dict[int, int] = {}
    for cat in coco["categories"]:
        if "id" not in cat:
            raise DatasetError(coco_json, f"category {cat} has no 'id'")
        if cat.get("name") not in GRASP_TYPES:
            raise DatasetError(
                coco_json,
                f"category {cat.get('name')!r} is not a grasp type ({', '.join(GRASP_TYPES)})",
            )
        cat_to_class[cat["id"]] = class_index(cat["name"])
    base = Path(images_dir) if images_dir is not None else coco_json.parent
    root = Path(root)
    create_dataset(
        root,
        None
        if (root / "dataset.yaml").exists()
        else DatasetInfo(name=root.name, source=f"COCO import of {coco_json.name}"),
    )
    by_image: dict[Any, list[dict[str, Any]]] = {}
    for ann in coco["annotations"]:
        by_image.setdefault(ann.get("image_id"), []).append(ann)
    n_ann = 0
    for img in coco["images"]:
        src = base / img["file_name"]
        if not src.is_file():
            raise DatasetError(src, f"image of COCO image id {img['id']} not found")
        image = read_image(src)
        h, w = image.shape[:2]
        if (img.get("height", h), img.get("width", w)) != (h, w):
            raise DatasetError(
                src,
                f"size {w}x{h} differs from the COCO entry's {img.get('width')}x{img.get('height')}",
            )
        masks = np.zeros((NUM_CLASSES, h, w), bool)
        shapes: list[Shape] = []
        for ann in by_image.get(img["id"], []):
            k = cat_to_class.get(int(ann.get("category_id", -1)))
            if k is None:
                raise DatasetError(
                    coco_json,
                    f"annotation {ann.get('id')} has unknown category_id {ann.get('category_id')}",
                )
            seg = ann.get("segmentation")
            name = GRASP_TYPES[k]
            if isinstance(seg, list):
                for poly in seg:
                    try:
                        pts = np.asarray(poly, np.float64).reshape(-1, 2)
                    except (TypeError, ValueError, OverflowError):
                        raise DatasetError(
                            coco_json,
                            f"annotation {ann.get('id')}: a polygon must be a flat list of x, y numbers",
                        ) from None
                    if not np.isfinite(pts).all():
                        raise DatasetError(
                            coco_json, f"annotation {ann.get('id')}: non-finite polygon coordinates"
                        )
                    if len(pts) < 3:
                        raise DatasetError(
                            coco_json,
                            f"annotation {ann.get('id')}: polygon with fewer than 3 points",
                        )
                    shapes.append(Shape(label=name, points=pts))
                    masks[k] |= rasterize_shape(pts, height=h, width=w)
            elif isinstance(seg, dict):
                try:
                    m = rle_decode(seg)
                except (ValueError, KeyError, TypeError) as e:
                    raise DatasetError(
                        coco_json, f"annotation {ann.get('id')}: bad RLE ({e})"
                    ) from None
                if m.shape != (h, w):
                    raise DatasetError(
                        coco_json,
                        f"annotation {ann.get('id')}: RLE size {m.shape} differs from the image's {(h, w)}",
                    )
                masks[k] |= m
                shapes.extend(
                    Shape(label=n, points=p) for n, p in masks_to_polygons(_one_class(m, k))
                )
            else:
                raise DatasetError(coco_json, f"annotation {ann.get('id')}: no segmentation")
            n_ann += 1
        sample_id = Path(img["file_name"]).stem
        doc = LabelmeDoc(shapes=shapes, image_path="", image_height=h, image_width=w)
        keep = src if src.suffix.lower() in (".png", ".jpg", ".jpeg") else None
        write_sample(root, sample_id, image=image, masks=masks, labels=doc, image_source=keep)
    return {"images": len(coco["images"]), "annotations": n_ann}


def _one_class(mask: np.ndarray, k: int) -> np.ndarray:
    out = np.zeros((NUM_CLASSES, *mask.shape), bool)
    out[k] = mask
    return out
