"""Profile ours' plan on one trial: total, mj_step, strict test, attempts (cProfile)."""
import sys, cProfile, pstats, io, time
import numpy as np
from sim_check.spec import TrialSpec, object_names
object_names("tune")
try:
    from sim_check.spec import object_index
except ImportError:  # older code: the same rule inline
    from gtd.objects import OBJECTS
    def object_index(name): return sorted(OBJECTS).index(name)
from sim_check.grasp.search import Budget
from sim_check.trial import trial_scene, frame_omega
from sim_check.grasp.scene import TrialRenderer
from sim_check.grasp.ours import plan
for arg in sys.argv[1:]:
    obj, trial = arg.split(":"); trial = int(trial); seed = 1
    spec = TrialSpec(hand="shadow", object=obj, trial=trial, seed=seed, oracle=True, checkpoint=None, budget=Budget(40, 3), snapshot_dir=None)
    scene = trial_scene(spec); r = TrialRenderer(scene); scene.reset(); frame = r.frame()
    om = frame_omega(frame, scene, None).omega
    pr = cProfile.Profile(); pr.enable()
    res = plan(scene, frame, om, rng=np.random.default_rng([seed, object_index(obj), trial, 1]), budget=Budget(40, 3))
    pr.disable(); r.close()
    st = pstats.Stats(pr); st.calc_callees()
    def cum(name):
        return sum(v[3] for k, v in st.stats.items() if k[2] == name or k[2].endswith(f"._functions.{name}>"))
    def calls(name):
        return sum(v[1] for k, v in st.stats.items() if k[2] == name or k[2].endswith(f"._functions.{name}>"))
    steps = sum(a.steps for a in res.tried)
    print(f"{obj} t{trial}: plan {res.seconds:.2f} s, attempts {len(res.tried)}, held {len(res.feasible)}, sim steps {steps}, "
          f"mj_step {cum('mj_step'):.2f} s ({calls('mj_step')} calls), execute {cum('execute'):.2f} s, strict_test {cum('strict_test'):.2f} s, "
          f"grasp_quality {cum('grasp_quality'):.2f} s, prior_pregrasp {cum('prior_pregrasp'):.2f} s, checks {res.checks}")
