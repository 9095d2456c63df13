"""Ω: Eq. 1, probability-weighted Mean Shift, several ROIs, the overlay picture."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from sklearn.cluster import MeanShift

from gtd.taxonomy import GRASP_TYPES
from sim_check.vision import analysis
from sim_check.vision.analysis import (
    analyse_roi,
    best_grasp_type,
    check_probs,
    clip_roi,
    grasp_point_clusters,
    grasp_type_scores,
    overlay_figure,
    sklearn_mean_shift,
    visual_analysis,
    weighted_mean_shift,
)
from sim_check.vision.saliency import saliency_map

H, W = 60, 80


def _blob(cx: float, cy: float, sigma: float, peak: float) -> np.ndarray:
    yy, xx = np.mgrid[:H, :W]
    return (peak * np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * sigma**2))).astype(np.float32)


def test_eq1_scores_and_argmax() -> None:
    probs = np.zeros((6, H, W), np.float32)
    probs[0, :, :40] = 1.0  # large wrap: left half only
    probs[3, 10:20, 50:60] = 0.9  # pinch: a small square on the right
    probs[4, :, :] = 0.2  # precision: weak everywhere
    right = (45, 5, 20, 20)  # x 45..64, y 5..24: pinch square is 100 of 400 pixels
    scores = grasp_type_scores(probs, right)
    np.testing.assert_allclose(scores, [0.0, 0.0, 0.0, 0.9 * 100 / 400, 0.2, 0.0], rtol=1e-6)
    assert best_grasp_type(probs, right) == GRASP_TYPES.index("pinch")
    assert best_grasp_type(probs, (0, 0, 30, 60)) == GRASP_TYPES.index("large_wrap")
    # ties go to the lower index
    assert best_grasp_type(np.zeros((6, H, W), np.float32), (0, 0, 5, 5)) == 0


def test_roi_is_clipped_and_checked() -> None:
    assert clip_roi((-5, -5, 20, 20), (H, W)) == (0, 0, 15, 15)
    assert clip_roi((70, 50, 30, 30), (H, W)) == (70, 50, 10, 10)
    with pytest.raises(ValueError, match="outside"):
        clip_roi((100, 0, 5, 5), (H, W))
    with pytest.raises(ValueError, match="> 0"):
        clip_roi((0, 0, 0, 5), (H, W))
    with pytest.raises(ValueError, match=r"\(x, y, w, h\)"):
        clip_roi((0, 0, 5), (H, W))


def test_probs_are_checked() -> None:
    with pytest.raises(ValueError, match="shape"):
        check_probs(np.zeros((5, H, W), np.float32))
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        check_probs(np.full((6, H, W), 1.5, np.float32))
    with pytest.raises(ValueError, match="NaN"):
        check_probs(np.full((6, H, W), np.nan, np.float32))
    with pytest.raises(ValueError, match="floating"):
        check_probs(np.zeros((6, H, W), np.uint8))


def test_weighted_mean_shift_equals_sklearn_on_unit_weights() -> None:
    rng = np.random.default_rng(0)
    points = np.concatenate(
        [rng.normal((10, 10), 1.5, (80, 2)), rng.normal((30, 12), 1.5, (50, 2))]
    )
    centres, labels = weighted_mean_shift(points, np.ones(len(points)), bandwidth=4.0)
    ref = MeanShift(bandwidth=4.0, bin_seeding=True).fit(points)
    assert len(centres) == len(ref.cluster_centers_) == 2
    np.testing.assert_allclose(centres, ref.cluster_centers_, atol=1e-6)
    np.testing.assert_array_equal(labels, ref.labels_)


def test_weights_pull_the_mode() -> None:
    # one cluster of 3 x 3 points; the right column weighs 8x: the mode moves right
    xs, ys = np.meshgrid([0.0, 1.0, 2.0], [0.0, 1.0, 2.0])
    points = np.stack([xs.ravel(), ys.ravel()], axis=1)
    weights = np.where(points[:, 0] == 2.0, 8.0, 1.0)
    for fn in (weighted_mean_shift, sklearn_mean_shift):
        centres, labels = fn(points, weights, bandwidth=5.0)
        assert len(centres) == 1 and (labels == 0).all()
        np.testing.assert_allclose(centres[0], [(0 + 1 + 2 * 8) / 10, 1.0], atol=1e-6)


def test_heaviest_cluster_gives_the_point() -> None:
    # two blobs of the same width: the brighter one holds more probability and gives p
    probs = np.zeros((6, H, W), np.float32)
    probs[2] = np.maximum(_blob(20, 30, 3.0, 0.7), _blob(60, 30, 3.0, 0.95))
    for method in ("weighted", "sklearn"):
        omega = analyse_roi(probs, (0, 0, W, H), thresholds=0.3, bandwidth=6.0, method=method)  # type: ignore[arg-type]
        assert omega.grasp_type == "power" and omega.point_source == "mean_shift"
        clusters = omega.clusters["power"]
        assert len(clusters) == 2 and clusters[0].weight > clusters[1].weight
        assert abs(clusters[0].centre[0] - 60) < 1 and abs(clusters[0].centre[1] - 30) < 1
        assert abs(clusters[1].centre[0] - 20) < 1
        assert omega.point == (60, 30)


def test_more_pixels_beat_brighter_pixels_when_they_hold_more_probability() -> None:
    prob = np.zeros((H, W), np.float32)
    prob[10:30, 5:25] = 0.6  # 400 px * 0.6 = 240
    prob[40:50, 60:70] = 1.0  # 100 px * 1.0 = 100
    clusters = grasp_point_clusters(prob, (0, 0, W, H), threshold=0.5, bandwidth=8.0)
    assert clusters[0].weight == pytest.approx(240.0, rel=1e-6)
    assert clusters[1].weight == pytest.approx(100.0, rel=1e-6)
    assert 5 <= clusters[0].point[0] < 25 and 10 <= clusters[0].point[1] < 30


def test_the_point_of_a_tall_uniform_region_survives_a_blur(monkeypatch) -> None:
    # a tall can seen from the side: a uniform 15 x 120 px band. With scikit-learn's quantile 0.3
    # it splits into 4 Mean Shift modes of nearly equal weight and p jumps between them when the
    # edges soften by a pixel; with BANDWIDTH_QUANTILE (0.5) it stays put
    prob = np.zeros((160, 100), np.float32)
    prob[20:140, 30:45] = 1.0
    roi = (0, 0, 100, 160)

    def moves() -> list[float]:
        p0 = grasp_point_clusters(prob, roi)[0].point
        out = []
        for sigma in (1.0, 2.0):
            p1 = grasp_point_clusters(cv2.GaussianBlur(prob, (0, 0), sigma), roi)[0].point
            out.append(float(np.hypot(p0[0] - p1[0], p0[1] - p1[1])))
        return out

    assert max(moves()) <= 3
    monkeypatch.setattr(analysis, "BANDWIDTH_QUANTILE", 0.3)
    assert max(moves()) > 10


def test_point_lies_on_the_predicted_pixels() -> None:
    # a ring: its mode is the empty centre, the point must be a ring pixel
    yy, xx = np.mgrid[:H, :W]
    r = np.hypot(xx - 40, yy - 30)
    prob = ((r > 10) & (r < 13)).astype(np.float32)
    (cluster,) = grasp_point_clusters(prob, (0, 0, W, H), bandwidth=40.0)
    assert abs(cluster.centre[0] - 40) < 1 and abs(cluster.centre[1] - 30) < 1
    assert prob[cluster.point[1], cluster.point[0]] == 1.0


def test_only_the_roi_counts() -> None:
    probs = np.zeros((6, H, W), np.float32)
    probs[1] = _blob(10, 10, 3, 0.9)
    probs[5] = _blob(60, 45, 3, 0.9)
    omega = analyse_roi(probs, (45, 30, 30, 30))
    assert omega.grasp_type == "tripod"
    assert 45 <= omega.point[0] < 75 and 30 <= omega.point[1] < 60


def test_weak_maps_and_empty_maps_have_defined_points() -> None:
    probs = np.zeros((6, H, W), np.float32)
    probs[4] = _blob(30, 20, 4, 0.3)  # below the 0.5 threshold everywhere
    omega = analyse_roi(probs, (10, 5, 40, 30))
    assert omega.grasp_type == "precision" and omega.point_source == "mean_shift"
    assert abs(omega.point[0] - 30) <= 2 and abs(omega.point[1] - 20) <= 2
    empty = analyse_roi(np.zeros((6, H, W), np.float32), (10, 5, 40, 30), all_types=True)
    assert empty.point_source == "roi_centre" and empty.point == (30, 20)
    assert all(c == () for c in empty.clusters.values()) and len(empty.clusters) == 6


def test_inputs_not_modified_and_dict_is_json_safe() -> None:
    import json

    probs = np.zeros((6, H, W), np.float32)
    probs[0] = _blob(40, 30, 5, 0.8)
    before = probs.copy()
    omega = analyse_roi(probs, (20, 10, 40, 40), all_types=True)
    np.testing.assert_array_equal(probs, before)
    data = json.loads(json.dumps(omega.to_dict()))
    assert data["grasp_type"] == "large_wrap" and set(data["scores"]) == set(GRASP_TYPES)
    assert data["roi"] == [20, 10, 40, 40] and len(data["clusters"]) == 6


def _scene() -> tuple[np.ndarray, np.ndarray]:
    image = np.full((H, W, 3), 100, np.uint8)
    image[10:22, 10:22] = (250, 250, 250)
    image[38:50, 55:67] = (20, 20, 240)
    probs = np.zeros((6, H, W), np.float32)
    probs[0, 10:22, 10:22] = 0.9  # the white object: large wrap
    probs[3, 38:50, 55:67] = 0.8  # the blue object: pinch
    return image, probs


def test_visual_analysis_several_rois() -> None:
    image, probs = _scene()
    omegas, regions, sal = visual_analysis(image, probs, count=2, mode="exact")
    assert sal.shape == (H, W) and len(omegas) == len(regions) == 2
    assert {o.grasp_type for o in omegas} == {"large_wrap", "pinch"}
    for o, r in zip(omegas, regions, strict=True):
        assert o.roi == r.roi
        x, y, w, h = o.roi
        assert x <= o.point[0] < x + w and y <= o.point[1] < y + h
    with pytest.raises(ValueError, match="image is"):
        visual_analysis(image[:30], probs)


def test_overlay_figure() -> None:
    image, probs = _scene()
    before = image.copy()
    sal = saliency_map(image)
    omegas, regions, _ = visual_analysis(image, probs, count=2, saliency=sal, all_types=True)
    fig = overlay_figure(image, sal, probs=probs, omegas=omegas, panel_width=160)
    ph = 22 + round(H * 160 / W)
    assert fig.dtype == np.uint8 and fig.shape == (2 * ph + 4, 4 * 160 + 3 * 4, 3)
    np.testing.assert_array_equal(image, before)
    only = overlay_figure(image, sal, rois=[r.roi for r in regions], panel_width=160)
    assert only.shape == (ph, 2 * 160 + 4, 3)
    # the ROI rectangle is drawn on the input panel
    assert (only[22:, :160] == (255, 255, 0)).all(axis=2).any()
    with pytest.raises(ValueError, match="saliency is"):
        overlay_figure(image, sal[:10])


def test_part_mask_grows_a_roi_clipped_region_to_its_whole_components_only():
    mask = np.zeros((8, 12), dtype=bool)
    mask[1:4, 1:6] = True  # the part the ROI cuts
    mask[5:7, 8:11] = True  # another part, untouched by the region
    region = np.zeros_like(mask)
    region[3, 4:6] = True
    before = region.copy()
    part = analysis.part_mask(mask, region)
    assert part[1:4, 1:6].all() and not part[5:7, 8:11].any()
    assert part.sum() == 15 and np.array_equal(region, before)
    assert not analysis.part_mask(mask, np.zeros_like(mask)).any()


def test_omegas_region_follows_the_rule_its_point_was_clustered_by():
    """A weak map (max 0.3 under a 0.5 threshold) counts where it is >= half its ROI maximum:
    the region Ω hands the planner holds p, and the part runs on past the ROI's edge."""
    probs = np.zeros((6, 20, 30), dtype=np.float32)
    probs[2, 5:15, 4:26] = 0.3  # one bar, cut by the ROI at column 15
    probs[2, 0, 0] = 0.1  # below half the ROI's maximum: not high
    omega = analysis.analyse_roi(probs, (0, 0, 15, 20), thresholds=0.5)
    assert omega.grasp_type == GRASP_TYPES[2] and omega.point_source == "mean_shift"
    assert omega.region is not None and omega.part is not None
    x, y = omega.point
    assert omega.region[y, x]
    assert omega.region.sum() == 10 * 11 and not omega.region[:, 15:].any()
    assert omega.part.sum() == 10 * 22 and not omega.part[0, 0]
    empty = analysis.analyse_roi(np.zeros_like(probs), (0, 0, 15, 20))
    assert empty.point_source == "roi_centre"
    assert empty.region is not None and not empty.region.any() and not empty.part.any()


def test_alternatives_are_the_next_types_predicted_in_the_roi_best_first() -> None:
    """After s*: the types with some ROI pixel above their threshold, in Eq. 1's order, each
    with its own p on its own region; a type high only outside the ROI, or weak inside it, is
    not one; `limit` caps them."""
    from sim_check.vision.analysis import alternatives

    probs = np.zeros((6, H, W), np.float32)
    probs[0, 10:40, 10:40] = 0.9  # s*: the most probability in the ROI
    probs[3, 10:20, 30:40] = 0.8  # second
    probs[5, 35:40, 12:17] = 0.9  # third
    probs[1, 10:40, 60:75] = 0.9  # high, but outside the ROI
    probs[2, 10:40, 10:40] = 0.3  # inside, below its threshold
    roi = (5, 5, 45, 45)
    omega = analyse_roi(probs, roi)
    assert omega.grasp_type == GRASP_TYPES[0]
    alts = alternatives(probs, omega)
    assert [a.grasp_type for a in alts] == [GRASP_TYPES[3], GRASP_TYPES[5]]
    for a in alts:
        assert a.roi == omega.roi and a.region is not None
        assert a.region[a.point[1], a.point[0]]
        assert a.scores == omega.scores
    assert [a.grasp_type for a in alternatives(probs, omega, limit=1)] == [GRASP_TYPES[3]]
    # a lower threshold for the weak type makes it predicted; it ranks by its score
    low = alternatives(probs, omega, thresholds=[0.5, 0.5, 0.2, 0.5, 0.5, 0.5], limit=3)
    assert [a.grasp_type for a in low] == [GRASP_TYPES[2], GRASP_TYPES[3], GRASP_TYPES[5]]
    with pytest.raises(ValueError, match="unknown grasp type"):
        analyse_roi(probs, roi, grasp_type="fist")
