"""VOCUS2: parity with the authors' C++ outputs, the fast mode's agreement, regions, edge cases."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from sim_check.vision.saliency import (
    PRESETS,
    SaliencyConfig,
    as_rgb,
    bounding_box,
    colour_planes,
    fuse,
    most_salient_region,
    preset,
    saliency_map,
    salient_regions,
    uniqueness_weight,
)

REF = Path(__file__).resolve().parents[4] / "shared" / "reference" / "vocus2"
NAMES = sorted(p.stem for p in (REF / "images").glob("*.png")) if REF.is_dir() else []
CONFIGS = {"default": "default", "coffee_cfg": "coffee"}  # reference folder -> our preset
needs_ref = pytest.mark.skipif(
    not NAMES, reason=f"VOCUS2 reference data not found at {REF} (shared/ beside the repository)"
)
CASES = [(folder, name) for folder in CONFIGS for name in NAMES] or [("default", "none")]


def _image(name: str) -> np.ndarray:
    return cv2.cvtColor(cv2.imread(str(REF / "images" / f"{name}.png")), cv2.COLOR_BGR2RGB)


def _iou(a: np.ndarray, b: np.ndarray) -> float:
    return float((a & b).sum() / (a | b).sum())


def _box_iou(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    iw = max(0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    ih = max(0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = iw * ih
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


@needs_ref
def test_reference_has_both_configurations() -> None:
    assert len(NAMES) >= 5
    for folder in CONFIGS:
        for name in NAMES:
            assert (REF / folder / f"{name}_saliency.npy").is_file()
            assert (REF / folder / f"{name}_msr.png").is_file()


@needs_ref
@pytest.mark.parametrize(("folder", "name"), CASES)
def test_exact_matches_reference(folder: str, name: str) -> None:
    image = _image(name)
    ref = np.load(REF / folder / f"{name}_saliency.npy")
    sal = saliency_map(image, config=preset(CONFIGS[folder]), mode="exact")
    assert sal.dtype == np.float32 and sal.shape == ref.shape
    assert float(np.abs(sal - ref).max()) <= 1e-4

    ref_mask = cv2.imread(str(REF / folder / f"{name}_msr.png"), cv2.IMREAD_GRAYSCALE) > 0
    region = most_salient_region(sal)
    assert _iou(region.mask, ref_mask) >= 0.99
    assert _box_iou(region.roi, bounding_box(ref_mask)) >= 0.99
    info = json.loads((REF / "msr_info.json").read_text())[folder][name]
    assert list(region.peak) == info["argmax_xy"]
    assert abs(region.area - info["msr_pixels"]) <= 0.01 * info["msr_pixels"]


@needs_ref
@pytest.mark.parametrize(("folder", "name"), CASES)
def test_fast_agrees_with_reference(folder: str, name: str) -> None:
    ref = np.load(REF / folder / f"{name}_saliency.npy")
    sal = saliency_map(_image(name), config=preset(CONFIGS[folder]), mode="fast")
    assert sal.dtype == np.float32 and sal.shape == ref.shape
    assert sal.min() == 0.0 and sal.max() == 1.0
    assert float(np.corrcoef(sal.ravel(), ref.ravel())[0, 1]) >= 0.99


def test_fast_differs_from_exact_but_little() -> None:
    rng = np.random.default_rng(3)
    image = cv2.GaussianBlur(rng.integers(0, 256, (96, 128, 3), dtype=np.uint8), (0, 0), 2)
    image[30:60, 40:70] = (250, 30, 30)
    exact = saliency_map(image, mode="exact")
    fast = saliency_map(image, mode="fast")
    assert not np.array_equal(exact, fast)
    assert np.corrcoef(exact.ravel(), fast.ravel())[0, 1] >= 0.99


def test_colour_planes_codi() -> None:
    image = np.array([[[255, 0, 0], [0, 0, 255], [90, 120, 30]]], np.uint8)
    i, rg, by = colour_planes(image, "codi")
    np.testing.assert_allclose(i[0], [1 / 3, 1 / 3, 240 / 765], rtol=1e-6)
    np.testing.assert_allclose(rg[0], [1.0, 0.0, -30 / 255], rtol=1e-6)
    np.testing.assert_allclose(by[0], [-0.5, 1.0, (30 - 105) / 255], rtol=1e-6)


def test_input_not_modified_and_types() -> None:
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (40, 50, 3), dtype=np.uint8)
    before = image.copy()
    for mode in ("exact", "fast"):
        sal = saliency_map(image, mode=mode)
        assert sal.shape == (40, 50) and sal.dtype == np.float32
        assert np.isfinite(sal).all() and sal.min() == 0.0 and sal.max() == 1.0
    np.testing.assert_array_equal(image, before)


def test_grey_and_rgba_equal_rgb() -> None:
    rng = np.random.default_rng(1)
    grey = rng.integers(0, 256, (33, 47), dtype=np.uint8)
    rgb = np.repeat(grey[:, :, None], 3, axis=2)
    np.testing.assert_array_equal(saliency_map(grey), saliency_map(rgb))
    np.testing.assert_array_equal(saliency_map(grey[:, :, None]), saliency_map(rgb))
    colour = rng.integers(0, 256, (33, 47, 3), dtype=np.uint8)
    rgba = np.concatenate([colour, rng.integers(0, 256, (33, 47, 1), dtype=np.uint8)], axis=2)
    np.testing.assert_array_equal(saliency_map(rgba), saliency_map(colour))


@pytest.mark.parametrize(
    "shape", [(1, 1), (1, 7), (2, 2), (3, 5), (7, 3), (17, 9), (31, 33), (63, 65)]
)
@pytest.mark.parametrize("mode", ["exact", "fast"])
def test_odd_and_tiny_sizes(shape: tuple[int, int], mode: str) -> None:
    rng = np.random.default_rng(sum(shape))
    image = rng.integers(0, 256, (*shape, 3), dtype=np.uint8)
    for name in PRESETS:
        sal = saliency_map(image, config=preset(name), mode=mode)  # type: ignore[arg-type]
        assert sal.shape == shape and sal.dtype == np.float32 and np.isfinite(sal).all()
        assert sal.min() >= 0.0 and sal.max() <= 1.0
        region = most_salient_region(sal)
        x, y, w, h = region.roi
        assert x >= 0 and y >= 0 and x + w <= shape[1] and y + h <= shape[0]


@pytest.mark.parametrize("value", [0, 77, 255])
@pytest.mark.parametrize("mode", ["exact", "fast"])
def test_uniform_image_gives_zeros_and_whole_roi(value: int, mode: str) -> None:
    image = np.full((24, 36, 3), value, np.uint8)
    sal = saliency_map(image, mode=mode)  # type: ignore[arg-type]
    np.testing.assert_array_equal(sal, np.zeros((24, 36), np.float32))
    assert most_salient_region(sal).roi == (0, 0, 36, 24)
    assert len(salient_regions(sal, count=3)) == 1


def test_bad_inputs_are_clear_errors() -> None:
    with pytest.raises(ValueError, match="uint8"):
        saliency_map(np.zeros((8, 8, 3), np.float32))
    with pytest.raises(ValueError, match="shape"):
        saliency_map(np.zeros((8, 8, 2), np.uint8))
    with pytest.raises(ValueError, match="empty"):
        saliency_map(np.zeros((0, 8, 3), np.uint8))
    with pytest.raises(ValueError, match="mode"):
        saliency_map(np.zeros((8, 8, 3), np.uint8), mode="slow")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="too small"):
        saliency_map(np.zeros((3, 3, 3), np.uint8), config=SaliencyConfig(start_layer=2))
    with pytest.raises(ValueError, match="NaN"):
        most_salient_region(np.array([[0.0, np.nan]], np.float32))
    with pytest.raises(ValueError, match="threshold"):
        most_salient_region(np.zeros((2, 2), np.float32), threshold=1.5)


def test_config_is_frozen_validated_and_has_coffee() -> None:
    coffee = preset("coffee")
    assert (coffee.center_sigma, coffee.surround_sigma) == (2.0, 6.0)
    assert PRESETS["default"] == SaliencyConfig()
    assert SaliencyConfig().center_bias == 0.0  # centre bias off by default
    with pytest.raises(dataclasses.FrozenInstanceError):
        coffee.center_sigma = 3.0  # type: ignore[misc]
    with pytest.raises(ValueError, match="surround_sigma"):
        SaliencyConfig(center_sigma=5, surround_sigma=4)
    with pytest.raises(ValueError, match="colour_space"):
        SaliencyConfig(colour_space="hsv")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="preset"):
        preset("kitchen")
    cfg = SaliencyConfig.from_dict({"preset": "coffee", "n_scales": 3})
    assert (cfg.center_sigma, cfg.n_scales) == (2.0, 3)
    assert SaliencyConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(ValueError, match="unknown key"):
        SaliencyConfig.from_dict({"centre_sigma": 2})


@pytest.mark.parametrize(
    "config",
    [
        SaliencyConfig(colour_space="lab"),
        SaliencyConfig(colour_space="opponent"),
        SaliencyConfig(fuse_feature="max", fuse_conspicuity="max"),
        SaliencyConfig(fuse_feature="uniqueness", fuse_conspicuity="uniqueness"),
        SaliencyConfig(start_layer=1, n_scales=3),
        SaliencyConfig(center_bias=1e-3),
    ],
)
@pytest.mark.parametrize("mode", ["exact", "fast"])
def test_options_find_the_object(config: SaliencyConfig, mode: str) -> None:
    image = np.full((64, 96, 3), 120, np.uint8)
    image[30:42, 50:62] = (230, 20, 20)  # a red square off-centre
    sal = saliency_map(image, config=config, mode=mode)  # type: ignore[arg-type]
    assert sal.shape == (64, 96) and sal.min() >= 0.0 and sal.max() <= 1.0
    x, y = most_salient_region(sal).peak
    assert 44 <= x <= 68 and 24 <= y <= 48


def test_center_bias_prefers_the_centre() -> None:
    image = np.full((60, 120, 3), 128, np.uint8)
    image[25:35, 5:15] = 255  # near the left border
    image[25:35, 55:65] = 250  # at the centre, slightly weaker
    x_plain = most_salient_region(saliency_map(image)).peak[0]
    x_bias = most_salient_region(saliency_map(image, config=SaliencyConfig(center_bias=2e-3))).peak[
        0
    ]
    assert x_plain < 30 and 45 <= x_bias <= 75


def test_max_fusion_and_mean_fusion() -> None:
    a = np.array([[0.0, 1.0], [2.0, 3.0]], np.float32)
    b = np.array([[4.0]], np.float32)  # upsampled (cubic) to a constant 4
    np.testing.assert_allclose(fuse([a, b], "mean"), (a + 4) / 2)
    np.testing.assert_allclose(fuse([a, b], "max"), np.full((2, 2), 4.0))


def _uniqueness_bruteforce(img: np.ndarray, t: float = 0.5) -> float:
    """Line-by-line port of VOCUS2::compute_uniqueness_weight (C++)."""
    ma = float(img.max())
    if ma < 0.05:
        return 0.0
    rows, cols = img.shape
    mask = img <= np.float32(ma * t)
    n_max = 0

    def nbrs(r: int, c: int) -> list[tuple[int, int]]:
        return [
            (r + dr, c + dc)
            for dr in (-1, 0, 1)
            for dc in (-1, 0, 1)
            if (dr or dc) and 0 <= r + dr < rows and 0 <= c + dc < cols
        ]

    for r in range(rows):
        for c in range(cols):
            if mask[r, c]:
                continue
            val = img[r, c]
            lower = [p for p in nbrs(r, c) if img[p] < val]
            greater = [p for p in nbrs(r, c) if img[p] > val]
            equal = [p for p in nbrs(r, c) if img[p] == val]
            if not equal:
                mask[r, c] = True
                for p in lower:
                    mask[p] = True
                if not greater:
                    n_max += 1
                continue
            considered = np.zeros_like(mask)
            for p in lower + equal + greater + [(r, c)]:
                considered[p] = True
            pos = 0
            while pos < len(equal):
                for p in nbrs(*equal[pos]):
                    if considered[p]:
                        continue
                    (lower if img[p] < val else greater if img[p] > val else equal).append(p)
                    considered[p] = True
                pos += 1
            for p in lower + equal + [(r, c)]:
                mask[p] = True
            if not greater:
                n_max += 1
    return 0.0 if n_max == 0 else 1.0 / np.sqrt(n_max)


@pytest.mark.parametrize("seed", range(6))
def test_uniqueness_weight_matches_the_reference_algorithm(seed: int) -> None:
    rng = np.random.default_rng(seed)
    # few levels, so there are plateaus, touching plateaus and ridges
    img = (rng.integers(0, 5, (14, 17)) / 4).astype(np.float32)
    if seed == 0:
        img[:] = 0.01  # below 0.05: weight 0
    assert uniqueness_weight(img) == pytest.approx(_uniqueness_bruteforce(img))


def test_most_salient_region_is_8_connected_and_inclusive() -> None:
    sal = np.zeros((6, 6), np.float32)
    sal[1, 1] = 1.0
    sal[2, 2] = 0.75  # diagonal neighbour, exactly at the threshold: inside
    sal[3, 3] = 0.8
    sal[1, 4] = 0.9  # above the threshold but not connected
    sal[4, 1] = 0.7  # connected through nothing and below
    region = most_salient_region(sal)
    assert region.peak == (1, 1) and region.peak_value == 1.0
    assert {tuple(p) for p in np.argwhere(region.mask)} == {(1, 1), (2, 2), (3, 3)}
    assert region.roi == (1, 1, 3, 3) and region.area == 3


def test_salient_regions_by_inhibition_of_return() -> None:
    image = np.full((90, 160, 3), 110, np.uint8)
    image[20:35, 20:35] = (240, 240, 240)
    image[55:70, 110:125] = (20, 200, 30)
    sal = saliency_map(image)
    before = sal.copy()
    regions = salient_regions(sal, count=4)
    np.testing.assert_array_equal(sal, before)
    assert len(regions) == 2  # the halos overlap the objects' boxes and are not new objects
    centres = sorted((r.roi[0] + r.roi[2] // 2, r.roi[1] + r.roi[3] // 2) for r in regions)
    assert 15 <= centres[0][0] <= 40 and 15 <= centres[0][1] <= 40
    assert 105 <= centres[1][0] <= 130 and 50 <= centres[1][1] <= 75
    assert regions[0].peak_value >= regions[1].peak_value
    assert salient_regions(sal, count=1)[0].roi == most_salient_region(sal).roi
    assert len(salient_regions(sal, count=4, min_peak=1.0)) == 1
    with pytest.raises(ValueError, match="count"):
        salient_regions(sal, count=0)


def test_as_rgb_returns_input_unchanged() -> None:
    image = np.zeros((4, 5, 3), np.uint8)
    assert as_rgb(image) is image
