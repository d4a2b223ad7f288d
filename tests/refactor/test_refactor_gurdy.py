"""Gurdy, expanded to a flat URDF and refactored back: proven, its legs are macro calls, half the size."""

from __future__ import annotations

import hashlib
import io
import re
from pathlib import Path
from typing import Any

import pytest

from support.runs import CACHE, ROOT, clean_env, reference_available, run_reference
from xacrokit.api import expand_file
from xacrokit.loader import parse_source
from xacrokit.refactor import RefactorResult, main, refactor_text
from xacrokit.refactor_model import TCall, lit
from xacrokit.refactor_proof import compare, without_xacro_namespace
from xacrokit.source import SourceFile

GURDY = ROOT / "examples" / "gurdy" / "robot" / "gurdy.urdf.xacro"
GENERIC_NAME = re.compile(r"^(macro|param|p|prop|property|m)_?\d*$")


@pytest.fixture(scope="module")
def flat() -> str:
    return expand_file(str(GURDY), on_warning=lambda d: None).text


@pytest.fixture(scope="module")
def result(flat: str, refactor_sizes: dict[str, Any]) -> RefactorResult:
    refactored = refactor_text(flat, source_name="gurdy.urdf")
    refactor_sizes["gurdy (example)"] = refactored.report
    return refactored


def leg_calls(result: RefactorResult) -> list[TCall]:
    """The calls in the robot's body that make a numbered leg."""
    return [n for n in result.program.root.children if isinstance(n, TCall) and "number" in n.args]


def test_the_proof_passes(result: RefactorResult) -> None:
    assert result.ok, result.proof.render()
    assert result.proof.elements > 250
    assert result.proof.comments == result.proof.comments_kept


def test_the_three_legs_are_macro_calls(result: RefactorResult) -> None:
    calls = leg_calls(result)
    assert len(calls) == 3 and len({c.macro for c in calls}) == 1
    assert [c.args["number"] for c in calls] == [lit("1"), lit("2"), lit("3")]
    for number in (1, 2, 3):
        assert f"upperleg_M{number}_link" not in result.xacro_text
        assert f"footM{number}_link" not in result.xacro_text


def test_the_legs_are_readable_macros(result: RefactorResult) -> None:
    leg = result.program.macro(leg_calls(result)[0].macro)
    assert leg.name == "upperleg"
    assert leg.params == ["number", "rpy", "xyz", "material"]
    text = result.xacro_text
    assert '<joint name="head_upperlegM${number}_joint" type="revolute">' in text
    assert '<xacro:transmission number="${number + 3}"' in text
    assert "<material>Gazebo/${material.capitalize()}</material>" in text
    names = [m.name for m in result.program.macros] + [p for m in result.program.macros for p in m.params]
    names += [p.name for p in result.program.properties]
    assert not [n for n in names if GENERIC_NAME.match(n)]


def test_the_result_has_at_most_half_the_lines(flat: str, result: RefactorResult) -> None:
    assert result.report.before_lines == flat.count("\n")
    assert result.report.after_lines == result.xacro_text.count("\n")
    assert result.report.after_lines * 2 <= result.report.before_lines


def test_the_reference_xacro_expands_it_to_the_same_robot(flat: str, result: RefactorResult) -> None:
    if not reference_available():
        pytest.skip("reference venv .venv-ref not built")
    folder = CACHE / "refactor" / "gurdy"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "gurdy.urdf.xacro").write_text(result.xacro_text)
    key = hashlib.sha256(result.xacro_text.encode()).hexdigest()
    run = run_reference(["gurdy.urdf.xacro"], folder, clean_env(), key)
    assert run.returncode == 0, run.stderr
    want = without_xacro_namespace(parse_source(SourceFile("flat", flat)).root)
    differences, _ = compare(want, parse_source(SourceFile("reference", run.stdout)).root)
    assert differences == []


def test_the_command_refactors_the_xacro_itself(tmp_path: Path) -> None:
    target = tmp_path / "gurdy.urdf.xacro"
    out, err = io.StringIO(), io.StringIO()
    assert main([str(GURDY), "-o", str(target)], out, err) == 0, err.getvalue()
    assert "before (expanded): " in out.getvalue() and "proof: passed" in out.getvalue()
    assert target.read_text().count("<xacro:upperleg ") == 3
