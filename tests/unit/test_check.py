"""Unit tests for xacrokit.check: the API, each model check's edge cases, and the command."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from xacrokit.api import expand_string
from xacrokit.check import CHECKS, check_file, check_result, file_locator, main
from xacrokit.cli import main as cli_main
from xacrokit.packages import PackageResolver

INERTIAL = '<inertial><mass value="1"/><inertia ixx="{ixx}" ixy="{ixy}" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial>'


def robot(*parts: str) -> str:
    return '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">' + "".join(parts) + "</robot>"


def link(name: str, body: str = "", massive: bool = True) -> str:
    inertial = INERTIAL.format(ixx=1, ixy=0, iyy=1, izz=1) if massive else ""
    return f'<link name="{name}">{inertial}{body}</link>'


def joint(name: str, parent: str, child: str, kind: str = "fixed", body: str = "") -> str:
    return f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{body}</joint>'


def findings(text: str, skip_meshes: bool = True, name: str = "t.urdf"):
    return check_result(expand_string(text, name), skip_meshes=skip_meshes)


def checks(text: str, **kwargs) -> list[tuple[str, str]]:
    return [(f.severity, f.check) for f in findings(text, **kwargs)]


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(argv, out, err)
    return code, out.getvalue(), err.getvalue()


# -- inertia ---------------------------------------------------------------------------------------

def inertia_checks(ixx: float, iyy: float, izz: float, ixy: float = 0.0) -> list[tuple[str, str]]:
    body = f'<link name="a">{INERTIAL.format(ixx=ixx, ixy=ixy, iyy=iyy, izz=izz)}</link>'
    return checks(robot(body))


def test_triangle_equality_is_allowed() -> None:
    """A thin plate has izz = ixx + iyy exactly: valid."""
    assert inertia_checks(0.003328, 0.003328, 0.006656) == []


def test_triangle_within_relative_tolerance() -> None:
    assert inertia_checks(1.0, 1.0, 2.0 * (1 + 1e-7)) == []
    assert inertia_checks(1.0, 1.0, 2.0 * (1 + 1e-5)) == [("warning", "inertia-triangle")]


def test_triangle_tolerance_is_relative() -> None:
    """The same shape in grams·mm² or in kg·m² gets the same answer."""
    assert inertia_checks(1e-9, 1e-9, 2.1e-9) == [("warning", "inertia-triangle")]
    assert inertia_checks(1e-9, 1e-9, 2.0e-9) == []


def test_triangle_message_names_link_and_condition() -> None:
    (finding,) = findings(robot(f'<link name="plate">{INERTIAL.format(ixx=1, ixy=0, iyy=2, izz=5)}</link>'))
    assert finding.message == ("the inertia of link 'plate' breaks the triangle inequality: "
                               "ixx + iyy >= izz fails (1 + 2 < 5)")


def test_not_positive_definite_names_the_condition() -> None:
    (finding,) = findings(robot(f'<link name="a">{INERTIAL.format(ixx=1, ixy=0, iyy=0, izz=1)}</link>'))
    assert finding.message == ("the inertia of link 'a' is not positive definite: "
                               "iyy = 0 (the diagonal must be > 0)")
    (finding,) = findings(robot(f'<link name="a">{INERTIAL.format(ixx=1, ixy=2, iyy=1, izz=1)}</link>'))
    assert finding.message == ("the inertia of link 'a' is not positive definite: "
                               "its smallest principal moment is -1 (all must be > 0)")


def test_tiny_but_positive_moments_are_fine() -> None:
    assert inertia_checks(1e-9, 1e-9, 1e-9) == []


def test_mass_must_be_positive() -> None:
    body = '<link name="a"><inertial><mass value="0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
    text = robot(body)
    (finding,) = findings(text)
    assert (finding.check, finding.message) == ("mass", "the mass of link 'a' is 0: it must be > 0")
    column = text.index('value="0"') + len('value="') + 1   # the value of the attribute
    assert finding.location == f"t.urdf:1:{column}"


# -- the tree --------------------------------------------------------------------------------------

def test_cycle_message_follows_the_joints() -> None:
    (finding,) = findings(robot(link("a"), link("b"), link("c"), joint("ab", "a", "b"),
                                joint("bc", "b", "c"), joint("ca", "c", "a")))
    assert finding.check == "cycle"
    assert finding.message == "the joints 'ab', 'bc', 'ca' form a cycle: a -> b -> c -> a"


def test_two_roots_names_the_main_tree() -> None:
    (finding,) = findings(robot(link("a"), link("b"), link("c"), link("lonely"),
                                joint("ab", "a", "b"), joint("bc", "b", "c")))
    assert finding.check == "root"
    assert finding.message == ("link 'lonely' is not connected to the tree of root link 'a' "
                               "(a robot has exactly one root link)")


def test_multiple_parents() -> None:
    (finding,) = findings(robot(link("a"), link("b"), link("c"), joint("ab", "a", "b"),
                                joint("ac", "a", "c"), joint("bc", "b", "c")))
    assert finding.message == "link 'c' is the child of 2 joints: 'ac' and 'bc' (a link has one parent)"


def test_unknown_link_suggests_a_name() -> None:
    (finding,) = findings(robot(link("base"), link("arm"), joint("j", "base", "amr")))
    assert (finding.check, finding.hint) == ("unknown-link", "did you mean 'arm'?")


# -- joints ----------------------------------------------------------------------------------------

LIMIT = '<axis xyz="0 0 1"/><limit lower="{lower}" upper="{upper}" effort="{effort}" velocity="{velocity}"/>'


def joint_checks(kind: str = "revolute", lower: str = "-1", upper: str = "1", effort: str = "1",
                 velocity: str = "1") -> list[tuple[str, str]]:
    return checks(robot(link("a"), link("b"), joint("j", "a", "b", kind, LIMIT.format(
        lower=lower, upper=upper, effort=effort, velocity=velocity))))


def test_equal_limits_are_allowed() -> None:
    assert joint_checks(lower="0.5", upper="0.5") == []


def test_zero_effort_and_velocity_are_allowed() -> None:
    assert joint_checks(effort="0", velocity="0") == []


def test_continuous_joint_limits_are_not_ordered() -> None:
    """lower/upper mean nothing for a continuous joint."""
    assert joint_checks("continuous", lower="1", upper="-1") == []


def test_only_upper_given_uses_lower_zero() -> None:
    assert joint_checks(lower="0", upper="-1") == [("error", "limit-order")]


def test_mimic_of_an_existing_joint_is_fine() -> None:
    text = robot(link("a"), link("b"), link("c"), joint("j", "a", "b", "continuous"),
                 joint("k", "a", "c", "continuous", '<mimic joint="j"/>'))
    assert checks(text) == []


# -- links a simulator drops -----------------------------------------------------------------------

def test_massless_root_with_moving_child_is_dropped() -> None:
    (finding,) = findings(robot(link("base", massive=False), link("arm"), joint("j", "base", "arm", "continuous")))
    assert (finding.severity, finding.check) == ("warning", "no-inertial")
    assert finding.message == "link 'base' has no <inertial>: Gazebo drops it and the 1 link below it"


def test_massless_links_fixed_to_massive_ones_are_merged() -> None:
    text = robot(link("footprint", massive=False), link("base"), link("laser", massive=False),
                 joint("f", "footprint", "base"), joint("l", "base", "laser"))
    assert checks(text) == []


def test_kept_fixed_joint_is_not_merged() -> None:
    """<preserveFixedJoint> (or disableFixedJointLumping) keeps the massless link separate: dropped."""
    text = robot(link("base"), link("laser", massive=False), joint("l", "base", "laser"),
                 '<gazebo reference="l"><preserveFixedJoint>true</preserveFixedJoint></gazebo>')
    assert checks(text) == [("warning", "no-inertial")]


def test_world_root_needs_no_mass() -> None:
    text = robot(link("world", massive=False), link("base"), joint("w", "world", "base"))
    assert checks(text) == []


# -- materials -------------------------------------------------------------------------------------

def visual(material: str) -> str:
    return f'<visual><geometry><sphere radius="1"/></geometry>{material}</visual>'


def test_same_inline_definition_twice_is_fine() -> None:
    colour = '<material name="c"><color rgba="1 0 0 1"/></material>'
    assert checks(robot(link("a", visual(colour)), link("b", visual(colour)), joint("j", "a", "b"))) == []


def test_undefined_material_suggests_a_name() -> None:
    text = robot('<material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>',
                 link("a", visual('<material name="gray"/>')))
    (finding,) = findings(text)
    assert (finding.check, finding.hint) == ("material-undefined", "did you mean 'grey'?")


def test_robot_level_material_differing_from_inline_warns() -> None:
    text = robot('<material name="c"><color rgba="1 0 0 1"/></material>',
                 link("a", visual('<material name="c"><color rgba="0 1 0 1"/></material>')))
    assert checks(text) == [("warning", "material-redefined")]


# -- files -----------------------------------------------------------------------------------------

def mesh_robot(filename: str) -> str:
    return robot(link("a", f'<visual><geometry><mesh filename="{filename}"/></geometry></visual>'))


@pytest.fixture
def package(tmp_path: Path) -> Path:
    folder = tmp_path / "my_description"
    (folder / "meshes").mkdir(parents=True)
    (folder / "package.xml").write_text("<package><name>my_description</name></package>")
    (folder / "meshes" / "part.stl").write_text("solid\n")
    return folder


def test_mesh_through_package(package: Path, tmp_path: Path) -> None:
    top = tmp_path / "r.urdf"
    top.write_text(mesh_robot("package://my_description/meshes/part.stl"))
    assert check_file(top, packages={"my_description": package}) == []
    top.write_text(mesh_robot("package://my_description/meshes/nope.stl"))
    (finding,) = check_file(top, packages={"my_description": package})
    assert finding.check == "mesh" and str(package / "meshes" / "nope.stl") in finding.message
    assert check_file(top, packages={"my_description": package}, skip_meshes=True) == []


def test_mesh_as_file_uri_and_relative_path(package: Path, tmp_path: Path) -> None:
    top = tmp_path / "r.urdf"
    top.write_text(mesh_robot(f"file://{package}/meshes/part.stl"))
    assert check_file(top) == []
    top.write_text(mesh_robot("my_description/meshes/part.stl"))   # relative to the checked file
    assert check_file(top) == []
    top.write_text(mesh_robot("meshes/part.stl"))
    assert [f.check for f in check_file(top)] == ["mesh"]


def test_other_schemes_are_not_checked(tmp_path: Path) -> None:
    top = tmp_path / "r.urdf"
    top.write_text(mesh_robot("model://somewhere/mesh.dae"))
    assert check_file(top) == []


def test_file_locator() -> None:
    locate = file_locator(PackageResolver({"p": "/pk"}, environ={}, use_environment=False), "/base")
    assert locate("package://p/m/x.stl") == ("/pk/m/x.stl", None)
    assert locate("file:///abs/x.stl") == ("/abs/x.stl", None)
    assert locate("rel/x.stl") == ("/base/rel/x.stl", None)
    assert locate("http://host/x.stl") == (None, None)
    assert locate("") == (None, "the file name is empty")
    path, problem = locate("package://unknown_pkg/x.stl")
    assert path is None and "unknown_pkg" in problem


def test_texture_is_checked(tmp_path: Path) -> None:
    top = tmp_path / "r.urdf"
    top.write_text(robot('<material name="m"><texture filename="wood.png"/></material>', link("a")))
    (finding,) = check_file(top)
    assert finding.message.startswith("the texture 'wood.png' of material 'm' does not exist")
    (tmp_path / "wood.png").write_bytes(b"")
    assert check_file(top) == []


# -- the API shape ---------------------------------------------------------------------------------

def test_findings_are_in_document_order() -> None:
    text = robot(link("a"), '<link name="b"><inertial><mass value="-1"/>'
                 '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>',
                 joint("j", "a", "b", "revolute", '<axis xyz="0 0 0"/><limit effort="1" velocity="x"/>'))
    assert [f.check for f in findings(text)] == ["mass", "axis-zero", "number", "limit-range"]


def test_every_check_has_one_severity() -> None:
    """Each check id always reports with the severity CHECKS gives it (and that docs/check.md lists)."""
    assert all(severity in ("error", "warning") and description
               for severity, description in CHECKS.values())
    cases = sorted((Path(__file__).resolve().parents[1] / "check" / "cases").glob("*.urdf"))
    seen = set()
    for case in cases:
        for finding in check_file(case):
            assert CHECKS[finding.check][0] == finding.severity, finding.render()
            seen.add(finding.check)
    assert seen == set(CHECKS), f"checks no case exercises: {set(CHECKS) - seen}"


def test_checks_are_documented() -> None:
    doc = (Path(__file__).resolve().parents[2] / "docs" / "check.md").read_text()
    for check, (severity, _) in CHECKS.items():
        assert f"| `{check}` | {severity} |" in doc, check


def test_check_file_passes_mappings(tmp_path: Path) -> None:
    top = tmp_path / "r.urdf.xacro"
    top.write_text(robot('<xacro:arg name="mass" default="1"/>',
                         '<link name="a"><inertial><mass value="$(arg mass)"/>'
                         '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'))
    assert check_file(top) == []
    assert [f.check for f in check_file(top, {"mass": "0"})] == ["mass"]


# -- the command -----------------------------------------------------------------------------------

@pytest.fixture
def broken(tmp_path: Path) -> Path:
    path = tmp_path / "broken.urdf"
    path.write_text(robot(link("a"), link("b"), joint("j", "a", "b", "revolute",
                                                      '<axis xyz="0 0 0"/><limit effort="1" velocity="1"/>')))
    return path


def test_command_text_output_and_exit_1(broken: Path) -> None:
    code, out, err = run([str(broken)])
    assert code == 1 and err == ""
    lines = out.splitlines()
    column = broken.read_text().index('<axis xyz="0 0 0"/>') + len('<axis xyz="') + 1
    assert lines[0] == f"{broken}:1:{column}: error: the axis of joint 'j' is (0, 0, 0)"
    assert "  at /robot/joint[@name='j']/axis" in lines
    assert lines[-1] == f"{broken}: 1 error, 1 warning"


def test_command_json(broken: Path) -> None:
    code, out, _ = run([str(broken), "--format", "json"])
    data = json.loads(out)
    assert code == 1
    assert (data["file"], data["robot"], data["errors"], data["warnings"]) == (str(broken), "r", 1, 1)
    assert [f["check"] for f in data["findings"]] == ["axis-zero", "limit-range"]
    assert set(data["findings"][0]) == {"severity", "message", "location", "stack", "path", "check", "hint"}


def test_command_warnings_alone_exit_0_and_strict_exit_1(tmp_path: Path) -> None:
    path = tmp_path / "w.urdf"
    path.write_text(robot(link("a"), '<gazebo reference="nothing"/>'))
    code, out, _ = run([str(path)])
    assert code == 0 and out.endswith(": 0 errors, 1 warning\n")
    code, out, _ = run([str(path), "--strict"])
    assert code == 1 and ": error: <gazebo reference='nothing'>" in out and out.endswith(": 1 error, 0 warnings\n")


def test_command_clean_exit_0(tmp_path: Path) -> None:
    path = tmp_path / "ok.urdf"
    path.write_text(robot(link("a")))
    assert run([str(path)]) == (0, f"{path}: 0 errors, 0 warnings\n", "")


def test_command_unexpandable_exit_2(tmp_path: Path) -> None:
    path = tmp_path / "bad.xacro"
    path.write_text(robot("${undefined_name}"))
    code, out, err = run([str(path)])
    assert code == 2 and out == ""
    assert err.startswith(f"{path}:1:") and "undefined_name" in err


def test_command_missing_file_exit_2(tmp_path: Path) -> None:
    code, _, err = run([str(tmp_path / "none.urdf")])
    assert code == 2 and "none.urdf" in err


def test_command_mappings_and_skip_meshes(tmp_path: Path) -> None:
    path = tmp_path / "r.urdf.xacro"
    path.write_text(robot('<xacro:arg name="mesh" default="m.stl"/>',
                          link("a", '<visual><geometry><mesh filename="$(arg mesh)"/></geometry></visual>')))
    assert run([str(path)])[0] == 1
    assert run([str(path), "--skip-meshes"])[0] == 0
    (tmp_path / "other.stl").write_text("")
    assert run([str(path), "mesh:=other.stl"])[0] == 0


def test_command_package_option(package: Path, tmp_path: Path) -> None:
    path = tmp_path / "r.urdf"
    path.write_text(mesh_robot("package://my_description/meshes/part.stl"))
    assert run([str(path), "--package", f"my_description={package}"])[0] == 0


def test_command_through_the_cli(broken: Path) -> None:
    out, err = io.StringIO(), io.StringIO()
    assert cli_main(["check", str(broken)], out, err) == 1
    assert "axis-zero" not in out.getvalue() and "is (0, 0, 0)" in out.getvalue()


def test_command_not_a_urdf(tmp_path: Path) -> None:
    path = tmp_path / "w.sdf"
    path.write_text('<sdf version="1.6"/>')
    code, out, _ = run([str(path)])
    assert code == 1 and "this is not a URDF" in out


def test_command_usage_errors(tmp_path: Path) -> None:
    assert run([])[0] == 2
    assert run(["--format", "xml", "x"])[0] == 2
    code, out, _ = run(["--help"])
    assert code == 0 and "--skip-meshes" in out and "--strict" in out


def test_command_reports_its_own_bugs_as_internal_errors(broken: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A bug in a check is reported as ours (exit 2), not as a traceback or as the user's mistake."""
    def explode(*args, **kwargs):
        raise ZeroDivisionError("boom")
    monkeypatch.setattr("xacrokit.check.check_result", explode)
    code, out, err = run([str(broken)])
    assert code == 2 and out == ""
    assert "internal error: ZeroDivisionError: boom" in err and "this is a bug in xacrokit" in err


def test_unreadable_limit_is_not_also_out_of_order() -> None:
    """lower='x' is reported once, as a number, not again as 0 > upper."""
    assert joint_checks(lower="x", upper="-1") == [("error", "number")]


def test_unreadable_inline_colour_is_reported_once() -> None:
    text = robot(link("a", visual('<material name="c"><color rgba="1 0 0"/></material>')))
    assert checks(text) == [("error", "color")]
