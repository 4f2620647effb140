"""Each numeric check passes on the paper's statement and detects a deliberately altered one.

The alterations are made through the checks' keyword-only knobs (a model outside the hypotheses, a
wrong rate, a wrong shift, a wrong sign); the registry calls every check with the defaults only.
"""

from __future__ import annotations

import pytest
import sympy as sp

from proofs_check.checks.numeric import bound, massera, model as model_section, relative, resonance, viscous
from proofs_check.checks.numeric.bound import stiff_thresholds
from proofs_check.checks.numeric.resonance import check_resonance_bound
from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel
from proofs_check.examples import constant_viscous, ex_linear, ex_nonresonant, ex_resonance
from proofs_check.results import Status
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
]


@pytest.mark.parametrize("name,expected,_knobs,_altered", CASES, ids=[c[0] for c in CASES])
def test_check_on_the_paper(name, expected, _knobs, _altered):
    assert_verdict(NUMERIC_CHECKS[name](CFG), expected)


@pytest.mark.parametrize("name,_expected,knobs,altered", CASES, ids=[c[0] for c in CASES])
def test_check_detects_altered_statement(name, _expected, knobs, altered):
    assert_verdict(NUMERIC_CHECKS[name](CFG, **knobs), altered)


def test_resonance_bound_misprint_carries_sympy_latex():
    v = check_resonance_bound(CFG)
    assert "\\sqrt" in v.corrected and "\\sqrt" not in v.printed.split("\\sin")[0]
    assert v.consequences


def test_stiff_thresholds_corrected_is_the_eigenvalue_bound():
    th = stiff_thresholds(5, 2.0)
    assert th["corrected"] == pytest.approx(th["2k_lambda_min"], rel=1e-12)
    assert th["printed"] > th["corrected"]


def test_every_check_is_listed():
    listed = {c[0] for c in CASES}
    defined = set(NUMERIC_CHECKS)
    # check_weaker_A6_numeric has no knob: its model and its control are tested in test_properties.py
    assert listed | {"check_weaker_A6_numeric"} == defined


def test_details_are_json_ready():
    import json
    for name in ("check_ex_linear_half_period", "check_incomp", "check_reconstruction", "check_relative_periodic"):
        json.dumps(NUMERIC_CHECKS[name](CFG).details)
