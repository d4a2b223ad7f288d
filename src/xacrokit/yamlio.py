"""YAML for `xacro.load_yaml`: our own loader with xacro's unit tags, and dotted-access wrappers."""

from __future__ import annotations

import math
import sys
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable, Iterator

from .memo import WeighedMemo

# tag -> factor to the base unit (radians, metres)
UNIT_TAGS: dict[str, float] = {
    "!radians": 1.0,
    "!degrees": math.pi / 180.0,
    "!meters": 1.0,
    "!millimeters": 0.001,
    "!foot": 0.3048,
    "!inches": 0.0254,
}


class YamlDict(dict):
    """A YAML mapping whose keys can also be read as attributes (`arm.length`)."""

    def __getitem__(self, key: Any) -> Any:
        try:
            return wrap(dict.__getitem__(self, key))
        except KeyError:
            # the reference raises this (an AttributeError) for d['missing'] too
            raise AttributeError(f"The yaml dictionary has no key '{key}'") from None

    def __getattr__(self, key: str) -> Any:
        if key.startswith("__"):   # Python's own protocols (copy, pickle) must not see keys
            raise AttributeError(key)
        return self[key]

    def xacro_attribute(self, name: str) -> Any:
        """Attribute access from `${}`: dict methods first, as Python's lookup does, then keys."""
        if hasattr(dict, name):
            return getattr(self, name)
        return self.__getattr__(name)


class YamlList(list):
    """A YAML sequence whose items are wrapped on access, so nested mappings keep dotted access."""

    def __getitem__(self, index: Any) -> Any:
        return wrap(list.__getitem__(self, index))

    def __iter__(self) -> Iterator[Any]:
        for item in list.__iter__(self):
            yield wrap(item)

    def xacro_attribute(self, name: str) -> Any:
        return getattr(self, name)


def wrap(item: Any) -> Any:
    if isinstance(item, dict):
        return YamlDict(item)
    if isinstance(item, list):
        return YamlList(item)
    return item


def make_loader(evaluate_unit: Callable[[str], Any]) -> type:
    """A SafeLoader subclass with the unit tags; `evaluate_unit` computes a tag's expression.

    PyYAML's pure-Python SafeLoader, as xacro 2.1.1's `yaml.safe_load`, never libyaml's
    CSafeLoader (faster, but it reads some texts otherwise: a tab as a separator, a `|#` block
    header, a BOM inside the text, an empty `!` tag). Robot configuration files seldom get
    here: plain block YAML is read by yamlplain.
    """
    import yaml   # imported on first use: most documents load no YAML

    def unit_constructor(factor: float) -> Callable[[yaml.SafeLoader, yaml.Node], float]:
        def construct(loader: yaml.SafeLoader, node: yaml.Node) -> float:
            return float(evaluate_unit(loader.construct_scalar(node))) * factor
        return construct

    loader = type("Loader", (yaml.SafeLoader,), {})
    for tag, factor in UNIT_TAGS.items():
        loader.add_constructor(tag, unit_constructor(factor))
    return loader


# Plain documents already read, by text, with their size: a memo of a pure function (like the
# parsed trees). A document with unit tags is kept only when every tag's expression is a
# constant (`!degrees 90`: expressions.is_constant); one naming anything is read every time
# (it is evaluated where it is loaded). What is kept is never handed out: each load gets a
# copy (aliases still share), since `${}` may change the data it is given (`.pop()`).
PLAIN_BUDGET = 1024 * 1024   # characters of YAML text kept per generation
_plain_read = WeighedMemo(PLAIN_BUDGET)


def load(text: str, loader: type | Callable[[], type], max_items: int,
         evaluate_unit: Callable[[str], Any] | None = None) -> Any:
    """The document's data, wrapped; refused when aliases expand it past `max_items`.

    With `evaluate_unit` (the unit tags' callback), a plain block document is read without
    PyYAML (yamlplain); `loader` (a loader class, or a function making one) reads the rest.
    `evaluate_unit` must give a constant expression the same value every time (Context's
    evaluates it in a fresh scope): such a document is read once.
    """
    if evaluate_unit is not None:
        known = _plain_read.get(text)
        if known is not None:
            _check_size(known[1], max_items)
            return wrap(_copied(known[0]))
    from .yamlplain import NOT_PLAIN, read_plain   # only when a document loads YAML
    tagged: list[str] = []

    def evaluate_tagged(expression: str) -> Any:
        tagged.append(expression)
        return evaluate_unit(expression)   # type: ignore[misc]

    data = NOT_PLAIN if evaluate_unit is None else read_plain(text, UNIT_TAGS, evaluate_tagged)
    plain = data is not NOT_PLAIN
    if not plain:
        data = _load_with_pyyaml(text, loader if isinstance(loader, type) else loader())
    size = expanded_size(data, max_items)
    _check_size(size, max_items)
    if plain and (not tagged or _all_constant(tagged)):
        _plain_read.put(text, (data, size), len(text))
        data = _copied(data)
    return wrap(data)


def _all_constant(expressions: list[str]) -> bool:
    from .expressions import is_constant
    return all(map(is_constant, expressions))


def _check_size(size: int, max_items: int) -> None:
    if size > max_items:
        raise ValueError(f"the YAML data expands to more than {max_items} items "
                         "(through aliases) (--max-collection)")


def _copied(item: Any, copies: dict[int, Any] | None = None) -> Any:
    """A copy of plain data (dicts, lists and scalars); a value an alias shares stays shared."""
    kind = type(item)
    if kind is not dict and kind is not list:
        return item
    if copies is None:
        copies = {}
    known = copies.get(id(item))
    if known is not None:
        return known
    copy: Any
    if kind is dict:
        copy = copies[id(item)] = {}
        for key, value in item.items():
            copy[key] = _copied(value, copies)
    else:
        copy = copies[id(item)] = []
        for value in item:
            copy.append(_copied(value, copies))
    return copy


def _load_with_pyyaml(text: str, loader: type) -> Any:
    import yaml
    return yaml.load(text, Loader=loader)


def is_yaml_error(exc: BaseException) -> bool:
    """Whether `exc` is PyYAML's (without importing PyYAML when it was never used)."""
    yaml = sys.modules.get("yaml")
    return yaml is not None and isinstance(exc, yaml.YAMLError)


def expanded_size(data: Any, limit: int) -> int:
    """How many items `data` has when every alias is expanded (stops counting past `limit`)."""
    memo: dict[int, int] = {}

    def size(item: Any) -> int:
        if not isinstance(item, (list, dict)):
            return 1
        key = id(item)
        if key in memo:
            return memo[key]
        memo[key] = limit + 1   # a cycle counts as too big
        values = item.values() if isinstance(item, dict) else item
        total = 1
        for value in values:
            total += size(value)
            if total > limit:
                break
        memo[key] = total
        return total

    return size(data)
