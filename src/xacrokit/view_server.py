"""The HTTP side of `xacrokit view`: the page, its API and the mesh files, on loopback only."""

from __future__ import annotations

import ipaddress
import json
import math
import mimetypes
import os
import socket
import sys
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any, Callable
from urllib.parse import parse_qs, unquote, urlsplit

from .view_session import Preview

LONG_POLL_SECONDS = 25.0
MAX_WAIT_SECONDS = 60.0
CONTENT_TYPES = {
    ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8", ".txt": "text/plain; charset=utf-8",
    ".stl": "model/stl", ".dae": "model/vnd.collada+xml", ".obj": "model/obj",
    ".mtl": "model/mtl", ".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg",
    ".tga": "image/x-tga", ".tif": "image/tiff", ".tiff": "image/tiff", ".bmp": "image/bmp",
    ".gif": "image/gif", ".webp": "image/webp", ".ktx2": "image/ktx2", ".svg": "image/svg+xml",
}
SECURITY_HEADERS = {
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Cross-Origin-Resource-Policy": "same-origin",
    "X-Frame-Options": "DENY",
}
PAGE_POLICY = ("default-src 'self'; img-src 'self' data: blob:; style-src 'self'; "
               "script-src 'self'; connect-src 'self' blob: data:; worker-src 'self' blob:; "
               "object-src 'none'; base-uri 'none'; frame-ancestors 'none'; form-action 'none'")
# Files from package folders are data for the page, never documents that run in its origin.
FILE_POLICY = "default-src 'none'; sandbox"
Log = Callable[[str], None]


class NotLoopback(ValueError):
    """A host the viewer refuses to listen on, because it is not a loopback address."""


def loopback_host(host: str) -> str:
    """The numeric loopback address for `host` ('localhost', 127.0.0.0/8 or ::1); NotLoopback otherwise."""
    text = host.strip().strip("[]")
    if text.lower() == "localhost":
        return "127.0.0.1"
    try:
        address = ipaddress.ip_address(text)
    except ValueError:
        raise NotLoopback(f"'{host}' is not a loopback address") from None
    if not address.is_loopback:
        raise NotLoopback(f"'{host}' is not a loopback address")
    return str(address)


def is_loopback_client(address: str) -> bool:
    try:
        parsed = ipaddress.ip_address(address)
    except ValueError:
        return False
    mapped = getattr(parsed, "ipv4_mapped", None)
    return bool(parsed.is_loopback or (mapped is not None and mapped.is_loopback))


def url_parts(path: str) -> list[str] | None:
    """The decoded segments of a URL path, or None if any is empty, '.', '..' or holds a NUL or '\\'."""
    parts = [unquote(p, errors="strict") for p in path.split("/")]
    for part in parts:
        if part in ("", ".", "..") or "\0" in part or "\\" in part or "/" in part:
            return None
    return parts


def inside(folder: str, candidate: str) -> str | None:
    """The real path of `candidate` if it is a regular file within the real path of `folder`."""
    root = os.path.realpath(folder)
    real = os.path.realpath(candidate)
    try:
        if os.path.commonpath([root, real]) != root:
            return None
    except ValueError:
        return None
    return real if os.path.isfile(real) else None


def served_file(folders: list[str], candidate: str) -> str | None:
    """The real path of `candidate` if it lies within one of `folders` (symlinks resolved)."""
    for folder in folders:
        found = inside(folder, candidate)
        if found is not None:
            return found
    return None


def content_type(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    return CONTENT_TYPES.get(ext) or mimetypes.guess_type(path)[0] or "application/octet-stream"


class ViewServer(ThreadingHTTPServer):
    """Serves one Preview; refuses to bind anything but loopback. `log` hears of failed requests."""

    daemon_threads = True
    allow_reuse_address = True

    def __init__(self, host: str, port: int, preview: Preview, assets: str,
                 log: Log | None = None) -> None:
        self.host = loopback_host(host)
        self.address_family = socket.AF_INET6 if ":" in self.host else socket.AF_INET
        self.preview = preview
        self.assets = os.path.abspath(assets)
        self.log = log
        super().__init__((self.host, port), ViewHandler)

    @property
    def port(self) -> int:
        return int(self.server_address[1])

    def handle_error(self, request: Any, client_address: Any) -> None:
        """A page that went away mid-answer is normal; anything else is reported, not printed."""
        error = sys.exc_info()[1]
        if isinstance(error, (ConnectionError, TimeoutError)):
            return
        if self.log is not None:
            self.log(f"error while answering a request: {type(error).__name__}: {error}")

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"

    def allowed_hosts(self) -> set[str]:
        """Host header values a page from this server sends (anything else may be DNS rebinding)."""
        port = self.port
        names = {self.host, "localhost", "127.0.0.1", "[::1]", f"[{self.host}]"}
        return {f"{name}:{port}" for name in names}


class ViewHandler(BaseHTTPRequestHandler):
    """GET only: /, /assets/*, /api/state, /api/urdf, and files under /pkg/, /file/ and /rel/."""

    server: ViewServer
    protocol_version = "HTTP/1.1"
    server_version = "xacrokit-view"
    sys_version = ""

    def do_GET(self) -> None:
        self.respond(send_body=True)

    def do_HEAD(self) -> None:
        self.respond(send_body=False)

    def log_message(self, format: str, *args: Any) -> None:
        pass   # no access log: the page polls all the time

    # -- dispatch ------------------------------------------------------------------------------

    def respond(self, send_body: bool) -> None:
        self.send_body = send_body
        refused = self.refusal()
        if refused is not None:
            return self.fail(*refused)
        split = urlsplit(self.path)
        try:
            self.route(split.path, parse_qs(split.query))
        except UnicodeDecodeError:
            self.fail(HTTPStatus.FORBIDDEN, "path refused")

    def refusal(self) -> tuple[HTTPStatus, str] | None:
        """Why this request is not answered at all: not from loopback, a foreign Host, stopping."""
        if not is_loopback_client(self.client_address[0]):
            return HTTPStatus.FORBIDDEN, "only loopback clients are served"
        if (self.headers.get("Host") or "").lower() not in self.server.allowed_hosts():
            return HTTPStatus.FORBIDDEN, "unexpected Host header"
        split = urlsplit(self.path)
        if split.netloc or not split.path.startswith("/"):
            return HTTPStatus.BAD_REQUEST, "bad request target"
        if self.server.preview.closed:
            return HTTPStatus.SERVICE_UNAVAILABLE, "the viewer is stopping"
        return None

    def route(self, path: str, query: dict[str, list[str]]) -> None:
        if path in ("/", "/index.html"):
            return self.asset("index.html")
        if path.startswith("/assets/"):
            return self.asset(path[len("/assets/"):])
        if path == "/api/state":
            return self.api_state(query)
        if path == "/api/urdf":
            return self.api_urdf()
        for prefix, handler in (("/pkg/", self.package_file), ("/file/", self.absolute_file),
                                ("/rel/", self.relative_file)):
            if path.startswith(prefix):
                parts = url_parts(path[len(prefix):])
                if parts is None:
                    return self.fail(HTTPStatus.FORBIDDEN, "path refused")
                return handler(parts)
        return self.fail(HTTPStatus.NOT_FOUND, "not found")

    # -- routes --------------------------------------------------------------------------------

    def asset(self, name: str) -> None:
        parts = url_parts(name)
        if parts is None or len(parts) != 1 or parts[0] not in self.asset_names():
            return self.fail(HTTPStatus.NOT_FOUND, "not found")
        found = inside(self.server.assets, os.path.join(self.server.assets, parts[0]))
        if found is None:
            return self.fail(HTTPStatus.NOT_FOUND, "not found")
        extra = {"Content-Security-Policy": PAGE_POLICY} if parts[0].endswith(".html") else {}
        self.send_file(found, extra, cache="no-cache")

    def asset_names(self) -> set[str]:
        try:
            return set(os.listdir(self.server.assets))
        except OSError:
            return set()

    def api_state(self, query: dict[str, list[str]]) -> None:
        after = number(query, "after", int)
        seen = number(query, "model", int)
        wait = min(max(number(query, "wait", float) or LONG_POLL_SECONDS, 0.0), MAX_WAIT_SECONDS)
        preview = self.server.preview
        state = preview.state(seen) if after is None else preview.wait(after, wait, seen)
        if preview.closed:
            return self.fail(HTTPStatus.SERVICE_UNAVAILABLE, "the viewer is stopping")
        self.send_bytes(json.dumps(state).encode(), "application/json")

    def api_urdf(self) -> None:
        model = self.server.preview.model()
        if model is None:
            return self.fail(HTTPStatus.NOT_FOUND, "no model has expanded yet")
        self.send_bytes(model.urdf.encode(), "application/xml; charset=utf-8",
                        {"Content-Security-Policy": FILE_POLICY})

    def package_file(self, parts: list[str]) -> None:
        """/pkg/NAME/REL: a file of a package the model references (package://NAME/REL)."""
        folder = self.server.preview.folder(parts[0])
        found = inside(folder, os.path.join(folder, *parts[1:])) if folder and len(parts) > 1 else None
        self.send_found(found)

    def absolute_file(self, parts: list[str]) -> None:
        """/file/ABS: file:///ABS, served only if it lies in one of the model's package folders."""
        self.send_found(served_file(self.server.preview.folders(), os.path.join(os.sep, *parts)))

    def relative_file(self, parts: list[str]) -> None:
        """/rel/REL: a mesh path relative to the input file, served only inside a package folder."""
        base = os.path.dirname(self.server.preview.input_file)
        self.send_found(served_file(self.server.preview.folders(), os.path.join(base, *parts)))

    # -- responses -----------------------------------------------------------------------------

    def send_found(self, found: str | None) -> None:
        if found is None:
            return self.fail(HTTPStatus.NOT_FOUND, "not found in the model's package folders")
        self.send_file(found, {"Content-Security-Policy": FILE_POLICY}, cache="no-cache")

    def send_file(self, path: str, extra: dict[str, str], cache: str) -> None:
        try:
            with open(path, "rb") as handle:
                body = handle.read()
        except OSError:
            return self.fail(HTTPStatus.NOT_FOUND, "not found")
        self.send_bytes(body, content_type(path), extra, cache)

    def send_bytes(self, body: bytes, kind: str, extra: dict[str, str] | None = None,
                   cache: str = "no-store") -> None:
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", cache)
        for key, value in {**SECURITY_HEADERS, **(extra or {})}.items():
            self.send_header(key, value)
        self.end_headers()
        if self.send_body:
            self.wfile.write(body)

    def fail(self, status: HTTPStatus, reason: str) -> None:
        body = f"{status.value} {status.phrase}: {reason}\n".encode()
        self.send_response(status)
        if status == HTTPStatus.SERVICE_UNAVAILABLE:
            self.send_header("Connection", "close")
            self.close_connection = True
        self.send_header("Content-Type", "text/plain; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        for key, value in SECURITY_HEADERS.items():
            self.send_header(key, value)
        self.end_headers()
        if self.send_body:
            self.wfile.write(body)


def number(query: dict[str, list[str]], name: str, kind: type) -> Any:
    """The query parameter `name` as an int or float (None if absent, malformed or not finite)."""
    values = query.get(name)
    try:
        value = kind(values[0]) if values else None
    except ValueError:
        return None
    return value if value is None or math.isfinite(value) else None


class Viewer:
    """A running preview: the server and the watcher, each on its own thread until close()."""

    def __init__(self, preview: Preview, host: str, port: int, assets: str,
                 interval: float = 0.3, log: Log | None = None) -> None:
        self.preview = preview
        self.server = ViewServer(host, port, preview, assets, log)
        self.stop = threading.Event()
        self.watcher = threading.Thread(target=preview.watch, args=(self.stop, interval),
                                         name="xacrokit-view-watch", daemon=True)
        self.serving = threading.Event()

    @property
    def url(self) -> str:
        return self.server.url

    def start(self) -> Viewer:
        """Watch and serve in the background (tests); main() calls serve_forever() instead."""
        self.watcher.start()
        self.serving.set()
        threading.Thread(target=self.server.serve_forever, args=(0.1,), name="xacrokit-view-http",
                         daemon=True).start()
        return self

    def serve_forever(self) -> None:
        self.watcher.start()
        self.serving.set()
        self.server.serve_forever()

    def close(self) -> None:
        if self.stop.is_set():
            return
        self.stop.set()
        self.preview.close()
        if self.serving.is_set():
            self.server.shutdown()
        self.server.server_close()
        if self.watcher.is_alive():
            self.watcher.join(timeout=5)

    def __enter__(self) -> Viewer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()
