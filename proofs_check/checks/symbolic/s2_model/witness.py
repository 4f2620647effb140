"""Judging a formula: is a residual zero (or of one sign) exactly, and if not, where does it fail?

Exact first (sympy); where sympy does not decide, a search over exact points for one where the
residual is certainly nonzero (or negative): its value there is signed by a certified ball at doubling
precision (:func:`~proofs_check.checks.symbolic.inequalities.ball_sign`), so a residual as small as
e^-60 is a witness; where Arb cannot evaluate the value, a value above WITNESS_TOL at WITNESS_DIGITS
digits (sympy's evalf tracks its accuracy).

Paper: eqcrawl, eq:Aenergy (the judged formulas of Section 2 and of the sections after it).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.symbolic.algebra import is_zero
from proofs_check.checks.symbolic.witness_export import (
    record_counterexample,
    record_equal,
    record_nonnegative,
    record_sign,
    record_zero,
)

# ---------------------------------------------------------------------- judging a formula
#: digits of the numeric search for a witness, and the size a residual must exceed there to count
#: as nonzero: far above the rounding of a 40-digit evaluation, far below any real discrepancy
WITNESS_DIGITS = 40
WITNESS_TOL = sp.Float(10) ** -25


def _numeric(expr: sp.Expr, point: Mapping[sp.Symbol, sp.Expr]) -> sp.Expr | None:
    """expr at ``point`` to WITNESS_DIGITS digits, or None when it is not a finite real number there."""
    try:
        val = sp.N(sp.sympify(expr).subs(point), WITNESS_DIGITS)
    except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - sympy refusing a value
        return None
    if not val.is_number or val.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        return None
    re, im = val.as_real_imag()
    return re if abs(im) <= WITNESS_TOL else None


#: sympy's simplify of a residual only up to this size (count_ops): it tries many rewritings, each of which
#: can grow the expression; past it the residual is judged as it stands (exact points, then undetermined)
SIMPLIFY_MAX_OPS = 400


def _signed(expr: sp.Expr, point: Mapping[sp.Symbol, sp.Expr]) -> tuple[int | None, sp.Expr | None]:
    """(the certified sign of ``expr`` at ``point`` or None, a value there for the witness or None)."""
    from proofs_check.checks.symbolic.inequalities import ball_sign

    try:
        exact = sp.sympify(expr).subs(point)
    except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - sympy refusing a value
        return None, None
    sign = ball_sign(exact) if exact.is_number and not exact.free_symbols else None
    val = _numeric(expr, point)
    if sign is not None:
        return sign, val
    if val is not None and abs(val) > WITNESS_TOL:
        return (1 if val > 0 else -1), val
    return None, val


def _witness(point: Mapping[sp.Symbol, sp.Expr], value: sp.Expr) -> dict:
    """A counterexample as JSON values: the point and the value found there."""
    return {**{str(k): str(v) for k, v in point.items()}, "value": float(value)}


def zero_or_witness(expr: sp.Expr, points: Iterable[Mapping[sp.Symbol, sp.Expr]], *,
                    sides: tuple[sp.Expr, sp.Expr] | None = None) -> tuple[bool | None, dict]:
    """Is ``expr`` identically 0?  (True, {}) when exactly zero (is_zero), (False, witness) at the first
    point where it is clearly nonzero, (None, {}) when sympy cannot simplify it and every point gives 0.
    ``sides`` (lhs, rhs) with expr = lhs - rhs: the identity's witness is the two sides as they are."""
    if sides is None:
        zero = is_zero(expr)
    else:
        with witnesses.suspended():
            zero = is_zero(expr)
        if zero:
            record_equal(*sides)
    if zero:
        return True, {}
    for p in points:
        sign, val = _signed(expr, p)
        if sign in (-1, 1):
            if val is not None:
                record_counterexample(expr, p, val)
            return False, _witness(p, val if val is not None else sign)
    return None, {}


def sign_or_witness(expr: sp.Expr, points: Iterable[Mapping[sp.Symbol, sp.Expr]], *,
                    strict: bool) -> tuple[bool | None, dict]:
    """Is ``expr`` > 0 (strict) or >= 0 for all values of its symbols (their sympy assumptions)?

    True when sympy decides it from the assumptions; (False, witness) at the first point where it is
    clearly negative (or exactly 0, when strict); None when neither.
    """
    e = sp.simplify(expr) if sp.count_ops(expr) <= SIMPLIFY_MAX_OPS else sp.sympify(expr)
    if e.is_positive if strict else e.is_nonnegative:
        if not e.free_symbols and (e.is_positive or e.is_zero):  # a constant: its sign (balls decide it again)
            record_sign(e, 1 if e.is_positive else 0)
        else:
            record_nonnegative(e, strict=strict)
        return True, {}
    if not strict and is_zero(e):
        return True, {}
    for p in points:
        sign, val = _signed(e, p)
        if sign == -1 or (strict and sign is None and is_zero(e.subs(p))):
            if sign == -1 and val is not None:
                record_counterexample(e, p, val)
            elif sign is None:  # 0 at the point, where > 0 was claimed: e at p, substituted but not evaluated
                with sp.evaluate(False):
                    at = e.xreplace(p)
                record_zero(at, note="the strict inequality's expression is 0 at the point")
            return False, _witness(p, val if val is not None else 0)
    return None, {}
