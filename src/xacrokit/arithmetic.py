"""The quick compiler for plain arithmetic: names, numbers, `+ - * /`, signs and parentheses.

Most `${}` expressions are such arithmetic (`reflect*M_PI/2 + offset`). For them this gives the
code the general compiler (rewrite.py) gives, `+` and `*` guarded by the same rule, built from
Python source with `eval` of a lambda: no `_ast`, whose import and first `compile()` set up every
AST node type (about a millisecond of a command), and half the time per expression. Everything
else, every error included, is the general compiler's: this one answers None when unsure.
"""

from __future__ import annotations

from .compiled import HELPERS, KEYWORDS

TYPE_CHECKING = False
if TYPE_CHECKING:
    import types
    from collections.abc import Callable

# Longer texts go the general way, whose limits on size and nesting then apply unchanged.
MAX_LENGTH = 200
_OPERATORS = frozenset("+-*/()")
_SPACED = str.maketrans({op: f" {op} " for op in _OPERATORS})
# The guarded code takes the helpers as one tuple (`lambda *_xk_:`): the general compiler's eight
# named parameters cost more to compile than the expression; user code cannot name `_xk_`
# (no name in plain arithmetic starts with `_`).
_BINOP = f"_xk_[{HELPERS.index('_xk_binop')}]"
# what a token or a parsed operand is: a number the guard rule looks at, a name, anything else
_OTHER, _INT, _FLOAT, _NAME, _OPERATOR = range(5)


class _NotArithmetic(Exception):
    """The text is not plain arithmetic (or not valid): the general compiler decides."""


def compile_arithmetic(text: str) -> tuple[types.CodeType, bool] | None:
    """The code of `text` (already stripped) and whether it is guarded (then it takes the
    helpers), or None when `text` is not plain arithmetic."""
    found = arithmetic_source(text)
    if found is None:
        return None
    body, guarded = found
    try:
        # only names, numbers and operators checked above: making the function runs nothing
        function = eval(("lambda *_xk_: " if guarded else "lambda: ") + body,  # noqa: S307
                        {"__builtins__": {}})
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        return None   # not expected; the general compiler then reports or compiles it
    return function.__code__.replace(co_filename="<expression>"), guarded


def arithmetic_source(text: str) -> tuple[str, bool] | None:
    """Python source of what the general compiler makes of `text` (fully parenthesized, `+` and
    `*` routed through the binop helper where it would route them) and whether any is; None
    when `text` is not plain arithmetic."""
    if len(text) > MAX_LENGTH or not text.isascii() or not text.replace("\t", " ").isprintable():
        return None   # control characters and newlines: Python's own rules, the general way
    try:
        parser = _Parser(_tokens(text))
        source, _ = parser.sum()
        if parser.at != len(parser.tokens):
            return None
    except _NotArithmetic:
        return None
    return source, parser.guarded


def _tokens(text: str) -> list[tuple[str, int]]:
    """The tokens of `text` with their kinds; _NotArithmetic at anything else."""
    words = text.translate(_SPACED).split()
    tokens = []
    at = 0
    while at < len(words):
        word = words[at]
        first = word[0]
        if word in _OPERATORS:
            tokens.append((word, _OPERATOR))
        elif first.isalpha():
            if not word.isidentifier() or word in KEYWORDS:
                raise _NotArithmetic
            tokens.append((word, _NAME))
        else:
            if (first.isdigit() or first == ".") and word[-1] in "eE" and at + 2 < len(words) \
                    and words[at + 1] in ("+", "-") and words[at + 2].isdigit():
                # `1e-3` was split at its sign
                word += words[at + 1] + words[at + 2]
                at += 2
            tokens.append((word, _number_kind(word)))
        at += 1
    return tokens


def _number_kind(word: str) -> int:
    """_INT or _FLOAT for a decimal literal Python reads as one; _NotArithmetic otherwise
    (hex, underscores, `1j`, `007`: rare enough to leave to the general compiler)."""
    mantissa, exp_mark, exponent = word.replace("E", "e").partition("e")
    if exp_mark:
        if exponent[:1] in ("+", "-"):
            exponent = exponent[1:]
        if not exponent.isdigit():
            raise _NotArithmetic
    whole, dot, fraction = mantissa.partition(".")
    if not (whole or fraction) or (whole and not whole.isdigit()) \
            or (fraction and not fraction.isdigit()):
        raise _NotArithmetic
    if dot or exp_mark:
        return _FLOAT
    if whole[0] == "0" and whole.strip("0"):
        raise _NotArithmetic   # `007`: Python refuses leading zeros in an integer
    return _INT


class _Parser:
    """Recursive descent over the tokens, with Python's precedence: sums of products of signed
    factors. Each rule gives (source, kind); a parenthesized number is still a number, as in
    Python's tree."""

    def __init__(self, tokens: list[tuple[str, int]]) -> None:
        self.tokens = tokens
        self.at = 0
        self.guarded = False

    def _peek(self) -> str | None:
        return self.tokens[self.at][0] if self.at < len(self.tokens) else None

    def sum(self) -> tuple[str, int]:
        return self._chain(("+", "-"), self.product)

    def product(self) -> tuple[str, int]:
        return self._chain(("*", "/"), self.factor)

    def _chain(self, ops: tuple[str, str], operand: Callable[[], tuple[str, int]]) -> tuple[str, int]:
        """Operands joined by `ops`, left to right (`a - b - c` is `(a - b) - c`)."""
        left, kind = operand()
        while self._peek() in ops:
            op = self.tokens[self.at][0]
            self.at += 1
            right, right_kind = operand()
            left, kind = self._binop(op, left, kind, right, right_kind), _OTHER
        return left, kind

    def factor(self) -> tuple[str, int]:
        if self.at >= len(self.tokens):
            raise _NotArithmetic
        token, kind = self.tokens[self.at]
        self.at += 1
        if token in ("+", "-"):
            operand, _ = self.factor()
            return f"({token}{operand})", _OTHER   # `-1` is an operation on a number, not one
        if token == "(":
            inner, inner_kind = self.sum()
            if self._peek() != ")":
                raise _NotArithmetic
            self.at += 1
            return inner, inner_kind
        if kind == _OPERATOR:
            raise _NotArithmetic
        return token, kind

    def _binop(self, op: str, left: str, left_kind: int, right: str, right_kind: int) -> str:
        # rewrite._Rewriter.visit_BinOp's rule: `+` is safe with a number on either side, `*`
        # with a float on either side; `-` and `/` always are
        if (op == "+" and left_kind not in (_INT, _FLOAT) and right_kind not in (_INT, _FLOAT)) \
                or (op == "*" and left_kind != _FLOAT and right_kind != _FLOAT):
            self.guarded = True
            return f"{_BINOP}('{op}', {left}, {right})"
        return f"({left} {op} {right})"
