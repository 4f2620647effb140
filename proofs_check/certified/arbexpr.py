"""Sympy expressions as ball-arithmetic functions: a whitelisted tree walk, never ``eval``.

A model's coefficients (friction coefficients mu_i(t), rest lengths L_i(t), masses, stiffness) are
sympy expressions. The certified integrator needs them in three forms at once: on real balls
(``arb``), on complex boxes (``acb``, for Cauchy estimates on a disc) and on truncated Taylor series
with ball coefficients (``arb_series``). :func:`compile_ball` walks the sympy tree once, accepting
only the nodes of :data:`ALLOWED`, and returns a closure that applies the same python-flint
operations to any of the three. Every operation of python-flint rounds outward, so the value is an
enclosure of the exact value for every point of the input ball.

Paper: eq:viscous (the coefficients mu_i), hyp:A5 (L(t)); used by the certified checks of
th:attractor_viscous and ex:linear.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Iterator

import flint
import sympy as sp
from flint import acb, arb, arb_series

from proofs_check.errors import ExpressionError

Ball = arb | acb | arb_series
BallFn = Callable[[Ball], Ball]

#: working precision in bits of every certified computation: ~38 decimal digits, so that rounding
#: (~1e-38 relative per operation) stays far below the 1e-12 radii the checks ask for
CERTIFIED_PREC = 128

#: sympy node types the translator accepts; all are analytic (entire, or meromorphic via negative
#: integer powers, whose poles show up as non-finite balls), which the Cauchy estimates need
ALLOWED = ("Add", "Mul", "Pow (integer exponent; rational exponent on positive constants)", "sin", "cos",
           "exp", "sinh", "cosh", "pi", "E", "integers", "rationals", "floats")

_UNARY = {sp.sin: "sin", sp.cos: "cos", sp.exp: "exp", sp.sinh: "sinh", sp.cosh: "cosh"}

#: the further nodes accepted on the real axis (``real_analytic=True``): analytic on the real points
#: where they are finite, but with poles or branch cuts near it, so a Cauchy estimate on a complex
#: disc could be wrong; the nonlinear integrator (nonlinear.py) needs only real balls and real
#: series, where a branch point or pole in the ball gives a non-finite value (nan), never a wrong one
REAL_ANALYTIC = ("atan", "tanh", "tan", "log", "sqrt and other rational powers of non-constant bases")

_UNARY_REAL = {sp.atan: "atan", sp.tanh: "tanh", sp.tan: "tan", sp.log: "log"}


@contextlib.contextmanager
def working_precision(bits: int = CERTIFIED_PREC, cap: int | None = None) -> Iterator[None]:
    """Set python-flint's global precision (and series length ``cap``) for a block, then restore."""
    old_prec, old_cap = flint.ctx.prec, flint.ctx.cap
    flint.ctx.prec = bits
    if cap is not None:
        flint.ctx.cap = cap
    try:
        yield
    finally:
        flint.ctx.prec, flint.ctx.cap = old_prec, old_cap


def exact_arb(value: sp.Expr) -> arb:
    """An sympy Integer, Rational or Float as an exact ball (Floats are exact binary numbers)."""
    if isinstance(value, sp.Integer):
        return arb(int(value))
    if isinstance(value, sp.Rational):
        return arb(int(value.p)) / int(value.q)
    if isinstance(value, sp.Float):
        sign, man, exp, _ = value._mpf_  # sympy Float is an mpmath binary float: exact in arb
        if man == 0:
            return arb(0)
        out = arb(int(man)) * arb(2) ** int(exp)
        return -out if sign else out
    raise ExpressionError(f"{value!r} is not a number")


def compile_ball(expr: sp.Expr, var: sp.Symbol, *, where: str = "coefficient") -> BallFn:
    """Translate ``expr`` (in the single variable ``var``) into a function on arb/acb/arb_series.

    Raises
    ------
    ExpressionError
        for a node outside :data:`ALLOWED` (Abs, sign, tanh, atan, log, ... are rejected: they are
        not entire, and the Cauchy estimates of the certified integrator need analyticity on a disc
        around the real axis), or for a free symbol other than ``var``.
    """
    expr = sp.sympify(expr)
    extra = expr.free_symbols - {var}
    if extra:
        raise ExpressionError(f"{where} = {expr}: depends on {sorted(map(str, extra))}; only {var} is allowed here")
    return _Compiler((var,), where, expr).build(expr)


def compile_ball_multi(expr: sp.Expr, variables: tuple[sp.Symbol, ...], *, where: str = "right-hand side",
                       real_analytic: bool = False) -> Callable[[tuple[Ball, ...]], Ball]:
    """As :func:`compile_ball`, for several variables: the function takes a tuple of balls/series.

    ``real_analytic=True`` also accepts :data:`REAL_ANALYTIC` (atan, tanh, tan, log, sqrt): for real
    balls and real series only (never acb), where a singularity inside the ball gives nan.
    """
    expr = sp.sympify(expr)
    extra = expr.free_symbols - set(variables)
    if extra:
        raise ExpressionError(f"{where} = {expr}: depends on {sorted(map(str, extra))}; allowed: "
                              f"{', '.join(map(str, variables))}")
    return _Compiler(tuple(variables), where, expr, real_analytic=real_analytic).build(expr)


def eval_constant(expr: sp.Expr, *, where: str = "constant", real_analytic: bool = False) -> arb:
    """A ball enclosing the sympy constant ``expr``.

    ``real_analytic=True`` also accepts :data:`REAL_ANALYTIC` (log, atan, ...): a constant is a point on
    the real axis, where a value outside a function's domain gives a non-finite ball (signed neither way).
    """
    expr = sp.sympify(expr)
    if expr.free_symbols:
        raise ExpressionError(f"{where} = {expr}: must be a constant")
    return _Compiler((sp.Dummy(),), where, expr, real_analytic=real_analytic).build(expr)(arb(0))


class _Compiler:
    """Builds closures bottom-up; one variable: f(x), several: f((x_0, x_1, ...))."""

    def __init__(self, variables: tuple[sp.Symbol, ...], where: str, whole: sp.Expr, *,
                 real_analytic: bool = False) -> None:
        self.variables, self.where, self.whole = variables, where, whole
        self.real_analytic = real_analytic

    def fail(self, node: sp.Expr) -> ExpressionError:
        allowed = ALLOWED + REAL_ANALYTIC if self.real_analytic else ALLOWED
        return ExpressionError(f"{self.where} = {self.whole}: the node {type(node).__name__} ({node}) is outside "
                               f"the certified whitelist", fix=f"certified evaluation supports {', '.join(allowed)}")

    def build(self, node: sp.Expr) -> BallFn:
        if node in self.variables:
            if len(self.variables) == 1:
                return lambda x: x
            idx = self.variables.index(node)
            return lambda xs, _i=idx: xs[_i]
        if node.is_Number:
            if not (node.is_Integer or node.is_Rational or node.is_Float):
                raise self.fail(node)
            c = node
            return lambda x: exact_arb(c)  # rebuilt per call: exact, independent of the precision
        if node is sp.pi:
            return lambda x: arb.pi()
        if node is sp.E:
            return lambda x: arb(1).exp()
        if isinstance(node, sp.Add):
            parts = [self.build(a) for a in node.args]

            def add(x: Ball) -> Ball:
                out = parts[0](x)
                for p in parts[1:]:
                    out = out + p(x)
                return out
            return add
        if isinstance(node, sp.Mul):
            parts = [self.build(a) for a in node.args]

            def mul(x: Ball) -> Ball:
                out = parts[0](x)
                for p in parts[1:]:
                    out = out * p(x)
                return out
            return mul
        if isinstance(node, sp.Pow):
            return self.power(node)
        for fn, name in _UNARY.items():
            if isinstance(node, fn):
                inner = self.build(node.args[0])
                return lambda x, _n=name, _i=inner: _apply(_n, _i(x))
        if self.real_analytic:
            for fn, name in _UNARY_REAL.items():
                if isinstance(node, fn):
                    inner = self.build(node.args[0])
                    return lambda x, _n=name, _i=inner: _apply(_n, _i(x))
        raise self.fail(node)

    def power(self, node: sp.Pow) -> BallFn:
        base, ex = node.args
        if ex.is_Integer:
            b, k = self.build(base), int(ex)
            if k >= 0:
                return lambda x: b(x) ** k
            return lambda x: 1 / (b(x) ** (-k))
        if ex.is_Rational and not base.free_symbols:
            val = eval_constant(base, where=self.where)
            if not val > 0:
                raise ExpressionError(f"{self.where} = {self.whole}: {base} to the power {ex} needs a positive base")
            b, e = self.build(base), ex
            return lambda x: b(x) ** exact_arb(e)
        if ex.is_Rational and self.real_analytic:
            b, p, q = self.build(base), int(ex.p), int(ex.q)
            if q == 2:  # sqrt: exact for balls and series; sqrt of a ball reaching 0 or below is nan
                return lambda x: b(x).sqrt() ** p if p > 0 else 1 / (b(x).sqrt() ** (-p))
            return lambda x: _positive_power(b(x), exact_arb(ex))
        raise self.fail(node)


def _apply(name: str, value: Ball) -> Ball:
    if isinstance(value, arb_series) and name in ("sinh", "cosh", "tanh"):
        return _hyperbolic_series(name, value)  # arb_series has exp but not these three
    return getattr(value, name)()


def _hyperbolic_series(name: str, s: arb_series) -> arb_series:
    """sinh, cosh, tanh of a series from exp; nan (nothing enclosed, as a pole's) where exp's ball is too
    wide to divide by (a steep tanh(v/eps) on a wide box: flint refuses a denominator whose leading ball
    holds 0 or is not finite)."""
    try:
        if name == "tanh":
            return 1 - 2 / ((s * 2).exp() + 1)
        e = s.exp()
        inv = 1 / e
        return (e - inv) / 2 if name == "sinh" else (e + inv) / 2
    except ValueError:
        return s * arb("nan")


def _positive_power(value: Ball, exponent: arb) -> Ball:
    """value ** exponent for a positive base; nan where the base ball reaches 0 or below."""
    if isinstance(value, arb_series):
        c0 = value.coeffs()[0] if value.coeffs() else arb(0)
        if not c0 > 0:
            return value * arb("nan")
        return (value.log() * exponent).exp()
    if isinstance(value, arb) and not value > 0:
        return arb("nan")
    return value ** exponent


def ball_dict(x: arb) -> dict[str, float]:
    """A ball as {"mid": float, "rad": float} that still contains the exact ball.

    The float midpoint is rounded to nearest; the float radius covers the ball's radius plus that
    rounding, rounded up one ulp, so the interval [mid - rad, mid + rad] of floats contains ``x``.
    """
    if isinstance(x, acb):
        raise TypeError("ball_dict takes real balls; split acb into real and imag")
    if not x.is_finite():
        return {"mid": float("nan"), "rad": float("inf")}
    m = float(x.mid())
    r = float((x - arb(m)).abs_upper())
    return {"mid": m, "rad": math.nextafter(r, math.inf)}


def coefficient_values(value: Ball, length: int) -> list[arb]:
    """The first ``length`` Taylor coefficients of a series value (a constant is a constant series)."""
    if isinstance(value, arb_series):
        # a series shorter than asked for was truncated by flint.ctx.cap: padding it with zeros would
        # silently drop terms, so this is a bug of the caller, not a result
        assert value.prec >= length, f"series of length {value.prec} < {length}: raise flint.ctx.cap"
        c = list(value.coeffs())
        return (c + [arb(0)] * length)[:length]
    assert isinstance(value, arb), type(value)
    return [value] + [arb(0)] * (length - 1)
