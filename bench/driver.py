"""In-process timing driver: run under one interpreter, it expands one file on request and reports JSON lines."""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import time
from typing import Any, Callable

Runner = Callable[[], str]


def rss_kb() -> int:
    """Peak resident set size of this process so far, in KiB.

    VmHWM belongs to this program's own address space; ru_maxrss would also count the bench
    process's size at the time it spawned us (Linux carries it over fork and exec).
    """
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def reference_runner(path: str, mappings: dict[str, str]) -> Runner:
    """ros/xacro 2.1.1: process_file + toprettyxml, exactly what its command writes; global state reset."""
    import xacro

    def run() -> str:
        del xacro.all_includes[:]
        xacro.substitution_args_context.clear()
        doc = xacro.process_file(path, mappings=dict(mappings))
        return doc.toprettyxml(indent="  ")

    return run


def ours_runner(path: str, mappings: dict[str, str]) -> Runner:
    """xacrokit: api.process_file returns the text the command prints."""
    from xacrokit import api

    def run() -> str:
        return api.process_file(path, dict(mappings))

    return run


def compat_runner(path: str, mappings: dict[str, str]) -> Runner:
    """xacrokit through the reference's API (its `xacro` module): what a launch file calls."""
    import xacro

    def run() -> str:
        return xacro.process_file(path, mappings=dict(mappings)).toprettyxml(indent="  ")

    return run


def floor_runner(path: str, mappings: dict[str, str]) -> Runner:
    """The floor: lxml parses every input file (top + deps) and serialises the expected output tree."""
    from lxml import etree
    from xacrokit import api

    result = api.expand_file(path, dict(mappings))
    files = [path, *result.deps]
    xml_files = [f for f in files if not f.endswith((".yaml", ".yml"))]
    other_files = [f for f in files if f not in xml_files]
    output = etree.fromstring(result.text.encode("utf-8"))

    def run() -> str:
        for name in xml_files:
            etree.parse(name)
        for name in other_files:
            with open(name, encoding="utf-8") as handle:
                handle.read()
        return etree.tostring(output, encoding="unicode")

    return run


RUNNERS: dict[str, Callable[[str, dict[str, str]], Runner]] = {
    "ref": reference_runner, "ours": ours_runner, "compat": compat_runner, "floor": floor_runner,
}


def reply(message: dict[str, Any]) -> None:
    """Write one JSON line to stdout and flush it (the bench reads line by line)."""
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


def one_run(run: Runner, out: str | None) -> dict[str, Any]:
    """Time one expansion (wall and CPU time); write the text to `out` once, for the output check."""
    start, cpu = time.perf_counter(), time.process_time()
    try:
        text = run()
    except BaseException as exc:  # noqa: BLE001 - a failing side is a result, not a crash
        if isinstance(exc, KeyboardInterrupt):
            raise
        message = f"{type(exc).__name__}: {exc}".strip().splitlines()
        return {"ok": False, "error": (message or ["?"])[0][:300], "wall": time.perf_counter() - start,
                "cpu": time.process_time() - cpu, "rss_kb": rss_kb()}
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    if out:
        with open(out, "w", encoding="utf-8") as handle:
            handle.write(text)
    return {"ok": True, "wall": wall, "cpu": cpu, "rss_kb": rss_kb(), "chars": len(text)}


def burst(run: Runner, count: int) -> dict[str, Any]:
    """`count` runs one right after the other (no idle time between them): each one's times."""
    results = [one_run(run, None) for _ in range(count)]
    failed = next((r for r in results if not r["ok"]), None)
    if failed:
        return failed
    return {"ok": True, "wall": [r["wall"] for r in results], "cpu": [r["cpu"] for r in results],
            "rss_kb": rss_kb()}


def serve(run: Runner, out: str | None) -> None:
    """Answer `run` and `burst N` lines until `quit` or end of input."""
    for line in sys.stdin:
        command = line.strip()
        if command == "quit":
            break
        if command == "run":
            result = one_run(run, out)
            out = None
            reply(result)
        elif command.startswith("burst "):
            reply(burst(run, int(command.split()[1])))


def parse_args(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--impl", choices=sorted(RUNNERS), required=True)
    parser.add_argument("--file", required=True, help="the xacro file, relative to the working directory")
    parser.add_argument("--map", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--out", help="write the first run's output here")
    return parser.parse_args(argv)


def main(argv: list[str]) -> None:
    args = parse_args(argv)
    mappings = dict(item.split("=", 1) for item in args.map)
    start = time.perf_counter()
    try:
        run = RUNNERS[args.impl](args.file, mappings)
    except Exception as exc:  # noqa: BLE001
        reply({"ready": False, "error": f"{type(exc).__name__}: {exc}"[:300]})
        return
    reply({"ready": True, "setup_s": time.perf_counter() - start, "rss_kb": rss_kb(),
           "python": sys.version.split()[0], "pid": os.getpid()})
    serve(run, args.out)


if __name__ == "__main__":
    main(sys.argv[1:])
