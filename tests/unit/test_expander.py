"""Unit tests for xacrokit.expander, through the API: one group per HANDLERS entry, plus comment
handling, targetNamespace and provenance (output Element.pos and .frame)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import pytest

from xacrokit.api import expand_file, expand_string, process_string
from xacrokit.dom import Element
from xacrokit.errors import XacroError
from xacrokit.expander import HANDLERS, Expander

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def robot(body: str) -> str:
    return f"<robot {NS}>{body}</robot>"


def out(body: str, **kwargs: Any) -> str:
    """The output after the xml declaration and the 4-line banner."""
    return strip_banner(process_string(robot(body), **kwargs))


def strip_banner(text: str) -> str:
    return "".join(text.splitlines(keepends=True)[5:])


def inner(*lines: str) -> str:
    """The expected `<robot>` with `lines` as its children, indented one level."""
    if not lines:
        return "<robot/>\n"
    return "<robot>\n" + "".join(f"  {line}\n" for line in lines) + "</robot>\n"


def fails(body: str, **kwargs: Any) -> XacroError:
    with pytest.raises(XacroError) as info:
        expand_string(robot(body), "r.xacro", **kwargs)
    return info.value


def warnings_of(body: str, **kwargs: Any) -> list[str]:
    return [d.message for d in expand_string(robot(body), "r.xacro", **kwargs).diagnostics]


def test_handlers_table() -> None:
    """Every xacro tag has its handler; anything else xacro:* is a macro call."""
    assert HANDLERS == {
        "xacro:insert_block": Expander.insert_block, "xacro:include": Expander.include,
        "xacro:property": Expander.property, "xacro:macro": Expander.macro,
        "xacro:arg": Expander.arg, "xacro:element": Expander.element,
        "xacro:attribute": Expander.attribute, "xacro:if": Expander.conditional,
        "xacro:unless": Expander.conditional, "xacro:call": Expander.dynamic_call,
    }


# -- xacro:property ------------------------------------------------------------------------------

PROPERTY_CASES = [
    ("value", '<xacro:property name="a" value="2"/><x v="${a}"/>', inner('<x v="2"/>')),
    ("lazy by default: may use a later property",
     '<xacro:property name="a" value="${b*2}"/><xacro:property name="b" value="3"/><x v="${a}"/>',
     inner('<x v="6"/>')),
    ("lazy: sees a redefinition before first use",
     '<xacro:property name="a" value="1"/><xacro:property name="b" value="${a}"/>'
     '<xacro:property name="a" value="2"/><x v="${b}"/>', inner('<x v="2"/>')),
    ("lazy_eval=false: evaluated at definition",
     '<xacro:property name="a" value="1"/><xacro:property name="b" value="${a}" lazy_eval="false"/>'
     '<xacro:property name="a" value="2"/><x v="${b}"/>', inner('<x v="1"/>')),
    ("lazy_eval from an expression",
     '<xacro:property name="a" value="1"/><xacro:property name="b" value="${a}" lazy_eval="${1 == 0}"/>'
     '<xacro:property name="a" value="2"/><x v="${b}"/>', inner('<x v="1"/>')),
    ("default when undefined", '<xacro:property name="a" default="5"/><x v="${a}"/>',
     inner('<x v="5"/>')),
    ("default does not override",
     '<xacro:property name="a" value="1"/><xacro:property name="a" default="5"/><x v="${a}"/>',
     inner('<x v="1"/>')),
    ("remove of an undefined name is nothing", '<xacro:property name="zz" remove="true"/><x/>',
     inner("<x/>")),
    ("remove=false keeps",
     '<xacro:property name="a" value="1"/><xacro:property name="a" remove="false"/><x v="${a}"/>',
     inner('<x v="1"/>')),
    ("block property inserts its content",
     '<xacro:property name="blk"><a/><b/></xacro:property><xacro:insert_block name="blk"/>',
     inner("<a/>", "<b/>")),
    ("block content is expanded where inserted",
     '<xacro:property name="blk"><a v="${p}"/></xacro:property>'
     '<xacro:property name="p" value="late"/><xacro:insert_block name="blk"/>',
     inner('<a v="late"/>')),
    ("scope=parent defines in the caller",
     '<xacro:macro name="m"><xacro:property name="r" value="5" scope="parent"/></xacro:macro>'
     '<xacro:m/><x v="${r}"/>', inner('<x v="5"/>')),
    ("scope=parent is evaluated at once (the parameter is gone afterwards)",
     '<xacro:macro name="m" params="v"><xacro:property name="r" value="${v*2}" scope="parent"/>'
     '</xacro:macro><xacro:m v="4"/><x v="${r}"/>', inner('<x v="8"/>')),
    ("scope=global from a nested macro",
     '<xacro:macro name="inner"><xacro:property name="g" value="7" scope="global"/></xacro:macro>'
     '<xacro:macro name="outer"><xacro:inner/></xacro:macro><xacro:outer/><x v="${g}"/>',
     inner('<x v="7"/>')),
    ("without scope a macro's property stays local",
     '<xacro:property name="a" value="out"/>'
     '<xacro:macro name="m"><xacro:property name="a" value="in"/><i v="${a}"/></xacro:macro>'
     '<xacro:m/><x v="${a}"/>', inner('<i v="in"/>', '<x v="out"/>')),
    ("name from an expression", """<xacro:property name="${'p' + 'q'}" value="3"/><x v="${pq}"/>""",
     inner('<x v="3"/>')),
    ("quoted value stays text when evaluated at once",
     """<xacro:property name="a" value="'12'" lazy_eval="false"/><x v="${a + 'x'}"/>""",
     inner('<x v="12x"/>')),
    ("number value is typed", '<xacro:property name="a" value="12"/><x v="${a + 1}"/>',
     inner('<x v="13"/>')),
    ("property in an if is visible after it",
     '<xacro:if value="1"><xacro:property name="p" value="3"/></xacro:if><x v="${p}"/>',
     inner('<x v="3"/>')),
]


@pytest.mark.parametrize("body, expected", [c[1:] for c in PROPERTY_CASES],
                         ids=[c[0] for c in PROPERTY_CASES])
def test_property(body: str, expected: str) -> None:
    assert out(body) == expected


def test_property_remove() -> None:
    err = fails('<xacro:property name="a" value="1"/><xacro:property name="a" remove="true"/>'
                '<x v="${a}"/>')
    assert err.message == "name 'a' is not defined"


def test_property_scope_parent_at_global_scope_warns() -> None:
    body = '<xacro:property name="r" value="5" scope="parent"/>'
    assert warnings_of(body) == ["r: no parent scope at global scope"]
    assert fails(body + '<x v="${r}"/>').message == "name 'r' is not defined"


def test_property_scope_parent_from_nested_macro_reaches_only_the_caller() -> None:
    body = ('<xacro:macro name="inner"><xacro:property name="r" value="1" scope="parent"/></xacro:macro>'
            '<xacro:macro name="outer"><xacro:inner/><o v="${r}"/></xacro:macro><xacro:outer/>')
    assert out(body) == inner('<o v="1"/>')
    assert fails(body + '<x v="${r}"/>').message == "name 'r' is not defined"


def test_property_default_with_scope_warns() -> None:
    assert warnings_of('<xacro:property name="a" default="1" scope="global"/>') == [
        "a: default property value can only be defined on local scope"]


def test_property_unknown_attribute_warns() -> None:
    assert warnings_of('<xacro:property name="a" value="1" bogus="x"/>') == [
        "xacro:property: unknown attribute(s): bogus"]


@pytest.mark.parametrize("attribute", ['remove=""', 'lazy_eval=""', 'remove="false"', 'lazy_eval="true"'])
def test_property_empty_or_default_conditions_mean_what_leaving_them_out_means(attribute: str) -> None:
    written = out(f'<xacro:property name="a" value="1" {attribute}/><link name="l${{a}}"/>')
    assert written == out('<xacro:property name="a" value="1"/><link name="l${a}"/>')


def test_what_a_tag_read_is_kept_and_its_warning_and_error_come_every_time() -> None:
    """A parsed tag found without unknown attributes is not checked again (Element.read);
    one with an unknown attribute still warns at each use, a missing one still fails."""
    body = ('<xacro:macro name="m"><xacro:property name="a" value="1" bogus="x"/></xacro:macro>'
            '<xacro:m/><xacro:m/>')
    for _ in range(2):   # the second run shares the parsed tree, notes and all
        assert warnings_of(body) == ["xacro:property: unknown attribute(s): bogus"] * 2
    missing = '<xacro:macro name="m"><xacro:property value="1"/></xacro:macro><xacro:m/>'
    for _ in range(2):
        assert "missing attribute 'name'" in str(fails(missing))


def test_only_a_parsed_tag_with_just_a_plain_name_and_a_value_is_noted_as_plain() -> None:
    """Element.read: (name, stored value, where) for `<xacro:property name="a" value="..."/>` once handled;
    any other attribute, or a name with `${}`, keeps the whole handler."""
    from xacrokit import loader
    from xacrokit.source import SourceFile
    text = robot('<xacro:property name="a" value="${1}"/><xacro:property name="b" default="1"/>'
                 '<xacro:property name="${\'c\'}" value="1"/><xacro:property name="d" value="1" scope="global"/>'
                 '<xacro:property name="e"><x/></xacro:property>')
    expand_string(text, "plain-notes.xacro")
    tags = loader.parse_shared(SourceFile("plain-notes.xacro", text)).root.children
    notes = [t.read for t in tags]
    assert notes[1:3] == [True, True]
    # a value with a scope: what its attributes mean, read once (Expander._note_property)
    scoped = notes[3]
    assert (type(scoped).__name__, scoped.name, scoped.value, scoped.lazy, scoped.scope) == (
        "PropertyNote", "d", "1", True, "global")
    # the name, the value as define() stores it (typed once: a text kept unevaluated), where
    name, stored, where = notes[0]
    assert (name, type(stored).__name__, stored.text, where) == ("a", "Unevaluated", "${1}", (tags[0], "value"))
    # a block property with nothing but its name: its stored name and the tag itself
    assert notes[4] == ("**e", tags[4], (tags[4], "default"))


def test_only_a_block_property_with_just_a_plain_name_is_noted() -> None:
    """A block property with another attribute, or a name with `${}`, keeps the whole handler."""
    from xacrokit import loader
    from xacrokit.source import SourceFile
    text = robot('<xacro:property name="a" scope="global"><x/></xacro:property>'
                 '<xacro:property name="${\'b\'}"><x/></xacro:property>'
                 '<xacro:property name="c" remove=""><x/></xacro:property>')
    expand_string(text, "block-notes.xacro")
    tags = loader.parse_shared(SourceFile("block-notes.xacro", text)).root.children
    assert [t.read for t in tags] == [True, True, True]


def test_only_a_scoped_or_eager_property_without_substitutions_gets_a_note() -> None:
    """A lazy_eval with `${}`, a default or a remove beside a scope keep the whole handler."""
    from xacrokit import loader
    from xacrokit.source import SourceFile
    text = robot('<xacro:property name="t" value="1"/>'
                 '<xacro:property name="a" value="1" lazy_eval="${t == 0}"/>'
                 '<xacro:property name="b" default="1" scope="parent"/>'
                 '<xacro:property name="c" value="1" scope="global" remove=""/>'
                 '<xacro:property name="d" value="${t}" lazy_eval="false"/>')
    expand_string(text, "scoped-notes.xacro")
    tags = loader.parse_shared(SourceFile("scoped-notes.xacro", text)).root.children
    assert [t.read for t in tags[1:4]] == [True, True, True]
    assert (tags[4].read.name, tags[4].read.value, tags[4].read.lazy, tags[4].read.scope) == (
        "d", "${t}", False, None)


def test_a_noted_scoped_property_defines_the_same_at_every_use() -> None:
    """Each use of a noted tag evaluates its value where and when the handler did: eager
    values at each call, the caller's scope for scope="parent" (past include namespaces),
    the document's for scope="global", and the warning at global scope each time."""
    body = ('<xacro:macro name="m" params="x">'
            '<xacro:property name="up" value="${x * 2}" scope="parent"/>'
            '<xacro:property name="g" value="${x + 100}" scope="global"/>'
            '<xacro:property name="now" value="${x}" lazy_eval="false"/>'
            '<l now="${now}"/></xacro:macro>'
            '<xacro:property name="x" value="7"/>'
            '<xacro:m x="1"/><a up="${up}" g="${g}"/><xacro:m x="2"/><b up="${up}" g="${g}"/>'
            '<xacro:property name="top" value="1" scope="parent"/>')
    first = out(body)
    assert first == inner('<l now="1"/>', '<a g="101" up="2"/>', '<l now="2"/>', '<b g="102" up="4"/>')
    for _ in range(2):   # later runs share the parsed tree and its notes
        assert out(body) == first
        assert warnings_of(body) == ["top: no parent scope at global scope"]
    failing = ('<xacro:macro name="m" params="x">\n<xacro:property name="v" value="${x/0}" '
               'lazy_eval="false"/></xacro:macro><xacro:m x="1"/>')
    messages = {str(fails(failing)) for _ in range(2)}
    assert len(messages) == 1 and "division by zero" in messages.pop()


def test_a_noted_block_property_inserts_the_same_at_every_use() -> None:
    """The noted block is what the handler stored: inserted, shadowed in a macro, and no
    warning for a block named like a global (it is stored as `**pi`)."""
    body = ('<xacro:property name="pi"><x/></xacro:property>'
            '<xacro:property name="blk"><a v="${1+1}"/></xacro:property>'
            '<xacro:macro name="m"><xacro:property name="blk"><b/></xacro:property>'
            '<xacro:insert_block name="blk"/></xacro:macro>'
            '<xacro:insert_block name="blk"/><xacro:m/><xacro:m/><xacro:insert_block name="blk"/>')
    first = out(body)
    for _ in range(2):   # later runs share the parsed tree and its notes
        assert out(body) == first == inner('<a v="2"/>', "<b/>", "<b/>", '<a v="2"/>')
        assert warnings_of(body) == []


def test_a_plain_property_defines_the_same_at_every_use() -> None:
    """What the noted tag does is what the handler did: lazy, typed, warned, located."""
    body = ('<xacro:macro name="m" params="x"><xacro:property name="a" value="${x*2}"/>'
            '<xacro:property name="n" value="3"/><xacro:property name="pi" value="4"/>'
            '<l a="${a}" n="${n/2}"/></xacro:macro><xacro:m x="1"/><xacro:m x="2"/>')
    for _ in range(2):   # the second run shares the parsed tree and its notes
        assert out(body) == inner('<l a="2" n="1.5"/>', '<l a="4" n="1.5"/>')
        assert warnings_of(body) == ["redefining global symbol: pi"] * 2
    failing = ('<xacro:macro name="m" params="x">\n<xacro:property name="a" value="${x/0}"/>'
               '<l a="${a}"/></xacro:macro><xacro:m x="1"/>')
    for _ in range(2):
        err = fails(failing)
        assert (err.pos.line, "while evaluating property 'a'" in err.notes) == (2, True)


@pytest.mark.parametrize("name, message", [
    ("1a", "Property names must be valid python identifiers: 1a"),
    ("class", "Property names must be valid python identifiers: class"),
    ("a-b", "Property names must be valid python identifiers: a-b"),
    ("__x", "Property names must not start with double underscore:__x"),
])
def test_property_invalid_names(name: str, message: str) -> None:
    err = fails(f'\n<xacro:property name="{name}" value="1"/>')
    assert err.message == message
    assert (err.line, err.column) == (2, 23)


@pytest.mark.parametrize("attrs", ['value="1" default="2"', 'value="1" remove="true"',
                                   'default="1" remove="1"'])
def test_property_exclusive_attributes(attrs: str) -> None:
    err = fails(f'<xacro:property name="a" {attrs}/>')
    assert err.message == "Property attributes default, value, and remove are mutually exclusive: a"


def test_property_lazy_eval_not_boolean() -> None:
    err = fails('<xacro:property name="a" value="1" lazy_eval="maybe"/>')
    assert err.message == ('Xacro conditional "maybe" evaluated to "maybe", '
                           "which is not a boolean expression.")


def test_property_missing_name() -> None:
    err = fails('\n  <xacro:property value="1"/>')
    assert err.message == "xacro:property: missing attribute 'name'"
    assert (err.line, err.column) == (2, 3)
    assert err.hint == 'write <xacro:property name="..."/>'


def test_lazy_property_error_is_located_at_its_definition() -> None:
    """A lazy property that fails is shown where it is defined, with a note where it was needed."""
    err = fails('\n  <xacro:property name="a" value="${1/0}"/>\n  <x v="${a}"/>')
    assert err.message == "division by zero"
    assert (err.line, err.column, err.pos.end) == (2, 35, 40)
    assert "needed at r.xacro:3:9" in err.notes


def test_lazy_quoted_value_is_typed_on_use() -> None:
    """As in the reference, a lazy '12' is evaluated (to the text 12) and then typed as 12."""
    err = fails("""<xacro:property name="a" value="'12'"/><x v="${a + 'x'}"/>""")
    assert err.message == "unsupported operand type(s) for +: 'int' and 'str'"


def test_property_remove_inside_macro_reaches_the_callers_definition() -> None:
    """remove= deletes the visible definition, even one made outside the macro (as xacro does)."""
    err = fails('<xacro:property name="a" value="1"/><xacro:macro name="m">'
                '<xacro:property name="a" remove="true"/></xacro:macro><xacro:m/><x v="${a}"/>')
    assert err.message == "name 'a' is not defined"


# -- xacro:macro and calls --------------------------------------------------------------------------

MACRO_CASES = [
    ("params", '<xacro:macro name="m" params="a b"><x a="${a}" b="${b}"/></xacro:macro>'
               '<xacro:m a="1" b="2"/>', inner('<x a="1" b="2"/>')),
    ("defaults with := and =", '<xacro:macro name="m" params="a:=1 b=2"><x a="${a}" b="${b}"/>'
                               '</xacro:macro><xacro:m/><xacro:m b="3"/>',
     inner('<x a="1" b="2"/>', '<x a="1" b="3"/>')),
    ("defaults are evaluated in the caller's scope",
     '<xacro:property name="w" value="3"/><xacro:macro name="m" params="a:=${w*2}"><x a="${a}"/>'
     '</xacro:macro><xacro:m/>', inner('<x a="6"/>')),
    ("quoted default with blanks", """<xacro:macro name="m" params="a:='x y' b"><x a="${a}" b="${b}"/>"""
                                   """</xacro:macro><xacro:m b="1"/>""", inner('<x a="x y" b="1"/>')),
    ("^ forwards the caller's value",
     '<xacro:property name="a" value="9"/><xacro:macro name="m" params="a:=^"><x a="${a}"/>'
     '</xacro:macro><xacro:m/><xacro:m a="1"/>', inner('<x a="9"/>', '<x a="1"/>')),
    ("^|default when the caller has none",
     '<xacro:macro name="m" params="a:=^|4"><x a="${a}"/></xacro:macro><xacro:m/>',
     inner('<x a="4"/>')),
    ("^|default prefers the caller's value",
     '<xacro:property name="a" value="7"/>'
     '<xacro:macro name="m" params="a:=^|4"><x a="${a}"/></xacro:macro><xacro:m/>',
     inner('<x a="7"/>')),
    ("*block inserts the element",
     '<xacro:macro name="m" params="*b"><w><xacro:insert_block name="b"/></w></xacro:macro>'
     '<xacro:m><inner k="1"/></xacro:m>', inner("<w>", '  <inner k="1"/>', "</w>")),
    ("**block inserts the element's content",
     '<xacro:macro name="m" params="**b"><w><xacro:insert_block name="b"/></w></xacro:macro>'
     '<xacro:m><c><d/><e/></c></xacro:m>', inner("<w>", "  <d/>", "  <e/>", "</w>")),
    ("blocks are taken in order",
     '<xacro:macro name="m" params="*x *y"><xacro:insert_block name="y"/>'
     '<xacro:insert_block name="x"/></xacro:macro><xacro:m><one/><two/></xacro:m>',
     inner("<two/>", "<one/>")),
    ("blocks are expanded in the caller's scope",
     '<xacro:property name="p" value="caller"/>'
     '<xacro:macro name="m" params="p *b"><xacro:insert_block name="b"/><q v="${p}"/></xacro:macro>'
     '<xacro:m p="param"><b v="${p}"/></xacro:m>', inner('<b v="caller"/>', '<q v="param"/>')),
    ("a block can be inserted twice",
     '<xacro:macro name="m" params="*b"><xacro:insert_block name="b"/><xacro:insert_block name="b"/>'
     '</xacro:macro><xacro:m><k/></xacro:m>', inner("<k/>", "<k/>")),
    ("dynamic scoping: the body sees the caller's names",
     '<xacro:macro name="m"><x v="${late}"/></xacro:macro>'
     '<xacro:property name="late" value="L"/><xacro:m/>', inner('<x v="L"/>')),
    ("parameters do not leak",
     '<xacro:property name="a" value="out"/><xacro:macro name="m" params="a"><i v="${a}"/>'
     '</xacro:macro><xacro:m a="in"/><x v="${a}"/>', inner('<i v="in"/>', '<x v="out"/>')),
    ("a redefinition replaces the macro",
     '<xacro:macro name="m"><one/></xacro:macro><xacro:macro name="m"><two/></xacro:macro><xacro:m/>',
     inner("<two/>")),
    ("recursion", '<xacro:macro name="r" params="n"><l n="${n}"/><xacro:if value="${n > 1}">'
                  '<xacro:r n="${n-1}"/></xacro:if></xacro:macro><xacro:r n="3"/>',
     inner('<l n="3"/>', '<l n="2"/>', '<l n="1"/>')),
    ("a macro defined inside a macro is local to it",
     '<xacro:macro name="outer"><xacro:macro name="in"><i/></xacro:macro><xacro:in/></xacro:macro>'
     '<xacro:outer/>', inner("<i/>")),
    ("argument values keep their type",
     '<xacro:macro name="m" params="n"><x v="${n + 1}"/></xacro:macro><xacro:m n="${2}"/>',
     inner('<x v="3"/>')),
]


@pytest.mark.parametrize("body, expected", [c[1:] for c in MACRO_CASES],
                         ids=[c[0] for c in MACRO_CASES])
def test_macro(body: str, expected: str) -> None:
    assert out(body) == expected


def test_macro_name_with_xacro_prefix_warns_and_is_stripped() -> None:
    body = '<xacro:macro name="xacro:m"><k/></xacro:macro><xacro:m/>'
    assert out(body) == inner("<k/>")
    assert warnings_of(body) == ["macro names must not contain prefix 'xacro:': xacro:m"]


def test_macro_missing_parameter() -> None:
    err = fails('<xacro:macro name="m" params="a b"/>\n  <xacro:m a="1"/>')
    assert err.message == "Undefined parameters [b]"
    assert (err.line, err.column, err.pos.end) == (2, 4, 10)   # the tag name
    assert err.hint == 'macro \'m\' is declared with params="a b"; pass b="..."'


def test_macro_missing_parameters_listed_in_order() -> None:
    assert fails('<xacro:macro name="m" params="c a b"/><xacro:m/>').message == \
        "Undefined parameters [c,a,b]"


def test_macro_invalid_parameter_located_at_its_name() -> None:
    err = fails('<xacro:macro name="m" params="width"/>\n<xacro:m widht="1"/>')
    assert err.message == 'Invalid parameter "widht"'
    assert (err.line, err.column, err.pos.end) == (2, 10, 14)
    assert err.hint == 'did you mean \'width\'? (macro \'m\' is declared with params="width")'


def test_macro_attributes_before_an_invalid_one_are_evaluated_first() -> None:
    """As the reference: each attribute is checked, then evaluated, in order."""
    assert "name 'nope' is not defined" in fails(
        '<xacro:macro name="m" params="a"/><xacro:m a="${nope}" z="1"/>').message
    assert fails('<xacro:macro name="m" params="a"/><xacro:m z="1" a="${nope}"/>').message == \
        'Invalid parameter "z"'


def test_a_call_tag_follows_its_macros_parameters_when_they_change() -> None:
    """The same parsed call tag (in a macro) meets three definitions of `m`: its parameter
    layout (Element.read) is remade for each parameter list, in every run."""
    caller = '<xacro:macro name="caller"><xacro:m a="1"><b/></xacro:m></xacro:macro>'
    body = (caller + '<xacro:macro name="m" params="a *x b:=2"><l v="${a}${b}"/></xacro:macro><xacro:caller/>'
            '<xacro:macro name="m" params="*x a c:=^|4"><l v="${a}${c}"/></xacro:macro><xacro:caller/>')
    for _ in range(2):
        assert out(body) == inner('<l v="12"/>', '<l v="14"/>')
        err = fails(body + '<xacro:macro name="m" params="a d *x"/><xacro:caller/>')
        assert err.message == "Undefined parameters [d]"
        err = fails(body + '<xacro:macro name="m" params="a"/><xacro:caller/>')
        assert err.message == 'Unused block "b"'
        err = fails(body + '<xacro:macro name="m" params="b"/><xacro:caller/>')
        assert err.message == 'Invalid parameter "a"'


def test_macro_not_enough_blocks() -> None:
    err = fails('<xacro:macro name="m" params="*a *b"/><xacro:m><x/></xacro:m>')
    assert err.message == "Not enough blocks"
    assert err.hint == "macro 'm' takes 2 block(s): *a *b"


def test_macro_unused_block() -> None:
    err = fails('<xacro:macro name="m" params="*a"/><xacro:m><x/>\n<extra/></xacro:m>')
    assert err.message == 'Unused block "extra"'
    assert (err.line, err.column) == (2, 1)


def test_macro_undefined_forward() -> None:
    err = fails('<xacro:macro name="m" params="a:=^"/><xacro:m/>')
    assert err.message == "Undefined property to forward: a"
    assert "a:=^|DEFAULT" in err.hint


def test_macro_unknown_name_suggests() -> None:
    err = fails('<xacro:macro name="wheel"/>\n <xacro:wheal/>')
    assert err.message == "unknown macro name: xacro:wheal"
    assert err.hint == "did you mean 'wheel'?"
    assert (err.line, err.column, err.pos.end) == (2, 3, 13)


def test_macro_named_call_refused() -> None:
    assert fails('<xacro:macro name="call"/>').message == "Invalid use of macro name 'call'"


def test_macro_name_with_dot_refused() -> None:
    assert fails('<xacro:macro name="a.b"/>').message == \
        "macro names must not contain '.' (reserved for namespaces): a.b"


def test_macro_depth_limit() -> None:
    err = fails('<xacro:macro name="r"><xacro:r/></xacro:macro><xacro:r/>', max_macro_depth=20)
    assert err.message == "macro calls are nested more than 20 deep (in macro 'r')"
    assert "  … " in err.render()   # the long stack is trimmed when rendered
    assert len(err.stack) == 2 * 20


def test_error_in_macro_body_has_the_call_stack() -> None:
    err = fails('\n<xacro:macro name="m">\n  <x v="${1/0}"/>\n</xacro:macro>\n<xacro:m/>')
    assert (err.line, err.column) == (3, 9)
    assert err.stack == ["  in macro 'm' (defined at r.xacro:2:1)", "  called from r.xacro:5:1"]


def test_error_in_parameter_default_is_located_in_params() -> None:
    err = fails('\n<xacro:macro name="m" params="a:=${nope}"/>\n<xacro:m/>')
    assert err.message == "name 'nope' is not defined"
    assert (err.line, err.column) == (2, 34)
    assert any("default of a parameter of macro 'm'" in note for note in err.notes)
    assert err.stack == ["  in macro 'm' (defined at r.xacro:2:1)", "  called from r.xacro:3:1"]


def test_error_in_argument_is_located_at_the_call() -> None:
    err = fails('<xacro:macro name="m" params="a"/>\n<xacro:m a="${1/0}"/>')
    assert (err.line, err.column) == (2, 13)
    assert err.stack == []   # the argument is evaluated in the caller


# -- xacro:insert_block --------------------------------------------------------------------------------

def test_insert_block_undefined_outside_macro() -> None:
    err = fails('\n<xacro:insert_block name="b"/>')
    assert err.message == 'Undefined block "b"'
    assert (err.line, err.column) == (2, 27)
    assert err.hint == "declare it as *NAME or **NAME in the macro's params"


def test_insert_block_undefined_suggests_close_block() -> None:
    err = fails('<xacro:macro name="m" params="*body"><xacro:insert_block name="bdy"/></xacro:macro>'
                '<xacro:m><x/></xacro:m>')
    assert err.hint == "did you mean 'body'?"


def test_insert_block_undefined_lists_blocks() -> None:
    err = fails('<xacro:macro name="m" params="*body"><xacro:insert_block name="zz"/></xacro:macro>'
                '<xacro:m><x/></xacro:m>')
    assert err.hint == "blocks here: body"


def test_insert_block_missing_name() -> None:
    assert fails('<xacro:insert_block/>').message == "xacro:insert_block: missing attribute 'name'"


# -- xacro:if / xacro:unless --------------------------------------------------------------------------

@pytest.mark.parametrize("value, kept", [
    ("true", True), ("True", True), ("1", True), ("2", True), ("${1 == 1}", True), ("${1.5}", True),
    ("${[0]}", True), ("false", False), ("False", False), ("0", False), ("${0}", False),
    ("${None}", False),
])
def test_if_and_unless(value: str, kept: bool) -> None:
    body = f'<xacro:if value="{value}"><yes/></xacro:if><xacro:unless value="{value}"><no/></xacro:unless>'
    assert out(body) == inner("<yes/>" if kept else "<no/>")


def test_if_content_goes_into_the_parent() -> None:
    assert out('<p><xacro:if value="1"><a/>text<b/></xacro:if></p>') == inner(
        "<p>", "  <a/>", "  text", "  <b/>", "</p>")


def test_false_if_content_is_not_evaluated() -> None:
    assert out('<xacro:if value="0"><a v="${1/0}"/></xacro:if><z/>') == inner("<z/>")


@pytest.mark.parametrize("value, written, evaluated", [
    ("maybe", "maybe", "maybe"), ("1.0", "1.0", "1.0"), ("${'abc'}", "${'abc'}", "abc"),
    ("${''}", "${''}", ""),
])
def test_if_not_boolean(value: str, written: str, evaluated: str) -> None:
    err = fails(f'<xacro:if value="{value}"/>')
    assert err.message == (f'Xacro conditional "{written}" evaluated to "{evaluated}", '
                           "which is not a boolean expression.")


def test_a_list_in_a_conditional_is_not_written_as_text() -> None:
    # the loop idiom hands its list to xacro:if at every level; writing it out each time would
    # be quadratic, and the text is thrown away (here it would be over the string limit)
    body = ('<xacro:property name="items" value="${list(range(2000))}"/>'
            '<xacro:if value="${items}"><kept n="${len(items)}"/></xacro:if>')
    assert out(body, max_string_length=5000) == inner('<kept n="2000"/>')


def test_a_conditional_still_evaluates_its_other_attributes() -> None:
    # evaluated for their effects (and errors), as the reference does, though never output
    body = ('<xacro:property name="items" value="${[1, 2, 3]}"/>'
            '<xacro:if value="1" side="${items.pop(0)}"/><left n="${len(items)}"/>')
    assert out(body) == inner('<left n="2"/>')


def test_if_missing_value() -> None:
    assert fails("<xacro:unless/>").message == "xacro:unless: missing attribute 'value'"


# -- xacro:include ---------------------------------------------------------------------------------

def write(path: Path, body: str, root: str = "robot") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<{root} {NS}>{body}</{root}>")
    return path


def expand(path: Path, **kwargs: Any) -> str:
    return strip_banner(expand_file(str(path), **kwargs).text)


def test_include_inserts_content_and_definitions(tmp_path: Path) -> None:
    write(tmp_path / "lib.xacro", '<xacro:property name="p" value="1"/>'
                                  '<xacro:macro name="m"><m v="${p}"/></xacro:macro><from_lib/>')
    top = write(tmp_path / "top.xacro", '<xacro:include filename="lib.xacro"/><xacro:m/>')
    assert expand(top) == inner("<from_lib/>", '<m v="1"/>')


def test_include_is_relative_to_the_including_file(tmp_path: Path) -> None:
    write(tmp_path / "sub" / "deep.xacro", "<deep/>")
    write(tmp_path / "sub" / "mid.xacro", '<xacro:include filename="deep.xacro"/>')
    top = write(tmp_path / "top.xacro", '<xacro:include filename="sub/mid.xacro"/>')
    assert expand(top) == inner("<deep/>")


def test_include_glob_in_sorted_order(tmp_path: Path) -> None:
    write(tmp_path / "parts" / "b.xacro", "<b/>")
    write(tmp_path / "parts" / "a.xacro", "<a/>")
    write(tmp_path / "parts" / "c.txt", "<c/>")
    top = write(tmp_path / "top.xacro", '<xacro:include filename="parts/*.xacro"/>')
    result = expand_file(str(top))
    assert strip_banner(result.text) == inner("<a/>", "<b/>")
    assert result.deps == [os.path.join(str(tmp_path), "parts", n) for n in ("a.xacro", "b.xacro")]


def test_include_glob_without_match_warns(tmp_path: Path) -> None:
    top = write(tmp_path / "top.xacro", '<xacro:include filename="none/*.xacro"/><z/>')
    result = expand_file(str(top))
    assert strip_banner(result.text) == inner("<z/>")
    pattern = os.path.join(str(tmp_path), "none/*.xacro")
    assert [d.message for d in result.diagnostics] == [
        f'Include tag\'s filename spec "{pattern}" matched no files.']


def test_include_namespace(tmp_path: Path) -> None:
    write(tmp_path / "lib.xacro", '<xacro:property name="p" value="1"/>'
                                  '<xacro:macro name="m"><m v="${p}"/></xacro:macro>')
    top = write(tmp_path / "top.xacro", '<xacro:include filename="lib.xacro" ns="lib"/>'
                                        '<xacro:lib.m/><x v="${lib.p}"/>')
    assert expand(top) == inner('<m v="1"/>', '<x v="1"/>')


def test_include_namespace_hides_names(tmp_path: Path) -> None:
    write(tmp_path / "lib.xacro", '<xacro:property name="p" value="1"/>'
                                  '<xacro:macro name="m"/>')
    top = write(tmp_path / "top.xacro", '<xacro:include filename="lib.xacro" ns="lib"/><xacro:m/>')
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    assert info.value.message == "unknown macro name: xacro:m"
    write(top, '<xacro:include filename="lib.xacro" ns="lib"/><x v="${p}"/>')
    with pytest.raises(XacroError, match="name 'p' is not defined"):
        expand_file(str(top))


def test_include_cycle(tmp_path: Path) -> None:
    write(tmp_path / "a.xacro", '<xacro:include filename="b.xacro"/>')
    write(tmp_path / "b.xacro", '\n<xacro:include filename="a.xacro"/>')
    top = str(tmp_path / "a.xacro")
    with pytest.raises(XacroError) as info:
        expand_file(top)
    b = os.path.join(str(tmp_path), "b.xacro")
    a = os.path.join(str(tmp_path), "a.xacro")
    assert info.value.message == f"file includes itself: {top} -> {b} -> {a}"
    assert (info.value.file, info.value.line, info.value.column) == (b, 2, 26)


def test_an_include_cycle_through_a_hard_link_is_found(tmp_path: Path) -> None:
    """A file is known by its device and inode: another name for the same file is the same file."""
    top = write(tmp_path / "a.xacro", '<xacro:include filename="other_name.xacro"/>')
    os.link(top, tmp_path / "other_name.xacro")
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    other = os.path.join(str(tmp_path), "other_name.xacro")
    assert info.value.message == f"file includes itself: {top} -> {other}"


def test_an_include_cycle_through_a_symlinked_folder_is_found(tmp_path: Path) -> None:
    (tmp_path / "real").mkdir()
    (tmp_path / "alias").symlink_to(tmp_path / "real")
    alias = tmp_path / "alias" / "a.xacro"
    top = write(tmp_path / "real" / "a.xacro", f'<xacro:include filename="{alias}"/>')
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    assert info.value.message == f"file includes itself: {top} -> {alias}"


def test_include_self(tmp_path: Path) -> None:
    top = write(tmp_path / "self.xacro", '<xacro:include filename="self.xacro"/>')
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    assert info.value.message == f"file includes itself: {top} -> {top}"


def test_same_file_included_twice_is_no_cycle(tmp_path: Path) -> None:
    write(tmp_path / "part.xacro", "<p/>")
    top = write(tmp_path / "top.xacro", '<xacro:include filename="part.xacro"/>'
                                        '<xacro:include filename="part.xacro"/>')
    assert expand(top) == inner("<p/>", "<p/>")


def test_include_missing_file(tmp_path: Path) -> None:
    top = write(tmp_path / "top.xacro", '\n<xacro:include filename="missing.xacro"/>')
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    missing = os.path.join(str(tmp_path), "missing.xacro")
    assert info.value.message == f"No such file or directory: {missing}"
    assert (info.value.line, info.value.column, info.value.pos.end) == (2, 26, 38)


def test_include_optional_missing_file(tmp_path: Path) -> None:
    top = write(tmp_path / "top.xacro", '<xacro:include filename="missing.xacro" optional="true"/><z/>')
    assert expand(top) == inner("<z/>")


def test_include_children_warn(tmp_path: Path) -> None:
    write(tmp_path / "part.xacro", "<p/>")
    top = write(tmp_path / "top.xacro", '<xacro:include filename="part.xacro"><c/></xacro:include>')
    result = expand_file(str(top))
    assert strip_banner(result.text) == inner("<p/>")
    assert [d.message for d in result.diagnostics] == [
        "Child elements of a <xacro:include> tag are ignored"]


def test_include_filename_from_property_and_package(tmp_path: Path) -> None:
    write(tmp_path / "pkg" / "urdf" / "part.xacro", "<p/>")
    top = write(tmp_path / "top.xacro", '<xacro:property name="f" value="urdf/part.xacro"/>'
                                        '<xacro:include filename="$(find pkg)/${f}"/>')
    assert expand(top, packages={"pkg": str(tmp_path / "pkg")}) == inner("<p/>")


def test_include_lifts_namespace_declarations(tmp_path: Path) -> None:
    (tmp_path / "part.xacro").write_text(f'<robot {NS} xmlns:g="urn:g"><g:x/></robot>')
    top = write(tmp_path / "top.xacro", '<xacro:include filename="part.xacro"/>')
    assert expand(top) == '<robot xmlns:g="urn:g">\n  <g:x/>\n</robot>\n'


def test_include_inconsistent_namespace_warns(tmp_path: Path) -> None:
    (tmp_path / "part.xacro").write_text(f'<robot {NS} xmlns:g="urn:other"/>')
    (tmp_path / "top.xacro").write_text(f'<robot {NS} xmlns:g="urn:g">'
                                        '<xacro:include filename="part.xacro"/></robot>')
    result = expand_file(str(tmp_path / "top.xacro"))
    assert 'xmlns:g="urn:g"' in result.text
    assert result.diagnostics[0].message.startswith(
        "inconsistent namespace redefinitions for xmlns:g:\n old: urn:g\n new: urn:other")


def test_include_depth_limit(tmp_path: Path) -> None:
    write(tmp_path / "c.xacro", "<c/>")
    write(tmp_path / "b.xacro", '<xacro:include filename="c.xacro"/>')
    top = write(tmp_path / "a.xacro", '<xacro:include filename="b.xacro"/>')
    assert expand(top, max_include_depth=2) == inner("<c/>")
    with pytest.raises(XacroError) as info:
        expand_file(str(top), max_include_depth=1)
    assert info.value.message == "includes are nested more than 1 deep"


def test_include_missing_filename() -> None:
    assert fails("<xacro:include/>").message == "xacro:include: missing attribute 'filename'"


# -- xacro:arg ---------------------------------------------------------------------------------------

def test_arg_default_and_mapping() -> None:
    body = '<xacro:arg name="x" default="d"/><a v="$(arg x)"/>'
    assert out(body) == inner('<a v="d"/>')
    assert out(body, mappings={"x": "m"}) == inner('<a v="m"/>')


def test_arg_default_is_evaluated() -> None:
    body = ('<xacro:arg name="a" default="${1+1}"/><xacro:arg name="b" default="$(arg a)_x"/>'
            '<a v="$(arg b)"/>')
    assert out(body) == inner('<a v="2_x"/>')


def test_arg_first_declaration_wins() -> None:
    body = '<xacro:arg name="x" default="1"/><xacro:arg name="x" default="2"/><a v="$(arg x)"/>'
    result = expand_string(robot(body))
    assert strip_banner(result.text) == inner('<a v="1"/>')
    assert result.args == {"x": "1"}


def test_arg_used_before_declaration_is_undefined() -> None:
    err = fails('<a v="$(arg x)"/><xacro:arg name="x" default="1"/>')
    assert err.message == "Undefined substitution argument x"


def test_arg_missing_default() -> None:
    assert fails('<xacro:arg name="x"/>').message == "xacro:arg: missing attribute 'default'"


# -- xacro:element / xacro:attribute ----------------------------------------------------------------

def test_element_with_computed_name() -> None:
    body = """<xacro:element xacro:name="${'li' + 'nk'}" name="x"><c/></xacro:element>"""
    assert out(body) == inner('<link name="x">', "  <c/>", "</link>")


def test_element_attributes_are_evaluated() -> None:
    assert out('<xacro:element xacro:name="j" v="${2*2}"/>') == inner('<j v="4"/>')


def test_element_named_as_macro_calls_it() -> None:
    body = '<xacro:macro name="m" params="a"><z a="${a}"/></xacro:macro><xacro:element xacro:name="xacro:m" a="1"/>'
    assert out(body) == inner('<z a="1"/>')


def test_element_empty_name() -> None:
    assert fails('<xacro:element xacro:name=""/>').message == "xacro:element: empty name"


def test_element_name_not_text() -> None:
    assert fails('<xacro:element xacro:name="${3}"/>').message == \
        "xacro:element: the name must be text, not int (3)"


def test_element_missing_name() -> None:
    assert fails("<xacro:element/>").message == "xacro:element: missing attribute 'xacro:name'"


ATTRIBUTE_CASES = [
    ("computed", """<x><xacro:attribute name="a" value="${'v' * 2}"/></x>""", inner('<x a="vv"/>')),
    # the reference crashes on a truthy non-text value; we write its str
    ("non-text value", '<x><xacro:attribute name="a" value="${1+1}"/></x>', inner('<x a="2"/>')),
    ("overrides", '<x a="1"><xacro:attribute name="a" value="9"/></x>', inner('<x a="9"/>')),
    ("sorted", '<x b="1"><xacro:attribute name="a" value="2"/></x>', inner('<x a="2" b="1"/>')),
    ("name from expression", """<x><xacro:attribute name="${'n' + 'm'}" value="v"/></x>""",
     inner('<x nm="v"/>')),
    ("falsy non-text value is written as nothing", '<x><xacro:attribute name="a" value="${0}"/></x>',
     inner('<x a=""/>')),
    ("in a macro body it sets the discarded body element, not the caller's",
     '<xacro:macro name="m"><xacro:attribute name="a" value="m"/></xacro:macro><x><xacro:m/></x>',
     inner('<x/>')),
]


@pytest.mark.parametrize("body, expected", [c[1:] for c in ATTRIBUTE_CASES],
                         ids=[c[0] for c in ATTRIBUTE_CASES])
def test_attribute(body: str, expected: str) -> None:
    assert out(body) == expected


def test_attribute_empty_name() -> None:
    assert fails('<x><xacro:attribute name="" value="1"/></x>').message == \
        "xacro:attribute: empty name"


def test_attribute_missing_value() -> None:
    assert fails('<x><xacro:attribute name="a"/></x>').message == \
        "xacro:attribute: missing attribute 'value'"


# -- xacro:call -------------------------------------------------------------------------------------------

def test_call_by_name() -> None:
    body = ('<xacro:macro name="m" params="a"><z a="${a}"/></xacro:macro>'
            """<xacro:property name="which" value="m"/><xacro:call macro="${which}" a="1"/>""")
    assert out(body) == inner('<z a="1"/>')


def test_call_passes_blocks() -> None:
    body = ('<xacro:macro name="m" params="*b"><w><xacro:insert_block name="b"/></w></xacro:macro>'
            '<xacro:call macro="m"><k/></xacro:call>')
    assert out(body) == inner("<w>", "  <k/>", "</w>")


def test_call_unknown_macro() -> None:
    err = fails('<xacro:call macro="nope"/>')
    assert err.message == "unknown macro name: xacro:nope"


def test_call_missing_macro() -> None:
    assert fails("<xacro:call/>").message == "xacro:call: missing attribute 'macro'"
    assert fails('<xacro:call macro=""/>').message == "xacro:call is missing the 'macro' attribute"


# -- comments ----------------------------------------------------------------------------------------------

COMMENT_CASES = [
    ("eval-comments evaluates the following comments",
     "<!-- xacro:eval-comments --><!-- v=${1+1} -->", inner("<!-- v=2 -->")),
    ("eval-comments:off stops it",
     "<!-- xacro:eval-comments --><!-- ${1} --><!-- xacro:eval-comments:off --><!-- ${2} -->",
     inner("<!-- 1 -->", "<!-- ${2} -->")),
    ("eval-comments:on", "<!-- xacro:eval-comments:on --><!-- ${3} -->", inner("<!-- 3 -->")),
    ("text stops it", "<!-- xacro:eval-comments -->text<!-- ${1} -->",
     inner("text", "<!-- ${1} -->")),
    ("whitespace does not stop it", "<!-- xacro:eval-comments -->\n   <!-- ${1} -->",
     inner("<!-- 1 -->")),
    ("an element stops it", "<!-- xacro:eval-comments --><a/><!-- ${1} -->",
     inner("<a/>", "<!-- ${1} -->")),
    ("it is scoped to its element",
     "<a><!-- xacro:eval-comments --><!-- ${1} --></a><!-- ${2} -->",
     inner("<a>", "  <!-- 1 -->", "</a>", "<!-- ${2} -->")),
    ("without it comments are left alone", "<!-- ${1/0} -->", inner("<!-- ${1/0} -->")),
    ("a comment directly before a xacro tag is removed",
     '\n  <!-- doc -->\n  <xacro:property name="a" value="1"/>\n  <link/>\n', inner("<link/>")),
    ("a blank line keeps it",
     '\n  <!-- doc -->\n\n  <xacro:property name="a" value="1"/>\n  <link/>\n',
     inner("<!-- doc -->", "<link/>")),
    ("all consecutive comments are removed",
     '\n  <!-- a -->\n  <!-- b --><!-- c -->\n  <xacro:arg name="x" default="1"/>\n  <link/>\n',
     inner("<link/>")),
    ("before a macro definition and a call",
     '\n  <!-- d -->\n  <xacro:macro name="m"><k/></xacro:macro>\n  <!-- c -->\n  <xacro:m/>\n',
     inner("<k/>")),
    ("a comment before a plain element is kept", "\n  <!-- doc -->\n  <link/>\n",
     inner("<!-- doc -->", "<link/>")),
    ("the marker after a xacro tag protects what the tag produced",
     '\n  <link/>\n  <xacro:if value="true"><!-- inner --></xacro:if>\n'
     '  <xacro:property name="b" value="2"/>\n', inner("<link/>", "<!-- inner -->")),
    ("no marker for the first child: its output comment is removed by the next tag",
     '<xacro:if value="true"><!-- inner --></xacro:if><xacro:property name="b" value="2"/>',
     inner()),
]


@pytest.mark.parametrize("body, expected", [c[1:] for c in COMMENT_CASES],
                         ids=[c[0] for c in COMMENT_CASES])
def test_comments(body: str, expected: str) -> None:
    assert out(body) == expected


def test_error_in_eval_comment() -> None:
    err = fails("\n<!-- xacro:eval-comments -->\n<!-- val ${nope} -->")
    assert err.message == "name 'nope' is not defined"


def test_error_in_eval_comment_is_located_in_it() -> None:
    err = fails("\n<!-- xacro:eval-comments -->\n<!-- val ${nope} -->")
    assert (err.line, err.column, err.pos.end) == (3, 10, 16)


def test_error_in_text_is_located() -> None:
    err = fails("\n  <a>text ${1/0} more</a>")
    assert (err.line, err.column, err.pos.end) == (2, 11, 16)


# -- targetNamespace and xacro attributes --------------------------------------------------------------

def test_target_namespace_becomes_xmlns() -> None:
    text = process_string(f'<robot {NS} xacro:targetNamespace="urn:t" name="r"><a/></robot>')
    assert strip_banner(text) == '<robot name="r" xmlns="urn:t">\n  <a/>\n</robot>\n'


def test_xacro_namespace_and_attributes_are_dropped() -> None:
    assert out('<a xacro:foo="1" b="2"/>') == inner('<a b="2"/>')
    assert "xmlns:xacro" not in process_string(robot(""))


# -- provenance: Element.pos and Element.frame of the output ------------------------------------------

def find(element: Element, tag: str) -> Element:
    """The first element called `tag` below `element` (depth first)."""
    for child in element.elements():
        if child.tag == tag:
            return child
        try:
            return find(child, tag)
        except LookupError:
            pass
    raise LookupError(tag)


def at(pos: Any) -> tuple[str, int, int]:
    return pos.path, pos.line, pos.col


MACROS = (f"<robot {NS}>\n"
          '<xacro:macro name="inner">\n'
          "  <deep/>\n"
          "</xacro:macro>\n"
          '<xacro:macro name="outer" params="*b">\n'
          "  <shallow/>\n"
          "  <xacro:inner/>\n"
          '  <xacro:insert_block name="b"/>\n'
          "</xacro:macro>\n"
          "<top/>\n"
          "<xacro:outer>\n"
          "  <blk/>\n"
          "</xacro:outer>\n"
          "</robot>")


def test_top_level_output_has_source_position_and_no_frame() -> None:
    root = expand_string(MACROS, "m.xacro").document.root
    top = find(root, "top")
    assert at(top.pos) == ("m.xacro", 10, 1)
    assert top.frame is None
    assert root.frame is None and at(root.pos) == ("m.xacro", 1, 1)


def test_macro_output_has_the_macro_frame() -> None:
    root = expand_string(MACROS, "m.xacro").document.root
    shallow = find(root, "shallow")
    assert at(shallow.pos) == ("m.xacro", 6, 3)        # where it is written in the body
    frame = shallow.frame
    assert (frame.kind, frame.name) == ("macro", "outer")
    assert at(frame.call) == ("m.xacro", 11, 1)
    assert at(frame.defined) == ("m.xacro", 5, 1)
    assert frame.parent is None


def test_nested_macro_output_has_the_chain() -> None:
    root = expand_string(MACROS, "m.xacro").document.root
    deep = find(root, "deep")
    assert at(deep.pos) == ("m.xacro", 3, 3)
    assert [(f.kind, f.name, f.call.line) for f in deep.frame.chain()] == [
        ("macro", "inner", 7), ("macro", "outer", 11)]
    assert at(deep.frame.defined) == ("m.xacro", 2, 1)


def test_inserted_block_keeps_the_callers_position() -> None:
    root = expand_string(MACROS, "m.xacro").document.root
    blk = find(root, "blk")
    assert at(blk.pos) == ("m.xacro", 12, 3)
    assert blk.frame.name == "outer"


def test_included_output_has_the_include_frame(tmp_path: Path) -> None:
    part = tmp_path / "part.xacro"
    part.write_text(f"<robot {NS}>\n"
                    '  <xacro:macro name="m"><made/></xacro:macro>\n'
                    "  <plain/>\n"
                    "  <xacro:m/>\n"
                    "</robot>")
    top = tmp_path / "top.xacro"
    top.write_text(f"<robot {NS}>\n"
                   '  <xacro:include filename="part.xacro"/>\n'
                   "  <xacro:m/>\n"
                   "</robot>")
    root = expand_file(str(top)).document.root
    plain, made_inside, made_outside = root.elements()
    part_name = os.path.join(str(tmp_path), "part.xacro")
    assert at(plain.pos) == (part_name, 3, 3)
    assert (plain.frame.kind, plain.frame.name) == ("include", part_name)
    assert at(plain.frame.call) == (str(top), 2, 3)
    # a macro called inside the included file: macro frame, then the include frame
    assert [(f.kind, f.name) for f in made_inside.frame.chain()] == [
        ("macro", "m"), ("include", part_name)]
    assert at(made_inside.frame.call) == (part_name, 4, 3)
    # the same macro called from the top file: defined in the part, called in the top file
    assert [(f.kind, f.name) for f in made_outside.frame.chain()] == [("macro", "m")]
    assert at(made_outside.frame.defined) == (part_name, 2, 3)
    assert at(made_outside.frame.call) == (str(top), 3, 3)
    assert at(made_outside.pos) == (part_name, 2, 25)


def test_error_in_included_macro_stack(tmp_path: Path) -> None:
    part = tmp_path / "part.xacro"
    part.write_text(f'<robot {NS}>\n<xacro:macro name="m">\n<x v="${{1/0}}"/>\n</xacro:macro>\n'
                    "<xacro:m/>\n</robot>")
    top = tmp_path / "top.xacro"
    top.write_text(f'<robot {NS}>\n  <xacro:include filename="part.xacro"/>\n</robot>')
    with pytest.raises(XacroError) as info:
        expand_file(str(top))
    part_name = os.path.join(str(tmp_path), "part.xacro")
    assert at(info.value.pos) == (part_name, 3, 7)
    assert info.value.stack == [f"  in macro 'm' (defined at {part_name}:2:1)",
                                f"  called from {part_name}:5:1",
                                f"  included from {top}:2:3"]


def test_conditional_and_element_output_positions() -> None:
    root = expand_string(f'<robot {NS}>\n<xacro:if value="1">\n  <kept/>\n</xacro:if>\n'
                         '<xacro:element xacro:name="made"/>\n</robot>', "c.xacro").document.root
    kept, made = root.elements()
    assert at(kept.pos) == ("c.xacro", 3, 3) and kept.frame is None
    assert at(made.pos) == ("c.xacro", 5, 1) and made.tag == "made"


# -- direct expansion of macro bodies, conditionals and **blocks (no copy per level) -------------

DEEP = """<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="down" params="n">
    <!-- level ${n} -->
    <xacro:if value="${n > 0}">
      <l n="${n}"/>
      <!-- before the call -->
      <xacro:down n="${n - 1}"/>
    </xacro:if>
  </xacro:macro>
  <!-- removed: directly before a xacro tag -->
  <xacro:down n="3"/>
  <after/>
</robot>"""


def test_recursive_expansion_keeps_the_references_comment_rules() -> None:
    text = process_string(DEEP)
    # the comment directly before each recursive call goes; the first comment of each body,
    # directly before the xacro:if of that body, goes too; the one before the top call goes
    assert "before the call" not in text
    assert "removed: directly" not in text
    assert "level" not in text
    assert [line.strip() for line in text.splitlines() if line.strip().startswith("<l ")] == [
        '<l n="3"/>', '<l n="2"/>', '<l n="1"/>']
    assert text.index('<l n="1"/>') < text.index("<after/>")


def test_attribute_inside_a_conditional_in_a_macro_does_not_reach_the_caller() -> None:
    doc = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r"><xacro:macro name="m">'
           '<xacro:if value="1"><xacro:attribute name="a" value="x"/><c/></xacro:if></xacro:macro>'
           '<p><xacro:m/></p></robot>')
    assert "<p>" in process_string(doc) and 'a="x"' not in process_string(doc)


@pytest.mark.parametrize("value", ["${0.5}", "${1 == 1}", "${10 ** 15}", "${[1, 2]}"])
def test_attribute_values_are_written_by_the_policy_rule_under_a_tiny_string_limit(value: str) -> None:
    """An attribute writes quick numbers itself; under a string limit below the longest
    float's text it refuses what Policy.text refuses, at the attribute."""
    err = fails(f'<a v="{value}"/>', max_string_length=10)
    assert "max-string-length" in err.message
    assert err.pos is not None and err.pos.col > 1


@pytest.mark.parametrize("value, written", [
    ("${0.5}", "0.5"), ("${1 == 1}", "True"), ("${-12}", "-12"), ("${10 ** 20}", "100000000000000000000"),
    ("${[1, 2]}", "[1, 2]"),
])
def test_attribute_values_are_written_as_python_writes_them(value: str, written: str) -> None:
    assert out(f'<a v="{value}"/>') == inner(f'<a v="{written}"/>')


def test_a_parsed_arg_tag_keeps_its_attributes_but_not_its_value(monkeypatch: pytest.MonkeyPatch) -> None:
    """An arg tag read once keeps its name and default text (Element.read), and each run still
    takes the value given, or evaluates the default then (here an environment variable that
    changes between runs); one with an unknown attribute warns at every run."""
    body = ('<xacro:arg name="side" default="$(optenv XACROKIT_TEST_SIDE left)"/>'
            '<xacro:arg name="odd" default="1" bogus="x"/><l side="$(arg side)" odd="$(arg odd)"/>')
    monkeypatch.delenv("XACROKIT_TEST_SIDE", raising=False)
    assert out(body) == inner('<l odd="1" side="left"/>')
    monkeypatch.setenv("XACROKIT_TEST_SIDE", "right")
    assert out(body) == inner('<l odd="1" side="right"/>')
    assert out(body, mappings={"side": "rear", "odd": "2"}) == inner('<l odd="2" side="rear"/>')
    for _ in range(2):
        assert warnings_of(body) == ["xacro:arg: unknown attribute(s): bogus"]


def test_if_unless_and_insert_block_keep_their_attributes_once_read() -> None:
    """Element.read of a clean if/unless/insert_block tag is its attribute values (read_once);
    one with an unknown attribute still warns at every use, and the values are evaluated
    anew each time."""
    from xacrokit import loader
    from xacrokit.source import SourceFile
    body = ('<xacro:macro name="m" params="on *b"><xacro:if value="${on}"><xacro:insert_block name="b"/>'
            '</xacro:if><xacro:unless value="${on}" odd="1"><off/></xacro:unless></xacro:macro>'
            '<xacro:m on="1"><x/></xacro:m><xacro:m on="0"><y/></xacro:m><xacro:m on="1"><z/></xacro:m>')
    for _ in range(2):   # the second run shares the parsed tree and its notes
        assert out(body) == inner("<x/>", "<off/>", "<z/>")
        assert warnings_of(body) == ["xacro:unless: unknown attribute(s): odd"] * 3
    text = robot(body)
    process_string(text, "read-once.xacro")
    macro = loader.parse_shared(SourceFile("read-once.xacro", text)).root.children[0]
    if_tag, unless_tag = macro.children
    assert if_tag.read == ["${on}"] and if_tag.children[0].read == ["b"]
    assert unless_tag.read is None
