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

from .dom import Element, Text, Written
from .serializer import escape
from .subtree import _Template, _Writer, attribute_plan, evaluated_attribute, evaluated_text


class WrittenPlan:
    """The written variant of a subtree without compiling it: what its compiled code would do,
    as data. The values to evaluate, in order (each setting ctx.here first where the compiled
    code does), and its text as _Writer.written gathers it (subtree._Template), with a slot for
    each value and for the indentation.

    No elements are made and written out one by one, and nothing is compiled."""

    __slots__ = ("steps", "parts", "value_slots", "indent_slots", "counted", "lines", "elements")

    def __init__(self, steps: list[tuple], template: _Template, elements: int) -> None:
        self.steps = steps
        self.parts = template.parts
        self.value_slots = template.value_slots   # (slot, value index)
        self.indent_slots = template.indent_slots
        self.counted = template.counted           # what the output limit counts, but the values
        self.lines = template.lines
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


def written_plan(node: Element, elements: int) -> WrittenPlan:
    """The WrittenPlan of a subtree of `elements` elements that has a written variant (no
    xacro tags: see subtree.written_elements)."""
    writer, template = _PlanWriter(), _Template()
    writer.written(node, 0, template)
    writer.finish()
    return WrittenPlan(writer.steps, template, elements)


class _PlanWriter(_Writer):
    """_Writer.written, gathering steps for a WrittenPlan instead of lines of code: constants
    are the values themselves, and an evaluated value is named by its index (in the order the
    steps evaluate them)."""

    def __init__(self) -> None:
        super().__init__({}, None, count_each=False)   # type: ignore[arg-type]  # no xacro tags here
        self.steps: list[tuple] = []
        self.count = 0

    def constant(self, value: Any) -> Any:
        return value

    def here(self, pos: Any) -> None:
        self.pending_here = None
        self.steps.append((_HERE, pos))

    def finish(self) -> None:
        if self.pending_here is not None:
            self.steps.append((_HERE, self.pending_here))
            self.pending_here = None

    def escaped(self, local: Any) -> Any:
        return local   # a plan's values are escaped as they are evaluated (WrittenPlan.build)

    def evaluated_attribute(self, node: Any, name: str, value: str, pos: Any) -> Any:
        self.steps.append((_ATTRIBUTE, *attribute_plan(value), node, name, pos, name != "xmlns:xacro"))
        return self._next()

    def evaluated_text(self, node: Text) -> tuple[Any, Any]:
        self.here(node.pos)
        self.steps.append((_TEXT, node, node.pos))
        return self._next(), node.pos

    def _next(self) -> int:
        self.count += 1
        return self.count - 1
