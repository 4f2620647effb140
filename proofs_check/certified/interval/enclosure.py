"""Sympy expressions compiled to interval evaluators on boxes (t_box, v_box).

:func:`compile_expr` turns a sympy expression of the whitelist grammar (proofs_check.expressions)
into an :class:`Enclosure`, an evaluator ``(t_box, v_box) -> Interval`` that also records, per
evaluation, whether the expression is certainly defined (no denominator, log or root argument
meeting its boundary) and certainly continuous (no ``sign`` of an argument that may vanish) on the
box; :func:`constant_interval` encloses a constant.

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp
from flint import arb, fmpq

from proofs_check.certified.interval.arithmetic import Flags, Interval, NotANumber, _hi, _lo, round_down, round_up
from proofs_check.certified.interval.elementary import (
    _abs,
    _atan,
    _cosh,
    _exp,
    _heaviside,
    _int_pow,
    _log,
    _real_pow,
    _recip,
    _sign,
    _sin_shifted,
    _sinh,
    _tan,
    _tanh,
)
from proofs_check.symbols import T, V


class UnsupportedExpression(ValueError):
    """The expression uses a construct the interval evaluator cannot enclose soundly."""


Node = Callable[[tuple[Interval, Interval], Flags], Interval]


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
