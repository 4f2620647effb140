"""No correct cycle discarded: find_cycle on ten kinds of crawler model each against a
reference computed here by an independent route.

- time-invariant viscous models (F_i = mu_i v): the exact harmonic solution, one complex linear solve
  (-w^2 M + i w C + A) X = P^T A_sh a per frequency w of L (its Fourier coefficients a, read off a grid);
- small nonlinear models: brute-force forward integration (solve_ivp, period after period) until the
  increment is far below the tolerance, the attractor of th:Massera_red pulling the start in.

Also: a Liouville check that cannot be informative (det Phi(T) ~ e^-75) is skipped with its reason,
never turned into ``found = False``.

Paper: th:Massera_red, th:attractor_viscous, eq:linear_homogeneous.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import cycle_summary
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import is_time_invariant_linear
from proofs_check.friction import FrictionLaw, linear_cubic, viscous
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.symbols import T, V

#: every cycle must match its reference to 1e-8
ROBUST_ATOL = 1e-8
TWO_PI_T = 2 * sp.pi * T


def _model(name: str, masses, friction, rest, *, k=1, period=1) -> CrawlerModel:
    n = len(masses)
    laws = tuple(friction) if isinstance(friction, (list, tuple)) else (friction,) * n
    stiffness = sp.ImmutableMatrix(sp.diag(*map(sp.nsimplify, k))) if isinstance(k, (list, tuple)) else sp.nsimplify(k)
    return CrawlerModel(name=name, period=sp.sympify(period), masses=tuple(sp.nsimplify(m) for m in masses),
                        stiffness=stiffness, friction=laws, rest_lengths=tuple(rest))


def law(text: str) -> FrictionLaw:
    return FrictionLaw(sp.sympify(text, locals={"v": V, "t": T}))


#: ten kinds of model; the first two were once reported found = False
MODELS = {
    "strong-damping-n2": lambda: _model("strong-damping-n2", [1, 1], viscous(6), [sp.cos(T)], period=2 * sp.pi),
    "strong-damping-n3": lambda: _model("strong-damping-n3", [1, 1, 1], viscous(40), [sp.cos(T), sp.sin(T)],
                                        period=2 * sp.pi),
    "weak-damping": lambda: _model("weak-damping", [1, 1, 1], viscous(sp.Rational(1, 20)),
                                   [sp.cos(TWO_PI_T), sp.sin(TWO_PI_T) / 2]),
    "smooth-dry": lambda: _model("smooth-dry", [1, 1], law("v/5 + tanh(50*v)"),
                                 [sp.cos(TWO_PI_T)], k=5),
    "smooth-directional": lambda: _model("smooth-directional", [1, 1, 1], law("v*(1 + 4*tanh(50*v)/5)"),
                                         [sp.cos(TWO_PI_T) / 2, sp.sin(TWO_PI_T) / 2], k=5),
    "unequal-masses-links": lambda: _model("unequal-masses-links", [1, 3, sp.Rational(1, 2)],
                                           linear_cubic(1 + sp.sin(TWO_PI_T) / 2, sp.Rational(3, 10)),
                                           [sp.cos(TWO_PI_T) / 2, sp.sin(TWO_PI_T) * 3 / 10], k=[2, 5]),
    "long-period": lambda: _model("long-period", [1, 1], linear_cubic(1 + sp.sin(TWO_PI_T / 50) / 2, sp.Rational(1, 5)),
                                  [sp.sin(TWO_PI_T / 50)], period=50),
    "peristaltic-anchoring": lambda: _model(
        "peristaltic-anchoring", [1] * 4,
        [linear_cubic(sp.Rational(21, 20) + sp.sin(TWO_PI_T - sp.pi * i / 2), sp.Rational(1, 10)) for i in range(4)],
        [sp.sin(TWO_PI_T - sp.pi * i / 2) * 3 / 10 for i in range(1, 4)], k=4),
    "large-forcing": lambda: _model("large-forcing", [1, 1], linear_cubic(1, sp.Rational(3, 10)),
                                    [20 * sp.cos(TWO_PI_T)], k=10),
    "chain-50-per-link": lambda: _model("chain-50-per-link", [1] * 50, viscous(2),
                                        [sp.sin(TWO_PI_T - 2 * sp.pi * sp.Rational(i, 50)) / 5 for i in range(1, 50)],
                                        k=10),
}


def exact_harmonic(model: CrawlerModel, samples: int = 64) -> np.ndarray:
    """eta*(0) of a time-invariant viscous model by frequency-domain solves (rest lengths a trig
    polynomial of degree < samples / 2 in 2 pi t / T; their mean must be 0 for the mean mode)."""
    assert is_time_invariant_linear(model)
    n, Tp = model.n, model.T
    ts = np.arange(samples) * Tp / samples
    Lhat = np.fft.rfft(np.stack([model.L(t) for t in ts], axis=1), axis=1) / samples
    assert np.max(np.abs(Lhat[:, 0])) < 1e-12, "zero-mean rest lengths only"
    mu = model.dF(0.0, np.zeros(n))
    P = np.diff(np.eye(n), axis=0)
    A = P.T @ model.Ash @ P
    x0 = np.zeros(n, dtype=complex)
    v0 = np.zeros(n, dtype=complex)
    for q in range(1, samples // 2):
        w = 2 * np.pi * q / Tp
        X = np.linalg.solve(-w * w * np.diag(model.m) + 1j * w * np.diag(mu) + A, P.T @ model.Ash @ Lhat[:, q])
        x0 += 2 * X  # the conjugate frequency doubles the real part
        v0 += 2j * w * X
    return np.concatenate([apply_P(x0.real), v0.real])


def brute_force(model: CrawlerModel, *, increment: float = 1e-12, max_periods: int = 400) -> np.ndarray:
    """Forward periods of eq:reduced from rest (Radau, tight tolerances) until the increment is below
    ``increment``; the error left is increment * rho / (1 - rho), far below ROBUST_ATOL here."""
    eta = np.zeros(2 * model.n - 1)
    for _ in range(max_periods):
        res = solve_ivp(model.reduced_rhs, (0.0, model.T), eta, method="DOP853", rtol=1e-12, atol=1e-13)
        assert res.success, res.message
        inc = float(np.max(np.abs(res.y[:, -1] - eta)))
        eta = res.y[:, -1]
        if inc <= increment:
            return eta
    raise AssertionError(f"brute force did not settle in {max_periods} periods (increment {inc:.2g})")


def reference(model: CrawlerModel) -> np.ndarray:
    return exact_harmonic(model) if is_time_invariant_linear(model) else brute_force(model)


@pytest.mark.parametrize("name", list(MODELS))
def test_find_cycle_matches_the_independent_reference(name):
    model = MODELS[name]()
    orbit = find_cycle(model, tol=1e-10)
    ref = reference(model)
    np.testing.assert_allclose(orbit.state0, ref, rtol=0, atol=ROBUST_ATOL)
    assert orbit.error_estimate <= 1e-10


@pytest.mark.parametrize("name", ["strong-damping-n2", "strong-damping-n3"])
def test_uninformative_liouville_check_is_skipped_with_its_reason(name):
    model = MODELS[name]()
    summary = cycle_summary(model)
    assert summary.found, summary.reason
    assert summary.liouville is not None and "skipped" in summary.liouville
    assert any("cannot be informative" in w for w in summary.warnings)
    assert "Liouville's check skipped" in summary.floquet_note
    fl = floquet(model, find_cycle(model))
    assert fl.liouville is not None and not fl.liouville.informative and fl.liouville.sensitivity > 1.0


def test_strongly_damped_multipliers_are_exact():
    # F = 6 v, k = 1, m = 1: the modes of x'' + 6 x' + A x = 0 with A's eigenvalues 0 and 2, and the
    # mean mode v' = -6 v: multipliers e^{2 pi lambda}, down to e^-37, which no integrated monodromy resolves
    model = MODELS["strong-damping-n2"]()
    fl = floquet(model, find_cycle(model))
    lam = np.array([-3 + np.sqrt(7), -3 - np.sqrt(7), -6.0])
    np.testing.assert_allclose(np.sort(np.abs(fl.multipliers)), np.sort(np.exp(2 * np.pi * lam)), rtol=1e-10, atol=0)


def test_massera_prediction_is_confirmed_under_strong_damping():
    # a discarded cycle made th:Massera_red "not confirmed" on a model where it plainly holds
    from proofs_check.prediction import predict_and_confirm

    pred = predict_and_confirm(MODELS["strong-damping-n2"]())
    confirmed = {t.id: t.confirmed for t in pred.theorems}
    assert confirmed["th:Massera_red"] is True and confirmed["th:attractor_viscous"] is True
