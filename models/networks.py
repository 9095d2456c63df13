"""The segmentation networks and their registry: DeepLab (atrous ResNet + ASPP), SegNet (VGG16-BN
with max-unpooling) and small MobileNetV3 models for CPUs.

Every model maps a normalised input (B, C, H, W) float32 to logits (B, num_classes, H, W) at the
input resolution, as a plain tensor (torchvision's segmentation models return a dict; a tensor
keeps ONNX and TorchScript export simple). Probabilities are `sigmoid(logits)`: the six grasp
types are independent labels that may overlap, not a softmax over classes.
"""

from __future__ import annotations

import functools
import itertools
import os
from collections.abc import Callable
from pathlib import Path

import torch
import torch.nn.functional as F
import torchvision
from torch import Tensor, nn
from torchvision.models._utils import IntermediateLayerGetter
from torchvision.models.segmentation.deeplabv3 import DeepLabHead
from torchvision.models.segmentation.deeplabv3 import DeepLabV3 as _TvDeepLabV3
from torchvision.models.segmentation.lraspp import LRASPP as _TvLRASPP
from torchvision.models.vgg import cfgs, make_layers

from gtd.errors import GtdError
from gtd.taxonomy import NUM_CLASSES
from models._registry import register


class WeightsError(GtdError):
    """A backbone weights file is missing, unreadable or does not fit the backbone."""


def count_parameters(model: nn.Module) -> int:
    """Return the number of parameters (trainable or not) of `model`."""
    return sum(p.numel() for p in model.parameters())


# --- backbone weights and input channels -------------------------------------------------------


def load_backbone_weights(backbone: nn.Module, path: str | os.PathLike[str]) -> None:
    """Load a local torchvision weights file into a classification backbone, in place.

    Accepts a classification state dict (`resnet101-63fe2227.pth`, `vgg16_bn-6c64b313.pth`,
    `mobilenet_v3_large-8738ca79.pth`, ...) or a torchvision segmentation state dict whose keys
    start with `backbone.`. Keys of the classifier head (`fc.`, `classifier.`) may be missing or
    extra; every other backbone key must be present with the right shape.

    Raises:
        WeightsError: the file is missing, holds pickled objects, or does not fit `backbone`.
    """
    path = Path(path)
    if not path.is_file():
        raise WeightsError(f"{path}: backbone weights file not found")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises UnpicklingError, RuntimeError, EOFError, ...
        raise WeightsError(
            f"{path}: not a plain torch state dict (loaded with weights_only=True): {exc}"
        ) from None
    if isinstance(state, dict) and isinstance(state.get("state_dict"), dict):
        state = state["state_dict"]
    if not isinstance(state, dict) or not all(isinstance(v, Tensor) for v in state.values()):
        raise WeightsError(f"{path}: expected a state dict of tensors")
    if any(k.startswith("backbone.") for k in state):
        state = {k[len("backbone.") :]: v for k, v in state.items() if k.startswith("backbone.")}
    head_prefixes = ("fc.", "classifier.")
    own = backbone.state_dict()
    missing = [k for k in own if k not in state and not k.startswith(head_prefixes)]
    unexpected = [k for k in state if k not in own and not k.startswith(head_prefixes)]
    wrong = [k for k in own if k in state and state[k].shape != own[k].shape]
    wrong = [k for k in wrong if not k.startswith(head_prefixes)]
    if missing or unexpected or wrong:
        parts = []
        if missing:
            parts.append(f"{len(missing)} missing keys (e.g. {missing[0]})")
        if unexpected:
            parts.append(f"{len(unexpected)} unexpected keys (e.g. {unexpected[0]})")
        if wrong:
            k = wrong[0]
            parts.append(f"shape mismatch at {k}: {tuple(state[k].shape)} vs {tuple(own[k].shape)}")
        raise WeightsError(
            f"{path}: does not fit the {type(backbone).__name__} backbone: {'; '.join(parts)}"
        )
    usable = {k: v for k, v in state.items() if k in own and v.shape == own[k].shape}
    backbone.load_state_dict(usable, strict=False)


def _adapt_first_conv(parent: nn.Module, attr: str, in_channels: int, *, pretrained: bool) -> None:
    """Replace `parent.<attr>` (a Conv2d with 3 inputs) by one with `in_channels` inputs.

    With `pretrained` weights the RGB filters are kept and each extra channel (depth) gets the
    mean of the RGB filters, the usual way to start an RGB-D network from an RGB one; without,
    the new filters get the Kaiming initialisation torchvision uses for these backbones.
    """
    conv = getattr(parent, attr)
    assert isinstance(conv, nn.Conv2d)
    if conv.in_channels == in_channels:
        return
    new = nn.Conv2d(
        in_channels,
        conv.out_channels,
        kernel_size=conv.kernel_size,  # type: ignore[arg-type]
        stride=conv.stride,  # type: ignore[arg-type]
        padding=conv.padding,  # type: ignore[arg-type]
        dilation=conv.dilation,  # type: ignore[arg-type]
        groups=conv.groups,
        bias=conv.bias is not None,
    )
    with torch.no_grad():
        rgb = conv.weight  # (out, 3, k, k)
        keep = min(in_channels, rgb.shape[1])
        new.weight[:, :keep] = rgb[:, :keep]
        if in_channels > keep:
            new.weight[:, keep:] = rgb.mean(dim=1, keepdim=True)
        if conv.bias is not None and new.bias is not None:
            new.bias.copy_(conv.bias)
    if not pretrained:
        nn.init.kaiming_normal_(new.weight, mode="fan_out", nonlinearity="relu")
    setattr(parent, attr, new)


# --- DeepLab ------------------------------------------------------------------------------------


class DeepLab(_TvDeepLabV3):
    """torchvision's DeepLabV3 (backbone + ASPP head, no auxiliary head) returning a tensor."""

    def __init__(self, backbone: nn.Module, classifier: nn.Module) -> None:
        super().__init__(backbone, classifier, aux_classifier=None)

    def forward(self, x: Tensor) -> Tensor:
        """(B, C, H, W) -> logits (B, num_classes, H, W)."""
        size = x.shape[-2:]
        features = self.backbone(x)["out"]  # (B, F, H/os, W/os)
        out = self.classifier(features)  # (B, K, H/os, W/os)
        return F.interpolate(out, size=size, mode="bilinear", align_corners=False)


# Output stride 8 dilates layer3 and layer4 (torchvision's default, the paper's DeepLab); 16 dilates
# only layer4 and halves the ASPP rates (Chen et al. 2017), about 3x cheaper at 640x480.
_RESNET_DILATION = {8: [False, True, True], 16: [False, False, True]}
_ASPP_RATES = {8: (12, 24, 36), 16: (6, 12, 18)}


def _deeplab_resnet(
    resnet: Callable[..., torchvision.models.ResNet],
    *,
    num_classes: int,
    in_channels: int,
    output_stride: int,
    weights: str | os.PathLike[str] | None,
) -> nn.Module:
    if output_stride not in _RESNET_DILATION:
        raise ValueError(f"output_stride must be 8 or 16, got {output_stride}")
    net = resnet(weights=None, replace_stride_with_dilation=_RESNET_DILATION[output_stride])
    if weights is not None:
        load_backbone_weights(net, weights)
    _adapt_first_conv(net, "conv1", in_channels, pretrained=weights is not None)
    backbone = IntermediateLayerGetter(net, return_layers={"layer4": "out"})
    head = DeepLabHead(2048, num_classes, atrous_rates=_ASPP_RATES[output_stride])
    return DeepLab(backbone, head)


@register("deeplab_resnet101")
def deeplab_resnet101(
    *,
    num_classes: int = NUM_CLASSES,
    in_channels: int = 3,
    output_stride: int = 8,
    weights: str | os.PathLike[str] | None = None,
) -> nn.Module:
    """The paper's DeepLab: atrous ResNet-101 + ASPP, no CRF, output stride 8 or 16."""
    return _deeplab_resnet(
        torchvision.models.resnet101,
        num_classes=num_classes,
        in_channels=in_channels,
        output_stride=output_stride,
        weights=weights,
    )


@register("deeplab_resnet50")
def deeplab_resnet50(
    *,
    num_classes: int = NUM_CLASSES,
    in_channels: int = 3,
    output_stride: int = 8,
    weights: str | os.PathLike[str] | None = None,
) -> nn.Module:
    """DeepLab with an atrous ResNet-50 backbone + ASPP, output stride 8 or 16."""
    return _deeplab_resnet(
        torchvision.models.resnet50,
        num_classes=num_classes,
        in_channels=in_channels,
        output_stride=output_stride,
        weights=weights,
    )


# --- MobileNetV3 models -------------------------------------------------------------------------


def _mobilenet_v3_features(
    *, in_channels: int, weights: str | os.PathLike[str] | None
) -> tuple[nn.Sequential, list[int]]:
    """MobileNetV3-Large features with the last stage dilated (output stride 16), as torchvision's
    segmentation builders make them; returns the features and the indices of the strided blocks."""
    # torchvision's BatchNorm momentum of 0.01 suits ImageNet-length schedules; over the few hundred
    # steps of a from-scratch CPU run the running statistics then lag far behind the weights and
    # eval-mode outputs collapse to the class priors. 0.1 (PyTorch's default) tracks them.
    norm_layer = functools.partial(nn.BatchNorm2d, eps=0.001, momentum=0.1)
    net = torchvision.models.mobilenet_v3_large(weights=None, dilated=True, norm_layer=norm_layer)
    if weights is not None:
        load_backbone_weights(net, weights)
    features = net.features
    _adapt_first_conv(features[0], "0", in_channels, pretrained=weights is not None)
    # Strided blocks mark the stages C1..C4; C0 (the stem) and C5 (the last block) are added.
    stages = [0] + [i for i, b in enumerate(features) if getattr(b, "_is_cn", False)]
    return features, [*stages, len(features) - 1]


class LRASPPNet(_TvLRASPP):
    """torchvision's Lite R-ASPP returning a tensor."""

    def forward(self, x: Tensor) -> Tensor:
        """(B, C, H, W) -> logits (B, num_classes, H, W)."""
        size = x.shape[-2:]
        out = self.classifier(self.backbone(x))  # (B, K, H/8, W/8)
        return F.interpolate(out, size=size, mode="bilinear", align_corners=False)


@register("lraspp_mobilenet_v3")
def lraspp_mobilenet_v3(
    *,
    num_classes: int = NUM_CLASSES,
    in_channels: int = 3,
    weights: str | os.PathLike[str] | None = None,
) -> nn.Module:
    """Lite R-ASPP on MobileNetV3-Large (Howard et al. 2019): the fastest model on CPUs."""
    features, stages = _mobilenet_v3_features(in_channels=in_channels, weights=weights)
    low, high = stages[-4], stages[-1]  # output stride 8 and 16
    backbone = IntermediateLayerGetter(features, return_layers={str(low): "low", str(high): "high"})
    return LRASPPNet(backbone, features[low].out_channels, features[high].out_channels, num_classes)


@register("deeplab_mobilenet_v3")
def deeplab_mobilenet_v3(
    *,
    num_classes: int = NUM_CLASSES,
    in_channels: int = 3,
    weights: str | os.PathLike[str] | None = None,
) -> nn.Module:
    """DeepLabV3 (ASPP) on a dilated MobileNetV3-Large, output stride 16."""
    features, stages = _mobilenet_v3_features(in_channels=in_channels, weights=weights)
    out = stages[-1]
    backbone = IntermediateLayerGetter(features, return_layers={str(out): "out"})
    return DeepLab(backbone, DeepLabHead(features[out].out_channels, num_classes))


# --- SegNet -------------------------------------------------------------------------------------


def _conv_bn_relu(cin: int, cout: int) -> list[nn.Module]:
    return [nn.Conv2d(cin, cout, 3, padding=1), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]


class _MaxUnpool2x2(nn.MaxUnpool2d):
    """MaxUnpool2d(2, stride=2) back to a given size, calling the aten op directly.

    `F.max_unpool2d` checks `output_size` in Python, which (torch 2.14) makes torch.export add
    guards it cannot prove for symbolic sizes (no dynamic-size ONNX), and the stock module's tuple
    constants hit an internal assert in `torch.jit.script`. The size passed here is always the
    encoder's own pre-pooling size, and the aten op still checks the indices' shape.
    """

    def __init__(self) -> None:
        super().__init__(2, stride=2)

    def forward(
        self, input: Tensor, indices: Tensor, output_size: list[int] | None = None
    ) -> Tensor:
        """(B, C, h, w) + indices (B, C, h, w) -> (B, C, H, W), (H, W) = `output_size` (required)."""
        assert output_size is not None, "SegNet unpools to the encoder's pre-pooling size"
        return torch.ops.aten.max_unpool2d(input, indices, output_size)


class _DecoderStage(nn.Module):
    """Max-unpooling with the encoder's indices, then 3x3 conv + BN + ReLU layers."""

    def __init__(self, channels: list[int]) -> None:
        super().__init__()
        self.unpool = _MaxUnpool2x2()
        layers: list[nn.Module] = []
        for cin, cout in itertools.pairwise(channels):
            layers += _conv_bn_relu(cin, cout)
        self.convs = nn.Sequential(*layers)

    def forward(self, x: Tensor, indices: Tensor, size: list[int]) -> Tensor:
        """(B, C, h, w) -> (B, C', H, W) with (H, W) = `size`, the encoder's pre-pooling size."""
        x = self.unpool(x, indices, output_size=size)  # sparse: one non-zero per 2x2 window
        return self.convs(x)


class SegNet(nn.Module):
    """SegNet (Badrinarayanan et al. 2017): a VGG16-BN encoder whose five max-pooling layers keep
    their argmax indices, and a mirrored decoder that places features back at those positions
    (MaxUnpool2d) before its convolutions, then a 3x3 convolution to the class logits.

    The encoder's layers are torchvision's `vgg16_bn().features` split at the pooling layers, so a
    torchvision VGG16-BN weights file initialises it (see `segnet_vgg16`).
    """

    # (decoder stage channels), deepest stage first; the mirror of VGG16's 2-2-3-3-3 conv blocks.
    _DECODER = (
        [512, 512, 512, 512],
        [512, 512, 512, 256],
        [256, 256, 256, 128],
        [128, 128, 64],
        [64, 64],
    )

    def __init__(self, encoder: nn.ModuleList, num_classes: int) -> None:
        super().__init__()
        self.encoder = encoder
        self.pool = nn.MaxPool2d(2, stride=2, return_indices=True)
        self.decoder = nn.ModuleList([_DecoderStage(list(c)) for c in self._DECODER])
        self.classifier = nn.Conv2d(64, num_classes, 3, padding=1)
        for m in [*self.decoder.modules(), self.classifier]:
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
                if m.bias is not None:
                    nn.init.zeros_(m.bias)

    def forward(self, x: Tensor) -> Tensor:
        """(B, C, H, W) -> logits (B, num_classes, H, W)."""
        indices: list[Tensor] = []
        sizes: list[list[int]] = []
        for stage in self.encoder:
            x = stage(x)
            sizes.append([x.shape[-2], x.shape[-1]])  # odd sizes floor when pooled; unpool restores
            x, idx = self.pool(x)
            indices.append(idx)
        n = len(sizes)
        for i, stage in enumerate(self.decoder):
            x = stage(x, indices[n - 1 - i], sizes[n - 1 - i])
        return self.classifier(x)


def vgg16_bn_encoder() -> tuple[nn.ModuleList, nn.Sequential]:
    """Build torchvision's VGG16-BN `features` and split them at the max-pooling layers.

    Returns:
        The five conv stages (pooling removed) and the original `features` Sequential, which
        shares its layers with the stages (so loading a torchvision state dict into a module
        holding it as `.features` fills the stages).
    """
    # make_layers(cfgs["D"]) is exactly `vgg16_bn().features`, without building the 120M-parameter
    # classifier that SegNet drops.
    features = make_layers(cfgs["D"], batch_norm=True)
    for m in features.modules():  # torchvision's VGG initialisation (done in VGG.__init__)
        if isinstance(m, nn.Conv2d):
            nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            if m.bias is not None:
                nn.init.zeros_(m.bias)
    stages: list[list[nn.Module]] = [[]]
    for layer in features:
        if isinstance(layer, nn.MaxPool2d):
            stages.append([])
        else:
            stages[-1].append(layer)
    return nn.ModuleList(nn.Sequential(*s) for s in stages[:-1]), features


@register("segnet_vgg16")
def segnet_vgg16(
    *,
    num_classes: int = NUM_CLASSES,
    in_channels: int = 3,
    weights: str | os.PathLike[str] | None = None,
) -> nn.Module:
    """SegNet with a VGG16-BN encoder; `weights` may be torchvision's `vgg16_bn-6c64b313.pth`."""
    encoder, features = vgg16_bn_encoder()
    if weights is not None:
        holder = nn.Module()
        holder.features = features  # same layer objects as `encoder`: loading fills the encoder
        load_backbone_weights(holder, weights)
    _adapt_first_conv(encoder[0], "0", in_channels, pretrained=weights is not None)
    return SegNet(encoder, num_classes)
