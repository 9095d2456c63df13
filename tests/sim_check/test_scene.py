"""Trial scene: camera maths against the renderer, reset to the settled start, hand placement,
contact forces, ground-truth masks."""

import math

import mujoco
import numpy as np
import pytest

from gtd.objects import OBJECTS
from gtd.taxonomy import GRASP_TYPES
from sim_check.hands import get_hand
from sim_check.scene import PARK, Camera, Scene, SceneRenderer, backproject, oracle_masks, project

SOUP = OBJECTS["tomato_soup_can"]


def test_camera_intrinsics_and_pose_look_at_the_lookat_point():
    cam = Camera(width=320, height=240, fovy=45.0)
    k = cam.intrinsics()
    assert k[0, 0] == k[1, 1] == pytest.approx(120 / math.tan(math.radians(22.5)))
    assert (k[0, 2], k[1, 2]) == (159.5, 119.5)
    pos, rot = cam.pose()
    assert np.allclose(rot.T @ rot, np.eye(3)) and np.linalg.det(rot) == pytest.approx(1.0)
    assert np.linalg.norm(pos - np.asarray(cam.lookat)) == pytest.approx(cam.distance)
    assert np.allclose(project(np.array([cam.lookat]), cam), [[159.5, 119.5]])
    # looking down at -50 degrees: the camera is above the table and its z points backwards, up
    assert pos[2] > cam.lookat[2] and rot[2, 2] > 0


def test_rendered_depth_backprojects_onto_the_object_and_projects_back():
    cam = Camera(width=320, height=240)
    scene = Scene(get_hand("gripper"), SOUP, xy=(0.02, -0.01), yaw=0.3, camera=cam)
    renderer = SceneRenderer(scene)
    try:
        frame = renderer.render()
    finally:
        renderer.close()
    body = frame["geom"] == scene.object_geoms[0]
    ys, xs = np.nonzero(body)
    pix = np.stack([xs, ys], axis=1)[:: max(1, len(xs) // 200)]
    pts = backproject(frame["depth"], pix, cam)
    assert np.isfinite(pts).all()
    # every back-projected body pixel is on the can's mantle or the top of its body
    radial = np.hypot(pts[:, 0] - 0.02, pts[:, 1] + 0.01)
    on_mantle = np.abs(radial - 0.033) < 2.5e-3
    on_top = np.abs(pts[:, 2] - 0.097) < 2.5e-3
    assert (on_mantle | on_top).all()
    assert np.allclose(project(pts, cam), pix, atol=1e-6)
    # unknown depth gives NaN
    empty = np.zeros_like(frame["depth"])
    assert np.isnan(backproject(empty, pix[:3], cam)).all()


def test_reset_returns_to_the_settled_start_whatever_was_done_to_the_scene():
    scene = Scene(get_hand("gripper"), SOUP, xy=(0.03, 0.0))
    start = scene.data.qpos.copy()
    rest = scene.object_pos()
    assert np.allclose(rest[:2], (0.03, 0.0), atol=1e-3) and np.allclose(rest, scene.object_pos0)
    # the object rests on the table: the table carries its weight
    mujoco.mj_forward(scene.model, scene.data)
    weight = SOUP.mass * 9.81
    assert scene.contacts()["table"] == pytest.approx(weight, rel=0.05)
    # knock it over and bring the hand down
    scene.data.qvel[:] = 0.0
    scene.place_hand(np.array([0.0, 0.0, 0.2]), np.eye(3))
    scene.data.xfrc_applied[scene.object_body, :3] = (5.0, 0.0, 0.0)
    for _ in range(200):
        mujoco.mj_step(scene.model, scene.data)
    assert np.linalg.norm(scene.object_pos() - rest) > 0.01
    scene.data.xfrc_applied[:] = 0.0
    scene.reset()
    assert np.allclose(scene.data.qpos, start) and np.allclose(scene.object_pos(), rest)
    assert np.allclose(scene.data.mocap_pos[scene.mocap], PARK)
    assert not np.any(scene.data.qvel)


def test_place_hand_puts_the_palm_contact_point_where_asked():
    scene = Scene(get_hand("gripper"), SOUP)
    rot = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])  # approach along -x
    target = np.array([0.1, 0.02, 0.05])
    scene.place_hand(target, rot)
    pos, got = scene.palm_pose()
    assert np.allclose(pos, target, atol=1e-9) and np.allclose(got, rot, atol=1e-9)
    # the mocap body follows, so the weld holds the hand there
    p_root, q_root = scene.root_pose_for_palm(target, rot)
    assert np.allclose(scene.data.mocap_pos[scene.mocap], p_root)
    assert np.allclose(scene.data.mocap_quat[scene.mocap], q_root)


def test_state_key_names_the_placement():
    hand = get_hand("gripper")
    a = Scene(hand, SOUP, xy=(0.01, 0.0), yaw=0.5)
    assert a.state_key() == Scene(hand, SOUP, xy=(0.01, 0.0), yaw=0.5).state_key()
    assert a.state_key() != Scene(hand, SOUP, xy=(0.0, 0.01), yaw=0.5).state_key()


def test_oracle_masks_mark_each_part_with_its_grasp_types():
    cam = Camera(width=320, height=240)
    scene = Scene(get_hand("gripper"), SOUP, camera=cam)
    renderer = SceneRenderer(scene)
    try:
        geom = renderer.render()["geom"]
    finally:
        renderer.close()
    masks = oracle_masks(geom, scene)
    assert masks.shape == (6, 240, 240 * 4 // 3) and masks.dtype == bool
    body, lid = (geom == g for g in scene.object_geoms)
    assert body.any() and lid.any()
    for k, name in enumerate(GRASP_TYPES):
        want = np.zeros_like(body)
        for part, on in zip(SOUP.parts, (body, lid), strict=True):
            if name in part.grasp_types:
                want |= on
        assert np.array_equal(masks[k], want), name
    assert not masks[:, ~(body | lid)].any()  # nothing off the can
