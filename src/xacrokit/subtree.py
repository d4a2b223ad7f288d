"""Source subtrees expanded often, compiled into Python functions that build their output.

The expander walks a subtree node by node: it evaluates the attributes and texts that hold `$`,
copies everything else, and hands each xacro tag to its handler. Once a subtree has been expanded
HOT times (parsed trees are shared by the expansions of a process, so the count goes on across
runs), it is compiled into one straight-line function doing the same steps in the same order:
the same evaluations, counts, limit checks, positions and errors, and the same handler calls
for its xacro tags (which are not compiled: a handler does what it does), without the walk's
dispatch. A subtree with a comment that turns comment evaluation on is left to the walk.

A run whose text alone is wanted (the command, process_file) calls a second variant of a
subtree without xacro tags: the same steps, but it returns the subtree's text as the
serializer would write it (dom.Written: a function of the indentation and the escaped values),
so neither its elements nor their writing out are made one by one.

Also here: the note saying that a parsed subtree expands to a copy of itself (static_note,
dom.StaticTree), which a text-only run puts into its document as it is, walked or compiled.

The generated source holds no text of the document: every tag, attribute, value, node and
position is a constant handed to the function, so nothing a file contains becomes code.
"""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

from .dom import CDATA, COMMENT, ELEMENT, MARKER, PI, TEXT, Element, StaticTree, Text, Written
from .errors import XacroError
from .interpolate import _reraise, eval_text, evaluate_compiled, plan_of
from .memo import memoised
from .sandbox import FunctionType
from .serializer import escape

XACRO = "xacro:"
HOT = 16           # expansions of a subtree before it is compiled (compiling costs ~10 walks)
MAX_NODES = 400    # bigger plain subtrees are left to the walk (bounded code per function)
MIN_ELEMENTS = 2   # a lone element gains nothing from a function of its own


def compile_subtree(node: Element, handlers: dict[str, Callable[..., None]],
                    call_macro: Callable[..., None],
                    written: bool = False) -> tuple[Callable[..., Any], int, Callable[..., Any]] | bool:
    """(build, elements to count first, written) for a subtree worth compiling, else False.

    `build(expander, macros, symbols, ctx)` returns the expanded element, as
    Expander.eval_element does; a xacro tag inside goes to `handlers.get(tag, call_macro)`.
    Without xacro tags, `build` counts its elements at once and the caller checks the element
    limit first; with them, each element is counted and checked where the walk does it (a
    handler in between makes elements too), and the number returned is 0.

    `written` is what a run whose text alone is wanted calls instead (Context.prewrite): the
    same steps, but it returns the subtree's text as the serializer would write it
    (dom.Written), not elements. It is `build` itself for a subtree whose text depends on more
    than its values (xacro tags, a text with `$` beside other nodes: see _writable).
    Only the variant a run calls (`written`) is compiled now; the other is at its first call.
    """
    size = _size(node)
    if size is None or size[0] < MIN_ELEMENTS:
        return False
    elements, tags = size
    if tags or not _writable(node):
        build = _generated(node, handlers, call_macro, tags, elements, written=False)
        return build, 0 if tags else elements, build
    now = _generated(node, handlers, call_macro, tags, elements, written)
    later = _later(node, handlers, call_macro, elements, not written)
    return (later, elements, now) if written else (now, elements, later)


def _later(node: Element, handlers: dict[str, Callable[..., None]], call_macro: Callable[..., None],
           elements: int, written: bool) -> Callable[..., Any]:
    """A stand-in for a variant of a compiled subtree: compiles it at its first call, and puts
    it in the subtree's note (Element.build) for the calls after."""
    def compile_then_build(x: Any, macros: Any, symbols: Any, ctx: Any) -> Any:
        made = _generated(node, handlers, call_macro, 0, elements, written)
        build, count, other = node.build
        node.build = (build, count, made) if written else (made, count, other)
        return made(x, macros, symbols, ctx)
    return compile_then_build


def _generated(node: Element, handlers: dict[str, Callable[..., None]],
               call_macro: Callable[..., None], tags: int, elements: int,
               written: bool) -> Callable[..., Any]:
    """The build function of a subtree (see compile_subtree), or its written variant."""
    writer = _Writer(handlers, call_macro, count_each=tags > 0)
    if written:
        template = _Template()
        writer.written(node, 0, template)
        result = template.result(writer)
        helpers = template.function(writer)
    else:
        result, helpers = writer.element(node), []
    writer.finish()
    source = "\n".join([
        *helpers,
        "def build(x, macros, symbols, ctx):",
        # elements (the output frame) and shared static children are made by element() only
        *([] if written else ["    frame = ctx.frame", "    share = ctx.share_static"]),
        *(["    max_elements = ctx.options.max_elements"] if tags
          else [f"    ctx.elements += {elements}"]),
        *("    " + line for line in writer.lines),
        f"    return {result}",
    ])
    return _factory(source)(writer.constants)


@memoised(1024)
def _factory(source: str) -> Callable[[list], Callable[..., Any]]:
    """What makes the build function of a subtree from its constants, for a generated source.

    The source depends only on the subtree's shape, so subtrees of one shape share its one
    compilation: compiling costs about ten walks of the subtree. Each subtree's functions
    are that code with a namespace of their own, holding its constants (k0, k1, ...) as
    globals: closure variables would make the compiling half again as long."""
    template = dict(_NAMESPACE)
    # exec of the source, not of compile()'s code: the first compile() sets up every AST node
    # type, time a command whose expressions are all quick ones (quick.py) never spends otherwise
    exec(source, template)   # noqa: S102 - our own code
    build, write = template["build"].__code__, template.get("write")
    write = write.__code__ if write is not None else None
    names: list[str] = []   # k0, k1, ... (_Writer.constant's names): one shape, one count

    def make(constants: list) -> Callable[..., Any]:
        if len(names) != len(constants):
            names[:] = [f"k{i}" for i in range(len(constants))]
        namespace = dict(_NAMESPACE)
        namespace.update(zip(names, constants))
        # a copy of the code for each subtree: the interpreter's caches in the code (its
        # specialisation for the globals) would otherwise miss at every other subtree
        if write is not None:
            namespace["write"] = FunctionType(write.replace(), namespace)
        return FunctionType(build.replace(), namespace)
    return make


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


def _writable(root: Element) -> bool:
    """Whether a subtree without xacro tags can be written ahead (compile_subtree's `written`):
    elements, texts and comments only, and a text with `$` only as its element's one child
    (elsewhere, whether it is written at all depends on its value). (A parsed comment never
    holds the '--' the serializer refuses: XML does not allow it.)"""
    pending = [root]
    while pending:
        children = pending.pop().children
        for child in children:
            kind = child.kind
            if kind == ELEMENT:
                pending.append(child)
            elif kind == TEXT:
                if "$" in child.data and len(children) > 1:
                    return False
            elif kind != COMMENT:
                return False
    return True


class _Template:
    """A subtree's text as serializer._write_element writes it (indent "  ", newline "\\n"),
    gathered by _Writer.written: literal text, with a slot for the subtree's indentation and for
    each escaped value its build evaluates; and what the serializer's output limit counts for
    it (a constant, plus the indentation's length per line, plus the values' lengths). Compiled
    code writes it with a generated write() (function), a plan with its parts (plans.py)."""

    def __init__(self) -> None:
        self.parts: list[str] = []   # literal text, "" where a slot is
        self.indent_slots: list[int] = []
        self.value_slots: list[tuple[int, Any]] = []   # (slot, the value's local or index)
        self.counted = 0
        self.lines = 0
        self._open = False   # whether the last part is literal text, still growing

    def text(self, literal: str) -> None:
        """Literal text the output limit does not count (or counts in `counted` itself)."""
        if self._open:
            self.parts[-1] += literal
        elif literal:
            self.parts.append(literal)
            self._open = True

    def fixed(self, literal: str) -> None:
        """Literal text the output limit counts as it is (a value, a text)."""
        self.text(literal)
        self.counted += len(literal)

    def indent(self, depth: int) -> None:
        """The indentation of a line `depth` levels into the subtree."""
        self.indent_slots.append(self._slot())
        self.text("  " * depth)

    def line(self, depth: int) -> None:
        """The start of a line the output limit counts (an element's, a text's)."""
        self.indent(depth)
        self.counted += 2 * depth
        self.lines += 1

    def value(self, local: Any) -> None:
        self.value_slots.append((self._slot(), local))

    def _slot(self) -> int:
        self.parts.append("")
        self._open = False
        return len(self.parts) - 1

    @property
    def values(self) -> list[Any]:
        return [local for _, local in self.value_slots]

    def function(self, writer: _Writer) -> list[str]:
        """The lines of `write(i, *values)`, the text at indentation `i` (literals are constants)."""
        slots: dict[int, str] = {slot: "i" for slot in self.indent_slots}
        slots.update(self.value_slots)
        parts = [slots[index] if index in slots else writer.constant(part)
                 for index, part in enumerate(self.parts)]
        # a join of names: an f-string of as many parts takes longer to compile
        return [f"def write({', '.join(['i', *self.values])}):", f"    return ''.join(({', '.join(parts)},))"]

    def result(self, writer: _Writer) -> str:
        values = self.values
        counted = " + ".join([str(self.counted), *(f"len({v})" for v in values)])
        return f"Written(write, ({''.join(v + ', ' for v in values)}), {counted}, {self.lines})"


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
        node_name, pos, values = self.attribute_codes(node)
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
                local, at = self.evaluated_text(child)
                self.lines.append(f"{children}.append(Text({local}, {at}))")
            else:
                self.lines.append(f"{children}.append({self.constant(child)})")
        return element

    def written(self, node: Element, depth: int, template: _Template) -> None:
        """element() for a run whose text alone is wanted (compile_subtree's `written`): the
        same evaluations in the same order, and the element's text as the serializer writes
        it (attributes sorted by name; no children: one line; one text child: on the same line;
        else each element, comment and text that is not blank on its own line)."""
        _, _, codes = self.attribute_codes(node)
        tag = node.tag
        template.line(depth)
        template.text("<" + tag)
        template.counted += 1 + 3 * len(tag)   # the serializer counts a tag three times
        for name in sorted(codes):
            raw = node.attrs[name]
            template.text(f' {name}="')
            template.counted += len(name) + 4
            if "$" in raw:
                template.value(self.escaped(codes[name]))
            else:
                template.fixed(escape(raw))
            template.text('"')
        children = node.children
        if not children:
            template.text("/>\n")
        elif len(children) == 1 and children[0].kind == TEXT:
            template.text(">")
            if "$" in children[0].data:
                template.value(self.escaped(self.evaluated_text(children[0])[0]))
            else:
                template.fixed(escape(children[0].data))
            template.text(f"</{tag}>\n")
        else:
            template.text(">\n")
            for child in children:
                if child.kind == ELEMENT:
                    self.written(child, depth + 1, template)
                elif child.kind == COMMENT:   # on its own line, not counted
                    template.indent(depth + 1)
                    template.text(f"<!--{child.data}-->\n")
                elif child.data and not child.data.isspace():   # a text without `$`: _writable
                    template.line(depth + 1)
                    template.fixed(escape(child.data) + "\n")
            template.indent(depth)   # the closing tag: not counted (the opening counted it)
            template.text(f"</{tag}>\n")

    def escaped(self, local: str) -> str:
        """A local holding an evaluated text, escaped as the serializer escapes it."""
        name = self.name("w")
        self.lines.append(f"{name} = escape({local})")
        return name

    def attribute_codes(self, node: Element) -> tuple[str, str, dict[str, str]]:
        """Expander.eval_attributes for one element: its count and check, ctx.here, and the
        code of each attribute it keeps (a constant, or the local holding its evaluated value);
        also the constants naming the element and its position."""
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
        return node_name, pos, values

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
        """Expander.eval_attributes for one value holding `$`, as one call of a helper below
        (evaluated, written as text, errors located at the attribute, counted against the
        output limit): the code to compile stays small, and compiling is most of its cost."""
        local = self.name("v")
        what = ", ".join("None" if v is None else self.constant(v) for v in attribute_plan(value))
        self.lines.append(f"{local} = evaluated_attribute(x, symbols, ctx, {what}, {node}, "
                          f"{self.constant(name)}, {pos})")
        return local

    def evaluated_text(self, node: Text) -> tuple[str, str]:
        """expand_children for a text holding `$`: evaluated, counted, errors located; the
        local holding it and its position's constant (for the new text node)."""
        local, pos = self.name("t"), self.constant(node.pos)
        self.here(pos)
        self.lines.append(f"{local} = evaluated_text(x, symbols, ctx, {self.constant(node)}, {pos})")
        return local, pos


# What the compiled code calls for each value it evaluates: the steps of the walk
# (Expander.eval_attributes, Expander.expand_children), in the same order.

def attribute_plan(value: str) -> tuple[str | None, Any, Any]:
    """evaluated_attribute's (name, compiled, token) for an attribute's text: what eval_text
    would look up (plan_of, a pure function of the text), so the walk's steps are taken."""
    plan = plan_of(value)
    if type(plan) is tuple:   # a lone ${name} (its name), or a lone ${expr} (name None)
        return plan[0].name, plan[0], plan[1]
    return None, None, value   # any other text: eval_text


def evaluated_attribute(x: Any, symbols: Any, ctx: Any, name: str | None, compiled: Any, token: Any,
                        node: Element, attribute: str, pos: Any) -> str:
    """An attribute's value as text: a lone ${name} (`name`; the scope's lookup, as
    evaluate_compiled does it), a lone ${expr} (`compiled` and its `token`: what eval_text does
    with its plan), or any other text (`token`: eval_text). Written with the policy's quick
    rule (Policy.text) or Context.text, errors located at the attribute, counted."""
    try:
        if name is not None:
            try:
                value = symbols[name]
            except Exception as exc:
                _reraise(exc, compiled, token, symbols)
        elif compiled is not None:
            value = evaluate_compiled(compiled, token, symbols, ctx)
        else:
            value = eval_text(token, symbols, ctx)
        kind = type(value)
        if kind is not str:
            policy = ctx.policy
            if kind in policy.quick_text_types or (kind is int and -policy.quick_int < value < policy.quick_int):
                value = str(value)
            else:
                value = ctx.text(value)
    except XacroError as err:
        raise x._locate(err, node, attribute)
    # Context.count_output, inline: the limit is checked after each value, at its position
    ctx.output_chars += len(value)
    if ctx.output_chars > ctx.options.max_output_bytes:
        ctx.count_output(0, pos)
    return value


def evaluated_text(x: Any, symbols: Any, ctx: Any, node: Text, pos: Any) -> str:
    """A text node holding `$`: evaluated, written as text, counted; errors located in it."""
    try:
        text = ctx.text(ctx.eval_text(node.data, symbols))
    except XacroError as err:
        raise x._locate_text(err, node)
    ctx.count_output(len(text), pos)
    return text


def written_elements(node: Element) -> int | None:
    """The number of elements of a subtree that has a written variant without xacro tags (the
    subtree a plans.WrittenPlan can write), else None."""
    size = _size(node)
    if size is None or size[0] < MIN_ELEMENTS or size[1] or not _writable(node):
        return None
    return size[0]


# What generated code sees besides its constants (no builtins but len).
_NAMESPACE: dict[str, Any] = {
    "Element": Element, "Text": Text, "Written": Written, "escape": escape, "len": len,
    "evaluated_attribute": evaluated_attribute, "evaluated_text": evaluated_text,
    "__builtins__": {},
}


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
