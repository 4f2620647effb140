"""The property checks: they pass where the theorems hold, never say "holds" on a model where the
conclusion is false (negative controls), count undecided examples, and say "fails" with a counterexample."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import strategies as st
from test_numeric_checks import anti_monotone_chain, blow_up_model

from proofs_check.checks.numeric.s5_bound import check_weaker_A6_numeric
from proofs_check.checks.properties.runner import DECIDED_FRACTION, PropertyFailure, property_verdict, run_property
from proofs_check.checks.properties.s2_model import check_prop_energy, energy_identity_defect
from proofs_check.checks.properties.s4_massera import check_prop_contraction, contraction_margin
from proofs_check.checks.properties.s5_bound import (
    DISSIPATIVITY_EXCESS,
    DISSIPATIVITY_GROWTH,
    check_prop_stiff_dissipative,
    check_prop_viscous,
    dissipativity,
    growth_exponent,
)
from proofs_check.checks.properties.s6_viscous import check_prop_incomp
from proofs_check.checks.properties.s7_stiff import check_prop_stiff_dotV, dotV_terms
from proofs_check.config import PROPERTY_E_INCREASE_RTOL, RunConfig
from proofs_check.errors import IntegrationError
from proofs_check.examples import ex_linear, ex_resonance, viscous_two_block, weak_stiff_model
from proofs_check.friction import FrictionLaw, linear_cubic, viscous
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength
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


def test_dissipativity_of_a_stiff_model():
    model = chain(viscous(2 + sp.sin(2 * sp.pi * T)), n=3, k=sp.Integer(10))
    found = dissipativity(model)
    assert found.dissipative and found.growth <= DISSIPATIVITY_GROWTH and found.excess <= DISSIPATIVITY_EXCESS
    # the far start's window maxima decay to the near start's (one set)
    assert found.window_maxima[-1][0] >= 100.0 * (1 - 1e-12)  # the first window holds the start
    assert found.window_maxima[-1][-1] == pytest.approx(found.window_maxima[0][-1], rel=DISSIPATIVITY_EXCESS, abs=0)


def test_growth_exponent_recovers_power_laws():
    t = np.arange(1, 25) * 2.0
    assert growth_exponent(3.0 + 0 * t, 2.0) == pytest.approx(0.0, rel=0, abs=1e-12)
    assert growth_exponent(5 * t, 2.0) == pytest.approx(1.0, rel=1e-12, abs=0)
    assert growth_exponent(np.sqrt(t), 2.0) == pytest.approx(0.5, rel=1e-12, abs=0)
    assert growth_exponent(7.0 + np.exp(-t), 2.0) == pytest.approx(0.0, rel=0, abs=1e-6)


def test_dissipativity_detects_the_resonant_growth_of_ex_resonance():
    # ex:resonance: the paper proves the solutions unbounded; they grow ~ t, and the two starts grow
    # alike (the old measure, the far start's excess alone, was 0.047 < 0.05 here: "dissipative")
    found = dissipativity(ex_resonance())
    assert not found.bounded and not found.dissipative
    assert found.growth == pytest.approx(1.0, rel=0.1, abs=0)
    assert "growing" in found.reason and found.details()["initial_states"]


def test_run_property_records_the_shrunk_counterexample():
    def body(x: int) -> float:
        if x >= 10:
            raise PropertyFailure(f"x = {x} is too large", {"x": x})
        return float(x)

    run = run_property(st.integers(0, 1000), body, examples=50, seed=1)
    assert run.failure is not None and run.failure.info == {"x": 10}  # shrunk to the boundary
    verdict = property_verdict(run, scope="s", holds="h {worst}", tolerance="t", what="w")
    assert verdict.status is Status.FAILS and "x = 10" in verdict.evidence
    assert verdict.details["counterexample"] == {"x": 10} and verdict.strength is Strength.EVIDENCE
    # the shrinking re-runs are not drawn examples
    assert verdict.details["drawn"] == verdict.details["decided"] and verdict.details["shrink_runs"] >= 1


def frictionless_chain() -> CrawlerModel:
    """Three blocks without friction: E between two solutions is conserved, so no pair converges."""
    return CrawlerModel(name="frictionless", period=sp.Integer(1), masses=(sp.Integer(1),) * 3,
                        stiffness=sp.Integer(5), friction=(FrictionLaw(sp.Integer(0)),) * 3,
                        rest_lengths=(sp.sin(2 * sp.pi * T) / 2,) * 2)


PROPERTY_CHECKS = [check_prop_contraction, check_prop_stiff_dotV, check_prop_viscous, check_prop_incomp,
                   check_prop_energy, check_prop_stiff_dissipative]


@pytest.mark.parametrize("check", PROPERTY_CHECKS, ids=lambda c: c.__name__)
def test_property_checks_hold_on_drawn_models(check):
    verdict = check(SMALL)
    assert verdict.status is Status.HOLDS, verdict.evidence
    assert verdict.strength is Strength.EVIDENCE and verdict.tolerance
    d = verdict.details
    assert d["drawn"] >= 1 and d["decided"] + d["undecided"] == d["drawn"] and d["examples"] == d["decided"]
    assert d["decided"] >= DECIDED_FRACTION * d["drawn"]
    assert f"{d['drawn']} drawn model" in verdict.scope and f"{d['drawn']} drawn" in verdict.evidence


def _anti_viscous_stiff_chain() -> tuple[CrawlerModel, float, float]:
    # F = -v/2 violates (A4); eq:dotV asserted with mu_hat = 1/2, C_f = 1/2 (the law's |slope|)
    return chain(viscous(-sp.Rational(1, 2)), n=3, k=sp.Integer(10)), 0.5, 0.5


def _dotV_control(masses: tuple[int, ...], stiffness) -> tuple[CrawlerModel, float, float]:
    """Three blocks, viscous friction 2 + sin(2 pi t) (mu_hat = 1, C_f = 3 asserted): where eq:dotV's
    bound must fail, outside the case the proof covers."""
    return (CrawlerModel(name="dotV control", period=sp.Integer(1), masses=tuple(sp.Integer(m) for m in masses),
                         stiffness=stiffness, friction=(viscous(2 + sp.sin(2 * sp.pi * T)),) * 3,
                         rest_lengths=(sp.cos(2 * sp.pi * T), sp.sin(2 * sp.pi * T))), 1.0, 3.0)


#: (check, control knobs, the verdict on the control): each control is a model where the check's
#: conclusion is false; "undetermined" where the control's solutions cannot be followed (blow-up)
CONTROLS = [
    (check_prop_contraction, {"models": (anti_monotone_chain(),)}, Status.FAILS),    # (A4) fails: E grows
    (check_prop_contraction, {"models": (frictionless_chain(),)}, Status.FAILS),     # no friction: E conserved
    (check_prop_stiff_dotV, {"models": (_anti_viscous_stiff_chain(),)}, Status.FAILS),
    # the gap of check_dotV: A_sh SPD but not commuting with P P^T, so d/dt <B z, z>/2 != <B z, z'>
    (check_prop_stiff_dotV, {"models": (_dotV_control((1, 1, 1), sp.Matrix([[10, 3], [3, 4]])),)}, Status.FAILS),
    (check_prop_stiff_dotV, {"models": (_dotV_control((1, 4, 1), sp.Integer(10)),)}, Status.FAILS),  # unequal m
    (check_prop_viscous, {"models": (viscous_two_block(-sp.Rational(1, 5)),)}, Status.FAILS),  # no attractor
    (check_prop_incomp, {"models": (ex_linear(),)}, Status.FAILS),                   # competent: g* != 0
    (check_prop_energy, {"models": (blow_up_model(),)}, Status.UNDETERMINED),        # blow-up: no solution
    (check_prop_stiff_dissipative, {"models": (ex_resonance(),)}, Status.FAILS),     # unbounded (~t)
    (check_prop_stiff_dissipative, {"models": (blow_up_model(),)}, Status.UNDETERMINED),
]


def _control_id(case) -> str:
    check, knobs, _ = case
    first = knobs["models"][0]
    return f"{check.__name__}[{(first[0] if isinstance(first, tuple) else first).name}]"


@pytest.mark.parametrize("check,knobs,expected", CONTROLS, ids=[_control_id(c) for c in CONTROLS])
def test_property_checks_never_hold_on_a_negative_control(check, knobs, expected):
    verdict = check(SMALL, **knobs)
    assert verdict.status is expected, (verdict.status, verdict.evidence)
    assert verdict.strength is Strength.EVIDENCE and "given models" in verdict.scope
    if expected is Status.FAILS:
        cx = verdict.details["counterexample"]
        assert cx["model"]["name"] in verdict.evidence and cx["initial_state"] is not None
        measured = set(cx) - {"model", "initial_state", "z", "xdot", "t", "start_b", "delta", "C_f", "mu_hat"}
        assert measured, cx  # the measured quantity that broke the claim
    else:
        assert verdict.details["undecided"] > (1 - DECIDED_FRACTION) * verdict.details["drawn"]


def test_every_property_check_has_a_negative_control():
    assert {c for c, _, _ in CONTROLS} == set(PROPERTY_CHECKS)


def test_property_checks_are_reproducible():
    a = check_prop_incomp(SMALL)
    b = check_prop_incomp(SMALL)
    assert a.details == b.details and a.evidence == b.evidence


def test_dissipativity_detects_exponential_growth_and_blow_up():
    # friction -v/20 pumps energy in: the window maxima grow exponentially
    found = dissipativity(chain(viscous(-sp.Rational(1, 20)), n=2, k=sp.Integer(10)))
    assert not found.bounded and found.growth > 1
    with pytest.raises(IntegrationError):  # F = -v^3 blows up: undecided, never "dissipative"
        dissipativity(blow_up_model())


def _verdict(body, examples: int = 30):
    run = run_property(st.integers(0, 100), body, examples=examples, seed=2)
    return run, property_verdict(run, scope="s", holds="h {worst}", tolerance="t", what="w")


def test_undecidable_examples_are_counted_not_crashed():
    def half(x: int) -> float:
        if x % 2:
            raise IntegrationError("integration failed")
        return 0.0

    run, verdict = _verdict(half)
    assert run.failure is None and run.undecided and run.examples >= 1
    # about half undecided: not enough decided for "holds"
    assert verdict.status is Status.UNDETERMINED and "90%" in verdict.evidence
    d = verdict.details
    assert d["drawn"] == d["decided"] + d["undecided"] and d["undecided"] == len(run.undecided) > 0
    assert f"{d['decided']} of {d['drawn']}" in verdict.evidence and verdict.strength is Strength.EVIDENCE

    def never(x: int) -> float:
        raise IntegrationError("integration failed")

    _, none = _verdict(never, examples=5)
    assert none.status is Status.UNDETERMINED and none.details["decided"] == 0


def test_a_few_undecided_examples_still_allow_holds():
    calls = []

    def rare(x: int) -> float:
        calls.append(x)
        if len(calls) == 1:
            raise IntegrationError("integration failed")
        return 0.0

    run, verdict = _verdict(rare, examples=60)
    assert len(run.undecided) == 1 and run.decided >= DECIDED_FRACTION * run.drawn
    assert verdict.status is Status.HOLDS
    assert f"{run.drawn} drawn, {run.decided} decided, {len(run.undecided)} undecided" in verdict.evidence


def test_a_margin_that_cannot_be_computed_is_undecided():
    run, verdict = _verdict(lambda x: float("nan") if x % 3 else 0.0)
    assert run.undecided and all("could not be computed" in r for r in run.undecided)
    assert verdict.status is Status.UNDETERMINED


def test_weaker_A6_model_violates_A6_yet_is_dissipative():
    from proofs_check.hypotheses import check_hypotheses

    model = weak_stiff_model()
    report = check_hypotheses(model)
    assert report["hyp:stiffbody"].status is Status.FAILS
    assert report["hyp:stiffbody/corrected"].status is Status.FAILS
    assert report["hyp:A4"].status is Status.HOLDS
    verdict = check_weaker_A6_numeric(RunConfig())
    assert verdict.status is Status.HOLDS and verdict.details["spectral_radius"] < 1


class _Trajectory:
    """What simulate returns, for a solution whose norm follows ``norm(t)`` (all components equal)."""

    def __init__(self, ts: np.ndarray, d: int, norm) -> None:
        self.y = np.tile(norm(ts) / np.sqrt(d), (d, 1))
        self.final = self.y[:, -1]


def _dissipativity_of(norm, monkeypatch) -> object:
    from proofs_check.checks.properties import s5_bound

    model = chain(viscous(2 + sp.sin(2 * sp.pi * T)), n=2, k=sp.Integer(7))
    monkeypatch.setattr(s5_bound, "simulate", lambda m, y, span, t_eval, **kw: _Trajectory(t_eval, len(y), norm))
    s5_bound.dissipativity.cache_clear()
    try:
        return s5_bound.dissipativity(model, max_periods=384)
    finally:
        s5_bound.dissipativity.cache_clear()


def test_slow_logarithmic_growth_is_never_called_bounded(monkeypatch):
    # M ~ 10 + log(1 + t): its fitted exponent 1/(10 + log t) is below DISSIPATIVITY_GROWTH at every
    # checkpoint, so the exponent alone would call it bounded; it rises by log 2 at every doubling
    assert growth_exponent(10 + np.log1p(np.arange(1, 25) * 2.0), 2.0) < DISSIPATIVITY_GROWTH
    from proofs_check.errors import IntegrationError

    with pytest.raises(IntegrationError, match="undecided"):
        _dissipativity_of(lambda t: 10 + np.log1p(t), monkeypatch)


def test_a_settling_transient_is_still_bounded(monkeypatch):
    # the control of the control: a solution settling to a constant size is dissipative at once
    found = _dissipativity_of(lambda t: 5 + np.exp(-t), monkeypatch)
    assert found.dissipative and found.periods == 24
