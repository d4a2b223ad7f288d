"""Unit tests for xacrokit.arithmetic: plain arithmetic compiled as the general compiler would."""

from __future__ import annotations

import ast
import subprocess
import sys
import types
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from xacrokit.arithmetic import MAX_LENGTH, arithmetic_source, compile_arithmetic
from xacrokit.compiled import HELPERS, Compiled, ExpressionError
from xacrokit.expressions import compile_expression, is_constant
from xacrokit.rewrite import checked_tree, compile_checked
from xacrokit.sandbox import Limits, Policy, SandboxError


def general_tree(text: str) -> tuple[str, bool]:
    """The general compiler's rewritten tree (without positions) and whether it is guarded."""
    body, rewriter = checked_tree(text, text)
    return ast.dump(body), rewriter.guarded


def quick_tree(text: str) -> tuple[str, bool]:
    """The tree of the quick compiler's source, its helper tuple read as the helper's name."""
    found = arithmetic_source(text)
    assert found is not None, text
    source, guarded = found
    binop = f"_xk_[{HELPERS.index('_xk_binop')}]"
    return ast.dump(ast.parse(source.replace(binop, "_xk_binop"), mode="eval").body), guarded


VALUES: dict[str, Any] = {"i": 3, "j": -2, "f": 0.5, "g": 2.0, "s": "ab", "l": [1], "b": True,
                          "n": None, "z": 0, "big": 10 ** 12}


def outcome(compiled: Compiled) -> tuple[str, str]:
    """What evaluating gives in the sandbox: the value's repr, or the error's type and text."""
    policy = Policy(Limits(max_string=1000, max_collection=1000))
    scope: dict[str, Any] = {"__builtins__": {}, **VALUES}
    try:
        return "value", repr(policy.evaluate(compiled, scope))
    except (ArithmeticError, TypeError, NameError, SandboxError) as exc:
        return type(exc).__name__, str(exc)


def both(text: str) -> tuple[Compiled, Compiled]:
    quick = compile_arithmetic(text)
    assert quick is not None, text
    return Compiled(text, quick[0], quick[1]), compile_checked(text, text)


# -- the same code as the general compiler ---------------------------------------------------

@pytest.mark.parametrize("text", [
    "1", "-0.00284", "a - b", "a + b", "a + 1", "1 + a", "a + 1.5", "a * b", "a * 2", "2 * a",
    "a * 2.0", "2.5 * a", "2 * 3", "a / 2", "-a", "+a", "- - a", "-a * b", "a - -1", "a + -1",
    "(1) + a", "(a + 1) * 2", "a * (2.0)", "1e-3 * x", "1E+3 + x", "2.e5", ".5 + x", "1. * x",
    "00 + x", "0e0", "x1e - 3", "(729.0/25.0)*(22.0/16.0)", "-13/3 * 127.532/15.28",
    "0.5*((reflect+1)*ual_ixx+(1-reflect)*uar_ixx)", "cal_caster_bl - M_PI / 4 + M_PI",
    "a\t+\tb", "((((a))))", "a+b+c+d", "a*b*c/d-e",
])
def test_the_same_tree_as_the_general_compiler(text: str) -> None:
    """Parsed back, the quick compiler's source is the general compiler's rewritten tree, and it
    guards exactly when that one does."""
    assert quick_tree(text) == general_tree(text)


@pytest.mark.parametrize("text, guarded", [
    ("a + b", True), ("a + 1", False), ("1.0 + a", False), ("a + -1", True), ("a * b", True),
    ("a * 2", True), ("a * 2.0", False), ("a - b", False), ("a / b", False), ("-a", False),
    ("(a + 1) * 2", True), ("(a + 1) * 2.0", False),
])
def test_plus_and_times_are_guarded_by_the_general_rule(text: str, guarded: bool) -> None:
    """`+` is safe with a number on one side, `*` with a float on one side (`-1` is a sign on a
    number, not a number); a guarded expression takes the helpers, an unguarded one nothing."""
    code, is_guarded = compile_arithmetic(text)
    assert is_guarded is guarded
    assert code.co_argcount == 0 and bool(code.co_flags & 0x04) is guarded   # CO_VARARGS
    assert code.co_filename == "<expression>"


@pytest.mark.parametrize("text", [
    "a + b", "s + s", "s * i", "l * 2", "i * i * big", "a - 1", "s - 1", "i / z", "f / g",
    "-s", "big * big", "b + b", "n + 1", "missing * 2", "1 / 0", "i + 1.5", "2 * 3", "-0.00284",
    "l + l", "s * 1000",
])
def test_evaluates_as_the_general_compilers_code(text: str) -> None:
    """Values and errors (type errors, division by zero, unknown names, the sandbox's limits)
    are the same whichever compiler made the code."""
    quick, general = both(text)
    assert outcome(quick) == outcome(general)


@pytest.mark.parametrize("text", ["-0.00284", "0.5*0.293", "1/0", "2*3", "x - 1", "-x", "1 + 2"])
def test_is_constant_agrees_with_the_general_compiler(text: str) -> None:
    general = compile_checked(text, text)
    code = general.code
    expected = (not general.guarded and not code.co_names
                and not any(type(c) is types.CodeType for c in code.co_consts))
    assert is_constant(text) is expected


# -- what it leaves to the general compiler --------------------------------------------------

@pytest.mark.parametrize("text", [
    "", "()", "a.b", "f(x)", "a (b)", "a ** b", "a // b", "a % b", "a @ b", "a << b", "_x + 1",
    "__import__", "a + _xk_", "True + 1", "None", "'a' + b", "x if y else z", "a == b",
    "not a", "a and b", "007", "1_000", "0x1f", "1j", "1e", "1e-", "1.5.2", "2x", "1 .5",
    "a b", "a +", "* a", "(a", "a)", "a\n+ b", "a\r+b", "a\x0c+b", "é + 1", "[a]", "a, b",
    "1e-3e", "-", "a ++", "x" * (MAX_LENGTH + 1),
])
def test_anything_else_is_left_to_the_general_compiler(text: str) -> None:
    assert arithmetic_source(text) is None
    assert compile_arithmetic(text) is None


def test_refused_and_invalid_texts_keep_the_general_compilers_errors() -> None:
    """The quick compiler never answers for a text the general one refuses: the error (and
    its offset) is the general compiler's."""
    with pytest.raises(ExpressionError) as info:
        compile_expression("a + __b")
    assert info.value.message == "Use of invalid name(s): __b"
    with pytest.raises(ExpressionError) as info:
        compile_expression("1 +* 2")
    assert info.value.message.startswith("invalid syntax")
    with pytest.raises(ExpressionError) as info:
        compile_expression("007 + 1")
    assert info.value.message.startswith("invalid syntax")


# -- random arithmetic and near misses ---------------------------------------------------------

NAMES = st.sampled_from(["a", "b", "x1", "M_PI", "reflect", "i", "f", "s", "l", "z", "missing"])
NUMBERS = st.sampled_from(["0", "1", "2", "10", "00", "0.5", "2.", ".25", "1e-3", "3E+2", "2.5e1"])


def _arithmetic(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    spaced = st.sampled_from(["", " "])
    binary = st.tuples(children, spaced, st.sampled_from("+-*/"), spaced, children).map("".join)
    return binary | children.map("({})".format) | children.map("-{}".format) \
        | children.map("+{}".format)


ARITHMETIC = st.recursive(NAMES | NUMBERS, _arithmetic, max_leaves=12)


@settings(max_examples=300, deadline=None)
@given(ARITHMETIC)
def test_random_arithmetic_compiles_to_the_general_tree(text: str) -> None:
    if len(text) > MAX_LENGTH:
        assert arithmetic_source(text) is None
        return
    assert quick_tree(text) == general_tree(text)
    quick, general = both(text)
    assert outcome(quick) == outcome(general)


@settings(max_examples=500, deadline=None)
@given(st.text(alphabet="ab1_0.e+-*/() %'\t", max_size=14))
def test_near_misses_are_accepted_only_as_the_general_compiler_reads_them(text: str) -> None:
    """Random strings from arithmetic's characters and a few others: whatever the quick
    compiler accepts, the general one compiles to the same tree; whatever the general one
    refuses, the quick one leaves to it."""
    text = text.strip()
    try:
        expected = general_tree(text)
    except ExpressionError:
        assert arithmetic_source(text) is None
        return
    if arithmetic_source(text) is not None:
        assert quick_tree(text) == expected


def test_a_run_of_plain_arithmetic_does_not_set_up_the_ast(tmp_path: Any) -> None:
    """A document whose expressions are all names and arithmetic neither imports `_ast` nor
    calls `compile()` (either sets up every AST node type: time a command pays once), even
    when a macro body is used often enough to be compiled (subtree.py); one expression beyond
    arithmetic does."""
    calls = "".join(f'<xacro:m i="{i}"/>' for i in range(40))
    plain = ('<r xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="w" value="2"/>'
             '<xacro:macro name="m" params="i"><l n="l${i}"><v x="${i * 0.5 + w}"/></l>'
             '</xacro:macro>' + calls + '<a v="${w * 0.5 + 1}" u="${-w / 3}" t="${w + w}"/></r>')
    other = plain.replace("${w + w}", "${w == 2}")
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
