"""The visual analysis Ω = {O, s*, p} of Deng et al. (2019), section 8 of docs/design.md.

Given the six grasp-type probability maps and a region of interest O (the salient region's
bounding box), the grasp type is s* = argmax_s mean(probs[s] inside O) (the paper's Eq. 1), and
the grasp point p comes from clustering the ROI pixels where probs[s*] is high with a
probability-weighted Mean Shift: the cluster with the highest total probability gives p.
Also the overlay picture of the paper's Figure 5, drawn with OpenCV.

Mean Shift: scikit-learn's `MeanShift` has no sample weights, so it is run on the pixels
repeated in proportion to their quantised probability (``method="sklearn"``, exact for the
quantised weights); ``method="weighted"`` is our own flat-kernel weighted Mean Shift with the
same seeding, merging and labelling as scikit-learn. `bench/bench_analyze.py` times both.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import cv2
import numpy as np

from gtd.roi import Roi, clip_roi, positive
from gtd.taxonomy import COLOURS, GRASP_TYPES, NUM_CLASSES
from models.thresholds import resolve_thresholds
from sim_check.vision.saliency import (
    PRESETS,
    Mode,
    SaliencyConfig,
    SalientRegion,
    as_rgb,
    saliency_map,
    salient_regions,
)

if TYPE_CHECKING:  # scipy.spatial costs 0.5 s to import: loaded by the functions that use it
    from scipy.spatial import cKDTree

    from models.predictor import Predictor, Size

MeanShiftMethod = Literal["sklearn", "weighted"]


# ---------------------------------------------------------------------------------------------
# checks


def check_probs(probs: np.ndarray) -> np.ndarray:
    """Check grasp-type probability maps.

    Args:
        probs: (6, H, W) floats in [0, 1].

    Returns:
        the maps as float32 (a view or the input when already float32; never modified).

    Raises:
        ValueError: wrong shape, non-finite values or values outside [0, 1].
    """
    probs = np.asarray(probs)
    if (
        probs.ndim != 3
        or probs.shape[0] != NUM_CLASSES
        or probs.shape[1] == 0
        or probs.shape[2] == 0
    ):
        raise ValueError(f"probs must be ({NUM_CLASSES}, H, W), got shape {probs.shape}")
    if not np.issubdtype(probs.dtype, np.floating):
        raise ValueError(f"probs must be floating point, got {probs.dtype}")
    probs = probs.astype(np.float32, copy=False)
    if not np.isfinite(probs).all():
        raise ValueError("probs contain NaN or infinite values")
    if probs.min() < 0.0 or probs.max() > 1.0:
        raise ValueError(f"probs must lie in [0, 1], got [{probs.min():.3g}, {probs.max():.3g}]")
    return probs


# ---------------------------------------------------------------------------------------------
# Eq. 1


def grasp_type_scores(probs: np.ndarray, roi: Sequence[int]) -> np.ndarray:
    """Mean probability of every grasp type inside the ROI.

    Args:
        probs: (6, H, W) probability maps.
        roi: (x, y, w, h).

    Returns:
        (6,) float64 scores, taxonomy order.
    """
    probs = check_probs(probs)
    x, y, w, h = clip_roi(roi, probs.shape[1:])
    return probs[:, y : y + h, x : x + w].astype(np.float64).mean(axis=(1, 2))


def best_grasp_type(probs: np.ndarray, roi: Sequence[int]) -> int:
    """s* = argmax_s mean(probs[s] inside O), the paper's Eq. 1 (ties: the lower index)."""
    return int(np.argmax(grasp_type_scores(probs, roi)))


# ---------------------------------------------------------------------------------------------
# Mean Shift


BANDWIDTH_QUANTILE = 0.5
"""The quantile of `estimate_bandwidth` that sets Ω's Mean Shift radius (scikit-learn's default
is 0.3). With 0.3 a can's or a banana's region splits into modes of nearly equal weight, and p
jumps between them when the map changes a little: the sim model's p' was within 2 cm of the
oracle's in 81.7 % and 91.7 % of the frames of development seeds 1 and 2, 100 % and 100 % with
0.5 (`gtd-sim-check --vision-only`; README, "Ω's grasp point")."""


def estimate_bandwidth(points: np.ndarray, *, quantile: float = 0.3, n_samples: int = 500) -> float:
    """scikit-learn's `estimate_bandwidth`: the mean, over a seeded sample of up to `n_samples`
    points, of the distance to their k-th nearest point of the sample, k = quantile * size; with
    one distance matrix instead of its joblib-parallel NearestNeighbors (40 ms per call here).

    Args:
        points: (N, 2) coordinates.

    Returns:
        the bandwidth (0 for a single point).
    """
    points = np.asarray(points, np.float64)
    if len(points) < 2:
        return 0.0
    rng = np.random.default_rng(0)
    sample = points[rng.permutation(len(points))[:n_samples]] if len(points) > n_samples else points
    k = max(1, int(len(sample) * quantile))
    # all pairwise distances of the sample (<= 500 x 500); the k-th smallest, self included
    from scipy.spatial.distance import cdist

    dist = cdist(sample, sample)
    return float(np.partition(dist, k - 1, axis=1)[:, k - 1].mean())


def _bin_seeds(points: np.ndarray, bandwidth: float) -> np.ndarray:
    # scikit-learn's get_bin_seeds (min_bin_freq=1), vectorised
    return np.unique(np.round(points / bandwidth), axis=0) * bandwidth


def _shift(
    seeds: np.ndarray, points: np.ndarray, weights: np.ndarray, bandwidth: float, tree: cKDTree
) -> tuple[np.ndarray, np.ndarray]:
    """One Mean Shift step: each seed to the weighted mean of the points within `bandwidth`.

    Returns (new seeds (S, 2), total weight within reach (S,)); seeds with none stay put.
    """
    from scipy.spatial import cKDTree
    from scipy.spatial.distance import cdist

    if len(seeds) * len(points) <= 50_000:
        # few seeds (the usual case once most have converged): one dense (S, N) block
        w = (cdist(seeds, points, "sqeuclidean") <= bandwidth * bandwidth) * weights
        total = w.sum(axis=1)
        sums = w @ points  # (S, 2)
    else:
        # many seeds, small kernels: only the (seed, point) pairs within reach
        pairs = cKDTree(seeds).sparse_distance_matrix(tree, bandwidth, output_type="ndarray")
        owner, flat = pairs["i"], pairs["j"]
        w_pairs = weights[flat]
        total = np.bincount(owner, weights=w_pairs, minlength=len(seeds))
        sums = np.stack(
            [
                np.bincount(owner, weights=w_pairs * points[flat, d], minlength=len(seeds))
                for d in (0, 1)
            ],
            axis=1,
        )
    new = seeds.copy()
    ok = total > 0
    new[ok] = sums[ok] / total[ok, None]
    return new, total


def _checked_points(points: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) points and (N,) weights as float64, validated for Mean Shift.

    Raises:
        ValueError: no points, shapes that do not match, negative or all-zero weights.
    """
    points = np.asarray(points, np.float64)
    weights = np.asarray(weights, np.float64)
    if points.ndim != 2 or len(points) == 0 or weights.shape != (len(points),):
        raise ValueError("need (N, 2) points with N >= 1 and (N,) weights")
    if (weights < 0).any() or not weights.sum() > 0:
        raise ValueError("weights must be non-negative and not all zero")
    return points, weights


def weighted_mean_shift(
    points: np.ndarray, weights: np.ndarray, *, bandwidth: float, max_iter: int = 300
) -> tuple[np.ndarray, np.ndarray]:
    """Flat-kernel Mean Shift where every point counts with its weight.

    Seeds on a grid of `bandwidth` spacing, shifts each to the weighted mean of the points within
    `bandwidth` until it moves less than 1e-3 * bandwidth, keeps the modes by decreasing weight
    within reach, dropping those within `bandwidth` of a kept one, and labels each point with its
    nearest mode (as scikit-learn's MeanShift with bin_seeding=True, cluster_all=True).

    Args:
        points: (N, 2) float coordinates.
        weights: (N,) non-negative weights, not all zero.
        bandwidth: kernel radius (> 0).

    Returns:
        (centres (K, 2) float64, most weight first; labels (N,) int in [0, K)).

    Raises:
        ValueError: no points, bad weights or bandwidth.
    """
    points, weights = _checked_points(points, weights)
    if not bandwidth > 0:
        raise ValueError(f"bandwidth must be > 0, got {bandwidth}")
    from scipy.spatial import cKDTree

    current = _bin_seeds(points, bandwidth)
    active = np.ones(len(current), bool)
    mass = np.zeros(len(current))
    tree = cKDTree(points)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        new, total = _shift(current[idx], points, weights, bandwidth, tree)
        moved = np.linalg.norm(new - current[idx], axis=1)
        current[idx] = new
        mass[idx] = total
        done = (moved <= 1e-3 * bandwidth) | (total <= 0)
        active[idx[done]] = False
    keep = mass > 0
    centres, mass = current[keep], mass[keep]
    order = np.lexsort(
        (-centres[:, 1], -centres[:, 0], -mass)
    )  # as sklearn: (mass, x, y) descending
    centres = centres[order]
    unique = np.ones(len(centres), bool)
    for i in range(len(centres)):
        if unique[i]:
            near = np.linalg.norm(centres - centres[i], axis=1) <= bandwidth
            near[: i + 1] = False
            unique[near] = False
    centres = centres[unique]
    labels = cKDTree(centres).query(points)[1].astype(int)
    return centres, labels


def sklearn_mean_shift(
    points: np.ndarray, weights: np.ndarray, *, bandwidth: float, levels: int = 8
) -> tuple[np.ndarray, np.ndarray]:
    """scikit-learn's MeanShift with weights as repetitions: each point is repeated
    round(levels * weight / max weight) times (points rounding to 0 are left out of the fit but
    still labelled). Same returns and errors as `weighted_mean_shift`."""
    from scipy.spatial import cKDTree
    from sklearn.cluster import MeanShift  # imported on use: it is slow to import

    points, weights = _checked_points(points, weights)
    reps = np.rint(levels * weights / weights.max()).astype(int)
    fit_points = np.repeat(points, reps, axis=0)
    ms = MeanShift(bandwidth=bandwidth, bin_seeding=True, cluster_all=True).fit(fit_points)
    centres = np.asarray(ms.cluster_centers_, np.float64)
    labels = cKDTree(centres).query(points)[1].astype(int)
    # order by total weight, as weighted_mean_shift does
    mass = np.bincount(labels, weights=weights, minlength=len(centres))
    order = np.argsort(-mass, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return centres[order], rank[labels]


@dataclass(frozen=True)
class Cluster:
    """One Mean Shift cluster of a grasp type's map inside an ROI.

    Attributes:
        centre: the mode (x, y), float pixels.
        point: the cluster's member pixel nearest to the mode (x, y): a pixel where the type is
            predicted, which the mode of a curved part need not be.
        weight: total probability of the member pixels (pixel-count units at stride 1).
        size: number of member pixels (at full resolution).
    """

    centre: tuple[float, float]
    point: tuple[int, int]
    weight: float
    size: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe values."""
        return {
            "centre": list(self.centre),
            "point": list(self.point),
            "weight": self.weight,
            "size": self.size,
        }


def high_level(crop: np.ndarray, threshold: float) -> float | None:
    """The level of the one rule for "high" inside a ROI (`gtd.roi.positive`: prob > level): the
    threshold, or where no pixel of the ROI passes it, half the ROI's maximum (a weak but present
    prediction still counts); None when the ROI's probabilities are all 0.

    Args:
        crop: (h, w) float64 probabilities of one grasp type inside the ROI.
        threshold: a checkpoint's per-class threshold, or 0.5.
    """
    top = float(crop.max())
    if not top > 0:
        return None
    return threshold if top > threshold else 0.5 * top


def part_mask(mask: np.ndarray, region: np.ndarray) -> np.ndarray:
    """The connected components (8-neighbourhood) of `mask` that `region` overlaps: the whole
    part that a ROI-clipped grasp-type region belongs to.

    Args:
        mask: (H, W) bool, a grasp type's mask over the whole frame.
        region: (H, W) bool, e.g. that mask inside the ROI.
    """
    from scipy import ndimage

    labels, _ = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
    keep = np.unique(labels[region & mask])
    return np.isin(labels, keep[keep > 0])


def high_region(
    prob: np.ndarray, roi: Sequence[int], *, threshold: float = 0.5
) -> tuple[np.ndarray, np.ndarray]:
    """Where one grasp type is high (`high_level`, the rule its grasp point is clustered by):
    inside the ROI, and the whole parts that reach into it.

    Args:
        prob: (H, W) probabilities of one grasp type.
        roi: (x, y, w, h).
        threshold: as `high_level`.

    Returns:
        (region, part): (H, W) bool each; the region is the ROI's high pixels, the part every
        connected component of the frame's high pixels (at the ROI's level) that the region
        overlaps (`part_mask`). Both empty when the ROI's probabilities are all 0.
    """
    prob = np.asarray(prob, dtype=np.float64)
    x, y, w, h = clip_roi(roi, prob.shape)
    region = np.zeros(prob.shape, dtype=bool)
    level = high_level(prob[y : y + h, x : x + w], threshold)
    if level is None:
        return region, region.copy()
    mask = positive(prob, level)
    region[y : y + h, x : x + w] = mask[y : y + h, x : x + w]
    return region, part_mask(mask, region)


def grasp_point_clusters(
    prob: np.ndarray,
    roi: Sequence[int],
    *,
    threshold: float = 0.5,
    bandwidth: float | None = None,
    method: MeanShiftMethod = "weighted",
    max_points: int = 1500,
) -> list[Cluster]:
    """Cluster the ROI pixels where one grasp type's probability is high, weighted by it.

    Pixels with prob > `threshold` (`gtd.roi.positive`) are used; if there are none, those above
    half the ROI's maximum (so a weak but present prediction still gives a point). At most about `max_points`
    pixels enter Mean Shift (a regular subgrid; each sample stands for stride^2 pixels).

    Args:
        prob: (H, W) probabilities of one grasp type.
        roi: (x, y, w, h).
        threshold: what counts as high (a checkpoint's per-class threshold, or 0.5).
        bandwidth: kernel radius in pixels; None estimates it as scikit-learn's
            `estimate_bandwidth` does, with quantile `BANDWIDTH_QUANTILE` (at least 2 pixels).
        method: "weighted" (our weighted Mean Shift) or "sklearn" (MeanShift on repeated pixels).
        max_points: cap on the pixels clustered.

    Returns:
        clusters, highest total probability first; empty if the ROI's probabilities are all 0.

    Raises:
        ValueError: bad map, ROI or options.
    """
    prob = np.asarray(prob)
    if prob.ndim != 2:
        raise ValueError(f"prob must be (H, W), got shape {prob.shape}")
    if method not in ("weighted", "sklearn"):
        raise ValueError(f"method must be weighted or sklearn, got {method!r}")
    x, y, w, h = clip_roi(roi, prob.shape)
    crop = prob[y : y + h, x : x + w].astype(np.float64)
    level = high_level(crop, threshold)
    if level is None:
        return []
    high = positive(crop, level)
    n_high = int(high.sum())
    stride = max(1, math.ceil(math.sqrt(n_high / max_points)))
    sub = np.zeros_like(high)
    sub[::stride, ::stride] = high[::stride, ::stride]
    if not sub.any():  # a thin structure missed by the subgrid
        sub, stride = high, 1
    rows, cols = np.nonzero(sub)
    points = np.stack([cols + x, rows + y], axis=1).astype(np.float64)  # (N, 2) as (x, y)
    weights = crop[rows, cols]
    if bandwidth is None:
        bandwidth = max(estimate_bandwidth(points, quantile=BANDWIDTH_QUANTILE), 2.0 * stride)
    if not bandwidth > 0:
        raise ValueError(f"bandwidth must be > 0, got {bandwidth}")
    if method == "sklearn":
        centres, labels = sklearn_mean_shift(points, weights, bandwidth=bandwidth)
    else:
        centres, labels = weighted_mean_shift(points, weights, bandwidth=bandwidth)
    area = stride * stride
    clusters = []
    for k, centre in enumerate(centres):
        members = np.flatnonzero(labels == k)
        if members.size == 0:
            continue
        nearest = members[int(np.argmin(np.linalg.norm(points[members] - centre, axis=1)))]
        clusters.append(
            Cluster(
                centre=(float(centre[0]), float(centre[1])),
                point=(int(points[nearest, 0]), int(points[nearest, 1])),
                weight=float(weights[members].sum() * area),
                size=int(members.size * area),
            )
        )
    clusters.sort(key=lambda c: -c.weight)
    return clusters


# ---------------------------------------------------------------------------------------------
# Ω


@dataclass(frozen=True)
class Omega:
    """The visual analysis of one ROI, Ω = {O, s*, p}.

    Attributes:
        roi: O as (x, y, w, h).
        grasp_type: name of s*.
        grasp_index: channel index of s*.
        point: p as (x, y) pixels; the ROI centre when no pixel of s* has any probability.
        point_source: "mean_shift" or "roi_centre".
        scores: mean probability of each grasp type inside O (taxonomy order).
        clusters: grasp type name -> its clusters (highest total probability first); always
            holds s*, and every type when computed with `all_types=True`.
        region: (H, W) bool, s*'s high pixels inside O (`high_region`, the rule p was
            clustered by, so p lies in it unless it is the ROI centre), or None.
        part: (H, W) bool, the whole parts of s* that the region lies on, or None.
    """

    roi: Roi
    grasp_type: str
    grasp_index: int
    point: tuple[int, int]
    point_source: str
    scores: tuple[float, ...]
    clusters: Mapping[str, tuple[Cluster, ...]] = field(default_factory=dict)
    region: np.ndarray | None = field(default=None, compare=False, repr=False)
    part: np.ndarray | None = field(default=None, compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe values."""
        return {
            "roi": list(self.roi),
            "grasp_type": self.grasp_type,
            "grasp_index": self.grasp_index,
            "point": list(self.point),
            "point_source": self.point_source,
            "scores": dict(zip(GRASP_TYPES, self.scores, strict=True)),
            "clusters": {k: [c.to_dict() for c in v] for k, v in self.clusters.items()},
        }


def analyse_roi(
    probs: np.ndarray,
    roi: Sequence[int],
    *,
    thresholds: float | Sequence[float] | None = None,
    bandwidth: float | None = None,
    method: MeanShiftMethod = "weighted",
    all_types: bool = False,
    grasp_type: str | None = None,
) -> Omega:
    """Ω for one ROI: s* by Eq. 1, p from the heaviest Mean Shift cluster of probs[s*].

    Args:
        probs: (6, H, W) probability maps.
        roi: O as (x, y, w, h) (clipped to the image).
        thresholds: what counts as a high probability, one for all or one per type (0.5).
        bandwidth: Mean Shift radius in pixels (None: estimated per map).
        method: Mean Shift implementation ("weighted" or "sklearn").
        all_types: also cluster the other five maps (for the overlay's candidate points).
        grasp_type: Ω of this grasp type instead of Eq. 1's (`alternatives`).

    Returns:
        the analysis.

    Raises:
        ValueError: bad maps, ROI or options.
    """
    probs = check_probs(probs)
    roi = clip_roi(roi, probs.shape[1:])
    thr = resolve_thresholds(thresholds).tolist()
    scores = grasp_type_scores(probs, roi)
    if grasp_type is not None and grasp_type not in GRASP_TYPES:
        raise ValueError(f"unknown grasp type {grasp_type!r}")
    best = int(np.argmax(scores)) if grasp_type is None else GRASP_TYPES.index(grasp_type)
    types = range(NUM_CLASSES) if all_types else [best]
    clusters = {
        GRASP_TYPES[k]: tuple(
            grasp_point_clusters(
                probs[k], roi, threshold=thr[k], bandwidth=bandwidth, method=method
            )
        )
        for k in types
    }
    chosen = clusters[GRASP_TYPES[best]]
    if chosen:
        point, source = chosen[0].point, "mean_shift"
    else:
        x, y, w, h = roi
        point, source = (x + w // 2, y + h // 2), "roi_centre"
    region, part = high_region(probs[best], roi, threshold=thr[best])
    return Omega(
        roi=roi,
        grasp_type=GRASP_TYPES[best],
        grasp_index=best,
        point=point,
        point_source=source,
        scores=tuple(float(s) for s in scores),
        clusters=clusters,
        region=region,
        part=part,
    )


def alternatives(
    probs: np.ndarray,
    omega: Omega,
    *,
    thresholds: float | Sequence[float] | None = None,
    bandwidth: float | None = None,
    method: MeanShiftMethod = "weighted",
    limit: int = 2,
) -> tuple[Omega, ...]:
    """Ω of the grasp types after s* in Eq. 1's ranking (the ROI scores), each with its own p and
    masks, for those the maps predict inside the ROI (some pixel above the type's threshold):
    what a planner tries next when s*'s grasps fail. At most `limit`, best first.

    Args:
        probs: (6, H, W) the maps `omega` came from.
        omega: Ω of s* (`analyse_roi`).
        thresholds, bandwidth, method: as `analyse_roi`, the same as for `omega`.
        limit: at most this many.
    """
    probs = check_probs(probs)
    thr = resolve_thresholds(thresholds)
    x, y, w, h = omega.roi
    order = np.argsort(-np.asarray(omega.scores), kind="stable")
    predicted = [
        int(k)
        for k in order
        if k != omega.grasp_index and (probs[k, y : y + h, x : x + w] > thr[k]).any()
    ]
    return tuple(
        analyse_roi(
            probs,
            omega.roi,
            thresholds=thresholds,
            bandwidth=bandwidth,
            method=method,
            grasp_type=GRASP_TYPES[k],
        )
        for k in predicted[:limit]
    )


DEFAULT_MODE: Mode = "exact"
"""VOCUS2 mode of every path from an image to Ω (`analyze_image`, `visual_analysis`, gtd-analyze)."""


@dataclass(frozen=True)
class ImageAnalysis:
    """What one image gives: the ROIs, their Ω, and what they came from.

    Attributes:
        omegas: one Ω per ROI (empty without maps).
        rois: the ROIs (x, y, w, h), salient or given.
        regions: the salient regions behind `rois` (empty when the ROIs were given).
        saliency: (H, W) float32 VOCUS2 map, or None when the ROIs were given.
        probs: (6, H, W) float32 maps, or None without a model or maps.
        thresholds: (6,) float64 what counted as a high probability.
        roi_source: "saliency" or "given".
        timings: seconds per stage ("saliency", "roi", "network", "analysis"), of the stages run.
    """

    omegas: tuple[Omega, ...]
    rois: tuple[Roi, ...]
    regions: tuple[SalientRegion, ...]
    saliency: np.ndarray | None
    probs: np.ndarray | None
    thresholds: np.ndarray
    roi_source: str
    timings: Mapping[str, float]

    @property
    def frame_s(self) -> float:
        """Seconds of the per-frame pipeline (saliency + roi + network + analysis)."""
        return float(sum(self.timings.values()))


def analyze_image(
    image: np.ndarray,
    *,
    predictor: Predictor | None = None,
    probs: np.ndarray | None = None,
    depth: np.ndarray | None = None,
    rois: Sequence[Sequence[int]] | None = None,
    count: int = 1,
    config: SaliencyConfig = PRESETS["default"],
    mode: Mode = DEFAULT_MODE,
    saliency: np.ndarray | None = None,
    thresholds: float | Sequence[float] | None = None,
    method: MeanShiftMethod = "weighted",
    bandwidth: float | None = None,
    all_types: bool = False,
    size: Size = "trained",
) -> ImageAnalysis:
    """The one path from an image to Ω: ROIs (salient, or given), maps (a model's, or given), Ω.

    Args:
        image: (H, W, 3) uint8 RGB (grey and RGBA accepted).
        predictor: a `models.load_predictor` model giving the maps (at `size`), or None.
        probs: (6, H, W) maps to use instead of a model (e.g. ground truth), or None.
        depth: (H, W) float32 metres for RGB-D models.
        rois: ROIs (x, y, w, h) from the user or a detector, in place of saliency; clipped.
        count: number of salient ROIs (inhibition of return) when `rois` is None.
        config, mode: VOCUS2 options, used when neither `rois` nor `saliency` is given.
        saliency: a precomputed (H, W) saliency map.
        thresholds: what counts as a high probability (default: the predictor's, else 0.5).
        method, bandwidth, all_types: as `analyse_roi`.
        size: the network input size, as `models.Predictor.probs`.

    Returns:
        the analysis; without a predictor or maps, ROIs only.

    Raises:
        ValueError: bad inputs, both a predictor and maps, sizes that differ, an ROI outside the
            image; `models.PredictorError` (a ValueError) for what the model cannot take.
    """
    if predictor is not None and probs is not None:
        raise ValueError("give a predictor or probability maps, not both")
    if count < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    rgb = as_rgb(image)
    hw = rgb.shape[:2]
    if probs is not None:
        probs = check_probs(probs)
        if probs.shape[1:] != hw:
            raise ValueError(
                f"probs are {probs.shape[2]}x{probs.shape[1]} but the image is {hw[1]}x{hw[0]}"
            )
    timings: dict[str, float] = {}
    t = time.perf_counter()
    regions: tuple[SalientRegion, ...] = ()
    if rois is not None:
        if not rois:
            raise ValueError("rois is empty; give at least one (x, y, w, h) or None")
        boxes = tuple(clip_roi(r, hw) for r in rois)
        source = "given"
        sal = saliency
    else:
        if saliency is None:
            sal = saliency_map(rgb, config=config, mode=mode)
            t = _lap(timings, "saliency", t)
        else:
            sal = saliency
        regions = tuple(salient_regions(sal, count=count))
        boxes = tuple(r.roi for r in regions)
        source = "saliency"
    t = _lap(timings, "roi", t)
    if predictor is not None:
        probs = predictor.probs(rgb, depth, size=size)
        t = _lap(timings, "network", t)
        thr = resolve_thresholds(predictor.thresholds if thresholds is None else thresholds)
    else:
        thr = resolve_thresholds(thresholds)
    omegas: tuple[Omega, ...] = ()
    if probs is not None:
        omegas = tuple(
            analyse_roi(
                probs,
                box,
                thresholds=thr.tolist(),
                bandwidth=bandwidth,
                method=method,
                all_types=all_types,
            )
            for box in boxes
        )
        _lap(timings, "analysis", t)
    return ImageAnalysis(
        omegas=omegas,
        rois=boxes,
        regions=regions,
        saliency=sal,
        probs=probs,
        thresholds=thr,
        roi_source=source,
        timings=timings,
    )


def _lap(timings: dict[str, float], stage: str, t0: float) -> float:
    t1 = time.perf_counter()
    timings[stage] = t1 - t0
    return t1


def visual_analysis(
    image: np.ndarray,
    probs: np.ndarray,
    *,
    count: int = 1,
    config: SaliencyConfig = PRESETS["default"],
    mode: Mode = DEFAULT_MODE,
    saliency: np.ndarray | None = None,
    thresholds: float | Sequence[float] | None = None,
    method: MeanShiftMethod = "weighted",
    all_types: bool = False,
) -> tuple[list[Omega], list[SalientRegion], np.ndarray]:
    """Ω for the `count` most salient regions of an image, from given maps (`analyze_image`).

    Args:
        image: (H, W, 3) uint8 RGB (grey and RGBA accepted).
        probs: (6, H, W) probability maps of the same size.
        count: number of ROIs.
        config, mode: VOCUS2 options, used when `saliency` is None.
        saliency: a precomputed (H, W) saliency map.
        thresholds, method, all_types: as `analyse_roi`.

    Returns:
        (one Ω per region, the regions, the saliency map).

    Raises:
        ValueError: bad inputs or sizes that differ.
    """
    result = analyze_image(
        image,
        probs=probs,
        count=count,
        config=config,
        mode=mode,
        saliency=saliency,
        thresholds=thresholds,
        method=method,
        all_types=all_types,
    )
    assert result.saliency is not None
    return list(result.omegas), list(result.regions), result.saliency


# ---------------------------------------------------------------------------------------------
# overlay (the paper's Figure 5)

_ROI_COLOUR = (255, 255, 0)
_POINT_COLOUR = (255, 0, 255)


def _type_colour(k: int) -> tuple[int, int, int]:
    r, g, b = (int(c) for c in COLOURS[k])
    return r, g, b


def _colourise(values: np.ndarray, colormap: int) -> np.ndarray:
    grey = np.clip(values * 255.0 + 0.5, 0, 255).astype(np.uint8)
    return cv2.cvtColor(cv2.applyColorMap(grey, colormap), cv2.COLOR_BGR2RGB)


def _panel(
    picture: np.ndarray, title: str, width: int, colour: tuple[int, int, int] = (0, 0, 0)
) -> np.ndarray:
    h, w = picture.shape[:2]
    height = max(1, round(h * width / w))
    body = cv2.resize(
        picture, (width, height), interpolation=cv2.INTER_AREA if w > width else cv2.INTER_NEAREST
    )
    bar = np.full((22, width, 3), 255, np.uint8)
    cv2.rectangle(bar, (0, 0), (5, 21), colour, -1)
    cv2.putText(bar, title, (9, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([bar, body], axis=0)


def _draw(
    picture: np.ndarray,
    scale: float,
    rois: Sequence[Roi],
    points: Sequence[tuple[tuple[int, int], tuple[int, int, int], int]],
) -> np.ndarray:
    out = picture.copy()
    for i, (x, y, w, h) in enumerate(rois):
        p0 = (round(x * scale), round(y * scale))
        p1 = (round((x + w - 1) * scale), round((y + h - 1) * scale))
        cv2.rectangle(out, p0, p1, _ROI_COLOUR, 2)
        cv2.putText(
            out,
            str(i + 1),
            # above the box when there is room, else inside its corner
            (p0[0], p0[1] - 4) if p0[1] >= 14 else (p0[0] + 3, p0[1] + 14),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.45,
            _ROI_COLOUR,
            1,
            cv2.LINE_AA,
        )
    for (px, py), colour, size in points:
        centre = (round(px * scale), round(py * scale))
        cv2.drawMarker(out, centre, (0, 0, 0), cv2.MARKER_CROSS, size + 2, 4)
        cv2.drawMarker(out, centre, colour, cv2.MARKER_CROSS, size, 2)
    return out


def overlay_figure(
    image: np.ndarray,
    saliency: np.ndarray | None,
    *,
    rois: Sequence[Sequence[int]] = (),
    probs: np.ndarray | None = None,
    omegas: Sequence[Omega] = (),
    panel_width: int = 320,
) -> np.ndarray:
    """The overlay of the paper's Figure 5 as one RGB picture.

    Panels: the input with the ROI rectangles (numbered by saliency) and the chosen grasp points
    (cross in the colour of s*); the saliency map with the ROIs; with `probs`, the six grasp-type
    maps with the ROIs and their cluster centres (white crosses, the chosen point magenta), each
    titled with its score in ROI 1 (s* marked with '*').

    Args:
        image: (H, W, 3) uint8 RGB (grey and RGBA accepted).
        saliency: (H, W) map in [0, 1], or None (ROIs given, no saliency computed: no panel).
        rois: ROIs (x, y, w, h); taken from `omegas` when empty.
        probs: (6, H, W) maps, or None for the saliency-only picture (2 panels).
        omegas: analyses to draw.
        panel_width: width of each panel in pixels.

    Returns:
        (H', W', 3) uint8 RGB picture.
    """
    rgb = as_rgb(image)
    h, w = rgb.shape[:2]
    if saliency is not None and saliency.shape != (h, w):
        raise ValueError(
            f"saliency is {saliency.shape[1]}x{saliency.shape[0]} but the image is {w}x{h}"
        )
    boxes: list[Roi] = [clip_roi(r, (h, w)) for r in rois] or [o.roi for o in omegas]
    scale = panel_width / w
    small = cv2.resize(rgb, (panel_width, max(1, round(h * scale))), interpolation=cv2.INTER_AREA)

    def fit(picture: np.ndarray) -> np.ndarray:
        return cv2.resize(picture, (small.shape[1], small.shape[0]), interpolation=cv2.INTER_AREA)

    chosen = [(o.point, _type_colour(o.grasp_index), 18) for o in omegas]
    title = "input, ROI" + (
        ": " + ", ".join(f"{i + 1} {o.grasp_type}" for i, o in enumerate(omegas)) if omegas else ""
    )
    panels = [_panel(_draw(small, scale, boxes, chosen), title, panel_width)]
    if saliency is not None:
        sal_picture = fit(_colourise(np.clip(saliency, 0, 1), cv2.COLORMAP_JET))
        panels.append(
            _panel(_draw(sal_picture, scale, boxes, []), "saliency (VOCUS2)", panel_width)
        )
    if probs is not None:
        probs = check_probs(probs)
        first = omegas[0] if omegas else None
        for k, name in enumerate(GRASP_TYPES):
            marks = []
            for o in omegas:
                for c in o.clusters.get(name, ()):
                    is_p = o.grasp_index == k and c.point == o.point
                    marks.append(
                        (c.point, _POINT_COLOUR if is_p else (255, 255, 255), 16 if is_p else 10)
                    )
            label = name
            if first is not None:
                label += f" {first.scores[k]:.2f}" + (" *" if first.grasp_index == k else "")
            picture = _draw(fit(_colourise(probs[k], cv2.COLORMAP_VIRIDIS)), scale, boxes, marks)
            panels.append(_panel(picture, label, panel_width, _type_colour(k)))
    cols = 4 if len(panels) > 2 else len(panels)
    blank = np.full_like(panels[0], 255)
    while len(panels) % cols:
        panels.append(blank)
    gap = 4
    rows = []
    for r in range(0, len(panels), cols):
        row = []
        for p in panels[r : r + cols]:
            row += [p, np.full((p.shape[0], gap, 3), 255, np.uint8)]
        rows += [
            np.concatenate(row[:-1], axis=1),
            np.full((gap, row[0].shape[1] * cols + gap * (cols - 1), 3), 255, np.uint8),
        ]
    return np.ascontiguousarray(np.concatenate(rows[:-1], axis=0))
