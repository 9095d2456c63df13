"""The offline ImageNet MobileNetV2 backbone and its LR-ASPP model."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import torch
import torchvision

from models import WeightsError, build_model, bundled_mobilenet_v2_weights
from models.pretrained import WEIGHTS_PACKAGE


def test_output_stride_16_and_shapes() -> None:
    model = build_model("lraspp_mobilenet_v2").eval()
    feats = model.backbone(torch.zeros(1, 3, 64, 96))
    assert feats["low"].shape[-2:] == (8, 12)  # stride 8
    assert feats["high"].shape[-2:] == (4, 6)  # stride 16 after dilating the last stage
    assert model(torch.zeros(1, 3, 64, 48)).shape == (1, 6, 64, 48)
    assert build_model("lraspp_mobilenet_v2", in_channels=4)(torch.zeros(1, 4, 64, 48)).shape == (
        1,
        6,
        64,
        48,
    )


def test_weights_file_initialises_the_backbone(tmp_path: Path) -> None:
    torch.manual_seed(0)
    reference = torchvision.models.mobilenet_v2(weights=None)
    path = tmp_path / "mobilenet_v2.pth"
    torch.save(reference.state_dict(), path)
    model = build_model("lraspp_mobilenet_v2", weights=path)
    got = model.backbone["0"][0].weight  # first conv of features
    assert torch.equal(got, reference.features[0][0].weight)
    assert torch.equal(model.backbone["18"][0].weight, reference.features[18][0].weight)


def test_missing_wheel_names_the_install_command(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: None)
    with pytest.raises(WeightsError, match=f"pip install --no-deps {WEIGHTS_PACKAGE}"):
        bundled_mobilenet_v2_weights()


@pytest.mark.skipif(
    importlib.util.find_spec(WEIGHTS_PACKAGE.replace("-", "_")) is None,
    reason=f"{WEIGHTS_PACKAGE} not installed",
)
def test_bundled_imagenet_weights_load() -> None:
    path = bundled_mobilenet_v2_weights()
    state = torch.load(path, weights_only=True)
    model = build_model("lraspp_mobilenet_v2", weights="imagenet")
    assert torch.equal(model.backbone["0"][0].weight, state["features.0.0.weight"])
