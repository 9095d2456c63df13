"""Assisted polygons (GrabCut, a grasp type's map), brush edits, the depth view and review
status, through `annotate.assist` and the server's endpoints."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from annotate import assist
from annotate.store import Preannotation
from gtd.dataset import encode_depth
from gtd.io import read_image, read_raw, write_png
from gtd.masks import rasterize_shape
from gtd.taxonomy import class_index
from tests.annotate.live_server import (
    RECT_A,
    SCENE_H,
    SCENE_W,
    FakePredictor,
    Live,
    doc,
    iou,
    scene,
    serving,
)
from tests.tiny_data import make_image_dataset

H, W = SCENE_H, SCENE_W


@pytest.fixture
def scene_root(tmp_path: Path) -> Path:
    root = make_image_dataset(tmp_path / "ds", ids=("scene",))
    image, _, _ = scene()
    write_png(root / "images" / "scene.png", image)
    return root


# ------------------------------------------------------------------ pure functions
def test_grabcut_finds_the_object_in_a_box() -> None:
    image, disc, _ = scene()
    box = assist.clip_box([25, 25, 70, 70], height=H, width=W)
    points = assist.grabcut_polygon(image, box)
    assert 3 <= len(points) <= assist.MAX_POINTS
    assert iou(points, disc) > 0.9


def test_clicks_choose_and_refine_the_object() -> None:
    image, disc, square = scene()
    both = assist.clip_box([20, 20, 125, 80], height=H, width=W)
    # No click: the largest object in the box (the disc).
    assert iou(assist.grabcut_polygon(image, both), disc) > 0.85
    # A positive click on the square picks it; a negative click on the disc drops it.
    points = assist.grabcut_polygon(image, both, positive=[(120, 55)], negative=[(60, 60)])
    assert iou(points, square) > 0.85 and iou(points, disc) < 0.05


def test_large_boxes_run_at_reduced_size_with_full_size_output() -> None:
    image, disc, _ = scene()
    big = cv2.resize(image, (W * 4, H * 4), interpolation=cv2.INTER_NEAREST)
    box = assist.clip_box([100, 100, 280, 280], height=H * 4, width=W * 4)
    points = assist.grabcut_polygon(big, box)
    small = np.asarray(points) / 4
    assert iou(small, disc) > 0.85 and np.asarray(points).max() > 200


def test_degenerate_boxes_are_refused() -> None:
    with pytest.raises(assist.AssistError, match="at least 2x2"):
        assist.clip_box([10, 10, 0, 30], height=H, width=W)
    with pytest.raises(assist.AssistError, match="at least 2x2"):
        assist.clip_box([500, 10, 30, 30], height=H, width=W)
    # The pixels the box touches, as gtd.roi.clip_roi counts them (columns 0..15, rows 0..14).
    assert assist.clip_box([-5, -5, 20.2, 20], height=H, width=W) == (0, 0, 16, 15)
    assert assist.clip_box([20, 30, -10, -10], height=H, width=W) == (10, 20, 10, 10)
    with pytest.raises(assist.AssistError, match="at least 2x2"):
        assist.clip_box([1, 2, float("nan"), 3], height=H, width=W)


def test_probs_polygon_is_the_thresholded_map_in_the_box() -> None:
    prob = np.zeros((H, W), np.float32)
    prob[30:80, 20:100] = 0.8
    points = assist.probs_polygon(prob, (40, 10, 100, 100), threshold=0.5)
    truth = np.zeros((H, W), bool)
    truth[30:80, 40:100] = True  # the map, cut to the box
    assert iou(points, truth) == 1.0
    with pytest.raises(assist.AssistError, match=r"threshold 0\.90"):
        assist.probs_polygon(prob, (40, 10, 100, 100), threshold=0.9)


def test_brush_adds_erases_and_splits() -> None:
    square = np.array([[10, 10], [40, 10], [40, 30], [10, 30]], float)
    # Erase a band through the middle: two polygons remain.
    out = assist.brush_polygons(
        square, [(3, True, np.array([[25, 0], [25, 40]]))], height=H, width=W
    )
    assert len(out) == 2
    union = rasterize_shape(out[0], height=H, width=W) | rasterize_shape(out[1], height=H, width=W)
    assert union.sum() == 31 * 21 - 7 * 21
    # Paint outwards from the edge: one larger polygon.
    out = assist.brush_polygons(
        square, [(4, False, np.array([[40, 20], [55, 20]]))], height=H, width=W
    )
    assert len(out) == 1
    grown = rasterize_shape(out[0], height=H, width=W)
    assert grown[20, 55] and grown[10, 10] and grown.sum() > 31 * 21 + 15 * 8
    # Erase everything: nothing left.
    out = assist.brush_polygons(square, [(30, True, np.array([[25, 20]]))], height=H, width=W)
    assert out == []


def test_depth_colormap_marks_unknown_black_and_near_red() -> None:
    depth = np.zeros((4, 5), np.float32)
    depth[1:] = np.linspace(0.5, 2.0, 15).reshape(3, 5)
    rgb = assist.depth_colormap(depth)
    assert rgb.shape == (4, 5, 3) and rgb.dtype == np.uint8
    assert (rgb[0] == 0).all()
    near, far = rgb[1, 0].astype(int), rgb[3, 4].astype(int)
    assert near[0] > near[2] and far[2] > far[0]


# ------------------------------------------------------------------ endpoints
def test_assist_endpoint_returns_an_editable_polygon(scene_root: Path) -> None:
    _, disc, square = scene()
    with serving(scene_root) as live:
        status, body = live.post_json("/api/assist/scene", {"box": [25, 25, 70, 70]})
        assert status == 200, body
        assert body["method"] == "grabcut" and iou(body["points"], disc) > 0.9
        status, body = live.post_json(
            "/api/assist/scene",
            {"box": [20, 20, 125, 80], "positive": [[120, 55]], "negative": [[60, 60]]},
        )
        assert status == 200 and iou(body["points"], square) > 0.85
        # The polygon saves as it is.
        obj = doc(("pinch", body["points"]), imageHeight=H, imageWidth=W)
        assert live.put_json("/api/labels/scene", obj)[0] == 200
        for bad, message in [
            ({"box": [1, 2, 3]}, "'box' must be"),
            ({"box": [1, 2, 3, "4"]}, "'box' must be"),
            ({"box": [10, 10, 50, 50], "positive": [[999, 1]]}, "outside"),
            ({"box": [10, 10, 50, 50], "type": "banana"}, "not a grasp type"),
            ({"box": [10, 10, 0, 50]}, "at least 2x2"),
        ]:
            status, body = live.post_json("/api/assist/scene", bad)
            assert status == 422 and message in body["error"], (bad, body)
        status, body = live.post_json(
            "/api/assist/scene", {"box": [10, 10, 50, 50], "type": "pinch"}
        )
        assert status == 404 and "--checkpoint" in body["error"]


def test_assist_by_type_goes_through_the_predictor(scene_root: Path) -> None:
    def pinch_here(image: np.ndarray) -> np.ndarray:
        probs = np.zeros((6, *image.shape[:2]), np.float32)
        probs[class_index("pinch"), 30:80, 20:100] = 0.8
        probs[class_index("power")] = 0.2
        return probs

    predictor = FakePredictor(pinch_here)
    with serving(
        scene_root, preannotation=Preannotation(predictor=predictor, threshold=0.5)
    ) as live:
        assert live.get_json("/api/config")[1]["assist_types"] is True
        status, body = live.post_json(
            "/api/assist/scene", {"box": [40, 10, 100, 100], "type": "pinch"}
        )
        assert status == 200 and body["method"] == "probs"
        truth = np.zeros((H, W), bool)
        truth[30:80, 40:100] = True
        assert iou(body["points"], truth) == 1.0
        status, body = live.post_json(
            "/api/assist/scene", {"box": [40, 10, 100, 100], "type": "power"}
        )
        assert status == 422 and "threshold 0.50" in body["error"]
        # With clicks the map is GrabCut's first guess: the result stays inside the box.
        status, body = live.post_json(
            "/api/assist/scene", {"box": [25, 25, 70, 70], "type": "pinch", "positive": [[60, 60]]}
        )
        assert status == 200 and np.asarray(body["points"]).min() >= 25
        assert predictor.calls == 1  # probabilities are computed once per image version


def test_a_real_checkpoint_assists_by_type(scene_root: Path, tmp_path: Path) -> None:
    import torch

    import models
    from annotate.server import load_preannotation

    torch.manual_seed(0)
    ckpt = tmp_path / "tiny.pt"
    models.save_checkpoint(
        ckpt,
        model=models.build_model("lraspp_mobilenet_v3"),
        model_name="lraspp_mobilenet_v3",
        model_kwargs={},
    )
    with serving(scene_root, preannotation=load_preannotation(ckpt, threshold=1e-9)) as live:
        status, body = live.post_json(
            "/api/assist/scene", {"box": [10, 20, 50, 40], "type": "tripod"}
        )
        assert status == 200, body
        pts = np.asarray(body["points"])
        # Every pixel of the box is positive: columns 10..59, rows 20..59.
        assert pts.min(axis=0).tolist() == [10, 20] and pts.max(axis=0).tolist() == [59, 59]


def test_brush_endpoint(live: Live) -> None:
    body = {
        "points": RECT_A,
        "strokes": [{"radius": 3, "erase": True, "path": [[25, 0], [25, 40]]}],
    }
    status, out = live.post_json("/api/brush/img_a", body)
    assert status == 200 and len(out["polygons"]) == 2
    body["strokes"] = [{"radius": 4, "erase": False, "path": [[40, 20], [55, 20]]}]
    status, out = live.post_json("/api/brush/img_a", body)
    assert status == 200 and len(out["polygons"]) == 1
    assert np.asarray(out["polygons"][0])[:, 0].max() >= 58
    for bad, message in [
        ({"points": RECT_A, "strokes": []}, "non-empty"),
        ({"points": RECT_A[:2], "strokes": body["strokes"]}, "too few"),
        ({"points": RECT_A, "strokes": [{"radius": 0, "path": [[1, 1]]}]}, "radius"),
        ({"points": RECT_A, "strokes": [{"radius": 2, "path": [[1, "x"]]}]}, "number pairs"),
        ({"points": RECT_A, "shape_type": "line", "strokes": body["strokes"]}, "not 'line'"),
    ]:
        status, out = live.post_json("/api/brush/img_a", bad)
        assert status == 422 and message in out["error"], (bad, out)


def test_depth_view_serves_a_colour_map(live: Live) -> None:
    depth = np.full((60, 80), 0.8, np.float32)
    depth[:, 40:] = 1.6
    depth[:5] = 0
    write_png(live.root / "depth" / "img_a.png", encode_depth(depth, depth_scale=0.001))
    assert live.get_json("/api/labels/img_a")[1]["depth"] is True
    assert live.get_json("/api/labels/img_b")[1]["depth"] is False
    status, data = live.request("GET", "/api/depth/img_a")
    assert status == 200 and data[:4] == b"\x89PNG"
    path = live.root / "view.png"
    path.write_bytes(data)
    rgb = read_image(path)
    assert rgb.shape == (60, 80, 3) and (rgb[:5] == 0).all()
    assert rgb[30, 10, 0] > rgb[30, 10, 2] and rgb[30, 70, 2] > rgb[30, 70, 0]
    assert live.request("GET", "/api/depth/img_b")[0] == 404
    assert read_raw(live.root / "depth" / "img_a.png").dtype == np.uint16  # untouched


def test_review_status_is_saved_in_flags_and_listed(live: Live) -> None:
    def statuses() -> dict[str, str]:
        return {x["id"]: x["status"] for x in live.get_json("/api/images")[1]["images"]}

    assert statuses() == {"img_a": "todo", "img_b": "todo", "img_c": "todo"}
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[1]["status"] == "labelled"
    status, body = live.put_json(
        "/api/labels/img_b", doc(("power", RECT_A), flags={"review": "accepted"})
    )
    assert status == 200 and body["status"] == "accepted"
    live.put_json("/api/labels/img_c", doc(flags={"review": "needs_review", "other": True}))
    assert statuses() == {"img_a": "labelled", "img_b": "accepted", "img_c": "needs_review"}
    saved = json.loads((live.root / "labels" / "img_c.json").read_text())
    assert saved["flags"] == {"review": "needs_review", "other": True}
    assert live.get_json("/api/labels/img_b")[1]["status"] == "accepted"
    status, body = live.put_json("/api/labels/img_a", doc(flags={"review": "done"}))
    assert status == 422 and "flags.review must be one of" in body["error"]
    # A label file that does not open is listed with its problem.
    (live.root / "labels" / "img_a.json").write_text("{oops")
    entry = live.get_json("/api/images")[1]["images"][0]
    assert entry["status"] == "labelled" and "invalid JSON" in entry["problem"]
