"""Static subtrees (dom.StaticTree): the expander's note on them, sharing them into a text-only
run's document, and the serializer reusing their text; every way must print the same."""

from __future__ import annotations

from typing import Any

import pytest

from xacrokit import loader, subtree
from xacrokit.api import expand_string, process_string
from xacrokit.dom import ELEMENT, Document, Element, StaticTree
from xacrokit.errors import XacroError
from xacrokit.memo import WeighedMemo
from xacrokit.serializer import SerializeError, serialize
from xacrokit.source import SourceFile
from xacrokit.subtree import static_note

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


@pytest.fixture(autouse=True, params=["walked", "compiled"])
def fresh_trees(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> None:
    """Trees parsed by one test are not shared with the next (their notes would be filled);
    every test runs walking the trees, and with every subtree compiled at its first use
    (the generated code shares a static child as the walk does)."""
    monkeypatch.setattr(loader, "_parsed", WeighedMemo(loader.PARSED_BUDGET))
    if request.param == "compiled":
        monkeypatch.setattr(subtree, "HOT", 0)


def first_element(text: str) -> Element:
    root = loader.parse_source(SourceFile("t.xacro", f"<r {NS}>{text}</r>")).root
    assert root is not None
    return root.elements()[0]


# -- the note --------------------------------------------------------------------------------------

def test_a_subtree_that_expands_to_itself_gets_a_static_tree() -> None:
    node = first_element('<a x="1">\n  <b y="2">text</b><!-- c --><c/>\n</a>')
    note = static_note(node)
    assert type(note) is StaticTree and dict(note) == {"x": "1"}
    assert note.elements == 3
    assert note.last is node.elements()[1].pos   # where the walk leaves ctx.here
    assert type(node.elements()[0].static) is StaticTree   # the children's notes are made too


@pytest.mark.parametrize("text, expected", [
    ('<a x="${1}"><b/></a>', False),                    # its own attribute is evaluated
    ('<a xacro:x="1"/>', False),                        # a xacro attribute is dropped
    ('<a x="1"><b y="${1}"/></a>', {"x": "1"}),          # a child is evaluated
    ('<a x="1">${1}</a>', {"x": "1"}),                   # a text is evaluated
    ('<a x="1"><xacro:if value="1"/></a>', {"x": "1"}),  # a xacro tag inside
    ('<a x="1"><!-- xacro:eval-comments --></a>', {"x": "1"}),   # comments may be evaluated
])
def test_other_subtrees_keep_the_plain_note(text: str, expected: Any) -> None:
    note = static_note(first_element(text))
    assert type(note) is not StaticTree and note == expected


# -- sharing: the same text, errors and state either way ----------------------------------------------

BODY = (f'<robot {NS} name="r"><xacro:property name="p" value="2"/>'
        '<xacro:macro name="m" params="i"><link name="l${i}"><visual><geometry><box size="1 2 3"/>'
        '</geometry></visual></link><!-- kept --><gazebo><plugin name="x"><a>1</a><b/></plugin></gazebo>'
        '</xacro:macro><xacro:m i="1"/><xacro:m i="2"/><static><deep><deeper a="b"/></deep></static></robot>')


# static children next to a macro call inside one compiled subtree: its elements are counted
# one by one, so a shared child's are checked against the limit where the walk does it
WITH_TAG = (f'<robot {NS} name="r"><xacro:macro name="n"><made/></xacro:macro>'
            '<xacro:macro name="m" params="i"><link name="l${i}"><xacro:n/><visual><box size="1"/>'
            '<box size="2"/></visual><xacro:n/><inertial><mass value="1"/></inertial></link>'
            '</xacro:macro><xacro:m i="1"/><xacro:m i="2"/></robot>')


def outputs(text: str, **settings: Any) -> tuple[Any, ...]:
    """(text, error, the context's last position) of a text-only and of a copying run."""
    results = []
    for text_only in (True, False):
        try:
            result = expand_string(text, "t.xacro", text_only=text_only, **settings)
            results.append((result.text, None, result.context.here))
        except XacroError as err:
            results.append((None, err.render(), None))
    return tuple(results)


def test_a_text_only_run_puts_the_parsed_subtrees_themselves_in_its_document() -> None:
    shared = expand_string(BODY, "t.xacro", text_only=True)
    copied = expand_string(BODY, "t.xacro", text_only=False)
    parsed = {id(node) for node in walk(loader.parse_shared(SourceFile("t.xacro", BODY)).root)}
    in_shared = [node for node in walk(shared.document.root) if id(node) in parsed]
    assert {node.tag for node in in_shared} >= {"visual", "geometry", "box", "gazebo", "static", "deeper"}
    assert not any(id(node) in parsed for node in walk(copied.document.root))
    assert shared.text == copied.text
    assert shared.context.here == copied.context.here


def walk(node: Element) -> list[Element]:
    found = [node]
    for child in node.children:
        if child.kind == ELEMENT:
            found.extend(walk(child))
    return found


def test_text_only_runs_print_what_copying_runs_print_again_and_again() -> None:
    first = outputs(BODY)
    assert first[0] == first[1]
    assert outputs(BODY) == first   # the texts kept on the trees give the same
    assert process_string(BODY, "t.xacro") == first[0][0]


@pytest.mark.parametrize("limit", range(1, 22))
@pytest.mark.parametrize("body", [BODY, WITH_TAG], ids=["plain", "with-tag"])
def test_the_element_limit_is_reported_at_the_same_element_either_way(limit: int, body: str) -> None:
    shared, copied = outputs(body, max_elements=limit)
    assert shared == copied


def test_a_compiled_subtree_shares_its_static_children_in_text_only_runs() -> None:
    for _ in range(2):   # compiled at the first use, run at the second
        shared = expand_string(WITH_TAG, "t.xacro", text_only=True)
        copied = expand_string(WITH_TAG, "t.xacro", text_only=False)
    parsed = {id(node) for node in walk(loader.parse_shared(SourceFile("t.xacro", WITH_TAG)).root)}
    assert {n.tag for n in walk(shared.document.root) if id(n) in parsed} == {"made", "visual", "box", "inertial", "mass"}
    assert not any(id(node) in parsed for node in walk(copied.document.root))
    assert shared.text == copied.text and shared.context.here == copied.context.here


def test_the_parsed_tree_is_left_as_it_was() -> None:
    source = SourceFile("t.xacro", BODY)
    before = loader.parse_source(source)
    expand_string(BODY, "t.xacro", text_only=True)
    expand_string(BODY, "t.xacro", text_only=True)
    after = loader.parse_shared(source)
    assert serialize(Document([after.root], after.root)) == serialize(Document([before.root], before.root))


# -- the serializer ----------------------------------------------------------------------------------

def shared_document() -> tuple[Document, Document]:
    """A document holding one static parsed subtree twice, at two depths, and one with copies."""
    node = first_element('<a x="1"><b y="&amp;">text</b><c/></a>')
    node.static = static_note(node)

    def copy(element: Element) -> Element:
        return Element(element.tag, dict(element.attrs),
                       [copy(c) if c.kind == ELEMENT else c for c in element.children])
    shared = Element("robot", {}, [node, Element("link", {}, [node])])
    copied = Element("robot", {}, [copy(node), Element("link", {}, [copy(node)])])
    return Document([shared], shared), Document([copied], copied)


def test_the_serializer_keeps_a_static_subtree_text_per_indentation() -> None:
    shared, copied = shared_document()
    text = serialize(shared)
    assert text == serialize(copied)
    assert set(shared.root.children[0].static.texts) == {"  ", "    "}
    assert serialize(shared) == text


def limited(document: Document, limit: int) -> str:
    """The text under an output limit, or the error saying it is over."""
    try:
        return serialize(document, limit=limit)
    except SerializeError as exc:
        return str(exc)


def test_the_output_limit_counts_a_kept_text_as_writing_it_would() -> None:
    shared, copied = shared_document()
    serialize(shared)   # the texts are kept now
    sizes = range(len(serialize(copied)) + 2)
    assert [limited(shared, n) for n in sizes] == [limited(copied, n) for n in sizes]


def test_a_static_subtree_written_the_first_time_is_under_the_output_limit_too() -> None:
    """Before any text is kept: the limit stops the writing inside the subtree, at the same
    size as writing the copy (a deep static nest must not build gigabytes of indentation)."""
    _, copied = shared_document()
    sizes = range(len(serialize(copied)) + 2)
    assert [limited(shared_document()[0], n) for n in sizes] == [limited(copied, n) for n in sizes]


def test_a_long_static_text_is_written_each_time_not_kept(monkeypatch: pytest.MonkeyPatch) -> None:
    from xacrokit import serializer
    monkeypatch.setattr(serializer, "REUSE_MAX", 10)
    shared, copied = shared_document()
    assert serialize(shared) == serialize(copied) == serialize(shared)
    assert shared.root.children[0].static.texts == {}


def test_a_static_subtree_keeps_its_text_for_a_few_indentations_only() -> None:
    node = first_element('<a x="1"><b/></a>')
    node.static = static_note(node)
    root: Element = Element("robot", {}, [node])
    for _ in range(8):   # the subtree ever deeper in the output
        root = Element("wrap", {}, [root, node])
    copy = serialize(Document([root], root))
    assert len(node.static.texts) == 4 and serialize(Document([root], root)) == copy


def test_an_untrusted_run_keeps_no_text_on_the_trees(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """Kept texts live as long as the parsed trees: hostile files must not make a long-lived
    process hold their output."""
    (tmp_path / "r.xacro").write_text(BODY)
    monkeypatch.chdir(tmp_path)
    from xacrokit import api
    assert api.process_file("r.xacro", trusted=False) == api.process_file("r.xacro")
    parsed = loader.parse_shared(SourceFile("r.xacro", BODY))
    kept = [n for n in walk(parsed.root) if type(n.static) is StaticTree and n.static.texts]
    assert kept   # the trusted run kept some
    for node in kept:
        node.static.texts.clear()
    api.process_file("r.xacro", trusted=False)
    assert not any(type(n.static) is StaticTree and n.static.texts for n in walk(parsed.root))


def test_other_indentations_are_written_out() -> None:
    shared, copied = shared_document()
    assert serialize(shared, indent="\t", newl="\r\n") == serialize(copied, indent="\t", newl="\r\n")


# -- who shares ------------------------------------------------------------------------------------

def test_only_callers_that_read_nothing_but_the_text_share(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """The command, process_file/process_string and the reference's process_file (whose
    document is written out or copied into minidom nodes) share; expand_file/expand_string,
    whose document the caller may change, copy."""
    import io

    import xacro
    from xacrokit import api
    from xacrokit.cli import xacro_main
    robot = tmp_path / "r.xacro"
    robot.write_text(BODY)
    asked: list[bool] = []
    real = api._expand

    def recording(*args: Any) -> Any:
        asked.append(args[8])
        return real(*args)
    monkeypatch.setattr(api, "_expand", recording)
    monkeypatch.chdir(tmp_path)
    assert xacro_main(["r.xacro"], stdout=io.StringIO(), stderr=io.StringIO()) == 0
    api.process_file("r.xacro")
    api.process_string(BODY)
    xacro.process_file("r.xacro")
    assert asked == [True, True, True, True]
    asked.clear()
    api.expand_file("r.xacro")
    api.expand_string(BODY)
    assert asked == [False, False]


def test_the_reference_api_document_changed_by_its_user_leaves_the_parsed_trees_alone(
        tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """xacro.process_file shares static subtrees: changing the minidom document it returns
    changes minidom's copies, never the trees later runs share."""
    import xacro
    (tmp_path / "r.xacro").write_text(BODY)
    monkeypatch.chdir(tmp_path)
    expected = process_string(BODY, "r.xacro")
    doc = xacro.process_file("r.xacro")
    for element in doc.getElementsByTagName("box"):
        element.setAttribute("size", "changed")
        element.appendChild(doc.createTextNode("more"))
    assert "changed" in doc.toprettyxml(indent="  ")
    assert xacro.process_file("r.xacro").toprettyxml(indent="  ") == expected
    assert process_string(BODY, "r.xacro") == expected
