"""Object files: the YAML that describes objects (`version: 1`), its one typed loader, and the
`auto` grasp-type rule.

```yaml
version: 1
objects:
  - name: ketchup                # [a-z0-9_]+, unique
    mass: 0.30                   # kg, spread over the parts by volume
    friction: 1.0                # optional (default 0.5)
    parts:
      - name: body               # [a-z0-9_]+, unique in the object
        mesh: meshes/ketchup.obj     # OBJ or STL, relative to this file (absolute paths too)
        collision: meshes/ketchup_col.obj   # optional
        texture: meshes/ketchup.png  # optional PNG, mapped by the OBJ's texture coordinates
        rgba: [0.8, 0.1, 0.1, 1]     # optional; when there is no texture
        scale: 1.0                   # number or [sx, sy, sz]: file units to metres
        pos: [0, 0, 0]
        quat: [1, 0, 0, 0]           # w x y z; the object's z is up, z = 0 its lowest point
        grasp_types: [large_wrap, power]   # or: auto
      - name: cap
        geom: cylinder               # box, sphere, capsule, cylinder, ellipsoid
        size: [0.012, 0.01]          # MuJoCo sizes (half-extents, radius, half-length)
        pos: [0, 0, 0.15]
        grasp_types: [precision]
```

A part has either `mesh` (with optional `collision`, `texture`, `scale`) or `geom` with `size`.
The object is moved as a whole so that its lowest point is z = 0. Everything is checked before
anything is used; a bad file raises `GtdError(file, "object NAME: key: reason")`.

Meshes are read with trimesh and must be watertight with a positive volume (the volume spreads the
mass). A part's contact geometry is, in this order:
1. its `collision` mesh: each connected component is one convex piece (MuJoCo collides the convex
   hull of each), which must be watertight too;
2. else, for a mesh that is not convex (its volume under 97 % of its convex hull's), a convex
   decomposition with CoACD (the optional `mesh` extra), cached beside the mesh as
   `MESH.coacd.npz`, keyed by the mesh file's sha256 and the decomposition's settings, written
   atomically (where the folder is read-only the decomposition is redone at each load);
3. else its convex hull (exact for convex meshes).

`grasp_types: auto` labels a part from its principal extents a >= b >= c (trimesh's oriented
bounding box of the scaled mesh; a primitive's own extents) against the hand's span
`HAND_SPAN` (0.11 m, about what a human-sized hand closes around), the first rule that applies:
1. tiny, a <= 0.045 m: tripod, precision (a fingertip grasp of a small compact part);
2. thin, c <= 0.006 m: pinch (a flat edge or a sheet);
3. slender, b <= 0.035 m and a >= 2.5 b: small wrap, and pinch where b <= 0.02 m (a handle, a pen);
4. elongated, a >= 1.35 b, c >= 0.5 b and b <= span: large wrap (a can, a bottle);
5. flat, c < 0.5 b: within the span (b <= span) precision, and pinch where c <= 0.03 m (a tuna
   can's top, a sponge); wider than the span pinch where c <= 0.04 m (a book's edge), else
   precision (fingertips on top);
6. compact within the span, a <= span: power, and precision where a <= 0.08 m (fruit, a ball);
7. anything larger: pinch where c <= 0.04 m, else precision.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import io
import math
import os
import re
import warnings
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from gtd.errors import ConfigError, GtdError
from gtd.io import atomic_write_bytes, read_text
from gtd.taxonomy import GRASP_TYPES

if TYPE_CHECKING:
    from gtd.objects import MeshGeometry, ObjectSpec, Part

# gtd.objects loads the built-in sets with this module when it is imported, so this module imports
# it only inside functions (either module may be imported first).

SETS_DIR = Path(__file__).parent / "object_sets"
"""Where the built-in object files live (package data)."""

BUILTIN_SETS: tuple[str, ...] = ("household", "ycb6", "train", "train_shapes", "tune", "test")
"""Names of the shipped object files `SETS_DIR/NAME.yaml`: the household set and the six YCB
objects (the planner was tuned on these), and the object-level split (train: what vision models
render, with train_shapes: generated primitive objects that vision models render beside it; tune:
what planner development may look at; test: reported, run once per frozen version)."""

HAND_SPAN = 0.11
"""The widest part (m) the `auto` rule lets a hand wrap or hold in its palm."""

DEFAULT_FRICTION = 0.5
CONVEX_RATIO = 0.97
"""A mesh whose volume is at least this share of its convex hull's collides as its hull."""
COACD_SETTINGS: dict[str, Any] = {"threshold": 0.05, "max_convex_hull": 16, "seed": 0}

_NAME = re.compile(r"^[a-z0-9_]+$")
_OBJECT_KEYS = {"name", "mass", "friction", "parts"}
_PART_KEYS = {
    "name",
    "mesh",
    "collision",
    "texture",
    "rgba",
    "scale",
    "pos",
    "quat",
    "grasp_types",
    "geom",
    "size",
}
_MESH_ONLY = ("collision", "texture", "scale")
_PRIMITIVES = {"box": 3, "sphere": 1, "capsule": 2, "cylinder": 2, "ellipsoid": 3}
_MAX_FILE = 16 << 20  # bytes of YAML


class _Bad(Exception):
    """A problem inside one object: (key, reason); the loader adds the file and object name."""

    def __init__(self, key: str, reason: str) -> None:
        super().__init__(key, reason)
        self.key, self.reason = key, reason


# ---------------------------------------------------------------------------------------------
# the auto rule


def auto_grasp_types(
    extents: Sequence[float] | np.ndarray, *, span: float = HAND_SPAN
) -> frozenset[str]:
    """Grasp types of a part from its principal extents (the module docstring's rule).

    Args:
        extents: (3,) full extents in metres, any order.
        span: the hand's span in metres.

    Returns:
        A non-empty set of grasp-type names.
    """
    a, b, c = sorted((float(v) for v in extents), reverse=True)
    if a <= 0.045:
        return frozenset({"tripod", "precision"})
    if c <= 0.006:
        return frozenset({"pinch"})
    if b <= 0.035 and a >= 2.5 * b:
        return frozenset({"small_wrap", "pinch"} if b <= 0.02 else {"small_wrap"})
    if a >= 1.35 * b and c >= 0.5 * b and b <= span:
        return frozenset({"large_wrap"})
    if c < 0.5 * b:
        if b <= span:
            return frozenset({"precision", "pinch"} if c <= 0.03 else {"precision"})
        return frozenset({"pinch"} if c <= 0.04 else {"precision"})
    if a <= span:
        return frozenset({"power", "precision"} if a <= 0.08 else {"power"})
    return frozenset({"pinch"} if c <= 0.04 else {"precision"})


def primitive_extents(geom: str, size: Sequence[float]) -> np.ndarray:
    """Full extents (3,) in metres of a MuJoCo primitive in its own frame."""
    s = [float(v) for v in size]
    if geom == "sphere":
        return np.full(3, 2 * s[0])
    if geom == "cylinder":
        return np.array([2 * s[0], 2 * s[0], 2 * s[1]])
    if geom == "capsule":
        return np.array([2 * s[0], 2 * s[0], 2 * s[1] + 2 * s[0]])
    return 2 * np.asarray(s, dtype=np.float64)  # box, ellipsoid


def mesh_extents(vertices: np.ndarray) -> np.ndarray:
    """Principal extents (3,) in metres, largest first: trimesh's oriented bounding box."""
    import trimesh

    cloud = trimesh.PointCloud(np.asarray(vertices, dtype=np.float64))
    return np.sort(np.asarray(cloud.bounding_box_oriented.primitive.extents, dtype=np.float64))[
        ::-1
    ]


# ---------------------------------------------------------------------------------------------
# values


def _number(value: Any, key: str, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _Bad(key, f"needs a number, got {value!r}")
    if positive and value <= 0:
        raise _Bad(key, f"must be positive, got {value!r}")
    return float(value)


def _vector(value: Any, key: str, n: int) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != n:
        raise _Bad(key, f"needs a list of {n} numbers, got {value!r}")
    return tuple(_number(v, key) for v in value)


def _name(value: Any, key: str) -> str:
    if not isinstance(value, str) or not _NAME.match(value):
        raise _Bad(key, f"needs a name of a-z, 0-9 and _, got {value!r}")
    return value


def _grasp_types(value: Any, key: str) -> frozenset[str] | None:
    """The listed types, or None for `auto`."""
    if value == "auto":
        return None
    if not isinstance(value, list) or not value:
        raise _Bad(key, f"needs a non-empty list of grasp types or 'auto', got {value!r}")
    for t in value:
        if t not in GRASP_TYPES:
            raise _Bad(key, f"unknown grasp type {t!r}; choose from {', '.join(GRASP_TYPES)}")
    return frozenset(value)


def _unit_quat(value: Any, key: str) -> tuple[float, float, float, float]:
    q = _vector(value, key, 4)
    n = math.sqrt(sum(v * v for v in q))
    if n < 1e-9:
        raise _Bad(key, "a zero quaternion is no rotation")
    if abs(n - 1) > 1e-6:
        q = tuple(v / n for v in q)
    return q  # type: ignore[return-value]


# ---------------------------------------------------------------------------------------------
# meshes


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _resolve(base: Path, value: Any, key: str) -> Path:
    if not isinstance(value, str) or not value:
        raise _Bad(key, f"needs a file path, got {value!r}")
    path = Path(value) if Path(value).is_absolute() else base / value
    if not path.is_file():
        raise _Bad(key, f"file not found: {path}")
    return path


class MeshError(ValueError):
    """Why a mesh cannot be an object's solid (the reason only; callers name the file)."""


def read_mesh(path: Path) -> Any:
    """A mesh file as one trimesh.Trimesh (a file of several meshes concatenated), unprocessed.

    Raises:
        MeshError: trimesh cannot read it, or it holds no triangles.
    """
    import trimesh

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as e:  # trimesh raises many types on broken files
        raise MeshError(f"cannot read it: {' '.join(str(e).split()) or type(e).__name__}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise MeshError("holds no triangles")
    return loaded


def closed_solid(mesh: Any) -> Any:
    """The mesh merged by position (texture seams closed), checked closed with a volume.

    Raises:
        MeshError: it is flat, open, inconsistently wound or has no volume.
    """
    import trimesh

    solid = trimesh.Trimesh(mesh.vertices.copy(), mesh.faces.copy(), process=True)
    solid.merge_vertices(merge_tex=True, merge_norm=True)
    solid.remove_unreferenced_vertices()
    if len(solid.faces) < 4 or float(solid.area) <= 0:
        raise MeshError("degenerate: no area")
    if not solid.is_watertight:
        edges = trimesh.grouping.group_rows(solid.edges_sorted, require_count=2)
        bad = len(solid.edges_unique) - len(edges)
        raise MeshError(
            f"not watertight ({bad} edges not shared by exactly two faces); object files need "
            "closed meshes: close it (gtd-data import-meshes repairs open ones)"
        )
    if not solid.is_winding_consistent:
        raise MeshError("faces not consistently oriented")
    with np.errstate(all="ignore"):  # trimesh divides by a zero volume
        if solid.volume < 0:
            solid.invert()
        if not solid.volume > 1e-12:
            raise MeshError("degenerate: no volume")
    return solid


def _read_mesh(path: Path, key: str) -> Any:
    """`read_mesh` of an OBJ or STL file, its problems as `key`'s."""
    if path.suffix.lower() not in (".obj", ".stl"):
        raise _Bad(key, f"needs an .obj or .stl file, got {path.name}")
    try:
        return read_mesh(path)
    except MeshError as e:
        raise _Bad(key, f"{path}: {e}") from None


def _solid(mesh: Any, path: Path, key: str) -> Any:
    """`closed_solid` of a mesh read from `path`, its problems as `key`'s."""
    try:
        return closed_solid(mesh)
    except MeshError as e:
        raise _Bad(key, f"{path}: {e}") from None


def _decompose(path: Path, solid: Any) -> list[np.ndarray] | None:
    """CoACD's convex pieces of a mesh file, in file units: from the cache beside it, else
    computed (and cached); None where neither the cache nor CoACD is there."""
    key = f"{_sha256(path)} {sorted(COACD_SETTINGS.items())}"
    cache = path.with_name(path.name + ".coacd.npz")
    if cache.is_file():
        try:
            with np.load(cache) as z:
                if str(z["key"]) == key:
                    return [z[f"piece_{i}"] for i in range(int(z["n"]))]
        except (OSError, ValueError, KeyError):
            pass  # a broken cache is recomputed
    try:
        import coacd
    except ImportError:
        return None
    coacd.set_log_level("error")
    parts = coacd.run_coacd(
        coacd.Mesh(np.asarray(solid.vertices), np.asarray(solid.faces)), **COACD_SETTINGS
    )
    pieces = [np.asarray(v, dtype=np.float64) for v, _ in parts]
    buf = io.BytesIO()
    arrays: dict[str, Any] = {f"piece_{i}": p for i, p in enumerate(pieces)}
    np.savez_compressed(buf, key=np.array(key), n=np.array(len(pieces)), **arrays)
    with contextlib.suppress(OSError):  # a read-only folder: the decomposition is redone next time
        atomic_write_bytes(cache, buf.getvalue())
    return pieces


def _hull_volume(points: np.ndarray) -> float:
    """Volume (m^3) of the convex hull of (N, 3) points; 0 for flat or too few points."""
    from scipy.spatial import ConvexHull, QhullError

    if len(points) < 4:
        return 0.0
    try:
        return float(ConvexHull(points).volume)
    except QhullError:
        return 0.0


def _mesh_geometry(base: Path, raw: Mapping[str, Any], key: str) -> MeshGeometry:
    """Read, scale and check a part's mesh, texture and contact geometry."""
    from gtd.objects import MeshGeometry

    path = _resolve(base, raw["mesh"], f"{key}.mesh")
    scale_value = raw.get("scale", 1.0)
    if isinstance(scale_value, list):
        scale = np.array(_vector(scale_value, f"{key}.scale", 3))
    else:
        scale = np.full(3, _number(scale_value, f"{key}.scale"))
    if (scale <= 0).any():
        raise _Bad(f"{key}.scale", f"must be positive, got {scale_value!r}")
    mesh = _read_mesh(path, f"{key}.mesh")
    solid = _solid(mesh, path, f"{key}.mesh")
    texture = texcoords = None
    if "texture" in raw:
        tex_path = _resolve(base, raw["texture"], f"{key}.texture")
        if tex_path.suffix.lower() != ".png":
            raise _Bad(f"{key}.texture", f"needs a .png file, got {tex_path.name}")
        uv = getattr(mesh.visual, "uv", None)
        if uv is None or len(uv) != len(mesh.vertices):
            raise _Bad(f"{key}.texture", f"{path.name} has no texture coordinates")
        texture = str(tex_path.resolve())
        texcoords = np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]).astype(np.float64)
    vertices = np.asarray(mesh.vertices, dtype=np.float64) * scale
    faces = np.asarray(mesh.faces, dtype=np.int64)
    with np.errstate(all="ignore"):
        if mesh.volume < 0:  # wound inside out: render the outside
            faces = faces[:, ::-1]
    if "collision" in raw:
        col_path = _resolve(base, raw["collision"], f"{key}.collision")
        col = _read_mesh(col_path, f"{key}.collision")
        comps = [_solid(c, col_path, f"{key}.collision") for c in col.split(only_watertight=False)]
        pieces = [np.asarray(c.vertices, dtype=np.float64) for c in comps]
        volume = float(sum(c.volume for c in comps))
        contact = "collision mesh"
    else:
        volume = float(solid.volume)
        hull = solid.convex_hull
        decomposed = None
        if volume < CONVEX_RATIO * float(hull.volume):
            decomposed = _decompose(path, solid)
        if decomposed:
            pieces, contact = decomposed, "coacd"
        else:
            pieces, contact = [np.asarray(hull.vertices, dtype=np.float64)], "convex hull"
    pieces = [p * scale for p in pieces]
    volume *= float(np.prod(scale))
    if contact == "coacd":  # drop the slivers a decomposition may leave
        pieces = [p for p in pieces if _hull_volume(p) > 1e-9] or [
            np.asarray(solid.convex_hull.vertices, dtype=np.float64) * scale
        ]
    for p in pieces:
        if _hull_volume(p) <= 1e-12:
            raise _Bad(f"{key}.collision" if "collision" in raw else f"{key}.mesh", "a flat piece")
    digest = hashlib.sha256()
    for arr in (vertices, faces, texcoords, *pieces):
        if arr is not None:
            digest.update(np.ascontiguousarray(arr).tobytes())
    digest.update(f"{texture} {contact}".encode())
    return MeshGeometry(
        vertices=vertices,
        faces=faces,
        texcoords=texcoords,
        texture=texture,
        pieces=tuple(pieces),
        volume=volume,
        contact=contact,
        source=str(path),
        key=digest.hexdigest(),
    )


# ---------------------------------------------------------------------------------------------
# the file


def _part(base: Path, raw: Any, key: str) -> Part:
    from gtd.objects import Part

    if not isinstance(raw, dict):
        raise _Bad(key, f"needs a mapping, got {raw!r}")
    unknown = sorted(set(raw) - _PART_KEYS, key=str)
    if unknown:
        raise _Bad(f"{key}.{unknown[0]}", f"unknown key; use {', '.join(sorted(_PART_KEYS))}")
    name = _name(raw.get("name"), f"{key}.name")
    key = f"parts.{name}"
    if ("mesh" in raw) == ("geom" in raw):
        raise _Bad(key, "needs exactly one of 'mesh' and 'geom'")
    pos = _vector(raw.get("pos", [0, 0, 0]), f"{key}.pos", 3)
    quat = _unit_quat(raw.get("quat", [1, 0, 0, 0]), f"{key}.quat")
    rgba = _vector(raw["rgba"], f"{key}.rgba", 4) if "rgba" in raw else None
    if rgba is not None and not all(0 <= v <= 1 for v in rgba):
        raise _Bad(f"{key}.rgba", f"needs values in [0, 1], got {raw['rgba']!r}")
    if "grasp_types" not in raw:
        raise _Bad(f"{key}.grasp_types", "missing (a list of grasp types or 'auto')")
    types = _grasp_types(raw["grasp_types"], f"{key}.grasp_types")
    if "geom" in raw:
        for k in _MESH_ONLY:
            if k in raw:
                raise _Bad(f"{key}.{k}", "only a mesh part takes it")
        geom = raw["geom"]
        if geom not in _PRIMITIVES:
            raise _Bad(
                f"{key}.geom", f"unknown geom {geom!r}; choose from {', '.join(_PRIMITIVES)}"
            )
        if "size" not in raw:
            raise _Bad(f"{key}.size", "missing")
        size = _vector(raw["size"], f"{key}.size", _PRIMITIVES[geom])
        if min(size) <= 0:
            raise _Bad(f"{key}.size", f"needs positive values, got {raw['size']!r}")
        if types is None:
            types = auto_grasp_types(primitive_extents(geom, size))
        return Part(name, geom, size, pos, quat, types, rgba=rgba)  # type: ignore[arg-type]
    if "size" in raw:
        raise _Bad(f"{key}.size", "a mesh part takes 'scale', not 'size'")
    mesh = _mesh_geometry(base, raw, key)
    if types is None:
        types = auto_grasp_types(mesh_extents(mesh.vertices))
    return Part(name, "mesh", (), pos, quat, types, mesh=mesh, rgba=rgba)  # type: ignore[arg-type]


def _object(base: Path, raw: Any, index: int, category: str) -> ObjectSpec:
    from gtd.objects import ObjectSpec, Part, object_bounds, part_volume

    if not isinstance(raw, dict):
        raise _Bad(f"objects[{index}]", f"needs a mapping, got {raw!r}")
    unknown = sorted(set(raw) - _OBJECT_KEYS, key=str)
    if unknown:
        raise _Bad(str(unknown[0]), f"unknown key; use {', '.join(sorted(_OBJECT_KEYS))}")
    if "mass" not in raw:
        raise _Bad("mass", "missing (kg)")
    mass = _number(raw["mass"], "mass", positive=True)
    friction = _number(raw.get("friction", DEFAULT_FRICTION), "friction", positive=True)
    raw_parts = raw.get("parts")
    if not isinstance(raw_parts, list) or not raw_parts:
        raise _Bad("parts", "needs a non-empty list of parts")
    parts = [_part(base, p, f"parts[{i}]") for i, p in enumerate(raw_parts)]
    names = [p.name for p in parts]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise _Bad(f"parts.{dupes[0]}.name", "used twice")
    rgba = next((p.rgba for p in parts if p.rgba is not None), (0.7, 0.7, 0.7, 1.0))
    spec = ObjectSpec(
        raw["name"], tuple(parts), mass=mass, friction=friction, category=category, rgba=rgba
    )
    lo = float(object_bounds(spec)[0][2])
    if abs(lo) > 1e-6:  # put the lowest point on z = 0: the parts keep their relative poses
        parts = [
            Part(
                p.name,
                p.geom,
                p.size,
                (p.pos[0], p.pos[1], p.pos[2] - lo),
                p.quat,
                p.grasp_types,
                p.mesh,
                p.rgba,
            )
            for p in parts
        ]
        spec = ObjectSpec(
            spec.name, tuple(parts), mass=mass, friction=friction, category=category, rgba=rgba
        )
    if sum(part_volume(p) for p in spec.parts) <= 0:
        raise _Bad("parts", "no volume")
    return spec


def load_object_file(path: str | os.PathLike[str]) -> tuple[ObjectSpec, ...]:
    """Read and check an object file (`version: 1`, the module docstring's format).

    Args:
        path: the YAML file; mesh paths in it are relative to its folder.

    Returns:
        The objects in file order; each one's `category` is the file's stem.

    Raises:
        GtdError: `FILE: object NAME: key: reason` for anything wrong (a missing, unreadable,
            degenerate or open mesh, a bad value, an unknown key, a bad or repeated name).
    """
    path = Path(path)
    try:
        doc = yaml.safe_load(read_text(path, what="object file", limit=_MAX_FILE))
    except yaml.YAMLError as e:
        raise GtdError(path, f"not valid YAML: {' '.join(str(e).split())}") from None
    if not isinstance(doc, dict):
        raise GtdError(path, "needs a mapping with 'version' and 'objects'")
    unknown = sorted(set(doc) - {"version", "objects"}, key=str)
    if unknown:
        raise GtdError(path, f"{unknown[0]}: unknown key; use version, objects")
    if doc.get("version") != 1:
        raise GtdError(path, f"version: needs 1, got {doc.get('version')!r}")
    raw_objects = doc.get("objects")
    if not isinstance(raw_objects, list) or not raw_objects:
        raise GtdError(path, "objects: needs a non-empty list")
    specs: list[ObjectSpec] = []
    seen: set[str] = set()
    for i, raw in enumerate(raw_objects):
        label = raw.get("name") if isinstance(raw, dict) else None
        try:
            name = _name(label, "name")
            if name in seen:
                raise _Bad("name", "used twice in this file")
            seen.add(name)
            specs.append(_object(path.parent, raw, i, path.stem))
        except _Bad as e:
            who = f"object {label}" if isinstance(label, str) else f"objects[{i}]"
            raise GtdError(path, f"{who}: {e.key}: {e.reason}") from None
    return tuple(specs)


@functools.cache
def load_set(name: str) -> tuple[ObjectSpec, ...]:
    """A built-in object set by name (`BUILTIN_SETS`), loaded once per process."""
    if name not in BUILTIN_SETS:
        raise ConfigError(f"unknown object set {name!r}; choose from {', '.join(BUILTIN_SETS)}")
    return load_object_file(SETS_DIR / f"{name}.yaml")


# ---------------------------------------------------------------------------------------------
# the catalogue


def register_objects(
    specs: Iterable[ObjectSpec], *, path: str | os.PathLike[str] | None = None
) -> None:
    """Add objects to `gtd.objects.OBJECTS`, so every lookup by name finds them.

    An object already there under its name must be the same object.

    Raises:
        GtdError: a name is taken by a different object.
    """
    from gtd import objects as catalogue

    specs = tuple(specs)
    for s in specs:
        old = catalogue.OBJECTS.get(s.name)
        if old is not None and old != s:
            raise GtdError(
                path, f"object {s.name}: name: already used by another object (set {old.category})"
            )
    for s in specs:
        catalogue.OBJECTS.setdefault(s.name, s)


def registered_objects() -> tuple[ObjectSpec, ...]:
    """The objects registered since import (what a spawned worker must register again)."""
    from gtd import objects as catalogue

    builtin = {s.name for name in ("household", "ycb6") for s in load_set(name)}
    return tuple(s for n, s in catalogue.OBJECTS.items() if n not in builtin)


def is_object_file(item: str) -> bool:
    """Whether an `--objects` item names a YAML file rather than a set or an object."""
    return item.lower().endswith((".yaml", ".yml"))


def resolve_objects(
    items: str | Sequence[str], *, groups: Mapping[str, Sequence[str]] | None = None
) -> tuple[str, ...]:
    """Object names from `--objects` items: set names, object names and object-file paths.

    Sets are `BUILTIN_SETS` (and the caller's `groups`); a path ending in .yaml/.yml is loaded
    and its objects registered (`register_objects`). A comma-separated string is split.

    Returns:
        The names in order, each once.

    Raises:
        GtdError: an unknown name or a bad file.
    """
    from gtd import objects as catalogue

    if isinstance(items, str):
        items = [i.strip() for i in items.split(",") if i.strip()]
    names: list[str] = []
    groups = dict(groups or {})
    for item in items:
        if item in groups:
            found = tuple(groups[item])
        elif is_object_file(item):
            specs = load_object_file(item)
            register_objects(specs, path=item)
            found = tuple(s.name for s in specs)
        elif item in BUILTIN_SETS:
            specs = load_set(item)
            register_objects(specs)
            found = tuple(s.name for s in specs)
        elif item in catalogue.OBJECTS:
            found = (item,)
        else:
            choices = ", ".join(dict.fromkeys([*groups, *BUILTIN_SETS]))  # a group may be a set
            raise ConfigError(
                f"unknown object {item!r}; use an object file (.yaml), a set ({choices}) or object names from {', '.join(catalogue.OBJECTS)}"
            )
        names += [n for n in found if n not in names]
    if not names:
        raise ConfigError("no objects given")
    return tuple(names)
