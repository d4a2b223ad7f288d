"""The expression compiler and sandbox: every `${}` and `$(eval)` goes through `compile_expression`.

Expressions are parsed with `ast`, every node at every depth is checked against an explicit
list of allowed node types, and names or attributes starting with `_` are refused. Attribute
access, calls and the operators that can allocate without bound (`**`, `*`, `<<`) are rewritten
into calls of the choke-point functions of a `Policy`, which decide what may be touched.
"""

from __future__ import annotations

import ast
import math
import string
import types
from functools import lru_cache
from typing import Any, Callable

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

# The names the rewritten code calls; they are the lambda's parameters, so user code can
# neither see nor shadow them (user names may not start with '_').
_ATTR, _CALL, _BINOP, _STORE = "_xk_attr", "_xk_call", "_xk_binop", "_xk_store"
_GUARDED_OPS = {ast.Pow: "**", ast.Mult: "*", ast.LShift: "<<"}


class ExpressionError(Exception):
    """An expression that cannot be compiled: bad syntax or a construct the sandbox refuses."""

    def __init__(self, message: str, offset: int | None = None, length: int | None = None,
                 hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset      # 0-based offset inside the expression text as written
        self.length = length
        self.hint = hint


class SandboxError(Exception):
    """An operation refused while an expression runs (the message names what and why)."""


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
    params = [ast.arg(arg=name) for name in (_ATTR, _CALL, _BINOP, _STORE)]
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


# -- the runtime policy --------------------------------------------------------------------------

SAFE_VALUE_TYPES: tuple[type, ...] = (str, int, float, bool, complex, list, tuple, dict, set,
                                      frozenset, range, slice, bytes, type(None))
SAFE_TYPE_IDS: frozenset[int] = frozenset(id(t) for t in SAFE_VALUE_TYPES)
REFUSED_ATTRIBUTES = frozenset({"mro", "format", "format_map"})


class Limits:
    """Bounds on what one expression may allocate (issue: safe by default)."""

    __slots__ = ("max_int_bits", "max_string", "max_collection")

    def __init__(self, max_int_bits: int = 1 << 16, max_string: int = 10_000_000,
                 max_collection: int = 10_000_000) -> None:
        self.max_int_bits = max_int_bits
        self.max_string = max_string
        self.max_collection = max_collection


class Policy:
    """The single choke point for attribute access, calls and big operators in expressions.

    `attribute_hooks` lets trusted namespaces (xacro's, YAML wrappers) decide their own
    attribute access; everything else must be a plain data value or a safe builtin type.
    """

    def __init__(self, limits: Limits | None = None,
                 namespace_types: tuple[type, ...] = (),
                 callables: frozenset[int] | None = None) -> None:
        self.limits = limits or Limits()
        self.namespace_types = namespace_types
        self.allowed_callables = callables or frozenset()
        self.formatter = _SandboxFormatter(self)
        self.helpers = (self.getattr, self.call, self.binop, _no_store)

    def evaluate(self, compiled: Compiled, scope: dict) -> Any:
        if not compiled.guarded:
            return eval(compiled.code, scope)
        helpers = self.helpers
        if compiled.stores:
            def store(name: str, value: Any) -> Any:
                scope[name] = value
                return value
            helpers = (self.getattr, self.call, self.binop, store)
        return types.FunctionType(compiled.code, scope)(*helpers)

    # attribute access --------------------------------------------------------------------

    def getattr(self, obj: Any, name: str) -> Any:
        if name.startswith("_"):
            raise SandboxError(f"access to attribute '{name}' is not allowed")
        if isinstance(obj, self.namespace_types):
            return obj.xacro_attribute(name)
        if name in REFUSED_ATTRIBUTES:
            if isinstance(obj, str) or obj is str:
                return self._format_method(obj, name)
            raise SandboxError(f"access to attribute '{name}' is not allowed")
        if _is_data(obj) or id(obj) in SAFE_TYPE_IDS:
            return getattr(obj, name)
        raise SandboxError(f"access to attributes of {type(obj).__name__} objects is not allowed")

    def _format_method(self, obj: Any, name: str) -> Callable[..., str]:
        formatter = self.formatter
        if obj is str:
            if name == "format":
                method = lambda fmt, *args, **kwargs: formatter.vformat(fmt, args, kwargs)  # noqa: E731
            else:
                method = lambda fmt, mapping: formatter.vformat(fmt, (), mapping)  # noqa: E731
        elif name == "format":
            method = lambda *args, **kwargs: formatter.vformat(obj, args, kwargs)  # noqa: E731
        else:
            method = lambda mapping: formatter.vformat(obj, (), mapping)  # noqa: E731
        return trusted(method)

    # calls -------------------------------------------------------------------------------

    def call(self, func: Any, *args: Any, **kwargs: Any) -> Any:
        if not self._may_call(func):
            raise SandboxError(f"calling {_callable_name(func)} is not allowed")
        if func is type and len(args) != 1:
            raise SandboxError("type() may only be called with one argument")
        if func is vars:
            raise SandboxError("vars() is not allowed")
        result = func(*args, **kwargs)
        if type(result) is str and len(result) > self.limits.max_string:
            raise SandboxError(f"string of {len(result)} characters exceeds the limit of "
                               f"{self.limits.max_string} (--max-string-length)")
        return result

    def _may_call(self, func: Any) -> bool:
        if id(func) in self.allowed_callables or id(func) in SAFE_TYPE_IDS:
            return True
        kind = type(func)
        if kind is types.FunctionType:
            # Functions made by sandboxed code (their globals are a scope) or marked as ours.
            return type(func.__globals__) is not dict or getattr(func, "xacro_callable", False)
        if kind is types.BuiltinMethodType:
            owner = func.__self__
            return (owner is math or _is_data(owner) or id(owner) in SAFE_TYPE_IDS
                    or isinstance(owner, self.namespace_types))
        if kind is types.MethodDescriptorType or kind is types.ClassMethodDescriptorType:
            return id(getattr(func, "__objclass__", None)) in SAFE_TYPE_IDS
        if kind is types.MethodType:
            return getattr(func.__func__, "xacro_callable", False)
        return getattr(func, "xacro_callable", False) is True

    # operators ---------------------------------------------------------------------------

    def binop(self, op: str, left: Any, right: Any) -> Any:
        limits = self.limits
        if op == "**":
            if type(left) in (int, bool) and type(right) in (int, bool) and right > 0 and left not in (0, 1, -1):
                if abs(left).bit_length() * right > limits.max_int_bits:
                    raise SandboxError(f"{left!r} ** {right!r} exceeds the integer size limit of "
                                       f"{limits.max_int_bits} bits (--max-int-bits)")
            return left ** right
        if op == "<<":
            if type(left) in (int, bool) and type(right) in (int, bool) and left:
                if abs(left).bit_length() + right > limits.max_int_bits:
                    raise SandboxError(f"{left!r} << {right!r} exceeds the integer size limit of "
                                       f"{limits.max_int_bits} bits (--max-int-bits)")
            return left << right
        # '*': repetition of sequences, and big-integer products
        count, seq = (right, left) if type(right) in (int, bool) else (left, right)
        if type(count) in (int, bool) and isinstance(seq, (str, bytes, list, tuple)):
            size = len(seq) * count
            bound = limits.max_string if isinstance(seq, (str, bytes)) else limits.max_collection
            if size > bound:
                raise SandboxError(f"repeating a sequence {count!r} times gives {size} items, over "
                                   f"the limit of {bound} (--max-string-length)")
        elif type(left) is int and type(right) is int:
            if left.bit_length() + right.bit_length() > limits.max_int_bits:
                raise SandboxError(f"the product exceeds the integer size limit of "
                                   f"{limits.max_int_bits} bits (--max-int-bits)")
        return left * right


def _no_store(name: str, value: Any) -> Any:   # pragma: no cover - never reached
    raise SandboxError("assignment is not available here")


def _is_data(obj: Any) -> bool:
    return type(obj) in SAFE_VALUE_TYPES


def trusted(func: Callable[..., Any]) -> Callable[..., Any]:
    """Mark one of our own functions as callable from expressions."""
    if isinstance(func, types.MethodType):
        method = func
        func = lambda *args, **kwargs: method(*args, **kwargs)  # noqa: E731
    func.xacro_callable = True   # type: ignore[attr-defined]
    return func


def _callable_name(func: Any) -> str:
    name = getattr(func, "__qualname__", None) or getattr(func, "__name__", None)
    return f"'{name}'" if isinstance(name, str) else f"a {type(func).__name__} object"


class _SandboxFormatter(string.Formatter):
    """str.format without attribute traversal outside the sandbox's rules."""

    def __init__(self, policy: Policy) -> None:
        self.policy = policy

    def get_field(self, field_name: str, args: Any, kwargs: Any) -> Any:
        first, rest = _formatter_field_name_split(field_name)
        obj = self.get_value(first, args, kwargs)
        for is_attr, key in rest:
            obj = self.policy.getattr(obj, key) if is_attr else obj[key]
        return obj, first


def _formatter_field_name_split(field_name: str) -> tuple[Any, Any]:
    import _string   # the C helper string.Formatter itself uses
    return _string.formatter_field_name_split(field_name)
