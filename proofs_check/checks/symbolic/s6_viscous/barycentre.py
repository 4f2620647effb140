"""Section 6's barycentre: the decomposition x = xbar 1 + alpha, alpha = Q z (eq:baric_decomp), and the
barycentre's equation eq:1card, exact with the total mass M as its own symbol.

Paper: eq:baric_decomp, eq:1card.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    friction_functions,
    functions_of_t,
    judged_or_printed,
    latex_eq,
    masses,
    n_range,
    n_scope,
    ones,
    paper_A,
    paper_l,
    residual_or_witness,
    spd_integer_matrix,
    stiffness_for,
)
from proofs_check.checks.symbolic.matrix_facts import (
    N,
    decide_rows,
    diagonal_entry,
    exact_decision,
    matrix_zero,
    paper_facts,
    row_at,
    row_of,
    shapes,
)
from proofs_check.checks.symbolic.s6_viscous.linear import viscous_coefficients
from proofs_check.checks.symbolic.witness_export import record_equal, record_zero
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Strength, Verdict

# ---------------------------------------------------------------------- eq:1card, eq:baric_decomp
#: the total mass as its own symbol: identities are multiplied by M and M = sum m_i is substituted
#: afterwards, which keeps everything polynomial (expanding 1/(m_1 + ... + m_12) is slow)
MTOT = sp.Symbol("M", positive=True)


def zero_with_total_mass(expr: sp.Basic, m: tuple) -> bool:
    """Exact zero test of an expression whose denominators are powers of M (the symbol MTOT)."""
    if isinstance(expr, sp.MatrixBase):
        return all(zero_with_total_mass(e, m) for e in expr)
    substituted = sp.expand(expr * MTOT ** 2).subs(MTOT, sum(m))
    zero = sp.expand(substituted) == 0
    if zero and substituted != 0:  # the witness: M^2 expr with M = sum m_i put in, before the last expansion
        record_zero(substituted, note="M^2 times the expression, M = sum m_i")
    return zero


#: an entry of Q as a function of (i, h, tail, M), 1-based, tail(h) = sum_{r > h} m_r
QEntry = Callable[[sp.Expr, sp.Expr, Callable[[sp.Expr], sp.Expr], sp.Expr], sp.Expr]


def Q_entry(i: sp.Expr, h: sp.Expr, tail: Callable[[sp.Expr], sp.Expr], M: sp.Expr) -> sp.Expr:
    """Q_ih = [h < i] - tail(h)/M, tail(h) = sum_{r > h} m_r (1-based i, h): the one formula of Q, used
    for each n (:func:`Q_matrix`) and for symbolic n (:func:`general_n_Q`)."""
    return sp.Piecewise((1, sp.Lt(h, i)), (0, True)) - tail(h) / M


def Q_matrix(m: tuple, M: sp.Expr = MTOT, entry: QEntry = Q_entry) -> sp.Matrix:
    """Q with alpha = Q z (eq:baric_decomp), n x (n-1), from :func:`Q_entry`."""
    n = len(m)
    return sp.Matrix(n, n - 1, lambda i, h: entry(sp.Integer(i + 1), sp.Integer(h + 1),
                                                 lambda hh: sum(m[int(hh):]), M))


def general_n_Q(entry: QEntry = Q_entry) -> tuple[bool, str]:
    """Is Q P = I - 1 m^T / M for symbolic n, Q from ``entry``?  (shown, the cases that failed)

    (Q P)_ij = Q_{i,j-1} [j >= 2] - Q_{i,j} [j <= n-1], since (P x)_h = x_{h+1} - x_h. The masses are the
    increments of an undefined cumulative mass C (m_r = C(r) - C(r-1), C(0) = 0, M = C(n), tail(h) =
    C(n) - C(h)), and the entry is computed in each case of the indices: column j = 1, a generic column
    2 <= j <= n-1 (j = 2 + a, n = j + 1 + b), column j = n; row i < j, i = j, i > j (i = j -+ (1 + p)),
    with a, b, p symbolic nonnegative integers. Every case must reduce to [i = j] - m_j/M exactly. The
    argument is the entry's: a Q that agrees with this one for n <= 12 only fails here.
    """
    C = sp.Function("C")
    a, b, p = (sp.Symbol(x, integer=True, nonnegative=True) for x in ("a", "b", "p"))

    def qp(i: sp.Expr, j: sp.Expr, n: sp.Expr, first: bool, last: bool) -> sp.Expr:
        tail = lambda h: C(n) - C(h)
        left = 0 if first else entry(i, j - 1, tail, C(n))
        right = 0 if last else entry(i, j, tail, C(n))
        return left - right

    def target(i: sp.Expr, j: sp.Expr, n: sp.Expr) -> sp.Expr:
        return (1 if sp.simplify(i - j) == 0 else 0) - (C(j) - C(j - 1)) / C(n)

    cases = []
    n = 2 + b  # columns 1 and n: n >= 2
    cases += [("j = 1, i = 1", sp.Integer(1), sp.Integer(1), n, True, False),
              ("j = 1, i > 1", 2 + p, sp.Integer(1), n, True, False),
              ("j = n, i = n", n, n, n, False, True),
              ("j = n, i < n", n - 1 - p, n, n, False, True)]
    j = 2 + a
    n = j + 1 + b  # a generic column 2 <= j <= n - 1: n >= 3
    cases += [("2 <= j <= n-1, i < j", j - 1 - p, j, n, False, False),
              ("2 <= j <= n-1, i = j", j, j, n, False, False),
              ("2 <= j <= n-1, i > j", j + 1 + p, j, n, False, False)]
    failed = []
    for label, ii, jj, nn, first, last in cases:
        residual = sp.piecewise_fold(qp(ii, jj, nn, first, last) - target(ii, jj, nn)).xreplace({C(0): 0})
        if residual.has(sp.Piecewise) or sp.cancel(sp.together(sp.expand(residual))) != 0:
            failed.append(label)
        elif residual != 0:
            record_zero(residual, note=f"(Q P)_ij - [i = j] + m_j/M in the case {label}, the cumulative mass C generic")
    return not failed, ", ".join(failed)


def baric_decomp_holds(n: int, Q_fn: Callable[[tuple], sp.Matrix] = Q_matrix, summand: sp.Expr | None = None) -> bool:
    """alpha_i = x_i - xbar = sum_j summand (printed m_j (x_i - x_j)/M) = (Q P x)_i, and Q P = I - 1 m^T / M."""
    return not baric_decomp_failure(n, Q_fn, summand)


def baric_decomp_failure(n: int, Q_fn: Callable[[tuple], sp.Matrix] = Q_matrix, summand: sp.Expr | None = None) -> dict:
    """Where eq:baric_decomp fails for this n ({} when it holds): the summand identity or the Q of alpha = Q z."""
    m = masses(n)
    M = MTOT
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    summand = SUMMAND_BARIC if summand is None else summand
    xbar = sum(mi * xi for mi, xi in zip(m, x)) / M
    alpha = x - xbar * ones(n)
    mj, xi_, xj = SYMBOLS["m_j"], SYMBOLS["x_i"], SYMBOLS["x_j"]
    judged = sp.Matrix([sum(summand.xreplace({mj: m[j], xi_: x[i], xj: x[j]}) for j in range(n)) for i in range(n)])
    for i in range(n):
        if not zero_with_total_mass(alpha[i] - judged[i], m):
            res = sp.expand(sp.expand((alpha[i] - judged[i]) * MTOT ** 2).subs(MTOT, sum(m)))
            ok, wit = residual_or_witness(res)
            if ok is None:
                return {"n": n, "i": i + 1, "undecided": True}
            if not ok:
                return {"n": n, "i": i + 1, **wit}
    Q = Q_fn(m)
    QP = Q * projection_matrix(n)
    if not (zero_with_total_mass(alpha - QP * x, m) and zero_with_total_mass(QP - (sp.eye(n) - ones(n) * sp.Matrix([m]) / M), m)):
        return {"n": n, "Q": "alpha != Q z"}
    return {}


#: eq:baric_decomp's summand as the registry prints it (the default of the helpers above)
SUMMAND_BARIC = Judged(paper_statement("eq:baric_decomp")).value("summand")


def general_n_summand(summand: sp.Expr) -> bool:
    """Is sum_{j=1}^n summand = x_i - xbar for symbolic n?  A summand polynomial in m_j, x_i, x_j sums, term by term,
    to x_i^b S_(a,c) with the power sums S_(a,c) = sum_j m_j^a x_j^c (S_(1,0) = M, S_(0,0) = n), and x_i - xbar =
    x_i - S_(1,1)/M; the identity is then one of polynomials. False when the summand is not of that form."""
    mj, xi, xj = SYMBOLS["m_j"], SYMBOLS["x_i"], SYMBOLS["x_j"]
    try:
        poly = sp.Poly(sp.expand(summand), mj, xi, xj)
    except sp.PolynomialError:
        return False
    nn = sp.Symbol("n", integer=True, positive=True)

    def power_sum(a: int, c: int) -> sp.Expr:
        return {(1, 0): MTOT, (0, 0): nn}.get((a, c), sp.Symbol(f"S_{a}_{c}"))
    total = sum(coef * xi ** b * power_sum(a, c) for (a, b, c), coef in poly.terms())
    ok = sp.expand(total - (xi - power_sum(1, 1) / MTOT)) == 0
    if ok:
        record_equal(total, xi - power_sum(1, 1) / MTOT, note="sum_j summand by power sums = x_i - S_(1,1)/M")
    return ok


def decide_baric_decomp(cfg: RunConfig, summand: sp.Expr) -> Decision:
    """Is x_i - xbar = sum_j summand for every i (symbolic masses, each n of the n-range), and alpha = Q z with
    the constant Q_ih = [h < i] - (1/M) sum_{j > h} m_j (for general n: telescoping tail sums)?

    Paper: eq:baric_decomp.
    """
    general, failed = general_n_Q()
    scope = (f"general n (the judged summand by power sums; Q P = I - 1 m^T/M from Q's entry, symbolic n and indices, "
             f"case by case) and {n_scope(cfg)} with symbolic masses")
    for n in n_range(cfg):
        bad = baric_decomp_failure(n, summand=summand)
        if bad.get("undecided"):
            return Decision(None, f"n = {n}: sympy cannot simplify x_i - xbar - sum_j {tex(summand)} (only its floating-point samples are 0)",
                            scope, Strength.FINITE)
        if bad:
            return Decision(False, f"n = {n}: x_i - xbar is not sum_j {tex(summand)}", scope, Strength.FINITE, bad)
    if not general:
        return Decision(True, f"x_i - xbar = sum_j {tex(summand)} and alpha = Q z exactly for each n; for symbolic n, "
                        f"Q P = I - 1 m^T/M is not shown (cases {failed})", f"{n_scope(cfg)} with symbolic masses",
                        Strength.FINITE)
    if not general_n_summand(summand):
        return Decision(True, f"x_i - xbar = sum_j {tex(summand)} exactly for each n (no power-sum form for general n); "
                        "Q_ih = [h < i] - (1/M) sum_(j>h) m_j gives alpha = Q z and Q P = I - 1 m^T/M",
                        f"{n_scope(cfg)} with symbolic masses for the summand; general n for Q", Strength.FINITE)
    return Decision(True, f"x_i - xbar = sum_j {tex(summand)} exactly; Q_ih = [h < i] - (1/M) sum_(j>h) m_j gives "
                    "alpha = Q z and Q P = I - 1 m^T/M", scope, Strength.PROOF)


def check_baric_decomp(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:baric_decomp: alpha_i = sum_j summand (printed (1/M) m_j (x_i - x_j)) = (Q z)_i with an explicit constant Q.

    Paper: eq:baric_decomp.
    """
    st = judged_or_printed(statement, "eq:baric_decomp")
    return judge(st, ("summand",), lambda v: decide_baric_decomp(cfg, v["summand"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\alpha_i"), sp.Sum(v["summand"], (sp.Symbol("j"), 1, sp.Symbol("n")))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:1card_bis, eq:linearsol (b(t)) and prop:incomp use alpha = Q z; they survive.")


def one_card_residual(n: int, Ash: sp.Matrix) -> sp.Expr:
    """M xbar'' + sum F_i(t, x_i') for x'' from eq:2n_system: zero iff eq:1card (general friction)."""
    m = masses(n)
    Minv = sp.diag(*[1 / mi for mi in m])
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    F = friction_functions(v)
    xdd = Minv * (-F - paper_A(Ash) * x + paper_l(Ash, L))
    return sp.expand(sum(m[i] * xdd[i] for i in range(n)) + sum(F))


def _one_card_at(n: int, summand: sp.Expr, Ash: sp.Matrix, scope: str) -> Decision | None:
    """The exact test at one n: None when M xbar'' = M sum_i summand exactly (the judged n put to n)."""
    mu_s, v_s, M = SYMBOLS["mu_i"], SYMBOLS["v_i"], SYMBOLS["M"]
    summand = summand.xreplace({SYMBOLS["n"]: sp.Integer(n)})
    m = masses(n)
    mu = viscous_coefficients(n)
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    xdd = sp.diag(*[1 / mi for mi in m]) * (-sp.diag(*mu) * v - paper_A(Ash) * x + paper_l(Ash, L))
    judged = sum(summand.xreplace({mu_s: mu[i], v_s: v[i]}) for i in range(n))
    res = sp.expand(sum(m[i] * xdd[i] for i in range(n)) - M * judged)   # M (xbar'' - judged)
    return exact_decision(sp.expand(sp.expand(res * M).subs(M, sum(m))), scope=scope,
                             failed=f"n = {n}: M xbar'' = -sum_i mu_i v_i, but M sum_i {tex(summand)} differs",
                             where={"n": n})


@witnesses.cached()
def general_n_1card() -> sp.Expr | None:
    """The summand of xbar'' = sum_i summand, derived for every n: with matrices of symbolic size,
    1^T M x'' = 1^T (-V v - P^T A_sh P x + P^T A_sh L) reduces to -1^T V v by P 1 = 0 alone, and
    (V v)_i = sum_k delta_ik mu_i v_k = mu_i v_i for every 1 <= i <= n (V diagonal); so M xbar'' = 1^T M x''
    = -sum_i mu_i v_i, the summand -mu_i v_i / M. None if a step does not close.

    Paper: eq:1card.
    """
    S = shapes()
    P, Ash, Mm, V, v, x, L, one = (S[k] for k in ("P", "A_sh", "M", "V", "v", "x", "L", "1"))
    xdd = Mm.I * (-V * v - P.T * Ash * P * x + P.T * Ash * L)
    if not matrix_zero(one.T * Mm * xdd + one.T * V * v, paper_facts(S)):
        return None
    mu, vv = sp.IndexedBase("mu"), sp.IndexedBase("v")
    row = row_at(lambda i: row_of(diagonal_entry(mu), lambda c: vv[c], i, N), lo=1, gap=0)
    if row is None:
        return None
    i = sp.Symbol("i", integer=True)
    summand = (-row / SYMBOLS["M"]).xreplace({mu[i]: SYMBOLS["mu_i"], vv[i]: SYMBOLS["v_i"]})
    return None if summand.has(sp.Indexed) else summand


def decide_1card(cfg: RunConfig, summand: sp.Expr) -> Decision:
    """Is xbar'' = sum_i summand (printed -mu_i v_i/M) along eq:2n_system with viscous friction F_i = mu_i v_i?
    Exact for each n of the n-range (symbolic masses, mu_i, general A_sh, generic L_i(t)), then for every n
    against the summand derived at symbolic size (:func:`general_n_1card`).

    Paper: eq:1card.
    """
    rng = random.Random(cfg.seed)
    scope = (f"{n_scope(cfg)} with F_i = mu_i(t) v_i (eq:viscous), symbolic masses; the internal forces cancel since "
             "1^T A = (P 1)^T A_sh P and P 1 = 0")
    for n in n_range(cfg):
        d = _one_card_at(n, summand, stiffness_for(n, rng), scope)
        if d is not None:
            return d
    finite = Decision(True, f"sum_i m_i x_i'' = -sum_i mu_i x_i' exactly, so xbar'' = sum_i {tex(summand)}", scope,
                      Strength.FINITE)
    reference = general_n_1card()
    if reference is None:
        return Decision(True, f"{finite.evidence}; no general-n argument: the symbolic-size derivation did not close",
                        scope, Strength.FINITE)
    return decide_rows([("summand", summand, reference)],
                       argument=("1^T M x'' = -1^T V v at symbolic size n by P 1 = 0, and (V v)_i = mu_i v_i at a "
                                 "symbolic index (V diagonal)"),
                       exact_at=lambda n0: (lambda d: True if d is None else d.holds)(
                           _one_card_at(n0, summand, spd_integer_matrix(n0 - 1, random.Random(n0)), scope)),
                       finite=finite, tested=n_range(cfg))


def check_1card(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:1card: xbar'' = sum_i summand (printed -(1/M) mu_i x_i'): internal forces cancel.

    Paper: eq:1card.
    """
    st = judged_or_printed(statement, "eq:1card")
    return judge(st, ("summand",), lambda v: decide_1card(cfg, v["summand"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\ddot{\bar x}"), sp.Sum(v["summand"], (sp.Symbol("i"), 1, sp.Symbol("n")))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:linearsol, prop:incomp and eq:1card_bis use it; they survive.")
