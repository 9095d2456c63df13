"""Pre-shape probe: a grid of top-down grasps at the top centre of a part, or of side wraps of an
upright cylinder, or of moves about a rule's pre-grasp, per open pose.

For each open pose given (JSON: actuator name -> ctrl, replacing the grasp type's pre-shape ctrl),
each palm offset above the top, each `shift` and `side` (where the top centre lands on the palm,
metres along its x and y), it executes the grasp once per trial scene (development seeds) with the strict
test and counts the causes (`sim_check.grasp.attempt.CAUSES`). It answers "can this hand hold
this part from above at all, and with which open pose?" in a minute, before any planner change;
tune on development seeds (0-9) only. With `--side` the grasps are side wraps of the object's
first part, an upright cylinder: the palm comes horizontally from the camera's side towards its
axis, palm y down, and `--sides` are heights of the palm contact point above the part's middle.
The grid's offsets, shifts and sides are the grasp's own: a pre-shape's fitted values
(`PreShape.rule`, whose own `offset`, `shift` and `side` are 0) are not read. With `--rule` the
grasps are the planner's pre-grasp instead (`sim_check.grasp.ours.pregrasp` with the rule's fit,
`fit_preshape`, of the object measured from the settled frame's depth and the object's mask, p at
the mask's middle), moved by each offset, shift and side (deltas; the line printed per trial
scene says what the rule chose).

    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/preshape_grid.py --hand shadow \
        --object tuna_fish_can --type precision --poses '[{"THJ4": 1.0, "FFJ2": 1.0}]'
    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/preshape_grid.py --hand shadow \
        --object tomato_soup_can --type large_wrap --side --offsets=-0.002,0.005 \
        --shifts 0.03,0.035,0.04,0.045,0.05 --sides=-0.02,-0.01,0,0.01 --seeds 1,2
    OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 python bench/preshape_grid.py --hand gripper \
        --object tuna_fish_can --type power --rule --offsets=-0.01,0,0.01 --shifts 0 --sides 0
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
from sim_check.grasp.attempt import execute
from sim_check.grasp.geometry import Grasp, grasp_at, measure_part, palm_frame, palm_offsets
from sim_check.grasp.hands import get_hand
from sim_check.grasp.ours import pregrasp
from sim_check.grasp.preshapes import fit_preshape
from sim_check.grasp.scene import TrialScene, start_frame, trial_camera
from sim_check.spec import object_names, placement, seed_kind

Job = tuple[
    str,
    str,
    str,
    int,
    int,
    str,
    tuple[float, ...],
    tuple[float, ...],
    tuple[float, ...],
    bool,
    bool,
]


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


def side_frame(
    scene: TrialScene, heights: tuple[float, ...]
) -> tuple[dict[float, np.ndarray], np.ndarray]:
    """Side wraps' surface points and palm rotation on the object's first part (an upright
    cylinder): the points of its mantle nearest the camera, each of `heights` above the part's
    middle; the approach horizontal towards its axis, palm y down. Measured on the settled
    scene (an attempt leaves the object lifted)."""
    scene.reset()
    part = scene.obj.parts[0]
    if part.geom != "cylinder":
        raise SystemExit(f"{scene.obj.name}: --side needs an upright cylinder as its first part")
    base = scene.object_pos()
    cam, _ = scene.camera.pose()
    approach = base - cam
    approach[2] = 0.0
    approach /= np.linalg.norm(approach)
    points = {
        h: base + np.array([0.0, 0.0, part.pos[2] + h]) - part.size[0] * approach for h in heights
    }
    return points, palm_frame(approach, np.array([0.0, 0.0, 1.0]))


def rule_pregrasp(scene: TrialScene, grasp_type: str) -> tuple[Grasp, np.ndarray, str]:
    """The planner's pre-grasp by the pre-shape's rule for the whole object as Ω's part: the
    object measured from the settled frame's depth and mask, p at the mask pixel nearest its
    centroid. Returns (pre-grasp, the point it faces, what the rule chose)."""
    frame = start_frame(scene)
    mask = np.isin(frame["geom"], scene.object_geoms)
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        raise SystemExit(f"{scene.obj.name}: not in view")
    k = int(np.argmin((xs - xs.mean()) ** 2 + (ys - ys.mean()) ** 2))
    part = measure_part(frame["depth"], mask, scene.camera)
    fit = fit_preshape(scene.hand, grasp_type, part)
    grasp, point = pregrasp(
        frame["depth"],
        (int(xs[k]), int(ys[k])),
        fit.grasp_type,
        scene.camera,
        fit.preshape,
        region=mask,
        part=mask,
        turn=fit.turn,
    )
    pre = fit.preshape
    how = (
        f"{fit.grasp_type} {'from above' if pre.top_down else 'from the side'}, offset "
        f"{pre.offset:.3f}, shift {pre.shift:.3f}, side {pre.side:.3f}, turn {fit.turn:.2f}"
    )
    return grasp, point, how


def outcomes(job: Job) -> tuple[str, Counter[tuple[float, float, float, str]]]:
    """Causes per (offset, shift, side) of one open pose on one trial scene."""
    hand_name, obj, gtype, seed, trial, pose, offsets, shifts, sides, side_wrap, rule = job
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
    if rule:
        base, point, how = rule_pregrasp(scene, gtype)
        print(f"  seed {seed} trial {trial}: the rule's pre-grasp: {how}", flush=True)
        rot, at = base.rotation, palm_offsets(base, point)
    elif side_wrap:
        points, rot = side_frame(scene, sides)
    else:
        top = top_centre(scene)
        rot = palm_frame(np.array([0.0, 0.0, -1.0]), np.array([np.cos(yaw), np.sin(yaw), 0.0]))
    counts: Counter[tuple[float, float, float, str]] = Counter()
    for offset, shift, side in itertools.product(offsets, shifts, sides):
        if rule:  # moves about the rule's pre-grasp
            grasp = grasp_at(
                base.grasp_type, point, rot, at[0] + offset, at[1] + shift, at[2] + side
            )
        elif side_wrap:  # `side`: the height above the part's middle
            grasp = grasp_at(gtype, points[side], rot, offset, shift)
        else:
            grasp = grasp_at(gtype, top, rot, offset, shift, side)
        counts[(offset, shift, side, execute(scene, grasp, strict=True).cause)] += 1
    return pose or "(pre-shape as is)", counts


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--hand", default="shadow", choices=("shadow", "barrett", "gripper"))
    p.add_argument("--object", default="tuna_fish_can")
    p.add_argument(
        "--objects", default="ycb6", help="the set or object file --object comes from (e.g. tune)"
    )
    p.add_argument("--type", default="precision", help="grasp type whose pre-shape is varied")
    p.add_argument("--poses", default="[{}]", help="JSON list of {actuator: ctrl} open poses")
    p.add_argument("--offsets", default="0.01,0.03,0.05,0.07", help="palm above the top (m)")
    p.add_argument("--shifts", default="0.0,0.03,0.05", help="top centre along the palm's x (m)")
    p.add_argument(
        "--sides", default="0.0", help="and along its y (m; Shadow thumb at -y); --side: heights"
    )
    p.add_argument("--side", action="store_true", help="side wraps of an upright cylinder")
    p.add_argument(
        "--rule",
        action="store_true",
        help="moves about the rule's pre-grasp (offsets, shifts, sides are deltas)",
    )
    p.add_argument("--seeds", default="1", help="comma-separated; 0-9 are development seeds")
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--workers", type=int, default=2)
    args = p.parse_args()
    if args.object not in object_names(args.objects):  # registers an object file's objects
        raise SystemExit(f"{args.object} is not in {args.objects}")
    offsets = tuple(float(v) for v in args.offsets.split(","))
    shifts = tuple(float(v) for v in args.shifts.split(","))
    sides = tuple(float(v) for v in args.sides.split(","))
    seeds = [int(s) for s in args.seeds.split(",")]
    poses = [json.dumps(d, sort_keys=True) if d else "" for d in json.loads(args.poses)]
    jobs = [
        (
            args.hand,
            args.object,
            args.type,
            s,
            t,
            pose,
            offsets,
            shifts,
            sides,
            args.side,
            args.rule,
        )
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
        strict = {k[:3]: n for k, n in sorted(counts.items()) if k[3] == "held"}
        print(f"  {pose}: {dict(sorted(total.items()))}")
        print(f"    lifted at (offset, shift, side): {held or 'none'}")
        print(f"    passed the strict test (times) at (offset, shift, side): {strict or 'none'}")
        n = len(seeds) * args.trials
        for offset in offsets:
            print(f"    offset {offset:+.3f}: passed / lifted of {n}, rows shift, columns side")
            print("      " + "".join(f"{v:>9.3f}" for v in sides))
            for shift in shifts:
                cells = (
                    f"{counts[(offset, shift, v, 'held')]}/"
                    f"{counts[(offset, shift, v, 'held')] + counts[(offset, shift, v, 'strict')]}"
                    for v in sides
                )
                print(f"      {shift:.3f}" + "".join(f"{c:>9s}" for c in cells))


if __name__ == "__main__":
    main()
