"""Macro definitions: the parameter-list syntax (`a b:=1 c:=^|2 *blk **blks`) and the Macro record."""

from __future__ import annotations

import sys

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

from .dom import ELEMENT, Element
from .memo import memoised
from .source import Pos

class Macro:
    """A macro: its body element, parameter names in order and their (forward, default) specs."""

    __slots__ = ("name", "body", "params", "defaults", "pos", "history", "may_define")

    def __init__(self, name: str) -> None:
        self.name = name
        self.body: Element | None = None
        self.params: list[str] = []
        self.defaults: dict[str, tuple[str | None, str | None]] = {}
        self.pos: Pos | None = None
        self.history: list[str | None] = []   # file of each definition, for reports
        self.may_define = True   # whether expanding the body can define macros (see define)

    def define(self, body: Element, params: str | None, file: str | None) -> None:
        names, defaults = parse_params(params or "")
        self.define_parsed(body, names, defaults, may_define_macros(body), file)

    def define_parsed(self, body: Element, params: list[str], defaults: dict[str, tuple[str | None, str | None]],
                      may_define: bool, file: str | None) -> None:
        """define() with the parameters read already (parse_params, may_define_macros)."""
        self.body = body
        self.pos = body.pos
        self.history.append(file)
        self.params, self.defaults = params, defaults
        self.may_define = may_define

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


# the tags whose expansion can define a macro in the current macro scope: a definition, an
# include, a block (a block property's source may hold definitions) and a computed tag name
_DEFINING = frozenset(("xacro:macro", "xacro:include", "xacro:insert_block", "xacro:element"))


@memoised(4096)
def may_define_macros(body: Element) -> bool:
    """Whether expanding `body` might define macros; a call of a macro whose body cannot
    needs no macro scope of its own (an empty scope changes no lookup).

    Memoised on the element itself: source trees never change, and the parsed trees are
    shared by later runs, which define the same macros again.
    """
    todo = [body]
    while todo:
        for child in todo.pop().children:
            if child.kind == ELEMENT:
                if child.tag in _DEFINING:
                    return True
                todo.append(child)
    return False


@memoised(4096)
def parse_params(text: str) -> tuple[list[str], dict[str, tuple[str | None, str | None]]]:
    """Split a params attribute into names and {name: (forwarded name or None, default or None)}.

    A pure function of the text, so it is memoised: the result is shared, never change it.
    """
    names, defaults = _plain_params(text) or _parse_params(text)
    # interned, as the names in compiled code are: a scope's lookup then finds them by identity
    return ([sys.intern(name) for name in names],
            {sys.intern(name): (sys.intern(forward) if forward is not None else None, default)
             for name, (forward, default) in defaults.items()})


_NOT_PLAIN = "\n'\"$^"   # characters that need the full rule (see below)


def _plain_params(text: str) -> tuple[list[str], dict[str, tuple[str | None, str | None]]] | None:
    """The common case, read word by word: one line of names and `name:=value`/`name=value`
    with plain values (no quotes, ${}, $() or ^). None when the full rule is needed, also for
    a word that ends with '=' or starts with ':' or '=' (those take the next word along)."""
    for char in _NOT_PLAIN:
        if char in text:
            return None
    names: list[str] = []
    defaults: dict[str, tuple[str | None, str | None]] = {}
    for word in text.split():
        equals = word.find("=")
        if equals < 0:
            names.append(word)
            continue
        colon = word.find(":")
        if word[0] in ":=" or word[-1] == "=":
            return None
        if 0 <= colon < equals and colon + 1 != equals:
            names.append(word)   # 'a:b=1' is no `name:=`: the rule takes the whole word
            continue
        name = word[:colon] if colon + 1 == equals else word[:equals]
        names.append(name)
        defaults[name] = (None, word[equals + 1:])
    return names, defaults


def _parse_params(text: str) -> tuple[list[str], dict[str, tuple[str | None, str | None]]]:
    names: list[str] = []
    defaults: dict[str, tuple[str | None, str | None]] = {}
    # the text still to read is text[start:end] (each parameter's match leaves the rest of its
    # line); positions stay those of `text`, so the matcher's memo serves every parameter
    start, end = 0, len(text)
    memo: dict[Any, Any] = {}
    while _skip_space(text, start, end) < end:
        name, spec, start, end = _next_param(text, start, end, memo)
        names.append(name)
        if spec is not None:
            defaults[name] = spec
    return names, defaults


def _next_param(text: str, start: int, end: int, memo: dict[Any, Any]
                ) -> tuple[str, tuple[str | None, str | None] | None, int, int]:
    match = _match_param(text, start, end, memo)
    if match:
        name, forward, default, rest_start, rest_end = match
        return name, (name if forward else None, default or None), rest_start, rest_end
    # `text.lstrip().split(None, 1)`: the first word, then the rest after the spaces following it
    i = _skip_space(text, start, end)
    j = i
    while j < end and not text[j].isspace():
        j += 1
    return text[i:j], None, _skip_space(text, j, end), end


# One parameter with a default is, as a regular expression (xacro 2.1.1's rule):
#   ^\s*([^\s:=]+?)\s*:?=\s*(\^\|?)?(DEFAULT)(?:\s+|$)(.*)
#   DEFAULT = \$\{.*?\}|\$\(.*?\)|(?:'.*?'|".*?"|[^\s'"]+)+|
# i.e. name, ':=' or '=', optional '^' or '^|', then a ${…} or $(…) or a run of quoted strings
# and other non-space characters, then the rest (up to a newline). It is matched by hand, with
# the answer a backtracking regex engine gives (tests/unit/test_macros.py checks it against the
# expression itself), for two reasons: importing `re` is a noticeable part of a small run, and
# the engine backtracks exponentially on a long run of characters that cannot end (a hostile
# params="a:=xxxx…'" hangs it); here every position is looked at a bounded number of times.

def match_param_with_default(text: str) -> tuple[str, str | None, str, str] | None:
    """(name, '^' or '^|' or None, default, rest) as the expression above matches, or None."""
    match = _match_param(text, 0, len(text), {})
    if match is None:
        return None
    name, forward, default, rest_start, rest_end = match
    return name, forward, default, text[rest_start:rest_end]


def _match_param(text: str, start: int, end: int, memo: dict[Any, Any]
                 ) -> tuple[str, str | None, str, int, int] | None:
    """The expression above on text[start:end]: (name, forward, default, where the rest starts
    and ends), or None. `end` is len(text) or the position of a newline."""
    i = _skip_space(text, start, end)
    j = i
    while j < end and not (text[j].isspace() or text[j] in ":="):
        j += 1
    if j == i:
        return None
    k = _skip_space(text, j, end)
    if text.startswith(":=", k, end):
        after_equals = k + 2
    elif text.startswith("=", k, end):
        after_equals = k + 1
    else:
        return None
    for p0 in range(_skip_space(text, after_equals, end), after_equals - 1, -1):   # \s* gives back
        forwards = ["^|"] if text.startswith("^|", p0, end) else []
        forwards += ["^", None] if text.startswith("^", p0, end) else [None]
        for forward in forwards:
            p = p0 + len(forward or "")
            stop = _default_end(text, p, end, memo)
            if stop is not None:
                rest_start = _skip_space(text, stop, end)
                newline = text.find("\n", rest_start, end)
                return text[i:j], forward, text[p:stop], rest_start, end if newline < 0 else newline
    return None


def _skip_space(text: str, at: int, end: int) -> int:
    while at < end and text[at].isspace():
        at += 1
    return at


def _may_end(text: str, at: int, end: int) -> bool:
    r"""Whether `(?:\s+|$)` matches at `at`."""
    return at >= end or text[at].isspace()


def _line_end(text: str, at: int, end: int) -> int:
    """Where `.` stops matching: the next newline, or the end."""
    newline = text.find("\n", at, end)
    return end if newline < 0 else newline


def _default_end(text: str, p: int, end: int, memo: dict[Any, Any]) -> int | None:
    """Where DEFAULT ends when the match can go on after it (the first such, in regex order)."""
    for opener, closer in (("${", "}"), ("$(", ")")):
        if text.startswith(opener, p, end):
            stop = _first_close(text, p + 2, end, closer, memo)
            if stop is not None:
                return stop
    stop = _run_of_units(text, p, end, memo)
    if stop is not None:
        return stop
    return p if _may_end(text, p, end) else None


def _first_close(text: str, at: int, end: int, closer: str, memo: dict[Any, Any]) -> int | None:
    r"""`.*?` + closer from `at`, the nearest closer followed by `(?:\s+|$)`: the position after
    it, or None. Each closer's answer is remembered, so a line full of closers that lead nowhere
    is walked once, not once per opening."""
    key = ("end", closer, at)
    if key in memo:
        return memo[key]
    limit = _line_end(text, at, end)
    seen = [key]
    result = None
    close = text.find(closer, at, limit)
    while close >= 0:
        known = ("end", closer, close)
        if known in memo:
            result = memo[known]
            break
        seen.append(known)
        if _may_end(text, close + 1, end):
            result = close + 1
            break
        close = text.find(closer, close + 1, limit)
    for item in seen:
        memo[item] = result
    return result


def _run_of_units(text: str, p: int, end: int, memo: dict[Any, Any]) -> int | None:
    r"""`(?:'.*?'|".*?"|[^\s'"]+)+` from `p`: where the first way through that can end there
    (in the regex engine's backtracking order) ends, or None.

    The engine's depth-first search, with an explicit stack (one entry per unit on the way) and
    two shortcuts that keep it linear, where the engine is exponential on a long run that cannot
    end:
    - a run of plain characters is only tried whole: a shorter one ends inside the run (not at
      a space), and whatever follows it starts with the rest of the same run, ending where the
      whole one ends;
    - the answer from every position is remembered ("unit", position), and so is, for a quote,
      the first closing quote from a position on that leads somewhere ("quote", char, position).
    """
    stack: list[list[Any]] = []   # [opening position, quote char or None, closers tried]
    at = p
    while True:
        # descend: start a unit at `at`, or know what starting there gives
        if ("unit", at) in memo:
            result = memo[("unit", at)]
        elif at < end and text[at] in "'\"":
            quote = text[at]
            if ("quote", quote, at + 1) in memo:
                result = memo[("quote", quote, at + 1)]
                memo[("unit", at)] = result
            else:
                close = text.find(quote, at + 1, _line_end(text, at + 1, end))
                if close >= 0:
                    stack.append([at, quote, [at + 1, close]])
                    at = close + 1
                    if at < end and not text[at].isspace():
                        continue
                    result = None   # nothing starts here: the unit's end decides (below)
                else:
                    result = None
                    memo[("unit", at)] = None
                    memo[("quote", quote, at + 1)] = None
        else:
            run = at
            while run < end and not (text[run].isspace() or text[run] in "'\""):
                run += 1
            if run > at:
                stack.append([at, None, None])
                at = run
                if at < end and not text[at].isspace():
                    continue
            else:
                memo[("unit", at)] = None
            result = None
        # ascend: `result` is what more units from `at` give; the unit ending at `at` was the
        # top entry's
        while True:
            if not stack:
                return result
            start, quote, tried = stack[-1]
            outcome = result if result is not None else (at if _may_end(text, at, end) else None)
            if quote is not None and outcome is None:
                # this closing quote leads nowhere: the next one (lazy `.*?` going on)
                close = text.find(quote, tried[-1] + 1, _line_end(text, tried[-1] + 1, end))
                if close >= 0:
                    tried.append(close)
                    if ("quote", quote, close) in memo:
                        outcome = memo[("quote", quote, close)]
                    else:
                        at, result = close + 1, None
                        if at < end and not text[at].isspace():
                            break   # descend from after this closing quote
                        continue
            stack.pop()
            memo[("unit", start)] = outcome
            if quote is not None:
                for position in tried:
                    memo[("quote", quote, position)] = outcome
            result, at = outcome, start
