"""Unit tests for xacrokit.loader: expat-built trees with minidom's node structure and positions."""

from __future__ import annotations

from pathlib import Path

import pytest

from xacrokit.dom import CDATA, COMMENT, DOCTYPE, ELEMENT, PI, TEXT, Document, Element
from xacrokit.errors import XacroError
from xacrokit.loader import (XACRO_NS_HINT, parse_file, parse_shared, parse_source, read_known,
                             read_source)
from xacrokit.source import SourceFile

XACRO_NS = "http://www.ros.org/wiki/xacro"


def parse(text: str, path: str = "robot.xacro") -> Document:
    """Parse `text` as a file called `path`."""
    return parse_source(SourceFile(path, text))


def kinds(nodes: list) -> list[tuple[int, str]]:
    """(kind, data or tag) of each node."""
    return [(n.kind, n.tag if n.kind == ELEMENT else getattr(n, "data", "")) for n in nodes]


# -- structure and positions -------------------------------------------------------------------

def test_root_and_children() -> None:
    """The document's root is its element; children keep the whitespace text between them."""
    document = parse("<robot>\n  <link/>\n</robot>")
    assert document.root.tag == "robot"
    assert kinds(document.root.children) == [(TEXT, "\n  "), (ELEMENT, "link"), (TEXT, "\n")]


def test_element_positions_are_one_based() -> None:
    """Each element knows the 1-based line and column of its '<'."""
    document = parse("<robot>\n  <link/>\n\t<joint>\n    <x/></joint></robot>")
    robot = document.root
    link, joint = robot.elements()
    (x,) = joint.elements()
    assert (robot.pos.line, robot.pos.col) == (1, 1)
    assert (link.pos.line, link.pos.col) == (2, 3)
    assert (joint.pos.line, joint.pos.col) == (3, 2)
    assert (x.pos.line, x.pos.col) == (4, 5)
    assert str(link.pos) == "robot.xacro:2:3"


def test_a_parsed_element_has_every_slot_an_element_made_by_hand_has() -> None:
    """The loader fills the slots of its elements and their positions itself (no __init__
    call): each one is set, to what the constructors give, except `build` (0: a source element)."""
    from xacrokit.source import Pos
    document = parse('<robot name="r">\n  <link name="a"/>\n</robot>', "robot.xacro")
    link = document.root.elements()[0]
    made = Element("link", {"name": "a"}, [], Pos(document.source, 2, 3))
    for slot in Element.__slots__:
        expected = getattr(made, slot)
        if slot == "build":
            expected = 0
        if slot == "pos":
            assert [getattr(link.pos, s) for s in Pos.__slots__] == [getattr(expected, s) for s in Pos.__slots__]
        else:
            assert getattr(link, slot) == expected, slot


def test_positions_refer_to_the_source_file() -> None:
    """Positions carry the SourceFile, so excerpts can quote the line."""
    source = SourceFile("r.xacro", "<r>\n  <a/>\n</r>")
    document = parse_source(source)
    element = document.root.elements()[0]
    assert element.pos.file is source
    assert source.line_text(element.pos.line) == "  <a/>"
    assert document.source is source


def test_text_split_by_comment_gives_separate_nodes() -> None:
    """A comment splits text into two text nodes."""
    document = parse("<r>before<!-- c -->after</r>")
    assert kinds(document.root.children) == [(TEXT, "before"), (COMMENT, " c "), (TEXT, "after")]


def test_text_split_by_cdata_gives_separate_nodes() -> None:
    """A CDATA section is its own node between two text nodes."""
    document = parse("<r>a<![CDATA[<raw> & ]]>b</r>")
    assert kinds(document.root.children) == [(TEXT, "a"), (CDATA, "<raw> & "), (TEXT, "b")]


def test_adjacent_cdata_sections_stay_separate() -> None:
    """Two CDATA sections in a row are two nodes."""
    document = parse("<r><![CDATA[x]]><![CDATA[y]]></r>")
    assert kinds(document.root.children) == [(CDATA, "x"), (CDATA, "y")]


def test_entity_and_char_references_merge_into_text() -> None:
    """Predefined entities and character references become part of one text node."""
    document = parse("<r>a &amp; b &lt;&#65;&#x42;&gt; c</r>")
    assert kinds(document.root.children) == [(TEXT, "a & b <AB> c")]


def test_long_text_is_one_node() -> None:
    """Text longer than expat's buffer is still a single node."""
    data = "x" * 100_000
    document = parse(f"<r>{data}</r>")
    assert kinds(document.root.children) == [(TEXT, data)]


def test_top_level_nodes_kept_in_order() -> None:
    """PIs and comments before and after the root are document children."""
    document = parse("<?pi data?>\n<!--top-->\n<r/>\n<!--after-->")
    top = document.children
    assert [n.kind for n in top] == [PI, COMMENT, ELEMENT, COMMENT]
    assert (top[0].target, top[0].data) == ("pi", "data")
    assert top[2] is document.root


def test_no_whitespace_text_at_top_level() -> None:
    """Whitespace outside the root element is not a node (as in minidom)."""
    document = parse("\n\n<r/>\n\n")
    assert [n.kind for n in document.children] == [ELEMENT]


# -- names and attributes --------------------------------------------------------------------

def test_qualified_names_reconstructed() -> None:
    """Prefixed element and attribute names keep their prefix; default-namespace ones don't get one."""
    document = parse(f'<robot xmlns="urn:default" xmlns:xacro="{XACRO_NS}" xmlns:z="urn:z">'
                     '<xacro:property z:flag="1" name="a" value="2"/><plain/></robot>')
    prop, plain = document.root.elements()
    assert prop.tag == "xacro:property"
    assert list(prop.attrs) == ["z:flag", "name", "value"]
    assert plain.tag == "plain"


def test_xmlns_declarations_first_in_declaration_order() -> None:
    """Namespace declarations come first as attributes, in the order written, then the others."""
    document = parse(f'<r b="1" xmlns:xacro="{XACRO_NS}" a="2" xmlns="urn:d" xmlns:z="urn:z"/>')
    assert list(document.root.attrs.items()) == [
        ("xmlns:xacro", XACRO_NS), ("xmlns", "urn:d"), ("xmlns:z", "urn:z"), ("b", "1"), ("a", "2")]


def test_attributes_in_document_order() -> None:
    """Ordinary attributes keep their written order."""
    document = parse('<r z="1" a="2" m="3"/>')
    assert list(document.root.attrs) == ["z", "a", "m"]


@pytest.mark.parametrize("raw, value", [
    ("a\nb", "a b"),              # literal newline -> space
    ("a\tb", "a b"),              # literal tab -> space
    ("a&#10;b", "a\nb"),          # character references are kept
    ("a&#9;b", "a\tb"),
    ("&lt;&amp;&quot;", '<&"'),
    ("  lead  ", "  lead  "),     # CDATA attributes are not trimmed
])
def test_attribute_value_normalisation(raw: str, value: str) -> None:
    """XML attribute-value normalisation, as expat (and so minidom) does it."""
    assert parse(f'<r v="{raw}"/>').root.attrs["v"] == value


def test_single_quoted_attribute() -> None:
    """Single-quoted values may contain double quotes."""
    assert parse("<r v='say \"x\"'/>").root.attrs["v"] == 'say "x"'


# -- doctype and entities ---------------------------------------------------------------------

def test_internal_subset_captured_and_entities_expanded() -> None:
    """The DOCTYPE's internal subset is kept verbatim and its entities are expanded in text."""
    document = parse('<!DOCTYPE r [<!ENTITY e "value">]>\n<r>&e;</r>')
    doctype = document.children[0]
    assert doctype.kind == DOCTYPE
    assert doctype.name == "r"
    assert doctype.internal_subset == '<!ENTITY e "value">'
    assert kinds(document.root.children) == [(TEXT, "value")]


def test_comments_inside_subset_are_not_nodes() -> None:
    """A comment inside the internal subset is part of the subset text, not a document node."""
    document = parse('<!DOCTYPE r [\n<!-- inside -->\n]>\n<!-- outside --><r/>')
    assert [n.kind for n in document.children] == [DOCTYPE, COMMENT, ELEMENT]
    assert document.children[0].internal_subset == "\n<!-- inside -->\n"
    assert document.children[1].data == " outside "


def test_doctype_ids() -> None:
    """PUBLIC and SYSTEM ids are recorded; no subset means None."""
    doctype = parse('<!DOCTYPE r PUBLIC "-//X//EN" "r.dtd">\n<r/>').children[0]
    assert (doctype.public_id, doctype.system_id, doctype.internal_subset) == ("-//X//EN", "r.dtd", None)


def test_external_entities_are_not_fetched(tmp_path: Path) -> None:
    """A SYSTEM entity is skipped: its file's content never appears."""
    (tmp_path / "secret.txt").write_text("SECRET")
    robot = tmp_path / "robot.xml"
    robot.write_text('<!DOCTYPE r [<!ENTITY e SYSTEM "secret.txt">]>\n<r>a&e;b</r>')
    document = parse_file(str(robot))
    assert kinds(document.root.children) == [(TEXT, "ab")]


# -- reading files ---------------------------------------------------------------------------

def test_read_source_normalises_line_ends(tmp_path: Path) -> None:
    """\\r\\n and lone \\r become \\n, as text-mode reading does."""
    path = tmp_path / "r.xml"
    path.write_bytes(b'<r a="1\r\n2">\r\nx\ry\r\n</r>')
    source = read_source(str(path))
    assert source.text == '<r a="1\n2">\nx\ny\n</r>'
    document = parse_source(source)
    assert document.root.attrs["a"] == "1 2"
    assert kinds(document.root.children) == [(TEXT, "\nx\ny\n")]


def test_read_source_keeps_display_path(tmp_path: Path) -> None:
    """The path shown in messages is the one given as `display`, or the path itself."""
    path = tmp_path / "r.xml"
    path.write_text("<r/>")
    assert read_source(str(path), "shown.xacro").path == "shown.xacro"
    assert read_source(str(path)).path == str(path)
    assert parse_file(str(path), "shown.xacro").root.pos.path == "shown.xacro"


def test_utf8_text(tmp_path: Path) -> None:
    """Non-ASCII UTF-8 is decoded."""
    path = tmp_path / "r.xml"
    path.write_bytes('<r n="ü">ωx</r>'.encode())
    document = parse_file(str(path))
    assert document.root.attrs["n"] == "ü"
    assert document.root.children[0].data == "ωx"


def test_non_utf8_file_is_an_error(tmp_path: Path) -> None:
    """Bytes that are not UTF-8 are reported with the line they are on."""
    path = tmp_path / "bad.xml"
    path.write_bytes(b"<r>\n<a>\xff</a>\n</r>")
    with pytest.raises(XacroError) as info:
        read_source(str(path), "bad.xacro")
    err = info.value
    assert "not valid UTF-8" in err.message
    assert "byte 7" in err.message
    assert (err.file, err.line) == ("bad.xacro", 2)


def test_missing_file_raises_os_error(tmp_path: Path) -> None:
    """A missing file is an OSError for the caller to report."""
    with pytest.raises(OSError):
        read_source(str(tmp_path / "missing.xml"))


# -- XML errors ------------------------------------------------------------------------------

def test_unbound_prefix_error() -> None:
    """A xacro tag without the namespace declaration: located, with a hint about xmlns:xacro."""
    with pytest.raises(XacroError) as info:
        parse("<robot>\n  <xacro:property name='a' value='1'/>\n</robot>")
    err = info.value
    assert "unbound prefix" in err.message
    assert (err.file, err.line, err.column) == ("robot.xacro", 2, 3)
    assert err.hint == XACRO_NS_HINT
    assert 'xmlns:xacro="http://www.ros.org/wiki/xacro"' in err.hint


def test_mismatched_tag_error_position() -> None:
    """A wrong closing tag is reported where expat detects it (the name after '</')."""
    with pytest.raises(XacroError) as info:
        parse("<a>\n  <b>\n  </a>")
    err = info.value
    assert "mismatched tag" in err.message
    assert (err.line, err.column) == (3, 5)
    assert "closed" in (err.hint or "")


@pytest.mark.parametrize("text, reason, line, column", [
    ("", "no element found", 1, 1),
    ("<a/><b/>", "junk after document element", 1, 5),
    ('<a x="1" x="2"/>', "duplicate attribute", 1, 10),
    ("<a>&nope;</a>", "undefined entity", 1, 4),
])
def test_xml_errors_are_located(text: str, reason: str, line: int, column: int) -> None:
    """expat's message and 1-based position (its 0-based column + 1)."""
    with pytest.raises(XacroError) as info:
        parse(text)
    assert info.value.message == f"XML parsing error: {reason}"
    assert (info.value.line, info.value.column) == (line, column)


def test_whitespace_only_document_has_no_element() -> None:
    """A file without any element is an error."""
    with pytest.raises(XacroError, match="no element found"):
        parse("  \n ")


def test_parse_error_keeps_the_include_stack() -> None:
    """The stack given to parse_source is attached to its errors."""
    from xacrokit.source import Frame, Pos
    outer = SourceFile("main.xacro", "<r/>")
    frame = Frame("include", "part.xacro", Pos(outer, 1, 1), None, None)
    with pytest.raises(XacroError) as info:
        parse_source(SourceFile("part.xacro", "<a>"), frame)
    assert info.value.frame is frame


def test_elements_are_plain_element_objects() -> None:
    """The builder makes dom.Element objects with dict attributes and list children."""
    root = parse('<r a="1"><c/></r>').root
    assert isinstance(root, Element)
    assert isinstance(root.attrs, dict) and isinstance(root.children, list)


def test_internal_subset_dropped_when_root_starts_after_16k() -> None:
    """A root element that starts after 16384 characters leaves the subset unrecorded (None)."""
    text = '<!DOCTYPE r [<!ENTITY e "v">]>\n<!--' + "x" * 20000 + "-->\n<r>&e;</r>\n"
    document = parse(text)
    assert document.children[0].internal_subset is None
    assert kinds(document.root.children) == [(TEXT, "v")]


def test_internal_subset_kept_when_root_starts_early() -> None:
    """With the root element inside the first 16 KiB, the subset is recorded."""
    text = '<!DOCTYPE r [<!ENTITY e "v">]>\n<!--' + "x" * 1000 + "-->\n<r>&e;</r>\n"
    assert parse(text).children[0].internal_subset == '<!ENTITY e "v">'


def test_equal_indentation_shares_one_node_without_a_position() -> None:
    """Whitespace-only text with the same text is one shared node with no position (memory:
    nothing ever points at it or changes it); other text keeps where it ends."""
    root = parse("<r>\n  <a/>\n  <b/>\n  <c>x\n  </c>\n</r>").root
    spaces = [c for c in root.children if c.kind == TEXT]
    assert [t.data for t in spaces] == ["\n  ", "\n  ", "\n  ", "\n"]
    assert spaces[0] is spaces[1] is spaces[2]   # one shared node per distinct run
    assert all(t.pos is None for t in spaces)
    text = root.elements()[2].children[0]
    assert text.data == "x\n  " and (text.pos.line, text.pos.col) == (5, 3)


def test_text_merged_after_whitespace_gets_the_position_of_its_end() -> None:
    """expat may hand one text in pieces (here around an entity); the merged node is placed
    where the whole text ends, even when its first piece was only whitespace."""
    text = parse("<r>  &amp;${x}</r>").root.children[0]
    assert text.data == "  &${x}" and (text.pos.line, text.pos.col) == (1, 15)


def test_text_merged_into_shared_indentation_leaves_the_shared_node_alone() -> None:
    """expat may hand a text in pieces; when the first piece was shared indentation, the
    merged text is a node of its own and the other places keep their indentation."""
    root = parse("<r>\n  <a/>\n  &amp;x<b/>\n  <c/></r>").root
    texts = [c for c in root.children if c.kind == TEXT]
    assert [t.data for t in texts] == ["\n  ", "\n  &x", "\n  "]
    assert texts[0] is texts[2] and texts[1] is not texts[0]


# -- trees shared between expansions -------------------------------------------------------------

def unique_text(tag: str) -> str:
    """A document no other test parses (the shared trees live as long as the process)."""
    import uuid
    return f'<{tag} id="{uuid.uuid4().hex}"><c/></{tag}>'


def test_the_same_name_and_text_give_the_same_tree() -> None:
    text = unique_text("r")
    first = parse_shared(SourceFile("robot.xacro", text))
    again = parse_shared(SourceFile("robot.xacro", "".join(list(text))))   # equal, not identical
    assert again is first


def test_changed_text_is_parsed_again() -> None:
    text = unique_text("r")
    first = parse_shared(SourceFile("robot.xacro", text))
    changed = parse_shared(SourceFile("robot.xacro", text.replace("<c/>", "<d/>")))
    assert changed is not first
    assert [e.tag for e in changed.root.elements()] == ["d"]
    assert [e.tag for e in first.root.elements()] == ["c"]


def test_another_name_gets_its_own_tree() -> None:
    """Positions name the file as given, so the same text under another name is another tree."""
    text = unique_text("r")
    first = parse_shared(SourceFile("a.xacro", text))
    other = parse_shared(SourceFile("b.xacro", text))
    assert other is not first
    assert other.root.pos.path == "b.xacro" and first.root.pos.path == "a.xacro"


def test_a_file_that_failed_to_parse_is_parsed_again() -> None:
    """Errors are not remembered: the second attempt fails the same way, with its own stack."""
    from xacrokit.source import Frame, Pos
    bad = SourceFile("part.xacro", unique_text("a")[:-4])
    with pytest.raises(XacroError):
        parse_shared(bad)
    frame = Frame("include", "part.xacro", Pos(SourceFile("main.xacro", "<r/>"), 1, 1), None, None)
    with pytest.raises(XacroError) as info:
        parse_shared(bad, frame)
    assert info.value.frame is frame


def test_parse_file_shares_trees_and_reads_the_file_every_time(tmp_path: Path) -> None:
    path = tmp_path / "robot.xacro"
    path.write_text(unique_text("r"))
    first = parse_file(str(path))
    assert parse_file(str(path)) is first
    path.write_text(unique_text("r"))
    assert parse_file(str(path)) is not first


def test_a_file_read_again_with_the_same_bytes_is_not_decoded_again(tmp_path: Path,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    from xacrokit import loader
    path = tmp_path / "robot.xacro"
    text = unique_text("r").replace("><c/>", ">\n<c/>\n")
    path.write_bytes(text.encode())
    decoded: list[str] = []
    real = loader.decoded
    monkeypatch.setattr(loader, "decoded", lambda raw, name: decoded.append(name) or real(raw, name))
    first = parse_file(str(path))
    assert parse_file(str(path)) is first and decoded == [str(path)]
    # other bytes, the same text (line ends are read as \n): decoded, and the same tree
    path.write_bytes(text.replace("\n", "\r\n").encode())
    assert parse_file(str(path)) is first and len(decoded) == 2
    assert parse_file(str(path)) is first and len(decoded) == 2
    # shown under another name: its own tree (positions name the file as shown)
    other = parse_file(str(path), "shown.xacro")
    assert other is not first and other.root.pos.path == "shown.xacro"


def test_a_top_file_read_again_with_the_same_bytes_gives_its_trees_source(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """read_known (the top file of a run): once the kept tree is known to come from these
    bytes, its own SourceFile comes back undecoded, and parse_shared finds the tree with it."""
    from xacrokit import loader
    path = tmp_path / "robot.xacro"
    path.write_bytes(unique_text("r").encode())
    decoded: list[str] = []
    real = loader.decoded
    monkeypatch.setattr(loader, "decoded", lambda raw, name: decoded.append(name) or real(raw, name))
    source = read_known(str(path), "robot.xacro")
    tree = parse_shared(source)   # kept from a text (no bytes yet)
    again = read_known(str(path), "robot.xacro")   # decoded once more: the text is the tree's
    assert again is tree.source and len(decoded) == 2
    for _ in range(2):   # from now on not decoded
        assert read_known(str(path), "robot.xacro") is tree.source and parse_shared(tree.source) is tree
    assert len(decoded) == 2
    path.write_bytes(unique_text("r").encode())   # changed: decoded, and a new tree
    changed = read_known(str(path), "robot.xacro")
    assert changed is not tree.source and changed.text == path.read_text() and len(decoded) == 3
    assert parse_shared(changed) is not tree


def test_a_top_file_shares_the_tree_an_include_of_the_same_name_made(tmp_path: Path) -> None:
    path = tmp_path / "robot.xacro"
    path.write_text(unique_text("r"))
    included = parse_file(str(path), "robot.xacro")
    assert read_known(str(path), "robot.xacro") is included.source
    assert read_known(str(path), "other.xacro") is not included.source


def test_parse_source_always_makes_a_new_tree() -> None:
    """A tree from parse_source belongs to its caller alone, who may change it."""
    source = SourceFile("robot.xacro", unique_text("r"))
    assert parse_source(source) is not parse_source(source)


# -- reading files ------------------------------------------------------------------------------

@pytest.mark.parametrize("content", [b"", b"<r/>", b"z" * (1 << 16), b"x" * 200_000, "é\u00e9".encode()])
def test_read_bytes_gives_the_whole_file(tmp_path: Path, content: bytes) -> None:
    from xacrokit.loader import read_bytes
    path = tmp_path / "f.xacro"
    path.write_bytes(content)
    assert read_bytes(str(path)) == content


def test_read_bytes_reads_a_pipe_to_its_end(tmp_path: Path) -> None:
    """Not a regular file (its size says 0): read until the writer closes it."""
    import os
    import threading
    from xacrokit.loader import read_bytes
    if not hasattr(os, "mkfifo"):
        pytest.skip("no named pipes here")
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    payload = b"<r>" + b"y" * 300_000 + b"</r>"

    def write() -> None:
        with open(fifo, "wb") as handle:
            handle.write(payload)
    writer = threading.Thread(target=write)
    writer.start()
    assert read_bytes(str(fifo)) == payload
    writer.join()


@pytest.mark.parametrize("make, error", [(lambda p: p.mkdir(), IsADirectoryError),
                                         (lambda p: None, FileNotFoundError)])
def test_read_bytes_raises_what_open_raises(tmp_path: Path, make: object, error: type) -> None:
    from xacrokit.loader import read_bytes
    path = tmp_path / "thing"
    make(path)   # type: ignore[operator]
    with pytest.raises(error) as info:
        read_bytes(str(path))
    with pytest.raises(error) as expected:
        open(path, "rb").read()
    assert info.value.strerror == expected.value.strerror


@pytest.mark.parametrize("told", [0, 3, 10, 20, 500])
def test_read_bytes_with_a_stale_size_still_gives_the_whole_file(tmp_path: Path, told: int) -> None:
    """The size from an earlier stat may be out of date (the file grew or shrank since)."""
    from xacrokit.loader import read_bytes
    path = tmp_path / "f.xacro"
    content = b"<robot name='r'/>\n"   # 18 bytes
    path.write_bytes(content)
    assert read_bytes(str(path), told) == content


def test_indentation_is_one_shared_blank_node_per_distinct_run() -> None:
    from xacrokit.dom import Blank
    document = parse_source(SourceFile("r.xacro", "<r>\n  <a/>\n  <b/>\n  <c>x</c>\n</r>"))
    spaces = [c for c in document.root.children if c.kind != 1]
    assert all(type(c) is Blank for c in spaces)
    assert spaces[0] is spaces[1] is spaces[2] and spaces[3].data == "\n"
    assert type(document.root.elements()[2].children[0]) is not Blank   # text with content
