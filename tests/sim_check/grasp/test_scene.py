"""The trial scene: its camera agrees with gtd.camera, it steps without MuJoCo warnings, reset
restores the settled start, oracle masks cover the object."""

import mujoco
import numpy as np
import pytest

from gtd.objects import OBJECTS, YCB6, part_grasp_bits
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import PARK, TrialRenderer, TrialScene, oracle_masks, trial_camera


@pytest.fixture(scope="module")
def can_frame():
    """The gripper's soup-can scene and one 160x120 frame of it."""
    scene = TrialScene(
        get_hand("gripper"),
        OBJECTS["tomato_soup_can"],
        xy=(0.03, -0.02),
        yaw=0.4,
        camera=trial_camera(width=160, height=120),
    )
    renderer = TrialRenderer(scene)
    try:
        frame = renderer.render()
    finally:
        renderer.close()
    return scene, frame


def test_the_model_camera_is_the_scene_camera(can_frame):
    scene, _ = can_frame
    m, d = scene.model, scene.data
    cam = m.camera("cam").id
    pos, rot = scene.camera.pose()
    np.testing.assert_allclose(d.cam_xpos[cam], pos, atol=1e-5)
    np.testing.assert_allclose(d.cam_xmat[cam].reshape(3, 3), rot, atol=1e-5)
    assert m.cam_fovy[cam] == pytest.approx(scene.camera.fovy)


def test_backprojected_pixels_land_on_the_table_and_the_can(can_frame):
    """Table pixels back-project to z = 0, can pixels onto its mantle or lid; projecting them
    again gives the pixels back."""
    scene, frame = can_frame
    depth, geom = frame["depth"], frame["geom"]
    assert depth.shape == (120, 160) and geom.shape == (120, 160)
    rows, cols = np.nonzero(geom == scene.table_geom)
    assert rows.size > 1000
    xy = np.stack([cols, rows], axis=1)
    table = scene.camera.backproject(depth, xy)
    np.testing.assert_allclose(table[:, 2], 0.0, atol=1e-4)
    np.testing.assert_allclose(scene.camera.project(table), xy, atol=1e-6)

    rows, cols = np.nonzero(np.isin(geom, scene.object_geoms))
    assert rows.size > 100
    can = scene.camera.backproject(depth, np.stack([cols, rows], axis=1))
    centre = scene.object_pos()
    radial = np.hypot(can[:, 0] - centre[0], can[:, 1] - centre[1])
    radius = max(p.size[0] for p in scene.obj.parts)
    assert np.all(radial < radius + 2e-3)
    assert np.all((can[:, 2] > -1e-3) & (can[:, 2] < 0.12))


def test_oracle_masks_label_the_object_parts_only(can_frame):
    """Each pixel of a part carries exactly that part's grasp types; the rest carries none."""
    scene, frame = can_frame
    geom = frame["geom"]
    masks = oracle_masks(geom, scene)
    assert masks.shape == (6, 120, 160) and masks.dtype == bool
    assert not masks[:, ~np.isin(geom, scene.object_geoms)].any()
    bits = part_grasp_bits(scene.obj)
    for part, gid in zip(scene.obj.parts, scene.object_geoms, strict=True):
        on_part = geom == gid
        assert on_part.any(), part.name
        expected = np.array([bool(bits[part.name] >> k & 1) for k in range(6)])
        assert (masks[:, on_part] == expected[:, None]).all(), part.name


@pytest.mark.parametrize("name", YCB6)
def test_a_settled_scene_steps_without_warnings_and_the_object_stays(name):
    scene = TrialScene(get_hand("gripper"), OBJECTS[name], xy=(0.01, 0.02), yaw=1.0)
    m, d = scene.model, scene.data
    scene.reset()
    for _ in range(250):
        mujoco.mj_step(m, d)
    assert np.all(d.warning.number == 0), d.warning.number
    # resting on the table: settled before, so it moves less than a millimetre
    assert np.linalg.norm(scene.object_pos() - scene.object_pos0) < 1e-3
    assert scene.contacts()["table"] > 0


def test_reset_restores_the_object_pose_and_parks_the_hand():
    scene = TrialScene(get_hand("gripper"), OBJECTS["chips_can"], xy=(-0.02, 0.01), yaw=-0.3)
    m, d = scene.model, scene.data
    start = scene.state_key()
    qpos0 = d.qpos.copy()
    # knock the can over with the hand and let it fall
    scene.place_hand(scene.object_pos0 + np.array([0.0, 0.0, 0.3]), np.eye(3))
    d.qvel[:] = 0
    adr = int(m.jnt_dofadr[m.body_jntadr[scene.object_body]])
    d.qvel[adr : adr + 6] = (0.5, 0.0, 0.0, 0.0, 8.0, 0.0)
    for _ in range(200):
        mujoco.mj_step(m, d)
    assert np.linalg.norm(scene.object_pos() - scene.object_pos0) > 0.01
    scene.reset()
    np.testing.assert_array_equal(d.qpos, qpos0)
    assert scene.state_key() == start
    # object_pos0 is the body position of the last settling step, one step before qpos0
    np.testing.assert_allclose(scene.object_pos(), scene.object_pos0, atol=1e-6)
    np.testing.assert_array_equal(d.mocap_pos[scene.mocap], PARK)
    assert not d.qvel.any()


def test_place_hand_puts_the_palm_contact_point_where_asked():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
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
    a = TrialScene(hand, OBJECTS["tomato_soup_can"], xy=(0.01, 0.0), yaw=0.5)
    assert (
        a.state_key()
        == TrialScene(hand, OBJECTS["tomato_soup_can"], xy=(0.01, 0.0), yaw=0.5).state_key()
    )
    assert (
        a.state_key()
        != TrialScene(hand, OBJECTS["tomato_soup_can"], xy=(0.0, 0.01), yaw=0.5).state_key()
    )


def test_mesh_objects_collide_through_their_pieces_and_render_as_their_parts():
    """A CoACD-decomposed cup (the tune set's tea cup) on the table: it settles, its collision
    pieces carry the contact settings and touch the table, and the frame shows only its rendered
    parts, so oracle masks stay exact."""
    from gtd.object_files import load_set

    cup = next(o for o in load_set("tune") if o.name == "tea_cup")
    scene = TrialScene(
        get_hand("gripper"), cup, xy=(0.02, 0.0), yaw=0.3, camera=trial_camera(width=96, height=72)
    )
    m, d = scene.model, scene.data
    pieces = [g for g in range(m.ngeom) if m.geom(g).name.startswith("object/body/collision_")]
    assert len(pieces) == len(cup.parts[0].mesh.pieces) > 1
    assert all(m.geom_priority[g] == 1 and m.geom_condim[g] == 4 for g in pieces)
    scene.reset()
    for _ in range(200):
        mujoco.mj_step(m, d)
    assert np.all(d.warning.number == 0), d.warning.number
    assert np.linalg.norm(scene.object_pos() - scene.object_pos0) < 1e-3
    assert scene.contacts()["table"] > 0  # through the pieces: the rendered mesh has no contacts
    renderer = TrialRenderer(scene)
    try:
        frame = renderer.render()
    finally:
        renderer.close()
    body_geoms = np.flatnonzero(m.geom_bodyid == scene.object_body)
    shown = set(np.unique(frame["geom"][np.isin(frame["geom"], body_geoms)]).tolist())
    assert shown and shown <= set(scene.object_geoms.tolist())
    masks = oracle_masks(frame["geom"], scene)
    assert masks[0].any()  # the body's large wrap
