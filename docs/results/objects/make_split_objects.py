"""Make the object-level split's meshes, textures and object files (train, tune, test) offline.

    pip download pybullet==3.2.7 --no-deps --only-binary :all: -d /tmp/pb
    python docs/results/objects/make_split_objects.py /tmp/pb/pybullet-3.2.7-*.whl

Writes gtd/object_sets/meshes/*.obj (+ *.png textures) and gtd/object_sets/{train,tune,test}.yaml.
Most objects are procedural (trimesh.creation: revolved profiles, boxes, capsules, spheres,
annuli); seven meshes are copied from pybullet's `pybullet_data` (zlib licence): the Stanford bunny
and six `random_urdfs` blobs, as `pb_*.obj`. Then `gtd-data objects` on each file computes and
caches the CoACD decompositions (MESH.obj.coacd.npz) of the concave meshes, which ship beside them.
"""

from __future__ import annotations

import math
import sys
import zipfile
from pathlib import Path

import cv2
import numpy as np
import trimesh
from trimesh.creation import annulus, capsule, icosphere, revolve

ROOT = Path(__file__).resolve().parents[3] / "gtd" / "object_sets"
MESHES = ROOT / "meshes"
SECTIONS = 28


def write_obj(path: Path, mesh: trimesh.Trimesh, uv: np.ndarray | None = None) -> None:
    """A plain OBJ (v, vt, f), 5 decimals: small and with no material file."""
    lines = [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in mesh.vertices]
    if uv is not None:
        lines += [f"vt {u:.4f} {v:.4f}" for u, v in uv]
        lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in mesh.faces]
    else:
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces]
    path.write_text("\n".join(lines) + "\n")


def solid(profile: list[tuple[float, float]]) -> trimesh.Trimesh:
    """Revolve an (r, z) profile from the axis back to the axis about z: a closed solid."""
    m = revolve(np.asarray(profile, dtype=np.float64), sections=SECTIONS)
    assert m.is_watertight, profile
    if m.volume < 0:
        m.invert()
    return m


def cup(
    radius: float, height: float, wall: float, *, flare: float = 0.0
) -> list[tuple[float, float]]:
    """An open cup's profile: floor, outer wall (wider at the rim by `flare`), rim, inner wall."""
    r1 = radius + flare
    return [
        (0, 0),
        (radius, 0),
        (r1, height),
        (r1 - wall, height),
        (radius - wall, wall),
        (0, wall),
    ]


def textured_box(extents: tuple[float, float, float]) -> tuple[trimesh.Trimesh, np.ndarray]:
    """A box with 4 vertices per face, each face showing the whole texture; base at z = 0."""
    hx, hy, hz = (e / 2 for e in extents)
    quads = []
    for axis in range(3):
        for sign in (-1, 1):
            u_axis, v_axis = [a for a in range(3) if a != axis]
            if axis == 2:
                u_axis, v_axis = 0, 1
            corners = []
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis] = sign
                p[u_axis], p[v_axis] = du, dv
                corners.append(p)
            quads.append(corners)
    verts, faces, uv = [], [], []
    for corners in quads:
        base = len(verts)
        verts += [c * (hx, hy, hz) + (0, 0, hz) for c in corners]
        uv += [(0, 0), (1, 0), (1, 1), (0, 1)]
        faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    verts_a, faces_a = np.array(verts), np.array(faces)
    tri = verts_a[faces_a]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    outward = tri.mean(axis=1) - (0, 0, hz)
    flip = (normal * outward).sum(axis=1) < 0
    faces_a[flip] = faces_a[flip][:, ::-1]  # counter-clockwise seen from outside
    return trimesh.Trimesh(verts_a, faces_a, process=False), np.array(uv, dtype=np.float64)


def label(path: Path, colours: tuple[tuple[int, int, int], ...], text: str) -> None:
    """A small label texture: coloured bands and a word (RGB colours)."""
    img = np.zeros((96, 96, 3), np.uint8)
    band = 96 // len(colours)
    for i, c in enumerate(colours):
        img[i * band : (i + 1) * band] = c[::-1]
    cv2.putText(img, text, (6, 56), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 2)
    cv2.imwrite(str(path), img)


def lying(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Turn a z-axis mesh onto its side (its axis along x)."""
    m = mesh.copy()
    m.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
    m.apply_translation([0, 0, -m.bounds[0][2]])
    return m


def make_meshes() -> None:
    MESHES.mkdir(parents=True, exist_ok=True)
    # train
    write_obj(
        MESHES / "water_bottle.obj",
        solid(
            [
                (0, 0),
                (0.033, 0),
                (0.034, 0.15),
                (0.03, 0.175),
                (0.014, 0.2),
                (0.013, 0.215),
                (0, 0.215),
            ]
        ),
    )
    write_obj(MESHES / "coffee_mug.obj", solid(cup(0.04, 0.095, 0.005)))
    box, uv = textured_box((0.05, 0.14, 0.2))
    write_obj(MESHES / "cereal_box.obj", box, uv)
    label(MESHES / "cereal_box.png", ((220, 160, 30), (200, 40, 40), (240, 220, 180)), "OATS")
    write_obj(MESHES / "deep_bowl.obj", solid(cup(0.045, 0.06, 0.005, flare=0.025)))
    write_obj(MESHES / "marker.obj", lying(capsule(height=0.115, radius=0.009, count=[16, 8])))
    lemon = icosphere(subdivisions=2)
    lemon.apply_scale([0.0375, 0.029, 0.029])
    lemon.apply_translation([0, 0, 0.029])
    write_obj(MESHES / "lemon.obj", lemon)
    tape = annulus(r_min=0.025, r_max=0.045, height=0.05, sections=SECTIONS)
    tape.apply_translation([0, 0, 0.025])
    write_obj(MESHES / "tape_roll.obj", tape)
    write_obj(
        MESHES / "spray_can.obj",
        solid([(0, 0), (0.026, 0), (0.026, 0.16), (0.02, 0.175), (0, 0.175)]),
    )
    write_obj(
        MESHES / "jar.obj",
        solid([(0, 0), (0.045, 0), (0.046, 0.09), (0.04, 0.1), (0.038, 0.11), (0, 0.11)]),
    )
    # tune
    write_obj(
        MESHES / "soda_bottle.obj",
        solid(
            [
                (0, 0),
                (0.028, 0),
                (0.03, 0.02),
                (0.028, 0.12),
                (0.012, 0.165),
                (0.011, 0.18),
                (0, 0.18),
            ]
        ),
    )
    write_obj(MESHES / "tea_cup.obj", solid(cup(0.03, 0.065, 0.004, flare=0.012)))
    box, uv = textured_box((0.06, 0.04, 0.1))
    write_obj(MESHES / "juice_box.obj", box, uv)
    label(MESHES / "juice_box.png", ((250, 140, 0), (60, 160, 60)), "JUICE")
    write_obj(
        MESHES / "pear.obj",
        solid(
            [
                (0, 0),
                (0.02, 0.002),
                (0.034, 0.02),
                (0.036, 0.04),
                (0.026, 0.07),
                (0.018, 0.09),
                (0.01, 0.1),
                (0, 0.102),
            ]
        ),
    )
    # test
    write_obj(
        MESHES / "vase.obj",
        solid(
            [
                (0, 0),
                (0.035, 0),
                (0.045, 0.05),
                (0.04, 0.1),
                (0.02, 0.15),
                (0.022, 0.18),
                (0.028, 0.19),
                (0, 0.19),
            ]
        ),
    )
    write_obj(MESHES / "pitcher.obj", solid(cup(0.045, 0.14, 0.005, flare=-0.008)))
    write_obj(
        MESHES / "flashlight.obj",
        solid([(0, 0), (0.016, 0), (0.016, 0.12), (0.024, 0.14), (0.024, 0.165), (0, 0.165)]),
    )
    soap = icosphere(subdivisions=2)
    soap.apply_scale([0.045, 0.03, 0.016])
    soap.apply_translation([0, 0, 0.016])
    write_obj(MESHES / "soap_bar.obj", soap)
    ball = icosphere(subdivisions=3, radius=0.033)
    ball.apply_translation([0, 0, 0.033])
    write_obj(MESHES / "toy_ball.obj", ball)
    box, uv = textured_box((0.075, 0.075, 0.12))
    write_obj(MESHES / "tea_tin.obj", box, uv)
    label(MESHES / "tea_tin.png", ((30, 90, 60), (200, 170, 60), (30, 90, 60)), "TEA")


PYBULLET = {  # pb_NAME.obj: the file inside the wheel
    "bunny": "pybullet_data/bunny.obj",
    **{f"blob_{i:03d}": f"pybullet_data/random_urdfs/{i:03d}/{i:03d}.obj" for i in (1, 2, 9, 14, 16, 23)},
}


def copy_pybullet(wheel: Path) -> None:
    """Copy the chosen pybullet_data meshes out of a pybullet wheel, as they are."""
    with zipfile.ZipFile(wheel) as z:
        for name, member in PYBULLET.items():
            (MESHES / f"pb_{name}.obj").write_bytes(z.read(member))


def part(
    name: str,
    mesh: str | None = None,
    *,
    geom: str | None = None,
    size=None,
    pos=None,
    quat=None,
    rgba=None,
    texture: str | None = None,
    scale: float | None = None,
    types="auto",
) -> str:
    out = [f"      - name: {name}"]
    if mesh:
        out.append(f"        mesh: meshes/{mesh}.obj")
    if scale:
        out.append(f"        scale: {scale:g}")
    if texture:
        out.append(f"        texture: meshes/{texture}.png")
    if geom:
        out.append(f"        geom: {geom}")
        out.append(f"        size: [{', '.join(f'{v:g}' for v in size)}]")
    if pos:
        out.append(f"        pos: [{', '.join(f'{v:g}' for v in pos)}]")
    if quat:
        out.append(f"        quat: [{', '.join(f'{v:.6g}' for v in quat)}]")
    if rgba:
        out.append(f"        rgba: [{', '.join(f'{v:g}' for v in rgba)}]")
    out.append(f"        grasp_types: {types if types == 'auto' else '[' + ', '.join(types) + ']'}")
    return "\n".join(out)


def obj(name: str, mass: float, friction: float, *parts: str) -> str:
    return "\n".join(
        [
            f"  - name: {name}",
            f"    mass: {mass:g}",
            f"    friction: {friction:g}",
            "    parts:",
            *parts,
        ]
    )


def handle(r: float, z: float, h: float, rgba) -> list[str]:
    """A mug handle from three capsules beside a body of radius `r`, centred at height `z`."""
    bar, x = 0.006, r + 0.02
    along_x = (math.cos(math.pi / 4), 0, math.sin(math.pi / 4), 0)
    t = ["small_wrap", "pinch"]
    return [
        part("handle", geom="capsule", size=(bar, h / 2), pos=(x, 0, z), rgba=rgba, types=t),
        part(
            "handle_top",
            geom="capsule",
            size=(bar, (x - r) / 2),
            pos=((x + r) / 2, 0, z + h / 2),
            quat=along_x,
            rgba=rgba,
            types=t,
        ),
        part(
            "handle_bottom",
            geom="capsule",
            size=(bar, (x - r) / 2),
            pos=((x + r) / 2, 0, z - h / 2),
            quat=along_x,
            rgba=rgba,
            types=t,
        ),
    ]


Y_UP = (math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0)  # a y-up mesh stood on z


def blob(i: int, rgba) -> str:
    """A pybullet random_urdfs blob at its URDF's scale and mass."""
    return obj(f"blob_{i:03d}", 0.1, 0.8, part("body", f"pb_blob_{i:03d}", scale=0.015, rgba=rgba))


BLOBS = {
    "train": [blob(1, (0.2, 0.6, 0.8, 1)), blob(23, (0.8, 0.4, 0.2, 1))],
    "tune": [
        obj("bunny", 0.2, 0.7, part("body", "pb_bunny", scale=0.06, quat=Y_UP, rgba=(0.8, 0.75, 0.7, 1))),
        blob(9, (0.8, 0.2, 0.6, 1)),
        blob(14, (0.3, 0.3, 0.9, 1)),
    ],
    "test": [blob(2, (0.9, 0.6, 0.1, 1)), blob(16, (0.4, 0.7, 0.7, 1))],
}


HEAD = """# {what}
# Procedural meshes and pybullet_data's (pb_*.obj, zlib licence), made by
# docs/results/objects/make_split_objects.py; grasp types mostly `auto`.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
version: 1
objects:
"""

SETS = {
    "train": (
        "The object-level split's train set: what vision models render.",
        [
            obj(
                "water_bottle",
                0.45,
                0.6,
                part("body", "water_bottle", rgba=(0.5, 0.75, 0.95, 1)),
                part(
                    "cap",
                    geom="cylinder",
                    size=(0.015, 0.01),
                    pos=(0, 0, 0.225),
                    rgba=(0.1, 0.3, 0.8, 1),
                ),
            ),
            obj(
                "coffee_mug",
                0.33,
                0.6,
                part("body", "coffee_mug", rgba=(0.85, 0.3, 0.25, 1), types=["large_wrap"]),
                *handle(0.04, 0.05, 0.05, (0.85, 0.3, 0.25, 1)),
            ),
            obj("cereal_box", 0.35, 0.5, part("body", "cereal_box", texture="cereal_box")),
            obj("deep_bowl", 0.3, 0.6, part("body", "deep_bowl", rgba=(0.3, 0.55, 0.7, 1))),
            obj("marker", 0.015, 0.5, part("body", "marker", rgba=(0.1, 0.5, 0.2, 1))),
            obj("lemon", 0.1, 0.8, part("body", "lemon", rgba=(0.95, 0.9, 0.2, 1))),
            obj("tape_roll", 0.15, 0.7, part("body", "tape_roll", rgba=(0.8, 0.75, 0.6, 1))),
            obj(
                "spray_can",
                0.3,
                0.5,
                part("body", "spray_can", rgba=(0.7, 0.7, 0.75, 1)),
                part(
                    "nozzle",
                    geom="cylinder",
                    size=(0.012, 0.01),
                    pos=(0, 0, 0.185),
                    rgba=(0.9, 0.9, 0.9, 1),
                ),
            ),
            obj(
                "jar",
                0.4,
                0.6,
                part("body", "jar", rgba=(0.8, 0.5, 0.3, 1)),
                part(
                    "lid",
                    geom="cylinder",
                    size=(0.04, 0.008),
                    pos=(0, 0, 0.118),
                    rgba=(0.9, 0.8, 0.2, 1),
                ),
            ),
            *BLOBS["train"],
        ],
    ),
    "tune": (
        "The object-level split's tune set: what planner development may look at.",
        [
            obj(
                "soda_bottle",
                0.4,
                0.6,
                part("body", "soda_bottle", rgba=(0.3, 0.7, 0.35, 1)),
                part(
                    "cap",
                    geom="cylinder",
                    size=(0.013, 0.009),
                    pos=(0, 0, 0.189),
                    rgba=(0.9, 0.1, 0.1, 1),
                ),
            ),
            obj(
                "tea_cup",
                0.2,
                0.6,
                part("body", "tea_cup", rgba=(0.95, 0.95, 0.9, 1), types=["large_wrap"]),
                *handle(0.033, 0.035, 0.035, (0.95, 0.95, 0.9, 1)),
            ),
            obj("juice_box", 0.25, 0.5, part("body", "juice_box", texture="juice_box")),
            obj(
                "pear",
                0.18,
                0.8,
                part("body", "pear", rgba=(0.7, 0.8, 0.25, 1)),
                part(
                    "stem",
                    geom="capsule",
                    size=(0.003, 0.008),
                    pos=(0, 0, 0.108),
                    rgba=(0.4, 0.3, 0.1, 1),
                    types=["pinch"],
                ),
            ),
            obj(
                "domino",
                0.02,
                0.5,
                part(
                    "body",
                    geom="box",
                    size=(0.025, 0.0125, 0.005),
                    pos=(0, 0, 0.005),
                    rgba=(0.95, 0.95, 0.95, 1),
                ),
            ),
            obj(
                "glue_stick",
                0.04,
                0.5,
                part(
                    "body",
                    geom="cylinder",
                    size=(0.013, 0.05),
                    pos=(0, 0, 0.05),
                    rgba=(0.9, 0.6, 0.1, 1),
                ),
            ),
            *BLOBS["tune"],
        ],
    ),
    "test": (
        "The object-level split's test set: reported, run once per frozen code version; no change is chosen from it.",
        [
            obj("vase", 0.5, 0.6, part("body", "vase", rgba=(0.5, 0.3, 0.6, 1))),
            obj(
                "pitcher",
                0.45,
                0.6,
                part("body", "pitcher", rgba=(0.9, 0.9, 0.95, 1), types=["large_wrap"]),
                *handle(0.045, 0.08, 0.07, (0.9, 0.9, 0.95, 1)),
            ),
            obj("flashlight", 0.2, 0.6, part("body", "flashlight", rgba=(0.15, 0.15, 0.15, 1))),
            obj("soap_bar", 0.1, 0.4, part("body", "soap_bar", rgba=(0.9, 0.8, 0.85, 1))),
            obj("toy_ball", 0.06, 0.9, part("body", "toy_ball", rgba=(0.9, 0.2, 0.5, 1))),
            obj("tea_tin", 0.3, 0.5, part("body", "tea_tin", texture="tea_tin")),
            *BLOBS["test"],
        ],
    ),
}


def main() -> None:
    make_meshes()
    copy_pybullet(Path(sys.argv[1]))
    for name, (what, objects) in SETS.items():
        (ROOT / f"{name}.yaml").write_text(HEAD.format(what=what) + "\n".join(objects) + "\n")


if __name__ == "__main__":
    main()
