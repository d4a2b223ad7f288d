"""Unit tests for xacrokit.info: the summary numbers, the tree text and the command."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from xacrokit.api import expand_string
from xacrokit.info import main, render, summary, tree_lines
from xacrokit.urdf import parse_result

ROOT = Path(__file__).resolve().parents[2]
GURDY = ROOT / "examples" / "gurdy" / "robot" / "gurdy.urdf.xacro"
KINDS = ROOT / "tests" / "check" / "valid" / "joint_kinds.urdf"


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(argv, out, err)
    return code, out.getvalue(), err.getvalue()


def info_of(text: str) -> dict:
    return summary(parse_result(expand_string(text, "t.urdf")).robot)


def test_gurdy_summary() -> None:
    code, out, _ = run([str(GURDY), "--format", "json"])
    info = json.loads(out)
    assert code == 0
    assert (info["robot"], info["links"], info["links_with_inertial"], info["joints"]) == ("gurdy", 11, 10, 10)
    assert info["joints_by_type"] == {"revolute": 6, "fixed": 4}
    assert (info["dof"], info["mimic_joints"]) == (6, [])
    assert info["total_mass"] == pytest.approx(0.1)
    assert info["root_links"] == ["base_link"]
    assert info["leaf_links"] == ["footM1_link", "footM2_link", "footM3_link"]
    tree = info["tree"]
    assert tree[0] == {"link": "base_link", "depth": 0, "parent": None, "joint": None, "type": None}
    assert tree[1] == {"link": "head_link", "depth": 1, "parent": "base_link", "joint": "fixed", "type": "fixed"}
    assert [row["link"] for row in tree if row["depth"] == 2] == \
        ["upperleg_M1_link", "upperleg_M2_link", "upperleg_M3_link"]
    assert [row["link"] for row in tree[2:5]] == ["upperleg_M1_link", "lowerleg_M1_link", "footM1_link"]


def test_gurdy_text() -> None:
    code, out, err = run([str(GURDY)])
    assert (code, err) == (0, "")
    lines = out.splitlines()
    assert lines[:8] == [
        "robot: gurdy",
        "links: 11 (10 with inertial)",
        "joints: 10 (6 revolute, 4 fixed)",
        "degrees of freedom: 6",
        "total mass: 0.1 kg",
        "root link: base_link",
        "leaf links: footM1_link, footM2_link, footM3_link",
        "tree:",
    ]
    assert lines[8:12] == [
        "  base_link",
        "  `-- head_link  (fixed joint 'fixed')",
        "      |-- upperleg_M1_link  (revolute joint 'head_upperlegM1_joint')",
        "      |   `-- lowerleg_M1_link  (revolute joint 'upperlegM1_lowerlegM1_joint')",
    ]
    assert lines[-1] == "              `-- footM3_link  (fixed joint 'basefoot_peg_M3_basefoot_peg_M3_joint_joint')"


def test_dof_counts_each_type_and_skips_mimic_joints() -> None:
    """floating 6 + continuous 1 + planar 3; the mimic joint follows another and adds nothing."""
    code, out, _ = run([str(KINDS), "--format", "json"])
    info = json.loads(out)
    assert info["dof"] == 10 and info["mimic_joints"] == ["copy"]
    assert info["joints_by_type"] == {"continuous": 2, "fixed": 1, "floating": 1, "planar": 1}
    assert "degrees of freedom: 10 (not counting 1 mimic joint)" in run([str(KINDS)])[1]


def test_several_roots_and_a_cycle_do_not_loop() -> None:
    info = info_of('<robot name="r"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>'
                   '<joint name="cd" type="fixed"><parent link="c"/><child link="d"/></joint>'
                   '<joint name="dc" type="fixed"><parent link="d"/><child link="c"/></joint></robot>')
    assert info["root_links"] == ["a", "b"]
    assert tree_lines(info["tree"]) == ["a", "b"]   # c and d are in no tree
    assert "root links: a, b" in render(info)
    cyclic = info_of('<robot name="r"><link name="c"/><link name="d"/>'
                     '<joint name="cd" type="fixed"><parent link="c"/><child link="d"/></joint>'
                     '<joint name="dc" type="fixed"><parent link="d"/><child link="c"/></joint></robot>')
    assert cyclic["root_links"] == [] and "root links: none (the joints form a cycle)" in render(cyclic)


def test_tree_lines_branches() -> None:
    info = info_of('<robot name="r"><link name="r"/><link name="a"/><link name="a1"/><link name="a2"/>'
                   '<link name="b"/><link name="b1"/>'
                   '<joint name="ja" type="fixed"><parent link="r"/><child link="a"/></joint>'
                   '<joint name="j1" type="revolute"><parent link="a"/><child link="a1"/>'
                   '<limit effort="1" velocity="1"/></joint>'
                   '<joint name="j2" type="fixed"><parent link="a"/><child link="a2"/></joint>'
                   '<joint name="jb" type="prismatic"><parent link="r"/><child link="b"/>'
                   '<limit effort="1" velocity="1"/></joint>'
                   '<joint name="jb1" type="fixed"><parent link="b"/><child link="b1"/></joint></robot>')
    assert tree_lines(info["tree"]) == ["r",
                                        "|-- a  (fixed joint 'ja')",
                                        "|   |-- a1  (revolute joint 'j1')",
                                        "|   `-- a2  (fixed joint 'j2')",
                                        "`-- b  (prismatic joint 'jb')",
                                        "    `-- b1  (fixed joint 'jb1')"]


def test_a_very_deep_tree(tmp_path: Path) -> None:
    """Thousands of links in a chain: no recursion limit is hit, in text or in JSON."""
    count = 2500
    parts = ['<robot name="chain"><link name="l0"/>']
    for i in range(1, count):
        parts.append(f'<link name="l{i}"/><joint name="j{i}" type="fixed"><parent link="l{i - 1}"/>'
                     f'<child link="l{i}"/></joint>')
    path = tmp_path / "chain.urdf"
    path.write_text("".join(parts) + "</robot>")
    code, out, _ = run([str(path), "--format", "json"])
    assert code == 0 and json.loads(out)["tree"][-1]["depth"] == count - 1
    code, out, _ = run([str(path)])
    assert code == 0 and out.rstrip().endswith("`-- l2499  (fixed joint 'j2499')")


def test_mass_ignores_links_without_inertial() -> None:
    info = info_of('<robot name="r"><link name="a"><inertial><mass value="1.5"/>'
                   '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
                   '<link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>')
    assert (info["total_mass"], info["links_with_inertial"]) == (1.5, 1)


def test_unexpandable_and_not_urdf(tmp_path: Path) -> None:
    bad = tmp_path / "bad.xacro"
    bad.write_text('<robot name="r">${nope}</robot>')
    assert run([str(bad)])[0] == 2
    sdf = tmp_path / "w.sdf"
    sdf.write_text("<sdf/>")
    code, out, err = run([str(sdf)])
    assert code == 2 and out == "" and "not a URDF" in err


def test_internal_error(monkeypatch: pytest.MonkeyPatch) -> None:
    def explode(robot):
        raise KeyError("boom")
    monkeypatch.setattr("xacrokit.info.summary", explode)
    code, out, err = run([str(GURDY)])
    assert code == 2 and out == "" and "internal error: KeyError" in err
