"""Unit tests for xacrokit.graph: the DOT we write, and rendering through Graphviz when it is installed."""

from __future__ import annotations

import io
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from xacrokit.api import expand_string
from xacrokit.graph import edge_label, main, quote, to_dot
from xacrokit.urdf import parse_result

ROOT = Path(__file__).resolve().parents[2]
GURDY = ROOT / "examples" / "gurdy" / "robot" / "gurdy.urdf.xacro"
DOT = shutil.which("dot")
needs_dot = pytest.mark.skipif(DOT is None, reason="Graphviz's dot is not installed")

TWO = """<robot name="two">
  <link name="base"/><link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 1.5708 0"/>
    <limit effort="1" velocity="1"/>
  </joint>
</robot>"""


def robot_of(text: str):
    return parse_result(expand_string(text, "t.urdf")).robot


def run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(argv, out, err)
    return code, out.getvalue(), err.getvalue()


def test_dot_has_links_as_nodes_and_joints_as_labelled_edges() -> None:
    dot = to_dot(robot_of(TWO))
    lines = dot.splitlines()
    assert lines[0] == 'digraph "two" {' and lines[-1] == "}"
    assert '  "base";' in lines and '  "arm";' in lines
    assert '  "base" -> "arm" [label="shoulder\\n(revolute)\\nxyz: 0 0 0.5\\nrpy: 0 1.5708 0"];' in lines


def test_fixed_joints_are_dashed_and_mimic_is_labelled() -> None:
    dot = to_dot(robot_of("""<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="f" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="m" type="continuous"><parent link="a"/><child link="c"/><mimic joint="f"/></joint>
      </robot>"""))
    assert '"a" -> "b" [label="f\\n(fixed)\\nxyz: 0 0 0\\nrpy: 0 0 0", style="dashed"];' in dot
    assert '"a" -> "c" [label="m\\n(continuous)\\nxyz: 0 0 0\\nrpy: 0 0 0\\nmimics f"];' in dot


def test_missing_links_are_drawn_in_red() -> None:
    dot = to_dot(robot_of('<robot name="r"><link name="a"/><joint name="j" type="fixed">'
                          '<parent link="a"/><child link="ghost"/></joint></robot>'))
    assert '"ghost" [style="dashed", color="red", fontcolor="red", label="ghost\\n(missing)"];' in dot
    assert '"a" -> "ghost"' in dot


def test_quoting() -> None:
    assert quote('say "hi"\\now') == '"say \\"hi\\"\\\\now"'
    assert quote("two\nlines") == '"two\\nlines"'
    assert quote(None) == '""'


def test_edge_label_of_unnamed_untyped_joint() -> None:
    joint = robot_of('<robot name="r"><link name="a"/><link name="b"/><joint>'
                     '<parent link="a"/><child link="b"/></joint></robot>').joints[0]
    assert edge_label(joint) == "(unnamed)\n(no type)\nxyz: 0 0 0\nrpy: 0 0 0"


def test_default_writes_dot_to_stdout() -> None:
    code, out, err = run([str(GURDY)])
    assert (code, err) == (0, "")
    assert out.startswith('digraph "gurdy" {')
    assert out.count(" -> ") == 10 and '"head_link" -> "upperleg_M1_link"' in out


def test_dot_file(tmp_path: Path) -> None:
    target = tmp_path / "out" / "tree.dot"
    code, out, _ = run([str(GURDY), "-o", str(target)])
    assert code == 0 and out == ""
    assert target.read_text() == run([str(GURDY)])[1]


@needs_dot
def test_dot_output_is_valid_graphviz(tmp_path: Path) -> None:
    done = subprocess.run([DOT, "-Tplain"], input=run([str(GURDY)])[1], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert sum(1 for line in done.stdout.splitlines() if line.startswith("node ")) == 11


@needs_dot
def test_svg_through_dot(tmp_path: Path) -> None:
    target = tmp_path / "gurdy.svg"
    code, _, err = run([str(GURDY), "-o", str(target)])
    assert (code, err) == (0, "")
    svg = ET.parse(target).getroot()
    titles = {t.text for t in svg.iter("{http://www.w3.org/2000/svg}title")}
    assert {"base_link", "head_link", "footM3_link"} <= titles
    assert "head_link&#45;&gt;upperleg_M1_link" in target.read_text()


@needs_dot
@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG"), (".pdf", b"%PDF")])
def test_binary_formats_through_dot(tmp_path: Path, suffix: str, magic: bytes) -> None:
    target = tmp_path / f"tree{suffix}"
    assert run([str(GURDY), "-o", str(target)])[0] == 0
    assert target.read_bytes().startswith(magic)


def test_without_dot_a_clear_message(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))   # a folder without dot
    target = tmp_path / "tree.svg"
    code, out, err = run([str(GURDY), "-o", str(target)])
    assert code == 2 and out == "" and not target.exists()
    assert "Graphviz's 'dot' program is not installed" in err
    assert f"-o {tmp_path / 'tree'}.dot" in err


def test_unknown_extension(tmp_path: Path) -> None:
    code, _, err = run([str(GURDY), "-o", str(tmp_path / "tree.jpeg")])
    assert code == 2 and "use .dot, .gv, .svg, .png or .pdf" in err


def test_unexpandable_input(tmp_path: Path) -> None:
    bad = tmp_path / "bad.xacro"
    bad.write_text('<robot name="r">${nope}</robot>')
    code, out, err = run([str(bad)])
    assert code == 2 and out == "" and "nope" in err


def test_not_a_urdf(tmp_path: Path) -> None:
    path = tmp_path / "w.sdf"
    path.write_text("<sdf/>")
    code, out, err = run([str(path)])
    assert code == 2 and out == "" and "not a URDF" in err


def test_internal_error(monkeypatch: pytest.MonkeyPatch) -> None:
    def explode(robot):
        raise KeyError("boom")
    monkeypatch.setattr("xacrokit.graph.to_dot", explode)
    code, out, err = run([str(GURDY)])
    assert code == 2 and out == "" and "internal error: KeyError" in err
