"""Substitution args `$(…)`: arg, env, optenv, find, dirname, cwd and eval, with roslaunch's rules."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any

from .errors import XacroError, fail
from .expressions import ExpressionError, compile_expression
from .memo import memoised
from .sandbox import Policy, SandboxError, checked_math, trusted

VALID_COMMANDS = ["find", "env", "optenv", "dirname", "arg"]
_FIRST_PASS = ("env", "optenv", "dirname", "arg", "find")
_SECOND_PASS = ("find",)


if TYPE_CHECKING:
    from typing import Protocol

    class Host(Protocol):
        """What substitution needs from the processing context."""

        policy: Policy
        args: dict[str, str]

        def arg_value(self, name: str) -> str: ...
        def note_arg(self, name: str) -> None: ...
        def getenv(self, name: str, required: bool = False) -> str | None: ...
        def find_package(self, name: str) -> str: ...
        def current_dirname(self) -> str: ...
        def cwd(self) -> str: ...
        def eval_builtins(self) -> dict[str, Any]: ...
        def expression_warnings(self, compiled: Any, written: str | None) -> None: ...


def substitute(text: str, host: Host) -> str:
    """Resolve one `$(…)` token (the whole token text, with `$(` and `)`)."""
    if text == "$(cwd)":
        return host.cwd()
    if text.startswith("$(eval ") and text.endswith(")"):
        return evaluate(text[7:-1], host)
    found = _commands(text)
    if len(found) == 1 and found[0][1] == text:   # the usual token: one command, nothing around it
        command_text, _, words = found[0]
        command = _COMMANDS.get(words[0]) if words else None
        if command is not None:   # what the first pass makes of it, without replacing it in the text
            value = command(host, command_text, words[1:])
            return _resolve(value, host, _SECOND_PASS) if "$(" in value else value
    resolved = _resolve(text, host, _FIRST_PASS)
    # A second pass for `find`, so arg values that contain $(find pkg) resolve too (text
    # without a `$(` has nothing for it to do, or to refuse).
    return _resolve(resolved, host, _SECOND_PASS) if "$(" in resolved else resolved


def _resolve(text: str, host: Host, commands: tuple[str, ...]) -> str:
    resolved = text
    for command_text, written, words in _commands(text):
        if not words or words[0] not in VALID_COMMANDS:
            fail(f"Unknown substitution command [{command_text}]. Valid commands are {VALID_COMMANDS}",
                 hint="use one of $(arg NAME), $(find PKG), $(env VAR), $(optenv VAR DEFAULT), "
                      "$(dirname), $(cwd) or $(eval EXPR)")
        command = words[0]
        if command in commands:
            value = _COMMANDS[command](host, command_text, words[1:])
            resolved = resolved.replace(written, value)
    return resolved


@memoised(4096)
def _commands(text: str) -> tuple[tuple[str, str, tuple[str, ...]], ...]:
    """Each `$(…)` of `text` (collect): its contents, as written, and its words. A pure function
    of the text, kept: the same texts are substituted at every run. (collect's errors are
    raised, not kept, so they come at every call, before anything is substituted.)"""
    return tuple([(inner, f"$({inner})", tuple([w for w in inner.split(" ") if w])) for inner in collect(text)])


def _arg(host: Host, text: str, args: tuple[str, ...]) -> str:
    if not args:
        fail(f"$(arg var) must specify a variable name [{text}]")
    if len(args) > 1:
        fail(f"$(arg var) may only specify one arg [{text}]")
    return host.arg_value(args[0])


def _env(host: Host, text: str, args: tuple[str, ...]) -> str:
    if len(args) != 1:
        fail(f"$(env var) command only accepts one argument [{text}]")
    value = host.getenv(args[0], required=True)
    if value is None:
        fail(f"environment variable '{args[0]}' is not set",
             hint=f"set {args[0]} or use $(optenv {args[0]} DEFAULT)")
    return value


def _optenv(host: Host, text: str, args: tuple[str, ...]) -> str:
    if not args:
        fail(f"$(optenv var) must specify an environment variable [{text}]")
    value = host.getenv(args[0])
    return value if value is not None else " ".join(args[1:])


def _find(host: Host, text: str, args: tuple[str, ...]) -> str:
    if len(args) != 1:
        fail(f"$(find pkg) accepts exactly one argument [{text}]")
    return host.find_package(args[0])


def _dirname(host: Host, text: str, args: tuple[str, ...]) -> str:
    return host.current_dirname()


_COMMANDS = {"arg": _arg, "env": _env, "optenv": _optenv, "find": _find, "dirname": _dirname}


def collect(text: str) -> list[str]:
    """The contents of every `$(…)` in `text` (roslaunch's state machine; no escapes, no nesting).

    roslaunch reads character by character; only between a `$(` and the next `)` can anything
    be wrong (a `$` or a `(` there), so the pieces are found with str.find instead.
    """
    found: list[str] = []
    at = text.find("$(")
    while at >= 0:
        close = text.find(")", at + 2)
        inner = text[at + 2:] if close < 0 else text[at + 2:close]
        dollar, paren = inner.find("$"), inner.find("(")
        if dollar >= 0 and (paren < 0 or dollar < paren):
            fail(f'Dollar signs "$" cannot be inside of substitution args [{text}]')
        if paren >= 0:
            fail(f'Invalid left parenthesis "(" in substitution args [{text}]')
        if close < 0:
            break
        if inner:
            found.append(inner)
        at = text.find("$(", close + 1)
    return found


def auto_value(value: str) -> Any:
    """roslaunch's 'auto' typing of an arg value: float if it has a '.', else int, else bool, else text."""
    try:
        return float(value) if "." in value else int(value)
    except ValueError:
        pass
    lowered = value.lower()
    if lowered == "true" or lowered == "false":
        return lowered.strip() == "true"
    return value


class _EvalNames(dict):
    """Names for `$(eval)`: its functions first, then the args by bare name."""

    __slots__ = ("host",)

    def __init__(self, functions: dict[str, Any], host: Host) -> None:
        dict.__init__(self, functions)
        dict.__setitem__(self, "__builtins__", {})
        self.host = host

    def __getitem__(self, key: str) -> Any:
        try:
            return dict.__getitem__(self, key)
        except KeyError:
            value = self.host.args[key]   # a KeyError here is Python's NameError for the name
            self.host.note_arg(key)
            return auto_value(value)


def evaluate(expression: str, host: Host) -> str:
    """`$(eval EXPR)`: a sandboxed Python expression over the args, math and the roslaunch names."""
    if "__" in expression:
        fail("$(eval ...) may not contain double underscore expressions")
    try:
        compiled = compile_expression(expression)
    except ExpressionError as exc:
        fail(f"{exc.message} in $(eval {expression})")
    if compiled.warnings:
        host.expression_warnings(compiled, f"$(eval {expression})")
    names = _EvalNames(eval_functions(host), host)
    try:
        return host.policy.text(host.policy.evaluate(compiled, names))
    except SandboxError as exc:
        fail(f"{exc} in $(eval {expression})")
    except XacroError:
        raise
    except NameError as exc:
        fail(f"{exc} in $(eval {expression})",
             hint="bare names in $(eval) are args: declare it with <xacro:arg> or pass NAME:=VALUE")
    except Exception as exc:   # the user's expression raised: report it as theirs
        fail(f"{type(exc).__name__}: {exc} in $(eval {expression})")


def eval_functions(host: Host) -> dict[str, Any]:
    functions: dict[str, Any] = checked_math()
    functions.update(host.eval_builtins())
    functions.update({
        "true": True, "false": False, "True": True, "False": False,
        "arg": trusted(lambda name: auto_value(host.arg_value(name))),
        "env": trusted(lambda name: _env(host, f"env {name}", [name])),
        "optenv": trusted(lambda name, default="": _optenv_value(host, name, default)),
        "find": trusted(lambda name: host.find_package(name)),
        "dirname": trusted(lambda: host.current_dirname()),
    })
    return functions


def _optenv_value(host: Host, name: str, default: str) -> str:
    value = host.getenv(name)
    return value if value is not None else default
