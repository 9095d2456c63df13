"""Pre-shape probe: a grid of top-down grasps at the top centre of a part, per open pose.

For each open pose given (JSON: actuator name -> ctrl, replacing the grasp type's pre-shape ctrl),
each palm offset above the top, each `shift` and `side` (where the top centre lands on the palm,
metres along its x and y), it executes the grasp once per trial scene (development seeds) with the strict
test and counts the causes (`sim_check.grasp.planner.CAUSES`). It answers "can this hand hold
this part from above at all, and with which open pose?" in a minute, before any planner change;
tune on development seeds (0-9) only.

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/preshape_grid.py --hand shadow \
        --object tuna_fish_can --type precision --poses '[{"THJ4": 1.0, "FFJ2": 1.0}]'
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
from collections import Counter
from multiprocessing import Pool

import mujoco
import numpy as np

from gtd.objects import OBJECTS
from sim_check.experiment import placement, seed_kind
from sim_check.grasp import planner as P
from sim_check.grasp.hands import get_hand
from sim_check.grasp.scene import TrialScene, trial_camera

Job = tuple[str, str, str, int, int, str, tuple[float, ...], tuple[float, ...], tuple[float, ...]]


def top_centre(scene: TrialScene) -> np.ndarray:
    """Where a ray straight down through the object's origin first meets it (world, m)."""
    start = scene.object_pos() + np.array([0.0, 0.0, 0.5])
    geom = np.array([-1], dtype=np.int32)
    scene.reset()
    dist = mujoco.mj_ray(
        scene.model, scene.data, start, np.array([0.0, 0.0, -1.0]), None, 1, -1, geom
    )
    if geom[0] not in scene.object_geoms:
        raise SystemExit(f"{scene.obj.name}: a ray down through its origin misses it")
    return start - np.array([0.0, 0.0, dist])


def outcomes(job: Job) -> tuple[str, Counter[tuple[float, float, float, str]]]:
    """Causes per (offset, shift, side) of one open pose on one trial scene."""
    hand_name, obj, gtype, seed, trial, pose, offsets, shifts, sides = job
    hand = get_hand(hand_name)
    if pose:
        pre = hand.preshape(gtype)
        full = {a: float(v) for a, v in pre.ctrl}
        for name, v in json.loads(pose).items():
            key = next((a for a in full if a.endswith(f"_{name}") or a == name), None)
            if key is None:
                raise SystemExit(f"{hand_name} has no actuator {name!r}; it has {sorted(full)}")
            full[key] = float(v)
        pre = dataclasses.replace(pre, ctrl=tuple(full.items()))
        hand = dataclasses.replace(hand, preshapes={**hand.preshapes, gtype: pre})
    xy, yaw = placement(seed, obj, trial)
    scene = TrialScene(hand, OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
    top = top_centre(scene)
    rot = P.palm_frame(np.array([0.0, 0.0, -1.0]), np.array([np.cos(yaw), np.sin(yaw), 0.0]))
    counts: Counter[tuple[float, float, float, str]] = Counter()
    for offset, shift, side in itertools.product(offsets, shifts, sides):
        r = P.execute(scene, P.grasp_at(gtype, top, rot, offset, shift, side), strict=True)
        counts[(offset, shift, side, r.cause)] += 1
    return pose or "(pre-shape as is)", counts


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="shadow", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--object", default="tuna_fish_can")
    p.add_argument("--type", default="precision", help="grasp type whose pre-shape is varied")
    p.add_argument("--poses", default="[{}]", help="JSON list of {actuator: ctrl} open poses")
    p.add_argument("--offsets", default="0.01,0.03,0.05,0.07", help="palm above the top (m)")
    p.add_argument("--shifts", default="0.0,0.03,0.05", help="top centre along the palm's x (m)")
    p.add_argument("--sides", default="0.0", help="and along its y (m; Shadow thumb at -y)")
    p.add_argument("--seeds", default="1", help="comma-separated; 0-9 are development seeds")
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--workers", type=int, default=2)
    args = p.parse_args()
    offsets = tuple(float(v) for v in args.offsets.split(","))
    shifts = tuple(float(v) for v in args.shifts.split(","))
    sides = tuple(float(v) for v in args.sides.split(","))
    seeds = [int(s) for s in args.seeds.split(",")]
    poses = [json.dumps(d, sort_keys=True) if d else "" for d in json.loads(args.poses)]
    jobs = [
        (args.hand, args.object, args.type, s, t, pose, offsets, shifts, sides)
        for pose in poses
        for s in seeds
        for t in range(args.trials)
    ]
    per: dict[str, Counter[tuple[float, float, float, str]]] = {}
    with Pool(args.workers) as pool:
        for pose, counts in pool.imap_unordered(outcomes, jobs):
            per.setdefault(pose, Counter()).update(counts)
    kinds = ", ".join(f"{s} ({seed_kind(s)})" for s in seeds)
    print(f"{args.hand}, {args.object}, {args.type}, seeds {kinds}, {args.trials} trials each")
    for pose, counts in per.items():
        total: Counter[str] = Counter()
        for (*_, c), n in counts.items():
            total[c] += n
        held = sorted({k[:3] for k in counts if k[3] in ("held", "strict")})
        print(f"  {pose}: {dict(sorted(total.items()))}")
        print(f"    lifted at (offset, shift, side): {held or 'none'}")


if __name__ == "__main__":
    main()
