"""Instruction counts of xacrokit at two revisions (valgrind), for A/B tests that timing cannot settle.

On a shared VM a timing moves by ±10-20% between runs, more than most single changes gain. The
number of instructions a run executes does not move: this script counts them with valgrind's
cachegrind (user-space instructions only; system time, page faults and cache misses are not
seen), for the working tree and for a base revision (default HEAD), and prints both and the
change. It does not run the reference: it compares xacrokit with itself. Speed targets are
`make bench`'s business.

    .venv/bin/python bench/instructions.py [--base REV] [--robots pr2,abb_irb2400]
                                           [--families siblings/1000] [--warm N] [--cli]

Per robot (or generated family case, see bench/generate.py): one in-process run after `--warm`
runs (parsed trees are shared and hot subtrees compiled by then), and with `--cli` the whole
`xacro` command. Needs valgrind (`apt-get install valgrind`).

A run's count is the difference of two processes, one making one run more, so it also holds
what that run leaves to the rest of the process (a collection, the teardown): right for A/B at
one size, not for growth between sizes. For that, count inside the run alone: call it through
`functools.reduce` and give callgrind `--collect-atstart=no --toggle-collect=functools_reduce`.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PYTHON = ROOT / ".venv" / "bin" / "python"
CORPUS = ROOT.parent / "shared" / "corpus"
GENERATED = ROOT / ".cache" / "bench" / "gen"
AMENT = ROOT / ".cache" / "bench" / "ament"

# Runs `reps` expansions after `warm` ones; the difference of two such counts is one run's.
RUNNER = """
import json, os, sys
sys.path.insert(0, sys.argv[1])
from xacrokit import api
folder, top, warm, reps = sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
os.chdir(folder)
args = json.loads(sys.argv[6])
for _ in range(warm + reps):
    api.process_file(top, dict(args))
"""


def count(argv: list[str], env: dict[str, str], cwd: Path | None = None) -> int:
    """Instructions executed by a whole process (cachegrind's `I refs`)."""
    done = subprocess.run(["valgrind", "--tool=cachegrind", "--cache-sim=no",
                           "--cachegrind-out-file=/dev/null", *argv],
                          env=env, cwd=cwd, capture_output=True, text=True, check=False)
    for line in done.stderr.splitlines():
        if "I   refs:" in line or "I refs:" in line:
            return int(line.split(":")[1].replace(",", "").strip())
    raise SystemExit(f"valgrind gave no count for {argv}:\n{done.stderr[-2000:]}")


def base_tree(revision: str, folder: Path) -> Path:
    """`src/` of `revision`, unpacked into `folder` (git archive), compiled to bytecode."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", revision, "src"],
                             capture_output=True, check=True).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(folder, filter="data")
    return folder / "src"


def cases(options: argparse.Namespace) -> list[tuple[str, Path, str, dict[str, str], dict[str, str]]]:
    """(label, folder, top file, mappings, extra environment) of every case asked for."""
    import json
    found = []
    for robot in filter(None, options.robots.split(",")):
        meta = json.loads((CORPUS / robot / "robot.json").read_text())
        env = {"AMENT_PREFIX_PATH": str(AMENT / robot)} if (AMENT / robot).is_dir() else \
            {"ROS_PACKAGE_PATH": str(CORPUS / robot / "src")}
        found.append((robot, CORPUS / robot / "src", meta["top"],
                      {k: str(v) for k, v in meta.get("args", {}).items()}, env))
    for family in filter(None, options.families.split(",")):
        found.append((family, GENERATED / family, "robot.urdf.xacro", {}, {}))
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", default="HEAD", help="the revision to compare with (default HEAD)")
    parser.add_argument("--robots", default="pr2,abb_irb2400", help="corpus robots (comma-separated)")
    parser.add_argument("--families", default="", help="generated cases, e.g. siblings/1000,fanout/1000")
    parser.add_argument("--warm", type=int, default=20, help="runs before the counted one (default 20)")
    parser.add_argument("--cli", action="store_true", help="also count the whole `xacro` command")
    options = parser.parse_args()
    if shutil.which("valgrind") is None:
        raise SystemExit("valgrind is not installed: apt-get install valgrind")
    import json
    with tempfile.TemporaryDirectory() as scratch:
        trees = {"work": ROOT / "src", options.base: base_tree(options.base, Path(scratch))}
        for tree in trees.values():
            subprocess.run([str(PYTHON), "-m", "compileall", "-q", str(tree)], check=True)
        env = dict(os.environ, PYTHONHASHSEED="0", PYTHONDONTWRITEBYTECODE="1")
        print(f"{'case':<28} {'kind':<6} {options.base:>14} {'work':>14} {'change':>8}")
        for label, folder, top, mappings, extra in cases(options):
            for kind in ["run", "cli"] if options.cli else ["run"]:
                result = {}
                for name, tree in trees.items():
                    case_env = dict(env, **extra)
                    if kind == "run":
                        base = [str(PYTHON), "-c", RUNNER, str(tree), str(folder), top,
                                str(options.warm)]
                        once = count([*base, "0", json.dumps(mappings)], case_env)
                        twice = count([*base, "1", json.dumps(mappings)], case_env)
                        result[name] = twice - once
                    else:
                        argv = [str(PYTHON), str(ROOT / "bin" / "xacro"), top,
                                *(f"{k}:={v}" for k, v in mappings.items())]
                        result[name] = count(argv, dict(case_env, PYTHONPATH=str(tree)), folder)
                before, after = result[options.base], result["work"]
                print(f"{label:<28} {kind:<6} {before:>14,} {after:>14,} {(after / before - 1) * 100:>+7.2f}%",
                      flush=True)

if __name__ == "__main__":
    sys.exit(main())
