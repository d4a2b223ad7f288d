"""The quick compiler for the usual expressions: arithmetic, comparisons, `and`/`or`/`not`,
`x if c else y`, strings, calls (positional and keyword arguments), items and attributes.

For these it gives the code the general compiler (rewrite.py) gives: the same tree, the same
operations routed through the sandbox's helpers by the same rules, built from Python source with
`eval` of a lambda. It needs no `_ast`, whose import and first `compile()` set up every AST node
type: about a millisecond, paid by every command that reaches it. Everything else, every error
included, is the general compiler's: this one answers None whenever it is not sure.
"""

from __future__ import annotations

from .compiled import HELPERS, KEYWORDS

TYPE_CHECKING = False
if TYPE_CHECKING:
    import types
    from collections.abc import Callable

# Longer texts go the general way, whose limits on size and nesting then apply unchanged.
MAX_LENGTH = 200
# The guarded code takes the helpers as one tuple (`lambda *_xk_:`): the general compiler's eight
# named parameters cost more to compile than most expressions; user code cannot name `_xk_`
# (no name here starts with `_`).
_ATTR, _CALL, _BINOP, _COMPARE = (f"_xk_[{HELPERS.index(name)}]" for name in
                                  ("_xk_attr", "_xk_call", "_xk_binop", "_xk_compare"))
# what a token or a parsed operand is: the constants the guard rules look at, or anything else
_OTHER, _INT, _FLOAT, _STR, _NAME, _OPERATOR, _END = range(7)
_NUMBERS = (_INT, _FLOAT)
_WORD_OPERATORS = frozenset(("and", "or", "not", "if", "else", "in"))
# `=` only names a call's keyword argument; the control characters stand for the two-character
# operators while the code is split (a quick text has no control characters)
_OPERATORS = frozenset(("+", "-", "*", "/", "(", ")", "[", "]", ",", "<", ">", "=", ".",
                        "==", "!=", "<=", ">="))
_SPACED = str.maketrans({**{op: f" {op} " for op in "+-*/()[],<>="},
                         "\x01": " == ", "\x02": " != ", "\x03": " <= ", "\x04": " >= "})
# comparison operators and the names of their AST nodes (what the compare helper receives)
_COMPARISONS = {"==": "Eq", "!=": "NotEq", "<": "Lt", "<=": "LtE", ">": "Gt", ">=": "GtE",
                "in": "In", "not in": "NotIn"}
_DIGITS = frozenset("0123456789")
_NAME_START = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ")
# the operators of the levels above arithmetic: a text without them is parsed from its sums
_LOGIC = frozenset(("and", "or", "not", "if", "else", "in", "==", "!=", "<", "<=", ">", ">="))


class _NotQuick(Exception):
    """The text is not one of the usual expressions (or not valid): the general compiler decides."""


def compile_quick(text: str) -> tuple[types.CodeType, bool] | None:
    """The code of `text` (already stripped) and whether it is guarded (then it takes the
    helpers), or None when `text` is not one of the usual expressions."""
    found = quick_source(text)
    if found is None:
        return None
    body, guarded = found
    try:
        # only names, literals and operators checked above: making the function runs nothing
        function = eval(("lambda *_xk_: " if guarded else "lambda: ") + body,  # noqa: S307
                        {"__builtins__": {}})
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        return None   # not expected; the general compiler then reports or compiles it
    return function.__code__.replace(co_filename="<expression>"), guarded


def quick_source(text: str) -> tuple[str, bool] | None:
    """Python source of what the general compiler makes of `text` (fully parenthesized, with
    the helpers' calls where it would make them) and whether it calls any; None when `text` is
    not one of the usual expressions."""
    if len(text) > MAX_LENGTH or not text.isascii() or not text.replace("\t", " ").isprintable():
        return None   # control characters and newlines: Python's own rules, the general way
    try:
        tokens = _tokens(text)
        tokens.append(("", _END))   # so the parser can always look at the next token
        parser = _Parser(tokens)
        source, _ = parser.test()
        if parser.at != len(tokens) - 1:
            return None
    except (_NotQuick, RecursionError):   # deep nesting: the general compiler's limits decide
        return None
    return source, parser.guarded


def _tokens(text: str) -> list[tuple[str, int]]:
    """The tokens of `text` with their kinds; _NotQuick at anything else. Strings are cut out
    first (they may hold anything); the code between them is split with str methods, in C."""
    tokens: list[tuple[str, int]] = []
    start = 0
    while True:
        single, double = text.find("'", start), text.find('"', start)
        quote = double if single < 0 or 0 <= double < single else single
        if quote < 0:
            _code_tokens(text[start:], tokens)
            return tokens
        _code_tokens(text[start:quote], tokens)
        close = text.find(text[quote], quote + 1)
        if close < 0 or "\\" in text[quote:close]:
            raise _NotQuick   # unclosed, or escapes: Python's rules, the general way
        tokens.append((text[quote:close + 1], _STR))
        start = close + 1


def _code_tokens(code: str, tokens: list[tuple[str, int]]) -> None:
    """The tokens of a stretch of code without strings."""
    if "=" in code:   # the two-character operators, kept whole through the split below
        code = code.replace("==", "\x01").replace("!=", "\x02").replace("<=", "\x03") \
                   .replace(">=", "\x04")
    words = code.translate(_SPACED).split()
    at = 0
    while at < len(words):
        word = words[at]
        first = word[0]
        if word in _OPERATORS:
            tokens.append((word, _OPERATOR))
        elif first in _DIGITS or (first == "." and word[1:2] in _DIGITS):
            if word[-1] in "eE" and at + 2 < len(words) and words[at + 1] in ("+", "-") \
                    and words[at + 2].isdigit():
                word += words[at + 1] + words[at + 2]   # `1e-3` was split at its sign
                at += 2
            tokens.append((word, _number_kind(word)))
        elif first in _NAME_START and "." not in word and word.isidentifier() \
                and word not in KEYWORDS:
            tokens.append((word, _NAME))   # the usual word: a name (what _word checks, inlined)
        else:
            # attributes (`a.b.c`: the parser checks that a name follows each dot), keywords
            for index, part in enumerate(word.split(".")):
                if index:
                    tokens.append((".", _OPERATOR))
                if part:
                    tokens.append(_word(part))
        at += 1


def _word(part: str) -> tuple[str, int]:
    if part[0] not in _NAME_START or not part.isidentifier():
        raise _NotQuick   # `_x`, `é`, `!`, `$`, `1.5` after a dot
    if part in _WORD_OPERATORS:
        return part, _OPERATOR
    if part in KEYWORDS:
        raise _NotQuick   # True, None, lambda, is (warns on literals), ...
    return part, _NAME


def _number_kind(word: str) -> int:
    """_INT or _FLOAT for a decimal literal Python reads as one; _NotQuick otherwise (hex,
    underscores, `1j`, `007`, `2x`, `1.5.2`: left to the general compiler)."""
    mantissa, exp_mark, exponent = word.replace("E", "e").partition("e")
    if exp_mark:
        if exponent[:1] in ("+", "-"):
            exponent = exponent[1:]
        if not exponent.isdigit():
            raise _NotQuick
    whole, dot, fraction = mantissa.partition(".")
    if not (whole or fraction) or (whole and not whole.isdigit()) \
            or (fraction and not fraction.isdigit()):
        raise _NotQuick
    if dot or exp_mark:
        return _FLOAT
    if whole[0] == "0" and whole.strip("0"):
        raise _NotQuick   # `007`: Python refuses leading zeros in an integer
    return _INT


class _Parser:
    """Recursive descent over the tokens with Python's grammar and precedence, for the subset
    above. Each rule gives (source, kind); a parenthesized constant is still a constant, as in
    Python's tree. The guard rules are rewrite._Rewriter's."""

    def __init__(self, tokens: list[tuple[str, int]]) -> None:
        self.tokens = tokens
        self.at = 0
        self.guarded = False
        # most texts are arithmetic: their every operand skips the five levels above sums
        self.logic = any(token in _LOGIC for token, _ in tokens)

    def _take(self, expected: str) -> None:
        if self.tokens[self.at][0] != expected:
            raise _NotQuick
        self.at += 1

    def _guard(self, helper: str, *args: str) -> str:
        self.guarded = True
        return f"{helper}({', '.join(args)})"

    def test(self) -> tuple[str, int]:
        """`a if c else b` (right to left: `a if c else b if d else e`), or an or_test."""
        if not self.logic:
            return self._sum()
        body, kind = self._bool_chain("or", self._and_test)
        if self.tokens[self.at][0] != "if":
            return body, kind
        self.at += 1
        condition, _ = self._bool_chain("or", self._and_test)
        self._take("else")
        orelse, _ = self.test()
        return f"({body} if {condition} else {orelse})", _OTHER

    def _and_test(self) -> tuple[str, int]:
        return self._bool_chain("and", self._not_test)

    def _bool_chain(self, op: str, operand: Callable[[], tuple[str, int]]) -> tuple[str, int]:
        # `a and b and c` is one node with three values, as in Python's tree
        first, kind = operand()
        values = [first]
        while self.tokens[self.at][0] == op:
            self.at += 1
            values.append(operand()[0])
        if len(values) == 1:
            return first, kind
        return "(" + f" {op} ".join(values) + ")", _OTHER

    def _not_test(self) -> tuple[str, int]:
        if self.tokens[self.at][0] == "not":
            self.at += 1
            operand, _ = self._not_test()
            return f"(not {operand})", _OTHER
        return self._comparison()

    def _comparison(self) -> tuple[str, int]:
        left, kind = self._sum()
        ops: list[str] = []
        comparators: list[tuple[str, int]] = []
        while True:
            op = self.tokens[self.at][0]
            if op == "not" and self.tokens[self.at + 1][0] == "in":
                op = "not in"
                self.at += 1
            elif op not in _COMPARISONS:
                break
            self.at += 1
            ops.append(op)
            comparators.append(self._sum())
        if not ops:
            return left, kind
        # rewrite's visit_Compare: against constants (not `in`) nothing is walked
        if all(k in (_INT, _FLOAT, _STR) for _, k in comparators) and "in" not in ops \
                and "not in" not in ops:
            chain = "".join(f" {op} {source}" for op, (source, _) in zip(ops, comparators))
            return f"({left}{chain})", _OTHER
        names = "(" + "".join(f"'{_COMPARISONS[op]}', " for op in ops) + ")"
        return self._guard(_COMPARE, names, left, *(source for source, _ in comparators)), _OTHER

    def _sum(self) -> tuple[str, int]:
        return self._arithmetic(("+", "-"), self._product)

    def _product(self) -> tuple[str, int]:
        return self._arithmetic(("*", "/"), self._factor)

    def _arithmetic(self, ops: tuple[str, str], operand: Callable[[], tuple[str, int]]) -> tuple[str, int]:
        """Operands joined by `ops`, left to right (`a - b - c` is `(a - b) - c`)."""
        left, kind = operand()
        tokens = self.tokens
        while tokens[self.at][0] in ops:
            op = tokens[self.at][0]
            self.at += 1
            right, right_kind = operand()
            left, kind = self._binop(op, left, kind, right, right_kind), _OTHER
        return left, kind

    def _binop(self, op: str, left: str, left_kind: int, right: str, right_kind: int) -> str:
        # rewrite's visit_BinOp: `+` is safe with a number on either side, `*` with a float on
        # either side; `-` and `/` always are
        if (op == "+" and left_kind not in _NUMBERS and right_kind not in _NUMBERS) \
                or (op == "*" and left_kind != _FLOAT and right_kind != _FLOAT):
            return self._guard(_BINOP, f"'{op}'", left, right)
        return f"({left} {op} {right})"

    def _factor(self) -> tuple[str, int]:
        token = self.tokens[self.at][0]
        if token == "+" or token == "-":
            self.at += 1
            operand, _ = self._factor()
            return f"({token}{operand})", _OTHER   # `-1` is an operation on a number, not one
        return self._postfix()

    def _postfix(self) -> tuple[str, int]:
        """An atom, then its calls, items and attributes, left to right."""
        value, kind = self._atom()
        while True:
            token = self.tokens[self.at][0]
            if token == "(":
                self.at += 1
                args: list[str] = []
                keywords = False   # no positional argument after a keyword one, as in Python
                while self.tokens[self.at][0] != ")":
                    if self.tokens[self.at][1] == _NAME and self.tokens[self.at + 1][0] == "=":
                        name = self.tokens[self.at][0]
                        self.at += 2
                        args.append(f"{name}={self.test()[0]}")
                        keywords = True
                    elif keywords:
                        raise _NotQuick
                    else:
                        args.append(self.test()[0])
                    if self.tokens[self.at][0] != ",":
                        break
                    self.at += 1
                self._take(")")
                value = self._guard(_CALL, value, *args)
            elif token == "[":
                if kind != _NAME and kind != _OTHER:
                    raise _NotQuick   # `1[0]`: Python warns when it compiles it
                self.at += 1
                index, _ = self.test()
                self._take("]")
                value = f"{value}[{index}]"
            elif token == ".":
                self.at += 1
                if self.tokens[self.at][1] != _NAME:
                    raise _NotQuick
                value = self._guard(_ATTR, value, f"'{self.tokens[self.at][0]}'")
                self.at += 1
            else:
                return value, kind
            kind = _OTHER

    def _atom(self) -> tuple[str, int]:
        token, kind = self.tokens[self.at]
        if kind == _END:
            raise _NotQuick
        self.at += 1
        if token == "(" and kind == _OPERATOR:
            inner, inner_kind = self.test()
            self._take(")")
            return f"({inner})", inner_kind
        if kind == _OPERATOR:
            raise _NotQuick
        return token, kind
