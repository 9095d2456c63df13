"""The object data model: objects made of parts, each a MuJoCo primitive or a triangle mesh.

One definition serves the renderer (geometry and grasp-type labels per part) and the grasp-planning
checks (masses, friction). Each object is a set of parts; a part is one rendered geom whose shape
implies the grasp types a hand can apply to it (docs/design.md section 4), e.g. a mug's body takes a
large wrap and its handle a small wrap or a pinch.

The objects themselves are data: object files (`gtd.object_files`, YAML `version: 1`). The built-in
sets ship in the package (`gtd/object_sets/*.yaml`); `OBJECTS` holds the household and YCB sets
and whatever a command loaded from a file since (`gtd.object_files.register_objects`).

A mesh part renders its mesh (with its texture) as the geom `{object}/{part}` and collides through
convex pieces, the geoms `{object}/{part}/collision_{i}` in group 3 (not drawn), which carry the
part's mass; the rendered geom has none and no contacts. So segmentation still gives one geom id per
part and the masks stay exact.

Conventions: lengths in metres, masses in kilograms, quaternions (w, x, y, z). The object frame has
z up and its origin on the resting surface (z = 0 is the lowest point), so an object placed at a
table-top height with any rotation about z stands on the table.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from gtd.errors import ConfigError
from gtd.taxonomy import class_index

Geom = Literal["box", "sphere", "capsule", "cylinder", "ellipsoid", "mesh"]

_SIZE_LEN = {"box": 3, "sphere": 1, "capsule": 2, "cylinder": 2, "ellipsoid": 3, "mesh": 0}
COLLISION_GROUP = 3
"""Geom group of the collision pieces of mesh parts (MuJoCo draws groups 0-2 by default)."""


@dataclass(frozen=True, eq=False)
class MeshGeometry:
    """The geometry of a mesh part, in the part's frame (scaled, before the part's pos and quat).

    Attributes:
        vertices: (V, 3) float64 metres, the rendered surface.
        faces: (F, 3) int64 vertex indices, counter-clockwise seen from outside.
        texcoords: (V, 2) float64 texture coordinates (u, v) with v down (MuJoCo's convention,
            OBJ's v flipped), or None.
        texture: absolute path of the PNG texture, or None.
        pieces: the convex collision pieces, each (N, 3) float64 vertices (MuJoCo collides their
            convex hulls).
        volume: enclosed volume in cubic metres (spreads the object's mass over its parts).
        contact: where the pieces came from: "collision mesh", "coacd" or "convex hull".
        source: the mesh file, for messages.
        key: sha256 of the arrays and texture path (equality and caching).
    """

    vertices: np.ndarray
    faces: np.ndarray
    texcoords: np.ndarray | None
    texture: str | None
    pieces: tuple[np.ndarray, ...]
    volume: float
    contact: str
    source: str
    key: str

    def __eq__(self, other: object) -> bool:
        return isinstance(other, MeshGeometry) and other.key == self.key

    def __hash__(self) -> int:
        return hash(self.key)


@dataclass(frozen=True)
class Part:
    """One geom of an object and the grasp types it affords.

    Attributes:
        name: unique within its object; the geom is named `{object}/{name}`.
        geom: MuJoCo primitive type, or "mesh".
        size: MuJoCo size tuple in metres (box: half-extents; sphere: radius; capsule and
            cylinder: radius, half-length; ellipsoid: semi-axes); () for a mesh.
        pos: (x, y, z) centre in the object frame.
        quat: (w, x, y, z) orientation in the object frame (capsule/cylinder axis is local z).
        grasp_types: names from `gtd.taxonomy.GRASP_TYPES`; never empty.
        mesh: the mesh of a "mesh" part, None for primitives.
        rgba: the part's colour; None uses the object's.
    """

    name: str
    geom: Geom
    size: tuple[float, ...]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    grasp_types: frozenset[str] = field(default_factory=frozenset)
    mesh: MeshGeometry | None = None
    rgba: tuple[float, float, float, float] | None = None

    def __post_init__(self) -> None:
        if self.geom not in _SIZE_LEN:
            raise ConfigError(f"part {self.name!r}: unknown geom {self.geom!r}")
        if len(self.size) != _SIZE_LEN[self.geom] or (self.size and min(self.size) <= 0):
            raise ConfigError(
                f"part {self.name!r}: {self.geom} needs {_SIZE_LEN[self.geom]} positive sizes, got {self.size}"
            )
        if (self.geom == "mesh") != (self.mesh is not None):
            raise ConfigError(f"part {self.name!r}: a mesh part needs its mesh, a primitive none")
        if len(self.pos) != 3 or len(self.quat) != 4:
            raise ConfigError(f"part {self.name!r}: pos needs 3 values and quat 4")
        if self.rgba is not None and len(self.rgba) != 4:
            raise ConfigError(f"part {self.name!r}: rgba needs 4 values")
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
        category: the set it came from (the object file's stem, e.g. "household", "ycb6").
        rgba: default colour (renderers randomise it).
    """

    name: str
    parts: tuple[Part, ...]
    mass: float
    friction: float
    category: str
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)

    def __post_init__(self) -> None:
        names = [p.name for p in self.parts]
        if not names or len(set(names)) != len(names):
            raise ConfigError(f"object {self.name!r}: needs parts with unique names, got {names}")
        if self.mass <= 0 or self.friction <= 0:
            raise ConfigError(f"object {self.name!r}: mass and friction must be positive")
        if not self.category:
            raise ConfigError(f"object {self.name!r}: needs a category")


# ---------------------------------------------------------------------------------------------
# geometry helpers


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
    if part.geom == "mesh":
        assert part.mesh is not None
        return part.mesh.volume
    return 4 / 3 * math.pi * s[0] * s[1] * s[2]  # ellipsoid


def part_bounds(part: Part) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds of a part in the object frame.

    Returns:
        (lo, hi), each (3,) float64 in metres. Exact for boxes, spheres, ellipsoids and capsules;
        cylinders are bounded by their end discs, which is exact too; meshes by their vertices.
    """
    r = quat_to_mat(part.quat)
    s = part.size
    centre = np.asarray(part.pos, dtype=np.float64)
    if part.mesh is not None:
        moved = part.mesh.vertices @ r.T + centre
        return moved.min(axis=0), moved.max(axis=0)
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


def objects_digest(specs: Iterable[ObjectSpec]) -> str:
    """sha256 of what the given objects are (sizes, poses, masses, colours, labels; a mesh by its
    arrays' key and its texture file's bytes): two object files that differ in any of these give
    different digests, the same objects the same one."""
    h = hashlib.sha256()
    for spec in specs:
        h.update(repr((spec.name, spec.mass, spec.friction, spec.category, spec.rgba)).encode())
        for part in spec.parts:
            labels = sorted(part.grasp_types)
            h.update(repr((part.name, part.geom, part.size, part.pos, part.quat, labels)).encode())
            h.update(repr(part.rgba).encode())
            if part.mesh is not None:
                h.update(part.mesh.key.encode())
                if part.mesh.texture is not None:
                    with open(part.mesh.texture, "rb") as f:
                        h.update(hashlib.sha256(f.read()).digest())
    return h.hexdigest()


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
    object's sliding friction. A mesh part's rendered geom carries no mass and no contacts; its
    collision pieces `{name}/{part}/collision_{i}` (group `COLLISION_GROUP`) carry both. The meshes,
    textures and materials it names come from `object_assets_xml`.

    Args:
        spec: the object.
        name: body name, unique in the model; must not contain '/'.
        pos: body position (x, y, z) in the parent frame; z is where the object's bottom rests.
        quat: body orientation (w, x, y, z).
        rgba: colour of all geoms; defaults to each part's colour, else `spec.rgba` (a textured
            part: white, so the texture shows as it is).
        free: add a `<freejoint/>` (a movable object); False welds it to the parent.
        material: name of an MJCF material for all untextured geoms (its texture shows; rgba
            tints it); textured parts keep their own material.

    Returns:
        The XML text of the body element.
    """
    if "/" in name or not name:
        raise ConfigError(f"body name {name!r} must be non-empty and free of '/'")
    masses = part_masses(spec)
    friction = f"{spec.friction:.6g} 0.005 0.0001"
    lines = [f'<body name="{name}" pos="{_fmt(pos)}" quat="{_fmt(quat)}">']
    if free:
        lines.append(f'  <freejoint name="{name}/joint"/>')
    for p in spec.parts:
        textured = p.mesh is not None and p.mesh.texture is not None
        colour = rgba or p.rgba or ((1.0, 1.0, 1.0, 1.0) if textured else spec.rgba)
        frame = f'pos="{_fmt(p.pos)}" quat="{_fmt(p.quat)}"'
        common = f'friction="{friction}" rgba="{_fmt(colour)}"'
        mat = f"{spec.name}/{p.name}" if textured else material
        mat_attr = "" if mat is None else f' material="{mat}"'
        if p.mesh is None:
            lines.append(
                f'  <geom name="{name}/{p.name}" type="{p.geom}" size="{_fmt(p.size)}" {frame} '
                f'mass="{masses[p.name]:.6g}" {common}{mat_attr}/>'
            )
            continue
        lines.append(
            f'  <geom name="{name}/{p.name}" type="mesh" mesh="{spec.name}/{p.name}" {frame} '
            f'mass="0" contype="0" conaffinity="0" {common}{mat_attr}/>'
        )
        for i, share in enumerate(_piece_shares(p.mesh)):
            lines.append(
                f'  <geom name="{name}/{p.name}/collision_{i}" type="mesh" '
                f'mesh="{spec.name}/{p.name}/collision_{i}" {frame} '
                f'mass="{masses[p.name] * share:.6g}" group="{COLLISION_GROUP}" {common}/>'
            )
    lines.append("</body>")
    return "\n".join(lines)


def _piece_shares(mesh: MeshGeometry) -> list[float]:
    """Each collision piece's share of its part's mass, by the volume of its convex hull."""
    from scipy.spatial import ConvexHull

    volumes = [ConvexHull(p).volume for p in mesh.pieces]
    total = sum(volumes)
    return [v / total for v in volumes]


def object_assets_xml(specs: Iterable[ObjectSpec]) -> str:
    """MJCF `<asset>` entries the bodies of `object_body_xml` need: per mesh part its mesh
    `{object}/{part}` (vertices, faces, texture coordinates inline), its collision pieces
    `{object}/{part}/collision_{i}` and, where textured, a texture and a material `{object}/{part}`.

    Args:
        specs: the objects of a model; each object's assets appear once, whatever its instances.

    Returns:
        The XML text ("" when no object has a mesh part).
    """
    lines: list[str] = []
    seen: set[str] = set()
    for spec in specs:
        if spec.name in seen:
            continue
        seen.add(spec.name)
        for p in spec.parts:
            if p.mesh is None:
                continue
            key = f"{spec.name}/{p.name}"
            m = p.mesh
            tex = "" if m.texcoords is None else f' texcoord="{_fmt(m.texcoords.ravel())}"'
            lines.append(
                f'<mesh name="{key}" vertex="{_fmt(m.vertices.ravel())}" '
                f'face="{" ".join(str(int(i)) for i in m.faces.ravel())}"{tex}/>'
            )
            for i, piece in enumerate(m.pieces):
                lines.append(f'<mesh name="{key}/collision_{i}" vertex="{_fmt(piece.ravel())}"/>')
            if m.texture is not None:
                lines.append(f'<texture name="{key}" type="2d" file="{m.texture}"/>')
                lines.append(f'<material name="{key}" texture="{key}"/>')
    return "\n".join(lines)


def _builtin_objects() -> dict[str, ObjectSpec]:
    # deferred: gtd.object_files builds on the classes above
    from gtd.object_files import load_set

    return {o.name: o for s in ("household", "ycb6") for o in load_set(s)}


OBJECTS: dict[str, ObjectSpec] = _builtin_objects()
"""All objects by name: the household set, then the YCB objects, then those registered from files
(`gtd.object_files.register_objects`)."""

HOUSEHOLD: tuple[str, ...] = tuple(n for n, o in OBJECTS.items() if o.category == "household")
"""The 12 household objects (the GTD-like set, `gtd/object_sets/household.yaml`)."""

YCB6: tuple[str, ...] = tuple(n for n, o in OBJECTS.items() if o.category == "ycb6")
"""The six YCB objects of the paper's grasping experiment (docs/design.md section 9), in its order
(`gtd/object_sets/ycb6.yaml`): the set the planner was tuned on."""
