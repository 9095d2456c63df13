"""Turn a folder of mesh files into an object file (`gtd-data import-meshes DIR --out FILE.yaml`).

One object per mesh file (`*.obj`, `*.stl`, `*.ply`, found recursively), each one part with
`grasp_types: auto`. What the importer decides, in order (`docs/synthetic.md`, "Importing a mesh
collection"):

- **Which files.** Collision-only files (`*_col.obj`, `*_coll.obj`, `*_collision.obj`,
  `*_vhacd*`, `collision.obj`) are not objects: one becomes its visual mesh's `collision:` (the
  visual mesh of the same stem without the suffix, or the only visual mesh of the folder for
  `collision.obj`) when each of its pieces is closed, as the loader needs. A collision file with no
  visual mesh beside it is imported as the object itself. Several meshes of one object in one
  folder (YCB's `textured.obj`, `nontextured.ply`, `nontextured.stl`) give one object: a textured
  OBJ first, then OBJ, STL, PLY.
- **Names.** From the file stem, or from the nearest folder above it when the stem is generic
  (`textured`, `model`, `mesh`, `google_16k`, ...): lower case, other characters to `_`, numeric
  prefixes such as YCB's `002_` kept (they keep YCB's ids unique); `--prefix` in front; a name
  taken by an earlier file or a built-in object gets `_2`, `_3`, ...
- **Units.** `--scale auto`: a URDF in the mesh's folder or a folder above it (up to DIR) that
  names the mesh gives its scale (and its colour); where URDFs disagree, the first (by path) that
  puts the largest extent between 1 cm and 1 m. Else a mesh whose largest extent is over 1.0 is read
  as millimetres (x 0.001), else as metres. A number applies to every mesh. `--size-range MIN MAX`
  then rescales an object whose largest extent lies outside [MIN, MAX] metres onto the nearer bound.
- **Pose.** `--upright stable`: trimesh's `compute_stable_poses`, the most probable resting pose
  (deterministic: no noise samples); `as-is` keeps the file's axes. Either way centred in x, y with
  z = 0 at the lowest point. The pose goes into the part's `pos`/`quat`; mesh files stay as they
  are.
- **Mass.** `--mass KG`, else `--density` (kg/m^3, default 500, a household average between wood
  and water-filled plastic) times the closed mesh's volume (the loader only takes closed meshes).
- **Looks.** The OBJ's material texture (`map_Kd` in its .mtl) or a PNG/JPEG of the mesh's stem
  beside it, where the mesh has texture coordinates; a JPEG is converted to a PNG beside the output
  (`OUT_assets/`, where a PLY mesh becomes an OBJ too), never beside the user's meshes. Else `rgba`
  from the URDF, the mesh's colours, or grey.
- **Open meshes.** The loader takes closed meshes only. An open one is repaired where that is
  simple (`close_open_mesh`: stray open pieces dropped, holes closed by fans) into an OBJ beside the
  output; else it is skipped.
- **Bad input.** A file trimesh cannot read, one with no triangles, one that stays open or has no
  volume is skipped with its reason; the rest are imported.

Every function here computes; `write_object_file` is the one that writes (atomically, after the
file has loaded with `gtd.object_files.load_object_file`).
"""

from __future__ import annotations

import contextlib
import functools
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml

from gtd.errors import ConfigError, GtdError
from gtd.io import atomic_write_bytes, encode_png

MESH_SUFFIXES = (".obj", ".stl", ".ply")
"""The mesh files an import reads (the loader itself takes OBJ and STL; PLY is converted)."""

GENERIC_STEMS = frozenset(
    {
        "textured",
        "textured_simple",
        "nontextured",
        "model",
        "model_normalized",
        "mesh",
        "meshes",
        "visual",
        "visuals",
        "object",
        "scene",
        "untitled",
        "base",
        "poisson",
        "tsdf",
        "google_16k",
        "google_64k",
        "google_512k",
    }
)
"""File or folder names that say nothing about the object: the name comes from a folder above."""

DEFAULT_DENSITY = 500.0
"""kg/m^3: a household object's average (wood 400-700, plastic shells, food)."""

DEFAULT_RGBA = (0.7, 0.7, 0.7, 1.0)
MM_THRESHOLD = 1.0
"""`--scale auto`: a mesh whose largest extent is over this many file units is in millimetres."""
PLAUSIBLE = (0.01, 1.0)
"""Largest extents (m) that a URDF's scale must give when several URDFs disagree."""

_COLLISION = re.compile(r"(_vhacd.*|_coll?|_collision)$", re.IGNORECASE)
_PREFERENCE = {".obj": 0, ".stl": 1, ".ply": 2}
_MAX_TEXT = 1 << 20  # bytes of a URDF or MTL file read


@dataclass(frozen=True)
class ImportOptions:
    """How `import_meshes` decides units, pose and mass (the `gtd-data import-meshes` options)."""

    scale: float | None = None  # None: auto; else file units to metres for every mesh
    size_range: tuple[float, float] | None = None  # (min, max) largest extent in metres
    upright: Literal["stable", "as-is"] = "stable"
    density: float = DEFAULT_DENSITY  # kg/m^3
    mass: float | None = None  # kg, for every object instead of density x volume
    prefix: str = ""

    def __post_init__(self) -> None:
        if self.scale is not None and not (math.isfinite(self.scale) and self.scale > 0):
            raise ConfigError(f"--scale: needs a positive number or auto, got {self.scale!r}")
        if self.size_range is not None:
            lo, hi = self.size_range
            if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
                raise ConfigError(f"--size-range: needs 0 < MIN <= MAX, got {lo!r} {hi!r}")
        if not (math.isfinite(self.density) and self.density > 0):
            raise ConfigError(f"--density: needs a positive number, got {self.density!r}")
        if self.mass is not None and not (math.isfinite(self.mass) and self.mass > 0):
            raise ConfigError(f"--mass: needs a positive number, got {self.mass!r}")
        if self.prefix and not re.fullmatch(r"[a-z0-9_]+", self.prefix):
            raise ConfigError(f"--prefix: needs a-z, 0-9 and _, got {self.prefix!r}")
        if self.upright not in ("stable", "as-is"):
            raise ConfigError(f"--upright: needs stable or as-is, got {self.upright!r}")


@dataclass(frozen=True)
class MeshFile:
    """One object's files, as found: the mesh, its collision mesh and what else stood for it."""

    mesh: Path
    root: Path  # the DIR it was found under
    collision: Path | None = None
    also: tuple[Path, ...] = ()  # other files of the same object (not imported)
    lone_collision: bool = False  # a collision file with no visual mesh: imported as the object


@dataclass(frozen=True)
class ImportedObject:
    """One object to write: its part's values in the object file's terms (metres, kg)."""

    name: str
    mesh: Path
    scale: tuple[float, float, float]
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]  # w x y z
    mass: float
    extents: tuple[float, float, float]  # x, y, z in metres, as it stands
    grasp_types: frozenset[str]
    scale_note: str
    collision: Path | None = None
    texture: Path | None = None  # a PNG to reference
    texture_png: bytes | None = None  # a converted texture to write beside the output
    rgba: tuple[float, float, float, float] | None = None
    mesh_obj: bytes | None = None  # a converted mesh (PLY -> OBJ) to write beside the output
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class ImportResult:
    """What `import_meshes` found: the objects and the files it skipped, each with its reason."""

    objects: tuple[ImportedObject, ...]
    skipped: tuple[tuple[Path, str], ...] = field(default=())


# ---------------------------------------------------------------------------------------------
# finding the files


def is_collision_file(path: Path) -> bool:
    """Whether a mesh file's name marks it as a collision-only mesh."""
    stem = path.stem
    return stem.lower() == "collision" or bool(_COLLISION.search(stem))


def find_meshes(dirs: Sequence[str | os.PathLike[str]]) -> list[MeshFile]:
    """The objects' mesh files under each folder (recursive, sorted), paired with collision meshes.

    Raises:
        GtdError: a folder that does not exist or holds no mesh file.
    """
    found: list[MeshFile] = []
    for d in dirs:
        root = Path(d)
        if not root.is_dir():
            raise GtdError(root, "folder not found")
        files = sorted(
            p for p in root.rglob("*") if p.suffix.lower() in MESH_SUFFIXES and p.is_file()
        )
        if not files:
            raise GtdError(root, f"no mesh files ({', '.join(MESH_SUFFIXES)}) in it")
        by_folder: dict[Path, list[Path]] = {}
        for p in files:
            by_folder.setdefault(p.parent, []).append(p)
        for folder_files in by_folder.values():
            found += _folder_objects(folder_files, root)
    return found


def _folder_objects(files: list[Path], root: Path) -> list[MeshFile]:
    """One folder's objects: visual meshes grouped by name, collision meshes given to them."""
    visual = [p for p in files if not is_collision_file(p)]
    collision = [p for p in files if is_collision_file(p)]
    groups: dict[str, list[Path]] = {}
    for p in visual:
        groups.setdefault(_base_name(p), []).append(p)
    chosen = {name: sorted(ps, key=_preference) for name, ps in groups.items()}
    pairs: dict[str, Path] = {}
    lone: list[Path] = []
    for c in collision:
        if c.stem.lower() == "collision":
            target = next(iter(chosen)) if len(chosen) == 1 else None
        else:
            stem = _COLLISION.sub("", c.stem)
            target = next((n for n, ps in chosen.items() if any(p.stem == stem for p in ps)), None)
        if target is None:
            lone.append(c)
        elif target not in pairs or _preference(c) < _preference(pairs[target]):
            pairs[target] = c
    out = [
        MeshFile(ps[0], root, collision=pairs.get(name), also=tuple(ps[1:]))
        for name, ps in chosen.items()
    ]
    out += [MeshFile(c, root, lone_collision=True) for c in lone]
    return sorted(out, key=lambda m: m.mesh)


def _preference(path: Path) -> tuple[int, int, str]:
    """Sort key: a textured OBJ first (it has a material library), then OBJ, STL, PLY."""
    rank = _PREFERENCE.get(path.suffix.lower(), 9)
    textured = 0 if rank == 0 and _mtl_texture(path) is not None else 1
    return (textured, rank, path.name)


# ---------------------------------------------------------------------------------------------
# names


def sanitize_name(text: str) -> str:
    """`text` as an object name: lower case, runs of other characters as one `_`."""
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")


def _base_name(path: Path) -> str:
    """The object's name from a mesh path: the stem, or the nearest non-generic folder above."""
    stem = _COLLISION.sub("", path.stem) if is_collision_file(path) else path.stem
    for part in (stem, *(p.name for p in path.resolve().parents)):
        name = sanitize_name(part)
        if name and name not in GENERIC_STEMS and name != "collision":
            return name
    return "mesh"


def builtin_object_names() -> frozenset[str]:
    """Names of every object in the shipped object files (an imported object must not reuse one)."""
    from gtd.object_files import BUILTIN_SETS, SETS_DIR

    names: set[str] = set()
    for s in BUILTIN_SETS:
        doc = yaml.safe_load((SETS_DIR / f"{s}.yaml").read_text())
        names |= {o["name"] for o in doc["objects"]}
    return frozenset(names)


def unique_names(bases: Iterable[str], *, prefix: str = "", taken: Iterable[str] = ()) -> list[str]:
    """Names in order, each `prefix + base`, with `_2`, `_3`, ... where taken or repeated."""
    used = set(taken)
    out = []
    for base in bases:
        name = prefix + base
        k = 2
        while name in used:
            name, k = f"{prefix}{base}_{k}", k + 1
        used.add(name)
        out.append(name)
    return out


# ---------------------------------------------------------------------------------------------
# reading


def read_mesh(path: Path) -> Any:
    """`gtd.object_files.read_mesh`, its problem as `path`'s `GtdError`."""
    from gtd.object_files import MeshError, read_mesh

    try:
        return read_mesh(path)
    except MeshError as e:
        raise GtdError(path, str(e)) from None


def closed_solid(mesh: Any, path: Path) -> Any:
    """`gtd.object_files.closed_solid`, its problem as `path`'s `GtdError`."""
    from gtd.object_files import MeshError, closed_solid

    try:
        return closed_solid(mesh)
    except MeshError as e:
        raise GtdError(path, str(e)) from None


STRAY_SHARE = 0.01
"""An open piece of a mesh holding under this share of its area is dropped by `close_open_mesh`."""


def close_open_mesh(mesh: Any) -> tuple[Any, str]:
    """A closed copy of an open mesh, else None and why.

    Pieces (connected components) under `STRAY_SHARE` of the mesh's area (stray triangles, a
    scan's debris) are dropped; the other closed pieces stay; each hole of the open ones is
    closed by a fan of triangles around its centroid, wound as its border. A piece whose holes
    are not simple loops (a scan's ragged rim, edges of three faces) is rebuilt closed by
    MeshFix (`pymeshfix`, the `mesh` extra), where it is installed. The copy has no texture
    coordinates.

    Returns:
        (the closed trimesh.Trimesh or None, what was done or why not).
    """
    import trimesh

    solid = trimesh.Trimesh(mesh.vertices.copy(), mesh.faces.copy(), process=True)
    solid.merge_vertices(merge_tex=True, merge_norm=True)
    solid.remove_unreferenced_vertices()
    total = float(solid.area)
    keep: list[Any] = []
    dropped = debris = holes = rebuilt = 0
    for piece in solid.split(only_watertight=False):
        small = float(piece.area) < STRAY_SHARE * total
        if piece.is_watertight and small:
            debris += 1  # a scan's closed specks would touch the surface they float in
        elif piece.is_watertight:
            keep.append(piece)
        elif small:
            dropped += 1
        else:
            filled, n = _fill_holes(piece)
            if filled is None:
                filled, why = meshfix(piece)
                if filled is None:
                    return None, f"its holes are not simple loops ({why})"
                rebuilt += 1
            keep.append(filled)
            holes += n
    if not keep:
        return None, "no closed piece is left"
    if not dropped and not debris and not holes and not rebuilt:
        return None, "its pieces are closed but share edges (that needs a boolean union)"
    done = [f"{dropped} stray open piece(s) dropped"] if dropped else []
    done += [f"{debris} small closed piece(s) dropped"] if debris else []
    done += [f"{holes} hole(s) closed"] if holes else []
    done += [f"{rebuilt} piece(s) rebuilt closed by MeshFix"] if rebuilt else []
    return trimesh.util.concatenate(keep), ", ".join(done)


def meshfix(piece: Any) -> tuple[Any, str]:
    """One open piece rebuilt closed by MeshFix (Attene's repair of raw scans: holes filled,
    self-intersections and non-manifold edges removed; `pymeshfix`) and "", or None and why.

    MeshFix keeps the piece's largest component, so it is given one piece at a time.
    """
    try:
        import pymeshfix
    except ImportError:
        return None, "pip install pymeshfix, the `mesh` extra, rebuilds such a piece"
    import trimesh

    with _quiet_stderr():  # MeshFix prints what it could not fix, and the checks below decide
        vertices, faces = pymeshfix.clean_from_arrays(
            np.asarray(piece.vertices, dtype=np.float64), np.asarray(piece.faces, dtype=np.int32)
        )
    if len(faces) < 4:
        return None, "MeshFix left no surface"
    closed = trimesh.Trimesh(vertices, faces, process=True)
    if not (closed.is_watertight and closed.is_winding_consistent):
        return None, "MeshFix did not close it"
    with np.errstate(all="ignore"):
        if closed.volume < 0:
            closed.invert()
    return closed, ""


@contextlib.contextmanager
def _quiet_stderr() -> Iterator[None]:
    """File descriptor 2 to /dev/null while a C library writes there."""
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _fill_holes(piece: Any) -> tuple[Any, int]:
    """Close every border loop of an open piece with a fan around the loop's centroid."""
    import trimesh

    faces = np.asarray(piece.faces)
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    _, inverse, counts = np.unique(
        np.sort(directed, axis=1), axis=0, return_inverse=True, return_counts=True
    )
    if counts.max() > 2:  # an edge of three faces: no simple border
        return None, 0
    border = directed[counts[inverse.ravel()] == 1]
    vertices = np.asarray(piece.vertices, dtype=np.float64)
    labels = trimesh.graph.connected_component_labels(border, node_count=len(vertices))
    loops = np.unique(labels[border[:, 0]])
    new_vertices, new_faces = [vertices], [faces]
    for i, loop in enumerate(loops):
        edges = border[labels[border[:, 0]] == loop]
        centre = len(vertices) + i
        new_vertices.append(vertices[np.unique(edges)].mean(axis=0, keepdims=True))
        # the border edge a -> b belongs to a face; the fan's face runs b -> a
        new_faces.append(np.column_stack([edges[:, 1], edges[:, 0], np.full(len(edges), centre)]))
    closed = trimesh.Trimesh(np.concatenate(new_vertices), np.concatenate(new_faces), process=False)
    if not (closed.is_watertight and closed.is_winding_consistent):
        return None, 0
    return closed, len(loops)


def _read_small(path: Path) -> str | None:
    try:
        if path.stat().st_size > _MAX_TEXT:
            return None
        return path.read_text(errors="replace")
    except OSError:
        return None


def _mtl_texture(obj: Path) -> Path | None:
    """The image an OBJ's material library names as `map_Kd`, or None (none, or several)."""
    if obj.suffix.lower() != ".obj":
        return None
    maps: list[Path] = []
    try:
        with obj.open(errors="replace") as f:
            libs = [line.split(None, 1)[1].strip() for line in f if line.startswith("mtllib ")]
    except (OSError, IndexError):
        return None
    for lib in libs:
        text = _read_small(obj.parent / lib)
        for line in (text or "").splitlines():
            words = line.split()
            if len(words) >= 2 and words[0] == "map_Kd":
                maps.append((obj.parent / lib).parent / words[-1])  # options come first
    distinct = list(dict.fromkeys(p.resolve() for p in maps))
    return distinct[0] if len(distinct) == 1 else None


@dataclass(frozen=True)
class UrdfMesh:
    """A URDF's use of a mesh file: its scale and its material colour."""

    urdf: Path
    scale: tuple[float, float, float]
    rgba: tuple[float, float, float, float] | None


def urdf_uses(mesh: Path, root: Path) -> list[UrdfMesh]:
    """The URDFs in the mesh's folder and the folders above it up to `root` that name it (visual
    elements first, then collision), sorted by URDF path."""
    mesh = mesh.resolve()
    root = root.resolve()
    folders = [mesh.parent, *(p for p in mesh.parent.parents if root in (p, *p.parents))]
    uses: list[UrdfMesh] = []
    for folder in folders:
        for urdf in sorted(folder.glob("*.urdf")):
            uses += _urdf_mesh(urdf, mesh)
    return uses


def _urdf_mesh(urdf: Path, mesh: Path) -> list[UrdfMesh]:
    """A URDF's uses of one mesh file (visual ones first)."""
    out = []
    for name, use in _urdf_entries(urdf):
        if name.startswith("package://"):  # a ROS package path: match by file name
            same = Path(name).name == mesh.name
        else:
            same = (urdf.parent / name).resolve() == mesh
        if same:
            out.append(use)
    return out


@functools.lru_cache(maxsize=4096)
def _urdf_entries(urdf: Path) -> tuple[tuple[str, UrdfMesh], ...]:
    """(mesh filename, its use) of every mesh element of a URDF, visual ones first; parsed once."""
    text = _read_small(urdf)
    if text is None:
        return ()
    try:
        tree = ET.fromstring(text)
    except ET.ParseError:
        return ()
    found: list[tuple[str, UrdfMesh]] = []
    for kind in ("visual", "collision"):
        for element in tree.iter(kind):
            m = element.find("geometry/mesh")
            if m is None:
                continue
            try:
                values = [float(v) for v in m.get("scale", "1 1 1").split()]
                colour = element.find("material/color")
                rgba = [
                    float(v) for v in (colour.get("rgba", "") if colour is not None else "").split()
                ]
            except ValueError:
                continue
            scale = values * 3 if len(values) == 1 else values
            if len(scale) != 3 or not all(v > 0 and math.isfinite(v) for v in scale):
                continue
            ok = len(rgba) == 4 and all(0 <= v <= 1 for v in rgba)
            use = UrdfMesh(urdf, (scale[0], scale[1], scale[2]), tuple(rgba) if ok else None)  # type: ignore[arg-type]
            found.append((m.get("filename", "").removeprefix("file://"), use))
    return tuple(found)


# ---------------------------------------------------------------------------------------------
# deciding


def choose_scale(
    extents: np.ndarray, uses: Sequence[UrdfMesh], options: ImportOptions
) -> tuple[np.ndarray, str, UrdfMesh | None]:
    """The scale (3,) from file units to metres, how it was chosen, and the URDF it came from.

    Args:
        extents: (3,) the mesh's axis-aligned extents in file units.
        uses: the URDFs that name the mesh (`urdf_uses`).
        options: `scale` and `size_range` are used.
    """
    largest = float(np.max(extents))
    source: UrdfMesh | None = None
    if options.scale is not None:
        scale, note = np.full(3, options.scale), f"x{options.scale:g} (--scale)"
    elif uses:
        distinct = list(dict.fromkeys(u.scale for u in uses))
        source = uses[0]
        if len(distinct) > 1:
            source = next(
                (
                    u
                    for u in uses
                    if PLAUSIBLE[0] <= float(np.max(extents * u.scale)) <= PLAUSIBLE[1]
                ),
                uses[0],
            )
        scale = np.asarray(source.scale, dtype=np.float64)
        shown = (
            f"{scale[0]:g}" if len(set(source.scale)) == 1 else " ".join(f"{s:g}" for s in scale)
        )
        note = f"x{shown} ({source.urdf.name})"
    elif largest > MM_THRESHOLD:
        scale, note = np.full(3, 0.001), f"x0.001 (largest extent {largest:.4g} > 1: mm)"
    else:
        scale, note = np.ones(3), "x1 (m)"
    size = float(np.max(extents * scale))
    if options.size_range is None and not PLAUSIBLE[0] <= size <= PLAUSIBLE[1]:
        note += f", {size * 100:.3g} cm: pass --scale or --size-range?"
    if options.size_range is not None:
        lo, hi = options.size_range
        target = min(max(size, lo), hi)
        if target != size:
            factor = target / size
            scale = scale * factor
            note += f", x{factor:.4g} to fit {lo * 100:g}-{hi * 100:g} cm"
    return scale, note, source


def stable_pose(solid: Any, *, upright: str = "stable") -> tuple[np.ndarray, float | None]:
    """The rotation (3, 3) that stands a closed mesh (in metres) on the plane z = 0.

    Returns:
        (rotation, probability): trimesh's most probable resting pose and its probability, or the
        identity and None for `upright="as-is"`.
    """
    if upright == "as-is":
        return np.eye(3), None
    import trimesh

    transforms, probs = trimesh.poses.compute_stable_poses(solid)
    if len(transforms) == 0:
        return np.eye(3), None
    best = int(np.argmax(probs))
    rotation = np.asarray(transforms[best][:3, :3], dtype=np.float64)
    return footprint_yaw(solid.vertices @ rotation.T) @ rotation, float(probs[best])


def footprint_yaw(points: np.ndarray) -> np.ndarray:
    """The rotation (3, 3) about z that lines up the points' footprint with x and y, its longer
    side along x (the smallest-area rectangle around their projection, trimesh)."""
    import trimesh

    transform, rectangle = trimesh.bounds.oriented_bounds_2D(np.asarray(points)[:, :2])
    r2 = np.asarray(transform[:2, :2], dtype=np.float64)
    if rectangle[1] > rectangle[0]:  # turn a further quarter: the longer side along x
        r2 = np.array([[0.0, 1.0], [-1.0, 0.0]]) @ r2
    if np.linalg.det(r2) < 0:  # a reflection is no pose
        r2 = np.diag([1.0, -1.0]) @ r2
    out = np.eye(3)
    out[:2, :2] = r2
    return out


def mat_to_quat(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """A unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (3, 3)."""
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(rotation).as_quat()
    q = np.array([w, x, y, z])
    if q[0] < 0:
        q = -q
    return tuple(float(v) for v in q)  # type: ignore[return-value]


def _rgba_of(mesh: Any) -> tuple[float, float, float, float] | None:
    """The mesh's own colour (vertex, face or material colour), or None where it has none."""
    visual = mesh.visual
    colour = None
    if getattr(visual, "kind", None) in ("vertex", "face") and getattr(visual, "defined", False):
        colour = np.asarray(visual.main_color, dtype=np.float64)
    else:
        material = getattr(visual, "material", None)
        main = getattr(material, "main_color", None)
        if main is not None:
            colour = np.asarray(main, dtype=np.float64)
    if colour is None or colour.shape != (4,):
        return None
    return tuple(round(float(v) / 255, 3) for v in colour)  # type: ignore[return-value]


def _texture(mesh_file: Path, mesh: Any) -> tuple[Path | None, bytes | None, str]:
    """The PNG to reference (or PNG bytes to write) for an OBJ with texture coordinates."""
    if mesh_file.suffix.lower() != ".obj":
        return None, None, ""
    image = _mtl_texture(mesh_file)
    where = "its material"
    if image is None:
        image = next(
            (
                mesh_file.with_suffix(s)
                for s in (".png", ".jpg", ".jpeg", ".PNG", ".JPG")
                if mesh_file.with_suffix(s).is_file()
            ),
            None,
        )
        where = "beside it"
    if image is None:
        return None, None, ""
    if not image.is_file():
        return None, None, f"texture {image.name} ({where}) not found"
    uv = getattr(mesh.visual, "uv", None)
    if uv is None or len(uv) != len(mesh.vertices):
        return None, None, f"texture {image.name} unused: the mesh has no texture coordinates"
    if image.suffix.lower() == ".png":
        return image, None, f"texture {image.name}"
    import cv2

    pixels = cv2.imread(str(image), cv2.IMREAD_COLOR)
    if pixels is None:
        return None, None, f"texture {image.name} cannot be read"
    png = encode_png(cv2.cvtColor(pixels, cv2.COLOR_BGR2RGB))
    return image, png, f"texture {image.name} (as PNG)"


def _collision_ok(path: Path) -> str | None:
    """Why a collision mesh cannot be used (each piece must be closed), or None."""
    if path.suffix.lower() not in (".obj", ".stl"):
        return f"collision {path.name} unused: the loader takes .obj or .stl"
    try:
        pieces = read_mesh(path).split(only_watertight=False)
        for piece in pieces:
            closed_solid(piece, path)
    except GtdError as e:
        return f"collision {path.name} unused ({e.reason.split(';')[0]})"
    return None


def import_mesh(found: MeshFile, name: str, options: ImportOptions) -> ImportedObject:
    """One mesh file as an object: scale, pose, mass, looks and grasp types.

    Raises:
        GtdError: the mesh cannot be read, holds no triangles, is open or has no volume.
    """
    from gtd.object_files import auto_grasp_types, mesh_extents

    path = found.mesh
    mesh = read_mesh(path)
    notes: list[str] = []
    repaired = False
    try:
        solid = closed_solid(mesh, path)
    except GtdError as e:
        if not e.reason.startswith("not watertight"):
            raise
        closed, how = close_open_mesh(mesh)
        if closed is None:
            raise GtdError(path, f"{e.reason.split(';')[0]}, and {how}") from None
        try:
            solid = closed_solid(closed, path)
        except GtdError as again:
            raise GtdError(
                path, f"{e.reason.split(';')[0]}; repaired ({how}): {again.reason.split(';')[0]}"
            ) from None
        mesh, repaired = closed, True
        notes.append(f"repaired ({how}) into an OBJ beside the output")
    uses = [] if options.scale is not None else urdf_uses(path, found.root)
    scale, scale_note, urdf = choose_scale(np.asarray(solid.extents), uses, options)
    solid = solid.copy()
    solid.apply_transform(np.diag([*scale, 1.0]))
    if solid.volume < 0:  # a mirroring scale
        solid.invert()
    rotation, prob = stable_pose(solid, upright=options.upright)
    turned = solid.vertices @ rotation.T
    lo, hi = turned.min(axis=0), turned.max(axis=0)
    pos = -np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
    if prob is not None:
        notes.append(f"resting pose p={prob:.2f}")
    if found.lone_collision:
        notes.append("a collision-named mesh with no visual mesh beside it")
    if found.also:
        notes.append(f"also there: {', '.join(p.name for p in found.also)}")
    collision = found.collision
    if collision is not None:
        why = _collision_ok(collision)
        if why:
            notes.append(why)
            collision = None
        else:
            notes.append(f"collision {collision.name}")
    texture, png, texture_note = _texture(path, mesh)
    if texture_note:
        notes.append(texture_note)
    rgba = None
    if texture is None:
        rgba = (urdf.rgba if urdf is not None else None) or _rgba_of(mesh) or DEFAULT_RGBA
    mesh_obj = None
    if repaired or path.suffix.lower() == ".ply":  # the loader reads closed OBJ and STL files
        text = mesh.export(file_type="obj", include_texture=False, include_normals=False)
        mesh_obj = text.encode()
        if not repaired:
            notes.append("converted to OBJ")
    mass = options.mass if options.mass is not None else options.density * float(solid.volume)
    extents = mesh_extents(solid.vertices)
    return ImportedObject(
        name=name,
        mesh=path,
        scale=tuple(float(s) for s in scale),  # type: ignore[arg-type]
        pos=tuple(float(v) for v in pos),  # type: ignore[arg-type]
        quat=mat_to_quat(rotation),
        mass=mass,
        extents=tuple(float(v) for v in hi - lo),  # type: ignore[arg-type]
        grasp_types=auto_grasp_types(extents),
        scale_note=scale_note,
        collision=collision,
        texture=texture,
        texture_png=png,
        rgba=rgba,
        mesh_obj=mesh_obj,
        notes=tuple(notes),
    )


def import_meshes(
    dirs: Sequence[str | os.PathLike[str]], *, options: ImportOptions | None = None
) -> ImportResult:
    """Every mesh file under the folders as an object (nothing is written).

    Raises:
        GtdError: a folder that does not exist or holds no mesh file.
    """
    options = options or ImportOptions()
    found = find_meshes(dirs)
    names = unique_names(
        (_base_name(f.mesh) for f in found), prefix=options.prefix, taken=builtin_object_names()
    )
    objects: list[ImportedObject] = []
    skipped: list[tuple[Path, str]] = []
    for f, name in zip(found, names, strict=True):
        try:
            objects.append(import_mesh(f, name, options))
        except GtdError as e:
            skipped.append((f.mesh, e.reason))
    return ImportResult(tuple(objects), tuple(skipped))


# ---------------------------------------------------------------------------------------------
# writing


def assets_dir(out: Path) -> Path:
    """Where converted textures and meshes go: `OUT_assets/` beside the output file."""
    return out.with_name(f"{out.stem}_assets")


def _ref(path: Path, base: Path, *, absolute: bool) -> str:
    """A path as the object file writes it: relative to its folder unless absolute is asked."""
    path = path.resolve()
    if absolute:
        return str(path)
    try:
        return os.path.relpath(path, base.resolve())
    except ValueError:  # another drive (Windows): no relative path
        return str(path)


def _round(values: Iterable[float], digits: int = 7) -> list[float]:
    return [0.0 if abs(v) < 1e-12 else float(f"{v:.{digits}g}") for v in values]


def object_file_text(
    objects: Sequence[ImportedObject],
    out: Path,
    *,
    absolute: bool = False,
    header: Sequence[str] = (),
) -> str:
    """The object file (`version: 1`) for the imported objects, paths relative to `out`'s folder
    (converted files under `assets_dir(out)`)."""
    base = out.parent
    assets = assets_dir(out)
    entries = []
    for o in objects:
        mesh = assets / f"{o.name}.obj" if o.mesh_obj is not None else o.mesh
        part: dict[str, Any] = {"name": "body", "mesh": _ref(mesh, base, absolute=absolute)}
        if o.collision is not None:
            part["collision"] = _ref(o.collision, base, absolute=absolute)
        if o.texture is not None:
            texture = assets / f"{o.name}.png" if o.texture_png is not None else o.texture
            part["texture"] = _ref(texture, base, absolute=absolute)
        if o.rgba is not None:
            part["rgba"] = _round(o.rgba, 3)
        part["scale"] = _round(o.scale)[0] if len(set(o.scale)) == 1 else _round(o.scale)
        part["pos"] = _round(o.pos)
        part["quat"] = _round(o.quat)
        part["grasp_types"] = "auto"
        entries.append({"name": o.name, "mass": _round([o.mass], 4)[0], "parts": [part]})
    lines = [f"# {h}" for h in header]
    body = yaml.safe_dump(
        {"version": 1, "objects": entries}, sort_keys=False, default_flow_style=None, width=100
    )
    return "\n".join([*lines, body])


def write_object_file(
    objects: Sequence[ImportedObject],
    out: str | os.PathLike[str],
    *,
    absolute: bool = False,
    force: bool = False,
    header: Sequence[str] = (),
) -> tuple[tuple[ImportedObject, ...], tuple[tuple[str, str], ...]]:
    """Write the object file atomically, after it has loaded with the project's loader.

    Converted textures and meshes are written first (`assets_dir(out)`). An object the loader
    refuses is left out with the loader's reason and the file is checked again.

    Returns:
        (the objects written, (name, reason) of those the loader refused).

    Raises:
        GtdError: `out` exists (without `force`), or no object loads.
    """
    from gtd.object_files import load_object_file

    out = Path(out)
    if out.is_dir():
        raise GtdError(out, "is a folder; --out takes a .yaml file")
    if out.suffix.lower() not in (".yaml", ".yml"):
        raise GtdError(out, "--out needs a .yaml file (what --objects takes)")
    if out.exists() and not force:
        raise GtdError(out, "exists; pass --force to overwrite it")
    out.parent.mkdir(parents=True, exist_ok=True)
    assets = assets_dir(out)
    written: dict[str, list[Path]] = {}
    for o in objects:
        for data, suffix in ((o.texture_png, ".png"), (o.mesh_obj, ".obj")):
            if data is not None:
                atomic_write_bytes(assets / f"{o.name}{suffix}", data)
                written.setdefault(o.name, []).append(assets / f"{o.name}{suffix}")
    kept = list(objects)
    refused: list[tuple[str, str]] = []
    try:
        while kept:
            text = object_file_text(kept, out, absolute=absolute, header=header)
            fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=".yaml.tmp")
            try:
                with os.fdopen(fd, "w") as f:
                    f.write(text)
                    f.flush()
                    os.fsync(f.fileno())
                try:
                    load_object_file(tmp)
                except GtdError as e:
                    match = re.match(r"object (\S+): (.*)", e.reason)
                    if match is None or match.group(1) not in {o.name for o in kept}:
                        raise GtdError(out, f"the written file does not load: {e.reason}") from None
                    refused.append((match.group(1), match.group(2)))
                    kept = [o for o in kept if o.name != match.group(1)]
                    _remove(written.pop(match.group(1), []))
                    continue
                os.chmod(tmp, 0o644)
                os.replace(tmp, out)
                return tuple(kept), tuple(refused)
            finally:
                Path(tmp).unlink(missing_ok=True)
        raise GtdError(out, "no object loads with the object-file loader; nothing written")
    except BaseException:
        _remove([p for paths in written.values() for p in paths])
        raise


def _remove(paths: Iterable[Path]) -> None:
    """Remove converted files of objects that were not written (and their folder when empty)."""
    for p in paths:
        p.unlink(missing_ok=True)
        with contextlib.suppress(OSError):
            p.parent.rmdir()


def summary_line(o: ImportedObject) -> str:
    """One object's line: name, extents (cm), mass (g), the scale applied, its auto grasp types."""
    from gtd.taxonomy import GRASP_TYPES

    x, y, z = (v * 100 for v in o.extents)
    types = ",".join(t for t in GRASP_TYPES if t in o.grasp_types)
    notes = f"  [{'; '.join(o.notes)}]" if o.notes else ""
    return (
        f"{o.name:<24} {x:5.1f} x {y:5.1f} x {z:5.1f} cm {o.mass * 1000:8.1f} g  "
        f"{o.scale_note:<28} {types}{notes}"
    )
