"""XML loading with expat, building the same node structure minidom builds (as xacro 2.1.1 sees it).

expat is the parser behind minidom, so entity handling, attribute-value normalisation, CDATA
sections, text-node boundaries and error wording match the reference by construction; it also
reports the line and column of every element. External entities are never fetched.
"""

from __future__ import annotations

import os
import pyexpat as expat   # xml.parsers.expat re-exports it; its packages cost start-up

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any

from .dom import (CDATA, ELEMENT, TEXT, Blank, CData, Comment, Doctype, Document, Element,
                  ProcessingInstruction, Text)
from .errors import fail
from .memo import WeighedMemo
from .source import Frame, Pos, SourceFile

_FIRST_BUFFER = 16 * 1024   # minidom reads files in chunks of this many characters
XACRO_NS_HINT = 'declare the xacro namespace on the root element: xmlns:xacro="http://www.ros.org/wiki/xacro"'


def read_source(path: str, display: str | None = None, record: Any = None,
                size: int | None = None) -> SourceFile:
    """Read a file as the reference does (text mode, UTF-8), keeping the path as given.

    `record` (a cache.Record) is told the bytes read, for the compile cache. `size`: see read_bytes.
    """
    return decoded(read_recorded(path, record, size), display or path)


def read_recorded(path: str, record: Any = None, size: int | None = None) -> bytes:
    """read_bytes, telling `record` (a cache.Record, if given) the bytes read."""
    raw = read_bytes(path, size)
    if record is not None:
        record.read(path, raw)
    return raw


def decoded(raw: bytes, name: str) -> SourceFile:
    """A file's bytes as the reference reads them (text mode, UTF-8), named `name`."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        source = SourceFile(name, raw.decode("utf-8", "replace"))
        fail(f"file is not valid UTF-8 ({exc.reason} at byte {exc.start})", Pos(source, line, 1))
    # Text mode in the reference turns \r\n and lone \r into \n before the parser sees them.
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    return SourceFile(name, text)


_READ_FLAGS = os.O_RDONLY | getattr(os, "O_BINARY", 0) | getattr(os, "O_CLOEXEC", 0)


def read_bytes(path: str, size: int | None = None) -> bytes:
    """A file's whole content, read with os-level calls (an io object per file costs more than
    reading a small file does). Errors are the OSErrors open() and read() raise.

    `size` is the file's size from a stat just made, if the caller has one: reading exactly
    that many bytes then ends the read without asking for more (a file that grew meanwhile
    gives more, and is read on to its end). Without it the file is read until a read gives
    nothing: a second read costs less than an fstat and its stat_result (the top file of a
    run, which is not stat'ed before)."""
    fd = os.open(path, _READ_FLAGS)
    try:
        data = os.read(fd, size + 1 if size else 1 << 16)   # a regular file: all of it at once
        if len(data) == size or not data:
            return data
        chunks = [data]
        while True:   # the file grew meanwhile, or it is not a regular file (a pipe)
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                return data if len(chunks) == 1 else b"".join(chunks)
            chunks.append(chunk)
    finally:
        os.close(fd)


def parse_source(source: SourceFile, stack: Frame | None = None) -> Document:
    """Parse a source file into a Document; XML errors are reported at that file's line and column."""
    builder = _Builder(source)
    parser = builder.parser
    try:
        parser.Parse(source.text, True)
    except expat.ExpatError as exc:
        _fail_xml(source, exc, stack)
    finally:
        builder.release()
    # the root is the document's one top-level element (expat refuses a second)
    root = next((node for node in builder.top if node.kind == ELEMENT), None)
    if root is None:
        fail("XML parsing error: no element found", Pos(source, 1, 1), stack=stack)
    doctype = builder.doctype
    if doctype is not None and builder.has_subset and _root_in_first_buffer(source, root):
        doctype.internal_subset = _internal_subset(source.text)
    return Document(builder.top, root, source)


def parse_file(path: str, display: str | None = None, stack: Frame | None = None,
               record: Any = None, size: int | None = None) -> Document:
    """parse_shared of a file (read_source's arguments); a file read again with the same
    bytes gets its tree back without being decoded and compared as text."""
    raw = read_recorded(path, record, size)
    name = display or path
    known = _parsed.get(name)
    if known is not None and known[0] == raw:
        return known[2]
    return parse_shared(decoded(raw, name), stack, raw)


# Trees of parsed files, shared by the expansions of this process (a memo of a pure function,
# like the compiled expressions): the expander never changes a source tree, so a file read
# again with the same name and text has the same tree. Files are still read every time, so a
# changed file is parsed anew. One entry per name: (bytes, text, tree). The budget is in
# characters of source (PR2's 53 files have 160,000); a tree takes ~9 bytes per character, so
# the two generations hold at most ~36 MB, and a file is kept only if a run of it needed that
# much anyway.
PARSED_BUDGET = 2 * 1024 * 1024
_parsed = WeighedMemo(PARSED_BUDGET)


def read_known(path: str, display: str | None = None, record: Any = None) -> SourceFile:
    """read_source of a file to be parsed by parse_shared (the top file of a run): when its
    bytes are those of the tree kept for its name, that tree's own SourceFile, which
    parse_shared then matches at once (a big top file is neither decoded nor compared as
    text again)."""
    raw = read_recorded(path, record)
    name = display or path
    known = _parsed.get(name)
    if known is not None and known[0] == raw:
        return known[2].source
    source = decoded(raw, name)
    if known is not None and known[1] == source.text:   # kept from a text: now from these bytes
        _parsed.put(name, (raw, known[1], known[2]), len(source.text))
        return known[2].source
    return source


def parse_shared(source: SourceFile, stack: Frame | None = None, raw: bytes | None = None) -> Document:
    """parse_source, reusing the tree of an earlier parse of the same name and text (`raw`:
    the bytes the text was read from, kept for parse_file's comparison).

    Only for readers that never change the tree (the expander); a tree from parse_source
    belongs to its caller alone.
    """
    known = _parsed.get(source.path)   # (bytes or None, text, tree): one per name
    if known is not None and known[1] == source.text:
        if raw is not None and known[0] != raw:
            _parsed.put(source.path, (raw, known[1], known[2]), len(source.text))
        return known[2]
    document = parse_source(source, stack)
    _parsed.put(source.path, (raw, source.text, document), len(source.text))
    return document


def _fail_xml(source: SourceFile, exc: expat.ExpatError, stack: Frame | None) -> None:
    reason = expat.ErrorString(exc.code)
    hint = None
    if exc.code == expat.errors.codes[expat.errors.XML_ERROR_UNBOUND_PREFIX]:
        hint = XACRO_NS_HINT
    elif exc.code == expat.errors.codes[expat.errors.XML_ERROR_TAG_MISMATCH]:
        hint = "every element must be closed by a tag with the same name, in the reverse order of opening"
    fail(f"XML parsing error: {reason}", Pos(source, exc.lineno, exc.offset + 1),
         stack=stack, hint=hint, cause=exc)


def _qualified(name: str) -> str:
    """expat reports 'uri local prefix' triplets; minidom rebuilds the qualified name from them."""
    if " " not in name:
        return name
    parts = name.split(" ")
    if len(parts) == 3:
        return f"{parts[2]}:{parts[1]}"
    return parts[1]


class _Builder:
    """Expat callbacks that mirror xml.dom.expatbuilder's namespace-aware builder."""

    def __init__(self, source: SourceFile) -> None:
        self.source = source
        self.top: list = []          # document-level nodes
        self.doctype: Doctype | None = None
        self.has_subset = False
        parser = expat.ParserCreate(namespace_separator=" ")
        parser.namespace_prefixes = True
        parser.buffer_text = True
        parser.ordered_attributes = False   # a dict, in document order, made by expat's module in C
        parser.specified_attributes = True
        self.parser = parser
        self._install(parser)

    def _install(self, parser: expat.XMLParserType) -> None:
        source = self.source
        stack: list[list] = [self.top]
        pending_ns: list[tuple[str | None, str | None]] = []
        cdata = [False, False]   # inside a CDATA section, and whether it already has a node
        qualified: dict[str, str] = {}
        spaces: dict[str, Text] = {}   # indentation text -> its shared node
        new_element, new_pos = Element.__new__, Pos.__new__

        def start(name: str, attributes: dict[str, str]) -> None:
            attrs = attributes
            for key in attributes:
                if " " in key:   # a prefixed name, as expat's 'uri local prefix': rebuilt, in order
                    attrs = {(k if " " not in k else _qualified(k)): v for k, v in attributes.items()}
                    break
            if pending_ns:   # the namespace declarations come first, as in minidom
                declared = {("xmlns:" + prefix if prefix else "xmlns"): uri or ""
                            for prefix, uri in pending_ns}
                pending_ns.clear()
                declared.update(attrs)
                attrs = declared
            if " " in name:   # expat's 'uri local prefix' (the same string object each time)
                name = qualified.get(name) or qualified.setdefault(name, _qualified(name))
            # made without calling Element's and Pos's __init__ (a call into Python each):
            # the same slots, set here, for every element of every file parsed
            pos = new_pos(Pos)
            pos.file = source
            pos.line = parser.CurrentLineNumber
            pos.col = parser.CurrentColumnNumber + 1
            pos.end = None
            element = new_element(Element)
            element.tag = name
            element.attrs = attrs
            element.children = children = []
            element.pos = pos
            element.frame = element.static = element.read = None
            element.build = 0   # a source element: the expander may compile its subtree (subtree.py)
            stack[-1].append(element)
            stack.append(children)

        def end(name: str) -> None:
            stack.pop()

        def namespace(prefix: str | None, uri: str | None) -> None:
            pending_ns.append((prefix, uri))

        def characters(data: str) -> None:
            children = stack[-1]
            # the position is inlined (not self._here()): this runs for every text node
            if cdata[0]:
                if cdata[1] and children[-1].kind == CDATA:
                    children[-1].data += data
                    return
                children.append(CData(data, self._here()))
                cdata[1] = True
            elif children and children[-1].kind == TEXT:
                last = children[-1]
                here = Pos(source, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1)
                if last.pos is None:   # a shared indentation node is never changed in place
                    children[-1] = Text(last.data + data, here)
                else:
                    last.data += data
                    last.pos = here
            elif data.isspace():
                # indentation: one node per distinct run of whitespace, shared, without a
                # position (only a text that is evaluated can fail, and nothing changes it)
                node = spaces.get(data)
                if node is None:
                    node = spaces[data] = Blank(data)
                children.append(node)
            else:
                children.append(Text(data, Pos(source, parser.CurrentLineNumber,
                                               parser.CurrentColumnNumber + 1)))

        def comment(data: str) -> None:
            stack[-1].append(Comment(data, self._here()))

        def instruction(target: str, data: str) -> None:
            stack[-1].append(ProcessingInstruction(target, data, self._here()))

        def start_cdata() -> None:
            cdata[0], cdata[1] = True, False

        def end_cdata() -> None:
            cdata[0], cdata[1] = False, False

        def start_doctype(name: str, system_id: str | None, public_id: str | None,
                          has_internal_subset: int) -> None:
            self.doctype = Doctype(name, public_id, system_id, self._here())
            self.top.append(self.doctype)
            if has_internal_subset:
                # minidom records neither comments nor PIs of the internal subset.
                self.has_subset = True
                parser.CommentHandler = None
                parser.ProcessingInstructionHandler = None

        def end_doctype() -> None:
            parser.CommentHandler = comment
            parser.ProcessingInstructionHandler = instruction

        def external_entity(context: str, base: str, system_id: str, public_id: str) -> int:
            return 1   # never fetch external entities (as minidom: silently skipped)

        self.handlers = {
            "StartElementHandler": start, "EndElementHandler": end,
            "StartNamespaceDeclHandler": namespace, "CharacterDataHandler": characters,
            "CommentHandler": comment, "ProcessingInstructionHandler": instruction,
            "StartCdataSectionHandler": start_cdata, "EndCdataSectionHandler": end_cdata,
            "StartDoctypeDeclHandler": start_doctype, "EndDoctypeDeclHandler": end_doctype,
            "ExternalEntityRefHandler": external_entity,
        }
        for handler, function in self.handlers.items():
            setattr(parser, handler, function)

    def release(self) -> None:
        """Drop the handlers: they refer to the parser (a reference cycle, holding the tree and
        expat's buffers until the cyclic collector runs, and it is paused while we expand)."""
        for handler in self.handlers:
            setattr(self.parser, handler, None)
        self.handlers.clear()

    def _here(self) -> Pos:
        return Pos(self.source, self.parser.CurrentLineNumber, self.parser.CurrentColumnNumber + 1)


def _root_in_first_buffer(source: SourceFile, root: Element) -> bool:
    """minidom keeps the internal subset only if the root's start tag is in its first 16 KiB read."""
    from .locate import tag_end
    start = source.offset(root.pos.line, root.pos.col) if root.pos else 0
    return tag_end(source.text, start) < _FIRST_BUFFER


class _SubsetDone(Exception):
    pass


def _internal_subset(text: str) -> str | None:
    """The raw text of the DOCTYPE's internal subset, as minidom's extractor records it."""
    parser = expat.ParserCreate()
    parser.buffer_text = True
    parser.ordered_attributes = True
    parser.specified_attributes = True
    pieces: list[str] = []

    def start_doctype(name: str, system_id: str | None, public_id: str | None, has_subset: int) -> None:
        if not has_subset:
            raise _SubsetDone()
        parser.DefaultHandler = pieces.append

    def end_doctype() -> None:
        raise _SubsetDone()

    def start(name: str, attrs: list[str]) -> None:
        raise _SubsetDone()

    parser.StartDoctypeDeclHandler = start_doctype
    parser.EndDoctypeDeclHandler = end_doctype
    parser.StartElementHandler = start
    try:
        parser.Parse(text[:_FIRST_BUFFER], True)
    except (_SubsetDone, expat.ExpatError):
        pass
    return "".join(pieces).replace("\r\n", "\n").replace("\r", "\n")
