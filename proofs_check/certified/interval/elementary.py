"""The elementary functions on intervals: exp, atan, tanh, sinh, cosh, abs, powers, reciprocals, log, sin, cos,
tan, sign and Heaviside.

The transcendental functions are evaluated at the endpoints in python-flint's ``arb`` ball
arithmetic (rigorous error bounds) and widened to the ball's lower/upper end, so no libm rounding is
trusted. A function whose argument may meet the boundary of its domain (a denominator, log or root
argument) clears ``flags.defined``; ``sign`` of an argument that may vanish clears
``flags.continuous``.

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from flint import arb, fmpq

from proofs_check.certified.interval.arithmetic import INF, Flags, Interval, _hi, _lo

# ---------------------------------------------------------------------- elementary functions


def _monotone(f: Callable[[arb], arb], at_minus_inf: float, at_plus_inf: float) -> Callable[[Interval], Interval]:
    """An increasing function, evaluated at the endpoints in arb; limits given for infinite ends."""

    def ev(x: Interval) -> Interval:
        lo = at_minus_inf if x.lo == -INF else (at_plus_inf if x.lo == INF else _lo(f(arb(x.lo))))
        hi = at_plus_inf if x.hi == INF else (at_minus_inf if x.hi == -INF else _hi(f(arb(x.hi))))
        return Interval(lo, hi)

    return ev


_exp = _monotone(arb.exp, 0.0, INF)
_atan = _monotone(arb.atan, -math.pi / 2 - 1e-15, math.pi / 2 + 1e-15)  # limits widened: pi/2 is not a float
_tanh = _monotone(arb.tanh, -1.0, 1.0)
_sinh = _monotone(arb.sinh, -INF, INF)


_cosh_pos = _monotone(arb.cosh, 1.0, INF)  # cosh is increasing on [0, inf)


def _abs(x: Interval) -> Interval:
    if x.lo >= 0:
        return x
    if x.hi <= 0:
        return -x
    return Interval(0.0, max(-x.lo, x.hi))


def _cosh(x: Interval) -> Interval:
    return _cosh_pos(_abs(x))


def _int_pow(x: Interval, n: int) -> Interval:
    """x**n for an integer n >= 0, tight for even n (through |x|)."""
    if n == 0:
        return Interval(1.0)
    base = _abs(x) if n % 2 == 0 else x

    def pw(e: float, lower: bool) -> float:
        if math.isinf(e):
            return e if n % 2 else INF
        ball = arb(e) ** n
        return _lo(ball) if lower else _hi(ball)

    return Interval(pw(base.lo, True), pw(base.hi, False))


def _recip(x: Interval, flags: Flags) -> Interval:
    if x.lo > 0 or x.hi < 0:
        lo = 0.0 if math.isinf(x.hi) else _lo(1 / arb(x.hi))
        hi = 0.0 if math.isinf(x.lo) else _hi(1 / arb(x.lo))
        return Interval(lo, hi)
    flags.defined = False  # the denominator may vanish in the box
    if x.lo == 0 and x.hi > 0:
        return Interval(0.0 if math.isinf(x.hi) else _lo(1 / arb(x.hi)), INF)
    if x.hi == 0 and x.lo < 0:
        return Interval(-INF, 0.0 if math.isinf(x.lo) else _hi(1 / arb(x.lo)))
    return Interval.whole()


def _real_pow(x: Interval, r: fmpq, flags: Flags) -> Interval:
    """x**r for a non-integer rational r: sympy's real branch needs x >= 0 (x > 0 if r < 0)."""
    if x.hi < 0:
        flags.defined = False
        return Interval.whole()
    if x.lo < 0 or (x.lo == 0 and r < 0):
        flags.defined = False
        x = Interval(0.0, x.hi)
    if r < 0 and x.hi == 0:  # only the point 0, where x**r (r < 0) is not defined
        return Interval(0.0, INF)
    e = arb(r)
    if r > 0:
        lo = 0.0 if x.lo == 0 else _lo(arb(x.lo) ** e)
        hi = INF if math.isinf(x.hi) else _hi(arb(x.hi) ** e)
        return Interval(lo, hi)
    # decreasing; evaluated in arb directly so that tiny bases do not underflow through a reciprocal
    lo = 0.0 if math.isinf(x.hi) else _lo(arb(x.hi) ** e)
    hi = INF if x.lo == 0 else _hi(arb(x.lo) ** e)
    return Interval(lo, hi)


def _log(x: Interval, flags: Flags) -> Interval:
    if x.hi <= 0:
        flags.defined = False
        return Interval.whole()
    if x.lo <= 0:
        flags.defined = False
        lo = -INF
    else:
        lo = _lo(arb(x.lo).log())
    hi = INF if math.isinf(x.hi) else _hi(arb(x.hi).log())
    return Interval(lo, hi)


def _sin_shifted(x: Interval, shift: float) -> Interval:
    """sin(x + shift*pi/2): hull of the endpoint values and of the extrema inside [lo, hi]."""
    if not (math.isfinite(x.lo) and math.isfinite(x.hi)) or x.width >= 6.3:
        return Interval(-1.0, 1.0)
    quarter = arb.pi() / 2
    a, b = arb(x.lo) + shift * quarter, arb(x.hi) + shift * quarter
    out = Interval.from_ball(a.sin()).hull(Interval.from_ball(b.sin()))
    # extrema of sin at (k + 1/2) pi; candidate k from floats, each confirmed or refuted in arb
    k0 = math.floor((float(a.lower()) - math.pi / 2) / math.pi) - 1
    k1 = math.ceil((float(b.upper()) - math.pi / 2) / math.pi) + 1
    for k in range(k0, k1 + 1):
        xk = arb.pi() * (k + 0.5)
        if xk.upper() >= a.lower() and xk.lower() <= b.upper():  # possibly inside: include it
            out = out.hull(Interval(-1.0 if k % 2 else 1.0))
    return Interval(max(out.lo, -1.0), min(out.hi, 1.0))


def _tan(x: Interval, flags: Flags) -> Interval:
    if not (math.isfinite(x.lo) and math.isfinite(x.hi)) or x.width >= 3.1:
        flags.defined = False
        return Interval.whole()
    k = math.floor((x.lo - math.pi / 2) / math.pi) - 1
    for j in range(k, k + 4):
        pole = arb.pi() * (j + 0.5)
        if pole.upper() >= x.lo and pole.lower() <= x.hi:
            flags.defined = False
            return Interval.whole()
    return Interval(_lo(arb(x.lo).tan()), _hi(arb(x.hi).tan()))


def _sign(x: Interval, flags: Flags) -> Interval:
    if x.lo > 0:
        return Interval(1.0)
    if x.hi < 0:
        return Interval(-1.0)
    if x.lo == x.hi == 0:
        return Interval(0.0)
    flags.continuous = False  # sign jumps at 0, which the box may contain
    return Interval(-1.0 if x.lo < 0 else 0.0, 1.0 if x.hi > 0 else 0.0)


def _heaviside(x: Interval, flags: Flags) -> Interval:
    s = _sign(x, flags)
    return Interval((s.lo + 1) / 2, (s.hi + 1) / 2)
