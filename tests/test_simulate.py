"""Tests of proofs_check.dynamics.simulate: the checked solve_ivp wrapper and the structured variational equations."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
import sympy as sp

from proofs_check.dynamics.simulate import apply_reduced_jacobian, integrate_variational, simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import ex_linear
from proofs_check.friction import FrictionLaw, linear_cubic, viscous
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.symbols import T, V


def constant_viscous_model(n: int = 3) -> CrawlerModel:
    """Constant viscous friction: eq:linear with a constant matrix A~, so Phi(T) = expm(A~ T)."""
    return CrawlerModel(name="const", period=sp.Integer(1), masses=tuple(sp.Integer(1 + i % 2) for i in range(n)),
                        stiffness=sp.Integer(3), friction=tuple(viscous(1 + i) for i in range(n)),
                        rest_lengths=tuple(sp.cos(2 * sp.pi * T + i) for i in range(n - 1)))


def reduced_matrix(model: CrawlerModel, mu: np.ndarray) -> np.ndarray:
    """A~ of eq:linear built densely from its definition, for viscous coefficients mu."""
    n = model.n
    P = np.diff(np.eye(n), axis=0)
    A = np.zeros((2 * n - 1, 2 * n - 1))
    A[: n - 1, n - 1:] = P
    A[n - 1:, : n - 1] = -(P.T @ model.Ash) / model.m[:, None]
    A[n - 1:, n - 1:] = -np.diag(mu / model.m)
    return A


def test_constant_coefficient_monodromy_is_expm():
    model = constant_viscous_model(3)
    var = integrate_variational(model, np.zeros(5), 1.0)
    exact = sla.expm(reduced_matrix(model, np.array([1.0, 2.0, 3.0])) * 1.0)
    np.testing.assert_allclose(var.monodromy, exact, rtol=1e-8, atol=1e-10)


def test_full_monodromy_is_expm_of_full_matrix():
    model = constant_viscous_model(2)
    n = 2
    A = np.array(model.elasticity_matrix(), dtype=float)
    J = np.block([[np.zeros((n, n)), np.eye(n)], [-A / model.m[:, None], -np.diag([1.0, 2.0]) / model.m[:, None]]])
    var = integrate_variational(model, np.zeros(2 * n), 1.0, coords="full")
    np.testing.assert_allclose(var.monodromy, sla.expm(J), rtol=1e-8, atol=1e-10)


def test_structured_jacobian_matches_dense():
    law = linear_cubic(1 + sp.sin(2 * sp.pi * T) / 2, sp.Rational(3, 10))
    model = CrawlerModel(name="c", period=sp.Integer(1), masses=(sp.Integer(1), sp.Integer(2), sp.Integer(1), sp.Integer(3)),
                         stiffness=sp.Integer(5), friction=(law,) * 4, rest_lengths=(sp.sin(2 * sp.pi * T),) * 3)
    rng = np.random.default_rng(0)
    y = rng.standard_normal(7)
    W = rng.standard_normal((7, 3))
    dense = model.reduced_jacobian(0.3, y) @ W
    np.testing.assert_allclose(apply_reduced_jacobian(model, 0.3, y[3:], W), dense, rtol=1e-13, atol=1e-13)


def test_reduced_and_full_trajectories_agree():
    model = ex_linear()
    x0, v0 = np.array(model.initial.x), np.array(model.initial.v)
    ts = np.linspace(0, 2, 21)
    full = simulate(model, np.concatenate([x0, v0]), (0, 2), coords="full", t_eval=ts)
    red = simulate(model, model.reduce(x0, v0), (0, 2), t_eval=ts)
    np.testing.assert_allclose(full.z, red.z, rtol=0, atol=1e-10)
    np.testing.assert_allclose(full.v, red.v, rtol=0, atol=1e-10)
    np.testing.assert_allclose(apply_P(full.x), red.z, rtol=0, atol=1e-10)


def test_blow_up_raises_integration_error():
    # anti-damping F = -v^3 violates (A4*): v' = v^3 blows up in finite time (from v = 2, at t = 1/8)
    law = FrictionLaw(-V**3, name="anti-cubic")
    model = CrawlerModel(name="blowup", period=sp.Integer(1), masses=(sp.Integer(1),) * 2, stiffness=sp.Integer(1),
                         friction=(law, law), rest_lengths=(sp.Integer(0),))
    with pytest.raises(IntegrationError, match="blowup"):
        simulate(model, np.array([0.0, 2.0, 2.0]), (0.0, 1.0))


def test_wrong_shape_raises():
    with pytest.raises(IntegrationError, match="shape"):
        simulate(ex_linear(), np.zeros(4), (0.0, 1.0))


def test_viscous_shortcut_matches_model():
    # the linear hot path (F = mu(t) v) is pinned to the model's own right-hand side and F_v
    from proofs_check.dynamics.simulate import fast_reduced_rhs, viscous_coefficients
    for model in (ex_linear(), constant_viscous_model(3)):
        rng = np.random.default_rng(3)
        rhs = fast_reduced_rhs(model)
        mu = viscous_coefficients(model)
        for t in (0.0, 0.37, 0.8):
            y = rng.standard_normal(2 * model.n - 1)
            np.testing.assert_allclose(rhs(t, y), model.reduced_rhs(t, y), rtol=1e-14, atol=1e-14)
            np.testing.assert_allclose(mu(t), model.dF(t, y[model.n - 1:]), rtol=1e-14, atol=1e-14)


def test_stiff_model_is_integrated_implicitly_with_the_same_result():
    # F = v + 20 tanh(500 v): slope 10^4 at v = 0, so T max F_v / m = 10^4 > STIFF_RATIO
    from proofs_check.dynamics.periodic import period_map
    from proofs_check.dynamics.simulate import STIFF_RATIO, integrate, integration_method, stiffness_ratio

    law = FrictionLaw(V + 20 * sp.tanh(500 * V))
    model = CrawlerModel(name="steep", period=sp.Integer(1), masses=(sp.Integer(1),) * 2, stiffness=sp.Integer(1),
                         friction=(law,) * 2, rest_lengths=(sp.cos(2 * sp.pi * T),))
    assert stiffness_ratio(model) > STIFF_RATIO and integration_method(model) == "Radau"
    explicit = integrate(model.reduced_rhs, np.zeros(3), (0.0, 1.0), what="explicit", method="DOP853").y[:, -1]
    np.testing.assert_allclose(period_map(model, np.zeros(3)), explicit, rtol=0, atol=1e-12)
    var = integrate_variational(model, np.zeros(3), 1.0)
    np.testing.assert_allclose(var.final, explicit, rtol=0, atol=1e-12)


def test_integrations_inside_a_work_account_share_its_evaluations():
    """A command's integrations share one count of work: the first may use what is left, the next one
    that finds nothing left stops at once, naming the command's budget (the same point on any machine)."""
    from proofs_check.dynamics.simulate import WorkBudgetSpent, work_account

    m = ex_linear()
    y0 = np.zeros(2 * m.n - 1)
    with work_account(total=5_000) as account:
        first = simulate(m, y0, (0.0, 0.5))
        assert account[0] == first.nfev or account[0] >= first.nfev  # charged what it used
        with pytest.raises(WorkBudgetSpent, match="this command's"):
            simulate(m, y0, (0.0, 2000.0))
        with pytest.raises(WorkBudgetSpent, match="not started"):
            simulate(m, y0, (0.0, 0.5))
    # outside the account, the same integration runs (the control)
    assert simulate(m, y0, (0.0, 0.5)).nfev == first.nfev


def test_a_stiff_law_past_the_budget_skips_the_other_starts():
    """The attraction runs after one start ran out of evaluations: the rest are listed as not run, with
    the reason, and attraction is undecided (never decided from the starts that did not run)."""
    from proofs_check.prediction.runs import _attraction

    law = FrictionLaw(2 * V + sp.tanh(V * 10**9))
    m = CrawlerModel(name="stiff", period=sp.Integer(1), masses=(sp.Integer(1),) * 2, stiffness=sp.Integer(10),
                     friction=(law,) * 2, rest_lengths=(sp.Rational(1, 5) * sp.sin(2 * sp.pi * T),))
    from proofs_check.dynamics.simulate import work_account

    starts = [np.full(3, 0.5), np.full(3, -0.5), np.full(3, 0.25)]
    with work_account(total=20_000):
        a = _attraction(m, np.zeros(3), 0.5, starts)
    reasons = [r.reason for r in a.runs]
    assert a.all_converge is None
    assert "not run" in reasons[-1] and "work budget" in reasons[-1]
