"""The quick reader of plain block YAML: whatever it reads, PyYAML reads the same; the rest it leaves."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from xacrokit.yamlio import UNIT_TAGS, load, make_loader
from xacrokit.yamlplain import NOT_PLAIN, read_plain

CORPUS = Path(__file__).resolve().parents[3] / "shared" / "corpus"


def unit_value(text: str) -> float:
    """A stand-in for xacro's expression evaluation of a unit tag's text: deterministic, and
    failing for some texts (so the fall-back to PyYAML is exercised too)."""
    if text.startswith("bad"):
        raise ValueError(f"cannot evaluate {text}")
    return float(len(text))


def pyyaml(text: str, pure: bool = True) -> Any:
    loader = make_loader(unit_value)
    return yaml.load(text, Loader=getattr(loader, "pure", loader) if pure else loader)


def same(a: Any, b: Any) -> bool:
    """Equal with the same types all the way down, and mappings in the same order."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return (list(a) == list(b) and all(type(x) is type(y) for x, y in zip(a, b))
                and all(same(a[k], b[k]) for k in a))
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return math.isnan(b)
    return a == b


def quick(text: str) -> Any:
    return read_plain(text, UNIT_TAGS, unit_value)


def assert_agrees(text: str) -> Any:
    """The quick reader answers NOT_PLAIN, or exactly what both PyYAML loaders read."""
    value = quick(text)
    if value is not NOT_PLAIN:
        for pure in (True, False):
            expected = pyyaml(text, pure)
            assert same(value, expected), (text, value, expected)
    return value


# -- what it reads -------------------------------------------------------------------------------

@pytest.mark.parametrize("text", [
    "a: 1\nb: -2\nc: +3\nd: 0\ne: -0\n",
    "a: 1.5\nb: -0.25\nc: 1.\nd: 2.5e-3\ne: 1.0E+5\nf: 00.5\n",
    "a: true\nb: False\nc: yes\nd: NO\ne: on\nf: Off\ng: y\nh: n\n",
    "a: null\nb: ~\nc:\nd: Null\n",
    "a: text\nb: two words\nc: a#b\nd: http://example.com/x\ne: $(find pkg)/x\nf: a, b [c]\n",
    "xyz: -0.0172 0.0004 0.0745\nrpy: 0 0 0\n",
    "a: 'single'\nb: 'it''s'\nc: ''\nd: \"double\"\ne: ' spaced '\n",
    "a: [1, 2.5, x, true, ~]\nb: []\nc: ['p', \"q\", r s]\n",
    "a: 1  # a comment\n# a line of comment\nb:   # nothing here\n  c: 2\n",
    "top:\n  mid:\n    low: 1\n  other: 2\nnext: 3\n",
    "list:\n  - 1\n  - two\n  -\n    k: v\n  -\n",
    "list:\n- a\n- b\nafter: 1\n",
    "- a: 1\n  b: 2\n- c: 3\n-   d: 4\n    e: 5\n",
    "1: one\n2.5: two\ntrue: three\nnull: four\n",
    "---\na: 1\n",
    "a: !degrees 90\nb: !radians pi/2  # comment\nc: !millimeters -250\n",
    "base: &b\n  x: 1\nother: *b\nscalar: &s 5\nagain: *s\n",
    "dup: 1\ndup: 2\nkeep: 3\n",
    "a: 1e5\nb: 1e-4\nc: -2E+3\nd: 01e4\n1e2: key\n",   # no '.': strings to PyYAML, and here
])
def test_reads_what_pyyaml_reads(text: str) -> None:
    """Plain block documents are read, with PyYAML's values, types and key order."""
    assert assert_agrees(text) is not NOT_PLAIN, text


@pytest.mark.parametrize("text", [
    "",                                  # no document (PyYAML: None)
    "# only a comment\n",
    "just a scalar\n",
    "a: 0x1F\nb: 012\nc: 1_000\nd: 1:30\ne: .5\nf: .inf\n",
    "a: 2001-12-14\n",
    "a: |\n  block\n",
    "a: >\n  folded\n",
    "a: b: c\n",
    "a: one\n  continued\n",
    "a: 'open\n  quote'\n",
    "a: \"esc\\tape\"\n",
    "a: {b: 1}\n",
    "a: [1, [2]]\n",
    "a: [1, 2,]\n",
    "a:\tb\n",
    "a: caf\u00e9\n",
    "<<: *x\n",
    "a: *missing\n",
    "a: &x 1\nb: &x 2\n",
    "a: !!float 1\n",
    "a: !custom x\n",
    "a: !degrees\n",
    "a: !degrees bad_expression\n",
    "a: @reserved\n",
    "a: - b\n",
    "- - nested\n",
    "  indented: 1\n",
    "a: 1\n- b\n",
    "a:\n    b: 1\n  c: 2\n",
    "---\na: 1\n---\nb: 2\n",
    "%YAML 1.1\n---\na: 1\n",
    "'quoted key': 1\n",
    "key:value\n",
    "key : value\n",
])
def test_leaves_the_rest_to_pyyaml(text: str) -> None:
    """Anything outside the plain subset (or failing) answers NOT_PLAIN: PyYAML decides."""
    assert quick(text) is NOT_PLAIN


def test_an_alias_is_the_anchored_object_itself() -> None:
    """As in PyYAML, an alias gives the same object, not a copy (the size check counts it)."""
    data = quick("base: &b\n  x: [1, 2]\nleft: *b\nright: *b\n")
    assert data["left"] is data["base"] is data["right"]


def test_unit_tags_are_evaluated_once_each() -> None:
    seen: list[str] = []

    def evaluate(text: str) -> float:
        seen.append(text)
        return 2.0

    data = read_plain("a: !degrees 90\nb: [1]\nc: !inches x*2\n", UNIT_TAGS, evaluate)
    assert seen == ["90", "x*2"]
    assert data == {"a": 2.0 * UNIT_TAGS["!degrees"], "b": [1], "c": 2.0 * UNIT_TAGS["!inches"]}


def test_load_takes_the_plain_path_without_making_a_pyyaml_loader() -> None:
    """yamlio.load builds (and imports) PyYAML's loader only when the text needs it."""
    made: list[int] = []

    def make() -> type:
        made.append(1)
        return make_loader(unit_value)

    assert load("a:\n  b: 1\n", make, 100, unit_value).a.b == 1
    assert made == []
    assert load("a: {b: 1}\n", make, 100, unit_value).a.b == 1
    assert made == [1]


def test_a_plain_yaml_file_does_not_import_pyyaml(tmp_path: Path) -> None:
    """The point of the quick path: a run that loads a plain config never imports PyYAML."""
    (tmp_path / "dims.yaml").write_text("arm:\n  length: !millimeters 250\n  joints: [a, b]\n")
    (tmp_path / "robot.xacro").write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:property name="d" value="${xacro.load_yaml(\'dims.yaml\')}"/>\n'
        '  <link name="${d.arm.joints[1]}_${d.arm.length}"/>\n</robot>\n')
    code = ("import sys\nfrom xacrokit import api\n"
            "text = api.process_file('robot.xacro')\n"
            "print('yaml' in sys.modules, '<link name=\"b_0.25\"/>' in text)\n")
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["False", "True"]


# -- agreement on generated documents ----------------------------------------------------------------

KEYS = ["a", "joint_1", "x.y", "b-c", "path/to", "1", "2.5", "-1", "yes", "on", "null", "True",
        "0x1", "_k", "K", "1e5"]
SCALARS = ["0", "1", "-1", "+1", "-0", "012", "0x1F", "0o7", "1_000", "1.5", "-2.25", "1.", ".5",
           "-.5", "1e5", "1e-4", "+1E+4", "01e4", "1e", "1e-", "1.0e5", "1.0e+5", "2.5E-3", "1:30", "2001-12-14", ".inf", ".NaN",
           "nan", "yes", "No", "ON", "off", "y", "n", "true", "FALSE", "~", "null", "Null", "",
           "text", "two words", "a#b", "a #b", "a: b", "a:b", "trail:", "-x", "- x", "?x", ":x",
           "x,y", "[x", "x]", "{x", "&anc", "*anc", "!degrees 90", "!radians bad", "!degrees",
           "!inches 2*x", "!!str 1", "|", ">", "@x", "`x`", "%x", "<<", "=", "'q'", "'it''s'",
           "'a", "\"dq\"", "\"a\\tb\"", "\"a", "[1, 2]", "[a, 'b', \"c\"]", "[]", "[ ]", "[1,]",
           "[a, [b]]", "{a: 1}", "$(arg x)", "/abs/path", "0 0 0", "-1 2 3", "1 2:3",
           "-0.5 1e-3 2", "caf\u00e9", "tab\there", "x # comment"]


@st.composite
def documents(draw: st.DrawFn, depth: int = 0) -> list[str]:
    """Lines of a block document (mappings, sequences, compact forms, anchors, comments, junk)."""
    indent = " " * draw(st.sampled_from([0, 2, 2, 2, 4]) if depth else st.just(0))
    lines: list[str] = []
    as_list = draw(st.booleans())
    for _ in range(draw(st.integers(1, 4))):
        lead = f"{indent}- " if as_list else f"{indent}{draw(st.sampled_from(KEYS))}:"
        choice = draw(st.integers(0, 9))
        if choice <= 4 or depth >= 2:
            value = draw(st.sampled_from(SCALARS))
            lines.append(f"{lead} {value}".rstrip() if not as_list or value else lead.rstrip())
        elif choice <= 6:
            anchor = draw(st.sampled_from(["", " &a", " &b"]))
            lines.append(f"{lead}{anchor}".rstrip())
            lines.extend(f"{indent}{line}" for line in draw(documents(depth + 1)))
        elif choice == 7:
            lines.append(f"{lead} {draw(st.sampled_from(['*a', '*b', '*c']))}")
        elif choice == 8:
            lines.append(f"{indent}# {draw(st.sampled_from(SCALARS))}")
        else:
            lines.append(draw(st.sampled_from(["", "---", "...", "  ", f"{indent}  stray",
                                                f"{indent}- {draw(st.sampled_from(KEYS))}: 1"])))
    return lines


@settings(max_examples=3000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(documents())
def test_generated_documents_read_as_pyyaml_reads_them(lines: list[str]) -> None:
    assert_agrees("\n".join(lines) + "\n")


# -- the corpus ----------------------------------------------------------------------------------------

CORPUS_YAML = sorted(CORPUS.glob("*/src/**/*.y*ml")) if CORPUS.is_dir() else []


@pytest.mark.skipif(not CORPUS_YAML, reason="../shared/corpus is not present")
def test_corpus_yaml_files_read_as_pyyaml_reads_them() -> None:
    read = 0
    for path in CORPUS_YAML:
        text = path.read_text(encoding="utf-8").replace("\r\n", "\n")
        try:
            pyyaml(text)
        except yaml.YAMLError:
            assert quick(text) is NOT_PLAIN, path
            continue
        read += assert_agrees(text) is not NOT_PLAIN
    assert read > len(CORPUS_YAML) * 3 // 4   # the subset is worth having: most real files


def test_an_alias_bomb_in_block_style_is_refused_on_the_quick_path_too() -> None:
    """Aliases read by the quick reader are counted like PyYAML's (1 + 10 + 100 + 1000 + ...)."""
    levels = ["l0: &l0\n" + "".join("  - 1\n" for _ in range(10))]
    for n in range(1, 6):
        levels.append(f"l{n}: &l{n}\n" + "".join(f"  - *l{n - 1}\n" for _ in range(10)))
    text = "".join(levels)
    assert quick(text) is not NOT_PLAIN
    with pytest.raises(ValueError, match="more than 100000 items"):
        load(text, make_loader(unit_value), 100_000, unit_value)
