"""Run the reference xacro 2.1.1 (isolated venv, by subprocess, cached) and xacrokit (in-process)."""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Mapping, Sequence

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
CORPUS = SHARED / "corpus"
REFERENCE_XACRO = ROOT / ".venv-ref" / "bin" / "xacro"
OUR_XACRO = Path(sys.executable).parent / "xacro"
CACHE = ROOT / ".cache"
CACHE_VERSION = "2"


@dataclass
class Run:
    returncode: int
    stdout: str
    stderr: str


def reference_available() -> bool:
    return REFERENCE_XACRO.exists()


def clean_env(extra: Mapping[str, str] | None = None) -> dict[str, str]:
    """PATH, HOME and LANG only (so every $(optenv VAR default) takes its default), plus `extra`."""
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": os.environ.get("HOME", "/"),
           "LANG": "C.UTF-8"}
    env.update(extra or {})
    return env


def tree_digest(folder: Path) -> str:
    """A digest of every file name and content under `folder` (symlinks followed)."""
    digest = hashlib.sha256()
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        digest.update(str(path.relative_to(folder)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def run_reference(argv: Sequence[str], cwd: Path, env: Mapping[str, str], content_key: str) -> Run:
    """The reference's result, cached under .cache/reference by inputs and arguments."""
    key = hashlib.sha256(json.dumps([CACHE_VERSION, list(argv), str(cwd), dict(env), content_key],
                                    sort_keys=True).encode()).hexdigest()
    cached = CACHE / "reference" / f"{key}.json"
    if cached.exists():
        data = json.loads(cached.read_text())
        return Run(data["returncode"], data["stdout"], data["stderr"])
    proc = subprocess.run([str(REFERENCE_XACRO), *argv], cwd=cwd, env=dict(env),
                          capture_output=True, timeout=120)
    # decode without newline translation: '\r' in the output must stay '\r'
    run = Run(proc.returncode, proc.stdout.decode("utf-8", "replace"),
              proc.stderr.decode("utf-8", "replace"))
    cached.parent.mkdir(parents=True, exist_ok=True)
    temporary = cached.with_suffix(".tmp")
    temporary.write_text(json.dumps(vars(run)))
    temporary.replace(cached)
    return run


@contextlib.contextmanager
def environment(cwd: Path, env: Mapping[str, str]) -> Iterator[None]:
    """Run in-process as if in a fresh process: working directory and environment replaced."""
    old_cwd = os.getcwd()
    old_env = dict(os.environ)
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(env)
    try:
        yield
    finally:
        os.chdir(old_cwd)
        os.environ.clear()
        os.environ.update(old_env)


def run_ours(argv: Sequence[str], cwd: Path, env: Mapping[str, str]) -> Run:
    """xacrokit's `xacro` command, in-process."""
    from xacrokit.cli import xacro_main
    out, err = io.StringIO(), io.StringIO()
    with environment(cwd, env):
        code = xacro_main(list(argv), stdout=out, stderr=err)
    return Run(code, out.getvalue(), err.getvalue())


def run_ours_process(argv: Sequence[str], cwd: Path, env: Mapping[str, str]) -> Run:
    """xacrokit's installed `xacro` command as a process (for cases that write to /dev/stdout)."""
    proc = subprocess.run([str(OUR_XACRO), *argv], cwd=cwd, env=dict(env), capture_output=True, timeout=120)
    return Run(proc.returncode, proc.stdout.decode("utf-8", "replace"), proc.stderr.decode("utf-8", "replace"))


def ament_prefix(packages: Mapping[str, Path], name: str) -> Path:
    """A stable ament index folder with `share/<pkg>` links (stable, so cached outputs stay valid)."""
    prefix = CACHE / "ament" / name
    index = prefix / "share" / "ament_index" / "resource_index" / "packages"
    index.mkdir(parents=True, exist_ok=True)
    for package, folder in packages.items():
        (index / package).touch()
        link = prefix / "share" / package
        target = folder.resolve()
        if link.is_symlink() and Path(os.readlink(link)) != target:
            link.unlink()
        if not link.exists():
            link.symlink_to(target)
    return prefix
