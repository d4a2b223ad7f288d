"""Unit tests for xacrokit.symbols: literal typing, booleans and the Scope table."""

from __future__ import annotations

import math
import re
import sys
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from xacrokit import symbols
from xacrokit.api import process_string
from xacrokit.dom import Element
from xacrokit.errors import XacroError
from xacrokit.source import Pos, SourceFile
from xacrokit.symbols import CHAIN_DEPTH, Scope, Unevaluated, boolean, literal

_REF = re.compile(r"\$\{(\w+)\}")


class FakeOptions:
    """The one option a scope reads."""

    def __init__(self, max_property_depth: int) -> None:
        self.max_property_depth = max_property_depth


class FakeHost:
    """A minimal Host: `${name}` references are looked up in the scope, everything else is text."""

    def __init__(self, watching: bool = False, max_property_depth: int = 100) -> None:
        self.watching = watching
        self.options = FakeOptions(max_property_depth)
        self.property_depth = 0
        self.warnings: list[str] = []
        self.uses: list[tuple[Scope, str, Any]] = []
        self.definitions: list[tuple[Scope, str, Any, Any]] = []
        self.evaluated: list[tuple[str, Scope]] = []

    def eval_text(self, text: str, scope: Scope) -> Any:
        self.evaluated.append((text, scope))
        whole = _REF.fullmatch(text)
        if whole:
            return scope[whole.group(1)]
        return _REF.sub(lambda m: str(scope[m.group(1)]), text)

    def warn(self, message: str) -> None:
        self.warnings.append(message)

    def leading_name(self, text: str) -> tuple[str | None, str | None, Any]:
        # the first `${name}` is looked up before anything else (see eval_text)
        first = _REF.search(text)
        return (first.group(1), first.group(0), None) if first else (None, None, None)

    def eval_planned(self, text: str, plan: Any, scope: Scope) -> Any:
        return self.eval_text(text, scope)

    def passed_through(self, err: XacroError, token: Any) -> None:
        err.notes.append(f"through {token}")

    def on_use(self, scope: Scope, key: str, value: Any) -> None:
        self.uses.append((scope, key, value))

    def on_define(self, scope: Scope, key: str, value: Any, where: Any) -> None:
        self.definitions.append((scope, key, value, where))


@pytest.fixture
def host() -> FakeHost:
    return FakeHost()


@pytest.fixture
def top(host: FakeHost) -> Scope:
    """A document-level scope below a tiny globals dict."""
    return Scope({"pi": math.pi, "len": len}, host)


# -- literal() -------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("12", 12),
    ("-3", -3),
    (" 12 ", 12),          # int() accepts surrounding whitespace
    ("1.5", 1.5),
    ("1e3", 1000.0),
    (" 2.5\n", 2.5),
    ("true", True),
    ("True", True),
    ("false", False),
    ("False", False),
])
def test_literal_types_numbers_and_booleans(text: str, expected: Any) -> None:
    """Numbers become int (preferred) or float; the four boolean spellings become bools."""
    value = literal(text)
    assert value == expected
    assert type(value) is type(expected)


@pytest.mark.parametrize("text, expected", [
    ("inf", math.inf), ("-Infinity", -math.inf), ("+5", 5), (".5", 0.5), ("\u0663", 3),
    ("\t7", 7), ("1E-2", 0.01),
])
def test_literal_reads_every_spelling_python_reads(text: str, expected: Any) -> None:
    value = literal(text)
    assert value == expected and type(value) is type(expected)


def _literal_by_definition(value: str) -> Any:
    """xacro's rule spelled out plainly: quotes, '_', int, float, the four booleans."""
    if len(value) >= 2 and value[0] == "'" and value[-1] == "'":
        return value[1:-1]
    if "_" in value:
        return value
    for convert in (int, float):
        try:
            return convert(value)
        except ValueError:
            pass
    return {"true": True, "True": True, "false": False, "False": False}.get(value, value)


@given(st.one_of(st.text(max_size=8),
                 st.text(alphabet="0123456789+-.eEinfatyNIF _' \t\u0663", max_size=8)))
def test_literal_is_its_definition(text: str) -> None:
    """The shortcut for names (no failing conversions) changes no result."""
    expected = _literal_by_definition(text)
    value = literal(text)
    assert type(value) is type(expected)
    assert value == expected or (value != value and expected != expected)


@pytest.mark.parametrize("text", ["1_000", "1_0.5", "TRUE", "yes", "0x10", " true", "", "abc", "1 2",
                                  "infinite", "name", "\u00e9t\u00e9"])
def test_literal_keeps_other_text(text: str) -> None:
    """Text with `_` (Python would read 1_000 as a number) and non-literals stay text."""
    assert literal(text) == text
    assert type(literal(text)) is str


@pytest.mark.parametrize("text, expected", [
    ("'quoted'", "quoted"),
    ("'12'", "12"),          # quotes keep it text
    ("''", ""),
    ("'a b'", "a b"),
    ("'${x}'", "${x}"),
])
def test_literal_quoted_string_loses_quotes(text: str, expected: str) -> None:
    """A value in single quotes is the text between them, untyped."""
    assert literal(text) == expected
    assert type(literal(text)) is str


@pytest.mark.parametrize("text", ["'", "'abc", "abc'", '"x"'])
def test_literal_unbalanced_or_double_quotes_kept(text: str) -> None:
    """Only a pair of single quotes around the whole value is stripped."""
    assert literal(text) == text


@pytest.mark.parametrize("value", [3, 2.5, None, [1, 2], True])
def test_literal_non_text_unchanged(value: Any) -> None:
    """Values that are not text are returned as they are."""
    assert literal(value) is value


# -- boolean() -------------------------------------------------------------------------------

@pytest.mark.parametrize("value, expected", [
    ("true", True), ("True", True), ("false", False), ("False", False),
    ("1", True), ("0", False), ("2", True), (" 1 ", True), ("-1", True),
    (1, True), (0, False), (1.0, True), (0.0, False), (True, True), (False, False),
    ([], False), ([0], True), (None, False),
])
def test_boolean_valid_values(value: Any, expected: bool) -> None:
    """Text must be a boolean spelling or an integer; any non-text value uses Python truth."""
    assert boolean(value, "cond") is expected


@pytest.mark.parametrize("value", ["1.0", "0.0", "TRUE", "yes", "", "on"])
def test_boolean_invalid_text_is_an_error(value: str) -> None:
    """'1.0' as text is not a boolean (int('1.0') fails), nor are other words."""
    with pytest.raises(XacroError) as info:
        boolean(value, "${cond}")
    assert info.value.message == (f'Xacro conditional "${{cond}}" evaluated to "{value}", '
                                  "which is not a boolean expression.")


def test_boolean_unconvertible_non_text_is_an_error() -> None:
    """A value whose truth cannot be computed is reported, not raised raw."""
    class NoTruth:
        def __bool__(self) -> bool:
            raise ValueError("ambiguous")
    with pytest.raises(XacroError, match="not a boolean expression"):
        boolean(NoTruth(), "c")


# -- Scope: lookup --------------------------------------------------------------------------

def test_lookup_walks_parents_to_globals(top: Scope) -> None:
    """A name is found in the scope itself, then its parents, then the globals dict."""
    top.define("a", "1", lazy=False)
    child = Scope(top)
    grandchild = Scope(child)
    child.define("b", "2", lazy=False)
    assert grandchild["a"] == 1
    assert grandchild["b"] == 2
    assert grandchild["pi"] == math.pi


def test_inner_definition_shadows_outer(top: Scope) -> None:
    """The innermost definition of a name wins."""
    top.define("a", "1", lazy=False)
    child = Scope(top)
    child.define("a", "2", lazy=False)
    assert child["a"] == 2
    assert top["a"] == 1


def test_missing_name_raises_key_error(top: Scope) -> None:
    """A name defined nowhere raises KeyError (eval turns that into NameError)."""
    with pytest.raises(KeyError):
        Scope(top)["nothing"]


def test_lookup_and_get_defaults(top: Scope) -> None:
    """lookup()/get() return the default for missing names, and walk parents otherwise."""
    top.define("a", "1", lazy=False)
    child = Scope(top)
    assert child.lookup("nothing", "dflt") == "dflt"
    assert child.get("nothing") is None
    assert child.get("a") == 1


def test_contains_walks_parents_and_globals(top: Scope) -> None:
    """`in` sees own names, parents' names and globals."""
    top.define("a", "1", lazy=False)
    child = Scope(top)
    assert "a" in child
    assert "pi" in child
    assert "nothing" not in child
    assert not child.own("a")
    assert top.own("a")


def test_child_inherits_host_and_depth(top: Scope, host: FakeHost) -> None:
    """A child scope uses its parent's host and root, one level deeper."""
    child = Scope(top)
    assert child.host is host
    assert child.root is top.root
    assert (top.depth, child.depth, Scope(child).depth) == (0, 1, 2)


def test_scope_without_parent_has_empty_root() -> None:
    """A parentless scope gets an empty globals dict."""
    scope = Scope(host=FakeHost())
    assert scope.root == {}
    assert type(scope.parent) is dict


def test_top_is_outermost_scope_below_globals(top: Scope) -> None:
    """top() climbs to the scope whose parent is the globals dict."""
    inner = Scope(Scope(Scope(top)))
    assert inner.top() is top
    assert top.top() is top


def test_every_scope_owns_an_empty_builtins_entry(top: Scope) -> None:
    """Each scope has its own `__builtins__` key holding an empty dict (no Python builtins)."""
    child = Scope(top)
    for scope in (top, child):
        assert scope.own("__builtins__")
        value = dict.__getitem__(scope, "__builtins__")
        assert isinstance(value, dict) and value == {}


def test_builtins_blocks_python_builtins_in_eval(top: Scope) -> None:
    """Code evaluated with a scope as globals cannot reach Python's builtins."""
    with pytest.raises(NameError):
        eval("open", top)  # noqa: S307 - the point of the test
    assert eval("len", top) is len  # noqa: S307 - globals (the parent chain) still visible


def test_own_items_and_names_skip_builtins(top: Scope) -> None:
    """own_items() and names() never show `__builtins__`; names() go innermost first."""
    top.define("a", "1", lazy=False)
    child = Scope(top)
    child.define("b", "2", lazy=False)
    child.define("a", "3", lazy=False)
    assert child.own_items() == [("b", 2), ("a", 3)]
    names = list(child.names())
    assert names[:2] == ["b", "a"]
    assert names.count("a") == 1
    assert set(names) == {"a", "b", "pi", "len"}


def test_empty_scope_is_truthy(top: Scope) -> None:
    """A scope is truthy even without own names (it is passed around as an object)."""
    assert bool(Scope(top)) is True


def test_xacro_attribute_of_namespace_scope(top: Scope) -> None:
    """Namespace scopes answer `ns.name`; a missing name is a NameError."""
    ns = Scope(top, namespace=True)
    ns.define("x", "4", lazy=False)
    assert ns.xacro_attribute("x") == 4
    with pytest.raises(NameError, match="name 'y' is not defined"):
        ns.xacro_attribute("y")


def test_xacro_attribute_of_plain_scope_refused(top: Scope) -> None:
    """Ordinary (macro) scopes are opaque to attribute access."""
    scope = Scope(top)
    scope.define("x", "4", lazy=False)
    with pytest.raises(AttributeError):
        scope.xacro_attribute("x")


# -- Scope: definition and lazy evaluation ---------------------------------------------------

def test_define_types_literals_immediately(top: Scope, host: FakeHost) -> None:
    """Literal values are typed at definition and never evaluated."""
    top.define("n", "42", lazy=True)
    top.define("q", "'42'", lazy=False)
    assert dict.__getitem__(top, "n") == 42
    assert top["n"] == 42
    assert top["q"] == "42"
    assert host.evaluated == []


def test_lazy_text_is_kept_until_first_use(top: Scope, host: FakeHost) -> None:
    """Lazy text is stored unevaluated, evaluated once on first use, then cached typed."""
    top.define("a", "${b}", lazy=True)
    assert isinstance(dict.__getitem__(top, "a"), Unevaluated)
    top.define("b", "7", lazy=True)
    assert top["a"] == 7
    assert dict.__getitem__(top, "a") == 7
    assert top["a"] == 7
    assert [text for text, _ in host.evaluated] == ["${b}"]


def test_lazy_result_is_literal_typed(top: Scope) -> None:
    """The evaluated text of a lazy property is typed like a literal."""
    top.define("a", "1", lazy=False)
    top.define("b", "${a}.5", lazy=True)
    assert top["b"] == 1.5


def test_non_lazy_text_is_stored_as_is(top: Scope, host: FakeHost) -> None:
    """With lazy=False the (already evaluated) text is stored without evaluation."""
    top.define("a", "${b}", lazy=False)
    assert top["a"] == "${b}"
    assert host.evaluated == []


def test_quoted_lazy_value_is_evaluated_without_quotes(top: Scope) -> None:
    """As in xacro, quotes are removed first and the remaining text is still evaluated lazily."""
    top.define("x", "5", lazy=False)
    top.define("q", "'${x}'", lazy=True)
    assert top["q"] == 5


def test_lazy_property_evaluated_in_defining_scope(top: Scope, host: FakeHost) -> None:
    """A lazy property sees the names of the scope that defined it, not of the user's scope."""
    top.define("x", "1", lazy=False)
    top.define("y", "${x}", lazy=True)
    child = Scope(top)
    child.define("x", "2", lazy=False)
    assert child["y"] == 1
    assert host.evaluated[-1][1] is top


def test_setitem_defines_lazily(top: Scope) -> None:
    """`scope[name] = text` is a lazy definition."""
    top["a"] = "${b}"
    assert isinstance(dict.__getitem__(top, "a"), Unevaluated)
    top["b"] = "3"
    assert top["a"] == 3


def test_set_raw_stores_without_typing(top: Scope, host: FakeHost) -> None:
    """set_raw() stores the value untouched (no typing, no warning)."""
    top.set_raw("m", "12")
    top.set_raw("pi", "x")
    assert dict.__getitem__(top, "m") == "12"
    assert host.warnings == []


def test_circular_definition_names_the_cycle(top: Scope) -> None:
    """a -> b -> a is reported with the cycle and a hint about lazy_eval."""
    top.define("a", "${b}", lazy=True)
    top.define("b", "${a}", lazy=True)
    with pytest.raises(XacroError) as info:
        top["a"]
    assert info.value.message == "circular variable definition: a -> b -> a"
    assert "lazy_eval" in (info.value.hint or "")


def test_self_reference_is_circular(top: Scope) -> None:
    """A property that uses itself is a one-element cycle."""
    top.define("a", "${a}", lazy=True)
    with pytest.raises(XacroError, match=r"circular variable definition: a -> a$"):
        top["a"]


def test_cycle_report_starts_at_the_repeated_name(top: Scope) -> None:
    """Names leading into the cycle are not part of it: x -> a -> b -> a reports a -> b -> a."""
    top.define("x", "${a}", lazy=True)
    top.define("a", "${b}", lazy=True)
    top.define("b", "${a}", lazy=True)
    with pytest.raises(XacroError) as info:
        top["x"]
    assert info.value.message.endswith(": a -> b -> a")


PROPERTIES = ('<xacro:property name="a" value="${b}"/>\n'
              '<xacro:property name="b" value="${a}"/>\n')
VALUE_COL = len('<xacro:property name="a" value="') + 1   # the '$' of each value


def test_circular_error_located_at_first_definition(top: Scope) -> None:
    """The cycle error points at the first property's value and notes every definition."""
    source = SourceFile("robot.xacro", PROPERTIES)
    first = Element("xacro:property", {}, [], Pos(source, 1, 1))
    second = Element("xacro:property", {}, [], Pos(source, 2, 1))
    top.define("a", "${b}", lazy=True, where=(first, "value"))
    top.define("b", "${a}", lazy=True, where=(second, "value"))
    with pytest.raises(XacroError) as info:
        top["a"]
    err = info.value
    assert (err.file, err.line, err.column) == ("robot.xacro", 1, VALUE_COL)
    assert err.pos.end == VALUE_COL + len("${b}") - 1
    assert err.notes == [
        f"'a' is defined at robot.xacro:1:{VALUE_COL} as \"${{b}}\"",
        f"'b' is defined at robot.xacro:2:{VALUE_COL} as \"${{a}}\"",
    ]


def test_circular_error_resets_resolution_state(top: Scope, host: FakeHost) -> None:
    """After a cycle error nothing is left half-resolved: fixing the cycle makes it work."""
    top.define("a", "${b}", lazy=True)
    top.define("b", "${a}", lazy=True)
    with pytest.raises(XacroError):
        top["a"]
    assert not top.resolving
    assert host.property_depth == 0
    top.define("b", "9", lazy=False)
    assert top["a"] == 9


def test_error_inside_lazy_property_located_at_its_value(top: Scope) -> None:
    """An unlocated error raised while evaluating a property is placed at its value text."""
    source = SourceFile("robot.xacro", '<xacro:property name="a" value="${missing}"/>\n')
    element = Element("xacro:property", {}, [], Pos(source, 1, 1))

    class Failing(FakeHost):
        def eval_text(self, text: str, scope: Scope) -> Any:
            raise XacroError("boom")

    scope = Scope({}, Failing())
    scope.define("a", "${missing}", lazy=True, where=(element, "value"))
    with pytest.raises(XacroError) as info:
        scope["a"]
    assert (info.value.line, info.value.column) == (1, VALUE_COL)
    assert info.value.notes == ["while evaluating property 'a'"]


def test_property_chain_deeper_than_limit_is_an_error() -> None:
    """Properties referring to each other deeper than max_property_depth are refused."""
    host = FakeHost(max_property_depth=3)
    scope = Scope({}, host)
    for name, target in zip("abcde", "bcdef"):
        scope.define(name, "${" + target + "}", lazy=True)
    scope.define("f", "1", lazy=False)
    with pytest.raises(XacroError, match="more than 3 deep"):
        scope["a"]


def test_property_chain_within_limit_resolves() -> None:
    """A chain exactly as deep as the limit is fine, and the depth counter returns to 0."""
    host = FakeHost(max_property_depth=3)
    scope = Scope({}, host)
    for name, target in zip("abc", "bcd"):
        scope.define(name, "${" + target + "}", lazy=True)
    scope.define("d", "1", lazy=False)
    assert scope["a"] == 1
    assert host.property_depth == 0


def test_depth_counter_restored_after_depth_error() -> None:
    """After a too-deep error the counter is back at 0, so the limit stays the same next time."""
    host = FakeHost(max_property_depth=3)
    scope = Scope({}, host)
    for name, target in zip("abcde", "bcdef"):
        scope.define(name, "${" + target + "}", lazy=True)
    scope.define("f", "1", lazy=False)
    with pytest.raises(XacroError):
        scope["a"]
    assert host.property_depth == 0


def test_redefining_global_symbol_warns(top: Scope, host: FakeHost) -> None:
    """Defining a name the globals already have warns, but still defines it locally."""
    top.define("pi", "3", lazy=True)
    assert host.warnings == ["redefining global symbol: pi"]
    assert top["pi"] == 3


def test_redefining_local_symbol_does_not_warn(top: Scope, host: FakeHost) -> None:
    """Only global names trigger the redefinition warning."""
    top.define("a", "1", lazy=True)
    Scope(top).define("a", "2", lazy=True)
    assert host.warnings == []


def test_remove_removes_from_every_enclosing_scope(top: Scope, host: FakeHost) -> None:
    """remove() deletes the name from this scope and all enclosing ones."""
    top.define("a", "1", lazy=False)
    middle = Scope(top)
    middle.define("a", "2", lazy=False)
    inner = Scope(middle)
    inner.define("a", "3", lazy=False)
    inner.remove("a")
    assert "a" not in inner
    assert not top.own("a") and not middle.own("a")
    assert host.warnings == []


def test_remove_does_not_touch_globals(top: Scope, host: FakeHost) -> None:
    """A global name cannot be removed: it stays, with a warning."""
    Scope(top).remove("pi")
    assert host.warnings == ["Cannot remove global symbol: pi"]
    assert top["pi"] == math.pi


def test_remove_missing_name_is_silent(top: Scope, host: FakeHost) -> None:
    """Removing an unknown name does nothing."""
    top.remove("nothing")
    assert host.warnings == []


def test_watching_host_sees_definitions_and_uses(host: FakeHost) -> None:
    """A watching host is told about every definition and every use, with the scope."""
    host.watching = True
    scope = Scope({}, host)
    where = object()
    scope.define("a", "1", lazy=False)
    scope.define("b", "${a}", lazy=True, where=where)
    assert scope["b"] == 1
    assert [(s, k, v) for s, k, v, _ in host.definitions][0] == (scope, "a", 1)
    assert host.definitions[1][1] == "b" and host.definitions[1][3] is where
    assert isinstance(host.definitions[1][2], Unevaluated)
    assert (scope, "a", 1) in host.uses and (scope, "b", 1) in host.uses


def test_not_watching_reports_nothing(top: Scope, host: FakeHost) -> None:
    """Without watching, the host is not told anything."""
    top.define("a", "1", lazy=False)
    assert top["a"] == 1
    assert host.uses == [] and host.definitions == []


# -- lookup shortcuts (owners count and skip pointers) ---------------------------------------

class ShortcutHost(FakeHost):
    """A host with the lookup-shortcut state the real Context carries."""

    def __init__(self) -> None:
        super().__init__()
        self.scope_owners: dict[str, int] = {}
        self.scope_fills = 0


def chain(depth: int) -> tuple[Scope, list[Scope]]:
    host = ShortcutHost()
    scopes = [Scope({"pi": math.pi}, host)]
    for _ in range(depth):
        scopes.append(Scope(scopes[-1]))
    return scopes[-1], scopes


def test_global_names_are_found_from_deep_scopes() -> None:
    inner, _ = chain(50)
    assert inner["pi"] == math.pi
    assert "pi" in inner
    with pytest.raises(KeyError):
        inner["nothing"]


def test_name_added_later_to_a_skipped_empty_ancestor_is_seen() -> None:
    inner, scopes = chain(10)
    assert "x" not in inner
    scopes[3].set_raw("x", 1)          # scope 3 was empty (and skipped) when scope 10 was made
    assert inner["x"] == 1
    scopes[7].define("x", "2", lazy=False)
    assert inner["x"] == 2


def test_shadowing_a_global_is_seen_and_removal_restores_it() -> None:
    inner, scopes = chain(5)
    scopes[2].define("pi", "3", lazy=False)
    assert inner["pi"] == 3
    inner.remove("pi")
    assert inner["pi"] == math.pi
    assert "pi" not in scopes[2].host.scope_owners


def test_new_scopes_below_a_filled_scope_see_its_names() -> None:
    inner, scopes = chain(3)
    scopes[1].set_raw("m", "macro")
    deeper = Scope(Scope(inner))
    assert deeper["m"] == "macro"


def test_literal_is_its_definition_on_every_short_text() -> None:
    """Every text of up to four characters from the characters numbers are made of (and a few
    others): the choice of which conversion to try changes no result."""
    import itertools
    alphabet = "01+-.eEinfNaty \t\x0bx"
    for size in range(5):
        for chars in itertools.product(alphabet, repeat=size):
            text = "".join(chars)
            expected, value = _literal_by_definition(text), literal(text)
            assert type(value) is type(expected), text
            assert value == expected or (value != value and expected != expected), text


# -- chains of lazy properties ------------------------------------------------------------------

def lazy_chain(scope: Scope, length: int, last: str = "0") -> None:
    """p0 = last, p1 = ${p0}, ..., p{length} = ${p{length-1}} (all lazy)."""
    scope.define("p0", last, lazy=True)
    for i in range(1, length + 1):
        scope.define(f"p{i}", f"${{p{i - 1}}}", lazy=True)


def test_a_chain_deeper_than_the_recursion_limit_resolves() -> None:
    """Beyond symbols.CHAIN_DEPTH a chain is resolved from its far end without recursion: a
    chain much longer than the interpreter's recursion limit resolves, and leaves nothing
    marked as being resolved behind."""
    host = FakeHost(max_property_depth=100_000)
    scope = Scope({}, host)
    length = 5 * sys.getrecursionlimit()
    lazy_chain(scope, length, last="7")
    assert scope[f"p{length}"] == 7
    assert host.property_depth == 0 and scope.resolving == {}
    evaluated = [text for text, _ in host.evaluated]
    assert len(evaluated) == length and evaluated[CHAIN_DEPTH] == "${p0}"


def test_a_chain_is_evaluated_from_its_far_end() -> None:
    """Past CHAIN_DEPTH each property is evaluated once, the farthest first, each finding the
    next one's value already there."""
    host = FakeHost(max_property_depth=1000)
    scope = Scope({}, host)
    length = CHAIN_DEPTH + 40
    lazy_chain(scope, length, last="7")
    assert scope[f"p{length}"] == 7
    texts = [text for text, _ in host.evaluated]
    assert sorted(texts) == sorted(f"${{p{i}}}" for i in range(length))   # each once
    # the first CHAIN_DEPTH by recursion (outermost first), the rest from the far end
    assert texts[:CHAIN_DEPTH] == [f"${{p{length - 1 - i}}}" for i in range(CHAIN_DEPTH)]
    assert texts[CHAIN_DEPTH:] == [f"${{p{i}}}" for i in range(length - CHAIN_DEPTH)]


def test_an_error_at_the_far_end_of_a_chain_passes_through_every_level() -> None:
    """The error meets each property that uses it on its way out, as through recursion: here
    the host's mark of each lookup it passes, and the resolution state is cleaned up."""
    host = FakeHost(max_property_depth=1000)
    scope = Scope({}, host)
    length = CHAIN_DEPTH + 10

    scope.define("p0", "${missing}", lazy=True)
    for i in range(1, length + 1):
        scope.define(f"p{i}", f"${{p{i - 1}}}", lazy=True)
    scope.define("missing", "${boom}", lazy=True)

    def eval_text(text: str, where: Scope) -> Any:
        if text == "${boom}":
            raise XacroError("boom")
        return FakeHost.eval_text(host, text, where)

    host.eval_text = eval_text   # type: ignore[method-assign]
    with pytest.raises(XacroError) as info:
        scope[f"p{length}"]
    # every level but the one that raised (`missing`) and the recursion's notes its lookup
    assert info.value.notes.count("through ${boom}") == 0
    assert info.value.notes.count("through ${missing}") == 1
    passed = [note for note in info.value.notes if note.startswith("through ${p")]
    assert len(passed) == length - CHAIN_DEPTH
    assert host.property_depth == 0 and scope.resolving == {}


def test_a_chain_past_the_depth_limit_is_refused_as_by_recursion() -> None:
    """The depth limit counts every property of the chain, resolved by recursion or not."""
    host = FakeHost(max_property_depth=CHAIN_DEPTH + 20)
    scope = Scope({}, host)
    lazy_chain(scope, CHAIN_DEPTH + 40)
    with pytest.raises(XacroError, match=f"more than {CHAIN_DEPTH + 20} deep \\(evaluating 'p20'\\)"):
        scope[f"p{CHAIN_DEPTH + 40}"]
    assert host.property_depth == 0 and scope.resolving == {}


def test_a_cycle_deep_in_a_chain_names_the_whole_cycle() -> None:
    host = FakeHost(max_property_depth=1000)
    scope = Scope({}, host)
    length = CHAIN_DEPTH + 30
    lazy_chain(scope, length, last=f"${{p{length}}}")
    with pytest.raises(XacroError) as info:
        scope[f"p{length}"]
    names = " -> ".join([f"p{length}"] + [f"p{i}" for i in range(length - 1, -1, -1)] + [f"p{length}"])
    assert info.value.message == f"circular variable definition: {names}"
    assert host.property_depth == 0 and scope.resolving == {}


def test_a_chain_through_enclosing_scopes_resolves_each_in_its_own() -> None:
    """Each property of a chain is evaluated in the scope that defined it, wherever the chain
    was entered from."""
    host = FakeHost(max_property_depth=1000)
    top = Scope({}, host)
    lazy_chain(top, CHAIN_DEPTH + 20, last="x")
    inner = Scope(Scope(top))
    inner.define("q", f"${{p{CHAIN_DEPTH + 20}}}", lazy=True)
    assert inner["q"] == "x"
    assert {id(where) for text, where in host.evaluated if text != f"${{p{CHAIN_DEPTH + 20}}}"} \
        == {id(top)}
    assert top.own(f"p{CHAIN_DEPTH}") and not inner.own(f"p{CHAIN_DEPTH}")


# -- the same chains through the whole processor: resolved from the far end, or by recursion ----

HEAD = '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
SHAPES = ["${P + 1}", "${-P}", "${P if P > 0 else 1 - P}", "${fabs(P)}", "${P}", "${[P, 1][0]}",
          "${P * 1.5}", "${int(P) % 7}", "${(P) - 2}", "${float(P)}"]


def chain_document(length: int, first: str = "3", shapes: list[str] = SHAPES, use: str | None = None,
                   inserts: dict[int, str] | None = None) -> str:
    lines = [HEAD, f'  <xacro:property name="p0" value="{first}"/>\n']
    for i in range(1, length + 1):
        shape = (inserts or {}).get(i, shapes[i % len(shapes)])
        lines.append(f'  <xacro:property name="p{i}" value="{shape.replace("P", f"p{i - 1}")}"/>\n')
    lines.append(use or f'  <link name="l${{p{length}}}"/>\n')
    lines.append("</robot>\n")
    return "".join(lines)


def outcome_with(document: str, chain_depth: int, monkeypatch: pytest.MonkeyPatch,
                 **settings: Any) -> str:
    """The output text, or the whole error as the command prints it, with chains resolved
    from the far end beyond `chain_depth`."""
    monkeypatch.setattr(symbols, "CHAIN_DEPTH", chain_depth)
    try:
        return process_string(document, "robot.xacro", **settings)
    except XacroError as err:
        return "error: " + err.render()


CHAINS = {
    "mixed shapes": chain_document(150),
    "text pieces": chain_document(120, shapes=["a${P}", "${P}b", "${P}"], first="x"),
    "unknown name at the far end": chain_document(150, first="${lenght + 1}"),
    "error half way": chain_document(150, inserts={75: "${P / 0}"}),
    "type error half way": chain_document(150, inserts={80: "${P + 'a'}"}),
    "cycle": chain_document(150, first="${p150 + 1}"),
    "a global function first": chain_document(130, shapes=["${fabs(P) + 1}", "${P + 1}"]),
    "used in a macro": chain_document(140, use=(
        '  <xacro:macro name="m" params="a"><xacro:property name="q" value="${a + p140}"/>'
        '<link name="${q}"/></xacro:macro>\n  <xacro:m a="${p70}"/>\n')),
}


@pytest.mark.parametrize("name", CHAINS)
def test_a_long_chain_gives_what_recursion_gives(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Outputs and errors (place, quoted line, notes) are those of plain recursion, whether a
    chain is resolved from its far end from the first property on or past CHAIN_DEPTH."""
    document = CHAINS[name]
    by_recursion = outcome_with(document, 10 ** 9, monkeypatch)
    assert outcome_with(document, 0, monkeypatch) == by_recursion
    assert outcome_with(document, 2, monkeypatch) == by_recursion
    assert ("error" in name or "cycle" in name or "unknown" in name) == by_recursion.startswith("error: ")


def test_the_depth_limit_is_met_where_recursion_meets_it(monkeypatch: pytest.MonkeyPatch) -> None:
    document = chain_document(150)
    by_recursion = outcome_with(document, 10 ** 9, monkeypatch, max_property_depth=100)
    assert "properties refer to each other more than 100 deep" in by_recursion
    assert outcome_with(document, 0, monkeypatch, max_property_depth=100) == by_recursion
