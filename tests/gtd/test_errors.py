"""The error hierarchy, the `error: FILE: reason` line and the one `--size` parser."""

from __future__ import annotations

import argparse
import errno
import pickle
from pathlib import Path

import pytest

from gtd.errors import (
    CheckFailed,
    ConfigError,
    DatasetError,
    GtdError,
    LabelmeError,
    LimitError,
    error_line,
    report_error,
)
from gtd.sizes import format_size, parse_size, size_type


def test_hierarchy_and_messages():
    for cls in (DatasetError, LabelmeError, LimitError, ConfigError, CheckFailed):
        assert issubclass(cls, GtdError) and issubclass(cls, ValueError)
    e = DatasetError("a/b.json", "bad key 'x'")
    assert (e.path, e.reason, str(e)) == ("a/b.json", "bad key 'x'", "a/b.json: bad key 'x'")
    assert str(ConfigError("no path here")) == "no path here" and ConfigError("x").path is None
    again = pickle.loads(pickle.dumps(LimitError("m.png", "too big")))
    assert type(again) is LimitError and str(again) == "m.png: too big"


def test_exit_codes_and_one_line(capsys):
    assert report_error(DatasetError("d", "broken")) == 2
    assert capsys.readouterr().err == "error: d: broken\n"
    assert report_error(CheckFailed("parity off")) == 1
    assert report_error(ValueError("plain")) == 2
    assert report_error(IsADirectoryError(errno.EISDIR, "Is a directory", "out.json")) == 2
    assert capsys.readouterr().err.splitlines()[-1] == "error: out.json: Is a directory"
    assert report_error(KeyboardInterrupt()) == 130
    # os.replace names the destination second
    err = PermissionError(errno.EACCES, "Permission denied", ".tmp123", None, "dest.json")
    assert error_line(err) == "error: dest.json: Permission denied"
    assert error_line(GtdError("two\nlines")) == "error: two lines"


def test_an_output_folder_that_is_a_file_is_named_as_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("out").write_text("a file, given as --out")
    with pytest.raises(FileExistsError) as caught:
        Path("out").mkdir(parents=True, exist_ok=True)
    assert error_line(caught.value) == "error: out: exists and is a file, not a folder"
    exists = FileExistsError(errno.EEXIST, "File exists", "src.png", None, "out")  # os.link
    assert error_line(exists) == "error: out: File exists"


def test_size_is_width_by_height_and_python_gets_h_w():
    assert parse_size("640x480") == (480, 640)
    assert parse_size(" 320X240 ") == (240, 320)
    assert format_size((240, 320)) == "320x240"
    for bad in ("640", "ax480", "640x480x3", "0x10", "-4x4"):
        with pytest.raises(GtdError, match="size"):
            parse_size(bad)
    with pytest.raises(GtdError, match="at least 32x32"):
        parse_size("16x640", minimum=32)


def test_size_type_for_argparse():
    parser = argparse.ArgumentParser()
    parser.add_argument("--size", type=size_type(keywords=("native",)))
    assert parser.parse_args(["--size", "160x120"]).size == (120, 160)
    assert parser.parse_args(["--size", "native"]).size == "native"
    with pytest.raises(SystemExit):
        parser.parse_args(["--size", "big"])
