"""The refactor tests' summary: how much smaller each robot gets with `xacrokit refactor`."""

from __future__ import annotations

from typing import Any

import pytest

SIZES = pytest.StashKey[dict]()


@pytest.fixture(scope="session")
def refactor_sizes(pytestconfig: pytest.Config) -> dict[str, Any]:
    """Robot name → its refactoring report; printed at the end of the run."""
    return pytestconfig.stash.setdefault(SIZES, {})


def pytest_terminal_summary(terminalreporter: Any, exitstatus: int, config: pytest.Config) -> None:
    sizes = config.stash.get(SIZES, None)
    if not sizes:
        return
    terminalreporter.section("xacrokit refactor: size of the xacro / size of the flat URDF")
    terminalreporter.write_line(f"{'robot':<28} {'lines':>13} {'ratio':>6} {'bytes':>17} {'ratio':>6}"
                                f"  macros  properties")
    for robot in sorted(sizes):
        report = sizes[robot]
        terminalreporter.write_line(
            f"{robot:<28} {report.before_lines:>6}->{report.after_lines:<6} {report.line_ratio:>6.0%} "
            f"{report.before_bytes:>8}->{report.after_bytes:<8} "
            f"{report.after_bytes / report.before_bytes:>6.0%}  {len(report.macros):>6}  {len(report.properties):>10}")
