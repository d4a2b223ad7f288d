"""Unit tests for xacrokit.lint: lint_file's findings (silent mistakes) and args_table."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from xacrokit.api import expand_file
from xacrokit.errors import XacroError
from xacrokit.lint import LintReport, args_table, lint_file

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def lint(tmp_path: Path, body: str, mappings: dict | None = None, root: str = "robot",
         name: str = "r.xacro", ns: str = NS, **kwargs: Any) -> LintReport:
    path = tmp_path / name
    path.write_text(f"<{root} {ns}>\n{body}\n</{root}>\n")
    return lint_file(str(path), mappings, **kwargs)


def messages(report: LintReport) -> list[str]:
    return [d.message for d in report.findings]


def where(diagnostic: Any) -> tuple[int, int, int | None]:
    return diagnostic.pos.line, diagnostic.pos.col, diagnostic.pos.end


LINK = "<link name='l'/>"


def test_clean_file_has_no_findings(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:property name="w" value="1"/>\n'
                            '<xacro:arg name="a" default="x"/>\n'
                            '<link name="l" v="${w}" a="$(arg a)"/>', {"a": "y"})
    assert report.findings == []
    assert '<link a="y" name="l" v="1"/>' in report.result.text


def test_all_findings_are_warnings(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:property name="unused" value="1"/>')
    assert {d.severity for d in report.findings} == {"warning"}


# -- the robot has no links ----------------------------------------------------------------------------

def test_robot_without_links(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:macro name="m"><link name="x"/></xacro:macro>')
    assert messages(report) == ["the document expands to a robot with no links"]
    finding = report.findings[0]
    assert (finding.pos.line, finding.pos.col) == (1, 1)
    assert finding.hint == "a file with only macros is a library: include it from a robot file"


def test_nested_link_counts(tmp_path: Path) -> None:
    assert lint(tmp_path, "<group><link name='x'/></group>").findings == []


def test_other_roots_need_no_links(tmp_path: Path) -> None:
    assert lint(tmp_path, "<x/>", root="sdf").findings == []


# -- unused properties and args ------------------------------------------------------------------------

def test_unused_property_located_at_its_name(tmp_path: Path) -> None:
    report = lint(tmp_path, f'  <xacro:property name="unused" value="2"/>\n{LINK}')
    assert messages(report) == ["property 'unused' is defined but never used"]
    assert where(report.findings[0]) == (2, 25, 30)


@pytest.mark.parametrize("body", [
    '<xacro:property name="p" value="1"/><link name="l" v="${p}"/>',
    # used only through another property that is used
    '<xacro:property name="p" value="1"/><xacro:property name="q" value="${p}"/><link name="${q}"/>',
    # used inside a macro that is called
    '<xacro:property name="p" value="1"/><xacro:macro name="m"><link name="${p}"/></xacro:macro><xacro:m/>',
    # used in a condition
    f'<xacro:property name="p" value="1"/><xacro:if value="${{p}}">{LINK}</xacro:if>',
    # a block property inserted
    '<xacro:property name="blk"><link name="b"/></xacro:property><xacro:insert_block name="blk"/>',
])
def test_used_properties_are_not_reported(tmp_path: Path, body: str) -> None:
    assert lint(tmp_path, body).findings == []


def test_unused_block_property_is_named_without_stars(tmp_path: Path) -> None:
    report = lint(tmp_path, f'<xacro:property name="blk"><a/></xacro:property>{LINK}')
    assert messages(report) == ["property 'blk' is defined but never used"]


def test_property_used_through_namespace(tmp_path: Path) -> None:
    (tmp_path / "lib.xacro").write_text(f'<robot {NS}><xacro:property name="p" value="1"/></robot>')
    report = lint(tmp_path, f'<xacro:include filename="lib.xacro" ns="lib"/><link name="${{lib.p}}"/>')
    assert report.findings == []


def test_unused_property_in_included_file(tmp_path: Path) -> None:
    (tmp_path / "lib.xacro").write_text(f'<robot {NS}>\n<xacro:property name="q" value="1"/></robot>')
    report = lint(tmp_path, f'<xacro:include filename="lib.xacro"/>{LINK}')
    assert messages(report) == ["property 'q' is defined but never used"]
    assert report.findings[0].pos.path.endswith("lib.xacro")
    assert where(report.findings[0])[:2] == (2, 23)


def test_unused_arg(tmp_path: Path) -> None:
    report = lint(tmp_path, f'<xacro:arg name="speed" default="1"/>{LINK}')
    assert messages(report) == ["arg 'speed' is declared but never used"]
    assert where(report.findings[0]) == (2, 18, 22)


def test_arg_used_in_a_default_counts(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:arg name="a" default="1"/><xacro:arg name="b" default="$(arg a)"/>'
                            '<link name="$(arg b)"/>')
    assert report.findings == []


# -- mappings not declared ------------------------------------------------------------------------------

def test_mapping_not_declared(tmp_path: Path) -> None:
    report = lint(tmp_path, LINK, {"extra": "1"})
    assert messages(report) == ["'extra:=…' is not declared by any <xacro:arg>"]
    assert report.findings[0].pos is None
    assert report.findings[0].hint == ('declare it with <xacro:arg name="extra" default="..."/> '
                                       "so the file documents it and has a default")


def test_mapping_used_but_not_declared(tmp_path: Path) -> None:
    report = lint(tmp_path, '<link name="$(arg extra)"/>', {"extra": "1"})
    assert messages(report) == ["'extra:=…' is used, but not declared by any <xacro:arg>"]


def test_mapping_misspelled_suggests_declared_arg(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:arg name="speed" default="1"/><link name="$(arg speed)"/>',
                  {"sped": "2"})
    assert messages(report) == ["'sped:=…' is not declared by any <xacro:arg>"]
    assert report.findings[0].hint == "did you mean 'speed'?"


# -- shadowing ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["pi", "radians", "math", "xacro", "len"])
def test_property_shadowing_a_global(tmp_path: Path, name: str) -> None:
    report = lint(tmp_path, f'<xacro:property name="{name}" value="3"/><link name="${{{name}}}"/>')
    assert messages(report) == [f"'{name}' shadows the global '{name}' of ${{}} expressions"]
    assert where(report.findings[0])[:2] == (2, 23)
    assert report.findings[0].hint == "rename it; inside its scope the math/xacro name is hidden"


def test_macro_parameter_shadowing_a_global(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:macro name="m" params="pi"><link name="${pi}"/></xacro:macro>'
                            '<xacro:m pi="1"/>')
    assert messages(report) == ["'pi' shadows the global 'pi' of ${} expressions"]


# -- unprefixed xacro tags ------------------------------------------------------------------------------

@pytest.mark.parametrize("tag, attrs", [
    ("property", 'name="p" value="1"'), ("macro", 'name="m"'), ("if", 'value="1"'),
    ("unless", 'value="0"'), ("include", 'filename="x.xacro"'), ("arg", 'name="a" default="1"'),
    ("insert_block", 'name="b"'), ("element", 'xacro:name="e"'), ("attribute", 'name="a" value="1"'),
    ("call", 'macro="m"'),
])
def test_unprefixed_xacro_tag(tmp_path: Path, tag: str, attrs: str) -> None:
    report = lint(tmp_path, f"{LINK}\n  <{tag} {attrs}/>")
    assert messages(report) == [f"<{tag}> is not a xacro tag without its prefix and is copied "
                                "to the output as is"]
    assert where(report.findings[0])[:2] == (3, 3)
    assert report.findings[0].hint == f"write <xacro:{tag} ...>"


def test_unprefixed_tag_without_its_attribute_is_not_reported(tmp_path: Path) -> None:
    """<property> without name= is taken as an ordinary element of the user's format."""
    assert lint(tmp_path, f'{LINK}<property value="1"/><if cond="1"/>').findings == []


def test_unprefixed_tags_only_in_files_using_xacro(tmp_path: Path) -> None:
    report = lint(tmp_path, f'{LINK}<property name="p" value="1"/>', ns="")
    assert report.findings == []


# -- forgotten ${} ----------------------------------------------------------------------------------------

def test_attribute_naming_a_property(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:property name="width" value="1"/>\n'
                            '<link name="l" size=" width " w="${width}"/>')
    assert messages(report) == ["the value ' width ' of size= is the name of a property"]
    assert where(report.findings[0]) == (3, 22, 28)
    assert report.findings[0].hint == 'write "${width}" to use the property\'s value'


def test_xacro_tag_attributes_are_not_forgotten_expressions(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:property name="p" value="1"/>'
                            '<xacro:property name="q" value="p"/><link name="${q}"/>')
    assert messages(report) == ["property 'p' is defined but never used"]


# -- order and the result ---------------------------------------------------------------------------------

def test_findings_are_sorted_by_position_then_unlocated(tmp_path: Path) -> None:
    report = lint(tmp_path, '<xacro:arg name="b" default="1"/>\n'
                            '<xacro:property name="a" value="1"/>\n' + LINK, {"zz": "1"})
    assert messages(report) == ["arg 'b' is declared but never used",
                                "property 'a' is defined but never used",
                                "'zz:=…' is not declared by any <xacro:arg>"]


def test_lint_failing_expansion_raises(tmp_path: Path) -> None:
    with pytest.raises(XacroError, match="name 'nope' is not defined"):
        lint(tmp_path, '<link name="${nope}"/>')


def test_lint_passes_options_on(tmp_path: Path) -> None:
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "p.xacro").write_text(f"<robot {NS}>{LINK}</robot>")
    report = lint(tmp_path, '<xacro:include filename="$(find pkg)/p.xacro"/>',
                  packages={"pkg": str(tmp_path / "pkg")})
    assert report.findings == []


# -- args_table --------------------------------------------------------------------------------------------

def test_args_table_in_declaration_order(tmp_path: Path) -> None:
    path = tmp_path / "a.xacro"
    path.write_text(f'<robot {NS}>\n  <xacro:arg name="b" default="$(arg a)x"/>\n'
                    '  <xacro:arg name="a" default="1"/>\n</robot>')
    # `b`'s default refers to `a`, declared later: pass `a` so the default can be evaluated
    result = expand_file(str(path), {"a": "9"})
    assert args_table(result) == [("b", "$(arg a)x", f"{path}:2:3"), ("a", "1", f"{path}:3:3")]


def test_args_table_empty(tmp_path: Path) -> None:
    path = tmp_path / "n.xacro"
    path.write_text("<robot/>")
    assert args_table(expand_file(str(path))) == []
