"""Tests of proofs_check.prediction: the paper's predictions for a model and their numerical confirmation.

Paper: th:Massera_red, th:attractor_viscous, th:attractor_stiff, prop:incomp, th:glob_existence,
ex:linear, ex:resonance.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from proofs_check.modelfile import load_model, model_from_dict
from proofs_check.prediction import (
    CONVERGED_ATOL,
    UNIQUE_ATOL,
    Attraction,
    Prediction,
    TheoremPrediction,
    Uniqueness,
    _attraction,
    _observe,
    _uniqueness,
    predict_and_confirm,
)

MODELS = Path(__file__).resolve().parent.parent / "models"

#: the paper's mean velocity of ex:linear's gait (Section 6, printed to five digits)
EX_LINEAR_MEAN_VELOCITY = 0.19034


def _theorem(pred: Prediction, tid: str) -> TheoremPrediction:
    return pred.theorem(tid)


def _assert_plain_json(value) -> None:
    """Only JSON types (no numpy scalars), and no NaN/inf floats."""
    if isinstance(value, dict):
        for k, v in value.items():
            assert isinstance(k, str)
            _assert_plain_json(v)
    elif isinstance(value, list):
        for v in value:
            _assert_plain_json(v)
    else:
        assert value is None or type(value) in (bool, int, float, str), type(value)
        if isinstance(value, float):
            assert math.isfinite(value)


@pytest.fixture(scope="module")
def linear() -> Prediction:
    return predict_and_confirm(load_model("paper:ex-linear"))


@pytest.fixture(scope="module")
def resonance() -> Prediction:
    return predict_and_confirm(load_model("paper:ex-resonance"))


@pytest.fixture(scope="module")
def cubic() -> Prediction:
    return predict_and_confirm(load_model(MODELS / "three-block-cubic.toml"))


def test_ex_linear_viscous_attractor_confirmed(linear: Prediction) -> None:
    th = _theorem(linear, "th:attractor_viscous")
    assert th.applies == "yes"
    assert th.confirmed is True, th.evidence
    assert linear.cycle.found and linear.cycle.spectral_radius < 1
    assert linear.attraction.all_converge is True
    assert linear.uniqueness.unique is True
    # mean velocity g*/T of the gait: the paper prints 0.19034; the cycle is accurate to 1e-10
    assert linear.cycle.mean_velocity == pytest.approx(EX_LINEAR_MEAN_VELOCITY, rel=0, abs=1e-6)
    # the fitted rates agree with Floquet's -log(rho)/T
    assert all(r.rate_agrees for r in linear.attraction.runs)


def test_ex_linear_time_dependent_friction_is_competent(linear: Prediction) -> None:
    # the altered statement "prop:incomp holds for ex:linear" is detected: prop:incomp does not apply
    # (mu depends on t) and its conclusion, zero geometric phase, is observed false
    th = _theorem(linear, "prop:incomp")
    assert th.applies == "no" and th.confirmed is None
    assert th.observed is False


def test_to_dict_is_plain_json(linear: Prediction) -> None:
    d = linear.to_dict()
    assert set(d) >= {"hypotheses", "theorems", "cycle", "attraction", "uniqueness", "growth", "tolerances"}
    _assert_plain_json(d)
    assert json.loads(json.dumps(d, allow_nan=False)) == d
    for th in d["theorems"]:
        assert {"id", "applies", "predicts", "confirmed", "evidence"} <= set(th)


def test_constant_viscous_incompetent() -> None:
    pred = predict_and_confirm(load_model(MODELS / "constant-viscous.toml"))
    th = _theorem(pred, "prop:incomp")
    assert th.applies == "yes"
    assert th.confirmed is True, th.evidence
    assert abs(pred.cycle.geometric_phase) <= 1e-8
    assert _theorem(pred, "th:attractor_viscous").confirmed is True


def test_ex_resonance_no_cycle_growth(resonance: Prediction) -> None:
    assert resonance.hypotheses.status("hyp:A4").value == "fails"
    th = _theorem(resonance, "th:Massera_red")
    assert th.applies == "no" and "hyp:A4" in th.missing
    assert th.confirmed is None
    assert resonance.cycle.found is False and resonance.cycle.reason
    g = resonance.growth
    assert g.completed and g.trend == "growing"
    assert len(g.max_abs_z_per_period) == g.periods
    # linear resonant growth: max |z| per period increases steadily
    assert g.slope_per_period > 1.0
    assert resonance.attraction.computed is False
    # th:glob_existence applies (A4* holds) and the 40-period run confirms forward existence
    assert _theorem(resonance, "th:glob_existence").confirmed is True


def test_cubic_massera_confirmed_without_global_lipschitz(cubic: Prediction) -> None:
    # cubic friction: no global Lipschitz constant, so (A6) fails (C_f unbounded) and the
    # stiff-body theorem does not apply, while th:Massera_red (A1-A5) does and is confirmed
    assert cubic.hypotheses.status("hyp:stiffbody/corrected").value == "fails"
    # C_f = sup |f'| is unbounded; hypotheses.to_dict writes +inf as verify.render.jsonout does ("Infinity")
    assert cubic.to_dict()["hypotheses"]["verdicts"][-1]["constants"]["C_f_upper"] == "Infinity"
    assert _theorem(cubic, "cor:contrazione_lip").applies == "no"
    stiff = _theorem(cubic, "th:attractor_stiff")
    assert stiff.applies == "no" and stiff.confirmed is None and stiff.observed is True
    th = _theorem(cubic, "th:Massera_red")
    assert th.applies == "yes"
    assert th.confirmed is True, th.evidence


def test_wrong_cycle_is_rejected(linear: Prediction) -> None:
    """An altered cycle state (shifted by 1e-3) does not attract the forward solutions and is not what
    shooting returns: the confirmation depends on the computed cycle, not on a literal."""
    model = load_model("paper:ex-linear")
    eta = linear.cycle.state0.array() + 1e-3
    starts = [np.array(r.start) for r in linear.attraction.runs]
    att = _attraction(model, eta, linear.cycle.spectral_radius, starts)
    assert att.all_converge is False
    assert all(r.final_distance > CONVERGED_ATOL for r in att.runs)
    uni = _uniqueness(model, eta, starts[:1], 1e-10)
    assert uni.unique is False and uni.runs[0].distance_to_cycle > UNIQUE_ATOL
    cycle = dataclasses.replace(linear.cycle, spectral_radius=1.2)
    ok, evidence = _observe("th:attractor_viscous", cycle, att, uni, linear.growth)
    assert ok is False and "rho >= 1" in evidence


_NOT_COMPUTED = (Attraction(computed=False, starts=0, all_converge=None, reason="no cycle"),
                 Uniqueness(computed=False, starts=0, unique=None, reason="no cycle"))


def test_bounded_but_no_cycle_is_undetermined(linear: Prediction) -> None:
    # a bounded horizon run with no cycle found: the cycle search failed, a numerical failure, not a
    # contradiction of th:Massera_red (bounded solution -> periodic solution): undetermined, with the
    # solver's reason in the evidence; a growing run does not exhibit the premise: undetermined too
    cycle = dataclasses.replace(linear.cycle, found=False, reason="solver failed")
    ok, evidence = _observe("th:Massera_red", cycle, *_NOT_COMPUTED, linear.growth)
    assert ok is None and "numerical" in evidence and "solver failed" in evidence
    growing = dataclasses.replace(linear.growth, trend="growing")
    ok, _ = _observe("th:Massera_red", cycle, *_NOT_COMPUTED, growing)
    assert ok is None


def test_failed_attraction_run_is_undetermined(linear: Prediction) -> None:
    # one forward integration failing decides nothing: the attractor is undetermined, not contradicted
    failed = dataclasses.replace(linear.attraction.runs[0], completed=False, converged=False, reason="overflow")
    att = dataclasses.replace(linear.attraction, runs=(failed,) + linear.attraction.runs[1:], all_converge=None)
    ok, evidence = _observe("th:attractor_viscous", linear.cycle, att, linear.uniqueness, linear.growth)
    assert ok is None and "failed" in evidence


def test_numerical_failure_is_never_a_false_confirmation() -> None:
    # masses 1e-300: every integration of eq:reduced overflows (M^-1 ~ 1e300); the hypotheses hold
    # (viscous, time-periodic mu > 0), so each applicable result is undetermined, never contradicted
    model = model_from_dict({"name": "tiny-masses", "period": 1, "masses": [1e-300, 1e-300], "stiffness": 1,
                             "rest_lengths": ["cos(2*pi*t)"], "friction": "(2 + sin(2*pi*t))*v"})
    pred = predict_and_confirm(model)
    assert pred.cycle.found is False and "overflow" in pred.cycle.reason
    assert pred.growth.completed is False
    applicable = [t for t in pred.theorems if t.applies == "yes"]
    assert {"th:glob_existence", "th:attractor_viscous", "th:Massera_red"} <= {t.id for t in applicable}
    for t in applicable:
        assert t.confirmed is None, (t.id, t.evidence)
    assert all(t.confirmed is not False for t in pred.theorems)
    assert "numerical" in pred.theorem("th:attractor_viscous").evidence
    assert "overflow" in pred.theorem("th:glob_existence").evidence
    json.dumps(pred.to_dict(), allow_nan=False)


def test_from_dict_round_trip(linear: Prediction, resonance: Prediction) -> None:
    for pred in (linear, resonance):
        d = json.loads(json.dumps(pred.to_dict(), allow_nan=False))
        assert Prediction.from_dict(d).to_dict() == pred.to_dict()


def test_seed_reproducible() -> None:
    model = load_model(MODELS / "constant-viscous.toml")
    a = predict_and_confirm(model, seed=7).to_dict()
    b = predict_and_confirm(model, seed=7).to_dict()
    assert a == b
