"""How often Ω's point lies on the object, on development frames (no grasping).

usage: python probe.py OBJECTS SEED TRIALS [--placement table] [--hand shadow] [--roi-mask support]

Each trial's frame is rendered as `gtd-sim-check` renders it (`trial_scene`, `TrialRenderer`);
Ω comes from `frame_omega` with the oracle's maps (VOCUS2's ROI, as a trial takes it; the
`before_*.txt` outputs ran with planner-v8, whose ROI is `--roi-mask none`'s). Prints a
line per frame whose point misses the object, then the count.
"""

import argparse

from sim_check.grasp.scene import Frame, start_frame
from sim_check.grasp.search import PAPER_BUDGET
from sim_check.spec import TrialSpec, object_names
from sim_check.trial import frame_omega, point_on_target, trial_scene


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("objects")
    ap.add_argument("seed", type=int)
    ap.add_argument("trials", type=int)
    ap.add_argument("--placement", default="table")
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--roi-mask", default="support")
    args = ap.parse_args()
    assert 0 <= args.seed <= 9, "development seeds only"
    names = object_names(args.objects)
    frames = missed = 0
    for obj in names:
        for t in range(args.trials):
            spec = TrialSpec(
                args.hand,
                obj,
                t,
                args.seed,
                True,
                None,
                PAPER_BUDGET,
                None,
                placement=args.placement,
            )
            scene = trial_scene(spec)
            frame = Frame(**start_frame(scene))
            omega = frame_omega(frame, scene, None, roi_mask=args.roi_mask).omega
            frames += 1
            if not point_on_target(frame, scene, omega.point):
                missed += 1
                print(f"miss {obj} trial {t}: point {omega.point}")
    print(
        f"{args.objects} seed {args.seed} {args.placement} roi_mask {args.roi_mask}: "
        f"{missed} of {frames} frames miss"
    )


if __name__ == "__main__":
    main()
