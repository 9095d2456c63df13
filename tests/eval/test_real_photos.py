"""Tests for bench/real_photos.py: the set file, photos found in installed packages, the best
constant answer, and the scoring of boxes through analyze_image."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from gtd.errors import ConfigError
from gtd.io import write_png

# torchvision (through models) is imported at collection, before any test opens an EGL context:
# importing it after one crashed in triton's import on this machine
from models import build_model, load_predictor, save_checkpoint
from sim_check.vision.analysis import grasp_type_scores

BENCH = Path(__file__).resolve().parents[2] / "bench" / "real_photos.py"
spec = importlib.util.spec_from_file_location("real_photos", BENCH)
assert spec is not None and spec.loader is not None
real_photos = importlib.util.module_from_spec(spec)
sys.modules["real_photos"] = real_photos  # dataclasses look their module up
spec.loader.exec_module(real_photos)


def _set(tmp_path: Path, objects: list[dict], **photo) -> Path:
    image = np.zeros((40, 60, 3), np.uint8)
    image[10:30, 20:40] = 200
    write_png(tmp_path / "photo.png", image)
    entry = {"name": "p", "file": str(tmp_path / "photo.png"), "objects": objects, **photo}
    path = tmp_path / "set.yaml"
    path.write_text(yaml.safe_dump({"version": 1, "photos": [entry]}))
    return path


def test_set_file_is_read_and_checked(tmp_path):
    good = {"name": "ball", "box": [20, 10, 20, 20], "preferred": "power", "accepted": ["power"]}
    photos, objects, missing = real_photos.read_set(_set(tmp_path, [good]))
    assert list(photos) == ["p"] and not missing
    assert objects[0].box == (20, 10, 20, 20) and objects[0].accepted == {"power"}
    bad = dict(good, accepted=["pinch"])
    with pytest.raises(ConfigError, match="preferred must be among accepted"):
        real_photos.read_set(_set(tmp_path, [bad]))
    with pytest.raises(ConfigError, match="unknown grasp types"):
        real_photos.read_set(_set(tmp_path, [dict(good, preferred="hook", accepted=["hook"])]))
    # a photo of a package that is not installed is left out and named
    path = _set(tmp_path, [good], package="no_such_package_xyz")
    photos, objects, missing = real_photos.read_set(path)
    assert not photos and not objects and "no_such_package_xyz" in missing[0]


def test_shipped_set_is_valid():
    doc = yaml.safe_load(real_photos.DEFAULT_SET.read_text())
    names = [o["name"] for p in doc["photos"] for o in p["objects"]]
    assert len(names) == len(set(names)) >= 6
    real_photos.read_set(real_photos.DEFAULT_SET)  # no ConfigError, whatever is installed


def test_best_constant_counts_preferred_then_accepted():
    obj = real_photos.PhotoObject
    objs = [
        obj("p", "a", (0, 0, 1, 1), "pinch", frozenset({"pinch", "precision"})),
        obj("p", "b", (0, 0, 1, 1), "power", frozenset({"power", "precision"})),
        obj("p", "c", (0, 0, 1, 1), "precision", frozenset({"precision"})),
    ]
    best = real_photos.best_constant(objs)
    assert best == {"grasp_type": "precision", "preferred": 1, "accepted": 3}


def test_boxes_are_scored_with_the_model(tmp_path, capsys):
    """s* of each box is the argmax of the model's mean scores inside it (sim_check's
    grasp_type_scores on the model's maps), and the report counts the hits."""
    torch.manual_seed(0)
    ckpt = tmp_path / "m.pt"
    save_checkpoint(
        ckpt,
        model=build_model("lraspp_mobilenet_v3"),
        model_name="lraspp_mobilenet_v3",
        model_kwargs={},
        config={"data": {"size": [40, 60]}},
        normalization={"mean": [0.5, 0.5, 0.5], "std": [0.25, 0.25, 0.25]},
        thresholds=[0.5] * 6,
    )
    objects = [
        {"name": "a", "box": [20, 10, 20, 20], "preferred": "power", "accepted": ["power"]},
        {"name": "b", "box": [0, 0, 15, 15], "preferred": "pinch", "accepted": ["pinch", "tripod"]},
    ]
    path = _set(tmp_path, objects)
    out = tmp_path / "out"
    assert real_photos.main(["--checkpoint", str(ckpt), "--set", str(path), "--out", str(out)]) == 0
    report = json.loads((out / "real_photos.json").read_text())
    rows = report["models"][str(ckpt)]["boxes"]
    image = real_photos.read_image(tmp_path / "photo.png")
    probs = load_predictor(ckpt).probs(image)
    for row in rows:
        scores = grasp_type_scores(probs, row["box"])
        assert row["s_star"] == real_photos.GRASP_TYPES[int(np.argmax(scores))]
        assert row["preferred_hit"] == (row["s_star"] == row["preferred"])
    assert report["best_constant"]["preferred"] == 1
    assert "best constant answer" in capsys.readouterr().out
    # each box in its own window at the training size: still one s* per box
    args = ["--checkpoint", str(ckpt), "--set", str(path), "--out", str(out), "--context", "3"]
    assert real_photos.main(args) == 0
    report = json.loads((out / "real_photos.json").read_text())
    assert report["context"] == 3 and len(report["models"][str(ckpt)]["boxes"]) == 2


def test_context_crop_puts_the_box_at_the_training_scale():
    image = np.zeros((100, 200, 3), np.uint8)
    image[40:60, 150:190] = 255  # a 40 x 20 box near the right edge
    crop, box = real_photos.context_crop(image, (150, 40, 40, 20), context=3.0, size=(24, 32))
    assert crop.shape == (24, 32, 3)
    x, y, w, h = box
    assert w == round(32 / 3) and abs(x + w / 2 - 16) <= 1 and abs(y + h / 2 - 12) <= 1
    assert crop[y + h // 2, x + w // 2].min() == 255  # the box's content is at the box
