"""Tests for gtd.object_files: the format, its errors, meshes, contact geometry, auto labels, sets."""

import dataclasses
import hashlib
import json
import math
import sys
import types
from pathlib import Path

import mujoco
import numpy as np
import pytest
import trimesh

from gtd import object_files
from gtd.errors import GtdError
from gtd.object_files import (
    BUILTIN_SETS,
    auto_grasp_types,
    load_object_file,
    load_set,
    mesh_extents,
    register_objects,
    registered_objects,
    resolve_objects,
)
from gtd.objects import (
    HOUSEHOLD,
    OBJECTS,
    YCB6,
    object_assets_xml,
    object_body_xml,
    object_bounds,
    part_masses,
)
from gtd.synthetic_render import SyntheticRenderer, template_xml
from gtd.synthetic_scene import SceneConfig, sample_rng, sample_scene

DATA = Path(__file__).parent / "data"


def _write(tmp_path: Path, text: str, name: str = "objects.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _box_obj(tmp_path: Path, name: str = "box.obj", extents=(0.04, 0.06, 0.1), centre=(0, 0, 0)):
    mesh = trimesh.creation.box(extents=extents)
    mesh.apply_translation(centre)
    mesh.export(tmp_path / name)
    return tmp_path / name


def _one(mesh_line: str, extra: str = "", obj_extra: str = "") -> str:
    return f"""version: 1
objects:
  - name: thing
    mass: 0.2
{obj_extra}    parts:
      - name: body
        {mesh_line}
        grasp_types: [power]
{extra}"""


# ---------------------------------------------------------------------------------------------
# the built-in sets are the scenes the code-built catalogue gave


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _scene_leaves(value: object) -> list[object]:
    """A scene draw as a flat list of field names, strings and numbers (the reference's form);
    fields left out of the repr (rendering options added later) are left out here too."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return [type(value).__name__] + [
            x
            for f in dataclasses.fields(value)
            if f.repr
            for x in [f.name, *_scene_leaves(getattr(value, f.name))]
        ]
    if isinstance(value, dict):
        return [x for k, v in value.items() for x in [str(k), *_scene_leaves(v)]]
    if isinstance(value, list | tuple):
        return [x for v in value for x in _scene_leaves(v)]
    if isinstance(value, bool | str | int) or value is None:
        return [value]
    return [float(value)]  # type: ignore[arg-type]


def test_builtin_sets_give_the_reference_objects_and_scenes():
    """XML of every object and the template (hashes) and the scene draws (values, to 1e-9),
    taken from the code-built set (the commit before object files)."""
    ref = json.loads((DATA / "builtin_objects_reference.json").read_text())
    assert list(HOUSEHOLD) == ref["household"] and list(YCB6) == ref["ycb6"]
    assert [n for n in OBJECTS if n in ref["objects"]] == ref["objects"]
    for name, digest in ref["body_xml"].items():
        xml = object_body_xml(
            OBJECTS[name], name="o", pos=(0.1, 0.2, 0.0), quat=(0.9, 0, 0, 0.1), material="m"
        )
        assert _sha(xml) == digest, name
    configs = {
        "all": SceneConfig(width=64, height=48, objects=tuple(ref["objects"])),
        "ycb6": SceneConfig(width=64, height=48, objects=YCB6, layout="experiment"),
    }
    masks = np.load(DATA / "builtin_objects_masks.npz")
    for label, cfg in configs.items():
        assert _sha(template_xml(cfg)) == ref["template_xml"][label]
        for i, want in enumerate(ref["scenes"][label]):
            got_leaves = _scene_leaves(sample_scene(sample_rng(3, i), cfg))
            assert len(got_leaves) == len(want), (label, i)
            for g, w in zip(got_leaves, want, strict=True):
                # the last bits of numpy's trigonometry differ between CPUs and releases
                assert g == w or (
                    isinstance(w, float) and math.isclose(g, w, rel_tol=1e-9, abs_tol=1e-12)
                ), (label, i, g, w)
        with SyntheticRenderer(cfg) as r:
            got = np.stack(
                [np.packbits(r.render(seed=3, index=i).masks, axis=-1) for i in range(3)]
            )
        np.testing.assert_array_equal(got, masks[label])


def test_shipped_sets_load_and_split_is_disjoint():
    for name in BUILTIN_SETS:
        assert (object_files.SETS_DIR / f"{name}.yaml").is_file()
    split = ("train", "train_shapes", "tune", "test")
    names = {s: {o.name for o in load_set(s)} for s in split}
    for trained in ("train", "train_shapes"):
        assert not names[trained] & (names["tune"] | names["test"])
    assert not names["train"] & names["train_shapes"]
    assert not names["tune"] & names["test"]
    builtin = set(HOUSEHOLD) | set(YCB6)
    assert not builtin & set().union(*names.values())
    # the generated shapes are labelled by the geometry rule only, and there are many
    assert len(names["train_shapes"]) >= 100
    assert "grasp_types: auto" in (object_files.SETS_DIR / "train_shapes.yaml").read_text()
    assert "grasp_types: [" not in (object_files.SETS_DIR / "train_shapes.yaml").read_text()
    for s in split:
        for o in load_set(s):
            assert object_bounds(o)[0][2] == pytest.approx(0.0, abs=1e-6)


# ---------------------------------------------------------------------------------------------
# meshes


def test_mesh_part_is_scaled_grounded_and_massed(tmp_path):
    _box_obj(tmp_path, centre=(0.0, 0.0, 0.3))  # not on z = 0 in the file
    path = _write(
        tmp_path,
        """version: 1
objects:
  - name: crate
    mass: 0.5
    friction: 0.9
    parts:
      - name: body
        mesh: box.obj
        scale: [2, 1, 0.5]
        rgba: [0.2, 0.3, 0.4, 1]
        grasp_types: auto
      - name: knob
        geom: sphere
        size: [0.01]
        pos: [0, 0, 0.185]
        grasp_types: [tripod]
""",
    )
    (spec,) = load_object_file(path)
    body, _ = spec.parts
    assert spec.category == "objects" and spec.friction == 0.9 and spec.rgba == (0.2, 0.3, 0.4, 1)
    assert body.mesh is not None and body.mesh.contact == "convex hull"
    assert body.mesh.volume == pytest.approx(0.08 * 0.06 * 0.05)
    lo, hi = object_bounds(spec)
    np.testing.assert_allclose(lo, [-0.04, -0.03, 0.0], atol=1e-9)  # grounded
    # the file's box spans z 0.125..0.175 once scaled: everything moves down by 0.125
    assert hi[2] == pytest.approx(0.185 + 0.01 - 0.125)  # the knob moved with the body
    masses = part_masses(spec)
    assert sum(masses.values()) == pytest.approx(0.5)
    assert masses["body"] / masses["knob"] == pytest.approx(
        0.08 * 0.06 * 0.05 / (4 / 3 * math.pi * 0.01**3)
    )
    # 8 x 6 x 5 cm: flat (c < b / 2 fails), compact within the span, small: power, precision
    assert body.grasp_types == {"power", "precision"}


def test_mesh_object_in_mujoco_weighs_its_mass_and_stands(tmp_path):
    _box_obj(tmp_path)
    (spec,) = load_object_file(_write(tmp_path, _one("mesh: box.obj")))
    xml = (
        f"<mujoco><asset>{object_assets_xml([spec, spec])}</asset><worldbody>"
        '<geom name="floor" type="plane" size="1 1 0.1"/>'
        f"{object_body_xml(spec, name='a', pos=(0, 0, 0.002))}</worldbody></mujoco>"
    )
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    for _ in range(300):
        mujoco.mj_step(m, d)
    assert m.body("a").mass[0] == pytest.approx(0.2, rel=1e-4)
    assert d.qpos[2] == pytest.approx(0.0, abs=1e-3)  # the object frame: its bottom on the floor
    visual, piece = m.geom("a/body"), m.geom("a/body/collision_0")
    assert visual.contype[0] == 0 and visual.conaffinity[0] == 0 and piece.group[0] == 3


def test_collision_mesh_components_are_the_pieces(tmp_path):
    _box_obj(tmp_path)
    a = trimesh.creation.box(extents=(0.04, 0.06, 0.05))
    b = a.copy()
    b.apply_translation((0, 0, 0.05))
    trimesh.util.concatenate([a, b]).export(tmp_path / "col.obj")
    (spec,) = load_object_file(_write(tmp_path, _one("mesh: box.obj\n        collision: col.obj")))
    mesh = spec.parts[0].mesh
    assert mesh is not None and mesh.contact == "collision mesh" and len(mesh.pieces) == 2


def _cup(tmp_path: Path) -> Path:
    profile = [(0, 0), (0.04, 0), (0.04, 0.1), (0.035, 0.1), (0.035, 0.006), (0, 0.006)]
    trimesh.creation.revolve(np.array(profile), sections=16).export(tmp_path / "cup.obj")
    return tmp_path / "cup.obj"


def test_concave_mesh_is_decomposed_and_cached(tmp_path, monkeypatch):
    calls = []

    def run_coacd(mesh, **settings):
        calls.append(settings)
        half = trimesh.creation.box(extents=(0.08, 0.04, 0.1))
        moved = half.vertices + np.array([0.0, 0.02, 0.05])
        return [(moved, half.faces)] * 2

    fake = types.SimpleNamespace(
        Mesh=lambda v, f: (v, f), run_coacd=run_coacd, set_log_level=lambda level: None
    )
    monkeypatch.setitem(sys.modules, "coacd", fake)
    cup = _cup(tmp_path)
    path = _write(tmp_path, _one("mesh: cup.obj"))
    (spec,) = load_object_file(path)
    assert spec.parts[0].mesh.contact == "coacd" and len(spec.parts[0].mesh.pieces) == 2
    assert (tmp_path / "cup.obj.coacd.npz").is_file() and len(calls) == 1
    load_object_file(path)
    assert len(calls) == 1  # the cache answered
    cup.write_text(cup.read_text() + "\n# changed\n")
    load_object_file(path)
    assert len(calls) == 2  # another sha256: computed again


def test_concave_mesh_without_coacd_collides_as_its_hull(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "coacd", None)  # import fails
    _cup(tmp_path)
    (spec,) = load_object_file(_write(tmp_path, _one("mesh: cup.obj")))
    assert spec.parts[0].mesh.contact == "convex hull"


def test_texture_uses_the_obj_texture_coordinates(tmp_path):
    lines = ["v 0 0 0", "v 1 0 0", "v 0 1 0", "v 0 0 1"]
    lines += ["vt 0 0", "vt 1 0", "vt 0 1", "vt 1 1"]
    lines += ["f 1/1 3/3 2/2", "f 1/1 2/2 4/4", "f 1/1 4/4 3/3", "f 2/2 3/3 4/4"]
    (tmp_path / "tet.obj").write_text("\n".join(lines) + "\n")
    import cv2

    cv2.imwrite(str(tmp_path / "tet.png"), np.zeros((4, 4, 3), np.uint8))
    path = _write(tmp_path, _one("mesh: tet.obj\n        texture: tet.png\n        scale: 0.05"))
    (spec,) = load_object_file(path)
    mesh = spec.parts[0].mesh
    assert mesh.texture == str((tmp_path / "tet.png").resolve())
    assert mesh.texcoords.shape == (4, 2) and mesh.texcoords[:, 1].max() == 1.0  # v flipped
    assets = object_assets_xml([spec])
    assert 'texture name="thing/body"' in assets and "texcoord=" in assets
    assert 'material="thing/body"' in object_body_xml(spec, name="a", pos=(0, 0, 0), material="m")


# ---------------------------------------------------------------------------------------------
# errors: one `FILE: object NAME: key: reason`


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (_one("mesh: nothing.obj"), r"object thing: parts.body.mesh: file not found"),
        (_one("mesh: open.obj"), r"object thing: parts.body.mesh: .* not watertight"),
        (_one("mesh: flat.obj"), r"object thing: parts.body.mesh: .* degenerate"),
        (
            _one("mesh: box.obj").replace("mass: 0.2", "mass: 0"),
            r"object thing: mass: must be positive",
        ),
        (_one("mesh: box.obj").replace("    mass: 0.2\n", ""), r"object thing: mass: missing"),
        (
            _one("mesh: box.obj", obj_extra="    colour: red\n"),
            r"object thing: colour: unknown key",
        ),
        (
            _one("mesh: box.obj\n        shiny: true"),
            r"object thing: parts\[0\].shiny: unknown key",
        ),
        (
            _one("mesh: box.obj").replace("name: thing", "name: Thing"),
            r"object Thing: name: needs a name",
        ),
        (_one("mesh: box.obj\n        geom: box"), r"object thing: parts.body: needs exactly one"),
        (
            _one("geom: box\n        size: [0.1, 0.1]"),
            r"object thing: parts.body.size: needs a list of 3",
        ),
        (
            _one("geom: box\n        size: [0.1, 0.1, 0.1]\n        scale: 2"),
            r"parts.body.scale: only a mesh",
        ),
        (_one("mesh: box.obj\n        scale: -1"), r"parts.body.scale: must be positive"),
        (_one("mesh: box.obj\n        texture: box.png"), r"parts.body.texture: file not found"),
        (
            _one("mesh: box.obj").replace("[power]", "[grab]"),
            r"parts.body.grasp_types: unknown grasp type",
        ),
        (_one("mesh: box.obj").replace("version: 1", "version: 2"), r"version: needs 1"),
        (_one("mesh: box.obj").replace("thing", "a b"), r"name: needs a name"),
    ],
)
def test_bad_files_name_file_object_and_key(tmp_path, text, match):
    _box_obj(tmp_path)
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    trimesh.Trimesh(box.vertices, box.faces[:-1]).export(tmp_path / "open.obj")
    flat = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 1]], process=False)
    flat.export(tmp_path / "flat.obj")
    path = _write(tmp_path, text)
    with pytest.raises(GtdError, match=match) as info:
        load_object_file(path)
    assert info.value.path == str(path)


def test_repeated_names_are_refused(tmp_path):
    obj = "  - name: twin\n    mass: 1\n    parts:\n      - {name: a, geom: sphere, size: [0.02], grasp_types: auto}\n"
    with pytest.raises(GtdError, match="object twin: name: used twice"):
        load_object_file(_write(tmp_path, "version: 1\nobjects:\n" + obj + obj))
    part = "      - {name: a, geom: sphere, size: [0.02], grasp_types: auto}\n"
    with pytest.raises(GtdError, match=r"object twin: parts\.a\.name: used twice"):
        load_object_file(_write(tmp_path, "version: 1\nobjects:\n" + obj + part))


# ---------------------------------------------------------------------------------------------
# grasp_types: auto


@pytest.mark.parametrize(
    ("extents", "expected"),
    [
        ((0.03, 0.03, 0.02), {"tripod", "precision"}),  # a bottle cap: tiny
        ((0.2, 0.024, 0.002), {"pinch"}),  # a knife blade: thin
        ((0.13, 0.012, 0.012), {"small_wrap", "pinch"}),  # a pen: slender, under 2 cm
        ((0.12, 0.03, 0.03), {"small_wrap"}),  # a screwdriver handle: slender
        ((0.066, 0.066, 0.101), {"large_wrap"}),  # a soup can: elongated within the span
        ((0.085, 0.085, 0.033), {"precision"}),  # a tuna can: flat within the span
        ((0.09, 0.06, 0.025), {"precision", "pinch"}),  # a sponge: flat and low
        ((0.3, 0.2, 0.03), {"pinch"}),  # a book: flat, wider than the span
        ((0.3, 0.2, 0.1), {"precision"}),  # a shoe box
        ((0.075, 0.075, 0.075), {"power", "precision"}),  # an apple
        ((0.1, 0.1, 0.1), {"power"}),  # a large ball
        ((0.3, 0.25, 0.2), {"precision"}),  # larger than the hand
    ],
)
def test_auto_rule(extents, expected):
    assert auto_grasp_types(extents) == expected
    assert auto_grasp_types(extents[::-1]) == expected  # order does not matter


def test_auto_on_meshes_uses_their_principal_extents(tmp_path):
    """A slender box turned 30 degrees about z and 20 about x: its oriented extents, not the
    axis-aligned ones, decide (small wrap)."""
    rod = trimesh.creation.box(extents=(0.14, 0.03, 0.03))
    turn = trimesh.transformations.euler_matrix(math.radians(20), 0, math.radians(30))
    rod.apply_transform(turn)
    np.testing.assert_allclose(mesh_extents(rod.vertices), [0.14, 0.03, 0.03], atol=1e-6)
    rod.export(tmp_path / "rod.obj")
    ball = trimesh.creation.icosphere(subdivisions=2, radius=0.05)
    ball.export(tmp_path / "ball.obj")
    path = _write(
        tmp_path,
        """version: 1
objects:
  - name: rod
    mass: 0.1
    parts: [{name: body, mesh: rod.obj, grasp_types: auto}]
  - name: ball
    mass: 0.1
    parts: [{name: body, mesh: ball.obj, grasp_types: auto}]
""",
    )
    rod_spec, ball_spec = load_object_file(path)
    assert rod_spec.parts[0].grasp_types == {"small_wrap"}
    assert ball_spec.parts[0].grasp_types == {"power"}


# ---------------------------------------------------------------------------------------------
# the catalogue


def test_resolve_registers_file_objects_and_refuses_clashes(tmp_path):
    text = "version: 1\nobjects:\n  - {name: NAME, mass: 0.1, parts: [{name: a, geom: sphere, size: [0.02], grasp_types: auto}]}\n"
    path = _write(tmp_path, text.replace("NAME", "pebble_t"))
    try:
        assert resolve_objects([str(path), "apple", "pebble_t"]) == ("pebble_t", "apple")
        assert OBJECTS["pebble_t"].category == "objects"
        assert "pebble_t" in {s.name for s in registered_objects()}
        assert resolve_objects(str(path)) == ("pebble_t",)  # the same object again: fine
        clash = _write(tmp_path, text.replace("NAME", "apple"), "clash.yaml")
        with pytest.raises(GtdError, match="object apple: name: already used"):
            resolve_objects([str(clash)])
        with pytest.raises(GtdError, match="unknown object 'nothing'"):
            resolve_objects("apple,nothing")
        with pytest.raises(GtdError, match="unknown object") as caught:
            resolve_objects("nothing", groups={"ycb6": YCB6, "all": ["apple"]})
        sets = caught.value.reason.split("a set (")[1].split(")")[0].split(", ")
        assert sets[:2] == ["ycb6", "all"] and len(sets) == len(set(sets))  # each named once
        assert resolve_objects("ycb6") == YCB6
    finally:
        OBJECTS.pop("pebble_t", None)


def test_register_objects_is_idempotent_for_equal_specs():
    (apple,) = [o for o in load_set("ycb6") if o.name == "apple"]
    register_objects([apple])
    assert OBJECTS["apple"] == apple


def test_an_inside_out_mesh_renders_its_outside(tmp_path):
    box = trimesh.creation.box(extents=(0.05, 0.05, 0.05))
    trimesh.Trimesh(box.vertices, box.faces[:, ::-1], process=False).export(tmp_path / "inv.obj")
    (spec,) = load_object_file(_write(tmp_path, _one("mesh: inv.obj")))
    mesh = spec.parts[0].mesh
    assert mesh.volume == pytest.approx(0.05**3)
    assert trimesh.Trimesh(mesh.vertices, mesh.faces, process=False).volume > 0
