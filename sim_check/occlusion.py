"""Layouts where clutter hides the target in part (`--occlusion`), and the covered fraction.

The tallest clutter object (the occluder) stands between the camera and the target: towards the
camera from the target, shifted sideways, `GAP` clear of every other object. Its spot is
searched (from far to near along the line to the camera, and at each distance from the line
outwards, both sides in a seeded order) on the compiled scene by moving the occluder and
rendering the segmentation, no simulated time, until the part of the target's pixels it covers
falls in `OCCLUSION_BAND`; the trial's scene is then built with
the occluder there and its covered fraction measured again (`covered_fraction`), from two
segmentation renders of the settled start: with the others and with them moved below the table.
Where no shift reaches the band (an occluder much smaller than the target) the nearest is taken;
the recorded fraction says what the trial saw.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import mujoco
import numpy as np

from gtd.objects import footprint_radius, object_bounds
from sim_check.grasp.scene import Clutter, TrialRenderer, TrialScene

OCCLUSION_BAND = (0.2, 0.5)
"""The covered fraction of the target's visible pixels an `--occlusion` layout aims for."""

GAP = 0.01
"""Least free space (m) between the occluder and every other object (their geoms)."""


def covered_fraction(scene: TrialScene, renderer: TrialRenderer) -> float:
    """The part of the target's pixels in the settled start that the other objects hide: 1 -
    (target pixels with the others) / (target pixels with the others moved below the table).
    The scene is reset afterwards."""
    m, d = scene.model, scene.data
    scene.reset()
    full = np.isin(renderer.render()["geom"], scene.object_geoms).sum()
    for b in scene.other_bodies:
        adr = int(m.jnt_qposadr[m.body_jntadr[b]])
        d.qpos[adr : adr + 3] = (0.0, 0.0, -1.0)  # under the table top: out of the camera's view
    mujoco.mj_forward(m, d)
    alone = np.isin(renderer.render()["geom"], scene.object_geoms).sum()
    scene.reset()
    return float(1.0 - full / alone) if alone else 0.0


def _move_xy(scene: TrialScene, body: int, xy: tuple[float, float]) -> None:
    m, d = scene.model, scene.data
    adr = int(m.jnt_qposadr[m.body_jntadr[body]])
    d.qpos[adr : adr + 2] = xy
    mujoco.mj_forward(m, d)


def _clear(scene: TrialScene, body: int, others: list[int], *, gap: float = GAP) -> bool:
    """Whether every geom of `body` is at least `gap` (m) from every geom of `others` (at the
    current poses, no simulated time)."""
    m, d = scene.model, scene.data
    mine = np.flatnonzero(m.geom_bodyid == body)
    theirs = np.flatnonzero(np.isin(m.geom_bodyid, others))
    return all(
        mujoco.mj_geomDistance(m, d, int(g1), int(g2), gap, None) >= gap
        for g1 in mine
        for g2 in theirs
    )


def _target_pixels(scene: TrialScene, renderer: TrialRenderer) -> int:
    return int(np.isin(renderer.render()["geom"], scene.object_geoms).sum())


def occluded_layout(
    build: Callable[[Clutter], TrialScene], others: Clutter, rng: np.random.Generator
) -> tuple[TrialScene, float]:
    """The trial's scene with its tallest clutter object moved between the camera and the target.

    Args:
        build: makes the trial's scene from its clutter (`others`, changed in the first's place).
        others: the clutter (at least one object); the tallest becomes the occluder.
        rng: the order the shift's two sides are tried in.

    Returns:
        The scene (settled, reset) and the covered fraction it was measured to have.
    """
    scene = build(others)
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        x0, y0 = (float(v) for v in scene.object_pos()[:2])
        cam, _ = scene.camera.pose()
        bearing = math.atan2(cam[1] - y0, cam[0] - x0)
        ux, uy = math.cos(bearing), math.sin(bearing)
        k = int(np.argmax([object_bounds(o[0])[1][2] for o in others]))  # the tallest hides most
        spec = others[k][0]
        reach = footprint_radius(scene.obj) + footprint_radius(spec)
        occluder = int(scene.other_bodies[k])
        for b in np.delete(scene.other_bodies, k):  # only the occluder covers the target now
            _move_xy(scene, int(b), (0.0, 5.0))
        _move_xy(scene, occluder, (0.0, -5.0))
        alone = _target_pixels(scene, renderer)
        sign = 1.0 if rng.random() < 0.5 else -1.0
        best, best_gap = others[k][1], math.inf
        lo, hi = OCCLUSION_BAND
        rest = [int(b) for b in scene.bodies if int(b) != occluder]
        for dist in np.linspace(reach + GAP, 0.0, 15):
            for shift in np.linspace(0.0, reach, 11):
                for s in (sign, -sign) if shift else (1.0,):
                    xy = (x0 + dist * ux - s * shift * uy, y0 + dist * uy + s * shift * ux)
                    _move_xy(scene, occluder, xy)
                    if not _clear(scene, occluder, rest):
                        continue  # it would stand in the target or another clutter object
                    frac = 1.0 - _target_pixels(scene, renderer) / max(alone, 1)
                    gap = 0.0 if lo <= frac <= hi else min(abs(frac - lo), abs(frac - hi))
                    if gap < best_gap:
                        best, best_gap = xy, gap
                    if gap == 0.0:
                        break
                if best_gap == 0.0:
                    break
            if best_gap == 0.0:
                break
    finally:
        renderer.close()
    moved: Clutter = tuple((spec, best, o[2]) if i == k else o for i, o in enumerate(others))
    scene = build(moved)
    renderer = TrialRenderer(scene)
    try:
        return scene, covered_fraction(scene, renderer)
    finally:
        renderer.close()
