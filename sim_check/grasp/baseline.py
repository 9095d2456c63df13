"""The baseline planner of Veres et al. (2017), as the paper ran it: random normal sampling.

Each attempt samples a random point of the object's surface with its normal, puts the palm (its
contact point, the centre of the palm's contact surface: the site `palm_centre` of every hand) along
the normal at 0.07 m from the surface with random jitter (+-3 cm along the normal, +-10 degrees about
the palm's x and y axes, any angle about z) and tries the power grasp, up to 40 attempts. From that
stand-off the hand approaches along the normal until it first touches the object (a guarded move:
without it the Shadow hand's fingers, which curl in front of the palm, cannot reach an object 7 cm
away and the baseline would close on air). Unlike ours it
knows the object's geometry (the simulator's model), not the picture. Surface points come from rays
cast at the object from random directions outside it; a ray that meets the table or misses is drawn
again (those points cannot be reached by a hand), which does not count as an attempt. Every
candidate is sampled on the freshly reset scene (the object at rest where the trial put it, the hand
parked out of the way), never on the state a previous attempt left.

With `--target none` it is told no target: each candidate samples an object drawn from every object
the frame shows.

It shares `sim_check.grasp.search.search`, `execute` and the kinematic pre-filter (`TableFilter`: a pose
whose palm would touch the table is skipped without an attempt) with ours: the same scene, attempt,
budget and counting rule. It also gets the same hand calibration: the palm spot its power pre-shape
closes on (`PreShape.shift` and `side`, the Shadow hand's upper palm 5 cm towards the fingers from
the palm contact point) faces the sampled surface point, as ours faces p' with it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence

import mujoco
import numpy as np

from sim_check.grasp.attempt import AttemptConfig
from sim_check.grasp.geometry import Grasp, grasp_at, palm_frame, perturb
from sim_check.grasp.scene import TrialScene
from sim_check.grasp.search import PAPER_BUDGET, Budget, PlanResult, TableFilter, search

OFFSET = 0.07
JITTER = 0.03
TILT = math.radians(10)


def sample_surface(
    scene: TrialScene, rng: np.random.Generator, *, tries: int = 1000, body: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """A random surface point of the object with its outward unit normal.

    Args:
        scene: the scene (its current state; call after `reset()`).
        rng: random generator.
        tries: rays to cast before giving up.
        body: the body id of the object to sample (None: the target, `scene.object_body`).

    Returns:
        point (3,), normal (3,) in world.

    Raises:
        RuntimeError: no ray hit the object (e.g. it is not in the scene).
    """
    m, d = scene.model, scene.data
    body = scene.object_body if body is None else body
    centre = d.xipos[body].copy()
    obj = set(np.flatnonzero(m.geom_bodyid == body).tolist())  # mesh pieces too
    geomid = np.zeros(1, dtype=np.int32)
    normal = np.zeros(3)
    for _ in range(tries):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        origin = centre + 0.5 * u
        dist = mujoco.mj_ray(m, d, origin, -u, None, 1, -1, geomid, normal)
        if dist >= 0 and int(geomid[0]) in obj:
            return origin - dist * u, normal / np.linalg.norm(normal)
    raise RuntimeError(f"no ray of {tries} hit the object")


def baseline_candidates(
    scene: TrialScene, rng: np.random.Generator, *, bodies: Sequence[int] | None = None
) -> Iterator[Grasp]:
    """Random-normal grasps, forever: power pre-shape, palm along the normal at 0.07 m +- jitter,
    the pre-shape's closing spot facing the point (the hand's calibration, as ours).

    Args:
        scene: the scene; it is reset before every sample, so each candidate comes from the settled
            start whatever the attempts in between did to the scene.
        rng: random generator.
        bodies: body ids to sample from, one drawn at random per candidate (`--target none`:
            every visible object); None: the target.
    """
    pre = scene.hand.preshape("power")
    while True:
        scene.reset()
        body = None if bodies is None else int(rng.choice(np.asarray(bodies)))
        point, normal = sample_surface(scene, rng, body=body)
        rot = palm_frame(-normal)
        base = grasp_at("power", point, rot, OFFSET, pre.shift, pre.side, guarded=True)
        yield perturb(
            base,
            point,
            d=float(rng.uniform(-JITTER, JITTER)),
            alpha=float(rng.uniform(-TILT, TILT)),
            beta=float(rng.uniform(-TILT, TILT)),
            gamma=float(rng.uniform(-math.pi, math.pi)),
        )


def plan_baseline(
    scene: TrialScene,
    *,
    rng: np.random.Generator,
    budget: Budget = PAPER_BUDGET,
    config: AttemptConfig | None = None,
    clearance: float = 0.005,
    bodies: Sequence[int] | None = None,
) -> PlanResult:
    """The baseline's search on a scene.

    Args:
        scene: the trial scene (the same one ours plans in).
        rng: random generator of the samples.
        budget: attempts and held grasps (`Budget`, the same as ours).
        config: attempt settings (the same as ours).
        clearance: palm-table distance (m) of the shared pre-filter (the same as ours).
        bodies: the objects to sample (`baseline_candidates`); None: the target.
    """
    t0 = time.perf_counter()
    return search(
        scene,
        baseline_candidates(scene, rng, bodies=bodies),
        method="baseline",
        budget=budget,
        config=config,
        started=t0,
        prefilter=TableFilter(scene, clearance=clearance),
    )
