"""Floating-point interval arithmetic with outward rounding, for branch and bound over boxes in (t, v).

This is the certified/ package's floating-point interval arithmetic, used for the branch and bound
of the hypotheses checks (proofs_check.hypotheses); it stands beside the Arb-based modules
(:mod:`.arbexpr`, :mod:`.taylor`, :mod:`.linear`, :mod:`.nonlinear`, :mod:`.constants`), which
compute in python-flint balls throughout. Float endpoints keep the many small box evaluations of
a branch and bound cheap; Arb is called only at endpoints, for what IEEE arithmetic does not round
correctly (transcendental functions, powers, reciprocals, constants).

An :class:`Interval` is a closed set [lo, hi] of the extended reals with float endpoints. Every
operation returns an interval that contains the exact range: + - * / use IEEE arithmetic (correctly
rounded) widened outward by one ulp; the transcendental functions are evaluated at the endpoints in
python-flint's ``arb`` ball arithmetic (rigorous error bounds) and widened to the ball's lower/upper
end, so no libm rounding is trusted. Infinite endpoints are allowed (the tails |v| > R are boxes
[R, +inf]), with the convention 0 * inf = 0 of extended interval arithmetic.

:func:`compile_expr` turns a sympy expression of the whitelist grammar (proofs_check.expressions)
into an evaluator ``(t_box, v_box) -> Interval`` that also records, per evaluation, whether the
expression is certainly defined (no denominator, log or root argument meeting its boundary) and
certainly continuous (no ``sign`` of an argument that may vanish) on the box. :func:`minimize`
is a best-first branch and bound for a certified lower bound of an infimum over [t0, t1] x [v0, v1]
(v0, v1 may be infinite).

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from __future__ import annotations

import heapq
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from flint import arb, fmpq

from proofs_check.symbols import T, V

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

    def hull(self, other: "Interval") -> "Interval":
        return Interval(min(self.lo, other.lo), max(self.hi, other.hi))

    @staticmethod
    def whole() -> "Interval":
        return Interval(-INF, INF)

    @staticmethod
    def from_ball(ball: arb) -> "Interval":
        return Interval(_lo(ball), _hi(ball))

    # ------------------------------------------------------------------ arithmetic
    def __add__(self, o: "Interval") -> "Interval":
        return Interval(_add_lo(self.lo, o.lo), _add_hi(self.hi, o.hi))

    def __neg__(self) -> "Interval":
        return Interval(-self.hi, -self.lo)

    def __sub__(self, o: "Interval") -> "Interval":
        return self + (-o)

    def __mul__(self, o: "Interval") -> "Interval":
        p = (_mul_bounds(self.lo, o.lo), _mul_bounds(self.lo, o.hi), _mul_bounds(self.hi, o.lo),
             _mul_bounds(self.hi, o.hi))
        return Interval(min(q[0] for q in p), max(q[1] for q in p))


class Flags:
    """What one evaluation learned about the box: certainly defined, certainly continuous there."""

    __slots__ = ("defined", "continuous")

    def __init__(self) -> None:
        self.defined = True
        self.continuous = True


class UnsupportedExpression(ValueError):
    """The expression uses a construct the interval evaluator cannot enclose soundly."""


Node = Callable[[tuple[Interval, Interval], Flags], Interval]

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


# ---------------------------------------------------------------------- compiling sympy


def constant_interval(c: sp.Expr) -> Interval:
    """A sound enclosure of a sympy constant (number, pi, E, or a constant expression)."""
    node = _compile(sp.sympify(c))
    try:
        return node((Interval(0.0), Interval(0.0)), Flags())
    except NotANumber:
        raise UnsupportedExpression(f"the undefined constant {c}") from None


def _number(c: sp.Expr) -> Interval:
    if c.is_Integer or c.is_Rational:
        ball = arb(fmpq(int(c.p), int(c.q)))
        return Interval(_lo(ball), _hi(ball))
    if c.is_Float:
        # a sympy Float may carry more than 53 bits: enclose its decimal value
        f = float(c)
        return Interval(round_down(f), round_up(f))
    if c is sp.pi:
        return Interval.from_ball(arb.pi())
    if c is sp.E:
        return Interval.from_ball(arb.const_e())
    raise UnsupportedExpression(f"the constant {c}")


_UNARY: dict[type, Callable[[Interval, Flags], Interval]] = {
    sp.exp: lambda x, f: _exp(x),
    sp.atan: lambda x, f: _atan(x),
    sp.tanh: lambda x, f: _tanh(x),
    sp.sinh: lambda x, f: _sinh(x),
    sp.cosh: lambda x, f: _cosh(x),
    sp.Abs: lambda x, f: _abs(x),
    sp.sin: lambda x, f: _sin_shifted(x, 0.0),
    sp.cos: lambda x, f: _sin_shifted(x, 1.0),
    sp.tan: _tan,
    sp.log: _log,
    sp.sign: _sign,
    sp.Heaviside: _heaviside,
}


def _compile(e: sp.Expr) -> Node:
    if not e.free_symbols:
        if e.is_Number or e in (sp.pi, sp.E):
            val = _number(e)
            return lambda env, flags: val
        if e.has(sp.zoo, sp.nan, sp.oo, -sp.oo, sp.I):
            raise UnsupportedExpression(f"the non-real constant {e}")
        if not (e.is_Add or e.is_Mul or e.is_Pow or e.func in _UNARY):
            raise UnsupportedExpression(f"the constant {e}")
        # a constant expression such as sqrt(2) or cos(1): evaluate once
        inner = _compile_structure(e)
        fl = Flags()
        try:
            val = inner((Interval(0.0), Interval(0.0)), fl)
        except NotANumber:
            fl.defined = False
        if not fl.defined:
            raise UnsupportedExpression(f"the undefined constant {e}")
        return lambda env, flags: val
    return _compile_structure(e)


def _compile_structure(e: sp.Expr) -> Node:
    if e == T:
        return lambda env, flags: env[0]
    if e == V:
        return lambda env, flags: env[1]
    if e.is_Symbol:
        raise UnsupportedExpression(f"the symbol {e}")
    if e.is_Add:
        parts = [_compile(a) for a in e.args]

        def add(env, flags):
            acc = parts[0](env, flags)
            for p in parts[1:]:
                acc = acc + p(env, flags)
            return acc

        return add
    if e.is_Mul:
        parts = [_compile(a) for a in e.args]

        def mul(env, flags):
            acc = parts[0](env, flags)
            for p in parts[1:]:
                acc = acc * p(env, flags)
            return acc

        return _with_exp_tail(e, mul)
    if e.is_Pow:
        base, ex = e.args
        b = _compile(base)
        if ex.is_Integer:
            n = int(ex)
            if n >= 0:
                return lambda env, flags: _int_pow(b(env, flags), n)
            return lambda env, flags: _recip(_int_pow(b(env, flags), -n), flags)
        if ex.is_Rational:
            r = fmpq(int(ex.p), int(ex.q))
            return lambda env, flags: _real_pow(b(env, flags), r, flags)
        # x**y = exp(y log x), real for x > 0 only
        x_ = _compile(ex)
        return lambda env, flags: _exp(x_(env, flags) * _log(b(env, flags), flags))
    if e.func in _UNARY:
        if len(e.args) != 1:
            raise UnsupportedExpression(f"{e.func.__name__} with {len(e.args)} arguments")
        inner = _compile(e.args[0])
        fn = _UNARY[e.func]
        return lambda env, flags: fn(inner(env, flags), flags)
    raise UnsupportedExpression(f"the construct {e.func.__name__} in {e}")


def _with_exp_tail(e: sp.Expr, plain: Node) -> Node:
    """For P(t, v) exp(g(t, v)): a finite enclosure on tail boxes where plain arithmetic gives inf * 0.

    On v in [a, +inf) with P of one sign, |P| e^g = e^h with h = g + log|P|; if the enclosure of
    h' = g' + P'/P on the box is <= 0, h is non-increasing in v, so |P e^g| <= |P(t, a)| e^{g(t, a)}
    for every t of the box (mirrored on (-inf, b] with h' >= 0). Gaussian and exponential decay
    times polynomial growth (Stribeck-type laws, narrow bumps) are bounded this way.
    """
    exps = [a for a in e.args if a.func is sp.exp and a.has(V)]
    rest = [a for a in e.args if not (a.func is sp.exp and a.has(V))]
    if not exps or not any(a.has(V) for a in rest):
        return plain
    g = sp.Add(*[a.args[0] for a in exps])
    P = sp.Mul(*rest)
    # d/dv log|P| factor by factor (sum of k f'/f): for linear factors each term is bounded on a
    # tail, where P'/P as one quotient would be inf * 0
    log_derivative = sp.Add(*[(a.exp * sp.diff(a.base, V) / a.base) if a.is_Pow and a.exp.is_Number
                              else sp.diff(a, V) / a for a in rest if a.has(V)])
    try:
        p_node, g_node = _compile(P), _compile(g)
        h_node = _compile(sp.diff(g, V) + log_derivative)
    except UnsupportedExpression:  # e.g. a DiracDelta in P': the rule is optional
        return plain

    def mul_tail(env, flags):
        val = plain(env, flags)
        tb, vb = env
        if math.isfinite(val.lo) and math.isfinite(val.hi):
            return val
        if math.isinf(vb.lo) == math.isinf(vb.hi):  # bounded box, or the whole line
            return val
        scratch = Flags()
        p = p_node(env, scratch)
        h = h_node(env, scratch)
        if not (scratch.defined and scratch.continuous and (p.lo > 0 or p.hi < 0)):
            return val
        if math.isinf(vb.hi):
            if not h.hi <= 0:
                return val
            end = Interval(vb.lo)
        else:
            if not h.lo >= 0:
                return val
            end = Interval(vb.hi)
        at_end = Flags()
        bound = _abs(p_node((tb, end), at_end)) * _exp(g_node((tb, end), at_end))
        if not (at_end.defined and math.isfinite(bound.hi)):
            return val
        enc = Interval(0.0, bound.hi) if p.lo > 0 else Interval(-bound.hi, 0.0)
        lo, hi = max(val.lo, enc.lo), min(val.hi, enc.hi)
        return Interval(lo, hi) if lo <= hi else val

    return mul_tail


@dataclass(frozen=True)
class Enclosure:
    """An evaluator of one sympy expression on boxes (t_box, v_box).

    ``nodes`` evaluate equivalent forms of the expression (the expression itself first, then e.g.
    its ``together`` and Horner forms); each encloses the same function, so the intersection of
    their enclosures does too and is often much tighter (dependency of repeated variables). The
    flags are those of the expression itself.
    """

    expr: sp.Expr
    nodes: tuple[Node, ...] = field(repr=False)

    def __call__(self, t: Interval, v: Interval) -> tuple[Interval, Flags]:
        flags = Flags()
        env = (t, v)
        try:
            val = self.nodes[0](env, flags)
        except NotANumber:
            flags.defined = False
            return Interval.whole(), flags
        for node in self.nodes[1:]:
            try:
                other = node(env, Flags())
            except NotANumber:
                continue
            lo, hi = max(val.lo, other.lo), min(val.hi, other.hi)
            if lo <= hi:
                val = Interval(lo, hi)
        if math.isnan(val.lo) or math.isnan(val.hi):  # pragma: no cover - guarded by _mul_bounds and domains
            flags.defined = False
            val = Interval.whole()
        return val, flags

    def at(self, t: float, v: float) -> tuple[Interval, Flags]:
        """The enclosure at the point (t, v)."""
        return self(Interval(t), Interval(v))


def equivalent_forms(expr: sp.Expr) -> list[sp.Expr]:
    """expr and a few rewritings that are the same function (where expr is defined)."""
    forms = [expr]
    try:
        tog = sp.together(expr)
        if tog != expr:
            forms.append(tog)
        squares = any(p.base == V and p.exp.is_Integer and p.exp >= 2 for p in expr.atoms(sp.Pow))
        if squares and expr.is_polynomial(V):
            # shallow expansion: deep expansion of coefficients like exp(-10^8 sin^2) is pathological
            hor = sp.horner(sp.expand(expr, deep=False, power_exp=False, power_base=False, log=False), wrt=V)
            if hor not in forms:
                forms.append(hor)
    except (sp.PolynomialError, sp.GeneratorsNeeded, TypeError, ValueError):  # a rewriting is optional
        pass
    return forms


def compile_expr(expr: sp.Expr, *, rewrite: bool = True) -> Enclosure:
    """An interval evaluator of ``expr`` (free symbols among t, v); raises UnsupportedExpression.

    With ``rewrite`` the evaluator also intersects the enclosures of :func:`equivalent_forms`.
    """
    expr = sp.sympify(expr)
    extra = expr.free_symbols - {T, V}
    if extra:
        raise UnsupportedExpression(f"the symbols {sorted(map(str, extra))}")
    forms = equivalent_forms(expr) if rewrite else [expr]
    nodes = [_compile(expr)]
    for form in forms[1:]:
        try:
            nodes.append(_compile(form))
        except UnsupportedExpression:  # an alternative form is optional
            continue
    return Enclosure(expr, tuple(nodes))


# ---------------------------------------------------------------------- branch and bound

#: boxes between two local descents from the best point (they sharpen the upper bound cheaply)
POLISH_EVERY = 500
#: largest |v| to which tail boxes [a, +inf] are split; beyond it the tail box's enclosure stands
V_CAP = 1e12


@dataclass(frozen=True)
class Box:
    """The box t in [t.lo, t.hi], v in [v.lo, v.hi]."""

    t: Interval
    v: Interval

    def split_t(self) -> tuple["Box", "Box"]:
        m = self.t.mid
        return Box(Interval(self.t.lo, m), self.v), Box(Interval(m, self.t.hi), self.v)

    def split_v(self) -> tuple["Box", "Box"]:
        v = self.v
        if math.isinf(v.hi) and math.isfinite(v.lo):
            m = max(2.0 * v.lo, v.lo + 1.0) if v.lo >= 0 else 0.0
        elif math.isinf(v.lo) and math.isfinite(v.hi):
            m = min(2.0 * v.hi, v.hi - 1.0) if v.hi <= 0 else 0.0
        else:
            m = v.mid
        return Box(self.t, Interval(v.lo, m)), Box(self.t, Interval(m, v.hi))

    def as_dict(self) -> dict[str, list[float]]:
        return {"t": [self.t.lo, self.t.hi], "v": [self.v.lo, self.v.hi]}


@dataclass(frozen=True)
class Minimum:
    """Result of :func:`minimize`: lower <= inf f <= upper over the defined part of the domain.

    ``upper`` is a certified upper bound of f at the point ``argmin`` (a point evaluation);
    ``undefined`` lists leaf boxes on which f could not be shown to be defined; ``discontinuous``
    counts leaf boxes on which continuity could not be shown; ``converged`` is False when the box
    budget ran out before upper - lower <= tol.
    """

    lower: float
    upper: float
    argmin: tuple[float, float]
    boxes: int
    converged: bool
    undefined: tuple[Box, ...]
    discontinuous: int


def _can_split_v(b: Box, min_v: float) -> bool:
    v = b.v
    if math.isinf(v.lo) or math.isinf(v.hi):
        return max(abs(v.lo) if math.isfinite(v.lo) else 0.0, abs(v.hi) if math.isfinite(v.hi) else 0.0) < V_CAP
    return v.width > min_v * max(1.0, abs(v.mid))


def minimize(f: Enclosure, boxes: list[Box], *, tol: float, max_boxes: int, min_t: float, min_v: float,
             use_t: bool = True, use_v: bool = True, deadline: float | None = None) -> Minimum:
    """Best-first branch and bound: a certified lower bound of inf f over the union of ``boxes``.

    Each box is split in t or v (whichever raises the children's smaller lower bound more); the box
    with the smallest lower bound is refined first; point values at box centres give the upper
    bound. Stops when upper - lower <= tol, after ``max_boxes`` evaluations, or at ``deadline`` (a
    ``time.monotonic()`` value; the result is then as sound, only less tight, ``converged`` False).
    """
    heap: list[tuple[float, int, Box]] = []
    leaves: list[tuple[float, Box, Flags]] = []
    count = 0
    best_up, best_pt = INF, (boxes[0].t.mid, boxes[0].v.mid)

    def point(b: Box) -> None:
        nonlocal best_up, best_pt
        tm, vm = b.t.mid, b.v.mid
        val, fl = f.at(tm, vm)
        if fl.defined and val.hi < best_up:
            best_up, best_pt = val.hi, (tm, vm)

    def push(b: Box, val: Interval, fl: Flags) -> None:
        nonlocal count
        count += 1
        heapq.heappush(heap, (val.lo, count, b))
        flags_of[count] = fl

    flags_of: dict[int, Flags] = {}
    t_scale = max(max(b.t.width for b in boxes), 1e-300)
    v_scale = max(max((b.v.width for b in boxes if math.isfinite(b.v.width)), default=1.0), 1e-300)
    for b in boxes:
        val, fl = f(b.t, b.v)
        push(b, val, fl)
        point(b)
    def polish() -> None:
        # local descent from the best point (Nelder-Mead on the enclosures' midpoints), then the
        # value at the point found is certified by a point enclosure: it only ever lowers `upper`
        nonlocal best_up, best_pt
        from scipy.optimize import minimize as local_min
        lo_t, hi_t = min(b.t.lo for b in boxes), max(b.t.hi for b in boxes)
        lo_v, hi_v = min(b.v.lo for b in boxes), max(b.v.hi for b in boxes)

        def clip(p):
            return (min(max(p[0], lo_t), hi_t) if use_t else best_pt[0], min(max(p[1], lo_v), hi_v) if use_v else best_pt[1])

        def value(p):
            if not all(math.isfinite(c) for c in p):  # the simplex left the reals (infinite values)
                return INF
            val, fl = f.at(*clip(p))
            return val.mid if fl.defined and math.isfinite(val.mid) else INF

        start = best_pt
        scale = (max(1e-3 * t_scale, 1e-12), max(1e-3 * max(1.0, abs(start[1])), 1e-12))
        simplex = [start, (start[0] + scale[0], start[1]), (start[0], start[1] + scale[1])]
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # inf - inf in the simplex arithmetic: handled by value()
            res = local_min(value, start, method="Nelder-Mead",
                            options={"maxfev": 200, "initial_simplex": simplex, "xatol": 1e-14, "fatol": 0.0})
        cand = tuple(float(c) for c in clip(res.x))
        if not all(math.isfinite(c) for c in cand):
            return
        val, fl = f.at(*cand)
        if fl.defined and val.hi < best_up:
            best_up, best_pt = val.hi, cand

    converged = False
    next_polish = 0
    while heap:
        lo, key, b = heap[0]
        if best_up - lo <= tol:
            converged = True
            break
        if count >= max_boxes or (deadline is not None and time.monotonic() > deadline):
            break
        if count >= next_polish:
            polish()
            next_polish = count + POLISH_EVERY
            if best_up - lo <= tol:
                converged = True
                break
        heapq.heappop(heap)
        fl = flags_of.pop(key)
        can_t = use_t and b.t.width > min_t
        can_v = use_v and _can_split_v(b, min_v)
        if not (can_t or can_v):
            leaves.append((lo, b, fl))
            continue
        options = []
        if can_t:
            options.append(b.split_t())
        if can_v:
            options.append(b.split_v())
        evaluated = [[(c, *f(c.t, c.v)) for c in pair] for pair in options]
        count += len(options) * 2 - 2
        scores = [min(val.lo for _, val, _ in pair) for pair in evaluated]
        if len(options) == 2 and abs(scores[0] - scores[1]) <= 1e-12 * (1.0 + abs(scores[0])):
            # a tie (e.g. both halves still contain the minimiser): split the relatively wider side,
            # else the search would halve one direction forever
            v_rel = INF if math.isinf(b.v.width) else b.v.width / v_scale
            best = evaluated[1] if v_rel >= b.t.width / t_scale else evaluated[0]
        else:
            best = evaluated[max(range(len(options)), key=lambda j: scores[j])]
        for c, val, cfl in best:
            push(c, val, cfl)
            point(c)
    rest = [(lo, b, flags_of[k]) for lo, k, b in heap]
    allb = leaves + rest
    lower = min((lo for lo, _, _ in allb), default=best_up)
    undefined = tuple(b for _, b, fl in allb if not fl.defined)
    discont = sum(1 for _, _, fl in allb if not fl.continuous)
    converged = converged and best_up - lower <= tol
    return Minimum(lower=lower, upper=best_up, argmin=best_pt, boxes=count, converged=converged,
                   undefined=undefined[:20], discontinuous=discont)


def domain_boxes(period: float, radius: float, *, tails: bool = True) -> list[Box]:
    """[0, T] x [-R, R] in two halves, plus the tails [0, T] x [R, +inf] and [0, T] x [-inf, -R]."""
    t = Interval(0.0, period)
    out = [Box(t, Interval(-radius, 0.0)), Box(t, Interval(0.0, radius))]
    if tails:
        out += [Box(t, Interval(radius, INF)), Box(t, Interval(-INF, -radius))]
    return out


@dataclass(frozen=True)
class Cover:
    """Result of :func:`cover`: the boxes on which the predicate could not be certified."""

    complete: bool
    unresolved: tuple[Box, ...]
    boxes: int


def cover(ok: Callable[[Box], bool], boxes: list[Box], *, max_boxes: int, min_t: float, min_v: float,
          t_scale: float, v_scale: float, use_t: bool = True, use_v: bool = True,
          deadline: float | None = None) -> Cover:
    """Subdivide ``boxes`` until ``ok`` certifies every piece, down to the minimum widths.

    ``ok(box)`` must be sound: True only if the property holds on the whole box. Pieces that reach
    the minimum widths (or that remain when ``max_boxes`` or the ``deadline`` is spent) are returned as
    unresolved.
    """
    stack = list(boxes)
    unresolved: list[Box] = []
    count = 0
    while stack:
        b = stack.pop()
        count += 1
        if ok(b):
            continue
        if count >= max_boxes or (deadline is not None and time.monotonic() > deadline):
            unresolved.append(b)
            unresolved.extend(stack)
            break
        can_t = use_t and b.t.width > min_t
        can_v = use_v and _can_split_v(b, min_v)
        if not (can_t or can_v):
            unresolved.append(b)
            continue
        infinite_v = math.isinf(b.v.lo) or math.isinf(b.v.hi)
        if can_v and (not can_t or infinite_v or b.v.width / v_scale >= b.t.width / t_scale):
            stack.extend(b.split_v())
        else:
            stack.extend(b.split_t())
    return Cover(complete=not unresolved, unresolved=tuple(unresolved[:50]), boxes=count)
