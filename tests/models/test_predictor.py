"""Tests for models.predictor: one contract for a loaded model (checkpoint or gtd-export folder)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from torch import nn

import models
from gtd.taxonomy import GRASP_TYPES
from gtd.transforms import ToTensor, default_normalization
from models import PredictorError, load_predictor, predictor_from_model
from tests.tiny_data import make_checkpoint

THRESHOLDS = [0.3, 0.4, 0.5, 0.5, 0.6, 0.7]
NAME = "lraspp_mobilenet_v3"


def _image(h: int = 96, w: int = 128, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _model(in_channels: int = 3) -> nn.Module:
    torch.manual_seed(0)
    model = models.build_model(NAME, in_channels=in_channels)
    for m in model.modules():
        if isinstance(m, nn.Conv2d) and m.out_channels == 6:
            m.weight.data.mul_(20)  # spread the random logits over the whole [0, 1] range
    return model.eval()


def _save(path: Path, *, in_channels: int = 3, input_size=(48, 64), **kw) -> nn.Module:
    return make_checkpoint(
        path,
        name=NAME,
        in_channels=in_channels,
        seed=0,
        model_kwargs={"in_channels": in_channels},
        spread_logits=True,
        thresholds=THRESHOLDS,
        input_size=input_size,
        **kw,
    )


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("ckpt") / "best.pt"
    _save(path)
    return path


def _shapes_seen(predictor: models.Predictor) -> list[tuple[int, ...]]:
    seen: list[tuple[int, ...]] = []
    predictor.module.register_forward_pre_hook(lambda _m, args: seen.append(tuple(args[0].shape)))
    return seen


def test_checkpoint_attributes(checkpoint: Path) -> None:
    p = load_predictor(checkpoint)
    assert p.backend == "torch" and p.name == NAME and p.in_channels == 3
    assert p.class_names == tuple(GRASP_TYPES)
    assert p.thresholds.dtype == np.float32 and p.thresholds.tolist() == pytest.approx(THRESHOLDS)
    assert p.normalization == default_normalization(3)
    assert p.input_size == (48, 64)
    assert p.source == str(checkpoint) and not p.module.training


def test_probs_run_at_the_training_size_and_come_back_at_the_frames(checkpoint: Path) -> None:
    p = load_predictor(checkpoint)
    seen = _shapes_seen(p)
    image = _image()
    before = image.copy()
    trained = p.probs(image)
    assert trained.shape == (6, 96, 128) and trained.dtype == np.float32
    assert trained.min() >= 0 and trained.max() <= 1
    native = p.probs(image, size="native")
    chosen = p.probs(image, size=(30, 40))
    assert seen == [(1, 3, 48, 64), (1, 3, 96, 128), (1, 3, 30, 40)]
    assert chosen.shape == native.shape == (6, 96, 128)
    assert np.abs(trained - native).max() > 1e-3  # the size matters: it is not a no-op
    np.testing.assert_array_equal(image, before)


def test_native_size_is_the_plain_network_output(checkpoint: Path) -> None:
    p = load_predictor(checkpoint)
    image = _image(40, 56)
    norm = default_normalization(3)
    x = ToTensor(mean=norm["mean"], std=norm["std"])({"image": image})["image"][None]
    with torch.inference_mode():
        expected = torch.sigmoid(p.module.eval()(x))[0].numpy()  # (6, H, W)
    np.testing.assert_array_equal(p.probs(image, size="native"), expected)


@pytest.mark.parametrize("in_channels", [3, 4])
def test_preprocess_is_trainings_to_tensor_bit_for_bit(in_channels: int) -> None:
    norm = default_normalization(in_channels)
    p = predictor_from_model(
        _model(in_channels), name=NAME, in_channels=in_channels, normalization=norm
    )
    image = _image(24, 32)
    depth = np.random.default_rng(1).uniform(0, 2, (24, 32)).astype(np.float32)
    x = p.preprocess(image, depth)
    ref = ToTensor(mean=norm["mean"], std=norm["std"], use_depth=in_channels == 4)(
        {"image": image, "depth": depth}
    )["image"]
    assert x.dtype == np.float32 and x.shape == (in_channels, 24, 32)
    np.testing.assert_array_equal(x, ref.numpy())


def test_probs_batch_resizes_like_eval_and_matches_probs(checkpoint: Path) -> None:
    p = load_predictor(checkpoint)
    images = [_image(seed=s) for s in range(2)]
    batch = torch.from_numpy(np.stack([p.preprocess(im) for im in images]))
    out = p.probs_batch(batch)
    assert out.shape == (2, 6, 96, 128)
    for k, im in enumerate(images):
        np.testing.assert_allclose(out[k].numpy(), p.probs(im), atol=1e-6)
    small = p.probs_batch(batch, out_size=(48, 64))
    assert small.shape == (2, 6, 48, 64)


def test_rgbd_needs_depth_rgb_ignores_it(tmp_path: Path) -> None:
    _save(tmp_path / "rgbd.pt", in_channels=4)
    p = load_predictor(tmp_path / "rgbd.pt")
    assert p.in_channels == 4
    image = _image()
    with pytest.raises(PredictorError, match="RGB-D"):
        p.probs(image)
    with pytest.raises(PredictorError, match="does not match"):
        p.probs(image, np.zeros((10, 10), np.float32))
    near = p.probs(image, np.full((96, 128), 0.5, np.float32))
    far = p.probs(image, np.full((96, 128), 1.5, np.float32))
    assert np.abs(near - far).max() > 0  # depth reaches the network
    rgb = load_predictor(tmp_path / "rgbd.pt")
    assert rgb.probs(image, np.ones((96, 128), np.float32)).shape == (6, 96, 128)


def test_old_checkpoints_take_the_size_from_the_training_config(tmp_path: Path) -> None:
    _save(tmp_path / "old.pt", input_size=None, config={"data": {"size": [24, 40]}})
    assert load_predictor(tmp_path / "old.pt").input_size == (24, 40)
    _save(tmp_path / "none.pt", input_size=None)
    p = load_predictor(tmp_path / "none.pt")
    assert p.input_size is None
    seen = _shapes_seen(p)
    p.probs(_image(32, 48))
    assert seen == [(1, 3, 32, 48)]  # no recorded size: the frame's own


def test_load_errors_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(PredictorError, match=r"none.pt: checkpoint file not found"):
        load_predictor(tmp_path / "none.pt")
    (tmp_path / "junk.pt").write_bytes(b"\0" * 32)
    with pytest.raises(PredictorError, match=r"junk.pt"):
        load_predictor(tmp_path / "junk.pt")
    torch.save({"a": 1}, tmp_path / "foreign.pt")
    with pytest.raises(PredictorError, match=r"foreign.pt: not a GTD model checkpoint"):
        load_predictor(tmp_path / "foreign.pt")
    path = tmp_path / "classes.pt"
    _save(path)
    ckpt = torch.load(path, weights_only=True)
    ckpt["class_names"] = [f"c{k}" for k in range(6)]
    torch.save(ckpt, path)
    with pytest.raises(PredictorError, match=r"classes.pt: the model's classes"):
        load_predictor(path)
    ckpt["class_names"] = list(GRASP_TYPES)
    ckpt["thresholds"] = [0.5, 2.0, 0.5, 0.5, 0.5, 0.5]
    torch.save(ckpt, path)
    with pytest.raises(PredictorError, match=r"classes.pt: thresholds must be .* \[0, 1\]"):
        load_predictor(path)
    with pytest.raises(PredictorError, match=r"no model.json \(a gtd-export folder[^;]*$"):
        load_predictor(tmp_path)
    run = tmp_path / "run"  # a gtd-train run folder given for its checkpoint
    run.mkdir()
    _save(run / "best.pt")
    with pytest.raises(PredictorError, match=r"no model.json .*run folder: pass .*run/best.pt$"):
        load_predictor(run)
    with pytest.raises(ValueError, match=r"is a folder, .*run folder: pass .*run/best.pt$"):
        models.read_checkpoint(run)


def test_bad_sizes_and_images_are_errors(checkpoint: Path) -> None:
    p = load_predictor(checkpoint)
    for size in ("big", (0, 4), (1.5, 3), (1, 2, 3)):
        with pytest.raises(PredictorError, match="size must be"):
            p.probs(_image(), size=size)  # type: ignore[arg-type]
    with pytest.raises(PredictorError, match="uint8"):
        p.probs(_image().astype(np.float32))
    with pytest.raises(PredictorError, match=r"\(H, W, 3\)"):
        p.probs(np.zeros((8, 8), np.uint8))


def test_resolve_thresholds_one_parser() -> None:
    r = models.resolve_thresholds
    assert r(None).tolist() == [0.5] * 6
    assert r(0.25).tolist() == [0.25] * 6
    assert r(THRESHOLDS).tolist() == THRESHOLDS
    assert r(dict(zip(GRASP_TYPES, THRESHOLDS, strict=True))).tolist() == THRESHOLDS
    for bad, message in (
        ([0.5] * 5, "one number or 6"),
        ([0.5] * 5 + [float("nan")], "finite"),
        (-0.1, r"\[0, 1\]"),
        ({"large_wrap": 0.5}, "no threshold for small_wrap"),
        ({**dict.fromkeys(GRASP_TYPES, 0.5), "grip": 0.5}, "unknown classes grip"),
        ("0.5", "numbers"),
        (["a"] * 6, "numbers"),
    ):
        with pytest.raises(ValueError, match=message):
            r(bad)


def test_loading_an_export_or_the_thresholds_does_not_import_torch() -> None:
    code = (
        "import sys, models; models.resolve_thresholds(0.5); models.load_predictor; "
        "from models.predictor import Predictor; assert 'torch' not in sys.modules, 'torch'"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parents[2])


# ------------------------------------------------------------------------------ ONNX folders

ort = pytest.importorskip("onnxruntime")


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A real gtd-export folder (dynamic size) of a checkpoint trained "at" 48x64 (one export,
    15-40 s, shared by the tests below)."""
    pytest.importorskip("onnx")
    from models import export as ex

    root = tmp_path_factory.mktemp("export")
    _save(root / "best.pt")
    out = root / "out"
    assert ex.main([str(root / "best.pt"), "--out", str(out), "--size", "64x80", "--dynamic"]) == 0
    return root / "best.pt", out


@pytest.mark.slow
def test_export_folder_loads_with_the_same_contract(exported: tuple[Path, Path]) -> None:
    ckpt, folder = exported
    t, o = load_predictor(ckpt), load_predictor(folder, threads=1)
    assert o.backend == "onnx" and o.fixed_size is None
    for attr in ("name", "in_channels", "class_names", "normalization", "input_size"):
        assert getattr(o, attr) == getattr(t, attr), attr
    np.testing.assert_array_equal(o.thresholds, t.thresholds)
    assert load_predictor(folder / "model.json").backend == "onnx"
    assert load_predictor(folder / "model.onnx").backend == "onnx"
    card = json.loads((folder / "model.json").read_text())
    assert card["input"]["trained_size"] == [48, 64]


@pytest.mark.slow
def test_export_folder_gives_the_checkpoints_probabilities(exported: tuple[Path, Path]) -> None:
    ckpt, folder = exported
    t, o = load_predictor(ckpt), load_predictor(folder, threads=1)
    image = _image()
    np.testing.assert_allclose(
        o.probs(image, size="native"), t.probs(image, size="native"), atol=1e-4
    )
    # at the training size both resize the logits back, then take the sigmoid
    np.testing.assert_allclose(o.probs(image), t.probs(image), atol=1e-4)
    batch = torch.from_numpy(o.preprocess(image)[None])
    np.testing.assert_allclose(o.probs_batch(batch)[0].numpy(), o.probs(image), atol=1e-6)


def _static_onnx(folder: Path, *, size: tuple[int, int] = (8, 10), **card_changes) -> Path:
    """A hand-built static-size ONNX model (1x1 conv + sigmoid) and its card."""
    onnx = pytest.importorskip("onnx")
    from onnx import TensorProto, helper, numpy_helper

    weight = np.random.default_rng(0).normal(size=(6, 3, 1, 1)).astype(np.float32)
    graph = helper.make_graph(
        [
            helper.make_node("Conv", ["input", "w"], ["logits"]),
            helper.make_node("Sigmoid", ["logits"], ["probs"]),
        ],
        "tiny",
        [helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, *size])],
        [helper.make_tensor_value_info("probs", TensorProto.FLOAT, [1, 6, *size])],
        [numpy_helper.from_array(weight, "w")],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    folder.mkdir(parents=True, exist_ok=True)
    onnx.save(model, str(folder / "model.onnx"))
    card = {
        "format": "gtd-model-card-v1",
        "model": {"name": NAME},
        "files": {"onnx": "model.onnx"},
        "input": {"normalization": default_normalization(3), "trained_size": list(size)},
        "classes": list(GRASP_TYPES),
        "thresholds": dict(zip(GRASP_TYPES, THRESHOLDS, strict=True)),
    }
    card.update(card_changes)
    (folder / "model.json").write_text(json.dumps(card))
    return folder


def test_static_onnx_runs_only_at_its_size(tmp_path: Path) -> None:
    p = load_predictor(_static_onnx(tmp_path / "static"))
    assert p.fixed_size == (8, 10) and p.input_size == (8, 10)
    probs = p.probs(_image(16, 20))  # "trained": resized to the graph's size and back
    assert probs.shape == (6, 16, 20)
    with pytest.raises(PredictorError, match="fixed input size of 10x8"):
        p.probs(_image(16, 20), size="native")
    assert p.probs(_image(8, 10), size="native").shape == (6, 8, 10)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"format": "other"}, "not a gtd-export model card"),
        ({"classes": ["a"] * 6}, "the model's classes"),
        ({"files": {"onnx": "missing.onnx"}}, "ONNX file not found"),
        ({"files": {"onnx": "../x.onnx"}}, "must be a file name"),
        ({"input": {"normalization": default_normalization(4)}}, "does not take the card's 4"),
        ({"thresholds": {"large_wrap": 0.5}}, "thresholds"),
        ({"model": {}}, "lacks or mangles"),
    ],
)
def test_bad_export_folders_are_named_errors(tmp_path: Path, changes: dict, message: str) -> None:
    folder = _static_onnx(tmp_path / "bad", **changes)
    with pytest.raises(PredictorError, match=message) as info:
        load_predictor(folder)
    assert info.value.path is not None and "bad" in info.value.path


def test_letterbox_fits_the_frame_with_its_aspect_and_crops_the_padding(tmp_path: Path) -> None:
    """A letterbox checkpoint (data.resize: letterbox) runs a portrait frame fitted inside its
    training size, padded with black, and crops the padding's logits off."""
    import torch.nn.functional as F

    from gtd.transforms import letterbox_size

    model = _save(tmp_path / "lb.pt", config={"data": {"size": [48, 64], "resize": "letterbox"}})
    p = load_predictor(tmp_path / "lb.pt")
    assert p.resize == "letterbox" and p.describe()["resize"] == "letterbox"
    image = _image(90, 40)  # portrait: fitted to 21x48 inside 64x48
    assert letterbox_size((90, 40), (48, 64)) == (48, 21)
    x = torch.from_numpy(p.preprocess(image))[None]
    inner = F.interpolate(x, size=(48, 21), mode="bilinear", align_corners=False)
    canvas = torch.from_numpy(-p._mean / p._std).expand(1, 3, 48, 64).clone()
    canvas[..., :48, :21] = inner
    with torch.no_grad():
        logits = model(canvas)[..., :48, :21]
    expected = torch.sigmoid(
        F.interpolate(logits, size=(90, 40), mode="bilinear", align_corners=False)
    )[0].numpy()
    np.testing.assert_allclose(p.probs(image), expected, atol=1e-6)
    _save(tmp_path / "st.pt")  # the same weights, stretched
    stretched = load_predictor(tmp_path / "st.pt")
    assert stretched.resize == "stretch"
    assert np.abs(stretched.probs(image) - p.probs(image)).max() > 1e-3
    frame = _image(48, 64)  # a frame of the training size: letterbox and stretch agree
    np.testing.assert_allclose(stretched.probs(frame), p.probs(frame), atol=1e-6)


def test_a_declared_input_size_above_the_pixel_limit_is_refused_before_allocating(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A checkpoint claiming [65536, 65536] (51 GB at analysis) is refused when loaded."""
    from gtd.io import LimitError
    from sim_check.vision.analyze import main as analyze

    path = tmp_path / "huge.pt"
    _save(path, input_size=(65536, 65536))
    with pytest.raises(LimitError, match=r"huge\.pt: declared input size of 65536x65536"):
        load_predictor(path)
    image = tmp_path / "x.png"
    from gtd.io import write_png

    write_png(image, _image(24, 32))
    argv = [str(image), "--checkpoint", str(path), "--out", str(tmp_path / "o")]
    assert analyze(argv) == 2
    assert "huge.pt: declared input size" in capsys.readouterr().err
    ok = tmp_path / "ok.pt"
    _save(ok, input_size=(48, 64))
    p = load_predictor(ok)
    with pytest.raises(LimitError, match="network input of 65536x65536"):
        p.probs(_image(24, 32), size=(65536, 65536))
    assert analyze([*argv[:2], str(ok), *argv[3:], "--max-pixels", "1000"]) == 2
    assert "above the limit of 1000 pixels" in capsys.readouterr().err
