"""Timing machinery: persistent in-process drivers run alternately, whole-process CLI runs, statistics."""

from __future__ import annotations

import json
import math
import queue
import resource
import statistics
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

DRIVER = Path(__file__).resolve().with_name("driver.py")


@dataclass
class Plan:
    """How hard to measure: repetitions, time budget per side and case, slow-run and timeout limits, clock."""
    reps: int
    budget_s: float
    slow_s: float
    timeout_s: float
    clock: str = "wall"
    burst: int = 0   # then this many runs back to back per side (0: none)


@dataclass
class SideSpec:
    """One side of a case: a label, the interpreter and the driver implementation (ref/ours/floor)."""
    label: str
    python: Path
    impl: str
    skip: str | None = None


@dataclass
class Side:
    """What one side measured on one case."""
    label: str
    samples: list[float] = field(default_factory=list)
    cold: float | None = None
    burst: list[float] = field(default_factory=list)   # runs back to back, the first one left out
    rss_kb: int | None = None
    error: str | None = None
    timeout: float | None = None
    skipped: str | None = None
    out: Path | None = None

    @property
    def ok(self) -> bool:
        return bool(self.samples) and self.error is None and self.timeout is None

    @property
    def median(self) -> float | None:
        return statistics.median(self.samples) if self.ok else None

    def lower_bound(self) -> float | None:
        """The time this side took at least: the median, or the timeout it exceeded."""
        return self.median if self.ok else self.timeout


@dataclass
class Case:
    """One input to expand: working directory, file, mappings and environment."""
    name: str
    cwd: Path
    file: str
    mappings: dict[str, str]
    env: dict[str, str]


class Driver:
    """A driver process (bench/driver.py) that expands the case's file each time it is asked."""

    def __init__(self, spec: SideSpec, case: Case, out: Path | None, log: Path) -> None:
        argv = [str(spec.python), str(DRIVER), "--impl", spec.impl, "--file", case.file]
        argv += [a for k, v in case.mappings.items() for a in ("--map", f"{k}={v}")]
        argv += ["--out", str(out)] if out else []
        log.parent.mkdir(parents=True, exist_ok=True)
        self._log = open(log, "a", encoding="utf-8")
        self._log.write(f"== {case.name} {spec.label}\n")
        self._log.flush()
        self.proc = subprocess.Popen(argv, cwd=case.cwd, env=case.env, stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=self._log, text=True, bufsize=1)
        self._lines: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self._lines.put(line)
        self._lines.put(None)

    def read(self, timeout: float) -> dict[str, Any] | None:
        """The driver's next JSON message, or None on timeout or exit."""
        try:
            line = self._lines.get(timeout=timeout)
        except queue.Empty:
            return None
        return json.loads(line) if line else None

    def run(self, timeout: float) -> dict[str, Any] | None:
        """Ask for one run; None means it timed out or the driver died."""
        assert self.proc.stdin is not None
        try:
            self.proc.stdin.write("run\n")
            self.proc.stdin.flush()
        except BrokenPipeError:
            return None
        return self.read(timeout)

    def burst(self, count: int, timeout: float) -> dict[str, Any] | None:
        """Ask for `count` runs back to back; None means it timed out or the driver died."""
        assert self.proc.stdin is not None
        try:
            self.proc.stdin.write(f"burst {count}\n")
            self.proc.stdin.flush()
        except BrokenPipeError:
            return None
        return self.read(timeout * count)

    def close(self) -> None:
        """Stop the driver (politely, then by its pid)."""
        try:
            if self.proc.poll() is None and self.proc.stdin is not None:
                self.proc.stdin.write("quit\n")
                self.proc.stdin.close()
            self.proc.wait(timeout=10)
        except (BrokenPipeError, OSError, subprocess.TimeoutExpired):
            self.proc.kill()
            self.proc.wait()
        self._log.close()


def start(spec: SideSpec, case: Case, out: Path | None, log: Path, side: Side) -> Driver | None:
    """Start a driver and wait until it has imported its library; record a failure on `side`."""
    driver = Driver(spec, case, out, log)
    ready = driver.read(timeout=120)
    if ready and ready.get("ready"):
        return driver
    side.error = (ready or {}).get("error", "driver did not start (see the log)")
    driver.close()
    return None


def record(side: Side, result: dict[str, Any] | None, plan: Plan, first: bool) -> bool:
    """Record one run on `side`; True while the side should keep running."""
    if result is None:
        side.timeout = plan.timeout_s
        return False
    seconds = result[plan.clock]
    if first:
        side.cold, side.rss_kb = seconds, result["rss_kb"]
    if not result["ok"]:
        side.error = result["error"]
        return False
    if not first or seconds >= plan.slow_s:
        side.samples.append(seconds)
    return wants_more(side, plan)


def wants_more(side: Side, plan: Plan) -> bool:
    """Another repetition fits: fewer than `reps` samples and the budget is not spent."""
    if len(side.samples) >= plan.reps:
        return False
    spent = sum(side.samples) or (side.cold or 0.0)
    last = side.samples[-1] if side.samples else (side.cold or 0.0)
    return not side.samples or spent + last <= plan.budget_s


def record_burst(side: Side, result: dict[str, Any] | None, plan: Plan) -> None:
    """Keep a burst's times but its first (that one follows the idle time the others do not)."""
    if result is not None and result["ok"]:
        side.burst = result[plan.clock][1:]


def measure(case: Case, specs: Sequence[SideSpec], plan: Plan, work: Path) -> dict[str, Side]:
    """Warm up every side once, then run them alternately (order flipped each round); then, if
    the plan says so, a burst of runs back to back per side."""
    sides = {s.label: Side(s.label, skipped=s.skip) for s in specs}
    drivers: dict[str, Driver] = {}
    try:
        for spec in specs:
            if spec.skip:
                continue
            out = work / "out" / f"{safe(case.name)}.{spec.label}.xml" if spec.impl != "floor" else None
            sides[spec.label].out = out
            if out:
                out.parent.mkdir(parents=True, exist_ok=True)
                out.unlink(missing_ok=True)
            driver = start(spec, case, out, work / "logs" / f"{safe(case.name)}.log", sides[spec.label])
            if driver:
                drivers[spec.label] = driver
        active = [label for label in drivers if record(sides[label], drivers[label].run(plan.timeout_s),
                                                       plan, first=True)]
        for lap in range(plan.reps):
            order = active if lap % 2 == 0 else active[::-1]
            active = [label for label in order if record(sides[label], drivers[label].run(plan.timeout_s),
                                                         plan, first=False)]
            if not active:
                break
        if plan.burst > 1:
            for label, driver in drivers.items():
                if sides[label].ok:
                    record_burst(sides[label], driver.burst(plan.burst, plan.timeout_s), plan)
    finally:
        for driver in drivers.values():
            driver.close()
    return sides


GNU_TIME = Path("/usr/bin/time")


@dataclass
class CliRun:
    """One whole-process run of a command."""
    wall: float
    cpu: float
    returncode: int
    stdout: bytes
    stderr: bytes


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_cli(argv: Sequence[str], cwd: Path, env: dict[str, str], timeout: float) -> CliRun:
    """Run a command with stdout to a pipe: its wall time and its CPU time (user + system)."""
    with tempfile.TemporaryFile() as err:
        start, cpu = time.perf_counter(), children_cpu()
        try:
            done = subprocess.run(list(argv), cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                  stdout=subprocess.PIPE, stderr=err, timeout=timeout)
        except subprocess.TimeoutExpired as exc:
            spent = time.perf_counter() - start
            return CliRun(spent, children_cpu() - cpu, -9, exc.stdout or b"", b"timeout")
        wall, cpu = time.perf_counter() - start, children_cpu() - cpu
        err.seek(0)
        return CliRun(wall, cpu, done.returncode, done.stdout, err.read())


def peak_rss_cli(argv: Sequence[str], cwd: Path, env: dict[str, str], timeout: float) -> int | None:
    """A command's peak RSS in KiB, measured by GNU time (None without /usr/bin/time).

    Not wait4's ru_maxrss: Linux carries the spawning process's size over fork and exec, so a child
    of the (bigger) bench process would report at least the bench's size.
    """
    if not GNU_TIME.exists():
        return None
    with tempfile.NamedTemporaryFile("r", suffix=".rss") as report:
        try:
            subprocess.run([str(GNU_TIME), "-f", "%M", "-o", report.name, *argv], cwd=cwd, env=env,
                           stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None
        text = report.read().strip().splitlines()
    return int(text[-1]) if text and text[-1].isdigit() else None


def alternate_cli(commands: dict[str, list[str]], cwd: Path, env: dict[str, str], reps: int,
                  timeout: float, clock: str = "wall") -> tuple[dict[str, list[float]], dict[str, CliRun]]:
    """One untimed warm-up run per command, then `reps` timed runs of each, alternating the order."""
    first = {label: run_cli(argv, cwd, env, timeout) for label, argv in commands.items()}
    times: dict[str, list[float]] = {label: [] for label in commands}
    labels = list(commands)
    for lap in range(reps):
        for label in labels if lap % 2 == 0 else labels[::-1]:
            times[label].append(getattr(run_cli(commands[label], cwd, env, timeout), clock))
    return times, first


def growth_per_doubling(n1: int, t1: float, n2: int, t2: float) -> float:
    """time(2N)/time(N), interpolated for any size ratio: (t2/t1) ** (log 2 / log(n2/n1))."""
    return (t2 / t1) ** (math.log(2) / math.log(n2 / n1))


def fitted_growth(points: Sequence[tuple[int, float]]) -> float | None:
    """Growth per doubling over all sizes: 2 ** slope of the least-squares line through
    (log N, log time). One noisy size moves it a little, where it decides a single step."""
    if len(points) < 2:
        return None
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = (sum((x - mx) * (y - my) for x, y in zip(xs, ys))
             / sum((x - mx) ** 2 for x in xs))
    return 2 ** slope


def geomean(values: Sequence[float]) -> float:
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float("nan")


def same_output(a: Path | None, b: Path | None) -> bool | None:
    """Whether two sides wrote the same text (None when one of them has no output)."""
    if not a or not b or not a.exists() or not b.exists():
        return None
    return a.read_bytes() == b.read_bytes()


def safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
