"""Tests of proofs_check.dynamics.periodic: the period map's fixed point by the three solvers, against exact references."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from test_simulate import reduced_matrix

from proofs_check.dynamics.periodic import find_cycle, harmonic_balance, newton_shooting, period_map, solve_linear
from proofs_check.errors import IntegrationError
from proofs_check.examples import cubic_chain, ex_linear, ex_nonresonant, ex_resonance
from proofs_check.friction import viscous
from proofs_check.model import CrawlerModel
from proofs_check.symbols import T


def test_constant_viscous_cycle_by_fourier_series():
    """Constant viscous friction, L = a cos(2 pi t): the cycle is Re(h e^{2 pi i t}), (2 pi i - A~) h = b."""
    n = 3
    mus = np.array([1.0, 2.0, 3.0])
    model = CrawlerModel(name="fourier", period=sp.Integer(1), masses=(sp.Integer(1), sp.Integer(2), sp.Integer(1)),
                         stiffness=sp.Integer(3), friction=tuple(viscous(int(m)) for m in mus),
                         rest_lengths=(2 * sp.cos(2 * sp.pi * T), -sp.cos(2 * sp.pi * T)))
    A = reduced_matrix(model, mus)
    # l(t) = P^T A_sh L(t) = Re(l_hat e^{i w t}) with l_hat = P^T A_sh (2, -1)
    P = np.diff(np.eye(n), axis=0)
    b = np.concatenate([np.zeros(n - 1), (P.T @ (3.0 * np.array([2.0, -1.0]))) / model.m])
    h = np.linalg.solve(2j * np.pi * np.eye(2 * n - 1) - A, b)
    orbit = solve_linear(model)
    np.testing.assert_allclose(orbit.state0, h.real, rtol=0, atol=1e-11)
    assert orbit.error_estimate <= 1e-10


def test_time_dependent_viscous_linear_solve_matches_fourier_galerkin():
    # ex:linear (scalar stiffness): the direct solve of (I - Phi) eta = p and the Fourier-Galerkin BVP
    model = ex_linear()
    lin = solve_linear(model)
    hb = harmonic_balance(model)
    np.testing.assert_allclose(lin.state0, hb.state0, rtol=0, atol=1e-10)
    # and shooting, which ignores linearity, finds the same fixed point
    sh = newton_shooting(model)
    np.testing.assert_allclose(sh.state0, lin.state0, rtol=0, atol=1e-10)


@pytest.mark.parametrize("n", [3, 12])
def test_harmonic_balance_matches_shooting(n):
    model = cubic_chain(n, k=10)
    sh = newton_shooting(model, initial=np.zeros(2 * n - 1))
    hb = harmonic_balance(model)
    np.testing.assert_allclose(hb.state0, sh.state0, rtol=0, atol=1e-10)
    assert hb.error_estimate <= 1e-10 and sh.error_estimate <= 1e-10


def test_fixed_point_of_period_map():
    model = cubic_chain(3)
    orbit = find_cycle(model)
    np.testing.assert_allclose(period_map(model, orbit.state0), orbit.state0, rtol=0, atol=1e-11)


def test_error_estimate_bounds_true_error():
    # a loose tolerance stops Newton early; its estimate must bound the distance to the tight solution
    model = ex_nonresonant()
    tight = newton_shooting(model, initial=np.zeros(3), tol=1e-12)
    loose = newton_shooting(model, initial=np.zeros(3), tol=1e-3)
    err = float(np.max(np.abs(loose.state0 - tight.state0)))
    assert err <= max(loose.error_estimate, 1e-12)


def test_newton_converges_quadratically():
    """Convergence order of the shooting by a fitted slope of log|G_{k+1}| against log|G_k| (Newton: 2)."""
    model = ex_nonresonant()
    orbit = newton_shooting(model)  # the figure's far start: several damped iterations first
    h = np.array(orbit.history)
    sel = h[(h < 0.2) & (h > 1e-13)]
    assert len(sel) >= 3, orbit.history
    slope = np.polyfit(np.log(sel[:-1]), np.log(sel[1:]), 1)[0]
    assert 1.6 <= slope <= 2.8, (slope, orbit.history)


def test_newton_from_far_starts_converges():
    model = cubic_chain(3)
    ref = find_cycle(model)
    rng = np.random.default_rng(1)
    for _ in range(3):
        far = newton_shooting(model, initial=20.0 * rng.standard_normal(5))
        np.testing.assert_allclose(far.state0, ref.state0, rtol=0, atol=1e-9)


def test_no_cycle_raises_clear_error():
    # ex:resonance has no bounded solution: Newton must stop with an IntegrationError naming the model
    with pytest.raises(IntegrationError, match="paper:ex-resonance.*(stalled|did not converge|unbounded)"):
        find_cycle(ex_resonance())


def test_auto_picks_solvers():
    from proofs_check.modelfile import load_model
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    assert find_cycle(ex_linear()).method == "linear"
    assert find_cycle(cubic_chain(3)).method == "harmonic"
    assert find_cycle(cubic_chain(50, k=10)).method == "harmonic"
    # a kinked |v| law does not resolve in Fourier modes: auto falls back to shooting
    assert find_cycle(load_model(root / "models" / "directional-four-block.toml")).method == "shooting"


def test_harmonic_balance_long_chain_is_accurate():
    # its speed (~0.1 s) is a benchmark's business (benchmarks/), not a test's: a wall-clock bound
    # on a shared machine either flakes or is too generous to mean anything
    model = cubic_chain(1000, k=10)
    hb = harmonic_balance(model)
    assert hb.error_estimate <= 1e-10


def test_harmonic_balance_true_error_on_a_slow_chain():
    # n = 60: the slowest multiplier is ~0.97, so a small increment would hide a 30x larger error;
    # the HB state is checked against an independent dense Newton shooting started next to it
    model = cubic_chain(60, k=10)
    hb = harmonic_balance(model)
    sh = newton_shooting(model, initial=hb.state0 + 1e-6)
    assert float(np.max(np.abs(sh.state0 - hb.state0))) <= 1e-10
