"""Unit tests for xacrokit.locate: positions of attribute values, attribute names and text spans."""

from __future__ import annotations

import pytest

from xacrokit.dom import Comment, Element, Text
from xacrokit.loader import parse_source
from xacrokit.locate import (attribute_name_position, attribute_position, attribute_value_span,
                             expression_position, raw_offset, tag_end, text_position)
from xacrokit.source import Pos, SourceFile


def first_element(text: str, path: str = "t.xacro") -> Element:
    """The first child element of the parsed document's root."""
    return parse_source(SourceFile(path, text)).root.elements()[0]


def where(pos: Pos | None) -> tuple[int, int, int | None]:
    assert pos is not None
    return pos.line, pos.col, pos.end


# -- tag_end ---------------------------------------------------------------------------------------

def test_tag_end_finds_closing_bracket() -> None:
    text = '<a b="1"/>rest'
    assert tag_end(text, 0) == text.index(">")


@pytest.mark.parametrize("text", ['<a b="x>y" c="1">', "<a b='x>y' c='1'>", "<a b='\">' c=\"'>\">"])
def test_tag_end_skips_quoted_brackets(text: str) -> None:
    """A '>' inside either kind of quotes does not close the tag."""
    assert tag_end(text, 0) == len(text) - 1


def test_tag_end_starts_at_offset() -> None:
    text = "<r><a x='>'/></r>"
    assert tag_end(text, 3) == text.index("/>") + 1


def test_tag_end_unclosed_is_text_length() -> None:
    assert tag_end('<a b="1"', 0) == 8


# -- raw_offset ------------------------------------------------------------------------------------

@pytest.mark.parametrize("raw, decoded, expected", [
    ("abc", 0, 0),
    ("abc", 2, 2),
    ("&amp;b", 1, 5),          # '&' decoded from '&amp;'
    ("a&lt;&gt;b", 3, 9),
    ("&#65;x", 1, 5),
    ("&#x42;x", 1, 6),
    ("&quot;${x}", 1, 6),
    ("ab", 5, 2),              # past the end: the raw length
])
def test_raw_offset_counts_entities_as_one(raw: str, decoded: int, expected: int) -> None:
    assert raw_offset(raw, decoded) == expected


def test_raw_offset_lone_ampersand_is_one_char() -> None:
    assert raw_offset("a & b", 3) == 3


# -- attribute_value_span --------------------------------------------------------------------------

def test_attribute_value_span_double_and_single_quotes() -> None:
    text = "<r>\n  <a x=\"one\" y = 'two'/>\n</r>"
    element = first_element(text)
    source = element.pos.file
    start, end = attribute_value_span(source, element.pos, "x")
    assert text[start:end] == "one"
    start, end = attribute_value_span(source, element.pos, "y")
    assert text[start:end] == "two"


def test_attribute_value_span_missing_attribute() -> None:
    element = first_element('<r><a x="1"/><b y="2"/></r>')
    assert attribute_value_span(element.pos.file, element.pos, "y") is None   # only in <b>


def test_attribute_value_span_needs_whitespace_before_name() -> None:
    """`name` is not found inside `xname` or `xacro:name`."""
    text = '<r xmlns:xacro="urn:x"><a xname="1" xacro:name="2" name="3"/></r>'
    element = first_element(text)
    start, end = attribute_value_span(element.pos.file, element.pos, "name")
    assert text[start:end] == "3"


def test_attribute_value_span_prefixed_name() -> None:
    text = '<r xmlns:xacro="urn:x"><xacro:element xacro:name="${n}"/></r>'
    element = first_element(text)
    start, end = attribute_value_span(element.pos.file, element.pos, "xacro:name")
    assert text[start:end] == "${n}"


def test_attribute_value_span_on_a_later_line() -> None:
    text = '<r>\n  <a\n     x="v1"\n\tname="v2"/>\n</r>'
    element = first_element(text)
    start, end = attribute_value_span(element.pos.file, element.pos, "name")
    assert text[start:end] == "v2"


def test_attribute_value_span_not_fooled_by_quoted_text() -> None:
    text = "<r><a doc=' name=\"q\"' name='real'/></r>"
    element = first_element(text)
    start, end = attribute_value_span(element.pos.file, element.pos, "name")
    assert text[start:end] == "real"


# -- attribute_name_position -----------------------------------------------------------------------

def test_attribute_name_position_spans_the_name() -> None:
    element = first_element('<r>\n  <a first="1" second = "2"/>\n</r>')
    assert where(attribute_name_position(element.pos.file, element.pos, "second")) == (2, 16, 21)
    assert where(attribute_name_position(element.pos.file, element.pos, "first")) == (2, 6, 10)


def test_attribute_name_position_one_letter_name_has_no_end() -> None:
    element = first_element('<r><a b="1"/></r>')
    assert where(attribute_name_position(element.pos.file, element.pos, "b")) == (1, 7, None)


def test_attribute_name_position_missing() -> None:
    element = first_element('<r><a b="1"/></r>')
    assert attribute_name_position(element.pos.file, element.pos, "c") is None


# -- attribute_position ----------------------------------------------------------------------------

def test_attribute_position_whole_value() -> None:
    """Without a span the position covers the value, from its first to its last character."""
    element = first_element('<r>\n  <link name="${foo}"/>\n</r>')
    assert where(attribute_position(element, "name")) == (2, 15, 20)


def test_attribute_position_span_inside_value() -> None:
    element = first_element('<r>\n  <link name="a ${foo} b"/>\n</r>')
    # the span (2, 6) is '${foo}' in the decoded value
    assert where(attribute_position(element, "name", (2, 6))) == (2, 17, 22)


def test_attribute_position_span_after_entities() -> None:
    """Entities in the raw value are one character of the decoded value."""
    element = first_element('<r><a v="&lt;&gt;${x}"/></r>')
    text = element.pos.file.text
    pos = attribute_position(element, "v", (2, 4))
    assert where(pos) == (1, text.index("${x}") + 1, text.index("${x}") + 4)


def test_attribute_position_span_without_length() -> None:
    element = first_element('<r><a v="abc${x}"/></r>')
    for length in (None, 0):
        assert where(attribute_position(element, "v", (3, length))) == (1, 13, None)


def test_attribute_position_empty_value() -> None:
    """An empty value is pointed at (its closing quote), with no span."""
    element = first_element('<r><a v=""/></r>')
    assert where(attribute_position(element, "v")) == (1, 10, None)


def test_attribute_position_multiline_value_ends_at_line_end() -> None:
    """A span that runs onto the next line is underlined to the end of its first line."""
    text = '<r><a v="one\ntwo"/></r>'
    element = first_element(text)
    assert where(attribute_position(element, "v")) == (1, 10, len("<r><a v=\"one"))


def test_attribute_position_fallbacks() -> None:
    """No attribute (or not written there): the element's position; no position: None."""
    element = first_element('<r>\n  <a v="1"/>\n</r>')
    assert attribute_position(element, None) is element.pos
    assert attribute_position(element, "missing") is element.pos
    assert attribute_position(Element("a"), "v") is None
    bare = Element("a", {"v": "1"}, pos=Pos(None, 3, 4))
    assert attribute_position(bare, "v") is bare.pos


def test_attribute_position_not_fooled_by_quoted_text() -> None:
    text = "<r>\n  <link doc=' name=\"q\"' name='${nope}'/>\n</r>"
    element = first_element(text)
    assert where(attribute_position(element, "name")) == (2, 31, 37)


# -- text_position ---------------------------------------------------------------------------------

def test_text_position_finds_needle_before_text_end() -> None:
    """A text node's pos is where it ends; the failing snippet is found just before it."""
    text = "<r>\n  <a>text ${1/0} more</a>\n</r>"
    node = first_element(text).children[0]
    assert isinstance(node, Text)
    assert where(text_position(node, (5, 6), "${1/0}")) == (2, 11, 16)


def test_text_position_picks_the_last_occurrence() -> None:
    """With the same snippet twice, the one nearest the end of the text (the failing one,
    when the first evaluated fine) is the one found by rfind."""
    text = "<r>${x} and ${x}</r>"
    node = parse_source(SourceFile("t", text)).root.children[0]
    assert where(text_position(node, None, "${x}")) == (1, 13, 16)


def test_text_position_multiline_text() -> None:
    text = "<r>\n  <a>\n  ${1/0}\n  </a>\n</r>"
    node = first_element(text).children[0]
    assert where(text_position(node, (3, 6), "${1/0}")) == (3, 3, 8)


def test_text_position_estimates_from_length_without_needle() -> None:
    """Without a needle the start is the end minus the text's length, plus the span offset."""
    source = SourceFile("t", "<r>abc${x}</r>")
    node = Text("abc${x}", Pos(source, 1, 11))   # ends where '</r>' starts
    assert where(text_position(node, (3, 4))) == (1, 7, 10)
    assert where(text_position(node)) == (1, 4, None)


def test_text_position_needle_not_found_falls_back() -> None:
    source = SourceFile("t", "<r>abc${x}</r>")
    node = Text("abc${x}", Pos(source, 1, 11))
    assert where(text_position(node, (3, 4), "${nothere}")) == (1, 7, 10)


def test_text_position_without_source() -> None:
    assert text_position(Text("x")) is None
    node = Text("x", Pos(None, 2, 2))
    assert text_position(node, (0, 1), "x") is node.pos


def test_text_position_of_comment() -> None:
    text = "<r>\n<!-- first -->\n<!-- val ${nope} -->\n</r>"
    comments = [c for c in parse_source(SourceFile("t", text)).root.children
                if isinstance(c, Comment)]
    node = comments[1]
    assert where(text_position(node, (5, 7), "${nope}")) == (3, 10, 16)


# -- expression_position: where a warned-about expression is written ---------------------------

@pytest.mark.parametrize("text, line, col, expected", [
    # in the tag at pos (an element's position)
    ('<r>\n  <link name="a${x is 1}" b="${x is 1}"/>\n</r>', 2, 3, (2, 16, 24)),
    # a text's position is where it ends: here, the '<' of `</b>`; it is just before
    ('<r><a>${x is 1}</a><b>${x is 1}</b></r>', 1, 32, (1, 23, 31)),
    # a property defined earlier
    ('<r>\n<p value="${x is 1}"/>\n<link name="${v}"/>\n</r>', 3, 1, (2, 11, 19)),
    # defined later in the file
    ('<r>\n<link name="${v}"/>\n<p value="${x is 1}"/>\n</r>', 2, 1, (3, 11, 19)),
])
def test_expression_position_finds_where_it_is_written(text: str, line: int, col: int,
                                                        expected: tuple[int, int, int]) -> None:
    source = SourceFile("t", text)
    assert where(expression_position(Pos(source, line, col), "${x is 1}")) == expected


def test_expression_position_not_in_the_file_is_pos() -> None:
    source = SourceFile("t", '<r><link name="${v}"/></r>')
    pos = Pos(source, 1, 4)
    assert expression_position(pos, "${1 is 1}") is pos
    assert expression_position(None, "${1 is 1}") is None
    unfiled = Pos(None, 1, 1)
    assert expression_position(unfiled, "${1 is 1}") is unfiled


def test_expression_position_looks_only_within_its_window() -> None:
    """Each search is bounded (a hostile file's huge tags and texts cost no more)."""
    from xacrokit.locate import SEARCH_WINDOW
    far = "x" * SEARCH_WINDOW
    source = SourceFile("t", f'<r>\n<p v="${{1 is 1}}"/><!--{far}-->\n<u/>\n</r>')
    use = Pos(source, 3, 1)
    assert expression_position(use, "${1 is 1}") is use
    huge = SourceFile("t", f'<r>\n<a pad="{far}" v="${{1 is 1}}"/>\n</r>')
    tag = Pos(huge, 2, 1)
    assert expression_position(tag, "${1 is 1}") is tag
    near = SourceFile("t", f'<r>\n<a pad="{far[:100]}" v="${{1 is 1}}"/>\n</r>')
    assert where(expression_position(Pos(near, 2, 1), "${1 is 1}"))[:2] == (2, 114)
