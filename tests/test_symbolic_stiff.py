"""Tests of proofs_check.checks.symbolic.stiff."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic import stiff as s
from proofs_check.checks.symbolic.spectra import PPT

CFG = RunConfig()


def test_z_second_order():
    assert s.check_z_second_order(CFG).status is Status.HOLDS
    assert s.is_zero(s.z_second_order_residual(3, sp.eye(2)))
    assert not s.is_zero(s.z_second_order_residual(3, sp.eye(2)) + sp.Matrix([s.K, 0]))


def test_delta_cond():
    assert s.check_delta_cond(CFG).status is Status.HOLDS
    assert s.schur_identity_holds(2)
    # bounds four times too large no longer imply positivity by the product test
    big = lambda n: [2 * s.K, 4 * s.K ** 2 / s.MBAR * (1 - sp.cos(sp.pi / n))]
    assert not s.delta_bounds_imply_positivity(big, s.lambda_min_kI)


def test_dotV():
    assert s.check_dotV(CFG).status is Status.HOLDS
    assert s.vdot_last_lines_residual(3, PPT(3)) == 0
    assert s.psi_dot_identity_residual(4) == 0
    assert not s.is_zero(s.dotV_majorant(eps=sp.Integer(2)) - s.printed_dotV())


def test_vsteep_gap():
    v = s.check_vsteep(CFG)
    assert v.status is Status.GAP and v.corrected


def test_stiffbody_misprint():
    v = s.check_stiffbody(CFG)
    assert v.status is Status.MISPRINT
    n, k = sp.Symbol("n", integer=True, positive=True), sp.Symbol("k", positive=True)
    # with the misprinted spectrum the derived threshold would coincide with the printed one
    from_printed = s.proof_threshold(k, n, lam_min=lambda n: 2 - 2 * sp.cos(sp.pi / (n - 1)))
    assert sp.simplify(from_printed - s.printed_threshold(k, n)) == 0
    assert sp.simplify(s.proof_threshold(k, n) - s.printed_threshold(k, n)) != 0


def test_barycentre_part():
    assert s.check_1card_bis(CFG).status is Status.HOLDS
    assert s.check_baric_dissip(CFG).status is Status.HOLDS
    assert s.check_baric_bound(CFG).status is Status.HOLDS
    v = s.check_stiff_beta(CFG)
    assert v.status is Status.MISPRINT
    assert not s.beta_works(s.beta_printed)[0] and s.beta_works(s.beta_corrected)[0]
    assert not s.beta_works(lambda m, c2, u, mu: 2 * s.beta_corrected(m, c2, u, mu))[0]
