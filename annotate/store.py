"""The dataset side of `gtd-annotate`: list images, read images and labels, save labels with their
masks, and compute assisted polygons, over one `gtd-v1` dataset root. No HTTP here.

Every method takes an image ID (a file stem in `images/`, see `check_id`) and checks every path
it builds: nothing outside ROOT is read or written (symlinks are resolved and must stay under
ROOT). Saves are validated before anything is written and serialised per image by a lock; a save
stages both files first and then renames them into place, rolling the mask back if the label
cannot follow, so a label and its mask always belong to the same save. Embedded images (labelme
`mask` shapes, `imageData`) are checked by their declared size before anything is decoded. JSON
(request bodies and label files) is read with bounded nesting and integers (`gtd.io.load_json`), client
numbers are checked to be finite and in range, and images are read with their EXIF orientation
applied, as browsers and labelme show them.

Failures are `StoreError`s (GtdErrors) whose class says what went wrong (`NotFound`,
`Forbidden`, `Conflict`, `TooLarge`, `Invalid`, `Malformed`, `WriteFailed`); messages name paths
relative to ROOT. The web layer (`annotate.app`) maps them to status codes.
"""

from __future__ import annotations

import base64
import binascii
import contextlib
import dataclasses
import json
import math
import os
import re
import tempfile
import threading
from collections import OrderedDict
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from annotate import assist
from gtd import dataset as gtd_dataset
from gtd import labelme, review
from gtd.errors import GtdError
from gtd.io import (
    DatasetError,
    LimitError,
    decode_image,
    encode_png,
    image_header_size,
    load_json,
    read_raw,
)
from gtd.io import max_pixels as gtd_max_pixels
from gtd.masks import masks_to_polygons, pack_masks
from gtd.roi import positive
from gtd.taxonomy import GRASP_TYPES, IGNORE_BIT, TAXONOMY


class StoreError(GtdError):
    """A request the store refuses; the message is for the person at the page."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)

    @property
    def message(self) -> str:
        return self.reason


class NotFound(StoreError):
    """No such image, label, depth file or feature (pre-annotation without a model)."""


class Forbidden(StoreError):
    """An ID or path that leads outside the dataset root, or is not a plain file name."""


class Conflict(StoreError):
    """The files changed meanwhile, or a save would replace a label file that does not open."""


class TooLarge(StoreError):
    """A declared size (image, embedded mask, list of points) above its limit."""


class Invalid(StoreError):
    """A well-formed request whose content is wrong (schema, range, nothing found)."""


class Malformed(StoreError):
    """A request body that is not JSON at all."""


class WriteFailed(StoreError):
    """A write failed on the server's disk; the message says what was (not) changed."""


class ModelFailed(StoreError):
    """The pre-annotation model answered something other than (6, H, W) probabilities."""


MAX_LABEL_FILE = 64 * 1024 * 1024
"""Label files larger than this many bytes are not read."""
MAX_CLICKS = 200
MAX_BRUSH_POINTS = 20_000
MAX_COORDINATE = 1e6
"""Client coordinates and sizes beyond +-this many pixels are refused (any image is smaller)."""

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
CONTENT_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}
# Temporary files of gtd.io.atomic_open and of this store's saves: ".NAME.XXXXXXXX.tmp".
_TEMP_RE = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")


class ProbsPredictor(Protocol):
    """What pre-annotation and assist-by-type need of `models.load_predictor(path)`."""

    def probs(self, image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
        """(H, W, 3) uint8 RGB, (H, W) float32 metres or None -> (6, H, W) float32."""
        ...


@dataclasses.dataclass(frozen=True)
class Preannotation:
    """How a model's probabilities become proposed polygons.

    Attributes:
        predictor: has `probs(image, depth)` -> (6, H, W) float32 in [0, 1] at the image's size
            (a `models.load_predictor` result).
        threshold: a pixel belongs to grasp type k where probs[k] > threshold (one value, or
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
    """Return `image_id` if it is a plain file stem (`gtd.dataset.sample_id_problem`: the rule
    imports and `validate_dataset` use).

    Refuses separators (so `..` segments and absolute paths), leading dots, control characters,
    leading or trailing white space, and IDs too long for a file name with its suffixes.

    Raises:
        Forbidden: naming the ID (shortened) and why.
    """
    problem = gtd_dataset.sample_id_problem(image_id)
    if problem is not None:
        raise Forbidden(f"forbidden image id: {problem}")
    return image_id


def contained(root: Path, path: Path) -> Path:
    """Resolve `path` (following symlinks) and check it lies under the resolved `root`.

    Raises:
        NotFound: it does not exist; Forbidden: it resolves outside `root`.
    """
    try:
        resolved = path.resolve(strict=True)
    except FileNotFoundError:
        raise NotFound(f"{path.relative_to(root)}: not found") from None
    except (OSError, RuntimeError):  # symlink loops and the like
        raise Forbidden(f"{path.relative_to(root)}: cannot be resolved") from None
    if not resolved.is_relative_to(root):
        raise Forbidden(f"{path.relative_to(root)}: points outside the dataset root")
    return resolved


def writable_target(root: Path, path: Path) -> Path:
    """Check that writing `path` (via temp file + `os.replace` in its folder) stays under `root`.

    The folder must resolve under `root`; an existing file there is replaced, not followed, so a
    symlink at `path` cannot redirect the write, but we still refuse one that points outside.

    Raises:
        Forbidden: the folder or an existing link leads outside `root`.
    """
    folder = path.parent
    if folder.exists() or folder.is_symlink():
        contained(root, folder)
    elif not folder.parent.resolve().is_relative_to(root):
        raise Forbidden(f"{folder.relative_to(root)}: points outside the dataset root")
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


def _loose_images(path: Path) -> list[Path]:
    # Symlinks are left out: linking their targets would bring files from outside ROOT in.
    return sorted(
        p
        for p in path.iterdir()
        if p.is_file() and not p.is_symlink() and p.suffix.lower() in IMAGE_SUFFIXES
    )


def _link_loose_images(path: Path, images: Path) -> tuple[int, list[str]]:
    """Hard-link (else copy) ROOT's loose images whose ID `images/` lacks into `images/`.

    Returns:
        How many were added, and notes on the ones left out (unusable or repeated names).
    """
    existing = {p.stem for p in images.iterdir()} if images.is_dir() else set()
    images.mkdir(exist_ok=True)
    notes = []
    added: set[str] = set()
    for src in _loose_images(path):
        if src.stem in existing:
            continue  # linked on an earlier start (or the same ID is there already)
        if src.stem in added or gtd_dataset.sample_id_problem(src.stem) is not None:
            notes.append(f"left out {src.name}: its name is not a usable, unique image ID")
            continue
        added.add(src.stem)
        dst = images / (src.stem + src.suffix.lower())
        try:
            os.link(src, dst)
        except OSError:  # another file system, or links not supported
            dst.write_bytes(src.read_bytes())
    return len(added), notes


def prepare_root(root: str | os.PathLike[str]) -> tuple[Path, list[str]]:
    """Turn ROOT into a `gtd-v1` dataset folder if it is not one yet, moving nothing.

    A folder with `dataset.yaml` is used as it is (after `gtd.dataset.read_info` checks it). A
    folder with `images/` gets `dataset.yaml` and the other folders of the layout. Images lying
    loose in ROOT are hard-linked into `images/` (copied where the file system cannot link), with
    lower-case extensions; the originals stay in place. This happens on every start, so photos
    added to ROOT after the first one are picked up (the notes say how many). Temporary files left
    by a killed run are removed. A missing ROOT is an error: nothing is created for it.

    Returns:
        The resolved root and notes on what was created, added or removed, for the console.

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
    images = path / "images"
    notes: list[str] = []
    had_images = images.is_dir()
    if (path / "dataset.yaml").exists():
        gtd_dataset.read_info(path)
        if not had_images:
            raise DatasetError(images, "folder not found")
    elif not had_images and not _loose_images(path):
        raise DatasetError(path, f"no images/ folder and no {'/'.join(IMAGE_SUFFIXES)} files in it")
    added, left_out = _link_loose_images(path, images)
    if added:
        where = "loose images into" if not had_images else "new images from ROOT to"
        notes.append(f"linked {added} {where} {images} (originals left in place)")
    notes += left_out
    if (path / "dataset.yaml").exists():
        gtd_dataset.create_dataset(path)  # adds missing labels/, masks/, ... ; keeps dataset.yaml
        return path, notes + remove_leftover_temp_files(path)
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
    obj: Any, *, height: int, width: int, max_pixels: int | None = None
) -> None:
    """Refuse labelme `mask` shapes and `imageData` whose images are too large, before decoding.

    A `mask` shape's PNG may be at most its box (spanned by its two points, plus one pixel for
    either corner convention) and never larger than the image; `imageData` may be at most the
    image. Both are also held to `max_pixels` (default: the toolkit's limit, `gtd.io.max_pixels`).
    Malformed entries are left to the labelme reader.

    Raises:
        TooLarge: naming the shape or `imageData` and both sizes.
    """
    if not isinstance(obj, dict):
        return
    if max_pixels is None:
        max_pixels = gtd_max_pixels()
    data = obj.get("imageData")
    if isinstance(data, str) and data:
        h, w = _declared_b64(data, "imageData")
        if h is not None and w is not None and (h > height or w > width or h * w > max_pixels):
            raise TooLarge(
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
            raise TooLarge(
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
        raise TooLarge(f"{what} {e}: not decoded") from None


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
        max_pixels: int | None = None,
    ) -> None:
        self.root = root.resolve()
        self.preannotation = preannotation
        # the readers of gtd.io check the same limit: one number governs both
        self.max_pixels = gtd_max_pixels() if max_pixels is None else max_pixels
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
        """The image file of `image_id`, resolved and checked (Forbidden, NotFound)."""
        check_id(image_id)
        for suffix in IMAGE_SUFFIXES + tuple(s.upper() for s in IMAGE_SUFFIXES):
            candidate = self._dir("images") / f"{image_id}{suffix}"
            if candidate.exists() or candidate.is_symlink():
                return contained(self.root, candidate)
        raise NotFound(f"no image {image_id!r} in images/")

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
        except StoreError:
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
            if (
                entry.suffix.lower() not in IMAGE_SUFFIXES
                or gtd_dataset.sample_id_problem(entry.stem) is not None
            ):
                continue
            try:
                contained(self.root, entry)
            except StoreError:
                continue
            item: dict[str, Any] = {"id": entry.stem, "file": entry.name}
            label_file = label_files.get(entry.stem)
            item["labelled"] = label_file is not None
            item["status"] = "todo"
            if label_file is not None:
                try:
                    item["status"] = self._status(label_file)
                except (GtdError, OSError) as e:  # one broken file never loses the list
                    item["status"] = "labelled"
                    item["problem"] = e.reason if isinstance(e, GtdError) else str(e.strerror)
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
            raise TooLarge(f"larger than {MAX_LABEL_FILE} bytes")
        obj = load_json(label_file.read_bytes(), source=f"labels/{label_file.name}")
        if not isinstance(obj, dict):
            raise Invalid("top level must be a JSON object")
        status = review.status_from_flags(obj.get("flags"))
        self._statuses[label_file.name] = (key, status)
        return status

    def image_bytes(self, image_id: str) -> tuple[bytes, str]:
        """Return the encoded image and its content type."""
        path = self.image_path(image_id)
        return path.read_bytes(), CONTENT_TYPES[path.suffix.lower()]

    def image_size(self, image_id: str) -> tuple[int, int]:
        """(height, width) of the image as shown (EXIF orientation applied), from its header,
        checked against `max_pixels`."""
        path = self.image_path(image_id)
        stat = path.stat()
        key = (str(path), stat.st_mtime_ns, stat.st_size)
        size = self._sizes.get(key)
        if size is None:
            try:
                size = image_header_size(path.read_bytes())
            except LimitError as e:
                raise TooLarge(f"images/{path.name}: {e.reason}") from None
            except ValueError:
                raise Invalid(f"images/{path.name}: not a readable image") from None
            if size[0] * size[1] > self.max_pixels:
                raise TooLarge(
                    f"images/{path.name}: {size[1]}x{size[0]} is over the limit of "
                    f"{self.max_pixels} pixels (gtd-annotate --max-pixels)",
                )
            self._sizes[key] = size
        return size

    def read_image(self, image_id: str) -> np.ndarray:
        """The image as shown, (H, W, 3) uint8 RGB with its EXIF orientation applied,
        size-checked before decoding."""
        height, width = self.image_size(image_id)
        path = self.image_path(image_id)
        try:
            image = decode_image(path.read_bytes(), source=path)
        except DatasetError as e:
            raise Invalid(f"images/{path.name}: {e.reason}") from None
        if image.shape[:2] != (height, width):  # replaced since the size was read
            raise Conflict(f"images/{path.name} changed while being read; try again")
        return image

    def _parse_document(
        self, obj: Any, *, height: int, width: int, source: str, prefix: str
    ) -> labelme.LabelmeDoc:
        """A labelme document checked (embedded image sizes, schema) against its image; errors
        are StoreErrors whose message starts with `prefix`."""
        try:
            check_embedded_images(obj, height=height, width=width, max_pixels=self.max_pixels)
        except StoreError as e:
            raise type(e)(f"{prefix}: {e.message}") from None
        try:
            return labelme.parse_labelme(obj, source=source)
        except labelme.LabelmeError as e:
            raise Invalid(f"{prefix}: {e.reason}") from None

    def _read_label_file(self, path: Path, height: int, width: int) -> labelme.LabelmeDoc:
        """Parse an existing label file; embedded images are size-checked before decoding.

        Raises:
            Invalid (or TooLarge) with the reason, naming the file relative to ROOT.
        """
        name = f"labels/{path.name}"
        contained(self.root, path)
        try:
            if path.stat().st_size > MAX_LABEL_FILE:
                raise TooLarge(f"{name} is larger than {MAX_LABEL_FILE} bytes; not read")
            data = path.read_bytes()
        except OSError as e:
            raise Invalid(f"{name} cannot be read: {e.strerror}") from None
        try:
            obj = load_json(data, source=name)
        except DatasetError as e:
            raise Invalid(f"{name} cannot be opened: {e.reason}") from None
        doc = self._parse_document(
            obj, height=height, width=width, source=name, prefix=f"{name} cannot be opened"
        )
        if (doc.image_height, doc.image_width) != (height, width):
            raise Invalid(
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
            Invalid (TooLarge): the existing JSON is invalid (too large), with the reason.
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
            Malformed: not JSON; TooLarge/Invalid: schema problems; Forbidden/NotFound: paths;
            Conflict: an unparsable label file without `replace`; WriteFailed: a write failed.
        """
        image_file = self.image_path(image_id)
        height, width = self.image_size(image_id)
        labels_file = writable_target(self.root, self.labels_path(image_id))
        mask_file = writable_target(self.root, self.mask_path(image_id))
        obj = parse_body(body)
        doc = self._parse_document(
            obj, height=height, width=width, source=f"labels/{labels_file.name}", prefix="not saved"
        )
        if (doc.image_height, doc.image_width) != (height, width):
            raise Invalid(
                f"not saved: document is for a {doc.image_width}x{doc.image_height} image, "
                f"images/{image_file.name} is {width}x{height}",
            )
        problems = labelme.check_points_in_image(doc, source=labels_file)
        if problems:
            raise Invalid("not saved: " + "; ".join(problems))
        flag = doc.flags.get(review.REVIEW_KEY)
        if flag is not None and flag not in review.REVIEW_STATES:
            raise Invalid(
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
                except StoreError as e:
                    raise Conflict(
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

    def _write_error(self, e: OSError, target: Path, *, changed: bool) -> WriteFailed:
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
        return WriteFailed(f"not saved: {where}: {reason} ({state})")

    def _existing_ignore(self, mask_file: Path, height: int, width: int) -> np.ndarray | None:
        # The ignore bit may come from the renderer or another tool; labels do not carry it.
        if not mask_file.is_file():
            return None
        try:
            path = contained(self.root, mask_file)
            if image_header_size(path.read_bytes()) != (height, width):
                return None
            packed = read_raw(path)
        except (GtdError, ValueError, OSError):
            return None
        if packed.dtype != np.uint8 or packed.shape != (height, width):
            return None
        return (packed >> IGNORE_BIT).astype(bool)  # bit 7 only; the grasp-type bits are rewritten

    # -- model -----------------------------------------------------------------------------
    def _probs(self, image_id: str, image: np.ndarray) -> np.ndarray:
        """The checkpoint's (6, H, W) probabilities of an image, cached for a few images."""
        pre = self.preannotation
        if pre is None:
            raise NotFound("this needs gtd-annotate --checkpoint")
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
                raise ModelFailed(
                    f"model returned probs of shape {probs.shape}, expected (6, H, W)"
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
            NotFound: the server has no checkpoint.
        """
        pre = self.preannotation
        if pre is None:
            raise NotFound("pre-annotation needs gtd-annotate --checkpoint")
        image = self.read_image(image_id)
        probs = self._probs(image_id, image)
        masks = positive(probs, pre.thresholds())  # (6, H, W) bool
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
        """One object's polygon from a box, optional clicks and an optional prior.

        Body: {"box": [x, y, w, h], "positive": [[x, y], ...], "negative": [[x, y], ...],
        "type": grasp type (needs --checkpoint), "prior": "box" | "probs",
        "scribble": [{"radius": px, "erase": bool, "path": [[x, y], ...]}, ...]}.

        Without "type" GrabCut starts from the box. With "type" alone the model's thresholded
        map in the box is the answer; with "type" and "prior": "probs" (or clicks) the map is
        GrabCut's prior (see `annotate.assist.grabcut_polygon`). A scribble's strokes are fixed
        to the object (or, `erase`, to the background) before GrabCut runs.

        Returns:
            {"id", "points": [[x, y], ...], "method": "grabcut" | "probs" | "grabcut+probs"}.

        Raises:
            Malformed/Invalid/TooLarge: a bad request; NotFound: "type" without a checkpoint;
            Invalid: nothing found in the box (the message suggests a positive click).
        """
        obj = json_object(body)
        height, width = self.image_size(image_id)
        box_value = obj.get("box")
        if not (
            isinstance(box_value, list)
            and len(box_value) == 4
            and all(is_number(v) and abs(float(v)) <= MAX_COORDINATE for v in box_value)
        ):
            raise Invalid(
                f"'box' must be [x, y, w, h] numbers (finite, within +-{MAX_COORDINATE:g})"
            )
        box_numbers = [float(v) for v in box_value]
        positive = _clicks(obj.get("positive"), "positive", height=height, width=width)
        negative = _clicks(obj.get("negative"), "negative", height=height, width=width)
        scribble = _strokes(obj.get("scribble"), "scribble", required=False)
        type_name = obj.get("type")
        if type_name is not None and type_name not in GRASP_TYPES:
            raise Invalid(f"'type' {_shown(type_name)} is not a grasp type")
        prior_name = obj.get("prior", "box")
        if prior_name not in ("box", "probs"):
            raise Invalid(f"'prior' must be 'box' or 'probs', got {_shown(prior_name)}")
        if prior_name == "probs" and type_name is None:
            raise Invalid("'prior': 'probs' needs a grasp 'type' whose map is the prior")
        try:
            box = assist.clip_box(box_numbers, height=height, width=width)
            image = self.read_image(image_id)
            fixed = assist.scribble_labels(scribble, height=height, width=width)
            if type_name is None:
                points = assist.grabcut_polygon(
                    image, box, positive=positive, negative=negative, fixed=fixed
                )
                method = "grabcut"
            else:
                if self.preannotation is None:
                    raise NotFound("assist by grasp type needs gtd-annotate --checkpoint")
                k = GRASP_TYPES.index(type_name)
                probs = self._probs(image_id, image)
                threshold = float(self.preannotation.thresholds()[k])
                if prior_name == "probs" or fixed is not None:
                    points = assist.grabcut_polygon(
                        image,
                        box,
                        positive=positive,
                        negative=negative,
                        prior=probs[k],
                        prior_threshold=threshold,
                        fixed=fixed,
                    )
                    method = "grabcut+probs"
                else:
                    points = assist.probs_polygon(
                        probs[k],
                        box,
                        threshold=threshold,
                        image=image,
                        positive=positive,
                        negative=negative,
                    )
                    method = "probs"
        except assist.AssistError as e:
            raise Invalid(str(e)) from None
        return {"id": image_id, "points": points.tolist(), "method": method}

    def brush(self, image_id: str, body: bytes) -> dict[str, Any]:
        """Apply brush strokes to one shape and return the polygons that result.

        Body: {"points": [[x, y], ...], "shape_type": "polygon" (default),
        "strokes": [{"radius": px, "erase": bool, "path": [[x, y], ...]}, ...]}.

        Returns:
            {"id", "polygons": [[[x, y], ...], ...]} (empty when everything was erased).
        """
        obj = json_object(body)
        height, width = self.image_size(image_id)
        shape_type = obj.get("shape_type") or "polygon"
        if shape_type not in ("polygon", "rectangle", "circle"):
            raise Invalid(
                f"the brush edits polygons, rectangles and circles, not {_shown(shape_type)}"
            )
        points = _point_list(obj.get("points"), "points", limit=MAX_BRUSH_POINTS)
        if len(points) < (3 if shape_type == "polygon" else 2):
            raise Invalid("'points' has too few points for its shape")
        strokes = _strokes(obj.get("strokes"), "strokes", required=True)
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
            raise NotFound(f"depth/{path.name}: not found")
        depth = self._depth(image_id)
        if depth.shape != (height, width):
            raise Invalid(
                f"depth/{path.name} is {depth.shape[1]}x{depth.shape[0]}, the image {width}x{height}",
            )
        return encode_png(assist.depth_colormap(depth))

    def _depth(self, image_id: str) -> np.ndarray:
        """Depth (H, W) float32 metres of an image, size-checked before decoding."""
        path = self.depth_path(image_id)
        if not (path.exists() or path.is_symlink()):
            raise Invalid(f"this model takes RGB-D input, and depth/{path.name} is missing")
        resolved = contained(self.root, path)
        try:
            h, w = image_header_size(resolved.read_bytes())
        except ValueError:
            raise Invalid(f"depth/{path.name}: not a readable image") from None
        if h * w > self.max_pixels:
            raise TooLarge(f"depth/{path.name}: {w}x{h} is over the pixel limit")
        try:
            info = gtd_dataset.read_info(self.root)
            depth = gtd_dataset.read_depth(self.root, image_id, depth_scale=info.depth_scale)
        except DatasetError as e:
            raise Invalid(f"{self.rel(e.path)}: {e.reason}") from None
        if depth is None:  # removed since the check above
            raise Invalid(f"depth/{path.name} is missing")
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


def parse_body(body: bytes) -> Any:
    """A request body as JSON, with bounded nesting and integers (`gtd.io.load_json`).

    Raises:
        Malformed: not UTF-8 JSON, nested too deeply or an integer too long.
    """
    try:
        return load_json(body, source="request body")
    except DatasetError as e:
        raise Malformed(f"not a JSON document: {e.reason}") from None


def json_object(body: bytes) -> dict[str, Any]:
    """A request body that must be a JSON object (see `parse_body`)."""
    obj = parse_body(body)
    if not isinstance(obj, dict):
        raise Invalid("the request must be a JSON object")
    return obj


def is_number(value: Any) -> bool:
    """A JSON number (int or float, not bool) that is finite as a float (no NaN, no 1e400,
    no integer beyond float range)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


def _shown(value: Any) -> str:
    text = repr(value) if isinstance(value, str) else type(value).__name__
    return text if len(text) <= 40 else text[:37] + "..."


def _point_list(value: Any, name: str, *, limit: int) -> np.ndarray:
    """(N, 2) float64 (x, y) from a list of at most `limit` finite, bounded number pairs."""
    if not isinstance(value, list) or len(value) > limit:
        raise Invalid(f"'{name}' must be a list of at most {limit} [x, y] points")
    if not all(
        isinstance(p, list)
        and len(p) == 2
        and is_number(p[0])
        and is_number(p[1])
        and abs(float(p[0])) <= MAX_COORDINATE
        and abs(float(p[1])) <= MAX_COORDINATE
        for p in value
    ):
        raise Invalid(
            f"'{name}' must hold [x, y] number pairs (finite, within +-{MAX_COORDINATE:g})"
        )
    return np.asarray(value, np.float64).reshape(-1, 2)


def _strokes(value: Any, name: str, *, required: bool) -> list[tuple[float, bool, np.ndarray]]:
    """Brush strokes [(radius, erase, (M, 2) path)] from [{"radius", "erase", "path"}, ...]."""
    if value is None and not required:
        return []
    if not isinstance(value, list) or (required and not value):
        raise Invalid(f"'{name}' must be a{' non-empty' if required else ''} list of strokes")
    strokes = []
    total = 0
    one = name.removesuffix("s")
    for i, st in enumerate(value):
        if not isinstance(st, dict):
            raise Invalid(f"{one} {i}: must be an object")
        radius: Any = st.get("radius")
        if not is_number(radius) or not 0.5 <= float(radius) <= 500:
            raise Invalid(f"{one} {i}: 'radius' must be a number in [0.5, 500]")
        path = _point_list(st.get("path"), f"{one} {i} path", limit=MAX_BRUSH_POINTS)
        if not len(path):
            raise Invalid(f"{one} {i}: 'path' is empty")
        total += len(path)
        if total > MAX_BRUSH_POINTS:
            raise TooLarge(f"more than {MAX_BRUSH_POINTS} brush points in one request")
        erase = st.get("erase", False)
        if not isinstance(erase, bool):
            raise Invalid(f"{one} {i}: 'erase' must be true or false")
        strokes.append((float(radius), erase, path))
    return strokes


def _clicks(value: Any, name: str, *, height: int, width: int) -> list[tuple[float, float]]:
    """Clicks inside the image: pixel centres at integers, so -0.5 <= x < width - 0.5."""
    if value is None:
        return []
    points = _point_list(value, name, limit=MAX_CLICKS)
    if len(points) and (
        (points < -0.5).any()
        or (points[:, 0] >= width - 0.5).any()
        or (points[:, 1] >= height - 0.5).any()
    ):
        raise Invalid(f"'{name}' has clicks outside the {width}x{height} image")
    return [(float(x), float(y)) for x, y in points]


def _image_path_field(image_file: Path) -> str:
    # labelme stores imagePath relative to the JSON file's folder.
    return f"../images/{image_file.name}"
