"""`--target none`: an attempt judges whichever object its hand holds."""

import numpy as np

from gtd.objects import OBJECTS
from sim_check.grasp.baseline import plan_baseline
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene
from sim_check.grasp.search import Budget


def _scene(any_target):
    others = ((OBJECTS["apple"], (0.0, 0.12), 0.0),)
    return TrialScene(
        get_hand("gripper"), OBJECTS["tomato_soup_can"], xy=(0.0, -0.06), others=others,
        any_target=any_target,
    )  # fmt: skip


def test_focus_moves_to_the_other_object_and_reset_returns_to_the_target():
    scene = _scene(True)
    target, other = scene.bodies
    scene.reset()
    assert scene.held_index() == 0  # the parked hand touches nothing
    scene.set_focus(1)
    assert scene.object_body == other and list(scene.other_bodies) == [target]
    assert np.allclose(scene.object_pos(), scene.object_pos0)
    scene.reset()
    assert scene.focus == 0 and scene.object_body == target


def test_lifting_the_other_object_succeeds_only_without_a_target():
    runs = {}
    for any_target in (True, False):
        scene = _scene(any_target)
        runs[any_target] = plan_baseline(
            scene, rng=np.random.default_rng(0), budget=Budget(4, 1), bodies=[scene.bodies[1]]
        )
    free, given = runs[True], runs[False]
    assert free.success and free.best is not None and free.best.body == 1
    assert not given.success
    # told the target, a hand on the other object holds nothing that counts
    assert {r.cause for r in given.tried} <= {"no_contact", "other_lifted"}
