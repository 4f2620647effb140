"""Exact arithmetic in a cyclotomic field: a constant built from rationals and cos/sin of rational
multiples of pi as a polynomial in zeta = e^(2 pi i / L) reduced modulo the cyclotomic polynomial Phi_L.

Q(zeta) = Q[x] / Phi_L(x) is a field, and the reduced polynomial (degree < phi(L)) is a canonical form:
a constant is 0 exactly when its reduction is the zero polynomial. cos(r pi) = (zeta^a + zeta^-a)/2 with
a = r L / 2, and sin(r pi) = cos((1/2 - r) pi), so L is the least common multiple of the denominators
of the r/2 and (1/4 - r/2) met. The work is polynomial arithmetic of degree < phi(L) (python-flint's
fmpq_poly), bounded by MAX_FIELD_DEGREE; a constant with another node (pi alone, exp, log, a radical,
a Float) is not represented here (None), and its caller decides it another way or not at all.

Paper: stmt:eig-PPT (the eigenvalues 2 - 2cos(j pi/n) of P P^T, tested as exact roots of its
characteristic polynomial).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import sympy as sp
from flint import fmpq, fmpq_poly, fmpz_poly

#: the largest field degree phi(L) worked in: a product there costs ~phi(L)^2 rational operations at
#: worst, and a characteristic polynomial of degree d costs d products (Horner); the values of
#: stmt:eig-PPT for n <= 24 with a few other cosines need phi(L) <= ~500
MAX_FIELD_DEGREE = 2048

#: the largest integer power evaluated (by squaring): the parser bounds exponents, this bounds the work
MAX_POWER = 4096


class NotCyclotomic(Exception):
    """The constant has a node this field arithmetic does not represent (or is past its budget)."""


def _angle(arg: sp.Expr, values: Mapping[sp.Symbol, sp.Rational]) -> sp.Rational:
    """r with arg = r pi at ``values``; NotCyclotomic when it is not a rational."""
    r = sp.sympify(arg).xreplace(dict(values)) / sp.pi
    if not r.is_Rational:
        raise NotCyclotomic(f"the angle {arg}: not a rational multiple of pi")
    return r


def field_order(expr: sp.Expr, values: Mapping[sp.Symbol, sp.Rational]) -> int:
    """The L of the Q(zeta_L) this module places ``expr`` (at ``values``) in: the lcm of the
    denominators of r/2 over every cos(r pi) (sin(r pi) read as cos((1/2 - r) pi))."""
    order = 1
    for f in expr.atoms(sp.cos, sp.sin):
        r = _angle(f.args[0], values)
        r = r if isinstance(f, sp.cos) else sp.Rational(1, 2) - r
        order = math.lcm(order, int((r / 2).q))
    return order


class Field:
    """Q(zeta_L) as fmpq_poly modulo Phi_L; elements are reduced polynomials of degree < phi(L)."""

    def __init__(self, order: int, values: Mapping[sp.Symbol, sp.Rational]) -> None:
        self.order, self.values = order, dict(values)
        self.modulus = fmpq_poly(fmpz_poly.cyclotomic(order).coeffs())

    def reduce(self, p: fmpq_poly) -> fmpq_poly:
        return p % self.modulus

    def zeta_power(self, a: int) -> fmpq_poly:
        return self.reduce(fmpq_poly([0] * (a % self.order) + [1]))

    def cos_pi(self, r: sp.Rational) -> fmpq_poly:
        """cos(r pi) = (zeta^a + zeta^-a) / 2 with a = r L / 2 (an integer by the choice of L)."""
        a = r * self.order / 2
        assert a.is_Integer
        return self.reduce((self.zeta_power(int(a)) + self.zeta_power(-int(a))) / 2)

    def inverse(self, p: fmpq_poly) -> fmpq_poly:
        if p.is_zero():
            raise ZeroDivisionError("division by an exact 0")
        g, s, _ = p.xgcd(self.modulus)
        assert g.degree() == 0, "Phi_L is irreducible, so a nonzero element is invertible"
        return self.reduce(s / g)

    def element(self, expr: sp.Expr) -> fmpq_poly:
        """``expr`` at the field's values of its symbols as a reduced polynomial in zeta; NotCyclotomic
        for another node. The tree is walked before sympy evaluates it (sympy writes cos(pi/8) with
        nested radicals, which this field arithmetic does not read)."""
        if expr in self.values:
            expr = self.values[expr]
        if expr.is_Rational:
            return fmpq_poly([fmpq(int(expr.p), int(expr.q))])
        if isinstance(expr, sp.Add):
            out = fmpq_poly([0])
            for a in expr.args:
                out = out + self.element(a)
            return self.reduce(out)
        if isinstance(expr, sp.Mul):
            out = fmpq_poly([1])
            for a in expr.args:
                out = self.reduce(out * self.element(a))
            return out
        if isinstance(expr, sp.Pow) and expr.exp.is_Integer and abs(int(expr.exp)) <= MAX_POWER:
            base = self.element(expr.base)
            k = int(expr.exp)
            if k < 0:
                base, k = self.inverse(base), -k
            return self.power(base, k)
        if isinstance(expr, sp.cos):
            return self.cos_pi(_angle(expr.args[0], self.values))
        if isinstance(expr, sp.sin):
            return self.cos_pi(sp.Rational(1, 2) - _angle(expr.args[0], self.values))
        raise NotCyclotomic(f"the node {type(expr).__name__} ({expr})")

    def power(self, base: fmpq_poly, k: int) -> fmpq_poly:
        out = fmpq_poly([1])
        while k:
            if k & 1:
                out = self.reduce(out * base)
            base = self.reduce(base * base)
            k >>= 1
        return out

    def horner(self, coeffs: list[int], x: fmpq_poly) -> fmpq_poly:
        """sum_k coeffs[k] x^k, reduced (coeffs from the constant term up)."""
        out = fmpq_poly([0])
        for c in reversed(coeffs):
            out = self.reduce(out * x + c)
        return out


def is_root(expr: sp.Expr, values: Mapping[sp.Symbol, sp.Rational], poly: fmpz_poly) -> bool | None:
    """Is ``expr`` at ``values`` (every free symbol given a rational) a root of the integer polynomial
    ``poly``?  Decided by exact reduction in Q(zeta_L): True or False, both certain. None when the value
    is not a rational expression in cos/sin of rational multiples of pi (exp, log, pi alone, radicals,
    Floats), when it divides by 0, or when its field degree phi(L) exceeds MAX_FIELD_DEGREE.
    """
    expr = sp.sympify(expr)
    try:
        order = field_order(expr, values)
        if int(sp.totient(order)) > MAX_FIELD_DEGREE:
            return None
        field = Field(order, values)
        x = field.element(expr)
    except (NotCyclotomic, ZeroDivisionError):
        return None
    return field.horner([int(c) for c in poly.coeffs()], x).is_zero()
