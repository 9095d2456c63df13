"""Atomic file writes and image reading with errors that name the file and sizes that are bounded.

Every image, mask and embedded PNG is checked against `max_pixels()` from its header, before it
is decoded; every file read whole is checked against `max_file_bytes()`. The limit defaults to
`DEFAULT_MAX_PIXELS` (2**25 pixels, e.g. 8192x4096), comes from the `GTD_MAX_PIXELS` environment
variable if set, and commands take `--max-pixels N` (see `set_max_pixels`).
"""

from __future__ import annotations

import errno
import io
import json
import math
import os
import re
import socket
import struct
import tempfile
import time
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, BinaryIO

import cv2
import numpy as np
from PIL import Image, UnidentifiedImageError

from gtd.errors import DatasetError, LimitError

DEFAULT_MAX_PIXELS = 1 << 25
DEPTH_SCALE = 0.001
"""Metres per depth PNG unit (millimetres): the default of dataset.yaml's `depth_scale`, of
gtd-synth and of gtd-analyze's `--depth-scale`."""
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


_JPEG_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}
#: EXIF orientations that swap width and height (a 90-degree turn); see `orient`.
_TRANSPOSING = {5, 6, 7, 8}


def _jpeg_size(data: bytes) -> tuple[int, int] | None:
    """(h, w) from a JPEG's first start-of-frame marker, or None if the markers do not say."""
    i = 2
    while i + 9 <= len(data):
        if data[i] != 0xFF:
            return None
        marker = data[i + 1]
        if marker == 0xFF:  # fill byte
            i += 1
            continue
        if marker in (0x01, *range(0xD0, 0xD8)):  # markers without a length
            i += 2
            continue
        (length,) = struct.unpack(">H", data[i + 2 : i + 4])
        if marker in _JPEG_SOF:
            h, w = struct.unpack(">HH", data[i + 5 : i + 9])
            return int(h), int(w)
        if marker == 0xDA or length < 2:  # scan data before any frame header
            return None
        i += 2 + length
    return None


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

    PNG and JPEG headers are read here; other formats through Pillow's lazy `Image.open`.

    Raises:
        DatasetError: not an image format the header reader knows.
        LimitError: a header Pillow itself refuses as a decompression bomb.
    """
    size: tuple[int, int] | None = None
    if data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= 24 and data[12:16] == b"IHDR":
        w, h = struct.unpack(">II", data[16:24])
        size = int(h), int(w)
    elif data[:2] == b"\xff\xd8":
        size = _jpeg_size(data)
        if size is not None:  # refuse a huge frame before Pillow parses anything else
            check_pixels(*size, source=source)
    if size is None:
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
        size = int(h), int(w)
    if exif_orientation(data) in _TRANSPOSING:
        return size[1], size[0]
    return size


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
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        if not isinstance(exc, KeyboardInterrupt) and isinstance(
            exc.__context__, KeyboardInterrupt
        ):
            # the writer failed while unwinding from Ctrl+C (torch.save's zip writer raises
            # RuntimeError from its cleanup): Ctrl+C is what happened, and the command says so
            raise exc.__context__ from None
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
        except OSError:
            continue
        if remove_if_unlocked(p):
            removed.append(p)
    return removed


def remove_if_unlocked(path: str | os.PathLike[str]) -> bool:
    """Delete a temporary file unless a live writer holds its lock (`atomic_open`); whether it
    was deleted."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return False
    try:
        if lock_fd(fd, blocking=False):
            Path(path).unlink(missing_ok=True)
            return True
        return False
    finally:
        os.close(fd)


class LockedError(DatasetError):
    """Another process holds the writer lock of a folder or shard (see `writer_lock`)."""


@contextmanager
def writer_lock(path: str | os.PathLike[str], *, what: str = "this folder") -> Iterator[Path]:
    """Hold the writer lock file `path` while the block runs; refuse if another process holds it.

    The lock file records the holder's pid and host. With `fcntl` the lock is the kernel's
    advisory `flock`, released when the holder exits or is killed, so a lock left by a killed
    run is stale by construction and taken over. Without `fcntl` (Windows) the file is created
    with O_EXCL and a file whose pid no longer runs on this host is stale and replaced.

    Raises:
        LockedError: another live process holds the lock (names the file and the holder).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    me = f"{os.getpid()} {socket.gethostname()}\n"
    if fcntl is not None:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            if not lock_fd(fd, blocking=False):
                holder = os.pread(fd, 200, 0).decode("utf-8", "replace").split()
                raise LockedError(path, _held_by(holder, what))
            os.ftruncate(fd, 0)
            os.pwrite(fd, me.encode(), 0)
            try:
                yield path
            finally:
                os.ftruncate(fd, 0)  # released below; an empty file is a free lock
        finally:
            os.close(fd)
        return
    for _ in range(2):  # pragma: no cover - platforms without fcntl
        try:
            fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            break
        except FileExistsError:
            holder = path.read_text(encoding="utf-8", errors="replace").split()
            if _holder_alive(holder):
                raise LockedError(path, _held_by(holder, what)) from None
            path.unlink(missing_ok=True)  # stale: its writer is gone
    else:  # pragma: no cover
        raise LockedError(path, _held_by([], what))
    try:  # pragma: no cover
        os.write(fd, me.encode())
        os.close(fd)
        yield path
    finally:  # pragma: no cover
        path.unlink(missing_ok=True)


def _held_by(holder: list[str], what: str) -> str:
    who = f"process {holder[0]} on {holder[1]}" if len(holder) >= 2 else "another process"
    how = (
        "a lock of a process that has exited is released by itself"
        if fcntl is not None
        else "delete this file if that process is gone"
    )
    return f"{who} is writing {what}; wait until it finishes or stop it ({how})"


def _holder_alive(holder: list[str]) -> bool:  # pragma: no cover - platforms without fcntl
    """Whether a lock file's holder may still run: only a pid of this host that is gone is not."""
    if len(holder) < 2 or holder[1] != socket.gethostname() or os.name != "posix":
        return True  # cannot tell (another host; os.kill(pid, 0) would kill on Windows)
    try:
        os.kill(int(holder[0]), 0)
    except (ValueError, ProcessLookupError):
        return False
    except PermissionError:
        return True
    return True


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


def read_depth_png(
    path: str | os.PathLike[str],
    *,
    depth_scale: float = DEPTH_SCALE,
    shape: tuple[int, int] | None = None,
) -> np.ndarray:
    """Read a uint16 depth PNG (`depth_scale` metres per unit, 0 = unknown) as (H, W) float32 metres.

    The one depth decoder: dataset samples (`read_depth`), gtd-analyze's `--depth` and the
    annotation tool all read depth through it.

    Args:
        shape: the (H, W) the depth must have (its image's), or None.

    Raises:
        DatasetError: unreadable file, not single-channel 16-bit, or a size other than `shape`.
    """
    raw = read_raw(path)
    if raw.ndim != 2 or raw.dtype != np.uint16:
        raise DatasetError(
            path, f"depth PNG must be single-channel 16-bit, got {raw.shape} {raw.dtype}"
        )
    if shape is not None and raw.shape != tuple(shape):
        raise DatasetError(
            path,
            f"depth is {raw.shape[1]}x{raw.shape[0]}, the image is {shape[1]}x{shape[0]}",
        )
    return raw.astype(np.float32) * np.float32(depth_scale)


NPY_MAX_HEADER = 10_000  # numpy's own default `max_header_size`


def read_npy_header(
    path: str | os.PathLike[str],
) -> tuple[tuple[int, ...], np.dtype, bool, int]:
    """The declared (shape, dtype, fortran_order, data offset) of an `.npy` file, from its header only.

    Raises:
        DatasetError: missing file, an `.npz` archive (a zip), not an `.npy` file, a header
            numpy refuses, or an object dtype (it would need pickle).
    """
    try:
        with open(path, "rb") as f:
            start = f.read(6)
            if start[:4] == b"PK\x03\x04":
                raise DatasetError(
                    path,
                    "is an .npz archive (a zip of arrays), not an .npy array; save one array "
                    "with np.save, or rename it to .npz",
                )
            if start != b"\x93NUMPY":
                raise DatasetError(path, "not a readable .npy file (no \\x93NUMPY magic)")
            f.seek(0)
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                shape, fortran, dtype = np.lib.format.read_array_header_1_0(
                    f, max_header_size=NPY_MAX_HEADER
                )
            elif version == (2, 0):
                shape, fortran, dtype = np.lib.format.read_array_header_2_0(
                    f, max_header_size=NPY_MAX_HEADER
                )
            else:
                raise DatasetError(path, f".npy format version {version} is not supported")
            offset = f.tell()
    except FileNotFoundError:
        raise DatasetError(path, "file not found") from None
    except IsADirectoryError:
        raise DatasetError(path, "is a folder, expected a file") from None
    except DatasetError:
        raise
    except OSError as e:
        raise DatasetError(path, f"cannot read ({e.strerror})") from None
    except (ValueError, SyntaxError, TypeError, OverflowError) as e:
        raise DatasetError(
            path, f"not a readable .npy header ({' '.join(str(e).split())})"
        ) from None
    if dtype.hasobject:
        raise DatasetError(
            path, f".npy of dtype {dtype} needs pickle; only numeric arrays are read"
        )
    return tuple(int(v) for v in shape), dtype, bool(fortran), offset


def read_npy(
    path: str | os.PathLike[str],
    *,
    shape: tuple[int, ...] | None = None,
    what: str = "array",
) -> np.ndarray:
    """Read an `.npy` array after checking its header: nothing is allocated from a header alone.

    The declared shape must equal `shape` (if given); its last two axes are an image's and are
    checked against `max_pixels()`, and its byte size against the file's (a truncated file or
    one claiming more data than it holds is refused before reading).

    Raises:
        DatasetError: see `read_npy_header`; a shape other than `shape`, or a size mismatch.
        LimitError: a declared size above the pixel limit.
    """
    declared, dtype, fortran, offset = read_npy_header(path)
    if shape is not None and declared != tuple(shape):
        raise DatasetError(path, f"{what} has shape {declared}, expected {tuple(shape)}")
    if any(d > max_pixels() for d in declared):  # also for arrays with a zero-length axis
        raise LimitError(
            path, f"{what} of shape {declared} has an axis above the limit of {max_pixels()}"
        )
    if len(declared) >= 2:
        check_pixels(declared[-2], declared[-1], source=path, what=what)
    count = math.prod(declared)
    planes = count // max(1, declared[-2] * declared[-1]) if len(declared) >= 2 else 1
    if planes > 64 or count > 64 * max_pixels():
        raise LimitError(
            path,
            f"{what} of shape {declared} is above the limit of 64 planes of {max_pixels()} pixels",
        )
    nbytes = count * dtype.itemsize
    size = os.stat(path).st_size
    if size != offset + nbytes:
        raise DatasetError(
            path,
            f"holds {size - offset} bytes of data; its header declares {declared} {dtype} = "
            f"{nbytes} bytes (truncated or not an .npy file)",
        )
    try:
        with open(path, "rb") as f:
            f.seek(offset)
            flat = np.fromfile(f, dtype=dtype, count=count)
    except (OSError, ValueError) as e:
        raise DatasetError(path, f"cannot read the .npy data ({e})") from None
    if flat.size != count:
        raise DatasetError(path, "truncated .npy data")
    return flat.reshape(declared, order="F" if fortran else "C")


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


JSON_MAX_DEPTH = 100
"""The deepest nesting of arrays and objects any JSON the toolkit reads may have (labelme files,
COCO files, model cards and configs nest fewer than 10 levels)."""
JSON_MAX_INT_DIGITS = 64
"""The longest integer literal (digits) any JSON the toolkit reads may hold."""
_JSON_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"', re.DOTALL)
_JSON_CHUNK = 1 << 20


def json_depth(data: bytes) -> int:
    """The deepest nesting of [ and { in JSON bytes (string contents are skipped)."""
    stripped = _JSON_STRING.sub(b'""', data)
    depth = deepest = 0
    for start in range(0, len(stripped), _JSON_CHUNK):  # bounded memory for any file size
        chunk = np.frombuffer(stripped[start : start + _JSON_CHUNK], np.uint8)
        step = (chunk == ord("[")).astype(np.int64) + (chunk == ord("{"))
        step -= (chunk == ord("]")).astype(np.int64) + (chunk == ord("}"))
        if not step.any():
            continue
        running = depth + np.cumsum(step)
        deepest = max(deepest, int(running.max()))
        depth = int(running[-1])
    return deepest


def load_json(
    data: bytes | str,
    *,
    source: str | os.PathLike[str],
    error: type[DatasetError] = DatasetError,
    max_depth: int = JSON_MAX_DEPTH,
    max_int_digits: int = JSON_MAX_INT_DIGITS,
) -> Any:
    """Decode JSON bytes (UTF-8) or text with bounded nesting and integers; the one JSON reader.

    Nesting deeper than `max_depth` and integer literals longer than `max_int_digits` are refused
    before anything is built from them (no RecursionError, no 5,000-digit int).

    Raises:
        DatasetError (or `error`): not UTF-8, invalid JSON, too deep, or too long an integer,
            naming `source`.
    """
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    try:
        text = raw.decode("utf-8") if isinstance(data, bytes) else data
    except UnicodeDecodeError as e:
        raise error(source, f"not UTF-8 text (byte {e.start})") from None
    depth = json_depth(raw)
    if depth > max_depth:
        raise error(
            source, f"invalid JSON: nested {depth} levels deep, more than the {max_depth} allowed"
        )

    def bounded_int(literal: str) -> int:
        if len(literal.lstrip("-")) > max_int_digits:
            raise error(
                source,
                f"invalid JSON: an integer of {len(literal.lstrip('-'))} digits, more than the "
                f"{max_int_digits} allowed",
            )
        return int(literal)

    try:
        return json.loads(text, parse_int=bounded_int)
    except json.JSONDecodeError as e:
        raise error(source, f"invalid JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    except DatasetError:
        raise
    except RecursionError:
        raise error(source, "invalid JSON: nested too deeply") from None
    except ValueError as e:
        raise error(source, f"invalid JSON: {e}") from None


def read_json(
    path: str | os.PathLike[str],
    *,
    what: str = "JSON file",
    error: type[DatasetError] = DatasetError,
    limit: int | None = None,
) -> Any:
    """Read a JSON file whole (size-limited as `read_bytes`) and decode it with `load_json`."""
    return load_json(read_bytes(path, what=what, limit=limit), source=path, error=error)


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
