"""Label maps: which grasp types the object labels of other tools' annotations stand for.

Labs label objects (`bottle`, `mug_handle`, `shelf`), not grasp types. A label map, a YAML
mapping given to the importers with `--map`, says what each object label means::

    # object label -> grasp types; [] ignores the shape; "*" is the default for labels not listed
    kong_air_dog_squeakair_tennis_ball: [power, precision]
    mead_index_cards: [pinch]
    shelf: []
    "*": []

A label that is itself a grasp type maps to itself unless the map lists it. A shape whose label
maps to several grasp types is kept once per type (its pixels get every type's bit); one that
maps to `[]` is dropped. A label the map does not resolve is an error naming the file and the
label. Imports record the map and its sha256 in `dataset.yaml` (`label_maps`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gtd.dataset import read_info, safe_yaml, write_info
from gtd.errors import ConfigError, DatasetError, shown
from gtd.io import atomic_write_text, read_bytes
from gtd.taxonomy import GRASP_TYPES

DEFAULT_KEY = "*"
MAX_MAP_BYTES = 1 << 20  # a map is a few hundred lines; a larger file is refused unread
_HOW = "map object labels to grasp types with --map MAP.yaml (`gtd-data labels SRC --write-map MAP.yaml` writes a starting one)"


@dataclass(frozen=True)
class LabelMap:
    """Object label -> grasp types.

    Attributes:
        rules: label -> grasp types in taxonomy order; () ignores the label's shapes.
        default: the grasp types of labels not in `rules` (the `"*"` entry), or None: an error.
        path: the file the map came from (None for the empty map used without `--map`).
        sha256: hex digest of that file's bytes.
    """

    rules: dict[str, tuple[str, ...]] = field(default_factory=dict)
    default: tuple[str, ...] | None = None
    path: str | None = None
    sha256: str | None = None

    def targets(
        self,
        label: str,
        *,
        source: str | os.PathLike[str],
        where: str,
        error: type[DatasetError] = DatasetError,
    ) -> tuple[str, ...]:
        """The grasp types `label` stands for.

        Args:
            source: the annotation file, named in the error.
            where: what carries the label, e.g. "shape 3" or "category 1".

        Raises:
            DatasetError (or `error`): a label that is neither listed, nor a grasp type, nor
                covered by a `"*"` default.
        """
        found = self.resolve(label)
        if found is not None:
            return found
        if self.path is None:
            raise error(
                source,
                f"{where}: label {shown(label)} is not a grasp type ({', '.join(GRASP_TYPES)}); "
                + _HOW,
            )
        raise error(
            source,
            f"{where}: label {shown(label)} is not in the label map {self.path}, which has no "
            f'"*" default; add it to the --map file',
        )

    def resolve(self, label: str) -> tuple[str, ...] | None:
        """The grasp types of `label`, or None where the map says nothing about it."""
        if label in self.rules:
            return self.rules[label]
        if label in GRASP_TYPES:
            return (label,)
        return self.default

    def how(self, label: str) -> str:
        """Which rule resolves `label`: "map", "grasp type", "*" or "unmapped"."""
        if label in self.rules:
            return "map"
        if label in GRASP_TYPES:
            return "grasp type"
        return DEFAULT_KEY if self.default is not None else "unmapped"

    def record(self, *, source: str) -> dict[str, Any]:
        """What `dataset.yaml` keeps of this map for an import of `source`."""
        entries: dict[str, list[str]] = {k: list(v) for k, v in self.rules.items()}
        if self.default is not None:
            entries[DEFAULT_KEY] = list(self.default)
        return {"source": source, "file": self.path, "sha256": self.sha256, "map": entries}


def parse_label_map(obj: Any, *, source: str | os.PathLike[str]) -> LabelMap:
    """Check a decoded label map (a mapping of label -> list of grasp types).

    Raises:
        ConfigError: not a mapping, a key that is not a string, a value that is not a list of
            grasp types (naming the file and the key).
    """
    if obj is None:
        obj = {}
    if not isinstance(obj, Mapping):
        raise ConfigError(f"{source}: a label map must be a YAML mapping of label: [grasp types]")
    rules: dict[str, tuple[str, ...]] = {}
    default: tuple[str, ...] | None = None
    for key, value in obj.items():
        if not isinstance(key, str):
            raise ConfigError(
                f"{source}: key {shown(key)} must be a string (quote labels such as 1 or yes)"
            )
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise ConfigError(
                f"{source}: {key}: must be a list of grasp types (e.g. [pinch], or [] to "
                f"ignore the label), got {shown(value)}"
            )
        unknown = [v for v in value if v not in GRASP_TYPES]
        if unknown:
            raise ConfigError(
                f"{source}: {key}: {shown(unknown[0])} is not a grasp type "
                f"({', '.join(GRASP_TYPES)})"
            )
        if len(set(value)) != len(value):
            raise ConfigError(f"{source}: {key}: lists a grasp type more than once")
        types = tuple(t for t in GRASP_TYPES if t in value)  # taxonomy order
        if key == DEFAULT_KEY:
            default = types
        else:
            rules[key] = types
    return LabelMap(rules=rules, default=default)


def read_label_map(path: str | os.PathLike[str]) -> LabelMap:
    """Read a label map YAML file (see the module docstring); UTF-8, at most 1 MiB, no aliases.

    Raises:
        ConfigError: a missing, unreadable or invalid file, naming it (and the key).
    """
    path = Path(path)
    try:
        data = read_bytes(path, what="label map", limit=MAX_MAP_BYTES)
        text = data.decode("utf-8")
        obj = safe_yaml(text, source=path)
    except UnicodeDecodeError as e:
        raise ConfigError(f"{path}: not UTF-8 text (byte {e.start})") from None
    except DatasetError as e:
        raise ConfigError(f"{e.path}: {e.reason}") from None
    found = parse_label_map(obj, source=path)
    return dataclasses.replace(found, path=str(path), sha256=hashlib.sha256(data).hexdigest())


def record_label_map(root: str | os.PathLike[str], label_map: LabelMap, *, source: str) -> None:
    """Add `label_map` (file, sha256, entries) to `ROOT/dataset.yaml`'s `label_maps` list, once."""
    info = read_info(root)
    entries = info.extra.get("label_maps")
    entries = list(entries) if isinstance(entries, list) else []
    entry = label_map.record(source=source)
    if entry not in entries:
        entries.append(entry)
    info.extra["label_maps"] = entries
    write_info(root, info)


def starting_map(counts: Mapping[str, int], files: Mapping[str, int], *, source: str) -> str:
    """YAML text of a label map listing every label of `counts`, to be edited.

    Grasp-type labels map to themselves; every other label maps to `[]` (ignored) until the
    user gives it grasp types. Each line says how many shapes and files carry the label.
    """
    lines = [
        f"# label map for `gtd-data import-labelme/import-coco --map`, from {source}",
        '# object label -> grasp types; [] ignores the label\'s shapes; a "*" entry is the',
        "# default for labels not listed. Grasp types: " + ", ".join(GRASP_TYPES) + ".",
        "# Every label that is not a grasp type is ignored until you give it grasp types.",
    ]
    for label in sorted(counts):
        value = f"[{label}]" if label in GRASP_TYPES else "[]"
        n, k = counts[label], files.get(label, 0)
        lines.append(
            f"{json.dumps(label, ensure_ascii=False)}: {value}"
            f"  # {n} shape{'s' if n != 1 else ''} in {k} file{'s' if k != 1 else ''}"
        )
    return "\n".join(lines) + "\n"


def write_starting_map(
    path: str | os.PathLike[str],
    counts: Mapping[str, int],
    files: Mapping[str, int],
    *,
    source: str,
) -> None:
    """Write `starting_map(...)` to `path` atomically."""
    atomic_write_text(path, starting_map(counts, files, source=source))


def label_table(
    counts: Mapping[str, int], label_map: LabelMap | None, *, unit: str = "shapes"
) -> list[str]:
    """Lines of a table: each source label, its count of `unit` and where they go."""
    rows = [("label", unit, "grasp types")]
    for label in sorted(counts):
        if label_map is None:
            dest = "(itself)" if label in GRASP_TYPES else "(needs --map)"
        else:
            types = label_map.resolve(label)
            how = label_map.how(label)
            if types is None:
                dest = "(unmapped: an error)"
            else:
                dest = (", ".join(types) or "ignored") + (
                    f"  (via {DEFAULT_KEY!r})" if how == DEFAULT_KEY else ""
                )
        rows.append((json.dumps(label, ensure_ascii=False), str(counts[label]), dest))
    w0, w1 = (max(len(r[i]) for r in rows) for i in (0, 1))
    return [f"{a:<{w0}}  {b:>{w1}}  {c}" for a, b, c in rows]


__all__ = [
    "DEFAULT_KEY",
    "LabelMap",
    "label_table",
    "parse_label_map",
    "read_label_map",
    "record_label_map",
    "starting_map",
    "write_starting_map",
]
