"""Pre-shapes from measured geometry: where the palm goes for s*, from the part as depth shows it.

A pre-shape's open pose (`PreShape.ctrl`) is the hand's; where the palm goes relative to the part
follows from two measurements, never from a constant fitted to an object:

- the part (`sim_check.grasp.geometry.measure_part`, from depth and Ω's part mask only, the same
  for a model's mask and the oracle's): its axis, width across the axis, height and top;
- the hand in that open pose (`reach`, forward kinematics of the hand's own model): where the
  thumb's and the closing fingers' distal phalanges are in the palm frame, where the knuckles are
  and how thick the thumb is.

The rules (`PreShape.rule`; pre-shapes without a rule keep their offsets):

- ``"top"`` (grasps from above): along the pre-shape's closing path (`reach`), the pose at which
  the thumb's and the closing fingers' distal phalanges are the part's width apart; the middle
  between them at that pose is where the part's middle goes: its top above that point (`shift`,
  `side`) by half the part's visible depth (`offset`: the digits close at the part's half
  height), and the palm turned about the approach so that the line from the thumb to the
  fingers crosses the part's axis (`Fit.turn`). The fingertip grasps (precision, tripod) hold
  the part between their tips: across its width where the width is at least the closest the
  thumb and fingers come on that path (`Reach.min_gap`), else along its length (the closing
  line along the axis) where that is, else the hand's pinch (thumb against the index, opposed,
  ``"tips"``) takes it along the surface normal. A part lower than half the palm's width that
  fits, with `OPEN_CLEARANCE` to spare on either side, between the thumb and fingers of one of
  the pre-shape's opposed open poses (`PreShape.opposed`, the thumb level with the fingers'
  middle; `Reach.open_gap`), and whose whole object as depth shows it standing on the table fits
  there too (`fit_preshape`'s `outline`), is taken from the narrowest of them that it fits, so
  that the fingers meet it side by side rather than the index alone. A wrap from
  above curls the fingers under the part: the open pose's middle between thumb and fingers goes
  over the part's top, level with it, the part along the palm's y as in every wrap (no turn).
  A pinch of a part lower than half the palm's width (a side approach would put the palm in the
  table) is taken from above as a precision grasp, when one of its sizes fits between the tips
  (of either open pose); so is a large wrap of such a part lying down (`SIDE_TYPES`: a bar lying
  flat, whose side the palm cannot face). An upright part (its axis within 45 degrees of
  vertical) is not taken from above: its top is too small for the grip and the fingers close
  past it. It is wrapped from the side as ``"wrap"`` does, with the hand's large wrap. A fit of
  this rule carries the band its digits close in (`Fit.closing`): where the part's highest
  points lie beside it, the planner fits the rule again to the part in that band
  (`sim_check.grasp.geometry.section`).
- ``"tips"`` (a fingertip grasp along the surface normal, the pinch): as ``"top"`` does for
  the fingertip grasps, the pose of the closing path at which the tips are the part's width
  apart; their middle there goes half the part's width behind the surface point, the closing
  line turned across the part's axis (`tips_fit`).
- ``"wrap"`` (a wrap from the side): the part, of radius r = width / 2, lies against the palm
  tangent to the knuckle line, so that the proximal phalanges close on its far side
  (shift = knuckle x - r), but no nearer to the thumb than its radius plus the thumb's thickness
  (shift >= thumb x + r + thumb radius: the raised thumb must not stand in the part). `side`: the
  mean y of the closing digits (the thumb's and the fingers' phalanges). The palm stops `TOUCH`
  before the surface.

A pre-shape without a rule that comes from above (`PreShape.top_down`: the Shadow power grasp)
takes an upright part from the side instead, along the normal at p': its top is too small for
the palm.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from sim_check.grasp.geometry import PartGeometry
from sim_check.grasp.hands import Hand, PreShape, fingers_for

TOUCH = 0.005
"""Palm stand-off (m) of a side wrap at its pre-grasp: the approach ends 5 mm before the touch
(every hand's wraps, every object)."""
OPEN_CLEARANCE = 0.01
"""How far (m) the open digits of a grasp from above stay outside the part's sides as they come
down, where the opening allows (`clear_open_digits`)."""
UPRIGHT = math.radians(45)
"""A part whose axis is within this angle of vertical stands upright (`"top"` wraps it instead)."""


SIDE_TYPES = ("pinch", "large_wrap")
"""The grasp types a hand takes from the side (rules ``"tips"`` and ``"wrap"``): of a part lower
than half the palm's width they are taken from above as a precision grasp (`fit_preshape`)."""

CLOSING_STEPS = 21
"""Poses of the closing path (`reach`) that forward kinematics measures, open to closed."""


@dataclass(frozen=True)
class Reach:
    """Where a pre-shape's digits are along its closing path, in the palm frame (x towards the
    fingers, y, z out of the palm), metres, from the hand model's forward kinematics: the open
    pose, then the closing fingers' actuators moved evenly to their `Finger.closed` values (the
    path the attempt's closing follows) in `CLOSING_STEPS` poses.

    Attributes:
        thumb: (S, 3) centre of the thumb's distal phalanx (its collision geom) at each pose.
        fingers: (S, 3) mean centre of the other closing fingers' distal phalanges.
        digits_y: mean y of the thumb's and every closing finger's distal phalanx, open.
        knuckle_x: x of the first closing finger's base joint (the knuckle line).
        thumb_radius: radius of the thumb's distal collision geom.
        tip_radius: mean radius of the closing fingers' distal collision geoms.
        band: half the width of the band the distal phalanges sweep as they close, across the
            thumb-to-fingers line in the palm's plane: the farthest digit's centre from that
            line in the open pose, plus its geom's radius.
    """

    thumb: np.ndarray
    fingers: np.ndarray
    digits_y: float
    knuckle_x: float
    thumb_radius: float
    tip_radius: float
    band: float = 0.0

    def at_width(self, width: float) -> int:
        """The first pose of the path at which thumb and fingers are no more than `width` apart,
        surface to surface (the open pose where the part is wider than the open hand)."""
        gaps = (
            np.linalg.norm(self.fingers - self.thumb, axis=1) - self.thumb_radius - self.tip_radius
        )
        below = np.flatnonzero(gaps <= width)
        return int(below[0]) if below.size else len(gaps) - 1 if width < gaps.min() else 0

    @property
    def open_gap(self) -> float:
        """How far apart the thumb and fingers are in the open pose, surface to surface: the
        widest part that fits between them."""
        gap = float(np.linalg.norm(self.fingers[0] - self.thumb[0]))
        return gap - self.thumb_radius - self.tip_radius

    @property
    def min_gap(self) -> float:
        """The narrowest the thumb and fingers come together, surface to surface: a part
        narrower than this is not held between them."""
        gaps = np.linalg.norm(self.fingers - self.thumb, axis=1)
        return float(gaps.min()) - self.thumb_radius - self.tip_radius

    def centre(self, pose: int = 0) -> np.ndarray:
        """(3,) the middle between the thumb and the fingers at pose `pose`."""
        return 0.5 * (self.thumb[pose] + self.fingers[pose])


_REACH: dict[tuple[str, str, int | None], Reach] = {}


def reach(hand: Hand, grasp_type: str, *, opposed: int | None = None) -> Reach:
    """The digits of `hand`'s pre-shape for `grasp_type` along its closing path, from its open
    pose or, with `opposed` k, from its k-th `PreShape.opposed` one (cached per hand name, type
    and pose)."""
    key = (hand.name, grasp_type, opposed)
    if key in _REACH:
        return _REACH[key]
    m = hand.load().compile()
    d = mujoco.MjData(m)
    pre = hand.preshape(grasp_type)
    open_ctrl = dict(pre.ctrl if opposed is None else pre.opposed[opposed])
    closed = {
        a: c
        for f in hand.fingers
        if f.name in pre.fingers
        for a, c in zip(f.actuators, f.closed, strict=True)
    }
    site = m.site("palm_centre").id
    thumb_name = hand.finger_map["thumb"]
    others = [f for f in fingers_for(hand, grasp_type) if f != thumb_name] or [
        f.name for f in hand.fingers if f.name != thumb_name
    ]

    def distal_geom(finger: str) -> int:
        body = m.body(hand.finger(finger).bodies[-1]).id
        return [
            g
            for g in range(m.ngeom)
            if m.geom_bodyid[g] == body and (m.geom_contype[g] or m.geom_conaffinity[g])
        ][-1]

    geoms = {f: distal_geom(f) for f in (thumb_name, *others)}
    radii = {f: float(m.geom_size[g][0]) for f, g in geoms.items()}
    thumbs, fingers, ys = [], [], []
    for s in np.linspace(0.0, 1.0, CLOSING_STEPS):
        mujoco.mj_resetData(m, d)
        for name, value in open_ctrl.items():
            a = m.actuator(name).id
            if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:  # the attempt's start pose
                target = value + s * (closed[name] - value) if name in closed else value
                j = m.actuator_trnid[a, 0]
                lo, hi = m.jnt_range[j]
                d.qpos[m.jnt_qposadr[j]] = np.clip(target, lo, hi) if m.jnt_limited[j] else target
        mujoco.mj_kinematics(m, d)
        origin, rot = d.site_xpos[site], d.site_xmat[site].reshape(3, 3)
        at = {f: rot.T @ (d.geom_xpos[g] - origin) for f, g in geoms.items()}
        thumbs.append(at[thumb_name])
        fingers.append(np.mean([at[f] for f in others], axis=0))
        ys.append(float(np.mean([p[1] for p in at.values()])))
        if s == 0.0:
            first = m.body(hand.finger(others[0]).bodies[0]).id
            knuckle_x = float((rot.T @ (d.xpos[first] - origin))[0])
            line = (fingers[0] - thumbs[0])[:2]
            across = np.array([-line[1], line[0]]) / max(float(np.linalg.norm(line)), 1e-9)
            band = max(
                abs(float((p[:2] - thumbs[0][:2]) @ across)) + radii[f] for f, p in at.items()
            )
    out = Reach(
        thumb=np.array(thumbs),
        fingers=np.array(fingers),
        digits_y=ys[0],
        knuckle_x=knuckle_x,
        thumb_radius=radii[thumb_name],
        tip_radius=float(np.mean([radii[f] for f in others])),
        band=band,
    )
    _REACH[key] = out
    return out


def clear_open_digits(
    r: Reach, centre: np.ndarray, width: float, *, margin: float = OPEN_CLEARANCE
) -> np.ndarray:
    """Where the digits' middle goes (palm frame) so that a part `width` wide, centred under
    it, clears both open digits by `margin`: `centre` (the middle at the pose where the digits
    are `width` apart), moved along the open thumb-to-fingers line as far as that needs; where
    the opening leaves less than `margin` on either side, the middle of what it leaves. The
    thumb of an open pose barely moves as it closes, so that pose's middle lies nearer the
    thumb than the open digits' middle does, and a part almost as wide as the opening meets the
    open thumb on its top."""
    u = r.fingers[0][:2] - r.thumb[0][:2]
    u = u / np.linalg.norm(u)
    at = float(centre[:2] @ u)
    lo = float(r.thumb[0][:2] @ u) + r.thumb_radius + width / 2 + margin
    hi = float(r.fingers[0][:2] @ u) - r.tip_radius - width / 2 - margin
    target = 0.5 * (lo + hi) if lo > hi else min(max(at, lo), hi)
    out = np.array(centre, dtype=np.float64)
    out[:2] += (target - at) * u
    return out


@dataclass(frozen=True)
class Closing:
    """Where the digits of a grasp from above close, in the palm frame once turned: the part's
    points they can meet (`sim_check.grasp.geometry.section`).

    Attributes:
        line: (3,) unit vector from the thumb to the fingers at the fitted pose.
        band: half the band's width across the line (`Reach.band`).
        span: half the thumb-to-fingers distance in the open pose, plus the tip radius: how far
            along the line from the digits' middle they sweep.
    """

    line: tuple[float, float, float]
    band: float
    span: float


@dataclass(frozen=True)
class Fit:
    """A pre-shape fitted to a measured part.

    Attributes:
        grasp_type: the pre-shape the hand executes (s*, or the large wrap for an upright part
            that s* would take from above).
        preshape: its offsets and flags, from the rule.
        turn: radians about the approach that the palm turns after facing the part (``"top"``:
            the thumb-to-fingers line across the part's axis).
        closing: the ``"top"`` rule's closing band (the height its digits close at follows
            from the part's points in it); None for the other rules.
    """

    grasp_type: str
    preshape: PreShape
    turn: float = 0.0
    closing: Closing | None = None


def upright(part: PartGeometry) -> bool:
    """Whether the part's axis is within `UPRIGHT` of vertical and the part longer than wide."""
    return part.length > part.width and abs(float(part.axis[2])) > math.cos(UPRIGHT)


def wrap_offsets(hand: Hand, grasp_type: str, radius: float) -> tuple[float, float]:
    """(shift, side) of the ``"wrap"`` rule for a part of `radius` (see the module)."""
    r = reach(hand, grasp_type)
    shift = max(r.knuckle_x - radius, r.thumb[0, 0] + radius + r.thumb_radius)
    return shift, r.digits_y


def tips_fit(hand: Hand, grasp_type: str, part: PartGeometry | None) -> Fit:
    """The ``"tips"`` rule (a fingertip grasp along the surface normal, the pinch): along the
    pre-shape's closing path (`reach`), the pose at which the thumb's and the closing fingers'
    distal phalanges are the part's width apart; the middle between them at that pose goes
    where the part's middle is, half the part's width behind the surface point along the
    approach, and the palm turns about the approach so that the line from the thumb to the
    fingers crosses the part's axis. Without a measured part, the pre-shape as the hand has it."""
    pre = hand.preshape(grasp_type)
    if part is None:
        return Fit(grasp_type, pre)
    r = reach(hand, grasp_type)
    pose = r.at_width(part.width)
    c = r.centre(pose)
    line = r.fingers[pose] - r.thumb[pose]
    turn = -math.atan2(float(line[1]), float(line[0]))
    grip = 0.5 * part.width if pose > 0 else 0.0
    return Fit(
        grasp_type,
        dataclasses.replace(pre, offset=float(c[2]) - grip, shift=float(c[0]), side=float(c[1])),
        turn,
    )


def fit_preshape(
    hand: Hand,
    grasp_type: str,
    part: PartGeometry | None,
    *,
    outline: PartGeometry | None = None,
) -> Fit:
    """The pre-shape of s* for the measured part (the module's rules; none: as the hand has it).

    Args:
        hand: the hand.
        grasp_type: s*.
        part: the part as measured (`measure_part`), or None when depth shows too little of it
            (a ``"wrap"`` then takes r as a quarter of the thumb-to-fingers distance).
        outline: the whole object under the part, as depth shows it standing on the table
            (`sim_check.vision.support.standing_object`, measured as a part is); an opposed open
            pose is taken only where it fits too. None: not known.
    """
    pre = hand.preshape(grasp_type)
    if pre.rule in ("jaw", "jaw_tips", "jaw_palm"):  # the jaw hands' rules
        from sim_check.grasp.jaw_rules import fit_jaws

        return fit_jaws(hand, grasp_type, part)
    if pre.rule is None and pre.top_down and part is not None and upright(part):
        return Fit(grasp_type, dataclasses.replace(pre, top_down=False, centred=False))
    if (
        pre.rule == "top"
        and part is not None
        and upright(part)
        and grasp_type != "large_wrap"
        and hand.preshape("large_wrap").rule == "wrap"
    ):
        return fit_preshape(hand, "large_wrap", part, outline=outline)
    if (
        grasp_type in SIDE_TYPES
        and pre.rule in (None, "tips", "wrap")
        and part is not None
        and part.height < hand.palm_width / 2
        and not (grasp_type == "large_wrap" and upright(part))  # "top" sends those back here
        and hand.preshape("precision").rule == "top"
    ):  # a side approach this low puts the palm in the table: the fingertips from above
        above = fit_preshape(hand, "precision", part, outline=outline)
        if above.grasp_type == "precision":
            return above
    if pre.rule == "top":
        r = reach(hand, grasp_type)
        if part is not None and part.height < hand.palm_width / 2:
            widths = [part.width] + ([outline.width] if outline is not None else [])
            for k, ctrl in enumerate(pre.opposed):  # the narrowest opening it fits, to spare
                opposed = reach(hand, grasp_type, opposed=k)
                if max(widths) + 2 * OPEN_CLEARANCE <= opposed.open_gap:
                    pre, r = dataclasses.replace(pre, ctrl=ctrl), opposed
                    break
        pose, turn = 0, 0.0
        across: tuple[float, float] | None = None
        if part is not None:
            line = r.fingers - r.thumb
            if grasp_type in ("precision", "tripod"):  # the tips must hold it between them
                fits = [
                    (size, quarter)
                    for size, quarter in ((part.width, 0.0), (part.length, math.pi / 2))
                    if size >= r.min_gap
                ]
                if not fits:
                    if hand.preshape("pinch").rule is None:
                        return Fit("pinch", hand.preshape("pinch"))
                    if hand.preshape("pinch").rule == "tips":
                        return tips_fit(hand, "pinch", part)
                    fits = [(part.width, 0.0)]
                across = fits[0]
            if across is not None:
                size, quarter = across
                pose = r.at_width(size)
                turn = quarter - math.atan2(float(line[pose, 1]), float(line[pose, 0]))
        c = r.centre(pose)
        if across is not None:
            c = clear_open_digits(r, c, across[0])
        grip = 0.5 * part.depth if part is not None and pose > 0 else 0.0
        line = r.fingers[pose] - r.thumb[pose]
        open_gap = float(np.linalg.norm(r.fingers[0] - r.thumb[0]))
        return Fit(
            grasp_type,
            dataclasses.replace(
                pre, offset=float(c[2]) - grip, shift=float(c[0]), side=float(c[1])
            ),
            turn,
            Closing(
                tuple(float(v) for v in line / np.linalg.norm(line)),  # type: ignore[arg-type]
                r.band,
                0.5 * open_gap + r.tip_radius,
            ),
        )
    if pre.rule == "tips":
        return tips_fit(hand, grasp_type, part)
    if pre.rule == "wrap":
        r = reach(hand, grasp_type)
        radius = (
            part.width / 2
            if part is not None
            else 0.25 * float(np.linalg.norm(r.fingers[0] - r.thumb[0]))
        )
        shift, side = wrap_offsets(hand, grasp_type, radius)
        return Fit(grasp_type, dataclasses.replace(pre, offset=TOUCH, shift=shift, side=side))
    return Fit(grasp_type, pre)
