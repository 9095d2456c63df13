"""One attempt: a known good grasp holds the soup can, the same grasp in the air fails, the strict push
test, the guarded stand-off, hand pre-shapes that hold."""

import dataclasses
import math

import numpy as np
import pytest

from gtd.objects import OBJECTS
from sim_check.grasp.attempt import (
    SETTLE_WINDOW,
    AttemptConfig,
    dgb_test,
    execute,
    push_test,
    settled,
    strict_test,
    with_quality,
)
from sim_check.grasp.baseline import OFFSET
from sim_check.grasp.geometry import grasp_at, palm_frame
from sim_check.grasp.hands import get_hand
from sim_check.grasp.preshapes import TOUCH, wrap_offsets
from sim_check.grasp.scene import TrialRenderer, TrialScene, trial_camera
from sim_check.grasp.search import PlanResult, confirm_strict
from tests.sim_check.grasp.grasps import HAS_SHADOW, SOUP_R, side_grasp


@pytest.mark.parametrize(
    "hand_name",
    [
        pytest.param(
            "shadow", marks=pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
        ),
        "gripper",
    ],
)
def test_known_good_grasp_lifts_the_soup_can_and_the_same_grasp_in_the_air_fails(hand_name):
    scene = TrialScene(get_hand(hand_name), OBJECTS["tomato_soup_can"])
    good = execute(scene, side_grasp(hand_name))
    assert good.success
    assert good.rise > 0.08
    assert good.contacts >= 2
    assert math.isnan(good.fc_margin)  # rated where a ranking or the report needs it
    rated = with_quality(good)
    assert rated.fc_margin > 0 and rated.epsilon > 0
    assert with_quality(rated) is rated
    assert np.all(scene.data.warning.number == 0)
    # 12 cm higher the hand closes on nothing above the 10 cm can
    air = execute(scene, side_grasp(hand_name, shift=(0.0, 0.0, 0.12)))
    assert not air.success
    assert air.contacts == 0 and air.rise < 0.01
    assert air.grip is None and math.isnan(with_quality(air).fc_margin)


def test_the_strict_push_test_separates_a_firm_grasp_from_one_that_slips():
    """The gripper's side grasp on the soup can holds against half the can's weight in every
    direction, but twice the weight pushes the can 2 cm along the jaws: lifted and held (the
    paper's test), yet not strict."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    res = execute(scene, side_grasp("gripper"), config=AttemptConfig(push_k=0.5))
    assert res.success and res.strict
    assert res.moved < 0.02 and res.turned < math.radians(15)
    assert not np.any(scene.data.xfrc_applied)  # the force is taken off afterwards
    weak = execute(scene, side_grasp("gripper"), config=AttemptConfig(push_k=2.0))
    assert weak.success and not weak.strict
    assert weak.moved >= 0.02 or weak.turned >= math.radians(15)
    # not held: no strict test, nothing measured
    air = execute(scene, side_grasp("gripper", shift=(0.0, 0.0, 0.12)))
    assert not air.strict and math.isnan(air.moved)


def test_push_test_runs_every_direction_when_held_and_stops_at_the_first_slip():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    execute(scene, side_grasp("gripper"), strict=False)
    held, moved, _, steps = push_test(scene, config=AttemptConfig(push_s=0.1, push_k=0.5))
    assert held and steps == 6 * 50 and moved < 0.02
    execute(scene, side_grasp("gripper"), strict=False)
    held, moved, _, steps = push_test(scene, config=AttemptConfig(push_k=2.0))
    assert not held and steps < 6 * 500 and moved >= 0.02


def test_a_push_direction_ends_early_only_when_the_drift_cannot_reach_the_limits():
    limits = {"move": 0.02, "turn": math.radians(15)}
    still = (0.0, 0.0)
    # 0.1 mm per window, 1000 steps left: at twice the rate 4 mm more, 9 mm in all
    assert settled((1e-4, 1e-4), still, 0.005, 0.0, 1000, **limits)
    assert not settled((1e-4, 1e-4), still, 0.017, 0.0, 1000, **limits)  # 21 mm: it might slip
    assert not settled(still, (0.0, math.radians(0.5)), 0.0, math.radians(5), 1000, **limits)
    assert settled(still, still, 0.019, math.radians(14), 10 * SETTLE_WINDOW, **limits)
    # a drift that grows is a slip speeding up, however far from the limits
    assert not settled((2e-5, 1e-4), still, 0.001, 0.0, SETTLE_WINDOW, **limits)


def test_the_settled_push_test_agrees_with_the_full_one_in_fewer_steps():
    """The gripper's side grasp on the soup can: held against half its weight, both ways; slipped
    under twice its weight, both ways."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    for k, held in ((0.5, True), (2.0, False)):
        full = AttemptConfig(push_k=k, push_s=0.5, push_settle=False)
        res = execute(scene, side_grasp("gripper"), config=full, strict=False)
        a = strict_test(scene, res, config=full)
        settling = dataclasses.replace(full, push_settle=True)
        b = strict_test(scene, res, config=settling)
        assert a.strict == b.strict == held
        assert b.phase_steps["push"] <= a.phase_steps["push"]
        if held:
            assert b.phase_steps["push"] < a.phase_steps["push"] == 6 * 250
        # the executed grasp's reported test is the full one
        plan = PlanResult("prior", True, 1, 0.0, (b,), (b,))
        confirmed = confirm_strict(scene, plan, config=settling)
        assert confirmed.best is confirmed.first
        assert confirmed.best.phase_steps["push"] == a.phase_steps["push"]
        assert confirmed.best.strict == a.strict and confirmed.best.moved == a.moved


def test_the_barrett_precision_preshape_straddles_the_tuna_cans_rim_from_above():
    """Fingers opened and straight, the tips pass the 8.5 cm rim and close on the mantle; curled
    (the old pre-shape) they landed on the lid and the can stayed on the table."""
    hand = get_hand("barrett")
    scene = TrialScene(hand, OBJECTS["tuna_fish_can"])
    top = scene.object_pos() + np.array([0.0, 0.0, 0.033])
    rot = palm_frame(np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    grasp = grasp_at("precision", top, rot, hand.preshape("precision").offset)
    result = execute(scene, grasp, strict=False)
    assert result.success, result.cause


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_the_shadow_rim_grasp_squeezes_by_an_angle_and_withstands_the_push():
    """From the flexed rim pose, 0.15 of the closing range is 0.07 rad of squeeze: the can
    turned or moved out of that grip under the strict test's push, and holds with 1.2 rad."""
    hand = get_hand("shadow")
    # a known pose that holds (the palm 5.6 cm above the lid's centre, which lies 4.75 cm up the
    # palm and 4.25 cm towards the thumb): fixed here, a single pose is not what the pre-shape
    # rules are for
    pre = dataclasses.replace(hand.preshape("precision"), offset=0.056, shift=0.0475, side=-0.0425)
    weak = dataclasses.replace(hand.preshape("precision"), squeeze=None)
    loose = dataclasses.replace(hand, preshapes={**hand.preshapes, "precision": weak})
    for h, cause in ((hand, "held"), (loose, "strict")):
        scene = TrialScene(h, OBJECTS["tuna_fish_can"])
        top = scene.object_pos() + np.array([0.0, 0.0, 0.033])
        rot = palm_frame(np.array([0.0, 0.0, -1.0]), np.array([1.0, 1.0, 0.0]))
        res = execute(scene, grasp_at("precision", top, rot, pre.offset, pre.shift, pre.side))
        assert res.cause == cause, (res.moved, res.turned)


def test_the_shadow_large_wrap_holds_the_tall_can_on_its_raised_thumb():
    """At the chips can's middle the fingertips push the can towards the wrist: the raised thumb
    stops it and the grasp withstands the push; with the thumb opposed and flat (the power
    pre-shape's open pose) the thumb meets the can on the approach and the can is not held."""
    hand = get_hand("shadow")
    pre = hand.preshape("large_wrap")
    flat = dataclasses.replace(pre, ctrl=hand.preshape("power").ctrl)
    shift, side = wrap_offsets(hand, "large_wrap", 0.0375)  # the chips can's radius
    pre = dataclasses.replace(pre, offset=TOUCH, shift=shift, side=side)
    opposed = dataclasses.replace(hand, preshapes={**hand.preshapes, "large_wrap": flat})
    for h, held in ((hand, True), (opposed, False)):
        scene = TrialScene(h, OBJECTS["chips_can"])
        middle = scene.object_pos() + np.array([0.0375, 0.0, 0.123])
        rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
        res = execute(scene, grasp_at("large_wrap", middle, rot, pre.offset, pre.shift, pre.side))
        assert (res.cause == "held") == held, (res.cause, res.moved, res.turned)


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_the_baseline_stand_off_approaches_to_the_first_touch():
    """The baseline's palm starts 7 cm off the surface and moves in until it touches; the same
    pose without the guarded move closes the fingers on nothing."""
    scene = TrialScene(get_hand("shadow"), OBJECTS["tomato_soup_can"])
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    point = np.array([SOUP_R, 0.0, 0.05])
    guarded = grasp_at("power", point, rot, OFFSET, guarded=True)
    fixed = grasp_at("power", point, rot, OFFSET)
    assert fixed.target is None and np.allclose(guarded.target, point)
    touching = []

    def approached(phase: str) -> None:
        if phase == "approached":
            touching.append(len(scene.contacts()["forces"]))
            touching.append(float(np.linalg.norm(scene.palm_pose()[0] - point)))

    execute(scene, guarded, on_phase=approached)
    execute(scene, fixed, on_phase=approached)
    assert touching[0] > 0 and touching[1] < 0.02  # touching, the palm at the can
    assert touching[2] == 0 and touching[3] == pytest.approx(OFFSET, abs=0.005)


def test_an_attempt_keeps_the_state_at_the_end_of_each_phase():
    """Snapshots are drawn from these states: restoring the lifted one puts the can where the
    lift left it, without running the attempt again."""
    camera = trial_camera(width=64, height=48)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], camera=camera)
    res = execute(scene, side_grasp("gripper"), strict=False)
    assert set(res.phase_states) == {"approached", "squeezed", "lifted"}
    lifted_z = float(scene.object_pos()[2])
    pushed = strict_test(scene, res, config=AttemptConfig(push_k=0.5))
    assert "pushed" in pushed.phase_states and "pushed" not in res.phase_states
    scene.reset()
    renderer = TrialRenderer(scene)
    try:
        image = renderer.render_state(res.phase_states["lifted"])
    finally:
        renderer.close()
    assert image.shape == (48, 64, 3)
    # within one step's motion: the kept state is after the last step, the poses read then were
    # computed before its integration
    assert float(scene.object_pos()[2]) == pytest.approx(lifted_z, abs=1e-4)
    assert float(scene.object_pos()[2]) > 0.08


def test_dexgraspbenchs_test_from_the_held_state_in_every_direction():
    """About the weight for 2 s from the held state (10 m/s^2 x the mass), 5 cm allowed: the
    gripper's side grip on the soup can, which holds half the weight for 1 s, slides out along
    the jaws; a grasp that was not held fails; the Shadow wrap passes."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    res = execute(scene, side_grasp("gripper"), strict=False)
    assert res.success and strict_test(scene, res, config=AttemptConfig(push_k=0.5)).strict
    passed, moved, _ = dgb_test(scene, res)
    assert not passed and moved >= 0.05
    assert not np.any(scene.data.xfrc_applied)
    air = execute(scene, side_grasp("gripper", shift=(0.0, 0.0, 0.12)), strict=False)
    assert dgb_test(scene, air)[0] is False
    if HAS_SHADOW:
        scene = TrialScene(get_hand("shadow"), OBJECTS["tomato_soup_can"])
        res = execute(scene, side_grasp("shadow"), strict=False)
        passed, moved, turned = dgb_test(scene, res)
        assert passed and moved < 0.05 and turned < math.radians(15)
