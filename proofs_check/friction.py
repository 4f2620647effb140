"""Friction laws F_i(t, v): each a sympy expression in ``t`` and ``v`` with its numeric twin.

The numeric forms are generated from the sympy expression by ``lambdify`` (written once), together
with the derivative dF/dv used by the variational equations. The library holds the laws the paper
names and a few that users extending the model ask for.

Paper: hyp:A1-hyp:A4, hyp:Dfric, eq:viscous; Example ex:resonance for the smooth dry-friction law.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from proofs_check.symbols import T, V  # the only free symbols of a friction law

NumericLaw = Callable[[float, np.ndarray], np.ndarray]


def _lambdify(expr: sp.Expr) -> NumericLaw:
    fn = sp.lambdify((T, V), expr, modules="numpy")

    def call(t: float, v: np.ndarray) -> np.ndarray:
        # broadcast: constants lambdify to scalars
        return np.broadcast_to(np.asarray(fn(t, v), dtype=float), np.shape(v))

    return call


def _ae_derivative(expr: sp.Expr) -> sp.Expr:
    """dF/dv almost everywhere: sympy's derivative with the point masses of sign/Heaviside dropped.

    d/dv sign(v) = 2 DiracDelta(v), which numpy cannot evaluate; the a.e. derivative (the one the
    variational equations use off the kinks) is 0 there.
    """
    d = sp.diff(expr, V)
    return d.replace(sp.DiracDelta, lambda *args: sp.S.Zero) if d.has(sp.DiracDelta) else d


#: compiled numeric twins kept per expression: lambdify costs milliseconds, and sweeps, drawn
#: models and chains of identical blocks build the same law many times
NUMERIC_CACHE_SIZE = 4096


@functools.lru_cache(maxsize=NUMERIC_CACHE_SIZE)
def _numeric_pair(expr: sp.Expr) -> tuple[NumericLaw, NumericLaw]:
    """(F, dF/dv) lambdified; pure functions of the expression, so safe to share between laws."""
    return _lambdify(expr), _lambdify(_ae_derivative(expr))


@dataclass(frozen=True)
class FrictionLaw:
    """A scalar friction law F(t, v), the force being -F (the paper's sign convention).

    Parameters
    ----------
    expr: sympy expression in ``T`` and ``V`` only.
    name: short label used in reports.
    """

    expr: sp.Expr
    name: str = ""
    # the numeric twins, compiled on first numeric use: a law used only symbolically (most claim
    # checks, drawn models in symbolic properties) never pays for lambdify
    _f: NumericLaw | None = field(init=False, repr=False, compare=False, default=None)
    _df: NumericLaw | None = field(init=False, repr=False, compare=False, default=None)

    def __post_init__(self) -> None:
        expr = sp.sympify(self.expr)  # a sympy object already; sympify only wraps Python numbers
        assert expr.free_symbols <= {T, V}, expr.free_symbols
        object.__setattr__(self, "expr", expr)
        if not self.name:
            object.__setattr__(self, "name", str(expr))

    def __getstate__(self) -> dict:
        """The state a pickle carries: the law, without its compiled twins (rebuilt on first use)."""
        return {**self.__dict__, "_f": None, "_df": None}

    def _compile(self) -> tuple[NumericLaw, NumericLaw]:
        f, df = _numeric_pair(self.expr)
        object.__setattr__(self, "_f", f)
        object.__setattr__(self, "_df", df)
        return f, df

    def __call__(self, t: float, v: np.ndarray) -> np.ndarray:
        """F(t, v), elementwise in v."""
        f = self._f if self._f is not None else self._compile()[0]
        return f(t, v)

    def dv(self, t: float, v: np.ndarray) -> np.ndarray:
        """dF/dv(t, v), elementwise in v (sympy's derivative; Abs and sign differentiate a.e.)."""
        df = self._df if self._df is not None else self._compile()[1]
        return df(t, v)

    @property
    def is_viscous(self) -> bool:
        """True when F(t, v) = mu(t) v (eq:viscous)."""
        return _vanishes(sp.diff(self.expr, V, 2)) and _vanishes(self.expr.subs(V, 0))

    def viscous_coefficient(self) -> sp.Expr:
        """mu(t) for a viscous law (eq:viscous)."""
        assert self.is_viscous
        return sp.simplify(sp.diff(self.expr, V))

    def latex(self) -> str:
        return sp.latex(self.expr)


#: (t, v) where a law's expression is evaluated before any simplify: a value shown nonzero there settles
#: "not identically 0" (simplify of tanh(10^9 v)'' rewrites it in exp(v)^(2 10^9) and fills the memory)
_PROBE_POINTS = ((sp.Rational(1, 7), sp.Rational(3, 10)), (sp.Rational(5, 11), sp.Rational(-2, 3)),
                 (sp.Rational(2, 3), sp.Rational(1, 10**6)), (sp.Rational(1, 3), sp.Integer(5)),
                 (sp.Rational(3, 7), sp.Rational(1, 10**12)))


def _vanishes(e: sp.Expr) -> bool:
    """Is ``e`` (in t, v) identically 0?  Exact zeros first; an expression with a value shown nonzero at a
    probe point (evalf with its accuracy tracked, ``strict``) is not; only the rest, 0 at every probe, go
    to simplify (disguised zeros such as sin(t)^2 v + cos(t)^2 v - v). False also means "not shown": a
    non-polynomial expression that no probe could evaluate is not handed to simplify."""
    if e == 0:
        return True
    evaluated = False
    for t0, v0 in _PROBE_POINTS:
        try:
            value = sp.N(e.subs({T: t0, V: v0}), 15, strict=True)
        except (sp.core.evalf.PrecisionExhausted, ValueError, TypeError, ZeroDivisionError, OverflowError):
            continue
        evaluated = True
        if value.is_number and value.is_zero is False and value.is_finite:
            return False
    if not evaluated and not e.is_polynomial(V):
        # no probe could be evaluated to its accuracy (tanh(10^9 v)^2 - 1 cancels 10^8 digits): simplify
        # would rewrite it in exp(v)^(2 10^9); "not shown to vanish"
        return False
    return sp.simplify(e) == 0


def viscous(mu: sp.Expr | float) -> FrictionLaw:
    """mu(t) v, time-dependent viscous friction (eq:viscous)."""
    return FrictionLaw(sp.sympify(mu) * V, name="viscous")


def linear_cubic(mu: sp.Expr | float, c: sp.Expr | float) -> FrictionLaw:
    """mu(t) v + c v^3; strongly monotone with constant min mu when c >= 0."""
    return FrictionLaw(sp.sympify(mu) * V + sp.sympify(c) * V**3, name="linear+cubic")


def saturating(mu: sp.Expr | float, a: sp.Expr | float, eps: sp.Expr | float) -> FrictionLaw:
    """mu v + a tanh(v / eps): viscous plus a smooth saturation (a regularised dry friction)."""
    return FrictionLaw(sp.sympify(mu) * V + sp.sympify(a) * sp.tanh(V / sp.sympify(eps)), name="linear+tanh")


def smooth_dry() -> FrictionLaw:
    """(1/4) atan(v) (5 - atan(v)): the bounded law of Example ex:resonance; violates hyp:A4."""
    return FrictionLaw(sp.Rational(1, 4) * sp.atan(V) * (5 - sp.atan(V)), name="smooth dry (ex:resonance)")


def directional(forward: sp.Expr | float, backward: sp.Expr | float) -> FrictionLaw:
    """Anisotropic viscous friction: ``forward * v`` for v > 0, ``backward * v`` for v < 0.

    Written as ((a + b)/2) v + ((a - b)/2) |v|; strongly monotone with constant min(a, b). A chain of
    such blocks is competent even with constant coefficients (contrast prop:incomp).
    """
    a, b = sp.sympify(forward), sp.sympify(backward)
    return FrictionLaw((a + b) / 2 * V + (a - b) / 2 * sp.Abs(V), name="directional")


def smooth_directional(mu: sp.Expr | float, b: sp.Expr | float, eps: sp.Expr | float) -> FrictionLaw:
    """v (mu + b tanh(v / eps)): a smooth anisotropic law, stronger for v > 0 when b > 0."""
    return FrictionLaw(V * (sp.sympify(mu) + sp.sympify(b) * sp.tanh(V / sp.sympify(eps))), name="smooth directional")
