"""Server tests for `gtd-annotate`: containment, body limits, validation, atomic concurrent saves."""

from __future__ import annotations

import base64
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

from annotate.server import main
from annotate.store import Forbidden, Preannotation, check_id, prepare_root
from gtd.dataset import read_info, validate_dataset
from gtd.io import encode_png, write_png
from gtd.labelme import doc_masks, read_labelme
from gtd.taxonomy import GRASP_TYPES, IGNORE_BIT, class_index
from tests.annotate.live_server import (
    RECT_A,
    RECT_B,
    FakePredictor,
    Live,
    doc,
    read_mask,
    serving,
    square_predictor,
)
from tests.tiny_data import IMAGE_HEIGHT as HEIGHT
from tests.tiny_data import IMAGE_WIDTH as WIDTH
from tests.tiny_data import make_image, make_image_dataset


# ------------------------------------------------------------------ ids and dataset preparation
@pytest.mark.parametrize("good", ["img_001", "a b", "IMG-2.v2", "ünïcode"])
def test_check_id_accepts_plain_names(good: str) -> None:
    assert check_id(good) == good


@pytest.mark.parametrize(
    "bad", ["..", ".", "../x", "a/b", "a\\b", "/etc/passwd", ".hidden", "", "a\x00b", "C:\\x"]
)
def test_check_id_refuses_paths(bad: str) -> None:
    with pytest.raises(Forbidden):
        check_id(bad)


def test_prepare_root_links_loose_images_without_moving_them(tmp_path: Path) -> None:
    folder = tmp_path / "photos"
    folder.mkdir()
    write_png(folder / "one.png", make_image(0))
    cv2.imwrite(str(folder / "two.JPG"), make_image(1))
    (folder / "notes.txt").write_text("not an image")
    write_png(folder / "one.PNG", make_image(2))  # same ID as one.png: left out, not overwriting
    outside = tmp_path / "outside.png"
    write_png(outside, make_image(3))
    (folder / "link.png").symlink_to(outside)  # would bring a file from outside ROOT in
    root, notes = prepare_root(folder)
    assert root == folder.resolve()
    assert "linked 2 loose images" in notes[0]
    assert any("left out one.png" in n for n in notes)  # sorted: one.PNG came first
    # Originals stay; images/ holds the same files (hard links), extensions lower-cased.
    assert (folder / "one.png").is_file() and (folder / "two.JPG").is_file()
    assert sorted(p.name for p in (folder / "images").iterdir()) == ["one.png", "two.jpg"]
    assert os.path.samefile(folder / "one.PNG", folder / "images" / "one.png")
    assert (folder / "one.png").read_bytes() != (folder / "images" / "one.png").read_bytes()
    info = read_info(root)
    assert info.image_size == [WIDTH, HEIGHT] and info.classes == list(GRASP_TYPES)
    assert (root / "labels").is_dir() and (root / "masks").is_dir()
    assert validate_dataset(root) == []
    # A second start changes nothing and reports nothing.
    assert prepare_root(folder)[1] == []


def test_prepare_root_refuses_folders_without_images(tmp_path: Path) -> None:
    from gtd.io import DatasetError

    with pytest.raises(DatasetError, match="no images"):
        prepare_root(tmp_path)
    with pytest.raises(DatasetError, match="does not exist"):
        prepare_root(tmp_path / "missing")
    (tmp_path / "file.png").write_bytes(b"x")
    with pytest.raises(DatasetError, match="not a folder"):
        prepare_root(tmp_path / "file.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.png"]  # nothing created


def test_main_reports_errors_without_traceback(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "data" / "sytnh"
    assert main([str(missing)]) == 2
    err = capsys.readouterr().err
    assert err == f"error: {missing}: does not exist\n"
    assert not (tmp_path / "data").exists()  # a typo creates nothing
    for port in ("99999", "-1", "http"):  # a usage error, not bind()'s OverflowError
        with pytest.raises(SystemExit) as stopped:
            main([str(tmp_path), "--port", port])
        assert stopped.value.code == 2
        assert "argument --port: must be a TCP port from 0 to 65535" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("option", "env", "fits"),
    [
        (["--max-pixels", str(WIDTH * HEIGHT)], "100", True),  # raises gtd.io's limit too
        ([], str(WIDTH * HEIGHT - 1), False),  # the default is GTD_MAX_PIXELS, as everywhere
        (["--max-pixels", str(WIDTH * HEIGHT - 1)], "", False),
    ],
)
def test_max_pixels_is_the_one_limit_of_store_and_readers(
    dataset: Path, monkeypatch: pytest.MonkeyPatch, option: list[str], env: str, fits: bool
) -> None:
    import annotate.server
    from annotate.store import AnnotationStore, StoreError
    from gtd.io import max_pixels

    sizes: list[object] = []

    class Server:
        server_address = ("127.0.0.1", 1)

        def __init__(self, root: Path, **kwargs: Any) -> None:
            self.store = AnnotationStore(root, max_pixels=kwargs["max_pixels"])

        def serve_forever(self) -> None:  # what a request for the image reads
            try:
                sizes.append(self.store.read_image("img_a").shape[:2])
            except StoreError as e:
                sizes.append(e.message)

        def server_close(self) -> None:
            pass

    monkeypatch.setattr(annotate.server, "make_server", Server)
    monkeypatch.setenv("GTD_MAX_PIXELS", env)
    assert main([str(dataset), *option]) == 0
    if fits:
        assert sizes == [(HEIGHT, WIDTH)]
    else:
        assert "limit" in str(sizes[0]) and "--max-pixels" in str(sizes[0])
    assert max_pixels() == int(env or 1 << 25)  # the option held for that call only


def test_cli_warns_when_listening_beyond_loopback(dataset: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    proc = subprocess.Popen(
        [sys.executable, "-m", "annotate.server", str(dataset), "--host", "0.0.0.0", "--port", "0"],
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        assert proc.stderr is not None
        lines = [proc.stderr.readline(), proc.stderr.readline()]
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        if proc.stderr is not None:
            proc.stderr.close()
    assert lines[0].startswith("warning: listening on 0.0.0.0"), lines
    assert "serving" in lines[1]


# ------------------------------------------------------------------ reading
def test_lists_images_with_labelled_status(live: Live) -> None:
    assert live.put_json("/api/labels/img_b", doc(("power", RECT_A)))[0] == 200
    status, body = live.get_json("/api/images")
    assert status == 200
    assert [(x["id"], x["labelled"]) for x in body["images"]] == [
        ("img_a", False),
        ("img_b", True),
        ("img_c", False),
    ]


def test_config_serves_the_taxonomy_palette(live: Live) -> None:
    from gtd.taxonomy import COLOURS

    status, body = live.get_json("/api/config")
    assert status == 200 and body["preannotate"] is False
    assert [t["name"] for t in body["types"]] == list(GRASP_TYPES)
    assert [t["colour"] for t in body["types"]] == COLOURS.tolist()


def test_serves_page_and_image_bytes(live: Live) -> None:
    status, page = live.request("GET", "/")
    assert status == 200 and b'<script type="module" src="/static/main.js">' in page
    for path in ("/static/main.js", "/static/tools/assist.js", "/static/style.css"):
        assert live.request("GET", path)[0] == 200
    assert live.request("GET", "/static/")[0] == 404
    status, data = live.request("GET", "/api/image/img_a")
    assert status == 200 and data == (live.root / "images" / "img_a.png").read_bytes()


def test_fresh_document_for_unlabelled_image(live: Live) -> None:
    status, body = live.get_json("/api/labels/img_a")
    assert status == 200 and body["exists"] is False
    assert body["doc"]["shapes"] == [] and (body["height"], body["width"]) == (HEIGHT, WIDTH)
    assert body["doc"]["imagePath"] == "../images/img_a.png"


def test_opens_labelme_own_json_and_round_trips_unknown_keys(live: Live) -> None:
    # As labelme 5 writes it: embedded imageData, Windows imagePath, extra keys.
    own = doc(("small_wrap", RECT_B), imagePath="..\\images\\img_a.png", lineColor=[0, 255, 0, 128])
    own["imageData"] = base64.b64encode(encode_png(make_image(0))).decode()
    own["shapes"][0]["other_tool_key"] = {"score": 0.9}
    (live.root / "labels" / "img_a.json").write_text(json.dumps(own))
    status, body = live.get_json("/api/labels/img_a")
    assert status == 200 and body["exists"] is True
    assert body["doc"]["shapes"][0]["label"] == "small_wrap"
    status, _ = live.put_json("/api/labels/img_a", body["doc"])
    assert status == 200
    saved = json.loads((live.root / "labels" / "img_a.json").read_text())
    assert saved["lineColor"] == [0, 255, 0, 128] and saved["shapes"][0]["other_tool_key"] == {
        "score": 0.9
    }
    assert saved["imagePath"] == "../images/img_a.png" and saved["imageData"] is None


def test_invalid_existing_json_is_reported_not_replaced(live: Live) -> None:
    path = live.root / "labels" / "img_a.json"
    path.write_text('{"shapes": [oops')
    status, body = live.get_json("/api/labels/img_a")
    assert status == 422 and "invalid JSON" in body["error"]
    assert path.read_text() == '{"shapes": [oops'


# ------------------------------------------------------------------ saving
def test_save_writes_labelme_json_and_mask_with_overlaps(live: Live) -> None:
    status, body = live.put_json(
        "/api/labels/img_a", doc(("large_wrap", RECT_A), ("pinch", RECT_B))
    )
    assert status == 200, body
    assert body["pixels"]["large_wrap"] == 651 and body["pixels"]["pinch"] == 961
    saved = read_labelme(live.root / "labels" / "img_a.json")
    assert [s.label for s in saved.shapes] == ["large_wrap", "pinch"]
    assert saved.image_path == "../images/img_a.png"
    masks, ignore = read_mask(live.root, "img_a")
    assert masks[class_index("large_wrap")].sum() == 31 * 21
    assert masks[class_index("pinch")].sum() == 31 * 31
    assert (masks[0] & masks[3]).sum() == 11 * 11  # both types kept where they overlap
    assert masks.sum() == 651 + 961 and not ignore.any()
    assert validate_dataset(live.root) == []


def test_save_keeps_the_ignore_bit_of_an_existing_mask(live: Live) -> None:
    packed = np.zeros((HEIGHT, WIDTH), np.uint8)
    packed[:5, :] = 1 << IGNORE_BIT
    write_png(live.root / "masks" / "img_a.png", packed)
    assert live.get_json("/api/labels/img_a")[1]["mask_without_labels"] is True
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 200
    masks, ignore = read_mask(live.root, "img_a")
    assert ignore.sum() == 5 * WIDTH and masks[class_index("power")].sum() == 651


def test_later_save_wins(live: Live) -> None:
    live.put_json("/api/labels/img_a", doc(("power", RECT_A)))
    live.put_json("/api/labels/img_a", doc(("tripod", RECT_B)))
    assert [s.label for s in read_labelme(live.root / "labels" / "img_a.json").shapes] == ["tripod"]
    masks, _ = read_mask(live.root, "img_a")
    assert masks[class_index("power")].sum() == 0 and masks[class_index("tripod")].sum() == 961


MALFORMED = {
    "not json": (b'{"shapes": [', 400, "not a JSON document"),
    "not utf-8": (b"\xff\xfe{}", 400, "not a JSON document"),
    "top level list": (b"[]", 422, "top level must be a JSON object"),
    "unknown label": (
        json.dumps(doc(("banana", RECT_A))).encode(),
        422,
        "'banana' is not a grasp type",
    ),
    "two-point polygon": (
        json.dumps(doc(("power", RECT_A[:2]))).encode(),
        422,
        "needs >= 3 points",
    ),
    "non-finite": (
        json.dumps(doc(("power", [[1, 1], [5, 1], [float("nan"), 5]]))).encode(),
        422,
        "finite",
    ),
    "wrong size": (json.dumps(doc(("power", RECT_A), imageWidth=81)).encode(), 422, "81x60 image"),
    "outside": (
        json.dumps(doc(("power", [[1, 1], [500, 1], [5, 5]]))).encode(),
        422,
        "outside the 80x60 image",
    ),
    "missing shapes": (b'{"imageHeight": 60, "imageWidth": 80}', 422, "missing key 'shapes'"),
}


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_saves_are_refused_without_writing(live: Live, case: str) -> None:
    body, want_status, want_message = MALFORMED[case]
    status, data = live.request(
        "PUT", "/api/labels/img_a", body, {"Content-Type": "application/json"}
    )
    assert status == want_status
    assert want_message in json.loads(data)["error"]
    assert not (live.root / "labels" / "img_a.json").exists()
    assert not (live.root / "masks" / "img_a.png").exists()


def test_malformed_save_leaves_the_previous_labels(live: Live) -> None:
    live.put_json("/api/labels/img_a", doc(("power", RECT_A)))
    before = (
        (live.root / "labels" / "img_a.json").read_bytes(),
        (live.root / "masks" / "img_a.png").read_bytes(),
    )
    assert live.put_json("/api/labels/img_a", doc(("banana", RECT_A)))[0] == 422
    after = (
        (live.root / "labels" / "img_a.json").read_bytes(),
        (live.root / "masks" / "img_a.png").read_bytes(),
    )
    assert after == before


def test_oversized_bodies_are_refused_unread(dataset: Path) -> None:
    with serving(dataset, max_body=2000) as live:
        big = json.dumps(doc(("power", RECT_A), padding="x" * 3000)).encode()
        status, data = live.request(
            "PUT", "/api/labels/img_a", big, {"Content-Type": "application/json"}
        )
        assert status == 413 and "limit" in json.loads(data)["error"]
        # A huge declared length is refused at once, without waiting for (or reading) the body.
        import http.client

        conn = http.client.HTTPConnection(live.host, live.port, timeout=5)
        conn.putrequest("PUT", "/api/labels/img_a")
        conn.putheader("Content-Type", "application/json")
        conn.putheader("Content-Length", str(10**12))
        conn.endheaders()
        assert conn.getresponse().status == 413
        conn.close()
        assert not (live.root / "labels" / "img_a.json").exists()
        # Small enough is fine.
        assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 200


@pytest.mark.parametrize(
    ("headers", "status"),
    [
        ({"Content-Type": "text/plain"}, 415),  # what a cross-site <form> could send
        ({"Content-Type": "application/json", "Origin": "http://evil.example"}, 403),
        ({"Content-Type": "application/json", "Host": "evil.example:80"}, 403),  # DNS rebinding
    ],
)
def test_cross_site_writes_are_refused(live: Live, headers: dict[str, str], status: int) -> None:
    body = json.dumps(doc(("power", RECT_A))).encode()
    assert live.request("PUT", "/api/labels/img_a", body, headers)[0] == status
    assert not (live.root / "labels" / "img_a.json").exists()


def test_missing_content_length_is_refused(live: Live) -> None:
    import http.client

    conn = http.client.HTTPConnection(live.host, live.port, timeout=5)
    conn.putrequest("PUT", "/api/labels/img_a")
    conn.putheader("Content-Type", "application/json")
    conn.putheader("Transfer-Encoding", "chunked")
    conn.endheaders()
    conn.send(b"0\r\n\r\n")
    assert conn.getresponse().status == 411
    conn.close()


def test_concurrent_saves_leave_valid_files(live: Live, monkeypatch: pytest.MonkeyPatch) -> None:
    """Many tabs saving one image at once: every file read meanwhile, and the last, is whole and valid."""
    import annotate.store

    real_stage = annotate.store._stage

    def slow_stage(path: Path, data: bytes) -> Path:
        time.sleep(0.003)  # widen the window between the mask and the label write
        return real_stage(path, data)

    monkeypatch.setattr(annotate.store, "_stage", slow_stage)
    docs = [doc((GRASP_TYPES[i % 6], RECT_A if i % 2 else RECT_B)) for i in range(12)]
    path = live.root / "labels" / "img_a.json"
    statuses: list[int] = []
    bad_reads: list[str] = []
    stop = threading.Event()

    def writer(d: dict[str, Any]) -> None:
        for _ in range(3):
            statuses.append(live.put_json("/api/labels/img_a", d)[0])

    def reader() -> None:
        while not stop.is_set():
            if path.exists():
                try:
                    json.loads(path.read_text())
                except (json.JSONDecodeError, FileNotFoundError) as e:
                    bad_reads.append(repr(e))

    threads = [threading.Thread(target=writer, args=(d,)) for d in docs]
    watcher = threading.Thread(target=reader)
    watcher.start()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    stop.set()
    watcher.join()
    assert statuses == [200] * 36 and bad_reads == []
    final = read_labelme(path)
    assert [s.label for s in final.shapes] in [[s["label"] for s in d["shapes"]] for d in docs]
    # The mask belongs to the same save as the JSON (both written under the image's lock).
    masks, _ = read_mask(live.root, "img_a")
    np.testing.assert_array_equal(masks, doc_masks(final))
    assert not [
        p for p in (live.root / "labels").iterdir() if p.name.startswith(".")
    ]  # no temp files left


# ------------------------------------------------------------------ containment
@pytest.fixture
def secret(tmp_path: Path) -> Path:
    path = tmp_path / "secret.png"
    write_png(path, make_image(9))
    (tmp_path / "secret.json").write_text('{"secret": "outside the root"}')
    return path


TRAVERSALS = [
    "/api/image/../dataset.yaml",
    "/api/image/../../secret",
    "/api/image/%2e%2e%2f%2e%2e%2fsecret",
    "/api/image/%2E%2E",
    "/api/image/..%2F..%2Fsecret",
    "/api/image/..%5c..%5csecret",
    "/api/labels/%2e%2e%2f%2e%2e%2fsecret",
    "/api/image/%2fetc%2fpasswd",
    "/api/image//etc/passwd",
    "/api/labels/%00img_a",
    "/api/image/.hidden",
]


@pytest.mark.parametrize("path", TRAVERSALS)
def test_traversal_is_refused(live: Live, secret: Path, path: str) -> None:
    status, data = live.request("GET", path)
    assert status == 403, (path, status, data)
    assert b"outside the root" not in data and data[:4] != b"\x89PNG"


@pytest.mark.parametrize(
    "path", ["/../../secret.png", "/static/../../secret.png", "/api/image/%252e%252e%252fsecret"]
)
def test_paths_outside_the_api_are_not_found(live: Live, secret: Path, path: str) -> None:
    status, data = live.request("GET", path)
    assert status == 404 and data[:4] != b"\x89PNG"


def test_absolute_form_request_target_is_refused(live: Live, secret: Path) -> None:
    assert live.request("GET", f"http://127.0.0.1:{live.port}/api/image/img_a")[0] == 403


@pytest.mark.parametrize("method", ["PUT", "POST"])
def test_traversal_writes_are_refused(live: Live, tmp_path: Path, method: str) -> None:
    body = json.dumps(doc(("power", RECT_A))).encode()
    for path in ("/api/labels/..%2f..%2fevil", "/api/labels/../evil", "/api/labels/%2ftmp%2fevil"):
        status, _ = live.request(method, path, body, {"Content-Type": "application/json"})
        assert status == 403
    assert not list(tmp_path.glob("evil*")) and not list(live.root.glob("evil*"))


def test_symlinked_image_out_of_root_is_refused(live: Live, secret: Path) -> None:
    (live.root / "images" / "leak.png").symlink_to(secret)
    assert live.request("GET", "/api/image/leak")[0] == 403
    assert live.request("GET", "/api/labels/leak")[0] == 403
    status, _ = live.put_json("/api/labels/leak", doc(("power", RECT_A)))
    assert status == 403
    assert "leak" not in [x["id"] for x in live.get_json("/api/images")[1]["images"]]


def test_symlink_inside_root_is_served(live: Live) -> None:
    (live.root / "images" / "alias.png").symlink_to(live.root / "images" / "img_a.png")
    assert live.request("GET", "/api/image/alias")[0] == 200


def test_symlinked_label_out_of_root_is_neither_read_nor_written(live: Live, secret: Path) -> None:
    outside = secret.with_suffix(".json")
    (live.root / "labels" / "img_a.json").symlink_to(outside)
    status, data = live.request("GET", "/api/labels/img_a")
    assert status == 403 and b"outside the root" not in data
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 403
    assert outside.read_text() == '{"secret": "outside the root"}'


def test_symlinked_label_folder_out_of_root_is_not_written(live: Live, tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (live.root / "labels").rmdir()
    (live.root / "labels").symlink_to(elsewhere, target_is_directory=True)
    assert live.put_json("/api/labels/img_a", doc(("power", RECT_A)))[0] == 403
    assert list(elsewhere.iterdir()) == [] and not (live.root / "masks" / "img_a.png").exists()


# ------------------------------------------------------------------ pre-annotation
def test_preannotate_proposes_thresholded_polygons(dataset: Path) -> None:
    with serving(
        dataset,
        preannotation=Preannotation(predictor=FakePredictor(square_predictor), threshold=0.5),
    ) as live:
        assert live.get_json("/api/config")[1]["preannotate"] is True
        status, body = live.request(
            "POST", "/api/preannotate/img_a", b"{}", {"Content-Type": "application/json"}
        )
        assert status == 200
        shapes = json.loads(body)["shapes"]
        assert [s["label"] for s in shapes] == ["pinch"]  # large_wrap is below the threshold
        pts = np.array(shapes[0]["points"])
        assert pts.min(axis=0).tolist() == [20, 10] and pts.max(axis=0).tolist() == [49, 29]
        assert not (dataset / "labels" / "img_a.json").exists()  # proposals are not saved
        # Accepted as they are, they rasterise back to the thresholded square.
        assert (
            live.put_json("/api/labels/img_a", doc(*[(s["label"], s["points"]) for s in shapes]))[0]
            == 200
        )
        masks, _ = read_mask(dataset, "img_a")
        np.testing.assert_array_equal(masks, square_predictor(make_image(0)) >= 0.5)


def test_preannotate_with_a_real_checkpoint(dataset: Path, tmp_path: Path) -> None:
    """A tiny untrained model end to end: checkpoint -> probs -> thresholds -> polygons."""
    import torch

    import models
    from annotate.server import load_preannotation

    torch.manual_seed(0)
    ckpt = tmp_path / "tiny.pt"
    models.save_checkpoint(
        ckpt,
        model=models.build_model("lraspp_mobilenet_v3"),
        model_name="lraspp_mobilenet_v3",
        model_kwargs={},
    )
    assert load_preannotation(ckpt).threshold == (0.5,) * 6  # the checkpoint's own thresholds
    # Threshold 1e-9: every pixel of every type is in, so each type proposes the whole image.
    with serving(
        dataset, preannotation=load_preannotation(ckpt, threshold=1e-9, epsilon=0.5)
    ) as live:
        status, body = live.request(
            "POST", "/api/preannotate/img_a", b"{}", {"Content-Type": "application/json"}
        )
        assert status == 200, body
        shapes = json.loads(body)["shapes"]
        assert [s["label"] for s in shapes] == list(GRASP_TYPES)
        for s in shapes:
            pts = np.array(s["points"])
            assert pts.min(axis=0).tolist() == [0, 0] and pts.max(axis=0).tolist() == [
                WIDTH - 1,
                HEIGHT - 1,
            ]


def test_main_refuses_a_bad_checkpoint(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "missing.pt"
    assert main([str(dataset), "--checkpoint", str(missing)]) == 2
    assert capsys.readouterr().err == f"error: {missing}: checkpoint file not found\n"
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    assert main([str(dataset), "--checkpoint", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {bad}: ") and "Traceback" not in err


def test_preannotate_without_checkpoint_is_not_found(live: Live) -> None:
    status, body = live.request(
        "POST", "/api/preannotate/img_a", b"{}", {"Content-Type": "application/json"}
    )
    assert status == 404 and "--checkpoint" in json.loads(body)["error"]


def test_dataset_with_existing_yaml_is_used_as_is(tmp_path: Path) -> None:
    root = make_image_dataset(tmp_path / "ds", ids=("x",))
    text = (root / "dataset.yaml").read_text()
    assert prepare_root(root) == (root, [])
    assert (root / "dataset.yaml").read_text() == text
