"""Bring labelme folders into the `gtd-v1` format and re-derive mask PNGs from labels."""

from __future__ import annotations

import base64
import dataclasses
import glob
import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from gtd.dataset import (
    DatasetInfo,
    Problem,
    list_ids,
    read_info,
    sample_id_problem,
    write_sample,
)
from gtd.errors import DatasetError
from gtd.io import check_image_bytes, decode_image, read_bytes, write_png
from gtd.label_map import LabelMap, record_label_map
from gtd.labelme import LabelmeDoc, LabelmeError, Shape, doc_ignore, doc_masks, read_labelme
from gtd.masks import pack_masks
from gtd.staging import staged_dataset


@dataclass
class LabelmeImport:
    """What `import_labelme` did.

    Attributes:
        imported: number of files imported.
        problems: the files skipped, each with its reason.
        labels: source label -> number of shapes with it in the imported files.
        label_map: the map the labels went through (the empty map without `--map`).
    """

    imported: int
    problems: list[Problem]
    labels: Counter[str]
    label_map: LabelMap


def import_labelme(
    src: str | os.PathLike[str],
    root: str | os.PathLike[str],
    *,
    label_map: LabelMap | None = None,
) -> LabelmeImport:
    """Import every labelme JSON under `src` (recursively) into dataset `root`.

    The image is read as labelme reads it: embedded `imageData` first (written out as the
    dataset's image), then `imagePath` (POSIX or Windows separators, relative to the JSON), then
    an image with the JSON's stem beside it. Labels go through `label_map` (see
    `gtd.label_map`); without one they must be grasp types. The sample ID is the JSON's stem and
    must pass `gtd.dataset.sample_id_problem`. A file with a problem (schema, an unmapped label,
    a missing, unreadable or oversized image, an unusable ID, an ID another file already has) is
    named, skipped and reported; the rest is imported. Every image's size is read from its
    header and checked against the JSON and the pixel limit before it is decoded. The samples
    are written into a temporary dataset that is moved into `root` only at the end, so an
    interrupted import changes nothing; the map and its sha256 are then added to
    `dataset.yaml`'s `label_maps`.

    Raises:
        DatasetError: `src` is not a folder or holds no labelme files, or `root` has an invalid
            dataset.yaml.
    """
    src, root = Path(src), Path(root)
    if not src.is_dir():
        raise DatasetError(src, "source folder not found")
    label_map = label_map or LabelMap()
    problems: list[Problem] = []
    labels: Counter[str] = Counter()
    seen: dict[str, Path] = {}
    n = 0
    inside_root = root.resolve()
    every_json = sorted(src.rglob("*.json"))
    files = [p for p in every_json if not p.resolve().is_relative_to(inside_root)]
    if not files:  # a wrong folder must not leave an empty dataset behind
        where = f" outside {root} (its own labels are not imported again)" if every_json else ""
        raise DatasetError(src, f"no labelme .json files in this folder or below{where}")
    source = f"labelme import of {src}"
    info = DatasetInfo(name=root.name, source=source)
    with staged_dataset(root, info=info) as stage:
        for json_path in files:
            sample_id = json_path.stem
            problem = sample_id_problem(sample_id)
            if problem:
                problems.append(Problem(str(json_path), f"{problem}; skipped"))
                continue
            if sample_id in seen:
                problems.append(
                    Problem(
                        str(json_path), f"ID {sample_id!r} also used by {seen[sample_id]}; skipped"
                    )
                )
                continue
            try:
                found = _import_one(json_path, stage, sample_id, label_map)
            except DatasetError as e:  # LabelmeError and LimitError too
                problems.append(Problem(e.path, e.reason))
                continue
            except ValueError as e:  # bad base64 in imageData
                problems.append(Problem(str(json_path), str(e)))
                continue
            labels.update(found)
            seen[sample_id] = json_path
            n += 1
    if label_map.path is not None and n:
        record_label_map(root, label_map, source=source)
    return LabelmeImport(imported=n, problems=problems, labels=labels, label_map=label_map)


def labelme_labels(
    src: str | os.PathLike[str],
) -> tuple[Counter[str], Counter[str], int, list[Problem]]:
    """The labels of every labelme JSON under `src`: (shapes per label, files per label, files
    read, problems), without reading any image.

    Raises:
        DatasetError: `src` is not a folder.
    """
    src = Path(src)
    if not src.is_dir():
        raise DatasetError(src, "source folder not found")
    shapes: Counter[str] = Counter()
    files: Counter[str] = Counter()
    problems: list[Problem] = []
    n = 0
    for json_path in sorted(src.rglob("*.json")):
        try:
            doc = read_labelme(json_path, grasp_labels=False)
        except DatasetError as e:
            problems.append(Problem(e.path, e.reason))
            continue
        found = Counter(s.label for s in doc.shapes)
        shapes.update(found)
        files.update(found.keys())
        n += 1
    return shapes, files, n, problems


def _import_one(json_path: Path, stage: Path, sample_id: str, label_map: LabelMap) -> Counter[str]:
    """Import one labelme file; returns its shapes' source labels, counted."""
    raw = read_labelme(json_path, grasp_labels=False)
    doc = map_labels(raw, label_map, source=json_path)
    declared = (doc.image_height, doc.image_width)
    source: Path | None = None
    if doc.image_data:  # labelme's LabelFile reads imageData first, imagePath only without it
        try:
            data = base64.b64decode(doc.image_data, validate=False)
        except ValueError:
            raise LabelmeError(json_path, "'imageData' is not base64") from None
        where = json_path
    else:
        image_path = doc.image_file(json_path) if doc.image_path else None
        if image_path is not None and image_path.is_file():
            data, source, where = read_bytes(image_path, what="image"), image_path, image_path
        else:
            sibling = next(
                (
                    p
                    for p in sorted(json_path.parent.glob(f"{glob.escape(sample_id)}.*"))
                    if p.suffix.lower() in (".png", ".jpg", ".jpeg") and p.is_file()
                ),
                None,
            )
            if sibling is None:
                raise DatasetError(
                    json_path, f"image {doc.image_path!r} not found and no imageData embedded"
                )
            data, source, where = read_bytes(sibling, what="image"), sibling, sibling
    h, w = check_image_bytes(data, source=where, what="imageData" if source is None else "image")
    if (h, w) != declared:
        raise DatasetError(
            json_path,
            f"imageHeight/imageWidth {declared[0]}x{declared[1]} differ from the image's {h}x{w}",
        )
    image = decode_image(data, source=where)
    doc.image_data = None  # the image lives in images/, not inside the JSON
    keep = (
        source
        if source is not None and source.suffix.lower() in (".png", ".jpg", ".jpeg")
        else None
    )
    write_sample(stage, sample_id, image=image, labels=doc, image_source=keep)
    return Counter(s.label for s in raw.shapes)


def map_labels(
    doc: LabelmeDoc, label_map: LabelMap, *, source: str | os.PathLike[str]
) -> LabelmeDoc:
    """A copy of `doc` whose shapes carry grasp types: each shape once per grasp type its label
    maps to (none for `[]`), with the original label kept in the shape's `source_label` key
    where it differs.

    Raises:
        LabelmeError: a label the map does not resolve, naming `source` and the shape.
    """
    shapes: list[Shape] = []
    for i, s in enumerate(doc.shapes):
        for t in label_map.targets(s.label, source=source, where=f"shape {i}", error=LabelmeError):
            extra = dict(s.extra)
            if t != s.label:
                extra["source_label"] = s.label
            shapes.append(dataclasses.replace(s, label=t, flags=dict(s.flags), extra=extra))
    return dataclasses.replace(doc, shapes=shapes)


def rebuild_masks(root: str | os.PathLike[str]) -> tuple[int, list[Problem]]:
    """Re-derive `masks/ID.png` from `labels/ID.json` for every labelled image; returns (written, problems)."""
    root = Path(root)
    read_info(root)
    problems: list[Problem] = []
    n = 0
    for sample_id in list_ids(root):
        label_path = root / "labels" / f"{sample_id}.json"
        if not label_path.is_file():
            continue
        try:
            doc = read_labelme(label_path)
        except LabelmeError as e:
            problems.append(Problem(e.path, e.reason))
            continue
        packed = pack_masks(doc_masks(doc), ignore=doc_ignore(doc))
        write_png(root / "masks" / f"{sample_id}.png", packed)
        n += 1
    return n, problems
