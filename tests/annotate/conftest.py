"""Fixtures for the annotation tool: tiny datasets made in the test and a live server on a free port."""

from __future__ import annotations

import http.client
import json
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from annotate.server import Preannotation, make_server, prepare_root
from gtd.io import write_png

HEIGHT, WIDTH = 60, 80


def make_image(seed: int, *, height: int = HEIGHT, width: int = WIDTH) -> np.ndarray:
    """A small RGB image: a smooth gradient with some seeded noise, (H, W, 3) uint8."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:height, 0:width]
    base = np.stack(
        [xx * 255 // max(width - 1, 1), yy * 255 // max(height - 1, 1), np.full_like(xx, 90)], -1
    )
    return np.clip(base + rng.integers(-20, 20, base.shape), 0, 255).astype(np.uint8)


def make_dataset(folder: Path, ids: tuple[str, ...] = ("img_a", "img_b", "img_c")) -> Path:
    """Write a folder of PNG images (in images/) and turn it into a gtd-v1 dataset."""
    (folder / "images").mkdir(parents=True)
    for i, image_id in enumerate(ids):
        write_png(folder / "images" / f"{image_id}.png", make_image(i))
    root, _ = prepare_root(folder)
    return root


@dataclass
class Live:
    """A running server: its root, address and a raw HTTP helper."""

    root: Path
    host: str
    port: int

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}"

    def request(
        self,
        method: str,
        path: str,
        body: bytes | None = None,
        headers: dict[str, str] | None = None,
    ) -> tuple[int, bytes]:
        """Send `path` exactly as given (no client-side normalisation of `..` or escapes)."""
        conn = http.client.HTTPConnection(self.host, self.port, timeout=10)
        try:
            conn.request(method, path, body=body, headers=headers or {})
            response = conn.getresponse()
            return response.status, response.read()
        finally:
            conn.close()

    def get_json(self, path: str) -> tuple[int, Any]:
        status, data = self.request("GET", path)
        return status, json.loads(data)

    def put_json(self, path: str, obj: Any) -> tuple[int, Any]:
        body = json.dumps(obj).encode()
        status, data = self.request("PUT", path, body, {"Content-Type": "application/json"})
        return status, json.loads(data)

    def post_json(self, path: str, obj: Any) -> tuple[int, Any]:
        body = json.dumps(obj).encode()
        status, data = self.request("POST", path, body, {"Content-Type": "application/json"})
        return status, json.loads(data)


class FakePredictor:
    """A predictor as `models.load_predictor` returns one, computing probs with `fn`."""

    def __init__(self, fn: Callable[[np.ndarray], np.ndarray], *, in_channels: int = 3) -> None:
        self.fn = fn
        self.calls = 0
        self.in_channels = in_channels

    def probs(self, image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
        self.calls += 1
        return self.fn(image)


@contextmanager
def serving(
    root: Path,
    *,
    preannotation: Preannotation | None = None,
    max_body: int = 1 << 20,
    **options: Any,
) -> Iterator[Live]:
    """Run the annotation server over `root` in a thread on a free port (`options` go to
    `make_server`)."""
    server = make_server(root, port=0, preannotation=preannotation, max_body=max_body, **options)
    thread = threading.Thread(
        target=server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True
    )
    thread.start()
    try:
        yield Live(root, "127.0.0.1", server.server_address[1])
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)


@pytest.fixture
def dataset(tmp_path: Path) -> Path:
    return make_dataset(tmp_path / "ds")


@pytest.fixture
def live(dataset: Path) -> Iterator[Live]:
    with serving(dataset) as server:
        yield server
