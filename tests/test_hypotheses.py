"""The verdicts of proofs_check.hypotheses on hand-made models, in both directions.

Each hypothesis is checked on a model where it holds and on one where it fails; the certified
constants are compared with exact values; laws whose violation hides in a window far narrower than
any sampling grid must never be declared to satisfy the hypothesis.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from strategies import friction_laws_with_constant, lipschitz_friction_laws, non_monotone_friction_laws

from proofs_check.examples import ex_linear, ex_resonance
from proofs_check.friction import FrictionLaw, directional, linear_cubic, saturating, smooth_dry, viscous
from proofs_check.hypotheses import (
    SAMPLE_V,
    TAIL_R,
    HypothesesReport,
    HypothesisVerdict,
    applicable_theorems,
    check_hypotheses,
)
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T, V

HOLDS, FAILS, UNDET = Status.HOLDS, Status.FAILS, Status.UNDETERMINED
#: accuracy promised for the certified constants (mu_hat lower bound, C_f upper bound)
CONST_ATOL = 1e-3
SLOW = settings(max_examples=4, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def crawler(laws, *, masses=None, k=1, period=1, stiffness=None) -> CrawlerModel:
    """A crawler with the given laws (one per block), equal unit masses unless given, A_sh = k I."""
    laws = tuple(laws)
    n = len(laws)
    w = 2 * sp.pi / sp.sympify(period)
    return CrawlerModel(name="test", period=sp.sympify(period),
                        masses=tuple(sp.sympify(m) for m in (masses or [1] * n)),
                        stiffness=stiffness if stiffness is not None else sp.sympify(k), friction=laws,
                        rest_lengths=tuple(sp.cos(w * T) / 2 for _ in range(n - 1)))


def law(expr) -> FrictionLaw:
    return FrictionLaw(sp.sympify(expr))


# ---------------------------------------------------------------------- hyp:A4, mu_hat

MU_HAT_CASES = [
    (viscous(2 + sp.sin(2 * sp.pi * T)), 1.0),
    (linear_cubic(sp.Rational(1, 2), sp.Rational(3, 10)), 0.5),
    (saturating(1, sp.Rational(1, 2), sp.Rational(1, 10)), 1.0),   # inf approached as |v| -> oo
    (directional(2, 4), 2.0),                                      # 3v - |v|: slopes 2 and 4
]


@pytest.mark.parametrize("friction,mu_hat", MU_HAT_CASES, ids=[c[0].name for c in MU_HAT_CASES])
def test_mu_hat_is_a_certified_lower_bound_within_tolerance(friction, mu_hat):
    rep = check_hypotheses(crawler([friction, friction]))
    a4 = rep["hyp:A4"]
    assert a4.status is HOLDS
    lower, upper = a4.constants["mu_hat_lower"], a4.constants["mu_hat_upper"]
    assert lower <= mu_hat <= lower + CONST_ATOL
    assert upper >= mu_hat - 1e-12  # a certified point value can not undercut the infimum


@SLOW
@given(pair=friction_laws_with_constant())
def test_mu_hat_on_drawn_monotone_laws(pair):
    friction, mu_hat = pair
    a4 = check_hypotheses(crawler([friction, friction]))["hyp:A4"]
    assert a4.status is HOLDS, a4.evidence
    assert a4.constants["mu_hat_lower"] <= float(mu_hat) <= a4.constants["mu_hat_lower"] + CONST_ATOL


@pytest.mark.parametrize("friction", [smooth_dry(), law(sp.atan(V)), law(2 * sp.tanh(V / 3))],
                         ids=["smooth_dry", "atan", "tanh"])
def test_bounded_laws_fail_A4_for_every_mu(friction):
    a4 = check_hypotheses(crawler([friction, friction]))["hyp:A4"]
    assert a4.status is FAILS
    assert "for every mu > 0" in a4.evidence
    w = a4.witness
    # the pair violates the monotonicity inequality for the stated mu
    f = sp.lambdify((T, V), friction.expr)
    inner = (f(w["t"], w["w"]) - f(w["t"], w["v"])) * (w["w"] - w["v"])
    assert inner < w["mu"] * (w["w"] - w["v"]) ** 2
    assert a4.constants["mu_hat_lower"] <= 0.0 + 1e-12


@SLOW
@given(friction=non_monotone_friction_laws())
def test_drawn_non_monotone_laws_never_hold_A4(friction):
    a4 = check_hypotheses(crawler([friction, friction]))["hyp:A4"]
    assert a4.status is FAILS, a4.evidence


def test_exact_zero_of_the_coefficient_fails_A4():
    # mu(t) = 1 + sin(2 pi t) >= 0 vanishes at t = 3/4: no mu_hat > 0, though no value is negative
    a4 = check_hypotheses(crawler([viscous(1 + sp.sin(2 * sp.pi * T))] * 2))["hyp:A4"]
    assert a4.status is FAILS and a4.witness["t"] == pytest.approx(0.75, abs=1e-12)


# ---------------------------------------------------------------------- narrow windows

C_IRR = sp.sqrt(2) / sp.Rational(9, 2)  # 0.31426968..., irrational: no grid contains it
W = sp.Rational(1, 10**4)


def _v_window_law() -> FrictionLaw:
    # dF/dv = 1 - 2 e^{-x^2}(1 - 2x^2), x = (v - c)/w: -1 at v = c, >= 0 outside |v - c| < ~0.6 w;
    # the constant keeps F(t, 0) = 0 exactly
    return law(V - 2 * (V - C_IRR) * sp.exp(-((V - C_IRR) / W) ** 2) - 2 * C_IRR * sp.exp(-(C_IRR / W) ** 2))


def _t_window_law() -> FrictionLaw:
    # mu(t) = 1 - 2 exp(-(sin(pi (t - c))/w)^2): 1-periodic, negative only for |t - c| < ~w/3
    return viscous(1 - 2 * sp.exp(-(sp.sin(sp.pi * (T - C_IRR)) / W) ** 2))


def test_sampling_grid_misses_the_windows():
    # the premise of the next tests: a grid-based check would see no violation at all
    vs = np.linspace(-TAIL_R, TAIL_R, SAMPLE_V)
    dv = sp.lambdify(V, sp.diff(_v_window_law().expr, V))(vs)
    assert np.min(dv) > 0.99
    ts = np.linspace(0.0, 1.0, 1001)
    mu = sp.lambdify(T, sp.diff(_t_window_law().expr, V))(ts)
    assert np.min(mu) > 0.99


def test_violation_in_a_narrow_v_window_is_never_holds():
    rep = check_hypotheses(crawler([_v_window_law()] * 2))
    a4 = rep["hyp:A4"]
    assert a4.status in (FAILS, UNDET)
    if a4.status is FAILS:
        c = float(C_IRR)
        assert abs(a4.witness["v"] - c) < 1e-3 and abs(a4.witness["w"] - c) < 1e-3


def test_violation_in_a_narrow_t_window_is_never_holds():
    rep = check_hypotheses(crawler([_t_window_law()] * 2))
    for hid in ("hyp:A4", "hyp:Dfric", "eq:viscous"):
        v = rep[hid]
        assert v.status in (FAILS, UNDET), (hid, v.evidence)
        if v.status is FAILS:
            assert abs(v.witness["t"] - float(C_IRR)) < 1e-3, (hid, v.witness)


def test_lipschitz_spike_in_a_narrow_window_is_never_holds():
    # f' = 1 + (1/100) (1/w) sech^2((v - c)/w) peaks at 101 over a width ~w = 1e-4; a grid sees ~1
    f = law(V + sp.tanh((V - C_IRR) / W) / 100)
    vs = np.linspace(-TAIL_R, TAIL_R, SAMPLE_V)
    assert np.max(sp.lambdify(V, sp.diff(f.expr, V))(vs)) < 1.5
    rep = check_hypotheses(crawler([f] * 3, k=10))  # corrected threshold 4k(1 - cos(pi/3)) = 20
    a6 = rep["hyp:stiffbody/corrected"]
    assert a6.status in (FAILS, UNDET)
    if a6.status is FAILS:
        assert abs(a6.witness["v"] - float(C_IRR)) < 1e-3 and a6.witness["|df/dv|"] > 20


# ---------------------------------------------------------------------- hyp:A1, hyp:A2, hyp:A3, hyp:Dfric

def test_A1_continuity_and_periodicity():
    good = check_hypotheses(crawler([directional(2, 4), law((2 + sp.sign(sp.sin(2 * sp.pi * T))) * V)]))
    assert good["hyp:A1"].status is HOLDS  # |v| is continuous; a jump in t only is Caratheodory
    coulomb = check_hypotheses(crawler([law(V + sp.sign(V) / 10)] * 2))["hyp:A1"]
    assert coulomb.status is FAILS and coulomb.witness["v"] == 0.0
    aperiodic = check_hypotheses(crawler([viscous(2 + sp.sin(T))] * 2))["hyp:A1"]
    assert aperiodic.status is FAILS and "t" in aperiodic.witness


def test_A2_local_lipschitz():
    assert check_hypotheses(crawler([law(V * sp.Abs(V) + V)] * 2))["hyp:A2"].status is HOLDS
    root = check_hypotheses(crawler([law(sp.sqrt(sp.Abs(V)) * sp.sign(V) + V)] * 2))["hyp:A2"]
    assert root.status is FAILS and root.witness["v"] == 0.0


def test_A3_zero_at_rest():
    assert check_hypotheses(crawler([smooth_dry()] * 2))["hyp:A3"].status is HOLDS
    off = check_hypotheses(crawler([law(V + sp.sin(2 * sp.pi * T) ** 2)] * 2))["hyp:A3"]
    assert off.status is FAILS and math.sin(2 * math.pi * off.witness["t"]) ** 2 > 0


def test_Dfric_holds_for_the_bounded_law_and_fails_off_the_origin():
    rep = check_hypotheses(ex_resonance())
    assert rep["hyp:Dfric"].status is HOLDS and rep["hyp:A4"].status is FAILS
    bad = check_hypotheses(crawler([law(V + 1)] * 2))["hyp:Dfric"]
    w = bad.witness
    assert bad.status is FAILS and w["v"] * (w["v"] + 1) < 0


# ---------------------------------------------------------------------- hyp:A5, eq:viscous

def test_A5_brackets_lambda_min():
    rep = check_hypotheses(crawler([viscous(1)] * 3, stiffness=sp.ImmutableMatrix([[3, 1], [1, 3]])))
    a5 = rep["hyp:A5"]
    assert a5.status is HOLDS and a5.constants["k_lower"] <= 2.0 <= a5.constants["k_upper"]
    assert a5.constants["k_upper"] - a5.constants["k_lower"] < 1e-8


def test_viscous_form():
    lin = check_hypotheses(ex_linear())["eq:viscous"]
    assert lin.status is HOLDS and lin.constants["constant_coefficients"] is False
    const = check_hypotheses(crawler([viscous(1), viscous(3)]))["eq:viscous"]
    assert const.status is HOLDS and const.constants["constant_coefficients"] is True
    cubic = check_hypotheses(crawler([linear_cubic(1, 1)] * 2))["eq:viscous"]
    assert cubic.status is FAILS
    negative = check_hypotheses(crawler([viscous(sp.sin(2 * sp.pi * T))] * 2))["eq:viscous"]
    assert negative.status is FAILS and math.sin(2 * math.pi * negative.witness["t"]) < 0


# ---------------------------------------------------------------------- hyp:stiffbody (A6)

def test_A6_printed_holds_corrected_fails_between_the_thresholds():
    # n = 3, k = 2: printed 4k(1 - cos(pi/2)) = 8, corrected 4k(1 - cos(pi/3)) = 4; C_f = 1 + 0.5/0.1 = 6
    f = saturating(1, sp.Rational(1, 2), sp.Rational(1, 10))
    rep = check_hypotheses(crawler([f] * 3, k=2))
    p, c = rep["hyp:stiffbody"], rep["hyp:stiffbody/corrected"]
    assert p.status is HOLDS and c.status is FAILS
    assert p.constants["threshold_printed"][0] <= 8.0 <= p.constants["threshold_printed"][1]
    assert p.constants["threshold_corrected"][0] <= 4.0 <= p.constants["threshold_corrected"][1]
    assert 6.0 <= p.constants["C_f_upper"] <= 6.0 + CONST_ATOL
    notes = {e["id"]: e for e in applicable_theorems(crawler([f] * 3, k=2), rep)}
    assert "note" in notes["th:attractor_stiff"] and notes["th:attractor_stiff"]["applies"] == "no"


def test_A6_two_blocks_thresholds_8k_and_4k():
    rep = check_hypotheses(crawler([viscous(5)] * 2, k=1))
    assert rep["hyp:stiffbody"].status is HOLDS          # 5 < 8k
    assert rep["hyp:stiffbody/corrected"].status is FAILS  # 5 >= 4k
    both = check_hypotheses(crawler([viscous(3)] * 2, k=1))
    assert both["hyp:stiffbody"].status is HOLDS and both["hyp:stiffbody/corrected"].status is HOLDS


@SLOW
@given(triple=lipschitz_friction_laws())
def test_C_f_is_a_certified_upper_bound(triple):
    friction, _, lip = triple
    c = check_hypotheses(crawler([friction] * 2, k=100))["hyp:stiffbody/corrected"]
    assert float(lip) <= c.constants["C_f_upper"] <= float(lip) + CONST_ATOL


def test_A6_fails_for_unequal_masses_laws_and_cubic_friction():
    f = viscous(1)
    masses = check_hypotheses(crawler([f] * 3, masses=[1, 2, 1], k=10))
    assert masses["hyp:stiffbody"].status is FAILS and masses["hyp:stiffbody"].witness["block"] == 2
    laws = check_hypotheses(crawler([f, viscous(2), f], k=10))
    assert laws["hyp:stiffbody/corrected"].status is FAILS and laws["hyp:stiffbody/corrected"].witness["block"] == 2
    cubic = check_hypotheses(crawler([linear_cubic(1, sp.Rational(1, 10))] * 3, k=10))
    assert cubic["hyp:stiffbody"].status is FAILS and math.isinf(cubic["hyp:stiffbody"].constants["C_f_upper"])


# ---------------------------------------------------------------------- which results apply

def test_applicable_theorems_on_the_paper_examples():
    lin = {e["id"]: e for e in applicable_theorems(ex_linear(), check_hypotheses(ex_linear()))}
    assert lin["th:attractor_viscous"]["applies"] == "yes"
    assert lin["prop:incomp"]["applies"] == "no"         # time-dependent coefficients
    assert lin["th:attractor_stiff"]["applies"] == "no"  # unequal laws
    res = {e["id"]: e for e in applicable_theorems(ex_resonance(), check_hypotheses(ex_resonance()))}
    assert res["th:glob_existence"]["applies"] == "yes"
    assert res["th:Massera_red"]["applies"] == "no" and res["th:Massera_red"]["missing"] == ["hyp:A4"]
    const = crawler([viscous(1), viscous(3), viscous(2)], k=3)
    inc = {e["id"]: e for e in applicable_theorems(const, check_hypotheses(const))}
    assert inc["prop:incomp"]["applies"] == "yes" and "zero geometric phase" in inc["prop:incomp"]["predicts"]


def test_report_round_trips_through_json():
    rep = check_hypotheses(ex_resonance())
    data = json.loads(json.dumps(rep.to_dict()))
    again = HypothesesReport.from_dict(data)
    assert [v.status for v in again.verdicts] == [v.status for v in rep.verdicts]
    assert again["hyp:A4"].witness == rep["hyp:A4"].witness


def test_verdicts_are_check_verdicts_with_witness_and_constants_as_details():
    rep = check_hypotheses(ex_resonance())
    a4 = rep["hyp:A4"]
    assert isinstance(a4, HypothesisVerdict) and isinstance(a4, Verdict)
    assert a4.details == {"witness": a4.witness, "constants": a4.constants}
    assert list(a4.to_dict()) == ["id", "status", "method", "scope", "evidence", "tolerance", "printed", "witness",
                                  "constants"]
    assert a4.to_dict()["status"] == "fails" and type(a4.to_dict()["status"]) is str


def test_a_stiff_body_whose_A_sh_does_not_commute_with_PPT_is_flagged_as_outside_the_published_proof() -> None:
    """lemma:stiff_dissip's proof needs B = P P^T A_sh / m symmetric (the gap of check_B_symmetry): a
    model with (A6) but A_sh = diag(1, 100) gets the note next to 'applies'; A_sh = k I does not."""
    import sympy as sp

    from proofs_check.friction import saturating
    from proofs_check.hypotheses import applicable_theorems, check_hypotheses
    from proofs_check.hypotheses.model import ashes_commute_with_PPT
    from proofs_check.model import CrawlerModel
    from proofs_check.symbols import T

    def model(stiffness):
        return CrawlerModel(name="stiff", period=sp.Integer(1), masses=(sp.Integer(1),) * 3, stiffness=stiffness,
                            friction=(saturating(sp.Rational(1, 2), sp.Rational(1, 5), sp.Integer(1)),) * 3,
                            rest_lengths=(sp.sin(2 * sp.pi * T) / 3, sp.cos(2 * sp.pi * T) / 3))

    diag, scalar = model(sp.Matrix([[1, 0], [0, 100]])), model(sp.Integer(5))
    assert not ashes_commute_with_PPT(diag) and ashes_commute_with_PPT(scalar)
    for m, flagged in ((diag, True), (scalar, False)):
        entries = {e["id"]: e for e in applicable_theorems(m, check_hypotheses(m))}
        for tid in ("th:attractor_stiff", "lemma:stiff_dissip"):
            assert entries[tid]["applies"] == "yes"
            assert ("proof_gap" in entries[tid]) is flagged
        assert "proof_gap" not in entries["th:Massera_red"]
