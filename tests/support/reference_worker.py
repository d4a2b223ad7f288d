"""A persistent reference xacro 2.1.1 process, for tests that expand many small documents.

Starting the reference costs ~60 ms per process; this keeps one running. The same file is both:

* the worker, run as a script by the reference's own interpreter (.venv-ref/bin/python). It reads
  one JSON request per line on stdin and answers one JSON line on its stdout. A request is
  `{"files": {relpath: text}, "entry": relpath, "mappings": {name: value}, "folder": dir?}`:
  the files are written into `folder` (or a fresh temporary folder, removed afterwards), the
  worker changes into it and runs `xacro.process_file(entry, mappings=...)` and
  `.toprettyxml(indent='  ')`, which is exactly the text the `xacro` command prints. The
  answer is `{"ok": true, "output": text, "stderr": text, "pywarnings": [...]}` (`stderr`: what
  xacro printed, its warnings; `pywarnings`: Python's own warnings, recorded apart) or
  `{"ok": false, "error": message, "traceback": bool, "stderr": text}` (`traceback`: the
  reference crashed with something other than its own XacroException or an XML syntax error,
  where the command would print a Python traceback).
* the client (`ReferenceWorker`), imported by the tests: it starts the worker, sends requests,
  and replaces the process after a hang or a crash.

The reference runs only here, as a black box in its own interpreter; nothing imports it into
the test process.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, Mapping

try:
    from .line_worker import LineWorker   # the tests import this module from the support package
except ImportError:   # run as the worker script (no package): its own folder is on sys.path
    from line_worker import LineWorker

ROOT = Path(__file__).resolve().parents[2]
REFERENCE_PYTHON = ROOT / ".venv-ref" / "bin" / "python"


def reference_available() -> bool:
    return REFERENCE_PYTHON.exists()


# -- the worker side (runs under the reference's interpreter) -----------------------------------

def _write_files(folder: str, files: Mapping[str, str]) -> None:
    for relative, text in files.items():
        path = os.path.join(folder, relative)
        os.makedirs(os.path.dirname(path) or folder, exist_ok=True)
        with open(path, "w", encoding="utf-8", newline="") as handle:
            handle.write(text)


def _serve() -> None:  # pragma: no cover - runs in the reference's interpreter
    import shutil
    import traceback
    import xml.parsers.expat

    # The channel is a private copy of stdout; whatever the reference prints goes to a
    # capture file on fd 2 (and fd 1 points there too), read back after each request.
    channel = os.fdopen(os.dup(1), "w", encoding="utf-8")
    capture = tempfile.TemporaryFile(mode="w+b")
    os.dup2(capture.fileno(), 2)
    os.dup2(capture.fileno(), 1)

    import warnings

    import xacro

    def captured() -> str:
        sys.stdout.flush()
        sys.stderr.flush()
        capture.seek(0)
        text = capture.read().decode("utf-8", "replace")
        capture.seek(0)
        capture.truncate()
        return text

    home = os.getcwd()
    for line in sys.stdin:
        request = json.loads(line)
        folder = request.get("folder")
        scratch = None
        if not folder:
            folder = scratch = tempfile.mkdtemp(prefix="xacro-ref-")
        try:
            _write_files(folder, request.get("files", {}))
            os.chdir(folder)
            # the command starts with a fresh module: reset the state a run leaves behind
            del xacro.all_includes[:]
            xacro.substitution_args_context.clear()
            xacro.root_dir = os.curdir
            xacro.verbosity = 1
            # Python's own warnings (SyntaxWarning: "is" with a literal, from compiling an
            # expression) are recorded apart: a long-lived process shows each only once, and
            # so does xacrokit, which reuses compiled expressions across runs in a process.
            caught: list[Any] = []
            try:
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always")
                    doc = xacro.process_file(request["entry"], mappings=dict(request.get("mappings") or {}))
                output = doc.toprettyxml(indent="  ")
                output.encode("utf-8")   # the command writes UTF-8: a lone surrogate fails there
                answer: dict[str, Any] = {"ok": True, "output": output}
            except (xacro.XacroException, xml.parsers.expat.ExpatError) as exc:
                answer = {"ok": False, "error": f"{type(exc).__name__}: {exc}", "traceback": False}
            except Exception as exc:  # noqa: BLE001 - a crash of the reference is a result
                answer = {"ok": False, "error": f"{type(exc).__name__}: {exc}", "traceback": True,
                          "detail": traceback.format_exc()[-2000:]}
        finally:
            os.chdir(home)
            if scratch:
                shutil.rmtree(scratch, ignore_errors=True)
        answer["stderr"] = captured()
        answer["pywarnings"] = [f"{w.category.__name__}: {w.message}" for w in caught]
        channel.write(json.dumps(answer) + "\n")
        channel.flush()


# -- the client side (runs in the tests) ---------------------------------------------------------

class ReferenceWorker(LineWorker):
    """A long-lived reference process; after a hang or a crash it is replaced on the next call."""

    def __init__(self, timeout: float = 30.0) -> None:
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": os.environ.get("HOME", "/"),
               "LANG": "C.UTF-8", "PYTHONIOENCODING": "utf-8"}
        super().__init__([str(REFERENCE_PYTHON), __file__], "reference worker", timeout,
                         cwd=tempfile.gettempdir(), env=env)

    def run(self, files: Mapping[str, str], entry: str, mappings: Mapping[str, str] | None = None,
            folder: str | os.PathLike[str] | None = None) -> dict[str, Any]:
        """The reference's answer for `entry` among `files` (see the module docstring)."""
        answer = self.ask({"files": dict(files), "entry": entry, "mappings": dict(mappings or {}),
                           "folder": os.fspath(folder) if folder is not None else None})
        if "failed" in answer:
            return {"ok": False, "error": answer["message"], answer["failed"]: True}
        return answer


if __name__ == "__main__":
    _serve()
