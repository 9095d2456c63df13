"""The one `--size` convention: the command line takes WIDTHxHEIGHT, Python takes (h, w)."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Collection

from gtd.errors import GtdError


def parse_size(text: str, *, minimum: int = 1) -> tuple[int, int]:
    """Parse "WIDTHxHEIGHT" (e.g. "640x480", as image tools write it) into (h, w) = (480, 640).

    Raises:
        GtdError: not two integers joined by "x", or a side below `minimum`.
    """
    parts = text.strip().lower().split("x")
    try:
        w, h = (int(p) for p in parts)
    except ValueError:
        raise GtdError(f"size must be WIDTHxHEIGHT such as 640x480, got {text!r}") from None
    if w < minimum or h < minimum:
        raise GtdError(f"size {text!r} is too small (at least {minimum}x{minimum})")
    return h, w


def format_size(size: tuple[int, int]) -> str:
    """(h, w) -> "WxH", the inverse of `parse_size`."""
    h, w = size
    return f"{w}x{h}"


def size_type(
    *, minimum: int = 1, keywords: Collection[str] = ()
) -> Callable[[str], tuple[int, int] | str]:
    """An argparse `type=` for `--size`: WIDTHxHEIGHT -> (h, w); a word in `keywords` passes as is."""

    def parse(text: str) -> tuple[int, int] | str:
        if text in keywords:
            return text
        try:
            return parse_size(text, minimum=minimum)
        except GtdError as e:
            words = "".join(f"'{k}', " for k in keywords)
            raise argparse.ArgumentTypeError(
                f"{e.reason}" + (f" (or one of {words.rstrip(', ')})" if words else "")
            ) from None

    parse.__name__ = "size"  # argparse names the type in its messages
    return parse


__all__ = ["format_size", "parse_size", "size_type"]
