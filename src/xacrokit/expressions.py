"""The expression compiler: every `${}`, `$(eval)` and YAML unit expression goes through here.

Expressions are parsed with `ast`; every node at every depth is checked against an explicit list
of allowed node types; names starting with `__` and attributes starting with `_` are refused.
Attribute loads, calls, the operators that can allocate without bound, f-string formatting and
every comprehension step are rewritten into calls of the sandbox's choke-point functions
(sandbox.Policy), passed in as the parameters of a lambda so user code can neither name nor
shadow them.
"""

from __future__ import annotations

import ast
import types
from functools import lru_cache

ALLOWED_NODES: frozenset[type] = frozenset({
    ast.Expression, ast.BoolOp, ast.BinOp, ast.UnaryOp, ast.Lambda, ast.IfExp, ast.Dict, ast.Set,
    ast.ListComp, ast.SetComp, ast.DictComp, ast.GeneratorExp, ast.Compare, ast.Call,
    ast.FormattedValue, ast.JoinedStr, ast.Constant, ast.Attribute, ast.Subscript, ast.Starred,
    ast.Name, ast.List, ast.Tuple, ast.Slice, ast.Load, ast.Store, ast.And, ast.Or, ast.Add,
    ast.Sub, ast.Mult, ast.Div, ast.Mod, ast.Pow, ast.LShift, ast.RShift, ast.BitOr, ast.BitXor,
    ast.BitAnd, ast.FloorDiv, ast.Invert, ast.Not, ast.UAdd, ast.USub, ast.Eq, ast.NotEq, ast.Lt,
    ast.LtE, ast.Gt, ast.GtE, ast.Is, ast.IsNot, ast.In, ast.NotIn, ast.comprehension,
    ast.arguments, ast.arg, ast.keyword, ast.NamedExpr,
})

# The names the rewritten code calls: the parameters of the lambda every guarded expression is
# compiled into, in this order (sandbox.Policy passes its functions in the same order).
HELPERS = ("_xk_attr", "_xk_call", "_xk_binop", "_xk_store", "_xk_tick", "_xk_format")
_ATTR, _CALL, _BINOP, _STORE, _TICK, _FORMAT = HELPERS
_GUARDED_OPS = {ast.Pow: "**", ast.Mult: "*", ast.LShift: "<<", ast.Add: "+", ast.Mod: "%"}


class ExpressionError(Exception):
    """An expression that cannot be compiled: bad syntax or a construct the sandbox refuses."""

    def __init__(self, message: str, offset: int | None = None, length: int | None = None,
                 hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset      # 0-based offset inside the expression text as written
        self.length = length
        self.hint = hint


class Compiled:
    """A checked, compiled expression: plain code, or a lambda taking the choke-point functions."""

    __slots__ = ("source", "code", "guarded", "stores")

    def __init__(self, source: str, code: types.CodeType, guarded: bool, stores: bool = False) -> None:
        self.source = source
        self.code = code
        self.guarded = guarded
        self.stores = stores   # uses `name := value`, which defines a property (as in xacro)


@lru_cache(maxsize=65536)
def compile_expression(source: str) -> Compiled:
    """Parse, check and compile one expression (pure, hence memoised)."""
    text = source.strip()
    lead = len(source) - len(source.lstrip())
    try:
        tree = ast.parse(text, "<expression>", mode="eval")
    except SyntaxError as exc:
        offset = None
        if exc.offset and (exc.lineno or 1) == 1:
            offset = lead + min(exc.offset - 1, len(text))
        raise ExpressionError(f"invalid syntax: {exc.msg}", offset, 1, _syntax_hint(text)) from None
    except (ValueError, MemoryError, RecursionError) as exc:
        raise ExpressionError(f"invalid expression: {exc}") from None
    try:
        _check(tree)
    except ExpressionError as exc:
        if exc.offset is not None:
            exc.offset += lead
        raise
    rewriter = _Rewriter()
    body = rewriter.visit(tree.body)
    if not rewriter.guarded:
        return Compiled(text, compile(ast.fix_missing_locations(ast.Expression(body)),
                                      "<expression>", "eval"), False)
    params = [ast.arg(arg=name) for name in HELPERS]
    wrapper = ast.Expression(ast.Lambda(
        args=ast.arguments(posonlyargs=[], args=params, kwonlyargs=[], kw_defaults=[], defaults=[]),
        body=body))
    module = compile(ast.fix_missing_locations(wrapper), "<expression>", "eval")
    lambda_code = next(c for c in module.co_consts if isinstance(c, types.CodeType))
    return Compiled(text, lambda_code, True, rewriter.stores)


def _syntax_hint(text: str) -> str | None:
    """A hint for the usual slips: unbalanced brackets and unclosed quotes."""
    for opening, closing, what in (("(", ")", "parentheses"), ("[", "]", "brackets")):
        opened, closed = text.count(opening), text.count(closing)
        if opened != closed:
            return f"the {what} do not balance: {opened} '{opening}' but {closed} '{closing}'"
    if text.count("'") % 2 or text.count('"') % 2:
        return "a string is not closed: check the quotes"
    return None


def _check(tree: ast.AST) -> None:
    for node in ast.walk(tree):
        if type(node) not in ALLOWED_NODES:
            raise ExpressionError(f"{_describe(node)} is not allowed in expressions",
                                  getattr(node, "col_offset", None))
        if isinstance(node, ast.Name) and node.id.startswith("__"):
            raise ExpressionError(f"Use of invalid name(s): {node.id}", node.col_offset, len(node.id))
        if isinstance(node, ast.Name) and node.id.startswith("_xk_"):
            raise ExpressionError(f"the name '{node.id}' is reserved", node.col_offset, len(node.id))
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise ExpressionError(f"access to attribute '{node.attr}' is not allowed",
                                  getattr(node, "end_col_offset", node.col_offset))
        if isinstance(node, ast.arg) and node.arg.startswith("_xk_"):
            raise ExpressionError(f"the name '{node.arg}' is reserved", node.col_offset)


def _describe(node: ast.AST) -> str:
    names = {ast.NamedExpr: "assignment (:=)", ast.Await: "await", ast.Yield: "yield",
             ast.YieldFrom: "yield from"}
    return names.get(type(node), f"the construct {type(node).__name__}")


class _Rewriter(ast.NodeTransformer):
    """Route attribute loads, calls and unbounded operators through the choke-point functions."""

    def __init__(self) -> None:
        self.guarded = False
        self.stores = False

    def visit_NamedExpr(self, node: ast.NamedExpr) -> ast.AST:
        self.stores = True
        value = self.visit(node.value)
        return ast.copy_location(
            ast.Call(func=self._helper(_STORE), args=[ast.Constant(node.target.id), value],
                     keywords=[]), node)

    def _helper(self, name: str) -> ast.Name:
        self.guarded = True
        return ast.Name(id=name, ctx=ast.Load())

    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:
        value = self.visit(node.value)
        return ast.copy_location(
            ast.Call(func=self._helper(_ATTR), args=[value, ast.Constant(node.attr)], keywords=[]),
            node)

    def visit_Call(self, node: ast.Call) -> ast.AST:
        func = self.visit(node.func)
        args = [self.visit(a) for a in node.args]
        keywords = [self.visit(k) for k in node.keywords]
        return ast.copy_location(
            ast.Call(func=self._helper(_CALL), args=[func, *args], keywords=keywords), node)

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        left, right = self.visit(node.left), self.visit(node.right)
        symbol = _GUARDED_OPS.get(type(node.op))
        if symbol is None:
            node.left, node.right = left, right
            return node
        return ast.copy_location(
            ast.Call(func=self._helper(_BINOP), args=[ast.Constant(symbol), left, right],
                     keywords=[]), node)

    def visit_comprehension(self, node: ast.comprehension) -> ast.AST:
        # Every step of every comprehension is counted, so nested loops cannot run unbounded.
        self.generic_visit(node)
        node.ifs.insert(0, ast.Call(func=self._helper(_TICK), args=[], keywords=[]))
        return node

    def visit_FormattedValue(self, node: ast.FormattedValue) -> ast.AST:
        # f"{x:{width}}": the width is checked before anything is allocated.
        self.generic_visit(node)
        spec = node.format_spec if node.format_spec is not None else ast.Constant("")
        call = ast.Call(func=self._helper(_FORMAT),
                        args=[node.value, ast.Constant(node.conversion), spec], keywords=[])
        return ast.copy_location(ast.FormattedValue(value=call, conversion=-1, format_spec=None), node)
