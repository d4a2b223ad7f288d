"""Unit tests for xacrokit.deepstack and how api uses it: where an expansion runs (the caller's
thread first, a big-stack thread when that fails or is not safe), the kept thread, the
process-wide settings, warnings and records of a run that is done again, fork and threads."""

from __future__ import annotations

import gc
import os
import sys
import _thread
import threading
from typing import Any

import pytest

from xacrokit import api, deepstack
from xacrokit.api import expand_string, process_string
from xacrokit.cache import Record
from xacrokit.errors import XacroError

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def robot(body: str) -> str:
    return f"<robot {NS}>{body}</robot>"


def deep_chain(levels: int) -> str:
    """A lazy property chain `levels` deep, resolved by recursion far beyond an ordinary
    recursion limit: each expression starts with a constant, so it has no leading name for
    symbols.Scope._resolve_chain to go by."""
    chain = "".join(f'<xacro:property name="p{i}" value="${{1 + p{i - 1}}}"/>' for i in range(1, levels + 1))
    return f'<xacro:property name="p0" value="0"/>{chain}<a v="${{p{levels}}}"/>'


@pytest.fixture()
def threads_used(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """The thread each expansion's walk ran in."""
    seen: list[int] = []
    expand = api.Expander.expand_document

    def recording(self: Any, document: Any) -> Any:
        seen.append(_thread.get_ident())
        return expand(self, document)
    monkeypatch.setattr(api.Expander, "expand_document", recording)
    return seen


def test_an_ordinary_run_stays_in_the_callers_thread(threads_used: list[int]) -> None:
    assert process_string(robot("<a/>")).endswith("<robot>\n  <a/>\n</robot>\n")
    assert threads_used == [_thread.get_ident()]


def test_a_run_in_its_callers_thread_is_seen_in_that_thread_only() -> None:
    """Each thread has its own state: another thread, which never ran anything, is not in a run
    while this one is, and this one is not once its run has ended."""
    seen: dict[str, bool] = {}

    def other() -> None:
        seen["other"] = deepstack.running_here()

    here = deepstack.run_here_begin()
    assert here is not None
    try:
        seen["this"] = deepstack.running_here()
        thread = threading.Thread(target=other)
        thread.start()
        thread.join()
    finally:
        deepstack.run_here_end(here)
    assert seen == {"this": True, "other": False}
    assert not deepstack.running_here()


def test_a_deep_run_is_done_again_on_a_big_stack(threads_used: list[int]) -> None:
    limit = sys.getrecursionlimit()
    assert '<a v="3000"/>' in process_string(robot(deep_chain(3000)))
    assert threads_used[0] == _thread.get_ident() and threads_used[1] != _thread.get_ident()
    assert len(threads_used) == 2
    assert sys.getrecursionlimit() == limit and gc.isenabled()


def test_a_chain_of_leading_names_needs_no_big_stack(threads_used: list[int]) -> None:
    """A chain whose every property starts by using the next one (`${p1 + 1}`) is resolved
    from its far end, without recursion (symbols.Scope._resolve_chain): however long, its run
    is done once, on the caller's own stack."""
    chain = "".join(f'<xacro:property name="p{i}" value="${{p{i - 1} + 1}}"/>' for i in range(1, 20001))
    text = robot(f'<xacro:property name="p0" value="0"/>{chain}<a v="${{p20000}}"/>')
    assert '<a v="20000"/>' in process_string(text)
    assert threads_used == [_thread.get_ident()]


def test_a_high_recursion_limit_goes_to_the_big_stack_at_once(threads_used: list[int]) -> None:
    """Above HERE_LIMIT the caller's stack may not hold what the limit allows in C."""
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(deepstack.HERE_LIMIT + 1)
    try:
        process_string(robot("<a/>"))
    finally:
        sys.setrecursionlimit(limit)
    assert threads_used and threads_used[0] != _thread.get_ident()


def test_an_observed_run_goes_to_the_big_stack_at_once(threads_used: list[int], tmp_path: Any) -> None:
    """An observer (lint's) would see a run done again twice: such runs start on the big stack."""
    from xacrokit.lint import lint_file
    (tmp_path / "r.xacro").write_text(robot('<xacro:property name="unused" value="1"/><a/>'))
    lint_file(str(tmp_path / "r.xacro"))
    assert threads_used and all(ident != _thread.get_ident() for ident in threads_used)


def test_warnings_of_a_run_done_again_are_reported_once_in_order() -> None:
    text = robot('<a v="${range(1)}"/>' + deep_chain(3000) + '<b v="${sorted([1])}"/>')
    seen: list[str] = []
    result = expand_string(text, on_warning=lambda d: seen.append(d.message))
    assert seen == ["Using range() directly is deprecated. Use python.range() instead.",
                    "Using sorted() directly is deprecated. Use python.sorted() instead."]
    assert [d.message for d in result.diagnostics] == seen


def test_warnings_of_a_run_in_the_callers_thread_are_reported_after_it() -> None:
    seen: list[str] = []
    result = expand_string(robot('<a v="${range(1)}"/>'), on_warning=lambda d: seen.append(d.message))
    assert seen == [d.message for d in result.diagnostics] and len(seen) == 1


def test_an_error_is_the_big_stack_runs_and_reported_once() -> None:
    seen: list[str] = []
    with pytest.raises(XacroError) as info:
        expand_string(robot('<a v="${range(1)}"/><b v="${nope}"/>'),
                      on_warning=lambda d: seen.append(d.message))
    assert "name 'nope' is not defined" in info.value.message
    assert len(seen) == 1   # the warning before the error, from the run that counts


def test_a_record_holds_only_the_run_that_counts(tmp_path: Any) -> None:
    part = tmp_path / "part.xacro"
    part.write_text(robot("<p/>"))
    top = tmp_path / "top.xacro"
    top.write_text(robot(f'<xacro:include filename="part.xacro"/>{deep_chain(3000)}'))
    record = Record()
    api.expand_file(str(top), record=record)
    assert set(record.files) == {str(top), str(part)}
    state = record.state()
    record.files["stale"], record.packages["p"] = "x", "/p"
    record.rewind(state)
    assert set(record.files) == {str(top), str(part)} and record.packages == {}


def _mark_thread() -> None:
    deepstack._deep.marked = True


def _thread_is_marked() -> bool:
    """Whether this is the thread _mark_thread ran in (thread identities can be reused)."""
    return getattr(deepstack._deep, "marked", False)


def test_a_thread_is_kept_for_the_next_deep_run() -> None:
    first = deepstack.run_deep(lambda: (_mark_thread(), _thread.get_ident())[1])
    assert deepstack.kept_thread() == first
    assert deepstack.run_deep(_thread_is_marked)


def test_a_thread_that_touched_much_memory_is_not_kept() -> None:
    if deepstack._faults() is None:
        pytest.skip("no per-thread page-fault count here")
    deepstack.run_deep(lambda: (_mark_thread(), len(b"x" * (64 << 20))))
    assert deepstack.kept_thread() is None
    assert not deepstack.run_deep(_thread_is_marked)


def test_errors_of_a_deep_run_reach_the_caller() -> None:
    def fails() -> None:
        raise KeyError("inside")
    with pytest.raises(KeyError, match="inside"):
        deepstack.run_deep(fails)
    assert deepstack.run_deep(lambda: 7) == 7


def test_a_forked_child_expands_and_deep_runs() -> None:
    if not hasattr(os, "fork"):
        pytest.skip("no fork here")
    deepstack.run_deep(lambda: None)   # a kept thread in the parent, which the child lacks
    pid = os.fork()
    if pid == 0:   # the child: exit at once, whatever happens
        try:
            ok = ('<a v="3000"/>' in process_string(robot(deep_chain(3000)))
                  and deepstack.run_deep(lambda: 5) == 5)
        except BaseException:
            ok = False
        os._exit(0 if ok else 1)
    _, status = os.waitpid(pid, 0)
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0


def test_concurrent_runs_of_both_kinds_are_right_and_put_the_settings_back() -> None:
    limit, outcomes = sys.getrecursionlimit(), []

    def work(text: str, expected: str) -> None:
        for _ in range(4):
            outcomes.append(expected in process_string(text))
    workers = [threading.Thread(target=work, args=(robot(deep_chain(2000)), '<a v="2000"/>')),
               threading.Thread(target=work, args=(robot("<b/>" * 50), "<b/>")),
               threading.Thread(target=work, args=(robot("<c/>"), "<c/>"))]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    assert outcomes == [True] * 12
    assert sys.getrecursionlimit() == limit and gc.isenabled()
    assert deepstack._SHARED.running == deepstack._SHARED.deep == deepstack._SHARED.here == 0


def test_a_forked_child_gets_the_settings_of_other_threads_runs_back() -> None:
    """Forked while a deep run went on in another thread (faked here), the child has the
    recursion limit and the collector as they were before that run."""
    if not hasattr(os, "fork"):
        pytest.skip("no fork here")
    shared, limit = deepstack._SHARED, sys.getrecursionlimit()
    shared.deep, shared.saved_limit, shared.running, shared.gc_was_on = 1, limit, 1, True
    sys.setrecursionlimit(limit * 10)
    gc.disable()
    try:
        pid = os.fork()
        if pid == 0:
            os._exit(0 if sys.getrecursionlimit() == limit and gc.isenabled()
                     and deepstack._SHARED.deep == 0 else 1)
        _, status = os.waitpid(pid, 0)
    finally:
        shared.deep = shared.running = 0
        sys.setrecursionlimit(limit)
        gc.enable()
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0


def test_a_macro_recursing_thousands_deep_expands() -> None:
    """xacro 2.1.1 fails at Python's recursion limit (~250 macro levels); we go on (README,
    deliberate differences) up to --max-macro-depth."""
    body = ('<xacro:macro name="down" params="n"><xacro:if value="${n}"><d n="${n}"/>'
            '<xacro:down n="${n - 1}"/></xacro:if></xacro:macro><xacro:down n="3000"/>')
    text = process_string(robot(body))
    assert text.count("<d ") == 3000 and '<d n="1"/>' in text
