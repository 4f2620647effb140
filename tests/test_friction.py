"""Friction laws (proofs_check/friction.py): each sympy form, its numeric twin, the library's laws."""

from __future__ import annotations

import numpy as np
import pytest
import strategies as S
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from proofs_check.friction import (
    FrictionLaw,
    directional,
    linear_cubic,
    saturating,
    smooth_directional,
    smooth_dry,
    viscous,
)
from proofs_check.symbols import T, V

MU = 2 + sp.sin(2 * sp.pi * T)

LIBRARY = [
    (viscous(MU), MU * V),
    (linear_cubic(MU, sp.Rational(1, 3)), MU * V + V**3 / 3),
    (saturating(MU, 2, sp.Rational(1, 10)), MU * V + 2 * sp.tanh(10 * V)),
    (smooth_dry(), sp.atan(V) * (5 - sp.atan(V)) / 4),
    (directional(2, 4), 3 * V - sp.Abs(V)),
    (smooth_directional(1, sp.Rational(1, 2), 1), V * (1 + sp.tanh(V) / 2)),
]
IDS = ["viscous", "cubic", "tanh", "smooth_dry", "directional", "smooth_directional"]


@pytest.mark.parametrize(("law", "expected"), LIBRARY, ids=IDS)
def test_library_expressions(law: FrictionLaw, expected: sp.Expr) -> None:
    assert sp.simplify(law.expr - expected) == 0
    assert law.expr.free_symbols <= {T, V}
    assert law.name and law.latex() == sp.latex(law.expr)


@pytest.mark.parametrize(("law", "expected"), LIBRARY, ids=IDS)
def test_library_satisfies_A3(law: FrictionLaw, expected: sp.Expr) -> None:
    """Paper: hyp:A3, F_i(t, 0) = 0."""
    assert sp.simplify(law.expr.subs(V, 0)) == 0
    np.testing.assert_array_equal(law(0.37, np.zeros(3)), np.zeros(3))


def _pointwise(expr: sp.Expr, t: float, v: float) -> float:
    return float(expr.subs({T: sp.Float(t, 30), V: sp.Float(v, 30)}).evalf(30))


@given(st.one_of(S.friction_laws(period=sp.Integer(2)), S.non_monotone_friction_laws()),
       st.floats(0.0, 2.0), st.lists(st.floats(-20.0, 20.0), min_size=1, max_size=5))
def test_numeric_twin_equals_sympy(law: FrictionLaw, t: float, vs: list[float]) -> None:
    """The lambdified F and dF/dv agree with sympy's F and diff(F, v) evaluated at 30 digits."""
    v = np.array(vs)
    got = law(t, v)
    assert got.shape == v.shape
    want = np.array([_pointwise(law.expr, t, x) for x in vs])
    # double evaluation of a few elementary functions: ~1e-15 relative to the terms' size
    size = 1.0 + np.abs(want) + np.abs(v) ** 3 * 3
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-13 * np.max(size))
    dexpr = sp.diff(law.expr, V)
    off_kinks = [x for x in vs if abs(x) > 1e-9]  # |v| differentiates to sign(v): skip v = 0
    if off_kinks:
        dwant = np.array([_pointwise(dexpr, t, x) for x in off_kinks])
        np.testing.assert_allclose(law.dv(t, np.array(off_kinks)), dwant, rtol=1e-12, atol=1e-13 * np.max(size))


def test_constant_law_broadcasts() -> None:
    law = FrictionLaw(sp.Integer(0))
    out = law(0.0, np.ones((3, 4)))
    assert out.shape == (3, 4) and not np.any(out)
    assert law.dv(0.0, np.ones(5)).shape == (5,)


def test_sign_law_has_an_ae_derivative() -> None:
    # d/dv sign(v) = 2 DiracDelta(v): the numeric derivative is the a.e. one (regression: NameError)
    law = FrictionLaw(V + sp.sign(V) / 2)
    np.testing.assert_array_equal(law.dv(0.0, np.array([-2.0, -0.1, 0.3, 5.0])), np.ones(4))
    np.testing.assert_array_equal(law(0.0, np.array([-2.0, 0.0, 2.0])), [-2.5, 0.0, 2.5])


def test_directional_is_piecewise_linear() -> None:
    a, b = sp.Rational(3, 2), sp.Integer(5)
    law = directional(a, b)
    p = sp.Symbol("p", positive=True)
    assert sp.simplify(law.expr.subs(V, p) - a * p) == 0
    assert sp.simplify(law.expr.subs(V, -p) - (-b * p)) == 0
    np.testing.assert_allclose(law.dv(0.0, np.array([-1.0, 1.0])), [5.0, 1.5], rtol=1e-15)


@pytest.mark.parametrize(("law", "viscous_", "mu"), [
    (viscous(MU), True, MU),
    (viscous(3), True, sp.Integer(3)),
    (directional(2, 2), True, sp.Integer(2)),
    (linear_cubic(MU, 1), False, None),
    (linear_cubic(MU, 0), True, MU),
    (saturating(1, 1, 1), False, None),
    (directional(2, 4), False, None),
    (smooth_dry(), False, None),
    (FrictionLaw(MU * V + 1), False, None),  # affine, not viscous: F(t, 0) != 0
])
def test_is_viscous(law: FrictionLaw, viscous_: bool, mu) -> None:
    """Paper: eq:viscous, F(t, v) = mu(t) v."""
    assert law.is_viscous is viscous_
    if viscous_:
        assert sp.simplify(law.viscous_coefficient() - mu) == 0


def test_laws_compare_by_expression() -> None:
    # the model groups blocks by law; equal expressions must be equal laws whatever their numeric twin
    assert viscous(2) == viscous(2)
    assert viscous(2) != viscous(3)
    assert hash(viscous(MU)) == hash(viscous(MU))


def test_default_name_is_the_expression() -> None:
    assert FrictionLaw(2 * V).name == "2*v"


def test_smooth_dry_is_bounded_and_violates_A4() -> None:
    """Paper: ex:resonance: the law is bounded, |F| <= 5 pi/8 + pi^2/16 (half of alpha), so (A4) fails."""
    law = smooth_dry()
    top = sp.limit(law.expr, V, sp.oo)
    bottom = sp.limit(law.expr, V, -sp.oo)
    assert sp.simplify(top - (5 * sp.pi / 8 - sp.pi**2 / 16)) == 0
    assert sp.simplify(bottom + (5 * sp.pi / 8 + sp.pi**2 / 16)) == 0
    # the derivative (5 - 2 atan v) / (4 (1 + v^2)) -> 0: no mu_hat > 0 bounds it below
    assert sp.limit(sp.diff(law.expr, V), V, sp.oo) == 0
    # and hyp:Dfric holds: F(v) v >= 0 (atan v has the sign of v and 5 - atan v > 0)
    vs = np.linspace(-1e3, 1e3, 20001)
    assert np.all(law(0.0, vs) * vs >= 0)
