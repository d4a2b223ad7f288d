"""The names every `${}` expression sees: python.*, math.*, xacro.* and the reference's global aliases."""

from __future__ import annotations

import builtins
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

from .errors import fail
from .memo import memoised
from .sandbox import SandboxError, checked_math, checked_round, trusted
from .yamlio import YamlDict

# Exposed directly for years by xacro, and also inside `python.`.
DIRECT_BUILTINS = ("list", "dict", "map", "len", "str", "float", "int", "bool", "True", "False",
                   "min", "max", "round")
# Only in `python.` (plus sorted and range, which are also global but deprecated there).
PYTHON_BUILTINS = DIRECT_BUILTINS + (
    "abs", "all", "any", "complex", "divmod", "enumerate", "filter", "frozenset", "hash",
    "isinstance", "issubclass", "ord", "repr", "reversed", "slice", "set", "sum", "tuple", "type",
    "vars", "zip")
DEPRECATED_MESSAGE = "Using {name}() directly is deprecated. Use {ns}.{name}() instead."


class Namespace(dict):
    """A fixed set of names read with dots (`math.pi`); a missing one is a NameError, as in xacro."""

    def xacro_attribute(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise NameError(f"name '{name}' is not defined") from None

    def __repr__(self) -> str:
        return f"<namespace with {len(self)} names>"


class TracedNamespace(Namespace):
    """A Namespace whose names are logged as they are read, as the reference logs `use pi` for
    `math.pi` at --verbosity 3 and 4 (a run that traces makes its namespaces of this kind)."""

    def __init__(self, names: dict[str, Any], host: Host) -> None:
        super().__init__(names)
        self.host = host

    def xacro_attribute(self, name: str) -> Any:
        value = Namespace.xacro_attribute(self, name)
        self.host.trace_global("use", name, value)
        return value


if TYPE_CHECKING:
    from typing import Protocol

    class Host(Protocol):
        """What the xacro.* functions need from the processing context."""

        args: dict[str, str]
        max_collection: int
        tracing: bool

        def warn(self, message: str) -> None: ...
        def trace_global(self, action: str, key: str, value: Any) -> None: ...
        def arg_value(self, name: str) -> str: ...
        def user_message(self, severity: str, parts: tuple[Any, ...], location: bool) -> None: ...
        def text(self, value: Any) -> str: ...
        def print_location(self) -> None: ...
        def load_yaml(self, filename: str) -> Any: ...
        def abs_filename(self, spec: str) -> str: ...

def tokenize(text: str, sep: str = ",; ", skip_empty: bool = True) -> list[str]:
    """Split text at any of the separator characters (xacro.tokenize)."""
    # each separator character stands for itself (a class built from raw user text could be
    # made to backtrack without end)
    import re   # only when a document tokenizes
    parts = re.split("[" + "".join(re.escape(c) for c in sep) + "]", text) if sep else [text]
    return [p for p in parts if p] if skip_empty else parts


_TOKENIZE = trusted(tokenize)
# the warnings of the deprecated direct names, written once
_DEPRECATED = {name: DEPRECATED_MESSAGE.format(name=name, ns=ns) for name, ns in (
    ("sorted", "python"), ("range", "python"), ("load_yaml", "xacro"), ("abs_filename", "xacro"),
    ("dotify", "xacro"))}


# The names whose values each run makes for itself: its own namespaces, and functions bound to
# its context. A run's globals start with PENDING for them, and they are made together the
# first time a document names one (most documents never do, and making them is a good part of
# a small run's fixed cost): symbols.Scope asks its host then (Context.pending_global).
RUN_NAMES = ("python", "math", "xacro", "sorted", "range", "load_yaml", "abs_filename", "dotify")


class _Pending:
    """The value of a run's own global name until it is made."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "<made when first used>"


PENDING = _Pending()


@memoised(1)
def _shared(_: None) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any], frozenset[int]]:
    """What every run's globals hold alike, made once per process: the builtins of python.*,
    math's checked names, the globals every run starts with, and the identities of the
    callables among them."""
    python = {name: getattr(builtins, name) for name in PYTHON_BUILTINS}
    direct = {name: getattr(builtins, name) for name in DIRECT_BUILTINS}
    python["round"] = direct["round"] = checked_round
    math_names = checked_math()
    # python.sorted and xacro.dotify are added per run, but are these same objects
    ids = frozenset(id(v) for v in (*python.values(), *direct.values(), *math_names.values(),
                                    sorted, YamlDict) if callable(v))
    start = {**direct, **math_names, **dict.fromkeys(RUN_NAMES, PENDING)}
    return python, math_names, start, ids


def run_globals() -> dict[str, Any]:
    """A fresh dict of global symbols for one run, its own names PENDING (see make_run_names)."""
    return _shared(None)[2].copy()


def shared_callables() -> frozenset[int]:
    """The identities of the callables a run's globals hold before its own names are made."""
    return _shared(None)[3]


def make_run_names(symbols: dict[str, Any], host: Host) -> frozenset[int]:
    """Put a run's own names (RUN_NAMES, bound to `host`) into its globals; the identities of
    the callables made for them.

    The functions reach the context only through `host` (the context passes a weak proxy of
    itself, so that it and everything it holds are freed as soon as the run's result is).
    """
    own, made = _run_symbols(host)
    symbols.update(own)
    return frozenset(map(id, made))


def _run_symbols(host: Host) -> tuple[dict[str, Any], list[Callable[..., Any]]]:
    """The RUN_NAMES of one run (its python.*, math.* and xacro.* namespaces, and the
    deprecated direct names, which warn through `host`), and the functions made for it."""
    shared_python, shared_math = _shared(None)[:2]

    def deprecated(func: Callable[..., Any], name: str, ns: str) -> Callable[..., Any]:
        message = _DEPRECATED[name]

        def wrapper(*args: Any, **kwargs: Any) -> Any:
            host.warn(message)
            return func(*args, **kwargs)
        return ours(wrapper)

    def checked_range(*args: int) -> range:
        span = range(*args)
        if len(span) > host.max_collection:
            raise SandboxError(f"range of {len(span)} items exceeds the limit of "
                               f"{host.max_collection} (--max-collection)")
        return span

    def namespace(names: dict[str, Any]) -> Namespace:
        return TracedNamespace(names, host) if host.tracing else Namespace(names)

    python = namespace(shared_python)
    python["range"] = ours(checked_range)
    python["sorted"] = sorted
    symbols: dict[str, Any] = {"python": python, "math": namespace(shared_math)}
    symbols["sorted"] = deprecated(sorted, "sorted", "python")
    symbols["sorted"].xacro_key_caller = True   # it calls key= itself: the sandbox guards that
    symbols["range"] = deprecated(checked_range, "range", "python")

    def message_function(severity: str, location_default: bool) -> Callable[..., str]:
        def emit(*args: Any, print_location: bool = location_default, **kwargs: Any) -> str:
            if not args:
                raise TypeError(f"{severity}() missing 1 required positional argument: 'msg'")
            host.user_message(severity, args, print_location)
            return ""
        return ours(emit)

    def print_location() -> str:
        host.print_location()
        return ""

    def fatal(*args: Any) -> None:
        fail(" ".join(host.text(a) for a in args))

    def arg(name: str) -> str:
        return host.arg_value(name)

    def load_yaml(filename: Any) -> Any:
        return host.load_yaml(filename)

    def abs_filename(spec: Any) -> str:
        return host.abs_filename(spec)

    xacro = namespace(dict(
        load_yaml=ours(load_yaml), abs_filename=ours(abs_filename), dotify=YamlDict,
        arg=ours(arg), message=message_function("message", False),
        warning=message_function("warning", True), error=message_function("error", True),
        print_location=ours(print_location), fatal=ours(fatal), tokenize=_TOKENIZE))
    symbols["xacro"] = xacro
    for name in ("load_yaml", "abs_filename", "dotify"):
        symbols[name] = deprecated(xacro[name], name, "xacro")
    made = [python["range"], symbols["sorted"], symbols["range"], *xacro.values(),
            symbols["load_yaml"], symbols["abs_filename"], symbols["dotify"]]
    return symbols, made   # all of them are callable


def ours(func: Callable[..., Any]) -> Callable[..., Any]:
    """sandbox.trusted for the functions made above, each run: all of them are plain nested
    functions, so its checks are known (the name without '<locals>', the mark)."""
    func.__qualname__ = func.__name__
    func.xacro_callable = True   # type: ignore[attr-defined]
    return func


def exposed_callables(symbols: dict[str, Any]) -> frozenset[int]:
    """Identities of every callable the globals expose (the sandbox may call exactly these)."""
    found: set[int] = set()
    for value in symbols.values():
        if isinstance(value, Namespace):
            found.update(id(v) for v in value.values() if callable(v))
        elif callable(value):
            found.add(id(value))
    return frozenset(found)
