"""The jaw hands' pre-shapes from measured geometry (`sim_check.grasp.jaw_rules`): the jaws
measured from the hand models, the width and approach chosen for a part, the palm placed from
both."""

import math

import numpy as np
import pytest

from gtd.taxonomy import GRASP_TYPES
from sim_check.grasp.geometry import PartGeometry
from sim_check.grasp.hands import get_hand
from sim_check.grasp.jaw_rules import CLEARANCE, TIP_CLEARANCE, choose, jaws
from sim_check.grasp.preshapes import TOUCH, fit_preshape


def part(
    axis, width: float, length: float = 0.1, height: float = 0.1, depth: float | None = None
) -> PartGeometry:
    a = np.asarray(axis, dtype=np.float64)
    top = np.array([0.0, 0.0, height])
    return PartGeometry(a / np.linalg.norm(a), length, width, height, top, depth or height)


LYING, UPRIGHT = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)


def test_the_gripper_jaws_are_measured_from_its_model():
    """parallel_gripper.xml: pads 12 cm apart centre to centre, 6 mm half thick (10.8 cm
    opening), 9 cm long from the palm contact point, closing along the palm's x."""
    jaw = jaws(get_hand("gripper"), "power")
    assert jaw.opening == pytest.approx(0.108)
    assert jaw.tip == pytest.approx(0.091)
    assert jaw.middle == pytest.approx(0.046)
    assert jaw.centre == pytest.approx((0.0, 0.0)) and jaw.angle == pytest.approx(0.0)
    assert jaw.closed < 0.0  # closed, the pads meet


def test_the_jaws_close_across_the_narrowest_size_that_fits_the_opening():
    jaw = jaws(get_hand("gripper"), "power")
    narrow = choose(jaw, part(LYING, 0.04, length=0.09, height=0.03))
    assert (narrow.size, narrow.along) == (0.04, False)
    assert narrow.opening == pytest.approx(0.04 + 2 * CLEARANCE)
    assert narrow.margin == pytest.approx(jaw.opening - 0.04)
    # wider than the opening across the axis, but short along it: closed along its length
    stubby = choose(jaw, part(LYING, 0.15, length=0.06, height=0.03))
    assert (stubby.size, stubby.along) == (0.06, True)
    fit = fit_preshape(get_hand("gripper"), "power", part(LYING, 0.15, length=0.06, height=0.03))
    assert fit.turn == pytest.approx(math.pi / 2)


def test_the_rule_never_opens_the_jaws_wider_than_the_hand_can():
    for name, t in (("gripper", "power"), ("barrett", "precision"), ("barrett", "tripod")):
        jaw = jaws(get_hand(name), t)
        for width in np.linspace(0.005, 0.25, 25):
            for axis in (LYING, UPRIGHT):
                chosen = choose(jaw, part(axis, float(width), length=0.3))
                assert 0.0 < chosen.opening <= jaw.opening


def test_a_flat_part_is_taken_from_above_with_the_tips_just_clear_of_the_table():
    hand = get_hand("gripper")
    jaw = jaws(hand, "pinch")
    domino = part(LYING, 0.025, length=0.05, height=0.01, depth=0.009)
    fit = fit_preshape(hand, "pinch", domino)
    assert fit.preshape.top_down and fit.preshape.middle
    tips = domino.height + fit.preshape.offset - jaw.tip  # palm above the top, tips below it
    assert tips == pytest.approx(TIP_CLEARANCE)


def test_an_upright_part_the_jaws_cannot_reach_halfway_down_is_taken_from_the_side():
    hand = get_hand("gripper")
    jaw = jaws(hand, "large_wrap")
    bottle = part(UPRIGHT, 0.06, length=0.2, height=0.2)
    fit = fit_preshape(hand, "large_wrap", bottle)
    assert not fit.preshape.top_down and fit.preshape.middle  # at its half height
    assert fit.preshape.offset == pytest.approx(max(jaw.middle - 0.03, TOUCH))
    assert fit.turn == pytest.approx(0.0)  # the palm's y along the axis: jaws across it
    # as tall as the jaws are long: from above, the palm just over the top
    can = fit_preshape(hand, "large_wrap", part(UPRIGHT, 0.06, length=0.1, height=0.1))
    assert can.preshape.top_down and can.preshape.offset == pytest.approx(TOUCH)


def test_every_gripper_type_follows_the_same_rule_and_without_a_part_stops_before_the_surface():
    hand = get_hand("gripper")
    p = part(LYING, 0.03, height=0.04)
    fits = {t: fit_preshape(hand, t, p) for t in GRASP_TYPES}
    assert len({(f.preshape.offset, f.preshape.top_down, f.turn) for f in fits.values()}) == 1
    blind = fit_preshape(hand, "small_wrap", None).preshape
    assert blind.offset == TOUCH and not blind.top_down


def test_the_barrett_tips_come_from_above_and_an_upright_part_is_wrapped_from_the_side():
    hand = get_hand("barrett")
    jaw = jaws(hand, "precision")
    low = part(LYING, 0.04, length=0.08, height=0.03)
    fit = fit_preshape(hand, "precision", low)
    assert fit.grasp_type == "precision" and fit.preshape.top_down
    assert low.height + fit.preshape.offset - jaw.tip == pytest.approx(TIP_CLEARANCE)
    tall = part(UPRIGHT, 0.06, length=0.3, height=0.3)
    for t in ("precision", "small_wrap"):
        side = fit_preshape(hand, t, tall)
        assert side.grasp_type == "large_wrap" and not side.preshape.top_down
        assert side.preshape.offset == TOUCH and not side.preshape.along_x
    lying = fit_preshape(hand, "small_wrap", part(LYING, 0.03, height=0.03))
    assert lying.grasp_type == "small_wrap" and lying.preshape.along_x
