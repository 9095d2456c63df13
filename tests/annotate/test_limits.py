"""gtd-annotate under hostile numbers, IDs, nesting and connections: every answer a named 4xx,
never a 500; one broken label file never loses the image list; the request deadline counts the
whole request; bursts of concurrent requests queue; EXIF orientation applied; new photos picked up."""

from __future__ import annotations

import io
import json
import socket
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from annotate import assist
from annotate.server import BACKLOG, make_server
from annotate.store import Preannotation, prepare_root
from gtd.io import write_png
from tests.annotate.live_server import RECT_A, FakePredictor, Live, doc, iou, serving
from tests.tiny_data import IMAGE_HEIGHT as HEIGHT
from tests.tiny_data import IMAGE_WIDTH as WIDTH
from tests.tiny_data import make_image, make_image_dataset


def nested(depth: int) -> bytes:
    return b"[" * depth + b"]" * depth


def raw_post(live: Live, path: str, body: bytes) -> tuple[int, dict]:
    status, data = live.request("POST", path, body, {"Content-Type": "application/json"})
    return status, json.loads(data)


# ------------------------------------------------------------------ numbers and IDs
@pytest.mark.parametrize(
    ("body", "message"),
    [
        (b'{"box": [1e308, 0, 1e308, 10]}', "'box' must be"),
        (b'{"box": [1e400, 0, 10, 10]}', "finite"),
        (b'{"box": [0, 0, NaN, 10]}', "finite"),
        (b'{"box": [0, 0, ' + b"9" * 60 + b", 10]}", "finite"),
        (b'{"box": [0, 0, ' + b"9" * 401 + b", 10]}", "digits"),
        (b'{"box": [0, 0, ' + b"9" * 5000 + b", 10]}", "digits"),
        (b'{"box": [10, 10, 30, 30], "positive": [[79.5, 5]]}', "outside"),
        (b'{"box": [10, 10, 30, 30], "scribble": [{"radius": 1e308, "path": [[1, 1]]}]}', "radius"),
        (b'{"box": [10, 10, 30, 30], "prior": "probs"}', "needs a grasp 'type'"),
        (nested(100_000), "nested"),
    ],
)
def test_client_numbers_are_refused_as_4xx(live: Live, body: bytes, message: str) -> None:
    status, out = raw_post(live, "/api/assist/img_a", body)
    assert 400 <= status < 500 and message in out["error"], (status, out)


def test_a_click_on_the_last_pixel_centre_is_inside(live: Live) -> None:
    status, out = raw_post(
        live, "/api/assist/img_a", b'{"box": [0, 0, 80, 60], "positive": [[79.49, 59.49]]}'
    )
    assert status in (200, 422), out  # an answer about the image, not an IndexError


def test_saves_with_huge_numbers_or_nesting_are_4xx(live: Live) -> None:
    for body in (
        json.dumps(doc(("power", RECT_A), imageWidth=10**400)).encode(),
        json.dumps(doc(("power", RECT_A), extra=0))
        .encode()
        .replace(b'"extra": 0', b'"extra": ' + b"7" * 5000),
        b'{"shapes": ' + nested(100_000) + b"}",
    ):
        status, data = live.request(
            "PUT", "/api/labels/img_a", body, {"Content-Type": "application/json"}
        )
        assert status == 400 and b"invalid JSON" in data, data
    assert not (live.root / "labels" / "img_a.json").exists()


@pytest.mark.parametrize("image_id", ["a" * 255, "é" * 200, " img_a", "img_a\n", "\u2028x"])
def test_long_or_odd_ids_are_refused_not_500(live: Live, image_id: str) -> None:
    from urllib.parse import quote

    for method, path in (("GET", "/api/labels/"), ("PUT", "/api/labels/"), ("GET", "/api/image/")):
        body = json.dumps(doc(("power", RECT_A))).encode() if method == "PUT" else None
        headers = {"Content-Type": "application/json"} if body else {}
        status, data = live.request(method, path + quote(image_id), body, headers)
        assert status in (403, 404), (method, status, data)
        assert "error" in json.loads(data)


def test_a_deeply_nested_label_file_is_reported_and_the_list_answers(live: Live) -> None:
    (live.root / "labels" / "img_b.json").write_bytes(nested(100_000))
    (live.root / "labels" / "img_c.json").write_text('{"flags": {"n": ' + "9" * 5000 + "}}")
    status, body = live.get_json("/api/images")
    assert status == 200
    items = {x["id"]: x for x in body["images"]}
    assert set(items) == {"img_a", "img_b", "img_c"}
    assert "nested" in items["img_b"]["problem"] and "digits" in items["img_c"]["problem"]
    status, body = live.get_json("/api/labels/img_b")
    assert status == 422 and body["error"].startswith("labels/img_b.json cannot be opened")


# ------------------------------------------------------------------ connections
def test_a_dripping_body_is_cut_at_the_deadline(dataset: Path) -> None:
    """One byte every 0.1 s arrives in time for each read, but not for the request."""
    with serving(dataset, timeout=0.6) as live:
        with socket.create_connection((live.host, live.port), timeout=5) as s:
            s.sendall(
                (
                    f"PUT /api/labels/img_a HTTP/1.1\r\nHost: 127.0.0.1:{live.port}\r\n"
                    "Content-Type: application/json\r\nContent-Length: 200\r\n\r\n"
                ).encode()
            )
            start = time.monotonic()
            reply = b""
            s.settimeout(0.1)
            for _ in range(60):
                try:
                    s.sendall(b" ")
                    chunk = s.recv(4096)
                except TimeoutError:
                    continue
                except OSError:
                    break
                if not chunk:
                    break
                reply += chunk
            elapsed = time.monotonic() - start
        assert reply.startswith(b"HTTP/1.1 408"), reply
        assert elapsed < 3  # well before the 6 s the drip would take
        # Headers that drip are cut too.
        with socket.create_connection((live.host, live.port), timeout=5) as s:
            for c in b"GET /api/images HTTP/1.1\r\nX-Pad: " + b"a" * 40:
                try:
                    s.sendall(bytes([c]))
                except OSError:
                    break
                time.sleep(0.05)
            s.settimeout(3)
            assert s.recv(4096) == b""


def test_forty_concurrent_assists_are_all_answered(dataset: Path) -> None:
    assert BACKLOG >= 40
    with serving(dataset) as live:
        body = json.dumps({"box": [5, 5, 40, 30]}).encode()
        statuses: list[int] = []
        errors: list[str] = []
        barrier = threading.Barrier(40)

        def client() -> None:
            barrier.wait()
            try:
                statuses.append(raw_post(live, "/api/assist/img_a", body)[0])
            except OSError as e:  # a reset connection
                errors.append(repr(e))

        threads = [threading.Thread(target=client) for _ in range(40)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert errors == [] and len(statuses) == 40 and set(statuses) <= {200, 422}


def test_the_listen_backlog_is_large(dataset: Path) -> None:
    server = make_server(dataset, port=0)
    try:
        assert server.config.backlog == BACKLOG == 2048
    finally:
        server.server_close()


# ------------------------------------------------------------------ EXIF orientation
def jpeg_with_orientation(image: np.ndarray, orientation: int) -> bytes:
    im = Image.fromarray(image)
    exif = im.getexif()
    exif[0x0112] = orientation
    out = io.BytesIO()
    im.save(out, "JPEG", quality=95, exif=exif)
    return out.getvalue()


def test_exif_orientation_is_applied_to_sizes_and_pixels(tmp_path: Path) -> None:
    root = make_image_dataset(tmp_path / "ds", ids=("x",))
    (root / "images" / "x.png").unlink()
    stored = np.zeros((48, 64, 3), np.uint8)  # 64x48 as stored ...
    stored[:, :16] = (230, 20, 20)  # a red band on the stored left edge
    (root / "images" / "x.jpg").write_bytes(jpeg_with_orientation(stored, 6))  # ... shown 48x64
    with serving(root) as live:
        status, body = live.get_json("/api/labels/x")
        assert status == 200 and (body["width"], body["height"]) == (48, 64)
        # Orientation 6 turns the image clockwise: the stored left edge becomes the top.
        obj = doc(("power", [[2, 2], [45, 2], [45, 13], [2, 13]]), imageWidth=48, imageHeight=64)
        assert live.put_json("/api/labels/x", obj)[0] == 200
        status, out = live.post_json("/api/assist/x", {"box": [0, 0, 47, 20]})
        assert status == 200, out
        band = np.zeros((64, 48), bool)
        band[:16] = True
        assert iou(out["points"], band) > 0.8


# ------------------------------------------------------------------ new photos, assist priors
def test_new_loose_photos_are_picked_up(tmp_path: Path) -> None:
    folder = tmp_path / "photos"
    folder.mkdir()
    write_png(folder / "a.png", make_image(0))
    prepare_root(folder)
    write_png(folder / "b.png", make_image(1))
    write_png(folder / "c.png", make_image(2))
    _, notes = prepare_root(folder)
    assert notes == [
        f"linked 2 new images from ROOT to {folder.resolve() / 'images'} (originals left in place)"
    ]
    assert sorted(p.name for p in (folder / "images").iterdir()) == ["a.png", "b.png", "c.png"]
    assert prepare_root(folder)[1] == []


def test_nothing_found_suggests_a_positive_click(tmp_path: Path) -> None:
    root = make_image_dataset(tmp_path / "ds", ids=("flat",))
    write_png(root / "images" / "flat.png", np.full((HEIGHT, WIDTH, 3), 120, np.uint8))
    with serving(root) as live:
        status, out = live.post_json("/api/assist/flat", {"box": [10, 10, 30, 30]})
    assert status == 422 and "add a positive click" in out["error"]
    assert "add a positive click" in assist.NOTHING_FOUND


def two_reds() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A red cup (a disc) standing on a red saucer (a wider ellipse) on a grey table."""
    import cv2

    rng = np.random.default_rng(0)
    image = np.clip(rng.normal(120, 8, (90, 120, 3)), 0, 255).astype(np.uint8)
    saucer = np.zeros((90, 120), np.uint8)
    cv2.ellipse(saucer, (60, 62), (50, 16), 0, 0, 360, 1, -1)
    cup = np.zeros((90, 120), np.uint8)
    cv2.circle(cup, (60, 40), 20, 1, -1)
    saucer[cup > 0] = 0
    red = np.clip(rng.normal((200, 30, 30), 8, (90, 120, 3)), 0, 255).astype(np.uint8)
    image[(cup | saucer) > 0] = red[(cup | saucer) > 0]
    return image, cup.astype(bool), saucer.astype(bool)


def test_a_probability_prior_separates_same_coloured_parts(tmp_path: Path) -> None:
    image, cup, _ = two_reds()
    root = make_image_dataset(tmp_path / "ds", ids=("cups",))
    write_png(root / "images" / "cups.png", image)
    prob = np.where(cup, 0.9, 0.05).astype(np.float32)

    def probs(img: np.ndarray) -> np.ndarray:
        out = np.zeros((6, *img.shape[:2]), np.float32)
        out[3] = prob
        return out

    pre = Preannotation(predictor=FakePredictor(probs), threshold=0.5)
    box = [8, 15, 104, 65]  # around cup and saucer both
    with serving(root, preannotation=pre) as live:
        status, plain = live.post_json("/api/assist/cups", {"box": box})
        assert status == 200
        status, out = live.post_json(
            "/api/assist/cups", {"box": box, "type": "pinch", "prior": "probs"}
        )
        assert status == 200 and out["method"] == "grabcut+probs"
        assert iou(out["points"], cup) > 0.85 > iou(plain["points"], cup)
        scribble = [
            {"radius": 4, "path": [[50, 40], [70, 40]]},
            {"radius": 4, "erase": True, "path": [[20, 62], [100, 62]]},
        ]
        status, out = live.post_json("/api/assist/cups", {"box": box, "scribble": scribble})
        assert status == 200 and iou(out["points"], cup) > iou(plain["points"], cup)


def test_scribble_labels_follow_the_strokes() -> None:
    fixed = assist.scribble_labels(
        [(2.0, False, np.array([[5.0, 5.0], [15.0, 5.0]])), (2.0, True, np.array([[10.0, 5.0]]))],
        height=12,
        width=20,
    )
    assert fixed is not None and fixed[5, 5] == 1 and fixed[5, 10] == 0 and fixed[11, 0] == -1
    assert assist.scribble_labels([], height=4, width=4) is None
