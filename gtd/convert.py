"""Bring labelme folders into the `gtd-v1` format and re-derive mask PNGs from labels."""

from __future__ import annotations

import base64
import glob
import os
from pathlib import Path

from gtd.dataset import DatasetInfo, Problem, list_ids, read_info, write_sample
from gtd.errors import DatasetError
from gtd.io import check_image_bytes, decode_image, read_bytes, write_png
from gtd.labelme import LabelmeError, doc_ignore, doc_masks, read_labelme
from gtd.masks import pack_masks
from gtd.staging import staged_dataset


def import_labelme(
    src: str | os.PathLike[str], root: str | os.PathLike[str]
) -> tuple[int, list[Problem]]:
    """Import every labelme JSON under `src` (recursively) into dataset `root`.

    The image comes from `imagePath` (POSIX or Windows separators, relative to the JSON), else
    from embedded `imageData`, else from an image with the JSON's stem beside it. The sample ID
    is the JSON's stem. A file with a problem (schema, a missing, unreadable or oversized image,
    an ID another file already has) is named, skipped and reported; the rest is imported. Every
    image's size is read from its header and checked against the JSON and the pixel limit before
    it is decoded. The samples are written into a temporary dataset that is moved into `root`
    only at the end, so an interrupted import changes nothing.

    Returns:
        (number imported, problems)

    Raises:
        DatasetError: `src` is not a folder, or `root` has an invalid dataset.yaml.
    """
    src, root = Path(src), Path(root)
    if not src.is_dir():
        raise DatasetError(src, "source folder not found")
    problems: list[Problem] = []
    seen: dict[str, Path] = {}
    n = 0
    inside_root = root.resolve()
    files = sorted(p for p in src.rglob("*.json") if not p.resolve().is_relative_to(inside_root))
    info = DatasetInfo(name=root.name, source=f"labelme import of {src}")
    with staged_dataset(root, info=info) as stage:
        for json_path in files:
            sample_id = json_path.stem
            if not sample_id or sample_id.startswith("."):
                problems.append(Problem(str(json_path), "hidden file name: no usable ID; skipped"))
                continue
            if sample_id in seen:
                problems.append(
                    Problem(
                        str(json_path), f"ID {sample_id!r} also used by {seen[sample_id]}; skipped"
                    )
                )
                continue
            try:
                _import_one(json_path, stage, sample_id)
            except DatasetError as e:  # LabelmeError and LimitError too
                problems.append(Problem(e.path, e.reason))
                continue
            except ValueError as e:  # bad base64 in imageData
                problems.append(Problem(str(json_path), str(e)))
                continue
            seen[sample_id] = json_path
            n += 1
    return n, problems


def _import_one(json_path: Path, stage: Path, sample_id: str) -> None:
    doc = read_labelme(json_path)
    declared = (doc.image_height, doc.image_width)
    image_path = doc.image_file(json_path) if doc.image_path else None
    source: Path | None = None
    if image_path is not None and image_path.is_file():
        data, source, where = read_bytes(image_path, what="image"), image_path, image_path
    elif doc.image_data:
        data, where = base64.b64decode(doc.image_data), json_path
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
