"""Unit tests for xacrokit.subtree: which subtrees are compiled, and that a compiled subtree
builds exactly what the expander's walk builds (output, messages, errors, limits, state)."""

from __future__ import annotations

from typing import Any

import pytest

from xacrokit import loader, subtree
from xacrokit.api import expand_string
from xacrokit.dom import Element, Marker
from xacrokit.errors import XacroError
from xacrokit.expander import HANDLERS, Expander
from xacrokit.source import SourceFile

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'
# a document calling a macro twice; its body is the test's
MACRO = f'<robot {NS}><xacro:property name="p" value="0.5"/><xacro:macro name="m" params="i">%s</xacro:macro>' \
        '<xacro:m i="1"/><xacro:m i="2"/></robot>'


def parsed(text: str) -> Element:
    """The root's first element child of a freshly parsed document."""
    return loader.parse_source(SourceFile("t.xacro", text)).root.elements()[0]


def compiled(node: Element) -> Any:
    return subtree.compile_subtree(node, HANDLERS, Expander.call_macro)


def expanded(text: str, hot: int, **options: Any) -> tuple[str, list[str], str | None]:
    """(output, warnings, error) of `text` in a fresh parse, with subtrees compiled after
    `hot` uses (0: at once; a huge number: never)."""
    warnings: list[str] = []
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", hot)
        patch.setattr(loader, "_parsed", loader.WeighedMemo(loader.PARSED_BUDGET))
        try:
            result = expand_string(text, "t.xacro", on_warning=lambda d: warnings.append(d.render()),
                                   **options)
            return result.text, warnings, None
        except XacroError as err:
            return "", warnings, err.render()


def same_either_way(text: str, **options: Any) -> tuple[str, list[str], str | None]:
    """Expand `text` walked and compiled; both must say exactly the same. Returns it."""
    walked = expanded(text, 10**9, **options)
    assert expanded(text, 0, **options) == walked
    return walked


# -- which subtrees -------------------------------------------------------------------------------

def test_a_plain_subtree_is_compiled_and_counts_its_elements_at_once() -> None:
    built = compiled(parsed(f'<r {NS}><a x="${{1}}"><b/>t<!-- c --></a></r>'))
    assert isinstance(built, tuple) and built[1] == 2


def test_a_subtree_with_xacro_tags_is_compiled_and_counts_each_element() -> None:
    """Its xacro tags go to their handlers, which make elements too: each element is counted
    where the walk counts it, so the caller has nothing to check first."""
    built = compiled(parsed(f'<r {NS}><a><xacro:if value="1"><q/></xacro:if><b/></a></r>'))
    assert isinstance(built, tuple) and built[1] == 0


@pytest.mark.parametrize("text", [
    f'<r {NS}><a><xacro:if value="1"><b/></xacro:if></a></r>',     # one element of its own
    f'<r {NS}><a><!-- xacro:eval-comments --><b/></a></r>',         # comment evaluation switched
    f'<r {NS}><a x="1"/></r>',                                     # a lone element
    f'<r {NS}><a>{"<b/>" * subtree.MAX_NODES}</a></r>',             # too big
])
def test_other_subtrees_are_left_to_the_walk(text: str) -> None:
    assert compiled(parsed(text)) is False


def test_an_expanded_block_is_never_compiled() -> None:
    """Output elements (a block's, evaluated again when inserted) are not counted or compiled;
    a marker in one would not be plain either."""
    assert Element("a").build is False
    block = Element("a", {}, [Element("b"), Marker()])
    block.build = 0
    assert compiled(block) is False


def test_subtrees_of_one_shape_share_one_compilation() -> None:
    first = compiled(parsed(f'<r {NS}><a n="k_${{x}}"><b v="1"/></a></r>'))
    second = compiled(parsed(f'<r {NS}><q m="j_${{y}}"><z w="2"/></q></r>'))
    assert isinstance(first, tuple) and isinstance(second, tuple)
    # one compiled code, copied for each (its interpreter caches are its own), each with its
    # own constants
    assert first[0].__code__ == second[0].__code__ and first[0].__code__ is not second[0].__code__
    assert first[0].__globals__ is not second[0].__globals__
    assert "k_${x}" in first[0].__globals__.values() and "j_${y}" in second[0].__globals__.values()


def test_no_text_of_the_document_becomes_code() -> None:
    """Tags, names and values are constants handed in: the generated source never holds them,
    and text written to look like code comes out as text."""
    hostile = "x'); __import__('os').system('echo owned'); ('"
    body = f'<a n="{hostile}" m="${{1}}">{hostile}<b/></a>'
    output, warnings, error = same_either_way(MACRO % body)
    assert error is None and output.count("__import__") == 4   # two calls, attribute and text
    sources = [key for table in subtree._factory.tables for key in table]
    assert sources and not any("owned" in source or "__import__" in source for source in sources)


def test_a_source_element_is_compiled_after_hot_uses() -> None:
    """Its uses are counted on the parsed element (shared by later runs), then it is compiled."""
    text = f'<robot {NS}><xacro:macro name="m"><a v="${{1}}"><b/></a></xacro:macro>' + \
        "<xacro:m/>" * (subtree.HOT + 1) + "</robot>"
    source = SourceFile("t.xacro", text)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(loader, "_parsed", loader.WeighedMemo(loader.PARSED_BUDGET))
        expand_string(text, "t.xacro")
        body = loader.parse_shared(source).root.elements()[0].elements()[0]
    assert type(body.build) is tuple


# -- compiled = walked -----------------------------------------------------------------------------

WITH_TAGS = (f'<robot {NS}><xacro:property name="p" value="0.5"/>'
             '<xacro:macro name="mat" params="c"><material name="m_${c}"><color rgba="${c} 0 0 1"/>'
             '</material></xacro:macro>'
             '<xacro:macro name="m" params="i *blk">%s</xacro:macro>'
             '<xacro:m i="1"><given v="1"/></xacro:m><!-- between --><xacro:m i="2"><given v="2"/></xacro:m>'
             '</robot>')


TAG_BODIES = [
    '<link name="l_${i}"><visual><xacro:mat c="${i}"/><origin xyz="${i} 0 0"/></visual>'
    '<!-- dropped before the tag --><xacro:if value="${i == 1}"><one/></xacro:if><tail/></link>',
    '<a><xacro:attribute name="z" value="${i}"/><b w="${p}"/></a>',
    '<a><!-- c --><xacro:property name="q" value="${i * 2}"/><b v="${q}"/>\n<c/></a>',
    '<a><b/><xacro:insert_block name="blk"/><c v="${i}"/></a>',
    '<a><xacro:element xacro:name="dyn_${i}" k="${i}"><in/></xacro:element><b/></a>',
    '<a><b/><xacro:unless value="${i == 1}"><xacro:mat c="9"/></xacro:unless>t ${i}<c/></a>',
    '<a>\n  <!-- kept -->\n  <b/>\n  <!-- gone -->\n  <xacro:mat c="${i}"/>\n  <c/>\n</a>',
]


TAG_ERRORS = [
    '<a><b/><xacro:mat c="${nope}"/><c/></a>',          # an error inside a handler
    '<a><b/><xacro:nomacro/><c/></a>',                 # an unknown macro
    '<a><xacro:if value="${i}" bad="1"><b/></xacro:if><c v="${missing}"/></a>',
]


def test_element_limit_with_a_handler_inside_is_reported_at_the_same_element() -> None:
    text = WITH_TAGS % '<a><b/><xacro:mat c="${i}"/><c/><d/></a>'
    errors = {same_either_way(text, max_elements=limit)[2] for limit in range(1, 20)}
    assert len(errors) > 4   # failing at many different elements, each the same either way


PLAIN_BODIES = [
    '<link name="l_${i}"><inertial><mass value="${i * p}"/></inertial></link>',
    '<a k="${i}" s="static" xacro:gone="1"><b t="${p}">x ${i} y</b><!-- ${i} kept --></a>',
    f'<a {NS} q="${{i}}"><b/></a>',                                  # xmlns:xacro dropped
    '<a><![CDATA[${i} < raw]]><?pi data?><b c="${[i, p]}"/></a>',      # CDATA, PI, a list
    '<a v="${i == 1}" w="${i / 3}" z="${10**30}"><b/>   \n </a>',    # bool, float, big int
    '<a v="$${i}" w="${\'&lt;\'}"><b>$${literal}</b></a>',             # escapes
]


@pytest.mark.parametrize("document", [MACRO % body for body in PLAIN_BODIES]
                         + [WITH_TAGS % body for body in TAG_BODIES])
def test_compiled_output_is_the_walks(document: str) -> None:
    output, warnings, error = same_either_way(document)
    assert error is None and output.count("<") > 4


PLAIN_ERRORS = [
    '<a><b v="${missing}"/></a>',                 # undefined name in an attribute
    '<a v="${1/0}"><b/></a>',                     # the expression raises
    '<a><b/>text ${nope} text</a>',               # in a text
    '<a><b v="x ${nope} y"/></a>',                # in a mixed attribute
    '<a><b v="${i + \'s\'}"/></a>',               # a type error
    '<a><b v="${undefined_one}" w="${x.y}"/></a>',
    # a lone name whose lazy property fails when it is looked up
    '<xacro:property name="q" value="${1/0}"/><a><b v="${p}" w="${q}"/></a>',
]


@pytest.mark.parametrize("document", [MACRO % body for body in PLAIN_ERRORS]
                         + [WITH_TAGS % body for body in TAG_ERRORS])
def test_compiled_errors_are_the_walks(document: str) -> None:
    output, warnings, error = same_either_way(document)
    assert error is not None and "t.xacro:1:" in error


def test_warnings_are_the_walks() -> None:
    """A deprecated function warns at each use, at the element being evaluated, either way."""
    text = MACRO % '<a><b/><c v="${len(range(i))}"><d w="${sorted([i])}"/></c></a>'
    output, warnings, error = same_either_way(text)
    places = [f"t.xacro:1:{text.index(tag) + 1}" for tag in ("<c ", "<d ")]
    assert error is None and [w.split(": warning")[0] for w in warnings] == places * 2


def test_element_limit_is_reported_at_the_same_element() -> None:
    text = MACRO % '<a><b/><c/><d/></a>'
    for limit in range(1, 12):
        same_either_way(text, max_elements=limit)
    assert "more than 5 elements" in (same_either_way(text, max_elements=5)[2] or "")


def test_output_limit_is_reported_at_the_same_value() -> None:
    text = MACRO % '<a v="${i}${p}${p}"><b w="${p}${p}"/>${p}${p}${p}</a>'
    errors = {same_either_way(text, max_output_bytes=limit)[2] for limit in range(0, 60)}
    assert len(errors) > 2   # several different places, each the same either way


def test_string_limit_is_the_walks() -> None:
    text = MACRO % '<a v="${i}${p}${p}${p}"><b/></a>'
    for limit in (3, 5, 8, 100):
        same_either_way(text, max_string_length=limit)


def test_the_position_left_for_later_messages_is_the_walks() -> None:
    """The context's current position after a subtree (where a later message without a
    place of its own would point) is where the walk leaves it: its last element, or its
    last evaluated text."""
    from xacrokit.context import Context, Options
    from xacrokit.expander import Expander
    from xacrokit.packages import PackageResolver

    def position_after(text: str, hot: int) -> Any:
        document = loader.parse_source(SourceFile("t.xacro", text))
        ctx = Context(Options(), {}, PackageResolver(), lambda diagnostic: None, None)
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(subtree, "HOT", hot)
            Expander(ctx).expand_document(document)
        return (ctx.here.line, ctx.here.col)

    for body in ('<a v="${1}"><b/><c/></a>', '<a><b v="${1}"/>t ${2}</a>', '<a><b>${1}</b><c/></a>',
                 '<a><b/><xacro:property name="q" value="1"/><c/></a>',
                 '<a><b/><c/><xacro:property name="q" value="1"/></a>'):
        text = f'<robot {NS}>{body}</robot>'
        assert position_after(text, 0) == position_after(text, 10**9)
