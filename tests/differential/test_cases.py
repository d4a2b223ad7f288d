"""Differential tests: every case in tests/differential/cases runs through the reference and us."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from support.runs import ament_prefix, clean_env, reference_available, run_ours, run_ours_process, run_reference, tree_digest

CASES = Path(__file__).resolve().parent / "cases"


def discover() -> list[Path]:
    found = {p.parent for p in CASES.rglob("case.json")} | {p.parent for p in CASES.rglob("robot.xacro")}
    # nested helper folders of a case are not cases of their own
    cases = sorted(found)
    return [c for c in cases if not any(other in c.parents for other in cases)]


def case_spec(case: Path) -> dict:
    return json.loads((case / "case.json").read_text()) if (case / "case.json").exists() else {}


def load_case(case: Path) -> tuple[list[str], Path, dict[str, str]]:
    spec = case_spec(case)
    env = dict(spec.get("env", {}))
    packages = spec.get("packages")
    if packages:
        name = str(case.relative_to(CASES)).replace("/", "__")
        prefix = ament_prefix({k: case / v for k, v in packages.items()}, name)
        env["AMENT_PREFIX_PATH"] = str(prefix)
    argv = [spec.get("entry", "robot.xacro"), *spec.get("args", [])]
    return argv, case / spec.get("cwd", "."), clean_env(env)


@pytest.mark.skipif(not reference_available(), reason="reference venv .venv-ref not built (make test builds it)")
@pytest.mark.parametrize("case", discover(), ids=lambda p: str(p.relative_to(CASES)))
def test_case_matches_reference(case: Path) -> None:
    spec = case_spec(case)
    argv, cwd, env = load_case(case)
    reference = run_reference(argv, cwd, env, tree_digest(case))
    # cases that write to the process's own stdout by path cannot run in-process
    ours = (run_ours_process if spec.get("process") else run_ours)(argv, cwd, env)
    if "deliberate" in spec:
        # A documented difference: the reference fails (or crashes), we give the expected output.
        assert reference.returncode != 0, "the reference no longer differs here"
        expected = (case / spec["expected"]).read_text().replace("{case_dir}", str(case))
        assert ours.returncode == 0, ours.stderr
        assert ours.stdout == expected
        return
    if spec.get("compare") == "status":
        assert (ours.returncode == 0) == (reference.returncode == 0)
        return
    if reference.returncode == 0:
        assert ours.returncode == 0, f"reference succeeded, we failed:\n{ours.stderr}"
        assert ours.stdout == reference.stdout
        if not reference.stderr:
            assert ours.stderr == "", "reference printed nothing on stderr, we did"
    else:
        assert ours.returncode != 0, f"reference failed ({reference.stderr.strip()[-300:]}), we succeeded"
        assert ours.stdout == ""
        assert "Traceback" not in ours.stderr
