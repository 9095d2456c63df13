"""Tests for models.checkpoint: plain-dict round trip, safety, validation, atomic writes."""

from __future__ import annotations

import argparse
import dataclasses
import pickle

import numpy as np
import pytest
import torch
from torch import nn

from gtd.taxonomy import GRASP_TYPES
from models import CheckpointError, build_model, load_checkpoint, save_checkpoint
from models.checkpoint import blend_weights, read_checkpoint


def _model(name: str = "lraspp_mobilenet_v3", **kwargs) -> nn.Module:
    torch.manual_seed(0)
    model = build_model(name, **kwargs)
    for m in model.modules():  # non-default buffers, so a lost buffer changes the output
        if isinstance(m, nn.BatchNorm2d):
            m.running_mean.normal_(0, 0.1)
            m.running_var.uniform_(0.5, 1.5)
    return model.eval()


@dataclasses.dataclass
class _Config:
    lr: float = 0.01
    sizes: tuple[int, int] = (120, 160)


def test_round_trip_gives_identical_outputs(tmp_path):
    model = _model(in_channels=4)
    path = tmp_path / "best.pt"
    save_checkpoint(
        path,
        model=model,
        model_name="lraspp_mobilenet_v3",
        model_kwargs={"in_channels": 4, "weights": "/somewhere/mobilenet.pth"},
        config=_Config(),
        metrics={"miou": np.float64(0.42), "iou": torch.tensor([0.1] * 6)},
        thresholds=[0.4, 0.5, 0.5, 0.6, 0.5, 0.3],
        extra={"epoch": 7},
    )
    loaded, ckpt = load_checkpoint(path)
    x = torch.randn(1, 4, 64, 48)
    with torch.no_grad():
        assert torch.equal(model(x), loaded(x))
    assert not loaded.training
    assert ckpt["format_version"] == 1
    assert ckpt["model_name"] == "lraspp_mobilenet_v3"
    assert ckpt["model_kwargs"] == {"in_channels": 4}  # the weights path is not needed to rebuild
    assert ckpt["backbone_weights"] == "mobilenet.pth"
    assert ckpt["in_channels"] == 4
    assert ckpt["class_names"] == list(GRASP_TYPES)
    assert ckpt["normalization"]["mean"] == [0.485, 0.456, 0.406, 1.0]
    assert len(ckpt["normalization"]["std"]) == 4
    assert ckpt["thresholds"] == [0.4, 0.5, 0.5, 0.6, 0.5, 0.3]
    assert ckpt["config"] == {"lr": 0.01, "sizes": [120, 160]}
    assert ckpt["metrics"]["miou"] == pytest.approx(0.42)
    assert ckpt["extra"] == {"epoch": 7}
    # a plain dict: readable by anyone with torch.load(weights_only=True)
    plain = torch.load(path, weights_only=True)
    assert set(plain["state_dict"]) == set(model.state_dict())


def test_defaults_and_options_survive(tmp_path):
    model = _model("deeplab_mobilenet_v3", num_classes=6)
    path = tmp_path / "m.pt"
    save_checkpoint(path, model=model, model_name="deeplab_mobilenet_v3", model_kwargs={})
    loaded, ckpt = load_checkpoint(path)
    assert ckpt["thresholds"] == [0.5] * 6
    assert ckpt["normalization"] == {"mean": [0.485, 0.456, 0.406], "std": [0.229, 0.224, 0.225]}
    assert ckpt["config"] is None and ckpt["metrics"] is None
    x = torch.randn(1, 3, 64, 48)
    with torch.no_grad():
        assert torch.equal(model(x), loaded(x))


def test_checkpoint_with_pickled_object_is_refused(tmp_path):
    path = tmp_path / "unsafe.pt"
    save_checkpoint(path, model=_model(), model_name="lraspp_mobilenet_v3", model_kwargs={})
    ckpt = torch.load(path, weights_only=True)
    ckpt["config"] = argparse.Namespace(lr=0.1)  # what a careless trainer might store
    torch.save(ckpt, path)
    with pytest.raises(
        CheckpointError, match=r"unsafe\.pt: refusing to load: .*pickled.*argparse\.Namespace"
    ):
        load_checkpoint(path)


def test_code_executing_pickle_is_refused_without_running(tmp_path):
    ran = []

    class Payload:
        def __reduce__(self):
            return (ran.append, ("executed",))

    path = tmp_path / "evil.pt"
    torch.save({"format_version": 1, "state_dict": Payload()}, path)
    with pytest.raises(
        CheckpointError, match=r"evil\.pt: refusing to load: .*pickled.*GLOBAL getattr"
    ):
        load_checkpoint(path)
    raw = tmp_path / "raw.pkl"  # a bare pickle, not torch's zip format
    with raw.open("wb") as f:
        pickle.dump({"state_dict": Payload()}, f, protocol=2)
    with pytest.raises(
        CheckpointError, match=r"raw\.pkl: (refusing to load|not a readable torch checkpoint)"
    ):
        load_checkpoint(raw)
    assert ran == []


def test_bad_files_give_clear_errors(tmp_path):
    with pytest.raises(CheckpointError, match=r"nothere\.pt: checkpoint file not found"):
        load_checkpoint(tmp_path / "nothere.pt")
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match=r"junk\.pt: not a readable torch checkpoint"):
        load_checkpoint(junk)
    state_only = tmp_path / "state.pt"
    torch.save(_model().state_dict(), state_only)
    with pytest.raises(
        CheckpointError, match=r"state\.pt: not a GTD model checkpoint: missing format_version"
    ):
        load_checkpoint(state_only)


def test_version_name_and_weights_are_checked(tmp_path):
    path = tmp_path / "m.pt"
    good = save_checkpoint(path, model=_model(), model_name="lraspp_mobilenet_v3", model_kwargs={})
    for change, message in [
        ({"format_version": 99}, "format version 99 is not supported"),
        ({"model_name": "resnet9000"}, "unknown model 'resnet9000'"),
        ({"model_kwargs": {"in_channels": 4}}, "weights do not fit 'lraspp_mobilenet_v3'"),
        ({"model_kwargs": {"colour": "red"}}, "cannot rebuild 'lraspp_mobilenet_v3'"),
    ]:
        bad = tmp_path / "bad.pt"
        torch.save({**good, **change}, bad)
        with pytest.raises(CheckpointError, match=rf"bad\.pt: .*{message}"):
            load_checkpoint(bad)
    assert read_checkpoint(path)["model_name"] == "lraspp_mobilenet_v3"


def test_save_rejects_values_that_would_not_load(tmp_path):
    kwargs = {"model": _model(), "model_name": "lraspp_mobilenet_v3", "model_kwargs": {}}
    with pytest.raises(TypeError, match=r"config\.optimizer: a SGD cannot be stored"):
        save_checkpoint(
            tmp_path / "a.pt",
            **kwargs,
            config={"optimizer": torch.optim.SGD([nn.Parameter(torch.ones(1))], lr=1)},
        )
    with pytest.raises(ValueError, match="thresholds must be one number or 6 numbers"):
        save_checkpoint(tmp_path / "a.pt", **kwargs, thresholds=[0.5] * 5)
    with pytest.raises(ValueError, match="normalization has 4 means"):
        save_checkpoint(
            tmp_path / "a.pt", **kwargs, normalization={"mean": [0] * 4, "std": [1] * 4}
        )
    with pytest.raises(ValueError, match="unknown model"):
        save_checkpoint(tmp_path / "a.pt", model=_model(), model_name="x", model_kwargs={})
    assert list(tmp_path.iterdir()) == []


def test_save_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "best.pt"
    model = _model()
    save_checkpoint(
        path, model=model, model_name="lraspp_mobilenet_v3", model_kwargs={}, extra={"epoch": 1}
    )
    real_save = torch.save

    def crash(obj, f, *args, **kwargs):
        real_save({"partial": torch.zeros(3)}, f)
        raise KeyboardInterrupt  # interrupted mid-write

    monkeypatch.setattr(torch, "save", crash)
    with pytest.raises(KeyboardInterrupt):
        save_checkpoint(
            path, model=model, model_name="lraspp_mobilenet_v3", model_kwargs={}, extra={"epoch": 2}
        )
    monkeypatch.undo()
    assert [p.name for p in tmp_path.iterdir()] == ["best.pt"]  # no temp file left behind
    assert read_checkpoint(path)["extra"] == {"epoch": 1}  # the old checkpoint is intact


def test_wrapped_models_are_unwrapped(tmp_path):
    model = _model()

    class Wrapper(nn.Module):  # like DistributedDataParallel: the network is `.module`
        def __init__(self, module):
            super().__init__()
            self.module = module

    save_checkpoint(
        tmp_path / "w.pt", model=Wrapper(model), model_name="lraspp_mobilenet_v3", model_kwargs={}
    )
    loaded, _ = load_checkpoint(tmp_path / "w.pt")
    x = torch.randn(1, 3, 64, 48)
    with torch.no_grad():
        assert torch.equal(model(x), loaded(x))


def test_pickled_code_is_named_and_not_run(tmp_path):
    import os

    class System:
        def __reduce__(self):
            return (os.system, ("echo pwned > " + str(tmp_path / "ran"),))

    path = tmp_path / "evil.pt"
    torch.save({"format_version": 1, "state_dict": System()}, path)
    with pytest.raises(CheckpointError) as err:
        load_checkpoint(path)
    message = str(err.value)
    assert message.startswith(f"{path}: refusing to load: the file holds pickled Python code")
    assert "GLOBAL posix.system" in message or "GLOBAL nt.system" in message
    assert "which were not run" in message
    assert not (tmp_path / "ran").exists()


def test_empty_and_truncated_files_say_why(tmp_path):
    empty = tmp_path / "empty.pt"
    empty.write_bytes(b"")
    with pytest.raises(CheckpointError, match=r"empty\.pt: the file is empty \(0 bytes\)"):
        load_checkpoint(empty)
    path = tmp_path / "m.pt"
    save_checkpoint(path, model=_model(), model_name="lraspp_mobilenet_v3", model_kwargs={})
    cut = tmp_path / "cut.pt"
    cut.write_bytes(path.read_bytes()[:200])
    with pytest.raises(CheckpointError, match=r"cut\.pt: not a readable torch checkpoint: \S"):
        load_checkpoint(cut)
    with pytest.raises(CheckpointError, match="is a folder"):
        load_checkpoint(tmp_path)


def test_a_checkpoint_cannot_point_the_loader_at_a_weights_file(tmp_path, monkeypatch):
    import models.networks as networks

    opened = []
    monkeypatch.setattr(networks, "load_backbone_weights", lambda net, p: opened.append(p))
    path = tmp_path / "m.pt"
    good = save_checkpoint(path, model=_model(), model_name="lraspp_mobilenet_v3", model_kwargs={})
    assert "weights" not in good["model_kwargs"]
    secret = tmp_path / "elsewhere.pth"
    torch.save({}, secret)
    torch.save({**good, "model_kwargs": {"weights": str(secret)}}, path)
    model, _ = load_checkpoint(path)  # builds from the state dict alone
    assert opened == [] and isinstance(model, nn.Module)


def test_blend_weights_mixes_floats_keeps_counters_and_leaves_inputs_alone():
    a = nn.Sequential(nn.Conv2d(3, 4, 3), nn.BatchNorm2d(4))
    b = nn.Sequential(nn.Conv2d(3, 4, 3), nn.BatchNorm2d(4))
    b[1].num_batches_tracked.fill_(7)
    sa, sb = a.state_dict(), b.state_dict()
    before = {k: v.clone() for k, v in sa.items()}
    mixed = blend_weights(sa, sb, alpha=0.25)
    w = mixed["0.weight"]
    assert torch.allclose(w, 0.75 * sa["0.weight"] + 0.25 * sb["0.weight"])
    assert int(mixed["1.num_batches_tracked"]) == 7
    assert all(torch.equal(sa[k], before[k]) for k in sa)
    assert torch.equal(blend_weights(sa, sb, alpha=1.0)["0.weight"], sb["0.weight"])
    nn.Sequential(nn.Conv2d(3, 4, 3), nn.BatchNorm2d(4)).load_state_dict(mixed)


def test_blend_weights_refuses_other_networks_and_bad_alpha():
    sa = nn.Conv2d(3, 4, 3).state_dict()
    with pytest.raises(ValueError, match="shape"):
        blend_weights(sa, nn.Conv2d(3, 5, 3).state_dict(), alpha=0.5)
    with pytest.raises(ValueError, match="keys"):
        blend_weights(sa, nn.Conv2d(3, 4, 3, bias=False).state_dict(), alpha=0.5)
    with pytest.raises(ValueError, match="alpha"):
        blend_weights(sa, sa, alpha=1.5)
