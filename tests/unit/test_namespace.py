"""Unit tests for xacrokit.namespace: the global names of `${}` (python.*, math.*, xacro.*)."""

from __future__ import annotations

import builtins
import math
from typing import Any

import pytest

from xacrokit.errors import XacroError
from xacrokit.sandbox import SandboxError
from xacrokit.namespace import (DIRECT_BUILTINS, PENDING, PYTHON_BUILTINS, RUN_NAMES, Namespace,
                                exposed_callables, make_run_names, run_globals, shared_callables,
                                tokenize)
from xacrokit.yamlio import YamlDict

MATH_NAMES = {name for name in vars(math) if not name.startswith("_")}
# The xacro namespace of xacro 2.1.1: yaml/file helpers, arg, the message functions, fatal, tokenize.
XACRO_NAMES = {"load_yaml", "abs_filename", "dotify", "arg", "message", "warning", "error",
               "print_location", "fatal", "tokenize"}


def globals_and_callables(host: Any) -> tuple[dict[str, Any], frozenset[int]]:
    """Every global symbol of a run, its own names made at once (as the first use of one
    makes them), and the identities of the callables the run lists for the sandbox."""
    symbols = run_globals()
    return symbols, shared_callables() | make_run_names(symbols, host)


class FakeHost:
    """Records what the xacro.* functions ask of the processing context."""

    def __init__(self) -> None:
        self.args = {"side": "left"}
        self.max_collection = 100
        self.warnings: list[str] = []
        self.messages: list[tuple[str, tuple[Any, ...], bool]] = []
        self.locations = 0
        self.yaml_files: list[str] = []
        self.tracing = False
        self.traced: list[tuple[str, str, Any]] = []

    def warn(self, message: str) -> None:
        self.warnings.append(message)

    def trace_global(self, action: str, key: str, value: Any) -> None:
        self.traced.append((action, key, value))

    def text(self, value: Any) -> str:
        return value if isinstance(value, str) else str(value)

    def arg_value(self, name: str) -> str:
        if name not in self.args:
            raise XacroError(f"Undefined substitution argument {name}")
        return self.args[name]

    def user_message(self, severity: str, parts: tuple[Any, ...], location: bool) -> None:
        self.messages.append((severity, parts, location))

    def print_location(self) -> None:
        self.locations += 1

    def load_yaml(self, filename: str) -> Any:
        self.yaml_files.append(filename)
        return YamlDict({"loaded": filename})

    def abs_filename(self, spec: str) -> str:
        return "/base/" + spec


@pytest.fixture
def host() -> FakeHost:
    return FakeHost()


@pytest.fixture
def symbols(host: FakeHost) -> dict[str, Any]:
    return globals_and_callables(host)[0]


# -- contents -------------------------------------------------------------------------------

def test_top_level_names(symbols: dict[str, Any]) -> None:
    """Exactly the reference's globals: direct builtins, deprecated aliases, math, namespaces."""
    expected = (set(DIRECT_BUILTINS) | MATH_NAMES
                | {"sorted", "range", "python", "math", "xacro", "load_yaml", "abs_filename", "dotify"})
    assert set(symbols) == expected


@pytest.mark.parametrize("name", ["list", "dict", "map", "len", "str", "float", "int", "bool",
                                  "min", "max"])
def test_direct_builtins_are_the_python_ones(symbols: dict[str, Any], name: str) -> None:
    """The builtins xacro exposed for years are the real functions (no warning wrapper)."""
    assert symbols[name] is getattr(builtins, name)


def test_true_false(symbols: dict[str, Any]) -> None:
    """True and False are global names."""
    assert symbols["True"] is True and symbols["False"] is False


def test_no_dangerous_builtins(symbols: dict[str, Any]) -> None:
    """open, eval, exec, __import__, getattr are not global names."""
    for name in ("open", "eval", "exec", "__import__", "getattr", "compile", "globals"):
        assert name not in symbols
        assert name not in symbols["python"]


def test_python_namespace(symbols: dict[str, Any]) -> None:
    """python.* has the listed builtins plus sorted and range."""
    python = symbols["python"]
    assert isinstance(python, Namespace)
    assert set(python) == set(PYTHON_BUILTINS) | {"sorted", "range"}
    assert python["abs"] is abs and python["zip"] is zip and python["sorted"] is sorted


def test_math_namespace_and_direct_math(symbols: dict[str, Any]) -> None:
    """math.* has the math module's public names, also available directly (no deprecation)."""
    assert set(symbols["math"]) == MATH_NAMES
    assert symbols["math"]["pi"] == math.pi
    assert symbols["sqrt"] is math.sqrt
    assert symbols["math"]["radians"] is math.radians


def test_xacro_namespace_names(symbols: dict[str, Any]) -> None:
    """xacro.* has the reference's helpers."""
    assert isinstance(symbols["xacro"], Namespace)
    assert set(symbols["xacro"]) == XACRO_NAMES


def test_each_call_builds_fresh_globals(host: FakeHost) -> None:
    """Globals are per context: two builds share no namespace objects."""
    first, second = globals_and_callables(host)[0], globals_and_callables(host)[0]
    assert first is not second
    assert first["python"] is not second["python"]
    first["python"]["extra"] = 1
    assert "extra" not in second["python"]


# -- deprecated aliases ----------------------------------------------------------------------

def test_python_sorted_does_not_warn(symbols: dict[str, Any], host: FakeHost) -> None:
    """python.sorted is the plain function."""
    assert symbols["python"]["sorted"]([3, 1, 2]) == [1, 2, 3]
    assert host.warnings == []


@pytest.mark.parametrize("name, args, expected", [
    ("sorted", ([3, 1, 2],), [1, 2, 3]),
    ("range", (3,), range(3)),
])
def test_deprecated_python_aliases_warn(symbols: dict[str, Any], host: FakeHost, name: str,
                                        args: tuple, expected: Any) -> None:
    """sorted() and range() used directly work but warn to use python.*."""
    assert symbols[name](*args) == expected
    assert host.warnings == [f"Using {name}() directly is deprecated. Use python.{name}() instead."]


def test_deprecated_xacro_aliases_warn(symbols: dict[str, Any], host: FakeHost) -> None:
    """load_yaml, abs_filename and dotify used directly warn to use xacro.*."""
    assert symbols["load_yaml"]("a.yaml").loaded == "a.yaml"
    assert symbols["abs_filename"]("m.stl") == "/base/m.stl"
    assert symbols["dotify"]({"a": {"b": 1}}).a.b == 1
    assert host.warnings == [
        f"Using {name}() directly is deprecated. Use xacro.{name}() instead."
        for name in ("load_yaml", "abs_filename", "dotify")]
    assert host.yaml_files == ["a.yaml"]


def test_xacro_helpers_do_not_warn(symbols: dict[str, Any], host: FakeHost) -> None:
    """The namespaced helpers call the host without a warning."""
    xacro = symbols["xacro"]
    assert xacro["load_yaml"]("b.yaml").loaded == "b.yaml"
    assert xacro["abs_filename"]("x") == "/base/x"
    assert xacro["dotify"]({"k": 2}).k == 2
    assert host.warnings == []


# -- range limit ----------------------------------------------------------------------------

def test_range_is_bounded(symbols: dict[str, Any]) -> None:
    """python.range refuses more items than max_collection; up to the limit is fine."""
    assert len(symbols["python"]["range"](100)) == 100
    assert list(symbols["python"]["range"](2, 8, 3)) == [2, 5]
    with pytest.raises(SandboxError, match="exceeds the limit of 100"):
        symbols["python"]["range"](101)


# -- xacro.* functions ----------------------------------------------------------------------

def test_xacro_arg(symbols: dict[str, Any]) -> None:
    """xacro.arg reads an arg through the host."""
    assert symbols["xacro"]["arg"]("side") == "left"
    with pytest.raises(XacroError, match="Undefined substitution argument nope"):
        symbols["xacro"]["arg"]("nope")


@pytest.mark.parametrize("severity, location", [("message", False), ("warning", True),
                                                ("error", True)])
def test_message_functions(symbols: dict[str, Any], host: FakeHost, severity: str,
                           location: bool) -> None:
    """message/warning/error pass their parts to the host and return ''; only message has no location."""
    assert symbols["xacro"][severity]("a", 1) == ""
    assert host.messages == [(severity, ("a", 1), location)]


def test_message_print_location_override(symbols: dict[str, Any], host: FakeHost) -> None:
    """print_location= overrides the default; other keyword arguments are ignored."""
    symbols["xacro"]["warning"]("w", print_location=False, color="red")
    symbols["xacro"]["message"]("m", print_location=True)
    assert host.messages == [("warning", ("w",), False), ("message", ("m",), True)]


def test_message_without_text_is_a_type_error(symbols: dict[str, Any]) -> None:
    """A message function needs at least one argument."""
    with pytest.raises(TypeError, match="missing 1 required positional argument"):
        symbols["xacro"]["message"]()


def test_print_location(symbols: dict[str, Any], host: FakeHost) -> None:
    """xacro.print_location asks the host and returns ''."""
    assert symbols["xacro"]["print_location"]() == ""
    assert host.locations == 1


def test_fatal_raises_joined_message(symbols: dict[str, Any]) -> None:
    """xacro.fatal raises an error with its arguments joined by spaces."""
    with pytest.raises(XacroError) as info:
        symbols["xacro"]["fatal"]("bad value", 3)
    assert info.value.message == "bad value 3"


def test_xacro_callables_are_trusted(symbols: dict[str, Any]) -> None:
    """Our own functions are marked as callable from the sandbox."""
    for name in ("arg", "message", "fatal", "tokenize", "load_yaml", "abs_filename"):
        assert getattr(symbols["xacro"][name], "xacro_callable", False) is True
    assert getattr(symbols["sorted"], "xacro_callable", False) is True


def test_exposed_callables(symbols: dict[str, Any]) -> None:
    """Every callable at top level and inside the namespaces is listed by identity."""
    ids = exposed_callables(symbols)
    assert id(len) in ids
    assert id(math.sqrt) in ids
    assert id(symbols["python"]["zip"]) in ids
    assert id(symbols["xacro"]["fatal"]) in ids
    assert id(symbols["sorted"]) in ids
    assert id(symbols["python"]) not in ids
    assert id(math.pi) not in ids


# -- tokenize --------------------------------------------------------------------------------

@pytest.mark.parametrize("text, kwargs, expected", [
    ("a,b;c d", {}, ["a", "b", "c", "d"]),
    ("a, b;;c", {}, ["a", "b", "c"]),
    ("a,,b", {"skip_empty": False}, ["a", "", "b"]),
    ("a|b c", {"sep": "|"}, ["a", "b c"]),
    ("", {}, []),
    ("", {"skip_empty": False}, [""]),
])
def test_tokenize(text: str, kwargs: dict, expected: list[str]) -> None:
    """xacro.tokenize splits at any separator character, dropping empty parts by default."""
    assert tokenize(text, **kwargs) == expected


# -- Namespace ------------------------------------------------------------------------------

def test_namespace_attribute_access() -> None:
    """Names are read with xacro_attribute (ns.name in `${}`)."""
    ns = Namespace({"pi": 3.14})
    assert ns.xacro_attribute("pi") == 3.14


def test_namespace_missing_name_is_name_error() -> None:
    """A missing name is a NameError naming it, as xacro reports it."""
    with pytest.raises(NameError) as info:
        Namespace({"pi": 3.14}).xacro_attribute("tau")
    assert str(info.value) == "name 'tau' is not defined"


def test_namespace_repr_hides_contents() -> None:
    """repr shows only the size (it may be printed in messages)."""
    assert repr(Namespace({"a": 1, "b": 2})) == "<namespace with 2 names>"


def test_round_is_bounded_but_rounds_like_python(symbols: dict[str, Any]) -> None:
    """round() is the only direct builtin wrapped: its digit count is bounded (10**N is built)."""
    rounded = symbols["round"]
    assert symbols["python"]["round"] is rounded
    assert rounded(2.675, 2) == round(2.675, 2)
    assert rounded(1234, -2) == 1200
    assert rounded(2.5) == 2 and type(rounded(2.5)) is int
    with pytest.raises(SandboxError):
        rounded(5, -10**9)


def test_the_callables_listed_with_the_globals_are_exactly_those_exposed(host: FakeHost) -> None:
    """The run lists its callables without walking its globals: the same set."""
    symbols, ids = globals_and_callables(host)
    assert ids == exposed_callables(symbols)


def test_shared_globals_are_copied_into_each_run(host: FakeHost) -> None:
    """The builtins and math names are made once, but each run's namespaces are its own."""
    first, second = globals_and_callables(host)[0], globals_and_callables(host)[0]
    first["math"]["extra"] = 1
    first["extra"] = 1
    assert "extra" not in second["math"] and "extra" not in second
    assert first["math"]["factorial"] is second["math"]["factorial"]


# -- a run's own names, made when first used --------------------------------------------------

def test_a_runs_own_names_are_pending_until_made(host: FakeHost) -> None:
    """A fresh run's globals hold every name, its own ones PENDING; the others are real."""
    symbols = run_globals()
    assert set(symbols) == set(globals_and_callables(host)[0])
    assert {name for name, value in symbols.items() if value is PENDING} == set(RUN_NAMES)
    assert symbols["sqrt"] is math.sqrt and symbols["len"] is len


def test_making_a_runs_own_names_fills_every_pending_one(host: FakeHost) -> None:
    """make_run_names replaces every PENDING value and names the callables it made: with the
    shared ones, exactly the callables the globals then expose."""
    symbols = run_globals()
    made = make_run_names(symbols, host)
    assert PENDING not in symbols.values()
    assert shared_callables() | made == exposed_callables(symbols)
    assert symbols["xacro"]["arg"]("side") == "left"


def test_the_shared_callables_are_only_those_of_the_names_every_run_starts_with() -> None:
    """Before its own names are made, a run may call only what its globals already expose."""
    symbols = run_globals()
    started = exposed_callables({k: v for k, v in symbols.items() if v is not PENDING})
    assert started <= shared_callables()
    assert id(symbols["sqrt"]) in shared_callables()


def test_each_runs_globals_are_a_fresh_dict() -> None:
    first, second = run_globals(), run_globals()
    first["extra"] = 1
    assert first is not second and "extra" not in second


def test_a_tracing_run_logs_the_names_its_namespaces_give() -> None:
    """--verbosity 3 and 4: the reference logs `use pi` for `math.pi` (and so for python.* and
    xacro.*); a run that does not trace makes plain namespaces, which log nothing."""
    from xacrokit.namespace import TracedNamespace
    host = FakeHost()
    host.tracing = True
    symbols, _ = globals_and_callables(host)
    assert all(type(symbols[ns]) is TracedNamespace for ns in ("python", "math", "xacro"))
    assert symbols["math"].xacro_attribute("pi") == math.pi
    assert symbols["python"].xacro_attribute("abs") is abs
    load = symbols["xacro"].xacro_attribute("load_yaml")
    assert host.traced == [("use", "pi", math.pi), ("use", "abs", abs), ("use", "load_yaml", load)]
    with pytest.raises(NameError):
        symbols["math"].xacro_attribute("nothing")
    assert len(host.traced) == 3
    quiet = FakeHost()
    plain, _ = globals_and_callables(quiet)
    assert all(type(plain[ns]) is Namespace for ns in ("python", "math", "xacro"))
    plain["math"].xacro_attribute("pi")
    assert quiet.traced == []
