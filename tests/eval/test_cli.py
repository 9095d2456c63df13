"""Tests for `gtd-eval` (eval.cli.main) on a tiny dataset built in the test: saved predictions
(.npy probabilities, .png bit-packed masks), threshold selection and files, errors."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch

from eval.cli import main, read_thresholds_file
from eval.metrics import MultiLabelMeter, ThresholdSweep
from gtd.dataset import read_sample, write_sample, write_splits
from gtd.io import write_png
from gtd.masks import pack_masks
from tests.tiny_data import MASK_TEST_IDS as TEST_IDS
from tests.tiny_data import MASK_TRAIN_IDS as TRAIN_IDS
from tests.tiny_data import MASK_VAL_IDS as VAL_IDS
from tests.tiny_data import make_checkpoint


def _noisy_probs(masks: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Positives in U(0.3, 1), negatives in U(0, 0.45): the best threshold lies near 0.3-0.45."""
    pos = rng.uniform(0.3, 1.0, masks.shape)
    neg = rng.uniform(0.0, 0.45, masks.shape)
    return np.where(masks, pos, neg).astype(np.float32)


def _write_npy(pred_dir: Path, root: Path, ids: list[str], *, seed: int = 0) -> None:
    rng = np.random.default_rng(seed)
    pred_dir.mkdir(parents=True, exist_ok=True)
    for sid in ids:
        s = read_sample(root, sid)
        np.save(pred_dir / f"{sid}.npy", _noisy_probs(s.masks, rng))


def _expected(root: Path, pred_dir: Path, ids: list[str], thresholds=0.5) -> dict:
    meter = MultiLabelMeter(thresholds=thresholds)
    for sid in ids:
        s = read_sample(root, sid)
        probs = torch.from_numpy(np.load(pred_dir / f"{sid}.npy"))[None]
        meter.update(probs, torch.from_numpy(s.masks)[None], torch.from_numpy(s.ignore)[None])
    return meter.compute()


def _run(*args: str) -> int:
    return main([*args, "--no-progress", "--workers", "0"])


def test_predictions_npy_metrics_match_direct_computation(tiny_dataset, tmp_path, capsys):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    out = tmp_path / "out"
    assert _run("--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(out)) == 0
    doc = json.loads((out / "metrics.json").read_text())
    exp = _expected(tiny_dataset, preds, TEST_IDS)
    assert list(doc["per_class"]) == [
        "large_wrap",
        "small_wrap",
        "power",
        "pinch",
        "precision",
        "tripod",
    ]
    for i, (name, entry) in enumerate(doc["per_class"].items()):
        assert entry["threshold"] == 0.5
        if np.isnan(exp["iou"][i]):
            assert entry["iou"] is None, name
        else:
            assert entry["iou"] == pytest.approx(exp["iou"][i], abs=1e-12), name
            assert entry["tp"] == exp["tp"][i]
    assert doc["per_class"]["tripod"]["iou"] is None  # never in GT, never predicted
    assert doc["mean_iou"] == pytest.approx(exp["mean_iou"])
    assert doc["num_images"] == 3
    assert doc["run"]["source"] == "predictions" and doc["run"]["split"] == "test"
    # te2 is 10x14, the others 12x16: all pixels but the ignored ones count.
    assert doc["num_pixels"] == 2 * 12 * 16 + 10 * 14 - 3 * 3
    for name in ("per_class_iou.csv", "table.md", "confusion_matrix.png", "iou_bars.png"):
        assert (out / name).is_file()
    printed = capsys.readouterr().out
    assert "| preds |" in printed and "Average" in printed


def test_two_prediction_folders_png_and_npy_are_compared(tiny_dataset, tmp_path):
    npy = tmp_path / "noisy"
    _write_npy(npy, tiny_dataset, TEST_IDS)
    png = tmp_path / "perfect"
    png.mkdir()
    for sid in TEST_IDS:
        s = read_sample(tiny_dataset, sid)
        write_png(png / f"{sid}.png", pack_masks(s.masks))
    out = tmp_path / "out"
    rc = _run(
        "--predictions",
        str(npy),
        "--predictions",
        str(png),
        "--data",
        str(tiny_dataset),
        "--out",
        str(out),
        "--name",
        "noisy model",
        "--name",
        "oracle",
    )
    assert rc == 0
    doc = json.loads((out / "metrics.json").read_text())
    assert set(doc) == {"noisy model", "oracle"}
    ious = [doc["oracle"]["per_class"][t]["iou"] for t in doc["oracle"]["per_class"]]
    assert ious[:5] == [1.0] * 5 and ious[5] is None
    assert doc["oracle"]["mean_iou"] == 1.0
    table = (out / "table.md").read_text()
    assert (
        "| noisy model |" in table
        and "| oracle | 1.00 | 1.00 | 1.00 | 1.00 | 1.00 | n/a | 1.00 |" in table
    )


@pytest.mark.slow
def test_auto_thresholds_maximise_iou_on_the_validation_split(tiny_dataset, tmp_path):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TRAIN_IDS + VAL_IDS + TEST_IDS)
    out = tmp_path / "out"
    rc = _run(
        "--predictions",
        str(preds),
        "--data",
        str(tiny_dataset),
        "--out",
        str(out),
        "--thresholds",
        "auto",
        "--force",  # the tiny set's 4 val images
    )
    assert rc == 0
    doc = json.loads((out / "metrics.json").read_text())
    sweep = ThresholdSweep()
    for sid in VAL_IDS:  # the default --val-split
        s = read_sample(tiny_dataset, sid)
        sweep.update(
            torch.from_numpy(np.load(preds / f"{sid}.npy"))[None],
            torch.from_numpy(s.masks)[None],
            torch.from_numpy(s.ignore)[None],
        )
    expected_thr, _ = sweep.best_thresholds()
    got = [doc["per_class"][t]["threshold"] for t in doc["per_class"]]
    np.testing.assert_allclose(got, expected_thr)
    assert all(0.3 <= t < 0.5 for t in got[:5]) and got[5] == 0.5, got
    assert doc["run"]["threshold_selection"]["num_images"] == len(VAL_IDS)
    assert doc["run"]["threshold_selection"]["split"] == "val"
    assert doc["split"] == "test" and doc["run"]["split"] == "test"
    exp = _expected(tiny_dataset, preds, TEST_IDS, thresholds=expected_thr)
    assert doc["mean_iou"] == pytest.approx(exp["mean_iou"])
    assert doc["mean_iou"] > _expected(tiny_dataset, preds, TEST_IDS)["mean_iou"]

    # The report is a thresholds file for a later run, and gives the same result.
    assert list(read_thresholds_file(out / "metrics.json")) == pytest.approx(got)
    out2 = tmp_path / "out2"
    rc = _run(
        "--predictions",
        str(preds),
        "--data",
        str(tiny_dataset),
        "--out",
        str(out2),
        "--thresholds",
        str(out / "metrics.json"),
    )
    assert rc == 0
    assert json.loads((out2 / "metrics.json").read_text())["mean_iou"] == pytest.approx(
        doc["mean_iou"]
    )


def test_auto_thresholds_refuse_fewer_than_five_val_images(tiny_dataset, tmp_path, capsys):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TRAIN_IDS + VAL_IDS + TEST_IDS)
    args = ("--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o"))
    assert _run(*args, "--thresholds", "auto") == 2
    err = capsys.readouterr().err
    assert "split 'val' has 4 image(s), under 5" in err and "--force" in err
    assert not (tmp_path / "o" / "metrics.json").exists()


def test_auto_thresholds_on_a_dataset_without_val_say_how_to_add_it(tiny_dataset, tmp_path, capsys):
    old = tmp_path / "old"
    shutil.copytree(tiny_dataset, old)
    (old / "splits" / "val.txt").unlink()  # as written before val existed
    preds = tmp_path / "preds"
    _write_npy(preds, old, TRAIN_IDS + TEST_IDS)
    args = ("--predictions", str(preds), "--data", str(old), "--out", str(tmp_path / "o"))
    assert _run(*args, "--thresholds", "auto") != 0
    err = capsys.readouterr().err
    assert "--thresholds auto tunes on split 'val'" in err
    assert "only train/test" in err and f"gtd-data split {old}" in err
    assert _run(*args) == 0  # fixed thresholds need no val split


@pytest.mark.parametrize(
    ("spec", "expected"),
    [("0.3", [0.3] * 6), ("0.1,0.2,0.3,0.4,0.5,0.6", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])],
)
def test_numeric_thresholds(tiny_dataset, tmp_path, spec, expected):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    out = tmp_path / "out"
    assert (
        _run(
            "--predictions",
            str(preds),
            "--data",
            str(tiny_dataset),
            "--out",
            str(out),
            "--thresholds",
            spec,
        )
        == 0
    )
    doc = json.loads((out / "metrics.json").read_text())
    assert [doc["per_class"][t]["threshold"] for t in doc["per_class"]] == pytest.approx(expected)


def test_thresholds_file_forms(tmp_path):
    (tmp_path / "list.json").write_text(json.dumps([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]))
    (tmp_path / "map.yaml").write_text(
        "large_wrap: 0.1\nsmall_wrap: 0.2\npower: 0.3\npinch: 0.4\nprecision: 0.5\ntripod: 0.6\n"
    )
    for name in ("list.json", "map.yaml"):
        assert list(read_thresholds_file(tmp_path / name)) == pytest.approx(
            [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
        )
    (tmp_path / "short.json").write_text("[0.5, 0.5]")
    with pytest.raises(ValueError, match="one per class"):
        read_thresholds_file(tmp_path / "short.json")
    (tmp_path / "partial.yaml").write_text("large_wrap: 0.1\n")
    with pytest.raises(ValueError, match="no threshold for small_wrap"):
        read_thresholds_file(tmp_path / "partial.yaml")


def _error(capsys) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err


def test_missing_predictions_are_counted(tiny_dataset, tmp_path, capsys):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS[:1])
    assert (
        _run("--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o"))
        == 2
    )
    err = _error(capsys)
    assert "error:" in err and "no prediction" in err and "2 of 3" in err


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        (np.full((6, 12, 16), np.nan, np.float32), "NaN"),
        (np.zeros((6, 8, 8), np.float32), "does not match"),
        (np.full((6, 12, 16), 3.0, np.float32), r"\[0, 1\]"),
        (np.zeros((6, 12, 16), np.int64), "float32"),
    ],
)
def test_bad_prediction_files_name_the_file(tiny_dataset, tmp_path, capsys, bad, match):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    np.save(preds / "te0.npy", bad)
    assert (
        _run("--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o"))
        == 2
    )
    err = _error(capsys)
    assert "te0.npy" in err
    assert re.search(match, err), err


def _npy_header_only(path: Path, shape: tuple[int, ...]) -> None:
    """A tiny .npy whose header claims `shape` float64 (what a size bomb looks like)."""
    header = np.lib.format.header_data_from_array_1_0(np.zeros(1))
    header["shape"] = shape
    with path.open("wb") as f:
        np.lib.format.write_array_header_1_0(f, header)
        f.write(bytes(64))


@pytest.mark.parametrize(
    ("write", "match"),
    [
        (lambda p: _npy_header_only(p, (6, 100000, 100000)), "does not match"),
        (lambda p: _npy_header_only(p, (6, 12, 16)), "truncated"),
        (
            lambda p: (
                np.savez(p.with_suffix(".npz"), a=np.zeros(3)) or p.with_suffix(".npz").rename(p)
            ),
            "an .npz archive",
        ),
        (lambda p: p.write_bytes(b"\x93NUMPY\x01\x00\xff\xff{'descr'"), "not a readable .npy"),
    ],
)
@pytest.mark.parametrize("workers", [0, 1])
def test_hostile_prediction_files_are_named_errors_in_workers_too(
    tiny_dataset, tmp_path, capsys, write, match, workers
):
    """Headers are checked before anything is allocated, and a worker process's error reaches
    the user as the same one-line error (exit 2), not torch's "Caught ... in DataLoader worker"."""
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    write(preds / "te1.npy")
    args = ["--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o")]
    assert main([*args, "--no-progress", "--workers", str(workers)]) == 2
    err = _error(capsys)
    assert "te1.npy" in err and re.search(match, err), err
    assert "DataLoader" not in err and "Traceback" not in err and err.count("error:") == 1


def test_a_junk_mask_in_a_worker_is_the_same_named_error(tiny_dataset, tmp_path, capsys):
    preds = tmp_path / "preds"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    (tiny_dataset / "masks" / "te0.png").write_bytes(b"junk")
    args = ["--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o")]
    errors = []
    for workers in ("0", "1"):
        assert main([*args, "--no-progress", "--workers", workers]) == 2
        errors.append(_error(capsys))
    assert errors[0] == errors[1] and "te0.png" in errors[0] and "DataLoader" not in errors[0]


def test_empty_split_is_a_clear_error(tiny_dataset, tmp_path, capsys):
    write_splits(tiny_dataset, {"test": []})
    preds = tmp_path / "preds"
    preds.mkdir()
    assert (
        _run("--predictions", str(preds), "--data", str(tiny_dataset), "--out", str(tmp_path / "o"))
        == 2
    )
    err = _error(capsys)
    assert "test.txt" in err and "no images" in err


def test_usage_errors(tiny_dataset, tmp_path, capsys):
    assert _run("--data", str(tiny_dataset)) == 2
    assert "at least one --checkpoint or --predictions" in _error(capsys)
    assert (
        _run("--predictions", str(tmp_path), "--data", str(tiny_dataset), "--write-thresholds") == 2
    )
    assert "--write-thresholds needs a --checkpoint" in _error(capsys)
    assert _run("--predictions", str(tmp_path / "nope"), "--data", str(tiny_dataset)) == 2
    assert "predictions folder not found" in _error(capsys)
    assert (
        _run("--predictions", str(tmp_path), "--data", str(tiny_dataset), "--thresholds", "2") == 2
    )
    assert "[0, 1]" in _error(capsys)
    assert (
        _run("--predictions", str(tmp_path), "--data", str(tiny_dataset), "--thresholds", "x.json")
        == 2
    )
    assert "not 'checkpoint', 'auto'" in _error(capsys)
    assert _run("--predictions", str(tmp_path), "--data", str(tiny_dataset), "--size", "big") == 2
    assert "WIDTHxHEIGHT" in capsys.readouterr().err
    assert (
        main(["--predictions", str(tmp_path), "--data", str(tiny_dataset), "--workers", "-1"]) == 2
    )
    assert "argument --workers: must be an integer >= 0" in capsys.readouterr().err
    assert _run("--predictions", str(tmp_path), "--data", str(tmp_path / "none")) == 2
    assert "dataset.yaml" in _error(capsys)


# --- checkpoints ---------------------------------------------------------------------------------


def _checkpoint(path: Path, name: str, *, seed: int, size=(6, 8)) -> Path:
    make_checkpoint(
        path,
        name=name,
        seed=seed,
        config={"data": {"size": list(size)}},
        normalization={"mean": [0.5, 0.5, 0.5], "std": [0.25, 0.25, 0.25]},
        thresholds=[0.5, 0.45, 0.5, 0.55, 0.5, 0.5],
    )
    return path


def _reference(ckpt_path: Path, root: Path, ids: list[str], *, size, thresholds) -> dict:
    """The metrics of a checkpoint computed without the CLI, one image at a time."""
    from models import load_predictor

    predictor = load_predictor(ckpt_path)
    meter = MultiLabelMeter(thresholds=thresholds)
    for sid in ids:
        s = read_sample(root, sid)
        x = torch.from_numpy(predictor.preprocess(s.image))[None]
        probs = predictor.probs_batch(x, size=size if size is not None else "native")
        meter.update(probs, torch.from_numpy(s.masks)[None], torch.from_numpy(s.ignore)[None])
    return meter.compute()


@pytest.mark.slow
def test_two_checkpoints_compared_with_their_stored_settings(tiny_dataset, tmp_path):
    a = _checkpoint(tmp_path / "a.pt", "lraspp_mobilenet_v3", seed=0)
    b = _checkpoint(tmp_path / "b.pt", "lraspp_mobilenet_v3", seed=1, size=(8, 8))
    out = tmp_path / "out"
    rc = _run(
        "--checkpoint", str(a), "--checkpoint", str(b), "--data", str(tiny_dataset),
        "--out", str(out), "--batch-size", "2", "--device", "cpu",
    )  # fmt: skip
    assert rc == 0
    doc = json.loads((out / "metrics.json").read_text())
    # Same architecture twice: told apart by file name.
    assert set(doc) == {"lraspp_mobilenet_v3 (a)", "lraspp_mobilenet_v3 (b)"}
    for key, path, size in (
        ("lraspp_mobilenet_v3 (a)", a, (6, 8)),
        ("lraspp_mobilenet_v3 (b)", b, (8, 8)),
    ):
        entry = doc[key]
        assert entry["run"]["input_size"] == list(size)
        assert entry["run"]["thresholds"] == "stored in the checkpoint"
        assert [entry["per_class"][t]["threshold"] for t in entry["per_class"]] == [
            0.5, 0.45, 0.5, 0.55, 0.5, 0.5,
        ]  # fmt: skip
        exp = _reference(
            path, tiny_dataset, TEST_IDS, size=size, thresholds=[0.5, 0.45, 0.5, 0.55, 0.5, 0.5]
        )
        got_tp = [entry["per_class"][t]["tp"] for t in entry["per_class"]]
        assert got_tp == list(exp["tp"])
        assert entry["num_pixels"] == exp["num_pixels"]
    table = (out / "table.md").read_text()
    assert table.count("| lraspp_mobilenet_v3 (") == 2


@pytest.mark.slow
def test_auto_thresholds_written_into_the_checkpoint(tiny_dataset, tmp_path):
    from models import read_checkpoint

    ckpt = _checkpoint(tmp_path / "m.pt", "lraspp_mobilenet_v3", seed=2)
    before = read_checkpoint(ckpt)
    out = tmp_path / "out"
    rc = _run(
        "--checkpoint", str(ckpt), "--data", str(tiny_dataset), "--out", str(out),
        "--thresholds", "auto", "--val-split", "train", "--val-images", "3", "--force",
        "--write-thresholds", "--size", "native",
    )  # fmt: skip
    assert rc == 0
    doc = json.loads((out / "metrics.json").read_text())
    chosen = [doc["per_class"][t]["threshold"] for t in doc["per_class"]]
    assert doc["run"]["threshold_selection"]["num_images"] == 3
    assert doc["run"]["input_size"] is None
    after = read_checkpoint(ckpt)
    assert after["thresholds"] == pytest.approx(chosen)
    assert after["thresholds"] != before["thresholds"]
    for key, value in before["state_dict"].items():
        assert torch.equal(value, after["state_dict"][key])
    assert after["config"] == before["config"] and after["normalization"] == before["normalization"]
    assert not list(tmp_path.glob(".m.pt.*"))
    # The stored thresholds are now what a plain run uses.
    out2 = tmp_path / "out2"
    assert (
        _run(
            "--checkpoint",
            str(ckpt),
            "--data",
            str(tiny_dataset),
            "--out",
            str(out2),
            "--size",
            "native",
        )
        == 0
    )
    doc2 = json.loads((out2 / "metrics.json").read_text())
    assert doc2["mean_iou"] == pytest.approx(doc["mean_iou"], nan_ok=True)


@pytest.mark.slow
def test_checkpoints_and_predictions_side_by_side_and_bad_checkpoint(
    tiny_dataset, tmp_path, capsys
):
    (tmp_path / "run1").mkdir()
    (tmp_path / "run2").mkdir()
    a = _checkpoint(tmp_path / "run1" / "best.pt", "lraspp_mobilenet_v3", seed=3)
    b = _checkpoint(tmp_path / "run2" / "best.pt", "lraspp_mobilenet_v3", seed=4)
    preds = tmp_path / "theirs"
    _write_npy(preds, tiny_dataset, TEST_IDS)
    out = tmp_path / "out"
    rc = _run(
        "--checkpoint", str(a), "--checkpoint", str(b), "--predictions", str(preds),
        "--data", str(tiny_dataset), "--out", str(out),
    )  # fmt: skip
    assert rc == 0
    # Same model and file name: told apart by folder.
    assert set(json.loads((out / "metrics.json").read_text())) == {
        "lraspp_mobilenet_v3 (run1/best)",
        "lraspp_mobilenet_v3 (run2/best)",
        "theirs",
    }
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"nope")
    assert _run("--checkpoint", str(junk), "--data", str(tiny_dataset), "--out", str(out)) == 2
    err = _error(capsys)
    assert "error:" in err and "junk.pt" in err
    assert _run("--checkpoint", str(tmp_path / "missing.pt"), "--data", str(tiny_dataset)) == 2
    assert "missing.pt" in _error(capsys)


def test_iou_per_object_set_when_the_dataset_records_it(tiny_dataset, tmp_path):
    """Images whose scene record names their object set are reported per set as well; the whole
    split's numbers stay those of all its images together."""
    from gtd.labelme import labelme_from_masks

    sets = {TEST_IDS[0]: "train", TEST_IDS[1]: "test", TEST_IDS[2]: "test"}
    for sid, name in sets.items():
        s = read_sample(tiny_dataset, sid)
        doc = labelme_from_masks(
            s.masks, image_path=f"../images/{sid}.png", extra={"gtd_synth": {"object_set": name}}
        )
        write_sample(tiny_dataset, sid, image=s.image, masks=s.masks, ignore=s.ignore, labels=doc)
    pred = tmp_path / "pred"
    _write_npy(pred, tiny_dataset, TEST_IDS)
    out = tmp_path / "out"
    assert _run("--predictions", str(pred), "--data", str(tiny_dataset), "--out", str(out)) == 0
    doc = json.loads((out / "metrics.json").read_text())
    assert set(doc["object_sets"]) == {"test", "train"}
    for name in ("train", "test"):
        ids = [i for i, n in sets.items() if n == name]
        exp = _expected(tiny_dataset, pred, ids)
        got = doc["object_sets"][name]
        assert got["num_images"] == len(ids)
        assert got["mean_iou"] == pytest.approx(exp["mean_iou"])
    whole = _expected(tiny_dataset, pred, TEST_IDS)
    assert [doc["per_class"][t]["tp"] for t in doc["per_class"]] == list(whole["tp"])
    assert "Per-class IoU per object set" in (out / "table.md").read_text()


def test_no_object_set_section_without_records(tiny_dataset, tmp_path):
    pred = tmp_path / "pred"
    _write_npy(pred, tiny_dataset, TEST_IDS)
    out = tmp_path / "out"
    assert _run("--predictions", str(pred), "--data", str(tiny_dataset), "--out", str(out)) == 0
    assert "object_sets" not in json.loads((out / "metrics.json").read_text())
