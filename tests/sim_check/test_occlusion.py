"""`--occlusion`: an occluder between the camera and the target, and the covered fraction."""

import numpy as np

from gtd.objects import OBJECTS
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialRenderer, TrialScene, trial_camera
from sim_check.occlusion import OCCLUSION_BAND, covered_fraction, occluded_layout


def _build(others):
    return TrialScene(
        get_hand("gripper"), OBJECTS["tomato_soup_can"], xy=(-0.02, 0.0),
        camera=trial_camera(width=160, height=120), others=others,
    )  # fmt: skip


def test_the_occluder_covers_the_band_and_a_layout_behind_covers_nothing():
    behind = ((OBJECTS["tea_box"], (-0.14, 0.0), 0.3),)  # the camera looks from +x
    scene = _build(behind)
    renderer = TrialRenderer(scene)
    try:
        assert covered_fraction(scene, renderer) == 0.0
    finally:
        renderer.close()
    scene, covered = occluded_layout(_build, behind, np.random.default_rng(0))
    lo, hi = OCCLUSION_BAND
    assert lo - 0.05 <= covered <= hi + 0.05  # measured after the scene settled
    (x, _), (tx, _) = scene.others[0][1], scene.placement[:2]
    assert x > tx  # in front of the target, towards the camera
