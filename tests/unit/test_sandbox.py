"""Unit tests for xacrokit.sandbox: the policy every attribute access, call and operator passes."""

from __future__ import annotations

import types

import pytest

from xacrokit.api import process_string
from xacrokit.errors import XacroError
from xacrokit.sandbox import Limits, Policy, SandboxError, checked_math, trusted

DOC = '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">{}<a v="{}"/></robot>'
# braces cannot appear inside ${}: format strings come in through these properties
FORMATS = {"f_plus": "{0}+{1}", "f_class": "{0.__class__}", "f_named": "{a.__class__}",
           "f_wide": "{0:>999999999}"}


def value(expression: str, **settings: object) -> str:
    """The attribute text `${expression}` expands to (with the FORMATS properties defined)."""
    props = "".join(f'<xacro:property name="{k}" value="\'{v}\'"/>' for k, v in FORMATS.items())
    expression = expression.replace("&", "&amp;").replace("<", "&lt;")
    text = process_string(DOC.format(props, "${" + expression + "}"), **settings)
    return text.split('<a v="', 1)[1].split('"/>', 1)[0]


def refused(expression: str, **settings: object) -> str:
    with pytest.raises(XacroError) as caught:
        value(expression, **settings)
    return str(caught.value)


# -- what legitimate files do keeps working ------------------------------------------------------

@pytest.mark.parametrize("expression, expected", [
    ("python.list(python.map(lambda x: x * 2, [1, 2]))", "[2, 4]"),
    ("python.list(python.map(python.str, [1, 2]))", "['1', '2']"),
    ("python.list(python.filter(None, [0, 1, 2]))", "[1, 2]"),
    ("python.list(python.filter(lambda v: v > 1, [1, 2, 3]))", "[2, 3]"),
    ("python.sorted([3, 1, 2], key=lambda v: -v)", "[3, 2, 1]"),
    ("python.max([-3, 2], key=python.abs)", "-3"),
    ("python.min(['bb', 'a'], key=python.len)", "a"),
    ("'a-b'.split('-')", "['a', 'b']"),
    ("f_plus.format(1, 2)", "1+2"),
    ("'%d mm' % 5", "5 mm"),
    ("python.str(1.5).zfill(5)", "001.5"),
    ("python.isinstance(1, python.int)", "True"),
    ("python.type(1.5) is python.float", "True"),
    ("math.factorial(10)", "3628800"),
    ("2 ** 100", str(2 ** 100)),
])
def test_legitimate_expressions_work(expression: str, expected: str) -> None:
    assert value(expression) == expected


# -- higher-order builtins cannot be used to call what a direct call may not -------------------

@pytest.mark.parametrize("expression", [
    "python.list(python.map(python.vars, [python.type]))",
    "python.list(python.filter(python.vars, [python.type]))",
    "python.sorted([python.type], key=python.vars)",
    "python.max([python.type], key=python.vars)",
    "python.min([python.type], key=python.vars)",
    "sorted([python.type], key=python.vars)",
])
def test_vars_cannot_be_reached_through_callbacks(expression: str) -> None:
    assert "vars() is not allowed" in refused(expression)


def test_type_with_three_arguments_is_refused_through_map() -> None:
    message = refused("python.list(python.map(python.type, ['X'], [()], [python.dict()]))")
    assert "type() may only be called with one argument" in message


def test_vars_is_refused_directly() -> None:
    assert "vars() is not allowed" in refused("python.vars(python.type)")


def test_class_dictionary_cannot_be_subscripted_for_subclasses() -> None:
    # the chain that led to every class of the process: vars(type)['__subclasses__']
    message = refused("python.list(python.map(python.list(python.map(python.vars, [python.type]))[0]"
                      "['__subclasses__'], [python.int]))")
    assert "not allowed" in message


@pytest.mark.parametrize("expression", [
    "(1).__class__",
    "''.__class__.__mro__",
    "(lambda: 0).__globals__",
    "[x for x in [1]].__class__",
    "(x for x in [1]).gi_frame",
    "f_class.format(1)",
    "f_named.format_map(python.dict(a=1))",
    "str.format(f_class, 1)",
    "''.mro",
    "python.type(1).mro()",
])
def test_internals_are_out_of_reach(expression: str) -> None:
    message = refused(expression)
    assert "not allowed" in message or "attribute" in message


def test_function_type_cannot_be_called() -> None:
    assert "not allowed" in refused("python.type(lambda: 0)(None, python.dict())")


# -- limits --------------------------------------------------------------------------------------

def test_big_power_refused_before_computing() -> None:
    assert "--max-int-bits" in refused("9 ** 9 ** 9")


def test_string_repetition_refused_before_building() -> None:
    assert "--max-string-length" in refused("'a' * 10 ** 9")


def test_list_repetition_refused() -> None:
    assert "--max-collection" in refused("[0] * 10 ** 9")


def test_shift_refused() -> None:
    assert "--max-int-bits" in refused("1 << 10 ** 7")


def test_work_budget_bounds_comprehensions() -> None:
    assert "--max-work" in refused("python.len([i for i in python.range(1000) for j in python.range(1000)])",
                                   max_work=100_000)


def test_factorial_bounded() -> None:
    assert "math.factorial() of a number over 5000" in refused("math.factorial(10 ** 6)")


def test_format_width_bounded() -> None:
    assert "--max-string-length" in refused("f_wide.format(1)")


def test_percent_width_bounded() -> None:
    assert "--max-string-length" in refused("'%999999999d' % 1")


def test_join_size_checked_before_building() -> None:
    message = refused("('x' * 1000).join(['a'] * 20000)", max_string_length=1_000_000)
    assert "--max-string-length" in message


# -- the Policy object itself --------------------------------------------------------------------

def test_policy_refuses_underscore_names_on_anything() -> None:
    policy = Policy(Limits())
    with pytest.raises(SandboxError):
        policy.getattr("text", "__class__")


def test_policy_allows_only_marked_functions() -> None:
    policy = Policy(Limits())

    def ours() -> int:
        return 1
    with pytest.raises(SandboxError):
        policy.call(ours)
    assert policy.call(trusted(ours)) == 1


def test_policy_guards_key_functions() -> None:
    policy = Policy(Limits())

    def secret(v: int) -> int:
        return v
    with pytest.raises(SandboxError):
        policy.call(sorted, [2, 1], key=secret)


def test_policy_refuses_class_dictionaries_as_results() -> None:
    policy = Policy(Limits())
    with pytest.raises(SandboxError, match="mappingproxy"):
        policy.call(trusted(lambda: vars(type)))


def test_checked_math_keeps_every_name() -> None:
    names = checked_math()
    assert names["pi"] == pytest.approx(3.141592653589793)
    assert names["factorial"](5) == 120


# -- lone names are looked up the way eval looks them up ----------------------------------------------

def test_a_lone_name_reads_through_the_scope_lookup() -> None:
    from xacrokit.expressions import compile_expression

    class Recording(dict):
        def __getitem__(self, key: str) -> object:
            self.asked = key
            return dict.__getitem__(self, key)

    scope = Recording(width=2, __builtins__={})
    assert Policy().evaluate(compile_expression("width"), scope) == 2
    assert scope.asked == "width"


def test_a_missing_lone_name_is_the_name_error_eval_gives() -> None:
    from xacrokit.expressions import compile_expression
    scope = {"__builtins__": {}}
    with pytest.raises(NameError) as ours:
        Policy().evaluate(compile_expression("missing"), scope)
    with pytest.raises(NameError) as python:
        eval(compile("missing", "<e>", "eval"), scope)  # noqa: S307 - the behaviour we mirror
    assert (str(ours.value), ours.value.name) == (str(python.value), python.value.name)


@pytest.mark.parametrize("expression", ["python.str('x'.format)", "python.str(str.format_map)",
                                        "python.str(python.range)", "python.str(xacro.load_yaml)",
                                        "python.str(xacro.message)"])
def test_our_functions_written_as_text_do_not_show_our_internals(expression: str) -> None:
    text = process_string(f'<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><a v="${{{expression}}}"/></robot>')
    assert "&lt;function" in text   # as Python writes a function (escaped in the output)
    assert "<locals>" not in text and "Policy" not in text and "_run_symbols" not in text


# -- writing values as text ----------------------------------------------------------------------

@pytest.mark.parametrize("value, text", [
    (0.1 + 0.2, "0.30000000000000004"), (-2.2250738585072014e-308, "-2.2250738585072014e-308"),
    (True, "True"), (10 ** 18 - 1, "999999999999999999"), (-10 ** 18, "-" + "1" + "0" * 18),
    (10 ** 40, "1" + "0" * 40), ([1, 2.5], "[1, 2.5]"), ("text", "text"),
])
def test_text_is_what_str_writes(value: object, text: str) -> None:
    assert Policy(Limits()).text(value) == text


@pytest.mark.parametrize("value", [0.5, 1 / 3, True, ["a" * 11]])
def test_a_tiny_string_limit_refuses_even_short_values(value: object) -> None:
    """Below the length of the longest float's text, floats and bools are refused as before
    (their text is estimated, not measured), as is anything longer."""
    with pytest.raises(SandboxError, match="max-string-length"):
        Policy(Limits(max_string=10)).text(value)


def test_under_a_tiny_limit_integers_are_measured_by_their_digits() -> None:
    policy = Policy(Limits(max_string=10))
    assert policy.text(123456789) == "123456789"
    with pytest.raises(SandboxError, match="max-string-length"):
        policy.text(10 ** 15)


def test_an_integer_too_long_to_write_is_refused() -> None:
    with pytest.raises(SandboxError, match="4300 digits"):
        Policy(Limits()).text(10 ** 5000)


def test_checked_math_gives_each_caller_its_own_dict() -> None:
    """The bounded functions are made once, but a caller that adds names changes only its copy."""
    first = checked_math()
    first["extra"] = 1
    second = checked_math()
    assert "extra" not in second
    assert second["factorial"] is first["factorial"]


# -- plain calls ------------------------------------------------------------------------------

def test_plain_calls_are_maths_builtins_abs_and_float_only() -> None:
    """The callables called without the general checks: never a bounded wrapper or a consumer."""
    import math
    from xacrokit.sandbox import _plain_calls
    plain = _plain_calls(None)
    assert id(math.radians) in plain and id(math.atan2) in plain and id(abs) in plain
    names = checked_math()
    for name in ("factorial", "comb", "perm", "prod", "lcm"):
        assert id(names[name]) not in plain
    assert not {id(f) for f in (sorted, min, max, sum, map, str, repr, type, vars, int)} & plain


@pytest.mark.parametrize("expression, expected", [
    ("radians(90)", "1.5707963267948966"), ("-radians(90)", "-1.5707963267948966"),
    ("math.sin(0)", "0.0"), ("python.abs(-2)", "2"), ("float('1.5')", "1.5"), ("atan2(1, 1)", "0.7853981633974483"),
])
def test_plain_calls_give_what_python_gives(expression: str, expected: str) -> None:
    assert value(expression) == expected


@pytest.mark.parametrize("expression, message", [
    ("math.pow(10, 400)", "math range error"), ("sqrt(-1)", "math domain error"),
    ("float('x')", "could not convert string to float: 'x'"),
    ("radians('a')", "must be real number, not str"),
])
def test_plain_calls_fail_as_python_does(expression: str, message: str) -> None:
    assert message in refused(expression)


def test_a_plain_call_still_needs_to_be_allowed() -> None:
    """math's functions are allowed to every policy; a policy that allows nothing refuses abs."""
    policy = Policy(Limits(), (), frozenset())
    with pytest.raises(SandboxError, match="calling 'abs' is not allowed"):
        policy.call(abs, -1)


# -- comparison chains ----------------------------------------------------------------------

@pytest.mark.parametrize("expression, expected", [
    ("1 < 0 < missing", "False"),                      # the quick compiler's tree, then its code
    ("1 < 0 < missing.attr", "False"),
    ("[1] == [2] == missing", "False"),
    ("'a' in 'b' in missing", "False"),
    ("[x for x in [1, 2] if 1 < x < 0 < missing]", "[]"),   # the general compiler's code
    ("(lambda: 1 < 0 < missing)()", "False"),
])
def test_a_comparison_chain_stops_at_its_first_false_comparison(expression: str, expected: str) -> None:
    """As in Python (and xacro 2.1.1): what follows a false comparison is never evaluated."""
    assert value(expression) == expected


@pytest.mark.parametrize("expression", ["0 < 1 < missing", "[x for x in [1] if 0 < x < missing]"])
def test_a_comparison_chain_goes_on_while_it_holds(expression: str) -> None:
    assert "name 'missing' is not defined" in refused(expression)


def test_a_comparison_chain_has_no_side_effect_past_a_false_comparison() -> None:
    doc = DOC.format('<xacro:property name="l" value="${[1]}"/>',
                     "${1 &lt; 0 &lt; (l.append(5) or 9)}${l}${0 &lt; 1 &lt; (l.append(6) or 9)}${l}")
    # (the parts are written once all are evaluated, as xacro joins them: [1, 6] twice)
    assert '<a v="False[1, 6]True[1, 6]"/>' in process_string(doc)


def test_each_comparison_of_a_chain_is_charged() -> None:
    """The comparators after the first are walked (and counted) only when they are reached."""
    policy = Policy(Limits(max_work=10_000))
    big = list(range(5_000))
    assert policy.compare(("Lt", "In"), 1, 0, lambda: 1 / 0) is False   # never reached
    assert policy.compare(("Lt", "In"), 0, 1, lambda: big) is True
    with pytest.raises(SandboxError, match="steps of work"):
        policy.compare(("Lt", "In", "In"), 0, 1, lambda: big, lambda: [big] * 2)


# -- containers that hold themselves -----------------------------------------------------------

@pytest.mark.parametrize("setup, expected", [
    ("${l.append(l) or l}", "[1, [...]]"),
    ("${l.append((l, [l, dict(k=l)])) or l}", "[1, ([...], [[...], {'k': [...]}])]"),
    ("${l.append(l) or [l, l]}", "[[1, [...]], [1, [...]]]"),   # shared, not nested: written twice
])
def test_a_container_that_holds_itself_is_written_as_python_writes_it(setup: str, expected: str) -> None:
    doc = DOC.format('<xacro:property name="l" value="${[1]}"/>', setup)
    assert f'<a v="{expected}"/>' in process_string(doc)


def test_a_dict_that_holds_itself_is_written_as_python_writes_it() -> None:
    assert value("(lambda d: d.update(b=d) or d)(dict(a=1))") == "{'a': 1, 'b': {...}}"


def test_deep_nesting_is_still_refused_when_it_is_not_a_cycle() -> None:
    policy = Policy(Limits())
    deep: list = []
    for _ in range(2000):
        deep = [deep]
    with pytest.raises(SandboxError, match="nested more than"):
        policy.text(deep)
    loop: list = [1]
    loop.append(loop)
    assert policy.text(loop) == "[1, [...]]"


# -- Python's own messages, as the reference's plain eval gives them -----------------------------

def python_error(expression: str) -> str:
    """What plain Python says when `expression` fails (the reference evaluates with eval)."""
    with pytest.raises(Exception) as caught:
        eval(expression, {"len": len})   # noqa: S307 - the oracle: Python itself, on our own test text
    return str(caught.value)


@pytest.mark.parametrize("expression", [
    "'a,b'.split(*1)",                      # not iterable
    "'a,b'.split(**'x')",                   # not a mapping
    "len(**'a')",
    "(lambda x: x)(*5)",
    "(lambda x: x)()",                      # a user's lambda is named as Python names it
    "(lambda x: x)(1, 2)",
    "(lambda x: x)(y=1)",
    "(lambda x: (lambda y: y)())(1)",
])
def test_a_call_python_refuses_is_refused_in_pythons_words(expression: str) -> None:
    """Unpacked arguments go through the policy like any call (Policy.unpacked), and Python
    names the function called in its message: the user's, never one of ours."""
    message = refused(expression.replace("len(", "python.len("))
    assert python_error(expression) in message and "Policy" not in message and "xacrokit" not in message


@pytest.mark.parametrize("expression, expected", [
    ("'a,b'.split(*[','])", "['a', 'b']"),
    ("python.max(*[1, 3, 2])", "3"),
    ("python.sorted(*[[3, 1]], **python.dict(reverse=True))", "[3, 1]"),
    ("(lambda *a, **k: python.len(a) + python.len(k))(*[1, 2], **python.dict(x=1))", "3"),
])
def test_unpacked_arguments_work(expression: str, expected: str) -> None:
    assert value(expression) == expected


def test_unpacked_arguments_are_still_checked() -> None:
    """The function called through unpacking passes the same policy as a plain call."""
    assert "type() may only be called with one argument" in refused("python.type(*['a', (), python.dict()])")
    assert "type() may only be called with one argument" in refused("python.type('a', *[(), python.dict()])")


@pytest.mark.parametrize("name", ["FunctionType", "CodeType", "MethodType", "BuiltinMethodType",
                                  "MethodDescriptorType", "ClassMethodDescriptorType",
                                  "WrapperDescriptorType", "MappingProxyType", "ModuleType",
                                  "CellType", "TracebackType", "FrameType"])
def test_the_policys_kinds_are_the_types_modules(name: str) -> None:
    """The policy tells callables and internals apart by the very types `types` names."""
    import xacrokit.sandbox as sandbox
    assert getattr(sandbox, name) is getattr(types, name)
    assert sandbox.BuiltinMethodType is types.BuiltinFunctionType


def test_a_plain_expansion_imports_neither_types_nor_argparse(tmp_path) -> None:
    """Start-up cost: the command expands a plain file without importing `types` or argparse."""
    import subprocess
    import sys
    robot = tmp_path / "r.xacro"
    robot.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                     '<xacro:property name="w" value="${2 * pi}"/><link name="l_${w}"/></robot>')
    code = ("import sys\nfrom xacrokit.cli import xacro_main\n"
            f"xacro_main([{str(robot)!r}, '-o', {str(tmp_path / 'out.urdf')!r}])\n"
            "print(sorted(m for m in ('types', 'argparse') if m in sys.modules))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"
    assert "l_6.28" in (tmp_path / "out.urdf").read_text()
