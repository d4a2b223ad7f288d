"""Formatting of times, ratios, sizes and result cells (shared by the progress lines and RESULTS.md)."""

from __future__ import annotations

from typing import Any


def fmt_time(seconds: float | None) -> str:
    if seconds is None:
        return "–"
    if seconds < 1:
        return f"{seconds * 1000:.1f} ms" if seconds < 0.1 else f"{seconds * 1000:.0f} ms"
    return f"{seconds:.2f} s"


def fmt_ratio(value: float | None, prefix: str = "") -> str:
    if value is None:
        return "–"
    return prefix + (f"{value:.1f}×" if value < 100 else f"{value:.0f}×")


def fmt_mb(kb: int | None) -> str:
    return "–" if kb is None else f"{kb / 1024:.1f} MB"


def fmt_growth(value: float | None) -> str:
    return "–" if value is None else f"{value:.2f}×"


def side_cell(side: dict[str, Any]) -> str:
    """A side's median, or why it has none (fails / timed out / not run)."""
    if side.get("median") is not None:
        return fmt_time(side["median"])
    if side.get("skipped"):
        return side["skipped"]
    if side.get("timeout"):
        return f"> {fmt_time(side['timeout'])}"
    if side.get("error"):
        return "fails"
    return "–"


def error_cell(side: dict[str, Any]) -> str:
    """The first words of a side's error message, safe inside a Markdown table."""
    text = (side.get("error") or "").replace("|", "/").replace("\n", " ")
    return text[:90] + ("…" if len(text) > 90 else "")


def ratio(ref: dict[str, Any], ours: dict[str, Any]) -> tuple[float | None, str]:
    """reference/ours and its kind: 'measured', 'bound' (the reference timed out) or 'estimate'."""
    mine = ours.get("median")
    if not mine:
        return None, ""
    if ref.get("median"):
        return ref["median"] / mine, "measured"
    if ref.get("timeout"):
        return ref["timeout"] / mine, "bound"
    if ref.get("estimate"):
        return ref["estimate"] / mine, "estimate"
    return None, ""


def ratio_cell(ref: dict[str, Any], ours: dict[str, Any]) -> str:
    value, kind = ratio(ref, ours)
    if kind == "bound":
        return fmt_ratio(value, "> ")
    if kind == "estimate":
        return fmt_ratio(value, "≈ ") + " (est.)"
    return fmt_ratio(value)


def match_cell(match: bool | None) -> str:
    return {True: "identical", False: "**DIFFERENT**", None: "–"}[match]


def reps_cell(side: dict[str, Any]) -> str:
    samples = side.get("samples") or []
    return str(len(samples)) if side.get("median") is not None else "–"
