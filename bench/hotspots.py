"""cProfile of xacrokit (in-process, ours only) on a corpus robot or a generated scaling input."""

from __future__ import annotations

import _thread
import argparse
import cProfile
import io
import os
import pstats
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable

from corpus import load_robots
from generate import FAMILIES, TOP, generate

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / ".cache" / "bench"


def target(spec: str, corpus: Path) -> tuple[Path, str, dict[str, str], dict[str, str]]:
    """(cwd, file, mappings, extra env) for 'ROBOT' or 'FAMILY:N'."""
    if ":" in spec:
        name, size = spec.split(":", 1)
        family = next((f for f in FAMILIES if f.name == name), None)
        if family is None:
            sys.exit(f"unknown family {name}; choose from {', '.join(f.name for f in FAMILIES)}")
        return generate(family, int(size), WORK / "gen"), TOP, {}, {}
    robot = next((r for r in load_robots(corpus) if r.id == spec), None)
    if robot is None:
        sys.exit(f"unknown robot {spec}")
    env = robot.env(WORK)
    return robot.src, robot.top, robot.args, {"AMENT_PREFIX_PATH": env["AMENT_PREFIX_PATH"]}


def profile(cwd: Path, file: str, mappings: dict[str, str], reps: int) -> tuple[pstats.Stats, float]:
    """Warm up once, then profile `reps` runs of api.process_file; also the unprofiled time of one run."""
    from xacrokit import api
    os.chdir(cwd)
    api.process_file(file, dict(mappings))
    start = time.perf_counter()
    api.process_file(file, dict(mappings))
    plain = time.perf_counter() - start
    profiler, threads = cProfile.Profile(), profile_threads()
    profiler.enable()
    try:
        for _ in range(reps):
            api.process_file(file, dict(mappings))
    finally:
        profiler.disable()
        restore_threads()
    stats = pstats.Stats(profiler)
    for thread_profile in threads:
        stats.add(thread_profile)
    return stats, plain


ORIGINAL_RUN = threading.Thread.run
ORIGINAL_START = _thread.start_new_thread


def profile_threads() -> list[cProfile.Profile]:
    """Profile every thread started from now on (xacrokit expands deep trees in a big-stack thread)."""
    profiles: list[cProfile.Profile] = []

    def profiled(function: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            profiler = cProfile.Profile()
            profiles.append(profiler)
            profiler.enable()
            try:
                return function(*args, **kwargs)
            finally:
                profiler.disable()
        return wrapper

    def start(function: Callable[..., Any], args: tuple[Any, ...], kwargs: Any = None) -> int:
        return ORIGINAL_START(profiled(function), args, kwargs or {})

    threading.Thread.run = profiled(ORIGINAL_RUN)  # type: ignore[method-assign]
    _thread.start_new_thread = start  # type: ignore[assignment]
    return profiles


def restore_threads() -> None:
    threading.Thread.run = ORIGINAL_RUN  # type: ignore[method-assign]
    _thread.start_new_thread = ORIGINAL_START


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("target", nargs="+", help="a robot id (e.g. pr2) or FAMILY:N (e.g. siblings:8000)")
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--top", type=int, default=25)
    parser.add_argument("--sort", default="tottime", help="pstats sort key (tottime, cumulative, ...)")
    parser.add_argument("--corpus", type=Path, default=ROOT.parent / "shared" / "corpus")
    args = parser.parse_args(argv)
    for spec in args.target:
        cwd, file, mappings, env = target(spec, args.corpus)
        os.environ.update(env)
        stats, plain = profile(cwd, file, mappings, args.reps)
        out = io.StringIO()
        stats.stream = out
        stats.sort_stats(args.sort).print_stats(args.top)
        print(f"== {spec}: one unprofiled run {plain * 1000:.1f} ms; profile of {args.reps} runs:")
        print("\n".join(out.getvalue().splitlines()[4:]))


if __name__ == "__main__":
    main(sys.argv[1:])
