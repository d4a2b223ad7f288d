"""Plain block YAML (what robot config files hold) read without importing PyYAML; NOT_PLAIN when unsure.

Importing PyYAML costs about 20 ms (its reader and resolver compile big regular expressions),
more than a whole small expansion. Robot configuration files are almost always indented
mappings and lists of simple scalars, so this reader takes exactly those and gives the values
PyYAML's SafeLoader would give (YAML 1.1 typing, xacro's unit tags). Anything it is not sure
about (anchors, block scalars, multi-line values, escapes, unusual numbers, flow mappings, tabs,
non-ASCII text, errors) makes it answer NOT_PLAIN, and the caller hands the text to PyYAML,
which then also words any error.
"""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

NOT_PLAIN = object()   # the answer when the text needs PyYAML

_TRUE = frozenset(("yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"))
_FALSE = frozenset(("no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"))
_NULL = frozenset(("", "~", "null", "Null", "NULL"))
_NUMBER_START = "-+0123456789."
# a plain scalar starting with one of these is an indicator, a merge key or a value key
_INDICATORS = "?:,[]{}#&*!|>'\"%@`<="
# what a key may be made of (with str.strip, checked in C): no quoting or spaces to worry about
_KEY_CHARS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./"
_ANCHOR_CHARS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-"


class _NotPlain(Exception):
    pass


def read_plain(text: str, units: dict[str, float], evaluate_unit: Callable[[str], Any]) -> Any:
    """The document's value, or NOT_PLAIN.

    `units` maps a tag (`!degrees`) to its factor; a tagged value is
    `float(evaluate_unit(text)) * factor`, as xacro's constructors compute it.
    """
    try:
        lines = _lines(text)
        reader = _Reader(lines, units, evaluate_unit)
        value = reader.block(0)
        if reader.at != len(lines):
            raise _NotPlain
        return value
    except _NotPlain:
        return NOT_PLAIN


def _lines(text: str) -> list[tuple[int, str]]:
    """(indent, content) of each line that is not blank or a comment."""
    flat = text.replace("\n", " ")
    if not flat or min(flat) < " " or max(flat) > "~":
        raise _NotPlain   # tabs, control characters, non-ASCII: PyYAML's rules
    lines: list[tuple[int, str]] = []
    for line in text.split("\n"):
        content = line.strip(" ")
        if not content or content[0] == "#":
            continue
        lines.append((len(line) - len(line.lstrip(" ")), content))
    if lines and lines[0] == (0, "---"):   # an explicit start of the (only) document
        del lines[0]
    if not lines or lines[0][0] != 0:
        raise _NotPlain
    return lines


def _is_item(content: str) -> bool:
    return content == "-" or content.startswith("- ")


def _is_entry(content: str) -> bool:
    """Whether a line (or what follows `- `) is `key:` or `key: value`."""
    colon = content.find(":")
    return (colon > 0 and not content[:colon].strip(_KEY_CHARS)
            and (colon + 1 == len(content) or content[colon + 1] == " "))


class _Reader:
    def __init__(self, lines: list[tuple[int, str]], units: dict[str, float],
                 evaluate_unit: Callable[[str], Any]) -> None:
        self.lines = lines
        self.at = 0
        self.units = units
        self.evaluate_unit = evaluate_unit
        self.anchors: dict[str, Any] = {}   # complete values, for aliases
        self.opened: set[str] = set()       # every anchor name seen so far

    def block(self, indent: int) -> Any:
        """The mapping or sequence whose first line (the current one) is at `indent`."""
        if _is_item(self.lines[self.at][1]):
            return self.sequence(indent)
        return self.mapping(indent)

    def mapping(self, indent: int) -> dict[Any, Any]:
        lines = self.lines
        result: dict[Any, Any] = {}
        while self.at < len(lines):
            at, content = lines[self.at]
            if at < indent or (at == indent and _is_item(content)):
                break
            if at > indent:
                raise _NotPlain
            if not _is_entry(content):
                raise _NotPlain
            colon = content.find(":")
            key = _resolve(content[:colon])
            rest = content[colon + 1:]
            self.at += 1
            result[key] = self.value(rest.lstrip(" "), indent, in_mapping=True)
        return result

    def sequence(self, indent: int) -> list[Any]:
        lines = self.lines
        result: list[Any] = []
        while self.at < len(lines):
            at, content = lines[self.at]
            if at < indent or (at == indent and not _is_item(content)):
                break
            if at > indent:
                raise _NotPlain
            rest = content[1:].lstrip(" ")
            if _is_item(rest):
                raise _NotPlain   # a compact nested sequence
            if _is_entry(rest):
                # `- key: value`: a mapping whose lines are indented like `key`
                inner = indent + len(content) - len(rest)
                self.lines[self.at] = (inner, rest)
                result.append(self.mapping(inner))
                continue
            self.at += 1
            result.append(self.value(rest, indent, in_mapping=False))
        return result

    def value(self, rest: str, indent: int, in_mapping: bool) -> Any:
        """What follows `key:` or `-` (spaces dropped): the value, maybe anchored or an alias."""
        if not rest or rest[0] == "#":
            return self.nested(indent, in_mapping)
        if rest[0] == "&":
            name, _, after = rest[1:].partition(" ")
            if not name or name.strip(_ANCHOR_CHARS) or name in self.opened:
                raise _NotPlain   # PyYAML refuses a second anchor of the same name
            self.opened.add(name)
            after = after.lstrip(" ")
            if after and after[0] in "&*":
                raise _NotPlain
            value = self.value(after, indent, in_mapping)
            self.anchors[name] = value   # only once complete: an alias inside it is PyYAML's
            return value
        if rest[0] == "*":
            name = _plain(rest[1:])
            if name not in self.anchors:
                raise _NotPlain
            self.ends_here(indent)
            return self.anchors[name]   # the same object, as PyYAML gives it
        return self.inline(rest, indent)

    def nested(self, indent: int, in_mapping: bool) -> Any:
        """The value of `key:` or `-` with nothing after it: a deeper block, or null.

        A mapping's value may also be a sequence at the key's own indent.
        """
        if self.at < len(self.lines):
            at, content = self.lines[self.at]
            if at > indent:
                return self.block(at)
            if at == indent and in_mapping and _is_item(content):
                return self.sequence(indent)
        return None

    def inline(self, text: str, indent: int) -> Any:
        """A value written after `key: ` or `- ` on the same line."""
        self.ends_here(indent)
        first = text[0]
        if first == "'":
            return _single_quoted(text)
        if first == '"':
            return _double_quoted(text)
        if first == "[":
            return _flow_sequence(text)
        if first == "!":
            return self.tagged(text)
        return _resolve(_plain(text))

    def ends_here(self, indent: int) -> None:
        """A value on the line of its key must not go on over the next, deeper lines."""
        if self.at < len(self.lines) and self.lines[self.at][0] > indent:
            raise _NotPlain   # a multi-line scalar, or a mapping PyYAML refuses

    def tagged(self, text: str) -> float:
        tag, _, rest = text.partition(" ")
        factor = self.units.get(tag)
        rest = rest.lstrip(" ")
        if factor is None or not rest or rest[0] == "#":
            raise _NotPlain
        scalar = _plain(rest)
        if scalar[0] in _INDICATORS or (scalar[0] == "-" and scalar[1:2] in ("", " ")):
            raise _NotPlain
        try:
            return float(self.evaluate_unit(scalar)) * factor
        except Exception:   # noqa: BLE001 - PyYAML evaluates it again and reports it its way
            raise _NotPlain from None


def _plain(text: str) -> str:
    """A plain scalar's text: up to a comment, trailing spaces dropped; no nested mapping."""
    cut = text.find(" #")
    if cut >= 0:
        text = text[:cut]
    text = text.rstrip(" ")
    if ": " in text or text.endswith(":"):
        raise _NotPlain
    return text


def _resolve(text: str) -> Any:
    """A plain scalar's value under YAML 1.1's implicit types (PyYAML's resolver)."""
    if text in _NULL:
        return None
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    first = text[0]
    if first in _NUMBER_START:
        if " " in text and ":" not in text and not text.startswith("- "):
            return text   # no number has a space; a date with a time has ':' ("- x": a list)
        return _number(text)
    if first in _INDICATORS:
        raise _NotPlain
    return text


def _number(text: str) -> int | float | str:
    """A decimal integer, a simple float, or digits with an exponent and no '.' (`1e-4`): no
    YAML 1.1 number, as PyYAML's floats need a '.', so a string. Anything else that starts
    like a number (octal, hex, sexagesimal, underscores, infinities, dates, a signed '.5') is
    left to PyYAML."""
    body = text[1:] if text[0] in "+-" else text
    if body.isdigit() and (body == "0" or body[0] != "0"):
        return int(text)
    mantissa, exponent = body, ""
    for letter in "eE":
        if letter in body:
            mantissa, _, exponent = body.partition(letter)
            break
    digits = exponent[1:] if exponent[:1] in ("+", "-") else exponent
    whole, dot, fraction = mantissa.partition(".")
    if not dot and whole.isdigit() and digits.isdigit():
        return text
    if (not dot or not whole.isdigit() or (fraction and not fraction.isdigit())
            or (exponent and (exponent[0] not in "+-" or not exponent[1:].isdigit()))
            or (not exponent and mantissa != body)):
        raise _NotPlain
    return float(text)


def _after_closing(rest: str) -> None:
    """After a quoted scalar or a flow sequence only a comment may follow."""
    if rest and (rest[0] != " " or (rest.strip(" ") and rest.lstrip(" ")[0] != "#")):
        raise _NotPlain


def _single_quoted(text: str) -> str:
    at = 1
    while True:
        close = text.find("'", at)
        if close < 0:
            raise _NotPlain   # continues on the next line
        if text[close + 1:close + 2] == "'":
            at = close + 2
            continue
        _after_closing(text[close + 1:])
        return text[1:close].replace("''", "'")


def _double_quoted(text: str) -> str:
    close = text.find('"', 1)
    if close < 0 or "\\" in text[:close]:
        raise _NotPlain   # escapes or more lines
    _after_closing(text[close + 1:])
    return text[1:close]


def _flow_sequence(text: str) -> list[Any]:
    close = text.find("]")
    if close < 0:
        raise _NotPlain
    inside = text[1:close]
    _after_closing(text[close + 1:])
    if any(mark in inside for mark in "[]{}#:!&*?"):
        raise _NotPlain
    if not inside.strip(" "):
        return []
    items = [item.strip(" ") for item in inside.split(",")]
    if not all(items):
        raise _NotPlain   # an empty entry or a trailing comma
    return [_flow_item(item) for item in items]


def _flow_item(item: str) -> Any:
    """One entry of a flow sequence: a plain scalar, or a quoted one without a comma in it."""
    first = item[0]
    if first == "'" or first == '"':
        if len(item) < 2 or item[-1] != first:
            raise _NotPlain
        return _single_quoted(item) if first == "'" else _double_quoted(item)
    if "'" in item or '"' in item:
        raise _NotPlain
    return _resolve(item)
