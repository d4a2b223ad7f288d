"""A bounded memo for pure functions of one hashable argument (lru_cache without importing functools)."""

from __future__ import annotations

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Callable, TypeVar
    T = TypeVar("T")

_MISSING = object()


def memoised(maxsize: int) -> Callable[[Callable[[Any], T]], Callable[[Any], T]]:
    """Remember up to `maxsize` results (then start over); exceptions are not remembered.

    Only for pure functions: the table is shared by every caller in the process, so what it
    holds must not depend on who asks.
    """
    def wrap(function: Callable[[Any], T]) -> Callable[[Any], T]:
        table: dict[Any, Any] = {}

        def lookup(key: Any) -> T:
            found = table.get(key, _MISSING)
            if found is _MISSING:
                if len(table) >= maxsize:
                    table.clear()
                found = table[key] = function(key)
            return found

        lookup.__doc__ = function.__doc__
        lookup.__name__ = function.__name__
        lookup.__wrapped__ = function   # type: ignore[attr-defined]
        return lookup
    return wrap
