"""Two-sided tests of the formulas of Sections 4, 5 and 7 judged from their parts.

For eq:defE-eq:dotEb, stmt:psi-bound, eq:conv_integral, eq:F_estimate, eq:integral_est, eq:initialvalue,
eq:z_second_order, eq:dotV, eq:1card_bis, eq:baric_dissip and eq:baric_bound: (a) the paper as printed
holds, as in reports/claims.json; (c) at least three false mutants per part (a sign, a factor, an index
or a power) do not hold, and ``fails`` carries its counterexample; (d) true equivalent or weaker
variants hold; (e) a true statement sympy cannot decide is ``undetermined``, never ``fails``.
None of these claims is a misprint, so (b) is (a).
"""

from __future__ import annotations

import pytest
from test_two_sided_statements import OPAQUE_ONE, Case, run

from proofs_check.checks.symbolic.s4_massera import check_conv_integral, check_dotE, check_integral_est, check_psi_bound
from proofs_check.checks.symbolic.s5_bound import check_initialvalue
from proofs_check.checks.symbolic.s7_stiff import check_dotV, check_z_second_order
from proofs_check.checks.symbolic.s7_stiff_barycentre import check_1card_bis, check_baric_bound, check_baric_dissip
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.results import Status

#: the concrete-n loops run n = 2..12 whatever n_max (see algebra.n_range); run() uses n_max = 6
CFG = RunConfig(n_max=4)

#: (n-2)(n-3)...(n-12): a term times it agrees with the truth for n <= 12 only (refused at n = 13: a general-n argument is needed)
LATE = "*".join(f"(n - {k})" for k in range(2, 13))

CASES = (
    Case("eq:defE", check_dotE, Status.HOLDS,
         ({"E": "nv_M/2 + nz_A"}, {"E": "nv_M/2 - nz_A/2"}, {"E": "nv_M**2/2 + nz_A/2"},
          {"E": f"nv_M/2 + nz_A/2*(1 + {LATE})"}),
         ({"E": "(nv_M + nz_A)/2"},), ({"E": f"{OPAQUE_ONE}*nv_M/2 + nz_A/2"},)),
    Case("eq:dotE", check_dotE, Status.HOLDS,
         ({"dotE": "ip_Mdv - ip_Adz"}, {"dotE": "2*ip_Mdv + ip_Adz"}, {"dotE": "ip_Mdv + ip_Adz/2"},
          {"dotE": f"ip_Mdv + ip_Adz + ip_Adz*{LATE}"}),
         ({"dotE": "ip_Adz + ip_Mdv"},), ({"dotE": f"ip_Mdv + {OPAQUE_ONE}*ip_Adz"},)),
    Case("eq:deriv1", check_dotE, Status.HOLDS,
         ({"kinetic": "ip_F - ip_PA"}, {"kinetic": "-2*ip_F - ip_PA"}, {"kinetic": "-ip_F + ip_PA"},
          {"kinetic": f"-ip_F - ip_PA*(1 + {LATE})"}),
         ({"kinetic": "-(ip_F + ip_PA)"},), ({"kinetic": f"-{OPAQUE_ONE}*ip_F - ip_PA"},)),
    Case("eq:dotEb", check_dotE, Status.HOLDS,
         ({"value": "ip_F"}, {"value": "-2*ip_F"}, {"value": "-ip_F - ip_PA"},
          {"first_bound": "-2*mu_hat*nv"}, {"first_bound": "-mu_hat*nv**2"}, {"first_bound": "-mu_hat**2*nv"},
          {"second_bound": "-mu_hat*nv_M"}, {"second_bound": "-2*mu_hat*C_M*nv_M"}, {"second_bound": "-mu_hat*C_M*nv"}),
         ({"first_bound": "-mu_hat*nv/2", "second_bound": "-mu_hat*C_M*nv_M/2"},),
         ({"first_bound": f"-{OPAQUE_ONE}*mu_hat*nv"},)),
    Case("stmt:psi-bound", check_psi_bound, Status.HOLDS,
         ({"psi": "-mu_hat*C_M*nv_M"}, {"psi": "2*mu_hat*C_M*nv_M"}, {"psi": "mu_hat*C_M*nv_M**2"},
          {"majorant": "-mu_hat*C_M*ip_PA"}, {"majorant": "2*mu_hat*C_M*ip_PA"}, {"majorant": "-4*mu_hat*C_M*ip_PA"},
          {"majorant": f"-2*mu_hat*C_M*ip_PA*(1 + {LATE})"}),
         ({"majorant": "-2*C_M*mu_hat*ip_PA + nv"},),
         ({"majorant": f"-2*{OPAQUE_ONE}*mu_hat*C_M*ip_PA"},)),
    Case("eq:conv_integral", check_conv_integral, Status.HOLDS,
         ({"integrand": "m_i*dvdot_i - dF_i + cpl_i"}, {"integrand": "2*m_i*dvdot_i + dF_i + cpl_i"},
          {"integrand": "m_i*dvdot_i + dF_i - cpl_i"}, {"integrand": f"m_i*dvdot_i + dF_i + cpl_i*(1 + {LATE})"}),
         ({"integrand": "cpl_i + dF_i + m_i*dvdot_i"},), ({"integrand": f"m_i*dvdot_i + dF_i + {OPAQUE_ONE}*cpl_i"},)),
    Case("eq:F_estimate", check_conv_integral, Status.HOLDS,
         ({"friction_bound": "Lambda_K*epsilon"}, {"friction_bound": "alpha*Lambda_K*epsilon/2"},
          {"friction_bound": "alpha**2*Lambda_K*epsilon"},
          {"coupling_bound": "(m_i + alpha*Lambda_K)*epsilon"}, {"coupling_bound": "(2*m_i - alpha*Lambda_K)*epsilon"},
          {"coupling_bound": "(2*m_i + alpha*Lambda_K)*epsilon**2"}),
         ({"coupling_bound": "(3*m_i + alpha*Lambda_K)*epsilon"}, {"friction_bound": "2*alpha*Lambda_K*epsilon",
                                                                 "coupling_bound": "(2*m_i + 2*alpha*Lambda_K)*epsilon"}),
         ({"friction_bound": f"{OPAQUE_ONE}*alpha*Lambda_K*epsilon"},)),
    Case("eq:integral_est", check_integral_est, Status.HOLDS,
         ({"alpha_max": "2*delta/c"}, {"alpha_max": "delta"}, {"alpha_max": "delta**2/c"},
          {"lower": "alpha*(d0 + c*alpha/2)"}, {"lower": "2*alpha*(d0 - c*alpha/2)"}, {"lower": "alpha*(d0 - c*alpha)"}),
         ({"alpha_max": "delta/(2*c)"}, {"lower": "alpha*d0 - c*alpha**2/2"}),
         ({"alpha_max": f"{OPAQUE_ONE}*delta/c"},)),
    Case("eq:initialvalue", check_initialvalue, Status.HOLDS,
         ({"dimension": "2*n"}, {"dimension": "2*n - 2"}, {"dimension": "n - 1"}),
         ({"dimension": "n + (n - 1)"},), ({"dimension": f"{OPAQUE_ONE}*(2*n - 1)"},)),
    Case("eq:z_second_order", check_z_second_order, Status.HOLDS,
         ({"Psi": "(f_next - f_i)/m"}, {"Psi": "2*(f_i - f_next)/m"},
          {"Psi": "(f_i - f_next)/m**2"},
          {"B_term": "PPA_i/m*(1 + " + "*".join(f"(n - {k})" for k in range(2, 13)) + ")"},   # right for n <= 12 only
          {"B_term": "-PPA_i/m"}, {"B_term": "PPA_i/(2*m)"}, {"B_term": "PPA_i*m"}),
         ({"Psi": "f_i/m - f_next/m"},), ({"B_term": f"{OPAQUE_ONE}*PPA_i/m"},)),
    Case("eq:dotV", check_dotV, Status.HOLDS,
         ({"coef_dz": "-2*mu_hat/m + delta/k*(1 + C_f/(2*m))"}, {"coef_dz": "-mu_hat/m + delta/k*(1 - C_f/(2*m))"},
          {"coef_dz": "-mu_hat/m + delta/k**2*(1 + C_f/(2*m))"},
          {"coef_z": "delta/k*(C_f/(2*m) - 2*lambda_min)"}, {"coef_z": "delta/k*(-C_f/(2*m) - lambda_min)"},
          {"coef_z": "delta/k**2*(C_f/(2*m) - lambda_min)"}),
         ({"coef_dz": "-mu_hat/(2*m) + delta/k*(1 + C_f/(2*m))"}, {"coef_z": "delta/k*(C_f/m - lambda_min)"}),
         ({"coef_z": f"delta/k*(C_f/(2*m) - lambda_min)*{OPAQUE_ONE}"},)),
    Case("eq:1card_bis", check_1card_bis, Status.HOLDS,
         ({"rhs": "sum_f/(n*m)"}, {"rhs": "-sum_f/m"}, {"rhs": "-sum_f/((n - 1)*m)"}),
         ({"rhs": "-sum_f/n/m"},), ({"rhs": f"-{OPAQUE_ONE}*sum_f/(n*m)"},)),
    Case("eq:baric_dissip", check_baric_dissip, Status.HOLDS,
         ({"rate": "-2*mu_hat/m"}, {"rate": "-mu_hat**2/m"}, {"rate": "-mu_hat/m - 1"},
          {"threshold": "c2"}, {"threshold": "c2 + 1/2"}, {"threshold": "c2 - 1"},
          {"threshold": "c2 + 1 - " + "*".join(f"(n - {k})" for k in range(2, 13))}),   # right for n <= 12 only
         ({"rate": "-mu_hat/(2*m)"}, {"threshold": "2*c2 + 1"}),
         ({"rate": f"-{OPAQUE_ONE}*mu_hat/m"},)),
    Case("eq:baric_bound", check_baric_bound, Status.HOLDS,
         ({"bound": "-(c2 + 1)"}, {"bound": "c2 - 2"}, {"bound": "c2/2 - 1"}),
         ({"bound": "2*c2 + 1"},), ({"bound": f"{OPAQUE_ONE}*(c2 + 1)"},)),
)
IDS = [c.claim for c in CASES]

@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_a_printed_gets_its_recorded_verdict(case):
    v = run(case)
    assert v.status is case.printed, v.evidence


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_c_false_mutants_do_not_hold(case):
    for part in statement(case.claim).parts:
        changed = [m for m in case.mutants if m.get(part.name, part.printed) != part.printed]
        assert len(changed) >= 3, f"{case.claim}.{part.name}: {len(changed)} mutants"
    for m in case.mutants:
        v = run(case, m)
        assert v.status is not Status.HOLDS, (m, v.evidence)
        if v.status is Status.FAILS:
            assert v.details.get("counterexample"), f"fails without a counterexample: {m}"


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_d_true_variants_hold(case):
    for t in case.true_variants:
        v = run(case, t)
        assert v.status is Status.HOLDS, (t, v.evidence)


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_e_undecidable_is_undetermined(case):
    for t in case.undecidable:
        v = run(case, t)
        assert v.status is Status.UNDETERMINED, (t, v.status, v.evidence)


def test_shared_checks_judge_the_same_for_every_claim_they_serve():
    # check_dotE serves four claims; with the paper's text it gives one verdict whichever it runs for
    for cid in ("eq:defE", "eq:dotE", "eq:deriv1", "eq:dotEb"):
        assert check_dotE(CFG, Judged(statement(cid))).status is Status.HOLDS
    assert check_conv_integral(CFG, Judged(statement("eq:doublereduced"))).status is Status.HOLDS


def test_parts_name_their_lines():
    assert [p.line for p in statement("eq:dotV").parts] == [820, 820]
    assert [p.line for p in statement("eq:initialvalue").parts] == [631]
    assert not statement("eq:Vcoerc").parts and not statement("eq:Vsteep").parts
