"""A bounded memo for pure functions of one hashable argument (lru_cache without importing functools)."""

from __future__ import annotations

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Callable, TypeVar
    T = TypeVar("T")

_MISSING = object()


def memoised(maxsize: int, second_use: bool = False) -> Callable[[Callable[[Any], T]], Callable[[Any], T]]:
    """Remember results in two generations of up to `maxsize` each; exceptions are not remembered.

    A result found in the older generation moves to the recent one; when the recent one is
    full it becomes the older one and the oldest results go. What is used keeps its place,
    and memory stays bounded.

    With `second_use`, once the recent generation holds maxsize / 32 results, a result is kept
    only when its key comes a second time (the keys seen once are remembered, not their
    results): a document of many one-off expressions (a long chain of properties) does not
    hold them all, and repeated ones are still made once. Below that, results are kept at
    their first use, so a run of an ordinary document makes nothing twice.

    Only for pure functions: the table is shared by every caller in the process, so what it
    holds must not depend on who asks.
    """
    def wrap(function: Callable[[Any], T]) -> Callable[[Any], T]:
        tables: list[dict[Any, Any]] = [{}, {}]   # recent, older
        seen: list[dict[Any, Any]] = [{}, {}]     # keys met once (with second_use)
        first_use_room = maxsize // 32

        def lookup(key: Any) -> T:
            found = tables[0].get(key, _MISSING)
            if found is _MISSING:
                found = tables[1].get(key, _MISSING)
                if found is _MISSING:
                    found = function(key)
                    if (second_use and len(tables[0]) >= first_use_room
                            and key not in seen[0] and key not in seen[1]):
                        remember(seen, key, None, maxsize)
                        return found
                remember(tables, key, found, maxsize)
            return found

        lookup.__doc__ = function.__doc__
        lookup.__name__ = function.__name__
        lookup.__wrapped__ = function   # type: ignore[attr-defined]
        lookup.tables = tables          # type: ignore[attr-defined]  # for lookups without a call
        return lookup
    return wrap


def remember(tables: list[dict[Any, Any]], key: Any, value: Any, maxsize: int) -> None:
    """Put `key` in the recent table of a two-generation pair, turning a full one into the older."""
    if len(tables[0]) >= maxsize:
        tables[1] = tables[0]
        tables[0] = {}
    tables[0][key] = value


class WeighedMemo:
    """Two generations of results bounded by the total weight of what each holds (e.g. characters).

    For results that differ widely in size, such as parsed files: the recent generation takes
    results until their weights add up to `budget`, then becomes the older one. A result
    heavier than the whole budget is not kept at all.
    """

    __slots__ = ("tables", "weight", "budget")

    def __init__(self, budget: int) -> None:
        self.tables: list[dict[Any, Any]] = [{}, {}]   # recent, older
        self.weight = 0                                # of the recent generation
        self.budget = budget

    def get(self, key: Any) -> Any:
        """The result kept for `key`, or None; one found in the older generation moves up."""
        found = self.tables[0].get(key)
        if found is None:
            found = self.tables[1].get(key)
            if found is not None:
                self.put(key, found[0], found[1])
                return found[0]
            return None
        return found[0]

    def put(self, key: Any, value: Any, weight: int) -> None:
        if weight > self.budget:
            return
        if self.weight + weight > self.budget:
            self.tables[1] = self.tables[0]
            self.tables[0] = {}
            self.weight = 0
        self.tables[0][key] = (value, weight)
        self.weight += weight
