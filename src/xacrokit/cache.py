"""The compile cache: a stored output is returned only after every input it came from is re-checked.

An entry is keyed on the request (the tool version, the command line as given, mappings and
options included, and the working directory) and records what the expansion depended on: the content hash of
every file it read (the input, includes, YAML), the result of every include glob, the environment
variables it read and the folders its packages resolved to. A lookup re-hashes every recorded file
and re-checks the rest, so a stale entry costs a re-expansion, never a wrong output. Entries are
files written atomically (a temporary file renamed into place); one that cannot be read or
does not have the expected shape is treated as absent and rewritten.

Entries are in marshal format, as Python's own `__pycache__` files are: it loads with nothing
imported. Like `__pycache__`, the cache folder must be writable only by people you trust.

This module is on the start-up path of a cache hit: it imports nothing of the expander.
"""

from __future__ import annotations

import marshal
import os

try:   # the C module behind hashlib.blake2b, without hashlib's OpenSSL start-up cost
    from _blake2 import blake2b
except ImportError:   # pragma: no cover - other Python implementations
    from hashlib import blake2b

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Callable, Mapping

FORMAT = 1
ENV_VARIABLE = "XACROKIT_CACHE"


def digest(data: bytes) -> str:
    """The content hash recorded for a file."""
    return blake2b(data, digest_size=20).hexdigest()


def request_key(version: str, argv: list[str]) -> str:
    """The name of the entry for one request: the command line, the working directory, the version."""
    # not marshal: its bytes depend on how the strings are shared in memory, not only on them
    material = "\0".join([str(FORMAT), version, os.getcwd(), *argv])
    return blake2b(material.encode("utf-8", "surrogateescape"), digest_size=16).hexdigest()


class Record:
    """What one expansion read, collected while it runs (Context.record_read and friends)."""

    def __init__(self) -> None:
        self.files: dict[str, str] = {}          # opened path -> digest of the bytes read
        self.globs: dict[str, list[str]] = {}    # include pattern -> the sorted matches
        self.packages: dict[str, str] = {}       # package name -> the folder it resolved to

    def read(self, path: str, data: bytes) -> None:
        self.files.setdefault(path, digest(data))

    def state(self) -> tuple[dict, dict, dict]:
        """What has been recorded so far, to go back to (see rewind)."""
        return dict(self.files), dict(self.globs), dict(self.packages)

    def rewind(self, state: tuple[dict, dict, dict]) -> None:
        """Forget what was recorded since `state` (an expansion is about to be done again)."""
        self.files, self.globs, self.packages = (dict(part) for part in state)


class Cache:
    """A folder of entries."""

    def __init__(self, folder: str) -> None:
        self.folder = folder

    def path(self, key: str) -> str:
        return os.path.join(self.folder, key[:2], key + ".entry")

    def lookup(self, key: str, environ: Mapping[str, str],
               resolve: Callable[[str], str]) -> dict[str, Any] | None:
        """The entry for `key` if every input it recorded is unchanged, else None."""
        try:
            with open(self.path(key), "rb") as handle:
                entry = marshal.loads(handle.read())
        except (OSError, ValueError, EOFError, TypeError):
            return None
        if not _well_formed(entry) or not _still_valid(entry, environ, resolve):
            return None
        return entry

    def store(self, key: str, record: Record, env_read: Mapping[str, str | None], output: str,
              messages: str) -> bool:
        """Write an entry atomically; False if the folder cannot be written (the run goes on)."""
        entry = {"format": FORMAT, "files": record.files, "globs": record.globs,
                 "env": dict(env_read), "packages": record.packages, "output": output,
                 "messages": messages}
        target = self.path(key)
        temporary = f"{target}.{os.getpid()}.tmp"
        try:
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(temporary, "wb") as handle:
                handle.write(marshal.dumps(entry))
            os.replace(temporary, target)
        except OSError:
            try:
                os.unlink(temporary)
            except OSError:
                pass
            return False
        return True


def _well_formed(entry: Any) -> bool:
    return (isinstance(entry, dict) and entry.get("format") == FORMAT
            and isinstance(entry.get("files"), dict) and isinstance(entry.get("globs"), dict)
            and isinstance(entry.get("env"), dict) and isinstance(entry.get("packages"), dict)
            and isinstance(entry.get("output"), str) and isinstance(entry.get("messages"), str)
            and bool(entry["files"]))


def _still_valid(entry: dict[str, Any], environ: Mapping[str, str],
                 resolve: Callable[[str], str]) -> bool:
    try:
        return _inputs_unchanged(entry, environ, resolve)
    except (TypeError, ValueError, AttributeError):   # an entry of the wrong shape inside
        return False


def _inputs_unchanged(entry: dict[str, Any], environ: Mapping[str, str],
                      resolve: Callable[[str], str]) -> bool:
    for name, value in entry["env"].items():
        if environ.get(name) != value:
            return False
    for path, recorded in entry["files"].items():
        if type(path) is not str or type(recorded) is not str:
            return False
        try:
            with open(path, "rb") as handle:
                if digest(handle.read()) != recorded:
                    return False
        except OSError:
            return False
    if entry["globs"]:
        import glob
        for pattern, names in entry["globs"].items():
            if sorted(glob.glob(pattern)) != names:
                return False
    for name, folder in entry["packages"].items():
        try:
            if resolve(name) != folder:
                return False
        except Exception:   # the package no longer resolves: expand again, which reports it
            return False
    return True
