"""Tests for gtd.synth: a tiny synthetic dataset validates, matches the renderer, resumes exactly."""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from gtd import cli
from gtd.dataset import list_ids, read_sample, read_split, validate_dataset
from gtd.io import DatasetError
from gtd.objects import HOUSEHOLD, YCB6
from gtd.synth import (
    ensure_synthetic,
    main,
    parse_objects,
    sample_id,
    synthesize,
)
from gtd.synthetic_render import SyntheticRenderer
from gtd.synthetic_scene import SceneConfig, intrinsics

TINY = SceneConfig(width=64, height=48)


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    root = tmp_path_factory.mktemp("synth") / "ds"
    stats = synthesize(root, n=2, seed=0, config=TINY, progress=False, preview=True)
    return root, stats


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for sub in ("images", "depth", "masks", "labels")
        for p in sorted((root / sub).iterdir())
    }


def test_output_is_a_valid_gtd_dataset(made):
    root, stats = made
    assert (stats.rendered, stats.skipped) == (2, 0)
    assert validate_dataset(root) == []
    assert cli.main(["validate", str(root)]) == 0
    info = yaml.safe_load((root / "dataset.yaml").read_text())
    assert info["image_size"] == [64, 48] and info["depth_scale"] == 0.001
    assert info["intrinsics"] == pytest.approx(intrinsics(TINY))
    assert info["synth"]["seed"] == 0 and info["synth"]["config"]["width"] == 64
    assert list_ids(root) == ["000000", "000001"]
    assert sorted(read_split(root, "train") + read_split(root, "test")) == ["000000", "000001"]
    assert (root / "preview.png").is_file()


def test_written_files_equal_the_rendered_sample(made):
    """Mask PNGs hold exactly the segmentation-derived masks; the image and depth round-trip."""
    root, _ = made
    with SyntheticRenderer(TINY) as r:
        for i in range(2):
            rendered = r.render(seed=0, index=i)
            disk = read_sample(root, sample_id(i))
            np.testing.assert_array_equal(disk.image, rendered.image)
            np.testing.assert_array_equal(disk.masks, rendered.masks)
            assert not disk.ignore.any()
            np.testing.assert_allclose(disk.depth, rendered.depth, atol=0.0005 + 1e-6)
            assert disk.labels is not None and disk.labels.shapes
            assert disk.labels.extra["gtd_synth"]["index"] == i
            objects = {o["object"] for o in disk.labels.extra["gtd_synth"]["objects"]}
            assert objects == {p.object for p in rendered.scene.placements}


def test_resume_renders_only_missing_samples_byte_identically(made, tmp_path):
    root, _ = made
    copy = tmp_path / "ds"
    shutil.copytree(root, copy)
    before = _files(copy)
    (copy / "images" / "000001.png").unlink()  # as if interrupted before the image was written
    (copy / "labels" / "000001.json").write_text("{broken")
    (copy / "masks" / ".000001.png.abc123.tmp").write_bytes(b"partial")
    stats = synthesize(copy, n=3, seed=0, config=TINY, progress=False)
    assert (stats.rendered, stats.skipped) == (2, 1)
    after = _files(copy)
    assert {k: after[k] for k in before} == before
    assert "images/000002.png" in after
    assert not list((copy / "masks").glob(".*.tmp"))
    assert validate_dataset(copy) == []


def test_worker_processes_give_the_same_bytes(made, tmp_path):
    root, _ = made
    other = tmp_path / "ds"
    stats = synthesize(other, n=2, seed=0, config=TINY, workers=2, progress=False)
    assert stats.rendered == 2
    assert _files(other) == _files(root)


def test_other_settings_are_refused(made, capsys):
    root, _ = made
    with pytest.raises(DatasetError, match="other settings"):
        synthesize(root, n=2, seed=1, config=TINY, progress=False)
    assert main(["--out", str(root), "--n", "2", "--size", "64x48", "--seed", "1", "--quiet"]) == 2
    assert "error:" in capsys.readouterr().err


def test_ensure_synthetic_renders_only_when_missing(tmp_path):
    root = ensure_synthetic(tmp_path / "auto", n=2, seed=0, size=(64, 48))
    assert validate_dataset(root) == []
    stamp = (root / "images" / "000001.png").stat().st_mtime_ns
    assert ensure_synthetic(root, n=2, seed=0, size=(64, 48)) == root
    assert (root / "images" / "000001.png").stat().st_mtime_ns == stamp


def test_cli_writes_the_chosen_objects(tmp_path, capsys):
    out = tmp_path / "cli"
    args = [
        "--out",
        str(out),
        "--n",
        "2",
        "--size",
        "64x48",
        "--objects",
        "ycb",
        "--quiet",
        "--seed",
        "5",
    ]
    assert main(args) == 0
    assert "2 rendered" in capsys.readouterr().out
    info = yaml.safe_load((out / "dataset.yaml").read_text())
    assert info["objects"] == list(YCB6)
    for sid in list_ids(out):
        s = read_sample(out, sid)
        assert {o["object"] for o in s.labels.extra["gtd_synth"]["objects"]} <= set(YCB6)
    assert main(args) == 0 and "0 rendered, 2 already there" in capsys.readouterr().out


def test_argument_parsing():
    assert parse_objects(["household", "mug", "banana"]) == (*HOUSEHOLD, "banana")
    with pytest.raises(ValueError, match="unknown object 'teapot'"):
        parse_objects(["teapot"])
    assert main(["--out", "x", "--objects", "teapot"]) == 2
