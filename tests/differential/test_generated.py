"""Generative differential test: random, mostly valid xacro documents through the reference and us.

A grammar of the language's features (properties with value= and blocks, lazy evaluation and
scope="parent"/"global", `${}` arithmetic over ints, floats, strings, lists and dicts with the
math functions, macros with plain, default (`x:=1`), forwarded (`x:=^`, `x:=^|2`) and block
(`*b`, `**b`) parameters, nested, recursive and redefined macros, `xacro:call`,
`xacro:if`/`unless`, `xacro:element`/`attribute`, `xacro:arg` with `$(arg)` and mappings,
`$(eval)`, comments in front of xacro tags, `xacro:eval-comments`, whitespace and text nodes,
CDATA, PIs, a DOCTYPE entity, `xacro:include` of a second generated file with and without
`ns=` (also by glob), `xacro.load_yaml`) builds documents whose names and types are tracked, so
that most of them expand. A quarter of the documents also use untyped "wild" forms (any
expression, runs of `$`/braces, odd literals and params lists), and a tenth hold a statement
the reference rejects: then both must fail. Each document runs through the reference xacro
2.1.1 (a persistent worker in its own venv: tests/support/reference_worker.py) and through
xacrokit in-process, three ways (VARIANTS: api.process_file as the command does it, the same
with every subtree compiled at once, and expand_file's full document). When the reference
succeeds, our text must be byte-identical and we must warn exactly when it prints warnings;
when it fails, we must fail too, with a XacroError that is not an internal error. (Python's
own SyntaxWarnings, which the reference lets Python print and we report as located warnings,
are compared apart: each one we report, Python gave the reference too.)

The generator stays away from the documented deliberate differences (README, "Deliberate
differences"): no `scope="parent"` at the top level, `xacro:attribute` values are always text,
evaluated comments never contain `--`, no parameter lists of spaces only, no self-include, no
`$(find)`/`$(dirname)`, no sandbox limits; and from the reference's recursion limit (macros
recurse at most a few levels: the reference fails from ~248 levels, xacrokit does not).

Discrepancies found are kept in SEEDS as explicit examples (run first, in every mode) while
the generator goes on producing such inputs. To look past a known one, leave its forms out
with `XACROKIT_GEN_AVOID=tag,...` (the tags of SEEDS); `XACROKIT_GEN_SEEDS=0` runs the
generator alone.

The default run is small and derandomised (deterministic); `XACROKIT_FUZZ=long` runs many more
examples with fresh randomness. `XACROKIT_GEN_EXAMPLES=N` sets the number of examples.
"""

from __future__ import annotations

import difflib
import os
import shutil
import tempfile
import warnings as python_warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, event, example, given, note, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from support.reference_worker import ReferenceWorker, reference_available  # noqa: E402

LONG = os.environ.get("XACROKIT_FUZZ", "") == "long"
# XACROKIT_GEN_AVOID=tag,...: leave out the forms of a known discrepancy, to look past it
# ("chain": chained comparisons; "libyaml": YAML that libyaml and PyYAML read differently;
# "cycle": containers that hold themselves; "late-str": a part of a text changed by a later part)
AVOID = set(filter(None, os.environ.get("XACROKIT_GEN_AVOID", "").split(",")))
EXAMPLES = int(os.environ.get("XACROKIT_GEN_EXAMPLES") or (5000 if LONG else 300))

GENERATED = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=not LONG,
                     suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                            HealthCheck.filter_too_much], print_blob=True)

VARIANTS = ("process_file", "document", "compiled")
# warning categories Python does not show by default
SILENT = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)
XACRO_NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'
ENTRY = "robot.xacro"

INT, FLOAT, STR, BOOL, LIST, DICT, ANY = "int", "float", "str", "bool", "list", "dict", "any"
NUMERIC = (INT, FLOAT)
TYPES = (INT, FLOAT, STR, BOOL, LIST, DICT)

# Words for strings: none of them, alone or joined, reads as a number, a boolean, inf or nan
# (property values that do are turned into numbers by the reference's literal evaluation).
WORDS = ["a", "ab", "link", "base_link", "x y", "Q", "arm", "wheel", "é", "中", "<&>", 'say "hi"',
         "", " ", "tab\\there", "it's", "b\\\\s", "c\\x01r\\rx\\x00y", "😀", "\\u2028\\x85"]
TEXT_WORDS = ["a", "link", "x y", "wheel", "é", "1", "2.5", "-3", "true", "{", "}", "(", ")", "'",
              "q'r", '"', ":", ";", "_", "#"]
TAGS = ["link", "joint", "visual", "origin", "a", "b", "item", "data", "my-tag", "x.y"]
ATTR_NAMES = ["name", "xyz", "rpy", "value", "size", "type", "k"]
SEPARATORS = ["\n  ", "", "\n", " ", "\n\n  ", "\n    \n  ", "\t", "\n\n\n"]
INT_LITERALS = ["0", "1", "42", "-7", "+3", " 5 ", "007", "12"]
FLOAT_LITERALS = ["2.5", "-0.5", "1e3", "1E-2", ".5", "5.", "0.1", "3.14159", "100.125", "1.0"]
BOOL_LITERALS = ["true", "false", "True", "False"]
STR_LITERALS = ["abc", "hello world", "'quoted'", "'a b'", "x_1", "1_000", "é", "a&amp;b", "&lt;&gt;",
                "", "  ", "base_link"]
COND_LITERALS = ["true", "false", "1", "0", "True", "False", "2", " 0 "]
ARG_VALUES = {INT: ["3", "-2", "10", "0", " 4 "], FLOAT: ["2.5", "0.125", "-1.5"],
              STR: ["left", "right", "x y", "é", "a_b"], BOOL: ["true", "false", "1", "0", "True"]}
# mapped values may also hold what the lexers would treat specially (used as text only)
MAPPED_WORDS = ["a$b", "${1}", "$(arg u0)", 'x"y', "<&>", "", " pad "]


def attr_escape(text: str) -> str:
    return (text.replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;")
            .replace("\n", "&#10;").replace("\t", "&#9;"))


def text_escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;")


# -- the tracked model -----------------------------------------------------------------------------

@dataclass
class Param:
    name: str
    kind: str   # "req", "def", "fwd", "fwddef", "block", "multi"
    type: str


@dataclass
class Macro:
    name: str                      # as called: "m3" or "n0.qm1"
    params: list[Param]
    exports: dict[str, str] = field(default_factory=dict)    # scope="parent" properties
    gexports: dict[str, str] = field(default_factory=dict)   # scope="global" properties
    small: bool = False            # recursive: its int parameter takes small values only
    callable: dict[str, "Macro"] = field(default_factory=dict)  # what its body may call (no cycles)


@dataclass
class Scope:
    """What is visible where the generator writes: properties (name -> type), blocks, macros."""

    props: dict[str, str]
    blocks: dict[str, str]       # name -> "*" (element) or "**" (contents)
    macros: dict[str, Macro]
    kind: str                    # "global" (top table), "macro" (a body), "nsinc" (ns= include top)
    conditional: bool = False    # inside xacro:if/unless: definitions may not happen
    defs: bool = True            # definitions allowed (not in blocks, evaluated elsewhere)
    macro: Macro | None = None   # the macro whose body this is (for its exports)
    temps: set[str] = field(default_factory=set)

    def branch(self, **changes: Any) -> "Scope":
        values = dict(props=dict(self.props), blocks=dict(self.blocks), macros=dict(self.macros),
                      kind=self.kind, conditional=self.conditional, defs=self.defs, macro=self.macro,
                      temps=set(self.temps))
        values.update(changes)
        return Scope(**values)

    def stable_props(self) -> dict[str, str]:
        return {k: v for k, v in self.props.items() if k not in self.temps}


class Gen:
    """Draws one random document (plus maybe an included file and mappings) from hypothesis."""

    def __init__(self, draw: Callable[[Any], Any]) -> None:
        self.draw = draw
        self.counter = 0
        self.budget = draw(st.integers(6, 60))
        self.args: dict[str, str] = {}       # usable args: name -> kind (INT, FLOAT, STR, BOOL)
        self.mappings: dict[str, str] = {}
        self.files: dict[str, str] = {}
        self.include: dict[str, Any] | None = None   # the generated included file, once made
        self.kinds: list[str] = []

    # -- drawing helpers -------------------------------------------------------------------------

    def int(self, lo: int, hi: int) -> int:
        return self.draw(st.integers(lo, hi))

    def pick(self, items: list[Any]) -> Any:
        return self.draw(st.sampled_from(items))

    def chance(self, percent: int) -> bool:
        """True with the given probability; shrinks towards False."""
        return self.draw(st.integers(0, 99)) >= 100 - percent

    def weighted(self, options: list[tuple[int, Any]]) -> Any:
        total = sum(w for w, _ in options if w > 0)
        roll = self.draw(st.integers(0, total - 1))
        for weight, item in options:
            if weight <= 0:
                continue
            if roll < weight:
                return item
            roll -= weight
        raise AssertionError("unreachable")

    def fresh(self, prefix: str) -> str:
        self.counter += 1
        return f"{prefix}{self.counter}"

    def sep(self) -> str:
        return self.pick(SEPARATORS)

    # -- expressions (Python source inside ${}: never '{' or '}', strings in single quotes) ----------

    def ref(self, sc: Scope, t: str) -> str | None:
        if sc.macro is not None and self.chance(50):
            # in a macro body, prefer its parameters
            names = sorted(p.name for p in sc.macro.params
                           if p.name in sc.props and (sc.props[p.name] == t or t == ANY))
            if names:
                return self.pick(names)
        names = sorted(n for n, ty in sc.props.items() if ty == t or t == ANY)
        return self.pick(names) if names else None

    def expr(self, sc: Scope, t: str, depth: int = 2) -> str:
        if t == ANY:
            t = self.pick([INT, FLOAT, STR, BOOL, LIST, DICT, ANY])
            if t == ANY:
                return self.any_str(sc, depth)
        ref = self.ref(sc, t)
        leaf = depth <= 0 or self.chance(35)
        if ref is not None and self.chance(45 if leaf else 25):
            return ref
        method = getattr(self, f"expr_{t}")
        return method(sc, depth, leaf)

    def num(self, sc: Scope, depth: int) -> str:
        return self.expr(sc, self.pick([INT, FLOAT]), depth)

    def arg_of(self, kind: str) -> str | None:
        names = sorted(n for n, k in self.args.items() if k == kind)
        return self.pick(names) if names else None

    def expr_int(self, sc: Scope, depth: int, leaf: bool) -> str:
        if leaf:
            return str(self.int(-3, 12))
        d = depth - 1
        options: list[tuple[int, Callable[[], str]]] = [
            (3, lambda: f"({self.expr(sc, INT, d)} + {self.expr(sc, INT, d)})"),
            (2, lambda: f"({self.expr(sc, INT, d)} - {self.expr(sc, INT, d)})"),
            (2, lambda: f"({self.expr(sc, INT, d)} * {self.expr(sc, INT, d)})"),
            (1, lambda: f"({self.expr(sc, INT, d)} // {self.pick(['2', '3', '-2', '7'])})"),
            (1, lambda: f"({self.expr(sc, INT, d)} % {self.pick(['2', '3', '5'])})"),
            (1, lambda: f"({self.int(-3, 12)} ** {self.int(0, 3)})"),
            (1, lambda: f"len({self.expr(sc, self.pick([STR, LIST, DICT]), d)})"),
            (1, lambda: f"int({self.expr(sc, FLOAT, d)})"),
            (1, lambda: f"round({self.expr(sc, FLOAT, d)})"),
            (1, lambda: f"{self.pick(['floor', 'ceil', 'math.floor', 'math.ceil'])}({self.expr(sc, FLOAT, d)})"),
            (1, lambda: f"{self.pick(['max', 'min'])}({self.expr(sc, INT, d)}, {self.expr(sc, INT, d)})"),
            (1, lambda: f"{self.expr(sc, LIST, d)}[{self.pick(['0', '-1'])}]"),
            (1, lambda: f"{self.expr(sc, DICT, d)}['a']"),
            (1, lambda: f"{self.expr(sc, DICT, d)}.get('z', {self.expr(sc, INT, d)})"),
            (1, lambda: f"({self.expr(sc, INT, d)} if {self.expr(sc, BOOL, d)} else {self.expr(sc, INT, d)})"),
            (1, lambda: f"python.sum({self.expr(sc, LIST, d)})"),
            (1, lambda: f"python.abs({self.expr(sc, INT, d)})"),
            (1, lambda: f"int({self.expr(sc, BOOL, d)})"),
            (1, lambda: f"int('{self.int(0, 99)}')"),
            (1, lambda: f"python.divmod({self.expr(sc, INT, d)}, 3)[0]"),
            (1, lambda: f"math.gcd({self.expr(sc, INT, d)}, {self.int(1, 12)})"),
        ]
        name = self.arg_of(INT)
        if name:
            options.append((2, lambda: f"($(arg {name}))"))
            options.append((1, lambda: f"int(xacro.arg('{name}'))"))
        return self.weighted(options)()

    def expr_float(self, sc: Scope, depth: int, leaf: bool) -> str:
        if leaf:
            return self.pick(["0.5", "1.5", "-2.25", "3.0", "1e-3", "2.", ".25", "1e2", "0.1", "pi",
                              "math.pi", "math.e", "123456789.123", "1.0000001", "-0.0"])
        d = depth - 1
        options: list[tuple[int, Callable[[], str]]] = [
            (3, lambda: f"({self.num(sc, d)} / {self.pick(['2', '3', '4.0', '0.5', '7', '-3'])})"),
            (2, lambda: f"({self.expr(sc, FLOAT, d)} + {self.num(sc, d)})"),
            (2, lambda: f"({self.expr(sc, FLOAT, d)} * {self.num(sc, d)})"),
            (1, lambda: f"({self.num(sc, d)} - {self.expr(sc, FLOAT, d)})"),
            (2, lambda: f"{self.pick(['sin', 'cos', 'math.sin', 'radians', 'degrees', 'math.atan', 'math.fabs'])}({self.num(sc, d)})"),
            (1, lambda: f"{self.pick(['atan2', 'math.hypot'])}({self.num(sc, d)}, {self.num(sc, d)})"),
            (1, lambda: f"sqrt(({self.num(sc, d)}) ** 2 + 1)"),
            (1, lambda: f"math.log(({self.num(sc, d)}) ** 2 + 1)"),
            (1, lambda: f"math.exp({self.pick(['0', '1', '-2', '0.5'])})"),
            (1, lambda: f"float({self.expr(sc, INT, d)})"),
            (1, lambda: f"round({self.expr(sc, FLOAT, d)}, {self.int(0, 3)})"),
            (1, lambda: f"({self.expr(sc, FLOAT, d)} if {self.expr(sc, BOOL, d)} else {self.expr(sc, FLOAT, d)})"),
            (1, lambda: f"math.fmod({self.num(sc, d)}, 3)"),
            (1, lambda: f"({self.expr(sc, INT, d)} * 0.1)"),
            (1, lambda: f"float('{self.pick(['1.5', '2', '-0.25', '1e-7'])}')"),
            (1, lambda: f"math.copysign({self.expr(sc, FLOAT, d)}, -1)"),
            (1, lambda: (lambda n: f"({n} ** 0.5 if {n} > 0 else 0.0)")(self.num(sc, d))),
        ]
        name = self.arg_of(FLOAT)
        if name:
            options.append((2, lambda: f"($(arg {name}))"))
        return self.weighted(options)()

    def str_literal(self) -> str:
        word = self.pick(WORDS)
        return "'" + word.replace("'", "\\'") + "'"

    def expr_str(self, sc: Scope, depth: int, leaf: bool) -> str:
        """A string that never reads as a number or a boolean."""
        if leaf:
            return self.str_literal()
        d = depth - 1
        options: list[tuple[int, Callable[[], str]]] = [
            (3, lambda: f"({self.expr(sc, STR, d)} + {self.expr(sc, STR, d)})"),
            (1, lambda: f"({self.expr(sc, STR, d)} * {self.int(0, 3)})"),
            (1, lambda: f"{self.expr(sc, STR, d)}.{self.pick(['upper', 'strip', 'title', 'lower'])}()"),
            (1, lambda: f"{self.expr(sc, STR, d)}.replace('a', 'b')"),
            (1, lambda: f"{self.expr(sc, STR, d)}[1:]"),
            (1, lambda: f"'_'.join([{self.expr(sc, STR, d)}, {self.expr(sc, STR, d)}])"),
            (1, lambda: f"('%s_%d' % ({self.expr(sc, STR, d)}, {self.expr(sc, INT, d)}))"),
            (2, lambda: f"('v%s' % ({self.expr(sc, ANY, d)},))"),
            (2, lambda: f"('x' + str({self.expr(sc, ANY, d)}))"),
            (1, lambda: f"({self.expr(sc, STR, d)} if {self.expr(sc, BOOL, d)} else {self.expr(sc, STR, d)})"),
            (1, lambda: f"str({self.expr(sc, self.pick([LIST, DICT]), d)})"),
            (1, lambda: f"{self.expr(sc, STR, d)}.center(7, '*')"),
            (1, lambda: f"('w%.2f' % {self.num(sc, d)})"),
            (1, lambda: f"('k' + python.repr({self.expr(sc, ANY, d)}))"),
        ]
        name = self.arg_of(STR)
        if name:
            options.append((2, lambda: f"xacro.arg('{name}')"))
            options.append((1, lambda: f"'$(arg {name})'"))
        return self.weighted(options)()

    def any_str(self, sc: Scope, depth: int) -> str:
        """A string that may read as a number (fine where only its text is used)."""
        d = max(depth - 1, 0)
        return self.weighted([
            (2, lambda: f"str({self.num(sc, d)})"),
            (1, lambda: f"('%.3f' % {self.num(sc, d)})"),
            (1, lambda: f"('%d' % {self.expr(sc, INT, d)})"),
            (1, lambda: f"python.repr({self.expr(sc, STR, d)})"),
            (1, lambda: f"str({self.expr(sc, BOOL, d)})"),
            (1, lambda: f"xacro.arg('{self.pick(sorted(self.args))}')" if self.args else "'q'"),
            (1, lambda: f"str(xacro.tokenize({self.pick([repr('a b,c;d'), repr(' x  y '), repr('')])}))"),
            (1, lambda: f"xacro.abs_filename({self.pick([repr('d.yaml'), repr('sub/x.xacro')])})"),
            # messages go to stderr and the call gives ''
            (1, lambda: f"xacro.{self.pick(['message', 'warning'])}('note', {self.expr(sc, INT, 0)})"),
        ])()

    def expr_bool(self, sc: Scope, depth: int, leaf: bool) -> str:
        if leaf:
            return self.pick(["True", "False"])
        d = depth - 1

        def compare() -> str:
            t = self.pick([INT, FLOAT, STR, LIST])
            if t in NUMERIC:
                op = self.pick(["<", "<=", ">", ">=", "==", "!="])
                return f"({self.num(sc, d)} {op} {self.num(sc, d)})"
            return f"({self.expr(sc, t, d)} {self.pick(['==', '!='])} {self.expr(sc, t, d)})"

        return self.weighted([
            (4, compare),
            (1, lambda: f"(not {self.expr(sc, BOOL, d)})"),
            (1, lambda: f"({self.expr(sc, BOOL, d)} and {self.expr(sc, BOOL, d)})"),
            (1, lambda: f"({self.expr(sc, BOOL, d)} or {self.expr(sc, BOOL, d)})"),
            (1, lambda: f"({self.expr(sc, INT, d)} in {self.expr(sc, LIST, d)})"),
            (1, lambda: f"({self.expr(sc, STR, d)} in {self.expr(sc, STR, d)})"),
            (1, lambda: f"('a' in {self.expr(sc, DICT, d)})"),
            (1, lambda: f"{self.expr(sc, STR, d)}.startswith('a')"),
            (1, lambda: f"bool({self.expr(sc, INT, d)})"),
            (1, lambda: f"({self.expr(sc, INT, d)} % 2 == 0)"),
            # chained comparisons stop at the first false one: what follows is not evaluated
            (0 if "chain" in AVOID else 1, lambda: f"({self.num(sc, d)} < {self.num(sc, d)} <= {self.num(sc, d)})"),
            (0 if "chain" in AVOID else 1,
             lambda: f"({self.num(sc, d)} > {self.num(sc, d)} > python.len({self.mutate(sc, LIST, d)}))"),
        ])()

    def expr_list(self, sc: Scope, depth: int, leaf: bool) -> str:
        """A non-empty list of ints."""
        if leaf:
            return "[" + ", ".join(str(self.int(-3, 9)) for _ in range(self.int(1, 3))) + "]"
        d = depth - 1
        return self.weighted([
            (2, lambda: "[" + ", ".join(self.expr(sc, INT, d) for _ in range(self.int(1, 3))) + "]"),
            (1, lambda: f"({self.expr(sc, LIST, d)} + {self.expr(sc, LIST, d)})"),
            (1, lambda: f"({self.expr(sc, LIST, d)} * {self.int(1, 2)})"),
            (1, lambda: f"python.sorted({self.expr(sc, LIST, d)})"),
            (1, lambda: f"sorted({self.expr(sc, LIST, d)})"),            # deprecation warning
            (1, lambda: f"list(python.reversed({self.expr(sc, LIST, d)}))"),
            (1, lambda: f"[x * 2 for x in {self.expr(sc, LIST, d)}]"),
            (1, lambda: f"{self.expr(sc, LIST, d)}[:2]"),
            (1, lambda: f"list(map(int, {self.expr(sc, LIST, d)}))"),
            (1, lambda: f"list(python.range(1, {self.int(2, 5)}))"),
            (1, lambda: f"([{self.expr(sc, INT, d)}] + {self.expr(sc, LIST, d)})"),
            (1, lambda: f"python.sorted({self.expr(sc, LIST, d)}, reverse=True)"),
            (1, lambda: self.mutate(sc, LIST, d)),
        ])()

    def mutate(self, sc: Scope, t: str, depth: int) -> str:
        """A list or dict property changed in place (the change is seen wherever it is used next)."""
        ref = self.ref(sc, t)
        if ref is None or "late-str" in AVOID:
            return self.expr(sc, t, 0)
        if t == LIST:
            change = self.pick([f"append({self.expr(sc, INT, depth)})", f"extend({self.expr(sc, LIST, depth)})",
                                "sort()", "reverse()", f"insert(0, {self.expr(sc, INT, 0)})"])
        else:
            # update(b=ANY) may store the dict in itself: a cycle ("cycle": its text, `{...}`)
            anything = self.expr(sc, INT if "cycle" in AVOID else ANY, depth)
            change = self.pick([f"update(b={anything})", f"setdefault('c', {self.expr(sc, INT, 0)})",
                                f"update(dict(d={self.expr(sc, INT, 0)}))"]
                               + ([] if "cycle" in AVOID else [f"update(b={ref})"]))
        return f"({ref}.{change} or {ref})"

    def expr_dict(self, sc: Scope, depth: int, leaf: bool) -> str:
        """A dict with an int under 'a'."""
        if leaf:
            return f"dict(a={self.int(-3, 9)})"
        d = depth - 1
        return self.weighted([
            (2, lambda: f"dict(a={self.expr(sc, INT, d)}, b={self.expr(sc, ANY, d)})"),
            (1, lambda: f"dict({self.expr(sc, DICT, d)}, c={self.expr(sc, INT, d)})"),
            (1, lambda: f"python.dict(a={self.expr(sc, INT, d)}, s={self.expr(sc, STR, d)})"),
            (1, lambda: f"xacro.dotify(dict(a={self.expr(sc, INT, d)}))"),
            (1, lambda: self.mutate(sc, DICT, d)),
        ])()

    def eval_ext(self) -> str:
        """$(eval ...): no parentheses inside (the lexer ends the call at the first ')')."""
        options: list[tuple[int, Callable[[], str]]] = [
            (2, lambda: f"{self.int(0, 9)} + {self.int(0, 9)} * {self.int(0, 9)}"),
            (1, lambda: f"pi * {self.int(1, 3)}"),
            (1, lambda: f"{self.int(1, 20)} / {self.pick(['4', '3', '8'])}"),
            (1, lambda: f"{self.int(1, 20)} // 3"),
            (1, lambda: f"2 ** {self.int(0, 10)}"),
            (1, lambda: "true and false"),
            (1, lambda: f"'{self.pick(['a', 'b', 'x y'])}' * {self.int(0, 3)}"),
            (1, lambda: f"'{self.pick(['a', 'b'])}' if true else 'c'"),
            (1, lambda: f"[1, 2, {self.int(0, 9)}][-1]"),
        ]
        # in $(eval), args are converted like roslaunch's "auto" type: '3' is 3, 'true' is True
        word = self.arg_of(STR)
        if word:
            options.append((2, lambda: f"{word} + '_x'"))
        if self.args:
            name = self.pick(sorted(self.args))
            options.append((1, lambda: name + " == " + self.pick(["3", "'left'", "True", "2.5"])))
            options.append((1, lambda: f"{name} * 2"))
        return "$(eval " + self.weighted(options)() + ")"

    # -- wild forms: untyped, often failing (then both must fail) -----------------------------------

    def wild_expr(self, sc: Scope, depth: int = 2) -> str:
        """Any Python-ish expression over the names in scope, operators and exposed functions.
        Stays clear of what prints addresses (function, map or generator objects), hash-ordered
        sets, and the sandbox's documented size bounds (small ints, small exponents)."""
        if depth <= 0 or self.chance(30):
            return self.weighted([
                (3, lambda: str(self.int(-2, 20))),
                (2, lambda: self.pick(["0.5", "1e-7", "1e300", "-0.0", "1.5e16", "2.0", "0.1", "3.", "1_0"])),
                (3, lambda: self.pick(["''", "'a'", "'ab'", "'3'", "' 1 '", "'x y'", "'\\''", '"q"', "'%s'", "'1.5'"])),
                (2, lambda: self.pick(["True", "False", "None", "pi", "e", "inf", "nan", "tau"])),
                (4, lambda: self.ref(sc, ANY) or "1"),
                (1, lambda: "[" + ", ".join(self.wild_expr(sc, 0) for _ in range(self.int(0, 3))) + "]"),
                (1, lambda: "(" + ", ".join(self.wild_expr(sc, 0) for _ in range(self.int(0, 3))) + ",)"),
            ])()
        d = depth - 1
        w = lambda: self.wild_expr(sc, d)  # noqa: E731
        return self.weighted([
            (6, lambda: f"({w()} {self.pick(['+', '-', '*', '/', '//', '%', '==', '!=', '<', '<=', '>', '>=', 'and', 'or', 'in', 'not in', 'is', 'is not', '&', '|', '^'])} {w()})"),
            (1, lambda: f"({w()} ** {self.pick(['0', '1', '2', '3', '-1', '0.5'])})"),
            (1, lambda: f"({w()} {self.pick(['<<', '>>'])} {self.int(0, 8)})"),
            (2, lambda: f"({self.pick(['-', '+', 'not ', '~'])}{w()})"),
            (1, lambda: f"({w()} if {w()} else {w()})"),
            (0 if "chain" in AVOID else 1, lambda: f"({w()} < {w()} <= {w()})"),
            (2, lambda: f"{w()}[{self.pick(['0', '-1', '1:', '::-1', ':2', '::2', '1:-1'])}]"),
            (3, lambda: f"{self.pick(['len', 'str', 'int', 'float', 'bool', 'round', 'list', 'python.abs', 'python.repr', 'python.tuple', 'python.sum', 'python.any', 'python.all', 'python.ord', 'python.type', 'sqrt', 'floor', 'math.ceil', 'math.isnan', 'math.trunc', 'math.log10', 'math.factorial', 'python.sorted'])}({w()})"),
            (2, lambda: f"{self.pick(['min', 'max', 'round', 'math.pow', 'math.gcd', 'python.divmod', 'python.isinstance', 'atan2', 'math.comb', 'math.copysign'])}({w()}, {w()})"),
            (1, lambda: f"python.isinstance({w()}, {self.pick(['python.int', 'python.float', 'python.str', 'python.list', 'python.bool'])})"),
            (2, lambda: f"{w()}.{self.pick(['upper()', 'split()', 'strip()', 'count(' + repr('a') + ')', 'find(' + repr('b') + ')', 'zfill(3)', 'startswith(' + repr('a') + ')', 'isdigit()', 'title()', 'real', 'imag', 'is_integer()', 'bit_length()', 'index(1)', 'count(1)', 'keys()', 'values()', 'items()', 'get(' + repr('a') + ')'])}"),
            (1, lambda: f"'-'.join({w()})"),
            (1, lambda: f"[x {self.pick(['* 2', '+ 1', 'or 0', ''])} for x in {w()}]"),
            (1, lambda: f"[x for x in {w()} if x]"),
            (1, lambda: f"python.sum(x for x in {w()})"),
            (1, lambda: f"(lambda v: v {self.pick(['* 2', '+ 1', 'or 0'])})({w()})"),
            (1, lambda: f"list(map(lambda v: v {self.pick(['* 2', '+ 1'])}, {w()}))"),
            (1, lambda: f"python.sorted({w()}, key=lambda v: -v)"),
            (1, lambda: f"list(python.{self.pick(['zip', 'enumerate', 'reversed', 'range'])}({w()}))"),
            (1, lambda: f"max(*{w()})"),
            (1, lambda: f"({self.pick([repr('%s'), repr('%d'), repr('%5.2f'), repr('%r'), repr('%x'), repr('<%s|%s>')])} % {w()})"),
            (1, lambda: f"dict(a={w()}, b={w()})"),
            (1, lambda: "'a' 'b'"),
            (1, lambda: f"str({w()}) + {w()}"),
        ])()

    def wild_text(self) -> str:
        """Runs of `$`, braces and parentheses: the lexer of `${}` and `$()`."""
        tokens = ["$", "$$", "$$$", "{", "}", "(", ")", "${", "$(", "${1}", "${'}'}", "$(arg", "a", " ",
                  "'", '"', "${ }", "$()", "$(eval 1)", "$(cwd)", "${2}${3}", "$(optenv XACROKIT_GEN_NOPE dflt)",
                  "$(env XACROKIT_GEN_NOPE)", "$${", "$$(", "$$${1}", "${$(eval 2)}", "$(eval ${1} + 1)"]
        if self.args:
            name = self.pick(sorted(self.args))
            tokens += [f"$(arg {name})", f"$(arg {name}", f"${{'$(arg {name})'}}", f"$(arg ${{'{name}'}})"]
        return "".join(self.pick(tokens) for _ in range(self.int(1, 5)))

    WILD_LITERALS = ["١٢", "１２", "٣.٥", "1_0", " 1_0 ", "Infinity", "-nan", "NaN", "1e400", "0x10", "0o7",
                     "0b1", "1.5j", "TRUE", "yes", "None", "none", "1,5", "--1", "+-1", "1e", "e1", ".", "-",
                     "&#x2003;7&#x2003;", "7&#xA0;", "&#9;3", "1.", "-.5", "+.5e-3", "00", "-0", "0.0",
                     "'5'", "''", "'", "'a'b'", "\"x\"", "true ", "False", "1 2", "١", "²", "½", "0_1"]

    # -- values in attributes and text ------------------------------------------------------------

    def dollar_escape(self, sc: Scope) -> str:
        """`$${name}` / `$$(...)`: literal text, but evaluated again where a block is inserted."""
        names = sorted(n for n, t in self.top_props.items() if n not in self.top_temps)
        if names and self.chance(60):
            return "$${" + self.pick(names) + "}"
        # `$$(x)` gives `$(x)`, which a second evaluation (of a block) would reject
        return self.pick(["$$(x)", "$ ", "a$ "] if sc.defs else ["$ ", "a$ "])

    def dollar(self, source: str, escape: Callable[[str], str] = attr_escape) -> str:
        """`${source}`, escaped, sometimes with spaces or newlines around the expression."""
        pad = self.pick(["", "", " ", "\n "]) if self.chance(15) else ""
        return "${" + escape(pad + source + pad) + "}"

    def piece(self, sc: Scope, escape: Callable[[str], str]) -> str:
        options: list[tuple[int, Callable[[], str]]] = [
            (4, lambda: escape(self.pick(TEXT_WORDS))),
            (6, lambda: self.dollar(self.expr(sc, ANY, self.int(0, 2)), escape)),
            (1, lambda: self.pick(["&amp;", "&lt;", "&gt;", "&quot;", "&#233;", "&#10;", "&#9;", "&#x41;"])),
            (1, lambda: self.dollar_escape(sc)),
            (1, lambda: escape(self.eval_ext())),
        ]
        if self.args:
            options.append((2, lambda: f"$(arg {self.pick(sorted(self.args))})"))
        if self.entity:
            options.append((1, lambda: "&foo;"))
        if self.wild:
            options.append((2, lambda: self.dollar(self.wild_expr(sc), escape)))
            options.append((1, lambda: escape(self.wild_text())))
            options.append((1, lambda: self.pick(["\t", "\n", "\r\n", "  "])))
        return self.weighted(options)()

    def value(self, sc: Scope, escape: Callable[[str], str] = attr_escape) -> str:
        count = self.weighted([(3, 1), (3, 2), (1, 3), (1, 0)])
        parts = [self.piece(sc, escape) for _ in range(count)]
        glue = self.pick(["", " ", "_"])
        return glue.join(parts)

    def condition(self, sc: Scope) -> str:
        options: list[tuple[int, Callable[[], str]]] = [
            (6, lambda: "${" + attr_escape(self.expr(sc, BOOL, 2)) + "}"),
            (2, lambda: "${" + attr_escape(self.expr(sc, self.pick([INT, FLOAT, LIST]), 1)) + "}"),
            (2, lambda: self.pick(COND_LITERALS)),
            (1, lambda: "${" + attr_escape(f"'true' if {self.expr(sc, BOOL, 1)} else 'false'") + "}"),
        ]
        name = self.arg_of(BOOL)
        if name:
            options.append((2, lambda: f"$(arg {name})"))
        if self.wild:
            options.append((2, lambda: self.pick(self.WILD_LITERALS)))
            options.append((2, lambda: self.dollar(self.wild_expr(sc))))
        if self.args:
            arg = self.pick(sorted(self.args))
            options.append((1, lambda: attr_escape(f"$(eval {arg} == '{self.pick(['3', 'left', 'true'])}')")))
        return self.weighted(options)()

    def typed_value(self, sc: Scope, t: str) -> str:
        """An attribute value (escaped) that a property or parameter of type `t` can take."""
        literals = {INT: INT_LITERALS, FLOAT: FLOAT_LITERALS, BOOL: BOOL_LITERALS,
                    STR: STR_LITERALS}.get(t)
        options: list[tuple[int, Callable[[], str]]] = [
            (4, lambda: self.dollar(self.expr(sc, t, self.int(0, 2))))]
        if t == "small":
            return str(self.int(0, 3))
        if literals:
            options.append((3, lambda: self.pick(literals)))
        if t == STR:
            options.append((1, lambda: self.pick(["w", "x", "link_"]) + "${" + attr_escape(self.expr(sc, ANY, 1)) + "}"))
        if t in (INT, FLOAT, STR, BOOL):
            name = self.arg_of(t)
            if name:
                options.append((2, lambda: f"$(arg {name})"))
        return self.weighted(options)()

    # -- statements --------------------------------------------------------------------------------

    def body(self, sc: Scope, depth: int, count: tuple[int, int], context: str) -> str:
        """A sequence of statements with whitespace between them."""
        out = []
        for _ in range(self.int(*count)):
            if self.budget <= 0:
                break
            self.budget -= 1
            out.append(self.sep())
            out.append(self.statement(sc, depth, context))
        if out:
            out.append(self.sep())
        return "".join(out)

    def statement(self, sc: Scope, depth: int, context: str) -> str:
        """context: "top" (document element of a file), "body" (macro body), "elem" (inside an element)."""
        defs = sc.defs
        top = context == "top" and not sc.conditional and sc.kind != "macro"
        nested = depth > 0
        options: list[tuple[int, str]] = [
            (6, "element"),
            (3, "text"),
            (3, "comment"),
            (8 if defs else 0, "property"),
            (2 if defs and any("." not in n for n in sc.props) else 0, "redefine"),
            (1 if defs else 0, "default"),
            (1 if defs else 0, "forward"),
            (1 if defs else 0, "remove"),
            (2 if defs else 0, "block_property"),
            (5 if defs and nested and context != "body" else 1 if defs and nested else 0, "macro"),
            (12 if sc.macros else 0, "call"),
            (1 if sc.macros else 0, "dynamic_call"),
            (3 if nested else 1, "if"),
            (2 if nested else 0, "xelement"),
            (2, "xattribute"),
            (2 if sc.blocks else 0, "insert_block"),
            (4 if sc.macro is not None and any(p.type == "block" for p in sc.macro.params) else 0,
             "insert_param_block"),
            (2 if top else 0, "arg"),
            (3 if top and self.is_main and self.include_allowed else 0, "include"),
            (1 if defs else 0, "eval_comments"),
            (1 if defs and nested and top else 0, "recursive"),
            (1, "cdata"),
            (1 if defs and top else 0, "quirk_remove_missing"),
            (1 if defs and any(not m.small and "." not in m.name and m.name in self.own_macros
                               for m in sc.macros.values()) else 0, "redefine_macro"),
            (1 if defs else 0, "xelement_tag"),
            (1 if defs else 0, "global_symbol"),
            (1 if self.alias else 0, "alias"),
            (3 if self.errors else 0, "error"),
            (3 if self.wild and defs else 0, "wild_literal"),
            (2 if self.wild and defs and nested else 0, "wild_params"),
            (2 if top and self.is_main and not self.yaml else 0, "yaml"),
        ]
        kind = self.weighted(options)
        self.kinds.append(kind)
        return getattr(self, f"st_{kind}")(sc, depth, context)

    # elements and text

    def attributes(self, sc: Scope, names: list[str] | None = None) -> str:
        chosen = names if names is not None else [
            n for n in ATTR_NAMES if self.chance(25)]
        out = "".join(f' {n}="{self.value(sc)}"' for n in chosen)
        if self.chance(4):
            out += ' xacro:note="dropped"'
        if self.chance(3):
            out += f" {XACRO_NS}"
        return out

    def st_element(self, sc: Scope, depth: int, context: str) -> str:
        tag = self.pick(TAGS)
        attrs = self.attributes(sc)
        if depth <= 0 or self.chance(30):
            return f"<{tag}{attrs}/>"
        if self.chance(30):
            return f"<{tag}{attrs}>{self.value(sc, text_escape)}</{tag}>"
        inner = self.body(sc, depth - 1, (0, 3), "elem")
        return f"<{tag}{attrs}>{inner}</{tag}>"

    def st_text(self, sc: Scope, depth: int, context: str) -> str:
        return self.value(sc, text_escape)

    def comment_text(self) -> str:
        words = [self.pick(["note", "a b", "${not evaluated}", "x", "é", "<tag>", "-", "&"]) for _ in range(self.int(0, 3))]
        text = " ".join(words)
        if self.eval_comments_used:
            # plain comments may be evaluated after an eval-comments one: keep them expression-free
            text = text.replace("${not evaluated}", "not evaluated")
        pad = " " if "-" in text else self.pick(["", " "])
        return pad + text + pad

    def st_comment(self, sc: Scope, depth: int, context: str) -> str:
        count = self.weighted([(4, 1), (1, 2)])
        parts = [f"<!--{self.comment_text()}-->" for _ in range(count)]
        return self.pick(["", "\n", "\n\n"]).join(parts)

    def st_cdata(self, sc: Scope, depth: int, context: str) -> str:
        if self.chance(30):
            return self.pick(["<?pi data?>", "<?other?>", "<?pi ${x} ?>"])
        return f"<![CDATA[{self.pick(['${x}', ' a < b & c ', '', 'text'])}]]>"

    def st_xelement(self, sc: Scope, depth: int, context: str) -> str:
        name = self.weighted([
            (3, lambda: self.pick(["el", "gen_link", "x"])),
            (2, lambda: "e_${" + attr_escape(self.expr(sc, INT, 1)) + "}"),
            (1, lambda: "${" + attr_escape(f"'t' + {self.expr(sc, STR, 1)}.replace(' ', '_')") + "}"),
        ])()
        attrs = self.attributes(sc)
        order = self.int(0, 1)
        name_attr = f' xacro:name="{name}"'
        attrs = name_attr + attrs if order == 0 else attrs + name_attr
        inner = self.body(sc, depth - 1, (0, 2), "elem") if depth > 0 else ""
        return f"<xacro:element{attrs}>{inner}</xacro:element>" if inner or self.chance(50) else f"<xacro:element{attrs}/>"

    def st_xattribute(self, sc: Scope, depth: int, context: str) -> str:
        name = self.weighted([(3, lambda: self.pick(["name", "extra", "k", "xyz"])),
                              (1, lambda: "at_${" + attr_escape(self.expr(sc, INT, 0)) + "}")])()
        value = self.weighted([
            (3, lambda: self.pick(["v", "", "1 2 3", "a&amp;b"])),
            (3, lambda: "w" + self.value(sc)),
            (2, lambda: "${" + attr_escape(self.expr(sc, STR, 1)) + "}"),
            (1, lambda: "${" + attr_escape(self.any_str(sc, 1)) + "}"),
        ])()
        if self.args and self.chance(15):
            value = f"$(arg {self.pick(sorted(self.args))})"
        return f'<xacro:attribute name="{name}" value="{value}"/>'

    # properties

    def new_prop(self, sc: Scope, name: str, t: str) -> None:
        sc.props[name] = t
        if sc.kind == "global" and not sc.conditional and sc is self.top_scope:
            self.top_props[name] = t

    def st_property(self, sc: Scope, depth: int, context: str, name: str | None = None,
                    t: str | None = None) -> str:
        t = t or self.pick(list(TYPES))
        if name is None:
            name = self.fresh(self.pick(["p"] * 15 + ["é", "Ω"]))
        value = self.typed_value(sc, t)
        spelled = name
        if self.chance(5) and name.isascii():
            spelled = "${" + attr_escape(f"'{name[:1]}' + '{name[1:]}'") + "}"
        attrs = [f'name="{spelled}"', f'value="{value}"']
        scope = None
        if sc.kind in ("macro", "nsinc") and self.chance(25):
            scope = self.pick(["parent", "global"])
        elif self.chance(8):
            scope = "global"
        if scope:
            attrs.append(f'scope="{scope}"')
        if self.chance(20):
            attrs.append(f'lazy_eval="{self.pick(["false", "true", "0", "1"])}"')
        if self.chance(3):
            attrs.append('unknown="1"')
        attrs = self.shuffle(attrs)
        if scope is None or scope == "global" and sc.kind == "global":
            self.new_prop(sc, name, t)
        elif not sc.conditional:
            if sc.kind == "macro" and sc.macro is not None and context == "body":
                (sc.macro.exports if scope == "parent" else sc.macro.gexports)[name] = t
            elif sc.kind == "nsinc":
                self.inc_plain_exports[name] = t
        return f"<xacro:property {' '.join(attrs)}/>"

    def shuffle(self, items: list[str]) -> list[str]:
        items = list(items)
        if len(items) > 1 and self.chance(40):
            return self.draw(st.permutations(items))
        return items

    def st_redefine(self, sc: Scope, depth: int, context: str) -> str:
        name = self.pick(sorted(n for n in sc.props if "." not in n))
        return self.st_property(sc, depth, context, name, sc.props[name])

    def st_default(self, sc: Scope, depth: int, context: str) -> str:
        candidates = sorted(n for n in sc.props if "." not in n)
        if candidates and self.chance(50):
            name = self.pick(candidates)
            t = sc.props[name]
        else:
            name, t = self.fresh("p"), self.pick(list(TYPES))
        value = self.typed_value(sc, t)
        self.new_prop(sc, name, t)
        scope = ' scope="global"' if self.chance(4) else ""   # a warning: default is local only
        return f'<xacro:property name="{name}" default="{value}"{scope}/>'

    def st_forward(self, sc: Scope, depth: int, context: str) -> str:
        """Lazy evaluation: a property that uses one defined after it (or redefined before use)."""
        first, second = self.fresh("p"), self.fresh("p")
        t = self.pick([INT, FLOAT, STR])
        inner = sc.branch()
        inner.props[second] = t
        value = self.expr(inner, t, 1)
        if second not in value:
            value = f"({second} + {self.expr(sc, t, 0)})" if t != STR else f"({second} + 'z')"
        out = [f'<xacro:property name="{first}" value="${{{attr_escape(value)}}}"/>', self.sep(),
               f'<xacro:property name="{second}" value="{self.typed_value(sc, t)}"/>']
        if self.chance(40):
            out += [self.sep(), f'<xacro:property name="{second}" value="{self.typed_value(sc, t)}"/>']
        self.new_prop(sc, second, t)
        self.new_prop(sc, first, t)
        return "".join(out)

    def st_remove(self, sc: Scope, depth: int, context: str) -> str:
        name = self.fresh("t")
        t = self.pick(list(TYPES))
        out = f'<xacro:property name="{name}" value="{self.typed_value(sc, t)}"/>{self.sep()}'
        out += f'<used v="${{{name}}}"/>{self.sep()}<xacro:property name="{name}" remove="true"/>'
        if self.chance(30):
            out += f'{self.sep()}<xacro:property name="{name}" default="{self.typed_value(sc, INT)}"/>'
            sc.props[name] = INT
            sc.temps.add(name)
        return out

    def st_quirk_remove_missing(self, sc: Scope, depth: int, context: str) -> str:
        """Removing an undefined property defines an (empty) block property of that name."""
        name = self.fresh("t")
        return (f'<xacro:property name="{name}" remove="true"/>{self.sep()}'
                f'<wrap><xacro:insert_block name="{name}"/></wrap>')

    def st_block_property(self, sc: Scope, depth: int, context: str) -> str:
        name = self.fresh("bp")
        inner = self.block_content(sc, depth)
        out = f'<xacro:property name="{name}">{inner}</xacro:property>'
        if not sc.conditional:
            sc.blocks[name] = "**"
        if self.chance(50):
            out += self.sep() + f'<xacro:insert_block name="{name}"/>'
        return out

    def block_content(self, sc: Scope, depth: int) -> str:
        """Content evaluated where it is inserted: only names that are visible everywhere."""
        # definitions in it happen where it is evaluated: forgotten here (conditional), and no
        # scope="parent" (a block is also evaluated where the call is, maybe at the top level)
        visible = Scope(props={k: v for k, v in self.top_props.items() if k not in self.top_temps},
                        blocks={}, macros={}, kind="global", conditional=True, defs=self.chance(30))
        return self.body(visible, min(depth, 1), (1, 3), "elem")

    def st_insert_param_block(self, sc: Scope, depth: int, context: str) -> str:
        assert sc.macro is not None
        name = self.pick([p.name for p in sc.macro.params if p.type == "block"])
        return f'<xacro:insert_block name="{name}"/>'

    def st_insert_block(self, sc: Scope, depth: int, context: str) -> str:
        name = self.pick(sorted(sc.blocks))
        return f'<xacro:insert_block name="{name}"/>'

    # macros

    def param_default(self, sc: Scope, t: str) -> str:
        """A default in a params list: no spaces outside ${} and quotes."""
        literal = {INT: ["1", "0", "-4", "17"], FLOAT: ["0.5", "2.25", "-1e-3"], STR: ["abc", "'a b'", "x_y", "''"],
                   BOOL: ["true", "False"]}.get(t)
        options: list[tuple[int, Callable[[], str]]] = [
            (2, lambda: "${" + attr_escape(self.expr(sc, t, 1)) + "}")]
        if literal:
            options.append((3, lambda: self.pick(literal)))
        name = self.arg_of(t) if t in ARG_VALUES else None
        if name:
            options.append((1, lambda: f"$(arg {name})"))
        return self.weighted(options)()

    def st_macro(self, sc: Scope, depth: int, context: str) -> str:
        base = self.fresh("m" if self.is_main else "qm")
        params: list[Param] = []
        specs: list[str] = []
        stable = sc.stable_props()
        defaults = sc.branch(props=dict(stable))
        for _ in range(self.int(0, 4)):
            kind = self.weighted([(4, "req"), (3, "def"), (1, "fwd"), (1, "fwddef"), (2, "block"), (1, "multi")])
            taken = {p.name for p in params}
            if kind in ("fwd", "fwddef"):
                candidates = sorted(n for n, t in stable.items() if "." not in n and n not in taken)
                if kind == "fwd" and not candidates:
                    kind = "req"
                elif candidates and (kind == "fwd" or self.chance(60)):
                    pname = self.pick(candidates)
                    t = stable[pname]
                    if kind == "fwd":
                        specs.append(f"{pname}:=^")
                    else:
                        specs.append(f"{pname}:=^|{self.param_default(defaults, t)}")
                    params.append(Param(pname, kind, t))
                    continue
                else:
                    pname, t = self.fresh("x"), self.pick([INT, FLOAT, STR])
                    specs.append(f"{pname}:=^|{self.param_default(defaults, t)}")
                    params.append(Param(pname, kind, t))
                    continue
            if kind in ("block", "multi"):
                pname = self.fresh("k")
                specs.append(("*" if kind == "block" else "**") + pname)
                params.append(Param(pname, kind, "block"))
                continue
            pname, t = self.fresh("x"), self.pick([INT, FLOAT, STR, LIST, BOOL])
            if kind == "def":
                specs.append(f"{pname}{self.pick([':=', ':=', '='])}{self.param_default(defaults, t)}")
            else:
                specs.append(pname)
            params.append(Param(pname, kind, t))
        macro = Macro(base, params, callable=dict(sc.macros))
        body_scope = sc.branch(kind="macro", conditional=False, macro=macro, props=dict(stable),
                               temps=set())
        for p in params:
            if p.kind in ("block", "multi"):
                body_scope.blocks[p.name] = "*" if p.kind == "block" else "**"
            else:
                body_scope.props[p.name] = p.type
        inner = self.body(body_scope, depth - 1, (1, 4), "body")
        glue = self.pick([" ", " ", "  ", "\n\t"])
        params_text = glue.join(specs)
        if params_text and self.chance(15):
            params_text = " " + params_text + " "
        params_attr = f' params="{params_text}"' if specs or self.chance(50) else ""
        if not params_text and params_attr:
            params_attr = ' params=""'
        extra = ' xmlns:gen="http://example.com/gen"' if self.chance(5) else ""
        if not sc.conditional:
            sc.macros[base] = macro
            self.own_macros.add(base)
        spelled = "xacro:" + base if self.chance(3) else base   # a warning; the prefix is dropped
        return f'<xacro:macro name="{spelled}"{params_attr}{extra}>{inner}</xacro:macro>'

    def st_redefine_macro(self, sc: Scope, depth: int, context: str) -> str:
        """A macro defined again (same parameters, new body): calls, also from the bodies of
        other macros, expand the newest definition."""
        names = sorted(n for n, m in sc.macros.items()
                       if not m.small and "." not in n and n in self.own_macros)
        old = sc.macros[self.pick(names)]
        macro = Macro(old.name, old.params, callable=old.callable)
        # the new body calls only what the old one could: macros defined before it
        body_scope = sc.branch(kind="macro", conditional=False, macro=macro,
                               props=dict(sc.stable_props()), temps=set(), macros=dict(old.callable))
        for p in old.params:
            if p.kind in ("block", "multi"):
                body_scope.blocks[p.name] = "*" if p.kind == "block" else "**"
            else:
                body_scope.props[p.name] = p.type
        inner = self.body(body_scope, max(depth - 1, 0), (1, 3), "body")
        specs = []
        for p in old.params:
            if p.kind in ("block", "multi"):
                specs.append(("*" if p.kind == "block" else "**") + p.name)
            elif p.kind == "req":
                specs.append(p.name)
            elif p.kind == "fwd":
                specs.append(p.name + ":=^")
            else:
                default = self.param_default(sc.branch(props=dict(sc.stable_props())), p.type)
                specs.append(p.name + (":=^|" if p.kind == "fwddef" else ":=") + default)
        # exports of the old body may no longer happen: keep only what both bodies export
        macro.exports = {k: v for k, v in macro.exports.items() if old.exports.get(k) == v}
        macro.gexports = {k: v for k, v in macro.gexports.items() if old.gexports.get(k) == v}
        if not sc.conditional:
            sc.macros[old.name] = macro
            old.exports = dict(macro.exports)
            old.gexports = dict(macro.gexports)
        return f'<xacro:macro name="{old.name}" params="{" ".join(specs)}">{inner}</xacro:macro>'

    def st_xelement_tag(self, sc: Scope, depth: int, context: str) -> str:
        """xacro:element renamed to a xacro tag is processed as that tag."""
        if sc.macros and self.chance(50):
            macro = self.choose_macro(sc)
            if not any(p.kind in ("block", "multi") for p in macro.params):
                attrs, _ = self.call_parts(sc, macro)
                self.after_call(sc, macro)
                return f'<xacro:element xacro:name="xacro:{macro.name}"{"".join(" " + a for a in attrs)}/>'
        name = self.fresh("p")
        t = self.pick([INT, STR, FLOAT])
        value = self.typed_value(sc, t)
        self.new_prop(sc, name, t)
        return f'<xacro:element xacro:name="{self.pick(["xacro:property", "${" + attr_escape(repr("xacro:property")) + "}"])}" name="{name}" value="{value}"/>'

    def st_global_symbol(self, sc: Scope, depth: int, context: str) -> str:
        """A property named like a global symbol (a warning), maybe removed again (another one)."""
        out = self.st_property(sc, depth, context, "pi", FLOAT)
        if self.chance(40):
            out += f'{self.sep()}<xacro:property name="pi" remove="true"/>'
        return out

    def st_alias(self, sc: Scope, depth: int, context: str) -> str:
        """Another prefix for the xacro namespace: 2.1.1 knows its tags by the text 'xacro:' only."""
        return self.pick(['<x:property name="alias" value="1"/>', '<x:if value="0"><kept/></x:if>',
                          f'<x:element x:name="n" a="{self.value(sc)}"/>'])

    def st_error(self, sc: Scope, depth: int, context: str) -> str:
        """Something the reference rejects (errors must agree too)."""
        options: list[tuple[int, Callable[[], str]]] = [
            (1, lambda: '<a v="${undefined_name}"/>'),
            (1, lambda: '<a v="${1 +}"/>'),
            (1, lambda: '<a v="${1 / 0}"/>'),
            (1, lambda: f'<a v="${{{self.int(0, 3)} // 0}}"/>'),
            (1, lambda: '<a v="${}"/>'),
            (1, lambda: f'<xacro:property name="{self.pick(["1a", "a-b", "for", "__x", "a.b", ""])}" value="1"/>'),
            (1, lambda: '<xacro:property name="px" value="1" default="2"/>'),
            (1, lambda: '<xacro:insert_block name="nosuch"/>'),
            (1, lambda: '<xacro:nosuch/>'),
            (1, lambda: '<a v="$(arg nosuch)"/>'),
            (1, lambda: '<a v="$(nosuch x)"/>'),
            (1, lambda: f'<xacro:if value="{self.pick(["1.0", "maybe", "${[]}x", " true", "${1}${2}.5"])}"><a/></xacro:if>'),
            (1, lambda: '<a><xacro:attribute name="v"/></a>'),
            (1, lambda: '<a><xacro:attribute name="" value="v"/></a>'),
            (1, lambda: '<xacro:element xacro:name=""/>'),
            (1, lambda: '<xacro:include filename="nosuch.xacro"/>'),
            (1, lambda: '<xacro:macro name="call"/>'),
            (1, lambda: '<xacro:macro name="a.b"/>'),
            (1, lambda: "<a v=\"${'x' + 1}\"/>"),
            (1, lambda: '<a v="${python.len(1)}"/>'),
            (1, lambda: '<a v="${[1][5]}"/>'),
            (1, lambda: '<a v="${dict(a=1)[\'b\']}"/>'),
            (1, lambda: '<xacro:property name="c1" value="${c2}"/><xacro:property name="c2" value="${c1}"/><a v="${c1}"/>'),
        ]
        if sc.macros:
            macro = self.choose_macro(sc)
            required = [p for p in macro.params if p.kind == "req"]
            blocks = [p for p in macro.params if p.kind in ("block", "multi")]
            options.append((3, lambda: f'<xacro:{macro.name} nosuch="1"/>'))
            if required:
                options.append((3, lambda: f'<xacro:{macro.name}/>'))
            if not blocks:
                options.append((2, lambda: f'<xacro:{macro.name} {" ".join(p.name + "=" + chr(34) + "1" + chr(34) for p in required)}><extra/></xacro:{macro.name}>'))
            else:
                options.append((2, lambda: f'<xacro:{macro.name} {" ".join(p.name + "=" + chr(34) + "1" + chr(34) for p in required)}/>'))
        return self.weighted(options)()

    def st_wild_literal(self, sc: Scope, depth: int, context: str) -> str:
        """How a property value is read: number, boolean or text (repr shows which)."""
        name = self.fresh("w")
        return (f'<xacro:property name="{name}" value="{self.pick(self.WILD_LITERALS)}"/>{self.sep()}'
                f'<lit v="${{[{name}]}}"/>')

    def st_wild_params(self, sc: Scope, depth: int, context: str) -> str:
        """A params list made of pieces: how the reference splits names and defaults."""
        name = self.fresh("wm")
        pieces = ["x", "y", ":=", "=", "^", "|", "'a b'", '&quot;c d&quot;', "${1 + 2}", "$(eval 3)", " ",
                  "  ", "*b", "**c", "1", "z", ":", "\t", "&#10;"]
        params = "".join(self.pick(pieces) for _ in range(self.int(1, 8)))
        if not params.strip(" \t") or params.replace("&#10;", "").strip(" \t") == "":
            params = "x" + params   # spaces only: a deliberate difference
        args = "".join(f' {n}="{self.int(0, 9)}"' for n in ("x", "y", "z") if self.chance(30))
        body = '<w x="${x}"/>' if self.chance(50) else "<w/>"
        return (f'<xacro:macro name="{name}" params="{params}">{body}</xacro:macro>{self.sep()}'
                f'<xacro:{name}{args}/>')

    def st_yaml(self, sc: Scope, depth: int, context: str) -> str:
        """xacro.load_yaml: plain block YAML with YAML 1.1 scalars."""
        self.yaml = True
        scalars = ["1", "-2", "0x1F", "017", "1_000", "1:30", ".inf", "-.Inf", ".NaN", "1e3", "1.0e+3", "+1",
                   "yes", "No", "on", "off", "~", "null", "y", "n", "abc", "'quoted'", '"dq"', "a b", "0b101",
                   ".5", "5.", "1.2.3", "2001-12-14", "08", "0o17", "190:20:30", "", "é", "[1, a, yes]", "true",
                   # not plain: read by PyYAML (the reference: its pure-Python SafeLoader)
                   "{x: 1, y: [a, b]}", "&r 5", '"\\u00e9\\tq"', "'it''s'", "|\n    two\n    lines", ">-\n    folded\n    text",
                   "!degrees 90", "!radians pi/2", "!millimeters 5", "!!str 7", "[]", "{}"]
        # forms libyaml (CSafeLoader) reads but PyYAML's pure SafeLoader rejects or reads otherwise
        libyaml = "libyaml" not in AVOID and self.chance(15)
        colon = ":\t" if libyaml and self.chance(40) else ": "
        lines = [f"a: {self.int(-5, 9)}"]
        for index in range(self.int(0, 6)):
            key = f"k{index}"
            if libyaml and self.chance(20):
                lines.append(self.pick([f"{key}: |#\n  block", f"\ufeff{key}: 1", f"{key}:\n\ufeffs0: 2", f"{key}: !"]))
            elif self.chance(15):
                lines.append(f"{key}:")
                lines += [f"  - {self.pick(scalars)}" for _ in range(self.int(1, 3))]
            elif self.chance(15):
                lines.append(f"{key}:")
                lines += [f"  s{j}: {self.pick(scalars)}" for j in range(self.int(1, 3))]
            else:
                lines.append(f"{key}{colon}{self.pick(scalars)}")
        self.files["d.yaml"] = "\n".join(lines) + "\n"
        name = self.fresh("y")
        self.new_prop(sc, name, DICT)
        return (f'<xacro:property name="{name}" value="${{xacro.load_yaml({self.pick([repr("d.yaml"), repr("./d.yaml")])})}}"/>'
                f'{self.sep()}<yaml all="${{[({name}[k], k) for k in python.sorted({name}.keys())]}}" a="${{{name}.a}}"/>')

    def st_recursive(self, sc: Scope, depth: int, context: str) -> str:
        name = self.fresh("r")
        macro = Macro(name, [Param("n", "req", "small")], small=True)
        body = (f'<xacro:if value="${{n &gt; 0}}">{self.sep()}<level n="${{n}}"/>{self.sep()}'
                f'<xacro:{name} n="${{n - 1}}"/>{self.sep()}</xacro:if>')
        sc.macros[name] = macro
        return f'<xacro:macro name="{name}" params="n">{self.sep()}{body}{self.sep()}</xacro:macro>'

    def call_parts(self, sc: Scope, macro: Macro) -> tuple[list[str], str]:
        attrs = []
        blocks = []
        # a namespaced macro's forwards and defaults are looked up where it is called, where the
        # names of its file are not defined: pass every parameter
        every = "." in macro.name
        for p in macro.params:
            if p.kind in ("block", "multi"):
                single = [q.name for q in (sc.macro.params if sc.macro else []) if q.kind == "block"]
                if single and self.chance(35):
                    # a block parameter passed on to the next macro
                    blocks.append(f'<xacro:insert_block name="{self.pick(single)}"/>')
                elif p.kind == "block":
                    blocks.append(self.block_child(sc))
                else:
                    blocks.append(f"<wrap>{self.block_content(sc, 1)}</wrap>")
            elif p.kind == "req" or every or self.chance(50):
                attrs.append(f'{p.name}="{self.typed_value(sc, p.type)}"')
        children = ""
        if blocks:
            children = "".join(self.sep() + b for b in blocks) + self.sep()
        elif self.chance(20):
            children = self.pick(["\n", " ", "<!-- c -->"])
        return self.shuffle(attrs), children

    def block_child(self, sc: Scope) -> str:
        tag = self.pick(TAGS)
        visible = Scope(props={k: v for k, v in self.top_props.items() if k not in self.top_temps},
                        blocks={}, macros={}, kind=sc.kind, conditional=True, defs=False)
        attrs = self.attributes(visible)
        if self.chance(40):
            return f"<{tag}{attrs}>{self.body(visible, 0, (1, 2), 'elem')}</{tag}>"
        return f"<{tag}{attrs}/>"

    def after_call(self, sc: Scope, macro: Macro) -> None:
        if sc.conditional:
            return
        for name, t in macro.exports.items():
            sc.props[name] = t
            if sc.kind == "global":
                self.new_prop(sc, name, t)
        if sc.kind == "global":
            for name, t in macro.gexports.items():
                self.new_prop(sc, name, t)

    def choose_macro(self, sc: Scope) -> Macro:
        return sc.macros[self.pick(sorted(sc.macros))]

    def st_call(self, sc: Scope, depth: int, context: str) -> str:
        macro = self.choose_macro(sc)
        attrs, children = self.call_parts(sc, macro)
        self.after_call(sc, macro)
        head = "xacro:" + macro.name + "".join(" " + a for a in attrs)
        return f"<{head}>{children}</xacro:{macro.name}>" if children else f"<{head}/>"

    def st_dynamic_call(self, sc: Scope, depth: int, context: str) -> str:
        macro = self.choose_macro(sc)
        attrs, children = self.call_parts(sc, macro)
        self.after_call(sc, macro)
        if self.chance(50) and "." not in macro.name:
            target = "${" + attr_escape(f"'{macro.name[:1]}' + '{macro.name[1:]}'") + "}"
        else:
            target = macro.name
        head = f'xacro:call macro="{target}"' + "".join(" " + a for a in attrs)
        return f"<{head}>{children}</xacro:call>" if children else f"<{head}/>"

    # conditionals

    def st_if(self, sc: Scope, depth: int, context: str) -> str:
        tag = self.pick(["xacro:if", "xacro:unless"])
        condition = self.condition(sc)
        literal = {"true": True, "1": True, "True": True, "2": True,
                   "false": False, "0": False, "False": False, " 0 ": False}.get(condition)
        if literal is not None and literal == (tag == "xacro:if"):
            # the branch is known to run: what it defines is defined afterwards
            inner = self.body(sc, max(depth - 1, 0), (0, 3), context)
        else:
            # what a branch defines exists afterwards only if it ran: it is forgotten
            inner = self.body(sc.branch(conditional=True), max(depth - 1, 0), (0, 3), context)
        extra = ' unknown="1"' if self.chance(3) else ""
        return f'<{tag} value="{condition}"{extra}>{inner}</{tag}>'

    # args, include, comments

    def st_arg(self, sc: Scope, depth: int, context: str) -> str:
        name = self.fresh("a" if self.is_main else "qa")
        kind = self.pick([INT, STR, BOOL, FLOAT])
        default = self.pick(ARG_VALUES[kind])
        if kind == INT and self.chance(20):
            default = "${" + attr_escape(self.expr(sc, INT, 1)) + "}"
        if self.chance(50):
            self.mappings[name] = self.pick(ARG_VALUES[kind])
        if kind == STR and self.chance(10):
            self.mappings[name] = self.pick(MAPPED_WORDS)
            kind = "text"   # usable in $(arg) text only
        self.args[name] = kind
        return f'<xacro:arg name="{name}" default="{default}"/>'

    def st_include(self, sc: Scope, depth: int, context: str) -> str:
        if self.include is None:
            use_ns = self.chance(50)
            folder = self.pick(["", "sub/"])
            self.include = {"ns": use_ns, "path": folder + "inc.xacro"}
            self.files[self.include["path"]] = self.included_file(use_ns)
        info = self.include
        attrs = [f'filename="{info["path"]}"']
        if self.chance(10):
            attrs = [f'filename="${{{attr_escape(repr(info["path"]))}}}"']
        elif self.chance(10):
            folder = info["path"].rpartition("/")[0]
            attrs = [f'filename="{folder + "/" if folder else ""}{self.pick(["inc*.xacro", "i?c.xacro", "[i]nc.xacro"] + (["*.xacro"] if folder else []))}"']
        ns = None
        if info["ns"]:
            ns = self.fresh("n")
            attrs.append(f'ns="{ns}"')
        for name, t in info["props"].items():
            self.new_prop(sc, f"{ns}.{name}" if ns else name, t)
        for name, t in info["plain"].items():
            self.new_prop(sc, name, t)
        for name, macro in info["macros"].items():
            call_name = f"{ns}.{name}" if ns else name
            sc.macros[call_name] = Macro(call_name, macro.params, macro.exports, macro.gexports, macro.small)
        if not ns:
            sc.blocks.update(info["blocks"])
        self.args.update(info["args"])
        out = f'<xacro:include {" ".join(self.shuffle(attrs))}/>'
        if self.chance(4):   # a warning: children of an include are ignored
            out = out[:-2] + "><ignored/></xacro:include>"
        if self.chance(8):
            out += self.sep() + '<xacro:include filename="missing.xacro" optional="true"/>'
        if self.chance(5):
            out += self.sep() + '<xacro:include filename="nomatch*.xacro"/>'
        return out

    def st_eval_comments(self, sc: Scope, depth: int, context: str) -> str:
        self.eval_comments_used = True
        expression = self.expr(sc, self.pick([INT, STR, LIST]), 1)
        if "-" in expression:   # a comment may not contain '--'
            expression = self.str_literal()
        expression = text_escape(expression)
        out = ["<!-- xacro:eval-comments -->", self.pick(["", "\n", "\n\n"]),
               f"<!-- value ${{{expression}}} -->"]
        if self.chance(40):
            out += [self.sep(), "<!-- xacro:eval-comments:off -->"]
        return "".join(out)

    # -- files -------------------------------------------------------------------------------------

    def included_file(self, use_ns: bool) -> str:
        saved = (self.is_main, self.top_scope, self.top_props, self.top_temps, self.own_macros,
                 self.alias, self.entity)
        self.is_main = False
        self.own_macros, self.alias, self.entity = set(), False, False
        scope = Scope(props={}, blocks={}, macros={}, kind="nsinc" if use_ns else "global")
        self.top_scope, self.top_props, self.top_temps = scope, scope.props, scope.temps
        self.inc_plain_exports: dict[str, str] = {}
        args_before = set(self.args)
        attrs = f" {XACRO_NS}"
        if self.chance(20):
            attrs += ' xmlns:inc="http://example.com/inc"'
        if self.chance(20):
            attrs += ' name="ignored"'
        root = self.pick(["robot", "robot", "inc"])
        inner = self.body(scope, 2, (1, 6), "top")
        text = self.prolog() + f"<{root}{attrs}>{inner}</{root}>\n"
        stable = {k: v for k, v in scope.props.items() if k not in scope.temps}
        self.include.update(props=stable if use_ns else {},
                            plain=dict(self.inc_plain_exports) if use_ns else stable,
                            macros=dict(scope.macros), blocks=dict(scope.blocks),
                            args={k: v for k, v in self.args.items() if k not in args_before})
        for name in set(self.args) - args_before:
            del self.args[name]   # usable only after the include
        (self.is_main, self.top_scope, self.top_props, self.top_temps, self.own_macros,
         self.alias, self.entity) = saved
        return text

    def prolog(self, main: bool = False) -> str:
        out = ""
        if self.chance(40):
            out += '<?xml version="1.0"?>' + self.pick(["\n", ""])
        if main and self.chance(5):
            out += '<!DOCTYPE robot [<!ENTITY foo "bar &amp; ${1}">]>\n'
            self.entity = True
        if self.chance(15):
            out += "<!-- leading comment -->" + self.pick(["\n", ""])
        return out

    def document(self) -> dict[str, Any]:
        self.is_main = True
        self.include_allowed = True
        self.eval_comments_used = False
        self.inc_plain_exports = {}
        self.own_macros: set[str] = set()
        self.entity = False
        self.errors = self.chance(10)     # some documents hold a statement the reference rejects
        self.alias = self.chance(5)
        self.wild = self.chance(25)       # and some use the untyped forms above
        self.yaml = False
        prolog = self.prolog(main=True)
        scope = Scope(props={}, blocks={}, macros={}, kind="global")
        self.top_scope, self.top_props, self.top_temps = scope, scope.props, scope.temps
        # mapped args that no xacro:arg declares
        for index in range(self.weighted([(3, 0), (1, 1), (1, 2)])):
            kind = self.pick([INT, STR, BOOL])
            self.args[f"u{index}"] = kind
            self.mappings[f"u{index}"] = self.pick(ARG_VALUES[kind])
        attrs = f' {XACRO_NS} name="gen"'
        if self.chance(10):
            attrs += ' xmlns:other="http://example.com/other"'
        if self.alias:
            attrs += ' xmlns:x="http://www.ros.org/wiki/xacro"'
        if self.chance(4):   # the included file may declare it otherwise: a warning
            attrs += ' xmlns:inc="http://example.com/main-inc"'
        if self.chance(3):
            attrs += ' xacro:targetNamespace="http://example.com/target"'
        inner = self.body(scope, 3, (2, 16), "top")
        text = prolog + f"<robot{attrs}>{inner}</robot>" + self.pick(["\n", "", "\n<!-- trailing -->\n"])
        self.files[ENTRY] = text
        return {"files": dict(self.files), "mappings": dict(self.mappings), "kinds": self.kinds}


@st.composite
def documents(draw: Callable[[Any], Any]) -> dict[str, Any]:
    return Gen(draw).document()


# -- running both ----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def reference():
    if not reference_available():
        pytest.skip("reference venv .venv-ref not built (make test builds it)")
    worker = ReferenceWorker()
    yield worker
    worker.stop()


@pytest.fixture(scope="module")
def scratch():
    folder = Path(tempfile.mkdtemp(prefix="xacrokit-gen-"))
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


def write_case(folder: Path, files: dict[str, str]) -> Path:
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    for relative, text in files.items():
        path = folder / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8", newline="")
    return folder


def run_ours(folder: Path, mappings: dict[str, str], variant: str = "process_file") -> dict[str, Any]:
    """xacrokit in-process, in the case folder, as the command would run there.

    variant "process_file": what the command does (text only: parsed subtrees that expand to
    themselves are shared, plain ones are written at once); "compiled": the same with every
    plain subtree compiled at its first use (normally after subtree.HOT uses, counted across
    runs); "document": expand_file's full document, every node copied, then written.
    """
    from xacrokit import api, subtree
    from xacrokit.errors import InternalError, XacroError

    warnings: list[Any] = []
    old = os.getcwd()
    hot = subtree.HOT
    os.chdir(folder)
    try:
        # Python's own warnings are recorded apart (none is expected: compiling an expression
        # keeps its SyntaxWarnings for the run to report, see below)
        with python_warnings.catch_warnings(record=True) as caught:
            python_warnings.simplefilter("always")
            if variant == "document":
                text = api.expand_file(ENTRY, dict(mappings), on_warning=warnings.append).text
            else:
                if variant == "compiled":
                    subtree.HOT = 0
                text = api.process_file(ENTRY, dict(mappings), on_warning=warnings.append)
        shown = [f"{w.category.__name__}: {w.message}" for w in caught if w.category not in SILENT]
        # what Python's compiler warned about is ours to report (Context.expression_warnings),
        # located; the reference lets Python print it, so it is compared with its pywarnings
        compiling = [w for w in warnings if any(n.startswith("when compiling expression") for n in w.notes)]
        return {"ok": True, "output": text, "pywarnings": shown,
                "warnings": [w.headline() for w in warnings if w not in compiling],
                "compile_warnings": [f"SyntaxWarning: {w.message}" for w in compiling]}
    except InternalError as exc:
        return {"ok": False, "error": str(exc), "bug": True}
    except XacroError as exc:
        return {"ok": False, "error": str(exc)}
    except Exception as exc:  # noqa: BLE001 - reported as a failure of the test
        return {"ok": False, "error": f"{type(exc).__name__}: {exc}", "bug": True}
    finally:
        subtree.HOT = hot
        os.chdir(old)


def describe(case: dict[str, Any], reference: dict[str, Any], ours: dict[str, Any]) -> str:
    lines = []
    for name, text in case["files"].items():
        lines += [f"--- {name}", text]
    lines.append(f"--- mappings: {case['mappings']}")
    lines.append(f"--- reference: {'ok' if reference['ok'] else reference.get('error')}"
                 f"{' stderr: ' + repr(reference.get('stderr')) if reference.get('stderr') else ''}")
    lines.append(f"--- ours: {'ok' if ours['ok'] else ours.get('error')}"
                 f"{' warnings: ' + repr(ours.get('warnings')) if ours.get('warnings') else ''}")
    if reference["ok"] and ours["ok"]:
        lines += difflib.unified_diff(reference["output"].splitlines(keepends=True),
                                      ours["output"].splitlines(keepends=True), "reference", "ours")
    return "\n".join(line.rstrip("\n") for line in lines)


def seed(body: str, **files: str) -> dict[str, Any]:
    """A found discrepancy, kept as an explicit example (run first, in every mode); `files`:
    other files, by name with '_' for '.'."""
    text = f'<robot {XACRO_NS} name="gen">{body}</robot>\n'
    others = {name.replace("_", "."): content for name, content in files.items()}
    return {"files": {ENTRY: text, **others}, "mappings": {}, "kinds": ["seed"]}


# Discrepancies this test found (each fixed since; kept as regression examples):
# chained comparisons stop at the first false one: 2.1.1 (Python) never evaluates the rest;
# xacrokit evaluated every operand (an error there failed the run; a side effect happened).
CHAIN_ERROR = seed('<a v="${1 &lt; 0 &lt; x}"/>')
CHAIN_SIDE_EFFECT = seed('<xacro:property name="l" value="${[1]}"/>'
                         '<a v="${1 &lt; 0 &lt; (l.append(5) or 9)}" w="${l}"/>')
# YAML that is not plain was read with libyaml (yaml.CSafeLoader) where 2.1.1 uses PyYAML's
# pure-Python SafeLoader (yaml.safe_load): libyaml takes a tab as a separator and a block
# scalar header followed by '#' (the reference fails), drops a BOM at the start of a later line
# (another mapping), and reads an empty value tagged `!` as '' (the reference: None).
YAML_DOC = '<a v="${xacro.load_yaml(\'d.yaml\')}"/>'
YAML_TAB = seed(YAML_DOC, d_yaml="a:\t1\n")
YAML_BLOCK_COMMENT = seed(YAML_DOC, d_yaml="a: |#\n")
YAML_BOM = seed(YAML_DOC, d_yaml="a:\n\ufeffb: 1\n")
YAML_EMPTY_TAG = seed(YAML_DOC, d_yaml="a: !\n")
# a list or dict that holds itself: Python writes `[1, [...]]`; xacrokit refused ("str() of
# containers nested more than 1000 deep is not allowed").
CYCLE_LIST = seed('<xacro:property name="l" value="${[1]}"/><a v="${l.append(l) or l}"/>')
CYCLE_DICT = seed('<xacro:property name="d" value="${dict(a=1)}"/><a v="${d.update(b=d) or d}"/>')
# a text of several parts: 2.1.1 writes every part's value with str() once all are evaluated,
# so a later part that changes an earlier part's list shows; xacrokit wrote each part at once.
LATE_STR = seed('<xacro:property name="l" value="${[0]}"/><a v="${l}${l.append(1) or \'\'}"/>')

SEEDS = [("chain", CHAIN_ERROR), ("chain", CHAIN_SIDE_EFFECT), ("libyaml", YAML_TAB),
         ("libyaml", YAML_BLOCK_COMMENT), ("libyaml", YAML_BOM), ("libyaml", YAML_EMPTY_TAG),
         ("cycle", CYCLE_LIST), ("cycle", CYCLE_DICT), ("late-str", LATE_STR)]


def with_seeds(test: Callable[..., Any]) -> Callable[..., Any]:
    """The seeds as explicit examples (except those of an avoided tag)."""
    if os.environ.get("XACROKIT_GEN_SEEDS") == "0":   # the generator alone
        return test
    for tag, case in reversed(SEEDS):
        if tag not in AVOID:
            test = example(case=case)(test)
    return test


@GENERATED
@given(case=documents())
@with_seeds
def test_generated_document_matches_reference(reference, scratch, case):
    folder = write_case(scratch / "case", case["files"])
    for kind in sorted(set(case["kinds"])):
        event(kind)
    expected = reference.run({}, ENTRY, case["mappings"], folder=folder)
    event("reference ok" if expected["ok"] else "reference fails")
    assert not expected.get("hang") and not expected.get("crash"), f"reference worker: {expected['error']}"
    for variant in VARIANTS:
        actual = run_ours(folder, case["mappings"], variant)
        note(f"=== variant {variant}\n" + describe(case, expected, actual))
        assert not actual.get("bug"), f"{variant}: xacrokit crashed: {actual['error']}"
        if expected["ok"]:
            assert actual["ok"], f"{variant}: reference succeeded, we failed: {actual['error']}"
            assert actual["output"] == expected["output"], f"{variant}: outputs differ"
            assert bool(actual["warnings"]) == bool(expected["stderr"]), f"{variant}: warnings differ"
            assert set(actual["compile_warnings"]) <= set(expected["pywarnings"]), \
                f"{variant}: we report a compiler warning Python did not give the reference"
            assert not [w for w in actual["pywarnings"] if w.startswith("SyntaxWarning")], \
                f"{variant}: Python's compiler warning escaped (not reported at its place)"
        else:
            assert not actual["ok"], f"{variant}: reference failed ({expected['error']}), we succeeded"
