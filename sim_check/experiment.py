"""`gtd-sim-check`: the paper's grasping experiment (Table 2), ours against the random-normal baseline.

For each object and trial: place the object at a random pose on the table, render the RGB-D frame
from the scene's camera, find the ROI with VOCUS2 saliency, get the grasp-type maps (a model
checkpoint, or with `--oracle-prior` the ground-truth masks from segmentation, which separates vision
errors from planning errors), compute Ω, plan from it, and run the baseline on the same scene with
the same attempt budget, kinematic pre-filter and counting rule. Writes to `--out`:

- `results.csv`: one row per trial and method (`method` prior|baseline, `object`, `trial`,
  `success`, `success_strict`, `attempts`, `seconds`, and details); trials already there are
  skipped (resumable);
- `table2.md`: success rates (lift-and-hold and strict, with 95 % Wilson intervals) and mean
  attempts (over successful trials and over all trials) per object and method, the paper's
  Table 2 layout, with seconds per plan and what ranking changed;
- `summary.json`: the same numbers, per method and per object;
- `timing.json`: seconds per plan and per attempt;
- `snapshots/`: PNGs of the frame with Ω and the grasps found (the first `--snapshots` trials);
- `config.json`: the resolved options.

With `--shard I/N` a process runs every N-th trial (from the I-th, 0-based) and writes its rows to
`--out`/shards/I-of-N/results.csv, so N processes or machines can share one `--out` folder;
`--merge DIR` then writes results.csv, table2.md, summary.json and timing.json of the union, the
same bytes as one process running every trial.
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
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gtd.errors import GtdError, report_error
from gtd.io import atomic_write_text, write_png
from gtd.object_files import register_objects, registered_objects, resolve_objects
from gtd.objects import HOUSEHOLD, OBJECTS, YCB6, ObjectSpec, footprint_radius

FIELDS = (
    "method",
    "object",
    "trial",
    "success",
    "success_strict",
    "attempts",
    "attempts_total",
    "feasible",
    "checks",
    "seconds",
    "seconds_per_attempt",
    "vision_seconds",
    "grasp_type",
    "oracle_grasp_type",
    "point_x",
    "point_y",
    "fc_margin",
    "epsilon",
    "moved_mm",
    "turned_deg",
    "first_strict",
    "ranked_changed",
)
OPTIONAL_FIELDS = ("oracle_grasp_type",)
"""Columns that older results.csv files lack (read back as empty)."""
EXTRA_FIELDS = ("cause", "causes", "roi_on_target", "phase_steps", "seconds_first")
"""Columns written since issue 14, optional when reading (older folders resume without them):
`cause` of the trial (`sim_check.grasp.planner.CAUSES`: the executed grasp's, or for a trial
without a held grasp the best attempt's), `causes` (every attempt's cause, `name=count;...`),
`roi_on_target` (ours: Ω's grasp point lies on the intended object; blank for the baseline) and
`phase_steps` (simulation steps per attempt phase summed over the trial, `name=steps;...`) and
`seconds_first` (planning seconds until the first feasible grasp, vision apart, see
`vision_seconds`: what a search that stops there, `--n-feasible 1`, would take; blank when none
was found)."""
OBJECT_SETS = {"ycb6": YCB6, "household": HOUSEHOLD}
DEVELOPMENT_SEEDS = range(0, 10)
"""Seeds the planner may be tuned on (the development seeds)."""
REPORT_SEED_MIN = 100
"""Report seeds are this and above: Table 2 runs use them, no tuning ever looks at them."""
PUSH_K = 2.0
"""Strict test: the external force is this many times the object's weight."""
Row = dict[str, Any]
"""One results.csv row (values as written, or as read back: strings)."""

if TYPE_CHECKING:
    from models.predictor import Predictor
    from sim_check.grasp.planner import AttemptConfig, AttemptResult, PlanResult
    from sim_check.grasp.scene import TrialRenderer, TrialScene
    from sim_check.vision.analysis import Omega


class ExperimentError(GtdError):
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
        n_feasible: both methods search on to this many held grasps, or to the first that passes
            the strict test, and execute the best-ranked.
        push_k: strict test force in object weights.
        clutter: K, the number of objects on the table (the target and K - 1 others, `clutter`).
        pool: the object set the other objects come from.
        failure_dir: folder for the snapshots of failed trials (the best attempt and why it
            failed), or None.
        failure_methods: the methods whose failed trials get one.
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
    n_feasible: int = 1
    push_k: float = PUSH_K
    clutter: int = 1
    pool: tuple[str, ...] = ()
    failure_dir: str | None = None
    failure_methods: tuple[str, ...] = ("prior", "baseline")


def placement(seed: int, obj: str, trial: int) -> tuple[tuple[float, float], float]:
    """The random pose of a trial's object: (x, y) within 6 cm of the table centre and any yaw."""
    rng = np.random.default_rng([seed, sorted(OBJECTS).index(obj), trial, 0])
    xy = rng.uniform(-0.06, 0.06, size=2)
    return (float(xy[0]), float(xy[1])), float(rng.uniform(0, 2 * math.pi))


CLUTTER_GAP = (0.02, 0.05)
"""Free space (m) between the footprint discs of the target and each clutter object."""
CLUTTER_SECTOR = math.radians(60)
"""Clutter objects keep out of this half-angle about the target-to-camera direction (+x): they
stand beside or behind the target, never hiding it from the camera."""


def clutter(
    seed: int, obj: str, trial: int, k: int, pool: Sequence[str]
) -> tuple[tuple[str, tuple[float, float], float], ...]:
    """The K - 1 other objects of a cluttered trial: (name, (x, y), yaw) each.

    Drawn from `pool` without the target (without repeats while the pool lasts), each at a random
    bearing from the target outside the camera's sector (`CLUTTER_SECTOR`), its footprint disc
    `CLUTTER_GAP` from the target's and clear of the others' (`gtd.objects.footprint_radius`): no
    object touches another at the start.

    Raises:
        ExperimentError: no free spot after many draws.
    """
    if k <= 1:
        return ()
    rng = np.random.default_rng([seed, sorted(OBJECTS).index(obj), trial, 3])
    names = [n for n in pool if n != obj] or [n for n in OBJECTS if n != obj]
    picks = list(rng.permutation(names))
    while len(picks) < k - 1:
        picks += list(rng.permutation(names))
    (x0, y0), _ = placement(seed, obj, trial)
    r0 = footprint_radius(OBJECTS[obj])
    placed: list[tuple[str, tuple[float, float], float]] = []
    discs = [(x0, y0, r0)]
    for name in picks[: k - 1]:
        r = footprint_radius(OBJECTS[str(name)])
        for _ in range(500):
            bearing = rng.uniform(CLUTTER_SECTOR, 2 * math.pi - CLUTTER_SECTOR)
            dist = r0 + r + rng.uniform(*CLUTTER_GAP)
            x, y = x0 + dist * math.cos(bearing), y0 + dist * math.sin(bearing)
            if all(math.hypot(x - a, y - b) > c + r + CLUTTER_GAP[0] for a, b, c in discs[1:]):
                break
        else:
            raise ExperimentError(f"no free spot for clutter object {name} around {obj}")
        discs.append((x, y, r))
        placed.append((str(name), (float(x), float(y)), float(rng.uniform(0, 2 * math.pi))))
    return tuple(placed)


@functools.lru_cache(maxsize=2)
def _predictor(path: str) -> Predictor:
    """The model, loaded once per process (`models.load_predictor`)."""
    from models.predictor import load_predictor

    return load_predictor(path)


def _probs(
    frame: dict[str, np.ndarray], scene: TrialScene, predictor: Predictor | None
) -> tuple[np.ndarray, list[float] | None]:
    """Grasp-type maps of a frame and their thresholds: the model's (at its training size), or
    ground truth if None."""
    from sim_check.grasp.scene import oracle_masks

    if predictor is None:
        return oracle_masks(frame["geom"], scene).astype(np.float32), None
    probs = predictor.probs(frame["image"], frame["depth"])
    return probs, [float(t) for t in predictor.thresholds]


def seed_kind(seed: int) -> str:
    """ "development" (0-9, tuning allowed), "report" (100 and up, never tuned on) or "other"."""
    if seed in DEVELOPMENT_SEEDS:
        return "development"
    return "report" if seed >= REPORT_SEED_MIN else "other"


def run_trial(spec: TrialSpec) -> list[Row]:
    """One trial: frame, saliency, maps, Ω, our plan and the baseline on the same scene.

    With `spec.clutter` K > 1 the K - 1 other objects (`clutter`) stand around the target; the
    saliency ROI picks one of them (`roi_on_target` says whether it is the target) and an attempt
    succeeds only if the target alone is lifted and held.

    Returns:
        two result rows (prior, baseline) with the `FIELDS` and `EXTRA_FIELDS` keys.
    """
    from sim_check.grasp.baseline import plan_baseline
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.planner import AttemptConfig, part_mask, plan_from_prior
    from sim_check.grasp.scene import TrialRenderer, TrialScene, trial_camera
    from sim_check.vision.analysis import visual_analysis
    from sim_check.vision_check import oracle_omega

    config = AttemptConfig(push_k=spec.push_k)
    # torch (with its own LLVM, via triton) must load before Mesa's EGL/llvmpipe or it crashes
    network = None if spec.oracle else _predictor(str(spec.checkpoint))
    xy, yaw = placement(spec.seed, spec.object, spec.trial)
    others = tuple(
        (OBJECTS[n], oxy, oyaw)
        for n, oxy, oyaw in clutter(spec.seed, spec.object, spec.trial, spec.clutter, spec.pool)
    )
    camera = trial_camera(width=spec.width, height=spec.height)
    scene = TrialScene(
        get_hand(spec.hand), OBJECTS[spec.object], xy=xy, yaw=yaw, camera=camera, others=others
    )
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        frame = renderer.render()
        t0 = time.perf_counter()
        probs, thresholds = _probs(frame, scene, network)
        omegas, _, sal = visual_analysis(
            frame["image"], probs, count=1, mode="fast", thresholds=thresholds
        )
        omega = omegas[0]
        vision_s = time.perf_counter() - t0
        oracle = omega if network is None else oracle_omega(frame, scene, saliency=sal)
        x, y, w, h = omega.roi
        region = np.zeros(probs.shape[1:], dtype=bool)
        level = 0.5 if thresholds is None else thresholds[omega.grasp_index]
        mask = probs[omega.grasp_index] >= level
        region[y : y + h, x : x + w] = mask[y : y + h, x : x + w]
        px, py = (round(float(v)) for v in omega.point)
        on_target = int(
            np.isin(
                frame["geom"][min(max(py, 0), spec.height - 1), min(max(px, 0), spec.width - 1)],
                scene.object_geoms,
            )
        )
        base = [spec.seed, sorted(OBJECTS).index(spec.object), spec.trial]
        ours = plan_from_prior(
            scene,
            frame["depth"],
            omega.point,
            omega.grasp_type,
            region=region,
            part=part_mask(mask, region),
            rng=np.random.default_rng([*base, 1]),
            max_attempts=spec.max_attempts,
            n_feasible=spec.n_feasible,
            config=config,
        )
        theirs = plan_baseline(
            scene,
            rng=np.random.default_rng([*base, 2]),
            max_attempts=spec.max_attempts,
            n_feasible=spec.n_feasible,
            config=config,
        )
        if spec.snapshot_dir is not None:
            _snapshot(spec, scene, renderer, frame, omega, (ours, theirs))
        if spec.failure_dir is not None:
            for res in (ours, theirs):
                if res.method not in spec.failure_methods:
                    continue
                if not (res.success and res.best is not None and res.best.strict):
                    _failure_snapshot(spec, scene, renderer, frame, omega, res, config)
    finally:
        renderer.close()
    rows = []
    for res, vis in ((ours, vision_s), (theirs, 0.0)):
        best, first = res.best, res.first
        rows.append(
            {
                "method": res.method,
                "object": spec.object,
                "trial": spec.trial,
                "success": int(res.success),
                "success_strict": int(best.strict) if best else 0,
                "attempts": res.attempts,
                "attempts_total": len(res.tried),
                "feasible": len(res.feasible),
                "checks": res.checks,
                "seconds": round(res.seconds + vis, 4),
                "seconds_per_attempt": round(res.seconds / max(1, len(res.tried)), 4),
                "vision_seconds": round(vis, 4),
                "grasp_type": omega.grasp_type if res.method == "prior" else "power",
                "oracle_grasp_type": oracle.grasp_type if res.method == "prior" else "",
                "point_x": omega.point[0] if res.method == "prior" else "",
                "point_y": omega.point[1] if res.method == "prior" else "",
                "fc_margin": round(best.fc_margin, 5) if best else "",
                "epsilon": round(best.epsilon, 5) if best else "",
                "moved_mm": round(1000 * best.moved, 2) if best else "",
                "turned_deg": round(math.degrees(best.turned), 2) if best else "",
                "first_strict": int(first.strict) if first else "",
                "ranked_changed": int(best is not first) if best else "",
                "cause": trial_cause(res),
                "causes": _pairs(Counter(r.cause for r in res.tried)),
                "roi_on_target": on_target if res.method == "prior" else "",
                "phase_steps": _pairs(sum((Counter(r.phase_steps) for r in res.tried), Counter())),
                "seconds_first": ""
                if math.isnan(res.seconds_first)
                else round(res.seconds_first, 4),
            }
        )
    return rows


CAUSE_RANK = {"no_contact": 0, "slipped": 1, "other_lifted": 2, "strict": 3, "held": 4}
"""How close an attempt came: a failed trial's best attempt is the highest-ranked, then the one
that rose most."""


def best_attempt(res: PlanResult) -> AttemptResult | None:
    """The attempt that explains a trial: the executed grasp when one held, otherwise the failed
    attempt that came closest (`CAUSE_RANK`, then the rise); None when nothing was tried."""
    if res.best is not None:
        return res.best
    if not res.tried:
        return None
    return max(res.tried, key=lambda r: (CAUSE_RANK.get(r.cause, -1), r.rise))


def trial_cause(res: PlanResult) -> str:
    """Why a trial ended as it did: `held` (strict test passed), `strict` (held, failed the strict
    test), or the best failed attempt's cause; `no_attempt` when the pre-filter left none."""
    best = best_attempt(res)
    return "no_attempt" if best is None else best.cause


def _pairs(counts: Counter[str]) -> str:
    """`name=count;...` in name order (results.csv cells)."""
    return ";".join(f"{k}={v}" for k, v in sorted(counts.items()) if v)


def parse_pairs(text: str) -> Counter[str]:
    """A `name=count;...` cell back as a Counter (blank: empty)."""
    out: Counter[str] = Counter()
    for item in str(text or "").split(";"):
        if "=" in item:
            k, v = item.split("=", 1)
            out[k] += int(v)
    return out


def _label(img: np.ndarray, lines: Sequence[str]) -> np.ndarray:
    import cv2

    img = np.ascontiguousarray(img)
    for i, text in enumerate(lines):
        # large enough to read at half size (the failure snapshots)
        org = (10, 34 + 34 * i)
        cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.9, (255, 255, 255), 5)
        cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2)
    return img


def _omega_panel(frame: dict[str, np.ndarray], omega: Omega) -> np.ndarray:
    import cv2

    pic = frame["image"].copy()
    x, y, w, h = omega.roi
    cv2.rectangle(pic, (x, y), (x + w - 1, y + h - 1), (255, 255, 0), 2)
    cv2.circle(pic, tuple(int(v) for v in omega.point), 6, (255, 0, 255), -1)
    return _label(pic, [f"s* = {omega.grasp_type}"])


CAUSE_TEXT = {
    "no_contact": "no contact: the fingers closed on nothing",
    "slipped": "slipped: touched, but did not come up with the hand",
    "strict": "held, failed the strict push test",
    "other_lifted": "another object came up with it",
    "held": "held, passed the strict test",
}


def _failure_snapshot(
    spec: TrialSpec,
    scene: TrialScene,
    renderer: TrialRenderer,
    frame: dict[str, np.ndarray],
    omega: Omega,
    res: PlanResult,
    config: AttemptConfig,
) -> None:
    """PNG (half size) of a failed trial: the frame with Ω, then the best attempt
    (`best_attempt`) after the squeeze and at its end (after the lift, or where the strict test
    stopped), labelled with why it failed and the trial's histogram of attempt causes."""
    from sim_check.grasp.planner import execute

    best = best_attempt(res)
    panels = [_omega_panel(frame, omega)]
    if best is None:
        blank = frame["image"] // 3
        panels += [_label(blank.copy(), [f"{res.method}: no attempt passed the pre-filter"])] * 2
    else:
        shot: dict[str, np.ndarray] = {}

        def keep(phase: str) -> None:
            shot[phase] = renderer.render()["image"]

        again = execute(scene, best.grasp, config=config, on_phase=keep, strict=best.tested)
        end = shot.get("pushed", shot.get("lifted", shot.get("squeezed", frame["image"] // 3)))
        hist = ", ".join(f"{k} {v}" for k, v in sorted(Counter(r.cause for r in res.tried).items()))
        panels.append(
            _label(
                shot.get("squeezed", frame["image"] // 3),
                [
                    f"{res.method}: best of {len(res.tried)} attempts",
                    f"after the squeeze: {best.grasp.grasp_type}",
                ],
            )
        )
        lines = [CAUSE_TEXT.get(again.cause, again.cause), f"rise {1000 * again.rise:.0f} mm"]
        if again.tested:
            lines.append(
                f"push: moved {1000 * again.moved:.0f} mm, turned {math.degrees(again.turned):.0f} deg"
            )
        panels.append(_label(end, [*lines, hist]))
    name = f"{res.method}_{spec.hand}_{spec.object}_{spec.trial:02d}.png"
    import cv2

    strip = np.concatenate(panels, axis=1)
    half = cv2.resize(
        strip, (strip.shape[1] // 2, strip.shape[0] // 2), interpolation=cv2.INTER_AREA
    )
    write_png(Path(str(spec.failure_dir)) / name, half)


def _snapshot(
    spec: TrialSpec,
    scene: TrialScene,
    renderer: TrialRenderer,
    frame: dict[str, np.ndarray],
    omega: Omega,
    results: tuple[PlanResult, PlanResult],
) -> None:
    """PNG: the frame with Ω's ROI and point, then each method's executed grasp, lifted."""
    import cv2

    from sim_check.grasp.planner import execute

    panels = [_omega_panel(frame, omega)]
    for res in results:
        shot: dict[str, np.ndarray] = {}

        def keep(phase: str, shot: dict[str, np.ndarray] = shot) -> None:
            if phase == "lifted":
                shot[phase] = renderer.render()["image"]

        if res.best is not None:
            execute(scene, res.best.grasp, on_phase=keep, strict=False)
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
        missing = set(FIELDS) - set(OPTIONAL_FIELDS) - set(reader.fieldnames or ())
        if missing:
            raise ExperimentError(f"{path}: missing columns {sorted(missing)}")
        return [{**dict.fromkeys(OPTIONAL_FIELDS, ""), **row} for row in reader]


def _write_results(path: Path, rows: list[Row]) -> None:
    buf = io.StringIO()
    writer = csv.DictWriter(
        buf, fieldnames=(*FIELDS, *EXTRA_FIELDS), lineterminator="\n", restval=""
    )
    writer.writeheader()
    key = {"prior": 0, "baseline": 1}
    for r in sorted(
        rows, key=lambda r: (str(r["object"]), int(r["trial"]), key.get(str(r["method"]), 2))
    ):
        writer.writerow(r)
    atomic_write_text(path, buf.getvalue())


def wilson(successes: int, trials: int) -> tuple[float, float]:
    """The 95 % Wilson score interval [low, high] of a success rate (`scipy.stats.binomtest`)."""
    from scipy.stats import binomtest

    ci = binomtest(successes, trials).proportion_ci(confidence_level=0.95, method="wilson")
    return float(ci.low), float(ci.high)


def _ints(rows: Sequence[Row], key: str) -> list[int]:
    """A column as ints, blanks (no grasp found) left out."""
    return [int(r[key]) for r in rows if str(r.get(key, "")) != ""]


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values)) if len(values) else float("nan")


def summarise(rows: Sequence[Row], objects: Sequence[str]) -> dict[str, dict[str, dict[str, Any]]]:
    """Per method and object (and "mean"): success rates with 95 % Wilson intervals, attempts,
    seconds and what the ranking changed.

    Keys of each entry:
        trials: number of trials.
        success, success_ci95: a grasp lifted the object 10 cm and held it (the paper's test),
            rate and [low, high].
        success_strict, success_strict_ci95: the executed grasp (the best-ranked held one) also
            passed the strict push test.
        attempts_success: mean attempts until the first feasible grasp over the trials that
            found one (the paper's definition); NaN when none did.
        attempts_all: the same over all trials, a failed trial counting its whole budget.
        attempts_total: mean attempts spent, the search on to `n_feasible` held grasps included.
        checks: mean kinematic pre-filter checks (no attempts).
        seconds: mean seconds per plan.
        first_strict: the strict rate had the first held grasp been executed instead.
        ranked_changed: fraction of the successful trials whose executed grasp is not the first
            held one (the ranking chose another).
        causes: trials per `trial_cause` (held, strict, slipped, no_contact, other_lifted).
        attempt_causes: attempts per cause (`sim_check.grasp.planner.CAUSES`), over all the trials.
        roi_on_target: fraction of the trials whose Ω grasp point lies on the intended object
            (ours; NaN for the baseline, which knows the object).

    Returns:
        {method: {object or "mean": {key: value}}}.
    """
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for method in ("prior", "baseline"):
        per: dict[str, dict[str, Any]] = {}
        for obj in [*objects, "mean"]:
            sel = [
                r for r in rows if r["method"] == method and (obj == "mean" or r["object"] == obj)
            ]
            if not sel:
                continue
            n = len(sel)
            ok = [r for r in sel if int(r["success"])]
            strict = sum(_ints(sel, "success_strict"))
            per[obj] = {
                "trials": n,
                "success": len(ok) / n,
                "success_ci95": list(wilson(len(ok), n)),
                "success_strict": strict / n,
                "success_strict_ci95": list(wilson(strict, n)),
                "attempts_success": _mean([float(r["attempts"]) for r in ok]),
                "attempts_all": _mean([float(r["attempts"]) for r in sel]),
                "attempts_total": _mean([float(r["attempts_total"]) for r in sel]),
                "checks": _mean([float(r["checks"]) for r in sel]),
                "seconds": _mean([float(r["seconds"]) for r in sel]),
                "first_strict": sum(_ints(sel, "first_strict")) / n,
                "ranked_changed": _mean([float(v) for v in _ints(ok, "ranked_changed")]),
                "causes": dict(sorted(Counter(str(r.get("cause", "")) for r in sel).items())),
                "attempt_causes": dict(
                    sorted(sum((parse_pairs(r.get("causes", "")) for r in sel), Counter()).items())
                ),
                "roi_on_target": _mean([float(v) for v in _ints(sel, "roi_on_target")]),
            }
            per[obj]["causes"].pop("", None)
        out[method] = per
    return out


def _pct(v: float | None) -> str:
    return "-" if v is None or math.isnan(v) else f"{100 * v:.1f} %"


def _num(v: float | None) -> str:
    return "-" if v is None or math.isnan(v) else f"{v:.1f}"


def table2_markdown(
    summary: dict[str, dict[str, dict[str, Any]]],
    *,
    hand: str,
    prior: str,
    budget: int = 40,
    seed: int | None = None,
    n_feasible: int = 1,
    push_k: float = PUSH_K,
    clutter: int = 1,
) -> str:
    """The paper's Table 2 layout, both success tests with 95 % Wilson intervals and both attempt
    definitions, then what ranking the held grasps changed."""

    def get(method: str, obj: str) -> dict[str, Any]:
        return summary.get(method, {}).get(obj, {})

    def rate(method: str, obj: str, key: str) -> str:
        e = get(method, obj)
        if key not in e:
            return "-"
        lo, hi = e[f"{key}_ci95"]
        return f"{_pct(e[key])} [{100 * lo:.0f}, {100 * hi:.0f}]"

    def attempts(method: str, obj: str) -> str:
        e = get(method, obj)
        return f"{_num(e.get('attempts_success'))} / {_num(e.get('attempts_all'))}"

    objs = [o for o in summary.get("prior", {}) if o != "mean"]
    where = "" if seed is None else f"; seed {seed} ({seed_kind(seed)} seed)"
    if clutter > 1:
        where += f"; clutter K = {clutter} (the target and {clutter - 1} other objects)"
    lines = [
        f"Hand: {hand}; prior: {prior}{where}; budget {budget} attempts per method and trial; "
        f"each method searches on to {n_feasible} held grasp(s), or to the first that passes the "
        "strict test, and executes the best-ranked.",
        "",
        "| Object | Trials | Success ours | Success baseline | Strict ours | Strict baseline "
        "| Attempts ours | Attempts baseline | s/plan ours | s/plan baseline |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for obj in [*objs, "mean"]:
        name = "**Mean**" if obj == "mean" else obj
        trials = int(get("prior", obj).get("trials", 0))
        lines.append(
            f"| {name} | {trials} | {rate('prior', obj, 'success')} | "
            f"{rate('baseline', obj, 'success')} | {rate('prior', obj, 'success_strict')} | "
            f"{rate('baseline', obj, 'success_strict')} | {attempts('prior', obj)} | "
            f"{attempts('baseline', obj)} | {_num(get('prior', obj).get('seconds'))} | "
            f"{_num(get('baseline', obj).get('seconds'))} |"
        )
    lines += [
        "",
        "| Method | Trials with a held grasp | Executed grasp is not the first held one | "
        "Strict, first held grasp executed | Strict, best-ranked executed | "
        "Attempts spent (all trials) | Kinematic checks |",
        "|---|---|---|---|---|---|---|",
    ]
    for method, label in (("prior", "ours"), ("baseline", "baseline")):
        e = get(method, "mean")
        if not e:
            continue
        held = round(e["success"] * e["trials"])
        lines.append(
            f"| {label} | {held} of {e['trials']} | {_pct(e['ranked_changed'])} | "
            f"{_pct(e['first_strict'])} | {_pct(e['success_strict'])} | "
            f"{_num(e['attempts_total'])} | {_num(e['checks'])} |"
        )
    lines += [
        "",
        "Success: lifted 10 cm and held 0.3 s (the paper's test). Strict: the executed grasp also "
        f"holds against an external force of {push_k:g} x the object's weight along +x, -x, +y, "
        "-y, +z, -z in turn, 1 s each, the object moving < 2 cm and turning < 15 deg in the palm's "
        "frame (as DexGraspBench / DexGraspNet). [low, high]: 95 % Wilson interval. Attempts: mean "
        "attempts until the first feasible grasp over the successful trials / over all trials (a "
        "failed trial counts the whole budget). Both methods skip poses whose palm would touch "
        "the table without an attempt (kinematic checks). Paper (Shadow hand): ours 88.3 % / 3.5, "
        "baseline 71.6 % / 20.5.",
        "",
    ]
    return "\n".join(lines + _causes_markdown(summary, objs, clutter=clutter))


def _causes_markdown(
    summary: dict[str, dict[str, dict[str, Any]]], objs: Sequence[str], *, clutter: int = 1
) -> list[str]:
    """Where the attempts go: per object and method, how the trials ended and every attempt's
    cause; in clutter also how often Ω's point lay on the intended object. Empty for rows
    written before these columns existed."""
    have = any(
        summary.get(m, {}).get("mean", {}).get("attempt_causes") for m in ("prior", "baseline")
    )
    if not have:
        return []

    def fmt(counts: dict[str, int]) -> str:
        return ", ".join(f"{k} {v}" for k, v in counts.items()) or "-"

    roi = clutter > 1
    lines = [
        f"Where the attempts go ({'clutter K = ' + str(clutter) + '; ' if roi else ''}trial: "
        "how each trial ended, its executed grasp's outcome or its best attempt's failure; "
        "attempts: the cause of every attempt):",
        "",
        "| Object | Method |" + (" Ω on target |" if roi else "") + " Trials | Attempts |",
        "|---|---|" + ("---|" if roi else "") + "---|---|",
    ]
    for obj in [*objs, "mean"]:
        for method, label in (("prior", "ours"), ("baseline", "baseline")):
            e = summary.get(method, {}).get(obj)
            if not e:
                continue
            name = "**Mean**" if obj == "mean" else obj
            cell = f" {_pct(e.get('roi_on_target'))} |" if roi else ""
            lines.append(
                f"| {name} | {label} |{cell} {fmt(e.get('causes', {}))} | "
                f"{fmt(e.get('attempt_causes', {}))} |"
            )
    lines += [
        "",
        "held: passed the strict test; strict: held, failed the strict test; slipped: touched "
        "but did not come up with the hand; no_contact: closed on nothing; other_lifted: another "
        "object came up too (clutter).",
        "",
    ]
    return lines


def timing(rows: Sequence[Row]) -> dict[str, dict[str, Any]]:
    """Seconds per plan (mean, median, max) and per attempt, per method; where the rows have
    `seconds_first`, the median planning seconds until the first feasible grasp over the trials
    that found one (`seconds_first_median`) and over every trial, a trial without one counting
    its whole search (`seconds_unranked_median`: what a search stopping at the first feasible
    grasp takes); and the mean simulation steps per attempt in each phase (approach, close,
    squeeze, lift, hold, push) where the rows have them."""
    out: dict[str, dict[str, Any]] = {}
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
            sel = [r for r in rows if r["method"] == method]
            if all("seconds_first" in r for r in sel):
                found = [float(r["seconds_first"]) for r in sel if r["seconds_first"] != ""]
                # an unranked search (n_feasible 1) stops at the first feasible grasp, or runs
                # its whole budget when there is none
                unranked = [
                    float(r["seconds_first"])
                    if r["seconds_first"] != ""
                    else float(r["seconds"]) - float(r.get("vision_seconds") or 0.0)
                    for r in sel
                ]
                out[method]["seconds_first_median"] = float(np.median(found)) if found else None
                out[method]["seconds_first_plans"] = len(found)
                out[method]["seconds_unranked_median"] = float(np.median(unranked))
            steps = sum((parse_pairs(r.get("phase_steps", "")) for r in sel), Counter())
            n_att = sum(int(r["attempts_total"]) for r in sel if r.get("phase_steps"))
            if steps and n_att:
                out[method]["steps_per_attempt"] = {
                    k: round(v / n_att, 1) for k, v in sorted(steps.items())
                }
    return out


def _json_safe(value: Any) -> Any:
    """NaN as null, so summary.json is strict JSON."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_json_safe(v) for v in value]
    return value


def write_reports(out: Path, config: dict[str, Any]) -> dict[str, dict[str, dict[str, Any]]]:
    """Write table2.md, summary.json and timing.json from `out`/results.csv and the run's config.

    The one-process run and `--merge` both end here, reading the rows back from the file, so the
    same rows give the same bytes.

    Returns:
        the summary (`summarise`).
    """
    rows = read_results(out / "results.csv")
    objects = list(config["objects"])
    summary = summarise(rows, objects)
    budget = int(config["max_attempts"])
    seed = int(config["seed"])
    n_feasible = int(config.get("n_feasible", 1))
    push_k = float(config.get("push_k", PUSH_K))
    atomic_write_text(
        out / "table2.md",
        table2_markdown(
            summary,
            hand=config["hand"],
            prior=config["prior"],
            budget=budget,
            seed=seed,
            n_feasible=n_feasible,
            push_k=push_k,
            clutter=int(config.get("clutter", 1)),
        ),
    )
    doc = {
        "config": {**config, "seed_kind": seed_kind(seed)},
        "methods": {
            method: {**per.get("mean", {}), "objects": {o: per[o] for o in objects if o in per}}
            for method, per in summary.items()
        },
    }
    atomic_write_text(out / "summary.json", json.dumps(_json_safe(doc), indent=2) + "\n")
    atomic_write_text(out / "timing.json", json.dumps(timing(rows), indent=2) + "\n")
    return summary


# ---------------------------------------------------------------------------------------------
# shards


def parse_shard(text: str) -> tuple[int, int]:
    """`I/N` (0 <= I < N) as (I, N).

    Raises:
        ExperimentError: not of that form.
    """
    try:
        i, n = (int(v) for v in text.split("/"))
    except ValueError:
        raise ExperimentError(f"--shard {text!r}: expected I/N, e.g. 0/4") from None
    if not 0 <= i < n:
        raise ExperimentError(f"--shard {text!r}: need 0 <= I < N")
    return i, n


def shard_trials(
    objects: Sequence[str], trials: int, shard: tuple[int, int] | None
) -> list[tuple[str, int]]:
    """The (object, trial) pairs one shard runs: every N-th of the experiment's trials in order
    (objects, then trials), from the I-th; all of them when `shard` is None."""
    pairs = [(obj, t) for obj in objects for t in range(trials)]
    if shard is None:
        return pairs
    i, n = shard
    return pairs[i::n]


def _shard_dir(out: Path, shard: tuple[int, int]) -> Path:
    return out / "shards" / f"{shard[0]}-of-{shard[1]}"


def _complete(rows: Sequence[Row]) -> set[tuple[str, int]]:
    """(object, trial) pairs with a row for both methods."""
    done = {(str(r["object"]), int(r["trial"])) for r in rows if r["method"] == "prior"}
    return done & {(str(r["object"]), int(r["trial"])) for r in rows if r["method"] == "baseline"}


def merge_shards(out: Path) -> Row:
    """`--merge DIR`: results.csv, table2.md, summary.json and timing.json of all shards' rows.

    Raises:
        ExperimentError: no config.json, no shards, shards of different N or a missing one,
            a trial in two shards, or trials of the experiment that no shard has finished.
    """
    cfg_path = out / "config.json"
    if not cfg_path.is_file():
        raise ExperimentError(f"{out}: no config.json, not a gtd-sim-check folder")
    config = json.loads(cfg_path.read_text())
    found: dict[int, set[int]] = {}
    for d in sorted((out / "shards").glob("*-of-*")):
        index, _, count = d.name.partition("-of-")
        if index.isdigit() and count.isdigit():
            found.setdefault(int(count), set()).add(int(index))
    if not found:
        raise ExperimentError(f"{out}: no shards/I-of-N folders to merge")
    if len(found) > 1:
        raise ExperimentError(f"{out}: shards of different N {sorted(found)}; keep one")
    n, have = next(iter(found.items()))
    missing_shards = sorted(set(range(n)) - have)
    if missing_shards:
        raise ExperimentError(f"{out}: shards {missing_shards} of {n} are missing")
    rows: list[Row] = []
    owner: dict[tuple[str, int], int] = {}
    for i in range(n):
        part = read_results(_shard_dir(out, (i, n)) / "results.csv")
        finished = _complete(part)
        part = [r for r in part if (r["object"], int(r["trial"])) in finished]
        for key in finished:
            if key in owner:
                raise ExperimentError(f"{out}: trial {key} is in shards {owner[key]} and {i}")
            owner[key] = i
        rows += part
    wanted = shard_trials(config["objects"], int(config["trials"]), None)
    missing = [k for k in wanted if k not in owner]
    if missing:
        raise ExperimentError(
            f"{out}: {len(missing)} trials not finished in any shard (first: {missing[0]}); "
            "run the shards again, they resume"
        )
    _write_results(out / "results.csv", rows)
    summary = write_reports(out, config)
    return {"summary": summary, "trials_run": 0, "rows": len(rows), "shards": n}


# ---------------------------------------------------------------------------------------------
# CLI


def build_parser() -> argparse.ArgumentParser:
    """Options of `gtd-sim-check`."""
    p = argparse.ArgumentParser(prog="gtd-sim-check", description=__doc__.split("\n")[0])
    p.add_argument("--hand", choices=("shadow", "barrett", "gripper"), default="shadow")
    p.add_argument(
        "--objects",
        default="ycb6",
        help="ycb6, household (the 12 household objects, unseen by the YCB tuning), train, tune, "
        "test (the object-level split), an object file FILE.yaml, or a comma-separated list of these "
        "and object names",
    )
    p.add_argument(
        "--clutter",
        type=int,
        default=1,
        metavar="K",
        help="K objects on the table: the target and K-1 others from the object set around it, "
        "not touching; only the target may be lifted (default 1: the target alone)",
    )
    p.add_argument(
        "--failure-snapshots",
        type=int,
        default=1,
        choices=(0, 1, 2),
        help="PNGs of failed trials in snapshots/failures/ (the best attempt and why it failed, "
        "half size): 1 ours (default), 2 ours and the baseline, 0 none",
    )
    p.add_argument("--trials", type=int, default=10, help="trials per object (random placements)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--checkpoint", help="model checkpoint giving the grasp-type maps")
    src.add_argument(
        "--oracle-prior", action="store_true", help="ground-truth masks instead of a model"
    )
    p.add_argument("--out", help="output folder (resumes what is there)")
    p.add_argument("--workers", type=int, default=1, help="worker processes (one trial each)")
    p.add_argument(
        "--seed",
        type=int,
        default=0,
        help="experiment seed: 0-9 development (tuning allowed), 100 and up report seeds",
    )
    p.add_argument("--max-attempts", type=int, default=40, help="attempt budget of both methods")
    p.add_argument(
        "--n-feasible",
        type=int,
        default=3,
        help="both methods search on to this many held grasps (attempts counted), or to the "
        "first that passes the strict test, and execute the best-ranked",
    )
    p.add_argument(
        "--push-k", type=float, default=PUSH_K, help="strict test force, times the weight"
    )
    p.add_argument("--snapshots", type=int, default=1, help="trials per object with PNG snapshots")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument(
        "--vision-only",
        action="store_true",
        help="no physics: the model's s* and p against the oracle's on the same trial frames "
        "(writes vision.csv and vision.json; needs --checkpoint)",
    )
    p.add_argument(
        "--shard", help="I/N: run every N-th trial from the I-th (0-based) into --out/shards/"
    )
    p.add_argument(
        "--merge", metavar="DIR", help="write the reports of the union of DIR's shards and stop"
    )
    return p


def run_vision(args: argparse.Namespace) -> Row:
    """`--vision-only`: `sim_check.vision_check` on this experiment's trial frames."""
    from sim_check.vision_check import run_vision_only, summary_line

    if not args.checkpoint:
        raise ExperimentError("--vision-only compares a model with the oracle: give --checkpoint")
    if args.trials < 1:
        raise ExperimentError("--trials must be >= 1")
    summary = run_vision_only(
        checkpoint=args.checkpoint,
        hand=args.hand,
        objects=_objects(args.objects),
        trials=args.trials,
        seed=args.seed,
        out=Path(args.out),
        placement=placement,
        width=args.width,
        height=args.height,
    )
    print(summary_line(summary) + f"; {summary['seconds_per_frame']:.2f} s per frame")
    print(f"wrote {Path(args.out) / 'vision.csv'}")
    return summary


def _objects(arg: str) -> tuple[str, ...]:
    return resolve_objects(arg, groups=OBJECT_SETS)


def _worker_init(objects: tuple[ObjectSpec, ...] = ()) -> None:
    register_objects(objects)  # objects from files: a spawned process has only the built-ins
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover
        pass


def run_experiment(args: argparse.Namespace) -> Row:
    """Run (or resume) the experiment (or its `--shard`) the parsed options describe.

    Returns:
        dict with `summary` (None for a shard), `trials_run`, `rows`.
    """
    from tqdm import tqdm

    if not args.checkpoint and not args.oracle_prior:
        raise ExperimentError("one of --checkpoint or --oracle-prior is required")
    if not args.out:
        raise ExperimentError("--out is required")
    objects = _objects(args.objects)
    for name in objects:
        footprint_radius(OBJECTS[name])  # validates the spec early
    if min(args.trials, args.max_attempts, args.workers, args.n_feasible, args.clutter) < 1:
        raise ExperimentError(
            "--trials, --max-attempts, --workers, --n-feasible and --clutter must be >= 1"
        )
    if not args.push_k > 0:
        raise ExperimentError("--push-k must be > 0")
    shard = parse_shard(args.shard) if args.shard else None
    if args.checkpoint:
        _predictor(str(args.checkpoint))  # checked once, here: a bad model fails before any trial
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    prior = "oracle" if args.oracle_prior else f"checkpoint {args.checkpoint}"
    config: dict[str, Any] = {
        "hand": args.hand,
        "prior": prior,
        "seed": args.seed,
        "max_attempts": args.max_attempts,
        "n_feasible": args.n_feasible,
        "push_k": args.push_k,
        "width": args.width,
        "height": args.height,
    }
    if args.clutter > 1:  # absent for K = 1, so folders from before --clutter still resume
        config["clutter"] = args.clutter
    cfg_path = out / "config.json"
    if cfg_path.exists():
        old = json.loads(cfg_path.read_text())
        diff = {k: (old.get(k), v) for k, v in config.items() if old.get(k) != v}
        if diff:
            raise ExperimentError(
                f"{out} holds results of another experiment (differs in {diff}); use a new --out"
            )
    config = {**config, "objects": list(objects), "trials": args.trials}
    atomic_write_text(cfg_path, json.dumps(config, indent=2) + "\n")
    results = (out if shard is None else _shard_dir(out, shard)) / "results.csv"
    results.parent.mkdir(parents=True, exist_ok=True)
    rows: list[Row] = list(read_results(results))
    done = _complete(rows)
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
            args.n_feasible,
            args.push_k,
            args.clutter,
            objects,
            str(snap / "failures") if args.failure_snapshots else None,
            ("prior", "baseline")[: args.failure_snapshots],
        )
        for obj, t in shard_trials(objects, args.trials, shard)
        if (obj, t) not in done
    ]
    if specs and args.snapshots > 0:
        snap.mkdir(exist_ok=True)
    if specs and args.failure_snapshots:
        (snap / "failures").mkdir(parents=True, exist_ok=True)

    def finish(new_rows: list[Row]) -> None:
        rows.extend(new_rows)
        _write_results(results, rows)

    if not results.exists():
        _write_results(results, rows)
    label = args.hand if shard is None else f"{args.hand} shard {shard[0]}/{shard[1]}"
    bar = tqdm(total=len(specs), desc=f"{label} trials", unit="trial", disable=None)
    if args.workers == 1 or len(specs) <= 1:
        for s in specs:
            finish(run_trial(s))
            bar.update()
    else:
        ctx = multiprocessing.get_context("spawn")
        with ctx.Pool(
            min(args.workers, len(specs)),
            initializer=_worker_init,
            initargs=(registered_objects(),),
        ) as pool:
            for new in pool.imap_unordered(run_trial, specs):
                finish(new)
                bar.update()
    bar.close()
    summary = write_reports(out, config) if shard is None else None
    return {"summary": summary, "trials_run": len(specs), "rows": len(rows), "results": results}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-sim-check`; returns the exit status."""
    args = build_parser().parse_args(argv)
    from gtd.offscreen import RenderError
    from sim_check.grasp.hands import HandError

    try:
        if args.vision_only:
            run_vision(args)
            return 0
        result = merge_shards(Path(args.merge)) if args.merge else run_experiment(args)
    except (ValueError, OSError, HandError, RenderError) as e:
        return report_error(e)
    out = Path(args.merge or args.out)
    if result["summary"] is None:
        print(f"{result['trials_run']} trials run, results in {result['results']}")
        print(f"when every shard is done: gtd-sim-check --merge {out}")
        return 0
    print((out / "table2.md").read_text(), end="")
    if args.merge:
        print(f"merged {result['shards']} shards, results in {out / 'results.csv'}")
    else:
        print(f"{result['trials_run']} trials run, results in {out / 'results.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
