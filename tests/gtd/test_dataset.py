"""Tests for gtd.dataset: the gtd-v1 layout, samples, depth, splits and validation."""

import json
import os

import cv2
import numpy as np
import pytest
import yaml

from gtd.dataset import (
    DatasetInfo,
    create_dataset,
    encode_depth,
    image_file,
    list_ids,
    random_split,
    read_depth,
    read_info,
    read_masks,
    read_sample,
    read_split,
    validate_dataset,
    write_info,
    write_sample,
    write_splits,
)
from gtd.io import DatasetError, write_png
from gtd.labelme import doc_from_polygons, read_labelme, write_labelme
from gtd.masks import pack_masks
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, class_index


def _rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def _image(h=6, w=8, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _doc(h=6, w=8):
    return doc_from_polygons(
        [("large_wrap", _rect(0, 0, 4, 3)), ("pinch", _rect(3, 2, 6, 5))],
        image_path="whatever.png",
        height=h,
        width=w,
    )


# --- dataset.yaml ---------------------------------------------------------------------------


def test_create_dataset_layout_and_yaml(tmp_path):
    root = create_dataset(
        tmp_path / "ds",
        DatasetInfo(name="ds", image_size=[8, 6], objects=["mug"], intrinsics={"fx": 500.0}),
    )
    assert sorted(p.name for p in root.iterdir()) == [
        "dataset.yaml",
        "depth",
        "images",
        "labels",
        "masks",
        "splits",
    ]
    raw = yaml.safe_load((root / "dataset.yaml").read_text())
    assert raw["version"] == "gtd-v1"
    assert raw["classes"] == list(GRASP_TYPES)
    assert raw["mask_encoding"] == "bitpacked-uint8-v1"
    assert raw["depth_scale"] == 0.001
    assert raw["image_size"] == [8, 6]
    assert "extra" not in raw
    info = read_info(root)
    assert info.objects == ["mug"] and info.intrinsics == {"fx": 500.0}


def test_create_dataset_keeps_an_existing_yaml(tmp_path):
    create_dataset(tmp_path, DatasetInfo(name="first"))
    create_dataset(tmp_path)
    assert read_info(tmp_path).name == "first"


def test_unknown_yaml_keys_are_preserved(tmp_path):
    create_dataset(tmp_path)
    raw = yaml.safe_load((tmp_path / "dataset.yaml").read_text())
    raw["annotators"] = ["ana", "bo"]
    (tmp_path / "dataset.yaml").write_text(yaml.safe_dump(raw))
    info = read_info(tmp_path)
    assert info.extra == {"annotators": ["ana", "bo"]}
    write_info(tmp_path, info)
    assert yaml.safe_load((tmp_path / "dataset.yaml").read_text())["annotators"] == ["ana", "bo"]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"version": "gtd-v0"}, "version 'gtd-v0' is not 'gtd-v1'"),
        ({"classes": ["pinch", "power"]}, "classes .* differ from the grasp types"),
        ({"classes": list(reversed(GRASP_TYPES))}, "classes .* differ from the grasp types"),
        ({"mask_encoding": "png-palette"}, "mask_encoding 'png-palette' is not"),
        ({"depth_scale": 0}, "depth_scale: must be a positive finite number"),
        ({"depth_scale": "mm"}, "depth_scale: must be a positive finite number"),
        ({"depth_scale": float("nan")}, "depth_scale: must be a positive finite number"),
        ({"depth_scale": float("inf")}, "depth_scale: must be a positive finite number"),
        ({"depth_scale": True}, "depth_scale: must be a positive finite number"),
        ({"classes": 5}, "classes: must be a list of strings, got 5"),
        ({"image_size": 5}, r"image_size: must be \[width, height\]"),
        ({"image_size": [640, True]}, r"image_size: must be \[width, height\]"),
        ({"objects": "mug"}, "objects: must be a list of strings"),
        ({"name": ["a"]}, "name: must be a string"),
        ({"version": 1}, "version: must be a string"),
        ({"intrinsics": {"fx": "big"}}, "intrinsics: must map names"),
    ],
)
def test_read_info_errors_name_the_file(tmp_path, change, message):
    create_dataset(tmp_path)
    raw = yaml.safe_load((tmp_path / "dataset.yaml").read_text())
    raw.update(change)
    (tmp_path / "dataset.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(DatasetError, match=f"dataset.yaml: {message}"):
        read_info(tmp_path)


def test_read_info_refuses_non_utf8_aliases_and_non_string_keys(tmp_path):
    create_dataset(tmp_path)
    path = tmp_path / "dataset.yaml"
    path.write_bytes(b"name: caf\xe9\n")
    with pytest.raises(DatasetError, match=r"dataset.yaml: not UTF-8"):
        read_info(tmp_path)
    path.write_text("a: &x [1, 2]\nb: *x\n")
    with pytest.raises(DatasetError, match=r"dataset.yaml: YAML aliases"):
        read_info(tmp_path)
    path.write_text("1: 2\n")
    with pytest.raises(DatasetError, match=r"dataset.yaml: keys must be strings"):
        read_info(tmp_path)
    path.write_text("[" * 5000)
    with pytest.raises(DatasetError, match=r"dataset.yaml: invalid YAML"):
        read_info(tmp_path)


def test_read_info_missing_and_broken(tmp_path):
    with pytest.raises(DatasetError, match=r"dataset.yaml: not found; is this a gtd-v1"):
        read_info(tmp_path)
    (tmp_path / "dataset.yaml").write_text("name: [unclosed\n")
    with pytest.raises(DatasetError, match=r"dataset.yaml: invalid YAML"):
        read_info(tmp_path)
    (tmp_path / "dataset.yaml").write_text("- a\n- b\n")
    with pytest.raises(DatasetError, match=r"dataset.yaml: must be a YAML mapping"):
        read_info(tmp_path)


# --- samples --------------------------------------------------------------------------------


def test_encode_depth_metres_to_units():
    depth = np.array([[0.8123, 0.0, np.nan, -1.0], [65.535, 65.6, np.inf, 0.0004]], np.float32)
    units = encode_depth(depth, depth_scale=0.001)
    assert units.dtype == np.uint16
    # 0, NaN, negative, infinite and out-of-range values are 0 (unknown); 0.4 mm rounds to 0
    assert units.tolist() == [[812, 0, 0, 0], [65535, 0, 0, 0]]
    assert encode_depth(np.array([[0.25]]), depth_scale=0.0001).tolist() == [[2500]]


def test_write_read_sample_with_depth_round_trip(tmp_path):
    create_dataset(tmp_path)
    image = _image()
    depth = np.full((6, 8), 0.8, np.float32)
    depth[0, 0] = 0.0  # unknown
    depth[0, 1] = np.nan  # unknown too
    depth[1, 1] = 1.2345
    doc = _doc()
    inputs = (image.copy(), depth.copy())
    write_sample(tmp_path, "s1", image=image, depth=depth, labels=doc)
    np.testing.assert_array_equal(image, inputs[0])
    np.testing.assert_array_equal(depth, inputs[1])
    assert doc.image_path == "whatever.png"  # the caller's document is not modified

    raw_depth = cv2.imread(str(tmp_path / "depth" / "s1.png"), cv2.IMREAD_UNCHANGED)
    assert raw_depth.dtype == np.uint16
    assert raw_depth[0, 0] == 0 and raw_depth[0, 1] == 0 and raw_depth[1, 1] == 1234
    assert raw_depth[2, 2] == 800

    s = read_sample(tmp_path, "s1")
    assert s.id == "s1"
    np.testing.assert_array_equal(s.image, image)
    assert s.depth.dtype == np.float32
    assert s.depth[0, 0] == 0.0 and s.depth[0, 1] == 0.0
    np.testing.assert_allclose(s.depth[1, 1], 1.234, atol=1e-6)
    np.testing.assert_allclose(s.depth[2, 2], 0.8, atol=1e-6)
    assert s.masks.shape == (NUM_CLASSES, 6, 8) and s.masks.dtype == bool
    assert s.ignore.shape == (6, 8) and not s.ignore.any()
    lw, pi = class_index("large_wrap"), class_index("pinch")
    assert s.masks[lw].sum() == 5 * 4 and s.masks[pi].sum() == 4 * 4
    assert (s.masks[lw] & s.masks[pi]).sum() == 2 * 2  # the overlap survives on disk
    assert s.labels.image_path == "../images/s1.png"
    label_json = json.loads((tmp_path / "labels" / "s1.json").read_text())
    assert label_json["imagePath"] == "../images/s1.png"
    assert (
        read_labelme(tmp_path / "labels" / "s1.json")
        .image_file(tmp_path / "labels" / "s1.json")
        .resolve()
        == (tmp_path / "images" / "s1.png").resolve()
    )


def test_written_labels_point_at_the_image_and_embed_nothing(tmp_path):
    create_dataset(tmp_path)
    doc = _doc()
    doc.image_data = "aGVsbG8="
    write_sample(tmp_path, "e", image=_image(), labels=doc)
    written = json.loads((tmp_path / "labels" / "e.json").read_text())
    assert written["imageData"] is None and written["imagePath"] == "../images/e.png"
    assert doc.image_data == "aGVsbG8="


def test_depth_scale_from_dataset_yaml(tmp_path):
    create_dataset(tmp_path, DatasetInfo(depth_scale=0.0001))
    depth = np.full((2, 3), 0.5, np.float32)
    write_sample(tmp_path, "a", image=_image(2, 3), depth=depth, depth_scale=0.0001)
    raw = cv2.imread(str(tmp_path / "depth" / "a.png"), cv2.IMREAD_UNCHANGED)
    assert (raw == 5000).all()
    np.testing.assert_allclose(read_sample(tmp_path, "a").depth, 0.5, atol=1e-6)


def test_image_is_written_last(tmp_path, monkeypatch):
    create_dataset(tmp_path)
    written = []
    real_replace = os.replace

    def recording_replace(src, dst):
        written.append(os.path.relpath(dst, tmp_path))
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", recording_replace)
    masks = np.zeros((NUM_CLASSES, 6, 8), bool)
    write_sample(
        tmp_path, "s", image=_image(), depth=np.ones((6, 8), np.float32), labels=_doc(), masks=masks
    )
    assert written[-1] == os.path.join("images", "s.png")
    assert sorted(written[:-1]) == [
        os.path.join("depth", "s.png"),
        os.path.join("labels", "s.json"),
        os.path.join("masks", "s.png"),
    ]


def test_failed_sample_write_leaves_no_image(tmp_path):
    create_dataset(tmp_path)
    with pytest.raises(ValueError, match="masks must be"):
        write_sample(tmp_path, "s", image=_image(), masks=np.zeros((NUM_CLASSES, 3, 3), bool))
    with pytest.raises(ValueError, match="depth must be"):
        write_sample(tmp_path, "t", image=_image(), depth=np.zeros((3, 3), np.float32))
    with pytest.raises(ValueError, match="masks must be"):  # labels of another size
        write_sample(tmp_path, "u", image=_image(), depth=np.ones((6, 8)), labels=_doc(h=5))
    assert list_ids(tmp_path) == []
    assert [p.name for p in tmp_path.rglob("*") if p.is_file()] == ["dataset.yaml"]


def test_explicit_masks_and_ignore(tmp_path):
    create_dataset(tmp_path)
    masks = np.zeros((NUM_CLASSES, 6, 8), bool)
    masks[2, 1:3, 1:3] = True
    ignore = np.zeros((6, 8), bool)
    ignore[5] = True
    write_sample(tmp_path, "m", image=_image(), masks=masks, ignore=ignore)
    packed = cv2.imread(str(tmp_path / "masks" / "m.png"), cv2.IMREAD_UNCHANGED)
    assert packed[1, 1] == 4 and packed[5, 0] == 128 and packed[0, 0] == 0
    s = read_sample(tmp_path, "m")
    np.testing.assert_array_equal(s.masks, masks)
    np.testing.assert_array_equal(s.ignore, ignore)
    assert s.labels is None and s.depth is None


def test_masks_come_from_labels_when_no_png(tmp_path):
    create_dataset(tmp_path)
    write_sample(tmp_path, "s", image=_image(), labels=_doc())
    from_png = read_masks(tmp_path, "s")
    (tmp_path / "masks" / "s.png").unlink()
    from_labels = read_masks(tmp_path, "s")
    np.testing.assert_array_equal(from_png[0], from_labels[0])
    write_sample(tmp_path, "bare", image=_image())
    assert read_masks(tmp_path, "bare") is None
    assert read_sample(tmp_path, "bare").masks is None


def test_jpeg_kept_byte_for_byte(tmp_path):
    create_dataset(tmp_path)
    image = _image(16, 16)
    ok, buf = cv2.imencode(".jpg", image[..., ::-1])
    assert ok
    src = tmp_path / "photo.JPEG"
    src.write_bytes(buf.tobytes())
    decoded = cv2.imread(str(src))[..., ::-1]
    write_sample(tmp_path, "p", image=decoded, image_source=src)
    assert (tmp_path / "images" / "p.jpg").read_bytes() == src.read_bytes()
    assert image_file(tmp_path, "p") == tmp_path / "images" / "p.jpg"
    with pytest.raises(ValueError, match="must be PNG or JPEG"):
        write_sample(tmp_path, "q", image=decoded, image_source=tmp_path / "x.bmp")


def test_read_sample_errors_name_the_file(tmp_path):
    create_dataset(tmp_path)
    with pytest.raises(DatasetError, match=r"images/nope.png: image not found"):
        read_sample(tmp_path, "nope")
    write_sample(tmp_path, "a", image=_image())
    write_png(tmp_path / "masks" / "a.png", np.zeros((3, 3), np.uint8))
    with pytest.raises(DatasetError, match=r"masks/a.png: size \(3, 3\) differs"):
        read_sample(tmp_path, "a")
    write_png(tmp_path / "masks" / "a.png", np.zeros((6, 8), np.uint16))
    with pytest.raises(DatasetError, match=r"masks/a.png: mask PNG must be single-channel 8-bit"):
        read_sample(tmp_path, "a")
    (tmp_path / "masks" / "a.png").unlink()
    write_png(tmp_path / "depth" / "a.png", np.zeros((6, 8), np.uint8))
    with pytest.raises(DatasetError, match=r"depth/a.png: depth PNG must be single-channel 16-bit"):
        read_sample(tmp_path, "a")
    write_png(tmp_path / "depth" / "a.png", np.zeros((2, 8), np.uint16))
    with pytest.raises(DatasetError, match=r"depth/a.png: size \(2, 8\) differs"):
        read_sample(tmp_path, "a")
    assert read_depth(tmp_path, "missing", depth_scale=0.001) is None


def test_label_size_mismatch_names_the_label_file(tmp_path):
    create_dataset(tmp_path)
    with pytest.raises(ValueError, match=r"masks must be \(6, 6, 8\), got \(6, 5, 8\)"):
        write_sample(tmp_path, "a", image=_image(), labels=_doc(h=5, w=8))  # image is 6 x 8
    write_sample(tmp_path, "a", image=_image())
    write_labelme(tmp_path / "labels" / "a.json", _doc(h=5, w=8))
    with pytest.raises(DatasetError, match=r"labels/a.json: size \(5, 8\) differs"):
        read_sample(tmp_path, "a")


def test_list_ids_sorted_images_only(tmp_path):
    create_dataset(tmp_path)
    for sample_id in ("b", "a", "c"):
        write_sample(tmp_path, sample_id, image=_image(2, 2))
    (tmp_path / "images" / "notes.txt").write_text("x")
    (tmp_path / "images" / ".hidden.png").write_bytes(b"")
    assert list_ids(tmp_path) == ["a", "b", "c"]
    with pytest.raises(DatasetError, match="images: folder not found"):
        list_ids(tmp_path / "elsewhere")


def test_upper_case_extension_is_found(tmp_path):
    create_dataset(tmp_path)
    write_sample(tmp_path, "a", image=_image())
    (tmp_path / "images" / "a.png").rename(tmp_path / "images" / "B.PNG")
    assert list_ids(tmp_path) == ["B"]
    assert image_file(tmp_path, "B") == tmp_path / "images" / "B.PNG"
    assert validate_dataset(tmp_path) == []


# --- splits ---------------------------------------------------------------------------------


def test_seeded_split_is_80_10_10_disjoint_and_deterministic():
    ids = [f"img{i:04d}" for i in range(200)]
    split = random_split(ids, seed=0)
    assert [len(split[k]) for k in ("train", "val", "test")] == [160, 20, 20]
    assert set(split["train"]) | set(split["val"]) | set(split["test"]) == set(ids)
    for a, b in (("train", "val"), ("train", "test"), ("val", "test")):
        assert not set(split[a]) & set(split[b])
    assert all(split[k] == sorted(split[k]) for k in split)
    assert random_split(list(reversed(ids)), seed=0) == split  # input order does not matter
    assert random_split(ids, seed=1) != split
    assert random_split(ids, seed=1) == random_split(ids, seed=1)
    before = list(ids)
    random_split(ids, seed=3)
    assert ids == before


def test_adding_val_keeps_the_test_split():
    """Re-splitting a train/test dataset (made before val existed) moves images from train to val
    and leaves test as it was, given the same seed and test fraction."""
    ids = [f"img{i:04d}" for i in range(50)]
    old = random_split(ids, val_fraction=0.0, seed=4)
    assert old["val"] == [] and len(old["test"]) == 5
    new = random_split(ids, seed=4)
    assert new["test"] == old["test"]
    assert set(new["val"]) <= set(old["train"]) and len(new["val"]) == 5
    assert set(new["train"]) == set(old["train"]) - set(new["val"])


def test_split_edge_cases():
    assert random_split(["a", "b", "c"], test_fraction=0.0, val_fraction=0.0) == {
        "train": ["a", "b", "c"],
        "val": [],
        "test": [],
    }
    small = random_split(["a", "b", "c"])  # both round to 0: one image each anyway
    assert [len(small[k]) for k in ("train", "val", "test")] == [1, 1, 1]
    two = random_split(["a", "b"])  # train keeps one: no room for val
    assert [len(two[k]) for k in ("train", "val", "test")] == [1, 0, 1]
    assert random_split(["a"]) == {"train": ["a"], "val": [], "test": []}
    for bad in (1.0, -0.1):
        with pytest.raises(ValueError, match="test_fraction must be in"):
            random_split(["a", "b"], test_fraction=bad)
        with pytest.raises(ValueError, match="val_fraction must be in"):
            random_split(["a", "b"], val_fraction=bad)
    with pytest.raises(ValueError, match="must leave images for train"):
        random_split(["a", "b"], test_fraction=0.5, val_fraction=0.5)


def test_write_and_read_splits(tmp_path):
    create_dataset(tmp_path)
    for sample_id in ("a", "b", "c"):
        write_sample(tmp_path, sample_id, image=_image(2, 2))
    write_splits(tmp_path, {"train": ["a", "b"], "test": ["c"]})
    assert (tmp_path / "splits" / "train.txt").read_text() == "a\nb\n"
    assert read_split(tmp_path, "train") == ["a", "b"]
    assert read_split(tmp_path, "test") == ["c"]
    # a dataset split before val existed: the message says how to add it
    with pytest.raises(
        DatasetError,
        match=r"splits/val.txt: split 'val' not found: this dataset has only train/test .* "
        r"add it with `gtd-data split .*--val-fraction",
    ):
        read_split(tmp_path, "val")
    with pytest.raises(DatasetError, match=r"splits/extra.txt: split 'extra' not found; run"):
        read_split(tmp_path, "extra")
    write_splits(tmp_path, {"val": ["a", "zz"]})
    with pytest.raises(DatasetError, match=r"splits/val.txt: 1 IDs have no image, e.g. 'zz'"):
        read_split(tmp_path, "val")


# --- validation -----------------------------------------------------------------------------


def _good_dataset(root):
    create_dataset(root, DatasetInfo(image_size=[8, 6]))
    for i in range(4):
        write_sample(root, f"s{i}", image=_image(seed=i), depth=np.ones((6, 8)), labels=_doc())
    write_splits(root, random_split(list_ids(root), test_fraction=0.25, seed=0))
    return root


def test_valid_dataset_has_no_problems(tmp_path):
    assert validate_dataset(_good_dataset(tmp_path)) == []


def test_validate_lists_every_problem_at_once(tmp_path):
    root = _good_dataset(tmp_path)
    # orphan label: no image with this ID
    (root / "labels" / "ghost.json").write_text((root / "labels" / "s0.json").read_text())
    # bit 6 set in a mask
    packed = cv2.imread(str(root / "masks" / "s1.png"), cv2.IMREAD_UNCHANGED)
    packed[0, 0] |= 0x40
    write_png(root / "masks" / "s1.png", packed)
    # label size that disagrees with the image
    doc = json.loads((root / "labels" / "s2.json").read_text())
    doc["imageWidth"] = 9
    (root / "labels" / "s2.json").write_text(json.dumps(doc))
    # a split naming a missing ID, and an ID in both train and test
    train = read_split(root, "train")
    test = read_split(root, "test")
    val = read_split(root, "val")
    write_splits(
        root, {"train": [*train, test[0]], "val": [*val, train[0]], "test": [*test, "lost"]}
    )
    # and a few more kinds
    (root / "labels" / "s3.json").write_text("{not json")
    write_png(root / "depth" / "s0.png", np.zeros((6, 8), np.uint8))
    (root / "masks" / "readme.txt").write_text("x")

    problems = validate_dataset(root)
    found = {(os.path.relpath(p.path, root), p.reason.split(";")[0]) for p in problems}
    expected = {
        (os.path.join("labels", "ghost.json"), "no image with this ID"),
        (os.path.join("masks", "s1.png"), "bit 6 is set"),
        (
            os.path.join("labels", "s2.json"),
            "imageHeight/imageWidth 6x9 differ from the image's 6x8",
        ),
        (os.path.join("splits", "test.txt"), "ID 'lost' has no image"),
        # reported against the second of the two files read (test.txt sorts before train.txt)
        (os.path.join("splits", "train.txt"), f"ID {test[0]!r} is in both train and test"),
        (os.path.join("splits", "val.txt"), f"ID {train[0]!r} is in both train and val"),
        (os.path.join("masks", "readme.txt"), "unexpected file in masks/ (expected *.png)"),
        (os.path.join("depth", "s0.png"), "must be single-channel uint16, got (6, 8) uint8"),
    }
    assert expected <= found
    json_problem = [p for p in problems if p.path.endswith("s3.json")]
    assert len(json_problem) == 1 and json_problem[0].reason.startswith("invalid JSON at line 1")
    assert len(problems) == len(expected) + 1
    assert all(str(p).startswith(p.path + ": ") for p in problems)


def test_validate_size_problems(tmp_path):
    root = _good_dataset(tmp_path)
    write_png(root / "masks" / "s0.png", np.zeros((6, 5), np.uint8))
    write_png(root / "depth" / "s1.png", np.zeros((4, 8), np.uint16))
    write_sample(root, "wide", image=_image(6, 9))
    (root / "images" / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\n truncated")
    shapes = json.loads((root / "labels" / "s2.json").read_text())
    shapes["shapes"][0]["points"][0] = [-5, 2]
    (root / "labels" / "s2.json").write_text(json.dumps(shapes))
    reasons = {(os.path.basename(p.path), p.reason) for p in validate_dataset(root)}
    assert reasons == {
        ("s0.png", "size 5x6 differs from the image's 8x6"),
        ("s1.png", "size 8x4 differs from the image's 8x6"),
        ("wide.png", "size 9x6 differs from dataset.yaml image_size [8, 6]"),
        ("broken.png", "not a readable image"),
        ("s2.json", "shape 0 (large_wrap) has points outside the 8x6 image"),
    }


def test_validate_without_yaml_or_images(tmp_path):
    problems = validate_dataset(tmp_path)
    assert len(problems) == 1 and problems[0].path.endswith("dataset.yaml")
    create_dataset(tmp_path)
    problems = validate_dataset(tmp_path)
    assert [(os.path.basename(p.path), p.reason) for p in problems] == [("images", "no images")]


def test_validate_two_images_with_one_id(tmp_path):
    root = _good_dataset(tmp_path)
    _, buf = cv2.imencode(".jpg", _image())
    (root / "images" / "s0.jpg").write_bytes(buf.tobytes())
    problems = validate_dataset(root)
    assert [p.reason for p in problems] == ["more than one image with ID 's0' (e.g. .png and .jpg)"]


def test_validate_does_not_modify_the_dataset(tmp_path):
    root = _good_dataset(tmp_path)
    (root / "labels" / "ghost.json").write_text("{}")
    before = {p: p.read_bytes() for p in root.rglob("*") if p.is_file()}
    validate_dataset(root)
    after = {p: p.read_bytes() for p in root.rglob("*") if p.is_file()}
    assert before == after


def test_masks_written_from_labels_are_packed(tmp_path):
    create_dataset(tmp_path)
    write_sample(tmp_path, "s", image=_image(), labels=_doc())
    packed = cv2.imread(str(tmp_path / "masks" / "s.png"), cv2.IMREAD_UNCHANGED)
    masks = np.zeros((NUM_CLASSES, 6, 8), bool)
    masks[class_index("large_wrap"), 0:4, 0:5] = True
    masks[class_index("pinch"), 2:6, 3:7] = True
    np.testing.assert_array_equal(packed, pack_masks(masks))
