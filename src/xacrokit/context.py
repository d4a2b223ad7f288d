"""The processing context: options, args, the file and macro stacks, and every service a stage needs.

All state of one run lives here and is passed down explicitly; nothing is kept at module level.
"""

from __future__ import annotations

import os
import stat
from _weakref import proxy
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Mapping

from . import yamlio
from .dom import Document, Marker
from .errors import Diagnostic, XacroError, did_you_mean, fail
from .expressions import ExpressionError, compile_expression
from .sandbox import Limits, Policy, SandboxError
from .interpolate import eval_planned, eval_text, leading_name, passed_through
from .loader import parse_file, read_source
from .namespace import PENDING, Namespace, make_run_names, run_globals, shared_callables
from .packages import InvalidPackageName, PackageNotFound, PackageResolver
from .source import Frame, Pos
from .symbols import Scope, Unevaluated
from .yamlio import YamlDict, YamlList

if TYPE_CHECKING:
    Reporter = Callable[[Diagnostic], None]


MAX_DIAGNOSTICS = 10_000
MAX_WARNING_SEARCHES = 1_000   # per run: where a compiler warning's expression is written


class Options:
    """How to process: the reference's options plus ours (class attributes are the defaults)."""

    verbosity: int = 1
    root_dir: str | None = None
    trusted: bool = True
    max_macro_depth: int = 10_000
    max_property_depth: int = 30_000
    max_include_depth: int = 200
    max_elements: int = 500_000
    max_output_bytes: int = 100 << 20
    max_string_length: int = 10_000_000
    max_collection: int = 5_000_000
    max_work: int = 20_000_000
    max_int_bits: int = 1 << 16
    environ: Mapping[str, str] | None = None
    allow_dirs: tuple[str, ...] = ()
    record: Any = None   # a cache.Record: told every file read, glob and package, for --cache

    def __init__(self, **settings: Any) -> None:
        for name, value in settings.items():
            if name not in Options.__annotations__:
                raise TypeError(f"Options() got an unexpected keyword argument '{name}'")
            setattr(self, name, value)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Options) and self.settings() == other.settings()

    def settings(self) -> dict[str, Any]:
        """Every option with its value (defaults included)."""
        return {name: getattr(self, name) for name in Options.__annotations__}

    def __repr__(self) -> str:
        return "Options(" + ", ".join(f"{k}={v!r}" for k, v in self.settings().items()) + ")"


# Tighter limits for --untrusted (trusted=False), used unless a limit is given explicitly.
UNTRUSTED_LIMITS = {
    "max_macro_depth": 1_000, "max_property_depth": 5_000, "max_include_depth": 50,
    "max_elements": 100_000, "max_output_bytes": 20 << 20, "max_string_length": 1_000_000,
    "max_collection": 500_000, "max_work": 2_000_000, "max_int_bits": 4_096,
}


class Context:
    """One run of the processor over one input document."""

    def __init__(self, options: Options, mappings: Mapping[str, Any] | None,
                 resolver: PackageResolver, reporter: Reporter | None = None,
                 input_path: str | None = None) -> None:
        self.options = options
        self.verbosity = options.verbosity
        self.tracing = options.verbosity > 2
        self.observer: Any = None   # a lint.Observer, when linting
        self.watching = self.tracing
        self.root_dir = options.root_dir or os.curdir
        self.environ = os.environ if options.environ is None else options.environ
        # Mappings are copied (xacro:arg defaults are added to ours, never to the caller's).
        self.args: dict[str, str] = {str(k): _arg_text(v) for k, v in (mappings or {}).items()}
        self.resolver = resolver
        self.reporter = reporter or (lambda diagnostic: None)
        self.filestack: list[str | None] = []
        self.frame: Frame | None = None
        self.here: Pos | None = None
        self.deps: list[str] = []
        self.declared_args: dict[str, tuple[str, Any]] = {}   # name -> (default text, element)
        self.env_read: dict[str, str | None] = {}
        self.documents: dict[str, Document] = {}
        self.marker = Marker()
        self.marker_list: list | None = None   # the child list holding the marker, if placed
        self.marker_generation = 0
        self.elements = 0
        self.property_depth = 0
        self.scope_owners: dict[str, int] = {}   # see symbols.Scope: lookup shortcuts
        self.scope_fills = 0
        self.output_chars = 0
        # id(child list) -> the starts of the expansions going on in it (Expander.expand_into),
        # innermost last; comment removal stops at the last one
        self.floors: dict[int, list[int]] = {}
        self.diagnostics = 0
        self.diagnostic_chars = 0
        # the compiler warnings of expressions (expression_warnings): (compiled, here) met,
        # the places each compiled expression was reported at, and the searches for places made
        self.warned_here: set[tuple] = set()
        self.warned_at: dict[Any, set[Pos | None]] = {}
        self.warning_searches = 0
        self.empty_builtins: dict[str, Any] = {}   # every scope's __builtins__ (one per run)
        self.file_identities: dict[str, Any] = {}   # include name -> Expander.file_identity
        self.statuses: dict[str, os.stat_result | None] = {}   # path -> Context.status
        # Only the text is wanted, nothing changes the document: parsed subtrees that expand
        # to copies of themselves go into it as they are (dom.StaticTree)
        self.share_static = False
        # ... and compiled subtrees may give their text as the serializer writes it (dom.Written)
        self.prewrite = False
        self.max_collection = options.max_collection
        # the run's own global names (functions bound to it) are made when first used
        self.globals = run_globals()
        limits = Limits(options.max_int_bits, options.max_string_length, options.max_collection,
                        options.max_work)
        self.policy = Policy(limits, (Scope, Namespace, YamlDict, YamlList), shared_callables())
        self._yaml_loader: type | None = None
        self.guard = None if options.trusted else FileGuard(options, input_path, resolver.explicit)

    # -- text evaluation (Host of symbols.Scope) --------------------------------------------

    def eval_text(self, text: str, scope: Scope) -> Any:
        return eval_text(text, scope, self)

    # what a chain of lazy properties needs of evaluation (symbols.Host): plain functions
    leading_name = staticmethod(leading_name)
    passed_through = staticmethod(passed_through)

    def eval_planned(self, text: str, plan: Any, scope: Scope) -> Any:
        return eval_planned(text, plan, scope, self)

    def text(self, value: Any) -> str:
        """An evaluated value as output text; refused (located by the caller) when too big."""
        if type(value) is str:
            return value
        try:
            return self.policy.text(value)
        except SandboxError as exc:
            fail(str(exc))

    def pending_global(self, key: str) -> Any:
        """A global name of this run's own, made now if it is not yet (namespace.RUN_NAMES)."""
        if self.globals[key] is PENDING:
            # a weak proxy: the functions referring back to the context would make a reference
            # cycle, so a finished run's tree would wait for the cyclic collector
            self.policy.allow(make_run_names(self.globals, proxy(self)))
        return self.globals[key]

    def new_scope(self, parent: Scope | dict | None = None, namespace: bool = False) -> Scope:
        return Scope(parent if parent is not None else self.globals, self, namespace)

    # -- diagnostics --------------------------------------------------------------------------

    def warn(self, message: str, pos: Pos | None = None, hint: str | None = None) -> None:
        if self.verbosity > 0:
            self.report(Diagnostic("warning", message, pos or self.here, self.frame, hint))

    def expression_warnings(self, compiled: Any, written: str | None) -> None:
        """Report what Python's compiler warned about an expression (compiled.Compiled.warnings)
        once per run and place: where it is `written` in the file (`${1 is 1}`), or here (None:
        not written in an XML file, a YAML unit's expression). The same expression evaluated
        here again costs a lookup. Looking for where it is written is a text search, so a run
        makes at most MAX_WARNING_SEARCHES; after them, an expression not reported yet is
        reported here, and one reported already is not again."""
        if self.verbosity == 0:
            return
        here = (compiled, self.here)
        if here in self.warned_here:
            return
        self.warned_here.add(here)
        places = self.warned_at.get(compiled)
        pos = self.here
        if self.warning_searches >= MAX_WARNING_SEARCHES:
            if places:
                return
        elif written is not None:
            self.warning_searches += 1
            from .locate import expression_position   # only when there is something to report
            pos = expression_position(pos, written)
        if places is None:
            places = self.warned_at[compiled] = set()
        if pos in places:   # a place in the file: a macro's body, whatever calls it
            return
        places.add(pos)
        for message in compiled.warnings:
            self.report(Diagnostic("warning", message, pos, self.frame,
                                   notes=[f"when compiling expression '{compiled.source}'"]))

    def user_message(self, severity: str, parts: tuple[Any, ...], location: bool) -> None:
        if severity != "message" and self.verbosity == 0:
            return
        text = " ".join(self.text(p) for p in parts)
        pos = self.here if location else None
        stack = self.frame if location else None
        self.report(Diagnostic(severity, text, pos, stack))

    def count_output(self, size: int, pos: Pos | None) -> None:
        """Evaluated text is counted as it is made: a fan-out of big strings stops here, long
        before the serializer would see gigabytes."""
        self.output_chars += size
        if self.output_chars > self.options.max_output_bytes:
            fail(f"the output is larger than {self.options.max_output_bytes} bytes "
                 "(--max-output-bytes)", pos, stack=self.frame,
                 hint="a macro that writes a big property many times?")

    def report(self, diagnostic: Diagnostic) -> None:
        """Hand a diagnostic on; their number and total size are bounded like the output's."""
        self.diagnostics += 1
        self.diagnostic_chars += len(diagnostic.message)
        limit = self.options.max_output_bytes
        if self.diagnostics > MAX_DIAGNOSTICS or self.diagnostic_chars > limit:
            fail(f"the document prints more than {MAX_DIAGNOSTICS} warnings and messages or more "
                 f"than {limit} characters of them", self.here, stack=self.frame,
                 hint="a message or deprecated call inside a loop? (--max-output-bytes)")
        self.reporter(diagnostic)

    def print_location(self) -> None:
        self.reporter(Diagnostic("note", "current location", self.here, self.frame))

    def observe(self, observer: Any) -> None:
        self.observer = observer
        self.watching = True

    def on_use(self, scope: Scope, key: str, value: Any) -> None:
        if self.tracing:
            self.trace(scope, "use", key, value)
        if self.observer is not None:
            self.observer.use(scope, key)

    def on_define(self, scope: Scope, key: str, value: Any, where: Any) -> None:
        if self.tracing:
            self.trace(scope, "set", key, value.text if isinstance(value, Unevaluated) else value)
        if self.observer is not None:
            self.observer.defined(scope, key, where, key in scope.root, self.here)

    def trace(self, scope: Scope, action: str, key: str, value: Any) -> None:
        if self.verbosity > 3 or (self.verbosity > 2 and type(scope.parent) is not Scope):
            self._trace_line(scope.depth, action, key, value)

    def trace_global(self, action: str, key: str, value: Any) -> None:
        """A name of python.*, math.* or xacro.* read (namespace.TracedNamespace): logged from
        --verbosity 3 on, as a top-level name."""
        if self.verbosity > 2:
            self._trace_line(0, action, key, value)

    def _trace_line(self, depth: int, action: str, key: str, value: Any) -> None:
        where = self.filestack[-1] if self.filestack else None
        self.reporter(Diagnostic("trace", f"{' ' * depth}{action} {key}: {value} ({where})"))

    # -- files ------------------------------------------------------------------------------

    def current_file(self) -> str | None:
        return self.filestack[-1] if self.filestack else None

    def abs_filename(self, spec: str) -> str:
        """A path relative to the file being processed (xacro.abs_filename; not made absolute)."""
        if not os.path.isabs(spec):
            parent = self.current_file()
            base = os.path.dirname(parent) if parent else "."
            return os.path.join(base, spec)
        return spec

    def open_path(self, filename: str) -> str:
        """Where an include is read from: relative paths are taken from --root-dir."""
        return os.path.join(self.root_dir, filename)

    def status(self, path: str) -> os.stat_result | None:
        """os.stat of a file this run reads, None when it cannot be stat'ed. Asked once per run:
        the include cycle check, the regular-file check and the read all use it."""
        known = self.statuses.get(path, False)
        if known is not False:
            return known
        try:
            status: os.stat_result | None = os.stat(path)
        except (OSError, ValueError):
            status = None
        self.statuses[path] = status
        return status

    def load_document(self, filename: str) -> Document:
        path = self.open_path(filename)
        if self.guard is not None:
            self.guard.check(path, filename)
        status = check_readable(path, filename, self)
        document = self.documents.get(path)
        if document is None:
            document = parse_file(path, filename, self.frame, self.options.record,
                                  status.st_size if status is not None else None)
            self.documents[path] = document
        return document

    def load_yaml(self, filename: str) -> Any:
        path = self.abs_filename(str(filename))
        if self.guard is not None:
            self.guard.check(path, path)
        status = check_readable(path, path, self)
        try:
            text = read_source(path, path, self.options.record,
                               status.st_size if status is not None else None).text
        except OSError as exc:
            fail(f"cannot read YAML file '{path}': {exc.strerror}",
                 hint="the path is taken relative to the file being processed")
        self.filestack.append(path)
        try:
            return yamlio.load(text, self._yaml, self.options.max_collection, self._evaluate_unit)
        except ValueError as exc:
            fail(f"{exc} in '{path}'")
        except Exception as exc:
            if not yamlio.is_yaml_error(exc):
                raise
            mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
            from .source import SourceFile
            where = Pos(SourceFile(path, text), mark.line + 1, mark.column + 1) if mark else None
            problem = getattr(exc, "problem", None) or str(exc)
            fail(f"malformed YAML: {problem}", where, stack=self.frame)
        finally:
            self.filestack.pop()
            self.deps.append(path)

    def _yaml(self) -> type:
        if self._yaml_loader is None:
            this = proxy(self)   # the loader class is kept here: no cycle through it
            self._yaml_loader = yamlio.make_loader(lambda text: this._evaluate_unit(text))
        return self._yaml_loader

    def _evaluate_unit(self, text: str) -> Any:
        try:
            compiled = compile_expression(text)
        except ExpressionError as exc:
            fail(f"invalid expression: {text} ({exc.message})")
        if compiled.warnings:
            self.expression_warnings(compiled, None)
        return self.policy.evaluate(compiled, self.new_scope())

    # -- substitution args (Host of substitution) --------------------------------------------

    def declare_arg(self, name: str, default: str, node: Any) -> None:
        self.declared_args.setdefault(name, (default, node))

    def note_arg(self, name: str) -> None:
        if self.observer is not None:
            self.observer.arg_used(name)

    def arg_value(self, name: str) -> str:
        self.note_arg(name)
        try:
            return self.args[name]
        except KeyError:
            fail(f"Undefined substitution argument {name}", hint=self.arg_hint(name))

    def arg_hint(self, name: str) -> str:
        hint = f"pass `{name}:=VALUE` on the command line, or declare it with " \
               f"<xacro:arg name=\"{name}\" default=\"...\"/>"
        guess = did_you_mean(name, self.args)
        if guess:
            hint = f"{guess} - or {hint}"
        if self.declared_args:
            listed = "; ".join(f"{k} (default '{d}', {n.pos})" for k, (d, n) in self.declared_args.items())
            hint += f". Declared args: {listed}"
        else:
            hint += ". No xacro:arg is declared"
        return hint

    def getenv(self, name: str, required: bool = False) -> str | None:
        """An environment variable; in untrusted mode none are visible (optenv takes its default)."""
        if self.guard is not None:
            if required:
                fail(f"environment variables are not available in untrusted mode: $(env {name})",
                     hint=f"use $(optenv {name} DEFAULT), which takes its default here")
            return None
        value = self.environ.get(name)
        self.env_read[name] = value
        return value

    def find_package(self, name: str) -> str:
        try:
            folder = self.resolver.find(name)
            if self.options.record is not None:
                self.options.record.packages[name] = folder
            return folder
        except PackageNotFound as exc:
            fail(f"package '{name}' not found", hint="searched: " + "; ".join(exc.searched)
                 + f". Pass --package {name}=DIR to say where it is.")
        except InvalidPackageName as exc:
            fail(str(exc))

    def current_dirname(self) -> str:
        here = self.here
        path = here.file.path if here is not None and here.file is not None else self.current_file()
        if not path:
            fail("Cannot substitute $(dirname), no file/directory information available.")
        return os.path.abspath(os.path.dirname(os.path.join(self.root_dir, path)))

    def cwd(self) -> str:
        return os.path.abspath(self.root_dir)

    def eval_builtins(self) -> dict[str, Any]:
        """The Python functions `$(eval)` offers: the same ones `${}` offers in `python.`."""
        return dict(self.pending_global("python"))

    # -- the comment-removal marker ------------------------------------------------------------

    def move_marker(self) -> int:
        """Take the marker out of the tree (it is about to be re-inserted after a xacro tag)."""
        holder = self.marker_list
        if holder is not None:
            marker = self.marker
            # the last occurrence, looked for from the end; it is nearly always one of the last
            # two nodes (the marker, then the indentation before this tag)
            index = len(holder) - 2
            if index < 0 or holder[index + 1] is marker:
                index += 1
            elif holder[index] is not marker:
                index -= 1
                while index >= 0 and holder[index] is not marker:
                    index -= 1
            if index >= 0 and holder[index] is marker:
                del holder[index]
                if self.floors:
                    self._shift_floors(holder, index)
            self.marker_list = None
        self.marker_generation += 1
        return self.marker_generation

    def _shift_floors(self, holder: list, index: int) -> None:
        """A node before some expansions' starts left the list: they start one earlier."""
        floors = self.floors.get(id(holder))
        if floors:
            at = len(floors) - 1
            while at >= 0 and floors[at] > index:
                floors[at] -= 1
                at -= 1

    def adopt(self, source: list, target: list) -> None:
        """Move `source`'s nodes to the end of `target`, keeping track of the marker."""
        target.extend(source)
        if self.marker_list is source:
            self.marker_list = target


def check_readable(path: str, shown: str, ctx: Context) -> os.stat_result | None:
    """An included or loaded file must be a regular file: a device or a FIFO would never end
    (and opening a device can do things). Its status, or None when it cannot be stat'ed."""
    if "\0" in path:
        fail(f"the file name '{shown}' contains a NUL character")
    status = ctx.status(path)
    if status is None:
        return None   # opening it reports the problem in the usual words
    if not stat.S_ISREG(status.st_mode):
        fail(f"cannot read '{shown}': not a regular file",
             hint="includes and YAML files must be ordinary files, not devices, pipes or folders")
    return status


def _arg_text(value: Any) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def raise_located(err: XacroError, pos: Pos | None, frame: Frame | None) -> None:
    raise err.located(pos, frame)


class FileGuard:
    """In untrusted mode: reads only below the input's folder, the --package folders and --allow-dir."""

    def __init__(self, options: Options, input_path: str | None, packages: Mapping[str, str]) -> None:
        roots = [os.path.dirname(os.path.realpath(input_path))] if input_path else []
        roots += [os.path.realpath(p) for p in packages.values()]
        roots += [os.path.realpath(p) for p in options.allow_dirs]
        self.roots = roots

    def allows(self, path: str) -> bool:
        real = os.path.realpath(path)   # symlinks resolved: a link cannot lead outside
        return any(real == root or real.startswith(root.rstrip(os.sep) + os.sep) for root in self.roots)

    def check(self, path: str, shown: str) -> None:
        if not self.allows(path):
            fail(f"reading '{shown}' is not allowed in untrusted mode: it is outside the allowed folders",
                 hint="allowed: " + (", ".join(self.roots) or "none") + "; add one with --allow-dir DIR")
