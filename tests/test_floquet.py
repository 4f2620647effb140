"""Tests of proofs_check.dynamics.floquet: multipliers against expm, Liouville's formula, the translation multiplier."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg as sla
from test_simulate import constant_viscous_model, reduced_matrix

from proofs_check.dynamics.floquet import (
    averaged_chain_radius,
    floquet,
    full_floquet,
    liouville_check,
    spectral_radius_estimate,
)
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.errors import IntegrationError
from proofs_check.examples import cubic_chain, ex_linear


def test_multipliers_of_constant_coefficients_are_eigenvalues_of_expm():
    model = constant_viscous_model(3)
    fl = floquet(model, find_cycle(model))
    exact = np.linalg.eigvals(sla.expm(reduced_matrix(model, np.array([1.0, 2.0, 3.0]))))
    np.testing.assert_allclose(np.sort_complex(fl.multipliers), np.sort_complex(exact), rtol=1e-8, atol=1e-10)
    assert fl.spectral_radius == pytest.approx(np.max(np.abs(exact)), rel=1e-9)
    assert fl.rate == pytest.approx(-np.log(np.max(np.abs(exact))), rel=1e-8)


@pytest.mark.parametrize("make", [ex_linear, lambda: cubic_chain(3)], ids=["ex-linear", "cubic-chain-3"])
def test_liouville_formula_holds(make):
    model = make()
    fl = floquet(model, find_cycle(model))
    assert fl.liouville is not None and fl.liouville.ok
    assert fl.liouville.discrepancy <= 1e-8


def test_liouville_detects_a_wrong_monodromy():
    model = ex_linear()
    orbit = find_cycle(model)
    bad = orbit.monodromy.copy()
    bad[0, 0] *= 1.01  # a 1% error in one entry
    with pytest.raises(IntegrationError, match="Liouville"):
        liouville_check(bad, orbit.trace_integral)
    with pytest.raises(IntegrationError, match="Liouville"):
        floquet(model, dataclasses.replace(orbit, trace_integral=orbit.trace_integral + 0.1))


def test_ex_linear_trace_integral_is_exact():
    # tr A~ = -(mu_1 + mu_2) = -4 for ex:linear, so int_0^1 tr = -4 and det Phi = e^-4
    orbit = find_cycle(ex_linear())
    assert orbit.trace_integral == pytest.approx(-4.0, rel=0, abs=1e-12)


@pytest.mark.parametrize("make", [ex_linear, lambda: cubic_chain(3)], ids=["ex-linear", "cubic-chain-3"])
def test_multiplier_one_in_full_system_only(make):
    model = make()
    orbit = find_cycle(model)
    full = full_floquet(model, orbit)
    red = floquet(model, orbit)
    assert np.min(np.abs(full.multipliers - 1.0)) <= 1e-9
    assert np.min(np.abs(red.multipliers - 1.0)) >= 0.1
    # the other full multipliers are the reduced ones
    rest = np.delete(full.multipliers, np.argmin(np.abs(full.multipliers - 1.0)))
    np.testing.assert_allclose(np.sort_complex(rest), np.sort_complex(red.multipliers), rtol=1e-7, atol=1e-9)


def test_arnoldi_estimate_matches_dense_radius():
    # a chain long enough that its slowest mode is the smooth overdamped one (the estimate's regime)
    model = cubic_chain(30, k=5)
    orbit = find_cycle(model)
    dense = floquet(model, orbit).spectral_radius
    est = spectral_radius_estimate(model, orbit, krylov=16)
    assert not est.exact
    assert est.spectral_radius == pytest.approx(dense, rel=1e-8)
    # the adaptive default stops early; its error estimate covers its distance to the dense rho
    quick = spectral_radius_estimate(model, orbit)
    assert abs(quick.spectral_radius - dense) <= quick.error_estimate


def test_averaged_chain_radius_is_exact_for_constant_chain():
    # constant viscous mu = 1, equal masses: the chain is its own average
    import sympy as sp

    from proofs_check.friction import viscous
    from proofs_check.model import CrawlerModel
    from proofs_check.symbols import I_SYM, N_SYM, T
    n = 10
    model = CrawlerModel(name="avg", period=sp.Integer(1), masses=(sp.Integer(1),) * n, stiffness=sp.Integer(10),
                         friction=(viscous(1),) * n,
                         rest_length_template=sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM) / 5)
    fl = floquet(model, find_cycle(model))
    assert averaged_chain_radius(model, 1.0) == pytest.approx(fl.spectral_radius, rel=1e-9)


def test_tangent_flow_matches_the_variational_equations():
    # the RK4 tangent products along the harmonic-balance cycle are Phi(T) w of the variational
    # equations integrated with the state (DOP853), to their Richardson error estimate
    from proofs_check.dynamics.floquet import TANGENT_START_STEPS, TangentFlow
    from proofs_check.dynamics.simulate import integrate_variational
    model = cubic_chain(30, k=5)
    orbit = find_cycle(model)
    assert orbit.method == "harmonic"
    d = 2 * model.n - 1
    w = np.random.default_rng(1).standard_normal(d)
    flow = TangentFlow(model, orbit, TANGENT_START_STEPS)
    fast = flow.apply(w)
    err = flow.error(w, fast)
    ref = integrate_variational(model, orbit.state0, model.T, directions=w.reshape(d, 1)).monodromy[:, 0]
    scale = float(np.max(np.abs(ref)))
    assert err <= 1e-7  # a random direction has the chain's fastest modes (Krylov vectors ~1e-12 .. 1e-8)
    assert float(np.max(np.abs(fast - ref))) <= 10 * err * scale + 1e-9 * scale
    est = spectral_radius_estimate(model, orbit)
    assert "RK4 tangent products" in est.note
