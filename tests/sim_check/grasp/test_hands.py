"""Hands: models build, scenes step without MuJoCo warnings, the base holds, finger tables."""

import importlib.util
import sys

import mujoco
import numpy as np
import pytest

from gtd.objects import OBJECTS
from gtd.taxonomy import GRASP_TYPES
from sim_check.grasp.hands import HAND_NAMES, finger_table, fingers_for, get_hand
from sim_check.grasp.scene import TrialScene

HAS_SHADOW = importlib.util.find_spec("gymnasium_robotics") is not None
HANDS = [
    pytest.param(
        h,
        marks=pytest.mark.skipif(
            h == "shadow" and not HAS_SHADOW, reason="needs gymnasium-robotics"
        ),
    )
    for h in HAND_NAMES
]


@pytest.mark.parametrize("name", HANDS)
def test_scene_steps_without_warnings_while_fingers_close(name):
    scene = TrialScene(get_hand(name), OBJECTS["tomato_soup_can"], xy=(0.02, -0.01), yaw=0.5)
    m, d = scene.model, scene.data
    scene.reset()
    # the hand in the air beside the can, then every finger driven to full closure
    scene.place_hand(np.array([0.15, 0.0, 0.15]), np.eye(3))
    for f, ids in zip(scene.hand.fingers, scene.finger_actuators, strict=True):
        d.ctrl[ids] = f.closed
    for _ in range(300):
        mujoco.mj_step(m, d)
    assert np.all(d.warning.number == 0), d.warning.number
    assert np.isfinite(d.qpos).all()
    # gravity compensation and the weld keep the palm where it was put
    pos, _ = scene.palm_pose()
    assert np.linalg.norm(pos - [0.15, 0.0, 0.15]) < 0.005
    # the can stood still on the table meanwhile
    assert np.linalg.norm(scene.object_pos()[:2] - [0.02, -0.01]) < 1e-3


@pytest.mark.parametrize("name", HANDS)
def test_every_grasp_type_has_a_preshape_and_fingers(name):
    hand = get_hand(name)
    actuators = None
    for t in GRASP_TYPES:
        pre = hand.preshape(t)
        assert pre.fingers == fingers_for(hand, t)
        assert pre.fingers, t
        names = [a for a, _ in pre.ctrl]
        assert actuators is None or names == actuators
        actuators = names
    with pytest.raises(ValueError, match="large_wrap"):
        hand.preshape("fist")


def test_finger_tables_follow_the_taxonomy():
    if HAS_SHADOW:
        shadow = get_hand("shadow")
        assert fingers_for(shadow, "pinch") == ("thumb", "index")
        assert fingers_for(shadow, "tripod") == ("thumb", "index", "middle")
        assert len(fingers_for(shadow, "large_wrap")) == 5
    assert fingers_for(get_hand("barrett"), "pinch") == ("f3", "f1")
    assert fingers_for(get_hand("barrett"), "power") == ("f3", "f1", "f2")
    assert all(fingers_for(get_hand("gripper"), t) == ("left", "right") for t in GRASP_TYPES)
    with pytest.raises(ValueError, match="shadow"):
        get_hand("allegro")


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_shadow_is_the_wheels_model_loaded_without_importing_the_package():
    hand = get_hand("shadow")
    spec = hand.load()
    assert hand.source.endswith("reach.xml") and "gymnasium_robotics" in hand.source
    assert "gymnasium_robotics" not in sys.modules
    names = {b.name for b in spec.bodies}
    assert {"robot0:thdistal", "robot0:ffdistal", "robot0:lfdistal"} <= names


def test_finger_table_lists_every_grasp_type():
    table = finger_table(get_hand("barrett"))
    assert list(table) == list(GRASP_TYPES)
    assert table["tripod"] == ("f3", "f1", "f2")


@pytest.mark.parametrize("name", HANDS)
def test_the_palm_contact_point_lies_on_the_palm_surface_facing_out(name):
    """The site `palm_centre` (from which pre-grasp offsets are measured) sits on the palm's
    collision surface, its z axis pointing away from the palm."""
    scene = TrialScene(get_hand(name), OBJECTS["tomato_soup_can"])
    scene.reset()
    scene.place_hand(np.array([0.3, 0.3, 0.4]), np.eye(3))
    pos, rot = scene.palm_pose()
    m, d = scene.model, scene.data
    geom = np.zeros(1, dtype=np.int32)
    # from 5 mm in front of the site back along -z: the first thing hit is the palm, at 5 mm
    dist = mujoco.mj_ray(m, d, pos + 0.005 * rot[:, 2], -rot[:, 2], None, 1, -1, geom, None)
    assert scene.geom_finger[geom[0]] == -2
    assert dist == pytest.approx(0.005, abs=0.0015)
    # nothing of the palm in front of it
    front = mujoco.mj_ray(m, d, pos + 0.0005 * rot[:, 2], rot[:, 2], None, 1, -1, geom, None)
    assert front < 0 or scene.geom_finger[geom[0]] != -2
