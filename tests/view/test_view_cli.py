"""`xacrokit view` on the command line: its options, its refusals, and a real run as a program."""

from __future__ import annotations

import io
import json
import os
import re
import signal
import subprocess
import sys
import urllib.request
from pathlib import Path

import pytest

import xacrokit.view
from browser_driver import wait_until
from xacrokit.cli import main as cli_main


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = cli_main(["view", *argv], out, err)
    return code, out.getvalue(), err.getvalue()


def test_help_lists_the_options() -> None:
    code, out, _ = run(["--help"])
    assert code == 0
    for option in ("--port", "--host", "--no-browser", "--package", "--root-dir", "FILE"):
        assert option in out


@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.20", "example.com", "::"])
def test_non_loopback_host_is_refused(gurdy: Path, host: str) -> None:
    code, out, err = run([str(gurdy), "--host", host, "--no-browser"])
    assert code == 2 and out == ""
    assert "is not a loopback address" in err and "loopback only" in err


@pytest.mark.parametrize("args", [["--port", "70000"], ["--port", "-1"], ["--interval", "0"],
                                  ["--interval", "nan"], ["--port", "http"]])
def test_bad_numbers_are_refused(gurdy: Path, args: list[str]) -> None:
    code, _, err = run([str(gurdy), "--no-browser", *args])
    assert code == 2 and "error" in err


def test_missing_file_argument() -> None:
    code, _, err = run(["--no-browser"])
    assert code == 2 and "FILE" in err


def test_unbuilt_bundle_is_explained(gurdy: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(xacrokit.view, "ASSETS", str(tmp_path / "no_assets"))
    code, out, err = run([str(gurdy), "--no-browser"])
    assert code == 2 and out == ""
    assert "not built" in err and "make view-assets" in err


def test_busy_port_is_an_error(gurdy: Path, fake_assets: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import socket
    monkeypatch.setattr(xacrokit.view, "ASSETS", str(fake_assets))
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        code, _, err = run([str(gurdy), "--no-browser", "--port", str(busy.getsockname()[1])])
    assert code == 2 and "cannot listen on 127.0.0.1:" in err


def test_runs_as_a_program_until_interrupted(gurdy: Path, bundle: Path) -> None:
    """`python -m xacrokit view FILE mapping:=value --no-browser`: prints its URL, serves, stops on Ctrl-C."""
    command = [sys.executable, "-m", "xacrokit", "view", str(gurdy), "unused:=1", "--no-browser", "--port", "0"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        line = proc.stdout.readline()
        found = re.search(r"at (http://127\.0\.0\.1:(\d+)/) \(Ctrl-C to stop\)", line)
        assert found, line
        url = found.group(1)
        with urllib.request.urlopen(url, timeout=30) as response:
            assert response.status == 200
            assert b"/assets/viewer.js" in response.read()
        with urllib.request.urlopen(url + "api/state", timeout=30) as response:
            state = json.loads(response.read())
        assert state["model"]["name"] == "gurdy" and state["error"] is None
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == 0
        err = proc.stderr.read()
        assert "loaded" in err and "3 file(s) watched" in err
        assert "Traceback" not in err
        wait_until(lambda: not port_open(int(found.group(2))), 10, "the port to close")
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)
        proc.stdout.close()
        proc.stderr.close()


def port_open(port: int) -> bool:
    import socket
    with socket.socket() as sock:
        sock.settimeout(1)
        return sock.connect_ex(("127.0.0.1", port)) == 0
