"""Tests for models.export (`gtd-export`): ONNX and TorchScript parity, the model card, refusal."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from torch import nn

from models import build_model, save_checkpoint
from models import export as ex

onnx = pytest.importorskip("onnx")
ort = pytest.importorskip("onnxruntime")

THRESHOLDS = [0.3, 0.4, 0.5, 0.5, 0.6, 0.7]


def _checkpoint(path, name="lraspp_mobilenet_v3", in_channels=3):
    torch.manual_seed(0)
    model = build_model(name, in_channels=in_channels)
    for m in model.modules():
        if isinstance(m, nn.BatchNorm2d):
            m.running_mean.normal_(0, 0.1)
        if isinstance(m, nn.Conv2d) and m.out_channels == 6:
            # random heads give logits near 0 (probs near 0.5, where float32 hides small errors);
            # spread them so the parity checks see the whole [0, 1] range
            m.weight.data.mul_(20)
    save_checkpoint(
        path,
        model=model.eval(),
        model_name=name,
        model_kwargs={"in_channels": in_channels},
        config={"recipe": "quickstart", "epochs": 3},
        metrics={"miou": 0.5, "iou": [0.5] * 6, "bad": float("nan")},
        thresholds=THRESHOLDS,
    )
    return model.eval()


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """One export shared by the tests below (an export takes 15-40 s): the fast model, RGB-D,
    dynamic batch and size."""
    root = tmp_path_factory.mktemp("export")
    model = _checkpoint(root / "best.pt", in_channels=4)
    out = root / "out"
    rc = ex.main([str(root / "best.pt"), "--out", str(out), "--size", "80x64", "--dynamic"])
    assert rc == 0
    return model, out


def _probs(model, x):
    with torch.no_grad():
        return torch.sigmoid(model(x)).numpy()


@pytest.mark.slow
def test_files_are_written_and_weights_are_inside_the_onnx_file(exported):
    _, out = exported
    assert sorted(p.name for p in out.iterdir()) == ["model.json", "model.onnx", "model.ts"]


@pytest.mark.slow
def test_onnx_parity_with_dynamic_batch_and_size(exported):
    model, out = exported
    session = ort.InferenceSession(str(out / "model.onnx"), providers=["CPUExecutionProvider"])
    g = torch.Generator().manual_seed(5)
    for shape in [(1, 4, 64, 80), (3, 4, 64, 80), (1, 4, 97, 70)]:
        x = torch.randn(*shape, generator=g)
        probs = session.run(["probs"], {"input": x.numpy()})[0]
        assert probs.shape == (shape[0], 6, *shape[2:])
        np.testing.assert_allclose(probs, _probs(model, x), rtol=0, atol=1e-4)
    meta = session.get_modelmeta().custom_metadata_map
    assert json.loads(meta["gtd_thresholds"]) == THRESHOLDS
    assert json.loads(meta["gtd_classes"])[0] == "large_wrap"


@pytest.mark.slow
def test_torchscript_parity(exported):
    model, out = exported
    scripted = torch.jit.load(str(out / "model.ts"))
    for shape in [(2, 4, 64, 80), (1, 4, 71, 66)]:
        x = torch.randn(*shape)
        with torch.no_grad():
            np.testing.assert_allclose(scripted(x).numpy(), _probs(model, x), rtol=0, atol=1e-4)


@pytest.mark.slow
def test_model_card(exported):
    model, out = exported
    card = json.loads((out / "model.json").read_text())
    assert card["model"]["name"] == "lraspp_mobilenet_v3"
    assert card["model"]["options"] == {"in_channels": 4}
    assert card["model"]["parameters"] == sum(p.numel() for p in model.parameters())
    assert card["files"] == {"onnx": "model.onnx", "torchscript": "model.ts"}
    assert card["input"]["shape"] == ["batch", 4, "height", "width"]
    assert card["input"]["channels"] == ["red", "green", "blue", "depth"]
    assert card["input"]["normalization"]["std"] == [0.229, 0.224, 0.225, 0.5]
    assert card["output"]["shape"] == ["batch", 6, "height", "width"]
    assert card["classes"] == ["large_wrap", "small_wrap", "power", "pinch", "precision", "tripod"]
    assert list(card["thresholds"].values()) == THRESHOLDS
    assert card["metrics"] == {"miou": 0.5, "iou": [0.5] * 6, "bad": None}  # NaN is not JSON
    assert card["training"]["config"] == {"recipe": "quickstart", "epochs": 3}
    assert len(card["training"]["checkpoint_sha256"]) == 64
    assert set(card["export"]["parity_max_abs_diff"]) == {"onnx", "torchscript"}
    assert all(d <= 1e-4 for d in card["export"]["parity_max_abs_diff"].values())
    assert card["export"]["reference_noise_max_abs_diff"] < 1e-5  # a continuous model
    assert card["export"]["dynamic_size"] is True


SNIPPET_RUNNER = """
import sys
import importlib.abc

BLOCKED = {"torch", "torchvision", "gtd", "models", "eval", "train", "annotate", "sim_check"}


class Blocker(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"{name} is not importable here")
        return None


sys.meta_path.insert(0, Blocker())
snippet_path, out_path, *args = sys.argv[1:]
sys.argv = ["snippet.py", *args]
scope = {"__name__": "__main__"}
exec(compile(open(snippet_path).read(), "snippet.py", "exec"), scope)
import numpy as np

np.save(out_path, scope["probs"])
np.save(out_path + ".masks.npy", scope["masks"])
assert not BLOCKED & set(m.split(".")[0] for m in sys.modules), "a blocked module was imported"
"""


def run_card_snippet(folder, tmp_path, *args):
    """Run the card's snippet as written, with only onnxruntime, numpy and OpenCV importable
    (python -I, torch and the toolkit blocked); returns (probs, masks)."""
    import subprocess
    import sys

    card = json.loads((folder / "model.json").read_text())
    (tmp_path / "snippet.py").write_text(card["usage"]["onnxruntime"] + "\n")
    (tmp_path / "runner.py").write_text(SNIPPET_RUNNER)
    out = tmp_path / f"probs-{len(list(tmp_path.glob('probs-*.npy')))}.npy"
    subprocess.run(
        [sys.executable, "-I", str(tmp_path / "runner.py"), str(tmp_path / "snippet.py"), str(out)]
        + [str(a) for a in args],
        cwd=folder,
        check=True,
        env={"PATH": "/usr/bin:/bin", "OMP_NUM_THREADS": "1"},
        timeout=120,
    )
    return np.load(out), np.load(str(out) + ".masks.npy")


@pytest.fixture(scope="module")
def exported_rgb(tmp_path_factory):
    """A default export (no --size) of an RGB checkpoint trained at 64x48 with letterbox resizing."""
    root = tmp_path_factory.mktemp("export_rgb")
    torch.manual_seed(0)
    model = build_model("lraspp_mobilenet_v3", in_channels=3)
    for m in model.modules():
        if isinstance(m, nn.Conv2d) and m.out_channels == 6:
            m.weight.data.mul_(20)  # logits over a wide range, where the sigmoid is far from linear
    save_checkpoint(
        root / "best.pt",
        model=model.eval(),
        model_name="lraspp_mobilenet_v3",
        model_kwargs={"in_channels": 3},
        thresholds=THRESHOLDS,
        input_size=(48, 64),
        config={"data": {"size": [48, 64], "resize": "letterbox"}},  # as --config own trains
    )
    out = root / "out"
    assert ex.main([str(root / "best.pt"), "--out", str(out), "--format", "onnx"]) == 0
    return root / "best.pt", out


@pytest.mark.slow
def test_default_export_runs_at_the_training_size(exported_rgb, capsys):
    _, out = exported_rgb
    card = json.loads((out / "model.json").read_text())
    assert card["input"]["shape"] == ["batch", 3, 48, 64]
    assert card["input"]["trained_size"] == card["input"]["run_size"] == [48, 64]
    assert card["export"]["size"] == [48, 64] and card["export"]["size_note"] is None
    assert card["export"]["opset"] >= ex.MIN_OPSET
    snippet = card["usage"]["onnxruntime"]
    assert card["input"]["resize_mode"] == "letterbox"
    for step in (
        "COLOR_BGR2RGB",
        "s = min(48 / H, 64 / W)",
        "interpolation=cv2.INTER_LINEAR",
        "logits[:, :h, :w]",
        "(W, H)",
        "THRESHOLDS",
    ):
        assert step in snippet


@pytest.mark.slow
def test_card_snippet_as_written_matches_the_checkpoint(exported_rgb, tmp_path):
    """The card's snippet, run in a process where only onnxruntime, numpy and OpenCV import, on
    three photos of odd sizes (letterboxed: padded on either side), gives
    `load_predictor(checkpoint)`'s probabilities; so does the export folder's Predictor."""
    import cv2

    from models import load_predictor

    ckpt, out = exported_rgb
    predictor = load_predictor(ckpt)
    rng = np.random.default_rng(7)
    for h, w in [(37, 101), (97, 53), (480, 321)]:
        # smooth photos (as real ones are) with some texture
        base = cv2.resize(rng.integers(0, 256, (6, 8, 3), dtype=np.uint8), (w, h))
        image = np.clip(base + rng.integers(-20, 21, (h, w, 3)), 0, 255).astype(np.uint8)
        path = tmp_path / f"photo_{w}x{h}.png"
        cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
        probs, masks = run_card_snippet(out, tmp_path, path)
        expected = predictor.probs(image)
        assert probs.shape == (6, h, w)
        np.testing.assert_allclose(probs, expected, rtol=0, atol=1e-4)
        assert 0.05 < masks.mean() < 0.95  # the comparison covers both sides of the thresholds
        np.testing.assert_allclose(load_predictor(out).probs(image), expected, rtol=0, atol=1e-4)


@pytest.mark.slow
def test_rgbd_snippet_runs_with_depth(exported, tmp_path):
    import cv2

    from models import load_predictor

    _model, out = exported
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (72, 88, 3), dtype=np.uint8)
    depth_mm = rng.integers(400, 1600, (72, 88)).astype(np.uint16)
    cv2.imwrite(str(tmp_path / "rgb.png"), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    cv2.imwrite(str(tmp_path / "depth.png"), depth_mm)
    probs, _ = run_card_snippet(out, tmp_path, tmp_path / "rgb.png", tmp_path / "depth.png", 0.001)
    depth = depth_mm.astype(np.float32) * np.float32(0.001)
    # this checkpoint records no training size: the card's run size is the export's, (64, 80)
    expected = load_predictor(out).probs(image, depth, size=(64, 80))
    np.testing.assert_allclose(probs, expected, rtol=0, atol=1e-4)


@pytest.mark.slow
def test_other_sizes_say_what_they_change(exported_rgb, tmp_path, capsys):
    ckpt, _ = exported_rgb
    card = ex.export_checkpoint(ckpt, tmp_path / "o", formats=["torchscript"], size=(64, 64))
    assert "trained at 64x48" in card["export"]["size_note"]
    assert card["input"]["run_size"] == [64, 64]
    note = ex.size_change_note((48, 64), size=(48, 64), dynamic_size=True)
    assert "dynamic" in note and "64x48" in note


def test_an_export_into_an_export_folder_replaces_it_whole(tmp_path):
    _checkpoint(tmp_path / "best.pt")
    out = tmp_path / "out"
    out.mkdir()
    (out / "model.onnx").write_bytes(b"an earlier export's graph")
    (out / "notes.txt").write_text("the user's")
    card = ex.export_checkpoint(tmp_path / "best.pt", out, formats=["torchscript"], size=(48, 64))
    assert card["files"] == {"torchscript": "model.ts"}
    assert sorted(p.name for p in out.iterdir()) == ["model.json", "model.ts", "notes.txt"]


@pytest.mark.parametrize(
    ("flag", "value"),
    [
        ("--tolerance", "nan"),
        ("--tolerance", "-1"),
        ("--tolerance", "inf"),
        ("--opset", "1"),
        ("--opset", "0"),
        ("--opset", "100000"),
    ],
)
def test_bad_tolerance_and_opset_are_usage_errors(tmp_path, capsys, flag, value):
    assert ex.main([str(tmp_path / "best.pt"), "--out", str(tmp_path / "o"), flag, value]) == 2
    err = capsys.readouterr().err
    assert flag in err and "Traceback" not in err
    with pytest.raises(ValueError):
        ex.export_checkpoint(tmp_path / "best.pt", tmp_path / "o", **{flag[2:]: float(value)})


@pytest.mark.slow
def test_segnet_exports_with_max_unpooling_and_a_fixed_size(tmp_path):
    """SegNet's unpooling with the encoder's indices survives ONNX and TorchScript export.

    SegNet's output jumps where two values of a pooling window are within float rounding of each
    other (the argmax moves a feature by one pixel), so onnxruntime, which rounds differently from
    PyTorch, can differ by ~1e-3 at a few pixels on some inputs: the export runs with a looser
    tolerance, and the check below is that almost every pixel agrees to 1e-4, which a wrong
    index convention (features in the wrong place everywhere) fails.
    """
    model = _checkpoint(tmp_path / "segnet.pt", name="segnet_vgg16")
    card = ex.export_checkpoint(
        tmp_path / "segnet.pt", tmp_path / "out", size=(64, 64), tolerance=0.05
    )
    assert card["input"]["shape"] == ["batch", 3, 64, 64]
    assert "h, w = 64, 64" in card["usage"]["onnxruntime"]
    x = torch.randn(3, 3, 64, 64, generator=torch.Generator().manual_seed(3))
    ref = _probs(model, x)
    session = ort.InferenceSession(
        str(tmp_path / "out" / "model.onnx"), providers=["CPUExecutionProvider"]
    )
    diff = np.abs(session.run(["probs"], {"input": x.numpy()})[0] - ref)
    assert np.mean(diff > 1e-4) < 0.01 and np.median(diff) < 1e-6
    with torch.no_grad():  # TorchScript runs PyTorch's own kernels: no rounding differences
        scripted = torch.jit.load(str(tmp_path / "out" / "model.ts"))
        np.testing.assert_allclose(scripted(x).numpy(), ref, rtol=0, atol=1e-5)
    with pytest.raises(Exception, match=r"(?i)dimension|shape"):  # the size is fixed in the graph
        session.run(["probs"], {"input": torch.randn(1, 3, 64, 96).numpy()})


@pytest.mark.slow
def test_export_is_refused_when_outputs_differ(tmp_path, monkeypatch, capsys):
    _checkpoint(tmp_path / "best.pt")
    out = tmp_path / "out"
    real = ex.reference_probs
    # a PyTorch reference 1e-3 away stands for an exporter that got an op slightly wrong
    monkeypatch.setattr(ex, "reference_probs", lambda m, xs: [p + 1e-3 for p in real(m, xs)])
    monkeypatch.setattr(ex, "reference_noise", lambda *args: 0.02)  # as for SegNet at 640x480
    rc = ex.main(
        [str(tmp_path / "best.pt"), "--out", str(out), "--format", "torchscript", "--size", "64x48"]
    )
    assert rc == 1
    err = capsys.readouterr().err
    assert err.startswith("error: exported model differs from PyTorch (torchscript by 0.001")
    assert "tolerance 0.0001" in err
    assert "PyTorch's own output moves by 0.02" in err
    assert list(out.iterdir()) == []  # nothing written, no temp folder left


def test_bad_input_gives_an_error_not_a_traceback(tmp_path, capsys):
    assert ex.main([str(tmp_path / "missing.pt"), "--out", str(tmp_path / "o")]) == 2
    assert "missing.pt: checkpoint file not found" in capsys.readouterr().err
    _checkpoint(tmp_path / "best.pt")
    assert (
        ex.main(
            [
                str(tmp_path / "best.pt"),
                "--out",
                str(tmp_path / "o"),
                "--size",
                "48x48",
                "--dynamic",
            ]
        )
        == 2
    )
    assert capsys.readouterr().err.startswith(
        "error: --dynamic: checked at 48x48, but dynamic sizes start at 64 pixels a side"
    )
    assert ex.main([str(tmp_path / "best.pt"), "--out", str(tmp_path / "o"), "--size", "640"]) == 2
