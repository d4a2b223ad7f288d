"""Unit tests for `xacrokit refactor`: grouping, naming, typing of values, the proof, the layout, the CLI."""

from __future__ import annotations

import io
import re
from pathlib import Path
from xml.sax.saxutils import escape

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from xacrokit import refactor as refactor_module
from xacrokit.api import expand_string
from xacrokit.loader import parse_source
from xacrokit.refactor import main, refactor_file, refactor_text
from xacrokit.refactor_group import Unifier, find_candidates
from xacrokit.refactor_model import (Ref, TCall, TElement, escape_dollars, lit, render_template,
                                     round_trips)
from xacrokit.refactor_names import Location, macro_name, snake, tokens, unique, word_of
from xacrokit.refactor_proof import compare, prove
from xacrokit.source import SourceFile

GENERIC_NAME = re.compile(r"^(macro|param|p|prop|property|m)_?\d*$")


# -- helpers -------------------------------------------------------------------------------

def robot(*parts: str, name: str = "r") -> str:
    return f'<?xml version="1.0"?>\n<robot name="{name}">\n' + "".join(parts) + "</robot>\n"


def wheel_link(side: str, radius: str = "0.1") -> str:
    radius = escape(radius, {'"': "&quot;"})
    return f"""  <link name="{side}_wheel_link">
    <inertial>
      <mass value="2.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder length="0.05" radius="{radius}"/>
      </geometry>
    </visual>
  </link>
"""


def wheel_joint(side: str, y: str) -> str:
    return f"""  <joint name="{side}_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="{side}_wheel_link"/>
    <origin rpy="0 0 0" xyz="0 {y} 0"/>
    <axis xyz="0 1 0"/>
  </joint>
"""


def leg(number: int, colour: str) -> str:
    """One of Gurdy's legs, cut down: a joint, a link with a gazebo block, a transmission."""
    return f"""  <joint name="head_upperlegM{number}_joint" type="revolute">
    <parent link="head_link"/>
    <child link="upperleg_M{number}_link"/>
    <limit effort="1.0" lower="-1.55" upper="0.0" velocity="0.005"/>
  </joint>
  <link name="upperleg_M{number}_link">
    <visual>
      <geometry>
        <cylinder length="0.06" radius="0.0025"/>
      </geometry>
      <material name="{colour.lower()}"/>
    </visual>
  </link>
  <gazebo reference="upperleg_M{number}_link">
    <material>Gazebo/{colour}</material>
  </gazebo>
  <transmission name="tran{number}">
    <type>transmission_interface/SimpleTransmission</type>
    <actuator name="motor{number + 3}">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
"""


def parsed_root(text: str):
    return parse_source(SourceFile("input.urdf", text)).root


def body_calls(result) -> list[TCall]:
    return [n for n in result.program.root.children if isinstance(n, TCall)]


# -- grouping --------------------------------------------------------------------------------

def test_candidates_are_repeated_runs_of_siblings() -> None:
    seqs = [[1, 2, 3, 1, 2, 3, 4]]
    found = find_candidates(seqs, [[True] * 7], [True], [1] * 5, 2)
    runs = {(c.length, tuple(c.occurrences)) for c in found}
    assert (3, ((0, 0), (0, 3))) in runs
    assert all(c.length <= 3 for c in found)


def test_overlapping_occurrences_count_once() -> None:
    found = find_candidates([[7, 7, 7]], [[True] * 3], [True], [0] * 8, 2)
    by_length = {c.length: c.occurrences for c in found}
    assert by_length[1] == [(0, 0), (0, 1), (0, 2)]
    assert 2 not in by_length   # (0,0)-(0,1) and (0,1)-(0,2) overlap: only one fits


def test_inside_an_element_only_whole_elements_repeat() -> None:
    found = find_candidates([[1, 2, 1, 2]], [[True] * 4], [False], [1] * 3, 2)
    assert {c.length for c in found} == {1}


def test_runs_start_and_end_with_an_element() -> None:
    # 9 is a comment: [1, 9] ends with it, so only [1] is a run
    found = find_candidates([[1, 9, 1, 9]], [[True, False, True, False]], [True], [1] * 10, 2)
    assert [(c.length, c.occurrences) for c in found] == [(1, [(0, 0), (0, 2)])]


def test_link_with_its_joint_becomes_one_macro() -> None:
    sides = [("front_left", "0.2"), ("front_right", "-0.2"), ("rear_left", "0.2"), ("rear_right", "-0.2")]
    text = robot('  <link name="base_link"/>\n',
                 *(wheel_link(s) + wheel_joint(s, y) for s, y in sides))
    result = refactor_text(text)
    assert result.ok, result.proof.render()
    assert [m.name for m in result.program.macros] == ["wheel"]
    macro = result.program.macros[0]
    assert macro.params == ["end", "side", "xyz"]
    assert [c.args["side"] for c in body_calls(result)] == [lit("left"), lit("right")] * 2
    assert '<link name="${end}_${side}_wheel_link">' in result.xacro_text
    assert '<joint name="${end}_${side}_wheel_joint" type="continuous">' in result.xacro_text


def test_small_repeats_stay_as_they_are() -> None:
    text = robot(*(f'  <link name="l{i}">\n    <visual/>\n  </link>\n' for i in range(2)))
    result = refactor_text(text)
    assert result.ok
    assert result.program.macros == []


def test_min_repeat_needs_that_many_copies() -> None:
    text = robot(wheel_link("left") + wheel_joint("left", "0.2"), wheel_link("right") + wheel_joint("right", "-0.2"))
    assert [m.name for m in refactor_text(text, min_repeat=2).program.macros] == ["wheel"]
    assert refactor_text(text, min_repeat=3).program.macros == []
    with pytest.raises(ValueError):
        refactor_text(text, min_repeat=1)


def test_values_that_agree_stay_literal_and_differing_ones_become_parameters() -> None:
    text = robot(*(wheel_link(side, radius) for side, radius in
                   [("left", "0.1"), ("right", "0.1"), ("middle", "0.12")]))
    result = refactor_text(text, properties=False)
    assert result.ok
    macro = result.program.macros[0]
    assert macro.params == ["prefix", "radius"]
    assert '<mass value="2.5"/>' in result.xacro_text
    assert 'radius="${radius}"' in result.xacro_text


def test_nested_repeats_become_nested_macros() -> None:
    text = robot('  <link name="head_link"/>\n', *(leg(n, c) for n, c in [(1, "Red"), (2, "Green"), (3, "Blue")]))
    result = refactor_text(text)
    assert result.ok, result.proof.render()
    calls = body_calls(result)
    assert len(calls) == 3 and len({c.macro for c in calls}) == 1
    assert [c.args["number"] for c in calls] == [lit("1"), lit("2"), lit("3")]


# -- naming ----------------------------------------------------------------------------------

def test_index_is_number_and_the_macro_is_named_after_the_link() -> None:
    text = robot('  <link name="head_link"/>\n', *(leg(n, c) for n, c in [(1, "Red"), (2, "Green"), (3, "Blue")]))
    result = refactor_text(text)
    macro = result.program.macro(body_calls(result)[0].macro)
    assert macro.name == "upperleg"
    assert macro.params[0] == "number"
    assert '<link name="upperleg_M${number}_link">' in result.xacro_text


def test_related_values_are_expressions_of_one_parameter() -> None:
    text = robot('  <link name="head_link"/>\n', *(leg(n, c) for n, c in [(1, "Red"), (2, "Green"), (3, "Blue")]))
    result = refactor_text(text)
    macro = result.program.macro(body_calls(result)[0].macro)
    assert macro.params == ["number", "material"]
    assert 'name="motor${number + 3}"' in result.xacro_text
    assert "Gazebo/${material.capitalize()}" in result.xacro_text


def test_side_words_make_a_side_parameter() -> None:
    assert word_of(["left", "right"]) == "side"
    assert word_of(["l", "r"]) == "side"
    assert word_of(["front", "rear"]) == "end"
    assert word_of(["1", "2", "10"]) == "number"
    assert word_of(["shoulder", "elbow"]) is None


def test_a_varying_start_is_a_prefix() -> None:
    text = robot(*(wheel_link(p) for p in ["alpha", "beta", "gamma"]))
    result = refactor_text(text, properties=False)
    assert result.program.macros[0].params[0] == "prefix"
    assert '<link name="${prefix}_wheel_link">' in result.xacro_text


def test_neighbouring_varying_words_make_one_parameter() -> None:
    unifier = Unifier()
    loc = Location(("link",), "name", top_name=False)
    side = unifier.slot((lit("l_a"), lit("r_a")), loc)
    template = unifier.slot((lit("l_shoulder_pan_link"), lit("r_elbow_flex_link")), loc)
    assert side == (Ref("side"), "_a")
    assert template == (Ref("side"), "_", Ref("link"), "_link")
    assert unifier.params[-1].values == (lit("shoulder_pan"), lit("elbow_flex"))


def test_numbers_are_parameters_as_a_whole() -> None:
    unifier = Unifier()
    template = unifier.slot((lit("0 0 0.03"), lit("0 0 0.06")), Location(("origin",), "xyz"))
    assert template == (Ref("xyz"),)


def test_references_are_always_passed_on_not_inherited() -> None:
    unifier = Unifier()
    template = unifier.slot(((Ref("number"), "_link"), (Ref("number"), "_link")), Location(("link",), "name"))
    assert template == (Ref("number"), "_link")
    assert unifier.params[0].values == ((Ref("number"),), (Ref("number"),))


def test_parameter_names_follow_where_values_are_used() -> None:
    assert Location(("inertial", "mass"), "value").base_name() == "mass"
    assert Location(("visual", "geometry", "mesh"), "filename").qualified_names()[:2] == ["mesh", "visual_mesh"]
    assert Location(("collision", "origin"), "xyz").qualified_names()[:3] == ["xyz", "origin_xyz", "collision_xyz"]
    assert Location(("link",), "name", top_name=True).base_name() == "name"
    assert Location(("plugin", "robotNamespace"), "#text").base_name() == "robot_namespace"
    assert Location(("xacro:wheel",), "radius").base_name() == "radius"


def test_names_are_identifiers_and_never_shadow_xacro_globals() -> None:
    assert snake("robotNamespace") == "robot_namespace"
    assert snake("3d-size") == "v3d_size"
    assert unique(["min", "max", "range"], []) == "range_value"
    assert unique(["class"], ["class_value"]) == "class_value_2"
    assert unique(["pi", "radius"], ["radius"]) == "radius_2"
    assert unique(["xyz", "origin_xyz"], ["xyz"]) == "origin_xyz"


def test_macro_names_come_from_the_structure() -> None:
    link = TElement("link", {"name": ("upperleg_M", Ref("number"), "_link")})
    assert macro_name([link], []) == "upperleg"
    assert macro_name([link], ["upperleg"]) == "upperleg_link"
    joint = TElement("joint", {"name": (Ref("name"),), "type": lit("fixed")})
    assert macro_name([joint], []) == "fixed_joint"
    trans = TElement("transmission", {"name": ("tran", Ref("number"))})
    assert macro_name([trans], []) == "transmission"
    visual = TElement("visual", {}, [TElement("geometry", {}, [TElement("mesh", {"filename": (Ref("mesh"),)})])])
    assert macro_name([visual], []) == "mesh_visual"
    assert macro_name([TElement("include", {})], []) != "include"   # a xacro tag cannot be a macro name


def test_tokens_split_words_digits_and_separators() -> None:
    assert tokens(lit("upperlegM1_link")) == ["upperleg", "M", "1", "_", "link"]
    assert tokens(("tran", Ref("n"))) == ["tran", Ref("n")]


def test_repeated_constants_become_properties_named_by_use() -> None:
    text = robot(*(wheel_link(s) + wheel_joint(s, y) for s, y in [("left", "0.2"), ("right", "-0.2")]),
                 '  <link name="base_link">\n    <inertial>\n      <mass value="2.5"/>\n    </inertial>\n  </link>\n')
    result = refactor_text(text)
    assert result.ok
    properties = {p.name: p.value for p in result.program.properties}
    assert properties.get("link_mass") == "2.5"
    assert '<xacro:property name="link_mass" value="2.5"/>' in result.xacro_text


def test_properties_use_the_common_word_of_the_links() -> None:
    different = wheel_link("right").replace("  </link>", "    <collision/>\n  </link>")
    text = robot('  <link name="base_link"/>\n', wheel_link("left"), different)
    result = refactor_text(text)
    assert {p.name for p in result.program.properties} >= {"wheel_radius", "wheel_length"}


def test_no_properties_turns_them_off() -> None:
    text = robot(wheel_link("left"), wheel_link("right"))
    assert refactor_text(text, properties=False).program.properties == []


def test_zero_and_one_are_not_properties() -> None:
    text = robot(*(f'  <link name="l{i}"><inertial><mass value="1"/><origin xyz="0 0 0"/></inertial></link>\n'
                   for i in range(3)))
    assert refactor_text(text).program.properties == []


# -- typing: values must come back as the input's strings ------------------------------------

@pytest.mark.parametrize("text, keeps", [
    ("0.1", True), ("0.10", False), ("1e-3", False), ("1e-05", True), ("01", False), ("7", True),
    ("true", False), ("True", True), ("'q'", False), ("1_0", True), ("base_link", True), ("-0", False),
])
def test_round_trips_is_xacros_typing(text: str, keeps: bool) -> None:
    assert round_trips(text) is keeps


@pytest.mark.parametrize("text", ["${x}", "$(find p)", "a$$b", "$", "end$", "$${y}", "$$", "a $ b"])
def test_dollars_are_escaped_so_xacro_gives_them_back(text: str) -> None:
    source = f'<robot xmlns:xacro="http://www.ros.org/wiki/xacro" a="{escape_dollars(text)}">{escape_dollars(text)}</robot>'
    root = expand_string(source).document.root
    assert root.attrs["a"] == text
    assert root.children[0].data == text


def test_retyped_values_are_quoted_in_calls() -> None:
    values = ["0.10", "1e-3", "01", "true", "'q'", "1_0", "${x}", "-0", "2.5"]
    text = robot(*(wheel_link(f"w{i}", v) for i, v in enumerate(values)))
    result = refactor_text(text, properties=False)
    assert result.ok, result.proof.render()
    assert "radius=\"'0.10'\"" in result.xacro_text
    assert "radius=\"'01'\"" in result.xacro_text
    assert 'radius="2.5"' in result.xacro_text
    assert 'radius="$${x}"' in result.xacro_text


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.one_of(st.floats(allow_nan=False, allow_infinity=False).map(str),
                          st.integers(-20, 20).map(lambda i: f"{i:03d}"),
                          st.sampled_from(["1e-3", "0.10", "+1", "true", "False", "'x'", "1_0", "$", "${a}",
                                           "a&b", '"q"', "<x>", " 0.5 ", "inf"])),
                min_size=3, max_size=6))
def test_any_values_survive_the_proof(values: list[str]) -> None:
    text = robot(*(wheel_link(f"w{i}", v) for i, v in enumerate(values)))
    assert refactor_text(text).ok


# -- the proof ---------------------------------------------------------------------------------

REORDERED = robot('  <link name="base_link"/>\n', wheel_link("left"), wheel_link("right"),
                  wheel_joint("left", "0.2"), wheel_joint("right", "-0.2"))
NAIVE = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="wheel" params="side y">
    <link name="${side}_wheel_link">
      <inertial>
        <mass value="2.5"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
      </inertial>
      <visual>
        <geometry>
          <cylinder length="0.05" radius="0.1"/>
        </geometry>
      </visual>
    </link>
    <joint name="${side}_wheel_joint" type="continuous">
      <parent link="base_link"/>
      <child link="${side}_wheel_link"/>
      <origin rpy="0 0 0" xyz="0 ${y} 0"/>
      <axis xyz="0 1 0"/>
    </joint>
  </xacro:macro>
  <link name="base_link"/>
  <xacro:wheel side="left" y="0.2"/>
  <xacro:wheel side="right" y="-0.2"/>
</robot>
"""


def test_a_naive_factoring_that_reorders_elements_is_refused() -> None:
    proof = prove(parsed_root(REORDERED), NAIVE)
    assert not proof.ok
    first = proof.differences[0]
    assert first.path == "/robot"
    assert 'child 3: expected <link name="right_wheel_link">, found <joint name="left_wheel_joint">' in first.message
    assert "out of order" in first.message


def test_links_before_joints_are_not_paired_up() -> None:
    result = refactor_text(REORDERED)
    assert result.ok, result.proof.render()
    for macro in result.program.macros:
        tags = {n.tag for n in macro.body if isinstance(n, TElement)}
        assert not {"link", "joint"} <= tags


def test_the_proof_passes_for_the_same_robot() -> None:
    proof = prove(parsed_root(REORDERED), REORDERED)
    assert proof.ok and proof.elements == 26
    assert "passed" in proof.render()


def test_the_proof_compares_numbers_as_the_input_wrote_them() -> None:
    changed = REORDERED.replace('radius="0.1"', 'radius="0.10"', 1)
    proof = prove(parsed_root(REORDERED), changed)
    assert [d.render() for d in proof.differences] == [
        '/robot/link[2](left_wheel_link)/visual[2]/geometry[1]/cylinder[1]: attribute radius: expected "0.1", found "0.10"']


def test_the_proof_finds_missing_extra_and_text_differences() -> None:
    want = parsed_root('<r><a>x</a><b/><c/></r>')
    assert compare(want, parsed_root('<r><a>x</a><b/></r>'))[0][0].message == "child 3: expected <c>, found nothing"
    assert compare(want, parsed_root('<r><a>x</a><b/><c/><d/></r>'))[0][0].message == "child 4: unexpected <d>"
    assert "expected text 'x', found text 'y'" in compare(want, parsed_root('<r><a>y</a><b/><c/></r>'))[0][0].message
    assert compare(want, parsed_root('<r>\n  <a>x</a>\n  <!-- c -->\n  <b/><c/></r>'))[0] == []


def test_the_proof_reports_text_that_does_not_expand() -> None:
    proof = prove(parsed_root(REORDERED), '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:nope/></robot>')
    assert not proof.ok and proof.error is not None
    assert "unknown macro name: xacro:nope" in proof.render()


def test_a_failed_proof_writes_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    source = tmp_path / "robot.urdf"
    source.write_text(REORDERED)
    monkeypatch.setattr(refactor_module, "write_program", lambda program, header: NAIVE)
    out, err = io.StringIO(), io.StringIO()
    target = tmp_path / "robot.urdf.xacro"
    assert main([str(source), "-o", str(target)], out, err) == 1
    assert not target.exists()
    assert "proof failed" in err.getvalue() and "nothing written" in err.getvalue()
    assert "out of order" in err.getvalue()


# -- the output ------------------------------------------------------------------------------

def test_the_layout_is_header_properties_macros_body() -> None:
    text = robot("  <!-- the wheels -->\n", *(wheel_link(s) + wheel_joint(s, y) for s, y in
                                               [("left", "0.2"), ("right", "-0.2"), ("middle", "0")]),
                 '  <link name="base_link"><inertial><mass value="2.5"/></inertial></link>\n',
                 "  <!-- the end -->\n")
    result = refactor_text(text, source_name="robot.urdf")
    lines = result.xacro_text.splitlines()
    assert lines[0] == '<?xml version="1.0"?>'
    assert lines[1].startswith("<!-- Refactored from robot.urdf by `xacrokit refactor`: 1 macro, ")
    root = next(i for i, line in enumerate(lines) if line.startswith("<robot"))
    assert lines[root] == '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">'
    first_property = next(i for i, line in enumerate(lines) if "<xacro:property" in line)
    first_macro = next(i for i, line in enumerate(lines) if "<xacro:macro" in line)
    first_comment = next(i for i, line in enumerate(lines) if "the wheels" in line)
    assert root < first_property < first_macro < first_comment
    assert lines[first_comment + 1] == "" and lines[first_comment + 2].startswith("  <xacro:wheel ")
    assert lines[-2] == "  <!-- the end -->" and lines[-1] == "</robot>"
    tags = [line for line in lines[root + 1:-1] if line.lstrip().startswith("<")]
    assert all((len(line) - len(line.lstrip(" "))) % 2 == 0 for line in tags)
    assert '    <link name="${prefix}_wheel_link">' in lines and "        <mass value=\"${link_mass}\"/>" in lines


def test_comments_are_kept_in_the_expansion_too() -> None:
    text = robot("  <!-- the wheels -->\n", *(wheel_link(s) + wheel_joint(s, y) for s, y in
                                               [("left", "0.2"), ("right", "-0.2"), ("middle", "0")]))
    result = refactor_text(text)
    assert result.proof.comments == result.proof.comments_kept == 1
    assert "<!-- the wheels -->" in expand_string(result.xacro_text).text


def test_xacros_banner_is_dropped_and_other_comments_around_the_root_kept() -> None:
    flat = expand_string('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="b"><link name="a"/></robot>').text
    flat = flat.replace("<robot", "<!-- licence -->\n<robot")
    flat += "<!-- the end -->\n"
    result = refactor_text(flat)
    assert "autogenerated by xacro" not in result.xacro_text
    assert "<!-- licence -->\n<robot" in result.xacro_text
    assert result.xacro_text.endswith("</robot>\n<!-- the end -->\n")


def test_mixed_content_cdata_and_whitespace_text_round_trip() -> None:
    text = robot(*(f'  <gazebo reference="l{i}">\n    <plugin name="p">mixed <b>bold</b> text{i}</plugin>\n'
                   f'    <script><![CDATA[if (a < b) {{ ${{x}} }}]]></script>\n    <empty> </empty>\n'
                   f'    <mu1>0.5</mu1>\n  </gazebo>\n' for i in range(3)))
    result = refactor_text(text)
    assert result.ok, result.proof.render()
    assert result.program.macros


def test_text_right_in_the_root_is_left_as_it_was() -> None:
    links = "".join(f'<link name="l{i}"><visual><geometry><box size="1 2 {i}"/></geometry></visual></link>'
                    for i in range(4))
    result = refactor_text(robot("hello ", links, " bye"))
    assert result.ok, result.proof.render()
    assert result.program.macros == [] and result.program.properties == []


def test_no_call_is_put_into_mixed_content() -> None:
    inner = '<visual><geometry><box size="1 2 3"/></geometry><origin xyz="0 0 0"/></visual>'
    text = robot(*(f'  <link name="m{i}">\n    <plugin>text {inner} more</plugin>\n    {inner}\n  </link>\n'
                   for i in range(4)))
    result = refactor_text(text)
    assert result.ok, result.proof.render()
    assert f"<plugin>text {inner} more</plugin>" in result.xacro_text


def test_a_xacro_input_is_expanded_first(tmp_path: Path) -> None:
    source = tmp_path / "robot.urdf.xacro"
    source.write_text(
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="x">\n'
        '  <xacro:macro name="w" params="s"><link name="${s}_wheel_link"><visual><geometry>'
        '<cylinder length="0.05" radius="0.1"/></geometry></visual><collision><geometry>'
        '<cylinder length="0.05" radius="0.1"/></geometry></collision></link></xacro:macro>\n'
        '  <xacro:w s="left"/><xacro:w s="right"/><xacro:w s="back"/>\n</robot>\n')
    result = refactor_file(str(source))
    assert result.ok and result.report.expanded_first
    assert "before (expanded)" in result.report.render()
    assert [m.name for m in result.program.macros] == ["wheel"]


def test_the_report_lists_sizes_macros_and_properties() -> None:
    text = robot(*(wheel_link(s) + wheel_joint(s, y) for s, y in [("left", "0.2"), ("right", "-0.2")]),
                 '  <link name="base_link"><inertial><mass value="2.5"/></inertial></link>\n')
    report = refactor_text(text, source_name="w.urdf").report
    rendered = report.render()
    assert rendered.startswith("refactor w.urdf\n")
    assert f"before: {report.before_lines} lines, {report.before_bytes} bytes" in rendered
    assert re.search(r"wheel\s+2 uses\s+params: side xyz", rendered)
    assert re.search(r"link_mass\s+= 2.5\s+\(2 uses\)", rendered)   # the macro's and base_link's
    assert "proof: passed" in rendered
    assert report.line_ratio == report.after_lines / report.before_lines < 1


def test_generated_names_are_never_generic() -> None:
    text = robot('  <link name="head_link"/>\n', *(leg(n, c) for n, c in [(1, "Red"), (2, "Green"), (3, "Blue")]))
    program = refactor_text(text).program
    names = [m.name for m in program.macros] + [p for m in program.macros for p in m.params]
    names += [p.name for p in program.properties]
    assert names and not [n for n in names if GENERIC_NAME.match(n)]


# -- the command -------------------------------------------------------------------------------

@pytest.fixture()
def wheels(tmp_path: Path) -> Path:
    path = tmp_path / "wheels.urdf"
    path.write_text(robot(*(wheel_link(s) + wheel_joint(s, y) for s, y in [("left", "0.2"), ("right", "-0.2")])))
    return path


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(argv, out, err)
    return code, out.getvalue(), err.getvalue()


def test_command_writes_the_file_and_prints_the_report(wheels: Path) -> None:
    target = wheels.with_suffix(".urdf.xacro")
    code, out, err = run([str(wheels), "-o", str(target)])
    assert (code, err) == (0, "")
    assert "proof: passed" in out and "macros: 1" in out
    assert expand_string(target.read_text()).document.root.tag == "robot"


def test_command_without_output_prints_the_xacro_and_reports_on_stderr(wheels: Path) -> None:
    code, out, err = run([str(wheels)])
    assert code == 0
    assert out.startswith('<?xml version="1.0"?>') and "<xacro:wheel" in out
    assert err.startswith("refactor ")


def test_dry_run_prints_the_report_only(wheels: Path) -> None:
    target = wheels.with_suffix(".urdf.xacro")
    code, out, err = run([str(wheels), "--dry-run", "-o", str(target)])
    assert (code, err) == (0, "")
    assert out.startswith("refactor ") and "<xacro:" not in out
    assert not target.exists()


def test_command_options_reach_the_refactoring(wheels: Path) -> None:
    assert "macros: 0" in run([str(wheels), "--dry-run", "--min-repeat", "3"])[1]
    assert "properties: 0" in run([str(wheels), "--dry-run", "--no-properties"])[1]


@pytest.mark.parametrize("argv, message", [
    (["--min-repeat", "1"], "--min-repeat must be at least 2"),
    (["--min-repeat", "x"], "invalid int value"),
])
def test_command_rejects_bad_options(wheels: Path, argv: list[str], message: str) -> None:
    code, _, err = run([str(wheels), *argv])
    assert code == 2 and message in err


def test_command_reports_bad_input(tmp_path: Path) -> None:
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot><link></robot>\n")
    code, out, err = run([str(bad)])
    assert (code, out) == (2, "")
    assert "bad.urdf:1:16: error: XML parsing error: mismatched tag" in err
    code, out, err = run([str(tmp_path / "missing.urdf")])
    assert code == 2 and "cannot read" in err


def test_command_is_dispatched_by_xacrokit(wheels: Path) -> None:
    from xacrokit.cli import main as xacrokit_main
    out, err = io.StringIO(), io.StringIO()
    assert xacrokit_main(["refactor", str(wheels), "--dry-run"], out, err) == 0
    assert "proof: passed" in out.getvalue()


def test_rendered_templates_are_xacro_source() -> None:
    assert render_template(("a_", Ref("n"), "_${b}")) == "a_${n}_$${b}"
    assert render_template((Ref("n", offset=-2),)) == "${n - 2}"
    assert render_template((Ref("c", case="lower"),)) == "${c.lower()}"
