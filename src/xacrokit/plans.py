"""Written plans: the written variant of a subtree as data, for a subtree used a few times but
not yet compiled (subtree.py compiles it after HOT uses).

In a run whose text alone is wanted, compiled code gives a subtree's text ahead (dom.Written)
instead of its elements. A plan does the same without compiling anything: the steps of that
code as data (which values to evaluate, and where ctx.here is set), and the text with slots
for the values and the indentation. Making one costs about a walk of the subtree, so the walk
uses it from the subtree's third use on (Expander.expand_children).
"""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any

from .dom import COMMENT, ELEMENT, TEXT, Element, Written
from .interpolate import plan_of
from .serializer import escape
from .subtree import XACRO, evaluated_attribute, evaluated_text, written_elements


class WrittenPlan:
    """The written variant of a subtree without compiling it: what its compiled code would do,
    as data. The values to evaluate, in order (each setting ctx.here first where the compiled
    code does), and its text as _Writer.written makes it, with a slot for each value and for
    the indentation.

    No elements are made and written out one by one, and nothing is compiled."""

    __slots__ = ("steps", "parts", "value_slots", "indent_slots", "counted", "lines", "elements")

    def __init__(self, builder: _PlanBuilder, elements: int) -> None:
        self.steps = builder.steps
        self.parts = builder.parts
        self.value_slots = builder.value_slots   # (slot, value index)
        self.indent_slots = builder.indent_slots
        self.counted = builder.counted           # what the output limit counts, but the values
        self.lines = builder.lines
        self.elements = elements

    def build(self, x: Any, symbols: Any, ctx: Any) -> Written:
        """Evaluate the values (the elements are counted first, as compiled code does) and
        return the subtree's text ahead, for the serializer (dom.Written)."""
        ctx.elements += self.elements
        values: list[str] = []
        counted = self.counted
        for step in self.steps:
            kind = step[0]
            if kind == _HERE:
                ctx.here = step[1]
                continue
            if kind == _ATTRIBUTE:
                value = escape(evaluated_attribute(x, symbols, ctx, step[1], step[2], step[3],
                                                   step[4], step[5], step[6]))
                if step[7]:   # written (an evaluated xmlns:xacro is not)
                    counted += len(value)
            else:
                value = escape(evaluated_text(x, symbols, ctx, step[1], step[2]))
                counted += len(value)
            values.append(value)
        return Written(self.write, values, counted, self.lines)

    def write(self, indent: str, *values: str) -> str:
        """The text at indentation `indent` (what the compiled write() returns)."""
        parts = self.parts[:]
        for slot, index in self.value_slots:
            parts[slot] = values[index]
        for slot in self.indent_slots:
            parts[slot] = indent
        return "".join(parts)


_HERE, _ATTRIBUTE, _TEXT = 0, 1, 2


def plan_of_subtree(node: Element) -> WrittenPlan | bool:
    """The WrittenPlan of a subtree, or False when it has no written variant (what the
    expander keeps on the element, Element.read)."""
    elements = written_elements(node)
    return False if elements is None else written_plan(node, elements)


def written_plan(node: Element, elements: int) -> WrittenPlan:
    """The WrittenPlan of a subtree of `elements` elements that has a written variant (no
    xacro tags: see subtree.written_elements)."""
    builder = _PlanBuilder()
    builder.element(node, 0)
    builder.finish()
    return WrittenPlan(builder, elements)


class _PlanBuilder:
    """_Writer.written and _Template for a WrittenPlan: the same text and counts, the same
    evaluations in the same order, and ctx.here set where compiled code sets it; gathered as
    data in one pass (a plan is made at a subtree's third use, so making it must cost little)."""

    __slots__ = ("steps", "parts", "literal", "value_slots", "indent_slots", "counted", "lines",
                 "values", "pending_here")

    def __init__(self) -> None:
        self.steps: list[tuple] = []
        self.parts: list[str] = []
        self.literal = ""   # text not yet in parts
        self.value_slots: list[tuple[int, int]] = []
        self.indent_slots: list[int] = []
        self.counted = 0
        self.lines = 0
        self.values = 0
        self.pending_here: Any = None

    def finish(self) -> None:
        self._flush()
        if self.pending_here is not None:
            self.steps.append((_HERE, self.pending_here))

    def _flush(self) -> None:
        if self.literal:
            self.parts.append(self.literal)
            self.literal = ""

    def _indent(self, depth: int) -> None:
        self._flush()
        self.indent_slots.append(len(self.parts))
        self.parts.append("")
        self.literal = "  " * depth

    def _line(self, depth: int) -> None:
        self._indent(depth)
        self.counted += 2 * depth
        self.lines += 1

    def _value(self, index: int) -> None:
        self._flush()
        self.value_slots.append((len(self.parts), index))
        self.parts.append("")

    def _fixed(self, text: str) -> None:
        self.literal += text
        self.counted += len(text)

    def _next(self) -> int:
        self.values += 1
        return self.values - 1

    def element(self, node: Element, depth: int) -> None:
        attrs, pos = node.attrs, node.pos
        # _Writer.attribute_codes: ctx.here, then each value with `$` evaluated, in order
        if any("$" in value and not name.startswith(XACRO) for name, value in attrs.items()):
            self.pending_here = None
            self.steps.append((_HERE, pos))
        else:
            self.pending_here = pos
        evaluated: dict[str, int] = {}
        for name, value in attrs.items():
            if "$" in value and not name.startswith(XACRO):
                plan = plan_of(value)   # as _Writer.evaluated_attribute
                if type(plan) is tuple and plan[0].name is not None:
                    what: tuple = (plan[0].name, plan[0], plan[1])
                elif type(plan) is tuple:
                    what = (None, plan[0], plan[1])
                else:
                    what = (None, None, value)
                self.steps.append((_ATTRIBUTE, *what, node, name, pos, name != "xmlns:xacro"))
                evaluated[name] = self._next()
        # _Writer.written: the text as the serializer writes it
        tag = node.tag
        self._line(depth)
        self.literal += "<" + tag
        self.counted += 1 + 3 * len(tag)   # the serializer counts a tag three times
        for name in sorted(attrs):
            if name.startswith(XACRO) or name == "xmlns:xacro":
                continue
            self.literal += f' {name}="'
            self.counted += len(name) + 4
            if name in evaluated:
                self._value(evaluated[name])
            else:
                self._fixed(escape(attrs[name]))
            self.literal += '"'
        children = node.children
        if not children:
            self.literal += "/>\n"
        elif len(children) == 1 and children[0].kind == TEXT:
            self.literal += ">"
            text = children[0]
            if "$" in text.data:
                self.pending_here = None   # _Writer.evaluated_text
                self.steps.append((_HERE, text.pos))
                self.steps.append((_TEXT, text, text.pos))
                self._value(self._next())
            else:
                self._fixed(escape(text.data))
            self.literal += f"</{tag}>\n"
        else:
            self.literal += ">\n"
            for child in children:
                if child.kind == ELEMENT:
                    self.element(child, depth + 1)
                elif child.kind == COMMENT:   # on its own line, not counted
                    self._indent(depth + 1)
                    self.literal += f"<!--{child.data}-->\n"
                elif child.data and not child.data.isspace():   # a text without `$`: _writable
                    self._line(depth + 1)
                    self._fixed(escape(child.data) + "\n")
            self._indent(depth)   # the closing tag: not counted (the opening counted it)
            self.literal += f"</{tag}>\n"
