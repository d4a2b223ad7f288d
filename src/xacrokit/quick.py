"""The quick compiler for the usual expressions: arithmetic, comparisons, `and`/`or`/`not`,
`x if c else y`, strings, calls (positional and keyword arguments), items and attributes.

Such a text is parsed into a small tree with two uses. Run directly (`runner`: one closure per
node, about as fast as Python's code for these short expressions), it spares the compiling of
expressions evaluated only a few times, which is most of them in a command's single run:
Python's compiler costs 30-50 times one evaluation. The sandbox compiles an expression once it
is used more often (compiled.INTERPRETED_USES): the code is built from the tree's Python source
with `eval` of a lambda (`code_of`) and is the general compiler's (rewrite.py): the same tree,
the same operations routed through the sandbox's helpers by the same rules. Neither needs
`_ast`, whose import and first `compile()` set up every AST node type (about a millisecond).
Everything else, every error included, is the general compiler's: this one answers None
whenever it is not sure.
"""

from __future__ import annotations

import _operator as operator   # the C module: operator.py costs start-up to define what it replaces

from .compiled import HELPERS, KEYWORDS

TYPE_CHECKING = False
if TYPE_CHECKING:
    import types
    from collections.abc import Callable
    from typing import Any

    Node = tuple[Any, ...]
    Runner = Callable[[Any, tuple], Any]

# Longer texts go the general way, whose limits on size and nesting then apply unchanged.
MAX_LENGTH = 200
# The guarded code takes the helpers as one tuple (`lambda *_xk_:`): the general compiler's nine
# named parameters cost more to compile than most expressions; user code cannot name `_xk_`
# (no name here starts with `_`). The runners get the same tuple.
_ATTR_AT, _CALL_AT, _BINOP_AT, _COMPARE_AT = (HELPERS.index(name) for name in
                                              ("_xk_attr", "_xk_call", "_xk_binop", "_xk_compare"))
# what a token is; a constant token's kind is also its node's (the guard rules look at them)
_INT, _FLOAT, _STR, _NAME, _OPERATOR, _END = range(6)
_NUMBERS = (_INT, _FLOAT)
# the tree's nodes: (tag, ...) tuples, see _Parser
(_N_NAME, _N_CONST, _N_UNARY, _N_NOT, _N_BINOP, _N_BOOL, _N_COMPARE, _N_IF, _N_CALL, _N_ATTR,
 _N_ITEM) = range(11)
_WORD_OPERATORS = frozenset(("and", "or", "not", "if", "else", "in"))
# `=` only names a call's keyword argument; the control characters stand for the two-character
# operators (and \x05, \x06 for an exponent's sign) while the code is split (a quick text has
# no control characters of its own)
_OPERATORS = frozenset(("+", "-", "*", "/", "(", ")", "[", "]", ",", "<", ">", "=", ".",
                        "==", "!=", "<=", ">="))
# (what, spaced): str.replace of each present one is ~3x quicker than str.translate, whose
# table maps to longer strings and so takes its slow path
_SPACING = (*((op, f" {op} ") for op in "+-*/()[],<>="),
            ("\x01", " == "), ("\x02", " != "), ("\x03", " <= "), ("\x04", " >= "))
# comparison operators and the names of their AST nodes (what the compare helper receives)
_COMPARISONS = {"==": "Eq", "!=": "NotEq", "<": "Lt", "<=": "LtE", ">": "Gt", ">=": "GtE",
                "in": "In", "not in": "NotIn"}
_DIGITS = frozenset("0123456789")
_NAME_START = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ")
_NAME_CHARS = _NAME_START | _DIGITS | {"_"}
# the operators of the levels above arithmetic: a text without them is parsed from its sums
_LOGIC = frozenset(("and", "or", "not", "if", "else", "in", "==", "!=", "<", "<=", ">", ">="))
# what Python's code does for each operator the runners apply themselves
_BINARY = {"+": operator.add, "-": operator.sub, "*": operator.mul, "/": operator.truediv}
_UNARY = {"+": operator.pos, "-": operator.neg}
_COMPARE = {"==": operator.eq, "!=": operator.ne, "<": operator.lt, "<=": operator.le,
            ">": operator.gt, ">=": operator.ge}


class _NotQuick(Exception):
    """The text is not one of the usual expressions (or not valid): the general compiler decides."""


def parse_quick(text: str) -> tuple[Node, bool] | None:
    """The tree of `text` (already stripped) and whether it calls a helper (is guarded), or None
    when `text` is not one of the usual expressions."""
    if len(text) > MAX_LENGTH or not text.isascii() or not text.replace("\t", " ").isprintable():
        return None   # control characters and newlines: Python's own rules, the general way
    try:
        tokens = _tokens(text)
        tokens.append(("", _END))   # so the parser can always look at the next token
        parser = _Parser(tokens)
        tree = parser.test()
        if parser.at != len(tokens) - 1:
            return None
    except (_NotQuick, RecursionError):   # deep nesting: the general compiler's limits decide
        return None
    return tree, parser.guarded


def quick_source(text: str) -> tuple[str, bool] | None:
    """Python source of what the general compiler makes of `text` (fully parenthesized, with
    the helpers' calls where it would make them) and whether it calls any; None when `text` is
    not one of the usual expressions."""
    parsed = parse_quick(text)
    return None if parsed is None else (source_of(parsed[0]), parsed[1])


def code_of(tree: Node, guarded: bool) -> types.CodeType | None:
    """The code of a parsed tree: a lambda of nothing, or of the helpers when `guarded`; None
    should Python refuse it (not expected: then it is run, never compiled)."""
    try:
        # only names, literals and operators read by the parser: making the function runs nothing
        function = eval(("lambda *_xk_: " if guarded else "lambda: ") + source_of(tree),  # noqa: S307
                        {"__builtins__": {}})
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        return None
    return function.__code__.replace(co_filename="<expression>")


def source_of(node: Node) -> str:
    """Python source for a node, every operation parenthesized, helpers as `_xk_[i]`."""
    tag = node[0]
    if tag == _N_NAME or tag == _N_CONST:
        return node[-1] if tag == _N_CONST else node[1]
    if tag == _N_UNARY:
        return f"({node[1]}{source_of(node[2])})"
    if tag == _N_NOT:
        return f"(not {source_of(node[1])})"
    if tag == _N_BINOP:
        _, op, left, right, guarded = node
        if guarded:
            return f"_xk_[{_BINOP_AT}]('{op}', {source_of(left)}, {source_of(right)})"
        return f"({source_of(left)} {op} {source_of(right)})"
    if tag == _N_BOOL:
        return "(" + f" {node[1]} ".join(map(source_of, node[2])) + ")"
    if tag == _N_COMPARE:
        _, ops, left, comparators, guarded = node
        if guarded:
            names = "(" + "".join(f"'{_COMPARISONS[op]}', " for op in ops) + ")"
            # rewrite's visit_Compare: the comparators after the first as lambdas
            values = ", ".join([source_of(comparators[0])]
                               + [f"lambda: {source_of(c)}" for c in comparators[1:]])
            return f"_xk_[{_COMPARE_AT}]({names}, {source_of(left)}, {values})"
        chain = "".join(f" {op} {source_of(c)}" for op, c in zip(ops, comparators))
        return f"({source_of(left)}{chain})"
    if tag == _N_IF:
        return f"({source_of(node[1])} if {source_of(node[2])} else {source_of(node[3])})"
    if tag == _N_CALL:
        _, func, args, keywords = node
        parts = [source_of(func), *map(source_of, args),
                 *(f"{name}={source_of(value)}" for name, value in keywords)]
        return f"_xk_[{_CALL_AT}]({', '.join(parts)})"
    if tag == _N_ATTR:
        return f"_xk_[{_ATTR_AT}]({source_of(node[1])}, '{node[2]}')"
    return f"{source_of(node[1])}[{source_of(node[2])}]"   # _N_ITEM


def _tokens(text: str) -> list[tuple[str, int]]:
    """The tokens of `text` with their kinds; _NotQuick at anything else. Strings are cut out
    first (they may hold anything); the code between them is spaced and split with str
    methods, in C."""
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
    if "e+" in code or "e-" in code or "E+" in code or "E-" in code:
        code = _protect_exponents(code)
    for op, spaced in _SPACING:
        if op in code:
            code = code.replace(op, spaced)
    for word in code.split():
        first = word[0]
        if word in _OPERATORS:
            tokens.append((word, _OPERATOR))
        elif first in _DIGITS or (first == "." and word[1:2] in _DIGITS):
            if "\x05" in word or "\x06" in word:
                word = word.replace("\x05", "+").replace("\x06", "-")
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


def _protect_exponents(code: str) -> str:
    """`code` with the sign of each exponent (`1e-3`, `2.5E+2`) replaced by a control character,
    so the split keeps the literal whole; a sign after a name (`x1e-3`, `size-1`) or apart from
    its `e` (`1e - 3`, which Python refuses) stays an operator."""
    for mark, keeper in (("e-", "\x06"), ("e+", "\x05"), ("E-", "\x06"), ("E+", "\x05")):
        at = code.find(mark)
        while at >= 0:
            start = at
            while start > 0 and (code[start - 1] in _DIGITS or code[start - 1] == "."):
                start -= 1
            if start < at and (start == 0 or code[start - 1] not in _NAME_CHARS):
                code = code[:at + 1] + keeper + code[at + 2:]
            at = code.find(mark, at + 1)
    return code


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
    above, into nodes. A parenthesized expression is its node (a parenthesized constant is still
    a constant, as in Python's tree). The guard rules are rewrite._Rewriter's."""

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

    def test(self) -> Node:
        """`a if c else b` (right to left: `a if c else b if d else e`), or an or_test."""
        if not self.logic:
            return self._sum()
        body = self._bool_chain("or", self._and_test)
        if self.tokens[self.at][0] != "if":
            return body
        self.at += 1
        condition = self._bool_chain("or", self._and_test)
        self._take("else")
        return (_N_IF, body, condition, self.test())

    def _and_test(self) -> Node:
        return self._bool_chain("and", self._not_test)

    def _bool_chain(self, op: str, operand: Callable[[], Node]) -> Node:
        # `a and b and c` is one node with three values, as in Python's tree
        first = operand()
        if self.tokens[self.at][0] != op:
            return first
        values = [first]
        while self.tokens[self.at][0] == op:
            self.at += 1
            values.append(operand())
        return (_N_BOOL, op, values)

    def _not_test(self) -> Node:
        if self.tokens[self.at][0] == "not":
            self.at += 1
            return (_N_NOT, self._not_test())
        return self._comparison()

    def _comparison(self) -> Node:
        left = self._sum()
        ops: list[str] = []
        comparators: list[Node] = []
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
            return left
        # rewrite's visit_Compare: against constants (not `in`) nothing is walked
        guarded = not all(c[0] == _N_CONST for c in comparators) or "in" in ops or "not in" in ops
        self.guarded = self.guarded or guarded
        return (_N_COMPARE, ops, left, comparators, guarded)

    def _sum(self) -> Node:
        return self._arithmetic(("+", "-"), self._product)

    def _product(self) -> Node:
        return self._arithmetic(("*", "/"), self._factor)

    def _arithmetic(self, ops: tuple[str, str], operand: Callable[[], Node]) -> Node:
        """Operands joined by `ops`, left to right (`a - b - c` is `(a - b) - c`)."""
        left = operand()
        tokens = self.tokens
        while tokens[self.at][0] in ops:
            op = tokens[self.at][0]
            self.at += 1
            right = operand()
            # rewrite's visit_BinOp: `+` is safe with a number on either side, `*` with a float
            # on either side; `-` and `/` always are
            if op == "+":
                guarded = _number_kind_of(left) is None and _number_kind_of(right) is None
            else:
                guarded = op == "*" and _number_kind_of(left) != _FLOAT \
                    and _number_kind_of(right) != _FLOAT
            self.guarded = self.guarded or guarded
            left = (_N_BINOP, op, left, right, guarded)
        return left

    def _factor(self) -> Node:
        token = self.tokens[self.at][0]
        if token == "+" or token == "-":
            self.at += 1
            return (_N_UNARY, token, self._factor())   # `-1` is an operation on a number, not one
        return self._postfix()

    def _postfix(self) -> Node:
        """An atom, then its calls, items and attributes, left to right."""
        value = self._atom()
        tokens = self.tokens
        while True:
            token = tokens[self.at][0]
            if token == "(" or token == "[":
                if value[0] == _N_CONST:
                    # `1(0)`, `1[0]`: Python warns when it compiles them; the general compiler
                    # keeps its warning for the run to report (compiled.Compiled.warnings)
                    raise _NotQuick
                self.at += 1
                if token == "(":
                    value = self._call(value)
                else:
                    index = self.test()
                    self._take("]")
                    value = (_N_ITEM, value, index)
            elif token == ".":
                self.at += 1
                name, kind = tokens[self.at]
                if kind != _NAME:
                    raise _NotQuick
                self.at += 1
                self.guarded = True
                value = (_N_ATTR, value, name)
            else:
                return value

    def _call(self, func: Node) -> Node:
        tokens = self.tokens
        args: list[Node] = []
        keywords: list[tuple[str, Node]] = []
        while tokens[self.at][0] != ")":
            if tokens[self.at][1] == _NAME and tokens[self.at + 1][0] == "=":
                name = tokens[self.at][0]
                if any(name == known for known, _ in keywords):
                    raise _NotQuick   # `f(a=1, a=2)`: Python's compiler refuses it
                self.at += 2
                keywords.append((name, self.test()))
            elif keywords:
                raise _NotQuick   # a positional argument after a keyword one
            else:
                args.append(self.test())
            if tokens[self.at][0] != ",":
                break
            self.at += 1
        self._take(")")
        self.guarded = True
        return (_N_CALL, func, args, keywords)

    def _atom(self) -> Node:
        token, kind = self.tokens[self.at]
        if kind == _END:
            raise _NotQuick
        self.at += 1
        if kind == _OPERATOR:
            if token != "(":
                raise _NotQuick
            inner = self.test()
            self._take(")")
            return inner
        if kind == _NAME:
            return (_N_NAME, token)
        value: Any = token[1:-1] if kind == _STR else float(token) if kind == _FLOAT else int(token)
        return (_N_CONST, value, kind, token)


# where each node's first evaluated operand is: a call's function, an item's or attribute's
# value, a comparison's or operation's left side, a condition before either branch
_FIRST_OPERAND = {_N_UNARY: 2, _N_NOT: 1, _N_BINOP: 2, _N_COMPARE: 2, _N_IF: 2, _N_CALL: 1,
                  _N_ATTR: 1, _N_ITEM: 1}


def leading_name(tree: Node) -> str | None:
    """The name the tree's code looks up first, before any other operation (which could fail,
    call a helper or be seen): the leftmost operand all the way down; None when the first
    operand is a constant."""
    while True:
        tag = tree[0]
        if tag == _N_NAME:
            return tree[1]
        if tag == _N_BOOL:
            tree = tree[2][0]
        elif tag in _FIRST_OPERAND:
            tree = tree[_FIRST_OPERAND[tag]]
        else:
            return None


def _number_kind_of(node: Node) -> int | None:
    """_INT or _FLOAT for a number constant's node, else None."""
    if node[0] == _N_CONST and node[2] in _NUMBERS:
        return node[2]
    return None


# -- running a tree without compiling it --------------------------------------------------------

def runner(tree: Node) -> Runner:
    """A function of (scope, helpers) doing what the tree's code does: the same lookups, the
    same operations in the same order, the same helpers called with the same arguments."""
    tag = tree[0]
    if tag == _N_NAME:
        return _name_runner(tree[1])
    if tag == _N_CONST:
        value = tree[1]
        return lambda scope, helpers: value
    if tag == _N_UNARY:
        unary, operand = _UNARY[tree[1]], runner(tree[2])
        return lambda scope, helpers: unary(operand(scope, helpers))
    if tag == _N_NOT:
        operand = runner(tree[1])
        return lambda scope, helpers: not operand(scope, helpers)
    if tag == _N_BINOP:
        return _binop_runner(tree)
    if tag == _N_BOOL:
        return _bool_runner(tree[1] == "and", [runner(value) for value in tree[2]])
    if tag == _N_COMPARE:
        return _compare_runner(tree)
    if tag == _N_IF:
        body, condition, orelse = runner(tree[1]), runner(tree[2]), runner(tree[3])
        return lambda scope, helpers: (body(scope, helpers) if condition(scope, helpers)
                                       else orelse(scope, helpers))
    if tag == _N_CALL:
        return _call_runner(tree)
    if tag == _N_ATTR:
        value, name = runner(tree[1]), tree[2]
        return lambda scope, helpers: helpers[_ATTR_AT](value(scope, helpers), name)
    value, index = runner(tree[1]), runner(tree[2])   # _N_ITEM
    return lambda scope, helpers: value(scope, helpers)[index(scope, helpers)]


def _name_runner(name: str) -> Runner:
    def run(scope: Any, helpers: tuple) -> Any:
        # what Python's code does with a scope as its globals: the scope's lookup (walking the
        # parents, lazy properties), then the scope's builtins (the empty dict of the run)
        try:
            return scope[name]
        except KeyError:
            pass
        builtins = dict.get(scope, "__builtins__")
        if type(builtins) is dict and name in builtins:
            return builtins[name]
        raise NameError(f"name '{name}' is not defined", name=name)
    return run


def _binop_runner(tree: Node) -> Runner:
    _, op, left_node, right_node, guarded = tree
    left, right = runner(left_node), runner(right_node)
    if guarded:
        at = _BINOP_AT
        return lambda scope, helpers: helpers[at](op, left(scope, helpers), right(scope, helpers))
    binary = _BINARY[op]
    if right_node[0] == _N_CONST:   # `x * 0.5`, `x + 1`: the usual shape, one call fewer
        constant = right_node[1]
        return lambda scope, helpers: binary(left(scope, helpers), constant)
    return lambda scope, helpers: binary(left(scope, helpers), right(scope, helpers))


def _bool_runner(is_and: bool, values: list[Runner]) -> Runner:
    def run(scope: Any, helpers: tuple) -> Any:
        # the value of the first operand that decides, else of the last (Python's and/or)
        for value in values[:-1]:
            result = value(scope, helpers)
            if (not result) if is_and else result:
                return result
        return values[-1](scope, helpers)
    return run


def _compare_runner(tree: Node) -> Runner:
    _, ops, left_node, comparator_nodes, guarded = tree
    left = runner(left_node)
    comparators = [runner(node) for node in comparator_nodes]
    if guarded:
        names, at = tuple(_COMPARISONS[op] for op in ops), _COMPARE_AT
        first, later = comparators[0], comparators[1:]
        if not later:
            return lambda scope, helpers: helpers[at](names, left(scope, helpers), first(scope, helpers))

        def run_chain(scope: Any, helpers: tuple) -> Any:
            # the comparators after the first are evaluated only if the chain gets that far
            return helpers[at](names, left(scope, helpers), first(scope, helpers),
                               *[_deferred(c, scope, helpers) for c in later])
        return run_chain
    pairs = list(zip([_COMPARE[op] for op in ops], comparators))

    def run(scope: Any, helpers: tuple) -> Any:
        # `a < b < c`: each operand evaluated once, stopping at the first false comparison
        value = left(scope, helpers)
        for compare, comparator in pairs:
            right = comparator(scope, helpers)
            result = compare(value, right)
            if not result:
                return result
            value = right
        return result
    return run


def _deferred(run: Runner, scope: Any, helpers: tuple) -> Callable[[], Any]:
    """`run` on `scope`, when called (a later comparator of a guarded chain)."""
    return lambda: run(scope, helpers)


def _call_runner(tree: Node) -> Runner:
    _, func_node, arg_nodes, keyword_nodes = tree
    func, at = runner(func_node), _CALL_AT
    args = [runner(node) for node in arg_nodes]
    keywords = [(name, runner(node)) for name, node in keyword_nodes]
    if keywords:
        return lambda scope, helpers: helpers[at](
            func(scope, helpers), *[arg(scope, helpers) for arg in args],
            **{name: value(scope, helpers) for name, value in keywords})
    if len(args) == 1:   # `radians(90)`, `s.upper(x)`: the usual call
        arg = args[0]
        return lambda scope, helpers: helpers[at](func(scope, helpers), arg(scope, helpers))
    return lambda scope, helpers: helpers[at](func(scope, helpers),
                                              *[arg(scope, helpers) for arg in args])
