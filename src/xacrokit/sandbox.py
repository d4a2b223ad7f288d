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
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Iterable

from .compiled import INTERPRETED_USES, Compiled
from .memo import memoised

SAFE_VALUE_TYPES: tuple[type, ...] = (str, int, float, bool, complex, list, tuple, dict, set,
                                      frozenset, range, slice, bytes, type(None))
SAFE_TYPE_IDS: frozenset[int] = frozenset(id(t) for t in SAFE_VALUE_TYPES)
REFUSED_ATTRIBUTES = frozenset({"mro", "format", "format_map"})
_SEQUENCES = (str, bytes, list, tuple)
_NUMBERS = (int, float, bool, complex)
# builtins that walk their whole first argument: its size is charged to the work budget
_CONSUMERS = frozenset(id(f) for f in (sorted, list, tuple, set, frozenset, sum, min, max, any,
                                       all, dict, enumerate, zip, reversed, map, filter))
_TEXTS = (str, bytes)
_SIZED = (str, bytes, list, tuple, dict, set, frozenset, range)
_LINEAR_SEQUENCE_METHODS = frozenset({"count", "index", "copy", "sort", "reverse", "remove", "insert"})
_CONTAINERS = (list, tuple, set, frozenset, dict)
# functions that call a `key=` function themselves (list.sort is recognised by name and owner)
_KEY_CALLERS = frozenset(id(f) for f in (sorted, min, max))
MAX_CALL_DEPTH = 1000       # lambdas calling lambdas: Python's own default recursion limit
MAX_TEXT_NESTING = 1000     # str() of containers nested deeper is refused (its cost is quadratic)
INT_TEXT_DIGITS = 4300      # Python's limit for writing an integer as text
SHORT_TEXT = 24             # the longest str() of a float ('-2.2250738585072014e-308')
_SHORT_INT = 10 ** 18       # integers below it in size have at most 19 digits and a sign


# The kinds of callables and internals the policy tells apart: the objects the `types` module
# names, got here as it gets them (importing it costs more at start-up than these lines).
# expressions and subtree use them too.
def _function() -> None:
    """A plain function, for its type."""


class _Owner:
    def method(self) -> None:
        """A method, for the type of a bound one."""


def _frame_types() -> tuple[type, type]:
    try:
        raise ValueError
    except ValueError as exc:
        traceback = exc.__traceback__
        return type(traceback), type(traceback.tb_frame)   # type: ignore[union-attr]


FunctionType = type(_function)
CodeType = type(_function.__code__)
MethodType = type(_Owner().method)
BuiltinMethodType = type([].append)   # also the type of builtin functions (len, math.sin)
MethodDescriptorType = type(str.join)
ClassMethodDescriptorType = type(dict.__dict__["fromkeys"])
WrapperDescriptorType = type(object.__init__)
MappingProxyType = type(type.__dict__)
ModuleType = type(math)
CellType = type((lambda value: lambda: value)(0).__closure__[0])   # type: ignore[index]
TracebackType, FrameType = _frame_types()
del _function, _Owner, _frame_types

_INTERNAL_TYPES = frozenset({MappingProxyType, CodeType, FrameType, TracebackType, CellType, ModuleType})


_COMPARE_OPS: dict[str, Callable[[Any, Any], bool]] = {
    "Eq": lambda a, b: a == b, "NotEq": lambda a, b: a != b, "Lt": lambda a, b: a < b,
    "LtE": lambda a, b: a <= b, "Gt": lambda a, b: a > b, "GtE": lambda a, b: a >= b,
    "Is": lambda a, b: a is b, "IsNot": lambda a, b: a is not b,
    "In": lambda a, b: a in b, "NotIn": lambda a, b: a not in b,
}


def _walk_cost(left: Any, right: Any, op: str) -> int:
    """How many items a comparison may look at: `in` walks the right side, == both."""
    if op in ("In", "NotIn"):
        return len(right) if isinstance(right, _SIZED) and not isinstance(right, (dict, set, frozenset)) else 0
    if isinstance(left, _SIZED) and isinstance(right, _SIZED):
        return min(len(left), len(right))
    return 0


def _flat_estimate(value: Any) -> int | None:
    """A quick bound for the text of a flat list/tuple/set of plain numbers or of strings (the
    usual case, e.g. a list passed down a recursive macro), computed at C speed; else None."""
    if not isinstance(value, (list, tuple, set, frozenset)) or not value:
        return None if value else 2
    kinds = set(map(type, value))
    if kinds <= _PLAIN_NUMBERS:
        if abs(max(value)) < 1 << 63 and abs(min(value)) < 1 << 63:
            return 2 + 26 * len(value)   # no number of these is written in more than 24 characters
        return None
    if kinds <= {str}:
        return 2 + sum(map(len, value)) + 4 * len(value)
    return None


_PLAIN_NUMBERS = {int, float, bool}
_LEAVE = object()   # Policy.text_estimate: the end of a container's items


def _made_by_sandbox(func: Any) -> bool:
    """A lambda written in an expression: its globals are a scope, never a module's dict."""
    return type(func) is FunctionType and type(func.__globals__) is not dict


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
    """The choke point: `getattr`, `call` (also through `unpacked`), `binop`, `tick` and
    `format` of sandboxed code.

    `namespace_types` are our own objects that answer attribute access themselves through a
    `xacro_attribute(name)` method; `callables` are the ids of the functions the globals expose.
    """

    def __init__(self, limits: Limits | None = None, namespace_types: tuple[type, ...] = (),
                 callables: frozenset[int] | None = None) -> None:
        self.limits = limits or Limits()
        self.namespace_types = namespace_types
        self.allowed_callables = callables or frozenset()
        self.work = 0
        self.depth = 0
        # stands for this run in what outlives it (Compiled.first_run): a bare object, so a
        # memoised expression keeps nothing of the run alive
        self.run_token = object()
        self.formatter: Any = None   # made on first use (str.format is rare; `string` costs start-up)
        self.helpers = (self.getattr, self.call, self.binop, _no_store, self.tick, self.format,
                        self.compare, self.join, self.unpacked)
        self.plain_calls = _plain_calls(None)   # called at once by call() (see _plain_calls)
        # the usual results, written at once: a float, a bool or a machine-sized integer has
        # at most SHORT_TEXT characters, so only a tiny string limit can refuse one (text())
        quick = self.limits.max_string >= SHORT_TEXT
        self.quick_text_types = frozenset((float, bool)) if quick else frozenset()
        self.quick_int = _SHORT_INT if quick else 0   # |int| below it: written at once

    def allow(self, callables: frozenset[int]) -> None:
        """The sandbox may call these too (a run's own functions, once they are made)."""
        self.allowed_callables = self.allowed_callables | callables

    def evaluate(self, compiled: Compiled, scope: dict) -> Any:
        if not compiled.guarded:
            name = compiled.name
            if name is None:
                code = compiled.code
                if code is None:
                    return self._run_tree(compiled, scope)
                return eval(code, scope)
            try:   # what eval does for a lone name: the scope's lookup, then (empty) builtins
                return scope[name]
            except KeyError:
                raise undefined_name(name) from None
        if compiled.code is None:
            return self._run_tree(compiled, scope)
        helpers = self.helpers
        if compiled.stores:
            def store(name: str, value: Any) -> Any:
                scope[name] = value
                return value
            helpers = helpers[:3] + (store,) + helpers[4:]
        if dict.get(scope, "__builtins__") is None:
            # never let Python fall back to the real builtins for a scope that lost its own
            dict.__setitem__(scope, "__builtins__", {})
        result = FunctionType(compiled.code, scope)(*helpers)
        if type(result) is str and len(result) > self.limits.max_string:
            self._check_result(result)   # a last check of what the expression gives back
        return result

    def _run_tree(self, compiled: Compiled, scope: dict) -> Any:
        """Run a quick expression from its tree, or compile it once it is hot: used often in
        this run, or met again in a later one (compiled.INTERPRETED_USES). The runner calls
        the same helpers its code would."""
        compiled.uses += 1
        first_run = compiled.first_run
        if first_run is None:
            compiled.first_run = first_run = self.run_token
        if (first_run is not self.run_token or compiled.uses >= INTERPRETED_USES) \
                and compiled.materialize() is not None:
            return self.evaluate(compiled, scope)
        run = compiled.run
        if run is None:   # made into code since (by another thread's run)
            return self.evaluate(compiled, scope)
        result = run(scope, self.helpers)
        if compiled.guarded and type(result) is str and len(result) > self.limits.max_string:
            self._check_result(result)   # as for guarded code
        return result

    def text(self, value: Any) -> str:
        """`str(value)` for the output, refused before it is built when it would be too big."""
        kind = type(value)
        if kind is str:
            return value
        if kind in self.quick_text_types or (kind is int and -self.quick_int < value < self.quick_int):
            return str(value)
        self.check_text_size(value)
        try:
            return str(value)
        except ValueError as exc:   # an integer over Python's digit limit
            raise SandboxError(f"an integer with more than {INT_TEXT_DIGITS} digits cannot be "
                               "written as text") from exc

    def check_text_size(self, value: Any) -> None:
        """Refuse str()/repr() of a value whose text would exceed the string limit, or whose
        containers nest so deeply that building the text would take quadratic time."""
        if self.text_estimate(value) > self.limits.max_string:
            raise SandboxError(f"str() of this value is not allowed: its text would be over "
                               f"{self.limits.max_string} characters (--max-string-length)")

    def text_estimate(self, value: Any) -> int:
        """About how long str(value) is (more than the limit: the limit + 1), without building it."""
        kind = type(value)
        if kind is int:
            if value.bit_length() > INT_TEXT_DIGITS * 3.32:
                raise SandboxError(f"an integer with more than {INT_TEXT_DIGITS} digits cannot be "
                                   "written as text")
            return value.bit_length() // 3 + 1
        if isinstance(value, _TEXTS):
            return len(value)
        if not isinstance(value, _CONTAINERS):
            return 24
        flat = _flat_estimate(value)
        if flat is not None:
            return flat
        limit = self.limits.max_string
        total = 0
        # depth first, as repr writes it: a container met again inside itself (a list that
        # holds itself) is written as repr does, `[...]`, not walked again; `_LEAVE` marks
        # where a container's items end, so only the path down to an item counts
        path: set[int] = set()
        stack: list[tuple[Any, int]] = [(value, 1)]
        while stack:
            item, depth = stack.pop()
            kind = type(item)
            if item is _LEAVE:   # its pair holds the container's id, not a depth
                path.discard(depth)
            elif isinstance(item, _TEXTS):
                total += len(item) + 2
            elif isinstance(item, _CONTAINERS):
                if id(item) in path:
                    total += 5
                    continue
                if depth > MAX_TEXT_NESTING:
                    raise SandboxError(f"str() of containers nested more than {MAX_TEXT_NESTING} "
                                       "deep is not allowed")
                total += 2 + 2 * len(item)
                if total > limit:
                    break
                items = list(dict.items(item)) if isinstance(item, dict) else list(item)
                path.add(id(item))
                stack.append((_LEAVE, id(item)))
                stack.extend((child, depth + 1) for child in items)
            elif kind is int:
                total += item.bit_length() // 3 + 1
            else:
                total += 24
            if total > limit:
                return limit + 1
        return total

    # -- the work budget --------------------------------------------------------------------

    def charge(self, units: int) -> None:
        self.work += units
        if self.work > self.limits.max_work:
            raise SandboxError(f"the expressions of this document do more than {self.limits.max_work} "
                               "steps of work (loops, items consumed and built) (--max-work)")

    def tick(self, units: int = 1) -> bool:
        self.charge(units)
        return True

    def compare(self, ops: tuple[str, ...], left: Any, right: Any, *later: Callable[[], Any]) -> bool:
        """A comparison chain, with the walking of big containers counted as work. The
        comparators after the first come as functions that evaluate them: like Python's, the
        chain stops at its first false comparison, and what follows is never evaluated."""
        for index, name in enumerate(ops):
            if index:
                left, right = right, later[index - 1]()
            self.charge(1 + _walk_cost(left, right, name))
            if not _COMPARE_OPS[name](left, right):
                return False
        return True

    def join(self, left: str, right: str) -> str:
        """The next piece of an f-string added, once the total size is known to be allowed."""
        total = len(left) + len(right)
        if total > self.limits.max_string:
            raise SandboxError(f"an f-string of {total} characters exceeds the limit of "
                               f"{self.limits.max_string} (--max-string-length)")
        return left + right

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
        if self.formatter is None:
            self.formatter = sandbox_formatter(self)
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
        method.__name__ = name
        method.__qualname__ = f"str.{name}"   # what its text shows, not our internals
        return trusted(method)

    # -- calls ------------------------------------------------------------------------------

    def unpacked(self, func: Any) -> _Unpacked:
        """What a call with unpacked arguments (`f(*a, **k)`) calls: `func` through call()."""
        return _Unpacked(self, func)

    def call(self, func: Any, *args: Any, **kwargs: Any) -> Any:
        if id(func) in self.plain_calls and self._may_call(func):
            # math's own functions (radians, sin, ...), abs and float: none of the checks
            # below applies to them, so they are called at once (the result is still checked)
            result = func(*args, **kwargs)
            self._check_result(result)
            return result
        if not self._may_call(func):
            raise SandboxError(f"calling {_callable_name(func)} is not allowed")
        if func is type and len(args) != 1:
            raise SandboxError("type() may only be called with one argument")
        if func is vars:
            raise SandboxError("vars() is not allowed")
        if _made_by_sandbox(func):
            return self._call_lambda(func, args, kwargs)
        if (args and isinstance(args[0], self.namespace_types)
                and type(func) in (MethodDescriptorType, ClassMethodDescriptorType,
                                   WrapperDescriptorType)):
            # dict.pop(scope, '__builtins__') and friends: scopes change only through xacro
            raise SandboxError(f"calling {_callable_name(func)} on a xacro namespace is not allowed")
        if id(func) in _CONSUMERS:
            self.charge(sum(len(a) for a in args if hasattr(type(a), "__len__")))
            if func is map or func is filter:
                self.charge(100)   # each lazy map/filter is memory until consumed
                if args:
                    # map/filter call their function themselves: it must pass the policy per call
                    args = (self._guarded(args[0]),) + args[1:]
            elif func is sum:
                self._check_sum(args)
        if "key" in kwargs and self._calls_key(func):
            # sorted/min/max/list.sort call their key function themselves
            kwargs["key"] = self._guarded(kwargs["key"])
        owner = getattr(func, "__self__", None)
        if type(owner) in _TEXTS:
            args = self._check_string_method(owner, func.__name__, args)
        elif (type(func) is MethodDescriptorType and func.__objclass__ in _TEXTS
              and args and isinstance(args[0], func.__objclass__)):
            # str.ljust(text, n): the unbound form gets the same checks
            args = (args[0],) + self._check_string_method(args[0], func.__name__, args[1:])
        if owner is not None and self._walks_owner(owner, func, args):
            # the method walks its owner (s.count, L.index, ...): that is counted as work
            self.charge(len(owner) + sum(len(a) for a in args if isinstance(a, _SIZED)))
        elif owner is not None and type(owner) in (list, dict, set):
            self.charge(sum(len(a) for a in args if isinstance(a, _SIZED)))
        elif func is hash and args and isinstance(args[0], _SIZED):
            self.charge(len(args[0]))
        elif type(owner) is int and getattr(func, "__name__", "") == "to_bytes" and args:
            if isinstance(args[0], int) and args[0] > self.limits.max_string:
                raise SandboxError(f"int.to_bytes() of {args[0]} bytes is over the limit of "
                                   f"{self.limits.max_string} (--max-string-length)")
        if (func is str or func is repr) and args:
            self.check_text_size(args[0])
        result = func(*args, **kwargs)
        self._check_result(result)
        if type(owner) in (list, dict, set) and len(owner) > self.limits.max_collection:
            raise SandboxError(f"a collection grew past {self.limits.max_collection} items (--max-collection)")
        return result

    def _call_lambda(self, func: Any, args: tuple, kwargs: dict) -> Any:
        """A lambda written in an expression: calls of calls are counted (runaway recursion)."""
        self.depth += 1
        try:
            if self.depth > MAX_CALL_DEPTH:
                raise SandboxError(f"expression functions call each other more than {MAX_CALL_DEPTH} "
                                   "deep (runaway recursion?)")
            return func(*args, **kwargs)
        finally:
            self.depth -= 1

    @staticmethod
    def _walks_owner(owner: Any, func: Any, args: tuple) -> bool:
        if isinstance(owner, _TEXTS):
            return True   # every text method is linear in the text
        if isinstance(owner, (list, tuple)):
            name = getattr(func, "__name__", "")
            return name in _LINEAR_SEQUENCE_METHODS or (name == "pop" and bool(args))
        return False

    @staticmethod
    def _calls_key(func: Any) -> bool:
        if id(func) in _KEY_CALLERS or getattr(func, "xacro_key_caller", False):
            return True
        return (type(func) is BuiltinMethodType and func.__name__ == "sort"
                and type(func.__self__) is list)

    def _check_sum(self, args: tuple) -> None:
        """sum(lists, []) concatenates in C, each step copying everything so far."""
        if len(args) < 2 or not isinstance(args[1], (list, tuple, str, bytes)):
            return
        items = args[0] if isinstance(args[0], (list, tuple)) else None
        if items is None:
            return
        total = len(args[1]) + sum(len(i) for i in items if hasattr(type(i), "__len__"))
        self._check_size(args[1], total, "sum() would build")
        self.charge(total * max(len(items), 1) // 2)

    def _guarded(self, func: Any) -> Any:
        """`func`, or a wrapper that routes every call of it through `call` when a builtin calls it."""
        if func is None or id(func) in SAFE_TYPE_IDS or _made_by_sandbox(func):
            return func
        return lambda *args, **kwargs: self.call(func, *args, **kwargs)

    def _may_call(self, func: Any) -> bool:
        if id(func) in self.allowed_callables or id(func) in SAFE_TYPE_IDS:
            return True
        kind = type(func)
        if kind is FunctionType:
            # Functions made by sandboxed code (their globals are a scope) or marked as ours.
            return _made_by_sandbox(func) or getattr(func, "xacro_callable", False)
        if kind is BuiltinMethodType:
            owner = func.__self__
            return (owner is math or type(owner) in SAFE_VALUE_TYPES or id(owner) in SAFE_TYPE_IDS
                    or isinstance(owner, self.namespace_types))
        if kind is MethodDescriptorType or kind is ClassMethodDescriptorType:
            return id(getattr(func, "__objclass__", None)) in SAFE_TYPE_IDS
        if kind is MethodType:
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
        elif name == "replace" and len(args) >= 2 and isinstance(args[1], _TEXTS) and isinstance(args[0], _TEXTS):
            count = text.count(args[0]) if args[0] else len(text) + 1
            size = len(text) + count * max(len(args[1]) - len(args[0]), 0)
        elif name == "translate" and args and isinstance(args[0], dict):
            longest = max((len(v) for v in args[0].values() if isinstance(v, _TEXTS)), default=1)
            size = len(text) * max(longest, 1)
        elif name == "join" and args:
            items = list(args[0])
            self.charge(len(items))
            size = sum(len(i) for i in items if isinstance(i, _TEXTS)) + len(text) * max(len(items) - 1, 0)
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
        if kind is int and result.bit_length() > self.limits.max_int_bits:
            raise SandboxError(f"an integer of {result.bit_length()} bits exceeds the limit of "
                               f"{self.limits.max_int_bits} bits (--max-int-bits)")
        if kind is range and len(result) > self.limits.max_collection:
            raise SandboxError(f"range of {len(result)} items exceeds the limit of "
                               f"{self.limits.max_collection} (--max-collection)")
        if kind in _TEXTS and len(result) > self.limits.max_string:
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
            if isinstance(left, _TEXTS):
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

    def _check_printf(self, fmt: Any, args: Any) -> None:
        limit = self.limits.max_string
        if isinstance(fmt, bytes):
            fmt = fmt.decode("latin-1")
        numbers = _numbers_in(fmt)
        values = args if isinstance(args, tuple) else (args,)
        estimate = len(fmt) + sum(self.text_estimate(v) for v in values)
        if estimate > limit:
            raise SandboxError(f"%-formatting would build a string of about {estimate} characters, "
                               f"over the limit of {limit} (--max-string-length)")
        if "*" in fmt:
            numbers += [v for v in values if type(v) is int]
        if any(n > limit for n in numbers):
            raise SandboxError(f"a %-format width over {limit} characters is not allowed "
                               "(--max-string-length)")

    # -- f-strings --------------------------------------------------------------------------

    def format(self, value: Any, conversion: int, spec: str) -> str:
        self.check_text_size(value)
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
        if any(n > limit for n in _numbers_in(spec)):
            raise SandboxError(f"a format width or precision over {limit} is not allowed "
                               "(--max-string-length)")


def _numbers_in(text: str) -> list[int]:
    """The runs of decimal digits in `text`, as numbers (widths and precisions of a format)."""
    import re   # only when an expression formats; `re` keeps the compiled pattern
    return [int(n) for n in re.findall(r"\d+", text)]


def undefined_name(name: str) -> NameError:
    """The NameError eval raises for a lone name no scope holds (Python's own wording)."""
    return NameError(f"name '{name}' is not defined", name=name)


def _no_store(name: str, value: Any) -> Any:   # pragma: no cover - never reached
    raise SandboxError("assignment is not available here")


def trusted(func: Callable[..., Any]) -> Callable[..., Any]:
    """Mark one of our own functions as callable from expressions."""
    if isinstance(func, MethodType):
        method = func
        func = lambda *args, **kwargs: method(*args, **kwargs)  # noqa: E731
        func.__name__ = func.__qualname__ = method.__name__
    if type(func) is FunctionType and "<locals>" in func.__qualname__:
        func.__qualname__ = func.__name__   # str() of it must not show where we define it
    func.xacro_callable = True   # type: ignore[attr-defined]
    return func


class _Unpacked:
    """`func`, called through Policy.call. When Python cannot unpack a call's arguments
    (`'a'.split(*1)`, `len(**'x')`, a keyword given twice), its message names the function
    called by its __qualname__ and __module__: this one answers with `func`'s, so the message
    is the reference's ("str.split() argument after * must be an iterable, not int")."""

    __slots__ = ("policy", "func")

    def __init__(self, policy: Policy, func: Any) -> None:
        self.policy = policy
        self.func = func

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self.policy.call(self.func, *args, **kwargs)

    def __getattr__(self, name: str) -> Any:
        if name == "__qualname__":
            return getattr(self.func, "__qualname__")
        raise AttributeError(name)

    def __str__(self) -> str:   # what Python names a function without a __qualname__ by
        return str(self.func)


# (a property set after the class is made: the class statement's own __module__ is a string)
_Unpacked.__module__ = property(lambda self: getattr(self.func, "__module__", None))  # type: ignore[assignment]


def _callable_name(func: Any) -> str:
    name = getattr(func, "__qualname__", None) or getattr(func, "__name__", None)
    return f"'{name}'" if isinstance(name, str) else f"a {type(func).__name__} object"


def sandbox_formatter(policy: Policy) -> Any:
    """A str.format whose field lookups ({0.x}, {0[k]}) follow the sandbox's rules."""
    import string   # only when an expression formats: it imports `re`

    class _SandboxFormatter(string.Formatter):
        def __init__(self, policy: Policy) -> None:
            self.policy = policy
            self.total = 0

        def get_field(self, field_name: str, args: Any, kwargs: Any) -> Any:
            first, rest = _field_name_split(field_name)
            obj = self.get_value(first, args, kwargs)
            for is_attr, key in rest:
                obj = self.policy.getattr(obj, key) if is_attr else obj[key]
            return obj, first

        def format_field(self, value: Any, format_spec: str) -> Any:
            self.policy.check_format_spec(format_spec)
            self.policy.check_text_size(value)
            text = super().format_field(value, format_spec)
            self.total += len(text)
            if self.total > self.policy.limits.max_string:
                raise SandboxError(f"str.format() would build more than {self.policy.limits.max_string} "
                                   "characters (--max-string-length)")
            return text

        def vformat(self, format_string: str, args: Any, kwargs: Any) -> str:
            outer, self.total = self.total, len(format_string)
            try:
                result = super().vformat(format_string, args, kwargs)
            finally:
                self.total = outer
            self.policy._check_result(result)
            return result

    return _SandboxFormatter(policy)


def _field_name_split(field_name: str) -> tuple[Any, Iterable[tuple[bool, Any]]]:
    import _string   # the C helper string.Formatter itself uses
    return _string.formatter_field_name_split(field_name)


@memoised(1)
def _plain_calls(_: None) -> frozenset[int]:
    """The callables for which Policy.call only calls and checks the result: math's builtin
    functions as exposed (not the bounded wrappers), abs and float."""
    exposed = _checked_math(None).values()
    return frozenset([id(v) for v in exposed
                      if type(v) is BuiltinMethodType and getattr(v, "__self__", None) is math]
                     + [id(abs), id(float)])


def checked_math() -> dict[str, Any]:
    """math's names, with the functions whose cost grows with their argument bounded (a new
    dict each call, for the caller to extend; the functions are made once per process)."""
    return dict(_checked_math(None))


@memoised(1)
def _checked_math(_: None) -> dict[str, Any]:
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

    def prod(iterable: Any, *, start: Any = 1) -> Any:
        items = list(iterable)
        if not all(type(i) in _NUMBERS for i in items + [start]):
            raise SandboxError("math.prod() takes only numbers in expressions")
        _check_bits(items + [start], "math.prod()")
        return math.prod(items, start=start)

    def lcm(*numbers: int) -> int:
        _check_bits(list(numbers), "math.lcm()")
        return math.lcm(*numbers)

    names["prod"] = trusted(prod)
    names["lcm"] = trusted(lcm)
    return names


_MATH_BITS = 1 << 16


def _check_bits(numbers: list, what: str) -> None:
    bits = sum(abs(n).bit_length() for n in numbers if type(n) is int)
    if bits > _MATH_BITS:
        raise SandboxError(f"{what} of numbers with {bits} bits in all is not allowed "
                           f"(the limit is {_MATH_BITS})")


@trusted
def checked_round(number: Any, ndigits: Any = None) -> Any:
    """round(), refusing digit counts whose power of ten alone would be enormous."""
    if type(ndigits) is int and abs(ndigits) > 5000:
        raise SandboxError(f"round() to {ndigits} digits is not allowed (at most 5000)")
    return round(number) if ndigits is None else round(number, ndigits)
