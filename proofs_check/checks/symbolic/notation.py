"""Statements whose formulas are right but whose symbols or references do not fit their own statement.

Each check compares the free symbols of what a statement concludes with the symbols its hypotheses
introduce (sympy expressions built from the printed text), or the dimension it prints with the one the
model has; a conclusion about symbols the statement never introduced cannot be what was meant.

Paper: cor:contrazione_lip, cor:Massera_loc.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import projection_matrix
from proofs_check.results import Status

t = sp.Symbol("t", real=True)


def _solution_symbols(*names: str) -> dict[str, sp.Function]:
    return {name: sp.Function(name) for name in names}


def foreign_symbols(concluded: list[sp.Expr], introduced: set[sp.Function]) -> set[str]:
    """Names of the functions in ``concluded`` that the statement did not introduce."""
    used = set()
    for expr in concluded:
        used |= {type(f) for f in expr.atoms(sp.Function) if isinstance(f, sp.core.function.AppliedUndef)}
    return {str(f) for f in used - introduced}


def check_contrazione_lip_refs(cfg: RunConfig) -> Verdict:
    """cor:contrazione_lip concludes eq:conv_shape-eq:conv_vel, which are about x* and xi of def:asympt_gait.

    The corollary introduces two solutions (z, v) and (xi, w) of eq:reduced; eq:conv_shape and
    eq:conv_vel state P(x* - xi) -> 0 and x*' - xi' -> 0 for a relative-periodic x* of eqcrawl,
    which the corollary never mentions. The conclusion meant is th:contrazione's eq:convform-eq:convelo
    for the two solutions: z - xi -> 0 and v - w -> 0 (the numeric check of this claim verifies that).

    Paper: cor:contrazione_lip, eq:conv_shape, eq:conv_vel, eq:convform, eq:convelo.
    """
    s = _solution_symbols("z", "v", "xi", "w", "x^*")
    introduced = {s["z"], s["v"], s["xi"], s["w"]}
    P = sp.Symbol("P")
    printed = [P * (s["x^*"](t) - s["xi"](t)), sp.Derivative(s["x^*"](t), t) - sp.Derivative(s["xi"](t), t)]
    corrected = [s["z"](t) - s["xi"](t), s["v"](t) - s["w"](t)]
    bad = foreign_symbols(printed, introduced)
    good = foreign_symbols(corrected, introduced)
    status = Status.MISPRINT if bad and not good else Status.HOLDS
    lim = lambda e: sp.Eq(sp.Limit(e, t, sp.oo), 0)  # noqa: E731
    return Verdict(status, "the symbols of the corollary's statement",
                   f"the printed conclusion speaks of {sorted(bad)}, which the corollary does not introduce; "
                   f"the two solutions it introduces are (z, v) and (xi, w)",
                   printed=r",\ ".join(sp.latex(lim(e)) for e in printed),
                   corrected=r",\ ".join(sp.latex(lim(e)) for e in corrected),
                   consequences="a wrong cross-reference only: the corrected conclusion is th:contrazione's "
                                "eq:convform-eq:convelo, which the corollary's proof establishes and which "
                                "th:attractor_viscous uses; nothing downstream changes.")


def check_massera_loc_space(cfg: RunConfig) -> Verdict:
    """cor:Massera_loc writes x° in W^{2,1}_loc([0, oo), R^{2n}); a solution of eqcrawl takes values in R^n.

    Paper: cor:Massera_loc, eqcrawl.
    """
    n = sp.Symbol("n", positive=True, integer=True)
    dims = {k: projection_matrix(k).shape[1] for k in range(2, max(cfg.n_max, 12) + 1)}  # x has n components
    ok = all(d == k for k, d in dims.items())
    printed_dim, true_dim = 2 * n, n
    status = Status.MISPRINT if ok and sp.simplify(printed_dim - true_dim) != 0 else Status.HOLDS
    return Verdict(status, f"n = 2..{max(cfg.n_max, 12)} (P x needs x in R^n) and symbolic n",
                   "x° solves eqcrawl, whose unknown x = (x_1, ..., x_n) has n components (P is (n-1) x n), "
                   "so x° lies in W^{2,1}_loc([0, oo), R^n); R^{2n} is the phase space of (x, x')",
                   printed=sp.latex(sp.Symbol(r"x^\circ \in W^{2,1}_{loc}([0,+\infty), \mathbb{R}^{2n})")),
                   corrected=sp.latex(sp.Symbol(r"x^\circ \in W^{2,1}_{loc}([0,+\infty), \mathbb{R}^{n})")),
                   consequences="notation only; the corollary and its proof are unaffected.")
