"""`xacrokit graph`: the kinematic tree as Graphviz DOT (links as nodes, joints as labelled edges)."""

from __future__ import annotations

import os
import shutil
import subprocess
from typing import Sequence, TextIO

from .urdf import Joint, Robot

__all__ = ["to_dot", "render_with_dot", "GraphvizMissing", "main"]

TEXT_FORMATS = {".dot": "dot", ".gv": "dot"}
RENDERED_FORMATS = {".svg": "svg", ".png": "png", ".pdf": "pdf"}


class GraphvizMissing(RuntimeError):
    """Graphviz's `dot` program is not on PATH."""


def quote(text: str | None) -> str:
    """A DOT double-quoted string (backslashes and quotes escaped, newlines as \\n)."""
    text = text or ""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _numbers(values: Sequence[float]) -> str:
    return " ".join(f"{v:.6g}" if v != 0 else "0" for v in values)


def edge_label(joint: Joint) -> str:
    """Name, type and origin of a joint, one per line (as urdf_to_graphviz shows them)."""
    lines = [joint.name or "(unnamed)", f"({joint.type or 'no type'})",
             f"xyz: {_numbers(joint.origin.xyz)}", f"rpy: {_numbers(joint.origin.rpy)}"]
    if joint.mimic is not None and joint.mimic.joint:
        lines.append(f"mimics {joint.mimic.joint}")
    return "\n".join(lines)


def to_dot(robot: Robot) -> str:
    """The DOT text: one box per link, one edge per joint; links that joints name but the robot
    lacks are drawn dashed in red."""
    known = robot.link_names()
    missing = [name for j in robot.joints for name in (j.parent, j.child)
               if name is not None and name not in known]
    lines = [f"digraph {quote(robot.name or 'robot')} {{",
             "  rankdir=TB;",
             '  node [shape=box, style="rounded,filled", fillcolor="#eef3fb", fontname="Helvetica"];',
             '  edge [fontname="Helvetica", fontsize=10];']
    lines.extend(f"  {quote(name)};" for name in known)
    lines.extend(f'  {quote(name)} [style="dashed", color="red", fontcolor="red", '
                 f'label={quote(name + chr(10) + "(missing)")}];' for name in dict.fromkeys(missing))
    for joint in robot.joints:
        if joint.parent is None or joint.child is None:
            continue
        style = ', style="dashed"' if joint.type == "fixed" else ""
        lines.append(f"  {quote(joint.parent)} -> {quote(joint.child)} "
                     f"[label={quote(edge_label(joint))}{style}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def render_with_dot(dot_text: str, fmt: str, path: str) -> None:
    """Write `path` in `fmt` (svg, png, pdf) with Graphviz; GraphvizMissing or RuntimeError if not."""
    program = shutil.which("dot")
    if program is None:
        raise GraphvizMissing("Graphviz's 'dot' program is not installed (or not on PATH)")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    done = subprocess.run([program, f"-T{fmt}", "-o", path], input=dot_text.encode("utf-8"),
                          capture_output=True, timeout=300)
    if done.returncode != 0:
        message = done.stderr.decode("utf-8", "replace").strip()
        raise RuntimeError(message or f"dot exited with {done.returncode}")


def main(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit graph FILE [-o tree.dot|.gv|.svg|.png|.pdf]`: DOT on stdout without -o."""
    from .cli import EXIT_ERROR, EXIT_OK, input_parser, parse_input_args, write_output
    from .urdf import robot_for_tool
    parser = input_parser("xacrokit graph", "Draw the kinematic tree: links as boxes, joints as "
                          "edges labelled with their type and origin.")
    parser.add_argument("-o", dest="output", metavar="FILE",
                        help="write FILE: .dot/.gv (DOT), or .svg/.png/.pdf through Graphviz's dot; "
                             "without -o the DOT goes to stdout")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    extension = os.path.splitext(options.output or "")[1].lower()
    if options.output is not None and extension not in {**TEXT_FORMATS, **RENDERED_FORMATS}:
        stderr.write(f"xacrokit graph: error: cannot tell the format of '{options.output}': "
                     "use .dot, .gv, .svg, .png or .pdf\n")
        return EXIT_ERROR
    dot_text = robot_for_tool(options, mappings, stderr, to_dot)
    if dot_text is None:
        return EXIT_ERROR
    try:
        if extension in RENDERED_FORMATS:
            render_with_dot(dot_text, RENDERED_FORMATS[extension], options.output)
        else:
            write_output(dot_text, options.output, stdout)
    except GraphvizMissing as exc:
        stem = os.path.splitext(options.output)[0]
        stderr.write(f"xacrokit graph: error: cannot write {options.output}: {exc}; install "
                     f"Graphviz (e.g. apt install graphviz), or write DOT with -o {stem}.dot\n")
        return EXIT_ERROR
    except (OSError, RuntimeError, subprocess.SubprocessError) as exc:
        stderr.write(f"xacrokit graph: error: cannot write {options.output}: {exc}\n")
        return EXIT_ERROR
    return EXIT_OK
