"""Intervals [lo, hi] with float endpoints and their outward-rounded arithmetic + - *.

An :class:`Interval` is a closed set [lo, hi] of the extended reals with float endpoints. Every
operation returns an interval that contains the exact range: + - * use IEEE arithmetic (correctly
rounded) widened outward by one ulp; the ends of an arb ball are widened to floats by ``_lo`` and
``_hi``. Infinite endpoints are allowed (the tails |v| > R are boxes [R, +inf]), with the convention
0 * inf = 0 of extended interval arithmetic. :class:`Flags` hold what one evaluation learned about a
box (certainly defined, certainly continuous).

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from __future__ import annotations

import math

from flint import arb

INF = math.inf


def round_down(x: float) -> float:
    """The next float below ``x`` (-inf stays -inf): a lower bound of any real that rounds to ``x``.

    One ulp outward covers the error of one correctly rounded IEEE operation, so the endpoints of
    an interval built from such results stay sound.
    """
    return math.nextafter(x, -INF)


def round_up(x: float) -> float:
    """The next float above ``x`` (+inf stays +inf): an upper bound of any real that rounds to ``x``."""
    return math.nextafter(x, INF)


def _lo(ball: arb) -> float:
    """A float <= every point of the ball (exact when the ball's lower end is a float)."""
    end = ball.lower()
    x = float(end)
    return x if arb(x) <= end else round_down(x)


def _hi(ball: arb) -> float:
    """A float >= every point of the ball (exact when the ball's upper end is a float)."""
    end = ball.upper()
    x = float(end)
    return x if arb(x) >= end else round_up(x)


def _two_sum_exact(a: float, b: float, s: float) -> bool:
    """True when the float sum s = fl(a + b) is exact (Knuth's TwoSum error term is zero)."""
    if not math.isfinite(s):
        return False
    bb = s - a
    return (a - (s - bb)) + (b - bb) == 0.0


def _add_lo(a: float, b: float) -> float:
    s = a + b
    return s if (math.isinf(s) and s < 0) or _two_sum_exact(a, b, s) else round_down(s)


def _add_hi(a: float, b: float) -> float:
    s = a + b
    return s if (math.isinf(s) and s > 0) or _two_sum_exact(a, b, s) else round_up(s)


def _mul_bounds(x: float, y: float) -> tuple[float, float]:
    """Lower and upper bounds of the exact product x*y."""
    # extended-interval convention: an exact zero endpoint times an infinite one contributes 0
    if x == 0.0 or y == 0.0:
        return 0.0, 0.0
    p = x * y
    if math.isinf(p) and (math.isinf(x) or math.isinf(y)):
        return p, p
    return round_down(p), round_up(p)


class NotANumber(ArithmeticError):
    """An endpoint evaluated to NaN: the expression is not defined (as a real) on the box."""


class Interval:
    """The closed interval [lo, hi], lo <= hi, endpoints floats (possibly infinite)."""

    __slots__ = ("lo", "hi")

    def __init__(self, lo: float, hi: float | None = None) -> None:
        self.lo = float(lo)
        self.hi = float(lo if hi is None else hi)
        if not self.lo <= self.hi:
            if self.lo != self.lo or self.hi != self.hi:
                # an endpoint computation left the reals (e.g. 0 ** -1/2 in arb): not an enclosure
                raise NotANumber(f"interval endpoint NaN: ({self.lo}, {self.hi})")
            raise AssertionError((self.lo, self.hi))

    def __repr__(self) -> str:
        return f"Interval({self.lo!r}, {self.hi!r})"

    @property
    def width(self) -> float:
        return self.hi - self.lo

    @property
    def mid(self) -> float:
        """A finite point of the interval (for infinite ends: a point in the tail)."""
        if math.isfinite(self.lo) and math.isfinite(self.hi):
            return 0.5 * (self.lo + self.hi)
        if math.isfinite(self.lo):
            return max(2.0 * self.lo, self.lo + 1.0)
        if math.isfinite(self.hi):
            return min(2.0 * self.hi, self.hi - 1.0)
        return 0.0

    def contains(self, x: float) -> bool:
        return self.lo <= x <= self.hi

    def hull(self, other: Interval) -> Interval:
        return Interval(min(self.lo, other.lo), max(self.hi, other.hi))

    @staticmethod
    def whole() -> Interval:
        return Interval(-INF, INF)

    @staticmethod
    def from_ball(ball: arb) -> Interval:
        return Interval(_lo(ball), _hi(ball))

    # ------------------------------------------------------------------ arithmetic
    def __add__(self, o: Interval) -> Interval:
        return Interval(_add_lo(self.lo, o.lo), _add_hi(self.hi, o.hi))

    def __neg__(self) -> Interval:
        return Interval(-self.hi, -self.lo)

    def __sub__(self, o: Interval) -> Interval:
        return self + (-o)

    def __mul__(self, o: Interval) -> Interval:
        p = (_mul_bounds(self.lo, o.lo), _mul_bounds(self.lo, o.hi), _mul_bounds(self.hi, o.lo),
             _mul_bounds(self.hi, o.hi))
        return Interval(min(q[0] for q in p), max(q[1] for q in p))


class Flags:
    """What one evaluation learned about the box: certainly defined, certainly continuous there."""

    __slots__ = ("defined", "continuous")

    def __init__(self) -> None:
        self.defined = True
        self.continuous = True
