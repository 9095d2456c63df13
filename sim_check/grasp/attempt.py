"""One simulated grasp attempt in MuJoCo, and the strict push test.

An attempt (`execute`) resets the scene, approaches along the palm's z, closes each finger until
its contact force passes the hand's threshold, squeezes, lifts by h and checks that the object is
still held; a held grasp then gets the strict test (`push_test`, as DexGraspBench and DexGraspNet):
an external force of k times the object's weight along +x, -x, +y, -y, +z, -z in turn. Every
attempt keeps the physics state at the end of its phases (`AttemptResult.phase_states`), so that
pictures of it are drawn from what happened, never from a second run. `table_clearance` is the
kinematic check (no simulated time) that both planners' pre-filter uses.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from sim_check.grasp.geometry import Grasp
from sim_check.grasp.quality import grasp_quality
from sim_check.grasp.scene import TrialScene

STATE = mujoco.mjtState.mjSTATE_INTEGRATION
"""What a kept physics state holds (`mujoco.mj_getState`): positions, velocities, controls, mocap,
warm start; restoring it and replaying a step reproduces the simulation exactly."""


def get_state(scene: TrialScene) -> np.ndarray:
    """The scene's physics state now (`STATE`), a copy."""
    out = np.empty(mujoco.mj_stateSize(scene.model, STATE))
    mujoco.mj_getState(scene.model, scene.data, out, STATE)
    return out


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
        push_settle: strict test: a direction ends early once the object has come to rest in
            the hand (`settled`): its drift does not grow, and drifting on at twice the rate it
            drifted over the last `SETTLE_WINDOW` steps through every step the test has left
            (this direction's and the later ones'), it would still stay within the limits. The
            constant force then only holds a grasp that no longer moves; False: every direction
            runs its whole `push_s`.
            The search screens held grasps with it (planning); the executed grasp's reported
            test runs in full afterwards (`sim_check.grasp.search.confirm_strict`).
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
    push_settle: bool = True
    early_exit: bool = False
    slip_margin: float = 0.01
    check_every: int = 10
    other_rise: float = 0.02


CAUSES = ("held", "strict", "no_contact", "slipped", "other_lifted")
"""Outcome of an attempt (`AttemptResult.cause`): held and passed the strict test; held but failed
the strict test; the fingers closed without touching the object; touched it but the object did not
come up with the hand (slipped, dropped or still on the table after the lift); in clutter, another
object rose with the hand (`AttemptConfig.other_rise`). With `--target none`
(`TrialScene.any_target`) the object is whichever the hand holds after the squeeze: an attempt
succeeds when exactly that one rose with the hand and every other stayed on the table."""


@dataclass(frozen=True)
class AttemptResult:
    """Outcome of one attempt.

    Attributes:
        grasp: what was tried.
        success: the object rose with the hand and is held without touching the table (and, in
            clutter, no other object rose with it).
        rise: how far the object rose (m).
        fc_margin: force-closure LP margin of the contacts after the squeeze (NaN until
            `with_quality` computes it: for held grasps where the ranking or the report needs
            it).
        epsilon: Ferrari-Canny epsilon of those contacts (NaN likewise).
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
        phase_states: the physics state (`STATE`) at the end of each phase reached
            ("approached", "squeezed", "lifted", "pushed"): what snapshots draw.
        body: the index in `TrialScene.bodies` of the object the attempt held and was judged
            on: 0 the target; with `--target none` whichever object the hand pressed hardest
            after the squeeze (`TrialScene.held_index`).
        grip: a held grasp's contacts after the squeeze (`Grip`, for `with_quality`); None
            when not held.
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
    phase_states: dict[str, np.ndarray] = field(default_factory=dict, compare=False, repr=False)
    body: int = 0
    grip: Grip | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Grip:
    """A held grasp's contacts after the squeeze, what its quality is computed from
    (`with_quality`): merged points (N, 3), normals (N, 3) into the object, the object's
    friction and its centre of mass (3,)."""

    points: np.ndarray
    normals: np.ndarray
    friction: float
    centre: np.ndarray


def with_quality(result: AttemptResult) -> AttemptResult:
    """The attempt with `fc_margin` and `epsilon` of its contacts after the squeeze
    (`grasp_quality`, a linear program and a 6-D convex hull: the costliest part of an attempt
    on a box's many contacts, so it runs only where a ranking or a report needs it); 0 for
    fewer than two contacts; unchanged when not held or already computed."""
    if result.grip is None or not math.isnan(result.fc_margin):
        return result
    g = result.grip
    fc, eps = 0.0, 0.0
    if len(g.points) >= 2:
        fc, eps = grasp_quality(
            g.points, g.normals, friction=g.friction, centre=g.centre, torsion=0.005
        )
    return dataclasses.replace(result, fc_margin=fc, epsilon=eps)


class _FingerCtrl:
    """Sets the closing fingers' actuators at fraction `s` (one per closing finger) of the way
    from the open pose to closed, and `beyond` further on in each actuator's own unit (radians
    for joints), towards closed (MuJoCo clips the target at the actuator's ctrlrange). The
    actuator indices and spans are gathered once per attempt: the closing loop sets them every
    step."""

    def __init__(self, scene: TrialScene, closing: list[int], open_ctrl: np.ndarray) -> None:
        ids = [np.asarray(scene.finger_actuators[fi], dtype=np.int64) for fi in closing]
        closed = [np.asarray(scene.hand.fingers[fi].closed, dtype=np.float64) for fi in closing]
        self.data = scene.data
        self.ids = np.concatenate([np.zeros(0, dtype=np.int64), *ids])
        self.finger = np.concatenate(
            [np.zeros(0, dtype=np.int64), *(np.full(len(i), k) for k, i in enumerate(ids))]
        )
        self.open = open_ctrl[self.ids]
        self.span = np.concatenate([np.zeros(0), *closed]) - self.open
        self.sign = np.sign(self.span)

    def __call__(self, s: np.ndarray, *, beyond: float = 0.0) -> None:
        self.data.ctrl[self.ids] = self.open + s[self.finger] * self.span + beyond * self.sign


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


def open_pose(scene: TrialScene, grasp: Grasp) -> tuple[tuple[str, float], ...]:
    """The open pose an attempt of `grasp` starts from: its own (`Grasp.ctrl`), else its grasp
    type's pre-shape's."""
    return grasp.ctrl if grasp.ctrl is not None else scene.hand.preshape(grasp.grasp_type).ctrl


def attempt_key(scene: TrialScene, grasp: Grasp) -> tuple[object, ...]:
    """What an attempt of `grasp` depends on (`execute`, from the reset scene): its open pose
    (`open_pose`), the grasp type's closing fingers and squeeze, the palm pose and the guarded
    move's target, rounded to 1e-9. Two grasps with one key give the same attempt (the physics is
    deterministic), whatever their grasp types are called (the gripper's pre-shape is one rule
    for every type)."""
    pre = scene.hand.preshape(grasp.grasp_type)

    def rounded(a: np.ndarray | None) -> tuple[float, ...] | None:
        return None if a is None else tuple(np.round(np.asarray(a, float), 9).ravel().tolist())

    return (
        open_pose(scene, grasp),
        pre.fingers,
        pre.squeeze,
        rounded(grasp.position),
        rounded(grasp.rotation),
        rounded(grasp.target),
    )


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
    scene.set_ctrl_open(grasp.grasp_type, open_pose(scene, grasp))
    pre = hand.preshape(grasp.grasp_type)
    closing = [i for i, f in enumerate(hand.fingers) if f.name in pre.fingers]
    open_ctrl = d.ctrl.copy()
    set_fingers = _FingerCtrl(scene, closing, open_ctrl)
    approach_dir = grasp.rotation[:, 2]
    start = grasp.position - cfg.approach * approach_dir
    travel = cfg.approach
    if grasp.target is not None:  # guarded move on towards the surface point, to the first touch
        travel += max(0.0, float((grasp.target - grasp.position) @ approach_dir))
    _set_joints_to_ctrl(scene)
    scene.place_hand(start, grasp.rotation)
    phases = dict.fromkeys(("approach", "close", "squeeze", "lift", "hold", "push"), 0)
    phase = "approach"
    states: dict[str, np.ndarray] = {}

    def reached(name: str) -> None:
        states[name] = get_state(scene)
        if on_phase:
            on_phase(name)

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
    reached("approached")
    # close: every closing finger advances until its own contact force passes the threshold
    phase = "close"
    s = np.zeros(len(closing))
    moving = np.ones(len(closing), dtype=bool)
    rate = dt / cfg.close_s
    while moving.any():
        s = np.where(moving, np.minimum(s + rate, 1.0), s)
        set_fingers(s)
        step()
        force = scene.finger_forces()
        moving &= (s < 1.0) & (force[closing] < hand.force_threshold)
    # squeeze: a little more closure than where contact was made
    phase = "squeeze"
    if pre.squeeze is None:
        set_fingers(s + hand.squeeze)
    else:
        set_fingers(s, beyond=pre.squeeze)
    step(int(cfg.squeeze_s / dt))
    reached("squeezed")
    if scene.any_target:  # `--target none`: the attempt judges whichever object it holds
        scene.set_focus(scene.held_index())
    contacts = scene.contacts()
    pts, nrm = _merged_contacts(contacts)
    centre = d.xipos[scene.object_body].copy()  # the quality is computed once the grasp held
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

    state_size = mujoco.mj_stateSize(m, STATE)
    before_last = np.empty(state_size)

    def keep_state() -> None:
        # the state before the last step: `strict_test` replays that step, so the push test
        # starts from exactly the data (positions and the derived poses) the hold ended with
        mujoco.mj_getState(m, d, before_last, STATE)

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
        reached("lifted")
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
    grip = None
    if success:
        state = before_last
        friction = float(m.geom_friction[scene.object_geoms[0], 0])
        grip = Grip(pts, nrm, friction, centre)
    res = AttemptResult(
        grasp,
        success,
        rise,
        math.nan,  # the quality of a held grasp's contacts: `with_quality`, when it is needed
        math.nan,
        len(pts),
        sum(phases.values()),
        cause=cause,
        phase_steps=phases,
        state=state,
        phase_states=states,
        body=scene.focus,
        grip=grip,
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
    mujoco.mj_setState(m, d, result.state, STATE)
    mujoco.mj_step(m, d)  # the hold's last step again: the data is where the hold ended
    if scene.focus != result.body:
        scene.set_focus(result.body)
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
        phase_states={**result.phase_states, "pushed": get_state(scene)},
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
    m = scene.model
    weight = float(m.body_subtreemass[scene.object_body]) * float(np.linalg.norm(m.opt.gravity))
    return _push(
        scene,
        cfg.push_k * weight,
        max(1, int(cfg.push_s / m.opt.timestep)),
        move=cfg.push_move,
        turn=cfg.push_turn,
        settle=cfg.push_settle,
    )


SETTLE_WINDOW = 50
"""Steps (0.1 s at the 2 ms step) over which `settled` measures the object's drift in the hand."""


SETTLE_NOISE = (1e-5, 1e-4)
"""Drift (m, radians) per window below which `settled` does not tell a growing drift from a
steady one (the contact solver's jitter)."""


def settled(
    drifts: tuple[float, float],
    turns: tuple[float, float],
    moved: float,
    turned: float,
    remaining: int,
    *,
    move: float,
    turn: float,
) -> bool:
    """Whether a push direction can end early: the object, now `moved` (m) and `turned`
    (radians) from its start, drifted `drifts` = (over the window before the last, over the
    last `SETTLE_WINDOW` steps) and turned `turns` over the same windows. It rests when its
    drift does not grow (a slip under the constant push speeds up; up to `SETTLE_NOISE`) and,
    going on at twice the last rate for the `remaining` steps of the test, it would still stay
    below `move` and `turn`."""
    k = 2.0 * remaining / SETTLE_WINDOW
    slowing = drifts[1] <= drifts[0] + SETTLE_NOISE[0] and turns[1] <= turns[0] + SETTLE_NOISE[1]
    return slowing and moved + k * drifts[1] < move and turned + k * turns[1] < turn


def _push(
    scene: TrialScene,
    force: float,
    n: int,
    *,
    move: float,
    turn: float,
    restart: Callable[[], None] | None = None,
    settle: bool = False,
) -> tuple[bool, float, float, int]:
    """Push the held object with `force` (N) along each of `PUSH_DIRECTIONS`, `n` steps each,
    one after the other, or each from the state `restart` restores; held while it stays within
    `move` (m) of its pose in the palm's frame at the start (of each direction, with `restart`)
    and turns less than `turn` (radians), checked every 10 steps and at the end. Stops at the
    first violation and takes the force off. With `settle` a direction ends early once the
    object rests in the hand (`settled`, from the third `SETTLE_WINDOW` of the direction on).

    Returns:
        (held, largest displacement (m), largest rotation (radians), simulation steps used).
    """
    m, d = scene.model, scene.data
    body = scene.object_body

    def relative() -> tuple[np.ndarray, np.ndarray]:
        p, r = scene.palm_pose()
        return r.T @ (d.xpos[body] - p), r.T @ d.xmat[body].reshape(3, 3)

    def angle(a: np.ndarray, b: np.ndarray) -> float:
        return math.acos(float(np.clip((np.trace(a.T @ b) - 1) / 2, -1.0, 1.0)))

    pos0, rot0 = relative()
    moved = turned = 0.0
    steps = 0
    held = True
    try:
        for k, direction in enumerate(PUSH_DIRECTIONS):
            # without a restart the directions add up: the drift may go on through them all
            later = 0 if restart is not None else n * (len(PUSH_DIRECTIONS) - 1 - k)
            if restart is not None:
                restart()
                pos0, rot0 = relative()
            d.xfrc_applied[body, :3] = force * np.asarray(direction, dtype=np.float64)
            past: dict[int, tuple[np.ndarray, np.ndarray]] = {}
            for i in range(n):
                mujoco.mj_step(m, d)
                steps += 1
                if i % 10 and i != n - 1:
                    continue
                pos, rot = relative()
                now_moved = float(np.linalg.norm(pos - pos0))
                now_turned = angle(rot0, rot)
                moved = max(moved, now_moved)
                turned = max(turned, now_turned)
                if moved >= move or turned >= turn:
                    held = False
                    break
                if not settle:
                    continue
                past[i] = pos, rot
                back = past.get(i - SETTLE_WINDOW)
                back2 = past.pop(i - 2 * SETTLE_WINDOW, None)
                if (
                    back is not None
                    and back2 is not None
                    and i >= 3 * SETTLE_WINDOW
                    and settled(
                        (
                            float(np.linalg.norm(back[0] - back2[0])),
                            float(np.linalg.norm(pos - back[0])),
                        ),
                        (angle(back2[1], back[1]), angle(back[1], rot)),
                        now_moved,
                        now_turned,
                        n - 1 - i + later,
                        move=move,
                        turn=turn,
                    )
                ):
                    break
            if not held:
                break
    finally:
        d.xfrc_applied[body] = 0.0
    return held, moved, turned, steps


DGB_ACCELERATION = 10.0
"""DexGraspBench's test: the push is this many m/s^2 times the object's mass (1 g)."""
DGB_SECONDS = 2.0
"""DexGraspBench's test: seconds each direction's push is held."""
DGB_MOVE = 0.05
"""DexGraspBench's test: the object must move less than this (m) in every direction."""
DGB_TURN = math.radians(15)
"""DexGraspBench's test: and turn less than this (radians)."""


def dgb_test(scene: TrialScene, result: AttemptResult) -> tuple[bool, float, float]:
    """DexGraspBench's published success test, on a held attempt, beside our stricter one.

    From the held state at the end of the lift (`AttemptResult.state`, restored for every
    direction: each push starts from that reset), an external force of `DGB_ACCELERATION` times
    the object's mass pushes its centre of mass along +x, -x, +y, -y, +z, -z, `DGB_SECONDS` each,
    the hand held where it is and gravity on. It passes if in every direction the object moves
    less than `DGB_MOVE` and turns less than `DGB_TURN` in the palm's frame. (Ours: 2 x the
    weight, one direction after the other without a reset, < 2 cm.)

    Args:
        scene: the scene the attempt ran in.
        result: an attempt; one that was not held fails.

    Returns:
        (passed, largest displacement (m), largest rotation (radians)).
    """
    if not result.success or result.state is None:
        return False, math.nan, math.nan
    m, d = scene.model, scene.data
    state = result.state

    def restart() -> None:
        mujoco.mj_setState(m, d, state, STATE)
        mujoco.mj_step(m, d)  # the hold's last step again, as `strict_test`

    restart()
    if scene.focus != result.body:
        scene.set_focus(result.body)
    mass = float(m.body_subtreemass[scene.object_body])
    n = max(1, int(DGB_SECONDS / m.opt.timestep))
    held, moved, turned, _ = _push(
        scene, DGB_ACCELERATION * mass, n, move=DGB_MOVE, turn=DGB_TURN, restart=restart
    )
    return held, moved, turned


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
    scene.set_ctrl_open(grasp.grasp_type, open_pose(scene, grasp))
    _set_joints_to_ctrl(scene)
    scene.place_hand(grasp.position, grasp.rotation)
    gap = distmax
    for g in np.flatnonzero(scene.geom_finger == -2):
        gap = min(gap, mujoco.mj_geomDistance(m, d, int(g), scene.table_geom, distmax, None))
    scene.reset()
    return float(gap)
