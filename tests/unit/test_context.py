"""Unit tests for xacrokit.context: Options, untrusted limits, FileGuard, getenv, arg hints."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import pytest

from xacrokit.api import expand_string
from xacrokit.context import UNTRUSTED_LIMITS, Context, FileGuard, Options
from xacrokit.dom import Element, Text
from xacrokit.errors import XacroError
from xacrokit.namespace import PENDING
from xacrokit.packages import PackageResolver
from xacrokit.source import Pos, SourceFile

DEFAULTS = {
    "verbosity": 1, "root_dir": None, "trusted": True, "max_macro_depth": 10_000,
    "max_property_depth": 30_000, "max_include_depth": 200, "max_elements": 500_000,
    "max_output_bytes": 100 << 20, "max_string_length": 10_000_000, "max_collection": 5_000_000,
    "max_work": 20_000_000, "max_int_bits": 1 << 16, "environ": None, "allow_dirs": (),
    "record": None,
}


def make_context(options: Options | None = None, mappings: dict | None = None,
                 input_path: str | None = None, packages: dict | None = None) -> Context:
    options = options or Options()
    resolver = PackageResolver(packages or {}, {}, None, use_environment=False)
    return Context(options, mappings, resolver, None, input_path)


# -- Options -------------------------------------------------------------------------------------

def test_options_defaults() -> None:
    assert Options().settings() == DEFAULTS


def test_options_settings_override_defaults() -> None:
    options = Options(verbosity=0, max_work=5, allow_dirs=("/x",))
    settings = options.settings()
    assert (settings["verbosity"], settings["max_work"], settings["allow_dirs"]) == (0, 5, ("/x",))
    assert settings["max_elements"] == 500_000
    assert Options().verbosity == 1   # the class defaults are not changed


def test_options_equality() -> None:
    assert Options() == Options()
    assert Options(max_work=5) == Options(max_work=5)
    assert Options(max_work=5) != Options(max_work=6)
    assert Options(max_work=20_000_000) == Options()   # an explicit default equals the default
    assert Options() != object()
    assert Options() != DEFAULTS


@pytest.mark.parametrize("name", ["nope", "_private", "__init__"])
def test_options_unknown_keyword_is_type_error(name: str) -> None:
    with pytest.raises(TypeError) as info:
        Options(**{name: 1})
    assert str(info.value) == f"Options() got an unexpected keyword argument '{name}'"


def test_options_method_names_are_not_settings() -> None:
    with pytest.raises(TypeError):
        Options(settings=1)


def test_options_repr_lists_every_setting() -> None:
    text = repr(Options(max_work=5))
    assert text.startswith("Options(verbosity=1, root_dir=None, trusted=True, ")
    assert "max_work=5" in text
    assert all(f"{name}=" in text for name in DEFAULTS)


# -- untrusted limits applied by the api -----------------------------------------------------------

def test_untrusted_limits_are_tighter() -> None:
    for name, value in UNTRUSTED_LIMITS.items():
        assert value < DEFAULTS[name], name


def test_api_applies_untrusted_limits() -> None:
    options = expand_string("<r/>", trusted=False).context.options
    for name, value in UNTRUSTED_LIMITS.items():
        assert getattr(options, name) == value, name
    assert options.trusted is False


def test_api_trusted_keeps_defaults() -> None:
    assert expand_string("<r/>").context.options == Options()


def test_api_explicit_keyword_limit_wins_in_untrusted_mode() -> None:
    options = expand_string("<r/>", trusted=False, max_macro_depth=10_000,
                            max_work=7).context.options
    assert options.max_macro_depth == 10_000
    assert options.max_work == 7
    assert options.max_elements == UNTRUSTED_LIMITS["max_elements"]


def test_api_limit_in_options_object_wins_in_untrusted_mode() -> None:
    options = expand_string("<r/>", options=Options(trusted=False, max_work=7)).context.options
    assert options.max_work == 7
    assert options.max_macro_depth == UNTRUSTED_LIMITS["max_macro_depth"]


def test_api_untrusted_keyword_with_options_object() -> None:
    options = expand_string("<r/>", options=Options(max_work=7), trusted=False).context.options
    assert options.max_work == 7
    assert options.max_include_depth == UNTRUSTED_LIMITS["max_include_depth"]


def test_api_keyword_trusted_overrides_options_object() -> None:
    options = expand_string("<r/>", options=Options(trusted=False), trusted=True).context.options
    assert options.trusted is True
    assert options.max_work == DEFAULTS["max_work"]


def test_api_explicit_default_value_in_options_object_is_kept() -> None:
    options = expand_string("<r/>", options=Options(trusted=False,
                                                    max_macro_depth=10_000)).context.options
    assert options.max_macro_depth == 10_000


def test_api_does_not_modify_the_callers_options() -> None:
    given = Options(trusted=False)
    expand_string("<r/>", options=given, max_work=3)
    assert given.max_work == DEFAULTS["max_work"]
    assert given.settings()["max_macro_depth"] == DEFAULTS["max_macro_depth"]


# -- FileGuard ----------------------------------------------------------------------------------------

@pytest.fixture
def tree(tmp_path: Path) -> Path:
    """robot/robot.xacro, robot/sub/part.xacro, robotx/evil.xacro, pkg/p.xacro, other/o.xacro."""
    for name in ("robot/robot.xacro", "robot/sub/part.xacro", "robotx/evil.xacro",
                 "pkg/p.xacro", "other/o.xacro"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("<r/>")
    return tmp_path


def test_guard_allows_files_below_the_input_folder(tree: Path) -> None:
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    assert guard.roots == [os.path.realpath(tree / "robot")]
    assert guard.allows(str(tree / "robot/robot.xacro"))
    assert guard.allows(str(tree / "robot/sub/part.xacro"))
    assert guard.allows(str(tree / "robot"))


def test_guard_refuses_outside_and_dotdot(tree: Path) -> None:
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    assert not guard.allows(str(tree / "other/o.xacro"))
    assert not guard.allows(str(tree / "robot/../other/o.xacro"))
    assert not guard.allows("/etc/passwd")


def test_guard_refuses_sibling_with_common_prefix(tree: Path) -> None:
    """'robotx' is not below 'robot' although its name starts the same."""
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    assert not guard.allows(str(tree / "robotx/evil.xacro"))


def test_guard_refuses_symlink_escape(tree: Path) -> None:
    """A link inside an allowed folder that points outside it is refused (real paths count)."""
    link = tree / "robot/link.xacro"
    link.symlink_to(tree / "other/o.xacro")
    folder_link = tree / "robot/outside"
    folder_link.symlink_to(tree / "other", target_is_directory=True)
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    assert not guard.allows(str(link))
    assert not guard.allows(str(folder_link / "o.xacro"))


def test_guard_allows_symlink_to_inside(tree: Path) -> None:
    link = tree / "robot/alias.xacro"
    link.symlink_to(tree / "robot/sub/part.xacro")
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    assert guard.allows(str(link))


def test_guard_allows_package_and_allow_dirs(tree: Path) -> None:
    guard = FileGuard(Options(allow_dirs=(str(tree / "other"),)), str(tree / "robot/robot.xacro"),
                      {"pkg": str(tree / "pkg")})
    assert guard.allows(str(tree / "pkg/p.xacro"))
    assert guard.allows(str(tree / "other/o.xacro"))
    assert not guard.allows(str(tree / "robotx/evil.xacro"))


def test_guard_without_input_allows_nothing(tree: Path) -> None:
    guard = FileGuard(Options(), None, {})
    assert guard.roots == []
    assert not guard.allows(str(tree / "robot/robot.xacro"))
    with pytest.raises(XacroError) as info:
        guard.check(str(tree / "robot/robot.xacro"), "robot.xacro")
    assert "allowed: none;" in info.value.hint


def test_guard_check_message(tree: Path) -> None:
    guard = FileGuard(Options(), str(tree / "robot/robot.xacro"), {})
    guard.check(str(tree / "robot/sub/part.xacro"), "sub/part.xacro")   # no error
    with pytest.raises(XacroError) as info:
        guard.check(str(tree / "other/o.xacro"), "../other/o.xacro")
    assert info.value.message == ("reading '../other/o.xacro' is not allowed in untrusted mode: "
                                  "it is outside the allowed folders")
    assert info.value.hint == (f"allowed: {os.path.realpath(tree / 'robot')}; "
                               "add one with --allow-dir DIR")


def test_context_has_guard_only_when_untrusted(tree: Path) -> None:
    path = str(tree / "robot/robot.xacro")
    assert make_context(Options(), input_path=path).guard is None
    assert isinstance(make_context(Options(trusted=False), input_path=path).guard, FileGuard)


# -- getenv -----------------------------------------------------------------------------------------

def test_getenv_reads_the_given_environment_and_records() -> None:
    ctx = make_context(Options(environ={"HOME_X": "/h"}))
    assert ctx.getenv("HOME_X") == "/h"
    assert ctx.getenv("MISSING_X") is None
    assert ctx.env_read == {"HOME_X": "/h", "MISSING_X": None}


def test_getenv_defaults_to_process_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XACROKIT_TEST_VAR", "v")
    ctx = make_context()
    assert ctx.getenv("XACROKIT_TEST_VAR") == "v"
    assert ctx.env_read == {"XACROKIT_TEST_VAR": "v"}


def test_getenv_untrusted_sees_nothing_and_records_nothing() -> None:
    ctx = make_context(Options(trusted=False, environ={"A": "1"}), input_path="r.xacro")
    assert ctx.getenv("A") is None
    assert ctx.env_read == {}
    with pytest.raises(XacroError) as info:
        ctx.getenv("A", required=True)
    assert info.value.message == "environment variables are not available in untrusted mode: $(env A)"
    assert info.value.hint == "use $(optenv A DEFAULT), which takes its default here"


def test_env_and_optenv_substitutions_record_reads() -> None:
    result = expand_string('<r a="$(env A)" b="$(optenv B dflt)"/>', environ={"A": "x"})
    assert result.context.env_read == {"A": "x", "B": None}
    assert 'a="x" b="dflt"' in result.text


# -- args ---------------------------------------------------------------------------------------------

def test_mappings_are_copied_and_made_text() -> None:
    mappings = {"flag": True, "off": False, "n": 3, "s": "x"}
    ctx = make_context(mappings=mappings)
    assert ctx.args == {"flag": "true", "off": "false", "n": "3", "s": "x"}
    ctx.args["new"] = "1"
    assert "new" not in mappings


def test_arg_value_and_undefined_arg() -> None:
    ctx = make_context(mappings={"robot": "r2"})
    assert ctx.arg_value("robot") == "r2"
    with pytest.raises(XacroError) as info:
        ctx.arg_value("robto")
    assert info.value.message == "Undefined substitution argument robto"
    assert info.value.hint.startswith("did you mean 'robot'? - or pass `robto:=VALUE`")


def test_arg_hint_without_declared_args() -> None:
    ctx = make_context()
    assert ctx.arg_hint("x") == ('pass `x:=VALUE` on the command line, or declare it with '
                                 '<xacro:arg name="x" default="..."/>. No xacro:arg is declared')


def test_arg_hint_lists_declared_args() -> None:
    ctx = make_context()
    source = SourceFile("r.xacro", "<r>\n  <xacro:arg/>\n</r>")
    ctx.declare_arg("speed", "1.5", Element("xacro:arg", pos=Pos(source, 2, 3)))
    ctx.declare_arg("mode", "", Element("xacro:arg", pos=Pos(source, 3, 3)))
    ctx.declare_arg("speed", "9", Element("xacro:arg", pos=Pos(source, 4, 3)))   # first one kept
    assert ctx.arg_hint("x").endswith(
        ". Declared args: speed (default '1.5', r.xacro:2:3); mode (default '', r.xacro:3:3)")


# -- files -------------------------------------------------------------------------------------------

def test_abs_filename_is_relative_to_the_current_file() -> None:
    ctx = make_context()
    assert ctx.abs_filename("a.xacro") == os.path.join(".", "a.xacro")
    ctx.filestack.append("dir/robot.xacro")
    assert ctx.abs_filename("a.xacro") == os.path.join("dir", "a.xacro")
    assert ctx.abs_filename("/abs/a.xacro") == "/abs/a.xacro"
    ctx.filestack.append(None)
    assert ctx.abs_filename("a.xacro") == os.path.join(".", "a.xacro")


def test_open_path_uses_root_dir() -> None:
    assert make_context(Options(root_dir="/base")).open_path("a/b.xacro") == "/base/a/b.xacro"
    assert make_context().open_path("a.xacro") == os.path.join(os.curdir, "a.xacro")


def test_each_included_file_is_stated_once_per_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The cycle check, the regular-file check and the read share one os.stat per file."""
    (tmp_path / "part.xacro").write_text(
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="p"/></robot>')
    top = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">'
           '<xacro:include filename="part.xacro"/><xacro:include filename="part.xacro"/></robot>')
    stated: list[str] = []
    real_stat = os.stat

    def counting_stat(path: object, *args: object, **kwargs: object) -> os.stat_result:
        stated.append(os.fspath(path))   # type: ignore[arg-type]
        return real_stat(path, *args, **kwargs)   # type: ignore[arg-type]
    monkeypatch.setattr(os, "stat", counting_stat)
    text = expand_string(top, str(tmp_path / "top.xacro")).text
    assert text.count('<link name="p"/>') == 2
    assert [p for p in stated if p.endswith("part.xacro")] == [str(tmp_path / "part.xacro")]


def test_a_folder_given_as_include_is_refused_as_not_a_regular_file(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    top = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">'
           '<xacro:include filename="sub"/></robot>')
    with pytest.raises(XacroError, match="not a regular file"):
        expand_string(top, str(tmp_path / "top.xacro"))


# -- the run's own global names, made when first used ---------------------------------------

XACRO_NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def _own_names_made(result: Any) -> bool:
    return PENDING not in result.context.globals.values()


def test_a_run_that_names_none_of_its_own_globals_does_not_make_them() -> None:
    result = expand_string(f'<robot {XACRO_NS}><a b="${{pi / 2}}" c="${{len([1, 2])}}"/></robot>')
    assert result.document.root.children[0].attrs == {"b": str(math.pi / 2), "c": "2"}
    assert not _own_names_made(result)
    ids = {id(v) for v in result.context.globals.values() if callable(v)}
    assert ids <= result.context.policy.allowed_callables


@pytest.mark.parametrize("expression, text", [
    ("xacro.arg('side')", "left"), ("python.len([1, 2])", "2"), ("math.floor(2.5)", "2"),
    ("python.range(3)[-1]", "2"), ("xacro.tokenize('a b')[1]", "b"),
])
def test_naming_one_of_its_own_globals_makes_them_and_the_sandbox_may_call_them(
        expression: str, text: str) -> None:
    result = expand_string(f'<robot {XACRO_NS}><a b="${{{expression}}}"/></robot>',
                           mappings={"side": "left"})
    assert result.document.root.children[0].attrs == {"b": text}
    assert _own_names_made(result)
    xacro = result.context.globals["xacro"]
    assert {id(xacro["arg"]), id(result.context.globals["range"])} <= result.context.policy.allowed_callables


def test_a_deprecated_direct_name_is_made_and_warns() -> None:
    warnings: list[str] = []
    result = expand_string(f'<robot {XACRO_NS}><a b="${{list(range(2))}}"/></robot>',
                           on_warning=lambda d: warnings.append(d.message))
    assert result.document.root.children[0].attrs == {"b": "[0, 1]"}
    assert warnings == ["Using range() directly is deprecated. Use python.range() instead."]


def test_eval_substitution_makes_the_python_names() -> None:
    """$(eval) sees python.*'s builtins (zip is not a direct global): they are made for it."""
    result = expand_string(f'<robot {XACRO_NS}><a b="$(eval 3 if zip else 4)"/></robot>')
    assert result.document.root.children[0].attrs == {"b": "3"}


@pytest.mark.parametrize("name", ["python", "xacro", "range", "math"])
def test_defining_or_removing_a_global_not_made_yet_warns_as_for_any_global(name: str) -> None:
    """A property may shadow a run's own global before it is made: the same warnings, and the
    property's value is what the document then reads."""
    warnings: list[str] = []
    result = expand_string(
        f'<robot {XACRO_NS}><xacro:property name="{name}" value="7"/><a b="${{{name} + 1}}"/>'
        f'<xacro:property name="{name}" remove="true"/></robot>',
        on_warning=lambda d: warnings.append(d.message))
    assert result.document.root.children[0].attrs == {"b": "8"}
    assert warnings == [f"redefining global symbol: {name}", f"Cannot remove global symbol: {name}"]
    assert not _own_names_made(result)


@pytest.mark.parametrize("typo, name", [("xacr.arg('a')", "xacro"), ("pythn.len([])", "python")])
def test_did_you_mean_offers_the_globals_not_made_yet(typo: str, name: str) -> None:
    with pytest.raises(XacroError) as caught:
        expand_string(f'<robot {XACRO_NS}><a b="${{{typo}}}"/></robot>')
    assert f"(did you mean '{name}'?)" in str(caught.value)


# -- the comment-removal marker -----------------------------------------------------------------------

@pytest.mark.parametrize("before, after", [(0, 0), (0, 1), (0, 2), (3, 5), (2, 0), (7, 1)])
def test_move_marker_takes_the_marker_out_wherever_it_is(before: int, after: int) -> None:
    ctx = make_context()
    nodes = [Text(f"b{i}") for i in range(before)] + [ctx.marker] + [Text(f"a{i}") for i in range(after)]
    holder = list(nodes)
    ctx.marker_list = holder
    generation = ctx.marker_generation
    assert ctx.move_marker() == generation + 1
    assert holder == [n for n in nodes if n is not ctx.marker] and ctx.marker_list is None


def test_move_marker_removes_the_last_of_two_and_keeps_floors_right() -> None:
    ctx = make_context()
    x, y, z, w = (Text(t) for t in "xyzw")
    holder = [ctx.marker, x, ctx.marker, y, z, w]
    ctx.marker_list = holder
    ctx.floors[id(holder)] = [1, 4]   # expansions starting at 1 and at 4 (after the second marker)
    ctx.move_marker()
    assert holder == [ctx.marker, x, y, z, w]
    assert ctx.floors[id(holder)] == [1, 3]


def test_move_marker_without_a_placed_marker_only_counts() -> None:
    ctx = make_context()
    generation = ctx.marker_generation
    assert ctx.move_marker() == generation + 1 and ctx.marker_list is None
