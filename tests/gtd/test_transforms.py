"""Tests for gtd.transforms: joint image/mask transforms for training and evaluation."""

import numpy as np
import pytest
import torch

from gtd.taxonomy import NUM_CLASSES
from gtd.transforms import (
    DEPTH_MEAN,
    DEPTH_STD,
    IMAGENET_MEAN,
    ColorJitter,
    Compose,
    RandomHorizontalFlip,
    RandomScaleCrop,
    Resize,
    ToTensor,
    default_normalization,
    eval_transforms,
    train_transforms,
)


def _sample(h=12, w=16, seed=0):
    """A sample whose depth encodes masks[0] and ignore encodes masks[3], to follow them."""
    rng = np.random.default_rng(seed)
    masks = rng.random((NUM_CLASSES, h, w)) < 0.5
    image = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
    depth = masks[0].astype(np.float32) + 1.0  # 2.0 where large_wrap, 1.0 elsewhere
    ignore = masks[3].copy()
    return {"id": "s", "image": image, "depth": depth, "masks": masks, "ignore": ignore}


def _copy(sample):
    return {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in sample.items()}


def _assert_unchanged(sample, before):
    for key, value in before.items():
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(sample[key], value)
        else:
            assert sample[key] == value


def _assert_consistent(out):
    """masks stay binary and move together with depth and ignore (nearest neighbour, same grid)."""
    assert out["masks"].dtype == bool
    assert set(np.unique(out["depth"])) <= {0.0, 1.0, 2.0}
    labelled = out["depth"] > 0  # 0 only where padded
    np.testing.assert_array_equal(out["masks"][0][labelled], out["depth"][labelled] == 2.0)
    np.testing.assert_array_equal(out["masks"][3][labelled], out["ignore"][labelled])


def test_flip_moves_everything_together():
    sample = _sample()
    before = _copy(sample)
    out = RandomHorizontalFlip(p=1.0)(sample)
    _assert_unchanged(sample, before)
    np.testing.assert_array_equal(out["image"], sample["image"][:, ::-1])
    np.testing.assert_array_equal(out["masks"], sample["masks"][:, :, ::-1])
    np.testing.assert_array_equal(out["depth"], sample["depth"][:, ::-1])
    np.testing.assert_array_equal(out["ignore"], sample["ignore"][:, ::-1])
    _assert_consistent(out)
    same = RandomHorizontalFlip(p=0.0)(sample)
    np.testing.assert_array_equal(same["image"], sample["image"])


def test_flip_is_random_with_torch_seed():
    sample = _sample()
    flips = []
    with torch.random.fork_rng():
        torch.manual_seed(0)
        for _ in range(200):
            out = RandomHorizontalFlip(p=0.5)(sample)
            flips.append(not np.array_equal(out["image"], sample["image"]))
    assert 70 < sum(flips) < 130


def test_resize_masks_by_nearest_neighbour():
    sample = _sample(4, 6)
    before = _copy(sample)
    out = Resize((8, 12))(sample)  # exactly 2x: nearest neighbour repeats every pixel
    _assert_unchanged(sample, before)
    assert out["image"].shape == (8, 12, 3) and out["image"].dtype == np.uint8
    expected = sample["masks"].repeat(2, axis=1).repeat(2, axis=2)
    np.testing.assert_array_equal(out["masks"], expected)
    np.testing.assert_array_equal(out["depth"], sample["depth"].repeat(2, 0).repeat(2, 1))
    np.testing.assert_array_equal(out["ignore"], sample["ignore"].repeat(2, 0).repeat(2, 1))
    down = Resize((3, 5))(sample)
    assert down["masks"].shape == (NUM_CLASSES, 3, 5)
    _assert_consistent(down)


@pytest.mark.parametrize("seed", range(6))
def test_scale_crop_keeps_masks_with_the_image(seed):
    sample = _sample(12, 16, seed)
    before = _copy(sample)
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        out = RandomScaleCrop((10, 14), scale=(0.5, 2.0))(sample)
    _assert_unchanged(sample, before)
    assert out["image"].shape == (10, 14, 3)
    assert out["masks"].shape == (NUM_CLASSES, 10, 14)
    assert out["depth"].shape == (10, 14) and out["ignore"].shape == (10, 14)
    _assert_consistent(out)


def test_scale_crop_is_deterministic_for_a_seed():
    sample = _sample()
    outs = []
    for _ in range(2):
        with torch.random.fork_rng():
            torch.manual_seed(7)
            outs.append(RandomScaleCrop((10, 14))(sample))
    for key in ("image", "masks", "depth", "ignore"):
        np.testing.assert_array_equal(outs[0][key], outs[1][key])


@pytest.mark.parametrize("seed", range(4))
def test_crops_of_frames_at_the_base_size_keep_the_object_scale(seed):
    """With base = the frame's own size and scale 1, a crop is a window of the frame, unresized."""
    sample = _sample(12, 16, seed)
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        out = RandomScaleCrop((6, 8), scale=(1.0, 1.0), base=(12, 16))(sample)
    assert out["image"].shape == (6, 8, 3)
    windows = [
        (r, c)
        for r in range(7)
        for c in range(9)
        if np.array_equal(sample["image"][r : r + 6, c : c + 8], out["image"])
        and np.array_equal(sample["masks"][:, r : r + 6, c : c + 8], out["masks"])
    ]
    assert windows
    # base twice the frame: the frame is doubled first, then cropped
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        big = RandomScaleCrop((6, 8), scale=(1.0, 1.0), base=(24, 32))(sample)
    doubled = sample["masks"].repeat(2, 1).repeat(2, 2)  # nearest-neighbour, as masks resize
    assert any(
        np.array_equal(doubled[:, r : r + 6, c : c + 8], big["masks"])
        for r in range(19)
        for c in range(25)
    )
    _assert_consistent(big)


def test_padding_is_marked_ignore():
    sample = _sample(16, 16)
    sample["ignore"] = np.zeros((16, 16), bool)
    sample["depth"] = np.ones((16, 16), np.float32)
    # scale 0.25 of the size that fits 32x32 (factor 2) -> factor 0.5 -> an 8x8 image, padded
    with torch.random.fork_rng():
        torch.manual_seed(0)
        out = RandomScaleCrop((32, 32), scale=(0.25, 0.25))(sample)
    assert out["image"].shape == (32, 32, 3)
    assert out["ignore"].sum() == 32 * 32 - 8 * 8
    assert not out["ignore"][:8, :8].any()  # padding goes right and bottom, the crop is at 0, 0
    assert not out["masks"][:, out["ignore"]].any()
    assert (out["image"][out["ignore"]] == 0).all()
    assert (out["depth"][out["ignore"]] == 0).all()  # padded depth is unknown
    # and without an ignore mask to start from, one is made
    sample.pop("ignore")
    with torch.random.fork_rng():
        torch.manual_seed(0)
        out = RandomScaleCrop((32, 32), scale=(0.25, 0.25))(sample)
    assert out["ignore"].dtype == bool and out["ignore"].sum() == 32 * 32 - 8 * 8


def test_colour_jitter_touches_the_image_only():
    sample = _sample()
    before = _copy(sample)
    with torch.random.fork_rng():
        torch.manual_seed(0)
        out = ColorJitter(0.8, 0.8, 0.8, 0.2)(sample)
    _assert_unchanged(sample, before)
    assert out["image"].shape == sample["image"].shape and out["image"].dtype == np.uint8
    assert not np.array_equal(out["image"], sample["image"])
    for key in ("masks", "depth", "ignore"):
        assert out[key] is sample[key]


def test_to_tensor_shapes_and_normalisation():
    sample = _sample(4, 5)
    sample["image"][0, 0] = (255, 0, 51)
    before = _copy(sample)
    out = ToTensor(mean=[0.5, 0.0, 0.2], std=[0.5, 1.0, 0.1])(sample)
    _assert_unchanged(sample, before)
    assert out["image"].shape == (3, 4, 5) and out["image"].dtype == torch.float32
    np.testing.assert_allclose(out["image"][:, 0, 0].numpy(), [1.0, 0.0, 0.0], atol=1e-6)
    assert out["masks"].shape == (NUM_CLASSES, 4, 5) and out["masks"].dtype == torch.float32
    assert set(out["masks"].unique().tolist()) <= {0.0, 1.0}
    np.testing.assert_array_equal(out["masks"].numpy() == 1.0, sample["masks"])
    assert out["ignore"].dtype == torch.bool
    np.testing.assert_array_equal(out["ignore"].numpy(), sample["ignore"])
    assert out["id"] == "s"


def test_to_tensor_with_depth_gives_four_channels():
    sample = _sample(4, 5)
    norm = default_normalization(4)
    assert len(norm["mean"]) == len(norm["std"]) == 4
    out = ToTensor(mean=norm["mean"], std=norm["std"], use_depth=True)(sample)
    assert out["image"].shape == (4, 4, 5)
    expected = (sample["depth"] - DEPTH_MEAN) / DEPTH_STD
    np.testing.assert_allclose(out["image"][3].numpy(), expected, atol=1e-6)
    np.testing.assert_allclose(
        out["image"][0].numpy(),
        (sample["image"][..., 0] / 255 - IMAGENET_MEAN[0]) / 0.229,
        atol=1e-5,
    )


def test_to_tensor_errors_and_defaults():
    with pytest.raises(ValueError, match="normalisation has 3 channels, input has 4"):
        ToTensor(mean=[0, 0, 0], std=[1, 1, 1], use_depth=True)
    sample = _sample(4, 5)
    sample["depth"] = None
    norm = default_normalization(4)
    with pytest.raises(ValueError, match="sample 's' has no depth but use_depth is set"):
        ToTensor(mean=norm["mean"], std=norm["std"], use_depth=True)(sample)
    bare = {"image": np.zeros((4, 5, 3), np.uint8)}
    out = ToTensor(mean=[0, 0, 0], std=[1, 1, 1])(bare)
    assert out["masks"].shape == (NUM_CLASSES, 4, 5) and not out["masks"].any()
    assert out["ignore"].shape == (4, 5) and not out["ignore"].any()


def test_to_tensor_accepts_flipped_views():
    sample = RandomHorizontalFlip(p=1.0)(_sample(4, 5))  # negative strides
    out = ToTensor(mean=[0, 0, 0], std=[1, 1, 1])(sample)
    np.testing.assert_allclose(out["image"].numpy(), sample["image"].transpose(2, 0, 1) / 255)


@pytest.mark.parametrize("use_depth", [False, True])
def test_train_and_eval_pipelines(use_depth):
    sample = _sample(24, 32)
    before = _copy(sample)
    with torch.random.fork_rng():
        torch.manual_seed(0)
        train = train_transforms((16, 20), use_depth=use_depth)(sample)
    channels = 4 if use_depth else 3
    assert train["image"].shape == (channels, 16, 20)
    assert train["masks"].shape == (NUM_CLASSES, 16, 20)
    assert train["ignore"].shape == (16, 20)
    assert torch.isfinite(train["image"]).all()
    evaluated = eval_transforms((12, 16), use_depth=use_depth)(sample)
    assert evaluated["image"].shape == (channels, 12, 16)
    full = eval_transforms(None, use_depth=use_depth)(sample)
    assert full["image"].shape == (channels, 24, 32)
    np.testing.assert_array_equal(full["masks"].numpy() == 1.0, sample["masks"])
    _assert_unchanged(sample, before)


def test_train_pipeline_is_reproducible_and_jitter_can_be_off():
    sample = _sample(24, 32)
    runs = []
    for _ in range(2):
        with torch.random.fork_rng():
            torch.manual_seed(3)
            runs.append(train_transforms((16, 20))(sample))
    torch.testing.assert_close(runs[0]["image"], runs[1]["image"])
    torch.testing.assert_close(runs[0]["masks"], runs[1]["masks"])
    steps = train_transforms((16, 20), jitter=0).transforms
    assert not any(isinstance(t, ColorJitter) for t in steps)
    assert isinstance(train_transforms((16, 20)), Compose)


def test_fit_scale_crop_pads_a_portrait_frame_as_letterbox_inference_does():
    """With `fit` and scale 1 a 24x12 portrait frame is resized to the letterbox size inside
    (10, 14) and padded (ignored) below and right, as `Predictor` letterboxes frames."""
    from gtd.transforms import letterbox_size

    sample = _sample(24, 12, 0)
    with torch.random.fork_rng():
        torch.manual_seed(0)
        out = RandomScaleCrop((10, 14), scale=(1.0, 1.0), fit=True)(sample)
    nh, nw = letterbox_size((24, 12), (10, 14))
    assert (nh, nw) == (10, 5)
    assert out["image"].shape == (10, 14, 3)
    assert out["ignore"][:, nw:].all()  # the padding is ignored
    assert not out["image"][:, nw:].any()  # black padding
    _assert_consistent(out)
