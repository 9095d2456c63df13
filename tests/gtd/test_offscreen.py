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


def test_a_model_can_be_built_after_a_render(tmp_path) -> None:
    """Mesa's software GL loads LLVM with its context; torch's triton, loaded after it, crashed
    the process. In a subprocess, so that a crash fails the test rather than pytest."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    script = tmp_path / "render_then_model.py"
    script.write_text(
        "import mujoco\n"
        "from gtd.offscreen import OffscreenRenderer\n"
        "m = mujoco.MjModel.from_xml_string(\n"
        "    \"<mujoco><worldbody><geom type='sphere' size='0.1'/></worldbody></mujoco>\")\n"
        "with OffscreenRenderer(m, width=32, height=24):\n"
        "    pass\n"
        "import models\n"
        "models.build_model('lraspp_mobilenet_v3')\n"
        "print('built')\n"
    )
    root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": str(root)}
    done = subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=300
    )
    assert done.returncode == 0 and "built" in done.stdout, done.stderr[-2000:]
