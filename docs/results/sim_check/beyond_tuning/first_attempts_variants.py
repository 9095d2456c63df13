"""Diagnostic: outcome of the first N candidates (ours and baseline) under physics variants."""
import argparse, itertools, json, sys, time
from collections import Counter
from multiprocessing import Pool
import numpy as np
sys.path.insert(0, "/work/main"); sys.path.insert(0, "/work/main/bench")
import mujoco
from gtd.objects import OBJECTS, YCB6
from sim_check.grasp import hands as H
from sim_check.grasp import planner as P

ARGS = None

def patch(a):
    orig = H._load_shadow
    def load():
        spec = orig()
        for act in spec.actuators:
            n = act.name
            if a.kp != 1.0 and not n.endswith(("J3", "J4")) or (a.kp_all and a.kp != 1.0):
                act.gainprm[0] *= a.kp
                act.biasprm[1] *= a.kp
            if a.frc != 1.0:
                act.forcerange = [v * a.frc for v in act.forcerange]
        for g in spec.geoms:
            if a.fingerfric and g.name.startswith("robot0:C_"):
                g.friction = [1.0, 0.005, 0.0001]
        return spec
    H._load_shadow = load

def run(job):
    a = ARGS
    patch(a)
    from bench_attempt import ours_candidates
    from sim_check.experiment import placement
    from sim_check.grasp.baseline import baseline_candidates
    from sim_check.grasp.scene import TrialScene, trial_camera
    obj, seed, trial = job
    hand = H.get_hand(a.hand)
    if a.squeeze is not None:
        import dataclasses
        hand = dataclasses.replace(hand, squeeze=a.squeeze)
    if a.thr is not None:
        import dataclasses
        hand = dataclasses.replace(hand, force_threshold=a.thr)
    if a.off is not None:
        import dataclasses
        pre = dict(hand.preshapes)
        for t in ("large_wrap", "small_wrap", "power"):
            pre[t] = dataclasses.replace(pre[t], offset=a.off)
        hand = dataclasses.replace(hand, preshapes=pre)
    if a.curl or a.off2 is not None:
        import dataclasses
        pre = dict(hand.preshapes)
        for t in a.types.split(","):
            ctrl = dict(pre[t].ctrl)
            if a.curl:
                j2, j1 = map(float, a.curl.split(","))
                for k in ("FF", "MF", "RF", "LF"):
                    ctrl[f"robot0:A_{k}J2"] = j2; ctrl[f"robot0:A_{k}J1"] = j1
            pre[t] = dataclasses.replace(pre[t], ctrl=tuple(ctrl.items()), offset=pre[t].offset if a.off2 is None else a.off2)
        hand = dataclasses.replace(hand, preshapes=pre)
    xy, yaw = placement(seed, obj, trial)
    scene = TrialScene(hand, OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
    scene.model.opt.noslip_iterations = a.noslip
    if a.solref:
        for gid in scene.object_geoms: scene.model.geom_solref[gid, 0] = a.solref
    if a.imp:
        scene.model.opt.impratio = a.imp
    f = P.TableFilter(scene)
    cfg = P.AttemptConfig(squeeze_s=a.squeeze_s, stop_force=a.stop)
    out = {}
    for meth in ("ours", "base"):
        gen = ours_candidates(scene, f) if meth == "ours" else baseline_candidates(scene, np.random.default_rng([seed, 7]))
        gs = list(itertools.islice((g for g in gen if f(g)), a.n))
        c = Counter()
        if meth == "ours" and (a.dy or a.dx):
            gs = [P.Grasp(g.grasp_type, g.position + a.dy * g.rotation[:, 1] + a.dx * g.rotation[:, 0], g.rotation, None if g.target is None else g.target + a.dy * g.rotation[:, 1]+ a.dx * g.rotation[:, 0]) for g in gs]
        for g in gs:
            r = P.execute(scene, g, config=cfg, strict=True)
            c[r.cause] += 1
        out[meth] = c
    return obj, out

def main():
    global ARGS
    p = argparse.ArgumentParser()
    p.add_argument("--hand", default="shadow")
    p.add_argument("--kp", type=float, default=1.0)
    p.add_argument("--kp-all", action="store_true")
    p.add_argument("--frc", type=float, default=1.0)
    p.add_argument("--fingerfric", action="store_true")
    p.add_argument("--squeeze", type=float)
    p.add_argument("--squeeze-s", type=float, default=0.25)
    p.add_argument("--thr", type=float)
    p.add_argument("--dy", type=float, default=0.0)
    p.add_argument("--dx", type=float, default=0.0)
    p.add_argument("--noslip", type=int, default=0)
    p.add_argument("--solref", type=float, default=0.0)
    p.add_argument("--imp", type=float, default=0.0)
    p.add_argument("--off", type=float)
    p.add_argument("--stop", type=float, default=4.0)
    p.add_argument("--curl", default="")
    p.add_argument("--off2", type=float)
    p.add_argument("--types", default="small_wrap,precision")
    p.add_argument("--n", type=int, default=4)
    p.add_argument("--seeds", default="0,1")
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--objects", default=",".join(YCB6))
    ARGS = p.parse_args()
    jobs = [(o, s, t) for o in ARGS.objects.split(",") for s in map(int, ARGS.seeds.split(",")) for t in range(ARGS.trials)]
    t0 = time.time()
    tot = {"ours": Counter(), "base": Counter()}
    per = {}
    with Pool(2) as pool:
        for obj, out in pool.imap_unordered(run, jobs):
            for m in out:
                tot[m] += out[m]
                per.setdefault((obj, m), Counter()).update(out[m])
    for (obj, m), c in sorted(per.items()):
        print(f"  {obj:16s} {m}: {dict(c)}")
    for m in tot:
        n = sum(tot[m].values())
        ok = tot[m]["held"] + tot[m]["strict"]
        print(f"{m}: {n} attempts held {ok/n:.2f} strict {tot[m]['held']/n:.2f} {dict(tot[m])}")
    print(f"wall {time.time()-t0:.0f}s args {vars(ARGS)}")

if __name__ == "__main__":
    main()
