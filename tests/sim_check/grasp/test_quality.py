"""Quality measures on analytic cases: antipodal sphere grasps, planar sets, invariances."""

import math

import numpy as np
import pytest

from sim_check.grasp.quality import (
    ferrari_canny,
    force_closure_margin,
    grasp_quality,
    primitive_wrenches,
)

R = 0.05


def two_contacts(phi: float) -> tuple[np.ndarray, np.ndarray]:
    """Two contacts on a sphere of radius R whose chord makes angle phi with both normals."""
    p = np.array(
        [[R * math.cos(phi), R * math.sin(phi), 0.0], [-R * math.cos(phi), R * math.sin(phi), 0.0]]
    )
    return p, -p / R  # normals point into the sphere


def test_antipodal_soft_fingers_are_force_closure_with_uniform_weights():
    p, n = two_contacts(0.0)
    fc, eps = grasp_quality(p, n, friction=0.5, torsion=0.01, centre=np.zeros(3))
    # by symmetry the uniform combination balances, so the LP's best smallest weight is 1/M
    assert fc == pytest.approx(1.0, abs=1e-6)
    assert eps > 0


def test_a_contact_whose_normal_vanished_is_dropped_not_nan():
    # merging a finger's opposite contacts can cancel their normals exactly (a thin knife or pen)
    p, n = two_contacts(0.0)
    with_zero = (np.vstack([p, [0.0, 0.0, R]]), np.vstack([n, [0.0, 0.0, 0.0]]))
    kw = {"friction": 0.5, "torsion": 0.01, "centre": np.zeros(3)}
    assert grasp_quality(*with_zero, **kw) == pytest.approx(grasp_quality(p, n, **kw))
    assert grasp_quality(np.zeros((1, 3)), np.zeros((1, 3)), **kw) == (0.0, 0.0)


def test_antipodal_point_contacts_cannot_resist_twist_about_the_chord():
    p, n = two_contacts(0.0)
    assert grasp_quality(p, n, friction=0.5, torsion=0.0, centre=np.zeros(3)) == (0.0, 0.0)


@pytest.mark.parametrize(("mu", "closed"), [(0.3, False), (0.5, False), (0.8, True), (1.2, True)])
def test_two_contacts_need_friction_above_tan_phi(mu, closed):
    # chord at 30 degrees to the normals: force closure iff the chord lies in both cones,
    # i.e. tan(30 deg) = 0.577 < mu (0.8 * cos(pi / 8) = 0.74 still clears it with 8 edges)
    p, n = two_contacts(math.radians(30))
    fc, eps = grasp_quality(p, n, friction=mu, torsion=0.01, centre=np.zeros(3))
    assert (fc > 0) is closed
    assert (eps > 0) is closed


def test_degenerate_planar_frictionless_set_gives_zero():
    a = np.linspace(0, 2 * np.pi, 9)[:-1]
    p = np.stack([R * np.cos(a), R * np.sin(a), np.zeros_like(a)], axis=1)
    w = primitive_wrenches(p, -p, friction=0.0)
    assert np.linalg.matrix_rank(w) < 6
    assert force_closure_margin(w) == 0.0
    assert ferrari_canny(w) == 0.0


def test_too_few_wrenches_and_empty_sets_give_zero():
    assert force_closure_margin(np.zeros((0, 6))) == 0.0
    assert ferrari_canny(np.eye(6)) == 0.0


def test_more_friction_never_lowers_epsilon():
    p = R * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / math.sqrt(3)
    eps = [grasp_quality(p, -p, friction=mu, centre=np.zeros(3))[1] for mu in (0.2, 0.5, 1.0)]
    assert eps[0] <= eps[1] + 1e-9 <= eps[2] + 2e-9
    assert eps[2] > 0


TETRA = R * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / math.sqrt(3)


def test_measures_are_invariant_to_scale_and_nearly_to_rotation():
    a = grasp_quality(TETRA, -TETRA, friction=0.6, centre=np.zeros(3), edges=12)
    assert a[0] > 0 and a[1] > 0
    # torques are divided by rho, which scales with the grasp
    assert grasp_quality(
        3 * TETRA, -TETRA, friction=0.6, centre=np.zeros(3), edges=12
    ) == pytest.approx(a, rel=1e-9)
    # the inscribed pyramids turn with their tangent basis, so rotation changes them a little
    q, _ = np.linalg.qr(np.random.default_rng(1).normal(size=(3, 3)))
    b = grasp_quality(TETRA @ q.T, -TETRA @ q.T, friction=0.6, centre=np.zeros(3), edges=12)
    assert b == pytest.approx(a, rel=0.05)


def test_inputs_are_not_modified_and_shapes_checked():
    p, n = two_contacts(0.0)
    p0, n0 = p.copy(), n.copy()
    primitive_wrenches(p, n, friction=0.5, torsion=0.01)
    assert np.array_equal(p, p0) and np.array_equal(n, n0)
    with pytest.raises(ValueError, match="same shape"):
        primitive_wrenches(p, n[:1], friction=0.5)
    with pytest.raises(ValueError, match=">= 0"):
        primitive_wrenches(p, n, friction=-1.0)
