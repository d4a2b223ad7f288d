"""Error goldens: each tests/errors/<case>/ fails with exactly its expected.stderr.

Every case also checks: exit status 2, nothing on stdout, no traceback, and that an existing
`-o` target is left untouched with no temporary file beside it. Set XACROKIT_UPDATE_GOLDENS=1
to rewrite the expected files after a deliberate change of wording (then review the diff).

A case folder holds the input files (`robot.xacro` is the entry unless case.json says "entry"),
`case.json` ({"describe": ..., "args": [...], "env": {...}, "entry": ..., "cwd": ...}; only
"describe" is required) and `expected.stderr` (the case folder's absolute path written as
{case_dir}). The reference xacro 2.1.1 fails on every case too; "describe" says so where it
fails differently on purpose (a traceback, exit status 1) and where an argument is ours only
(`--package`, `--max-macro-depth`).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from support.runs import clean_env, reference_available, run_ours, run_reference, tree_digest

CASES = Path(__file__).resolve().parent
UPDATE = os.environ.get("XACROKIT_UPDATE_GOLDENS") == "1"
SENTINEL = "previous output, must survive\n"
OURS_ONLY = ("--package", "--max-", "--untrusted", "--allow-dir")


def discover() -> list[Path]:
    return sorted(p.parent for p in CASES.glob("*/case.json"))


@pytest.mark.parametrize("case", discover(), ids=lambda p: p.name)
def test_error_case(case: Path, tmp_path: Path) -> None:
    spec = json.loads((case / "case.json").read_text())
    target = tmp_path / "out" / "robot.urdf"
    target.parent.mkdir()
    target.write_text(SENTINEL)
    argv = [spec.get("entry", "robot.xacro"), *spec.get("args", []), "-o", str(target)]
    env = clean_env(spec.get("env"))
    run = run_ours(argv, case / spec.get("cwd", "."), env)
    expected_file = case / "expected.stderr"
    stderr = run.stderr.replace(str(case), "{case_dir}")
    if UPDATE:
        expected_file.write_text(stderr)
    assert run.returncode == 2
    assert run.stdout == ""
    assert "Traceback" not in run.stderr
    assert target.read_text() == SENTINEL, "the existing -o target was modified"
    assert sorted(p.name for p in target.parent.iterdir()) == ["robot.urdf"], "a temporary file was left"
    assert stderr == expected_file.read_text()


@pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built (make test builds it)")
@pytest.mark.parametrize("case", discover(), ids=lambda p: p.name)
def test_reference_fails_too(case: Path) -> None:
    """Every error case is an error for xacro 2.1.1 as well (our options aside: they are dropped)."""
    spec = json.loads((case / "case.json").read_text())
    args = [a for a in spec.get("args", []) if not a.startswith(OURS_ONLY)]
    argv = [spec.get("entry", "robot.xacro"), *args]
    env = clean_env(spec.get("env"))
    reference = run_reference(argv, case / spec.get("cwd", "."), env, tree_digest(case))
    assert reference.returncode != 0, f"xacro 2.1.1 accepts this case:\n{reference.stdout[:500]}"
