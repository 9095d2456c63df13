"""Tests for gtd.config: dataclass configs from YAML with dotted command-line overrides."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import pytest
import yaml

from gtd.config import (
    ConfigError,
    from_dict,
    load_config,
    merge,
    parse_overrides,
    read_yaml,
    save_config,
    to_dict,
)


@dataclass
class Optim:
    name: Literal["sgd", "adamw"] = "sgd"
    lr: float = 0.01
    betas: tuple[float, float] = (0.9, 0.999)


@dataclass
class Data:
    root: str = "data/tiny"
    size: tuple[int, int] = (120, 160)
    use_depth: bool = False
    classes: list[str] = field(default_factory=list)
    weights: str | None = None


@dataclass
class Config:
    model: str = "lraspp"
    epochs: int = 2
    data: Data = field(default_factory=Data)
    optim: Optim = field(default_factory=Optim)
    extras: dict[str, Any] = field(default_factory=dict)
    scale: tuple[float, ...] = (0.5, 2.0)


def _write(path, data):
    path.write_text(yaml.safe_dump(data))
    return path


def test_defaults_without_a_file():
    assert load_config(Config) == Config()


def test_nested_yaml_with_literal_tuples_and_optional(tmp_path):
    path = _write(
        tmp_path / "c.yaml",
        {
            "epochs": 5,
            "data": {"size": [60, 80], "weights": "w.pt", "classes": ["pinch"]},
            "optim": {"name": "adamw", "lr": 1, "betas": [0.8, 0.9]},
            "scale": [0.25, 1.0, 4.0],
        },
    )
    cfg = load_config(Config, path)
    assert cfg.epochs == 5
    assert cfg.data == Data(size=(60, 80), weights="w.pt", classes=["pinch"])
    assert isinstance(cfg.data.size, tuple)
    assert cfg.optim.name == "adamw"
    assert cfg.optim.lr == 1.0 and isinstance(cfg.optim.lr, float)  # int accepted for float
    assert cfg.optim.betas == (0.8, 0.9)
    assert cfg.scale == (0.25, 1.0, 4.0)


def test_unknown_key_names_the_file_and_the_key(tmp_path):
    path = _write(tmp_path / "bad.yaml", {"epochs": 1, "epoch": 2})
    with pytest.raises(
        ConfigError, match=r"bad.yaml: unknown key 'epoch'; valid keys: data, epochs"
    ):
        load_config(Config, path)
    path = _write(tmp_path / "nested.yaml", {"optim": {"momentum": 0.9}})
    with pytest.raises(ConfigError, match=r"nested.yaml: unknown key 'optim.momentum'"):
        load_config(Config, path)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"epochs": "two"}, "epochs must be int, got 'two'"),
        ({"epochs": 2.5}, "epochs must be int, got 2.5"),
        ({"epochs": True}, "epochs must be int, got True"),
        ({"optim": {"lr": "fast"}}, "optim.lr must be float, got 'fast'"),
        ({"optim": {"name": "adam"}}, "optim.name must be one of 'sgd', 'adamw', got 'adam'"),
        ({"optim": {"betas": [0.9]}}, r"optim.betas must be tuple"),
        ({"optim": {"betas": [0.9, "x"]}}, r"optim.betas\[1\] must be float, got 'x'"),
        ({"data": {"use_depth": "yes"}}, "data.use_depth must be bool, got 'yes'"),
        ({"data": {"weights": 3}}, "data.weights must be str or null, got 3"),
        ({"data": {"classes": "pinch"}}, "data.classes must be list"),
        ({"data": {"classes": [1]}}, r"data.classes\[0\] must be str, got 1"),
        ({"data": 5}, "data must be a mapping, got 5"),
        ({"extras": [1]}, "extras must be dict"),
    ],
)
def test_wrong_types_name_the_file_and_key(tmp_path, data, message):
    path = _write(tmp_path / "t.yaml", data)
    with pytest.raises(ConfigError, match=f"t.yaml: {message}"):
        load_config(Config, path)


def test_overrides_with_dotted_keys(tmp_path):
    path = _write(tmp_path / "c.yaml", {"epochs": 5, "optim": {"lr": 0.1}})
    cfg = load_config(
        Config,
        path,
        overrides=["optim.lr=0.5", "data.size=[30, 40]", "data.weights=null", "model=segnet"],
    )
    assert cfg.optim.lr == 0.5 and cfg.epochs == 5  # the file's other values stay
    assert cfg.data.size == (30, 40) and cfg.data.weights is None and cfg.model == "segnet"
    cfg = load_config(Config, overrides={"optim": {"name": "adamw"}})
    assert cfg.optim.name == "adamw" and cfg.optim.lr == 0.01


def test_override_errors_name_the_command_line(tmp_path):
    path = _write(tmp_path / "c.yaml", {"epochs": 5})
    with pytest.raises(ConfigError, match=r"c.yaml \+ command line: unknown key 'optim.lrate'"):
        load_config(Config, path, overrides=["optim.lrate=1"])
    with pytest.raises(ConfigError, match=r"command line: epochs must be int, got 'many'"):
        load_config(Config, path, overrides=["epochs=many"])
    with pytest.raises(ConfigError, match="override 'epochs' must look like key=value"):
        load_config(Config, path, overrides=["epochs"])
    with pytest.raises(ConfigError, match=r"override 'data.root=x' conflicts with data=1"):
        parse_overrides(["data=1", "data.root=x"])


def test_parse_overrides_values_are_yaml():
    assert parse_overrides(["a.b=1", "a.c=[1, 2]", "d=text", "e=", "f=true", "g={x: 1}"]) == {
        "a": {"b": 1, "c": [1, 2]},
        "d": "text",
        "e": "",
        "f": True,
        "g": {"x": 1},
    }
    assert parse_overrides(["s=[unclosed"]) == {"s": "[unclosed"}  # not YAML: kept as text


def test_merge_is_recursive_and_pure():
    base = {"a": {"b": 1, "c": 2}, "d": 3}
    update = {"a": {"b": 10}, "e": 4}
    out = merge(base, update)
    assert out == {"a": {"b": 10, "c": 2}, "d": 3, "e": 4}
    assert base == {"a": {"b": 1, "c": 2}, "d": 3} and update == {"a": {"b": 10}, "e": 4}


def test_save_load_round_trip(tmp_path):
    cfg = load_config(Config, overrides=["data.size=[7, 9]", "optim.name=adamw", "extras={k: v}"])
    save_config(tmp_path / "out" / "config.yaml", cfg)
    raw = yaml.safe_load((tmp_path / "out" / "config.yaml").read_text())
    assert raw["data"]["size"] == [7, 9]  # tuples are written as plain lists
    assert load_config(Config, tmp_path / "out" / "config.yaml") == cfg
    assert to_dict(cfg)["optim"] == {"name": "adamw", "lr": 0.01, "betas": [0.9, 0.999]}


def test_named_configs_and_file_errors(tmp_path):
    path = _write(tmp_path / "quick.yaml", {"epochs": 9})
    assert load_config(Config, "quick", named={"quick": path}).epochs == 9
    with pytest.raises(ConfigError, match=r"paper: not a config file nor a named config \(quick\)"):
        load_config(Config, "paper", named={"quick": path})
    with pytest.raises(ConfigError, match=r"missing.yaml: config file not found"):
        load_config(Config, tmp_path / "missing.yaml")
    (tmp_path / "broken.yaml").write_text("epochs: [1\n")
    with pytest.raises(ConfigError, match=r"broken.yaml: invalid YAML"):
        read_yaml(tmp_path / "broken.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n")
    with pytest.raises(ConfigError, match=r"list.yaml: a config must be a YAML mapping"):
        read_yaml(tmp_path / "list.yaml")
    (tmp_path / "empty.yaml").write_text("")
    assert load_config(Config, tmp_path / "empty.yaml") == Config()


def test_from_dict_direct():
    assert from_dict(Optim, {"lr": 2}, source="x") == Optim(lr=2.0)
    with pytest.raises(ConfigError, match=r"^x: top level must be a mapping"):
        from_dict(Optim, [1], source="x")


def test_unreadable_config_files_name_the_file(tmp_path):
    from gtd.config import ConfigError as Err
    from gtd.config import read_yaml

    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(b"name: caf\xe9\n")
    with pytest.raises(Err, match=r"latin1\.yaml: not UTF-8"):
        read_yaml(bad)
    with pytest.raises(Err, match="is a folder"):
        read_yaml(tmp_path)
