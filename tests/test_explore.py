"""Tests of proofs_check.explore: the resonant-forcing search over strongly monotone friction laws."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import sympy as sp

from proofs_check import explore
from proofs_check.errors import IntegrationError
from proofs_check.explore import (
    MU_RANGE,
    ResonantLaw,
    evaluate_law,
    explore_resonance,
    fit_growth,
    harmonic_balance_amplitude,
    linear_amplitude,
    peak_amplitudes,
    resonant_model,
)

K, A = 2.0, 3.0
W = math.sqrt(2 * K)


def test_hand_written_law_and_rhs_match_the_sympy_model():
    """The float rhs of the long runs is the model's eq:reduced (the hot-path twin is pinned here)."""
    law = ResonantLaw(mu=0.07, a=0.8, eps=0.03, c=0.02)
    model = resonant_model(law)
    rng = np.random.default_rng(3)
    v = rng.normal(scale=5.0, size=50)
    np.testing.assert_allclose(law(v), model.friction[0](0.0, v), rtol=1e-13, atol=1e-13)
    rhs = explore._reduced_rhs(law, K, A)
    for _ in range(20):
        t, y = float(rng.uniform(0, 10)), rng.normal(scale=10.0, size=3)
        np.testing.assert_allclose(rhs(t, y), model.reduced_rhs(t, y), rtol=1e-12, atol=1e-10)


def test_peaks_and_growth_detect_linear_growth_and_saturation():
    T = math.pi
    t = np.linspace(0.0, 60 * T, 60 * 128 + 1)
    times, peaks = peak_amplitudes(t, t * np.sin(W * t), T)
    # resonant growth t sin(wt): the peaks grow with slope 1 and are flagged
    g = fit_growth(times, peaks)
    assert g.growing and g.slope == pytest.approx(1.0, rel=1e-3)
    # a damped transient onto a fixed amplitude is not
    sat = fit_growth(*peak_amplitudes(t, (5.0 - 4.0 * np.exp(-0.2 * t)) * np.sin(W * t), T))
    assert not sat.growing and sat.last_peak == pytest.approx(5.0, rel=1e-4)


def test_pure_viscous_law_is_the_damped_resonant_oscillator():
    """a = c = 0: z'' + mu z' + 2k z = 2kA cos(wt), periodic amplitude exactly 2kA/(mu w)."""
    law = ResonantLaw(mu=0.4)
    out = evaluate_law(law)
    assert out.classification == "bounded"
    assert out.predicted_harmonic == pytest.approx(out.predicted_linear, rel=1e-9)
    assert out.cycle_amplitude == pytest.approx(2 * K * A / (0.4 * W), rel=1e-6)


def test_viscous_dominated_law_saturates_near_the_damped_oscillator_prediction():
    """mu = 0.3 with a small tanh part: bounded, amplitude within 2% of 2kA/(mu w).

    Tolerance: the dry part removes ~8a/pi of the forcing 2kA in the first-harmonic balance, i.e.
    8 * 0.05 / (pi * 12) ~ 1.1% of the amplitude; 2% leaves margin for that and nothing else, while
    the harmonic balance of the whole law must match to 1e-3 (it includes that correction).
    """
    law = ResonantLaw(mu=0.3, a=0.05, eps=0.5)
    out = evaluate_law(law)
    prediction = linear_amplitude(law, k=K, amplitude=A)
    assert prediction == pytest.approx(20.0, rel=1e-12)
    assert out.classification == "bounded" and not out.growth.growing
    assert out.cycle_found and out.spectral_radius < 1 and out.rms_bound_held
    assert out.growth.last_peak == pytest.approx(prediction, rel=0.02)
    assert out.cycle_amplitude == pytest.approx(out.predicted_harmonic, rel=1e-3)
    assert out.simulation_to_cycle < 1e-4
    # the check can fail: a prediction with the wrong damping (mu counted twice) is far outside it
    wrong = linear_amplitude(ResonantLaw(mu=0.6), k=K, amplitude=A)
    assert out.growth.last_peak != pytest.approx(wrong, rel=0.02)


def test_harmonic_balance_prediction_decreases_with_extra_dissipation():
    base = harmonic_balance_amplitude(ResonantLaw(mu=0.1), k=K, amplitude=A)
    dry = harmonic_balance_amplitude(ResonantLaw(mu=0.1, a=1.0, eps=0.01), k=K, amplitude=A)
    cubic = harmonic_balance_amplitude(ResonantLaw(mu=0.1, c=0.01), k=K, amplitude=A)
    assert base == pytest.approx(60.0, rel=1e-9)
    # near-dry limit: Z = (2kA - 8a/pi) / (mu w)
    assert dry == pytest.approx((12 - 8 / math.pi) / 0.2, rel=1e-3)
    assert cubic < base


def test_explore_structure_and_conclusion():
    res = explore_resonance(budget=2, seed=1)
    assert len(res.outcomes) == 2 and res.budget == 2 and res.seed == 1
    assert res.outcomes[0].law == ResonantLaw(mu=MU_RANGE[0])  # the family's predicted worst case comes first
    assert res.candidates == ()
    assert res.conclusion.startswith("no candidate: the largest growth seen was")
    assert "every tried law had a bounded shape" in res.conclusion
    assert "2kA/(mu w)" in res.theory
    data = json.loads(json.dumps(res.to_dict()))
    assert {"outcomes", "conclusion", "best", "candidates"} <= set(data)
    o = data["outcomes"][0]
    assert {"law", "growth", "predicted_linear", "predicted_harmonic", "cycle_amplitude", "spectral_radius",
            "classification"} <= set(o)


def test_draws_are_seeded_and_in_range():
    a = [explore._draw(np.random.default_rng(7)) for _ in range(3)]
    b = [explore._draw(np.random.default_rng(7)) for _ in range(3)]
    assert a == b
    rng = np.random.default_rng(0)
    for _ in range(50):
        law = explore._draw(rng)
        assert MU_RANGE[0] * 0.99 <= law.mu <= MU_RANGE[1] * 1.01 and law.a >= 0 and law.c >= 0


def test_a_law_without_cycle_is_not_called_bounded(monkeypatch):
    """Shooting failure with saturating peaks is 'undecided', and the conclusion says so."""
    def no_cycle(*args, **kwargs):
        raise IntegrationError("shooting stalled (test)")

    monkeypatch.setattr(explore.two_block, "find_cycle", no_cycle)  # looked up in the submodule
    res = explore_resonance(budget=1, seed=0)
    assert res.outcomes[0].classification == "undecided" and not res.outcomes[0].cycle_found
    assert "0 of 1 laws had a bounded shape" in res.conclusion and "undecided" in res.conclusion


def test_budget_must_be_positive():
    with pytest.raises(ValueError):
        explore_resonance(budget=0, seed=0)


# ---------------------------------------------------------------------------------------------------
# n >= 3: continuation through the internal resonances


def test_chain_eigenfrequencies_are_the_shape_modes():
    """Equal masses, A_sh = k I: omega_j^2 = k (2 - 2 cos(j pi / n)) / m; n = 2 gives ex:resonance's sqrt(2k)."""
    from proofs_check.examples import ex_resonance

    assert explore.chain_eigenfrequencies(ex_resonance()) == pytest.approx([2.0], rel=1e-12)
    chain = explore.Chain((1.0,) * 4, None, k=3)
    expected = np.sqrt(3 * (2 - 2 * np.cos(np.arange(1, 4) * np.pi / 4)))
    np.testing.assert_allclose(explore.chain_eigenfrequencies(chain.model_at(1.0)), expected, rtol=1e-12)


def test_chain_laws_are_strongly_monotone_and_their_numeric_twin_is_the_formula():
    """dF/dv >= mu_hat > 0 on samples (hyp:A4 by construction: the project's symbolic A4 checker returns
    'undetermined' on the sqrt(v^2 + eps^2) term after ~30 s, so it is not asked here)."""
    from proofs_check.symbols import T as T_SYM
    from proofs_check.symbols import V as V_SYM

    chain = explore.draw_chain(np.random.default_rng(4), 3)
    assert chain == explore.draw_chain(np.random.default_rng(4), 3)  # seeded
    model = chain.model_at(1.3)
    rng = np.random.default_rng(0)
    v = rng.normal(scale=3.0, size=40)
    for law, cl in zip(model.friction, chain.laws):
        assert cl.mu_hat > 0
        ref = sp.lambdify((T_SYM, V_SYM), law.expr, modules="numpy")
        dref = sp.lambdify((T_SYM, V_SYM), sp.diff(law.expr, V_SYM), modules="numpy")
        for t in (0.0, 0.7, 2.1):
            np.testing.assert_allclose(law(t, v), ref(t, v), rtol=1e-13, atol=1e-13)
            np.testing.assert_allclose(law.dv(t, v), dref(t, v), rtol=1e-13, atol=1e-13)
            assert np.all(law.dv(t, v) >= cl.mu_hat - 1e-12)  # hyp:A4 with mu_hat


def test_bounded_friction_control_runs_away_at_the_first_eigenfrequency():
    """The control (hyp:A4 fails) must show growth: its branch towards omega_1 is 'unbounded'."""
    chain = explore.Chain((1.0, 0.7, 0.5), None)
    om = explore.chain_eigenfrequencies(chain.model_at(1.0))
    out = explore._continue_chain(chain, explore.CONTROL_W_LOW * om[0], float(om[0]),
                                  amplitude_limit=explore.CONTROL_AMPLITUDE_LIMIT)
    assert out.branch.status == "unbounded" and out.gain > explore.CONTROL_AMPLITUDE_LIMIT
    assert out.peak_frequency < om[0]


@pytest.mark.slow
def test_default_chain_exploration_reports_evidence_and_the_control():
    import json

    res = explore.explore_chain_resonance(seed=0)
    assert res.conclusion.startswith("evidence, not proof: ")
    assert res.control.branch.status == "unbounded" and "runs away" in res.conclusion
    best = res.outcomes[res.best]
    assert best.branch.as_predicted and best.gain > 1  # a resonance peak was crossed, bounded
    lo, hi = best.branch.points[0].parameter, best.branch.points[-1].parameter
    assert lo < best.eigenfrequencies[0] and best.eigenfrequencies[-1] < hi
    data = json.loads(json.dumps(res.to_dict(), allow_nan=False))
    assert {"outcomes", "control", "best", "conclusion"} <= set(data)


def test_chain_sizes_must_be_at_least_three():
    with pytest.raises(ValueError):
        explore.explore_chain_resonance(sizes=(2,))


@pytest.mark.slow
def test_cli_explore_resonance_runs_the_chains_and_keeps_the_two_block_search(capsys):
    from verify.cli import main

    assert main(["explore", "resonance"]) == 0
    out = capsys.readouterr().out
    assert "internal resonances of n >= 3 chains" in out and "bounded friction (control)" in out
    assert "conclusion: evidence, not proof: " in out
    assert main(["explore", "resonance", "--two-block", "--budget", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["budget"] == 1
