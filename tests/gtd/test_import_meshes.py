"""Tests for gtd.mesh_import and `gtd-data import-meshes`: meshes made with trimesh in tmp_path."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from gtd import mesh_import
from gtd.cli import main
from gtd.errors import GtdError
from gtd.mesh_import import (
    ImportOptions,
    choose_scale,
    find_meshes,
    import_meshes,
    is_collision_file,
    unique_names,
    write_object_file,
)
from gtd.object_files import auto_grasp_types, load_object_file, mesh_extents
from gtd.objects import object_bounds

BOX_MM = (40.0, 60.0, 100.0)


def _tilted_box_mm(path: Path) -> None:
    """A 40 x 60 x 100 mm box turned off its axes, as STL in millimetres."""
    box = trimesh.creation.box(BOX_MM)
    box.apply_transform(trimesh.transformations.euler_matrix(0.5, 0.3, 0.2))
    box.apply_translation([7, -3, 50])
    box.export(path)


def _textured_cylinder(path: Path, *, radius: float, height: float, lying: bool) -> None:
    """A textured cylinder OBJ (with its .mtl and PNG, as trimesh writes them), in metres."""
    m = trimesh.creation.cylinder(radius=radius, height=height, sections=24)
    uv = np.column_stack(
        [(m.vertices[:, 0] + radius) / (2 * radius), (m.vertices[:, 2] + height / 2) / height]
    )
    m.visual = trimesh.visual.TextureVisuals(
        uv=uv, image=Image.fromarray(np.full((8, 8, 3), 180, np.uint8))
    )
    if lying:
        m.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
    path.parent.mkdir(parents=True, exist_ok=True)
    m.export(path)


@pytest.fixture
def meshes(tmp_path: Path) -> Path:
    """A folder as a lab has it: STL in mm, a lying textured cylinder, a YCB-like nested folder,
    a collision sibling, a broken file and an empty mesh."""
    root = tmp_path / "meshes"
    root.mkdir()
    _tilted_box_mm(root / "box_mm.stl")
    _textured_cylinder(root / "rolling_pin" / "pin.obj", radius=0.03, height=0.2, lying=True)
    ycb = root / "002_master_chef_can" / "google_16k"
    _textured_cylinder(ycb / "textured.obj", radius=0.05, height=0.14, lying=False)
    trimesh.creation.cylinder(radius=0.05, height=0.14).export(ycb / "nontextured.stl")
    cup = root / "cup"
    cup.mkdir()
    trimesh.creation.box((0.08, 0.08, 0.1)).export(cup / "mug.obj")
    trimesh.creation.box((0.08, 0.08, 0.1)).export(cup / "mug_col.obj")
    bad = root / "bad"
    bad.mkdir()
    (bad / "broken.stl").write_bytes(b"solid x\nfacet normal what\nendsolid\n" + b"\x00" * 7)
    (bad / "empty.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    return root


def _import(root: Path, out: Path, *extra: str) -> int:
    return main(["import-meshes", str(root), "--out", str(out), *extra])


def test_import_a_folder_loads_with_the_project_loader(meshes, tmp_path, capsys):
    out = tmp_path / "objects.yaml"
    assert _import(meshes, out) == 1  # written, some files skipped
    err = capsys.readouterr().err
    assert f"warning: {meshes / 'bad' / 'broken.stl'}: " in err
    assert f"warning: {meshes / 'bad' / 'empty.obj'}: holds no triangles; skipped" in err
    specs = {s.name: s for s in load_object_file(out)}
    # names: file stem, the folder above a generic stem (YCB's id kept), a built-in name avoided
    assert set(specs) == {"box_mm", "pin", "002_master_chef_can", "mug_2"}
    for s in specs.values():
        part = s.parts[0]
        lo, hi = object_bounds(s)
        assert lo[2] == pytest.approx(0, abs=1e-6)  # z = 0 its lowest point
        assert (lo[:2] + hi[:2]) == pytest.approx([0, 0], abs=1e-6)  # centred in x, y
        assert part.grasp_types == auto_grasp_types(mesh_extents(part.mesh.vertices))
        assert s.mass == pytest.approx(500 * part.mesh.volume, rel=1e-3)
    # the mm box: metres, resting on its largest face whatever its file pose
    lo, hi = object_bounds(specs["box_mm"])
    assert sorted(hi - lo) == pytest.approx([0.04, 0.06, 0.1], abs=1e-6)
    assert (hi - lo)[2] == pytest.approx(0.04, abs=1e-6)
    assert specs["box_mm"].mass == pytest.approx(500 * 0.04 * 0.06 * 0.1, rel=1e-6)
    # the lying cylinder stays lying (axis horizontal), textured from its material
    lo, hi = object_bounds(specs["pin"])
    assert max(hi[:2] - lo[:2]) == pytest.approx(0.2, abs=1e-6)
    assert (hi - lo)[2] == pytest.approx(0.06, abs=1e-3)
    assert specs["pin"].parts[0].mesh.texture == str(meshes / "rolling_pin" / "material_0.png")
    # the YCB-like folder: one object from the textured OBJ (not the STL beside it), standing
    can = specs["002_master_chef_can"].parts[0].mesh
    assert can.source == str(meshes / "002_master_chef_can" / "google_16k" / "textured.obj")
    assert can.texture is not None
    # the collision sibling is the part's collision mesh
    assert specs["mug_2"].parts[0].mesh.contact == "collision mesh"
    text = out.read_text()
    assert "mug_col.obj" in text and "grasp_types: auto" in text
    assert "mesh: meshes/box_mm.stl" in text  # relative to the object file by default


def test_summary_lines(meshes, tmp_path, capsys):
    out = tmp_path / "o.yaml"
    _import(meshes / "cup", out, "--prefix", "lab_")
    printed = capsys.readouterr().out.splitlines()
    assert printed[0].startswith("lab_mug ")
    # an 8 x 8 x 10 cm box rests most probably on one of its four long sides, long side along x
    assert "10.0 x   8.0 x   8.0 cm" in printed[0] and "320.0 g" in printed[0]
    assert "x1 (m)" in printed[0] and " power " in printed[0]
    assert printed[-1].startswith(f"1 objects written to {out}; 320.0 g in all")


def test_scale_options(meshes, tmp_path):
    out = tmp_path / "o.yaml"
    assert _import(meshes / "cup", out, "--scale", "0.5", "--mass", "0.2", "--absolute") == 0
    (s,) = load_object_file(out)
    lo, hi = object_bounds(s)
    assert sorted(hi - lo) == pytest.approx([0.04, 0.04, 0.05], abs=1e-6)
    assert s.mass == pytest.approx(0.2)
    assert str(meshes / "cup" / "mug.obj") in out.read_text()
    extents = np.array([8.0, 6.0, 2.0])
    scale, note, _ = choose_scale(extents, [], ImportOptions(size_range=(0.03, 0.3)))
    assert scale == pytest.approx([0.00375] * 3) and "to fit 3-30 cm" in note
    scale, note, _ = choose_scale(extents / 100, [], ImportOptions(size_range=(0.03, 0.3)))
    assert scale == pytest.approx([1, 1, 1]) and note == "x1 (m)"


def test_urdf_scale_and_colour(tmp_path):
    folder = tmp_path / "random_urdfs" / "042"
    folder.mkdir(parents=True)
    trimesh.creation.box((8.0, 6.0, 2.0)).export(folder / "042.obj")
    (folder / "042.urdf").write_text(
        '<robot name="b"><link name="l"><visual><geometry>'
        '<mesh filename="042.obj" scale="0.015 0.015 0.015"/></geometry>'
        '<material name="m"><color rgba="0.1 0.2 0.9 1"/></material></visual></link></robot>'
    )
    result = import_meshes([tmp_path])
    (o,) = result.objects
    assert o.scale == pytest.approx((0.015,) * 3) and "042.urdf" in o.scale_note
    assert o.rgba == pytest.approx((0.1, 0.2, 0.9, 1))
    assert sorted(o.extents) == pytest.approx([0.03, 0.09, 0.12])
    assert o.extents[2] == pytest.approx(0.03)  # on its largest face


def test_upright_as_is_keeps_the_file_axes(meshes, tmp_path):
    out = tmp_path / "o.yaml"
    assert _import(meshes, out, "--upright", "as-is") == 1
    specs = {s.name: s for s in load_object_file(out)}
    assert specs["box_mm"].parts[0].quat == (1, 0, 0, 0)
    lo, hi = object_bounds(specs["box_mm"])
    assert (hi - lo)[2] > 0.04 + 1e-3  # the tilted box is not turned onto a face


def test_jpeg_texture_is_converted_beside_the_output(tmp_path):
    src = tmp_path / "src"
    _textured_cylinder(src / "can.obj", radius=0.03, height=0.1, lying=False)
    (src / "material.mtl").unlink()
    png = src / "material_0.png"
    Image.open(png).save(src / "can.jpg")
    png.unlink()
    before = sorted(p.name for p in src.iterdir())
    out = tmp_path / "out" / "set.yaml"
    assert main(["import-meshes", str(src), "--out", str(out)]) == 0
    (s,) = load_object_file(out)
    assert s.parts[0].mesh.texture == str((tmp_path / "out" / "set_assets" / "can.png").resolve())
    assert sorted(p.name for p in src.iterdir()) == before  # nothing beside the user's meshes


def test_collision_files_and_names(tmp_path):
    root = tmp_path / "r"
    (root / "duck").mkdir(parents=True)
    for name in ("duck.obj", "duck_vhacd.obj", "teddy_VHACD_CHs.obj"):
        trimesh.creation.box((0.05, 0.05, 0.05)).export(root / "duck" / name)
    found = find_meshes([root])
    assert [(f.mesh.name, f.collision and f.collision.name, f.lone_collision) for f in found] == [
        ("duck.obj", "duck_vhacd.obj", False),
        ("teddy_VHACD_CHs.obj", None, True),  # no visual mesh of its own: imported as itself
    ]
    assert all(is_collision_file(Path(n)) for n in ("a_col.obj", "b_coll.stl", "collision.obj"))
    assert not is_collision_file(Path("collar.obj"))
    assert unique_names(["a", "a", "mug"], prefix="", taken={"mug"}) == ["a", "a_2", "mug_2"]


def test_bad_input_exit_2_and_nothing_written(meshes, tmp_path, capsys):
    out = tmp_path / "o.yaml"
    assert _import(meshes / "bad", out) == 2
    err = capsys.readouterr().err
    assert "broken.stl" in err and "empty.obj" in err
    assert err.strip().splitlines()[-1] == f"error: {meshes / 'bad'}: no mesh could be imported"
    assert not out.exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    assert _import(empty, out) == 2
    assert "no mesh files (.obj, .stl, .ply) in it" in capsys.readouterr().err
    assert _import(tmp_path / "missing", out) == 2
    assert list(tmp_path.glob(".*tmp")) == []


def test_force_and_atomic_write(meshes, tmp_path, capsys, monkeypatch):
    out = tmp_path / "o.yaml"
    out.write_text("keep me\n")
    assert _import(meshes / "cup", out) == 2
    assert f"error: {out}: exists; pass --force to overwrite it" in capsys.readouterr().err
    assert out.read_text() == "keep me\n"
    # a file the loader refuses as a whole is never put in place, and leaves no temporary file
    result = import_meshes([meshes / "cup"])

    def refuse(path):
        raise GtdError(path, "version: needs 1, got 2")

    monkeypatch.setattr("gtd.object_files.load_object_file", refuse)
    with pytest.raises(GtdError, match="does not load"):
        write_object_file(result.objects, out, force=True)
    assert out.read_text() == "keep me\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["meshes", "o.yaml"]
    monkeypatch.undo()
    assert _import(meshes / "cup", out, "--force") == 0
    assert load_object_file(out)[0].name == "mug_2"


def test_an_object_the_loader_refuses_is_left_out(meshes, tmp_path, monkeypatch):
    result = import_meshes([meshes / "cup", meshes / "rolling_pin"])
    real = mesh_import.object_file_text

    def spoil(objects, out, **kw):  # a bad key on the mug only
        return real(objects, out, **kw).replace("- name: mug_2\n  mass:", "- name: mug_2\n  mas:")

    monkeypatch.setattr(mesh_import, "object_file_text", spoil)
    written, refused = write_object_file(result.objects, tmp_path / "o.yaml")
    assert [o.name for o in written] == ["pin"]
    assert refused[0][0] == "mug_2" and "mas" in refused[0][1]


def test_ply_is_converted_to_obj(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    ball = trimesh.creation.icosphere(subdivisions=2, radius=0.03)
    ball.visual.vertex_colors = [200, 30, 30, 255]
    ball.export(src / "ball.ply")
    out = tmp_path / "o.yaml"
    assert main(["import-meshes", str(src), "--out", str(out)]) == 0
    (s,) = load_object_file(out)
    assert s.parts[0].mesh.source == str(tmp_path / "o_assets" / "ball.obj")
    assert s.rgba == pytest.approx((0.784, 0.118, 0.118, 1), abs=1e-3)
    assert s.parts[0].grasp_types == auto_grasp_types(mesh_extents(s.parts[0].mesh.vertices))


def test_an_open_mesh_is_closed_beside_the_output(tmp_path, capsys):
    src = tmp_path / "src"
    src.mkdir()
    can = trimesh.creation.cylinder(radius=0.03, height=0.1, sections=24)
    top = np.flatnonzero(can.face_normals[:, 2] > 0.9)  # the lid: a 24-edge hole
    open_can = trimesh.Trimesh(can.vertices, np.delete(can.faces, top, axis=0), process=False)
    stray = trimesh.Trimesh([[1, 1, 1], [1.001, 1, 1], [1, 1.001, 1]], [[0, 1, 2]])
    trimesh.util.concatenate([open_can, stray]).export(src / "cup.obj")
    out = tmp_path / "o.yaml"
    assert main(["import-meshes", str(src), "--out", str(out)]) == 0
    assert "repaired (1 stray open piece(s) dropped, 1 hole(s) closed)" in capsys.readouterr().out
    (s,) = load_object_file(out)
    assert s.parts[0].mesh.source == str(tmp_path / "o_assets" / "cup.obj")
    assert s.parts[0].mesh.volume == pytest.approx(can.volume, rel=1e-6)
    assert sorted(p.name for p in src.iterdir()) == ["cup.obj"]


def _scan_like(path: Path, monkeypatch) -> float:
    """A ball as a scan leaves it, as OBJ: its cap off and a closed speck beside it; the hole
    stands for a ragged one (the fan fill is made to fail, as on a rim that is no simple loop).
    Returns the ball's volume."""
    ball = trimesh.creation.icosphere(subdivisions=3, radius=0.04)
    scan = trimesh.Trimesh(ball.vertices, ball.faces[ball.triangles_center[:, 2] < 0.03])
    speck = trimesh.creation.icosphere(subdivisions=0, radius=0.001)
    speck.apply_translation([0.0, 0.0, -0.045])
    trimesh.util.concatenate([scan, speck]).export(path)
    monkeypatch.setattr(mesh_import, "_fill_holes", lambda piece: (None, 0))
    return float(ball.volume)


def test_a_scan_whose_holes_are_not_simple_loops_is_rebuilt_by_meshfix(
    tmp_path, capsys, monkeypatch
):
    pytest.importorskip("pymeshfix")
    src = tmp_path / "src"
    src.mkdir()
    volume = _scan_like(src / "scan.obj", monkeypatch)
    out = tmp_path / "o.yaml"
    assert main(["import-meshes", str(src), "--out", str(out), "--scale", "1"]) == 0
    printed = capsys.readouterr().out
    assert (
        "repaired (1 small closed piece(s) dropped, 1 piece(s) rebuilt closed by MeshFix)"
        in printed
    )
    (s,) = load_object_file(out)
    assert s.parts[0].mesh.source == str(tmp_path / "o_assets" / "scan.obj")
    # the hole closed: the ball less at most its cap (4.3 % of it), the speck gone
    assert 0.95 * volume < s.parts[0].mesh.volume <= 1.001 * volume


def test_without_pymeshfix_such_a_scan_is_skipped_naming_it(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "pymeshfix", None)  # import pymeshfix: ImportError
    src = tmp_path / "src"
    src.mkdir()
    _scan_like(src / "scan.obj", monkeypatch)
    assert main(["import-meshes", str(src), "--out", str(tmp_path / "o.yaml")]) == 2
    err = capsys.readouterr().err
    assert f"warning: {src / 'scan.obj'}: " in err
    assert "its holes are not simple loops (pip install pymeshfix" in err and "; skipped" in err


def test_a_flat_mesh_is_skipped(tmp_path, capsys):
    src = tmp_path / "src"
    src.mkdir()
    square = trimesh.Trimesh(
        [[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0]], [[0, 1, 2], [0, 2, 3]]
    )
    square.export(src / "sheet.stl")
    assert main(["import-meshes", str(src), "--out", str(tmp_path / "o.yaml")]) == 2
    err = capsys.readouterr().err
    assert f"warning: {src / 'sheet.stl'}: " in err and "; skipped" in err
    assert not (tmp_path / "o.yaml").exists()


@pytest.mark.parametrize(
    ("name", "data"),
    [
        ("a.stl", b"\x00" * 80 + b"\xff\xff\xff\x7f"),  # a binary STL declaring 2^31 triangles
        ("b.obj", b"v 1 2\nf 1 2 3 4 five\nvt x\n"),
        ("c.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nend_header\n"),
        ("d.obj", b"\x89PNG\r\n\x1a\n" + bytes(range(256))),
    ],
)
def test_garbage_files_are_named_not_raised(tmp_path, capsys, name, data):
    src = tmp_path / "src"
    src.mkdir()
    (src / name).write_bytes(data)
    assert main(["import-meshes", str(src), "--out", str(tmp_path / "o.yaml")]) == 2
    err = capsys.readouterr().err
    assert f"warning: {src / name}: " in err and "Traceback" not in err
