"""The shape equation of Section 7: eq:z_second_order, z'' = Psi(t, x') - B (z - L(t)), checked row by row.

Also the symbols of the section's computations (mu, m, k, C_f, delta, lambda, c_1) and the common
friction law f(t, u) of hyp:stiffbody as an undefined function, which the other parts share.

Paper: eq:z_second_order, hyp:stiffbody.
"""

from __future__ import annotations

import random

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    functions_of_t,
    latex_eq,
    n_range,
    n_scope,
    paper_A,
    paper_l,
    spd_integer_matrix,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.inequalities import zero_or_term
from proofs_check.checks.symbolic.matrix_facts import (
    N,
    decide_rows,
    matrix_zero,
    p_entry,
    paper_facts,
    polynomial_nonzero,
    row_at,
    row_of,
    shapes,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Strength, Verdict
from proofs_check.symbols import T

MU, MBAR, K, CF, DELTA, LAM, C1 = sp.symbols("mu m k C_f delta lambda c_1", positive=True)


#: fully symbolic symmetric A_sh up to this n in eq:z_second_order (linear in A_sh; beyond, seeded integers)
SYMBOLIC_ASH_MAX_N = 6


def f_of(u: sp.Expr) -> sp.Expr:
    """The common friction law f(t, u) as an undefined function (hyp:stiffbody)."""
    return sp.Function("f", real=True)(T, u)


# ---------------------------------------------------------------------- eq:z_second_order
def z_second_order_rows(n: int, Ash: sp.Matrix) -> tuple[sp.Matrix, list[dict]]:
    """P x'' with x'' from eqcrawl (equal masses m, equal laws f), and per row i the values of f_i, f_next
    and PPA_i = (P P^T A_sh (z - L))_i."""
    P = projection_matrix(n)
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    xd = sp.Matrix(sp.symbols(f"xd1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    F = sp.Matrix([f_of(xi) for xi in xd])
    xdd = (-F - paper_A(Ash) * x + paper_l(Ash, L)) / MBAR
    ppa = P * P.T * Ash * (P * x - L)
    rows = [{"f_i": f_of(xd[i]), "f_next": f_of(xd[i + 1]), "PPA_i": ppa[i], "m": MBAR} for i in range(n - 1)]
    return sp.expand(P * xdd), rows


def z_second_order_residual(n: int, Ash: sp.Matrix, psi: sp.Expr | None = None, b_term: sp.Expr | None = None
                            ) -> sp.Matrix:
    """P x'' - (Psi_i - B_term_i) row by row, Psi and B_term eq:z_second_order's judged parts (default: printed)."""
    j = Judged(paper_statement("eq:z_second_order"))
    psi = j.printed("Psi") if psi is None else psi
    b_term = j.printed("B_term") if b_term is None else b_term
    pxdd, rows = z_second_order_rows(n, Ash)
    sub = lambda e, r: e.xreplace({SYMBOLS[k]: v for k, v in r.items()})
    return sp.expand(pxdd - sp.Matrix([sub(psi, r) - sub(b_term, r) for r in rows]))


def _z_rows_at(n: int, psi: sp.Expr, b_term: sp.Expr, Ash: sp.Matrix, scope: str) -> Decision | None:
    """The exact test at one n (the judged n put to n): None when every row of P x'' is Psi_i - B_term_i."""
    at = {SYMBOLS["n"]: sp.Integer(n)}
    res = z_second_order_residual(n, Ash, psi.xreplace(at), b_term.xreplace(at))
    for i, r in enumerate(res):
        if polynomial_nonzero(r):
            return Decision(False, f"row {i + 1} of P x'' minus (Psi - B(z - L)) is not 0 for n = {n}", scope,
                            Strength.FINITE, {"n": n, "row": i + 1})
        ok, w = zero_or_term(r)
        if ok is not True:
            return Decision(False if ok is False else None, f"row {i + 1} of P x'' minus (Psi - B(z - L)) is not 0 "
                            f"for n = {n} ({w})", scope, Strength.FINITE, {"n": n, "row": i + 1, **w})
    return None


@witnesses.cached()
def general_n_z_row() -> sp.Expr | None:
    """Row i of z'' for every n, derived at symbolic size and symbolic index: with z = P x and eqcrawl for
    equal masses (M = m I), P x'' + P F/m + P P^T A_sh (z - L)/m is the zero matrix (block algebra), and
    (P F)_i = F_{i+1} - F_i for every 1 <= i <= n - 1 (P_ik = delta_{k,i+1} - delta_{k,i}); so
    z_i'' = (f(t, x_i') - f(t, x_{i+1}'))/m - (P P^T A_sh (z - L))_i/m. None if a step does not close.

    Paper: eq:z_second_order.
    """
    S = shapes()
    P, Ash, x, L, F = S["P"], S["A_sh"], S["x"], S["L"], S["F"]
    xdd = (-F - P.T * Ash * P * x + P.T * Ash * L) / MBAR
    if not matrix_zero(P * xdd + P * F / MBAR + P * P.T * Ash * (P * x - L) / MBAR, paper_facts(S)):
        return None
    f, w = sp.IndexedBase("f"), sp.IndexedBase("PPA")
    row = row_at(lambda i: -row_of(p_entry, lambda c: f[c], i, N) / MBAR - w[i] / MBAR, lo=1, gap=1)
    if row is None:
        return None
    i = sp.Symbol("i", integer=True)
    row = row.xreplace({f[i]: SYMBOLS["f_i"], f[i + 1]: SYMBOLS["f_next"], w[i]: SYMBOLS["PPA_i"], MBAR: SYMBOLS["m"]})
    return None if row.has(sp.Indexed) else row


def decide_z_second_order(cfg: RunConfig, psi: sp.Expr, b_term: sp.Expr) -> Decision:
    """Is row i of P x'' equal to Psi_i - B_term_i?  Exact for every n of the range, then for every n against
    the row derived at symbolic size and index (:func:`general_n_z_row`).

    Paper: eq:z_second_order.
    """
    scope = (f"{n_scope(cfg)}, equal masses, generic common law f(t, u), general symmetric A_sh for n <= "
             f"{SYMBOLIC_ASH_MAX_N} (seeded SPD integer A_sh above)")
    rng = random.Random(cfg.seed)
    for n in n_range(cfg):
        Ash = symmetric_symbols(n - 1) if n <= SYMBOLIC_ASH_MAX_N else spd_integer_matrix(n - 1, rng)
        d = _z_rows_at(n, psi, b_term, Ash, scope)
        if d is not None:
            return d
    finite = Decision(True, "P applied to eqcrawl gives exactly the judged Psi and B", scope, Strength.FINITE)
    reference = general_n_z_row()
    if reference is None:
        return Decision(True, f"{finite.evidence}; no general-n argument: the symbolic-size derivation did not close",
                        scope, Strength.FINITE)
    return decide_rows([("row Psi_i - B_term_i", psi - b_term, reference)],
                       argument=("P x'' at symbolic size n (z = P x, M = m I: block algebra) and (P F)_i = F_{i+1} - "
                                 "F_i at a symbolic index"),
                       exact_at=lambda n0: (lambda d: True if d is None else d.holds)(
                           _z_rows_at(n0, psi, b_term, spd_integer_matrix(n0 - 1, random.Random(n0)), scope)),
                       finite=finite, tested=n_range(cfg))


def check_z_second_order(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:z_second_order: z'' = Psi(t, x') - B (z - L(t)), B = P P^T A_sh / m, row by row.

    Paper: eq:z_second_order.
    """
    j = statement if statement is not None else Judged(paper_statement("eq:z_second_order"))
    zdd = sp.Symbol(r"\ddot z_i")
    return judge(j, ("Psi", "B_term"), lambda v: decide_z_second_order(cfg, v["Psi"], v["B_term"]),
                 latex=lambda v: latex_eq(zdd, v["Psi"] - v["B_term"]), tolerance="none: exact (sympy)",
                 consequences="V, eq:dotV and the weakest-hypothesis checks use it; with unequal masses Psi is not a "
                              "function of differences (the equal-masses check of hyp:stiffbody).")
