"""The strategies produce only what they promise (tests/strategies.py).

A property test drawing from a strategy that silently produced, say, non-monotone laws would prove
nothing, so each promise is checked here: strong monotonicity with the stated mu_hat (and that no
larger constant works), violation of (A4) by the non-monotone laws, SPD stiffness, T-periodic rest
lengths, the corrected hyp:stiffbody for stiff_models.
"""

from __future__ import annotations

import numpy as np
import pytest
import strategies as S
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from proofs_check.symbols import T, V

# The dense grid of the monotonicity check: t includes T/4 and 3T/4 (extrema of sin(2 pi t/T)), v
# includes 0 and reaches |v| = 1e3 where tanh saturation has decayed to its infimum slope.
_T_FRACTIONS = np.linspace(0.0, 1.0, 41)
_V_GRID = np.concatenate([np.linspace(-10.0, 10.0, 201), [-1e3, -50.0, 1e-3, 50.0, 1e3]])
# Relative slack of the monotonicity inequality: the difference quotient of doubles at |v - w| >= 1e-3
# with |F| <= ~1e9 (cubic at 1e3) loses at most ~1e-16 * 1e9 / 1e-3 ~ 1e-4 absolute; we compare
# relative to the quotient's size, so 1e-9 relative plus that absolute floor is ample and still
# detects a mu_hat wrong by more than one part in a million.
_REL = 1e-9


def _quotients(law, t: float, vs: np.ndarray, ws: np.ndarray) -> np.ndarray:
    """(F(t, v) - F(t, w)) / (v - w) for v != w."""
    fv, fw = law(t, vs), law(t, ws)
    return (fv - fw) / (vs - ws)


def _pairs(extra: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    grid = np.concatenate([_V_GRID, extra])
    v, w = np.meshgrid(grid, grid, indexing="ij")
    keep = np.abs(v - w) >= 0.999e-3  # keeps the pair (1e-3, 0), where the cubic's slope is ~mu_hat
    return v[keep], w[keep]


@given(S.friction_laws_with_constant(period=sp.Integer(2)),
       st.lists(st.floats(-20, 20), min_size=4, max_size=4), st.floats(0, 2))
def test_monotone_laws_satisfy_A4_with_stated_constant(pair, extra_v, extra_t) -> None:
    law, mu_hat = pair
    assert mu_hat > 0
    vs, ws = _pairs(np.array(extra_v))
    worst = np.inf
    for t in list(2.0 * _T_FRACTIONS) + [extra_t]:
        q = _quotients(law, t, vs, ws)
        scale = np.abs(law(t, vs)) + np.abs(law(t, ws))
        floor = float(mu_hat) * (1 - _REL) - 1e-16 * scale / np.abs(vs - ws)
        assert np.all(q >= floor), (law.expr, float(mu_hat), float(np.min(q - floor)))
        worst = min(worst, float(np.min(q)))
    # mu_hat is the best constant: the quotients come within 2% of it somewhere on the grid
    # (viscous/cubic: at v ~ 0, t = 3T/4 or T/4; tanh: at |v| ~ 1e3; directional: on one side)
    assert worst <= float(mu_hat) * 1.02, (law.expr, float(mu_hat), worst)


@given(S.friction_laws(period=2 * sp.pi))
def test_monotone_laws_satisfy_A1_A3(law) -> None:
    # A3: F(t, 0) = 0 exactly; A1: T-periodic in t, exactly
    assert sp.simplify(law.expr.subs(V, 0)) == 0
    assert sp.expand(law.expr.subs(T, T + 2 * sp.pi) - law.expr) == 0
    assert law.expr.free_symbols <= {T, V}


@given(S.lipschitz_friction_laws(period=sp.Integer(1)))
def test_lipschitz_laws_state_their_constant(triple) -> None:
    law, mu_hat, lip = triple
    assert 0 < mu_hat <= lip
    # C_f = sup |dF/dv|; the sup is at v = 0 (tanh) or anywhere (viscous, directional), t on the grid
    ts = _T_FRACTIONS
    vs = np.linspace(-5.0, 5.0, 401)  # includes 0
    slopes = np.array([law.dv(t, vs) for t in ts])
    assert np.max(np.abs(slopes)) <= float(lip) * (1 + 1e-12)
    assert np.max(np.abs(slopes)) >= float(lip) * (1 - 1e-9)  # it is the sup, not a loose bound


@given(S.non_monotone_friction_laws())
def test_non_monotone_laws_violate_A4(law) -> None:
    assert sp.simplify(law.expr.subs(V, 0)) == 0  # (A3) still holds
    # a pair of far-apart (bounded laws) or nearby (negative slope) velocities with a quotient below
    # 1e-3: (A4) fails for every mu_hat >= 1e-3, and the laws' scales make 1e-3 tiny
    vs = np.array([1e5, 1e3, 0.1, 0.5])
    ws = np.array([-1e5, -1e3, -0.1, -0.5])
    assert float(np.min(_quotients(law, 0.0, vs, ws))) < 1e-3, law.expr


@pytest.mark.parametrize("n", [2, 3, 5, 8])
@given(data=st.data())
def test_stiffness_matrices_are_spd(n, data) -> None:
    floor = data.draw(st.sampled_from([None, sp.Rational(3, 7), sp.Integer(25)]))
    k = data.draw(S.stiffness_matrices(n, min_eigenvalue=floor))
    mat = sp.ImmutableMatrix(k * sp.eye(n - 1)) if not isinstance(k, sp.MatrixBase) else k
    assert mat.shape == (n - 1, n - 1)
    assert mat == mat.T
    assert mat.is_positive_definite  # exact for rational entries (sympy's Cholesky-type test)
    eig_min = float(np.linalg.eigvalsh(np.array(mat, dtype=float))[0])
    bound = 0.5 if floor is None else float(floor)
    assert eig_min >= bound * (1 - 1e-12)


@pytest.mark.parametrize("period", S.PERIODS, ids=str)
@given(data=st.data())
def test_rest_lengths_are_T_periodic(period, data) -> None:
    n = data.draw(st.integers(2, 6))
    Ls = data.draw(S.rest_lengths(n, period))
    assert len(Ls) == n - 1
    t = data.draw(st.floats(-10, 10))
    for L in Ls:
        assert L.free_symbols <= {T}
        assert sp.simplify(sp.expand(L.subs(T, T + period) - L)) == 0
        f = sp.lambdify(T, L)
        np.testing.assert_allclose(f(t + float(period)), f(t), rtol=0, atol=1e-12)


@given(S.crawler_models(min_n=3, max_n=5, equal_masses=True))
def test_crawler_models_respect_arguments(model) -> None:
    assert 3 <= model.n <= 5
    assert len(set(model.masses)) == 1
    assert len(model.friction) == model.n and len(model.rest_length_exprs) == model.n - 1


@given(S.viscous_models(max_n=4))
def test_viscous_models_are_viscous_with_positive_minimum(model) -> None:
    ts = np.linspace(0.0, model.T, 41)
    for law in model.friction:
        assert law.is_viscous
        mu = sp.lambdify(T, law.viscous_coefficient())
        assert np.min(np.broadcast_to(mu(ts), ts.shape)) > 0


@given(S.stiff_models_with_lipschitz(max_n=8))
def test_stiff_models_satisfy_corrected_stiffbody(pair) -> None:
    model, lip = pair
    assert len(set(model.masses)) == 1
    assert len({law.expr for law in model.friction}) == 1
    k = float(np.linalg.eigvalsh(model.Ash)[0])
    bound = S.stiff_bound(k, model.n)
    vs = np.linspace(-5.0, 5.0, 401)
    sup_slope = max(float(np.max(np.abs(model.friction[0].dv(t, vs)))) for t in np.linspace(0, model.T, 41))
    assert sup_slope <= float(lip) * (1 + 1e-12)
    assert float(lip) < bound
