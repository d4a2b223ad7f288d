"""A real ROS 1 launch client: Debian's `roslaunch --dump-params FILE.launch`.

roslaunch evaluates `<param name="robot_description" command="..."/>` by itself (no ROS master is
needed for --dump-params): it resolves `$(find pkg)` through rospkg, i.e. ROS_PACKAGE_PATH, then
`shlex.split`s the command and runs it with `subprocess.Popen` (no shell, the PATH lookup of
`xacro` is the operating system's, stderr is inherited, a non-zero exit status is an error). It
prints the parameters as YAML. Its exit status is 0 even when loading fails (a failing command,
an unknown package): the failure is only "Unable to load file ..." on stderr and nothing on
stdout, so that is what these tests check. `$(find xacro)/xacro` is special: a `$(find pkg)` followed by a
path is first tried as an executable (catkin's libexec folders, then the file under the
package's folder, which must be executable), then as a file under share/.

Each launch file is run twice, once with our venv's bin first on PATH and once with the
reference's, and the `robot_description` values must be equal. Skipped when roslaunch is not
installed or cannot run.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

from support.corpus import Robot, robots
from support.runs import CORPUS, ROOT, clean_env, reference_available

OURS_BIN = ROOT / ".venv" / "bin"
REFERENCE_BIN = ROOT / ".venv-ref" / "bin"
EXAMPLES = ROOT / "examples"
GURDY_LAUNCH = EXAMPLES / "gurdy" / "launch" / "spawn_gurdy_xacro.launch"
IMPLEMENTATIONS = {"ours": OURS_BIN, "reference": REFERENCE_BIN}


def roslaunch_problem() -> str | None:
    if shutil.which("roslaunch") is None:
        return "roslaunch (python3-roslaunch) is not installed"
    try:
        proc = subprocess.run(["roslaunch", "--help"], capture_output=True, timeout=60,
                              env=clean_env({"ROS_HOME": "/tmp", "ROS_LOG_DIR": "/tmp"}))
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"roslaunch cannot run: {exc}"
    if proc.returncode != 0 or b"--dump-params" not in proc.stdout:
        return f"roslaunch cannot run: {proc.stderr.decode(errors='replace')[-300:]}"
    return None


PROBLEM = roslaunch_problem()
pytestmark = [
    pytest.mark.skipif(PROBLEM is not None, reason=PROBLEM or ""),
    pytest.mark.skipif(not (OURS_BIN / "xacro").exists(), reason="the xacro console script is not in .venv"),
]
needs_reference = pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built")


def xacro_shim(folder: Path, implementation: str, marker: Path) -> Path:
    """A throwaway ROS package named `xacro` whose `xacro` executable runs the chosen implementation."""
    package = folder / f"shim_{implementation}" / "xacro"
    package.mkdir(parents=True)
    (package / "package.xml").write_text(
        '<?xml version="1.0"?>\n<package format="2">\n  <name>xacro</name>\n  <version>2.1.1</version>\n'
        '  <description>test shim</description>\n  <maintainer email="t@example.org">t</maintainer>\n'
        '  <license>BSD</license>\n</package>\n')
    script = package / "xacro"
    target = IMPLEMENTATIONS[implementation] / "xacro"
    script.write_text(f'#!/bin/sh\necho "$0 $*" >> "{marker}"\nexec "{target}" "$@"\n')
    script.chmod(0o755)
    return package.parent


def dump_params(launch: Path, implementation: str, tmp_path: Path, package_path: list[Path],
                extra_env: dict[str, str] | None = None, args: list[str] | None = None) -> subprocess.CompletedProcess:
    """`roslaunch --dump-params` with `implementation`'s bin first on PATH."""
    home = tmp_path / f"home_{implementation}"
    (home / "log").mkdir(parents=True, exist_ok=True)
    env = clean_env({
        "PATH": f"{IMPLEMENTATIONS[implementation]}:/usr/local/bin:/usr/bin:/bin",
        "HOME": str(home),
        "ROS_HOME": str(home / ".ros"),
        "ROS_LOG_DIR": str(home / "log"),
        "ROS_PACKAGE_PATH": ":".join(str(p) for p in package_path),
        **(extra_env or {}),
    })
    return subprocess.run(["roslaunch", "--dump-params", str(launch), *(args or [])], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=600)


def failed(proc: subprocess.CompletedProcess) -> bool:
    return proc.returncode != 0 or "Unable to load file" in proc.stderr or not proc.stdout.strip()


def robot_description(proc: subprocess.CompletedProcess) -> str:
    assert not failed(proc), proc.stderr[-3000:]
    params = yaml.safe_load(proc.stdout)
    assert isinstance(params, dict), proc.stdout[:500]
    value = params["/robot_description"]
    assert isinstance(value, str)
    return value


def test_roslaunch_dump_params_works_here(tmp_path: Path) -> None:
    """The harness itself: a launch file with a plain value and no xacro."""
    launch = tmp_path / "plain.launch"
    launch.write_text('<launch><param name="robot_description" value="&lt;robot name=&quot;x&quot;/&gt;"/>'
                      '<param name="answer" value="42"/></launch>\n')
    proc = dump_params(launch, "ours", tmp_path, [tmp_path])
    assert not failed(proc), proc.stderr
    assert yaml.safe_load(proc.stdout) == {"/robot_description": '<robot name="x"/>', "/answer": 42}


def test_command_uses_xacro_from_path(tmp_path: Path) -> None:
    """`command="xacro ..."` runs the first `xacro` on PATH: ours here."""
    robot = tmp_path / "pkg" / "robot.xacro"
    robot.parent.mkdir()
    robot.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">'
                     '<xacro:arg name="n" default="d"/><link name="$(arg n)"/></robot>\n')
    launch = tmp_path / "path.launch"
    launch.write_text(f'<launch><arg name="n" default="from_launch"/>'
                      f'<param name="robot_description" command="xacro \'{robot}\' n:=$(arg n)"/></launch>\n')
    ours = robot_description(dump_params(launch, "ours", tmp_path, [tmp_path]))
    assert '<link name="from_launch"/>' in ours
    assert f"autogenerated by xacro from {robot}" in ours
    overridden = robot_description(dump_params(launch, "ours", tmp_path, [tmp_path], args=["n:=cli"]))
    assert '<link name="cli"/>' in overridden


# -- Gurdy: the example's own ROS 1 launch file ----------------------------------------------------

@needs_reference
def test_gurdy_launch_file_with_find_xacro(tmp_path: Path) -> None:
    """spawn_gurdy_xacro.launch runs `$(find xacro)/xacro`: a `xacro` package is put on ROS_PACKAGE_PATH."""
    values = {}
    for implementation in IMPLEMENTATIONS:
        marker = tmp_path / f"ran_{implementation}.txt"
        shim = xacro_shim(tmp_path, implementation, marker)
        proc = dump_params(GURDY_LAUNCH, implementation, tmp_path, [shim, EXAMPLES])
        values[implementation] = robot_description(proc)
        # the shim really was what roslaunch ran for $(find xacro)/xacro
        ran = marker.read_text()
        assert f"{shim}/xacro/xacro " in ran
        assert ran.rstrip().endswith(f"{EXAMPLES / 'gurdy'}/robot/gurdy.urdf.xacro")
    assert values["ours"] == values["reference"]
    assert values["ours"].startswith('<?xml version="1.0" ?>')
    assert '<robot name="gurdy">' in values["ours"]


def test_gurdy_launch_file_needs_a_xacro_package(tmp_path: Path) -> None:
    """Without a `xacro` package, `$(find xacro)` fails in roslaunch itself, before any xacro runs."""
    proc = dump_params(GURDY_LAUNCH, "ours", tmp_path, [EXAMPLES])
    assert failed(proc)
    assert proc.stdout == ""
    assert f"Unable to load file {GURDY_LAUNCH}: xacro" in proc.stderr   # rospkg's ResourceNotFound
    assert f"ROS path [0]={EXAMPLES}" in proc.stderr


@needs_reference
def test_gurdy_with_xacro_on_path(tmp_path: Path) -> None:
    launch = tmp_path / "gurdy.launch"
    launch.write_text('<launch>\n  <param name="robot_description"\n'
                      '         command="xacro \'$(find gurdy_description)/robot/gurdy.urdf.xacro\'"/>\n</launch>\n')
    values = {impl: robot_description(dump_params(launch, impl, tmp_path, [EXAMPLES]))
              for impl in IMPLEMENTATIONS}
    assert values["ours"] == values["reference"]
    # and it is what the command prints for the same (absolute) path
    direct = subprocess.run([str(OURS_BIN / "xacro"), str(EXAMPLES / "gurdy" / "robot" / "gurdy.urdf.xacro")],
                            capture_output=True, text=True, env=clean_env(), timeout=60)
    assert direct.returncode == 0
    assert values["ours"] == direct.stdout


def test_broken_xacro_fails_the_launch(tmp_path: Path) -> None:
    broken = tmp_path / "broken.xacro"
    broken.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="${nope}"/></robot>\n')
    launch = tmp_path / "broken.launch"
    launch.write_text(f'<launch><param name="robot_description" command="xacro \'{broken}\'"/></launch>\n')
    proc = dump_params(launch, "ours", tmp_path, [tmp_path])
    assert failed(proc)
    assert proc.stdout == ""
    assert "Cannot load command parameter [robot_description]" in proc.stderr
    assert "returned with code [2]" in proc.stderr
    assert "nope" in proc.stderr           # our message reaches the user through roslaunch's stderr
    assert "Traceback" not in proc.stderr.split("Cannot load command parameter")[0]


# -- corpus robots through a launch file -----------------------------------------------------------

LAUNCH_ROBOTS = [r for r in robots() if r.id in ("ur5_ros1", "panda_franka_ros", "husky")]


def corpus_launch(robot: Robot, folder: Path) -> Path:
    package, _, relative = robot.top.partition("/")
    args = "".join(f'  <arg name="{k}" default="{v}"/>\n' for k, v in robot.args.items())
    mappings = "".join(f" {k}:=$(arg {k})" for k in robot.args)
    launch = folder / f"{robot.id}.launch"
    launch.write_text(f'<launch>\n{args}  <param name="robot_description"\n'
                      f'         command="xacro \'$(find {package})/{relative}\'{mappings}"/>\n</launch>\n')
    return launch


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
def test_three_corpus_robots_were_found() -> None:
    assert [r.id for r in LAUNCH_ROBOTS] == ["husky", "panda_franka_ros", "ur5_ros1"]


@needs_reference
@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
@pytest.mark.parametrize("robot", LAUNCH_ROBOTS, ids=[r.id for r in LAUNCH_ROBOTS])
def test_corpus_robot_through_roslaunch(robot: Robot, tmp_path: Path) -> None:
    launch = corpus_launch(robot, tmp_path)
    # ours: ROS 1 style, packages only through ROS_PACKAGE_PATH (which roslaunch uses as well);
    # the reference resolves the $(find) inside the xacro files through the ament index only
    ours = robot_description(dump_params(launch, "ours", tmp_path, [robot.src]))
    ament = {"AMENT_PREFIX_PATH": robot.env()["AMENT_PREFIX_PATH"]}
    reference = robot_description(dump_params(launch, "reference", tmp_path, [robot.src], ament))
    assert ours == reference
    assert f"autogenerated by xacro from {robot.src / robot.top}" in ours
    assert ours.count("<link ") == robot.meta["links"]
    # with the ament index as well (ROS 2 style), ours gives the same
    assert robot_description(dump_params(launch, "ours", tmp_path, [robot.src], ament)) == ours
