"""Every robot of ../shared/corpus: `xacrokit check --skip-meshes` finds no error, check_urdf accepts it.

Skipped without ../shared. Warnings are allowed (several robots have real ones, see docs/check.md).
"""

from __future__ import annotations

import io
import shutil
import subprocess

import pytest

from support.corpus import Robot, robots
from support.runs import CORPUS, environment
from xacrokit.api import expand_file
from xacrokit.check import main as check_main

ROBOTS = robots()
CHECK_URDF = shutil.which("check_urdf")

pytestmark = pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")


@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_corpus_robot_has_no_errors(robot: Robot) -> None:
    out, err = io.StringIO(), io.StringIO()
    with environment(robot.src, robot.env()):
        code = check_main([*robot.argv(), "--skip-meshes"], out, err)
    assert code == 0, out.getvalue() + err.getvalue()
    assert out.getvalue().splitlines()[-1].startswith(f"{robot.top}: 0 errors, ")


@pytest.mark.skipif(CHECK_URDF is None, reason="check_urdf (liburdfdom-tools) is not installed")
@pytest.mark.parametrize("robot", ROBOTS, ids=[r.id for r in ROBOTS])
def test_corpus_robot_passes_check_urdf(robot: Robot, tmp_path) -> None:
    with environment(robot.src, robot.env()):
        text = expand_file(robot.top, robot.args, on_warning=lambda diagnostic: None).text
    urdf = tmp_path / f"{robot.id}.urdf"
    urdf.write_text(text)
    done = subprocess.run([CHECK_URDF, str(urdf)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and "Error:" not in done.stdout + done.stderr, done.stderr
