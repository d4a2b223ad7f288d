"""Macro definitions: the parameter-list syntax (`a b:=1 c:=^|2 *blk **blks`) and the Macro record."""

from __future__ import annotations

import re

from .dom import Element
from .source import Pos

# One parameter with a default: name, ':=' or '=', optional '^' or '^|', then a default that is a
# ${…} or $(…) or a run of quoted strings and non-space characters, then the rest.
_DEFAULT = r"""\$\{.*?\}|\$\(.*?\)|(?:'.*?'|\".*?\"|[^\s'\"]+)+|"""
_PARAM_WITH_DEFAULT = re.compile(r"^\s*([^\s:=]+?)\s*:?=\s*(\^\|?)?(" + _DEFAULT + r")(?:\s+|$)(.*)")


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
    match = _PARAM_WITH_DEFAULT.match(text)
    if match:
        name, forward, default, rest = match.groups()
        return name, (name if forward else None, default or None), rest
    words = text.lstrip().split(None, 1)
    return words[0], None, words[1] if len(words) > 1 else ""
