"""The baseline's first held juice_box grasp of `settle_s1` (seed 1, trial 1): the strict test in
full and the settling one, from the same kept held state.

usage: PYTHONPATH=CODE python settle_flip.py
"""

import numpy as np

from sim_check.grasp.attempt import AttemptConfig, execute, strict_test
from sim_check.grasp.baseline import baseline_candidates
from sim_check.grasp.search import Budget, TableFilter
from sim_check.spec import TrialSpec, object_index, object_names
from sim_check.trial import trial_scene

object_names("tune")
obj, seed, trial = "juice_box", 1, 1
spec = TrialSpec(
    hand="shadow", object=obj, trial=trial, seed=seed, oracle=True, checkpoint=None,
    budget=Budget(40, 3), snapshot_dir=None,
)  # fmt: skip
scene = trial_scene(spec)
scene.reset()
keep = TableFilter(scene)
held, attempts = None, 0
for grasp in baseline_candidates(scene, np.random.default_rng([seed, object_index(obj), trial, 2])):
    if not keep(grasp):
        continue
    attempts += 1
    res = execute(scene, grasp, config=AttemptConfig(push_settle=False), strict=False)
    if res.success:
        held = res
        break
assert held is not None
for name, cfg in (("full", AttemptConfig(push_settle=False)), ("settling", AttemptConfig())):
    r = strict_test(scene, held, config=cfg)
    print(
        f"attempt {attempts}: {name:8s} strict {int(r.strict)}  moved {1000 * r.moved:.2f} mm"
        f"  turned {np.degrees(r.turned):.2f} deg  push steps {r.phase_steps['push']}"
    )
