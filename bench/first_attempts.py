"""First-attempt outcomes: how the first N candidates of each method end, per object.

For every (development) seed, trial and object it takes the first N candidates that pass the
shared pre-filter, ours (the oracle prior's pre-grasp and local search, as `plan_from_prior`) and
the baseline's (as `plan_baseline`), executes each once with the strict test, and counts the
causes (`sim_check.grasp.attempt.CAUSES`: held = lifted and passed the strict test, strict =
lifted but failed it, slipped, no_contact). A search that holds on its first attempts needs few
attempts, so this is the quick measure the Shadow pre-shapes were tuned with (seconds, not the
half hour of a Table 2 run); tune on development seeds (0-9) only.

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/first_attempts.py --seeds 0,1,5,6 --n 3
"""

from __future__ import annotations

import argparse
import itertools
import time
from collections import Counter
from multiprocessing import Pool

import numpy as np
from bench_attempt import ours_candidates

from gtd.objects import OBJECTS, YCB6
from sim_check.grasp.attempt import execute
from sim_check.grasp.baseline import baseline_candidates
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene, trial_camera
from sim_check.grasp.search import TableFilter
from sim_check.spec import placement, seed_kind

Job = tuple[str, str, int, int, int]


def outcomes(job: Job) -> tuple[str, dict[str, Counter[str]]]:
    """Causes of the first `n` candidates of each method on one trial scene."""
    hand, obj, seed, trial, n = job
    xy, yaw = placement(seed, obj, trial)
    scene = TrialScene(get_hand(hand), OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
    f = TableFilter(scene)
    sources = {
        "ours": ours_candidates(scene, f),
        "baseline": baseline_candidates(scene, np.random.default_rng([seed, 7])),
    }
    out = {}
    for method, candidates in sources.items():
        grasps = list(itertools.islice((g for g in candidates if f(g)), n))
        out[method] = Counter(execute(scene, g, strict=True).cause for g in grasps)
    return obj, out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="shadow", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--objects", default=",".join(YCB6))
    p.add_argument("--seeds", default="0,1,5,6", help="comma-separated; 0-9 are development seeds")
    p.add_argument("--trials", type=int, default=2, help="trials per seed and object")
    p.add_argument("--n", type=int, default=3, help="first candidates per method and trial")
    p.add_argument("--workers", type=int, default=2)
    args = p.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    jobs = [
        (args.hand, obj, seed, trial, args.n)
        for obj in args.objects.split(",")
        for seed in seeds
        for trial in range(args.trials)
    ]
    t0 = time.perf_counter()
    per: dict[tuple[str, str], Counter[str]] = {}
    with Pool(args.workers) as pool:
        for obj, out in pool.imap_unordered(outcomes, jobs):
            for method, counts in out.items():
                per.setdefault((method, obj), Counter()).update(counts)
    kinds = ", ".join(f"{s} ({seed_kind(s)})" for s in seeds)
    print(f"{args.hand}, seeds {kinds}, {args.trials} trials each, first {args.n} candidates")
    for method in ("ours", "baseline"):
        total: Counter[str] = Counter()
        for obj in args.objects.split(","):
            c = per.get((method, obj), Counter())
            total += c
            print(f"  {method:8s} {obj:16s} {dict(sorted(c.items()))}")
        n = sum(total.values())
        lifted = (total["held"] + total["strict"]) / max(1, n)
        print(
            f"{method}: {n} attempts, lifted {lifted:.2f}, strict {total['held'] / max(1, n):.2f}"
        )
    print(f"wall {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
