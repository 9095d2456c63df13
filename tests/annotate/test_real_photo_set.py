"""bench/real_photo_set.py: the labels in the repository, a build of one or two photos through
the annotation server, the line for a missing package."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from gtd.dataset import read_masks, read_split, validate_dataset
from gtd.io import load_json, write_png
from gtd.labelme import parse_labelme
from gtd.taxonomy import class_index
from tests.tiny_data import load_bench

real_photo_set = load_bench("real_photo_set")

INDEX = real_photo_set.DEFAULT_INDEX


def test_every_photo_has_grasp_type_labels_inside_its_image() -> None:
    index, photos = real_photo_set.read_index(INDEX)
    assert len(photos) >= 12
    assert {p.split for p in photos} == {"train", "val", "test"}
    parts = 0
    for photo in photos:
        if "labelme" in photo.entry:
            assert photo.entry["label_map"]
            continue
        path = INDEX.parent / "labels" / f"{photo.id}.json"
        doc = parse_labelme(load_json(path.read_bytes(), source=path), source=path)
        assert doc.shapes, photo.id
        for s in doc.shapes:
            assert s.description and s.group_id is not None, (photo.id, s.label)
            assert (s.points >= 0).all() and (s.points[:, 0] <= doc.image_width - 1).all()
            assert (s.points[:, 1] <= doc.image_height - 1).all()
        parts += len({s.group_id for s in doc.shapes})
    assert parts >= 25
    # the assist's parts and their neighbours are labelled parts of their photos
    for pair in index["assist"]:
        doc = load_json(
            (INDEX.parent / "labels" / f"{pair['photo']}.json").read_bytes(), source=INDEX
        )
        names = {s["description"] for s in doc["shapes"]}
        assert {pair["part"], pair["neighbour"]} <= names, pair


def _need(photo_id: str) -> None:
    _, photos = real_photo_set.read_index(INDEX)
    photo = next(p for p in photos if p.id == photo_id)
    if photo.path is None:
        pytest.skip(f"{photo.where} is not installed ({photo.install})")


def test_build_two_photos(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _need("stuff")
    _need("apc2016_obj3")
    out = tmp_path / "real"
    assert real_photo_set.main(["--out", str(out), "--photos", "stuff,apc2016_obj3"]) == 0
    printed = capsys.readouterr().out
    assert "2 photos, 8 parts" in printed and "no problems" in printed
    assert validate_dataset(out) == []
    assert read_split(out, "test") == ["stuff"] and read_split(out, "train") == ["apc2016_obj3"]
    masks, _ = read_masks(out, "stuff")
    assert masks.shape == (6, 480, 640)
    # the ball (power) around its centre, the coin (pinch) and nothing of them elsewhere
    assert masks[class_index("power"), 186, 396] and not masks[class_index("pinch"), 186, 396]
    assert masks[class_index("pinch"), 307, 210]
    assert not masks[:, 470, 600].any()
    # labelme's own polygons through the label map: the tennis ball is power and precision
    masks, _ = read_masks(out, "apc2016_obj3")
    ball = masks[class_index("power")]
    assert ball.sum() > 1000 and np.all(masks[class_index("precision")][ball])
    labels = load_json((out / "labels" / "apc2016_obj3.json").read_bytes(), source=out)
    assert {s["description"] for s in labels["shapes"]} == {
        "kong_air_dog_squeakair_tennis_ball",
        "mead_index_cards",
        "highland_6539_self_stick_notes",
    }


def test_missing_package_names_its_install_command(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "labels").mkdir()
    index = {
        "version": 1,
        "photos": [
            {
                "id": "gone",
                "file": str(tmp_path / "absent" / "photo.jpg"),
                "install": "apt-get install -y some-doc",
                "licence": "CC0",
                "split": "train",
            }
        ],
    }
    (tmp_path / "index.yaml").write_text(yaml.safe_dump(index))
    argv = ["--out", str(tmp_path / "out"), "--index", str(tmp_path / "index.yaml")]
    assert real_photo_set.main(argv) == 1
    err = capsys.readouterr().err
    assert (
        f"left out gone: {tmp_path / 'absent' / 'photo.jpg'} not found (apt-get install -y some-doc)"
        in err
    )
    assert "error: no photo of the index is installed here" in err
    assert not (tmp_path / "out").exists()


def test_bad_index_is_one_error_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "index.yaml").write_text("photos:\n  - {id: a, file: x.png}\n")
    argv = ["--out", str(tmp_path / "out"), "--index", str(tmp_path / "index.yaml")]
    assert real_photo_set.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "photo 0: missing install, licence, split" in err


def test_assist_on_real_photos_mode(tmp_path: Path) -> None:
    """`bench/assist_priors.py --real` on a one-photo index: two touching parts of one colour,
    hand polygons, a tiny checkpoint's maps; every method gets a row, the scribble finds both."""
    from tests.tiny_data import make_checkpoint

    assist_priors = load_bench("assist_priors")

    rng = np.random.default_rng(0)
    image = rng.normal(120, 6, (120, 160, 3))
    image[30:90, 40:80] = (200, 40, 40)  # the body
    image[40:80, 80:120] = (200, 40, 40)  # the lid beside it, same colour
    write_png(tmp_path / "photo.png", np.clip(image, 0, 255).astype(np.uint8))
    (tmp_path / "labels").mkdir()
    shapes = [
        {"label": "large_wrap", "points": [[40, 30], [79, 30], [79, 89], [40, 89]],
         "group_id": 0, "description": "body", "shape_type": "polygon", "flags": {}},
        {"label": "pinch", "points": [[80, 40], [119, 40], [119, 79], [80, 79]],
         "group_id": 1, "description": "lid", "shape_type": "polygon", "flags": {}},
    ]  # fmt: skip
    doc = {"version": "5.5.0", "flags": {}, "shapes": shapes, "imagePath": "../images/p.png",
           "imageData": None, "imageHeight": 120, "imageWidth": 160}  # fmt: skip
    (tmp_path / "labels" / "p.json").write_text(json.dumps(doc))
    index = {
        "photos": [{"id": "p", "file": str(tmp_path / "photo.png"), "install": "-",
                    "licence": "CC0", "split": "test"}],
        "assist": [{"photo": "p", "part": "body", "neighbour": "lid"},
                   {"photo": "p", "part": "lid", "neighbour": "body"}],
    }  # fmt: skip
    (tmp_path / "index.yaml").write_text(yaml.safe_dump(index))
    make_checkpoint(tmp_path / "ck.pt")
    out = tmp_path / "table.txt"
    argv = [
        "--real",
        "--checkpoint",
        str(tmp_path / "ck.pt"),
        "--index",
        str(tmp_path / "index.yaml"),
    ]
    assert assist_priors.main([*argv, "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0].startswith("$ python bench/assist_priors.py --real --checkpoint")
    assert lines[1].startswith("# checkpoint sha256 ")
    header, rows, mean = lines[2].split(), [r.split() for r in lines[3:5]], lines[5].split()
    assert header == ["frame", "part", "map", "of", "map", "peak", "box", "box+click", "map",
                      "map+grabcut", "scribble"]  # fmt: skip
    assert [r[:3] for r in rows] == [["p", "body", "large_wrap"], ["p", "lid", "pinch"]]
    assert all(float(r[-1]) > 0.9 for r in rows)  # the scribble keeps GrabCut on each part
    assert mean[:3] == ["mean", "2", "parts"] and len(mean) == 8


def test_parts_group_shapes_by_group_id() -> None:
    shape = {"points": [[0, 0], [1, 0], [1, 1]], "shape_type": "polygon", "flags": {}}
    doc = {
        "shapes": [
            {**shape, "label": "power", "group_id": 3, "description": "ball"},
            {**shape, "label": "pinch", "group_id": None, "description": "coin"},
            {**shape, "label": "precision", "group_id": 3, "description": "ball"},
            {**shape, "label": "pinch", "description": "coin"},
        ]
    }
    found = real_photo_set.parts(doc)
    assert [(p.key, p.description, p.shapes) for p in found] == [
        ("group 3", "ball", (0, 2)),
        ("shape 1", "coin", (1,)),
        ("shape 3", "coin", (3,)),
    ]
    assert found[0].grasp_types == {"power", "precision"}
