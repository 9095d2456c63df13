"""`build_model(name, ...)` over every registered network (`models.networks`, `models.pretrained`).

This module imports all builder modules, so the registry is complete whichever module a caller
imported first; the builders themselves only import `models._registry`, so there is no cycle.
"""

from __future__ import annotations

from typing import Any

from torch import nn

import models.networks
import models.pretrained  # noqa: F401  (registers its builders)
from gtd.errors import ConfigError
from gtd.taxonomy import NUM_CLASSES
from models._registry import builder_options, get_builder, registered


def list_models() -> list[str]:
    """Return the names accepted by `build_model`, sorted."""
    return registered()


def model_options(name: str) -> dict[str, Any]:
    """Return the keyword options of a model and their defaults.

    Raises:
        ConfigError: if `name` is not a registered model.
    """
    return builder_options(name)


def build_model(
    name: str, *, num_classes: int = NUM_CLASSES, in_channels: int = 3, **kwargs: Any
) -> nn.Module:
    """Build a registered segmentation network with random weights (or a local backbone file).

    Options left at None are dropped, so a CLI default of None never overrides a model default.

    Args:
        name: one of `list_models()`.
        num_classes: output channels (6 grasp types).
        in_channels: input channels: 3 for RGB, 4 for RGB-D (depth as the 4th channel).
        **kwargs: model options, e.g. `output_stride=16` for the ResNet DeepLabs, or
            `weights=PATH` to initialise the backbone from a local torchvision weights file
            (a classification state dict such as `resnet101-63fe2227.pth`; never downloaded).

    Returns:
        A module mapping (B, in_channels, H, W) float32 to logits (B, num_classes, H, W).

    Raises:
        ConfigError: unknown model name or option, or a bad option value.
        WeightsError: the weights file is missing or does not fit the backbone.
    """
    builder = get_builder(name)
    if num_classes < 1:
        raise ConfigError(f"num_classes must be >= 1, got {num_classes}")
    if in_channels < 1:
        raise ConfigError(f"in_channels must be >= 1, got {in_channels}")
    options = {k: v for k, v in kwargs.items() if v is not None}
    known = model_options(name)
    unknown = sorted(set(options) - set(known) - {"num_classes", "in_channels"})
    if unknown:
        raise ConfigError(
            f"model {name!r} has no option {', '.join(map(repr, unknown))}; "
            f"its options are {', '.join(sorted(set(known) - {'num_classes', 'in_channels'}))}"
        )
    return builder(num_classes=num_classes, in_channels=in_channels, **options)


__all__ = ["build_model", "list_models", "model_options"]
