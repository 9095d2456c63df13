"""Check objects in MuJoCo: drop each onto a table, see whether it stands, and draw a contact sheet.

`gtd-data objects FILE --out DIR` runs this on an object file. Every object stands alone on its own
patch of one table (1 m apart, so none touches or shows behind another), is let go 5 mm above it and settles for
`settle_s` seconds with the grasp trial's contact settings (elliptic cones, `impratio` 10,
condim 4). It stands when it then rests (speed under 1 cm/s) tilted less than `MAX_TILT_DEG` from
its file pose and within 2 cm of where it was let go: a file whose object falls over, rolls away
or sinks has a wrong pose, scale or mesh.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import mujoco
import numpy as np

from gtd.camera import Camera
from gtd.objects import ObjectSpec, object_assets_xml, object_body_xml, object_bounds

MAX_TILT_DEG = 10.0
MAX_DRIFT = 0.02
MAX_SPEED = 0.01
DROP = 0.005
SPACING = 1.0


@dataclass(frozen=True)
class StandResult:
    """How one object settled.

    Attributes:
        name: the object.
        size_cm: (3,) extents x, y, z in centimetres (object frame).
        mass: kg.
        contact: per mesh part, where its collision pieces came from; "" for primitives only.
        tilt_deg: angle between its settled z axis and the world's.
        drift_cm: horizontal distance from where it was let go.
        speed: m/s at the end.
        stands: tilt, drift and speed within the limits.
    """

    name: str
    size_cm: tuple[float, float, float]
    mass: float
    contact: str
    tilt_deg: float
    drift_cm: float
    speed: float
    stands: bool


def _grid(n: int) -> list[tuple[float, float]]:
    cols = max(1, math.ceil(math.sqrt(n)))
    return [(SPACING * (i % cols), SPACING * (i // cols)) for i in range(n)]


def scene_xml(specs: Sequence[ObjectSpec], *, width: int = 240, height: int = 240) -> str:
    """MJCF of a table (a plane) with every object at its grid spot, let go `DROP` above it."""
    bodies = "\n".join(
        object_body_xml(s, name=f"obj{i}", pos=(x, y, DROP))
        for i, (s, (x, y)) in enumerate(zip(specs, _grid(len(specs)), strict=True))
    )
    return f"""<mujoco model="object_check">
  <option timestep="0.002" impratio="10" cone="elliptic" integrator="implicitfast"/>
  <visual>
    <global offwidth="{width}" offheight="{height}"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.8 0.76" rgb2="0.72 0.7 0.66" width="64" height="64"/>
    <material name="table" texture="grid" texrepeat="100 100"/>
{object_assets_xml(specs)}
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" diffuse="0.5 0.5 0.5" directional="true" castshadow="false"/>
    <camera name="cam" pos="0 -1 1" xyaxes="1 0 0 0 0.7 0.7"/>
    <geom name="table" type="plane" size="10 10 0.1" material="table" friction="0.5 0.005 0.0001"/>
{bodies}
  </worldbody>
</mujoco>
"""


def _settle(specs: Sequence[ObjectSpec], settle_s: float) -> tuple[mujoco.MjModel, mujoco.MjData]:
    spec = mujoco.MjSpec.from_string(scene_xml(specs))
    for i in range(len(specs)):
        for g in spec.body(f"obj{i}").geoms:
            g.priority = 1
            g.condim = 4
    model = spec.compile()
    data = mujoco.MjData(model)
    for _ in range(round(settle_s / model.opt.timestep)):
        mujoco.mj_step(model, data)
    return model, data


def stand_results(
    specs: Sequence[ObjectSpec], model: mujoco.MjModel, data: mujoco.MjData
) -> list[StandResult]:
    """The settled state of every object of `scene_xml` (see `StandResult`)."""
    out = []
    for i, (s, (x, y)) in enumerate(zip(specs, _grid(len(specs)), strict=True)):
        body = model.body(f"obj{i}").id
        z_axis = data.xmat[body].reshape(3, 3)[:, 2]
        tilt = math.degrees(math.acos(float(np.clip(z_axis[2], -1.0, 1.0))))
        drift = float(np.hypot(data.xpos[body, 0] - x, data.xpos[body, 1] - y))
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
        speed = float(np.linalg.norm(vel[3:]))
        lo, hi = object_bounds(s)
        contact = ", ".join(
            f"{p.name}: {p.mesh.contact} ({len(p.mesh.pieces)})" for p in s.parts if p.mesh
        )
        stands = tilt < MAX_TILT_DEG and drift < MAX_DRIFT and speed < MAX_SPEED
        size = tuple(float(v) for v in np.round((hi - lo) * 100, 1))
        out.append(StandResult(s.name, size, s.mass, contact, tilt, drift * 100, speed, stands))  # type: ignore[arg-type]
    return out


def contact_sheet(
    specs: Sequence[ObjectSpec],
    model: mujoco.MjModel,
    data: mujoco.MjData,
    results: Sequence[StandResult],
    *,
    tile: int = 240,
) -> np.ndarray:
    """One picture of every settled object, its name, size and verdict below it.

    Returns:
        (H, W, 3) uint8 RGB, tiles of `tile` x `tile` pixels plus a caption, 6 a row.
    """
    from gtd.offscreen import OffscreenRenderer

    tiles = []
    groups = model.geom_group.copy()
    bodies = [model.body(f"obj{i}").id for i in range(len(specs))]
    with OffscreenRenderer(model, width=tile, height=tile) as renderer:
        for i, (s, r) in enumerate(zip(specs, results, strict=True)):
            body = bodies[i]
            others = np.isin(model.geom_bodyid, bodies) & (model.geom_bodyid != body)
            model.geom_group[:] = np.where(others, 5, groups)  # group 5 is not drawn
            lo, hi = object_bounds(s)
            centre = data.xpos[body] + np.array([0.0, 0.0, (hi[2] - lo[2]) / 2])
            reach = float(np.linalg.norm(hi - lo))
            cam = Camera.orbit(
                (float(centre[0]), float(centre[1]), float(centre[2])),
                distance=max(0.12, 1.6 * reach),
                azimuth=120.0,
                elevation=-30.0,
                width=tile,
                height=tile,
            )
            model.cam_pos[0] = cam.pos
            model.cam_quat[0] = cam.quat
            model.cam_fovy[0] = cam.fovy
            mujoco.mj_camlight(model, data)  # the camera's world pose from the new model values
            image, _, _ = renderer.render(data)
            caption = np.full((44, tile, 3), 255, np.uint8)
            colour = (0, 110, 0) if r.stands else (200, 0, 0)
            size = " x ".join(f"{v:g}" for v in r.size_cm)
            cv2.putText(caption, s.name, (4, 17), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1)
            verdict = f"{size} cm, {'stands' if r.stands else 'falls'}"
            cv2.putText(caption, verdict, (4, 37), cv2.FONT_HERSHEY_SIMPLEX, 0.42, colour, 1)
            tiles.append(np.vstack([image, caption]))
    model.geom_group[:] = groups
    cols = min(6, len(tiles))
    blank = np.full_like(tiles[0], 255)
    tiles += [blank] * (-len(tiles) % cols)
    rows = [np.hstack(tiles[k : k + cols]) for k in range(0, len(tiles), cols)]
    return np.vstack(rows)


def check_objects(
    specs: Sequence[ObjectSpec], *, settle_s: float = 1.5, sheet: bool = True
) -> tuple[list[StandResult], np.ndarray | None]:
    """Drop every object onto the table and report how it settled.

    Args:
        specs: the objects (e.g. `gtd.object_files.load_object_file`).
        settle_s: simulated seconds after letting go.
        sheet: also render the contact sheet (needs offscreen OpenGL).

    Returns:
        (results in `specs` order, contact sheet (H, W, 3) uint8 RGB or None).
    """
    model, data = _settle(specs, settle_s)
    results = stand_results(specs, model, data)
    image = contact_sheet(specs, model, data, results) if sheet else None
    return results, image


def format_table(results: Sequence[StandResult]) -> str:
    """The results as a plain-text table, one object a line."""
    lines = [
        f"{'object':<18} {'size x y z (cm)':<20} {'mass kg':>7} {'tilt':>6} {'drift':>6}  verdict  contact"
    ]
    for r in results:
        size = " x ".join(f"{v:g}" for v in r.size_cm)
        lines.append(
            f"{r.name:<18} {size:<20} {r.mass:7.3f} {r.tilt_deg:5.1f}° {r.drift_cm:4.1f}cm  "
            f"{'stands ' if r.stands else 'FALLS  '}  {r.contact or 'primitives'}"
        )
    return "\n".join(lines)
