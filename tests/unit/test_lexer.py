"""Unit tests for xacrokit.lexer: the ${…} / $(…) / $$ token rules of xacro 2.1.1."""

from __future__ import annotations

import pytest

from xacrokit.lexer import ESCAPE, EXPR, EXTENSION, INVALID, TEXT, Token, lex


def kinds_and_values(text: str) -> list[tuple[int, str]]:
    """The (kind, value) pairs of `text`'s tokens, without offsets."""
    return [(t.kind, t.value) for t in lex(text)]


@pytest.mark.parametrize("text, expected", [
    ("plain text", [(TEXT, "plain text")]),
    ("${a}", [(EXPR, "a")]),
    ("${a + b * 2}", [(EXPR, "a + b * 2")]),
    ("$(arg x)", [(EXTENSION, "arg x")]),
    ("a${b}c", [(TEXT, "a"), (EXPR, "b"), (TEXT, "c")]),
    ("${a}${b}", [(EXPR, "a"), (EXPR, "b")]),
    ("${a}$(arg b)", [(EXPR, "a"), (EXTENSION, "arg b")]),
    ("${}", [(EXPR, "")]),
    ("$()", [(EXTENSION, "")]),
])
def test_basic_tokens(text: str, expected: list[tuple[int, str]]) -> None:
    """Plain text, expressions and extensions are split with their payloads (delimiters dropped)."""
    assert kinds_and_values(text) == expected


@pytest.mark.parametrize("text, expected", [
    # `$$` before `{`/`(` drops exactly one `$`; the rest is ordinary text.
    ("$${x}", [(ESCAPE, "${"), (TEXT, "x}")]),
    ("$$(arg x)", [(ESCAPE, "$("), (TEXT, "arg x)")]),
    ("$$(", [(ESCAPE, "$(")]),
    ("$$$${x}", [(ESCAPE, "$$${"), (TEXT, "x}")]),
])
def test_double_dollar_escape_drops_one_dollar(text: str, expected: list[tuple[int, str]]) -> None:
    """An escape token is the matched `$$…{`/`$$…(` run without its first `$`."""
    assert kinds_and_values(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("$", [(TEXT, "$")]),
    ("cost: 5$", [(TEXT, "cost: 5"), (TEXT, "$")]),
    ("a $b", [(TEXT, "a "), (TEXT, "$b")]),
    ("$ b", [(TEXT, "$ b")]),
])
def test_dollar_not_starting_a_token_is_text(text: str, expected: list[tuple[int, str]]) -> None:
    """A `$` followed by ordinary characters, or ending the text, is plain text."""
    assert kinds_and_values(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("$$x", [(INVALID, "$$x")]),
    ("$$", [(INVALID, "$$")]),
    ("a $$", [(TEXT, "a "), (INVALID, "$$")]),
    ("${a", [(INVALID, "${a")]),
    ("x $(arg y", [(TEXT, "x "), (INVALID, "$(arg y")]),
])
def test_unlexable_rest_is_one_final_invalid_token(text: str, expected: list[tuple[int, str]]) -> None:
    """Text no rule matches becomes a single INVALID token holding the whole rest."""
    assert kinds_and_values(text) == expected


def test_closing_brace_ends_the_expression() -> None:
    """`}` cannot occur inside `${}`: the first one closes it, the rest is text."""
    assert kinds_and_values("${ {'a': 1}['a'] }") == [(EXPR, " {'a': 1"), (TEXT, "['a'] }")]


def test_closing_parenthesis_ends_the_extension() -> None:
    """`)` cannot occur inside `$()`: the first one closes it."""
    assert kinds_and_values("$(eval f(1))") == [(EXTENSION, "eval f(1"), (TEXT, ")")]


def test_expression_inside_extension_is_not_nested() -> None:
    """`$(arg ${x})` ends at the first `)`, and the `${x}` is part of its payload."""
    assert kinds_and_values("$(arg ${x})") == [(EXTENSION, "arg ${x}")]


def test_offsets_are_token_start_positions() -> None:
    """Each token's offset is where it starts in the lexed text."""
    text = "ab${c}$(arg d)$${e}f$"
    tokens = lex(text)
    assert [t.offset for t in tokens] == [0, 2, 6, 14, 17, 20]
    for token in tokens:
        if token.kind == TEXT:
            assert text.startswith(token.value, token.offset)
        else:
            assert text[token.offset] == "$"


def test_invalid_token_offset() -> None:
    """The INVALID token starts where lexing stopped."""
    tokens = lex("abc $$x")
    assert tokens[-1] == Token(INVALID, "$$x", 4)


def test_empty_text_has_no_tokens() -> None:
    """The empty string lexes to an empty tuple."""
    assert lex("") == ()


def test_multiline_text_is_one_token() -> None:
    """Newlines are ordinary text characters, inside and outside expressions."""
    assert kinds_and_values("a\nb ${x\n+1}") == [(TEXT, "a\nb "), (EXPR, "x\n+1")]


def test_tokens_are_named_tuples() -> None:
    """Tokens expose kind, value and offset by name."""
    token = lex("${a}")[0]
    assert (token.kind, token.value, token.offset) == (EXPR, "a", 0)


def test_memoised_returns_same_tuple_object() -> None:
    """From its second use on, lexing the same text gives the identical (cached, immutable)
    tuple (texts met once are not kept)."""
    text = "memo ${x} $(arg y)"
    once = lex(text)
    second = lex(text)
    assert isinstance(second, tuple) and once == second
    assert lex(text) is second


# -- the hand-written lexer against the regular expressions it stands for --------------------

import re  # noqa: E402

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

SPEC_RULES = (
    (ESCAPE, re.compile(r"\$\$+(\{|\()")),
    (EXPR, re.compile(r"\$\{[^\}]*\}")),
    (EXTENSION, re.compile(r"\$\([^\)]*\)")),
    (TEXT, re.compile(r"[^$]+|\$[^{($]+|\$$")),
)


def spec_lex(text: str) -> list[tuple[int, str, int]]:
    """xacro 2.1.1's token rules as regular expressions, tried in order at each position."""
    tokens, pos = [], 0
    while pos < len(text):
        for kind, rule in SPEC_RULES:
            match = rule.match(text, pos)
            if match:
                value = match.group(0)
                value = value[2:-1] if kind in (EXPR, EXTENSION) else value[1:] if kind == ESCAPE else value
                tokens.append((kind, value, pos))
                pos = match.end()
                break
        else:
            tokens.append((INVALID, text[pos:], pos))
            break
    return tokens


@settings(max_examples=3000, deadline=None)
@given(st.text(alphabet="${}()ab \n", max_size=24))
def test_lexer_equals_the_regular_expression_rules(text: str) -> None:
    assert [tuple(t) for t in lex(text)] == spec_lex(text)


@pytest.mark.parametrize("text", ["$", "a$", "$\n", "$$", "$$x", "${", "$(", "$$$", "${a", "$(a}",
                                  "$a{b}", "x$$$(y)", "$}{", "${}}", "$)(", "\n$\n"])
def test_lexer_equals_the_rules_at_the_edges(text: str) -> None:
    assert [tuple(t) for t in lex(text)] == spec_lex(text)
