"""Unit tests for xacrokit.interpolate.eval_text: typing, escapes, nesting, error spans, plan cache."""

from __future__ import annotations

from typing import Any

import pytest

from xacrokit.context import Context, Options
from xacrokit.errors import Diagnostic, XacroError
from xacrokit.interpolate import _GENERAL, PLAN_GENERATION, RECENT_PLANS, eval_text, plan_of
from xacrokit.packages import PackageResolver
from xacrokit.symbols import Scope


@pytest.fixture
def ctx() -> Context:
    """A real processing context with one arg, `a:=1`, and no package lookups."""
    reported: list[Diagnostic] = []
    context = Context(Options(), {"a": "1"}, PackageResolver({}, {}, None, use_environment=False),
                      reported.append)
    context.reported = reported   # type: ignore[attr-defined]
    return context


@pytest.fixture
def scope(ctx: Context) -> Scope:
    top = ctx.new_scope()
    top.define("width", "3", lazy=False)
    top.define("name", "'base'", lazy=False)
    return top


def error(text: str, scope: Scope, ctx: Context) -> XacroError:
    with pytest.raises(XacroError) as info:
        eval_text(text, scope, ctx)
    return info.value


def spanned(text: str, err: XacroError) -> str:
    assert err.span is not None
    offset, length = err.span
    return text[offset: offset + length]


# -- typing ------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("${1+2}", 3),
    ("${ 1 }", 1),
    ("${width * 1.5}", 4.5),
    ("${[1, 2]}", [1, 2]),
    ("${width > 2}", True),
    ("${None}", None),
    ("${'5'}", "5"),            # a string result stays a string (no literal typing here)
    ("${name}", "base"),
])
def test_lone_expression_keeps_its_type(text: str, expected: Any, scope: Scope, ctx: Context) -> None:
    value = eval_text(text, scope, ctx)
    assert value == expected
    assert type(value) is type(expected)


@pytest.mark.parametrize("text, expected", [
    ("x${1}", "x1"),
    ("${1}${2}", "12"),
    (" ${width}", " 3"),
    ("${width} ", "3 "),
    ("${[1]}-${True}", "[1]-True"),
    ("${name}_link", "base_link"),
])
def test_mixed_text_is_a_string(text: str, expected: str, scope: Scope, ctx: Context) -> None:
    value = eval_text(text, scope, ctx)
    assert value == expected and type(value) is str


@pytest.mark.parametrize("text, expected", [
    ("${items}${items.append(1) or ''}", "[0, 1]"),                 # planned (quick path)
    ("${items} ${items.pop() or 'x'}${items}", "[] x[]"),
    ("${items}$(arg a)${items.append(2) or 3}", "[0, 2]13"),        # token by token ($())
    ("${table}${table.update(k=1) or ''}", "{'k': 1}"),
])
def test_every_part_is_evaluated_before_any_is_written(text: str, expected: str, scope: Scope,
                                                        ctx: Context) -> None:
    """As xacro joins the parts: a later part that changes an earlier part's list shows there."""
    scope.define("items", [0], lazy=False)
    scope.define("table", {}, lazy=False)
    assert eval_text(text, scope, ctx) == expected


def test_text_without_dollar_is_returned_as_is(scope: Scope, ctx: Context) -> None:
    text = "plain {text} (here)"
    assert eval_text(text, scope, ctx) is text
    assert text not in RECENT_PLANS[0] and text not in RECENT_PLANS[1]   # nothing to plan


def test_extension_result_is_text(scope: Scope, ctx: Context) -> None:
    """$(arg) gives the arg's text, untyped."""
    assert eval_text("$(arg a)", scope, ctx) == "1"
    assert type(eval_text("$(arg a)", scope, ctx)) is str


# -- escapes ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("$${x}", "${x}"),
    ("$$(x)", "$(x)"),
    ("$$$(x)", "$$(x)"),        # only one '$' is dropped
    ("$$${width}", "$${width}"),
    ("a$b", "a$b"),             # a '$' not before '{' or '(' is text
    ("cost: 5$", "cost: 5$"),   # a '$' ending the text is text
    ("$", "$"),
    ("$${width}${width}", "${width}3"),
])
def test_dollar_escapes(text: str, expected: str, scope: Scope, ctx: Context) -> None:
    assert eval_text(text, scope, ctx) == expected


@pytest.mark.parametrize("text, offset", [("$$", 0), ("x$$", 1), ("${width}$$", 8)])
def test_double_dollar_without_brace_is_invalid(text: str, offset: int, scope: Scope,
                                                ctx: Context) -> None:
    err = error(text, scope, ctx)
    assert err.message == "invalid expression: $$"
    assert err.span == (offset, 2)
    assert err.snippet == "$$"
    assert "write $$ for a literal '$'" in err.hint


def test_invalid_text_fails_before_the_token_just_before_it(scope: Scope, ctx: Context) -> None:
    """As in the reference (which lexes one token ahead): the token right before the invalid
    text is not evaluated, but the ones before that are, and may fail first."""
    assert error("${1/0}$$", scope, ctx).message == "invalid expression: $$"
    assert error("${1/0}a$$", scope, ctx).message == "division by zero"


# -- nested $() inside ${} -----------------------------------------------------------------------

def test_nested_extension_is_substituted_first(scope: Scope, ctx: Context) -> None:
    assert eval_text("${$(arg a) + 1}", scope, ctx) == 2
    assert eval_text("${'$(arg a)' + 'x'}", scope, ctx) == "1x"


def test_nested_expression_inside_extension(scope: Scope, ctx: Context) -> None:
    """`$(arg ${...})`: the inner expression is evaluated, then the arg looked up."""
    ctx.args["k3"] = "three"
    assert eval_text("$(arg k${width})", scope, ctx) == "three"


def test_error_inside_nested_extension_span(scope: Scope, ctx: Context) -> None:
    """The span of a failing inner $() is mapped back to the outer text."""
    text = "x ${$(arg nope)}"
    err = error(text, scope, ctx)
    assert err.message == "Undefined substitution argument nope"
    assert spanned(text, err) == "$(arg nope)"
    assert err.snippet == "$(arg nope)"


def test_syntax_error_after_nested_substitution_marks_whole_token(scope: Scope, ctx: Context) -> None:
    """When the text was substituted, an offset in it means nothing in the source: the token."""
    text = "v=${$(arg a) 2}"
    err = error(text, scope, ctx)
    assert err.message.startswith("invalid syntax")
    assert spanned(text, err) == "${$(arg a) 2}"


# -- error spans and messages --------------------------------------------------------------------

def test_runtime_error_span_is_the_token(scope: Scope, ctx: Context) -> None:
    text = "abc ${1/0} def"
    err = error(text, scope, ctx)
    assert err.message == "division by zero"
    assert spanned(text, err) == "${1/0}"
    assert err.snippet == "${1/0}"
    assert err.notes == ["when evaluating expression '1/0'"]
    assert isinstance(err.cause, ZeroDivisionError)
    assert err.pos is None   # the caller (the expander) maps the span to a position


def test_syntax_error_span_points_inside_the_expression(scope: Scope, ctx: Context) -> None:
    text = "ab ${1 2}"
    err = error(text, scope, ctx)
    assert err.message == "invalid syntax: invalid syntax"
    assert err.span == (7, 1)
    assert text[7] == "2"
    assert err.notes == ["when evaluating expression '1 2'"]


def test_syntax_error_hint_is_passed_on(scope: Scope, ctx: Context) -> None:
    err = error("${f(1}", scope, ctx)
    assert err.hint == "the parentheses do not balance: 1 '(' but 0 ')'"


def test_empty_expression_is_an_error(scope: Scope, ctx: Context) -> None:
    err = error("${}", scope, ctx)
    assert err.message.startswith("invalid syntax")
    assert err.span == (0, 3)


def test_refused_attribute_is_an_error(scope: Scope, ctx: Context) -> None:
    err = error("${width._y}", scope, ctx)
    assert err.message == "access to attribute '_y' is not allowed"


def test_sandbox_refusal_is_an_error(scope: Scope, ctx: Context) -> None:
    text = "<${(lambda: 0).y}>"
    err = error(text, scope, ctx)
    assert err.message == "access to attributes of function objects is not allowed"
    assert spanned(text, err) == "${(lambda: 0).y}"
    assert err.notes == ["when evaluating expression '(lambda: 0).y'"]


def test_key_error_names_its_type(scope: Scope, ctx: Context) -> None:
    """A KeyError's text alone ('k') would say nothing, so its type is shown."""
    scope.define("d", {}, lazy=False)
    assert error("${d['k']}", scope, ctx).message == "KeyError: 'k'"
    assert error("${d[1]}", scope, ctx).message == "KeyError: 1"


def test_exception_without_message_is_its_type(scope: Scope, ctx: Context) -> None:
    def quiet() -> None:
        raise ValueError()
    scope.define("quiet", quiet, lazy=False)
    ctx.policy.allowed_callables = ctx.policy.allowed_callables | {id(quiet)}
    assert error("${quiet()}", scope, ctx).message == "ValueError"


def test_runaway_recursion_is_an_error(scope: Scope, ctx: Context) -> None:
    err = error("${(lambda f: f(f))(lambda f: f(f))}", scope, ctx)
    assert err.message == "expression recursion is too deep"


def test_name_error_suggests_close_name(scope: Scope, ctx: Context) -> None:
    err = error("${widht}", scope, ctx)
    assert err.message == "name 'widht' is not defined (did you mean 'width'?)"
    assert err.hint.startswith('define it with <xacro:property name="..." value="..."/>')
    assert isinstance(err.cause, NameError)
    assert err.span == (0, 8)


def test_name_error_without_close_name(scope: Scope, ctx: Context) -> None:
    assert error("${zzzq}", scope, ctx).message == "name 'zzzq' is not defined"


def test_name_error_suggests_from_enclosing_scopes(scope: Scope, ctx: Context) -> None:
    inner = Scope(Scope(scope))
    inner.define("radius", "1", lazy=False)
    assert "(did you mean 'radius'?)" in error("${raduis}", inner, ctx).message
    assert "(did you mean 'width'?)" in error("${widht}", inner, ctx).message


def test_error_in_second_expression_spans_it(scope: Scope, ctx: Context) -> None:
    text = "${width} ${nope}"
    err = error(text, scope, ctx)
    assert spanned(text, err) == "${nope}"


# -- walrus --------------------------------------------------------------------------------------

def test_walrus_defines_in_the_scope(scope: Scope, ctx: Context) -> None:
    assert eval_text("${(n := width + 1)}", scope, ctx) == 4
    assert eval_text("${n}", scope, ctx) == 4


# -- the plan cache ---------------------------------------------------------------------------------

def test_same_text_in_different_scopes_gives_each_scopes_value(scope: Scope, ctx: Context) -> None:
    """Plans are per text, values per scope: a cached plan never caches a value."""
    left, right = Scope(scope), Scope(scope)
    left.define("side", "'left'", lazy=False)
    right.define("side", "'right'", lazy=False)
    for text, expect_left, expect_right in [
        ("${side}", "left", "right"),
        ("${side}_wheel", "left_wheel", "right_wheel"),
        ("${side}_$(arg a)", "left_1", "right_1"),     # the general path
    ]:
        assert eval_text(text, left, ctx) == expect_left
        assert eval_text(text, right, ctx) == expect_right
        assert eval_text(text, left, ctx) == expect_left


def test_plan_kinds(scope: Scope, ctx: Context) -> None:
    """A lone expression plans to one (compiled, token); a mix to a list, a `$(...)` in it
    (even a lone one: its value is always text) as (None, token); nesting to general."""
    for _ in range(2):   # plans are kept from a text's second use on
        for text in ("${width}", "w=${width}!", "${width}$(arg a)", "$(arg a)", "$(eval 1 + 1)",
                     "${$(arg a)}", "$(arg ${'a'})"):
            eval_text(text, scope, ctx)
    assert type(RECENT_PLANS[0]["${width}"]) is tuple
    assert type(RECENT_PLANS[0]["w=${width}!"]) is list
    assert RECENT_PLANS[0]["w=${width}!"][0] == "w=" and RECENT_PLANS[0]["w=${width}!"][2] == "!"
    mixed = RECENT_PLANS[0]["${width}$(arg a)"]
    assert [type(c).__name__ for c, _ in mixed] == ["Compiled", "NoneType"] and mixed[1][1].value == "arg a"
    assert [(c, t.value) for c, t in RECENT_PLANS[0]["$(arg a)"]] == [(None, "arg a")]
    assert [(c, t.value) for c, t in RECENT_PLANS[0]["$(eval 1 + 1)"]] == [(None, "eval 1 + 1")]
    assert RECENT_PLANS[0]["${$(arg a)}"] is _GENERAL and RECENT_PLANS[0]["$(arg ${'a'})"] is _GENERAL


# a suffix that sends a text down the general path (a `$(...)` with `${}` inside), evaluated
# after what is before it
GENERAL = "$(arg ${'a'})"


def test_planned_substitutions_say_what_the_general_path_says(scope: Scope, ctx: Context) -> None:
    """A `$(...)` in a plan gives the general path's text and errors (marked at it)."""
    assert [eval_text("$(arg a)", scope, ctx) for _ in range(3)] == ["1"] * 3
    assert [eval_text("<$(arg a)|${width}>", scope, ctx) for _ in range(3)] == ["<1|3>"] * 3
    assert [eval_text("$(eval 1 + 1)", scope, ctx) for _ in range(3)] == ["2"] * 3
    assert eval_text("<$(arg a)|${width}>" + GENERAL, scope, ctx) == "<1|3>1"
    for text in ("x $(arg missing) y", "x $(nope a) y", "$(find)", "x ${width} $(env)", "$(eval 1/0)"):
        planned = [error(text, scope, ctx) for _ in range(3)]
        general = error(text + GENERAL, scope, ctx)
        assert {(e.message, e.span) for e in planned} == {(general.message, general.span)}, text


def test_text_that_does_not_compile_keeps_failing(scope: Scope, ctx: Context) -> None:
    """A bad expression gets the general plan, so every evaluation reports the same error."""
    first = error("a ${1 2}", scope, ctx)
    second = error("a ${1 2}", scope, ctx)
    assert RECENT_PLANS[0]["a ${1 2}"] is _GENERAL
    assert (first.message, first.span) == (second.message, second.span)


def test_planned_errors_match_general_errors(scope: Scope, ctx: Context) -> None:
    """The quick path reports the same message and span as the token-by-token path."""
    quick = error("a ${1/0}", scope, ctx)
    general = error("a ${1/0}" + GENERAL, scope, ctx)
    assert quick.message == general.message
    assert quick.span == general.span == (2, 6)
    assert quick.notes == general.notes


@pytest.mark.parametrize("text, results", [
    ("${items.pop(0)}", [1, 2, 3]),
    ("<${items.pop(0)}>", ["<1>", "<2>", "<3>"]),
    ("${items.pop(0)}$(arg a)", ["11", "21", "31"]),
    ("${items.pop(0)}${0}", ["10", "20", "30"]),
])
def test_side_effects_happen_once_per_evaluation(text: str, results: list[Any], scope: Scope,
                                                 ctx: Context) -> None:
    scope.define("items", [1, 2, 3], lazy=False)
    assert [eval_text(text, scope, ctx) for _ in range(3)] == results
    assert scope["items"] == []


def test_side_effects_before_a_failure_happen_once(scope: Scope, ctx: Context) -> None:
    scope.define("items", [1, 2, 3], lazy=False)
    error("${items.pop(0)} ${1/0}", scope, ctx)
    assert scope["items"] == [2, 3]


def test_plans_are_kept_in_two_bounded_generations(scope: Scope, ctx: Context) -> None:
    """A document with very many distinct texts does not hold a plan for each: old plans go and
    are made again when needed, with the same results. (Stand-in entries fill the generations:
    planning 2 x PLAN_GENERATION real texts would take seconds.)"""
    first = eval_text("w=${width}", scope, ctx)
    assert eval_text("w=${width}", scope, ctx) == first
    assert "w=${width}" in RECENT_PLANS[0]
    for round_ in range(2):
        recent = RECENT_PLANS[0]
        for n in range(PLAN_GENERATION - len(recent)):
            recent[f"stand-in {round_} {n}"] = _GENERAL
        for _ in range(2):   # kept at its second use: the full recent generation turns older
            eval_text(f"${{width + {round_}}}", scope, ctx)
        assert len(RECENT_PLANS[0]) == 1 and len(RECENT_PLANS[1]) == PLAN_GENERATION
    assert "w=${width}" not in RECENT_PLANS[0] and "w=${width}" not in RECENT_PLANS[1]
    assert eval_text("w=${width}", scope, ctx) == first


@pytest.fixture()
def recent_plans() -> Any:
    """Lets a test set the recent generation of plans; the real one is put back after."""
    saved = RECENT_PLANS[0]
    yield RECENT_PLANS
    RECENT_PLANS[0] = saved


def test_an_ordinary_document_keeps_its_plans_at_their_first_use(scope: Scope, ctx: Context,
                                                                 recent_plans: Any) -> None:
    """While the recent generation has room, a plan is kept at its first use: a run of an
    ordinary document plans nothing twice."""
    recent_plans[0] = {}
    text = "first ${width} use"
    assert eval_text(text, scope, ctx) == "first 3 use"
    assert text in RECENT_PLANS[0]


def test_in_a_busy_memo_a_text_used_once_is_not_kept(scope: Scope, ctx: Context,
                                                     recent_plans: Any) -> None:
    """Once the recent generation holds PLAN_GENERATION / 32 plans, a first use plans without
    keeping (a chain of one-off texts holds no memory); the second use keeps."""
    recent_plans[0] = {f"stand-in {n}": _GENERAL for n in range(PLAN_GENERATION // 32)}
    text = "once ${width} only"
    assert eval_text(text, scope, ctx) == "once 3 only"
    assert text not in RECENT_PLANS[0] and text not in RECENT_PLANS[1]
    assert eval_text(text, scope, ctx) == "once 3 only"
    assert text in RECENT_PLANS[0]


def test_plans_are_shared_by_every_expansion(scope: Scope, ctx: Context) -> None:
    """A plan depends on the text alone: another run's context finds it made."""
    other = Context(Options(), {"a": "1"}, PackageResolver({}, {}, None, use_environment=False),
                    lambda diagnostic: None)
    text = "shared ${width} plan"
    assert eval_text(text, scope, ctx) == eval_text(text, scope, ctx) == "shared 3 plan"
    made = RECENT_PLANS[0][text]
    assert eval_text(text, scope, other) == "shared 3 plan"
    assert RECENT_PLANS[0][text] is made and plan_of(text) is made


def tiny_limit_context(max_string: int) -> Context:
    return Context(Options(max_string_length=max_string), {"a": "1"},
                   PackageResolver({}, {}, None, use_environment=False), lambda diagnostic: None)


@pytest.mark.parametrize("value", ["0.5", "True", "10 ** 15"])
def test_a_tiny_string_limit_refuses_numbers_inside_mixed_text(value: str) -> None:
    """Mixed text writes numbers itself, by the policy's rule: under a tiny limit it refuses
    what the policy refuses, as a lone expression's text does."""
    ctx = tiny_limit_context(10)
    scope = ctx.new_scope()
    scope.define("v", f"${{{value}}}", lazy=True)
    with pytest.raises(XacroError, match="max-string-length"):
        eval_text("x=${v}", scope, ctx)
    with pytest.raises(XacroError, match="max-string-length"):
        ctx.text(eval_text("${v}", scope, ctx))


def test_under_a_tiny_limit_short_integers_are_still_written_in_mixed_text() -> None:
    ctx = tiny_limit_context(10)
    scope = ctx.new_scope()
    scope.define("v", "12345", lazy=False)
    assert eval_text("x=${v}", scope, ctx) == "x=12345"


@pytest.mark.parametrize("value, text", [
    ("3", "3"), ("-7", "-7"), ("2.5", "2.5"), ("1e-7", "1e-07"), ("True", "True"),
    ("10 ** 20", "100000000000000000000"), ("[1, 2]", "[1, 2]"), ("'s'", "s"),
])
def test_mixed_text_writes_values_as_a_lone_expression_does(value: str, text: str, scope: Scope,
                                                           ctx: Context) -> None:
    scope.define("v", f"${{{value}}}", lazy=True)
    assert eval_text("<${v}>", scope, ctx) == f"<{text}>"
    assert ctx.text(eval_text("${v}", scope, ctx)) == text


def test_an_undefined_name_in_mixed_text_fails_as_on_the_general_path(scope: Scope, ctx: Context) -> None:
    quick = error("a ${widht} b", scope, ctx)
    general = error("a ${widht} b$(arg a)", scope, ctx)
    assert quick.message == general.message and "did you mean 'width'" in quick.message
    assert quick.span == general.span == (2, 8)
    assert quick.notes == general.notes


def test_a_lazy_property_failing_inside_mixed_text_fails_once(scope: Scope, ctx: Context) -> None:
    """The name's lookup runs the property's expression once; its error comes out marked at
    the name, with the note of the expression that failed."""
    scope.define("items", [1], lazy=False)
    scope.define("bad", "${items.pop(0) / 0}", lazy=True)
    err = error("a ${bad} b", scope, ctx)
    assert "division by zero" in err.message
    assert scope["items"] == []
    assert any("when evaluating expression" in note for note in err.notes)


def test_an_expression_python_warns_about_is_evaluated_the_general_way(ctx: Context, scope: Scope) -> None:
    """No plan for it: the general path reports the compiler's warning (once per place) and
    evaluates it as Python does."""
    assert plan_of("${width is 3}") is _GENERAL
    assert plan_of("a ${width is 3} b") is _GENERAL
    assert eval_text("${width is 3}", scope, ctx) is True
    assert eval_text("${width is 3}", scope, ctx) is True
    assert [(d.severity, d.message) for d in ctx.reported] == [   # type: ignore[attr-defined]
        ("warning", '"is" with a literal. Did you mean "=="?')]
