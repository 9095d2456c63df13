"""Grasp planning from the visual prior Ω: pre-grasp from depth, then a local search in MuJoCo.

DESIGN.md section 9. The grasp point p of Ω is back-projected with the depth image to the surface
point p', the surface normal n is fitted to the depth around it, and the palm is put at p' + d n,
facing the surface, with the grasp type's pre-shape and fingers. Offsets are measured from each
hand's palm contact point (the site `palm_centre`, the centre of the palm's contact surface); a
pre-shape's `shift` says which spot of the palm (e.g. the Shadow hand's upper palm, where its
fingers close) faces p'. For wraps the palm's y axis (along which a wrapped cylinder lies, see
`sim_check.grasp.hands`) follows the principal axis of the Ω region (its x instead for the
pre-shapes with `along_x`, e.g. the Barrett-like small wrap along the fingers). Pre-shapes with
`top_down` (the Shadow hand's grasps from above) face straight down onto the top of the whole
part instead (`part_mask`, `region_top`); those with `middle` (the Shadow large wrap) move p'
along the part's axis to the part's middle. When the palm would reach into the table (a low
side face), a pre-shape with `slide` first slides up, then the approach is tilted towards
top-down and aimed at the top of the Ω region (`clear_pregrasp`). A local search over
S = {d, alpha, beta, gamma} (palm offset and rotations about the hand's x, y, z, pivoting about
p') tries the pre-grasp's neighbours nearest first, skips poses whose palm would touch the table
(`TableFilter`: a kinematic check, no attempt; the baseline uses the same filter under the same
rule), and simulates at most `max_attempts` grasps; an attempt
approaches, closes each finger until its contact force passes the hand's threshold, squeezes, lifts
by h and checks that the object is still held. A held grasp then gets the strict test (`push_test`,
as DexGraspBench and DexGraspNet): an external force of k times the object's weight along +x, -x,
+y, -y, +z, -z in turn. The search goes on to `n_feasible` held grasps (each attempt counted),
pushing each as it is found and stopping at the first that withstands the push, and ranks them
(`rank_held`): those that withstood the push first, then by the force-closure LP margin and the
Ferrari-Canny epsilon of their contacts (`sim_check.grasp.quality`); the best-ranked one is the
grasp executed.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

import mujoco
import numpy as np

from gtd.camera import Camera
from sim_check.grasp.quality import grasp_quality
from sim_check.grasp.scene import TrialScene


@dataclass(frozen=True)
class Grasp:
    """A palm pose with a grasp type.

    Attributes:
        grasp_type: name from `gtd.taxonomy.GRASP_TYPES` (pre-shape and fingers).
        position: (3,) palm contact point (the hand's site `palm_centre`, the centre of the palm's
            contact surface) in world (m) at the pre-grasp.
        rotation: (3, 3) palm orientation; column 2 is the approach direction (into the object).
        target: (3,) where the guarded approach ends at the latest (the palm contact point on the
            surface); None: at `position`.
    """

    grasp_type: str
    position: np.ndarray
    rotation: np.ndarray
    target: np.ndarray | None = None


@dataclass(frozen=True)
class AttemptConfig:
    """Timing and thresholds of one simulated attempt (seconds of simulated time, metres).

    Attributes:
        approach: start distance behind the pre-grasp along the approach direction.
        approach_s: time to reach the pre-grasp.
        stop_force: total hand-object normal force (N) that ends the approach early.
        close_s: time for a finger to close fully.
        squeeze_s: time of the squeeze after every finger stopped.
        lift: lift height h.
        lift_s: time of the lift.
        hold_s: time held at the top before the check.
        held_fraction: the object must have risen by this fraction of h.
        push_k: strict test: the external force is `push_k` times the object's weight.
        push_s: strict test: seconds per direction (+x, -x, +y, -y, +z, -z in turn).
        push_move: strict test: the object must stay within this distance (m) of where it was held
            (in the palm's frame).
        push_turn: strict test: and turn less than this (radians).
        early_exit: end a lift as soon as its outcome is decided: the object has lost every hand
            contact, or lags the hand by more than the held fraction allows plus `slip_margin`
            (it cannot then rise `held_fraction` x h any more); checked every `check_every`
            steps. Both methods share the attempt, so both would get it. Off by default: on
            report seed 100 it ended lifts of the lying banana that would have held (the
            banana, lifted at one end, lags the hand and loses contact for a moment, then hangs
            in the fingers), so it does not keep outcomes.
        slip_margin: extra lag (m) tolerated before the early exit calls a slip.
        check_every: steps between the early-exit checks.
        other_rise: in clutter, an attempt fails when any other object ends this much (m) above
            its start: only the intended object may be lifted.
    """

    approach: float = 0.08
    approach_s: float = 0.25
    stop_force: float = 4.0
    close_s: float = 0.6
    squeeze_s: float = 0.25
    lift: float = 0.1
    lift_s: float = 0.5
    hold_s: float = 0.3
    held_fraction: float = 0.7
    push_k: float = 2.0
    push_s: float = 1.0
    push_move: float = 0.02
    push_turn: float = math.radians(15)
    early_exit: bool = False
    slip_margin: float = 0.01
    check_every: int = 10
    other_rise: float = 0.02


CAUSES = ("held", "strict", "no_contact", "slipped", "other_lifted")
"""Outcome of an attempt (`AttemptResult.cause`): held and passed the strict test; held but failed
the strict test; the fingers closed without touching the object; touched it but the object did not
come up with the hand (slipped, dropped or still on the table after the lift); in clutter, another
object rose with the hand (`AttemptConfig.other_rise`)."""


@dataclass(frozen=True)
class AttemptResult:
    """Outcome of one attempt.

    Attributes:
        grasp: what was tried.
        success: the object rose with the hand and is held without touching the table (and, in
            clutter, no other object rose with it).
        rise: how far the object rose (m).
        fc_margin: force-closure LP margin of the contacts after the squeeze.
        epsilon: Ferrari-Canny epsilon of those contacts.
        contacts: number of hand-object contacts after the squeeze.
        steps: simulation steps used.
        strict: the held object also withstood the strict test (`push_test`); False when not held
            or not tested.
        moved: strict test: largest displacement (m) of the object in the palm's frame (NaN: not
            tested).
        turned: strict test: largest rotation (radians) of the object in the palm's frame.
        cause: one of `CAUSES`; "strict" also when the strict test was not run (`tested` False).
        tested: the strict test ran on this attempt.
        phase_steps: simulation steps per phase (approach, close, squeeze, lift, hold, push).
        state: the physics state one step before a held lift's end (`mujoco.mj_getState`,
            `mjSTATE_INTEGRATION`: positions, velocities, controls, mocap, warm start); replaying
            that step restores the end exactly,
            so that the strict test can run later on the grasps that need it (`search`).
    """

    grasp: Grasp
    success: bool
    rise: float
    fc_margin: float
    epsilon: float
    contacts: int
    steps: int
    strict: bool = False
    moved: float = math.nan
    turned: float = math.nan
    cause: str = "no_contact"
    tested: bool = False
    phase_steps: dict[str, int] = field(default_factory=dict, compare=False)
    state: np.ndarray | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class PlanResult:
    """Outcome of a search.

    Attributes:
        method: "prior" or "baseline".
        success: a feasible grasp was found.
        attempts: attempts until the first feasible grasp (the budget when none was found).
        seconds: wall time of the search.
        feasible: the feasible attempts ranked best first by (fc_margin, epsilon).
        tried: every attempt in order.
        checks: kinematic pre-filter checks made (`TableFilter`; no attempt, not counted in
            `attempts`).
        rejected: candidates the pre-filter skipped.
        seconds_first: wall time until the first feasible grasp was found (the plan an
            unranked search, `n_feasible` 1, would return); NaN when none was found.
    """

    method: str
    success: bool
    attempts: int
    seconds: float
    feasible: tuple[AttemptResult, ...] = field(default=())
    tried: tuple[AttemptResult, ...] = field(default=())
    checks: int = 0
    rejected: int = 0
    seconds_first: float = math.nan

    @property
    def best(self) -> AttemptResult | None:
        """The best-ranked feasible grasp, if any: the one executed."""
        return self.feasible[0] if self.feasible else None

    @property
    def first(self) -> AttemptResult | None:
        """The first feasible grasp found, if any (what an unranked search would execute)."""
        return next((r for r in self.tried if r.success), None)


# ---------------------------------------------------------------------------------------------
# geometry


def rotation_about(axis: int, angle: float) -> np.ndarray:
    """(3, 3) rotation by `angle` radians about coordinate axis 0 (x), 1 (y) or 2 (z)."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i] = r[j, j] = c
    r[i, j], r[j, i] = -s, s
    return r


def palm_frame(approach: np.ndarray, axis: np.ndarray | None = None) -> np.ndarray:
    """Palm rotation (3, 3) with z along `approach` and y as close to `axis` as possible.

    Args:
        approach: (3,) direction into the object.
        axis: (3,) preferred palm y up to sign (e.g. the axis of a cylinder to wrap); None or
            parallel to `approach`: world z, or world x if that is parallel too. The sign is
            chosen so that y points down (or is horizontal).
    """
    z = np.asarray(approach, dtype=np.float64)
    z = z / np.linalg.norm(z)
    for cand in (axis, (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)):
        if cand is None:
            continue
        y = np.asarray(cand, dtype=np.float64)
        y = y - z * (y @ z)
        if np.linalg.norm(y) > 1e-3:
            break
    y = y / np.linalg.norm(y)
    if y[2] > 1e-6:  # y points down where it can: the Shadow thumb (at -y) then stays off the table
        y = -y
    return np.stack([np.cross(y, z), y, z], axis=1)


def grasp_at(
    grasp_type: str,
    point: np.ndarray,
    rotation: np.ndarray,
    offset: float,
    shift: float = 0.0,
    side: float = 0.0,
    *,
    guarded: bool = False,
) -> Grasp:
    """The grasp whose palm faces `point` along rotation's z at distance `offset`.

    Args:
        grasp_type: the grasp type.
        point: (3,) surface point.
        rotation: (3, 3) palm orientation (column 2: approach direction).
        offset: distance d of the palm contact point from the surface along the approach.
        shift: where on the palm the point lands: `shift` metres along the palm's x (towards the
            fingers) from the palm contact point (a pre-shape's `shift`; 0 for the baseline).
        side: and `side` metres along the palm's y (a pre-shape's `side`; 0 for the baseline).
        guarded: the approach goes on past the pre-grasp towards the surface point until the
            first touch (the baseline's stand-off pre-grasp); False: it ends at the pre-grasp.
    """
    point = np.asarray(point, dtype=np.float64)
    rotation = np.asarray(rotation, dtype=np.float64)
    on_surface = point - shift * rotation[:, 0] - side * rotation[:, 1]
    return Grasp(
        grasp_type,
        on_surface - offset * rotation[:, 2],
        rotation,
        on_surface if guarded else None,
    )


def surface_normal(
    depth: np.ndarray, xy: tuple[float, float], camera: Camera, *, radius: int = 6
) -> tuple[np.ndarray, np.ndarray]:
    """Surface point and normal at a pixel from depth.

    Fits a plane (PCA) to the back-projected pixels within `radius` of `xy`, keeping those within
    1.5 cm of the centre point so that a neighbouring surface does not tilt the fit.

    Args:
        depth: (H, W) float32 metres, 0 unknown.
        xy: pixel (x = column, y = row).
        camera: camera of `depth`.
        radius: half-size of the window in pixels.

    Returns:
        point (3,) and unit normal (3,) in world, the normal facing the camera.

    Raises:
        ValueError: if there is no valid depth near the pixel.
    """
    h, w = depth.shape
    x0, y0 = round(float(xy[0])), round(float(xy[1]))
    ys, xs = np.mgrid[
        max(0, y0 - radius) : min(h, y0 + radius + 1), max(0, x0 - radius) : min(w, x0 + radius + 1)
    ]
    pts = camera.backproject(depth, np.stack([xs.ravel(), ys.ravel()], axis=1))
    valid = np.isfinite(pts).all(axis=1)
    if not valid.any():
        raise ValueError(f"no valid depth within {radius} px of pixel {xy}")
    pts = pts[valid]
    d2 = ((xs.ravel()[valid] - x0) ** 2 + (ys.ravel()[valid] - y0) ** 2).astype(np.float64)
    centre = pts[np.argmin(d2)]
    pts = pts[np.linalg.norm(pts - centre, axis=1) < 0.015]
    if len(pts) < 3:
        raise ValueError(f"too few depth points near pixel {xy} for a normal")
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0), full_matrices=False)
    normal = vt[2]
    cam_pos, _ = camera.pose()
    if normal @ (cam_pos - centre) < 0:
        normal = -normal
    return centre, normal / np.linalg.norm(normal)


def _region_points(depth: np.ndarray, region: np.ndarray, camera: Camera) -> np.ndarray | None:
    """(N, 3) world points of up to about 3000 of `region`'s pixels with known depth; None when
    fewer than 10 pixels or points."""
    ys, xs = np.nonzero(region)
    if len(xs) < 10:
        return None
    step = max(1, len(xs) // 3000)
    pts = camera.backproject(depth, np.stack([xs[::step], ys[::step]], axis=1))
    pts = pts[np.isfinite(pts).all(axis=1)]
    return pts if len(pts) >= 10 else None


def region_axis(depth: np.ndarray, region: np.ndarray, camera: Camera) -> np.ndarray | None:
    """Principal axis (3,) in world of the back-projected pixels of a region, or None if empty.

    Args:
        depth: (H, W) float32 metres.
        region: (H, W) bool, e.g. the Ω grasp-type region inside the ROI.
        camera: camera of `depth`.
    """
    pts = _region_points(depth, region, camera)
    if pts is None:
        return None
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0), full_matrices=False)
    return vt[0]


def pregrasp(
    depth: np.ndarray,
    point_xy: tuple[float, float],
    grasp_type: str,
    camera: Camera,
    *,
    offset: float,
    shift: float = 0.0,
    side: float = 0.0,
    along_x: bool = False,
    top_down: bool = False,
    middle: bool = False,
    region: np.ndarray | None = None,
    part: np.ndarray | None = None,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp of Ω: palm at p' + d n facing the surface.

    Args:
        depth: (H, W) float32 metres.
        point_xy: Ω's grasp point p as (x, y) pixels.
        grasp_type: Ω's s*.
        camera: camera of `depth`.
        offset: palm distance d along the normal (the hand's pre-shape offset).
        shift: the pre-shape's closing spot on the palm (`sim_check.grasp.hands.PreShape.shift`)
        side: and its offset along the palm's y (`PreShape.side`).
        along_x: the palm's x, not its y, follows the region's principal axis
            (`PreShape.along_x`).
        top_down: the palm faces straight down onto the top of `part` (`region_top`) instead
            of along the normal at p' (`PreShape.top_down`; needs `part` or `region`). Near a
            rim, the depth normal at p' mixes the lid's and the side's.
        middle: the surface point moves along the part's axis (the palm's y) to the middle of
            `part` (`PreShape.middle`).
        region: (H, W) bool, pixels of the s* region (sets the palm's axes); optional.
        part: (H, W) bool, the whole part the region lies on (`part_mask`: the ROI may cut
            the region to a strip of it); default `region`.

    Returns:
        (grasp, the surface point it faces (3,): p', or the part's top).
    """
    point, normal = surface_normal(depth, point_xy, camera)
    part = region if part is None else part
    top = region_top(depth, part, camera) if top_down and part is not None else None
    if top is not None:
        point, normal = top, np.array([0.0, 0.0, 1.0])
    axis = region_axis(depth, region, camera) if region is not None else None
    if axis is not None and along_x:
        axis = np.cross(normal, axis)  # the palm's y across the part: its x along it
    rot = palm_frame(-normal, axis)
    if middle and axis is not None and part is not None and top is None:
        point = point + _middle_move(_region_points(depth, part, camera), point, rot[:, 1])
    return grasp_at(grasp_type, point, rot, offset, shift, side), point


def _middle_move(points: np.ndarray | None, point: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The move (3,) of `point` along the unit `axis` to the middle of the extent along it of
    the part whose points are `points` (no move without points)."""
    if points is None:
        return np.zeros(3)
    t = (points - point) @ axis
    return 0.5 * float(t.min() + t.max()) * axis


def part_mask(mask: np.ndarray, region: np.ndarray) -> np.ndarray:
    """The connected components (8-neighbourhood) of `mask` that `region` overlaps: the whole
    part that a ROI-clipped grasp-type region belongs to.

    Args:
        mask: (H, W) bool, a grasp type's mask over the whole frame.
        region: (H, W) bool, e.g. that mask inside the ROI.
    """
    from scipy import ndimage

    labels, _ = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
    keep = np.unique(labels[region & mask])
    return np.isin(labels, keep[keep > 0])


def _palm_offsets(grasp: Grasp, pivot: np.ndarray) -> tuple[float, float, float]:
    """Where `pivot` lies in the grasp's palm frame: (offset along z, shift along x, side along
    y), the arguments that `grasp_at` rebuilds the grasp from about that pivot."""
    rel = np.asarray(pivot, dtype=np.float64) - grasp.position
    return (
        float(rel @ grasp.rotation[:, 2]),
        float(rel @ grasp.rotation[:, 0]),
        float(rel @ grasp.rotation[:, 1]),
    )


def perturb(
    grasp: Grasp, pivot: np.ndarray, *, d: float, alpha: float, beta: float, gamma: float
) -> Grasp:
    """Move a grasp by S = (d, alpha, beta, gamma): rotate the palm about its own x, y, z axes
    (radians) pivoting at `pivot` (the surface point), then shift it by d back along the approach."""
    rot = (
        grasp.rotation
        @ rotation_about(2, gamma)
        @ rotation_about(1, beta)
        @ rotation_about(0, alpha)
    )
    offset, shift, side = _palm_offsets(grasp, pivot)
    return grasp_at(
        grasp.grasp_type, pivot, rot, offset + d, shift, side, guarded=grasp.target is not None
    )


# ---------------------------------------------------------------------------------------------
# simulation


def _set_finger_ctrl(
    scene: TrialScene,
    closing: list[int],
    s: np.ndarray,
    open_ctrl: np.ndarray,
    *,
    beyond: float = 0.0,
) -> None:
    """Closing fingers at fraction `s` of the way from the open pose to closed, and `beyond`
    further on in each actuator's own unit (radians for joints), towards closed (MuJoCo clips
    the target at the actuator's ctrlrange)."""
    for k, fi in enumerate(closing):
        finger = scene.hand.fingers[fi]
        ids = scene.finger_actuators[fi]
        span = np.asarray(finger.closed) - open_ctrl[ids]
        scene.data.ctrl[ids] = open_ctrl[ids] + s[k] * span + beyond * np.sign(span)


def _set_joints_to_ctrl(scene: TrialScene) -> None:
    """Start the fingers at their pre-shape (position actuators on joints: qpos = ctrl)."""
    m, d = scene.model, scene.data
    for a in range(m.nu):
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            j = m.actuator_trnid[a, 0]
            lo, hi = m.jnt_range[j]
            d.qpos[m.jnt_qposadr[j]] = np.clip(d.ctrl[a], lo, hi) if m.jnt_limited[j] else d.ctrl[a]


def _merged_contacts(c: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """One contact per finger link region: average points and normals of close contacts (keeps
    the wrench hull small; MuJoCo reports several contacts per box face)."""
    pts, nrm = c["points"], c["normals"]
    if len(pts) == 0:
        return pts, nrm
    keep_p, keep_n = [], []
    used = np.zeros(len(pts), dtype=bool)
    for i in range(len(pts)):
        if used[i]:
            continue
        near = (
            (~used)
            & (np.linalg.norm(pts - pts[i], axis=1) < 0.008)
            & (c["finger"] == c["finger"][i])
        )
        used |= near
        keep_p.append(pts[near].mean(axis=0))
        n = nrm[near].sum(axis=0)
        keep_n.append(n / max(np.linalg.norm(n), 1e-12))
    return np.array(keep_p), np.array(keep_n)


def execute(
    scene: TrialScene,
    grasp: Grasp,
    *,
    config: AttemptConfig | None = None,
    on_phase: Callable[[str], None] | None = None,
    strict: bool = True,
) -> AttemptResult:
    """Run one attempt: approach, close until contact, squeeze, lift, check, and if held the
    strict test (`push_test`).

    The approach runs from `config.approach` behind the pre-grasp to it and stops early on a firm
    touch (`stop_force`); a grasp with a `target` (the baseline's stand-off pre-grasp) goes on
    towards the target, guarded: it ends at the first touch.

    Args:
        scene: the scene; it is reset first, so attempts are independent.
        grasp: palm pose and grasp type.
        config: timing and thresholds.
        on_phase: called with "approached", "squeezed", "lifted" (also when the early exit ends
            the lift) and "pushed" (after the strict test) at the end of each phase (e.g. to
            render snapshots from `scene`).
        strict: run the strict test on a held grasp.

    Returns:
        The attempt's outcome and the quality of its contacts after the squeeze.
    """
    cfg = config or AttemptConfig()
    m, d = scene.model, scene.data
    dt = m.opt.timestep
    hand = scene.hand
    scene.reset()
    scene.set_ctrl_open(grasp.grasp_type)
    pre = hand.preshape(grasp.grasp_type)
    closing = [i for i, f in enumerate(hand.fingers) if f.name in pre.fingers]
    open_ctrl = d.ctrl.copy()
    approach_dir = grasp.rotation[:, 2]
    start = grasp.position - cfg.approach * approach_dir
    travel = cfg.approach
    if grasp.target is not None:  # guarded move on towards the surface point, to the first touch
        travel += max(0.0, float((grasp.target - grasp.position) @ approach_dir))
    _set_joints_to_ctrl(scene)
    scene.place_hand(start, grasp.rotation)
    phases = dict.fromkeys(("approach", "close", "squeeze", "lift", "hold", "push"), 0)
    phase = "approach"

    def step(n: int = 1) -> None:
        for _ in range(n):
            mujoco.mj_step(m, d)
        phases[phase] += n

    # approach along the approach direction; stop early on a firm touch
    n_app = max(1, int(cfg.approach_s / dt * travel / cfg.approach))
    for i in range(1, n_app + 1):
        pos = start + (i / n_app) * travel * approach_dir
        scene.move_mocap(pos, grasp.rotation)
        step()
        if (i / n_app) * travel <= cfg.approach:
            if i % 5 == 0 and scene.contacts()["forces"].sum() > cfg.stop_force:
                break
        elif len(scene.contacts()["forces"]):
            # past the pre-grasp the move is guarded: it ends at the first touch, held there
            scene.move_mocap(*scene.palm_pose())
            break
    if on_phase:
        on_phase("approached")
    # close: every closing finger advances until its own contact force passes the threshold
    phase = "close"
    s = np.zeros(len(closing))
    moving = np.ones(len(closing), dtype=bool)
    rate = dt / cfg.close_s
    while moving.any():
        s = np.where(moving, np.minimum(s + rate, 1.0), s)
        _set_finger_ctrl(scene, closing, s, open_ctrl)
        step()
        force = scene.finger_forces()
        moving &= (s < 1.0) & (force[closing] < hand.force_threshold)
    # squeeze: a little more closure than where contact was made
    phase = "squeeze"
    if pre.squeeze is None:
        _set_finger_ctrl(scene, closing, s + hand.squeeze, open_ctrl)
    else:
        _set_finger_ctrl(scene, closing, s, open_ctrl, beyond=pre.squeeze)
    step(int(cfg.squeeze_s / dt))
    if on_phase:
        on_phase("squeezed")
    contacts = scene.contacts()
    pts, nrm = _merged_contacts(contacts)
    fc, eps = (0.0, 0.0)
    if len(pts) >= 2:
        fc, eps = grasp_quality(
            pts,
            nrm,
            friction=float(m.geom_friction[scene.object_geoms[0], 0]),
            centre=d.xipos[scene.object_body],
            torsion=0.005,
        )
    # lift straight up by h from where the base is held, then hold
    z0 = scene.object_pos()[2]
    lifted = len(contacts["forces"]) > 0
    need = cfg.held_fraction * cfg.lift
    decided = False  # the early exit found the lift lost

    def lost(raised: float) -> bool:
        """The lift can no longer succeed: no hand contact, or the object lags the hand by more
        than a held lift allows (the hand has risen `raised` so far)."""
        if not cfg.early_exit:
            return False
        if len(scene.contacts()["forces"]) == 0:
            return True
        lag = raised - float(scene.object_pos()[2] - z0)
        return lag > cfg.lift - need + cfg.slip_margin

    state_size = mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_INTEGRATION)
    before_last = np.empty(state_size)

    def keep_state() -> None:
        # the state before the last step: `strict_test` replays that step, so the push test
        # starts from exactly the data (positions and the derived poses) the hold ended with
        mujoco.mj_getState(m, d, before_last, mujoco.mjtState.mjSTATE_INTEGRATION)

    if lifted:
        phase = "lift"
        hold_pos = d.mocap_pos[scene.mocap].copy()
        n_lift = max(1, int(cfg.lift_s / dt))
        n_hold = int(cfg.hold_s / dt)
        for i in range(1, n_lift + 1):
            d.mocap_pos[scene.mocap] = hold_pos + np.array([0.0, 0.0, cfg.lift * i / n_lift])
            if i == n_lift and n_hold == 0:
                keep_state()
            step()
            if i % cfg.check_every == 0 and lost(cfg.lift * i / n_lift):
                decided = True
                break
        if not decided:
            phase = "hold"
            for i in range(1, n_hold + 1):
                if i == n_hold:
                    keep_state()
                step()
                if i % cfg.check_every == 0 and lost(cfg.lift):
                    decided = True
                    break
        if on_phase:
            on_phase("lifted")
    rise = float(scene.object_pos()[2] - z0)
    final = scene.contacts()
    held = bool(
        lifted
        and not decided
        and rise > need
        and len(final["forces"]) > 0
        and final["table"] == 0.0
    )
    # in clutter the intended object must come up alone
    other = lifted and scene.others_rise() > cfg.other_rise
    success = held and not other
    cause = (
        "other_lifted"
        if other
        else "strict"
        if success
        else ("slipped" if lifted else "no_contact")
    )
    state = None
    if success:
        state = before_last
    res = AttemptResult(
        grasp,
        success,
        rise,
        fc,
        eps,
        len(pts),
        sum(phases.values()),
        cause=cause,
        phase_steps=phases,
        state=state,
    )
    if not (success and strict):
        return res
    res = strict_test(scene, res, config=cfg)
    if on_phase:
        on_phase("pushed")
    return res


def strict_test(
    scene: TrialScene, result: AttemptResult, *, config: AttemptConfig | None = None
) -> AttemptResult:
    """The attempt with the strict test (`push_test`) run from its held state.

    Restores the physics state `execute` kept right after the held lift, so the test can run
    after the search, on every held grasp of it (`search`).

    Args:
        scene: the scene the attempt ran in.
        result: a held attempt (`success` True, `state` kept).
        config: thresholds and timing.

    Returns:
        A copy with `strict`, `moved`, `turned`, `cause`, `tested` and the push steps filled in.
    """
    if not result.success or result.state is None:
        return result
    if result.tested:
        return result
    m, d = scene.model, scene.data
    mujoco.mj_setState(m, d, result.state, mujoco.mjtState.mjSTATE_INTEGRATION)
    mujoco.mj_step(m, d)  # the hold's last step again: the data is where the hold ended
    held, moved, turned, n = push_test(scene, config=config)
    return dataclasses.replace(
        result,
        strict=held,
        moved=moved,
        turned=turned,
        cause="held" if held else "strict",
        tested=True,
        steps=result.steps + n,
        phase_steps={**result.phase_steps, "push": n},
    )


PUSH_DIRECTIONS = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))
"""The strict test's force directions (world), in the order applied."""


def push_test(
    scene: TrialScene, *, config: AttemptConfig | None = None
) -> tuple[bool, float, float, int]:
    """The strict success test of DexGraspBench / DexGraspNet, on a lifted, held object.

    With the hand held where it is, an external force of `push_k` times the object's weight
    (gravity stays on) pushes the object's centre of mass along +x, -x, +y, -y, +z, -z in turn,
    `push_s` seconds each, one direction after the other without re-grasping. The grasp holds if,
    throughout, the object stays within `push_move` of its pose in the palm's frame at the start
    and turns less than `push_turn`. Stops at the first violation.

    Args:
        scene: the scene right after a held lift (`execute`).
        config: thresholds and timing.

    Returns:
        (held, largest displacement (m), largest rotation (radians), simulation steps used).
    """
    cfg = config or AttemptConfig()
    m, d = scene.model, scene.data
    body = scene.object_body
    weight = float(m.body_subtreemass[body]) * float(np.linalg.norm(m.opt.gravity))

    def relative() -> tuple[np.ndarray, np.ndarray]:
        p, r = scene.palm_pose()
        return r.T @ (d.xpos[body] - p), r.T @ d.xmat[body].reshape(3, 3)

    pos0, rot0 = relative()
    n = max(1, int(cfg.push_s / m.opt.timestep))
    moved = turned = 0.0
    steps = 0
    held = True
    try:
        for direction in PUSH_DIRECTIONS:
            d.xfrc_applied[body, :3] = cfg.push_k * weight * np.asarray(direction, dtype=np.float64)
            for i in range(n):
                mujoco.mj_step(m, d)
                steps += 1
                if i % 10 and i != n - 1:
                    continue
                pos, rot = relative()
                moved = max(moved, float(np.linalg.norm(pos - pos0)))
                cos = (np.trace(rot0.T @ rot) - 1) / 2
                turned = max(turned, math.acos(float(np.clip(cos, -1.0, 1.0))))
                if moved >= cfg.push_move or turned >= cfg.push_turn:
                    held = False
                    break
            if not held:
                break
    finally:
        d.xfrc_applied[body] = 0.0
    return held, moved, turned, steps


def rank_held(feasible: list[AttemptResult]) -> tuple[AttemptResult, ...]:
    """Held grasps best first: those that passed the strict test (when it ran), then by the
    force-closure margin and the Ferrari-Canny epsilon of their contacts."""
    return tuple(sorted(feasible, key=lambda r: (r.strict, r.fc_margin, r.epsilon), reverse=True))


def search(
    scene: TrialScene,
    candidates: Iterable[Grasp],
    *,
    method: str,
    max_attempts: int = 40,
    n_feasible: int = 1,
    config: AttemptConfig | None = None,
    started: float | None = None,
    prefilter: TableFilter | None = None,
    max_rejected: int = 2000,
    strict: bool = True,
) -> PlanResult:
    """Try grasps from an iterator until `n_feasible` are feasible or the budget is spent.

    Every candidate the pre-filter passes is an attempt and counts against the budget; those it
    rejects are skipped without an attempt (the same rule for every method).

    Args:
        scene: the trial scene.
        candidates: iterator of `Grasp`s.
        method: label of the result ("prior" or "baseline").
        max_attempts: attempt budget.
        n_feasible: go on until this many feasible grasps (1: stop at the first, as the paper
            counts), or with `strict` until one passes the strict test; every attempt after the
            first feasible one counts too (`len(tried)`).
        config: attempt settings.
        started: `time.perf_counter()` when planning began (default: now), for `seconds`.
        prefilter: the kinematic check (`TableFilter`); None: every candidate is attempted.
        max_rejected: stop after this many rejected candidates in a row (an endless generator
            whose every pose is rejected).
        strict: run the strict test on every held grasp as it is found, from its kept held
            state, stop at the first that passes, and rank those that passed first
            (`rank_held`).

    Returns:
        The plan result; `attempts` counts attempts up to the first feasible grasp.
    """
    t0 = time.perf_counter() if started is None else started
    tried: list[AttemptResult] = []
    feasible: list[AttemptResult] = []
    first = None
    seconds_first = math.nan
    streak = 0
    for grasp in candidates:
        if len(tried) >= max_attempts or streak >= max_rejected:
            break
        if prefilter is not None and not prefilter(grasp):
            streak += 1
            continue
        streak = 0
        res = execute(scene, grasp, config=config, strict=False)
        if res.success:
            if first is None:
                first = len(tried) + 1
                seconds_first = time.perf_counter() - t0
            if strict:
                # every held grasp gets the strict test from its kept held state, so that the
                # grasp executed is one that withstands it when any does; the first that does
                # ends the search, as the ranking would put it before every grasp that fails
                res = strict_test(scene, res, config=config)
            feasible.append(res)
        tried.append(res)
        if len(feasible) >= n_feasible or (feasible and feasible[-1].strict):
            break
    ranked = rank_held(feasible)
    return PlanResult(
        method,
        bool(feasible),
        first if first is not None else max_attempts,
        time.perf_counter() - t0,
        ranked,
        tuple(tried),
        prefilter.checks if prefilter is not None else 0,
        prefilter.rejected if prefilter is not None else 0,
        seconds_first,
    )


def table_clearance(scene: TrialScene, grasp: Grasp, *, distmax: float = 0.05) -> float:
    """Smallest distance (m) between the hand's palm and the table at the grasp's pre-grasp pose.

    A kinematic check (the hand is put there in its open pre-shape and `mj_forward` runs; no time
    is simulated, so it is no attempt). The scene is reset afterwards. Only the palm's geoms
    count: fingers move while closing (and the Barrett-like fingers point along the approach),
    the palm is what a side approach to a low part drives into the table.

    Args:
        scene: the scene.
        grasp: the grasp.
        distmax: distances beyond this are reported as `distmax`.

    Returns:
        The distance; negative when the hand would be inside the table.
    """
    m, d = scene.model, scene.data
    scene.reset()
    scene.set_ctrl_open(grasp.grasp_type)
    _set_joints_to_ctrl(scene)
    scene.place_hand(grasp.position, grasp.rotation)
    gap = distmax
    for g in np.flatnonzero(scene.geom_finger == -2):
        gap = min(gap, mujoco.mj_geomDistance(m, d, int(g), scene.table_geom, distmax, None))
    scene.reset()
    return float(gap)


class TableFilter:
    """The kinematic pre-filter both methods share: a candidate whose palm, at its pre-grasp in
    the open pre-shape, comes closer than `clearance` to the table is skipped, without an attempt.

    It counts every check (`checks`, also those `clear_pregrasp` makes while choosing our tilt)
    and every rejection (`rejected`), which results.csv reports per method.
    """

    def __init__(self, scene: TrialScene, *, clearance: float = 0.005) -> None:
        self.scene = scene
        self.clearance = clearance
        self.checks = 0
        self.rejected = 0

    def gap(self, grasp: Grasp) -> float:
        """The palm-table distance of a grasp (`table_clearance`), counted as a check."""
        self.checks += 1
        return table_clearance(self.scene, grasp)

    def __call__(self, grasp: Grasp) -> bool:
        """True if the grasp clears the table (an attempt may run)."""
        ok = self.gap(grasp) >= self.clearance
        self.rejected += not ok
        return ok


def tilted_towards_table(grasp: Grasp, pivot: np.ndarray, angle: float) -> Grasp:
    """The grasp with its approach direction turned by `angle` (radians) towards straight down,
    pivoting about `pivot`; the palm's y axis keeps as close to its old direction as it can.

    Used when the hand at the surface normal would reach into the table (a low side face):
    approaching more from above keeps it clear."""
    z = grasp.rotation[:, 2]
    down = np.array([0.0, 0.0, -1.0])
    axis = np.cross(z, down)
    if np.linalg.norm(axis) < 1e-9 or angle == 0.0:
        return grasp
    axis /= np.linalg.norm(axis)
    # Rodrigues rotation of the whole palm frame about `axis` (world)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    turn_max = math.acos(float(np.clip(z @ down, -1.0, 1.0)))
    a = min(angle, turn_max)
    r = np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * (k @ k)
    rot = r @ grasp.rotation
    return grasp_at(
        grasp.grasp_type, pivot, rot, *_palm_offsets(grasp, pivot), guarded=grasp.target is not None
    )


def clear_pregrasp(
    scene: TrialScene,
    grasp: Grasp,
    pivot: np.ndarray,
    *,
    top: np.ndarray | None = None,
    clearance: float = 0.005,
    step: float = math.radians(15),
    gap: Callable[[Grasp], float] | None = None,
    slide: float = 0.0,
    slide_step: float = 0.005,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp tilted (in `step`s, up to straight down) until the hand clears the table.

    With `slide` > 0 (`PreShape.slide`, a wrap along an upright part) the pre-grasp first moves
    straight up in `slide_step`s, up to `slide`, keeping its approach: raised a little along
    the part, the part still lies in the hand. The approach along the surface normal is kept
    when it is clear; otherwise the first tilt towards a top-down approach whose pre-grasp
    keeps `clearance` from the table, trying the palm
    turned by 180 degrees about its normal as well (the thumb side then faces up). A tilted
    approach aims at `top` (the top of the grasp region, `region_top`) when given: coming more
    from above, the hand closes across the part rather than on its low side edge. When no tilt
    is clear, the clearest one. `gap` measures a candidate's clearance (default `table_clearance`;
    `TableFilter.gap` counts the checks).

    Returns:
        (pre-grasp, the surface point it pivots about).
    """
    best, best_gap = (grasp, pivot), -math.inf
    measure = gap if gap is not None else (lambda g: table_clearance(scene, g))
    for i in range(round(slide / slide_step) + 1 if slide > 0 else 0):
        up = np.array([0.0, 0.0, i * slide_step])
        target = None if grasp.target is None else grasp.target + up
        slid = Grasp(grasp.grasp_type, grasp.position + up, grasp.rotation, target)
        if measure(slid) >= clearance:
            return slid, pivot + up
    for k in range(int(math.pi / 2 / step) + 1):
        tilted = tilted_towards_table(grasp, pivot, k * step)
        aim = pivot
        if k > 0 and top is not None:
            tilted = grasp_at(
                grasp.grasp_type,
                top,
                tilted.rotation,
                *_palm_offsets(grasp, pivot),
                guarded=grasp.target is not None,
            )
            aim = np.asarray(top, dtype=np.float64)
        for flip in (0.0, math.pi):
            cand = perturb(tilted, aim, d=0.0, alpha=0.0, beta=0.0, gamma=flip)
            g = measure(cand)
            if g >= clearance:
                return cand, aim
            if g > best_gap:
                best, best_gap = (cand, aim), g
    return best


def region_top(
    depth: np.ndarray, region: np.ndarray, camera: Camera, *, band: float = 0.01
) -> np.ndarray | None:
    """Centre (3,) in world of the highest part of a region: the mean of its back-projected points
    within `band` metres of its highest point (e.g. the visible lid of a can); None if empty."""
    pts = _region_points(depth, region, camera)
    if pts is None:
        return None
    return pts[pts[:, 2] >= pts[:, 2].max() - band].mean(axis=0)


SEARCH_STEPS = (0.01, math.radians(15), math.radians(15), math.radians(45))
"""Unit steps of the local search over S = (d, alpha, beta, gamma): metres, then radians."""


def local_search_candidates(
    base: Grasp,
    pivot: np.ndarray,
    *,
    rng: np.random.Generator,
    steps: tuple[float, float, float, float] = SEARCH_STEPS,
    levels: tuple[int, int, int, int] = (2, 2, 2, 2),
    accept: Callable[[Grasp], bool] | None = None,
) -> Iterator[Grasp]:
    """The pre-grasp, then its neighbours on a grid over S = (d, alpha, beta, gamma), nearest first.

    The grid has `levels[i]` steps of `steps[i]` either side of the pre-grasp in each coordinate
    (gamma also 180 degrees: the palm turned about its normal); candidates come in order of their
    L1 distance from the pre-grasp counted in steps, ties in random order (`rng`), so the search
    tries small corrections before large ones and never repeats a pose.

    Args:
        base: the pre-grasp.
        pivot: (3,) surface point p' the palm rotates about.
        rng: random generator (ties).
        steps: unit step of d (m), alpha, beta, gamma (radians).
        levels: steps either side per coordinate.
        accept: optional filter (e.g. the hand clears the table); rejected poses are skipped
            without an attempt.

    Yields:
        `Grasp`s, the pre-grasp first.
    """
    axes = [np.arange(-n, n + 1) for n in levels]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4).astype(np.float64)
    values = grid * np.asarray(steps)
    cost = np.abs(grid).sum(axis=1)
    # the palm turned by 180 degrees about its normal (thumb side swapped), as far as gamma = 0
    flip = values.copy()
    flip[:, 3] += math.pi
    values = np.concatenate([values, flip])
    cost = np.concatenate([cost, cost + levels[3]])
    order = np.lexsort((rng.random(len(cost)), cost))
    # gamma +-180 degrees is reached from both sides: each pose once, at its lower cost
    key = np.round(values, 9)
    key[:, 3] = np.round(np.mod(values[:, 3], 2 * math.pi), 6) % round(2 * math.pi, 6)
    _, first = np.unique(key[order], axis=0, return_index=True)
    order = order[np.sort(first)]
    for d, alpha, beta, gamma in values[order]:
        cand = perturb(
            base, pivot, d=float(d), alpha=float(alpha), beta=float(beta), gamma=float(gamma)
        )
        if accept is None or accept(cand):
            yield cand


def prior_pregrasp(
    scene: TrialScene,
    depth: np.ndarray,
    point_xy: tuple[float, float],
    grasp_type: str,
    *,
    region: np.ndarray | None = None,
    part: np.ndarray | None = None,
    clearance: float = 0.005,
    gap: Callable[[Grasp], float] | None = None,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp our local search starts from: `pregrasp` with the hand's pre-shape for
    `grasp_type`, cleared of the table (`clear_pregrasp`: the pre-grasp slides up by at most
    the pre-shape's `slide`, then the approach tilts towards the top of `region`).

    Args: as `plan_from_prior`; `gap` measures a candidate's table clearance (`TableFilter.gap`
    counts the checks).

    Returns:
        (pre-grasp, the surface point the search pivots about).
    """
    pre = scene.hand.preshape(grasp_type)
    base, pivot = pregrasp(
        depth,
        point_xy,
        grasp_type,
        scene.camera,
        offset=pre.offset,
        shift=pre.shift,
        side=pre.side,
        along_x=pre.along_x,
        top_down=pre.top_down,
        middle=pre.middle,
        region=region,
        part=part,
    )
    top = region_top(depth, region, scene.camera) if region is not None else None
    return clear_pregrasp(
        scene, base, pivot, top=top, clearance=clearance, gap=gap, slide=pre.slide
    )


def plan_from_prior(
    scene: TrialScene,
    depth: np.ndarray,
    point_xy: tuple[float, float],
    grasp_type: str,
    *,
    region: np.ndarray | None = None,
    part: np.ndarray | None = None,
    rng: np.random.Generator,
    max_attempts: int = 40,
    n_feasible: int = 1,
    config: AttemptConfig | None = None,
    clearance: float = 0.005,
) -> PlanResult:
    """Ours: the pre-grasp of Ω, then the local search over (d, alpha, beta, gamma).

    The pre-grasp faces the surface along its normal unless the hand would then reach into the
    table; it is then tilted towards a top-down approach (`clear_pregrasp`). The local search
    tries the neighbours of the pre-grasp nearest first and skips poses whose hand would touch
    the table (`TableFilter`, the baseline's filter too: a kinematic check, not an attempt; the
    tilt's checks are counted in `checks` as well).

    Args:
        scene: the trial scene (its camera took `depth`).
        depth: (H, W) float32 metres.
        point_xy: Ω's grasp point p (x, y) in pixels.
        grasp_type: Ω's s*.
        region: (H, W) bool Ω region of s* (palm axis for wraps), optional.
        part: (H, W) bool, the whole part the region lies on (`part_mask`; the top of a
            `top_down` pre-shape), optional.
        rng: random generator of the local search (order of equally near neighbours).
        max_attempts: attempt budget (40 in the paper).
        n_feasible: feasible grasps to collect before stopping (ranked in the result).
        config: attempt settings.
        clearance: hand-table distance (m) a candidate must keep at its pre-grasp.
    """
    t0 = time.perf_counter()
    prefilter = TableFilter(scene, clearance=clearance)
    base, pivot = prior_pregrasp(
        scene,
        depth,
        point_xy,
        grasp_type,
        region=region,
        part=part,
        clearance=clearance,
        gap=prefilter.gap,
    )
    return search(
        scene,
        local_search_candidates(base, pivot, rng=rng),
        method="prior",
        max_attempts=max_attempts,
        n_feasible=n_feasible,
        config=config,
        started=t0,
        prefilter=prefilter,
    )
