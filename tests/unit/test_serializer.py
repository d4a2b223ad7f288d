"""Unit tests for xacrokit.serializer: xacro 2.1.1's pretty printer (minidom, CPython 3.11)."""

from __future__ import annotations

import pytest

from xacrokit.dom import CData, Comment, Doctype, Document, Element, Marker, ProcessingInstruction, Text
from xacrokit.serializer import BANNER_RULE, SerializeError, banner, escape, serialize

HEAD = '<?xml version="1.0" ?>\n'


def doc(root: Element, before: list | None = None, after: list | None = None) -> Document:
    """A document with `root` and optional top-level nodes around it."""
    return Document([*(before or []), root, *(after or [])], root)


def body(root: Element) -> str:
    """The serialized document without the XML declaration."""
    text = serialize(doc(root))
    assert text.startswith(HEAD)
    return text[len(HEAD):]


# -- escape() ---------------------------------------------------------------------------------

@pytest.mark.parametrize("data, expected", [
    ("plain", "plain"),
    ("a & b", "a &amp; b"),
    ("a < b > c", "a &lt; b &gt; c"),
    ('say "hi"', "say &quot;hi&quot;"),
    ("it's", "it's"),                      # apostrophes are not escaped
    ("&lt;", "&amp;lt;"),                  # '&' first, so existing references are escaped once
    ("\n\t", "\n\t"),
])
def test_escape(data: str, expected: str) -> None:
    """&, <, " and > are escaped (the same for text and attributes)."""
    assert escape(data) == expected


# -- elements ----------------------------------------------------------------------------------

def test_empty_element_is_self_closing() -> None:
    """An element without children is written as <a/>."""
    assert body(Element("a")) == "<a/>\n"


def test_empty_text_child_gives_start_and_end_tag() -> None:
    """An element whose only child is an empty text node is written <a></a>."""
    assert body(Element("a", {}, [Text("")])) == "<a></a>\n"


@pytest.mark.parametrize("data", ["hello", "  spaced  ", "\n  \n", "line1\nline2", " "])
def test_single_text_child_is_inline(data: str) -> None:
    """A single text child is written on the same line, whitespace kept as is."""
    assert body(Element("a", {}, [Text(data)])) == f"<a>{data}</a>\n"


def test_single_text_child_is_escaped() -> None:
    """Inline text is escaped."""
    assert body(Element("a", {}, [Text("1 < 2 & 3")])) == "<a>1 &lt; 2 &amp; 3</a>\n"


def test_single_marker_child_is_inline() -> None:
    """The shared marker node is a text node: alone it is written inline."""
    assert body(Element("a", {}, [Marker()])) == "<a>\n\n</a>\n"


def test_children_are_indented_and_whitespace_text_skipped() -> None:
    """With several children each goes on its own line; whitespace-only text is dropped."""
    root = Element("r", {}, [Text("\n  "), Element("a"), Text("\n\n  "), Element("b"), Text("")])
    assert body(root) == "<r>\n  <a/>\n  <b/>\n</r>\n"


def test_marker_among_children_is_skipped() -> None:
    """The marker is whitespace, so it disappears among other children."""
    assert body(Element("r", {}, [Element("a"), Marker()])) == "<r>\n  <a/>\n</r>\n"


def test_text_among_children_gets_indent_and_newline() -> None:
    """Non-blank text among children is written indented on its own line, untrimmed."""
    root = Element("r", {}, [Text(" a "), Element("i")])
    assert body(root) == "<r>\n   a \n  <i/>\n</r>\n"


def test_nested_indentation() -> None:
    """Each level adds two spaces."""
    root = Element("r", {}, [Element("a", {}, [Element("b", {}, [Element("c")])])])
    assert body(root) == "<r>\n  <a>\n    <b>\n      <c/>\n    </b>\n  </a>\n</r>\n"


def test_deep_tree_does_not_overflow() -> None:
    """Very deep trees are written (no recursion limit)."""
    root = leaf = Element("e")
    for _ in range(5000):
        child = Element("e")
        leaf.children.append(child)
        leaf = child
    text = body(root)
    assert text.count("<e>") == 5000 and text.count("<e/>") == 1 and text.count("</e>") == 5000


def test_attributes_sorted_and_escaped() -> None:
    """Attributes are written in name order, values escaped."""
    element = Element("a", {"z": "1", "b": 'x"y', "a:c": "<&>", "A": "up"})
    assert body(element) == '<a A="up" a:c="&lt;&amp;&gt;" b="x&quot;y" z="1"/>\n'


@pytest.mark.parametrize("value, written", [("a&b", "a&amp;b"), ("a<b", "a&lt;b"), ('a"b', "a&quot;b"),
                                             ("a>b", "a&gt;b"), ("plain", "plain")])
def test_a_single_attribute_is_escaped_too(value: str, written: str) -> None:
    assert body(Element("a", {"v": value})) == f'<a v="{written}"/>\n'


@pytest.mark.parametrize("attrs, written", [
    ({"xyz": "1 2 3", "rpy": "0 0 0"}, ' rpy="0 0 0" xyz="1 2 3"'),
    ({"rpy": "0 0 0", "xyz": "1 2 3"}, ' rpy="0 0 0" xyz="1 2 3"'),
    ({"b": 'x"y', "a": "<&>"}, ' a="&lt;&amp;&gt;" b="x&quot;y"'),
    ({"a": "p>q", "B": "r&s"}, ' B="r&amp;s" a="p&gt;q"'),
])
def test_two_attributes_are_sorted_and_escaped_too(attrs: dict, written: str) -> None:
    """Two attributes (the commonest case after one, written without sorting a list)."""
    assert body(Element("a", attrs)) == f"<a{written}/>\n"


def test_attribute_newlines_kept() -> None:
    """Attribute values are written raw apart from the four escapes (minidom 3.11)."""
    assert body(Element("a", {"v": "1\n2\t3"})) == '<a v="1\n2\t3"/>\n'


# -- other node kinds ---------------------------------------------------------------------------

def test_comment_child() -> None:
    """Comments are indented like elements."""
    root = Element("r", {}, [Comment(" note "), Element("a")])
    assert body(root) == "<r>\n  <!-- note -->\n  <a/>\n</r>\n"


@pytest.mark.parametrize("data", ["a--b", "--", "x -- y"])
def test_comment_with_double_dash_raises(data: str) -> None:
    """'--' cannot be written inside a comment."""
    with pytest.raises(SerializeError, match="'--' is not allowed in a comment node"):
        body(Element("r", {}, [Comment(data), Element("a")]))


def test_cdata_is_written_without_indentation_or_newline() -> None:
    """CDATA sections are written raw, directly where they occur (no indent, no newline)."""
    root = Element("r", {}, [Element("a"), CData("x < y"), Comment(" c ")])
    assert body(root) == "<r>\n  <a/>\n<![CDATA[x < y]]>  <!-- c -->\n</r>\n"


def test_single_cdata_child_is_not_inline() -> None:
    """The inline rule is for text nodes only; a lone CDATA child is written as a child."""
    assert body(Element("r", {}, [CData("d")])) == "<r>\n<![CDATA[d]]></r>\n"


def test_cdata_with_terminator_raises() -> None:
    """']]>' cannot be written inside CDATA."""
    with pytest.raises(SerializeError):
        body(Element("r", {}, [CData("a]]>b"), Element("x")]))


def test_processing_instruction() -> None:
    """A PI is written as <?target data?> with indentation."""
    root = Element("r", {}, [ProcessingInstruction("style", "a=b"), Element("x")])
    assert body(root) == "<r>\n  <?style a=b?>\n  <x/>\n</r>\n"


def test_top_level_nodes_in_order() -> None:
    """Nodes around the root are written at the top level, one per line."""
    text = serialize(doc(Element("r"), before=[Comment(" top "), ProcessingInstruction("p", "d")],
                         after=[Comment(" end ")]))
    assert text == HEAD + "<!-- top -->\n<?p d?>\n<r/>\n<!-- end -->\n"


@pytest.mark.parametrize("public_id, system_id, subset, expected", [
    (None, None, None, "<!DOCTYPE r>\n"),
    (None, None, '<!ENTITY e "v">', '<!DOCTYPE r [<!ENTITY e "v">]>\n'),
    (None, "r.dtd", None, "<!DOCTYPE r\n  SYSTEM 'r.dtd'>\n"),
    ("-//X//EN", "r.dtd", None, "<!DOCTYPE r\n  PUBLIC '-//X//EN'\n  'r.dtd'>\n"),
    (None, "r.dtd", "", "<!DOCTYPE r\n  SYSTEM 'r.dtd' []>\n"),
])
def test_doctype(public_id: str | None, system_id: str | None, subset: str | None,
                 expected: str) -> None:
    """The doctype is written as minidom does: ids on their own lines, the subset in brackets."""
    doctype = Doctype("r", public_id, system_id)
    doctype.internal_subset = subset
    assert serialize(doc(Element("r"), before=[doctype])) == HEAD + expected + "<r/>\n"


def test_custom_indent_and_newline() -> None:
    """indent and newl are honoured."""
    root = Element("r", {}, [Element("a")])
    assert serialize(doc(root), indent="\t", newl="\r\n") == '<?xml version="1.0" ?>\r\n<r>\r\n\t<a/>\r\n</r>\r\n'


# -- banner --------------------------------------------------------------------------------------

def test_banner_text() -> None:
    """Four comments: rules around the file name (padded to 30) and the warning line."""
    comments = banner("robot.urdf.xacro")
    assert [c.data for c in comments] == [
        f" {BANNER_RULE} ",
        " |    This document was autogenerated by xacro from robot.urdf.xacro               | ",
        " |    EDITING THIS FILE BY HAND IS NOT RECOMMENDED                                 | ",
        f" {BANNER_RULE} ",
    ]
    assert BANNER_RULE == "=" * 83


def test_banner_long_name_not_truncated() -> None:
    """A name longer than 30 characters is written whole."""
    name = "a/very/long/path/to/the/robot/description.urdf.xacro"
    assert f"from {name} | " in banner(name)[1].data


@pytest.mark.parametrize("name, shown", [
    ("my--robot.xacro", "my-robot.xacro"),
    ("a---b----c", "a-b-c"),
    ("single-dash", "single-dash"),
])
def test_banner_collapses_dashes(name: str, shown: str) -> None:
    """Runs of '-' in the file name become one, so the comment stays valid XML."""
    line = banner(name)[1].data
    assert f"from {shown}" in line
    assert "--" not in line


def test_banner_serializes() -> None:
    """The banner comments can always be written, even for a name full of dashes."""
    text = serialize(doc(Element("r"), before=banner("x--y--.xacro")))
    assert text.count("<!--") == 4


# -- the output limit -------------------------------------------------------------------------

def sample_tree() -> Element:
    leaves = [Element("leaf", {"name": f"n{i}", "xyz": "0 0 1"}) for i in range(30)]
    texts = [Element("note", {}, [Text("x" * 40)]) for _ in range(10)]
    return Element("robot", {"name": "r"}, [Element("group", {}, leaves), *texts, Comment(" end ")])


def test_a_limit_above_the_output_changes_nothing() -> None:
    """The size is estimated (each tag counts twice), at most twice the real length."""
    root = sample_tree()
    text = serialize(doc(root))
    assert serialize(doc(root), limit=2 * len(text)) == text


def test_a_limit_far_below_the_output_is_refused() -> None:
    with pytest.raises(SerializeError, match="larger than 100 bytes"):
        serialize(doc(sample_tree()), limit=100)


def test_the_text_of_a_one_line_element_counts_at_that_element() -> None:
    """An element written on one line with its text is checked with its text counted."""
    root = Element("r", {}, [Element("a", {}, [Text("x" * 1000)])])
    with pytest.raises(SerializeError):
        serialize(doc(root), limit=500)


def test_a_text_among_elements_counts_where_it_is_written() -> None:
    """A text beside elements is checked as soon as it is counted, even with no element after
    it (a long last text must not slip past the limit)."""
    root = Element("r", {}, [Element("a"), Text("x" * 1000)])
    with pytest.raises(SerializeError):
        serialize(doc(root), limit=500)


def test_refusal_is_monotonic_in_the_limit() -> None:
    """Whatever limit is first refused, every smaller one is refused too."""
    root = sample_tree()
    full = len(serialize(doc(root)))
    refused = []
    for limit in range(0, 2 * full + 1, 37):
        try:
            serialize(doc(root), limit=limit)
            refused.append(False)
        except SerializeError:
            refused.append(True)
    assert refused[0] and not refused[-1]
    assert refused == sorted(refused, reverse=True)


def test_indentation_nodes_are_skipped_between_elements_and_written_alone() -> None:
    """The loader's shared indentation (dom.Blank) is skipped like any whitespace text between
    elements, and is an element's one-line content when it is its only child."""
    from xacrokit.dom import Blank
    assert body(Element("a", {}, [Blank("\n  "), Element("b"), Blank("\n")])) == "<a>\n  <b/>\n</a>\n"
    assert body(Element("a", {}, [Blank(" ")])) == "<a> </a>\n"
