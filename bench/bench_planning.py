"""Planning benchmark: ours (oracle prior) against the random-normal baseline in the same run.

Runs a few `gtd-sim-check` trials (same scenes, same 40-attempt budget for both methods) and prints
success, attempts until the first feasible grasp and seconds per plan, with the ratios baseline/ours
(DESIGN.md section 11: fewer attempts and higher success than the baseline, and seconds per plan).

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/bench_planning.py --hand shadow --trials 2
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from sim_check.experiment import TrialSpec, run_trial


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="gripper", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--objects", default="tomato_soup_can,apple")
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    rows = []
    t0 = time.perf_counter()
    for obj in args.objects.split(","):
        for t in range(args.trials):
            rows += run_trial(TrialSpec(args.hand, obj, t, args.seed, True, None, 40, None))
    wall = time.perf_counter() - t0
    stats = {}
    for m in ("prior", "baseline"):
        sel = [r for r in rows if r["method"] == m]
        ok = [r for r in sel if r["success"]]
        stats[m] = {
            "success": len(ok) / len(sel),
            "attempts": float(np.mean([r["attempts"] for r in ok])) if ok else float("nan"),
            "attempts_all": float(np.mean([r["attempts"] for r in sel])),
            "seconds": float(np.mean([r["seconds"] for r in sel])),
        }
        s = stats[m]
        print(f"{m:9s} success {100 * s['success']:5.1f} %  attempts {s['attempts']:5.1f} "
              f"(all trials {s['attempts_all']:5.1f})  seconds/plan {s['seconds']:6.2f}")  # fmt: skip
    b, o = stats["baseline"], stats["prior"]
    print(f"ratio baseline/ours: attempts (all trials) {b['attempts_all'] / o['attempts_all']:.2f}x, "
          f"seconds/plan {b['seconds'] / o['seconds']:.2f}x; success ours - baseline "
          f"{100 * (o['success'] - b['success']):+.1f} points; {len(rows) // 2} trials in {wall:.1f} s")  # fmt: skip


if __name__ == "__main__":
    main()
