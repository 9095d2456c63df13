"""Does the model's lean to `precision` on unseen shapes come from the training prior? s* by
Eq. 1 on prior-adjusted maps (post-hoc logit adjustment, Menon et al. 2021: each type's logit
minus tau times its centred log pixel frequency in the sim recipe's train split,
docs/results/train/curve/stats_train.txt), p from the chosen type's own map as in the loop, scored
as `gtd-sim-check --vision-only` scores `accepted`, on the same trial frames.
Run from the repository root:
  OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYTHONPATH=$PWD python docs/results/vision/logit_adjust/probe.py CHECKPOINT tune 7 10"""

import sys

import numpy as np

ck, objs, seed, trials = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
from models.predictor import load_predictor

pred = load_predictor(ck)
from gtd.objects import OBJECTS
from gtd.taxonomy import GRASP_TYPES
from sim_check.spec import object_names, placement
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene, start_frame, trial_camera
from sim_check.vision.analysis import analyze_image, analyse_roi, grasp_type_scores
from sim_check.vision.saliency import saliency_map
from sim_check.vision_check import point_checks

freq = np.array([0.0119, 0.0025, 0.0067, 0.0041, 0.0261, 0.0010])
lf = np.log(freq) - np.log(freq).mean()
taus = [0.0, 0.25, 0.5, 0.75, 1.0]
res = {t: [] for t in taus}
names = object_names([objs])
for obj in names:
    for t in range(trials):
        xy, yaw = placement(seed, obj, t)
        camera = trial_camera(width=640, height=480)
        scene = TrialScene(get_hand("shadow"), OBJECTS[obj], xy=xy, yaw=yaw, camera=camera)
        frame = start_frame(scene)
        sal = saliency_map(frame["image"], mode="fast")
        a = analyze_image(frame["image"], predictor=pred, depth=frame["depth"], saliency=sal)
        probs, roi = a.probs, a.omegas[0].roi
        p = np.clip(probs.astype(np.float64), 1e-6, 1 - 1e-6)
        logit = np.log(p / (1 - p))
        for tau in taus:
            adj = 1 / (1 + np.exp(-(logit - tau * lf[:, None, None])))
            s = GRASP_TYPES[int(np.argmax(grasp_type_scores(adj.astype(np.float32), roi)))]
            om = analyse_roi(probs, roi, grasp_type=s)
            c = point_checks(frame["geom"], scene, om.point, s)
            res[tau].append((obj, t, s, c["accepted"]))
for tau in taus:
    r = res[tau]
    by = {}
    for o, _, s, acc in r:
        by.setdefault(o, []).append((s, acc))
    print(
        f"tau {tau}: accepted {100 * np.mean([x[3] for x in r]):.1f} % of {len(r)};",
        " ".join(
            f"{o}:{sum(a for _, a in v)}/{len(v)}({max(sorted({s for s, _ in v}), key=[s for s, _ in v].count)})"
            for o, v in by.items()
        ),
        flush=True,
    )
