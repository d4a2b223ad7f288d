"""Errors and warnings: one exception type, one `fail()` helper, one gcc-style rendering."""

from __future__ import annotations

TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Iterable, NoReturn

from .source import Frame, Pos

STACK_HEAD = 4   # frames shown before "… N more"
STACK_TAIL = 2   # frames shown after it


class Diagnostic:
    """A located message: `file:line:col: severity: message`, an excerpt, the stack and a hint."""

    def __init__(self, severity: str, message: str, pos: Pos | None = None,
                 stack: Frame | None = None, hint: str | None = None,
                 notes: list[str] | None = None) -> None:
        self.severity = severity
        self.message = message
        self.pos = pos
        self.stack = stack
        self.hint = hint
        self.notes = list(notes or [])

    def headline(self) -> str:
        where = f"{self.pos}: " if self.pos is not None else ""
        return f"{where}{self.severity}: {self.message}"

    def render(self) -> str:
        lines = [self.headline()]
        lines.extend(excerpt(self.pos))
        lines.extend(f"  {note}" for note in self.notes)
        lines.extend(render_stack(self.stack))
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)


class XacroError(Exception):
    """A problem with the user's input, located in their files.

    `file`, `line`, `column` say where; `stack` is the macro/include chain (innermost first,
    as text lines); `hint` says how to fix it. `str(err)` is the one-line form.
    """

    def __init__(self, message: str, pos: Pos | None = None, stack: Frame | None = None,
                 hint: str | None = None, notes: list[str] | None = None,
                 cause: BaseException | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.pos = pos
        self.frame = stack
        self.hint = hint
        self.notes = list(notes or [])
        self.cause = cause
        self.span: tuple[int, int | None] | None = None   # offset/length inside the evaluated text
        self.snippet: str | None = None   # the failing ${...} or $(...) as written, to find it again
        self.via_property = False   # raised while evaluating a lazy property (located at its definition)
        self.used_at = False        # the use site has been noted

    @property
    def file(self) -> str | None:
        return self.pos.path if self.pos is not None else None

    @property
    def line(self) -> int | None:
        return self.pos.line if self.pos is not None else None

    @property
    def column(self) -> int | None:
        return self.pos.col if self.pos is not None else None

    @property
    def stack(self) -> list[str]:
        return render_stack(self.frame, trim=False)

    def located(self, pos: Pos | None, stack: Frame | None) -> XacroError:
        """Attach a position and stack unless a more precise one is already known."""
        if self.pos is None and pos is not None:
            self.pos = pos
            if self.frame is None:
                self.frame = stack
        elif self.frame is None and stack is not None and self.pos is not None:
            self.frame = stack
        return self

    def diagnostic(self) -> Diagnostic:
        return Diagnostic("error", self.message, self.pos, self.frame, self.hint, self.notes)

    def render(self) -> str:
        return self.diagnostic().render()

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}" if self.pos is not None else self.message


class InternalError(XacroError):
    """A bug in xacrokit (not in the user's input), reported with the location being processed."""

    def __init__(self, exc: BaseException, pos: Pos | None, stack: Frame | None) -> None:
        super().__init__(f"internal error: {type(exc).__name__}: {exc}", pos, stack,
                         hint="this is a bug in xacrokit, not in your file; please report it "
                              "with the input that triggers it (run with -vv for the traceback)",
                         cause=exc)


def fail(message: str, pos: Pos | None = None, *, stack: Frame | None = None,
         hint: str | None = None, notes: list[str] | None = None,
         cause: BaseException | None = None) -> NoReturn:
    """Raise the user-facing error for one failure site."""
    raise XacroError(message, pos, stack, hint, notes, cause)


def excerpt(pos: Pos | None) -> list[str]:
    """The quoted source line with a caret under the column (and a tilde run over the span)."""
    if pos is None or pos.file is None:
        return []
    text = pos.file.line_text(pos.line)
    if not text and pos.line > pos.file.line_count():
        return []
    gutter = str(pos.line)
    pad = " " * len(gutter)
    # Tabs are kept in the quoted line and wide characters take two columns, so the caret
    # lines up under the right character in a terminal.
    lead = "".join("\t" if ch == "\t" else " " * _width(ch) for ch in text[: max(pos.col - 1, 0)])
    width = 1
    if pos.end is not None and pos.end > pos.col:
        width = sum(_width(ch) for ch in text[pos.col - 1: pos.end]) or 1
    marker = "^" + "~" * (width - 1)
    return [f"    {gutter} | {text}", f"    {pad} | {lead}{marker}"]


def _width(char: str) -> int:
    if char.isascii():
        return 1
    import unicodedata   # only for a message quoting non-ASCII text
    return 2 if unicodedata.east_asian_width(char) in ("W", "F") else 1


def did_you_mean(name: str, candidates: Iterable[str]) -> str | None:
    """'did you mean 'x'?' for the closest candidate, if one is close enough."""
    import difflib   # only when an error needs a suggestion
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f"did you mean '{close[0]}'?" if close else None


def render_stack(frame: Frame | None, trim: bool = True) -> list[str]:
    """`in macro 'leg' (defined at …)` / `called from …` / `included from …`, innermost first."""
    lines: list[str] = []
    for f in frame.chain() if frame is not None else []:
        if f.kind == "macro":
            defined = f" (defined at {f.defined})" if f.defined is not None else ""
            lines.append(f"in macro '{f.name}'{defined}")
            if f.call is not None:
                lines.append(f"called from {f.call}")
        elif f.call is not None:
            lines.append(f"included from {f.call}")
    if trim and len(lines) > 2 * (STACK_HEAD + STACK_TAIL):
        head, tail = lines[: 2 * STACK_HEAD], lines[-2 * STACK_TAIL:]
        hidden = len(lines) - len(head) - len(tail)
        lines = head + [f"… {hidden} more"] + tail
    return [f"  {line}" for line in lines]
