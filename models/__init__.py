"""Networks (DeepLab, SegNet, a small fast model) behind one `build_model`, checkpoints as plain
dicts, and export to ONNX / TorchScript with a model card. Imports `gtd` only."""

from models.checkpoint import (
    FORMAT_VERSION,
    CheckpointError,
    load_checkpoint,
    model_from_checkpoint,
    read_checkpoint,
    save_checkpoint,
)
from models.networks import (
    WeightsError,
    build_model,
    count_parameters,
    list_models,
    load_backbone_weights,
    model_options,
)
from models.predict import default_normalization, predict_probs, to_input
from models.pretrained import bundled_mobilenet_v2_weights  # also registers lraspp_mobilenet_v2

__all__ = [
    "FORMAT_VERSION",
    "CheckpointError",
    "WeightsError",
    "build_model",
    "bundled_mobilenet_v2_weights",
    "count_parameters",
    "default_normalization",
    "list_models",
    "load_backbone_weights",
    "load_checkpoint",
    "model_from_checkpoint",
    "model_options",
    "predict_probs",
    "read_checkpoint",
    "save_checkpoint",
    "to_input",
]
