"""The strict test in full and settling (`AttemptConfig.push_settle`) on the same held states:
ours' and the baseline's first attempts (up to 8, up to 3 held) on trial 0 of each object.

usage: PYTHONPATH=CODE python settle_check.py OBJECTS SEED   (e.g. tune 4)
"""

import json
import sys
import time

import numpy as np

from sim_check.grasp.attempt import AttemptConfig, execute, strict_test
from sim_check.grasp.baseline import baseline_candidates
from sim_check.grasp.ours import prior_pregrasp
from sim_check.grasp.scene import TrialRenderer
from sim_check.grasp.search import Budget, TableFilter, local_search_candidates
from sim_check.spec import TrialSpec, object_names
from sim_check.trial import frame_omega, trial_scene

names = object_names(sys.argv[1])
seed = int(sys.argv[2])
on, off = AttemptConfig(), AttemptConfig(push_settle=False)
out = []
for obj in names:
    spec = TrialSpec(
        hand="shadow", object=obj, trial=0, seed=seed, oracle=True, checkpoint=None,
        budget=Budget(40, 3), snapshot_dir=None,
    )  # fmt: skip
    scene = trial_scene(spec)
    renderer = TrialRenderer(scene)
    scene.reset()
    frame = renderer.frame()
    omega = frame_omega(frame, scene, None).omega
    renderer.close()
    keep = TableFilter(scene)
    base, pivot = prior_pregrasp(scene, frame.depth, omega, gap=keep.gap)
    methods = (
        ("ours", local_search_candidates(base, pivot, rng=np.random.default_rng(0))),
        ("baseline", baseline_candidates(scene, np.random.default_rng(1))),
    )
    for method, candidates in methods:
        held = tried = 0
        for grasp in candidates:
            if tried >= 8 or held >= 3:
                break
            if not keep(grasp):
                continue
            tried += 1
            res = execute(scene, grasp, config=off, strict=False)
            if not res.success:
                continue
            held += 1
            t0 = time.perf_counter()
            a = strict_test(scene, res, config=off)
            t1 = time.perf_counter()
            b = strict_test(scene, res, config=on)
            t2 = time.perf_counter()
            row = {
                "obj": obj, "method": method, "full": a.strict, "settle": b.strict,
                "moved_full": round(a.moved * 1000, 2), "moved_settle": round(b.moved * 1000, 2),
                "turned_full": round(float(np.degrees(a.turned)), 2),
                "turned_settle": round(float(np.degrees(b.turned)), 2),
                "steps_full": a.phase_steps["push"], "steps_settle": b.phase_steps["push"],
                "s_full": round(t1 - t0, 3), "s_settle": round(t2 - t1, 3),
            }  # fmt: skip
            print(json.dumps(row), flush=True)
            out.append(row)
agree = sum(r["full"] == r["settle"] for r in out)
full_steps = sum(r["steps_full"] for r in out)
settle_steps = sum(r["steps_settle"] for r in out)
print(f"agree {agree}/{len(out)}; push steps full {full_steps} settle {settle_steps}")
