"""The support plane from depth alone, what stands on it, and VOCUS2's map kept there."""

import numpy as np
import pytest

from sim_check.vision.saliency import saliency_map
from sim_check.vision.support import (
    MIN_PIXELS,
    gate_saliency,
    on_support,
    roi_saliency,
    standing_object,
    standing_objects,
    support_plane,
)

H, W = 120, 160


def table_frame(height: float = 0.03) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth of a table seen from above at a slant (1/z affine in the pixels), a box `height`
    tall on it, and rows past its far edge where the backdrop lies 50 m away; (depth, plane,
    box mask)."""
    ys, xs = np.mgrid[0:H, 0:W].astype(np.float64)
    plane = np.array([0.0005, 0.01, 0.6])
    depth = 1.0 / (plane[0] * xs + plane[1] * ys + plane[2])
    box = np.zeros((H, W), bool)
    box[60:80, 70:100] = True
    depth[box] -= height
    depth[:12] = 50.0
    return depth.astype(np.float32), plane, box


def test_the_plane_is_found_without_intrinsics_and_only_the_box_stands_on_it():
    depth, plane, box = table_frame()
    fitted = support_plane(depth)
    assert fitted is not None
    np.testing.assert_allclose(fitted, plane, rtol=1e-3, atol=1e-6)
    mask = on_support(depth, dilate=0)
    assert mask is not None
    np.testing.assert_array_equal(mask, box)  # neither the table nor the backdrop past its edge
    grown = on_support(depth)
    assert grown[box].all() and grown[55:85, 65:105].all() and not grown[:12].any()


def test_the_object_standing_at_a_pixel_is_its_own_component_of_what_stands():
    depth, _, box = table_frame()
    other = np.zeros_like(box)
    other[90:100, 20:40] = True  # a second box, apart from the first
    depth = np.where(other, depth - 0.02, depth).astype(np.float32)
    before = depth.copy()
    np.testing.assert_array_equal(standing_object(depth, (85.2, 70.0)), box)
    np.testing.assert_array_equal(standing_object(depth, (30, 95)), other)
    np.testing.assert_array_equal(depth, before)  # not modified
    lookup = standing_objects(depth)  # one plane and one labelling for every pixel asked
    np.testing.assert_array_equal(lookup((85.2, 70.0)), box)
    np.testing.assert_array_equal(lookup((30, 95)), other)
    assert lookup((5, 40)) is None
    assert standing_object(depth, (5, 40)) is None  # the table: nothing stands there
    assert standing_object(depth, (500, 40)) is None  # off the frame
    assert standing_object(table_frame(height=0.0)[0], (85, 70)) is None


def test_gate_saliency_keeps_the_map_on_the_box_and_the_whole_map_without_one():
    depth, _, box = table_frame()
    sal = np.random.default_rng(0).random((H, W)).astype(np.float32)
    sal[2, 3] = 5.0  # the table's far edge outshines the box
    before = sal.copy()
    gated = gate_saliency(sal, depth)
    np.testing.assert_array_equal(sal, before)  # not modified
    assert gated.dtype == sal.dtype and gated[2, 3] == 0 and (gated[box] == sal[box]).all()
    flat = table_frame(height=0.0)[0]  # nothing stands on the table
    assert int(on_support(flat).sum()) < MIN_PIXELS
    np.testing.assert_array_equal(gate_saliency(sal, flat), sal)


def test_bad_inputs_are_refused_or_give_no_plane():
    with pytest.raises(ValueError, match="saliency is"):
        gate_saliency(np.zeros((4, 4), np.float32), np.ones((5, 4), np.float32))
    with pytest.raises(ValueError, match=r"depth must be \(H, W\)"):
        support_plane(np.ones((2, 3, 4)))
    assert support_plane(np.zeros((H, W), np.float32)) is None  # no depth at all
    assert on_support(np.zeros((H, W), np.float32)) is None


def test_roi_saliency_is_the_paper_s_map_or_the_gated_one_and_needs_depth_to_gate():
    depth, _, box = table_frame()
    image = np.full((H, W, 3), 120, np.uint8)
    image[box] = 200
    paper = saliency_map(image, mode="fast")
    np.testing.assert_array_equal(roi_saliency(image, None, roi_mask="none"), paper)
    np.testing.assert_array_equal(roi_saliency(image, depth), gate_saliency(paper, depth))
    with pytest.raises(ValueError, match="needs depth"):
        roi_saliency(image, None)
