"""Finding repeated runs of sibling elements and turning each into a macro with parameters."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import Sequence

from .refactor_model import (LINE_WIDTH, Macro, Program, Ref, TCall, TCData, TComment, TElement, TNode, Template,
                             TText, as_literal, containers, join_pieces, refs, render_template,
                             round_trips, walk)
from .refactor_names import (Location, is_numeric, is_separator, macro_name, tokens, unique,
                             word_of)
from .symbols import literal

MAX_PATTERN = 200    # longest run of siblings considered
MAX_PARAMS = 10      # more parameters than this is not a readable macro
MIN_BENEFIT = 3      # lines a macro must save
MIN_BODY = 4         # lines a macro body must have (smaller ones hide more than they save)
CASES = ("lower", "upper", "capitalize")


# -- shapes: what has to be equal for nodes to be instances of one macro --------------------

class Shapes:
    """Interned structure keys (tags, attribute names, children; no values) and line counts."""

    def __init__(self) -> None:
        self.ids: dict[tuple, int] = {}
        self.lines: list[int] = []

    def of(self, node: TNode) -> int:
        if isinstance(node, TElement):
            kids = tuple(self.of(c) for c in node.children)
            key: tuple = ("E", node.tag, tuple(sorted(node.attrs)), node.mixed, kids)
            if not node.children:
                lines = 1
            elif node.mixed or (len(node.children) == 1 and isinstance(node.children[0], TText)):
                lines = 1 + sum(_newlines(c) for c in node.children)
            else:
                lines = 2 + sum(self.lines[k] for k in kids)
        elif isinstance(node, TText):
            key, lines = ("T",), 0
        elif isinstance(node, TComment):
            key, lines = ("C", node.data), 1 + node.data.count("\n")
        elif isinstance(node, TCData):
            key, lines = ("D", node.data), 0
        else:
            key, lines = ("K", node.macro, tuple(sorted(node.args))), 1
        found = self.ids.get(key)
        if found is None:
            found = self.ids[key] = len(self.lines)
            self.lines.append(lines)
        return found


def _newlines(node: TNode) -> int:
    if isinstance(node, TText):
        return sum(p.count("\n") for p in node.value if isinstance(p, str))
    if isinstance(node, (TComment, TCData)):
        return node.data.count("\n")
    return 0


def _anchor(node: TNode) -> bool:
    return isinstance(node, (TElement, TCall))


# -- candidates ----------------------------------------------------------------------------

@dataclass
class Candidate:
    length: int
    occurrences: list[tuple[int, int]]   # (container index, start)
    bound: int                           # the most lines it could save


def find_candidates(seqs: list[list[int]], anchors: list[list[bool]], tops: list[bool],
                    lines: list[int], min_repeat: int) -> list[Candidate]:
    """Runs of shapes that start and end with an element and occur `min_repeat` times, apart.

    Runs of several siblings (a link with its joint and gazebo block) are looked for at the top
    of the robot and of macro bodies; inside an element only whole elements (an <inertial>)
    are, so that no macro splits what a reader sees as one block.
    """
    intern: dict[tuple[int, int], int] = {}
    current: dict[int, list[tuple[int, int]]] = defaultdict(list)
    for ci, seq in enumerate(seqs):
        for i, shape in enumerate(seq):
            if anchors[ci][i]:
                current[intern.setdefault((-1, shape), len(intern))].append((ci, i))
    found: list[Candidate] = []
    length = 1
    while current and length <= MAX_PATTERN:
        extended: dict[int, list[tuple[int, int]]] = defaultdict(list)
        for pid, occurrences in current.items():
            if len(occurrences) < min_repeat:
                continue
            ci, start = occurrences[0]
            if anchors[ci][start + length - 1]:
                apart = _apart(occurrences, length)
                if len(apart) >= min_repeat:
                    size = sum(lines[s] for s in seqs[ci][start:start + length])
                    found.append(Candidate(length, apart, (len(apart) - 1) * size - 3 - len(apart)))
            for ci, start in occurrences:
                end = start + length
                if end < len(seqs[ci]) and tops[ci]:
                    extended[intern.setdefault((pid, seqs[ci][end]), len(intern))].append((ci, start))
        current = extended
        length += 1
    return found


def _apart(occurrences: list[tuple[int, int]], length: int) -> list[tuple[int, int]]:
    """Occurrences that do not overlap, taken from the left."""
    kept: list[tuple[int, int]] = []
    reach: dict[int, int] = {}
    for ci, start in occurrences:
        if start >= reach.get(ci, 0):
            kept.append((ci, start))
            reach[ci] = start + length
    return kept


# -- unification: one body for all instances, parameters where they differ -----------------

@dataclass
class Param:
    name: str
    values: tuple[Template, ...]
    texts: list[str] | None = None      # the values when none has a reference
    integers: list[int] | None = None   # ... when they are all integers xacro keeps as written
    strings: bool = False               # ... when xacro types them all as text

    def __post_init__(self) -> None:
        texts = [as_literal(v) for v in self.values]
        if all(t is not None for t in texts):
            self.texts = texts   # type: ignore[assignment]
            if all(_integer(t) for t in self.texts):
                self.integers = [int(t) for t in self.texts]
            self.strings = all(isinstance(literal(t), str) for t in self.texts)


class TooManyParams(Exception):
    """Unification stops early: the macro would not be readable."""


@dataclass
class Unifier:
    """Builds the body of a macro from its instances, creating parameters as values differ."""

    params: list[Param] = field(default_factory=list)
    by_values: dict[tuple[Template, ...], Param] = field(default_factory=dict)

    def nodes(self, instances: Sequence[Sequence[TNode]], tags: tuple[str, ...] = (),
              labels: tuple[str, ...] = ()) -> list[TNode]:
        body: list[TNode] = []
        named_seen = bool(tags)
        for column in zip(*instances):
            first = column[0]
            if isinstance(first, TElement):
                top_name = not named_seen and "name" in first.attrs
                named_seen = named_seen or top_name
                body.append(self.element(column, tags, labels, top_name))   # type: ignore[arg-type]
            elif isinstance(first, TText):
                texts = tuple(n.value for n in column)   # type: ignore[union-attr]
                body.append(TText(self.slot(texts, Location(tags, "#text", labels=labels))))
            elif isinstance(first, TCall):
                body.append(self.call(column, tags, labels))   # type: ignore[arg-type]
            else:
                body.append(first)
        return body

    def call(self, column: Sequence[TCall], tags: tuple[str, ...], labels: tuple[str, ...]) -> TCall:
        first = column[0]
        inner, inner_labels = tags + (f"xacro:{first.macro}",), labels + ("",)
        return TCall(first.macro, {a: self.slot(tuple(c.args[a] for c in column), Location(inner, a, labels=inner_labels))
                                   for a in first.args})

    def element(self, column: Sequence[TElement], tags: tuple[str, ...], labels: tuple[str, ...],
                top_name: bool) -> TElement:
        first = column[0]
        name = first.attrs.get("name", ())
        label = as_literal(name) if all(e.attrs.get("name", ()) == name for e in column) else None
        inner, inner_labels = tags + (first.tag,), labels + (label or "",)
        attrs = {a: self.slot(tuple(e.attrs[a] for e in column),
                              Location(inner, a, top_name and a == "name", inner_labels))
                 for a in first.attrs}
        children = self.nodes([e.children for e in column], inner, inner_labels)
        return TElement(first.tag, attrs, children, first.mixed)

    def slot(self, values: tuple[Template, ...], loc: Location) -> Template:
        """The body's template for one attribute or text: literal where the instances agree."""
        first = values[0]
        if all(v == first for v in values) and not refs(first):
            return first
        texts = [as_literal(v) for v in values]
        if any(t is not None and is_numeric(t) for t in texts):
            return (self.param(values, loc),)
        split = [tokens(v) for v in values]
        spans = self.spans(split)
        if spans is None:
            return (self.param(values, loc),)
        pieces: list = []
        size = len(split[0])
        for varying, start, end in spans:
            if not varying:
                pieces.extend(split[0][start:end])
                continue
            part = tuple(join_pieces(s[start:end]) for s in split)
            at_start = start == 0 and end < size and is_separator(split[0][end])
            at_end = end == size and start > 0 and is_separator(split[0][start - 1])
            pieces.append(self.param(part, loc, (at_start, at_end)))
        return join_pieces(pieces)

    def spans(self, split: list[list]) -> list[tuple[bool, int, int]] | None:
        """The tokens as spans (varying or not), when the values line up token by token and at
        most one varying part is new (the others are numbers, sides or parameters already):
        `upperleg_M1_link` → `upperleg_M${number}_link`, `l_shoulder_pan_link` → `${side}_${joint}_link`."""
        if len({len(s) for s in split}) != 1:
            return None
        spans: list[tuple[bool, int, int]] = []
        for index, column in enumerate(zip(*split)):
            same = all(c == column[0] for c in column)
            if is_separator(column[0]) and not same:
                return None
            varying = not same or isinstance(column[0], Ref)
            span = (varying, index, index + 1)
            if varying and self.open(split, index, index + 1):
                if spans and self._joinable(split, spans[-1]):
                    span = (True, spans.pop()[1], index + 1)
                elif (len(spans) > 1 and not spans[-1][0] and spans[-1][2] - spans[-1][1] == 1
                      and is_separator(split[0][spans[-1][1]]) and self._joinable(split, spans[-2])):
                    spans.pop()
                    span = (True, spans.pop()[1], index + 1)
            spans.append(span)
        new = [sp for sp in spans if sp[0] and self.open(split, sp[1], sp[2])]
        return spans if len(new) <= 1 else None

    def _joinable(self, split: list[list], span: tuple[bool, int, int]) -> bool:
        return span[0] and self.open(split, span[1], span[2])

    def open(self, split: list[list], start: int, end: int) -> bool:
        """A varying part that would be a new, unclassified parameter."""
        part = tuple(join_pieces(s[start:end]) for s in split)
        texts = [as_literal(v) for v in part]
        if any(t is None for t in texts) or part in self.by_values:
            return False
        return word_of(texts) is None and self.derive(part) is None   # type: ignore[arg-type]

    def param(self, values: tuple[Template, ...], loc: Location,
              role: tuple[bool, bool] | None = None) -> Ref:
        known = self.by_values.get(values)
        if known is not None:
            return Ref(known.name)
        derived = self.derive(values)
        if derived is not None:
            return derived
        if len(self.params) >= MAX_PARAMS:
            raise TooManyParams
        param = Param(self.name_for(values, loc, role), values)
        self.params.append(param)
        self.by_values[values] = param
        return Ref(param.name)

    def derive(self, values: tuple[Template, ...]) -> Ref | None:
        """`tran4` next to `tran1`: a parameter plus a constant, or another's lower/upper case."""
        probe = Param("", values)
        if probe.texts is None:
            return None
        for param in self.params:
            if param.texts is None:
                continue
            if probe.integers is not None and param.integers is not None:
                offsets = {t - b for t, b in zip(probe.integers, param.integers)}
                if len(offsets) == 1 and 0 not in offsets:
                    return Ref(param.name, offset=offsets.pop())
            if param.strings:
                for case in CASES:
                    if all(getattr(b, case)() == t for b, t in zip(param.texts, probe.texts)):
                        return Ref(param.name, case=case)
        return None

    def name_for(self, values: tuple[Template, ...], loc: Location,
                 role: tuple[bool, bool] | None) -> str:
        candidates: list[str] = []
        if all(len(v) == 1 and isinstance(v[0], Ref) for v in values):
            candidates.append(values[0][0].name)   # type: ignore[union-attr]
        texts = [as_literal(v) for v in values]
        if role is not None and all(t is not None for t in texts):
            word = word_of(texts)   # type: ignore[arg-type]
            if word:
                candidates.append(word)
            at_start, at_end = role
            if at_start:
                candidates.append("prefix")
            if at_end:
                candidates.append("suffix")
        candidates.extend(loc.qualified_names())
        return unique(candidates, (p.name for p in self.params))


def _integer(text: str) -> bool:
    return text.lstrip("-").isdigit() and round_trips(text) and isinstance(literal(text), int)


# -- the search ----------------------------------------------------------------------------

@dataclass
class Plan:
    candidate: Candidate
    body: list[TNode]
    params: list[Param]
    benefit: int


def call_lines(name: str, args: dict[str, Template], indent: int = 4) -> int:
    """Lines a call takes when written: one, or one per argument when it is too long."""
    text = indent + len(name) + 9 + sum(len(a) + len(render_template(v)) + 4 for a, v in args.items())
    return 1 if text <= LINE_WIDTH or len(args) <= 1 else len(args)


def evaluate(candidate: Candidate, seqs_nodes: list[list[TNode]], lines: list[int],
             seqs: list[list[int]]) -> Plan | None:
    ci, start = candidate.occurrences[0]
    instances = [seqs_nodes[c][s:s + candidate.length] for c, s in candidate.occurrences]
    size = sum(lines[s] for s in seqs[ci][start:start + candidate.length])
    if size < MIN_BODY:
        return None
    unifier = Unifier()
    try:
        body = unifier.nodes(instances)
    except TooManyParams:
        return None
    calls = sum(call_lines("macro_name", {p.name: p.values[i] for p in unifier.params})
                for i in range(len(instances)))
    benefit = len(instances) * size - (size + 3) - calls
    return Plan(candidate, body, unifier.params, benefit)


def best_plan(program: Program, min_repeat: int) -> tuple[Plan, list[list[TNode]]] | None:
    shapes = Shapes()
    nodes = containers(program)
    seqs = [[shapes.of(n) for n in seq] for seq in nodes]
    anchors = [[_anchor(n) for n in seq] for seq in nodes]
    top_ids = {id(program.root.children), *(id(m.body) for m in program.macros)}
    tops = [id(seq) in top_ids for seq in nodes]
    found = find_candidates(seqs, anchors, tops, shapes.lines, min_repeat)
    found.sort(key=lambda c: -c.bound)
    best: Plan | None = None
    for candidate in found:
        if candidate.bound < MIN_BENEFIT or (best is not None and candidate.bound <= best.benefit):
            break
        plan = evaluate(candidate, nodes, shapes.lines, seqs)
        if plan is not None and plan.benefit >= MIN_BENEFIT and (best is None or plan.benefit > best.benefit):
            best = plan
    return (best, nodes) if best is not None else None


def apply(program: Program, plan: Plan, nodes: list[list[TNode]]) -> Macro:
    name = macro_name(plan.body, (m.name for m in program.macros))
    macro = Macro(name, [p.name for p in plan.params], plan.body, len(plan.candidate.occurrences))
    length = plan.candidate.length
    for index, (ci, start) in reversed(list(enumerate(plan.candidate.occurrences))):
        args = {p.name: p.values[index] for p in plan.params}
        nodes[ci][start:start + length] = [TCall(name, args)]
    program.macros.append(macro)
    return macro


def factor_macros(program: Program, min_repeat: int = 2) -> None:
    """Replace repeated runs of siblings by macro calls, the run saving most lines first."""
    while True:
        found = best_plan(program, max(2, min_repeat))
        if found is None:
            break
        apply(program, *found)
    count_uses(program)


def count_uses(program: Program) -> None:
    """How many calls of each macro the text has."""
    counts: dict[str, int] = defaultdict(int)
    for top in [program.root.children] + [m.body for m in program.macros]:
        for node, _ in walk(top):
            if isinstance(node, TCall):
                counts[node.macro] += 1
    for macro in program.macros:
        macro.uses = counts[macro.name]
