"""Tests of proofs_check.checks.symbolic.contraction."""

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero, symmetric_symbols
from proofs_check.checks.symbolic.s4_massera import (
    check_conv_integral,
    check_dotE,
    check_integral_est,
    check_psi_bound,
    deriv1_residual,
    dotE_chain_rule_residual,
    dotE_residual,
    integral_est_holds,
    psi_remainder,
    rank_PT_Ash,
)
from proofs_check.config import RunConfig
from proofs_check.results import Status

CFG = RunConfig()


def test_dotE_holds():
    assert check_dotE(CFG).status is Status.HOLDS


def test_dotE_rejects_wrong_sign():
    A = symmetric_symbols(2)
    assert is_zero(dotE_residual(3, A))
    assert not is_zero(dotE_residual(3, A, dissipation_sign=+1))
    assert is_zero(deriv1_residual(3, A))


def test_chain_rule_needs_symmetric_Ash():
    assert dotE_chain_rule_residual(3, symmetric_symbols(2)) == 0
    assert dotE_chain_rule_residual(3, sp.Matrix([[1, 2], [0, 1]])) != 0


def test_psi_bound():
    assert check_psi_bound(CFG).status is Status.HOLDS
    assert is_zero(psi_remainder(3, symmetric_symbols(2)))
    assert not is_zero(psi_remainder(3, symmetric_symbols(2), factor=sp.Integer(1)))


def test_conv_integral_and_rank():
    assert check_conv_integral(CFG).status is Status.HOLDS
    assert rank_PT_Ash(4, sp.eye(3)) == 3
    assert rank_PT_Ash(4, sp.diag(1, 1, 0)) == 2       # a singular A_sh loses the rank


def test_integral_est_rejects_larger_alpha():
    assert check_integral_est(CFG).status is Status.HOLDS
    assert integral_est_holds(sp.Integer(1))[0]
    assert not integral_est_holds(sp.Integer(2))[0]    # alpha < 2 delta/c is not enough
