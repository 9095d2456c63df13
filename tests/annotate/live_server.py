"""The annotation server run in a thread for the tests, and shapes and a predictor they share."""

from __future__ import annotations

import http.client
import json
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from annotate.server import Preannotation, make_server
from gtd.taxonomy import class_index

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


@contextmanager
def serving(
    root: Path, *, preannotation: Preannotation | None = None, max_body: int = 1 << 20
) -> Iterator[Live]:
    """Run the annotation server over `root` in a thread on a free port."""
    server = make_server(root, port=0, preannotation=preannotation, max_body=max_body)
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
