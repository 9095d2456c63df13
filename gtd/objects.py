"""The object set: household objects and the six YCB objects, built from MuJoCo primitives.

One definition serves the renderer (geometry and grasp-type labels per part) and the grasp-planning
checks (masses, friction). Each object is a set of parts; a part is one MuJoCo geom whose shape
implies the grasp types a hand can apply to it (DESIGN.md section 4), e.g. a mug's body takes a
large wrap and its handle a small wrap or a pinch.

Conventions: lengths in metres, masses in kilograms, quaternions (w, x, y, z). The object frame has
z up and its origin on the resting surface (z = 0 is the lowest point), so an object placed at a
table-top height with any rotation about z stands on the table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from gtd.errors import ConfigError
from gtd.taxonomy import class_index

Geom = Literal["box", "sphere", "capsule", "cylinder", "ellipsoid"]
Category = Literal["household", "ycb"]

_SIZE_LEN = {"box": 3, "sphere": 1, "capsule": 2, "cylinder": 2, "ellipsoid": 3}


@dataclass(frozen=True)
class Part:
    """One geom of an object and the grasp types it affords.

    Attributes:
        name: unique within its object; the geom is named `{object}/{name}`.
        geom: MuJoCo primitive type.
        size: MuJoCo size tuple in metres (box: half-extents; sphere: radius; capsule and
            cylinder: radius, half-length; ellipsoid: semi-axes).
        pos: (x, y, z) centre in the object frame.
        quat: (w, x, y, z) orientation in the object frame (capsule/cylinder axis is local z).
        grasp_types: names from `gtd.taxonomy.GRASP_TYPES`; never empty.
    """

    name: str
    geom: Geom
    size: tuple[float, ...]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    grasp_types: frozenset[str] = field(default_factory=frozenset)

    def __post_init__(self) -> None:
        if self.geom not in _SIZE_LEN:
            raise ConfigError(f"part {self.name!r}: unknown geom {self.geom!r}")
        if len(self.size) != _SIZE_LEN[self.geom] or min(self.size) <= 0:
            raise ConfigError(
                f"part {self.name!r}: {self.geom} needs {_SIZE_LEN[self.geom]} positive sizes, got {self.size}"
            )
        if len(self.pos) != 3 or len(self.quat) != 4:
            raise ConfigError(f"part {self.name!r}: pos needs 3 values and quat 4")
        if not self.grasp_types:
            raise ConfigError(f"part {self.name!r}: needs at least one grasp type")
        for t in self.grasp_types:
            class_index(t)  # raises with the list of valid names
        if "/" in self.name:
            raise ConfigError(f"part {self.name!r}: '/' separates object and part in geom names")


@dataclass(frozen=True)
class ObjectSpec:
    """An object: parts, physics and a default colour.

    Attributes:
        name: key in `OBJECTS`.
        parts: the geoms; names unique.
        mass: total mass in kg, spread over the parts by volume.
        friction: sliding friction coefficient (MuJoCo geom friction[0]).
        category: "household" (the GTD-like set) or "ycb" (the grasping experiment's objects).
        rgba: default colour (renderers randomise it).
    """

    name: str
    parts: tuple[Part, ...]
    mass: float
    friction: float
    category: Category
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)

    def __post_init__(self) -> None:
        names = [p.name for p in self.parts]
        if not names or len(set(names)) != len(names):
            raise ConfigError(f"object {self.name!r}: needs parts with unique names, got {names}")
        if self.mass <= 0 or self.friction <= 0:
            raise ConfigError(f"object {self.name!r}: mass and friction must be positive")
        if self.category not in ("household", "ycb"):
            raise ConfigError(f"object {self.name!r}: unknown category {self.category!r}")


# ---------------------------------------------------------------------------------------------
# geometry helpers


def _quat_axis_angle(
    axis: tuple[float, float, float], angle: float
) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) of a rotation by `angle` radians about a unit `axis`."""
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def _quat_mul(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    """Hamilton product a * b (apply b first, then a)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def quat_to_mat(quat: tuple[float, ...]) -> np.ndarray:
    """Rotation matrix (3, 3) of a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in quat)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


_ALONG_X = _quat_axis_angle((0.0, 1.0, 0.0), math.pi / 2)  # local z axis -> object x axis
_ALONG_Y = _quat_axis_angle((1.0, 0.0, 0.0), math.pi / 2)  # local z axis -> object y axis


def part_volume(part: Part) -> float:
    """Volume of a part in cubic metres."""
    s = part.size
    if part.geom == "box":
        return 8 * s[0] * s[1] * s[2]
    if part.geom == "sphere":
        return 4 / 3 * math.pi * s[0] ** 3
    if part.geom == "capsule":
        return math.pi * s[0] ** 2 * 2 * s[1] + 4 / 3 * math.pi * s[0] ** 3
    if part.geom == "cylinder":
        return math.pi * s[0] ** 2 * 2 * s[1]
    return 4 / 3 * math.pi * s[0] * s[1] * s[2]  # ellipsoid


def part_bounds(part: Part) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds of a part in the object frame.

    Returns:
        (lo, hi), each (3,) float64 in metres. Exact for boxes, spheres, ellipsoids and capsules;
        cylinders are bounded by their end discs, which is exact too.
    """
    r = quat_to_mat(part.quat)
    s = part.size
    centre = np.asarray(part.pos, dtype=np.float64)
    if part.geom == "sphere":
        half = np.full(3, s[0])
    elif part.geom in ("box", "ellipsoid"):
        # box: |R| @ h; ellipsoid: the support function sqrt(sum((R_ij * a_j)^2)).
        h = np.asarray(s, dtype=np.float64)
        half = np.abs(r) @ h if part.geom == "box" else np.sqrt((r * h) ** 2 @ np.ones(3))
    else:
        axis = r[:, 2]
        radius, half_len = s[0], s[1]
        if part.geom == "capsule":
            half = np.abs(axis) * half_len + radius
        else:  # a disc of radius r perpendicular to the axis spans r * sqrt(1 - a_i^2)
            half = np.abs(axis) * half_len + radius * np.sqrt(np.clip(1 - axis**2, 0, 1))
    return centre - half, centre + half


def object_bounds(spec: ObjectSpec) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (lo, hi), each (3,), of all parts of an object in its own frame."""
    bounds = [part_bounds(p) for p in spec.parts]
    return np.min([b[0] for b in bounds], axis=0), np.max([b[1] for b in bounds], axis=0)


def footprint_radius(spec: ObjectSpec) -> float:
    """Radius in metres of the disc about the object's z axis that contains it (for placement)."""
    lo, hi = object_bounds(spec)
    return float(
        np.hypot(np.maximum(np.abs(lo[0]), np.abs(hi[0])), np.maximum(np.abs(lo[1]), np.abs(hi[1])))
    )


def part_grasp_bits(spec: ObjectSpec) -> dict[str, int]:
    """Bit set of grasp types per part: bit k set for `GRASP_TYPES[k]`.

    Returns:
        {part name: int in 1..63}.
    """
    return {p.name: sum(1 << class_index(t) for t in p.grasp_types) for p in spec.parts}


def part_masses(spec: ObjectSpec) -> dict[str, float]:
    """The object's mass spread over its parts in proportion to their volumes, in kg."""
    volumes = {p.name: part_volume(p) for p in spec.parts}
    total = sum(volumes.values())
    return {name: spec.mass * v / total for name, v in volumes.items()}


def _fmt(values: tuple[float, ...] | np.ndarray) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


def object_body_xml(
    spec: ObjectSpec,
    *,
    name: str,
    pos: tuple[float, float, float],
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0),
    rgba: tuple[float, float, float, float] | None = None,
    free: bool = True,
    material: str | None = None,
) -> str:
    """MJCF `<body>` fragment for one instance of an object.

    Geoms are named `{name}/{part}` so that segmentation geom ids map back to parts. Each geom gets
    its share of the mass by volume (so MuJoCo computes the body's inertia from the geoms) and the
    object's sliding friction.

    Args:
        spec: the object.
        name: body name, unique in the model; must not contain '/'.
        pos: body position (x, y, z) in the parent frame; z is where the object's bottom rests.
        quat: body orientation (w, x, y, z).
        rgba: colour of all geoms; defaults to `spec.rgba`.
        free: add a `<freejoint/>` (a movable object); False welds it to the parent.
        material: name of an MJCF material for all geoms (its texture shows; rgba tints it).

    Returns:
        The XML text of the body element.
    """
    if "/" in name or not name:
        raise ConfigError(f"body name {name!r} must be non-empty and free of '/'")
    colour = spec.rgba if rgba is None else rgba
    masses = part_masses(spec)
    friction = f"{spec.friction:.6g} 0.005 0.0001"
    lines = [f'<body name="{name}" pos="{_fmt(pos)}" quat="{_fmt(quat)}">']
    if free:
        lines.append(f'  <freejoint name="{name}/joint"/>')
    for p in spec.parts:
        attrs = [
            f'name="{name}/{p.name}"',
            f'type="{p.geom}"',
            f'size="{_fmt(p.size)}"',
            f'pos="{_fmt(p.pos)}"',
            f'quat="{_fmt(p.quat)}"',
            f'mass="{masses[p.name]:.6g}"',
            f'friction="{friction}"',
            f'rgba="{_fmt(colour)}"',
        ]
        if material is not None:
            attrs.append(f'material="{material}"')
        lines.append("  <geom " + " ".join(attrs) + "/>")
    lines.append("</body>")
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# the objects


def _g(*names: str) -> frozenset[str]:
    return frozenset(names)


def _upright_cylinder(
    name: str, radius: float, height: float, z0: float, types: frozenset[str]
) -> Part:
    return Part(
        name, "cylinder", (radius, height / 2), (0.0, 0.0, z0 + height / 2), grasp_types=types
    )


def _can(
    name: str,
    diameter: float,
    height: float,
    mass: float,
    category: Category,
    rgba: tuple[float, float, float, float],
    lid: frozenset[str],
    body: frozenset[str],
) -> ObjectSpec:
    """A closed cylinder: the mantle (body) plus a thin lid disc, slightly inset so its rim shows."""
    r = diameter / 2
    lid_h = 0.004
    return ObjectSpec(
        name,
        (
            _upright_cylinder("body", r, height - lid_h, 0.0, body),
            _upright_cylinder("lid", r * 0.9, lid_h, height - lid_h, lid),
        ),
        mass=mass,
        friction=0.5,
        category=category,
        rgba=rgba,
    )


def _mug() -> ObjectSpec:
    r, h = 0.04, 0.10
    handle = _g("small_wrap", "pinch")
    hr = 0.007  # handle bar radius
    hx = r + 0.022  # handle bar x
    return ObjectSpec(
        "mug",
        (
            _upright_cylinder("body", r, h, 0.0, _g("large_wrap")),
            Part("handle", "capsule", (hr, 0.026), (hx, 0.0, h / 2), grasp_types=handle),
            Part(
                "handle_top",
                "capsule",
                (hr, (hx - r) / 2),
                ((hx + r) / 2, 0.0, h / 2 + 0.026),
                _ALONG_X,
                handle,
            ),
            Part(
                "handle_bottom",
                "capsule",
                (hr, (hx - r) / 2),
                ((hx + r) / 2, 0.0, h / 2 - 0.026),
                _ALONG_X,
                handle,
            ),
        ),
        mass=0.35,
        friction=0.6,
        category="household",
        rgba=(0.9, 0.9, 0.85, 1.0),
    )


def _bottle() -> ObjectSpec:
    r = 0.035
    return ObjectSpec(
        "bottle",
        (
            _upright_cylinder("body", r, 0.16, 0.0, _g("large_wrap")),
            Part(
                "shoulder",
                "ellipsoid",
                (r, r, 0.03),
                (0.0, 0.0, 0.16),
                grasp_types=_g("large_wrap"),
            ),
            _upright_cylinder("neck", 0.014, 0.035, 0.18, _g("small_wrap", "pinch")),
            _upright_cylinder("cap", 0.016, 0.02, 0.212, _g("precision", "tripod")),
        ),
        mass=0.5,
        friction=0.5,
        category="household",
        rgba=(0.3, 0.6, 0.9, 1.0),
    )


def _bowl() -> ObjectSpec:
    """A bowl: a base disc and a ring of tilted wall panels (primitives only, no meshes)."""
    n, base_r, wall_hh, tilt, thick = 12, 0.045, 0.03, math.radians(35), 0.003
    base = _upright_cylinder("base", base_r, 0.006, 0.0, _g("power"))
    walls = []
    half_w = math.pi * (base_r + wall_hh * math.sin(tilt)) / n * 1.08  # panels overlap a little
    for i in range(n):
        yaw = 2 * math.pi * i / n
        q = _quat_mul(
            _quat_axis_angle((0.0, 0.0, 1.0), yaw), _quat_axis_angle((0.0, 1.0, 0.0), tilt)
        )
        radial = base_r + wall_hh * math.sin(tilt)
        z = wall_hh * math.cos(tilt) + thick * math.sin(tilt)
        walls.append(
            Part(
                f"wall_{i:02d}",
                "box",
                (thick, half_w, wall_hh),
                (radial * math.cos(yaw), radial * math.sin(yaw), z),
                q,
                _g("pinch", "precision"),
            )
        )
    return ObjectSpec(
        "bowl",
        (base, *walls),
        mass=0.3,
        friction=0.6,
        category="household",
        rgba=(0.95, 0.75, 0.4, 1.0),
    )


def _banana(
    name: str, length: float, diameter: float, mass: float, category: Category
) -> ObjectSpec:
    """A banana lying on the table: capsules along a circular arc in the x-y plane plus a stem;
    `length` is the end-to-end extent (stem included), `diameter` the thickness."""
    arc_r = length / math.radians(70)
    for _ in range(30):  # fix the arc radius so the bounding length is `length`
        spec = _banana_arc(name, arc_r, diameter, mass, category)
        lo, hi = object_bounds(spec)
        arc_r *= length / (hi[0] - lo[0])
    return spec


def _banana_arc(
    name: str, arc_r: float, diameter: float, mass: float, category: Category
) -> ObjectSpec:
    r = diameter / 2
    n, bend = 5, math.radians(70)  # segments and total arc angle
    parts = []
    seg_angle = bend / n
    for i in range(n):
        a = -bend / 2 + (i + 0.5) * seg_angle
        # arc centre at (0, -arc_r); segment tangent is perpendicular to the radius
        x, y = arc_r * math.sin(a), arc_r * math.cos(a) - arc_r
        q = _quat_mul(_quat_axis_angle((0.0, 0.0, 1.0), -a), _ALONG_X)
        seg_r = r * (0.75 if i in (0, n - 1) else 1.0)  # tapered ends
        half = arc_r * seg_angle / 2 * 0.95
        # tapered segments sit on the table too
        parts.append(
            Part(f"body_{i}", "capsule", (seg_r, half), (x, y, seg_r), q, _g("small_wrap"))
        )
    a_end = bend / 2
    stem_len = 0.012
    sx = arc_r * math.sin(a_end) + stem_len * math.cos(a_end)
    sy = arc_r * math.cos(a_end) - arc_r - stem_len * math.sin(a_end)
    stem_q = _quat_mul(_quat_axis_angle((0.0, 0.0, 1.0), -a_end), _ALONG_X)
    parts.append(
        Part("stem", "capsule", (0.005, stem_len), (sx, sy, r * 0.75), stem_q, _g("pinch"))
    )
    return ObjectSpec(
        name, tuple(parts), mass=mass, friction=0.7, category=category, rgba=(0.95, 0.85, 0.2, 1.0)
    )


def _fruit(
    name: str, diameter: float, mass: float, rgba: tuple[float, float, float, float], stem: bool
) -> ObjectSpec:
    r = diameter / 2
    parts = [Part("body", "sphere", (r,), (0.0, 0.0, r), grasp_types=_g("power", "precision"))]
    if stem:
        parts.append(
            Part(
                "stem",
                "capsule",
                (0.002, 0.006),
                (0.0, 0.0, 2 * r + 0.003),
                grasp_types=_g("pinch"),
            )
        )
    return ObjectSpec(name, tuple(parts), mass=mass, friction=0.8, category="ycb", rgba=rgba)


def _build_objects() -> dict[str, ObjectSpec]:
    hh: list[ObjectSpec] = [
        _mug(),
        _bottle(),
        _can(
            "soda_can",
            0.066,
            0.122,
            0.35,
            "household",
            (0.8, 0.1, 0.1, 1.0),
            lid=_g("precision", "tripod"),
            body=_g("large_wrap"),
        ),
        ObjectSpec(
            "small_ball",
            (
                Part(
                    "body", "sphere", (0.021,), (0, 0, 0.021), grasp_types=_g("tripod", "precision")
                ),
            ),
            mass=0.046,
            friction=0.8,
            category="household",
            rgba=(1.0, 1.0, 1.0, 1.0),
        ),
        ObjectSpec(
            "large_ball",
            (Part("body", "sphere", (0.05,), (0, 0, 0.05), grasp_types=_g("power")),),
            mass=0.2,
            friction=0.9,
            category="household",
            rgba=(0.2, 0.5, 0.9, 1.0),
        ),
        ObjectSpec(
            "tea_box",
            (
                Part(
                    "body",
                    "box",
                    (0.035, 0.07, 0.04),
                    (0, 0, 0.04),
                    grasp_types=_g("large_wrap", "precision"),
                ),
            ),
            mass=0.12,
            friction=0.5,
            category="household",
            rgba=(0.3, 0.7, 0.3, 1.0),
        ),
        ObjectSpec(
            "pen",
            (
                Part(
                    "body",
                    "capsule",
                    (0.0055, 0.06),
                    (0.0, 0.0, 0.0065),
                    _ALONG_X,
                    _g("tripod", "pinch"),
                ),
                Part(
                    "cap", "cylinder", (0.0065, 0.022), (0.058, 0.0, 0.0065), _ALONG_X, _g("pinch")
                ),
            ),
            mass=0.012,
            friction=0.4,
            category="household",
            rgba=(0.1, 0.1, 0.6, 1.0),
        ),
        _bowl(),
        ObjectSpec(
            "knife",
            (
                Part(
                    "handle",
                    "box",
                    (0.05, 0.011, 0.008),
                    (-0.05, 0.0, 0.008),
                    grasp_types=_g("small_wrap"),
                ),
                Part(
                    "blade",
                    "box",
                    (0.065, 0.012, 0.0012),
                    (0.065, 0.0, 0.0012),
                    grasp_types=_g("pinch"),
                ),
            ),
            mass=0.08,
            friction=0.4,
            category="household",
            rgba=(0.2, 0.2, 0.2, 1.0),
        ),
        ObjectSpec(
            "screwdriver",
            (
                Part(
                    "handle",
                    "cylinder",
                    (0.015, 0.05),
                    (-0.04, 0.0, 0.015),
                    _ALONG_X,
                    _g("small_wrap", "power"),
                ),
                Part(
                    "shaft", "cylinder", (0.0035, 0.055), (0.065, 0.0, 0.015), _ALONG_X, _g("pinch")
                ),
            ),
            mass=0.1,
            friction=0.6,
            category="household",
            rgba=(0.9, 0.3, 0.1, 1.0),
        ),
        ObjectSpec(
            "mouse",
            (
                Part(
                    "body",
                    "ellipsoid",
                    (0.032, 0.055, 0.02),
                    (0, 0, 0.02),
                    grasp_types=_g("power", "precision"),
                ),
            ),
            mass=0.09,
            friction=0.5,
            category="household",
            rgba=(0.15, 0.15, 0.15, 1.0),
        ),
        ObjectSpec(
            "sponge",
            (
                Part(
                    "body",
                    "box",
                    (0.045, 0.03, 0.015),
                    (0, 0, 0.015),
                    grasp_types=_g("pinch", "precision"),
                ),
            ),
            mass=0.01,
            friction=1.0,
            category="household",
            rgba=(0.95, 0.9, 0.2, 1.0),
        ),
    ]
    ycb: list[ObjectSpec] = [
        # DESIGN.md section 9: the paper's grasping test objects at their YCB sizes and masses.
        _can(
            "tomato_soup_can",
            0.066,
            0.101,
            0.349,
            "ycb",
            (0.75, 0.1, 0.1, 1.0),
            lid=_g("precision", "tripod"),
            body=_g("large_wrap"),
        ),
        _can(
            "tuna_fish_can",
            0.085,
            0.033,
            0.171,
            "ycb",
            (0.7, 0.7, 0.75, 1.0),
            lid=_g("precision"),
            body=_g("precision", "power"),
        ),
        _banana("banana", 0.19, 0.036, 0.066, "ycb"),
        _fruit("apple", 0.075, 0.068, (0.8, 0.1, 0.1, 1.0), stem=True),
        _fruit("orange", 0.073, 0.047, (1.0, 0.55, 0.0, 1.0), stem=False),
        _can(
            "chips_can",
            0.075,
            0.25,
            0.205,
            "ycb",
            (0.9, 0.2, 0.1, 1.0),
            lid=_g("precision", "tripod"),
            body=_g("large_wrap"),
        ),
    ]
    return {o.name: o for o in (*hh, *ycb)}


OBJECTS: dict[str, ObjectSpec] = _build_objects()
"""All objects by name: the household set, then the YCB objects."""

HOUSEHOLD: tuple[str, ...] = tuple(n for n, o in OBJECTS.items() if o.category == "household")
"""The 12 household objects (the GTD-like set)."""

YCB6: tuple[str, ...] = (
    "tomato_soup_can",
    "tuna_fish_can",
    "banana",
    "apple",
    "orange",
    "chips_can",
)
"""The six YCB objects of the paper's grasping experiment (DESIGN.md section 9), in its order."""
