"""Unit tests for xacrokit.source: source files, positions and the macro/include stack."""

from __future__ import annotations

import pytest

from xacrokit.source import Frame, Pos, SourceFile

TEXT = "first\nsecond line\n\nlast"


@pytest.fixture
def source() -> SourceFile:
    return SourceFile("robot.xacro", TEXT)


# -- SourceFile ----------------------------------------------------------------------------

@pytest.mark.parametrize("line, text", [(1, "first"), (2, "second line"), (3, ""), (4, "last")])
def test_line_text(source: SourceFile, line: int, text: str) -> None:
    """line_text gives a 1-based line without its newline."""
    assert source.line_text(line) == text


@pytest.mark.parametrize("line", [0, -1, 5, 100])
def test_line_text_out_of_range_is_empty(source: SourceFile, line: int) -> None:
    """Lines outside the file are empty text."""
    assert source.line_text(line) == ""


def test_line_count(source: SourceFile) -> None:
    """One line per newline, plus the last one."""
    assert source.line_count() == 4
    assert SourceFile("x", "a\n").line_count() == 2
    assert SourceFile("x", "").line_count() == 1


def test_line_text_strips_carriage_return() -> None:
    """A \\r before the newline is not part of the line."""
    crlf = SourceFile("x", "a\r\nb\r\n")
    assert (crlf.line_text(1), crlf.line_text(2)) == ("a", "b")


@pytest.mark.parametrize("line, col, offset", [(1, 1, 0), (1, 5, 4), (2, 1, 6), (2, 8, 13),
                                               (3, 1, 18), (4, 1, 19), (4, 4, 22)])
def test_offset(source: SourceFile, line: int, col: int, offset: int) -> None:
    """offset() is the character index of a 1-based line and column."""
    assert source.offset(line, col) == offset
    assert TEXT[offset] == source.line_text(line)[col - 1:col] or TEXT[offset] == "\n"


def test_offset_clamps_line_and_column(source: SourceFile) -> None:
    """Lines are clamped to the file and columns to at least 1."""
    assert source.offset(0, 1) == 0
    assert source.offset(99, 1) == source.offset(4, 1)
    assert source.offset(2, 0) == source.offset(2, 1)


@pytest.mark.parametrize("offset, position", [(0, (1, 1)), (4, (1, 5)), (5, (1, 6)), (6, (2, 1)),
                                              (18, (3, 1)), (19, (4, 1)), (22, (4, 4))])
def test_position(source: SourceFile, offset: int, position: tuple[int, int]) -> None:
    """position() is the 1-based line and column of an offset (a newline ends its line)."""
    assert source.position(offset) == position


def test_offset_position_round_trip(source: SourceFile) -> None:
    """Every offset maps to a position and back to itself."""
    for offset in range(len(TEXT)):
        assert source.offset(*source.position(offset)) == offset


def test_position_offset_round_trip(source: SourceFile) -> None:
    """Every (line, column) inside a line maps to an offset and back."""
    for line in range(1, source.line_count() + 1):
        for col in range(1, len(source.line_text(line)) + 1):
            assert source.position(source.offset(line, col)) == (line, col)


def test_position_at_end_of_text(source: SourceFile) -> None:
    """The offset just past the text is after the last character of the last line."""
    assert source.position(len(TEXT)) == (4, 5)


def test_source_repr() -> None:
    """repr names the path."""
    assert repr(SourceFile("a.xacro", "")) == "SourceFile('a.xacro')"


# -- Pos -----------------------------------------------------------------------------------

def test_pos_str_is_path_line_col(source: SourceFile) -> None:
    """A position prints as path:line:col (the span end is not shown)."""
    assert str(Pos(source, 3, 7)) == "robot.xacro:3:7"
    assert str(Pos(source, 3, 7, end=9)) == "robot.xacro:3:7"
    assert Pos(source, 1, 2).path == "robot.xacro"


def test_pos_without_file() -> None:
    """A position in a string without a file says <string>."""
    assert str(Pos(None, 1, 2)) == "<string>:1:2"
    assert Pos(None, 1, 2).path == "<string>"


def test_pos_equality_and_hash(source: SourceFile) -> None:
    """Positions are equal for the same file object, line and column; the end is ignored."""
    other = SourceFile("robot.xacro", TEXT)
    assert Pos(source, 1, 2) == Pos(source, 1, 2, end=5)
    assert hash(Pos(source, 1, 2)) == hash(Pos(source, 1, 2, end=5))
    assert Pos(source, 1, 2) != Pos(source, 1, 3)
    assert Pos(source, 1, 2) != Pos(other, 1, 2)   # same path, different file object
    assert Pos(source, 1, 2) != "robot.xacro:1:2"
    assert len({Pos(source, 1, 2), Pos(source, 1, 2)}) == 1


# -- Frame ---------------------------------------------------------------------------------

def test_frame_depth_and_chain(source: SourceFile) -> None:
    """Frames link outwards; chain() is innermost first and depth counts the frames."""
    include = Frame("include", "arm.xacro", Pos(source, 1, 1), None, None)
    macro = Frame("macro", "link", Pos(source, 2, 3), Pos(source, 4, 1), include)
    inner = Frame("macro", "visual", Pos(source, 3, 5), Pos(source, 4, 2), macro)
    assert (include.depth, macro.depth, inner.depth) == (1, 2, 3)
    assert inner.chain() == [inner, macro, include]
    assert include.chain() == [include]


def test_frame_macro_depth(source: SourceFile) -> None:
    """macro_depth counts only macro frames."""
    outer = Frame("macro", "a", None, None, None)
    include = Frame("include", "b.xacro", None, None, outer)
    inner = Frame("macro", "c", None, None, include)
    assert inner.macro_depth() == 2
    assert include.macro_depth() == 1


def test_frame_repr(source: SourceFile) -> None:
    """repr shows the kind, name and call site."""
    frame = Frame("macro", "leg", Pos(source, 2, 3), None, None)
    assert repr(frame) == "Frame(macro 'leg' at robot.xacro:2:3)"
