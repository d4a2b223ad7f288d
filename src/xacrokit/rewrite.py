"""The general expression compiler: `ast` parsing, the node whitelist and the sandbox rewrite.

Every node at every depth is checked against an explicit list of allowed node types; names
starting with `__` and attributes starting with `_` are refused. Attribute loads, calls, the
operators that can allocate without bound, f-string formatting and every comprehension step are
rewritten into calls of the sandbox's choke-point functions (sandbox.Policy), passed in as the
parameters of a lambda so user code can neither name nor shadow them. Imported only when an
expression needs it (expressions.compile_expression): importing `_ast` and the first `compile()`
set up every AST node type, a noticeable part of a command's run.
"""

from __future__ import annotations

# The C module behind `ast`: the same node classes, without ast.py's start-up cost
import _ast as ast
import _thread
import types
import warnings

from .compiled import HELPERS, Compiled, ExpressionError

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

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

_ATTR, _CALL, _BINOP, _STORE, _TICK, _FORMAT, _COMPARE, _JOIN, _UNPACKED = HELPERS
# every generator expression costs this much work when it is made (a chain of them is memory)
GENERATOR_COST = 100
_GUARDED_OPS = {ast.Pow: "**", ast.Mult: "*", ast.LShift: "<<", ast.Add: "+", ast.Mod: "%"}


def _helper_arguments() -> ast.arguments:
    """The guarded lambda's parameters, the helpers' names. Made once: compile() only reads an
    AST, so every guarded expression shares this one (it is never changed)."""
    params = []
    for name in HELPERS:
        param = ast.arg(arg=name)
        param.lineno, param.col_offset, param.end_lineno, param.end_col_offset = 1, 0, 1, 0
        params.append(param)
    return ast.arguments(posonlyargs=[], args=params, kwonlyargs=[], kw_defaults=[], defaults=[])


_HELPER_ARGUMENTS = _helper_arguments()
_NO_ARGUMENTS = ast.arguments(posonlyargs=[], args=[], kwonlyargs=[], kw_defaults=[], defaults=[])


def compile_checked(source: str, text: str) -> Compiled:
    """Parse, check and compile one expression (`text` is `source` stripped)."""
    body, rewriter, warned = checked_tree(source, text)
    try:
        if not rewriter.guarded:
            code, more = _compile(ast.Expression(body))
            return Compiled(text, code, False, warnings=warned + more)
        wrapper = ast.Expression(_located(ast.Lambda(args=_HELPER_ARGUMENTS, body=body), body))
        module, more = _compile(wrapper)
    except SyntaxError as exc:
        # what Python's parser lets through and its compiler refuses (`f(a=1, a=2)`)
        raise ExpressionError(f"invalid syntax: {exc.msg}") from None
    lambda_code = next(c for c in module.co_consts if isinstance(c, types.CodeType))
    return Compiled(text, _own_names(lambda_code), True, rewriter.stores, warnings=warned + more)


_WRAPPER = "<lambda>.<locals>."


def _own_names(code: types.CodeType) -> types.CodeType:
    """`code` with the functions inside it named as the reference's plain eval names them: a
    user's lambda is `<lambda>`, not `<lambda>.<locals>.<lambda>` inside our guarded lambda
    (Python's messages name it: "<lambda>() missing 1 required positional argument: 'x'")."""
    consts = tuple(_renamed(c) if isinstance(c, types.CodeType) else c for c in code.co_consts)
    if all(a is b for a, b in zip(consts, code.co_consts)):
        return code
    return code.replace(co_consts=consts)


def _renamed(code: types.CodeType) -> types.CodeType:
    inner = _own_names(code)
    name = inner.co_qualname
    return inner.replace(co_qualname=name[len(_WRAPPER):]) if name.startswith(_WRAPPER) else inner


# catch_warnings swaps the process's filters: two at once in two threads could leave ours
# installed, so our compiles take turns (each expression is compiled once per process)
_COMPILING = _thread.allocate_lock()


def _compile(source: Any, flags: int = 0) -> tuple[Any, tuple[str, ...]]:
    """compile() in "eval" mode, and the messages of the SyntaxWarnings it gave (`1 is 1`),
    kept for the run to report at the expression's place instead of Python printing
    `<expression>:1: SyntaxWarning: ...`. (Other warnings, such as 3.11's DeprecationWarning
    for an invalid escape, are dropped: Python does not show them by default either.)"""
    with _COMPILING, warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")   # every one, even under -W error or seen before
        result = compile(source, "<expression>", "eval", flags)
    return result, tuple(str(w.message) for w in caught if issubclass(w.category, SyntaxWarning))


def checked_tree(source: str, text: str) -> tuple[Any, _Rewriter, tuple[str, ...]]:
    """The checked and rewritten expression tree, the rewriter (whether it guarded or stored
    anything) and the parser's warnings (see _compile); ExpressionError with an offset into
    `source` when it is refused."""
    lead = len(source) - len(source.lstrip())
    try:
        tree, warned = _compile(text, ast.PyCF_ONLY_AST)
    except SyntaxError as exc:
        offset = None
        if exc.offset and (exc.lineno or 1) == 1:
            offset = lead + min(exc.offset - 1, len(text))
        raise ExpressionError(f"invalid syntax: {exc.msg}", offset, 1, _syntax_hint(text)) from None
    except (ValueError, MemoryError, RecursionError) as exc:
        raise ExpressionError(f"invalid expression: {str(exc) or 'it is too long or nested too deeply'}") from None
    rewriter = _Rewriter()
    try:
        body = rewriter.visit(tree.body)
    except ExpressionError as exc:
        if exc.offset is not None:
            exc.offset += lead
        raise
    except RecursionError:
        raise ExpressionError("invalid expression: it is nested too deeply") from None
    return body, rewriter, warned


def _located(node: Any, ref: ast.AST) -> Any:
    """`node` with `ref`'s position (ast.fix_missing_locations' work, for one new node); `ref`
    is always an expression node with a position (parsed, or located here)."""
    node.lineno, node.col_offset = ref.lineno, ref.col_offset
    node.end_lineno, node.end_col_offset = ref.end_lineno, ref.end_col_offset
    return node


def _syntax_hint(text: str) -> str | None:
    """A hint for the usual slips: unbalanced brackets and unclosed quotes."""
    for opening, closing, what in (("(", ")", "parentheses"), ("[", "]", "brackets")):
        opened, closed = text.count(opening), text.count(closing)
        if opened != closed:
            return f"the {what} do not balance: {opened} '{opening}' but {closed} '{closing}'"
    if text.count("'") % 2 or text.count('"') % 2:
        return "a string is not closed: check the quotes"
    return None


def _check_node(node: ast.AST) -> None:
    """Refuse a node the sandbox does not allow (every node of the tree passes here once)."""
    kind = type(node)
    if kind not in ALLOWED_NODES:
        raise ExpressionError(f"{_describe(node)} is not allowed in expressions",
                              getattr(node, "col_offset", None))
    if kind is ast.Name:
        name = node.id
        if name.startswith("__"):
            raise ExpressionError(f"Use of invalid name(s): {name}", node.col_offset, len(name))
        if name.startswith("_xk_"):
            raise ExpressionError(f"the name '{name}' is reserved", node.col_offset, len(name))
    elif kind is ast.Attribute and node.attr.startswith("_"):
        raise ExpressionError(f"access to attribute '{node.attr}' is not allowed",
                              getattr(node, "end_col_offset", node.col_offset))
    elif kind is ast.arg and node.arg.startswith("_xk_"):
        raise ExpressionError(f"the name '{node.arg}' is reserved", node.col_offset)


def _describe(node: ast.AST) -> str:
    names = {ast.NamedExpr: "assignment (:=)", ast.Await: "await", ast.Yield: "yield",
             ast.YieldFrom: "yield from"}
    return names.get(type(node), f"the construct {type(node).__name__}")


def _is_number(node: ast.AST, kinds: tuple[type, ...] = (int, float)) -> bool:
    return type(node) is ast.Constant and type(node.value) in kinds


class _Rewriter:
    """One pass over the tree: check every node, and route attribute loads, calls and the
    operators that can allocate without bound through the choke-point functions."""

    def __init__(self) -> None:
        self.guarded = False
        self.stores = False
        self.special = {ast.NamedExpr: self.visit_NamedExpr, ast.Attribute: self.visit_Attribute,
                        ast.Call: self.visit_Call, ast.BinOp: self.visit_BinOp,
                        ast.comprehension: self.visit_comprehension,
                        ast.JoinedStr: self.visit_JoinedStr, ast.Compare: self.visit_Compare,
                        ast.Subscript: self.visit_Subscript,
                        ast.GeneratorExp: self.visit_GeneratorExp}

    def visit(self, node: Any) -> Any:
        kind = type(node)
        if kind is ast.Constant:   # a leaf: nothing below it to check or rewrite
            return node
        _check_node(node)
        if kind is ast.Name and type(node.ctx) is ast.Load:   # a leaf too (its ctx is allowed)
            return node
        special = self.special.get(kind)
        if special is not None:
            return special(node)
        self.generic_visit(node)
        return node

    def generic_visit(self, node: ast.AST) -> None:
        for field in node._fields:
            value = getattr(node, field, None)
            if type(value) is list:
                for index, item in enumerate(value):
                    if isinstance(item, ast.AST):
                        value[index] = self.visit(item)
            elif isinstance(value, ast.AST):
                setattr(node, field, self.visit(value))

    def _call(self, helper: str, args: list, ref: ast.AST, keywords: list | None = None) -> ast.Call:
        self.guarded = True
        func = _located(ast.Name(id=helper, ctx=ast.Load()), ref)
        return _located(ast.Call(func=func, args=args, keywords=keywords or []), ref)

    def visit_NamedExpr(self, node: ast.NamedExpr) -> ast.AST:
        self.stores = True
        _check_node(node.target)
        value = self.visit(node.value)
        return self._call(_STORE, [_located(ast.Constant(node.target.id), node), value], node)

    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:
        if type(node.ctx) is not ast.Load:
            raise ExpressionError("assigning to an attribute is not allowed in expressions",
                                  node.col_offset)
        value = self.visit(node.value)
        return self._call(_ATTR, [value, _located(ast.Constant(node.attr), node)], node)

    def visit_Call(self, node: ast.Call) -> ast.AST:
        func = self.visit(node.func)
        args = [self.visit(a) for a in node.args]
        keywords = [self.visit(k) for k in node.keywords]
        if any(type(a) is ast.Starred for a in node.args) or any(k.arg is None for k in node.keywords):
            # `f(*a, **k)`: Python unpacks the arguments at the call, and names the function
            # called when it cannot; that must be `f`, not our helper (Policy.unpacked)
            self.guarded = True
            return _located(ast.Call(func=self._call(_UNPACKED, [func], node), args=args,
                                     keywords=keywords), node)
        return self._call(_CALL, [func, *args], node, keywords)

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        _check_node(node.op)
        left, right = self.visit(node.left), self.visit(node.right)
        op = type(node.op)
        symbol = _GUARDED_OPS.get(op)
        # With a number on one side these cannot build anything big: `x + 1` and `x * 0.5`
        # compute (or raise TypeError); a float neither repeats a sequence nor grows an integer.
        if symbol is not None and (
                (op is ast.Add and (_is_number(left) or _is_number(right)))
                or (op in (ast.Mult, ast.Pow)
                    and (_is_number(left, (float,)) or _is_number(right, (float,))))):
            symbol = None
        if symbol is None:
            node.left, node.right = left, right
            return node
        return self._call(_BINOP, [_located(ast.Constant(symbol), node), left, right], node)

    def visit_comprehension(self, node: ast.comprehension) -> ast.AST:
        # Every step of every comprehension is counted, so nested loops cannot run unbounded.
        self.generic_visit(node)
        node.ifs.insert(0, self._call(_TICK, [], node.iter))
        return node

    def visit_Subscript(self, node: ast.Subscript) -> ast.AST:
        if type(node.ctx) is not ast.Load:
            # `[0 for s['x'] in ...]` would write into a scope or a namespace
            raise ExpressionError("assigning to an item is not allowed in expressions",
                                  node.col_offset)
        self.generic_visit(node)
        return node

    def visit_Compare(self, node: ast.Compare) -> ast.AST:
        # `x in big` and `a == b` of big containers walk them: the work is counted
        _check_node(node)
        left = self.visit(node.left)
        comparators = [self.visit(c) for c in node.comparators]
        for op in node.ops:
            _check_node(op)
        if all(_is_number(c) or (type(c) is ast.Constant and type(c.value) is str)
               for c in comparators) and not any(type(op) in (ast.In, ast.NotIn) for op in node.ops):
            node.left, node.comparators = left, comparators
            return node   # against a constant: nothing to walk
        names = [_located(ast.Constant(type(op).__name__), node) for op in node.ops]
        ops = _located(ast.Tuple(elts=names, ctx=ast.Load()), node)
        # a chain stops at its first false comparison, as in Python: what comes after the
        # first comparator is handed over unevaluated (a lambda each), so it is never
        # evaluated after a false comparison (no error, no side effect of it)
        later = [_located(ast.Lambda(args=_NO_ARGUMENTS, body=c), c) for c in comparators[1:]]
        return self._call(_COMPARE, [ops, left, comparators[0], *later], node)

    def visit_GeneratorExp(self, node: ast.GeneratorExp) -> ast.AST:
        self.generic_visit(node)
        cost = _located(ast.Constant(GENERATOR_COST), node)
        # `_xk_tick(cost) and (genexp)`: tick returns True, so the value is the generator
        return _located(ast.BoolOp(op=ast.And(), values=[self._call(_TICK, [cost], node), node]), node)

    def visit_JoinedStr(self, node: ast.JoinedStr) -> ast.AST:
        # f'{a}{b}': each field is formatted by the format helper and the pieces are joined one
        # at a time with a size check, so no more than the limit is ever held
        joined: ast.AST = _located(ast.Constant(""), node)
        for value in node.values:
            _check_node(value)
            piece = self._formatted(value) if type(value) is ast.FormattedValue else value
            joined = self._call(_JOIN, [joined, piece], node)
        return joined

    def _formatted(self, node: ast.FormattedValue) -> ast.AST:
        # f"{x:{width}}": the spec (itself an f-string) is built first, so the width is checked
        # before anything is allocated
        value = self.visit(node.value)
        spec = (self.visit(node.format_spec) if node.format_spec is not None
                else _located(ast.Constant(""), node))
        conversion = _located(ast.Constant(node.conversion), node)
        return self._call(_FORMAT, [value, conversion, spec], node)

