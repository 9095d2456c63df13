"""`--placement table`: placements over the table area, the camera jitter and the light."""

import itertools
import math

import numpy as np

from gtd.camera import Camera
from gtd.objects import OBJECTS, object_bounds
from sim_check.grasp.scene import Light, _scene_xml, trial_camera
from sim_check.grasp.search import Budget
from sim_check.spec import (
    TABLE_AREA,
    TABLE_VIEW,
    VIEW_JITTER,
    TrialSpec,
    clutter,
    placement,
    table_view,
)
from sim_check.trial import trial_scene


def test_the_default_placement_is_unchanged_and_table_placements_spread():
    assert placement(1, "banana", 0) == placement(1, "banana", 0, kind="centre")
    centre = [placement(s, "banana", 0)[0] for s in range(40)]
    table = [placement(s, "banana", 0, kind="table")[0] for s in range(40)]
    (x0, x1), (y0, y1) = TABLE_AREA
    assert all(x0 <= x <= x1 and y0 <= y <= y1 for x, y in table)
    assert np.std(table, axis=0).min() > 0.05 > 0.04 > np.std(centre, axis=0).max()
    # seeds differ by more than a few centimetres, and so do their views
    gaps = [math.dist(a, b) for a, b in itertools.pairwise(table)]
    assert np.median(gaps) > 0.05
    assert table_view(0, "banana", 0) != table_view(1, "banana", 0)


def test_every_object_stays_whole_in_view_under_any_jitter():
    d, j = TABLE_VIEW, VIEW_JITTER
    for name, spec in OBJECTS.items():
        lo, hi = object_bounds(spec)
        r = math.hypot(max(abs(lo[0]), hi[0]), max(abs(lo[1]), hi[1]))
        pts = np.array([(a, b, z) for a in (-r, r) for b in (-r, r) for z in (0.0, hi[2])])
        for sx, sy, sd, sa, se in itertools.product(*[(-1, 1)] * 5):
            cam = Camera.orbit(
                (sx * j["lookat"], sy * j["lookat"], hi[2] / 2),
                distance=d.distance + sd * j["distance"],
                azimuth=d.azimuth + sa * j["azimuth"],
                elevation=d.elevation + se * j["elevation"],
                width=640,
                height=480,
            )
            px = cam.project(pts)
            assert (px >= 0).all() and (px[:, 0] < 640).all() and (px[:, 1] < 480).all(), name
    v = table_view(3, "chips_can", 1)
    (x, y), _ = placement(3, "chips_can", 1, kind="table")
    assert math.dist(v.lookat[:2], (x, y)) <= math.sqrt(2) * j["lookat"] + 1e-9


def test_table_clutter_stands_around_the_table_placed_target():
    pool = ("apple", "orange", "banana", "tomato_soup_can")
    for seed in range(5):
        (x0, y0), _ = placement(seed, "banana", 0, kind="table")
        for _, (x, y), _ in clutter(seed, "banana", 0, 3, pool, kind="table"):
            assert 0.1 < math.dist((x, y), (x0, y0)) < 0.3
    assert clutter(2, "apple", 0, 3, pool) == clutter(2, "apple", 0, 3, pool, kind="centre")


def test_the_fixed_light_keeps_the_scene_text_and_a_table_trial_draws_its_own():
    obj = OBJECTS["apple"]
    fixed = _scene_xml(obj, xy=(0, 0), yaw=0, camera=trial_camera())
    assert '<light pos="0.3 0.3 1.2" dir="-0.3 -0.3 -1" diffuse="0.6 0.6 0.6"' in fixed
    assert fixed == _scene_xml(obj, xy=(0, 0), yaw=0, camera=trial_camera(), light=Light())
    spec = TrialSpec("gripper", "apple", 0, 3, True, None, Budget(1, 1), None, 64, 48)
    table = trial_scene(spec.__class__(**{**spec.__dict__, "placement": "table"}))
    centre = trial_scene(spec)
    assert table.camera != centre.camera and table.light != centre.light
    assert table.placement != centre.placement
