"""The identities of Sections 6, 7 and the appendix decided for every n: the printed statement
holds with strength ``proof`` (a derivation at symbolic size n and symbolic index ran), mutants that agree
with the truth for n <= 12 (or 13, 50) only are refused at the first n where they differ, and a form the
general-n procedure cannot compare is never ``holds - proof``."""

from __future__ import annotations

import pytest
from revisions import DISGUISED_ONE, product, run_revised

from proofs_check.checks.symbolic.s4_resonance import check_displacement, general_n_displacement
from proofs_check.checks.symbolic.s6_viscous.barycentre import check_1card
from proofs_check.checks.symbolic.s6_viscous.linear import check_linear, check_liouville, general_n_trace
from proofs_check.checks.symbolic.s6_viscous.linearsol import check_incomp, check_linearsol, general_n_incomp
from proofs_check.checks.symbolic.s7_stiff.shape import check_z_second_order
from proofs_check.checks.symbolic.s7_stiff.spectra import check_B_symmetry, general_n_commuting_B
from proofs_check.checks.symbolic.s7_stiff_barycentre import check_baric_dissip
from proofs_check.checks.symbolic.sa_appendix import check_energy_identity
from proofs_check.config import RunConfig
from proofs_check.results import Status, Strength

CFG = RunConfig()



CHECKS = {"eq:linear": check_linear, "eq:1card": check_1card, "eq:linearsol": check_linearsol,
          "eq:z_second_order": check_z_second_order, "stmt:app-energy-identity": check_energy_identity,
          "eq:baric_dissip": check_baric_dissip}


def judged(claim: str, texts: dict[str, str] | None = None):
    return run_revised(CHECKS[claim], claim, texts, CFG)


PRINTED_PROOF = ["eq:linear", "eq:1card", "eq:linearsol", "eq:z_second_order", "stmt:app-energy-identity",
                 "eq:baric_dissip"]

#: true for every n >= 2, written with n (the exact loops put n to each value; the general argument keeps it)
TRUE_WITH_N = [
    ("eq:linear", {"forcing": "ell_i/m_i*(n**2 - 1)/((n - 1)*(n + 1))"}),
    ("eq:1card", {"summand": "-mu_i*v_i*(n**2 - n)/(M*n*(n - 1))"}),
    ("eq:linearsol", {"homogeneous": "exp(-R_t)*(n**2 - 1)/((n - 1)*(n + 1))"}),
    ("eq:z_second_order", {"B_term": "PPA_i*(n**2 + 3*n + 2)/(m*(n + 1)*(n + 2))"}),
    ("stmt:app-energy-identity", {"energy": "qM/2 + qA*(n**2 - 1)/(2*(n - 1)*(n + 1))"}),
    ("eq:baric_dissip", {"rate": "-mu_hat*(n**2 - 1)/(m*(n - 1)*(n + 1))"}),
]

#: (claim, texts, the first n where the mutant is false)
LATE_MUTANTS = [
    ("eq:linear", {"forcing": f"ell_i/m_i*(1 + {product(12)})"}, 13),
    ("eq:linear", {"friction_block": f"-mu_i*v_i/m_i + mu_i*v_i*{product(12)}"}, 13),
    ("eq:linear", {"shape_rate": f"v_next - v_i + v_i*{product(13)}"}, 14),
    ("eq:1card", {"summand": f"-mu_i*v_i/M*(1 + {product(12)})"}, 13),
    ("eq:1card", {"summand": f"-mu_i*v_i/M + M*{product(12)}"}, 13),
    ("eq:1card", {"summand": f"-mu_i*v_i/M + mu_i*{product(13)}/n"}, 14),
    ("eq:linearsol", {"homogeneous": f"exp(-R_t)*(1 + {product(12)})"}, 13),
    ("eq:linearsol", {"kernel": f"exp(-(R_t - R_s)) + {product(12)}*exp(R_s)"}, 13),
    ("eq:linearsol", {"kernel": f"exp(-(R_t - R_s))*(1 + {product(13)}/n)"}, 14),
    ("eq:z_second_order", {"B_term": f"PPA_i/m*(1 + {product(12)})"}, 13),
    ("eq:z_second_order", {"Psi": f"(f_i - f_next)/m + f_i*{product(12)}"}, 13),
    ("eq:z_second_order", {"Psi": f"(f_i - f_next)/m + {product(13)}/m"}, 14),
    ("stmt:app-energy-identity", {"energy": f"qM/2 + qA/2*(1 + {product(12)})"}, 13),
    ("stmt:app-energy-identity", {"supply": f"lv + Fv*{product(12)}"}, 13),
    ("stmt:app-energy-identity", {"dissipation": f"Fv*(1 + {product(13)}/n)"}, 14),
    ("eq:baric_dissip", {"rate": f"-mu_hat/m*(1 + {product(12)})"}, 13),
    ("eq:baric_dissip", {"threshold": f"c2 + 1 - {product(12)}"}, 13),
    ("eq:baric_dissip", {"rate": f"-mu_hat/m - mu_hat*{product(13)}**2/m"}, 14),
    ("eq:baric_dissip", {"threshold": f"c2 + 1 - {product(50)}"}, 51),
]

#: true (or not) forms the general-n procedure cannot compare with the derived rows
UNCOVERED = [
    ("eq:linear", {"forcing": f"ell_i/m_i*{DISGUISED_ONE}"}),
    ("eq:1card", {"summand": f"-mu_i*v_i/M*{DISGUISED_ONE}"}),
    ("eq:linearsol", {"kernel": f"exp(-(R_t - R_s))*{DISGUISED_ONE}"}),
    ("eq:z_second_order", {"B_term": f"PPA_i/m*{DISGUISED_ONE}"}),
    ("stmt:app-energy-identity", {"energy": f"qM/2*{DISGUISED_ONE} + qA/2"}),
    # true for every n (a larger rate is a weaker claim), but sympy cannot sign the polynomial in n
    ("eq:baric_dissip", {"rate": f"-mu_hat/m + {product(13)}**2*mu_hat/m"}),
]


@pytest.mark.parametrize("claim", PRINTED_PROOF)
def test_the_printed_statement_holds_for_every_n(claim: str) -> None:
    v = judged(claim)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, (v.status, v.strength, v.evidence)
    assert v.scope.startswith("symbolic n:"), v.scope


@pytest.mark.parametrize(("claim", "texts"), TRUE_WITH_N, ids=[c for c, _ in TRUE_WITH_N])
def test_a_true_form_written_with_n_holds_for_every_n(claim: str, texts: dict[str, str]) -> None:
    v = judged(claim, texts)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, (v.status, v.strength, v.evidence)


@pytest.mark.parametrize(("claim", "texts", "n0"), LATE_MUTANTS,
                         ids=[f"{c}:{k}:n0={n}" for c, t, n in LATE_MUTANTS for k in list(t)[:1]])
def test_a_form_true_for_small_n_only_is_refused_where_it_first_fails(claim: str, texts: dict[str, str],
                                                                      n0: int) -> None:
    v = judged(claim, texts)
    assert v.status is Status.FAILS, (v.status, v.evidence)
    assert v.details["counterexample"].get("n") == n0, (v.details["counterexample"], v.evidence)


@pytest.mark.parametrize(("claim", "texts"), UNCOVERED, ids=[c for c, _ in UNCOVERED])
def test_a_form_no_argument_covers_is_never_holds_proof(claim: str, texts: dict[str, str]) -> None:
    v = judged(claim, texts)
    assert v.status in (Status.HOLDS, Status.UNDETERMINED), (v.status, v.evidence)
    assert v.strength is not Strength.PROOF, v.evidence


def test_the_gap_of_B_symmetry_is_certain_and_its_repair_holds_for_every_n() -> None:
    """lemma:stiff_dissip needs B = P P^T A_sh / m symmetric: an exact SPD counterexample at n = 3 shows the gap;
    the repair (A_sh commuting with P P^T, e.g. k I) is derived at symbolic size, so the finding is 'proof'."""
    v = check_B_symmetry(CFG)
    assert v.status is Status.GAP and v.strength is Strength.PROOF, (v.status, v.strength, v.scope)
    assert "for every n" in v.scope


@pytest.mark.parametrize("control", [{"commuting": False}, {"scalar": False}, {"commuting": False, "scalar": False}])
def test_the_repair_needs_its_facts(control: dict[str, bool]) -> None:
    # without the commutation rule B is not shown symmetric; a general K in place of k I does not commute
    assert general_n_commuting_B() is True
    assert general_n_commuting_B(**control) is False


def test_displacements_for_every_n_and_the_procedure_refuses_a_wrong_embedding() -> None:
    v = check_displacement(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and v.scope.startswith("symbolic n:"), v.scope
    assert general_n_displacement(1) is True
    # L_i + (xi_(i+1) - xi_i), or twice the shift: not the same dynamics, refused for symbolic n
    assert general_n_displacement(-1) is False and general_n_displacement(2) is False


def test_incompetence_for_every_n_and_the_averaging_needs_its_hypotheses() -> None:
    v = check_incomp(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and v.scope.startswith("symbolic n:"), v.scope
    assert general_n_incomp() is True
    # time-dependent mu_i(t) (ex:linear is competent) or alpha_i not periodic: the mean is not shown 0
    assert general_n_incomp(constant=False) is False
    assert general_n_incomp(periodic=False) is False


def test_liouville_trace_for_every_n_and_a_wrong_matrix_is_refused() -> None:
    v = check_liouville(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and v.scope.startswith("symbolic n:"), v.scope
    assert general_n_trace() is not None
    # a friction block -M^-1 V + I has trace -sum mu_i/m_i + n: not reduced to the paper's trace
    assert general_n_trace(1) is None
