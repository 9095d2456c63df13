"""Tests for gtd.synth: a tiny synthetic dataset validates, matches the renderer, resumes exactly."""

import argparse
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from gtd import cli
from gtd.dataset import list_ids, read_sample, read_split, validate_dataset
from gtd.io import DatasetError
from gtd.objects import HOUSEHOLD, YCB6
from gtd.shard import Shard, parse_shard
from gtd.synth import (
    ensure_synthetic,
    main,
    parse_objects,
    sample_id,
    scene_config,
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


def _files(
    root: Path, subs: tuple[str, ...] = ("images", "depth", "masks", "labels")
) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for sub in subs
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
    splits = [read_split(root, k) for k in ("train", "val", "test")]
    assert sorted(i for ids in splits for i in ids) == [
        "000000",
        "000001",
    ]  # disjoint, together all images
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


@pytest.mark.slow
def test_worker_processes_give_the_same_bytes(made, tmp_path):
    root, _ = made
    other = tmp_path / "ds"
    stats = synthesize(other, n=2, seed=0, config=TINY, workers=2, progress=False)
    assert stats.rendered == 2
    assert _files(other) == _files(root)


def test_two_shards_into_one_folder_equal_one_machine(tmp_path, capsys):
    """`--shard 0/2` and `--shard 1/2` into one --out, then `gtd-data split`: every file, splits and
    dataset.yaml included, is byte-identical to a one-process run."""
    one = tmp_path / "a" / "ds"  # same folder name: dataset.yaml records it
    synthesize(one, n=5, seed=3, config=TINY, progress=False)
    both = tmp_path / "b" / "ds"
    args = ["--out", str(both), "--n", "5", "--seed", "3", "--size", "64x48", "--quiet"]
    assert main([*args, "--shard", "1/2"]) == 0
    out = capsys.readouterr().out
    assert "2 rendered" in out and f"run `gtd-data split {both}`" in out
    assert list_ids(both) == ["000001", "000003"] and not list((both / "splits").iterdir())
    # a stale temporary of the other shard (in flight) survives; this shard's own is removed
    (both / "masks" / ".000000.png.x1.tmp").write_bytes(b"in flight")
    (both / "masks" / ".000003.png.x2.tmp").write_bytes(b"stale")
    assert main([*args, "--shard", "1/2"]) == 0
    assert "0 rendered, 2 already there" in capsys.readouterr().out
    assert (both / "masks" / ".000000.png.x1.tmp").exists()
    assert not (both / "masks" / ".000003.png.x2.tmp").exists()
    (both / "masks" / ".000000.png.x1.tmp").unlink()
    assert main([*args, "--shard", "0/2"]) == 0
    assert list_ids(both) == list_ids(one)
    assert cli.main(["split", str(both)]) == 0  # the split seed is the dataset's own
    subs = ("images", "depth", "masks", "labels", "splits")
    assert _files(both, subs) == _files(one, subs)
    assert (both / "dataset.yaml").read_bytes() == (one / "dataset.yaml").read_bytes()


def test_shard_parsing():
    assert parse_shard("3/4") == Shard(3, 4) and Shard(3, 4).select(range(10)) == [3, 7]
    assert Shard().whole and Shard().select(range(3)) == [0, 1, 2]
    parts = [Shard(i, 3).select(range(10)) for i in range(3)]
    assert sorted(i for part in parts for i in part) == list(range(10))
    for bad in ("4/4", "-1/2", "1", "a/b", "0/0"):
        with pytest.raises(argparse.ArgumentTypeError, match="I/N"):
            parse_shard(bad)
    assert main(["--out", "x", "--shard", "2/2"]) == 2  # argparse's usage error


def test_other_settings_are_refused(made, capsys):
    root, _ = made
    with pytest.raises(DatasetError, match="other settings"):
        synthesize(root, n=2, seed=1, config=TINY, progress=False)
    assert main(["--out", str(root), "--n", "2", "--size", "64x48", "--seed", "1", "--quiet"]) == 2
    assert "error:" in capsys.readouterr().err


def test_the_objects_geometry_is_part_of_the_settings(tmp_path):
    import dataclasses

    from gtd.objects import OBJECTS, objects_digest

    spec = OBJECTS[TINY.objects[0]]
    wider = dataclasses.replace(
        spec, parts=(dataclasses.replace(spec.parts[0], size=(9.0, *spec.parts[0].size[1:])),)
    )
    assert objects_digest([spec]) == objects_digest([dataclasses.replace(spec)])
    assert objects_digest([spec]) != objects_digest([wider])

    root = tmp_path / "ds"
    synthesize(root, n=1, seed=0, config=TINY, progress=False)
    info = yaml.safe_load((root / "dataset.yaml").read_text())
    assert info["synth"]["objects_sha256"] == objects_digest(OBJECTS[n] for n in TINY.objects)
    # an object file edited since: the same names, other geometry
    info["synth"]["objects_sha256"] = "0" * 64
    (root / "dataset.yaml").write_text(yaml.safe_dump(info))
    with pytest.raises(DatasetError, match="geometry 000000000000"):
        synthesize(root, n=2, seed=0, config=TINY, progress=False)
    # a dataset made before the digest was recorded resumes as before
    del info["synth"]["objects_sha256"]
    (root / "dataset.yaml").write_text(yaml.safe_dump(info))
    assert synthesize(root, n=2, seed=0, config=TINY, progress=False).rendered == 1


def test_ensure_synthetic_renders_only_when_missing(tmp_path):
    root = ensure_synthetic(tmp_path / "auto", n=2, seed=0, size=(48, 64))
    assert validate_dataset(root) == []
    stamp = (root / "images" / "000001.png").stat().st_mtime_ns
    assert ensure_synthetic(root, n=2, seed=0, size=(48, 64)) == root
    assert (root / "images" / "000001.png").stat().st_mtime_ns == stamp


def test_ensure_synthetic_takes_scene_options(tmp_path):
    root = ensure_synthetic(
        tmp_path / "sim",
        n=2,
        size=(48, 64),
        scene={"objects": "ycb", "layout": "experiment", "max_distractors": 0},
    )
    info = yaml.safe_load((root / "dataset.yaml").read_text())
    assert info["synth"]["config"]["layout"] == "experiment"
    assert info["objects"] == list(YCB6)
    for sid in list_ids(root):
        objects = read_sample(root, sid).labels.extra["gtd_synth"]["objects"]
        assert len(objects) == 1 and objects[0]["object"] in YCB6
    with pytest.raises(ValueError, match=r"unknown scene option\(s\) \['colour'\]"):
        ensure_synthetic(tmp_path / "x", n=1, scene={"colour": "red"})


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


def test_object_files_render_in_worker_processes(tmp_path):
    """`--objects FILE.yaml` (or a recipe's synth_scene objects): the file's objects render, in
    spawned workers too (they register the parent's file objects), with exact masks."""
    import trimesh

    from gtd.objects import OBJECTS

    trimesh.creation.box(extents=(0.05, 0.05, 0.08)).export(tmp_path / "block.obj")
    path = tmp_path / "mine.yaml"
    path.write_text(
        "version: 1\nobjects:\n  - name: block_t\n    mass: 0.1\n    parts:\n"
        "      - {name: body, mesh: block.obj, grasp_types: [power]}\n"
    )
    try:
        config = scene_config((48, 64), {"objects": str(path), "layout": "experiment"})
        assert config.objects == ("block_t",)
        out = tmp_path / "data"
        synthesize(out, n=2, seed=0, config=config, workers=2, progress=False)
        for sid in list_ids(out):
            s = read_sample(out, sid)
            assert [o["object"] for o in s.labels.extra["gtd_synth"]["objects"]] == ["block_t"]
            assert s.masks is not None and s.masks[2].any()
            assert not np.delete(s.masks, 2, axis=0).any()  # power only
    finally:
        OBJECTS.pop("block_t", None)


@pytest.mark.parametrize(
    ("option", "value", "named"),
    [
        ("--seed", "-1", "argument --seed"),
        ("--n", "-3", "argument --n"),
        ("--workers", "0", "argument --workers"),
        ("--size", "30000x30000", "--size 30000x30000"),
        ("--size", "20000x8", "--size 20000x8"),
        ("--test-fraction", "1.5", "--test-fraction"),
        ("--max-objects", "0", "argument --max-objects"),
        ("--max-distractors", "-1", "argument --max-distractors"),
        ("--shadows", "2", "argument --shadows"),
        ("--shadows", "nan", "argument --shadows"),
    ],
)
def test_options_are_checked_before_anything_is_written(tmp_path, capsys, option, value, named):
    out = tmp_path / "ds"
    assert main(["--out", str(out), "--n", "1", "--quiet", option, value]) == 2
    err = capsys.readouterr().err
    assert named in err and "OpenGL" not in err and "Traceback" not in err
    assert not out.exists()  # a corrected rerun is not refused by a half-made dataset.yaml


def test_a_second_writer_of_the_same_shard_is_refused(tmp_path, capsys):
    from gtd.io import writer_lock
    from gtd.synth import lock_path

    out = tmp_path / "ds"
    out.mkdir()
    (out / "masks").mkdir()
    in_flight = out / "masks" / ".000000.png.abcdefgh.tmp"  # the running writer's temp file
    in_flight.write_bytes(b"partial")
    with writer_lock(lock_path(out, Shard())):  # another gtd-synth holds the shard
        assert main(["--out", str(out), "--n", "1", "--size", "64x48", "--quiet"]) == 2
        assert main(["--out", str(out), "--n", "1", "--shard", "0/1", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert f"is writing shard 0/1 of {out}" in err and err.count("error: ") == 2
    assert in_flight.exists() and not (out / "dataset.yaml").exists()


def test_stale_temporaries_held_by_a_live_writer_are_kept(tmp_path):
    from gtd.io import lock_fd
    from gtd.synth import _remove_stale_temporaries

    (tmp_path / "images").mkdir()
    held, stale = (tmp_path / "images" / f".00000{i}.png.abcdefgh.tmp" for i in (0, 1))
    held.write_bytes(b"x")
    stale.write_bytes(b"x")
    with held.open("rb") as f:
        assert lock_fd(f.fileno(), blocking=True)
        _remove_stale_temporaries(tmp_path, Shard())
    assert held.exists() and not stale.exists()
