"""Tests for gtd.convert: importing labelme folders and re-deriving mask PNGs."""

import base64
import json
import os

import cv2
import numpy as np
import pytest

from gtd.convert import import_labelme, rebuild_masks
from gtd.dataset import list_ids, read_info, read_masks, read_sample, validate_dataset
from gtd.io import DatasetError
from gtd.label_map import read_label_map
from gtd.taxonomy import class_index


def _image(h=10, w=12, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _labelme(image_path, *, h=10, w=12, label="pinch", image_data=None, **top):
    doc = {
        "version": "5.4.1",
        "flags": {},
        "shapes": [
            {
                "label": label,
                "points": [[1, 1], [8, 1], [8, 6], [1, 6]],
                "group_id": None,
                "description": "",
                "shape_type": "polygon",
                "flags": {},
                "mask": None,
            },
            {
                "label": "large_wrap",
                "points": [[5, 4], [11, 9]],
                "group_id": None,
                "description": "",
                "shape_type": "rectangle",
                "flags": {},
                "mask": None,
            },
        ],
        "imagePath": image_path,
        "imageData": image_data,
        "imageHeight": h,
        "imageWidth": w,
    }
    doc.update(top)
    return doc


def _write_json(path, obj):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(obj), encoding="utf-8")


def _png_bytes(image):
    ok, buf = cv2.imencode(".png", image[..., ::-1])
    assert ok
    return buf.tobytes()


@pytest.fixture
def labelme_folder(tmp_path):
    src = tmp_path / "labelme"
    src.mkdir()
    # a PNG beside its JSON
    (src / "a.png").write_bytes(_png_bytes(_image(seed=1)))
    _write_json(src / "a.json", _labelme("a.png", team="x"))
    # a JPEG in a sibling folder named with Windows separators
    (src / "pics").mkdir()
    _, buf = cv2.imencode(".jpg", _image(seed=2))
    (src / "pics" / "b.jpg").write_bytes(buf.tobytes())
    _write_json(src / "ann" / "b.json", _labelme("..\\pics\\b.jpg"))
    # the image only inside the JSON
    _write_json(
        src / "c.json",
        _labelme("", image_data=base64.b64encode(_png_bytes(_image(seed=3))).decode()),
    )
    # imagePath pointing nowhere, but an image with the JSON's stem beside it
    (src / "d.png").write_bytes(_png_bytes(_image(seed=4)))
    _write_json(src / "d.json", _labelme("C:\\Users\\ana\\Desktop\\d.png"))
    # bad files: a label that is not a grasp type, JSON that is not JSON, a size that disagrees,
    # no image at all, and an ID that is already taken
    (src / "e.png").write_bytes(_png_bytes(_image(seed=5)))
    _write_json(src / "e.json", _labelme("e.png", label="cup"))
    (src / "f.json").write_text("{oops", encoding="utf-8")
    (src / "g.png").write_bytes(_png_bytes(_image(8, 8)))
    _write_json(src / "g.json", _labelme("g.png"))
    _write_json(src / "h.json", _labelme("missing.png"))
    _write_json(src / "sub" / "a.json", _labelme("../a.png"))
    return src


def test_import_reports_bad_files_and_imports_the_rest(labelme_folder, tmp_path):
    src = labelme_folder
    before = {p: p.read_bytes() for p in src.rglob("*") if p.is_file()}
    result = import_labelme(src, tmp_path / "ds")
    n, problems = result.imported, result.problems
    root = tmp_path / "ds"
    assert n == 4
    assert list_ids(root) == ["a", "b", "c", "d"]
    reasons = {os.path.relpath(p.path, src): p.reason for p in problems}
    assert set(reasons) == {"e.json", "f.json", "g.json", "h.json", os.path.join("sub", "a.json")}
    assert "label 'cup' is not a grasp type" in reasons["e.json"]
    assert reasons["f.json"].startswith("invalid JSON at line 1")
    assert reasons["g.json"] == "imageHeight/imageWidth 10x12 differ from the image's 8x8"
    assert "not found and no imageData embedded" in reasons["h.json"]
    assert "also used by" in reasons[os.path.join("sub", "a.json")]
    assert validate_dataset(root) == []
    # the source folder is left as it was
    assert {p: p.read_bytes() for p in src.rglob("*") if p.is_file()} == before


def test_imported_samples(labelme_folder, tmp_path):
    import_labelme(labelme_folder, tmp_path / "ds")
    root = tmp_path / "ds"
    # images: PNG and JPEG kept byte for byte; imageData decoded and written as PNG
    assert (root / "images" / "a.png").read_bytes() == (labelme_folder / "a.png").read_bytes()
    assert (root / "images" / "b.jpg").read_bytes() == (
        labelme_folder / "pics" / "b.jpg"
    ).read_bytes()
    np.testing.assert_array_equal(read_sample(root, "c").image, _image(seed=3))
    np.testing.assert_array_equal(read_sample(root, "d").image, _image(seed=4))
    # labels: imagePath points at images/, imageData is dropped, unknown keys survive
    a = json.loads((root / "labels" / "a.json").read_text())
    assert a["imagePath"] == "../images/a.png" and a["imageData"] is None and a["team"] == "x"
    c = json.loads((root / "labels" / "c.json").read_text())
    assert c["imagePath"] == "../images/c.png" and c["imageData"] is None
    assert json.loads((root / "labels" / "b.json").read_text())["imagePath"] == "../images/b.jpg"
    # masks: both shapes, overlap kept
    s = read_sample(root, "b")
    pi, lw = class_index("pinch"), class_index("large_wrap")
    assert s.masks[pi].sum() == 8 * 6 and s.masks[lw].sum() == 7 * 6
    assert (s.masks[pi] & s.masks[lw]).sum() == 4 * 3  # cols 5..8, rows 4..6


def test_import_into_an_existing_dataset_keeps_its_yaml(labelme_folder, tmp_path):
    root = tmp_path / "ds"
    import_labelme(labelme_folder, root)
    yaml_before = (root / "dataset.yaml").read_text()
    assert "labelme import of" in yaml_before
    import_labelme(labelme_folder, root)
    assert (root / "dataset.yaml").read_text() == yaml_before


def test_import_from_a_missing_folder(tmp_path):
    with pytest.raises(DatasetError, match="nowhere: source folder not found"):
        import_labelme(tmp_path / "nowhere", tmp_path / "ds")
    (tmp_path / "empty").mkdir()  # a wrong folder: refused, and no empty dataset is made
    with pytest.raises(DatasetError, match=r"empty: no labelme \.json files in this folder"):
        import_labelme(tmp_path / "empty", tmp_path / "ds")
    assert not (tmp_path / "ds").exists()


def test_import_of_a_datasets_own_labels_is_refused(labelme_folder, tmp_path):
    root = tmp_path / "ds"
    import_labelme(labelme_folder, root)
    before = sorted(p.name for p in (root / "labels").iterdir())
    with pytest.raises(DatasetError, match=r"outside .*ds \(its own labels are not imported again"):
        import_labelme(root / "labels", root)
    assert sorted(p.name for p in (root / "labels").iterdir()) == before


def test_rebuild_masks(labelme_folder, tmp_path):
    root = tmp_path / "ds"
    import_labelme(labelme_folder, root)
    original = {i: read_masks(root, i)[0] for i in list_ids(root)}
    for p in (root / "masks").iterdir():
        p.unlink()
    (root / "labels" / "d.json").write_text("[]")
    n, problems = rebuild_masks(root)
    assert n == 3
    assert [(os.path.basename(p.path), p.reason) for p in problems] == [
        ("d.json", "top level must be a JSON object")
    ]
    for i in ("a", "b", "c"):
        np.testing.assert_array_equal(read_masks(root, i)[0], original[i])
    assert not (root / "masks" / "d.png").exists()


def _map_file(tmp_path, text):
    path = tmp_path / "map.yaml"
    path.write_text(text, encoding="utf-8")
    return read_label_map(path)


def test_import_with_a_label_map(tmp_path):
    src = tmp_path / "lm"
    (src).mkdir()
    (src / "a.png").write_bytes(_png_bytes(_image(seed=1)))
    doc = _labelme("a.png", label="mug_handle")
    doc["shapes"][1]["label"] = "table"
    doc["shapes"].append(dict(doc["shapes"][0], label="power"))
    _write_json(src / "a.json", doc)
    (src / "b.png").write_bytes(_png_bytes(_image(seed=2)))
    _write_json(src / "b.json", _labelme("b.png", label="bowl"))
    m = _map_file(tmp_path, "mug_handle: [small_wrap, pinch]\ntable: []\n")
    result = import_labelme(src, tmp_path / "ds", label_map=m)
    root = tmp_path / "ds"
    assert result.imported == 1 and list_ids(root) == ["a"]
    # the file with a label the map does not hold (and no "*") is skipped, naming it and the map
    (problem,) = result.problems
    assert problem.path.endswith("b.json")
    assert "shape 0: label 'bowl' is not in the label map" in problem.reason
    # the report: shapes per source label of the imported files
    assert result.labels == {"mug_handle": 1, "table": 1, "power": 1}
    s = read_sample(root, "a")
    sw, pi, pw, lw = (class_index(n) for n in ("small_wrap", "pinch", "power", "large_wrap"))
    np.testing.assert_array_equal(s.masks[sw], s.masks[pi])  # one shape, both types
    np.testing.assert_array_equal(s.masks[sw], s.masks[pw])  # the power shape has the same points
    assert s.masks[sw].sum() == 8 * 6 and not s.masks[lw].any()  # the table is ignored
    labels = json.loads((root / "labels" / "a.json").read_text())
    assert [(x["label"], x.get("source_label")) for x in labels["shapes"]] == [
        ("small_wrap", "mug_handle"),
        ("pinch", "mug_handle"),
        ("power", None),
    ]
    (entry,) = read_info(root).extra["label_maps"]
    assert entry["sha256"] == m.sha256 and entry["map"] == {
        "mug_handle": ["small_wrap", "pinch"],
        "table": [],
    }
    assert validate_dataset(root) == []


def test_image_data_is_read_before_image_path(tmp_path):
    src = tmp_path / "lm"
    src.mkdir()
    (src / "other.png").write_bytes(_png_bytes(_image(seed=7)))
    embedded = base64.b64encode(_png_bytes(_image(seed=8))).decode()
    # as labelme's tutorial: imagePath names something else (here another image)
    _write_json(src / "a.json", _labelme("other.png", image_data=embedded))
    _write_json(src / "b.json", _labelme("b.json", image_data=embedded))
    result = import_labelme(src, tmp_path / "ds")
    assert result.imported == 2 and result.problems == []
    for i in ("a", "b"):
        np.testing.assert_array_equal(read_sample(tmp_path / "ds", i).image, _image(seed=8))


@pytest.mark.parametrize(
    ("stem", "reason"),
    [
        (" lead", "leading or trailing whitespace"),
        ("trail ", "leading or trailing whitespace"),
        ("two\nlines", "line break"),
        ("bell\x07", "control character U+0007"),
        ("back\\slash", "path separator"),
    ],
)
def test_stems_the_split_files_cannot_hold_are_refused_at_import(tmp_path, stem, reason):
    src = tmp_path / "lm"
    src.mkdir()
    (src / "ok.png").write_bytes(_png_bytes(_image()))
    _write_json(src / "ok.json", _labelme("ok.png"))
    _write_json(src / f"{stem}.json", _labelme("ok.png"))
    result = import_labelme(src, tmp_path / "ds")
    assert result.imported == 1 and list_ids(tmp_path / "ds") == ["ok"]
    (problem,) = result.problems
    assert problem.path == str(src / f"{stem}.json")
    assert f"ID {stem!r}" in problem.reason and reason in problem.reason
    # and the validator applies the same rule to a dataset that holds such an image
    (tmp_path / "ds" / "images" / f"{stem}.png").write_bytes(_png_bytes(_image()))
    found = [p for p in validate_dataset(tmp_path / "ds") if reason in p.reason]
    assert [p.path for p in found] == [str(tmp_path / "ds" / "images" / f"{stem}.png")]
