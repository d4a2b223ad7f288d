"""Unit tests for xacrokit.urdf: the typed, immutable URDF model, its parsing rules and provenance."""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from xacrokit.api import expand_string
from xacrokit.urdf import (Finding, Robot, Source, one_line, parse_element, parse_number,
                           parse_result, parse_vector, symmetric_eigenvalues)

ARM = """<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 1.5"/>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.2" iyz="0" izz="0.25"/>
    </inertial>
    <visual name="body">
      <geometry><box size="1 2 3"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 1"/>
      <geometry><mesh filename="package://arm/meshes/top.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material>
    </visual>
    <collision><geometry><cylinder radius="0.5" length="2"/></geometry></collision>
    <collision><geometry><sphere radius="0.25"/></geometry></collision>
  </link>
  <link name="upper"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="1 2 3" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="30" velocity="4"/>
    <dynamics damping="0.5"/>
    <safety_controller k_velocity="10" soft_upper_limit="1.5"/>
    <calibration falling="0.25"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="upper"/>
    <child link="tip"/>
    <mimic joint="shoulder" multiplier="2" offset="0.5"/>
  </joint>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>50</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="tip"><mu1>0.9</mu1><sensor name="s"><x/></sensor></gazebo>
  <gazebo><static>false</static></gazebo>
  <ros2_control name="arm_system" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="shoulder"><command_interface name="effort"/><state_interface name="position"/>
      <state_interface name="velocity"/></joint>
  </ros2_control>
</robot>
"""


def parse(text: str, name: str = "arm.urdf"):
    return parse_result(expand_string(text, name))


@pytest.fixture(scope="module")
def arm() -> Robot:
    parsed = parse(ARM)
    assert parsed.findings == ()
    assert parsed.robot is not None
    return parsed.robot


# -- numbers and vectors as urdfdom reads them -------------------------------------------------

@pytest.mark.parametrize("text, value", [("1", 1.0), (" 2.5", 2.5), ("\t-3", -3.0), ("+.5", 0.5),
                                         ("5.", 5.0), ("1e3", 1000.0), ("2E-2", 0.02), ("-0", 0.0),
                                         ("007", 7.0), ("1e-400", 0.0)])
def test_numbers_urdfdom_accepts(text: str, value: float) -> None:
    assert parse_number(text) == value


@pytest.mark.parametrize("text", ["", " ", "1 ", "1\t", "one", "1,5", "inf", "nan", "-inf", "0x10",
                                  "1e", "1.5.", "1_000", "1d0", "1e999", ".", "+", None])
def test_numbers_urdfdom_rejects(text: str | None) -> None:
    """Trailing blanks, words, non-finite values, hex and Python-only forms are not numbers."""
    assert parse_number(text) is None


def test_vectors_split_on_spaces_only() -> None:
    assert parse_vector("1 2 3") == ((1.0, 2.0, 3.0), None)
    assert parse_vector("  1   2 3  ") == ((1.0, 2.0, 3.0), None)
    assert parse_vector("1\t2 3") == (None, "'1\t2' is not a number")
    assert parse_vector("1 2") == (None, "2 numbers where 3 are needed")
    assert parse_vector("") == (None, "0 numbers where 3 are needed")
    assert parse_vector("1 0 0 1", 4) == ((1.0, 0.0, 0.0, 1.0), None)


def test_eigenvalues_of_a_diagonal_tensor_are_sorted() -> None:
    assert symmetric_eigenvalues(((3.0, 0, 0), (0, 1.0, 0), (0, 0, 2.0))) == (1.0, 2.0, 3.0)


def test_eigenvalues_of_a_rotated_tensor() -> None:
    """diag(1, 2, 5) turned 45 degrees about y: the principal moments come back."""
    a, c = 1.0, 5.0
    m = (((a + c) / 2, 0.0, (a - c) / 2), (0.0, 2.0, 0.0), ((a - c) / 2, 0.0, (a + c) / 2))
    assert symmetric_eigenvalues(m) == pytest.approx((1.0, 2.0, 5.0))


def test_tiny_moment_of_a_rotated_thin_rod_keeps_its_sign() -> None:
    """diag(1, 1, 1e-9) turned 30 degrees about x: the smallest moment is still 1e-9, not <= 0."""
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    iyy, iyz, izz = c * c * 1 + s * s * 1e-9, c * s * (1 - 1e-9), s * s * 1 + c * c * 1e-9
    low, mid, high = symmetric_eigenvalues(((1.0, 0.0, 0.0), (0.0, iyy, iyz), (0.0, iyz, izz)))
    assert low == pytest.approx(1e-9, rel=1e-5) and (mid, high) == pytest.approx((1.0, 1.0))


def test_eigenvalues_of_an_indefinite_tensor() -> None:
    low, mid, high = symmetric_eigenvalues(((1.0, 2.0, 0), (2.0, 1.0, 0), (0, 0, 1.0)))
    assert (low, mid, high) == pytest.approx((-1.0, 1.0, 3.0))


# -- the model ---------------------------------------------------------------------------------

def test_robot_level_parts(arm: Robot) -> None:
    assert arm.name == "arm"
    assert [link.name for link in arm.links] == ["base", "upper", "tip"]
    assert [joint.name for joint in arm.joints] == ["shoulder", "wrist"]
    assert [(m.name, m.color) for m in arm.materials] == [("grey", (0.5, 0.5, 0.5, 1.0))]


def test_inertial(arm: Robot) -> None:
    inertial = arm.link("base").inertial
    assert inertial.mass == 2.0
    assert (inertial.origin.xyz, inertial.origin.rpy) == ((0.0, 0.0, 0.1), (0.0, 0.0, 1.5))
    inertia = inertial.inertia
    assert (inertia.ixx, inertia.ixy, inertia.ixz, inertia.iyy, inertia.iyz, inertia.izz) == \
        (0.1, 0.01, 0.0, 0.2, 0.0, 0.25)
    assert inertia.matrix() == ((0.1, 0.01, 0.0), (0.01, 0.2, 0.0), (0.0, 0.0, 0.25))
    assert not inertia.is_diagonal()


def test_visuals_collisions_geometry_and_materials(arm: Robot) -> None:
    base = arm.link("base")
    body, top = base.visuals
    assert (body.name, body.geometry.kind, body.geometry.size) == ("body", "box", (1.0, 2.0, 3.0))
    assert (body.material.name, body.material.defines) == ("grey", False)
    assert (top.geometry.kind, top.geometry.filename, top.geometry.scale) == \
        ("mesh", "package://arm/meshes/top.stl", (0.001, 0.001, 0.001))
    assert top.origin.xyz == (0.0, 0.0, 1.0) and top.origin.rpy == (0.0, 0.0, 0.0)
    assert (top.material.name, top.material.color, top.material.defines) == ("red", (1.0, 0.0, 0.0, 1.0), True)
    cylinder, sphere = base.collisions
    assert (cylinder.geometry.radius, cylinder.geometry.length) == (0.5, 2.0)
    assert (sphere.geometry.kind, sphere.geometry.radius) == ("sphere", 0.25)


def test_joint_parts(arm: Robot) -> None:
    shoulder = arm.joint("shoulder")
    assert (shoulder.type, shoulder.parent, shoulder.child, shoulder.dof) == ("revolute", "base", "upper", 1)
    assert (shoulder.origin.xyz, shoulder.origin.rpy) == ((1.0, 2.0, 3.0), (0.1, 0.2, 0.3))
    assert shoulder.axis == (0.0, 1.0, 0.0)
    limit = shoulder.limit
    assert (limit.lower, limit.upper, limit.effort, limit.velocity) == (-1.0, 2.0, 30.0, 4.0)
    assert (shoulder.dynamics.damping, shoulder.dynamics.friction) == (0.5, 0.0)
    safety = shoulder.safety_controller
    assert (safety.k_velocity, safety.soft_upper_limit, safety.soft_lower_limit, safety.k_position) == \
        (10.0, 1.5, 0.0, 0.0)
    assert (shoulder.calibration.rising, shoulder.calibration.falling) == (None, 0.25)
    wrist = arm.joint("wrist")
    assert wrist.axis == (1.0, 0.0, 0.0)   # urdfdom's default
    assert (wrist.mimic.joint, wrist.mimic.multiplier, wrist.mimic.offset) == ("shoulder", 2.0, 0.5)
    assert wrist.limit is None


def test_transmission_and_gazebo(arm: Robot) -> None:
    (transmission,) = arm.transmissions
    assert (transmission.name, transmission.type) == ("t1", "transmission_interface/SimpleTransmission")
    assert [(j.name, j.hardware_interfaces) for j in transmission.joints] == [("shoulder", ("EffortJointInterface",))]
    assert [(a.name, a.mechanical_reduction) for a in transmission.actuators] == [("m1", "50")]
    tip, whole = arm.gazebos
    assert (tip.reference, tip.tags, tip.setting("mu1")) == ("tip", ("mu1", "sensor"), "0.9")
    assert tip.setting("sensor") is None   # only leaf settings are kept as text
    assert (whole.reference, whole.setting("static")) == (None, "false")


def test_ros2_control(arm: Robot) -> None:
    (control,) = arm.ros2_controls
    assert (control.name, control.type, control.plugin) == ("arm_system", "system", "mock_components/GenericSystem")
    assert [(j.name, j.command_interfaces, j.state_interfaces) for j in control.joints] == \
        [("shoulder", ("effort",), ("position", "velocity"))]
    assert control.joints[0].source.path == "/robot/ros2_control[@name='arm_system']/joint[@name='shoulder']"


def test_tree_helpers(arm: Robot) -> None:
    assert arm.root_links() == ["base"]
    assert arm.leaf_links() == ["tip"]
    assert {k: [j.name for j in v] for k, v in arm.children().items()} == \
        {"base": ["shoulder"], "upper": ["wrist"], "tip": []}
    assert {k: j.name for k, j in arm.parent_joint().items()} == {"upper": "shoulder", "tip": "wrist"}


def test_tree_joints_keep_the_first_of_a_name() -> None:
    robot = parse("""<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="j" type="fixed"><parent link="a"/><child link="c"/></joint>
      <joint name="k" type="fixed"><parent link="a"/><child link="nowhere"/></joint></robot>""").robot
    assert [(j.parent, j.child) for j in robot.tree_joints()] == [("a", "b")]


def test_the_model_is_immutable(arm: Robot) -> None:
    with pytest.raises(dataclasses.FrozenInstanceError):
        arm.name = "other"   # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        arm.links[0].inertial.mass = 0   # type: ignore[misc]
    assert isinstance(arm.links, tuple) and isinstance(arm.links[0].visuals, tuple)


# -- provenance --------------------------------------------------------------------------------

def test_urdf_paths(arm: Robot) -> None:
    base = arm.link("base")
    assert base.source.path == "/robot/link[@name='base']"
    assert base.visuals[1].geometry.source.path == "/robot/link[@name='base']/visual[2]/geometry/mesh"
    assert base.inertial.inertia.source.path == "/robot/link[@name='base']/inertial/inertia"
    assert arm.joint("shoulder").limit.source.path == "/robot/joint[@name='shoulder']/limit"
    assert arm.gazebos[0].source.path == "/robot/gazebo[@reference='tip']"
    assert arm.gazebos[1].source.path == "/robot/gazebo[2]"   # XPath position among the gazebo elements


def test_paths_of_duplicates_use_positions() -> None:
    robot = parse('<robot name="r"><link name="a"/><link name="a"/><link/></robot>').robot
    assert [link.source.path for link in robot.links] == ["/robot/link[1]", "/robot/link[2]", "/robot/link[3]"]


def test_source_location_of_a_plain_urdf(arm: Robot) -> None:
    base = arm.link("base")
    assert base.source.location == "arm.urdf:3:3"
    assert base.source.stack() == []
    assert base.inertial.mass_source.location == "arm.urdf:6:20"   # the value of mass/@value


def test_source_attribute_points_at_the_value(arm: Robot) -> None:
    limit = arm.joint("shoulder").limit
    assert limit.source.attribute("upper").location == "arm.urdf:28:30"
    assert limit.source.attribute("absent") is limit.source


def test_provenance_through_a_macro() -> None:
    text = """<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="part" params="name">
    <link name="${name}">
      <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    </link>
  </xacro:macro>
  <xacro:part name="a"/>
</robot>"""
    link = parse(text, "m.xacro").robot.link("a")
    assert link.source.location == "m.xacro:3:5"
    assert link.source.stack() == ["in macro 'part' (defined at m.xacro:2:3)", "called from m.xacro:7:3"]
    assert link.inertial.inertia.source.stack() == link.source.stack()


def test_not_a_robot() -> None:
    parsed = parse('<sdf version="1.6"><model name="m"/></sdf>', "w.sdf")
    assert parsed.robot is None
    assert [(f.check, f.severity) for f in parsed.findings] == [("not-urdf", "error")]


def test_parse_element_directly() -> None:
    result = expand_string('<robot name="r"><link name="only"/></robot>')
    parsed = parse_element(result.document.root)
    assert parsed.robot.link_names() == ["only"] and parsed.findings == ()


# -- parse problems ----------------------------------------------------------------------------

def problems(body: str) -> list[tuple[str, str, str]]:
    parsed = parse(f'<robot name="r">{body}</robot>')
    return [(f.severity, f.check, f.message) for f in parsed.findings]


def test_problem_messages() -> None:
    assert problems('<link name="a"><inertial><mass value="1 "/>'
                    '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>') == \
        [("error", "number", "value='1 ' is not a number")]
    assert problems('<link name="a"><visual><geometry><cone/></geometry></visual></link>') == \
        [("error", "geometry", "<cone> is not a URDF shape (box, cylinder, sphere or mesh)")]
    assert problems('<joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint>') == \
        [("error", "joint-limit", "revolute joint 'j' has no <limit>")]
    assert problems('<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin xyz="1 2"/></joint>') == \
        [("error", "vector", "xyz='1 2' is not a vector of 3 numbers: 2 numbers where 3 are needed")]
    assert problems('<material name="m"><color rgba="0 0 0 2"/></material>') == \
        [("error", "color", "rgba='0 0 0 2': colour components go from 0 to 1 (2 is outside)")]


def test_hints_explain_common_number_mistakes() -> None:
    parsed = parse('<robot name="r"><link name="a"><inertial><mass value="1,5"/>'
                   '<inertia ixx="1 " ixy="0" ixz="0" iyy="inf" iyz="0" izz="1"/></inertial></link></robot>')
    assert [f.hint for f in parsed.findings] == [
        "use a dot as the decimal separator",
        "remove the blanks after the number: URDF parsers reject them",
        "URDF parsers accept only finite numbers"]


def test_fixed_joint_axis_is_not_read() -> None:
    """urdfdom ignores the axis of fixed and floating joints, so a bad one there is no problem."""
    assert problems('<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<axis xyz="x"/></joint>') == []


def test_axis_without_xyz_is_zero() -> None:
    robot = parse('<robot name="r"><joint name="j" type="continuous"><parent link="a"/>'
                  '<child link="b"/><axis/></joint></robot>').robot
    assert robot.joint("j").axis == (0.0, 0.0, 0.0)


def test_duplicate_single_elements_warn() -> None:
    assert problems('<joint name="j" type="continuous"><parent link="a"/><parent link="c"/>'
                    '<child link="b"/></joint>') == \
        [("warning", "duplicate-element", "<joint> has 2 <parent> elements; only the first is used")]
    robot = parse('<robot name="r"><joint name="j" type="continuous"><parent link="a"/>'
                  '<parent link="c"/><child link="b"/></joint></robot>').robot
    assert robot.joint("j").parent == "a"


# -- findings ----------------------------------------------------------------------------------

def test_finding_dict_and_render(arm: Robot) -> None:
    finding = Finding("error", "mass", "the mass is 0", arm.link("base").inertial.mass_source, "fix it")
    assert finding.to_dict() == {"severity": "error", "message": "the mass is 0", "location": "arm.urdf:6:20",
                                 "stack": [], "path": "/robot/link[@name='base']/inertial/mass",
                                 "check": "mass", "hint": "fix it"}
    lines = finding.render().splitlines()
    assert lines[0] == "arm.urdf:6:20: error: the mass is 0"
    assert lines[1].strip().startswith("6 |") and lines[2].strip().endswith("^")
    assert lines[-2:] == ["  at /robot/link[@name='base']/inertial/mass", "  hint: fix it"]


def test_finding_without_position() -> None:
    finding = Finding("warning", "x", "something", Source("/robot"))
    assert finding.location is None
    assert finding.render() == "warning: something\n  at /robot"


def test_messages_are_one_line() -> None:
    assert one_line("a\tb\nc\r") == "a\\tb\\nc\\r"
    assert Finding("error", "x", "two\nlines", Source("/robot")).message == "two\\nlines"


def test_total_of_dof_types() -> None:
    robot = parse('<robot name="r"><joint name="f" type="floating"/><joint name="p" type="planar"/>'
                  '<joint name="x" type="fixed"/><joint name="w" type="weird"/></robot>').robot
    assert [j.dof for j in robot.joints] == [6, 3, 0, 0]
    assert math.isclose(sum(j.dof for j in robot.joints), 9)


def test_paths_quote_names_with_quotes() -> None:
    robot = parse("""<robot name="r"><link name="it's"/><link name='say "it&apos;s"'/></robot>""").robot
    assert [link.source.path for link in robot.links] == [
        '/robot/link[@name="it\'s"]', "/robot/link[@name=concat('say \"it', \"'\", 's\"')]"]


@given(st.lists(st.floats(1e-6, 10.0), min_size=3, max_size=3),
       st.lists(st.floats(-math.pi, math.pi), min_size=3, max_size=3))
def test_eigenvalues_survive_any_rotation(moments: list[float], angles: list[float]) -> None:
    """R diag(m) R^T has the eigenvalues m, whatever the rotation R."""
    def rotation(axis: int, angle: float) -> list[list[float]]:
        c, s = math.cos(angle), math.sin(angle)
        i, j = [(1, 2), (0, 2), (0, 1)][axis]
        m = [[1.0 if r == k else 0.0 for k in range(3)] for r in range(3)]
        m[i][i], m[i][j], m[j][i], m[j][j] = c, -s, s, c
        return m

    def mul(a: list[list[float]], b: list[list[float]]) -> list[list[float]]:
        return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]

    r = mul(mul(rotation(0, angles[0]), rotation(1, angles[1])), rotation(2, angles[2]))
    d = [[moments[i] if i == j else 0.0 for j in range(3)] for i in range(3)]
    t = mul(mul(r, d), [list(row) for row in zip(*r)])
    sym = tuple(tuple((t[i][j] + t[j][i]) / 2 for j in range(3)) for i in range(3))
    assert symmetric_eigenvalues(sym) == pytest.approx(sorted(moments), rel=1e-9, abs=1e-13)   # type: ignore[arg-type]
