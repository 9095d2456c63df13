"""Planning benchmark: ours (oracle prior) against the random-normal baseline in the same run.

Runs `gtd-sim-check` trials on all six YCB objects (same scenes, same 40-attempt budget, the same
kinematic pre-filter and the same search on to K held grasps for both methods) and prints, with the
definitions of Table 2 (`sim_check.experiment.summarise`): success with its 95 % Wilson interval,
strict success (push test), attempts until the first feasible grasp over the successful trials and
over all trials (a failed trial counts its budget), and seconds per plan, then the ratios
baseline/ours measured in this run.

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/bench_planning.py --hand gripper --trials 1
"""

from __future__ import annotations

import argparse
import time

from gtd.objects import YCB6
from sim_check.grasp.search import Budget
from sim_check.report import summarise
from sim_check.spec import TrialSpec, seed_kind
from sim_check.trial import trial_rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="gripper", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--objects", default=",".join(YCB6), help="comma list (default: the six YCB)")
    p.add_argument("--trials", type=int, default=1, help="trials per object")
    p.add_argument("--seed", type=int, default=0, help="0-9 development, 100+ report seeds")
    p.add_argument("--max-attempts", type=int, default=40)
    p.add_argument("--n-feasible", type=int, default=3)
    args = p.parse_args()
    objects = args.objects.split(",")
    rows = []
    t0 = time.perf_counter()
    for obj in objects:
        for t in range(args.trials):
            budget = Budget(args.max_attempts, args.n_feasible)
            spec = TrialSpec(args.hand, obj, t, args.seed, True, None, budget, None)
            rows += trial_rows(spec)
    wall = time.perf_counter() - t0
    stats = {m: per["mean"] for m, per in summarise(rows, objects).items()}
    print(f"{args.hand}, {len(objects)} objects x {args.trials} trials, seed {args.seed} "
          f"({seed_kind(args.seed)}), budget {args.max_attempts}, K = {args.n_feasible}")  # fmt: skip
    for m, s in stats.items():
        lo, hi = s["success_ci95"]
        print(f"{m:9s} success {100 * s['success']:5.1f} % [{100 * lo:.0f}, {100 * hi:.0f}]  "
              f"strict {100 * s['success_strict']:5.1f} %  attempts {s['attempts_success']:5.1f} "
              f"(all trials {s['attempts_all']:5.1f}, spent {s['attempts_total']:5.1f})  "
              f"seconds/plan {s['seconds']:6.2f}")  # fmt: skip
    b, o = stats["baseline"], stats["prior"]
    print(f"ratio baseline/ours: attempts (all trials) {b['attempts_all'] / o['attempts_all']:.2f}x, "
          f"seconds/plan {b['seconds'] / o['seconds']:.2f}x; success ours - baseline "
          f"{100 * (o['success'] - b['success']):+.1f} points, strict "
          f"{100 * (o['success_strict'] - b['success_strict']):+.1f}; {len(rows) // 2} trials in {wall:.1f} s")  # fmt: skip


if __name__ == "__main__":
    main()
