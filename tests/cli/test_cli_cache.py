"""The compile cache (`--cache DIR`, `XACROKIT_CACHE`): hits, every kind of miss, corrupt entries.

A hit is recognised by planting a marker in the stored output: only a run answered from the
cache can print it. Every change of an input must make the marker disappear.
"""

from __future__ import annotations

import marshal
import os
import subprocess
import sys
from pathlib import Path

import pytest

from support.runs import clean_env, run_ours

XACRO = Path(sys.executable).parent / "xacro"
MARKER = "<!-- answered from the cache -->"

ROBOT = """<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:arg name="side" default="left"/>
  <xacro:property name="conf" value="${xacro.load_yaml('conf.yaml')}"/>
  <xacro:include filename="part.xacro"/>
  <xacro:include filename="extra/*.xacro"/>
  <link name="$(arg side)_${conf['size']}_$(optenv XK_SUFFIX none)"/>
  <mesh filename="$(find mypkg)/m.stl"/>
  ${xacro.warning('careful')}
</robot>
"""


@pytest.fixture
def project(tmp_path: Path) -> Path:
    (tmp_path / "robot.xacro").write_text(ROBOT)
    (tmp_path / "part.xacro").write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><part/></robot>\n')
    (tmp_path / "conf.yaml").write_text("size: 3\n")
    (tmp_path / "extra").mkdir()
    (tmp_path / "extra" / "a.xacro").write_text('<robot><a/></robot>\n')
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "package.xml").write_text("<package><name>mypkg</name></package>\n")
    (tmp_path / "pkg2").mkdir()
    return tmp_path


def run(project: Path, *args: str, env: dict[str, str] | None = None):
    argv = ["robot.xacro", "--package", "mypkg=pkg", "--cache", "cache", *args]
    return run_ours(argv, project, clean_env(env))


def entries(project: Path) -> list[Path]:
    return sorted((project / "cache").rglob("*.entry"))


def plant_marker(project: Path) -> None:
    """Make every stored output recognisable (its recorded inputs stay as they were)."""
    for path in entries(project):
        entry = marshal.loads(path.read_bytes())
        entry["output"] = MARKER + entry["output"]
        path.write_bytes(marshal.dumps(entry))


def primed(project: Path, *args: str, env: dict[str, str] | None = None) -> str:
    first = run(project, *args, env=env)
    assert first.returncode == 0, first.stderr
    plant_marker(project)
    return first.stdout


def test_a_second_identical_run_is_answered_from_the_cache(project: Path) -> None:
    expected = primed(project)
    second = run(project)
    assert second.returncode == 0
    assert second.stdout == MARKER + expected
    assert len(entries(project)) == 1


def test_the_cached_output_equals_an_uncached_run(project: Path) -> None:
    cached = run(project).stdout
    plain = run_ours(["robot.xacro", "--package", "mypkg=pkg"], project, clean_env())
    assert cached == plain.stdout
    assert run(project).stdout == plain.stdout


def test_warnings_are_replayed_on_a_hit(project: Path) -> None:
    first = run(project)
    assert "careful" in first.stderr
    plant_marker(project)
    second = run(project)
    assert second.stdout.startswith(MARKER)
    assert second.stderr == first.stderr


@pytest.mark.parametrize("change", ["input", "include", "yaml", "glob_new", "glob_removed"])
def test_a_changed_file_is_a_miss(project: Path, change: str) -> None:
    primed(project)
    if change == "input":
        (project / "robot.xacro").write_text(ROBOT.replace("<mesh", "<new/><mesh"))
    elif change == "include":
        (project / "part.xacro").write_text('<robot><part changed="1"/></robot>\n')
    elif change == "yaml":
        (project / "conf.yaml").write_text("size: 4\n")
    elif change == "glob_new":
        (project / "extra" / "b.xacro").write_text('<robot><b/></robot>\n')
    else:
        (project / "extra" / "a.xacro").unlink()
    again = run(project)
    assert again.returncode == 0, again.stderr
    assert MARKER not in again.stdout


def test_same_size_and_time_but_different_content_is_a_miss(project: Path) -> None:
    primed(project)
    part = project / "part.xacro"
    stat = part.stat()
    part.write_text(part.read_text().replace("part", "trap"))
    os.utime(part, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    again = run(project)
    assert MARKER not in again.stdout
    assert "<trap/>" in again.stdout


def test_a_different_argument_is_a_different_entry(project: Path) -> None:
    primed(project)
    other = run(project, "side:=right")
    assert MARKER not in other.stdout
    assert "right_3" in other.stdout
    assert len(entries(project)) == 2


def test_a_changed_environment_variable_that_was_read_is_a_miss(project: Path) -> None:
    primed(project)
    again = run(project, env={"XK_SUFFIX": "x"})
    assert MARKER not in again.stdout
    assert "left_3_x" in again.stdout


def test_an_environment_variable_never_read_does_not_matter(project: Path) -> None:
    primed(project)
    again = run(project, env={"SOMETHING_ELSE": "x"})
    assert again.stdout.startswith(MARKER)


def test_a_package_that_moved_is_a_miss(project: Path) -> None:
    (project / "pkg2" / "package.xml").write_text("<package><name>mypkg</name></package>\n")
    argv = ["robot.xacro", "--cache", "cache"]
    env = clean_env({"ROS_PACKAGE_PATH": str(project / "pkg")})
    assert run_ours(argv, project, env).returncode == 0
    plant_marker(project)
    assert run_ours(argv, project, env).stdout.startswith(MARKER)
    moved = run_ours(argv, project, clean_env({"ROS_PACKAGE_PATH": str(project / "pkg2")}))
    assert MARKER not in moved.stdout
    assert "pkg2/m.stl" in moved.stdout


def test_a_corrupt_entry_is_ignored_and_rewritten(project: Path) -> None:
    expected = run(project).stdout
    (entry,) = entries(project)
    entry.write_bytes(b"\x00garbage")
    again = run(project)
    assert again.returncode == 0
    assert again.stdout == expected
    assert marshal.loads(entry.read_bytes())["output"] == expected


def test_an_entry_of_the_wrong_shape_is_ignored(project: Path) -> None:
    expected = run(project).stdout
    (entry,) = entries(project)
    entry.write_bytes(marshal.dumps({"format": 1, "files": {"x": 1}, "globs": {}, "env": {},
                                     "packages": {}, "output": "WRONG", "messages": ""}))
    assert run(project).stdout == expected


def test_environment_variable_selects_the_cache(project: Path) -> None:
    argv = ["robot.xacro", "--package", "mypkg=pkg"]
    env = clean_env({"XACROKIT_CACHE": str(project / "envcache")})
    assert run_ours(argv, project, env).returncode == 0
    assert list((project / "envcache").rglob("*.entry"))


def test_errors_are_not_cached(project: Path) -> None:
    (project / "robot.xacro").write_text("<robot><unclosed></robot>\n")
    assert run(project).returncode == 2
    assert entries(project) == []
    assert run(project).returncode == 2


def test_deps_and_verbose_runs_bypass_the_cache(project: Path) -> None:
    primed(project)
    deps = run(project, "--deps")
    assert MARKER not in deps.stdout and "part.xacro" in deps.stdout
    assert MARKER not in run(project, "-vv").stdout


def test_hit_writes_the_output_file(project: Path) -> None:
    primed(project, "-o", "out.urdf")
    assert run(project, "-o", "out.urdf").returncode == 0
    assert (project / "out.urdf").read_text().startswith(MARKER)


def test_unwritable_cache_folder_does_not_fail_the_run(project: Path) -> None:
    (project / "cache").write_text("a file, not a folder")
    result = run(project)
    assert result.returncode == 0
    assert "<robot" in result.stdout


def test_concurrent_writers_leave_one_valid_entry(project: Path) -> None:
    argv = [str(XACRO), "robot.xacro", "--package", "mypkg=pkg", "--cache", "cache"]
    procs = [subprocess.Popen(argv, cwd=project, env=clean_env(), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE) for _ in range(6)]
    outputs = {p.communicate(timeout=120)[0] for p in procs}
    assert all(p.returncode == 0 for p in procs)
    assert len(outputs) == 1
    (entry,) = entries(project)
    assert marshal.loads(entry.read_bytes())["output"].encode() == outputs.pop()
    assert not list((project / "cache").rglob("*.tmp"))


def test_the_installed_command_hits_without_argparse(project: Path) -> None:
    argv = [str(XACRO), "robot.xacro", "--package", "mypkg=pkg", "--cache", "cache"]
    first = subprocess.run(argv, cwd=project, env=clean_env(), capture_output=True, text=True, timeout=60)
    assert first.returncode == 0, first.stderr
    plant_marker(project)
    # the expansion ends with os._exit (no teardown): report what is loaded there
    code = (f"import os, sys; sys.argv = {[str(a) for a in argv]!r}; import runpy\n"
            "real_exit = os._exit\n"
            "def report(code):\n"
            "    print('LOADED', 'argparse' in sys.modules, 'xacrokit.expander' in sys.modules, file=sys.stderr)\n"
            "    sys.stderr.flush()\n    real_exit(code)\n"
            "os._exit = report\n"
            "runpy.run_path(sys.argv[0], run_name='__main__')\n")
    second = subprocess.run([sys.executable, "-c", code], cwd=project, env=clean_env(),
                            capture_output=True, text=True, timeout=60)
    assert second.stdout.startswith(MARKER)
    assert "LOADED False False" in second.stderr
