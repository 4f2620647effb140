"""Tests of proofs_check.checks.symbolic.s6_viscous."""

import sympy as sp

from proofs_check.checks.symbolic.algebra import masses, symmetric_symbols
from proofs_check.checks.symbolic.s6_viscous import (
    MTOT,
    Q_matrix,
    baric_decomp_holds,
    check_1card,
    check_baric_decomp,
    check_ex_linear_half_period,
    check_example,
    check_incomp,
    check_linear,
    check_linearsol,
    check_liouville,
    check_r_bound,
    example_derived,
    linearsol_residual,
    liouville_trace,
    maps_solutions,
    one_card_residual,
    r_bound_counterexample,
    viscous_coefficients,
)
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, statement
from proofs_check.results import Status
from proofs_check.symbols import T

CFG = RunConfig()


def test_linear_and_liouville():
    assert check_linear(CFG).status is Status.HOLDS
    assert check_liouville(CFG).status is Status.HOLDS
    mu = viscous_coefficients(3)
    m = masses(3)
    assert sp.expand(liouville_trace(3) - sum(mu[i] / m[i] for i in range(3))) != 0   # wrong sign rejected


def test_baric_decomp():
    assert check_baric_decomp(CFG).status is Status.HOLDS
    wrong = lambda m, M=MTOT: Q_matrix(m, M) + sp.Matrix(len(m), len(m) - 1, lambda i, h: 1 if i == h == 0 else 0)
    assert not baric_decomp_holds(4, wrong)


def test_1card():
    assert check_1card(CFG).status is Status.HOLDS
    assert one_card_residual(3, symmetric_symbols(2)) == 0


def test_linearsol():
    assert check_linearsol(CFG).status is Status.HOLDS
    s = sp.Symbol("s", real=True)
    wrong = lambda r, b, u0: sp.exp(+sp.Integral(r(s), (s, 0, T))) * u0   # flipped exponent, no forcing
    assert linearsol_residual(wrong) != 0


def test_r_bound_misprint():
    v = check_r_bound(CFG, Judged(statement("stmt:r-bound")))
    assert v.status is Status.MISPRINT
    assert r_bound_counterexample(strict=True)[0] is False
    assert r_bound_counterexample(strict=False)[0] is True


def test_incomp():
    assert check_incomp(CFG).status is Status.HOLDS


def test_example_sign_misprint_and_symmetries():
    assert check_example(CFG, Judged(statement("eq:example"))).status is Status.MISPRINT
    assert check_ex_linear_half_period(CFG).status is Status.HOLDS
    der = example_derived()
    swap = sp.Matrix([[0, 1], [1, 0]])
    assert maps_solutions(der, der, swap, sp.Rational(1, 2))
    assert not maps_solutions(der, der, swap, sp.Rational(1, 4))       # a wrong shift is rejected
    assert not maps_solutions(der, der, -swap, sp.Rational(1, 2))      # the reflection is not a symmetry
