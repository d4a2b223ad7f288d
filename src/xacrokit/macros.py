"""Macro definitions: the parameter-list syntax (`a b:=1 c:=^|2 *blk **blks`) and the Macro record."""

from __future__ import annotations

from .dom import Element
from .source import Pos

class Macro:
    """A macro: its body element, parameter names in order and their (forward, default) specs."""

    __slots__ = ("name", "body", "params", "defaults", "pos", "history")

    def __init__(self, name: str) -> None:
        self.name = name
        self.body: Element | None = None
        self.params: list[str] = []
        self.defaults: dict[str, tuple[str | None, str | None]] = {}
        self.pos: Pos | None = None
        self.history: list[str | None] = []   # file of each definition, for reports

    def define(self, body: Element, params: str | None, file: str | None) -> None:
        self.body = body
        self.pos = body.pos
        self.history.append(file)
        self.params, self.defaults = parse_params(params or "")

    def signature(self) -> str:
        parts = []
        for name in self.params:
            forward, default = self.defaults.get(name, (None, None))
            if forward is not None:
                parts.append(f"{name}:=^" + (f"|{default}" if default is not None else ""))
            elif default is not None:
                parts.append(f"{name}:={default}")
            else:
                parts.append(name)
        return " ".join(parts)

    def __repr__(self) -> str:
        return f"Macro({self.name!r}, {self.signature()!r})"


def parse_params(text: str) -> tuple[list[str], dict[str, tuple[str | None, str | None]]]:
    """Split a params attribute into names and {name: (forwarded name or None, default or None)}."""
    names: list[str] = []
    defaults: dict[str, tuple[str | None, str | None]] = {}
    while text and not text.isspace():
        name, spec, text = _next_param(text)
        names.append(name)
        if spec is not None:
            defaults[name] = spec
    return names, defaults


def _next_param(text: str) -> tuple[str, tuple[str | None, str | None] | None, str]:
    match = match_param_with_default(text)
    if match:
        name, forward, default, rest = match
        return name, (name if forward else None, default or None), rest
    words = text.lstrip().split(None, 1)
    return words[0], None, words[1] if len(words) > 1 else ""


# One parameter with a default is, as a regular expression (xacro 2.1.1's rule):
#   ^\s*([^\s:=]+?)\s*:?=\s*(\^\|?)?(DEFAULT)(?:\s+|$)(.*)
#   DEFAULT = \$\{.*?\}|\$\(.*?\)|(?:'.*?'|".*?"|[^\s'"]+)+|
# i.e. name, ':=' or '=', optional '^' or '^|', then a ${…} or $(…) or a run of quoted strings
# and other non-space characters, then the rest (up to a newline). It is matched by hand,
# trying the alternatives in the order a backtracking regex engine does, because importing
# `re` is a noticeable part of a small run (tests/unit/test_macros.py checks it against the
# expression itself).

def match_param_with_default(text: str) -> tuple[str, str | None, str, str] | None:
    """(name, '^' or '^|' or None, default, rest) as the expression above matches, or None."""
    end = len(text)
    i = _skip_space(text, 0)
    j = i
    while j < end and not (text[j].isspace() or text[j] in ":="):
        j += 1
    if j == i:
        return None
    k = _skip_space(text, j)
    if text.startswith(":=", k):
        after_equals = k + 2
    elif text.startswith("=", k):
        after_equals = k + 1
    else:
        return None
    for p0 in range(_skip_space(text, after_equals), after_equals - 1, -1):   # \s* gives back
        forwards = ["^|"] if text.startswith("^|", p0) else []
        forwards += ["^", None] if text.startswith("^", p0) else [None]
        for forward in forwards:
            p = p0 + len(forward or "")
            stop = _default_end(text, p)
            if stop is not None:
                return text[i:j], forward, text[p:stop], _rest(text, stop)
    return None


def _skip_space(text: str, at: int) -> int:
    while at < len(text) and text[at].isspace():
        at += 1
    return at


def _may_end(text: str, at: int) -> bool:
    r"""Whether `(?:\s+|$)` matches at `at`."""
    return at == len(text) or text[at].isspace()


def _rest(text: str, at: int) -> str:
    r"""`(?:\s+|$)(.*)` from `at`: the whitespace skipped, then the text up to a newline."""
    start = _skip_space(text, at)
    newline = text.find("\n", start)
    return text[start:] if newline < 0 else text[start:newline]


def _default_end(text: str, p: int) -> int | None:
    """Where DEFAULT ends when the match can go on after it (the first such, in regex order)."""
    for opener, closer in (("${", "}"), ("$(", ")")):
        if text.startswith(opener, p):
            for stop in _lazy_closes(text, p + 2, closer):
                if _may_end(text, stop):
                    return stop
    stop = _run_of_units(text, p, {})
    if stop is not None:
        return stop
    return p if _may_end(text, p) else None


def _lazy_closes(text: str, at: int, closer: str) -> list[int]:
    """The ends of `.*?` + closer from `at`, shortest first (`.` does not match a newline)."""
    ends = []
    while at < len(text) and text[at] != "\n":
        if text[at] == closer:
            ends.append(at + 1)
        at += 1
    return ends


def _run_of_units(text: str, p: int, failed: dict[int, bool]) -> int | None:
    r"""`(?:'.*?'|".*?"|[^\s'"]+)+` from `p`, greedy, with the regex engine's backtracking order;
    `failed` remembers the positions from which no way on exists."""
    if p in failed:
        return None
    candidates: list[int] = []
    if p < len(text) and text[p] in "'\"":
        candidates = _lazy_closes(text, p + 1, text[p])
    else:
        run = p
        while run < len(text) and not (text[run].isspace() or text[run] in "'\""):
            run += 1
        candidates = list(range(run, p, -1))   # greedy: longest first
    for stop in candidates:
        further = _run_of_units(text, stop, failed)
        if further is not None:
            return further
        if _may_end(text, stop):
            return stop
    failed[p] = True
    return None
