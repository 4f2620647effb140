"""Tests of proofs_check.checks.symbolic.viscous."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic import viscous as vs
from proofs_check.checks.symbolic.structure import symmetric_symbols

CFG = RunConfig()


def test_linear_and_liouville():
    assert vs.check_linear(CFG).status is Status.HOLDS
    assert vs.check_liouville(CFG).status is Status.HOLDS
    mu = vs.viscous_coefficients(3)
    m = vs.masses(3)
    assert sp.expand(vs.liouville_trace(3) - sum(mu[i] / m[i] for i in range(3))) != 0   # wrong sign rejected


def test_baric_decomp():
    assert vs.check_baric_decomp(CFG).status is Status.HOLDS
    wrong = lambda m, M=vs.MTOT: vs.Q_matrix(m, M) + sp.Matrix(len(m), len(m) - 1, lambda i, h: 1 if i == h == 0 else 0)
    assert not vs.baric_decomp_holds(4, wrong)


def test_1card():
    assert vs.check_1card(CFG).status is Status.HOLDS
    assert vs.one_card_residual(3, symmetric_symbols(2)) == 0


def test_linearsol():
    assert vs.check_linearsol(CFG).status is Status.HOLDS
    s = sp.Symbol("s", real=True)
    wrong = lambda r, b, u0: sp.exp(+sp.Integral(r(s), (s, 0, vs.T))) * u0   # flipped exponent, no forcing
    assert vs.linearsol_residual(wrong) != 0


def test_r_bound_misprint():
    v = vs.check_r_bound(CFG)
    assert v.status is Status.MISPRINT
    assert vs.r_bound_counterexample(strict=True)[0] is False
    assert vs.r_bound_counterexample(strict=False)[0] is True


def test_incomp():
    assert vs.check_incomp(CFG).status is Status.HOLDS


def test_example_sign_misprint_and_symmetries():
    assert vs.check_example(CFG).status is Status.MISPRINT
    assert vs.check_ex_linear_half_period(CFG).status is Status.HOLDS
    der = vs.example_derived()
    swap = sp.Matrix([[0, 1], [1, 0]])
    assert vs.maps_solutions(der, der, swap, sp.Rational(1, 2))
    assert not vs.maps_solutions(der, der, swap, sp.Rational(1, 4))       # a wrong shift is rejected
    assert not vs.maps_solutions(der, der, -swap, sp.Rational(1, 2))      # the reflection is not a symmetry
