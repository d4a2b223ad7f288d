"""Unit tests for xacrokit.errors: XacroError, the gcc-style rendering, excerpts, stacks, hints."""

from __future__ import annotations

import pytest

from xacrokit.errors import (STACK_HEAD, STACK_TAIL, Diagnostic, InternalError, XacroError,
                             did_you_mean, excerpt, fail, render_stack)
from xacrokit.source import Frame, Pos, SourceFile

TEXT = "<robot>\n  <link name=\"${foo}\"/>\n\t<joint name=\"${x}\"/>\n</robot>\n"


@pytest.fixture
def source() -> SourceFile:
    return SourceFile("robot.xacro", TEXT)


def macro_frame(name: str, call: Pos | None, defined: Pos | None,
                parent: Frame | None = None) -> Frame:
    return Frame("macro", name, call, defined, parent)


# -- XacroError fields -------------------------------------------------------------------------

def test_error_fields_from_position(source: SourceFile) -> None:
    """file/line/column come from the position; the rest is kept as given."""
    cause = ValueError("inner")
    err = XacroError("boom", Pos(source, 2, 15), hint="fix it", notes=["a note"], cause=cause)
    assert err.message == "boom"
    assert (err.file, err.line, err.column) == ("robot.xacro", 2, 15)
    assert err.hint == "fix it"
    assert err.notes == ["a note"]
    assert err.cause is cause
    assert err.frame is None and err.stack == []
    assert err.span is None and err.snippet is None
    assert err.via_property is False and err.used_at is False
    assert err.args == ("boom",)


def test_error_without_position() -> None:
    """Without a position the location fields are None and str() is the bare message."""
    err = XacroError("no place")
    assert (err.file, err.line, err.column) == (None, None, None)
    assert str(err) == "no place"
    assert err.notes == []


def test_error_str_is_one_line_with_location(source: SourceFile) -> None:
    """str(err) is `file:line:col: message`, without 'error:' and without excerpt."""
    err = XacroError("boom", Pos(source, 2, 15))
    assert str(err) == "robot.xacro:2:15: boom"


def test_error_pos_without_file_names_string() -> None:
    """A position without a SourceFile is shown as '<string>'."""
    err = XacroError("boom", Pos(None, 3, 4))
    assert err.file == "<string>"
    assert str(err) == "<string>:3:4: boom"
    assert err.render() == "<string>:3:4: error: boom"   # no excerpt without the text


def test_notes_list_is_copied() -> None:
    """The caller's notes list is not shared with the error (errors append notes later)."""
    notes = ["one"]
    err = XacroError("m", notes=notes)
    err.notes.append("two")
    assert notes == ["one"]


def test_error_is_an_exception_and_raisable() -> None:
    with pytest.raises(XacroError, match="^boom$"):
        raise XacroError("boom")


# -- located() -------------------------------------------------------------------------------

def test_located_attaches_position_and_stack_when_missing(source: SourceFile) -> None:
    frame = macro_frame("leg", Pos(source, 2, 3), Pos(source, 1, 1))
    err = XacroError("m")
    assert err.located(Pos(source, 2, 3), frame) is err
    assert (err.line, err.column) == (2, 3)
    assert err.frame is frame


def test_located_keeps_more_precise_position(source: SourceFile) -> None:
    """An error that already has a position keeps it; only a missing stack is filled in."""
    frame = macro_frame("leg", Pos(source, 2, 3), None)
    err = XacroError("m", Pos(source, 3, 8))
    err.located(Pos(source, 1, 1), frame)
    assert (err.line, err.column) == (3, 8)
    assert err.frame is frame


def test_located_keeps_existing_stack(source: SourceFile) -> None:
    first = macro_frame("a", Pos(source, 2, 3), None)
    second = macro_frame("b", Pos(source, 3, 2), None)
    err = XacroError("m", Pos(source, 3, 8), stack=first)
    err.located(Pos(source, 1, 1), second)
    assert err.frame is first


def test_located_with_nothing_changes_nothing() -> None:
    err = XacroError("m")
    err.located(None, None)
    assert err.pos is None and err.frame is None


# -- render(): headline and order of parts -----------------------------------------------------

def test_render_headline_and_excerpt(source: SourceFile) -> None:
    """`file:line:col: error: message`, then the quoted line and a caret under the column."""
    err = XacroError("name 'foo' is not defined", Pos(source, 2, 15))
    assert err.render() == (
        "robot.xacro:2:15: error: name 'foo' is not defined\n"
        "    2 |   <link name=\"${foo}\"/>\n"
        "      |               ^")


def test_render_span_with_tildes(source: SourceFile) -> None:
    """A position with an end column underlines the span: caret then tildes up to `end`."""
    err = XacroError("bad", Pos(source, 2, 15, 20))
    lines = err.render().splitlines()
    assert lines[1] == "    2 |   <link name=\"${foo}\"/>"
    assert lines[2] == "      |               ^~~~~~"
    quoted = lines[1][len("    2 | "):]
    marker = lines[2][len("      | "):]
    assert quoted[marker.index("^"): len(marker)] == "${foo}"


def test_render_order_notes_stack_hint(source: SourceFile) -> None:
    """After the excerpt: notes, then the stack (innermost first), then the hint, each indented."""
    outer = macro_frame("body", Pos(source, 4, 1), Pos(source, 1, 1))
    inner = macro_frame("leg", Pos(source, 3, 2), Pos(source, 2, 3), outer)
    err = XacroError("bad", Pos(source, 2, 15), stack=inner, hint="do this",
                     notes=["when evaluating expression 'foo'"])
    assert err.render().splitlines() == [
        "robot.xacro:2:15: error: bad",
        "    2 |   <link name=\"${foo}\"/>",
        "      |               ^",
        "  when evaluating expression 'foo'",
        "  in macro 'leg' (defined at robot.xacro:2:3)",
        "  called from robot.xacro:3:2",
        "  in macro 'body' (defined at robot.xacro:1:1)",
        "  called from robot.xacro:4:1",
        "  hint: do this",
    ]


def test_render_without_position_is_headline_and_hint() -> None:
    err = XacroError("Undefined substitution argument x", hint="pass x:=VALUE")
    assert err.render() == "error: Undefined substitution argument x\n  hint: pass x:=VALUE"


def test_empty_hint_is_not_rendered() -> None:
    assert XacroError("m", hint="").render() == "error: m"


# -- excerpt() ------------------------------------------------------------------------------------

def test_excerpt_keeps_tabs_so_caret_lines_up(source: SourceFile) -> None:
    """Tabs before the column are copied into the caret line (a terminal expands both alike)."""
    lines = excerpt(Pos(source, 3, 14, 17))
    assert lines == ["    3 | \t<joint name=\"${x}\"/>",
                     "      | \t            ^~~~"]


def test_excerpt_tab_inside_span_counts_one() -> None:
    source = SourceFile("t", "ab\tcd")
    assert excerpt(Pos(source, 1, 2, 4)) == ["    1 | ab\tcd", "      |  ^~~"]


def test_excerpt_wide_characters_take_two_columns() -> None:
    """CJK characters before the caret take two columns each, and two inside the span."""
    source = SourceFile("t", '<a name="机器人${x}"/>')
    # the '$' is the 13th character; 机器人 are at columns 10-12
    lines = excerpt(Pos(source, 1, 13, 16))
    assert lines[0] == '    1 | <a name="机器人${x}"/>'
    assert lines[1] == "      | " + " " * 9 + " " * 6 + "^~~~"
    wide = excerpt(Pos(source, 1, 10, 12))
    assert wide[1] == "      | " + " " * 9 + "^" + "~" * 5   # three wide characters: six columns


def test_excerpt_fullwidth_form_is_wide() -> None:
    source = SourceFile("t", "ＡＢx")   # fullwidth latin letters: east-asian width 'F'
    assert excerpt(Pos(source, 1, 3))[1] == "      |     ^"


def test_excerpt_gutter_width_follows_line_number() -> None:
    """The gutter is as wide as the line number; the caret line pads it with spaces."""
    source = SourceFile("t", "\n" * 11 + "  <x/>")
    assert excerpt(Pos(source, 12, 3)) == ["    12 |   <x/>", "       |   ^"]


def test_excerpt_end_not_after_col_is_one_caret(source: SourceFile) -> None:
    for end in (None, 15, 10):
        assert excerpt(Pos(source, 2, 15, end))[1] == "      |               ^"


def test_excerpt_of_empty_line_inside_file() -> None:
    """An empty line that exists is still quoted."""
    source = SourceFile("t", "a\n\nb")
    assert excerpt(Pos(source, 2, 1)) == ["    2 | ", "      | ^"]


def test_excerpt_line_past_end_of_file_is_omitted(source: SourceFile) -> None:
    assert excerpt(Pos(source, 99, 1)) == []


def test_excerpt_needs_a_source() -> None:
    assert excerpt(None) == []
    assert excerpt(Pos(None, 1, 1)) == []


def test_excerpt_strips_carriage_return() -> None:
    source = SourceFile("t", "abc\r\ndef")
    assert excerpt(Pos(source, 1, 2))[0] == "    1 | abc"


# -- the stack ----------------------------------------------------------------------------------

def test_render_stack_include_and_macro_frames(source: SourceFile) -> None:
    """Include frames say where the file was included; macro frames where defined and called."""
    include = Frame("include", "inc.xacro", Pos(source, 2, 3), None, None)
    macro = macro_frame("leg", Pos(source, 3, 2), None, include)
    assert render_stack(macro) == [
        "  in macro 'leg'",                  # no definition position: no parenthesis
        "  called from robot.xacro:3:2",
        "  included from robot.xacro:2:3",
    ]


def test_render_stack_frames_without_call_position(source: SourceFile) -> None:
    include = Frame("include", "inc.xacro", None, None, None)
    macro = macro_frame("leg", None, Pos(source, 1, 1), include)
    assert render_stack(macro) == ["  in macro 'leg' (defined at robot.xacro:1:1)"]


def test_render_stack_none() -> None:
    assert render_stack(None) == []


def chain(source: SourceFile, count: int) -> Frame:
    """`count` nested macro frames m0 (outermost) … m{count-1} (innermost), each called on line i+1."""
    frame = None
    for i in range(count):
        frame = macro_frame(f"m{i}", Pos(source, i + 1, 1), None, frame)
    assert frame is not None
    return frame


def test_stack_limits_are_four_and_two() -> None:
    assert (STACK_HEAD, STACK_TAIL) == (4, 2)


def test_stack_of_six_frames_is_not_trimmed(source: SourceFile) -> None:
    """Up to 12 lines (six macro frames) are shown in full."""
    lines = render_stack(chain(source, 6))
    assert len(lines) == 12
    assert not any("more" in line for line in lines)


def test_long_stack_is_trimmed_keeping_head_and_tail(source: SourceFile) -> None:
    """More lines than that: the first 8 lines, '… N more', the last 4."""
    lines = render_stack(chain(source, 10))   # 20 lines
    assert len(lines) == 8 + 1 + 4
    assert lines[0] == "  in macro 'm9'"
    assert lines[1] == "  called from robot.xacro:10:1"
    assert lines[7] == "  called from robot.xacro:7:1"
    assert lines[8] == "  … 8 more"
    assert lines[9:] == ["  in macro 'm1'", "  called from robot.xacro:2:1",
                         "  in macro 'm0'", "  called from robot.xacro:1:1"]


def test_error_stack_property_is_untrimmed(source: SourceFile) -> None:
    """XacroError.stack (for API users) has every frame; render() trims."""
    err = XacroError("m", Pos(source, 1, 1), stack=chain(source, 10))
    assert len(err.stack) == 20
    assert err.stack[0] == "  in macro 'm9'"
    assert "  … 8 more" in err.render().splitlines()


# -- did_you_mean --------------------------------------------------------------------------------

def test_did_you_mean_closest() -> None:
    assert did_you_mean("widht", ["height", "width", "length"]) == "did you mean 'width'?"


def test_did_you_mean_nothing_close() -> None:
    assert did_you_mean("zzz", ["width", "height"]) is None
    assert did_you_mean("width", []) is None


def test_did_you_mean_accepts_any_iterable() -> None:
    assert did_you_mean("lenght", (n for n in ["length"])) == "did you mean 'length'?"
    assert did_you_mean("lenght", {"length": 1}) == "did you mean 'length'?"


# -- Diagnostic ----------------------------------------------------------------------------------

def test_warning_diagnostic_renders_like_an_error(source: SourceFile) -> None:
    warning = Diagnostic("warning", "unused", Pos(source, 2, 3, 6), hint="remove it")
    assert warning.headline() == "robot.xacro:2:3: warning: unused"
    assert warning.render() == ("robot.xacro:2:3: warning: unused\n"
                                "    2 |   <link name=\"${foo}\"/>\n"
                                "      |   ^~~~\n"
                                "  hint: remove it")


def test_diagnostic_without_position() -> None:
    note = Diagnostic("note", "current location")
    assert note.render() == "note: current location"
    assert note.notes == [] and note.stack is None and note.hint is None


def test_error_diagnostic_carries_everything(source: SourceFile) -> None:
    frame = macro_frame("leg", Pos(source, 3, 2), None)
    err = XacroError("bad", Pos(source, 2, 15), stack=frame, hint="h", notes=["n"])
    diagnostic = err.diagnostic()
    assert diagnostic.severity == "error"
    assert (diagnostic.message, diagnostic.pos, diagnostic.stack, diagnostic.hint,
            diagnostic.notes) == ("bad", err.pos, frame, "h", ["n"])
    assert diagnostic.render() == err.render()


# -- InternalError and fail() ------------------------------------------------------------------

def test_internal_error(source: SourceFile) -> None:
    """A bug of ours is still an XacroError, located, with a report-it hint and the cause."""
    exc = KeyError("k")
    frame = macro_frame("leg", Pos(source, 3, 2), None)
    err = InternalError(exc, Pos(source, 2, 3), frame)
    assert isinstance(err, XacroError)
    assert err.message == "internal error: KeyError: 'k'"
    assert err.cause is exc
    assert err.frame is frame
    assert (err.line, err.column) == (2, 3)
    assert "bug in xacrokit" in err.hint
    assert err.render().startswith("robot.xacro:2:3: error: internal error: KeyError: 'k'\n")


def test_fail_raises_with_all_fields(source: SourceFile) -> None:
    frame = macro_frame("leg", Pos(source, 3, 2), None)
    cause = OSError("x")
    with pytest.raises(XacroError) as info:
        fail("msg", Pos(source, 2, 3), stack=frame, hint="h", notes=["n"], cause=cause)
    err = info.value
    assert type(err) is XacroError
    assert (err.message, err.line, err.column, err.frame, err.hint, err.notes, err.cause) == (
        "msg", 2, 3, frame, "h", ["n"], cause)


def test_fail_minimal() -> None:
    with pytest.raises(XacroError) as info:
        fail("only a message")
    assert info.value.pos is None and info.value.hint is None and info.value.notes == []
