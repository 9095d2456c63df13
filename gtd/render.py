"""Synthetic tabletop scenes: MJCF built in code, rendered offscreen, labelled exactly.

One scene template (table, floor, lights, a camera, a pool of object instances and distractor slots)
is compiled once per process, together with one OpenGL context. Each sample then draws a random
scene from `sample_rng(seed, index)` and writes it into the model's runtime fields (poses, colours,
materials, textures, lights, camera, geom visibility), so no recompilation or GL context creation
happens per image and every sample depends only on (seed, index, config), whichever process renders
it.

Labels come from MuJoCo's segmentation rendering: every pixel shows one geom, and a geom named
`{instance}/{part}` carries its part's grasp-type bits (`gtd.objects.part_grasp_bits`). Masks are
therefore exact for the visible surface; multisampling is off so RGB, depth and segmentation agree
pixel for pixel, and mask bit 7 (ignore) is never set. Distractors, the table and the floor carry no
label.

Offscreen OpenGL: EGL (Mesa llvmpipe on a CPU) first, OSMesa second, chosen by probing each in a
subprocess the first time a renderer is made (a process cannot switch PyOpenGL platforms once one is
loaded); `MUJOCO_GL=egl|osmesa` puts that one first.
"""

from __future__ import annotations

import functools
import math
import os
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from gtd.labelme import LabelmeDoc, doc_from_polygons
from gtd.masks import masks_to_polygons, unpack_masks
from gtd.objects import OBJECTS, ObjectSpec, Part, object_body_xml, part_bounds, part_grasp_bits
from gtd.taxonomy import NUM_CLASSES

SYSTEM_PACKAGES = {
    "egl": "libegl1 libgl1 libgl1-mesa-dri",
    "osmesa": "libosmesa6",
}
"""Debian packages that provide each offscreen OpenGL backend (Mesa; llvmpipe renders on the CPU)."""

_PARK = np.array([30.0, 30.0, 1.0])  # where unused instances wait, far outside any view
_TABLE_THICKNESS = 0.03
_TABLE_HEIGHT = 0.75
_N_TEXTURES = 40
_N_LIGHTS = 4
_HIDDEN_GROUP = 5  # geom group the default mjvOption does not draw
_LIE_DOWN = frozenset({"bottle", "soda_can", "mug", "tomato_soup_can", "chips_can", "pen"})
"""Objects that also appear lying on their side (the others rest in their own frame's pose)."""


class RenderError(RuntimeError):
    """Offscreen rendering is unavailable or failed; the message says what to install."""


# ---------------------------------------------------------------------------------------------
# offscreen OpenGL backend

_PROBE = """
import os, sys
b = sys.argv[1]
os.environ["MUJOCO_GL"] = b
os.environ["PYOPENGL_PLATFORM"] = b
import mujoco
if b == "egl":
    from mujoco.egl import GLContext
else:
    from mujoco.osmesa import GLContext
c = GLContext(16, 16)
c.make_current()
m = mujoco.MjModel.from_xml_string("<mujoco><visual><global offwidth='16' offheight='16'/></visual></mujoco>")
r = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_100)
r.free()
c.free()
"""


@functools.cache
def gl_backend() -> str:
    """Choose the offscreen OpenGL backend for this process: "egl" or "osmesa".

    Honours a backend already loaded in this process, then `GTD_GL_BACKEND` (set for child
    processes once a parent has probed), then probes `MUJOCO_GL` (if egl/osmesa) and the others in
    subprocesses. The choice is exported to `MUJOCO_GL`, `PYOPENGL_PLATFORM` and `GTD_GL_BACKEND`.

    Raises:
        RenderError: no backend works; the message names the Debian packages to install.
    """
    if "OpenGL" in sys.modules:  # PyOpenGL already bound to a platform; only that one can work
        return os.environ.get("PYOPENGL_PLATFORM", os.environ.get("MUJOCO_GL", "egl")).lower()
    inherited = os.environ.get("GTD_GL_BACKEND")
    if inherited in SYSTEM_PACKAGES:
        return _export_backend(inherited)
    requested = os.environ.get("MUJOCO_GL", "").lower()
    order = [requested] if requested in SYSTEM_PACKAGES else []
    order += [b for b in ("egl", "osmesa") if b not in order]
    return _export_backend(choose_backend(order, probe=_probe_backend))


def choose_backend(order: list[str], *, probe: Callable[[str], str | None]) -> str:
    """The first backend in `order` for which `probe` reports no error.

    Args:
        order: backend names to try.
        probe: returns None when the backend works, else a one-line reason.

    Raises:
        RenderError: none works; the message lists each reason and the Debian packages to install.
    """
    failures = []
    for backend in order:
        reason = probe(backend)
        if reason is None:
            return backend
        failures.append(f"{backend}: {reason}")
    packages = " ".join(SYSTEM_PACKAGES[b] for b in SYSTEM_PACKAGES)
    raise RenderError(
        "no offscreen OpenGL backend works (" + "; ".join(failures) + "). "
        f"Install Mesa's EGL or OSMesa, e.g. `apt-get install {packages}`, "
        "or set MUJOCO_GL to a backend that works on this machine."
    )


def _probe_backend(backend: str) -> str | None:
    """Create a context and a MuJoCo render context with `backend` in a fresh interpreter."""
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    try:
        result = subprocess.run(
            [sys.executable, "-c", _PROBE, backend],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
    except subprocess.TimeoutExpired:
        return "timed out"
    if result.returncode == 0:
        return None
    return (result.stderr.strip().splitlines() or ["unknown error"])[-1]


def _export_backend(backend: str) -> str:
    os.environ["MUJOCO_GL"] = backend
    os.environ["PYOPENGL_PLATFORM"] = backend
    os.environ["GTD_GL_BACKEND"] = backend
    return backend


def _gl_context(width: int, height: int) -> Any:
    backend = gl_backend()
    try:
        if backend == "egl":
            from mujoco.egl import GLContext
        elif backend == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            from mujoco.rendering.classic.gl_context import GLContext
        ctx = GLContext(width, height)
        ctx.make_current()
    except Exception as e:
        pkg = SYSTEM_PACKAGES.get(backend, "an OpenGL driver")
        raise RenderError(
            f"cannot create an offscreen OpenGL context with MUJOCO_GL={backend} ({e}); "
            f"install `apt-get install {pkg}` or try MUJOCO_GL=osmesa"
        ) from None
    return ctx


# ---------------------------------------------------------------------------------------------
# configuration and the random scene description


LAYOUTS = ("tabletop", "experiment")

# The grasping experiment's view (sim_check.scene.Camera's defaults, its table and light); the
# "experiment" layout varies its frames around these (tests/gtd/test_render.py checks they agree).
EXPERIMENT_LOOKAT = (0.0, 0.0, 0.04)
EXPERIMENT_DISTANCE = 0.5
EXPERIMENT_ELEVATION = 50.0  # degrees down
EXPERIMENT_TABLE_HALF = (0.8, 0.8)
EXPERIMENT_TABLE_RGBA = (0.62, 0.6, 0.56, 1.0)
EXPERIMENT_XY = 0.06  # the experiment places its object within 6 cm of the table centre


@dataclass(frozen=True)
class SceneConfig:
    """What scenes may contain; fixed for a dataset (it goes into dataset.yaml).

    Attributes:
        width, height: image size in pixels.
        objects: names from `gtd.objects.OBJECTS` that may appear.
        min_objects, max_objects: labelled objects per image (uniform); fewer when they do not fit.
        instances_per_object: how often one object may appear in an image.
        max_distractors: unlabelled clutter per image (uniform from 0).
        fovy: vertical field of view in degrees (the intrinsics follow from it).
        shadow_probability: share of images in which the key light casts shadows (a shadow pass
            costs about as much CPU as the colour pass).
        max_noise: largest standard deviation of the RGB sensor noise, in 8-bit levels.
        layout: "tabletop" (clutter from any view, the GTD stand-in) or "experiment": frames like
            those of the grasping experiment (`gtd-sim-check`): one object standing near the
            centre of a large table, seen by its camera (0.5 m away, 50 degrees down), with
            the pose, colours and lights varied around the experiment's; no distractors.
    """

    width: int = 640
    height: int = 480
    objects: tuple[str, ...] = tuple(OBJECTS)
    min_objects: int = 1
    max_objects: int = 6
    instances_per_object: int = 2
    max_distractors: int = 4
    fovy: float = 45.0
    shadow_probability: float = 0.5
    max_noise: float = 3.0
    layout: str = "tabletop"

    def __post_init__(self) -> None:
        unknown = [n for n in self.objects if n not in OBJECTS]
        if unknown or not self.objects:
            raise ValueError(
                f"unknown objects {unknown}; choose from {', '.join(OBJECTS)}"
                if unknown
                else "objects must not be empty"
            )
        if len(set(self.objects)) != len(self.objects):
            raise ValueError(f"objects listed twice: {list(self.objects)}")
        if self.width < 8 or self.height < 8:
            raise ValueError(f"image size {self.width}x{self.height} is too small (>= 8x8)")
        if not 1 <= self.min_objects <= self.max_objects:
            raise ValueError("need 1 <= min_objects <= max_objects")
        if self.instances_per_object < 1 or self.max_distractors < 0:
            raise ValueError("instances_per_object must be >= 1 and max_distractors >= 0")
        if not 10.0 <= self.fovy <= 120.0:
            raise ValueError(f"fovy {self.fovy} must be in [10, 120] degrees")
        if self.max_noise < 0:
            raise ValueError("max_noise must be >= 0")
        if not 0.0 <= self.shadow_probability <= 1.0:
            raise ValueError("shadow_probability must be in [0, 1]")
        if self.layout not in LAYOUTS:
            raise ValueError(f"layout {self.layout!r} is not one of {', '.join(LAYOUTS)}")

    def to_dict(self) -> dict[str, Any]:
        """Plain-YAML form (lists, not tuples)."""
        return {
            "width": self.width,
            "height": self.height,
            "objects": list(self.objects),
            "min_objects": self.min_objects,
            "max_objects": self.max_objects,
            "instances_per_object": self.instances_per_object,
            "max_distractors": self.max_distractors,
            "fovy": self.fovy,
            "shadow_probability": self.shadow_probability,
            "max_noise": self.max_noise,
            # only when not the default, so datasets made before layouts existed keep their record
            **({"layout": self.layout} if self.layout != "tabletop" else {}),
        }


def intrinsics(config: SceneConfig) -> dict[str, float]:
    """Pinhole intrinsics of the rendered images, in pixels, pixel centres at integers.

    MuJoCo's `fovy` is vertical and pixels are square, so fx = fy = (H / 2) / tan(fovy / 2) and the
    principal point is the image centre ((W - 1) / 2, (H - 1) / 2).
    """
    f = config.height / 2 / math.tan(math.radians(config.fovy) / 2)
    return {"fx": f, "fy": f, "cx": (config.width - 1) / 2, "cy": (config.height - 1) / 2}


def sample_rng(seed: int, index: int) -> np.random.Generator:
    """The random generator of sample `index` of a dataset made with `seed`."""
    return np.random.default_rng(np.random.SeedSequence([seed, index]))


@dataclass(frozen=True)
class Look:
    """Surface appearance of one geom or group of geoms.

    Attributes:
        texture: index into the template's texture bank (cube textures for solids, 2-D textures
            for the floor), or -1 for none.
        repeat: texture repetitions per metre.
        specular, shininess: material highlights in [0, 1].
    """

    texture: int
    repeat: float
    specular: float
    shininess: float


@dataclass(frozen=True)
class Placement:
    """One labelled object instance in a scene.

    Attributes:
        instance: body name in the template (e.g. "mug_0").
        object: object name in `gtd.objects.OBJECTS`.
        pos: body position (x, y, z) in metres, world frame (table top at z = 0).
        quat: body orientation (w, x, y, z).
        rgba: colour per part name.
        look: material of all its parts.
    """

    instance: str
    object: str
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    rgba: dict[str, tuple[float, float, float, float]]
    look: Look


@dataclass(frozen=True)
class Distractor:
    """An unlabelled clutter primitive: geom type, MuJoCo size, pose, colour and material."""

    geom: str
    size: tuple[float, float, float]
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    rgba: tuple[float, float, float, float]
    look: Look


@dataclass(frozen=True)
class Light:
    """A spot light: position, unit direction, colours (diffuse, ambient, specular) and cone."""

    pos: tuple[float, float, float]
    dir: tuple[float, float, float]
    diffuse: tuple[float, float, float]
    ambient: tuple[float, float, float]
    specular: tuple[float, float, float]
    cutoff: float
    exponent: float


@dataclass(frozen=True)
class Scene:
    """Everything random about one image; `sample_scene` draws it, `SceneModel.apply` shows it.

    Camera: position and orientation (w, x, y, z) of a MuJoCo camera (it looks along its -z axis,
    y up, x right) in the world frame.
    """

    placements: tuple[Placement, ...]
    distractors: tuple[Distractor, ...]
    lights: tuple[Light, ...]
    headlight: tuple[float, float]  # (ambient, diffuse) grey levels
    camera_pos: tuple[float, float, float]
    camera_quat: tuple[float, float, float, float]
    table_size: tuple[float, float]  # half extents (x, y) of the table top
    table_rgba: tuple[float, float, float, float]
    table_look: Look
    floor_rgba: tuple[float, float, float, float]
    floor_look: Look
    noise: float  # RGB noise standard deviation in 8-bit levels
    shadows: bool = False  # the key light casts shadows
    extra: dict[str, Any] = field(default_factory=dict)


def _rand_colour(rng: np.random.Generator) -> tuple[float, float, float, float]:
    """A random opaque colour, uniform in HSV with saturation and value kept away from 0."""
    h, s, v = rng.uniform(0, 1), rng.uniform(0.0, 1.0) ** 0.7, rng.uniform(0.15, 1.0)
    i, f = int(h * 6) % 6, h * 6 - int(h * 6)
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    r, g, b = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]
    return (round(r, 4), round(g, 4), round(b, 4), 1.0)


def _jitter_colour(
    rng: np.random.Generator, rgba: tuple[float, ...]
) -> tuple[float, float, float, float]:
    r, g, b = (
        float(np.clip(c * rng.uniform(0.75, 1.15) + rng.normal(0, 0.04), 0.02, 1.0))
        for c in rgba[:3]
    )
    return (round(r, 4), round(g, 4), round(b, 4), 1.0)


def _rand_look(rng: np.random.Generator, *, p_plain: float, repeat: tuple[float, float]) -> Look:
    texture = -1 if rng.uniform() < p_plain else int(rng.integers(_N_TEXTURES))
    return Look(
        texture=texture,
        repeat=float(np.exp(rng.uniform(math.log(repeat[0]), math.log(repeat[1])))),
        specular=float(rng.uniform(0.0, 0.6)),
        shininess=float(rng.uniform(0.0, 0.8)),
    )


def _yaw_quat(yaw: float) -> tuple[float, float, float, float]:
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


def _quat_mul(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    res = np.zeros(4)
    mujoco.mju_mulQuat(res, np.asarray(a, np.float64), np.asarray(b, np.float64))
    return (float(res[0]), float(res[1]), float(res[2]), float(res[3]))


@functools.cache
def _rotated_bounds(spec: ObjectSpec, quat: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (lo, hi) of the object rotated by `quat` about its origin (cached:
    callers must not modify the arrays)."""
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(quat, np.float64))
    r = rot.reshape(3, 3)
    los, his = [], []
    for p in spec.parts:
        moved = Part(
            p.name,
            p.geom,
            p.size,
            tuple(float(v) for v in r @ np.asarray(p.pos)),  # type: ignore[arg-type]
            _quat_mul(quat, p.quat),
            p.grasp_types,
        )
        lo, hi = part_bounds(moved)
        los.append(lo)
        his.append(hi)
    return np.min(los, axis=0), np.max(his, axis=0)


class _Rect:
    """A rotated rectangle on the table (x, y), for overlap tests during placement."""

    __slots__ = ("axes", "corners", "cx", "cy", "radius")

    def __init__(self, cx: float, cy: float, hx: float, hy: float, yaw: float) -> None:
        c, s = math.cos(yaw), math.sin(yaw)
        self.cx, self.cy = cx, cy
        self.radius = math.hypot(hx, hy)
        self.corners = [
            (cx + c * x - s * y, cy + s * x + c * y)
            for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
        ]
        self.axes = [(c, s), (-s, c)]

    def overlaps(self, other: _Rect) -> bool:
        """Separating-axis test (exact for two rectangles)."""
        if math.hypot(self.cx - other.cx, self.cy - other.cy) > self.radius + other.radius:
            return False
        for ax, ay in self.axes + other.axes:
            pa = [x * ax + y * ay for x, y in self.corners]
            pb = [x * ax + y * ay for x, y in other.corners]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
        return True


def look_at_quat(
    pos: np.ndarray, target: np.ndarray, *, roll: float = 0.0
) -> tuple[float, float, float, float]:
    """Orientation (w, x, y, z) of a MuJoCo camera at `pos` looking at `target`.

    The camera looks along its -z axis with y up (world z up, then turned by `roll` radians about
    the viewing direction); `pos` and `target` are (3,) world points, not straight above each other.
    """
    forward = np.asarray(target, np.float64) - np.asarray(pos, np.float64)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.array([0.0, 0.0, 1.0]))
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    c, s = math.cos(roll), math.sin(roll)
    right, up = c * right + s * up, -s * right + c * up
    mat = np.column_stack([right, up, -forward]).reshape(-1)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, mat)
    return (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3]))


def sample_scene(rng: np.random.Generator, config: SceneConfig) -> Scene:
    """Draw a random scene: objects, clutter, distractors, materials, lights, table, camera.

    Objects stand (or, for a few, lie) on the table at random yaw without overlapping each other;
    a smaller spread gives denser clutter. The camera looks at the group from 30-85 degrees
    elevation, any azimuth, a little roll, from a distance that keeps the group in view.

    Args:
        rng: source of all randomness (see `sample_rng`).
        config: what may appear.

    Returns:
        The scene; it does not depend on anything but `rng`'s state and `config`.
    """
    if config.layout == "experiment":
        return _sample_experiment_scene(rng, config)
    n_objects = int(rng.integers(config.min_objects, config.max_objects + 1))
    spread = float(rng.uniform(0.10, 0.25))  # radius of the placement disc
    centre = rng.uniform(-0.06, 0.06, 2)
    placed_rects: list[_Rect] = []
    placements: list[Placement] = []
    used: dict[str, int] = {}
    for _ in range(n_objects):
        name = config.objects[int(rng.integers(len(config.objects)))]
        if used.get(name, 0) >= config.instances_per_object:
            continue
        spec = OBJECTS[name]
        lying = name in _LIE_DOWN and rng.uniform() < 0.25
        tilt = (
            (math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0)
            if lying
            else (1.0, 0.0, 0.0, 0.0)
        )
        lo, hi = _rotated_bounds(spec, tilt)
        for _attempt in range(25):
            yaw = float(rng.uniform(0, 2 * math.pi))
            r = spread * math.sqrt(rng.uniform())
            a = rng.uniform(0, 2 * math.pi)
            xy = centre + r * np.array([math.cos(a), math.sin(a)])
            # the rectangle of the tilted object's footprint, turned by yaw about the body origin
            rc = xy + _rotate2d((lo[:2] + hi[:2]) / 2, yaw)
            half = (hi[:2] - lo[:2]) / 2 + 0.003
            rect = _Rect(float(rc[0]), float(rc[1]), float(half[0]), float(half[1]), yaw)
            if not any(rect.overlaps(other) for other in placed_rects):
                break
        else:
            continue  # no free spot: the image gets fewer objects
        placed_rects.append(rect)
        copy = used.get(name, 0)
        used[name] = copy + 1
        quat = _quat_mul(_yaw_quat(yaw), tilt)
        base = _rand_colour(rng) if rng.uniform() < 0.7 else _jitter_colour(rng, spec.rgba)
        per_part = rng.uniform() < 0.4 and len(spec.parts) > 1
        colours = {}
        for p in spec.parts:
            colours[p.name] = _rand_colour(rng) if per_part and rng.uniform() < 0.5 else base
        placements.append(
            Placement(
                instance=f"{name}_{copy}",
                object=name,
                pos=(float(xy[0]), float(xy[1]), float(-lo[2])),
                quat=quat,
                rgba=colours,
                look=_rand_look(rng, p_plain=0.4, repeat=(4.0, 40.0)),
            )
        )

    distractors = []
    for _ in range(int(rng.integers(0, config.max_distractors + 1))):
        d = _sample_distractor(rng, centre, spread, placed_rects)
        if d is not None:
            distractors.append(d)

    # camera
    elevation = math.radians(rng.uniform(30, 85))
    azimuth = rng.uniform(0, 2 * math.pi)
    half_fov = math.radians(config.fovy) / 2
    aspect = min(1.0, config.width / config.height)
    distance = (spread + 0.06) * rng.uniform(0.85, 1.35) / (math.tan(half_fov) * aspect)
    target = np.array([centre[0], centre[1], rng.uniform(0.0, 0.06)]) + np.append(
        rng.normal(0, 0.02, 2), 0.0
    )
    offset = distance * np.array(
        [
            math.cos(elevation) * math.cos(azimuth),
            math.cos(elevation) * math.sin(azimuth),
            math.sin(elevation),
        ]
    )
    cam_pos = target + offset
    cam_quat = look_at_quat(cam_pos, target, roll=math.radians(rng.normal(0, 5)))

    # lights: one key light that may cast shadows, up to two more
    lights = []
    for i in range(int(rng.integers(1, 4))):
        la = rng.uniform(0, 2 * math.pi)
        le = math.radians(rng.uniform(35, 90))
        ld = rng.uniform(1.0, 2.5)
        lpos = target + ld * np.array(
            [math.cos(le) * math.cos(la), math.cos(le) * math.sin(la), math.sin(le)]
        )
        ldir = (target - lpos) / np.linalg.norm(target - lpos)
        warmth = rng.uniform(-0.1, 0.1)
        level = rng.uniform(0.5, 1.0) if i == 0 else rng.uniform(0.1, 0.5)
        lights.append(
            Light(
                pos=_t3(lpos),
                dir=_t3(ldir),
                diffuse=_t3(level * np.array([1 + warmth, 1.0, 1 - warmth])),
                ambient=_t3(np.full(3, rng.uniform(0.0, 0.15))),
                specular=_t3(np.full(3, rng.uniform(0.0, 0.4))),
                cutoff=float(rng.uniform(40, 80)),
                exponent=float(rng.uniform(0.0, 8.0)),
            )
        )

    return Scene(
        placements=tuple(placements),
        distractors=tuple(distractors),
        lights=tuple(lights),
        headlight=(float(rng.uniform(0.1, 0.4)), float(rng.uniform(0.0, 0.3))),
        camera_pos=_t3(cam_pos),
        camera_quat=cam_quat,
        table_size=(float(rng.uniform(0.5, 0.9)), float(rng.uniform(0.45, 0.7))),
        table_rgba=_rand_colour(rng),
        table_look=_rand_look(rng, p_plain=0.2, repeat=(1.5, 20.0)),
        floor_rgba=_rand_colour(rng),
        floor_look=_rand_look(rng, p_plain=0.2, repeat=(0.5, 8.0)),
        noise=float(rng.uniform(0.0, config.max_noise)),
        shadows=bool(rng.uniform() < config.shadow_probability),
    )


def _sample_experiment_scene(rng: np.random.Generator, config: SceneConfig) -> Scene:
    """One object from `config.objects`, standing at any yaw within 8 cm of the table centre (the
    experiment's 6 cm and a margin), its own colour jittered (sometimes a random one), the
    experiment's camera moved a little (distance x0.9-1.1, 45-55 degrees down, +-15 degrees of
    azimuth, +-1.5 cm of target), its grey table and light varied around theirs."""
    name = config.objects[int(rng.integers(len(config.objects)))]
    spec = OBJECTS[name]
    lo, _ = _rotated_bounds(spec, (1.0, 0.0, 0.0, 0.0))
    reach = EXPERIMENT_XY + 0.02
    xy = rng.uniform(-reach, reach, 2)
    yaw = float(rng.uniform(0, 2 * math.pi))
    colour = _jitter_colour(rng, spec.rgba) if rng.uniform() < 0.75 else _rand_colour(rng)
    placement = Placement(
        instance=f"{name}_0",
        object=name,
        pos=(float(xy[0]), float(xy[1]), float(-lo[2])),
        quat=_yaw_quat(yaw),
        rgba={p.name: colour for p in spec.parts},
        look=_rand_look(rng, p_plain=0.8, repeat=(4.0, 40.0)),
    )
    # camera: the experiment's (azimuth 180 in MuJoCo's convention = on the +x side, looking -x)
    target = np.asarray(EXPERIMENT_LOOKAT) + np.append(rng.uniform(-0.015, 0.015, 2), 0.0)
    elevation = math.radians(EXPERIMENT_ELEVATION + rng.uniform(-5, 5))
    azimuth = math.radians(rng.uniform(-15, 15))
    distance = EXPERIMENT_DISTANCE * rng.uniform(0.9, 1.1)
    offset = distance * np.array(
        [
            math.cos(elevation) * math.cos(azimuth),
            math.cos(elevation) * math.sin(azimuth),
            math.sin(elevation),
        ]
    )
    cam_pos = target + offset
    cam_quat = look_at_quat(cam_pos, target, roll=math.radians(rng.normal(0, 1)))
    # the experiment's light (0.3, 0.3, 1.2) pointing down, moved and dimmed or brightened
    lights = []
    for i in range(int(rng.integers(1, 3))):
        if i == 0:
            lpos = np.array([0.3, 0.3, 1.2]) + rng.normal(0, 0.3, 3)
        else:
            la, le = rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(35, 90))
            lpos = rng.uniform(1.0, 2.0) * np.array(
                [math.cos(le) * math.cos(la), math.cos(le) * math.sin(la), math.sin(le)]
            )
        ldir = (target - lpos) / np.linalg.norm(target - lpos)
        level = rng.uniform(0.4, 0.8) if i == 0 else rng.uniform(0.05, 0.3)
        lights.append(
            Light(
                pos=_t3(lpos),
                dir=_t3(ldir),
                diffuse=_t3(np.full(3, level)),
                ambient=_t3(np.full(3, rng.uniform(0.0, 0.1))),
                specular=_t3(np.full(3, rng.uniform(0.0, 0.3))),
                cutoff=float(rng.uniform(50, 80)),
                exponent=float(rng.uniform(0.0, 4.0)),
            )
        )
    table = _jitter_colour(rng, EXPERIMENT_TABLE_RGBA) if rng.uniform() < 0.7 else _rand_colour(rng)
    return Scene(
        placements=(placement,),
        distractors=(),
        lights=tuple(lights),
        headlight=(float(rng.uniform(0.25, 0.45)), float(rng.uniform(0.3, 0.6))),
        camera_pos=_t3(cam_pos),
        camera_quat=cam_quat,
        table_size=EXPERIMENT_TABLE_HALF,
        table_rgba=table,
        table_look=_rand_look(rng, p_plain=0.7, repeat=(1.5, 20.0)),
        floor_rgba=_rand_colour(rng),
        floor_look=_rand_look(rng, p_plain=0.2, repeat=(0.5, 8.0)),
        noise=float(rng.uniform(0.0, config.max_noise)),
        shadows=bool(rng.uniform() < config.shadow_probability),
    )


def _t3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _rotate2d(v: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _sample_distractor(
    rng: np.random.Generator, centre: np.ndarray, spread: float, placed: list[_Rect]
) -> Distractor | None:
    """Unlabelled clutter shaped unlike the labelled objects: flat slabs (books, boards, paper),
    discs (plates, coasters) and blocks too big for one hand, so no shape is labelled in one image
    and unlabelled in another."""
    kind = ["slab", "disc", "block"][int(rng.integers(3))]
    if kind == "slab":
        half = np.array(
            [rng.uniform(0.05, 0.14), rng.uniform(0.04, 0.1), rng.uniform(0.002, 0.015)]
        )
        geom, size, footprint = "box", half, half[:2]
    elif kind == "disc":
        r, hh = rng.uniform(0.06, 0.13), rng.uniform(0.003, 0.012)
        geom, size, footprint = "cylinder", np.array([r, hh, 0.0]), np.array([r, r])
        half = np.array([r, r, hh])
    else:
        half = np.array([rng.uniform(0.1, 0.16), rng.uniform(0.1, 0.16), rng.uniform(0.06, 0.14)])
        geom, size, footprint = "box", half, half[:2]
    for _ in range(20):
        yaw = float(rng.uniform(0, 2 * math.pi))
        r = rng.uniform(0.3, 1.6) * spread + 0.05
        a = rng.uniform(0, 2 * math.pi)
        xy = centre + r * np.array([math.cos(a), math.sin(a)])
        rect = _Rect(
            float(xy[0]),
            float(xy[1]),
            float(footprint[0]) + 0.003,
            float(footprint[1]) + 0.003,
            yaw,
        )
        if not any(rect.overlaps(other) for other in placed):
            placed.append(rect)
            return Distractor(
                geom=geom,
                size=_t3(size),
                pos=(float(xy[0]), float(xy[1]), float(half[2])),
                quat=_yaw_quat(yaw),
                rgba=_rand_colour(rng),
                look=_rand_look(rng, p_plain=0.3, repeat=(2.0, 30.0)),
            )
    return None


# ---------------------------------------------------------------------------------------------
# the template model


def _texture_bank_xml() -> str:
    """A fixed bank of MuJoCo builtin 2-D textures (checker, gradient, flat; some with edge, cross
    or random-speckle marks). Per image a material picks one, with a random repetition per metre,
    and the geom colour tints it, so appearance varies without recompiling the model."""
    rng = np.random.default_rng(
        20190060
    )  # fixed: the bank is part of the renderer, not of a dataset
    lines = []
    builtins = ["checker", "gradient", "flat"]
    for i in range(_N_TEXTURES):
        kind = builtins[i % 3]
        rgb1, rgb2 = _bank_colours(rng)
        mark = ["none", "none", "edge", "cross", "random"][int(rng.integers(5))]
        marks = ""
        if mark != "none":
            markrgb = " ".join(f"{v:.3f}" for v in rng.uniform(0, 1, 3))
            marks = f' mark="{mark}" markrgb="{markrgb}"'
            if mark == "random":
                marks += f' random="{rng.uniform(0.02, 0.3):.3f}"'
        lines.append(
            f'<texture name="tex_{i}" type="2d" builtin="{kind}" rgb1="{rgb1}" rgb2="{rgb2}"{marks} '
            f'width="128" height="128"/>'
        )
    lines.append(
        '<texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.65 0.7" rgb2="0.15 0.15 0.18" '
        'width="256" height="256"/>'
    )
    return "\n".join(lines)


def _bank_colours(rng: np.random.Generator) -> tuple[str, str]:
    # mostly light greys so the geom colour shows through the tint; some coloured patterns
    if rng.uniform() < 0.6:
        a, b = rng.uniform(0.75, 1.0), rng.uniform(0.2, 0.8)
        c1, c2 = np.full(3, a), np.full(3, b)
    else:
        c1, c2 = rng.uniform(0.3, 1.0, 3), rng.uniform(0.0, 0.7, 3)
    return " ".join(f"{v:.3f}" for v in c1), " ".join(f"{v:.3f}" for v in c2)


def template_xml(config: SceneConfig) -> str:
    """MJCF of the scene template: floor, table, lights, camera, object pool, distractor slots.

    Every object in `config.objects` has `instances_per_object` instances (bodies `{object}_{k}`
    with free joints, geoms `{object}_{k}/{part}`), parked far away until a scene uses them.
    """
    w, h = config.width, config.height
    instances = [
        (f"{n}_{k}", n) for n in config.objects for k in range(config.instances_per_object)
    ]
    assets = [_texture_bank_xml()]
    mats = ["table", "floor", *(i for i, _ in instances)]
    mats += [f"distractor_{j}" for j in range(config.max_distractors)]
    for m in mats:
        assets.append(
            f'<material name="mat_{m}" texture="tex_0" texuniform="true" rgba="1 1 1 1"/>'
        )
    bodies = []
    for k, (inst, name) in enumerate(instances):
        park = _PARK + np.array([0.6 * k, 0.0, 0.0])
        bodies.append(
            object_body_xml(OBJECTS[name], name=inst, pos=_t3(park), material=f"mat_{inst}")
        )
    for j in range(config.max_distractors):
        park = _PARK + np.array([0.0, 0.6 * (j + 1), 0.0])
        bodies.append(
            f'<body name="distractor_{j}" pos="{park[0]} {park[1]} {park[2]}">'
            f'<geom name="distractor_{j}/geom" type="box" size="0.05 0.05 0.05" '
            f'material="mat_distractor_{j}" rgba="0.6 0.6 0.6 1"/></body>'
        )
    lights = "\n".join(
        f'<light name="light_{i}" pos="0 0 2" dir="0 0 -1" type="spot" castshadow="false"/>'
        for i in range(_N_LIGHTS)
    )
    leg = 0.025
    legs = "\n".join(
        f'<geom name="table/leg_{i}" type="box" size="{leg} {leg} {(_TABLE_HEIGHT - _TABLE_THICKNESS) / 2}" '
        f'pos="0 0 {-_TABLE_THICKNESS - (_TABLE_HEIGHT - _TABLE_THICKNESS) / 2}" material="mat_table" rgba="0.6 0.6 0.6 1"/>'
        for i in range(4)
    )
    # extent fixes znear/zfar (fractions of it): 1 cm to 50 m, whatever the parked bodies span
    return f"""<mujoco model="gtd_synth">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <size memory="20M"/>
  <statistic extent="2" center="0 0 0.2"/>
  <visual>
    <global offwidth="{w}" offheight="{h}" fovy="{config.fovy}"/>
    <quality offsamples="0" shadowsize="{1024 if config.shadow_probability > 0 else 0}"/>
    <map znear="0.005" zfar="25" shadowclip="1.5"/>
    <headlight ambient="0.2 0.2 0.2" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
  </visual>
  <asset>
{chr(10).join(assets)}
  </asset>
  <worldbody>
{lights}
    <camera name="cam" pos="0 -1 1" quat="1 0 0 0" fovy="{config.fovy}"/>
    <geom name="floor" type="plane" size="6 6 0.1" pos="0 0 {-_TABLE_HEIGHT}" material="mat_floor" rgba="0.6 0.6 0.6 1"/>
    <body name="table">
      <geom name="table/top" type="box" size="0.6 0.5 {_TABLE_THICKNESS / 2}" pos="0 0 {-_TABLE_THICKNESS / 2}" material="mat_table" rgba="0.6 0.6 0.6 1"/>
{legs}
    </body>
{chr(10).join(bodies)}
  </worldbody>
</mujoco>
"""


class SceneModel:
    """The compiled template and the mapping from geoms to grasp-type bits.

    Attributes:
        config: the scene configuration.
        model: the MjModel (its runtime fields are rewritten by `apply`).
        data: the MjData.
        geom_bits: (ngeom,) uint8, the grasp-type bits of each geom (0 = unlabelled).
    """

    def __init__(self, config: SceneConfig) -> None:
        self.config = config
        self.xml = template_xml(config)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.geom_bits = np.zeros(m.ngeom, np.uint8)
        self._instance_geoms: dict[str, list[tuple[int, str]]] = {}
        self._instance_qpos: dict[str, int] = {}
        for name in config.objects:
            bits = part_grasp_bits(OBJECTS[name])
            for k in range(config.instances_per_object):
                inst = f"{name}_{k}"
                geoms = []
                for part, b in bits.items():
                    gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{inst}/{part}")
                    self.geom_bits[gid] = b
                    geoms.append((gid, part))
                self._instance_geoms[inst] = geoms
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{inst}/joint")
                self._instance_qpos[inst] = int(m.jnt_qposadr[jid])
        self._mat = {
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_MATERIAL, i)[4:]: i for i in range(m.nmat)
        }
        self._tex = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TEXTURE, f"tex_{i}")
            for i in range(_N_TEXTURES)
        ]
        self._table_geoms = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n)
            for n in ("table/top", *(f"table/leg_{i}" for i in range(4)))
        ]
        self._floor_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        self._distractor_body = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"distractor_{j}")
            for j in range(config.max_distractors)
        ]
        self._distractor_geom = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"distractor_{j}/geom")
            for j in range(config.max_distractors)
        ]
        # template values that `apply` restores before each scene, so no state leaks between images
        self._defaults = {
            name: getattr(m, name).copy()
            for name in (
                "geom_group",
                "geom_rgba",
                "geom_type",
                "geom_size",
                "geom_pos",
                "body_pos",
                "body_quat",
                "mat_texid",
                "mat_texrepeat",
                "mat_specular",
                "mat_shininess",
                "light_active",
                "light_pos",
                "light_dir",
                "light_diffuse",
                "light_ambient",
                "light_specular",
                "light_cutoff",
                "light_exponent",
                "light_castshadow",
                "cam_pos",
                "cam_quat",
            )
        }

    def apply(self, scene: Scene) -> None:
        """Show `scene`: write its poses, colours, materials, lights and camera into the model and
        run forward kinematics. Unused instances and distractor slots are hidden."""
        m, d = self.model, self.data
        for name, value in self._defaults.items():
            getattr(m, name)[:] = value
        mujoco.mj_resetData(m, d)
        hidden = set(self._instance_geoms)
        for p in scene.placements:
            hidden.discard(p.instance)
            adr = self._instance_qpos[p.instance]
            d.qpos[adr : adr + 3] = p.pos
            d.qpos[adr + 3 : adr + 7] = p.quat
            for gid, part in self._instance_geoms[p.instance]:
                m.geom_rgba[gid] = p.rgba[part]
            self._set_look(self._mat[p.instance], p.look, self._tex)
        for inst in hidden:
            for gid, _ in self._instance_geoms[inst]:
                m.geom_group[gid] = _HIDDEN_GROUP
        for j, (bid, gid) in enumerate(
            zip(self._distractor_body, self._distractor_geom, strict=True)
        ):
            if j >= len(scene.distractors):
                m.geom_group[gid] = _HIDDEN_GROUP
                continue
            dis = scene.distractors[j]
            m.body_pos[bid] = dis.pos
            m.body_quat[bid] = dis.quat
            m.geom_type[gid] = (
                mujoco.mjtGeom.mjGEOM_BOX if dis.geom == "box" else mujoco.mjtGeom.mjGEOM_CYLINDER
            )
            m.geom_size[gid] = dis.size
            m.geom_rgba[gid] = dis.rgba
            self._set_look(self._mat[f"distractor_{j}"], dis.look, self._tex)
        # table: top resized, legs moved under its corners
        tx, ty = scene.table_size
        top, legs = self._table_geoms[0], self._table_geoms[1:]
        m.geom_size[top, :2] = (tx, ty)
        for gid, (sx, sy) in zip(legs, ((1, 1), (1, -1), (-1, 1), (-1, -1)), strict=True):
            m.geom_pos[gid, :2] = (sx * (tx - 0.06), sy * (ty - 0.06))
        for gid in self._table_geoms:
            m.geom_rgba[gid] = scene.table_rgba
        self._set_look(self._mat["table"], scene.table_look, self._tex)
        m.geom_rgba[self._floor_geom] = scene.floor_rgba
        self._set_look(self._mat["floor"], scene.floor_look, self._tex)
        for i, light in enumerate(scene.lights[:_N_LIGHTS]):
            m.light_active[i] = 1
            m.light_pos[i] = light.pos
            m.light_dir[i] = light.dir
            m.light_diffuse[i] = light.diffuse
            m.light_ambient[i] = light.ambient
            m.light_specular[i] = light.specular
            m.light_cutoff[i] = light.cutoff
            m.light_exponent[i] = light.exponent
            m.light_castshadow[i] = int(i == 0 and scene.shadows)
        m.light_active[len(scene.lights) :] = 0
        m.vis.headlight.ambient[:] = scene.headlight[0]
        m.vis.headlight.diffuse[:] = scene.headlight[1]
        m.cam_pos[0] = scene.camera_pos
        m.cam_quat[0] = scene.camera_quat
        mujoco.mj_forward(m, d)

    def _set_look(self, mat: int, look: Look, bank: list[int]) -> None:
        m = self.model
        m.mat_texid[mat, mujoco.mjtTextureRole.mjTEXROLE_RGB] = (
            bank[look.texture] if look.texture >= 0 else -1
        )
        m.mat_texrepeat[mat] = (look.repeat, look.repeat)
        m.mat_specular[mat] = look.specular
        m.mat_shininess[mat] = look.shininess


# ---------------------------------------------------------------------------------------------
# rendering


class OffscreenRenderer:
    """An OpenGL context and MuJoCo render context for one model; renders RGB, depth and geom ids.

    Use as a context manager (or call `close`) so the GL resources are freed deterministically.
    """

    def __init__(self, model: mujoco.MjModel, *, width: int, height: int) -> None:
        self.model = model
        self.width, self.height = width, height
        self._gl = _gl_context(width, height)
        try:
            self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as e:
            self._gl.free()
            raise RenderError(
                f"MuJoCo cannot start OpenGL rendering with {gl_backend()}: {e}"
            ) from None
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom))
        self._option = mujoco.MjvOption()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = 0
        self._rect = mujoco.MjrRect(0, 0, width, height)

    def render(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Render the model's camera 0 in the state `data`.

        Returns:
            image (H, W, 3) uint8 RGB; depth (H, W) float32 metres along the optical axis, 0 where
            nothing was hit; geom_ids (H, W) int32 model geom id per pixel, -1 for none.
        """
        if self._con is None:
            raise RenderError("render called after close")
        self._gl.make_current()
        m, scn, h, w = self.model, self._scene, self.height, self.width
        mujoco.mjv_updateScene(
            m, data, self._option, None, self._camera, mujoco.mjtCatBit.mjCAT_ALL, scn
        )
        scn.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
        rgb = np.empty((h, w, 3), np.uint8)
        raw_depth = np.empty((h, w), np.float32)
        mujoco.mjr_render(self._rect, scn, self._con)
        mujoco.mjr_readPixels(rgb, raw_depth, self._rect, self._con)
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        seg = np.empty((h, w, 3), np.uint8)
        mujoco.mjr_render(self._rect, scn, self._con)
        mujoco.mjr_readPixels(seg, None, self._rect, self._con)
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0

        # segmentation colour = scene geom index + 1 (0 = background); map it to model geom ids
        lut = np.full(scn.ngeom + 1, -1, np.int32)
        for i in range(scn.ngeom):
            g = scn.geoms[i]
            if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lut[g.segid + 1] = g.objid
        seg32 = seg.astype(np.int32)
        segid = seg32[..., 0] | (seg32[..., 1] << 8) | (seg32[..., 2] << 16)
        geom_ids = lut[np.minimum(segid, scn.ngeom)]
        depth = _linear_depth(raw_depth, m)
        # OpenGL rows start at the bottom
        return rgb[::-1].copy(), depth[::-1].copy(), geom_ids[::-1].copy()

    def close(self) -> None:
        """Free the render and GL contexts (idempotent)."""
        if getattr(self, "_con", None) is not None:
            self._gl.make_current()
            self._con.free()
            self._con = None
            self._gl.free()

    def __enter__(self) -> OffscreenRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _linear_depth(raw: np.ndarray, model: mujoco.MjModel) -> np.ndarray:
    """Reversed-Z depth buffer values (1 = near, 0 = far) -> metres; far (nothing hit) -> 0."""
    extent = model.stat.extent
    near = np.float64(np.float32(model.vis.map.znear * extent))
    far = np.float64(np.float32(model.vis.map.zfar * extent))
    c = -(far + near) / (far - near) * -0.5 - 0.5
    dcoef = -(2 * far * near) / (far - near) * -0.5
    depth = dcoef / (raw.astype(np.float64) + c)
    return np.where(raw > 0, depth, 0.0).astype(np.float32)


def masks_from_geom_ids(geom_ids: np.ndarray, geom_bits: np.ndarray) -> np.ndarray:
    """Grasp-type masks from a geom-id image: each pixel gets its geom's part bits.

    Args:
        geom_ids: (H, W) int, model geom id per pixel, -1 for none.
        geom_bits: (ngeom,) uint8 grasp-type bits per geom.

    Returns:
        (6, H, W) bool.
    """
    lut = np.concatenate([[0], geom_bits]).astype(np.uint8)
    packed = lut[geom_ids + 1]
    masks, _ = unpack_masks(packed)
    return masks[:NUM_CLASSES]


@dataclass(frozen=True)
class RenderedSample:
    """One rendered, labelled image.

    Attributes:
        image: (H, W, 3) uint8 RGB (with sensor noise).
        depth: (H, W) float32 metres along the optical axis, 0 = nothing hit.
        masks: (6, H, W) bool grasp-type masks of the visible surface.
        geom_ids: (H, W) int32 model geom id per pixel, -1 for none.
        scene: the random scene it shows.
    """

    image: np.ndarray
    depth: np.ndarray
    masks: np.ndarray
    geom_ids: np.ndarray
    scene: Scene


class SceneRenderer:
    """Renders labelled samples for one `SceneConfig`: template model + offscreen renderer.

    Example:
        with SceneRenderer(SceneConfig(width=64, height=48)) as r:
            sample = r.render(seed=0, index=3)
    """

    def __init__(self, config: SceneConfig) -> None:
        self.config = config
        self.scene_model = SceneModel(config)
        self.renderer = OffscreenRenderer(
            self.scene_model.model, width=config.width, height=config.height
        )

    def render_scene(
        self, scene: Scene, *, rng: np.random.Generator | None = None
    ) -> RenderedSample:
        """Render a given scene; `rng` draws the sensor noise (none without it)."""
        self.scene_model.apply(scene)
        image, depth, geom_ids = self.renderer.render(self.scene_model.data)
        masks = masks_from_geom_ids(geom_ids, self.scene_model.geom_bits)
        if rng is not None and scene.noise > 0:
            # luminance noise, one draw per pixel for all channels (a third of the cost of per-channel)
            noise = np.rint(
                np.float32(scene.noise) * rng.standard_normal(image.shape[:2], dtype=np.float32)
            )
            image = np.clip(image + noise.astype(np.int16)[..., None], 0, 255).astype(np.uint8)
        return RenderedSample(image, depth, masks, geom_ids, scene)

    def render(self, *, seed: int, index: int) -> RenderedSample:
        """Render sample `index` of the dataset with `seed` (the same pixels in any process).

        A scene in which no labelled pixel is visible is redrawn (up to 5 times) from the same
        generator, so the result stays a function of (seed, index).
        """
        rng = sample_rng(seed, index)
        for _ in range(5):
            scene = sample_scene(rng, self.config)
            sample = self.render_scene(scene, rng=rng)
            if sample.masks.any():
                break
        return sample

    def close(self) -> None:
        """Free the GL resources."""
        self.renderer.close()

    def __enter__(self) -> SceneRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def labelme_from_masks(
    masks: np.ndarray, *, image_path: str, extra: dict[str, Any] | None = None, epsilon: float = 1.0
) -> LabelmeDoc:
    """labelme polygons traced from the mask contours, one polygon per connected region and type.

    Polygons fill holes and simplify outlines by `epsilon` pixels (labelme has no holes), so they
    approximate the masks; the mask PNG keeps the exact labels.

    Args:
        masks: (6, H, W) bool.
        image_path: labelme `imagePath`, relative to the JSON.
        extra: additional top-level keys (kept by labelme readers).
    """
    _, h, w = masks.shape
    doc = doc_from_polygons(
        masks_to_polygons(masks, epsilon=epsilon), image_path=image_path, height=h, width=w
    )
    if extra:
        doc.extra.update(extra)
    return doc


def scene_record(scene: Scene) -> dict[str, Any]:
    """A JSON-friendly summary of a scene: the camera pose and every object's instance, pose and
    part colours (kept in the labelme JSON so a sample can be traced and reproduced)."""
    return {
        "camera": {
            "pos": list(scene.camera_pos),
            "quat": list(scene.camera_quat),
            "convention": "mujoco: looks along -z, y up",
        },
        "objects": [
            {"instance": p.instance, "object": p.object, "pos": list(p.pos), "quat": list(p.quat)}
            for p in scene.placements
        ],
        "distractors": len(scene.distractors),
        "lights": len(scene.lights),
    }
