"""Fixtures for the `xacrokit view` tests: a Gurdy copy to edit, running viewers, a stand-in bundle."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path
from typing import Callable, Iterator

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from xacrokit.view import ASSETS, assets_ready   # noqa: E402
from xacrokit.view_server import Viewer   # noqa: E402
from xacrokit.view_session import Preview, Source   # noqa: E402
from view_support import GURDY   # noqa: E402


@pytest.fixture
def gurdy(tmp_path: Path) -> Path:
    """A private copy of the Gurdy package; returns the path of its top xacro file."""
    copy = tmp_path / "ws" / "gurdy"
    shutil.copytree(GURDY, copy)
    return copy / "robot" / "gurdy.urdf.xacro"


@pytest.fixture
def fake_assets(tmp_path: Path) -> Path:
    """A stand-in bundle, so the server tests run without npm."""
    folder = tmp_path / "assets"
    folder.mkdir()
    (folder / "index.html").write_text("<!doctype html><title>test page</title>\n")
    (folder / "viewer.js").write_text("window.loaded = true;\n")
    (folder / "viewer.css").write_text("body {}\n")
    return folder


@pytest.fixture
def start_viewer(fake_assets: Path) -> Iterator[Callable[..., Viewer]]:
    """Start a Preview + server on 127.0.0.1 (any port) for a Source; all are closed after the test."""
    running: list[Viewer] = []

    def start(source: Source, assets: Path | str = fake_assets, interval: float = 0.1,
              host: str = "127.0.0.1") -> Viewer:
        preview = Preview(source)
        preview.refresh()
        viewer = Viewer(preview, host, 0, str(assets), interval).start()
        running.append(viewer)
        return viewer

    yield start
    for viewer in running:
        viewer.close()


@pytest.fixture
def bundle() -> Path:
    if not assets_ready(ASSETS):
        pytest.skip("the viewer bundle is not built (make view-assets)")
    return Path(ASSETS)
