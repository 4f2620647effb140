"""Two-sided tests of the statements judged from their parts.

For each claim: (a) the paper as printed gets its recorded verdict; (b) the corrected statement holds;
(c) at least three false mutants per part do not hold, and ``fails`` carries its counterexample;
(d) a true weaker or equivalent variant holds; (e) a statement sympy cannot decide is ``undetermined``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import pytest
import sympy as sp

from proofs_check.checks.numeric.s4_resonance import check_resonance_bound
from proofs_check.checks.symbolic import s4_massera as massera
from proofs_check.checks.symbolic.s2_model import check_aenergy, check_norm_Ash, check_norm_M
from proofs_check.checks.symbolic.s3_relative import check_reduced, check_symmetryaction, general_n_reduced
from proofs_check.checks.symbolic.s4_massera import (
    check_contrazione_lip_refs,
    check_conv_integral,
    check_massera_loc_space,
)
from proofs_check.checks.symbolic.s4_resonance import check_res_bound, check_res_green, check_res_integral
from proofs_check.checks.symbolic.s6_viscous import check_1card, check_example, check_r_bound
from proofs_check.checks.symbolic.sa_appendix import check_young_gronwall
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import Judged, statement
from proofs_check.results import Status, Strength, Verdict

CFG = RunConfig(n_max=6)
#: a constant equal to 1 (cos(pi/7) - cos(2 pi/7) + cos(3 pi/7) = 1/2) that sympy cannot simplify
OPAQUE_ONE = "(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7) + 1/2)"
OM = "sqrt(2*k)"
#: (n-2)(n-3)...(n-12): a factor 1 - it agrees with 1 for n <= 12 only (refused at n = 13: a general-n argument is needed)
LATE = "*".join(f"(n - {k})" for k in range(2, 13))
SN = f"sin({OM}*t)"
LOW_C, UP_C = f"(-alpha + k*A*{SN})*t/{OM}", f"(alpha + k*A*{SN})*t/{OM}"


@dataclasses.dataclass(frozen=True)
class Case:
    """One claim's two-sided table: the check, its printed verdict, mutants, true variants, undecidable ones."""

    claim: str
    check: Callable[[RunConfig, Judged], Verdict]
    printed: Status
    mutants: tuple[dict[str, str], ...]
    true_variants: tuple[dict[str, str], ...]
    undecidable: tuple[dict[str, str], ...]
    parts: tuple[str, ...] = ()          # the parts this check judges (default: all)


CASES = (
    Case("stmt:norm-M", check_norm_M, Status.MISPRINT,
         ({"norm": "q/2"}, {"norm": "-sqrt(q)"}, {"norm": "q**(1/3)"}, {"norm": "sqrt(q) + 1"},
          {"norm": f"sqrt(q)*(1 - {LATE})"}),
         ({"norm": "2*sqrt(q)"}, {"norm": "q**(1/2)"}),
         ({"norm": f"(1 - {OPAQUE_ONE})*sqrt(q)"},)),
    Case("hyp:A5", check_norm_Ash, Status.MISPRINT,
         ({"norm": "2*q"}, {"norm": "-sqrt(q)"}, {"norm": "q**(3/4)"}, {"norm": "0*q"}, {"norm": f"sqrt(q)*(1 - {LATE})"}),
         ({"norm": "sqrt(q)/3"}, {"norm": "sqrt(abs(q))"}),
         ({"norm": f"(1 - {OPAQUE_ONE})*sqrt(q)"},)),
    Case("stmt:res-green", check_res_green, Status.MISPRINT,
         ({"kernel": f"-sin({OM}*(t - s))/{OM}"}, {"kernel": f"2*sin({OM}*(t - s))/{OM}"},
          {"kernel": f"sin({OM}*(t + s))/{OM}"}, {"kernel": "sin(sqrt(k)*(t - s))/sqrt(k)"}),
         ({"kernel": f"(sin({OM}*t)*cos({OM}*s) - cos({OM}*t)*sin({OM}*s))/{OM}"},),
         ({"kernel": f"{OPAQUE_ONE}*sin({OM}*(t - s))/{OM}"},)),
    Case("stmt:res-integral", check_res_integral, Status.MISPRINT,
         ({"factor": f"-cos({OM}*s)"}, {"factor": f"2*cos({OM}*s)"}, {"factor": f"sin({OM}*s)"},
          {"factor": f"cos({OM}*s)", "value": f"t*{SN}"}, {"factor": f"cos({OM}*s)", "value": f"t/2*cos({OM}*t)"},
          {"factor": f"cos({OM}*s)", "value": f"(t + 1)/2*{SN}"}),
         ({"factor": f"1 - 2*sin({OM}*s/2)**2", "value": f"t*{SN}/2"},),
         ({"factor": f"cos({OM}*s)", "value": f"{OPAQUE_ONE}*t/2*{SN}"},), parts=("factor", "value")),
    Case("stmt:res-integral", check_res_bound, Status.MISPRINT,
         ({"lower": f"(alpha + k*A*{SN})*t/{OM}", "upper": UP_C}, {"lower": f"(-alpha + 2*k*A*{SN})*t/{OM}", "upper": UP_C},
          {"lower": f"(-alpha + k*A*{SN})*(t + 1)/{OM}", "upper": UP_C},
          {"lower": LOW_C, "upper": f"(-alpha + k*A*{SN})*t/{OM}"}, {"lower": LOW_C, "upper": f"(alpha + k*A*{SN})*t/(2*{OM})"},
          {"lower": LOW_C, "upper": f"(alpha + k*A*sin({OM}*(t + 1)))*t/{OM}"}),
         ({"lower": f"(-2*alpha + k*A*{SN})*t/{OM}", "upper": f"(2*alpha + k*A*{SN})*t/{OM}"},),
         ({"lower": f"(-alpha/2 + k*A*{SN})*t/{OM}", "upper": UP_C},), parts=("lower", "upper")),
    Case("eq:example", check_example, Status.MISPRINT,
         ({"forcing_1": "5*cos(2*pi*t)", "forcing_2": "5*cos(2*pi*t)"},
          {"forcing_1": "-10*cos(2*pi*t)", "forcing_2": "5*cos(2*pi*t)"},
          {"forcing_1": "-5*cos(4*pi*t)", "forcing_2": "5*cos(2*pi*t)"},
          {"forcing_1": "-5*cos(2*pi*t)", "forcing_2": "-5*cos(2*pi*t)"},
          {"forcing_1": "-5*cos(2*pi*t)", "forcing_2": "5*sin(2*pi*t)"},
          {"forcing_1": "-5*cos(2*pi*t)", "forcing_2": "5*cos(2*pi*(t + 1/4))"}),
         ({"forcing_1": "5*cos(2*pi*t + pi)", "forcing_2": "5*cos(-2*pi*t)"},),
         ({"forcing_1": f"-5*{OPAQUE_ONE}*cos(2*pi*t)", "forcing_2": "5*cos(2*pi*t)"},),
         # the friction and elastic terms' tables: tests/test_two_sided_model_resonance_viscous.py
         parts=("forcing_1", "forcing_2")),
    Case("stmt:r-bound", check_r_bound, Status.MISPRINT,
         ({"relation": "<"}, {"relation": "<="}, {"relation": "="},
          {"relation": ">=", "lower_bound": "2*n*mu_hat/M"}, {"relation": ">=", "lower_bound": "(n + 1)*mu_hat/M"},
          {"relation": ">=", "lower_bound": "n*mu_hat/M + 1"}),
         ({"relation": ">", "lower_bound": "n*mu_hat/(2*M)"}, {"relation": ">=", "lower_bound": "(n - 1)*mu_hat/M"}),
         ({"relation": ">=", "lower_bound": f"{OPAQUE_ONE}*n*mu_hat/M"},)),
    Case("stmt:app-gronwall", check_young_gronwall, Status.MISPRINT,
         ({"uniform_bound": "(C0 + Chat*omega/2)*exp(-Chat*omega)"}, {"uniform_bound": "(C0 + Chat*omega/4)*exp(Chat*omega)"},
          {"uniform_bound": "(C0 + Chat*omega/2)*exp(Chat*(omega - t0))"}),
         ({"uniform_bound": "C0*exp(Chat*omega) + Chat*omega*exp(Chat*omega)/2"},
          {"uniform_bound": "(C0 + Chat*omega)*exp(2*Chat*omega)"}),
         ({"uniform_bound": f"{OPAQUE_ONE}*(C0 + Chat*omega/2)*exp(Chat*omega)"},)),
    Case("cor:contrazione_lip", check_contrazione_lip_refs, Status.MISPRINT,
         ({"concluded_about": "z, zeta, v, w"}, {"concluded_about": "x, xi"}, {"concluded_about": "z, xi, v, w, x*"}),
         ({"concluded_about": "z, xi"}, {"concluded_about": "w, v, xi, z"}),
         ()),
    Case("cor:Massera_loc", check_massera_loc_space, Status.MISPRINT,
         ({"dimension": "n - 1"}, {"dimension": "n + 1"}, {"dimension": "2*n - 1"}),
         ({"dimension": "2*n - n"},),
         ({"dimension": f"{OPAQUE_ONE}*n"},)),
)
IDS = [f"{c.claim}:{c.check.__name__}" for c in CASES]


def corrected_texts(case: Case) -> dict[str, str]:
    """Every judged part of the claim at its recorded correction (or as printed where it has none)."""
    st = statement(case.claim)
    names = case.parts or tuple(p.name for p in st.parts)
    return {p.name: (p.corrected or p.printed) for p in st.parts if p.name in names}


def run(case: Case, texts: dict[str, str] | None = None) -> Verdict:
    j = Judged(statement(case.claim))
    return case.check(CFG, j if texts is None else j.with_texts("test", texts))


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_a_printed_gets_its_recorded_verdict(case):
    v = run(case)
    assert v.status is case.printed, v.evidence
    assert v.details.get("counterexample") is not None and v.corrected


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_b_corrected_holds(case):
    v = run(case, corrected_texts(case))
    assert v.status is Status.HOLDS, v.evidence


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_c_false_mutants_do_not_hold(case):
    base = corrected_texts(case)
    for part in base:
        assert sum(1 for m in case.mutants if m.get(part, base[part]) != base[part]) >= 3, f"fewer than three mutants of {part}"
    for m in case.mutants:
        v = run(case, {**base, **m})
        assert v.status is Status.FAILS, (m, v.status, v.evidence)
        assert v.details.get("counterexample"), f"fails without a counterexample: {m}"


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_d_true_variants_hold(case):
    for t in case.true_variants:
        v = run(case, {**corrected_texts(case), **t})
        assert v.status is Status.HOLDS, (t, v.evidence)


#: over 10 s: sympy gives up on every n = 2..12 before the verdict is undetermined
SLOW_UNDECIDABLE = ("stmt:r-bound",)


@pytest.mark.parametrize("case", [pytest.param(c, id=i, marks=[pytest.mark.slow] if c.claim in SLOW_UNDECIDABLE else [])
                                  for c, i in zip(CASES, IDS) if c.undecidable])
def test_e_undecidable_is_undetermined(case):
    for t in case.undecidable:
        v = run(case, {**corrected_texts(case), **t})
        assert v.status is Status.UNDETERMINED, (t, v.status, v.evidence)


def test_e_contrazione_lip_without_introduced_solutions_is_undetermined():
    st = dataclasses.replace(statement("cor:contrazione_lip"), printed="Assume (A1)--(A5). Then the limits hold.")
    assert check_contrazione_lip_refs(CFG, Judged(st)).status is Status.UNDETERMINED


@pytest.mark.slow
def test_numeric_resonance_bound_two_sided():
    """check_resonance_bound judges the same parts as check_res_bound, along simulated solutions."""
    case = next(c for c in CASES if c.check is check_res_bound)
    assert check_resonance_bound(CFG).status is Status.MISPRINT
    j = Judged(statement("stmt:res-integral"))
    fixed = j.with_texts("test", corrected_texts(case))
    assert check_resonance_bound(CFG, fixed).status is Status.HOLDS
    assert check_resonance_bound(CFG, fixed.with_texts("test", case.true_variants[0])).status is Status.HOLDS
    for m in case.mutants[:3]:
        v = check_resonance_bound(CFG, fixed.with_texts("test", m))
        assert v.status is Status.FAILS and v.details.get("counterexample"), m
    # negative control: alpha = 0 in the bounds is false for a solution with friction
    assert check_resonance_bound(CFG, fixed, alpha_scale=0.0).status is Status.FAILS


# ---------------------------------------------------------------------- scopes resting on what ran
def test_conv_integral_verdict_depends_on_the_injectivity_it_computes(monkeypatch):
    assert check_conv_integral(CFG).status is Status.HOLDS

    def degenerate(n: int) -> sp.ImmutableMatrix:
        P = sp.Matrix(projection_matrix(n))
        if n > 2:
            P[n - 2, :] = P[0, :]          # two equal rows: P^T has a kernel
        return sp.ImmutableMatrix(P)
    monkeypatch.setattr(massera, "projection_matrix", degenerate)
    v = check_conv_integral(CFG)
    assert v.status is Status.FAILS and v.details["PT_not_injective"]


@pytest.mark.slow
def test_finite_loops_say_so():
    for check in (check_aenergy,):
        v = check(CFG)
        assert v.status is Status.HOLDS
        assert v.strength is Strength.FINITE and "general n (" not in v.scope, (check.__name__, v.scope)


def test_conv_integral_has_a_general_n_argument():
    # the component identity with matrices of symbolic size n, P^T injective by induction on its rows
    v = check_conv_integral(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and "symbolic n" in v.scope, v.scope


def test_1card_has_a_general_n_argument():
    # 1^T M x'' = -1^T V v at symbolic size n by P 1 = 0, and (V v)_i = mu_i v_i at a symbolic index
    v = check_1card(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and v.scope.startswith("symbolic n:"), v.scope


def test_symmetryaction_has_a_general_n_argument():
    # the printed action keeps v and moves every block by g: P 1 = 0 with matrices of symbolic size n
    v = check_symmetryaction(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and "general n (" in v.scope, v.scope


def test_reduced_has_a_general_n_argument():
    assert general_n_reduced()
    v = check_reduced(CFG)
    assert v.status is Status.HOLDS and "general n" in v.scope
