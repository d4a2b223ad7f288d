"""Positions inside the source text: where an attribute value, or a span of it, or of a text, is.

Elements know where they start; the rest is recovered lazily, only when a message needs it.
"""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any

from .dom import COMMENT
from .source import Pos, SourceFile

ENTITY = r"&(#[0-9]+|#x[0-9a-fA-F]+|[A-Za-z_][\w.-]*);"   # compiled when a message needs it


def tag_end(text: str, start: int) -> int:
    """The offset of the '>' that closes the tag starting at `start` (quoted '>' skipped)."""
    quote = None
    for index in range(start, len(text)):
        char = text[index]
        if quote:
            if char == quote:
                quote = None
        elif char == '"' or char == "'":
            quote = char
        elif char == ">":
            return index
    return len(text)


def raw_offset(raw: str, decoded_offset: int) -> int:
    """The offset in raw XML text of a character offset in its decoded value (entities are 1 char)."""
    import re
    entity = re.compile(ENTITY)
    decoded = 0
    index = 0
    while index < len(raw) and decoded < decoded_offset:
        match = entity.match(raw, index) if raw[index] == "&" else None
        index = match.end() if match else index + 1
        decoded += 1
    return index


def _tag_attributes(text: str, start: int, end: int) -> dict[str, tuple[int, int, int, int]]:
    """The attributes of the start tag text[start:end]: name -> (name start, name end, value
    start, value end), read as XML does, so a name inside another attribute's value is not one."""
    found: dict[str, tuple[int, int, int, int]] = {}
    index = start + 1
    while index < end and not text[index].isspace() and text[index] not in "/>":
        index += 1   # the tag name
    while index < end:
        while index < end and text[index].isspace():
            index += 1
        name_start = index
        while index < end and not text[index].isspace() and text[index] not in "=/>":
            index += 1
        name_end = index
        while index < end and text[index].isspace():
            index += 1
        if name_end == name_start or index >= end or text[index] != "=":
            index = max(index, name_end) + 1
            continue
        index += 1
        while index < end and text[index].isspace():
            index += 1
        if index >= end or text[index] not in "\"'":
            continue
        quote = text[index]
        value_end = text.find(quote, index + 1, end + 1)
        value_end = value_end if value_end >= 0 else end
        found.setdefault(text[name_start:name_end], (name_start, name_end, index + 1, value_end))
        index = value_end + 1
    return found


def attribute_value_span(source: SourceFile, element_pos: Pos, name: str) -> tuple[int, int] | None:
    """Start and end offsets of attribute `name`'s raw value in the start tag at `element_pos`."""
    start = source.offset(element_pos.line, element_pos.col)
    found = _tag_attributes(source.text, start, tag_end(source.text, start)).get(name)
    return (found[2], found[3]) if found else None


def attribute_name_position(source: SourceFile, element_pos: Pos, name: str) -> Pos | None:
    """Where the name of attribute `name` is written in the start tag at `element_pos`."""
    start = source.offset(element_pos.line, element_pos.col)
    found = _tag_attributes(source.text, start, tag_end(source.text, start)).get(name)
    return _span(source, found[0], found[1] - 1) if found else None


def attribute_position(node: Any, attribute: str | None,
                       span: tuple[int, int | None] | None = None) -> Pos | None:
    """Where attribute `attribute` of element `node` is; with `span`, that part of its value.

    Without a span the position covers the whole value, so the caret underlines it.
    """
    pos = node.pos
    if pos is None or pos.file is None or attribute is None:
        return pos
    source = pos.file
    found = attribute_value_span(source, pos, attribute)
    if found is None:
        return pos
    value_start, value_end = found
    raw = source.text[value_start:value_end]
    if span is None:
        begin, finish = value_start, value_end - 1
    else:
        offset, length = span
        begin = value_start + raw_offset(raw, offset)
        finish = value_start + raw_offset(raw, offset + length) - 1 if length else begin
    return _span(source, begin, finish)


def text_position(node: Any, span: tuple[int, int | None] | None = None,
                  needle: str | None = None) -> Pos | None:
    """Where a span of a text or comment node is.

    expat reports where a text ends; the start is found by looking for `needle` (the failing
    expression, as written) just before that point, else estimated from the text's length.
    """
    pos = node.pos
    if pos is None or pos.file is None:
        return pos
    source = pos.file
    data = getattr(node, "data", "")
    if getattr(node, "kind", None) == COMMENT:
        # a comment's position is where it starts ('<!--'), not where it ends
        first = source.offset(pos.line, pos.col) + 4
        if needle:
            at = source.text.find(needle, first, first + 4 * len(data) + 64)
            if at >= 0:
                return _span(source, at, at + len(needle) - 1)
        offset, length = span if span is not None else (0, None)
        begin = first + offset
        return _span(source, min(begin, len(source.text)),
                     min(begin + length - 1, len(source.text)) if length else None)
    end = source.offset(pos.line, pos.col)
    if needle:
        window_start = max(0, end - 4 * len(data) - 64)
        at = source.text.rfind(needle, window_start, end + len(needle))
        if at >= 0:
            return _span(source, at, at + len(needle) - 1)
    offset, length = span if span is not None else (0, None)
    begin = max(0, end - len(data)) + offset
    return _span(source, min(begin, len(source.text)),
                 min(begin + length - 1, len(source.text)) if length else None)


# how far expression_position looks from where it starts (a hostile file's huge tags and texts
# cost no more than this per search)
SEARCH_WINDOW = 64 * 1024


def expression_position(pos: Pos | None, written: str) -> Pos | None:
    """Where the expression `written` (as in the file, `${...}`) is, near `pos`: in the tag
    that starts there (an element's position), else the nearest before it (a text's position
    is where it ends; a property's value is defined earlier), else the nearest after it, each
    within SEARCH_WINDOW characters; `pos` itself when it is not found so (entities in the
    file's text, another file, too far)."""
    if pos is None or pos.file is None:
        return pos
    source = pos.file
    text = source.text
    at = source.offset(pos.line, pos.col)
    found = -1
    if text.startswith("<", at):
        window = text[at: at + SEARCH_WINDOW]
        found = window.find(written, 0, tag_end(window, 0))
        found = found + at if found >= 0 else -1
    if found < 0:
        found = text.rfind(written, max(0, at - SEARCH_WINDOW), at)
    if found < 0:
        found = text.find(written, at, at + SEARCH_WINDOW)
    if found < 0:
        return pos
    return _span(source, found, found + len(written) - 1)


def _span(source: SourceFile, begin: int, finish: int | None) -> Pos:
    line, col = source.position(begin)
    end = None
    if finish is not None and finish > begin:
        end_line, end_col = source.position(finish)
        end = end_col if end_line == line else len(source.line_text(line))
    return Pos(source, line, col, end)
