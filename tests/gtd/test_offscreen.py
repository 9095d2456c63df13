"""Tests for gtd.offscreen: backend choice and its error message, grasp-type masks from geom ids."""

import numpy as np
import pytest

from gtd.offscreen import SYSTEM_PACKAGES, RenderError, choose_backend, masks_from_geom_ids
from gtd.taxonomy import NUM_CLASSES


def test_backend_choice_falls_back_and_explains_failure():
    assert (
        choose_backend(["egl", "osmesa"], probe=lambda b: None if b == "osmesa" else "no display")
        == "osmesa"
    )
    with pytest.raises(RenderError) as err:
        choose_backend(["egl", "osmesa"], probe=lambda b: f"{b} missing")
    message = str(err.value)
    assert "egl: egl missing" in message and "osmesa: osmesa missing" in message
    for pkg in SYSTEM_PACKAGES.values():
        assert pkg in message


def test_masks_from_geom_ids_on_a_hand_made_image():
    ids = np.array([[-1, 0, 1], [2, 2, -1]])
    bits = np.array([0b000001, 0b101000, 0], np.uint8)
    masks = masks_from_geom_ids(ids, bits)
    assert masks.shape == (NUM_CLASSES, 2, 3)
    np.testing.assert_array_equal(masks[0], [[0, 1, 0], [0, 0, 0]])
    np.testing.assert_array_equal(masks[3], [[0, 0, 1], [0, 0, 0]])
    np.testing.assert_array_equal(masks[5], [[0, 0, 1], [0, 0, 0]])
    assert masks.sum() == 3
    np.testing.assert_array_equal(ids, [[-1, 0, 1], [2, 2, -1]])  # input untouched
