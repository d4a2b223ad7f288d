"""Repeated constants (the same mass on every link) become properties named after where they are used."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .refactor_model import Program, Property, Ref, TCall, TElement, TNode, TText, as_literal, round_trips, walk
from .refactor_names import (SIDE_WORDS, Location, is_numeric, local, name_words, snake, unique)
from .symbols import literal

INDEX_PARAMS = frozenset({"number", "index", "prefix", "suffix", "name", *SIDE_WORDS})


@dataclass
class Use:
    value: str
    word: str                 # what the value is: mass, radius, robot_namespace
    contexts: list[list[str]]  # per kind of context, candidate words (name words, macro, top tag)
    owner: Any                 # the dict (attributes, arguments) or TText holding the value
    key: str | None


def constant(text: str, text_slot: bool) -> bool:
    """Worth a name: a number other than 0 and ±1, or (as element text) a single word-like string."""
    if not round_trips(text) or "$" in text:
        return False
    if is_numeric(text):
        if len(text.split()) != 1:
            return False
        return abs(float(text)) not in (0.0, 1.0)
    value = literal(text)
    return (text_slot and isinstance(value, str) and len(text) >= 2 and not any(c.isspace() for c in text)
            and any(c.isalpha() for c in text))


def collect(program: Program) -> list[Use]:
    uses: list[Use] = []
    for macro in program.macros:
        uses.extend(_uses(macro.body, macro.name))
    uses.extend(_uses(program.root.children, None))
    return uses


def _uses(nodes: list[TNode], macro: str | None) -> list[Use]:
    found: list[Use] = []
    for node, ancestors in walk(nodes):
        if isinstance(node, TElement):
            chain = ancestors + [node]
            contexts = _contexts(chain, macro, node.tag)
            tags = tuple(e.tag for e in chain)
            labels = tuple(as_literal(e.attrs.get("name", ())) or "" for e in chain)
            for attr, template in node.attrs.items():
                text = as_literal(template)
                if text is not None and constant(text, False):
                    word = Location(tags, attr, labels=labels).base_name()
                    found.append(Use(text, word, contexts, node.attrs, attr))
            if len(node.children) == 1 and isinstance(node.children[0], TText) and not node.mixed:
                text = as_literal(node.children[0].value)
                if text is not None and constant(text, True):
                    contexts = _contexts(chain, macro, ancestors[-1].tag if ancestors else "")
                    word = Location(tags, "#text", labels=labels).base_name()
                    found.append(Use(text, word, contexts, node.children[0], None))
        elif isinstance(node, TCall):
            contexts = _contexts(ancestors, macro, node.macro)
            if "name" in node.args:   # the call makes something with this name: a link, usually
                contexts[0] = [w for w in reversed(name_words(node.args["name"]))
                               if len(w) > 1 and not any(w in side for side in SIDE_WORDS.values())]
            for arg, template in node.args.items():
                text = as_literal(template)
                if (text is not None and arg not in INDEX_PARAMS and constant(text, False)
                        and not isinstance(literal(text), int)):
                    found.append(Use(text, snake(arg), contexts, node.args, arg))
    return found


def _contexts(chain: list[TElement], macro: str | None, owner: str) -> list[list[str]]:
    """Words to name a use by, best first: its link's name words (head noun first), its top
    element's tag, the macro it is in, and what holds it (an element, or the macro called)."""
    named = next((e for e in reversed(chain) if local(e.tag) == "link" and "name" in e.attrs
                  or local(e.tag) == "gazebo" and "reference" in e.attrs), None)
    words = name_words(named.attrs.get("name") or named.attrs["reference"]) if named is not None else []
    words = [w for w in words if len(w) > 1 and not any(w in side for side in SIDE_WORDS.values())]
    top = [snake(local(chain[0].tag))] if chain else []
    return [list(reversed(words)), top, [macro] if macro else [], [snake(local(owner))] if owner else []]


def factor_properties(program: Program, min_repeat: int = 2) -> None:
    """Give every constant used `min_repeat` times or more with one meaning a property."""
    groups: dict[tuple[str, str], list[Use]] = {}
    for use in collect(program):
        groups.setdefault((use.value, use.word), []).append(use)
    taken = {p for m in program.macros for p in m.params}
    for (value, word), uses in groups.items():
        if len(uses) < max(2, min_repeat):
            continue
        name = unique(_names(word, uses), taken)
        taken.add(name)
        program.properties.append(Property(name, value, len(uses)))
        for use in uses:
            if isinstance(use.owner, TText):
                use.owner.value = (Ref(name),)
            else:
                use.owner[use.key] = (Ref(name),)


def _names(word: str, uses: list[Use]) -> list[str]:
    """`wheel_radius` when every use is in a link named *wheel*, else `link_mass` (the tag), else
    the macro, else what holds the value (`cylinder_radius`, `inertial_mass`)."""
    names: list[str] = []
    for kind in range(len(uses[0].contexts)):
        common = [w for w in uses[0].contexts[kind] if all(w in u.contexts[kind] for u in uses)]
        names.extend(snake(f"{w}_{word}") for w in common if w != word)
    names.append(word)
    names.extend(snake(f"{w}_{word}") for u in uses for kind in u.contexts for w in kind if w != word)
    names.append(f"{word}_value")
    return names
