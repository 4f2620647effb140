"""Each numeric check passes on the paper's statement and never says "holds" on a negative control.

The alterations are made through the checks' keyword-only knobs (a model outside the hypotheses, a
wrong rate, a wrong shift, a wrong sign); the registry calls every check with the defaults only. Every
check has a control *model* on which its conclusion is false (unbounded: ex:resonance; no attractor:
negative friction; two attracting fixed points or none: a law violating (A4); blow-up: F = -v^3), except
the identities lemma:reconst and def:relativeperiodic on a computed cycle, which no model falsifies:
their control is the altered statement. A `fails` carries its counterexample in ``details``.
"""

from __future__ import annotations

import re

import pytest
import sympy as sp

from proofs_check.checks.numeric import s2_model as model_section
from proofs_check.checks.numeric import s3_relative as relative
from proofs_check.checks.numeric import s4_massera as massera
from proofs_check.checks.numeric import s4_resonance as resonance
from proofs_check.checks.numeric import s5_bound as bound
from proofs_check.checks.numeric import s6_viscous as viscous
from proofs_check.checks.numeric.s4_resonance import check_resonance_bound
from proofs_check.checks.numeric.s5_bound import stiff_thresholds
from proofs_check.config import RunConfig
from proofs_check.examples import constant_viscous, ex_linear, ex_nonresonant, ex_resonance, viscous_two_block
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T, V

CFG = RunConfig()
#: every numeric check by name, from the section modules
NUMERIC_CHECKS = {name: getattr(m, name) for m in (model_section, relative, massera, resonance, bound, viscous)
                  for name in dir(m) if name.startswith("check_")}


def anti_monotone_chain() -> CrawlerModel:
    """F = -v/2 + v^3: negative slope at v = 0, so (A4) fails and E can increase."""
    law = FrictionLaw(-V / 2 + V**3, name="anti-monotone")
    return CrawlerModel(name="anti-monotone", period=sp.Integer(1), masses=(sp.Integer(1),) * 3, stiffness=sp.Integer(5),
                        friction=(law,) * 3, rest_lengths=(sp.sin(2 * sp.pi * T) / 2,) * 2)


def blow_up_model() -> CrawlerModel:
    """F = -v^3 violates (A4*): solutions blow up in finite time."""
    law = FrictionLaw(-V**3, name="anti-cubic")
    return CrawlerModel(name="blow-up", period=sp.Integer(1), masses=(sp.Integer(1),) * 2, stiffness=sp.Integer(1),
                        friction=(law, law), rest_lengths=(sp.cos(2 * sp.pi * T),))


def assert_verdict(v: Verdict, status: Status) -> None:
    assert isinstance(v, Verdict)
    assert v.status is status, (v.status, v.evidence)
    assert v.scope and v.evidence
    if status in (Status.HOLDS, Status.MISPRINT):
        assert v.tolerance, "a numeric check states its tolerance"


def negative_viscous() -> CrawlerModel:
    """Two blocks with friction -v/5: viscous, but every solution grows (rho = e^{1/5}): no attractor."""
    return viscous_two_block(-sp.Rational(1, 5))


def unsymmetric_two_block() -> CrawlerModel:
    """Both blocks with mu(t) = 2 + sin 2 pi t: ex:linear's half-period swap symmetry is broken."""
    return viscous_two_block(2 + sp.sin(2 * sp.pi * T))


CASES = [
    # (check, expected on the paper, altering knobs, expected when altered)
    ("check_contraction", Status.HOLDS, {"models": (anti_monotone_chain(),)}, Status.FAILS),
    ("check_contraction_lip", Status.HOLDS, {"model": anti_monotone_chain()}, Status.FAILS),
    ("check_massera_red", Status.HOLDS, {"models": (ex_resonance(),)}, Status.FAILS),
    ("check_massera_loc", Status.HOLDS, {"positions": True}, Status.FAILS),
    ("check_attractor_viscous", Status.HOLDS, {"rate_factor": 2.0}, Status.FAILS),
    ("check_attractor_stiff", Status.HOLDS, {"model": ex_resonance()}, Status.FAILS),
    ("check_incomp", Status.HOLDS, {"models": (ex_linear(),)}, Status.FAILS),
    ("check_ex_linear", Status.HOLDS, {"offsets_vanish": True}, Status.FAILS),
    ("check_ex_linear_half_period", Status.HOLDS, {"shift_samples": 50}, Status.FAILS),
    ("check_ex_linear_competent", Status.HOLDS, {"model": constant_viscous(3)}, Status.FAILS),
    ("check_resonance_bound", Status.MISPRINT, {"alpha_scale": 0.0}, Status.FAILS),
    ("check_unbounded_plus", Status.HOLDS, {"forcing": ex_nonresonant()}, Status.FAILS),
    ("check_unbounded_minus", Status.HOLDS, {"forcing": ex_nonresonant()}, Status.FAILS),
    ("check_nonresonant", Status.HOLDS, {"model": ex_resonance()}, Status.FAILS),
    ("check_reconstruction", Status.HOLDS, {"sign": -1}, Status.FAILS),
    ("check_relative_periodic", Status.HOLDS, {"periodic": True}, Status.FAILS),
    ("check_glob_existence", Status.HOLDS, {"models": (blow_up_model(),)}, Status.FAILS),
    ("check_weaker_A6_numeric", Status.HOLDS, {"model": ex_resonance()}, Status.FAILS),
]

#: further control models (name, knobs, verdict), for the checks whose CASES alteration is a statement
#: knob, and second controls of other kinds (two fixed points, blow-up)
MODEL_CONTROLS = [
    ("check_massera_red", {"models": (anti_monotone_chain(),)}, Status.FAILS),        # two fixed points
    ("check_massera_loc", {"models": (anti_monotone_chain(),)}, Status.FAILS),        # no convergence
    ("check_attractor_viscous", {"models": (negative_viscous(),)}, Status.FAILS),     # no attractor
    ("check_ex_linear", {"model": negative_viscous()}, Status.FAILS),
    ("check_ex_linear_half_period", {"models": (unsymmetric_two_block(),)}, Status.FAILS),
    ("check_weaker_A6_numeric", {"model": blow_up_model()}, Status.UNDETERMINED),   # not followable
]
#: checks whose conclusion is an identity on a computed cycle: no model falsifies it, the control is
#: the altered statement of CASES
IDENTITIES = {"check_reconstruction", "check_relative_periodic"}
#: check_resonance_bound judges the printed bound of ex:resonance's own solutions (numeric/resonance.py,
#: owned elsewhere): its control is the altered bound (alpha_scale), it takes no model
STATEMENT_ONLY = {"check_resonance_bound"}
#: checks in numeric/resonance.py (another module's owner): their counterexample details are not pinned here
RESONANCE_MODULE = {name for name in dir(resonance) if name.startswith("check_")}


@pytest.mark.parametrize("name,expected,_knobs,_altered", CASES, ids=[c[0] for c in CASES])
def test_check_on_the_paper(name, expected, _knobs, _altered):
    v = NUMERIC_CHECKS[name](CFG)
    assert_verdict(v, expected)
    if name not in RESONANCE_MODULE:
        # floating-point runs on named models: evidence, and the scope says how many models
        assert v.strength is Strength.EVIDENCE
        assert re.match(r"(the cycles of )?\d+ models?: ", v.scope), v.scope


def assert_counterexample(name: str, v: Verdict) -> None:
    """A `fails` names the model, the initial state and the measured quantity in details["counterexample"]."""
    if name in RESONANCE_MODULE:
        return
    cx = v.details["counterexample"]
    assert isinstance(cx["model"], str) and cx["model"] in v.evidence + v.scope, cx
    assert cx["initial_state"], cx
    assert set(cx) - {"model", "initial_state"}, cx


@pytest.mark.parametrize("name,_expected,knobs,altered", CASES, ids=[c[0] for c in CASES])
def test_check_detects_altered_statement(name, _expected, knobs, altered):
    v = NUMERIC_CHECKS[name](CFG, **knobs)
    assert_verdict(v, altered)
    if altered is Status.FAILS:
        assert_counterexample(name, v)


def _control_id(case) -> str:
    name, knobs, _ = case
    value = next(iter(knobs.values()))
    return f"{name}[{(value[0] if isinstance(value, tuple) else value).name}]"


@pytest.mark.parametrize("name,knobs,expected", MODEL_CONTROLS, ids=[_control_id(c) for c in MODEL_CONTROLS])
def test_check_never_holds_on_a_control_model(name, knobs, expected):
    v = NUMERIC_CHECKS[name](CFG, **knobs)
    assert_verdict(v, expected)
    assert v.strength is Strength.EVIDENCE
    if expected is Status.FAILS:
        assert_counterexample(name, v)


def test_every_check_has_a_control_model():
    model_knobs = {"model", "models", "forcing"}
    with_model = {c[0] for c in CASES if set(c[2]) & model_knobs} | {c[0] for c in MODEL_CONTROLS}
    assert set(NUMERIC_CHECKS) - with_model == IDENTITIES | STATEMENT_ONLY


def test_resonance_bound_misprint_carries_sympy_latex():
    v = check_resonance_bound(CFG)
    assert "\\sqrt" in v.corrected and "\\sqrt" not in v.printed.split("\\sin")[0]
    assert v.consequences


def test_stiff_thresholds_corrected_is_the_eigenvalue_bound():
    th = stiff_thresholds(5, 2.0)
    assert th["corrected"] == pytest.approx(th["2k_lambda_min"], rel=1e-12)
    assert th["printed"] > th["corrected"]


def test_every_check_is_listed():
    assert {c[0] for c in CASES} == set(NUMERIC_CHECKS)



def test_details_are_json_ready():
    """Details survive a JSON round trip unchanged (they go into claims.json) and are not empty."""
    import json
    for name in ("check_ex_linear_half_period", "check_incomp", "check_reconstruction", "check_relative_periodic"):
        details = NUMERIC_CHECKS[name](CFG).details
        assert details, name
        assert json.loads(json.dumps(details, allow_nan=False)) == details, name
