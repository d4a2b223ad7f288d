"""Unit tests for xacrokit.quick: the usual expressions compiled as the general compiler would."""

from __future__ import annotations

import ast
import inspect
import subprocess
import sys
import types
import warnings
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from xacrokit.compiled import HELPERS, INTERPRETED_USES, Compiled, ExpressionError
from xacrokit.expressions import compile_expression, is_constant
from xacrokit.expressions import leading_name as expression_leading_name
from xacrokit.quick import MAX_LENGTH, code_of, leading_name, parse_quick, quick_source, runner
from xacrokit.rewrite import checked_tree, compile_checked
from xacrokit.sandbox import Limits, Policy, SandboxError


def general_tree(text: str) -> tuple[str, bool]:
    """The general compiler's rewritten tree (without positions) and whether it is guarded."""
    with warnings.catch_warnings():
        # random texts such as `1if x else 2` or `'\_'` make Python's parser warn; not what
        # is tested
        warnings.simplefilter("ignore", SyntaxWarning)
        warnings.simplefilter("ignore", DeprecationWarning)
        body, rewriter, _ = checked_tree(text, text)
    return ast.dump(body), rewriter.guarded


def quick_tree(text: str) -> tuple[str, bool]:
    """The tree of the quick compiler's source, its helper tuple's items read as the helpers'
    names."""
    found = quick_source(text)
    assert found is not None, text
    source, guarded = found
    for index, name in enumerate(HELPERS):
        source = source.replace(f"_xk_[{index}]", name)
    return ast.dump(ast.parse(source, mode="eval").body), guarded


class Thing:
    """An object with an attribute and a method, for the attribute and call helpers."""

    size = 4

    def twice(self, value: Any) -> Any:
        return value * 2


def agrees_with_the_general_compiler(text: str) -> None:
    """What the quick compiler accepts, the general one compiles to the same tree; what the
    general one refuses, the quick one leaves to it (it may leave more)."""
    try:
        expected = general_tree(text)
    except ExpressionError:
        assert quick_source(text) is None, text
        return
    if quick_source(text) is not None:
        assert quick_tree(text) == expected, text


VALUES: dict[str, Any] = {"i": 3, "j": -2, "f": 0.5, "g": 2.0, "s": "ab", "l": [1], "b": True,
                          "n": None, "z": 0, "big": 10 ** 12, "d": {"k": {"m": 1.5}, "s": "v"},
                          "t": Thing(), "u": "x y"}


def outcome(compiled: Compiled, policy: Policy | None = None) -> tuple[str, str]:
    """What evaluating gives in the sandbox (a new run's, unless `policy` is given): the value's
    repr, or the error's type and text."""
    policy = policy or Policy(Limits(max_string=1000, max_collection=1000))
    scope: dict[str, Any] = {"__builtins__": {}, **VALUES}
    try:
        value = policy.evaluate(compiled, scope)
    except (ArithmeticError, TypeError, NameError, LookupError, AttributeError,
            SandboxError) as exc:
        return type(exc).__name__, str(exc)
    shown = repr(value)
    # a bound method's repr has its object's address, which differs between evaluations
    return "value", type(value).__name__ if " at 0x" in shown else shown


def compile_quick(text: str) -> tuple[types.CodeType | None, bool] | None:
    """The quick compiler's code for `text` and whether it is guarded; None if not quick."""
    parsed = parse_quick(text)
    return None if parsed is None else (code_of(*parsed), parsed[1])


def interpreted(text: str) -> Compiled:
    """`text` as the quick compiler's tree, run without ever being compiled."""
    parsed = parse_quick(text)
    assert parsed is not None, text
    return Compiled(text, None, parsed[1], run=runner(parsed[0]))


def both(text: str) -> tuple[Compiled, Compiled]:
    quick = compile_quick(text)
    assert quick is not None, text
    return Compiled(text, quick[0], quick[1]), compile_checked(text, text)


def same_outcomes(text: str) -> None:
    """Run from the tree, run as the quick compiler's code, run as the general compiler's code:
    the same value or the same error."""
    quick, general = both(text)
    expected = outcome(general)
    assert outcome(quick) == expected, text
    assert outcome(interpreted(text)) == expected, text


ACCEPTED = [
    # arithmetic
    "1", "-0.00284", "a - b", "a + b", "a + 1", "1 + a", "a + 1.5", "a * b", "a * 2", "2 * a",
    "a * 2.0", "2.5 * a", "2 * 3", "a / 2", "-a", "+a", "- - a", "-a * b", "a - -1", "a + -1",
    "(1) + a", "(a + 1) * 2", "a * (2.0)", "1e-3 * x", "1E+3 + x", "2.e5", ".5 + x", "1. * x",
    "00 + x", "0e0", "x1e - 3", "x1e-3", "size-1", "a-1e-3", "1e-3-1e+3", "(1.5E-2)",
    "be-1", ".5e-1*x", "(729.0/25.0)*(22.0/16.0)", "-13/3 * 127.532/15.28",
    "0.5*((reflect+1)*ual_ixx+(1-reflect)*uar_ixx)", "cal_caster_bl - M_PI / 4 + M_PI",
    "a\t+\tb", "((((a))))", "a+b+c+d", "a*b*c/d-e",
    # strings, comparisons, boolean operators, conditional expressions
    "'x'", '"x"', "'a b' + s", "s + 'a'", "'' + s", "'a' * 2", "'a' * 2.0", "'it'",
    "a == 'x'", "a != \"x y\"", "a == b", "a < 1", "1 < a", "a < b < 3", "a < 1 < b",
    "a <= 2 >= b", "a > ('x')", "a in 'abc'", "a not in b", "'y' in a", "a == 1 and b",
    "a and b and c", "a or b and c", "(a or b) and c", "not a", "not not a", "not a == b",
    "a and not b or c", "a if b else c", "a if b else c if d else e", "(a if b else c) + 1",
    "'' if p == '' else p + '_'", "x if 'y' in direction else 0",
    # calls, items, attributes
    "f()", "f(1)", "f(a, b)", "f(a,)", "f(g(1))", "radians(90)", "-radians(90)",
    "radians(-185) * 2", "a.b", "a.b.c", "a.b(1)", "s.upper()", "p.rstrip('_link')",
    "(a).b", "(1).real", "'a'.upper()", "1 .real", "d['k']", "d['k']['m']", "d[k][0]",
    "d['k'] + 1", "l[0] * 2", "x.split(' ')[0]", "f(a)[0]", "(a + b)[0]", "(a)[0]",
    "xacro.load_yaml('file.yaml')['key']", "f(a if b else c)", "f(a, b == 'x')",
    "-a.b", "not f(x)", "a.b == 'c'", "f(a=1)", "f(1, b=2, c=d)", "f(a=1,)",
    "dict(joint_1=0.0,joint_2=0.0)", "f(a=b == 1)",
]


@pytest.mark.parametrize("text", ACCEPTED)
def test_the_same_tree_as_the_general_compiler(text: str) -> None:
    """Parsed back, the quick compiler's source is the general compiler's rewritten tree, and it
    guards exactly when that one does."""
    assert quick_tree(text) == general_tree(text)


@pytest.mark.parametrize("text, guarded", [
    ("a + b", True), ("a + 1", False), ("1.0 + a", False), ("a + -1", True), ("a * b", True),
    ("a * 2", True), ("a * 2.0", False), ("a - b", False), ("a / b", False), ("-a", False),
    ("(a + 1) * 2", True), ("(a + 1) * 2.0", False), ("'a' + s", True), ("s + s", True),
    ("a == 'x'", False), ("a == b", True), ("a < 1 < 2", False), ("a < 1 < b", True),
    ("a in 'xy'", True), ("a not in b", True), ("a and not b", False), ("a if b else c", False),
    ("f(1)", True), ("a.b", True), ("d['k']", False), ("d[k]", False),
])
def test_operations_are_guarded_by_the_general_rules(text: str, guarded: bool) -> None:
    """`+` is safe with a number on one side, `*` with a float on one side (`-1` is a sign on a
    number, not a number), a comparison with constants on the right (not `in`); calls and
    attributes always go through the helpers. Guarded code takes the helpers, the rest nothing."""
    code, is_guarded = compile_quick(text)
    assert is_guarded is guarded
    assert code.co_argcount == 0 and bool(code.co_flags & 0x04) is guarded   # CO_VARARGS
    assert code.co_filename == "<expression>"


@pytest.mark.parametrize("text", [
    "a + b", "s + s", "s * i", "l * 2", "i * i * big", "a - 1", "s - 1", "i / z", "f / g",
    "-s", "big * big", "b + b", "n + 1", "missing * 2", "1 / 0", "i + 1.5", "2 * 3", "-0.00284",
    "l + l", "s * 1000", "s == 'ab'", "i < j < 4", "i < s", "s in u", "'x' in u", "i in l",
    "i and s or n", "not z", "s if z else u", "d['k']['m'] * 2", "d['missing']", "l[5]",
    "d.keys", "t.size + 1", "t.twice(s)", "t.twice(i) / 4", "t.missing", "t._hidden",
    "u.split(' ')[1]", "i(1)", "s.upper()", "missing(1)", "t.twice(big) * big",
    "t.twice(value=s)", "t.twice(other=1)", "u.split(sep=' ')",
    # a chain stops at its first false comparison: what follows is not evaluated
    "i < j < missing", "j < i < missing", "s in u in missing", "l == l != d['missing']",
    "i > j > t.missing", "i > j < t.twice(missing)", "z < i < i < missing",
])
def test_evaluates_as_the_general_compilers_code(text: str) -> None:
    """Values and errors (type errors, division by zero, unknown names and keys, the sandbox's
    limits and refusals) are the same whichever compiler made the code."""
    if text == "t._hidden":   # refused by both compilers before it runs
        assert compile_quick(text) is None
        return
    same_outcomes(text)


@pytest.mark.parametrize("text", ["-0.00284", "0.5*0.293", "1/0", "2*3", "x - 1", "-x", "1 + 2",
                                  "'a'", "'a' == 'b'", "1 < 2 < 3", "not 1", "1 if 2 else 3",
                                  "f(1)", "'a'.upper", "'x' in 'xy'"])
def test_is_constant_agrees_with_the_general_compiler(text: str) -> None:
    general = compile_checked(text, text)
    code = general.code
    expected = (not general.guarded and not code.co_names
                and not any(type(c) is types.CodeType for c in code.co_consts))
    assert is_constant(text) is expected


# -- what it leaves to the general compiler --------------------------------------------------

@pytest.mark.parametrize("text", [
    "", "()", "a (b", "a ** b", "a // b", "a % b", "a @ b", "a << b", "a | b", "~a", "_x + 1",
    "__import__", "a + _xk_", "a._b", "a.__class__", "True + 1", "None", "a is b", "a is not 1",
    "x if y", "x if y else", "a == not b", "a not b", "-not a", "a = b", "a := 1", "a === b",
    "a <> b", "a ! b", "007", "1_000", "0x1f", "1j", "1e", "1e-", "1e - 3", "1e -3", "1e- 3",
    "1E + 2", "2 * 1e - 3", "1.5.2", "2x", "1 .5",
    "1.real", "1..real", "1if a else 2", "a b", "a +", "* a", "(a", "a)", "a\n+ b", "a\r+b",
    "a\x0c+b", "é + 1", "'é'", "[a]", "a, b", "(a, b)", "{a}", "1e-3e", "-", "a ++", "a[1:2]",
    "a[b, c]", "a[]", "f(,)", "f(a b)", "f(a=1, 2)", "f(a=)", "f(1=2)", "f(a.b=1)", "f(*a)", "f(**a)", "1[0]", "'ab'[0]",
    "(1)[0]", "1(0)", "'ab'(x)", "(2.5)(1)", "-1(2)", "'a\\'b'", "'a\\n'", "'abc", "b'x'", "f'{a}'", "r'x'", "'a' 'b'", "'''a'''",
    "lambda: 1", "[x for x in a]", "a.if", "a.", "a.1", "x" * (MAX_LENGTH + 1),
])
def test_anything_else_is_left_to_the_general_compiler(text: str) -> None:
    assert quick_source(text) is None
    assert compile_quick(text) is None


def test_nesting_deeper_than_the_stack_allows_is_left_to_the_general_compiler() -> None:
    """Deep nesting in a deep expansion: the quick parser's recursion fails, and the general
    compiler (with its own message for nesting too deep) decides."""
    text = "not (" * 30 + "a" + ")" * 30
    assert quick_source(text) is not None
    limit = sys.getrecursionlimit()
    depth = len(inspect.stack(0))
    sys.setrecursionlimit(depth + 40)
    try:
        assert quick_source(text) is None
    finally:
        sys.setrecursionlimit(limit)


def test_refused_and_invalid_texts_keep_the_general_compilers_errors() -> None:
    """The quick compiler never answers for a text the general one refuses: the error (and
    its offset) is the general compiler's."""
    cases = {"a + __b": "Use of invalid name(s): __b",
             "s._x": "access to attribute '_x' is not allowed",
             "1 +* 2": "invalid syntax", "007 + 1": "invalid syntax", "f(a b)": "invalid syntax",
             "f(a=1, a=2)": "invalid syntax: keyword argument repeated"}
    for text, message in cases.items():
        with pytest.raises(ExpressionError) as info:
            compile_expression(text)
        assert info.value.message.startswith(message), text


def test_no_compile_time_warnings() -> None:
    """What Python would warn about when compiling (`1[0]`, `x is 1`) is never quick code:
    such warnings would name our source instead of the general compiler's."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for text in ACCEPTED:
            compile_quick(text)


# -- random expressions and near misses --------------------------------------------------------

NAMES = st.sampled_from(["a", "b", "x1", "M_PI", "reflect", "i", "f", "s", "l", "z", "missing",
                         "d", "t", "u"])
NUMBERS = st.sampled_from(["0", "1", "2", "10", "00", "0.5", "2.", ".25", "1e-3", "3E+2", "2.5e1"])
STRINGS = st.sampled_from(["''", "'ab'", '"x y"', "'k'", "' '", '"it\'s"'])


def _expressions(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    spaced = st.sampled_from(["", " "])
    binary = st.tuples(children, spaced, st.sampled_from("+-*/"), spaced, children).map("".join)
    compare = st.tuples(children, st.sampled_from(["==", "!=", "<", "<=", ">", ">=", " in ",
                                                   " not in "]), children).map(" ".join)
    boolean = st.tuples(children, st.sampled_from(["and", "or"]), children).map(" ".join)
    conditional = st.tuples(children, children, children).map("{0[0]} if {0[1]} else {0[2]}".format)
    call = st.tuples(NAMES, st.lists(children, max_size=3)).map(lambda t: f"{t[0]}({', '.join(t[1])})")
    item = st.tuples(NAMES, children).map("{0[0]}[{0[1]}]".format)
    attribute = st.tuples(children, st.sampled_from(["real", "split", "size", "twice"])).map(
        "({0[0]}).{0[1]}".format)
    return binary | compare | boolean | conditional | call | item | attribute \
        | children.map("({})".format) | children.map("-{}".format) | children.map("+{}".format) \
        | children.map("not {}".format)


EXPRESSIONS = st.recursive(NAMES | NUMBERS | STRINGS, _expressions, max_leaves=10)


@settings(max_examples=400, deadline=None)
@given(EXPRESSIONS)
def test_random_expressions_compile_to_the_general_tree(text: str) -> None:
    if len(text) > MAX_LENGTH:
        assert quick_source(text) is None
        return
    try:
        expected = general_tree(text)
    except ExpressionError:   # `not -x` is fine, `- not x` is not: the general compiler says
        assert quick_source(text) is None
        return
    if quick_source(text) is None:
        # left to the general compiler only for what Python warns about (an item of a literal)
        assert any(f"{q}[" in text for q in ("'", '"')) or any(c.isdigit() and text[k + 1:k + 2] == "["
                                                               for k, c in enumerate(text)) \
            or ")[" in text, text
        return
    assert quick_tree(text) == expected
    same_outcomes(text)


@settings(max_examples=600, deadline=None)
@given(st.text(alphabet="ab1_0.e+-*/() %'\"\t<=!>[],nota\\", max_size=16))
def test_near_misses_are_accepted_only_as_the_general_compiler_reads_them(text: str) -> None:
    """Random strings from the grammar's characters and a few others: whatever the quick
    compiler accepts, the general one compiles to the same tree; whatever the general one
    refuses, the quick one leaves to it."""
    text = text.strip()
    agrees_with_the_general_compiler(text)


@pytest.mark.parametrize("text", ACCEPTED)
def test_listed_expressions_run_from_the_tree_as_their_code_does(text: str) -> None:
    same_outcomes(text)


def test_an_expression_is_run_from_its_tree_until_it_is_used_often() -> None:
    """Compiling costs as much as dozens of evaluations: in one run, an expression gets code
    once it has been run INTERPRETED_USES times, with the same value before and after."""
    compiled = compile_expression("i * 0.25 + d['k']['m'] + s.count('a')")
    assert compiled.code is None and compiled.run is not None
    run = Policy()
    values = [outcome(compiled, run) for _ in range(INTERPRETED_USES - 1)]
    assert compiled.code is None
    values += [outcome(compiled, run) for _ in range(2)]
    assert compiled.code is not None and compiled.code.co_filename == "<expression>"
    assert values == [("value", "3.25")] * len(values)


def test_an_expression_met_again_in_a_later_run_is_compiled() -> None:
    """A process that expands again (a launch file, the viewer, a loop over files) gets Python's
    code for every expression it meets a second time, from its second run on."""
    compiled = compile_expression("i * 0.5 - d['k']['m']")
    first, second = Policy(), Policy()
    assert outcome(compiled, first) == outcome(compiled, first) == ("value", "0.0")
    assert compiled.code is None
    assert outcome(compiled, second) == ("value", "0.0")
    assert compiled.code is not None


def test_materialize_makes_the_code_at_once() -> None:
    """What is_constant looks at (and what a hot expression gets): the code, made on demand."""
    compiled = compile_expression("2.5 * 4.0 - 1")
    assert compiled.code is None
    code = compiled.materialize()
    assert code is compiled.code and compiled.make is None
    assert eval(code, {"__builtins__": {}}) == 9.0  # noqa: S307 - made by the quick compiler


SOUP = st.lists(st.tuples(st.sampled_from(["1", "e", "1e", "2.", ".5", "E", "x", "x1e", "_", "-",
                                             "+", "*", "/", ".", "(", ")", "[", "]", ",", "=",
                                             "==", "<", ">", "!", "'a'", '"', "and", "not", "in",
                                             "if", "else", "is", "None", "f", "0", "07"]),
                           st.sampled_from(["", " "])), max_size=9)


@settings(max_examples=1500, deadline=None)
@given(SOUP)
def test_token_soup_is_accepted_only_as_the_general_compiler_reads_it(soup: list) -> None:
    """Pieces of the grammar glued with and without spaces (`1e - 3`, `x1e-3`, `a<==b`): what
    the quick compiler accepts, the general one compiles to the same tree; what the general
    one refuses, the quick one leaves to it."""
    text = "".join(piece + space for piece, space in soup).strip()
    agrees_with_the_general_compiler(text)


@settings(max_examples=800, deadline=None)
@given(EXPRESSIONS, st.lists(st.integers(0, MAX_LENGTH), min_size=1, max_size=3))
def test_spaces_put_anywhere_are_read_as_python_reads_them(text: str, places: list[int]) -> None:
    """Valid expressions with spaces put inside them (`1e-3` becomes `1e - 3` or `1e -3`, `<=`
    becomes `< =`, `x1` becomes `x 1`): the quick compiler agrees with the general one."""
    for place in sorted(places, reverse=True):
        at = place % (len(text) + 1)
        text = text[:at] + " " + text[at:]
    text = text.strip()
    agrees_with_the_general_compiler(text)


def test_a_run_of_quick_expressions_does_not_set_up_the_ast(tmp_path: Any) -> None:
    """A document whose expressions are all quick ones neither imports `_ast` nor calls
    `compile()` (either sets up every AST node type: time a command pays once), even when a
    macro body is used often enough to be compiled (subtree.py); one expression beyond them
    does."""
    calls = "".join(f'<xacro:m i="{i}"/>' for i in range(40))
    plain = ('<r xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="w" value="2"/>'
             '<xacro:macro name="m" params="i"><l n="l${i}"><v x="${i * 0.5 + w}"/></l>'
             '</xacro:macro>' + calls + '<a v="${w * 0.5 + 1}" u="${-w / 3}" t="${w + w}"/>'
             '<xacro:if value="${w == 2 and not w &lt; 0}"><b r="${radians(90)}"/></xacro:if></r>')
    other = plain.replace("${w + w}", "${w ** 2}")
    # counts compile() calls other than an import's (a module compiled from its .py file)
    script = ("import builtins, sys\ncalls = []\nplain_compile = builtins.compile\n"
              "def counted(source, filename, *rest, **options):\n"
              "    if not str(filename).endswith('.py'): calls.append(filename)\n"
              "    return plain_compile(source, filename, *rest, **options)\n"
              "builtins.compile = counted\n"
              "from xacrokit import process_string\n"
              "print(process_string(sys.argv[1]).count('<v '), '_ast' in sys.modules,"
              " 'xacrokit.rewrite' in sys.modules, bool(calls))")
    for document, loaded in ((plain, "False False False"), (other, "True True True")):
        done = subprocess.run([sys.executable, "-c", script, document], capture_output=True,
                              text=True, check=True)
        assert done.stdout.split() == ["40", *loaded.split()]


class _FirstLookup(Exception):
    """Raised by the scope below at the first name an expression looks up."""


class _StopAtFirstLookup(dict):
    def __getitem__(self, key: str) -> Any:
        raise _FirstLookup(key)


def first_lookup(compiled: Compiled, policy: Policy) -> str | None:
    """The first name the expression looks up (nothing it does before fails or is seen)."""
    scope = _StopAtFirstLookup(__builtins__={})
    try:
        policy.evaluate(compiled, scope)
    except _FirstLookup as stop:
        return str(stop.args[0])
    return None


@pytest.mark.parametrize("text", [t for t in ACCEPTED if parse_quick(t) is not None])
def test_the_leading_name_is_what_the_tree_and_the_code_look_up_first(text: str) -> None:
    """What a chain of lazy properties relies on (symbols.Scope._resolve_chain): when the
    quick compiler names a leading name, evaluating the expression, from its tree or as code,
    starts by looking that name up: nothing is computed, called or raised before it."""
    tree, guarded = parse_quick(text)
    leading = leading_name(tree)
    if leading is None:
        return
    from_tree = Compiled(text, None, guarded, run=runner(tree))
    as_code = Compiled(text, code_of(tree, guarded), guarded)
    assert first_lookup(from_tree, Policy()) == leading, text
    assert first_lookup(as_code, Policy()) == leading, text
    assert expression_leading_name(text) == leading


@pytest.mark.parametrize("text, leading", [
    ("a", "a"), ("a + 1", "a"), ("a.b(c)", "a"), ("f(x)[0]", "f"), ("-a * b", "a"),
    ("not a or b", "a"), ("x if c else y", "c"), ("a < b < c", "a"), ("s.count('a') > n", "s"),
    ("1 + a", None), ("'x' + s", None), ("(2 * 3) + a", None), ("2", None),
])
def test_leading_names_of_usual_shapes(text: str, leading: str | None) -> None:
    """The leftmost operand all the way down: a condition before its branches, a call's
    function before its arguments; none when a constant comes first."""
    assert expression_leading_name(text) == leading


def test_a_compiled_expression_drops_its_tree_runner() -> None:
    """Once made into code, an expression keeps no closures of its tree (a third of what it
    holds) and gives the same value as before."""
    compiled = compile_expression("i * 0.75 + d['k']['m'] - 1")
    before = outcome(compiled)
    assert compiled.run is not None
    compiled.materialize()
    assert compiled.code is not None and compiled.run is None
    assert outcome(compiled) == before == ("value", "2.75")


@settings(max_examples=1500, deadline=None)
@given(SOUP)
def test_the_leading_name_of_any_quick_expression_is_looked_up_first(soup: list) -> None:
    """The same as the listed shapes, for whatever the token soup makes that the quick
    compiler reads."""
    text = "".join(piece + space for piece, space in soup).strip()
    parsed = parse_quick(text)
    if parsed is None or leading_name(parsed[0]) is None:
        return
    tree, guarded = parsed
    code = code_of(tree, guarded)
    variants = [Compiled(text, None, guarded, run=runner(tree))]
    if code is not None:
        variants.append(Compiled(text, code, guarded))
    for compiled in variants:
        assert first_lookup(compiled, Policy()) == leading_name(tree), text
