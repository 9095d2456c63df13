"""Tests for models.networks: every registered model, SegNet's unpooling, backbone weight files."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest
import torch
import torchvision
from torch import nn
from torchvision.models.vgg import cfgs, make_layers

from models import WeightsError, build_model, count_parameters, list_models
from models.networks import SegNet

REQUIRED = {"deeplab_resnet101", "deeplab_resnet50", "segnet_vgg16", "lraspp_mobilenet_v3"}
FAST = ["lraspp_mobilenet_v3", "deeplab_mobilenet_v3"]


def test_list_models_has_the_required_models():
    names = list_models()
    assert set(names) >= REQUIRED
    assert names == sorted(names)


# RGB-D for the fast models only: the ResNet/VGG builds cost seconds each (the 4-channel stem of
# those is checked in test_weights_file_initialises_the_resnet_backbone).
HEAVY = {"deeplab_resnet101", "deeplab_resnet50", "segnet_vgg16"}  # seconds to build: slow
CASES = [
    pytest.param(name, c, marks=[pytest.mark.slow] if name in HEAVY else [])
    for name, c in [(n, 3) for n in list_models()] + [(n, 4) for n in [*FAST, "segnet_vgg16"]]
]


@pytest.mark.parametrize(("name", "in_channels"), CASES)
def test_every_model_gives_logits_at_input_resolution(name, in_channels):
    torch.manual_seed(0)
    model = build_model(name, in_channels=in_channels).eval()
    x = torch.randn(1, in_channels, 64, 48)
    with torch.no_grad():
        y = model(x)
    assert isinstance(y, torch.Tensor)  # a tensor, not torchvision's {"out": ...}
    assert y.shape == (1, 6, 64, 48)
    assert y.dtype == torch.float32
    assert torch.isfinite(y).all()
    assert y.std() > 0  # not a constant map


def test_build_model_rejects_unknown_names_and_options():
    with pytest.raises(ValueError, match=r"unknown model 'nope'.*deeplab_resnet101"):
        build_model("nope")
    with pytest.raises(ValueError, match="no option 'depth'"):
        build_model("lraspp_mobilenet_v3", depth=3)
    with pytest.raises(ValueError, match="output_stride must be 8 or 16"):
        build_model("deeplab_resnet50", output_stride=32)


def test_options_left_at_none_keep_the_model_default():
    model = build_model("lraspp_mobilenet_v3", weights=None, num_classes=3)
    assert model(torch.randn(1, 3, 64, 48)).shape == (1, 3, 64, 48)


@pytest.mark.parametrize(
    ("output_stride", "rates", "feature_hw"), [(8, (12, 24, 36), (8, 6)), (16, (6, 12, 18), (4, 3))]
)
def test_deeplab_output_stride(output_stride, rates, feature_hw):
    model = build_model("deeplab_resnet50", output_stride=output_stride).eval()
    with torch.no_grad():
        features = model.backbone(torch.randn(1, 3, 64, 48))["out"]
    assert tuple(features.shape[-2:]) == feature_hw
    aspp = model.classifier[0]
    dilations = [m[0].dilation[0] for m in list(aspp.convs)[1:4]]
    assert tuple(dilations) == rates
    # output stride 16 keeps layer3's stride (only layer4 dilated); 8 dilates both
    layer3_stride = model.backbone.layer3[0].conv2.stride[0]
    assert layer3_stride == (2 if output_stride == 16 else 1)


def test_parameter_counts():
    # torchvision's DeepLabV3-ResNet101 without the aux head: 58.6 M; LRASPP-MobileNetV3: 3.2 M
    assert count_parameters(build_model("lraspp_mobilenet_v3")) == 3_218_988
    assert 29e6 < count_parameters(build_model("segnet_vgg16")) < 30e6


def test_segnet_decoder_places_features_at_the_encoder_argmax():
    """Plain upsampling would fill every position of each 2x2 window; max-unpooling with the
    encoder's indices leaves exactly the argmax position and zeros elsewhere."""
    torch.manual_seed(0)
    model = build_model("segnet_vgg16").eval()
    assert isinstance(model, SegNet)
    unpools = [m for m in model.modules() if isinstance(m, nn.MaxUnpool2d)]
    assert len(unpools) == 5
    pooled: list[tuple[torch.Tensor, torch.Tensor]] = []
    unpooled: list[torch.Tensor] = []
    model.pool.register_forward_hook(lambda m, i, o: pooled.append((o[0], o[1])))
    for u in unpools:
        u.register_forward_hook(lambda m, i, o: unpooled.append(o))
    with torch.no_grad():
        model(torch.randn(1, 3, 64, 48))
    # the first decoder stage unpools the last encoder pooling
    (values, indices), out = pooled[-1], unpooled[0]
    assert out.shape[-2:] == (4, 3)  # 64x48 halves four times to 4x3, pooled once more to 2x1
    flat = out.flatten(2)  # (B, C, h*w)
    torch.testing.assert_close(flat.gather(2, indices.flatten(2)), values.flatten(2))
    assert (flat != 0).sum(dim=2).max() <= indices.flatten(2).shape[2]  # zeros elsewhere
    # the last stage unpools decoder features with the first pooling's indices: non-zeros only
    # at those positions, so at most one per 2x2 window
    indices, out = pooled[0][1], unpooled[-1]
    assert out.shape[-2:] == (64, 48)
    allowed = torch.zeros_like(out).flatten(2).scatter_(2, indices.flatten(2), 1.0).view_as(out)
    assert (out != 0).any()
    assert not ((out != 0) & (allowed == 0)).any()
    windows = (out != 0).float().unfold(2, 2, 2).unfold(3, 2, 2).sum(dim=(-1, -2))
    assert windows.max() == 1


def test_segnet_output_depends_on_the_pooling_indices():
    """Same pooled values, different argmax positions: SegNet must answer differently."""
    torch.manual_seed(0)
    model = build_model("segnet_vgg16").eval()
    stage = model.decoder[-1]
    x = torch.randn(1, 64, 16, 12)
    idx_a = (torch.arange(16 * 12).reshape(16, 12) // 12 * 2 * 24 + torch.arange(12) * 2)[
        None, None
    ]
    idx_a = idx_a.expand(1, 64, 16, 12).contiguous()  # top-left of each window
    idx_b = idx_a + 25  # bottom-right of each window
    with torch.no_grad():
        a = stage(x, idx_a, [32, 24])
        b = stage(x, idx_b, [32, 24])
    assert not torch.allclose(a, b)


def _save(state: dict, path: Path) -> Path:
    torch.save(state, path)
    return path


@pytest.mark.slow
def test_weights_file_initialises_the_resnet_backbone(tmp_path):
    torch.manual_seed(1)
    resnet = torchvision.models.resnet50(weights=None)
    path = _save(resnet.state_dict(), tmp_path / "resnet50.pth")
    model = build_model("deeplab_resnet50", weights=str(path))
    torch.testing.assert_close(model.backbone.conv1.weight, resnet.conv1.weight, rtol=0, atol=0)
    torch.testing.assert_close(
        model.backbone.layer4[2].bn3.running_var, resnet.layer4[2].bn3.running_var, rtol=0, atol=0
    )
    # RGB-D: the RGB filters are kept, the depth filter is their mean
    rgbd = build_model("deeplab_resnet50", in_channels=4, weights=path)
    w = rgbd.backbone.conv1.weight
    torch.testing.assert_close(w[:, :3], resnet.conv1.weight, rtol=0, atol=0)
    torch.testing.assert_close(w[:, 3:], resnet.conv1.weight.mean(dim=1, keepdim=True))


def test_weights_file_initialises_mobilenet_and_vgg_backbones(tmp_path):
    torch.manual_seed(2)
    mobilenet = torchvision.models.mobilenet_v3_large(weights=None)
    path = _save(mobilenet.state_dict(), tmp_path / "mobilenet.pth")
    model = build_model("lraspp_mobilenet_v3", weights=path)
    torch.testing.assert_close(
        model.backbone["0"][0].weight, mobilenet.features[0][0].weight, rtol=0, atol=0
    )
    last = str(len(mobilenet.features) - 1)
    torch.testing.assert_close(
        model.backbone[last][0].weight, mobilenet.features[-1][0].weight, rtol=0, atol=0
    )

    # VGG16-BN: only the `features.*` part (a file without the 120M-parameter classifier works)
    # (torchvision's `vgg16_bn().features` layout, built without its classifier to stay fast)
    vgg_features = make_layers(cfgs["D"], batch_norm=True)
    vgg_features[41].running_mean.normal_()
    features = {f"features.{k}": v for k, v in vgg_features.state_dict().items()}
    path = _save(features, tmp_path / "vgg16_bn.pth")
    segnet = build_model("segnet_vgg16", weights=path)
    torch.testing.assert_close(segnet.encoder[0][0].weight, vgg_features[0].weight, rtol=0, atol=0)
    torch.testing.assert_close(
        segnet.encoder[4][7].running_mean, vgg_features[41].running_mean, rtol=0, atol=0
    )


def test_bad_weights_files_are_refused_with_the_file_name(tmp_path):
    with pytest.raises(WeightsError, match=r"missing\.pth: backbone weights file not found"):
        build_model("lraspp_mobilenet_v3", weights=tmp_path / "missing.pth")

    wrong = _save(torchvision.models.resnet18(weights=None).state_dict(), tmp_path / "resnet18.pth")
    with pytest.raises(WeightsError, match=r"resnet18\.pth: does not fit.*missing keys"):
        build_model("deeplab_resnet50", weights=wrong)

    class Payload:
        def __reduce__(self):
            return (print, ("pwned",))

    evil = tmp_path / "evil.pth"
    with evil.open("wb") as f:
        pickle.dump({"conv1.weight": Payload()}, f)
    with pytest.raises(WeightsError, match=r"evil\.pth: not a plain torch state dict"):
        build_model("lraspp_mobilenet_v3", weights=evil)


def test_fast_models_train_with_a_batch_of_two():
    torch.manual_seed(0)
    for name in FAST:
        model = build_model(name).train()
        x = torch.randn(2, 3, 64, 48)
        loss = nn.functional.binary_cross_entropy_with_logits(model(x), torch.rand(2, 6, 64, 48))
        loss.backward()
        grads = [p.grad for p in model.parameters() if p.requires_grad]
        assert all(g is not None and torch.isfinite(g).all() for g in grads)
