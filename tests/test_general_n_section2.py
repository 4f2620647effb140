"""The dimension-free matrix identities of Sections 2-4 decided for every n: eqcrawl / eq:2n_system,
eq:massmatrix, eq:defE / eq:dotE / eq:deriv1 / eq:dotEb, ... Two-sided through the judged statement: the
printed (or corrected) form holds with strength ``proof`` and a scope naming the symbolic-n argument; mutants
that agree with the truth for n <= 12 (or 13) only are refused at the first n where they differ; a form the
symbolic argument cannot settle is never ``holds - proof``."""

from __future__ import annotations

import pytest
import sympy as sp
from revisions import DISGUISED_ONE, product, run_revised

from proofs_check.checks.symbolic.matrix_n import Facts
from proofs_check.checks.symbolic.s2_model import (
    assumptions,
    check_2n_system,
    check_massmatrix,
    check_norm_Ash,
    check_norm_M,
    general_n_cauchy_schwarz,
)
from proofs_check.checks.symbolic.s2_model.assumptions import MASSES, general_n_mass_form
from proofs_check.checks.symbolic.s4_general_n import general_n_dotE, general_n_kinetic_rate
from proofs_check.checks.symbolic.s4_massera import check_conv_integral, check_dotE, check_psi_bound, group_judged
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status, Strength

CFG = RunConfig()

#: a factor equal to 1 that sympy does not simplify
ONE = DISGUISED_ONE


def judged(fn, claim: str, texts: dict[str, str] | None = None):
    return run_revised(fn, claim, texts, CFG)


CHECKS = {"eq:2n_system": check_2n_system, "eqcrawl": check_2n_system, "eq:defE": check_dotE, "eq:dotE": check_dotE,
          "eq:deriv1": check_dotE, "eq:dotEb": check_dotE, "stmt:norm-M": check_norm_M, "hyp:A5": check_norm_Ash,
          "stmt:psi-bound": check_psi_bound, "eq:conv_integral": check_conv_integral, "eq:F_estimate": check_conv_integral,
          "eq:doublereduced": check_conv_integral, "eq:shape_comp_conv": check_conv_integral}

PROVED = [
    ("eq:2n_system", None),
    ("eqcrawl", None),
    ("eq:2n_system", {"acceleration": "(ell_i - F_i - Ax_i)/m_i"}),
    ("eq:2n_system", {"acceleration": "-(F_i + Ax_i - ell_i)/m_i", "velocity": "(v_i*n - v_i)/(n - 1)"}),
    ("eq:defE", None), ("eq:dotE", None), ("eq:deriv1", None), ("eq:dotEb", None),
    ("eq:defE", {"E": "(nv_M + nz_A)/2"}),
    ("eq:dotE", {"dotE": "ip_Adz + ip_Mdv*(n**2 - 1)/((n - 1)*(n + 1))"}),
    ("eq:deriv1", {"kinetic": "-(ip_F + ip_PA)"}),
    ("stmt:norm-M", {"norm": "sqrt(q)"}), ("hyp:A5", {"norm": "sqrt(q)"}),
    ("stmt:norm-M", {"norm": "n*sqrt(q)"}), ("hyp:A5", {"norm": "sqrt(q)/(n - 1)"}),
    ("stmt:psi-bound", None), ("stmt:psi-bound", {"majorant": "-2*C_M*mu_hat*ip_PA + n*nv"}),
    ("eq:conv_integral", None), ("eq:F_estimate", None), ("eq:doublereduced", None), ("eq:shape_comp_conv", None),
    ("eq:conv_integral", {"integrand": "cpl_i + dF_i + m_i*dvdot_i*n/n"}),
]

#: (claim, texts, the n where the mutant first differs from the truth)
LATE_MUTANTS = [
    ("eq:2n_system", {"acceleration": f"-F_i/m_i - Ax_i/m_i + ell_i/m_i + F_i*{product(12)}"}, 13),
    ("eq:2n_system", {"acceleration": f"(-F_i - Ax_i + ell_i)/m_i*(1 + {product(12)})"}, 13),
    ("eq:2n_system", {"acceleration": f"-F_i/m_i - Ax_i/m_i + ell_i/m_i + ell_i*{product(13)}/m_i"}, 14),
    ("eq:2n_system", {"velocity": f"v_i*(1 + {product(12)}/n**2)"}, 13),
    ("eq:defE", {"E": f"nv_M/2 + nz_A/2*(1 + {product(12)})"}, 13),
    ("eq:defE", {"E": f"nv_M/2*(1 + {product(12)}**2) + nz_A/2"}, 13),
    ("eq:dotE", {"dotE": f"ip_Mdv + ip_Adz + ip_Adz*{product(12)}"}, 13),
    ("eq:deriv1", {"kinetic": f"-ip_F - ip_PA*(1 + {product(13)}/n)"}, 14),
    ("eq:deriv1", {"kinetic": f"-ip_F*(1 - {product(12)}) - ip_PA"}, 13),
    ("stmt:norm-M", {"norm": f"sqrt(q)*(1 - {product(12)})"}, 13),
    ("stmt:norm-M", {"norm": f"sqrt(q)*(1 - {product(13)}**2/n)"}, 14),
    ("stmt:norm-M", {"norm": f"q**(1/2 + {product(12)})"}, 13),
    ("hyp:A5", {"norm": f"sqrt(q)*(1 - {product(12)})"}, 13),
    ("hyp:A5", {"norm": f"sqrt(q)*(1 - n*{product(12)})"}, 13),
    ("hyp:A5", {"norm": f"sqrt(q)*(1 - {product(50)})"}, 51),
    ("stmt:psi-bound", {"majorant": f"-2*mu_hat*C_M*ip_PA*(1 + {product(12)})"}, 13),
    ("stmt:psi-bound", {"psi": f"mu_hat*C_M*nv_M*(1 + {product(12)})"}, 13),
    ("stmt:psi-bound", {"majorant": f"-2*mu_hat*C_M*ip_PA - {product(12)}*nv"}, 13),
    ("eq:conv_integral", {"integrand": f"m_i*dvdot_i + dF_i + cpl_i*(1 + {product(12)})"}, 13),
    ("eq:conv_integral", {"integrand": f"m_i*dvdot_i + dF_i + cpl_i + {product(12)}*dF_i/n"}, 13),
    ("eq:conv_integral", {"integrand": f"m_i*dvdot_i*(1 - {product(13)}) + dF_i + cpl_i"}, 14),
]

#: true for every n, or not: the symbolic argument cannot tell (sympy does not see that ONE is 1)
UNSETTLED = [
    ("eq:2n_system", {"acceleration": f"(-F_i - Ax_i + ell_i)/m_i*{ONE}"}),
    ("eq:deriv1", {"kinetic": f"-ip_F - ip_PA*{ONE}"}),
    ("eq:defE", {"E": f"nv_M/2 + nz_A/2*{ONE}"}),
    # a norm for every n (the product is >= 0 for integers n >= 2), but g(1) > 0 is not shown for symbolic n
    ("stmt:norm-M", {"norm": f"sqrt(q)*(1 + {product(12)})"}),
    ("hyp:A5", {"norm": f"sqrt(q)*({ONE} - 1)"}),        # g(1) = 0, which sympy does not see: not a norm
    # true (the added term is >= 0 for every integer n >= 2) but not signed for symbolic n
    ("stmt:psi-bound", {"majorant": f"-2*mu_hat*C_M*ip_PA + ({product(12)})**2*nv*(n - 14)**2"}),
    ("eq:conv_integral", {"integrand": f"m_i*dvdot_i + dF_i + {ONE}*cpl_i"}),
]


def _id(case) -> str:
    claim, texts = case[0], case[1]
    return f"{claim}:{'printed' if not texts else list(texts.values())[-1][:40]}"


@pytest.mark.parametrize(("claim", "texts"), PROVED, ids=[_id(c) for c in PROVED])
def test_true_forms_hold_for_every_n(claim: str, texts: dict[str, str] | None) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, f"{v.status} {v.strength}: {v.evidence}"
    assert "symbolic n" in v.scope, v.scope


@pytest.mark.parametrize(("claim", "texts", "n0"), LATE_MUTANTS, ids=[f"{c}:n0={n}" for c, _, n in LATE_MUTANTS])
def test_a_form_true_for_small_n_only_is_refused_where_it_first_fails(claim: str, texts: dict[str, str],
                                                                      n0: int) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status is Status.FAILS, (v.status, v.evidence)
    assert v.details["counterexample"].get("n") == n0, (v.details["counterexample"], v.evidence)


@pytest.mark.parametrize(("claim", "texts"), UNSETTLED, ids=[_id(c) for c in UNSETTLED])
def test_a_form_no_argument_covers_is_never_holds_proof(claim: str, texts: dict[str, str]) -> None:
    v = judged(CHECKS[claim], claim, texts)
    assert v.status is Status.UNDETERMINED or (v.status is Status.HOLDS and v.strength is not Strength.PROOF), \
        (v.status, v.strength, v.evidence)
    assert v.evidence.startswith("could not decide") or "no general-n argument" in v.evidence, v.evidence


# ---------------------------------------------------------------------- eq:massmatrix (no judged parts)
def _mass_entry(expr):
    k, j = sp.symbols("k j", integer=True, positive=True)
    return sp.Lambda((k, j), expr(k, j))


def test_the_mass_matrix_is_positive_definite_for_every_n() -> None:
    v = check_massmatrix(CFG)
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, (v.status, v.strength, v.evidence)
    assert "symbolic n" in v.scope and "generic index k" in v.scope, v.scope


N_SYM = sp.Symbol("n", integer=True, positive=True)
PRODUCT_12 = sp.Mul(*(N_SYM - k for k in range(2, 13)))


@pytest.mark.parametrize("entry", [
    lambda k, j: sp.KroneckerDelta(k, j) * MASSES[k] * (1 - PRODUCT_12),            # negative from n = 13 on
    lambda k, j: sp.KroneckerDelta(k, j) * MASSES[k] * (1 - PRODUCT_12 ** 2 / N_SYM),
    lambda k, j: sp.KroneckerDelta(k, j) * MASSES[k] - PRODUCT_12,                  # dense from n = 13 on
    lambda k, j: -sp.KroneckerDelta(k, j) * MASSES[k],                              # negative masses
], ids=["m(1-p)", "m(1-p^2/n)", "m-p dense", "-m"])
def test_the_mass_form_argument_refuses_matrices_not_positive_for_some_n(entry) -> None:
    assert general_n_mass_form(_mass_entry(entry)) is None


def test_the_mass_form_argument_cannot_sign_a_true_but_unusual_form() -> None:
    # positive for every n (the product is 0 up to n = 12, positive after) but not a positive coefficient
    # by the symbols' assumptions: not proved, so never called a proof
    assert general_n_mass_form(_mass_entry(lambda k, j: sp.KroneckerDelta(k, j) * MASSES[k] * (1 + PRODUCT_12))) is None


def test_massmatrix_disagreement_with_the_exact_loop_is_undetermined(monkeypatch) -> None:
    monkeypatch.setattr(assumptions, "mass_matrix_positive", lambda n, sign=1: sign == 1 and n != 7)
    v = check_massmatrix(CFG)
    assert v.status is Status.UNDETERMINED and v.details["disagree_at_n"] == [7], v.evidence


# ---------------------------------------------------------------------- eq:defE .. eq:dotEb
def test_a_judged_part_of_another_shape_gets_no_general_n_argument() -> None:
    """kinetic not linear in the inner products: the symbolic argument does not apply (None), and the
    verdict, decided by the exact loop, is not a proof."""
    j = group_judged(Judged(statement("eq:deriv1")).with_texts("test", {"kinetic": "-ip_F - ip_PA + ip_F**2"}),
                     ("eq:defE", "eq:dotE", "eq:deriv1", "eq:dotEb"))
    values = {p.name: j.value(p.name) for p in j.statement.parts}
    assert dict(general_n_dotE(values))["eq:deriv1: <M(v'-w'), v-w> - kinetic"] is None
    v = judged(check_dotE, "eq:deriv1", {"kinetic": "-ip_F - ip_PA + ip_F**2"})
    # false; the exact loop's monomial test cannot split v_i from F_i(t, v_i): undetermined, never a proof
    assert v.status in (Status.FAILS, Status.UNDETERMINED) and v.strength is not Strength.PROOF, v.evidence


# ---------------------------------------------------------------------- stmt:norm-M, hyp:A5
@pytest.mark.parametrize("claim", ["stmt:norm-M", "hyp:A5"])
def test_the_printed_norm_is_a_misprint_as_strong_as_its_correction(claim: str) -> None:
    v = judged(CHECKS[claim], claim)
    assert v.status is Status.MISPRINT and v.strength is Strength.PROOF, (v.status, v.strength, v.evidence)
    assert "symbolic n" in judged(CHECKS[claim], claim, {"norm": "sqrt(q)"}).scope


@pytest.mark.parametrize("weight", ["mass", "A_sh"])
def test_cauchy_schwarz_for_symbolic_size_needs_the_symmetry(weight: str, monkeypatch) -> None:
    assert general_n_cauchy_schwarz(weight) is not None
    from proofs_check.checks.symbolic.s2_model import norms

    # without W^T = W the expansion <W(x + ty), x + ty> = a + 2bt + ct^2 is not shown: no argument
    monkeypatch.setattr(norms, "Facts", lambda *_: Facts())
    assert general_n_cauchy_schwarz(weight) is None


# ---------------------------------------------------------------------- stmt:psi-bound
def test_the_kinetic_rate_is_proved_for_symbolic_n_and_refuses_a_wrong_deriv1() -> None:
    ip_F, ip_PA = SYMBOLS["ip_F"], SYMBOLS["ip_PA"]
    assert general_n_kinetic_rate(-ip_F - ip_PA)
    for wrong in (-ip_F + ip_PA, ip_F - ip_PA, -ip_F - 2 * ip_PA, -ip_F - ip_PA * (1 + PRODUCT_12)):
        assert not general_n_kinetic_rate(wrong), wrong


# ---------------------------------------------------------------------- eq:conv_integral .. eq:shape_comp_conv
def test_the_argument_uses_the_models_P_and_its_injectivity(monkeypatch) -> None:
    from proofs_check.checks.symbolic import s4_general_n

    assert s4_general_n.general_n_PT_injective() and s4_general_n.general_n_component_row() is not None
    i, j = sp.symbols("i j", integer=True, positive=True)
    # an argument about another matrix (here the sum matrix, also injective) is not one about the model's P
    monkeypatch.setattr(s4_general_n, "projection_entry",
                        lambda: sp.Lambda((i, j), sp.KroneckerDelta(j, i + 1) + sp.KroneckerDelta(j, i)))
    v = judged(check_conv_integral, "eq:conv_integral")
    assert v.status is Status.HOLDS and v.strength is Strength.FINITE and "differs from the model's" in v.evidence


# ---------------------------------------------------------------------- hyp:A4, hyp:Dfric
def test_the_componentwise_split_of_A4_is_proved_by_its_generic_term() -> None:
    from proofs_check.checks.symbolic.s2_model.assumptions import check_A4_consequences, monotone_sum_summand

    assert sp.expand(monotone_sum_summand()) == 0
    v = check_A4_consequences(RunConfig())
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF and "symbolic n" in v.scope, v.scope


def test_a_friction_that_couples_blocks_does_not_split() -> None:
    # control: a k-th component that also depends on v_{k+1} (not eqcrawl's block-by-block friction): the
    # generic term is not 0, so the split is not proved for it
    from proofs_check.checks.symbolic.algebra import is_zero
    from proofs_check.checks.symbolic.s2_model.assumptions import monotone_sum_summand
    from proofs_check.symbols import T

    k, u = sp.Symbol("k", integer=True, positive=True), sp.Symbol("u")
    v = sp.IndexedBase("v", real=True)
    coupled = sp.Lambda((k, u), sp.Function("F")(k, T, u) + v[k + 1] ** 2 * u)
    assert not is_zero(monotone_sum_summand(coupled))


def test_A4_split_disagreeing_with_the_explicit_sums_is_undetermined(monkeypatch) -> None:
    from proofs_check.checks.symbolic.s2_model import assumptions

    monkeypatch.setattr(assumptions, "monotone_sum_residual", lambda n: sp.Integer(n == 5))
    v = assumptions.check_A4_consequences(RunConfig())
    assert v.status is Status.UNDETERMINED and v.details["disagree_at_n"] == [5]


def test_Dfric_is_decided_exactly_for_its_one_law() -> None:
    from proofs_check.checks.symbolic.s2_model.assumptions import check_Dfric_weaker

    v = check_Dfric_weaker(RunConfig())
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF
    assert "dF/dv -> 0" in v.evidence
