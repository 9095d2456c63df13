"""Ours' plan of single trials under cProfile: wall time, attempts, simulation steps and where
the time goes (seed 1, tune objects).

usage: PYTHONPATH=CODE python profile.py OBJECT:TRIAL [OBJECT:TRIAL ...]
"""

import cProfile
import pstats
import sys

import numpy as np

from sim_check.grasp.ours import plan
from sim_check.grasp.scene import TrialRenderer
from sim_check.grasp.search import Budget
from sim_check.spec import TrialSpec, object_names
from sim_check.trial import frame_omega, trial_scene

try:
    from sim_check.spec import object_index
except ImportError:  # older code (planner-v1): the same rule inline
    from gtd.objects import OBJECTS

    def object_index(name: str) -> int:
        return sorted(OBJECTS).index(name)


def seconds_in(stats: pstats.Stats, name: str) -> tuple[float, int]:
    """Cumulative seconds and calls of the functions called `name` (also MuJoCo's built-ins)."""
    rows = [
        v
        for k, v in stats.stats.items()  # type: ignore[attr-defined]
        if k[2] == name or k[2].endswith(f"._functions.{name}>")
    ]
    return sum(v[3] for v in rows), sum(v[1] for v in rows)


object_names("tune")
SEED = 1
for arg in sys.argv[1:]:
    obj, trial = arg.split(":")[0], int(arg.split(":")[1])
    spec = TrialSpec(
        hand="shadow", object=obj, trial=trial, seed=SEED, oracle=True, checkpoint=None,
        budget=Budget(40, 3), snapshot_dir=None,
    )  # fmt: skip
    scene = trial_scene(spec)
    renderer = TrialRenderer(scene)
    scene.reset()
    frame = renderer.frame()
    omega = frame_omega(frame, scene, None).omega
    profile = cProfile.Profile()
    profile.enable()
    rng = np.random.default_rng([SEED, object_index(obj), trial, 1])
    res = plan(scene, frame, omega, rng=rng, budget=Budget(40, 3))
    profile.disable()
    renderer.close()
    stats = pstats.Stats(profile)
    parts = {n: seconds_in(stats, n) for n in ("mj_step", "execute", "strict_test", "grasp_quality", "prior_pregrasp")}  # fmt: skip
    print(
        f"{obj} t{trial}: plan {res.seconds:.2f} s, attempts {len(res.tried)}, held"
        f" {len(res.feasible)}, sim steps {sum(a.steps for a in res.tried)}, mj_step"
        f" {parts['mj_step'][0]:.2f} s ({parts['mj_step'][1]} calls), execute"
        f" {parts['execute'][0]:.2f} s, strict_test {parts['strict_test'][0]:.2f} s, grasp_quality"
        f" {parts['grasp_quality'][0]:.2f} s, prior_pregrasp {parts['prior_pregrasp'][0]:.2f} s,"
        f" checks {res.checks}"
    )
