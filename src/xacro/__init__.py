"""Compatibility module: ros/xacro 2.1.1's Python API, served by xacrokit.

Existing code keeps working unchanged: `xacro.process_file(path, mappings=...)` returns a minidom
document whose `toxml()`, `toprettyxml(indent='  ')` and `writexml(...)` give the reference's
text; `process_doc`, `parse`, `process`, `XacroException` and `main` are here too. Nothing is
monkey-patched: the documents use their own node classes.
"""

from __future__ import annotations

import os
import sys
import xml.dom.minidom as minidom

TYPE_CHECKING = False   # typing is not imported at run time: `import xacro` would cost ~9 ms more
if TYPE_CHECKING:
    from typing import Any, Mapping

from xacrokit.api import expand_file
from xacrokit.context import Context, Options
from xacrokit.dom import (CDATA, COMMENT, DOCTYPE, ELEMENT, MARKER, PI, TEXT, CData, Comment,
                          Document, Element, ProcessingInstruction, Text)
from xacrokit.errors import Diagnostic, XacroError
from xacrokit.expander import Expander
from xacrokit.packages import PackageResolver
from xacrokit.serializer import SerializeError, escape, serialize

__all__ = ["XacroException", "main", "parse", "process", "process_doc", "process_file"]


class XacroException(XacroError):
    """The reference's exception type; every xacrokit error raised here is one."""

    def __init__(self, msg: Any = None, suffix: Any = None, exc: Any = None, macro: Any = None) -> None:
        super().__init__(str(msg) if msg is not None else "")
        self.suffix = suffix
        self.exc = exc
        self.macros = [] if macro is None else [macro]

    def __str__(self) -> str:
        if self.suffix is None and self.exc is None:
            return super().__str__()
        # the reference's form: msg, the wrapped exception and the suffix, joined by spaces
        items = [self.message, self.exc, self.suffix]
        return " ".join(s for s in (str(e) for e in items) if s not in ("", "None"))

    @classmethod
    def wrap(cls, err: XacroError) -> XacroException:
        new = cls(err.message)
        new.pos, new.frame, new.hint, new.notes, new.cause = err.pos, err.frame, err.hint, err.notes, err.cause
        return new


def _print_diagnostic(diagnostic: Diagnostic) -> None:
    if diagnostic.severity in ("message", "trace"):
        print(diagnostic.message, file=sys.stderr)
    else:
        print(diagnostic.render(), file=sys.stderr)


# -- minidom nodes that write themselves the way xacro 2.1.1 does ----------------------------------

class _Text(minidom.Text):
    __slots__ = ()

    def writexml(self, writer: Any, indent: str = "", addindent: str = "", newl: str = "") -> None:
        writer.write(escape(f"{indent}{self.data}{newl}"))


class _Element(minidom.Element):
    __slots__ = ()

    def writexml(self, writer: Any, indent: str = "", addindent: str = "", newl: str = "") -> None:
        writer.write(indent + "<" + self.tagName)
        attrs = self._get_attributes()
        for name in sorted(attrs.keys()):
            writer.write(f' {name}="{escape(attrs[name].value)}"')
        children = self.childNodes
        if not children:
            writer.write(f"/>{newl}")
            return
        if len(children) == 1 and children[0].nodeType == minidom.Node.TEXT_NODE:
            writer.write(f">{escape(children[0].data)}</{self.tagName}>{newl}")
            return
        writer.write(">" + newl)
        for node in children:
            if node.nodeType == minidom.Node.TEXT_NODE and (not node.data or node.data.isspace()):
                continue
            if node.nodeType == minidom.Node.TEXT_NODE and not isinstance(node, _Text):
                writer.write(escape(f"{indent + addindent}{node.data}{newl}"))
                continue
            node.writexml(writer, indent + addindent, addindent, newl)
        writer.write(f"{indent}</{self.tagName}>{newl}")


def _built_first(slot: Any) -> Any:
    """A property over one of minidom.Document's slots that builds a lazy document first."""
    def read(self: _LazyDocument) -> Any:
        if self._source is not None:
            self._build()
        return slot.__get__(self)

    def write(self: _LazyDocument, value: Any) -> None:
        slot.__set__(self, value)
    return property(read, write)


class _LazyDocument(minidom.Document):
    """process_file's result: a minidom document whose nodes are made only when the tree is
    looked at. Until then toxml()/toprettyxml() write our own tree, the same text without
    building a DOM (that took a fifth of PR2's time); anything else builds it first."""

    childNodes = _built_first(minidom.Document.__dict__["childNodes"])
    doctype = _built_first(minidom.Document.__dict__["doctype"])

    def __init__(self, source: Document) -> None:
        self._source: Document | None = source
        super().__init__()

    def _build(self) -> None:
        source, self._source = self._source, None
        if source is not None:
            _to_minidom(source, self)

    def writexml(self, writer: Any, indent: str = "", addindent: str = "", newl: str = "",
                 encoding: Any = None, standalone: Any = None) -> None:
        if self._source is not None and not indent and encoding is None and standalone is None:
            try:
                text = serialize(self._source, addindent, newl)
            except SerializeError:
                pass   # minidom says what it cannot write, in its words
            else:
                writer.write(text)
                return
        super().writexml(writer, indent, addindent, newl, encoding, standalone)


def _to_minidom(document: Document, target: minidom.Document | None = None) -> minidom.Document:
    doc = target or minidom.getDOMImplementation().createDocument(None, None, None)
    for node in document.children:
        converted = doc.appendChild(_convert(node, doc))
        if node.kind == DOCTYPE:
            doc.doctype = converted   # as minidom's parser sets it (appendChild does not)
    return doc


def _convert(node: Any, doc: minidom.Document) -> minidom.Node:
    kind = node.kind
    if kind == ELEMENT:
        element = _Element(node.tag)
        element.ownerDocument = doc
        for name, value in node.attrs.items():
            element.setAttribute(name, value)
        for child in node.children:
            element.appendChild(_convert(child, doc))
        return element
    if kind == TEXT or kind == MARKER:
        text = _Text()
        text.data = node.data
        text.ownerDocument = doc
        return text
    if kind == COMMENT:
        return doc.createComment(node.data)
    if kind == CDATA:
        return doc.createCDATASection(node.data)
    if kind == PI:
        return doc.createProcessingInstruction(node.target, node.data)
    if kind == DOCTYPE:
        doctype = minidom.getDOMImplementation().createDocumentType(node.name, node.public_id,
                                                                     node.system_id)
        doctype.internalSubset = node.internal_subset
        return doctype
    raise TypeError(f"cannot convert {node!r}")


def _from_minidom(node: minidom.Node) -> Any:
    """Our source node for a minidom node (used by process_doc on user documents)."""
    kind = node.nodeType
    if kind == minidom.Node.ELEMENT_NODE:
        attrs = {name: value for name, value in node.attributes.items()}
        return Element(node.tagName, attrs, [_from_minidom(c) for c in node.childNodes])
    if kind == minidom.Node.TEXT_NODE:
        return Text(node.data)
    if kind == minidom.Node.COMMENT_NODE:
        return Comment(node.data)
    if kind == minidom.Node.CDATA_SECTION_NODE:
        return CData(node.data)
    if kind == minidom.Node.PROCESSING_INSTRUCTION_NODE:
        return ProcessingInstruction(node.target, node.data)
    return None


# -- the reference's API -------------------------------------------------------------------------

def parse(inp: Any, filename: str | None = None) -> minidom.Document:
    """Parse a string, file object or (with inp=None) a file name into a minidom document.

    Its elements and texts write themselves the way the reference's patched minidom does.
    """
    try:
        if inp is None:
            with open(filename) as handle:   # type: ignore[arg-type]
                doc = minidom.parse(handle)
        elif isinstance(inp, str):
            doc = minidom.parseString(inp)
        elif hasattr(inp, "read"):
            doc = minidom.parse(inp)
        else:
            return inp
    except OSError as exc:
        raise XacroException(f"{exc.strerror}: {exc.filename}") from None
    _adopt_writers(doc)
    return doc


def _adopt_writers(node: minidom.Node) -> None:
    """Give a parsed document's elements and texts xacro's writers (same layout, no patching)."""
    stack = [node]
    while stack:
        current = stack.pop()
        if type(current) is minidom.Element:
            current.__class__ = _Element
        elif type(current) is minidom.Text:
            current.__class__ = _Text
        stack.extend(current.childNodes)


def _options(kwargs: Mapping[str, Any]) -> Options:
    return Options(verbosity=kwargs.get("verbosity", 1), root_dir=kwargs.get("root_dir"))


def process_doc(doc: minidom.Document, mappings: Mapping[str, Any] | None = None, **kwargs: Any) -> None:
    """Expand a minidom document in place (no banner, as in the reference)."""
    options = _options(kwargs)
    ctx = Context(options, mappings, PackageResolver({}, None, None), _print_diagnostic)
    ctx.filestack.append(None)
    children = [c for c in (_from_minidom(n) for n in doc.childNodes) if c is not None]
    roots = [c for c in children if isinstance(c, Element)]
    if not roots:
        raise XacroException("the document has no root element")
    source = Document(children, roots[0])
    try:
        expanded = Expander(ctx).expand_document(source)
    except XacroError as err:
        raise XacroException.wrap(err) from None
    for child in list(doc.childNodes):
        if child.nodeType != minidom.Node.DOCUMENT_TYPE_NODE:
            doc.removeChild(child)
    for node in expanded.children:
        if node.kind != DOCTYPE:
            doc.appendChild(_convert(node, doc))


def process_file(input_file_name: Any, **kwargs: Any) -> minidom.Document:
    """Expand a file and return the document (with the xacro banner), as the reference does."""
    try:
        # text_only: the document is only written out or copied into minidom nodes, never
        # handed out or changed itself (see _LazyDocument)
        result = expand_file(os.fspath(input_file_name), kwargs.get("mappings"),
                             root_dir=kwargs.get("root_dir"), on_warning=_print_diagnostic,
                             verbosity=kwargs.get("verbosity", 1), text_only=True)
        return _LazyDocument(result.document)
    except XacroError as err:
        raise XacroException.wrap(err) from None


def process(input_file_name: Any, just_deps: bool = False, xacro_ns: bool = True,
            verbosity: int = 1, mappings: Mapping[str, Any] | None = None) -> str:
    """The text the command line would print (the document, or with just_deps the dependencies)."""
    try:
        result = expand_file(os.fspath(input_file_name), mappings, on_warning=_print_diagnostic,
                             verbosity=verbosity, text_only=True)
        return " ".join(result.deps) if just_deps else result.text
    except XacroError as err:
        raise XacroException.wrap(err) from None
    except SerializeError as exc:
        raise XacroException(str(exc)) from None


def main() -> None:
    """The `xacro` command (exits with status 2 on errors, as the reference does)."""
    from xacrokit.cli import xacro_main
    code = xacro_main()
    if code:
        sys.exit(code)
