"""Machine description and Markdown rendering of the benchmark results."""

from __future__ import annotations

import datetime
import os
import platform
import statistics
import subprocess
from pathlib import Path
from typing import Any, Sequence

import fmt
import targets
from measure import geomean

ROOT = Path(__file__).resolve().parents[1]


def cpu_model() -> str:
    """The CPU model name from /proc/cpuinfo (or platform's guess)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def os_name() -> str:
    """The distribution's PRETTY_NAME and the kernel."""
    pretty = platform.system()
    try:
        for line in Path("/etc/os-release").read_text().splitlines():
            if line.startswith("PRETTY_NAME="):
                pretty = line.split("=", 1)[1].strip('"')
    except OSError:
        pass
    return f"{pretty}, {platform.system()} {platform.release()}"


def memory_total() -> str:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return f"{int(line.split()[1]) / 1024 / 1024:.1f} GiB"
    except OSError:
        pass
    return "unknown"


def ask(python: Path, code: str) -> str:
    """The stripped stdout of a one-liner run under `python` (or the error)."""
    try:
        done = subprocess.run([str(python), "-c", code], capture_output=True, text=True, timeout=60)
    except OSError as exc:
        return f"unavailable ({exc})"
    return done.stdout.strip() if done.returncode == 0 else "unavailable"


def git_revision() -> str:
    """The commit of the working tree, with '+changes' when src/ has uncommitted changes."""
    def git(*args: str) -> str:
        done = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)
        return done.stdout.strip() if done.returncode == 0 else ""
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    return commit + (" + uncommitted changes in src/" if git("status", "--porcelain", "src") else "")


def machine(ref_python: Path, our_python: Path) -> dict[str, str]:
    """Everything a reader needs to judge the numbers."""
    version = "import importlib.metadata as m; print(m.version({!r}))"
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": cpu_model(),
        "cores": f"{os.cpu_count()} logical ({len(os.sched_getaffinity(0))} usable)",
        "memory": memory_total(),
        "os": os_name(),
        "python (reference)": ask(ref_python, "import sys; print(sys.version.split()[0])"),
        "python (xacrokit)": ask(our_python, "import sys; print(sys.version.split()[0])"),
        "xacro (reference)": ask(ref_python, version.format("xacro")),
        "xacrokit": ask(our_python, version.format("xacrokit")) + f" (git {git_revision()})",
        "lxml (floor)": ask(our_python, version.format("lxml")),
        "load average at start": load_average(),
    }


def load_average() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def table(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def verdict(ok: bool | None) -> str:
    return "n/a" if ok is None else ("**pass**" if ok else "**FAIL**")


def machine_table(info: dict[str, str]) -> str:
    return table(["", ""], [(k, v) for k, v in info.items()])


def targets_table(results: dict[str, Any]) -> str:
    rows = [(t.name, t.wanted, t.measured, verdict(t.ok)) for t in targets.evaluate(results)]
    return table(["target", "wanted", "measured", ""], rows)


def corpus_table(rows: list[dict[str, Any]]) -> str:
    """In-process medians (warm), the first run in a fresh process (cold), peak RSS, output check."""
    body = []
    for r in rows:
        ref, ours = r["ref"], r["ours"]
        cold = ref["cold"] / ours["cold"] if ref.get("cold") and ours.get("cold") and ref.get("median") else None
        body.append((r["robot"], fmt.side_cell(ref), fmt.side_cell(ours), fmt.ratio_cell(ref, ours),
                     fmt.fmt_time(ref.get("cold")), fmt.fmt_time(ours.get("cold")), fmt.fmt_ratio(cold),
                     fmt.fmt_mb(ref.get("rss_kb")), fmt.fmt_mb(ours.get("rss_kb")), fmt.match_cell(r["match"])))
    ratios = targets.in_process_ratios(rows)
    colds = [r["ref"]["cold"] / r["ours"]["cold"] for r in rows
             if r["ref"].get("median") and r["ours"].get("median")]
    body.append(("**geometric mean**", "", "", f"**{fmt.fmt_ratio(geomean(ratios) if ratios else None)}**",
                 "", "", fmt.fmt_ratio(geomean(colds) if colds else None), "", "", ""))
    header = ["robot", "reference", "xacrokit", "ratio", "ref 1st run", "ours 1st run", "1st-run ratio",
              "peak RSS ref", "peak RSS ours", "output"]
    return table(header, body)


def back_to_back_table(rows: list[dict[str, Any]]) -> str:
    """Medians of runs that follow one another at once, per side: each side's caches warm."""
    body, ratios = [], []
    for r in rows:
        ref, ours = r["ref"].get("burst") or [], r["ours"].get("burst") or []
        if not ref or not ours:
            continue
        ref_median, ours_median = statistics.median(ref), statistics.median(ours)
        ratios.append(ref_median / ours_median)
        body.append((r["robot"], fmt.fmt_time(ref_median), fmt.fmt_time(ours_median), fmt.fmt_ratio(ratios[-1]),
                     fmt.ratio_cell(r["ref"], r["ours"])))
    if not body:
        return ""
    alternating = targets.in_process_ratios(rows)
    body.append(("**geometric mean**", "", "", f"**{fmt.fmt_ratio(geomean(ratios))}**",
                 fmt.fmt_ratio(geomean(alternating) if alternating else None)))
    runs = len(next(r for r in rows if r["ours"].get("burst"))["ours"]["burst"])
    intro = (f"The same drivers, then {runs + 1} runs back to back per side (the first left out): no "
             "idle time before a run. In the alternating rounds above, each side waits while the other "
             "runs, so ours waits as long as a reference run and the reference as long as one of ours; "
             "on this VM a run after a longer wait finds colder caches and costs more, which weighs "
             "most on the shorter run. Not a target: for comparison only.\n\n")
    floor = _floor_back_to_back(rows)
    return intro + table(["robot", "reference", "xacrokit", "ratio back to back", "ratio alternating"],
                         body) + floor


def _floor_back_to_back(rows: list[dict[str, Any]]) -> str:
    pr2 = next((r for r in rows if (r.get("floor") or {}).get("burst") and r["ours"].get("burst")), None)
    if not pr2:
        return ""
    floor, ours = statistics.median(pr2["floor"]["burst"]), statistics.median(pr2["ours"]["burst"])
    return (f"\n\nBack to back, {pr2['robot']} takes {fmt.fmt_time(ours)} against the floor's "
            f"{fmt.fmt_time(floor)}: {ours / floor:.1f}× the floor.")


def floor_text(rows: list[dict[str, Any]]) -> str:
    pr2 = next((r for r in rows if "floor" in r), None)
    if not pr2 or not pr2["floor"].get("median"):
        return ""
    floor, ours = pr2["floor"]["median"], pr2["ours"].get("median")
    over = f"{ours / floor:.1f}× the floor" if ours else "–"
    text = (f"Floor for {pr2['robot']}: lxml parses the {pr2['robot']} input files (top file + `deps`) and "
            f"serialises its output tree in **{fmt.fmt_time(floor)}** (median of "
            f"{len(pr2['floor']['samples'])}); xacrokit takes {fmt.fmt_time(ours)}: **{over}**.")
    compat = pr2.get("compat") or {}
    if compat.get("median"):
        text += (f"\n\nThrough the reference's own API (`xacro.process_file(path).toprettyxml(indent='  ')`, "
                 f"what a launch file calls; our `xacro` module): {fmt.fmt_time(compat['median'])}, "
                 f"{fmt.ratio_cell(pr2['ref'], compat)} against the reference; output "
                 f"{fmt.match_cell(pr2.get('compat_match'))}.")
    return text


def cli_table(rows: list[dict[str, Any]]) -> str:
    body = [(r["robot"], fmt.side_cell(r["ref"]), fmt.side_cell(r["ours"]), fmt.ratio_cell(r["ref"], r["ours"]),
             fmt.fmt_mb(r["ref"].get("rss_kb")), fmt.fmt_mb(r["ours"].get("rss_kb")), fmt.match_cell(r["match"]))
            for r in rows]
    ratios = [r["ref"]["median"] / r["ours"]["median"] for r in rows
              if r["ref"].get("median") and r["ours"].get("median")]
    median = statistics.median(ratios) if ratios else None
    body.append(("**median**", "", "", f"**{fmt.fmt_ratio(median)}**", "", "", ""))
    return table(["robot", "reference", "xacrokit", "ratio", "peak RSS ref", "peak RSS ours", "stdout"], body)


def family_table(family: dict[str, Any]) -> str:
    body = []
    for r in family["rows"]:
        ref, ours = r["ref"], r["ours"]
        body.append((f"{r['n']:,}", fmt.side_cell(ref), fmt.reps_cell(ref), fmt.side_cell(ours),
                     fmt.reps_cell(ours), fmt.ratio_cell(ref, ours), fmt.fmt_growth(ref.get("growth")),
                     fmt.fmt_growth(ours.get("growth")), fmt.fmt_mb(ref.get("rss_kb")),
                     fmt.fmt_mb(ours.get("rss_kb")), fmt.match_cell(r["match"])))
    header = ["N", "reference", "runs", "xacrokit", "runs", "ratio", "growth ref", "growth ours",
              "peak RSS ref", "peak RSS ours", "output"]
    text = table(header, body)
    fit = family.get("fit") or {}
    if fit.get("ours") is not None:
        ref = fmt.fmt_growth(fit["ref"]) if fit.get("ref") is not None else "–"
        text += (f"\n\nGrowth per doubling fitted over all sizes: reference {ref}, "
                 f"xacrokit {fmt.fmt_growth(fit['ours'])}.")
    return text


def failures_text(family: dict[str, Any]) -> str:
    """The error messages of failing sides (first occurrence per side)."""
    seen, lines = set(), []
    for r in family["rows"]:
        for label in ("ref", "ours"):
            if r[label].get("error") and label not in seen:
                seen.add(label)
                lines.append(f"- {label} fails from N={r['n']:,}: `{fmt.error_cell(r[label])}`")
    return "\n".join(lines)


def cache_text(cache: dict[str, Any] | None) -> str:
    if cache is None:
        return ""
    if cache.get("skipped"):
        return f"Skipped: {cache['skipped']}."
    m = cache["medians"]
    return table(["", "median"], [
        ("`xacro --cache DIR` (hit)", fmt.fmt_time(m["hit"])),
        ("`python -c \"open('robot.urdf').read()\"`", fmt.fmt_time(m["read"])),
        ("`xacro` without cache", fmt.fmt_time(m["nocache"])),
        ("hit / start+read", f"{cache['ratio']:.2f}×"),
        ("first run (fills the cache)", fmt.fmt_time(cache["fill"])),
        ("hit output identical", fmt.match_cell(cache["match"]))])


METHOD = """\
- **Ratio** = reference time / xacrokit time (higher is better for xacrokit); times are medians.
- **Clock** (see the machine table): wall time, or, when the machine is busy (`--clock auto`, the
  default, picks it when the 1-minute load average at start is above 0.5), the CPU time (user + system)
  of the measured process: in-process `time.process_time()` around each run, CLI the child's rusage.
  Other people's work then does not count; on an idle machine both clocks agree within a few percent.
- **In-process**: one driver process per side and case (`bench/driver.py`, run by `.venv-ref/bin/python`
  and `.venv/bin/python`; neither imports the other). The driver imports its library, runs once
  (the *1st run*, cold; its `VmHWM` is the *peak RSS* of a fresh process doing one run), then the bench
  asks both drivers for runs alternately (order flipped every round). The reference's run is
  `xacro.process_file(path, mappings=...)` + `doc.toprettyxml(indent='  ')` (what its command writes),
  with `xacro.all_includes` and the substitution-args context reset before each run; ours is
  `xacrokit.api.process_file(path, mappings)`. Both read every input file on every run; xacrokit
  keeps the tree of a file whose name and text are unchanged (`loader.parse_shared`), so its later
  runs skip parsing, as a launch file expanding several descriptions that include the same macro
  files does; a subtree of such a tree expanded 16 times, in one run or over several, is compiled
  into one Python function (`subtree.py`). The *1st run* columns are
  the runs without that reuse. Then each driver runs 11 times back to back (*back to back*,
  the first of them left out): runs that follow no wait, for comparison only.
- **CLI**: `.venv-ref/bin/xacro FILE args` vs `.venv/bin/xacro FILE args` as whole processes (wall time,
  stdout to a pipe), one untimed warm-up each, then alternating; peak RSS by GNU `/usr/bin/time -f %M`.
- **Corpus**: every robot of `../shared/corpus`, run from `corpus/<robot>/src` with `robot.json`'s `top` and
  `args`, `$(find)` through an ament index prefix (`.cache/bench/ament/<robot>`), clean environment
  (PATH, HOME, LANG=C.UTF-8, AMENT_PREFIX_PATH).
- **Scaling**: generated inputs (`bench/generate.py`, written to `.cache/bench/gen/`); growth per doubling
  = time(2N)/time(N), interpolated as (t2/t1)^(log 2/log(N2/N1)) between consecutive sizes; the
  growth target uses 2^slope of the least-squares line through (log N, log time) over all sizes,
  because on this shared 2-core VM one noisy size moves a single step by ±20%. A run slower
  than the slow-run limit counts as the only sample when the time budget per side and size is spent;
  a size is not run when the extrapolation from the smaller sizes exceeds the limit (marked *est.*);
  runs that exceed the timeout are marked "> T".
- **Output**: the first output of each side is compared byte for byte (in-process and CLI).
"""


def document(results: dict[str, Any], quick: bool) -> str:
    """RESULTS.md: machine, targets, corpus (in-process, CLI), scaling families, cache, method."""
    mode = "quick run (`--quick`: small sizes, 2 repetitions — not for quoting)" if quick else "full run"
    only = f", sections: {', '.join(results['only'])}" if results.get("only") else ""
    parts = [f"# Benchmarks: xacrokit vs ros/xacro 2.1.1\n\nGenerated by `.venv/bin/python bench/run.py` "
             f"({mode}{only}) on {results['machine']['date']}. Regenerate with `make bench`; see "
             "`bench/README.md`.", "## Machine\n\n" + machine_table(results["machine"])]
    if results.get("warning"):
        parts.append(f"**Warning:** {results['warning']}")
    if results.get("note"):
        parts.append(f"**Note:** {results['note']}")
    parts.append("## Targets\n\n" + targets_table(results))
    if results.get("corpus"):
        parts.append("## Corpus, in-process (API vs API)\n\n" + corpus_table(results["corpus"])
                     + "\n\n" + floor_text(results["corpus"]))
        burst = back_to_back_table(results["corpus"])
        if burst:
            parts.append("### In-process, back to back\n\n" + burst)
    if results.get("cli"):
        parts.append("## Corpus, command line (whole process)\n\n" + cli_table(results["cli"]))
    for family in results.get("families", []):
        parts.append(f"## Scaling: {family['name']} (N = {family['unit']})\n\n" + family_table(family)
                     + ("\n\n" + failures_text(family) if failures_text(family) else ""))
    if "cache" in results:
        parts.append("## Compile cache (PR2)\n\n" + cache_text(results["cache"]))
    durations = ", ".join(f"{k} {fmt.fmt_time(v)}" for k, v in results.get("durations", {}).items())
    parts.append("## Method\n\n" + METHOD + (f"\nSection durations: {durations}.\n" if durations else ""))
    return "\n\n".join(p.rstrip() for p in parts if p) + "\n"
