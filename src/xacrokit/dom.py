"""A small XML tree with minidom's node granularity (separate text nodes), positions and provenance."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Union

from .source import Pos

ELEMENT = 1
TEXT = 3
CDATA = 4
PI = 7
COMMENT = 8
DOCTYPE = 10
MARKER = 99
WRITTEN = 98


class Element:
    """An element: qualified tag, attributes in document order, child nodes.

    `pos` is where the source element starts; `frame` is the macro/include frame that
    produced an output element (None for source elements and for top-level output).
    """

    __slots__ = ("tag", "attrs", "children", "pos", "frame", "static", "build", "read")
    kind = ELEMENT

    def __init__(self, tag: str, attrs: dict[str, Any] | None = None,
                 children: list[Node] | None = None, pos: Pos | None = None,
                 frame: Any = None) -> None:
        self.tag = tag
        self.attrs = attrs if attrs is not None else {}
        self.children = children if children is not None else []
        self.pos = pos
        self.frame = frame
        # the expander's note: None (not looked at yet), False (attributes need evaluating),
        # or the attributes themselves when they are copied as they are (for a parsed element
        # whose whole subtree is copied as it is, a StaticTree holding them)
        self.static: Any = None
        # the expander's other note (subtree.py), for parsed elements only: how often the
        # subtree was expanded (an int; the loader starts it at 0), then its compiled
        # (build, elements) or None (walked); False for every element made otherwise
        self.build: Any = False
        # the expander's note on a parsed xacro tag: True once its handler found no unknown
        # attribute on it (Expander.attributes); for a plain property tag (or a block property
        # with nothing but its name), (name, stored value, where), and for one with a scope or
        # lazy_eval, its PropertyNote (Expander._note_property); for an arg, an if, unless,
        # insert_block or include, its attribute values (Expander.read_once);
        # for a macro definition, (name, parameters, defaults,
        # whether its body may define macros) (Expander.macro); for a macro call, its
        # CallLayout (Expander.call_layout);
        # for a parsed element that is no xacro tag, its subtree's plans.WrittenPlan once
        # made, or False when it has none (a slot of its own would make every element bigger)
        self.read: Any = None

    def elements(self) -> list[Element]:
        return [c for c in self.children if c.kind == ELEMENT]

    def __repr__(self) -> str:
        return f"<Element {self.tag} at {self.pos}>"


class StaticTree(dict):
    """The expander's note on a parsed element whose whole subtree expands to a copy of itself
    (no `$`, no xacro tag or attribute, no comment switching comment evaluation): its
    attributes (as the plain note has them), its number of elements, the position of its last
    element (where the walk would leave `ctx.here`), and its text as the serializer wrote it,
    per indentation: (text, what the output limit counts)."""

    __slots__ = ("elements", "last", "texts")

    def __init__(self, attrs: dict[str, Any], elements: int, last: Pos | None) -> None:
        super().__init__(attrs)
        self.elements = elements
        self.last = last
        self.texts: dict[str, tuple[str, int]] = {}


class Text:
    """Character data; `pos` is where the text ends in its source file (expat reports it there).

    Whitespace-only source text has no position (it is never evaluated, so no message points
    at it) and is one node shared by every place in its file with the same text: text nodes
    are never changed once parsed (the expander makes new ones).
    """

    __slots__ = ("data", "pos")
    kind = TEXT
    blank = False   # known to be whitespace only, without looking (see Blank)

    def __init__(self, data: str, pos: Pos | None = None) -> None:
        self.data = data
        self.pos = pos

    def __repr__(self) -> str:
        return f"Text({self.data!r})"


class Blank(Text):
    """Whitespace-only source text (indentation): the loader's shared node, which the
    serializer skips between elements without looking at its text."""

    __slots__ = ()
    blank = True


class Marker(Text):
    """The reference's single shared '\\n\\n' text node that stops comment removal.

    xacro 2.1.1 keeps one such node and moves it to after the xacro tag it processed last,
    so only the newest marker is really in the tree: older ones are invisible.
    """

    __slots__ = ()
    kind = MARKER

    def __init__(self) -> None:
        super().__init__("\n\n")


class Written:
    """A compiled subtree's output, already in the serializer's words (subtree.py, runs whose
    text alone is wanted): `write(indent, *values)` is its text at an indentation, `counted`
    plus `lines` times the indentation's length what the output limit counts for it."""

    __slots__ = ("write", "values", "counted", "lines")
    kind = WRITTEN

    def __init__(self, write: Any, values: tuple, counted: int, lines: int) -> None:
        self.write = write
        self.values = values
        self.counted = counted
        self.lines = lines


class CData:
    __slots__ = ("data", "pos")
    kind = CDATA

    def __init__(self, data: str, pos: Pos | None = None) -> None:
        self.data = data
        self.pos = pos


class Comment:
    __slots__ = ("data", "pos")
    kind = COMMENT

    def __init__(self, data: str, pos: Pos | None = None) -> None:
        self.data = data
        self.pos = pos

    def __repr__(self) -> str:
        return f"Comment({self.data!r})"


class ProcessingInstruction:
    __slots__ = ("target", "data", "pos")
    kind = PI

    def __init__(self, target: str, data: str, pos: Pos | None = None) -> None:
        self.target = target
        self.data = data
        self.pos = pos


class Doctype:
    __slots__ = ("name", "public_id", "system_id", "internal_subset", "pos")
    kind = DOCTYPE

    def __init__(self, name: str, public_id: str | None, system_id: str | None,
                 pos: Pos | None = None) -> None:
        self.name = name
        self.public_id = public_id
        self.system_id = system_id
        self.internal_subset: str | None = None
        self.pos = pos


if TYPE_CHECKING:
    Node = Union[Element, Text, CData, Comment, ProcessingInstruction, Doctype]


class Document:
    """A parsed or expanded document: top-level nodes in order, one of which is the root element."""

    __slots__ = ("children", "root", "source")

    def __init__(self, children: list[Node], root: Element, source: Any = None) -> None:
        self.children = children
        self.root = root
        self.source = source
