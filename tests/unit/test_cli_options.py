"""The xacro command line read without argparse (cli.quick_options) means what argparse reads."""

from __future__ import annotations

import pytest

from xacrokit.cli import expand_parser, quick_options


def argparse_reading(rest: list[str], allow_lint: bool) -> dict[str, object]:
    parser = expand_parser("xacro")
    if allow_lint:
        parser.add_argument("--lint", action="store_true")
    return vars(parser.parse_args(rest))


# command lines as launch files and users write them: each must take the quick path
PLAIN = [
    ["robot.urdf.xacro"],
    ["robot.urdf.xacro", "-o", "robot.urdf"],
    ["-o", "out/robot.urdf", "robot.urdf.xacro"],
    ["robot.urdf.xacro", "--inorder"],
    ["-i", "robot.urdf.xacro"],
    ["robot.urdf.xacro", "-q"],
    ["robot.urdf.xacro", "-v", "-v"],
    ["robot.urdf.xacro", "--verbosity", "3"],
    ["robot.urdf.xacro", "-q", "--verbosity", "2"],
    ["robot.urdf.xacro", "--verbosity", "2", "-q"],
    ["robot.urdf.xacro", "--deps"],
    ["robot.urdf.xacro", "--root-dir", "/tmp"],
    ["robot.urdf.xacro", "--cache", "/tmp/c"],
    ["robot.urdf.xacro", "--package", "pkg=/opt/pkg", "--package", "b=c=d"],
    ["robot.urdf.xacro", "--untrusted", "--allow-dir", "a", "--allow-dir", "b"],
    ["robot.urdf.xacro", "--max-elements", "12", "--max-work", "+7", "--max-int-bits", " 9 "],
    ["robot.urdf.xacro", "-o", "a.urdf", "-o", "b.urdf"],
    ["", "-o", "x"],
]

# everything else is argparse's to read (and to refuse with its own words)
UNUSUAL = [
    [], ["-h"], ["--help"], ["robot.xacro", "--inord"], ["robot.xacro", "-o"],
    ["robot.xacro", "-o", "-"], ["robot.xacro", "-ofile"], ["robot.xacro", "--cache=/tmp"],
    ["a.xacro", "b.xacro"], ["robot.xacro", "-qv"], ["robot.xacro", "--verbosity", "x"],
    ["robot.xacro", "--verbosity", "-1"], ["robot.xacro", "--max-elements", "1.5"],
    ["robot.xacro", "--package", "nodir"], ["robot.xacro", "--package", "=dir"],
    ["robot.xacro", "--"], ["-", "robot.xacro"], ["robot.xacro", "--bogus", "x"],
    ["robot.xacro", "--lint"], ["-o", "out.urdf"],
]


@pytest.mark.parametrize("rest", PLAIN, ids=" ".join)
def test_plain_command_lines_read_as_argparse_reads_them(rest: list[str]) -> None:
    quick = quick_options(rest)
    assert quick is not None
    assert vars(quick) == argparse_reading(rest, False)


@pytest.mark.parametrize("rest", [["robot.xacro", "--lint"], ["--lint", "-q", "robot.xacro"]])
def test_lint_flag_of_the_xacrokit_command(rest: list[str]) -> None:
    quick = quick_options(rest, allow_lint=True)
    assert quick is not None and quick.lint is True
    assert vars(quick) == argparse_reading(rest, True)


@pytest.mark.parametrize("rest", UNUSUAL, ids=lambda r: " ".join(r) or "<empty>")
def test_unusual_command_lines_go_to_argparse(rest: list[str]) -> None:
    assert quick_options(rest) is None


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

WORDS = ["robot.xacro", "b.xacro", "-o", "out.urdf", "-q", "-v", "-i", "--inorder", "--deps",
         "--verbosity", "2", "-3", "x", "--cache", "c", "--package", "p=d", "p", "--untrusted",
         "--allow-dir", "--root-dir", "--max-work", "10", "--", "-", "--lint", "--inord", "-h", ""]


@settings(max_examples=3000, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=7))
def test_any_command_line_the_quick_reader_takes_reads_as_argparse_reads_it(rest: list[str]) -> None:
    import contextlib
    import io
    for allow_lint in (False, True):
        quick = quick_options(rest, allow_lint)
        if quick is None:
            continue
        with contextlib.redirect_stderr(io.StringIO()):
            assert vars(quick) == argparse_reading(rest, allow_lint)
