"""Tests for gtd.labelme: our strict labelme-schema reader and writer."""

import base64
import copy
import json
import math

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gtd.labelme import (
    LabelmeDoc,
    LabelmeError,
    Shape,
    check_points_in_image,
    doc_from_polygons,
    doc_masks,
    labelme_from_masks,
    parse_labelme,
    read_labelme,
    to_dict,
    write_labelme,
)
from gtd.taxonomy import GRASP_TYPES, class_index

# What labelme 5.4 writes when it saves (key order and all): every shape has "mask": null,
# `description` is a string. Plus unknown keys at both levels, as other tools add.
LABELME5_JSON = r"""{
  "version": "5.4.1",
  "flags": {"occluded": false},
  "shapes": [
    {
      "label": "large_wrap",
      "points": [[10.0, 5.0], [30.5, 5.0], [30.5, 20.25], [10.0, 20.25]],
      "group_id": null,
      "description": "mug body",
      "shape_type": "polygon",
      "flags": {},
      "mask": null,
      "annotator": "ana"
    },
    {
      "label": "small_wrap",
      "points": [[35.0, 8.0], [44.0, 18.0]],
      "group_id": 2,
      "description": "",
      "shape_type": "rectangle",
      "flags": {"handle": true},
      "mask": null
    },
    {
      "label": "pinch",
      "points": [[40.0, 30.0], [44.0, 30.0]],
      "group_id": 2,
      "description": "",
      "shape_type": "circle",
      "flags": {},
      "mask": null
    }
  ],
  "imagePath": "mug_001.jpg",
  "imageData": null,
  "imageHeight": 48,
  "imageWidth": 64,
  "reviewed_by": {"name": "bo", "date": "2024-05-01"}
}
"""

# labelme 4.x: no `description`, no `mask`.
LABELME4_JSON = """{
  "version": "4.5.13",
  "flags": {},
  "shapes": [
    {"label": "tripod", "points": [[1, 1], [6, 1], [6, 4]], "group_id": null,
     "shape_type": "polygon", "flags": {}}
  ],
  "imagePath": "a.png",
  "imageData": null,
  "imageHeight": 8,
  "imageWidth": 8
}
"""


def _valid(**shape):
    s = {"label": "pinch", "points": [[1, 1], [5, 1], [5, 4]], "shape_type": "polygon"}
    s.update(shape)
    return {"version": "5.4.1", "shapes": [s], "imageHeight": 10, "imageWidth": 10}


def test_real_labelme5_file_round_trips_to_equal_json(tmp_path):
    src = tmp_path / "mug_001.json"
    src.write_text(LABELME5_JSON, encoding="utf-8")
    doc = read_labelme(src)
    assert [s.label for s in doc.shapes] == ["large_wrap", "small_wrap", "pinch"]
    assert [s.shape_type for s in doc.shapes] == ["polygon", "rectangle", "circle"]
    assert doc.shapes[0].points.dtype == np.float64
    assert doc.shapes[0].points[2].tolist() == [30.5, 20.25]
    assert doc.shapes[0].description == "mug body"
    assert doc.shapes[1].group_id == 2 and doc.shapes[1].flags == {"handle": True}
    assert doc.shapes[0].extra == {"annotator": "ana", "mask": None}
    assert doc.extra == {"reviewed_by": {"name": "bo", "date": "2024-05-01"}}
    assert (doc.image_height, doc.image_width, doc.version) == (48, 64, "5.4.1")
    out = tmp_path / "out.json"
    write_labelme(out, doc)
    assert json.loads(out.read_text(encoding="utf-8")) == json.loads(LABELME5_JSON)
    # and once more through our own output
    again = tmp_path / "again.json"
    write_labelme(again, read_labelme(out))
    assert again.read_text(encoding="utf-8") == out.read_text(encoding="utf-8")


def test_to_dict_does_not_modify_the_document():
    doc = parse_labelme(json.loads(LABELME5_JSON))
    before = copy.deepcopy(doc)
    to_dict(doc)
    assert doc.extra == before.extra and doc.shapes[0].extra == before.shapes[0].extra
    for a, b in zip(doc.shapes, before.shapes, strict=True):
        np.testing.assert_array_equal(a.points, b.points)


def test_parse_does_not_modify_its_input():
    obj = json.loads(LABELME5_JSON)
    before = copy.deepcopy(obj)
    doc = parse_labelme(obj)
    assert obj == before
    doc.shapes[0].points[0, 0] = -5.0
    assert obj == before


def test_v4_file_without_description_is_accepted(tmp_path):
    path = tmp_path / "a.json"
    path.write_text(LABELME4_JSON, encoding="utf-8")
    doc = read_labelme(path)
    assert doc.version == "4.5.13"
    assert doc.shapes[0].description == ""
    assert doc.shapes[0].extra == {}
    out = to_dict(doc)
    original = json.loads(LABELME4_JSON)
    # written in labelme 5 form: everything of the v4 file, plus an empty description
    assert out["shapes"][0].pop("description") == ""
    assert out == original


def test_embedded_image_data(tmp_path):
    image = np.zeros((8, 8, 3), np.uint8)
    image[2:5, 3:6] = (255, 0, 0)
    ok, buf = cv2.imencode(".png", image[..., ::-1])
    assert ok
    obj = json.loads(LABELME4_JSON)
    obj["imageData"] = base64.b64encode(buf.tobytes()).decode("ascii")
    obj["imagePath"] = ""
    doc = parse_labelme(obj, source="x.json")
    assert doc.image_data == obj["imageData"]
    assert to_dict(doc)["imageData"] == obj["imageData"]
    with pytest.raises(LabelmeError, match=r"x.json: 'imageData' must be base64 text or null"):
        parse_labelme(dict(obj, imageData=5), source="x.json")


def test_windows_image_path_resolves_relative_to_the_json(tmp_path):
    obj = json.loads(LABELME4_JSON)
    obj["imagePath"] = "..\\images\\mug 1.jpg"
    json_path = tmp_path / "labels" / "mug 1.json"
    doc = parse_labelme(obj)
    assert doc.image_file(json_path) == tmp_path / "labels" / ".." / "images" / "mug 1.jpg"
    doc.image_path = "../images/b.png"
    assert doc.image_file(json_path) == tmp_path / "labels" / ".." / "images" / "b.png"
    doc.image_path = "b.png"
    assert doc.image_file(json_path) == tmp_path / "labels" / "b.png"


# --- strictness: every rule, the error naming the file and the shape -----------------------


@pytest.mark.parametrize(
    ("shape", "message"),
    [
        ({"shape_type": "ellipse"}, "shape 0: unknown shape_type 'ellipse'"),
        ({"shape_type": ["polygon"]}, "shape 0: unknown shape_type"),
        ({"points": [[1, 1], [2, 2]]}, "shape 0: polygon needs >= 3 points, got 2"),
        ({"shape_type": "rectangle"}, "shape 0: rectangle needs 2 points, got 3"),
        ({"shape_type": "circle", "points": [[1, 1]]}, "shape 0: circle needs 2 points, got 1"),
        ({"shape_type": "line"}, "shape 0: line needs 2 points, got 3"),
        ({"shape_type": "point"}, "shape 0: point needs 1 points, got 3"),
        (
            {"shape_type": "linestrip", "points": [[1, 1]]},
            "shape 0: linestrip needs >= 2 points, got 1",
        ),
        ({"points": [[1, 1], [2, float("nan")], [3, 1]]}, "shape 0: points must be finite"),
        ({"points": [[1, 1], [2, float("inf")], [3, 1]]}, "shape 0: points must be finite"),
        ({"points": [[1, 1], [2, 10**400], [3, 1]]}, "shape 0: points must be a list"),
        (
            {"points": [[1, 1, 1], [2, 2, 2], [3, 1, 1]]},
            "shape 0: points must be a list of \\[x, y\\] pairs",
        ),
        ({"points": [[1, 1], [2], [3, 1]]}, "shape 0: points must be a list"),
        ({"points": "1,1 2,2 3,3"}, "shape 0: points must be a list"),
        ({"points": None}, "shape 0: points must be a list"),
        ({"label": "mug"}, "shape 0: label 'mug' is not a grasp type"),
        ({"label": "Pinch"}, "shape 0: label 'Pinch' is not a grasp type"),
        ({"label": None}, "shape 0: label None is not a grasp type"),
        ({"group_id": "a"}, "shape 0: group_id must be an integer"),
        ({"flags": [1]}, "shape 0: flags must be an object"),
        ({"description": 3}, "shape 0: description must be a string"),
        ({"shape_type": "mask", "points": [[0, 0], [2, 2]]}, "shape 0: mask shape needs"),
        (
            {"shape_type": "mask", "points": [[0, 0], [2, 2]], "mask": "bm90IGEgcG5n"},
            "shape 0: 'mask' is not a base64 image",
        ),
    ],
)
def test_bad_shapes_name_file_and_shape(shape, message):
    with pytest.raises(LabelmeError, match=f"^labels/x.json: {message}"):
        parse_labelme(_valid(**shape), source="labels/x.json")


def test_error_names_the_index_of_the_bad_shape():
    obj = _valid()
    obj["shapes"].append(dict(obj["shapes"][0], label="tripod", shape_type="star"))
    with pytest.raises(LabelmeError, match="shape 1: unknown shape_type 'star'"):
        parse_labelme(obj, source="x.json")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"imageHeight": None}, "imageHeight/imageWidth must be positive integers"),
        ({"imageWidth": 0}, "imageHeight/imageWidth must be positive integers"),
        ({"imageWidth": 10.5}, "imageHeight/imageWidth must be positive integers"),
        ({"imageHeight": True}, "imageHeight/imageWidth must be positive integers"),
        ({"shapes": {}}, "'shapes' must be a list"),
        ({"shapes": [3]}, "shape 0: must be an object"),
        ({"imagePath": 4}, "'imagePath' must be a string"),
        ({"flags": [1]}, "'flags' must be an object"),
    ],
)
def test_bad_documents(change, message):
    with pytest.raises(LabelmeError, match=f"x.json: {message}"):
        parse_labelme(dict(_valid(), **change), source="x.json")


@pytest.mark.parametrize("key", ["shapes", "imageHeight", "imageWidth"])
def test_missing_required_keys(key):
    obj = _valid()
    del obj[key]
    with pytest.raises(LabelmeError, match=f"x.json: missing key '{key}'"):
        parse_labelme(obj, source="x.json")


def test_read_errors_name_the_file(tmp_path):
    with pytest.raises(LabelmeError, match=r"nope.json: file not found"):
        read_labelme(tmp_path / "nope.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"shapes": [\n  {"label": "pinch",,}\n]}', encoding="utf-8")
    with pytest.raises(LabelmeError, match=r"bad.json: invalid JSON at line 2 column"):
        read_labelme(bad)
    listy = tmp_path / "list.json"
    listy.write_text("[1, 2]", encoding="utf-8")
    with pytest.raises(LabelmeError, match=r"list.json: top level must be a JSON object"):
        read_labelme(listy)
    binary = tmp_path / "bin.json"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(LabelmeError, match=r"bin.json: not UTF-8"):
        read_labelme(binary)
    nan = tmp_path / "nan.json"  # Python's json accepts the NaN literal: we must still refuse it
    nan.write_text(json.dumps(_valid(points=[[1, 1], [math.nan, 2], [3, 3]])), encoding="utf-8")
    with pytest.raises(LabelmeError, match=r"nan.json: shape 0: points must be finite"):
        read_labelme(nan)


def test_points_outside_the_image_are_listed():
    # 10 pixels wide: centres 0..9, labelme's canvas reaches 10; one pixel of tolerance
    doc = parse_labelme(_valid(points=[[-1, 1], [10.0, 1], [5, 10.0]]))
    assert check_points_in_image(doc, source="x.json") == []
    doc = parse_labelme(_valid(points=[[1, 1], [11.5, 1], [5, -3]]))
    problems = check_points_in_image(doc, source="x.json")
    assert problems == ["shape 0 (pinch) has points outside the 10x10 image"]


# --- hypothesis: anything JSON-like either parses or raises LabelmeError -------------------

_json_scalars = (
    st.none()
    | st.booleans()
    | st.integers(-(2**70), 2**70)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=6)
    | st.sampled_from([*GRASP_TYPES, "polygon", "rectangle", "circle", "point", "mask"])
)
_json = st.recursive(
    _json_scalars,
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=5), inner, max_size=4)
    ),
    max_leaves=12,
)


@st.composite
def _mostly(draw, good, bad, percent_bad=15):
    """`good` most of the time, `bad` sometimes: reaches the deep checks as well as the shallow."""
    # a band in the middle: hypothesis favours the ends of a range
    return draw(bad) if 40 <= draw(st.integers(0, 99)) < 40 + percent_bad else draw(good)


_coord = st.integers(-3, 20) | st.floats(-3, 20) | st.floats() | _json_scalars
_good_points = st.lists(
    st.tuples(st.floats(0, 9), st.floats(0, 9)).map(list), min_size=1, max_size=5
)
_points = _mostly(_good_points, st.lists(st.lists(_coord, max_size=3), max_size=5) | _json, 30)
_shape_types = st.sampled_from(
    ["polygon", "rectangle", "circle", "line", "point", "linestrip", "points", "mask"]
)
_shape = st.fixed_dictionaries(
    {"label": _mostly(st.sampled_from(GRASP_TYPES), _json), "points": _points},
    optional={
        "shape_type": _mostly(_shape_types, _json),
        "group_id": _mostly(st.none() | st.integers(0, 5), _json),
        "flags": _mostly(st.just({}), _json),
        "description": _mostly(st.just(""), _json),
        "mask": st.none() | st.just("iVBORw0KGgo=") | _json,
        "extra_key": _json,
    },
)
_size = _mostly(st.integers(1, 30), st.integers(-1, 0) | _json, 5)
_doc = st.fixed_dictionaries(
    {
        "shapes": _mostly(st.lists(_shape, max_size=3), _json, 5),
        "imageHeight": _size,
        "imageWidth": _size,
    },
    optional={
        "version": _mostly(st.just("5.4.1"), _json),
        "flags": _mostly(st.just({}), _json),
        "imagePath": _mostly(st.text(max_size=5), _json),
        "imageData": _mostly(st.none(), _json),
        "other": _json,
    },
)


def _drop_required(obj):
    return {k: v for k, v in obj.items() if k != "imageWidth"}


@settings(
    max_examples=100, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow]
)
@given(obj=_doc | _doc.map(_drop_required) | _json)
def test_random_json_parses_or_raises_our_error(obj):
    before = copy.deepcopy(obj) if not _has_nan(obj) else None
    try:
        doc = parse_labelme(obj, source="fuzz.json")
    except LabelmeError as e:
        assert str(e).startswith("fuzz.json: ")
    else:
        assert isinstance(doc, LabelmeDoc)
        for s in doc.shapes:
            assert s.label in GRASP_TYPES
            assert s.points.ndim == 2 and s.points.shape[1] == 2
            assert np.isfinite(s.points).all()
        # and it is written back to a document that reads the same
        text = json.dumps(to_dict(doc))
        assert json.dumps(to_dict(parse_labelme(json.loads(text)))) == text
    if before is not None:
        assert obj == before


def _has_nan(obj):
    if isinstance(obj, float):
        return obj != obj
    if isinstance(obj, list):
        return any(_has_nan(v) for v in obj)
    if isinstance(obj, dict):
        return any(_has_nan(v) for v in obj.values())
    return False


# --- rasterising documents ------------------------------------------------------------------


def test_doc_masks_keep_overlaps_of_every_shape_type():
    doc = parse_labelme(json.loads(LABELME5_JSON))
    masks = doc_masks(doc)
    assert masks.shape == (6, 48, 64) and masks.dtype == bool
    lw, sw, pi = (class_index(n) for n in ("large_wrap", "small_wrap", "pinch"))
    # polygon (10, 5)-(30.5, 20.25): as labelme (Pillow), the pixels whose centres lie inside or
    # on the outline, cols 10..30 and rows 5..20
    assert masks[lw].sum() == 21 * 16
    # rectangle (35, 8)-(44, 18): cols 35..44, rows 8..18; circle radius 4 around (40, 30)
    assert masks[sw].sum() == 10 * 11
    assert masks[pi, 30, 36] and masks[pi, 30, 44] and not masks[pi, 30, 45]
    assert not masks[[1, 2, 4, 5]][:, :, :0].any()


def test_mask_shape_is_placed_at_its_first_point():
    small = np.array([[1, 0, 1], [1, 1, 0]], np.uint8) * 255
    ok, buf = cv2.imencode(".png", small)
    assert ok
    obj = _valid(
        shape_type="mask",
        points=[[4, 2], [6, 3]],
        mask=base64.b64encode(buf.tobytes()).decode("ascii"),
    )
    doc = parse_labelme(obj)
    shape = doc.shapes[0]
    assert shape.mask is not None
    np.testing.assert_array_equal(shape.mask, small > 0)
    masks = doc_masks(doc)
    expected = np.zeros((10, 10), bool)
    expected[2:4, 4:7] = small > 0
    np.testing.assert_array_equal(masks[class_index("pinch")], expected)
    # written back as a base64 PNG that decodes to the same pixels
    back = parse_labelme(to_dict(doc))
    np.testing.assert_array_equal(back.shapes[0].mask, shape.mask)


def test_mask_shape_placement_follows_labelme():
    small = np.array([[1, 0, 1], [1, 1, 0]], np.uint8) * 255
    ok, buf = cv2.imencode(".png", small)
    assert ok
    data = base64.b64encode(buf.tobytes()).decode("ascii")

    def placed(points):
        doc = parse_labelme(_valid(shape_type="mask", points=points, mask=data))
        return doc_masks(doc)[class_index("pinch")]

    # fractional corners: the first one rounded (numpy rounds half to even), the bitmap whole
    expected = np.zeros((10, 10), bool)
    expected[2:4, 4:7] = small > 0
    np.testing.assert_array_equal(placed([[3.6, 2.4], [5.6, 3.4]]), expected)
    # integer corners span the patch, both included: a box narrower than the bitmap crops it
    cropped = np.zeros((10, 10), bool)
    cropped[2:4, 4:6] = small[:, :2] > 0
    np.testing.assert_array_equal(placed([[4, 2], [5, 3]]), cropped)


def test_doc_from_polygons_and_write_read(tmp_path):
    doc = doc_from_polygons(
        [("power", np.array([[0, 0], [3, 0], [3, 3]])), ("tripod", [[1, 1], [2, 1], [2, 2]])],
        image_path="a.png",
        height=5,
        width=6,
    )
    assert all(isinstance(s, Shape) and s.points.dtype == np.float64 for s in doc.shapes)
    write_labelme(tmp_path / "a.json", doc)
    back = read_labelme(tmp_path / "a.json")
    assert [s.label for s in back.shapes] == ["power", "tripod"]
    np.testing.assert_array_equal(doc_masks(back), doc_masks(doc))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json"]


def test_labelme_polygons_trace_the_masks():
    masks = np.zeros((len(GRASP_TYPES), 30, 40), bool)
    masks[0, 5:20, 5:25] = True
    masks[4, 10:28, 15:35] = True  # overlaps type 0
    doc = labelme_from_masks(masks, image_path="../images/x.png", extra={"note": 1})
    assert {s.label for s in doc.shapes} == {"large_wrap", "precision"}
    assert doc.extra["note"] == 1 and (doc.image_height, doc.image_width) == (30, 40)
    back = doc_masks(doc)
    for k in (0, 4):
        inter = (back[k] & masks[k]).sum()
        assert inter / (back[k] | masks[k]).sum() > 0.95
