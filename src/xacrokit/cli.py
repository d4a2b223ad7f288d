"""The command line: `xacro` (drop-in for ros/xacro 2.1.1) and `xacrokit` (the same, plus subcommands)."""

from __future__ import annotations

import gc
import os
import sys

# argparse, contextlib and typing are imported where needed: a cache hit starts without them
TYPE_CHECKING = False
if TYPE_CHECKING:
    import argparse
    from typing import Any, Callable, Sequence, TextIO

REMAP = ":="
EXIT_OK, EXIT_FINDINGS, EXIT_ERROR = 0, 1, 2


class UsageError(Exception):
    pass


def split_mappings(argv: Sequence[str]) -> tuple[dict[str, str], list[str]]:
    """Pull `name:=value` arguments out of argv, as roslaunch does (`_private:=x` is ignored)."""
    mappings: dict[str, str] = {}
    rest: list[str] = []
    for arg in argv:
        if REMAP not in arg:
            rest.append(arg)
            continue
        parts = [p.strip() for p in arg.split(REMAP)]
        if len(parts) != 2:
            raise UsageError(f"Invalid remapping argument '{arg}'")
        src, dst = parts
        if src and dst and not (len(src) > 1 and src[0] == "_" and src[1] != "_"):
            mappings[src] = dst
    return mappings, rest


def package_option(text: str) -> tuple[str, str]:
    import argparse
    name, sep, folder = text.partition("=")
    if not sep or not name or not folder:
        raise argparse.ArgumentTypeError(f"expected NAME=DIR, got '{text}'")
    return name, folder


def add_source_options(parser: argparse.ArgumentParser) -> None:
    """Where packages are and how far the file is trusted: the expansion and every tool take these."""
    parser.add_argument("--package", action="append", type=package_option, default=[],
                        metavar="NAME=DIR", help="where $(find NAME) points (repeatable)")
    parser.add_argument("--untrusted", action="store_true",
                        help="the file is not trusted: reads only below its folder, the --package "
                             "folders and --allow-dir, no environment variables, tighter limits")
    parser.add_argument("--allow-dir", action="append", default=[], metavar="DIR",
                        help="a folder untrusted files may also read (repeatable)")


def expand_parser(prog: str) -> argparse.ArgumentParser:
    import argparse
    parser = argparse.ArgumentParser(prog=prog, usage=f"{prog} [options] <input> [name:=value ...]",
                                     description="Expand a xacro file into XML (URDF, SRDF, SDF ...).")
    parser.add_argument("input", nargs="?", help="the xacro file to expand")
    parser.add_argument("-o", dest="output", metavar="FILE",
                        help="write output to FILE instead of stdout")
    parser.add_argument("--deps", action="store_true", dest="just_deps",
                        help="print file dependencies")
    parser.add_argument("--inorder", "-i", action="store_true", dest="in_order",
                        help="processing in read order (default, can be omitted)")
    parser.add_argument("--root-dir", dest="root_dir", metavar="DIR", default=None,
                        help="set the root directory to resolve relative paths to")
    parser.add_argument("-q", action="store_const", dest="verbosity", const=0,
                        help="quiet operation, suppressing warnings")
    parser.add_argument("-v", action="count", dest="verbose", default=0, help="increase verbosity")
    parser.add_argument("--verbosity", metavar="level", dest="verbosity", type=int,
                        help="set verbosity level (0 quiet, 1 default, 2 stack traces, "
                             "3 log top-level properties, 4 log all properties)")
    add_source_options(parser)
    parser.add_argument("--cache", metavar="DIR", default=None,
                        help="reuse the output of an earlier identical run when no input changed "
                             "(default: $XACROKIT_CACHE; unset means no cache)")
    add_limit_options(parser)
    return parser


LIMITS = {
    "max_elements": "most elements the output may have",
    "max_output_bytes": "largest output, in bytes",
    "max_string_length": "longest string an expression may build",
    "max_collection": "most items a list or range may have",
    "max_int_bits": "largest integer, in bits",
    "max_work": "most steps of work all expressions together may do",
    "max_macro_depth": "deepest nesting of macro calls",
    "max_include_depth": "deepest nesting of includes",
    "max_property_depth": "deepest chain of properties referring to each other",
}


def add_limit_options(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("limits (safe defaults; raise them for unusual files)")
    for name, meaning in LIMITS.items():
        group.add_argument("--" + name.replace("_", "-"), dest=name, type=int, metavar="N",
                           default=None, help=meaning)


def limit_settings(options: argparse.Namespace) -> dict[str, Any]:
    """The safety settings given on the command line (limits, --untrusted, --allow-dir)."""
    settings: dict[str, Any] = {name: getattr(options, name) for name in LIMITS
                                if getattr(options, name, None) is not None}
    if getattr(options, "untrusted", False):
        settings["trusted"] = False
    if getattr(options, "allow_dir", None):
        settings["allow_dirs"] = tuple(options.allow_dir)
    return settings


def run_expand(argv: Sequence[str], prog: str, stdout: TextIO, stderr: TextIO,
               allow_lint: bool = False) -> int:
    try:
        mappings, rest = split_mappings(argv)
    except UsageError as exc:
        stderr.write(f"{prog}: error: {exc}\n")
        return EXIT_ERROR
    options = quick_options(rest, allow_lint)
    if options is None:   # anything unusual (help, errors, abbreviations): argparse decides
        parser = expand_parser(prog)
        if allow_lint:
            parser.add_argument("--lint", action="store_true",
                                help="also report silent mistakes (see `xacrokit lint`) on stderr")
        try:
            import contextlib
            with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
                options = parser.parse_args(rest)
        except SystemExit as exc:
            return EXIT_ERROR if exc.code else EXIT_OK
        if options.input is None:
            parser.print_usage(stderr)
            stderr.write(f"{prog}: error: expected exactly one input file as argument\n")
            return EXIT_ERROR
    verbosity = options.verbosity if options.verbosity is not None else 1 + options.verbose
    if options.in_order:
        stderr.write("xacro: in-order processing became default in ROS Melodic. You can drop the option.\n")
    reporter = diagnostic_printer(stderr)
    cached = cache_request(argv, options, verbosity)
    if cached is not None:
        entry = cached.lookup()
        if entry is not None:
            stderr.write(entry["messages"])
            return finish_output(entry["output"], options.output, stdout, stderr)
        messages: list[str] = []
        reporter = diagnostic_printer(Tee(stderr, messages))
    from .api import expand_file
    from .errors import InternalError, XacroError
    try:
        if getattr(options, "lint", False):
            from .lint import lint_file
            report = lint_file(options.input, mappings, packages=dict(options.package),
                               root_dir=options.root_dir, on_warning=reporter, verbosity=verbosity,
                               **limit_settings(options))
            result = report.result
            for finding in report.findings:
                reporter(finding)
        else:
            record = cached.record if cached is not None else None
            result = expand_file(options.input, mappings, packages=dict(options.package),
                                 root_dir=options.root_dir, on_warning=reporter, verbosity=verbosity,
                                 record=record, text_only=True, prewrite=True,
                                 **limit_settings(options))
        text = " ".join(result.deps) if options.just_deps else result.text
    except InternalError as err:
        report_internal_error(stderr, err, verbosity)
        return EXIT_ERROR
    except XacroError as err:
        stderr.write(err.render() + "\n")
        return EXIT_ERROR
    except Exception as exc:   # a bug in xacrokit outside the expansion itself
        report_internal_error(stderr, InternalError(exc, None, None), verbosity)
        return EXIT_ERROR
    if cached is not None:
        cached.store(result.context.env_read, text, "".join(messages))
    return finish_output(text, options.output, stdout, stderr)


# The command lines a launch file writes, read without argparse: importing and setting it up
# is about a third of a small robot's run. Anything else (help, --opt=value, abbreviations,
# values that look like options, mistakes) goes to argparse, which says what is wrong.
_QUICK_STRINGS = {"-o": "output", "--root-dir": "root_dir", "--cache": "cache"}
_QUICK_INTS = {"--verbosity": "verbosity", **{"--" + name.replace("_", "-"): name for name in LIMITS}}
_QUICK_FLAGS = {"--deps": ("just_deps", True), "--inorder": ("in_order", True),
                "-i": ("in_order", True), "-q": ("verbosity", 0), "--untrusted": ("untrusted", True)}


def quick_options(rest: Sequence[str], allow_lint: bool = False) -> Any:
    """What `expand_parser(...).parse_args(rest)` gives, for plain command lines; else None."""
    values: dict[str, Any] = {"input": None, "output": None, "just_deps": False, "in_order": False,
                              "root_dir": None, "verbosity": None, "verbose": 0, "package": [],
                              "untrusted": False, "allow_dir": [], "cache": None,
                              **{name: None for name in LIMITS}}
    if allow_lint:
        values["lint"] = False
    index = 0
    while index < len(rest):
        token = rest[index]
        index += 1
        if not token.startswith("-"):
            if values["input"] is not None:
                return None
            values["input"] = token
        elif token in _QUICK_FLAGS:
            name, value = _QUICK_FLAGS[token]
            values[name] = value
        elif token == "-v":
            values["verbose"] += 1
        elif token == "--lint" and allow_lint:
            values["lint"] = True
        elif index < len(rest) and not rest[index].startswith("-"):
            value = rest[index]
            index += 1
            if token in _QUICK_STRINGS:
                values[_QUICK_STRINGS[token]] = value
            elif token in _QUICK_INTS:
                try:
                    values[_QUICK_INTS[token]] = int(value)   # what argparse's type=int does
                except ValueError:
                    return None
            elif token == "--package":
                name, sep, folder = value.partition("=")
                if not (name and sep and folder):
                    return None
                values["package"].append((name, folder))
            elif token == "--allow-dir":
                values["allow_dir"].append(value)
            else:
                return None
        else:
            return None
    if values["input"] is None:
        return None
    return QuickOptions(values)


class QuickOptions:
    """The options of a plain command line as attributes, as argparse's Namespace has them
    (neither argparse nor `types` is imported for them: start-up cost)."""

    def __init__(self, values: dict[str, Any]) -> None:
        self.__dict__.update(values)


def finish_output(text: str, output: str | None, stdout: TextIO, stderr: TextIO) -> int:
    try:
        write_output(text, output, stdout)
    except UnicodeEncodeError as exc:
        stderr.write(f"error: the output contains a character that cannot be written as UTF-8 "
                     f"({exc.object[exc.start:exc.end]!a} at offset {exc.start})\n")
        return EXIT_ERROR
    except OSError as exc:
        stderr.write(f"error: Failed to open output: cannot write {output}: "
                     f"{exc.strerror or exc}" + (f" ({exc.filename})" if exc.filename else "") + "\n")
        return EXIT_ERROR
    return EXIT_OK


class Tee:
    """A stream that writes through and keeps a copy (the messages a cache entry replays)."""

    def __init__(self, stream: TextIO, copy: list[str]) -> None:
        self.stream = stream
        self.copy = copy

    def write(self, text: str) -> int:
        self.copy.append(text)
        return self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()


class CachedRequest:
    """One run's view of the compile cache: its key (the exact command line, in this working
    directory, with this version) and the record of what the expansion reads."""

    def __init__(self, folder: str, argv: Sequence[str], input_file: str,
                 packages: dict[str, str], root_dir: str | None, trusted: bool) -> None:
        from . import __version__
        from .cache import Cache, Record, request_key
        self.cache = Cache(folder)
        self.key = request_key(__version__, list(argv))
        self.record = Record()
        self.input_file = input_file
        self.packages = packages
        self.root_dir = root_dir
        self.trusted = trusted
        self.resolver: Any = None

    def lookup(self) -> dict[str, Any] | None:
        return self.cache.lookup(self.key, os.environ, self.resolve)

    def resolve(self, name: str) -> str:
        """Where `name` resolves now, the way the expansion resolves it."""
        if self.resolver is None:
            from .packages import PackageResolver
            opened = os.path.join(self.root_dir or os.curdir, self.input_file)
            self.resolver = PackageResolver(self.packages, os.environ,
                                            opened if self.trusted else None,
                                            use_environment=self.trusted)
        return self.resolver.find(name)

    def store(self, env_read: dict[str, str | None], text: str, messages: str) -> None:
        self.cache.store(self.key, self.record, env_read, text, messages)


def cache_request(argv: Sequence[str], options: argparse.Namespace,
                  verbosity: int) -> CachedRequest | None:
    """The cache for this run: --cache or $XACROKIT_CACHE, for plain expansions only."""
    folder = options.cache or os.environ.get("XACROKIT_CACHE")
    if not folder or options.just_deps or getattr(options, "lint", False) or verbosity > 1:
        return None
    return CachedRequest(folder, argv, options.input, dict(options.package), options.root_dir,
                         not options.untrusted)


def diagnostic_printer(stderr: TextIO) -> Callable[[object], None]:
    def report(diagnostic: object) -> None:
        severity = getattr(diagnostic, "severity")
        if severity in ("message", "trace"):
            stderr.write(f"{getattr(diagnostic, 'message')}\n")
        else:
            stderr.write(getattr(diagnostic, "render")() + "\n")
    return report


def report_internal_error(stderr: TextIO, err: object, verbosity: int) -> None:
    """A bug of ours: the location being processed and a request to report; -vv adds the traceback."""
    stderr.write(getattr(err, "render")() + "\n")
    cause = getattr(err, "cause", None)
    if verbosity >= 3 and cause is not None:
        import traceback
        traceback.print_exception(type(cause), cause, cause.__traceback__, file=stderr)


def write_output(text: str, path: str | None, stdout: TextIO) -> None:
    """Write to stdout, or atomically to `path` (a temporary file renamed only when complete).

    A symlink is written through (its target is replaced, the link kept). Devices, pipes and
    the /dev and /proc paths (such as /dev/stdout) are written directly: renaming over them
    would replace the device node or a file another process holds open.
    """
    if path is None:
        stdout.write(text)
        stdout.flush()
        return
    target = os.path.realpath(path)
    special = ("/dev/", "/proc/")
    if (os.path.abspath(path).startswith(special) or target.startswith(special)
            or (os.path.exists(path) and not os.path.isfile(path))):
        with open(path, "w", encoding="utf-8") as out:
            out.write(text)
        return
    folder = os.path.dirname(target)
    if folder:
        if os.path.exists(folder) and not os.path.isdir(folder):
            raise NotADirectoryError(20, "Not a directory", folder)
        os.makedirs(folder, exist_ok=True)
    handle, temporary = _new_temporary(folder or ".")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        if os.path.exists(target):
            os.chmod(temporary, os.stat(target).st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, target)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def _new_temporary(folder: str) -> tuple[int, str]:
    """A new private file in `folder` (tempfile.mkstemp's way; that module costs start-up time)."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
    while True:
        path = os.path.join(folder, f".xacrokit-{os.urandom(6).hex()}.tmp")
        try:
            return os.open(path, flags, 0o600), path
        except FileExistsError:   # 48 random bits: practically never
            continue


def input_parser(prog: str, description: str) -> argparse.ArgumentParser:
    """The arguments every subcommand that reads a xacro file shares."""
    import argparse
    parser = argparse.ArgumentParser(prog=prog, description=description,
                                     usage=f"{prog} [options] FILE [name:=value ...]")
    parser.add_argument("input", metavar="FILE", help="the .xacro (or .urdf) file")
    parser.add_argument("--root-dir", dest="root_dir", metavar="DIR", default=None,
                        help="set the root directory to resolve relative paths to")
    add_source_options(parser)
    return parser


def parse_input_args(parser: argparse.ArgumentParser, argv: Sequence[str], stdout: TextIO,
                     stderr: TextIO) -> tuple[argparse.Namespace | None, dict[str, str], int]:
    try:
        mappings, rest = split_mappings(argv)
    except UsageError as exc:
        stderr.write(f"{parser.prog}: error: {exc}\n")
        return None, {}, EXIT_ERROR
    try:
        import contextlib
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            return parser.parse_args(rest), mappings, EXIT_OK
    except SystemExit as exc:
        return None, {}, EXIT_ERROR if exc.code else EXIT_OK


def guarded(stderr: TextIO, work: Callable[[], Any]) -> tuple[bool, Any]:
    """Run a tool's expansion step: a user error or one of ours is reported on stderr.

    Returns (True, result), or (False, None) after reporting (the tool then exits 2).
    """
    from .errors import InternalError, XacroError
    try:
        return True, work()
    except InternalError as err:
        report_internal_error(stderr, err, 1)
    except XacroError as err:
        stderr.write(err.render() + "\n")
    except Exception as exc:   # a bug of ours, not the user's: say so instead of a traceback
        report_internal_error(stderr, InternalError(exc, None, None), 1)
    return False, None


def run_lint(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit lint FILE`: report silent mistakes; exit 0 when clean, 1 with findings, 2 on errors."""
    parser = input_parser("xacrokit lint", "Report mistakes that still expand, but not as meant.")
    parser.add_argument("--strict", action="store_true", help="exit 1 on any finding (the default)")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    from .lint import lint_file
    reporter = diagnostic_printer(stderr)
    ok, report = guarded(stderr, lambda: lint_file(options.input, mappings,
                                                   packages=dict(options.package),
                                                   root_dir=options.root_dir, on_warning=reporter,
                                                   **limit_settings(options)))
    if not ok:
        return EXIT_ERROR
    for finding in report.findings:
        stdout.write(finding.render() + "\n")
    count = len(report.findings)
    stdout.write(f"{options.input}: {count} finding{'s' if count != 1 else ''}\n")
    return EXIT_FINDINGS if count else EXIT_OK


def run_args(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit args FILE`: the declared xacro:args, their defaults and where they are declared."""
    parser = input_parser("xacrokit args", "List the <xacro:arg>s a file declares, with their defaults.")
    parser.add_argument("--format", choices=["text", "json"], default="text")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    from .api import expand_file
    from .lint import args_table
    ok, result = guarded(stderr, lambda: expand_file(options.input, mappings,
                                                     packages=dict(options.package),
                                                     root_dir=options.root_dir,
                                                     on_warning=lambda d: None,
                                                     **limit_settings(options)))
    if not ok:
        return EXIT_ERROR
    rows = args_table(result)
    if options.format == "json":
        import json
        stdout.write(json.dumps([{"name": n, "default": d, "declared_at": w,
                                  "value": result.context.args.get(n)} for n, d, w in rows],
                                indent=2) + "\n")
        return EXIT_OK
    if not rows:
        stdout.write(f"{options.input} declares no xacro:arg\n")
        return EXIT_OK
    table = [("ARG", "DEFAULT", "DECLARED AT")] + rows
    widths = [max(len(row[i]) for row in table) for i in range(2)]
    for name, default, where in table:
        stdout.write(f"{name:<{widths[0]}}  {default:<{widths[1]}}  {where}\n".rstrip() + "\n")
    return EXIT_OK


def tool_command(module: str) -> Callable[[Sequence[str], TextIO, TextIO], int]:
    """A subcommand that lives in its own module (`xacrokit.<module>.main`), imported only when run."""
    def run(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
        import importlib
        return importlib.import_module(f"xacrokit.{module}").main(argv, stdout, stderr)
    return run


SUBCOMMANDS: dict[str, Callable[[Sequence[str], TextIO, TextIO], int]] = {
    "lint": run_lint,
    "args": run_args,
    "check": tool_command("check"),
    "graph": tool_command("graph"),
    "info": tool_command("info"),
    "refactor": tool_command("refactor"),
    "view": tool_command("view"),
}


def main(argv: Sequence[str] | None = None, stdout: TextIO | None = None,
         stderr: TextIO | None = None) -> int:
    """`xacrokit [SUBCOMMAND] ...`: without a subcommand it expands like `xacro`."""
    argv = list(sys.argv[1:] if argv is None else argv)
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    if argv and argv[0] == "expand":
        argv = argv[1:]
    elif argv and argv[0] in SUBCOMMANDS:
        return SUBCOMMANDS[argv[0]](argv[1:], stdout, stderr)
    return run_expand(argv, "xacrokit", stdout, stderr, allow_lint=True)


def command(entry: Callable[[], int], argv: Sequence[str]) -> None:
    """Run a console script's entry point and exit with its status.

    An expansion exits without tearing the interpreter down: freeing every object of a big
    document one by one, then every module, costs more than some whole expansions (about
    15 ms for PR2). Its output is flushed first; the tools (view runs threads) exit normally.

    An expansion also runs without the cyclic garbage collector: the expansion itself pauses
    it anyway (deepstack), and its passes over the objects of the modules being imported
    cost about 1 ms of a 50 ms command. Nothing is left to collect before the process ends.
    """
    tool = bool(argv) and argv[0] in SUBCOMMANDS
    if not tool:
        gc.disable()
    code = entry()
    if tool:
        sys.exit(code)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except Exception:   # a closed pipe, say: the normal exit reports it as Python does
        sys.exit(code)
    os._exit(code)


def xacro_main(argv: Sequence[str] | None = None, stdout: TextIO | None = None,
               stderr: TextIO | None = None) -> int:
    """`xacro ...`: the drop-in command, printing only what the reference prints."""
    argv = list(sys.argv[1:] if argv is None else argv)
    return run_expand(argv, "xacro", stdout or sys.stdout, stderr or sys.stderr)
