"""Robot hands for the grasp-planning checks: the Shadow hand, a Barrett-like hand, a parallel gripper.

Each hand is a MuJoCo model rooted at its palm: the root body has a free joint welded to a mocap body
(a stiff 6-DoF base that the planner drives), and every hand body has gravity compensation, so only
the fingers and the weld act on the object. The Shadow hand is the real Shadow Dexterous Hand model
that the `gymnasium-robotics` wheel ships (loaded by file path; the package is never imported, so
none of its registration side effects run). The Barrett-like hand and the gripper are our own MJCF
under `sim_check/grasp/assets/`.

Palm frame convention (the site `palm_centre` of every hand, the palm contact point: the centre of
the palm's contact surface, from which pre-grasp offsets are measured): z is the palm normal pointing
out of the palm towards the object (the approach direction), the fingers close in the x-z plane, so
a cylinder to be wrapped lies along y.

The per-hand table of which fingers each grasp type uses follows `gtd.taxonomy` (the taxonomy names
thumb, index, middle, ring, little; each hand maps them to its own fingers) and each grasp type has
a pre-shape: the open pose of every actuator and the palm offset d of the pre-grasp.
"""

from __future__ import annotations

import dataclasses
import importlib.util
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, Literal

import mujoco
import numpy as np

from gtd.errors import GtdError
from gtd.taxonomy import GRASP_TYPES, TAXONOMY, class_index

ASSETS = Path(__file__).resolve().parent / "assets"
HAND_NAMES: tuple[str, ...] = ("shadow", "barrett", "gripper")


class HandError(GtdError, RuntimeError):
    """A hand model cannot be found or built (e.g. the gymnasium-robotics wheel is missing)."""


@dataclass(frozen=True)
class Finger:
    """One finger: the actuators that close it and the bodies whose contacts count as its own.

    Attributes:
        name: the hand's name for the finger.
        actuators: names of the actuators that flex it (abduction/spread is part of the pre-shape).
        closed: ctrl value of each of those actuators at full closure.
        bodies: bodies of the finger (contacts on their geoms are this finger's contacts).
    """

    name: str
    actuators: tuple[str, ...]
    closed: tuple[float, ...]
    bodies: tuple[str, ...]


@dataclass(frozen=True)
class PreShape:
    """How a hand forms one grasp type.

    Attributes:
        fingers: names of the hand's fingers that close (from the taxonomy's fingers).
        ctrl: open pose, (actuator name, ctrl) for every actuator of the hand.
        offset: palm distance d (m) of the palm contact point from the surface point at the
            pre-grasp, along the normal.
            Negative: the approach is meant to end on the touch (it stops early on a firm one,
            `AttemptConfig.stop_force`), with the palm pressed onto the object.
        shift: where on the palm the pre-shape closes on an object: metres along the palm's x
            (towards the fingers) from the palm contact point; the pre-grasp puts that spot, not
            the palm centre, in front of the surface point.
        side: and metres along the palm's y (negative: towards the Shadow thumb, at -y).
        along_x: the part lies along the palm's x (the Barrett-like small wrap: along the
            fingers, f3 pressing it against them) instead of along y (wrapped, between the
            Shadow thumb and fingers, or between a gripper's jaws).
        top_down: the approach comes straight down onto the top of the whole part
            (`sim_check.vision.analysis.part_mask`, `region_top`) instead of along the normal at
            p': for fingers that hang below the palm, or jaws, that straddle a part from above.
        middle: a grasp that takes its part at the middle: p' (from above: the part's top) moves
            along the palm's y (a wrap's: the part's axis) to the middle of the part
            (`sim_check.grasp.ours.pregrasp`); False: p' as it is.
        centred: a grasp from above (`top_down`) aims at the middle of the part's footprint:
            the part's top moves along the palm's x and y to the middle of the extent of the
            part's points along each (`sim_check.grasp.geometry.footprint_move`), so that the
            grip passes near the part's centre of mass and a push turns it less; False: the
            centre of the part's highest points.
        slide: where the palm would reach into the table, the pre-grasp first moves straight up
            by up to this much (m) before it is tilted (`sim_check.grasp.ours.clear_pregrasp`;
            for a wrap along an upright part, which still lies in the hand a little higher up).
        squeeze: extra closure after contact in radians on every closing actuator (MuJoCo
            clips it at the actuator's range), for pre-shapes whose open pose is already
            flexed, where a fraction of the closing range is little; None: the hand's
            `Hand.squeeze` fraction.
        rule: "top", "wrap", "tips" (the Shadow hand's rules, `sim_check.grasp.preshapes`) or
            "jaw", "jaw_tips", "jaw_palm" (the jaw hands' rules, `sim_check.grasp.jaw_rules`):
            `offset`, `shift` and `side` are not this pre-shape's own but follow from the
            measured part and the hand's forward kinematics at `ctrl`
            (`sim_check.grasp.preshapes.fit_preshape`); None: as given.
        opposed: for rule "top": open poses with the thumb opposed to the closing fingers'
            middle, from the narrowest opening to the widest; the rule takes the first that a
            part lower than half the palm's width fits between with room to spare
            (`sim_check.grasp.preshapes.OPEN_CLEARANCE` on either side), so the fingers meet it
            side by side; empty: none.
    """

    fingers: tuple[str, ...]
    ctrl: tuple[tuple[str, float], ...]
    offset: float
    shift: float = 0.0
    side: float = 0.0
    along_x: bool = False
    top_down: bool = False
    middle: bool = False
    centred: bool = False
    slide: float = 0.0
    squeeze: float | None = None
    rule: Literal["top", "wrap", "tips", "jaw", "jaw_tips", "jaw_palm"] | None = None
    opposed: tuple[tuple[tuple[str, float], ...], ...] = ()


@dataclass(frozen=True)
class Hand:
    """A hand model with its finger table and pre-shapes.

    Attributes:
        name: one of `HAND_NAMES`.
        fingers: all fingers.
        finger_map: taxonomy finger name -> this hand's finger name.
        preshapes: grasp type name -> pre-shape, for every grasp type.
        root_body: the body that carries the free joint (the hand's base).
        palm_bodies: bodies whose contacts count as palm contacts.
        force_threshold: per-finger contact normal force (N) that stops a finger while closing.
        squeeze: extra closure after contact, as a fraction of each actuator's closing range.
        source: where the model comes from (a file path).
        load: builds a fresh `mujoco.MjSpec` of the bare hand (root body at the world origin, the
            site `palm_centre` present).
        palm_width: width (m) of the palm across the fingers (0: not used by its rules).
    """

    name: str
    fingers: tuple[Finger, ...]
    finger_map: Mapping[str, str]
    preshapes: Mapping[str, PreShape]
    root_body: str
    palm_bodies: tuple[str, ...]
    force_threshold: float
    squeeze: float
    source: str
    load: Callable[[], mujoco.MjSpec]
    palm_width: float = 0.0

    def finger(self, name: str) -> Finger:
        """The finger called `name`."""
        for f in self.fingers:
            if f.name == name:
                return f
        raise KeyError(f"hand {self.name!r} has no finger {name!r}")

    def preshape(self, grasp_type: str) -> PreShape:
        """The pre-shape of a grasp type (raises ValueError listing the types if unknown)."""
        class_index(grasp_type)
        return self.preshapes[grasp_type]


def _closing(
    finger_map: Mapping[str, str], fingers: tuple[Finger, ...], grasp_type: str
) -> tuple[str, ...]:
    wanted = {finger_map[f] for f in TAXONOMY[class_index(grasp_type)].fingers}
    return tuple(f.name for f in fingers if f.name in wanted)


def fingers_for(hand: Hand, grasp_type: str) -> tuple[str, ...]:
    """Hand fingers that close for a grasp type, from the taxonomy's fingers.

    Args:
        hand: the hand.
        grasp_type: a name from `gtd.taxonomy.GRASP_TYPES`.

    Returns:
        The hand's finger names in the hand's finger order, without repeats.
    """
    return _closing(hand.finger_map, hand.fingers, grasp_type)


def finger_table(hand: Hand) -> dict[str, tuple[str, ...]]:
    """The per-hand table: grasp type -> fingers that close (for documentation and checks)."""
    return {t: fingers_for(hand, t) for t in GRASP_TYPES}


# ---------------------------------------------------------------------------------------------
# Shadow hand (gymnasium-robotics' Shadow Dexterous Hand E-series MJCF)


def shadow_asset_dir() -> Path:
    """Folder of the Shadow hand MJCF inside the installed gymnasium-robotics wheel.

    Uses `importlib.util.find_spec`, which locates the package without executing its `__init__`
    (that one registers gymnasium environments and imports gymnasium).

    Raises:
        HandError: if the wheel is not installed or has no hand assets.
    """
    spec = importlib.util.find_spec("gymnasium_robotics")
    if spec is None or not spec.submodule_search_locations:
        raise HandError(
            "the Shadow hand model comes from the gymnasium-robotics wheel: pip install gymnasium-robotics"
        )
    folder = Path(next(iter(spec.submodule_search_locations))) / "envs" / "assets" / "hand"
    if not (folder / "reach.xml").is_file():
        raise HandError(
            f"{folder}: no reach.xml; the gymnasium-robotics wheel lacks the hand assets"
        )
    return folder


_P = "robot0:"
SHADOW_PALM_CONTACT = (0.0, -0.0111, 0.038)
"""The Shadow palm's contact point in the palm body frame: the centre of the palm's contact surface,
the face y = -0.0111 of its collision boxes (C_palm0, C_palm1 and the little-finger metacarpal span
x -0.043..0.043 and z -0.011..0.087 from wrist to knuckles)."""
_SHADOW_CLOSING_SHIFT = 0.05
_SHADOW_PALM_WIDTH = 0.086  # the palm's collision boxes, across the fingers (see above)
_SHADOW_PALM_SITE_QUAT = np.empty(4)
# palm body frame: fingers extend along +z and curl towards -y (the palm face is at y = -0.0111);
# the palm site has x = body z (along the fingers), y = -body x, z = -body y (out of the palm).
mujoco.mju_mat2Quat(
    _SHADOW_PALM_SITE_QUAT, np.array([[0, -1, 0], [0, 0, -1], [1, 0, 0]], dtype=np.float64).ravel()
)


def _load_shadow() -> mujoco.MjSpec:
    folder = shadow_asset_dir()
    spec = mujoco.MjSpec.from_file(str(folder / "reach.xml"))
    # the reach task's floor, targets and light are not part of the hand
    spec.delete(spec.geom("floor0"))
    spec.delete(spec.body("floor0"))
    spec.delete(spec.light("light0"))
    # the base is the palm: the two wrist joints (with their tendons, actuators, sensors) go
    for side in ("WRJ1r", "WRJ1l", "WRJ0u", "WRJ0d"):
        spec.delete(spec.tendon(f"{_P}T_{side}"))
    for j in ("WRJ1", "WRJ0"):
        spec.delete(spec.actuator(f"{_P}A_{j}"))
        spec.delete(spec.sensor(f"{_P}Sjp_{j}"))
        spec.delete(spec.joint(f"{_P}{j}"))
    # the forearm is a 4 kg, 30 cm mesh behind the wrist: keep it visible but out of collisions
    spec.delete(spec.geom(f"{_P}C_forearm"))
    mount = spec.body(f"{_P}hand mount")
    mount.pos = [0.0, 0.0, 0.0]
    mount.quat = [1.0, 0.0, 0.0, 0.0]
    spec.body(f"{_P}palm").add_site(
        name="palm_centre", pos=list(SHADOW_PALM_CONTACT), quat=_SHADOW_PALM_SITE_QUAT, group=3
    )
    # sizes that conflict with the scene on attach: let MuJoCo size them
    for attr in ("nuser_jnt", "nuser_site", "nuser_tendon", "nuser_actuator", "nuser_sensor"):
        setattr(spec, attr, -1)
    spec.njmax = -1
    spec.nconmax = -1
    spec.option.iterations = 100
    return spec


def _shadow_finger(
    key: str, name: str, joints: tuple[str, ...], closed: tuple[float, ...]
) -> Finger:
    bodies = {
        "TH": ("thproximal", "thmiddle", "thdistal"),
        "FF": ("ffproximal", "ffmiddle", "ffdistal"),
        "MF": ("mfproximal", "mfmiddle", "mfdistal"),
        "RF": ("rfproximal", "rfmiddle", "rfdistal"),
        "LF": ("lfproximal", "lfmiddle", "lfdistal"),
    }[key]
    return Finger(
        name, tuple(f"{_P}A_{key}{j}" for j in joints), closed, tuple(f"{_P}{b}" for b in bodies)
    )


_SHADOW_FINGERS = (
    _shadow_finger("TH", "thumb", ("J3", "J1", "J0"), (1.222, -0.5, -0.6)),
    _shadow_finger("FF", "index", ("J2", "J1"), (1.571, 1.571)),
    _shadow_finger("MF", "middle", ("J2", "J1"), (1.571, 1.571)),
    _shadow_finger("RF", "ring", ("J2", "J1"), (1.571, 1.571)),
    _shadow_finger("LF", "little", ("J2", "J1"), (1.571, 1.571)),
)


def _shadow_ctrl(**joints: float) -> tuple[tuple[str, float], ...]:
    """A full Shadow open pose: every actuator at 0 unless given (J names without the prefix)."""
    names = [
        *(f"{k}J{i}" for k in ("FF", "MF", "RF") for i in (3, 2, 1)),
        "LFJ4", "LFJ3", "LFJ2", "LFJ1",
        "THJ4", "THJ3", "THJ2", "THJ1", "THJ0",
    ]  # fmt: skip
    unknown = set(joints) - set(names)
    if unknown:
        raise ValueError(f"unknown Shadow actuators {sorted(unknown)}")
    return tuple((f"{_P}A_{n}", float(joints.get(n, 0.0))) for n in names)


_SHADOW_MAP = {f: f for f in ("thumb", "index", "middle", "ring", "little")}
_TUCK = {"J2": 1.571, "J1": 1.571}  # a finger that takes no part curls into the palm
# from above, by the rim (precision) or around a thin lying part (small wrap): the thumb turned
# away from the fingers and flexed hangs below the palm's wrist end, the fingers flexed at the
# knuckles hang below its far end, so a part as wide as the 8.5 cm tuna can fits between them
# (the opposed thumb, THJ4 > 0, ends next to the fingertips: no pose of that kind lifted the
# can; README, "Grasp planning"). Wrapped along the fingers instead (`along_x`), the lying
# banana slipped more often (development seeds 1-5: held in 29 of 35 against 35, after 10.0
# attempts against 5.3).
_RIM = _shadow_ctrl(THJ4=-0.5, THJ3=1.2, THJ1=0.5, FFJ2=1.1, MFJ2=1.1, RFJ2=1.1)
# the same fingers with the thumb opposed: its distal phalanx level with the closing fingers'
# middle across the palm, below the palm's wrist end (forward kinematics over the thumb's joint
# ranges); a low part between them meets the fingers side by side, where `_RIM`'s thumb, 8 cm to
# the side, holds it against the index alone (docs/grasping.md, "Low, wide parts"). The fingers
# flexed less at the knuckles open it wider (5.0, 6.4 and 7.8 cm between the tips).
_RIM_OPPOSED = tuple(
    _shadow_ctrl(THJ4=0.63, THJ3=1.22, THJ2=0.21, THJ1=0.26, FFJ2=f, MFJ2=f, RFJ2=f)
    for f in (1.1, 0.9, 0.7)
)


def _shadow_preshapes() -> dict[str, PreShape]:
    wrap = _shadow_ctrl(THJ4=0.5)
    post = _shadow_ctrl(THJ4=-0.25, THJ3=1.222)
    tuck = {f"{k}{j}": v for k in ("RF", "LF") for j, v in _TUCK.items()}
    tuck_mf = {f"MF{j}": v for j, v in _TUCK.items()}
    # power, pinch and tripod close around the upper palm, just below the knuckles (body z 0.095):
    # they aim that spot, 5 cm above the palm contact point, at the surface point; power ends the
    # approach on the touch, the palm pressed on (offset -1 cm). Power comes down onto the middle of
    # a lying part's footprint: along the depth normal of a rounded part the palm pressed on one
    # flank and the part slid out as it rose (docs/grasping.md, "Power grasps from above"); an
    # upright part it takes from the side (`fit_preshape`). The large wrap raises the thumb straight
    # out of the palm beside the wrist (THJ3 at its limit, THJ4 -0.25): the fingers push the part
    # towards the wrist, where the raised thumb stops it; it takes its part at the middle. Where the
    # palm goes for the large wrap and the grasps from above (precision, small wrap) follows from
    # the measured part and the hand's own kinematics (`rule`, `sim_check.grasp.preshapes`), not
    # from numbers fitted to objects. The grasps from above squeeze by an angle: from the flexed rim
    # pose a fraction of the closing range is little.
    up = _SHADOW_CLOSING_SHIFT
    pre = {
        "large_wrap": PreShape(
            (), post, 0.0, middle=True, slide=_SHADOW_PALM_WIDTH / 2, rule="wrap"
        ),
        "small_wrap": PreShape((), _RIM, 0.0, top_down=True, centred=True, squeeze=1.2, rule="top"),
        "power": PreShape((), wrap, -0.01, up, top_down=True, centred=True),
        "pinch": PreShape(
            (), _shadow_ctrl(THJ4=0.5, FFJ2=0.3, **tuck, **tuck_mf), 0.03, up, rule="tips"
        ),
        "precision": PreShape(
            (),
            _RIM,
            0.0,
            top_down=True,
            centred=True,
            squeeze=1.2,
            rule="top",
            opposed=_RIM_OPPOSED,
        ),
        "tripod": PreShape((), _shadow_ctrl(THJ4=0.5, FFJ2=0.3, MFJ2=0.3, **tuck), 0.03, up),
    }
    return _with_fingers(pre, _SHADOW_MAP, _SHADOW_FINGERS)


# ---------------------------------------------------------------------------------------------
# our MJCF hands


def _load_xml(filename: str) -> Callable[[], mujoco.MjSpec]:
    def load() -> mujoco.MjSpec:
        path = ASSETS / filename
        if not path.is_file():
            raise HandError(f"{path}: hand model missing from the installation")
        return mujoco.MjSpec.from_file(str(path))

    return load


_BARRETT_FINGERS = (
    Finger("f3", ("f3_j1", "f3_j2"), (2.4, 1.0), ("f3_prox", "f3_dist")),
    Finger("f1", ("f1_j1", "f1_j2"), (2.4, 1.0), ("f1_prox", "f1_dist")),
    Finger("f2", ("f2_j1", "f2_j2"), (2.4, 1.0), ("f2_prox", "f2_dist")),
)


# the taxonomy's thumb is f3; its other fingers fall on f1 (index) and f2
_BARRETT_MAP = {"thumb": "f3", "index": "f1", "middle": "f2", "ring": "f2", "little": "f2"}


def _barrett_ctrl(spread: float, j1: float = 0.0, j2: float = 0.3) -> tuple[tuple[str, float], ...]:
    return (
        ("f1_spread", spread),
        ("f2_spread", spread),
        *((f"{f}_j1", j1) for f in ("f1", "f2", "f3")),
        *((f"{f}_j2", j2) for f in ("f1", "f2", "f3")),
    )


def _barrett_preshapes() -> dict[str, PreShape]:
    # wraps and power open the fingers as far as their joints allow (j1 = -0.2 rad): the 12.5 cm
    # fingers point along the approach and must straddle the object, not stub into it; the palm
    # goes onto the part (`rule` "jaw_palm"). Precision types: fingertips first, opened as wide as
    # the wraps and straight (j2 = 0), so that the tips straddle a part as wide as the palm,
    # coming straight down onto the part's top (`rule` "jaw_tips"); f1 and f2 spread a little
    # (pinch: f3 against f1) or to a three-way star (tripod: 60 degrees each). Where the palm
    # goes follows from the measured part and the hand's own kinematics
    # (`sim_check.grasp.jaw_rules`).
    wide = _barrett_ctrl(0.0, -0.2)
    pre = {
        "large_wrap": PreShape((), wide, 0.0, rule="jaw_palm"),
        "small_wrap": PreShape((), wide, 0.0, along_x=True, rule="jaw_palm"),
        "power": PreShape((), wide, 0.0, rule="jaw_palm"),
        "pinch": PreShape((), _barrett_ctrl(0.5, -0.2, 0.0), 0.0, top_down=True, rule="jaw_tips"),
        "precision": PreShape(
            (), _barrett_ctrl(0.5, -0.2, 0.0), 0.0, top_down=True, rule="jaw_tips"
        ),
        "tripod": PreShape((), _barrett_ctrl(1.05, -0.2, 0.0), 0.0, top_down=True, rule="jaw_tips"),
    }
    return _with_fingers(pre, _BARRETT_MAP, _BARRETT_FINGERS)


_GRIPPER_FINGERS = (
    Finger("left", ("left",), (0.058,), ("left",)),
    Finger("right", ("right",), (0.058,), ("right",)),
)


_GRIPPER_MAP = {
    "thumb": "left",
    "index": "right",
    "middle": "right",
    "ring": "right",
    "little": "right",
}


def _gripper_preshapes() -> dict[str, PreShape]:
    # every grasp type opens the jaws fully; where they go follows from the measured part and
    # the jaws' own kinematics (`rule`, `sim_check.grasp.jaw_rules`), the same rule whatever s*
    open_ = (("left", 0.0), ("right", 0.0))
    pre = {t: PreShape((), open_, 0.0, rule="jaw") for t in GRASP_TYPES}
    return _with_fingers(pre, _GRIPPER_MAP, _GRIPPER_FINGERS)


def _with_fingers(
    pre: dict[str, PreShape], finger_map: Mapping[str, str], fingers: tuple[Finger, ...]
) -> dict[str, PreShape]:
    """Fill each pre-shape's closing fingers from the taxonomy through the hand's finger map."""
    return {
        t: dataclasses.replace(pre[t], fingers=_closing(finger_map, fingers, t))
        for t in GRASP_TYPES
    }


def _frozen(d: Mapping[str, Any]) -> Mapping[str, Any]:
    return MappingProxyType(dict(d))


def get_hand(name: str) -> Hand:
    """The hand called `name` (one of `HAND_NAMES`).

    Raises:
        ValueError: unknown name (the message lists the valid ones).
        HandError: the Shadow model's wheel is missing.
    """
    if name == "shadow":
        return Hand(
            "shadow",
            _SHADOW_FINGERS,
            _frozen(_SHADOW_MAP),
            _frozen(_shadow_preshapes()),
            root_body=f"{_P}hand mount",
            palm_bodies=(f"{_P}palm", f"{_P}lfmetacarpal"),
            force_threshold=0.5,
            squeeze=0.15,
            source=str(shadow_asset_dir() / "reach.xml"),
            load=_load_shadow,
            palm_width=_SHADOW_PALM_WIDTH,
        )
    if name == "barrett":
        return Hand(
            "barrett",
            _BARRETT_FINGERS,
            _frozen(_BARRETT_MAP),
            _frozen(_barrett_preshapes()),
            root_body="palm",
            palm_bodies=("palm", "f1_base", "f2_base"),
            force_threshold=1.0,
            squeeze=0.1,
            source=str(ASSETS / "barrett_like.xml"),
            load=_load_xml("barrett_like.xml"),
        )
    if name == "gripper":
        return Hand(
            "gripper",
            _GRIPPER_FINGERS,
            _frozen(_GRIPPER_MAP),
            _frozen(_gripper_preshapes()),
            root_body="palm",
            palm_bodies=("palm",),
            force_threshold=2.0,
            squeeze=0.15,
            source=str(ASSETS / "parallel_gripper.xml"),
            load=_load_xml("parallel_gripper.xml"),
        )
    raise ValueError(f"unknown hand {name!r}; expected one of {', '.join(HAND_NAMES)}")


def hand_spec(hand: Hand) -> mujoco.MjSpec:
    """A spec of the hand on its mocap-welded base, ready to attach to a scene.

    The root body gets a free joint and gravity compensation for every hand body; a mocap body
    `mocap` is welded to it (identity relative pose: both start at the origin).

    Returns:
        A new `mujoco.MjSpec`; names are the hand's own (the scene adds a prefix on attach).
    """
    spec = hand.load()
    root = spec.body(hand.root_body)
    if root is None:
        raise HandError(f"{hand.source}: no body {hand.root_body!r}")
    root.add_freejoint(name="base")
    for body in spec.bodies:
        if body.name != "world":
            body.gravcomp = 1.0
    spec.worldbody.add_body(name="mocap", mocap=True)
    spec.add_equality(
        type=mujoco.mjtEq.mjEQ_WELD,
        name="base_weld",
        name1="mocap",
        name2=hand.root_body,
        objtype=mujoco.mjtObj.mjOBJ_BODY,
        data=[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0],
        solref=[0.005, 1.0],
    )
    return spec
