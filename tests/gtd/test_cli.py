"""Tests for `gtd-data` (gtd.cli.main): return codes and messages of every subcommand."""

import json
import re

import cv2
import numpy as np
import pytest

from gtd.cli import main
from gtd.dataset import list_ids, read_masks, read_split
from gtd.io import write_png
from gtd.taxonomy import GRASP_TYPES


@pytest.fixture
def tiny(labelled_dataset):
    return labelled_dataset  # tests/conftest.py: 6 labelled images of 32x24


def _run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_validate_ok(tiny, capsys):
    code, out, err = _run(capsys, "validate", tiny)
    assert code == 0 and err == ""
    assert out == f"{tiny}: valid gtd-v1 dataset, 6 images\n"


def test_validate_lists_every_problem_and_fails(tiny, capsys):
    (tiny / "labels" / "ghost.json").write_text("{}")
    packed = cv2.imread(str(tiny / "masks" / "img001.png"), cv2.IMREAD_UNCHANGED)
    write_png(tiny / "masks" / "img001.png", packed | 0x40)
    test_ids = read_split(tiny, "test")
    (tiny / "splits" / "test.txt").write_text("".join(f"{i}\n" for i in [*test_ids, "nobody"]))
    code, out, err = _run(capsys, "validate", tiny)
    assert code == 1 and out == ""
    lines = err.splitlines()
    assert lines[-1] == f"3 problem(s) in {tiny}"
    assert sorted(lines[:-1]) == sorted(
        [
            f"{tiny / 'labels' / 'ghost.json'}: no image with this ID",
            f"{tiny / 'masks' / 'img001.png'}: bit 6 is set; only bits 0-5 (grasp types) and 7 (ignore) are defined",
            f"{tiny / 'splits' / 'test.txt'}: ID 'nobody' has no image",
        ]
    )


def test_validate_a_folder_that_is_not_a_dataset(tmp_path, capsys):
    code, _, err = _run(capsys, "validate", tmp_path)
    assert code == 1
    assert f"{tmp_path / 'dataset.yaml'}: not found" in err
    (tmp_path / "ds.zip").write_bytes(b"PK")  # a file: bad input (2), named as a file
    code, _, err = _run(capsys, "validate", tmp_path / "ds.zip")
    assert code == 2 and err == f"error: {tmp_path / 'ds.zip'}: is a file, not a dataset folder\n"
    code, _, err = _run(capsys, "validate", tmp_path / "nope")
    assert code == 2 and err == f"error: {tmp_path / 'nope'}: folder not found\n"


def test_split(tiny, capsys):
    code, out, err = _run(capsys, "split", tiny, "--test-fraction", "0.5", "--seed", "3")
    assert code == 0
    assert out.splitlines()[0] == f"{tiny}: train 2, val 1, test 3 (seed 3)"
    assert out.splitlines()[1] == "all 6 images are in a split"
    assert "warning: val has 1 image(s), under 5" in err and "--val-fraction" in err
    train, val, test = (read_split(tiny, k) for k in ("train", "val", "test"))
    assert sorted(train + val + test) == list_ids(tiny)
    _run(capsys, "split", tiny, "--test-fraction", "0.5", "--seed", "3")
    assert read_split(tiny, "train") == train  # seeded: the same split again
    code, out, _ = _run(capsys, "split", tiny, "--val-fraction", "0.34")
    assert code == 0 and out.splitlines()[0] == f"{tiny}: train 3, val 2, test 1 (seed 0)"
    assert main(["validate", str(tiny)]) == 0
    code, _, err = _run(capsys, "split", tiny, "--test-fraction", "1.5")
    assert code == 2 and err.startswith("error: --test-fraction/--val-fraction: test_fraction")
    code, _, err = _run(capsys, "split", tiny, "--val-fraction", "0.95")
    assert code == 2 and "must leave images for train" in err


def test_split_reports_what_it_left_out_and_unfinished_reviews(tiny, capsys):
    def set_status(sample_id, status):
        path = tiny / "labels" / f"{sample_id}.json"
        doc = json.loads(path.read_text())
        doc["flags"] = {"review": status}
        path.write_text(json.dumps(doc))

    ids = list_ids(tiny)
    for sample_id in ids[:4]:
        set_status(sample_id, "accepted")
    set_status(ids[4], "needs_review")
    code, out, err = _run(capsys, "split", tiny, "--status", "accepted", "--test-fraction", "0.25")
    assert code == 0
    assert (
        f"left out 2 of 6 images (--status accepted): 1 labelled, 1 needs_review ({ids[4]}" in out
    )
    assert "  train: 2 images (2 accepted)" in out
    assert (
        sorted(read_split(tiny, "train") + read_split(tiny, "val") + read_split(tiny, "test"))
        == ids[:4]
    )
    assert "warning: test has 1 image(s), under 5" in err
    code, out, err = _run(capsys, "split", tiny)  # no --status: the needs_review image goes in
    assert "all 6 images are in a split" in out
    assert "1 needs_review" in out and "marked todo or needs_review" in err


def test_split_adds_val_to_an_old_dataset_keeping_test(tiny, capsys):
    (tiny / "splits" / "val.txt").unlink()  # as written before val existed
    test = read_split(tiny, "test")
    code, _, err = _run(capsys, "stats", tiny, "--split", "val")
    assert code == 2 and "has only train/test" in err and f"gtd-data split {tiny}" in err
    assert _run(capsys, "split", tiny, "--test-fraction", "0.34")[0] == 0
    assert read_split(tiny, "test") == test and len(read_split(tiny, "val")) == 1


def test_masks(tiny, capsys):
    before = read_masks(tiny, "img002")[0]
    (tiny / "masks" / "img002.png").unlink()
    code, out, _ = _run(capsys, "masks", tiny)
    assert code == 0 and out == f"wrote 6 mask(s) in {tiny / 'masks'}\n"
    np.testing.assert_array_equal(read_masks(tiny, "img002")[0], before)
    (tiny / "labels" / "img003.json").write_text("nope")
    code, out, err = _run(capsys, "masks", tiny)
    assert code == 1
    assert "img003.json: invalid JSON" in err and out == f"wrote 5 mask(s) in {tiny / 'masks'}\n"


def test_stats_table_and_json(tiny, capsys):
    code, out, _ = _run(capsys, "stats", tiny)
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == f"{tiny}: 6 images, 6 labelled, {6 * 24 * 32} valid pixels"
    assert lines[1].split() == [
        "grasp",
        "type",
        "pixels",
        "frequency",
        "images",
        "polygons",
        "pos_weight",
    ]
    rows = {line.split()[0]: line.split()[1:] for line in lines[2:]}
    assert list(rows) == ["large_wrap", "small_wrap", "power", "pinch", "precision", "tripod"]
    assert rows["large_wrap"][2:4] == ["6", "6"] and rows["pinch"][2:4] == ["6", "6"]
    assert rows["power"] == ["0", "0.0000", "0", "0", "50.00"]
    code, out, _ = _run(capsys, "stats", tiny, "--json")
    assert code == 0
    stats = json.loads(out)
    assert stats["images"] == 6 and stats["labelled_images"] == 6
    assert stats["per_class"]["pinch"]["polygons"] == 6
    assert len(stats["pos_weight"]) == 6
    assert int(rows["large_wrap"][0]) == stats["per_class"]["large_wrap"]["pixels"]
    code, out, _ = _run(capsys, "stats", tiny, "--split", "test", "--json")
    assert json.loads(out)["images"] == len(read_split(tiny, "test"))


def test_stats_errors(tmp_path, tiny, capsys):
    code, out, err = _run(capsys, "stats", tmp_path / "none")
    assert code == 2 and out == ""
    assert err.startswith("error: ") and "dataset.yaml: not found" in err
    code, _, err = _run(capsys, "stats", tiny, "--split", "nope")
    assert code == 2 and "split 'nope' not found" in err


def test_export_and_import_coco(tiny, tmp_path, capsys):
    out_json = tmp_path / "coco.json"
    code, out, _ = _run(capsys, "export-coco", tiny, out_json)
    assert code == 0 and out == f"wrote {out_json}: 6 images, 12 annotations\n"
    dst = tmp_path / "back"
    code, out, _ = _run(capsys, "import-coco", out_json, dst, "--images", tiny)
    assert code == 0 and out.endswith(f"imported 6 images, 12 annotations into {dst}\n")
    assert out.startswith("annotations per category:\n")
    for i in list_ids(tiny):
        np.testing.assert_array_equal(read_masks(dst, i)[0], read_masks(tiny, i)[0])
    code, out, err = _run(capsys, "import-coco", out_json, tmp_path / "again")
    assert code == 2  # file_name is relative to the JSON's folder by default
    assert err.startswith("error: ") and "image of COCO image id 1 not found" in err
    code, _, err = _run(capsys, "import-coco", tmp_path / "missing.json", dst)
    assert code == 2 and "missing.json: file not found" in err


def test_import_labelme(tmp_path, capsys):
    src = tmp_path / "lm"
    src.mkdir()
    image = np.zeros((6, 8, 3), np.uint8)
    cv2.imwrite(str(src / "a.png"), image)
    shape = {"label": "power", "points": [[1, 1], [5, 1], [5, 4]], "shape_type": "polygon"}
    doc = {"shapes": [shape], "imagePath": "a.png", "imageHeight": 6, "imageWidth": 8}
    (src / "a.json").write_text(json.dumps(doc))
    (src / "b.json").write_text(json.dumps(dict(doc, shapes=[dict(shape, label="grab")])))
    root = tmp_path / "ds"
    code, out, err = _run(capsys, "import-labelme", src, root)
    assert code == 1
    assert out.endswith(f"imported 1 labelme file(s) into {root}, skipped 1\n")
    assert '"power"       1  power\n' in out  # shapes per source label, and where they went
    assert f"{src / 'b.json'}: shape 0: label 'grab' is not a grasp type" in err
    assert "--map MAP.yaml" in err
    (src / "b.json").unlink()
    code, out, err = _run(capsys, "import-labelme", src, root)
    assert code == 0 and out.endswith(f"imported 1 labelme file(s) into {root}\n") and err == ""
    assert list_ids(root) == ["a"]
    code, _, err = _run(capsys, "import-labelme", tmp_path / "nope", root)
    assert code == 2 and "nope: source folder not found" in err


def test_labels_write_map_and_import_with_it(tmp_path, capsys):
    src = tmp_path / "lm"
    src.mkdir()
    cv2.imwrite(str(src / "a.png"), np.zeros((6, 8, 3), np.uint8))
    shape = {"label": "mug", "points": [[1, 1], [5, 1], [5, 4]], "shape_type": "polygon"}
    shapes = [shape, dict(shape, label="shelf"), dict(shape, label="pinch")]
    doc = {"shapes": shapes, "imagePath": "a.png", "imageHeight": 6, "imageWidth": 8}
    (src / "a.json").write_text(json.dumps(doc))
    start = tmp_path / "map.yaml"
    code, out, err = _run(capsys, "labels", src, "--write-map", start)
    assert code == 0 and err == ""
    assert out.startswith(f"{src}: 3 label(s) in 1 labelme file(s)\n")
    assert re.search(r'"mug" +1  \(needs --map\)', out) and re.search(
        r'"pinch" +1  \(itself\)', out
    )
    assert start.read_text().count(": []") == 2  # mug and shelf, ignored until edited
    start.write_text(start.read_text().replace('"mug": []', '"mug": [large_wrap, tripod]'))
    root = tmp_path / "ds"
    code, out, err = _run(capsys, "import-labelme", src, root, "--map", start)
    assert code == 0 and err == ""
    assert re.search(r'"mug" +1  large_wrap, tripod', out) and re.search(
        r'"shelf" +1  ignored', out
    )
    assert "label_maps:" in (root / "dataset.yaml").read_text()
    # a bad map is bad input, named with its key, before anything is imported
    start.write_text("mug: [grab]\n")
    code, out, err = _run(capsys, "import-labelme", src, tmp_path / "ds2", "--map", start)
    assert (
        code == 2
        and err == f"error: {start}: mug: 'grab' is not a grasp type ({', '.join(GRASP_TYPES)})\n"
    )
    assert not (tmp_path / "ds2").exists()
    # COCO files: categories with their annotation counts
    coco = tmp_path / "c.json"
    _run(capsys, "export-coco", root, coco)
    code, out, _ = _run(capsys, "labels", coco)
    assert code == 0 and out.splitlines()[1].split() == ["label", "annotations", "grasp", "types"]
    assert '"tripod"' in out and "(itself)" in out


def test_usage_errors_exit_2(capsys):
    assert main([]) == 2
    assert main(["frobnicate"]) == 2
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for command in (
        "validate",
        "import-labelme",
        "import-coco",
        "export-coco",
        "split",
        "masks",
        "stats",
    ):
        assert command in out
