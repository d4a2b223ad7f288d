"""Unit tests for xacrokit.substitution: `$(…)` commands with roslaunch's rules."""

from __future__ import annotations

import math
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from xacrokit.errors import XacroError
from xacrokit.sandbox import Policy
from xacrokit.substitution import VALID_COMMANDS, auto_value, collect, substitute


class FakeHost:
    """The services substitution needs, with recorded calls and no real environment."""

    def __init__(self, args: dict[str, str] | None = None, env: dict[str, str] | None = None,
                 packages: dict[str, str] | None = None) -> None:
        self.policy = Policy()
        self.args = dict(args or {})
        self.env = dict(env or {})
        self.packages = dict(packages or {})
        self.found: list[str] = []
        self.noted: list[str] = []
        self.env_reads: list[tuple[str, bool]] = []

    def note_arg(self, name: str) -> None:
        self.noted.append(name)

    def arg_value(self, name: str) -> str:
        if name not in self.args:
            raise XacroError(f"Undefined substitution argument {name}")
        return self.args[name]

    def getenv(self, name: str, required: bool = False) -> str | None:
        self.env_reads.append((name, required))
        return self.env.get(name)

    def find_package(self, name: str) -> str:
        self.found.append(name)
        if name not in self.packages:
            raise XacroError(f"package '{name}' not found")
        return self.packages[name]

    def current_dirname(self) -> str:
        return "/work/robot/urdf"

    def cwd(self) -> str:
        return "/current"

    def eval_builtins(self) -> dict[str, Any]:
        return {"int": int}


@pytest.fixture
def host() -> FakeHost:
    return FakeHost(args={"x": "1", "y": "2.5", "flag": "True", "name": "left",
                          "path": "$(find base)/meshes", "nested": "$(arg x)", "pi": "3"},
                    env={"HOME_DIR": "/home/me", "EMPTY": ""},
                    packages={"base": "/opt/base", "arm": "/opt/arm"})


# -- collect() -----------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("$(a)", ["a"]),
    ("$(find pkg)/x $(arg y)", ["find pkg", "arg y"]),
    ("no commands", []),
    ("(a) b)", []),
    ("$x(a)", []),            # the parenthesis must follow the dollar immediately
    ("$()", []),              # empty: never enters the inside state
    ("$(unterminated", []),
    ("$$(a)", ["a"]),         # repeated dollars stay in the dollar state
    ("$( a )", [" a "]),
    ("$(a))", ["a"]),
    ("$ (a)", []),
])
def test_collect(text: str, expected: list[str]) -> None:
    """The contents of every `$(…)`, in order, with roslaunch's state machine."""
    assert collect(text) == expected


@pytest.mark.parametrize("text, message", [
    ("$(a$b)", 'Dollar signs "$" cannot be inside of substitution args'),
    ("$($", 'Dollar signs "$" cannot be inside of substitution args'),
    ("$(a (b))", 'Invalid left parenthesis "(" in substitution args'),
    ("$((", 'Invalid left parenthesis "(" in substitution args'),
])
def test_collect_errors(text: str, message: str) -> None:
    """A `$` or `(` inside a substitution arg is an error naming the whole text."""
    with pytest.raises(XacroError) as info:
        collect(text)
    assert info.value.message == f"{message} [{text}]"


def _collect_by_characters(text: str) -> list[str] | str:
    """roslaunch's state machine, one character at a time (the definition collect() follows);
    an error is returned as its first words."""
    out, dollar, lp, inside = range(4)
    buffer: list[str] = []
    found: list[str] = []
    state = out
    for char in text:
        if char == "$":
            if state == out:
                state = dollar
            elif state != dollar:
                return "Dollar"
        elif char == "(":
            if state == dollar:
                state = lp
            elif state != out:
                return "Invalid left parenthesis"
        elif char == ")":
            if state == inside:
                found.append("".join(buffer))
                buffer.clear()
            state = out
        elif state == dollar:
            state = out
        elif state == lp:
            state = inside
        if state == inside:
            buffer.append(char)
    return found


@given(st.text(alphabet="$()a b", max_size=14))
def test_collect_is_roslaunchs_state_machine(text: str) -> None:
    expected = _collect_by_characters(text)
    if isinstance(expected, str):
        with pytest.raises(XacroError) as info:
            collect(text)
        assert info.value.message.startswith(expected)
    else:
        assert collect(text) == expected


# -- auto_value() --------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("1", 1),
    ("-4", -4),
    ("1.5", 1.5),
    ("1.", 1.0),
    ("true", True),
    ("TRUE", True),
    ("False", False),
    ("abc", "abc"),
    ("1e3", "1e3"),        # no '.', so int() is tried (and fails): stays text
    ("a.b", "a.b"),        # has a '.', float() fails: stays text
    (" true", " true"),
    ("", ""),
])
def test_auto_value(text: str, expected: Any) -> None:
    """roslaunch's 'auto' type: float with '.', else int, else bool (any case), else text."""
    value = auto_value(text)
    assert value == expected
    assert type(value) is type(expected)


# -- substitute(): the commands -------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("$(arg x)", "1"),
    ("$(arg name)", "left"),
    ("$(env HOME_DIR)", "/home/me"),
    ("$(env EMPTY)", ""),
    ("$(optenv HOME_DIR fallback)", "/home/me"),
    ("$(optenv UNSET)", ""),
    ("$(optenv UNSET a b  c)", "a b c"),   # the default is the remaining words joined by one space
    ("$(find arm)", "/opt/arm"),
    ("$(dirname)", "/work/robot/urdf"),
    ("$(cwd)", "/current"),
    ("$(  arg   x  )", "1"),             # words are split on spaces, empty ones dropped
])
def test_commands(host: FakeHost, text: str, expected: str) -> None:
    """Each command is answered by the host."""
    assert substitute(text, host) == expected


def test_empty_parentheses_left_as_is(host: FakeHost) -> None:
    """`$()` is not a command: the text is returned unchanged."""
    assert substitute("$()", host) == "$()"


def test_arg_value_with_find_is_resolved_by_second_pass(host: FakeHost) -> None:
    """An arg whose value contains `$(find pkg)` is resolved after the arg is substituted."""
    assert substitute("$(arg path)", host) == "/opt/base/meshes"
    assert host.found == ["base"]


def test_second_pass_only_resolves_find(host: FakeHost) -> None:
    """Other commands inside an arg value are left as written."""
    assert substitute("$(arg nested)", host) == "$(arg x)"


def test_second_pass_rejects_unknown_commands_in_values() -> None:
    """The second pass still checks commands: an unknown one in an arg value is an error."""
    host = FakeHost(args={"v": "$(bogus)"})
    with pytest.raises(XacroError, match=r"Unknown substitution command \[bogus\]"):
        substitute("$(arg v)", host)


def test_unknown_command_error(host: FakeHost) -> None:
    """An unknown command lists the valid ones and has a hint."""
    with pytest.raises(XacroError) as info:
        substitute("$(foo bar)", host)
    assert info.value.message == (f"Unknown substitution command [foo bar]. "
                                  f"Valid commands are {VALID_COMMANDS}")
    assert "$(arg NAME)" in (info.value.hint or "")


@pytest.mark.parametrize("text", ["$( )", "$(eval)", "$(cwd x)"])
def test_not_commands(host: FakeHost, text: str) -> None:
    """Empty commands, `eval` without a space and `cwd` with arguments are unknown commands."""
    with pytest.raises(XacroError, match="Unknown substitution command"):
        substitute(text, host)


@pytest.mark.parametrize("text, message", [
    ("$(arg)", "$(arg var) must specify a variable name [arg]"),
    ("$(arg a b)", "$(arg var) may only specify one arg [arg a b]"),
    ("$(env)", "$(env var) command only accepts one argument [env]"),
    ("$(env A B)", "$(env var) command only accepts one argument [env A B]"),
    ("$(optenv)", "$(optenv var) must specify an environment variable [optenv]"),
    ("$(find)", "$(find pkg) accepts exactly one argument [find]"),
    ("$(find a b)", "$(find pkg) accepts exactly one argument [find a b]"),
])
def test_argument_count_errors(host: FakeHost, text: str, message: str) -> None:
    """Each command checks its number of arguments with roslaunch's messages."""
    with pytest.raises(XacroError) as info:
        substitute(text, host)
    assert info.value.message == message


def test_env_is_required_and_optenv_is_not(host: FakeHost) -> None:
    """$(env) tells the host the variable is required; $(optenv) does not."""
    substitute("$(env HOME_DIR)", host)
    substitute("$(optenv UNSET d)", host)
    assert host.env_reads == [("HOME_DIR", True), ("UNSET", False)]


def test_env_unset_is_an_error_with_hint(host: FakeHost) -> None:
    """`$(env VAR)` of an unset variable fails and suggests optenv."""
    with pytest.raises(XacroError) as info:
        substitute("$(env NOPE)", host)
    assert "NOPE" in info.value.message
    assert "$(optenv NOPE DEFAULT)" in (info.value.hint or "")


def test_host_errors_propagate(host: FakeHost) -> None:
    """A missing arg or package is the host's error, raised unchanged."""
    with pytest.raises(XacroError, match="Undefined substitution argument missing"):
        substitute("$(arg missing)", host)
    with pytest.raises(XacroError, match="package 'nope' not found"):
        substitute("$(find nope)", host)


def test_several_commands_in_one_text(host: FakeHost) -> None:
    """Every command in the text is replaced, the text around is kept."""
    assert substitute("$(find arm)/$(arg name)_$(env HOME_DIR)", host) == "/opt/arm/left_/home/me"


def test_a_text_substituted_again_reads_the_values_of_now() -> None:
    """The commands of a text are kept once read (their words are a function of the text),
    their values never: a changed arg or environment gives the new value, and an unknown
    command or a malformed text fails at every use, after the commands before it."""
    text = "$(arg name)/$(optenv SIDE left)"
    first, second = FakeHost(args={"name": "a"}), FakeHost(args={"name": "b"}, env={"SIDE": "right"})
    assert [substitute(text, host) for host in (first, second, first)] == ["a/left", "b/right", "a/left"]
    for bad in ("$(optenv SIDE l) $(bogus x)", "$(optenv SIDE l) $(arg a$b)"):
        for _ in range(2):
            host = FakeHost(args={"name": "a"})
            with pytest.raises(XacroError) as info:
                substitute(bad, host)
            assert ("Unknown substitution command" in info.value.message) == ("bogus" in bad)
            # an unknown command fails after the command before it is read; a malformed text first
            assert host.env_reads == ([("SIDE", False)] if "bogus" in bad else [])


# -- $(eval ...) ------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("$(eval 1 + 2)", "3"),
    ("$(eval 7 // 2 * 3)", "9"),
    ("$(eval 2 ** 10)", "1024"),
    ("$(eval x + y)", "3.5"),                       # bare names are args, auto-typed
    ("$(eval x * 2)", "2"),
    ("$(eval name + '_arm')", "left_arm"),
    ("$(eval flag and x == 1)", "True"),
    ("$(eval true)", "True"),
    ("$(eval not false)", "True"),
    ("$(eval arg('x') + 1)", "2"),
    ("$(eval sqrt(16))", "4.0"),
    ("$(eval radians(180) == pi)", "True"),
    ("$(eval pi)", str(math.pi)),                   # functions win over an arg named 'pi'
    ("$(eval find('arm') + '/urdf')", "/opt/arm/urdf"),
    ("$(eval env('HOME_DIR'))", "/home/me"),
    ("$(eval optenv('UNSET', 'd'))", "d"),
    ("$(eval optenv('UNSET'))", ""),
    ("$(eval dirname())", "/work/robot/urdf"),
    ("$(eval int('-3') + 1)", "-2"),                # the host's builtins
    ("$(eval 'a' if x > 0 else 'b')", "a"),
])
def test_eval(host: FakeHost, text: str, expected: str) -> None:
    """`$(eval)` evaluates a Python expression over args, math and the roslaunch names."""
    assert substitute(text, host) == expected


def test_eval_notes_bare_arg_names(host: FakeHost) -> None:
    """Args read by bare name in `$(eval)` are reported to the host as used."""
    assert substitute("$(eval x + y)", host) == "3.5"
    assert host.noted == ["x", "y"]


def test_eval_result_is_text(host: FakeHost) -> None:
    """The result of `$(eval)` is always converted to text."""
    assert substitute("$(eval 3 > 2)", host) == "True"
    assert isinstance(substitute("$(eval 3)", host), str)


@pytest.mark.parametrize("text", ["$(eval __import__('os'))", "$(eval a__b)", "$(eval '__')"])
def test_eval_refuses_double_underscore(host: FakeHost, text: str) -> None:
    """Any `__` in the expression text is refused, as roslaunch does."""
    with pytest.raises(XacroError, match="may not contain double underscore"):
        substitute(text, host)


def test_eval_unknown_name(host: FakeHost) -> None:
    """A bare name that is neither a function nor an arg is a NameError with a hint about args."""
    with pytest.raises(XacroError) as info:
        substitute("$(eval nothing + 1)", host)
    assert "name 'nothing' is not defined" in info.value.message
    assert "xacro:arg" in (info.value.hint or "")


@pytest.mark.parametrize("name", ["open", "exec", "getattr"])
def test_eval_has_no_python_builtins(host: FakeHost, name: str) -> None:
    """Python's builtins are not reachable from `$(eval)`."""
    with pytest.raises(XacroError, match=f"name '{name}' is not defined"):
        substitute(f"$(eval {name})", host)


def test_eval_syntax_error(host: FakeHost) -> None:
    """Invalid syntax is reported with the expression."""
    with pytest.raises(XacroError, match=r"in \$\(eval 1 \+\)"):
        substitute("$(eval 1 +)", host)


def test_eval_runtime_error(host: FakeHost) -> None:
    """An exception raised by the expression is reported with its type."""
    with pytest.raises(XacroError, match=r"ZeroDivisionError: .* in \$\(eval 1 / 0\)"):
        substitute("$(eval 1 / 0)", host)


def test_eval_keeps_host_errors_and_hints(host: FakeHost) -> None:
    """An error raised by env()/find()/arg() inside `$(eval)` keeps its own message and hint."""
    with pytest.raises(XacroError) as direct:
        substitute("$(env NOPE)", host)
    with pytest.raises(XacroError) as info:
        substitute("$(eval env('NOPE'))", host)
    assert not info.value.message.startswith("XacroError")
    assert direct.value.message in info.value.message
    assert info.value.hint == direct.value.hint


def two_passes(text: str, host: FakeHost) -> str:
    """What substitute does with any text: every command, then `find`s left in the result."""
    from xacrokit.substitution import _FIRST_PASS, _SECOND_PASS, _resolve
    resolved = _resolve(text, host, _FIRST_PASS)
    return _resolve(resolved, host, _SECOND_PASS) if "$(" in resolved else resolved


def outcome(run: Any) -> tuple[str, str]:
    try:
        return "value", run()
    except XacroError as err:
        return "error", str(err)


LONE_TOKENS = ["$(arg x)", "$(arg  x)", "$(arg where)", "$(arg missing)", "$(arg)", "$(arg x y)",
               "$(env HOME_X)", "$(env UNSET_X)", "$(env)", "$(optenv UNSET_X)",
               "$(optenv UNSET_X a  b)", "$(optenv HOME_X d)", "$(optenv)", "$(find pkg)",
               "$(find missing_pkg)", "$(find)", "$(find a b)", "$(dirname)", "$(dirname x)",
               "$(nope x)", "$()", "$( )", "$(arg x)$(arg x)", "$(arg x) ", "$(arg x"]


@pytest.mark.parametrize("text", LONE_TOKENS)
def test_a_lone_command_gives_what_the_two_passes_give(text: str) -> None:
    """A text that is one command and nothing else is resolved at once (the usual token of a
    planned text); its value, its second pass (an arg whose value holds `$(find)`) and its
    errors are the general path's, as are the calls made to the host."""
    def make() -> FakeHost:
        return FakeHost(args={"x": "1", "where": "$(find pkg)/urdf"}, env={"HOME_X": "/h"},
                        packages={"pkg": "/opt/pkg"})
    quick, general = make(), make()
    assert outcome(lambda: substitute(text, quick)) == outcome(lambda: two_passes(text, general))
    assert (quick.found, quick.env_reads) == (general.found, general.env_reads)
