"""Helpers shared by the `xacrokit view` tests: where Gurdy is, and a raw HTTP client for a viewer."""

from __future__ import annotations

import http.client
import json
from pathlib import Path
from typing import Any

from xacrokit.view_server import Viewer

ROOT = Path(__file__).resolve().parents[2]
GURDY = ROOT / "examples" / "gurdy"
GURDY_TOP = "examples/gurdy/robot/gurdy.urdf.xacro"


class Client:
    """Raw HTTP/1.1 requests to a viewer (http.client sends the path exactly as given)."""

    def __init__(self, viewer: Viewer) -> None:
        self.viewer = viewer
        self.host = viewer.server.host
        self.port = viewer.server.port

    def get(self, path: str, headers: dict[str, str] | None = None,
            method: str = "GET") -> tuple[int, dict[str, str], bytes]:
        conn = http.client.HTTPConnection(self.host, self.port, timeout=30)
        try:
            conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
            sent = {"Host": f"{self.host}:{self.port}", **(headers or {})}
            for key, value in sent.items():
                conn.putheader(key, value)
            conn.endheaders()
            response = conn.getresponse()
            return response.status, {k.lower(): v for k, v in response.getheaders()}, response.read()
        finally:
            conn.close()

    def json(self, path: str) -> Any:
        status, _, body = self.get(path)
        assert status == 200, body
        return json.loads(body)
