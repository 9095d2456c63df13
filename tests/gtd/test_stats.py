"""Tests for gtd.stats on a hand-made dataset with counts worked out by hand."""

import numpy as np
import pytest

from gtd.dataset import create_dataset, write_sample, write_splits
from gtd.labelme import doc_from_polygons
from gtd.stats import dataset_stats, pos_weight
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, class_index


def _rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


@pytest.fixture
def hand_made(tmp_path):
    create_dataset(tmp_path)
    image = np.zeros((10, 10, 3), np.uint8)
    # a: large_wrap 5x5 = 25 px; pinch 4x4 = 16 px overlapping it by 2x2, plus pinch 2x2 = 4 px
    doc = doc_from_polygons(
        [
            ("large_wrap", _rect(0, 0, 4, 4)),
            ("pinch", _rect(3, 3, 6, 6)),
            ("pinch", _rect(8, 8, 9, 9)),
        ],
        image_path="",
        height=10,
        width=10,
    )
    write_sample(tmp_path, "a", image=image, labels=doc)
    # b: mask PNG only; power on 10 px of which 5 are ignored; 20 ignored px in all
    masks = np.zeros((NUM_CLASSES, 10, 10), bool)
    masks[class_index("power"), 0, :] = True
    ignore = np.zeros((10, 10), bool)
    ignore[0, 5:] = True
    ignore[5:, 0:3] = True  # 5 x 3 = 15
    write_sample(tmp_path, "b", image=image, masks=masks, ignore=ignore)
    # c: unlabelled
    write_sample(tmp_path, "c", image=image)
    write_splits(tmp_path, {"train": ["a", "c"], "test": ["b"]})
    return tmp_path


def test_counts_worked_out_by_hand(hand_made):
    stats = dataset_stats(hand_made)
    assert stats["images"] == 3
    assert stats["labelled_images"] == 2
    assert stats["pixels"] == 100 + 80
    per = stats["per_class"]
    assert list(per) == list(GRASP_TYPES)
    assert per["large_wrap"] == {"pixels": 25, "frequency": 25 / 180, "images": 1, "polygons": 1}
    assert per["pinch"] == {"pixels": 20, "frequency": 20 / 180, "images": 1, "polygons": 2}
    assert per["power"] == {"pixels": 5, "frequency": 5 / 180, "images": 1, "polygons": 0}
    for name in ("small_wrap", "precision", "tripod"):
        assert per[name] == {"pixels": 0, "frequency": 0.0, "images": 0, "polygons": 0}


def test_pos_weight(hand_made):
    stats = dataset_stats(hand_made)
    weights = pos_weight(stats)
    # negatives / positives: large_wrap 155 / 25, power 175 / 5, pinch 160 / 20; absent: the max
    assert weights == pytest.approx([6.2, 50.0, 35.0, 8.0, 50.0, 50.0])
    # power's 35 is clipped at the maximum too
    assert pos_weight(stats, max_weight=10.0) == pytest.approx([6.2, 10, 10, 8, 10, 10])


def test_stats_of_a_split(hand_made):
    train = dataset_stats(hand_made, split="train")
    assert (train["images"], train["labelled_images"], train["pixels"]) == (2, 1, 100)
    assert train["per_class"]["pinch"]["frequency"] == 0.2
    assert train["per_class"]["power"]["pixels"] == 0
    test = dataset_stats(hand_made, split="test")
    assert (test["images"], test["labelled_images"], test["pixels"]) == (1, 1, 80)


def test_empty_dataset(tmp_path):
    create_dataset(tmp_path)
    stats = dataset_stats(tmp_path)
    assert stats["images"] == 0 and stats["pixels"] == 0
    assert all(row["frequency"] == 0.0 for row in stats["per_class"].values())
    assert pos_weight(stats) == [50.0] * NUM_CLASSES
