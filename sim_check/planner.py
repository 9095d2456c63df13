"""Grasp planning from the visual prior Ω: pre-grasp from depth, then a local search in MuJoCo.

DESIGN.md section 9. The grasp point p of Ω is back-projected with the depth image to the surface
point p', the surface normal n is fitted to the depth around it, and the palm is put at p' + d n,
facing the surface, with the grasp type's pre-shape and fingers. For wraps the palm's y axis (along
which a wrapped cylinder lies, see `sim_check.hands`) follows the principal axis of the Ω region.
A local search over S = {d, alpha, beta, gamma} (palm offset and rotations about the hand's x, y, z,
pivoting about p') tries at most `max_attempts` grasps in simulation; an attempt approaches, closes
each finger until its contact force passes the hand's threshold, squeezes, lifts by h and checks
that the object is still held. Feasible grasps are ranked by the force-closure LP margin and the
Ferrari-Canny epsilon of their contacts (`sim_check.quality`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

import mujoco
import numpy as np

from sim_check.quality import grasp_quality
from sim_check.scene import Camera, Scene, backproject


@dataclass(frozen=True)
class Grasp:
    """A palm pose with a grasp type.

    Attributes:
        grasp_type: name from `gtd.taxonomy.GRASP_TYPES` (pre-shape and fingers).
        position: (3,) palm centre in world (m).
        rotation: (3, 3) palm orientation; column 2 is the approach direction (into the object).
    """

    grasp_type: str
    position: np.ndarray
    rotation: np.ndarray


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


@dataclass(frozen=True)
class AttemptResult:
    """Outcome of one attempt.

    Attributes:
        grasp: what was tried.
        success: the object rose with the hand and is held without touching the table.
        rise: how far the object rose (m).
        fc_margin: force-closure LP margin of the contacts after the squeeze.
        epsilon: Ferrari-Canny epsilon of those contacts.
        contacts: number of hand-object contacts after the squeeze.
        steps: simulation steps used.
    """

    grasp: Grasp
    success: bool
    rise: float
    fc_margin: float
    epsilon: float
    contacts: int
    steps: int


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
    """

    method: str
    success: bool
    attempts: int
    seconds: float
    feasible: tuple[AttemptResult, ...] = field(default=())
    tried: tuple[AttemptResult, ...] = field(default=())

    @property
    def best(self) -> AttemptResult | None:
        """The best-ranked feasible grasp, if any."""
        return self.feasible[0] if self.feasible else None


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


def grasp_at(grasp_type: str, point: np.ndarray, rotation: np.ndarray, offset: float) -> Grasp:
    """The grasp whose palm faces `point` along rotation's z at distance `offset`."""
    point = np.asarray(point, dtype=np.float64)
    return Grasp(
        grasp_type, point - offset * rotation[:, 2], np.asarray(rotation, dtype=np.float64)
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
    pts = backproject(depth, np.stack([xs.ravel(), ys.ravel()], axis=1), camera)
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


def region_axis(depth: np.ndarray, region: np.ndarray, camera: Camera) -> np.ndarray | None:
    """Principal axis (3,) in world of the back-projected pixels of a region, or None if empty.

    Args:
        depth: (H, W) float32 metres.
        region: (H, W) bool, e.g. the Ω grasp-type region inside the ROI.
        camera: camera of `depth`.
    """
    ys, xs = np.nonzero(region)
    if len(xs) < 10:
        return None
    step = max(1, len(xs) // 3000)
    pts = backproject(depth, np.stack([xs[::step], ys[::step]], axis=1), camera)
    pts = pts[np.isfinite(pts).all(axis=1)]
    if len(pts) < 10:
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
    region: np.ndarray | None = None,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp of Ω: palm at p' + d n facing the surface.

    Args:
        depth: (H, W) float32 metres.
        point_xy: Ω's grasp point p as (x, y) pixels.
        grasp_type: Ω's s*.
        camera: camera of `depth`.
        offset: palm distance d along the normal (the hand's pre-shape offset).
        region: (H, W) bool, pixels of the s* region (sets the palm's y axis); optional.

    Returns:
        (grasp, surface point p' (3,)).
    """
    point, normal = surface_normal(depth, point_xy, camera)
    axis = region_axis(depth, region, camera) if region is not None else None
    rot = palm_frame(-normal, axis)
    return grasp_at(grasp_type, point, rot, offset), point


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
    offset = float((pivot - grasp.position) @ grasp.rotation[:, 2]) + d
    return grasp_at(grasp.grasp_type, pivot, rot, offset)


# ---------------------------------------------------------------------------------------------
# simulation


def _set_finger_ctrl(
    scene: Scene, closing: list[int], s: np.ndarray, open_ctrl: np.ndarray
) -> None:
    for k, fi in enumerate(closing):
        finger = scene.hand.fingers[fi]
        ids = scene.finger_actuators[fi]
        target = open_ctrl[ids] + s[k] * (np.asarray(finger.closed) - open_ctrl[ids])
        scene.data.ctrl[ids] = target


def _set_joints_to_ctrl(scene: Scene) -> None:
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
    scene: Scene,
    grasp: Grasp,
    *,
    config: AttemptConfig | None = None,
    on_phase: Callable[[str], None] | None = None,
) -> AttemptResult:
    """Run one attempt: approach, close until contact, squeeze, lift, check.

    Args:
        scene: the scene; it is reset first, so attempts are independent.
        grasp: palm pose and grasp type.
        config: timing and thresholds.
        on_phase: called with "approached", "squeezed" and "lifted" at the end of each phase
            (e.g. to render snapshots from `scene`).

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
    _set_joints_to_ctrl(scene)
    scene.place_hand(start, grasp.rotation)
    steps = 0

    def step(n: int = 1) -> None:
        nonlocal steps
        for _ in range(n):
            mujoco.mj_step(m, d)
        steps += n

    # approach along the approach direction; stop early on a firm touch
    n_app = max(1, int(cfg.approach_s / dt))
    for i in range(1, n_app + 1):
        pos = start + (i / n_app) * cfg.approach * approach_dir
        scene.move_mocap(pos, grasp.rotation)
        step()
        if i % 5 == 0 and scene.contacts()["forces"].sum() > cfg.stop_force:
            break
    if on_phase:
        on_phase("approached")
    # close: every closing finger advances until its own contact force passes the threshold
    s = np.zeros(len(closing))
    moving = np.ones(len(closing), dtype=bool)
    rate = dt / cfg.close_s
    while moving.any():
        s = np.where(moving, np.minimum(s + rate, 1.0), s)
        _set_finger_ctrl(scene, closing, s, open_ctrl)
        step()
        force = scene.contacts()["finger_force"]
        moving &= (s < 1.0) & (force[closing] < hand.force_threshold)
    # squeeze: a little more closure than where contact was made
    _set_finger_ctrl(scene, closing, s + hand.squeeze, open_ctrl)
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
    if lifted:
        hold_pos = d.mocap_pos[scene.mocap].copy()
        n_lift = max(1, int(cfg.lift_s / dt))
        for i in range(1, n_lift + 1):
            d.mocap_pos[scene.mocap] = hold_pos + np.array([0.0, 0.0, cfg.lift * i / n_lift])
            step()
        step(int(cfg.hold_s / dt))
        if on_phase:
            on_phase("lifted")
    rise = float(scene.object_pos()[2] - z0)
    final = scene.contacts()
    success = bool(
        lifted
        and rise > cfg.held_fraction * cfg.lift
        and len(final["forces"]) > 0
        and final["table"] == 0.0
    )
    return AttemptResult(grasp, success, rise, fc, eps, len(pts), steps)


def _rank(feasible: list[AttemptResult]) -> tuple[AttemptResult, ...]:
    return tuple(sorted(feasible, key=lambda r: (r.fc_margin, r.epsilon), reverse=True))


def search(
    scene: Scene,
    candidates: Iterable[Grasp],
    *,
    method: str,
    max_attempts: int = 40,
    n_feasible: int = 1,
    config: AttemptConfig | None = None,
    started: float | None = None,
) -> PlanResult:
    """Try grasps from an iterator until `n_feasible` are feasible or the budget is spent.

    Args:
        scene: the trial scene.
        candidates: iterator of `Grasp`s, one per attempt.
        method: label of the result ("prior" or "baseline").
        max_attempts: attempt budget.
        n_feasible: stop after this many feasible grasps (1: the first, as the paper counts).
        config: attempt settings.
        started: `time.perf_counter()` when planning began (default: now), for `seconds`.

    Returns:
        The plan result; `attempts` counts attempts up to the first feasible grasp.
    """
    t0 = time.perf_counter() if started is None else started
    tried: list[AttemptResult] = []
    feasible: list[AttemptResult] = []
    first = None
    for k, grasp in enumerate(candidates):
        if k >= max_attempts:
            break
        res = execute(scene, grasp, config=config)
        tried.append(res)
        if res.success:
            feasible.append(res)
            first = k + 1 if first is None else first
            if len(feasible) >= n_feasible:
                break
    return PlanResult(
        method,
        bool(feasible),
        first if first is not None else max_attempts,
        time.perf_counter() - t0,
        _rank(feasible),
        tuple(tried),
    )


def local_search_candidates(
    base: Grasp,
    pivot: np.ndarray,
    *,
    rng: np.random.Generator,
    d_range: tuple[float, float] = (-0.015, 0.03),
    tilt: float = math.radians(20),
    twist: float = math.radians(90),
    ramp: int = 10,
) -> Iterator[Grasp]:
    """The pre-grasp, then random neighbours whose spread grows over the first `ramp` attempts.

    Args:
        base: the pre-grasp.
        pivot: (3,) surface point p' the palm rotates about.
        rng: random generator (seeded by the caller).
        d_range: offset change range (m) at full spread.
        tilt: largest alpha and beta (radians) at full spread.
        twist: largest gamma (radians) at full spread.
        ramp: attempts until full spread.

    Yields:
        `Grasp`s, forever.
    """
    yield base
    k = 1
    while True:
        scale = min(1.0, k / ramp)
        yield perturb(
            base,
            pivot,
            d=float(rng.uniform(*d_range)) * scale,
            alpha=float(rng.uniform(-tilt, tilt)) * scale,
            beta=float(rng.uniform(-tilt, tilt)) * scale,
            gamma=float(rng.uniform(-twist, twist)) * scale,
        )
        k += 1


def plan_from_prior(
    scene: Scene,
    depth: np.ndarray,
    point_xy: tuple[float, float],
    grasp_type: str,
    *,
    region: np.ndarray | None = None,
    rng: np.random.Generator,
    max_attempts: int = 40,
    n_feasible: int = 1,
    config: AttemptConfig | None = None,
) -> PlanResult:
    """Ours: the pre-grasp of Ω, then the local search over (d, alpha, beta, gamma).

    Args:
        scene: the trial scene (its camera took `depth`).
        depth: (H, W) float32 metres.
        point_xy: Ω's grasp point p (x, y) in pixels.
        grasp_type: Ω's s*.
        region: (H, W) bool Ω region of s* (palm axis for wraps), optional.
        rng: random generator of the local search.
        max_attempts: attempt budget (40 in the paper).
        n_feasible: feasible grasps to collect before stopping (ranked in the result).
        config: attempt settings.
    """
    t0 = time.perf_counter()
    offset = scene.hand.preshape(grasp_type).offset
    base, pivot = pregrasp(depth, point_xy, grasp_type, scene.camera, offset=offset, region=region)
    return search(
        scene,
        local_search_candidates(base, pivot, rng=rng),
        method="prior",
        max_attempts=max_attempts,
        n_feasible=n_feasible,
        config=config,
        started=t0,
    )
