"""The expander: walks a document and produces the expanded tree, one small handler per xacro tag.

It follows xacro 2.1.1's evaluation order exactly, but builds new child lists instead of editing
minidom lists in place, so no sibling list is ever re-scanned (the reference's quadratic cost).
"""

from __future__ import annotations

import os
import sys
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

from .context import Context
from .dom import COMMENT, ELEMENT, MARKER, TEXT, Comment, Document, Element, StaticTree, Text
from .errors import XacroError, did_you_mean, fail
from .expressions import KEYWORDS
from .macros import Macro, may_define_macros, parse_params
from .source import Frame, Pos
from .symbols import Scope, boolean, typed
from .interpolate import RECENT_PLANS, eval_text, evaluate_compiled
from . import subtree
from .subtree import note_of

XACRO = "xacro:"
_SEQUENCES = (list, tuple)


class Expander:
    def __init__(self, ctx: Context) -> None:
        self.ctx = ctx

    # -- entry point ------------------------------------------------------------------------

    def expand_document(self, document: Document) -> Document:
        ctx = self.ctx
        macros = Scope({}, ctx)
        symbols = ctx.new_scope()
        root = document.root
        target = root.attrs.get("xacro:targetNamespace")
        if target:
            attrs = dict(root.attrs)
            del attrs["xacro:targetNamespace"]
            attrs["xmlns"] = target
            root = Element(root.tag, attrs, root.children, root.pos)
        expanded = self.eval_element(root, macros, symbols)
        children = [expanded if node is document.root else node for node in document.children]
        return Document(children, expanded, document.source)

    # -- the generic walk -------------------------------------------------------------------

    def eval_element(self, node: Element, macros: Scope, symbols: Scope) -> Element:
        """A new element: attributes evaluated (xacro:* dropped), children expanded (xacro's eval_all)."""
        element = Element(node.tag, self.eval_attributes(node, symbols), [], node.pos, self.ctx.frame)
        if node.children:
            self.expand_children(node.children, element, macros, symbols)
        return element

    def expand_into(self, node: Element, container: Element, macros: Scope,
                    symbols: Scope) -> dict[str, str]:
        """What eval_element + adopting its children does, without the copy: the children are
        expanded straight into `container`, with comment removal stopping where they start (as
        if they were in an element of their own). Recursive macros stay linear this way.
        Returns the element's evaluated attributes."""
        return self.expand_into_at(node, container, macros, symbols)[0]

    def expand_into_at(self, node: Element, container: Element, macros: Scope,
                       symbols: Scope) -> tuple[dict[str, str], int]:
        """expand_into, also returning where the expanded children start in the list now."""
        out = container.children
        # a stand-in for the element the reference builds: its own attributes (xacro:attribute
        # writes there and is discarded with it), the caller's child list
        stand_in = Element(node.tag, self.eval_attributes(node, symbols, stand_in=True), out,
                           node.pos, self.ctx.frame)
        floors = self.ctx.floors.setdefault(id(out), [])
        floors.append(len(out))   # kept right by Context.move_marker when nodes before it go
        try:
            self.expand_children(node.children, stand_in, macros, symbols)
        finally:
            start = floors.pop()
            if not floors:
                del self.ctx.floors[id(out)]
        return stand_in.attrs, start

    def eval_attributes(self, node: Element, symbols: Scope, stand_in: bool = False) -> dict[str, str]:
        """The attributes of an output element: evaluated, xacro:* and xmlns:xacro dropped.

        A stand-in's attributes (see expand_into) are thrown away except its xmlns ones, so a
        list or tuple there is evaluated but not written as text: the recursive loop idiom
        passes its shrinking list through `xacro:if value="${items}"` at every level, which
        would be quadratic. (The one difference: the reference fails there when the list holds
        an integer too long to write, an attribute nobody sees.)
        """
        ctx = self.ctx
        ctx.elements += 1
        if ctx.elements > ctx.options.max_elements:
            self.too_many_elements(node)
        ctx.here = node.pos
        static = node.static
        if static is None:
            static = note_of(node)
        if static is not False:
            return dict(static) if static else {}
        attrs: dict[str, str] = {}
        plans = RECENT_PLANS[0]
        quick_types, quick_int = ctx.policy.quick_text_types, ctx.policy.quick_int
        for name, value in node.attrs.items():
            if name.startswith(XACRO):
                continue
            if "$" in value:
                try:
                    plan = plans.get(value)
                    if type(plan) is tuple:   # a lone ${expr} seen before: straight to it
                        result = evaluate_compiled(plan[0], plan[1], symbols, ctx)
                        if stand_in and type(result) in _SEQUENCES and not name.startswith("xmlns"):
                            result = ""
                    else:
                        result = eval_text(value, symbols, ctx)
                    kind = type(result)
                    if kind is str:
                        value = result
                    elif kind in quick_types or (kind is int and -quick_int < result < quick_int):
                        value = str(result)   # the policy's quick rule (Policy.text), two calls fewer
                    else:
                        value = ctx.text(result)
                except XacroError as err:
                    raise self._locate(err, node, name)
                # Context.count_output, inline: this runs for every evaluated attribute
                ctx.output_chars += len(value)
                if ctx.output_chars > ctx.options.max_output_bytes:
                    ctx.count_output(0, node.pos)
            attrs[name] = value
        attrs.pop("xmlns:xacro", None)
        return attrs

    def too_many_elements(self, node: Element) -> None:
        fail(f"the document expands to more than {self.ctx.options.max_elements} elements",
             node.pos, stack=self.ctx.frame, hint="raise the limit with --max-elements N")

    def expand_children(self, nodes: list, container: Element, macros: Scope, symbols: Scope) -> None:
        ctx = self.ctx
        out = container.children
        eval_comments = False
        last = len(nodes) - 1
        handlers = HANDLERS
        hot = subtree.HOT
        share = ctx.share_static
        for index, node in enumerate(nodes):
            kind = node.kind
            if kind == ELEMENT:
                eval_comments = False
                tag = node.tag
                if tag.startswith(XACRO):
                    handler = handlers.get(tag, Expander.call_macro)
                    handler(self, node, container, macros, symbols, index < last)
                    continue
                build = node.build
                if share and build is not False:   # a parsed element, and the text is all we make
                    static = node.static
                    if static is None:
                        static = note_of(node)
                    if type(static) is StaticTree and ctx.elements + static.elements <= ctx.options.max_elements:
                        # its expansion would be a copy of it: the tree itself goes in
                        ctx.elements += static.elements
                        ctx.here = static.last
                        out.append(node)
                        continue
                if type(build) is int:   # a source element not compiled yet: count its use
                    if build < hot:
                        node.build = build + 1
                        if build > 1 and ctx.prewrite:   # used twice before: its text ahead, from its plan
                            # (in `static`: a new local would change this frame's size, see call_macro)
                            static = node.read
                            if static is None:
                                static = node.read = _plan_of(node)
                            if static is not False and ctx.elements + static.elements <= ctx.options.max_elements:
                                out.append(static.build(self, symbols, ctx))
                                continue
                    else:   # hot: compiled, if it can be (else None: walked from now on)
                        build = node.build = subtree.compile_subtree(node, handlers, Expander.call_macro,
                                                                     ctx.prewrite) or None
                # a compiled subtree (subtree.py); if it counts its elements at once and
                # they would cross the limit, the walk reports it at the right element
                if type(build) is tuple and ctx.elements + build[1] <= ctx.options.max_elements:
                    # its build, or (Context.prewrite) its written variant
                    out.append(build[2 if ctx.prewrite else 0](self, macros, symbols, ctx))
                else:
                    out.append(self.eval_element(node, macros, symbols))
            elif kind == TEXT:
                data = node.data
                if "$" in data:
                    ctx.here = node.pos
                    try:
                        data = ctx.text(ctx.eval_text(data, symbols))
                    except XacroError as err:
                        raise self._locate_text(err, node)
                    ctx.count_output(len(data), node.pos)
                    node = Text(data, node.pos)
                out.append(node)
                if eval_comments and data.strip():
                    eval_comments = False
            elif kind == COMMENT:
                data = node.data
                if "xacro:eval-comments" in data:
                    eval_comments = "xacro:eval-comments:off" not in data
                elif eval_comments and "$" in data:
                    ctx.here = node.pos
                    try:
                        out.append(Comment(ctx.text(ctx.eval_text(data, symbols)), node.pos))
                    except XacroError as err:
                        raise self._locate_text(err, node)
                else:
                    out.append(node)
            elif kind == MARKER:
                # The marker inside a block that is evaluated again: a copy is plain text.
                out.append(Text(node.data))
            else:
                out.append(node)

    # -- comment removal before xacro tags ---------------------------------------------------

    def remove_previous_comments(self, out: list, has_next: bool, end: int | None = None) -> int | None:
        """Drop the comments directly before a xacro tag (before `end`, default: the end of
        `out`), as the reference does; never below the floor of `out` (see expand_into).

        Returns the marker generation to place after the tag's output (None: no marker).
        """
        floors = self.ctx.floors.get(id(out)) if self.ctx.floors else None
        floor = floors[-1] if floors else 0
        index = (len(out) if end is None else end) - 1
        while index >= floor:
            node = out[index]
            if node.kind == TEXT and node.data.isspace() and node.data.count("\n") <= 1:
                index -= 1
            if index >= floor and out[index].kind == COMMENT:
                del out[index]
                index -= 1
            else:
                return self.ctx.move_marker() if has_next else None
        return None

    def finish(self, generation: int | None, out: list) -> None:
        """Put the marker after a xacro tag's output, if no later tag took it meanwhile
        (`generation`: what Context.move_marker gave when it took the marker out)."""
        if generation is not None:
            ctx = self.ctx
            if generation == ctx.marker_generation and ctx.marker_list is None:
                out.append(ctx.marker)
                ctx.marker_list = out

    # -- handlers ---------------------------------------------------------------------------

    def property(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                 has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        plain = node.read
        try:
            if type(plain) is tuple:   # a parsed name="..." value="..." tag defined before
                symbols.define_typed(plain[0], plain[1], plain[2])
            elif type(plain) is PropertyNote:   # a parsed tag with a scope or lazy_eval, seen before
                self._store_property(node, symbols, plain.name, plain.value, plain.lazy, plain.scope, "value")
            else:
                name, value, default, remove, scope, lazy = self.attributes(
                    node, ["name"], ["value", "default", "remove", "scope", "lazy_eval"])
                self._property(node, symbols, name, value, default, remove, scope, lazy)
                if node.read is True and "$" not in name:
                    # a parsed tag's attributes never change: next time it is what _property did
                    # for it, without reading and checking them again
                    self._note_property(node, name, value, default, remove, scope, lazy)
        except XacroError as err:
            raise self._place(err, node.pos)
        self.wrote_nothing(container.children, has_next)

    @staticmethod
    def _note_property(node: Element, name: str, value: str | None, default: str | None,
                       remove: str | None, scope: str | None, lazy: str | None) -> None:
        """Element.read for a property tag handled once, whose name has no `${}`: nothing but
        the name and a value, its value as define() stores it (typed: a pure function of the
        text); a block property with nothing but its name, the tag itself as its value; a
        value with a scope and a lazy_eval without `${}` (their meaning is then fixed), a
        PropertyNote. A default or a remove is read each time (it depends on what is defined)."""
        count = len(node.attrs)
        name = sys.intern(name)
        if count == 2 and value is not None:
            where = (node, "value")
            node.read = (name, typed(value, where), where)
        elif count == 1:
            node.read = ("**" + name, node, (node, "default"))
        elif (value is not None and default is None and remove is None
                and count == 2 + (scope is not None) + (lazy is not None)
                and (lazy is None or "$" not in lazy)):
            node.read = PropertyNote(name, value, boolean(lazy, lazy) if lazy else True, scope)

    def wrote_nothing(self, out: list, has_next: bool) -> None:
        """remove_previous_comments, then finish, for a xacro tag that writes nothing (a
        property, an arg, a macro's definition): where they happen in the handler does not
        matter then. In the commonest case, when the comment-removal marker and one line's
        indentation end `out` (above its floor), that only moves the marker after the
        indentation, one generation on: done here without their calls."""
        ctx = self.ctx
        if has_next and len(out) > 1 and out[-2] is ctx.marker:
            last = out[-1]
            if last.kind == TEXT and last.data.isspace() and last.data.count("\n") <= 1:
                floors = ctx.floors.get(id(out)) if ctx.floors else None
                if not floors or len(out) - 2 >= floors[-1]:
                    out[-2] = last
                    out[-1] = ctx.marker
                    ctx.marker_generation += 1
                    return
        self.finish(self.remove_previous_comments(out, has_next), out)

    def _property(self, node: Element, table: Scope, name: Any, value: str | None,
                  default: str | None, remove: str | None, scope: str | None,
                  lazy: str | None) -> None:
        ctx = self.ctx
        name = self.evaluate(node, "name", name, table)
        if not is_valid_name(name):
            fail(f"Property names must be valid python identifiers: {name}", self.at(node, "name"),
                 hint="use letters, digits and underscores, not starting with a digit or a keyword")
        if name.startswith("__"):
            fail(f"Property names must not start with double underscore:{name}", self.at(node, "name"))
        # not written (or empty): what the condition of "false" (of "true" below) always is
        removing = self.condition(node, "remove", remove, table, remove) if remove else False
        if (value is not None) + (default is not None) + bool(removing) > 1:
            fail(f"Property attributes default, value, and remove are mutually exclusive: {name}",
                 node.pos, hint="give a property one of value=, default= or remove=")
        if removing and name in table:
            table.remove(name)
            return
        if default is not None:
            if scope is not None:
                ctx.warn(f"{name}: default property value can only be defined on local scope", node.pos)
            if name in table:
                return
            value = default
        stored: Any = value
        if value is None:
            name = "**" + name
            stored = node   # a block property: its children, expanded where it is inserted
        lazy_eval = self.condition(node, "lazy_eval", lazy, table, lazy) if lazy else True
        self._store_property(node, table, name, stored, lazy_eval, scope,
                             "value" if value is not None else "default")

    def _store_property(self, node: Element, table: Scope, name: str, stored: Any, lazy_eval: bool,
                        scope: str | None, given: str) -> None:
        """The end of a property tag, once its attributes are read: in which scope it is
        defined, and with what (`given`: the attribute the value came from)."""
        target = table
        if scope == "global":
            target = table.top()
            lazy_eval = False
        elif scope == "parent":
            parent = table.parent
            if type(parent) is not Scope:
                self.ctx.warn(f"{name}: no parent scope at global scope", node.pos)
                return
            target = parent
            lazy_eval = False
            if not table.namespace:
                # in a macro: skip include namespaces to reach the caller's scope
                while target.namespace and type(target.parent) is Scope:
                    target = target.parent
        if not lazy_eval and isinstance(stored, str):
            stored = self.evaluate(node, given, stored, table)
        target.define(name, stored, lazy=lazy_eval,
                      where=(node, "value" if node.attrs.get("value") is not None else "default"))

    def macro(self, node: Element, container: Element, macros: Scope, symbols: Scope,
              has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        known = node.read
        if type(known) is tuple:   # a parsed definition met before, that drew no message
            name, params, defaults, may_define = known
        else:
            name, params, defaults, may_define = self._macro_definition(node)
        macro = dict.get(macros, name)
        if not isinstance(macro, Macro):
            macro = Macro(name)
        macro.define_parsed(node, params, defaults, may_define, ctx.current_file())
        macros.set_raw(name, macro)
        if ctx.tracing:   # the reference logs a macro's definition as it logs a property's
            ctx.trace(macros, "set", name, macro)
        self.wrote_nothing(container.children, has_next)

    def _macro_definition(self, node: Element) -> tuple[str, list[str], dict, bool]:
        """A definition's name and parameters, checked. A parsed tag whose name and attributes
        drew no message keeps them (Element.read): they depend on its attributes alone."""
        ctx = self.ctx
        name, params = self.attributes(node, ["name"], ["params"])
        if name == "call":
            fail("Invalid use of macro name 'call'", self.at(node, "name"), stack=ctx.frame,
                 hint="'call' is reserved for <xacro:call macro=\"NAME\"/>; choose another name")
        if "." in name:
            fail(f"macro names must not contain '.' (reserved for namespaces): {name}",
                 self.at(node, "name"), stack=ctx.frame)
        quiet = node.read is True
        if name.startswith(XACRO):
            ctx.warn(f"macro names must not contain prefix 'xacro:': {name}", node.pos)
            name = name[len(XACRO):]
            quiet = False   # the warning comes at every definition
        names, defaults = parse_params(params or "")
        definition = (name, names, defaults, may_define_macros(node))
        if quiet:
            node.read = definition
        return definition

    def arg(self, node: Element, container: Element, macros: Scope, symbols: Scope,
            has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        name, default = self.read_once(node, ["name", "default"], [])
        ctx.declare_arg(name, default, node)
        if name not in ctx.args:
            ctx.args[name] = str(self.evaluate(node, "default", default, symbols))
        self.wrote_nothing(container.children, has_next)

    def element(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        (raw,) = self.attributes(node, ["xacro:name"], [], check=False)
        name = self.evaluate(node, "xacro:name", raw, symbols)
        if not name:
            fail("xacro:element: empty name", self.at(node, "xacro:name"), stack=ctx.frame)
        if not isinstance(name, str):
            fail(f"xacro:element: the name must be text, not {type(name).__name__} "
                 f"({_short_repr(name)})",
                 self.at(node, "xacro:name"), stack=ctx.frame)
        attrs = {k: v for k, v in node.attrs.items() if k != "xacro:name"}
        renamed = Element(name, attrs, node.children, node.pos)
        self.dispatch(renamed, container, macros, symbols, has_next)

    def attribute(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                  has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        raw_name, raw_value = self.attributes(node, ["name", "value"], [], check=False)
        name = self.evaluate(node, "name", raw_name, symbols)
        value = self.evaluate(node, "value", raw_value, symbols)
        if not name:
            fail("xacro:attribute: empty name", self.at(node, "name"), stack=ctx.frame)
        # minidom writes a falsy non-text value as nothing and crashes on any other non-text
        # value; we write the latter as its str.
        container.attrs[str(name)] = value if isinstance(value, str) else (str(value) if value else "")

    def conditional(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                    has_next: bool) -> None:
        ctx = self.ctx
        marker = self.remove_previous_comments(container.children, has_next)
        ctx.here = node.pos
        (condition,) = self.read_once(node, ["value"], [])
        keep = self.condition(node, "value", condition, symbols, condition)
        if node.tag == "xacro:unless":
            keep = not keep
        if keep:
            self.expand_into(node, container, macros, symbols)
        self.finish(marker, container.children)

    def insert_block(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                     has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        (name,) = self.read_once(node, ["name"], [])
        if ("**" + name) in symbols:
            block, content_only = symbols["**" + name], True
        elif ("*" + name) in symbols:
            block, content_only = symbols["*" + name], False
        else:
            blocks = sorted(k.lstrip("*") for k in symbols.names() if k.startswith("*"))
            fail(f'Undefined block "{name}"', self.at(node, "name"), stack=ctx.frame,
                 hint=did_you_mean(name, blocks) or
                 ("declare it as *NAME or **NAME in the macro's params" if not blocks else
                  "blocks here: " + ", ".join(blocks)))
        if content_only:
            self.expand_into(block, container, macros, symbols)
        else:
            container.children.append(self.eval_element(block, macros, symbols))

    def include(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        spec, namespace, optional = self.read_once(node, ["filename"], ["ns", "optional"])
        ns_macros, ns_symbols = macros, symbols
        if namespace:
            ns_name = str(self.evaluate(node, "ns", namespace, symbols))
            ns_macros = Scope({}, ctx, namespace=True)
            macros.set_raw(ns_name, ns_macros)
            if ctx.tracing:   # the reference logs both of the namespace's tables
                ctx.trace(macros, "set", ns_name, ns_macros)
            ns_symbols = Scope(symbols, ctx, namespace=True)
            symbols.define(ns_name, ns_symbols, lazy=True)
        is_optional = boolean(optional, None)
        if any(c.kind == ELEMENT for c in node.children):
            ctx.warn("Child elements of a <xacro:include> tag are ignored", node.pos)
        included: list[Element] = []
        for filename in self.include_files(node, spec, symbols):
            depth = ctx.frame.depth if ctx.frame is not None else 0
            if depth >= ctx.options.max_include_depth:
                fail(f"includes are nested more than {ctx.options.max_include_depth} deep",
                     node.pos, stack=ctx.frame, hint="raise the limit with --max-include-depth N")
            self._check_cycle(filename, node)
            outer = ctx.frame
            ctx.frame = Frame("include", filename, node.pos, None, outer)
            ctx.filestack.append(filename)
            try:
                try:
                    document = ctx.load_document(filename)
                except OSError as exc:
                    if is_optional:
                        continue
                    fail(f"{exc.strerror}: {filename}", self.at(node, "filename"), stack=outer,
                         hint="the filename is taken relative to the including file")
                except XacroError as err:
                    if err.pos is None:
                        err.pos, err.frame = self.at(node, "filename"), outer
                    raise
                root = self.eval_element(document.root, ns_macros, ns_symbols)
            finally:
                ctx.filestack.pop()
                ctx.frame = outer
            included.append(root)
            self.import_namespaces(container, root.attrs, node)
        marker = self.remove_previous_comments(container.children, has_next)
        for root in included:
            ctx.adopt(root.children, container.children)
        self.finish(marker, container.children)

    def include_files(self, node: Element, spec: str, symbols: Scope) -> list[str]:
        ctx = self.ctx
        pattern = ctx.abs_filename(ctx.text(self.evaluate(node, "filename", spec, symbols)))
        if "\0" in pattern:
            fail("the include file name contains a NUL character", self.at(node, "filename"),
                 stack=ctx.frame)
        if "*" in pattern or "[" in pattern or "?" in pattern:   # a glob pattern
            import glob
            if ctx.guard is not None:
                self._check_pattern(pattern, node)
            names = sorted(glob.glob(pattern))
            if ctx.options.record is not None:
                ctx.options.record.globs[pattern] = names
            if ctx.guard is not None and not all(ctx.guard.allows(ctx.open_path(n)) for n in names):
                fail(f"the include pattern '{pattern}' matches files outside the allowed folders "
                     "(untrusted mode)", self.at(node, "filename"), stack=ctx.frame,
                     hint="add the folder with --allow-dir DIR if it is meant")
            if not names:
                ctx.warn(f'Include tag\'s filename spec "{pattern}" matched no files.', node.pos)
        else:
            names = [pattern]
        ctx.deps.extend(names)
        return names

    def _check_pattern(self, pattern: str, node: Element) -> None:
        """In untrusted mode, a glob may list only the allowed folders, decided from the
        pattern before anything is listed: whether it is refused never depends on what exists
        outside them. Its folder (the part before the first wildcard) must be allowed, and no
        `..` may follow a wildcard. (A match through a link inside an allowed folder that
        leads outside is refused after the listing, see include_files.)"""
        import glob   # include_files has imported it
        parts = pattern.split(os.sep)
        fixed = 0
        while fixed < len(parts) and not glob.has_magic(parts[fixed]):   # glob's own test
            fixed += 1
        folder = os.sep.join(parts[:fixed]) or (os.sep if pattern.startswith(os.sep) else os.curdir)
        if ".." in parts[fixed:] or not self.ctx.guard.allows(self.ctx.open_path(folder)):
            fail(f"the include pattern '{pattern}' reaches outside the allowed folders "
                 "(untrusted mode)", self.at(node, "filename"), stack=self.ctx.frame,
                 hint="add the folder with --allow-dir DIR if it is meant")

    def _check_cycle(self, filename: str, node: Element) -> None:
        ctx = self.ctx
        target = self.file_identity(filename)
        chain = [f for f in ctx.filestack if f is not None]
        identities = [self.file_identity(f) for f in chain]
        if target in identities:
            cycle = chain[identities.index(target):] + [filename]
            fail(f"file includes itself: {' -> '.join(cycle)}", self.at(node, "filename"), stack=ctx.frame,
                 hint="remove the include, or guard it so it is not included again")

    def file_identity(self, filename: str) -> Any:
        """What a file name stands for, for the cycle check: the file's device and inode (one
        stat, whatever symlinks or hard links lead there), or its real path when it cannot be
        stat'ed (loading it then reports why). Remembered: the include chain asks often."""
        known = self.ctx.file_identities.get(filename)
        if known is None:
            path = self.ctx.open_path(filename)
            status = self.ctx.status(path)
            known = (status.st_dev, status.st_ino) if status is not None else os.path.realpath(path)
            self.ctx.file_identities[filename] = known
        return known

    def dynamic_call(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                     has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        (raw,) = self.attributes(node, ["macro"], [], check=False)
        if not raw:
            fail("xacro:call is missing the 'macro' attribute", self.at(node, "macro"), stack=ctx.frame)
        name = str(self.evaluate(node, "macro", raw, symbols))
        attrs = {k: v for k, v in node.attrs.items() if k != "macro"}
        renamed = Element(XACRO + name, attrs, node.children, node.pos)
        if renamed.tag == "xacro:call":
            self.dynamic_call(renamed, container, macros, symbols, has_next)
        else:
            self.call_macro(renamed, container, macros, symbols, has_next)

    def call_macro(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                   has_next: bool) -> None:
        ctx = self.ctx
        ctx.here = node.pos
        name = node.tag[len(XACRO):]
        found = resolve_macro(name, macros, symbols)
        if found is None:
            known = sorted(k for k, v in _visible_macros(macros))
            fail(f"unknown macro name: {node.tag}", self.tag_at(node), stack=ctx.frame,
                 hint=did_you_mean(name, known))
        scoped_macros, scoped_symbols, macro = found
        frame = Frame("macro", name, node.pos, macro.pos, ctx.frame)
        if frame.depth > ctx.options.max_macro_depth:
            fail(f"macro calls are nested more than {ctx.options.max_macro_depth} deep (in macro '{name}')",
                 node.pos, stack=ctx.frame, hint="a recursive macro probably never stops; "
                 "raise the limit with --max-macro-depth N if it really needs to go deeper")
        local_symbols = Scope(scoped_symbols, ctx)
        local_macros = Scope(scoped_macros, ctx) if macro.may_define else scoped_macros
        layout = node.read
        if type(layout) is not CallLayout or layout.params is not macro.params or layout.defaults is not macro.defaults:
            layout = self.call_layout(node, macro)
        # no new local here: this frame's size moves where deep recursions cross CPython's
        # frame-stack chunks (see DEVELOPERS.md), and the security suite's CPU limits notice
        for attr, value in node.attrs.items():
            if attr == layout.invalid:   # after evaluating the ones before it, as the reference does
                fail(f'Invalid parameter "{attr}"', self.name_at(node, attr), stack=ctx.frame,
                     hint=_param_hint(macro, attr))
            local_symbols.define(attr, self.evaluate(node, attr, value, symbols), lazy=False)
        # The call element's children (the blocks) are expanded in the caller's scope first.
        blocks: list[Element] = []
        if node.children:
            call = Element(node.tag, {}, [], node.pos, ctx.frame)
            # blocks are expanded again where they are inserted: they must stay elements
            prewrite, ctx.prewrite = ctx.prewrite, False
            try:
                self.expand_children(node.children, call, macros, symbols)
            finally:
                ctx.prewrite = prewrite
            blocks = [c for c in call.children if c.kind == ELEMENT]
        used = 0
        for param in layout.blocks:
            if used >= len(blocks):
                fail("Not enough blocks", self.tag_at(node), stack=frame,
                     hint=f"macro '{name}' takes {sum(p[0] == '*' for p in macro.params)} "
                          f"block(s): {macro.signature()}")
            local_symbols.set_raw(param, blocks[used])
            if ctx.tracing:   # as the reference logs it
                ctx.trace(local_symbols, "set", param, blocks[used])
            used += 1
        if used < len(blocks):
            fail(f'Unused block "{blocks[used].tag}"', blocks[used].pos or node.pos, stack=frame,
                 hint=f"macro '{name}' takes {used} block(s): {macro.signature()}")
        for param, forward, default in layout.defaulted:
            try:
                value = self.default_value(forward, default, symbols, name)
            except XacroError as err:
                raise self._locate_default(err, macro, default, node, frame)
            local_symbols.define(param, value, lazy=False)
        if layout.missing:
            fail(f"Undefined parameters [{','.join(layout.missing)}]", self.tag_at(node), stack=frame,
                 hint=f"macro '{name}' is declared with params=\"{macro.signature()}\"; pass "
                      + " ".join(f'{p}="..."' for p in layout.missing))
        outer = ctx.frame
        ctx.frame = frame
        try:
            attrs, start = self.expand_into_at(macro.body, container, local_macros, local_symbols)
        finally:
            ctx.frame = outer
        # the comments before the call go after the body is expanded, as in the reference
        marker = self.remove_previous_comments(container.children, has_next, end=start)
        self.import_namespaces(container, attrs, node)
        self.finish(marker, container.children)

    def call_layout(self, node: Element, macro: Macro) -> CallLayout:
        """How a call tag's attributes meet the macro's parameters: the first attribute that is
        none, which parameters are left for blocks, which take their defaults (in order) and
        which are missing. It depends on the tag's attribute names and the parameter list
        alone, so a parsed tag keeps it (Element.read) while it calls macros with the same
        (shared, parsed) parameters."""
        params = list(macro.params)
        invalid = None
        for attr in node.attrs:
            if attr not in params:
                invalid = attr   # the call fails there (the first attribute that is no parameter)
                break
            params.remove(attr)
        blocks = tuple(p for p in params if p[0] == "*")
        rest = [p for p in params if p[0] != "*"]
        defaulted = []
        for param in list(rest):
            forward, default = macro.defaults.get(param, (None, None))
            if forward is not None or default is not None:
                defaulted.append((param, forward, default))
                rest.remove(param)
        layout = CallLayout(macro.params, macro.defaults, invalid, blocks, tuple(defaulted), tuple(rest))
        if node.build is not False:   # a parsed tag: its attributes never change
            node.read = layout
        return layout

    def _locate_default(self, err: XacroError, macro: Macro, default: str | None, call: Element,
                        frame: Frame) -> XacroError:
        """A failing default is shown in the macro's params (and the call is noted)."""
        if err.pos is None and default is not None and macro.body is not None:
            params = macro.body.attrs.get("params", "")
            at = params.find(default)
            if at >= 0 and err.span is not None:
                err.span = (at + err.span[0], err.span[1])
            elif at >= 0:
                err.span = (at, len(default))
            from .locate import attribute_position   # positions are found only for messages
            err.pos = attribute_position(macro.body, "params", err.span)
            err.notes.append(f"while evaluating the default of a parameter of macro '{macro.name}' "
                             f"(defaults are evaluated in the caller's scope)")
        return self._place(err, call.pos).located(call.pos, frame)

    def default_value(self, forward: str | None, default: str | None, symbols: Scope,
                      macro: str) -> Any:
        ctx = self.ctx
        if forward is None:
            return ctx.eval_text(default, symbols)
        try:
            return symbols[forward]
        except KeyError:
            if default is not None:
                return ctx.eval_text(default, symbols)
            fail(f"Undefined property to forward: {forward}",
                 hint=f"macro '{macro}' forwards '{forward}' from the caller (^); define it there "
                      f"or give a default with {forward}:=^|DEFAULT")

    # -- helpers ----------------------------------------------------------------------------

    def dispatch(self, node: Element, container: Element, macros: Scope, symbols: Scope,
                 has_next: bool) -> None:
        tag = node.tag
        if tag.startswith(XACRO):
            HANDLERS.get(tag, Expander.call_macro)(self, node, container, macros, symbols, has_next)
        else:
            container.children.append(self.eval_element(node, macros, symbols))

    def condition(self, node: Element, attribute: str, text: str, symbols: Scope,
                  written: str | None) -> bool:
        """An attribute's truth value (xacro's boolean rules); errors located at the attribute."""
        value = self.evaluate(node, attribute, text, symbols)
        try:
            return boolean(value, written)
        except XacroError as err:
            raise self._locate(err, node, attribute)

    @staticmethod
    def at(node: Element, attribute: str) -> Pos | None:
        """The position of an attribute's value (the element's when it is not written there)."""
        from .locate import attribute_position   # positions are found only for messages
        return attribute_position(node, attribute) if attribute in node.attrs else node.pos

    @staticmethod
    def name_at(node: Element, attribute: str) -> Pos | None:
        """The position of an attribute's name."""
        pos = node.pos
        if pos is None or pos.file is None:
            return pos
        from .locate import attribute_name_position
        found = attribute_name_position(pos.file, pos, attribute)
        return found or pos

    @staticmethod
    def tag_at(node: Element) -> Pos | None:
        """The position of an element's tag name (after the '<')."""
        pos = node.pos
        if pos is None:
            return None
        return Pos(pos.file, pos.line, pos.col + 1, pos.col + len(node.tag))

    def evaluate(self, node: Element, attribute: str, text: str, symbols: Scope) -> Any:
        """Evaluate one attribute's text; an error is located at that attribute."""
        if "$" not in text:   # plain text, as eval_text would give it back
            return text
        try:
            return eval_text(text, symbols, self.ctx)
        except XacroError as err:
            raise self._locate(err, node, attribute)

    def attributes(self, node: Element, required: list[str], optional: list[str],
                   check: bool = True) -> list[Any]:
        """Required and optional attributes of a xacro tag; unknown ones draw a warning.

        A parsed tag found to have no unknown attribute is not looked at again for them
        (Element.read): its attributes never change, and its tag always goes to the same
        handler, asking for the same names."""
        attrs = node.attrs
        values: list[Any] = []
        for name in required:
            value = attrs.get(name)
            if value is None:
                fail(f"{node.tag}: missing attribute '{name}'", node.pos, stack=self.ctx.frame,
                     hint=f'write <{node.tag} {name}="..."/>')
            values.append(value)
        for name in optional:
            values.append(attrs.get(name))
        if check and node.read is not True:
            allowed = required + optional
            extra = [a for a in attrs if a not in allowed and not a.startswith("xmlns:")]
            if extra:
                self.ctx.warn(f"{node.tag}: unknown attribute(s): {', '.join(extra)}", node.pos)
            elif node.build is not False:
                node.read = True
        return values

    def read_once(self, node: Element, required: list[str], optional: list[str]) -> list[Any]:
        """attributes() of a tag whose handler keeps nothing else in Element.read (an arg, an
        if, an unless, an insert_block, an include): once found without unknown attributes, a
        parsed tag keeps the list there, as its attributes never change."""
        noted = node.read
        if type(noted) is list:
            return noted
        values = self.attributes(node, required, optional)
        if node.read is True:
            node.read = values
        return values

    def import_namespaces(self, container: Element, attrs: dict[str, str], node: Element) -> None:
        """Lift xmlns declarations of an included root or macro body onto the parent element."""
        for name, value in attrs.items():
            if name.startswith("xmlns:"):
                old = container.attrs.get(name)
                if old is not None and old != value:
                    self.ctx.warn(f"inconsistent namespace redefinitions for {name}:\n old: {old}\n "
                                  f"new: {value} ({self.ctx.current_file()})", node.pos)
                else:
                    container.attrs[name] = value

    def _locate(self, err: XacroError, node: Element, attribute: str | None) -> XacroError:
        """Give an error from evaluating `attribute` of `node` its position (if it has none)."""
        from .locate import attribute_position
        where = attribute_position(node, attribute, err.span)
        return self._place(err, where)

    def _locate_text(self, err: XacroError, node: Any) -> XacroError:
        from .locate import text_position
        where = text_position(node, err.span, err.snippet)
        return self._place(err, where)

    def _place(self, err: XacroError, where: Pos | None) -> XacroError:
        if err.pos is None:
            err.pos = where
        elif where is not None and err.via_property and not err.used_at:
            err.used_at = True
            err.notes.append(f"needed at {where}")
        if err.frame is None:
            err.frame = self.ctx.frame
        return err


def _plan_of(node: Element) -> Any:
    """The subtree's plans.WrittenPlan, or False when it has no written variant, with plans.py
    imported at the first plan (a run of a small robot may never need one; a function of its
    own, so expand_children's frame stays as it is)."""
    elements = subtree.written_elements(node)
    if elements is None:
        return False
    from .plans import written_plan
    return written_plan(node, elements)


class PropertyNote:
    """What a parsed property tag with a value and a scope or lazy_eval (no `${}` in its name
    or lazy_eval) comes to (Expander._note_property): its name, value text, lazy_eval and scope."""

    __slots__ = ("name", "value", "lazy", "scope")

    def __init__(self, name: str, value: str, lazy: bool, scope: str | None) -> None:
        self.name = name
        self.value = value
        self.lazy = lazy
        self.scope = scope


class CallLayout:
    """Expander.call_layout's answer, for one call tag and one parameter list."""

    __slots__ = ("params", "defaults", "invalid", "blocks", "defaulted", "missing")

    def __init__(self, params: list[str], defaults: dict, invalid: str | None, blocks: tuple[str, ...],
                 defaulted: tuple[tuple[str, str | None, str | None], ...], missing: tuple[str, ...]) -> None:
        self.params = params        # the macro's parameter list and defaults it was made for
        self.defaults = defaults
        self.invalid = invalid      # the first attribute that is no parameter (the rest is then moot)
        self.blocks = blocks        # the block parameters, in order
        self.defaulted = defaulted  # (parameter, forwarded name, default) not given, in order
        self.missing = missing      # parameters neither given nor defaulted


HANDLERS: dict[str, Callable[..., None]] = {
    "xacro:insert_block": Expander.insert_block,
    "xacro:include": Expander.include,
    "xacro:property": Expander.property,
    "xacro:macro": Expander.macro,
    "xacro:arg": Expander.arg,
    "xacro:element": Expander.element,
    "xacro:attribute": Expander.attribute,
    "xacro:if": Expander.conditional,
    "xacro:unless": Expander.conditional,
    "xacro:call": Expander.dynamic_call,
}


def resolve_macro(name: str, macros: Scope, symbols: Scope) -> tuple[Scope, Scope, Macro] | None:
    """The macro for a call name, with the macro table and symbols its body sees (namespaces)."""
    found = _lookup(macros, name)
    if isinstance(found, Macro):
        return macros, symbols, found
    parts = name.split(".")
    if len(parts) < 2:
        return None
    for ns in parts[:-1]:
        macros = _lookup(macros, ns)
        symbols = _lookup(symbols, ns)
        if not isinstance(macros, Scope) or not isinstance(symbols, Scope):
            return None
    found = _lookup(macros, parts[-1])
    return (macros, symbols, found) if isinstance(found, Macro) else None


def _lookup(scope: Any, key: str) -> Any:
    try:
        return scope[key]
    except (KeyError, TypeError):
        return None


def _visible_macros(macros: Scope) -> list[tuple[str, Any]]:
    found: dict[str, Any] = {}
    scope: Any = macros
    while isinstance(scope, Scope):
        for key, value in scope.own_items():
            if isinstance(value, Macro):
                found.setdefault(key, value)
            elif isinstance(value, Scope):
                for inner, item in value.own_items():
                    if isinstance(item, Macro):
                        found.setdefault(f"{key}.{inner}", item)
        scope = scope.parent
    return list(found.items())


def _short_repr(value: Any) -> str:
    import reprlib   # only for this message
    return reprlib.repr(value)


def is_valid_name(name: Any) -> bool:
    """A property name must be a plain Python identifier (not a keyword; as ast sees it)."""
    if not isinstance(name, str) or not name.isidentifier() or name in KEYWORDS:
        return False
    # Python reads identifiers NFKC-normalised: 'ﬁ' would name 'fi', which xacro refuses
    if name.isascii():
        return True
    import unicodedata   # only for a non-ASCII name
    return unicodedata.normalize("NFKC", name) == name


def _param_hint(macro: Macro, attr: str) -> str:
    guess = did_you_mean(attr, [p for p in macro.params if not p.startswith("*")])
    declared = f"macro '{macro.name}' is declared with params=\"{macro.signature()}\""
    return f"{guess} ({declared})" if guess else declared
