"""The command line, run as real programs: the `xacro` and `xacrokit` console scripts of .venv and
`python -m xacrokit`. Outputs are compared byte for byte with the reference xacro 2.1.1 (run as a
subprocess from .venv-ref) wherever the reference succeeds."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from support.runs import REFERENCE_XACRO, ROOT, Run, clean_env, reference_available

BIN = ROOT / ".venv" / "bin"
XACRO = BIN / "xacro"
XACROKIT = BIN / "xacrokit"
MODULE = [sys.executable, "-m", "xacrokit"]

pytestmark = pytest.mark.skipif(not XACRO.exists() or not XACROKIT.exists(),
                                reason="the console scripts are not installed in .venv")
needs_reference = pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built")

COMMANDS = {"xacro": [str(XACRO)], "xacrokit": [str(XACROKIT)], "python-m": MODULE}

GOOD = """\
<?xml version="1.0"?>
<!-- a small robot -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="cli_bot">
  <xacro:arg name="prefix" default="p_"/>
  <xacro:arg name="_hidden" default="kept"/>
  <xacro:property name="w" value="0.5"/>
  <xacro:macro name="box_link" params="name size:=${w}">
    <link name="$(arg prefix)${name}">
      <visual><geometry><box size="${size} ${size*2} 1"/></geometry></visual>
    </link>
  </xacro:macro>
  <xacro:box_link name="base"/>
  <xacro:box_link name="top" size="0.25"/>
  <link name="hidden_$(arg _hidden)"/>
</robot>
"""

BROKEN = {
    "xml_error": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a">\n</robot>\n',
                  "xml_error.xacro:2:"),
    "undefined_property": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                           '  <link name="${nope}"/>\n</robot>\n', "nope"),
    "undefined_macro": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                        '  <xacro:missing_macro/>\n</robot>\n', "missing_macro"),
    "missing_include": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                        '  <xacro:include filename="not_there.xacro"/>\n</robot>\n', "not_there.xacro"),
    "missing_arg": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                    '  <link name="$(arg undeclared)"/>\n</robot>\n', "undeclared"),
}

PI_REDEFINED = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">\n'
                '  <xacro:property name="pi" value="3"/>\n  <link name="l${pi}"/>\n</robot>\n')

PARTS = """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="../common/materials.xacro"/>
  <xacro:macro name="part" params="name size">
    <link name="${name}"><visual><geometry><box size="${size} ${size} ${size}"/></geometry>
    <material name="grey"/></visual></link>
  </xacro:macro>
</robot>
"""
MATERIALS = """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
</robot>
"""
MAIN = """\
<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="project">
  <xacro:include filename="parts/parts.xacro"/>
  <xacro:property name="dims" value="${xacro.load_yaml('config/dims.yaml')}"/>
  <xacro:part name="a" size="${dims['a']}"/>
  <xacro:part name="b" size="${dims['b']}"/>
</robot>
"""


def run(cmd: list[str], cwd: Path, env: dict[str, str] | None = None) -> Run:
    proc = subprocess.run(cmd, cwd=cwd, env=clean_env(env), capture_output=True, timeout=120)
    return Run(proc.returncode, proc.stdout.decode("utf-8", "replace"), proc.stderr.decode("utf-8", "replace"))


def ours(args: list[str], cwd: Path, env: dict[str, str] | None = None, command: str = "xacro") -> Run:
    return run([*COMMANDS[command], *args], cwd, env)


def reference(args: list[str], cwd: Path, env: dict[str, str] | None = None) -> Run:
    """The reference, by subprocess (not cached: these inputs live in tmp_path)."""
    return run([str(REFERENCE_XACRO), *args], cwd, env)


@pytest.fixture
def project(tmp_path: Path) -> Path:
    (tmp_path / "good.xacro").write_text(GOOD)
    (tmp_path / "pi.xacro").write_text(PI_REDEFINED)
    for name, (text, _) in BROKEN.items():
        (tmp_path / f"{name}.xacro").write_text(text)
    urdf = tmp_path / "proj" / "urdf"
    (urdf / "parts").mkdir(parents=True)
    (urdf / "common").mkdir()
    (urdf / "config").mkdir()
    (urdf / "main.xacro").write_text(MAIN)
    (urdf / "parts" / "parts.xacro").write_text(PARTS)
    (urdf / "common" / "materials.xacro").write_text(MATERIALS)
    (urdf / "config" / "dims.yaml").write_text("a: 0.1\nb: 0.2\n")
    return tmp_path


# -- success -------------------------------------------------------------------------------------

@pytest.mark.parametrize("command", COMMANDS)
def test_success_prints_the_document_and_nothing_else(project: Path, command: str) -> None:
    result = ours(["good.xacro"], project, command=command)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert result.stdout.startswith('<?xml version="1.0" ?>\n<!-- ====')
    assert '<link name="p_base">' in result.stdout
    assert "Traceback" not in result.stderr


# what a launch file's plain run must not import: each costs start-up time at every launch
# (argparse and tempfile are for unusual command lines; re, string and functools for rare features)
START_UP_FREE = ["argparse", "tempfile", "shutil", "re", "string", "functools", "collections",
                 "typing", "threading", "yaml", "unicodedata", "xml", "bisect", "keyword"]


def run_script_reporting(script: Path, args: list[str], cwd: Path, report: str) -> subprocess.CompletedProcess:
    """Run a console script in a Python that prints `report` (an expression) on stderr as it
    exits, by os._exit (the expansion's fast exit) or by SystemExit; `EXIT` says which."""
    code = (f"import os, sys\nsys.argv = {[str(script)] + args!r}\nreal_exit = os._exit\n"
            f"def fast_exit(code):\n    print('EXIT fast', {report}, file=sys.stderr)\n"
            "    sys.stderr.flush()\n    real_exit(code)\n"
            "os._exit = fast_exit\n"
            "try:\n    exec(compile(open(sys.argv[0]).read(), sys.argv[0], 'exec'), {'__name__': '__main__'})\n"
            f"except SystemExit:\n    print('EXIT normal', {report}, file=sys.stderr)\n    raise\n")
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, env=clean_env(),
                          capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize("args", [["good.xacro"], ["good.xacro", "-o", "out.urdf", "prefix:=q_"],
                                  ["-q", "good.xacro", "--inorder"],
                                  ["proj/urdf/main.xacro"]])   # loads a (plain) YAML file
def test_a_plain_run_imports_only_what_it_needs(project: Path, args: list[str]) -> None:
    result = run_script_reporting(XACRO, args, project,
                                  f"[m for m in {START_UP_FREE!r} if m in sys.modules]")
    assert result.returncode == 0, result.stderr
    assert "EXIT fast []" in result.stderr, result.stderr


def test_a_run_without_yaml_does_not_load_the_yaml_reader(project: Path) -> None:
    """The plain-YAML reader is imported by the first load_yaml, not at start-up."""
    result = run_script_reporting(XACRO, ["good.xacro"], project, "'xacrokit.yamlplain' in sys.modules")
    assert result.returncode == 0, result.stderr
    assert "EXIT fast False" in result.stderr, result.stderr
    loaded = run_script_reporting(XACRO, ["proj/urdf/main.xacro"], project,
                                  "'xacrokit.yamlplain' in sys.modules")
    assert "EXIT fast True" in loaded.stderr, loaded.stderr


@pytest.mark.parametrize("script, args", [(XACRO, ["good.xacro"]), (XACROKIT, ["good.xacro"]),
                                          (XACROKIT, ["expand", "good.xacro"]),
                                          (XACRO, ["missing.xacro"])])
def test_an_expansion_exits_without_teardown_after_flushing(project: Path, script: Path,
                                                            args: list[str]) -> None:
    result = run_script_reporting(script, args, project, "''")
    expected = ours(args, project, command=script.name)
    assert (result.returncode, result.stdout) == (expected.returncode, expected.stdout)
    assert "EXIT fast" in result.stderr


def test_the_tools_exit_normally(project: Path) -> None:
    result = run_script_reporting(XACROKIT, ["info", "good.xacro"], project, "''")
    assert result.returncode == 0, result.stderr
    assert "EXIT normal" in result.stderr


@pytest.mark.parametrize("script, args, expected", [
    (XACRO, ["good.xacro"], "EXIT fast False"), (XACROKIT, ["expand", "good.xacro"], "EXIT fast False"),
    (XACRO, ["missing.xacro"], "EXIT fast False"), (XACROKIT, ["info", "good.xacro"], "EXIT normal True")])
def test_an_expansion_runs_without_the_cyclic_collector(project: Path, script: Path, args: list[str],
                                                        expected: str) -> None:
    """An expansion command never runs the cyclic garbage collector (its passes over the
    modules being imported are ~2% of a command); the tools keep it."""
    result = run_script_reporting(script, args, project, "__import__('gc').isenabled()")
    assert expected in result.stderr, result.stderr


@needs_reference
@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("file", ["good.xacro", "proj/urdf/main.xacro"])
def test_output_is_byte_identical_to_reference(project: Path, command: str, file: str) -> None:
    expected = reference([file], project)
    assert expected.returncode == 0, expected.stderr
    result = ours([file], project, command=command)
    assert result.returncode == 0, result.stderr
    assert result.stdout == expected.stdout
    assert result.stderr == expected.stderr == ""


@needs_reference
def test_output_from_the_file_folder_matches_reference(project: Path) -> None:
    folder = project / "proj" / "urdf"
    expected = reference(["main.xacro"], folder)
    assert expected.returncode == 0, expected.stderr
    assert ours(["main.xacro"], folder).stdout == expected.stdout


def test_xacrokit_command_equals_xacro(project: Path) -> None:
    for args in (["good.xacro"], ["good.xacro", "prefix:=z_"], ["proj/urdf/main.xacro"],
                 ["--deps", "proj/urdf/main.xacro"], ["undefined_property.xacro"], ["-q", "pi.xacro"]):
        a = ours(args, project, command="xacro")
        b = ours(args, project, command="xacrokit")
        c = ours(args, project, command="python-m")
        assert a.returncode == b.returncode == c.returncode, args
        assert a.stdout == b.stdout == c.stdout, args
        assert a.stderr == b.stderr == c.stderr, args


def test_python_m_xacrokit(project: Path) -> None:
    result = run([*MODULE, "good.xacro"], project)
    assert result.returncode == 0, result.stderr
    assert result.stdout == ours(["good.xacro"], project).stdout
    assert result.stderr == ""


# -- errors --------------------------------------------------------------------------------------

def check_error(result: Run) -> None:
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert result.stdout == ""
    assert result.stderr.strip() != ""
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("case", BROKEN)
def test_input_errors_exit_2(project: Path, case: str, command: str) -> None:
    result = ours([f"{case}.xacro"], project, command=command)
    check_error(result)
    assert BROKEN[case][1] in result.stderr
    assert "error" in result.stderr


@pytest.mark.parametrize("case", BROKEN)
@pytest.mark.parametrize("verbosity", [["-q"], ["-v"], ["-v", "-v"], ["--verbosity", "4"]])
def test_input_errors_never_show_a_traceback(project: Path, case: str, verbosity: list[str]) -> None:
    check_error(ours([*verbosity, f"{case}.xacro"], project))


@needs_reference
@pytest.mark.parametrize("case", BROKEN)
def test_reference_fails_on_the_same_inputs(project: Path, case: str) -> None:
    assert reference([f"{case}.xacro"], project).returncode != 0


@pytest.mark.parametrize("command", COMMANDS)
def test_missing_input_file(project: Path, command: str) -> None:
    result = ours(["no_such_file.xacro"], project, command=command)
    check_error(result)
    assert "No such file or directory" in result.stderr
    assert "no_such_file.xacro" in result.stderr


@needs_reference
def test_missing_input_file_is_a_traceback_in_the_reference(project: Path) -> None:
    # documented difference: the reference crashes here
    result = reference(["no_such_file.xacro"], project)
    assert result.returncode != 0
    assert "Traceback" in result.stderr


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("args", [["--bogus", "good.xacro"], ["-x", "good.xacro"], ["good.xacro", "--nope=1"]])
def test_unknown_option(project: Path, command: str, args: list[str]) -> None:
    result = ours(args, project, command=command)
    check_error(result)
    assert "usage:" in result.stderr.lower()


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("args", [[], ["-q"], ["prefix:=x"], ["-o", "out.urdf"]])
def test_no_input(project: Path, command: str, args: list[str]) -> None:
    result = ours(args, project, command=command)
    check_error(result)
    assert "expected exactly one input file as argument" in result.stderr
    assert not (project / "out.urdf").exists()


@pytest.mark.parametrize("command", COMMANDS)
def test_two_inputs(project: Path, command: str) -> None:
    # the reference says "expected exactly one input file as argument"; we name the extra argument
    result = ours(["good.xacro", "pi.xacro"], project, command=command)
    check_error(result)
    assert "usage:" in result.stderr and "pi.xacro" in result.stderr


@needs_reference
@pytest.mark.parametrize("args", [["--bogus", "good.xacro"], [], ["good.xacro", "pi.xacro"]])
def test_usage_errors_exit_2_in_the_reference_too(project: Path, args: list[str]) -> None:
    assert reference(args, project).returncode == 2


def test_invalid_remapping(project: Path) -> None:
    result = ours(["good.xacro", "a:=b:=c"], project)
    check_error(result)
    assert "Invalid remapping argument 'a:=b:=c'" in result.stderr


def test_bad_package_option(project: Path) -> None:
    result = ours(["--package", "no_equals_sign", "good.xacro"], project)
    check_error(result)
    assert "NAME=DIR" in result.stderr


def test_help_exits_0(project: Path) -> None:
    result = ours(["--help"], project)
    assert result.returncode == 0
    assert "-o FILE" in result.stdout and "--deps" in result.stdout and "--package" in result.stdout
    assert result.stderr == ""


# -- -o FILE -------------------------------------------------------------------------------------

@pytest.mark.parametrize("command", COMMANDS)
def test_output_file_is_written_and_parents_created(project: Path, command: str) -> None:
    target = project / "build" / "deep" / "er" / "robot.urdf"
    result = ours(["good.xacro", "-o", str(target.relative_to(project))], project, command=command)
    assert result.returncode == 0, result.stderr
    assert result.stdout == "" and result.stderr == ""
    assert target.read_text(encoding="utf-8") == ours(["good.xacro"], project).stdout
    assert sorted(os.listdir(target.parent)) == ["robot.urdf"]   # no temporary file left


@needs_reference
def test_output_file_equals_the_references_output_file(project: Path) -> None:
    result = ours(["-o", "out/ours.urdf", "proj/urdf/main.xacro"], project)
    expected = reference(["-o", "out_ref/ref.urdf", "proj/urdf/main.xacro"], project)
    assert result.returncode == expected.returncode == 0, result.stderr + expected.stderr
    assert (project / "out" / "ours.urdf").read_bytes() == (project / "out_ref" / "ref.urdf").read_bytes()


def test_output_file_replaces_an_existing_file(project: Path) -> None:
    target = project / "robot.urdf"
    target.write_text("old content\n" * 1000)
    result = ours(["good.xacro", "-o", "robot.urdf"], project)
    assert result.returncode == 0, result.stderr
    assert target.read_text() == ours(["good.xacro"], project).stdout


def test_output_file_absolute_path(project: Path, tmp_path_factory: pytest.TempPathFactory) -> None:
    target = tmp_path_factory.mktemp("elsewhere") / "new" / "robot.urdf"
    result = ours(["good.xacro", "-o", str(target)], project)
    assert result.returncode == 0, result.stderr
    assert target.read_text() == ours(["good.xacro"], project).stdout


@pytest.mark.parametrize("case", [*BROKEN, "no_such_file"])
def test_output_file_is_untouched_on_error(project: Path, case: str) -> None:
    folder = project / "out"
    folder.mkdir()
    target = folder / "robot.urdf"
    original = b"<robot name='previous build'/>\n\x00\xff binary tail"
    target.write_bytes(original)
    os.utime(target, (1_000_000_000, 1_000_000_000))
    before = sorted(os.listdir(folder))
    result = ours([f"{case}.xacro", "-o", "out/robot.urdf"], project)
    check_error(result)
    assert target.read_bytes() == original
    assert target.stat().st_mtime == 1_000_000_000
    assert sorted(os.listdir(folder)) == before
    assert not list(project.glob("**/.xacrokit-*")), "a temporary file was left behind"


def test_output_file_not_created_on_error(project: Path) -> None:
    result = ours(["undefined_property.xacro", "-o", "fresh/robot.urdf"], project)
    check_error(result)
    assert not (project / "fresh" / "robot.urdf").exists()


# Symlinked outputs. These use a link in tmp_path to /proc/self/fd/1 rather than /dev/stdout: while
# the bug below exists, `-o /dev/stdout` with stdout redirected to a file replaces the system's
# /dev/stdout symlink with a regular file (as root).

def test_output_to_a_stdout_link_when_stdout_is_a_pipe(project: Path) -> None:
    link = project / "stdout_link"
    link.symlink_to("/proc/self/fd/1")
    result = ours(["good.xacro", "-o", str(link)], project)
    assert result.returncode == 0, result.stderr
    assert result.stdout == ours(["good.xacro"], project).stdout
    assert link.is_symlink()


def test_output_through_a_symlink_writes_the_target(project: Path) -> None:
    real = project / "real.urdf"
    real.write_text("old\n")
    link = project / "link.urdf"
    link.symlink_to(real.name)
    result = ours(["good.xacro", "-o", "link.urdf"], project)
    assert result.returncode == 0, result.stderr
    assert link.is_symlink()
    assert real.read_text() == ours(["good.xacro"], project).stdout


def test_output_to_a_stdout_link_when_stdout_is_a_file(project: Path) -> None:
    link = project / "stdout_link"
    link.symlink_to("/proc/self/fd/1")
    captured = project / "captured.txt"
    with open(captured, "wb") as out:
        proc = subprocess.run([str(XACRO), "good.xacro", "-o", str(link)], cwd=project, env=clean_env(),
                              stdout=out, stderr=subprocess.PIPE, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert link.is_symlink()
    assert captured.read_text() == ours(["good.xacro"], project).stdout


@needs_reference
def test_reference_writes_through_symlinks(project: Path) -> None:
    real = project / "real.urdf"
    real.write_text("old\n")
    (project / "link.urdf").symlink_to(real.name)
    assert reference(["good.xacro", "-o", "link.urdf"], project).returncode == 0
    assert (project / "link.urdf").is_symlink()
    assert real.read_text() == ours(["good.xacro"], project).stdout


# -- --deps --------------------------------------------------------------------------------------

def test_deps_sorted_space_separated(project: Path) -> None:
    result = ours(["--deps", "proj/urdf/main.xacro"], project)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    # includes are named relative to the including file's folder as xacro computes them
    assert result.stdout == ("proj/urdf/config/dims.yaml proj/urdf/parts/../common/materials.xacro "
                             "proj/urdf/parts/parts.xacro")
    deps = result.stdout.split(" ")
    assert deps == sorted(deps)


@needs_reference
@pytest.mark.parametrize("cwd, file", [(".", "proj/urdf/main.xacro"), ("proj/urdf", "main.xacro"),
                                       (".", "good.xacro")])
def test_deps_are_the_references_sorted(project: Path, cwd: str, file: str) -> None:
    expected = reference(["--deps", file], project / cwd)
    result = ours(["--deps", file], project / cwd)
    assert result.returncode == expected.returncode == 0
    assert result.stdout == " ".join(sorted(set(expected.stdout.split())))
    assert result.stderr == expected.stderr == ""


def test_deps_with_output_file(project: Path) -> None:
    result = ours(["--deps", "proj/urdf/main.xacro", "-o", "deps.txt"], project)
    assert result.returncode == 0 and result.stdout == ""
    assert (project / "deps.txt").read_text() == ours(["--deps", "proj/urdf/main.xacro"], project).stdout


def test_deps_on_error_exits_2(project: Path) -> None:
    check_error(ours(["--deps", "missing_include.xacro"], project))


# -- mappings ------------------------------------------------------------------------------------

@needs_reference
@pytest.mark.parametrize("mappings", [["prefix:=left_"], ["prefix:=left_", "_hidden:=ignored"],
                                      ["_hidden:=ignored"], ["prefix := spaced_"], ["__hidden:=x"]])
def test_mappings_match_reference(project: Path, mappings: list[str]) -> None:
    expected = reference(["good.xacro", *mappings], project)
    assert expected.returncode == 0, expected.stderr
    result = ours(["good.xacro", *mappings], project)
    assert result.returncode == 0, result.stderr
    assert result.stdout == expected.stdout


def test_mapping_sets_an_arg(project: Path) -> None:
    result = ours(["good.xacro", "prefix:=left_"], project)
    assert '<link name="left_base">' in result.stdout and '<link name="left_top">' in result.stdout
    # mappings may come before the file
    assert ours(["prefix:=left_", "good.xacro"], project).stdout == result.stdout


def test_private_mappings_are_ignored(project: Path) -> None:
    plain = ours(["good.xacro"], project)
    private = ours(["good.xacro", "_hidden:=changed", "_other:=1"], project)
    assert private.returncode == 0, private.stderr
    assert private.stdout == plain.stdout
    assert '<link name="hidden_kept"/>' in private.stdout
    assert private.stderr == ""


# -- verbosity -----------------------------------------------------------------------------------

def test_warning_without_q(project: Path) -> None:
    result = ours(["pi.xacro"], project)
    assert result.returncode == 0
    assert "redefining global symbol: pi" in result.stderr
    assert '<link name="l3"/>' in result.stdout


@needs_reference
def test_reference_warns_too(project: Path) -> None:
    expected = reference(["pi.xacro"], project)
    assert expected.returncode == 0
    assert "redefining global symbol: pi" in expected.stderr
    assert ours(["pi.xacro"], project).stdout == expected.stdout


@pytest.mark.parametrize("quiet", [["-q"], ["--verbosity", "0"], ["--verbosity=0"]])
def test_q_suppresses_warnings(project: Path, quiet: list[str]) -> None:
    result = ours([*quiet, "pi.xacro"], project)
    assert result.returncode == 0
    assert result.stderr == ""
    assert result.stdout == ours(["pi.xacro"], project).stdout


WARNED = ('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
          '  <xacro:property name="x" value="1000"/>\n'
          '  <link name="${x is 1000}"/>\n'
          '</robot>\n')


def test_pythons_compiler_warning_is_ours_and_located(tmp_path: Path) -> None:
    """Python's SyntaxWarning about an expression comes as our warning at the expression
    (the reference lets Python print `<expression>:1: SyntaxWarning: ...`)."""
    (tmp_path / "w.xacro").write_text(WARNED)
    result = ours(["w.xacro"], tmp_path)
    assert result.returncode == 0
    assert result.stderr == (
        'w.xacro:3:15: warning: "is" with a literal. Did you mean "=="?\n'
        '    3 |   <link name="${x is 1000}"/>\n'
        '      |               ^' + '~' * (len('${x is 1000}') - 1) + '\n'
        "  when compiling expression 'x is 1000'\n")
    assert ours(["-q", "w.xacro"], tmp_path).stderr == ""


@needs_reference
def test_reference_gets_the_same_compiler_warning(tmp_path: Path) -> None:
    (tmp_path / "w.xacro").write_text(WARNED)
    expected = reference(["w.xacro"], tmp_path)
    assert expected.returncode == 0
    assert 'SyntaxWarning: "is" with a literal. Did you mean "=="?' in expected.stderr
    assert ours(["w.xacro"], tmp_path).stdout == expected.stdout


def test_v_on_a_clean_file_is_silent(project: Path) -> None:
    result = ours(["-v", "good.xacro"], project)
    assert result.returncode == 0
    assert result.stderr == ""
    assert result.stdout == ours(["good.xacro"], project).stdout


# -- -i / --inorder, --root-dir, --package -------------------------------------------------------

NOTICE = "xacro: in-order processing became default in ROS Melodic. You can drop the option.\n"


@pytest.mark.parametrize("option", ["-i", "--inorder"])
def test_inorder_prints_notice_and_succeeds(project: Path, option: str) -> None:
    result = ours([option, "good.xacro"], project)
    assert result.returncode == 0
    assert result.stderr == NOTICE
    assert result.stdout == ours(["good.xacro"], project).stdout


@needs_reference
def test_inorder_notice_is_the_references(project: Path) -> None:
    expected = reference(["--inorder", "good.xacro"], project)
    result = ours(["--inorder", "good.xacro"], project)
    assert expected.returncode == result.returncode == 0
    assert result.stderr == expected.stderr
    assert result.stdout == expected.stdout


def test_root_dir(project: Path) -> None:
    direct = ours(["good.xacro"], project)
    elsewhere = project / "proj"
    result = ours(["--root-dir", str(project), "good.xacro"], elsewhere)
    assert result.returncode == 0, result.stderr
    assert result.stdout == direct.stdout
    # without it the file is not found from there
    check_error(ours(["good.xacro"], elsewhere))


@needs_reference
def test_root_dir_with_includes_matches_reference(project: Path) -> None:
    args = ["--root-dir", "proj/urdf", "parts/parts.xacro"]
    expected = reference(args, project)
    assert expected.returncode == 0, expected.stderr
    result = ours(args, project)
    assert result.returncode == 0, result.stderr
    assert result.stdout == expected.stdout


PACKAGE_TOP = """\
<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="pkg_bot">
  <xacro:include filename="$(find my_parts)/urdf/wheel.xacro"/>
  <xacro:wheel name="left"/>
  <link name="mesh_link">
    <visual><geometry><mesh filename="file://$(find my_parts)/meshes/body.stl"/></geometry></visual>
  </link>
</robot>
"""
PACKAGE_WHEEL = """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="wheel" params="name"><link name="${name}_wheel"/></xacro:macro>
</robot>
"""


@pytest.fixture
def package_setup(tmp_path: Path) -> tuple[Path, Path]:
    """A package my_parts outside any workspace of the top file, exposed through an ament prefix."""
    parts = tmp_path / "somewhere" / "my_parts_src"
    (parts / "urdf").mkdir(parents=True)
    (parts / "package.xml").write_text("<package format='3'><name>my_parts</name><version>1.0.0</version>"
                                       "<description>d</description><maintainer email='a@b.c'>m</maintainer>"
                                       "<license>BSD</license></package>\n")
    (parts / "urdf" / "wheel.xacro").write_text(PACKAGE_WHEEL)
    prefix = tmp_path / "prefix"
    index = prefix / "share" / "ament_index" / "resource_index" / "packages"
    index.mkdir(parents=True)
    (index / "my_parts").touch()
    (prefix / "share" / "my_parts").symlink_to(parts)
    top = tmp_path / "robot"
    top.mkdir()
    (top / "robot.xacro").write_text(PACKAGE_TOP)
    return top, prefix


def test_package_option_makes_find_work_without_ros(package_setup: tuple[Path, Path]) -> None:
    top, prefix = package_setup
    folder = prefix / "share" / "my_parts"
    # no ROS environment at all: clean_env() has PATH, HOME and LANG only
    check_error(ours(["robot.xacro"], top))
    result = ours(["--package", f"my_parts={folder}", "robot.xacro"], top)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert '<link name="left_wheel"/>' in result.stdout
    assert f'filename="file://{folder}/meshes/body.stl"' in result.stdout


def test_package_option_is_repeatable_and_wins(package_setup: tuple[Path, Path], tmp_path: Path) -> None:
    top, prefix = package_setup
    other = tmp_path / "other_parts"
    (other / "urdf").mkdir(parents=True)
    (other / "urdf" / "wheel.xacro").write_text(PACKAGE_WHEEL.replace("_wheel", "_roller"))
    result = ours(["--package", "unused=/nowhere", "--package", f"my_parts={other}", "robot.xacro"], top,
                  {"AMENT_PREFIX_PATH": str(prefix)})
    assert result.returncode == 0, result.stderr
    assert '<link name="left_roller"/>' in result.stdout
    assert f"file://{other}/meshes/body.stl" in result.stdout


@needs_reference
def test_package_option_matches_reference_with_ament_index(package_setup: tuple[Path, Path]) -> None:
    top, prefix = package_setup
    expected = reference(["robot.xacro"], top, {"AMENT_PREFIX_PATH": str(prefix)})
    assert expected.returncode == 0, expected.stderr
    result = ours(["--package", f"my_parts={prefix / 'share' / 'my_parts'}", "robot.xacro"], top)
    assert result.returncode == 0, result.stderr
    assert result.stdout == expected.stdout
    # and through the ament index, as the reference does it
    assert ours(["robot.xacro"], top, {"AMENT_PREFIX_PATH": str(prefix)}).stdout == expected.stdout


def test_find_of_unknown_package_is_an_error(package_setup: tuple[Path, Path]) -> None:
    top, _ = package_setup
    result = ours(["--package", "other=/tmp", "robot.xacro"], top)
    check_error(result)
    assert "my_parts" in result.stderr
