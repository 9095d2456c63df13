"""Accumulators for multi-label segmentation metrics, shared by `gtd-train` and `gtd-eval`.

`MultiLabelMeter` sums, over every batch of a split, the thresholded per-class confusion counts
(TP, FP, FN, TN) and the paper's probability confusion matrix (row = ground-truth type, column =
mean predicted probability of each type over that type's pixels), then derives per-class IoU,
precision, recall and F1. `ThresholdSweep` keeps per-class histograms of the probabilities of
positive and negative pixels so that the IoU-maximising threshold of each class can be chosen on a
validation split in one pass.

Both follow torchvision's reference `ConfusionMatrix`: `update` per batch on the device of the
inputs (float64/int64 counts), `reduce_from_all_processes` sums across DDP ranks, `compute`
returns numpy arrays. A pixel is predicted positive when `prob > threshold`, as torchmetrics does.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
import torch
import torch.distributed as dist

from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from models.thresholds import resolve_thresholds  # the one threshold parser (re-exported)

EmptyClass = Literal["nan", "zero", "one"]
_EMPTY_VALUES: dict[str, float] = {"nan": math.nan, "zero": 0.0, "one": 1.0}

__all__ = [
    "EmptyClass",
    "MultiLabelMeter",
    "ThresholdSweep",
    "resolve_thresholds",
    "safe_ratio",
]


def safe_ratio(
    num: np.ndarray | float, den: np.ndarray | float, *, empty_class: EmptyClass = "nan"
) -> np.ndarray:
    """Return num / den elementwise, with `empty_class`'s value where den == 0.

    Args:
        num: counts, any shape.
        den: counts, same shape.
        empty_class: "nan" (undefined: skipped by means), "zero" (torchmetrics' default) or
            "one" (segmentation_models_pytorch's choice).
    """
    if empty_class not in _EMPTY_VALUES:
        raise ValueError(f"empty_class must be one of {sorted(_EMPTY_VALUES)}; got {empty_class!r}")
    num = np.asarray(num, dtype=np.float64)
    den = np.asarray(den, dtype=np.float64)
    out = np.full(np.broadcast(num, den).shape, _EMPTY_VALUES[empty_class], dtype=np.float64)
    np.divide(num, den, out=out, where=den != 0)
    return out


def _nanmean(values: np.ndarray) -> float:
    """Mean over the finite entries; NaN when there are none (no RuntimeWarning)."""
    finite = values[~np.isnan(values)]
    return float(finite.mean()) if finite.size else math.nan


def _check_batch(
    probs: torch.Tensor,
    target: torch.Tensor,
    ignore: torch.Tensor | None,
    num_classes: int,
) -> None:
    """Raise ValueError with a precise message when a batch does not fit the metric's contract."""
    if probs.ndim != 4 or probs.shape[1] != num_classes:
        raise ValueError(
            f"probs must have shape (B, {num_classes}, H, W); got {tuple(probs.shape)}"
        )
    if tuple(target.shape) != tuple(probs.shape):
        raise ValueError(
            f"target shape {tuple(target.shape)} does not match probs shape {tuple(probs.shape)}"
        )
    if ignore is not None and tuple(ignore.shape) != (probs.shape[0], *probs.shape[2:]):
        raise ValueError(
            f"ignore must have shape (B, H, W) = {(probs.shape[0], *probs.shape[2:])}; "
            f"got {tuple(ignore.shape)}"
        )
    if not probs.is_floating_point():
        raise ValueError(
            f"probs must be a floating-point tensor of probabilities; got {probs.dtype}"
        )
    if probs.numel() == 0:
        return
    if torch.isnan(probs).any():
        raise ValueError(f"probs contain {int(torch.isnan(probs).sum())} NaN values")
    lo, hi = torch.aminmax(probs)
    if lo < 0 or hi > 1:
        raise ValueError(
            f"probs must be probabilities in [0, 1] (apply a sigmoid to logits); "
            f"got min {float(lo):.4g}, max {float(hi):.4g}"
        )
    if target.dtype != torch.bool and ((target != 0) & (target != 1)).any():
        raise ValueError("target must be a boolean or 0/1 mask; it has values other than 0 and 1")


def _all_reduce_(tensors: Sequence[torch.Tensor]) -> None:
    """Sum tensors in place across the default process group (NCCL needs them on the GPU)."""
    if not (dist.is_available() and dist.is_initialized()):
        return
    device = None
    if dist.get_backend() == "nccl":
        device = torch.device("cuda", torch.cuda.current_device())
    dist.barrier()
    for t in tensors:
        if device is not None and t.device != device:
            moved = t.to(device)
            dist.all_reduce(moved)
            t.copy_(moved.to(t.device))
        else:
            dist.all_reduce(t)


class MultiLabelMeter:
    """Per-class thresholded counts and the probability confusion matrix over a whole split.

    Ratios with a zero denominator take the `empty_class` value. For IoU and F1 that happens exactly
    when a class is absent from both the ground truth and the prediction; for precision when nothing
    is predicted; for recall when the ground truth has none of the class. The default, "nan", treats
    such a class as undefined and leaves it out of the means: counting it as 0 (torchmetrics) would
    punish a model for correctly predicting nothing, counting it as 1 (segmentation_models_pytorch)
    would reward it for a class the split does not test. Use "zero" to reproduce torchmetrics.

    Args:
        num_classes: channels of `probs`/`target`.
        thresholds: one threshold or one per class; a pixel is positive where `prob > threshold`.
        empty_class: "nan" (default), "zero" or "one"; see above.
        class_names: names for reports; defaults to the grasp types.
        device: where the counters live before the first update (they follow the inputs after).
    """

    def __init__(
        self,
        num_classes: int = NUM_CLASSES,
        *,
        thresholds: float | Sequence[float] | np.ndarray = 0.5,
        empty_class: EmptyClass = "nan",
        class_names: Sequence[str] | None = None,
        device: torch.device | str | None = None,
    ) -> None:
        if empty_class not in _EMPTY_VALUES:
            raise ValueError(
                f"empty_class must be one of {sorted(_EMPTY_VALUES)}; got {empty_class!r}"
            )
        self.num_classes = num_classes
        self.thresholds = resolve_thresholds(thresholds, num_classes=num_classes)
        self.empty_class: EmptyClass = empty_class
        if class_names is None:
            class_names = (
                GRASP_TYPES if num_classes == NUM_CLASSES else [str(i) for i in range(num_classes)]
            )
        if len(class_names) != num_classes:
            raise ValueError(f"{len(class_names)} class names for {num_classes} classes")
        self.class_names = tuple(class_names)
        self._device = torch.device(device) if device is not None else torch.device("cpu")
        self._updated = False
        self.reset()

    def reset(self) -> None:
        """Zero every counter (keeps thresholds and device)."""
        c, dev = self.num_classes, self._device
        self.tp = torch.zeros(c, dtype=torch.int64, device=dev)
        self.pred_pos = torch.zeros(c, dtype=torch.int64, device=dev)
        self.gt_pos = torch.zeros(c, dtype=torch.int64, device=dev)
        self.valid = torch.zeros((), dtype=torch.int64, device=dev)
        self.images = torch.zeros((), dtype=torch.int64, device=dev)
        # prob_sum[i, j]: sum of probs of type j over the pixels whose ground truth includes type i.
        self.prob_sum = torch.zeros((c, c), dtype=torch.float64, device=dev)
        # Same over pixels that carry no grasp type at all (the "background" of the paper's figure).
        self.prob_sum_none = torch.zeros(c, dtype=torch.float64, device=dev)
        self.none_pos = torch.zeros((), dtype=torch.int64, device=dev)
        self._updated = False

    _STATE = (
        "tp",
        "pred_pos",
        "gt_pos",
        "valid",
        "images",
        "prob_sum",
        "prob_sum_none",
        "none_pos",
    )

    def _state(self) -> list[torch.Tensor]:
        return [getattr(self, name) for name in self._STATE]

    def _to(self, device: torch.device) -> None:
        self._device = device
        for name in self._STATE:
            setattr(self, name, getattr(self, name).to(device))

    @torch.no_grad()
    def update(
        self,
        probs: torch.Tensor,
        target: torch.Tensor,
        ignore: torch.Tensor | None = None,
    ) -> None:
        """Add one batch.

        Args:
            probs: (B, C, H, W) float probabilities in [0, 1].
            target: (B, C, H, W) bool or 0/1 ground truth.
            ignore: (B, H, W) bool, True where a pixel is left out; None keeps every pixel.

        Raises:
            ValueError: shapes that do not match, NaN or out-of-range probabilities, non-binary target.
        """
        _check_batch(probs, target, ignore, self.num_classes)
        if probs.device != self._device:
            if self._updated:
                raise ValueError(
                    f"batch on {probs.device} but the meter accumulates on {self._device}"
                )
            self._to(probs.device)
        self._updated = True
        b, c = probs.shape[:2]
        probs = probs.reshape(b, c, -1)  # (B, C, N)
        gt = target.reshape(b, c, -1).to(device=probs.device, dtype=torch.bool)  # (B, C, N)
        if ignore is None:
            valid = torch.ones((b, 1, probs.shape[2]), dtype=torch.bool, device=probs.device)
        else:
            valid = ~ignore.reshape(b, 1, -1).to(device=probs.device, dtype=torch.bool)  # (B, 1, N)
        # Compare in the probabilities' own dtype, as torchmetrics does with a Python float.
        thr = torch.as_tensor(self.thresholds, dtype=probs.dtype, device=probs.device).view(1, c, 1)
        pred = (probs > thr) & valid
        gt = gt & valid
        self.tp += (pred & gt).sum(dim=(0, 2))
        self.pred_pos += pred.sum(dim=(0, 2))
        self.gt_pos += gt.sum(dim=(0, 2))
        self.valid += valid.sum()
        self.images += b
        p64 = probs.to(torch.float64)
        self.prob_sum += torch.einsum("bin,bjn->ij", gt.to(torch.float64), p64)
        none = valid & ~gt.any(dim=1, keepdim=True)  # (B, 1, N)
        self.prob_sum_none += (p64 * none).sum(dim=(0, 2))
        self.none_pos += none.sum()

    def reduce_from_all_processes(self) -> None:
        """Sum the counters across DDP ranks (all_reduce); a no-op without torch.distributed."""
        _all_reduce_(self._state())

    def compute(self) -> dict[str, Any]:
        """Derive the metrics from the counts.

        Returns:
            dict with numpy arrays of shape (C,): "iou", "precision", "recall", "f1", "tp", "fp",
            "fn", "tn", "support" (ground-truth pixels), "thresholds"; floats "mean_iou",
            "mean_precision", "mean_recall", "mean_f1" (means over the non-NaN classes),
            "pixel_accuracy"; "confusion" (C, 2, 2) int64 [[TN, FP], [FN, TP]] per class (the
            torchmetrics layout); "prob_confusion" (C, C) float64, row i = ground-truth type i,
            column j = mean predicted probability of type j over type i's pixels (NaN rows for types
            absent from the ground truth); "prob_confusion_none" (C,) the same over pixels with no
            grasp type; ints "num_pixels", "num_images"; "class_names"; "empty_class".

        Raises:
            ValueError: when no pixel has been evaluated (an empty split or everything ignored).
        """
        if int(self.valid) == 0:
            raise ValueError(
                "no pixels were evaluated: the split is empty or every pixel is ignored"
            )
        tp = self.tp.cpu().numpy()
        pred_pos = self.pred_pos.cpu().numpy()
        gt_pos = self.gt_pos.cpu().numpy()
        valid = int(self.valid)
        fp = pred_pos - tp
        fn = gt_pos - tp
        tn = valid - tp - fp - fn
        ec = self.empty_class
        iou = safe_ratio(tp, tp + fp + fn, empty_class=ec)
        precision = safe_ratio(tp, tp + fp, empty_class=ec)
        recall = safe_ratio(tp, tp + fn, empty_class=ec)
        f1 = safe_ratio(2 * tp, 2 * tp + fp + fn, empty_class=ec)
        confusion = np.stack([np.stack([tn, fp], -1), np.stack([fn, tp], -1)], -2)  # (C, 2, 2)
        prob_sum = self.prob_sum.cpu().numpy()
        prob_confusion = safe_ratio(prob_sum, gt_pos[:, None].astype(np.float64), empty_class="nan")
        prob_none = safe_ratio(
            self.prob_sum_none.cpu().numpy(), np.float64(int(self.none_pos)), empty_class="nan"
        )
        return {
            "class_names": list(self.class_names),
            "empty_class": ec,
            "thresholds": self.thresholds.copy(),
            "iou": iou,
            "precision": precision,
            "recall": recall,
            "f1": f1,
            "mean_iou": _nanmean(iou),
            "mean_precision": _nanmean(precision),
            "mean_recall": _nanmean(recall),
            "mean_f1": _nanmean(f1),
            "pixel_accuracy": float((tp + tn).sum() / (valid * self.num_classes)),
            "tp": tp,
            "fp": fp,
            "fn": fn,
            "tn": tn,
            "support": gt_pos,
            "confusion": confusion,
            "prob_confusion": prob_confusion,
            "prob_confusion_none": prob_none,
            "num_pixels": valid,
            "num_images": int(self.images),
        }


class ThresholdSweep:
    """Per-class histograms of positive and negative pixel probabilities, for choosing thresholds.

    The candidates are t_k = k / num_bins for k = 1 .. num_bins - 1, held in float32 like the
    probabilities, so the counts at t_k equal those `MultiLabelMeter(thresholds=t_k)` would give.

    Args:
        num_classes: channels of `probs`/`target`.
        num_bins: grid resolution; 100 gives thresholds 0.01 .. 0.99.
        device: where the histograms live before the first update.
    """

    def __init__(
        self,
        num_classes: int = NUM_CLASSES,
        *,
        num_bins: int = 100,
        device: torch.device | str | None = None,
    ) -> None:
        if num_bins < 2:
            raise ValueError(f"num_bins must be at least 2; got {num_bins}")
        self.num_classes = num_classes
        self.num_bins = num_bins
        # Reported thresholds are k / num_bins as float64; the float32 copy is what pixels are compared
        # with, and it is what `MultiLabelMeter` gets when it casts those float64 values to float32.
        self.thresholds = np.arange(1, num_bins, dtype=np.float64) / num_bins
        self.candidates = self.thresholds.astype(np.float32)
        self._device = torch.device(device) if device is not None else torch.device("cpu")
        self._updated = False
        self.reset()

    def reset(self) -> None:
        """Zero the histograms."""
        shape = (self.num_classes, self.num_bins)
        self.pos = torch.zeros(shape, dtype=torch.int64, device=self._device)
        self.neg = torch.zeros(shape, dtype=torch.int64, device=self._device)
        self._updated = False

    @torch.no_grad()
    def update(
        self,
        probs: torch.Tensor,
        target: torch.Tensor,
        ignore: torch.Tensor | None = None,
    ) -> None:
        """Add one batch; same arguments and checks as `MultiLabelMeter.update`."""
        _check_batch(probs, target, ignore, self.num_classes)
        if probs.device != self._device:
            if self._updated:
                raise ValueError(
                    f"batch on {probs.device} but the sweep accumulates on {self._device}"
                )
            self._device = probs.device
            self.pos, self.neg = self.pos.to(probs.device), self.neg.to(probs.device)
        self._updated = True
        b, c = probs.shape[:2]
        grid = torch.as_tensor(self.candidates, device=probs.device)
        # level = number of candidates strictly below p, so p > t_k  <=>  level >= k.
        p32 = probs.to(torch.float32).reshape(b, c, -1)  # (B, C, N)
        level = torch.searchsorted(grid, p32.contiguous(), right=False)  # (B, C, N) in 0..K-1
        index = level + torch.arange(c, device=probs.device).view(1, c, 1) * self.num_bins
        gt = target.reshape(b, c, -1).to(device=probs.device, dtype=torch.bool)
        if ignore is None:
            valid = torch.ones_like(gt)
        else:
            valid = (~ignore.reshape(b, 1, -1).to(device=probs.device, dtype=torch.bool)).expand_as(
                gt
            )
        size = c * self.num_bins
        self.pos += torch.bincount(index[gt & valid], minlength=size).view(c, self.num_bins)
        self.neg += torch.bincount(index[~gt & valid], minlength=size).view(c, self.num_bins)

    def reduce_from_all_processes(self) -> None:
        """Sum the histograms across DDP ranks; a no-op without torch.distributed."""
        _all_reduce_([self.pos, self.neg])

    def iou_curves(self, *, empty_class: EmptyClass = "nan") -> np.ndarray:
        """IoU of each class at each candidate threshold.

        Returns:
            (C, num_bins - 1) float64; column k - 1 is the IoU at threshold `candidates[k - 1]`.
        """
        pos = self.pos.cpu().numpy()
        neg = self.neg.cpu().numpy()
        # Counts at levels >= k, for k = 1 .. K-1: reversed cumulative sums.
        tp = np.cumsum(pos[:, ::-1], axis=1)[:, ::-1][:, 1:]
        fp = np.cumsum(neg[:, ::-1], axis=1)[:, ::-1][:, 1:]
        fn = pos.sum(axis=1, keepdims=True) - tp
        return safe_ratio(tp, tp + fp + fn, empty_class=empty_class)

    def best_thresholds(self, *, default: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
        """The IoU-maximising threshold of each class.

        Ties go to the candidate nearest `default`. A class with no positive pixel in the data has
        no meaningful optimum and keeps `default` (its IoU is reported as NaN).

        Returns:
            (thresholds (C,) float64, best IoU (C,) float64).

        Raises:
            ValueError: when no pixel has been seen.
        """
        if int(self.pos.sum() + self.neg.sum()) == 0:
            raise ValueError("no pixels were seen: the validation split is empty or fully ignored")
        curves = self.iou_curves(empty_class="nan")
        has_pos = self.pos.sum(dim=1).cpu().numpy() > 0
        cands = self.thresholds
        thresholds = np.full(self.num_classes, default, dtype=np.float64)
        best = np.full(self.num_classes, math.nan)
        for c in range(self.num_classes):
            if not has_pos[c]:
                continue
            curve = np.nan_to_num(curves[c], nan=-1.0)
            top = curve.max()
            ties = np.flatnonzero(curve == top)
            pick = ties[np.argmin(np.abs(cands[ties] - default))]
            thresholds[c] = float(cands[pick])
            best[c] = float(curves[c, pick])
        return thresholds, best
