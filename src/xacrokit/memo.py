"""A bounded memo for pure functions of one hashable argument (lru_cache without importing functools)."""

from __future__ import annotations

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Callable, TypeVar
    T = TypeVar("T")

_MISSING = object()


def memoised(maxsize: int) -> Callable[[Callable[[Any], T]], Callable[[Any], T]]:
    """Remember results in two generations of up to `maxsize` each; exceptions are not remembered.

    A result found in the older generation moves to the recent one; when the recent one is
    full it becomes the older one and the oldest results go. What is used keeps its place,
    and a document with very many distinct texts (a long chain of properties) holds at most
    2 * maxsize compiled expressions at a time instead of all of them.

    Only for pure functions: the table is shared by every caller in the process, so what it
    holds must not depend on who asks.
    """
    def wrap(function: Callable[[Any], T]) -> Callable[[Any], T]:
        tables: list[dict[Any, Any]] = [{}, {}]   # recent, older

        def lookup(key: Any) -> T:
            found = tables[0].get(key, _MISSING)
            if found is _MISSING:
                found = tables[1].get(key, _MISSING)
                if found is _MISSING:
                    found = function(key)
                remember(tables, key, found, maxsize)
            return found

        lookup.__doc__ = function.__doc__
        lookup.__name__ = function.__name__
        lookup.__wrapped__ = function   # type: ignore[attr-defined]
        return lookup
    return wrap


def remember(tables: list[dict[Any, Any]], key: Any, value: Any, maxsize: int) -> None:
    """Put `key` in the recent table of a two-generation pair, turning a full one into the older."""
    if len(tables[0]) >= maxsize:
        tables[1] = tables[0]
        tables[0] = {}
    tables[0][key] = value
