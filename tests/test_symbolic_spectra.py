"""Tests of the spectral checks of proofs_check.checks.symbolic.s7_stiff (stmt:eig-PPT, stmt:lambda-min-B)."""

import pytest
import sympy as sp

from proofs_check.checks.symbolic.s7_stiff import (
    check_B_symmetry,
    check_eig_PPT,
    check_lambda_min_B,
    eig_formula_holds,
    general_n_eigen,
    lambda_bound_holds,
    quadratic_form_counterexample,
    true_eig,
)
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status

CFG = RunConfig(n_max=6)


def _part(claim_id: str, name: str, which: str = "printed") -> sp.Expr:
    """A part of the registry's statement, as printed or as corrected."""
    j = Judged(statement(claim_id))
    return j.printed(name) if which == "printed" else j.corrected(name)


def printed_eig(j, n):
    return _part("stmt:eig-PPT", "eigenvalue").subs({SYMBOLS["j"]: j, SYMBOLS["n"]: n})


@pytest.mark.parametrize("n", range(2, 9))
def test_true_formula_is_the_spectrum(n):
    assert eig_formula_holds(true_eig, n)


@pytest.mark.parametrize("n", range(2, 9))
def test_printed_formula_is_rejected(n):
    assert not eig_formula_holds(printed_eig, n)


def test_altered_formulas_rejected():
    # a wrong constant, and the right values with one repeated (multiplicity must match)
    assert not eig_formula_holds(lambda j, n: 2 - sp.cos(j * sp.pi / n), 5)
    assert not eig_formula_holds(lambda j, n: 2 - 2 * sp.cos(sp.pi / n), 5)


def test_general_n_eigenvectors():
    ok, _ = general_n_eigen(lambda j, n: j * sp.pi / n)
    bad, last = general_n_eigen(lambda j, n: j * sp.pi / (n - 1))
    assert ok and not bad and "sin" in last


def test_check_eig_PPT_misprint():
    v = check_eig_PPT(CFG, Judged(statement("stmt:eig-PPT")))
    assert v.status is Status.MISPRINT
    assert "n - 1" in v.printed or "n-1" in v.printed.replace(" ", "")


def test_lambda_bound():
    printed, corrected = _part("stmt:lambda-min-B", "lower_bound"), _part("stmt:lambda-min-B", "lower_bound", "corrected")
    assert not lambda_bound_holds(printed, 4)
    assert lambda_bound_holds(corrected, 4)
    # an inflated bound (factor 2) is rejected, also for a non-scalar A_sh
    assert not lambda_bound_holds(2 * corrected, 4)
    A = sp.Matrix([[3, 1, 0], [1, 2, 0], [0, 0, 5]])
    assert lambda_bound_holds(corrected, 4, A, sp.Integer(2))
    assert not lambda_bound_holds(10 * corrected, 4, A, sp.Integer(2))


def test_lambda_min_B_gap_and_counterexample():
    Ash, z, q, lam = quadratic_form_counterexample()
    assert all(e > 0 for e in Ash.eigenvals()) and q < 0 and lam > 0
    assert check_B_symmetry(CFG).status is Status.GAP
    v = check_lambda_min_B(CFG, Judged(statement("stmt:lambda-min-B")))
    assert v.status is Status.MISPRINT
    assert v.corrected
