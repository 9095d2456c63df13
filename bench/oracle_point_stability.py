"""How stable is the oracle's own grasp point p? The ceiling on "p' within 2 cm of the oracle's".

    python bench/oracle_point_stability.py [--seed 1] [--trials 5] [--sigma 1.0]

On the grasping experiment's trial frames (as `gtd-sim-check --vision-only` renders them), the
oracle's maps (ground-truth masks, 0/1) are blurred with a Gaussian of `--sigma` pixels, the soft
edges of a model that is right everywhere else, and Ω is computed again in the same ROI. It prints
how often s* stays the same and the 3D distance between the two back-projected points p', per
object: what a perfect-but-smooth network could reach at best. Needs `sim_check.vision_check`
(`gtd-sim-check --vision-only`).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--trials", type=int, default=5)
    p.add_argument("--sigma", type=float, default=1.0)
    p.add_argument("--hand", default="shadow")
    args = p.parse_args()

    import cv2

    from gtd.objects import OBJECTS, YCB6
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import TrialScene, oracle_masks, start_frame, trial_camera
    from sim_check.spec import placement
    from sim_check.vision.analysis import analyze_image
    from sim_check.vision.saliency import saliency_map
    from sim_check.vision_check import oracle_omega

    errors: dict[str, list[float]] = {}
    same = 0
    for obj in YCB6:
        for t in range(args.trials):
            xy, yaw = placement(args.seed, obj, t)
            camera = trial_camera()
            scene = TrialScene(get_hand(args.hand), OBJECTS[obj], xy=xy, yaw=yaw, camera=camera)
            frame = start_frame(scene)
            sal = saliency_map(frame["image"], mode="fast")
            truth = oracle_omega(frame, scene, saliency=sal)
            gt = oracle_masks(frame["geom"], scene).astype(np.float32)
            soft = np.stack([cv2.GaussianBlur(m, (0, 0), args.sigma) for m in gt])
            other = analyze_image(frame["image"], probs=soft, saliency=sal).omegas[0]
            same += other.grasp_type == truth.grasp_type
            pts = camera.backproject(frame["depth"], np.array([other.point, truth.point]))
            errors.setdefault(obj, []).append(float(np.linalg.norm(pts[0] - pts[1])) * 1000)
    allerr = np.array([e for v in errors.values() for e in v])
    n = len(allerr)
    print(
        f"oracle vs oracle blurred (sigma {args.sigma} px), seed {args.seed}, {args.trials} trials "
        f"x {len(YCB6)} objects: s* same in {same}/{n}; p' within 20 mm in "
        f"{int((allerr <= 20).sum())}/{n} ({100 * np.mean(allerr <= 20):.0f} %), median "
        f"{np.median(allerr):.1f} mm"
    )
    for obj, v in errors.items():
        print(f"  {obj:<16} " + " ".join(f"{e:6.1f}" for e in v))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
