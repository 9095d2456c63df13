"""Grasp quality measures from contacts: a force-closure LP margin and the Ferrari-Canny epsilon.

Both work on the primitive wrenches of the contacts: each contact's Coulomb friction cone is
linearised into `edges` unit-normal forces on the cone's boundary (an inscribed pyramid), optionally
plus the two torsional moments of a soft finger. Torques are divided by a characteristic length
`rho` (by default the largest contact distance from the torque origin) so that forces and torques
are comparable and the measures do not depend on the unit of length.

- `force_closure_margin`: a grasp is in force closure iff the primitive wrenches span R^6 and a
  strictly positive combination of them sums to zero. The LP (scipy `linprog`) maximises the
  smallest weight t of such a combination with the weights summing to one; the margin is
  t * (number of wrenches), in [0, 1]: 0 without force closure, 1 when all wrenches take equal part.
- `ferrari_canny`: the radius of the largest origin-centred ball inside the convex hull of the
  primitive wrenches (the L1 grasp metric of Ferrari and Canny 1992, scipy `ConvexHull`); 0 when the
  origin is not strictly inside, including hulls that are flat (wrenches that span fewer than 6
  dimensions, such as a planar frictionless set).

The paper ranks grasps by Liu et al. (2004), a measure on the normal components of the contact
forces; these two are the standard force-closure tests it builds on.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

_TOL = 1e-9


def primitive_wrenches(
    points: np.ndarray,
    normals: np.ndarray,
    *,
    friction: float,
    edges: int = 8,
    torsion: float = 0.0,
    centre: np.ndarray | None = None,
    rho: float | None = None,
) -> np.ndarray:
    """Primitive contact wrenches of linearised friction cones.

    Args:
        points: (N, 3) contact points.
        normals: (N, 3) contact normals pointing into the object (need not be unit length; a
            zero normal drops its contact).
        friction: Coulomb coefficient mu >= 0; 0 gives frictionless contacts (one wrench each).
        edges: number of cone edges (pyramid sides) per contact, >= 3.
        torsion: soft-finger torsional coefficient (m): adds the moments +-torsion * n per contact
            (0: point contacts with friction).
        centre: (3,) torque origin; defaults to the mean of the points.
        rho: torque scale (m); defaults to the largest distance of a point from `centre`.

    Returns:
        (M, 6) float64 wrenches (force, torque / rho), M = N * edges (or N when frictionless)
        plus 2 N torsional ones.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    if p.shape != n.shape:
        raise ValueError(f"points {p.shape} and normals {n.shape} must have the same shape")
    if friction < 0 or torsion < 0 or edges < 3:
        raise ValueError("friction and torsion must be >= 0 and edges >= 3")
    # a contact without a direction (merged opposite normals cancel exactly) carries no wrench
    length = np.linalg.norm(n, axis=1)
    keep = length > _TOL
    p, n = p[keep], n[keep] / length[keep, None]
    if len(p) == 0:
        return np.zeros((0, 6))
    c = p.mean(axis=0) if centre is None else np.asarray(centre, dtype=np.float64)
    r = p - c
    scale = float(np.linalg.norm(r, axis=1).max()) if rho is None else float(rho)
    scale = scale if scale > _TOL else 1.0
    # a tangent basis per contact: t1 perpendicular to n, t2 = n x t1
    helper = np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    t1 = np.cross(n, helper)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    t2 = np.cross(n, t1)
    if friction > 0:
        angles = 2 * np.pi * np.arange(edges) / edges
        # (N, E, 3) forces on the cone boundary, unit normal component
        forces = (
            n[:, None, :]
            + friction * np.cos(angles)[None, :, None] * t1[:, None, :]
            + friction * np.sin(angles)[None, :, None] * t2[:, None, :]
        )
    else:
        forces = n[:, None, :]
    torques = np.cross(r[:, None, :], forces) / scale
    w = np.concatenate([forces, torques], axis=2).reshape(-1, 6)
    if torsion > 0:
        tw = np.concatenate([np.zeros_like(n), torsion * n / scale], axis=1)
        w = np.concatenate([w, tw, -tw], axis=0)
    return w


def force_closure_margin(wrenches: np.ndarray) -> float:
    """Force-closure LP margin of a set of primitive wrenches.

    Solves max t s.t. W^T lam = 0, sum(lam) = 1, lam_i >= t (scipy `linprog`, HiGHS).

    Args:
        wrenches: (M, 6) primitive wrenches.

    Returns:
        t * M in [0, 1]; 0 when the wrenches do not span R^6 or no strictly positive combination
        balances (no force closure).
    """
    w = np.asarray(wrenches, dtype=np.float64).reshape(-1, 6)
    m = len(w)
    if m < 7 or np.linalg.matrix_rank(w, tol=1e-8) < 6:
        return 0.0
    # variables: lam (m), t; minimise -t
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    a_eq = np.zeros((7, m + 1))
    a_eq[:6, :m] = w.T
    a_eq[6, :m] = 1.0
    b_eq = np.zeros(7)
    b_eq[6] = 1.0
    a_ub = np.concatenate([-np.eye(m), np.ones((m, 1))], axis=1)  # t - lam_i <= 0
    res = linprog(
        cost,
        A_ub=a_ub,
        b_ub=np.zeros(m),
        A_eq=a_eq,
        b_eq=b_eq,
        bounds=[(0, None)] * m + [(None, None)],
        method="highs",
    )
    if res.status != 0:
        return 0.0
    margin = float(res.x[-1]) * m
    return margin if margin > _TOL else 0.0


def ferrari_canny(wrenches: np.ndarray) -> float:
    """Ferrari-Canny epsilon: distance from the origin to the boundary of the wrench hull.

    Args:
        wrenches: (M, 6) primitive wrenches.

    Returns:
        The radius >= 0 of the largest origin-centred ball inside their convex hull; 0 when the
        origin is outside or on the boundary, or the hull is flat (fewer than 6 dimensions).
    """
    w = np.asarray(wrenches, dtype=np.float64).reshape(-1, 6)
    if len(w) < 7 or np.linalg.matrix_rank(w, tol=1e-8) < 6:
        return 0.0
    try:
        hull = ConvexHull(w)
    except QhullError:
        return 0.0
    # facets: normal . x + offset <= 0 inside, unit normals: -offset is the origin's distance
    eps = float(np.min(-hull.equations[:, -1]))
    return eps if eps > _TOL else 0.0


def grasp_quality(
    points: np.ndarray,
    normals: np.ndarray,
    *,
    friction: float,
    centre: np.ndarray | None = None,
    edges: int = 8,
    torsion: float = 0.0,
) -> tuple[float, float]:
    """Both measures of one grasp.

    Args:
        points: (N, 3) contact points.
        normals: (N, 3) contact normals pointing into the object.
        friction: Coulomb coefficient.
        centre: (3,) torque origin (e.g. the object's centre of mass); defaults to the points' mean.
        edges: friction cone edges.
        torsion: soft-finger torsional coefficient (m).

    Returns:
        (force-closure margin, Ferrari-Canny epsilon).
    """
    w = primitive_wrenches(
        points, normals, friction=friction, edges=edges, torsion=torsion, centre=centre
    )
    return force_closure_margin(w), ferrari_canny(w)
