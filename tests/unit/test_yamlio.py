"""Unit tests for xacrokit.yamlio: dotted-access wrappers and the unit-tag loader."""

from __future__ import annotations

import math
import re
from typing import Any, Callable

import pytest
import yaml

from xacrokit import yamlio

from xacrokit.yamlio import UNIT_TAGS, YamlDict, YamlList, expanded_size, load, make_loader, wrap

LIMIT = 1000


def plain_number(text: str) -> float:
    """An evaluate callback for plain numbers only."""
    return float(text)


@pytest.fixture
def loader() -> type:
    return make_loader(plain_number)


# -- YamlDict ----------------------------------------------------------------------------------

def test_dotted_access_to_keys() -> None:
    """Keys can be read as attributes."""
    data = YamlDict({"length": 0.5, "name": "arm"})
    assert data.length == 0.5
    assert data.name == "arm"


def test_nested_mappings_are_wrapped() -> None:
    """Nested mappings and lists come back wrapped, so dotted access chains."""
    data = YamlDict({"arm": {"link": {"mass": 2}}, "joints": [{"name": "j1"}]})
    assert isinstance(data.arm, YamlDict)
    assert data.arm.link.mass == 2
    assert isinstance(data.joints, YamlList)
    assert data.joints[0].name == "j1"


def test_item_access_is_the_same_as_attribute_access() -> None:
    """d['key'] behaves like d.key, wrapping included."""
    data = YamlDict({"arm": {"mass": 2}})
    assert data["arm"].mass == 2


@pytest.mark.parametrize("access", [lambda d: d.missing, lambda d: d["missing"]])
def test_missing_key_error_text(access: Callable[[YamlDict], Any]) -> None:
    """A missing key is an AttributeError with the reference's message."""
    with pytest.raises(AttributeError) as info:
        access(YamlDict({"present": 1}))
    assert str(info.value) == "The yaml dictionary has no key 'missing'"


def test_hasattr_works_for_keys() -> None:
    """hasattr() reflects the keys (it relies on AttributeError)."""
    data = YamlDict({"present": 1})
    assert hasattr(data, "present")
    assert not hasattr(data, "absent")


def test_dunder_attribute_lookups_are_not_keys() -> None:
    """Python's special-name probes (copy, pickle) are not looked up as keys."""
    data = YamlDict({"__deepcopy__": "not a method"})
    with pytest.raises(AttributeError):
        data.__getattr__("__deepcopy__")


def test_dict_methods_still_work() -> None:
    """The wrapper is still a dict: len, keys, in, items."""
    data = YamlDict({"a": 1, "b": 2})
    assert len(data) == 2
    assert sorted(data.keys()) == ["a", "b"]
    assert "a" in data
    assert dict(data.items()) == {"a": 1, "b": 2}


def test_xacro_attribute_prefers_dict_methods() -> None:
    """From `${}`, dict methods win over keys of the same name (as Python's lookup does)."""
    data = YamlDict({"items": "a key", "width": 3})
    assert callable(data.xacro_attribute("items"))
    assert data.xacro_attribute("width") == 3
    with pytest.raises(AttributeError, match="has no key 'depth'"):
        data.xacro_attribute("depth")


def test_integer_keys_by_item_access() -> None:
    """YAML `{1: 0.5}` can be read as d[1] (the reference's wrapper does dict lookup)."""
    data = YamlDict({1: 0.5, 2: {"x": 1}})
    assert data[1] == 0.5
    assert data[2].x == 1


def test_double_underscore_key_by_item_access() -> None:
    """A YAML key starting with '__' can still be read with d['__key'] (as in the reference)."""
    assert YamlDict({"__meta": 3})["__meta"] == 3


# -- YamlList -------------------------------------------------------------------------------------

def test_list_index_wraps_items() -> None:
    """Indexing wraps mapping and list items."""
    items = YamlList([{"a": 1}, [{"b": 2}], 3])
    assert items[0].a == 1
    assert items[1][0].b == 2
    assert items[2] == 3
    assert items[-1] == 3


def test_list_iteration_wraps_items() -> None:
    """Iteration wraps items too."""
    items = YamlList([{"a": 1}, {"a": 2}])
    assert [item.a for item in items] == [1, 2]


def test_list_slice_is_a_wrapped_list() -> None:
    """A slice is a YamlList whose items are wrapped on access."""
    items = YamlList([{"a": 1}, {"a": 2}, {"a": 3}])
    part = items[1:]
    assert isinstance(part, YamlList)
    assert [item.a for item in part] == [2, 3]


def test_list_behaves_as_list() -> None:
    """len, equality and methods of list still work."""
    items = YamlList([1, 2, 3])
    assert len(items) == 3
    assert items == [1, 2, 3]
    assert items.xacro_attribute("index")(2) == 1


@pytest.mark.parametrize("value, kind", [({"a": 1}, YamlDict), ([1], YamlList), (3, int),
                                         ("s", str), (None, type(None))])
def test_wrap(value: Any, kind: type) -> None:
    """wrap() wraps mappings and sequences and leaves scalars alone."""
    assert type(wrap(value)) is kind


# -- loading and unit tags -----------------------------------------------------------------------

def test_load_wraps_the_document(loader: type) -> None:
    """A loaded mapping document supports dotted access at every level."""
    data = load("arm:\n  length: 0.5\n  joints: [{name: j1}]\n", loader, LIMIT)
    assert isinstance(data, YamlDict)
    assert data.arm.length == 0.5
    assert data.arm.joints[0].name == "j1"


def test_load_list_document(loader: type) -> None:
    """A list document is a YamlList."""
    data = load("- {a: 1}\n- {a: 2}\n", loader, LIMIT)
    assert isinstance(data, YamlList)
    assert data[1].a == 2


def test_load_is_safe(loader: type) -> None:
    """Python object tags are refused (the loader derives from SafeLoader)."""
    with pytest.raises(yaml.YAMLError):
        load("!!python/object/apply:os.system ['true']", loader, LIMIT)


@pytest.mark.parametrize("text, expected", [
    ("!degrees 90", math.pi / 2),
    ("!degrees 180", math.pi),
    ("!radians 1.5", 1.5),
    ("!meters 2", 2.0),
    ("!millimeters 250", 0.25),
    ("!foot 1", 0.3048),
    ("!inches 10", 0.254),
])
def test_unit_tags(loader: type, text: str, expected: float) -> None:
    """Each unit tag converts to radians or metres."""
    value = load(f"v: {text}", loader, LIMIT).v
    assert type(value) is float
    assert value == pytest.approx(expected, rel=1e-12)


def test_unit_tag_table() -> None:
    """The six unit tags of xacro with their factors."""
    assert set(UNIT_TAGS) == {"!radians", "!degrees", "!meters", "!millimeters", "!foot", "!inches"}
    assert UNIT_TAGS["!degrees"] == pytest.approx(math.pi / 180)


def test_unit_tag_expression_uses_the_callback() -> None:
    """The tag's text is handed to the evaluate callback, and the result scaled."""
    seen: list[str] = []

    def evaluate(text: str) -> Any:
        seen.append(text)
        return {"pi/2": math.pi / 2, "2*45": 90}[text]

    loader = make_loader(evaluate)
    data = load("a: !radians pi/2\nb: !degrees 2*45\n", loader, LIMIT)
    assert seen == ["pi/2", "2*45"]
    assert data.a == pytest.approx(math.pi / 2)
    assert data.b == pytest.approx(math.pi / 2)


def test_each_loader_has_its_own_callback() -> None:
    """Two loaders do not share their evaluate callbacks."""
    first = make_loader(lambda text: 1)
    second = make_loader(lambda text: 2)
    assert load("v: !meters x", first, LIMIT).v == 1.0
    assert load("v: !meters x", second, LIMIT).v == 2.0


def test_safe_loader_is_not_modified(loader: type) -> None:
    """The unit tags live on our own Loader class; yaml.SafeLoader stays untouched."""
    load("v: !degrees 90", loader, LIMIT)
    for tag in UNIT_TAGS:
        assert tag in loader.yaml_constructors
        assert tag not in yaml.SafeLoader.yaml_constructors
    with pytest.raises(yaml.YAMLError):
        yaml.safe_load("v: !degrees 90")


# -- alias expansion bound ---------------------------------------------------------------------

ALIAS_BOMB = """
a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]
"""


@pytest.mark.parametrize("data, expected", [
    (5, 1),
    ("text", 1),
    ([], 1),
    ([1, 2, 3], 4),                      # the list itself plus three items
    ({"a": 1, "b": [1, 2]}, 5),          # the mapping, 1, the list and its 2 items
])
def test_expanded_size_counts_containers_and_items(data: Any, expected: int) -> None:
    """Every container and scalar counts once (mapping keys are not counted)."""
    assert expanded_size(data, 1000) == expected


def test_expanded_size_counts_aliases_every_time() -> None:
    """A shared (aliased) list counts once per place it appears."""
    shared = [1, 2]
    assert expanded_size([shared, shared, shared], 1000) == 1 + 3 * 3


def test_expanded_size_cycle_is_too_big() -> None:
    """A recursive structure counts as larger than the limit."""
    loop: list = [1]
    loop.append(loop)
    assert expanded_size(loop, 50) > 50


def test_load_refuses_alias_bomb(loader: type) -> None:
    """Data that expands to more items than allowed through aliases is refused."""
    with pytest.raises(ValueError, match="more than 100 items"):
        load(ALIAS_BOMB, loader, 100)


def test_load_accepts_data_within_limit(loader: type) -> None:
    """The same data is fine when the limit is high enough (1 + 11 + 111 + 1111 = 1234 items)."""
    data = load(ALIAS_BOMB, loader, 2000)
    assert len(data.c) == 10 and data.c[9][9][9] == 10


# -- PyYAML's pure-Python loader, never libyaml's --------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("a:\n\ufeffb: 1\n", {"a": None, "\ufeffb": 1}),   # libyaml: a BOM starts a document
    ("a: !\n", {"a": None}),                              # libyaml: ''
])
def test_texts_libyaml_reads_otherwise_are_read_as_safe_load_reads_them(text: str, expected: Any) -> None:
    assert load(text, make_loader(float), 1000) == expected


@pytest.mark.parametrize("text, message", [
    ("a:\t1\n", "found character '\\t' that cannot start any token"),   # libyaml: a separator
    ("a: |#\n", "expected chomping or indentation indicators"),          # libyaml: ''
])
def test_texts_libyaml_accepts_fail_as_safe_load_fails(text: str, message: str) -> None:
    import yaml
    with pytest.raises(yaml.YAMLError, match=re.escape(message)):
        load(text, make_loader(float), 1000)


def test_the_loader_is_pyyamls_pure_safe_loader() -> None:
    import yaml
    loader = make_loader(float)
    assert issubclass(loader, yaml.SafeLoader)
    assert not any(base.__name__.startswith("CSafe") for base in loader.__mro__)


# -- plain documents read once ----------------------------------------------------------------------

def _fresh_memo(monkeypatch: pytest.MonkeyPatch) -> None:
    from xacrokit.memo import WeighedMemo
    monkeypatch.setattr(yamlio, "_plain_read", WeighedMemo(yamlio.PLAIN_BUDGET))


def _no_unit(text: str) -> Any:
    raise AssertionError("no unit tag here")


PLAIN = "arm:\n  length: 0.5\n  joints: [a, b]\nbase: &b\n  mass: 2\nspare: *b\n"


def test_a_plain_document_is_read_once_and_each_load_gets_its_own_copy(monkeypatch: pytest.MonkeyPatch) -> None:
    from xacrokit import yamlplain
    _fresh_memo(monkeypatch)
    reads: list[str] = []
    real = yamlplain.read_plain
    monkeypatch.setattr(yamlplain, "read_plain", lambda text, *a: reads.append(text) or real(text, *a))
    first = yamlio.load(PLAIN, lambda: None, 1000, _no_unit)
    dict.get(dict.get(first, "arm"), "joints").pop()   # `${}` may change what it is given
    second = yamlio.load(PLAIN, lambda: None, 1000, _no_unit)
    assert reads == [PLAIN]
    assert second.arm.joints == ["a", "b"] and first.arm.joints == ["a"]
    # an alias still names the same value as its anchor, in every copy
    assert dict.get(second, "spare") is dict.get(second, "base")
    assert dict.get(second, "base") is not dict.get(first, "base")


def test_a_kept_document_is_still_refused_over_the_item_limit(monkeypatch: pytest.MonkeyPatch) -> None:
    _fresh_memo(monkeypatch)
    yamlio.load(PLAIN, lambda: None, 1000, _no_unit)
    with pytest.raises(ValueError, match="more than 3 items"):
        yamlio.load(PLAIN, lambda: None, 3, _no_unit)


def test_a_document_whose_unit_tags_name_something_is_read_every_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """A tag's expression that names anything is evaluated where the document is loaded: never kept."""
    _fresh_memo(monkeypatch)
    evaluated: list[str] = []

    def unit(text: str) -> Any:
        evaluated.append(text)
        return len(evaluated)
    text = "angle: !degrees 90\nturn: !radians pi/2\n"
    assert yamlio.load(text, lambda: None, 1000, unit)["turn"] != yamlio.load(text, lambda: None, 1000, unit)["turn"]
    assert evaluated == ["90", "pi/2", "90", "pi/2"]


def test_a_document_whose_unit_tags_are_constants_is_read_once(monkeypatch: pytest.MonkeyPatch) -> None:
    """`!degrees -360.0` has the same value at every load: the document is kept, and each load
    gets its own copy of the values computed the first time."""
    _fresh_memo(monkeypatch)
    evaluated: list[str] = []

    def unit(text: str) -> Any:
        evaluated.append(text)
        return {"-360.0": -360.0, "2.0*180": 360.0}[text]
    text = "limits:\n  lower: !degrees -360.0\n  upper: !degrees 2.0*180\n  names: [a, b]\n"
    first = yamlio.load(text, lambda: None, 1000, unit)
    dict.get(dict.get(first, "limits"), "names").pop()
    second = yamlio.load(text, lambda: None, 1000, unit)
    assert evaluated == ["-360.0", "2.0*180"]
    assert second.limits.lower == pytest.approx(-2 * math.pi) and second.limits.upper == pytest.approx(2 * math.pi)
    assert second.limits.names == ["a", "b"] and first.limits.names == ["a"]


def test_a_document_whose_unit_tag_fails_is_not_kept(monkeypatch: pytest.MonkeyPatch) -> None:
    _fresh_memo(monkeypatch)
    calls: list[str] = []

    def unit(text: str) -> Any:
        calls.append(text)
        raise ValueError("cannot")
    counts = []
    for _ in range(2):
        with pytest.raises(ValueError, match="cannot"):
            yamlio.load("angle: !degrees 1/0\n", make_loader(unit), 1000, unit)
        counts.append(len(calls))
    assert calls and set(calls) == {"1/0"} and counts[1] == 2 * counts[0]
