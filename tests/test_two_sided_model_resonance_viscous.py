"""Two-sided tests of the statements of Sections 2, 3, 6, Example ex:resonance and the appendix.

Each check judges the parts it is given: (a) the paper as printed gets its recorded verdict and strength;
(b) the corrected statement holds; (c) at least three false mutants per part (a sign, a factor, a swapped
or shifted term) are ``fails`` with a counterexample; (d) true equivalent or weaker variants hold; (e) a
true statement sympy cannot decide (a constant equal to 1 that it does not simplify) is ``undetermined``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import pytest
import test_two_sided_statements as two_sided

from proofs_check.checks.symbolic.s2_model import (
    check_2n_system,
    check_aenergy,
    check_example_kI,
)
from proofs_check.checks.symbolic.s3_relative import (
    check_reconstruction,
    check_reduced,
    check_symmetryaction,
)
from proofs_check.checks.symbolic.s4_resonance import (
    check_example2,
    check_res_alpha,
    check_res_osc,
    check_res_th,
)
from proofs_check.checks.symbolic.s6_viscous import (
    check_1card,
    check_baric_decomp,
    check_example,
    check_linear,
    check_linearsol,
)
from proofs_check.checks.symbolic.sa_appendix import check_energy_identity
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, Part, statement
from proofs_check.results import Status, Strength, Verdict

#: the concrete-n loops run to their minimum (n = 2..12) whatever n_max (two_sided.run uses n_max = 6)
CFG = RunConfig(n_max=4)
#: a constant equal to 1 (cos(pi/7) - cos(2 pi/7) + cos(3 pi/7) = 1/2) that sympy cannot simplify
ONE = "(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7) + 1/2)"
OM = "sqrt(2*k)"
COS = f"k*A*cos({OM}*t)"
#: (n - 2)(n - 3)...(n - 12): a term times it agrees with the truth for n <= 12 only
LATE = "*".join(f"(n - {k})" for k in range(2, 13))


def holds_case(claim: str, check: Callable[..., Verdict], strength: Strength, mutants: tuple[dict[str, str], ...],
               true_variants: tuple[dict[str, str], ...], undecidable: tuple[dict[str, str], ...],
               parts: tuple[str, ...] = ()) -> two_sided.Case:
    """A claim's two-sided table (printed verdict ``holds`` with ``strength``, see STRENGTH); ``parts``: the
    parts this check judges (default: all)."""
    STRENGTH[check.__name__] = strength
    return two_sided.Case(claim, check, Status.HOLDS, mutants, true_variants, undecidable, parts)


#: the strength of each check's printed verdict (the committed reports/claims.json)
STRENGTH: dict[str, Strength] = {}

CASES = (
    holds_case("eq:example2", check_example2, Strength.PROOF,
               ({"rhs_1": f"F1 + k*(x2 - x1) - {COS}"}, {"rhs_1": f"-F1 + 2*k*(x2 - x1) - {COS}"},
                {"rhs_1": f"-F2 + k*(x2 - x1) - {COS}"}, {"rhs_1": f"-F1 + k*(x2 - x1) + {COS}"},
                {"rhs_2": f"-F2 + k*(x2 - x1) + {COS}"}, {"rhs_2": f"-F2 + k*(x1 - x2) + 2*{COS}"},
                {"rhs_2": f"-F1 + k*(x1 - x2) + {COS}"}),
               ({"rhs_1": f"-F1 - k*x1 + k*x2 - k*A*cos(-{OM}*t)"},),
               ({"rhs_1": f"-F1 + k*(x2 - x1) - {ONE}*{COS}"},)),
    holds_case("eq:res_osc", check_res_osc, Strength.PROOF,
               ({"stiffness": "k"}, {"stiffness": "-2*k"}, {"stiffness": "4*k"},
                {"forcing": f"p - 2*{COS}"}, {"forcing": f"p + {COS}"}, {"forcing": f"-p + 2*{COS}"},
                {"p_def": "F2 - F1"}, {"p_def": "-2*F2 + F1"}, {"p_def": "-F2 - F1"}),
               ({"forcing": f"p + 2*k*A*cos(-{OM}*t)", "p_def": "F1 - F2"}, {"stiffness": "k + k"}),
               ({"stiffness": f"2*k*{ONE}"},)),
    holds_case("stmt:res-th", check_res_th, Strength.PROOF,
               ({"t_h": f"(2*h + 3/2)*pi/{OM}"}, {"t_h": f"(2*h + 1/2)*pi/(2*{OM})"}, {"t_h": f"(h + 1/2)*pi/{OM}"},
                {"t_h": f"-(2*h + 1/2)*pi/{OM}"},
                {"tau_h": f"t_h + pi/(2*{OM})"}, {"tau_h": f"t_h + 2*pi/{OM}"}, {"tau_h": f"2*t_h + pi/{OM}"}),
               ({"t_h": f"(2*h + 5/2)*pi/{OM}"}, {"t_h": f"(4*h + 1/2)*pi/{OM}"}, {"tau_h": f"t_h - pi/{OM}"}),
               ({"t_h": f"(2*h + 1/2)*pi*{ONE}/{OM}"},)),
    holds_case("stmt:res-alpha", check_res_alpha, Strength.PROOF,
               ({"alpha": "-(5*pi/4 + pi**2/8)"}, {"alpha": "2*(5*pi/4 + pi**2/8)"}, {"alpha": "5*pi/4 - pi**2/8"},
                {"alpha": "5*pi/8 + pi**2/16"}),
               ({"alpha": "5*pi/4 + pi**2/8 + 1/2"}, {"alpha": "11/2"}),
               ({"alpha": f"{ONE}*(5*pi/4 + pi**2/8)"},)),
    holds_case("eq:linear", check_linear, Strength.PROOF,
               ({"forcing": f"ell_i/m_i*(1 + {LATE})"},       # agrees for n <= 12 only
                {"shape_block": "PtAz_i/m_i"}, {"shape_block": "-2*PtAz_i/m_i"}, {"shape_block": "-PtAz_i"},
                {"friction_block": "mu_i*v_i/m_i"}, {"friction_block": "-mu_i*v_i/(2*m_i)"}, {"friction_block": "-m_i*v_i/mu_i"},
                {"forcing": "-ell_i/m_i"}, {"forcing": "2*ell_i/m_i"}, {"forcing": "ell_i*m_i"},
                {"shape_rate": "v_i - v_next"}, {"shape_rate": "2*v_next - v_i"}, {"shape_rate": "v_next + v_i"}),
               ({"friction_block": "-(mu_i/m_i)*v_i", "shape_rate": "-(v_i - v_next)"},),
               ({"forcing": f"{ONE}*ell_i/m_i"},)),
    holds_case("eq:1card", check_1card, Strength.PROOF,
               ({"summand": f"-mu_i*v_i/M + M*{LATE}"}, {"summand": "mu_i*v_i/M"}, {"summand": "-2*mu_i*v_i/M"}, {"summand": "-mu_i*v_i"}),
               ({"summand": "-(mu_i/M)*v_i"},),
               ({"summand": f"-{ONE}*mu_i*v_i/M"},)),
    holds_case("eq:baric_decomp", check_baric_decomp, Strength.PROOF,
               ({"summand": "m_j*(x_j - x_i)/M"}, {"summand": "2*m_j*(x_i - x_j)/M"}, {"summand": "m_j*(x_i - x_j)"},
                {"summand": "m_j*x_i/M"}),
               ({"summand": "m_j*x_i/M - m_j*x_j/M"},),
               ({"summand": f"{ONE}*m_j*(x_i - x_j)/M"},)),
    holds_case("eq:linearsol", check_linearsol, Strength.PROOF,
               ({"homogeneous": f"exp(-R_t)*(1 + {LATE})"}, {"homogeneous": "exp(R_t)"}, {"homogeneous": "2*exp(-R_t)"}, {"homogeneous": "exp(-2*R_t)"},
                {"kernel": "exp(-(R_t + R_s))"}, {"kernel": "2*exp(-(R_t - R_s))"}, {"kernel": "exp(-R_t)"}),
               ({"kernel": "exp(R_s - R_t)", "homogeneous": "1/exp(R_t)"},),
               ({"kernel": f"{ONE}*exp(R_s - R_t)"},)),
    holds_case("eq:reconstruction", check_reconstruction, Strength.PROOF,
               ({"phase": "2*V1"}, {"phase": "-V1"}, {"phase": "V1 - V2"}, {"phase": "V1 + V2"}),
               ({"phase": "V2"}, {"phase": "(V1 + V2)/2"}),
               ({"phase": f"{ONE}*V1"},)),
    holds_case("eq:2n_system", check_2n_system, Strength.PROOF,
               ({"velocity": "-v_i"}, {"velocity": "2*v_i"}, {"velocity": "v_i + 1"},
                {"acceleration": "F_i/m_i - Ax_i/m_i + ell_i/m_i"}, {"acceleration": "-F_i/m_i - 2*Ax_i/m_i + ell_i/m_i"},
                {"acceleration": "-F_i/m_i - Ax_i/m_i - ell_i/m_i"}, {"acceleration": "-F_i - Ax_i + ell_i"},
                {"acceleration": f"-F_i/m_i - Ax_i/m_i + ell_i/m_i + F_i*{LATE}"}, {"velocity": f"v_i*(1 + {LATE})"}),
               ({"acceleration": "(ell_i - F_i - Ax_i)/m_i"},),
               ({"acceleration": f"-F_i/m_i - Ax_i/m_i + {ONE}*ell_i/m_i"},)),
    holds_case("eq:symmetryaction", check_symmetryaction, Strength.PROOF,
               ({"shift_x": "2*x_i + g"}, {"shift_x": "-x_i + g"}, {"shift_x": "x_i + g*v_i"},
                {"shift_v": "v_i + g"}, {"shift_v": "-v_i"}, {"shift_v": "v_i + g*x_i"}),
               ({"shift_x": "x_i - g"}, {"shift_x": "x_i + g**3"}),
               ({"shift_v": f"{ONE}*v_i"},)),
    holds_case("eq:reduced", check_reduced, Strength.PROOF,
               ({"shape_rate": "v_i - v_next"}, {"shape_rate": "2*v_next - v_i"}, {"shape_rate": "v_next"},
                {"momentum": "m_i*vdot_i - F_i + PtAz_i - ell_i"}, {"momentum": "m_i*vdot_i + F_i + 2*PtAz_i - ell_i"},
                {"momentum": "vdot_i + F_i + PtAz_i - ell_i"}, {"momentum": "m_i*vdot_i + F_i + PtAz_i + ell_i"}),
               ({"momentum": "2*(m_i*vdot_i + F_i + PtAz_i - ell_i)"},),
               ({"momentum": f"m_i*vdot_i + F_i + PtAz_i - {ONE}*ell_i"},)),
    holds_case("stmt:app-energy-identity", check_energy_identity, Strength.PROOF,
               ({"energy": f"qM/2 + qA/2*(1 + {LATE})"}, {"energy": "qM**2/2 + qA/2"}, {"energy": "qM/2 - qA/2"}, {"energy": "qM + qA/2"},
                {"dissipation": "-Fv"}, {"dissipation": "2*Fv"}, {"dissipation": "lv"},
                {"supply": "-lv"}, {"supply": "2*lv"}, {"supply": "Fv"}),
               ({"energy": "(qM + qA)/2 + 7"}, {"dissipation": "Fv - lv", "supply": "0"}),
               ({"energy": f"{ONE}*qM/2 + qA/2"},)),
    holds_case("eq:Aenergy", check_aenergy, Strength.FINITE,
               ({"gradient": "Ax_i + ell_i"}, {"gradient": "2*Ax_i - ell_i"}, {"gradient": "-Ax_i + ell_i"},
                {"gradient": "Ax_i - 2*ell_i"}),
               ({"gradient": "-(ell_i - Ax_i)"},),
               ({"gradient": f"{ONE}*Ax_i - ell_i"},), parts=("gradient",)),
    holds_case("eq:Aenergy", check_example_kI, Strength.PROOF,
               ({"kI_Ax_first": "k*(x_next - x_i)"}, {"kI_Ax_first": "2*k*(x_i - x_next)"},
                {"kI_Ax_first": "k*(x_i - x_prev)"},
                {"kI_Ax_interior": "k*(x_prev - 2*x_i + x_next)"}, {"kI_Ax_interior": "k*(-x_prev + x_i - x_next)"},
                {"kI_Ax_interior": "k*(-x_prev + 2*x_next - x_i)"},
                {"kI_Ax_last": "k*(x_prev - x_i)"}, {"kI_Ax_last": "k*(-x_prev + 2*x_i)"}, {"kI_Ax_last": "k*(x_i - x_next)"},
                {"kI_ell_first": "k*L_i"}, {"kI_ell_first": "-2*k*L_i"}, {"kI_ell_first": "-k*L_prev"},
                {"kI_ell_interior": "k*(L_i - L_prev)"}, {"kI_ell_interior": "k*(-L_i + 2*L_prev)"},
                {"kI_ell_interior": "k*(-L_i + L_prev)/2"},
                {"kI_ell_last": "-k*L_prev"}, {"kI_ell_last": "2*k*L_prev"}, {"kI_ell_last": "k*L_i"}),
               ({"kI_Ax_interior": "k*(2*x_i - x_prev - x_next)", "kI_ell_interior": "k*L_prev - k*L_i"},),
               ({"kI_ell_last": f"{ONE}*k*L_prev"},),
               parts=("kI_Ax_first", "kI_Ax_interior", "kI_Ax_last", "kI_ell_first", "kI_ell_interior", "kI_ell_last")),
)
IDS = [f"{c.claim}:{c.check.__name__}" for c in CASES]


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_a_printed_gets_its_recorded_verdict(case):
    v = two_sided.run(case)
    assert (v.status, v.strength) == (case.printed, STRENGTH[case.check.__name__]), v.evidence


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_b_corrected_holds(case):
    two_sided.test_b_corrected_holds(case)


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_c_false_mutants_fail_with_a_counterexample(case):
    two_sided.test_c_false_mutants_do_not_hold(case)


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_d_true_variants_hold(case):
    two_sided.test_d_true_variants_hold(case)


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_e_undecidable_is_undetermined(case):
    two_sided.test_e_undecidable_is_undetermined(case)


@pytest.mark.parametrize(("claim", "check", "through"), [
    ("eqcrawl", check_2n_system, "eq:2n_system"), ("lemma:reconst", check_reconstruction, "eq:reconstruction"), ("eq:bound", check_res_alpha, "stmt:res-alpha"),
    ("ex:resonance", check_res_th, "stmt:res-th"), ("eq:unboundedplus", check_res_th, "stmt:res-th"),
    ("eq:unboundedminus", check_res_th, "stmt:res-th")])
def test_claims_without_parts_are_judged_through_their_partner(claim, check, through):
    """A claim with no parts of its own whose check judges another claim's printed parts."""
    assert not statement(claim).parts and statement(through).parts
    v = check(CFG, Judged(statement(claim)))
    assert v.status is Status.HOLDS and v.printed == check(CFG, Judged(statement(through))).printed


#: eq:example's terms in x' and x (lines 751-752), as the registry will state them beside the forcing parts; added
#: here where the registry does not have them yet (tests/test_two_sided_statements.py's eq:example table covers
#: the forcing parts only)
EXAMPLE_TERMS = (Part("friction_1", "-(2 + sin(2*pi*t))*v1", ("t", "v1"), line=751),
                 Part("elastic_1", "-x1 + x2", ("x1", "x2"), line=751),
                 Part("friction_2", "-(2 - sin(2*pi*t))*v2", ("t", "v2"), line=752),
                 Part("elastic_2", "x1 - x2", ("x1", "x2"), line=752))


def test_example_friction_and_elastic_terms_two_sided():
    """check_example judges the friction and elastic terms it is given: mutants fail with a counterexample, an
    equivalent form holds, an undecidable one is undetermined (the forcing at its correction)."""
    st = statement("eq:example")
    have = {p.name for p in st.parts}
    j = Judged(dataclasses.replace(st, parts=st.parts + tuple(p for p in EXAMPLE_TERMS if p.name not in have)))
    base = {p.name: (p.corrected or p.printed) for p in j.statement.parts}
    assert check_example(CFG, j).status is Status.MISPRINT
    assert check_example(CFG, j.with_texts("test", base)).status is Status.HOLDS
    mutants = ({"friction_1": "(2 + sin(2*pi*t))*v1"}, {"friction_1": "-2*(2 + sin(2*pi*t))*v1"},
               {"friction_1": "-(2 - sin(2*pi*t))*v1"}, {"elastic_1": "x1 - x2"}, {"elastic_1": "-2*x1 + x2"},
               {"elastic_1": "-x2 + x1"}, {"friction_2": "(2 - sin(2*pi*t))*v2"}, {"friction_2": "-(2 + sin(2*pi*t))*v2"},
               {"friction_2": "-(2 - sin(4*pi*t))*v2"}, {"elastic_2": "x2 - x1"}, {"elastic_2": "x1 + x2"},
               {"elastic_2": "2*x1 - x2"})
    for m in mutants:
        v = check_example(CFG, j.with_texts("test", {**base, **m}))
        assert v.status is Status.FAILS and v.details.get("counterexample"), (m, v.status, v.evidence)
    v = check_example(CFG, j.with_texts("test", {**base, "friction_1": "-2*v1 - v1*sin(2*pi*t)"}))
    assert v.status is Status.HOLDS, v.evidence
    v = check_example(CFG, j.with_texts("test", {**base, "elastic_2": f"{ONE}*x1 - x2"}))
    assert v.status is Status.UNDETERMINED, v.evidence


def test_example_terms_are_judged():
    """eq:example: the printed forcing is a misprint; a wrong term in x or x' beside the corrected forcing fails."""
    j = Judged(statement("eq:example"))
    assert check_example(CFG, j).status is Status.MISPRINT
    fixed = {p.name: (p.corrected or p.printed) for p in j.statement.parts}
    assert check_example(CFG, j.with_texts("test", fixed)).status is Status.HOLDS
