"""Review status in labelme flags (gtd.review) and `gtd-data split/stats --status`."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gtd import review
from gtd.cli import main
from gtd.dataset import create_dataset, read_split
from gtd.io import DatasetError, write_png
from gtd.labelme import LabelmeDoc, write_labelme
from gtd.masks import pack_masks


@pytest.mark.parametrize(
    ("flags", "exists", "want"),
    [
        (None, False, "todo"),
        ({}, True, "labelled"),
        ({"review": "accepted"}, True, "accepted"),
        ({"review": "needs_review"}, True, "needs_review"),
        ({"review": "todo"}, True, "todo"),
        ({"review": "whatever"}, True, "labelled"),
        ({"review": 3}, True, "labelled"),
        ([], True, "labelled"),
    ],
)
def test_status_from_flags(flags: object, exists: bool, want: str) -> None:
    assert review.status_from_flags(flags, exists=exists) == want


def test_read_status_names_broken_files(tmp_path: Path) -> None:
    assert review.read_status(tmp_path / "none.json") == "todo"
    (tmp_path / "bad.json").write_text("{oops")
    with pytest.raises(DatasetError, match=r"bad\.json: invalid JSON"):
        review.read_status(tmp_path / "bad.json")
    (tmp_path / "list.json").write_text("[]")
    with pytest.raises(DatasetError, match="top level"):
        review.read_status(tmp_path / "list.json")
    with pytest.raises(ValueError, match="unknown review status 'done'"):
        review.check_statuses(["done"])


@pytest.fixture
def reviewed(tmp_path: Path) -> Path:
    root = tmp_path / "ds"
    create_dataset(root)
    states = {f"s{i}": s for i, s in enumerate(["accepted"] * 4 + ["needs_review", None, "todo"])}
    for i, (sample_id, state) in enumerate([*states.items(), ("s7", "unlabelled")]):
        write_png(root / "images" / f"{sample_id}.png", np.full((8, 10, 3), 20 * i, np.uint8))
        if state == "unlabelled":
            continue
        masks = np.zeros((6, 8, 10), bool)
        masks[i % 6, :4] = True
        write_png(root / "masks" / f"{sample_id}.png", pack_masks(masks))
        flags = {} if state is None else {"review": state}
        write_labelme(
            root / "labels" / f"{sample_id}.json",
            LabelmeDoc(
                shapes=[],
                image_path=f"../images/{sample_id}.png",
                image_height=8,
                image_width=10,
                flags=flags,
            ),
        )
    return root


def test_filter_by_status(reviewed: Path) -> None:
    ids = [f"s{i}" for i in range(8)]
    assert review.filter_by_status(reviewed, ids, ["accepted"]) == ["s0", "s1", "s2", "s3"]
    assert review.filter_by_status(reviewed, ids, ["todo"]) == ["s6", "s7"]
    assert review.filter_by_status(reviewed, ids, ["labelled", "needs_review"]) == ["s4", "s5"]


def test_cli_split_and_stats_keep_only_accepted(
    reviewed: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["split", str(reviewed), "--status", "accepted", "--test-fraction", "0.25"]) == 0
    train, val, test = (read_split(reviewed, name) for name in ("train", "val", "test"))
    assert sorted(train + val + test) == ["s0", "s1", "s2", "s3"] and len(test) == 1
    capsys.readouterr()
    assert main(["stats", str(reviewed), "--status", "accepted", "--json"]) == 0
    stats = json.loads(capsys.readouterr().out)
    assert stats["images"] == 4 and stats["labelled_images"] == 4
    assert [row["images"] for row in stats["per_class"].values()] == [1, 1, 1, 1, 0, 0]
    assert main(["stats", str(reviewed), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["images"] == 8
    assert main(["stats", str(reviewed), "--status", "done"]) == 2
