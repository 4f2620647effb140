"""Soundness and tightness of the interval enclosures, and the branch and bound built on them."""

from __future__ import annotations

import math

import mpmath
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from proofs_check.certified.interval import (
    INF,
    Box,
    Interval,
    UnsupportedExpression,
    compile_expr,
    constant_interval,
    cover,
    domain_boxes,
    minimize,
    round_down,
    round_up,
)
from proofs_check.symbols import T, V

mpmath.mp.dps = 40  # the reference values: 40 digits, far beyond the enclosures' double endpoints

finite = st.floats(min_value=-50, max_value=50, allow_nan=False, allow_infinity=False)


@st.composite
def interval_and_point(draw):
    a, b = sorted((draw(finite), draw(finite)))
    x = draw(st.floats(min_value=a, max_value=b)) if a < b else a
    return Interval(a, b), x


# each: sympy function of v, mpmath reference, domain condition on the interval (None: all)
UNARY = [
    (sp.sin(V), mpmath.sin, None),
    (sp.cos(V), mpmath.cos, None),
    (sp.exp(V / 5), lambda x: mpmath.exp(x / 5), None),
    (sp.atan(V), mpmath.atan, None),
    (sp.tanh(V), mpmath.tanh, None),
    (sp.sinh(V / 5), lambda x: mpmath.sinh(x / 5), None),
    (sp.cosh(V / 5), lambda x: mpmath.cosh(x / 5), None),
    (sp.Abs(V), abs, None),
    (V**2, lambda x: x**2, None),
    (V**3, lambda x: x**3, None),
    (sp.tanh(V) ** 2, lambda x: mpmath.tanh(x) ** 2, None),
    (1 / (1 + V**2), lambda x: 1 / (1 + x**2), None),
    (sp.log(V), mpmath.log, lambda iv: iv.lo > 0),
    (sp.sqrt(V), mpmath.sqrt, lambda iv: iv.lo >= 0),
    (V ** sp.Rational(-3, 2), lambda x: x ** mpmath.mpf(-1.5), lambda iv: iv.lo > 0),
    (sp.tan(V / 40), lambda x: mpmath.tan(x / 40), None),
    ((2 * V - 1) * sp.exp(-(V - sp.sqrt(2)) ** 2), lambda x: (2 * x - 1) * mpmath.exp(-(x - mpmath.sqrt(2)) ** 2), None),
]


@pytest.mark.parametrize("expr,ref,domain", UNARY, ids=[str(u[0]) for u in UNARY])
@settings(max_examples=150, deadline=None, derandomize=True)
@given(data=interval_and_point())
def test_enclosure_contains_exact_value(expr, ref, domain, data):
    iv, x = data
    # a drawn interval that leaves the domain is discarded (the flag tests below cover that case)
    assume(domain is None or domain(iv))
    enc = compile_expr(expr)
    val, flags = enc(Interval(0.0), iv)
    exact = ref(mpmath.mpf(x))
    assert flags.defined
    assert mpmath.mpf(val.lo) <= exact <= mpmath.mpf(val.hi), (iv, x, val)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(a=interval_and_point(), b=interval_and_point())
def test_arithmetic_contains_exact_value(a, b):
    (ia, x), (ib, y) = a, b
    X, Y = mpmath.mpf(x), mpmath.mpf(y)
    for op, ref in ((Interval.__add__, X + Y), (Interval.__sub__, X - Y), (Interval.__mul__, X * Y)):
        r = op(ia, ib)
        assert mpmath.mpf(r.lo) <= ref <= mpmath.mpf(r.hi)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(x=finite, y=finite)
def test_outward_rounding_brackets_a_rounded_operation(x, y):
    # one ulp outward of a correctly rounded sum or product contains the exact value
    for rounded, exact in ((x + y, mpmath.mpf(x) + mpmath.mpf(y)), (x * y, mpmath.mpf(x) * mpmath.mpf(y))):
        assert mpmath.mpf(round_down(rounded)) <= exact <= mpmath.mpf(round_up(rounded))
    assert round_down(x) < x < round_up(x)
    assert round_down(-INF) == -INF and round_up(INF) == INF


def test_enclosures_are_tight_where_it_matters():
    sq, _ = compile_expr(V**2)(Interval(0.0), Interval(-1.0, 2.0))
    assert sq.lo == 0.0 and sq.hi == pytest.approx(4.0, rel=1e-15, abs=0)
    s, _ = compile_expr(sp.sin(V))(Interval(0.0), Interval(1.0, 2.0))  # contains the maximum at pi/2
    assert s.hi == 1.0 and s.lo == pytest.approx(math.sin(1.0), rel=1e-14, abs=0)
    zero, _ = compile_expr(3 * V**2)(Interval(0.0), Interval(0.0, 1.0))
    assert zero.lo == 0.0  # exact zero kept: sign decisions at v = 0 need it


def test_tails_in_extended_arithmetic():
    R = 16.0
    tail = Interval(R, INF)
    th, fl = compile_expr(sp.tanh(V / 10))(Interval(0.0), tail)
    assert fl.defined and th.lo >= math.tanh(1.6) - 1e-15 and th.hi == 1.0
    d, _ = compile_expr(sp.diff(sp.atan(V) * (5 - sp.atan(V)) / 4, V))(Interval(0.0), tail)
    assert d.lo >= 0.0 and d.hi <= 5 / (4 * (1 + R * R)) + 1e-12  # the together form fixes dependency
    cubic, _ = compile_expr(3 * V**2 - 2 * V + 1)(Interval(0.0), tail)  # Horner form avoids inf - inf
    assert cubic.lo > 0 and cubic.hi == INF


def test_flags_mark_undefined_and_discontinuous_boxes():
    box = (Interval(0.0), Interval(-1.0, 1.0))
    assert not compile_expr(1 / V)(*box)[1].defined
    assert not compile_expr(sp.log(V + 1))(*box)[1].defined
    assert not compile_expr(sp.sign(V))(*box)[1].continuous
    assert compile_expr(sp.Abs(V))(*box)[1].continuous
    assert compile_expr(sp.sign(V))(Interval(0.0), Interval(0.5, 1.0))[1].continuous


def test_constants_are_enclosed():
    pi = constant_interval(sp.pi)
    assert pi.lo < math.pi < pi.hi or pi.lo <= math.pi <= pi.hi
    third = constant_interval(sp.Rational(1, 3))
    assert mpmath.mpf(third.lo) <= mpmath.mpf(1) / 3 <= mpmath.mpf(third.hi)
    with pytest.raises(UnsupportedExpression):
        compile_expr(sp.Symbol("x") * V)


def test_minimize_brackets_a_known_minimum():
    # (v - 1/3)^2 (1 + t) + 2 + sin(2 pi t): min 1 at (t, v) = (3/4, 1/3)
    f = compile_expr((V - sp.Rational(1, 3)) ** 2 * (1 + T) + 2 + sp.sin(2 * sp.pi * T))
    m = minimize(f, domain_boxes(1.0, 4.0), tol=1e-6, max_boxes=20000, min_t=1e-12, min_v=1e-12)
    assert m.converged and m.lower <= 1.0 <= m.upper and m.upper - m.lower <= 1e-6
    # the same search detects a deliberately lowered minimum (an altered statement)
    dip = sp.exp(-((V - sp.sqrt(2) / 4) * 10**3) ** 2) / 2  # a narrow dip near the minimum, 1e-3 wide
    g = compile_expr((V - sp.Rational(1, 3)) ** 2 * (1 + T) + 2 + sp.sin(2 * sp.pi * T) - dip)
    m2 = minimize(g, domain_boxes(1.0, 4.0), tol=1e-3, max_boxes=20000, min_t=1e-12, min_v=1e-12)
    assert m2.lower <= 0.5007 <= m2.upper < 0.501


def test_cover_certifies_or_isolates():
    def positive(expr):
        enc = compile_expr(expr)
        return lambda b: (lambda r: r[1].defined and r[0].lo > 0)(enc(b.t, b.v))

    boxes = [Box(Interval(0.0), Interval(-INF, INF))]
    opts = dict(max_boxes=4000, min_t=1e-9, min_v=1e-9, t_scale=1.0, v_scale=1.0, use_t=False)
    assert cover(positive(V**2 + 1), boxes, **opts).complete
    bad = cover(positive(V**2 + 1 - 20 * sp.exp(-(V - sp.pi) ** 2 * 10**6)), boxes, **opts)
    assert not bad.complete
    assert any(b.v.lo <= math.pi + 1e-2 and b.v.hi >= math.pi - 1e-2 for b in bad.unresolved)


def test_exponential_decay_bounds_polynomial_growth_on_tails():
    expr = (2 * V - 1) * (V + 3) * sp.exp(-((V - sp.sqrt(2)) ** 2))
    enc = compile_expr(expr)
    f = sp.lambdify(V, expr, modules="mpmath")
    for box in (Interval(3.0, INF), Interval(-INF, -4.0)):
        val, fl = enc(Interval(0.0), box)
        assert fl.defined and math.isfinite(val.lo) and math.isfinite(val.hi)
        for x in (box.mid, box.mid * 1.5, box.mid * 10):
            assert mpmath.mpf(val.lo) <= f(mpmath.mpf(x)) <= mpmath.mpf(val.hi)
    # growth that exp(-v) does not beat on the box: no finite bound may be claimed
    wide, _ = compile_expr(sp.exp(V) * V)(Interval(0.0), Interval(1.0, INF))
    assert wide.hi == INF
