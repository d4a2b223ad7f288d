"""Evaluating text: plain text, `${expr}`, `$(command)` and escapes, with xacro's typing of results."""

from __future__ import annotations

from typing import Any

from .errors import XacroError, fail
from .expressions import ExpressionError, SandboxError, compile_expression
from .lexer import ESCAPE, EXPR, EXTENSION, INVALID, TEXT, Token, lex
from .substitution import substitute


def eval_text(text: str, scope: Any, ctx: Any) -> Any:
    """The value of `text` in `scope`: a lone `${}` keeps its type, anything else becomes a string."""
    if "$" not in text:
        return text
    tokens = lex(text)
    if tokens[-1].kind == INVALID:
        # The reference lexes one token ahead, so it fails before evaluating the token
        # just before the invalid text; the ones before that run (and may fail first).
        for token in tokens[:-2]:
            _eval_token(token, scope, ctx)
        bad = tokens[-1]
        err = XacroError(f"invalid expression: {bad.value}",
                         hint="a '$' must start ${...} or $(...); write $$ for a literal '$' before '{' or '('")
        err.span = (bad.offset, len(bad.value))
        raise err
    if len(tokens) == 1:
        return _eval_token(tokens[0], scope, ctx)
    return "".join([str(_eval_token(t, scope, ctx)) for t in tokens])


def _eval_token(token: Token, scope: Any, ctx: Any) -> Any:
    kind = token.kind
    if kind == TEXT or kind == ESCAPE:
        return token.value
    if kind == EXPR:
        return _eval_expression(token, scope, ctx)
    if kind == EXTENSION:
        inner = eval_text(token.value, scope, ctx)
        try:
            return substitute(f"$({inner})", ctx)
        except XacroError as err:
            _mark(err, token)
            raise
    fail(f"invalid expression: {token.value}")


def _eval_expression(token: Token, scope: Any, ctx: Any) -> Any:
    source = eval_text(token.value, scope, ctx)
    try:
        compiled = compile_expression(source)
    except ExpressionError as exc:
        err = XacroError(exc.message, notes=[f"when evaluating expression '{token.value}'"])
        err.span = (token.offset + 2 + (exc.offset or 0), exc.length)
        raise err from None
    try:
        return ctx.policy.evaluate(compiled, scope)
    except XacroError as err:
        _mark(err, token)
        err.notes.append(f"when evaluating expression '{token.value}'")
        raise
    except SandboxError as exc:
        raise _expression_error(str(exc), token) from None
    except RecursionError:
        raise _expression_error("expression recursion is too deep", token) from None
    except MemoryError:
        raise _expression_error("expression ran out of memory", token) from None
    except Exception as exc:   # the user's expression raised: report it as theirs
        raise _expression_error(str(exc) or type(exc).__name__, token, exc) from None


def _expression_error(message: str, token: Token, exc: BaseException | None = None) -> XacroError:
    err = XacroError(message, notes=[f"when evaluating expression '{token.value}'"], cause=exc)
    _mark(err, token)
    return err


def _mark(err: XacroError, token: Token) -> None:
    """Remember where in the evaluated text the failing token is (the expander maps it to a column)."""
    if getattr(err, "span", None) is None and err.pos is None:
        err.span = (token.offset, len(token.value) + (3 if token.kind in (EXPR, EXTENSION) else 0))
