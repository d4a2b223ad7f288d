"""The `xacro` compatibility module (ours, src/xacro/), used in-process the way ROS 2 launch files
use the reference's module. Every rendering is compared byte for byte with what the reference's
own API gives on the same input: a tiny script run with .venv-ref's Python in a subprocess prints
the reference's results as JSON (the reference is never imported here)."""

from __future__ import annotations

import copy
import io
import json
import os
import subprocess
import sys
import threading
import xml.dom.minidom
from pathlib import Path
from typing import Any

import pytest

import xacro
import xacrokit
from support.corpus import Robot, robots
from support.runs import CORPUS, ROOT, clean_env, environment, reference_available

REF_PYTHON = ROOT / ".venv-ref" / "bin" / "python"
GURDY_ROBOT = ROOT / "examples" / "gurdy" / "robot"
needs_reference = pytest.mark.skipif(not reference_available() or not REF_PYTHON.exists(),
                                     reason="reference venv .venv-ref not built")

# The renderings a launch file may use; the same code runs here and in the reference's process.
RENDER = r'''
def render(doc):
    import io
    out = {"toxml": doc.toxml(), "pretty": doc.toprettyxml(indent="  "),
           "pretty_default": doc.toprettyxml(), "root_toxml": doc.documentElement.toxml(),
           "toxml_utf8": doc.toxml(encoding="utf-8").decode("utf-8")}
    s = io.StringIO(); doc.writexml(s); out["writexml"] = s.getvalue()
    s = io.StringIO(); doc.writexml(s, indent="", addindent="  ", newl="\n"); out["writexml_indented"] = s.getvalue()
    s = io.StringIO(); doc.documentElement.writexml(s, "", "\t", "\n"); out["root_writexml"] = s.getvalue()
    return out
'''

REF_SCRIPT = RENDER + r'''
import json, sys
import xacro
job = json.loads(sys.argv[1])
op, path, mappings = job["op"], job.get("path"), job.get("mappings")
try:
    if op == "file":
        result = render(xacro.process_file(path, mappings=mappings))
    elif op == "doc_text":
        doc = xacro.parse(job["text"])
        returned = xacro.process_doc(doc, mappings=mappings)
        result = render(doc)
        result["returned"] = repr(returned)
    elif op == "doc_open":
        with open(path) as handle:
            doc = xacro.parse(handle)
        xacro.process_doc(doc, mappings=mappings)
        result = render(doc)
    elif op == "process":
        result = {"text": xacro.process(path, mappings=mappings or {})}
    elif op == "deps":
        result = {"deps": xacro.process(path, just_deps=True)}
    elif op == "parse":
        doc = xacro.parse(job["text"])
        result = {"toxml": doc.toxml(), "pretty": doc.toprettyxml(indent="  ")}
    else:
        raise ValueError(op)
except BaseException as exc:
    result = {"error": type(exc).__name__, "message": str(exc)}
print(json.dumps(result))
'''

_namespace: dict[str, Any] = {}
exec(RENDER, _namespace)
render = _namespace["render"]

_reference_cache: dict[str, dict] = {}


def reference(job: dict, cwd: Path, env: dict[str, str] | None = None) -> dict:
    """The reference API's result for `job`, by subprocess in `cwd` (memoised for this session)."""
    env = env if env is not None else clean_env()
    key = json.dumps([job, str(cwd), env], sort_keys=True)
    if key not in _reference_cache:
        proc = subprocess.run([str(REF_PYTHON), "-c", REF_SCRIPT, json.dumps(job)], cwd=cwd, env=env,
                              capture_output=True, timeout=300)
        assert proc.returncode == 0, proc.stderr.decode()
        _reference_cache[key] = json.loads(proc.stdout.decode("utf-8").splitlines()[-1])
    return _reference_cache[key]


# -- small inputs ---------------------------------------------------------------------------------

FILES = {
    "macros.xacro": """\
<?xml version="1.0"?>
<!-- macros with defaults, blocks and math -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="macro_bot">
  <xacro:property name="r" value="0.05"/>
  <xacro:macro name="wheel" params="name x:=0 *origin **extras">
    <link name="${name}">
      <visual><geometry><cylinder radius="${r}" length="${r*0.8}"/></geometry></visual>
      <xacro:insert_block name="extras"/>
    </link>
    <joint name="${name}_joint" type="continuous">
      <parent link="base"/><child link="${name}"/>
      <xacro:insert_block name="origin"/>
    </joint>
  </xacro:macro>
  <link name="base"/>
  <xacro:wheel name="left">
    <origin xyz="0 ${r*3} 0" rpy="${pi/2} 0 0"/>
    <extras><inertial><mass value="${2**-1}"/></inertial></extras>
  </xacro:wheel>
  <xacro:wheel name="right" x="1">
    <origin xyz="0 ${-r*3} 0" rpy="${-pi/2} 0 0"/>
    <extras/>
  </xacro:wheel>
</robot>
""",
    "include_top.xacro": """\
<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="include_bot">
  <xacro:include filename="inc/part.xacro"/>
  <xacro:include filename="inc/named.xacro" ns="n"/>
  <xacro:part name="a"/>
  <xacro:n.part name="b" size="${n.size}"/>
</robot>
""",
    "inc/part.xacro": """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- comment kept in the output -->
  <xacro:macro name="part" params="name"><link name="${name}"/></xacro:macro>
</robot>
""",
    "inc/named.xacro": """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="size" value="0.3"/>
  <xacro:macro name="part" params="name size"><link name="ns_${name}" size="${size}"/></xacro:macro>
</robot>
""",
    "args.xacro": """\
<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="args_bot">
  <xacro:arg name="prefix" default="p_"/>
  <xacro:arg name="use_sensor" default="false"/>
  <xacro:arg name="count" default="1"/>
  <xacro:arg name="scale" default="1.0"/>
  <link name="$(arg prefix)base" count="${$(arg count) * 2}" scale="${$(arg scale) * 2}"/>
  <xacro:if value="$(arg use_sensor)">
    <link name="$(arg prefix)sensor"/>
  </xacro:if>
</robot>
""",
    "yaml.xacro": """\
<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="yaml_bot">
  <xacro:property name="cfg" value="${xacro.load_yaml('config/dims.yaml')}"/>
  <link name="base"><visual><geometry>
    <box size="${cfg.base.x} ${cfg.base['y']} ${cfg.height}"/></geometry></visual></link>
  <joint name="j" type="revolute"><limit lower="${cfg.limit}" upper="${-cfg.limit}" effort="1" velocity="1"/></joint>
</robot>
""",
    "config/dims.yaml": "base: {x: 0.4, y: 0.3}\nheight: 0.1\nlimit: !degrees -90\n",
    "escape.xacro": """\
<?xml version="1.0" encoding="UTF-8"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="escape_bot">
  <xacro:property name="label" value="a &amp; b &lt; c &quot;q&quot; 'x'"/>
  <link name="base" label="${label}" note="Größe &gt; 1 µm"/>
  <gazebo><plugin name="p">text with ${label} and ünïcödé</plugin><![CDATA[raw <data> & ${x}]]></gazebo>
  <?processing instruction?>
</robot>
""",
    "pi.xacro": """\
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="pi_bot">
  <xacro:property name="pi" value="3"/>
  <link name="l${pi}"/>
</robot>
""",
}

BROKEN = {
    "undefined.xacro": '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n  <link name="${nope}"/>\n</robot>\n',
    "xml_error.xacro": '<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a">\n</robot>\n',
    "missing_include.xacro": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                              '  <xacro:include filename="not_there.xacro"/>\n</robot>\n'),
    "undeclared_arg.xacro": '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n  <link name="$(arg nothing)"/>\n</robot>\n',
    "bad_macro_call.xacro": ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                             '  <xacro:macro name="m" params="a"/>\n  <xacro:m b="1"/>\n</robot>\n'),
}

# (file, mappings) pairs compared with the reference
LAZY_FILES = {
    "doctype.xacro": '<?xml version="1.0"?>\n<!DOCTYPE robot SYSTEM "robot.dtd">\n'
                     '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="d"><link name="a"/></robot>\n',
    "cdata.xacro": '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="c"><a><![CDATA[x < y]]></a>'
                   '<?pi data?><!-- note --><b>t</b></robot>\n',
    "dashes.xacro": '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="c">'
                    '<xacro:property name="d" value="--"/><!-- xacro:eval-comments --><!-- a${d}b --></robot>\n',
}

SMALL_CASES = {
    "macros": ("macros.xacro", None),
    "include": ("include_top.xacro", None),
    "args_defaults": ("args.xacro", None),
    "args_mapped": ("args.xacro", {"prefix": "left_", "use_sensor": "true", "count": "3"}),
    "yaml": ("yaml.xacro", {}),
    "escape": ("escape.xacro", None),
}


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("compat")
    for name, text in {**FILES, **BROKEN, **LAZY_FILES}.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return folder


def ours_file(path: Any, cwd: Path, mappings: dict | None = None, env: dict | None = None) -> dict:
    with environment(cwd, env if env is not None else clean_env()):
        return render(xacro.process_file(path, mappings=mappings))


# -- process_file and its renderings -------------------------------------------------------------

@needs_reference
@pytest.mark.parametrize("case", SMALL_CASES)
def test_process_file_renderings_match_reference(small: Path, case: str) -> None:
    file, mappings = SMALL_CASES[case]
    expected = reference({"op": "file", "path": file, "mappings": mappings}, small)
    assert "error" not in expected, expected
    assert ours_file(file, small, copy.deepcopy(mappings)) == expected


@needs_reference
@pytest.mark.parametrize("cwd, path", [(GURDY_ROBOT, "gurdy.urdf.xacro"),
                                       (GURDY_ROBOT.parent, "robot/gurdy.urdf.xacro")])
def test_gurdy_renderings_match_reference(cwd: Path, path: str) -> None:
    expected = reference({"op": "file", "path": path}, cwd)
    assert "error" not in expected, expected
    assert ours_file(path, cwd) == expected


CORPUS_ROBOTS = [r for r in robots() if r.id in ("ur5e_ros2", "moveit_panda_ros2")]


@needs_reference
@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
@pytest.mark.parametrize("robot", CORPUS_ROBOTS, ids=[r.id for r in CORPUS_ROBOTS])
def test_corpus_robot_renderings_match_reference(robot: Robot) -> None:
    env = robot.env()
    expected = reference({"op": "file", "path": robot.top, "mappings": robot.args}, robot.src, env)
    assert "error" not in expected, expected
    assert ours_file(robot.top, robot.src, dict(robot.args), env) == expected


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is not present")
def test_two_corpus_robots_were_found() -> None:
    assert len(CORPUS_ROBOTS) == 2


def test_ros2_launch_idiom_equals_the_command_output(small: Path) -> None:
    """`process_file(...).toprettyxml(indent='  ')` is what `xacro FILE` prints."""
    with environment(small, clean_env()):
        pretty = xacro.process_file("args.xacro", mappings={"prefix": "r_"}).toprettyxml(indent="  ")
        text = xacrokit.process_file("args.xacro", mappings={"prefix": "r_"})
        printed = xacro.process("args.xacro", mappings={"prefix": "r_"})
    assert pretty == text == printed
    assert '<link count="2" name="r_base" scale="2.0"/>' in pretty


def test_process_file_returns_a_minidom_document(small: Path) -> None:
    with environment(small, clean_env()):
        doc = xacro.process_file("macros.xacro")
    assert isinstance(doc, xml.dom.minidom.Document)
    assert doc.documentElement.tagName == "robot"
    assert doc.documentElement.getAttribute("name") == "macro_bot"
    assert [e.getAttribute("name") for e in doc.getElementsByTagName("link")] == ["base", "left", "right"]
    # the banner comments come first, as in the reference
    assert doc.firstChild.nodeType == doc.COMMENT_NODE


def test_writexml_into_stringio(small: Path) -> None:
    with environment(small, clean_env()):
        doc = xacro.process_file("include_top.xacro")
    buffer = io.StringIO()
    doc.writexml(buffer, indent="", addindent="  ", newl="\n")
    assert buffer.getvalue() == doc.toprettyxml(indent="  ")
    buffer = io.StringIO()
    doc.writexml(buffer)
    assert buffer.getvalue() == doc.toxml()


# -- the returned document is built lazily ---------------------------------------------------------

LAZY_RENDERINGS = {
    "toxml": lambda d: d.toxml(), "pretty": lambda d: d.toprettyxml(indent="  "),
    "pretty_default": lambda d: d.toprettyxml(), "pretty_crlf": lambda d: d.toprettyxml("    ", "\r\n"),
    "pretty_no_newline": lambda d: d.toprettyxml(indent="x", newl=""),
    "toxml_utf8": lambda d: d.toxml(encoding="utf-8"),
    "writexml": lambda d: _written(d, "", "  ", "\n"), "writexml_indent": lambda d: _written(d, " ", "\t", "\n"),
}


def _written(doc: Any, indent: str, addindent: str, newl: str) -> str:
    buffer = io.StringIO()
    doc.writexml(buffer, indent, addindent, newl)
    return buffer.getvalue()


@pytest.mark.parametrize("rendering", LAZY_RENDERINGS)
@pytest.mark.parametrize("case", [*SMALL_CASES, "doctype", "cdata"])
def test_an_untouched_document_writes_what_its_dom_writes(small: Path, case: str, rendering: str) -> None:
    """toxml()/toprettyxml() before the DOM is looked at write our tree directly: the same text
    as the minidom nodes give once they are built (compared with the reference above)."""
    file = SMALL_CASES[case][0] if case in SMALL_CASES else f"{case}.xacro"
    with environment(small, clean_env()):
        lazy, built = xacro.process_file(file), xacro.process_file(file)
    assert built.childNodes   # builds the DOM
    assert LAZY_RENDERINGS[rendering](lazy) == LAZY_RENDERINGS[rendering](built)


def test_the_dom_is_built_when_it_is_looked_at(small: Path) -> None:
    with environment(small, clean_env()):
        doc = xacro.process_file("doctype.xacro")
    assert doc.doctype is not None and doc.doctype.name == "robot"
    root = doc.documentElement
    root.setAttribute("name", "renamed")
    assert 'name="renamed"' in doc.toprettyxml(indent="  ")   # written from the DOM now


def test_an_unwritable_comment_fails_as_minidom_fails(small: Path) -> None:
    with environment(small, clean_env()):
        lazy, built = xacro.process_file("dashes.xacro"), xacro.process_file("dashes.xacro")
    assert built.childNodes
    with pytest.raises(ValueError) as ours:
        lazy.toxml()
    with pytest.raises(ValueError) as dom:
        built.toxml()
    assert str(ours.value) == str(dom.value)


# -- process_doc, parse ---------------------------------------------------------------------------

@needs_reference
@pytest.mark.parametrize("file, mappings", [("macros.xacro", None), ("args.xacro", {"use_sensor": "true"}),
                                            ("escape.xacro", None)])
def test_process_doc_in_place_matches_reference(small: Path, file: str, mappings: dict | None) -> None:
    text = (small / file).read_text(encoding="utf-8")
    expected = reference({"op": "doc_text", "text": text, "mappings": mappings}, small)
    assert "error" not in expected, expected
    with environment(small, clean_env()):
        doc = xacro.parse(text)
        returned = xacro.process_doc(doc, mappings=copy.deepcopy(mappings))
    result = render(doc)
    result["returned"] = repr(returned)
    assert result == expected
    assert returned is None


@needs_reference
def test_process_doc_on_an_open_file_matches_reference() -> None:
    """The older ROS 2 launch idiom: doc = xacro.parse(open(f)); xacro.process_doc(doc); doc.toxml()."""
    expected = reference({"op": "doc_open", "path": "gurdy.urdf.xacro"}, GURDY_ROBOT)
    assert "error" not in expected, expected
    with environment(GURDY_ROBOT, clean_env()):
        with open("gurdy.urdf.xacro") as handle:
            doc = xacro.parse(handle)
        xacro.process_doc(doc)
    assert render(doc) == expected


def test_process_doc_modifies_the_given_document(small: Path) -> None:
    doc = xacro.parse(FILES["macros.xacro"])
    same = doc
    with environment(small, clean_env()):
        xacro.process_doc(doc)
    assert doc is same
    assert not doc.getElementsByTagName("xacro:macro")
    assert [e.getAttribute("name") for e in doc.getElementsByTagName("link")] == ["base", "left", "right"]
    assert "autogenerated" not in doc.toxml()   # no banner from process_doc


def test_parse_string_file_object_and_document(small: Path) -> None:
    doc = xacro.parse(FILES["args.xacro"])
    assert isinstance(doc, xml.dom.minidom.Document)
    assert doc.documentElement.tagName == "robot"
    assert doc.getElementsByTagName("xacro:arg")[0].getAttribute("name") == "prefix"
    with open(small / "macros.xacro") as handle:
        assert xacro.parse(handle).documentElement.getAttribute("name") == "macro_bot"
    assert xacro.parse(doc) is doc
    assert xacro.parse(None, str(small / "yaml.xacro")).documentElement.getAttribute("name") == "yaml_bot"


@needs_reference
def test_parse_then_serialize_sorted_attributes_like_reference() -> None:
    text = '<robot b="2" a="1"><link z="1" name="n"/></robot>'
    expected = reference({"op": "parse", "text": text}, ROOT)
    doc = xacro.parse(text)
    # equal once processed (process_doc turns the tree into xacro's nodes)
    xacro.process_doc(doc)
    assert doc.toxml() == expected["toxml"] == '<?xml version="1.0" ?><robot a="1" b="2"><link name="n" z="1"/></robot>'


@needs_reference
def test_parse_only_serialization_matches_reference() -> None:
    text = '<robot b="2" a="1"><link z="1" name="n"/></robot>'
    expected = reference({"op": "parse", "text": text}, ROOT)
    doc = xacro.parse(text)
    assert {"toxml": doc.toxml(), "pretty": doc.toprettyxml(indent="  ")} == expected


# -- process (the command's text) and just_deps ---------------------------------------------------

@needs_reference
@pytest.mark.parametrize("file, mappings", [("include_top.xacro", None), ("args.xacro", {"count": "4"})])
def test_process_text_matches_reference(small: Path, file: str, mappings: dict | None) -> None:
    expected = reference({"op": "process", "path": file, "mappings": mappings}, small)
    assert "error" not in expected, expected
    with environment(small, clean_env()):
        assert xacro.process(file, mappings=mappings) == expected["text"]


@needs_reference
@pytest.mark.parametrize("cwd, file", [("small", "include_top.xacro"), ("small", "yaml.xacro"),
                                       ("small", "macros.xacro"), ("gurdy", "gurdy.urdf.xacro")])
def test_just_deps_matches_reference(small: Path, cwd: str, file: str) -> None:
    folder = small if cwd == "small" else GURDY_ROBOT
    expected = reference({"op": "deps", "path": file}, folder)
    assert "error" not in expected, expected
    with environment(folder, clean_env()):
        deps = xacro.process(file, just_deps=True)
    assert deps == " ".join(sorted(set(expected["deps"].split())))


def test_just_deps_values(small: Path) -> None:
    with environment(small, clean_env()):
        assert xacro.process("include_top.xacro", just_deps=True) == "inc/named.xacro inc/part.xacro"
        assert xacro.process("yaml.xacro", just_deps=True) == "config/dims.yaml"
        assert xacro.process("macros.xacro", just_deps=True) == ""
        assert xacro.process(Path("include_top.xacro"), just_deps=True) == "inc/named.xacro inc/part.xacro"


# -- errors ---------------------------------------------------------------------------------------

def raised(function: Any, *args: Any, **kwargs: Any) -> BaseException:
    try:
        function(*args, **kwargs)
    except BaseException as exc:   # noqa: BLE001 - SystemExit must be seen too
        return exc
    raise AssertionError("no exception raised")


@pytest.mark.parametrize("api", ["process_file", "process", "process_deps"])
@pytest.mark.parametrize("file", [*BROKEN, "no_such_file.xacro"])
def test_errors_raise_xacro_exception(small: Path, api: str, file: str) -> None:
    calls = {"process_file": lambda: xacro.process_file(file),
             "process": lambda: xacro.process(file),
             "process_deps": lambda: xacro.process(file, just_deps=True)}
    with environment(small, clean_env()):
        exc = raised(calls[api])
    assert not isinstance(exc, SystemExit)
    assert isinstance(exc, xacro.XacroException), repr(exc)
    assert isinstance(exc, Exception)
    assert str(exc)


@pytest.mark.parametrize("file", ["undefined.xacro", "undeclared_arg.xacro", "bad_macro_call.xacro"])
def test_process_doc_errors_raise_xacro_exception(small: Path, file: str) -> None:
    doc = xacro.parse(BROKEN[file])
    with environment(small, clean_env()):
        exc = raised(xacro.process_doc, doc)
    assert isinstance(exc, xacro.XacroException) and not isinstance(exc, SystemExit)


def test_xacro_exception_is_catchable(small: Path) -> None:
    with environment(small, clean_env()):
        with pytest.raises(xacro.XacroException) as info:
            xacro.process_file("undefined.xacro")
    assert "nope" in str(info.value)
    assert issubclass(xacro.XacroException, Exception)
    assert not issubclass(xacro.XacroException, SystemExit)
    # a launch file's `except Exception` and xacrokit's own error type both catch it
    assert isinstance(info.value, xacrokit.XacroError)
    caught = False
    with environment(small, clean_env()):
        try:
            xacro.process_file("missing_include.xacro")
        except xacro.XacroException as exc:
            caught = "not_there.xacro" in str(exc)
    assert caught


def test_xacro_exception_constructed_by_callers() -> None:
    exc = xacro.XacroException("msg")
    assert str(exc) == "msg" and exc.args == ("msg",)
    with pytest.raises(xacro.XacroException):
        raise xacro.XacroException("raised by a library built on xacro")


def test_xacro_exception_str_includes_exc_and_suffix() -> None:
    assert str(xacro.XacroException("msg", suffix="sfx")) == "msg sfx"
    assert str(xacro.XacroException("msg", exc=ValueError("inner"))) == "msg inner"


def test_missing_file_message(small: Path) -> None:
    with environment(small, clean_env()):
        exc = raised(xacro.process_file, "no_such_file.xacro")
    assert isinstance(exc, xacro.XacroException)
    assert "No such file or directory" in str(exc) and "no_such_file.xacro" in str(exc)


# -- calling conventions --------------------------------------------------------------------------

def test_mappings_dict_is_not_mutated(small: Path) -> None:
    # args.xacro declares four args with defaults; the reference stores those into the caller's dict
    mappings = {"prefix": "m_"}
    nested = {"prefix": "m_"}
    with environment(small, clean_env()):
        xacro.process_file("args.xacro", mappings=mappings)
        xacro.process("args.xacro", mappings=mappings)
        xacro.process_doc(xacro.parse(FILES["args.xacro"]), mappings=mappings)
    assert mappings == nested


def test_pathlib_path_accepted(small: Path) -> None:
    with environment(small, clean_env()):
        by_path = render(xacro.process_file(Path("include_top.xacro")))
        by_str = render(xacro.process_file("include_top.xacro"))
        assert xacro.process(Path("include_top.xacro")) == xacro.process("include_top.xacro")
    assert by_path == by_str
    absolute = render(xacro.process_file(small / "include_top.xacro"))
    assert absolute["root_toxml"] == by_str["root_toxml"]


@needs_reference
def test_non_string_mapping_values(small: Path) -> None:
    expected = reference({"op": "file", "path": "args.xacro",
                          "mappings": {"prefix": "n_", "use_sensor": "true", "count": "3", "scale": "0.5"}}, small)
    assert "error" not in expected, expected
    mappings = {"prefix": "n_", "use_sensor": True, "count": 3, "scale": 0.5}
    assert ours_file("args.xacro", small, mappings) == expected
    assert mappings == {"prefix": "n_", "use_sensor": True, "count": 3, "scale": 0.5}


def test_false_mapping_value(small: Path) -> None:
    with environment(small, clean_env()):
        text = xacro.process_file("args.xacro", mappings={"use_sensor": False}).toxml()
    assert "p_sensor" not in text and "p_base" in text


def test_repeated_calls_are_identical(small: Path) -> None:
    with environment(small, clean_env()):
        first = [render(xacro.process_file(f, mappings=m)) for f, m in SMALL_CASES.values()]
        # interleave other work: errors, other mappings, process_doc, deps
        for _ in range(2):
            raised(xacro.process_file, "undefined.xacro")
            raised(xacro.process_file, "xml_error.xacro")
            xacro.process_file("args.xacro", mappings={"prefix": "other_", "use_sensor": "true"})
            xacro.process_doc(xacro.parse(FILES["macros.xacro"]))
            xacro.process("include_top.xacro", just_deps=True)
            again = [render(xacro.process_file(f, mappings=m)) for f, m in SMALL_CASES.values()]
            assert again == first


def test_args_do_not_leak_between_calls(small: Path) -> None:
    with environment(small, clean_env()):
        default = xacro.process_file("args.xacro").toxml()
        xacro.process_file("args.xacro", mappings={"prefix": "leak_", "use_sensor": "true"})
        assert xacro.process_file("args.xacro").toxml() == default
        assert "leak_" not in default


def test_run_in_a_thread_gives_the_same_text(small: Path) -> None:
    with environment(small, clean_env()):
        main = render(xacro.process_file("include_top.xacro"))
        results: list[dict] = []
        errors: list[BaseException] = []

        def work() -> None:
            try:
                results.append(render(xacro.process_file("include_top.xacro")))
            except BaseException as exc:  # noqa: BLE001
                errors.append(exc)

        thread = threading.Thread(target=work)
        thread.start()
        thread.join(60)
    assert not errors
    assert results == [main]


def test_concurrent_threads_with_different_mappings(small: Path) -> None:
    variants = [{"prefix": f"t{i}_", "use_sensor": "true" if i % 2 else "false", "count": str(i)} for i in range(8)]
    with environment(small, clean_env()):
        sequential = [xacro.process_file("args.xacro", mappings=m).toxml() for m in variants]
        gurdy = xacro.process_file(GURDY_ROBOT / "gurdy.urdf.xacro").toxml()
        results: dict[int, str] = {}
        errors: list[BaseException] = []
        barrier = threading.Barrier(len(variants) + 1)

        def work(i: int) -> None:
            try:
                barrier.wait(30)
                for _ in range(3):
                    text = xacro.process_file("args.xacro", mappings=variants[i]).toxml()
                    assert text == sequential[i]
                results[i] = text
            except BaseException as exc:  # noqa: BLE001
                errors.append(exc)

        def gurdy_work() -> None:
            try:
                barrier.wait(30)
                results[-1] = xacro.process_file(GURDY_ROBOT / "gurdy.urdf.xacro").toxml()
            except BaseException as exc:  # noqa: BLE001
                errors.append(exc)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(len(variants))]
        threads.append(threading.Thread(target=gurdy_work))
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join(120)
    assert not errors, errors
    assert [results[i] for i in range(len(variants))] == sequential
    assert results[-1] == gurdy


# -- output streams -------------------------------------------------------------------------------

def test_clean_input_prints_nothing(small: Path, capfd: pytest.CaptureFixture[str]) -> None:
    with environment(small, clean_env()):
        xacro.process_file("macros.xacro").toxml()
        xacro.process("include_top.xacro")
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_warnings_go_to_stderr(small: Path, capfd: pytest.CaptureFixture[str]) -> None:
    with environment(small, clean_env()):
        doc = xacro.process_file("pi.xacro")
    out, err = capfd.readouterr()
    assert out == ""
    assert "redefining global symbol: pi" in err
    assert '<link name="l3"/>' in doc.toxml()


def test_module_api_names() -> None:
    for name in ("process_file", "process_doc", "process", "parse", "main", "XacroException"):
        assert callable(getattr(xacro, name)), name
    assert os.path.realpath(xacro.__file__).startswith(str(ROOT / "src" / "xacro"))


# what `import xacro` plus one process_file must not import (minidom itself is needed: the
# documents are minidom documents): each costs every script and launch file that imports it
IMPORT_FREE = ["typing", "re", "argparse", "tempfile", "threading", "yaml", "functools", "collections"]


def test_import_xacro_and_process_a_file_stays_light(tmp_path: Path) -> None:
    (tmp_path / "r.xacro").write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                                      '<xacro:property name="w" value="2"/><link name="l${w}"/></robot>')
    code = ("import sys, xacro\n"
            "text = xacro.process_file('r.xacro').toprettyxml(indent='  ')\n"
            "assert '<link name=\"l2\"/>' in text, text\n"
            f"print([m for m in {IMPORT_FREE!r} if m in sys.modules])\n")
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=clean_env(),
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout == "[]\n"
