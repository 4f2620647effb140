"""Tests of proofs_check.checks.symbolic.structure: each check holds on the paper's statement and rejects
a deliberately altered one."""

import sympy as sp
import pytest

from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.results import Status
from proofs_check.checks.symbolic import structure as st

CFG = RunConfig()


def test_aenergy_holds():
    assert st.check_aenergy(CFG).status is Status.HOLDS


@pytest.mark.parametrize("n", [2, 3, 5])
def test_gradient_rejects_altered_A_and_l(n):
    assert st.gradient_matches(n, st.paper_A, st.paper_l)
    assert not st.gradient_matches(n, lambda A: st.paper_A(A) + sp.eye(n), st.paper_l)
    assert not st.gradient_matches(n, st.paper_A, lambda A, L: -st.paper_l(A, L))


def test_general_n_gradient():
    assert st.general_n_gradient()


def test_example_kI_holds_and_rejects_altered():
    assert st.check_example_kI(CFG).status is Status.HOLDS
    assert all(r == 0 for r in (st.generic_row_gradient(b) for b in ("interior", "first", "last")))

    def wrong_A(n, k):          # boundary diagonal 2 instead of 1
        A = st.printed_example_A(n, k)
        A[0, 0] = 2 * k
        return A

    def wrong_l(n, k, L):       # sign of the last entry flipped
        l = st.printed_example_l(n, k, L)
        l[n - 1] = -l[n - 1]
        return l

    assert not st.example_kI_holds(4, A_fn=wrong_A)
    assert not st.example_kI_holds(4, l_fn=wrong_l)


def test_2n_system_holds_and_rejects_sign():
    assert st.check_2n_system(CFG).status is Status.HOLDS

    def wrong_phi(x, v, m, Ash, L):
        out = st.phi(x, v, m, Ash, L)
        n = len(x)
        Minv = sp.diag(*[1 / mi for mi in m])
        return sp.Matrix.vstack(out[:n, 0], out[n:, 0] + 2 * Minv * st.paper_l(Ash, L))   # load l -> 3 l

    assert not st.is_zero(st.two_n_system_residual(3, wrong_phi))


def test_symmetry_and_reduced_hold():
    assert st.check_symmetryaction(CFG).status is Status.HOLDS
    assert st.check_reduced(CFG).status is Status.HOLDS


def test_symmetry_rejects_non_invariant_field():
    def pinned(x, v, m, Ash, L):          # an extra anchoring force -x breaks translation invariance
        out = st.phi(x, v, m, Ash, L)
        n = len(x)
        return sp.Matrix.vstack(out[:n, 0], out[n:, 0] - x)

    assert not st.is_zero(st.symmetry_residual(3, st.symmetric_symbols(2), pinned))


def test_reconstruction_holds_and_rejects_wrong_induction():
    assert st.check_reconstruction(CFG).status is Status.HOLDS

    def wrong(z, v):                     # x_i = x_{i-1} - z_{i-1}: wrong sign of the link
        s = sp.Symbol("s", real=True)
        xs = [sp.Integral(v[0].subs(st.T, s), (s, 0, st.T))]
        for i in range(1, len(v)):
            xs.append(xs[-1] - z[i - 1])
        return sp.Matrix(xs)

    r1, r2 = st.reconstruction_residuals(3, build=wrong)
    assert not (st.is_zero(r1) and st.is_zero(r2))


def test_norm_M_misprint():
    v = st.check_norm_M(CFG)
    assert v.status is Status.MISPRINT
    assert v.corrected and "sqrt" in v.corrected
    assert st.norm_axioms_counterexample(st.quadratic_form)
    assert st.norm_axioms_counterexample(st.root_norm) == ""
    assert st.weighted_lagrange_identity(4)


def test_projection_matrix_kernel():
    P = projection_matrix(5)
    assert P * st.ones(5) == sp.zeros(4, 1)
