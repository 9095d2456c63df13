"""Tests for gtd.camera: look-at and orbit poses, intrinsics, project / back-project round trip."""

import math

import mujoco
import numpy as np
import pytest

from gtd.camera import Camera, pinhole_intrinsics


def test_look_at_points_the_camera_axis_at_the_target():
    pos, target = np.array([1.0, -2.0, 1.5]), np.array([0.1, 0.2, 0.0])
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(Camera.look_at(pos, target, roll=0.3).quat, np.float64))
    forward = -rot.reshape(3, 3)[:, 2]
    np.testing.assert_allclose(forward, (target - pos) / np.linalg.norm(target - pos), atol=1e-12)
    assert math.isclose(np.linalg.det(rot.reshape(3, 3)), 1.0, rel_tol=1e-9)


def test_quat_and_rotation_agree():
    cam = Camera.look_at((0.4, 0.3, 0.6), (0.0, 0.0, 0.0), roll=-0.2)
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(cam.quat, np.float64))
    np.testing.assert_allclose(rot.reshape(3, 3), cam.rotation(), atol=1e-12)


def test_orbit_follows_mjvcamera_convention():
    """Azimuth and elevation give the viewing direction, as MuJoCo's free camera."""
    cam = Camera.orbit((0.1, 0.2, 0.0), distance=2.0, azimuth=90.0, elevation=-45.0)
    # azimuth 90: looking along +y, so the camera is on the -y side, raised by the elevation
    np.testing.assert_allclose(cam.pos, (0.1, 0.2 - math.sqrt(2), math.sqrt(2)), atol=1e-12)
    np.testing.assert_allclose(cam.project(np.array([[0.1, 0.2, 0.0]])), [[319.5, 239.5]])


def test_intrinsics_follow_fovy():
    k = pinhole_intrinsics(width=640, height=480, fovy=90.0)
    assert k["fy"] == pytest.approx(240.0) and k["fx"] == pytest.approx(240.0)
    assert (k["cx"], k["cy"]) == (319.5, 239.5)
    cam = Camera.look_at((0, -1, 1), (0, 0, 0), fovy=90.0)
    np.testing.assert_allclose(cam.matrix(), [[240, 0, 319.5], [0, 240, 239.5], [0, 0, 1]])


def test_project_and_backproject_round_trip():
    cam = Camera.look_at((0.5, -0.4, 0.7), (0.02, 0.01, 0.03), roll=0.1, width=64, height=48)
    rng = np.random.default_rng(0)
    xy = np.stack([rng.integers(0, 64, 20), rng.integers(0, 48, 20)], axis=1)
    depth = np.zeros((48, 64), np.float32)
    depth[xy[:, 1], xy[:, 0]] = rng.uniform(0.5, 1.5, 20).astype(np.float32)
    points = cam.backproject(depth, xy)
    np.testing.assert_allclose(cam.project(points), xy, atol=1e-9)
    # depth is the distance along the optical axis
    _, rot = cam.pose()
    along = (points - np.asarray(cam.pos)) @ -rot[:, 2]
    np.testing.assert_allclose(along, depth[xy[:, 1], xy[:, 0]], rtol=1e-6)


def test_backproject_marks_unknown_depth():
    cam = Camera.look_at((0.0, -1.0, 1.0), (0.0, 0.0, 0.0), width=8, height=8)
    out = cam.backproject(np.zeros((8, 8), np.float32), np.array([[3, 4], [7.4, 0.2]]))
    assert out.shape == (2, 3) and np.isnan(out).all()


def test_mjcf_camera_renders_the_same_pose():
    """A MuJoCo model built from `mjcf()` has the camera's position and orientation."""
    cam = Camera.look_at((0.3, -0.5, 0.6), (0.0, 0.0, 0.05), fovy=50.0)
    model = mujoco.MjModel.from_xml_string(
        f"<mujoco><worldbody>{cam.mjcf(name='c')}</worldbody></mujoco>"
    )
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    np.testing.assert_allclose(data.cam_xpos[0], cam.pos, atol=1e-5)
    np.testing.assert_allclose(data.cam_xmat[0].reshape(3, 3), cam.rotation(), atol=1e-5)
    assert model.cam_fovy[0] == pytest.approx(50.0)
