"""Every robot of ../shared/corpus expands byte-identical to the reference (skipped without it)."""

from __future__ import annotations

import pytest

from support.corpus import Robot, robots
from support.runs import CORPUS, reference_available, run_ours, run_reference, tree_digest

ROBOTS = robots()

pytestmark = [
    pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present"),
    pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built"),
]


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_robot_is_byte_identical(robot: Robot) -> None:
    env = robot.env()
    reference = run_reference(robot.argv(), robot.src, env, tree_digest(robot.src))
    assert reference.returncode == 0, reference.stderr
    ours = run_ours(robot.argv(), robot.src, env)
    assert ours.returncode == 0, ours.stderr
    assert ours.stderr == reference.stderr == ""
    assert ours.stdout == reference.stdout


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_robot_deps_match_reference(robot: Robot) -> None:
    env = robot.env()
    argv = [*robot.argv(), "--deps"]
    reference = run_reference(argv, robot.src, env, tree_digest(robot.src))
    ours = run_ours(argv, robot.src, env)
    assert reference.returncode == ours.returncode == 0
    # the reference prints a set in arbitrary order; we print it sorted
    assert ours.stdout == " ".join(sorted(set(reference.stdout.split())))


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_robot_yaml_configs_need_no_pyyaml(robot: Robot) -> None:
    """Every YAML file a corpus robot loads is read by the quick plain-YAML reader (importing
    PyYAML would cost more than the whole expansion)."""
    from xacrokit.yamlio import UNIT_TAGS
    from xacrokit.yamlplain import NOT_PLAIN, read_plain

    deps = run_ours([*robot.argv(), "--deps"], robot.src, robot.env())
    assert deps.returncode == 0, deps.stderr
    for name in deps.stdout.split():
        if name.endswith((".yaml", ".yml")):
            text = (robot.src / name).read_text(encoding="utf-8")
            assert read_plain(text, UNIT_TAGS, float) is not NOT_PLAIN, name
