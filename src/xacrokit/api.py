"""The Python API: process a file or a string and get exactly the text the command line prints."""

from __future__ import annotations

import os
import sys
import gc
import _thread   # not threading: its import is a measurable part of start-up
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Mapping

from .context import UNTRUSTED_LIMITS, Context, Options
from .dom import Document
from .errors import Diagnostic, InternalError, XacroError, fail
from .expander import Expander
from .loader import parse_shared, read_source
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
                self._text = serialize(self.document, limit=self.context.options.max_output_bytes)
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
                options: Options | None = None, observer: Any = None, **settings: Any) -> Result:
    """Expand a xacro file; raises XacroError (with file, line, column and stack) on bad input."""
    name = os.fspath(path)
    options = _options(options, root_dir, settings)
    opened = os.path.join(options.root_dir or os.curdir, name)
    try:
        source = read_source(opened, name, options.record)
    except OSError as exc:
        fail(f"{exc.strerror or 'cannot read file'}: {name}",
             hint="check the path; relative paths are taken from the current directory"
             + (" (--root-dir)" if options.root_dir else ""))
    return _expand(source, name, mappings, packages, options, on_warning, opened, observer)


def expand_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None, *,
                  packages: Mapping[str, Any] | None = None, root_dir: Any = None,
                  on_warning: Callable[[Diagnostic], None] | None = None,
                  options: Options | None = None, observer: Any = None, **settings: Any) -> Result:
    """Expand xacro text; `filename` (if given) names it in messages and anchors relative paths."""
    name = os.fspath(filename) if filename is not None else None
    options = _options(options, root_dir, settings)
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    source = SourceFile(name or "<string>", text)
    opened = os.path.join(options.root_dir or os.curdir, name) if name else None
    return _expand(source, name, mappings, packages, options, on_warning, opened, observer)


def process_file(path: Any, mappings: Mapping[str, Any] | None = None, **kwargs: Any) -> str:
    """The expanded XML text of a file, exactly as `xacro FILE` prints it."""
    return expand_file(path, mappings, **kwargs).text


def process_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None,
                   **kwargs: Any) -> str:
    """The expanded XML text of a string (the banner names `filename`, or '<string>')."""
    return expand_string(text, filename, mappings, **kwargs).text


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
            observer: Any = None) -> Result:
    diagnostics: list[Diagnostic] = []

    def report(diagnostic: Diagnostic) -> None:
        diagnostics.append(diagnostic)
        if on_warning is not None:
            on_warning(diagnostic)

    explicit = {k: os.fspath(v) for k, v in (packages or {}).items()}
    # Untrusted: $(find) answers only from the explicit --package maps.
    resolver = PackageResolver(explicit, options.environ, opened if options.trusted else None,
                               use_environment=options.trusted)
    ctx = Context(options, mappings, resolver, report, opened)
    if observer is not None:
        ctx.observe(observer)
    ctx.filestack.append(name)
    try:
        def parse_and_expand() -> Document:
            document = parse_shared(source)
            ctx.documents[opened or "<string>"] = document
            return Expander(ctx).expand_document(document)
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


STACK_BYTES = 512 * 1024 * 1024   # address space only; pages are used as deep recursion needs them
RECURSION_LIMIT = 2_000_000
_deep = _thread._local()
# Python's recursion limit and the garbage collector's switch are settings of the whole process;
# they are changed while at least one expansion runs and put back when the last one ends (the
# only shared state we keep).
_limit_lock = _thread.allocate_lock()
_limit_holders: list[int] = [0, 0, 0]   # active expansions, the limit to restore, gc was on


def run_deep(function: Callable[..., Any], *args: Any) -> Any:
    """Run `function` where deep recursion is safe: a thread with a big stack and a high limit.

    Deeply recursive macros and long chains of lazy properties recurse in Python and, through
    `eval`, in C; the main thread's stack would overflow long before our own limits apply.
    """
    if getattr(_deep, "active", False):
        return function(*args)
    outcome: dict[str, Any] = {}
    done = _thread.allocate_lock()
    done.acquire()

    def target() -> None:
        _deep.active = True
        try:
            outcome["value"] = function(*args)
        except BaseException as exc:   # handed to the calling thread below
            outcome["error"] = exc
        finally:
            done.release()

    _raise_recursion_limit()
    try:
        previous = _thread.stack_size()
        _thread.stack_size(STACK_BYTES)
        try:
            _thread.start_new_thread(target, ())
        finally:
            _thread.stack_size(previous)
        done.acquire()
    finally:
        _restore_recursion_limit()
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def _raise_recursion_limit() -> None:
    with _limit_lock:
        if _limit_holders[0] == 0:
            _limit_holders[1] = sys.getrecursionlimit()
            sys.setrecursionlimit(max(RECURSION_LIMIT, _limit_holders[1]))
            # The cyclic garbage collector is paused too: an expansion allocates many small
            # objects that stay alive, and each full collection walks them all again (the
            # cost grows with the square of the document). Reference counting still frees
            # everything that is not a cycle.
            _limit_holders[2] = gc.isenabled()
            gc.disable()
        _limit_holders[0] += 1


def _restore_recursion_limit() -> None:
    with _limit_lock:
        _limit_holders[0] -= 1
        if _limit_holders[0] == 0:
            sys.setrecursionlimit(_limit_holders[1])
            if _limit_holders[2]:
                gc.enable()


__all__ = ["Result", "expand_file", "expand_string", "process_file", "process_string",
           "XacroError", "Options"]
