"""The text lexer: splits attribute and text values into plain text, `${…}`, `$(…)` and `$$` escapes.

The token rules are xacro 2.1.1's: no `}` inside `${}`, no `)` inside `$()`, `$$…{` / `$$…(`
drop one `$`, and a `$` not followed by text is an error unless it ends the string.
"""

from __future__ import annotations

from .memo import memoised

TEXT = 0
EXPR = 1        # ${...}: payload is the text between the braces
EXTENSION = 2   # $(...): payload is the text between the parentheses
ESCAPE = 3      # $$+{ or $$+(: payload is the token without its first '$'
INVALID = 4     # the unlexable rest of the text; evaluating it is an error

class Token(tuple):
    """One token: its kind, its text, and `offset`, where it starts in the lexed text."""

    __slots__ = ()

    def __new__(cls, kind: int, value: str, offset: int) -> Token:
        return tuple.__new__(cls, (kind, value, offset))

    @property
    def kind(self) -> int:
        return self[0]

    @property
    def value(self) -> str:
        return self[1]

    @property
    def offset(self) -> int:
        return self[2]

    def __repr__(self) -> str:
        return f"Token(kind={self[0]!r}, value={self[1]!r}, offset={self[2]!r})"


@memoised(32768, second_use=True)
def lex(text: str) -> tuple[Token, ...]:
    """Tokens of `text` (a pure function, so it is memoised).

    Unlexable text becomes a final INVALID token rather than an exception, because the
    reference evaluates the tokens before it in order (their errors and messages come first).
    """
    # Hand-written for start-up time (importing `re` is a noticeable part of a small run);
    # the rules, tried in this order at each position, are the regular expressions
    #   ESCAPE  \$\$+(\{|\()      EXPR  \$\{[^\}]*\}      EXTENSION  \$\([^\)]*\)
    #   TEXT    [^$]+|\$[^{($]+|\$$
    # (tests/unit/test_lexer.py checks them against exactly these expressions).
    tokens: list[Token] = []
    pos, end = 0, len(text)
    find = text.find
    while pos < end:
        if text[pos] != "$":
            stop = find("$", pos)
            stop = end if stop < 0 else stop
            tokens.append(Token(TEXT, text[pos:stop], pos))
            pos = stop
            continue
        after = text[pos + 1] if pos + 1 < end else ""
        if after == "$":
            run = pos + 1
            while run < end and text[run] == "$":
                run += 1
            if run < end and text[run] in "{(":
                tokens.append(Token(ESCAPE, text[pos + 1:run + 1], pos))
                pos = run + 1
                continue
        elif after == "{" or after == "(":
            close = find("}" if after == "{" else ")", pos + 2)
            if close >= 0:
                tokens.append(Token(EXPR if after == "{" else EXTENSION, text[pos + 2:close], pos))
                pos = close + 1
                continue
        elif after == "":   # a lone '$' at the very end is text
            tokens.append(Token(TEXT, "$", pos))
            break
        else:   # '$' and the text up to the next '$', '{' or '('
            stop = pos + 1
            while stop < end and text[stop] not in "{($":
                stop += 1
            tokens.append(Token(TEXT, text[pos:stop], pos))
            pos = stop
            continue
        tokens.append(Token(INVALID, text[pos:], pos))
        break
    return tuple(tokens)
