"""Compiled subtrees written ahead (subtree.compile_subtree's `written`, dom.Written): in runs
whose text alone is wanted, a compiled subtree without xacro tags gives its text as the
serializer would write it; every way must print, count and refuse exactly the same."""

from __future__ import annotations

from typing import Any

import pytest
from hypothesis import given, settings, strategies as st

from xacrokit import loader, plans, subtree
from xacrokit.api import expand_string, process_string
from xacrokit.dom import ELEMENT, WRITTEN, Document, Element, Written
from xacrokit.errors import XacroError
from xacrokit.expander import HANDLERS, Expander
from xacrokit.memo import WeighedMemo
from xacrokit.serializer import SerializeError, serialize
from xacrokit.source import SourceFile

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


@pytest.fixture(autouse=True)
def fresh_trees(monkeypatch: pytest.MonkeyPatch) -> None:
    """Trees parsed by one test are not shared with the next (their compiled forms would be)."""
    monkeypatch.setattr(loader, "_parsed", WeighedMemo(loader.PARSED_BUDGET))


def document(body: str) -> str:
    """`body` as a macro's body, called three times (so its subtrees are expanded more than
    once, and the third use of each is written by its plan when it is not compiled)."""
    return (f'<robot {NS}><xacro:property name="p" value="0.5"/><xacro:property name="s" value="a&amp;b"/>'
            f'<xacro:macro name="m" params="i">{body}</xacro:macro><xacro:m i="1"/><xacro:m i="2"/>'
            f'<xacro:m i="3"/></robot>')


def run(text: str, hot: int, written: bool, **settings: Any) -> tuple[str | None, str | None]:
    """(text, error) of a run compiling subtrees after `hot` uses, written ahead or not."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", hot)
        patch.setattr(loader, "_parsed", WeighedMemo(loader.PARSED_BUDGET))
        try:
            if written:
                return process_string(text, "t.xacro", **settings), None
            return expand_string(text, "t.xacro", **settings).text, None
        except XacroError as err:
            return None, err.render()


def same_written_or_walked(text: str, **settings: Any) -> tuple[str | None, str | None]:
    """Walked as elements; written ahead by compiled code; and by a plan, never compiled
    (plans.WrittenPlan, from a subtree's third use): all three say the same."""
    walked = run(text, 10**9, written=False, **settings)
    assert run(text, 0, written=True, **settings) == walked
    assert run(text, 10**9, written=True, **settings) == walked
    return walked


BODIES = [
    '<link name="l_${i}"><inertial><mass value="${i * p}"/></inertial></link>',
    # attributes sorted by name, static and evaluated ones mixed, with characters to escape
    '<a z="1" b="${s}" m="&lt;&gt;&quot;" a="${s + \'&lt;\'}"><b q="${i}" c="x"/></a>',
    # a lone text child, static or evaluated (escaped); a blank one; an empty element
    '<a x="${i}"><n>${s}</n><t>a &amp; b</t><w> </w><e></e><v>${\'\'}</v></a>',
    # texts beside elements: written on their own lines unless blank
    '<a x="${i}">\n  text &amp; more\n  <b y="${p}"/>\n  \n  <c/>tail</a>',
    # deeper nesting, with a static child subtree inside an evaluated one
    '<a x="${i}"><b><c><d y="${i + 1}"/></c><s k="v"><t/></s></b></a>',
    # comments: on their own lines, also as an element's one child
    '<a x="${i}"><!-- first --><b y="${p}"/><!--second--><c><!-- lone --></c></a>',
    # values that are not text: numbers, a list, unicode
    '<a f="${p * 3}" n="${[1, 2]}" u="ü${i}"><b g="${10**20}"/></a>',
    # an xmlns:xacro holding `$`: evaluated (and counted), but never written
    '<a x="${i}" xmlns:xacro="http://www.ros.org/wiki/xacro$${i}"><b y="${i}"/></a>',
]


@pytest.mark.parametrize("body", BODIES)
def test_a_written_subtree_prints_what_the_walk_prints(body: str) -> None:
    text, error = same_written_or_walked(document(body))
    assert error is None and text


@pytest.mark.parametrize("body", BODIES)
def test_the_output_limit_refuses_at_the_same_size_either_way(body: str) -> None:
    full, _ = run(document(body), 10**9, written=False)
    assert full is not None
    for limit in range(len(full) - 40, len(full) + 2):
        same_written_or_walked(document(body), max_output_bytes=limit)


@pytest.mark.parametrize("hot", [0, 10**9])   # compiled, or its plan
@pytest.mark.parametrize("body", [BODIES[3], BODIES[-1]])
def test_the_output_limit_counts_a_written_subtree_as_writing_its_elements_would(hot: int, body: str) -> None:
    """Serializing one expansion's document under every limit: written ahead, or as elements."""
    text = document(body)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", hot)
        written = expand_string(text, "t.xacro", text_only=True, prewrite=True).document
        elements = expand_string(text, "t.xacro", text_only=True).document
    assert any(node.kind == WRITTEN for node in nodes(written))
    assert not any(node.kind == WRITTEN for node in nodes(elements))
    sizes = range(len(serialize(elements)) + 2)
    assert [limited(written, n) for n in sizes] == [limited(elements, n) for n in sizes]


@pytest.mark.parametrize("limit", range(1, 16))
def test_the_element_limit_is_reported_at_the_same_element_either_way(limit: int) -> None:
    same_written_or_walked(document(BODIES[4]), max_elements=limit)


@pytest.mark.parametrize("body", [
    '<a x="${i}"><b y="${undefined_name}"/></a>',
    '<a x="${i}"><b>${1/0}</b></a>',
    '<a x="${i}"><b y="${\'x\' * 100}"/></a>',
    # failing at the third call only, where a plan writes the subtree
    '<a x="${i}"><b y="${[1, 2][i - 1]}"/></a>',
    '<a x="${i}"><b>${1 / (i - 3)}</b></a>',
    '<a x="${i}"><b y="x${\'x\' * (i * 20)}"/></a>',
])
def test_errors_are_the_same_either_way(body: str) -> None:
    _, error = same_written_or_walked(document(body), max_string_length=50)
    assert error is not None


def test_a_block_stays_elements_where_it_is_inserted() -> None:
    """A block argument is expanded again where the macro inserts it: written text there
    would lose it, so blocks are expanded as elements."""
    text = (f'<robot {NS}><xacro:macro name="m" params="*b **c"><w><xacro:insert_block name="b"/>'
            f'<xacro:insert_block name="c"/></w></xacro:macro>'
            + '<xacro:m><g x="${1}"><h y="${2}"/></g><k><g x="${3}"><h y="${4}"/></g></k></xacro:m>' * 3
            + '</robot>')
    walked, error = same_written_or_walked(text)
    assert error is None and walked is not None and walked.count('<h y="2"/>') == 3


def test_only_runs_that_want_the_text_alone_write_ahead() -> None:
    text = document(BODIES[0])
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", 0)
        for settings in ({}, {"text_only": True}, {"prewrite": True}):
            result = expand_string(text, "t.xacro", **settings)
            assert not any(node.kind == WRITTEN for node in nodes(result.document)), settings
        result = expand_string(text, "t.xacro", text_only=True, prewrite=True)
        assert any(node.kind == WRITTEN for node in nodes(result.document))


def test_a_subtree_is_written_by_its_plan_from_its_third_use_until_it_is_compiled() -> None:
    """The first two uses walk it; later uses in text-only runs write it by its plan (made
    once, kept on the parsed element), and runs that want elements never do."""
    text = document(BODIES[0])
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(subtree, "HOT", 10**9)
        result = expand_string(text, "t.xacro", text_only=True, prewrite=True)
        written = [node for node in nodes(result.document) if node.kind == WRITTEN]
        assert len(written) == 1 and isinstance(written[0].write.__self__, plans.WrittenPlan)
        assert written[0].values == ["l_3", "1.5"]   # the third call's (i=3, p=0.5)
        plan = written[0].write.__self__
        again = expand_string(text, "t.xacro", text_only=True, prewrite=True)
        reused = [node for node in nodes(again.document) if node.kind == WRITTEN]
        assert len(reused) == 3 and all(node.write.__self__ is plan for node in reused)
        elements = expand_string(text, "t.xacro")
        assert not any(node.kind == WRITTEN for node in nodes(elements.document))


def test_a_plan_is_made_only_for_a_subtree_with_a_written_variant() -> None:
    root = loader.parse_source(SourceFile("t.xacro", f'<r {NS}><a x="${{1}}"><b/>${{2}}</a>'
                                                     f'<c y="${{3}}"><d z="${{4}}">${{5}}</d></c></r>')).root
    assert root is not None
    beside, plain = root.elements()
    assert subtree.written_elements(beside) is None   # an evaluated text beside an element
    elements = subtree.written_elements(plain)
    assert elements == 2
    plan = plans.written_plan(plain, elements)
    assert isinstance(plan, plans.WrittenPlan) and plan.elements == 2
    assert plan.write("  ", "3", "4", "5") == '  <c y="3">\n    <d z="4">5</d>\n  </c>\n'


def compiled(text: str) -> Any:
    root = loader.parse_source(SourceFile("t.xacro", f"<r {NS}>{text}</r>")).root
    assert root is not None
    return subtree.compile_subtree(root.elements()[0], HANDLERS, Expander.call_macro)


@pytest.mark.parametrize("text", [
    '<a x="${1}"><xacro:if value="1"><q/></xacro:if><b/></a>',   # a xacro tag
    '<a x="${1}"><b/><?pi data?></a>',                           # a processing instruction
    '<a x="${1}"><b/>${2}</a>',                                  # an evaluated text beside an element
    '<a x="${1}"><b/><![CDATA[c]]></a>',                         # CDATA
])
def test_subtrees_whose_text_depends_on_more_than_values_are_not_written_ahead(text: str) -> None:
    build, _, written = compiled(text)
    assert written is build


def test_a_plain_subtree_has_a_written_variant_giving_a_written_node() -> None:
    build, elements, written = compiled('<a x="${1}"><b y="2">${3}</b></a>')
    assert written is not build and elements == 2
    text = document('<a x="${i}"><b y="2">${i * 3}</b></a>')
    assert same_written_or_walked(text)[0] is not None


def test_a_written_node_needs_the_standard_indentation() -> None:
    node = Written(lambda indent: f"{indent}<a/>\n", (), 4, 1)
    root = Element("r", {}, [node])
    doc = Document([root], root)
    assert serialize(doc) == '<?xml version="1.0" ?>\n<r>\n  <a/>\n</r>\n'
    with pytest.raises(SerializeError):
        serialize(doc, indent="\t")


def nodes(doc: Document) -> list[Any]:
    found: list[Any] = []
    pending: list[Any] = list(doc.children)
    while pending:
        node = pending.pop()
        found.append(node)
        if node.kind == ELEMENT:
            pending.extend(node.children)
    return found


def limited(doc: Document, limit: int) -> str:
    try:
        return serialize(doc, limit=limit)
    except SerializeError as exc:
        return str(exc)


@pytest.mark.parametrize("first", ["elements", "written"])
def test_the_variant_a_run_does_not_need_is_compiled_at_its_first_call(first: str,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """Compiling makes the variant the run calls; the other waits for a run that calls it
    (a stand-in compiles it then), and both print what the walk prints."""
    text = document(BODIES[1])
    walked, _ = run(text, 10**9, written=False)
    monkeypatch.setattr(subtree, "HOT", 0)
    runs = [lambda: expand_string(text, "t.xacro").text, lambda: process_string(text, "t.xacro")]
    if first == "written":
        runs.reverse()
    made: list[bool] = []
    generated = subtree._generated

    def counting(*args: Any) -> Any:
        made.append(args[-1])
        return generated(*args)

    monkeypatch.setattr(subtree, "_generated", counting)
    assert runs[0]() == walked
    assert made == [first == "written"]
    assert runs[1]() == walked and runs[0]() == walked and runs[1]() == walked
    assert sorted(made) == [False, True]   # each variant once, on the shared tree


# -- random subtrees ----------------------------------------------------------------------------

VALUES = st.sampled_from(["1", "a&amp;b", "&lt;x&gt;", "&quot;q&quot;", "", " ", "ü", "${i}", "${s}",
                          "${p * i}", "x${i}y", "${s + '&lt;'}", "${[i, p]}", "${'  '}", "${''}"])
NAMES = st.sampled_from(["a", "b", "name", "xyz", "rpy", "zz", "m"])
TEXTS = st.sampled_from(["t", "a &amp; b", " ", "\n  ", "x\ny", "&lt;&gt;", "ü", ""])


@st.composite
def subtrees(draw: Any, depth: int = 0) -> str:
    """An element with random attributes and children (elements, texts, comments), as text."""
    tag = draw(st.sampled_from(["link", "visual", "origin", "g", "box"]))
    attrs = draw(st.dictionaries(NAMES, VALUES, max_size=4))
    written = "".join(f' {name}="{value}"' for name, value in attrs.items())
    kinds = ["children"] if depth == 0 else ["empty", "text", "evaluated", "children"] if depth < 3 else ["empty", "text"]
    kind = draw(st.sampled_from(kinds))
    if kind == "empty":
        return f"<{tag}{written}/>"
    if kind == "text":
        return f"<{tag}{written}>{draw(TEXTS)}</{tag}>"
    if kind == "evaluated":
        return f"<{tag}{written}>{draw(st.sampled_from(['${s}', '${i}', 'a${p}b', '${s[1]}']))}</{tag}>"
    parts = []
    for _ in range(draw(st.integers(1, 3))):
        part = draw(st.sampled_from(["element", "element", "text", "comment"]))
        if part == "element":
            parts.append(draw(subtrees(depth + 1)))
        elif part == "text":
            parts.append(draw(TEXTS))
        else:
            parts.append(f"<!--{draw(st.sampled_from([' c ', 'x', '']))}-->")
    return f"<{tag}{written}>{''.join(parts)}</{tag}>"


@settings(max_examples=150, deadline=None, database=None, derandomize=True)
@given(body=subtrees(), cut=st.integers(0, 60))
def test_random_subtrees_print_and_count_what_the_walk_does(body: str, cut: int) -> None:
    text = document(body)
    full, error = same_written_or_walked(text)
    assert error is None and full is not None
    same_written_or_walked(text, max_output_bytes=max(len(full) - cut, 0))


def test_a_plan_warns_where_the_walk_warns() -> None:
    """A deprecated function warns at each use, at the element being evaluated: walked, or
    written by a plan (the third call) or by compiled code."""
    text = document('<a><b/><c v="${len(range(i))}"><d w="${sorted([i])}"/></c></a>')

    def warnings_of(hot: int, written: bool) -> list[str]:
        found: list[str] = []
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(subtree, "HOT", hot)
            patch.setattr(loader, "_parsed", WeighedMemo(loader.PARSED_BUDGET))
            expand_string(text, "t.xacro", on_warning=lambda d: found.append(d.render()),
                          text_only=written, prewrite=written)
        return [w.split(": warning")[0] for w in found]

    places = [f"t.xacro:1:{text.index(tag) + 1}" for tag in ("<c ", "<d ")]
    assert warnings_of(10**9, False) == places * 3
    assert warnings_of(10**9, True) == places * 3 == warnings_of(0, True)


@pytest.mark.parametrize("body", ['<a v="${i}"><b/><c/></a>', '<a><b v="${i}"/><c>${i}</c></a>',
                                  '<a><b>${i}</b><c/></a>', '<a><b/><c/></a><d v="${i}"/>'])
def test_a_plan_leaves_the_position_where_the_walk_leaves_it(body: str) -> None:
    """The context's current position after the last call (where a later message without a
    place of its own would point): its last element, or its last evaluated text."""
    from xacrokit.context import Context, Options
    from xacrokit.packages import PackageResolver

    def position_after(written: bool) -> Any:
        parsed = loader.parse_source(SourceFile("t.xacro", document(body)))
        ctx = Context(Options(), {}, PackageResolver(), lambda diagnostic: None, None)
        ctx.share_static = ctx.prewrite = written
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(subtree, "HOT", 10**9)
            Expander(ctx).expand_document(parsed)
        return (ctx.here.line, ctx.here.col)

    assert position_after(True) == position_after(False)


def test_plans_are_imported_by_the_first_run_that_makes_one(tmp_path: Any) -> None:
    """plans.py is loaded when a plan is first made (a subtree's third use), not before: a
    command whose subtrees are used once or twice never imports it."""
    import subprocess
    import sys
    (tmp_path / "twice.xacro").write_text(document(BODIES[0]).replace('<xacro:m i="3"/>', ""))
    (tmp_path / "thrice.xacro").write_text(document(BODIES[0]))
    code = ("import sys\nfrom xacrokit import api\n"
            "api.process_file(sys.argv[1])\nprint('xacrokit.plans' in sys.modules)\n")
    answers = [subprocess.run([sys.executable, "-c", code, name], cwd=tmp_path, capture_output=True,
                              text=True, timeout=60).stdout for name in ("twice.xacro", "thrice.xacro")]
    assert answers == ["False\n", "True\n"]
