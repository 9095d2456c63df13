"""Bring labelme folders into the `gtd-v1` format and re-derive mask PNGs from labels."""

from __future__ import annotations

import base64
import os
from pathlib import Path

from gtd.dataset import DatasetInfo, Problem, create_dataset, list_ids, read_info, write_sample
from gtd.io import DatasetError, decode_image, read_image, write_png
from gtd.labelme import LabelmeError, doc_masks, read_labelme
from gtd.masks import pack_masks


def import_labelme(
    src: str | os.PathLike[str], root: str | os.PathLike[str]
) -> tuple[int, list[Problem]]:
    """Import every labelme JSON under `src` (recursively) into dataset `root`.

    The image comes from `imagePath` (POSIX or Windows separators, relative to the JSON), else
    from embedded `imageData`, else from an image with the JSON's stem beside it. The sample ID
    is the JSON's stem. Files with problems are skipped and reported; the rest are imported.

    Returns:
        (number imported, problems)
    """
    src, root = Path(src), Path(root)
    if not src.is_dir():
        raise DatasetError(src, "source folder not found")
    create_dataset(
        root,
        None
        if (root / "dataset.yaml").exists()
        else DatasetInfo(name=root.name, source=f"labelme import of {src}"),
    )
    problems: list[Problem] = []
    seen: dict[str, Path] = {}
    n = 0
    for json_path in sorted(src.rglob("*.json")):
        sample_id = json_path.stem
        if sample_id in seen:
            problems.append(
                Problem(str(json_path), f"ID {sample_id!r} also used by {seen[sample_id]}; skipped")
            )
            continue
        try:
            doc = read_labelme(json_path)
            image_path = doc.image_file(json_path) if doc.image_path else None
            source = None
            if image_path is not None and image_path.is_file():
                image, source = read_image(image_path), image_path
            elif doc.image_data:
                image = decode_image(base64.b64decode(doc.image_data), source=json_path)
            else:
                sibling = next(
                    (
                        p
                        for p in json_path.parent.glob(f"{sample_id}.*")
                        if p.suffix.lower() in (".png", ".jpg", ".jpeg")
                    ),
                    None,
                )
                if sibling is None:
                    raise DatasetError(
                        json_path, f"image {doc.image_path!r} not found and no imageData embedded"
                    )
                image, source = read_image(sibling), sibling
            if image.shape[:2] != (doc.image_height, doc.image_width):
                raise DatasetError(
                    json_path,
                    f"imageHeight/imageWidth {doc.image_height}x{doc.image_width} differ from the image's {image.shape[0]}x{image.shape[1]}",
                )
            doc.image_data = None  # the image lives in images/, not inside the JSON
            keep = (
                source
                if source is not None and source.suffix.lower() in (".png", ".jpg", ".jpeg")
                else None
            )
            write_sample(root, sample_id, image=image, labels=doc, image_source=keep)
        except (LabelmeError, DatasetError) as e:
            problems.append(Problem(e.path, e.reason))
            continue
        except ValueError as e:
            problems.append(Problem(str(json_path), str(e)))
            continue
        seen[sample_id] = json_path
        n += 1
    return n, problems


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
            masks = doc_masks(read_labelme(label_path))
        except LabelmeError as e:
            problems.append(Problem(e.path, e.reason))
            continue
        write_png(root / "masks" / f"{sample_id}.png", pack_masks(masks))
        n += 1
    return n, problems
