"""The property checks: they pass where the theorems hold and say "fails" on altered statements."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import strategies as st

from proofs_check.checks.numeric.bound import check_weaker_A6_numeric
from proofs_check.checks.properties.bound import DISSIPATIVITY_EXCESS, check_prop_stiff_dissipative, check_prop_viscous, dissipativity_excess
from proofs_check.checks.properties.massera import check_prop_contraction, contraction_margin
from proofs_check.checks.properties.model import check_prop_energy, energy_identity_defect
from proofs_check.checks.properties.runner import PropertyFailure, property_verdict, run_property
from proofs_check.checks.properties.stiff import check_prop_stiff_dotV, dotV_terms
from proofs_check.checks.properties.viscous import check_prop_incomp
from proofs_check.examples import weak_stiff_model
from proofs_check.config import PROPERTY_E_INCREASE_RTOL, RunConfig
from proofs_check.friction import linear_cubic, viscous
from proofs_check.model import CrawlerModel
from proofs_check.examples import ex_linear
from proofs_check.results import Status
from proofs_check.symbols import T

SMALL = RunConfig(examples=3)


def chain(friction, n: int = 3, k=sp.Integer(4)) -> CrawlerModel:
    return CrawlerModel(name="test chain", period=sp.Integer(1), masses=(sp.Integer(1),) * n, stiffness=k,
                        friction=(friction,) * n,
                        rest_lengths=tuple(sp.Rational(1, 5) * sp.sin(2 * sp.pi * T - i) for i in range(n - 1)))


def test_contraction_margin_is_a_decrease_under_A4():
    model = chain(linear_cubic(1, sp.Rational(1, 10)))
    ya, yb = np.zeros(5), np.array([0.5, -0.2, 0.3, 0.1, -0.4])
    increase, ratio = contraction_margin(model, ya, yb, periods=3)
    assert increase <= PROPERTY_E_INCREASE_RTOL
    assert ratio < 0.1


def test_contraction_margin_detects_anti_damping():
    # friction -v/5 violates (A4): E must grow, and the margin must say so
    model = chain(viscous(-sp.Rational(1, 5)))
    increase, ratio = contraction_margin(model, np.zeros(5), np.array([0.5, 0, 0, 0.3, 0]), periods=3)
    assert increase > PROPERTY_E_INCREASE_RTOL and ratio > 1


def test_dotV_bound_holds_and_an_altered_bound_fails():
    n, k, m = 3, 10.0, 1.0
    model = CrawlerModel(name="stiff", period=sp.Integer(1), masses=(sp.Integer(1),) * n, stiffness=sp.Integer(10),
                         friction=(viscous(2 + sp.sin(2 * sp.pi * T)),) * n,
                         rest_lengths=(sp.cos(2 * sp.pi * T), sp.sin(2 * sp.pi * T)))
    mu, C_f = 1.0, 3.0
    delta = 0.5 * min(2 * mu * k / (2 * m + C_f), k / 2, k * k / m * (1 - np.cos(np.pi / n)))
    rng = np.random.default_rng(0)
    worst = -np.inf
    for _ in range(200):
        z, xd = rng.normal(size=n - 1) * 5, rng.normal(size=n) * 5
        vdot, bound = dotV_terms(model, delta, mu, C_f, float(rng.uniform()), z, xd)
        worst = max(worst, vdot - bound)
    assert worst <= 1e-9
    # an altered statement: claim a friction constant twice as strong as the law has -> the bound fails
    violated = False
    for _ in range(200):
        z, xd = rng.normal(size=n - 1) * 5, rng.normal(size=n) * 5
        vdot, bound = dotV_terms(model, delta, 4 * mu, C_f, float(rng.uniform()), z, xd)
        violated |= vdot > bound + 1e-9
    assert violated


def test_energy_identity_defect_small_and_altered_identity_fails():
    model = ex_linear()
    y0 = np.array([0.2, -0.1, 1.0, -2.0])
    assert energy_identity_defect(model, y0, 2.0) < 1e-8
    assert energy_identity_defect(model, y0, 2.0, load_sign=-1.0) > 1e-3


def test_dissipativity_excess_small_for_a_stiff_model():
    model = chain(viscous(2 + sp.sin(2 * sp.pi * T)), n=3, k=sp.Integer(10))
    assert dissipativity_excess(model) <= DISSIPATIVITY_EXCESS


def test_run_property_records_the_shrunk_counterexample():
    def body(x: int) -> float:
        if x >= 10:
            raise PropertyFailure(f"x = {x} is too large", {"x": x})
        return float(x)

    run = run_property(st.integers(0, 1000), body, examples=50, seed=1)
    assert run.failure is not None and run.failure.info == {"x": 10}  # shrunk to the boundary
    verdict = property_verdict(run, scope="s", holds="h {worst}", tolerance="t", what="w")
    assert verdict.status is Status.FAILS and "x = 10" in verdict.evidence


@pytest.mark.parametrize("check", [check_prop_contraction, check_prop_stiff_dotV,
                                   check_prop_viscous, check_prop_incomp,
                                   check_prop_energy, check_prop_stiff_dissipative])
def test_property_checks_hold_on_drawn_models(check):
    verdict = check(SMALL)
    assert verdict.status is Status.HOLDS, verdict.evidence
    assert verdict.details["examples"] >= 1 and verdict.tolerance


def test_property_checks_are_reproducible():
    a = check_prop_incomp(SMALL)
    b = check_prop_incomp(SMALL)
    assert a.details == b.details and a.evidence == b.evidence


def test_dissipativity_excess_large_without_dissipation():
    # friction -v/20 pumps energy in: the far start stays far, the excess does not shrink
    model = chain(viscous(-sp.Rational(1, 20)), n=2, k=sp.Integer(10))
    assert dissipativity_excess(model, max_periods=20) > DISSIPATIVITY_EXCESS


def test_undecidable_examples_are_counted_not_crashed():
    from proofs_check.errors import IntegrationError

    def body(x: int) -> float:
        if x % 2:
            raise IntegrationError("integration failed")
        return 0.0

    run = run_property(st.integers(0, 100), body, examples=30, seed=2)
    assert run.failure is None and run.undecided and run.examples >= 1
    verdict = property_verdict(run, scope="s", holds="h {worst}", tolerance="t", what="w")
    assert verdict.status is Status.HOLDS and "undecided" in verdict.evidence

    def never(x: int) -> float:
        raise IntegrationError("integration failed")

    none = run_property(st.integers(0, 100), never, examples=5, seed=2)
    assert property_verdict(none, scope="s", holds="h", tolerance="t", what="w").status is Status.UNDETERMINED


def test_weaker_A6_model_violates_A6_yet_is_dissipative():
    from proofs_check.hypotheses import check_hypotheses

    model = weak_stiff_model()
    report = check_hypotheses(model)
    assert report["hyp:stiffbody"].status is Status.FAILS
    assert report["hyp:stiffbody/corrected"].status is Status.FAILS
    assert report["hyp:A4"].status is Status.HOLDS
    verdict = check_weaker_A6_numeric(RunConfig())
    assert verdict.status is Status.HOLDS and verdict.details["spectral_radius"] < 1
