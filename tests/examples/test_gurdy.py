"""The bundled Gurdy example (examples/gurdy): it expands cleanly, is a valid URDF, its mesh files
exist, it matches the reference byte for byte, and its launch files point at it."""

from __future__ import annotations

import re
import shutil
import subprocess
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pytest

import xacrokit
from support.runs import ROOT, clean_env, environment, reference_available, run_reference, tree_digest

GURDY = ROOT / "examples" / "gurdy"
TOP = "robot/gurdy.urdf.xacro"
PACKAGE = "gurdy_description"


@pytest.fixture(scope="module")
def expansion() -> xacrokit.Result:
    warnings: list = []
    with environment(GURDY, clean_env()):
        result = xacrokit.expand_file(TOP, on_warning=warnings.append)
        text = result.text
    assert text
    return result


@pytest.fixture(scope="module")
def urdf(expansion: xacrokit.Result) -> str:
    return expansion.text


def test_package_name_is_gurdy_description() -> None:
    root = ElementTree.parse(GURDY / "package.xml").getroot()
    assert root.findtext("name") == PACKAGE


def test_expands_without_warnings(expansion: xacrokit.Result) -> None:
    assert expansion.diagnostics == [], [d.render() for d in expansion.diagnostics]


def test_command_line_expansion_is_silent(tmp_path: Path) -> None:
    xacro = ROOT / ".venv" / "bin" / "xacro"
    if not xacro.exists():
        pytest.skip("the xacro console script is not installed in .venv")
    proc = subprocess.run([str(xacro), TOP], cwd=GURDY, env=clean_env(), capture_output=True, timeout=60)
    assert proc.returncode == 0
    assert proc.stderr == b""
    assert proc.stdout.startswith(b'<?xml version="1.0" ?>')


def test_structure(urdf: str) -> None:
    root = ElementTree.fromstring(urdf.encode())
    assert root.tag == "robot" and root.get("name") == "gurdy"
    links = [link.get("name") for link in root.findall("link")]
    joints = root.findall("joint")
    assert len(links) == 11 and len(set(links)) == 11
    assert len(joints) == 10
    assert sum(1 for j in joints if j.get("type") == "revolute") == 6
    assert len(root.findall("transmission")) == 6
    assert "base_link" in links and "head_link" in links
    # every joint connects two links that exist
    for joint in joints:
        assert joint.find("parent").get("link") in links
        assert joint.find("child").get("link") in links
    # no xacro left over
    assert "<xacro:" not in urdf and "xmlns:xacro" not in urdf
    assert "${" not in urdf and "$(" not in urdf


def test_deps(expansion: xacrokit.Result) -> None:
    assert expansion.deps == ["robot/gurdy.gazebo.xacro", "robot/gurdy_materials.xacro"]


@pytest.mark.skipif(shutil.which("check_urdf") is None, reason="check_urdf (liburdfdom-tools) not installed")
def test_check_urdf_accepts_it(urdf: str, tmp_path: Path) -> None:
    file = tmp_path / "gurdy.urdf"
    file.write_text(urdf, encoding="utf-8")
    proc = subprocess.run(["check_urdf", str(file)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    out = proc.stdout
    assert "robot name is: gurdy" in out
    assert "Successfully Parsed XML" in out
    assert re.search(r"^root Link: base_link has 1 child\(ren\)$", out, re.M)
    children = re.findall(r"^\s+child\(\d+\):\s+(\S+)$", out, re.M)
    # the tree check_urdf prints: the root plus one line per child link, i.e. one per joint
    assert len(children) == 10
    assert len({"base_link", *children}) == 11


def test_every_package_file_exists(urdf: str) -> None:
    uris = re.findall(r"package://([^/\"]+)/([^\"]+)", urdf)
    assert uris, "Gurdy references its meshes through package:// URIs"
    for package, relative in uris:
        assert package == PACKAGE
        assert (GURDY / relative).is_file(), f"package://{package}/{relative} does not exist"
    meshes = {relative for _, relative in uris}
    assert meshes == {f"meshes/gurdy_{part}.stl" for part in ("head", "upperleg", "lowerleg", "foot")}


@pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built")
def test_byte_identical_to_reference(urdf: str) -> None:
    env = clean_env()
    reference = run_reference([TOP], GURDY, env, tree_digest(GURDY / "robot"))
    assert reference.returncode == 0, reference.stderr
    assert reference.stderr == ""
    assert urdf == reference.stdout


@pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built")
def test_byte_identical_to_reference_from_the_robot_folder() -> None:
    folder = GURDY / "robot"
    env = clean_env()
    reference = run_reference(["gurdy.urdf.xacro"], folder, env, tree_digest(folder))
    assert reference.returncode == 0, reference.stderr
    with environment(folder, env):
        ours = xacrokit.process_file("gurdy.urdf.xacro")
    assert ours == reference.stdout


def test_ros1_launch_file_references_the_xacro() -> None:
    launch = GURDY / "launch" / "spawn_gurdy_xacro.launch"
    assert launch.is_file()
    root = ElementTree.parse(launch).getroot()
    assert root.tag == "launch"
    params = [p for p in root.iter("param") if p.get("name") == "robot_description"]
    assert len(params) == 1
    command = params[0].get("command")
    # run by roslaunch: `$(find xacro)/xacro` is the xacro package's executable
    assert re.match(r"(\$\(find xacro\)/)?xacro ", command), command
    assert f"$(find {PACKAGE})/{TOP}" in command
    assert (GURDY / TOP).is_file()


def test_ros2_launch_file_references_the_xacro() -> None:
    launch = GURDY / "launch" / "display.launch.py"
    assert launch.is_file()
    text = launch.read_text()
    compile(text, str(launch), "exec")   # valid Python (not run: it needs ROS 2)
    assert f"FindPackageShare('{PACKAGE}')" in text
    parts = TOP.split("/")
    assert f"'{parts[0]}', '{parts[1]}'" in text
    assert "Command(['xacro '" in text


def test_cmakelists_installs_the_folders() -> None:
    text = (GURDY / "CMakeLists.txt").read_text()
    for folder in ("robot", "meshes", "launch"):
        assert folder in text
