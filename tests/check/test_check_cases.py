"""Broken URDFs (one defect each) and valid ones, against `xacrokit check` and, when installed, check_urdf.

Each file in cases/ says what it expects on its second line (`<!-- expect: error limit-order: … -->`)
and marks the line the finding must point at with `<!-- defect -->`. Parity: whatever check_urdf
rejects, we reject; the defects it accepts, we still report.
"""

from __future__ import annotations

import re
import select
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from xacrokit.check import CHECKS, check_file

HERE = Path(__file__).resolve().parent
CASES = sorted((HERE / "cases").glob("*.urdf"))
VALID = sorted((HERE / "valid").glob("*.urdf"))
EXPECT = re.compile(r"<!-- expect: (error|warning) ([a-z0-9-]+): .+ -->")
CHECK_URDF = shutil.which("check_urdf")
OUTPUT_LIMIT = 1 << 20   # check_urdf prints a cyclic "tree" forever: that much output means it looped
SAFETY_NET = 120.0       # seconds; only against a hang without output, never reached by a normal run

needs_check_urdf = pytest.mark.skipif(CHECK_URDF is None, reason="check_urdf (liburdfdom-tools) is not installed")


def expectation(path: Path) -> tuple[str, str, int]:
    lines = path.read_text().splitlines()
    found = EXPECT.search(lines[1])
    assert found, f"{path.name}: line 2 must say <!-- expect: SEVERITY CHECK: what -->"
    marked = [number for number, line in enumerate(lines, 1) if "<!-- defect -->" in line]
    assert len(marked) == 1, f"{path.name}: mark exactly one line with <!-- defect -->"
    return found.group(1), found.group(2), marked[0]


def check_urdf_rejects(path: Path) -> tuple[bool, str]:
    """Whether check_urdf refuses `path`: a failing exit, an 'Error:' line, or an endless tree.

    urdfdom 3.0 prints 'Error: …' for a malformed link and still exits 0, so the message counts;
    on a cycle it prints the tree forever, so a megabyte of output counts too.
    """
    proc = subprocess.Popen([CHECK_URDF, str(path)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert proc.stdout is not None
    output = bytearray()
    deadline = time.monotonic() + SAFETY_NET
    looping = True
    try:
        while len(output) < OUTPUT_LIMIT and time.monotonic() < deadline:
            ready, _, _ = select.select([proc.stdout], [], [], 1.0)
            if ready:
                chunk = proc.stdout.read1(65536)   # type: ignore[attr-defined]
                if not chunk:
                    looping = False
                    break
                output += chunk
    finally:
        if looping:
            proc.kill()
        proc.wait()
        proc.stdout.close()
    text = output[:4000].decode("utf-8", "replace")
    return looping or proc.returncode != 0 or "Error:" in text, text


def test_there_are_enough_cases() -> None:
    """At least 30 broken URDFs, and every check id they name exists."""
    assert len(CASES) >= 30
    for case in CASES:
        severity, check, _ = expectation(case)
        assert check in CHECKS, f"{case.name}: unknown check {check}"
        assert CHECKS[check][0] == severity, f"{case.name}: {check} is an {CHECKS[check][0]}"


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_defect_is_reported_at_its_line(case: Path) -> None:
    """The one defect is the one finding: right severity, right check, right line of the file."""
    severity, check, line = expectation(case)
    findings = check_file(case)
    assert [(f.severity, f.check, f.source.pos.line if f.source.pos else None) for f in findings] \
        == [(severity, check, line)], "\n".join(f.render() for f in findings)
    assert findings[0].location.startswith(f"{case}:{line}:")


@pytest.mark.parametrize("case", VALID, ids=[c.stem for c in VALID])
def test_valid_urdf_has_no_findings(case: Path) -> None:
    """Valid descriptions (including forms parsers accept that look odd) give no finding at all."""
    findings = check_file(case)
    assert findings == [], "\n".join(f.render() for f in findings)


@needs_check_urdf
@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_parity_with_check_urdf(case: Path) -> None:
    """Wherever check_urdf rejects a case, we report an error."""
    rejected, output = check_urdf_rejects(case)
    if rejected:
        errors = [f for f in check_file(case) if f.severity == "error"]
        assert errors, f"check_urdf rejects {case.name} and we do not:\n{output}"


@needs_check_urdf
@pytest.mark.parametrize("case", VALID, ids=[c.stem for c in VALID])
def test_check_urdf_accepts_the_valid_cases(case: Path) -> None:
    """The valid set is valid for check_urdf too (so our silence there is parity, not blindness)."""
    rejected, output = check_urdf_rejects(case)
    assert not rejected, output


@needs_check_urdf
def test_check_urdf_misses_physics_defects_we_report() -> None:
    """check_urdf accepts the physics defects (mass, inertia, limits, axis), and we report each."""
    physics = ["mass_zero", "mass_negative", "inertia_zero", "inertia_negative_diagonal",
               "inertia_indefinite_products", "inertia_triangle", "inertia_triangle_rotated",
               "axis_zero", "limits_inverted", "effort_negative", "velocity_negative",
               "link_with_two_parents", "mimic_unknown_joint"]
    for name in physics:
        case = HERE / "cases" / f"{name}.urdf"
        rejected, output = check_urdf_rejects(case)
        assert not rejected, f"check_urdf now rejects {name}:\n{output}"
        assert check_file(case), name


@needs_check_urdf
def test_check_urdf_loops_on_a_cycle_with_a_root() -> None:
    """The reason a cycle must be ours to report: check_urdf prints its tree without end."""
    rejected, output = check_urdf_rejects(HERE / "cases" / "joint_to_itself.urdf")
    assert rejected and "Successfully Parsed" in output
