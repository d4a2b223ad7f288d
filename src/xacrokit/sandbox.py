"""The sandbox: the one policy every attribute access, call and unbounded operation in `${}` passes.

Attribute access is allowed on plain data values (str, int, float, list, dict, …), on the
builtin types themselves, and on xacro's namespaces and YAML wrappers (they decide their own
attributes); names starting with `_` never. Calls are allowed to the functions the globals
expose, to methods of plain data values, to math's functions and to lambdas written in the
expression. `str.format`/`format_map` go through a formatter whose field lookups use the same
rules. Work is bounded: integer sizes are checked before `**`, `*` and `<<` are computed, the
sizes of strings and sequences before `*`, `+` and `%` build them, every comprehension step and
every item a builtin consumes is counted against a per-run budget.
"""

from __future__ import annotations

import math
import re
import string
import types
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Iterable

from .expressions import Compiled

SAFE_VALUE_TYPES: tuple[type, ...] = (str, int, float, bool, complex, list, tuple, dict, set,
                                      frozenset, range, slice, bytes, type(None))
SAFE_TYPE_IDS: frozenset[int] = frozenset(id(t) for t in SAFE_VALUE_TYPES)
REFUSED_ATTRIBUTES = frozenset({"mro", "format", "format_map"})
_SEQUENCES = (str, bytes, list, tuple)
_NUMBERS = (int, float, bool, complex)
# builtins that walk their whole first argument: its size is charged to the work budget
_CONSUMERS = frozenset(id(f) for f in (sorted, list, tuple, set, frozenset, sum, min, max, any,
                                       all, dict, enumerate, zip, reversed, map, filter))
_FORMAT_NUMBER = re.compile(r"\d+")
_INTERNAL_TYPES = frozenset({types.MappingProxyType, types.CodeType, types.FrameType,
                             types.TracebackType, types.CellType, types.ModuleType})


def _made_by_sandbox(func: Any) -> bool:
    """A lambda written in an expression: its globals are a scope, never a module's dict."""
    return type(func) is types.FunctionType and type(func.__globals__) is not dict


class SandboxError(Exception):
    """An operation refused while an expression runs (the message names what, why, and the option)."""


class Limits:
    """Bounds on what expressions may build and do in one run."""

    __slots__ = ("max_int_bits", "max_string", "max_collection", "max_work")

    def __init__(self, max_int_bits: int = 1 << 16, max_string: int = 10_000_000,
                 max_collection: int = 5_000_000, max_work: int = 20_000_000) -> None:
        self.max_int_bits = max_int_bits
        self.max_string = max_string
        self.max_collection = max_collection
        self.max_work = max_work


class Policy:
    """The choke point: `getattr`, `call`, `binop`, `tick` and `format` of sandboxed code.

    `namespace_types` are our own objects that answer attribute access themselves through a
    `xacro_attribute(name)` method; `callables` are the ids of the functions the globals expose.
    """

    def __init__(self, limits: Limits | None = None, namespace_types: tuple[type, ...] = (),
                 callables: frozenset[int] | None = None) -> None:
        self.limits = limits or Limits()
        self.namespace_types = namespace_types
        self.allowed_callables = callables or frozenset()
        self.work = 0
        self.formatter = _SandboxFormatter(self)
        self.helpers = (self.getattr, self.call, self.binop, _no_store, self.tick, self.format)

    def evaluate(self, compiled: Compiled, scope: dict) -> Any:
        if not compiled.guarded:
            return eval(compiled.code, scope)
        helpers = self.helpers
        if compiled.stores:
            def store(name: str, value: Any) -> Any:
                scope[name] = value
                return value
            helpers = helpers[:3] + (store,) + helpers[4:]
        return types.FunctionType(compiled.code, scope)(*helpers)

    # -- the work budget --------------------------------------------------------------------

    def charge(self, units: int) -> None:
        self.work += units
        if self.work > self.limits.max_work:
            raise SandboxError(f"the expressions of this document do more than {self.limits.max_work} "
                               "steps of work (loops, items consumed and built) (--max-work)")

    def tick(self) -> bool:
        self.charge(1)
        return True

    # -- attribute access -------------------------------------------------------------------

    def getattr(self, obj: Any, name: str) -> Any:
        if name.startswith("_"):
            raise SandboxError(f"access to attribute '{name}' is not allowed")
        if isinstance(obj, self.namespace_types):
            return obj.xacro_attribute(name)
        if name in REFUSED_ATTRIBUTES:
            if name != "mro" and (isinstance(obj, str) or obj is str):
                return self._format_method(obj, name)
            raise SandboxError(f"access to attribute '{name}' is not allowed")
        if type(obj) in SAFE_VALUE_TYPES or id(obj) in SAFE_TYPE_IDS:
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

    # -- calls ------------------------------------------------------------------------------

    def call(self, func: Any, *args: Any, **kwargs: Any) -> Any:
        if not self._may_call(func):
            raise SandboxError(f"calling {_callable_name(func)} is not allowed")
        if func is type and len(args) != 1:
            raise SandboxError("type() may only be called with one argument")
        if func is vars:
            raise SandboxError("vars() is not allowed")
        if id(func) in _CONSUMERS:
            self.charge(sum(len(a) for a in args if hasattr(type(a), "__len__")))
            if (func is map or func is filter) and args:
                # map/filter call their function themselves: it must pass the policy per call
                args = (self._guarded(args[0]),) + args[1:]
        if "key" in kwargs:
            # sorted/min/max/list.sort call their key function themselves
            kwargs["key"] = self._guarded(kwargs["key"])
        owner = getattr(func, "__self__", None)
        if type(owner) is str:
            args = self._check_string_method(owner, func.__name__, args)
        result = func(*args, **kwargs)
        self._check_result(result)
        if type(owner) in (list, dict, set) and len(owner) > self.limits.max_collection:
            raise SandboxError(f"a collection grew past {self.limits.max_collection} items (--max-collection)")
        return result

    def _guarded(self, func: Any) -> Any:
        """`func`, or a wrapper that routes every call of it through `call` when a builtin calls it."""
        if func is None or id(func) in SAFE_TYPE_IDS or _made_by_sandbox(func):
            return func
        return lambda *args, **kwargs: self.call(func, *args, **kwargs)

    def _may_call(self, func: Any) -> bool:
        if id(func) in self.allowed_callables or id(func) in SAFE_TYPE_IDS:
            return True
        kind = type(func)
        if kind is types.FunctionType:
            # Functions made by sandboxed code (their globals are a scope) or marked as ours.
            return _made_by_sandbox(func) or getattr(func, "xacro_callable", False)
        if kind is types.BuiltinMethodType:
            owner = func.__self__
            return (owner is math or type(owner) in SAFE_VALUE_TYPES or id(owner) in SAFE_TYPE_IDS
                    or isinstance(owner, self.namespace_types))
        if kind is types.MethodDescriptorType or kind is types.ClassMethodDescriptorType:
            return id(getattr(func, "__objclass__", None)) in SAFE_TYPE_IDS
        if kind is types.MethodType:
            return getattr(func.__func__, "xacro_callable", False)
        return getattr(func, "xacro_callable", False) is True

    def _check_string_method(self, text: str, name: str, args: tuple) -> tuple:
        """Refuse string methods whose result would be over the size limit, before they run."""
        limit = self.limits.max_string
        size = len(text)
        if name in ("ljust", "rjust", "center", "zfill") and args and isinstance(args[0], int):
            size = max(size, args[0])
        elif name == "expandtabs":
            tab = args[0] if args and isinstance(args[0], int) else 8
            size = len(text) + text.count("\t") * max(tab, 0)
        elif name == "replace" and len(args) >= 2 and isinstance(args[1], str) and isinstance(args[0], str):
            count = text.count(args[0]) if args[0] else len(text) + 1
            size = len(text) + count * max(len(args[1]) - len(args[0]), 0)
        elif name == "join" and args:
            items = list(args[0])
            self.charge(len(items))
            size = sum(len(i) for i in items if isinstance(i, str)) + len(text) * max(len(items) - 1, 0)
            args = (items,) + args[1:]
        if size > limit:
            raise SandboxError(f"str.{name}() would build a string of {size} characters, over the "
                               f"limit of {limit} (--max-string-length)")
        return args

    def _check_result(self, result: Any) -> None:
        kind = type(result)
        if kind in _INTERNAL_TYPES:
            # class dictionaries, code and frames lead to everything; no call may hand them out
            raise SandboxError(f"a {kind.__name__} object may not be used in expressions")
        if kind is str and len(result) > self.limits.max_string:
            raise SandboxError(f"a string of {len(result)} characters exceeds the limit of "
                               f"{self.limits.max_string} (--max-string-length)")
        if kind in (list, tuple, dict, set, frozenset) and len(result) > self.limits.max_collection:
            raise SandboxError(f"a collection of {len(result)} items exceeds the limit of "
                               f"{self.limits.max_collection} (--max-collection)")

    # -- operators --------------------------------------------------------------------------

    def binop(self, op: str, left: Any, right: Any) -> Any:
        if type(left) is float or type(right) is float:
            if op == "+":
                return left + right
            if op == "*":
                return left * right
            if op == "%":
                return left % right
            return left ** right if op == "**" else left << right
        limits = self.limits
        if op == "+":
            if isinstance(left, _SEQUENCES) and isinstance(right, _SEQUENCES):
                size = len(left) + len(right)
                self._check_size(left, size, "concatenating gives")
                self.charge(size)
            return left + right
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
        if op == "%":
            if isinstance(left, str):
                self._check_printf(left, right)
                result = left % right
                self._check_result(result)
                return result
            return left % right
        # '*': repetition of sequences, and big-integer products
        count, seq = (right, left) if type(right) in (int, bool) else (left, right)
        if type(count) in (int, bool) and isinstance(seq, _SEQUENCES):
            size = len(seq) * max(count, 0)
            self._check_size(seq, size, f"repeating a sequence {count!r} times gives")
            self.charge(size)
        elif type(left) is int and type(right) is int:
            if left.bit_length() + right.bit_length() > limits.max_int_bits:
                raise SandboxError(f"the product exceeds the integer size limit of "
                                   f"{limits.max_int_bits} bits (--max-int-bits)")
        return left * right

    def _check_size(self, sample: Any, size: int, what: str) -> None:
        if isinstance(sample, (str, bytes)):
            if size > self.limits.max_string:
                raise SandboxError(f"{what} {size} characters, over the limit of "
                                   f"{self.limits.max_string} (--max-string-length)")
        elif size > self.limits.max_collection:
            raise SandboxError(f"{what} {size} items, over the limit of "
                               f"{self.limits.max_collection} (--max-collection)")

    def _check_printf(self, fmt: str, args: Any) -> None:
        limit = self.limits.max_string
        numbers = [int(n) for n in _FORMAT_NUMBER.findall(fmt)]
        values = args if isinstance(args, tuple) else (args,)
        if "*" in fmt:
            numbers += [v for v in values if type(v) is int]
        if any(n > limit for n in numbers):
            raise SandboxError(f"a %-format width over {limit} characters is not allowed "
                               "(--max-string-length)")

    # -- f-strings --------------------------------------------------------------------------

    def format(self, value: Any, conversion: int, spec: str) -> str:
        if conversion == 115:
            value = str(value)
        elif conversion == 114:
            value = repr(value)
        elif conversion == 97:
            value = ascii(value)
        self.check_format_spec(spec)
        result = format(value, spec)
        self._check_result(result)
        return result

    def check_format_spec(self, spec: str) -> None:
        limit = self.limits.max_string
        if any(int(n) > limit for n in _FORMAT_NUMBER.findall(spec)):
            raise SandboxError(f"a format width or precision over {limit} is not allowed "
                               "(--max-string-length)")


def _no_store(name: str, value: Any) -> Any:   # pragma: no cover - never reached
    raise SandboxError("assignment is not available here")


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
    """str.format whose field lookups ({0.x}, {0[k]}) follow the sandbox's rules."""

    def __init__(self, policy: Policy) -> None:
        self.policy = policy

    def get_field(self, field_name: str, args: Any, kwargs: Any) -> Any:
        first, rest = _field_name_split(field_name)
        obj = self.get_value(first, args, kwargs)
        for is_attr, key in rest:
            obj = self.policy.getattr(obj, key) if is_attr else obj[key]
        return obj, first

    def format_field(self, value: Any, format_spec: str) -> Any:
        self.policy.check_format_spec(format_spec)
        return super().format_field(value, format_spec)

    def vformat(self, format_string: str, args: Any, kwargs: Any) -> str:
        result = super().vformat(format_string, args, kwargs)
        self.policy._check_result(result)
        return result


def _field_name_split(field_name: str) -> tuple[Any, Iterable[tuple[bool, Any]]]:
    import _string   # the C helper string.Formatter itself uses
    return _string.formatter_field_name_split(field_name)


def checked_math() -> dict[str, Any]:
    """math's names, with the functions whose cost grows with their argument bounded."""
    names = {k: v for k, v in math.__dict__.items() if not k.startswith("_")}

    def bounded(func: Callable[..., Any], limit: int) -> Callable[..., Any]:
        def wrapper(*args: Any) -> Any:
            if any(type(a) is int and a > limit for a in args):
                raise SandboxError(f"math.{func.__name__}() of a number over {limit} is not allowed")
            return func(*args)
        wrapper.__name__ = func.__name__
        return trusted(wrapper)

    for name in ("factorial", "comb", "perm"):
        names[name] = bounded(names[name], 5000)
    return names
