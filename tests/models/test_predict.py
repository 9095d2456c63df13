"""Tests for models.predict: normalisation and single-image probabilities."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from models import build_model, default_normalization, predict_probs, to_input


def _image(h: int = 40, w: int = 56) -> np.ndarray:
    return np.random.default_rng(0).integers(0, 256, (h, w, 3), dtype=np.uint8)


def test_to_input_normalises_rgb_and_depth():
    image = _image()
    depth = np.full(image.shape[:2], 1.5, np.float32)
    norm = default_normalization(4)
    x = to_input(image, normalization=norm, depth=depth)
    assert x.shape == (1, 4, 40, 56) and x.dtype == torch.float32
    expected_red = (image[..., 0] / 255.0 - 0.485) / 0.229
    np.testing.assert_allclose(x[0, 0].numpy(), expected_red, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(x[0, 3].numpy(), (1.5 - norm["mean"][3]) / norm["std"][3])


def test_predict_probs_is_sigmoid_of_the_logits():
    torch.manual_seed(0)
    model = build_model("lraspp_mobilenet_v3").train()
    image = _image()
    before = image.copy()
    norm = default_normalization(3)
    probs = predict_probs(model, image, normalization=norm)
    assert probs.shape == (6, 40, 56) and probs.dtype == np.float32
    assert (probs >= 0).all() and (probs <= 1).all()
    model.eval()
    with torch.no_grad():
        expected = torch.sigmoid(model(to_input(image, normalization=norm)))[0].numpy()
    np.testing.assert_allclose(probs, expected, rtol=0, atol=1e-6)
    np.testing.assert_array_equal(image, before)  # input not modified


def test_predict_probs_restores_the_train_mode():
    model = build_model("lraspp_mobilenet_v3").train()
    predict_probs(model, _image(), normalization=default_normalization(3))
    assert model.training


def test_rgbd_models_need_depth_and_rgb_models_refuse_it():
    model = build_model("lraspp_mobilenet_v3", in_channels=4)
    image = _image()
    with pytest.raises(ValueError, match="RGB-D input: pass depth"):
        predict_probs(model, image, normalization=default_normalization(4))
    with pytest.raises(ValueError, match="depth shape"):
        predict_probs(
            model, image, normalization=default_normalization(4), depth=np.zeros((3, 3), np.float32)
        )
    probs = predict_probs(
        model,
        image,
        normalization=default_normalization(4),
        depth=np.ones(image.shape[:2], np.float32),
    )
    assert probs.shape == (6, 40, 56)
    with pytest.raises(ValueError, match="RGB input only"):
        to_input(image, normalization=default_normalization(3), depth=np.ones((40, 56), np.float32))


def test_bad_images_and_normalisations_are_refused():
    with pytest.raises(ValueError, match=r"\(H, W, 3\) uint8 RGB"):
        to_input(np.zeros((4, 4, 3), np.float32), normalization=default_normalization(3))
    with pytest.raises(ValueError, match="positive stds"):
        to_input(_image(), normalization={"mean": [0, 0, 0], "std": [1, 0, 1]})
