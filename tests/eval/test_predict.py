"""gtd-predict: per-image probabilities, bit-packed masks, overlay and summary for a folder."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from eval.predict import find_images, main
from gtd.io import read_raw
from gtd.masks import unpack_masks
from models import load_predictor
from tests.tiny_data import make_checkpoint


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("ckpt") / "best.pt"
    make_checkpoint(
        path,
        model_kwargs={"in_channels": 3},
        thresholds=[0.3, 0.4, 0.5, 0.5, 0.6, 0.7],
        input_size=(48, 64),
    )
    return path


def _photos(folder: Path) -> dict[str, np.ndarray]:
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(0)
    images = {}
    for name, (h, w) in {"a": (37, 51), "b": (64, 40)}.items():
        images[name] = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
        cv2.imwrite(str(folder / f"{name}.png"), cv2.cvtColor(images[name], cv2.COLOR_RGB2BGR))
    return images


def test_predict_a_folder_and_a_file(checkpoint: Path, tmp_path: Path, capsys) -> None:
    images = _photos(tmp_path / "photos")
    extra = tmp_path / "extra"
    extra.mkdir()
    single = np.full((30, 30, 3), 200, np.uint8)
    cv2.imwrite(str(extra / "c.jpg"), single)
    out = tmp_path / "out"
    assert (
        main(
            [
                str(tmp_path / "photos"),
                str(extra / "c.jpg"),
                "--checkpoint",
                str(checkpoint),
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert "3 of 3 image(s) predicted" in capsys.readouterr().out
    predictor = load_predictor(checkpoint)
    for name, image in images.items():
        folder = out / name
        probs = np.load(folder / "probs.npy")
        np.testing.assert_allclose(probs, predictor.probs(image), atol=1e-6)
        masks, ignore = unpack_masks(read_raw(folder / "masks.png"))
        np.testing.assert_array_equal(masks, probs > predictor.thresholds[:, None, None])
        assert not ignore.any()
        assert read_raw(folder / "overlay.png").shape == (*image.shape[:2], 3)
        doc = json.loads((folder / "result.json").read_text())
        assert doc["size"] == list(image.shape[:2])
        present = [t for t, v in doc["per_type"].items() if v["pixel_share"] > 0]
        assert doc["types_present"] == present
        assert all(masks[i].any() == (t in present) for i, t in enumerate(doc["per_type"]))
    assert (out / "c" / "probs.npy").is_file()
    assert not list(out.rglob("*.tmp"))


def test_an_unreadable_image_is_named_and_the_others_written(
    checkpoint: Path, tmp_path: Path, capsys
) -> None:
    _photos(tmp_path / "photos")
    (tmp_path / "photos" / "broken.png").write_bytes(b"not a png")
    out = tmp_path / "out"
    assert main([str(tmp_path / "photos"), "--checkpoint", str(checkpoint), "--out", str(out)]) == 2
    captured = capsys.readouterr()
    assert f"error: {tmp_path / 'photos' / 'broken.png'}:" in captured.err
    assert "Traceback" not in captured.err
    assert (out / "a" / "result.json").is_file() and (out / "b" / "result.json").is_file()
    assert not (out / "broken").exists()


def test_bad_inputs(checkpoint: Path, tmp_path: Path, capsys) -> None:
    assert (
        main([str(tmp_path / "nope"), "--checkpoint", str(checkpoint), "--out", str(tmp_path)]) == 2
    )
    assert "nope: not found" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert (
        main([str(tmp_path / "empty"), "--checkpoint", str(checkpoint), "--out", str(tmp_path)])
        == 2
    )
    assert "no images" in capsys.readouterr().err
    _photos(tmp_path / "root" / "images")  # a dataset root given for its images/
    with pytest.raises(Exception, match=r"root/images holds the dataset's images: pass that"):
        find_images([tmp_path / "root"])
    _photos(tmp_path / "p1")
    _photos(tmp_path / "p2")
    with pytest.raises(Exception, match="same name"):
        find_images([tmp_path / "p1", tmp_path / "p2"])
    assert (
        main(
            [
                str(tmp_path / "p1"),
                "--checkpoint",
                str(tmp_path / "missing.pt"),
                "--out",
                str(tmp_path),
            ]
        )
        == 2
    )
    assert "missing.pt" in capsys.readouterr().err


def test_skip_existing_says_what_it_skipped(checkpoint: Path, tmp_path: Path, capsys) -> None:
    _photos(tmp_path / "photos")
    out = tmp_path / "out"
    args = [str(tmp_path / "photos"), "--checkpoint", str(checkpoint), "--out", str(out)]
    assert main([*args, "--no-progress"]) == 0
    (out / "b" / "overlay.png").unlink()  # an interrupted image: predicted again
    kept = (out / "a" / "probs.npy").stat().st_mtime_ns
    capsys.readouterr()
    assert main([*args, "--skip-existing", "--no-progress"]) == 0
    captured = capsys.readouterr()
    assert (
        captured.out == f"{out}: 1 of 2 image(s) predicted, 1 skipped (their outputs are there)\n"
    )
    assert captured.err == ""  # no progress bar either
    assert (out / "b" / "overlay.png").is_file()
    assert (out / "a" / "probs.npy").stat().st_mtime_ns == kept
