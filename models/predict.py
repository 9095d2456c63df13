"""Input normalisation and single-image inference: `image` (H, W, 3) uint8 RGB (+ `depth`) to
`probs` (6, H, W) float32.

The network input is `(x - mean) / std` per channel, where x is RGB scaled to [0, 1] and, for
RGB-D models, depth in metres as the 4th channel (`gtd.transforms.ToTensor`, the same code that
feeds training). The mean and std travel in the checkpoint ("normalization") and in the exported
model card, so every consumer normalises the same way.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import torch
from torch import nn

from gtd.transforms import ToTensor, default_normalization
from models.predictor import check_normalization

__all__ = ["check_normalization", "default_normalization", "predict_probs", "to_input"]


def to_input(
    image: np.ndarray,
    *,
    normalization: Mapping[str, Sequence[float]],
    depth: np.ndarray | None = None,
) -> torch.Tensor:
    """Normalise one image (and depth) into a network input.

    Args:
        image: (H, W, 3) uint8 RGB.
        normalization: {"mean": [C floats], "std": [C floats]}; C = 4 needs `depth`.
        depth: optional (H, W) float32 metres (0 where unknown, as stored), for RGB-D models.

    Returns:
        (1, C, H, W) float32 tensor on the CPU.

    Raises:
        ValueError: bad shapes or dtypes, or depth given/missing for the normalization's C.
    """
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise ValueError(f"image must be (H, W, 3) uint8 RGB, got {image.shape} {image.dtype}")
    channels = len(normalization["mean"])
    if channels not in (3, 4):
        raise ValueError(f"normalization has {channels} channels; expected 3 (RGB) or 4 (RGB-D)")
    norm = check_normalization(normalization, in_channels=channels)
    if channels == 4:
        if depth is None:
            raise ValueError("this model takes RGB-D input: pass depth (H, W) float32 metres")
        if depth.shape != image.shape[:2]:
            raise ValueError(f"depth shape {depth.shape} does not match image {image.shape[:2]}")
    elif depth is not None:
        raise ValueError("this model takes RGB input only; depth was given")
    # The training pipeline's own ToTensor, so inference normalises exactly as training did.
    to_tensor = ToTensor(mean=norm["mean"], std=norm["std"], use_depth=channels == 4)
    x = to_tensor({"image": image, "depth": depth})["image"]  # (C, H, W) float32
    return x[None]  # (1, C, H, W)


def predict_probs(
    model: nn.Module,
    image: np.ndarray,
    *,
    normalization: Mapping[str, Sequence[float]],
    depth: np.ndarray | None = None,
) -> np.ndarray:
    """Run a segmentation model on one image and return per-class probabilities.

    The model runs in eval mode on its own device; its train/eval mode is restored afterwards.

    Args:
        model: a `build_model` network (logits out).
        image: (H, W, 3) uint8 RGB.
        normalization: the checkpoint's {"mean": [...], "std": [...]}.
        depth: (H, W) float32 metres for RGB-D models, else None.

    Returns:
        probs: (num_classes, H, W) float32 in [0, 1], sigmoid of the logits.
    """
    x = to_input(image, normalization=normalization, depth=depth)
    param = next(model.parameters(), None)
    device = param.device if param is not None else torch.device("cpu")
    was_training = model.training
    model.eval()
    try:
        with torch.inference_mode():
            logits = model(x.to(device))  # (1, K, H, W)
    finally:
        model.train(was_training)
    return torch.sigmoid(logits[0]).float().cpu().numpy()
