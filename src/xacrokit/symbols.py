"""Scopes of properties and macros: lookup through parent scopes, lazy evaluation, literal typing."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Iterator, NoReturn

from .errors import XacroError, fail
from .namespace import PENDING

_MISSING = object()


class Unevaluated:
    """A property value kept as text until first use (xacro's default lazy evaluation)."""

    __slots__ = ("text", "where", "leading")

    def __init__(self, text: str, where: Any = None) -> None:
        self.text = text
        self.where = where   # (defining element, attribute name), for messages
        # Host.leading_name(text) (with the text's plan), once a chain of properties has
        # asked (Scope._resolve_chain)
        self.leading: Any = _MISSING

    def position(self, span: Any = None) -> Any:
        if self.where is None:
            return None
        node, attribute = self.where
        from .locate import attribute_position   # positions are found only for messages
        return attribute_position(node, attribute, span)

    def __repr__(self) -> str:
        return f"Unevaluated({self.text!r})"


class Host:
    """What a scope needs from its processing context (duck-typed to keep the layering one way)."""

    def eval_text(self, text: str, scope: Scope) -> Any:   # pragma: no cover - interface
        raise NotImplementedError

    def warn(self, message: str) -> None:   # pragma: no cover - interface
        raise NotImplementedError

    watching: bool = False   # True when uses and definitions are reported (tracing, lint)

    def on_use(self, scope: Scope, key: str, value: Any) -> None:   # pragma: no cover
        raise NotImplementedError

    def on_define(self, scope: Scope, key: str, value: Any, where: Any) -> None:   # pragma: no cover
        raise NotImplementedError

    def leading_name(self, text: str) -> tuple[str | None, Any, Any]:   # pragma: no cover
        """(name, token, plan): the name eval_text(text) looks up before anything else (or
        None), the token holding it, and the text's plan for eval_planned."""
        raise NotImplementedError

    def eval_planned(self, text: str, plan: Any, scope: Scope) -> Any:   # pragma: no cover
        """eval_text(text, scope) with the plan leading_name gave (None: not at hand)."""
        raise NotImplementedError

    def passed_through(self, err: XacroError, token: Any) -> None:   # pragma: no cover
        """What eval_text does to an error raised by the lookup of its leading name."""
        raise NotImplementedError


class Scope(dict):
    """A table of names with a parent; the root is a plain dict of global symbols.

    Scopes are dicts so that Python's `eval` can use one directly as its globals: a name in
    `${}` is looked up through `__getitem__`, which walks the parent chain and evaluates lazy
    properties in the scope that defined them. Each scope carries its own `__builtins__` entry
    (an empty dict) so that no code evaluated with it can reach Python's builtins.
    """

    __slots__ = ("parent", "root", "host", "namespace", "resolving", "depth", "owners", "up",
                 "up_fills", "has_children")

    # Lookups stay O(1) however deep macros recurse (xacro's scoping is dynamic: a macro's scope
    # hangs below its caller's). Two shortcuts, both exact:
    #  - `owners` (shared by every scope of one host) counts the scopes that hold each name; a
    #    name no scope holds is looked up in the globals at once;
    #  - `up` skips ancestors that were empty when this scope was made. It stays valid while the
    #    host's `scope_fills` is unchanged: that counts the empty scopes with children that
    #    received a name since.

    def __init__(self, parent: Scope | dict | None = None, host: Host | None = None,
                 namespace: bool = False) -> None:
        if type(parent) is Scope and parent.owners is not None and (host is None or host is parent.host):
            # the usual case (a macro call's scope): what the general path below does for it
            host = self.host = parent.host
            dict.__setitem__(self, "__builtins__", dict.__getitem__(parent, "__builtins__"))
            self.parent = parent
            self.has_children = False
            parent.has_children = True
            self.root = parent.root
            self.depth = parent.depth + 1
            self.owners = parent.owners
            fills = self.up_fills = host.scope_fills
            self.up = parent if dict.__len__(parent) > 1 or parent.up_fills != fills else parent.up
            self.namespace = namespace
            self.resolving = {}
            return
        dict.__init__(self)
        # empty builtins, one dict per run: a document that reaches it changes only itself
        owner = host if host is not None else getattr(parent, "host", None)
        empty = getattr(owner, "empty_builtins", None)
        dict.__setitem__(self, "__builtins__", empty if empty is not None else {})
        if parent is None:
            parent = {}
        self.parent = parent
        self.has_children = False
        if isinstance(parent, Scope):
            parent.has_children = True
            self.root = parent.root
            self.host = host if host is not None else parent.host
            self.depth = parent.depth + 1
        else:
            self.root = parent
            self.host = host
            self.depth = 0
        host = self.host
        self.owners: dict[str, int] | None = getattr(host, "scope_owners", None)
        fills = host.scope_fills if self.owners is not None else -1
        self.up_fills = fills
        if not isinstance(parent, Scope) or self.owners is None:
            self.up = parent
        elif dict.__len__(parent) > 1 or parent.up_fills != fills:
            self.up = parent
        else:
            self.up = parent.up
        self.namespace = namespace
        self.resolving: dict[str, None] = {}

    # -- lookup ---------------------------------------------------------------------------

    def __getitem__(self, key: str) -> Any:
        owners = self.owners
        if owners is not None and key not in owners:
            value = self.root[key]
            return value if value is not PENDING else self.host.pending_global(key)
        fills = self.host.scope_fills if owners is not None else -2
        scope: Any = self
        get = dict.get
        while True:
            value = get(scope, key, _MISSING)
            if value is not _MISSING:
                if type(value) is Unevaluated:
                    return scope._resolve(key, value)
                if scope.host is not None and scope.host.watching:
                    scope.host.on_use(scope, key, value)
                return value
            scope = scope.up if scope.up_fills == fills else scope.parent
            if type(scope) is not Scope:
                value = scope[key]
                return value if value is not PENDING else self.host.pending_global(key)

    def _store(self, key: str, value: Any) -> None:
        """Every new name enters a scope here, so the lookup shortcuts stay exact."""
        owners = self.owners
        if owners is not None and not dict.__contains__(self, key):
            owners[key] = owners.get(key, 0) + 1
            if self.has_children and dict.__len__(self) == 1:
                self.host.scope_fills += 1
        dict.__setitem__(self, key, value)

    def lookup(self, key: str, default: Any = None) -> Any:
        try:
            return self[key]
        except KeyError:
            return default

    def __contains__(self, key: object) -> bool:
        if self.owners is not None and key not in self.owners:
            return key in self.root
        scope: Any = self
        while type(scope) is Scope:
            if dict.__contains__(scope, key):
                return True
            scope = scope.parent
        return key in scope

    def own(self, key: str) -> bool:
        return dict.__contains__(self, key)

    def _holder(self, key: str) -> tuple[Any, Any]:
        """The scope in which a lookup of `key` (__getitem__) finds it, and what it finds there,
        unresolved; (None, None) for a global or an unknown name. The same walk as
        __getitem__'s, which keeps its own copy: it is the hottest lookup of a run."""
        owners = self.owners
        if owners is not None and key not in owners:
            return None, None
        fills = self.host.scope_fills if owners is not None else -2
        scope: Any = self
        get = dict.get
        while True:
            value = get(scope, key, _MISSING)
            if value is not _MISSING:
                return scope, value
            scope = scope.up if scope.up_fills == fills else scope.parent
            if type(scope) is not Scope:
                return None, None

    def _resolve(self, key: str, lazy: Unevaluated) -> Any:
        if key in self.resolving:
            self._circular(key)
        host = self.host
        if host.property_depth >= host.options.max_property_depth:
            _too_deep(key, lazy, host)
        if host.property_depth >= CHAIN_DEPTH and not host.watching:
            return self._resolve_chain(key, lazy)
        host.property_depth += 1
        self.resolving[key] = None
        try:
            value = literal(host.eval_text(lazy.text, self))
        except XacroError as err:
            _note_property(err, key, lazy)
            raise
        finally:
            del self.resolving[key]
            host.property_depth -= 1
        dict.__setitem__(self, key, value)
        if host.watching:
            host.on_use(self, key, value)
        return value

    def _resolve_chain(self, key: str, lazy: Unevaluated) -> Any:
        """_resolve of a property deep in a chain, each property using the next one first
        (`p2 = ${p1 + 1}`, `p1 = ${p0 + 1}`), without recursion: the properties the chain goes
        through are found first, each marked as being resolved (and counted) as its evaluation
        would mark it, then evaluated from the far end on. Each one's evaluation then starts by
        looking up the next one's value, where recursion would have resolved it: nothing else
        happens before that lookup (interpolate.leading_name), so the values, the order of all
        that is seen and every error are those of recursion."""
        host = self.host
        limit = host.options.max_property_depth
        leading_name = host.leading_name
        levels: list[tuple[Scope, str, Unevaluated]] = []   # each one's leading is on its lazy
        scope = self
        while True:   # `key` passed _resolve's checks in `scope`
            host.property_depth += 1
            scope.resolving[key] = None
            levels.append((scope, key, lazy))
            leading = lazy.leading
            if leading is _MISSING:   # a pure function of the text, which never changes
                leading = lazy.leading = leading_name(lazy.text)
            name = leading[0]
            if name is None:
                break
            holder, value = scope._holder(name)
            if type(value) is not Unevaluated or name in holder.resolving or host.property_depth >= limit:
                break   # the lookup finds a value, or fails as _resolve would
            scope, key, lazy = holder, name, value
        value = None
        eval_planned = host.eval_planned
        for index in range(len(levels) - 1, -1, -1):
            scope, key, lazy = levels[index]
            try:
                value = literal(eval_planned(lazy.text, lazy.leading[2], scope))
            except BaseException as err:
                self._unwind_chain(err, levels, index)
                raise
            del scope.resolving[key]
            host.property_depth -= 1
            dict.__setitem__(scope, key, value)
        return value

    @staticmethod
    def _unwind_chain(err: BaseException, levels: list[tuple[Any, ...]], failed: int) -> None:
        """What the error of the chain's level `failed` meets on its way out through the levels
        that use it, as it would through their evaluations by recursion."""
        host = levels[0][0].host
        for index in range(failed, -1, -1):
            scope, key, lazy = levels[index]
            if isinstance(err, XacroError):
                if index < failed:   # it came out of the lookup of this level's leading name
                    host.passed_through(err, lazy.leading[1])
                _note_property(err, key, lazy)
            del scope.resolving[key]
            host.property_depth -= 1

    def _circular(self, key: str) -> NoReturn:
        chain = list(self.resolving)
        cycle = chain[chain.index(key):] + [key]
        notes = []
        for name in cycle[:-1]:
            value = dict.get(self, name)
            where = value.position() if type(value) is Unevaluated else None
            notes.append(f"'{name}' is defined at {where} as \"{getattr(value, 'text', value)}\""
                         if where else f"'{name}' is \"{getattr(value, 'text', value)}\"")
        first = dict.get(self, cycle[0])
        fail(f"circular variable definition: {' -> '.join(cycle)}",
             first.position() if type(first) is Unevaluated else None, notes=notes,
             hint='Consider disabling lazy evaluation via lazy_eval="false"')

    # -- definition -----------------------------------------------------------------------

    def define(self, key: str, value: Any, lazy: bool, where: Any = None) -> None:
        """Store a property as xacro does: literals typed now, other text evaluated on first use."""
        if key in self.root:
            self.host.warn(f"redefining global symbol: {key}")
        value = typed(value, where) if lazy else literal(value)
        self._store(key, value)
        if self.host is not None and self.host.watching:
            self.host.on_define(self, key, value, where)

    def define_typed(self, key: str, value: Any, where: Any) -> None:
        """define(key, text, lazy=True, where) of a text typed before: `value` is typed(text, where)."""
        if key in self.root:
            self.host.warn(f"redefining global symbol: {key}")
        self._store(key, value)
        if self.host is not None and self.host.watching:
            self.host.on_define(self, key, value, where)

    def __setitem__(self, key: str, value: Any) -> None:
        self.define(key, value, lazy=True)

    def set_raw(self, key: str, value: Any) -> None:
        """Store a value as is (macros, namespaces, blocks)."""
        self._store(key, value)

    def remove(self, key: str) -> None:
        """Remove `key` from this scope and every enclosing one (not from the globals)."""
        scope: Any = self
        while type(scope) is Scope:
            if dict.pop(scope, key, _MISSING) is not _MISSING and scope.owners is not None:
                scope.owners[key] -= 1
                if not scope.owners[key]:
                    del scope.owners[key]
            scope = scope.parent
        if key in self.root:
            self.host.warn(f"Cannot remove global symbol: {key}")

    def top(self) -> Scope:
        """The outermost scope below the globals (the document's own top level)."""
        scope = self
        while type(scope.parent) is Scope:
            scope = scope.parent
        return scope

    def names(self) -> Iterator[str]:
        """Every name visible from here, innermost first (for did-you-mean hints)."""
        scope: Any = self
        seen: set[str] = set()
        while True:
            for key in dict.keys(scope):
                if key not in seen and not key.startswith("__"):
                    seen.add(key)
                    yield key
            if type(scope) is not Scope:
                return
            scope = scope.parent

    def xacro_attribute(self, name: str) -> Any:
        """`ns.name` from `${}`: include namespaces read their names; other scopes are opaque."""
        if not self.namespace:
            raise AttributeError(f"'Table' object has no attribute '{name}'")
        try:
            return self[name]
        except KeyError:
            raise NameError(f"name '{name}' is not defined") from None

    def own_items(self) -> list[tuple[str, Any]]:
        return [(k, v) for k, v in dict.items(self) if k != "__builtins__"]

    def __repr__(self) -> str:
        return f"Scope({dict(self.own_items())!r})"

    __str__ = __repr__

    def __bool__(self) -> bool:
        return True

    # dict's C methods would bypass lookups; keep the few that make sense for users.
    def get(self, key: str, default: Any = None) -> Any:   # type: ignore[override]
        return self.lookup(key, default)


# A chain of lazy properties is resolved by recursion this deep, and from there on by
# Scope._resolve_chain: no deeper stack, whatever the chain's length.
CHAIN_DEPTH = 64


def _too_deep(key: str, lazy: Unevaluated, host: Any) -> NoReturn:
    fail(f"properties refer to each other more than {host.options.max_property_depth} deep "
         f"(evaluating '{key}')", lazy.position(), hint="raise the limit with --max-property-depth N")


def _note_property(err: XacroError, key: str, lazy: Unevaluated) -> None:
    """What an error met while evaluating lazy property `key` gets on its way out: the
    property's place if it has none, else a note (for each property it passes through)."""
    if err.pos is None and lazy.where is not None:
        err.pos = lazy.position(err.span)
        err.notes.append(f"while evaluating property '{key}'")
        err.via_property = True
    elif err.via_property:
        err.notes.append(f"while evaluating property '{key}'")


def typed(text: str, where: Any) -> Any:
    """What define(..., lazy=True) stores for a text: its literal, or the text kept Unevaluated.
    A pure function of the text (an Unevaluated's text and place never change; it only caches
    what is derived from them), so a parsed tag keeps it."""
    value = literal(text)
    return Unevaluated(value, where) if isinstance(value, str) else value


_SPACES = " \t\n\v\f\r"   # the ASCII whitespace int() and float() skip around a number
_INT_CHARS = "0123456789+-"
_FLOAT_CHARS = "0123456789+-.eE"
_FLOAT_WORDS = frozenset(sign + word for sign in ("", "+", "-") for word in ("inf", "infinity", "nan"))


def literal(value: Any) -> Any:
    """Type a property value as xacro 2.1.1 does on assignment.

    `'quoted'` loses its quotes; text containing `_` stays text (Python would read `1_000` as a
    number); otherwise int, then float, then the booleans true/True/false/False.
    """
    if not isinstance(value, str):
        return value
    if len(value) >= 2 and value[0] == "'" and value[-1] == "'":
        return value[1:-1]
    if "_" in value:
        return value
    if not value.isascii():   # int() and float() read other digits and spaces too
        try:
            return int(value)
        except ValueError:
            pass
        try:
            return float(value)
        except ValueError:
            pass
    else:
        # Only the conversion that can succeed is tried: a failed one raises, which costs more
        # than the rest of this function, and most values are names, ${} or vectors.
        word = value.strip(_SPACES)
        if not word:
            return value
        if not word.strip(_INT_CHARS):
            try:
                return int(value)
            except ValueError:
                pass
        if not word.strip(_FLOAT_CHARS) or word.lower() in _FLOAT_WORDS:
            try:
                return float(value)
            except ValueError:
                pass
    if value == "true" or value == "True":
        return True
    if value == "false" or value == "False":
        return False
    return value


def boolean(value: Any, condition: Any) -> bool:
    """The truth of an evaluated condition: true/True/false/False, an integer, or any non-text value."""
    if isinstance(value, str):
        if value == "true" or value == "True":
            return True
        if value == "false" or value == "False":
            return False
        try:
            return bool(int(value))
        except ValueError:
            pass
    else:
        try:
            return bool(value)
        except Exception:
            pass
    fail(f'Xacro conditional "{condition}" evaluated to "{value}", which is not a boolean expression.',
         hint="use true/false, 1/0, or an expression such as ${x > 0}")


if TYPE_CHECKING:
    MacroLookup = Callable[[str], Any]
