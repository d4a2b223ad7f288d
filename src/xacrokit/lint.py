"""`xacrokit lint` and `xacrokit args`: silent mistakes caught on request, and the declared args listed."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Iterator, Mapping

from .api import Result, expand_file
from .dom import ELEMENT, Document, Element
from .errors import Diagnostic, did_you_mean
from .locate import attribute_position
from .source import Pos

# xacro tags and the attribute that shows a prefix-less copy is meant as xacro
XACRO_TAGS = {"property": "name", "macro": "name", "insert_block": "name", "include": "filename",
              "if": "value", "unless": "value", "arg": "name", "element": "xacro:name",
              "attribute": "name", "call": "macro"}
XACRO_URI = "http://www.ros.org/wiki/xacro"


class Observer:
    """Collects what lint needs while the document expands: definitions, uses, shadowing."""

    def __init__(self) -> None:
        self.properties: dict[int, tuple[str, Element]] = {}   # id(element) -> (name, element)
        self.owner: dict[tuple[int, str], int] = {}            # (id(scope), key) -> id(element)
        self.used: set[int] = set()
        self.args_used: set[str] = set()
        self.shadowing: list[tuple[str, Pos | None]] = []

    def defined(self, scope: Any, key: str, where: Any, shadows: bool, here: Pos | None) -> None:
        if shadows:
            position = attribute_position(where[0], "name") if where else here
            self.shadowing.append((key, position))
        if where is not None and where[0].tag == "xacro:property":
            element = where[0]
            self.properties.setdefault(id(element), (key.lstrip("*"), element))
            self.owner[(id(scope), key)] = id(element)

    def use(self, scope: Any, key: str) -> None:
        element = self.owner.get((id(scope), key))
        if element is not None:
            self.used.add(element)

    def arg_used(self, name: str) -> None:
        self.args_used.add(name)


class LintReport:
    def __init__(self, findings: list[Diagnostic], result: Result) -> None:
        self.findings = findings
        self.result = result


def lint_file(path: Any, mappings: Mapping[str, Any] | None = None, **kwargs: Any) -> LintReport:
    """Expand `path` and report the silent mistakes; raises XacroError when it cannot expand."""
    observer = Observer()
    result = expand_file(path, mappings, observer=observer, **kwargs)
    found = list(findings(result, observer, mappings or {}))
    found.sort(key=lambda d: (d.pos is None, d.pos.path if d.pos else "",
                              d.pos.line if d.pos else 0, d.pos.col if d.pos else 0))
    return LintReport(found, result)


def findings(result: Result, observer: Observer, mappings: Mapping[str, Any]) -> Iterator[Diagnostic]:
    ctx = result.context
    root = result.document.root
    if root.tag == "robot" and not any(e.tag == "link" for e in _elements(root)):
        yield Diagnostic("warning", "the document expands to a robot with no links", root.pos,
                         hint="a file with only macros is a library: include it from a robot file")
    documents = list(ctx.documents.values())
    yield from _unprefixed_tags(documents)
    names = {name for name, _ in observer.properties.values()}
    for key, element in observer.properties.values():
        if id(element) not in observer.used:
            yield Diagnostic("warning", f"property '{key}' is defined but never used",
                             attribute_position(element, "name"))
    for name, (default, node) in ctx.declared_args.items():
        if name not in observer.args_used:
            yield Diagnostic("warning", f"arg '{name}' is declared but never used",
                             attribute_position(node, "name"))
    for name in mappings:
        if name not in ctx.declared_args:
            used = "used, but " if name in observer.args_used else ""
            guess = did_you_mean(name, ctx.declared_args)
            yield Diagnostic("warning", f"'{name}:=…' is {used}not declared by any <xacro:arg>",
                             hint=guess or f'declare it with <xacro:arg name="{name}" default="..."/> '
                                           "so the file documents it and has a default")
    for name, position in observer.shadowing:
        yield Diagnostic("warning", f"'{name}' shadows the global '{name}' of ${{}} expressions",
                         position, hint="rename it; inside its scope the math/xacro name is hidden")
    yield from _forgotten_expressions(documents, names)


def _elements(root: Element) -> Iterator[Element]:
    stack = [root]
    while stack:
        element = stack.pop()
        yield element
        stack.extend(c for c in reversed(element.children) if c.kind == ELEMENT)


def _declares_xacro(document: Document) -> bool:
    return any(value == XACRO_URI or name == "xmlns:xacro"
               for element in _elements(document.root) for name, value in element.attrs.items()
               if name.startswith("xmlns"))


def _unprefixed_tags(documents: list[Document]) -> Iterator[Diagnostic]:
    for document in documents:
        if not _declares_xacro(document):
            continue
        for element in _elements(document.root):
            marker = XACRO_TAGS.get(element.tag)
            if marker is not None and marker in element.attrs:
                yield Diagnostic("warning", f"<{element.tag}> is not a xacro tag without its prefix "
                                 f"and is copied to the output as is", element.pos,
                                 hint=f"write <xacro:{element.tag} ...>")


def _forgotten_expressions(documents: list[Document], names: set[str]) -> Iterator[Diagnostic]:
    if not names:
        return
    for document in documents:
        for element in _elements(document.root):
            if element.tag.startswith("xacro:"):
                continue
            for attribute, value in element.attrs.items():
                if value.strip() in names and not attribute.startswith("xmlns"):
                    yield Diagnostic("warning", f"the value '{value}' of {attribute}= is the name of a property",
                                     attribute_position(element, attribute),
                                     hint=f"write \"${{{value.strip()}}}\" to use the property's value")


def args_table(result: Result) -> list[tuple[str, str, str]]:
    """(name, default as written, where declared) of every xacro:arg, in declaration order."""
    return [(name, default, str(node.pos)) for name, (default, node) in
            result.context.declared_args.items()]


__all__ = ["LintReport", "Observer", "args_table", "lint_file"]
