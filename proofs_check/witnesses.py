"""Witnesses: the arguments of exact verdicts, kept as plain data so that a second engine can check them.

A symbolic check decides with sympy; each exact step it relies on (an expression it found identically 0,
a point where a refuted formula is nonzero) is *recorded* here as a :class:`Witness` while the check runs.
The registry's runner opens a :func:`recording` around each check and stores what was recorded with the
check's result; ``verify`` writes them to ``reports/witnesses/<claim>.json`` and
:mod:`proofs_check.recheck` verifies them again with python-flint, without sympy.

A witness is data only: expressions are strings in the model files' safe syntax (numbers, names, ``+ - *
/ **``, calls of named functions), never code. This module is the bottom layer: it imports no sympy, so
that the re-checker shares nothing with the engine it checks but these types.

Kinds (``Witness.kind``):

- ``identity``: ``expr`` is identically 0 as a rational function of its names and of ``cos``, ``sin``,
  ``sqrt``, ``exp``, ``log`` of expressions (``sin^2 + cos^2 = 1`` and ``sqrt(u)^2 = u`` are the only
  relations used); ``positive`` lists the names assumed positive. Generic functions of the paper (F_i(t,
  v_i), L_i(t), their derivatives) are replaced by names before export; ``atoms`` says which name is which.
- ``counterexample``: ``expr`` at the exact ``point`` (name -> rational) has the value ``value``, which is
  not 0: a refuted printed formula.
- ``sign``: the exact real constant ``expr`` (no unknowns) has the sign ``sign`` (-1, 0 or 1).
- ``integer-identity``: as ``identity``, for every integer value of the names in ``integer`` (sin(2 pi h +
  pi/2) = 1): also sin(pi N) = 0, cos(pi N)^2 = 1 (N a product of integer names) and cos, sin at pi, pi/2.
- ``limit``: ``expr``, rational in ``variable``, tends to ``value`` (oo or -oo) as ``variable`` -> +oo.
- ``matrix-identity``: ``expr`` is 0 as a non-commutative polynomial in matrix names with the stated facts
  (``symmetric`` names X with X^T = X; ``annihilates`` pairs (X, Y) with X Y = 0; ``commutes`` pairs (X, W)
  with X W = W X, W a product: a hypothesis, such as A_sh commuting with P P^T).
- ``sine-zero``: sin(``angle``) = 0, the angle pi times an integer polynomial in the names ``integer``.
"""

from __future__ import annotations

import contextlib
import contextvars
import functools
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

#: the kinds of witness the engine writes (the re-checker lists any other kind as "not rechecked")
KINDS = ("identity", "counterexample", "matrix-identity", "sign", "sine-zero", "integer-identity", "limit",
         "text-reading")

#: at most this many characters of expression per witness: a larger one is counted as omitted (a zero test
#: on a 12-block chain with symbolic stiffness can print to megabytes; the smaller n of the same loop and the
#: general-n argument are kept)
MAX_WITNESS_CHARS = 20_000

#: at most this many characters of witnesses per check (the committed reports stay small)
MAX_CHECK_CHARS = 400_000

#: at most this many witnesses per check
MAX_CHECK_WITNESSES = 400


@dataclass(frozen=True)
class Witness:
    """One exact step of a check's argument, as data (see the module's kinds)."""

    kind: str
    data: Mapping[str, Any]

    def size(self) -> int:
        """Characters of expression text (what the caps count)."""
        return sum(len(v) for v in self.data.values() if isinstance(v, str))

    def as_json(self) -> dict[str, Any]:
        return {"kind": self.kind, **dict(self.data)}


@dataclass
class Log:
    """What one check recorded: its witnesses, and how many were omitted by the caps (with why)."""

    witnesses: list[Witness] = field(default_factory=list)
    omitted: int = 0
    chars: int = 0
    seen: set[str] = field(default_factory=set)

    def add(self, witness: Witness) -> None:
        key = repr(sorted(witness.as_json().items(), key=lambda kv: kv[0]))
        if key in self.seen:
            return
        size = witness.size()
        if (size > MAX_WITNESS_CHARS or self.chars + size > MAX_CHECK_CHARS
                or len(self.witnesses) >= MAX_CHECK_WITNESSES):
            self.omitted += 1
            return
        self.seen.add(key)
        self.chars += size
        self.witnesses.append(witness)


_CURRENT: contextvars.ContextVar[Log | None] = contextvars.ContextVar("witness_log", default=None)


@contextlib.contextmanager
def recording() -> Iterator[Log]:
    """Record the witnesses of the code run inside (one check); nested recordings each get their own."""
    log = Log()
    token = _CURRENT.set(log)
    try:
        yield log
    finally:
        _CURRENT.reset(token)


def active() -> bool:
    """Is a recording open (so that exporting a witness is worth its cost)?"""
    return _CURRENT.get() is not None


def record(witness: Witness) -> None:
    """Add ``witness`` to the open recording, if any (outside a check, nothing is kept)."""
    log = _CURRENT.get()
    if log is not None:
        log.add(witness)


@contextlib.contextmanager
def suspended() -> Iterator[None]:
    """Record nothing inside: zero tests that are searches, not steps of the argument (e.g. trying which of
    several forms a judged formula has)."""
    token = _CURRENT.set(None)
    try:
        yield
    finally:
        _CURRENT.reset(token)


def cached(maxsize: int | None = None) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """``functools.lru_cache`` for a function whose exact steps are witnesses: the witnesses its first call
    recorded are recorded again at every call, so that a check's witnesses do not depend on which check
    (or process) happened to call the cached function first. ``cache_clear`` as lru_cache's."""
    def decorate(fn: Callable[..., Any]) -> Callable[..., Any]:
        @functools.lru_cache(maxsize=maxsize)
        def computed(*args: Any, **kwargs: Any) -> tuple[Any, tuple[Witness, ...], int]:
            with recording() as log:
                value = fn(*args, **kwargs)
            return value, tuple(log.witnesses), log.omitted

        @functools.wraps(fn)
        def call(*args: Any, **kwargs: Any) -> Any:
            value, kept, omitted = computed(*args, **kwargs)
            log = _CURRENT.get()
            if log is not None:
                for w in kept:
                    log.add(w)
                log.omitted += omitted
            return value

        call.cache_clear = computed.cache_clear  # type: ignore[attr-defined]
        return call
    return decorate
