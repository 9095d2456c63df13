"""The physics scene of a grasp-planning trial: table, one object, a camera and a hand.

One MuJoCo model serves both the picture and the physics, so a rendered RGB-D frame and the scene the
planner acts in agree exactly: the object has its real size and mass from `gtd.objects`, the camera
is a `gtd.camera.Camera` (the synthetic renderer's pinhole conventions: MuJoCo's square-pixel camera
with vertical field of view `fovy`), and depth is the z distance along the optical axis in metres.

Contact settings follow docs/design.md section 9: elliptic friction cones, `impratio` 10, and the object's
friction wins every contact through `geom_priority` (MuJoCo otherwise takes the larger friction of a
pair). The hand waits out of view until an attempt places it.

The trial's camera (`trial_camera`) looks at the table from `distance`, `azimuth` and `elevation`
(degrees, as `mjvCamera`). Image coordinates are (x, y) = (column, row); `Camera.backproject` maps
them with depth to world points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from gtd.camera import Camera
from gtd.objects import ObjectSpec, object_assets_xml, object_body_xml, part_grasp_bits
from gtd.offscreen import OffscreenRenderer, masks_from_geom_ids
from sim_check.grasp.hands import Hand, hand_spec

TIMESTEP = 0.002
PARK = (0.0, 0.0, 1.5)
"""Where the hand waits (world, m): above the camera, so it never shows in the trial's frame."""
TABLE_HALF = (0.8, 0.8, 0.02)


def trial_camera(*, width: int = 640, height: int = 480, fovy: float = 45.0) -> Camera:
    """The trial's camera: 0.5 m from a point 4 cm above the table centre, looking along -x and
    50 degrees down (`Camera.orbit` with azimuth 180, elevation -50)."""
    return Camera.orbit(
        (0.0, 0.0, 0.04),
        distance=0.5,
        azimuth=180.0,
        elevation=-50.0,
        fovy=fovy,
        width=width,
        height=height,
    )


@dataclass(frozen=True)
class Light:
    """The scene's light: one directional-cone light at `pos` (m) aimed at the table centre with
    grey `diffuse`, and the headlight's grey `ambient`."""

    pos: tuple[float, float, float] = (0.3, 0.3, 1.2)
    diffuse: float = 0.6
    ambient: float = 0.35

    def mjcf(self) -> tuple[str, str]:
        """The headlight's and the light's MJCF elements."""
        if self == Light():  # the fixed scene's own text, so its renders stay what they were
            return (
                '<headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>',
                '<light pos="0.3 0.3 1.2" dir="-0.3 -0.3 -1" diffuse="0.6 0.6 0.6" '
                'castshadow="false"/>',
            )
        a, g = (f"{v:.4f} {v:.4f} {v:.4f}" for v in (self.ambient, self.diffuse))
        pos = " ".join(f"{v:.4f}" for v in self.pos)
        aim = " ".join(f"{-v:.4f}" for v in self.pos)
        return (
            f'<headlight ambient="{a}" diffuse="0.5 0.5 0.5"/>',
            f'<light pos="{pos}" dir="{aim}" diffuse="{g}" castshadow="false"/>',
        )


Clutter = tuple[tuple[ObjectSpec, tuple[float, float], float], ...]
"""Other objects of a cluttered trial: (spec, (x, y), yaw) each."""


def _yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def _scene_xml(
    obj: ObjectSpec,
    *,
    xy: tuple[float, float],
    yaw: float,
    camera: Camera,
    others: Clutter = (),
    light: Light | None = None,
) -> str:
    headlight, lamp = (light or Light()).mjcf()
    assets = object_assets_xml([obj, *(o[0] for o in others)])
    body = object_body_xml(obj, name="object", pos=(xy[0], xy[1], 0.0), quat=_yaw_quat(yaw))
    for i, (spec, oxy, oyaw) in enumerate(others):
        body += "\n" + object_body_xml(
            spec, name=f"other{i}", pos=(oxy[0], oxy[1], 0.0), quat=_yaw_quat(oyaw)
        )
    tx, ty, tz = TABLE_HALF
    return f"""
<mujoco model="grasp_scene">
  <option timestep="{TIMESTEP}" impratio="10" cone="elliptic" integrator="implicitfast"/>
  <visual>
    <global offwidth="{camera.width}" offheight="{camera.height}"/>
    <quality shadowsize="0" offsamples="0"/>
    {headlight}
  </visual>
  <asset>
    <material name="table" rgba="0.62 0.6 0.56 1"/>
    {assets}
  </asset>
  <worldbody>
    {lamp}
    <geom name="table" type="box" size="{tx} {ty} {tz}" pos="0 0 {-tz}" material="table" friction="0.5 0.005 0.0001"/>
    {camera.mjcf(name="cam")}
    {body}
  </worldbody>
</mujoco>
"""


class TrialScene:
    """A compiled trial scene with its bookkeeping; `reset()` returns it to the settled start.

    Attributes:
        model, data: MuJoCo model and data.
        hand: the hand; its names carry the prefix `hand/`.
        obj: the object spec.
        camera: the camera of the frame.
        object_body: body id of the object.
        object_geoms: (G,) geom ids of the object's parts, in `obj.parts` order.
        light: the light (`Light`; None: the fixed one).
        others: the clutter objects around it, (spec, (x, y), yaw) each (bodies `other0`, ...;
            `--clutter`): the object is the target, the others must stay on the table.
        any_target: `--target none`: an attempt may lift any one object (`set_focus`).
        bodies: (K,) body ids of the target and the clutter objects.
        body_geoms: per body of `bodies`, its geom ids in part order.
        focus: the index in `bodies` of the object in focus (`set_focus`; 0 the target).
        occluded: `--occlusion`: the part of the target's pixels the others hide
            (`sim_check.occlusion.covered_fraction`); None when not measured.
        other_bodies: (K-1,) body ids of the clutter objects.
        other_geoms: per clutter object, its geom ids in part order.
        geom_finger: (ngeom,) int, finger index of each geom (-2 palm, -1 not the hand).
        finger_actuators: per finger, (A,) actuator ids of its closing actuators.
    """

    def __init__(
        self,
        hand: Hand,
        obj: ObjectSpec,
        *,
        xy: tuple[float, float] = (0.0, 0.0),
        yaw: float = 0.0,
        camera: Camera | None = None,
        settle_s: float = 0.3,
        others: Clutter = (),
        light: Light | None = None,
        any_target: bool = False,
    ) -> None:
        self.hand = hand
        self.any_target = any_target
        self.occluded: float | None = None
        self.obj = obj
        self.camera = camera or trial_camera()
        self.placement = (float(xy[0]), float(xy[1]), float(yaw))
        self.others = tuple(others)
        self.light = light or Light()
        spec = mujoco.MjSpec.from_string(
            _scene_xml(obj, xy=xy, yaw=yaw, camera=self.camera, others=self.others, light=light)
        )
        bodies = ["object", *(f"other{i}" for i in range(len(self.others)))]
        for body in bodies:
            for g in spec.body(body).geoms:  # the parts, and the collision pieces of mesh parts
                g.priority = 1  # the object's friction governs its contacts
                g.condim = 4  # torsional friction: soft fingertips can hold against twisting
        frame = spec.worldbody.add_frame(pos=list(PARK))
        spec.attach(hand_spec(hand), prefix="hand/", frame=frame)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.object_body = m.body("object").id
        self.object_geoms = np.array([m.geom(f"object/{p.name}").id for p in obj.parts])
        self.other_bodies = np.array(
            [m.body(f"other{i}").id for i in range(len(self.others))], dtype=np.int64
        )
        self.other_geoms = [
            np.array([m.geom(f"other{i}/{p.name}").id for p in o[0].parts])
            for i, o in enumerate(self.others)
        ]
        self.table_geom = m.geom("table").id
        self._is_object = np.zeros(m.ngeom, dtype=bool)
        self._is_object[m.geom_bodyid == self.object_body] = True  # mesh parts: their pieces
        self.bodies = np.array([self.object_body, *self.other_bodies], dtype=np.int64)
        self.body_geoms = [self.object_geoms, *self.other_geoms]
        self.focus = 0
        self.mocap = int(m.body_mocapid[m.body("hand/mocap").id])
        root = m.body(f"hand/{hand.root_body}").id
        self.root_qpos = int(m.jnt_qposadr[m.body_jntadr[root]])
        self.root_dof = int(m.jnt_dofadr[m.body_jntadr[root]])
        self.geom_finger = np.full(m.ngeom, -1, dtype=np.int64)
        hand_bodies = [b for b in range(m.nbody) if m.body(b).name.startswith("hand/")]
        for g in range(m.ngeom):
            if m.geom_bodyid[g] in hand_bodies and m.geom_contype[g]:
                self.geom_finger[g] = -2
        for i, f in enumerate(hand.fingers):
            for bname in f.bodies:
                self._mark_body(m.body(f"hand/{bname}").id, i)
        self.finger_actuators = [
            np.array([m.actuator(f"hand/{a}").id for a in f.actuators]) for f in hand.fingers
        ]
        # palm site pose in the root body frame (rigid: the base joint is the only one above it)
        mujoco.mj_forward(m, self.data)
        site = m.site("hand/palm_centre").id
        r_root = self.data.xmat[root].reshape(3, 3)
        r_site = self.data.site_xmat[site].reshape(3, 3)
        self._palm_rot = r_root.T @ r_site
        self._palm_pos = r_root.T @ (self.data.site_xpos[site] - self.data.xpos[root])
        self._settle(settle_s)

    def _mark_body(self, body: int, finger: int) -> None:
        m = self.model
        for g in range(m.ngeom):
            if m.geom_bodyid[g] == body and m.geom_contype[g]:
                self.geom_finger[g] = finger

    def _settle(self, seconds: float) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        self.set_ctrl_open("power")
        for _ in range(int(seconds / m.opt.timestep)):
            mujoco.mj_step(m, d)
        d.qvel[:] = 0
        self._qpos0 = d.qpos.copy()
        self.object_pos0 = d.xpos[self.object_body].copy()
        self.other_pos0 = d.xpos[self.other_bodies].copy()
        self._bodies_pos0 = d.xpos[self.bodies].copy()

    def set_focus(self, index: int) -> None:
        """Make object `index` of `bodies` (0 the target, i the clutter object i - 1) the one
        attempts hold and test (`object_body`, `object_geoms`, `contacts`, the push tests), the
        rest `other_bodies`, until the next `reset()`, which returns to the target. With
        `--target none` an attempt judges whichever object its hand holds."""
        self.focus = int(index)
        self.object_body = int(self.bodies[index])
        self.object_geoms = self.body_geoms[index]
        self.other_bodies = np.delete(self.bodies, index)
        self._is_object = self.model.geom_bodyid == self.object_body
        self.object_pos0 = self._bodies_pos0[index].copy()
        self.other_pos0 = np.delete(self._bodies_pos0, index, axis=0)

    def held_index(self) -> int:
        """The index in `bodies` of the object the hand presses hardest now (0 when it touches
        none): the one a `--target none` attempt holds."""
        d = self.data
        if d.ncon == 0:
            return 0
        con = d.contact
        body = self.model.geom_bodyid[con.geom]  # (ncon, 2)
        hand = self.geom_finger[con.geom] != -1
        adr = con.efc_address
        force = np.where(adr >= 0, d.efc_force[np.maximum(adr, 0)], 0.0)
        totals = np.zeros(len(self.bodies))
        for i, b in enumerate(self.bodies):
            touch = ((body[:, 0] == b) & hand[:, 1]) | ((body[:, 1] == b) & hand[:, 0])
            totals[i] = force[touch].sum()
        return int(totals.argmax()) if totals.max() > 0 else 0

    def others_rise(self) -> float:
        """Largest rise (m) of a clutter object above its settled start (0 without clutter)."""
        if not len(self.other_bodies):
            return 0.0
        return float((self.data.xpos[self.other_bodies, 2] - self.other_pos0[:, 2]).max())

    def reset(self) -> None:
        """Back to the settled start: object at rest on the table, the hand parked and open;
        the target in focus (`set_focus`)."""
        m, d = self.model, self.data
        if self.focus:
            self.set_focus(0)
        mujoco.mj_resetData(m, d)
        d.qpos[:] = self._qpos0
        d.mocap_pos[self.mocap] = PARK
        d.mocap_quat[self.mocap] = (1, 0, 0, 0)
        self.set_ctrl_open("power")
        mujoco.mj_forward(m, d)

    def set_ctrl_open(
        self, grasp_type: str, ctrl: tuple[tuple[str, float], ...] | None = None
    ) -> None:
        """Put every actuator at the grasp type's open pre-shape, or at `ctrl` when given."""
        for name, value in ctrl if ctrl is not None else self.hand.preshape(grasp_type).ctrl:
            self.data.ctrl[self.model.actuator(f"hand/{name}").id] = value

    def root_pose_for_palm(self, pos: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Root body pose (position (3,), quaternion (4,) w-first) that puts the palm site at
        `pos` with orientation `rot` (3, 3)."""
        r_root = rot @ self._palm_rot.T
        p_root = pos - r_root @ self._palm_pos
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(r_root).ravel())
        return p_root, quat

    def place_hand(self, pos: np.ndarray, rot: np.ndarray) -> None:
        """Teleport the hand (base and mocap) so the palm site is at `pos`, `rot`; zero its velocity."""
        p, q = self.root_pose_for_palm(np.asarray(pos, float), np.asarray(rot, float))
        d = self.data
        d.qpos[self.root_qpos : self.root_qpos + 3] = p
        d.qpos[self.root_qpos + 3 : self.root_qpos + 7] = q
        d.qvel[self.root_dof : self.root_dof + 6] = 0
        d.mocap_pos[self.mocap] = p
        d.mocap_quat[self.mocap] = q
        mujoco.mj_forward(self.model, d)

    def move_mocap(self, pos: np.ndarray, rot: np.ndarray) -> None:
        """Command the base (through the weld) to put the palm at `pos`, `rot`."""
        p, q = self.root_pose_for_palm(np.asarray(pos, float), np.asarray(rot, float))
        self.data.mocap_pos[self.mocap] = p
        self.data.mocap_quat[self.mocap] = q

    def palm_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Current palm site position (3,) and rotation (3, 3)."""
        site = self.model.site("hand/palm_centre").id
        return self.data.site_xpos[site].copy(), self.data.site_xmat[site].reshape(3, 3).copy()

    def contacts(self) -> dict[str, Any]:
        """Current contacts of the object.

        Returns:
            dict with `points` (N, 3) and `normals` (N, 3) of hand-object contacts (normals point
            into the object), `forces` (N,) normal forces (N), `finger` (N,) finger index (-2 palm),
            `finger_force` (F,) summed normal force per finger, and `table` (float) the normal
            force between object and table.
        """
        d = self.data
        n_fingers = len(self.hand.fingers)
        if d.ncon == 0:
            return {
                "points": np.zeros((0, 3)),
                "normals": np.zeros((0, 3)),
                "forces": np.zeros(0),
                "finger": np.zeros(0, dtype=np.int64),
                "finger_force": np.zeros(n_fingers),
                "table": 0.0,
            }
        # vectorised over the contact arrays: this runs every simulation step of an attempt
        con = d.contact
        g1, g2 = con.geom1, con.geom2
        in1, in2 = self._is_object[g1], self._is_object[g2]
        keep = in1 != in2
        other = np.where(in1, g2, g1)
        sign = np.where(in1, 1.0, -1.0)
        # the normal force of a contact (what `mj_contactForce` gives for elliptic cones: the
        # first constraint row, in the contact frame); excluded contacts carry none
        adr = con.efc_address
        normal_force = np.where(adr >= 0, d.efc_force[np.maximum(adr, 0)], 0.0)
        on_table = keep & (other == self.table_geom)
        table = float(normal_force[on_table].sum())
        fingers = self.geom_finger[other]
        hand = keep & ~on_table & (fingers != -1)
        finger = fingers[hand].astype(np.int64)
        forces = normal_force[hand].astype(np.float64)
        # the contact frame's x axis points from geom1 to geom2; we want into the object
        normals = -sign[hand, None] * con.frame[hand, :3]
        per_finger = np.bincount(finger[finger >= 0], forces[finger >= 0], minlength=n_fingers)
        return {
            "points": con.pos[hand].astype(np.float64).reshape(-1, 3),
            "normals": normals.astype(np.float64).reshape(-1, 3),
            "forces": forces,
            "finger": finger,
            "finger_force": per_finger[:n_fingers].astype(np.float64),
            "table": table,
        }

    def finger_forces(self) -> np.ndarray:
        """Summed hand-object normal force per finger (F,), as `contacts()["finger_force"]`, with
        less work (the closing loop asks every step)."""
        d = self.data
        n_fingers = len(self.hand.fingers)
        if d.ncon == 0:
            return np.zeros(n_fingers)
        geom = d.contact.geom
        in_obj = self._is_object[geom]
        keep = in_obj[:, 0] != in_obj[:, 1]
        if not keep.any():
            return np.zeros(n_fingers)
        other = np.where(in_obj[keep, 0], geom[keep, 1], geom[keep, 0])
        finger = self.geom_finger[other]
        adr = d.contact.efc_address[keep]
        force = np.where(adr >= 0, d.efc_force[np.maximum(adr, 0)], 0.0)
        sel = finger >= 0
        return np.bincount(finger[sel], force[sel], minlength=n_fingers)[:n_fingers]

    def object_pos(self) -> np.ndarray:
        """Current world position (3,) of the object body."""
        return self.data.xpos[self.object_body].copy()

    def state_key(self) -> tuple[float, ...]:
        """The settled start (object pose) as a tuple, to check two planners share a scene."""
        adr = int(self.model.jnt_qposadr[self.model.body_jntadr[self.object_body]])
        return tuple(np.round(self._qpos0[adr : adr + 7], 9).tolist())


@dataclass(frozen=True)
class Frame:
    """A trial's rendered frame, what perception sees and the planner's depth comes from.

    Attributes:
        image: (H, W, 3) uint8 RGB.
        depth: (H, W) float32 metres along the optical axis (0 where nothing was hit).
        geom: (H, W) int32 geom id per pixel (-1: none): the ground truth of the oracle.
    """

    image: np.ndarray
    depth: np.ndarray
    geom: np.ndarray


class TrialRenderer:
    """Offscreen RGB, depth and segmentation of a scene from its camera.

    The renderer's own `gtd.offscreen.OffscreenRenderer` (EGL or OSMesa, chosen and probed there)
    draws the scene's camera, which is the model's camera 0.
    """

    def __init__(self, scene: TrialScene) -> None:
        if scene.model.camera("cam").id != 0:
            raise ValueError("the scene camera must be the model's camera 0")
        self.scene = scene
        cam = scene.camera
        self._renderer = OffscreenRenderer(scene.model, width=cam.width, height=cam.height)

    def close(self) -> None:
        """Free the GL context."""
        self._renderer.close()

    def render(self) -> dict[str, np.ndarray]:
        """Render the scene's current state.

        Returns:
            dict with `image` (H, W, 3) uint8 RGB, `depth` (H, W) float32 metres along the optical
            axis (0 where nothing was hit) and `geom` (H, W) int32 geom id per pixel (-1: none).
        """
        image, depth, geom = self._renderer.render(self.scene.data)
        return {"image": image, "depth": depth, "geom": geom}

    def frame(self) -> Frame:
        """The scene's current state as a `Frame`."""
        return Frame(**self.render())

    def render_state(self, state: np.ndarray) -> np.ndarray:
        """The RGB image (H, W, 3) uint8 of a kept physics state (`mujoco.mj_getState` with
        `mjSTATE_INTEGRATION`, e.g. `AttemptResult.phase_states`); the scene is left in it."""
        m, d = self.scene.model, self.scene.data
        mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(m, d)
        return self.render()["image"]


def start_frame(scene: TrialScene) -> dict[str, np.ndarray]:
    """Reset `scene` to its settled start and render the trial's frame (`TrialRenderer.render`),
    with a renderer opened and closed for it."""
    renderer = TrialRenderer(scene)
    try:
        scene.reset()
        return renderer.render()
    finally:
        renderer.close()


def oracle_masks(geom: np.ndarray, scene: TrialScene) -> np.ndarray:
    """Ground-truth grasp-type masks of the object from a segmentation frame.

    Args:
        geom: (H, W) int32 geom id per pixel, as `TrialRenderer.render()["geom"]`.
        scene: the scene it was rendered from.

    Returns:
        (6, H, W) bool, channel k true on the parts that afford grasp type k, of the object and
        of any clutter objects (what a perfect network would see).
    """
    bits = np.zeros(scene.model.ngeom, dtype=np.uint8)
    objects = [(scene.obj, scene.object_geoms)]
    objects += [(o[0], g) for o, g in zip(scene.others, scene.other_geoms, strict=True)]
    for spec, geoms in objects:
        part_bits = part_grasp_bits(spec)
        for part, gid in zip(spec.parts, geoms, strict=True):
            bits[gid] = part_bits[part.name]
    return masks_from_geom_ids(geom, bits)
