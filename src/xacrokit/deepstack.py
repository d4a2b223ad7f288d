"""Where an expansion runs: in its caller's thread, or on a thread with a big stack.

Deeply recursive macros and long chains of lazy properties recurse in Python and, through
`eval`, in C; an ordinary thread's stack would overflow long before our own limits apply. So
such an expansion runs on a thread with a 512 MB stack (address space: pages are used as the
recursion needs them) under a high recursion limit (run_deep).

Handing a run to another thread costs, though: the switches there and back, and the other
core's cold caches, make a small robot's expansion 20-30% slower. So an expansion is first
tried in its caller's thread, under the caller's own recursion limit (run_here_begin); if that
fails in any way, api does it again on a big stack, and only that run counts.

Python's recursion limit is one setting for all threads: while a deep run has it raised, no
run starts in a caller's thread, and a deep run waits for those running to end.

One big-stack thread is kept, waiting, for the next deep run. It is let go once it has touched
more than KEEP_PAGES pages of memory (a deep run's stack pages would stay resident while it
waits), and forgotten in a forked child (threads do not survive fork). Concurrent deep runs
each get a thread: the kept one, or a new one that ends with its run. Without a per-thread
page-fault count (not Linux), none is kept.
"""

from __future__ import annotations

import gc
import os
import sys
import _thread   # not threading: its import is a measurable part of start-up
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Any, Callable

STACK_BYTES = 512 * 1024 * 1024   # address space only; pages are used as deep recursion needs them
RECURSION_LIMIT = 2_000_000
KEEP_PAGES = 2048   # a thread that has faulted in more pages (8 MB) is not kept


class _ThreadState(_thread._local):
    """Per thread: whether it is a big-stack thread (`active`), or in a run in its caller's
    thread (`here`). The class defaults answer for a thread that never set them, so reading
    one does not raise (and format) an AttributeError on every run."""
    active = False
    here = False


_deep = _ThreadState()


class _Shared:
    """The process-wide settings expansions change, and the kept thread (the only shared state
    we keep). The garbage collector is paused while any expansion runs; the recursion limit is
    raised while a deep run (on a big stack) runs, and then no expansion runs in its caller's
    thread (see run_here_begin): a raised limit would let that thread's smaller stack overflow."""

    def __init__(self) -> None:
        self.lock = _thread.allocate_lock()
        self.running = 0           # expansions running, of either kind: gc is paused
        self.gc_was_on = False
        self.deep = 0              # deep runs running: the limit is raised
        self.deep_waiting = 0      # deep runs waiting for runs in callers' threads to end
        self.saved_limit = 0       # the recursion limit to put back
        self.here = 0              # runs in their callers' threads
        self.here_done = _thread.allocate_lock()   # held while `here` > 0
        self.kept: _Worker | None = None   # the kept thread, waiting


_SHARED = _Shared()


def _forget_threads_after_fork() -> None:
    """A forked child has only the forking thread: the kept one is gone, a lock another
    thread held at the fork would never be released, and the settings runs in other threads
    had changed are put back. (A run going on in the forking thread ends on the old state.)"""
    global _SHARED
    old = _SHARED
    if old.deep:
        sys.setrecursionlimit(old.saved_limit)
    if old.running and old.gc_was_on:
        gc.enable()
    _SHARED = _Shared()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_threads_after_fork)


def _faults() -> int | None:
    """Pages this thread has faulted in so far, or None where that is not known."""
    try:
        import resource
        return resource.getrusage(resource.RUSAGE_THREAD).ru_minflt   # type: ignore[attr-defined]
    except (ImportError, AttributeError, OSError, ValueError):
        return None


class _Worker:
    """A big-stack thread running one expansion at a time; `wake` starts the next `job`."""

    __slots__ = ("wake", "job", "start_faults", "ident")

    def __init__(self) -> None:
        self.wake = _thread.allocate_lock()
        self.wake.acquire()
        self.job: Any = None
        self.start_faults: int | None = None
        self.ident = 0


def _serve(worker: _Worker) -> None:
    """The thread's loop: run each job, then wait to be woken again, or end."""
    _deep.active = True
    worker.ident = _thread.get_ident()
    worker.start_faults = _faults()
    while True:
        worker.wake.acquire()
        job, worker.job = worker.job, None
        if job is None:
            return
        function, args, outcome, done = job
        del job
        try:
            outcome["value"] = function(*args)
        except BaseException as exc:   # handed to the calling thread
            outcome["error"] = exc
        # nothing of the run may stay referenced here while the thread waits
        del function, args, outcome
        keep = _may_keep(worker)
        if keep:
            shared = _SHARED
            with shared.lock:
                keep = shared.kept is None
                if keep:
                    shared.kept = worker
        done.release()
        del done
        if not keep:
            return


def _may_keep(worker: _Worker) -> bool:
    faults = _faults()
    return (faults is not None and worker.start_faults is not None
            and faults - worker.start_faults <= KEEP_PAGES)


def run_deep(function: Callable[..., Any], *args: Any) -> Any:
    """Run `function` where deep recursion is safe: a thread with a big stack and a high limit
    (inline when already on one, or inside a run in the caller's thread, which stays there)."""
    if _deep.active or _deep.here:
        return function(*args)
    outcome: dict[str, Any] = {}
    done = _thread.allocate_lock()
    done.acquire()
    shared = _raise_limits()
    try:
        with shared.lock:
            worker, shared.kept = shared.kept, None
        if worker is None:
            worker = _Worker()
            previous = _thread.stack_size()
            _thread.stack_size(STACK_BYTES)
            try:
                _thread.start_new_thread(_serve, (worker,))
            finally:
                _thread.stack_size(previous)
        worker.job = (function, args, outcome, done)
        worker.wake.release()
        done.acquire()
    finally:
        _restore_limits(shared)
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def kept_thread() -> int | None:
    """The identity of the thread kept for the next expansion, if any (for tests and reports)."""
    shared = _SHARED
    with shared.lock:
        return shared.kept.ident if shared.kept is not None else None


def _raise_limits() -> _Shared:
    """Enter a deep run: once no run is going on in a caller's thread, raise the limit."""
    shared = _SHARED
    waiting = False
    while True:
        with shared.lock:
            if shared.here == 0:
                if waiting:
                    shared.deep_waiting -= 1
                if shared.deep == 0:
                    shared.saved_limit = sys.getrecursionlimit()
                    sys.setrecursionlimit(max(RECURSION_LIMIT, shared.saved_limit))
                shared.deep += 1
                _pause_gc(shared)
                return shared
            if not waiting:
                shared.deep_waiting += 1   # no new run starts in a caller's thread meanwhile
                waiting = True
        shared.here_done.acquire()   # until the runs in callers' threads have ended
        shared.here_done.release()


def _restore_limits(shared: _Shared) -> None:
    with shared.lock:
        shared.deep -= 1
        if shared.deep == 0:
            sys.setrecursionlimit(shared.saved_limit)
        _resume_gc(shared)


def _pause_gc(shared: _Shared) -> None:
    # The cyclic garbage collector is paused while expansions run: an expansion allocates many
    # small objects that stay alive, and each full collection walks them all again (the cost
    # grows with the square of the document). Reference counting still frees everything that
    # is not a cycle. (Called with shared.lock held.)
    if shared.running == 0:
        shared.gc_was_on = gc.isenabled()
        gc.disable()
    shared.running += 1


def _resume_gc(shared: _Shared) -> None:
    shared.running -= 1
    if shared.running == 0 and shared.gc_was_on:
        gc.enable()


def pause_gc() -> _Shared:
    """Pause the cyclic collector around more than an expansion (api: a run whose text alone is
    wanted, until its objects are freed); hand the result to resume_gc."""
    shared = _SHARED
    with shared.lock:
        _pause_gc(shared)
    return shared


def resume_gc(shared: _Shared) -> None:
    with shared.lock:
        _resume_gc(shared)


# -- runs in the caller's thread --------------------------------------------------------------
#
# Handing a run to another thread costs more than its stack: the two switches and the other
# core's cold caches make a small robot's expansion 20-30% slower. So api tries an expansion in
# its caller's thread first, under the caller's own recursion limit (which Python holds safe
# for that thread's stack), when that limit is an ordinary one; a run that fails in any way is
# done again on a big stack, and only that run's outcome counts (see api._expand).

HERE_LIMIT = 1000 * 4   # a caller's recursion limit above this may not be safe for C recursion


def run_here_begin() -> _Shared | None:
    """If a run may start in the caller's thread now, the state to hand to run_here_end."""
    shared = _SHARED
    if _deep.active or sys.getrecursionlimit() > HERE_LIMIT:
        return None
    with shared.lock:
        if shared.deep or shared.deep_waiting:
            return None   # the limit is raised, or about to be: this thread's stack is smaller
        if shared.here == 0:
            shared.here_done.acquire()   # free: it is only held while `here` > 0
        shared.here += 1
        _pause_gc(shared)
    _deep.here = True
    return shared


def run_here_end(shared: _Shared) -> None:
    _deep.here = False
    with shared.lock:
        shared.here -= 1
        if shared.here == 0:
            shared.here_done.release()
        _resume_gc(shared)


def running_here() -> bool:
    """Whether this thread is in a run in its caller's thread (a nested run stays in it)."""
    return _deep.here
