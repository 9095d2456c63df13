"""Pre-shapes from measured geometry: the part measured from depth and its mask, the rules that
place the palm from those measures and the hand's own kinematics."""

import dataclasses
import math

import numpy as np
import pytest

from gtd.objects import OBJECTS
from sim_check.grasp.geometry import PartGeometry, measure_part
from sim_check.grasp.hands import get_hand
from sim_check.grasp.preshapes import (
    OPEN_CLEARANCE,
    TOUCH,
    clear_open_digits,
    fit_preshape,
    reach,
    tips_fit,
    upright,
    wrap_offsets,
)
from sim_check.grasp.scene import TrialScene, start_frame, trial_camera
from tests.sim_check.grasp.grasps import HAS_SHADOW, SOUP_R

needs_shadow = pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")


def part(
    axis, width: float, length: float = 0.1, height: float = 0.1, depth: float = 0.03
) -> PartGeometry:
    a = np.asarray(axis, dtype=np.float64)
    top = np.array([0.0, 0.0, height])
    return PartGeometry(a / np.linalg.norm(a), length, width, height, top, depth)


def test_the_soup_can_measured_from_depth_and_its_mask_stands_6_6_cm_wide_10_cm_high():
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], camera=camera)
    frame = start_frame(scene)
    body = frame["geom"] == scene.object_geoms[0]
    can = measure_part(frame["depth"], body, camera)
    assert can is not None and upright(can)
    assert can.width == pytest.approx(2 * SOUP_R, abs=0.008)
    assert can.height == pytest.approx(0.097, abs=0.006)  # the body below the 2 mm lid
    assert abs(can.axis[2]) > 0.95
    assert measure_part(frame["depth"], np.zeros_like(body), camera) is None


def test_the_lying_banana_measures_long_across_the_view_and_low():
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["banana"], yaw=0.6, camera=camera)
    frame = start_frame(scene)
    banana = measure_part(frame["depth"], np.isin(frame["geom"], scene.object_geoms), camera)
    assert banana is not None and not upright(banana)
    assert banana.length > 2 * banana.width and banana.height < 0.045


@needs_shadow
def test_a_grasp_from_above_centres_the_part_where_the_digits_are_its_width_apart():
    """The tuna can's 8.5 cm lid: the closing path's pose at which thumb and fingers are 8.5 cm
    apart; the can's half height at their middle, the closing line across the part's axis."""
    hand = get_hand("shadow")
    r = reach(hand, "precision")
    gaps = np.linalg.norm(r.fingers - r.thumb, axis=1) - r.thumb_radius - r.tip_radius
    assert np.all(np.diff(gaps) < 0)  # closing brings them together
    pose = r.at_width(0.085)
    assert gaps[pose] <= 0.085 < gaps[pose - 1]
    fit = fit_preshape(hand, "precision", part((1, 0, 0), 0.085, depth=0.033))
    assert fit.grasp_type == "precision" and fit.preshape.top_down
    c = r.centre(pose)
    assert (fit.preshape.shift, fit.preshape.side) == pytest.approx((c[0], c[1]))
    assert fit.preshape.offset == pytest.approx(c[2] - 0.033 / 2)
    line = r.fingers[pose] - r.thumb[pose]
    turned = np.array([[math.cos(fit.turn), -math.sin(fit.turn)], [math.sin(fit.turn), math.cos(fit.turn)]]) @ line[:2]  # fmt: skip
    assert abs(turned[1]) < 1e-9 and turned[0] > 0  # the closing line along the palm's x: across


@needs_shadow
def test_a_part_narrower_than_the_closed_digits_is_held_along_its_length_or_pinched():
    hand = get_hand("shadow")
    r = reach(hand, "precision")
    narrow = r.min_gap - 0.005
    fit = fit_preshape(hand, "precision", part((1, 0, 0), narrow, length=narrow))
    assert fit == tips_fit(hand, "pinch", part((1, 0, 0), narrow, length=narrow))
    assert fit.grasp_type == "pinch"
    long = fit_preshape(hand, "precision", part((1, 0, 0), narrow, length=0.07))
    pose = r.at_width(0.07)
    line = r.fingers[pose] - r.thumb[pose]
    assert long.grasp_type == "precision"
    assert long.turn == pytest.approx(math.pi / 2 - math.atan2(line[1], line[0]))


@needs_shadow
def test_a_pinch_lower_than_half_the_palm_comes_from_above_a_high_one_from_the_side():
    """A 1 cm high domino: a side approach would put the palm in the table."""
    hand = get_hand("shadow")
    low = fit_preshape(hand, "pinch", part((1, 0, 0), 0.025, length=0.05, height=0.01))
    assert low.grasp_type == "precision" and low.preshape.top_down
    high = fit_preshape(hand, "pinch", part((1, 0, 0), 0.025, length=0.05, height=0.1))
    assert high.grasp_type == "pinch" and not high.preshape.top_down


@needs_shadow
def test_the_open_digits_clear_the_part_by_the_margin_or_by_as_much_as_either_can():
    """The digits' middle moves along the open thumb-to-fingers line only as far as the open
    thumb and fingers need to clear a part centred under it: not at all for a narrow part in
    the wide precision opening, to equal clearances for a part nearly as wide as the opposed
    pose's opening (whose closing-pose middle leaves the thumb 1 mm or less)."""
    hand = get_hand("shadow")

    def clearances(r, c, width):
        u = (r.fingers[0] - r.thumb[0])[:2]
        u = u / np.linalg.norm(u)
        return (
            float((c[:2] - r.thumb[0][:2]) @ u) - r.thumb_radius - width / 2,
            float((r.fingers[0][:2] - c[:2]) @ u) - r.tip_radius - width / 2,
        )

    wide = reach(hand, "precision")
    c = wide.centre(wide.at_width(0.04))
    before = c.copy()
    assert np.array_equal(clear_open_digits(wide, c, 0.04), c) and np.array_equal(c, before)
    narrow = reach(hand, "precision", opposed=0)
    width = narrow.open_gap - 0.004
    c = narrow.centre(narrow.at_width(width))
    assert min(clearances(narrow, c, width)) < 0.001
    moved = clear_open_digits(narrow, c, width)
    assert clearances(narrow, moved, width) == pytest.approx((0.002, 0.002), abs=5e-4)
    assert moved[2] == c[2]  # along the palm only, the height is the fit's
    c = narrow.centre(narrow.at_width(0.03))
    assert min(clearances(narrow, c, 0.03)) < 0.004 < max(clearances(narrow, c, 0.03))
    mid = clear_open_digits(narrow, c, 0.03, margin=0.004)
    assert min(clearances(narrow, mid, 0.03)) == pytest.approx(0.004, abs=1e-6)


@needs_shadow
def test_a_low_part_opens_with_the_narrowest_opposed_pose_it_fits_with_room_a_high_one_does_not():
    """The Shadow precision pre-shape's opposed poses: the thumb level with the closing fingers'
    middle across the palm (the other pose's stands 8 cm to the side), opening wider in turn; a
    low part opens with the narrowest that leaves `OPEN_CLEARANCE` beside it on either side
    (where the part and the object under it both fit), its offsets from that pose's kinematics."""
    hand = get_hand("shadow")
    pre = hand.preshape("precision")
    today = reach(hand, "precision")
    opposed = [reach(hand, "precision", opposed=k) for k in range(len(pre.opposed))]
    assert len(opposed) > 1 and abs(today.thumb[0][1] - today.fingers[0][1]) > 0.06
    assert all(abs(r.thumb[0][1] - r.fingers[0][1]) < 0.02 for r in opposed)
    gaps = [r.open_gap for r in opposed]
    assert gaps[0] > 0.04 and gaps == sorted(set(gaps))
    for k, r in enumerate(opposed):
        width = r.open_gap - 2 * OPEN_CLEARANCE - 0.002
        low = part((1, 0, 0), width, length=0.1, height=0.025, depth=0.02)
        fit = fit_preshape(hand, "precision", low)
        assert fit.grasp_type == "precision" and fit.preshape.ctrl == pre.opposed[k] != pre.ctrl
        c = clear_open_digits(r, r.centre(r.at_width(width)), width)
        assert (fit.preshape.shift, fit.preshape.side) == pytest.approx((c[0], c[1]))
        # a low pinch comes from above with it too; a high part opens as the other pose
        assert fit_preshape(hand, "pinch", low).preshape.ctrl == pre.opposed[k]
        high = dataclasses.replace(low, height=0.1)
        assert fit_preshape(hand, "precision", high).preshape.ctrl == pre.ctrl
        # the object under the part, as depth shows it, must fit with room too
        wider = dataclasses.replace(low, width=r.open_gap - 2 * OPEN_CLEARANCE + 0.002)
        taken = fit_preshape(hand, "precision", low, outline=wider).preshape.ctrl
        assert taken == (pre.opposed[k + 1] if k + 1 < len(gaps) else pre.ctrl)
    # a part that fits the widest opening without the room: the other pose
    wide = part((1, 0, 0), gaps[-1] - OPEN_CLEARANCE, length=0.12, height=0.025, depth=0.02)
    assert fit_preshape(hand, "precision", wide).preshape.ctrl == pre.ctrl
    assert fit_preshape(hand, "pinch", wide).preshape.ctrl != pre.opposed[-1]
    # the other hands' grasps from above have no opposed pose
    assert all(
        not p.opposed for h in ("barrett", "gripper") for p in get_hand(h).preshapes.values()
    )


@needs_shadow
def test_a_large_wrap_of_a_bar_lying_flat_comes_from_above_between_the_fingertips():
    """A jenga block lying flat (15 x 5 x 3 cm): the palm cannot face a side 3 cm high."""
    hand = get_hand("shadow")
    low = fit_preshape(hand, "large_wrap", part((1, 0, 0), 0.05, length=0.15, height=0.03))
    assert low == fit_preshape(hand, "precision", part((1, 0, 0), 0.05, length=0.15, height=0.03))
    assert low.grasp_type == "precision" and low.preshape.top_down
    high = fit_preshape(hand, "large_wrap", part((1, 0, 0), 0.05, length=0.15, height=0.1))
    assert high.grasp_type == "large_wrap" and high.preshape.rule == "wrap"
    # nothing of it fits between today's tips, but it fits the opposed thumb's: taken with it
    small = part((1, 0, 0), 0.02, length=0.03, height=0.03)
    assert max(small.width, small.length) < reach(hand, "precision").min_gap
    taken = fit_preshape(hand, "large_wrap", small)
    assert taken.grasp_type == "precision"
    assert taken.preshape.ctrl == hand.preshape("precision").opposed[0]
    # a low upright part (a 3 cm peg): the side wrap, which a grasp from above of it also takes
    peg = part((0, 0, 1), 0.015, length=0.03, height=0.03)
    assert upright(peg)
    for grasp_type in ("large_wrap", "precision", "pinch"):
        assert fit_preshape(hand, grasp_type, peg).grasp_type in ("large_wrap", "pinch")


@needs_shadow
def test_a_pinch_puts_the_parts_middle_where_thumb_and_index_are_its_width_apart():
    """The soda bottle's 2.4 cm cap: the pose of the pinch's closing path at which thumb and
    index are 2.4 cm apart; their middle half the width behind the surface point, the closing
    line across the part's axis."""
    hand = get_hand("shadow")
    r = reach(hand, "pinch")
    cap = part((0, 1, 0), 0.024, length=0.028, height=0.2)
    fit = fit_preshape(hand, "pinch", cap)
    pose = r.at_width(0.024)
    assert 0 < pose < len(r.thumb) - 1
    c = r.centre(pose)
    assert fit.grasp_type == "pinch" and not fit.preshape.top_down
    assert (fit.preshape.shift, fit.preshape.side) == pytest.approx((c[0], c[1]))
    assert fit.preshape.offset == pytest.approx(c[2] - 0.012)
    line = r.fingers[pose] - r.thumb[pose]
    turned = np.array([[math.cos(fit.turn), -math.sin(fit.turn)], [math.sin(fit.turn), math.cos(fit.turn)]]) @ line[:2]  # fmt: skip
    assert abs(turned[1]) < 1e-9 and turned[0] > 0
    # too little depth for a measure: the pinch as the hand has it
    assert tips_fit(hand, "pinch", None).preshape == hand.preshape("pinch")


@needs_shadow
def test_a_grasp_from_above_carries_the_band_its_digits_close_in_the_side_grasps_none():
    """`Fit.closing`: the thumb-to-fingers line at the fitted pose, the band the four digits
    sweep across it (wider than a fingertip, narrower than the palm) and the open hand's reach
    along it; a side wrap, a pinch from the side and the jaw hands carry none."""
    hand = get_hand("shadow")
    r = reach(hand, "precision")
    fit = fit_preshape(hand, "precision", part((1, 0, 0), 0.05, depth=0.03))
    assert fit.closing is not None
    line = r.fingers[r.at_width(0.05)] - r.thumb[r.at_width(0.05)]
    assert np.asarray(fit.closing.line) == pytest.approx(line / np.linalg.norm(line))
    assert 2 * r.tip_radius < fit.closing.band < hand.palm_width / 2
    assert fit.closing.span == pytest.approx(
        0.5 * np.linalg.norm(r.fingers[0] - r.thumb[0]) + r.tip_radius
    )
    assert fit_preshape(hand, "large_wrap", part((0, 0, 1), 0.06)).closing is None
    assert fit_preshape(hand, "pinch", part((1, 0, 0), 0.02, height=0.08)).closing is None
    assert fit_preshape(get_hand("gripper"), "precision", part((1, 0, 0), 0.05)).closing is None


@needs_shadow
def test_a_wrap_from_above_keeps_the_open_digits_level_with_the_top_and_does_not_turn():
    hand = get_hand("shadow")
    fit = fit_preshape(hand, "small_wrap", part((1, 0, 0), 0.04, length=0.09))
    c = reach(hand, "small_wrap").centre(0)
    assert fit.turn == 0.0
    assert (fit.preshape.shift, fit.preshape.side, fit.preshape.offset) == pytest.approx(tuple(c))


@needs_shadow
def test_an_upright_part_that_s_star_would_take_from_above_is_wrapped_from_its_side():
    hand = get_hand("shadow")
    fit = fit_preshape(hand, "small_wrap", part((0, 0.1, 1), 0.025, length=0.1))
    assert fit.grasp_type == "large_wrap" and not fit.preshape.top_down
    lying = fit_preshape(hand, "small_wrap", part((1, 0.1, 0), 0.025, length=0.1))
    assert lying.grasp_type == "small_wrap" and lying.preshape.top_down


@needs_shadow
def test_a_side_wrap_lies_tangent_to_the_knuckles_but_clear_of_the_raised_thumb():
    hand = get_hand("shadow")
    r = reach(hand, "large_wrap")
    for radius in (0.01, 0.02, 0.033, 0.0375, 0.05):
        fit = fit_preshape(hand, "large_wrap", part((0, 0, 1), 2 * radius))
        shift, side = wrap_offsets(hand, "large_wrap", radius)
        assert (fit.preshape.shift, fit.preshape.side) == (shift, side)
        assert fit.preshape.offset == TOUCH
        assert shift + radius >= r.knuckle_x - 1e-9  # reaches the knuckle line
        assert shift - radius >= r.thumb[0, 0] + r.thumb_radius - 1e-9  # clear of the thumb
        assert side == pytest.approx(r.digits_y)


@needs_shadow
def test_pre_shapes_without_a_rule_keep_their_own_offsets():
    hand = get_hand("shadow")
    free = [t for t in ("power", "pinch", "tripod") if hand.preshape(t).rule is None]
    assert free == ["power", "tripod"]
    lying = part((1, 0, 0), 0.03, height=0.03)
    for t in free:
        assert fit_preshape(hand, t, lying).preshape == hand.preshape(t)
    assert fit_preshape(hand, "tripod", part((0, 0, 1), 0.03)).preshape == hand.preshape("tripod")


@needs_shadow
def test_a_power_grasp_from_above_takes_an_upright_part_from_the_side():
    hand = get_hand("shadow")
    power = hand.preshape("power")
    assert power.top_down and power.centred
    fit = fit_preshape(hand, "power", part((0, 0.1, 1), 0.05, length=0.15))
    assert fit.grasp_type == "power"
    assert fit.preshape == dataclasses.replace(power, top_down=False, centred=False)
    assert fit_preshape(hand, "power", None).preshape == power
