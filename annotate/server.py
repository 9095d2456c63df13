"""`gtd-annotate`: a local web page for drawing grasp-type polygons on a `gtd-v1` dataset folder.

Three layers: `annotate.store` is the dataset (listing, reading, atomic paired saves, assist
inputs; domain errors, no HTTP); `annotate.app` is the Starlette app (route table, Host/Origin
checks, body limit, error mapping); this module binds the socket, runs the app under uvicorn and
holds the command line. uvicorn's HTTP/1.1 protocol is extended by one thing: a request deadline
that counts from a request's first byte, so a client that drips its request line, headers or body
is answered 408 (or closed) after `--timeout` seconds in all, not per read. The listen backlog is
`BACKLOG`, so bursts of concurrent requests queue instead of being reset.
"""

from __future__ import annotations

import argparse
import asyncio
import ipaddress
import logging
import os
import socket
import sys
import threading
import time
import urllib.parse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import h11
import numpy as np
import uvicorn
from uvicorn.protocols.http.h11_impl import H11Protocol

from annotate.app import REQUEST_STARTED, create_app, error_body
from annotate.store import (
    AnnotationStore,
    Preannotation,
    prepare_root,
)
from gtd.command import (
    add_device_option,
    add_max_pixels_option,
    apply_limits,
    parse_threshold,
    resolve_device,
)
from gtd.errors import GtdError, report_error
from gtd.io import DatasetError, max_pixels, set_max_pixels
from gtd.taxonomy import TAXONOMY

DEFAULT_PORT = 8765
DEFAULT_MAX_BODY = 8 * 1024 * 1024
"""Largest accepted request body in bytes: far above any hand-drawn labelme document."""
DEFAULT_TIMEOUT = 30.0
"""Seconds a request may take to arrive whole (line, headers and body), and a connection may idle."""
BACKLOG = 2048
"""Listen backlog (uvicorn's default): connections queue in the kernel while all workers are busy."""
_WILDCARD_HOSTS = {"", "0.0.0.0", "::"}


class DeadlineProtocol(H11Protocol):
    """uvicorn's h11 protocol with a deadline per request, counted from its first byte.

    The request line and headers must be complete by then, or the connection is closed; the
    body's part of the deadline is kept by the app (`annotate.app`, from `REQUEST_STARTED`), which
    answers 408. Malformed requests are answered in JSON like every other refusal.
    """

    request_timeout: float | None = DEFAULT_TIMEOUT

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._timer: asyncio.TimerHandle | None = None
        self._timed_cycle: Any = None
        self._started = time.monotonic()

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm()  # a connection that never sends its request is closed too

    def _arm(self) -> None:
        self._started = time.monotonic()
        self._timed_cycle = self.cycle
        if self.request_timeout is not None:
            self._timer = self.loop.call_later(self.request_timeout, self._expired)

    def _disarm(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None

    def _expired(self) -> None:
        self._timer = None
        if self.cycle is self._timed_cycle and not self.transport.is_closing():
            self.transport.close()  # the request line or headers are still incomplete

    def data_received(self, data: bytes) -> None:
        if self._timer is None and (self.cycle is None or self.cycle.response_complete):
            self._arm()  # the first bytes of a new request
        token = REQUEST_STARTED.set(self._started)  # copied into the request's task
        try:
            super().data_received(data)
        finally:
            REQUEST_STARTED.reset(token)
        if self.cycle is not self._timed_cycle:
            self._disarm()  # headers complete: the app holds the rest of the deadline

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def send_400_response(self, msg: str) -> None:
        body = error_body(f"Bad request syntax ({msg.rstrip('.').lower()})")
        headers = [
            (b"content-type", b"application/json"),
            (b"content-length", str(len(body)).encode()),
            (b"connection", b"close"),
        ]
        for event in (
            h11.Response(status_code=400, headers=headers, reason=b"Bad Request"),
            h11.Data(data=body),
            h11.EndOfMessage(),
        ):
            self.transport.write(self.conn.send(event) or b"")
        self.transport.close()


class AnnotationServer:
    """A bound socket and the uvicorn server that will serve the app on it.

    The interface of `socketserver`'s servers: `server_address`, `serve_forever()` (blocks),
    `shutdown()` (from another thread, returns when serving has stopped), `server_close()`.
    """

    def __init__(
        self, app: Any, sock: socket.socket, *, timeout: float | None, quiet: bool
    ) -> None:
        protocol = type("Protocol", (DeadlineProtocol,), {"request_timeout": timeout})
        self.config = uvicorn.Config(
            app,
            http=protocol,
            lifespan="off",
            log_config=None,
            access_log=not quiet,
            backlog=BACKLOG,
            timeout_keep_alive=int(timeout) if timeout is not None else 3600,
            timeout_graceful_shutdown=2,
        )
        self._server = uvicorn.Server(self.config)
        self.socket = sock
        host, port = sock.getsockname()[:2]
        self.server_address: tuple[str, int] = (str(host), int(port))
        self._stopped = threading.Event()
        if not quiet:
            logging.getLogger("uvicorn.access").addHandler(logging.StreamHandler(sys.stderr))
            logging.getLogger("uvicorn.access").setLevel(logging.INFO)

    def serve_forever(self, poll_interval: float = 0.5) -> None:
        """Serve until `shutdown()` (or Ctrl+C in the main thread); `poll_interval` is unused."""
        self._stopped.clear()
        try:
            self._server.run(sockets=[self.socket])
        finally:
            self._stopped.set()

    def shutdown(self) -> None:
        self._server.should_exit = True
        self._stopped.wait(timeout=10)

    def server_close(self) -> None:
        self.socket.close()


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on (host, port) with `BACKLOG`; port 0 picks a free one."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    return socket.create_server((host, port), family=family, backlog=BACKLOG)


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def origin_netloc(origin: str) -> str:
    """`http://lab-pc:8765` or `lab-pc:8765` -> `lab-pc:8765` (lower case), as Host/Origin carry it.

    Raises:
        ValueError: not of that form.
    """
    text = origin.strip()
    parts = urllib.parse.urlsplit(text if "//" in text else f"//{text}")
    if parts.scheme not in ("", "http", "https") or not parts.netloc or parts.path not in ("", "/"):
        raise ValueError(f"--allow-origin {origin!r}: give http://HOST:PORT")
    if parts.query or parts.fragment or "@" in parts.netloc:
        raise ValueError(f"--allow-origin {origin!r}: give http://HOST:PORT")
    return parts.netloc.lower()


def allowed_netlocs(host: str, port: int, allow_origins: Sequence[str] = ()) -> frozenset[str]:
    """Host/Origin values this server accepts: its loopback names, its own listen address
    (unless that is a wildcard such as 0.0.0.0), and every `--allow-origin`."""
    names = {f"{name}:{port}" for name in ("127.0.0.1", "localhost", "[::1]")}
    if host not in _WILDCARD_HOSTS:
        shown = f"[{host}]" if ":" in host else host
        names.add(f"{shown.lower()}:{port}")
    names.update(origin_netloc(o) for o in allow_origins)
    return frozenset(names)


def make_server(
    root: str | os.PathLike[str],
    *,
    host: str = "127.0.0.1",
    port: int = DEFAULT_PORT,
    preannotation: Preannotation | None = None,
    max_body: int = DEFAULT_MAX_BODY,
    max_pixels: int | None = None,
    timeout: float | None = DEFAULT_TIMEOUT,
    allow_origins: Sequence[str] = (),
    quiet: bool = True,
) -> AnnotationServer:
    """Build (bind, not start) the annotation server over a prepared dataset root.

    Args:
        port: TCP port; 0 picks a free one (read it from `server.server_address`).
        max_body: largest accepted request body in bytes.
        max_pixels: largest image, embedded mask or imageData, in pixels (default: the
            toolkit's limit, `gtd.io.max_pixels`, which the image readers also apply).
        timeout: seconds a request may take to arrive whole, and a connection may idle.
        allow_origins: other `http://HOST:PORT` names the page may be opened under (the Host and
            Origin checks stay on for every listen address).

    Returns:
        The server; call `serve_forever()`, `shutdown()` and `server_close()`.

    Raises:
        ValueError: a malformed `allow_origins` entry. OSError: the address cannot be bound.
    """
    store = AnnotationStore(Path(root), preannotation=preannotation, max_pixels=max_pixels)
    sock = bind(host, port)
    try:
        allowed = allowed_netlocs(host, int(sock.getsockname()[1]), allow_origins)
    except ValueError:
        sock.close()
        raise
    app = create_app(store, max_body=max_body, allowed_hosts=allowed, timeout=timeout)
    return AnnotationServer(app, sock, timeout=timeout, quiet=quiet)


def load_preannotation(
    checkpoint: str | os.PathLike[str],
    *,
    device: str = "cpu",
    threshold: float | None = None,
    epsilon: float = 1.5,
) -> Preannotation:
    """Load a model for pre-annotation and assist-by-type through `models.load_predictor`.

    Args:
        checkpoint: a gtd-train checkpoint or a gtd-export folder.
        device: device the model runs on.
        threshold: one probability threshold for all grasp types; None uses the model's
            per-class thresholds.
        epsilon: polygon simplification tolerance in pixels.

    Raises:
        ValueError: (models.PredictorError) the file is missing, unsafe or not a GTD model, or
            the model does not predict the six grasp types.
    """
    import models

    predictor = models.load_predictor(checkpoint, device=device)
    if list(predictor.class_names) != [t.name for t in TAXONOMY]:
        raise ValueError(
            f"{checkpoint}: the model predicts {list(predictor.class_names)}, not the six grasp types"
        )
    thresholds = tuple(float(t) for t in np.asarray(predictor.thresholds).reshape(-1))
    return Preannotation(
        predictor=predictor,
        threshold=thresholds if threshold is None else threshold,
        epsilon=epsilon,
        needs_depth=int(predictor.in_channels) == 4,
    )


def _port(text: str) -> int:
    """argparse `type=` for `--port`: a TCP port, 0-65535 (0: any free one)."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"must be a TCP port from 0 to 65535, got {text!r}")
    return value


_port.__name__ = "port"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gtd-annotate",
        description="Serve a local web page for drawing grasp-type polygons on a dataset folder.",
    )
    parser.add_argument(
        "root", type=Path, help="gtd-v1 dataset folder, or a folder of images to turn into one"
    )
    parser.add_argument(
        "--port",
        type=_port,
        default=DEFAULT_PORT,
        help=f"TCP port (default {DEFAULT_PORT}; 0 = any free)",
    )
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1; anything else is reachable by others)",
    )
    parser.add_argument(
        "--allow-origin",
        action="append",
        default=[],
        metavar="http://HOST:PORT",
        help="another name the page is opened under (e.g. this machine's name with --host 0.0.0.0); "
        "repeatable. Requests naming any other host are refused",
    )
    parser.add_argument(
        "--checkpoint",
        type=Path,
        help="a gtd-train checkpoint or a gtd-export folder for the pre-annotate button and "
        "assist by grasp type",
    )
    parser.add_argument(
        "--threshold",
        type=float,
        help="probability threshold for pre-annotation (default: the checkpoint's per-class thresholds)",
    )
    parser.add_argument(
        "--epsilon", type=float, default=1.5, help="polygon simplification in pixels (default 1.5)"
    )
    add_device_option(parser, what="the pre-annotation model")
    parser.add_argument(
        "--max-body-mb",
        type=float,
        default=DEFAULT_MAX_BODY / 2**20,
        help="largest accepted save in MiB (default 8)",
    )
    add_max_pixels_option(parser)
    parser.add_argument(
        "--timeout",
        type=float,
        default=DEFAULT_TIMEOUT,
        help="seconds a request may take to arrive whole (line, headers and body) and a "
        f"connection may idle (default {DEFAULT_TIMEOUT:g})",
    )
    parser.add_argument("--verbose", action="store_true", help="log every request")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run `gtd-annotate`; returns the exit status (2 for bad input)."""
    args = build_parser().parse_args(argv)
    try:
        return _serve(args)
    finally:
        set_max_pixels(None)  # --max-pixels holds for this call only, as in the other commands


def _serve(args: argparse.Namespace) -> int:
    try:
        if args.timeout <= 0 or args.max_body_mb <= 0:
            raise DatasetError(args.root, "--timeout and --max-body-mb must be positive")
        apply_limits(args)  # the store and gtd.io's image readers share one limit
        allowed = [origin_netloc(o) for o in args.allow_origin]
        root, notes = prepare_root(args.root)
        for note in notes:
            print(note, file=sys.stderr)
        preannotation = None
        if args.checkpoint is not None:
            if args.threshold is not None:
                try:
                    parse_threshold(args.threshold)
                except GtdError as e:
                    raise DatasetError(args.checkpoint, e.reason) from None
            try:
                preannotation = load_preannotation(
                    args.checkpoint,
                    device=str(resolve_device(args.device)),
                    threshold=args.threshold,
                    epsilon=args.epsilon,
                )
            except ValueError as e:  # models.CheckpointError and foreign class lists
                raise DatasetError(
                    args.checkpoint, str(e).removeprefix(f"{args.checkpoint}: ")
                ) from None
        server = make_server(
            root,
            host=args.host,
            port=args.port,
            preannotation=preannotation,
            max_body=int(args.max_body_mb * 2**20),
            max_pixels=max_pixels(),
            timeout=args.timeout,
            allow_origins=allowed,
            quiet=not args.verbose,
        )
    except (ValueError, OSError) as e:  # GtdError is a ValueError
        return report_error(e)
    host, port = str(server.server_address[0]), int(server.server_address[1])
    shown = f"[{host}]" if ":" in host else host
    if not _is_loopback(args.host):
        names = ", ".join(sorted(allowed_netlocs(args.host, port, allowed)))
        print(
            f"warning: listening on {args.host}: anyone who can reach this address can read and change "
            f"the labels in {root}; there is no authentication. Only requests naming {names} are "
            "served (add names with --allow-origin http://HOST:PORT)",
            file=sys.stderr,
        )
    images = AnnotationStore(root).list_images()
    todo = sum(1 for item in images if not item["labelled"])
    print(
        f"gtd-annotate: serving {root} ({len(images)} images, {todo} not labelled yet) at "
        f"http://{shown}:{port}/ (Ctrl+C stops)",
        file=sys.stderr,
    )
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


__all__ = [
    "BACKLOG",
    "DEFAULT_MAX_BODY",
    "DEFAULT_PORT",
    "DEFAULT_TIMEOUT",
    "AnnotationServer",
    "DeadlineProtocol",
    "allowed_netlocs",
    "bind",
    "build_parser",
    "load_preannotation",
    "main",
    "make_server",
    "origin_netloc",
]
