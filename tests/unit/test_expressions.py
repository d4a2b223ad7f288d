"""Unit tests for xacrokit.expressions and the general compiler behind it (xacrokit.rewrite): the AST
whitelist, the rewrite into helpers, syntax errors."""

from __future__ import annotations

import ast
import types
import warnings
from typing import Any

import pytest

from xacrokit.expressions import HELPERS, Compiled, ExpressionError, is_constant, compile_expression
from xacrokit.rewrite import ALLOWED_NODES, compile_checked


class Recorder:
    """Choke-point functions that log what the rewritten code routes through them."""

    def __init__(self) -> None:
        self.log: list[tuple[Any, ...]] = []
        self.stored: dict[str, Any] = {}

    def attr(self, obj: Any, name: str) -> Any:
        self.log.append(("attr", name))
        return getattr(obj, name)

    def call(self, func: Any, *args: Any, **kwargs: Any) -> Any:
        self.log.append(("call", getattr(func, "__name__", func)))
        return func(*args, **kwargs)

    def binop(self, op: str, left: Any, right: Any) -> Any:
        self.log.append(("binop", op))
        return {"**": lambda: left ** right, "*": lambda: left * right,
                "<<": lambda: left << right, "+": lambda: left + right,
                "%": lambda: left % right}[op]()

    def store(self, name: str, value: Any) -> Any:
        self.log.append(("store", name))
        self.stored[name] = value
        return value

    def tick(self, units: int = 1) -> bool:
        self.log.append(("tick",) if units == 1 else ("tick", units))
        return True

    def compare(self, ops: tuple[str, ...], left: Any, right: Any, *later: Any) -> bool:
        # the comparators after the first come unevaluated (functions), as the policy's
        self.log.append(("compare", ops))
        table = {"Eq": lambda a, b: a == b, "NotEq": lambda a, b: a != b, "Lt": lambda a, b: a < b,
                 "LtE": lambda a, b: a <= b, "Gt": lambda a, b: a > b, "GtE": lambda a, b: a >= b,
                 "Is": lambda a, b: a is b, "IsNot": lambda a, b: a is not b,
                 "In": lambda a, b: a in b, "NotIn": lambda a, b: a not in b}
        if not table[ops[0]](left, right):
            return False
        for op, comparator in zip(ops[1:], later):
            left, right = right, comparator()
            if not table[op](left, right):
                return False
        return True

    def join(self, left: str, right: str) -> str:
        self.log.append(("join",))
        return left + right

    def format(self, value: Any, conversion: int, spec: str) -> str:
        self.log.append(("format", conversion, spec))
        if conversion == ord("r"):
            value = repr(value)
        return format(value, spec)

    def unpacked(self, func: Any) -> Any:
        """A call with unpacked arguments: Python unpacks them, then the call goes to call()."""
        return lambda *args, **kwargs: self.call(func, *args, **kwargs)

    def helpers(self) -> tuple[Any, ...]:
        return (self.attr, self.call, self.binop, self.store, self.tick, self.format,
                self.compare, self.join, self.unpacked)


def run(source: str, **names: Any) -> tuple[Any, Recorder]:
    """Compile `source` and run its code with `names` as globals and the recording helpers
    (a quick expression's code is made at once: test_quick compares its runner with it)."""
    compiled = compile_expression(source)
    recorder = Recorder()
    scope: dict[str, Any] = {"__builtins__": {}, **names}
    code = compiled.materialize()
    if compiled.name is not None:
        value = scope[compiled.name]
    elif compiled.guarded:
        value = types.FunctionType(code, scope)(*recorder.helpers())
    else:
        value = eval(code, scope)  # noqa: S307 - compiled by the sandbox compiler
    return value, recorder


def refused(source: str) -> ExpressionError:
    with pytest.raises(ExpressionError) as info:
        compile_expression(source)
    return info.value


# -- what compiles ----------------------------------------------------------------------------

@pytest.mark.parametrize("source, names, expected", [
    ("1 - 2", {}, -1),
    ("a[1:3]", {"a": [0, 1, 2, 3]}, [1, 2]),
    ("a if b else c", {"a": 1, "b": False, "c": 2}, 2),
    ("not a and b or c", {"a": 0, "b": 5, "c": 9}, 5),
    ("-a < b <= 3", {"a": 1, "b": 3}, True),
    ("{**d, 'k': 2}", {"d": {"j": 1}}, {"j": 1, "k": 2}),
    ("(lambda x, *r, y=2, **k: (x, r, y, k))(1, 5, z=3)", {}, (1, (5,), 2, {"z": 3})),
    ("[*a, *b]", {"a": [1], "b": (2,)}, [1, 2]),
    ("{x for x in a} | {9}", {"a": [1, 1]}, {1, 9}),
    ("{k: v for k, v in d}", {"d": [(1, 2)]}, {1: 2}),
    ("[x for *h, x in p]", {"p": [(1, 2, 3)]}, [3]),
    ("7 // 2, 7 / 2, 2 ** 3, 1 << 2, 6 >> 1, 5 & 3, 5 | 2, 5 ^ 1, ~0", {},
     (3, 3.5, 8, 4, 3, 1, 7, 4, -1)),
    ("a is None, a is not None, 1 in b, 1 not in b", {"a": None, "b": [1]},
     (True, False, True, False)),
    ("...", {}, Ellipsis),
    ("_single", {"_single": 4}, 4),    # one leading underscore is an ordinary name
])
def test_allowed_expressions_evaluate(source: str, names: dict[str, Any], expected: Any) -> None:
    assert run(source, **names)[0] == expected


def test_compiled_keeps_stripped_source() -> None:
    compiled = compile_expression("  1 - 2 \n")
    assert isinstance(compiled, Compiled)
    assert compiled.source == "1 - 2"


def test_a_lone_name_is_a_lookup_without_code() -> None:
    """The most common expression is not compiled at all (memory and time per expression)."""
    compiled = compile_expression(" wheel_radius ")
    assert (compiled.name, compiled.code, compiled.guarded) == ("wheel_radius", None, False)
    assert compile_expression("True").name is None   # a constant, not a name


def test_a_lone_names_name_is_interned() -> None:
    """Scopes hold interned keys (as compiled code does): the lookup then matches by identity."""
    import sys
    name = "".join(["wheel", "_base"])   # built at run time: a fresh string
    assert compile_expression(f" {name} ").name is sys.intern(name)


def test_plain_expression_is_not_guarded() -> None:
    """Code with nothing to route is compiled as it is: no lambda, no helpers (the general
    compiler's form; the quick one's is in test_quick)."""
    compiled = compile_checked("a[0] - b / 2 < 3", "a[0] - b / 2 < 3")
    assert compiled.guarded is False and compiled.stores is False
    assert compiled.code.co_name == "<module>"


def test_guarded_expression_is_a_lambda_of_the_helpers() -> None:
    """Guarded code is a lambda whose parameters are exactly the helpers, in order."""
    compiled = compile_checked("a.b", "a.b")
    assert compiled.guarded is True
    assert compiled.code.co_name == "<lambda>"
    assert compiled.code.co_argcount == len(HELPERS)
    assert compiled.code.co_varnames[:len(HELPERS)] == HELPERS
    assert HELPERS == ("_xk_attr", "_xk_call", "_xk_binop", "_xk_store", "_xk_tick", "_xk_format",
                       "_xk_compare", "_xk_join", "_xk_unpacked")


@pytest.mark.parametrize("source", ["f(*a)", "f(**k)", "f(1, *a, x=2, **k)"])
def test_a_call_with_unpacked_arguments_goes_through_the_unpacked_helper(source: str) -> None:
    """Python unpacks the arguments at the call of what `_xk_unpacked(f)` gives (so its
    messages name `f`), which calls `f` through the policy's call."""
    value, recorder = run(source, f=lambda *a, **k: (a, k), a=[7], k={"z": 9})
    assert value == eval(source, {"f": lambda *a, **k: (a, k), "a": [7], "k": {"z": 9}})  # noqa: S307
    assert [entry[0] for entry in recorder.log] == ["call"]


def test_a_users_lambda_keeps_its_own_name() -> None:
    """Inside the guarded lambda, a user's lambda is named `<lambda>` as Python's eval names it."""
    value, _ = run("(lambda x: x)", f=None)
    assert value.__qualname__ == "<lambda>"
    inner, _ = run("(lambda x: lambda: x)(1)", f=None)
    assert inner.__qualname__ == "<lambda>.<locals>.<lambda>"


# -- the rewrite ---------------------------------------------------------------------------------

def test_attribute_load_goes_through_attr_helper() -> None:
    value, recorder = run("s.upper", s="ab")
    assert value() == "AB"
    assert recorder.log == [("attr", "upper")]


def test_call_goes_through_call_helper() -> None:
    value, recorder = run("s.upper()", s="ab")
    assert value == "AB"
    assert recorder.log == [("attr", "upper"), ("call", "upper")]


def test_call_keeps_starred_and_keyword_arguments() -> None:
    def f(*args: Any, **kwargs: Any) -> Any:
        return args, kwargs
    value, recorder = run("f(1, *a, k=2, **m)", f=f, a=[3], m={"z": 4})
    assert value == ((1, 3), {"k": 2, "z": 4})
    assert recorder.log == [("call", "f")]


@pytest.mark.parametrize("source, op, expected", [
    ("a ** b", "**", 8), ("a * b", "*", 6), ("a << b", "<<", 16), ("a + b", "+", 5),
    ("a % b", "%", 2),
])
def test_unbounded_operators_go_through_binop(source: str, op: str, expected: int) -> None:
    value, recorder = run(source, a=2, b=3)
    assert value == expected
    assert recorder.log == [("binop", op)]


@pytest.mark.parametrize("source", ["a - b", "a / b", "a // b", "a >> b", "a & b", "a | b", "a ^ b"])
def test_bounded_operators_are_left_alone(source: str) -> None:
    assert compile_expression(source).guarded is False


def test_nested_operators_rewritten_inside_out() -> None:
    value, recorder = run("(a + b) * c.real", a=1, b=2, c=4)
    assert value == 12
    assert recorder.log == [("binop", "+"), ("attr", "real"), ("binop", "*")]


def test_augmented_forms_inside_lambda_bodies_are_rewritten() -> None:
    value, recorder = run("(lambda x: x * x)(3)")
    assert value == 9
    assert recorder.log == [("call", "<lambda>"), ("binop", "*")]


def test_every_comprehension_step_ticks() -> None:
    """A tick precedes the conditions of every generator, so nested loops are all counted."""
    value, recorder = run("[x * 0 + y for x in a if x for y in b]", a=[0, 1, 2], b=[5, 6])
    assert value == [5, 6, 5, 6]
    assert recorder.log.count(("tick",)) == 3 + 2 * 2   # 3 outer steps, 2 inner for each truthy x


@pytest.mark.parametrize("source", ["{x for x in a}", "{x: 1 for x in a}", "list(x for x in a)"])
def test_all_comprehension_kinds_tick(source: str) -> None:
    value, recorder = run(source, a=[1, 2], list=list)
    assert recorder.log.count(("tick",)) == 2


def test_formatted_values_go_through_format() -> None:
    value, recorder = run("f'{x!r:>{w}}|{y}'", x="a", w=5, y=3)
    assert value == "  'a'|3"
    # the nested {w} of the spec is a formatted value too, formatted (and joined) first; the
    # pieces are joined by the join helper, which checks their total size
    assert recorder.log == [("join",), ("format", -1, ""), ("join",), ("format", ord("r"), ">5"),
                            ("join",), ("join",), ("format", -1, ""), ("join",)]


def test_comparisons_with_variables_go_through_compare() -> None:
    value, recorder = run("a in b and x < y <= 3", a=1, b=[1, 2], x=1, y=2)
    assert value is True
    assert ("compare", ("In",)) in recorder.log and ("compare", ("Lt", "LtE")) in recorder.log


def test_comparison_with_a_constant_is_plain() -> None:
    assert compile_expression("x == 'left'").guarded is False


def test_generator_expressions_are_charged_when_made() -> None:
    value, recorder = run("python_sum(v for v in xs)", python_sum=sum, xs=[1, 2])
    assert value == 3
    assert ("tick", 100) in recorder.log


def test_item_assignment_targets_are_refused() -> None:
    err = refused("[0 for s['x'] in [1]]")
    assert "assigning to an item" in err.message


def test_walrus_goes_through_store_and_marks_compiled() -> None:
    compiled = compile_expression("(n := 2) + n")
    assert compiled.guarded and compiled.stores
    value, recorder = run("(n := 2) - 1")
    assert value == 1
    assert recorder.stored == {"n": 2}
    assert ("store", "n") in recorder.log


def test_expression_without_walrus_does_not_store() -> None:
    assert compile_expression("a.b").stores is False


# -- the whitelist: refused constructs -----------------------------------------------------------

@pytest.mark.parametrize("source, message, offset", [
    ("await x", "await is not allowed in expressions", 0),
    ("(yield)", "yield is not allowed in expressions", 1),
    ("(yield x)", "yield is not allowed in expressions", 1),
    ("(yield from x)", "yield from is not allowed in expressions", 1),
    ("  await x", "await is not allowed in expressions", 2),   # leading blanks counted
])
def test_refused_node_types(source: str, message: str, offset: int) -> None:
    err = refused(source)
    assert err.message == message
    assert err.offset == offset


def test_a_repeated_keyword_argument_is_a_syntax_error() -> None:
    """Python's parser lets `f(a=1, a=2)` through and its compiler refuses it: an invalid
    expression like any other, not a crash."""
    err = refused("dict(a=1, a=2)")
    assert err.message == "invalid syntax: keyword argument repeated: a"


def test_matrix_multiplication_is_refused() -> None:
    err = refused("a @ b")
    assert err.message == "the construct MatMult is not allowed in expressions"


def test_whitelist_excludes_statement_and_async_nodes() -> None:
    for node in (ast.Await, ast.Yield, ast.YieldFrom, ast.MatMult, ast.Import, ast.Assign,
                 ast.Del, ast.Delete, ast.FunctionDef):
        assert node not in ALLOWED_NODES
    for node in (ast.Starred, ast.NamedExpr, ast.Lambda, ast.JoinedStr, ast.Attribute):
        assert node in ALLOWED_NODES


@pytest.mark.parametrize("source", ["import os", "from os import path", "x = 1", "del x",
                                    "def f(): pass", "*a", "a, *b = c", "x += 1", "global x"])
def test_statements_are_impossible_in_eval_mode(source: str) -> None:
    """Imports, assignments and other statements are syntax errors, not refused nodes."""
    assert refused(source).message.startswith("invalid syntax")


@pytest.mark.parametrize("source, attr, offset", [
    ("a._b", "_b", 4),
    ("().__class__", "__class__", 12),   # the offset is the attribute's end (as in the golden output)
    ("  x.y._z", "_z", 8),
    ("f(a)._p.q", "_p", 7),
])
def test_private_attributes_refused(source: str, attr: str, offset: int) -> None:
    err = refused(source)
    assert err.message == f"access to attribute '{attr}' is not allowed"
    assert err.offset == offset


def test_private_attribute_inside_lambda_refused() -> None:
    """Every depth is checked, including code that would only run later."""
    assert refused("lambda o: o.__globals__").message == \
        "access to attribute '__globals__' is not allowed"


@pytest.mark.parametrize("source, name, offset", [
    ("__import__('os')", "__import__", 0),
    ("  __builtins__", "__builtins__", 2),
    ("[__x for __x in a]", "__x", 1),
    ("1 + __loader__", "__loader__", 4),
    ("(__n := 1)", "__n", 1),
])
def test_dunder_names_refused(source: str, name: str, offset: int) -> None:
    err = refused(source)
    assert err.message == f"Use of invalid name(s): {name}"
    assert (err.offset, err.length) == (offset, len(name))


@pytest.mark.parametrize("source, name, offset", [
    ("_xk_attr", "_xk_attr", 0),
    ("x + _xk_call", "_xk_call", 4),
    ("[1 for _xk_tick in a]", "_xk_tick", 7),
    ("(_xk_store := 1)", "_xk_store", 1),
])
def test_helper_names_are_reserved(source: str, name: str, offset: int) -> None:
    err = refused(source)
    assert err.message == f"the name '{name}' is reserved"
    assert err.offset == offset


def test_helper_names_reserved_as_lambda_parameters() -> None:
    """A lambda cannot shadow a helper for the code inside it."""
    err = refused("lambda _xk_attr: 1")
    assert err.message == "the name '_xk_attr' is reserved"
    assert err.offset == 7


def test_fullwidth_underscores_do_not_make_names() -> None:
    """U+FF3F is not an identifier character, so it cannot normalise into '__'."""
    assert refused("().＿＿class＿＿").message.startswith("invalid syntax: invalid character")


# -- syntax errors ---------------------------------------------------------------------------------

@pytest.mark.parametrize("source, offset, hint", [
    ("f(1", 1, "the parentheses do not balance: 1 '(' but 0 ')'"),
    ("[1", 0, "the brackets do not balance: 1 '[' but 0 ']'"),
    ("  [1", 2, "the brackets do not balance: 1 '[' but 0 ']'"),
    ("f(1))", 4, "the parentheses do not balance: 1 '(' but 2 ')'"),
    ("'abc", 0, "a string is not closed: check the quotes"),
    ('"a" "b', 4, "a string is not closed: check the quotes"),
    ("1 2", 2, None),
    ("x = 1", 2, None),
])
def test_syntax_error_offset_and_hint(source: str, offset: int, hint: str | None) -> None:
    err = refused(source)
    assert err.message.startswith("invalid syntax: ")
    assert err.offset == offset
    assert err.length == 1
    assert err.hint == hint


def test_syntax_error_message_is_pythons() -> None:
    assert refused("f(1").message == "invalid syntax: '(' was never closed"


def test_syntax_error_offset_never_past_the_text() -> None:
    for source in ("(", "a[", "'x", "f(a, "):
        err = refused(source)
        assert err.offset is None or err.offset <= len(source)


def test_syntax_error_on_a_later_line_has_no_offset() -> None:
    """An offset is only given for the first line (the text's columns are counted on it)."""
    err = refused("(1 +\n)")
    assert err.offset is None
    assert err.message == "invalid syntax: invalid syntax"


def test_too_deep_nesting_is_a_syntax_error() -> None:
    err = refused("(" * 300 + ")" * 300)
    assert err.message == "invalid syntax: too many nested parentheses"


def test_null_byte_is_an_expression_error() -> None:
    err = refused("1\x00")
    assert "null bytes" in err.message


def test_parser_exhaustion_has_a_message() -> None:
    err = refused("-" * 200_000 + "1")
    assert err.message.startswith("invalid expression: ")
    assert err.message[len("invalid expression: "):].strip() != ""


# -- memoisation -------------------------------------------------------------------------------------

def test_compile_is_memoised() -> None:
    """From its second use on at the latest, the same text gives the same Compiled object (it
    is a pure function of the text; when the first use is kept is memo.memoised's rule)."""
    once = compile_expression("memo_probe + 1")
    second = compile_expression("memo_probe + 1")
    assert compile_expression("memo_probe + 1") is second
    assert once.source == second.source


def test_memo_is_keyed_on_exact_text() -> None:
    """Different spellings are compiled separately but agree."""
    a = compile_expression("memo_probe2")
    b = compile_expression(" memo_probe2 ")
    assert a is not b
    assert a.source == b.source == "memo_probe2"


def test_errors_are_raised_again_each_time() -> None:
    """A refused expression is refused on every call (failures are not cached as results)."""
    for _ in range(2):
        assert refused("a._memo").message == "access to attribute '_memo' is not allowed"


def test_refusal_offsets_are_not_shifted_twice() -> None:
    """The lead-blank adjustment is applied per call, not accumulated on a shared error."""
    offsets = [refused("   a._q").offset for _ in range(3)]
    assert offsets == [7, 7, 7]


def test_our_keyword_list_is_pythons() -> None:
    """The lone-name shortcut and property names use our copy of the keyword list (importing
    `keyword` costs start-up); it must be exactly the running Python's."""
    import keyword

    from xacrokit.expressions import KEYWORDS
    assert KEYWORDS == frozenset(keyword.kwlist)


# -- constants ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("source", ["360.0", " -360.0 ", "2.0 * 180", "1/0", "(1, 2.5)", "'a' if 1 else 'b'",
                                    "1e308 * 10", "'90'", "-(3 - 1) / 4"])
def test_literals_and_operators_are_constant(source: str) -> None:
    assert is_constant(source)


@pytest.mark.parametrize("source", ["pi", "pi/2", "radians(90)", "x * 2", "math.pi", "'a' * 3",
                                    "2 ** 100", "[i for i in (1, 2)]", "(y := 1)", "lambda: 1",
                                    "1 +", "__import__", "[1, 2] + [3]", "1 in (1, 2)"])
def test_anything_named_called_or_guarded_is_not_constant(source: str) -> None:
    assert not is_constant(source)


# -- Python's compiler warnings ------------------------------------------------------------------

@pytest.mark.parametrize("source, message", [
    ("x is 1", '"is" with a literal. Did you mean "=="?'),
    ("x is not 1.5", '"is not" with a literal. Did you mean "!="?'),
    ("[1, 2][1, 2]", "list indices must be integers or slices, not tuple; perhaps you missed a comma?"),
    ("1if x else 2", "invalid decimal literal"),   # from Python's parser, not its compiler
])
def test_compiler_warnings_are_kept_not_printed(source: str, message: str) -> None:
    """What Python's compiler warns about goes on the Compiled (for the run to report at the
    expression's place), never to Python's warnings, even where they are errors (-W error)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("error")
        compiled = compile_checked(source, source)
    assert compiled.warnings == (message,)
    assert caught == []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert compile_expression(source).warnings == (message,)
    assert caught == []


@pytest.mark.parametrize("source", ["x == 1", "x is None", "a + 1", "f(1)[0]", "'ab'.upper()"])
def test_expressions_python_does_not_warn_about_have_no_warnings(source: str) -> None:
    assert compile_expression(source).warnings == ()
    assert compile_checked(source, source).warnings == ()


def test_a_compiled_warning_is_kept_for_the_guarded_lambda_too() -> None:
    compiled = compile_checked("f(x) is 2", "f(x) is 2")
    assert compiled.guarded
    assert compiled.warnings == ('"is" with a literal. Did you mean "=="?',)


def test_compiles_take_turns_and_leave_the_warning_filters_as_they_were(monkeypatch: pytest.MonkeyPatch) -> None:
    """catch_warnings swaps the process's filters: each compile holds the lock while they are
    swapped, so two threads cannot leave ours installed."""
    import builtins

    import xacrokit.rewrite as rewrite
    before = list(warnings.filters)
    held: list[bool] = []

    def spy(*args: Any) -> Any:
        held.append(rewrite._COMPILING.locked())
        return builtins.compile(*args)
    monkeypatch.setattr(rewrite, "compile", spy, raising=False)
    assert compile_checked("y is 1000", "y is 1000").warnings
    assert held == [True, True]   # the parse and the compile
    assert warnings.filters == before


def test_a_leading_name_is_interned() -> None:
    """A chain of lazy properties looks its leading names up in big scopes: by identity."""
    import sys
    from xacrokit.expressions import leading_name
    name = "".join(["arm", "_len"])   # built at run time: a fresh string
    assert leading_name(f"{name} + 1") is sys.intern(name)
    assert leading_name(f" {name} ") is sys.intern(name)
