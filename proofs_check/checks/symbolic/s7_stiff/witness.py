"""sin(angle) = 0 for an angle pi times an integer, decided here and recorded as a ``sine-zero`` witness
(:func:`witness_export.record_sine_zero`; :mod:`proofs_check.recheck.sine_zero` decides it again).

Paper: stmt:eig-PPT (the boundary row i = n - 1 of the eigenvector argument, sin(n theta_j) = sin(j pi) = 0).
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp

from proofs_check.checks.symbolic.witness_export import record_sine_zero


def pi_times_integer(angle: sp.Expr, integer: Iterable[sp.Symbol]) -> bool:
    """Is ``angle`` pi times a polynomial with integer coefficients in the symbols ``integer`` (declared
    integers), so that sin(angle) = 0?  Decided from the expanded angle / pi as a polynomial."""
    names = tuple(integer)
    ratio = sp.expand(sp.sympify(angle) / sp.pi)
    if ratio.has(sp.pi) or not ratio.free_symbols <= set(names) or not all(s.is_integer for s in names):
        return False
    if not ratio.free_symbols:
        return bool(ratio.is_Integer)
    try:
        poly = sp.Poly(ratio, *sorted(ratio.free_symbols, key=str))
    except sp.PolynomialError:
        return False
    return all(c.is_Integer for c in poly.coeffs())


def sine_vanishes(angle: sp.Expr, integer: Iterable[sp.Symbol], note: str = "") -> bool:
    """sin(angle) = 0 by :func:`pi_times_integer`, recorded as a ``sine-zero`` witness when it holds."""
    names = tuple(integer)
    if not pi_times_integer(angle, names):
        return False
    record_sine_zero(angle, names, note)
    return True
