"""The Python API: process a file or a string and get exactly the text the command line prints."""

from __future__ import annotations

import os
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Mapping

from .context import UNTRUSTED_LIMITS, Context, Options
from .deepstack import pause_gc, resume_gc, run_deep, run_here_begin, run_here_end
from .dom import Document
from .errors import Diagnostic, InternalError, XacroError, fail
from .expander import Expander
from .loader import parse_shared, read_known
from .packages import PackageResolver
from .serializer import SerializeError, banner, serialize
from .source import SourceFile

PathLike = "str | os.PathLike[str]"


class Result:
    """Everything one run produced: the expanded document, its text, the files it read, diagnostics."""

    def __init__(self, document: Document, input_name: str, context: Context,
                 diagnostics: list[Diagnostic]) -> None:
        self.document = document
        self.input_name = input_name
        self.context = context
        self.diagnostics = diagnostics
        self._text: str | None = None

    @property
    def text(self) -> str:
        if self._text is None:
            try:
                options = self.context.options
                self._text = serialize(self.document, limit=options.max_output_bytes,
                                       reuse=options.trusted)
            except SerializeError as exc:
                fail(str(exc))
        return self._text

    @property
    def deps(self) -> list[str]:
        """The files the document depends on (includes and YAML), sorted, without duplicates."""
        return sorted(set(self.context.deps))

    @property
    def args(self) -> dict[str, str]:
        return dict(self.context.args)


def expand_file(path: Any, mappings: Mapping[str, Any] | None = None, *,
                packages: Mapping[str, Any] | None = None, root_dir: Any = None,
                on_warning: Callable[[Diagnostic], None] | None = None,
                options: Options | None = None, observer: Any = None, text_only: bool = False,
                prewrite: bool = False, **settings: Any) -> Result:
    """Expand a xacro file; raises XacroError (with file, line, column and stack) on bad input.

    With `text_only`, the caller reads the result's text (and deps, args, diagnostics) but
    never changes its document: parts of the source that expand to copies of themselves are
    then put into the document as they are (shared with later runs), not copied. With
    `prewrite` too, the caller reads nothing of the document: compiled subtrees may then hold
    their text already written (dom.Written) instead of elements.
    """
    name = os.fspath(path)
    options = _options(options, root_dir, settings)
    opened = os.path.join(options.root_dir or os.curdir, name)
    try:
        source = read_known(opened, name, options.record)
    except OSError as exc:
        fail(f"{exc.strerror or 'cannot read file'}: {name}",
             hint="check the path; relative paths are taken from the current directory"
             + (" (--root-dir)" if options.root_dir else ""))
    return _expand(source, name, mappings, packages, options, on_warning, opened, observer, text_only,
                   prewrite)


def expand_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None, *,
                  packages: Mapping[str, Any] | None = None, root_dir: Any = None,
                  on_warning: Callable[[Diagnostic], None] | None = None,
                  options: Options | None = None, observer: Any = None, text_only: bool = False,
                  prewrite: bool = False, **settings: Any) -> Result:
    """Expand xacro text; `filename` (if given) names it in messages and anchors relative paths.
    `text_only`, `prewrite`: as for expand_file."""
    name = os.fspath(filename) if filename is not None else None
    options = _options(options, root_dir, settings)
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    source = SourceFile(name or "<string>", text)
    opened = os.path.join(options.root_dir or os.curdir, name) if name else None
    return _expand(source, name, mappings, packages, options, on_warning, opened, observer, text_only,
                   prewrite)


def process_file(path: Any, mappings: Mapping[str, Any] | None = None, **kwargs: Any) -> str:
    """The expanded XML text of a file, exactly as `xacro FILE` prints it."""
    return _text_of(expand_file, path, mappings, **kwargs)


def process_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None,
                   **kwargs: Any) -> str:
    """The expanded XML text of a string (the banner names `filename`, or '<string>')."""
    return _text_of(expand_string, text, filename, mappings, **kwargs)


def _text_of(expand: Callable[..., Result], *args: Any, **kwargs: Any) -> str:
    """The text of a run whose text alone is wanted, made with the cyclic collector paused (as
    during the expansion) until its document is written and freed: a collection while writing
    would walk every object the expansion made (the whole document is in the youngest
    generation), and with many included files that walk, not the writing, grows faster than
    the document."""
    paused = pause_gc()
    try:
        # `.text` drops the Result (and its document) before the collector resumes
        return expand(*args, text_only=True, prewrite=True, **kwargs).text
    finally:
        resume_gc(paused)


def _options(options: Options | None, root_dir: Any, settings: dict[str, Any]) -> Options:
    """Options from an Options object and keyword settings; untrusted runs get tighter limits."""
    given = {k: v for k, v in settings.items() if v is not None}
    if "allow_dirs" in given:
        given["allow_dirs"] = tuple(os.fspath(d) for d in given["allow_dirs"])
    base = dict(vars(options)) if options else {}
    if not given.get("trusted", base.get("trusted", True)):
        for name, value in UNTRUSTED_LIMITS.items():
            if name not in given and (options is None or name not in vars(options)):
                base[name] = value
    options = Options(**{**base, **given})
    if root_dir is not None:
        options.root_dir = os.fspath(root_dir)
    return options


def _expand(source: SourceFile, name: str | None, mappings: Mapping[str, Any] | None,
            packages: Mapping[str, Any] | None, options: Options,
            on_warning: Callable[[Diagnostic], None] | None, opened: str | None,
            observer: Any = None, text_only: bool = False, prewrite: bool = False) -> Result:
    explicit = {k: os.fspath(v) for k, v in (packages or {}).items()}
    # An expansion is tried in the caller's thread first (deepstack.run_here_begin): it is
    # faster there. Its messages are held back, and if it fails in any way (a RecursionError
    # may have become any error), it is done again on a big stack, whose outcome is the one
    # reported. Runs watched by an observer go to the big stack at once (it would see both).
    here = run_here_begin() if observer is None else None
    if here is not None:
        held: list[Diagnostic] = []
        recorded = options.record.state() if options.record is not None else None
        try:
            result: Result | None = _attempt(source, name, mappings, explicit, options, held.append,
                                             opened, None, text_only, prewrite, here=True)
        except Exception:   # noqa: BLE001 - the run on a big stack says what it is
            result = None
        finally:
            run_here_end(here)
        if result is not None:
            if on_warning is not None:
                for diagnostic in held:
                    on_warning(diagnostic)
            return result
        if recorded is not None:
            options.record.rewind(recorded)   # what the failed try read is read again

    def report(diagnostic: Diagnostic) -> None:
        if on_warning is not None:
            on_warning(diagnostic)

    return _attempt(source, name, mappings, explicit, options, report, opened, observer, text_only,
                    prewrite, here=False)


def _attempt(source: SourceFile, name: str | None, mappings: Mapping[str, Any] | None,
             explicit: dict[str, str], options: Options, report: Callable[[Diagnostic], None],
             opened: str | None, observer: Any, text_only: bool, prewrite: bool, here: bool) -> Result:
    """One expansion: in this thread (`here`), or on a big stack (deepstack.run_deep)."""
    diagnostics: list[Diagnostic] = []

    def collect(diagnostic: Diagnostic) -> None:
        diagnostics.append(diagnostic)
        report(diagnostic)

    # Untrusted: $(find) answers only from the explicit --package maps.
    resolver = PackageResolver(explicit, options.environ, opened if options.trusted else None,
                               use_environment=options.trusted)
    ctx = Context(options, mappings, resolver, collect, opened)
    if observer is not None:
        ctx.observe(observer)
    else:
        ctx.share_static = text_only
        ctx.prewrite = text_only and prewrite
    ctx.filestack.append(name)

    def parse_and_expand() -> Document:
        document = parse_shared(source)
        ctx.documents[opened or "<string>"] = document
        return Expander(ctx).expand_document(document)

    if here:
        expanded = parse_and_expand()
    else:
        try:
            expanded = run_deep(parse_and_expand)
        except RecursionError:
            fail("the document is nested too deeply to process", ctx.here, stack=ctx.frame,
                 hint="a macro or include probably recurses without end")
        except XacroError:
            raise
        except Exception as exc:   # a bug of ours: say where we were, never a bare traceback
            raise InternalError(exc, ctx.here, ctx.frame) from exc
    expanded.children[0:0] = banner(name if name is not None else "<string>")
    return Result(expanded, name or "<string>", ctx, diagnostics)


__all__ = ["Result", "expand_file", "expand_string", "process_file", "process_string",
           "XacroError", "Options"]
