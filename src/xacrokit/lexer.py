"""The text lexer: splits attribute and text values into plain text, `${…}`, `$(…)` and `$$` escapes.

The token rules are xacro 2.1.1's: no `}` inside `${}`, no `)` inside `$()`, `$$…{` / `$$…(`
drop one `$`, and a `$` not followed by text is an error unless it ends the string.
"""

from __future__ import annotations

import re
from collections import namedtuple
from functools import lru_cache

TEXT = 0
EXPR = 1        # ${...}: payload is the text between the braces
EXTENSION = 2   # $(...): payload is the text between the parentheses
ESCAPE = 3      # $$+{ or $$+(: payload is the token without its first '$'
INVALID = 4     # the unlexable rest of the text; evaluating it is an error

_RULES = (
    (ESCAPE, re.compile(r"\$\$+(\{|\()")),
    (EXPR, re.compile(r"\$\{[^\}]*\}")),
    (EXTENSION, re.compile(r"\$\([^\)]*\)")),
    (TEXT, re.compile(r"[^$]+|\$[^{($]+|\$$")),
)


class Token(namedtuple("Token", "kind value offset")):
    """One token: its kind, its text, and `offset`, where it starts in the lexed text."""

    __slots__ = ()


@lru_cache(maxsize=65536)
def lex(text: str) -> tuple[Token, ...]:
    """Tokens of `text` (a pure function, so it is memoised).

    Unlexable text becomes a final INVALID token rather than an exception, because the
    reference evaluates the tokens before it in order (their errors and messages come first).
    """
    tokens: list[Token] = []
    pos, end = 0, len(text)
    while pos < end:
        for kind, rule in _RULES:
            match = rule.match(text, pos)
            if match:
                value = match.group(0)
                if kind == EXPR or kind == EXTENSION:
                    value = value[2:-1]
                elif kind == ESCAPE:
                    value = value[1:]
                tokens.append(Token(kind, value, pos))
                pos = match.end()
                break
        else:
            tokens.append(Token(INVALID, text[pos:], pos))
            break
    return tuple(tokens)
