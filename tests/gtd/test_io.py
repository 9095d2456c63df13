"""Tests for gtd.io: atomic writes, PNG encoding, image reading with errors that name the file."""

import os

import cv2
import numpy as np
import pytest

from gtd.io import (
    DatasetError,
    atomic_write_bytes,
    atomic_write_text,
    decode_image,
    encode_png,
    read_image,
    read_raw,
    write_png,
)


def _image(h=5, w=7, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def test_dataset_error_starts_with_the_path():
    e = DatasetError("a/b.json", "broken")
    assert str(e) == "a/b.json: broken"
    assert (e.path, e.reason) == ("a/b.json", "broken")
    assert isinstance(e, ValueError)


def test_atomic_write_creates_folders_and_leaves_no_temp_files(tmp_path):
    target = tmp_path / "x" / "y" / "f.txt"
    atomic_write_text(target, "héllo\n")
    assert target.read_bytes() == "héllo\n".encode()
    atomic_write_bytes(target, b"new")
    assert target.read_bytes() == b"new"
    assert sorted(p.name for p in target.parent.iterdir()) == ["f.txt"]


def test_failed_atomic_write_keeps_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "f.bin"
    target.write_bytes(b"old")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        atomic_write_bytes(target, b"new")
    monkeypatch.undo()
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.bin"]


def test_png_round_trip_keeps_rgb_order(tmp_path):
    image = np.zeros((2, 3, 3), np.uint8)
    image[0, 0] = (255, 0, 0)  # red
    image[1, 2] = (0, 0, 255)  # blue
    before = image.copy()
    write_png(tmp_path / "a.png", image)
    np.testing.assert_array_equal(image, before)
    back = read_image(tmp_path / "a.png")
    np.testing.assert_array_equal(back, image)
    # on disk OpenCV's BGR order: the red pixel is stored as (0, 0, 255)
    assert cv2.imread(str(tmp_path / "a.png"))[0, 0].tolist() == [0, 0, 255]


def test_uint16_and_uint8_single_channel_round_trip(tmp_path):
    depth = np.array([[0, 1, 65535], [1000, 2, 3]], np.uint16)
    write_png(tmp_path / "d.png", depth)
    raw = read_raw(tmp_path / "d.png")
    assert raw.dtype == np.uint16
    np.testing.assert_array_equal(raw, depth)
    packed = np.array([[0, 129], [255, 64]], np.uint8)
    write_png(tmp_path / "m.png", packed)
    np.testing.assert_array_equal(read_raw(tmp_path / "m.png"), packed)


@pytest.mark.parametrize(
    "array",
    [np.zeros((2, 2), np.float32), np.zeros((2, 2, 4), np.uint8), np.zeros((2, 2, 3, 1), np.uint8)],
)
def test_encode_png_rejects_what_png_cannot_hold(array):
    with pytest.raises(ValueError, match="PNG needs"):
        encode_png(array)


def test_decode_converts_grey_and_rgba_to_rgb():
    grey = np.array([[0, 200]], np.uint8)
    ok, buf = cv2.imencode(".png", grey)
    assert ok
    rgb = decode_image(buf.tobytes())
    assert rgb.shape == (1, 2, 3)
    assert rgb[0, 1].tolist() == [200, 200, 200]
    bgra = np.array([[[10, 20, 30, 255]]], np.uint8)
    ok, buf = cv2.imencode(".png", bgra)
    assert decode_image(buf.tobytes())[0, 0].tolist() == [30, 20, 10]


def test_16_bit_colour_is_refused():
    _, buf = cv2.imencode(".png", np.zeros((2, 2, 3), np.uint16))
    with pytest.raises(DatasetError, match=r"x.png: colour images must be 8-bit"):
        decode_image(buf.tobytes(), source="x.png")


def test_read_image_errors_name_the_file(tmp_path):
    with pytest.raises(DatasetError, match=r"missing.png: file not found"):
        read_image(tmp_path / "missing.png")
    with pytest.raises(DatasetError, match="is a folder"):
        read_image(tmp_path)
    (tmp_path / "junk.png").write_bytes(b"not a png at all")
    with pytest.raises(DatasetError, match=r"junk.png: not a readable image"):
        read_image(tmp_path / "junk.png")
    with pytest.raises(DatasetError, match=r"junk.png: not a readable image"):
        read_raw(tmp_path / "junk.png")


@pytest.mark.parametrize("ext", [".png", ".jpg"])
def test_truncated_image_is_an_error(tmp_path, ext):
    ok, buf = cv2.imencode(ext, _image(40, 50))
    assert ok
    data = buf.tobytes()
    path = tmp_path / f"cut{ext}"
    path.write_bytes(data[: len(data) * 2 // 3])
    with pytest.raises(DatasetError, match=f"cut{ext}: not a readable image"):
        read_image(path)
