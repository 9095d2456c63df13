"""Vision measured apart from physics: on the experiment's own trial frames, the model's Ω against
the oracle's (ground-truth maps from segmentation), with no grasp attempted.

For each frame: one VOCUS2 saliency map gives the ROI both analyses share; s* and p come from the
model's maps (`models.Predictor`, at its training size) and from the oracle's; p' is each point
back-projected on the depth frame. `gtd-sim-check --vision-only` writes `vision.csv`:

    object, trial, grasp_type, oracle_grasp_type, oracle_tied_types, point_error_mm, roi_on_object

`point_error_mm`: 3D distance between the model's p' and the oracle's (empty where the depth at
either point is unknown); `roi_on_object`: 1 when the ROI holds at least half of the object's
visible pixels; `oracle_tied_types`: every type whose oracle score equals the best one ("|"-joined);
`accepted`: 1 when the model's s* is among the grasp types of the object part under its p;
`on_object`: 1 when its p lies on the trial's object; `object_set`: the named set the object was
run as part of (`--objects`), or the built-in set it belongs to.
Some parts carry two types on exactly the same pixels (the apple's and the orange's bodies are
power and precision), so the oracle's scores tie and its s* is only the lower index: s* agreement
counts the model as agreeing when its s* is any of the oracle's tied types (`agreement`), and
`agreement_strict` requires the oracle's tie-break too. The summary gives three rates, s*
agreement, s* accepted and p on the object, then the median point error and the ROI hit rate.
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gtd.io import atomic_write_text
from gtd.objects import OBJECTS
from sim_check.vision.support import ROI_MASK, roi_saliency

if TYPE_CHECKING:
    from models.predictor import Predictor
    from sim_check.grasp.scene import TrialScene
    from sim_check.vision.analysis import Omega

VISION_FIELDS = (
    "object",
    "trial",
    "grasp_type",
    "oracle_grasp_type",
    "oracle_tied_types",
    "point_error_mm",
    "roi_on_object",
    "accepted",
    "on_object",
    "object_set",
)
TIE_TOLERANCE = 1e-6
"""Oracle scores (mean ground-truth maps in the ROI) this close to the best one are a tie."""
ROI_HIT_FRACTION = 0.5
"""The ROI is "on the object" when it holds at least this fraction of the object's visible pixels."""
Placement = Callable[[int, str, int], tuple[tuple[float, float], float]]
"""(seed, object, trial) -> ((x, y), yaw): where a trial puts its object."""


def oracle_omega(
    frame: dict[str, np.ndarray],
    scene: TrialScene,
    *,
    saliency: np.ndarray | None,
    mode: str = "fast",
    rois: Sequence[Sequence[int]] | None = None,
) -> Omega:
    """Ω of the ground-truth maps of a rendered frame, in the ROI of `saliency` (or `rois`)."""
    from sim_check.grasp.scene import oracle_masks
    from sim_check.vision.analysis import analyze_image

    probs = oracle_masks(frame["geom"], scene).astype(np.float32)
    return analyze_image(
        frame["image"],
        probs=probs,
        saliency=saliency,
        rois=rois,
        mode=mode,  # type: ignore[arg-type]
    ).omegas[0]


def tied_types(omega: Omega) -> tuple[str, ...]:
    """The grasp types whose ROI score ties with s*'s (s* first)."""
    from gtd.taxonomy import GRASP_TYPES

    best = omega.scores[omega.grasp_index]
    tied = [t for t, s in zip(GRASP_TYPES, omega.scores, strict=True) if best - s <= TIE_TOLERANCE]
    return (omega.grasp_type, *(t for t in tied if t != omega.grasp_type))


def compare_frame(
    frame: dict[str, np.ndarray],
    scene: TrialScene,
    predictor: Predictor,
    *,
    mode: str = "fast",
    roi_mask: str = ROI_MASK,
) -> dict[str, Any]:
    """The model's Ω against the oracle's on one frame (same ROI, `roi_saliency`'s).

    Returns:
        {"grasp_type", "oracle_grasp_type", "oracle_tied_types" (tuple), "point_error_mm" (float,
        nan if depth is unknown at a point), "roi_on_object" (0/1), "model": Ω, "oracle": Ω}.
    """
    from sim_check.vision.analysis import analyze_image

    sal = roi_saliency(frame["image"], frame["depth"], roi_mask=roi_mask, mode=mode)  # type: ignore[arg-type]
    ours = analyze_image(
        frame["image"], predictor=predictor, depth=frame["depth"], saliency=sal
    ).omegas[0]
    truth = oracle_omega(frame, scene, saliency=sal, mode=mode)
    points = scene.camera.backproject(frame["depth"], np.array([ours.point, truth.point]))
    error = float(np.linalg.norm(points[0] - points[1])) * 1000.0
    on_object = np.isin(frame["geom"], np.asarray(scene.object_geoms))
    x, y, w, h = ours.roi
    inside = int(on_object[y : y + h, x : x + w].sum())
    total = int(on_object.sum())
    return {
        "grasp_type": ours.grasp_type,
        "oracle_grasp_type": truth.grasp_type,
        "oracle_tied_types": tied_types(truth),
        "point_error_mm": error,
        "roi_on_object": int(total > 0 and inside >= ROI_HIT_FRACTION * total),
        **point_checks(frame["geom"], scene, ours.point, ours.grasp_type),
        "model": ours,
        "oracle": truth,
    }


def point_checks(
    geom: np.ndarray, scene: TrialScene, point: tuple[int, int], grasp_type: str
) -> dict[str, int]:
    """Whether a grasp point (x, y) lies on the trial's object (`on_object`) and whether
    `grasp_type` is one that the object part under it affords (`accepted`; 0 off every part).

    Args:
        geom: (H, W) int32 geom id per pixel of the frame.
        scene: the scene it was rendered from (its object and clutter parts).
        point: (x, y) pixel, clipped to the frame.
        grasp_type: s*.
    """
    h, w = geom.shape
    x, y = (round(float(v)) for v in point)
    gid = int(geom[min(max(y, 0), h - 1), min(max(x, 0), w - 1)])
    objects = [(scene.obj, scene.object_geoms)]
    objects += [(o[0], g) for o, g in zip(scene.others, scene.other_geoms, strict=True)]
    types: frozenset[str] = frozenset()
    for spec, geoms in objects:
        for part, g in zip(spec.parts, geoms, strict=True):
            if int(g) == gid:
                types = part.grasp_types
    return {
        "accepted": int(grasp_type in types),
        "on_object": int(bool(np.isin(gid, scene.object_geoms))),
    }


def vision_trial(
    predictor: Predictor,
    *,
    hand: str,
    obj: str,
    trial: int,
    xy: tuple[float, float],
    yaw: float,
    width: int = 640,
    height: int = 480,
    object_set: str = "",
    roi_mask: str = ROI_MASK,
) -> dict[str, Any]:
    """Render a trial's frame as the experiment does (same scene, same reset) and compare
    (`compare_frame`, its ROI as `roi_mask` says); `object_set` is recorded in the row."""
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import TrialScene, start_frame, trial_camera

    camera = trial_camera(width=width, height=height)
    scene = TrialScene(get_hand(hand), OBJECTS[obj], xy=xy, yaw=yaw, camera=camera)
    frame = start_frame(scene)
    result = compare_frame(frame, scene, predictor, roi_mask=roi_mask)
    err = result["point_error_mm"]
    return {
        "object": obj,
        "trial": trial,
        "grasp_type": result["grasp_type"],
        "oracle_grasp_type": result["oracle_grasp_type"],
        "oracle_tied_types": "|".join(result["oracle_tied_types"]),
        "point_error_mm": round(err, 2) if math.isfinite(err) else "",
        "roi_on_object": result["roi_on_object"],
        "accepted": result["accepted"],
        "on_object": result["on_object"],
        "object_set": object_set,
    }


def vision_summary(rows: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """s* agreement, s* accepted, p on the object, median point error (mm, over frames where it is
    known) and ROI hit rate (rows without `accepted`/`on_object` give NaN for those)."""
    n = len(rows)
    errors = [float(r["point_error_mm"]) for r in rows if r["point_error_mm"] not in ("", None)]

    def agrees(r: dict[str, Any]) -> bool:
        tied = str(r.get("oracle_tied_types") or r["oracle_grasp_type"]).split("|")
        return r["grasp_type"] in tied

    return {
        "frames": n,
        "agreement": sum(agrees(r) for r in rows) / n if n else math.nan,
        "agreement_strict": sum(r["grasp_type"] == r["oracle_grasp_type"] for r in rows) / n
        if n
        else math.nan,
        "median_point_error_mm": float(np.median(errors)) if errors else math.nan,
        "within_20mm": sum(e <= 20.0 for e in errors) / n if n else math.nan,
        "roi_hit_rate": sum(int(r["roi_on_object"]) for r in rows) / n if n else math.nan,
        "accepted_rate": _rate(rows, "accepted"),
        "on_object_rate": _rate(rows, "on_object"),
    }


def _rate(rows: Sequence[dict[str, Any]], key: str) -> float:
    values = [int(r[key]) for r in rows if str(r.get(key, "")) != ""]
    return sum(values) / len(values) if values and len(values) == len(rows) else math.nan


def summary_line(summary: dict[str, Any]) -> str:
    """One line: the three rates (s* agreement, s* accepted, p on the object), then the median
    point error and the ROI hit rate."""
    return (
        f"vision on {summary['frames']} frames: s* agreement {100 * summary['agreement']:.1f} % "
        f"({100 * summary['agreement_strict']:.1f} % with the oracle's tie-break), "
        f"s* accepted {100 * summary['accepted_rate']:.1f} %, "
        f"p on the object {100 * summary['on_object_rate']:.1f} %, "
        f"median point error {summary['median_point_error_mm']:.1f} mm "
        f"({100 * summary['within_20mm']:.1f} % within 20 mm), "
        f"ROI hit rate {100 * summary['roi_hit_rate']:.1f} %"
    )


def write_vision_csv(path: Path, rows: Sequence[dict[str, Any]]) -> None:
    """Write `vision.csv` (VISION_FIELDS, sorted by object and trial) atomically."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=VISION_FIELDS, lineterminator="\n")
    writer.writeheader()
    for r in sorted(rows, key=lambda r: (str(r["object"]), int(r["trial"]))):
        writer.writerow({k: r[k] for k in VISION_FIELDS})
    atomic_write_text(path, buf.getvalue())


def run_vision_only(
    *,
    checkpoint: str,
    hand: str,
    objects: Sequence[str],
    trials: int,
    seed: int,
    out: Path,
    placement: Placement,
    width: int = 640,
    height: int = 480,
    progress: bool | None = None,
    object_set: str | Callable[[str], str] = "",
    roi_mask: str = ROI_MASK,
) -> dict[str, Any]:
    """Every trial frame of an experiment, model against oracle; writes vision.csv and vision.json.

    `object_set`: the set name written in every row, or a function of the object name;
    `roi_mask`: where the ROI is looked for (`sim_check.vision.support.roi_saliency`).

    Returns:
        the summary (`vision_summary`) with "seconds_per_frame".

    Raises:
        models.PredictorError: the model cannot be loaded.
    """
    from tqdm import tqdm

    from models.predictor import load_predictor

    # torch (with its own LLVM) must load before Mesa's EGL/llvmpipe: the model first
    predictor = load_predictor(checkpoint)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    t0 = time.perf_counter()
    jobs = [(obj, t) for obj in objects for t in range(trials)]
    for obj, t in tqdm(jobs, desc="vision", unit="frame", disable=progress is False or None):
        xy, yaw = placement(seed, obj, t)
        rows.append(
            vision_trial(
                predictor,
                hand=hand,
                obj=obj,
                trial=t,
                xy=xy,
                yaw=yaw,
                width=width,
                height=height,
                object_set=object_set(obj) if callable(object_set) else object_set,
                roi_mask=roi_mask,
            )
        )
        write_vision_csv(out / "vision.csv", rows)  # after every frame: an interruption keeps them
    summary = vision_summary(rows)
    summary["seconds_per_frame"] = (time.perf_counter() - t0) / max(1, len(rows))
    doc = {
        "checkpoint": checkpoint,
        "model": predictor.describe(),
        "hand": hand,
        "seed": seed,
        "objects": list(objects),
        "trials": trials,
        "width": width,
        "height": height,
        "roi_mask": roi_mask,
        "summary": summary,
    }
    atomic_write_text(out / "vision.json", json.dumps(doc, indent=2, allow_nan=True) + "\n")
    return summary
