"""Budgets of the hypotheses checks: expression-size limits and time limits for every slow sympy step.

The checks of :mod:`.laws` and :mod:`.model` call sympy's ``simplify``, ``expand``, ``limit``,
``solveset`` and ``minimum``, each of which can run for minutes (or grow memory without end) on a law
such as exp(exp(exp(exp(v)))) or a long trigonometric sum. Every such call goes through
:func:`sympy_call`, which

1. refuses an expression larger than MAX_SYMPY_NODES nodes before any work (size first: the cheap test);
2. runs the call under a wall-clock budget of SYMPY_SECONDS (SIGALRM, on the main thread only; on
   another thread only the size limit applies);

and raises :class:`BudgetSpent` when either limit is hit, so that the caller falls back to the
certified interval method or reports ``undetermined`` with the reason. The interval branch and bound
gets a deadline instead (:class:`Deadline`), which it honours between boxes.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, hyp:stiffbody (how much work deciding them may take).
"""

from __future__ import annotations

import gc
import math
import signal
import threading
import time
from collections.abc import Callable
from typing import TypeVar

import sympy as sp

#: largest expression (nodes of the tree) handed to simplify/limit/solveset: the library's laws have
#: < 60 nodes and their derivatives < 150; a sum of 40 trigonometric terms has ~600, where sympy's
#: limit alone takes minutes
MAX_SYMPY_NODES = 300
#: wall-clock budget of one sympy decision: the decisions the paper's models need take < 0.3 s
#: (measured: the slowest, a limit of d/dv of the Stribeck law, 0.25 s); past 2 s sympy is searching
SYMPY_SECONDS = 2.0
#: wall-clock budget of all the checks of one friction law (sympy and branch and bound): the
#: library's laws need 0.1-3 s; a law still unresolved after this gets `undetermined`
LAW_SECONDS = 12.0
#: distinct friction laws checked per model, at most: each costs up to LAW_SECONDS; laws past this are
#: `undetermined` ("not checked"), unless an earlier law already fails the hypothesis
MAX_DISTINCT_LAWS = 24

R = TypeVar("R")


class BudgetSpent(Exception):
    """A size or time budget of a symbolic step was exceeded (``reason`` says which)."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


def node_count(expr: sp.Basic, cap: int = MAX_SYMPY_NODES + 1) -> int:
    """Nodes of ``expr``'s tree, counting stops at ``cap`` (so the test is O(cap), not O(size))."""
    count = 0
    for _ in sp.preorder_traversal(expr):
        count += 1
        if count >= cap:
            break
    return count


def small_enough(expr: sp.Basic, limit: int = MAX_SYMPY_NODES) -> bool:
    """True when ``expr`` has at most ``limit`` nodes."""
    return node_count(expr, limit + 1) <= limit


class _Alarm(BaseException):
    """Raised by the SIGALRM handler; a BaseException so that sympy's broad ``except Exception`` does
    not swallow it half-way through a computation."""


def _time_limited(fn: Callable[[], R], seconds: float) -> R:
    """fn() under a SIGALRM budget of ``seconds``; cooperates with an outer timer (re-armed after)."""
    if threading.current_thread() is not threading.main_thread() or seconds <= 0 or not math.isfinite(seconds):
        return fn()
    outer_left, _ = signal.getitimer(signal.ITIMER_REAL)
    if outer_left and outer_left <= seconds:
        return fn()  # an outer timer fires first anyway: leave it in charge
    def on_alarm(signum, frame):  # noqa: ARG001 - the signal API
        # an exception raised inside a gc callback or a finaliser is ignored (and reported as
        # "unraisable"): there, try again a millisecond later instead
        callbacks = {getattr(cb, "__code__", None) for cb in gc.callbacks}
        f = frame
        while f is not None:
            if f.f_code in callbacks or f.f_code.co_name in ("__del__", "_remove"):
                signal.setitimer(signal.ITIMER_REAL, 1e-3)
                return
            f = f.f_back
        raise _Alarm()

    old = signal.signal(signal.SIGALRM, on_alarm)
    start = time.monotonic()
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return fn()
    except _Alarm:
        raise BudgetSpent(f"the {seconds:g} s budget of a sympy step was spent") from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        if outer_left:
            signal.setitimer(signal.ITIMER_REAL, max(outer_left - (time.monotonic() - start), 1e-6))


def sympy_call(fn: Callable[..., R], *args, seconds: float = SYMPY_SECONDS, size_of: sp.Basic | None = None,
               deadline: Deadline | None = None, **kwargs) -> R:
    """``fn(*args, **kwargs)`` for a slow sympy function, within the size and time budgets.

    ``size_of`` is the expression whose size decides (default: the first argument); ``deadline`` (a
    law's remaining time) shortens the time budget. Raises BudgetSpent.
    """
    expr = args[0] if size_of is None else size_of
    if isinstance(expr, sp.Basic) and not small_enough(expr):
        raise BudgetSpent(f"the expression has more than {MAX_SYMPY_NODES} nodes (the limit for sympy's "
                          f"{getattr(fn, '__name__', 'step')})")
    if deadline is not None:
        left = deadline.left()
        if left <= 0:
            raise BudgetSpent(deadline.spent_text())
        seconds = min(seconds, left)
    return _time_limited(lambda: fn(*args, **kwargs), seconds)


class Deadline:
    """A wall-clock budget of ``seconds`` from creation, for the work on one law (or one model)."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds = seconds
        self.what = what
        self.end = time.monotonic() + seconds

    def left(self) -> float:
        return self.end - time.monotonic()

    def spent(self) -> bool:
        return self.left() <= 0

    def spent_text(self) -> str:
        return f"the {self.seconds:g} s budget of {self.what} was spent"
