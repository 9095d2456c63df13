"""Pre-shapes of the jaw hands (the parallel gripper, the Barrett-like hand) from measured geometry.

Where the palm goes follows from two measurements, never from a constant fitted to an object (as
the Shadow hand's rules, `sim_check.grasp.preshapes`):

- the part (`sim_check.grasp.geometry.measure_part`, from depth and Ω's part mask): its axis,
  length, width across the axis, top (`PartGeometry.top`) and visible vertical extent
  (`PartGeometry.depth`);
- the hand in the pre-shape's open pose (`jaws`, forward kinematics of the hand's own model):
  how far apart its two jaws open (the taxonomy's thumb against the other closing fingers,
  surface to surface), in which direction they close, how far past the palm contact point their
  distal links reach and where their middle is.

The rules (`PreShape.rule`):

- ``"jaw"`` (the gripper, every grasp type: the rule is the same whatever s*):
  - *Which width.* The jaws close across the part's width (the palm turned so that the closing
    line crosses the part's axis) or, for a part that does not stand upright, along its length
    (turned a quarter more). Each size that fits the opening with `CLEARANCE` either side is a
    candidate; the one with the largest width margin (the narrowest) wins. None fits: the
    narrowest.
  - *From above or from the side.* From above, unless the part stands upright
    (`sim_check.grasp.preshapes.upright`) and the jaws, the palm `TOUCH` above its top, could
    not reach down to its half height: then from the side.
  - *From above:* straight down onto the top of the part (`region_top`), moved to the middle of
    the part along the palm's y, the jaws as deep as the table lets them: their tips
    `TIP_CLEARANCE` above the table, but the palm no nearer to the top than `TOUCH`. So the jaws
    always cover the part's upper half at least, and the whole of a part lower than they are long.
  - *From the side:* along the surface normal at p', the palm's y along the part's axis, p' moved
    to the middle of the part along it (the jaws close at its half height), the part's axis as
    deep between the jaws as the middle of their distal links, the palm at least `TOUCH` before
    the surface.
- ``"jaw_tips"`` (the Barrett-like hand's precision types): from above as ``"jaw"``, the fingertips
  straddling the chosen size; a part that ``"jaw"`` would take from the side is wrapped from the
  side by the hand's large wrap.
- ``"jaw_palm"`` (the Barrett-like hand's wraps and power): along the surface normal at p', the
  part facing the middle between the jaws, the palm `TOUCH` before the surface so that the
  fingers close around the part pressed on the palm. The small wrap (the part along the palm's x)
  of an upright part is the large wrap (its axis along the palm's y).

`JawFit.opening` is the gap the jaws need, the chosen size plus `CLEARANCE` either side and never
more than the hand opens (the attempt opens them fully: closing stops on the contact force, so a
wider start changes only the closing time).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from sim_check.grasp.geometry import PartGeometry
from sim_check.grasp.hands import Hand, fingers_for
from sim_check.grasp.preshapes import TOUCH, Fit, reach, upright

CLEARANCE = 0.005
"""Room (m) a jaw keeps from the part on either side as it comes down or in: what depth's error
on the part's width and the placing of the approach may take."""
TIP_CLEARANCE = 0.007
"""From above, the jaws' tips stay this far (m) above the table at the pre-grasp: the shared
pre-filter's 5 mm (`sim_check.grasp.search.TableFilter`) and 2 mm more."""


@dataclass(frozen=True)
class Jaws:
    """A hand's two jaws in a pre-shape's open pose, in the palm frame (x towards the fingers,
    y, z out of the palm), metres, from the hand model's forward kinematics.

    Attributes:
        opening: the gap between the thumb's distal link and the other closing fingers' distal
            links, surface to surface (the widest part the jaws straddle).
        closed: the narrowest that gap comes along the closing path (`Reach.min_gap`).
        middle: z of the middle of the jaws' distal links (where a part is best held).
        tip: z of the jaws' points farthest from the palm (how deep the jaws reach).
        centre: (x, y) of the middle between the jaws (the spot of the palm the part faces).
        angle: direction of the closing line (thumb to fingers) from the palm's x, radians.
    """

    opening: float
    closed: float
    middle: float
    tip: float
    centre: tuple[float, float]
    angle: float


def _extent(m: mujoco.MjModel, d: mujoco.MjData, g: int, direction: np.ndarray) -> float:
    """Half extent (m) of geom `g` along the unit world `direction` (boxes, capsules,
    cylinders, spheres; other types: their bounding radius)."""
    along = np.abs(d.geom_xmat[g].reshape(3, 3).T @ direction)  # in the geom's frame
    size = m.geom_size[g]
    kind = m.geom_type[g]
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return float(along @ size)
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        return float(size[0] + along[2] * size[1])
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return float(size[0] * math.hypot(along[0], along[1]) + along[2] * size[1])
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return float(size[0])
    return float(m.geom_rbound[g])


_JAWS: dict[tuple[str, str], Jaws] = {}


def jaws(hand: Hand, grasp_type: str) -> Jaws:
    """The jaws of `hand`'s pre-shape for `grasp_type` (cached per hand name and type): the
    thumb's distal collision geom against those of the other closing fingers, at the open pose
    and along the closing path (`sim_check.grasp.preshapes.reach`)."""
    key = (hand.name, grasp_type)
    if key in _JAWS:
        return _JAWS[key]
    m = hand.load().compile()
    d = mujoco.MjData(m)
    for name, value in hand.preshape(grasp_type).ctrl:
        a = m.actuator(name).id
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT:
            j = m.actuator_trnid[a, 0]
            lo, hi = m.jnt_range[j]
            d.qpos[m.jnt_qposadr[j]] = np.clip(value, lo, hi) if m.jnt_limited[j] else value
    mujoco.mj_kinematics(m, d)
    site = m.site("palm_centre").id
    origin, rot = d.site_xpos[site], d.site_xmat[site].reshape(3, 3)
    tips, middles = [], []
    for finger in {hand.finger_map["thumb"], *fingers_for(hand, grasp_type)}:
        body = m.body(hand.finger(finger).bodies[-1]).id
        for g in range(m.ngeom):
            if m.geom_bodyid[g] == body and (m.geom_contype[g] or m.geom_conaffinity[g]):
                z = float(rot[:, 2] @ (d.geom_xpos[g] - origin))
                tips.append(z + _extent(m, d, g, rot[:, 2]))
                middles.append(z)
    r = reach(hand, grasp_type)
    line = r.fingers[0] - r.thumb[0]
    centre = r.centre(0)
    out = Jaws(
        opening=float(np.linalg.norm(line)) - r.thumb_radius - r.tip_radius,
        closed=r.min_gap,
        middle=float(np.mean(middles)),
        tip=float(max(tips)),
        centre=(float(centre[0]), float(centre[1])),
        angle=math.atan2(float(line[1]), float(line[0])),
    )
    _JAWS[key] = out
    return out


@dataclass(frozen=True)
class JawFit:
    """What the ``"jaw"`` rule chose for a part (`choose`).

    Attributes:
        size: the part's size the jaws close across (m).
        along: True: along the part's length (the palm turned a quarter more); False: across
            its width.
        above: the approach comes straight down onto the top; False: from the side.
        opening: the gap the jaws need (`size` + 2 `CLEARANCE`, at most `Jaws.opening`).
        margin: `Jaws.opening` - `size` (negative: the part is wider than the open jaws).
    """

    size: float
    along: bool
    above: bool
    opening: float
    margin: float


def choose(jaw: Jaws, part: PartGeometry) -> JawFit:
    """The ``"jaw"`` rule's choice of the size to close across and of the approach (see the
    module)."""
    stands = upright(part)
    above = not (stands and 0.5 * part.depth > jaw.tip - TOUCH)
    sizes = [(part.width, False)] + ([] if stands else [(part.length, True)])
    fits = [s for s in sizes if s[0] + 2 * CLEARANCE <= jaw.opening]
    size, along = min(fits or sizes)  # the largest margin: the narrowest size
    return JawFit(
        size=size,
        along=along,
        above=above,
        opening=min(size + 2 * CLEARANCE, jaw.opening),
        margin=jaw.opening - size,
    )


def fit_jaws(hand: Hand, grasp_type: str, part: PartGeometry | None) -> Fit:
    """The pre-shape of s* for the measured part by the jaw hands' rules (`PreShape.rule`
    "jaw", "jaw_tips" or "jaw_palm"; see the module). Without a part (depth shows too little of it):
    along the normal at p', the palm `TOUCH` before the surface."""
    pre = hand.preshape(grasp_type)
    jaw = jaws(hand, grasp_type)
    shift, side = jaw.centre
    wrap = hand.preshape("large_wrap").rule == "jaw_palm" and grasp_type != "large_wrap"
    if pre.rule == "jaw_palm" and part is not None and pre.along_x and upright(part) and wrap:
        return fit_jaws(hand, "large_wrap", part)
    if pre.rule == "jaw_palm" or part is None:
        return Fit(
            grasp_type,
            dataclasses.replace(pre, offset=TOUCH, shift=shift, side=side, top_down=False),
        )
    chosen = choose(jaw, part)
    if pre.rule == "jaw_tips" and not chosen.above and wrap:
        return fit_jaws(hand, "large_wrap", part)
    if chosen.above:
        offset = max(jaw.tip + TIP_CLEARANCE - float(part.top[2]), TOUCH)
    else:
        offset = max(jaw.middle - 0.5 * chosen.size, TOUCH)
    return Fit(
        grasp_type,
        dataclasses.replace(
            pre, offset=offset, shift=shift, side=side, top_down=chosen.above, middle=True
        ),
        (math.pi / 2 if chosen.along else 0.0) - jaw.angle,
    )
