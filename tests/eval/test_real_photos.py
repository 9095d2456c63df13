"""Tests for bench/real_photos.py: objects from the real-photo set's parts (box, accepted,
preferred), the shipped index's preferred entries, the best constant answer, Wilson intervals,
and the scoring of boxes through analyze_image with a split chosen."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from gtd.errors import ConfigError
from gtd.io import load_json, write_png
from models import load_predictor
from sim_check.vision.analysis import grasp_type_scores
from tests.tiny_data import load_bench, make_checkpoint

real_photos = load_bench("real_photos")


def _shape(label: str, box: tuple[int, int, int, int], group: int, name: str) -> dict:
    x0, y0, x1, y1 = box
    return {"label": label, "points": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
            "group_id": group, "description": name, "shape_type": "polygon", "flags": {}}  # fmt: skip


def _index(tmp_path: Path, photos: dict[str, tuple[str, list[dict]]], **preferred) -> Path:
    """An index of 40 x 60 photos {id: (split, shapes)}; `preferred` per photo id."""
    (tmp_path / "labels").mkdir(exist_ok=True)
    entries = []
    for pid, (split, shapes) in photos.items():
        image = np.zeros((40, 60, 3), np.uint8)
        image[10:30, 20:40] = 200
        write_png(tmp_path / f"{pid}.png", image)
        doc = {"version": "5.5.0", "flags": {}, "shapes": shapes, "imagePath": f"{pid}.png",
               "imageData": None, "imageHeight": 40, "imageWidth": 60}  # fmt: skip
        (tmp_path / "labels" / f"{pid}.json").write_text(json.dumps(doc))
        entry = {"id": pid, "file": str(tmp_path / f"{pid}.png"), "install": "-",
                 "licence": "CC0", "split": split}  # fmt: skip
        if pid in preferred:
            entry["preferred"] = preferred[pid]
        entries.append(entry)
    path = tmp_path / "index.yaml"
    path.write_text(yaml.safe_dump({"version": 1, "photos": entries}))
    return path


# a ball of two shapes (one part: power and precision) and a coin (pinch only)
BALL = [
    _shape("power", (20, 10, 29, 29), 0, "ball"),
    _shape("precision", (25, 12, 39, 25), 0, "ball"),
]
COIN = [_shape("pinch", (2, 2, 9, 7), 1, "coin")]


def test_parts_become_objects(tmp_path: Path) -> None:
    path = _index(tmp_path, {"p": ("test", BALL + COIN)}, p={"ball": "power"})
    photos, objects, missing = real_photos.read_check_set(path)
    assert list(photos) == ["p"] and not missing
    ball, coin = objects
    # the box spans both shapes of the group (polygon corners are pixel centres, both included)
    assert ball.box == (20, 10, 20, 20) and ball.accepted == {"power", "precision"}
    assert ball.preferred == "power" and ball.split == "test" and ball.name == "ball"
    assert coin.box == (2, 2, 8, 6) and coin.preferred == "pinch"  # its one type
    # a split without photos has no objects
    assert real_photos.read_check_set(path, split="train")[1] == []


@pytest.mark.parametrize(
    ("preferred", "message"),
    [
        (None, "part ball: has power, precision; its preferred type goes in"),
        ({"ball": "tripod"}, "preferred tripod is not among its grasp types"),
        ({"ball": "power", "cup": "pinch"}, r"preferred names no part: \['cup'\]"),
        ({"coin": "power", "ball": "power"}, "part coin: preferred power is not among"),
        ({"ball": "hook"}, "must map part descriptions to grasp types"),
    ],
)
def test_preferred_is_checked(tmp_path: Path, preferred: dict | None, message: str) -> None:
    kw = {} if preferred is None else {"p": preferred}
    path = _index(tmp_path, {"p": ("test", BALL + COIN)}, **kw)
    with pytest.raises(ConfigError, match=message):
        real_photos.read_check_set(path)


def test_photo_of_a_missing_package_is_left_out_and_named(tmp_path: Path) -> None:
    path = _index(tmp_path, {"p": ("test", COIN)})
    doc = yaml.safe_load(path.read_text())
    doc["photos"][0].update(python="no_such_package_xyz", install="pip install xyz")
    path.write_text(yaml.safe_dump(doc))
    photos, objects, missing = real_photos.read_check_set(path)
    assert not photos and not objects and "pip install xyz" in missing[0]


def test_shipped_index_names_a_preferred_type_for_every_part() -> None:
    """Every photo of the shipped index whose labels are in the repository resolves (no photo
    needed: the label files give the size); a package's own labels need the package."""
    _, photos = real_photos.read_index(real_photos.DEFAULT_INDEX)
    counts = {}
    for photo in photos:
        if "labelme" in photo.entry:
            source = Path(photo.entry["labelme"])
            if not source.is_file():
                continue  # labelme-examples absent: its photos are left out
            size = load_json(source.read_bytes(), source=source)
        else:
            label = real_photos.DEFAULT_INDEX.parent / "labels" / f"{photo.id}.json"
            size = load_json(label.read_bytes(), source=label)
        objects = real_photos.photo_objects(
            photo,
            real_photos.DEFAULT_INDEX,
            height=size["imageHeight"],
            width=size["imageWidth"],
        )
        assert objects, photo.id
        assert len({o.name for o in objects}) == len(objects), photo.id
        counts[photo.split] = counts.get(photo.split, 0) + len(objects)
    assert counts["test"] >= 10 and counts["val"] >= 1 and counts["train"] >= 10


def test_best_constant_counts_preferred_then_accepted() -> None:
    obj = real_photos.PhotoObject
    objs = [
        obj("p", "test", "a", (0, 0, 1, 1), "pinch", frozenset({"pinch", "precision"})),
        obj("p", "test", "b", (0, 0, 1, 1), "power", frozenset({"power", "precision"})),
        obj("p", "test", "c", (0, 0, 1, 1), "precision", frozenset({"precision"})),
    ]
    best = real_photos.best_constant(objs)
    assert best == {"grasp_type": "precision", "preferred": 1, "accepted": 3}


def test_wilson_interval() -> None:
    low, high = real_photos.wilson(5, 10)
    assert low == pytest.approx(0.2366, abs=1e-4) and high == pytest.approx(0.7634, abs=1e-4)
    assert real_photos.wilson(0, 10)[0] == 0.0


def test_boxes_are_scored_with_the_model(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """s* of each box is the argmax of the model's mean scores inside it (sim_check's
    grasp_type_scores on the model's maps); the report counts hits per split; `--split` keeps
    one split's photos."""
    ckpt = tmp_path / "m.pt"
    make_checkpoint(ckpt, config={"data": {"size": [40, 60]}})
    path = _index(tmp_path, {"p": ("test", BALL + COIN), "q": ("train", COIN)}, p={"ball": "power"})
    out = tmp_path / "out"
    args = ["--checkpoint", str(ckpt), "--index", str(path), "--out", str(out)]
    assert real_photos.main(args) == 0
    report = json.loads((out / "real_photos.json").read_text())
    model = report["models"][str(ckpt)]
    assert len(model["sha256"]) == 64
    image = real_photos.read_image(tmp_path / "p.png")
    probs = load_predictor(ckpt).probs(image)
    for row in model["boxes"]:
        if row["photo"] == "p":
            scores = grasp_type_scores(probs, row["box"])
            assert row["s_star"] == real_photos.GRASP_TYPES[int(np.argmax(scores))]
        assert row["preferred_hit"] == (row["s_star"] == row["preferred"])
    splits = model["splits"]
    assert list(splits) == ["train", "test", "all"]
    assert [splits[s]["n"] for s in splits] == [1, 2, 3]
    assert splits["all"]["best_constant"] == {
        "grasp_type": "pinch",
        "preferred": 2,
        "accepted": 2,
        "preferred_ci95": list(real_photos.wilson(2, 3)),
        "accepted_ci95": list(real_photos.wilson(2, 3)),
    }
    printed = capsys.readouterr().out
    assert "| all | 2 | 3 |" in printed and "best constant" in printed
    # the test split only, each box in its own window at the training size
    assert real_photos.main([*args, "--split", "test", "--context", "3"]) == 0
    report = json.loads((out / "real_photos.json").read_text())
    model = report["models"][str(ckpt)]
    assert report["context"] == 3 and {r["photo"] for r in model["boxes"]} == {"p"}
    assert list(model["splits"]) == ["test"]
    # a split without photos: one error line, exit status 2
    assert real_photos.main([*args, "--split", "val"]) == 2
    assert "no photo of split val is installed" in capsys.readouterr().err


def test_context_crop_puts_the_box_at_the_training_scale() -> None:
    image = np.zeros((100, 200, 3), np.uint8)
    image[40:60, 150:190] = 255  # a 40 x 20 box near the right edge
    crop, box = real_photos.context_crop(image, (150, 40, 40, 20), context=3.0, size=(24, 32))
    assert crop.shape == (24, 32, 3)
    x, y, w, h = box
    assert w == round(32 / 3) and abs(x + w / 2 - 16) <= 1 and abs(y + h / 2 - 12) <= 1
    assert crop[y + h // 2, x + w // 2].min() == 255  # the box's content is at the box
