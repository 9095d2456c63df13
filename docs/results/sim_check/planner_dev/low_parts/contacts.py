"""Where a low part is held: our held grasps of one trial, the hand bodies touching it at the end of
the held lift and its strict test (development only).

    PYTHONPATH=$PWD python docs/results/sim_check/planner_dev/low_parts/contacts.py \
        OBJECTS.yaml OBJECT TRIAL SEED
"""

from __future__ import annotations

import math
import sys

import mujoco
import numpy as np

import sim_check.trial as T
from sim_check.grasp.attempt import STATE
from sim_check.grasp.ours import plan
from sim_check.grasp.preshapes import reach
from sim_check.grasp.scene import TrialRenderer
from sim_check.grasp.search import Budget
from sim_check.spec import TrialSpec, object_index, object_names

objects, name, trial, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
object_names(objects)
spec = TrialSpec("shadow", name, trial, seed, True, None, Budget(40, 3), None, placement="table")
scene = T.trial_scene(spec)
renderer = TrialRenderer(scene)
scene.reset()
frame = renderer.frame()
seen = T.frame_omega(frame, scene, None, roi=None, with_alternatives=False, roi_mask="support")
rng = np.random.default_rng([seed, object_index(name), trial, 1])
res = plan(scene, frame, seen.omega, rng=rng, budget=spec.budget, config=spec.attempt)
m, d, body = scene.model, scene.data, scene.object_body
opened = reach(scene.hand, "precision")
print(
    f"precision, open: thumb tip y {opened.thumb[0][1]:.3f} m, the closing fingers' mean tip y "
    f"{opened.fingers[0][1]:.3f} m (palm frame)"
)
for a in res.feasible:
    print(
        f"held {a.grasp.grasp_type}: strict {a.strict}, moved {a.moved * 1e3:.1f} mm, turned {math.degrees(a.turned):.1f} deg"
    )
    mujoco.mj_setState(m, d, a.state, STATE)
    mujoco.mj_step(m, d)
    touching = sorted(
        {
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[g]))
            for c in d.contact[: d.ncon]
            if body in (m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2])
            for g in (c.geom1, c.geom2)
            if m.geom_bodyid[g] != body
        }
    )
    p, r = scene.palm_pose()
    print(f"  hand bodies touching it: {', '.join(touching)}")
    print(f"  its centre in the palm frame (m): {np.round(r.T @ (d.xpos[body] - p), 3)}")
renderer.close()
