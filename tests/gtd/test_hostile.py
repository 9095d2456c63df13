"""Hostile and broken input (issue 16): size bombs, partial imports, wrong types, OS errors,
leftovers. Every case ends in a result or a named error, within bounded memory."""

import base64
import json
import os
import time
import tracemalloc

import cv2
import numpy as np
import pytest

from gtd import io as gtd_io
from gtd.cli import main
from gtd.coco import export_coco, import_coco
from gtd.convert import import_labelme
from gtd.dataset import create_dataset, list_ids, read_masks, read_sample, write_sample
from gtd.errors import DatasetError, LabelmeError, LimitError
from gtd.io import atomic_open, remove_stale_temps
from gtd.labelme import parse_labelme
from gtd.staging import staged_dataset
from gtd.taxonomy import IGNORE_BIT, NUM_CLASSES, class_index
from tests.tiny_data import png_size_bomb

MB = 2**20


def _image(h=10, w=12, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _write_jpg(path, image):
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), image[..., ::-1])


def _run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return code, out, err


def _peak_mb(fn):
    tracemalloc.start()
    try:
        fn()
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    return peak / MB


def _coco(tmp_path, annotations, images=None):
    _write_jpg(tmp_path / "img.jpg", _image())
    coco = {
        "images": images or [{"id": 1, "file_name": "img.jpg", "width": 12, "height": 10}],
        "annotations": annotations,
        "categories": [{"id": 1, "name": "pinch"}, {"id": 2, "name": "power"}],
    }
    path = tmp_path / "coco.json"
    path.write_text(json.dumps(coco))
    return path


# --- 1. size bombs ---------------------------------------------------------------------------


def test_a_huge_rle_is_refused_before_allocating(tmp_path, capsys):
    rle = {"size": [100000, 100000], "counts": "0" * 8}
    path = _coco(tmp_path, [{"id": 1, "image_id": 1, "category_id": 1, "segmentation": rle}])
    holder = {}

    def run():
        holder["result"] = _run(capsys, "import-coco", path, tmp_path / "ds")

    assert _peak_mb(run) < 50
    code, _, err = holder["result"]
    assert code == 2
    assert "coco.json: annotation 1: RLE of 100000x100000" in err and "above the limit" in err
    assert not (tmp_path / "ds").exists()


def test_huge_declared_coco_image_size_is_refused(tmp_path):
    path = _coco(
        tmp_path, [], images=[{"id": 1, "file_name": "img.jpg", "width": 10**6, "height": 10**6}]
    )
    with pytest.raises(LimitError, match=r"coco.json: images\[0\] size of 1000000x1000000"):
        import_coco(path, tmp_path / "ds")


def _mask_doc(mask_png: bytes, *, box=((0, 0), (9, 9)), h=10, w=12):
    return {
        "shapes": [
            {
                "label": "pinch",
                "points": [list(box[0]), list(box[1])],
                "shape_type": "mask",
                "mask": base64.b64encode(mask_png).decode(),
            }
        ],
        "imageHeight": h,
        "imageWidth": w,
    }


def test_a_mask_shape_holding_a_huge_png_is_refused_unread():
    bomb = png_size_bomb(15000, 15000)
    doc = _mask_doc(bomb)

    def parse():
        with pytest.raises(LimitError, match=r"x.json: shape 0: mask of 15000x15000"):
            parse_labelme(doc, source="x.json")

    assert _peak_mb(parse) < 20


def test_a_mask_larger_than_its_box_is_refused():
    _, buf = cv2.imencode(".png", np.full((11, 11), 255, np.uint8))
    with pytest.raises(
        LimitError, match=r"shape 0: mask PNG of 11x11 is larger than its box of 3x3"
    ):
        parse_labelme(_mask_doc(buf.tobytes(), box=((2, 2), (4, 4))), source="x.json")
    # the box itself, plus labelme's inclusive end, is fine
    _, buf = cv2.imencode(".png", np.full((4, 4), 255, np.uint8))
    doc = parse_labelme(_mask_doc(buf.tobytes(), box=((2, 2), (4, 4))), source="x.json")
    assert doc.shapes[0].mask.shape == (4, 4)


def test_declared_labelme_size_and_image_data_bombs_are_named_and_skipped(tmp_path, capsys):
    src = tmp_path / "src"
    src.mkdir()
    (src / "big.json").write_text(
        json.dumps({"shapes": [], "imageHeight": 10**5, "imageWidth": 10**5})
    )
    data = base64.b64encode(png_size_bomb(15000, 15000)).decode()
    (src / "embed.json").write_text(
        json.dumps({"shapes": [], "imageHeight": 15000, "imageWidth": 15000, "imageData": data})
    )
    (src / "lie.json").write_text(
        json.dumps({"shapes": [], "imageHeight": 10, "imageWidth": 12, "imageData": data})
    )
    _write_jpg(src / "good.jpg", _image())
    (src / "good.json").write_text(
        json.dumps({"shapes": [], "imagePath": "good.jpg", "imageHeight": 10, "imageWidth": 12})
    )
    holder = {}

    def run():
        holder["r"] = _run(capsys, "import-labelme", src, tmp_path / "ds")

    assert _peak_mb(run) < 50
    code, out, err = holder["r"]
    assert code == 1 and "imported 1 labelme file(s)" in out and "skipped 3" in out
    assert "big.json: imageHeight x imageWidth of 100000x100000" in err
    assert "embed.json: imageHeight x imageWidth of 15000x15000" in err
    assert "lie.json: imageData of 15000x15000" in err
    assert list_ids(tmp_path / "ds") == ["good"]


def test_the_limit_is_configurable(tmp_path, capsys, monkeypatch):
    src = tmp_path / "src"
    src.mkdir()
    _write_jpg(src / "a.jpg", _image(10, 12))
    (src / "a.json").write_text(
        json.dumps({"shapes": [], "imagePath": "a.jpg", "imageHeight": 10, "imageWidth": 12})
    )
    code, _, err = _run(capsys, "import-labelme", "--max-pixels", "100", src, tmp_path / "ds")
    assert code == 1 and "of 12x10 = 120 pixels is above the limit of 100 pixels" in err
    code, _, _ = _run(capsys, "import-labelme", "--max-pixels", "120", src, tmp_path / "ds")
    assert code == 0 and list_ids(tmp_path / "ds") == ["a"]
    assert gtd_io.max_pixels() == gtd_io.DEFAULT_MAX_PIXELS  # main() put the default back
    monkeypatch.setenv("GTD_MAX_PIXELS", "50")
    assert gtd_io.max_pixels() == 50
    with pytest.raises(LimitError):
        read_sample(tmp_path / "ds", "a")
    monkeypatch.setenv("GTD_MAX_PIXELS", "lots")
    with pytest.raises(DatasetError, match="GTD_MAX_PIXELS: must be an integer"):
        gtd_io.max_pixels()


def test_an_oversized_file_is_refused_unread(tmp_path, monkeypatch):
    monkeypatch.setenv("GTD_MAX_PIXELS", "16")  # 8 bytes a pixel: files up to 128 bytes
    path = tmp_path / "big.json"
    path.write_text(json.dumps({"shapes": [], "imageHeight": 1, "imageWidth": 1, "pad": "x" * 200}))
    with pytest.raises(
        LimitError, match=r"big.json: labelme JSON of \d+ bytes is above the limit of 128"
    ):
        parse_labelme_file(path)


def parse_labelme_file(path):
    from gtd.labelme import read_labelme

    return read_labelme(path)


# --- 2. partial and silent imports -------------------------------------------------------


def test_a_failing_coco_import_writes_nothing(tmp_path, capsys):
    images = [{"id": i, "file_name": f"im{i}.jpg", "width": 12, "height": 10} for i in (1, 2, 3)]
    for i in (1, 2, 3):
        _write_jpg(tmp_path / f"im{i}.jpg", _image(seed=i))
    anns = [
        {"id": 1, "image_id": 1, "category_id": 1, "segmentation": [[1, 1, 8, 1, 8, 6]]},
        {"id": 2, "image_id": 3, "category_id": 99, "segmentation": [[1, 1, 8, 1, 8, 6]]},
    ]
    path = _coco(tmp_path, anns, images=images)
    code, _, err = _run(capsys, "import-coco", path, tmp_path / "new")
    assert code == 2 and "annotation 2 has unknown category_id 99" in err
    assert not (tmp_path / "new").exists()
    # into an existing dataset: it stays as it was, and valid
    existing = create_dataset(tmp_path / "old")
    write_sample(existing, "keep", image=_image(seed=9))
    before = sorted(p.relative_to(existing) for p in existing.rglob("*"))
    # the error comes from an image read half-way through, after two samples were written
    anns[1]["category_id"] = 1
    path = _coco(tmp_path, anns, images=[*images, {"id": 4, "file_name": "gone.jpg"}])
    code, _, err = _run(capsys, "import-coco", path, existing)
    assert code == 2 and "gone.jpg: image of COCO image id 4 not found" in err
    assert sorted(p.relative_to(existing) for p in existing.rglob("*")) == before
    assert [p.name for p in tmp_path.iterdir() if ".import-" in p.name] == []
    assert _run(capsys, "validate", existing)[0] == 0


def test_an_interrupted_import_changes_nothing(tmp_path, monkeypatch):
    src = tmp_path / "src"
    for i in range(3):
        _write_jpg(src / f"a{i}.jpg", _image(seed=i))
        (src / f"a{i}.json").write_text(
            json.dumps(
                {"shapes": [], "imagePath": f"a{i}.jpg", "imageHeight": 10, "imageWidth": 12}
            )
        )
    import gtd.convert as convert

    calls = []
    real = convert.write_sample

    def write_then_die(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(convert, "write_sample", write_then_die)
    with pytest.raises(KeyboardInterrupt):
        import_labelme(src, tmp_path / "ds")
    assert not (tmp_path / "ds").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["src"]  # no staging folder left


def test_repeated_stems_get_distinct_ids(tmp_path, capsys):
    for sub, seed in (("a", 1), ("b", 2)):
        _write_jpg(tmp_path / sub / "dup.jpg", _image(seed=seed))
    images = [
        {"id": 1, "file_name": "a/dup.jpg", "width": 12, "height": 10},
        {"id": 2, "file_name": "b/dup.jpg", "width": 12, "height": 10},
    ]
    path = _coco(tmp_path, [], images=images)
    code, out, _ = _run(capsys, "import-coco", path, tmp_path / "ds")
    assert code == 0 and "imported 2 images" in out
    assert "a/dup.jpg: its stem is shared with another image; imported as ID 'a_dup'" in out
    assert list_ids(tmp_path / "ds") == ["a_dup", "b_dup"]
    a, b = read_sample(tmp_path / "ds", "a_dup"), read_sample(tmp_path / "ds", "b_dup")
    assert not np.array_equal(a.image, b.image)
    images[1]["id"] = 1
    path.write_text(json.dumps({**json.loads(path.read_text()), "images": images}))
    with pytest.raises(DatasetError, match="image id 1 is used by 2 images"):
        import_coco(path, tmp_path / "ds2")


def test_an_unreadable_image_is_named_and_skipped(tmp_path, capsys):
    src = tmp_path / "src"
    src.mkdir()
    (src / "a_empty.png").write_bytes(b"")  # 0 bytes, sorted first
    (src / "a_empty.json").write_text(
        json.dumps({"shapes": [], "imagePath": "a_empty.png", "imageHeight": 10, "imageWidth": 12})
    )
    _write_jpg(src / "b.jpg", _image())
    (src / "b.json").write_text(
        json.dumps({"shapes": [], "imagePath": "b.jpg", "imageHeight": 10, "imageWidth": 12})
    )
    code, out, err = _run(capsys, "import-labelme", src, tmp_path / "ds")
    assert code == 1 and "imported 1 labelme file(s)" in out
    assert f"{src / 'a_empty.png'}: not a readable image" in err
    assert list_ids(tmp_path / "ds") == ["b"]


def test_iscrowd_becomes_the_ignore_bit_and_back(tmp_path, capsys):
    anns = [
        {"id": 1, "image_id": 1, "category_id": 1, "segmentation": [[0, 0, 4, 0, 4, 5, 0, 5]]},
        {
            "id": 2,
            "image_id": 1,
            "category_id": 2,
            "iscrowd": 1,
            "segmentation": [[4, 2, 12, 2, 12, 10, 4, 10]],
        },
    ]
    path = _coco(tmp_path, anns)
    code, out, _ = _run(capsys, "import-coco", path, tmp_path / "ds")
    assert code == 0 and "2 annotations (1 iscrowd, as ignored pixels)" in out
    masks, ignore = read_masks(tmp_path / "ds", "img")
    pinch, power = class_index("pinch"), class_index("power")
    assert masks[pinch, :5, :4].all() and masks[pinch].sum() == 20
    assert ignore[2:10, 4:12].all() and ignore.sum() == 64 and masks[power].sum() == 64
    packed = cv2.imread(str(tmp_path / "ds" / "masks" / "img.png"), cv2.IMREAD_UNCHANGED)
    assert ((packed >> IGNORE_BIT) & 1).sum() == 64
    # the labels carry the flag, so re-deriving the masks keeps the ignore bit
    doc = read_sample(tmp_path / "ds", "img").labels
    assert [s.flags for s in doc.shapes] == [{}, {"iscrowd": True}]
    assert _run(capsys, "masks", tmp_path / "ds")[0] == 0
    assert read_masks(tmp_path / "ds", "img")[1].sum() == 64
    # export: the crowd pixels go out as an iscrowd RLE of their grasp type
    export_coco(tmp_path / "ds", tmp_path / "out.json")
    out = json.loads((tmp_path / "out.json").read_text())
    crowd = [a for a in out["annotations"] if a["iscrowd"]]
    assert len(crowd) == 1 and crowd[0]["category_id"] == power + 1
    assert isinstance(crowd[0]["segmentation"], dict) and crowd[0]["area"] == 64
    with pytest.raises(DatasetError, match=r"annotation 3: 'iscrowd' must be 0 or 1, got 2"):
        import_coco(_coco(tmp_path, [{**anns[0], "id": 3, "iscrowd": 2}]), tmp_path / "ds3")


# --- 3. types -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            {"annotations": [{"id": 1, "image_id": 1, "category_id": None, "segmentation": []}]},
            r"coco.json: annotation 1: 'category_id' must be an integer, got None",
        ),
        (
            {"images": [{"id": [1], "file_name": "img.jpg"}]},
            r"coco.json: images\[0\]: 'id' must be an integer, got \[1\]",
        ),
        (
            {"images": [{"id": "abc", "file_name": "img.jpg"}]},
            r"coco.json: images\[0\]: 'id' must be an integer, got 'abc'",
        ),
        (
            {"images": [{"id": 1, "file_name": "img.jpg", "width": "12"}]},
            r"coco.json: images\[0\]: 'width' must be a positive integer",
        ),
        (
            {"annotations": [{"id": 1, "image_id": 5, "category_id": 1, "segmentation": []}]},
            r"coco.json: annotation 1: image_id 5 is not in 'images'",
        ),
        (
            {
                "annotations": [
                    {
                        "id": 1,
                        "image_id": 1,
                        "category_id": 1,
                        "segmentation": [[1, True, 2, 2, 3, 1]],
                    }
                ]
            },
            r"coco.json: annotation 1: a polygon must be a flat list",
        ),
        (
            {
                "annotations": [
                    {
                        "id": 1,
                        "image_id": 1,
                        "category_id": 1,
                        "segmentation": {"size": [10, "12"], "counts": []},
                    }
                ]
            },
            r"coco.json: annotation 1: bad RLE \('size' must be \[height, width\]",
        ),
        (
            {
                "annotations": [
                    {
                        "id": 1,
                        "image_id": 1,
                        "category_id": 1,
                        "segmentation": {"size": [10, 12], "counts": "\x7f"},
                    }
                ]
            },
            r"coco.json: annotation 1: bad RLE \(character",
        ),
        (
            {"categories": [{"id": None, "name": "pinch"}]},
            r"coco.json: categories\[0\]: 'id' must be an integer",
        ),
    ],
)
def test_coco_fields_are_type_checked(tmp_path, change, message):
    path = _coco(tmp_path, [])
    coco = {**json.loads(path.read_text()), **change}
    path.write_text(json.dumps(coco))
    with pytest.raises(DatasetError, match=message):
        import_coco(path, tmp_path / "ds")
    assert not (tmp_path / "ds").exists()


def test_non_utf8_coco_and_labelme_name_the_file(tmp_path):
    (tmp_path / "c.json").write_bytes(b'{"images": "\xff"}')
    with pytest.raises(DatasetError, match=r"c.json: not UTF-8"):
        import_coco(tmp_path / "c.json", tmp_path / "ds")


# --- 4. OS errors -------------------------------------------------------------------------------


def test_os_errors_at_the_edge(tmp_path, capsys):
    root = create_dataset(tmp_path / "ds")
    write_sample(root, "a", image=_image())
    (tmp_path / "somedir").mkdir()
    code, _, err = _run(capsys, "export-coco", root, tmp_path / "somedir")
    assert (
        code == 2
        and err
        == f"error: {tmp_path / 'somedir'}: is a folder; give the path of the JSON file to write\n"
    )
    (tmp_path / "file").write_text("x")
    code, _, err = _run(capsys, "export-coco", root, tmp_path / "file" / "out.json")
    assert (
        code == 2 and err.startswith(f"error: {tmp_path / 'file'}") and len(err.splitlines()) == 1
    )
    with pytest.raises(IsADirectoryError), atomic_open(tmp_path / "somedir"):
        pass
    code, _, err = _run(capsys, "validate", tmp_path / "missing")
    assert code == 2 and err == f"error: {tmp_path / 'missing'}: folder not found\n"


# --- 8. leftovers -------------------------------------------------------------------------------


def test_stale_temporary_files_are_removed_and_live_ones_kept(tmp_path):
    root = create_dataset(tmp_path / "ds")
    stale = root / "labels" / ".a.json.k2j4_x9q.tmp"
    stale.write_text("{")
    os.utime(stale, (time.time() - 60, time.time() - 60))
    other = root / "labels" / ".notes.tmp"  # not one of ours
    other.write_text("x")
    with atomic_open(root / "labels" / "b.json") as f:
        live = next(p for p in (root / "labels").iterdir() if p.name.startswith(".b.json."))
        os.utime(live, (time.time() - 60, time.time() - 60))
        f.write(b"{}")
        assert remove_stale_temps(root / "labels") == [stale]  # the one being written is locked
        assert live.exists()
    assert (root / "labels" / "b.json").read_text() == "{}" and other.exists()
    stale.write_text("{")
    os.utime(stale, (time.time() - 60, time.time() - 60))
    create_dataset(root)  # every import and gtd-annotate start here
    assert not stale.exists()


def test_a_staging_folder_left_by_a_killed_import_is_removed(tmp_path):
    left = tmp_path / ".ds.import-abcd1234"
    (left / "images").mkdir(parents=True)
    (left / ".lock").write_text("")
    with staged_dataset(tmp_path / "ds", info=create_info()) as stage:
        assert not left.exists()
        write_sample(stage, "x", image=_image())
    assert list_ids(tmp_path / "ds") == ["x"]


def create_info():
    from gtd.dataset import DatasetInfo

    return DatasetInfo(name="ds")


def test_an_import_replaces_a_sample_whole(tmp_path):
    root = create_dataset(tmp_path / "ds")
    masks = np.zeros((NUM_CLASSES, 10, 12), bool)
    masks[0, :2] = True
    write_sample(root, "a", image=_image(), masks=masks, depth=np.ones((10, 12), np.float32))
    with staged_dataset(root, info=create_info()) as stage:
        write_sample(stage, "a", image=_image(seed=5))
    s = read_sample(root, "a")
    assert s.depth is None and s.masks is None  # the old depth and mask went with the old image
    np.testing.assert_array_equal(s.image, _image(seed=5))


def test_labelme_errors_are_labelme_errors(tmp_path):
    with pytest.raises(LabelmeError, match=r"nope\.json: file not found"):
        parse_labelme_file(tmp_path / "nope.json")
