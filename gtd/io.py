"""Atomic file writes and image reading with errors that name the file."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO

import cv2
import numpy as np

from gtd.errors import DatasetError


@contextmanager
def atomic_open(path: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """Open a temporary file beside `path` for binary writing; on success it replaces `path`.

    Readers see either the old file or the new one, never a partial write; on an exception the
    temporary file is removed and `path` is left as it was. Streams, so large files (checkpoints)
    need not be held in memory.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o644)  # mkstemp makes owner-only files; datasets are meant to be shared
        with os.fdopen(fd, "wb") as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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
    data = _read_bytes(path)
    array = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if array is None:
        raise DatasetError(path, "not a readable image")
    return array


def decode_image(data: bytes, *, source: str | os.PathLike[str] = "<bytes>") -> np.ndarray:
    """Decode encoded image bytes to an RGB uint8 (H, W, 3) array (grey and RGBA converted).

    Raises:
        DatasetError: undecodable data, or 16-bit colour.
    """
    array = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if array is None:
        raise DatasetError(source, "not a readable image")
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
    return decode_image(_read_bytes(path), source=path)


def _read_bytes(path: str | os.PathLike[str]) -> bytes:
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise DatasetError(path, "file not found") from None
    except IsADirectoryError:
        raise DatasetError(path, "is a folder, expected a file") from None
    except OSError as e:
        raise DatasetError(path, f"cannot read ({e.strerror})") from None
