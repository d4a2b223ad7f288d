"""`xacrokit refactor`: a flat URDF becomes a xacro with macros and properties, proven to expand back to it."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Mapping, Sequence, TextIO

from . import dom
from .refactor_group import factor_macros
from .refactor_model import XACRO_URI, Program, from_document
from .refactor_proof import Proof, prove
from .refactor_props import factor_properties
from .refactor_write import write_program
from .source import SourceFile


@dataclass
class MacroSummary:
    name: str
    params: list[str]
    uses: int


@dataclass
class PropertySummary:
    name: str
    value: str
    uses: int


@dataclass
class Report:
    """Sizes before and after, what was created, and the proof."""

    source: str
    before_lines: int
    before_bytes: int
    after_lines: int
    after_bytes: int
    macros: list[MacroSummary]
    properties: list[PropertySummary]
    proof: Proof
    expanded_first: bool = False

    @property
    def line_ratio(self) -> float:
        return self.after_lines / self.before_lines if self.before_lines else 1.0

    def render(self) -> str:
        before = "before (expanded): " if self.expanded_first else "before: "
        lines = [f"refactor {self.source}",
                 f"  {before}{self.before_lines} lines, {self.before_bytes} bytes",
                 f"  after:  {self.after_lines} lines, {self.after_bytes} bytes "
                 f"({_percent(self.after_lines, self.before_lines)} of the lines, "
                 f"{_percent(self.after_bytes, self.before_bytes)} of the bytes)"]
        lines.append(f"  macros: {len(self.macros)}")
        width = max((len(m.name) for m in self.macros), default=0)
        for macro in self.macros:
            params = " ".join(macro.params) or "(no parameters)"
            lines.append(f"    {macro.name:<{width}}  {macro.uses} use{'s' if macro.uses != 1 else ''}  "
                         f"params: {params}")
        lines.append(f"  properties: {len(self.properties)}")
        width = max((len(p.name) for p in self.properties), default=0)
        for prop in self.properties:
            lines.append(f"    {prop.name:<{width}} = {prop.value}  ({prop.uses} uses)")
        lines.append("  " + self.proof.render().replace("\n", "\n  "))
        if self.proof.ok and self.proof.comments:
            lines.append(f"  comments: {self.proof.comments_kept} of {self.proof.comments} kept in the expansion")
        return "\n".join(lines) + "\n"


def _percent(part: int, whole: int) -> str:
    return f"{round(100 * part / whole)}%" if whole else "100%"


@dataclass
class RefactorResult:
    xacro_text: str
    report: Report
    program: Program

    @property
    def proof(self) -> Proof:
        return self.report.proof

    @property
    def ok(self) -> bool:
        return self.report.proof.ok


def count_lines(text: str) -> int:
    return text.count("\n") + (1 if text and not text.endswith("\n") else 0)


def needs_expansion(document: dom.Document) -> bool:
    """A xacro document: it declares the xacro namespace or uses xacro: tags."""
    root = document.root
    if any(v == XACRO_URI for k, v in root.attrs.items() if k.startswith("xmlns")):
        return True
    stack = [root]
    while stack:
        node = stack.pop()
        if node.tag.startswith("xacro:"):
            return True
        stack.extend(c for c in node.children if c.kind == dom.ELEMENT)
    return False


def refactor_document(document: dom.Document, flat_text: str, *, source_name: str = "robot.urdf",
                      min_repeat: int = 2, properties: bool = True, expanded_first: bool = False,
                      output_name: str | None = None) -> RefactorResult:
    """Refactor a parsed flat document whose text is `flat_text`; the proof is always run."""
    if min_repeat < 2:
        raise ValueError("min_repeat must be at least 2")
    program = from_document(document)
    if not program.root.mixed:   # text right in the root: xacro tags there would add whitespace to it
        factor_macros(program, min_repeat)
        if properties:
            factor_properties(program, min_repeat)
    header = [f"Refactored from {os.path.basename(source_name)} by `xacrokit refactor`: "
              f"{_count(len(program.macros), 'macro')}, {_count(len(program.properties), 'property')}.",
              f"Expanding it gives back the same elements, attributes and text (proven when written)."]
    text = write_program(program, header)
    proof = prove(document.root, text, output_name)
    report = Report(source_name, count_lines(flat_text), len(flat_text.encode()), count_lines(text),
                    len(text.encode()), [MacroSummary(m.name, list(m.params), m.uses) for m in program.macros],
                    [PropertySummary(p.name, p.value, p.uses) for p in program.properties], proof,
                    expanded_first)
    return RefactorResult(text, report, program)


def _count(number: int, word: str) -> str:
    plural = word[:-1] + "ies" if word.endswith("y") else word + "s"
    return f"{number} {word if number == 1 else plural}"


def refactor_text(text: str, *, min_repeat: int = 2, properties: bool = True,
                  source_name: str = "robot.urdf", mappings: Mapping[str, Any] | None = None,
                  **expand_options: Any) -> RefactorResult:
    """Refactor URDF text (xacro text is expanded first, with `mappings` and `expand_options`)."""
    from .api import expand_string
    from .loader import parse_source
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    document = parse_source(SourceFile(source_name, text))
    expanded = needs_expansion(document)
    if expanded:
        result = expand_string(text, source_name, mappings, **expand_options)
        text, document = result.text, parse_source(SourceFile(source_name, result.text))
    return refactor_document(document, text, source_name=source_name, min_repeat=min_repeat,
                             properties=properties, expanded_first=expanded)


def refactor_file(path: str, mappings: Mapping[str, Any] | None = None, *, min_repeat: int = 2,
                  properties: bool = True, packages: Mapping[str, Any] | None = None,
                  root_dir: str | None = None, output_name: str | None = None,
                  **settings: Any) -> RefactorResult:
    """Refactor a URDF file; a .xacro (or a file using xacro) is expanded first by our processor
    (`settings` are expand_file's: trusted=False, allow_dirs, limits)."""
    from .api import expand_file
    from .loader import parse_source, read_source
    opened = os.path.join(root_dir or os.curdir, path)
    source = read_source(opened, path)
    document = parse_source(source)
    text = source.text
    expanded = path.endswith(".xacro") or needs_expansion(document)
    if expanded:
        result = expand_file(path, mappings, packages=packages, root_dir=root_dir,
                             on_warning=lambda d: None, **settings)
        text = result.text
        document = parse_source(SourceFile(path, text))
    return refactor_document(document, text, source_name=path, min_repeat=min_repeat,
                             properties=properties, expanded_first=expanded, output_name=output_name)


def main(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit refactor FILE [-o OUT] [--dry-run] [--min-repeat N] [--no-properties]`."""
    from .cli import (EXIT_ERROR, EXIT_FINDINGS, EXIT_OK, guarded, input_parser, limit_settings,
                      parse_input_args, write_output)
    parser = input_parser("xacrokit refactor", "Turn a flat URDF (or a .xacro, expanded first) into a "
                          "xacro with macros for repeated parts and properties for repeated constants. "
                          "The result is expanded and compared with the input before anything is written.")
    parser.add_argument("-o", dest="output", metavar="FILE", help="write the xacro to FILE (default: stdout)")
    parser.add_argument("--dry-run", action="store_true", help="print the report only, write nothing")
    parser.add_argument("--min-repeat", type=int, default=2, metavar="N",
                        help="make a macro or property only for things repeated N times or more (default 2)")
    parser.add_argument("--no-properties", action="store_true", help="do not create properties")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    if options.min_repeat < 2:
        stderr.write("xacrokit refactor: error: --min-repeat must be at least 2\n")
        return EXIT_ERROR
    def work() -> Any:
        try:
            return refactor_file(options.input, mappings, min_repeat=options.min_repeat,
                                 properties=not options.no_properties,
                                 packages=dict(options.package), root_dir=options.root_dir,
                                 output_name=options.output, **limit_settings(options))
        except OSError as exc:
            return exc
    ok, result = guarded(stderr, work)
    if not ok:
        return EXIT_ERROR
    if isinstance(result, OSError):
        stderr.write(f"error: cannot read {options.input}: {result.strerror or result}\n")
        return EXIT_ERROR
    report = result.report.render()
    if not result.ok:
        stderr.write(report)
        stderr.write("nothing written\n")
        return EXIT_FINDINGS
    if options.dry_run:
        stdout.write(report)
        return EXIT_OK
    try:
        write_output(result.xacro_text, options.output, stdout)
    except OSError as exc:
        stderr.write(f"error: cannot write {options.output}: {exc.strerror or exc}\n")
        return EXIT_ERROR
    (stdout if options.output else stderr).write(report)
    return EXIT_OK
