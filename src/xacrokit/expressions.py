"""The expression compiler: every `${}`, `$(eval)` and YAML unit expression goes through here.

A lone name is looked up, not run; the usual expressions (arithmetic, comparisons, boolean
operators, strings, calls and items) go through the quick compiler (quick.py); everything else
through the general one (rewrite.py: `ast` parsing, the node whitelist, the rewrite of attribute
access, calls and unbounded operators into calls of the sandbox's choke-point functions),
imported only when an expression needs it. Both give the same code for what they both accept.
"""

from __future__ import annotations

import sys

from .quick import code_of, parse_quick, runner
from .quick import leading_name as leading_name_of_tree
from .compiled import HELPERS, KEYWORDS, Compiled, ExpressionError
from .memo import memoised
from .sandbox import CodeType

__all__ = ["HELPERS", "KEYWORDS", "Compiled", "ExpressionError", "compile_expression", "is_constant",
           "leading_name"]


@memoised(32768, second_use=True)
def compile_expression(source: str) -> Compiled:
    """Parse, check and compile one expression (pure, hence memoised)."""
    text = source.strip()
    if _lone_name(text):   # the most common expression: nothing to check or rewrite
        return Compiled(text, None, False, name=sys.intern(text))   # interned, as in code
    parsed = parse_quick(text)
    if parsed is not None:
        tree, guarded = parsed
        return Compiled(text, None, guarded, run=runner(tree), make=lambda: code_of(tree, guarded))
    from .rewrite import compile_checked
    return compile_checked(source, text)


def _lone_name(text: str) -> bool:
    """A name that is looked up, not compiled (no keyword, nothing private)."""
    return text.isidentifier() and text.isascii() and not text.startswith("_") and text not in KEYWORDS


def leading_name(source: str) -> str | None:
    """The name the compiled expression looks up before anything else, which could fail, call
    a helper or be seen (quick.leading_name); None when a constant comes first, or when the
    general compiler compiles it. Asked only by chains of lazy properties (symbols.Scope).
    Interned, as compile_expression's lone names are."""
    text = source.strip()
    if _lone_name(text):
        return sys.intern(text)
    parsed = parse_quick(text)
    name = None if parsed is None else leading_name_of_tree(parsed[0])
    return sys.intern(name) if name is not None else None


def is_constant(source: str) -> bool:
    """Whether an expression's value depends on its text alone: literals and operators, with no
    name, call, attribute, assignment, comprehension or guarded operation (so every evaluation,
    in any scope, gives the same value or the same error)."""
    try:
        compiled = compile_expression(source)
    except ExpressionError:
        return False
    code = compiled.materialize()
    return (code is not None and not compiled.guarded and not code.co_names
            and not any(type(c) is CodeType for c in code.co_consts))
