"""Joint image/mask transforms for training and evaluation.

A sample is a dict with `image` (H, W, 3) uint8, optional `depth` (H, W) float32 metres,
`masks` (6, H, W) bool and `ignore` (H, W) bool. Geometric transforms move all of them
together (masks and depth by nearest neighbour); photometric ones touch the image only.
Randomness comes from torch's generator, which DataLoader seeds per worker.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import cv2
import numpy as np
import torch
from torchvision.transforms.v2 import ColorJitter as _ColorJitter

from gtd.errors import ConfigError

# re-exported: the input normalisation lives beside its check, in a module without torch
from gtd.normalization import (  # noqa: F401
    DEPTH_MEAN,
    DEPTH_STD,
    IMAGENET_MEAN,
    IMAGENET_STD,
    check_normalization,
    default_normalization,
)

Sample = dict[str, Any]


def letterbox_size(frame: tuple[int, int], box: tuple[int, int]) -> tuple[int, int]:
    """The (h, w) a (H, W) frame is resized to so that it fits inside `box` (h, w) with its
    aspect ratio kept (the rest of the box is padded, bottom and right).

    The same expression is written out in the exported model card's snippet.
    """
    (fh, fw), (bh, bw) = frame, box
    scale = min(bh / fh, bw / fw)
    return max(1, min(bh, round(fh * scale))), max(1, min(bw, round(fw * scale)))


def _resize_sample(sample: Sample, size: tuple[int, int]) -> Sample:
    h, w = size
    out = dict(sample)
    out["image"] = cv2.resize(sample["image"], (w, h), interpolation=cv2.INTER_LINEAR)
    if sample.get("depth") is not None:
        out["depth"] = cv2.resize(sample["depth"], (w, h), interpolation=cv2.INTER_NEAREST)
    if sample.get("masks") is not None:
        packed = np.packbits(sample["masks"], axis=0)[0]  # (H, W) uint8, one resize for all 6 maps
        packed = cv2.resize(packed, (w, h), interpolation=cv2.INTER_NEAREST)
        out["masks"] = np.unpackbits(packed[None], axis=0)[: sample["masks"].shape[0]].astype(bool)
    if sample.get("ignore") is not None:
        out["ignore"] = (
            cv2.resize(sample["ignore"].astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST)
            > 0
        )
    return out


class Compose:
    """Apply transforms in order."""

    def __init__(self, transforms: Sequence[Callable[[Sample], Any]]) -> None:
        self.transforms = list(transforms)

    def __call__(self, sample: Sample) -> Any:
        for t in self.transforms:
            sample = t(sample)
        return sample


class Resize:
    """Resize to `size` = (height, width)."""

    def __init__(self, size: tuple[int, int]) -> None:
        self.size = size

    def __call__(self, sample: Sample) -> Sample:
        return _resize_sample(sample, self.size)


class RandomScaleCrop:
    """Scale by a random factor of the output size, pad (ignored) if needed, crop `size` = (h, w).

    With `base` = (h, w), the factor is relative to the image scaled to fit `base` instead, and
    `size` may be smaller: crops of frames at the network's inference size (cheaper steps, same
    object scale). The factor 1 covers the base (crops the longer side); with `fit` it fits the
    frame inside it (pads the shorter side, ignored), as letterbox inference sees frames.
    """

    def __init__(
        self,
        size: tuple[int, int],
        *,
        scale: tuple[float, float] = (0.5, 2.0),
        base: tuple[int, int] | None = None,
        fit: bool = False,
    ) -> None:
        self.size = size
        self.scale = scale
        self.base = base or size
        self.fit = fit

    def __call__(self, sample: Sample) -> Sample:
        h, w = self.size
        s = self.scale[0] + float(torch.rand(())) * (self.scale[1] - self.scale[0])
        ih, iw = sample["image"].shape[:2]
        # scale relative to the image that would exactly cover the base (default: output) size,
        # or with `fit` fit inside it (the letterbox inference does: padded, not cropped, at 1)
        bh, bw = self.base
        factor = s * (min if self.fit else max)(bh / ih, bw / iw)
        sh, sw = max(1, round(ih * factor)), max(1, round(iw * factor))
        out = _resize_sample(sample, (sh, sw))
        ph, pw = max(h - sh, 0), max(w - sw, 0)
        if ph or pw:
            out = _pad(out, ph, pw)
        top = int(torch.randint(0, out["image"].shape[0] - h + 1, ()))
        left = int(torch.randint(0, out["image"].shape[1] - w + 1, ()))
        rows, cols = slice(top, top + h), slice(left, left + w)
        out["image"] = out["image"][rows, cols]
        for key in ("depth", "ignore"):
            if out.get(key) is not None:
                out[key] = out[key][rows, cols]
        if out.get("masks") is not None:
            out["masks"] = out["masks"][:, rows, cols]
        return out


def _pad(sample: Sample, ph: int, pw: int) -> Sample:
    out = dict(sample)
    out["image"] = np.pad(sample["image"], ((0, ph), (0, pw), (0, 0)))
    if sample.get("depth") is not None:
        out["depth"] = np.pad(sample["depth"], ((0, ph), (0, pw)))
    if sample.get("masks") is not None:
        out["masks"] = np.pad(sample["masks"], ((0, 0), (0, ph), (0, pw)))
    ignore = sample.get("ignore")
    if ignore is None:
        ignore = np.zeros(sample["image"].shape[:2], bool)
    out["ignore"] = np.pad(ignore, ((0, ph), (0, pw)), constant_values=True)
    return out


class RandomHorizontalFlip:
    """Mirror left-right with probability `p` (grasp types do not change under a mirror)."""

    def __init__(self, p: float = 0.5) -> None:
        self.p = p

    def __call__(self, sample: Sample) -> Sample:
        if float(torch.rand(())) >= self.p:
            return sample
        out = dict(sample)
        out["image"] = sample["image"][:, ::-1]
        for key in ("depth", "ignore"):
            if sample.get(key) is not None:
                out[key] = sample[key][:, ::-1]
        if sample.get("masks") is not None:
            out["masks"] = sample["masks"][:, :, ::-1]
        return out


class ColorJitter:
    """Random brightness, contrast, saturation and hue of the image only (torchvision's)."""

    def __init__(
        self,
        brightness: float = 0.3,
        contrast: float = 0.3,
        saturation: float = 0.3,
        hue: float = 0.05,
    ) -> None:
        self.jitter = _ColorJitter(
            brightness=brightness, contrast=contrast, saturation=saturation, hue=hue
        )

    def __call__(self, sample: Sample) -> Sample:
        image = torch.from_numpy(np.ascontiguousarray(sample["image"])).permute(2, 0, 1)
        out = dict(sample)
        out["image"] = self.jitter(image).permute(1, 2, 0).numpy()
        return out


class ToTensor:
    """Turn a sample into tensors: `image` float (C, H, W) normalised (C = 4 with depth),
    `masks` float (6, H, W), `ignore` bool (H, W)."""

    def __init__(
        self, *, mean: Sequence[float], std: Sequence[float], use_depth: bool = False
    ) -> None:
        self.mean = torch.tensor(mean, dtype=torch.float32)[:, None, None]
        self.std = torch.tensor(std, dtype=torch.float32)[:, None, None]
        self.use_depth = use_depth
        if len(mean) != (4 if use_depth else 3):
            raise ValueError(
                f"normalisation has {len(mean)} channels, input has {4 if use_depth else 3}"
            )

    def __call__(self, sample: Sample) -> dict[str, Any]:
        image = (
            torch.from_numpy(np.ascontiguousarray(sample["image"])).permute(2, 0, 1).float() / 255.0
        )
        if self.use_depth:
            depth = sample.get("depth")
            if depth is None:
                raise ConfigError(f"sample {sample.get('id')!r} has no depth but use_depth is set")
            image = torch.cat(
                [image, torch.from_numpy(np.ascontiguousarray(depth, np.float32))[None]]
            )
        out: dict[str, Any] = {"image": (image - self.mean) / self.std, "id": sample.get("id", "")}
        h, w = image.shape[1:]
        masks = sample.get("masks")
        out["masks"] = (
            torch.from_numpy(np.ascontiguousarray(masks)).float()
            if masks is not None
            else torch.zeros(6, h, w)
        )
        ignore = sample.get("ignore")
        out["ignore"] = (
            torch.from_numpy(np.ascontiguousarray(ignore))
            if ignore is not None
            else torch.zeros(h, w, dtype=torch.bool)
        )
        return out


def train_transforms(
    size: tuple[int, int],
    *,
    scale: tuple[float, float] = (0.5, 2.0),
    flip: float = 0.5,
    jitter: float = 0.3,
    normalization: dict[str, list[float]] | None = None,
    use_depth: bool = False,
    crop: tuple[int, int] | None = None,
    letterbox: bool = False,
) -> Compose:
    """Training pipeline: random scale and crop to `size` (h, w), flip, colour jitter, tensors.

    With `crop` (h, w), images are scaled relative to `size` and cropped to `crop`. With
    `letterbox`, scale 1 fits the frame inside `size` (see `RandomScaleCrop`).
    """
    norm = normalization or default_normalization(4 if use_depth else 3)
    steps: list[Callable[[Sample], Any]] = [
        RandomScaleCrop(crop or size, scale=scale, base=size, fit=letterbox),
        RandomHorizontalFlip(flip),
    ]
    if jitter > 0:
        steps.append(ColorJitter(jitter, jitter, jitter, min(jitter / 6, 0.5)))
    steps.append(ToTensor(mean=norm["mean"], std=norm["std"], use_depth=use_depth))
    return Compose(steps)


def eval_transforms(
    size: tuple[int, int] | None,
    *,
    normalization: dict[str, list[float]] | None = None,
    use_depth: bool = False,
) -> Compose:
    """Evaluation pipeline: resize to `size` (h, w) if given, then tensors."""
    norm = normalization or default_normalization(4 if use_depth else 3)
    steps: list[Callable[[Sample], Any]] = [Resize(size)] if size is not None else []
    steps.append(ToTensor(mean=norm["mean"], std=norm["std"], use_depth=use_depth))
    return Compose(steps)
