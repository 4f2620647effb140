"""The crawler model (proofs_check/model.py): invariants of Section 2-3 over drawn crawlers.

Translation equivariance (eq:symmetryaction), the reduced system as the projection of the full one
(eq:reduced), the hand-written numeric right-hand sides pinned to the sympy definitions, the
reconstruction of lemma:reconst, the energy identity of th:glob_existence's proof, and the structure
of A = P^T A_sh P and l(t) (eq:Aenergy).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import strategies as S
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from proofs_check.errors import ModelError
from proofs_check.examples import ex_linear
from proofs_check.friction import viscous
from proofs_check.model import CrawlerModel, apply_P, apply_PT, projection_matrix, reconstruct
from proofs_check.symbols import I_SYM, N_SYM, T

#: integration tolerances of the ODE-based properties: DOP853 at rtol 1e-10 keeps the global error
#: over one period near 1e-9 relative, three orders below the comparison tolerances used below
RTOL, ATOL = 1e-10, 1e-12
#: the integrating properties run a fraction of the profile's examples (each solves 2-3 ODEs)
INTEGRATING = settings(max_examples=max(5, settings.default.max_examples // 4))

finite = st.floats(-3.0, 3.0, allow_nan=False)


def _vec(n: int) -> st.SearchStrategy[np.ndarray]:
    return st.lists(finite, min_size=n, max_size=n).map(np.array)


def _scale(model: CrawlerModel) -> float:
    """(1 + ||A_sh||_2) / min m: how much the elastic part of the rhs amplifies an error in z."""
    return (1.0 + float(np.max(np.abs(np.linalg.eigvalsh(model.Ash))))) / float(np.min(model.m))


def _term_size(model: CrawlerModel, t: float, x: np.ndarray, v: np.ndarray) -> float:
    """The size of the largest term of -(F + A x - l)/m, the scale of any cancellation in the sum."""
    z = apply_P(x)
    terms = [np.abs(model.F(t, v)), np.abs(apply_PT(model.apply_Ash(z))), np.abs(model.ell(t))]
    return 1.0 + max(float(np.max(a / model.m)) for a in terms) + float(np.max(np.abs(v)))


def _solve(fun, y0: np.ndarray, t_end: float, t_eval: np.ndarray | None = None):
    sol = solve_ivp(fun, (0.0, t_end), y0, method="DOP853", rtol=RTOL, atol=ATOL, t_eval=t_eval)
    assert sol.success, sol.message
    return sol


# ----------------------------------------------------------------------------- symmetry, projection

@given(S.crawler_models(), st.data())
def test_vector_field_is_translation_equivariant(model: CrawlerModel, data) -> None:
    """Paper: eq:symmetryaction, Phi(t, x + g 1, v) = Phi(t, x, v)."""
    n = model.n
    x, v = data.draw(_vec(n)), data.draw(_vec(n))
    g = data.draw(st.floats(-1e3, 1e3))
    t = data.draw(st.floats(0.0, model.T))
    base = model.full_rhs(t, np.concatenate([x, v]))
    moved = model.full_rhs(t, np.concatenate([x + g, v]))
    # x + g rounds at eps (|x| + |g|); A_sh / m amplifies that by at most _scale
    atol = 1e-14 * (1.0 + abs(g) + np.max(np.abs(x))) * _scale(model)
    np.testing.assert_allclose(moved, base, rtol=1e-12, atol=atol)


def _three_block() -> CrawlerModel:
    return CrawlerModel(name="three", period=sp.Integer(2), masses=(1, 2, 3),
                        stiffness=sp.ImmutableMatrix([[3, 1], [1, 2]]),
                        friction=tuple(viscous(c + sp.sin(sp.pi * T)) for c in (2, 3, 4)),
                        rest_lengths=(sp.cos(sp.pi * T), sp.sin(sp.pi * T)))


@pytest.mark.parametrize("factory", [ex_linear, _three_block], ids=["ex-linear", "three-block"])
def test_symbolic_vector_field_is_translation_equivariant(factory) -> None:
    """Paper: eq:symmetryaction, exactly: Phi(t, x + g 1, v) - Phi(t, x, v) expands to 0."""
    model = factory()
    g = sp.Symbol("g", real=True)
    state, rhs = model.full_system()
    shift = {s: s + g for s in state[: model.n]}
    assert sp.expand(rhs.subs(shift) - rhs) == sp.zeros(2 * model.n, 1)
    # and the check can fail: an anchored spring (a term in x_1 alone) is not equivariant
    broken = rhs + sp.Matrix([0] * model.n + [state[0]] + [0] * (model.n - 1))
    assert sp.expand(broken.subs(shift) - broken) != sp.zeros(2 * model.n, 1)


@given(S.crawler_models(), st.data())
def test_reduced_rhs_is_projection_of_full_rhs(model: CrawlerModel, data) -> None:
    """Paper: eq:reduced is the quotient of eq:2n_system: (P x, v)' = (P x', v')."""
    n = model.n
    x, v = data.draw(_vec(n)), data.draw(_vec(n))
    t = data.draw(st.floats(0.0, model.T))
    full = model.full_rhs(t, np.concatenate([x, v]))
    reduced = model.reduced_rhs(t, model.reduce(x, v))
    # the same floating-point operations on the same inputs: agreement to the last bit but for
    # the order of P v (rtol 1e-14 leaves room only for that)
    np.testing.assert_allclose(reduced[: n - 1], apply_P(full[:n]), rtol=1e-14, atol=0)
    np.testing.assert_allclose(reduced[n - 1:], full[n:], rtol=1e-14, atol=0)


def test_apply_P_and_PT_are_P_and_its_transpose() -> None:
    rng = np.random.default_rng(0)
    for n in (2, 3, 7):
        P = np.array(projection_matrix(n), dtype=float)
        x, y = rng.normal(size=n), rng.normal(size=n - 1)
        np.testing.assert_allclose(apply_P(x), P @ x, rtol=1e-15, atol=1e-15)
        np.testing.assert_allclose(apply_PT(y), P.T @ y, rtol=1e-15, atol=1e-15)
        assert P[0, 0] == -1 and P[0, 1] == 1  # (P x)_i = x_{i+1} - x_i, the paper's sign


# ----------------------------------------------------------------------------- numeric == symbolic

def _lambdified(model: CrawlerModel, which: str):
    state, rhs = getattr(model, which)()
    return sp.lambdify([T, list(state)], list(rhs), modules="numpy"), state, rhs


@given(S.crawler_models(), st.data())
def test_numeric_rhs_equals_sympy_systems(model: CrawlerModel, data) -> None:
    """Pins the hand-written full_rhs/reduced_rhs/reduced_jacobian to full_system()/reduced_system()."""
    n = model.n
    x, v = data.draw(_vec(n)), data.draw(_vec(n))
    t = data.draw(st.floats(0.0, model.T))
    # rtol 1e-12 as the contract; the sums -(F + A x - l)/m are evaluated in a different order by
    # the lambdified sympy form, so where they cancel only an absolute floor of ~n eps times the
    # largest term is meaningful: 1e-13 * n * size is that with a margin of ~10
    atol = 1e-13 * n * _term_size(model, t, x, v)
    full_fn, _, _ = _lambdified(model, "full_system")
    y = np.concatenate([x, v])
    np.testing.assert_allclose(model.full_rhs(t, y), np.array(full_fn(t, y), dtype=float), rtol=1e-12, atol=atol)
    red_fn, red_state, red_rhs = _lambdified(model, "reduced_system")
    yr = model.reduce(x, v)
    np.testing.assert_allclose(model.reduced_rhs(t, yr), np.array(red_fn(t, yr), dtype=float), rtol=1e-12, atol=atol)
    if np.all(np.abs(v) > 1e-9):  # off the kinks of |v| (directional laws)
        jac = sp.lambdify([T, list(red_state)], red_rhs.jacobian(red_state), modules="numpy")
        np.testing.assert_allclose(model.reduced_jacobian(t, yr), np.array(jac(t, yr), dtype=float),
                                   rtol=1e-12, atol=atol)


@given(S.crawler_models(), st.floats(-5.0, 5.0))
def test_ell_numeric_equals_load_symbolic(model: CrawlerModel, t: float) -> None:
    """Paper: eq:Aenergy, l(t) = P^T A_sh L(t)."""
    load = sp.lambdify(T, list(model.load()), modules="numpy")
    np.testing.assert_allclose(model.ell(t), np.array(load(t), dtype=float).ravel(), rtol=1e-12, atol=1e-12 * _scale(model))


def test_rest_length_template_numeric_equals_symbolic() -> None:
    template = sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM) / 5
    model = CrawlerModel(name="wave", period=sp.Integer(1), masses=(1,) * 5, stiffness=sp.Integer(10),
                         friction=(viscous(1),) * 5, rest_length_template=template)
    for t in (0.0, 0.3, 0.71):
        expected = [float(template.subs({T: t, I_SYM: i, N_SYM: 5})) for i in range(1, 5)]
        np.testing.assert_allclose(model.L(t), expected, rtol=1e-14, atol=1e-15)


# ----------------------------------------------------------------------------- structure of A, l

@given(S.crawler_models())
def test_elasticity_matrix_is_psd_with_kernel_ones(model: CrawlerModel) -> None:
    """Paper: Section 2, 'A is positive semidefinite since it has rank n-1', kernel span(1)."""
    n = model.n
    A = sp.Matrix(model.elasticity_matrix())
    assert A == A.T
    assert A * sp.ones(n, 1) == sp.zeros(n, 1)
    # with A 1 = 0 and A symmetric, PSD with kernel exactly span(1) <=> the trailing (n-1)-block
    # (the quadratic form on x_1 = 0) is positive definite; exact for rational entries
    assert A[1:, 1:].is_positive_definite
    eig = np.linalg.eigvalsh(np.array(A, dtype=float))
    # eigvalsh is backward stable: |error| <= ~n eps ||A||
    assert abs(eig[0]) <= 1e-12 * np.max(np.abs(eig))
    assert eig[1] > 1e-9 * np.max(np.abs(eig))


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_scalar_stiffness_gives_the_printed_A_and_l(n: int) -> None:
    """Paper: the example after eq:Aenergy, A_sh = k I: A = k tridiag and l = k(-L_1, L_1 - L_2, ..., L_{n-1})."""
    k = sp.Rational(7, 3)
    Ls = [sp.cos(2 * sp.pi * j * T) / (j + 1) for j in range(1, n)]
    model = CrawlerModel(name="k", period=sp.Integer(1), masses=(1,) * n, stiffness=k,
                         friction=(viscous(1),) * n, rest_lengths=tuple(Ls))
    printed_A = k * sp.Matrix(n, n, lambda i, j: (1 if i in (0, n - 1) else 2) if i == j else (-1 if abs(i - j) == 1 else 0))
    printed_l = k * sp.Matrix([-Ls[0]] + [Ls[i - 1] - Ls[i] for i in range(1, n - 1)] + [Ls[-1]])
    assert sp.simplify(model.elasticity_matrix() - printed_A) == sp.zeros(n, n)
    assert sp.simplify(model.load() - printed_l) == sp.zeros(n, 1)


@given(S.crawler_models(max_n=5))
def test_gradient_of_elastic_energy(model: CrawlerModel) -> None:
    """Paper: eq:Aenergy, grad_x E(t, x) = A x - l(t) with E = 1/2 ||P x - L||^2_{A_sh} (hyp:A5)."""
    x = sp.Matrix(sp.symbols(f"x1:{model.n + 1}", real=True))
    energy = model.elastic_energy(x)
    grad = sp.Matrix([sp.diff(energy, xi) for xi in x])
    assert sp.expand(grad - (model.elasticity_matrix() * x - model.load())) == sp.zeros(model.n, 1)


# ----------------------------------------------------------------------------- reconstruction

@INTEGRATING
@given(S.crawler_models(max_n=5), st.data())
def test_reconstruction_solves_the_full_system(model: CrawlerModel, data) -> None:
    """Paper: lemma:reconst. Integrate eq:reduced, rebuild x by eq:reconstruction's recursion, compare
    with eq:2n_system integrated directly from the same (x(0), v(0))."""
    n = model.n
    x0, v0 = data.draw(_vec(n)), data.draw(_vec(n))
    t_end = model.T
    ts = np.linspace(0.0, t_end, 4001)
    red = _solve(model.reduced_rhs, model.reduce(x0, v0), t_end, ts)
    full = _solve(model.full_rhs, np.concatenate([x0, v0]), t_end, ts)
    z, v = red.y[: n - 1], red.y[n - 1:]
    x_rec = reconstruct(ts, z, v[0], x1_0=float(x0[0]))
    # tolerance: the two independent integrations differ by ~1e-9 relative (observed worst ~1e-7 in
    # several hundred draws: the kinks of |v| in directional laws lower the local order), so 1e-6
    # relative to the state; plus the cumulative-trapezoid error of x_1, <= t_end h^2/12 max|v_1''|
    # (v_1'' by second differences, doubled for safety). A wrong reconstruction (a missing x_1(0),
    # z summed in the wrong order) is off by O(1).
    h = ts[1] - ts[0]
    v1dd = np.max(np.abs(np.diff(v[0], 2))) / h**2
    size = 1.0 + np.max(np.abs(full.y))
    tol = 2 * t_end * h**2 / 12 * v1dd + 1e-6 * size
    np.testing.assert_allclose(x_rec, full.y[:n], rtol=0, atol=tol)
    np.testing.assert_allclose(v, full.y[n:], rtol=0, atol=1e-6 * size)
    # and the reduced state is the projection of the full one
    np.testing.assert_allclose(z, apply_P(full.y[:n]), rtol=0, atol=1e-6 * size)
    # the geometric phase of eq:reconstruction: x_1(T) - x_1(0) = int_0^T v_1 (= g* for a T-periodic (z, v))
    assert abs((x_rec[0, -1] - x_rec[0, 0]) - (full.y[0, -1] - full.y[0, 0])) <= tol


def test_reconstruct_is_exact_for_linear_velocity() -> None:
    """lemma:reconst's recursion: x_1 = x_1(0) + int v_1, x_i = x_{i-1} + z_{i-1}; trapezoid is exact here."""
    ts = np.linspace(0.0, 2.0, 11)
    v1 = 3.0 - 2.0 * ts
    z = np.vstack([np.ones_like(ts), 2.0 * ts])
    x = reconstruct(ts, z, v1, x1_0=0.5)
    np.testing.assert_allclose(x[0], 0.5 + 3.0 * ts - ts**2, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(x[1], x[0] + 1.0, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(x[2], x[0] + 1.0 + 2.0 * ts, rtol=1e-14, atol=1e-14)


# ----------------------------------------------------------------------------- energy identity

def _energy_residuals(model: CrawlerModel, x0: np.ndarray, v0: np.ndarray, t_end: float):
    """Integrate eq:2n_system with W_F' = <F(t, v), v>, W_l' = <l(t), v>; return (residual, altered, scale).

    residual = 1/2 ||v||_M^2 + 1/2 <A x, x> + W_F - C0 - W_l (th:glob_existence's identity, = 0);
    altered  = the same with + W_l (a sign error), which must not vanish when l does work.
    """
    n = model.n

    def rhs(t, y):
        v = y[n:2 * n]
        return np.concatenate([model.full_rhs(t, y[: 2 * n]), [np.dot(model.F(t, v), v), np.dot(model.ell(t), v)]])

    sol = _solve(rhs, np.concatenate([x0, v0, [0.0, 0.0]]), t_end, np.linspace(0.0, t_end, 201))
    x, v, WF, Wl = sol.y[:n], sol.y[n:2 * n], sol.y[2 * n], sol.y[2 * n + 1]
    quad = 0.5 * np.sum(model.m[:, None] * v**2, axis=0) + 0.5 * np.sum(apply_P(x) * model.apply_Ash(apply_P(x)), axis=0)
    C0 = quad[0]
    scale = 1.0 + np.max(np.abs(quad)) + np.max(np.abs(WF)) + np.max(np.abs(Wl))
    return quad + WF - C0 - Wl, quad + WF - C0 + Wl, scale


@INTEGRATING
@given(S.crawler_models(max_n=5), st.data())
def test_energy_identity_along_solutions(model: CrawlerModel, data) -> None:
    """Paper: th:glob_existence (proof, Appendix A): the energy identity holds along solutions.

    <A x, x> is computed as <A_sh P x, P x> (the same quadratic form). Tolerance 1e-7 relative to
    the largest term: each integrated term carries ~1e-9 relative global error at rtol 1e-10.
    """
    n = model.n
    x0, v0 = data.draw(_vec(n)), data.draw(_vec(n))
    residual, _, scale = _energy_residuals(model, x0, v0, model.T)
    assert np.max(np.abs(residual)) <= 1e-7 * scale, (np.max(np.abs(residual)), scale)


def test_energy_identity_detects_a_sign_error() -> None:
    # the altered identity (+ int <l, x'>) fails on ex:linear, where the actuation does work
    model = ex_linear()
    residual, altered, scale = _energy_residuals(model, np.array([1 / 6, -1 / 6]), np.array([-7.0, 2.0]), 1.0)
    assert np.max(np.abs(residual)) <= 1e-7 * scale
    assert np.max(np.abs(altered)) > 1e-2 * scale


# ----------------------------------------------------------------------------- validation, replace

def test_replace_revalidates() -> None:
    model = ex_linear()
    with pytest.raises(ModelError, match=r"masses\[1\] = -1: masses must be > 0 \(eq:massmatrix\)"):
        dataclasses.replace(model, masses=(sp.Integer(1), sp.Integer(-1)))
    assert dataclasses.replace(model, stiffness=sp.Integer(3)).k_scalar == 3.0


def test_model_is_frozen() -> None:
    with pytest.raises(dataclasses.FrozenInstanceError):
        ex_linear().period = sp.Integer(2)  # type: ignore[misc]


@given(S.crawler_models(max_n=4))
def test_initial_reduced_is_the_reduced_initial_state(model: CrawlerModel) -> None:
    y = model.initial_reduced()
    assert y.shape == (2 * model.n - 1,)
    if model.initial is None:
        assert not np.any(y)
    else:
        np.testing.assert_array_equal(y[: model.n - 1], np.diff(model.initial.x))
        np.testing.assert_array_equal(y[model.n - 1:], model.initial.v)
