"""`gtd-annotate`: a local web page for drawing grasp-type polygons on a `gtd-v1` dataset folder.

The server is the standard library's `ThreadingHTTPServer`; the page (annotate/static/) is plain
HTML, JavaScript and CSS with no build step. JSON API (IDs are image file stems):

    GET  /api/config            grasp-type palette, what is available (pre-annotation, model assist)
    GET  /api/images            every image with its review status (gtd.review)
    GET  /api/image/ID          the image bytes
    GET  /api/depth/ID          depth/ID.png colour-mapped for viewing (PNG), 404 without depth
    GET  /api/labels/ID         labelme JSON of the image (a fresh document if there is none)
    PUT  /api/labels/ID         save labelme JSON: validated, then label and mask written together
                                (?replace=1 replaces a label file that does not parse)
    POST /api/preannotate/ID    polygons proposed from a checkpoint's probability maps
    POST /api/assist/ID         {"box", "positive"?, "negative"?, "type"?} -> {"points"}: GrabCut, or
                                one grasp type's probability map with --checkpoint
    POST /api/brush/ID          {"points", "shape_type"?, "strokes"} -> {"polygons"}: brush edits

Safety: nothing outside ROOT is read or written (IDs are plain file names; every path is resolved,
symlinks included, and must stay under ROOT), request bodies are size-limited, saves are validated
before anything is written, and saves of one image are serialised by a lock so two tabs never
interleave: the later save wins and the files are always whole. A save stages both files first and
then renames them into place, rolling the mask back if the label cannot follow, so a label and its
mask always belong to the same save. Embedded images (labelme `mask` shapes, `imageData`) are
checked by their declared size before anything is decoded. Requests must name this server in their
Host header and writes must be `application/json` from this page's origin (or one allowed with
`--allow-origin`), on any listen address, so other web sites open in the same browser cannot read
or write labels (DNS rebinding, cross-site form posts). Every failure is answered with a JSON error
naming paths relative to ROOT; stalled connections time out.
"""

from __future__ import annotations

import argparse
import base64
import binascii
import contextlib
import dataclasses
import ipaddress
import json
import os
import re
import sys
import tempfile
import threading
import urllib.parse
from collections import OrderedDict
from collections.abc import Callable, Sequence
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from annotate import assist
from gtd import dataset as gtd_dataset
from gtd import labelme, review
from gtd.errors import report_error
from gtd.io import DatasetError, LimitError, encode_png, image_header_size, read_image, read_raw
from gtd.masks import masks_to_polygons, pack_masks
from gtd.taxonomy import GRASP_TYPES, IGNORE_BIT, TAXONOMY

DEFAULT_PORT = 8765
DEFAULT_MAX_BODY = 8 * 1024 * 1024
"""Largest accepted request body in bytes: far above any hand-drawn labelme document."""
DEFAULT_MAX_PIXELS = 40_000_000
"""Largest image, embedded mask or imageData accepted, in pixels (declared size, checked first)."""
DEFAULT_TIMEOUT = 30.0
"""Seconds a connection may stall (while sending a request or between requests)."""
MAX_LABEL_FILE = 64 * 1024 * 1024
"""Label files larger than this many bytes are not read."""
MAX_CLICKS = 200
MAX_BRUSH_POINTS = 20_000

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
_CONTENT_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}
_STATIC_DIR = Path(__file__).resolve().parent / "static"
_STATIC_FILES = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/static/app.js": ("app.js", "text/javascript; charset=utf-8"),
    "/static/style.css": ("style.css", "text/css; charset=utf-8"),
}
_ID_ENDPOINTS = (
    "/api/image/",
    "/api/depth/",
    "/api/labels/",
    "/api/preannotate/",
    "/api/assist/",
    "/api/brush/",
)
# An ID is one file name: no separators, no NUL, no leading dot (so no "." or ".." either).
_ID_RE = re.compile(r"^[^/\\\x00-\x1f.][^/\\\x00-\x1f]*$")
# Temporary files of gtd.io.atomic_open and of this server's saves: ".NAME.XXXXXXXX.tmp".
_TEMP_RE = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")
_WILDCARD_HOSTS = {"", "0.0.0.0", "::"}


class ProbsPredictor(Protocol):
    """What pre-annotation and assist-by-type need of `models.load_predictor(path)`."""

    def probs(self, image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
        """(H, W, 3) uint8 RGB, (H, W) float32 metres or None -> (6, H, W) float32."""
        ...


class HttpError(Exception):
    """A request refused with an HTTP status and a message for the page."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


@dataclasses.dataclass(frozen=True)
class Preannotation:
    """How a model's probabilities become proposed polygons.

    Attributes:
        predictor: has `probs(image, depth)` -> (6, H, W) float32 in [0, 1] at the image's size
            (a `models.load_predictor` result).
        threshold: a pixel belongs to grasp type k where probs[k] >= threshold (one value, or
            six, one per grasp type, as checkpoints store them).
        epsilon: Douglas-Peucker tolerance in pixels for simplifying the traced contours.
        min_area: proposals smaller than this many pixels are dropped.
        needs_depth: the model takes RGB-D input; depth/ID.png is read for it.
    """

    predictor: ProbsPredictor
    threshold: float | tuple[float, ...] = 0.5
    epsilon: float = 1.5
    min_area: float = 16.0
    needs_depth: bool = False

    def thresholds(self) -> np.ndarray:
        """(6,) float32 per-type thresholds."""
        return np.broadcast_to(np.asarray(self.threshold, np.float32), (len(TAXONOMY),)).copy()


def check_id(image_id: str) -> str:
    """Return `image_id` if it is a plain file stem, else raise a 403 `HttpError`.

    Refuses separators (so `..` segments and absolute paths), leading dots, control characters.
    """
    if not _ID_RE.match(image_id) or len(image_id) > 255:
        raise HttpError(403, f"forbidden image id {image_id!r}")
    return image_id


def contained(root: Path, path: Path) -> Path:
    """Resolve `path` (following symlinks) and check it lies under the resolved `root`.

    Raises:
        HttpError: 404 if it does not exist, 403 if it resolves outside `root`.
    """
    try:
        resolved = path.resolve(strict=True)
    except FileNotFoundError:
        raise HttpError(404, f"{path.relative_to(root)}: not found") from None
    except (OSError, RuntimeError):  # symlink loops and the like
        raise HttpError(403, f"{path.relative_to(root)}: cannot be resolved") from None
    if not resolved.is_relative_to(root):
        raise HttpError(403, f"{path.relative_to(root)}: points outside the dataset root")
    return resolved


def writable_target(root: Path, path: Path) -> Path:
    """Check that writing `path` (via temp file + `os.replace` in its folder) stays under `root`.

    The folder must resolve under `root`; an existing file there is replaced, not followed, so a
    symlink at `path` cannot redirect the write, but we still refuse one that points outside.

    Raises:
        HttpError: 403 if the folder or an existing link leads outside `root`.
    """
    folder = path.parent
    if folder.exists() or folder.is_symlink():
        contained(root, folder)
    elif not folder.parent.resolve().is_relative_to(root):
        raise HttpError(403, f"{folder.relative_to(root)}: points outside the dataset root")
    if path.is_symlink():
        contained(root, path)
    return path


def remove_leftover_temp_files(root: Path) -> list[str]:
    """Delete the `.NAME.XXXXXXXX.tmp` files that a killed run left in labels/ and masks/.

    Only plain files whose names match the temporary-file pattern of `gtd.io.atomic_open` (and of
    this server's saves) are removed; nothing else is touched.

    Returns:
        Notes for the console, one per removed file.
    """
    notes = []
    for name in ("labels", "masks"):
        folder = root / name
        if not folder.is_dir() or folder.is_symlink():
            continue
        for entry in folder.iterdir():
            if _TEMP_RE.match(entry.name) and entry.is_file() and not entry.is_symlink():
                try:
                    entry.unlink()
                except OSError as e:
                    notes.append(f"could not remove leftover {name}/{entry.name}: {e.strerror}")
                else:
                    notes.append(f"removed leftover temporary file {name}/{entry.name}")
    return notes


def prepare_root(root: str | os.PathLike[str]) -> tuple[Path, list[str]]:
    """Turn ROOT into a `gtd-v1` dataset folder if it is not one yet, moving nothing.

    A folder with `dataset.yaml` is used as it is (after `gtd.dataset.read_info` checks it). A
    folder with `images/` gets `dataset.yaml` and the other folders of the layout. A folder with
    images lying loose in it (and no `images/`) gets `images/` holding hard links to them (copies
    where the file system cannot link), with lower-case extensions; the originals stay in place.
    Temporary files left by a killed run are removed. A missing ROOT is an error: nothing is
    created for it.

    Returns:
        The resolved root and notes on what was created or removed, for the console.

    Raises:
        DatasetError: ROOT does not exist, is not a folder, holds no images, or has an invalid
            `dataset.yaml`.
    """
    given = Path(root)
    if not given.exists():
        raise DatasetError(given, "does not exist")
    path = given.resolve()
    if not path.is_dir():
        raise DatasetError(given, "not a folder")
    if (path / "dataset.yaml").exists():
        gtd_dataset.read_info(path)
        if not (path / "images").is_dir():
            raise DatasetError(path / "images", "folder not found")
        gtd_dataset.create_dataset(path)  # adds missing labels/, masks/, ... ; keeps dataset.yaml
        return path, remove_leftover_temp_files(path)
    notes: list[str] = []
    images = path / "images"
    if not images.is_dir():
        # Symlinks are left out: linking their targets would bring files from outside ROOT in.
        loose = sorted(
            p
            for p in path.iterdir()
            if p.is_file() and not p.is_symlink() and p.suffix.lower() in IMAGE_SUFFIXES
        )
        if not loose:
            raise DatasetError(
                path, f"no images/ folder and no {'/'.join(IMAGE_SUFFIXES)} files in it"
            )
        images.mkdir()
        taken: set[str] = set()
        for src in loose:
            if src.stem in taken or not _ID_RE.match(src.stem):
                notes.append(f"left out {src.name}: its name is not a usable, unique image ID")
                continue
            taken.add(src.stem)
            dst = images / (src.stem + src.suffix.lower())
            try:
                os.link(src, dst)
            except OSError:  # another file system, or links not supported
                dst.write_bytes(src.read_bytes())
        notes.insert(0, f"linked {len(taken)} loose images into {images} (originals left in place)")
    sizes = set()
    for p in images.iterdir():
        if p.suffix.lower() in IMAGE_SUFFIXES:
            with contextlib.suppress(ValueError, OSError):
                sizes.add(image_header_size(p.read_bytes())[::-1])
    if not sizes:
        raise DatasetError(images, "no readable images")
    info = gtd_dataset.DatasetInfo(
        name=path.name,
        image_size=list(sizes.pop()) if len(sizes) == 1 else None,
        source="images labelled with gtd-annotate",
    )
    gtd_dataset.create_dataset(path, info)
    notes.append(f"created {path / 'dataset.yaml'} and the gtd-v1 folders beside images/")
    return path, notes + remove_leftover_temp_files(path)


# ---------------------------------------------------------------------- embedded images
def check_embedded_images(
    obj: Any, *, height: int, width: int, max_pixels: int = DEFAULT_MAX_PIXELS
) -> None:
    """Refuse labelme `mask` shapes and `imageData` whose images are too large, before decoding.

    A `mask` shape's PNG may be at most its box (spanned by its two points, plus one pixel for
    either corner convention) and never larger than the image; `imageData` may be at most the
    image. Both are also held to `max_pixels`. Malformed entries are left to the labelme reader.

    Raises:
        HttpError: 413 naming the shape or `imageData` and both sizes.
    """
    if not isinstance(obj, dict):
        return
    data = obj.get("imageData")
    if isinstance(data, str) and data:
        h, w = _declared_b64(data, "imageData")
        if h is not None and w is not None and (h > height or w > width or h * w > max_pixels):
            raise HttpError(
                413,
                f"imageData declares a {w}x{h} image; the image is {width}x{height} "
                f"(limit {max_pixels} pixels): not decoded",
            )
    shapes = obj.get("shapes")
    if not isinstance(shapes, list):
        return
    for i, s in enumerate(shapes):
        if not isinstance(s, dict) or s.get("shape_type") != "mask":
            continue
        mask = s.get("mask")
        if not isinstance(mask, str):
            continue
        h, w = _declared_b64(mask, f"shape {i}: its mask PNG")
        if h is None or w is None:
            continue
        try:
            pts = np.asarray(s.get("points"), np.float64).reshape(2, 2)
            box_w = int(np.ceil(abs(pts[1, 0] - pts[0, 0]))) + 2
            box_h = int(np.ceil(abs(pts[1, 1] - pts[0, 1]))) + 2
        except (TypeError, ValueError, OverflowError):
            box_w, box_h = width, height
        if not np.isfinite([box_w, box_h]).all():
            box_w, box_h = width, height
        limit_w, limit_h = min(box_w, width), min(box_h, height)
        if w > limit_w or h > limit_h or w * h > max_pixels:
            raise HttpError(
                413,
                f"shape {i}: its mask PNG declares {w}x{h} pixels, more than its "
                f"{limit_w}x{limit_h} box in the {width}x{height} image: not decoded",
            )


def _declared_b64(text: str, what: str) -> tuple[int | None, int | None]:
    # Only the first bytes are needed for the header; base64 decodes in 4-character groups.
    head = text[: 64 * 1024]
    head = head[: len(head) - len(head) % 4]
    try:
        try:
            return image_header_size(base64.b64decode(head))
        except (ValueError, binascii.Error) as e:
            if isinstance(e, LimitError):
                raise
        try:  # a header beyond the first 64 KiB (JPEG with large metadata): decode all of it
            return image_header_size(base64.b64decode(text))
        except (ValueError, binascii.Error) as e:
            if isinstance(e, LimitError):
                raise
            return None, None  # not an image: the reader says so
    except LimitError as e:
        raise HttpError(413, f"{what} {e}: not decoded") from None


# ---------------------------------------------------------------------- the store
class AnnotationStore:
    """Reads images and labels of one dataset root and saves labels with their masks.

    Every method takes an image ID (a file stem in `images/`) and checks it and every path it
    builds (see `check_id`, `contained`). Saves of one ID are serialised by a per-ID lock.
    """

    def __init__(
        self,
        root: Path,
        *,
        preannotation: Preannotation | None = None,
        max_pixels: int = DEFAULT_MAX_PIXELS,
    ) -> None:
        self.root = root.resolve()
        self.preannotation = preannotation
        self.max_pixels = max_pixels
        self._locks: dict[str, threading.Lock] = {}
        self._locks_guard = threading.Lock()
        self._predict_lock = threading.Lock()
        self._sizes: dict[tuple[str, int, int], tuple[int, int]] = {}
        self._docs: dict[str, tuple[tuple[int, int], dict[str, Any]]] = {}
        self._statuses: dict[str, tuple[tuple[int, int], str]] = {}
        self._probs_cache: OrderedDict[tuple[str, int, int], np.ndarray] = OrderedDict()

    # -- paths ---------------------------------------------------------------------------
    def _dir(self, name: str) -> Path:
        return self.root / name

    def rel(self, path: str | os.PathLike[str]) -> str:
        """`path` relative to ROOT for messages (absolute paths never reach the page)."""
        p = Path(path)
        try:
            return str(p.relative_to(self.root))
        except ValueError:
            try:
                return str(p.resolve().relative_to(self.root))
            except (ValueError, OSError):
                return p.name

    def image_path(self, image_id: str) -> Path:
        """The image file of `image_id`, resolved and checked (403/404 `HttpError`)."""
        check_id(image_id)
        for suffix in IMAGE_SUFFIXES + tuple(s.upper() for s in IMAGE_SUFFIXES):
            candidate = self._dir("images") / f"{image_id}{suffix}"
            if candidate.exists() or candidate.is_symlink():
                return contained(self.root, candidate)
        raise HttpError(404, f"no image {image_id!r} in images/")

    def labels_path(self, image_id: str) -> Path:
        return self._dir("labels") / f"{check_id(image_id)}.json"

    def mask_path(self, image_id: str) -> Path:
        return self._dir("masks") / f"{check_id(image_id)}.png"

    def depth_path(self, image_id: str) -> Path:
        return self._dir("depth") / f"{check_id(image_id)}.png"

    def _lock(self, image_id: str) -> threading.Lock:
        with self._locks_guard:
            return self._locks.setdefault(image_id, threading.Lock())

    # -- reading -------------------------------------------------------------------------
    def list_images(self) -> list[dict[str, Any]]:
        """Every image in `images/` (links out of ROOT left out) with its review status.

        Returns:
            [{"id", "file", "labelled": labels/ID.json exists, "status": gtd.review state,
              "problem": why the label file could not be read (only when it could not)}].
        """
        folder = self._dir("images")
        try:
            contained(self.root, folder)
        except HttpError:
            return []
        labels = self._dir("labels")
        label_files: dict[str, Path] = {}
        if labels.is_dir() and labels.resolve().is_relative_to(self.root):
            label_files = {
                p.stem: p
                for p in labels.iterdir()
                if p.suffix == ".json" and not p.name.startswith(".")
            }
        out = []
        for entry in sorted(folder.iterdir(), key=lambda p: p.name):
            if entry.suffix.lower() not in IMAGE_SUFFIXES or not _ID_RE.match(entry.stem):
                continue
            try:
                contained(self.root, entry)
            except HttpError:
                continue
            item: dict[str, Any] = {"id": entry.stem, "file": entry.name}
            label_file = label_files.get(entry.stem)
            item["labelled"] = label_file is not None
            item["status"] = "todo"
            if label_file is not None:
                try:
                    item["status"] = self._status(label_file)
                except (DatasetError, HttpError) as e:
                    item["status"] = "labelled"
                    item["problem"] = e.reason if isinstance(e, DatasetError) else e.message
            out.append(item)
        return out

    def _status(self, label_file: Path) -> str:
        contained(self.root, label_file)
        stat = label_file.stat()
        key = (stat.st_mtime_ns, stat.st_size)
        cached = self._statuses.get(label_file.name)
        if cached is not None and cached[0] == key:
            return cached[1]
        if stat.st_size > MAX_LABEL_FILE:
            raise HttpError(413, f"larger than {MAX_LABEL_FILE} bytes")
        status = review.read_status(label_file)
        self._statuses[label_file.name] = (key, status)
        return status

    def image_bytes(self, image_id: str) -> tuple[bytes, str]:
        """Return the encoded image and its content type."""
        path = self.image_path(image_id)
        return path.read_bytes(), _CONTENT_TYPES[path.suffix.lower()]

    def image_size(self, image_id: str) -> tuple[int, int]:
        """Return (height, width) of the image from its header, checked against `max_pixels`."""
        path = self.image_path(image_id)
        stat = path.stat()
        key = (str(path), stat.st_mtime_ns, stat.st_size)
        size = self._sizes.get(key)
        if size is None:
            try:
                size = image_header_size(path.read_bytes())
            except ValueError:
                raise HttpError(422, f"images/{path.name}: not a readable image") from None
            if size[0] * size[1] > self.max_pixels:
                raise HttpError(
                    413,
                    f"images/{path.name}: {size[1]}x{size[0]} is over the limit of "
                    f"{self.max_pixels} pixels (gtd-annotate --max-pixels)",
                )
            self._sizes[key] = size
        return size

    def read_image(self, image_id: str) -> np.ndarray:
        """The image as (H, W, 3) uint8 RGB, size-checked before decoding."""
        height, width = self.image_size(image_id)
        path = self.image_path(image_id)
        try:
            image = read_image(path)
        except DatasetError as e:
            raise HttpError(422, f"images/{path.name}: {e.reason}") from None
        if image.shape[:2] != (height, width):  # replaced since the size was read
            raise HttpError(409, f"images/{path.name} changed while being read; try again")
        return image

    def _parse_document(
        self, obj: Any, *, height: int, width: int, source: str, prefix: str
    ) -> labelme.LabelmeDoc:
        """A labelme document checked (embedded image sizes, schema) against its image; errors
        are HttpErrors whose message starts with `prefix`."""
        try:
            check_embedded_images(obj, height=height, width=width, max_pixels=self.max_pixels)
        except HttpError as e:
            raise HttpError(e.status, f"{prefix}: {e.message}") from None
        try:
            return labelme.parse_labelme(obj, source=source)
        except labelme.LabelmeError as e:
            raise HttpError(422, f"{prefix}: {e.reason}") from None

    def _read_label_file(self, path: Path, height: int, width: int) -> labelme.LabelmeDoc:
        """Parse an existing label file; embedded images are size-checked before decoding.

        Raises:
            HttpError: 422 (or 413) with the reason, naming the file relative to ROOT.
        """
        name = f"labels/{path.name}"
        contained(self.root, path)
        try:
            if path.stat().st_size > MAX_LABEL_FILE:
                raise HttpError(413, f"{name} is larger than {MAX_LABEL_FILE} bytes; not read")
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:
            reason = e.strerror if isinstance(e, OSError) else "not UTF-8 text"
            raise HttpError(422, f"{name} cannot be read: {reason}") from None
        try:
            obj = json.loads(text)
        except json.JSONDecodeError as e:
            raise HttpError(
                422, f"{name} cannot be opened: invalid JSON at line {e.lineno} column {e.colno}"
            ) from None
        doc = self._parse_document(
            obj, height=height, width=width, source=name, prefix=f"{name} cannot be opened"
        )
        if (doc.image_height, doc.image_width) != (height, width):
            raise HttpError(
                422,
                f"{name} is for a {doc.image_width}x{doc.image_height} image, "
                f"but the image is {width}x{height}",
            )
        return doc

    def load_labels(self, image_id: str) -> dict[str, Any]:
        """The page's view of one image: its labelme document, or a fresh one.

        `imageData` is sent as null (saves drop it anyway), so embedded images are not sent back
        and forth. Parsed documents are cached per file version.

        Returns:
            {"id", "width", "height", "exists": bool, "doc": labelme JSON object,
             "status": review state, "depth": depth/ID.png exists,
             "mask_without_labels": bool (a mask PNG that saving would replace)}.

        Raises:
            HttpError: 422 with the reason if the existing JSON is invalid.
        """
        height, width = self.image_size(image_id)
        image_file = self.image_path(image_id)
        path = self.labels_path(image_id)
        exists = path.exists() or path.is_symlink()
        if exists:
            contained(self.root, path)
            stat = path.stat()
            key = (stat.st_mtime_ns, stat.st_size)
            cached = self._docs.get(image_id)
            if cached is not None and cached[0] == key:
                obj = cached[1]
            else:
                doc = self._read_label_file(path, height, width)
                obj = labelme.to_dict(dataclasses.replace(doc, image_data=None))
                self._docs[image_id] = (key, obj)
            status = review.status_from_flags(obj.get("flags"))
        else:
            obj = labelme.to_dict(
                labelme.LabelmeDoc(
                    shapes=[],
                    image_path=_image_path_field(image_file),
                    image_height=height,
                    image_width=width,
                )
            )
            status = "todo"
        mask = self.mask_path(image_id)
        return {
            "id": image_id,
            "width": width,
            "height": height,
            "exists": exists,
            "doc": obj,
            "status": status,
            "depth": self.depth_path(image_id).is_file(),
            "mask_without_labels": not exists and mask.exists(),
        }

    # -- writing -------------------------------------------------------------------------
    def save_labels(self, image_id: str, body: bytes, *, replace: bool = False) -> dict[str, Any]:
        """Validate a labelme document sent by the page and write it with its mask.

        Nothing is written unless the whole document is valid. `imagePath` is set to the image
        relative to `labels/` and `imageData` to null. The mask PNG keeps the existing ignore bit.
        Both files are staged as temporary files first, then renamed into place, mask first; if
        the label cannot follow, the old mask is put back. An existing label file that does not
        parse is only replaced when `replace` is true.

        Returns:
            {"id", "shapes": count, "status", "pixels": {grasp type: labelled pixel count}}.

        Raises:
            HttpError: 400 for bad JSON, 413/422 for schema problems, 403/404 for paths,
                409 for an unparsable label file without `replace`, 500 when a write fails.
        """
        image_file = self.image_path(image_id)
        height, width = self.image_size(image_id)
        labels_file = writable_target(self.root, self.labels_path(image_id))
        mask_file = writable_target(self.root, self.mask_path(image_id))
        try:
            obj = json.loads(body.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise HttpError(400, f"not a JSON document: {e}") from None
        doc = self._parse_document(
            obj, height=height, width=width, source=f"labels/{labels_file.name}", prefix="not saved"
        )
        if (doc.image_height, doc.image_width) != (height, width):
            raise HttpError(
                422,
                f"not saved: document is for a {doc.image_width}x{doc.image_height} image, "
                f"images/{image_file.name} is {width}x{height}",
            )
        problems = labelme.check_points_in_image(doc, source=labels_file)
        if problems:
            raise HttpError(422, "not saved: " + "; ".join(problems))
        flag = doc.flags.get(review.REVIEW_KEY)
        if flag is not None and flag not in review.REVIEW_STATES:
            raise HttpError(
                422,
                f"not saved: flags.review must be one of {', '.join(review.REVIEW_STATES)}, "
                f"got {flag!r}",
            )
        doc = dataclasses.replace(doc, image_path=_image_path_field(image_file), image_data=None)
        masks = labelme.doc_masks(doc)  # (6, H, W) bool
        label_bytes = (
            json.dumps(labelme.to_dict(doc), indent=2, ensure_ascii=False) + "\n"
        ).encode("utf-8")
        with self._lock(image_id):
            if (labels_file.exists() or labels_file.is_symlink()) and not replace:
                try:
                    self._read_label_file(labels_file, height, width)
                except HttpError as e:
                    raise HttpError(
                        409,
                        f"not saved: the existing {e.message.split(' cannot ')[0]} does not open "
                        f"({e.message}), and it is not replaced unless you ask to replace it",
                    ) from None
            ignore = self._existing_ignore(mask_file, height, width)
            mask_bytes = encode_png(pack_masks(masks, ignore=ignore))
            self._write_pair(mask_file, mask_bytes, labels_file, label_bytes)
            self._docs.pop(image_id, None)
        pixels = {t.name: int(masks[t.index].sum()) for t in TAXONOMY}
        return {
            "id": image_id,
            "shapes": len(doc.shapes),
            "status": review.status_from_flags(doc.flags),
            "pixels": pixels,
        }

    def _write_pair(
        self, mask_file: Path, mask_bytes: bytes, label_file: Path, label_bytes: bytes
    ) -> None:
        """Replace the mask and then the label; on any failure leave both as they were."""
        old_mask = None
        if mask_file.is_file() and not mask_file.is_symlink():
            old_mask = mask_file.read_bytes()
        staged: list[Path] = []
        try:
            try:
                for folder in (mask_file.parent, label_file.parent):
                    folder.mkdir(exist_ok=True)
                mask_tmp = _stage(mask_file, mask_bytes)
                staged.append(mask_tmp)
                label_tmp = _stage(label_file, label_bytes)
                staged.append(label_tmp)
                os.replace(mask_tmp, mask_file)
            except OSError as e:
                raise self._write_error(e, mask_file, changed=False) from None
            try:
                os.replace(label_tmp, label_file)
            except OSError as e:
                restored = self._restore(mask_file, old_mask)
                raise self._write_error(e, label_file, changed=not restored) from None
        finally:
            for tmp in staged:
                tmp.unlink(missing_ok=True)

    def _restore(self, mask_file: Path, old: bytes | None) -> bool:
        try:
            if old is None:
                mask_file.unlink(missing_ok=True)
            else:
                tmp = _stage(mask_file, old)
                os.replace(tmp, mask_file)
        except OSError:
            return False
        return True

    def _write_error(self, e: OSError, target: Path, *, changed: bool) -> HttpError:
        # os.replace names the temporary file first; the page needs the file it was saving.
        named = e.filename2 or e.filename
        where = self.rel(named) if named else self.rel(target)
        if _TEMP_RE.match(Path(where).name):
            where = self.rel(target)
        reason = e.strerror or type(e).__name__
        state = (
            "the mask was written but the label was not, and the old mask could not be put back"
            if changed
            else "nothing was changed"
        )
        return HttpError(500, f"not saved: {where}: {reason} ({state})")

    def _existing_ignore(self, mask_file: Path, height: int, width: int) -> np.ndarray | None:
        # The ignore bit may come from the renderer or another tool; labels do not carry it.
        if not mask_file.is_file():
            return None
        try:
            path = contained(self.root, mask_file)
            if image_header_size(path.read_bytes()) != (height, width):
                return None
            packed = read_raw(path)
        except (DatasetError, HttpError, ValueError, OSError):
            return None
        if packed.dtype != np.uint8 or packed.shape != (height, width):
            return None
        return (packed >> IGNORE_BIT).astype(bool)  # bit 7 only; the grasp-type bits are rewritten

    # -- model -----------------------------------------------------------------------------
    def _probs(self, image_id: str, image: np.ndarray) -> np.ndarray:
        """The checkpoint's (6, H, W) probabilities of an image, cached for a few images."""
        pre = self.preannotation
        if pre is None:
            raise HttpError(404, "this needs gtd-annotate --checkpoint")
        path = self.image_path(image_id)
        stat = path.stat()
        key = (str(path), stat.st_mtime_ns, stat.st_size)
        with self._predict_lock:  # one forward pass at a time: models are not re-entrant
            cached = self._probs_cache.get(key)
            if cached is not None:
                self._probs_cache.move_to_end(key)
                return cached
            depth = self._depth(image_id) if pre.needs_depth else None
            probs = np.asarray(pre.predictor.probs(image, depth), np.float32)
            if probs.shape != (len(TAXONOMY), *image.shape[:2]):
                raise HttpError(
                    500, f"model returned probs of shape {probs.shape}, expected (6, H, W)"
                )
            self._probs_cache[key] = probs
            while len(self._probs_cache) > 4:
                self._probs_cache.popitem(last=False)
        return probs

    def preannotate(self, image_id: str) -> dict[str, Any]:
        """Propose polygons per grasp type from the checkpoint's probability maps.

        Returns:
            {"id", "shapes": [labelme shape objects]} (nothing is written).

        Raises:
            HttpError: 404 if the server has no checkpoint.
        """
        pre = self.preannotation
        if pre is None:
            raise HttpError(404, "pre-annotation needs gtd-annotate --checkpoint")
        image = self.read_image(image_id)
        probs = self._probs(image_id, image)
        masks = probs >= pre.thresholds()[:, None, None]  # (6, H, W) bool
        polygons = masks_to_polygons(masks, epsilon=pre.epsilon, min_area=pre.min_area)
        shapes = labelme.to_dict(
            labelme.doc_from_polygons(
                polygons, image_path="", height=image.shape[0], width=image.shape[1]
            )
        )["shapes"]
        for s in shapes:
            s["description"] = "pre-annotated"
        return {"id": image_id, "shapes": shapes}

    def assist(self, image_id: str, body: bytes) -> dict[str, Any]:
        """One object's polygon from a box and optional clicks (see `annotate.assist`).

        Body: {"box": [x, y, w, h], "positive": [[x, y], ...], "negative": [[x, y], ...],
        "type": grasp type (needs --checkpoint: its probability map replaces GrabCut's guess)}.

        Returns:
            {"id", "points": [[x, y], ...], "method": "grabcut" | "probs"}.

        Raises:
            HttpError: 400/422 for a bad request, 404 for "type" without a checkpoint,
                422 when nothing is found in the box.
        """
        obj = _json_object(body)
        height, width = self.image_size(image_id)
        box_value = obj.get("box")
        if not (
            isinstance(box_value, list)
            and len(box_value) == 4
            and all(_is_number(v) for v in box_value)
        ):
            raise HttpError(422, "'box' must be [x, y, w, h] numbers")
        positive = _clicks(obj.get("positive"), "positive", height=height, width=width)
        negative = _clicks(obj.get("negative"), "negative", height=height, width=width)
        type_name = obj.get("type")
        if type_name is not None and type_name not in GRASP_TYPES:
            raise HttpError(422, f"'type' {type_name!r} is not a grasp type")
        try:
            box = assist.clip_box(box_value, height=height, width=width)
            image = self.read_image(image_id)
            if type_name is None:
                points = assist.grabcut_polygon(image, box, positive=positive, negative=negative)
                method = "grabcut"
            else:
                if self.preannotation is None:
                    raise HttpError(404, "assist by grasp type needs gtd-annotate --checkpoint")
                k = GRASP_TYPES.index(type_name)
                probs = self._probs(image_id, image)
                points = assist.probs_polygon(
                    probs[k],
                    box,
                    threshold=float(self.preannotation.thresholds()[k]),
                    image=image,
                    positive=positive,
                    negative=negative,
                )
                method = "probs"
        except assist.AssistError as e:
            raise HttpError(422, str(e)) from None
        return {"id": image_id, "points": points.tolist(), "method": method}

    def brush(self, image_id: str, body: bytes) -> dict[str, Any]:
        """Apply brush strokes to one shape and return the polygons that result.

        Body: {"points": [[x, y], ...], "shape_type": "polygon" (default),
        "strokes": [{"radius": px, "erase": bool, "path": [[x, y], ...]}, ...]}.

        Returns:
            {"id", "polygons": [[[x, y], ...], ...]} (empty when everything was erased).
        """
        obj = _json_object(body)
        height, width = self.image_size(image_id)
        shape_type = obj.get("shape_type") or "polygon"
        if shape_type not in ("polygon", "rectangle", "circle"):
            raise HttpError(
                422, f"the brush edits polygons, rectangles and circles, not {shape_type!r}"
            )
        points = _point_list(obj.get("points"), "points", limit=MAX_BRUSH_POINTS)
        if len(points) < (3 if shape_type == "polygon" else 2):
            raise HttpError(422, "'points' has too few points for its shape")
        strokes_value = obj.get("strokes")
        if not isinstance(strokes_value, list) or not strokes_value:
            raise HttpError(422, "'strokes' must be a non-empty list")
        strokes = []
        total = 0
        for i, st in enumerate(strokes_value):
            if not isinstance(st, dict):
                raise HttpError(422, f"stroke {i}: must be an object")
            radius: Any = st.get("radius")
            if not _is_number(radius) or not 0.5 <= float(radius) <= 500:
                raise HttpError(422, f"stroke {i}: 'radius' must be a number in [0.5, 500]")
            path = _point_list(st.get("path"), f"stroke {i} path", limit=MAX_BRUSH_POINTS)
            if not len(path):
                raise HttpError(422, f"stroke {i}: 'path' is empty")
            total += len(path)
            if total > MAX_BRUSH_POINTS:
                raise HttpError(413, f"more than {MAX_BRUSH_POINTS} brush points in one request")
            strokes.append((float(radius), bool(st.get("erase")), path))
        polygons = assist.brush_polygons(
            points, strokes, height=height, width=width, shape_type=shape_type
        )
        lo, hi = np.zeros(2), np.array([width - 1, height - 1], np.float64)
        return {"id": image_id, "polygons": [np.clip(p, lo, hi).tolist() for p in polygons]}

    def depth_png(self, image_id: str) -> bytes:
        """depth/ID.png colour-mapped for viewing, as PNG bytes (see `assist.depth_colormap`)."""
        height, width = self.image_size(image_id)
        path = self.depth_path(image_id)
        if not (path.exists() or path.is_symlink()):
            raise HttpError(404, f"depth/{path.name}: not found")
        depth = self._depth(image_id)
        if depth.shape != (height, width):
            raise HttpError(
                422,
                f"depth/{path.name} is {depth.shape[1]}x{depth.shape[0]}, the image {width}x{height}",
            )
        return encode_png(assist.depth_colormap(depth))

    def _depth(self, image_id: str) -> np.ndarray:
        """Depth (H, W) float32 metres of an image, size-checked before decoding."""
        path = self.depth_path(image_id)
        if not (path.exists() or path.is_symlink()):
            raise HttpError(422, f"this model takes RGB-D input, and depth/{path.name} is missing")
        resolved = contained(self.root, path)
        try:
            h, w = image_header_size(resolved.read_bytes())
        except ValueError:
            raise HttpError(422, f"depth/{path.name}: not a readable image") from None
        if h * w > self.max_pixels:
            raise HttpError(413, f"depth/{path.name}: {w}x{h} is over the pixel limit")
        try:
            info = gtd_dataset.read_info(self.root)
            depth = gtd_dataset.read_depth(self.root, image_id, depth_scale=info.depth_scale)
        except DatasetError as e:
            raise HttpError(422, f"{self.rel(e.path)}: {e.reason}") from None
        if depth is None:  # removed since the check above
            raise HttpError(422, f"depth/{path.name} is missing")
        return depth


def _stage(path: Path, data: bytes) -> Path:
    """Write `data` to a fsynced temporary file beside `path` (same name pattern as gtd.io)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o644)  # mkstemp makes owner-only files; datasets are meant to be shared
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return Path(tmp)


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and bool(np.isfinite(v))


def _json_object(body: bytes) -> dict[str, Any]:
    try:
        obj = json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise HttpError(400, f"not a JSON document: {e}") from None
    if not isinstance(obj, dict):
        raise HttpError(422, "the request must be a JSON object")
    return obj


def _point_list(value: Any, name: str, *, limit: int) -> np.ndarray:
    if not isinstance(value, list) or len(value) > limit:
        raise HttpError(422, f"'{name}' must be a list of at most {limit} [x, y] points")
    if not all(
        isinstance(p, list) and len(p) == 2 and _is_number(p[0]) and _is_number(p[1]) for p in value
    ):
        raise HttpError(422, f"'{name}' must hold [x, y] number pairs")
    return np.asarray(value, np.float64).reshape(-1, 2)


def _clicks(value: Any, name: str, *, height: int, width: int) -> list[tuple[float, float]]:
    if value is None:
        return []
    points = _point_list(value, name, limit=MAX_CLICKS)
    if len(points) and (
        (points < -0.5).any()
        or (points[:, 0] > width - 0.5).any()
        or (points[:, 1] > height - 0.5).any()
    ):
        raise HttpError(422, f"'{name}' has clicks outside the {width}x{height} image")
    return [(float(x), float(y)) for x, y in points]


def _image_path_field(image_file: Path) -> str:
    # labelme stores imagePath relative to the JSON file's folder.
    return f"../images/{image_file.name}"


def _config(store: AnnotationStore, *, max_body: int) -> dict[str, Any]:
    return {
        "root": store.root.name,
        "types": [
            {
                "name": t.name,
                "index": t.index,
                "colour": list(t.colour),
                "family": t.family.value,
                "description": t.description,
            }
            for t in TAXONOMY
        ],
        "preannotate": store.preannotation is not None,
        "assist_types": store.preannotation is not None,
        "review_states": list(review.REVIEW_STATES),
        "max_body": max_body,
    }


def make_handler(
    store: AnnotationStore,
    *,
    max_body: int,
    allowed_hosts: frozenset[str],
    timeout: float | None = DEFAULT_TIMEOUT,
    quiet: bool = True,
) -> type[BaseHTTPRequestHandler]:
    """Build the request handler class bound to `store`.

    Args:
        max_body: largest accepted request body in bytes (413 above it, nothing read).
        allowed_hosts: accepted Host header and Origin values ("127.0.0.1:8765", ...).
        timeout: socket timeout in seconds for each connection (None: wait forever).
        quiet: do not log every request to stderr.
    """
    root_text = str(store.root)
    socket_timeout = timeout

    def scrub(message: str) -> str:
        # Last line of defence: whatever an error says, ROOT's absolute path stays on the server.
        return message.replace(root_text + os.sep, "").replace(root_text, ".")

    class Handler(BaseHTTPRequestHandler):
        server_version = "gtd-annotate"
        protocol_version = "HTTP/1.1"
        timeout = socket_timeout  # StreamRequestHandler.setup applies it to the socket

        def log_message(self, format: str, *args: Any) -> None:
            if not quiet:
                super().log_message(format, *args)

        def send_error(
            self, code: int, message: str | None = None, explain: str | None = None
        ) -> None:
            # The standard library's own refusals (bad request line, headers too long): JSON too.
            self.close_connection = True
            with contextlib.suppress(OSError):
                self._json(code, {"error": message or explain or f"HTTP {code}"}, close=True)

        # -- plumbing --------------------------------------------------------------------
        def _send(
            self, status: int, body: bytes, content_type: str, *, close: bool = False
        ) -> None:
            self.send_response(status)
            self.send_header("Content-Type", content_type)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.send_header("X-Content-Type-Options", "nosniff")
            self.send_header("Content-Security-Policy", "default-src 'self'; img-src 'self' blob:")
            if close:
                self.send_header("Connection", "close")
                self.close_connection = True
            self.end_headers()
            if self.command != "HEAD":
                self.wfile.write(body)

        def _json(self, status: int, obj: Any, *, close: bool = False) -> None:
            self._send(status, json.dumps(obj).encode("utf-8"), "application/json", close=close)

        def _error(self, e: HttpError, *, close: bool = False) -> None:
            self._json(e.status, {"error": scrub(e.message)}, close=close)

        def _internal(self, e: BaseException) -> None:
            # Never a dropped connection or a traceback: a JSON 500 and one line on the console.
            if isinstance(e, ConnectionError):  # the browser went away mid-answer: nobody to tell
                self.close_connection = True
                return
            message = scrub(f"{type(e).__name__}: {e}")
            print(f"gtd-annotate: {self.command} {self.path}: {message}", file=sys.stderr)
            with contextlib.suppress(OSError):
                self._error(HttpError(500, f"internal error: {message}"), close=True)

        def _route(self) -> tuple[str, str | None, dict[str, list[str]]]:
            """Split the request path into (endpoint, ID, query); the ID is percent-decoded once."""
            raw, _, query = self.path.partition("?")
            if not raw.startswith("/"):
                raise HttpError(403, "absolute-form request targets are not served")
            params = urllib.parse.parse_qs(query, keep_blank_values=True)
            for prefix in _ID_ENDPOINTS:
                if raw.startswith(prefix):
                    image_id = urllib.parse.unquote(raw[len(prefix) :], errors="strict")
                    return prefix, check_id(image_id), params
            return raw, None, params

        def _check_host(self) -> None:
            if self.headers.get("Host", "").lower() not in allowed_hosts:
                raise HttpError(
                    403,
                    "unexpected Host header (only this server's own page may talk to it; "
                    "see gtd-annotate --allow-origin)",
                )

        def _check_write_request(self) -> bytes:
            """Refuse cross-site and oversized writes before reading a byte of the body."""
            origin = self.headers.get("Origin")
            if (
                origin is not None
                and urllib.parse.urlsplit(origin).netloc.lower() not in allowed_hosts
            ):
                raise HttpError(
                    403, f"requests from {origin} are not accepted (see --allow-origin)"
                )
            content_type = self.headers.get("Content-Type", "").split(";")[0].strip().lower()
            if content_type != "application/json":
                raise HttpError(415, "saves must be sent as application/json")
            if self.headers.get("Transfer-Encoding"):
                raise HttpError(411, "chunked bodies are not accepted; send Content-Length")
            length_text = self.headers.get("Content-Length")
            if length_text is None or not length_text.isdigit():
                raise HttpError(411, "Content-Length required")
            length = int(length_text)
            if length > max_body:
                raise HttpError(
                    413, f"request body of {length} bytes is over the {max_body}-byte limit"
                )
            try:
                body = self.rfile.read(length)
            except TimeoutError:
                raise HttpError(
                    408, f"the request body did not arrive within {timeout} s"
                ) from None
            if len(body) != length:
                raise HttpError(400, "request body shorter than its Content-Length")
            return body

        # -- methods ---------------------------------------------------------------------
        def do_GET(self) -> None:
            try:
                self._check_host()
                endpoint, image_id, _ = self._route()
                if endpoint in _STATIC_FILES:
                    name, content_type = _STATIC_FILES[endpoint]
                    self._send(200, (_STATIC_DIR / name).read_bytes(), content_type)
                elif endpoint == "/favicon.ico":
                    self._send(204, b"", "image/x-icon")
                elif endpoint == "/api/config":
                    self._json(200, _config(store, max_body=max_body))
                elif endpoint == "/api/images":
                    self._json(200, {"images": store.list_images()})
                elif endpoint == "/api/image/" and image_id is not None:
                    data, content_type = store.image_bytes(image_id)
                    self._send(200, data, content_type)
                elif endpoint == "/api/depth/" and image_id is not None:
                    self._send(200, store.depth_png(image_id), "image/png")
                elif endpoint == "/api/labels/" and image_id is not None:
                    self._json(200, store.load_labels(image_id))
                else:
                    raise HttpError(404, "not found")
            except HttpError as e:
                self._error(e)
            except DatasetError as e:
                self._error(HttpError(422, f"{store.rel(e.path)}: {e.reason}"))
            except (UnicodeDecodeError, ValueError) as e:
                self._error(HttpError(400, f"bad request: {e}"))
            except Exception as e:
                self._internal(e)

        do_HEAD = do_GET

        def _write(self) -> None:
            try:
                self._check_host()
                endpoint, image_id, params = self._route()
                actions: dict[str, Callable[[str, bytes], dict[str, Any]]] = {
                    "/api/labels/": lambda i, b: store.save_labels(
                        i, b, replace=params.get("replace", ["0"])[-1] in ("1", "true", "yes")
                    ),
                    "/api/preannotate/": lambda i, _b: store.preannotate(i),
                    "/api/assist/": store.assist,
                    "/api/brush/": store.brush,
                }
                if self.command == "PUT" and endpoint != "/api/labels/":
                    raise HttpError(405, "only labels are PUT")
                action = actions.get(endpoint)
                if action is None or image_id is None:
                    raise HttpError(404, "not found")
                body = self._check_write_request()
            except HttpError as e:
                # The body was not (fully) read: close so its bytes are not taken for the next request.
                self._error(e, close=True)
                return
            except (UnicodeDecodeError, ValueError) as e:
                self._error(HttpError(400, f"bad request: {e}"), close=True)
                return
            except Exception as e:
                self._internal(e)
                return
            try:
                self._json(200, action(image_id, body))
            except HttpError as e:
                self._error(e)
            except DatasetError as e:
                self._error(HttpError(422, f"{store.rel(e.path)}: {e.reason}"))
            except OSError as e:
                where = store.rel(e.filename) if e.filename else "a file"
                self._error(HttpError(500, f"{where}: {e.strerror or type(e).__name__}"))
            except Exception as e:
                self._internal(e)

        do_PUT = _write
        do_POST = _write

    return Handler


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def origin_netloc(origin: str) -> str:
    """`http://lab-pc:8765` or `lab-pc:8765` -> `lab-pc:8765` (lower case), as Host/Origin carry it.

    Raises:
        ValueError: not of that form.
    """
    text = origin.strip()
    parts = urllib.parse.urlsplit(text if "//" in text else f"//{text}")
    if parts.scheme not in ("", "http", "https") or not parts.netloc or parts.path not in ("", "/"):
        raise ValueError(f"--allow-origin {origin!r}: give http://HOST:PORT")
    if parts.query or parts.fragment or "@" in parts.netloc:
        raise ValueError(f"--allow-origin {origin!r}: give http://HOST:PORT")
    return parts.netloc.lower()


def allowed_netlocs(host: str, port: int, allow_origins: Sequence[str] = ()) -> frozenset[str]:
    """Host/Origin values this server accepts: its loopback names, its own listen address
    (unless that is a wildcard such as 0.0.0.0), and every `--allow-origin`."""
    names = {f"{name}:{port}" for name in ("127.0.0.1", "localhost", "[::1]")}
    if host not in _WILDCARD_HOSTS:
        shown = f"[{host}]" if ":" in host else host
        names.add(f"{shown.lower()}:{port}")
    names.update(origin_netloc(o) for o in allow_origins)
    return frozenset(names)


class AnnotationServer(ThreadingHTTPServer):
    """`ThreadingHTTPServer` whose connection errors are one console line, not a traceback."""

    daemon_threads = True

    def handle_error(self, request: Any, client_address: Any) -> None:
        error = sys.exc_info()[1]
        if isinstance(error, (ConnectionError, TimeoutError)):
            return  # a browser closing a tab, a stalled client timed out
        print(f"gtd-annotate: connection from {client_address[0]}: {error!r}", file=sys.stderr)


def make_server(
    root: str | os.PathLike[str],
    *,
    host: str = "127.0.0.1",
    port: int = DEFAULT_PORT,
    preannotation: Preannotation | None = None,
    max_body: int = DEFAULT_MAX_BODY,
    max_pixels: int = DEFAULT_MAX_PIXELS,
    timeout: float | None = DEFAULT_TIMEOUT,
    allow_origins: Sequence[str] = (),
    quiet: bool = True,
) -> ThreadingHTTPServer:
    """Build (bind, not start) the annotation server over a prepared dataset root.

    Args:
        port: TCP port; 0 picks a free one (read it from `server.server_address`).
        max_body: largest accepted request body in bytes.
        max_pixels: largest image, embedded mask or imageData, in pixels.
        timeout: seconds a connection may stall.
        allow_origins: other `http://HOST:PORT` names the page may be opened under (the Host and
            Origin checks stay on for every listen address).

    Returns:
        The server; call `serve_forever()` and `shutdown()`.

    Raises:
        ValueError: a malformed `allow_origins` entry.
    """
    store = AnnotationStore(Path(root), preannotation=preannotation, max_pixels=max_pixels)
    server = AnnotationServer((host, port), BaseHTTPRequestHandler)
    bound = int(server.server_address[1])
    try:
        allowed = allowed_netlocs(host, bound, allow_origins)
    except ValueError:
        server.server_close()
        raise
    server.RequestHandlerClass = make_handler(
        store, max_body=max_body, allowed_hosts=allowed, timeout=timeout, quiet=quiet
    )
    return server


def load_preannotation(
    checkpoint: str | os.PathLike[str],
    *,
    device: str = "cpu",
    threshold: float | None = None,
    epsilon: float = 1.5,
) -> Preannotation:
    """Load a model for pre-annotation and assist-by-type through `models.load_predictor`.

    Args:
        checkpoint: a gtd-train checkpoint or a gtd-export folder.
        device: device the model runs on.
        threshold: one probability threshold for all grasp types; None uses the model's
            per-class thresholds.
        epsilon: polygon simplification tolerance in pixels.

    Raises:
        ValueError: (models.PredictorError) the file is missing, unsafe or not a GTD model, or
            the model does not predict the six grasp types.
    """
    import models

    predictor = models.load_predictor(checkpoint, device=device)
    if list(predictor.class_names) != [t.name for t in TAXONOMY]:
        raise ValueError(
            f"{checkpoint}: the model predicts {list(predictor.class_names)}, not the six grasp types"
        )
    thresholds = tuple(float(t) for t in np.asarray(predictor.thresholds).reshape(-1))
    return Preannotation(
        predictor=predictor,
        threshold=thresholds if threshold is None else threshold,
        epsilon=epsilon,
        needs_depth=int(predictor.in_channels) == 4,
    )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gtd-annotate",
        description="Serve a local web page for drawing grasp-type polygons on a dataset folder.",
    )
    parser.add_argument(
        "root", type=Path, help="gtd-v1 dataset folder, or a folder of images to turn into one"
    )
    parser.add_argument(
        "--port",
        type=int,
        default=DEFAULT_PORT,
        help=f"TCP port (default {DEFAULT_PORT}; 0 = any free)",
    )
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1; anything else is reachable by others)",
    )
    parser.add_argument(
        "--allow-origin",
        action="append",
        default=[],
        metavar="http://HOST:PORT",
        help="another name the page is opened under (e.g. this machine's name with --host 0.0.0.0); "
        "repeatable. Requests naming any other host are refused",
    )
    parser.add_argument(
        "--checkpoint",
        type=Path,
        help="model (gtd-train checkpoint) for the pre-annotate button and assist by grasp type",
    )
    parser.add_argument(
        "--threshold",
        type=float,
        help="probability threshold for pre-annotation (default: the checkpoint's per-class thresholds)",
    )
    parser.add_argument(
        "--epsilon", type=float, default=1.5, help="polygon simplification in pixels (default 1.5)"
    )
    parser.add_argument(
        "--device", default="cpu", help="torch device for pre-annotation (default cpu)"
    )
    parser.add_argument(
        "--max-body-mb",
        type=float,
        default=DEFAULT_MAX_BODY / 2**20,
        help="largest accepted save in MiB (default 8)",
    )
    parser.add_argument(
        "--max-pixels",
        type=int,
        default=DEFAULT_MAX_PIXELS,
        help=f"largest image, labelme mask or imageData in pixels (default {DEFAULT_MAX_PIXELS})",
    )
    parser.add_argument(
        "--timeout",
        type=float,
        default=DEFAULT_TIMEOUT,
        help=f"seconds a connection may stall before it is closed (default {DEFAULT_TIMEOUT:g})",
    )
    parser.add_argument("--verbose", action="store_true", help="log every request")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run `gtd-annotate`; returns the exit status (2 for bad input)."""
    args = build_parser().parse_args(argv)
    try:
        if args.max_pixels < 1 or args.timeout <= 0 or args.max_body_mb <= 0:
            raise DatasetError(
                args.root, "--max-pixels, --timeout and --max-body-mb must be positive"
            )
        allowed = [origin_netloc(o) for o in args.allow_origin]
        root, notes = prepare_root(args.root)
        for note in notes:
            print(note, file=sys.stderr)
        preannotation = None
        if args.checkpoint is not None:
            if args.threshold is not None and not 0.0 < args.threshold < 1.0:
                raise DatasetError(
                    args.checkpoint, f"--threshold must be in (0, 1), got {args.threshold}"
                )
            try:
                preannotation = load_preannotation(
                    args.checkpoint,
                    device=args.device,
                    threshold=args.threshold,
                    epsilon=args.epsilon,
                )
            except ValueError as e:  # models.CheckpointError and foreign class lists
                raise DatasetError(
                    args.checkpoint, str(e).removeprefix(f"{args.checkpoint}: ")
                ) from None
        server = make_server(
            root,
            host=args.host,
            port=args.port,
            preannotation=preannotation,
            max_body=int(args.max_body_mb * 2**20),
            max_pixels=args.max_pixels,
            timeout=args.timeout,
            allow_origins=allowed,
            quiet=not args.verbose,
        )
    except (ValueError, OSError) as e:  # GtdError is a ValueError
        return report_error(e)
    host, port = str(server.server_address[0]), int(server.server_address[1])
    shown = f"[{host}]" if ":" in host else host
    if not _is_loopback(args.host):
        names = ", ".join(sorted(allowed_netlocs(args.host, port, allowed)))
        print(
            f"warning: listening on {args.host}: anyone who can reach this address can read and change "
            f"the labels in {root}; there is no authentication. Only requests naming {names} are "
            "served (add names with --allow-origin http://HOST:PORT)",
            file=sys.stderr,
        )
    print(f"gtd-annotate: serving {root} at http://{shown}:{port}/ (Ctrl+C stops)", file=sys.stderr)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


__all__ = [
    "DEFAULT_MAX_BODY",
    "DEFAULT_MAX_PIXELS",
    "DEFAULT_PORT",
    "DEFAULT_TIMEOUT",
    "AnnotationStore",
    "HttpError",
    "LimitError",
    "Preannotation",
    "ProbsPredictor",
    "allowed_netlocs",
    "build_parser",
    "check_embedded_images",
    "check_id",
    "contained",
    "load_preannotation",
    "main",
    "make_server",
    "origin_netloc",
    "prepare_root",
    "remove_leftover_temp_files",
]
