"""gtd-annotate under hostile input and failure (issue 16): every failure answered in JSON with
paths relative to ROOT, label and mask written together, unparsable label files kept, Host/Origin
checks on every listen address, stalled connections timed out, size bombs refused undecoded,
leftover temporary files removed."""

from __future__ import annotations

import base64
import errno
import json
import os
import socket
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import annotate.store
from annotate.server import allowed_netlocs, main, origin_netloc
from annotate.store import TooLarge, check_embedded_images, prepare_root
from gtd import labelme
from gtd.io import encode_png, image_header_size, write_png
from gtd.taxonomy import class_index
from tests.annotate.live_server import RECT_A, RECT_B, Live, doc, read_mask, serving
from tests.tiny_data import IMAGE_HEIGHT as HEIGHT
from tests.tiny_data import IMAGE_WIDTH as WIDTH
from tests.tiny_data import png_size_bomb


def saved_files(root: Path, image_id: str = "img_a") -> tuple[bytes | None, bytes | None]:
    label, mask = root / "labels" / f"{image_id}.json", root / "masks" / f"{image_id}.png"
    return (
        label.read_bytes() if label.is_file() else None,
        mask.read_bytes() if mask.is_file() else None,
    )


def no_temp_files(root: Path) -> bool:
    return not [
        p for d in ("labels", "masks") for p in (root / d).iterdir() if p.name.startswith(".")
    ]


# ------------------------------------------------------------------ failed writes
def test_disk_full_answers_500_json_and_changes_nothing(
    live: Live, monkeypatch: pytest.MonkeyPatch
) -> None:
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 200
    before = saved_files(live.root)
    real_stage = annotate.store._stage

    def full_disk(path: Path, data: bytes) -> Path:
        if path.suffix == ".json":
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real_stage(path, data)

    monkeypatch.setattr(annotate.store, "_stage", full_disk)
    status, body = live.put_json("/api/labels/img_a", doc(("tripod", RECT_B)))
    assert status == 500
    assert body["error"] == (
        "not saved: labels/img_a.json: No space left on device (nothing was changed)"
    )
    assert str(live.root) not in json.dumps(body)
    assert saved_files(live.root) == before  # neither the label nor the mask changed
    assert no_temp_files(live.root)


def test_a_folder_where_the_mask_goes_leaves_the_label_alone(live: Live) -> None:
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 200
    label_before = (live.root / "labels" / "img_a.json").read_bytes()
    (live.root / "masks" / "img_a.png").unlink()
    (live.root / "masks" / "img_a.png").mkdir()
    status, body = live.put_json("/api/labels/img_a", doc(("tripod", RECT_B)))
    assert status == 500 and body["error"].startswith("not saved: masks/img_a.png: ")
    assert "nothing was changed" in body["error"] and str(live.root) not in body["error"]
    assert (live.root / "labels" / "img_a.json").read_bytes() == label_before
    # Fresh image: no label appears without its mask.
    (live.root / "masks" / "img_b.png").mkdir()
    assert live.put_json("/api/labels/img_b", doc(("power", RECT_A)))[0] == 500
    assert not (live.root / "labels" / "img_b.json").exists()
    assert no_temp_files(live.root)


def test_label_rename_failing_after_the_mask_puts_the_old_mask_back(
    live: Live, monkeypatch: pytest.MonkeyPatch
) -> None:
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 200
    before = saved_files(live.root)
    real_replace = os.replace

    def replace(src: Any, dst: Any) -> None:
        if str(dst).endswith("labels/img_a.json"):
            raise OSError(errno.EIO, "Input/output error", str(dst))
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", replace)
    status, body = live.put_json("/api/labels/img_a", doc(("tripod", RECT_B)))
    assert status == 500 and "labels/img_a.json: Input/output error" in body["error"]
    assert saved_files(live.root) == before  # the new mask was rolled back
    # A first save that fails the same way leaves no mask behind.
    assert live.put_json("/api/labels/img_b", doc(("power", RECT_A)))[0] == 200
    monkeypatch.setattr(
        os,
        "replace",
        lambda s, d: (
            (_ for _ in ()).throw(OSError(errno.EIO, "Input/output error", str(d)))
            if str(d).endswith("img_c.json")
            else real_replace(s, d)
        ),
    )
    assert live.put_json("/api/labels/img_c", doc(("power", RECT_A)))[0] == 500
    assert saved_files(live.root, "img_c") == (None, None)
    assert no_temp_files(live.root)


def test_unexpected_errors_are_answered_not_dropped(
    live: Live, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def broken(*args: Any, **kwargs: Any) -> None:
        raise RuntimeError(f"boom in {live.root / 'labels'}")

    monkeypatch.setattr(labelme, "doc_masks", broken)
    status, body = live.put_json("/api/labels/img_a", doc(("power", RECT_A)))
    assert status == 500 and body["error"] == "internal error: RuntimeError: boom in labels"
    assert str(live.root) not in capsys.readouterr().err


# ------------------------------------------------------------------ unparsable label files
def test_a_save_never_replaces_a_label_file_that_does_not_parse(live: Live) -> None:
    path = live.root / "labels" / "img_a.json"
    path.write_text('{"shapes": [oops')
    status, body = live.put_json("/api/labels/img_a", doc(("power", RECT_A)))
    assert status == 409 and "not replaced unless you ask" in body["error"]
    assert "labels/img_a.json" in body["error"] and str(live.root) not in body["error"]
    assert path.read_text() == '{"shapes": [oops'
    assert not (live.root / "masks" / "img_a.png").exists()
    # Schema problems and a wrong image size count too.
    path.write_text(json.dumps(doc(("banana", RECT_A))))
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 409
    path.write_text(json.dumps(doc(("power", RECT_A), imageWidth=WIDTH + 1)))
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 409
    # Asked explicitly, it is replaced.
    assert live.put_json("/api/labels/img_a?replace=1", doc(("power", RECT_A)))[0] == 200
    assert labelme.read_labelme(path).shapes[0].label == "power"
    # A valid file is replaced as always.
    assert live.put_json("/api/labels/img_a", doc(("tripod", RECT_A)))[0] == 200


# ------------------------------------------------------------------ Host and Origin
def test_origin_names_parse() -> None:
    assert origin_netloc("http://Lab-PC:8765") == "lab-pc:8765"
    assert origin_netloc("lab-pc:8765") == "lab-pc:8765"
    for bad in ("ftp://x:1", "http://x:1/path", "http://user@x:1", ""):
        with pytest.raises(ValueError, match="allow-origin"):
            origin_netloc(bad)
    names = allowed_netlocs("0.0.0.0", 9000, ["http://lab-pc:9000"])
    assert names == {"127.0.0.1:9000", "localhost:9000", "[::1]:9000", "lab-pc:9000"}
    assert "192.168.1.5:9000" in allowed_netlocs("192.168.1.5", 9000)


def test_any_address_keeps_host_and_origin_checks(dataset: Path) -> None:
    with serving(dataset, host="0.0.0.0", allow_origins=["http://lab-pc:4242"]) as live:
        body = json.dumps(doc(("power", RECT_A))).encode()
        json_type = {"Content-Type": "application/json"}
        port = live.port
        # DNS rebinding: a page from evil.example resolving to this machine.
        assert (
            live.request("GET", "/api/images", headers={"Host": f"evil.example:{port}"})[0] == 403
        )
        assert (
            live.request("PUT", "/api/labels/img_a", body, {**json_type, "Host": "evil.example"})[0]
            == 403
        )
        # Allowed names: loopback with the bound port, and --allow-origin.
        assert live.request("GET", "/api/images", headers={"Host": f"localhost:{port}"})[0] == 200
        assert live.request("GET", "/api/images", headers={"Host": "LAB-PC:4242"})[0] == 200
        headers = {**json_type, "Host": "lab-pc:4242", "Origin": "http://lab-pc:4242"}
        assert live.request("PUT", "/api/labels/img_a", body, headers)[0] == 200
        headers = {**json_type, "Host": "lab-pc:4242", "Origin": "http://evil.example"}
        assert live.request("PUT", "/api/labels/img_a", body, headers)[0] == 403


def test_cli_refuses_a_malformed_allow_origin(
    dataset: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([str(dataset), "--allow-origin", "http://x:1/path", "--port", "0"]) == 2
    assert "allow-origin" in capsys.readouterr().err


# ------------------------------------------------------------------ stalled connections
def test_stalled_senders_are_timed_out(dataset: Path) -> None:
    with serving(dataset, timeout=0.5) as live:
        # A body that never arrives: 408, then the connection closes.
        with socket.create_connection((live.host, live.port), timeout=5) as s:
            s.sendall(
                (
                    f"PUT /api/labels/img_a HTTP/1.1\r\nHost: 127.0.0.1:{live.port}\r\n"
                    "Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{"
                ).encode()
            )
            reply = b""
            while chunk := s.recv(4096):  # a server that never answers fails with TimeoutError
                reply += chunk
        assert reply.startswith(b"HTTP/1.1 408") and b"did not arrive" in reply
        # Headers that never end: the connection is closed.
        with socket.create_connection((live.host, live.port), timeout=5) as s:
            s.sendall(b"GET /api/images HTTP/1.1\r\nHost: 127.0.0.1")
            assert s.recv(4096) == b""
        assert not (live.root / "labels" / "img_a.json").exists()
        assert live.get_json("/api/images")[0] == 200  # the server still serves


# ------------------------------------------------------------------ size bombs
def mask_shape(png: bytes, box: tuple[int, int, int, int]) -> dict[str, Any]:
    x0, y0, x1, y1 = box
    return {
        "label": "pinch",
        "points": [[x0, y0], [x1, y1]],
        "shape_type": "mask",
        "group_id": None,
        "flags": {},
        "mask": base64.b64encode(png).decode(),
    }


def test_declared_sizes_are_read_from_headers() -> None:
    assert image_header_size(png_size_bomb(15000, 12000, rows=16)) == (12000, 15000)
    assert image_header_size(encode_png(np.zeros((7, 9), np.uint8))) == (7, 9)
    with pytest.raises(ValueError, match="not a readable image"):
        image_header_size(b"not an image")


def test_mask_and_image_data_bombs_are_refused_before_decoding(
    live: Live, monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_decoding(*args: Any, **kwargs: Any) -> None:
        raise AssertionError("an oversized embedded image was decoded")

    bomb = png_size_bomb(15000, 15000, rows=16)
    monkeypatch.setattr(labelme, "decode_image", no_decoding)
    obj = doc(("power", RECT_A))
    obj["shapes"].append(mask_shape(bomb, (5, 5, 14, 14)))
    status, body = live.put_json("/api/labels/img_a", obj)
    assert status == 413
    assert body["error"] == (
        "not saved: shape 1: its mask PNG declares 15000x15000 pixels, more than its 11x11 box "
        f"in the {WIDTH}x{HEIGHT} image: not decoded"
    )
    obj = doc(("power", RECT_A), imageData=base64.b64encode(bomb).decode())
    status, body = live.put_json("/api/labels/img_a", obj)
    assert status == 413 and "imageData declares a 15000x15000 image" in body["error"]
    assert saved_files(live.root) == (None, None)
    # The same documents written by another tool are refused when opened (and never decoded).
    path = live.root / "labels" / "img_a.json"
    path.write_text(json.dumps(obj))
    status, body = live.get_json("/api/labels/img_a")
    assert status == 413 and body["error"].startswith(
        "labels/img_a.json cannot be opened: imageData"
    )
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 409  # kept


def test_a_mask_shape_that_fits_its_box_is_kept(live: Live) -> None:
    small = np.zeros((10, 10), np.uint8)
    small[2:8, 3:6] = 255
    obj = doc(("power", RECT_A))
    obj["shapes"].append(mask_shape(encode_png(small), (5, 5, 14, 14)))
    status, body = live.put_json("/api/labels/img_a", obj)
    assert status == 200, body
    assert body["pixels"]["pinch"] == 6 * 3
    masks, _ = read_mask(live.root, "img_a")
    assert masks[class_index("pinch")].sum() == 18
    status, body = live.get_json("/api/labels/img_a")
    assert status == 200 and body["doc"]["shapes"][1]["shape_type"] == "mask"


def test_check_embedded_images_uses_the_limit() -> None:
    png = encode_png(np.zeros((10, 10), np.uint8))
    obj = doc(("power", RECT_A))
    obj["shapes"].append(mask_shape(png, (0, 0, 20, 20)))
    check_embedded_images(obj, height=HEIGHT, width=WIDTH)
    with pytest.raises(TooLarge, match="more than its"):
        check_embedded_images(obj, height=HEIGHT, width=WIDTH, max_pixels=99)


def test_oversized_images_are_refused(dataset: Path) -> None:
    with serving(dataset, max_pixels=WIDTH * HEIGHT - 1) as live:
        status, body = live.get_json("/api/labels/img_a")
        assert status == 413 and body["error"].startswith(
            f"images/img_a.png: {WIDTH}x{HEIGHT} is over"
        )


# ------------------------------------------------------------------ leftovers and paths
def test_leftover_temp_files_are_removed_by_the_next_run(dataset: Path) -> None:
    leftovers = [
        dataset / "labels" / ".img_a.json.k2j_x9qz.tmp",
        dataset / "masks" / ".img_a.png.abcd1234.tmp",
    ]
    kept = [
        dataset / "labels" / ".keep",
        dataset / "labels" / "notes.tmp",
        dataset / "masks" / ".img_a.png.short.tmp",
    ]
    for p in leftovers + kept:
        p.write_text("partial")
    _, notes = prepare_root(dataset)
    assert sorted(notes) == [
        "removed leftover temporary file labels/.img_a.json.k2j_x9qz.tmp",
        "removed leftover temporary file masks/.img_a.png.abcd1234.tmp",
    ]
    assert not any(p.exists() for p in leftovers) and all(p.exists() for p in kept)


def test_errors_name_paths_relative_to_the_root(live: Live) -> None:
    write_png(live.root / "depth" / "img_a.png", np.zeros((HEIGHT, WIDTH), np.uint8))  # 8-bit
    status, body = live.request("GET", "/api/depth/img_a")
    message = json.loads(body)["error"]
    assert status == 422 and message.startswith(
        "depth/img_a.png: depth PNG must be single-channel 16-bit"
    )
    for path in ("/api/labels/nope", "/api/depth/img_b", "/api/image/nope"):
        status, body = live.request("GET", path)
        assert status == 404 and str(live.root) not in body.decode()


def test_protocol_refusals_are_json_too(live: Live) -> None:
    status, body = live.request("DELETE", "/api/labels/img_a")
    assert status == 501 and "error" in json.loads(body)
    with socket.create_connection((live.host, live.port), timeout=5) as s:
        s.sendall(b"GARBAGE\r\n\r\n")
        reply = b""
        while chunk := s.recv(4096):
            reply += chunk
    head, _, body = reply.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 400") and "Bad request syntax" in json.loads(body)["error"]
    status, body = live.request(
        "PUT", "/api/assist/img_a", b"{}", {"Content-Type": "application/json"}
    )
    assert status == 405
