"""Planner: a known good grasp holds the soup can, the same grasp in the air fails, the strict push
test, the pre-filter, K held grasps ranked, pre-grasp geometry."""

import dataclasses
import importlib.util
import itertools
import math

import numpy as np
import pytest

from gtd.objects import OBJECTS
from sim_check.grasp.baseline import OFFSET
from sim_check.grasp.hands import get_hand
from sim_check.grasp.planner import (
    AttemptConfig,
    TableFilter,
    _middle_move,
    _palm_offsets,
    clear_pregrasp,
    execute,
    grasp_at,
    local_search_candidates,
    palm_frame,
    part_mask,
    perturb,
    pregrasp,
    push_test,
    region_axis,
    rotation_about,
    search,
    table_clearance,
)
from sim_check.grasp.scene import TrialScene, start_frame, trial_camera

HAS_SHADOW = importlib.util.find_spec("gymnasium_robotics") is not None
SOUP_R = 0.033


SIDE_OFFSET = {"shadow": 0.008, "gripper": 0.03}
"""Palm-surface distance of the known good side grasp (fixed here: the pre-shapes' offsets are
tuned, and a single pose is not what they are tuned for)."""


def side_grasp(hand_name: str, shift=(0.0, 0.0, 0.0)):
    """Palm facing the can's side from +x at half its height, wrapped cylinder axis vertical."""
    hand = get_hand(hand_name)
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    surface = np.array([SOUP_R, 0.0, 0.05]) + np.asarray(shift)
    pre = hand.preshape("large_wrap")
    return grasp_at("large_wrap", surface, rot, SIDE_OFFSET[hand_name], pre.shift, pre.side)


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
    assert good.fc_margin > 0 and good.epsilon > 0
    assert np.all(scene.data.warning.number == 0)
    # 12 cm higher the hand closes on nothing above the 10 cm can
    air = execute(scene, side_grasp(hand_name, shift=(0.0, 0.0, 0.12)))
    assert not air.success
    assert air.contacts == 0 and air.rise < 0.01


def test_search_stops_at_the_first_feasible_grasp_and_counts_attempts():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    air = side_grasp("gripper", shift=(0.0, 0.12, 0.0))
    good = side_grasp("gripper")
    cfg = AttemptConfig()
    res = search(scene, iter([air, air, good, good]), method="prior", max_attempts=40, config=cfg)
    assert res.success and res.attempts == 3 and len(res.tried) == 3
    assert res.best is not None and res.best.success
    # the strict test runs after the search: the plan's first-grasp time excludes it
    assert 0 < res.seconds_first < res.seconds
    res = search(scene, iter([air] * 5), method="prior", max_attempts=2, config=cfg)
    assert not res.success and res.attempts == 2 and len(res.tried) == 2
    assert np.isnan(res.seconds_first)


def test_search_goes_on_to_k_held_grasps_counting_every_attempt_and_executes_the_best():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    air = side_grasp("gripper", shift=(0.0, 0.12, 0.0))
    good = side_grasp("gripper")
    low = side_grasp("gripper", shift=(0.0, 0.0, -0.03))  # a grasp low on the can
    cfg = AttemptConfig()
    res = search(scene, iter([air, low, air, good, air]), method="prior", n_feasible=2, config=cfg)
    assert res.attempts == 2 and len(res.tried) == 4 and len(res.feasible) == 2
    assert res.first is res.tried[1]
    # ranked by (fc_margin, epsilon): the executed grasp is the better of the two
    margins = [r.fc_margin for r in res.feasible]
    assert margins == sorted(margins, reverse=True) and res.best is res.feasible[0]
    assert {id(r) for r in res.feasible} == {id(res.tried[1]), id(res.tried[3])}


def test_the_prefilter_skips_palm_into_table_poses_without_an_attempt_and_counts_its_checks():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tuna_fish_can"])
    point = np.array([0.0425, 0.0, 0.0165])
    into_table = grasp_at("precision", point, palm_frame(np.array([-1.0, 0.0, 0.0])), 0.03)
    above = grasp_at(
        "precision", np.array([0.0, 0.0, 0.033]), palm_frame(np.array([0, 0, -1.0])), 0.03
    )
    f = TableFilter(scene)
    res = search(scene, iter([into_table, into_table, above]), method="baseline", prefilter=f)
    assert len(res.tried) == 1 and res.tried[0].grasp is above
    assert (res.checks, res.rejected) == (3, 2)
    # an endless stream of rejected poses ends instead of spinning
    res = search(
        scene,
        itertools.repeat(into_table),
        method="baseline",
        prefilter=TableFilter(scene),
        max_rejected=5,
    )
    assert not res.success and res.tried == () and res.rejected == 5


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


def test_palm_frame_is_a_rotation_with_z_along_the_approach_and_y_down():
    rot = palm_frame(np.array([1.0, 1.0, 0.0]), np.array([0.0, 0.2, 1.0]))
    assert np.allclose(rot.T @ rot, np.eye(3), atol=1e-12) and np.linalg.det(rot) == pytest.approx(
        1.0
    )
    assert np.allclose(rot[:, 2], np.array([1.0, 1.0, 0.0]) / math.sqrt(2))
    assert rot[2, 1] < 0
    # an axis parallel to the approach falls back to world z
    assert np.isfinite(palm_frame(np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0]))).all()


def test_perturb_pivots_about_the_surface_point():
    g = side_grasp("gripper")
    pivot = np.array([SOUP_R, 0.0, 0.05])
    same = perturb(g, pivot, d=0.0, alpha=0.0, beta=0.0, gamma=0.0)
    assert np.allclose(same.position, g.position) and np.allclose(same.rotation, g.rotation)
    turned = perturb(g, pivot, d=0.01, alpha=0.2, beta=-0.1, gamma=1.0)
    # still facing the pivot, 1 cm further away
    to_pivot = pivot - turned.position
    assert np.allclose(to_pivot / np.linalg.norm(to_pivot), turned.rotation[:, 2])
    assert np.linalg.norm(to_pivot) == pytest.approx(np.linalg.norm(pivot - g.position) + 0.01)
    assert np.allclose(rotation_about(2, 0.3) @ rotation_about(2, -0.3), np.eye(3))


def test_a_preshape_side_moves_the_palm_along_its_y_and_the_search_keeps_it():
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    pivot = np.array([SOUP_R, 0.0, 0.05])
    plain = grasp_at("large_wrap", pivot, rot, 0.01, 0.05)
    beside = grasp_at("large_wrap", pivot, rot, 0.01, 0.05, -0.02)
    # the closing spot (shift along x, side along y from the palm centre) faces the pivot
    np.testing.assert_allclose(beside.position - plain.position, 0.02 * rot[:, 1])
    spot = beside.position + 0.05 * rot[:, 0] - 0.02 * rot[:, 1] + 0.01 * rot[:, 2]
    np.testing.assert_allclose(spot, pivot, atol=1e-12)
    turned = perturb(beside, pivot, d=0.0, alpha=0.0, beta=0.0, gamma=math.pi)
    r = turned.rotation
    spot = turned.position + 0.05 * r[:, 0] - 0.02 * r[:, 1] + 0.01 * r[:, 2]
    np.testing.assert_allclose(spot, pivot, atol=1e-12)
    # the baseline's grasps have none
    assert _palm_offsets(grasp_at("power", pivot, rot, OFFSET), pivot)[2] == 0.0


def test_along_x_lays_the_lying_banana_along_the_palms_x_otherwise_along_its_y():
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["banana"], yaw=0.6, camera=camera)
    frame = start_frame(scene)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    centre = (int(np.median(xs)), int(np.median(ys)))
    axis = region_axis(frame["depth"], body, camera)
    assert axis is not None and abs(axis[2]) < 0.3  # the banana lies on the table
    for along_x, column in ((True, 0), (False, 1)):
        grasp, _ = pregrasp(
            frame["depth"], centre, "small_wrap", camera, offset=0.01, along_x=along_x, region=body
        )
        assert abs(grasp.rotation[:, column] @ axis) > 0.9


@pytest.mark.parametrize(
    ("hand", "along"), [("shadow", False), ("barrett", True), ("gripper", False)]
)
def test_small_wraps_lie_along_the_fingers_only_where_a_thumb_presses_them_on(hand, along):
    """The gripper's jaws close along the palm's x: a thin part must lie across them (y); the
    Shadow hand takes it from above between thumb and fingers, across x as well."""
    if hand == "shadow" and not HAS_SHADOW:
        pytest.skip("needs gymnasium-robotics")
    assert get_hand(hand).preshape("small_wrap").along_x is along
    assert not any(get_hand(hand).preshape(t).along_x for t in ("large_wrap", "power"))


@pytest.mark.parametrize("hand", ["shadow", "barrett", "gripper"])
def test_every_hand_takes_a_precision_grasp_from_above_and_wraps_along_the_normal(hand):
    if hand == "shadow" and not HAS_SHADOW:
        pytest.skip("needs gymnasium-robotics")
    assert get_hand(hand).preshape("precision").top_down
    assert not any(get_hand(hand).preshape(t).top_down for t in ("large_wrap", "power"))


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


def test_part_mask_grows_a_roi_clipped_region_to_its_whole_components_only():
    mask = np.zeros((8, 12), dtype=bool)
    mask[1:4, 1:6] = True  # the part the ROI cuts
    mask[5:7, 8:11] = True  # another part, untouched by the region
    region = np.zeros_like(mask)
    region[3, 4:6] = True
    before = region.copy()
    part = part_mask(mask, region)
    assert part[1:4, 1:6].all() and not part[5:7, 8:11].any()
    assert part.sum() == 15 and np.array_equal(region, before)
    assert not part_mask(mask, np.zeros_like(mask)).any()


def test_a_top_down_pregrasp_faces_down_onto_the_parts_top_not_the_rim_normal():
    """Ω's point on the tuna can's front rim has a depth normal halfway between lid and side;
    `top_down` faces the palm straight down at the centre of the part's top instead."""
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tuna_fish_can"], camera=camera)
    frame = start_frame(scene)
    can = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(can)
    rim = (int(np.median(xs)), int(ys.max()) - 3)  # on the side, just below the front rim
    band = can & (np.arange(can.shape[0])[:, None] > ys.max() - 8)  # what a small ROI keeps
    tilted, _ = pregrasp(frame["depth"], rim, "precision", camera, offset=0.05, region=band)
    assert tilted.rotation[2, 2] > -0.95  # the normal at the rim is far from vertical
    grasp, top = pregrasp(
        frame["depth"], rim, "precision", camera, offset=0.05, top_down=True,
        region=band, part=part_mask(can, band),
    )  # fmt: skip
    assert grasp.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0])
    assert np.hypot(top[0], top[1]) < 0.01 and top[2] == pytest.approx(0.033, abs=0.003)
    assert grasp.position[2] == pytest.approx(top[2] + 0.05)


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_the_shadow_precision_preshape_lifts_the_tuna_can_by_its_rim_from_above():
    """Thumb and fingers hang below the palm on either side of the 8.5 cm can, and the local
    search around the top-down pre-grasp finds a lift within a few attempts (the old fingertip
    pre-shape, fingers straight out, lifted it from none of 350 top-down poses tried)."""
    hand = get_hand("shadow")
    pre = hand.preshape("precision")
    assert pre.top_down
    scene = TrialScene(hand, OBJECTS["tuna_fish_can"])
    top = scene.object_pos() + np.array([0.0, 0.0, 0.033])
    rot = palm_frame(np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    base = grasp_at("precision", top, rot, pre.offset, pre.shift, pre.side)
    candidates = local_search_candidates(base, top, rng=np.random.default_rng(0))
    plan = search(scene, candidates, method="prior", max_attempts=6)
    assert plan.success, [r.cause for r in plan.tried]


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_the_shadow_rim_grasp_squeezes_by_an_angle_and_withstands_the_push():
    """From the flexed rim pose, 0.15 of the closing range is 0.07 rad of squeeze: the can
    turned or moved out of that grip under the strict test's push, and holds with 1.2 rad."""
    hand = get_hand("shadow")
    pre = hand.preshape("precision")
    weak = dataclasses.replace(pre, squeeze=None)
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
    opposed = dataclasses.replace(hand, preshapes={**hand.preshapes, "large_wrap": flat})
    for h, held in ((hand, True), (opposed, False)):
        scene = TrialScene(h, OBJECTS["chips_can"])
        middle = scene.object_pos() + np.array([0.0375, 0.0, 0.123])
        rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
        res = execute(scene, grasp_at("large_wrap", middle, rot, pre.offset, pre.shift, pre.side))
        assert (res.cause == "held") == held, (res.cause, res.moved, res.turned)


def test_pregrasp_from_rendered_depth_lands_on_the_can_facing_its_side():
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], camera=camera)
    frame = start_frame(scene)
    body = frame["geom"] == scene.object_geoms[0]
    ys, xs = np.nonzero(body)
    centre = (int(np.median(xs)), int(np.median(ys)))
    grasp, point = pregrasp(frame["depth"], centre, "large_wrap", camera, offset=0.01, region=body)
    # p' lies on the mantle, the normal is horizontal and the palm axis vertical (the can's axis)
    assert math.hypot(point[0], point[1]) == pytest.approx(SOUP_R, abs=0.003)
    assert abs(grasp.rotation[2, 2]) < 0.1
    assert abs(grasp.rotation[2, 1]) > 0.95
    assert np.linalg.norm(grasp.position - point) == pytest.approx(0.01)


def test_a_middle_wrap_moves_p_to_the_parts_middle():
    """Ω's point near the soup can's top: `middle` puts the palm at the middle of the can, and
    the move goes along the part's axis to the middle of its extent from wherever the point is."""
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], camera=camera)
    frame = start_frame(scene)
    body = frame["geom"] == scene.object_geoms[0]
    # on the mantle facing the camera (at +x), 8.5 cm up the 10.1 cm can
    high = tuple(float(v) for v in camera.project(np.array([[SOUP_R, 0.0, 0.085]]))[0])
    _, near_top = pregrasp(frame["depth"], high, "large_wrap", camera, offset=0.0, region=body)
    grasp, middle = pregrasp(
        frame["depth"], high, "large_wrap", camera, offset=0.0, region=body, part=body, middle=True
    )
    assert near_top[2] > 0.07 and middle[2] == pytest.approx(0.101 / 2, abs=0.006)
    assert grasp.position == pytest.approx(middle)
    axis = np.array([0.0, 0.0, -1.0])
    rod = np.stack([np.zeros(50), np.zeros(50), np.linspace(0.0, 0.25, 50)], axis=1)
    for z in (0.23, 0.125, 0.02):
        step = _middle_move(rod, np.array([0.0, 0.0, z]), axis)
        assert step == pytest.approx([0.0, 0.0, 0.125 - z], abs=1e-9)
    assert not _middle_move(None, np.zeros(3), axis).any()


def test_clear_pregrasp_slides_a_wrap_up_before_it_tilts():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    rot = palm_frame(np.array([-1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    pivot = np.array([SOUP_R, 0.0, 0.05])
    low = grasp_at("large_wrap", pivot, rot, 0.03)

    def gap(g):
        return g.position[2] - 0.062  # clear from 6.7 cm up (clearance 5 mm)

    slid, aim = clear_pregrasp(scene, low, pivot, gap=gap, slide=0.043)
    assert slid.rotation == pytest.approx(rot) and slid.position[2] == pytest.approx(0.07)
    assert aim == pytest.approx(pivot + np.array([0.0, 0.0, 0.02]))
    tilted, _ = clear_pregrasp(scene, low, pivot, gap=gap, slide=0.01)  # too little to slide
    assert tilted.rotation[2, 2] < -0.2  # tilted towards top-down instead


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


def test_a_side_pregrasp_on_a_low_can_is_tilted_until_the_palm_clears_the_table():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tuna_fish_can"])
    point = np.array([0.0425, 0.0, 0.0165])  # the mantle of the 33 mm high can, from +x
    side = grasp_at("precision", point, palm_frame(np.array([-1.0, 0.0, 0.0])), 0.03)
    assert table_clearance(scene, side) < 0.0  # the palm would be in the table
    top = np.array([0.0, 0.0, 0.033])
    grasp, pivot = clear_pregrasp(scene, side, point, top=top)
    assert table_clearance(scene, grasp) >= 0.005
    assert grasp.rotation[2, 2] < -0.2  # approaching from higher up now
    assert np.allclose(pivot, top)  # aimed at the lid
    to_pivot = pivot - grasp.position
    assert np.allclose(to_pivot / np.linalg.norm(to_pivot), grasp.rotation[:, 2])
    # a clear pre-grasp is kept as it is
    high = grasp_at(
        "precision", np.array([0.0, 0.0, 0.033]), palm_frame(np.array([0, 0, -1.0])), 0.03
    )
    same, _ = clear_pregrasp(scene, high, np.array([0.0, 0.0, 0.033]))
    assert np.allclose(same.position, high.position) and np.allclose(same.rotation, high.rotation)


def test_local_search_tries_the_pregrasp_then_nearest_neighbours_without_repeats():
    g = side_grasp("gripper")
    pivot = np.array([SOUP_R, 0.0, 0.05])
    cands = list(local_search_candidates(g, pivot, rng=np.random.default_rng(0)))
    assert np.allclose(cands[0].position, g.position) and np.allclose(cands[0].rotation, g.rotation)
    poses = {tuple(np.round(np.concatenate([c.position, c.rotation.ravel()]), 9)) for c in cands}
    assert len(poses) == len(cands) == 2 * 5**4 - 2 * 5**3  # gamma -90 = 270 degrees once
    # nearest first: the first 9 differ from the pre-grasp by one step in one coordinate
    for c in cands[1:9]:
        angle = math.acos(np.clip((np.trace(g.rotation.T @ c.rotation) - 1) / 2, -1, 1))
        moved = np.linalg.norm(c.position - g.position)
        shifted = angle == pytest.approx(0.0, abs=1e-9) and moved == pytest.approx(0.01)
        turned = angle == pytest.approx(math.radians(15)) or angle == pytest.approx(
            math.radians(45)
        )
        assert shifted or turned
    again = list(local_search_candidates(g, pivot, rng=np.random.default_rng(0)))
    assert all(np.allclose(a.position, b.position) for a, b in zip(cands, again, strict=True))
    kept = list(
        local_search_candidates(
            g, pivot, rng=np.random.default_rng(0), accept=lambda c: c.position[2] > 0.05
        )
    )
    assert kept and all(c.position[2] > 0.05 for c in kept) and len(kept) < len(cands)
