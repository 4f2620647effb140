"""Tests of proofs_check.checks.symbolic.stiff."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic.algebra import is_zero
from proofs_check.checks.symbolic.bound import check_stiffbody, printed_threshold, proof_threshold
from proofs_check.checks.symbolic.stiff import K, MBAR, PPT, beta_corrected, beta_printed, beta_works, check_1card_bis, check_baric_bound, check_baric_dissip, check_delta_cond, check_dotV, check_stiff_beta, check_vsteep, check_z_second_order, delta_bounds_imply_positivity, dotV_majorant, lambda_min_kI, printed_dotV, psi_dot_identity_residual, schur_identity_holds, vdot_last_lines_residual, z_second_order_residual


CFG = RunConfig()


def test_z_second_order():
    assert check_z_second_order(CFG).status is Status.HOLDS
    assert is_zero(z_second_order_residual(3, sp.eye(2)))
    assert not is_zero(z_second_order_residual(3, sp.eye(2)) + sp.Matrix([K, 0]))


def test_delta_cond():
    assert check_delta_cond(CFG).status is Status.HOLDS
    assert schur_identity_holds(2)
    # bounds four times too large no longer imply positivity by the product test
    big = lambda n: [2 * K, 4 * K ** 2 / MBAR * (1 - sp.cos(sp.pi / n))]
    assert not delta_bounds_imply_positivity(big, lambda_min_kI)


def test_dotV():
    assert check_dotV(CFG).status is Status.HOLDS
    assert vdot_last_lines_residual(3, PPT(3)) == 0
    assert psi_dot_identity_residual(4) == 0
    assert not is_zero(dotV_majorant(eps=sp.Integer(2)) - printed_dotV())


def test_vsteep_gap():
    v = check_vsteep(CFG)
    assert v.status is Status.GAP and v.corrected


def test_stiffbody_misprint():
    v = check_stiffbody(CFG)
    assert v.status is Status.MISPRINT
    n, k = sp.Symbol("n", integer=True, positive=True), sp.Symbol("k", positive=True)
    # with the misprinted spectrum the derived threshold would coincide with the printed one
    from_printed = proof_threshold(k, n, lam_min=lambda n: 2 - 2 * sp.cos(sp.pi / (n - 1)))
    assert sp.simplify(from_printed - printed_threshold(k, n)) == 0
    assert sp.simplify(proof_threshold(k, n) - printed_threshold(k, n)) != 0


def test_barycentre_part():
    assert check_1card_bis(CFG).status is Status.HOLDS
    assert check_baric_dissip(CFG).status is Status.HOLDS
    assert check_baric_bound(CFG).status is Status.HOLDS
    v = check_stiff_beta(CFG)
    assert v.status is Status.MISPRINT
    assert not beta_works(beta_printed)[0] and beta_works(beta_corrected)[0]
    assert not beta_works(lambda m, c2, u, mu: 2 * beta_corrected(m, c2, u, mu))[0]
