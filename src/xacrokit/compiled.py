"""What compiling an expression gives: Compiled code, ExpressionError, and the helpers' names."""

from __future__ import annotations

TYPE_CHECKING = False
if TYPE_CHECKING:
    import types
    from collections.abc import Callable
    from typing import Any

# Python's keywords (keyword.kwlist of 3.11; a test checks them against the running Python's):
# importing `keyword` is a noticeable part of a command's start-up
KEYWORDS = frozenset((
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class",
    "continue", "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if",
    "import", "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try",
    "while", "with", "yield"))

# The choke-point functions every guarded expression receives as positional arguments, in this
# order (sandbox.Policy passes its functions in the same order): the general compiler names them
# as the lambda's parameters, the quick one's code and runners take them as one tuple (quick.py).
HELPERS = ("_xk_attr", "_xk_call", "_xk_binop", "_xk_store", "_xk_tick", "_xk_format",
           "_xk_compare", "_xk_join", "_xk_unpacked")


class ExpressionError(Exception):
    """An expression that cannot be compiled: bad syntax or a construct the sandbox refuses."""

    def __init__(self, message: str, offset: int | None = None, length: int | None = None,
                 hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset      # 0-based offset inside the expression text as written
        self.length = length
        self.hint = hint


# An expression the quick compiler read is run from its tree (quick.runner) until it is used
# this many times in one run, or again in a later run of the process, and then compiled: Python's
# compiler costs as much as 30-50 evaluations, most expressions of a command's single run are
# evaluated once or twice, and a process that expands again wants Python's code from then on.
INTERPRETED_USES = 32


class Compiled:
    """A checked expression: plain code, a lambda taking the choke-point functions (`guarded`),
    a lone name, or a tree run directly until it is used often (`run`, `make`)."""

    __slots__ = ("source", "code", "guarded", "stores", "name", "run", "make", "uses", "first_run",
                 "warnings")

    def __init__(self, source: str, code: types.CodeType | None, guarded: bool, stores: bool = False,
                 name: str | None = None, run: Callable[[Any, tuple], Any] | None = None,
                 make: Callable[[], types.CodeType | None] | None = None,
                 warnings: tuple[str, ...] = ()) -> None:
        self.source = source
        self.code = code
        self.guarded = guarded
        self.stores = stores   # uses `name := value`, which defines a property (as in xacro)
        # a lone name (the most common expression) is looked up, not run: no code object
        self.name = name
        # without code yet: `run(scope, helpers)` does what the code would; `make()` makes the
        # code (None if it cannot) once the expression is hot (see INTERPRETED_USES)
        self.run = run
        self.make = make
        self.uses = 0
        self.first_run: object = None   # the token of the run that ran it first (sandbox.Policy)
        # what Python's compiler warned about it (`1 is 1`), reported by each run that uses it
        # at the expression's place (Context.expression_warnings), never printed by Python
        self.warnings = warnings

    def materialize(self) -> types.CodeType | None:
        """The code, made now if it is not yet (None for a lone name, or code Python refused)."""
        make = self.make
        if self.code is None and make is not None:
            self.make = None
            self.code = make()
            if self.code is not None:
                self.run = None   # its closures are a third of what a compiled expression holds
        return self.code
