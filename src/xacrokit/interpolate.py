"""Evaluating text: plain text, `${expr}`, `$(command)` and escapes, with xacro's typing of results."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, NoReturn

from .errors import XacroError, did_you_mean
from .expressions import ExpressionError, compile_expression
from .expressions import leading_name as expression_leading_name
from .sandbox import SandboxError, undefined_name
from .lexer import ESCAPE, EXPR, EXTENSION, INVALID, TEXT, Token, lex
from .memo import memoised
from .substitution import substitute


def eval_text(text: str, scope: Any, ctx: Any) -> Any:
    """The value of `text` in `scope`: a lone `${}` keeps its type, anything else becomes a string.

    Errors carry `span`, the offset and length of the failing token in `text`.
    """
    if "$" not in text:
        return text
    plan = RECENT_PLANS[0].get(text)
    if plan is None:
        plan = plan_of(text)
    if plan is _GENERAL:
        return _eval_tokens(text, scope, ctx)
    if type(plan) is tuple:   # a lone ${expr}: its value, typed
        return evaluate_compiled(plan[0], plan[1], scope, ctx)
    # The loop of every mixed text: a lone name is looked up here, and a number the policy
    # writes at once is written here (one call less each, for the commonest pieces).
    policy = ctx.policy
    quick_types, quick_int = policy.quick_text_types, policy.quick_int
    pieces = []
    size = 0
    late: list[int] | None = None   # the pieces written once every part is evaluated
    for part in plan:
        if type(part) is not str:
            compiled, token = part
            if compiled is None:   # a $(...) with no `$` inside: its value is text
                part = _substituted(token, ctx)
                size += len(part)
                pieces.append(part)
                continue
            name = compiled.name
            if name is None:
                part = evaluate_compiled(compiled, token, scope, ctx)
            else:
                try:
                    part = scope[name]
                except Exception as exc:
                    _reraise(exc, compiled, token, scope)
            kind = type(part)
            if kind is not str:
                if kind in quick_types or (kind is int and -quick_int < part < quick_int):
                    part = str(part)
                else:
                    # xacro writes the values when every part is evaluated: a later part
                    # may still change this list or dict (`${l}${l.append(1) or ''}`)
                    if late is None:
                        late = []
                    late.append(len(pieces))
                    pieces.append(part)
                    continue
        size += len(part)
        pieces.append(part)
    if late is not None:
        for index in late:
            text = pieces[index] = ctx.text(pieces[index])
            size += len(text)
    if size > policy.limits.max_string:
        return _joined(pieces, ctx)   # refused there
    return "".join(pieces)


def leading_name(text: str) -> tuple[str | None, Token | None, Any]:
    """(name, token, plan): the name eval_text(text) looks up before anything else happens
    and the token holding it, the leading name of the text's first piece to evaluate
    (expressions.leading_name), or (None, None, plan) when there is none (a text without a
    plan, or with a `$(...)` or a constant first); `plan` is what eval_planned takes."""
    if "$" not in text:
        return None, None, None
    plan = RECENT_PLANS[0].get(text)
    if plan is None:
        plan = plan_of(text)
    first = plan
    if plan is _GENERAL:
        return None, None, plan
    if type(plan) is not tuple:
        first = next((part for part in plan if type(part) is not str), None)
        if first is None:
            return None, None, plan
    compiled, token = first
    if compiled is None:
        return None, None, plan
    # interned either way (compile_expression, expressions.leading_name)
    name = compiled.name if compiled.name is not None else expression_leading_name(token.value)
    return name, (token if name is not None else None), plan


def eval_planned(text: str, plan: Any, scope: Any, ctx: Any) -> Any:
    """eval_text(text) with its plan in hand (from leading_name; None: look it up): a lone
    `${expr}` is evaluated as eval_text evaluates it, anything else by eval_text."""
    if type(plan) is tuple:
        return evaluate_compiled(plan[0], plan[1], scope, ctx)
    return eval_text(text, scope, ctx)


def passed_through(err: XacroError, token: Token) -> None:
    """What becomes of an error raised by the lookup of a text's leading name (leading_name) on
    its way out of eval_text: what _reraise does to it."""
    _mark(err, token)
    if not any(note.startswith("when evaluating expression") for note in err.notes):
        err.notes.append(f"when evaluating expression '{token.value}'")


def _substituted(token: Token, ctx: Any) -> str:
    """A planned `$(...)`: what _eval_token does with it (its contents hold no `$`)."""
    try:
        return substitute(f"$({token.value})", ctx)
    except XacroError as err:
        _mark(err, token)
        raise


def _joined(pieces: list[str], ctx: Any) -> str:
    """The pieces of a text joined, refused first if the result would be over the string limit."""
    limit = ctx.policy.limits.max_string
    if len(pieces) > 1 and sum(map(len, pieces)) > limit:
        raise XacroError(f"the text would be {sum(map(len, pieces))} characters long, over the "
                         f"limit of {limit} (--max-string-length)",
                         hint="a property that repeats another one doubles in size at every step")
    return "".join(pieces)


_GENERAL = object()   # a plan: evaluate token by token (nested $, $(...), invalid text)
PLAN_GENERATION = 32768   # plans kept per generation (memo.memoised, with its second-use rule)


@memoised(PLAN_GENERATION, second_use=True)
def plan_of(text: str) -> Any:
    """How to evaluate `text` quickly when it is plain text, `${}`s and `$()`s with nothing nested.

    A tuple (compiled, token) for a lone expression, a list of strings and such tuples for a
    mix (with compiled None for a `$(...)`: its value is always text, so even a lone one is a
    list), or _GENERAL. Only texts whose expressions compile get a plan, so errors (which the
    general path reports) are unchanged. A plan depends on the text alone, so plans are shared
    by every expansion in the process, like the compiled expressions they hold. Once the memo
    is busy, a plan is kept only from its text's second use on (memo.memoised): a long chain of
    one-off properties holds no plans in its first run, and its repeated runs find it planned.
    """
    tokens = lex(text)
    parts: list[Any] = []
    for token in tokens:
        if token.kind == TEXT or token.kind == ESCAPE:
            parts.append(token.value)
        elif token.kind == EXPR and "$" not in token.value:
            try:
                compiled = compile_expression(token.value)
            except ExpressionError:
                return _GENERAL
            if compiled.warnings:   # the general path reports them (_eval_expression)
                return _GENERAL
            parts.append((compiled, token))
        elif token.kind == EXTENSION and "$" not in token.value:
            parts.append((None, token))   # substituted as it is met (_substituted): text
        else:
            return _GENERAL
    if len(parts) == 1 and type(parts[0]) is tuple and parts[0][0] is not None:
        return parts[0]
    return parts


# The memo's own [recent, older] tables: callers look a plan up here first, without a call.
RECENT_PLANS = plan_of.tables   # type: ignore[attr-defined]


def _eval_tokens(text: str, scope: Any, ctx: Any) -> Any:
    tokens = lex(text)
    if tokens[-1].kind == INVALID:
        # The reference lexes one token ahead, so it fails before evaluating the token
        # just before the invalid text; the ones before that run (and may fail first).
        for token in tokens[:-2]:
            _eval_token(token, scope, ctx)
        bad = tokens[-1]
        err = XacroError(f"invalid expression: {bad.value}",
                         hint="a '$' must start ${...} or $(...); write $$ for a literal '$' "
                              "before '{' or '('")
        err.span = (bad.offset, len(bad.value))
        err.snippet = bad.value
        raise err
    if len(tokens) == 1:
        return _eval_token(tokens[0], scope, ctx)
    # every part is evaluated before any is written, as xacro does (see eval_text)
    values = [_eval_token(t, scope, ctx) for t in tokens]
    return _joined([ctx.text(value) for value in values], ctx)


def _eval_token(token: Token, scope: Any, ctx: Any) -> Any:
    kind = token.kind
    if kind == TEXT or kind == ESCAPE:
        return token.value
    if kind == EXPR:
        return _eval_expression(token, scope, ctx)
    if kind == EXTENSION:
        inner = _inner(token, scope, ctx)
        try:
            return substitute(f"$({inner})", ctx)
        except XacroError as err:
            _mark(err, token)
            raise
    raise AssertionError(f"unexpected token {token!r}")   # pragma: no cover


def _inner(token: Token, scope: Any, ctx: Any) -> Any:
    """The token's contents with their own ${}/$() substituted (xacro evaluates them first)."""
    try:
        return eval_text(token.value, scope, ctx)
    except XacroError as err:
        if err.span is not None and err.pos is None:
            offset, length = err.span
            err.span = (token.offset + 2 + offset, length)
        raise


def _eval_expression(token: Token, scope: Any, ctx: Any) -> Any:
    source = str(_inner(token, scope, ctx))
    try:
        compiled = compile_expression(source)
    except ExpressionError as exc:
        err = XacroError(exc.message, notes=[f"when evaluating expression '{token.value}'"],
                         hint=exc.hint)
        if exc.offset is not None and source == token.value:
            err.span = (token.offset + 2 + exc.offset, exc.length or 1)
        else:
            _mark(err, token)
        raise err from None
    if compiled.warnings:
        ctx.expression_warnings(compiled, "${" + token.value + "}")
    return evaluate_compiled(compiled, token, scope, ctx)


def evaluate_compiled(compiled: Any, token: Token, scope: Any, ctx: Any) -> Any:
    """Run a compiled expression; its failures become XacroErrors marked at `token`."""
    name = compiled.name
    try:
        if name is not None:   # a lone name: the scope's lookup, as eval does it (no code to run)
            return scope[name]
        return ctx.policy.evaluate(compiled, scope)
    except Exception as exc:
        _reraise(exc, compiled, token, scope)


def _reraise(exc: Exception, compiled: Any, token: Token, scope: Any) -> NoReturn:
    """Raise what the failure of a compiled expression means to the user (called in its except)."""
    if isinstance(exc, XacroError):
        passed_through(exc, token)
        raise exc
    if isinstance(exc, KeyError):
        if compiled.name is None:
            raise _user_error(exc, token) from None
        raise _name_error(undefined_name(compiled.name), token, scope) from None
    if isinstance(exc, NameError):
        raise _name_error(exc, token, scope) from None
    if isinstance(exc, SandboxError):
        raise _expression_error(str(exc), token) from None
    if isinstance(exc, RecursionError):
        raise _expression_error("expression recursion is too deep", token) from None
    if isinstance(exc, MemoryError):
        raise _expression_error("expression ran out of memory", token) from None
    raise _user_error(exc, token) from None   # the user's expression raised: report it as theirs


def _user_error(exc: Exception, token: Token) -> XacroError:
    message = str(exc)
    if not message or isinstance(exc, KeyError):
        message = f"{type(exc).__name__}: {message}" if message else type(exc).__name__
    return _expression_error(message, token, exc, getattr(exc, "hint", None))


def _name_error(exc: NameError, token: Token, scope: Any) -> XacroError:
    message = str(exc)
    name = getattr(exc, "name", None)
    if name and hasattr(scope, "names"):
        guess = did_you_mean(name, scope.names())
        if guess:
            message = f"{message} ({guess})"
    return _expression_error(message, token, exc,
                             getattr(exc, "hint", None) or "define it with <xacro:property name=\"...\" "
                             "value=\"...\"/> before it is used, or pass it as a macro parameter")


def _expression_error(message: str, token: Token, exc: BaseException | None = None,
                      hint: str | None = None) -> XacroError:
    err = XacroError(message, notes=[f"when evaluating expression '{token.value}'"], cause=exc,
                     hint=hint)
    _mark(err, token)
    return err


def _mark(err: XacroError, token: Token) -> None:
    """Remember where in the evaluated text the failing token is (the expander maps it to a column)."""
    if err.span is None and err.pos is None:
        width = len(token.value) + (3 if token.kind in (EXPR, EXTENSION) else 0)
        err.span = (token.offset, width)
        opener = "${" if token.kind == EXPR else "$("
        err.snippet = f"{opener}{token.value}{'}' if token.kind == EXPR else ')'}"
