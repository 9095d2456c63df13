"""`gtd-sim-check`: the paper's grasping experiment (Table 2), ours against the random-normal baseline.

For each object and trial: place the object at a random pose on the table, render the RGB-D frame
from the scene's camera, find the ROI with VOCUS2 saliency, get the grasp-type maps (a model
checkpoint, or with `--oracle-prior` the ground-truth masks from segmentation, which separates vision
errors from planning errors), compute Ω, plan from it, and run the baseline on the same scene with
the same attempt budget. Writes to `--out`:

- `results.csv`: one row per trial and method (`method` prior|baseline, `object`, `trial`,
  `success`, `attempts`, `seconds`, and details); trials already there are skipped (resumable);
- `table2.md`: success rate and mean attempts per object and method, the paper's Table 2 layout,
  with seconds per plan;
- `timing.json`: seconds per plan and per attempt;
- `snapshots/`: PNGs of the frame with Ω and the grasps found (the first `--snapshots` trials);
- `config.json`: the resolved options.
"""

from __future__ import annotations

import argparse
import csv
import functools
import io
import json
import math
import multiprocessing
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gtd.io import atomic_write_text, write_png
from gtd.objects import OBJECTS, YCB6, footprint_radius

FIELDS = (
    "method",
    "object",
    "trial",
    "success",
    "attempts",
    "seconds",
    "seconds_per_attempt",
    "vision_seconds",
    "grasp_type",
    "point_x",
    "point_y",
    "fc_margin",
    "epsilon",
)
OBJECT_SETS = {"ycb6": YCB6}
Row = dict[str, Any]
"""One results.csv row (values as written, or as read back: strings)."""

if TYPE_CHECKING:
    from sim_check.analysis import Omega
    from sim_check.analyze import Network
    from sim_check.planner import PlanResult
    from sim_check.scene import TrialRenderer, TrialScene


class ExperimentError(ValueError):
    """Bad options or an output folder that belongs to another experiment."""


@dataclass(frozen=True)
class TrialSpec:
    """Everything one trial needs (picklable, for worker processes).

    Attributes:
        hand: hand name.
        object: object name.
        trial: trial index.
        seed: experiment seed.
        oracle: use ground-truth masks instead of a model.
        checkpoint: model checkpoint path (when not oracle).
        max_attempts: attempt budget of both methods.
        snapshot_dir: folder for this trial's PNGs, or None.
        width, height: frame size.
    """

    hand: str
    object: str
    trial: int
    seed: int
    oracle: bool
    checkpoint: str | None
    max_attempts: int
    snapshot_dir: str | None
    width: int = 640
    height: int = 480


def placement(seed: int, obj: str, trial: int) -> tuple[tuple[float, float], float]:
    """The random pose of a trial's object: (x, y) within 6 cm of the table centre and any yaw."""
    rng = np.random.default_rng([seed, sorted(OBJECTS).index(obj), trial, 0])
    xy = rng.uniform(-0.06, 0.06, size=2)
    return (float(xy[0]), float(xy[1])), float(rng.uniform(0, 2 * math.pi))


@functools.lru_cache(maxsize=2)
def _network(path: str) -> Network:
    """The checkpoint's network, loaded once per process (`sim_check.analyze`)."""
    from sim_check.analyze import network_from_checkpoint

    return network_from_checkpoint(path)


def _probs(
    frame: dict[str, np.ndarray], scene: TrialScene, network: Network | None
) -> tuple[np.ndarray, list[float] | None]:
    """Grasp-type maps of a frame and their thresholds: the network's, or ground truth if None."""
    from sim_check.analyze import network_probs
    from sim_check.scene import oracle_masks

    if network is None:
        return oracle_masks(frame["geom"], scene).astype(np.float32), None
    return network_probs(network, frame["image"], depth=frame["depth"]), network.thresholds


def run_trial(spec: TrialSpec) -> list[Row]:
    """One trial: frame, saliency, maps, Ω, our plan and the baseline on the same scene.

    Returns:
        two result rows (prior, baseline) with the `FIELDS` keys.
    """
    from sim_check.analysis import visual_analysis
    from sim_check.baseline import plan_baseline
    from sim_check.hands import get_hand
    from sim_check.planner import plan_from_prior
    from sim_check.scene import TrialRenderer, TrialScene, trial_camera

    # torch (with its own LLVM, via triton) must load before Mesa's EGL/llvmpipe or it crashes
    network = None if spec.oracle else _network(str(spec.checkpoint))
    xy, yaw = placement(spec.seed, spec.object, spec.trial)
    camera = trial_camera(width=spec.width, height=spec.height)
    scene = TrialScene(get_hand(spec.hand), OBJECTS[spec.object], xy=xy, yaw=yaw, camera=camera)
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        frame = renderer.render()
        t0 = time.perf_counter()
        probs, thresholds = _probs(frame, scene, network)
        omegas, _, _ = visual_analysis(
            frame["image"], probs, count=1, mode="fast", thresholds=thresholds
        )
        omega = omegas[0]
        vision_s = time.perf_counter() - t0
        x, y, w, h = omega.roi
        region = np.zeros(probs.shape[1:], dtype=bool)
        level = 0.5 if thresholds is None else thresholds[omega.grasp_index]
        region[y : y + h, x : x + w] = probs[omega.grasp_index, y : y + h, x : x + w] >= level
        base = [spec.seed, sorted(OBJECTS).index(spec.object), spec.trial]
        ours = plan_from_prior(
            scene,
            frame["depth"],
            omega.point,
            omega.grasp_type,
            region=region,
            rng=np.random.default_rng([*base, 1]),
            max_attempts=spec.max_attempts,
        )
        theirs = plan_baseline(
            scene, rng=np.random.default_rng([*base, 2]), max_attempts=spec.max_attempts
        )
        if spec.snapshot_dir is not None:
            _snapshot(spec, scene, renderer, frame, omega, (ours, theirs))
    finally:
        renderer.close()
    rows = []
    for res, vis in ((ours, vision_s), (theirs, 0.0)):
        best = res.best
        rows.append(
            {
                "method": res.method,
                "object": spec.object,
                "trial": spec.trial,
                "success": int(res.success),
                "attempts": res.attempts,
                "seconds": round(res.seconds + vis, 4),
                "seconds_per_attempt": round(res.seconds / max(1, len(res.tried)), 4),
                "vision_seconds": round(vis, 4),
                "grasp_type": omega.grasp_type if res.method == "prior" else "power",
                "point_x": omega.point[0] if res.method == "prior" else "",
                "point_y": omega.point[1] if res.method == "prior" else "",
                "fc_margin": round(best.fc_margin, 5) if best else "",
                "epsilon": round(best.epsilon, 5) if best else "",
            }
        )
    return rows


def _snapshot(
    spec: TrialSpec,
    scene: TrialScene,
    renderer: TrialRenderer,
    frame: dict[str, np.ndarray],
    omega: Omega,
    results: tuple[PlanResult, PlanResult],
) -> None:
    """PNG: the frame with Ω's ROI and point, then each method's first feasible grasp, lifted."""
    import cv2

    from sim_check.planner import execute

    panels = []
    pic = frame["image"].copy()
    x, y, w, h = omega.roi
    cv2.rectangle(pic, (x, y), (x + w - 1, y + h - 1), (255, 255, 0), 2)
    cv2.circle(pic, tuple(int(v) for v in omega.point), 6, (255, 0, 255), -1)
    cv2.putText(
        pic, f"s* = {omega.grasp_type}", (10, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2
    )
    panels.append(pic)
    for res in results:
        shot: dict[str, np.ndarray] = {}

        def keep(phase: str, shot: dict[str, np.ndarray] = shot) -> None:
            if phase == "lifted":
                shot[phase] = renderer.render()["image"]

        if res.best is not None:
            execute(scene, res.best.grasp, on_phase=keep)
        img = shot.get("lifted", frame["image"] // 3)
        label = f"{res.method}: {'held' if res.success else 'no grasp'} after {res.attempts}"
        cv2.putText(img, label, (10, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2)
        panels.append(img)
    out = Path(str(spec.snapshot_dir)) / f"{spec.hand}_{spec.object}_{spec.trial:02d}.png"
    write_png(out, np.concatenate(panels, axis=1))


# ---------------------------------------------------------------------------------------------
# results


def read_results(path: Path) -> list[dict[str, str]]:
    """Rows of an existing `results.csv` (empty list when there is none).

    Raises:
        ExperimentError: the file lacks the expected columns.
    """
    if not path.exists():
        return []
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = set(FIELDS) - set(reader.fieldnames or ())
        if missing:
            raise ExperimentError(f"{path}: missing columns {sorted(missing)}")
        return list(reader)


def _write_results(path: Path, rows: list[Row]) -> None:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=FIELDS, lineterminator="\n")
    writer.writeheader()
    key = {"prior": 0, "baseline": 1}
    for r in sorted(
        rows, key=lambda r: (str(r["object"]), int(r["trial"]), key.get(str(r["method"]), 2))
    ):
        writer.writerow(r)
    atomic_write_text(path, buf.getvalue())


def summarise(
    rows: Sequence[Row], objects: Sequence[str]
) -> dict[str, dict[str, dict[str, float]]]:
    """Per method and object (and "mean"): success rate, mean attempts and seconds.

    Attempts: the mean number of attempts until the first feasible grasp over the trials that
    found one (failed trials spent the whole budget; `attempts_all` counts them at the budget).

    Returns:
        {method: {object or "mean": {"trials", "success", "attempts", "attempts_all", "seconds"}}}.
    """
    out: dict[str, dict[str, dict[str, float]]] = {}
    for method in ("prior", "baseline"):
        per: dict[str, dict[str, float]] = {}
        for obj in [*objects, "mean"]:
            sel = [
                r for r in rows if r["method"] == method and (obj == "mean" or r["object"] == obj)
            ]
            if not sel:
                continue
            ok = [r for r in sel if int(r["success"])]
            per[obj] = {
                "trials": float(len(sel)),
                "success": len(ok) / len(sel),
                "attempts": float(np.mean([float(r["attempts"]) for r in ok]))
                if ok
                else float("nan"),
                "attempts_all": float(np.mean([float(r["attempts"]) for r in sel])),
                "seconds": float(np.mean([float(r["seconds"]) for r in sel])),
            }
        out[method] = per
    return out


def table2_markdown(
    summary: dict[str, dict[str, dict[str, float]]], *, hand: str, prior: str, budget: int = 40
) -> str:
    """The paper's Table 2 layout: success rate and mean attempts per object, ours and baseline."""

    def cell(method: str, obj: str, key: str) -> str:
        v = summary.get(method, {}).get(obj, {}).get(key)
        if v is None or (isinstance(v, float) and math.isnan(v)):
            return "-"
        return f"{100 * v:.1f} %" if key == "success" else f"{v:.1f}"

    objs = [o for o in summary.get("prior", {}) if o != "mean"]
    lines = [
        f"Hand: {hand}; prior: {prior}.",
        "",
        "| Object | Trials | Success (ours) | Success (baseline) | Attempts (ours) | Attempts (baseline) | s/plan (ours) | s/plan (baseline) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for obj in [*objs, "mean"]:
        name = "**Mean**" if obj == "mean" else obj
        trials = int(summary.get("prior", {}).get(obj, {}).get("trials", 0))
        lines.append(
            f"| {name} | {trials} | {cell('prior', obj, 'success')} | {cell('baseline', obj, 'success')} | "
            f"{cell('prior', obj, 'attempts')} | {cell('baseline', obj, 'attempts')} | "
            f"{cell('prior', obj, 'seconds')} | {cell('baseline', obj, 'seconds')} |"
        )
    lines += [
        "",
        "Attempts: mean number of simulated attempts until the first feasible grasp, over the trials "
        f"that found one (budget {budget} each). Paper (Shadow hand): ours 88.3 % / 3.5, baseline 71.6 % / 20.5.",
        "",
    ]
    return "\n".join(lines)


def timing(rows: Sequence[Row]) -> dict[str, dict[str, float]]:
    """Seconds per plan (mean, median, max) and per attempt, per method."""
    out = {}
    for method in ("prior", "baseline"):
        s = np.array([float(r["seconds"]) for r in rows if r["method"] == method])
        a = np.array([float(r["seconds_per_attempt"]) for r in rows if r["method"] == method])
        if len(s):
            out[method] = {
                "plans": len(s),
                "seconds_per_plan_mean": float(s.mean()),
                "seconds_per_plan_median": float(np.median(s)),
                "seconds_per_plan_max": float(s.max()),
                "seconds_per_attempt_mean": float(a.mean()),
            }
    return out


# ---------------------------------------------------------------------------------------------
# CLI


def build_parser() -> argparse.ArgumentParser:
    """Options of `gtd-sim-check`."""
    p = argparse.ArgumentParser(prog="gtd-sim-check", description=__doc__.split("\n")[0])
    p.add_argument("--hand", choices=("shadow", "barrett", "gripper"), default="shadow")
    p.add_argument(
        "--objects", default="ycb6", help="ycb6 or a comma-separated list of object names"
    )
    p.add_argument("--trials", type=int, default=10, help="trials per object (random placements)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--checkpoint", help="model checkpoint giving the grasp-type maps")
    src.add_argument(
        "--oracle-prior", action="store_true", help="ground-truth masks instead of a model"
    )
    p.add_argument("--out", required=True, help="output folder (resumes what is there)")
    p.add_argument("--workers", type=int, default=1, help="worker processes (one trial each)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-attempts", type=int, default=40, help="attempt budget of both methods")
    p.add_argument("--snapshots", type=int, default=1, help="trials per object with PNG snapshots")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    return p


def _objects(arg: str) -> tuple[str, ...]:
    if arg in OBJECT_SETS:
        return OBJECT_SETS[arg]
    names = tuple(n.strip() for n in arg.split(",") if n.strip())
    unknown = [n for n in names if n not in OBJECTS]
    if not names or unknown:
        raise ExperimentError(
            f"unknown objects {unknown}; use ycb6 or names from {', '.join(OBJECTS)}"
        )
    return names


def _worker_init() -> None:
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover
        pass


def run_experiment(args: argparse.Namespace) -> Row:
    """Run (or resume) the experiment the parsed options describe; returns the summary."""
    from tqdm import tqdm

    objects = _objects(args.objects)
    for name in objects:
        footprint_radius(OBJECTS[name])  # validates the spec early
    if args.trials < 1 or args.max_attempts < 1 or args.workers < 1:
        raise ExperimentError("--trials, --max-attempts and --workers must be >= 1")
    if args.checkpoint and not Path(args.checkpoint).is_file():
        raise ExperimentError(f"{args.checkpoint}: no such checkpoint file")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    prior = "oracle" if args.oracle_prior else f"checkpoint {args.checkpoint}"
    config = {
        "hand": args.hand,
        "prior": prior,
        "seed": args.seed,
        "max_attempts": args.max_attempts,
        "width": args.width,
        "height": args.height,
    }
    cfg_path = out / "config.json"
    if cfg_path.exists():
        old = json.loads(cfg_path.read_text())
        diff = {k: (old.get(k), v) for k, v in config.items() if old.get(k) != v}
        if diff:
            raise ExperimentError(
                f"{out} holds results of another experiment (differs in {diff}); use a new --out"
            )
    atomic_write_text(
        cfg_path,
        json.dumps({**config, "objects": list(objects), "trials": args.trials}, indent=2) + "\n",
    )
    rows: list[Row] = list(read_results(out / "results.csv"))
    done = {(r["object"], int(r["trial"])) for r in rows if r["method"] == "prior"}
    done &= {(r["object"], int(r["trial"])) for r in rows if r["method"] == "baseline"}
    rows = [r for r in rows if (r["object"], int(r["trial"])) in done]
    snap = out / "snapshots"
    specs = [
        TrialSpec(
            args.hand,
            obj,
            t,
            args.seed,
            bool(args.oracle_prior),
            args.checkpoint,
            args.max_attempts,
            str(snap) if t < args.snapshots else None,
            args.width,
            args.height,
        )
        for obj in objects
        for t in range(args.trials)
        if (obj, t) not in done
    ]
    if specs and args.snapshots > 0:
        snap.mkdir(exist_ok=True)

    def finish(new_rows: list[Row]) -> None:
        rows.extend(new_rows)
        _write_results(out / "results.csv", rows)

    bar = tqdm(total=len(specs), desc=f"{args.hand} trials", unit="trial", disable=None)
    if args.workers == 1 or len(specs) <= 1:
        for s in specs:
            finish(run_trial(s))
            bar.update()
    else:
        ctx = multiprocessing.get_context("spawn")
        with ctx.Pool(min(args.workers, len(specs)), initializer=_worker_init) as pool:
            for new in pool.imap_unordered(run_trial, specs):
                finish(new)
                bar.update()
    bar.close()
    summary = summarise(rows, objects)
    atomic_write_text(
        out / "table2.md",
        table2_markdown(summary, hand=args.hand, prior=prior, budget=args.max_attempts),
    )
    atomic_write_text(out / "timing.json", json.dumps(timing(rows), indent=2) + "\n")
    return {"summary": summary, "trials_run": len(specs), "rows": len(rows)}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-sim-check`; returns the exit status."""
    args = build_parser().parse_args(argv)
    from gtd.offscreen import RenderError
    from sim_check.hands import HandError

    try:
        result = run_experiment(args)
    except (ValueError, HandError, RenderError, OSError) as e:  # ExperimentError, AnalyzeError, ...
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = Path(args.out)
    print((out / "table2.md").read_text(), end="")
    print(f"{result['trials_run']} trials run, results in {out / 'results.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
