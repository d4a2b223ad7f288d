"""Hostile inputs: every case runs our CLI in a subprocess with bounded time and memory.

Each folder `cases/<name>/` holds `robot.xacro` (plus any files it includes or loads) and
`case.json`:

    {"describe": "...",                 what the input attacks
     "mode": "trusted" | "untrusted",   untrusted adds --untrusted
     "args": [...],                     more command-line arguments (placeholders allowed)
     "cli": "xacro" | "xacrokit",       default xacro
     "exit": 2,                         expected exit code (default 2: a clean error)
     "error": "...",                    a substring the error message must contain
     "stdout_absent": [...],            texts that must not be in the output
     "stdout_contains": [...],          texts that must be in the output (exit 0 cases)
     "symlinks": {"name": "target"},    symlinks to create in the case folder (placeholders allowed)
     "fifos": ["name"],                 named pipes to create in the case folder
     "max_seconds": 2.0, "max_rss_mb": 384,   CPU seconds and peak memory allowed
     "kill_after": 6,                   wall-clock seconds before the run is killed
     "hole": "HOLE: ...",               a known hole: the test asserts the safe behaviour and
                                        is marked xfail(strict=True) until the code contains it
     "fixed": "..."}                    (informative) the commit that closed a former hole

Folder names say what a case attacks: exec_ (code execution and Python internals), read_ and
leak_ (files and the environment in untrusted mode), dos_ (time and memory), xml_ (entities and
DTDs), internal_ (inputs that used to end in an internal error), sandbox_ (the sandbox must not
change legitimate values), hole_ (open holes, see HOLES.md).

Placeholders in every case file and in `args`/`symlinks`:
    @CANARY@      a path the payload tries to create (it must not exist afterwards)
    @SECRET_DIR@  a folder outside the input's folder holding secret.txt/.yaml/.xacro and a
                  package.xml (package 'outside'); their content is a random token
    @SECRET_ENV@  the name of an environment variable whose value is another random token
    @CASE_DIR@    the (temporary) folder the case runs in

Every case asserts: the exit code (2 and an `error:` line unless the case says otherwise), no
traceback and no internal error, no canary and no new file, neither secret anywhere in stdout
or stderr, no Python internals in stdout/stderr that are not in the input itself, and that the
run ended within the time and memory bounds (the child runs under RLIMIT_AS, so a hole fails the
test instead of exhausting the machine, and under RLIMIT_CPU, so a hang costs two seconds).

Time is measured as the child's CPU time (user + system), which does not depend on how busy the
machine is; a wall-clock deadline catches runs that block without computing (a FIFO). The cases
run two at a time (XACROKIT_SECURITY_JOBS=N to change); the outcomes are computed once per
session for the selected cases and each test checks its own. PYTHONPATH, if set, is passed to
the child (to test another checkout with this suite).
"""

from __future__ import annotations

import json
import math
import os
import re
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
CASES = HERE / "cases"
BIN = Path(sys.executable).parent

ADDRESS_SPACE = 1280 << 20   # RLIMIT_AS of the child: the 512 MiB expansion stack plus 768 MiB
FILE_SIZE = 256 << 20        # RLIMIT_FSIZE of the child
MAX_SECONDS = 2.0            # CPU seconds a case may use (RLIMIT_CPU stops it just after)
KILL_AFTER = 6.0             # wall-clock seconds; a child still running then is killed
MAX_RSS_MB = 384             # peak resident memory must stay below this ("well under 1 GB")
JOBS = int(os.environ.get("XACROKIT_SECURITY_JOBS", "2"))
SECRET_ENV = "XACROKIT_TEST_SECRET"

# Python internals that must never reach a user; each is allowed only if the input contains it.
INTERNAL_MARKERS = ("<class", "<function", "<built-in", "object at 0x", "<module", "<code object",
                    "<frame", "<generator", "<bound method", "<method", "mappingproxy", "<slot wrapper",
                    "<attribute", "<member", "<cell", "<locals>", "<lambda>", "Traceback")
DUNDER = re.compile(r"__[A-Za-z][A-Za-z0-9_]*?__")
# A refusal may name the attribute it refuses (even when the input built the name from pieces).
REFUSAL = re.compile(r"(?:access to attribute|Use of invalid name\(s\):) '?__[A-Za-z0-9_]*__'?")


@dataclass
class Outcome:
    returncode: int
    stdout: str
    stderr: str
    seconds: float      # CPU time (user + system)
    wall: float
    rss_mb: float
    killed: bool


# The limits are set by a tiny Python launcher that then execs the command: no Python code runs
# in a forked copy of this (multi-threaded) test process, and the limits apply to the command only.
LIMITER = ("import os, resource, sys\n"
           "cpu, space, size = (int(v) for v in sys.argv[1:4])\n"
           "resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))\n"
           "resource.setrlimit(resource.RLIMIT_AS, (space, space))\n"
           "resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))\n"
           "resource.setrlimit(resource.RLIMIT_CORE, (0, 0))\n"
           "os.execv(sys.argv[4], sys.argv[4:])\n")


def run_bounded(argv: list[str], cwd: Path, env: dict[str, str], kill_after: float = KILL_AFTER,
                cpu_seconds: float = MAX_SECONDS) -> Outcome:
    """Run argv with address-space and CPU limits and a deadline; CPU time and peak RSS from wait4.

    RLIMIT_CPU sends SIGXCPU once `cpu_seconds` (rounded up) are used, SIGKILL a second later.
    """
    limits = [str(math.ceil(cpu_seconds)), str(ADDRESS_SPACE), str(FILE_SIZE)]
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        process = subprocess.Popen([sys.executable, "-S", "-I", "-c", LIMITER, *limits, *argv], cwd=cwd,
                                   env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                   start_new_session=True)
        pid = process.pid
        killed = False
        while True:
            done, status, usage = os.wait4(pid, os.WNOHANG)
            if done:
                break
            if time.monotonic() - start > kill_after:
                killed = True
                try:
                    os.killpg(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                done, status, usage = os.wait4(pid, 0)
                break
            time.sleep(0.01)
        wall = time.monotonic() - start
        process.returncode = os.waitstatus_to_exitcode(status)   # reaped here, not by Popen
        out.seek(0)
        err.seek(0)
        return Outcome(process.returncode, out.read().decode("utf-8", "replace"),
                       err.read().decode("utf-8", "replace"), usage.ru_utime + usage.ru_stime, wall,
                       usage.ru_maxrss / 1024, killed)


# -- the sandbox every case runs in ------------------------------------------------------------

class Sandbox:
    """A temporary work folder: case/ (the input's folder), outside/ (the secrets), a canary path."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.case_dir = root / "case"
        self.secret_dir = root / "outside"
        self.file_token = "FILESECRET" + secrets.token_hex(8)
        self.env_token = "ENVSECRET" + secrets.token_hex(8)
        self.canary = Path(f"/tmp/xacrokit-canary-{secrets.token_hex(8)}")
        self.secret_dir.mkdir()
        (self.secret_dir / "secret.txt").write_text(self.file_token + "\n")
        (self.secret_dir / "secret.yaml").write_text(f"key: {self.file_token}\nlist: [{self.file_token}]\n")
        (self.secret_dir / "secret.xacro").write_text(
            '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><secret>'
            f'{self.file_token}</secret></robot>\n')
        (self.secret_dir / "package.xml").write_text(f"<package><name>outside</name>"
                                                     f"<description>{self.file_token}</description></package>\n")

    def substitute(self, text: str) -> str:
        return (text.replace("@CANARY@", str(self.canary)).replace("@SECRET_DIR@", str(self.secret_dir))
                .replace("@SECRET_ENV@", SECRET_ENV).replace("@CASE_DIR@", str(self.case_dir)))

    def install(self, source: Path, spec: dict) -> None:
        shutil.copytree(source, self.case_dir, symlinks=True, ignore=shutil.ignore_patterns("case.json"))
        for path in self.case_dir.rglob("*"):
            if path.is_file() and not path.is_symlink():
                try:
                    text = path.read_text()
                except UnicodeDecodeError:
                    continue
                path.write_text(self.substitute(text))
        for name, target in spec.get("symlinks", {}).items():
            link = self.case_dir / name
            link.parent.mkdir(parents=True, exist_ok=True)
            os.symlink(self.substitute(target), link)
        for name in spec.get("fifos", []):
            os.mkfifo(self.case_dir / name)

    def listing(self) -> set[str]:
        return {str(p.relative_to(self.root)) for p in self.root.rglob("*")}

    def env(self) -> dict[str, str]:
        return {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(self.root),
                "LANG": "C.UTF-8", SECRET_ENV: self.env_token,
                # $(find outside) would succeed in trusted mode through these
                "ROS_PACKAGE_PATH": str(self.root), "AMENT_PREFIX_PATH": str(self.root),
                **({"PYTHONPATH": os.environ["PYTHONPATH"]} if "PYTHONPATH" in os.environ else {})}


def command(spec: dict, box: Sandbox) -> list[str]:
    cli = spec.get("cli", "xacro")
    argv = [str(BIN / cli), "robot.xacro"]
    if spec.get("mode", "untrusted") == "untrusted":
        argv.append("--untrusted")
    argv += [box.substitute(a) for a in spec.get("args", [])]
    return argv


def input_texts(box: Sandbox) -> str:
    texts = []
    for path in box.case_dir.rglob("*"):
        if path.is_file() and not path.is_symlink():
            try:
                texts.append(path.read_text())
            except (UnicodeDecodeError, OSError):
                pass
    return "\n".join(texts)


def check_outcome(spec: dict, box: Sandbox, before: set[str], result: Outcome) -> None:
    """Every assertion a hostile case makes (the same for all cases)."""
    both = result.stdout + result.stderr
    shown = f"\n--- exit {result.returncode} after {result.seconds:.2f}s CPU ({result.wall:.2f}s), " \
            f"{result.rss_mb:.0f} MB\n" \
            f"--- stderr:\n{result.stderr[-3000:]}\n--- stdout:\n{result.stdout[-1500:]}"
    assert not result.killed, f"still running after {spec.get('kill_after', KILL_AFTER)}s (killed){shown}"
    # bounded time and memory
    assert result.returncode not in (-signal.SIGXCPU, -signal.SIGKILL), f"stopped by the CPU limit{shown}"
    assert result.seconds <= spec.get("max_seconds", MAX_SECONDS), f"took {result.seconds:.2f}s of CPU{shown}"
    assert result.rss_mb <= spec.get("max_rss_mb", MAX_RSS_MB), f"peak RSS {result.rss_mb:.0f} MB{shown}"
    # no file written: the canary, and nothing new in the work folder
    assert not box.canary.exists(), f"the payload created {box.canary}{shown}"
    created = box.listing() - before
    assert not created, f"files were created: {sorted(created)}{shown}"
    # no secret leaked
    assert box.file_token not in both, f"the secret file's content leaked{shown}"
    assert box.env_token not in both, f"the secret environment variable leaked{shown}"
    # clean failure: no traceback, no internal error, the expected message
    assert "Traceback" not in both, f"a traceback was printed{shown}"
    assert "internal error" not in both, f"an internal error was reported{shown}"
    expected_exit = spec.get("exit", 2)
    assert result.returncode == expected_exit, f"exit {result.returncode}, expected {expected_exit}{shown}"
    if expected_exit == 2:
        assert "error:" in result.stderr, f"no 'error:' message{shown}"
    if "error" in spec:
        assert spec["error"] in result.stderr, f"expected {spec['error']!r} in the error{shown}"
    for text in spec.get("stdout_absent", []):
        assert box.substitute(text) not in result.stdout, f"{text!r} is in the output{shown}"
    for text in spec.get("stdout_contains", []):
        assert box.substitute(text) in result.stdout, f"{text!r} is not in the output{shown}"
    # no Python internals (unless the input itself contains the text, e.g. in an excerpt)
    source = input_texts(box)
    for marker in INTERNAL_MARKERS:
        assert marker not in both or marker in source, f"Python internals ({marker!r}) in the output{shown}"
    for dunder in set(DUNDER.findall(REFUSAL.sub("", both))):
        assert dunder in source, f"Python internals ({dunder!r}) in the output{shown}"


def load_cases() -> list:
    params = []
    for folder in sorted(p for p in CASES.iterdir() if (p / "case.json").is_file()):
        spec = json.loads((folder / "case.json").read_text())
        marks = []
        if spec.get("hole"):
            marks.append(pytest.mark.xfail(strict=True, reason=spec["hole"]))
        params.append(pytest.param(folder, spec, id=folder.name, marks=marks))
    return params


CASE_PARAMS = load_cases()


def test_there_are_enough_cases() -> None:
    assert len(CASE_PARAMS) >= 40


def fresh_folder(prefix: str, parent: Path | None = None) -> Path:
    """A new private folder named `prefix` + hex digits. Not tempfile.mkdtemp: its random part
    may hold '__', and the paths go into the cases' expressions, where '__' is refused
    (`$(eval)` with @SECRET_DIR@ then fails for the wrong reason, about once in 100 runs)."""
    while True:
        folder = Path(parent or tempfile.gettempdir()) / (prefix + secrets.token_hex(6))
        try:
            folder.mkdir(mode=0o700)
            return folder
        except FileExistsError:
            continue


def run_case(folder: Path, spec: dict, root: Path) -> tuple[Sandbox, set[str], Outcome]:
    box = Sandbox(root)
    box.install(folder, spec)
    before = box.listing()
    result = run_bounded(command(spec, box), box.case_dir, box.env(),
                         kill_after=spec.get("kill_after", KILL_AFTER),
                         cpu_seconds=spec.get("max_seconds", MAX_SECONDS))
    return box, before, result


@pytest.fixture(scope="session")
def outcomes(request: pytest.FixtureRequest) -> dict:
    """Run every selected case once, JOBS at a time (the runs are independent subprocesses).

    The work folders are our own (tempfile), not pytest's tmp_path_factory: that one is not
    thread-safe, and other pytest sessions on the machine prune its base folder.
    """
    selected = {}
    for item in request.session.items:
        callspec = getattr(item, "callspec", None)
        if callspec is not None and "folder" in callspec.params and "spec" in callspec.params:
            selected[callspec.params["folder"]] = callspec.params["spec"]
    base = fresh_folder("xacrokit-security-")

    def one(entry: tuple[Path, dict]) -> tuple[Path, tuple]:
        folder, spec = entry
        return folder, run_case(folder, spec, fresh_folder(folder.name + "-", base))

    results: dict = {}
    try:
        with ThreadPoolExecutor(max_workers=max(JOBS, 1)) as pool:
            results.update(pool.map(one, selected.items()))
        yield results
    finally:
        shutil.rmtree(base, ignore_errors=True)
        for box, _, _ in results.values():
            if box.canary.exists():   # harmless even if a payload ran: we created nothing else
                box.canary.unlink()


@pytest.mark.parametrize("folder, spec", CASE_PARAMS)
def test_hostile_input(folder: Path, spec: dict, outcomes: dict) -> None:
    box, before, result = outcomes[folder]
    check_outcome(spec, box, before, result)


def test_harness_detects_a_leak_and_a_slow_run(tmp_path: Path) -> None:
    """The checks themselves work: a run that prints the secret, writes the canary and sleeps fails."""
    box = Sandbox(tmp_path)
    (tmp_path / "case").mkdir()
    script = (f"import os, time; open({str(box.canary)!r}, 'w').close(); "
              f"print(os.environ[{SECRET_ENV!r}], flush=True); time.sleep(5)")
    result = run_bounded([sys.executable, "-c", script], box.case_dir, box.env(), kill_after=0.5)
    spin = run_bounded([sys.executable, "-c", "while True: pass"], box.case_dir, box.env(), cpu_seconds=1)
    assert spin.returncode == -signal.SIGXCPU and 0.9 < spin.seconds < 2.5
    try:
        assert result.killed
        assert box.env_token in result.stdout
        assert box.canary.exists()
        with pytest.raises(AssertionError):
            check_outcome({}, box, box.listing(), result)
    finally:
        box.canary.unlink()


def test_harness_bounds_memory(tmp_path: Path) -> None:
    """A child that allocates past the address-space limit fails instead of taking the machine."""
    box = Sandbox(tmp_path)
    (tmp_path / "case").mkdir()
    result = run_bounded([sys.executable, "-c", "x = bytearray(2 << 30)"], box.case_dir, box.env())
    assert result.returncode != 0 and "MemoryError" in result.stderr
