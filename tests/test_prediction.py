"""Tests of proofs_check.prediction: the paper's predictions for a model and their numerical confirmation.

Paper: th:Massera_red, th:attractor_viscous, th:attractor_stiff, prop:incomp, th:glob_existence,
ex:linear, ex:resonance.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from proofs_check.modelfile import load_model
from proofs_check.prediction import (
    CONVERGED_ATOL, UNIQUE_ATOL, Prediction, _attraction, _cycle_state, _observe, _uniqueness, predict_and_confirm,
)

MODELS = Path(__file__).resolve().parent.parent / "models"

#: the paper's mean velocity of ex:linear's gait (Section 6, printed to five digits)
EX_LINEAR_MEAN_VELOCITY = 0.19034


def _theorem(pred: Prediction, tid: str) -> dict:
    return next(t for t in pred.theorems if t["id"] == tid)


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
    assert th["applies"] == "yes"
    assert th["confirmed"] is True, th["evidence"]
    assert linear.cycle["found"] and linear.cycle["spectral_radius"] < 1
    assert linear.attraction["all_converge"] is True
    assert linear.uniqueness["unique"] is True
    # mean velocity g*/T of the gait: the paper prints 0.19034; the cycle is accurate to 1e-10
    assert linear.cycle["mean_velocity"] == pytest.approx(EX_LINEAR_MEAN_VELOCITY, rel=0, abs=1e-6)
    # the fitted rates agree with Floquet's -log(rho)/T
    assert all(r["rate_agrees"] for r in linear.attraction["runs"])


def test_ex_linear_time_dependent_friction_is_competent(linear: Prediction) -> None:
    # the altered statement "prop:incomp holds for ex:linear" is detected: prop:incomp does not apply
    # (mu depends on t) and its conclusion, zero geometric phase, is observed false
    th = _theorem(linear, "prop:incomp")
    assert th["applies"] == "no" and th["confirmed"] is None
    assert th["observed"] is False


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
    assert th["applies"] == "yes"
    assert th["confirmed"] is True, th["evidence"]
    assert abs(pred.cycle["geometric_phase"]) <= 1e-8
    assert _theorem(pred, "th:attractor_viscous")["confirmed"] is True


def test_ex_resonance_no_cycle_growth(resonance: Prediction) -> None:
    assert resonance.hypotheses.status("hyp:A4").value == "fails"
    th = _theorem(resonance, "th:Massera_red")
    assert th["applies"] == "no" and "hyp:A4" in th["missing"]
    assert th["confirmed"] is None
    assert resonance.cycle["found"] is False and resonance.cycle["reason"]
    g = resonance.growth
    assert g["completed"] and g["trend"] == "growing"
    assert len(g["max_abs_z_per_period"]) == g["periods"]
    # linear resonant growth: max |z| per period increases steadily
    assert g["slope_per_period"] > 1.0
    assert resonance.attraction["computed"] is False
    # th:glob_existence applies (A4* holds) and the 40-period run confirms forward existence
    assert _theorem(resonance, "th:glob_existence")["confirmed"] is True


def test_cubic_massera_confirmed_without_global_lipschitz(cubic: Prediction) -> None:
    # cubic friction: no global Lipschitz constant, so (A6) fails (C_f unbounded) and the
    # stiff-body theorem does not apply, while th:Massera_red (A1-A5) does and is confirmed
    assert cubic.hypotheses.status("hyp:stiffbody/corrected").value == "fails"
    # C_f = sup |f'| is unbounded; hypotheses.to_dict writes +inf as verify.render.jsonout does ("Infinity")
    assert cubic.to_dict()["hypotheses"]["verdicts"][-1]["constants"]["C_f_upper"] == "Infinity"
    assert _theorem(cubic, "cor:contrazione_lip")["applies"] == "no"
    stiff = _theorem(cubic, "th:attractor_stiff")
    assert stiff["applies"] == "no" and stiff["confirmed"] is None and stiff["observed"] is True
    th = _theorem(cubic, "th:Massera_red")
    assert th["applies"] == "yes"
    assert th["confirmed"] is True, th["evidence"]


def test_wrong_cycle_is_rejected(linear: Prediction) -> None:
    """An altered cycle state (shifted by 1e-3) does not attract the forward solutions and is not what
    shooting returns: the confirmation depends on the computed cycle, not on a literal."""
    model = load_model("paper:ex-linear")
    eta = _cycle_state(linear.cycle) + 1e-3
    starts = [np.array(r["start"]) for r in linear.attraction["runs"]]
    att = _attraction(model, eta, linear.cycle["spectral_radius"], starts)
    assert att["all_converge"] is False
    assert all(r["final_distance"] > CONVERGED_ATOL for r in att["runs"])
    uni = _uniqueness(model, eta, starts[:1], 1e-10)
    assert uni["unique"] is False and uni["runs"][0]["distance_to_cycle"] > UNIQUE_ATOL
    cycle = dict(linear.cycle, spectral_radius=1.2)
    ok, evidence = _observe("th:attractor_viscous", cycle, att, uni, linear.growth)
    assert ok is False and "rho >= 1" in evidence


def test_bounded_but_no_cycle_contradicts_massera(linear: Prediction) -> None:
    # a bounded horizon run with no cycle found would contradict th:Massera_red (bounded solution ->
    # periodic solution): reported as False, not as undecided
    cycle = {"found": False, "reason": "solver failed"}
    ok, _ = _observe("th:Massera_red", cycle, {}, {}, linear.growth)
    assert ok is False
    growing = dict(linear.growth, trend="growing")
    ok, _ = _observe("th:Massera_red", cycle, {}, {}, growing)
    assert ok is None


def test_seed_reproducible() -> None:
    model = load_model(MODELS / "constant-viscous.toml")
    a = predict_and_confirm(model, seed=7).to_dict()
    b = predict_and_confirm(model, seed=7).to_dict()
    assert a == b
