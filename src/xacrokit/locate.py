"""Positions inside the source text: where an attribute value, or a span of it, or of a text, is.

Elements know where they start; the rest is recovered lazily, only when a message needs it.
"""

from __future__ import annotations

import re
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any

from .source import Pos, SourceFile

_ENTITY = re.compile(r"&(#[0-9]+|#x[0-9a-fA-F]+|[A-Za-z_][\w.-]*);")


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
    decoded = 0
    index = 0
    while index < len(raw) and decoded < decoded_offset:
        match = _ENTITY.match(raw, index) if raw[index] == "&" else None
        index = match.end() if match else index + 1
        decoded += 1
    return index


def attribute_value_span(source: SourceFile, element_pos: Pos, name: str) -> tuple[int, int] | None:
    """Start and end offsets of attribute `name`'s raw value in the start tag at `element_pos`."""
    start = source.offset(element_pos.line, element_pos.col)
    end = tag_end(source.text, start)
    found = re.compile(r"\s" + re.escape(name) + r"\s*=\s*([\"'])").search(source.text, start, end)
    if not found:
        return None
    value_start = found.end()
    value_end = source.text.find(found.group(1), value_start, end + 1)
    return value_start, value_end if value_end >= 0 else end


def attribute_name_position(source: SourceFile, element_pos: Pos, name: str) -> Pos | None:
    """Where the name of attribute `name` is written in the start tag at `element_pos`."""
    start = source.offset(element_pos.line, element_pos.col)
    end = tag_end(source.text, start)
    found = re.compile(r"\s(" + re.escape(name) + r")\s*=").search(source.text, start, end)
    if not found:
        return None
    return _span(source, found.start(1), found.end(1) - 1)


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
    end = source.offset(pos.line, pos.col)
    data = getattr(node, "data", "")
    if needle:
        window_start = max(0, end - 4 * len(data) - 64)
        at = source.text.rfind(needle, window_start, end + len(needle))
        if at >= 0:
            return _span(source, at, at + len(needle) - 1)
    offset, length = span if span is not None else (0, None)
    begin = max(0, end - len(data)) + offset
    return _span(source, min(begin, len(source.text)),
                 min(begin + length - 1, len(source.text)) if length else None)


def _span(source: SourceFile, begin: int, finish: int | None) -> Pos:
    line, col = source.position(begin)
    end = None
    if finish is not None and finish > begin:
        end_line, end_col = source.position(finish)
        end = end_col if end_line == line else len(source.line_text(line))
    return Pos(source, line, col, end)
