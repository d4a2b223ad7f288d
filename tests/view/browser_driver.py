"""A small W3C WebDriver client (urllib only) for headless Debian Chromium through chromedriver."""

from __future__ import annotations

import base64
import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
import urllib.error
import urllib.request
from typing import Any, Callable

CHROMIUM = ("/usr/bin/chromium", "/usr/bin/chromium-browser")
CHROMEDRIVER = ("/usr/bin/chromedriver", "/usr/lib/chromium/chromedriver")
# Without these the browser waits on the (closed) network; swiftshader gives WebGL without a GPU.
CHROME_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-dev-shm-usage", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
               "--disable-extensions", "--no-default-browser-check", "--mute-audio",
               "--disable-features=Translate,MediaRouter,OptimizationHints",
               "--hide-scrollbars", "--force-device-scale-factor=1"]
ELEMENT = "element-6066-11e4-a52e-4f735466cecf"


class WebDriverError(RuntimeError):
    pass


def find_browser() -> tuple[str, str] | None:
    """(chromium, chromedriver) paths, or None when either is missing."""
    browser = next((p for p in CHROMIUM if os.access(p, os.X_OK)), shutil.which("chromium"))
    driver = next((p for p in CHROMEDRIVER if os.access(p, os.X_OK)), shutil.which("chromedriver"))
    return (browser, driver) if browser and driver else None


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def wait_until(condition: Callable[[], Any], timeout: float, what: str, interval: float = 0.1) -> Any:
    """Call `condition` until it returns something truthy; raise TimeoutError after `timeout` seconds."""
    deadline = time.monotonic() + timeout
    last: Any = None
    while True:
        last = condition()
        if last:
            return last
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout:.0f}s waiting for {what} (last: {last!r})")
        time.sleep(interval)


class Browser:
    """One chromedriver process with one headless Chromium session."""

    def __init__(self, browser: str, driver: str, width: int = 1280, height: int = 800) -> None:
        self.profile = tempfile.mkdtemp(prefix="xacrokit-chromium-")
        self.port = free_port()
        self.log = open(os.path.join(self.profile, "chromedriver.log"), "wb")
        self.driver = subprocess.Popen([driver, f"--port={self.port}", "--allowed-ips=127.0.0.1"],
                                       stdout=self.log, stderr=subprocess.STDOUT)
        self.base = f"http://127.0.0.1:{self.port}"
        self.session = ""
        try:
            wait_until(self._driver_ready, 20, "chromedriver to start")
            args = CHROME_ARGS + [f"--user-data-dir={os.path.join(self.profile, 'user')}",
                                  f"--window-size={width},{height}"]
            caps = {"capabilities": {"alwaysMatch": {
                "browserName": "chrome",
                "goog:chromeOptions": {"binary": browser, "args": args},
                "goog:loggingPrefs": {"browser": "ALL"},
                "timeouts": {"script": 30000, "pageLoad": 30000}}}}
            self.session = self._call("POST", "/session", caps)["sessionId"]
            self.viewport(width, height)
        except BaseException:
            self.close()
            raise

    def _driver_ready(self) -> bool:
        try:
            return bool(self._call("GET", "/status").get("ready"))
        except (OSError, WebDriverError):
            return False

    def _call(self, method: str, path: str, body: Any = None, timeout: float = 60) -> Any:
        data = json.dumps(body).encode() if body is not None else (b"{}" if method == "POST" else None)
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                payload = json.loads(response.read() or b"{}")
        except urllib.error.HTTPError as exc:
            detail = json.loads(exc.read() or b"{}").get("value", {})
            raise WebDriverError(f"{method} {path}: {detail.get('error')}: {detail.get('message')}") from None
        return payload.get("value")

    def call(self, method: str, path: str, body: Any = None) -> Any:
        return self._call(method, f"/session/{self.session}{path}", body)

    # -- the few commands the tests use -------------------------------------------------------

    def viewport(self, width: int, height: int) -> None:
        """Size the window so that the page itself (not the window) is width x height."""
        for _ in range(3):
            inner = self.script("return [window.innerWidth, window.innerHeight]")
            if inner == [width, height]:
                return
            rect = self.call("GET", "/window/rect")
            self.call("POST", "/window/rect", {"width": rect["width"] + width - inner[0],
                                               "height": rect["height"] + height - inner[1]})

    def get(self, url: str) -> None:
        self.call("POST", "/url", {"url": url})

    def script(self, source: str, *args: Any) -> Any:
        return self.call("POST", "/execute/sync", {"script": source, "args": list(args)})

    def find(self, css: str) -> str:
        found = self.call("POST", "/element", {"using": "css selector", "value": css})
        return found[ELEMENT]

    def click(self, element: str) -> None:
        self.call("POST", f"/element/{element}/click")

    def rect(self, element: str) -> dict[str, float]:
        return self.call("GET", f"/element/{element}/rect")

    def text(self, element: str) -> str:
        return self.call("GET", f"/element/{element}/text")

    def drag(self, element: str, dx: int, dy: int, steps: int = 10) -> None:
        """Press the left button on the element's centre, move by (dx, dy) and let go."""
        moves = [{"type": "pointerMove", "duration": 20, "origin": {ELEMENT: element},
                  "x": round(dx * i / steps), "y": round(dy * i / steps)} for i in range(1, steps + 1)]
        actions = [{"type": "pointerMove", "duration": 0, "origin": {ELEMENT: element}, "x": 0, "y": 0},
                   {"type": "pointerDown", "button": 0}, *moves, {"type": "pointerUp", "button": 0}]
        self.call("POST", "/actions", {"actions": [{"type": "pointer", "id": "mouse",
                                                    "parameters": {"pointerType": "mouse"},
                                                    "actions": actions}]})
        self.call("DELETE", "/actions")

    def screenshot(self) -> bytes:
        return base64.b64decode(self.call("GET", "/screenshot"))

    def console(self) -> list[dict[str, Any]]:
        try:
            return self.call("POST", "/se/log", {"type": "browser"}) or []
        except WebDriverError:
            return []

    def close(self) -> None:
        if self.session:
            try:
                self._call("DELETE", f"/session/{self.session}", timeout=20)
            except (OSError, WebDriverError):
                pass
            self.session = ""
        if self.driver.poll() is None:
            self.driver.terminate()
            try:
                self.driver.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.driver.kill()
                self.driver.wait(timeout=10)
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)
