"""Benchmarks of xacrokit against the reference ros/xacro 2.1.1, side by side; writes bench/RESULTS.md."""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

from corpus import Robot, clean_env, load_robots
from generate import FAMILIES, TOP, Family, generate
from measure import (Case, Plan, Side, SideSpec, alternate_cli, fitted_growth, growth_per_doubling,
                     measure, peak_rss_cli, run_cli, same_output)
import fmt
import render
import targets

ROOT = Path(__file__).resolve().parents[1]
REF_PY = ROOT / ".venv-ref" / "bin" / "python"
OUR_PY = ROOT / ".venv" / "bin" / "python"
REF_XACRO = ROOT / ".venv-ref" / "bin" / "xacro"
OUR_XACRO = ROOT / ".venv" / "bin" / "xacro"
WORK = ROOT / ".cache" / "bench"
SECTIONS = ("corpus", "cli", *(f.name for f in FAMILIES), "cache")


@dataclass
class Settings:
    """What this run measures and how hard."""
    quick: bool
    only: set[str]
    robots: set[str] | None
    corpus: Path
    output: Path
    note: str
    in_process: Plan
    cli_reps: int
    scaling: Plan
    predict_limit_s: float
    clock: str
    clock_reason: str

    def wants(self, section: str) -> bool:
        return not self.only or section in self.only


def settings_from(argv: list[str]) -> Settings:
    """Parse the command line into Settings (quick: small sizes, 2 repetitions)."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="small sizes, 2 repetitions (development)")
    parser.add_argument("--only", action="append", default=[], metavar="NAME",
                        help=f"run only these sections (repeatable or comma-separated): {', '.join(SECTIONS)}")
    parser.add_argument("--robots", help="comma-separated robot ids (default: the whole corpus)")
    parser.add_argument("--corpus", type=Path, default=ROOT.parent / "shared" / "corpus")
    parser.add_argument("--output", type=Path, help="the Markdown file to write (default: bench/RESULTS.md "
                        "for a full run, .cache/bench/RESULTS-partial.md otherwise)")
    parser.add_argument("--reps", type=int, help="override the number of repetitions")
    parser.add_argument("--timeout", type=float, help="override the per-run timeout, in seconds")
    parser.add_argument("--clock", choices=("auto", "wall", "cpu"), default="auto",
                        help="wall time, or the CPU time (user + system) of the measured process; auto: "
                             "CPU time when the machine is busy at start (1-minute load average > 0.5)")
    parser.add_argument("--note", default="", help="a remark printed in the results (e.g. 'shared machine')")
    args = parser.parse_args(argv)
    only = {name.strip() for item in args.only for name in item.split(",") if name.strip()}
    unknown = only - set(SECTIONS)
    if unknown:
        parser.error(f"unknown section(s): {', '.join(sorted(unknown))}; choose from {', '.join(SECTIONS)}")
    robots = {r.strip() for r in args.robots.split(",")} if args.robots else None
    partial = args.quick or only or robots
    output = args.output or (WORK / "RESULTS-partial.md" if partial else ROOT / "bench" / "RESULTS.md")
    if args.quick:
        plans = Plan(2, 1.0, 1.0, 60.0, burst=3), 2, Plan(2, 2.0, 1.0, 60.0), 20.0
    else:
        plans = Plan(15, 3.0, 2.0, 300.0, burst=11), 10, Plan(7, 6.0, 2.0, 300.0), 250.0
    in_process, cli_reps, scaling, limit = plans
    if args.reps:
        in_process.reps = scaling.reps = cli_reps = args.reps
    if args.timeout:
        in_process.timeout_s = scaling.timeout_s = args.timeout
        limit = min(limit, args.timeout)
    clock, reason = choose_clock(args.clock)
    in_process.clock = scaling.clock = clock
    return Settings(args.quick, only, robots, args.corpus, output, args.note, in_process, cli_reps,
                    scaling, limit, clock, reason)


def choose_clock(wanted: str) -> tuple[str, str]:
    """The clock to time with, and why (auto: CPU time on a busy machine, where wall time is noise)."""
    if wanted != "auto":
        return wanted, "chosen with --clock"
    load = os.getloadavg()[0]
    if load > 0.5:
        return "cpu", (f"auto: the machine was busy at start (1-minute load average {load:.2f} on "
                       f"{os.cpu_count()} cores), so CPU time (user + system) of the measured process")
    return "wall", f"auto: the machine was idle at start (1-minute load average {load:.2f})"


def side_specs(with_floor: bool = False) -> list[SideSpec]:
    specs = [SideSpec("ref", REF_PY, "ref"), SideSpec("ours", OUR_PY, "ours")]
    return specs + ([SideSpec("compat", OUR_PY, "compat"), SideSpec("floor", OUR_PY, "floor")]
                    if with_floor else [])


def side_record(side: Side) -> dict[str, Any]:
    """A JSON-ready summary of one side."""
    data = asdict(side)
    data["out"] = str(side.out) if side.out else None
    data["median"] = side.median
    return data


def say(text: str) -> None:
    print(text, flush=True)


def robot_case(robot: Robot) -> Case:
    return Case(f"corpus-{robot.id}", robot.src, robot.top, robot.args, robot.env(WORK))


def bench_corpus(settings: Settings, robots: list[Robot]) -> list[dict[str, Any]]:
    """In-process API vs API per robot (and, for PR2, the lxml floor and our `xacro` module's
    API); peak RSS of one fresh run."""
    rows = []
    for robot in robots:
        sides = measure(robot_case(robot), side_specs(robot.id == "pr2"), settings.in_process, WORK)
        match = same_output(sides["ref"].out, sides["ours"].out)
        rows.append({"robot": robot.id, "match": match, **{k: side_record(s) for k, s in sides.items()}})
        if "compat" in sides:
            rows[-1]["compat_match"] = same_output(sides["ref"].out, sides["compat"].out)
        say(f"  in-process {robot.id:24} {fmt.side_cell(rows[-1]['ref'])} vs "
            f"{fmt.side_cell(rows[-1]['ours'])}  {fmt.ratio_cell(rows[-1]['ref'], rows[-1]['ours'])}"
            f"  {fmt.match_cell(match)}")
    return rows


def bench_cli(settings: Settings, robots: list[Robot]) -> list[dict[str, Any]]:
    """Whole-process `xacro FILE args`, reference vs ours, alternating; wall time and peak RSS."""
    rows = []
    for robot in robots:
        commands = {"ref": [str(REF_XACRO), *robot.argv()], "ours": [str(OUR_XACRO), *robot.argv()]}
        times, first = alternate_cli(commands, robot.src, robot.env(WORK), settings.cli_reps,
                                     settings.in_process.timeout_s, settings.clock)
        ok = all(first[k].returncode == 0 for k in commands)
        row = {"robot": robot.id, "match": ok and first["ref"].stdout == first["ours"].stdout}
        for label in commands:
            run = first[label]
            rss = peak_rss_cli(commands[label], robot.src, robot.env(WORK), settings.in_process.timeout_s)
            row[label] = {"median": statistics.median(times[label]) if run.returncode == 0 else None,
                          "samples": times[label], "rss_kb": rss, "returncode": run.returncode,
                          "error": None if run.returncode == 0 else run.stderr.decode(errors="replace")[-300:]}
        rows.append(row)
        say(f"  cli        {robot.id:24} {fmt.side_cell(row['ref'])} vs {fmt.side_cell(row['ours'])}"
            f"  {fmt.ratio_cell(row['ref'], row['ours'])}  {fmt.match_cell(row['match'])}")
    return rows


def predicted_skip(history: list[tuple[int, Side]], n: int, limit: float) -> tuple[str | None, float | None]:
    """Skip a size when a smaller one timed out or the extrapolated time exceeds `limit`."""
    if not history:
        return None, None
    last_n, last = history[-1]
    if last.timeout or last.skipped:
        return f"not run (a smaller size took > {fmt.fmt_time(limit)})", None
    done = [(k, s.median) for k, s in history if s.ok and s.median]
    if not done or last.error:
        return None, None
    exponent = 2.0
    if len(done) >= 2 and done[-1][1] > 0.05:
        (n1, t1), (n2, t2) = done[-2], done[-1]
        exponent = min(3.0, max(1.0, math.log(t2 / t1) / math.log(n2 / n1)))
    estimate = done[-1][1] * (n / done[-1][0]) ** exponent
    if estimate > limit:
        return f"not run (est. {fmt.fmt_time(estimate)})", estimate
    return None, None


def bench_family(settings: Settings, family: Family) -> dict[str, Any]:
    """Every size of one scaling family, both sides, with growth per doubling."""
    history: dict[str, list[tuple[int, Side]]] = {"ref": [], "ours": []}
    rows = []
    for n in family.quick if settings.quick else family.sizes:
        folder = generate(family, n, WORK / "gen")
        specs, estimates = side_specs(), {}
        for spec in specs:
            spec.skip, estimates[spec.label] = predicted_skip(history[spec.label], n,
                                                              settings.predict_limit_s)
        sides = measure(Case(f"{family.name}-{n}", folder, TOP, {}, clean_env()), specs,
                        settings.scaling, WORK)
        for label, side in sides.items():
            history[label].append((n, side))
        row = {"n": n, "match": same_output(sides["ref"].out, sides["ours"].out),
               **{k: side_record(s) for k, s in sides.items()}}
        for label in history:
            row[label]["estimate"] = estimates[label]
        rows.append(row)
        say(f"  {family.name:16} n={n:<7} {fmt.side_cell(row['ref'])} vs {fmt.side_cell(row['ours'])}"
            f"  {fmt.ratio_cell(row['ref'], row['ours'])}  {fmt.match_cell(row['match'])}")
    add_growth(rows)
    fit = {label: fitted_growth([(r["n"], r[label]["median"]) for r in rows if r[label]["median"]])
           for label in ("ref", "ours")}
    return {"name": family.name, "unit": family.unit, "rows": rows, "fit": fit}


def add_growth(rows: list[dict[str, Any]]) -> None:
    """Growth per doubling between consecutive sizes, per side (None when a side has no time)."""
    for before, after in zip(rows, rows[1:]):
        for label in ("ref", "ours"):
            t1, t2 = before[label]["median"], after[label]["median"]
            after[label]["growth"] = (growth_per_doubling(before["n"], t1, after["n"], t2)
                                      if t1 and t2 else None)


def cache_supported() -> bool:
    done = subprocess.run([str(OUR_XACRO), "--help"], capture_output=True, text=True, env=clean_env())
    return "--cache" in done.stdout


def bench_cache(settings: Settings, robots: list[Robot]) -> dict[str, Any]:
    """A compile-cache hit vs `python -c "open('robot.urdf').read()"` (PR2), when ours has --cache."""
    if not cache_supported():
        return {"skipped": "`xacro --help` does not mention --cache"}
    robot = next((r for r in robots if r.id == "pr2"), robots[0] if robots else None)
    if robot is None:
        return {"skipped": "no robot"}
    env, folder = robot.env(WORK), WORK / "compile-cache"
    shutil.rmtree(folder, ignore_errors=True)
    plain = run_cli([str(OUR_XACRO), *robot.argv()], robot.src, env, 300)
    urdf = WORK / "cache-baseline" / f"{robot.id}.urdf"
    urdf.parent.mkdir(parents=True, exist_ok=True)
    urdf.write_bytes(plain.stdout)
    cached = [str(OUR_XACRO), "--cache", str(folder / "xacrokit"), *robot.argv()]
    fill = run_cli(cached, robot.src, env, 300)
    fill_time = getattr(fill, settings.clock)
    commands = {"hit": cached, "read": [str(OUR_PY), "-c", f"open({str(urdf)!r}).read()"],
                "nocache": [str(OUR_XACRO), *robot.argv()]}
    times, first = alternate_cli(commands, robot.src, env, settings.cli_reps, 300, settings.clock)
    medians = {k: statistics.median(v) for k, v in times.items()}
    result = {"robot": robot.id, "medians": medians, "fill": fill_time, "fill_rc": fill.returncode,
              "match": first["hit"].returncode == 0 and first["hit"].stdout == plain.stdout == fill.stdout,
              "ratio": medians["hit"] / medians["read"]}
    say(f"  cache      {robot.id}: hit {fmt.fmt_time(medians['hit'])}, start+read "
        f"{fmt.fmt_time(medians['read'])}, {result['ratio']:.2f}×, {fmt.match_cell(result['match'])}")
    return result


def selected_robots(settings: Settings) -> list[Robot]:
    robots = load_robots(settings.corpus)
    if settings.robots is not None:
        robots = [r for r in robots if r.id in settings.robots]
    return robots


def run_sections(settings: Settings) -> dict[str, Any]:
    """Run every selected section; the results as one JSON-ready dict."""
    robots = selected_robots(settings)
    results: dict[str, Any] = {}
    steps: list[tuple[str, Callable[[], Any]]] = [
        ("corpus", lambda: bench_corpus(settings, robots)),
        ("cli", lambda: bench_cli(settings, robots)),
        *((f.name, (lambda f=f: bench_family(settings, f))) for f in FAMILIES),
        ("cache", lambda: bench_cache(settings, robots)),
    ]
    families = {f.name for f in FAMILIES}
    for name, step in steps:
        if not settings.wants(name) or (name in ("corpus", "cli") and not robots):
            continue
        say(f"[{name}]")
        start = time.perf_counter()
        value = step()
        if name in families:
            results.setdefault("families", []).append(value)
        else:
            results[name] = value
        results.setdefault("durations", {})[name] = time.perf_counter() - start
    return results


def source_state() -> str:
    """A fingerprint of src/ (names, sizes, mtimes) to notice edits made while the bench runs."""
    digest = hashlib.sha256()
    for path in sorted((ROOT / "src").rglob("*.py")):
        stat = path.stat()
        digest.update(f"{path}:{stat.st_size}:{stat.st_mtime_ns}".encode())
    return digest.hexdigest()


def check_prerequisites() -> None:
    for path in (REF_PY, REF_XACRO, OUR_PY, OUR_XACRO):
        if not path.exists():
            sys.exit(f"bench: {path} is missing (run `make test` first, it builds .venv and .venv-ref)")


def main(argv: list[str]) -> None:
    check_prerequisites()
    settings = settings_from(argv)
    WORK.mkdir(parents=True, exist_ok=True)
    say(f"clock: {settings.clock} ({settings.clock_reason})")
    info = render.machine(REF_PY, OUR_PY)
    info["clock"] = settings.clock_reason if settings.clock == "cpu" else f"wall time ({settings.clock_reason})"
    source = source_state()
    started = time.perf_counter()
    results = run_sections(settings)
    info["load average at end"] = render.load_average()
    warning = None
    if source_state() != source:
        warning = ("xacrokit's source (src/) changed during this run: the numbers mix versions; "
                           "run again on a quiet tree")
    info["total bench time"] = fmt.fmt_time(time.perf_counter() - started)
    results.update(machine=info, warning=warning, mode="quick" if settings.quick else "full",
                   only=sorted(settings.only), note=settings.note)
    raw = WORK / ("results.json" if settings.output == ROOT / "bench" / "RESULTS.md" else "results-partial.json")
    raw.write_text(json.dumps(results, indent=1, default=str), encoding="utf-8")
    text = render.document(results, settings.quick)
    settings.output.parent.mkdir(parents=True, exist_ok=True)
    settings.output.write_text(text, encoding="utf-8")
    say(f"\n{targets.summary(results)}\nwrote {settings.output} (raw data: {raw})")


if __name__ == "__main__":
    main(sys.argv[1:])
