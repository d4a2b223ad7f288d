"""Parsed trees are shared between expansions: no case may change one, and later runs give the same result.

loader.parse_shared hands every expansion in a process the same tree for the same file name
and text. That is only right if expanding never changes a source tree, on any path (success,
warnings or errors). Every differential, golden and corpus case runs twice in-process:
the trees parsed by the first run must be exactly as they were parsed, and the second run,
which reuses them, must print the same output and the same messages. A third run compiles every
plain subtree at its first use (subtree.py, normally after HOT uses) and must say the same too.
The command puts parsed subtrees that expand to copies of themselves into its document as they
are (api.expand_file's text_only); a fourth run copies them, and must say the same again.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from differential.test_cases import case_spec, discover, load_case, CASES
from golden.test_golden import CASES as GOLDEN_CASES, args_of, entry_of
from support.corpus import Robot, robots
from support.runs import CORPUS, clean_env, run_ours
from xacrokit import api, loader, subtree
from xacrokit.dom import Element
from xacrokit.memo import WeighedMemo
from xacrokit.source import Pos

# Element.static, .build and .read are the expander's notes (what the attributes are; how often
# the subtree was expanded, then its compiled form; whether a xacro tag's attributes were
# checked, or a plain element's written plan), filled in as it goes.
EXPANDER_NOTES = {"static", "build", "read"}


def snapshot(node: Any) -> Any:
    """Everything a node holds, recursively, as plain values (positions as file, line, column)."""
    if isinstance(node, Pos):
        return ("pos", node.path, node.line, node.col, node.end)
    if isinstance(node, (list, tuple)):
        return tuple(snapshot(n) for n in node)
    if isinstance(node, dict):
        return tuple((k, snapshot(v)) for k, v in node.items())
    slots = [s for cls in type(node).__mro__ for s in getattr(cls, "__slots__", ())]
    if not slots:
        return node
    fields = [(s, snapshot(getattr(node, s, None))) for s in slots
              if s not in EXPANDER_NOTES and s not in ("root", "source", "file")]
    if hasattr(node, "root"):   # a Document: its root is one of its children
        fields.append(("root", node.children.index(node.root)))
    return (type(node).__name__, tuple(fields))


@pytest.fixture()
def recorded(monkeypatch: pytest.MonkeyPatch) -> list[tuple[Any, Any]]:
    """Every tree parsed from now on, with its snapshot taken as it was parsed (no tree shared yet)."""
    trees: list[tuple[Any, Any]] = []
    parse = loader.parse_source

    def parse_and_record(source: Any, stack: Any = None) -> Any:
        document = parse(source, stack)
        trees.append((document, snapshot(document)))
        return document

    monkeypatch.setattr(loader, "parse_source", parse_and_record)
    monkeypatch.setattr(loader, "_parsed", WeighedMemo(loader.PARSED_BUDGET))
    return trees


def check_twice(argv: list[str], cwd: Path, env: dict[str, str], trees: list[tuple[Any, Any]]) -> None:
    """Run four times: walked, walked again on the shared trees, with every plain subtree
    compiled at its next use (subtree.py), and copying the static subtrees the command shares
    (text_only off); all four say exactly the same."""
    first = run_ours(argv, cwd, env)
    for document, before in trees:
        assert snapshot(document) == before, f"expanding changed the tree of {document.source.path}"
    parsed = len(trees)
    second = run_ours(argv, cwd, env)
    assert len(trees) == parsed, "the second run parsed again instead of sharing the trees"
    assert (second.returncode, second.stdout, second.stderr) == (first.returncode, first.stdout, first.stderr)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", 0)
        third = run_ours(argv, cwd, env)
    for document, before in trees:
        assert snapshot(document) == before, f"compiling changed the tree of {document.source.path}"
    assert (third.returncode, third.stdout, third.stderr) == (first.returncode, first.stdout, first.stderr)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(api, "_expand", copying(api._expand))
        fourth = run_ours(argv, cwd, env)
    assert (fourth.returncode, fourth.stdout, fourth.stderr) == (first.returncode, first.stdout, first.stderr)


def copying(expand: Any) -> Any:
    """api._expand with text_only off: every subtree copied into the document, none shared."""
    def expand_copying(*args: Any) -> Any:
        return expand(*args[:8], False)
    return expand_copying


IN_PROCESS = [c for c in discover() if not case_spec(c).get("process")]


@pytest.mark.parametrize("case", IN_PROCESS, ids=lambda p: str(p.relative_to(CASES)))
def test_differential_case_leaves_its_trees_unchanged(case: Path, recorded: list) -> None:
    argv, cwd, env = load_case(case)
    check_twice(argv, cwd, env, recorded)


@pytest.mark.parametrize("case", GOLDEN_CASES, ids=lambda p: p.name)
def test_golden_case_leaves_its_trees_unchanged(case: Path, recorded: list) -> None:
    argv = [entry_of(case), *(f"{k}:={v}" for k, v in args_of(case).items())]
    check_twice(argv, case, clean_env({"ROS_PACKAGE_PATH": str(case)}), recorded)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
@pytest.mark.parametrize("robot", robots(), ids=lambda r: r.id)
def test_corpus_robot_leaves_its_trees_unchanged(robot: Robot, recorded: list) -> None:
    check_twice(robot.argv(), robot.src, robot.env(), recorded)


def test_a_changed_tree_is_noticed() -> None:
    """The snapshot sees a change anywhere in a tree (so the tests above can fail)."""
    document = loader.parse_source(loader.SourceFile("robot.xacro", '<r a="1"><c>t</c></r>'))
    before = snapshot(document)
    inner = document.root.elements()[0]
    assert isinstance(inner, Element)
    inner.children[0].data = "u"
    assert snapshot(document) != before
