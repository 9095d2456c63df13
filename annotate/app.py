"""The web side of `gtd-annotate`: a Starlette app over an `AnnotationStore`.

Routes (IDs are image file stems, percent-decoded once):

    GET  /                        the page (annotate/static/, ES modules, no build step)
    GET  /static/PATH             the page's scripts and style sheet (a fixed table of files)
    GET  /api/config              grasp-type palette, what is available (pre-annotation, assist)
    GET  /api/images              every image with its review status (a broken label file is
                                  reported on its image, the list still answers)
    GET  /api/image/ID            the image bytes
    GET  /api/depth/ID            depth/ID.png colour-mapped for viewing (PNG), 404 without depth
    GET  /api/labels/ID           labelme JSON of the image (a fresh document if there is none)
    PUT  /api/labels/ID           save labelme JSON (?replace=1 replaces a file that does not open)
    POST /api/preannotate/ID      polygons proposed from a checkpoint's probability maps
    POST /api/assist/ID           {"box", "positive"?, "negative"?, "type"?, "prior"?, "scribble"?}
    POST /api/brush/ID            {"points", "shape_type"?, "strokes"} -> {"polygons"}

Every request must name this server in its Host header (DNS rebinding); writes must come from
this page's origin (or one allowed with `--allow-origin`), as `application/json` with a
Content-Length within the body limit, checked before a byte of the body is read; the body must
arrive before the request's deadline (counted from its first byte, see `annotate.server`). The
store's domain errors map to status codes in one table (`STATUS`); anything else is a JSON 500
and one console line. Every answer is JSON or a file, never a traceback, and no answer names
ROOT's absolute path.
"""

from __future__ import annotations

import contextvars
import json
import math
import os
import sys
import time
import urllib.parse
from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

import anyio
from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.requests import ClientDisconnect, Request
from starlette.responses import JSONResponse, Response
from starlette.routing import Route
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from annotate import store as st
from gtd import review
from gtd.errors import DatasetError, GtdError, LimitError
from gtd.taxonomy import TAXONOMY

STATIC_DIR = Path(__file__).resolve().parent / "static"
_STATIC_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
}
_SECURITY_HEADERS = [
    (b"cache-control", b"no-store"),
    (b"x-content-type-options", b"nosniff"),
    (b"content-security-policy", b"default-src 'self'; img-src 'self' blob:"),
]
WRITE_METHODS = ["PUT", "POST"]
SERVED_METHODS = ("GET", "HEAD", *WRITE_METHODS)

STATUS: dict[type[Exception], int] = {
    st.Malformed: 400,
    st.Forbidden: 403,
    st.NotFound: 404,
    st.Conflict: 409,
    st.TooLarge: 413,
    st.Invalid: 422,
    st.WriteFailed: 500,
    st.ModelFailed: 500,
}
"""Domain error -> HTTP status; other GtdErrors are 422 (413 for LimitError)."""

REQUEST_STARTED: contextvars.ContextVar[float | None] = contextvars.ContextVar(
    "gtd_annotate_request_started", default=None
)
"""`time.monotonic()` of a request's first byte, set by the server's protocol for its task."""


class RequestRefused(Exception):
    """A request refused by the transport itself (Host, Origin, framing, deadline)."""

    def __init__(self, status: int, message: str, *, close: bool = False) -> None:
        super().__init__(message)
        self.status = status
        self.message = message
        self.close = close


def _json_response(status: int, message: str, *, close: bool = False) -> JSONResponse:
    headers = {"Connection": "close"} if close else None
    return JSONResponse({"error": message}, status_code=status, headers=headers)


def create_app(
    store: st.AnnotationStore,
    *,
    max_body: int,
    allowed_hosts: frozenset[str],
    timeout: float | None,
) -> Starlette:
    """The ASGI app serving `store`.

    Args:
        max_body: largest accepted request body in bytes (413 above it, nothing read).
        allowed_hosts: accepted Host header and Origin values ("127.0.0.1:8765", ...).
        timeout: seconds a request may take to arrive whole, counted from its first byte
            (None: no deadline).
    """
    root_text = str(store.root)
    static = {
        "/" + p.relative_to(STATIC_DIR).as_posix(): p
        for p in sorted(STATIC_DIR.rglob("*"))
        if p.suffix in _STATIC_TYPES and p.is_file()
    }

    def scrub(message: str) -> str:
        # Last line of defence: whatever an error says, ROOT's absolute path stays on the server.
        return message.replace(root_text + os.sep, "").replace(root_text, ".")

    async def read_body(request: Request) -> bytes:
        """Check a write's origin and framing, then read its body before the deadline."""
        origin = request.headers.get("origin")
        if origin is not None and urllib.parse.urlsplit(origin).netloc.lower() not in allowed_hosts:
            raise RequestRefused(
                403, f"requests from {origin} are not accepted (see --allow-origin)", close=True
            )
        content_type = request.headers.get("content-type", "").split(";")[0].strip().lower()
        if content_type != "application/json":
            raise RequestRefused(415, "saves must be sent as application/json", close=True)
        if request.headers.get("transfer-encoding"):
            raise RequestRefused(
                411, "chunked bodies are not accepted; send Content-Length", close=True
            )
        length_text = request.headers.get("content-length")
        if length_text is None or not length_text.isdigit() or len(length_text) > 18:
            raise RequestRefused(411, "Content-Length required", close=True)
        length = int(length_text)
        if length > max_body:
            raise RequestRefused(
                413, f"request body of {length} bytes is over the {max_body}-byte limit", close=True
            )
        started = REQUEST_STARTED.get() or time.monotonic()
        remaining = math.inf if timeout is None else started + timeout - time.monotonic()
        chunks: list[bytes] = []
        try:
            with anyio.fail_after(max(remaining, 0.0)):
                async for chunk in request.stream():
                    chunks.append(chunk)
        except TimeoutError:
            raise RequestRefused(
                408, f"the request body did not arrive within {timeout:g} s", close=True
            ) from None
        body = b"".join(chunks)
        if len(body) != length:
            raise RequestRefused(400, "request body shorter than its Content-Length", close=True)
        return body

    def image_id(request: Request) -> str:
        return st.check_id(request.path_params["image_id"])

    def blocking(fn: Callable[..., Any]) -> Callable[[Request], Awaitable[Response]]:
        """An endpoint running `fn(request)` (the store's disk and pixel work) in a thread."""

        async def endpoint(request: Request) -> Response:
            result = await run_in_threadpool(fn, request)
            return result if isinstance(result, Response) else JSONResponse(result)

        return endpoint

    def writing(
        fn: Callable[[Request, str, bytes], Any], *, method: str = "POST"
    ) -> Callable[[Request], Awaitable[Response]]:
        """An endpoint that checks the ID, then the method, reads the body, runs `fn` in a
        thread. Routed for PUT and POST both, so a bad ID is refused as such (403) whatever
        the method, and the wrong method of the two is a 405."""

        async def endpoint(request: Request) -> Response:
            ident = image_id(request)
            if request.method != method:
                raise RequestRefused(405, f"only {method} is accepted here", close=True)
            body = await read_body(request)
            return JSONResponse(await run_in_threadpool(fn, request, ident, body))

        return endpoint

    def page(request: Request) -> Response:
        path = static.get(request.path_params.get("name", "/index.html"))
        if path is None:
            raise st.NotFound("not found")
        return Response(path.read_bytes(), media_type=_STATIC_TYPES[path.suffix])

    def config(request: Request) -> dict[str, Any]:
        return {
            "root": store.root.name,
            "types": [
                {
                    "name": t.name,
                    "index": t.index,
                    "colour": list(t.colour),
                    "family": t.family.value,
                    "description": t.description,
                }
                for t in TAXONOMY
            ],
            "preannotate": store.preannotation is not None,
            "assist_types": store.preannotation is not None,
            "review_states": list(review.REVIEW_STATES),
            "max_body": max_body,
        }

    def image(request: Request) -> Response:
        data, content_type = store.image_bytes(image_id(request))
        return Response(data, media_type=content_type)

    def depth(request: Request) -> Response:
        return Response(store.depth_png(image_id(request)), media_type="image/png")

    def labels(request: Request) -> dict[str, Any]:
        return store.load_labels(image_id(request))

    def save(request: Request, ident: str, body: bytes) -> dict[str, Any]:
        replace = request.query_params.get("replace", "0") in ("1", "true", "yes")
        return store.save_labels(ident, body, replace=replace)

    routes = [
        Route("/", blocking(page), methods=["GET"]),
        Route("/index.html", blocking(page), methods=["GET"]),
        Route("/static{name:path}", blocking(page), methods=["GET"]),
        Route("/favicon.ico", lambda r: Response(b"", 204, media_type="image/x-icon")),
        Route("/api/config", blocking(config), methods=["GET"]),
        Route("/api/images", blocking(lambda r: {"images": store.list_images()}), methods=["GET"]),
        Route("/api/image/{image_id:path}", blocking(image), methods=["GET"]),
        Route("/api/depth/{image_id:path}", blocking(depth), methods=["GET"]),
        Route("/api/labels/{image_id:path}", blocking(labels), methods=["GET"]),
        Route("/api/labels/{image_id:path}", writing(save, method="PUT"), methods=WRITE_METHODS),
        Route(
            "/api/preannotate/{image_id:path}",
            writing(lambda r, i, b: store.preannotate(i)),
            methods=WRITE_METHODS,
        ),
        Route(
            "/api/assist/{image_id:path}",
            writing(lambda r, i, b: store.assist(i, b)),
            methods=WRITE_METHODS,
        ),
        Route(
            "/api/brush/{image_id:path}",
            writing(lambda r, i, b: store.brush(i, b)),
            methods=WRITE_METHODS,
        ),
    ]

    async def refused(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, RequestRefused)
        return _json_response(exc.status, scrub(exc.message), close=exc.close)

    async def domain(request: Request, exc: Exception) -> Response:
        status = next((code for cls, code in STATUS.items() if isinstance(exc, cls)), 422)
        if isinstance(exc, LimitError) and not isinstance(exc, st.StoreError):
            status = 413
        if isinstance(exc, DatasetError) and not isinstance(exc, st.StoreError):
            message = f"{store.rel(exc.path)}: {exc.reason}"
        else:
            message = exc.reason if isinstance(exc, GtdError) else str(exc)
        return _json_response(status, scrub(message))

    async def os_error(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, OSError)
        where = store.rel(exc.filename) if exc.filename else "a file"
        return _json_response(500, scrub(f"{where}: {exc.strerror or type(exc).__name__}"))

    async def http_exception(request: Request, exc: Exception) -> Response:
        assert isinstance(exc, HTTPException)
        message = "not found" if exc.status_code == 404 else str(exc.detail)
        if exc.status_code == 405:
            message = f"{request.method} is not allowed here"
        return _json_response(exc.status_code, message)

    return Starlette(
        routes=routes,
        middleware=[
            Middleware(GuardMiddleware, allowed_hosts=allowed_hosts, scrub=scrub),
        ],
        exception_handlers={
            RequestRefused: refused,
            st.StoreError: domain,
            GtdError: domain,
            OSError: os_error,
            HTTPException: http_exception,
        },
    )


class GuardMiddleware:
    """Outermost checks and answers: the request target and method, the Host header, the
    security headers on every answer, and a JSON 500 for anything unexpected.

    Runs before routing, so a request that names another host reaches no endpoint.
    """

    def __init__(
        self, app: ASGIApp, *, allowed_hosts: frozenset[str], scrub: Callable[[str], str]
    ) -> None:
        self.app = app
        self.allowed_hosts = allowed_hosts
        self.scrub = scrub

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def send_with_headers(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
                message = {**message, "headers": [*message.get("headers", []), *_SECURITY_HEADERS]}
            await send(message)

        refusal = self._refusal(scope)
        if refusal is not None:
            status, text = refusal
            await _json_response(status, text, close=True)(scope, receive, send_with_headers)
            return
        try:
            await self.app(scope, receive, send_with_headers)
        except ClientDisconnect:
            return  # the browser went away mid-request: nobody to answer
        except Exception as e:  # never a dropped connection or a traceback
            message = self.scrub(f"{type(e).__name__}: {e}")
            print(f"gtd-annotate: {scope['method']} {scope['path']}: {message}", file=sys.stderr)
            if not started:
                response = _json_response(500, f"internal error: {message}", close=True)
                await response(scope, receive, send_with_headers)

    def _refusal(self, scope: Scope) -> tuple[int, str] | None:
        if scope["method"] not in SERVED_METHODS:
            return 501, f"unsupported method ({scope['method']!r})"
        raw = scope.get("raw_path") or scope["path"].encode()
        if not raw.startswith(b"/"):
            return 403, "absolute-form request targets are not served"
        try:  # decoded once, strictly: a malformed escape is an error, not a replacement char
            urllib.parse.unquote(raw.decode("ascii"), errors="strict")
        except UnicodeDecodeError:
            return 400, "bad request: the path is not valid percent-encoded UTF-8"
        host = ""
        for name, value in scope["headers"]:
            if name == b"host":
                host = value.decode("latin-1").lower()
        if host not in self.allowed_hosts:
            return 403, (
                "unexpected Host header (only this server's own page may talk to it; "
                "see gtd-annotate --allow-origin)"
            )
        return None


def error_body(message: str) -> bytes:
    """The JSON error body every refusal carries."""
    return json.dumps({"error": message}).encode("utf-8")


__all__ = [
    "REQUEST_STARTED",
    "STATUS",
    "GuardMiddleware",
    "RequestRefused",
    "create_app",
    "error_body",
]
