"""Source subtrees expanded often, compiled into Python functions that build their output.

The expander walks a subtree node by node: it evaluates the attributes and texts that hold `$`,
copies everything else, and hands each xacro tag to its handler. Once a subtree has been expanded
HOT times (parsed trees are shared by the expansions of a process, so the count goes on across
runs), it is compiled into one straight-line function doing the same steps in the same order:
the same evaluations, counts, limit checks, positions and errors, and the same handler calls
for its xacro tags (which are not compiled: a handler does what it does), without the walk's
dispatch. A subtree with a comment that turns comment evaluation on is left to the walk.

Also here: the note saying that a parsed subtree expands to a copy of itself (static_note,
dom.StaticTree), which a text-only run puts into its document as it is, walked or compiled.

The generated source holds no text of the document: every tag, attribute, value, node and
position is a constant handed to the function, so nothing a file contains becomes code.
"""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

from .dom import CDATA, COMMENT, ELEMENT, MARKER, PI, TEXT, Element, StaticTree, Text
from .errors import XacroError
from .interpolate import _reraise, eval_text, evaluate_compiled, plan_of
from .memo import memoised

XACRO = "xacro:"
HOT = 16           # expansions of a subtree before it is compiled (compiling costs ~20 walks)
MAX_NODES = 400    # bigger plain subtrees are left to the walk (bounded code per function)
MIN_ELEMENTS = 2   # a lone element gains nothing from a function of its own


def compile_subtree(node: Element, handlers: dict[str, Callable[..., None]],
                    call_macro: Callable[..., None]) -> tuple[Callable[..., Element], int] | bool:
    """(build, elements to count first) for a subtree worth compiling, else False.

    `build(expander, macros, symbols, ctx)` returns the expanded element, as
    Expander.eval_element does; a xacro tag inside goes to `handlers.get(tag, call_macro)`.
    Without xacro tags, `build` counts its elements at once and the caller checks the element
    limit first; with them, each element is counted and checked where the walk does it (a
    handler in between makes elements too), and the number returned is 0.
    """
    size = _size(node)
    if size is None or size[0] < MIN_ELEMENTS:
        return False
    elements, tags = size
    writer = _Writer(handlers, call_macro, count_each=tags > 0)
    root = writer.element(node)
    writer.finish()
    source = "\n".join([
        "def _make(K):",
        f"    ({', '.join(f'k{i}' for i in range(len(writer.constants)))},) = K",
        "    def build(x, macros, symbols, ctx):",
        "        frame = ctx.frame",
        "        policy = ctx.policy",
        "        quick_types, quick_int = policy.quick_text_types, policy.quick_int",
        "        max_out = ctx.options.max_output_bytes",
        "        share = ctx.share_static",
        *(["        max_elements = ctx.options.max_elements"] if tags
          else [f"        ctx.elements += {elements}"]),
        *("        " + line for line in writer.lines),
        f"        return {root}",
        "    return build",
    ])
    return _factory(source)(tuple(writer.constants)), 0 if tags else elements


@memoised(1024)
def _factory(source: str) -> Callable[[tuple], Callable[..., Element]]:
    """The compiled `_make` of a generated source. The source depends only on the subtree's
    shape (its constants are passed in), so subtrees of one shape share one compilation:
    compiling is ~6 µs per line, the cost of a few dozen walks of the subtree."""
    namespace: dict[str, Any] = {"Element": Element, "Text": Text, "XacroError": XacroError,
                                 "eval_text": eval_text, "evaluate_compiled": evaluate_compiled,
                                 "reraise": _reraise, "Exception": Exception, "str": str,
                                 "type": type, "len": len, "int": int, "__builtins__": {}}
    exec(compile(source, "<xacrokit subtree>", "exec"), namespace)   # noqa: S102 - our own code
    return namespace["_make"]


def _size(root: Element) -> tuple[int, int] | None:
    """(elements, xacro tags) of a subtree the compiled form can build (xacro tags are not
    looked into: their handlers expand them); None when it cannot, or has over MAX_NODES nodes."""
    nodes = elements = tags = 0
    pending = [root]
    while pending:
        node = pending.pop()
        nodes += 1
        if nodes > MAX_NODES:
            return None
        kind = node.kind
        if kind == ELEMENT:
            if node.tag.startswith(XACRO):
                tags += 1
                continue
            elements += 1
            pending.extend(node.children)
        elif kind == COMMENT:
            if "xacro:eval-comments" in node.data:
                return None
        elif kind not in (TEXT, CDATA, PI):
            return None   # a marker (an expanded block), or anything unexpected
    return elements, tags


class _Writer:
    """Writes the body of `build`: one element at a time, in document order (attributes first,
    then children, as Expander.eval_element and expand_children do)."""

    def __init__(self, handlers: dict[str, Callable[..., None]], call_macro: Callable[..., None],
                 count_each: bool) -> None:
        self.lines: list[str] = []
        self.constants: list[Any] = []
        self.names = 0
        self.handlers = handlers
        self.call_macro = call_macro
        self.count_each = count_each
        # ctx.here as the walk leaves it: set before each evaluation, and by every element;
        # a static element's setting only shows if no later node sets it again before a
        # handler or the end could see it
        self.pending_here: str | None = None
        self.copying = False   # writing the copy of a static child (see shared_child)

    def constant(self, value: Any) -> str:
        self.constants.append(value)
        return f"k{len(self.constants) - 1}"

    def name(self, prefix: str) -> str:
        self.names += 1
        return f"{prefix}{self.names}"

    def here(self, pos: str) -> None:
        self.pending_here = None
        self.lines.append(f"ctx.here = {pos}")

    def finish(self) -> None:
        if self.pending_here is not None:
            self.lines.append(f"ctx.here = {self.pending_here}")
            self.pending_here = None

    def element(self, node: Element) -> str:
        pos, node_name = self.constant(node.pos), self.constant(node)
        if self.count_each:   # Expander.eval_attributes' count and check, in its place
            self.lines += ["ctx.elements += 1", "if ctx.elements > max_elements:",
                           f"    x.too_many_elements({node_name})"]
        if any("$" in value and not name.startswith(XACRO) for name, value in node.attrs.items()):
            self.here(pos)
        else:
            self.pending_here = pos
        values: dict[str, str] = {}
        for name, value in node.attrs.items():
            if name.startswith(XACRO):
                continue
            if "$" in value:
                values[name] = self.evaluated_attribute(node_name, name, value, pos)
            else:
                values[name] = self.constant(value)
        values.pop("xmlns:xacro", None)
        attrs = "{" + ", ".join(f"{self.constant(name)}: {code}" for name, code in values.items()) + "}"
        element, children = self.name("e"), self.name("c")
        self.lines.append(f"{children} = []")
        self.lines.append(f"{element} = Element({self.constant(node.tag)}, {attrs}, {children}, {pos}, frame)")
        last = len(node.children) - 1
        for index, child in enumerate(node.children):
            kind = child.kind
            if kind == ELEMENT and child.tag.startswith(XACRO):
                self.finish()   # the handler sees ctx.here as the walk would leave it
                handler = self.constant(self.handlers.get(child.tag, self.call_macro))
                self.lines.append(f"{handler}(x, {self.constant(child)}, {element}, macros, symbols, "
                                  f"{index < last})")
            elif kind == ELEMENT:
                # a copy's children are copied too (sharing them is the copy's other branch)
                if not self.copying and type(note_of(child)) is StaticTree:
                    self.shared_child(children, child, child.static)
                else:
                    self.lines.append(f"{children}.append({self.element(child)})")
            elif kind == TEXT and "$" in child.data:
                self.lines.append(f"{children}.append({self.evaluated_text(child)})")
            else:
                self.lines.append(f"{children}.append({self.constant(child)})")
        return element

    def shared_child(self, children: str, child: Element, note: StaticTree) -> None:
        """A child whose subtree expands to a copy of itself: in a text-only run, the parsed
        child itself goes in, as the walk does (Expander.expand_children); else it is copied.
        Both leave ctx.here at its last element (the copy's pending setting)."""
        node = self.constant(child)
        if self.count_each:   # the walk copies it when its elements would cross the limit
            self.lines += [f"if share and ctx.elements + {note.elements} <= max_elements:",
                           f"    ctx.elements += {note.elements}"]
        else:
            self.lines.append("if share:")
        self.lines += [f"    {children}.append({node})", "else:"]
        start = len(self.lines)
        self.copying = True
        copy = self.element(child)
        self.copying = False
        self.lines[start:] = ["    " + line for line in self.lines[start:]]
        self.lines.append(f"    {children}.append({copy})")

    def evaluated_attribute(self, node: str, name: str, value: str, pos: str) -> str:
        """Expander.eval_attributes for one value holding `$`: evaluated, written as text,
        errors located at the attribute, counted against the output limit."""
        local = self.name("v")
        self.lines.append("try:")
        plan = plan_of(value)   # what eval_text would look up (a pure function of the text)
        if type(plan) is tuple and plan[0].name is not None:
            # a lone ${name}: the scope's lookup, as interpolate.evaluate_compiled does it
            compiled, token = self.constant(plan[0]), self.constant(plan[1])
            self.lines += ["    try:",
                           f"        {local} = symbols[{self.constant(plan[0].name)}]",
                           "    except Exception as exc:",
                           f"        reraise(exc, {compiled}, {token}, symbols)"]
        elif type(plan) is tuple:   # a lone ${expr}: what eval_text does with its plan
            self.lines.append(f"    {local} = evaluate_compiled({self.constant(plan[0])}, "
                              f"{self.constant(plan[1])}, symbols, ctx)")
        else:
            self.lines.append(f"    {local} = eval_text({self.constant(value)}, symbols, ctx)")
        self.lines += [
            f"    kind = type({local})",
            "    if kind is not str:",
            f"        if kind in quick_types or (kind is int and -quick_int < {local} < quick_int):",
            f"            {local} = str({local})",
            "        else:",
            f"            {local} = ctx.text({local})",
            "except XacroError as err:",
            f"    raise x._locate(err, {node}, {self.constant(name)})",
            f"ctx.output_chars += len({local})",
            "if ctx.output_chars > max_out:",
            f"    ctx.count_output(0, {pos})",
        ]
        return local

    def evaluated_text(self, node: Text) -> str:
        """expand_children for a text holding `$`: a new text node, counted, errors located."""
        local, pos = self.name("t"), self.constant(node.pos)
        self.here(pos)
        self.lines += [
            "try:",
            f"    {local} = ctx.text(ctx.eval_text({self.constant(node.data)}, symbols))",
            "except XacroError as err:",
            f"    raise x._locate_text(err, {self.constant(node)})",
            f"ctx.count_output(len({local}), {pos})",
        ]
        return f"Text({local}, {pos})"


def note_of(node: Element) -> Any:
    """Element.static, made at the first look: static_note for a parsed element, else only
    whether its attributes are copied as they are. (The walk looks at node.static itself first:
    a call less on its hot path.)"""
    note = node.static
    if note is None:
        note = node.static = static_note(node) if node.build is not False else static_attributes(node.attrs)
    return note


def static_note(node: Element) -> Any:
    """The expander's note on a parsed element (Element.static): a StaticTree when its whole
    subtree expands to a copy of itself, else its attributes when they are copied as they are,
    else False. The notes of its children are made on the way, as far as they are looked at."""
    attrs = static_attributes(node.attrs)
    if attrs is False or node.tag.startswith(XACRO):
        return attrs
    elements, last = 1, node.pos
    for child in node.children:
        kind = child.kind
        if kind == ELEMENT:
            if child.tag.startswith(XACRO):
                return attrs
            note = note_of(child)
            if type(note) is not StaticTree:
                return attrs
            elements += note.elements
            last = note.last
        elif kind == TEXT:
            if "$" in child.data:
                return attrs
        elif kind == COMMENT:
            if "xacro:eval-comments" in child.data:
                return attrs
        elif kind == MARKER:
            return attrs
    return StaticTree(attrs, elements, last)


def static_attributes(attrs: dict[str, str]) -> Any:
    """The attributes to copy as they are, or False when any needs evaluating or dropping."""
    for name, value in attrs.items():
        if "$" in value or name.startswith(XACRO) or name == "xmlns:xacro":
            return False
    return attrs
