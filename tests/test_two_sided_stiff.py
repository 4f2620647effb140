"""Two-sided tests of the stiff-body chain each check judges the statement it is given.

For stmt:eig-PPT, stmt:lambda-min-B, hyp:stiffbody, eq:delta_cond and stmt:stiff-beta, by every method
that judges them: (a) the paper as printed gets today's verdict; (b) the corrected statement holds;
(c) false mutants (a sign, a factor, an index shift, a power) do not hold, and ``fails`` carries its
counterexample; (d) true weaker or stronger variants hold; (e) a true statement that the method cannot
decide (2(cos(pi/7) - cos(2pi/7) + cos(3pi/7)) = 1 is an identity sympy does not see; a form outside
ball arithmetic) is undetermined, or holds with a finite scope, and never fails.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from proofs_check.checks.certified.s5_bound import check_stiffbody_certified
from proofs_check.checks.certified.s7_stiff import (
    check_delta_cond_certified,
    check_eig_PPT_certified,
    check_lambda_min_B_certified,
)
from proofs_check.checks.symbolic.s5_bound import check_stiffbody
from proofs_check.checks.symbolic.s7_stiff import check_delta_cond, check_lambda_min_B
from proofs_check.checks.symbolic.s7_stiff_barycentre import check_stiff_beta
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.results import Status, Strength

#: the concrete-n loops run to their minimum (n = 2..12); the certified spectra are cached per process
CFG = RunConfig(n_max=6)

#: 1, written so that sympy cannot tell: 2(cos(pi/7) - cos(2 pi/7) + cos(3 pi/7)) = 1
ONE = "2*(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7))"


@dataclass(frozen=True)
class Case:
    """A claim with parts and how its checks must judge variants of it."""

    claim: str
    checks: tuple                                   # (method name, check function)
    printed: Status                                 # today's verdict on the paper as printed
    mutants: tuple[dict[str, str], ...]             # false statements
    true_variants: tuple[dict[str, str], ...]       # true, weaker or stronger statements
    undecidable: dict[str, tuple[dict[str, str], ...]] = field(default_factory=dict)   # per method
    #: methods whose 'holds' shows closeness, not equality (values inside enclosures of width 2^-60): evidence
    near_only: tuple[str, ...] = ()


BETA_C, T0_C = "m*(u - c2 - 1)/mu_hat", "t0_tilde + m*(u - c2 - 1)/mu_hat"

CASES = (
    Case("stmt:eig-PPT", (("certified", check_eig_PPT_certified),), Status.MISPRINT,
         mutants=({"eigenvalue": "2 - 2*cos(j*pi/(n + 1))"},          # index shift
                  {"eigenvalue": "2 - cos(j*pi/n)"},                   # factor
                  {"eigenvalue": "-2 + 2*cos(j*pi/n)"},                # sign
                  {"eigenvalue": "2 - 2*cos(pi/n)"}),                  # j dropped: one eigenvalue n-1 times
         true_variants=({"eigenvalue": "4*sin(j*pi/(2*n))**2"},        # the same values, another form
                        {"eigenvalue": "2 + 2*cos(j*pi/n)"}),          # the same values in reverse order
         undecidable={"certified": ({"eigenvalue": "sqrt((2 - 2*cos(j*pi/n))**2)"},)},   # outside ball arithmetic
         near_only=("certified",)),
    Case("stmt:lambda-min-B", (("symbolic", check_lambda_min_B), ("certified", check_lambda_min_B_certified)),
         Status.MISPRINT,
         mutants=({"lower_bound": "4*k/m*(1 - cos(pi/n))"},            # factor
                  {"lower_bound": "2*k/m*(1 + cos(pi/n))"},            # sign
                  {"lower_bound": "2*k/m*(1 - cos(2*pi/n))"},          # index: lambda_2 instead of lambda_1
                  {"lower_bound": "2*k**2/m*(1 - cos(pi/n))"},         # power
                  {"lower_bound": "-2*k/m*(1 - cos(pi/n))"}),          # sign: not > 0
         true_variants=({"lower_bound": "k/m*(1 - cos(pi/n))"},        # weaker by 2
                        {"lower_bound": "2*k/m*(1 - cos(pi/(n + 1)))"}),   # weaker, no general-n proof
         undecidable={"symbolic": ({"lower_bound": f"2*k/m*(1 - cos(pi/n))*{ONE}"},),
                      "certified": ({"lower_bound": f"2*k/m*(1 - cos(pi/n))*{ONE}"},)}),
    Case("hyp:stiffbody", (("symbolic", check_stiffbody), ("certified", check_stiffbody_certified)), Status.MISPRINT,
         mutants=({"threshold": "8*k*(1 - cos(pi/n))"},                # factor
                  {"threshold": "4*k*(1 + cos(pi/n))"},                # sign
                  {"threshold": "4*k*(1 - cos(2*pi/n))"},              # index
                  {"threshold": "4*k**2*(1 - cos(pi/n))"}),            # power
         true_variants=({"threshold": "2*k*(1 - cos(pi/n))"},          # a stronger hypothesis, still sufficient
                        {"threshold": "4*k*(1 - cos(pi/(n + 1)))"}),
         undecidable={"symbolic": ({"threshold": f"4*k*(1 - cos(pi/n))*{ONE}"},),
                      "certified": ({"threshold": f"4*k*(1 - cos(pi/n))*{ONE}"},)}),
    Case("eq:delta_cond", (("symbolic", check_delta_cond), ("certified", check_delta_cond_certified)), Status.HOLDS,
         mutants=({"bound1": "4*mu_hat*k/(2*m + C_f)"},                # factor
                  {"bound1": "2*mu_hat*k/(2*m - C_f)"},                # sign
                  {"bound1": "2*mu_hat*k/(m + C_f)"},                  # factor in the denominator
                  {"bound2": "4*k"},                                   # factor
                  {"bound2": "-k/2"},                                  # sign
                  {"bound2": "k**3"},                                  # power
                  {"bound3": "k**2/m*(1 + cos(pi/n))"},                # sign
                  {"bound3": "16*k**2/m*(1 - cos(pi/n))"},             # factor
                  {"bound3": "k**2*m*(1 - cos(pi/n))"}),               # m moved to the numerator
         true_variants=({"bound2": "k/4"},                             # a smaller bound: still sufficient
                        {"bound1": "mu_hat*k/(2*m + C_f)"},
                        {"bound3": "k**2/m*(1 - cos(pi/(n - 1)))"}),   # true for n = 2..12 only
         undecidable={"symbolic": ({"bound2": "100*k", "bound3": f"k*sqrt(k/m*(2 - 2*cos(pi/n)))*{ONE}"},),
                      "certified": ({"bound2": "100*k", "bound3": f"k*sqrt(k/m*(2 - 2*cos(pi/n)))*{ONE}"},)}),
    Case("stmt:stiff-beta", (("symbolic", check_stiff_beta),), Status.MISPRINT,
         mutants=({"beta": "m*(u - c2 - 1)/(2*mu_hat)", "t0": T0_C},   # factor
                  {"beta": "mu_hat*(u - c2 - 1)/m", "t0": T0_C},       # m and mu_hat swapped
                  {"beta": "m*(u - c2 - 2)/mu_hat", "t0": T0_C},       # index
                  {"beta": BETA_C, "t0": "t0_tilde - m*(u - c2 - 1)/mu_hat"},     # sign
                  {"beta": BETA_C, "t0": "t0_tilde + m*(u - c2 - 1)/(2*mu_hat)"},  # factor
                  {"beta": BETA_C, "t0": "t0_tilde + m*(u - c2 - 2)/mu_hat"}),     # index
         true_variants=({"beta": "2*m*(u - c2 - 1)/mu_hat", "t0": T0_C},   # a later time also works
                        {"beta": BETA_C, "t0": "t0_tilde + m*(u - c2)/mu_hat"}),
         undecidable={"symbolic": ({"beta": f"m*(u - c2 - 1)/mu_hat*{ONE}", "t0": T0_C},)}),
)

BY_METHOD = [pytest.param(case, method, fn, id=f"{case.claim}-{method}") for case in CASES for method, fn in case.checks]


def judge_with(fn, claim: str, texts: dict[str, str] | None = None):
    j = Judged(statement(claim))
    return fn(CFG, j.with_texts("test", texts) if texts else j)


def corrected_texts(claim: str) -> dict[str, str]:
    """Every part of the claim at its recorded correction (parts without one stay as printed)."""
    s = statement(claim)
    return {p.name: p.corrected or p.printed for p in s.parts}


def assert_not_holds(v, what) -> None:
    assert v.status is not Status.HOLDS, f"{what}: {v.evidence}"
    if v.status is Status.FAILS:
        assert v.details.get("counterexample"), f"{what}: fails without a counterexample"


@pytest.mark.parametrize(("case", "method", "fn"), BY_METHOD)
def test_a_printed_gets_todays_verdict(case, method, fn):
    v = judge_with(fn, case.claim)
    assert v.status is case.printed, v.evidence
    if v.status is Status.MISPRINT:
        assert v.corrected and v.details.get("counterexample")


@pytest.mark.parametrize(("case", "method", "fn"), BY_METHOD)
def test_b_corrected_holds(case, method, fn):
    v = judge_with(fn, case.claim, corrected_texts(case.claim))
    assert v.status is Status.HOLDS, v.evidence
    exact = (Strength.PROOF, Strength.FINITE, Strength.INSTANCE)
    assert v.strength in ((Strength.EVIDENCE,) if method in case.near_only else exact), (v.strength, v.evidence)


@pytest.mark.parametrize(("case", "method", "fn"), BY_METHOD)
def test_c_mutants_do_not_hold(case, method, fn):
    for texts in case.mutants:
        v = judge_with(fn, case.claim, texts)
        assert_not_holds(v, texts)
        assert v.status is Status.FAILS, f"{texts}: a false variant should be refuted ({v.status}: {v.evidence})"


def test_c_at_least_three_mutants_per_part():
    for case in CASES:
        for part in statement(case.claim).parts:
            changed = [m for m in case.mutants if m.get(part.name) not in (None, part.corrected or part.printed)]
            assert len(changed) >= 3, f"{case.claim}.{part.name}: {len(changed)} mutants"


@pytest.mark.parametrize(("case", "method", "fn"), BY_METHOD)
def test_d_true_variants_hold(case, method, fn):
    for texts in case.true_variants:
        v = judge_with(fn, case.claim, texts)
        assert v.status is Status.HOLDS, f"{texts}: {v.evidence}"


@pytest.mark.parametrize(("case", "method", "fn"), BY_METHOD)
def test_e_undecidable_is_never_fails(case, method, fn):
    variants = case.undecidable.get(method, ())
    if not variants:
        pytest.skip(f"no statement {method} cannot decide is known for {case.claim}")
    for texts in variants:
        v = judge_with(fn, case.claim, texts)
        assert v.status in (Status.UNDETERMINED, Status.HOLDS), f"{texts}: {v.status} {v.evidence}"
        if v.status is Status.HOLDS:
            assert v.strength is not Strength.PROOF


def test_e_delta_cond_with_shifted_third_bound_is_finite():
    # with cos(pi/(n-1)) in the third bound the statement is still true for n = 2..12; the
    # general-n test cannot show it, so the verdict is finite, never fails
    v = judge_with(check_delta_cond, "eq:delta_cond", {"bound3": "k**2/m*(1 - cos(pi/(n - 1)))"})
    assert v.status is Status.HOLDS and v.strength is Strength.FINITE


def test_delta_cond_shared_with_Vcoerc_judges_delta_cond():
    # eq:Vcoerc rests on check_delta_cond; given eq:Vcoerc's statement it judges the paper's eq:delta_cond
    v = judge_with(check_delta_cond, "eq:Vcoerc")
    assert v.status is Status.HOLDS


def test_parts_are_recorded_with_their_lines():
    lines = (Judged(statement("stmt:lambda-min-B")), Judged(statement("hyp:stiffbody")))
    assert [p.line for j in lines for p in j.statement.parts] == [795, 617]
    assert {p.line for p in statement("eq:delta_cond").parts} == {793}
    assert [p.line for p in statement("stmt:stiff-beta").parts] == [852, 858]
