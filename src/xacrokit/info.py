"""`xacrokit info`: a robot's name, counts, degrees of freedom, mass, root and leaves, and its tree."""

from __future__ import annotations

import math
from typing import Any, Iterator, Sequence, TextIO

from .urdf import JOINT_TYPES, Joint, Robot

__all__ = ["summary", "walk", "tree_lines", "render", "main"]


def summary(robot: Robot) -> dict[str, Any]:
    """Everything `info` reports, as plain data (the JSON output)."""
    by_type = {kind: sum(1 for j in robot.joints if j.type == kind) for kind in JOINT_TYPES}
    mimic = [j.name for j in robot.joints if j.mimic is not None]
    masses = [link.inertial.mass for link in robot.links
              if link.inertial is not None and link.inertial.mass is not None]
    return {
        "robot": robot.name,
        "links": len(robot.links),
        "links_with_inertial": sum(1 for link in robot.links if link.inertial is not None),
        "joints": len(robot.joints),
        "joints_by_type": {kind: count for kind, count in by_type.items() if count},
        "dof": sum(j.dof for j in robot.joints if j.mimic is None),
        "mimic_joints": mimic,
        "total_mass": math.fsum(masses),
        "root_links": robot.root_links(),
        "leaf_links": robot.leaf_links(),
        "tree": list(walk(robot)),
    }


def walk(robot: Robot) -> Iterator[dict[str, Any]]:
    """The links depth first from each root, each once: link, depth, parent link, joint and its type."""
    children = robot.children()
    seen: set[str] = set()
    stack: list[tuple[str, Joint | None, int]] = [(root, None, 0) for root in reversed(robot.root_links())]
    while stack:
        link, joint, depth = stack.pop()
        if link in seen:
            continue
        seen.add(link)
        yield {"link": link, "depth": depth, "parent": joint.parent if joint else None,
               "joint": joint.name if joint else None, "type": joint.type if joint else None}
        stack.extend((j.child, j, depth + 1) for j in reversed(children.get(link, []))   # type: ignore[misc]
                     if j.child not in seen)


def tree_lines(rows: list[dict[str, Any]]) -> list[str]:
    """The tree (the rows of `walk`) as indented text: one link per line, with its joint."""
    last = [False] * len(rows)
    later: list[bool] = []   # per depth: has a later sibling been seen (scanning backwards)
    for index in reversed(range(len(rows))):
        depth = rows[index]["depth"]
        del later[depth + 1:]
        later.extend([False] * (depth + 1 - len(later)))
        last[index] = not later[depth]
        later[depth] = True
    lines: list[str] = []
    lasts: list[bool] = []   # for each level above the current row: was that ancestor a last child
    for row, is_last in zip(rows, last):
        depth = row["depth"]
        del lasts[max(depth - 1, 0):]
        if depth == 0:
            lines.append(row["link"])
            continue
        prefix = "".join("    " if flag else "|   " for flag in lasts)
        lines.append(f"{prefix}{'`-- ' if is_last else '|-- '}{row['link']}  "
                     f"({row['type']} joint '{row['joint']}')")
        lasts.append(is_last)
    return lines


def render(info: dict[str, Any]) -> str:
    counts = ", ".join(f"{count} {kind}" for kind, count in info["joints_by_type"].items())
    mimic = info["mimic_joints"]
    lines = [
        f"robot: {info['robot']}",
        f"links: {info['links']} ({info['links_with_inertial']} with inertial)",
        f"joints: {info['joints']}" + (f" ({counts})" if counts else ""),
        f"degrees of freedom: {info['dof']}"
        + (f" (not counting {len(mimic)} mimic joint{'s' if len(mimic) != 1 else ''})" if mimic else ""),
        f"total mass: {info['total_mass']:.6g} kg",
        f"root link{'s' if len(info['root_links']) != 1 else ''}: "
        + (", ".join(info["root_links"]) or "none (the joints form a cycle)"),
        "leaf links: " + (", ".join(info["leaf_links"]) or "none"),
        "tree:",
    ]
    lines.extend("  " + line for line in tree_lines(info["tree"]))
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit info FILE [name:=value ...]`: 0, or 2 when the file cannot be expanded or is not a URDF."""
    from .cli import EXIT_ERROR, EXIT_OK, input_parser, parse_input_args
    from .urdf import robot_for_tool
    parser = input_parser("xacrokit info", "Summarise the robot a xacro (or URDF) file describes.")
    parser.add_argument("--format", choices=["text", "json"], default="text",
                        help="text (default) or json")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    info = robot_for_tool(options, mappings, stderr, summary)
    if info is None:
        return EXIT_ERROR
    if options.format == "json":
        import json
        stdout.write(json.dumps(info, indent=2) + "\n")
    else:
        stdout.write(render(info))
    return EXIT_OK
