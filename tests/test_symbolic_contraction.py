"""Tests of proofs_check.checks.symbolic.contraction."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic import contraction as c
from proofs_check.checks.symbolic.structure import symmetric_symbols

CFG = RunConfig()


def test_dotE_holds():
    assert c.check_dotE(CFG).status is Status.HOLDS


def test_dotE_rejects_wrong_sign():
    A = symmetric_symbols(2)
    assert c.is_zero(c.dotE_residual(3, A))
    assert not c.is_zero(c.dotE_residual(3, A, dissipation_sign=+1))
    assert c.is_zero(c.deriv1_residual(3, A))


def test_chain_rule_needs_symmetric_Ash():
    assert c.dotE_chain_rule_residual(3, symmetric_symbols(2)) == 0
    assert c.dotE_chain_rule_residual(3, sp.Matrix([[1, 2], [0, 1]])) != 0


def test_psi_bound():
    assert c.check_psi_bound(CFG).status is Status.HOLDS
    assert c.is_zero(c.psi_remainder(3, symmetric_symbols(2)))
    assert not c.is_zero(c.psi_remainder(3, symmetric_symbols(2), factor=sp.Integer(1)))


def test_conv_integral_and_rank():
    assert c.check_conv_integral(CFG).status is Status.HOLDS
    assert c.rank_PT_Ash(4, sp.eye(3)) == 3
    assert c.rank_PT_Ash(4, sp.diag(1, 1, 0)) == 2       # a singular A_sh loses the rank


def test_integral_est_rejects_larger_alpha():
    assert c.check_integral_est(CFG).status is Status.HOLDS
    assert c.integral_est_holds(sp.Integer(1))[0]
    assert not c.integral_est_holds(sp.Integer(2))[0]    # alpha < 2 delta/c is not enough
