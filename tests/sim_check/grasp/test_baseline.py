"""Baseline: surface samples on the object, every candidate from the freshly reset scene, the shared
pre-filter and counting rule."""

import dataclasses
import itertools
import math

import numpy as np
import pytest

from gtd.objects import OBJECTS
from sim_check.grasp.attempt import AttemptConfig, execute, table_clearance
from sim_check.grasp.baseline import OFFSET, baseline_candidates, plan_baseline, sample_surface
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene
from sim_check.grasp.search import Budget


def _on_soup_can(point, centre_xy=(0.0, 0.0)):
    """True if a point lies on the surface of the soup can as it stands where it was placed (its
    upright cylinder parts from `gtd.objects`: the distance to their union is about 0)."""
    radial = math.hypot(point[0] - centre_xy[0], point[1] - centre_xy[1])
    sdf = min(
        max(radial - p.size[0], abs(point[2] - p.pos[2]) - p.size[1])
        for p in OBJECTS["tomato_soup_can"].parts
    )
    return abs(sdf) < 1.5e-3


def test_surface_samples_lie_on_the_object_with_outward_normals():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"], xy=(0.03, -0.02))
    rng = np.random.default_rng(0)
    for _ in range(30):
        point, normal = sample_surface(scene, rng)
        assert _on_soup_can(point, (0.03, -0.02))
        assert np.linalg.norm(normal) == pytest.approx(1.0)
        outward = point - np.array([0.03, -0.02, point[2]])
        # mantle normals point away from the axis, lid normals up
        assert normal @ outward > 0 or normal[2] > 0.99
        assert point[2] > 0.0  # nothing under the can: the table blocks those rays


def test_sample_surface_says_so_when_no_ray_hits_the_object():
    scene = TrialScene(get_hand("gripper"), OBJECTS["apple"])
    scene.data.xipos[scene.object_body] += np.array([5.0, 0.0, 0.0])  # aim 5 m beside it
    with pytest.raises(RuntimeError, match="no ray"):
        sample_surface(scene, np.random.default_rng(0), tries=20)


def test_candidates_come_from_the_fresh_scene_whatever_the_attempts_did():
    """Candidates drawn between executed attempts (as the search draws them) are the ones drawn
    on an untouched scene: a sampler that reads the state an attempt left (the object lifted,
    pushed or tipped, the hand in the way of the rays) gives other points."""
    hand, obj = get_hand("gripper"), OBJECTS["tomato_soup_can"]
    quick = AttemptConfig(hold_s=0.1)
    acted = TrialScene(hand, obj)
    untouched = TrialScene(hand, obj)
    live = baseline_candidates(acted, np.random.default_rng(4))
    fresh = baseline_candidates(untouched, np.random.default_rng(4))
    moved = []
    for _ in range(6):
        g, ref = next(live), next(fresh)
        assert np.allclose(g.position, ref.position) and np.allclose(g.rotation, ref.rotation)
        assert _on_soup_can(g.target)
        execute(acted, g, config=quick, strict=False)
        moved.append(float(np.linalg.norm(acted.object_pos() - acted.object_pos0)))
    # the attempts did disturb the scene they left behind (else this test could not fail)
    assert max(moved) > 0.02


def test_baseline_candidates_stand_off_the_surface_from_the_palm_contact_point():
    scene = TrialScene(get_hand("gripper"), OBJECTS["tomato_soup_can"])
    it = baseline_candidates(scene, np.random.default_rng(1))
    for g in [next(it) for _ in range(20)]:
        assert g.grasp_type == "power" and g.target is not None
        along = float((g.target - g.position) @ g.rotation[:, 2])
        assert OFFSET - 0.03 - 1e-9 <= along <= OFFSET + 0.03 + 1e-9
        assert np.linalg.norm(g.target - g.position) == pytest.approx(along)


def test_the_baseline_skips_palm_into_table_poses_without_counting_them():
    """On the flat tuna can many random normals put the palm into the table: those are checked
    and skipped, not attempted, and the budget counts attempts only."""
    scene = TrialScene(get_hand("gripper"), OBJECTS["tuna_fish_can"])
    res = plan_baseline(scene, rng=np.random.default_rng(0), budget=Budget(3))
    assert 1 <= len(res.tried) <= 3
    assert res.rejected > 0 and res.checks == len(res.tried) + res.rejected
    assert all(table_clearance(scene, r.grasp) >= 0.005 for r in res.tried)


def test_the_baseline_faces_the_point_with_the_spot_its_power_preshape_closes_on():
    """The hand's calibration, as ours: the closing spot `shift` along the palm's x (and `side`
    along its y) from the palm contact point faces the sampled surface point, where the palm
    contact point of a hand without a shift goes."""
    gripper = get_hand("gripper")
    power = dataclasses.replace(gripper.preshape("power"), shift=0.05, side=-0.01)
    hand = dataclasses.replace(gripper, preshapes={**gripper.preshapes, "power": power})
    can = OBJECTS["tomato_soup_can"]
    shifted = baseline_candidates(TrialScene(hand, can), np.random.default_rng(1))
    plain = baseline_candidates(TrialScene(gripper, can), np.random.default_rng(1))
    for g, ref in itertools.islice(zip(shifted, plain, strict=True), 6):
        spot = g.target + 0.05 * g.rotation[:, 0] - 0.01 * g.rotation[:, 1]
        assert _on_soup_can(ref.target)  # the sampled point
        np.testing.assert_allclose(spot, ref.target, atol=1e-12)
        np.testing.assert_allclose(g.rotation, ref.rotation, atol=1e-12)
        assert np.linalg.norm(g.target - ref.target) == pytest.approx(math.hypot(0.05, 0.01))
