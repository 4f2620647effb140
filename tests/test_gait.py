"""Tests of proofs_check.dynamics.gait: geometric phase, reconstruction, convergence, the CLI summary, figure arrays."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.integrate import quad

from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import (
    CycleSummary,
    barycentre_offset,
    convergence,
    cycle_initial_full,
    cycle_summary,
    ex_linear_figure_data,
    ex_resonance_figure_data,
    fitted_rate,
    gait,
)
from proofs_check.dynamics.periodic import find_cycle, harmonic_balance
from proofs_check.dynamics.simulate import simulate
from proofs_check.examples import (
    EX_LINEAR_INITIALS,
    constant_viscous,
    cubic_chain,
    ex_linear,
    ex_linear_printed,
    ex_resonance,
)


def test_geometric_phase_is_integral_of_v1():
    model = cubic_chain(3)
    orbit = find_cycle(model)
    red = simulate(model, orbit.state0, (0.0, model.T), dense_output=True)
    g_quad = quad(lambda s: float(red.sol(s)[model.n - 1]), 0.0, model.T, epsabs=1e-13, limit=200)[0]
    ga = gait(model, orbit)
    assert ga.geometric_phase == pytest.approx(g_quad, rel=0, abs=1e-11)
    assert ga.translation_spread <= 1e-10 and ga.velocity_defect <= 1e-10


def test_geometric_phase_matches_harmonic_balance_drift():
    # x* = c t 1 + p(t) in the HB form, so g* = c T
    model = cubic_chain(5, k=10)
    sh = find_cycle(model, method="shooting", initial=np.zeros(9))
    hb = harmonic_balance(model)
    assert gait(model, sh).geometric_phase == pytest.approx(hb.details["velocity_drift"] * model.T, rel=0, abs=1e-11)


def test_printed_example_is_the_mirror_image():
    # eq:example as printed flips the forcing; x -> -x maps one system to the other (F viscous, odd)
    g_data = gait(ex_linear(), find_cycle(ex_linear())).geometric_phase
    g_printed = gait(ex_linear_printed(), find_cycle(ex_linear_printed())).geometric_phase
    assert g_data == pytest.approx(-g_printed, rel=0, abs=1e-11)
    assert abs(g_data) > 0.1


def test_constant_viscous_is_incompetent():
    model = constant_viscous(3)
    assert abs(gait(model, find_cycle(model)).geometric_phase) <= 1e-11


def test_convergence_rate_matches_floquet():
    model = ex_linear()
    orbit = find_cycle(model)
    q = EX_LINEAR_INITIALS[2]
    conv = convergence(model, orbit, np.array([q[0], q[2], q[1], q[3]]), 18)
    assert conv.rate == pytest.approx(floquet(model, orbit).rate, rel=0.1)
    # start distance ~10, rho = e^-1: after 18 periods ~ 10 e^-18 ~ 2e-7
    assert conv.shape[-1] <= 1e-6 and conv.velocity[-1] <= 1e-6


def test_fitted_rate_recovers_exponential():
    t = np.arange(20.0)
    assert fitted_rate(t, 3.0 * np.exp(-0.7 * t)) == pytest.approx(0.7, rel=1e-9)


def test_barycentre_offset_tends_to_constant():
    model = ex_linear()
    qa, qb = EX_LINEAR_INITIALS[0], EX_LINEAR_INITIALS[1]
    off = barycentre_offset(model, np.array([qa[0], qa[2], qa[1], qa[3]]), np.array([qb[0], qb[2], qb[1], qb[3]]), 25)
    assert abs(off[-1] - off[-2]) <= 1e-9
    assert abs(off[-1]) > 1e-3


def test_cycle_initial_full_reconstructs_shape():
    model = cubic_chain(4)
    orbit = find_cycle(model)
    y0 = cycle_initial_full(model, orbit, x1_0=2.5)
    assert y0[0] == 2.5
    np.testing.assert_allclose(np.diff(y0[:4]), orbit.z0(4), rtol=0, atol=1e-15)


def test_cycle_summary_is_json_ready():
    s = cycle_summary(ex_linear())
    d = s.to_dict()
    text = json.dumps(d)
    assert s.found and s.liouville["ok"] and s.spectral_radius < 1
    for key in ("state0", "residual", "iterations", "floquet_multipliers", "geometric_phase", "mean_velocity",
                "period"):
        assert key in d, key
    assert json.loads(text)["mean_velocity"] == pytest.approx(s.mean_velocity)
    assert CycleSummary.from_dict(json.loads(text)).to_dict() == d
    np.testing.assert_allclose(s.state0.array(), find_cycle(ex_linear()).state0, rtol=0, atol=1e-12)


def test_cycle_summary_reports_failure():
    s = cycle_summary(ex_resonance())
    assert not s.found and "ex-resonance" in s.reason
    assert list(s.to_dict()) == ["model", "n", "period", "found", "reason"]
    json.dumps(s.to_dict())


def test_cycle_summary_long_chain_uses_estimate():
    s = cycle_summary(cubic_chain(100, k=10))
    assert s.found and s.method == "harmonic"
    assert s.multipliers_complete is False and "not all computed" in s.floquet_note
    assert 0.9 < s.spectral_radius < 1
    assert s.relative_periodicity is None and "relative_periodicity" not in s.to_dict()
    json.dumps(s.to_dict())


def test_figure_arrays_have_the_right_shapes():
    runs = ex_linear_figure_data(periods=2, samples_per_period=10)
    assert len(runs) == 3
    for r in runs:
        assert r["t"].shape == (21,) and r["z"].shape == (1, 21) and r["barycentre_velocity"].shape == (21,)
    res = ex_resonance_figure_data(t_end=3.0, samples=31)
    assert res["z"].shape == (1, 31) and res["t"][-1] == 3.0


def test_relative_periodic_solution_is_a_solution():
    from proofs_check.dynamics.gait import relative_periodic_solution
    model = ex_linear()
    orbit = find_cycle(model)
    ts = np.linspace(0.0, 3.0, 13)
    xs = relative_periodic_solution(model, orbit, ts)
    direct = simulate(model, cycle_initial_full(model, orbit), (0.0, 3.0), coords="full", t_eval=ts)
    np.testing.assert_allclose(xs, direct.x, rtol=0, atol=1e-9)
