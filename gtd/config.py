"""Dataclass configs loaded from YAML with `key=value` command-line overrides.

Unknown keys and values of the wrong type are errors that name the file (or the command line)
and the key; the resolved config is saved as YAML next to every output.
"""

from __future__ import annotations

import dataclasses
import os
import types
import typing
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Literal, TypeVar, Union, get_args, get_origin, get_type_hints

import yaml

from gtd.errors import ConfigError
from gtd.io import atomic_write_text

T = TypeVar("T")


def parse_overrides(overrides: Sequence[str]) -> dict[str, Any]:
    """Turn `["a.b=1", "c=[1, 2]"]` into a nested dict; values are parsed as YAML.

    Raises:
        ConfigError: an item without `=`.
    """
    out: dict[str, Any] = {}
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"command line: override {item!r} must look like key=value")
        node = out
        *parents, leaf = key.split(".")
        for p in parents:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise ConfigError(f"command line: override {item!r} conflicts with {p}={node!r}")
        try:
            node[leaf] = yaml.safe_load(value) if value != "" else ""
        except yaml.YAMLError:
            node[leaf] = value
    return out


def merge(base: Mapping[str, Any], update: Mapping[str, Any]) -> dict[str, Any]:
    """Recursively merge `update` into a copy of `base`."""
    out = dict(base)
    for k, v in update.items():
        out[k] = (
            merge(out[k], v) if isinstance(v, Mapping) and isinstance(out.get(k), Mapping) else v
        )
    return out


def from_dict(cls: type[T], data: Mapping[str, Any], *, source: str = "config") -> T:
    """Build dataclass `cls` from a mapping, checking keys and types recursively.

    Raises:
        ConfigError: unknown key or wrong type, naming `source` and the dotted key.
    """
    return typing.cast(T, _build(cls, data, source=source, prefix=""))


def _build(cls: Any, data: Any, *, source: str, prefix: str) -> Any:
    if not isinstance(data, Mapping):
        raise ConfigError(
            f"{source}: {prefix.rstrip('.') or 'top level'} must be a mapping, got {data!r}"
        )
    hints = get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(
            f"{source}: unknown key {prefix + unknown[0]!r}; valid keys: {', '.join(sorted(fields))}"
        )
    kwargs = {
        name: _coerce(hints[name], value, source=source, key=f"{prefix}{name}")
        for name, value in data.items()
    }
    try:
        return cls(**kwargs)
    except ConfigError as e:  # a field check of the dataclass: name the file (and the section)
        raise ConfigError(f"{source}: {prefix}{e.reason}" if e.path is None else str(e)) from None
    except (TypeError, ValueError) as e:
        raise ConfigError(f"{source}: {prefix}{e}") from None


def _coerce(tp: Any, value: Any, *, source: str, key: str) -> Any:
    origin, args = get_origin(tp), get_args(tp)

    def fail() -> ConfigError:
        return ConfigError(f"{source}: {key} must be {_type_name(tp)}, got {value!r}")

    if dataclasses.is_dataclass(tp):
        return _build(tp, value, source=source, prefix=f"{key}.")
    if origin in (Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _coerce(arg, value, source=source, key=key)
            except ConfigError:
                pass
        raise fail()
    if origin is Literal:
        if value in args:
            return value
        raise fail()
    if tp is Any:
        return value
    if tp is bool:
        if isinstance(value, bool):
            return value
        raise fail()
    if tp is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise fail()
    if tp is float:
        if isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
        raise fail()
    if tp is str:
        if isinstance(value, str):
            return value
        raise fail()
    if origin in (list, tuple):
        if not isinstance(value, list | tuple):
            raise fail()
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise fail()
            return tuple(
                _coerce(a, v, source=source, key=f"{key}[{i}]")
                for i, (a, v) in enumerate(zip(args, value, strict=True))
            )
        item = args[0] if args else Any
        items = [_coerce(item, v, source=source, key=f"{key}[{i}]") for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(value, Mapping):
            raise fail()
        return dict(value)
    raise ConfigError(f"{source}: {key} has an unsupported type {tp!r}")


def _type_name(tp: Any) -> str:
    origin, args = get_origin(tp), get_args(tp)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in args)
    if origin in (Union, types.UnionType):
        return " or ".join(_type_name(a) for a in args)
    if tp is type(None):
        return "null"
    return getattr(tp, "__name__", str(tp))


def read_yaml(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a YAML mapping from a file.

    Raises:
        ConfigError: missing file, invalid YAML, not a mapping.
    """
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"{path}: config file not found") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a folder, expected a YAML file") from None
    except UnicodeDecodeError as e:
        raise ConfigError(f"{path}: not UTF-8 text (byte {e.start})") from None
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: invalid YAML: {' '.join(str(e).split())}") from None
    except RecursionError:
        raise ConfigError(f"{path}: invalid YAML: nested too deeply") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a config must be a YAML mapping")
    return data


def load_config(
    cls: type[T],
    config: str | os.PathLike[str] | None = None,
    *,
    overrides: Sequence[str] | Mapping[str, Any] = (),
    named: Mapping[str, Path] | None = None,
) -> T:
    """Load dataclass `cls` from a YAML file or a named config, then apply overrides.

    Args:
        config: a path, a name in `named`, or None for the dataclass defaults.
        overrides: `key=value` strings (dotted keys for nested fields) or a mapping.
        named: names of shipped configs -> their paths.

    Raises:
        ConfigError: unknown name, file problems, unknown keys, wrong types.
    """
    data: dict[str, Any] = {}
    source = "defaults"
    if config is not None:
        named = named or {}
        path = named.get(str(config), Path(config))
        if (
            str(config) not in named
            and not path.exists()
            and not str(config).endswith((".yaml", ".yml"))
        ):
            raise ConfigError(
                f"{config}: not a config file nor a named config ({', '.join(sorted(named)) or 'none'})"
            )
        data = read_yaml(path)
        source = str(path)
    over = parse_overrides(overrides) if not isinstance(overrides, Mapping) else dict(overrides)
    from_dict(cls, data, source=source)  # report file errors against the file
    return from_dict(cls, merge(data, over), source=f"{source} + command line" if over else source)


def to_dict(cfg: Any) -> dict[str, Any]:
    """A dataclass config as plain YAML-safe data (tuples become lists)."""

    def plain(v: Any) -> Any:
        if isinstance(v, tuple | list):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        return v

    return typing.cast(dict[str, Any], plain(dataclasses.asdict(cfg)))


def save_config(path: str | os.PathLike[str], cfg: Any) -> None:
    """Write the resolved config as YAML, atomically."""
    atomic_write_text(path, yaml.safe_dump(to_dict(cfg), sort_keys=False))
