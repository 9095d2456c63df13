"""COCO instance-segmentation JSON import and export for grasp-type labels, through pycocotools.

Export writes what training sees, the sample's masks (the mask PNG, else its labels), so that
COCO tools (`pycocotools.COCO.annToMask`, detectron2, CVAT) read back our pixels:

- default: one polygon annotation per (image, grasp type, connected region), traced along the
  pixel edges (holes joined by zero-width cuts), which pycocotools rasterises back to the same
  pixels (COCO coordinates put pixel (col, row) in the square [col, col+1] x [row, row+1]);
- `rle=True`: one compressed-RLE annotation per (image, grasp type), exact by construction.

Pixels with the ignore bit are exported as `iscrowd: 1` RLE annotations of their grasp types;
import does the reverse: an `iscrowd: 1` annotation's pixels get their grasp-type bit and the
ignore bit (bit 7), so training and evaluation skip them, and its labelme shapes carry the flag
`iscrowd: true`. Category ids are taxonomy index + 1; import maps categories by name.

Every declared size (image width/height, RLE size) is checked against the pixel limit
(`gtd.io.max_pixels`) and against the image before anything is decoded; an import writes into a
temporary dataset and moves it into place only when every image succeeded (`gtd.staging`).
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections import Counter
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from pycocotools import mask as mask_util

from gtd.dataset import (
    DatasetInfo,
    image_file,
    list_ids,
    read_info,
    read_masks,
    sample_id_problem,
    write_sample,
)
from gtd.errors import DatasetError, LimitError, shown
from gtd.io import (
    atomic_write_text,
    check_image_bytes,
    check_pixels,
    decode_image,
    read_bytes,
)
from gtd.label_map import LabelMap, record_label_map
from gtd.labelme import MAX_COORDINATE, LabelmeDoc, Shape, load_json
from gtd.masks import _bridge, masks_to_polygons
from gtd.staging import staged_dataset
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, TAXONOMY, class_index

# --- RLE ------------------------------------------------------------------------------------


def _decode(rle: Any) -> np.ndarray:
    """pycocotools' decode (its Cython calls np.array(copy=False), which numpy 2 warns about)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "__array__ implementation", DeprecationWarning)
        return np.asarray(mask_util.decode(rle)).astype(bool)


def rle_encode(mask: np.ndarray) -> dict[str, Any]:
    """Uncompressed COCO RLE of an (H, W) bool mask (column-major runs, starting with zeros)."""
    flat = np.asarray(mask, bool).ravel(order="F")
    change = np.flatnonzero(np.diff(flat.astype(np.int8))) + 1
    bounds = np.concatenate([[0], change, [flat.size]])
    counts = np.diff(bounds).tolist()
    if flat.size and flat[0]:
        counts = [0, *counts]
    return {"size": [int(mask.shape[0]), int(mask.shape[1])], "counts": counts}


def rle_encode_compressed(mask: np.ndarray) -> dict[str, Any]:
    """Compressed COCO RLE (pycocotools' string form, as JSON text) of an (H, W) bool mask."""
    rle = mask_util.encode(np.asfortranarray(np.asarray(mask, np.uint8)))
    return {"size": [int(v) for v in rle["size"]], "counts": rle["counts"].decode("ascii")}


def _compressed_counts(s: str, *, limit: int) -> list[int]:
    """The run lengths of COCO's compressed RLE string (5-bit groups, delta-coded after the
    second run), decoded only to check them before pycocotools allocates the mask.

    Raises:
        ValueError: a malformed string or more runs than `limit`.
    """
    counts: list[int] = []
    i = 0
    while i < len(s):
        if len(counts) > limit:
            raise ValueError(f"more than {limit} runs")
        x, k, more = 0, 0, True
        while more:
            if i >= len(s):
                raise ValueError("compressed RLE counts end in the middle of a number")
            if k > 12:  # 65 bits: no run of a real mask is that long
                raise ValueError("a run length is too long")
            c = ord(s[i]) - 48
            if not 0 <= c < 64:
                raise ValueError(f"character {s[i]!r} is not in COCO's RLE alphabet")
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


def _rle_size(rle: Any) -> tuple[int, int]:
    if not isinstance(rle, dict) or "size" not in rle or "counts" not in rle:
        raise ValueError("an RLE is an object with 'size' and 'counts'")
    size = rle["size"]
    if not (
        isinstance(size, list)
        and len(size) == 2
        and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in size)
    ):
        raise ValueError(f"'size' must be [height, width], got {shown(size)}")
    return int(size[0]), int(size[1])


def rle_decode(rle: Any, *, source: str | os.PathLike[str] = "<RLE>") -> np.ndarray:
    """Decode a COCO RLE (compressed string or uncompressed list) into an (H, W) bool mask.

    The size is checked against the pixel limit and the counts against the size before
    pycocotools decodes anything.

    Raises:
        LimitError: a size above `gtd.io.max_pixels()`.
        ValueError: a malformed RLE, or counts that do not add up to H * W.
    """
    h, w = _rle_size(rle)
    check_pixels(h, w, source=source, what="RLE")
    counts = rle["counts"]
    if isinstance(counts, bytes):
        try:
            counts = counts.decode("ascii")
        except UnicodeDecodeError:
            raise ValueError("compressed counts must be ASCII") from None
    if isinstance(counts, str):
        if len(counts) > 13 * (h * w + 1):  # 13 characters hold any 64-bit run
            raise ValueError(f"{len(counts)} characters of counts for {h * w} pixels")
        runs = _compressed_counts(counts, limit=h * w + 1)
    elif isinstance(counts, list) and all(
        isinstance(c, int) and not isinstance(c, bool) for c in counts
    ):
        if len(counts) > h * w + 1:
            raise ValueError(f"{len(counts)} runs for {h * w} pixels")
        runs = counts
    else:
        raise ValueError("'counts' must be a string or a list of integers")
    if any(c < 0 for c in runs):
        raise ValueError("RLE counts must not be negative")
    total = sum(runs)
    if total != h * w:
        raise ValueError(f"RLE counts sum to {total}, expected {h * w}")
    if h * w == 0:
        return np.zeros((h, w), bool)
    if isinstance(counts, list):
        compressed = mask_util.frPyObjects({"size": [h, w], "counts": counts}, h, w)
    else:
        compressed = {"size": [h, w], "counts": counts.encode("ascii")}
    return _decode(compressed)


# --- polygons --------------------------------------------------------------------------------


def mask_to_coco_polygons(mask: np.ndarray) -> list[list[float]]:
    """Trace an (H, W) bool mask into COCO polygons along the pixel edges, one per region.

    The mask is traced at twice its resolution, where each contour pixel lies on the inside of a
    pixel edge; mapping it back ((x + 1) // 2) gives the edge itself, so `annToMask` of the
    polygons returns `mask` (holes are joined to their region by a zero-width cut).

    Returns:
        flat [x0, y0, x1, y1, ...] lists in COCO pixel-corner coordinates.
    """
    up = np.repeat(np.repeat(np.asarray(mask, np.uint8), 2, axis=0), 2, axis=1)
    contours, hierarchy = cv2.findContours(up, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    if not contours:
        return []
    parents = hierarchy[0][:, 3]
    polygons: list[list[float]] = []
    for k, contour in enumerate(contours):
        if parents[k] != -1:
            continue
        points = contour[:, 0, :].astype(np.int64)
        for h in np.flatnonzero(parents == k):
            points = _bridge(points, contours[int(h)][:, 0, :].astype(np.int64))
        edges = (points + 1) // 2
        keep = np.ones(len(edges), bool)
        keep[1:] = (edges[1:] != edges[:-1]).any(axis=1)
        edges = edges[keep]
        if len(edges) >= 3:
            polygons.append(edges.astype(np.float64).ravel().tolist())
    return polygons


def polygon_work(polygons: list[list[float]]) -> int:
    """The number of boundary samples pycocotools' rasteriser allocates for `polygons`
    (it walks every edge at 5x resolution), so it can be bounded before it runs."""
    total = 0
    for poly in polygons:
        xy = np.asarray(poly, np.float64).reshape(-1, 2) * 5
        step = np.abs(np.diff(np.vstack([xy, xy[:1]]), axis=0)).max(axis=1)
        total += int(np.ceil(step).sum()) + len(xy)
    return total


def polygons_to_mask(polygons: list[list[float]], *, height: int, width: int) -> np.ndarray:
    """Rasterise COCO polygons (pixel-corner coordinates) with pycocotools; (H, W) bool.

    Raises:
        LimitError: polygons whose edges are far longer than any outline in the image (the
            rasteriser's memory grows with their length).
    """
    if not polygons or height * width == 0:
        return np.zeros((height, width), bool)
    work, allowed = polygon_work(polygons), 5 * (4 * height * width + 4 * (height + width)) + 64
    if work > allowed:
        raise LimitError(
            "<polygons>",
            f"polygon edges of {work // 5} pixels in all are longer than any outline in a "
            f"{width}x{height} image ({allowed // 5})",
        )
    rles = mask_util.frPyObjects(polygons, height, width)
    return _decode(mask_util.merge(rles))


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


# --- export ----------------------------------------------------------------------------------


def export_coco(
    root: str | os.PathLike[str], out: str | os.PathLike[str], *, rle: bool = False
) -> dict[str, int]:
    """Write the dataset's masks as COCO JSON to `out` (atomically); returns counts.

    Args:
        rle: one exact compressed-RLE annotation per (image, grasp type) instead of polygons.

    Raises:
        DatasetError: an invalid dataset; IsADirectoryError: `out` is a folder.
    """
    root, out = Path(root), Path(out)
    if out.is_dir():
        raise DatasetError(out, "is a folder; give the path of the JSON file to write")
    info = read_info(root)
    images: list[dict[str, Any]] = []
    annotations: list[dict[str, Any]] = []

    def add(image_id: int, k: int, segmentation: Any, mask: np.ndarray, crowd: bool) -> None:
        annotations.append(
            {
                "id": len(annotations) + 1,
                "image_id": image_id,
                "category_id": k + 1,
                "segmentation": segmentation,
                "area": float(mask.sum()),
                "bbox": _bbox(mask),
                "iscrowd": int(crowd),
            }
        )

    for image_id, sample_id in enumerate(list_ids(root), start=1):
        path = image_file(root, sample_id)
        found = read_masks(root, sample_id)
        if found is None:
            h, w = check_image_bytes(read_bytes(path, what="image"), source=path)
        else:
            masks, ignore = found
            h, w = masks.shape[1:]
        images.append({"id": image_id, "file_name": f"images/{path.name}", "width": w, "height": h})
        if found is None:
            continue
        for k in range(NUM_CLASSES):
            plain, crowd = masks[k] & ~ignore, masks[k] & ignore
            if plain.any():
                if rle:
                    add(image_id, k, rle_encode_compressed(plain), plain, False)
                else:
                    for poly in mask_to_coco_polygons(plain):
                        region = polygons_to_mask([poly], height=h, width=w) & plain
                        add(image_id, k, [poly], region, False)
            if crowd.any():
                add(image_id, k, rle_encode_compressed(crowd), crowd, True)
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


# --- import ----------------------------------------------------------------------------------


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _read_coco(coco_json: Path) -> dict[str, Any]:
    """Read COCO JSON and check the types of everything import uses, naming the file and key."""
    coco = load_json(read_bytes(coco_json, what="COCO JSON"), source=coco_json)
    if not isinstance(coco, dict) or not {"images", "annotations", "categories"} <= set(coco):
        raise DatasetError(coco_json, "not COCO: needs 'images', 'annotations' and 'categories'")
    for key in ("images", "annotations", "categories"):
        entries = coco[key]
        if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
            raise DatasetError(coco_json, f"'{key}' must be a list of objects")
    for i, img in enumerate(coco["images"]):
        where = f"images[{i}]"
        if "id" not in img or not isinstance(img.get("file_name"), str) or not img["file_name"]:
            raise DatasetError(coco_json, f"{where}: image entry needs 'id' and 'file_name'")
        problem = sample_id_problem(Path(img["file_name"]).stem)
        if "\x00" in img["file_name"] or problem:
            raise DatasetError(
                coco_json,
                f"{where}: file_name {shown(img['file_name'])} gives no usable sample ID: "
                f"{problem or 'it holds a NUL character'}",
            )
        if not _is_int(img["id"]):
            raise DatasetError(
                coco_json, f"{where}: 'id' must be an integer, got {shown(img['id'])}"
            )
        for key in ("width", "height"):
            if key in img and not (_is_int(img[key]) and img[key] > 0):
                raise DatasetError(
                    coco_json, f"{where}: '{key}' must be a positive integer, got {shown(img[key])}"
                )
        if "width" in img and "height" in img:
            check_pixels(img["height"], img["width"], source=coco_json, what=f"{where} size")
    ids = Counter(img["id"] for img in coco["images"])
    dup = [i for i, n in ids.items() if n > 1]
    if dup:
        raise DatasetError(coco_json, f"image id {dup[0]} is used by {ids[dup[0]]} images")
    names = Counter(img["file_name"] for img in coco["images"])
    dup_names = [n for n, c in names.items() if c > 1]
    if dup_names:
        raise DatasetError(coco_json, f"file_name {dup_names[0]!r} is listed more than once")
    for i, cat in enumerate(coco["categories"]):
        if "id" not in cat:
            raise DatasetError(coco_json, f"categories[{i}]: category {shown(cat)} has no 'id'")
        if not _is_int(cat["id"]):
            raise DatasetError(
                coco_json, f"categories[{i}]: 'id' must be an integer, got {shown(cat['id'])}"
            )
        if not isinstance(cat.get("name"), str):
            raise DatasetError(
                coco_json, f"categories[{i}]: 'name' must be a string, got {shown(cat.get('name'))}"
            )
    cat_ids = Counter(cat["id"] for cat in coco["categories"])
    dup_cats = [i for i, n in cat_ids.items() if n > 1]
    if dup_cats:
        raise DatasetError(
            coco_json, f"category id {dup_cats[0]} is used by {cat_ids[dup_cats[0]]} categories"
        )
    image_ids = set(ids)
    for i, ann in enumerate(coco["annotations"]):
        label = f"annotation {shown(ann['id'])}" if "id" in ann else f"annotations[{i}]"
        if "id" in ann and not _is_int(ann["id"]):
            raise DatasetError(coco_json, f"annotations[{i}]: 'id' must be an integer")
        for key in ("image_id", "category_id"):
            if not _is_int(ann.get(key)):
                raise DatasetError(
                    coco_json, f"{label}: '{key}' must be an integer, got {shown(ann.get(key))}"
                )
        if ann["image_id"] not in image_ids:
            raise DatasetError(coco_json, f"{label}: image_id {ann['image_id']} is not in 'images'")
        if ann.get("iscrowd", 0) not in (0, 1):
            raise DatasetError(
                coco_json, f"{label}: 'iscrowd' must be 0 or 1, got {shown(ann.get('iscrowd'))}"
            )
    return coco


def coco_labels(coco_json: str | os.PathLike[str]) -> tuple[Counter[str], Counter[str]]:
    """Category names of a COCO file with their counts: (annotations, images) per name.

    Every category is listed, those without annotations with 0.

    Raises:
        DatasetError: as `import_coco` for the JSON itself (nothing is decoded).
    """
    coco = _read_coco(Path(coco_json))
    names = {cat["id"]: cat["name"] for cat in coco["categories"]}
    shapes: Counter[str] = Counter({name: 0 for name in names.values()})
    images: dict[str, set[Any]] = {name: set() for name in names.values()}
    for ann in coco["annotations"]:
        name = names.get(ann["category_id"])
        if name is not None:
            shapes[name] += 1
            images[name].add(ann["image_id"])
    return shapes, Counter({name: len(ids) for name, ids in images.items()})


def _sample_ids(images: list[dict[str, Any]]) -> dict[int, str]:
    """Image id -> sample ID: the file name's stem, made distinct where stems repeat.

    `a/dup.png` and `b/dup.png` become `a_dup` and `b_dup` (then `dup_<image id>` if that is
    still taken), so that no image replaces another.
    """
    stems = Counter(Path(img["file_name"]).stem for img in images)
    taken = {s for s, n in stems.items() if n == 1}
    out: dict[int, str] = {}
    for img in images:
        name = Path(img["file_name"])
        sid = name.stem
        if stems[sid] > 1:
            parts = [p for p in name.parent.parts if p not in ("", ".", "..", "/", "\\")]
            candidate = "_".join([*parts, sid]) if parts else sid
            if candidate in taken or candidate == sid:
                candidate = f"{sid}_{img['id']}"
            if candidate in taken:
                raise DatasetError(
                    img["file_name"], f"cannot give image id {img['id']} a unique ID"
                )
            sid = candidate
            taken.add(sid)
        out[img["id"]] = sid
    return out


def _polygons(seg: list[Any], *, source: Path, label: str) -> list[list[float]]:
    polygons: list[list[float]] = []
    for poly in seg:
        if not isinstance(poly, list) or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in poly
        ):
            raise DatasetError(source, f"{label}: a polygon must be a flat list of x, y numbers")
        if len(poly) % 2:
            raise DatasetError(source, f"{label}: a polygon must be a flat list of x, y numbers")
        if len(poly) < 6:
            raise DatasetError(source, f"{label}: polygon with fewer than 3 points")
        try:
            values = [float(v) for v in poly]
        except OverflowError:
            raise DatasetError(source, f"{label}: polygon coordinates out of range") from None
        if not all(math.isfinite(v) for v in values):
            raise DatasetError(source, f"{label}: non-finite polygon coordinates")
        if any(abs(v) > MAX_COORDINATE for v in values):
            raise DatasetError(
                source, f"{label}: polygon coordinates beyond +-{MAX_COORDINATE:.0f} pixels"
            )
        polygons.append(values)
    return polygons


def import_coco(
    coco_json: str | os.PathLike[str],
    root: str | os.PathLike[str],
    *,
    images_dir: str | os.PathLike[str] | None = None,
    label_map: LabelMap | None = None,
) -> dict[str, Any]:
    """Make (or extend) a `gtd-v1` dataset from COCO JSON.

    Category names go through `label_map` (see `gtd.label_map`): a category that maps to several
    grasp types gives each of them the annotation's pixels, one that maps to `[]` is ignored;
    without a map, every category name must be a grasp type. The map and its sha256 are added to
    `dataset.yaml`'s `label_maps`.

    All or nothing: everything is checked and written into a temporary dataset first, and moved
    into `root` only when every image succeeded. Polygons and RLEs are decoded with pycocotools
    (the mask PNG) and the pixels traced into labelme polygons (vertices at pixel centres).
    `iscrowd: 1` pixels get the ignore bit besides their grasp type (see the module docstring).
    Image files are looked up under `images_dir` (default: the JSON's folder). Images whose
    file names share a stem get distinct IDs (see `_sample_ids`).

    Returns:
        {"images", "annotations": imported, "ignored": annotations whose category maps to [],
        "crowd": iscrowd annotations, "renamed": {file_name: ID},
        "labels": Counter of category name -> annotations}

    Raises:
        DatasetError: unreadable JSON, wrong types, category names the map does not resolve,
            unknown category ids, missing or unreadable images, bad segmentations, unusable
            sample IDs, naming the file and the annotation.
        LimitError: a declared or decoded size above the pixel limit.
    """
    coco_json = Path(coco_json)
    coco = _read_coco(coco_json)
    label_map = label_map or LabelMap()
    cat_name = {cat["id"]: cat["name"] for cat in coco["categories"]}
    cat_to_classes = {
        cat["id"]: [
            class_index(t)
            for t in label_map.targets(cat["name"], source=coco_json, where=f"category {cat['id']}")
        ]
        for cat in coco["categories"]
    }
    for ann in coco["annotations"]:
        if ann["category_id"] not in cat_to_classes:
            raise DatasetError(
                coco_json,
                f"annotation {shown(ann.get('id'))} has unknown category_id {ann['category_id']}",
            )
    base = Path(images_dir) if images_dir is not None else coco_json.parent
    root = Path(root)
    sample_ids = _sample_ids(coco["images"])
    for i, img in enumerate(coco["images"]):
        problem = sample_id_problem(sample_ids[img["id"]])
        if problem:
            raise DatasetError(
                coco_json, f"images[{i}]: file_name {shown(img['file_name'])}: {problem}"
            )
    by_image: dict[int, list[dict[str, Any]]] = {}
    for ann in coco["annotations"]:
        by_image.setdefault(ann["image_id"], []).append(ann)
    n_ann = n_crowd = n_ignored = 0
    labels: Counter[str] = Counter()
    source = f"COCO import of {coco_json.name}"
    info = DatasetInfo(name=root.name, source=source)
    with staged_dataset(root, info=info) as stage:
        for img in coco["images"]:
            src = base / img["file_name"]
            if not src.is_file():
                raise DatasetError(src, f"image of COCO image id {img['id']} not found")
            data = read_bytes(src, what="image")
            h, w = check_image_bytes(data, source=src)
            if (img.get("height", h), img.get("width", w)) != (h, w):
                raise DatasetError(
                    src,
                    f"size {w}x{h} differs from the COCO entry's {img.get('width')}x{img.get('height')}",
                )
            image = decode_image(data, source=src)
            masks = np.zeros((NUM_CLASSES, h, w), bool)
            ignore = np.zeros((h, w), bool)
            shapes: list[Shape] = []
            for ann in by_image.get(img["id"], []):
                classes = cat_to_classes[ann["category_id"]]
                name = cat_name[ann["category_id"]]
                labels[name] += 1
                if not classes:  # the map ignores this category (checked, not decoded)
                    n_ignored += 1
                    continue
                label = f"annotation {shown(ann.get('id'))}"
                crowd = ann.get("iscrowd", 0) == 1
                flags = {"iscrowd": True} if crowd else {}
                seg = ann.get("segmentation")
                if isinstance(seg, list) and seg:
                    polygons = _polygons(seg, source=coco_json, label=label)
                    try:
                        m = polygons_to_mask(polygons, height=h, width=w)
                    except LimitError as e:
                        raise LimitError(coco_json, f"{label}: {e.reason}") from None
                elif isinstance(seg, dict):
                    try:
                        declared = _rle_size(seg)
                        check_pixels(*declared, source=coco_json, what="RLE")
                        if declared != (h, w):
                            raise DatasetError(
                                coco_json,
                                f"{label}: RLE size {declared} differs from the image's {(h, w)}",
                            )
                        m = rle_decode(seg, source=coco_json)
                    except LimitError as e:
                        raise LimitError(coco_json, f"{label}: {e.reason}") from None
                    except DatasetError:
                        raise
                    except (ValueError, KeyError, TypeError) as e:
                        raise DatasetError(coco_json, f"{label}: bad RLE ({e})") from None
                    if m.shape != (h, w):
                        raise DatasetError(
                            coco_json,
                            f"{label}: RLE size {m.shape} differs from the image's {(h, w)}",
                        )
                else:
                    raise DatasetError(coco_json, f"{label}: no segmentation")
                # labelme's rasteriser includes a polygon's boundary pixels, COCO's takes pixels
                # whose centres are inside: trace the decoded pixels, so that labels and mask agree
                one = np.zeros((NUM_CLASSES, h, w), bool)
                one[classes] = m
                extra = {} if name in GRASP_TYPES else {"source_label": name}
                shapes.extend(
                    Shape(label=n, points=p, flags=dict(flags), extra=dict(extra))
                    for n, p in masks_to_polygons(one, epsilon=0, min_area=0)
                )
                masks[classes] |= m
                if crowd:
                    ignore |= m
                    n_crowd += 1
                n_ann += 1
            sample_id = sample_ids[img["id"]]
            doc = LabelmeDoc(shapes=shapes, image_path="", image_height=h, image_width=w)
            keep = src if src.suffix.lower() in (".png", ".jpg", ".jpeg") else None
            write_sample(
                stage,
                sample_id,
                image=image,
                masks=masks,
                ignore=ignore if ignore.any() else None,
                labels=doc,
                image_source=keep,
            )
    renamed = {
        img["file_name"]: sample_ids[img["id"]]
        for img in coco["images"]
        if sample_ids[img["id"]] != Path(img["file_name"]).stem
    }
    if label_map.path is not None:
        record_label_map(root, label_map, source=source)
    return {
        "images": len(coco["images"]),
        "annotations": n_ann,
        "ignored": n_ignored,
        "crowd": n_crowd,
        "renamed": renamed,
        "labels": labels,
    }


__all__ = [
    "coco_labels",
    "export_coco",
    "import_coco",
    "mask_to_coco_polygons",
    "polygons_to_mask",
    "rle_decode",
    "rle_encode",
    "rle_encode_compressed",
]
