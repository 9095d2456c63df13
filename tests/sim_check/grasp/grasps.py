"""Known grasps the grasp tests share: the soup can taken from its side."""

import importlib.util

import numpy as np

from sim_check.grasp.geometry import Grasp, grasp_at, palm_frame
from sim_check.grasp.hands import get_hand
from sim_check.grasp.preshapes import wrap_offsets

HAS_SHADOW = importlib.util.find_spec("gymnasium_robotics") is not None
SOUP_R = 0.033


SIDE_OFFSET = {"shadow": 0.008, "gripper": 0.03}
"""Palm-surface distance of the known good side grasp (fixed here: the pre-shapes' offsets are
tuned, and a single pose is not what they are tuned for)."""


def side_grasp(hand_name: str, shift=(0.0, 0.0, 0.0)) -> Grasp:
    """Palm facing the can's side from +x at half its height, wrapped cylinder axis vertical."""
    hand = get_hand(hand_name)
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    surface = np.array([SOUP_R, 0.0, 0.05]) + np.asarray(shift)
    pre = hand.preshape("large_wrap")
    shift, side = (
        wrap_offsets(hand, "large_wrap", SOUP_R) if pre.rule == "wrap" else (pre.shift, pre.side)
    )
    return grasp_at("large_wrap", surface, rot, SIDE_OFFSET[hand_name], shift, side)
