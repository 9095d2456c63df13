"""The annotation server run in a thread for the tests, and the shapes, documents, scenes and
predictors they share (server, page and benchmark alike)."""

from __future__ import annotations

import http.client
import json
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from annotate.server import make_server
from annotate.store import Preannotation
from gtd.io import read_raw
from gtd.masks import rasterize_shape, unpack_masks
from gtd.taxonomy import class_index
from tests.tiny_data import IMAGE_HEIGHT, IMAGE_WIDTH

RECT_A = [[10, 10], [40, 10], [40, 30], [10, 30]]  # 31 x 21 pixels, centres on integers
RECT_B = [[30, 20], [60, 20], [60, 50], [30, 50]]  # 31 x 31, overlaps RECT_A in 11 x 11


def square_predictor(image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
    """probs (6, H, W): pinch 0.9 in rows 10..29, cols 20..49; large_wrap 0.3 everywhere."""
    probs = np.zeros((6, *image.shape[:2]), np.float32)
    probs[class_index("pinch"), 10:30, 20:50] = 0.9
    probs[class_index("large_wrap")] = 0.3
    return probs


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


@contextmanager
def serving(
    root: Path,
    *,
    preannotation: Preannotation | None = None,
    max_body: int = 1 << 20,
    **options: Any,
) -> Iterator[Live]:
    """Run the annotation server over `root` in a thread on a free port (`options` go to
    `make_server`: host, max_pixels, timeout, allow_origins)."""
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


class FakePredictor:
    """A predictor as `models.load_predictor` returns one, computing probs with `fn(image)`."""

    def __init__(self, fn: Callable[[np.ndarray], np.ndarray], *, in_channels: int = 3) -> None:
        self.fn = fn
        self.calls = 0
        self.in_channels = in_channels

    def probs(self, image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
        self.calls += 1
        return self.fn(image)


def doc(*shapes: tuple[str, Any], **extra: Any) -> dict[str, Any]:
    """A labelme document of polygons for the tiny images (60x80), `extra` keys replacing."""
    obj: dict[str, Any] = {
        "version": "5.5.0",
        "flags": {},
        "shapes": [
            {"label": label, "points": pts, "group_id": None, "shape_type": "polygon", "flags": {}}
            for label, pts in shapes
        ],
        "imagePath": "whatever.png",
        "imageData": None,
        "imageHeight": IMAGE_HEIGHT,
        "imageWidth": IMAGE_WIDTH,
    }
    obj.update(extra)
    return obj


def read_mask(root: Path, image_id: str) -> tuple[np.ndarray, np.ndarray]:
    """(masks (6, H, W) bool, ignore (H, W) bool) of masks/ID.png."""
    return unpack_masks(read_raw(root / "masks" / f"{image_id}.png"))


SCENE_H, SCENE_W = 120, 160


def scene() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A noisy grey background with a red disc and a blue square: image, disc, square masks."""
    rng = np.random.default_rng(3)
    image = np.clip(rng.normal(110, 12, (SCENE_H, SCENE_W, 3)), 0, 255).astype(np.uint8)
    disc = np.zeros((SCENE_H, SCENE_W), np.uint8)
    cv2.circle(disc, (60, 60), 28, 1, -1)
    square = np.zeros((SCENE_H, SCENE_W), np.uint8)
    square[40:70, 105:135] = 1
    image[disc > 0] = np.clip(rng.normal((210, 40, 40), 10, (int(disc.sum()), 3)), 0, 255)
    image[square > 0] = np.clip(rng.normal((40, 60, 210), 10, (int(square.sum()), 3)), 0, 255)
    return image, disc.astype(bool), square.astype(bool)


def iou(points: Any, truth: np.ndarray) -> float:
    """IoU of a polygon (rasterised as gtd.masks does) with a bool mask."""
    h, w = truth.shape
    m = rasterize_shape(np.asarray(points, float), height=h, width=w)
    return float((m & truth).sum() / (m | truth).sum())


def grid_doc(n: int, *, width: int, height: int) -> dict[str, Any]:
    """`n` small, partly overlapping octagons spread over the image, all six types in turn."""
    shapes = []
    cols = int(np.ceil(np.sqrt(n * width / height)))
    step = width / cols
    names = ["large_wrap", "small_wrap", "power", "pinch", "precision", "tripod"]
    angles = np.linspace(0, 2 * np.pi, 9)[:-1]
    for i in range(n):
        cx, cy = (i % cols + 0.5) * step, (i // cols + 0.5) * step
        r = step * 0.7
        pts = np.stack([cx + r * np.cos(angles), cy + r * np.sin(angles)], 1)
        pts = np.clip(np.round(pts, 2), 0, [width - 1, height - 1])
        shapes.append((names[i % 6], pts.tolist()))
    return doc(*shapes, imageHeight=height, imageWidth=width)
