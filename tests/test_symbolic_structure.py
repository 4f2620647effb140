"""Tests of proofs_check.checks.symbolic.structure: each check holds on the paper's statement and rejects
a deliberately altered one."""

import pytest
import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero, ones, paper_A, paper_l, phi, symmetric_symbols
from proofs_check.checks.symbolic.s2_model import (
    check_2n_system,
    check_aenergy,
    check_example_kI,
    check_norm_M,
    example_kI_holds,
    general_n_gradient,
    generic_row_gradient,
    gradient_matches,
    norm_axioms_counterexample,
    printed_example_A,
    printed_example_l,
    quadratic_form,
    root_norm,
    two_n_system_residual,
    weighted_lagrange_identity,
)
from proofs_check.checks.symbolic.s3_relative import (
    check_reconstruction,
    check_reduced,
    check_symmetryaction,
    reconstruction_residuals,
    symmetry_residual,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import Judged, statement
from proofs_check.results import Status
from proofs_check.symbols import T

CFG = RunConfig()


def test_aenergy_holds():
    assert check_aenergy(CFG).status is Status.HOLDS


@pytest.mark.parametrize("n", [2, 3, 5])
def test_gradient_rejects_altered_A_and_l(n):
    assert gradient_matches(n, paper_A, paper_l)
    assert not gradient_matches(n, lambda A: paper_A(A) + sp.eye(n), paper_l)
    assert not gradient_matches(n, paper_A, lambda A, L: -paper_l(A, L))


def test_general_n_gradient():
    assert general_n_gradient()


def test_example_kI_holds_and_rejects_altered():
    assert check_example_kI(CFG).status is Status.HOLDS
    assert all(r == 0 for r in (generic_row_gradient(b) for b in ("interior", "first", "last")))

    def wrong_A(n, k):          # boundary diagonal 2 instead of 1
        A = printed_example_A(n, k)
        A[0, 0] = 2 * k
        return A

    def wrong_l(n, k, L):       # sign of the last entry flipped
        l = printed_example_l(n, k, L)
        l[n - 1] = -l[n - 1]
        return l

    assert not example_kI_holds(4, A_fn=wrong_A)
    assert not example_kI_holds(4, l_fn=wrong_l)


def test_2n_system_holds_and_rejects_sign():
    assert check_2n_system(CFG).status is Status.HOLDS

    def wrong_phi(x, v, m, Ash, L):
        out = phi(x, v, m, Ash, L)
        n = len(x)
        Minv = sp.diag(*[1 / mi for mi in m])
        return sp.Matrix.vstack(out[:n, 0], out[n:, 0] + 2 * Minv * paper_l(Ash, L))   # load l -> 3 l

    assert not is_zero(two_n_system_residual(3, wrong_phi))


def test_symmetry_and_reduced_hold():
    assert check_symmetryaction(CFG).status is Status.HOLDS
    assert check_reduced(CFG).status is Status.HOLDS


def test_symmetry_rejects_non_invariant_field():
    def pinned(x, v, m, Ash, L):          # an extra anchoring force -x breaks translation invariance
        out = phi(x, v, m, Ash, L)
        n = len(x)
        return sp.Matrix.vstack(out[:n, 0], out[n:, 0] - x)

    assert not is_zero(symmetry_residual(3, symmetric_symbols(2), pinned))


def test_reconstruction_holds_and_rejects_wrong_induction():
    assert check_reconstruction(CFG).status is Status.HOLDS

    def wrong(z, v):                     # x_i = x_{i-1} - z_{i-1}: wrong sign of the link
        s = sp.Symbol("s", real=True)
        xs = [sp.Integral(v[0].subs(T, s), (s, 0, T))]
        for i in range(1, len(v)):
            xs.append(xs[-1] - z[i - 1])
        return sp.Matrix(xs)

    r1, r2 = reconstruction_residuals(3, build=wrong)
    assert not (is_zero(r1) and is_zero(r2))


def test_norm_M_misprint():
    v = check_norm_M(CFG, Judged(statement("stmt:norm-M")))
    assert v.status is Status.MISPRINT
    assert v.corrected and "sqrt" in v.corrected
    assert norm_axioms_counterexample(quadratic_form)
    assert norm_axioms_counterexample(root_norm) == ""
    assert weighted_lagrange_identity(4)


def test_projection_matrix_kernel():
    P = projection_matrix(5)
    assert P * ones(5) == sp.zeros(4, 1)
