"""The strict test with and without the settle rule on the same held states (ours' and the baseline's
attempts on tune objects): outcomes must agree."""
import sys, time, json
import numpy as np
from sim_check.spec import TrialSpec, object_names, object_index
from sim_check.grasp.search import Budget, TableFilter, local_search_candidates
from sim_check.grasp.attempt import AttemptConfig, execute, strict_test
from sim_check.grasp.baseline import baseline_candidates
from sim_check.grasp.ours import prior_pregrasp
from sim_check.trial import trial_scene, frame_omega
from sim_check.grasp.scene import TrialRenderer

names = object_names(sys.argv[1]) if len(sys.argv) > 1 else object_names("tune")
seed = int(sys.argv[2]) if len(sys.argv) > 2 else 3
on, off = AttemptConfig(), AttemptConfig(push_settle=False)
out = []
for obj in names:
    spec = TrialSpec(hand="shadow", object=obj, trial=0, seed=seed, oracle=True, checkpoint=None, budget=Budget(40, 3), snapshot_dir=None)
    scene = trial_scene(spec)
    r = TrialRenderer(scene); scene.reset(); frame = r.frame(); om = frame_omega(frame, scene, None).omega; r.close()
    f = TableFilter(scene)
    base, pivot = prior_pregrasp(scene, frame.depth, om, gap=f.gap)
    rng = np.random.default_rng(0)
    for method, cands in (("ours", local_search_candidates(base, pivot, rng=rng)), ("baseline", baseline_candidates(scene, np.random.default_rng(1)))):
        held = tried = 0
        for g in cands:
            if tried >= 8 or held >= 3:
                break
            if not f(g):
                continue
            tried += 1
            res = execute(scene, g, config=off, strict=False)
            if not res.success:
                continue
            held += 1
            t0 = time.perf_counter(); a = strict_test(scene, res, config=off); ta = time.perf_counter() - t0
            t0 = time.perf_counter(); b = strict_test(scene, res, config=on); tb = time.perf_counter() - t0
            row = dict(obj=obj, method=method, full=a.strict, settle=b.strict, moved_full=round(a.moved*1000, 2), moved_settle=round(b.moved*1000, 2),
                       turned_full=round(np.degrees(a.turned), 2), turned_settle=round(np.degrees(b.turned), 2),
                       steps_full=a.phase_steps["push"], steps_settle=b.phase_steps["push"], s_full=round(ta, 3), s_settle=round(tb, 3))
            print(json.dumps(row), flush=True)
            out.append(row)
agree = sum(r["full"] == r["settle"] for r in out)
print(f"agree {agree}/{len(out)}; push steps full {sum(r['steps_full'] for r in out)} settle {sum(r['steps_settle'] for r in out)}")
