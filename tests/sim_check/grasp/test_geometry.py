"""Grasp geometry: palm frames, perturbations about a pivot, the closing spot, the middle move,
the part under a grasp from above (`section`)."""

import dataclasses
import math

import numpy as np
import pytest

from gtd.camera import Camera
from sim_check.grasp.baseline import OFFSET
from sim_check.grasp.geometry import (
    PartGeometry,
    grasp_at,
    palm_frame,
    palm_offsets,
    perturb,
    rotation_about,
    section,
    surface_normal,
    tilted_towards_table,
)
from tests.sim_check.grasp.grasps import SOUP_R, side_grasp


def test_palm_frame_is_a_rotation_with_z_along_the_approach_and_y_down():
    rot = palm_frame(np.array([1.0, 1.0, 0.0]), np.array([0.0, 0.2, 1.0]))
    assert np.allclose(rot.T @ rot, np.eye(3), atol=1e-12) and np.linalg.det(rot) == pytest.approx(
        1.0
    )
    assert np.allclose(rot[:, 2], np.array([1.0, 1.0, 0.0]) / math.sqrt(2))
    assert rot[2, 1] < 0
    # an axis parallel to the approach falls back to world z
    assert np.isfinite(palm_frame(np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0]))).all()


def test_perturb_pivots_about_the_surface_point():
    g = side_grasp("gripper")
    pivot = np.array([SOUP_R, 0.0, 0.05])
    same = perturb(g, pivot, d=0.0, alpha=0.0, beta=0.0, gamma=0.0)
    assert np.allclose(same.position, g.position) and np.allclose(same.rotation, g.rotation)
    turned = perturb(g, pivot, d=0.01, alpha=0.2, beta=-0.1, gamma=1.0)
    # still facing the pivot, 1 cm further away
    to_pivot = pivot - turned.position
    assert np.allclose(to_pivot / np.linalg.norm(to_pivot), turned.rotation[:, 2])
    assert np.linalg.norm(to_pivot) == pytest.approx(np.linalg.norm(pivot - g.position) + 0.01)
    assert np.allclose(rotation_about(2, 0.3) @ rotation_about(2, -0.3), np.eye(3))
    # a grasp's own open pose goes with it through the search's moves
    own = dataclasses.replace(g, ctrl=(("a", 1.0),))
    assert perturb(own, pivot, d=0.01, alpha=0.2, beta=0.0, gamma=0.0).ctrl == own.ctrl
    assert tilted_towards_table(own, pivot, 0.3).ctrl == own.ctrl
    assert perturb(g, pivot, d=0.01, alpha=0.2, beta=0.0, gamma=0.0).ctrl is None


def test_a_preshape_side_moves_the_palm_along_its_y_and_the_search_keeps_it():
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    pivot = np.array([SOUP_R, 0.0, 0.05])
    plain = grasp_at("large_wrap", pivot, rot, 0.01, 0.05)
    beside = grasp_at("large_wrap", pivot, rot, 0.01, 0.05, -0.02)
    # the closing spot (shift along x, side along y from the palm centre) faces the pivot
    np.testing.assert_allclose(beside.position - plain.position, 0.02 * rot[:, 1])
    spot = beside.position + 0.05 * rot[:, 0] - 0.02 * rot[:, 1] + 0.01 * rot[:, 2]
    np.testing.assert_allclose(spot, pivot, atol=1e-12)
    turned = perturb(beside, pivot, d=0.0, alpha=0.0, beta=0.0, gamma=math.pi)
    r = turned.rotation
    spot = turned.position + 0.05 * r[:, 0] - 0.02 * r[:, 1] + 0.01 * r[:, 2]
    np.testing.assert_allclose(spot, pivot, atol=1e-12)
    # the baseline's grasps have none
    assert palm_offsets(grasp_at("power", pivot, rot, OFFSET), pivot)[2] == 0.0


def test_surface_normal_widens_its_window_where_depth_is_sparse():
    # A plane facing the camera 10 cm away, seen only at every 7th pixel (1.2 cm apart): the
    # default 6-pixel window holds the centre point alone, the 12-pixel window its 4 neighbours.
    camera = Camera.look_at((0.0, 0.0, 0.1), (0.0, 0.001, 0.0), width=64, height=48)
    depth = np.zeros((48, 64), np.float32)
    depth[3::7, 4::7] = 0.1
    point, normal = surface_normal(depth, (32, 24), camera)
    assert abs(normal @ np.array([0.0, 0.0, 1.0])) > 0.99
    assert point[2] == pytest.approx(0.0, abs=0.002)
    lone = np.zeros_like(depth)
    lone[24, 32] = 0.1
    with pytest.raises(ValueError, match="too few depth points within 24 px"):
        surface_normal(lone, (32, 24), camera)


def finned_bar(fin_x: float) -> np.ndarray:
    """(N, 3) points of a bar 12 x 5 cm and 2.5 cm high along x, and of a fin 6 mm thick rising
    to 7.5 cm at x = `fin_x`."""
    g = np.linspace(-1.0, 1.0, 25)
    bar = np.stack(np.meshgrid(0.06 * g, 0.025 * g, [0.025]), axis=-1).reshape(-1, 3)
    fin = np.stack(np.meshgrid(fin_x + 0.003 * g, 0.02 * g, 0.025 + 0.05 * (g + 1) / 2), axis=-1)
    return np.concatenate([bar, fin.reshape(-1, 3)])


def test_section_measures_the_part_under_the_grip_where_its_top_lies_beside_it():
    """Across the bar at its middle (the closing line along y), a fin at its end lies outside
    the 2 cm band: the part there is 2.5 cm high; a fin inside the band changes nothing."""
    points = finned_bar(0.057)
    whole = PartGeometry(
        np.array([1.0, 0, 0]), 0.12, 0.05, 0.075, np.array([0.057, 0, 0.075]), 0.05
    )
    centre = np.array([0.0, 0.0, 0.075])
    before = points.copy()
    local = section(whole, points, centre, np.array([0.0, 1.0, 0.0]), band=0.02, span=0.06)
    assert local is not None
    assert local.height == pytest.approx(0.025) and local.top == pytest.approx([0, 0, 0.025])
    assert (local.axis, local.length, local.width) == (whole.axis, whole.length, whole.width)
    assert local.depth == pytest.approx(0.0, abs=1e-9)  # the bar's top is all depth shows here
    assert np.array_equal(points, before) and whole.top[2] == 0.075  # inputs unchanged
    near = finned_bar(0.01)
    assert section(whole, near, centre, np.array([0.0, 1.0, 0.0]), band=0.02, span=0.06) is None
    along = np.array([1.0, 0.0, 0.0])  # the closing line along the bar reaches the fin
    assert section(whole, points, centre, along, band=0.02, span=0.06) is None
    assert section(whole, None, centre, along, band=0.02, span=0.06) is None
