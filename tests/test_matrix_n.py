"""The dimension-free matrix procedures (proofs_check.checks.symbolic.matrix_n): identities of matrices of
symbolic size n proved from the stated facts, and refused when a fact is missing or a coefficient agrees with
the truth for small n only."""

from __future__ import annotations

import pytest
import sympy as sp

from proofs_check.checks.symbolic.general_n import identically_zero_in_n
from proofs_check.checks.symbolic.matrix_n import (
    NO_FACTS,
    Facts,
    N,
    ddt,
    diagonal_product_row,
    injective_by_induction,
    is_diagonal_inverse,
    is_zero_given,
    normal_form,
    positive_square_coefficient,
    quadratic_form_summand,
    term_bound,
    transpose_rows,
)

n = N
M, Ash, P = sp.MatrixSymbol("M", n, n), sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("P", n - 1, n)
v, w, vd, wd, one = (sp.MatrixSymbol(s, n, 1) for s in ("v", "w", "vd", "wd", "1"))
z, zeta = sp.MatrixSymbol("z", n - 1, 1), sp.MatrixSymbol("zeta", n - 1, 1)
FACTS = Facts((M, Ash), ((P, one),))
RATES = {v: vd, w: wd, z: P * v, zeta: P * w}


def product(last: int) -> sp.Expr:
    """(n-2)(n-3)...(n-last): zero for n = 2..last, nonzero after."""
    return sp.Mul(*(n - k for k in range(2, last + 1)))


def energy_rate_residual(c: sp.Expr = sp.Integer(1)) -> sp.MatrixExpr:
    """d/dt E - (<M(v'-w'), v-w> + c <A_sh(z-zeta), z'-zeta'>), E = 1/2|v-w|_M^2 + 1/2|z-zeta|_A^2."""
    dv, dz = v - w, z - zeta
    E = sp.Rational(1, 2) * dv.T * M * dv + sp.Rational(1, 2) * dz.T * Ash * dz
    return ddt(E, RATES) - (M * (vd - wd)).T * dv - c * (Ash * dz).T * (P * v - P * w)


def test_the_energy_rate_is_proved_for_every_n_from_the_symmetries() -> None:
    assert is_zero_given(energy_rate_residual(), FACTS)


def test_without_the_symmetry_facts_the_energy_rate_is_not_shown() -> None:
    assert not is_zero_given(energy_rate_residual(), NO_FACTS)
    assert not is_zero_given(energy_rate_residual(), Facts((M,)))     # A_sh^T = A_sh is needed too


@pytest.mark.parametrize("c", [1 + product(12), 1 + product(50), 1 + product(12) ** 2 / n],
                         ids=["(n-2)..(n-12)", "(n-2)..(n-50)", "squared over n"])
def test_a_coefficient_true_for_small_n_only_leaves_a_nonzero_coefficient(c: sp.Expr) -> None:
    form = normal_form(energy_rate_residual(c), FACTS)
    assert form, "a wrong coefficient must survive the normal form"
    assert any(identically_zero_in_n(coef, n) is False for coef in form.values())


def test_P_one_is_zero_only_as_a_stated_fact() -> None:
    force = P.T * Ash * P * one            # A 1 = P^T A_sh (P 1)
    assert is_zero_given(force, FACTS)
    assert is_zero_given(one.T * P.T * Ash * z, FACTS)      # the transposed fact 1^T P^T = 0
    assert not is_zero_given(force, Facts((M, Ash)))
    assert not is_zero_given(P.T * Ash * P * v, FACTS)    # v is not 1


def test_a_scalar_is_its_own_transpose_but_a_vector_is_not() -> None:
    assert is_zero_given(v.T * M * w - w.T * M * v, FACTS)
    assert not is_zero_given(v.T * M * w - w.T * M * v, NO_FACTS)     # M^T = M is used
    assert is_zero_given(v.T * Ash.shape[0] * w - w.T * v * Ash.shape[0], NO_FACTS)
    assert not is_zero_given(M * v - M.T * v, NO_FACTS)
    assert is_zero_given(M * v - M.T * v, FACTS)


def test_ddt_is_the_leibniz_rule_and_refuses_what_it_cannot_differentiate() -> None:
    assert is_zero_given(ddt(v.T * M * v, RATES) - vd.T * M * v - v.T * M * vd, NO_FACTS)
    assert not is_zero_given(ddt(v.T * M * v, RATES) - 2 * vd.T * M * v, NO_FACTS)   # M^T = M not stated
    assert is_zero_given(ddt(M * w + Ash * z, RATES) - M * wd - Ash * P * v, NO_FACTS)
    with pytest.raises(ValueError, match="inverse"):
        ddt(sp.MatrixSymbol("X", n, n).I, {sp.MatrixSymbol("X", n, n): M})


def test_the_normal_form_refuses_to_expand_without_bound() -> None:
    assert normal_form((v + w).T * M * (v - w), FACTS) is not None
    huge = v + w
    for _ in range(9):
        huge = M * huge + huge           # 2^10 terms before sympy collects them
    assert term_bound(huge) == 2 ** 10
    assert normal_form(huge, FACTS) is None


def test_diagonal_rows_and_the_inverse_of_a_diagonal_matrix() -> None:
    i, j = sp.symbols("i j", integer=True, positive=True)
    d, y = sp.IndexedBase("d"), sp.IndexedBase("y")
    assert diagonal_product_row(d, y, i) == d[i] * y[i]
    m = sp.IndexedBase("m", positive=True)
    k = sp.Dummy("k", integer=True, positive=True)
    assert is_diagonal_inverse(m, sp.Lambda(k, 1 / m[k]), i, j)
    for wrong in (1 / m[k] ** 2, (1 + product(12)) / m[k], 1 / m[k] + product(12)):
        assert not is_diagonal_inverse(m, sp.Lambda(k, wrong), i, j), wrong


def test_a_diagonal_quadratic_form_is_a_sum_of_positive_squares_for_every_n() -> None:
    k, j = sp.symbols("k j", integer=True, positive=True)
    m, x = sp.IndexedBase("m", positive=True), sp.IndexedBase("x", real=True)
    s = quadratic_form_summand(sp.Lambda((k, j), sp.KroneckerDelta(k, j) * m[k]), x, k)
    assert s == m[k] * x[k] ** 2
    assert positive_square_coefficient(s, x[k]) == m[k]
    assert positive_square_coefficient(-s, x[k]) is None
    assert positive_square_coefficient(s * (1 - product(12)), x[k]) is None      # negative from n = 13 on
    assert positive_square_coefficient(s + x[k], x[k]) is None
    # a dense matrix is not summed (no delta factor): not a diagonal form
    assert quadratic_form_summand(sp.Lambda((k, j), sp.KroneckerDelta(k, j) * m[k] + product(12)), x, k) is None


def test_the_transpose_of_the_difference_matrix_is_injective_for_every_n() -> None:
    i, j = sp.symbols("i j", integer=True, positive=True)
    y = sp.IndexedBase("y")
    rows = transpose_rows(sp.Lambda((i, j), sp.KroneckerDelta(j, i + 1) - sp.KroneckerDelta(j, i)), y)
    assert rows is not None
    k = rows["k"]
    assert rows["first"] == -y[1] and sp.expand(rows["interior"] - (y[k - 1] - y[k])) == 0
    assert injective_by_induction(rows, y)


@pytest.mark.parametrize("entry", [
    lambda i, j: sp.KroneckerDelta(j, i + 1),                                    # row 1 of W^T y is 0
    lambda i, j: sp.KroneckerDelta(j, i + 1) - product(12) * sp.KroneckerDelta(j, i),   # singular for n <= 12
    lambda i, j: sp.KroneckerDelta(j, i + 1) * (1 - product(12)) - product(12) * sp.KroneckerDelta(j, i),
    lambda i, j: (sp.KroneckerDelta(j, i + 1) - sp.KroneckerDelta(j, i)) * (1 - sp.KroneckerDelta(i, 1)),
], ids=["shift", "diag*(n-2)..(n-12)", "both", "first row dropped"])
def test_a_transpose_not_injective_for_some_n_is_not_shown_injective(entry) -> None:
    i, j = sp.symbols("i j", integer=True, positive=True)
    y = sp.IndexedBase("y")
    rows = transpose_rows(sp.Lambda((i, j), entry(i, j)), y)
    assert rows is None or not injective_by_induction(rows, y)
