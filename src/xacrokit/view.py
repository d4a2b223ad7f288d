"""`xacrokit view FILE`: a live 3D preview in the browser, served on loopback, reloaded on every save."""

from __future__ import annotations

import argparse
import os
from typing import TYPE_CHECKING, Sequence, TextIO

from .cli import EXIT_ERROR, EXIT_OK, input_parser, parse_input_args

if TYPE_CHECKING:
    from .view_session import Source

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "viewer_assets")
BUILD_HINT = "build them with `make view-assets` (or `cd web && npm ci && npm run build`)"


def assets_ready(folder: str) -> bool:
    return all(os.path.isfile(os.path.join(folder, name)) for name in ("index.html", "viewer.js"))


def build_parser() -> argparse.ArgumentParser:
    parser = input_parser("xacrokit view", "Show the expanded robot in the browser: joint sliders, "
                          "link frames, check findings; reloads when any file it read changes.")
    parser.add_argument("--port", type=int, default=0, metavar="N",
                        help="port to listen on (default 0: any free port)")
    parser.add_argument("--host", default="127.0.0.1", metavar="ADDR",
                        help="loopback address to listen on: 127.0.0.1 (default), another "
                             "127.x.y.z, ::1 or localhost; other addresses are refused")
    parser.add_argument("--no-browser", action="store_true", help="do not open a browser")
    parser.add_argument("--interval", type=float, default=0.3, metavar="SECONDS",
                        help="how often to look for changed files (default 0.3)")
    return parser


def main(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """Expand FILE, serve the viewer page and keep it up to date until Ctrl-C."""
    parser = build_parser()
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    from .view_server import NotLoopback, loopback_host
    from .view_session import Source
    try:
        loopback_host(options.host)
    except NotLoopback as exc:
        stderr.write(f"xacrokit view: error: {exc}: the viewer serves your files, so it listens "
                     "on loopback only (127.0.0.1, ::1 or localhost)\n")
        return EXIT_ERROR
    if not 0 <= options.port <= 65535 or not 0 < options.interval <= 60:
        stderr.write("xacrokit view: error: --port must be 0..65535 and --interval 0..60 seconds\n")
        return EXIT_ERROR
    if not assets_ready(ASSETS):
        stderr.write(f"xacrokit view: error: the viewer page is not built ({ASSETS}); {BUILD_HINT}\n")
        return EXIT_ERROR
    from .cli import limit_settings
    source = Source(options.input, mappings, dict(options.package), options.root_dir,
                    settings=limit_settings(options))
    try:
        return serve(source, options, stdout, stderr)
    except KeyboardInterrupt:
        return EXIT_OK


def serve(source: Source, options: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """Expand once, then serve and watch until Ctrl-C (the first error is shown, not fatal)."""
    from .view_server import Viewer
    from .view_session import Preview

    def log(line: str) -> None:
        stderr.write(f"xacrokit view: {line}\n")
        stderr.flush()

    preview = Preview(source, log)
    preview.refresh()
    try:
        viewer = Viewer(preview, options.host, options.port, ASSETS, options.interval, log)
    except OSError as exc:
        stderr.write(f"xacrokit view: error: cannot listen on {options.host}:{options.port}: "
                     f"{exc.strerror or exc}\n")
        return EXIT_ERROR
    stdout.write(f"xacrokit view: serving {options.input} at {viewer.url} (Ctrl-C to stop)\n")
    stdout.flush()
    if not options.no_browser:
        open_browser(viewer.url)
    try:
        viewer.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        viewer.close()
    return EXIT_OK


def open_browser(url: str) -> None:
    import webbrowser
    try:
        webbrowser.open(url)
    except Exception:   # no browser is not an error: the URL is printed
        pass
