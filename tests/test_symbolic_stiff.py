"""Tests of proofs_check.checks.symbolic.s7_stiff and proofs_check.checks.symbolic.s7_stiff_barycentre."""

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero
from proofs_check.checks.symbolic.s5_bound import check_stiffbody, proof_threshold
from proofs_check.checks.symbolic.s7_stiff import (
    MBAR,
    PPT,
    K,
    check_delta_cond,
    check_dotV,
    check_vsteep,
    check_z_second_order,
    dotV_majorant,
    lambda_min_kI,
    pair_bounds_positivity,
    printed_dotV,
    psi_dot_identity_residual,
    schur_identity_holds,
    vdot_last_lines_residual,
    z_second_order_residual,
)
from proofs_check.checks.symbolic.s7_stiff_barycentre import (
    check_1card_bis,
    check_baric_bound,
    check_baric_dissip,
    check_stiff_beta,
    decide_stiff_times,
)
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.results import Status

CFG = RunConfig(n_max=6)


def judged(claim_id: str) -> Judged:
    return Judged(statement(claim_id))


def test_z_second_order():
    assert check_z_second_order(CFG).status is Status.HOLDS
    assert is_zero(z_second_order_residual(3, sp.eye(2)))
    assert not is_zero(z_second_order_residual(3, sp.eye(2)) + sp.Matrix([K, 0]))


def test_delta_cond():
    assert check_delta_cond(CFG, judged("eq:delta_cond")).status is Status.HOLDS
    # eq:Vcoerc rests on the same check: it judges the paper's eq:delta_cond
    assert check_delta_cond(CFG, judged("eq:Vcoerc")).status is Status.HOLDS
    assert schur_identity_holds(2)
    n = sp.Symbol("n", integer=True, positive=True)
    k2lam = K ** 2 * lambda_min_kI(n)
    # the printed second and third bounds imply positivity by the product test
    assert pair_bounds_positivity((K / 2, K ** 2 / MBAR * (1 - sp.cos(sp.pi / n))), k2lam) is not None
    # bounds four times too large no longer do
    big = (2 * K, 4 * K ** 2 / MBAR * (1 - sp.cos(sp.pi / n)))
    assert pair_bounds_positivity(big, k2lam) is None


def test_dotV():
    assert check_dotV(CFG).status is Status.HOLDS
    assert vdot_last_lines_residual(3, PPT(3)) == 0
    assert psi_dot_identity_residual(4) == 0
    assert not is_zero(dotV_majorant(eps=sp.Integer(2)) - printed_dotV())


def test_vsteep_gap():
    v = check_vsteep(CFG)
    assert v.status is Status.GAP and v.corrected


def test_stiffbody_misprint():
    v = check_stiffbody(CFG, judged("hyp:stiffbody"))
    assert v.status is Status.MISPRINT
    n, k = sp.Symbol("n", integer=True, positive=True), sp.Symbol("k", positive=True)
    printed_threshold = judged("hyp:stiffbody").printed("threshold")
    # with the misprinted spectrum the derived threshold would coincide with the printed one
    misprinted_eig = judged("stmt:eig-PPT").printed("eigenvalue").subs({sp.Symbol("j", integer=True, positive=True): 1})
    from_printed = proof_threshold(k, n, lam_min=lambda nn: misprinted_eig.subs(n, nn))
    assert sp.simplify(from_printed - printed_threshold) == 0
    assert sp.simplify(proof_threshold(k, n) - printed_threshold) != 0


def test_barycentre_part():
    assert check_1card_bis(CFG).status is Status.HOLDS
    assert check_baric_dissip(CFG).status is Status.HOLDS
    assert check_baric_bound(CFG).status is Status.HOLDS
    v = check_stiff_beta(CFG, judged("stmt:stiff-beta"))
    assert v.status is Status.MISPRINT
    times = judged("stmt:stiff-beta")
    beta_p, t0_p, beta_c, t0_c = times.printed("beta"), times.printed("t0"), times.corrected("beta"), times.corrected("t0")
    assert decide_stiff_times(beta_p, t0_c).holds is False and decide_stiff_times(beta_c, t0_c).holds is True
    # too short a time does not bring |u| down to c2 + 1; a longer one does (|u| cannot cross c2 + 1 upwards)
    assert decide_stiff_times(beta_c / 2, t0_c).holds is False
    assert decide_stiff_times(2 * beta_c, t0_c).holds is True
    assert decide_stiff_times(beta_c, t0_p).holds is False
