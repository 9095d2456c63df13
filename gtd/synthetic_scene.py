"""Random synthetic tabletop scenes: what may appear (`SceneConfig`) and one draw of it.

`sample_scene(sample_rng(seed, index), config)` describes everything random about one image of a
synthetic dataset: labelled object instances and their poses on the table, unlabelled distractors,
colours and materials, lights, the table, the floor, the camera and the sensor noise. The
description depends only on (seed, index, config), whichever process draws it;
`gtd.synthetic_render` shows it in the compiled scene template and renders it.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from gtd.camera import Camera, pinhole_intrinsics
from gtd.errors import ConfigError
from gtd.objects import OBJECTS, ObjectSpec, part_bounds

N_TEXTURES = 40
"""Size of the scene template's bank of builtin textures; a `Look` picks one of them."""
MAX_EXTRA_TEXTURES = 200
"""Most procedural textures a config may add to the bank."""
_LIE_DOWN = frozenset({"bottle", "soda_can", "mug", "tomato_soup_can", "chips_can", "pen"})
"""Objects that also appear lying on their side (the others rest in their own frame's pose)."""


LAYOUTS = ("tabletop", "experiment")

# The grasping experiment's view (sim_check.scene.trial_camera's defaults, its table and light); the
# "experiment" layout varies its frames around these (tests/gtd/test_synthetic_render.py checks
# that they agree).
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
            the pose, colours and lights varied around the experiment's; no distractors unless
            `experiment_distractors` says so.
        extra_textures: procedural image textures (fractal noise, stripes, blobs in random
            colours, `gtd.synthetic_render.procedural_texture`) added to the template's bank of
            MuJoCo builtin textures; looks then draw from both.
        texture_probability: share of objects, tables and floors that get a bank texture (the
            rest are plain); None keeps each layout's own shares.
        fovy_jitter: the field of view varies by up to this many degrees either way per image
            (the intrinsics of each image are recorded in its scene record).
        max_blur: largest Gaussian blur sigma in pixels (uniform from 0 per image), before the
            sensor noise.
        jpeg_probability: share of images passed through JPEG compression (quality 30-95) after
            the sensor noise.
        experiment_distractors: most unlabelled distractors per image in the experiment layout
            (they stand on the table around the object, away from it).
        experiment_spread: factor on the experiment layout's ranges of object position, camera
            distance, elevation, azimuth and target (1: the experiment's own variation).

    Every option after `layout` leaves the random draws of a config without it unchanged, so
    datasets made before the option existed render the same pixels.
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
    extra_textures: int = 0
    texture_probability: float | None = None
    fovy_jitter: float = 0.0
    max_blur: float = 0.0
    jpeg_probability: float = 0.0
    experiment_distractors: int = 0
    experiment_spread: float = 1.0

    def __post_init__(self) -> None:
        unknown = [n for n in self.objects if n not in OBJECTS]
        if unknown or not self.objects:
            raise ConfigError(
                f"unknown objects {unknown}; choose from {', '.join(OBJECTS)}"
                if unknown
                else "objects must not be empty"
            )
        if len(set(self.objects)) != len(self.objects):
            raise ConfigError(f"objects listed twice: {list(self.objects)}")
        if self.width < 8 or self.height < 8:
            raise ConfigError(f"image size {self.width}x{self.height} is too small (>= 8x8)")
        if not 1 <= self.min_objects <= self.max_objects:
            raise ConfigError("need 1 <= min_objects <= max_objects")
        if self.instances_per_object < 1 or self.max_distractors < 0:
            raise ConfigError("instances_per_object must be >= 1 and max_distractors >= 0")
        if not 10.0 <= self.fovy <= 120.0:
            raise ConfigError(f"fovy {self.fovy} must be in [10, 120] degrees")
        if self.max_noise < 0:
            raise ConfigError("max_noise must be >= 0")
        if not 0.0 <= self.shadow_probability <= 1.0:
            raise ConfigError("shadow_probability must be in [0, 1]")
        if self.layout not in LAYOUTS:
            raise ConfigError(f"layout {self.layout!r} is not one of {', '.join(LAYOUTS)}")
        if not 0 <= self.extra_textures <= MAX_EXTRA_TEXTURES:
            raise ConfigError(f"extra_textures must be in [0, {MAX_EXTRA_TEXTURES}]")
        if self.texture_probability is not None and not 0.0 <= self.texture_probability <= 1.0:
            raise ConfigError("texture_probability must be in [0, 1] (or null)")
        if not 0.0 <= self.fovy_jitter < self.fovy - 5.0 or self.fovy + self.fovy_jitter > 120.0:
            raise ConfigError("fovy_jitter must be >= 0 and keep fovy within [5, 120] degrees")
        if not 0.0 <= self.max_blur <= 10.0:
            raise ConfigError("max_blur must be in [0, 10] pixels")
        if not 0.0 <= self.jpeg_probability <= 1.0:
            raise ConfigError("jpeg_probability must be in [0, 1]")
        if self.experiment_distractors < 0:
            raise ConfigError("experiment_distractors must be >= 0")
        if not 0.0 < self.experiment_spread <= 3.0:
            raise ConfigError("experiment_spread must be in (0, 3]")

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
            **{
                f.name: getattr(self, f.name)
                for f in dataclasses.fields(self)
                if f.name in _LATER_OPTIONS and getattr(self, f.name) != f.default
            },
        }

    @property
    def n_textures(self) -> int:
        """Textures a look may pick: the builtin bank and the procedural ones."""
        return N_TEXTURES + self.extra_textures

    @property
    def slots(self) -> int:
        """Distractor slots the scene template needs."""
        return max(self.max_distractors, self.experiment_distractors)


_LATER_OPTIONS = frozenset(
    {
        "extra_textures",
        "texture_probability",
        "fovy_jitter",
        "max_blur",
        "jpeg_probability",
        "experiment_distractors",
        "experiment_spread",
    }
)
"""Options recorded only when set, so dataset.yaml records made before them stay valid."""


def intrinsics(config: SceneConfig) -> dict[str, float]:
    """Pinhole intrinsics {fx, fy, cx, cy} of the rendered images (`gtd.camera.pinhole_intrinsics`)."""
    return pinhole_intrinsics(width=config.width, height=config.height, fovy=config.fovy)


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
class SyntheticScene:
    """Everything random about one image; `sample_scene` draws it, `SceneModel.apply` shows it.

    The camera sees the config's image size and field of view; its pose is random.
    """

    placements: tuple[Placement, ...]
    distractors: tuple[Distractor, ...]
    lights: tuple[Light, ...]
    headlight: tuple[float, float]  # (ambient, diffuse) grey levels
    camera: Camera
    table_size: tuple[float, float]  # half extents (x, y) of the table top
    table_rgba: tuple[float, float, float, float]
    table_look: Look
    floor_rgba: tuple[float, float, float, float]
    floor_look: Look
    noise: float  # RGB noise standard deviation in 8-bit levels
    shadows: bool = False  # the key light casts shadows
    extra: dict[str, Any] = field(default_factory=dict)
    # out of the repr, so the reference hashes of scene draws (tests/gtd/data) stay valid
    blur: float = field(default=0.0, repr=False)  # Gaussian blur sigma in pixels, before noise
    jpeg_quality: int = field(default=0, repr=False)  # JPEG quality after the noise; 0 = none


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


def _rand_look(
    rng: np.random.Generator,
    *,
    p_plain: float,
    repeat: tuple[float, float],
    config: SceneConfig | None = None,
) -> Look:
    n = N_TEXTURES
    if config is not None:
        n = config.n_textures
        if config.texture_probability is not None:
            p_plain = 1.0 - config.texture_probability
    texture = -1 if rng.uniform() < p_plain else int(rng.integers(n))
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
        moved = dataclasses.replace(
            p,
            pos=tuple(float(v) for v in r @ np.asarray(p.pos)),  # type: ignore[arg-type]
            quat=_quat_mul(quat, p.quat),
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


def _camera_around(
    target: np.ndarray,
    *,
    distance: float,
    elevation: float,
    azimuth: float,
    roll: float,
    config: SceneConfig,
) -> Camera:
    """The camera `distance` m from `target` at `elevation`/`azimuth` (radians; azimuth from +x
    towards +y), looking at it with `roll`, with `config`'s field of view and image size."""
    offset = distance * np.array(
        [
            math.cos(elevation) * math.cos(azimuth),
            math.cos(elevation) * math.sin(azimuth),
            math.sin(elevation),
        ]
    )
    return Camera.look_at(
        target + offset,
        target,
        roll=roll,
        fovy=config.fovy,
        width=config.width,
        height=config.height,
    )


def sample_scene(rng: np.random.Generator, config: SceneConfig) -> SyntheticScene:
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
                look=_rand_look(rng, p_plain=0.4, repeat=(4.0, 40.0), config=config),
            )
        )

    distractors = []
    for _ in range(int(rng.integers(0, config.max_distractors + 1))):
        d = _sample_distractor(rng, centre, spread, placed_rects, config=config)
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
    camera = _camera_around(
        target,
        distance=distance,
        elevation=elevation,
        azimuth=azimuth,
        roll=math.radians(rng.normal(0, 5)),
        config=config,
    )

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

    scene = SyntheticScene(
        placements=tuple(placements),
        distractors=tuple(distractors),
        lights=tuple(lights),
        headlight=(float(rng.uniform(0.1, 0.4)), float(rng.uniform(0.0, 0.3))),
        camera=camera,
        table_size=(float(rng.uniform(0.5, 0.9)), float(rng.uniform(0.45, 0.7))),
        table_rgba=_rand_colour(rng),
        table_look=_rand_look(rng, p_plain=0.2, repeat=(1.5, 20.0), config=config),
        floor_rgba=_rand_colour(rng),
        floor_look=_rand_look(rng, p_plain=0.2, repeat=(0.5, 8.0), config=config),
        noise=float(rng.uniform(0.0, config.max_noise)),
        shadows=bool(rng.uniform() < config.shadow_probability),
    )
    return _sensor_draws(rng, scene, config)


def _sensor_draws(
    rng: np.random.Generator, scene: SyntheticScene, config: SceneConfig
) -> SyntheticScene:
    """The draws of the later options (field of view, blur, JPEG), made after all others and
    only for the options that are on, so configs without them keep their random streams."""
    camera = scene.camera
    if config.fovy_jitter > 0:
        fovy = config.fovy + float(rng.uniform(-config.fovy_jitter, config.fovy_jitter))
        camera = dataclasses.replace(camera, fovy=fovy)
    blur = float(rng.uniform(0.0, config.max_blur)) if config.max_blur > 0 else 0.0
    quality = 0
    if config.jpeg_probability > 0 and rng.uniform() < config.jpeg_probability:
        quality = int(rng.integers(30, 96))
    return dataclasses.replace(scene, camera=camera, blur=blur, jpeg_quality=quality)


def _sample_experiment_scene(rng: np.random.Generator, config: SceneConfig) -> SyntheticScene:
    """One object from `config.objects`, standing at any yaw within 8 cm of the table centre (the
    experiment's 6 cm and a margin), its own colour jittered (sometimes a random one), the
    experiment's camera moved a little (distance x0.9-1.1, 45-55 degrees down, +-15 degrees of
    azimuth, +-1.5 cm of target), its grey table and light varied around theirs."""
    name = config.objects[int(rng.integers(len(config.objects)))]
    spec = OBJECTS[name]
    lo, hi = _rotated_bounds(spec, (1.0, 0.0, 0.0, 0.0))
    k = config.experiment_spread
    reach = (EXPERIMENT_XY + 0.02) * k
    xy = rng.uniform(-reach, reach, 2)
    yaw = float(rng.uniform(0, 2 * math.pi))
    colour = _jitter_colour(rng, spec.rgba) if rng.uniform() < 0.75 else _rand_colour(rng)
    placement = Placement(
        instance=f"{name}_0",
        object=name,
        pos=(float(xy[0]), float(xy[1]), float(-lo[2])),
        quat=_yaw_quat(yaw),
        rgba={p.name: colour for p in spec.parts},
        look=_rand_look(rng, p_plain=0.8, repeat=(4.0, 40.0), config=config),
    )
    # camera: the experiment's (azimuth 180 in MuJoCo's convention = on the +x side, looking -x)
    target = np.asarray(EXPERIMENT_LOOKAT) + np.append(rng.uniform(-0.015 * k, 0.015 * k, 2), 0.0)
    elevation = math.radians(EXPERIMENT_ELEVATION + rng.uniform(-5 * k, 5 * k))
    azimuth = math.radians(rng.uniform(-15 * k, 15 * k))
    distance = EXPERIMENT_DISTANCE * rng.uniform(1 - 0.1 * k, 1 + 0.1 * k)
    camera = _camera_around(
        target,
        distance=distance,
        elevation=elevation,
        azimuth=azimuth,
        roll=math.radians(rng.normal(0, 1)),
        config=config,
    )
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
    scene = SyntheticScene(
        placements=(placement,),
        distractors=(),
        lights=tuple(lights),
        headlight=(float(rng.uniform(0.25, 0.45)), float(rng.uniform(0.3, 0.6))),
        camera=camera,
        table_size=EXPERIMENT_TABLE_HALF,
        table_rgba=table,
        table_look=_rand_look(rng, p_plain=0.7, repeat=(1.5, 20.0), config=config),
        floor_rgba=_rand_colour(rng),
        floor_look=_rand_look(rng, p_plain=0.2, repeat=(0.5, 8.0), config=config),
        noise=float(rng.uniform(0.0, config.max_noise)),
        shadows=bool(rng.uniform() < config.shadow_probability),
    )
    if config.experiment_distractors > 0:
        # clutter around the object, outside its footprint: the tabletop layout's distractors
        hx, hy = (hi[:2] - lo[:2]) / 2 + 0.01
        placed = [_Rect(float(xy[0]), float(xy[1]), float(hx), float(hy), yaw)]
        found = []
        for _ in range(int(rng.integers(0, config.experiment_distractors + 1))):
            d = _sample_distractor(rng, xy, 0.12, placed, config=config)
            if d is not None:
                found.append(d)
        scene = dataclasses.replace(scene, distractors=tuple(found))
    return _sensor_draws(rng, scene, config)


def _t3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _rotate2d(v: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _sample_distractor(
    rng: np.random.Generator,
    centre: np.ndarray,
    spread: float,
    placed: list[_Rect],
    *,
    config: SceneConfig,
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
                look=_rand_look(rng, p_plain=0.3, repeat=(2.0, 30.0), config=config),
            )
    return None


def scene_record(scene: SyntheticScene) -> dict[str, Any]:
    """A JSON-friendly summary of a scene: the camera pose and every object's instance, pose and
    part colours (kept in the labelme JSON so a sample can be traced and reproduced)."""
    return {
        "camera": {
            "pos": list(scene.camera.pos),
            "quat": list(scene.camera.quat),
            "convention": "mujoco: looks along -z, y up",
        },
        "objects": [
            {
                "instance": p.instance,
                "object": p.object,
                "object_set": OBJECTS[p.object].category,
                "pos": list(p.pos),
                "quat": list(p.quat),
            }
            for p in scene.placements
        ],
        # the image's object set: the one set its labelled objects come from, else "mixed"
        "object_set": image_object_set(scene),
        "fovy": scene.camera.fovy,
        "distractors": len(scene.distractors),
        "lights": len(scene.lights),
        **({"blur": scene.blur} if scene.blur else {}),
        **({"jpeg_quality": scene.jpeg_quality} if scene.jpeg_quality else {}),
    }


def image_object_set(scene: SyntheticScene) -> str:
    """The object set (an object's `category`: its object file's stem) of a scene's labelled
    objects: the one they share, "mixed" for several, "none" for no object."""
    sets = {OBJECTS[p.object].category for p in scene.placements}
    return sets.pop() if len(sets) == 1 else ("mixed" if sets else "none")
