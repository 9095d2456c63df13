"""Tests for eval.metrics: hand-computed cases, agreement with torchmetrics and scikit-learn, batching,
ignore pixels, the empty-class rule, threshold sweeps, DDP reduction and error messages."""

from __future__ import annotations

import math
import os
import tempfile

import numpy as np
import pytest
import torch
import torch.multiprocessing as mp
from sklearn.metrics import jaccard_score
from torchmetrics.classification import MultilabelJaccardIndex

from eval.metrics import MultiLabelMeter, ThresholdSweep, resolve_thresholds, safe_ratio
from tests.eval import ddp_worker


def _random_maps(seed: int, shape=(3, 6, 9, 11), p_pos=0.3):
    g = torch.Generator().manual_seed(seed)
    probs = torch.rand(shape, generator=g)
    target = torch.rand(shape, generator=g) < p_pos
    return probs, target


def test_hand_computed_iou_on_tiny_masks():
    # One 2x3 image, two classes. Class 0: GT {0,1,2}, pred {1,2,3} -> TP 2, FP 1, FN 1 -> IoU 0.5.
    # Class 1: GT {5}, pred {} -> IoU 0, precision empty, recall 0.
    probs = torch.zeros(1, 2, 2, 3)
    target = torch.zeros(1, 2, 2, 3, dtype=torch.bool)
    flat_p, flat_t = probs.view(2, 6), target.view(2, 6)
    flat_t[0, [0, 1, 2]] = True
    flat_p[0, [1, 2, 3]] = 0.9
    flat_p[0, 0] = 0.5  # exactly at the threshold: not positive (prob > threshold)
    flat_t[1, 5] = True
    flat_p[1, 5] = 0.2
    meter = MultiLabelMeter(2, thresholds=0.5, class_names=["a", "b"])
    meter.update(probs, target)
    r = meter.compute()
    np.testing.assert_array_equal(r["tp"], [2, 0])
    np.testing.assert_array_equal(r["fp"], [1, 0])
    np.testing.assert_array_equal(r["fn"], [1, 1])
    np.testing.assert_array_equal(r["tn"], [2, 5])
    np.testing.assert_allclose(r["iou"], [0.5, 0.0])
    assert r["precision"][0] == pytest.approx(2 / 3)
    assert math.isnan(r["precision"][1])  # nothing predicted: 0/0 -> "nan" rule
    np.testing.assert_allclose(r["recall"], [2 / 3, 0.0])
    assert r["f1"][0] == pytest.approx(2 * 2 / (2 * 2 + 1 + 1))
    assert r["mean_iou"] == pytest.approx(0.25)
    assert r["mean_precision"] == pytest.approx(2 / 3)  # NaN skipped
    np.testing.assert_array_equal(r["confusion"][0], [[2, 1], [1, 2]])  # [[TN, FP], [FN, TP]]
    assert r["num_pixels"] == 6 and r["num_images"] == 1
    assert r["pixel_accuracy"] == pytest.approx((4 + 5) / 12)


def test_per_class_thresholds_are_used():
    probs = torch.tensor([0.3, 0.6]).view(1, 2, 1, 1).expand(1, 2, 1, 1).clone()
    target = torch.ones(1, 2, 1, 1, dtype=torch.bool)
    meter = MultiLabelMeter(2, thresholds=[0.2, 0.7])
    meter.update(probs, target)
    np.testing.assert_array_equal(meter.compute()["tp"], [1, 0])


@pytest.mark.parametrize("threshold", [0.5, 0.3])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_agrees_with_torchmetrics_and_sklearn(seed, threshold):
    probs, target = _random_maps(seed)
    # Make one class absent from GT and prediction to exercise the zero_division rule too.
    probs[:, 4] = 0.0
    target[:, 4] = False
    meter = MultiLabelMeter(thresholds=threshold, empty_class="zero")
    meter.update(probs, target)
    ours = meter.compute()["iou"]

    tm = MultilabelJaccardIndex(num_labels=6, threshold=threshold, average="none")
    tm.update(probs, target.long())
    np.testing.assert_allclose(ours, tm.compute().double().numpy(), atol=1e-6)

    y_true = target.permute(0, 2, 3, 1).reshape(-1, 6).numpy()
    y_pred = (probs > threshold).permute(0, 2, 3, 1).reshape(-1, 6).numpy()
    sk = jaccard_score(y_true, y_pred, average=None, zero_division=0)
    np.testing.assert_allclose(ours, sk, atol=1e-6)


def test_ignore_pixels_match_torchmetrics_ignore_index_and_dropping_them():
    probs, target = _random_maps(3)
    g = torch.Generator().manual_seed(7)
    ignore = torch.rand(probs.shape[0], *probs.shape[2:], generator=g) < 0.25  # (B, H, W)
    meter = MultiLabelMeter(empty_class="zero")
    meter.update(probs, target, ignore)
    r = meter.compute()

    tm_target = target.long()
    tm_target[ignore.unsqueeze(1).expand_as(tm_target)] = -1
    tm = MultilabelJaccardIndex(num_labels=6, average="none", ignore_index=-1)
    tm.update(probs, tm_target)
    np.testing.assert_allclose(r["iou"], tm.compute().double().numpy(), atol=1e-6)

    keep = ~ignore.reshape(-1)
    flat_p = probs.permute(0, 2, 3, 1).reshape(-1, 6)[keep]
    flat_t = target.permute(0, 2, 3, 1).reshape(-1, 6)[keep]
    dropped = MultiLabelMeter(empty_class="zero")
    dropped.update(flat_p.T.reshape(1, 6, -1, 1), flat_t.T.reshape(1, 6, -1, 1))
    d = dropped.compute()
    for key in ("tp", "fp", "fn", "tn"):
        np.testing.assert_array_equal(r[key], d[key])
    np.testing.assert_allclose(r["prob_confusion"], d["prob_confusion"], atol=1e-12)
    assert r["num_pixels"] == int(keep.sum())


def test_probability_confusion_matrix_by_hand():
    # 4 pixels, 3 classes. GT: p0 {0}, p1 {0, 1}, p2 {1}, p3 {} (no type).
    probs = torch.tensor(
        [
            [0.9, 0.7, 0.1, 0.2],  # class 0 per pixel
            [0.1, 0.5, 0.6, 0.4],  # class 1
            [0.0, 0.2, 0.3, 0.8],  # class 2
        ]
    ).view(1, 3, 1, 4)
    target = torch.tensor([[1, 1, 0, 0], [0, 1, 1, 0], [0, 0, 0, 0]], dtype=torch.bool).view(
        1, 3, 1, 4
    )
    meter = MultiLabelMeter(3)
    meter.update(probs, target)
    r = meter.compute()
    expected = np.array(
        [
            [(0.9 + 0.7) / 2, (0.1 + 0.5) / 2, (0.0 + 0.2) / 2],  # GT class 0: pixels 0, 1
            [(0.7 + 0.1) / 2, (0.5 + 0.6) / 2, (0.2 + 0.3) / 2],  # GT class 1: pixels 1, 2
            [np.nan, np.nan, np.nan],  # class 2 never in GT
        ]
    )
    np.testing.assert_allclose(r["prob_confusion"], expected, atol=1e-6)
    np.testing.assert_allclose(r["prob_confusion_none"], [0.2, 0.4, 0.8], atol=1e-6)
    np.testing.assert_array_equal(r["support"], [2, 2, 0])


def test_accumulation_over_batches_equals_one_big_batch():
    probs, target = _random_maps(4, shape=(7, 6, 5, 6))
    ignore = torch.zeros(7, 5, 6, dtype=torch.bool)
    ignore[2, :2] = True
    big = MultiLabelMeter(thresholds=[0.5, 0.4, 0.6, 0.5, 0.3, 0.7])
    big.update(probs, target, ignore)
    parts = MultiLabelMeter(thresholds=[0.5, 0.4, 0.6, 0.5, 0.3, 0.7])
    for sl in (slice(0, 1), slice(1, 4), slice(4, 7)):
        parts.update(probs[sl], target[sl], ignore[sl])
    a, b = big.compute(), parts.compute()
    for key in ("tp", "fp", "fn", "tn", "support"):
        np.testing.assert_array_equal(a[key], b[key])
    for key in ("iou", "precision", "recall", "f1", "prob_confusion", "prob_confusion_none"):
        np.testing.assert_allclose(a[key], b[key], rtol=1e-12)
    assert a["num_images"] == b["num_images"] == 7

    sweep_big, sweep_parts = ThresholdSweep(), ThresholdSweep()
    sweep_big.update(probs, target, ignore)
    for sl in (slice(0, 3), slice(3, 7)):
        sweep_parts.update(probs[sl], target[sl], ignore[sl])
    assert torch.equal(sweep_big.pos, sweep_parts.pos) and torch.equal(
        sweep_big.neg, sweep_parts.neg
    )


@pytest.mark.parametrize(("rule", "value"), [("nan", math.nan), ("zero", 0.0), ("one", 1.0)])
def test_empty_class_rule(rule, value):
    probs, target = _random_maps(5)
    probs[:, 2] = 0.1
    target[:, 2] = False
    meter = MultiLabelMeter(empty_class=rule)
    meter.update(probs, target)
    r = meter.compute()
    others = np.delete(r["iou"], 2)
    if math.isnan(value):
        assert math.isnan(r["iou"][2]) and math.isnan(r["f1"][2])
        assert r["mean_iou"] == pytest.approx(others.mean())
    else:
        assert r["iou"][2] == value and r["f1"][2] == value
        assert r["mean_iou"] == pytest.approx((others.sum() + value) / 6)


def test_default_empty_class_is_nan_and_all_empty_mean_is_nan():
    meter = MultiLabelMeter(2)
    assert meter.empty_class == "nan"
    meter.update(torch.zeros(1, 2, 2, 2), torch.zeros(1, 2, 2, 2, dtype=torch.bool))
    r = meter.compute()
    assert np.isnan(r["iou"]).all() and math.isnan(r["mean_iou"])


def test_inputs_not_modified_and_float_targets_accepted():
    probs, target = _random_maps(6)
    ignore = torch.zeros(3, 9, 11, dtype=torch.bool)
    p0, t0, i0 = probs.clone(), target.float(), ignore.clone()
    t_float = t0.clone()
    meter = MultiLabelMeter()
    meter.update(probs, t_float, ignore)
    assert torch.equal(probs, p0) and torch.equal(t_float, t0) and torch.equal(ignore, i0)
    ref = MultiLabelMeter()
    ref.update(probs, target, ignore)
    np.testing.assert_array_equal(meter.compute()["tp"], ref.compute()["tp"])


def test_reset_and_reduce_without_distributed_is_noop():
    probs, target = _random_maps(8)
    meter = MultiLabelMeter()
    meter.update(probs, target)
    before = meter.compute()
    meter.reduce_from_all_processes()
    np.testing.assert_array_equal(before["tp"], meter.compute()["tp"])
    meter.reset()
    with pytest.raises(ValueError, match="no pixels"):
        meter.compute()


@pytest.mark.parametrize(
    ("probs", "target", "ignore", "match"),
    [
        (torch.rand(2, 6, 4, 4), torch.zeros(2, 6, 4, 5), None, "does not match"),
        (torch.rand(2, 5, 4, 4), torch.zeros(2, 5, 4, 4), None, r"\(B, 6, H, W\)"),
        (torch.rand(6, 4, 4), torch.zeros(6, 4, 4), None, r"\(B, 6, H, W\)"),
        (
            torch.rand(2, 6, 4, 4),
            torch.zeros(2, 6, 4, 4),
            torch.zeros(2, 4, 3, dtype=torch.bool),
            "ignore",
        ),
        (torch.full((1, 6, 2, 2), math.nan), torch.zeros(1, 6, 2, 2), None, "NaN"),
        (torch.full((1, 6, 2, 2), 1.5), torch.zeros(1, 6, 2, 2), None, r"\[0, 1\].*sigmoid"),
        (torch.ones(1, 6, 2, 2, dtype=torch.long), torch.zeros(1, 6, 2, 2), None, "floating-point"),
        (torch.rand(1, 6, 2, 2), torch.full((1, 6, 2, 2), 0.5), None, "0 and 1"),
    ],
)
def test_clear_errors(probs, target, ignore, match):
    with pytest.raises(ValueError, match=match):
        MultiLabelMeter().update(probs, target, ignore)
    with pytest.raises(ValueError, match=match):
        ThresholdSweep().update(probs, target, ignore)


def test_bad_configuration_errors():
    with pytest.raises(ValueError, match="one per class"):
        MultiLabelMeter(thresholds=[0.5, 0.5])
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        resolve_thresholds(1.2)
    with pytest.raises(ValueError, match="empty_class"):
        MultiLabelMeter(empty_class="skip")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="empty_class"):
        safe_ratio(np.ones(1), np.ones(1), empty_class="x")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="no pixels"):
        ThresholdSweep().best_thresholds()


def test_sweep_curves_equal_meter_at_each_candidate():
    probs, target = _random_maps(9, shape=(2, 6, 16, 16))
    # Put some probabilities exactly on the grid to check the strict `>` at the boundary.
    probs[0, :, 0, :10] = torch.arange(1, 11, dtype=torch.float32) / 10
    sweep = ThresholdSweep(num_bins=20)
    sweep.update(probs, target)
    curves = sweep.iou_curves()
    for k in (1, 6, 10, 13, 19):
        meter = MultiLabelMeter(thresholds=sweep.thresholds[k - 1], empty_class="nan")
        meter.update(probs, target)
        np.testing.assert_allclose(curves[:, k - 1], meter.compute()["iou"], rtol=1e-12)


def test_best_thresholds_find_the_separating_threshold_and_keep_default_for_absent_class():
    # Class 0: positives have prob 0.8, negatives 0.35 -> any threshold in [0.35, 0.8) gives IoU 1;
    # the tie goes to the one nearest 0.5. Class 1: positives 0.3, negatives 0.1 -> best in [0.1, 0.3).
    # Class 2 has no positives: keeps the default and reports NaN.
    h = w = 4
    target = torch.zeros(1, 3, h, w, dtype=torch.bool)
    target[0, :2, :2] = True
    probs = torch.empty(1, 3, h, w)
    probs[0, 0] = torch.where(target[0, 0], 0.8, 0.35)
    probs[0, 1] = torch.where(target[0, 1], 0.3, 0.1)
    probs[0, 2] = 0.9
    sweep = ThresholdSweep(3, num_bins=100)
    sweep.update(probs, target)
    thr, best = sweep.best_thresholds()
    assert thr[0] == pytest.approx(0.5) and best[0] == pytest.approx(1.0)
    assert 0.1 <= thr[1] < 0.3 and best[1] == pytest.approx(1.0)
    assert thr[2] == 0.5 and math.isnan(best[2])
    meter = MultiLabelMeter(3, thresholds=thr)
    meter.update(probs, target)
    np.testing.assert_allclose(meter.compute()["iou"][:2], [1.0, 1.0])


@pytest.mark.slow
def test_reduce_from_all_processes_with_gloo():
    with tempfile.TemporaryDirectory() as tmp:
        result = os.path.join(tmp, "r.npz")
        mp.spawn(ddp_worker.run, args=(2, os.path.join(tmp, "init"), result), nprocs=2, join=True)
        got = np.load(result)
        probs, target = ddp_worker.random_maps(10, (4, 6, 5, 5))
        meter, sweep = MultiLabelMeter(), ThresholdSweep()
        meter.update(probs, target)
        sweep.update(probs, target)
        r = meter.compute()
        np.testing.assert_array_equal(got["tp"], r["tp"])
        np.testing.assert_allclose(got["pc"], r["prob_confusion"], rtol=1e-12)
        assert int(got["n"]) == 4
        np.testing.assert_array_equal(got["pos"], sweep.pos.numpy())


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")
def test_accumulates_on_the_inputs_device():
    probs, target = _random_maps(11)
    meter = MultiLabelMeter()
    meter.update(probs.cuda(), target.cuda())
    assert meter.tp.device.type == "cuda" and meter.prob_sum.dtype == torch.float64
    cpu = MultiLabelMeter()
    cpu.update(probs, target)
    np.testing.assert_array_equal(meter.compute()["tp"], cpu.compute()["tp"])
