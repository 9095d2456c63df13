"""Tests for models.export (`gtd-export`): ONNX and TorchScript parity, the model card, refusal."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from models import export as ex
from models import predictor_from_model
from tests.tiny_data import make_checkpoint

onnx = pytest.importorskip("onnx")
ort = pytest.importorskip("onnxruntime")

THRESHOLDS = [0.3, 0.4, 0.5, 0.5, 0.6, 0.7]


def _checkpoint(path, name="lraspp_mobilenet_v3", in_channels=3):
    # random BatchNorm statistics, and heads spread over [0, 1] so the parity checks see it all
    return make_checkpoint(
        path,
        name=name,
        in_channels=in_channels,
        model_kwargs={"in_channels": in_channels},
        spread_logits=True,
        randomize_batchnorm=True,
        config={"recipe": "quickstart", "epochs": 3},
        metrics={"miou": 0.5, "iou": [0.5] * 6, "bad": float("nan")},
        thresholds=THRESHOLDS,
    )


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


@pytest.mark.slow
def test_usage_snippet_runs_and_matches_the_predictor(exported, monkeypatch):
    model, out = exported
    card = json.loads((out / "model.json").read_text())
    snippet = card["usage"]["onnxruntime"]
    assert len(snippet.splitlines()) == 5
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (72, 88, 3), dtype=np.uint8)
    depth = rng.uniform(0.4, 1.6, (72, 88)).astype(np.float32)
    monkeypatch.chdir(out)
    scope = {"image": image, "depth": depth}
    exec(snippet, scope)
    predictor = predictor_from_model(
        model.eval(), name="m", in_channels=4, normalization=card["input"]["normalization"]
    )
    expected = predictor.probs(image, depth, size="native")
    np.testing.assert_allclose(scope["probs"], expected, rtol=0, atol=1e-4)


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
    assert "(64, 64, 3) uint8 RGB" in card["usage"]["onnxruntime"]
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
    assert "dynamic sizes start at 64" in capsys.readouterr().err
    assert ex.main([str(tmp_path / "best.pt"), "--out", str(tmp_path / "o"), "--size", "640"]) == 2
