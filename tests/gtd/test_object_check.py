"""Tests for gtd.object_check and `gtd-data objects`: standing, sizes, contact sheet, exit codes."""

import numpy as np
import pytest
import trimesh

from gtd.cli import main
from gtd.io import read_image
from gtd.object_check import check_objects, format_table
from gtd.object_files import load_object_file

FILE = """version: 1
objects:
  - name: brick
    mass: 0.3
    parts:
      - name: body
        mesh: brick.obj
        grasp_types: auto
  - name: pole
    mass: 0.2
    parts:
      - name: body
        geom: capsule
        size: [0.01, 0.1]
        quat: [0.9962, 0.0872, 0, 0]
        grasp_types: auto
"""


@pytest.fixture
def object_file(tmp_path):
    trimesh.creation.box(extents=(0.04, 0.06, 0.02)).export(tmp_path / "brick.obj")
    path = tmp_path / "objects.yaml"
    path.write_text(FILE)
    return path


def test_a_brick_stands_and_a_pole_on_its_round_end_falls(object_file):
    specs = load_object_file(object_file)
    results, sheet = check_objects(specs, settle_s=1.0, sheet=False)
    brick, pole = results
    assert brick.stands and brick.size_cm == (4.0, 6.0, 2.0) and brick.tilt_deg < 1
    assert brick.contact == "body: convex hull (1)"
    assert not pole.stands and pole.tilt_deg > 45
    assert sheet is None
    table = format_table(results)
    assert "brick" in table and "FALLS" in table


def test_cli_writes_the_sheet_and_exits_1_where_one_falls(object_file, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["objects", str(object_file), "--out", str(out), "--settle", "1.0"]) == 1
    captured = capsys.readouterr()
    assert "2 objects, 1 stand" in captured.out
    assert "does not stand: pole" in captured.err
    sheet = read_image(out / "objects.png")
    assert sheet.shape == (240 + 44, 2 * 240, 3) and sheet.std() > 10
    assert not list(out.glob(".*.tmp"))  # written atomically


def test_cli_on_a_standing_set_exits_0(tmp_path, capsys):
    assert main(["objects", "ycb6", "--out", str(tmp_path), "--settle", "0.5"]) == 0
    assert "6 objects, 6 stand" in capsys.readouterr().out


def test_cli_bad_file_is_one_error_line_and_exit_2(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(FILE.replace("brick.obj", "missing.obj"))
    assert main(["objects", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}: object brick: parts.body.mesh:")
    assert not (tmp_path / "o").exists()


def test_sheet_tiles_show_each_object_alone(object_file):
    specs = load_object_file(object_file)
    _, sheet = check_objects(specs[:1], settle_s=0.2)
    assert sheet is not None and sheet.dtype == np.uint8 and sheet.shape == (284, 240, 3)
