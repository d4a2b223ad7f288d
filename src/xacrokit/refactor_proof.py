"""The proof: expand the refactored xacro with our processor and compare it with the input, node by node."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from . import dom
from .refactor_model import XACRO_URI

MAX_DIFFERENCES = 10


@dataclass
class Difference:
    path: str
    message: str

    def render(self) -> str:
        return f"{self.path}: {self.message}"


@dataclass
class Proof:
    """The outcome: differences (none when proven), elements compared, input comments kept."""

    differences: list[Difference] = field(default_factory=list)
    elements: int = 0
    comments: int = 0
    comments_kept: int = 0
    error: str | None = None   # the refactored text did not expand at all

    @property
    def ok(self) -> bool:
        return not self.differences and self.error is None

    def render(self) -> str:
        if self.error is not None:
            return "proof failed: the refactored xacro does not expand:\n" + self.error
        if self.differences:
            lines = [f"proof failed: the expansion differs from the input at {len(self.differences)} "
                     f"place{'s' if len(self.differences) != 1 else ''}"
                     f"{' (first ' + str(MAX_DIFFERENCES) + ')' if len(self.differences) >= MAX_DIFFERENCES else ''}:"]
            lines.extend("  " + d.render() for d in self.differences)
            return "\n".join(lines)
        return (f"proof: passed, the expansion has the same {self.elements} elements, attributes and "
                f"text as the input")


def canonical(element: dom.Element) -> list[Any]:
    """The children that count: elements, CDATA and text (whitespace only when it is the only child)."""
    merged: list[Any] = []
    for child in element.children:
        kind = child.kind
        if kind in (dom.TEXT, dom.MARKER):
            if merged and isinstance(merged[-1], str):
                merged[-1] += child.data
            else:
                merged.append(child.data)
        elif kind in (dom.ELEMENT, dom.CDATA):
            merged.append(child)
        elif kind == dom.COMMENT:
            merged.append(None)   # separates text nodes as in the tree; dropped below
    if len(merged) == 1 and isinstance(merged[0], str):
        return merged   # only text: kept exactly, whitespace too
    return [c for c in merged if c is not None and not (isinstance(c, str) and not c.strip())]


def describe(node: Any) -> str:
    if isinstance(node, str):
        return f"text {_short(node)}"
    if node.kind == dom.CDATA:
        return f"CDATA {_short(node.data)}"
    name = node.attrs.get("name") or node.attrs.get("reference")
    return f"<{node.tag} name=\"{name}\">" if name else f"<{node.tag}>"


def _short(text: str) -> str:
    return repr(text if len(text) <= 60 else text[:57] + "...")


def _step(node: dom.Element, index: int) -> str:
    name = node.attrs.get("name") or node.attrs.get("reference")
    return f"{node.tag}[{index}]" + (f"({name})" if name else "")


def compare(expected: dom.Element, found: dom.Element, limit: int = MAX_DIFFERENCES) -> tuple[list[Difference], int]:
    """Differences between two elements (at most `limit`) and how many elements were compared."""
    differences: list[Difference] = []
    count = 0
    stack = [(expected, found, "/" + expected.tag)]
    while stack and len(differences) < limit:
        want, got, path = stack.pop()
        count += 1
        if want.tag != got.tag:
            differences.append(Difference(path, f"expected {describe(want)}, found {describe(got)}"))
            continue
        differences.extend(_attribute_differences(want, got, path))
        wanted, gotten = canonical(want), canonical(got)
        pairs = []
        for index, (a, b) in enumerate(zip(wanted, gotten), 1):
            if isinstance(a, str) or isinstance(b, str) or a.kind != b.kind:
                if not (isinstance(a, str) and isinstance(b, str) and a == b):
                    differences.append(Difference(path, f"child {index}: expected {describe(a)}, found {describe(b)}"))
                    break
            elif a.kind == dom.CDATA:
                if a.data != b.data:
                    differences.append(Difference(path, f"child {index}: expected {describe(a)}, found {describe(b)}"))
                    break
            elif a.tag != b.tag or _key(a) != _key(b):
                differences.append(Difference(path, f"child {index}: expected {describe(a)}, found {describe(b)} "
                                                    "(elements out of order or different)"))
                break
            else:
                pairs.append((a, b, f"{path}/{_step(a, index)}"))
        else:
            if len(wanted) > len(gotten):
                differences.append(Difference(path, f"child {len(gotten) + 1}: expected {describe(wanted[len(gotten)])}, "
                                                    "found nothing"))
            elif len(gotten) > len(wanted):
                differences.append(Difference(path, f"child {len(wanted) + 1}: unexpected {describe(gotten[len(wanted)])}"))
        stack.extend(reversed(pairs))
    return differences[:limit], count


def _key(element: dom.Element) -> Any:
    return element.attrs.get("name"), element.attrs.get("reference")


def _attribute_differences(want: dom.Element, got: dom.Element, path: str) -> list[Difference]:
    found: list[Difference] = []
    for name, value in want.attrs.items():
        if name not in got.attrs:
            found.append(Difference(path, f'attribute {name}: expected "{value}", missing'))
        elif got.attrs[name] != value:
            found.append(Difference(path, f'attribute {name}: expected "{value}", found "{got.attrs[name]}"'))
    for name in got.attrs:
        if name not in want.attrs:
            found.append(Difference(path, f'attribute {name}: unexpected "{got.attrs[name]}"'))
    return found


def comments(element: dom.Element) -> list[str]:
    found: list[str] = []
    stack = [element]
    while stack:
        node = stack.pop()
        for child in node.children:
            if child.kind == dom.COMMENT:
                found.append(child.data)
        stack.extend(reversed([c for c in node.children if c.kind == dom.ELEMENT]))
    return found


def without_xacro_namespace(element: dom.Element) -> dom.Element:
    attrs = {k: v for k, v in element.attrs.items() if not (k.startswith("xmlns:") and v == XACRO_URI)}
    return dom.Element(element.tag, attrs, element.children, element.pos)


def prove(original: dom.Element, xacro_text: str, filename: str | None = None) -> Proof:
    """Expand `xacro_text` (nothing else is read) and compare its root with `original`."""
    from .api import expand_string
    from .errors import XacroError
    try:
        result = expand_string(xacro_text, filename, on_warning=lambda d: None)
        expanded = result.document.root
    except XacroError as err:
        return Proof(error=err.render())
    differences, count = compare(without_xacro_namespace(original), expanded)
    wanted = comments(original)
    kept = _kept(wanted, comments(expanded))
    return Proof(differences, count, len(wanted), kept)


def _kept(wanted: list[str], found: list[str]) -> int:
    pool: dict[str, int] = {}
    for data in found:
        pool[data] = pool.get(data, 0) + 1
    kept = 0
    for data in wanted:
        if pool.get(data, 0):
            pool[data] -= 1
            kept += 1
    return kept
