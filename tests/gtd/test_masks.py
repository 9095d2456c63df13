"""Tests for gtd.masks: bit packing and polygon rasterising that keeps overlaps."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from gtd.io import read_raw, write_png
from gtd.masks import (
    class_pixel_counts,
    masks_from_shapes,
    masks_to_polygons,
    overlay_masks,
    pack_masks,
    rasterize_shape,
    unpack_masks,
)
from gtd.taxonomy import COLOURS, GRASP_TYPES, NUM_CLASSES, class_index


def _rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def _disc(cx, cy, r, h, w):
    yy, xx = np.mgrid[:h, :w]
    return (xx - cx) ** 2 + (yy - cy) ** 2 <= r * r


# --- packing -------------------------------------------------------------------------------


def test_pack_known_values():
    masks = np.zeros((NUM_CLASSES, 1, 3), bool)
    masks[0, 0, 0] = True  # large_wrap -> bit 0
    masks[3, 0, 0] = True  # pinch -> bit 3
    masks[5, 0, 1] = True  # tripod -> bit 5
    ignore = np.array([[False, True, True]])
    packed = pack_masks(masks, ignore=ignore)
    assert packed.dtype == np.uint8
    assert packed.tolist() == [[1 + 8, 32 + 128, 128]]


@settings(max_examples=60, deadline=None, database=None)
@given(
    masks=arrays(bool, st.tuples(st.just(NUM_CLASSES), st.integers(1, 6), st.integers(1, 6))),
    data=st.data(),
)
def test_pack_unpack_round_trip(masks, data):
    ignore = data.draw(arrays(bool, masks.shape[1:]))
    before_masks, before_ignore = masks.copy(), ignore.copy()
    packed = pack_masks(masks, ignore=ignore)
    np.testing.assert_array_equal(masks, before_masks)
    np.testing.assert_array_equal(ignore, before_ignore)
    assert not (packed & 0x40).any()  # bit 6 is never used
    back, back_ignore = unpack_masks(packed)
    assert back.dtype == bool and back.shape == masks.shape
    np.testing.assert_array_equal(back, masks)
    np.testing.assert_array_equal(back_ignore, ignore)


def test_masks_png_masks_round_trip(tmp_path):
    rng = np.random.default_rng(3)
    masks = rng.random((NUM_CLASSES, 9, 11)) < 0.4
    ignore = rng.random((9, 11)) < 0.2
    write_png(tmp_path / "m.png", pack_masks(masks, ignore=ignore))
    back, back_ignore = unpack_masks(read_raw(tmp_path / "m.png"))
    np.testing.assert_array_equal(back, masks)
    np.testing.assert_array_equal(back_ignore, ignore)


def test_pack_without_ignore_and_unpack_all_bits():
    assert pack_masks(np.ones((NUM_CLASSES, 2, 2), bool)).tolist() == [[63, 63], [63, 63]]
    masks, ignore = unpack_masks(np.full((1, 1), 255, np.uint8))
    assert masks.all() and ignore.all()


def test_pack_unpack_shape_errors():
    with pytest.raises(ValueError, match=r"masks must be \(6, H, W\)"):
        pack_masks(np.zeros((5, 2, 2), bool))
    with pytest.raises(ValueError, match="ignore must be"):
        pack_masks(np.zeros((6, 2, 2), bool), ignore=np.zeros((2, 3), bool))
    with pytest.raises(ValueError, match="uint8"):
        unpack_masks(np.zeros((2, 2), np.uint16))
    with pytest.raises(ValueError, match="uint8"):
        unpack_masks(np.zeros((1, 2, 2), np.uint8))


# --- rasterising ---------------------------------------------------------------------------


def test_polygon_fill_includes_the_boundary():
    # pixel centres at integer coordinates; vertices (1,1)-(4,3) cover cols 1..4 and rows 1..3
    mask = rasterize_shape(_rect(1, 1, 4, 3), height=6, width=6)
    expected = np.zeros((6, 6), bool)
    expected[1:4, 1:5] = True
    np.testing.assert_array_equal(mask, expected)
    # right triangle with legs of 5 pixels: 5 + 4 + 3 + 2 + 1 pixels
    tri = rasterize_shape(np.array([[0, 0], [4, 0], [0, 4]], float), height=6, width=6)
    assert tri.sum() == 15
    assert tri[0, :5].all() and tri[4, 0] and not tri[4, 1]


def test_overlap_kept_where_polygons_of_different_types_overlap():
    a = _rect(0, 0, 5, 3)  # 6 x 4 = 24 pixels
    b = _rect(3, 2, 8, 5)  # 6 x 4 = 24 pixels; overlap cols 3..5, rows 2..3 = 6 pixels
    shapes = [("large_wrap", a, "polygon"), ("pinch", b, "polygon")]
    masks = masks_from_shapes(shapes, height=8, width=10)
    lw, pi = class_index("large_wrap"), class_index("pinch")
    assert masks[lw].sum() == 24
    assert masks[pi].sum() == 24
    assert (masks[lw] & masks[pi]).sum() == 6
    assert masks[lw, 2:4, 3:6].all() and masks[pi, 2:4, 3:6].all()
    others = [k for k in range(NUM_CLASSES) if k not in (lw, pi)]
    assert not masks[others].any()

    # labelme's shapes_to_label paints a label map where the last shape wins
    label_map = np.zeros((8, 10), np.int64)
    for name, pts, kind in shapes:
        label_map[rasterize_shape(pts, shape_type=kind, height=8, width=10)] = class_index(name) + 1
    assert (label_map == lw + 1).sum() == 24 - 6  # the overlap is lost for large_wrap
    assert (label_map == pi + 1).sum() == 24


def test_same_type_shapes_are_ored():
    masks = masks_from_shapes(
        [("power", _rect(0, 0, 2, 2), "polygon"), ("power", _rect(1, 1, 3, 3), "polygon")],
        height=5,
        width=5,
    )
    assert masks[class_index("power")].sum() == 9 + 9 - 4


def test_rectangle_any_corner_order():
    expected = np.zeros((6, 7), bool)
    expected[1:5, 2:6] = True  # rows 1..4, cols 2..5
    for corners in ([[2, 1], [5, 4]], [[5, 4], [2, 1]], [[2, 4], [5, 1]]):
        mask = rasterize_shape(np.array(corners, float), shape_type="rectangle", height=6, width=7)
        np.testing.assert_array_equal(mask, expected)


def test_circle_centre_and_rim_point():
    # radius 2, as labelme (Pillow's ellipse of the box 3..7, outline and fill): the 5 x 5 box
    # without its corners, 25 - 4 = 21 pixels
    mask = rasterize_shape(
        np.array([[5, 5], [7, 5]], float), shape_type="circle", height=11, width=11
    )
    expected = np.zeros((11, 11), bool)
    expected[3:8, 3:8] = True
    expected[[3, 3, 7, 7], [3, 7, 3, 7]] = False
    np.testing.assert_array_equal(mask, expected)
    # a larger circle (radius 8): close to pi r^2 and inside its bounding box (+1 for rounding)
    big = rasterize_shape(
        np.array([[15, 12], [15, 20]], float), shape_type="circle", height=25, width=31
    )
    assert big[12, 15] and big[12, 7] and big[12, 23] and big[4, 15] and big[20, 15]
    assert abs(big.sum() - np.pi * 64) < 0.1 * np.pi * 64
    assert not big[:3].any() and not big[22:].any() and not big[:, :6].any()
    assert not big[:, 25:].any()


def test_huge_circle_is_quick_and_a_disc():
    # Pillow's ellipse takes a minute at this radius; the polygon stand-in stays within a pixel
    r = float(1 << 19)
    mask = rasterize_shape(
        np.array([[20.0, r + 10], [20.0, 10.0]]), shape_type="circle", height=30, width=40
    )
    yy, xx = np.mgrid[:30, :40]
    inside = np.hypot(xx - 20.0, yy - (r + 10)) <= r
    assert mask[12:].all() and not mask[:9].any()
    assert (mask ^ inside).sum() <= 40  # at most the rim row differs


def test_line_and_linestrip_are_ten_pixels_wide():
    mask = rasterize_shape(
        np.array([[5, 15], [25, 15]], float), shape_type="line", height=31, width=31
    )
    rows = np.flatnonzero(mask[:, 15])
    assert 9 <= len(rows) <= 11 and rows.min() >= 9 and rows.max() <= 21
    assert mask[15, 5:26].all()
    assert not mask[0].any() and not mask[30].any()
    strip = rasterize_shape(
        np.array([[5, 5], [25, 5], [25, 25]], float), shape_type="linestrip", height=31, width=31
    )
    assert strip[5, 5:26].all() and strip[5:26, 25].all()
    assert not strip[25, 5]  # not closed into a polygon


def test_point_and_points_are_small_discs():
    mask = rasterize_shape(np.array([[10, 10]], float), shape_type="point", height=21, width=21)
    assert mask[10, 10] and mask[10, 15] and mask[5, 10]
    assert not mask[10, 17] and not mask[3, 10] and not mask[10, 3]
    # Pillow's ellipse of the box 5..15, both ends included: about pi * 5.5^2 pixels
    assert abs(mask.sum() - np.pi * 5.5**2) < 0.05 * np.pi * 5.5**2
    many = rasterize_shape(
        np.array([[3, 3], [17, 17]], float), shape_type="points", height=21, width=21
    )
    assert many[3, 3] and many[17, 17] and not many[10, 10]


def test_unknown_shape_type_is_an_error():
    with pytest.raises(ValueError, match="cannot rasterise shape type 'ellipse'"):
        rasterize_shape(_rect(0, 0, 1, 1), shape_type="ellipse", height=3, width=3)
    with pytest.raises(ValueError, match="unknown grasp type 'mug'"):
        masks_from_shapes([("mug", _rect(0, 0, 1, 1), "polygon")], height=3, width=3)


def test_rasterise_does_not_modify_points():
    pts = np.array([[0.3, 0.7], [4.2, 0.1], [2.5, 3.9]])
    before = pts.copy()
    rasterize_shape(pts, height=5, width=5)
    masks_from_shapes([("pinch", pts, "polygon")], height=5, width=5)
    np.testing.assert_array_equal(pts, before)


# --- tracing back to polygons --------------------------------------------------------------


def _convex_masks():
    masks = np.zeros((NUM_CLASSES, 24, 32), bool)
    masks[0, 2:9, 3:13] = True  # rectangle
    masks[3] = _disc(21, 12, 6, 24, 32)  # disc
    masks[5] = _disc(8, 16, 4, 24, 32)  # smaller disc, overlapping the rectangle's type-free area
    return masks


def test_masks_to_polygons_round_trip_on_convex_shapes():
    masks = _convex_masks()
    before = masks.copy()
    polygons = masks_to_polygons(masks, epsilon=0)
    np.testing.assert_array_equal(masks, before)
    assert [name for name, _ in polygons] == ["large_wrap", "pinch", "tripod"]
    for _, pts in polygons:
        assert pts.dtype == np.float64 and pts.ndim == 2 and pts.shape[1] == 2 and len(pts) >= 3
    # contours pass through boundary pixel centres and filling includes the boundary: exact
    back = masks_from_shapes([(n, p, "polygon") for n, p in polygons], height=24, width=32)
    np.testing.assert_array_equal(back, masks)


def test_masks_to_polygons_simplified_stays_close():
    masks = _convex_masks()
    polygons = masks_to_polygons(masks)  # default epsilon 1 pixel
    back = masks_from_shapes([(n, p, "polygon") for n, p in polygons], height=24, width=32)
    np.testing.assert_array_equal(back[0], masks[0])  # a rectangle survives exactly
    for k in (3, 5):
        iou = (back[k] & masks[k]).sum() / (back[k] | masks[k]).sum()
        assert iou > 0.8
        assert (back[k] ^ masks[k]).sum() <= 10
    rect = next(p for n, p in polygons if n == "large_wrap")
    assert sorted(map(tuple, rect.tolist())) == [(3, 2), (3, 8), (12, 2), (12, 8)]


def test_masks_to_polygons_keeps_holes_and_drops_specks():
    masks = np.zeros((NUM_CLASSES, 12, 12), bool)
    masks[1, 1:10, 1:10] = True
    masks[1, 4:7, 4:7] = False  # a 3x3 hole
    masks[2, 11, 11] = True  # one pixel: area 0 < min_area
    polygons = masks_to_polygons(masks, epsilon=0)
    assert [n for n, _ in polygons] == ["small_wrap"]
    back = masks_from_shapes([(n, p, "polygon") for n, p in polygons], height=12, width=12)
    # the keyhole cut runs along labelled pixels here, so the round trip is exact
    np.testing.assert_array_equal(back[1], masks[1])
    filled = masks_to_polygons(masks, epsilon=0, holes=False)
    back = masks_from_shapes([(n, p, "polygon") for n, p in filled], height=12, width=12)
    assert back[1].sum() == 81


def test_class_pixel_counts_skips_ignored_pixels():
    masks = np.zeros((NUM_CLASSES, 4, 4), bool)
    masks[0, :2] = True  # 8 pixels
    masks[4, :, :1] = True  # 4 pixels
    ignore = np.zeros((4, 4), bool)
    ignore[0] = True  # removes 4 of large_wrap, 1 of precision
    counts = class_pixel_counts(masks, ignore=ignore)
    assert counts.dtype == np.int64
    assert counts.tolist() == [4, 0, 0, 0, 3, 0]
    assert class_pixel_counts(masks).tolist() == [8, 0, 0, 0, 4, 0]


def test_overlay_blends_mean_colour_of_overlapping_types():
    image = np.full((2, 2, 3), 100, np.uint8)
    masks = np.zeros((NUM_CLASSES, 2, 2), bool)
    masks[0, 0, 0] = True
    masks[[0, 3], 0, 1] = True
    before_image, before_masks = image.copy(), masks.copy()
    out = overlay_masks(image, masks, alpha=0.5)
    np.testing.assert_array_equal(image, before_image)
    np.testing.assert_array_equal(masks, before_masks)
    assert out.dtype == np.uint8 and out.shape == image.shape
    assert out[1].tolist() == image[1].tolist()  # unlabelled pixels unchanged
    expect00 = np.floor(0.5 * 100 + 0.5 * COLOURS[0].astype(float) + 0.5)
    assert out[0, 0].tolist() == expect00.astype(int).tolist()
    mean = (COLOURS[0].astype(float) + COLOURS[3]) / 2
    expect01 = np.floor(0.5 * 100 + 0.5 * mean + 0.5)
    assert out[0, 1].tolist() == expect01.astype(int).tolist()
    assert len(GRASP_TYPES) == NUM_CLASSES
