"""Bounded, typed reading of untrusted values: JSON text, numbers and IDs.

Python's `json` follows nesting by recursion (a document nested 10^5 deep raises RecursionError),
turns `1e400` into infinity, accepts `NaN`, and converts integers of thousands of digits. Every
JSON a client sends or a label file holds goes through `loads_json`, which refuses all of these
with a `LimitError` or `DatasetError` naming the source; numbers and IDs taken out of such a
document go through `finite`, `integer` and `check_id`, so no overflow, index or file-name error
can come from a value someone else chose.
"""

from __future__ import annotations

import json
import math
import os
import re
from typing import Any

import numpy as np

from gtd.errors import DatasetError, GtdError, LimitError

MAX_JSON_DEPTH = 64
"""Deepest nesting of arrays and objects accepted (labelme documents need 5)."""
MAX_INT_DIGITS = 40
"""Longest integer literal accepted (an int64 has 19 digits)."""
MAX_ID_BYTES = 200
"""Longest image ID in UTF-8 bytes: `.ID.json.XXXXXXXX.tmp` must fit a 255-byte file name."""

_BRACKETS = re.compile(rb'"(?:[^"\\]|\\.)*"|[\[\]{}]', re.DOTALL)
_ID_RE = re.compile(r"^[^/\\\x00-\x1f\x7f.\s][^/\\\x00-\x1f\x7f]*$")


class ValueRefused(GtdError):
    """A number, ID or field from a client or a file is of the wrong type or out of range."""


class NotFinite(DatasetError):
    """JSON that is well formed but holds NaN, Infinity or a number that overflows a float."""


def json_depth(data: bytes) -> int:
    """The deepest nesting of `[`/`{` in JSON bytes (brackets inside strings not counted).

    Linear in the size, no recursion; malformed text is left to the parser.
    """
    depth = deepest = 0
    for m in _BRACKETS.finditer(data):
        c = m.group()
        if c in (b"[", b"{"):
            depth += 1
            deepest = max(deepest, depth)
        elif c in (b"]", b"}"):
            depth -= 1
    return deepest


def loads_json(
    data: bytes | str,
    *,
    source: str | os.PathLike[str],
    max_depth: int = MAX_JSON_DEPTH,
    max_int_digits: int = MAX_INT_DIGITS,
    error: type[DatasetError] = DatasetError,
) -> Any:
    """Decode JSON with bounded nesting and numbers; every failure names `source`.

    Args:
        data: UTF-8 bytes or text.
        max_depth: deepest nesting of arrays and objects accepted.
        max_int_digits: longest integer literal accepted.
        error: the class raised for malformed JSON (a `DatasetError` subclass).

    Raises:
        LimitError: nested deeper than `max_depth`, or an integer longer than `max_int_digits`.
        NotFinite: NaN, Infinity or a number that overflows a float.
        DatasetError (or `error`): not UTF-8 or not JSON.
    """
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    depth = json_depth(raw)
    if depth > max_depth:
        raise LimitError(source, f"JSON nested {depth} deep, deeper than the limit of {max_depth}")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise error(source, f"not UTF-8 text (byte {e.start})") from None

    def parse_int(s: str) -> int:
        if len(s.lstrip("-")) > max_int_digits:
            raise LimitError(
                source, f"an integer of {len(s)} digits, longer than the limit of {max_int_digits}"
            )
        return int(s)

    def parse_float(s: str) -> float:
        value = float(s)
        if not math.isfinite(value):
            shown = s[:20] + ("..." if len(s) > 20 else "")
            raise NotFinite(source, f"the number {shown} is not finite as a float")
        return value

    def parse_constant(name: str) -> Any:
        raise NotFinite(source, f"{name} is not a finite number")

    try:
        return json.loads(
            text, parse_int=parse_int, parse_float=parse_float, parse_constant=parse_constant
        )
    except (LimitError, NotFinite):
        raise
    except json.JSONDecodeError as e:
        raise error(source, f"invalid JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    except (ValueError, RecursionError) as e:
        raise error(source, f"invalid JSON: {e}") from None


def is_number(value: Any) -> bool:
    """A JSON number (int or float, not bool) that is finite as a float."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:  # an int beyond float range
        return False


def finite(value: Any, name: str, *, lo: float = -math.inf, hi: float = math.inf) -> float:
    """`value` as a float if it is a finite number in [lo, hi].

    Raises:
        ValueRefused: naming `name`, the range and the value (shortened).
    """
    if not is_number(value) or not lo <= float(value) <= hi:
        raise ValueRefused(
            f"'{name}' must be a finite number in [{lo:g}, {hi:g}], got {_short(value)}"
        )
    return float(value)


def integer(value: Any, name: str, *, lo: int, hi: int) -> int:
    """`value` as an int if it is an integer (not bool) in [lo, hi].

    Raises:
        ValueRefused: naming `name`, the range and the value (shortened).
    """
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
        raise ValueRefused(f"'{name}' must be an integer in [{lo}, {hi}], got {_short(value)}")
    return int(value)


def id_problem(image_id: str) -> str | None:
    """Why `image_id` cannot be an image ID (a plain file stem), or None if it can.

    An ID is one file name: no separators, control characters or leading dot (so no `.` or
    `..`), no leading or trailing white space, at most `MAX_ID_BYTES` UTF-8 bytes.
    """
    if not isinstance(image_id, str) or not _ID_RE.match(image_id):
        return "not a plain file name"
    if image_id != image_id.strip():
        return "starts or ends with white space"
    try:
        size = len(image_id.encode("utf-8"))
    except UnicodeEncodeError:
        return "not valid Unicode"
    if size > MAX_ID_BYTES:
        return f"{size} bytes long, more than the limit of {MAX_ID_BYTES}"
    return None


def _short(value: Any) -> str:
    text = (
        repr(value) if not isinstance(value, int) or value.bit_length() < 200 else "a huge integer"
    )
    return text if len(text) <= 40 else text[:37] + "..."


__all__ = [
    "MAX_ID_BYTES",
    "MAX_INT_DIGITS",
    "MAX_JSON_DEPTH",
    "NotFinite",
    "ValueRefused",
    "finite",
    "id_problem",
    "integer",
    "is_number",
    "json_depth",
    "loads_json",
]
