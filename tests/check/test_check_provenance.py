"""Findings point at the xacro source: the macro body line that wrote the element and the call lines.

provenance/ seeds defects in macros of parts.xacro called from robot.urdf.xacro; the Gurdy example
gets seeded defects in a copy. Line numbers are found by searching the files, never hard-coded.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from xacrokit.check import check_file
from xacrokit.urdf import Finding

HERE = Path(__file__).resolve().parent
SEEDED = HERE / "provenance"
GURDY = HERE.parents[1] / "examples" / "gurdy"


def marked_line(path: Path, marker: str) -> int:
    lines = [n for n, line in enumerate(path.read_text().splitlines(), 1) if marker in line]
    assert len(lines) == 1, f"{path.name}: expected one line marked {marker!r}"
    return lines[0]


def line_of(path: Path, text: str, occurrence: int = 0) -> int:
    lines = [n for n, line in enumerate(path.read_text().splitlines(), 1) if text in line]
    assert len(lines) > occurrence, f"{path}: {text!r} not found (has the example changed?)"
    return lines[occurrence]


def where(finding: Finding) -> tuple[str, int]:
    pos = finding.source.pos
    assert pos is not None
    return Path(pos.path).name, pos.line


def calls(finding: Finding) -> list[tuple[str, int]]:
    """The `called from FILE:LINE:COL` lines of the finding's stack, as (file name, line)."""
    found = []
    for line in finding.stack:
        match = re.fullmatch(r"called from (.+):(\d+):\d+", line)
        if match:
            found.append((Path(match.group(1)).name, int(match.group(2))))
    return found


@pytest.fixture(scope="module")
def seeded() -> list[Finding]:
    return check_file(SEEDED / "robot.urdf.xacro")


def only(findings: list[Finding], check: str, text: str) -> Finding:
    chosen = [f for f in findings if f.check == check and text in f.message]
    assert len(chosen) == 1, "\n".join(f.render() for f in findings)
    return chosen[0]


def test_defect_in_macro_names_body_line_and_call_line(seeded: list[Finding]) -> None:
    """mass 0 passed at the call: the finding is the <mass> line of the macro body, called from the call."""
    finding = only(seeded, "mass", "'upper'")
    assert where(finding) == ("parts.xacro", marked_line(SEEDED / "parts.xacro", "body: mass"))
    assert calls(finding) == [("robot.urdf.xacro", marked_line(SEEDED / "robot.urdf.xacro", "call: mass"))]
    assert finding.stack[0].startswith("in macro 'box_link' (defined at ")
    assert finding.path == "/robot/link[@name='upper']/inertial/mass"


def test_attribute_column_is_the_value_written_in_the_macro(seeded: list[Finding]) -> None:
    """The column is where lower="${lower}" is written in the macro body."""
    finding = only(seeded, "limit-order", "'shoulder'")
    body = marked_line(SEEDED / "parts.xacro", "body: limit")
    assert where(finding) == ("parts.xacro", body)
    text = (SEEDED / "parts.xacro").read_text().splitlines()[body - 1]
    assert finding.source.pos.col == text.index('lower="') + len('lower="') + 1
    assert calls(finding) == [("robot.urdf.xacro", marked_line(SEEDED / "robot.urdf.xacro", "call: limit"))]


def test_unknown_link_from_a_macro(seeded: list[Finding]) -> None:
    finding = only(seeded, "unknown-link", "'lowr'")
    assert where(finding) == ("parts.xacro", marked_line(SEEDED / "parts.xacro", "body: child"))
    assert calls(finding) == [("robot.urdf.xacro", marked_line(SEEDED / "robot.urdf.xacro", "call: child"))]
    assert finding.hint == "did you mean 'lower'?"


def test_nested_macros_give_the_whole_chain(seeded: list[Finding]) -> None:
    """segment -> box_link: the stack has both calls, innermost first."""
    finding = only(seeded, "mass", "'hand'")
    assert where(finding) == ("parts.xacro", marked_line(SEEDED / "parts.xacro", "body: mass"))
    assert calls(finding) == [("parts.xacro", marked_line(SEEDED / "parts.xacro", "body: segment")),
                              ("robot.urdf.xacro", marked_line(SEEDED / "robot.urdf.xacro", "call: segment"))]
    assert [line.split(" (")[0] for line in finding.stack if line.startswith("in macro")] == \
        ["in macro 'box_link'", "in macro 'segment'"]


def test_json_carries_the_same_provenance(seeded: list[Finding]) -> None:
    data = only(seeded, "mass", "'upper'").to_dict()
    assert data["location"].endswith(f"parts.xacro:{marked_line(SEEDED / 'parts.xacro', 'body: mass')}:22")
    assert any(line.startswith("called from ") and "robot.urdf.xacro" in line for line in data["stack"])


# -- the Gurdy example with seeded defects ---------------------------------------------------------

SEEDS = [   # (file, text, replacement)
    ("gurdy.urdf.xacro", '<xacro:property name="knee_lower" value="-2.9"/>',
     '<xacro:property name="knee_lower" value="2.9"/>'),
    ("gurdy.urdf.xacro", 'joint="head_upperlegM${number}_joint"/>', 'joint="head_upperleg${number}_joint"/>'),
    ("gurdy.urdf.xacro", 'mesh="gurdy_upperleg"/>', 'mesh="gurdy_upper_leg"/>'),
    ("gurdy.urdf.xacro", '<xacro:gazebo_contact link="head_link"/>', '<xacro:gazebo_contact link="head"/>'),
    # the feet get mass 0: sphere_inertial is called once, in gurdy_leg
    ("gurdy.urdf.xacro", '<xacro:sphere_inertial mass="${m}"', '<xacro:sphere_inertial mass="0"'),
]


@pytest.fixture(scope="module")
def gurdy(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[Finding]]:
    if not (GURDY / "robot" / "gurdy.urdf.xacro").exists():
        pytest.skip("examples/gurdy is not present")
    copy = tmp_path_factory.mktemp("seeded") / "gurdy_description"
    shutil.copytree(GURDY, copy)
    for name, text, replacement in SEEDS:
        path = copy / "robot" / name
        content = path.read_text()
        assert text in content, f"seed {text!r} no longer matches the example"
        path.write_text(content.replace(text, replacement, 1))
    findings = check_file(copy / "robot" / "gurdy.urdf.xacro", packages={"gurdy_description": copy})
    return copy / "robot", findings


def test_gurdy_is_clean_with_its_meshes() -> None:
    """The example as shipped: no finding, with mesh files checked through package://."""
    assert check_file(GURDY / "robot" / "gurdy.urdf.xacro",
                      packages={"gurdy_description": GURDY}) == []


def test_gurdy_seeded_limit(gurdy: tuple[Path, list[Finding]]) -> None:
    folder, findings = gurdy
    top = folder / "gurdy.urdf.xacro"
    chosen = [f for f in findings if f.check == "limit-order"]
    assert {f.path for f in chosen} == {f"/robot/joint[@name='upperlegM{n}_lowerlegM{n}_joint']/limit"
                                        for n in (1, 2, 3)}
    limit_line = line_of(top, 'lower="${knee_lower}"')
    assert {where(f) for f in chosen} == {("gurdy.urdf.xacro", limit_line)}
    assert sorted(calls(f)[0][1] for f in chosen) == [line_of(top, f'<xacro:gurdy_leg number="{n}"')
                                                      for n in (1, 2, 3)]


def test_gurdy_seeded_transmission(gurdy: tuple[Path, list[Finding]]) -> None:
    """Two macro frames: leg_transmission's <joint>, called inside gurdy_leg, called per leg."""
    folder, findings = gurdy
    top = folder / "gurdy.urdf.xacro"
    chosen = [f for f in findings if f.check == "transmission"]
    assert len(chosen) == 3
    body = line_of(top, '<joint name="${joint}">')
    inner_call = line_of(top, 'joint="head_upperleg${number}_joint"/>')
    for finding in chosen:
        assert where(finding) == ("gurdy.urdf.xacro", body)
        assert calls(finding)[0] == ("gurdy.urdf.xacro", inner_call)


def test_gurdy_seeded_mesh(gurdy: tuple[Path, list[Finding]]) -> None:
    folder, findings = gurdy
    top = folder / "gurdy.urdf.xacro"
    chosen = [f for f in findings if f.check == "mesh"]
    assert len(chosen) == 3 and all("gurdy_upper_leg.stl" in f.message for f in chosen)
    assert {where(f) for f in chosen} == {("gurdy.urdf.xacro", line_of(top, '<mesh filename="${mesh_path}'))}
    assert calls(chosen[0])[:2] == [("gurdy.urdf.xacro", line_of(top, '<xacro:mesh_geometry name="${mesh}"/>')),
                                    ("gurdy.urdf.xacro", line_of(top, '<xacro:leg_segment_link name="upperleg_M'))]


def test_gurdy_seeded_gazebo_reference(gurdy: tuple[Path, list[Finding]]) -> None:
    """The <gazebo> is written in gurdy.gazebo.xacro; the call is in gurdy.urdf.xacro."""
    folder, findings = gurdy
    chosen = [f for f in findings if f.check == "gazebo-reference"]
    assert len(chosen) == 1 and chosen[0].severity == "warning"
    assert where(chosen[0]) == ("gurdy.gazebo.xacro", line_of(folder / "gurdy.gazebo.xacro", '<gazebo reference="${link}">'))
    assert calls(chosen[0]) == [("gurdy.urdf.xacro", line_of(folder / "gurdy.urdf.xacro", '<xacro:gazebo_contact link="head"/>'))]
    assert chosen[0].hint == "did you mean 'head_link'?"


def test_gurdy_seeded_mass(gurdy: tuple[Path, list[Finding]]) -> None:
    folder, findings = gurdy
    top = folder / "gurdy.urdf.xacro"
    chosen = [f for f in findings if f.check == "mass"]
    assert [f.path for f in chosen] == [f"/robot/link[@name='footM{n}_link']/inertial/mass" for n in (1, 2, 3)]
    # the second <mass value="${mass}"/> of the file: the one in sphere_inertial
    assert {where(f) for f in chosen} == {("gurdy.urdf.xacro", line_of(top, '<mass value="${mass}"/>', 1))}
    assert [calls(f)[0] for f in chosen] == [("gurdy.urdf.xacro", line_of(top, '<xacro:sphere_inertial mass="0"'))] * 3


def test_gurdy_nothing_but_the_seeds(gurdy: tuple[Path, list[Finding]]) -> None:
    """No finding other than those the seeds cause (the zero-mass foot also has zero inertia)."""
    _, findings = gurdy
    assert {f.check for f in findings} == {"limit-order", "transmission", "mesh", "gazebo-reference",
                                           "mass", "inertia"}
