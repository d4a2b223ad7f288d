"""Unit tests for xacrokit.macros: the `params` syntax and the Macro record."""

from __future__ import annotations

import pytest

from xacrokit.dom import Element
from xacrokit.macros import Macro, parse_params
from xacrokit.source import Pos, SourceFile

Spec = tuple  # (forwarded name or None, default or None)


@pytest.mark.parametrize("text, names", [
    ("a b c", ["a", "b", "c"]),
    ("  a   b ", ["a", "b"]),
    ("\ta\n b", ["a", "b"]),
    ("single", ["single"]),
])
def test_plain_names(text: str, names: list[str]) -> None:
    """Whitespace-separated names without defaults, in order."""
    assert parse_params(text) == (names, {})


@pytest.mark.parametrize("text", ["", " ", "   \n\t "])
def test_empty_or_whitespace_only_params(text: str) -> None:
    """No text, or only whitespace, means no parameters (the reference crashes on the latter)."""
    assert parse_params(text) == ([], {})


@pytest.mark.parametrize("text, names, defaults", [
    ("a:=1 b=2", ["a", "b"], {"a": (None, "1"), "b": (None, "2")}),
    ("a := 1", ["a"], {"a": (None, "1")}),
    ("x a:=1 y", ["x", "a", "y"], {"a": (None, "1")}),
    ("a:=1.5e3", ["a"], {"a": (None, "1.5e3")}),
])
def test_defaults_with_both_operators(text: str, names: list[str], defaults: dict[str, Spec]) -> None:
    """`:=` and `=` both give a default; spaces around the operator are allowed."""
    assert parse_params(text) == (names, defaults)


@pytest.mark.parametrize("text, default", [
    ("a:='x y' b", "'x y'"),
    ('a:="x y" b', '"x y"'),
    ("a:=pre'x y'post b", "pre'x y'post"),
    ("a:='' b", "''"),
])
def test_quoted_defaults_keep_spaces_and_quotes(text: str, default: str) -> None:
    """Quoted runs may contain spaces; the quotes stay in the default text."""
    names, defaults = parse_params(text)
    assert names == ["a", "b"]
    assert defaults == {"a": (None, default)}


@pytest.mark.parametrize("text, default", [
    ("a:=${1 + 2} b", "${1 + 2}"),
    ("a:=$(arg x) b", "$(arg x)"),
    ("a:=${x * 2}${y} b", "${x * 2}${y}"),
    ("a:=${ [1, 2] } b", "${ [1, 2] }"),
])
def test_expression_defaults_keep_spaces(text: str, default: str) -> None:
    """`${…}` and `$(…)` defaults may contain spaces."""
    assert parse_params(text) == (["a", "b"], {"a": (None, default)})


@pytest.mark.parametrize("text, spec", [
    ("a:=^", ("a", None)),
    ("a=^", ("a", None)),
    ("a:=^|3", ("a", "3")),
    ("a:=^|${x + 1}", ("a", "${x + 1}")),
    ("a:=^|'p q'", ("a", "'p q'")),
    ("a:=^|", ("a", None)),
])
def test_forwarding(text: str, spec: Spec) -> None:
    """`^` forwards the caller's property of the same name; `^|d` adds a fallback default."""
    assert parse_params(text) == (["a"], {"a": spec})


def test_forwarding_mixed_with_others() -> None:
    """Forwarded, defaulted and plain parameters can be mixed."""
    names, defaults = parse_params("p a:=^ b:=^|2 c:=3 *blk")
    assert names == ["p", "a", "b", "c", "*blk"]
    assert defaults == {"a": ("a", None), "b": ("b", "2"), "c": (None, "3")}


@pytest.mark.parametrize("text, names", [
    ("*block", ["*block"]),
    ("**blocks", ["**blocks"]),
    ("a *b **c", ["a", "*b", "**c"]),
])
def test_block_parameters(text: str, names: list[str]) -> None:
    """Block parameters keep their `*`/`**` markers in the name and have no defaults."""
    assert parse_params(text) == (names, {})


def test_empty_default() -> None:
    """`a:=` at the end declares a default entry with no value."""
    assert parse_params("a:=") == (["a"], {"a": (None, None)})


def test_space_after_operator_takes_next_word_as_default() -> None:
    """As in xacro, `a:= b` means a defaults to 'b' (the default may follow spaces)."""
    assert parse_params("a:= b") == (["a"], {"a": (None, "b")})
    # ... and a following `c:='x y'` is swallowed whole as a's default
    assert parse_params("a:= c:='x y' d") == (["a", "d"], {"a": (None, "c:='x y'")})


def _body(params: str) -> Element:
    source = SourceFile("m.xacro", f'<xacro:macro name="m" params="{params}"/>')
    return Element("xacro:macro", {"name": "m", "params": params}, [], Pos(source, 1, 1))


def test_macro_define_records_body_params_and_history() -> None:
    """define() stores the body, its position, the parsed params and the defining file."""
    macro = Macro("m")
    body = _body("a b:=1")
    macro.define(body, "a b:=1", "m.xacro")
    assert macro.body is body
    assert macro.pos == body.pos
    assert macro.params == ["a", "b"]
    assert macro.defaults == {"b": (None, "1")}
    assert macro.history == ["m.xacro"]


def test_macro_redefinition_replaces_params_and_extends_history() -> None:
    """A second definition replaces the parameters and appends to the history."""
    macro = Macro("m")
    macro.define(_body("a b:=1"), "a b:=1", "one.xacro")
    macro.define(_body("c"), "c", "two.xacro")
    assert macro.params == ["c"]
    assert macro.defaults == {}
    assert macro.history == ["one.xacro", "two.xacro"]


def test_macro_without_params_attribute() -> None:
    """params=None (no attribute) means no parameters."""
    macro = Macro("m")
    macro.define(_body(""), None, None)
    assert (macro.params, macro.defaults) == ([], {})


@pytest.mark.parametrize("params", [
    "a b c",
    "a b:=1 c:=^ d:=^|2 *e **f",
    "x:='p q' y:=${1 + 2}",
])
def test_signature_round_trips(params: str) -> None:
    """signature() writes the params back in a form that parses to the same result."""
    macro = Macro("m")
    macro.define(_body(params), params, None)
    assert macro.signature() == params
    assert parse_params(macro.signature()) == (macro.params, macro.defaults)


def test_signature_normalises_operators() -> None:
    """`=` defaults are written as `:=`."""
    macro = Macro("m")
    macro.define(_body("a=1"), "a=1", None)
    assert macro.signature() == "a:=1"


# -- the hand-written parameter matcher against the regular expression it stands for ---------

import re  # noqa: E402

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from xacrokit.macros import match_param_with_default  # noqa: E402

SPEC_DEFAULT = r"""\$\{.*?\}|\$\(.*?\)|(?:'.*?'|\".*?\"|[^\s'\"]+)+|"""
SPEC_PARAM = re.compile(r"^\s*([^\s:=]+?)\s*:?=\s*(\^\|?)?(" + SPEC_DEFAULT + r")(?:\s+|$)(.*)")


def spec_match(text: str) -> tuple[str, str | None, str, str] | None:
    match = SPEC_PARAM.match(text)
    return match.groups() if match else None   # type: ignore[return-value]


@settings(max_examples=5000, deadline=None)
@given(st.text(alphabet="ab :=^|'\"${}()\n\t\u00a0", max_size=20))
def test_param_matcher_equals_the_regular_expression(text: str) -> None:
    assert match_param_with_default(text) == spec_match(text)


@pytest.mark.parametrize("text", [
    "a:=1", "a:=1 b", " a := ^|x rest", "a=^", "a:=^|", "a:=${x y} b", "a:=${x}y} b",
    "a:=$(arg x) b", "a:='x y' b", "a:='x'\"y z\"w b", "a:='open", "a:= 'open", "a:=''", "a:=",
    "a:=\n b", "a:=1\nb c\nd", "a:x", "=1", "a :=1", "a:=^|${}", "a:=${", "a:=x'y' z",
    "a:=" + "'b'" * 200 + " c",
])
def test_param_matcher_equals_the_expression_on_edges(text: str) -> None:
    assert match_param_with_default(text) == spec_match(text)


def spec_parse_params(text: str) -> tuple[list[str], dict[str, tuple[str | None, str | None]]]:
    """parse_params as it reads with the regular expression: match, keep the rest, repeat."""
    names: list[str] = []
    defaults: dict[str, tuple[str | None, str | None]] = {}
    while text and not text.isspace():
        match = SPEC_PARAM.match(text)
        if match:
            name, forward, default, text = match.groups()
            defaults[name] = (name if forward else None, default or None)
        else:
            words = text.lstrip().split(None, 1)
            name, text = words[0], words[1] if len(words) > 1 else ""
        names.append(name)
    return names, defaults


@settings(max_examples=5000, deadline=None)
@given(st.text(alphabet="ab :=^|'\"${}()\n\t", max_size=28))
def test_parse_params_equals_the_regular_expression_reading(text: str) -> None:
    assert parse_params(text) == spec_parse_params(text)


@pytest.mark.parametrize("text", [
    "a:=" + "x" * 50000 + "'",          # a run that cannot end: the regex engine never returns
    "a:=" + "'x'y" * 10000 + "'",       # runs of quotes whose last one is unmatched
    "c:=${x}y " * 5000,                 # ${ closers that never end a default
    "d:=\"x\"'y" * 8000,
])
def test_hostile_params_are_read_at_all(text: str) -> None:
    names, _ = parse_params(text)   # returns (no timing here: the security suite bounds the time)
    assert names and all(names)


# -- whether a body can define macros ----------------------------------------------------------------

@pytest.mark.parametrize("tag, defines", [
    ("xacro:macro", True), ("xacro:include", True), ("xacro:insert_block", True),
    ("xacro:element", True), ("xacro:if", False), ("xacro:property", False), ("xacro:call", False),
    ("xacro:other_macro", False), ("link", False),
])
def test_a_body_may_define_macros_through_these_tags_at_any_depth(tag: str, defines: bool) -> None:
    from xacrokit.macros import may_define_macros
    deep = Element("xacro:macro", {}, [Element("link", {}, [Element("xacro:if", {}, [Element(tag)])])])
    assert may_define_macros(deep) is defines
    macro = Macro("m")
    macro.define(deep, None, None)
    assert macro.may_define is defines


@settings(max_examples=3000, deadline=None)
@given(st.text(alphabet="ab1*:=.- \t\n'$^", max_size=16))
def test_plain_params_are_read_as_the_full_rule_reads_them(text: str) -> None:
    """The word-by-word reading of plain params texts gives exactly the full rule's result."""
    from xacrokit.macros import _parse_params, _plain_params
    plain = _plain_params(text)
    if plain is not None:
        assert plain == _parse_params(text)
    assert parse_params(text) == _parse_params(text)


@pytest.mark.parametrize("text", ["a b:=1 c=2 *origin", "x:=1.5 y:=a:b z=b=c", "a:b=1 q", "**body"])
def test_plain_params_take_the_quick_way(text: str) -> None:
    from xacrokit.macros import _plain_params
    assert _plain_params(text) is not None


def test_param_names_are_interned_as_the_names_in_compiled_code() -> None:
    """A macro's scope is then searched by identity first: the names are the interned strings."""
    import sys
    text = "".join(["wid", "th len:=", "2 *bl", "ock fw:=^|3"])   # built at run time: not interned
    names, defaults = parse_params(text)
    assert names == ["width", "len", "*block", "fw"]
    assert all(name is sys.intern(name) for name in names)
    assert all(name is sys.intern(name) for name in defaults)
    assert defaults["fw"][0] is sys.intern("fw")   # the forwarded name too
