"""Property-based fuzzing of the annotation server's JSON endpoints (assist, brush, save,
pre-annotate) through the whole ASGI app in-process: any body gives 200 or a named 4xx, never a
500, and the traced memory of every request stays under a bound."""

from __future__ import annotations

import json
import tracemalloc
from collections.abc import Iterator
from typing import Any

import anyio
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from annotate.app import create_app
from annotate.store import AnnotationStore, Preannotation
from gtd.taxonomy import GRASP_TYPES
from tests.annotate.live_server import RECT_A, FakePredictor, doc, square_predictor
from tests.tiny_data import IMAGE_HEIGHT as HEIGHT
from tests.tiny_data import IMAGE_WIDTH as WIDTH
from tests.tiny_data import make_image_dataset

pytestmark = pytest.mark.slow  # a few hundred GrabCut and save requests: about a minute

PEAK_MB = 64  # per request, traced by tracemalloc (numpy and Python allocations)
ANSWERS = {200, 400, 403, 404, 409, 413, 422}
HOST = "127.0.0.1:8765"
SETTINGS = settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    root = make_image_dataset(tmp_path_factory.mktemp("fuzz") / "ds")
    pre = Preannotation(predictor=FakePredictor(square_predictor), threshold=0.5)
    store = AnnotationStore(root, preannotation=pre)
    yield create_app(store, max_body=1 << 20, allowed_hosts=frozenset({HOST}), timeout=5.0)


def call(app: Any, method: str, path: str, body: bytes) -> tuple[int, bytes]:
    """One request through the ASGI app, as uvicorn would pass it."""
    messages: list[dict[str, Any]] = []

    async def run() -> None:
        delivered = False

        async def receive() -> dict[str, Any]:
            nonlocal delivered
            if delivered:
                return {"type": "http.disconnect"}
            delivered = True
            return {"type": "http.request", "body": body, "more_body": False}

        async def send(message: dict[str, Any]) -> None:
            messages.append(message)

        scope = {
            "type": "http",
            "asgi": {"version": "3.0"},
            "http_version": "1.1",
            "method": method,
            "scheme": "http",
            "path": path,
            "raw_path": path.encode(),
            "query_string": b"",
            "root_path": "",
            "headers": [
                (b"host", HOST.encode()),
                (b"content-type", b"application/json"),
                (b"content-length", str(len(body)).encode()),
            ],
            "client": ("127.0.0.1", 1),
            "server": ("127.0.0.1", 8765),
        }
        await app(scope, receive, send)

    anyio.run(run)
    status = next(m["status"] for m in messages if m["type"] == "http.response.start")
    data = b"".join(m.get("body", b"") for m in messages if m["type"] == "http.response.body")
    return status, data


def bounded_call(app: Any, method: str, path: str, body: bytes) -> tuple[int, Any]:
    tracemalloc.start()
    try:
        status, data = call(app, method, path, body)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak / 2**20 < PEAK_MB, f"peak {peak / 2**20:.1f} MB for {body[:80]!r}"
    answer = json.loads(data)
    assert status in ANSWERS, (status, answer, body[:200])
    if status != 200:
        assert isinstance(answer["error"], str) and answer["error"]
    return status, answer


def dumps(value: Any) -> bytes:
    return json.dumps(value, allow_nan=True).encode()


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(min_value=-(10**60), max_value=10**60)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12),
    lambda children: (
        st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=8), children, max_size=5)
    ),
    max_leaves=30,
)
edges = st.sampled_from(
    [0, -1, 0.5, -0.5, WIDTH - 0.5, HEIGHT - 0.5, WIDTH, 1e308, -1e308, 10**30, 2**63, 1e-300]
)
numbers = edges | st.floats(allow_nan=True, allow_infinity=True) | st.integers(-(10**40), 10**40)
points = st.lists(st.lists(numbers | json_values, min_size=0, max_size=3), max_size=6)
strokes = st.lists(
    st.fixed_dictionaries(
        {"radius": numbers | json_values, "path": points},
        optional={"erase": st.booleans() | json_values},
    ),
    max_size=3,
)
assist_bodies = st.fixed_dictionaries(
    {"box": st.lists(numbers | json_values, min_size=0, max_size=5)},
    optional={
        "positive": points | json_values,
        "negative": points | json_values,
        "type": st.sampled_from([*GRASP_TYPES, "banana"]) | json_values,
        "prior": st.sampled_from(["box", "probs"]) | json_values,
        "scribble": strokes | json_values,
    },
)
brush_bodies = st.fixed_dictionaries(
    {"points": points | st.just(RECT_A), "strokes": strokes | json_values},
    optional={"shape_type": st.sampled_from(["polygon", "rectangle", "circle"]) | json_values},
)


@st.composite
def save_bodies(draw: st.DrawFn) -> Any:
    obj = doc(("power", RECT_A))
    for _ in range(draw(st.integers(0, 3))):
        key = draw(st.sampled_from([*obj, "shapes.0.points", "shapes.0.label", "flags"]))
        value = draw(json_values | numbers | points)
        shapes = obj.get("shapes")
        if key.startswith("shapes.0."):
            if isinstance(shapes, list) and shapes and isinstance(shapes[0], dict):
                shapes[0][key.split(".")[-1]] = value
        else:
            obj[key] = value
    return obj


@SETTINGS
@given(body=assist_bodies | json_values)
def test_assist_answers_every_body(app: Any, body: Any) -> None:
    bounded_call(app, "POST", "/api/assist/img_a", dumps(body))


@SETTINGS
@given(body=brush_bodies | json_values)
def test_brush_answers_every_body(app: Any, body: Any) -> None:
    bounded_call(app, "POST", "/api/brush/img_a", dumps(body))


@SETTINGS
@given(body=save_bodies() | json_values)
def test_save_answers_every_body(app: Any, body: Any) -> None:
    status, _ = bounded_call(app, "PUT", "/api/labels/img_b", dumps(body))
    if status == 200:  # what was saved opens again
        assert bounded_call(app, "GET", "/api/labels/img_b", b"")[0] == 200


@SETTINGS
@given(data=st.binary(max_size=300) | st.sampled_from([b"[" * 10**5, b"1" * 5000, b"-" * 10]))
def test_raw_bytes_are_answered(app: Any, data: bytes) -> None:
    for path in ("/api/assist/img_a", "/api/brush/img_a", "/api/preannotate/img_a"):
        bounded_call(app, "POST", path, data)


@SETTINGS
@given(image_id=st.text(max_size=300))
def test_any_id_is_answered(app: Any, image_id: str) -> None:
    from urllib.parse import quote

    path = "/api/labels/" + quote(image_id, safe="")
    status, _ = bounded_call(app, "GET", path, b"")
    assert status in {200, 403, 404}


def test_the_fuzzed_endpoints_really_work(app: Any) -> None:
    status, out = bounded_call(app, "POST", "/api/assist/img_a", dumps({"box": [5, 5, 40, 30]}))
    assert status in (200, 422) and ("points" in out or "positive click" in out["error"])
    status, out = bounded_call(app, "POST", "/api/preannotate/img_a", b"{}")
    assert status == 200 and np.asarray(out["shapes"][0]["points"]).shape[1] == 2
