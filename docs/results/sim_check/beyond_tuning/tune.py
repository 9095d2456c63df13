"""ours only, oracle prior, dev seeds: python tune.py OBJ SEEDS TRIALS MAXATT 'json overrides'"""
import sys, json, time, dataclasses
import numpy as np
import sim_check.hands as H
obj, seeds, trials, maxatt = sys.argv[1], [int(s) for s in sys.argv[2].split(",")], int(sys.argv[3]), int(sys.argv[4])
over = json.loads(sys.argv[5]) if len(sys.argv) > 5 else {}
hand_name = over.pop("hand", "shadow")
orig = {"shadow": H._shadow_preshapes, "barrett": H._barrett_preshapes}[hand_name]
def patched():
    pre = dict(orig())
    for gt, o in over.items():
        p = pre[gt]
        ctrl = dict(p.ctrl); ctrl.update({(f"robot0:A_{k}" if hand_name == "shadow" else k): v for k, v in o.get("ctrl", {}).items()})
        pre[gt] = dataclasses.replace(p, offset=o.get("offset", p.offset), shift=o.get("shift", p.shift), lateral=o.get("lateral", p.lateral), from_above=o.get("from_above", p.from_above), ctrl=tuple(ctrl.items()))
    return pre
if hand_name == "shadow": H._shadow_preshapes = patched
else: H._barrett_preshapes = patched
from sim_check.experiment import placement, _probs
from sim_check.analysis import visual_analysis
from sim_check.planner import AttemptConfig, plan_from_prior
from sim_check.scene import TrialRenderer, TrialScene, trial_camera
from gtd.objects import OBJECTS
res_all = []
t0 = time.perf_counter()
for seed in seeds:
    for t in range(trials):
        xy, yaw = placement(seed, obj, t)
        scene = TrialScene(H.get_hand(hand_name), OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
        r = TrialRenderer(scene); scene.reset(); frame = r.render(); r.close()
        probs, th = _probs(frame, scene, None)
        om = visual_analysis(frame["image"], probs, count=1, mode="fast", thresholds=th)[0][0]
        x, y, w, h = om.roi
        region = np.zeros(probs.shape[1:], bool)
        region[y:y+h, x:x+w] = probs[om.grasp_index, y:y+h, x:x+w] >= 0.5
        base = [seed, sorted(OBJECTS).index(obj), t]
        res = plan_from_prior(scene, frame["depth"], om.point, om.grasp_type, region=region,
                              rng=np.random.default_rng([*base, 1]), max_attempts=maxatt, n_feasible=1, config=AttemptConfig())
        causes = {}
        for a in res.tried: causes[a.cause] = causes.get(a.cause, 0) + 1
        res_all.append(res)
        print(seed, t, om.grasp_type, "succ", int(res.success), "strict", int(bool(res.best and res.best.strict)), "att", res.attempts, causes, f"{res.seconds:.1f}s", flush=True)
n = len(res_all); ok = [r for r in res_all if r.success]
print(f"SUMMARY {obj} {over}: success {len(ok)}/{n}, strict {sum(bool(r.best.strict) for r in ok)}, attempts(success) {np.mean([r.attempts for r in ok]) if ok else float('nan'):.2f}, wall {time.perf_counter()-t0:.0f}s")
