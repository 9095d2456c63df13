"""The command layer: exit codes of `@command`, and the shared option parsers."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gtd.command import (
    add_device_option,
    add_max_pixels_option,
    add_network_size_option,
    add_progress_option,
    add_shard_option,
    apply_limits,
    command,
    parse_network_size,
    parse_threshold,
    resolve_device,
)
from gtd.errors import CheckFailed, ConfigError, DatasetError
from gtd.io import DEFAULT_MAX_PIXELS, LockedError, max_pixels, writer_lock
from gtd.roi import clip_roi, positive
from gtd.shard import Shard


def _main(exc: BaseException | None, code: int = 0):
    @command
    def main(argv=None):
        if exc is not None:
            raise exc
        return code

    return main


def test_exit_codes(capsys):
    assert _main(None, 0)([]) == 0
    assert _main(None, 1)([]) == 1
    assert _main(DatasetError("a.png", "broken"))([]) == 2
    assert capsys.readouterr().err == "error: a.png: broken\n"
    assert _main(CheckFailed("m.onnx", "parity 1e-2"))([]) == 1
    assert _main(FileNotFoundError(2, "No such file or directory", "x/y"))([]) == 2
    assert capsys.readouterr().err.splitlines()[-1] == "error: x/y: No such file or directory"
    assert _main(KeyboardInterrupt())([]) == 130


def test_other_errors_are_bugs_with_a_traceback():
    """A plain ValueError (or anything not a GtdError/OSError) is not bad input: it propagates."""
    with pytest.raises(ValueError, match="internal"):
        _main(ValueError("internal"))([])
    with pytest.raises(KeyError):
        _main(KeyError("k"))([])


def test_usage_errors_are_returned(capsys):
    @command
    def main(argv=None):
        p = argparse.ArgumentParser(prog="x")
        add_shard_option(p)
        p.parse_args(argv)
        return 0

    assert main(["--shard", "3/2"]) == 2
    assert "argument --shard" in capsys.readouterr().err
    assert main(["--help"]) == 0


def test_max_pixels_is_reset_after_the_call():
    @command
    def main(argv=None):
        p = argparse.ArgumentParser()
        add_max_pixels_option(p)
        apply_limits(p.parse_args(argv))
        assert max_pixels() == 100
        raise DatasetError("f", "x")

    assert main(["--max-pixels", "100"]) == 2
    assert max_pixels() == DEFAULT_MAX_PIXELS


def test_device():
    assert resolve_device("cpu").type == "cpu"
    assert resolve_device("auto").type in ("cpu", "cuda")
    with pytest.raises(ConfigError, match="--device 'nope'"):
        resolve_device("nope")
    p = argparse.ArgumentParser()
    add_device_option(p)
    assert p.parse_args([]).device == "auto"


def test_network_size(capsys):
    assert parse_network_size("trained") == "trained"
    assert parse_network_size("native") == "native"
    assert parse_network_size("320x240") == (240, 320)
    assert parse_network_size("checkpoint") == "trained"  # gtd-eval's former keyword
    assert "deprecated" in capsys.readouterr().err
    with pytest.raises(ConfigError, match="'trained', 'native' or WIDTHxHEIGHT"):
        parse_network_size("big")
    p = argparse.ArgumentParser()
    add_network_size_option(p)
    assert p.parse_args([]).size == "trained"
    assert p.parse_args(["--size", "64x48"]).size == (48, 64)


def test_shard_option():
    p = argparse.ArgumentParser()
    add_shard_option(p)
    assert p.parse_args([]).shard == Shard()
    assert p.parse_args(["--shard", "1/4"]).shard == Shard(1, 4)


@pytest.mark.parametrize(
    "module", ["gtd.synth", "eval.cli", "eval.predict", "sim_check.vision.analyze"]
)
def test_every_command_with_a_progress_bar_takes_no_progress(module):
    import importlib

    parser = importlib.import_module(module).build_parser()
    flags = {a.dest: a.option_strings for a in parser._actions}
    assert flags["no_progress"][0] == "--no-progress"
    p = argparse.ArgumentParser()
    add_progress_option(p, "--quiet")  # gtd-synth's older name still works
    assert p.parse_args(["--quiet"]).no_progress and not p.parse_args([]).no_progress


@pytest.mark.parametrize("bad", ["nan", "inf", "-1", "0", "1", "x", "1e400"])
def test_threshold_refuses(bad):
    with pytest.raises(ConfigError, match="--threshold"):
        parse_threshold(bad)


def test_threshold_and_positive_rule():
    assert parse_threshold("0.4") == 0.4
    probs = np.array([[[0.5, 0.50001, 0.2]]], np.float32)
    assert positive(probs, 0.5).tolist() == [[[False, True, False]]]  # torchmetrics: prob > t
    six = np.full((6, 1, 2), 0.5, np.float32)
    assert positive(six, [0.4] * 3 + [0.6] * 3)[:, 0, 0].tolist() == [True] * 3 + [False] * 3


def test_clip_roi():
    assert clip_roi((-5, -5, 20, 20), (10, 15)) == (0, 0, 15, 10)
    assert clip_roi((2.5, 1.2, 3.0, 2.0), (10, 10)) == (2, 1, 4, 3)  # the pixels it touches
    for bad in (
        (100, 0, 5, 5),
        (0, 0, 0, 5),
        (0, 0, 5),
        (0, float("nan"), 2, 2),
        (1e308, 0, 1e308, 10),
    ):
        with pytest.raises(ValueError, match="roi"):
            clip_roi(bad, (10, 10))
    with pytest.raises(ValueError, match="at least 2x2"):
        clip_roi((9, 0, 5, 5), (10, 10), min_size=2)


def test_writer_lock_refuses_a_second_writer(tmp_path):
    lock = tmp_path / "w.lock"
    with writer_lock(lock, what="the folder"):
        assert str(os.getpid()) in lock.read_text()
        held = f"process {os.getpid()} .* is writing the folder"
        with pytest.raises(LockedError, match=held), writer_lock(lock, what="the folder"):
            pass
    with writer_lock(lock):  # released
        pass


def test_a_killed_writers_lock_is_stale(tmp_path):
    lock = tmp_path / "w.lock"
    code = (
        "import os, sys\n"
        "from gtd.io import writer_lock\n"
        f"with writer_lock({str(lock)!r}):\n"
        "    os._exit(9)\n"  # killed while holding it: no cleanup runs
    )
    root = Path(__file__).resolve().parents[2]
    done = subprocess.run([sys.executable, "-c", code], cwd=root, check=False)
    assert done.returncode == 9 and lock.read_text().strip()  # the file records the dead pid
    with writer_lock(lock):
        assert str(os.getpid()) in lock.read_text()
