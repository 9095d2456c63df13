"""The model registry, below every builder (as timm's `_registry.py`): names -> builder functions.

Builder modules (`models.networks`, `models.pretrained`) import `register` from here and
decorate their builders; nothing here imports them. `models.factory` imports every builder
module once and offers `build_model` and `list_models` over the complete registry.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

from torch import nn

from gtd.errors import ConfigError

ModelBuilder = Callable[..., nn.Module]
_REGISTRY: dict[str, ModelBuilder] = {}


def register(name: str) -> Callable[[ModelBuilder], ModelBuilder]:
    """Register a model builder under `name` (a decorator)."""

    def decorate(builder: ModelBuilder) -> ModelBuilder:
        if name in _REGISTRY:
            raise ValueError(f"model {name!r} is registered twice")
        _REGISTRY[name] = builder
        return builder

    return decorate


def registered() -> list[str]:
    """The names registered so far, sorted (`models.factory.list_models` is the complete list)."""
    return sorted(_REGISTRY)


def get_builder(name: str) -> ModelBuilder:
    """The builder registered under `name`.

    Raises:
        ConfigError: no model of that name.
    """
    try:
        return _REGISTRY[name]
    except KeyError:
        raise ConfigError(
            f"unknown model {name!r}; expected one of {', '.join(registered())}"
        ) from None


def builder_options(name: str) -> dict[str, Any]:
    """The keyword options of model `name`'s builder and their defaults.

    Raises:
        ConfigError: no model of that name.
    """
    return {
        p.name: p.default
        for p in inspect.signature(get_builder(name)).parameters.values()
        if p.kind is inspect.Parameter.KEYWORD_ONLY
    }


__all__ = ["ModelBuilder", "builder_options", "get_builder", "register", "registered"]
