"""Networks (DeepLab, SegNet, a small fast model) behind one `build_model`, checkpoints as plain
dicts, export to ONNX / TorchScript with a model card, and `load_predictor`, the one way every
consumer runs a trained model. Imports `gtd` only.

Names load on first use (PEP 562), so `models.load_predictor` of an ONNX export, or the threshold
parser, do not import torch.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

_EXPORTS = {
    "FORMAT_VERSION": "models.checkpoint",
    "CheckpointError": "models.checkpoint",
    "load_checkpoint": "models.checkpoint",
    "model_from_checkpoint": "models.checkpoint",
    "read_checkpoint": "models.checkpoint",
    "save_checkpoint": "models.checkpoint",
    "WeightsError": "models.networks",
    "build_model": "models.factory",
    "count_parameters": "models.networks",
    "list_models": "models.factory",
    "load_backbone_weights": "models.networks",
    "model_options": "models.factory",
    "default_normalization": "gtd.normalization",
    "bundled_mobilenet_v2_weights": "models.pretrained",
    "Predictor": "models.predictor",
    "PredictorError": "models.predictor",
    "Size": "models.predictor",
    "input_size_of": "models.predictor",
    "load_predictor": "models.predictor",
    "predictor_from_model": "models.predictor",
    "resolve_thresholds": "models.thresholds",
}

__all__ = [
    "FORMAT_VERSION",
    "CheckpointError",
    "Predictor",
    "PredictorError",
    "Size",
    "WeightsError",
    "build_model",
    "bundled_mobilenet_v2_weights",
    "count_parameters",
    "default_normalization",
    "input_size_of",
    "list_models",
    "load_backbone_weights",
    "load_checkpoint",
    "load_predictor",
    "model_from_checkpoint",
    "model_options",
    "predictor_from_model",
    "read_checkpoint",
    "resolve_thresholds",
    "save_checkpoint",
]

if TYPE_CHECKING:
    from gtd.normalization import default_normalization
    from models.checkpoint import (
        FORMAT_VERSION,
        CheckpointError,
        load_checkpoint,
        model_from_checkpoint,
        read_checkpoint,
        save_checkpoint,
    )
    from models.factory import build_model, list_models, model_options
    from models.networks import WeightsError, count_parameters, load_backbone_weights
    from models.predictor import (
        Predictor,
        PredictorError,
        Size,
        input_size_of,
        load_predictor,
        predictor_from_model,
    )
    from models.pretrained import bundled_mobilenet_v2_weights
    from models.thresholds import resolve_thresholds


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'models' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
