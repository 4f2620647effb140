"""The symbolic-size and symbolic-index procedures of checks/symbolic/matrix_facts.py, each also on a
control where its conclusion is false."""

from __future__ import annotations

import sympy as sp

from proofs_check.checks.symbolic.matrix_facts import (
    N,
    matrix_zero,
    p_entry,
    paper_facts,
    polynomial_nonzero,
    pt_entry,
    row_at,
    row_at_boundary,
    row_of,
    shapes,
)

S = shapes()
v = sp.IndexedBase("v")
i = sp.Symbol("i", integer=True)


def test_the_internal_forces_vanish_on_the_rigid_motion_by_the_stated_fact_only() -> None:
    P, Ash, one = S["P"], S["A_sh"], S["1"]
    assert matrix_zero(P.T * Ash * P * one, paper_facts(S)) is True
    assert matrix_zero(one.T * P.T * Ash * P, paper_facts(S)) is True
    # without P 1 = 0 nothing is concluded; and a matrix that is not 0 is not called 0
    assert matrix_zero(P.T * Ash * P * one, [(sp.Transpose(Ash), Ash)]) is None
    assert matrix_zero(P.T * Ash * P * S["x"], paper_facts(S)) is None


def test_a_row_at_a_symbolic_index_and_its_boundaries() -> None:
    assert sp.expand(row_at(lambda r: row_of(p_entry, lambda c: v[c], r, N), lo=1, gap=1) - (v[i + 1] - v[i])) == 0
    interior = row_at(lambda r: row_of(pt_entry, lambda c: v[c], r, N - 1), lo=2, gap=1)
    assert sp.expand(interior - (v[i - 1] - v[i])) == 0
    first = row_at_boundary(lambda r: row_of(pt_entry, lambda c: v[c], r, N - 1), lambda n: 1, n_min=2)
    last = row_at_boundary(lambda r: row_of(pt_entry, lambda c: v[c], r, N - 1), lambda n: n, n_min=2)
    assert first == -v[1] and sp.expand(last - v[N - 1]) == 0
    # the generic formula is not the boundary one: a range that holds the boundary rows does not reduce
    assert row_at(lambda r: row_of(pt_entry, lambda c: v[c], r, N - 1), lo=1, gap=0) is None


def test_a_nonzero_polynomial_in_generic_functions_is_shown_nonzero_and_nothing_else_is() -> None:
    t, x, y = sp.symbols("t x y")
    L = sp.Function("L")(t)
    assert polynomial_nonzero(x * L + y)
    assert not polynomial_nonzero(x * L - L * x)                    # 0
    assert not polynomial_nonzero(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1)  # 0, not a polynomial
    assert not polynomial_nonzero(t * L)                            # t is inside L(t): not shown
    assert not polynomial_nonzero(sp.Derivative(L, t) + x)           # not shown (no conclusion, not 0)


def test_a_scalar_is_its_transpose_and_the_symmetry_facts_are_needed() -> None:
    P, Ash, x = S["P"], S["A_sh"], S["x"]
    xd = sp.MatrixSymbol("xdot", N, 1)
    A = P.T * Ash * P
    rate = xd.T * A * x + x.T * A * xd - 2 * xd.T * A * x      # d/dt <A x, x> - 2 <A x, x'>
    assert matrix_zero(rate, paper_facts(S), scalar_transposes=True) is True
    assert matrix_zero(rate, paper_facts(S)) is None                        # x^T A x' is not x'^T A x as matrices
    no_symmetry = [f for f in paper_facts(S) if f[0] != sp.Transpose(Ash)]
    assert matrix_zero(rate, no_symmetry, scalar_transposes=True) is None   # A_sh^T = A_sh is used


def test_a_row_that_depends_on_n_is_returned_in_n() -> None:
    # row i of (0, ..., 0, 1) v (the last entry) for every 1 <= i <= n: v_n, whatever i
    row = row_at(lambda r: row_of(lambda a, c: sp.KroneckerDelta(c, N), lambda c: v[c], r, N), lo=1, gap=0)
    assert row is not None and sp.expand(row - v[N]) == 0 and not row.free_symbols & {sp.Symbol("a"), sp.Symbol("b")}
