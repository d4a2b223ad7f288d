"""The state `xacrokit view` serves: the last good model, the last error, the findings, and a file watcher."""

from __future__ import annotations

import hashlib
import os
import re
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

from .errors import Diagnostic, InternalError, XacroError, excerpt
from .packages import PackageResolver, enclosing_package, package_name

PACKAGE_URL = re.compile(r"package://([^/\s\"'<>]+)/")
MESH_FILE = re.compile(r"<mesh\b[^>]*?\bfilename=\"([^\"]*)\"")
# more meshes than this are not watched (each watched file is stat'ed at every poll)
MAX_WATCHED_MESHES = 1000
Fingerprint = tuple[int, int, int] | None   # (mtime_ns, size, inode); None when missing
Log = Callable[[str], None]


@dataclass(frozen=True)
class Source:
    """What to expand: the input file, its `name:=value` mappings, `--package` maps and `--root-dir`."""

    input: str
    mappings: Mapping[str, str] = field(default_factory=dict)
    packages: Mapping[str, str] = field(default_factory=dict)
    root_dir: str | None = None
    cwd: str = field(default_factory=os.getcwd)
    settings: Mapping[str, Any] = field(default_factory=dict)   # trusted=False, allow_dirs, limits

    @property
    def base(self) -> str:
        """The folder relative paths are opened from: --root-dir, taken from the start folder."""
        return os.path.abspath(os.path.join(self.cwd, self.root_dir or os.curdir))

    def absolute(self, path: str) -> str:
        """A path as the expansion opened it, made absolute."""
        return os.path.abspath(os.path.join(self.base, path))


@dataclass
class Model:
    """One good expansion: its URDF text and what the page and the file server need to know about it."""

    version: int
    urdf: str
    name: str
    deps: list[str]
    meshes: list[str]          # the local files of its meshes, watched too (mesh_files)
    folders: dict[str, str]    # package name -> folder meshes may be served from
    unresolved: dict[str, str]  # package name -> why it could not be resolved
    warnings: list[str]
    checks: dict[str, Any]

    def summary(self, with_urdf: bool) -> dict[str, Any]:
        data: dict[str, Any] = {"version": self.version, "name": self.name, "deps": self.deps,
                                "packages": sorted(self.folders), "unresolved": self.unresolved,
                                "warnings": self.warnings, "checks": self.checks}
        if with_urdf:
            data["urdf"] = self.urdf
        return data


def fingerprint(path: str) -> Fingerprint:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_mtime_ns, st.st_size, st.st_ino)


def digest(path: str) -> str | None:
    try:
        with open(path, "rb") as handle:
            return hashlib.sha256(handle.read()).hexdigest()
    except OSError:
        return None


def error_report(err: XacroError) -> dict[str, Any]:
    """The diagnostic as the page shows it: the gcc-style headline, the excerpt, the stack and a hint."""
    diagnostic = err.diagnostic()
    return {"headline": diagnostic.headline(), "message": err.message, "file": err.file,
            "line": err.line, "column": err.column, "excerpt": excerpt(err.pos),
            "stack": err.stack, "hint": err.hint, "text": err.render(),
            "internal": isinstance(err, InternalError)}


def run_checks(result: Any) -> dict[str, Any]:
    """The findings of `xacrokit check` for a result, or why there are none to show."""
    try:
        from .check import check_result
    except ImportError:
        return {"available": False, "reason": "checks unavailable (xacrokit.check is not installed)"}
    try:
        findings = check_result(result, resolver=result.context.resolver)
        return {"available": True, "findings": [plain(f.to_dict()) for f in findings]}
    except Exception as exc:   # a failing checker must not take the preview down
        return {"available": False, "reason": f"checks failed: {type(exc).__name__}: {exc}"}


def plain(value: Any) -> Any:
    """A JSON-ready copy of a finding's dictionary (unknown objects become their text)."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    return str(value)


def mesh_folders(urdf: str, resolver: PackageResolver, input_file: str) -> tuple[dict[str, str], dict[str, str]]:
    """The folders files may be served from: each package a `package://` URL names, each package
    the expansion resolved with $(find), each `--package` folder, and the package holding the
    input file; plus the `package://` names that could not be resolved, with the reason."""
    known = {**resolver.explicit, **resolver.resolved}
    folders = {name: os.path.abspath(folder) for name, folder in known.items()}
    unresolved: dict[str, str] = {}
    for name in sorted(set(PACKAGE_URL.findall(urdf))):
        try:
            folders[name] = os.path.abspath(resolver.find(name))
        except (LookupError, ValueError) as exc:
            unresolved[name] = str(exc)
    own = enclosing_package(os.path.dirname(input_file))
    if own is not None:
        folders.setdefault(package_name(own) or os.path.basename(own), own)
    return folders, unresolved


def mesh_files(urdf: str, folders: Mapping[str, str], input_file: str) -> list[str]:
    """The local files of the model's meshes, as the page asks for them: `package://NAME/REL`
    in NAME's folder, `file://PATH` as it is, a relative path from the input file's folder
    (other schemes are not local). Watched, so replacing a mesh reloads the model; at most
    MAX_WATCHED_MESHES of them."""
    import html   # only for a preview
    found: list[str] = []
    for url in dict.fromkeys(html.unescape(u) for u in MESH_FILE.findall(urdf)):
        path = None
        if url.startswith("package://"):
            name, _, rest = url[len("package://"):].partition("/")
            if name in folders and rest:
                path = os.path.join(folders[name], rest)
        elif url.startswith("file://"):
            path = url[len("file://"):]
        elif url and "://" not in url:
            path = os.path.join(os.path.dirname(input_file), url)
        if path is not None:
            found.append(os.path.normpath(path))
            if len(found) == MAX_WATCHED_MESHES:
                break
    return found


def robot_name(urdf: str) -> str:
    found = re.search(r"<robot\b[^>]*\bname=\"([^\"]*)\"", urdf)
    return found.group(1) if found else ""


class Preview:
    """Expands the source on demand and on change, and hands out the newest state to waiting pages."""

    def __init__(self, source: Source, log: Log | None = None) -> None:
        self.source = source
        self.input_file = source.absolute(source.input)
        self._log = log or (lambda line: None)
        self._changed = threading.Condition()
        self._version = 0
        self._model: Model | None = None
        self._error: dict[str, Any] | None = None
        self._files: dict[str, tuple[Fingerprint, str | None]] = {}
        self._meshes: set[str] = set()   # watched files whose content is not hashed (see _watch)
        self._closed = False

    # -- expansion -----------------------------------------------------------------------------

    def refresh(self) -> bool:
        """Expand again; on success the new model replaces the old one, on failure the old stays."""
        started = time.time_ns()
        warnings: list[Diagnostic] = []
        from .api import expand_file
        try:
            result = expand_file(self.source.input, dict(self.source.mappings),
                                 packages=dict(self.source.packages), root_dir=self.source.base,
                                 on_warning=warnings.append, **dict(self.source.settings))
            urdf = result.text
        except XacroError as err:
            self._failed(error_report(err), [err.file] if err.file else [], started)
            return False
        except Exception as exc:   # never let the watcher thread die; show it like any error
            report = {"headline": f"error: {type(exc).__name__}: {exc}", "message": str(exc),
                      "file": None, "line": None, "column": None, "excerpt": [], "stack": [],
                      "hint": "this is a bug in xacrokit view", "text": repr(exc), "internal": True}
            self._failed(report, [], started)
            return False
        self._succeeded(result, urdf, [w.render() for w in warnings], started)
        return True

    def _succeeded(self, result: Any, urdf: str, warnings: list[str], started: int) -> None:
        folders, unresolved = mesh_folders(urdf, result.context.resolver, self.input_file)
        deps = [self.source.absolute(d) for d in result.deps]
        meshes = mesh_files(urdf, folders, self.input_file)
        checks = run_checks(result)
        with self._changed:
            self._version += 1
            self._model = Model(self._version, urdf, robot_name(urdf), deps, meshes, folders,
                                unresolved, warnings, checks)
            self._error = None
            self._watch([self.input_file, *deps], started, meshes)
            self._changed.notify_all()
        found = checks.get("findings")
        self._log(f"loaded {self.source.input}: {len(deps) + 1} file(s) watched"
                  + (f", {len(found)} finding(s)" if found else "")
                  + (f", {len(warnings)} warning(s)" if warnings else ""))

    def _failed(self, report: dict[str, Any], files: list[str], started: int) -> None:
        extra = [self.source.absolute(f) for f in files if not f.startswith("<")]
        with self._changed:
            self._version += 1
            self._error = report
            model = self._model
            self._watch([self.input_file, *(model.deps if model else []), *extra], started,
                        model.meshes if model else [])
            self._changed.notify_all()
        self._log(report["text"])

    # -- state for the page --------------------------------------------------------------------

    def state(self, model_seen: int | None = None) -> dict[str, Any]:
        """What the page shows; the URDF text is left out when the page already has that model."""
        with self._changed:
            model = self._model
            return {"version": self._version, "input": self.source.input,
                    "model": model.summary(model.version != model_seen) if model else None,
                    "error": self._error, "watching": sorted(self._files)}

    def wait(self, after: int, timeout: float, model_seen: int | None = None) -> dict[str, Any]:
        """The state once its version is past `after` (or when `timeout` seconds have passed)."""
        with self._changed:
            self._changed.wait_for(lambda: self._version > after or self._closed, timeout)
        return self.state(model_seen)

    def model(self) -> Model | None:
        with self._changed:
            return self._model

    def folder(self, package: str) -> str | None:
        """The folder of a package the current model may load files from (None for any other)."""
        model = self.model()
        return model.folders.get(package) if model else None

    def folders(self) -> list[str]:
        model = self.model()
        return list(model.folders.values()) if model else []

    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        with self._changed:
            self._closed = True
            self._changed.notify_all()

    # -- watching ------------------------------------------------------------------------------

    def _watch(self, paths: list[str], started: int, meshes: list[str]) -> None:
        """Watch exactly these files from now on (called with the lock held): the sources by
        their content (a file saved unchanged reloads nothing), the `meshes` by their
        fingerprint alone (hashing every mesh at every reload would cost more than it saves)."""
        files: dict[str, tuple[Fingerprint, str | None]] = {}
        now = time.time_ns()
        sources = dict.fromkeys(paths)
        for path in (*sources, *(m for m in dict.fromkeys(meshes) if m not in sources)):
            known = self._files.get(path)
            current = fingerprint(path)
            if known is not None and known[0] == current:
                files[path] = known
            elif current is not None and started <= current[0] <= now:
                files[path] = (None, None)   # written while we expanded: look again next poll
            else:
                files[path] = (current, digest(path) if path in sources else None)
        self._files = files
        self._meshes = set(files).difference(sources)

    def poll(self) -> bool:
        """Re-expand if a watched file's content changed since the last look; True if it did."""
        with self._changed:
            files = dict(self._files)
            meshes = self._meshes
        changed = False
        for path, (seen, content) in files.items():
            current = fingerprint(path)
            if current == seen:
                continue
            if path in meshes:   # replaced, touched or removed: its fingerprint is all we keep
                with self._changed:
                    if path in self._files:
                        self._files[path] = (current, None)
                changed = True
                continue
            now = digest(path)
            with self._changed:
                if path in self._files:
                    self._files[path] = (current, now)
            changed = changed or now != content
        if changed:
            self.refresh()
        return changed

    def watch(self, stop: threading.Event, interval: float) -> None:
        """Poll the watched files until `stop` is set."""
        while not stop.wait(interval):
            self.poll()
