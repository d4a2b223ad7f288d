"""The Python API: process a file or a string and get exactly the text the command line prints."""

from __future__ import annotations

import os
import sys
from typing import Any, Callable, Mapping

from .context import Context, Options
from .dom import Document
from .errors import Diagnostic, XacroError, fail
from .expander import Expander
from .loader import parse_source, read_source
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
                self._text = serialize(self.document)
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
                options: Options | None = None, **settings: Any) -> Result:
    """Expand a xacro file; raises XacroError (with file, line, column and stack) on bad input."""
    name = os.fspath(path)
    options = _options(options, root_dir, settings)
    opened = os.path.join(options.root_dir or os.curdir, name)
    try:
        source = read_source(opened, name)
    except OSError as exc:
        fail(f"{exc.strerror or 'cannot read file'}: {name}",
             hint="check the path; relative paths are taken from the current directory"
             + (" (--root-dir)" if options.root_dir else ""))
    return _expand(source, name, mappings, packages, options, on_warning, opened)


def expand_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None, *,
                  packages: Mapping[str, Any] | None = None, root_dir: Any = None,
                  on_warning: Callable[[Diagnostic], None] | None = None,
                  options: Options | None = None, **settings: Any) -> Result:
    """Expand xacro text; `filename` (if given) names it in messages and anchors relative paths."""
    name = os.fspath(filename) if filename is not None else None
    options = _options(options, root_dir, settings)
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    source = SourceFile(name or "<string>", text)
    opened = os.path.join(options.root_dir or os.curdir, name) if name else None
    return _expand(source, name, mappings, packages, options, on_warning, opened)


def process_file(path: Any, mappings: Mapping[str, Any] | None = None, **kwargs: Any) -> str:
    """The expanded XML text of a file, exactly as `xacro FILE` prints it."""
    return expand_file(path, mappings, **kwargs).text


def process_string(text: str, filename: Any = None, mappings: Mapping[str, Any] | None = None,
                   **kwargs: Any) -> str:
    """The expanded XML text of a string (the banner names `filename`, or '<string>')."""
    return expand_string(text, filename, mappings, **kwargs).text


def _options(options: Options | None, root_dir: Any, settings: dict[str, Any]) -> Options:
    options = Options(**{**(vars(options) if options else {}), **settings})
    if root_dir is not None:
        options.root_dir = os.fspath(root_dir)
    return options


def _expand(source: SourceFile, name: str | None, mappings: Mapping[str, Any] | None,
            packages: Mapping[str, Any] | None, options: Options,
            on_warning: Callable[[Diagnostic], None] | None, opened: str | None) -> Result:
    diagnostics: list[Diagnostic] = []

    def report(diagnostic: Diagnostic) -> None:
        diagnostics.append(diagnostic)
        if on_warning is not None:
            on_warning(diagnostic)

    explicit = {k: os.fspath(v) for k, v in (packages or {}).items()}
    resolver = PackageResolver(explicit, options.environ, opened, use_environment=True)
    ctx = Context(options, mappings, resolver, report)
    ctx.filestack.append(name)
    limit = sys.getrecursionlimit()
    needed = 100 * options.max_macro_depth + 10_000
    try:
        if limit < needed:
            sys.setrecursionlimit(needed)
        document = parse_source(source)
        expanded = Expander(ctx).expand_document(document)
    except RecursionError:
        fail("the document is nested too deeply to process", ctx.here, stack=ctx.frame,
             hint="a macro or include probably recurses without end")
    finally:
        if limit < needed:
            sys.setrecursionlimit(limit)
    expanded.children[0:0] = banner(name if name is not None else "<string>")
    return Result(expanded, name or "<string>", ctx, diagnostics)


__all__ = ["Result", "expand_file", "expand_string", "process_file", "process_string",
           "XacroError", "Options"]
