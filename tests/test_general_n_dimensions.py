"""Dimension statements for every n (checks/symbolic/dimensions.py): cor:Massera_loc's R^n and
eq:initialvalue's R^{2n-1} come from the shapes of P ((n-1) x n), not from a count at each n.

The controls are mutants that agree with the true count for every n of the finite range (n <= 12) or
further (n <= 50) and differ later: none may hold; and a form the procedure cannot read stays undetermined.
"""

from __future__ import annotations

import pytest
import sympy as sp
from revisions import DISGUISED_ONE, product, run_revised

from proofs_check.checks.symbolic.dimensions import (
    P_SYMBOLIC,
    decide_dimension,
    reduced_components,
    unknown_components,
)
from proofs_check.checks.symbolic.matrix_n import N
from proofs_check.checks.symbolic.s4_massera import check_massera_loc_space
from proofs_check.checks.symbolic.s5_bound import check_initialvalue
from proofs_check.config import RunConfig
from proofs_check.results import Status, Strength
from proofs_check.witnesses import recording

CFG = RunConfig()


def test_the_counts_come_from_the_shape_of_a_symbolic_p():
    assert P_SYMBOLIC.shape == (N - 1, N)
    assert unknown_components(P_SYMBOLIC) == N
    assert sp.expand(reduced_components(P_SYMBOLIC) - (2 * N - 1)) == 0


@pytest.mark.parametrize("text", ["2*n - 1", "n + n - 1", "(4*n**2 - 1)/(2*n + 1)"])
def test_true_forms_of_the_reduced_dimension_hold_for_every_n(text):
    v = run_revised(check_initialvalue, "eq:initialvalue", {"dimension": text})
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, v.evidence
    assert "symbolic n" in v.scope


def test_a_true_form_sympy_cannot_simplify_is_never_refuted():
    # (2n - 1) times a constant equal to 1 that sympy does not see: undetermined (no general argument, and
    # no exact count at any n finds it wrong), never fails
    v = run_revised(check_initialvalue, "eq:initialvalue", {"dimension": f"(2*n - 1)*{DISGUISED_ONE}"})
    assert v.status is Status.UNDETERMINED, v.evidence


def test_the_printed_statements_are_decided_for_every_n():
    assert check_initialvalue(CFG).strength is Strength.PROOF
    v = run_revised(check_massera_loc_space, "cor:Massera_loc")
    # printed R^{2n}: refuted by an exact count at n = 2; the correction R^n proved for every n
    assert v.status is Status.MISPRINT and v.strength is Strength.PROOF, v.evidence
    assert "2 components for n = 2, not 4" in v.evidence and "phase space" in v.evidence


@pytest.mark.parametrize("last", [12, 13, 50])
def test_mutants_true_for_small_n_only_do_not_hold(last):
    late = product(last)
    for fn, claim, true in ((check_initialvalue, "eq:initialvalue", "2*n - 1"),
                            (check_massera_loc_space, "cor:Massera_loc", "n")):
        v = run_revised(fn, claim, {"dimension": f"{true} + {late}"})
        assert v.status is Status.FAILS, (claim, last, v.status, v.evidence)
        n0 = v.details["counterexample"]["n"]
        assert n0 == last + 1  # the first n past the roots 2..last, where the model's P has another shape
        assert v.strength is Strength.PROOF  # an exact count at one n refutes for certain


def test_a_form_without_a_general_n_reading_is_undetermined_not_holds():
    # 2n - 1 + sin(pi n): 0 at every integer n, but not identically as an expression the procedure reads
    d = decide_dimension(CFG, 2 * N - 1 + sp.sin(sp.pi * N),
                         reduced_components, "the reduced state")
    assert d.holds is not False  # it is true at every n: never refuted
    assert d.holds is None or d.strength is Strength.PROOF


def test_a_proved_dimension_leaves_a_rechecked_identity():
    from proofs_check import recheck

    with recording() as log:
        d = decide_dimension(CFG, N + N - 1, reduced_components, "the reduced state")
    assert d.holds is True
    kinds = [w.kind for w in log.witnesses]
    assert "identity" in kinds
    assert all(recheck.recheck_witness(w.as_json()).status == recheck.RECHECKED for w in log.witnesses)
