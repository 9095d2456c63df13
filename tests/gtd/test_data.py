"""Tests for gtd.data: the torch Dataset over a gtd-v1 folder."""

import numpy as np
import pytest
import torch
from torch.utils.data import DataLoader

from gtd.data import GTDSegmentation
from gtd.dataset import create_dataset, read_split, write_sample, write_splits
from gtd.io import DatasetError
from gtd.taxonomy import NUM_CLASSES, class_index
from gtd.transforms import eval_transforms, train_transforms


@pytest.fixture
def tiny(labelled_dataset):
    return labelled_dataset  # tests/conftest.py: 6 labelled images of 32x24


def _snapshot(root):
    return {p: p.read_bytes() for p in root.rglob("*") if p.is_file()}


def test_raw_items(tiny):
    ds = GTDSegmentation(tiny, split="train")
    assert len(ds) == len(read_split(tiny, "train")) == 3  # 6 images: 3 train, 1 val, 2 test
    assert ds.ids == read_split(tiny, "train")
    item = ds[0]
    assert item["id"] == ds.ids[0]
    assert item["image"].shape == (24, 32, 3) and item["image"].dtype == np.uint8
    assert item["depth"].shape == (24, 32) and item["depth"].dtype == np.float32
    np.testing.assert_allclose(item["depth"], 0.8, atol=1e-6)
    assert item["masks"].shape == (NUM_CLASSES, 24, 32) and item["masks"].dtype == bool
    assert item["ignore"].shape == (24, 32) and item["ignore"].dtype == bool
    # the tiny dataset's rectangle (large_wrap) and disc (pinch) overlap at the rectangle corner
    lw, pi = class_index("large_wrap"), class_index("pinch")
    assert item["masks"][lw].any() and item["masks"][pi].any()
    assert (item["masks"][lw] & item["masks"][pi]).any()


def test_items_with_eval_and_train_transforms(tiny):
    ds = GTDSegmentation(tiny, split="test", transforms=eval_transforms(None))
    assert len(ds) == 2
    item = ds[1]
    assert item["image"].shape == (3, 24, 32) and item["image"].dtype == torch.float32
    assert item["masks"].shape == (NUM_CLASSES, 24, 32) and item["masks"].dtype == torch.float32
    assert item["ignore"].shape == (24, 32) and item["ignore"].dtype == torch.bool
    assert item["id"] == ds.ids[1]
    rgbd = GTDSegmentation(tiny, split=None, transforms=eval_transforms((12, 16), use_depth=True))
    assert len(rgbd) == 6
    assert rgbd[0]["image"].shape == (4, 12, 16)
    with torch.random.fork_rng():
        torch.manual_seed(0)
        loader = DataLoader(
            GTDSegmentation(tiny, transforms=train_transforms((16, 16))), batch_size=2
        )
        batch = next(iter(loader))
    assert batch["image"].shape == (2, 3, 16, 16)
    assert batch["masks"].shape == (2, NUM_CLASSES, 16, 16)
    assert batch["ignore"].shape == (2, 16, 16)
    assert len(batch["id"]) == 2


def test_the_dataset_never_modifies_its_files(tiny):
    before = _snapshot(tiny)
    for transforms in (None, eval_transforms(None), train_transforms((16, 16))):
        ds = GTDSegmentation(tiny, split=None, transforms=transforms)
        for i in range(len(ds)):
            item = ds[i]
            if transforms is None:
                item["masks"][:] = True  # a caller changing its copy changes nothing on disk
    assert _snapshot(tiny) == before
    again = GTDSegmentation(tiny, split=None)[0]
    assert not again["masks"].all()


def test_unlabelled_images(tmp_path):
    create_dataset(tmp_path)
    write_sample(tmp_path, "bare", image=np.zeros((4, 5, 3), np.uint8))
    write_splits(tmp_path, {"train": ["bare"]})
    strict = GTDSegmentation(tmp_path)
    with pytest.raises(DatasetError, match=r"masks/bare.png: no mask and no labels"):
        strict[0]
    item = GTDSegmentation(tmp_path, require_labels=False)[0]
    assert item["masks"].shape == (NUM_CLASSES, 4, 5) and not item["masks"].any()
    assert item["ignore"].shape == (4, 5) and not item["ignore"].any()
    assert item["depth"] is None


def test_selection_errors(tmp_path):
    create_dataset(tmp_path)
    with pytest.raises(DatasetError, match=r"splits/train.txt: split 'train' not found"):
        GTDSegmentation(tmp_path)
    write_splits(tmp_path, {"train": []})
    with pytest.raises(DatasetError, match=r"splits/train.txt: no images in this selection"):
        GTDSegmentation(tmp_path)
    with pytest.raises(DatasetError, match="images: no images in this selection"):
        GTDSegmentation(tmp_path, split=None)
    with pytest.raises(DatasetError, match=r"dataset.yaml: not found"):
        GTDSegmentation(tmp_path / "nowhere")
