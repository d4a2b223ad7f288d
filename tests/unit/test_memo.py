"""The two-generation memo: results are reused, recently used ones survive, memory is bounded."""

from __future__ import annotations

from xacrokit.memo import WeighedMemo, memoised, remember


def counting(maxsize: int, second_use: bool = False):
    calls: list[int] = []

    @memoised(maxsize, second_use)
    def square(n: int) -> int:
        calls.append(n)
        return n * n

    return square, calls


def test_a_result_is_computed_once() -> None:
    square, calls = counting(4)
    assert [square(3), square(3), square(2), square(3)] == [9, 9, 4, 9]
    assert calls == [3, 2]


def test_at_most_two_generations_are_held() -> None:
    """After many distinct keys the first ones are gone (computed again), the last ones kept."""
    square, calls = counting(4)
    for n in range(20):
        square(n)
    calls.clear()
    square(19)   # in the recent generation
    square(12)   # in the older one
    assert calls == []
    square(0)    # long gone
    assert calls == [0]


def test_a_result_used_from_the_older_generation_stays() -> None:
    square, calls = counting(2)
    square(1)
    square(2)
    square(3)          # {1, 2} becomes the older generation
    square(1)          # found there, and moved to the recent one
    square(4)
    square(5)          # {3, 1} older now; 2 is gone
    calls.clear()
    square(1)
    square(2)
    assert calls == [2]


def test_remember_turns_a_full_table_into_the_older() -> None:
    tables: list[dict] = [{"a": 1, "b": 2}, {"old": 0}]
    remember(tables, "c", 3, 2)
    assert tables == [{"c": 3}, {"a": 1, "b": 2}]
    remember(tables, "d", 4, 2)
    assert tables == [{"c": 3, "d": 4}, {"a": 1, "b": 2}]


def test_with_second_use_a_result_is_kept_from_its_second_use() -> None:
    square, calls = counting(4, second_use=True)
    assert [square(3), square(3), square(3), square(3)] == [9, 9, 9, 9]
    assert calls == [3, 3]


def test_with_second_use_one_off_keys_leave_no_results() -> None:
    """A stream of distinct keys is computed once each and nothing is kept for them."""
    square, calls = counting(4, second_use=True)
    for n in range(20):
        square(n)
    assert calls == list(range(20))
    calls.clear()
    square(19)   # met once before: computed again, kept now
    square(19)
    assert calls == [19]


def test_weighed_memo_returns_what_it_was_given() -> None:
    table = WeighedMemo(100)
    table.put("a", "tree a", 10)
    assert table.get("a") == "tree a"
    assert table.get("b") is None


def test_weighed_memo_turns_a_full_generation_into_the_older_one() -> None:
    """Weights add up to the budget; then the recent generation becomes the older one."""
    table = WeighedMemo(100)
    for key in "abcd":
        table.put(key, key.upper(), 25)   # exactly fills the recent generation
    table.put("e", "E", 25)               # the first four are now the older generation
    assert [table.get(k) for k in "abcde"] == ["A", "B", "C", "D", "E"]
    for key in "fghijk":
        table.put(key, key.upper(), 25)
    # a, b, c, d and e moved up when read; later puts pushed everything but the newest out
    assert table.get("a") is None
    assert table.get("k") == "K"


def test_weighed_memo_keeps_a_result_read_from_the_older_generation() -> None:
    table = WeighedMemo(100)
    for key in ("old", "x", "p", "q"):
        table.put(key, key, 25)
    table.put("y", "y", 25)        # old, x, p and q are the older generation
    assert table.get("old") == "old"   # moves to the recent one (y, old)
    for key in ("r", "s", "t"):
        table.put(key, key, 25)    # (y, old) is full at r: it becomes the older generation
    assert table.get("old") == "old"
    assert table.get("x") is None


def test_weighed_memo_does_not_keep_a_result_heavier_than_the_budget() -> None:
    table = WeighedMemo(100)
    table.put("small", 1, 25)
    table.put("whole", 2, 100)   # fills a generation of its own
    table.put("big", 3, 101)
    assert table.get("big") is None
    assert table.get("whole") == 2 and table.get("small") == 1


def test_with_second_use_an_empty_memo_keeps_results_at_their_first_use() -> None:
    """Below maxsize / 32 results in the recent generation, nothing is made twice."""
    square, calls = counting(64, second_use=True)   # room for 2 results at their first use
    for n in (1, 2, 3, 1, 2, 3, 3):
        square(n)
    assert calls == [1, 2, 3, 3]   # 3 came when the room was taken: kept from its second use
