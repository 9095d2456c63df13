"""Review status of labelled images, stored in the labelme JSON's `flags` so it travels with the file.

An image is `todo` while it has no `labels/ID.json`; once the file exists it is `labelled`, unless
its flags say otherwise: `{"flags": {"review": "needs_review"}}` or `"accepted"` (or `"todo"`, to
put a labelled image back in the queue). `gtd-annotate` sets the flag; `gtd-data split` and
`gtd-data stats` can keep only images of one status (`--status accepted`).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from gtd.errors import ConfigError
from gtd.io import DatasetError, read_json

REVIEW_KEY = "review"
REVIEW_STATES = ("todo", "labelled", "needs_review", "accepted")


def status_from_flags(flags: Any, *, exists: bool = True) -> str:
    """The review status of a label document with these `flags` (`todo` if there is no document).

    A missing, non-string or unknown `review` flag counts as `labelled`: the file exists, so someone
    looked at the image, and a flag written by another tool must not hide it.
    """
    if not exists:
        return "todo"
    value = flags.get(REVIEW_KEY) if isinstance(flags, dict) else None
    return value if isinstance(value, str) and value in REVIEW_STATES else "labelled"


def read_status(path: str | os.PathLike[str]) -> str:
    """Review status of one labels file (`todo` when it does not exist).

    Only the top-level `flags` are looked at; the shapes are not validated here.

    Raises:
        DatasetError: the file exists but is not a readable JSON object, naming it.
    """
    path = Path(path)
    if not path.exists():
        return "todo"
    obj = read_json(path, what="labelme JSON")
    if not isinstance(obj, dict):
        raise DatasetError(path, "top level must be a JSON object")
    return status_from_flags(obj.get("flags"))


def check_statuses(statuses: Iterable[str]) -> tuple[str, ...]:
    """Return `statuses` as a tuple if every one is a review state.

    Raises:
        ValueError: an unknown state, listing the known ones.
    """
    out = tuple(statuses)
    for s in out:
        if s not in REVIEW_STATES:
            raise ConfigError(f"unknown review status {s!r} (one of {', '.join(REVIEW_STATES)})")
    return out


def filter_by_status(
    root: str | os.PathLike[str], ids: Iterable[str], statuses: Iterable[str]
) -> list[str]:
    """Keep the IDs whose `labels/ID.json` has one of `statuses`, in their order.

    Raises:
        ValueError: an unknown status.
        DatasetError: an unreadable labels file, naming it.
    """
    wanted = set(check_statuses(statuses))
    labels = Path(root) / "labels"
    return [i for i in ids if read_status(labels / f"{i}.json") in wanted]


__all__ = [
    "REVIEW_KEY",
    "REVIEW_STATES",
    "check_statuses",
    "filter_by_status",
    "read_status",
    "status_from_flags",
]
