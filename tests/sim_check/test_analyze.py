"""gtd-analyze: outputs, errors, the checkpoint path (a tiny network), RGB-D input."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
import torch
from torch import nn

import models
from gtd.io import read_image, write_png
from gtd.taxonomy import GRASP_TYPES
from sim_check.analyze import main
from sim_check.saliency import PRESETS, saliency_map


def _scene(h: int = 48, w: int = 64) -> np.ndarray:
    image = np.full((h, w, 3), 90, np.uint8)
    image[10:22, 12:24] = (240, 240, 240)  # bright object: "large_wrap"
    image[30:40, 44:56] = (20, 40, 230)  # blue object: "pinch"
    return image


class _ColourNet(nn.Module):
    """Logits from colour: bright pixels -> large_wrap, blue pixels -> pinch (input normalised)."""

    def __init__(self, in_channels: int = 3) -> None:
        super().__init__()
        self.conv = nn.Conv2d(in_channels, 6, 1)
        with torch.no_grad():
            self.conv.weight.zero_()
            self.conv.bias.fill_(-6.0)
            self.conv.weight[0, :3] = 4.0  # sum of normalised RGB
            self.conv.bias[0] = -12.0
            self.conv.weight[3, 2] = 6.0  # blue minus red
            self.conv.weight[3, 0] = -6.0
            self.conv.bias[3] = -4.0
            if in_channels == 4:
                self.conv.weight[5, 3] = 20.0  # tripod from depth
                self.conv.bias[5] = -30.0

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv(x)  # (B, C, H, W) -> (B, 6, H, W)


def _fake_loader(in_channels: int = 3, **extra: Any) -> Any:
    def load(path: Any) -> tuple[nn.Module, dict[str, Any]]:
        torch.load(path, weights_only=True)  # a real file must be there
        mean, std = [0.5] * in_channels, [0.25] * in_channels
        ckpt = {
            "class_names": list(GRASP_TYPES),
            "normalization": {"mean": mean, "std": std},
            "thresholds": [0.5] * 6,
            "model_name": "colour_net",
            "in_channels": in_channels,
        }
        ckpt.update(extra)
        return _ColourNet(in_channels), ckpt

    return load


@pytest.fixture
def image_path(tmp_path: Path) -> Path:
    path = tmp_path / "scene.png"
    write_png(path, _scene())
    return path


def test_saliency_only(
    image_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main([str(image_path), "--rois", "2", "--out", str(out)]) == 0
    report = json.loads((out / "analysis.json").read_text())
    assert report["checkpoint"] is None and report["omega"] == []
    assert report["saliency"]["mode"] == "exact"
    assert report["saliency"]["config"] == PRESETS["default"].to_dict()
    assert len(report["regions"]) == 2
    assert set(report["timings_s"]) == {"read", "saliency", "roi", "figure", "write"}
    assert report["frame_s"] > 0 and report["total_s"] >= report["frame_s"]
    sal = np.load(out / "saliency.npy")
    assert sal.dtype == np.float32 and sal.shape == (48, 64)
    np.testing.assert_array_equal(sal, saliency_map(read_image(image_path)))
    picture = read_image(out / "analysis.png")
    assert picture.shape[1] == 2 * 320 + 4
    assert "ROI 1" in capsys.readouterr().out


def test_fast_mode_and_preset_and_config_file(image_path: Path, tmp_path: Path) -> None:
    cfg = tmp_path / "sal.yaml"
    cfg.write_text("preset: coffee\nn_scales: 3\n")
    out = tmp_path / "out"
    assert (
        main(
            [
                str(image_path),
                "--saliency",
                "fast",
                "--saliency-config",
                str(cfg),
                "--out",
                str(out),
            ]
        )
        == 0
    )
    report = json.loads((out / "analysis.json").read_text())
    assert report["saliency"]["mode"] == "fast"
    assert report["saliency"]["config"]["center_sigma"] == 2.0
    assert report["saliency"]["config"]["n_scales"] == 3


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["missing.png"], "file not found"),
        (["{img}", "--rois", "0"], "--rois"),
        (["{img}", "--saliency-config", "{tmp}/bad.yaml"], "unknown key"),
        (["{img}", "--saliency-config", "{tmp}/none.yaml"], "not found"),
        (["{img}", "--checkpoint", "{tmp}/none.pt"], "checkpoint not found"),
        (["{img}", "--depth", "{tmp}/depth8.png", "--checkpoint", "{tmp}/ck.pt"], "16-bit"),
        (["{tmp}/notimage.png"], "not a readable image"),
    ],
)
def test_errors_are_one_line(
    args: list[str],
    message: str,
    image_path: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    (tmp_path / "bad.yaml").write_text("centre_sigma: 2\n")
    write_png(tmp_path / "depth8.png", np.zeros((48, 64), np.uint8))
    (tmp_path / "notimage.png").write_bytes(b"not a png")
    torch.save({"x": 1}, tmp_path / "ck.pt")
    argv = [a.format(img=image_path, tmp=tmp_path) for a in args] + ["--out", str(tmp_path / "o")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and "Traceback" not in err


def test_with_checkpoint(image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({"weights": torch.zeros(1)}, ckpt)
    monkeypatch.setattr(models, "load_checkpoint", _fake_loader(), raising=False)
    out = tmp_path / "out"
    assert (
        main(
            [
                str(image_path),
                "--checkpoint",
                str(ckpt),
                "--rois",
                "2",
                "--threads",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    report = json.loads((out / "analysis.json").read_text())
    assert report["network"]["model_name"] == "colour_net"
    assert {
        "read",
        "load_checkpoint",
        "saliency",
        "roi",
        "network",
        "analysis",
        "figure",
        "write",
    } == set(report["timings_s"])
    omegas = report["omega"]
    assert len(omegas) == 2
    assert {o["grasp_type"] for o in omegas} == {"large_wrap", "pinch"}
    for o in omegas:
        x, y, w, h = o["roi"]
        px, py = o["point"]
        assert o["point_source"] == "mean_shift"
        assert x <= px < x + w and y <= py < y + h
        assert set(o["clusters"]) == set(GRASP_TYPES)
    wrap = next(o for o in omegas if o["grasp_type"] == "large_wrap")
    assert 12 <= wrap["point"][0] < 24 and 10 <= wrap["point"][1] < 22
    picture = read_image(out / "analysis.png")
    assert picture.shape[1] == 4 * 320 + 3 * 4


def test_checkpoint_problems(
    image_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    monkeypatch.setattr(
        models, "load_checkpoint", _fake_loader(class_names=["a"] * 6), raising=False
    )
    assert main([str(image_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]) == 2
    assert "differ from the grasp types" in capsys.readouterr().err
    monkeypatch.setattr(models, "load_checkpoint", _fake_loader(in_channels=4), raising=False)
    assert main([str(image_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]) == 2
    assert "--depth" in capsys.readouterr().err


def test_rgbd_checkpoint_uses_depth(
    image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    monkeypatch.setattr(models, "load_checkpoint", _fake_loader(in_channels=4), raising=False)
    depth = np.full((48, 64), 1000, np.uint16)  # 1 m ...
    depth[10:22, 12:24] = 2500  # ... the bright object is at 2.5 m: "tripod" from depth
    write_png(tmp_path / "depth.png", depth)
    out = tmp_path / "out"
    assert (
        main(
            [
                str(image_path),
                "--checkpoint",
                str(ckpt),
                "--depth",
                str(tmp_path / "depth.png"),
                "--out",
                str(out),
            ]
        )
        == 0
    )
    report = json.loads((out / "analysis.json").read_text())
    assert report["network"]["in_channels"] == 4
    assert report["omega"][0]["scores"]["tripod"] > 0.5
    small = tmp_path / "small.png"
    write_png(small, cv2.resize(depth, (32, 24), interpolation=cv2.INTER_NEAREST))
    assert (
        main([str(image_path), "--checkpoint", str(ckpt), "--depth", str(small), "--out", str(out)])
        == 2
    )


@pytest.mark.parametrize("shape", [(7, 9), (13, 31, 4), (5, 5)])
def test_tiny_grey_rgba_images(
    shape: tuple[int, ...], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    rng = np.random.default_rng(0)
    path = tmp_path / "tiny.png"
    img = rng.integers(0, 256, shape, dtype=np.uint8)
    cv2.imwrite(str(path), img)
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    monkeypatch.setattr(models, "load_checkpoint", _fake_loader(), raising=False)
    out = tmp_path / "out"
    assert main([str(path), "--checkpoint", str(ckpt), "--out", str(out)]) == 0
    assert np.load(out / "saliency.npy").shape == shape[:2]


def test_real_checkpoint_of_the_fast_model(image_path: Path, tmp_path: Path) -> None:
    torch.manual_seed(0)
    name = "lraspp_mobilenet_v3"
    assert name in models.list_models()
    ckpt = tmp_path / "fast.pt"
    models.save_checkpoint(ckpt, model=models.build_model(name), model_name=name, model_kwargs={})
    out = tmp_path / "out"
    assert (
        main([str(image_path), "--checkpoint", str(ckpt), "--saliency", "fast", "--out", str(out)])
        == 0
    )
    report = json.loads((out / "analysis.json").read_text())
    assert report["network"]["model_name"] == name
    (omega,) = report["omega"]
    assert omega["grasp_type"] in GRASP_TYPES
    scores = list(omega["scores"].values())
    assert omega["grasp_type"] == GRASP_TYPES[int(np.argmax(scores))]
    x, y, w, h = omega["roi"]
    assert x <= omega["point"][0] < x + w and y <= omega["point"][1] < y + h


def test_broken_checkpoint_is_a_clear_error(
    image_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    ckpt = tmp_path / "broken.pt"
    ckpt.write_bytes(b"\x00" * 64)
    assert main([str(image_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "broken.pt" in err
