"""What stands on the support: the largest plane a depth image shows, and the pixels before it.

On a plane, inverse depth is affine in the pixel coordinates (1/z = a x + b y + c), so the plane
is fitted without the camera's intrinsics (RANSAC, `sklearn.linear_model.RANSACRegressor`). A
pixel stands on the support when its depth lies at least `min_height` before the plane along its
ray and the plane lies before the camera there: the backdrop seen past the table's edge lies
behind the plane, or where the plane is not seen at all. `gate_saliency` keeps VOCUS2's map on
those pixels, so that the most salient region is an object rather than the table's far edge;
`roi_saliency` is the map where the ROI is looked for, as `--roi-mask` says.
"""

from __future__ import annotations

from collections.abc import Callable

import cv2
import numpy as np

from sim_check.vision.saliency import PRESETS, Mode, SaliencyConfig, saliency_map

ROI_MASKS = ("support", "none")
"""Where VOCUS2's ROI is looked for (`--roi-mask`): "support", on what stands on the support plane
(`gate_saliency`), or "none", on the whole image (the paper)."""
ROI_MASK = "support"
"""The default of `gtd-sim-check` (`sim_check.spec.SimCheckConfig.roi_mask`)."""

MIN_HEIGHT = 0.005
"""Metres a pixel's depth must lie before the support plane, along its ray (the plane fit's
inliers are within a fifth of it)."""
DILATE = 5
"""Pixels the foreground grows by, so that the saliency of an object's rim stays in."""
MIN_PIXELS = 50
"""Fewer foreground pixels than this: `gate_saliency` keeps the whole map."""


def support_plane(
    depth: np.ndarray, *, samples: int = 4000, tolerance: float = 0.001, seed: int = 0
) -> np.ndarray | None:
    """The largest plane of a depth image as (a, b, c) with 1/z = a x + b y + c (x, y pixels).

    Args:
        depth: (H, W) float32 metres; 0 or not finite: unknown.
        samples: pixels of known depth the fit draws from (evenly spaced).
        tolerance: an inlier's depth lies this many metres from the plane at the frame's median
            depth (a tolerance on inverse depth, so nearer pixels get a tighter one).
        seed: RANSAC's random seed (the same frame gives the same plane).

    Returns:
        (3,) float64, or None when fewer than 3 pixels have a depth or no plane fits.
    """
    from sklearn.linear_model import LinearRegression, RANSACRegressor

    depth = np.asarray(depth)
    if depth.ndim != 2:
        raise ValueError(f"depth must be (H, W), got shape {depth.shape}")
    ys, xs = np.nonzero(np.isfinite(depth) & (depth > 0))
    if len(xs) < 3:
        return None
    pick = np.linspace(0, len(xs) - 1, min(samples, len(xs))).astype(int)
    x, y = xs[pick].astype(np.float64), ys[pick].astype(np.float64)
    inv = 1.0 / depth[ys[pick], xs[pick]].astype(np.float64)
    # |d(1/z)| = |dz| / z^2: the tolerance in inverse depth at the median depth
    threshold = tolerance * float(np.median(inv)) ** 2
    fit = RANSACRegressor(
        LinearRegression(), residual_threshold=threshold, max_trials=200, random_state=seed
    )
    try:
        fit.fit(np.stack([x, y], axis=1), inv)
    except ValueError:  # no sample set gave a consensus
        return None
    a, b = fit.estimator_.coef_
    return np.array([a, b, fit.estimator_.intercept_], dtype=np.float64)


def on_support(
    depth: np.ndarray,
    *,
    plane: np.ndarray | None = None,
    min_height: float = MIN_HEIGHT,
    dilate: int = DILATE,
) -> np.ndarray | None:
    """(H, W) bool: the pixels that stand on the support plane (see the module's docstring),
    opened by 3 x 3 (specks of depth noise go) and dilated by `dilate` pixels.

    Args:
        depth: (H, W) float32 metres.
        plane: (a, b, c) of `support_plane` (default: fitted to `depth`).
        min_height: metres before the plane, along the ray.
        dilate: pixels the mask grows by.

    Returns:
        the mask, or None when no plane fits.
    """
    plane = support_plane(depth) if plane is None else plane
    if plane is None:
        return None
    h, w = depth.shape
    xs, ys = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    inv_plane = plane[0] * xs + plane[1] * ys + plane[2]
    with np.errstate(divide="ignore", invalid="ignore"):
        plane_depth = np.where(inv_plane > 0, 1.0 / inv_plane, np.nan)
        z = depth.astype(np.float64)
        front = (z > 0) & (z <= plane_depth - min_height)
    mask = cv2.morphologyEx(front.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    if dilate > 0:
        mask = cv2.dilate(mask, np.ones((2 * dilate + 1, 2 * dilate + 1), np.uint8))
    return mask > 0


def standing_objects(depth: np.ndarray) -> Callable[[tuple[float, float]], np.ndarray | None]:
    """`standing_object` of one depth image at any pixel: the support plane is fitted and the
    components labelled once, at the first call (a planner asks for several pixels of a frame,
    and for none with hands that never need it)."""
    labels: np.ndarray | None = None

    def at(xy: tuple[float, float]) -> np.ndarray | None:
        nonlocal labels
        if labels is None:
            mask = on_support(depth, dilate=0)
            labels = (
                np.zeros(depth.shape, np.int32)  # label 0: nothing stands there
                if mask is None
                else cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)[1]
            )
        x, y = (round(float(v)) for v in xy)
        h, w = depth.shape
        if not (0 <= x < w and 0 <= y < h) or labels[y, x] == 0:
            return None
        return labels == labels[y, x]

    return at


def standing_object(depth: np.ndarray, xy: tuple[float, float]) -> np.ndarray | None:
    """(H, W) bool: the object standing on the support at pixel `xy` (x = column, y = row), as
    depth shows it: the connected component (8-neighbours) of `on_support`'s pixels, not
    dilated, that holds `xy`; None when no plane fits or `xy` is not on such a pixel."""
    return standing_objects(depth)(xy)


def gate_saliency(saliency: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """The saliency map set to zero off what stands on the support (`on_support`); unchanged
    (a copy) when no plane fits or fewer than `MIN_PIXELS` pixels stand on it.

    Args:
        saliency: (H, W) float map.
        depth: (H, W) float32 metres of the same frame.
    """
    if saliency.shape != depth.shape:
        raise ValueError(f"saliency is {saliency.shape} but depth is {depth.shape}")
    mask = on_support(depth)
    if mask is None or int(mask.sum()) < MIN_PIXELS:
        return saliency.copy()
    return np.where(mask, saliency, 0).astype(saliency.dtype)


def roi_saliency(
    image: np.ndarray,
    depth: np.ndarray | None,
    *,
    roi_mask: str = ROI_MASK,
    config: SaliencyConfig = PRESETS["default"],
    mode: Mode = "fast",
) -> np.ndarray:
    """VOCUS2's map of an image where its ROI is looked for: with `roi_mask` "support" only on
    what `depth` shows standing on the table (`gate_saliency`), with "none" on the whole image
    (the paper).

    Raises:
        ValueError: "support" without depth.
    """
    sal = saliency_map(image, config=config, mode=mode)
    if roi_mask == "none":
        return sal
    if depth is None:
        raise ValueError("--roi-mask support needs depth (the support plane is fitted to it)")
    return gate_saliency(sal, depth)
