"""Tests for gtd.io: atomic writes, PNG encoding, image reading with errors that name the file."""

import os

import cv2
import numpy as np
import pytest

from gtd.io import (
    DatasetError,
    atomic_open,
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


def test_ctrl_c_inside_a_writer_stays_an_interrupt(tmp_path):
    target = tmp_path / "state.pt"
    target.write_bytes(b"old")

    class ZipWriter:  # as torch.save's: its cleanup fails when Ctrl+C stops it mid-record
        def __enter__(self):
            return self

        def __exit__(self, *exc):
            raise RuntimeError("[enforce fail at inline_container.cc:672] . unexpected pos")

    with pytest.raises(KeyboardInterrupt), atomic_open(target) as f, ZipWriter():
        f.write(b"half a checkpoint")
        raise KeyboardInterrupt
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["state.pt"]
    with pytest.raises(RuntimeError, match="unexpected pos"), atomic_open(target), ZipWriter():
        pass  # the same failure without Ctrl+C is still the writer's error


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


# --- EXIF orientation, header sizes, .npy headers, bounded JSON --------------------------------


def _with_orientation(array: np.ndarray, orientation: int, fmt: str) -> bytes:
    import io

    from PIL import Image

    exif = Image.Exif()
    exif[0x0112] = orientation
    buf = io.BytesIO()
    Image.fromarray(array).save(buf, fmt, exif=exif)
    return buf.getvalue()


@pytest.mark.parametrize("orientation", range(1, 9))
def test_exif_orientation_is_applied_as_pillow_and_labelme_do(orientation):
    import io

    from PIL import Image, ImageOps

    from gtd.io import image_header_size

    array = _image(4, 6)
    data = _with_orientation(array, orientation, "PNG")  # lossless: compare exactly
    with Image.open(io.BytesIO(data)) as im:
        expected = np.asarray(ImageOps.exif_transpose(im).convert("RGB"))
    got = decode_image(data)
    np.testing.assert_array_equal(got, expected)
    assert image_header_size(data) == expected.shape[:2]
    jpeg = _with_orientation(array, orientation, "JPEG")
    assert image_header_size(jpeg) == decode_image(jpeg).shape[:2] == expected.shape[:2]


def test_a_jpeg_claiming_65000x65000_is_a_size_limit_error():
    import io

    from PIL import Image

    from gtd.io import LimitError, image_header_size

    buf = io.BytesIO()
    Image.fromarray(_image(10, 10)).save(buf, "JPEG")
    data = bytearray(buf.getvalue())
    sof = data.find(b"\xff\xc0")
    data[sof + 5 : sof + 9] = (65000).to_bytes(2, "big") * 2
    for head in (bytes(data), bytes(data[: sof + 12])):  # whole, or cut after the frame header
        with pytest.raises(LimitError, match="65000x65000 = 4225000000 pixels is above the limit"):
            image_header_size(head, source="big.jpg")
        with pytest.raises(LimitError, match=r"big\.jpg"):
            decode_image(head, source="big.jpg")


def _npy_claiming(path, shape, dtype="<f8", payload=b""):
    header = {"descr": dtype, "fortran_order": False, "shape": shape}
    with open(path, "wb") as f:
        np.lib.format.write_array_header_1_0(f, header)
        f.write(payload)


def test_npy_headers_are_checked_before_anything_is_allocated(tmp_path):
    from gtd.io import LimitError, read_npy, read_npy_header

    good = tmp_path / "good.npy"
    arr = np.asfortranarray(np.arange(24, dtype=np.float32).reshape(2, 3, 4))
    np.save(good, arr)
    assert read_npy_header(good)[:3] == ((2, 3, 4), np.dtype("float32"), True)
    np.testing.assert_array_equal(read_npy(good, shape=(2, 3, 4)), arr)
    bomb = tmp_path / "bomb.npy"
    _npy_claiming(bomb, (6, 100000, 100000))
    assert bomb.stat().st_size < 256
    with pytest.raises(LimitError, match=r"bomb\.npy: array of 100000x100000"):
        read_npy(bomb)
    with pytest.raises(DatasetError, match=r"shape \(6, 100000, 100000\), expected \(6, 4, 5\)"):
        read_npy(bomb, shape=(6, 4, 5))
    short = tmp_path / "short.npy"
    _npy_claiming(short, (6, 4, 5), payload=bytes(10))
    with pytest.raises(DatasetError, match="truncated"):
        read_npy(short)
    npz = tmp_path / "pred.npz"
    np.savez(npz, probs=arr)
    named_npy = npz.rename(tmp_path / "pred.npy")
    with pytest.raises(DatasetError, match=r"pred\.npy: is an \.npz archive"):
        read_npy(named_npy)
    obj = tmp_path / "obj.npy"
    np.save(obj, np.array([1, None], dtype=object), allow_pickle=True)
    with pytest.raises(DatasetError, match="needs pickle"):
        read_npy(obj)
    for junk in (b"", b"\x93NUMPY", b"\x93NUMPY\x01\x00\x10\x00{'descr': 1}", b"PK"):
        (tmp_path / "j.npy").write_bytes(junk)
        with pytest.raises(DatasetError, match=r"j\.npy"):
            read_npy(tmp_path / "j.npy")


def test_json_has_one_bounded_reader(tmp_path):
    from gtd.io import load_json, read_json

    assert load_json('{"a": [1, -2, 2.5, "[[{"], "b": null}', source="x") == {
        "a": [1, -2, 2.5, "[[{"],
        "b": None,
    }
    with pytest.raises(DatasetError, match=r"x\.json: invalid JSON: nested 100000 levels deep"):
        load_json("[" * 100_000 + "]" * 100_000, source="x.json")
    with pytest.raises(DatasetError, match="an integer of 5000 digits"):
        load_json("[" + "7" * 5000 + "]", source="x.json")
    with pytest.raises(DatasetError, match="line 1 column 6"):
        load_json('{"a" 1}', source="x.json")
    path = tmp_path / "l.json"
    path.write_bytes(b"\xff{}")
    with pytest.raises(DatasetError, match=r"l\.json: not UTF-8"):
        read_json(path)
