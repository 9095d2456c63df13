"""`gtd-annotate`: a local web page for drawing grasp-type polygons on a `gtd-v1` dataset folder.

The server is the standard library's `ThreadingHTTPServer`; the page (annotate/static/) is plain
HTML, JavaScript and CSS with no build step. JSON API (IDs are image file stems):

    GET  /api/config            grasp-type palette, whether pre-annotation is available
    GET  /api/images            every image with its labelled status
    GET  /api/image/ID          the image bytes
    GET  /api/labels/ID         labelme JSON of the image (a fresh document if there is none)
    PUT  /api/labels/ID         save labelme JSON: validated, written atomically, mask PNG refreshed
    POST /api/preannotate/ID    polygons proposed from a checkpoint's probability maps

Safety: nothing outside ROOT is read or written (IDs are plain file names; every path is resolved,
symlinks included, and must stay under ROOT), request bodies are size-limited, saves are validated
before anything is written, and saves of one image are serialised by a lock so two tabs never
interleave: the later save wins and the files are always whole. Requests must name this server in
their Host header and saves must be `application/json` from this page's origin, so other web sites
open in the same browser cannot read or write labels (DNS rebinding, cross-site form posts).
"""

from __future__ import annotations

import argparse
import dataclasses
import ipaddress
import json
import os
import re
import sys
import threading
import urllib.parse
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gtd import dataset as gtd_dataset
from gtd import labelme
from gtd.errors import GtdError, report_error
from gtd.io import DatasetError, read_image, read_raw, write_png
from gtd.masks import masks_to_polygons, pack_masks
from gtd.taxonomy import IGNORE_BIT, TAXONOMY

DEFAULT_PORT = 8765
DEFAULT_MAX_BODY = 8 * 1024 * 1024
"""Largest accepted request body in bytes: far above any hand-drawn labelme document."""

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
_CONTENT_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}
_STATIC_DIR = Path(__file__).resolve().parent / "static"
_STATIC_FILES = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/static/app.js": ("app.js", "text/javascript; charset=utf-8"),
    "/static/style.css": ("style.css", "text/css; charset=utf-8"),
}
# An ID is one file name: no separators, no NUL, no leading dot (so no "." or ".." either).
_ID_RE = re.compile(r"^[^/\\\x00-\x1f.][^/\\\x00-\x1f]*$")

Predictor = Callable[[np.ndarray, np.ndarray | None], np.ndarray]
"""(image (H, W, 3) uint8 RGB, depth (H, W) float32 metres or None) -> probs (6, H, W) float32."""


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
        predictor: (image, depth) -> probs (6, H, W) float32 in [0, 1].
        threshold: a pixel belongs to grasp type k where probs[k] >= threshold (one value, or
            six, one per grasp type, as checkpoints store them).
        epsilon: Douglas-Peucker tolerance in pixels for simplifying the traced contours.
        min_area: proposals smaller than this many pixels are dropped.
        needs_depth: the model takes RGB-D input; depth/ID.png is read for it.
    """

    predictor: Predictor
    threshold: float | tuple[float, ...] = 0.5
    epsilon: float = 1.5
    min_area: float = 16.0
    needs_depth: bool = False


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


def prepare_root(root: str | os.PathLike[str]) -> tuple[Path, list[str]]:
    """Turn ROOT into a `gtd-v1` dataset folder if it is not one yet, moving nothing.

    A folder with `dataset.yaml` is used as it is (after `gtd.dataset.read_info` checks it). A
    folder with `images/` gets `dataset.yaml` and the other folders of the layout. A folder with
    images lying loose in it (and no `images/`) gets `images/` holding hard links to them (copies
    where the file system cannot link), with lower-case extensions; the originals stay in place.

    Returns:
        The resolved root and notes on what was created, for the console.

    Raises:
        DatasetError: ROOT is not a folder, holds no images, or has an invalid `dataset.yaml`.
    """
    path = Path(root).resolve()
    if not path.is_dir():
        raise DatasetError(path, "not a folder")
    if (path / "dataset.yaml").exists():
        gtd_dataset.read_info(path)
        if not (path / "images").is_dir():
            raise DatasetError(path / "images", "folder not found")
        gtd_dataset.create_dataset(path)  # adds missing labels/, masks/, ... ; keeps dataset.yaml
        return path, []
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
            array = cv2.imread(str(p), cv2.IMREAD_UNCHANGED)
            if array is not None:
                sizes.add((int(array.shape[1]), int(array.shape[0])))
    if not sizes:
        raise DatasetError(images, "no readable images")
    info = gtd_dataset.DatasetInfo(
        name=path.name,
        image_size=list(sizes.pop()) if len(sizes) == 1 else None,
        source="images labelled with gtd-annotate",
    )
    gtd_dataset.create_dataset(path, info)
    notes.append(f"created {path / 'dataset.yaml'} and the gtd-v1 folders beside images/")
    return path, notes


class AnnotationStore:
    """Reads images and labels of one dataset root and saves labels with their masks.

    Every method takes an image ID (a file stem in `images/`) and checks it and every path it
    builds (see `check_id`, `contained`). Saves of one ID are serialised by a per-ID lock.
    """

    def __init__(self, root: Path, *, preannotation: Preannotation | None = None) -> None:
        self.root = root.resolve()
        self.preannotation = preannotation
        self._locks: dict[str, threading.Lock] = {}
        self._locks_guard = threading.Lock()
        self._predict_lock = threading.Lock()
        self._sizes: dict[tuple[str, int, int], tuple[int, int]] = {}

    # -- paths ---------------------------------------------------------------------------
    def _dir(self, name: str) -> Path:
        return self.root / name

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

    def _lock(self, image_id: str) -> threading.Lock:
        with self._locks_guard:
            return self._locks.setdefault(image_id, threading.Lock())

    # -- reading -------------------------------------------------------------------------
    def list_images(self) -> list[dict[str, Any]]:
        """Every image in `images/` (links out of ROOT left out) with its labelled status."""
        folder = self._dir("images")
        try:
            contained(self.root, folder)
        except HttpError:
            return []
        labels = self._dir("labels")
        labelled = set()
        if labels.is_dir() and labels.resolve().is_relative_to(self.root):
            labelled = {
                p.stem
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
            out.append({"id": entry.stem, "file": entry.name, "labelled": entry.stem in labelled})
        return out

    def image_bytes(self, image_id: str) -> tuple[bytes, str]:
        """Return the encoded image and its content type."""
        path = self.image_path(image_id)
        return path.read_bytes(), _CONTENT_TYPES[path.suffix.lower()]

    def image_size(self, image_id: str) -> tuple[int, int]:
        """Return (height, width) of the image (decoded once per file version)."""
        path = self.image_path(image_id)
        stat = path.stat()
        key = (str(path), stat.st_mtime_ns, stat.st_size)
        size = self._sizes.get(key)
        if size is None:
            array = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
            if array is None:
                raise HttpError(422, f"images/{path.name}: not a readable image")
            size = self._sizes[key] = (int(array.shape[0]), int(array.shape[1]))
        return size

    def load_labels(self, image_id: str) -> dict[str, Any]:
        """The page's view of one image: its labelme document, or a fresh one.

        Returns:
            {"id", "width", "height", "exists": bool, "doc": labelme JSON object,
             "mask_without_labels": bool (a mask PNG that saving would replace)}.

        Raises:
            HttpError: 422 with the reader's message if the existing JSON is invalid.
        """
        height, width = self.image_size(image_id)
        image_file = self.image_path(image_id)
        path = self.labels_path(image_id)
        exists = path.exists() or path.is_symlink()
        if exists:
            contained(self.root, path)
            try:
                doc = labelme.read_labelme(path)
            except labelme.LabelmeError as e:
                raise HttpError(422, f"labels/{path.name} cannot be opened: {e.reason}") from None
            if (doc.image_height, doc.image_width) != (height, width):
                raise HttpError(
                    422,
                    f"labels/{path.name} is for a {doc.image_width}x{doc.image_height} image, "
                    f"but images/{image_file.name} is {width}x{height}",
                )
            obj = labelme.to_dict(doc)
        else:
            obj = labelme.to_dict(
                labelme.LabelmeDoc(
                    shapes=[],
                    image_path=_image_path_field(image_file),
                    image_height=height,
                    image_width=width,
                )
            )
        mask = self.mask_path(image_id)
        return {
            "id": image_id,
            "width": width,
            "height": height,
            "exists": exists,
            "doc": obj,
            "mask_without_labels": not exists and mask.exists(),
        }

    # -- writing -------------------------------------------------------------------------
    def save_labels(self, image_id: str, body: bytes) -> dict[str, Any]:
        """Validate a labelme document sent by the page and write it with its mask.

        Nothing is written unless the whole document is valid. `imagePath` is set to the image
        relative to `labels/` and `imageData` to null. The mask PNG keeps the existing ignore bit.

        Returns:
            {"id", "shapes": count, "pixels": {grasp type: labelled pixel count}}.

        Raises:
            HttpError: 400 for bad JSON, 422 for schema problems, 403/404 for paths.
        """
        image_file = self.image_path(image_id)
        height, width = self.image_size(image_id)
        labels_file = writable_target(self.root, self.labels_path(image_id))
        mask_file = writable_target(self.root, self.mask_path(image_id))
        try:
            obj = json.loads(body.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise HttpError(400, f"not a JSON document: {e}") from None
        try:
            doc = labelme.parse_labelme(obj, source=f"labels/{labels_file.name}")
        except labelme.LabelmeError as e:
            raise HttpError(422, f"not saved: {e.reason}") from None
        if (doc.image_height, doc.image_width) != (height, width):
            raise HttpError(
                422,
                f"not saved: document is for a {doc.image_width}x{doc.image_height} image, "
                f"images/{image_file.name} is {width}x{height}",
            )
        problems = labelme.check_points_in_image(doc, source=labels_file)
        if problems:
            raise HttpError(422, "not saved: " + "; ".join(problems))
        doc = dataclasses.replace(doc, image_path=_image_path_field(image_file), image_data=None)
        masks = labelme.doc_masks(doc)  # (6, H, W) bool
        with self._lock(image_id):
            ignore = self._existing_ignore(mask_file, height, width)
            labelme.write_labelme(labels_file, doc)
            write_png(mask_file, pack_masks(masks, ignore=ignore))
        pixels = {t.name: int(masks[t.index].sum()) for t in TAXONOMY}
        return {"id": image_id, "shapes": len(doc.shapes), "pixels": pixels}

    def _existing_ignore(self, mask_file: Path, height: int, width: int) -> np.ndarray | None:
        # The ignore bit may come from the renderer or another tool; labels do not carry it.
        if not mask_file.exists():
            return None
        try:
            packed = read_raw(contained(self.root, mask_file))
        except (DatasetError, HttpError):
            return None
        if packed.dtype != np.uint8 or packed.shape != (height, width):
            return None
        return (packed >> IGNORE_BIT).astype(bool)  # bit 7 only; the grasp-type bits are rewritten

    # -- pre-annotation ------------------------------------------------------------------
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
        path = self.image_path(image_id)
        try:
            image = read_image(path)
            depth = self._depth(image_id) if pre.needs_depth else None
        except DatasetError as e:
            raise HttpError(422, str(e)) from None
        with self._predict_lock:  # one forward pass at a time: models are not re-entrant
            probs = np.asarray(pre.predictor(image, depth))
        if probs.shape != (len(TAXONOMY), *image.shape[:2]):
            raise HttpError(500, f"model returned probs of shape {probs.shape}, expected (6, H, W)")
        threshold = np.broadcast_to(np.asarray(pre.threshold, np.float32), (len(TAXONOMY),))
        masks = probs >= threshold[:, None, None]  # (6, H, W) bool
        polygons = masks_to_polygons(masks, epsilon=pre.epsilon, min_area=pre.min_area)
        shapes = labelme.to_dict(
            labelme.doc_from_polygons(
                polygons, image_path="", height=image.shape[0], width=image.shape[1]
            )
        )["shapes"]
        for s in shapes:
            s["description"] = "pre-annotated"
        return {"id": image_id, "shapes": shapes}

    def _depth(self, image_id: str) -> np.ndarray:
        """Depth (H, W) float32 metres of an image, for RGB-D models."""
        path = self._dir("depth") / f"{check_id(image_id)}.png"
        if not (path.exists() or path.is_symlink()):
            raise HttpError(422, f"this model takes RGB-D input, and depth/{path.name} is missing")
        contained(self.root, path)
        info = gtd_dataset.read_info(self.root)
        depth = gtd_dataset.read_depth(self.root, image_id, depth_scale=info.depth_scale)
        if depth is None:  # removed since the check above
            raise HttpError(422, f"depth/{path.name} is missing")
        return depth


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
        "max_body": max_body,
    }


def make_handler(
    store: AnnotationStore,
    *,
    max_body: int,
    allowed_hosts: frozenset[str] | None,
    quiet: bool = True,
) -> type[BaseHTTPRequestHandler]:
    """Build the request handler class bound to `store`.

    Args:
        max_body: largest accepted request body in bytes (413 above it, nothing read).
        allowed_hosts: accepted Host header values ("127.0.0.1:8765", ...); None accepts any.
        quiet: do not log every request to stderr.
    """

    class Handler(BaseHTTPRequestHandler):
        server_version = "gtd-annotate"
        protocol_version = "HTTP/1.1"

        def log_message(self, format: str, *args: Any) -> None:
            if not quiet:
                super().log_message(format, *args)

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
            self._json(e.status, {"error": e.message}, close=close)

        def _route(self) -> tuple[str, str | None]:
            """Split the request path into (endpoint, ID); the ID is percent-decoded once."""
            raw = self.path
            if "?" in raw:
                raw = raw.split("?", 1)[0]
            if not raw.startswith("/"):
                raise HttpError(403, "absolute-form request targets are not served")
            for prefix in ("/api/image/", "/api/labels/", "/api/preannotate/"):
                if raw.startswith(prefix):
                    return prefix, check_id(
                        urllib.parse.unquote(raw[len(prefix) :], errors="strict")
                    )
            return raw, None

        def _check_host(self) -> None:
            if allowed_hosts is not None and self.headers.get("Host", "") not in allowed_hosts:
                raise HttpError(
                    403, "unexpected Host header (only this machine's page may talk to this server)"
                )

        def _check_write_request(self) -> bytes:
            """Refuse cross-site and oversized writes before reading a byte of the body."""
            origin = self.headers.get("Origin")
            if (
                origin is not None
                and allowed_hosts is not None
                and urllib.parse.urlsplit(origin).netloc not in allowed_hosts
            ):
                raise HttpError(403, f"requests from {origin} are not accepted")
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
            body = self.rfile.read(length)
            if len(body) != length:
                raise HttpError(400, "request body shorter than its Content-Length")
            return body

        # -- methods ---------------------------------------------------------------------
        def do_GET(self) -> None:
            try:
                self._check_host()
                endpoint, image_id = self._route()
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
                elif endpoint == "/api/labels/" and image_id is not None:
                    self._json(200, store.load_labels(image_id))
                else:
                    raise HttpError(404, "not found")
            except HttpError as e:
                self._error(e)
            except (UnicodeDecodeError, ValueError) as e:
                self._error(HttpError(400, f"bad request: {e}"))

        do_HEAD = do_GET

        def _write(
            self, endpoint_wanted: str, action: Callable[[str, bytes], dict[str, Any]]
        ) -> None:
            try:
                self._check_host()
                endpoint, image_id = self._route()
                if endpoint != endpoint_wanted or image_id is None:
                    raise HttpError(404, "not found")
                body = self._check_write_request()
            except HttpError as e:
                # The body was not read: close so its bytes are not taken for the next request.
                self._error(e, close=True)
                return
            except (UnicodeDecodeError, ValueError) as e:
                self._error(HttpError(400, f"bad request: {e}"), close=True)
                return
            try:
                self._json(200, action(image_id, body))
            except HttpError as e:
                self._error(e)
            except DatasetError as e:
                self._error(HttpError(422, str(e)))

        def do_PUT(self) -> None:
            self._write("/api/labels/", store.save_labels)

        def do_POST(self) -> None:
            path = self.path.split("?", 1)[0]
            if path.startswith("/api/preannotate/"):
                self._write(
                    "/api/preannotate/", lambda image_id, _body: store.preannotate(image_id)
                )
            else:
                self._write("/api/labels/", store.save_labels)

    return Handler


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def make_server(
    root: str | os.PathLike[str],
    *,
    host: str = "127.0.0.1",
    port: int = DEFAULT_PORT,
    preannotation: Preannotation | None = None,
    max_body: int = DEFAULT_MAX_BODY,
    quiet: bool = True,
) -> ThreadingHTTPServer:
    """Build (bind, not start) the annotation server over a prepared dataset root.

    Args:
        port: TCP port; 0 picks a free one (read it from `server.server_address`).
        max_body: largest accepted request body in bytes.

    Returns:
        The server; call `serve_forever()` and `shutdown()`.
    """
    store = AnnotationStore(Path(root), preannotation=preannotation)
    server = ThreadingHTTPServer((host, port), BaseHTTPRequestHandler)
    server.daemon_threads = True
    bound = server.server_address[1]
    allowed: frozenset[str] | None = None
    if _is_loopback(host):
        allowed = frozenset(f"{name}:{bound}" for name in ("127.0.0.1", "localhost", "[::1]", host))
    server.RequestHandlerClass = make_handler(
        store, max_body=max_body, allowed_hosts=allowed, quiet=quiet
    )
    return server


def load_preannotation(
    checkpoint: str | os.PathLike[str],
    *,
    device: str = "cpu",
    threshold: float | None = None,
    epsilon: float = 1.5,
) -> Preannotation:
    """Load a `models` checkpoint for the pre-annotate button.

    Args:
        device: torch device the model runs on.
        threshold: one probability threshold for all grasp types; None uses the checkpoint's
            per-class thresholds.
        epsilon: polygon simplification tolerance in pixels.

    Raises:
        models.CheckpointError: the file is missing, unsafe or not a GTD checkpoint.
        ValueError: a model that does not predict the six grasp types.
    """
    import models

    model, ckpt = models.load_checkpoint(checkpoint, map_location=device)
    if list(ckpt["class_names"]) != [t.name for t in TAXONOMY]:
        raise ValueError(
            f"{checkpoint}: the model predicts {ckpt['class_names']}, not the six grasp types"
        )
    normalization = ckpt["normalization"]

    def predict(image: np.ndarray, depth: np.ndarray | None) -> np.ndarray:
        return models.predict_probs(model, image, normalization=normalization, depth=depth)

    return Preannotation(
        predictor=predict,
        threshold=tuple(float(t) for t in ckpt["thresholds"]) if threshold is None else threshold,
        epsilon=epsilon,
        needs_depth=int(ckpt["in_channels"]) == 4,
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
        "--checkpoint", type=Path, help="model checkpoint for the pre-annotate button"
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
    parser.add_argument("--verbose", action="store_true", help="log every request")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run `gtd-annotate`; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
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
        if not _is_loopback(args.host):
            print(
                f"warning: listening on {args.host}: anyone who can reach this address can read and change "
                f"the labels in {root}; there is no authentication",
                file=sys.stderr,
            )
        server = make_server(
            root,
            host=args.host,
            port=args.port,
            preannotation=preannotation,
            max_body=int(args.max_body_mb * 2**20),
            quiet=not args.verbose,
        )
    except (GtdError, OSError) as e:
        return report_error(e)
    host, port = str(server.server_address[0]), int(server.server_address[1])
    shown = f"[{host}]" if ":" in host else host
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
    "DEFAULT_PORT",
    "AnnotationStore",
    "HttpError",
    "Preannotation",
    "build_parser",
    "check_id",
    "contained",
    "load_preannotation",
    "main",
    "make_server",
    "prepare_root",
]
