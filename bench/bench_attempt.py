"""Attempt benchmark: the same grasps executed with and without the early exit, in the same run.

For each object one trial scene (a development seed by default) and the baseline's first N
candidates that pass the shared pre-filter (random normals: many slip or miss, as in Table 2) plus
our first N local-search candidates; each is executed twice, `AttemptConfig(early_exit=False)`
and the default (the lift ends once the object is lost), and the script prints the simulation
steps per phase, the seconds, and how many outcomes differ. It also runs the strict test from the
kept held state (`planner.strict_test`) for every held grasp and checks it matches pushing right
after the hold.

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/bench_attempt.py --hand shadow --n 4
"""

from __future__ import annotations

import argparse
import itertools
import time
from collections import Counter
from collections.abc import Iterator

import numpy as np

from gtd.objects import OBJECTS, YCB6
from sim_check.grasp.attempt import AttemptConfig, execute, push_test, strict_test
from sim_check.grasp.baseline import baseline_candidates
from sim_check.grasp.geometry import Grasp
from sim_check.grasp.hands import get_hand
from sim_check.grasp.ours import prior_pregrasp
from sim_check.grasp.scene import TrialRenderer, TrialScene, trial_camera
from sim_check.grasp.search import TableFilter, local_search_candidates
from sim_check.spec import placement, seed_kind
from sim_check.trial import frame_omega


def ours_candidates(scene: TrialScene, f: TableFilter) -> Iterator[Grasp]:
    """Our local-search candidates of the trial's Ω (oracle prior), as `sim_check.grasp.ours.plan`."""
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        frame = renderer.frame()
    finally:
        renderer.close()
    omega = frame_omega(frame, scene, None).omega
    base, pivot = prior_pregrasp(scene, frame.depth, omega, gap=f.gap)
    return local_search_candidates(base, pivot, rng=np.random.default_rng(0))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="shadow", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--objects", default=",".join(YCB6))
    p.add_argument("--seed", type=int, default=2, help="0-9 development, 100+ report seeds")
    p.add_argument("--n", type=int, default=4, help="candidates per method and object")
    args = p.parse_args()
    seconds = {False: 0.0, True: 0.0}
    steps: dict[bool, Counter[str]] = {False: Counter(), True: Counter()}
    causes: Counter[str] = Counter()
    attempts = differ = strict_checked = strict_differ = 0
    for obj in args.objects.split(","):
        xy, yaw = placement(args.seed, obj, 0)
        scene = TrialScene(get_hand(args.hand), OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
        f = TableFilter(scene)
        theirs = (
            g for g in baseline_candidates(scene, np.random.default_rng([args.seed, 7])) if f(g)
        )
        ours = (g for g in ours_candidates(scene, f) if f(g))
        for g in [*itertools.islice(theirs, args.n), *itertools.islice(ours, args.n)]:
            out = {}
            for early in (False, True):
                t0 = time.perf_counter()
                r = execute(scene, g, config=AttemptConfig(early_exit=early), strict=False)
                seconds[early] += time.perf_counter() - t0
                steps[early].update(r.phase_steps)
                out[early] = r
            attempts += 1
            causes[out[True].cause] += 1
            differ += out[True].success != out[False].success
            if out[True].success:
                execute(scene, g, strict=False)
                now = push_test(scene)  # right after the hold, as before the kept state
                later = strict_test(scene, out[True])
                strict_checked += 1
                strict_differ += now[:3] != (later.strict, later.moved, later.turned)
    print(f"{args.hand}, seed {args.seed} ({seed_kind(args.seed)}), {attempts} attempts "
          f"({args.n} baseline + {args.n} ours per object), causes {dict(causes)}")  # fmt: skip
    for early in (False, True):
        per = {k: round(v / attempts) for k, v in sorted(steps[early].items())}
        print(f"early exit {'on ' if early else 'off'}: {sum(steps[early].values()) / attempts:.0f} "
              f"steps/attempt {per}, {seconds[early] / attempts:.3f} s/attempt")  # fmt: skip
    print(f"ratio off/on: steps {sum(steps[False].values()) / sum(steps[True].values()):.2f}x, "
          f"seconds {seconds[False] / seconds[True]:.2f}x; outcomes that differ: {differ}; "
          f"strict test from the kept state vs immediate: {strict_differ} of {strict_checked} differ")  # fmt: skip


if __name__ == "__main__":
    main()
