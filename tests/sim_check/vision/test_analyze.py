"""gtd-analyze: outputs, errors, the checkpoint path (a tiny network), RGB-D input."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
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
from sim_check.vision.analyze import main
from sim_check.vision.saliency import PRESETS, saliency_map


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


def _fake_loader(
    in_channels: int = 3, *, input_size: tuple[int, int] | None = None, **extra: Any
) -> Any:
    """A `load_predictor` stand-in: the colour net behind the real Predictor contract."""

    def load(path: Any, **_: Any) -> models.Predictor:
        torch.load(path, weights_only=True)  # a real file must be there
        mean, std = [0.5] * in_channels, [0.25] * in_channels
        options: dict[str, Any] = {
            "name": "colour_net",
            "in_channels": in_channels,
            "normalization": {"mean": mean, "std": std},
            "thresholds": [0.5] * 6,
            "input_size": input_size,
            "source": str(path),
        }
        options.update(extra)
        return models.predictor_from_model(_ColourNet(in_channels), **options)

    return load


def _use(monkeypatch: pytest.MonkeyPatch, loader: Any) -> None:
    monkeypatch.setattr(models.predictor, "load_predictor", loader)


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
    assert report["roi_source"] == "saliency"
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
    argv = [str(image_path), "--saliency", "fast", "--saliency-config", str(cfg), "--out", str(out)]
    assert main(argv) == 0
    report = json.loads((out / "analysis.json").read_text())
    assert report["saliency"]["mode"] == "fast"
    assert report["saliency"]["config"]["center_sigma"] == 2.0
    assert report["saliency"]["config"]["n_scales"] == 3
    # the map written is the fast mode's with that config, which differs from the exact mode's
    config = replace(PRESETS["coffee"], n_scales=3)
    image = read_image(image_path)
    sal = np.load(out / "saliency.npy")
    fast = saliency_map(image, config=config, mode="fast")
    exact = saliency_map(image, config=config, mode="exact")
    assert np.abs(fast - exact).max() > 1e-3  # the check below can tell the modes apart
    np.testing.assert_array_equal(sal, fast)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["missing.png"], "file not found"),
        (["{img}", "--rois", "0"], "--rois"),
        (["{img}", "--bandwidth", "-1"], "--bandwidth must be a positive number"),
        (["{img}", "--bandwidth", "nan"], "--bandwidth must be a positive number"),
        (["{img}", "--threads", "0"], None),
        (["{img}", "--saliency-config", "{tmp}/bad.yaml"], "unknown key"),
        (["{img}", "--saliency-config", "{tmp}/none.yaml"], "not found"),
        (["{img}", "--checkpoint", "{tmp}/none.pt"], "none.pt: checkpoint file not found"),
        (["{img}", "--checkpoint", "{tmp}/ck.pt"], "ck.pt: not a GTD model checkpoint"),
        (["{img}", "--depth", "{tmp}/depth8.png"], "16-bit"),
        (["{img}", "--roi-mask", "support"], "--roi-mask support needs --depth"),
        (["{img}", "--roi", "1,2,3"], None),
        (["{img}", "--roi", "70,60,5,5"], "outside the 64x48 image"),
        (["{img}", "--size", "big"], None),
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
    if message is None:  # argparse's usage error
        assert main(argv) == 2
        assert "error: argument" in capsys.readouterr().err
        return
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and "Traceback" not in err


def test_dataset_root_points_to_images(
    image_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    root = tmp_path / "data"
    (root / "images").mkdir(parents=True)
    (root / "dataset.yaml").write_text("format: gtd-v1\n")
    write_png(root / "images" / "a.png", read_image(image_path))
    assert main([str(root), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert (
        err
        == f"error: {root}: no images here, but {root / 'images'} holds the dataset's images: pass {root / 'images'}\n"
    )
    assert main([str(root / "images"), "--out", str(tmp_path / "o")]) == 0


def test_with_checkpoint(image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({"weights": torch.zeros(1)}, ckpt)
    _use(monkeypatch, _fake_loader())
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
    _use(monkeypatch, _fake_loader(class_names=["a"] * 6))
    assert main([str(image_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]) == 2
    assert "are not the grasp types" in capsys.readouterr().err
    _use(monkeypatch, _fake_loader(in_channels=4))
    assert main([str(image_path), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")]) == 2
    assert "--depth" in capsys.readouterr().err


def test_rgbd_checkpoint_uses_depth(
    image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    _use(monkeypatch, _fake_loader(in_channels=4))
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
    _use(monkeypatch, _fake_loader())
    out = tmp_path / "out"
    assert main([str(path), "--checkpoint", str(ckpt), "--out", str(out)]) == 0
    assert np.load(out / "saliency.npy").shape == shape[:2]


def test_real_checkpoint_of_the_fast_model(
    image_path: Path, tmp_path: Path, checkpoint_factory: Any
) -> None:
    name = "lraspp_mobilenet_v3"
    assert name in models.list_models()
    ckpt = checkpoint_factory("fast.pt", name=name)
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


def test_the_network_runs_at_the_training_size_unless_told(
    image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    seen: list[tuple[int, ...]] = []
    loader = _fake_loader(input_size=(24, 32))

    def load(path: Any, **kw: Any) -> models.Predictor:
        p = loader(path, **kw)
        p.module.register_forward_pre_hook(lambda _m, a: seen.append(tuple(a[0].shape)))
        return p

    _use(monkeypatch, load)
    for size, expected in (
        ([], (24, 32)),
        (["--size", "native"], (48, 64)),
        (["--size", "40x30"], (30, 40)),
    ):
        out = tmp_path / f"out{len(seen)}"
        assert main([str(image_path), "--checkpoint", str(ckpt), *size, "--out", str(out)]) == 0
        assert seen[-1] == (1, 3, *expected)
        report = json.loads((out / "analysis.json").read_text())
        assert report["network"]["size"] == list(expected)
        assert report["network"]["input_size"] == [24, 32]
        assert report["omega"][0]["grasp_type"] in GRASP_TYPES


def test_given_rois_replace_saliency(
    image_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    _use(monkeypatch, _fake_loader())
    out = tmp_path / "out"
    argv = [
        str(image_path),
        "--checkpoint",
        str(ckpt),
        "--roi",
        "44,30,12,10",
        "--roi",
        "10,8,16,16",
    ]
    assert main([*argv, "--out", str(out)]) == 0
    report = json.loads((out / "analysis.json").read_text())
    assert report["roi_source"] == "given" and report["saliency"] is None
    assert "saliency" not in report["timings_s"] and not (out / "saliency.npy").exists()
    assert [o["roi"] for o in report["omega"]] == [[44, 30, 12, 10], [10, 8, 16, 16]]
    assert [o["grasp_type"] for o in report["omega"]] == ["pinch", "large_wrap"]
    # a box half outside the image is clipped to it
    assert main([str(image_path), "--roi", "50,40,100,100", "--out", str(tmp_path / "o2")]) == 0
    report = json.loads((tmp_path / "o2" / "analysis.json").read_text())
    assert report["regions"] == [{"roi": [50, 40, 14, 8]}]
    assert read_image(tmp_path / "o2" / "analysis.png").shape[1] == 320  # no saliency panel


def test_many_images_and_folders(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    ckpt = tmp_path / "model.pt"
    torch.save({}, ckpt)
    _use(monkeypatch, _fake_loader())
    folder = tmp_path / "frames"
    folder.mkdir()
    for k in range(3):
        write_png(folder / f"f{k}.png", np.roll(_scene(), 4 * k, axis=1))
    (folder / "notes.txt").write_text("not an image")
    extra = tmp_path / "extra.png"
    write_png(extra, _scene())
    out = tmp_path / "out"
    assert main([str(folder), str(extra), "--checkpoint", str(ckpt), "--out", str(out)]) == 0
    points = {}
    for stem in ("f0", "f1", "f2", "extra"):
        report = json.loads((out / stem / "analysis.json").read_text())
        assert report["omega"][0]["grasp_type"] == "pinch"  # the blue box is the most salient
        points[stem] = report["omega"][0]["point"]
        assert (out / stem / "analysis.png").is_file()
    assert points["f0"] == points["extra"]  # each image its own analysis
    assert points["f1"][0] > points["f0"][0] and points["f2"][0] > points["f1"][0]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["images"] == summary["analysed"] == 4 and summary["failed"] == []
    assert summary["frame_s_median"] > 0
    assert "4 images, median frame" in capsys.readouterr().out
    # a broken image is named and skipped; the others are done; the status says so
    (folder / "f1.png").write_bytes(b"broken")
    assert main([str(folder), "--no-figure", "--out", str(tmp_path / "o2")]) == 1
    err = capsys.readouterr().err
    assert "f1.png" in err and "Traceback" not in err
    assert (tmp_path / "o2" / "f2" / "analysis.json").is_file()
    assert not (tmp_path / "o2" / "f2" / "analysis.png").exists()
    # two images whose outputs would share a folder
    write_png(tmp_path / "f0.png", _scene())
    assert (
        main([str(folder), str(tmp_path / "f0.png"), "--out", str(tmp_path / "o3")]) == 2
    )  # bad input: refused before any work
    assert "same name" in capsys.readouterr().err


def test_start_up_is_light(image_path: Path, tmp_path: Path) -> None:
    code = (
        "import sys; from sim_check.vision.analyze import main; "
        f"assert main([{str(image_path)!r}, '--saliency', 'fast', '--out', {str(tmp_path / 'o')!r}]) == 0; "
        "heavy = [m for m in ('torch', 'scipy.spatial', 'sklearn', 'onnxruntime') if m in sys.modules]; "
        "assert not heavy, heavy"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parents[3])


def test_roi_mask_support_keeps_the_roi_on_what_stands_on_the_table(tmp_path: Path) -> None:
    # a pale box on a grey table, and past the table's far edge a green backdrop, the most
    # salient thing in the picture
    h, w = 96, 128
    image = np.full((h, w, 3), 150, np.uint8)
    image[:10] = (60, 200, 90)
    image[50:70, 50:80] = 185
    ys, xs = np.mgrid[0:h, 0:w]
    depth = 1000.0 / (0.0004 * xs + 0.006 * ys + 1.2)  # mm: the table, seen at a slant
    depth[50:70, 50:80] -= 30  # the box stands 3 cm
    depth[:10] = 60000  # the backdrop, 60 m away
    write_png(tmp_path / "scene.png", image)
    write_png(tmp_path / "depth.png", depth.astype(np.uint16))
    argv = [str(tmp_path / "scene.png"), "--depth", str(tmp_path / "depth.png"), "--no-figure"]

    def roi(*extra: str) -> list[int]:
        out = tmp_path / "-".join(extra or ("plain",))
        assert main([*argv, *extra, "--out", str(out)]) == 0
        return json.loads((out / "analysis.json").read_text())["regions"][0]["roi"]

    x, y, _, _ = roi()
    assert y < 10  # the paper's ROI: the backdrop
    x, y, bw, bh = roi("--roi-mask", "support")
    assert x >= 40 and y >= 40 and x + bw <= 90 and y + bh <= 80  # on the box
