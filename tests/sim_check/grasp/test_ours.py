"""Our pre-grasp: the pre-shape flags (along_x, top_down, middle, centred, slide), p' from rendered depth,
the tilt that clears the table, the part under a grasp from above, the Shadow power grasp, plan
from Ω."""

import math

import numpy as np
import pytest

from gtd.camera import Camera
from gtd.object_files import load_object_file
from gtd.objects import OBJECTS
from sim_check.grasp.attempt import table_clearance
from sim_check.grasp.geometry import (
    grasp_at,
    measure_part,
    middle_move,
    palm_frame,
    region_axis,
    region_points,
)
from sim_check.grasp.hands import PreShape, get_hand
from sim_check.grasp.ours import Typed, clear_pregrasp, on_object, pregrasp, prior_pregrasp
from sim_check.grasp.preshapes import fit_preshape, reach
from sim_check.grasp.scene import TrialScene, start_frame, trial_camera
from sim_check.vision.analysis import part_mask
from sim_check.vision.support import standing_objects
from tests.sim_check.grasp.grasps import HAS_SHADOW, SOUP_R


def shape(offset: float, **flags: bool) -> PreShape:
    """A pre-shape with only the geometry `pregrasp` reads."""
    return PreShape(fingers=(), ctrl=(), offset=offset, **flags)


def gripper_frame(
    name: str, *, yaw: float = 0.0
) -> tuple[Camera, TrialScene, dict[str, np.ndarray]]:
    """The gripper's trial scene of one object at 320x240: (camera, scene, start frame)."""
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("gripper"), OBJECTS[name], yaw=yaw, camera=camera)
    return camera, scene, start_frame(scene)


def test_along_x_lays_the_lying_banana_along_the_palms_x_otherwise_along_its_y():
    camera, scene, frame = gripper_frame("banana", yaw=0.6)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    centre = (int(np.median(xs)), int(np.median(ys)))
    axis = region_axis(frame["depth"], body, camera)
    assert axis is not None and abs(axis[2]) < 0.3  # the banana lies on the table
    for along_x, column in ((True, 0), (False, 1)):
        grasp, _ = pregrasp(
            frame["depth"], centre, "small_wrap", camera, shape(0.01, along_x=along_x), region=body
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


@pytest.mark.parametrize("hand", ["shadow", "barrett"])
def test_every_hand_takes_a_precision_grasp_from_above_and_wraps_along_the_normal(hand):
    """(The gripper's approach follows from the part, whatever s*: `jaw_rules`.) The Shadow
    power grasp comes from above too, the Barrett-like hand's along the normal."""
    if hand == "shadow" and not HAS_SHADOW:
        pytest.skip("needs gymnasium-robotics")
    assert get_hand(hand).preshape("precision").top_down
    assert not get_hand(hand).preshape("large_wrap").top_down
    assert get_hand(hand).preshape("power").top_down is (hand == "shadow")


def test_a_top_down_pregrasp_faces_down_onto_the_parts_top_not_the_rim_normal():
    """Ω's point on the tuna can's front rim has a depth normal halfway between lid and side;
    `top_down` faces the palm straight down at the centre of the part's top instead."""
    camera, scene, frame = gripper_frame("tuna_fish_can")
    can = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(can)
    rim = (int(np.median(xs)), int(ys.max()) - 3)  # on the side, just below the front rim
    band = can & (np.arange(can.shape[0])[:, None] > ys.max() - 8)  # what a small ROI keeps
    tilted, _ = pregrasp(frame["depth"], rim, "precision", camera, shape(0.05), region=band)
    assert tilted.rotation[2, 2] > -0.95  # the normal at the rim is far from vertical
    grasp, top = pregrasp(
        frame["depth"], rim, "precision", camera, shape(0.05, top_down=True),
        region=band, part=part_mask(can, band),
    )  # fmt: skip
    assert grasp.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0])
    assert np.hypot(top[0], top[1]) < 0.01 and top[2] == pytest.approx(0.033, abs=0.003)
    assert grasp.position[2] == pytest.approx(top[2] + 0.05)


def test_a_middle_grasp_from_above_moves_the_top_to_the_parts_middle_along_the_palms_y():
    camera, scene, frame = gripper_frame("banana", yaw=0.6)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    # the banana's left third 3 cm nearer the camera: its top lies at that end
    depth = frame["depth"].copy()
    depth[body & (np.arange(depth.shape[1])[None, :] < np.percentile(xs, 30))] -= 0.03
    end = (int(xs[np.argmin(xs)]), int(ys[np.argmin(xs)]))  # Ω's point at that end
    points = region_points(depth, body, camera)
    assert points is not None
    for middle in (False, True):
        pre = shape(0.05, top_down=True, middle=middle)
        grasp, point = pregrasp(depth, end, "power", camera, pre, region=body, part=body)
        assert grasp.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0])
        t = (points - point) @ grasp.rotation[:, 1]
        # the middle of the extent along the palm's y, or the top far from it
        assert bool(abs(t.min() + t.max()) < 0.004) is middle


def test_a_centred_grasp_from_above_aims_at_the_middle_of_the_parts_footprint():
    """The banana with its top at one end: `centred` moves the top point to the middle of the
    part's extent along the palm's x and y (2nd to 98th percentile), the height kept."""
    camera, scene, frame = gripper_frame("banana", yaw=0.6)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    depth = frame["depth"].copy()
    depth[body & (np.arange(depth.shape[1])[None, :] < np.percentile(xs, 30))] -= 0.03
    end = (int(xs[np.argmin(xs)]), int(ys[np.argmin(xs)]))
    points = region_points(depth, body, camera)
    assert points is not None
    tops = []
    for centred in (False, True):
        pre = shape(0.05, top_down=True, centred=centred)
        grasp, point = pregrasp(depth, end, "precision", camera, pre, region=body, part=body)
        middles = [
            abs(sum(np.percentile((points - point) @ grasp.rotation[:, column], [2, 98])))
            for column in (0, 1)
        ]
        # centred: the middle along both; not: the top, far from it along the banana (y)
        assert max(middles) < 0.004 if centred else middles[1] > 0.02
        tops.append(point)
    assert tops[1][2] == pytest.approx(tops[0][2])  # the same height: only across the table
    assert np.linalg.norm(tops[1] - tops[0]) > 0.02  # the top was far from the middle


def test_pregrasp_from_rendered_depth_lands_on_the_can_facing_its_side():
    camera, scene, frame = gripper_frame("tomato_soup_can")
    body = frame["geom"] == scene.object_geoms[0]
    ys, xs = np.nonzero(body)
    centre = (int(np.median(xs)), int(np.median(ys)))
    grasp, point = pregrasp(frame["depth"], centre, "large_wrap", camera, shape(0.01), region=body)
    # p' lies on the mantle, the normal is horizontal and the palm axis vertical (the can's axis)
    assert math.hypot(point[0], point[1]) == pytest.approx(SOUP_R, abs=0.003)
    assert abs(grasp.rotation[2, 2]) < 0.1
    assert abs(grasp.rotation[2, 1]) > 0.95
    assert np.linalg.norm(grasp.position - point) == pytest.approx(0.01)


def test_a_middle_wrap_moves_p_to_the_parts_middle():
    """Ω's point near the soup can's top: `middle` puts the palm at the middle of the can, and
    the move goes along the part's axis to the middle of its extent from wherever the point is."""
    camera, scene, frame = gripper_frame("tomato_soup_can")
    body = frame["geom"] == scene.object_geoms[0]
    # on the mantle facing the camera (at +x), 8.5 cm up the 10.1 cm can
    high = tuple(float(v) for v in camera.project(np.array([[SOUP_R, 0.0, 0.085]]))[0])
    _, near_top = pregrasp(frame["depth"], high, "large_wrap", camera, shape(0.0), region=body)
    grasp, middle = pregrasp(
        frame["depth"], high, "large_wrap", camera, shape(0.0, middle=True), region=body, part=body
    )
    assert near_top[2] > 0.07 and middle[2] == pytest.approx(0.101 / 2, abs=0.006)
    assert grasp.position == pytest.approx(middle)
    axis = np.array([0.0, 0.0, -1.0])
    rod = np.stack([np.zeros(50), np.zeros(50), np.linspace(0.0, 0.25, 50)], axis=1)
    for z in (0.23, 0.125, 0.02):
        step = middle_move(rod, np.array([0.0, 0.0, z]), axis)
        assert step == pytest.approx([0.0, 0.0, 0.125 - z], abs=1e-9)
    assert not middle_move(None, np.zeros(3), axis).any()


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


def test_a_plan_without_depth_at_p_fails_with_its_whole_budget():
    """p' where depth shows nothing to fit a normal to (a sliver at the frame's edge): no
    pre-grasp, so no attempt; the trial counts a failure, never a crash."""
    from types import SimpleNamespace

    from sim_check.grasp.ours import plan
    from sim_check.grasp.scene import Frame
    from sim_check.grasp.search import Budget

    camera = trial_camera(width=64, height=48)
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], camera=camera)
    empty = Frame(
        np.zeros((48, 64, 3), np.uint8), np.zeros((48, 64), np.float32), np.full((48, 64), -1)
    )
    omega = SimpleNamespace(grasp_type="power", point=(32, 2), region=None, part=None)
    result = plan(scene, empty, omega, rng=np.random.default_rng(0), budget=Budget(max_attempts=5))
    assert not result.success and result.attempts == 5 and result.tried == ()


class _Open:
    """A pre-filter every pose clears (`TableFilter`'s interface)."""

    def __init__(self, scene, *, clearance):
        self.last = None

    def gap(self, grasp):
        return 1.0

    def __call__(self, grasp):
        self.last = grasp
        return True

    def passed(self, grasp):
        return grasp is self.last


def _fake_planning(monkeypatch) -> list:
    """`ours.plan` without physics: each prior's pre-grasp (recorded in the returned list, as
    the prior) gives three candidates of its type, and every pose clears the table."""
    from sim_check.grasp import ours

    made: list = []

    def fake_pregrasp(scene, depth, prior, **kwargs):
        made.append(prior)
        return grasp_at(prior.grasp_type, np.zeros(3), np.eye(3), 0.05), np.zeros(3)

    def fake_candidates(base, pivot, *, rng):
        for i in range(3):
            yield grasp_at(base.grasp_type, np.full(3, float(i)), np.eye(3), 0.05)

    monkeypatch.setattr(ours, "prior_pregrasp", fake_pregrasp)
    monkeypatch.setattr(ours, "local_search_candidates", fake_candidates)
    monkeypatch.setattr(ours, "TableFilter", _Open)
    return made


def test_take_turns_gives_each_stream_its_attempts_in_turn_and_drops_empty_streams():
    """Each stream yields until `turn` of its candidates were attempted (rejected ones do not
    count), then the next; a stream that runs out leaves the rotation."""
    from sim_check.grasp.ours import take_turns

    rejected = {"a2"}
    streams = [iter(["a1", "a2", "a3", "a4", "a5"]), iter([]), iter(["b1", "b2", "b3"])]
    out = list(take_turns(streams, attempted=lambda g: g not in rejected, turn=2))  # type: ignore[arg-type]
    assert out == ["a1", "a2", "a3", "b1", "b2", "a4", "a5", "b3"]
    with pytest.raises(ValueError, match="turn"):
        next(take_turns([iter(["a1"])], attempted=bool, turn=0))  # type: ignore[arg-type]


def test_plan_turns_to_the_next_types_after_switch_after_attempts(monkeypatch):
    """The search's candidates: `switch_after` around s*'s pre-grasp, then as many around each
    alternative's own (made only when its turn comes), round; 0 keeps s* alone."""
    from types import SimpleNamespace

    from sim_check.grasp import ours

    made = _fake_planning(monkeypatch)

    def search(scene, candidates, *, prefilter, **kwargs):  # attempts whatever clears
        return [g.grasp_type for g in candidates if prefilter(g)]

    monkeypatch.setattr(ours, "search", search)

    def consumed(**kwargs):
        made.clear()
        omega, power, tripod = (
            SimpleNamespace(grasp_type=t) for t in ("precision", "power", "tripod")
        )
        frame = SimpleNamespace(depth=None)
        return ours.plan(
            None,
            frame,
            omega,
            rng=np.random.default_rng(0),
            alternatives=(power, tripod),
            fallback=None,
            **kwargs,
        )

    assert consumed(switch_after=2) == [
        "precision", "precision", "power", "power", "tripod", "tripod",
        "precision", "power", "tripod",
    ]  # fmt: skip
    assert [p.grasp_type for p in made] == ["precision", "power", "tripod"]
    assert consumed(switch_after=0) == ["precision"] * 3
    assert [p.grasp_type for p in made] == ["precision"]


def test_with_fallback_alternates_the_fallback_with_the_rest_once_switched_or_run_out():
    from sim_check.grasp.ours import with_fallback

    switch = {"a2"}
    out = list(
        with_fallback(
            iter(["a1", "a2", "a3", "a4"]), iter(["f1", "f2"]), switch=switch.__contains__
        )
    )  # type: ignore[arg-type]
    assert out == ["a1", "a2", "f1", "a3", "f2", "a4"]
    # the rest runs out before any switch (or has none): the fallback's candidates follow
    out = list(with_fallback(iter(["a1", "a3"]), iter(["f1"]), switch=switch.__contains__))  # type: ignore[arg-type]
    assert out == ["a1", "a3", "f1"]
    empty = with_fallback(iter([]), iter(["f1", "f2"]), switch=switch.__contains__)  # type: ignore[arg-type]
    assert list(empty) == ["f1", "f2"]


def _scripted_search(monkeypatch, *, held_at: int | None) -> None:
    """`ours.search` replaced: every candidate the pre-filter passes is attempted, attempt number
    `held_at` (from 0) holds but fails the strict test, the others hold nothing; it returns the
    attempted grasp types."""
    from types import SimpleNamespace

    from sim_check.grasp import ours

    def search(scene, candidates, *, prefilter, on_attempt, **kwargs):
        tried: list[str] = []
        for g in candidates:
            if prefilter(g):
                held = len(tried) == held_at
                on_attempt(SimpleNamespace(grasp=g, success=held, strict=False))
                tried.append(g.grasp_type)
        return tried

    monkeypatch.setattr(ours, "search", search)


def test_plan_falls_back_to_power_around_the_same_point_after_a_weak_held_grasp(monkeypatch):
    """--fallback power: the power pre-grasp is made from Ω's point and part only after a held
    grasp of s* failed the strict test; then both alternate."""
    from types import SimpleNamespace

    from sim_check.grasp import ours

    made = _fake_planning(monkeypatch)
    _scripted_search(monkeypatch, held_at=1)  # the second attempt holds, fails the strict test
    omega = SimpleNamespace(grasp_type="precision", point=(3, 4), region=None, part=None)
    frame = SimpleNamespace(depth=None)
    out = ours.plan(None, frame, omega, rng=np.random.default_rng(0), fallback="power")
    assert out == ["precision", "precision", "power", "precision", "power", "power"]
    assert [(p.grasp_type, p.point) for p in made] == [("precision", (3, 4)), ("power", (3, 4))]
    made.clear()
    power = SimpleNamespace(grasp_type="power", point=(3, 4), region=None, part=None)
    assert (
        ours.plan(None, frame, power, rng=np.random.default_rng(0), fallback="power")
        == ["power"] * 3
    )
    assert (
        ours.plan(None, frame, omega, rng=np.random.default_rng(0), fallback=None)
        == ["precision"] * 3
    )


def test_plan_falls_back_to_power_when_nothing_held_in_stall_attempts_or_s_runs_out(monkeypatch):
    """Nothing held: the power pre-grasp is made once `STALL` attempts held nothing, or once s*'s
    candidates ran out; then both alternate."""
    from types import SimpleNamespace

    from sim_check.grasp import ours

    made = _fake_planning(monkeypatch)
    _scripted_search(monkeypatch, held_at=None)
    omega = SimpleNamespace(grasp_type="precision", point=(3, 4), region=None, part=None)
    frame = SimpleNamespace(depth=None)
    # s*'s three candidates run out long before STALL: then power's
    out = ours.plan(None, frame, omega, rng=np.random.default_rng(0), fallback="power")
    assert out == ["precision"] * 3 + ["power"] * 3
    made.clear()
    monkeypatch.setattr(ours, "STALL", 2)
    out = ours.plan(None, frame, omega, rng=np.random.default_rng(0), fallback="power")
    assert out == ["precision", "precision", "power", "precision", "power", "power"]
    assert [(p.grasp_type, p.point) for p in made] == [("precision", (3, 4)), ("power", (3, 4))]


FINNED_BAR = """version: 1
objects:
  - name: finned_bar
    mass: 0.1
    parts:
      - name: bar
        geom: box
        size: [0.06, 0.025, 0.0125]
        pos: [0, 0, 0.0125]
        grasp_types: [precision]
      - name: fin
        geom: box
        size: [0.003, 0.02, 0.025]
        pos: [0.057, 0, 0.05]
        grasp_types: [precision]
"""


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_a_grasp_from_above_closes_at_the_part_under_its_digits_not_at_a_fin_beside_them(
    tmp_path,
):
    """A bar 2.5 cm high with a fin rising to 7.5 cm at one end: the precision grasp aims at the
    middle of the footprint, where the fin lies outside the band the digits close in, so it faces
    the bar's top and its digits close at the bar's half height, not at the fin's."""
    (tmp_path / "objects.yaml").write_text(FINNED_BAR)
    (spec,) = load_object_file(tmp_path / "objects.yaml")
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("shadow"), spec, yaw=0.4, camera=camera)
    frame = start_frame(scene)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    omega = Typed("precision", (int(np.median(xs)), int(np.median(ys))), body, body)
    grasp, pivot = prior_pregrasp(scene, frame["depth"], omega)
    assert grasp.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0])
    assert pivot[2] == pytest.approx(0.025, abs=0.004)  # the bar's top, not the fin's 0.075
    whole = measure_part(frame["depth"], body, camera)
    assert whole is not None and whole.height == pytest.approx(0.075, abs=0.004)
    fit = fit_preshape(scene.hand, "precision", whole)
    above, top = pregrasp(
        frame["depth"], omega.point, "precision", camera, fit.preshape, region=body, part=body,
        turn=fit.turn,
    )  # fmt: skip
    assert top[2] == pytest.approx(0.075, abs=0.004)  # as the whole part's top would put it
    r = reach(scene.hand, "precision")
    digits = r.centre(r.at_width(whole.width))[2]  # their middle's height below the palm
    assert grasp.position[2] - digits == pytest.approx(0.0125, abs=0.004)  # the bar's half height
    assert above.position[2] - digits > 0.03  # above the bar


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_a_shadow_power_grasp_comes_down_on_a_lying_parts_middle_and_wraps_an_upright_one():
    """The lying banana with Ω's point at one end: the palm faces straight down, aimed at the
    middle of its footprint. The upright soup can: the palm faces its side along the normal."""
    camera = trial_camera(width=320, height=240)
    hand = get_hand("shadow")
    banana = TrialScene(hand, OBJECTS["banana"], yaw=0.6, camera=camera)
    frame = start_frame(banana)
    body = np.isin(frame["geom"], banana.object_geoms)
    ys, xs = np.nonzero(body)
    end = (int(xs[np.argmin(xs)]), int(ys[np.argmin(xs)]))
    grasp, pivot = prior_pregrasp(banana, frame["depth"], Typed("power", end, body, body))
    assert grasp.rotation[:, 2] == pytest.approx([0.0, 0.0, -1.0], abs=1e-6)
    points = region_points(frame["depth"], body, camera)
    assert points is not None
    for column in (0, 1):  # the middle of the extent along the palm's x and y
        t = (points - pivot) @ grasp.rotation[:, column]
        assert abs(sum(np.percentile(t, [2, 98]))) < 0.004
    t = (points - pivot) @ grasp.rotation[:, 1]
    assert t.max() - t.min() > 0.1  # the banana lies along y, its ends far from the middle
    can = TrialScene(hand, OBJECTS["tomato_soup_can"], camera=camera)
    frame = start_frame(can)
    body = frame["geom"] == can.object_geoms[0]
    ys, xs = np.nonzero(body)
    centre = (int(np.median(xs)), int(np.median(ys)))
    grasp, pivot = prior_pregrasp(can, frame["depth"], Typed("power", centre, body, body))
    assert abs(grasp.rotation[2, 2]) < 0.3  # from the side
    assert math.hypot(pivot[0], pivot[1]) == pytest.approx(SOUP_R, abs=0.004)


def test_on_object_keeps_a_masks_pixels_on_the_object_or_the_mask_where_it_has_none():
    mask = np.zeros((4, 6), bool)
    mask[1:3, 1:5] = True
    whole = np.zeros((4, 6), bool)
    whole[:, :3] = True
    before = mask.copy()
    cut = on_object(mask, whole)
    assert cut is not None and cut.sum() == 4 and not cut[:, 3:].any()
    assert np.array_equal(mask, before)  # input untouched
    elsewhere = np.zeros((4, 6), bool)
    elsewhere[0, 5] = True
    assert on_object(mask, elsewhere) is mask and on_object(None, whole) is None
    assert on_object(mask, None) is mask


@pytest.mark.skipif(not HAS_SHADOW, reason="needs gymnasium-robotics")
def test_a_part_mask_that_spills_onto_the_table_is_cut_to_the_object_standing_under_the_point():
    """A model's mask can run off the object onto the table: given the object depth shows
    standing under Ω's point, the pre-grasp is the one of the object's own pixels."""
    camera = trial_camera(width=320, height=240)
    scene = TrialScene(get_hand("shadow"), OBJECTS["banana"], yaw=0.6, camera=camera)
    frame = start_frame(scene)
    body = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(body)
    point = (int(np.median(xs)), int(np.median(ys)))
    spilled = body.copy()
    spilled[ys.max() + 5 : ys.max() + 40, xs.min() : xs.max()] = True  # table in front of it
    standing = standing_objects(frame["depth"])
    assert standing(point) is not None and not (standing(point) & spilled & ~body).any()
    own, own_pivot = prior_pregrasp(scene, frame["depth"], Typed("power", point, body, body))
    cut, cut_pivot = prior_pregrasp(
        scene, frame["depth"], Typed("power", point, spilled, spilled), standing=standing
    )
    leaked, leaked_pivot = prior_pregrasp(
        scene, frame["depth"], Typed("power", point, spilled, spilled)
    )
    assert np.linalg.norm(cut_pivot - own_pivot) < 0.005
    assert np.linalg.norm(cut.position - own.position) < 0.005
    assert np.linalg.norm(leaked_pivot - own_pivot) > 0.01  # without it the table pulls it off
    assert np.linalg.norm(leaked.position - own.position) > 0.01
