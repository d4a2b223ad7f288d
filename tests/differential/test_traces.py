"""--verbosity 3 and 4 log the same property, macro and namespace definitions and uses as the
reference, in the same order and at the same depths (the bundled Gurdy, every corpus robot).

Only what is logged is compared: (indentation, set/use, name) of each entry. The values are
written differently on purpose (a macro is `Macro('leg', 'number *origin')` here, an object
address in the reference; a namespace is one line here, its whole parent chain there).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from support.corpus import Robot, robots
from support.runs import CORPUS, ROOT, clean_env, reference_available, run_ours, run_reference, tree_digest

pytestmark = pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built")

ENTRY = re.compile(r"^( *)(set|use) ([^:\s]+):", re.MULTILINE)
GURDY = ROOT / "examples" / "gurdy" / "robot"
ROBOTS = robots()


def logged(stderr: str) -> list[tuple[int, str, str]]:
    """(indentation, action, name) of every trace entry, in order (a value's other lines,
    such as a namespace's parents, start otherwise)."""
    return [(len(m.group(1)), m.group(2), m.group(3)) for m in ENTRY.finditer(stderr)]


def same_traces(argv: list[str], cwd: Path, env: dict[str, str]) -> int:
    """Both sides' traces of one run; returns how many entries they hold."""
    reference = run_reference(argv, cwd, env, tree_digest(cwd))
    ours = run_ours(argv, cwd, env)
    assert reference.returncode == ours.returncode == 0, ours.stderr
    assert ours.stdout == reference.stdout
    assert logged(ours.stderr) == logged(reference.stderr)
    return len(logged(ours.stderr))


@pytest.mark.parametrize("verbosity", ["3", "4"])
def test_gurdy_traces_match_the_reference(verbosity: str) -> None:
    entries = same_traces([f"--verbosity={verbosity}", "gurdy.urdf.xacro"], GURDY, clean_env())
    assert entries > 100   # properties, macros, blocks and namespaces: something was compared


def test_namespaces_and_their_names_are_logged_as_in_the_reference(tmp_path: Path) -> None:
    """An include namespace logs both of its tables; python.*, math.* and xacro.* log the
    name read; a macro's definition and a block parameter log like properties."""
    (tmp_path / "y.yaml").write_text("a: 1\n")
    (tmp_path / "part.xacro").write_text(
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="w" value="2"/>'
        '<xacro:macro name="m" params="*b"><xacro:insert_block name="b"/></xacro:macro></robot>')
    (tmp_path / "r.xacro").write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="part.xacro" ns="p"/>\n'
        '  <xacro:property name="x" value="${math.pi / 2}"/>\n'
        '  <link name="l${x} ${p.w} ${xacro.load_yaml(\'y.yaml\')[\'a\']} ${python.abs(-1)}"/>\n'
        '  <xacro:p.m><origin xyz="${math.e}"/></xacro:p.m>\n'
        '</robot>\n')
    for verbosity in ("3", "4"):
        assert same_traces([f"--verbosity={verbosity}", "r.xacro"], tmp_path, clean_env()) >= 8


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_corpus_traces_match_the_reference(robot: Robot) -> None:
    for verbosity in ("3", "4"):
        same_traces([f"--verbosity={verbosity}", *robot.argv()], robot.src, robot.env())
