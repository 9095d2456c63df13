"""Tests for gtd.label_map: reading, resolving, writing and recording label maps."""

import hashlib

import pytest
import yaml

from gtd.dataset import create_dataset, read_info
from gtd.errors import ConfigError, DatasetError
from gtd.label_map import (
    LabelMap,
    label_table,
    parse_label_map,
    read_label_map,
    record_label_map,
    starting_map,
    write_starting_map,
)

ISSUE_MAP = """\
# object label -> grasp types; [] ignores the shape; "*" is the default for labels not listed
kong_air_dog_squeakair_tennis_ball: [power, precision]
mead_index_cards: [pinch]
shelf: []
"*": []
"""


def test_read_resolves_listed_labels_grasp_types_and_the_default(tmp_path):
    path = tmp_path / "map.yaml"
    path.write_text(ISSUE_MAP, encoding="utf-8")
    m = read_label_map(path)
    assert m.path == str(path)
    assert m.sha256 == hashlib.sha256(ISSUE_MAP.encode()).hexdigest()
    where = {"source": "a.json", "where": "shape 0"}
    assert m.targets("kong_air_dog_squeakair_tennis_ball", **where) == ("power", "precision")
    assert m.targets("mead_index_cards", **where) == ("pinch",)
    assert m.targets("shelf", **where) == ()
    assert m.targets("pinch", **where) == ("pinch",)  # a grasp type maps to itself, not to "*"
    assert m.targets("anything else", **where) == ()  # "*"
    assert [m.how(x) for x in ("shelf", "tripod", "bowl")] == ["map", "grasp type", "*"]


def test_types_come_out_in_taxonomy_order_and_a_listed_grasp_type_is_overridden():
    m = parse_label_map({"cup": ["tripod", "large_wrap"], "pinch": []}, source="m.yaml")
    assert m.resolve("cup") == ("large_wrap", "tripod")
    assert m.resolve("pinch") == ()
    assert m.resolve("bowl") is None


def test_unmapped_label_without_a_map_names_file_label_and_the_option():
    with pytest.raises(DatasetError) as e:
        LabelMap().targets("shelf", source="x/a.json", where="shape 3")
    msg = str(e.value)
    assert msg.startswith("x/a.json: shape 3: label 'shelf' is not a grasp type")
    assert "--map MAP.yaml" in msg and "--write-map" in msg


def test_unmapped_label_with_a_map_and_no_default_names_the_map(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text("shelf: []\n", encoding="utf-8")
    with pytest.raises(
        DatasetError,
        match=r"^a.json: shape 1: label 'bowl' is not in the label map .*m.yaml.*\"\*\"",
    ):
        read_label_map(path).targets("bowl", source="a.json", where="shape 1")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("cup: [pinch, grab]\n", r"m.yaml: cup: 'grab' is not a grasp type"),
        ("cup: pinch\n", r"m.yaml: cup: must be a list of grasp types"),
        ("cup: [1]\n", r"m.yaml: cup: must be a list of grasp types"),
        ("cup: [pinch, pinch]\n", r"m.yaml: cup: lists a grasp type more than once"),
        ("1: [pinch]\n", r"m.yaml: key 1 must be a string"),
        ("- cup\n", r"m.yaml: a label map must be a YAML mapping"),
        ("a: &x [pinch]\nb: *x\n", r"m.yaml: YAML aliases"),
        ("cup: [pinch\n", r"m.yaml: invalid YAML"),
    ],
)
def test_bad_maps_name_file_and_key(tmp_path, text, message):
    path = tmp_path / "m.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ConfigError, match=message):
        read_label_map(path)


def test_missing_and_non_utf8_map_files(tmp_path):
    with pytest.raises(ConfigError, match=r"nope\.yaml"):
        read_label_map(tmp_path / "nope.yaml")
    (tmp_path / "bin.yaml").write_bytes(b"cup: [pinch]\xff\n")
    with pytest.raises(ConfigError, match=r"bin\.yaml: not UTF-8"):
        read_label_map(tmp_path / "bin.yaml")


def test_starting_map_lists_every_label_and_reads_back(tmp_path):
    counts = {"shelf": 3, "pinch": 2, 'odd "label": yes': 1, "*": 1}
    files = {"shelf": 2, "pinch": 1, 'odd "label": yes': 1, "*": 1}
    text = starting_map(counts, files, source="src")
    assert "# 3 shapes in 2 files" in text
    path = tmp_path / "start.yaml"
    write_starting_map(path, counts, files, source="src")
    assert path.read_text(encoding="utf-8") == text
    assert [p.name for p in tmp_path.iterdir()] == ["start.yaml"]  # no temporary file left
    m = read_label_map(path)
    assert m.resolve("pinch") == ("pinch",)
    assert m.resolve("shelf") == () and m.resolve('odd "label": yes') == ()
    assert m.default == ()  # a label named "*" became the default entry, and says so
    assert yaml.safe_load(text)["shelf"] == []


def test_record_in_dataset_yaml_keeps_file_sha256_and_entries_once(tmp_path):
    path = tmp_path / "map.yaml"
    path.write_text(ISSUE_MAP, encoding="utf-8")
    m = read_label_map(path)
    root = create_dataset(tmp_path / "ds")
    record_label_map(root, m, source="labelme import of x")
    record_label_map(root, m, source="labelme import of x")
    (entry,) = read_info(root).extra["label_maps"]
    assert entry["sha256"] == m.sha256 and entry["file"] == str(path)
    assert entry["map"] == {
        "kong_air_dog_squeakair_tennis_ball": ["power", "precision"],
        "mead_index_cards": ["pinch"],
        "shelf": [],
        "*": [],
    }


def test_label_table_says_where_each_label_goes():
    m = parse_label_map({"shelf": [], "cup": ["pinch", "tripod"], "*": []}, source="m")
    lines = label_table({"cup": 2, "shelf": 1, "bowl": 4, "power": 1}, m)
    assert lines[0].split() == ["label", "shapes", "grasp", "types"]
    rows = {line.split()[0]: line for line in lines[1:]}
    assert rows['"cup"'].endswith("pinch, tripod")
    assert rows['"shelf"'].endswith("ignored")
    assert rows['"bowl"'].endswith("ignored  (via '*')")
    assert rows['"power"'].endswith("power")
    no_map = label_table({"cup": 1, "power": 1}, None)
    assert no_map[1].endswith("(needs --map)") and no_map[2].endswith("(itself)")
