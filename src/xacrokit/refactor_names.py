"""Names for what the refactoring creates: parameters, macros and properties, read off the robot's own names."""

from __future__ import annotations

import keyword
import math
import re
from dataclasses import dataclass
from typing import Iterable, Sequence

from .namespace import DIRECT_BUILTINS
from .refactor_model import Piece, Ref, TCall, TElement, TNode, Template, as_literal, walk

_TOKEN = re.compile(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|[0-9]+|[^A-Za-z0-9]+")
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NUMBERS = re.compile(rf"\s*{_NUMBER}(?:\s+{_NUMBER})*\s*")
_WORD = re.compile(r"[A-Za-z0-9]")

# Names every ${} expression already sees (xacro warns when they are redefined), and keywords.
RESERVED = frozenset(set(DIRECT_BUILTINS) | set(keyword.kwlist) | {n for n in dir(math) if not n.startswith("_")}
                     | {"sorted", "range", "python", "math", "xacro", "load_yaml", "abs_filename", "dotify"})
# xacro's own tags: a macro with one of these names could not be called.
XACRO_TAGS = frozenset({"include", "property", "macro", "arg", "element", "attribute", "if", "unless",
                        "insert_block", "call", "eval", "params"})
# Words that say nothing about what a macro makes.
GENERIC = frozenset({"link", "joint", "frame", "urdf", "xacro", "macro", "the", "of"})
# Varying words that say which side of the robot a part is on, and the parameter they become.
SIDE_WORDS = {
    "side": {"left", "right", "l", "r", "lft", "rgt", "port", "starboard"},
    "end": {"front", "rear", "back", "fore", "aft", "f", "b"},
    "level": {"upper", "lower", "top", "bottom", "up", "down", "high", "low"},
    "position": {"fl", "fr", "rl", "rr", "bl", "br", "lf", "rf", "lr", "rb", "lb", "center", "centre",
                 "middle", "mid", "inner", "outer"},
}
# Attributes whose value is better named after their element: <mass value> → mass.
NAMED_BY_TAG = frozenset({"value", "name", "link", "joint", "filename", "#text"})
# Tags too common to tell two values apart by (every shape is in a <geometry>).
QUIET_TAGS = frozenset({"geometry"})


@dataclass(frozen=True)
class Location:
    """Where a value sits in a macro body: the element tags from the body's top down (with the
    literal name of each, if it has one: `<param name="min">`), and the attribute."""

    tags: tuple[str, ...]
    attr: str           # an attribute name, "#text", or a macro argument (tags[-1] is "xacro:NAME")
    top_name: bool = False   # the name of the body's first named element
    labels: tuple[str, ...] = ()   # parallel to tags: each element's literal name, or ""

    def label(self, index: int) -> str:
        return self.labels[index] if len(self.labels) == len(self.tags) else ""

    def base_name(self) -> str:
        if self.top_name:
            return "name"
        tag = self.tags[-1] if self.tags else ""
        if tag.startswith("xacro:"):
            return snake(self.attr)
        if self.attr in ("#text", "value") and self.tags and self.label(-1):
            return snake(self.label(-1))   # <param name="min">-1</param> → min
        if self.attr in NAMED_BY_TAG and tag:
            return snake(local(tag))
        return snake(self.attr)

    def qualified_names(self) -> list[str]:
        """The base name, then with its element's tag (`origin_xyz`), then with each enclosing
        element's name or tag (`visual_mesh`, `collision_xyz`, `velocity_min`), then with all."""
        base = self.base_name()
        names = [base]
        tags = [snake(self.label(i) or local(t)) for i, t in enumerate(self.tags)][:-1]
        own = snake(local(self.tags[-1])) if self.tags else ""
        if self.tags and self.tags[-1].startswith("xacro:"):
            names.append(f"{own}_{base}")
        elif self.attr not in NAMED_BY_TAG and not self.top_name and own:
            names.append(f"{own}_{base}")
        outer = [t for t in reversed(tags) if t not in QUIET_TAGS]
        names.extend(f"{t}_{base}" for t in outer)
        chain = base
        for tag in outer:
            chain = f"{tag}_{chain}"
            names.append(chain)
        return names


def local(tag: str) -> str:
    return tag.rpartition(":")[2]


def snake(name: str) -> str:
    """A Python identifier in snake_case (`robotNamespace` → `robot_namespace`)."""
    name = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name)
    name = re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_").lower()
    name = re.sub(r"_+", "_", name)
    if not name:
        return "value"
    if name[0].isdigit():
        name = "v" + name
    return name


def usable(name: str) -> bool:
    return name.isidentifier() and name not in RESERVED and not name.startswith("__")


def unique(candidates: Sequence[str], taken: Iterable[str]) -> str:
    """The first candidate not taken (nor reserved); else the last one with a counter."""
    used = set(taken)
    for name in candidates:
        if usable(name) and name not in used:
            return name
    base = candidates[-1] if usable(candidates[-1]) else candidates[-1] + "_value"
    if usable(base) and base not in used:
        return base
    count = 2
    while f"{base}_{count}" in used:
        count += 1
    return f"{base}_{count}"


# -- tokens --------------------------------------------------------------------------------

def tokens(template: Template) -> list[Piece]:
    """Words, digit runs and separators of the literal text; references stay single tokens."""
    out: list[Piece] = []
    for piece in template:
        if isinstance(piece, Ref):
            out.append(piece)
        else:
            out.extend(_TOKEN.findall(piece))
    return out


def is_separator(token: Piece) -> bool:
    return isinstance(token, str) and not _WORD.match(token)


def is_numeric(text: str) -> bool:
    """A number or a space-separated vector of numbers ("0 0 0.03")."""
    return bool(_NUMBERS.fullmatch(text))


def word_of(values: Sequence[str]) -> str | None:
    """The parameter a varying word is: `number` for indices, `side` for left/right and so on."""
    lowered = {v.lower() for v in values}
    if all(v.isdigit() for v in values):
        return "number"
    for name, words in SIDE_WORDS.items():
        if lowered <= words:
            return name
    return None


# -- macro names ---------------------------------------------------------------------------

def name_words(template: Template) -> list[str]:
    """The meaningful words of a name: no references, no letters glued to them, no generic words."""
    toks = tokens(template)
    words: list[str] = []
    for i, token in enumerate(toks):
        if isinstance(token, Ref) or is_separator(token):
            continue
        glued = any(isinstance(toks[j], Ref) for j in (i - 1, i + 1) if 0 <= j < len(toks))
        if (glued and len(token) == 1) or token.isdigit() or token.lower() in GENERIC:
            continue
        words.append(token.lower())
    return words


def geometry_kind(element: TElement) -> str | None:
    """The shape inside an element's (first) geometry: cylinder, box, mesh ..."""
    if local(element.tag) == "geometry":
        inner = [c for c in element.children if isinstance(c, TElement)]
        return local(inner[0].tag) if inner else None
    for node, ancestors in walk(element.children):
        if isinstance(node, TElement) and ancestors and local(ancestors[-1].tag) == "geometry":
            return local(node.tag)
    return None


def macro_name(body: list[TNode], taken: Iterable[str]) -> str:
    """From the body's own names: its first link's (`upperleg_M${number}_link` → `upperleg`), then
    other named elements', then its shape (`fixed_joint`, `mesh_visual`, `joint_link`, `inertial_link`)."""
    elements = [n for n in body if isinstance(n, TElement)]
    links = [e for e in elements if local(e.tag) == "link" and "name" in e.attrs]
    named = [e for e in elements if "name" in e.attrs or "reference" in e.attrs]
    candidates: list[str] = []
    for element in links[:1] + named:
        candidates.extend(_from_name(element))
    lead = links[0] if links else (elements[0] if elements else None)
    if lead is not None:
        candidates.extend(_from_shape(lead))
        if len(elements) > 1:
            tags = list(dict.fromkeys(snake(local(e.tag)) for e in elements))
            candidates.append("_".join(tags) if len(tags) > 1 else f"{tags[0]}_group")
        candidates.extend(_from_children(lead))
    calls = [n for n in body if isinstance(n, TCall)]
    candidates.extend(f"{c.macro}_group" for c in calls[:1])
    candidates = [c for c in dict.fromkeys(candidates) if c not in XACRO_TAGS] or ["block"]
    return unique(candidates + candidates[:1], set(taken) | XACRO_TAGS)


def _from_name(element: TElement) -> list[str]:
    words = name_words(element.attrs.get("name") or element.attrs.get("reference") or ())
    tag = snake(local(element.tag))
    if len(words) == 1 and tag.startswith(words[0]):
        words = [tag]   # tran${number} → transmission
    if not words:
        return []
    name = snake("_".join(words))
    return [name] if name.endswith(tag) else [name, f"{name}_{tag}"]


def _from_shape(element: TElement) -> list[str]:
    """`revolute_joint` (its type), `mesh_visual` (its geometry), else its tag."""
    tag = snake(local(element.tag))
    found: list[str] = []
    kind_text = as_literal(element.attrs.get("type", ()))
    if kind_text:
        kind = snake(kind_text.rpartition("/")[2])
        found.append(kind if kind.endswith(tag) else f"{kind}_{tag}")
    geometry = geometry_kind(element)
    if geometry and geometry != tag:
        found.append(f"{snake(geometry)}_{tag}")
    found.append(tag)
    return found


def _from_children(element: TElement) -> list[str]:
    """`inertial_link`, `stop_kd_gazebo`: the element's first child names it."""
    tag = snake(local(element.tag))
    children = [c for c in element.children if isinstance(c, TElement)]
    return [f"{snake(local(children[0].tag))}_{tag}"] if children else []
