"""Writing the refactored xacro as a person would: properties, then macros, then the robot body."""

from __future__ import annotations

from collections import defaultdict
from typing import Mapping

from .refactor_model import (LINE_WIDTH, XACRO_URI, Macro, Program, TCall, TCData, TComment, TElement, TNode, Template,
                             TText, concrete, escape_dollars, render_template, round_trips, walk)

INDENT = "  "


def xml_escape(text: str, attribute: bool) -> str:
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    if attribute:
        text = (text.replace('"', "&quot;").replace("\n", "&#10;").replace("\t", "&#9;")
                .replace("\r", "&#13;"))
    return text


def comment_text(data: str) -> str:
    """Comment data that XML accepts (no '--', no trailing '-')."""
    while "--" in data:
        data = data.replace("--", "-")
    return data + " " if data.endswith("-") else data


class Writer:
    """Turns a Program into xacro text; call arguments are quoted where xacro would retype them."""

    def __init__(self, program: Program) -> None:
        self.program = program
        self.bindings = expansions(program)
        self.lines: list[str] = []

    def document(self, header: list[str]) -> str:
        program = self.program
        out = self.lines
        out.append('<?xml version="1.0"?>')
        out.append("<!-- " + comment_text("\n     ".join(header)) + " -->")
        out.extend(f"<!--{comment_text(c.data)}-->" for c in program.prolog)
        root = program.root
        start = f"<{root.tag}{self.attributes({'xmlns:xacro': (XACRO_URI,), **root.attrs})}>"
        if root.mixed:   # text right in the root: written as it was (nothing was factored)
            out.append(start + "".join(self.inline(n, None) for n in root.children) + f"</{root.tag}>")
        else:
            out.append(start)
            self.definitions()
            self.children(root.children, INDENT, None)
            out.append(f"</{root.tag}>")
        out.extend(f"<!--{comment_text(c.data)}-->" for c in program.epilog)
        return "\n".join(out) + "\n"

    def definitions(self) -> None:
        """The properties, then the macros (each after the ones it calls), blank lines between."""
        program = self.program
        if program.properties:
            self.lines.append("")
            for prop in program.properties:
                self.lines.append(f'{INDENT}<xacro:property name="{prop.name}" '
                                  f'value="{xml_escape(escape_dollars(prop.value), True)}"/>')
        for macro in ordered(program.macros):
            self.lines.append("")
            self.macro(macro)
        if program.properties or program.macros:
            self.lines.append("")

    def macro(self, macro: Macro) -> None:
        params = f' params="{" ".join(macro.params)}"' if macro.params else ""
        self.lines.append(f'{INDENT}<xacro:macro name="{macro.name}"{params}>')
        self.children(macro.body, INDENT * 2, macro.name)
        self.lines.append(f"{INDENT}</xacro:macro>")

    def children(self, nodes: list[TNode], indent: str, scope: str | None) -> None:
        for index, node in enumerate(nodes):
            if isinstance(node, TElement):
                self.element(node, indent, scope)
            elif isinstance(node, TCall):
                self.call(node, indent, scope)
            elif isinstance(node, TComment):
                self.lines.append(f"{indent}<!--{comment_text(node.data)}-->")
                if index + 1 < len(nodes) and isinstance(nodes[index + 1], TCall):
                    self.lines.append("")   # xacro drops a comment right before a macro call
            elif isinstance(node, TText):
                self.lines.append(indent + self.text(node.value))
            elif isinstance(node, TCData):
                self.lines.append(f"{indent}<![CDATA[{node.data}]]>")

    def element(self, node: TElement, indent: str, scope: str | None) -> None:
        start = f"{indent}<{node.tag}{self.attributes(node.attrs)}"
        kids = node.children
        if not kids:
            self.lines.append(start + "/>")
        elif node.mixed:
            self.lines.append(f"{start}>{''.join(self.inline(k, scope) for k in kids)}</{node.tag}>")
        elif len(kids) == 1 and isinstance(kids[0], TText):
            self.lines.append(f"{start}>{self.text(kids[0].value)}</{node.tag}>")
        else:
            self.lines.append(start + ">")
            self.children(kids, indent + INDENT, scope)
            self.lines.append(f"{indent}</{node.tag}>")

    def inline(self, node: TNode, scope: str | None) -> str:
        """A node inside mixed content: no whitespace added."""
        if isinstance(node, TText):
            return self.text(node.value)
        if isinstance(node, TComment):
            return f"<!--{comment_text(node.data)}-->"
        if isinstance(node, TCData):
            return f"<![CDATA[{node.data}]]>"
        if isinstance(node, TCall):
            return f"<xacro:{node.macro}{self.arguments(node, scope)}/>"
        inner = "".join(self.inline(k, scope) for k in node.children)
        start = f"<{node.tag}{self.attributes(node.attrs)}"
        return f"{start}>{inner}</{node.tag}>" if node.children else start + "/>"

    def call(self, node: TCall, indent: str, scope: str | None) -> None:
        line = f"{indent}<xacro:{node.macro}{self.arguments(node, scope)}/>"
        if len(line) <= LINE_WIDTH or len(node.args) <= 1:
            self.lines.append(line)
            return
        head = f"{indent}<xacro:{node.macro} "
        parts = [f'{a}="{v}"' for a, v in self.argument_values(node, scope)]
        self.lines.append(head + parts[0])
        self.lines.extend(" " * len(head) + p for p in parts[1:-1])
        self.lines.append(" " * len(head) + parts[-1] + "/>")

    def arguments(self, node: TCall, scope: str | None) -> str:
        return "".join(f' {a}="{v}"' for a, v in self.argument_values(node, scope))

    def argument_values(self, node: TCall, scope: str | None) -> list[tuple[str, str]]:
        """Each argument as written; quoted ('...') when xacro's typing would change its text."""
        contexts = self.bindings.get(scope, []) if scope is not None else [self.bindings[None][0]]
        values = []
        for arg, template in node.args.items():
            text = render_template(template)
            if any(not round_trips(concrete(template, b)) for b in contexts):
                text = f"'{text}'"
            values.append((arg, xml_escape(text, True)))
        return values

    def attributes(self, attrs: Mapping[str, Template]) -> str:
        return "".join(f' {a}="{xml_escape(render_template(t), True)}"' for a, t in attrs.items())

    def text(self, template: Template) -> str:
        return xml_escape(render_template(template), False)


def expansions(program: Program) -> dict[str | None, list[dict[str, str]]]:
    """For each macro, the text of every parameter at every expansion (None: the top level)."""
    base = {p.name: p.value for p in program.properties}
    macros = {m.name: m for m in program.macros}
    found: dict[str | None, list[dict[str, str]]] = defaultdict(list)
    found[None].append(base)
    pending: list[tuple[list[TNode], dict[str, str]]] = [(program.root.children, base)]
    while pending:
        nodes, binding = pending.pop()
        for node, _ in walk(nodes):
            if isinstance(node, TCall):
                inner = {**base, **{a: concrete(t, binding) for a, t in node.args.items()}}
                found[node.macro].append(inner)
                pending.append((macros[node.macro].body, inner))
    return found


def ordered(macros: list[Macro]) -> list[Macro]:
    """Macros with the ones a body calls before it (otherwise in the order they were made)."""
    by_name = {m.name: m for m in macros}
    done: list[Macro] = []
    seen: set[str] = set()

    def visit(macro: Macro) -> None:
        if macro.name in seen:
            return
        seen.add(macro.name)
        for node, _ in walk(macro.body):
            if isinstance(node, TCall) and node.macro in by_name:
                visit(by_name[node.macro])
        done.append(macro)

    for macro in macros:
        visit(macro)
    return done


def write_program(program: Program, header: list[str]) -> str:
    return Writer(program).document(header)
