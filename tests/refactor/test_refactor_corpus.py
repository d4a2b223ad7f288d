"""Every corpus robot, expanded by the reference and refactored: the proof passes, and the reference
expands the refactored xacro to the same robot (skipped without ../shared or .venv-ref)."""

from __future__ import annotations

import hashlib
import re
from typing import Any, Callable

import pytest

from support.corpus import Robot, robots
from support.runs import CACHE, CORPUS, clean_env, reference_available, run_reference, tree_digest
from xacrokit.loader import parse_source
from xacrokit.refactor import RefactorResult, refactor_text
from xacrokit.refactor_proof import compare, without_xacro_namespace
from xacrokit.source import SourceFile

ROBOTS = robots()
GENERIC_NAME = re.compile(r"^(macro|param|p|prop|property|m)_?\d*$")

pytestmark = [
    pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present"),
    pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built"),
]


def flat(robot: Robot) -> str:
    run = run_reference(robot.argv(), robot.src, robot.env(), tree_digest(robot.src))
    assert run.returncode == 0, run.stderr
    return run.stdout


Refactored = Callable[[Robot], tuple[str, RefactorResult]]


@pytest.fixture(scope="module")
def refactored(refactor_sizes: dict[str, Any]) -> Refactored:
    """Each robot's flat URDF and its refactoring, made once for all the tests of this module."""
    cache: dict[str, tuple[str, RefactorResult]] = {}

    def get(robot: Robot) -> tuple[str, RefactorResult]:
        if robot.id not in cache:
            text = flat(robot)
            result = refactor_text(text, source_name=robot.top)
            refactor_sizes[robot.id] = result.report
            cache[robot.id] = (text, result)
        return cache[robot.id]
    return get


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_the_proof_passes(robot: Robot, refactored: Refactored) -> None:
    text, result = refactored(robot)
    assert result.ok, result.proof.render()
    assert result.proof.comments_kept == result.proof.comments
    assert result.report.after_lines <= result.report.before_lines
    assert result.program.macros, "no repeated structure found"


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_the_reference_expands_it_to_the_same_robot(robot: Robot, refactored: Refactored) -> None:
    text, result = refactored(robot)
    folder = CACHE / "refactor" / robot.id
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "robot.urdf.xacro").write_text(result.xacro_text)
    key = hashlib.sha256(result.xacro_text.encode()).hexdigest()
    run = run_reference(["robot.urdf.xacro"], folder, clean_env(), key)
    assert run.returncode == 0, run.stderr
    want = without_xacro_namespace(parse_source(SourceFile("flat", text)).root)
    differences, _ = compare(want, parse_source(SourceFile("reference", run.stdout)).root)
    assert [d.render() for d in differences] == []


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_names_are_never_generic(robot: Robot, refactored: Refactored) -> None:
    program = refactored(robot)[1].program
    names = [m.name for m in program.macros] + [p for m in program.macros for p in m.params]
    names += [p.name for p in program.properties]
    assert not [n for n in names if GENERIC_NAME.match(n)]
    assert all(n.isidentifier() for n in names)
