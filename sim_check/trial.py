"""One trial of the grasping experiment, as typed stages: `Frame -> Omega -> plan -> TrialResult`.

A trial places its object (and in clutter the others) on the table, renders the scene's `Frame`,
turns it into Ω (`frame_omega`: VOCUS2's ROI, the grasp-type maps of a model or of the oracle, and
Ω with its region and part masks made by the analysis's one threshold rule), plans ours from Ω
(`sim_check.grasp.ours.plan`) and the baseline on the same reset scene, with the same budget,
attempt settings and pre-filter. `TrialResult` holds what happened, the rows of `results.csv`
(`TrialResult.rows`) and the recorded physics states the snapshots are drawn from.
"""

from __future__ import annotations

import functools
import math
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from gtd.objects import OBJECTS
from sim_check.results import Row, format_pairs, trial_cause
from sim_check.spec import TrialSpec, clutter, object_index, placement, table_view
from sim_check.vision.support import ROI_MASK

if TYPE_CHECKING:
    from models.predictor import Predictor
    from sim_check.grasp.scene import Frame, TrialScene
    from sim_check.grasp.search import PlanResult
    from sim_check.vision.analysis import Omega


@functools.lru_cache(maxsize=2)
def load_model(path: str) -> Predictor:
    """The model, loaded once per process (`models.load_predictor`)."""
    from models.predictor import load_predictor

    return load_predictor(path)


def frame_probs(
    frame: Frame, scene: TrialScene, predictor: Predictor | None
) -> tuple[np.ndarray, list[float] | None]:
    """Grasp-type maps (6, H, W) float32 of a frame and their thresholds: the model's (at its
    training size), or the ground truth's (thresholds None: 0.5) if `predictor` is None."""
    from sim_check.grasp.scene import oracle_masks

    if predictor is None:
        return oracle_masks(frame.geom, scene).astype(np.float32), None
    probs = predictor.probs(frame.image, frame.depth)
    return probs, [float(t) for t in predictor.thresholds]


@dataclass(frozen=True)
class Perception:
    """The stage `Frame -> Omega`.

    Attributes:
        omega: Ω of the most salient region, with its region and part masks.
        oracle: the oracle's Ω in the same ROI (`omega` itself when the prior is the oracle).
        seconds: wall time of the maps and the analysis.
        saliency: (H, W) the VOCUS2 map both Ω share; None when the ROI was given.
        alternatives: Ω of the grasp types after s* in the same ROI that the maps predict there
            (`sim_check.vision.analysis.alternatives`), the types ours turns to.
    """

    omega: Omega
    oracle: Omega
    seconds: float
    saliency: np.ndarray | None
    alternatives: tuple[Omega, ...] = ()


def target_box(frame: Frame, scene: TrialScene) -> tuple[int, int, int, int] | None:
    """The bounding box (x, y, w, h) of the target object's pixels, or None when none shows."""
    ys, xs = np.nonzero(np.isin(frame.geom, scene.object_geoms))
    if len(xs) == 0:
        return None
    x0, y0 = int(xs.min()), int(ys.min())
    return x0, y0, int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1


def frame_omega(
    frame: Frame,
    scene: TrialScene,
    predictor: Predictor | None,
    *,
    roi: tuple[int, int, int, int] | None = None,
    with_alternatives: bool = False,
    roi_mask: str = ROI_MASK,
) -> Perception:
    """Ω of a trial's frame: VOCUS2's ROI (fast mode; with `roi_mask` "support" on what depth
    shows standing on the table, `sim_check.vision.support.roi_saliency`) or the given `roi`, the maps (`frame_probs`)
    and the visual analysis, whose threshold rule also makes Ω's region and part masks, with
    `with_alternatives` also the Ω of the next-ranked types (only the turns of `--switch-after`
    read them); the oracle's Ω in the same ROI."""
    from sim_check.vision.analysis import alternatives, analyze_image, visual_analysis
    from sim_check.vision.support import roi_saliency
    from sim_check.vision_check import oracle_omega

    t0 = time.perf_counter()
    probs, thresholds = frame_probs(frame, scene, predictor)
    sal: np.ndarray | None = None
    if roi is None:
        sal = roi_saliency(frame.image, frame.depth, roi_mask=roi_mask)
        omegas, _, sal = visual_analysis(
            frame.image, probs, count=1, saliency=sal, thresholds=thresholds
        )
    else:
        omegas = list(
            analyze_image(frame.image, probs=probs, rois=[roi], thresholds=thresholds).omegas
        )
    omega = omegas[0]
    others = alternatives(probs, omega, thresholds=thresholds) if with_alternatives else ()
    seconds = time.perf_counter() - t0
    frame_dict = {"image": frame.image, "depth": frame.depth, "geom": frame.geom}
    oracle = (
        omega
        if predictor is None
        else oracle_omega(frame_dict, scene, saliency=sal, rois=None if roi is None else [roi])
    )
    return Perception(omega, oracle, seconds, sal, others)


@dataclass(frozen=True)
class TrialResult:
    """What one trial did (`run_trial`).

    Attributes:
        spec: the trial.
        frame: its frame.
        perception: Ω and the oracle's Ω.
        on_target: Ω's grasp point lies on the intended object.
        ours: our plan (method "prior").
        baseline: the baseline's plan.
        dgb: method -> its executed grasp passed DexGraspBench's test
            (`sim_check.grasp.attempt.dgb_test`; False without a held grasp).
        occluded: `--occlusion`: the part of the target's pixels the others hide (the
            `occluded` column), else None.
    """

    spec: TrialSpec
    frame: Frame
    perception: Perception
    on_target: bool
    ours: PlanResult
    baseline: PlanResult
    dgb: Mapping[str, bool] = field(default_factory=dict)
    occluded: float | None = None

    def rows(self) -> list[Row]:
        """The two `results.csv` rows (prior, baseline) with the `FIELDS` and `EXTRA_FIELDS`."""
        omega, oracle = self.perception.omega, self.perception.oracle
        rows = []
        for res, vis in ((self.ours, self.perception.seconds), (self.baseline, 0.0)):
            best, first = res.best, res.first
            ours = res.method == "prior"
            rows.append(
                {
                    "method": res.method,
                    "object": self.spec.object,
                    "trial": self.spec.trial,
                    "success": int(res.success),
                    "success_strict": int(best.strict) if best else 0,
                    "attempts": res.attempts,
                    "attempts_total": len(res.tried),
                    "feasible": len(res.feasible),
                    "checks": res.checks,
                    "seconds": round(res.seconds + vis, 4),
                    "seconds_per_attempt": round(res.seconds / max(1, len(res.tried)), 4),
                    "vision_seconds": round(vis, 4),
                    "grasp_type": omega.grasp_type if ours else "power",
                    "oracle_grasp_type": oracle.grasp_type if ours else "",
                    "point_x": omega.point[0] if ours else "",
                    "point_y": omega.point[1] if ours else "",
                    "fc_margin": round(best.fc_margin, 5) if best else "",
                    "epsilon": round(best.epsilon, 5) if best else "",
                    "moved_mm": round(1000 * best.moved, 2) if best else "",
                    "turned_deg": round(math.degrees(best.turned), 2) if best else "",
                    "first_strict": int(first.strict) if first else "",
                    "ranked_changed": int(best is not first) if best else "",
                    "cause": trial_cause(res),
                    "causes": format_pairs(Counter(r.cause for r in res.tried)),
                    "roi_on_target": int(self.on_target) if ours else "",
                    "phase_steps": format_pairs(
                        sum((Counter(r.phase_steps) for r in res.tried), Counter())
                    ),
                    "seconds_first": ""
                    if math.isnan(res.seconds_first)
                    else round(res.seconds_first, 4),
                    "success_dgb": int(self.dgb.get(res.method, False)),
                    "executed_type": best.grasp.grasp_type if best else "",
                }
            )
            if self.occluded is not None:
                rows[-1]["occluded"] = round(self.occluded, 3)
        return rows


def visible_bodies(frame: Frame, scene: TrialScene, *, min_pixels: int = 20) -> list[int]:
    """Body ids of the objects (target and clutter) with at least `min_pixels` in the frame."""
    body = np.where(frame.geom >= 0, scene.model.geom_bodyid[np.maximum(frame.geom, 0)], -1)
    ids, counts = np.unique(body, return_counts=True)
    seen = set(ids[counts >= min_pixels].tolist())
    return [int(b) for b in scene.bodies if int(b) in seen]


def point_on_target(frame: Frame, scene: TrialScene, point: tuple[int, int]) -> bool:
    """Whether pixel `point` (x, y), clipped to the frame, shows the intended object."""
    h, w = frame.geom.shape
    px, py = (round(float(v)) for v in point)
    gid = frame.geom[min(max(py, 0), h - 1), min(max(px, 0), w - 1)]
    return bool(np.isin(gid, scene.object_geoms))


def trial_scene(spec: TrialSpec) -> TrialScene:
    """The trial's scene: its object where `placement` puts it, the clutter around it, and with
    `--placement table` the camera pose and light of `table_view`."""
    from gtd.camera import Camera
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import Clutter, Light, TrialScene, trial_camera

    kind = spec.placement
    xy, yaw = placement(spec.seed, spec.object, spec.trial, kind=kind)
    others = tuple(
        (OBJECTS[n], oxy, oyaw)
        for n, oxy, oyaw in clutter(
            spec.seed, spec.object, spec.trial, spec.clutter, spec.pool, kind=kind
        )
    )
    camera = trial_camera(width=spec.width, height=spec.height)
    light = None
    if kind == "table":
        v = table_view(spec.seed, spec.object, spec.trial)
        camera = Camera.orbit(
            v.lookat,
            distance=v.distance,
            azimuth=v.azimuth,
            elevation=v.elevation,
            fovy=camera.fovy,
            width=spec.width,
            height=spec.height,
        )
        light = Light(v.light_pos, v.diffuse, v.ambient)

    def build(others: Clutter) -> TrialScene:
        return TrialScene(
            get_hand(spec.hand),
            OBJECTS[spec.object],
            xy=xy,
            yaw=yaw,
            camera=camera,
            others=others,
            light=light,
            any_target=spec.target == "none",
        )

    if not (spec.occlusion and others):
        return build(others)
    from sim_check.occlusion import occluded_layout

    rng = np.random.default_rng([spec.seed, object_index(spec.object), spec.trial, 6])
    scene, covered = occluded_layout(build, others, rng)
    scene.occluded = covered
    return scene


def run_trial(spec: TrialSpec) -> TrialResult:
    """One trial: frame, Ω, our plan and the baseline on the same scene, then its snapshots.

    With `spec.clutter` K > 1 the K - 1 other objects (`clutter`) stand around the target; the
    saliency ROI picks one of them (`on_target` says whether Ω's point is on the target) and an
    attempt succeeds only if the target alone is lifted and held. With `spec.target` "none"
    neither method is told the target: ours plans on VOCUS2's ROI, the baseline samples every
    visible object (`visible_bodies`), and an attempt succeeds when any one object is lifted
    alone (`sim_check.grasp.scene.TrialScene.set_focus`).
    """
    from sim_check.grasp.attempt import dgb_test
    from sim_check.grasp.baseline import plan_baseline
    from sim_check.grasp.ours import plan
    from sim_check.grasp.scene import TrialRenderer
    from sim_check.grasp.search import confirm_strict
    from sim_check.snapshots import failure_snapshot, snapshot
    from sim_check.vision.support import standing_objects

    network = None if spec.oracle else load_model(str(spec.checkpoint))
    scene = trial_scene(spec)
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        frame = renderer.frame()
        roi = target_box(frame, scene) if spec.target == "given" else None
        seen = frame_omega(
            frame,
            scene,
            network,
            roi=roi,
            with_alternatives=spec.switch_after > 0,
            roi_mask=spec.roi_mask,
        )
        base = [spec.seed, object_index(spec.object), spec.trial]
        ours = plan(
            scene,
            frame,
            seen.omega,
            rng=np.random.default_rng([*base, 1]),
            budget=spec.budget,
            config=spec.attempt,
            alternatives=seen.alternatives,
            switch_after=spec.switch_after,
            fallback=spec.fallback,
            standing=standing_objects(frame.depth),
        )
        theirs = plan_baseline(
            scene,
            rng=np.random.default_rng([*base, 2]),
            budget=spec.budget,
            config=spec.attempt,
            bodies=visible_bodies(frame, scene) if spec.target == "none" else None,
        )
        # after both searches: the tests move the scene, and every attempt starts from a reset
        ours = confirm_strict(scene, ours, config=spec.attempt)
        theirs = confirm_strict(scene, theirs, config=spec.attempt)
        dgb = {r.method: r.best is not None and dgb_test(scene, r.best)[0] for r in (ours, theirs)}
        result = TrialResult(
            spec,
            frame,
            seen,
            point_on_target(frame, scene, seen.omega.point),
            ours,
            theirs,
            dgb,
            scene.occluded,
        )
        if spec.snapshot_dir is not None:
            snapshot(spec, frame, seen.omega, (ours, theirs), renderer)
        if spec.failure_dir is not None:
            for res in (ours, theirs):
                if res.method in spec.failure_methods and not (
                    res.success and res.best is not None and res.best.strict
                ):
                    failure_snapshot(spec, frame, seen.omega, res, renderer)
    finally:
        renderer.close()
    return result


def trial_rows(spec: TrialSpec) -> list[Row]:
    """`run_trial(spec).rows()`: what a worker process sends back."""
    return run_trial(spec).rows()
