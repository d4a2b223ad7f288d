"""Property-based fuzzing: random and mutated xacro documents and `${}` expressions.

Whatever the input, an expansion either succeeds or fails with a XacroError that is not an
InternalError; it never raises anything else, never reports an internal error, and never hangs.

The documents run in a separate worker process (under an address-space limit, restarted after
a hang or a crash), through the API with tight limits and in untrusted mode: reads are confined
to the document's folder. The default run is small (a few hundred examples, derandomised, so
`make test` is deterministic); `XACROKIT_FUZZ=long` runs many more, with fresh randomness.
`XACROKIT_FUZZ_IGNORE=REGEX` treats failures whose message matches REGEX as passing, to look
past a hole that is already known (e.g. `XACROKIT_FUZZ_IGNORE='Store context|4300 digits'`).
"""

from __future__ import annotations

import json
import os
import random
import re
import shutil
import sys
import tempfile
import textwrap
from pathlib import Path

import pytest

from support.line_worker import LineWorker

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SEEDS_DIR = ROOT / "tests" / "differential" / "cases"
LONG = os.environ.get("XACROKIT_FUZZ", "") == "long"
EXAMPLES = 3000 if LONG else 200
HANG_SECONDS = 10.0
IGNORE = re.compile(os.environ["XACROKIT_FUZZ_IGNORE"]) if os.environ.get("XACROKIT_FUZZ_IGNORE") else None
NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'

FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=not LONG,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much], print_blob=True)

# -- the worker process -------------------------------------------------------------------------

WORKER = textwrap.dedent(r'''
    import json, os, resource, sys, traceback
    space = 3 << 30
    resource.setrlimit(resource.RLIMIT_AS, (space, space))
    channel = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)   # anything printed goes to stderr, not into the channel
    from xacrokit.api import expand_string
    from xacrokit.errors import InternalError, XacroError
    LIMITS = dict(max_elements=20_000, max_output_bytes=2_000_000, max_string_length=200_000,
                  max_collection=50_000, max_work=300_000, max_int_bits=4096, max_macro_depth=200,
                  max_property_depth=500, max_include_depth=10)
    for line in sys.stdin:
        request = json.loads(line)
        try:
            result = expand_string(request["text"], request["filename"], request.get("mappings"),
                                   trusted=False, on_warning=lambda d: None, **LIMITS)
            answer = {"status": "ok", "size": len(result.text)}
        except InternalError as exc:
            answer = {"status": "internal", "message": str(exc),
                      "traceback": "".join(traceback.format_exception(exc.cause or exc))}
        except XacroError as exc:
            answer = {"status": "error", "message": exc.message}
        except BaseException as exc:
            answer = {"status": "exception", "message": f"{type(exc).__name__}: {exc}",
                      "traceback": traceback.format_exc()}
        channel.write(json.dumps(answer) + "\n")
        channel.flush()
''')


class Worker(LineWorker):
    """A long-lived expansion process; a hang or crash is reported and the process replaced."""

    def __init__(self) -> None:
        super().__init__([sys.executable, "-c", WORKER], "worker", HANG_SECONDS, cwd=ROOT)

    def expand(self, text: str, filename: str, mappings: dict | None = None) -> dict:
        answer = self.ask({"text": text, "filename": filename, "mappings": mappings})
        if "failed" in answer:
            return {"status": answer["failed"], "message": answer["message"]}
        return answer


@pytest.fixture(scope="module")
def worker():
    w = Worker()
    yield w
    w.stop()


@pytest.fixture(scope="module")
def yaml_folder():
    """A folder of our own for the YAML examples (one file, rewritten by each example)."""
    folder = Path(tempfile.mkdtemp(prefix="xacrokit-fuzz-"))
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


def check(answer: dict, text: str) -> None:
    """The property: success, or a clean XacroError."""
    status = answer["status"]
    if IGNORE is not None and IGNORE.search(answer.get("message", "")):
        return
    detail = f"{answer.get('message', '')}\n{answer.get('traceback', '')}\n--- input:\n{text[:4000]}"
    assert status in ("ok", "error"), f"{status}: {detail}"
    message = answer.get("message", "")
    for marker in ("internal error", "Traceback", "without exception set", "Policy."):
        assert marker not in message, f"{marker!r} in the error: {detail}"


def xml_attr(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;").replace("\n", "&#10;")


PRELUDE = ('<xacro:property name="x" value="3"/><xacro:property name="y" value="2.5"/>'
           '<xacro:property name="s" value="abc"/><xacro:property name="l" value="${[1, 2, 3]}"/>'
           '<xacro:property name="d" value="${python.dict(a=1, b=[2])}"/>'
           '<xacro:property name="big" value="${\'q\' * 1000}"/>'
           '<xacro:property name="fmt" value="\'{0}-{1!r:>5}\'"/>'
           '<xacro:arg name="n" default="4"/>'
           '<xacro:include filename="missing.xacro" ns="ns" optional="true"/>'
           '<xacro:macro name="m" params="p:=1 *b"><m v="${p}"><xacro:insert_block name="b"/></m></xacro:macro>')


def expression_document(expression: str) -> str:
    return (f'<robot {NS} name="r">{PRELUDE}<a v="{xml_attr("${" + expression + "}")}"/>'
            f'<xacro:if value="{xml_attr("${" + expression + "}")}"><b/></xacro:if></robot>')


# -- expression strategies ------------------------------------------------------------------------

NAMES = ["x", "y", "s", "l", "d", "big", "fmt", "v", "w", "ns", "undefined_name", "python", "math", "xacro",
         "True", "False", "None", "pi", "e", "inf", "len", "str", "int", "float", "list", "dict",
         "map", "min", "max", "round", "sorted", "range", "bool", "sin", "factorial", "load_yaml"]
DOTTED = ([f"python.{n}" for n in ("abs", "all", "any", "bool", "complex", "dict", "divmod", "enumerate",
                                    "filter", "float", "frozenset", "hash", "int", "isinstance",
                                    "issubclass", "len", "list", "map", "max", "min", "ord", "range",
                                    "repr", "reversed", "round", "set", "slice", "sorted", "str", "sum",
                                    "tuple", "type", "vars", "zip", "bytes", "getattr", "object")]
          + [f"math.{n}" for n in ("pi", "sqrt", "factorial", "comb", "perm", "prod", "lcm", "gcd",
                                  "isqrt", "pow", "ldexp", "fsum", "floor", "inf", "nan")]
          + [f"xacro.{n}" for n in ("tokenize", "dotify", "load_yaml", "abs_filename", "arg",
                                   "message", "warning", "print_location")]
          + [f"python.{t}.{m}" for t in ("dict", "list", "str") for m in ("get", "pop", "update", "join", "count")])
ATTRS = ["upper", "join", "split", "format", "format_map", "replace", "ljust", "center", "zfill",
         "count", "index", "real", "imag", "keys", "items", "values", "get", "pop", "append", "extend",
         "copy", "fromkeys", "from_bytes", "to_bytes", "bit_length", "start", "stop", "translate",
         "maketrans", "encode", "decode", "mro", "gi_frame", "f_globals", "a", "b", "sort",
         "__class__", "__globals__", "__subclasses__", "__dict__", "__self__", "_private"]
LITERALS = ["0", "1", "-1", "2", "7", "10**3", "10**9", "2.5", "1e308", "-0.0", "1j", "''", "'a'",
            "'%s'", "'%d'", "'{0}'", "'ab,cd'", "b'x'", "'\\t'", "()", "[]", "[0]", "(1, 2)",
            "python.dict()", "...", "'__class__'", "'_'"]
BINOPS = ["+", "-", "*", "/", "//", "%", "**", "<<", ">>", "&", "|", "^", "==", "!=", "<", ">=", "in",
          "not in", "is", "and", "or", "@"]


def _compound(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    two = st.tuples(children, children)
    return st.one_of(
        st.tuples(children, st.sampled_from(BINOPS), children).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
        st.tuples(st.sampled_from(["-", "not ", "~", "+"]), children).map(lambda t: f"({t[0]}{t[1]})"),
        st.tuples(st.sampled_from(DOTTED + NAMES) | children, st.lists(children, max_size=3),
                  st.booleans()).map(
            lambda t: f"{t[0]}({', '.join(t[1])}{', key=' + t[1][0] if t[2] and t[1] else ''})"),
        st.tuples(children, st.sampled_from(ATTRS)).map(lambda t: f"{t[0]}.{t[1]}"),
        two.map(lambda t: f"{t[0]}[{t[1]}]"),
        st.tuples(children, children, children).map(lambda t: f"{t[0]}[{t[1]}:{t[2]}]"),
        st.lists(children, max_size=4).map(lambda items: f"[{', '.join(items)}]"),
        st.lists(children, max_size=3).map(lambda items: f"({', '.join(items)},)"),
        children.map(lambda c: f"(lambda v, w=1: {c})"),
        two.map(lambda t: f"[{t[0]} for v in {t[1]}]"),
        two.map(lambda t: f"python.list({t[0]} for v in {t[1]} if v)"),
        st.tuples(children, children, children).map(lambda t: f"({t[0]} if {t[1]} else {t[2]})"),
        children.map(lambda c: f"(w := {c})"),
        children.map(lambda c: f"python.list(*{c})"),
        two.map(lambda t: f"{t[0]}(*{t[1]})"),
        children.map(lambda c: f"python.str({c})"),
    )


EXPRESSIONS = st.recursive(st.sampled_from(NAMES + DOTTED + LITERALS), _compound, max_leaves=12)
RAW_ALPHABET = "abcdxyzlsv_01239.,:;()[]'\"+-*/%<>=!&|^~@ \\#$" + "ｖ＿é"
RAW = st.text(alphabet=RAW_ALPHABET, max_size=60)


@FUZZ
@given(expression=EXPRESSIONS)
def test_generated_expressions(worker: Worker, expression: str) -> None:
    text = expression_document(expression)
    check(worker.expand(text, str(ROOT / "fuzz.xacro")), text)


@FUZZ
@given(expression=RAW)
def test_random_expression_text(worker: Worker, expression: str) -> None:
    text = expression_document(expression.replace("}", ""))
    check(worker.expand(text, str(ROOT / "fuzz.xacro")), text)


@FUZZ
@given(expression=EXPRESSIONS)
def test_generated_eval_expressions(worker: Worker, expression: str) -> None:
    """The same expressions in $(eval): `)` cannot appear there, so they come through a property."""
    prop = f'<xacro:property name="p" value="{xml_attr(repr(expression))}"/>'
    text = f'<robot {NS}>{PRELUDE}{prop}<a v="$(eval ${{p}})"/></robot>'
    check(worker.expand(text, str(ROOT / "fuzz.xacro")), text)


# -- mutated documents ------------------------------------------------------------------------------

def _seeds() -> list[Path]:
    return sorted(SEEDS_DIR.rglob("robot.xacro")) if SEEDS_DIR.is_dir() else []


SEEDS = _seeds()
SNIPPETS = ["${", "}", "$(", ")", "$(eval ", "${x}", "${python.vars(python.str)}", "${9**9**9}",
            "${[1 for x.y in [1]]}", "${'a'*10**9}", "$$", "&amp;", "&#0;", "<", ">", "<!--", "-->",
            "<![CDATA[", "]]>", "<xacro:property name=\"q\" value=\"${q}\"/>", "<xacro:include filename=\"robot.xacro\"/>",
            "<xacro:include filename=\"/etc/passwd\"/>", "<xacro:include filename=\"../../../x\"/>",
            "<xacro:macro name=\"z\" params=\"a *b **c\"><xacro:z a=\"1\"><i/><j/></xacro:z></xacro:macro><xacro:z a=\"1\"><i/><j/></xacro:z>",
            "<xacro:call macro=\"${'m'}\"/>", "<xacro:if value=\"${1}\">", "</xacro:if>", "<xacro:element xacro:name=\"${s}\"/>",
            "<xacro:attribute name=\"n\" value=\"v\"/>", "<xacro:insert_block name=\"b\"/>", "xacro:", "\"", "'",
            "<xacro:arg name=\"a\" default=\"$(env HOME)\"/>", "$(find pkg)", "$(optenv A b)", "$(arg n)", "$(dirname)",
            "${xacro.load_yaml('robot.xacro')}", "${xacro.dotify(python.dict(a=1)).a}", "\u00e9", "\t", "\n"]


@st.composite
def mutated_document(draw: st.DrawFn) -> tuple[str, str]:
    seed = draw(st.sampled_from(SEEDS))
    text = seed.read_text(encoding="utf-8", errors="replace")
    rng = random.Random(draw(st.integers(0, 2**32 - 1)))
    for _ in range(draw(st.integers(1, 6))):
        op = rng.randrange(6)
        at = rng.randrange(len(text) + 1)
        span = rng.randrange(1, 40)
        if op == 0:       # delete a span
            text = text[:at] + text[at + span:]
        elif op == 1:     # duplicate a span
            text = text[:at] + text[at:at + span] * rng.randrange(2, 5) + text[at:]
        elif op == 2:     # insert a snippet
            text = text[:at] + rng.choice(SNIPPETS) + text[at:]
        elif op == 3:     # replace a character
            text = text[:at] + rng.choice(RAW_ALPHABET + "<>/") + text[at + 1:]
        elif op == 4:     # move a span
            piece = text[at:at + span]
            text = text[:at] + text[at + span:]
            where = rng.randrange(len(text) + 1)
            text = text[:where] + piece + text[where:]
        else:             # repeat one ${} expression of the document inside another
            found = re.findall(r"\$\{[^}]*\}", text)
            if found:
                text = text[:at] + rng.choice(found) + text[at:]
    return str(seed), text


@pytest.mark.skipif(not SEEDS, reason="no differential cases to mutate")
@FUZZ
@given(case=mutated_document())
def test_mutated_documents(worker: Worker, case: tuple[str, str]) -> None:
    filename, text = case
    check(worker.expand(text, filename, {"n": "1"}), text)


EXPRESSION_SEEDS = sorted({m for p in SEEDS for m in re.findall(r"\$\{([^}]*)\}", p.read_text(errors="replace"))})


@st.composite
def mutated_expression(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(EXPRESSION_SEEDS))
    rng = random.Random(draw(st.integers(0, 2**32 - 1)))
    for _ in range(draw(st.integers(1, 4))):
        at = rng.randrange(len(text) + 1)
        choice = rng.randrange(4)
        if choice == 0:
            text = text[:at] + text[at + rng.randrange(1, 5):]
        elif choice == 1:
            text = text[:at] + rng.choice(NAMES + DOTTED + LITERALS + BINOPS + ATTRS + ["(", ")", "[", "]", ".", ","]) + text[at:]
        elif choice == 2:
            text = text[:at] + rng.choice(EXPRESSION_SEEDS) + text[at:]
        else:
            text = text[:at] + rng.choice(RAW_ALPHABET) + text[at + 1:]
    return text.replace("}", "")


@pytest.mark.skipif(not EXPRESSION_SEEDS, reason="no differential cases to take expressions from")
@FUZZ
@given(expression=mutated_expression())
def test_mutated_expressions(worker: Worker, expression: str) -> None:
    text = expression_document(expression)
    check(worker.expand(text, str(ROOT / "fuzz.xacro")), text)


@FUZZ
@given(expression=EXPRESSIONS, tag=st.sampled_from(["!degrees", "!radians", "!foot", "!inches", "!meters",
                                                    "!millimeters"]))
def test_yaml_unit_tags(worker: Worker, yaml_folder: Path, expression: str, tag: str) -> None:
    folder = yaml_folder
    (folder / "units.yaml").write_text(f"a: {tag} {json.dumps(expression)}\nb: [1, {tag} 2]\n")
    text = f'<robot {NS}><a v="${{xacro.load_yaml(\'units.yaml\').a}}"/></robot>'
    check(worker.expand(text, str(folder / "robot.xacro")), text)


def test_the_worker_reports_hangs_and_crashes(worker: Worker) -> None:
    """The harness itself: a clean error passes, an internal error fails the property."""
    ok = worker.expand(f'<robot {NS}><a v="${{1 + 1}}"/></robot>', str(ROOT / "fuzz.xacro"))
    assert ok["status"] == "ok"
    bad = worker.expand(f'<robot {NS}><a v="${{undefined}}"/></robot>', str(ROOT / "fuzz.xacro"))
    assert bad["status"] == "error"
    check(bad, "")
    with pytest.raises(AssertionError):
        check({"status": "internal", "message": "internal error: ValueError"}, "")
    with pytest.raises(AssertionError):
        check({"status": "hang", "message": "no answer"}, "")
