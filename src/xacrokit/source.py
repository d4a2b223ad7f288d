"""Source files and positions: every node knows the file, line and column it came from."""

from __future__ import annotations


class SourceFile:
    """One input file (or string): the path as the user gave it and its text, for excerpts."""

    __slots__ = ("path", "text", "_line_starts")

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.text = text
        self._line_starts: list[int] | None = None

    def line_count(self) -> int:
        return len(self._starts())

    def line_text(self, line: int) -> str:
        """The text of 1-based `line` without its newline ('' when out of range)."""
        starts = self._starts()
        if line < 1 or line > len(starts):
            return ""
        begin = starts[line - 1]
        end = starts[line] - 1 if line < len(starts) else len(self.text)
        return self.text[begin:end].rstrip("\r")

    def offset(self, line: int, col: int) -> int:
        """Character offset of a 1-based line/column."""
        starts = self._starts()
        line = min(max(line, 1), len(starts))
        return starts[line - 1] + max(col, 1) - 1

    def position(self, offset: int) -> tuple[int, int]:
        """1-based (line, column) of a character offset."""
        import bisect   # only when a message needs a position: its import costs start-up
        starts = self._starts()
        index = bisect.bisect_right(starts, offset) - 1
        return index + 1, offset - starts[index] + 1

    def _starts(self) -> list[int]:
        if self._line_starts is None:
            starts = [0]
            find = self.text.find
            at = find("\n")
            while at >= 0:
                starts.append(at + 1)
                at = find("\n", at + 1)
            self._line_starts = starts
        return self._line_starts

    def __repr__(self) -> str:
        return f"SourceFile({self.path!r})"


class Pos:
    """A 1-based line and column in a source file; `end` optionally marks the span's last column."""

    __slots__ = ("file", "line", "col", "end")

    def __init__(self, file: SourceFile | None, line: int, col: int, end: int | None = None) -> None:
        self.file = file
        self.line = line
        self.col = col
        self.end = end

    @property
    def path(self) -> str:
        return self.file.path if self.file is not None else "<string>"

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.col}"

    def __repr__(self) -> str:
        return f"Pos({self})"

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Pos) and self.file is other.file
                and (self.line, self.col) == (other.line, other.col))

    def __hash__(self) -> int:
        return hash((id(self.file), self.line, self.col))


class Frame:
    """One entry of the macro/include stack: a linked list from the innermost frame outwards."""

    __slots__ = ("kind", "name", "call", "defined", "parent", "depth")

    def __init__(self, kind: str, name: str, call: Pos | None, defined: Pos | None,
                 parent: Frame | None) -> None:
        self.kind = kind          # "macro" or "include"
        self.name = name          # macro name, or the included file's path
        self.call = call          # where the macro was called / the file was included
        self.defined = defined    # where the macro is defined (macro frames only)
        self.parent = parent
        self.depth = parent.depth + 1 if parent is not None else 1

    def chain(self) -> list[Frame]:
        """This frame and all enclosing ones, innermost first."""
        frames: list[Frame] = []
        frame: Frame | None = self
        while frame is not None:
            frames.append(frame)
            frame = frame.parent
        return frames

    def macro_depth(self) -> int:
        return sum(1 for f in self.chain() if f.kind == "macro")

    def __repr__(self) -> str:
        return f"Frame({self.kind} {self.name!r} at {self.call})"
