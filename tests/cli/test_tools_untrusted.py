"""Every tool that reads a xacro file honours --untrusted and --allow-dir like the expansion does."""

from __future__ import annotations

from pathlib import Path

import pytest

from xacrokit.cli import main
from xacrokit.view_session import Preview, Source

ROBOT = """<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:include filename="../outside/part.xacro"/>
  <link name="base"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>
"""
PART = '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="part"/></robot>\n'
TOOLS = [["check", "--skip-meshes"], ["graph"], ["info"], ["lint"], ["args"], ["refactor", "--dry-run"]]


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    (tmp_path / "robot").mkdir()
    (tmp_path / "outside").mkdir()
    (tmp_path / "robot" / "robot.xacro").write_text(ROBOT)
    (tmp_path / "outside" / "part.xacro").write_text(PART)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def run(args: list[str]) -> tuple[int, str, str]:
    import io
    out, err = io.StringIO(), io.StringIO()
    code = main(args, out, err)
    return code, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("tool", TOOLS, ids=lambda t: t[0])
def test_untrusted_refuses_a_file_outside_the_folder(project: Path, tool: list[str]) -> None:
    code, out, err = run([tool[0], "robot/robot.xacro", "--untrusted", *tool[1:]])
    assert code == 2
    assert "outside" in err and "untrusted" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("tool", TOOLS, ids=lambda t: t[0])
def test_allow_dir_lets_it_in(project: Path, tool: list[str]) -> None:
    code, out, err = run([tool[0], "robot/robot.xacro", "--untrusted", "--allow-dir", "outside",
                          *tool[1:]])
    assert code in (0, 1), err   # lint may have findings, check may warn
    assert "untrusted" not in err


@pytest.mark.parametrize("tool", TOOLS, ids=lambda t: t[0])
def test_trusted_by_default(project: Path, tool: list[str]) -> None:
    code, out, err = run([tool[0], "robot/robot.xacro", *tool[1:]])
    assert code in (0, 1), err


def test_view_session_expands_with_the_given_settings(project: Path) -> None:
    refused = Preview(Source("robot/robot.xacro", settings={"trusted": False}))
    assert refused.refresh() is False
    allowed = Preview(Source("robot/robot.xacro", settings={"trusted": False,
                                                            "allow_dirs": [str(project / "outside")]}))
    assert allowed.refresh() is True


def test_untrusted_check_does_not_look_at_meshes_outside(project: Path) -> None:
    (project / "outside" / "m.stl").write_text("solid m\nendsolid m\n")
    (project / "robot" / "mesh.xacro").write_text(
        '<robot name="r"><link name="a"><visual><geometry><mesh filename="../outside/m.stl"/>'
        '</geometry></visual></link></robot>\n')
    code, out, err = run(["check", "robot/mesh.xacro", "--untrusted"])
    assert code == 1
    assert "outside the folders an untrusted file may read" in out + err
    code, out, err = run(["check", "robot/mesh.xacro"])
    assert "outside the folders" not in out + err
