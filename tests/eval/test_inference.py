"""Tests for eval.inference: batched model inference at label resolution, and saved predictions."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch import nn

from eval.inference import (
    PredictionSet,
    evaluate_model,
    evaluate_predictions,
    read_prediction,
    validation_ids,
)
from eval.metrics import MultiLabelMeter
from gtd.dataset import read_sample
from gtd.io import DatasetError
from models import PredictorError, predictor_from_model
from tests.tiny_data import MASK_TEST_IDS as TEST_IDS
from tests.tiny_data import MASK_TRAIN_IDS as TRAIN_IDS

NORM = {"mean": [0.5, 0.4, 0.3], "std": [0.2, 0.25, 0.3]}


class PixelNet(nn.Module):
    """1x1 convolution: a deterministic per-pixel model that works at any size."""

    def __init__(self, in_channels: int = 3, *, as_dict: bool = False) -> None:
        super().__init__()
        g = torch.Generator().manual_seed(0)
        self.conv = nn.Conv2d(in_channels, 6, 1)
        with torch.no_grad():
            self.conv.weight.copy_(torch.randn(6, in_channels, 1, 1, generator=g))
            self.conv.bias.copy_(torch.randn(6, generator=g) * 0.5)
        self.as_dict = as_dict

    def forward(self, x: torch.Tensor):
        out = self.conv(x)
        return {"out": out} if self.as_dict else out


def _p(model: nn.Module, in_channels: int = 3, **kw):
    """The model behind the `Predictor` contract (no recorded training size: native by default)."""
    norm = NORM if in_channels == 3 else {"mean": [*NORM["mean"], 1.0], "std": [*NORM["std"], 0.5]}
    return predictor_from_model(
        model, name="pixel_net", in_channels=in_channels, normalization=norm, **kw
    )


def _expected(root, ids, model) -> dict:
    """Per-image, unbatched reference: normalise by hand, run, sigmoid, accumulate."""
    meter = MultiLabelMeter()
    mean = torch.tensor(NORM["mean"]).view(3, 1, 1)
    std = torch.tensor(NORM["std"]).view(3, 1, 1)
    with torch.no_grad():
        for sid in ids:
            s = read_sample(root, sid)
            x = (torch.from_numpy(s.image).permute(2, 0, 1).float() / 255 - mean) / std
            out = model(x[None])
            probs = torch.sigmoid(out["out"] if isinstance(out, dict) else out)
            meter.update(probs, torch.from_numpy(s.masks)[None], torch.from_numpy(s.ignore)[None])
    return meter.compute()


@pytest.mark.parametrize("batch_size", [1, 2, 3])
def test_evaluate_model_equals_per_image_reference_for_any_batch_size(tiny_dataset, batch_size):
    model = PixelNet()
    meter = MultiLabelMeter()
    n = evaluate_model(
        _p(model),
        tiny_dataset,
        [meter],
        split="test",
        batch_size=batch_size,
        progress=False,
    )
    assert n == len(TEST_IDS)  # te2 has another size: it forms its own group
    got, exp = meter.compute(), _expected(tiny_dataset, TEST_IDS, model)
    for key in ("tp", "fp", "fn", "tn"):
        np.testing.assert_array_equal(got[key], exp[key])
    np.testing.assert_allclose(got["prob_confusion"], exp["prob_confusion"], rtol=1e-5)


def test_evaluate_model_with_ids_and_dict_output(tiny_dataset):
    model = PixelNet(as_dict=True)
    meter = MultiLabelMeter()
    evaluate_model(_p(model), tiny_dataset, [meter], ids=TRAIN_IDS[:2], progress=False)
    np.testing.assert_array_equal(
        meter.compute()["tp"], _expected(tiny_dataset, TRAIN_IDS[:2], model)["tp"]
    )


def test_other_network_size_is_scored_at_label_resolution(tiny_dataset):
    meter = MultiLabelMeter()
    evaluate_model(_p(PixelNet()), tiny_dataset, [meter], size=(6, 8), progress=False)
    r = meter.compute()
    assert r["num_pixels"] == 2 * 12 * 16 + 10 * 14 - 3 * 3
    # the training size recorded with the model is the default, and it changes the result
    trained = MultiLabelMeter()
    evaluate_model(_p(PixelNet(), input_size=(6, 8)), tiny_dataset, [trained], progress=False)
    np.testing.assert_array_equal(trained.compute()["tp"], r["tp"])
    native = MultiLabelMeter()
    evaluate_model(
        _p(PixelNet(), input_size=(6, 8)), tiny_dataset, [native], size="native", progress=False
    )
    assert not np.array_equal(native.compute()["prob_confusion"], r["prob_confusion"])


def test_probs_batch_resizes_and_checks_output():
    x = torch.randn(2, 3, 12, 16)
    probs = _p(PixelNet()).probs_batch(x, size=(6, 8), out_size=(24, 32))
    assert probs.shape == (2, 6, 24, 32) and probs.min() >= 0 and probs.max() <= 1
    same = _p(PixelNet()).probs_batch(x)
    torch.testing.assert_close(same, torch.sigmoid(PixelNet()(x)))
    depth = torch.randn(1, 4, 12, 16)
    assert _p(PixelNet(4), 4).probs_batch(depth, size=(6, 8)).shape == (1, 6, 12, 16)

    class Wrong(nn.Module):
        def forward(self, x):
            return x[:, :2]

    with pytest.raises(PredictorError, match=r"expected \(2, 6, h, w\)"):
        _p(Wrong()).probs_batch(x)


def test_prediction_set_reads_npy_and_png(tiny_dataset, tmp_path):
    from gtd.io import write_png
    from gtd.masks import pack_masks

    preds = tmp_path / "p"
    preds.mkdir()
    for sid in TEST_IDS:
        s = read_sample(tiny_dataset, sid)
        if sid == "te0":
            np.save(preds / f"{sid}.npy", s.masks.astype(np.float32) * 0.8)
        else:
            write_png(preds / f"{sid}.png", pack_masks(~s.masks))
    ds = PredictionSet(preds, tiny_dataset, split="test")
    assert ds.files[0].suffix == ".npy" and ds.files[1].suffix == ".png"
    assert ds[1]["probs"].dtype == torch.float32
    meter = MultiLabelMeter(empty_class="zero")
    assert evaluate_predictions(ds, [meter], batch_size=2, progress=False) == 3
    r = meter.compute()
    # te0 perfect; te1/te2 predict the complement: TP only from te0.
    te0 = read_sample(tiny_dataset, "te0")
    expected_tp = (te0.masks & ~te0.ignore).sum(axis=(1, 2))
    np.testing.assert_array_equal(r["tp"], expected_tp)


def test_prediction_set_reads_gtd_predict_folders(tiny_dataset, tmp_path):
    """gtd-predict's layout, `DIR/ID/probs.npy` (or `masks.png`), is read as `DIR/ID.npy`."""
    preds = tmp_path / "p"
    for sid in TEST_IDS:
        (preds / sid).mkdir(parents=True)
        np.save(preds / sid / "probs.npy", read_sample(tiny_dataset, sid).masks.astype(np.float32))
    ds = PredictionSet(preds, tiny_dataset, split="test")
    assert [f.relative_to(preds).as_posix() for f in ds.files] == [
        f"{sid}/probs.npy" for sid in TEST_IDS
    ]
    meter = MultiLabelMeter(empty_class="zero")
    evaluate_predictions(ds, [meter], batch_size=2, progress=False)
    assert not meter.compute()["fp"].any()


def test_read_prediction_errors(tmp_path):
    bad = tmp_path / "x.npy"
    bad.write_bytes(b"not numpy")
    with pytest.raises(DatasetError, match=r"x\.npy: not a readable"):
        read_prediction(bad, shape=(2, 2))
    rgb = tmp_path / "y.png"
    from gtd.io import write_png

    write_png(rgb, np.zeros((2, 2, 3), np.uint8))
    with pytest.raises(DatasetError, match="single-channel"):
        read_prediction(rgb, shape=(2, 2))


def test_validation_ids_is_a_seeded_subset(tiny_dataset):
    assert validation_ids(tiny_dataset, split="train", limit=None) == TRAIN_IDS
    sub = validation_ids(tiny_dataset, split="train", limit=3)
    assert len(sub) == 3 and set(sub) <= set(TRAIN_IDS) and sub == sorted(sub)
    assert sub == validation_ids(tiny_dataset, split="train", limit=3)
    with pytest.raises(DatasetError, match="not found"):
        validation_ids(tiny_dataset, split="nope")
