"""The targets of issue 5, evaluated on a run's results (pass / FAIL / n/a when not measured)."""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Any, Iterator

from fmt import fmt_growth, fmt_ratio, fmt_time, ratio
from measure import geomean

GROWTH_LIMIT = 2.2


@dataclass
class Target:
    """One target: what is wanted, what was measured, and whether it is met (None: not measured)."""
    name: str
    wanted: str
    measured: str
    ok: bool | None


def in_process_ratios(rows: list[dict[str, Any]]) -> list[float]:
    return [r["ref"]["median"] / r["ours"]["median"] for r in rows
            if r["ref"].get("median") and r["ours"].get("median")]


def corpus_targets(results: dict[str, Any]) -> Iterator[Target]:
    """In-process geomean and the PR2 floor."""
    rows = results.get("corpus")
    if not rows:
        return
    ratios = in_process_ratios(rows)
    mean = geomean(ratios) if ratios else None
    yield Target("in-process, geometric mean over the corpus", "≥ 20×",
                 f"{fmt_ratio(mean)} ({len(ratios)} robots)", None if mean is None else mean >= 20)
    pr2 = next((r for r in rows if r["robot"] == "pr2" and "floor" in r), None)
    if pr2 and not pr2["floor"].get("median"):
        yield Target("PR2 in-process vs floor", "≤ 3× floor",
                     f"floor not measured: {pr2['floor'].get('error') or '?'}", None)
    elif pr2 and pr2["ours"].get("median"):
        over = pr2["ours"]["median"] / pr2["floor"]["median"]
        yield Target("PR2 in-process vs floor (lxml parses inputs + serialises output)", "≤ 3× floor",
                     f"{over:.1f}× ({fmt_time(pr2['ours']['median'])} vs {fmt_time(pr2['floor']['median'])})",
                     over <= 3)


def cli_targets(results: dict[str, Any]) -> Iterator[Target]:
    """CLI on PR2 and the corpus median."""
    rows = results.get("cli")
    if not rows:
        return
    ratios = {r["robot"]: r["ref"]["median"] / r["ours"]["median"] for r in rows
              if r["ref"].get("median") and r["ours"].get("median")}
    if "pr2" in ratios:
        yield Target("CLI on PR2", "≥ 5×", fmt_ratio(ratios["pr2"]), ratios["pr2"] >= 5)
    if ratios:
        median = statistics.median(ratios.values())
        yield Target("CLI, median over the corpus", "≥ 3×", f"{fmt_ratio(median)} ({len(ratios)} robots)",
                     median >= 3)


def family_rows(results: dict[str, Any], name: str) -> list[dict[str, Any]]:
    return next((f["rows"] for f in results.get("families", []) if f["name"] == name), [])


def growth_targets(results: dict[str, Any]) -> Iterator[Target]:
    """Ours grows at most ~2.2x per doubling in every family: the exponent fitted over all sizes
    counts (a single step between two sizes is shown, but one noisy time decides it)."""
    for family in results.get("families", []):
        steps = [(r["n"], r["ours"].get("growth")) for r in family["rows"][1:]]
        known = [(n, g) for n, g in steps if g is not None]
        fitted = (family.get("fit") or {}).get("ours")
        if not known or fitted is None:
            yield Target(f"growth per doubling, {family['name']}", f"≤ {GROWTH_LIMIT}×", "not measured", None)
            continue
        worst_n, worst = max(known, key=lambda item: item[1])
        missing = len(steps) - len(known)
        note = (f" (fitted over N={family['rows'][0]['n']:,}…{family['rows'][-1]['n']:,}; "
                f"worst single step {fmt_growth(worst)} at N={worst_n:,})"
                + (f", {missing} step(s) without a time" if missing else ""))
        yield Target(f"growth per doubling, {family['name']}", f"≤ {GROWTH_LIMIT}× (fitted)",
                     f"{fmt_growth(fitted)}{note}", fitted <= GROWTH_LIMIT and not missing)


def ratio_at(results: dict[str, Any], family: str, n: int, wanted: float) -> Target:
    """The reference/ours ratio of one family at one size."""
    row = next((r for r in family_rows(results, family) if r["n"] == n), None)
    name = f"{family} at N={n:,}"
    if row is None:
        return Target(name, f"≥ {wanted:g}×", "not run (size not in this run)", None)
    value, kind = ratio(row["ref"], row["ours"])
    if value is None:
        return Target(name, f"≥ {wanted:g}×", "not measured", None if row["ours"].get("median") else False)
    prefix = {"bound": "> ", "estimate": "≈ "}.get(kind, "")
    suffix = " (reference time estimated)" if kind == "estimate" else ""
    return Target(name, f"≥ {wanted:g}×", fmt_ratio(value, prefix) + suffix, value >= wanted)


def depth_target(results: dict[str, Any]) -> Target:
    row = next((r for r in family_rows(results, "depth") if r["n"] == 5000), None)
    if row is None:
        return Target("recursion depth 5,000 works", "works", "not run (size not in this run)", None)
    ours = row["ours"]
    measured = "works" if ours.get("median") is not None else f"fails: {ours.get('error') or 'timeout'}"
    return Target("recursion depth 5,000 works", "works", measured, ours.get("median") is not None)


def memory_pairs(results: dict[str, Any]) -> dict[str, list[tuple[str, float]]]:
    """ours/ref peak RSS: per robot (one fresh in-process run, and the CLI), per family at its largest size."""
    pairs: dict[str, list[tuple[str, float]]] = {}
    for section in ("corpus", "cli"):
        for row in results.get(section) or []:
            ref, ours = row["ref"].get("rss_kb"), row["ours"].get("rss_kb")
            if ref and ours and row["ref"].get("median") and row["ours"].get("median"):
                pairs.setdefault(section, []).append((row["robot"], ours / ref))
    for family in results.get("families", []):
        both = [r for r in family["rows"] if r["ref"].get("median") and r["ours"].get("median")]
        if both:
            row = both[-1]
            pairs.setdefault("scaling", []).append(
                (f"{family['name']} N={row['n']}", row["ours"]["rss_kb"] / row["ref"]["rss_kb"]))
    return pairs


def memory_targets(results: dict[str, Any]) -> Iterator[Target]:
    labels = {"corpus": "peak memory, one in-process run per robot (fresh driver)",
              "cli": "peak memory, CLI per robot", "scaling": "peak memory, scaling families (largest common N)"}
    for section, pairs in memory_pairs(results).items():
        worst_name, worst = max(pairs, key=lambda item: item[1])
        over = sum(1 for _, value in pairs if value > 1.0)
        yield Target(labels[section], "ours ≤ reference",
                     f"worst ours/ref = {worst:.2f} ({worst_name}); {over} of {len(pairs)} above",
                     over == 0)


def cache_target(results: dict[str, Any]) -> Iterator[Target]:
    cache = results.get("cache")
    if cache is None:
        return
    if cache.get("skipped"):
        yield Target("compile-cache hit vs python start + read URDF", "≤ 1.3×", f"skipped: {cache['skipped']}",
                     None)
        return
    medians = cache["medians"]
    yield Target(f"compile-cache hit vs python start + read URDF ({cache['robot']})", "≤ 1.3×",
                 f"{cache['ratio']:.2f}× ({fmt_time(medians['hit'])} vs {fmt_time(medians['read'])})"
                 + ("" if cache["match"] else "; **output differs**"), cache["ratio"] <= 1.3 and cache["match"])


def output_target(results: dict[str, Any]) -> Target:
    """Every comparison made in this run found identical output."""
    matches = [r["match"] for section in ("corpus", "cli") for r in results.get(section) or []]
    matches += [r["match"] for f in results.get("families", []) for r in f["rows"]]
    matches += [r["compat_match"] for r in results.get("corpus") or [] if "compat_match" in r]
    known = [m for m in matches if m is not None]
    bad = known.count(False)
    return Target("outputs identical to the reference", "all", f"{len(known) - bad} of {len(known)} identical",
                  None if not known else bad == 0)


def evaluate(results: dict[str, Any]) -> list[Target]:
    found = [*corpus_targets(results), *cli_targets(results), *growth_targets(results)]
    if family_rows(results, "siblings"):
        found.append(ratio_at(results, "siblings", 8000, 100))
    if family_rows(results, "fanout"):
        found.append(ratio_at(results, "fanout", 100000, 50))
    if family_rows(results, "depth"):
        found.append(depth_target(results))
    found += [*memory_targets(results), *cache_target(results), output_target(results)]
    return found


def summary(results: dict[str, Any]) -> str:
    """The targets as plain text lines for the terminal."""
    marks = {True: "pass", False: "FAIL", None: "n/a "}
    return "\n".join(f"[{marks[t.ok]}] {t.name}: {t.measured} (target {t.wanted})" for t in evaluate(results))
