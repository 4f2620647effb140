"""What the per-law checks share: their budgets and tolerances, :class:`LawFinding`, and helpers.

The helpers decide within the budgets of :mod:`proofs_check.hypotheses.budget` (``is_zero``,
``simplified``, ``real_or_none``, ``budget_limit``: False or None means "not shown", never the
opposite), give the structural Lipschitz certificate, and scale the box budgets of a branch and bound
to the size of the expression.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:stiffbody.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.certified.interval import Box, Enclosure
from proofs_check.hypotheses.budget import BudgetSpent, node_count, small_enough, sympy_call
from proofs_check.results import Status

#: v-radius splitting the compact part [-R, R] from the tails |v| > R (handled as boxes [R, +inf]);
#: past the knees of the library's laws (tanh(v/eps) with eps >= 0.01 is within 1e-300 of 1 there)
TAIL_R = 16.0
#: target gap between the certified lower bound and the best certified point value of an infimum;
#: ten times below the 1e-3 accuracy promised for mu_hat, and decisions need only its sign
BNB_TOL = 1e-4
#: box budget of one branch and bound (about 1-3 s in pure Python); exhausting it is reported
MAX_BOXES = 20000
#: box budget of one cover (a predicate certified on all boxes)
COVER_BOXES = 8000
#: smallest box widths (relative): below them a box is a leaf and its enclosure stands
MIN_WIDTH = 1e-9
#: sampling grid used only to locate candidate failures, which are then certified
SAMPLE_T, SAMPLE_V = 41, 2001
#: the mu for which an explicit pair witness is given when dF/dv -> 0 at infinity
WITNESS_MU = 1e-3

#: sympy's simplify is only tried on expressions up to this many operations: on laws such as
#: exp(-10^8 sin(pi t)^2) v it expands without end (memory grows by gigabytes)
SIMPLIFY_MAX_OPS = 60
#: wall-clock safety net of one check of one law (one cached property): the box budgets below bound
#: the work deterministically; this only stops a check whose single box evaluations are pathological
CHECK_SECONDS = 20.0
#: enclosure size (nodes) up to which the full box budgets apply; a larger expression gets budgets
#: scaled down in proportion (each box evaluation costs in proportion to the size), floor MIN_BOX_BUDGET
BOX_BUDGET_NODES = 80
MIN_BOX_BUDGET = 400

_HOLDS, _FAILS, _UNDET = Status.HOLDS, Status.FAILS, Status.UNDETERMINED

#: the evidence of the structural certificate (:func:`structurally_lipschitz`)
STRUCTURAL_TEXT = ("F is built from +, *, non-negative integer powers and exp, sin, cos, tanh, sinh, cosh, atan, "
                   "abs only, each defined and locally Lipschitz on R: F is continuous on R x R and Lipschitz in v on "
                   "every compact, uniformly in t (structural certificate)")


@dataclass(frozen=True)
class LawFinding:
    """What one check of one friction law found: the material of a model-level verdict.

    ``evidence`` is one line; ``witness`` the t, v (and w) values where the hypothesis breaks (JSON
    numbers, required when ``status`` is fails); ``constants`` the certified constants found on the way
    (mu_hat, C_f bounds, box counts).

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:stiffbody.
    """

    status: Status
    evidence: str
    witness: dict[str, Any] = field(default_factory=dict)
    constants: dict[str, Any] = field(default_factory=dict)


#: times at which F(t + T, v) - F(t, v) is enclosed, looking for a certified non-zero value: the
#: fractional parts of k (sqrt(5) - 1)/2, k = 1..PROBE_TIMES, times T (a low-discrepancy sequence with
#: no rational period, so a difference such as t sin(16 pi t), which vanishes on every t = j/16, is
#: seen at once; a grid of rational times can miss it whatever its size)
PROBE_TIMES = 17


def periodicity_probe_times(period: float) -> list[float]:
    """The probe times of hyp:A1's periodicity search in [0, period) (see :data:`PROBE_TIMES`)."""
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    return [period * ((k * golden) % 1.0) for k in range(1, PROBE_TIMES + 1)]


def fmt(x: float) -> str:
    """``x`` to six significant digits: the one float format of the evidence lines."""
    return f"{x:.6g}"


def _quiet(fn, *args):
    """A numpy evaluation with floating-point warnings silenced (samples may hit poles)."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        return fn(*args)


def is_zero(expr: sp.Expr, *, trig: bool = False) -> bool:
    """True when ``expr`` = 0 identically: structurally, after expand, or by simplify on small expressions.

    ``trig`` also tries ``expand_trig`` first (periodicity differences such as sin(2 pi (t + 1)) - sin(2 pi t)).
    Expressions past SIMPLIFY_MAX_OPS operations only get a cheap expand, and past MAX_SYMPY_NODES
    nodes not even that; every step runs under the budgets of :mod:`.budget`. So False means "not
    shown", never "non-zero".
    """
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    if not small_enough(expr):
        return False
    try:
        if sp.count_ops(expr) > SIMPLIFY_MAX_OPS:
            return sympy_call(sp.expand, expr, power_exp=False, power_base=False) == 0
        if sympy_call(sp.expand, expr) == 0:
            return True
        return (trig and sympy_call(lambda e: sp.simplify(sp.expand_trig(e)), expr) == 0) \
            or sympy_call(sp.simplify, expr) == 0
    except BudgetSpent:
        return False


def simplified(expr: sp.Expr) -> sp.Expr:
    """``simplify(expr)`` for small expressions within the budget, else ``expr`` unchanged (for values and messages)."""
    if sp.count_ops(expr) > SIMPLIFY_MAX_OPS:
        return expr
    try:
        return sympy_call(sp.simplify, expr)
    except BudgetSpent:
        return expr


def real_or_none(value: sp.Expr) -> bool | None:
    """``value.is_real`` within the budget, None where it cannot be had: sympy's assumptions may
    evaluate the value numerically, and for a tower such as exp(exp(exp(exp(v0)))) that overflows
    (v0 = 1000) or runs for hours (seen in CI, where a loaded machine's simplify had run out of its
    budget and left the tower unsimplified)."""
    try:
        real = sympy_call(lambda: value.is_real, size_of=value)
    except (BudgetSpent, OverflowError, ValueError, RecursionError):
        return None
    return True if real is True else (False if real is False else None)


def budget_limit(expr: sp.Expr, *args) -> sp.Expr | None:
    """``sp.limit(expr, *args)`` within the budgets, None when sympy cannot decide or the budget is spent."""
    try:
        return sympy_call(sp.limit, expr, *args)
    except (BudgetSpent, NotImplementedError, ValueError, TypeError, RecursionError):
        return None


#: the functions that are locally Lipschitz (indeed C^inf except Abs) on the whole real line
_LIPSCHITZ_FUNCS = (sp.exp, sp.sin, sp.cos, sp.tanh, sp.sinh, sp.cosh, sp.atan, sp.Abs)


def structurally_lipschitz(expr: sp.Expr) -> bool:
    """True when ``expr`` is built from numbers, t, v, +, *, powers with exponent a non-negative integer
    (or base a positive constant) and exp, sin, cos, tanh, sinh, cosh, atan, abs.

    Each of these is defined and locally Lipschitz on all of R (resp. R^2), and sums, products and
    compositions of locally Lipschitz functions are locally Lipschitz: such an F is continuous on
    R x R and Lipschitz in v on every compact, uniformly in t in [0, T]. A certificate that needs
    no floating-point evaluation (exp(exp(exp(exp(v)))) overflows every float enclosure).
    """
    for e in sp.preorder_traversal(expr):
        if e.is_Number:
            if not e.is_finite or not e.is_real:
                return False
        elif e.is_Symbol or e in (sp.pi, sp.E) or e.is_Add or e.is_Mul:
            continue
        elif e.is_Pow:
            base, ex = e.args
            if not ((ex.is_Integer and ex >= 0) or (not base.free_symbols and base.is_positive)):
                return False
        elif not isinstance(e, _LIPSCHITZ_FUNCS):
            return False
    return True


def _strip_delta(expr: sp.Expr) -> sp.Expr:
    """The a.e. derivative: DiracDelta terms vanish off a null set (jumps are judged by hyp:A1)."""
    return expr.replace(lambda e: isinstance(e, sp.DiracDelta), lambda e: sp.S.Zero)


def _defined_on(enc: Enclosure) -> Callable[[Box], bool]:
    """The predicate "``enc`` is defined on the box, and finite where the box is bounded"."""

    def defined(b: Box) -> bool:
        val, fl = enc(b.t, b.v)
        bounded_box = math.isfinite(b.v.lo) and math.isfinite(b.v.hi)
        return fl.defined and (not bounded_box or (math.isfinite(val.lo) and math.isfinite(val.hi)))

    return defined


def box_budget(base: int, expr: sp.Expr) -> int:
    """``base`` boxes for expressions up to BOX_BUDGET_NODES nodes, scaled down in proportion beyond
    (one box evaluation costs in proportion to the size), at least MIN_BOX_BUDGET: bounded work per law."""
    nodes = node_count(expr, 100 * BOX_BUDGET_NODES)
    if nodes <= BOX_BUDGET_NODES:
        return base
    return max(MIN_BOX_BUDGET, base * BOX_BUDGET_NODES // nodes)
