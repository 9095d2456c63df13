"""VOCUS2 saliency (Frintrop, Werner and Martín García, CVPR 2015) in numpy + OpenCV, float32.

Two modes share one config:

- ``exact``: a port of the authors' C++ code (version 1.1, twin pyramid, arithmetic-mean fusion)
  operation for operation, so its maps match the reference outputs in ``shared/reference/vocus2``
  to about 1e-6.
- ``fast``: the same model with three approximations, measured against the reference by the tests
  and ``bench/bench_saliency.py``: large Gaussian blurs run on a padded, area-downsampled copy and
  are upsampled bilinearly; the extra scale that seeds the next octave is blurred after a
  ``pyrDown`` instead of before the decimation; with mean fusion the 60 contrast maps are summed per
  octave before the (linear) cubic upsampling, since on-off + off-on = |center - surround|.

Then the most salient region (8-connected growth from the maximum over >= 0.75 * max, as the
reference's ``get_msr``), its bounding box as the ROI (x, y, w, h), and several regions by
inhibition of return.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import cv2
import numpy as np

from gtd.config import from_dict
from gtd.errors import ConfigError

ColourSpace = Literal["codi", "lab", "opponent"]
Fusion = Literal["mean", "max", "uniqueness"]
Mode = Literal["exact", "fast"]
MODES: tuple[str, ...] = ("exact", "fast")


@dataclass(frozen=True)
class SaliencyConfig:
    """VOCUS2 options; the defaults are the reference's defaults (VOCUS2_Cfg of version 1.1).

    Attributes:
        colour_space: "codi" (I, RG, BY opponent planes as in CoDi), "lab" (OpenCV 8-bit Lab / 255),
            "opponent" (CoDi shifted and scaled to [0, 1]).
        center_sigma: sigma of the center pyramid's first scale, pixels.
        surround_sigma: total sigma of the surround, pixels; must exceed `center_sigma`.
        start_layer: first octave used (earlier ones are only blurred and halved).
        stop_layer: last octave used (fewer if the image is small).
        n_scales: scales per octave.
        fuse_feature: how scales are fused into feature maps ("mean", "max", "uniqueness").
        fuse_conspicuity: how feature maps fuse into conspicuity maps and those into saliency.
        normalize: min-max normalise the saliency map to [0, 1].
        center_bias: lambda of the reference's centre bias exp(-lambda * d^2) (d in pixels from the
            centre); 0 turns it off (default: robots look anywhere). The reference CLI's -b uses 5e-5.
        fast_min_sigma: fast mode only: a blur runs at the coarsest power-of-two level where its
            sigma stays >= this many (coarse) pixels.
    """

    colour_space: ColourSpace = "codi"
    center_sigma: float = 3.0
    surround_sigma: float = 13.0
    start_layer: int = 0
    stop_layer: int = 4
    n_scales: int = 2
    fuse_feature: Fusion = "mean"
    fuse_conspicuity: Fusion = "mean"
    normalize: bool = True
    center_bias: float = 0.0
    fast_min_sigma: float = 2.0

    def __post_init__(self) -> None:
        if self.colour_space not in ("codi", "lab", "opponent"):
            raise ValueError(
                f"colour_space must be codi, lab or opponent, got {self.colour_space!r}"
            )
        for name in ("fuse_feature", "fuse_conspicuity"):
            if getattr(self, name) not in ("mean", "max", "uniqueness"):
                raise ValueError(
                    f"{name} must be mean, max or uniqueness, got {getattr(self, name)!r}"
                )
        if not self.center_sigma > 0:
            raise ValueError(f"center_sigma must be > 0, got {self.center_sigma}")
        if not self.surround_sigma > self.center_sigma:
            raise ValueError(
                f"surround_sigma ({self.surround_sigma}) must be larger than center_sigma "
                f"({self.center_sigma})"
            )
        if self.n_scales < 1:
            raise ValueError(f"n_scales must be >= 1, got {self.n_scales}")
        if not 0 <= self.start_layer <= self.stop_layer:
            raise ValueError(
                f"need 0 <= start_layer <= stop_layer, got {self.start_layer} and {self.stop_layer}"
            )
        if self.center_bias < 0:
            raise ValueError(f"center_bias must be >= 0, got {self.center_bias}")
        if not self.fast_min_sigma > 0:
            raise ValueError(f"fast_min_sigma must be > 0, got {self.fast_min_sigma}")

    @classmethod
    def from_dict(
        cls, data: Mapping[str, Any], *, source: str = "saliency config"
    ) -> SaliencyConfig:
        """Build a config from a mapping (e.g. YAML), with a "preset" key as the starting point.

        Through the one config loader (`gtd.config.from_dict`): unknown keys and wrong types are
        errors.

        Raises:
            ConfigError: unknown preset or key, or invalid value; the message names `source`.
        """
        data = dict(data)
        try:
            base = preset(str(data.pop("preset", "default")))
        except ValueError as e:
            raise ConfigError(f"{source}: preset: {e}") from None
        return from_dict(cls, {**base.to_dict(), **data}, source=source)

    def to_dict(self) -> dict[str, Any]:
        """Plain, YAML/JSON-safe values of every field."""
        return dataclasses.asdict(self)


PRESETS: dict[str, SaliencyConfig] = {
    "default": SaliencyConfig(),
    # The reference's cfg/coffee_cfg.xml: small center/surround for cluttered tabletop scenes.
    "coffee": SaliencyConfig(center_sigma=2.0, surround_sigma=6.0),
}


def preset(name: str) -> SaliencyConfig:
    """Return a named config ("default" or "coffee").

    Raises:
        ValueError: unknown name; the message lists the presets.
    """
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(
            f"unknown saliency preset {name!r}; expected one of {', '.join(PRESETS)}"
        ) from None


# ---------------------------------------------------------------------------------------------
# input


def as_rgb(image: np.ndarray) -> np.ndarray:
    """Check an image and return it as (H, W, 3) uint8 RGB (grey replicated, alpha dropped).

    Args:
        image: (H, W), (H, W, 1), (H, W, 3) RGB or (H, W, 4) RGBA, uint8.

    Returns:
        (H, W, 3) uint8; the input itself when it already is one (it is never modified).

    Raises:
        ValueError: other dtypes or shapes, or an empty image.
    """
    image = np.asarray(image)
    if image.dtype != np.uint8:
        raise ValueError(f"image must be uint8, got {image.dtype}")
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[:, :, 0]
    if image.ndim == 2:
        image = np.repeat(image[:, :, None], 3, axis=2)
    elif image.ndim == 3 and image.shape[2] == 4:
        image = image[:, :, :3]
    elif not (image.ndim == 3 and image.shape[2] == 3):
        raise ValueError(f"image must be (H, W), (H, W, 3) or (H, W, 4), got shape {image.shape}")
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise ValueError(f"image is empty (shape {image.shape})")
    return image


def colour_planes(image: np.ndarray, colour_space: ColourSpace = "codi") -> list[np.ndarray]:
    """Split an RGB image into VOCUS2's three float32 planes.

    Args:
        image: (H, W, 3) uint8 RGB.
        colour_space: "codi": I = (R+G+B)/(3*255), RG = (R-G)/255, BY = (B-(R+G)/2)/255;
            "opponent": the same with RG, BY shifted and scaled to [0, 1]; "lab": OpenCV's 8-bit
            L, a, b divided by 255.

    Returns:
        three (H, W) float32 arrays.
    """
    if colour_space == "lab":
        lab = cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2Lab).astype(np.float32)
        lab /= np.float32(255.0)
        return [np.ascontiguousarray(lab[:, :, i]) for i in range(3)]
    # contiguous planes: the same arithmetic, several times faster than strided slices
    r, g, b = cv2.split(np.ascontiguousarray(image))
    r, g, b = r.astype(np.float32), g.astype(np.float32), b.astype(np.float32)
    rg: np.ndarray
    by: np.ndarray
    # Same operation order as the C++ (B + G + R, then one division) for bit-level agreement.
    intensity = (b + g + r) / np.float32(3 * 255.0)
    if colour_space == "codi":
        rg = (r - g) / np.float32(255.0)
        by = (b - (g + r) / np.float32(2.0)) / np.float32(255.0)
    else:
        rg = (r - g + np.float32(255.0)) / np.float32(2 * 255.0)
        by = (b - (g + r) / np.float32(2.0) + np.float32(255.0)) / np.float32(2 * 255.0)
    return [intensity, rg, by]


# ---------------------------------------------------------------------------------------------
# blurs and pyramids


def _blur(x: np.ndarray, sigma: float) -> np.ndarray:
    # OpenCV picks the kernel size from sigma (8 sigma + 1 for float32), as the reference does.
    return cv2.GaussianBlur(
        x, (0, 0), sigmaX=float(sigma), sigmaY=float(sigma), borderType=cv2.BORDER_REPLICATE
    )


def _coarse_blur(x: np.ndarray, sigma: float, *, min_sigma: float) -> np.ndarray:
    """Gaussian blur approximated at the coarsest power-of-two level with sigma >= min_sigma."""
    h, w = x.shape
    k = 1
    while sigma / (2 * k) >= min_sigma and min(h, w) // (2 * k) >= 4:
        k *= 2
    if k == 1:
        return _blur(x, sigma)
    # Pad with the replicated border first (a multiple of k, past the kernel's reach), so the
    # coarse copy holds the fine border exactly; without it the last rows/columns are off by
    # a few percent.
    pad = math.ceil(3.0 * sigma / k) * k
    hp, wp = -(-(h + 2 * pad) // k) * k, -(-(w + 2 * pad) // k) * k
    padded = cv2.copyMakeBorder(x, pad, hp - h - pad, pad, wp - w - pad, cv2.BORDER_REPLICATE)
    small = cv2.resize(padded, (wp // k, hp // k), interpolation=cv2.INTER_AREA)
    # The box average (variance (k^2-1)/12) and the bilinear upsampling (k^2/6) blur too.
    extra = (k * k - 1) / 12.0 + k * k / 6.0
    coarse_sigma = math.sqrt(max(sigma * sigma - extra, 0.25)) / k
    up = cv2.resize(_blur(small, coarse_sigma), (wp, hp), interpolation=cv2.INTER_LINEAR)
    return up[pad : pad + h, pad : pad + w]


def _decimate(x: np.ndarray) -> np.ndarray:
    # cv2.resize(..., (w//2, h//2), INTER_NEAREST) picks the even rows and columns.
    return x[0 : 2 * (x.shape[0] // 2) : 2, 0 : 2 * (x.shape[1] // 2) : 2]


def _seed_fast(x: np.ndarray, sigma_inc: float) -> np.ndarray:
    # pyrDown's 5-tap kernel (variance 1) is centred on the even pixels, like the decimation.
    h, w = x.shape
    d = cv2.pyrDown(x, borderType=cv2.BORDER_REPLICATE)
    d = _blur(d, math.sqrt(max(sigma_inc * sigma_inc - 1.0, 0.25)) / 2.0)
    return d[: h // 2, : w // 2]


def n_octaves(shape: tuple[int, ...], config: SaliencyConfig) -> int:
    """Number of octaves VOCUS2 uses for an image of `shape` (5 for 640x480 by default)."""
    return min(int(math.log2(min(shape[0], shape[1]))), config.stop_layer) + 1 - config.start_layer


def center_pyramid(
    plane: np.ndarray, config: SaliencyConfig, *, mode: Mode = "exact"
) -> list[list[np.ndarray]]:
    """The center pyramid of one plane: octaves x `n_scales` float32 maps (Lowe-style scales).

    Scale s of an octave has total sigma center_sigma * 2^(s/n_scales), reached by incremental
    blurs; an extra scale (twice the first sigma) is decimated to seed the next octave.

    Raises:
        ValueError: the image is too small for `start_layer`.
    """
    n = config.n_scales
    octaves = n_octaves(plane.shape, config)
    if octaves < 1:
        raise ValueError(
            f"image of size {plane.shape[1]}x{plane.shape[0]} is too small for start_layer "
            f"{config.start_layer}"
        )
    sigma = np.float32(config.center_sigma)
    tmp = plane
    for _ in range(config.start_layer):
        tmp = _blur(tmp, float(np.float32(2.0) * sigma))
        tmp = cv2.resize(tmp, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_NEAREST)
    pyr: list[list[np.ndarray]] = []
    seed = tmp
    for o in range(octaves):
        scales: list[np.ndarray] = []
        sig_prev = np.float32(0.0)
        for s in range(n + 1):
            # float32 sigmas, as the C++ stores them
            sig_total = np.float32(2.0 ** (s / n) * float(sigma))
            if s == 0:
                if o == 0:
                    scales.append(_blur(seed, float(sig_total)))
                    sig_prev = sig_total
                else:
                    scales.append(seed)
                    sig_prev = sigma
                continue
            sig_diff = np.sqrt(sig_total * sig_total - sig_prev * sig_prev, dtype=np.float32)
            sig_prev = sig_total
            if s < n:
                scales.append(_blur(scales[-1], float(sig_diff)))
            elif o + 1 < octaves:  # the extra scale only seeds the next octave
                if mode == "fast":
                    seed = _seed_fast(scales[-1], float(sig_diff))
                else:
                    seed = _decimate(_blur(scales[-1], float(sig_diff)))
        pyr.append(scales)
    return pyr


def _surround_sigmas(config: SaliencyConfig) -> list[float]:
    adapted = np.float32(
        math.sqrt(float(config.surround_sigma) ** 2 - float(config.center_sigma) ** 2)
    )
    n = config.n_scales
    return [float(np.float32(float(adapted) * 2.0 ** (s / n))) for s in range(n)]


def _surround(center: np.ndarray, sigma: float, config: SaliencyConfig, mode: Mode) -> np.ndarray:
    if mode == "fast":
        return _coarse_blur(center, sigma, min_sigma=config.fast_min_sigma)
    return _blur(center, sigma)


def contrast_maps(
    plane: np.ndarray, config: SaliencyConfig, *, mode: Mode = "exact"
) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Center-surround contrasts of one plane: on-off = max(c - s, 0), off-on = max(s - c, 0).

    Returns:
        (on_off, off_on): lists of octaves * n_scales float32 maps, index o * n_scales + s,
        each at its octave's size.
    """
    sigmas = _surround_sigmas(config)
    on_off: list[np.ndarray] = []
    off_on: list[np.ndarray] = []
    for octave in center_pyramid(plane, config, mode=mode):
        for s, center in enumerate(octave):
            diff = center - _surround(center, sigmas[s], config, mode)
            on_off.append(np.maximum(diff, np.float32(0.0)))
            off_on.append(np.maximum(-diff, np.float32(0.0)))
    return on_off, off_on


# ---------------------------------------------------------------------------------------------
# fusion


def uniqueness_weight(feature: np.ndarray, *, t: float = 0.5) -> float:
    """VOCUS's uniqueness weight 1/sqrt(m): m = number of local maxima (8-connected plateaus with
    no larger neighbour) above t * max; 0 if the map's maximum is below 0.05 or m = 0."""
    ma = float(feature.max())
    if ma < 0.05:
        return 0.0
    kernel = np.ones((3, 3), np.uint8)
    # a pixel equal to its 3x3 maximum has no larger neighbour
    candidate = (feature == cv2.dilate(feature, kernel)) & (feature > np.float32(ma * t))
    n, labels = cv2.connectedComponents(candidate.astype(np.uint8), connectivity=8)
    if n <= 1:
        return 0.0
    # A plateau touching an equal-valued pixel that has a larger neighbour is no maximum.
    others = np.where(candidate, -np.inf, feature).astype(np.float32)
    touching = candidate & (cv2.dilate(others, kernel) == feature)
    bad = np.unique(labels[touching])
    m = (n - 1) - bad.size
    return 0.0 if m <= 0 else 1.0 / math.sqrt(m)


def fuse(maps: list[np.ndarray], fusion: Fusion) -> np.ndarray:
    """Fuse maps at the first map's size (others resized with INTER_CUBIC), as VOCUS2's `fuse`.

    Args:
        maps: float32 2-D maps, the first at the target size.
        fusion: "mean", "max" (starting from zeros) or "uniqueness" (weighted mean).

    Returns:
        float32 map of `maps[0]`'s shape.
    """
    h, w = maps[0].shape

    def resized(m: np.ndarray) -> np.ndarray:
        return m if m.shape == (h, w) else cv2.resize(m, (w, h), interpolation=cv2.INTER_CUBIC)

    fused = np.zeros((h, w), np.float32)
    if fusion == "mean":
        for m in maps:
            fused += resized(m)
        fused /= np.float32(len(maps))
    elif fusion == "max":
        for m in maps:
            np.maximum(fused, resized(m), out=fused)
    else:
        total = np.float32(0.0)  # float accumulation as the C++
        for m in maps:
            wgt = uniqueness_weight(m)
            if wgt > 0:
                total = np.float32(total + np.float32(wgt))
                fused += resized(m * np.float32(wgt))
        if total > 0:
            fused /= np.float32(total)
    return fused


def _fused_fast_mean(planes: list[np.ndarray], config: SaliencyConfig) -> np.ndarray:
    # mean(mean(on), mean(off)) per plane, mean over planes: all linear, and on + off = |c - s|,
    # so the saliency is sum over octaves of upsample(sum |c - s|) / (planes * 2 * maps).
    sigmas = _surround_sigmas(config)
    levels: list[np.ndarray] = []
    for plane in planes:
        for o, octave in enumerate(center_pyramid(plane, config, mode="fast")):
            for s, center in enumerate(octave):
                d = cv2.absdiff(center, _surround(center, sigmas[s], config, "fast"))
                if o == len(levels):
                    levels.append(d)
                else:
                    levels[o] = cv2.add(levels[o], d)
    h, w = levels[0].shape
    total = levels[0]
    for level in levels[1:]:
        total = cv2.add(total, cv2.resize(level, (w, h), interpolation=cv2.INTER_CUBIC))
    return total * np.float32(1.0 / (len(planes) * 2 * len(levels) * config.n_scales))


_NO_CONTRAST = 1e-6
"""A fused map whose range is below this holds only float32 rounding noise (planes are in
[0, 1]; blurring a constant plane leaves about 1e-7): normalising it would amplify noise."""


def _min_max(x: np.ndarray) -> np.ndarray:
    mi, ma = float(x.min()), float(x.max())
    if not ma - mi > _NO_CONTRAST:  # no contrast anywhere (e.g. a uniform image): all zeros
        return np.zeros_like(x, dtype=np.float32)
    return ((x - np.float32(mi)) / np.float32(ma - mi)).astype(np.float32)


def saliency_map(
    image: np.ndarray, *, config: SaliencyConfig = PRESETS["default"], mode: Mode = "exact"
) -> np.ndarray:
    """VOCUS2 bottom-up saliency of an image.

    Args:
        image: (H, W, 3) uint8 RGB; grey (H, W) and RGBA (H, W, 4) are accepted (see `as_rgb`).
        config: the model's options (`PRESETS["coffee"]` for cluttered tabletop scenes).
        mode: "exact" (the reference algorithm) or "fast" (approximate large blurs; Pearson
            r >= 0.99 with the reference on its images).

    Returns:
        (H, W) float32 saliency, min-max normalised to [0, 1] when `config.normalize`; an image
        without any contrast (e.g. uniform) gives all zeros.

    Raises:
        ValueError: bad image dtype/shape, unknown mode, image too small for `start_layer`.
    """
    if mode not in MODES:
        raise ValueError(f"mode must be exact or fast, got {mode!r}")
    rgb = as_rgb(image)
    planes = colour_planes(rgb, config.colour_space)
    if mode == "fast" and config.fuse_feature == "mean" and config.fuse_conspicuity == "mean":
        sal = _fused_fast_mean(planes, config)
    else:
        conspicuities = []
        for plane in planes:
            on_off, off_on = contrast_maps(plane, config, mode=mode)
            features = [fuse(on_off, config.fuse_feature), fuse(off_on, config.fuse_feature)]
            conspicuities.append(fuse(features, config.fuse_conspicuity))
        sal = fuse(conspicuities, config.fuse_conspicuity)
    if config.normalize:
        sal = _min_max(sal)
    h, w = rgb.shape[:2]
    if sal.shape != (h, w):  # start_layer > 0
        sal = cv2.resize(sal, (w, h), interpolation=cv2.INTER_CUBIC)
        if config.normalize:  # cubic overshoot would leave [0, 1]
            sal = np.clip(sal, 0.0, 1.0)
    if config.center_bias > 0:
        sal = add_center_bias(sal, lam=config.center_bias, normalize=config.normalize)
    return sal


def add_center_bias(saliency: np.ndarray, *, lam: float, normalize: bool = True) -> np.ndarray:
    """Weight a saliency map by exp(-lam * d^2), d = distance in pixels from (rows//2, cols//2).

    Returns:
        new (H, W) float32 map, min-max normalised again if `normalize`.
    """
    h, w = saliency.shape
    rr, cc = np.ogrid[:h, :w]
    d2 = ((rr - h // 2) ** 2 + (cc - w // 2) ** 2).astype(np.float32)
    out = (saliency * np.exp(np.float32(-lam) * d2)).astype(np.float32)
    return _min_max(out) if normalize else out


# ---------------------------------------------------------------------------------------------
# regions


@dataclass(frozen=True, eq=False)
class SalientRegion:
    """One salient region.

    Attributes:
        mask: (H, W) bool, the 8-connected region grown from the peak.
        peak: (x, y) of the maximum the region grew from.
        peak_value: saliency at the peak (of the map after earlier inhibitions).
        roi: bounding box (x, y, w, h) of `mask`, the paper's rectangle.
        area: pixels in `mask`.
    """

    mask: np.ndarray
    peak: tuple[int, int]
    peak_value: float
    roi: tuple[int, int, int, int]
    area: int


def _check_map(saliency: np.ndarray) -> np.ndarray:
    saliency = np.asarray(saliency)
    if saliency.ndim != 2 or saliency.size == 0:
        raise ValueError(f"saliency must be a non-empty (H, W) map, got shape {saliency.shape}")
    if not np.issubdtype(saliency.dtype, np.floating):
        raise ValueError(f"saliency must be floating point, got {saliency.dtype}")
    if not np.isfinite(saliency).all():
        raise ValueError("saliency contains NaN or infinite values")
    return saliency


def grow_region(saliency: np.ndarray, seed: tuple[int, int], level: float) -> np.ndarray:
    """Pixels 8-connected to `seed` (x, y) through values >= `level`, as (H, W) bool."""
    x, y = seed
    _n, labels = cv2.connectedComponents((saliency >= level).astype(np.uint8), connectivity=8)
    return labels == labels[y, x]


def bounding_box(mask: np.ndarray) -> tuple[int, int, int, int]:
    """Bounding box (x, y, w, h) of the True pixels of a (H, W) bool mask.

    Raises:
        ValueError: empty mask.
    """
    ys, xs = np.nonzero(mask)
    if xs.size == 0:
        raise ValueError("mask is empty: no bounding box")
    x0, y0 = int(xs.min()), int(ys.min())
    return x0, y0, int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1


def most_salient_region(saliency: np.ndarray, *, threshold: float = 0.75) -> SalientRegion:
    """The most salient region: grown 8-connected from the global maximum over pixels >=
    `threshold` * max (the reference's `get_msr`; the first maximum in row-major order).

    Args:
        saliency: (H, W) float map.
        threshold: fraction of the maximum, in [0, 1].

    Returns:
        the region; a map that is constant gives the whole image.

    Raises:
        ValueError: bad map or threshold.
    """
    saliency = _check_map(saliency)
    if not 0.0 <= threshold <= 1.0:
        raise ValueError(f"threshold must be in [0, 1], got {threshold}")
    r, c = np.unravel_index(int(np.argmax(saliency)), saliency.shape)
    peak = saliency[r, c]
    # float32 product as in the C++ (float thresh = MSR_THRESH * ma)
    level = np.float32(threshold) * np.float32(peak)
    mask = grow_region(saliency, (int(c), int(r)), float(level))
    return SalientRegion(mask, (int(c), int(r)), float(peak), bounding_box(mask), int(mask.sum()))


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    """Intersection of two boxes (x, y, w, h) over the smaller one's area."""
    iw = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    ih = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    if iw <= 0 or ih <= 0:
        return 0.0
    return iw * ih / min(a[2] * a[3], b[2] * b[3])


def salient_regions(
    saliency: np.ndarray,
    *,
    count: int = 1,
    threshold: float = 0.75,
    inhibit_threshold: float = 0.5,
    inhibit_margin: int = 2,
    min_peak: float = 0.2,
    max_overlap: float = 0.5,
) -> list[SalientRegion]:
    """Up to `count` salient regions by inhibition of return.

    After each region, the saliency hill it sits on (8-connected to its peak over >=
    `inhibit_threshold` * peak, together with the region, dilated by `inhibit_margin` pixels) is
    set to zero, so the next region lies on another object rather than on this one's flank. A
    region that touches the inhibited area (the cut flank of a hill found before) or whose box
    overlaps an earlier ROI by more than `max_overlap` (of the smaller box, e.g. a halo ring) is
    taken for the same object: it is inhibited too but not returned.

    Args:
        saliency: (H, W) float map (not modified).
        count: most regions to return (>= 1).
        threshold: region threshold as a fraction of its peak (0.75 as VOCUS2).
        inhibit_threshold: fraction of the peak down to which the hill is inhibited.
        inhibit_margin: extra pixels inhibited around the hill.
        min_peak: stop when the next peak is below this fraction of the first one.
        max_overlap: largest overlap with an earlier ROI for a new region, in [0, 1].

    Returns:
        1 to `count` regions, most salient first (one region, the whole image, for a constant map).

    Raises:
        ValueError: bad map or options.
    """
    saliency = _check_map(saliency)
    if count < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    for name, value in (
        ("inhibit_threshold", inhibit_threshold),
        ("min_peak", min_peak),
        ("max_overlap", max_overlap),
    ):
        if not 0.0 <= value <= 1.0:
            raise ValueError(f"{name} must be in [0, 1], got {value}")
    if inhibit_margin < 0:
        raise ValueError(f"inhibit_margin must be >= 0, got {inhibit_margin}")
    work = saliency.astype(np.float32, copy=True)
    region = most_salient_region(work, threshold=threshold)
    regions = [region]
    first = region.peak_value
    kernel = np.ones((2 * inhibit_margin + 1, 2 * inhibit_margin + 1), np.uint8)
    inhibited = np.zeros(work.shape, bool)
    # each round inhibits at least the region; halo rounds are few, the cap bounds pathological maps
    for _ in range(20 * count):
        if len(regions) >= count:
            break
        level = float(np.float32(inhibit_threshold) * np.float32(region.peak_value))
        hill = grow_region(work, region.peak, level)
        inhibit = cv2.dilate((hill | region.mask).astype(np.uint8), kernel) > 0
        work[inhibit] = 0.0
        inhibited |= inhibit
        peak = float(work.max())
        if peak <= 0.0 or peak < min_peak * first:
            break
        region = most_salient_region(work, threshold=threshold)
        touches = (
            cv2.dilate(region.mask.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        ) & inhibited
        if not touches.any() and all(_overlap(region.roi, r.roi) <= max_overlap for r in regions):
            regions.append(region)
    return regions
