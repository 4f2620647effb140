"""Dimension statements for every n, from the shapes of the paper's objects of symbolic size.

The paper says where its unknowns live: x in R^n (cor:Massera_loc's W^{2,1}_loc([0, oo), R^n)), the reduced
state (z_0, v_0) in R^{2n-1} (eq:initialvalue). Those counts follow from the shapes the model fixes, not
from a count at each n: P is (n-1) x n (eq:reduced's z = P x), so x has as many components as P has
columns, z as many as P has rows, and v = x' as many as x. The shapes are read off sympy
``MatrixSymbol``s whose size is the symbol n (:data:`matrix_n.N`); a judged dimension d(n) is then

- ``holds`` for every n when d(n) - count(n) is identically 0 in n (strength ``proof``);
- refuted at an n0 past the integer roots of d(n) - count(n) (:func:`general_n.decide_against_reference`)
  when the model's own matrix there has another count (an exact counterexample);
- undetermined otherwise, with the reason (a finite agreement is no argument for every n).

The exact count of the model's P at each n of the range still runs, as a cross-check
(:func:`general_n.cross_check`: a disagreement is undetermined and names the n).

Paper: cor:Massera_loc, eq:initialvalue, eq:reduced, eqcrawl.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic.algebra import n_range, n_scope
from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference
from proofs_check.checks.symbolic.inequalities import constant_sign
from proofs_check.checks.symbolic.matrix_n import N
from proofs_check.checks.symbolic.witness_export import record_zero
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper.statement import SYMBOLS

#: the projection of eq:reduced as a matrix of symbolic size: z = P x
P_SYMBOLIC = sp.MatrixSymbol("P", N - 1, N)


def unknown_components(p: sp.MatrixBase | sp.MatrixSymbol) -> sp.Expr:
    """How many components x has (eqcrawl's unknown): P x is defined, so as many as P has columns."""
    return sp.sympify(p.shape[1])


def reduced_components(p: sp.MatrixBase | sp.MatrixSymbol) -> sp.Expr:
    """How many components the reduced state (z, v) has: z = P x has as many as P has rows, v = x' as many
    as x."""
    return sp.sympify(p.shape[0]) + unknown_components(p)


def decide_dimension(cfg: RunConfig, judged: sp.Expr, count: Callable[[sp.MatrixBase | sp.MatrixSymbol], sp.Expr],
                     what: str) -> Decision:
    """Is R^judged(n) the space of ``what`` for every n, where ``count(P)`` is its number of components
    from P's shape?  (See the module docstring.)

    Paper: cor:Massera_loc, eq:initialvalue.
    """
    judged = sp.sympify(judged).subs(SYMBOLS["n"], N)
    reference = count(P_SYMBOLIC)
    argument = (f"{what} has {sp.sstr(reference)} components, from the shapes: P is (n-1) x n for a symbolic n "
                f"(z = P x), so x has n")
    finite_scope = f"{n_scope(cfg)} (the shape of the model's P at each n)"

    def exact_at(n0: int) -> bool | None:
        # the sign of judged(n0) - count, exactly (Arb balls, an exact zero test); None when undecidable
        sign = constant_sign(judged.subs(N, n0) - count(projection_matrix(n0)))
        return None if sign is None else sign == 0

    general = decide_against_reference(judged, reference, N, reference_argument=argument, exact_at=exact_at,
                                       finite_scope=finite_scope)
    tested = list(n_range(cfg))
    failures = [n for n in tested if exact_at(n) is False]
    undecided = [n for n in tested if exact_at(n) is None]
    decision = cross_check(general, failures, not undecided, tested=tested)
    if decision.holds is True:
        record_zero(judged - reference, note=f"the judged dimension minus the count of {what} from P's shape "
                                              "((n-1) x n), identically 0 in n")
    if decision.holds is False:
        n0 = decision.counterexample.get("n")
        if isinstance(n0, int):
            true = count(projection_matrix(n0))
            judged_n0 = judged.subs(N, n0)
            phase = "; R^{2n} is the phase space of (x, x')" if constant_sign(judged_n0 - 2 * true) == 0 else ""
            return Decision(False, f"{what} has {true} components for n = {n0}, not {judged_n0}{phase} "
                            f"({decision.evidence})", decision.scope, decision.strength,
                            {**decision.counterexample, "judged": str(judged_n0), "components": int(true)})
    return decision
