"""Atomic file writes and image reading with errors that name the file and sizes that are bounded.

Every image, mask and embedded PNG is checked against `max_pixels()` from its header, before it
is decoded; every file read whole is checked against `max_file_bytes()`. The limit defaults to
`DEFAULT_MAX_PIXELS` (2**25 pixels, e.g. 8192x4096), comes from the `GTD_MAX_PIXELS` environment
variable if set, and commands take `--max-pixels N` (see `set_max_pixels`).
"""

from __future__ import annotations

import errno
import io
import os
import re
import struct
import tempfile
import time
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

import cv2
import numpy as np
from PIL import Image, UnidentifiedImageError

from gtd.errors import DatasetError, LimitError

DEFAULT_MAX_PIXELS = 1 << 25
#: an encoded file may take this many bytes per allowed pixel (raw RGB, JSON-wrapped RLE ...)
BYTES_PER_PIXEL = 8
_max_pixels: int | None = None


def max_pixels() -> int:
    """The largest image, mask or RLE area (height * width) any reader accepts."""
    if _max_pixels is not None:
        return _max_pixels
    env = os.environ.get("GTD_MAX_PIXELS", "")
    try:
        return int(env) if env.strip() else DEFAULT_MAX_PIXELS
    except ValueError:
        raise DatasetError("GTD_MAX_PIXELS", f"must be an integer, got {env!r}") from None


def set_max_pixels(n: int | None) -> None:
    """Set the pixel limit for this process (None: back to `GTD_MAX_PIXELS` or the default)."""
    global _max_pixels
    if n is not None and n < 1:
        raise DatasetError("--max-pixels", f"must be a positive integer, got {n}")
    _max_pixels = n


def max_file_bytes() -> int:
    """The largest file (image, JSON) read whole: `BYTES_PER_PIXEL` times `max_pixels()`."""
    return BYTES_PER_PIXEL * max_pixels()


def check_pixels(
    height: int, width: int, *, source: str | os.PathLike[str], what: str = "image"
) -> None:
    """Refuse a declared or decoded size above `max_pixels()`, before anything is allocated.

    Raises:
        LimitError: naming `source`, the size and the limit.
    """
    limit = max_pixels()
    if height * width > limit:
        raise LimitError(
            source,
            f"{what} of {width}x{height} = {height * width} pixels is above the limit of "
            f"{limit} pixels (raise it with --max-pixels or GTD_MAX_PIXELS)",
        )


#: EXIF orientations that swap width and height (a 90-degree turn); see `orient`.
_TRANSPOSING = {5, 6, 7, 8}


def exif_orientation(data: bytes) -> int:
    """The EXIF orientation (1-8; 1 = as stored) of encoded image bytes, from the header alone."""
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        idat = data.find(b"IDAT")
        if b"eXIf" not in data[: idat if idat >= 0 else len(data)]:
            return 1
    elif (
        data[:2] != b"\xff\xd8" and data[:4] not in (b"II*\x00", b"MM\x00*") and data[:4] != b"RIFF"
    ):
        return 1
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with Image.open(io.BytesIO(data)) as im:
                value = im.getexif().get(0x0112, 1)
    except Exception:  # a broken EXIF block is no orientation; decoding reports real damage
        return 1
    return int(value) if isinstance(value, int) and 1 <= value <= 8 else 1


def orient(array: np.ndarray, orientation: int) -> np.ndarray:
    """Turn a decoded (H, W, ...) image as its EXIF `orientation` says (as Pillow's
    `ImageOps.exif_transpose` and labelme do), so rows and columns are the displayed ones."""
    if orientation == 2:
        out = array[:, ::-1]
    elif orientation == 3:
        out = array[::-1, ::-1]
    elif orientation == 4:
        out = array[::-1]
    elif orientation == 5:
        out = array.swapaxes(0, 1)
    elif orientation == 6:
        out = array.swapaxes(0, 1)[:, ::-1]
    elif orientation == 7:
        out = array.swapaxes(0, 1)[::-1, ::-1]
    elif orientation == 8:
        out = array.swapaxes(0, 1)[::-1]
    else:
        return array
    return np.ascontiguousarray(out)


def image_header_size(
    data: bytes, *, source: str | os.PathLike[str] = "<bytes>"
) -> tuple[int, int]:
    """(h, w) of encoded image bytes as displayed (EXIF orientation applied), from the header
    alone (nothing decoded).

    PNG headers are read here; other formats through Pillow's lazy `Image.open`.

    Raises:
        DatasetError: not an image format the header reader knows.
        LimitError: a header Pillow itself refuses as a decompression bomb.
    """
    if data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= 24 and data[12:16] == b"IHDR":
        w, h = struct.unpack(">II", data[16:24])
        size = int(h), int(w)
    else:
        size = _pillow_size(data, source=source)
    if exif_orientation(data) in _TRANSPOSING:
        return size[1], size[0]
    return size


def _pillow_size(data: bytes, *, source: str | os.PathLike[str]) -> tuple[int, int]:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as im:
                w, h = im.size
    except Image.DecompressionBombError:
        raise LimitError(
            source,
            f"image header claims more than {2 * (Image.MAX_IMAGE_PIXELS or 0)} pixels, above "
            f"the limit of {max_pixels()} pixels",
        ) from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError, struct.error):
        raise DatasetError(source, "not a readable image") from None
    return int(h), int(w)


def check_image_bytes(
    data: bytes, *, source: str | os.PathLike[str] = "<bytes>", what: str = "image"
) -> tuple[int, int]:
    """Read an encoded image's size from its header and check it against `max_pixels()`; (h, w)."""
    h, w = image_header_size(data, source=source)
    if h == 0 or w == 0:
        raise DatasetError(source, f"{what} has no pixels ({w}x{h})")
    check_pixels(h, w, source=source, what=what)
    return h, w


_TEMP_NAME = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")  # what atomic_open's mkstemp makes
_STALE_AFTER_S = 1.0  # a temp file younger than this may still be waiting for its writer's lock
_STALE_UNLOCKED_S = 3600.0  # without file locks (no fcntl) only age tells a stale file


try:
    import fcntl
except ImportError:  # Windows: no advisory locks; stale temporary files are told by age alone
    fcntl = None  # type: ignore[assignment]


HAVE_LOCKS = fcntl is not None


def lock_fd(fd: int, *, blocking: bool) -> bool:
    """Take an exclusive advisory lock on `fd`; False if another process holds it (always True
    without `fcntl`, see `HAVE_LOCKS`)."""
    if fcntl is None:
        return True
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | (0 if blocking else fcntl.LOCK_NB))
    except OSError:
        return False
    return True


@contextmanager
def atomic_open(path: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """Open a temporary file beside `path` for binary writing; on success it replaces `path`.

    Readers see either the old file or the new one, never a partial write; on an exception the
    temporary file is removed and `path` is left as it was. Streams, so large files (checkpoints)
    need not be held in memory. The temporary file is locked while it is written, so that
    `remove_stale_temps` can tell one a killed process left behind from one being written.

    Raises:
        IsADirectoryError: `path` is a folder (nothing is written).
    """
    path = Path(path)
    if path.is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a folder, expected a file path", str(path))
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        lock_fd(fd, blocking=True)
        os.chmod(tmp, 0o644)  # mkstemp makes owner-only files; datasets are meant to be shared
        with os.fdopen(fd, "wb") as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
            os.replace(tmp, path)  # while still locked
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def remove_stale_temps(folder: str | os.PathLike[str]) -> list[Path]:
    """Delete the `.NAME.XXXXXXXX.tmp` files that killed `atomic_open` writes left in `folder`.

    A temporary file still being written is locked by its writer and kept, so this is safe while
    other processes write into the same folder. Returns the files removed.
    """
    folder = Path(folder)
    removed: list[Path] = []
    try:
        entries = list(folder.iterdir())
    except OSError:
        return removed
    now = time.time()
    for p in entries:
        if not _TEMP_NAME.match(p.name):
            continue
        try:
            min_age = _STALE_AFTER_S if fcntl is not None else _STALE_UNLOCKED_S
            if not p.is_file() or now - p.stat().st_mtime < min_age:
                continue
            fd = os.open(p, os.O_RDONLY)
        except OSError:
            continue
        try:
            if lock_fd(fd, blocking=False):
                p.unlink(missing_ok=True)
                removed.append(p)
        finally:
            os.close(fd)
    return removed


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write `data` to `path` atomically (see `atomic_open`)."""
    with atomic_open(path) as f:
        f.write(data)


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write UTF-8 `text` atomically (see `atomic_write_bytes`)."""
    atomic_write_bytes(path, text.encode("utf-8"))


def encode_png(array: np.ndarray) -> bytes:
    """Encode a uint8/uint16 array as PNG bytes; (H, W, 3) arrays are taken as RGB.

    Raises:
        ValueError: for dtypes or shapes PNG cannot hold.
    """
    if array.dtype not in (np.uint8, np.uint16):
        raise ValueError(f"PNG needs uint8 or uint16, got {array.dtype}")
    if array.ndim == 3 and array.shape[2] == 3:
        array = cv2.cvtColor(array, cv2.COLOR_RGB2BGR)
    elif array.ndim != 2:
        raise ValueError(f"PNG needs (H, W) or (H, W, 3), got shape {array.shape}")
    ok, buf = cv2.imencode(".png", array)
    if not ok:
        raise ValueError("OpenCV could not encode the PNG")
    return buf.tobytes()


def write_png(path: str | os.PathLike[str], array: np.ndarray) -> None:
    """Write a uint8/uint16 (H, W) or RGB (H, W, 3) array as a PNG, atomically."""
    atomic_write_bytes(path, encode_png(array))


def read_raw(path: str | os.PathLike[str]) -> np.ndarray:
    """Read an image file without any conversion (PNG depth stays uint16, colour stays BGR).

    Raises:
        DatasetError: missing or undecodable file.
    """
    data = read_bytes(path, what="image")
    check_image_bytes(data, source=path)
    array = _imdecode(data)
    if array is None:
        raise DatasetError(path, "not a readable image")
    return array


def decode_image(
    data: bytes, *, source: str | os.PathLike[str] = "<bytes>", what: str = "image"
) -> np.ndarray:
    """Decode encoded image bytes to an RGB uint8 (H, W, 3) array (grey and RGBA converted).

    The one colour-image decoder: the EXIF orientation is applied (as labelme, Pillow's
    `ImageOps.exif_transpose` and browsers do), so (H, W) is the displayed size that
    `image_header_size` reports and that labels are drawn on. Masks and depth (`read_raw`) are
    data, not photos, and are read as stored.

    Raises:
        DatasetError: undecodable data, or 16-bit colour.
        LimitError: a header size above `max_pixels()` (nothing is decoded then).
    """
    check_image_bytes(data, source=source, what=what)
    array = _imdecode(data)
    if array is None:
        raise DatasetError(source, "not a readable image")
    array = orient(array, exif_orientation(data))  # as labelme and browsers show it
    if array.dtype != np.uint8:
        raise DatasetError(source, f"colour images must be 8-bit, got {array.dtype}")
    if array.ndim == 2:
        return cv2.cvtColor(array, cv2.COLOR_GRAY2RGB)
    if array.shape[2] == 4:
        return cv2.cvtColor(array, cv2.COLOR_BGRA2RGB)
    return cv2.cvtColor(array, cv2.COLOR_BGR2RGB)


def read_image(path: str | os.PathLike[str]) -> np.ndarray:
    """Read a colour image as RGB uint8 (H, W, 3).

    Raises:
        DatasetError: missing, undecodable or 16-bit file.
    """
    return decode_image(read_bytes(path, what="image"), source=path)


def read_bytes(
    path: str | os.PathLike[str], *, what: str = "file", limit: int | None = None
) -> bytes:
    """Read a whole file, refusing one above `limit` bytes (default `max_file_bytes()`).

    Raises:
        DatasetError: missing, a folder, unreadable; LimitError: too large.
    """
    try:
        size = os.stat(path).st_size
    except FileNotFoundError:
        raise DatasetError(path, "file not found") from None
    except OSError as e:
        raise DatasetError(path, f"cannot read ({e.strerror})") from None
    allowed = max_file_bytes() if limit is None else limit
    if size > allowed:
        how = (
            f"{BYTES_PER_PIXEL} per allowed pixel; raise it with --max-pixels or GTD_MAX_PIXELS"
            if limit is None
            else "no such file needs more"
        )
        raise LimitError(
            path, f"{what} of {size} bytes is above the limit of {allowed} bytes ({how})"
        )
    return _read_bytes(path)


def read_text(path: str | os.PathLike[str], *, what: str = "file", limit: int | None = None) -> str:
    """Read a whole UTF-8 file (see `read_bytes`); a file that is not UTF-8 is a named error."""
    data = read_bytes(path, what=what, limit=limit)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise DatasetError(path, f"not UTF-8 text (byte {e.start})") from None


def _imdecode(data: bytes) -> np.ndarray | None:
    try:
        return cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    except cv2.error:  # OpenCV raises on some truncated files instead of returning None
        return None


def _read_bytes(path: str | os.PathLike[str]) -> bytes:
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise DatasetError(path, "file not found") from None
    except IsADirectoryError:
        raise DatasetError(path, "is a folder, expected a file") from None
    except OSError as e:
        raise DatasetError(path, f"cannot read ({e.strerror})") from None
