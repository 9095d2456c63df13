"""Tests for gtd.taxonomy: one ordered definition of the six grasp types."""

import numpy as np
import pytest

from gtd.taxonomy import (
    COLOURS,
    GRASP_TYPES,
    IGNORE_BIT,
    NUM_CLASSES,
    TAXONOMY,
    Family,
    class_index,
)


def test_order_is_the_design_order():
    # the order is the bit order of mask PNGs and the channel order of every model: never change it
    assert GRASP_TYPES == ("large_wrap", "small_wrap", "power", "pinch", "precision", "tripod")
    assert NUM_CLASSES == 6
    assert [t.index for t in TAXONOMY] == list(range(6))
    assert IGNORE_BIT == 7
    assert IGNORE_BIT >= NUM_CLASSES


def test_class_index_of_every_name():
    for k, name in enumerate(GRASP_TYPES):
        assert class_index(name) == k


def test_class_index_unknown_name_lists_the_valid_ones():
    with pytest.raises(ValueError, match="unknown grasp type 'mug'") as info:
        class_index("mug")
    for name in GRASP_TYPES:
        assert name in str(info.value)


def test_families_and_fingers():
    family = {t.name: t.family for t in TAXONOMY}
    assert [family[n] for n in GRASP_TYPES[:3]] == [Family.POWER] * 3
    assert [family[n] for n in GRASP_TYPES[3:]] == [Family.PRECISION] * 3
    fingers = {t.name: set(t.fingers) for t in TAXONOMY}
    all_five = {"thumb", "index", "middle", "ring", "little"}
    for name in ("large_wrap", "small_wrap", "power"):
        assert fingers[name] == all_five
    assert fingers["pinch"] == {"thumb", "index"}
    assert fingers["tripod"] == {"thumb", "index", "middle"}
    assert {"thumb", "index", "middle"} < fingers["precision"] <= all_five
    assert all(t.description for t in TAXONOMY)


def test_colours_one_distinct_rgb_row_per_type():
    assert COLOURS.shape == (NUM_CLASSES, 3)
    assert COLOURS.dtype == np.uint8
    assert len({tuple(c) for c in COLOURS.tolist()}) == NUM_CLASSES
    assert [tuple(c) for c in COLOURS.tolist()] == [t.colour for t in TAXONOMY]


def test_grasp_type_is_frozen():
    with pytest.raises(AttributeError):
        TAXONOMY[0].name = "other"  # type: ignore[misc]
