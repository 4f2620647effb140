"""Tests of proofs_check.dynamics.continuation: pseudo-arclength continuation of the limit cycle.

Fast: coarse tolerances (tol = 1e-6) and branches of ~10-20 points.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import sympy as sp

from proofs_check.dynamics import continuation as cont
from proofs_check.dynamics.continuation import Branch, BranchPoint, continue_branch
from proofs_check.dynamics.gait import gait
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import integrate_variational
from proofs_check.examples import ex_linear
from proofs_check.friction import saturating, smooth_dry, viscous
from proofs_check.model import CrawlerModel
from proofs_check.symbols import T

K, A = 2, 3
W_RES = math.sqrt(2 * K)  # ex:resonance's internal resonance


def resonance_family(law):
    """ex:resonance's crawler with forcing frequency w (T = 2 pi / w) and friction ``law`` on both blocks."""
    def at(w: float) -> CrawlerModel:
        w = sp.Rational(repr(w))
        return CrawlerModel(name=f"resonant crawler w = {w}", period=2 * sp.pi / w, masses=(sp.Integer(1),) * 2,
                            stiffness=sp.Integer(K), friction=(law, law), rest_lengths=(A * sp.cos(w * T),))
    return at


def linear_family(amplitude: float) -> CrawlerModel:
    """ex:linear with its forcing amplitude 5 replaced by ``amplitude``."""
    base = ex_linear()
    return CrawlerModel(name=f"ex:linear A = {amplitude}", period=base.period, masses=base.masses,
                        stiffness=base.stiffness, friction=base.friction,
                        rest_lengths=(sp.Rational(repr(amplitude)) * sp.cos(2 * sp.pi * T),))


def test_flow_matches_the_variational_equations_and_the_gait():
    """The continuation's own period integration is simulate.integrate_variational and gait's phase."""
    model = resonance_family(saturating(sp.Rational(1, 2), sp.Rational(1, 2), sp.Rational(1, 2)))(1.5)
    eta = np.array([0.7, -0.3, 1.1])
    fl = cont._flow(model, eta, rtol=1e-11, var_rtol=1e-11, samples=True)
    ref = integrate_variational(model, eta, model.T)
    np.testing.assert_allclose(fl.final, ref.final, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(fl.monodromy, ref.monodromy, rtol=1e-7, atol=1e-8)
    assert fl.trace_integral == pytest.approx(ref.trace_integral, rel=1e-9, abs=1e-9)
    orbit = find_cycle(model, tol=1e-10)
    on = cont._flow(model, orbit.state0, rtol=1e-11, var_rtol=1e-11)
    assert on.phase / model.T == pytest.approx(gait(model, orbit).mean_velocity, rel=1e-7, abs=1e-9)


def test_strongly_monotone_law_through_the_resonance_gives_one_fold_free_branch():
    """(A4) holds: the branch crosses w = sqrt(2k) without fold, all multipliers inside (th:Massera_red)."""
    law = saturating(sp.Rational(1, 2), sp.Rational(1, 2), sp.Rational(1, 2))
    branch = continue_branch(resonance_family(law), 1.5, 2.5, parameter_name="w", tol=1e-6)
    assert branch.status == "complete" and branch.points[-1].parameter == 2.5
    assert branch.fold_free and not branch.crossings and branch.all_inside and branch.as_predicted
    assert branch.conclusion(True).startswith("one fold-free branch, all multipliers inside the unit circle: "
                                              "as th:Massera_red predicts under (A1)-(A5)")
    lams = [p.parameter for p in branch.points]
    assert all(b > a for a, b in zip(lams, lams[1:]))  # a graph over w
    # the resonance peak is inside the interval, bounded by the energy estimate 2kA/(mu w) (explore.py)
    peak = max(branch.points, key=lambda p: p.max_shape)
    assert 1.7 < peak.parameter < 2.3 and peak.max_shape < 2 * K * A / (0.5 * peak.parameter)
    data = json.loads(json.dumps(branch.to_dict(True)))
    assert {"parameter", "state", "mean_velocity", "spectral_radius", "multipliers"} <= set(data["points"][0])
    assert data["as_predicted"] and data["events"] == []


def test_bounded_friction_at_the_resonance_is_reported_unbounded():
    """(A4) fails (ex:resonance's law): towards w = sqrt(2k) the amplitude runs away, the branch is 'unbounded'."""
    branch = continue_branch(resonance_family(smooth_dry()), 1.9, W_RES, parameter_name="w", tol=1e-5,
                             amplitude_limit=10.0)
    assert branch.status == "unbounded"
    assert branch.points[-1].max_shape > 10 * branch.points[0].max_shape
    assert branch.points[-1].parameter < W_RES
    text = branch.conclusion(False)
    assert text.startswith("unbounded: ") and "(A4) fails" in text and not branch.as_predicted


def test_linear_forcing_amplitude_gives_mean_velocity_linear_in_it():
    """ex:linear is affine in the forcing: the cycle and g*/T are proportional to the amplitude (exact reference)."""
    branch = continue_branch(linear_family, 1.0, 5.0, parameter_name="A", tol=1e-8)
    assert branch.status == "complete" and branch.as_predicted
    ratios = np.array([p.mean_velocity / p.parameter for p in branch.points])
    np.testing.assert_allclose(ratios, ratios[0], rtol=1e-6)
    states = np.array([p.state / p.parameter for p in branch.points])
    np.testing.assert_allclose(states, np.broadcast_to(states[0], states.shape), rtol=1e-6, atol=1e-7)


def test_tangent_keeps_its_orientation_through_a_fold():
    """On the circle x^2 + lam^2 = 1 the bordered tangent passes the fold at lam = 1, where dlam/ds changes sign."""
    def DG(x, lam):
        return np.array([[2 * x, 2 * lam]])

    tau = cont._tangent(DG(-0.6, 0.8), None, 1.0)
    assert tau[-1] > 0
    x, lam = -0.6, 0.8
    signs = []
    for _ in range(40):
        x, lam = np.array([x, lam]) + 0.1 * tau
        r = math.hypot(x, lam)
        x, lam = x / r, lam / r  # the exact corrector
        tau = cont._tangent(DG(x, lam), tau, 1.0)
        signs.append(np.sign(tau[-1]))
    assert signs[0] > 0 and -1 in signs  # the fold at (0, 1) was passed, not bounced off


def _pt(lam: float, mult: list[complex], tangent: float = 1.0) -> BranchPoint:
    m = np.array(mult, dtype=complex)
    return BranchPoint(lam, np.zeros(3), 0.0, 1.0, m, float(np.max(np.abs(m))), tangent, 2, 0.1)


@pytest.mark.parametrize(("after", "kind"), [
    ([1.2, 0.3], "multiplier +1"),
    ([-1.1, 0.3], "multiplier -1"),
    ([1.05 * np.exp(0.7j), 1.05 * np.exp(-0.7j)], "complex pair"),
])
def test_crossings_are_classified(after, kind):
    before = _pt(1.0, [0.9 * a / abs(a) for a in after])
    ev = cont._crossing(before, _pt(1.1, after), 1)
    assert ev is not None and ev.kind == kind and 1.0 <= ev.parameter <= 1.1
    assert cont._crossing(before, _pt(1.1, [0.95 * a / abs(a) for a in after]), 1) is None


def test_conclusion_names_folds_and_crossings():
    pts = (_pt(1.0, [0.5]), _pt(1.5, [1.2], tangent=-1.0))
    br = Branch("k", 1.0, 2.0, pts, (cont.BranchEvent("fold", 1, 1.4, "x"),
                                      cont.BranchEvent("multiplier +1", 1, 1.3, "y")), "returned", "left")
    text = br.conclusion(True)
    assert "1 fold(s) at k ~ 1.4" in text and "multiplier +1 at k ~ 1.3" in text and "check the numerics" in text
    assert not br.as_predicted


def test_start_equal_to_stop_is_refused():
    with pytest.raises(ValueError):
        continue_branch(linear_family, 1.0, 1.0)


def test_viscous_constant_family_is_as_predicted():
    """Constant viscous friction in a frequency sweep: linear, always attracting."""
    def at(w: float) -> CrawlerModel:
        w = sp.Rational(repr(w))
        return CrawlerModel(name="viscous", period=2 * sp.pi / w, masses=(sp.Integer(1),) * 2, stiffness=sp.Integer(K),
                            friction=(viscous(1), viscous(2)), rest_lengths=(sp.cos(w * T),))
    branch = continue_branch(at, 1.0, 3.0, parameter_name="w", tol=1e-6)
    assert branch.as_predicted


def test_cli_continue_json_and_plot(tmp_path, capsys):
    """verify continue on the parametrised ex:linear: one fold-free branch, JSON points, the figure written."""
    from verify.cli import main

    code = main(["continue", "models/ex-linear-param.toml", "--param", "A=1:3", "--tol", "1e-6", "--json",
                 "--plot", str(tmp_path / "branch")])
    assert code == 0
    data = json.loads(capsys.readouterr().out)["continuation"]
    assert data["status"] == "complete" and data["a4"] is True and data["as_predicted"]
    assert data["conclusion"].startswith("one fold-free branch")
    assert {"parameter", "state", "mean_velocity", "spectral_radius", "multipliers"} <= set(data["points"][0])
    assert (tmp_path / "branch.png").stat().st_size > 0 and (tmp_path / "branch.pdf").stat().st_size > 0


@pytest.mark.parametrize("param", ["A=1", "A=2:2", "=1:2", "A=1:x"])
def test_cli_continue_rejects_a_bad_interval(param, capsys):
    from verify.cli import main

    with pytest.raises(SystemExit) as info:  # argparse's type for --param refuses it while parsing
        main(["continue", "models/ex-linear-param.toml", "--param", param])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("verify: error: argument --param: ") and err.count("\n") == 1, err


RESONANCE_TOML = """
name = "resonance-bounded"
period = "2*pi/w"
masses = [1, 1]
stiffness = 2
rest_lengths = ["3*cos(w*t)"]
friction = ["atan(v)*(5 - atan(v))/4", "atan(v)*(5 - atan(v))/4"]

[parameters]
w = 1.5
"""


@pytest.mark.slow
def test_cli_continue_reports_the_bounded_law_unbounded_near_resonance(tmp_path, capsys):
    """ex:resonance's bounded law (hyp:A4 fails) with w up to sqrt(2k)."""
    from verify.cli import main

    path = tmp_path / "resonance.toml"
    path.write_text(RESONANCE_TOML, encoding="utf-8")
    code = main(["continue", str(path), "--param", "w=1.9:2", "--tol", "1e-5", "--amplitude-limit", "10"])
    assert code == 0
    out = capsys.readouterr().out
    assert "(A4) at the interval's ends: fails" in out
    assert "conclusion: unbounded: " in out and "th:Massera_red does not apply" in out
