"""Symbolic checks of Section 7 (sec:stiff): the spectrum of PP^T, V and its derivative.

The barycentre part (eq:1card_bis, eq:baric_dissip, stmt:stiff-beta, eq:baric_bound) is in
:mod:`.stiff_barycentre`.

Paper: eq:z_second_order, stmt:eig-PPT, stmt:lambda-min-B, eq:delta_cond, eq:Vcoerc, eq:dotV, eq:Vsteep,
lemma:stiff_dissip.
"""

from __future__ import annotations

import functools
import random
from collections.abc import Callable

import mpmath
import sympy as sp

from proofs_check.prose import tex
from proofs_check.checks.symbolic.algebra import (
    functions_of_t,
    is_zero,
    latex_eq,
    n_range,
    n_scope,
    paper_A,
    paper_l,
    spd_integer_matrix,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.inequalities import (
    DIGITS,
    SAMPLES,
    SIMPLIFY_MAX_OPS,
    at_most,
    at_most_one,
    constant_sign,
    nonnegative_or_witness,
    proved_nonnegative,
    sample_points,
    zero_or_term,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.checks.judge import Decision, judge
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T

#: a formula for the j-th eigenvalue of P P^T as a function of (j, n)
EigFormula = Callable[[sp.Expr, sp.Expr], sp.Expr]


#: mpmath precision (digits) and tolerance of the lambda_min(B) bound with non-scalar A_sh: the
#: eigenvalues are O(10..1e3) and well conditioned (similar to a symmetric matrix), so 1e-30 is exact
#: for our purpose while the margins checked are > 1e-6
MP_DIGITS = 40


MP_TOL = mpmath.mpf("1e-30")


def true_eig(j: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The j-th eigenvalue of P P^T: stmt:eig-PPT's recorded correction, which check_eig_PPT verifies
    (for general n), read from the registry rather than written here again."""
    p = paper_statement("stmt:eig-PPT").part("eigenvalue")
    return p.parse(p.corrected).subs({SYMBOLS["j"]: j, SYMBOLS["n"]: n})


def PPT(n: int) -> sp.Matrix:
    """P P^T, (n-1) x (n-1) tridiagonal (2, -1)."""
    P = projection_matrix(n)
    return sp.Matrix(P * P.T)


def eig_formula_holds(formula: EigFormula, n: int) -> bool:
    """True when {formula(j, n): j = 1..n-1} is exactly the spectrum of P P^T (with multiplicity).

    Each candidate's minimal polynomial must divide the characteristic polynomial, and the n-1
    candidates must be distinct; P P^T is symmetric with n-1 eigenvalues, so the multisets agree.
    """
    lam = sp.Symbol("lam")
    p = PPT(n).charpoly(lam).as_expr()
    vals = [formula(sp.Integer(j), sp.Integer(n)) for j in range(1, n)]
    for v in vals:
        if sp.rem(p, sp.minimal_polynomial(v, lam), lam) != 0:
            return False
    nums = sorted(sp.N(v, DIGITS) for v in vals)
    return all(b - a > sp.Float(10) ** (-DIGITS // 2) for a, b in zip(nums, nums[1:]))


def eigenvector_rows(theta_of_j: Callable[[sp.Expr, sp.Expr], sp.Expr]) -> dict[str, sp.Expr]:
    """Residuals of (P P^T v - lambda v)_i for v_i = sin(i theta), lambda = 2 - 2cos(theta).

    Rows: 'interior' (generic i, 2 <= i <= n-2), 'first' (i = 1: v_0 = sin 0 = 0 drops), 'last'
    (i = n-1: v_n is absent). The residuals are reduced with expand_trig; the last one is
    -sin(n theta) (identically), so it vanishes iff sin(n theta) = 0.
    """
    i = sp.Symbol("i", integer=True)
    n = sp.Symbol("n", integer=True, positive=True)
    j = sp.Symbol("j", integer=True, positive=True)
    th = theta_of_j(j, n)
    lam = 2 - 2 * sp.cos(th)
    v = lambda idx: sp.sin(idx * th)
    rows = {
        "interior": -v(i - 1) + 2 * v(i) - v(i + 1) - lam * v(i),
        "first": 2 * v(1) - v(2) - lam * v(1),
        "last": -v(n - 2) + 2 * v(n - 1) - lam * v(n - 1),
    }
    return {k: sp.simplify(sp.expand_trig(r)) for k, r in rows.items()}


def general_n_eigen(theta_of_j: Callable[[sp.Expr, sp.Expr], sp.Expr]) -> tuple[bool, str]:
    """The closed-form eigenvector argument for symbolic n: (all rows vanish, text of the last row)."""
    rows = eigenvector_rows(theta_of_j)
    n = sp.Symbol("n", integer=True, positive=True)
    j = sp.Symbol("j", integer=True, positive=True)
    last = rows["last"]
    # the last row equals -sin(n theta): check that identity, then whether sin(n theta) = 0 for integer j
    th = theta_of_j(j, n)
    identity = is_zero(sp.expand_trig(last + sp.sin(n * th)))
    last_vanishes = sp.simplify(sp.sin(n * th)) == 0
    ok = rows["interior"] == 0 and rows["first"] == 0 and identity and last_vanishes
    return ok, str(-sp.sin(n * th))


def _as_formula(expr: sp.Expr) -> EigFormula:
    """``expr`` in the paper's symbols j, n as a function of (j, n)."""
    j, n = SYMBOLS["j"], SYMBOLS["n"]
    return lambda jj, nn: expr.subs({j: jj, n: nn})


def general_n_theta(expr: sp.Expr) -> sp.Expr | None:
    """theta(j, n) when ``expr`` has the form 2 - 2 cos(theta) (the form the eigenvector argument needs)."""
    w = sp.Wild("w")
    match = sp.expand(expr).match(2 - 2 * sp.cos(w))
    return match[w] if match else None


def decide_eigenvalues(cfg: RunConfig, expr: sp.Expr) -> Decision:
    """Is {expr(j, n) : j = 1..n-1} the spectrum of P P^T?  Exact for n = 2..n_max; for general n by the
    eigenvector argument (v_i = sin(i theta)) when expr = 2 - 2 cos(theta(j, n)).

    Paper: stmt:eig-PPT.
    """
    formula = _as_formula(expr)
    bad, unknown = [], []
    for n in n_range(cfg):
        try:
            ok = eig_formula_holds(formula, n)
        except (NotImplementedError, ValueError, TypeError) as exc:  # no minimal polynomial for this value
            unknown.append((n, type(exc).__name__))
            continue
        if not ok:
            bad.append(n)
    if bad:
        n0 = bad[0]
        spectrum = sorted(float(x) for x in PPT(n0).eigenvals(multiple=True))
        values = sorted(float(sp.N(formula(sp.Integer(j), sp.Integer(n0)))) for j in range(1, n0))
        return Decision(False, f"not the spectrum of P P^T for n = {bad} (n = {n0}: spectrum {spectrum}, "
                        f"formula gives {values})", n_scope(cfg), Strength.FINITE,
                        {"n": n0, "spectrum": spectrum, "values": values, "fails_for_n": bad})
    if unknown:
        return Decision(None, f"sympy finds no minimal polynomial of the values for n = {[u[0] for u in unknown]}",
                        n_scope(cfg), Strength.FINITE)
    theta = general_n_theta(expr)
    if theta is not None:
        general, _ = general_n_eigen(lambda j, n: theta.subs({SYMBOLS["j"]: j, SYMBOLS["n"]: n}))
        if general:
            return Decision(True, f"the spectrum of P P^T for every n: v_j = (sin(i theta_j)) with theta_j = "
                            f"{tex(theta)} satisfies every row (and exactly for {n_scope(cfg)})",
                            f"general n (eigenvectors sin(i theta), generic row i and boundary rows) and "
                            f"{n_scope(cfg)} exactly", Strength.PROOF)
    return Decision(True, f"the spectrum of P P^T for {n_scope(cfg)} (exact: minimal polynomials divide the "
                    "characteristic polynomial, values distinct); no general-n argument for this form",
                    n_scope(cfg), Strength.FINITE)


def check_eig_PPT(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:eig-PPT: the eigenvalues of P P^T are the judged formula lambda_j(j, n), j = 1..n-1.

    The paper prints 2 - 2cos(j pi/(n-1)); the spectrum is 2 - 2cos(j pi/n).

    Paper: stmt:eig-PPT (Section 7, citing Gregory-Karney Example 7.4).
    """
    lam = sp.Symbol(r"\lambda_j")
    return judge(statement, ("eigenvalue",), lambda v: decide_eigenvalues(cfg, v["eigenvalue"]),
                 latex=lambda v: sp.latex(sp.Eq(lam, v["eigenvalue"])),
                 tolerance="none: exact (minimal polynomials, sympy) for the finite n; symbolic for general n",
                 consequences=("stmt:lambda-min-B, hyp:stiffbody and eq:dotV depend on lambda_min(P P^T), which is "
                               "2 - 2cos(pi/n) < 2 - 2cos(pi/(n-1)): the printed lambda_min bound and the printed (A6) "
                               "threshold are too large; eq:delta_cond's third bound already uses cos(pi/n)."))


# ---------------------------------------------------------------------- lambda_min(B)
def lambda_min_kI(n: sp.Expr) -> sp.Expr:
    """lambda_min(B) for A_sh = k I: (k/m) lambda_1(P P^T), lambda_1 from stmt:eig-PPT's verified correction."""
    return SYMBOLS["k"] / SYMBOLS["m"] * true_eig(sp.Integer(1), n)


def lambda_bound_holds(bound: sp.Expr, n: int, Ash: sp.Matrix | None = None, m: sp.Expr = sp.Integer(1)) -> bool:
    """True when every eigenvalue of B = P P^T A_sh / m is >= bound(k, m, n), k = min eig A_sh.

    ``bound`` is an expression in the paper's k, m, n. A_sh = None means A_sh = I (k = 1): then
    lambda_min(B) = lambda_min_kI exactly and the test is exact; for a matrix A_sh it runs in mpmath
    at MP_DIGITS digits with tolerance MP_TOL.
    """
    k_, m_, n_ = SYMBOLS["k"], SYMBOLS["m"], SYMBOLS["n"]
    if Ash is None:
        s = at_most(bound.subs({k_: 1, m_: m, n_: n}), lambda_min_kI(n).subs({k_: 1, m_: m}))
        return s is not None and s >= 0
    with mpmath.workdps(MP_DIGITS):
        A = mpmath.matrix(Ash.tolist())
        k = min(mpmath.eigsy(A)[0])
        B = mpmath.matrix(PPT(n).tolist()) * A / mpmath.mpf(str(m))
        ev = mpmath.eig(B, left=False, right=False)
        ev = ev[0] if isinstance(ev, tuple) else ev
        lam_min = min(mpmath.re(e) for e in ev)
        b = sp.lambdify(k_, bound.subs({m_: m, n_: n}), "mpmath")(k)
        return bool(lam_min >= b - MP_TOL)


def _lambda_bound_at(bound: sp.Expr, n: int) -> tuple[bool | None, dict]:
    """Is 0 < bound(k, m, n) <= lambda_min(B) for every k, m > 0 at this n?  (decided, counterexample)"""
    k, m = SYMBOLS["k"], SYMBOLS["m"]
    b, lam = bound.subs(SYMBOLS["n"], n), lambda_min_kI(sp.Integer(n))
    ratio = sp.cancel(b / lam)
    points = [{k: 1, m: 1}] if not ratio.free_symbols else sample_points((k, m))
    if ratio.free_symbols and proved_nonnegative(lam - b) and b.is_positive:
        return True, {}
    unknown = False
    for pt in points:
        up, pos = at_most(b.subs(pt), lam.subs(pt)), constant_sign(b.subs(pt))
        if (up is not None and up < 0) or (pos is not None and pos <= 0):
            return False, {"n": n, "k": pt[k], "m": pt[m], "lambda_min_B": lam.subs(pt), "bound": b.subs(pt),
                           "why": "bound > lambda_min(B)" if up is not None and up < 0 else "bound <= 0"}
        unknown = unknown or up is None or pos is None
    return (None if unknown or ratio.free_symbols else True), {}


def decide_lambda_bound(cfg: RunConfig, bound: sp.Expr) -> Decision:
    """Is lambda_min(B) >= bound(k, m, n) > 0 for every n >= 2, m > 0 and SPD A_sh with min eig k?

    For A_sh = k I, lambda_min(B) = (k/m) lambda_1(P P^T) (stmt:eig-PPT); that case is extremal, since
    P P^T A_sh is similar to A_sh^(1/2) P P^T A_sh^(1/2), whose eigenvalues are >= k lambda_1. Exact for
    n = 2..N; for general n when bound = r (k/m) lambda_1 with 0 < r(n) <= 1 proved by sympy; and, as
    evidence, seeded SPD integer A_sh (mpmath).

    Paper: stmt:lambda-min-B.
    """
    n = SYMBOLS["n"]
    bad, unknown = [], []
    for nn in n_range(cfg):
        ok, cex = _lambda_bound_at(bound, nn)
        if ok is False:
            bad.append(cex)
        elif ok is None:
            unknown.append(nn)
    scope = f"A_sh = k I exactly for {n_scope(cfg)}"
    if bad:
        c = bad[0]
        return Decision(False, f"the bound fails for n = {[b['n'] for b in bad]}: at n = {c['n']}, k = {c['k']}, "
                        f"m = {c['m']}, lambda_min(B) = {sp.N(c['lambda_min_B'], 6)} but the bound is "
                        f"{sp.N(c['bound'], 6)} ({c['why']}; A_sh = kI attains lambda_min(B) = (k/m)(2 - 2cos(pi/n)))",
                        scope, Strength.PROOF, {**c, "fails_for_n": [b["n"] for b in bad]})
    if unknown:
        return Decision(None, f"sympy cannot compare the bound with lambda_min(B) for n = {unknown}", scope,
                        Strength.FINITE)
    rng = random.Random(cfg.seed)
    spd_bad = [nn for nn in n_range(cfg)
               if not lambda_bound_holds(bound, nn, spd_integer_matrix(nn - 1, rng), sp.Integer(3))]
    if spd_bad:
        return Decision(False, f"the bound exceeds lambda_min(B) for a seeded SPD A_sh (m = 3) at n = {spd_bad}",
                        scope + f"; seeded SPD A_sh (mpmath {MP_DIGITS} digits)", Strength.EVIDENCE,
                        {"n": spd_bad[0], "fails_for_n": spd_bad})
    ratio = sp.cancel(bound / lambda_min_kI(n))
    ratio = sp.simplify(ratio) if sp.count_ops(ratio) <= SIMPLIFY_MAX_OPS else ratio
    general = not ratio.free_symbols - {n} and bool(ratio.is_positive) and proved_nonnegative(1 - ratio) is True
    spd = (f"seeded SPD integer A_sh, m = 3 (mpmath {MP_DIGITS} digits) for {n_scope(cfg)}; general A_sh: "
           "lambda_min(P P^T A_sh) >= lambda_min(P P^T) k since P P^T A_sh is similar to A_sh^(1/2) P P^T A_sh^(1/2)")
    if general:
        return Decision(True, f"the bound is r (k/m) lambda_min(P P^T) with r = {ratio}, 0 < r <= 1 for every n "
                        f"(lambda_min(B) = (k/m)(2 - 2cos(pi/n)) for A_sh = kI, the extremal case){'' if ratio != 1 else ', with equality for A_sh = kI'}; "
                        "also for seeded non-scalar SPD A_sh", f"general n and {scope}; {spd}", Strength.PROOF)
    return Decision(True, f"0 < bound <= lambda_min(B) exactly for {n_scope(cfg)} (no general-n argument for this "
                    "form); also for seeded non-scalar SPD A_sh", f"{scope}; {spd}", Strength.FINITE)


def quadratic_form_counterexample() -> tuple[sp.Matrix, sp.Matrix, sp.Expr, sp.Expr]:
    """A_sh SPD (n = 3) and z with <P P^T A_sh z, z> < 0: (A_sh, z, <Bz,z> m, lambda_min(B) m)."""
    Ash = sp.Matrix([[10, 3], [3, 1]])
    z = sp.Matrix([0, 1])
    q = (z.T * PPT(3) * Ash * z)[0, 0]
    lam_min = min(sp.Matrix(PPT(3) * Ash).eigenvals())
    return Ash, z, q, lam_min


def check_lambda_min_B(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:lambda-min-B, the bound: lambda_min(B) >= the judged lower_bound(k, m, n) > 0.

    The paper prints 2(k/m)(1 - cos(pi/(n-1))); A_sh = k I gives lambda_min(B) = 2(k/m)(1 - cos(pi/n)).

    Paper: stmt:lambda-min-B (Section 7, after eq:delta_cond).
    """
    lam = sp.Symbol(r"\lambda_{\min}")
    return judge(statement, ("lower_bound",), lambda v: decide_lambda_bound(cfg, v["lower_bound"]),
                 latex=lambda v: sp.latex(sp.GreaterThan(lam, v["lower_bound"])),
                 tolerance=f"A_sh = kI: exact; non-scalar A_sh: mpmath eigenvalues at {MP_DIGITS} digits, slack {MP_TOL}",
                 consequences=("hyp:stiffbody's threshold is derived from it (too large by the same shift); eq:delta_cond's "
                               "third bound already uses cos(pi/n) and is consistent with the corrected value. Using lambda_min as a "
                               "bound on <Bz,z> also needs B symmetric, which is eq:Vcoerc's gap."))


def check_B_symmetry(cfg: RunConfig) -> Verdict:
    """stmt:lambda-min-B, its use: <Bz,z> >= lambda_min ||z||^2 and d/dt <Bz,z>/2 = <Bz,z'> need B symmetric.

    B = P P^T A_sh / m is symmetric iff A_sh commutes with P P^T (true for A_sh = k I). For a general SPD
    A_sh, as hyp:stiffbody ('k = min eig A_sh') allows, both steps of lemma:stiff_dissip's proof fail.

    Paper: stmt:lambda-min-B, eq:Vcoerc, eq:dotV (lemma:stiff_dissip).
    """
    Ash, z, q, lam_min = quadratic_form_counterexample()
    spd = all(e > 0 for e in Ash.eigenvals())
    t = sp.Symbol("t")
    zt = sp.Matrix([sp.Function("z1")(t), sp.Function("z2")(t)])
    Bm = PPT(3) * Ash
    ddt = sp.diff(sp.Rational(1, 2) * (zt.T * Bm * zt)[0, 0], t)
    chain_rule_gap = sp.expand(ddt - (zt.diff(t).T * Bm * zt)[0, 0])
    commutes_kI = all(is_zero(PPT(n) * sp.eye(n - 1) * 7 - 7 * sp.eye(n - 1) * PPT(n)) for n in n_range(cfg))
    gap = spd and q < 0 and lam_min > 0 and chain_rule_gap != 0 and commutes_kI
    return Verdict(
        status=Status.GAP if gap else Status.HOLDS,
        scope=f"explicit SPD counterexample, n = 3, exact; A_sh = k I commutes with P P^T for {n_scope(cfg)}",
        evidence=(f"for A_sh = {Ash.tolist()} (SPD) and z = e_2, m<Bz,z> = {q} < 0 although m lambda_min(B) = "
                  f"{tex(sp.nsimplify(lam_min))} > 0, and d/dt <Bz,z>/2 - <Bz,z'> = {tex(chain_rule_gap)} != 0; then "
                  "V(z, 0) = <Bz,z>/2 < 0, so eq:Vcoerc fails. The proof needs A_sh P P^T = P P^T A_sh (e.g. "
                  "A_sh = k I), or V rebuilt on the A_sh-inner product, in which B is self-adjoint")
        if gap else "no counterexample found",
        printed=r"\langle \mathbb{B}z,z\rangle \ge \lambda_{\min}\|z\|^2,\quad \mathbb{B}=\tfrac{1}{\bar m}PP^\top\mathbb{A}_{sh}",
        corrected=r"\text{valid if } \mathbb{A}_{sh}PP^\top = PP^\top\mathbb{A}_{sh}\ (\text{e.g. } \mathbb{A}_{sh}=k\,\mathbb{I})",
        consequences=("eq:Vcoerc, eq:dotV, lemma:stiff_dissip and th:attractor_stiff are proven only for A_sh commuting "
                      "with P P^T; for a general SPD A_sh the statement is not covered by the proof."),
        details={"counterexample_Ash": Ash.tolist(), "m_Bzz": int(q)},
    )


MU, MBAR, K, CF, DELTA, LAM, C1 = sp.symbols("mu m k C_f delta lambda c_1", positive=True)


X, Y = sp.symbols("X Y", nonnegative=True)      # ||z||, ||z'||


#: the chain rule of eq:dotV's first line is checked on generic functions up to this n (same product rule
#: for every n; undefined-function derivatives are slow in sympy)
CHAIN_RULE_MAX_N = 4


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


def decide_z_second_order(cfg: RunConfig, psi: sp.Expr, b_term: sp.Expr) -> Decision:
    """Is row i of P x'' equal to Psi_i - B_term_i for every n of the range (exact)?

    Paper: eq:z_second_order.
    """
    scope = (f"{n_scope(cfg)}, equal masses, generic common law f(t, u), general symmetric A_sh for n <= "
             f"{SYMBOLIC_ASH_MAX_N} (seeded SPD integer A_sh above)")
    rng = random.Random(cfg.seed)
    for n in n_range(cfg):
        Ash = symmetric_symbols(n - 1) if n <= SYMBOLIC_ASH_MAX_N else spd_integer_matrix(n - 1, rng)
        res = z_second_order_residual(n, Ash, psi, b_term)
        for i, r in enumerate(res):
            ok, w = zero_or_term(r)
            if ok is not True:
                return Decision(False if ok is False else None, f"row {i + 1} of P x'' minus (Psi - B(z - L)) is not 0 "
                                f"for n = {n} ({w})", scope, Strength.FINITE, {"n": n, "row": i + 1, **w})
    return Decision(True, "P applied to eqcrawl gives exactly the judged Psi and B", scope, Strength.FINITE)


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


# ---------------------------------------------------------------------- V and eq:delta_cond
def V_matrix(B: sp.Matrix, delta: sp.Expr, k: sp.Expr) -> sp.Matrix:
    """G with V(z, theta) = 1/2 (z, theta)^T G (z, theta): G = [[B_sym, (delta/k) I], [(delta/k) I, I]]."""
    q = B.shape[0]
    Bs = (B + B.T) / 2
    return sp.BlockMatrix([[Bs, delta / k * sp.eye(q)], [delta / k * sp.eye(q), sp.eye(q)]]).as_explicit()


def schur_identity_holds(q: int = 2) -> bool:
    """E^T G E = diag(B - (delta/k)^2 I, I) with E = [[I, 0], [-(delta/k) I, I]]: G > 0 iff B - (delta/k)^2 I > 0."""
    B = symmetric_symbols(q, "b")
    c = DELTA / K
    G = V_matrix(B, DELTA, K)
    E = sp.BlockMatrix([[sp.eye(q), sp.zeros(q)], [-c * sp.eye(q), sp.eye(q)]]).as_explicit()
    target = sp.diag(B - c ** 2 * sp.eye(q), sp.eye(q))
    return is_zero(E.T * G * E - target)


def pair_bounds_positivity(bounds: tuple[sp.Expr, ...], k2lam: sp.Expr) -> tuple[int, int] | None:
    """A pair (i, j) of bounds with b_i b_j <= k^2 lambda_min(B) proved by sympy, or None.

    delta < b_i and delta < b_j give delta^2 < b_i b_j, so such a pair makes V positive definite
    (Schur: G > 0 iff lambda_min(B) > (delta/k)^2). For symbolic n, cos(pi/n) = 1 - e with e > 0.
    """
    e = sp.Symbol("e", positive=True)
    cos_n = sp.cos(sp.pi / SYMBOLS["n"])
    for i in range(len(bounds)):
        for j in range(i, len(bounds)):
            if at_most_one(sp.cancel((bounds[i] * bounds[j] / k2lam).subs(cos_n, 1 - e))):
                return i, j
    return None


def first_bound(bounds: tuple[sp.Expr, ...], root: sp.Expr) -> int | None:
    """The index of a bound proved <= the root of eq:dotV's first coefficient (so delta below it makes
    the coefficient negative), or None."""
    for i, b in enumerate(bounds):
        if at_most_one(sp.cancel(b / root)):
            return i
    return None


def _positive(b: sp.Expr) -> bool:
    e = sp.Symbol("e", positive=True)
    b = sp.factor(sp.cancel(b.subs(sp.cos(sp.pi / SYMBOLS["n"]), 1 - e)))
    return bool(b.is_positive) or (not b.free_symbols and constant_sign(b) == 1)


def delta_lemmas() -> tuple[bool, sp.Expr]:
    """The method's two lemmas, and the root of eq:dotV's first coefficient in the paper's symbols.

    Schur: V > 0 iff B - (delta/k)^2 I > 0; the first coefficient is increasing in delta with one root.
    """
    thr = sp.solve(sp.Eq(first_coefficient(), 0), DELTA)
    ok = schur_identity_holds(2) and schur_identity_holds(3) and len(thr) == 1 \
        and bool(sp.diff(first_coefficient(), DELTA).is_positive)
    root = thr[0].xreplace({MU: SYMBOLS["mu_hat"], CF: SYMBOLS["C_f"]}) if thr else sp.nan
    return ok, root


def _delta_counterexample(bounds: tuple[sp.Expr, ...], n: int, k2lam: sp.Expr, root: sp.Expr) -> dict | None:
    """A point (k, m, mu_hat, C_f) where delta just below min(bounds) breaks a conclusion (exact), or None.

    Searched on a grid in mpmath at 30 digits; a hit is confirmed exactly (constant_sign).
    """
    k, m, mu, cf = (SYMBOLS[s] for s in ("k", "m", "mu_hat", "C_f"))
    syms = (k, m, mu, cf)
    exprs = [b.subs(SYMBOLS["n"], n) for b in bounds] + [k2lam.subs(SYMBOLS["n"], n), root]
    f = sp.lambdify(syms, exprs, "mpmath")
    grid = [(kk, mm, uu, cc) for kk in SAMPLES[2:5] for mm in SAMPLES for uu in SAMPLES[1::2] for cc in (0, 1, 16)]
    with mpmath.workdps(30):
        for pt in grid:
            *bs, k2l, r = f(*(mpmath.mpf(sp.Rational(x).p) / sp.Rational(x).q for x in pt))
            M = min(bs)
            if not (M <= 0 or M * M > k2l or M > r):
                continue
            at = dict(zip(syms, pt))
            Me = sp.Min(*(b.subs(at) for b in exprs[:3]))
            checks = {"no admissible delta (min of the bounds <= 0)": constant_sign(Me),
                      "V not positive definite: (delta/k)^2 > lambda_min(B) near delta = min": constant_sign(exprs[3].subs(at) - Me ** 2),
                      "eq:dotV's first coefficient > 0 near delta = min": constant_sign(exprs[4].subs(at) - Me)}
            why = [w for w, s in checks.items() if s is not None and (s < 0 or (s == 0 and w.startswith("no")))]
            if why:
                return {"n": n, "k": pt[0], "m": pt[1], "mu_hat": pt[2], "C_f": pt[3], "min_bound": Me,
                        "lambda_min_B_k2": exprs[3].subs(at), "first_root": exprs[4].subs(at), "why": why[0]}
    return None


def decide_delta_bounds(cfg: RunConfig, bounds: tuple[sp.Expr, ...]) -> Decision:
    """Does every delta with 0 < delta < min(bounds) make V positive definite (A_sh = k I) and eq:dotV's
    first coefficient -mu/m + (delta/k)(1 + C_f/(2m)) negative, for all k, m, mu_hat > 0, C_f >= 0, n >= 2?

    Sufficient tests (sympy): every bound > 0; a pair with b_i b_j <= k^2 lambda_min(B); a bound <= the
    first coefficient's root. For symbolic n first, then for each n = 2..N; where they do not decide,
    a grid of constants is searched for a counterexample; none found means undetermined, never fails.

    Paper: eq:delta_cond, eq:Vcoerc.
    """
    ok, root = delta_lemmas()
    scope_g = "general n (Schur complement for q = 2, 3 symbolic; bound algebra with c = cos(pi/n)); A_sh = k I"
    if not ok:
        return Decision(None, "the Schur-complement or first-coefficient lemma did not verify", scope_g, Strength.PROOF)
    n = SYMBOLS["n"]
    k2lam = SYMBOLS["k"] ** 2 * lambda_min_kI(n)
    pair, first = pair_bounds_positivity(bounds, k2lam), first_bound(bounds, root)
    names = ("bound1", "bound2", "bound3")
    if all(_positive(b) for b in bounds) and pair is not None and first is not None:
        return Decision(True, f"V > 0 iff (delta/k)^2 < lambda_min(B) (Schur); {names[pair[0]]} * {names[pair[1]]} <= "
                        f"k^2 lambda_min(B) = (k^3/m)(2 - 2cos(pi/n)) for every n, so delta^2/k^2 < lambda_min(B); "
                        f"{names[first]} <= {root}, the root of eq:dotV's first coefficient, which is increasing "
                        "in delta. (For non-scalar A_sh, V can fail to be positive definite: see stmt:lambda-min-B.)",
                        scope_g, Strength.PROOF)
    bad, unknown = [], []
    for nn in n_range(cfg):
        bs = tuple(b.subs(n, nn) for b in bounds)
        kl = k2lam.subs(n, nn)
        if all(_positive(b) for b in bs) and pair_bounds_positivity(bs, kl) is not None \
                and first_bound(bs, root) is not None:
            continue
        cex = _delta_counterexample(bounds, nn, k2lam, root)
        (bad if cex else unknown).append(cex or nn)
        if cex:
            break                       # one exact counterexample settles it
    scope = f"{n_scope(cfg)} exactly, all k, m, mu_hat > 0, C_f >= 0; A_sh = k I"
    if bad:
        c = bad[0]
        return Decision(False, f"at n = {c['n']}, k = {c['k']}, m = {c['m']}, "
                        f"mu_hat = {c['mu_hat']}, C_f = {c['C_f']} (min of the bounds {sp.N(c['min_bound'], 6)}): "
                        f"{c['why']}", scope, Strength.PROOF, c)
    if unknown:
        return Decision(None, f"the sufficient tests do not decide n = {unknown}, and no counterexample was found on "
                        "the grid of constants", scope, Strength.FINITE)
    return Decision(True, f"for each n = 2..{n_range(cfg).stop - 1}: every bound > 0, a pair of bounds with b_i b_j <= "
                    "k^2 lambda_min(B) (so V > 0 by Schur), and a bound <= the root of eq:dotV's first coefficient; "
                    "no general-n argument for this form", scope, Strength.FINITE)


def first_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """The coefficient of ||z'||^2 that the term estimates of eq:dotV give (Young weight eps; the paper's eps = 1)."""
    return sp.expand(dotV_majorant(eps)).coeff(Y, 2).subs(DELTA, delta)


def second_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1), lam: sp.Expr = LAM) -> sp.Expr:
    """The coefficient of ||z||^2 that the term estimates of eq:dotV give (Young weight eps; the paper's eps = 1)."""
    return sp.expand(dotV_majorant(eps)).coeff(X, 2).subs({DELTA: delta, LAM: lam})


def delta_statement(statement: Judged) -> Judged:
    """The statement of eq:delta_cond that check_delta_cond judges: its own, or (when the check runs for
    eq:Vcoerc, which rests on it) the paper's eq:delta_cond."""
    if statement.statement.id == "eq:delta_cond":
        return statement
    return Judged(paper_statement("eq:delta_cond"))


def check_delta_cond(cfg: RunConfig, statement: Judged) -> Verdict:
    """eq:delta_cond: every delta below the judged bound1, bound2, bound3 makes V positive definite
    (A_sh = k I) and eq:dotV's first coefficient negative.

    Paper: eq:delta_cond, eq:Vcoerc.
    """
    statement = delta_statement(statement)
    parts = ("bound1", "bound2", "bound3")
    return judge(statement, parts, lambda v: decide_delta_bounds(cfg, tuple(v[p] for p in parts)),
                 latex=lambda v: sp.latex(sp.StrictLessThan(sp.Symbol(r"\delta"), sp.Min(*(v[p] for p in parts),
                                                                                    evaluate=False), evaluate=False)),
                 tolerance="none: exact (sympy) for the sufficient tests; counterexamples are confirmed exactly",
                 consequences="eq:Vcoerc holds for A_sh = k I (and A_sh commuting with P P^T).")


# ---------------------------------------------------------------------- V' and eq:dotV
def V_expr(z: sp.Matrix, th: sp.Matrix, B: sp.Matrix, delta: sp.Expr = DELTA, k: sp.Expr = K) -> sp.Expr:
    """V(z, theta) = ||theta||^2/2 + <B z, z>/2 + (delta/k) <z, theta>."""
    return (th.T * th)[0, 0] / 2 + (z.T * B * z)[0, 0] / 2 + delta / k * (z.T * th)[0, 0]


def vdot_first_line_residual(n: int, B: sp.Matrix) -> sp.Expr:
    """d/dt V(z, z') minus the printed first line <z'',z'> + <Bz,z'> + (delta/k)||z'||^2 + (delta/k)<z,z''>."""
    z = functions_of_t("z", n - 1)
    zd, zdd = z.diff(T), z.diff(T, 2)
    printed = (zdd.T * zd)[0, 0] + ((B * z).T * zd)[0, 0] + DELTA / K * (zd.T * zd)[0, 0] + DELTA / K * (z.T * zdd)[0, 0]
    return sp.expand(sp.diff(V_expr(z, zd, B), T) - printed)


def vdot_last_lines_residual(n: int, B: sp.Matrix) -> sp.Expr:
    """Printed line 1 with z'' = Psi - B(z - L) minus the printed last line (Psi, z, z', L free symbols)."""
    q = n - 1
    z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
    zd = sp.Matrix(sp.symbols(f"zd1:{n}", real=True))
    Psi = sp.Matrix(sp.symbols(f"Psi1:{n}", real=True))
    L = sp.Matrix(sp.symbols(f"L1:{n}", real=True))
    zdd = Psi - B * (z - L)
    ip = lambda a, b: (a.T * b)[0, 0]
    line1 = ip(zdd, zd) + ip(B * z, zd) + DELTA / K * ip(zd, zd) + DELTA / K * ip(z, zdd)
    last = (ip(Psi, zd) + ip(B * L, zd) + DELTA / K * ip(B * L, z) + DELTA / K * ip(zd, zd)
            + DELTA / K * ip(z, Psi) - DELTA / K * ip(B * z, z))
    assert q == len(z)
    return sp.expand(line1 - last)


def psi_dot_identity_residual(n: int) -> sp.Expr:
    """<Psi, z'> + (1/m) sum (f(x'_{i+1}) - f(x'_i))(x'_{i+1} - x'_i) with z' = P x' (first estimate's identity)."""
    xd = sp.Matrix(sp.symbols(f"xd1:{n + 1}", real=True))
    zd = projection_matrix(n) * xd
    Psi = sp.Matrix([(f_of(xd[i]) - f_of(xd[i + 1])) / MBAR for i in range(n - 1)])
    rhs = -sum((f_of(xd[i + 1]) - f_of(xd[i])) * (xd[i + 1] - xd[i]) for i in range(n - 1)) / MBAR
    return sp.expand((Psi.T * zd)[0, 0] - rhs)


def dotV_majorant(eps: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """The bound on V' assembled from the term estimates (Young weight eps; the paper's eps = 1):

    <Psi,z'> <= -(mu/m) Y^2; <BL,z'> + (delta/k)<BL,z> <= c_1 (X + Y); (delta/k)||z'||^2 = (delta/k) Y^2;
    (delta/k)<z,Psi> <= (delta/k)(C_f/m) X Y <= (delta/k)(C_f/(2m))(eps X^2 + Y^2/eps);
    -(delta/k)<Bz,z> <= -(delta/k) lambda X^2 (B symmetric).
    """
    return (-MU / MBAR * Y ** 2 + C1 * (X + Y) + DELTA / K * Y ** 2
            + DELTA / K * CF / (2 * MBAR) * (eps * X ** 2 + Y ** 2 / eps) - DELTA / K * LAM * X ** 2)


def _norms(expr: sp.Expr) -> sp.Expr:
    """X, Y renamed ||z||, ||z'|| for printing."""
    return expr.xreplace({X: sp.Symbol(r"\|z\|"), Y: sp.Symbol(r"\|\dot z\|")})


#: the paper's symbols of eq:dotV's parts -> this module's
_DOTV_NAMES = {SYMBOLS["mu_hat"]: MU, SYMBOLS["m"]: MBAR, SYMBOLS["delta"]: DELTA, SYMBOLS["k"]: K, SYMBOLS["C_f"]: CF,
               SYMBOLS["lambda_min"]: LAM}


def dotV_coefficients(statement: Judged | None = None) -> tuple[sp.Expr, sp.Expr]:
    """eq:dotV's judged coefficients of ||z'||^2 and ||z||^2 (default: as printed), in this module's symbols."""
    j = statement if statement is not None else Judged(paper_statement("eq:dotV"))
    return tuple(j.value(p).xreplace(_DOTV_NAMES) for p in ("coef_dz", "coef_z"))


def printed_dotV() -> sp.Expr:
    """The right-hand side of eq:dotV as printed (its coefficients from the registry)."""
    a, b = dotV_coefficients()
    return a * Y ** 2 + b * X ** 2 + C1 * (Y + X)


def dotV_attained() -> tuple[sp.Expr, sp.Expr]:
    """Coefficients V' attains, for n = 2, L = 0 and f = mu u (which satisfies (A3), (A4) with equality):
    at z = 0 (the ||z'||^2 coefficient) and at z' = 0, x' = 0 (the ||z||^2 one), from the printed last
    line of V' (vdot_last_lines_residual verifies it). No bound of eq:dotV's form can have smaller ones."""
    zs, zds = sp.symbols("zs zds", real=True)
    lam = LAM                                      # n = 2: B = 2k/m is its own smallest eigenvalue
    psi = -MU / MBAR * zds                         # (f(x_1') - f(x_2'))/m with f = mu u and z' = x_1' - x_2'
    vdot = lambda z, zd, ps: ps * zd + DELTA / K * zd ** 2 + DELTA / K * z * ps - DELTA / K * lam * z ** 2
    return (sp.expand(vdot(0, zds, psi) / zds ** 2), sp.expand(vdot(zs, 0, 0) / zs ** 2))


def dotV_derivation_failures(cfg: RunConfig) -> list[str]:
    """The steps of V''s computation and term estimates that fail (none: the derivation is right)."""
    return list(_dotV_derivation_failures(n_range(cfg).stop - 1))


@functools.lru_cache(maxsize=4)
def _dotV_derivation_failures(n_top: int) -> tuple[str, ...]:
    bad = []
    for n in range(2, n_top + 1):
        B = K * PPT(n) / MBAR                    # A_sh = k I: B symmetric
        if vdot_last_lines_residual(n, symmetric_symbols(n - 1, "b") if n <= 5 else B) != 0:
            bad.append(f"last lines n={n}")
        if psi_dot_identity_residual(n) != 0:
            bad.append(f"<Psi,z'> identity n={n}")
        if n <= CHAIN_RULE_MAX_N and vdot_first_line_residual(n, B) != 0:
            bad.append(f"first line n={n}")
    # (A4) restricted to one coordinate: <F(v) - F(w), v - w> with v = w + h e_i is (f(w_i + h) - f(w_i)) h
    w, h = sp.symbols("w h", real=True)
    scalar_A4 = sp.expand((f_of(w + h) - f_of(w)) * h - (f_of(w + h) - f_of(w)) * ((w + h) - w)) == 0
    # Young: (C_f/m) X Y <= (C_f/(2m))(X^2 + Y^2) since the difference is (C_f/(2m))(X - Y)^2
    young = sp.factor(CF / (2 * MBAR) * (X ** 2 + Y ** 2) - CF / MBAR * X * Y) == CF * (X - Y) ** 2 / (2 * MBAR)
    # the first line needs B symmetric: with the non-commuting SPD A_sh of stmt:lambda-min-B it fails
    Bns = PPT(3) * sp.Matrix([[10, 3], [3, 1]]) / MBAR
    nonsym = vdot_first_line_residual(3, Bns) != 0
    return tuple(bad + [name for name, ok in (("scalar (A4)", scalar_A4), ("Young", young),
                                              ("non-symmetric B detected", nonsym)) if not ok])


def decide_dotV(cfg: RunConfig, coef_dz: sp.Expr, coef_z: sp.Expr) -> Decision:
    """Is each judged coefficient at least what the term estimates give (then the bound holds), and is
    neither below what V' attains (then it is false)?  Between the two: undetermined.

    Paper: eq:dotV.
    """
    scope = (f"{n_scope(cfg)} for the substitution of z'' (symbolic symmetric B for n <= 5, B = k P P^T/m above) "
             f"and the <Psi,z'> identity; the chain rule (first line) on generic functions for n <= {CHAIN_RULE_MAX_N}; "
             "symbolic constants for the assembly; A_sh = k I")
    bad = dotV_derivation_failures(cfg)
    if bad:
        return Decision(None, f"the derivation of V' did not verify: {bad}", scope, Strength.FINITE)
    derived = (first_coefficient(), second_coefficient())
    attained = dotV_attained()
    for name, judged, d, att in zip(("coef_dz", "coef_z"), (coef_dz, coef_z), derived, attained):
        ok, w = nonnegative_or_witness(judged - att)
        if ok is False:
            return Decision(False, f"{name} is below {att}, the coefficient V' attains for n = 2, f = mu u, L = 0 (at "
                            f"z = 0, resp. z' = 0), at {w}", scope, Strength.FINITE, {"part": name, "attained": str(att), **w})
        ok, w = nonnegative_or_witness(judged - d)
        if ok is not True:
            return Decision(None, f"{name} is not shown >= {d}, what the term estimates give", scope, Strength.FINITE)
    return Decision(True, "the three printed lines agree exactly; <Psi,z'> = -(1/m) sum (f(x'_{i+1})-f(x'_i))(x'_{i+1}-x'_i) "
                    "<= -(mu/m)||z'||^2 by (A4) in one coordinate; Cauchy-Schwarz with |f(a)-f(b)| <= C_f|a-b| and "
                    "Young (difference (C_f/2m)(X-Y)^2) give <Psi,z> <= (C_f/2m)(X^2+Y^2); collecting gives "
                    f"coefficients {derived[0]} and {derived[1]}, at most the judged ones. The first line uses "
                    "d/dt <Bz,z>/2 = <Bz,z'>, false for non-symmetric B (residual nonzero for a non-commuting SPD "
                    "A_sh: see stmt:lambda-min-B)", scope, Strength.FINITE)


def check_dotV(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """The computation of V' (the three printed lines), the term estimates and eq:dotV's two coefficients.

    Paper: eq:dotV and the align* before it (lemma:stiff_dissip's proof).
    """
    j = statement if statement is not None else Judged(paper_statement("eq:dotV"))
    return judge(j, ("coef_dz", "coef_z"),
                 lambda v: decide_dotV(cfg, v["coef_dz"].xreplace(_DOTV_NAMES), v["coef_z"].xreplace(_DOTV_NAMES)),
                 latex=lambda v: sp.latex(sp.LessThan(sp.Symbol(r"\dot{\mathcal V}"), _norms(
                     v["coef_dz"] * Y ** 2 + v["coef_z"] * X ** 2 + C1 * (Y + X)))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:Vsteep, hyp:stiffbody's threshold and lemma:stiff_dissip rest on it.")


def check_vsteep(cfg: RunConfig) -> Verdict:
    """eq:Vsteep and K_1 = {V' >= -1}: V' depends on the full velocity x', not only on (z, z').

    Paper: eq:Vsteep, eq:Vcoerc and the definition of K_1 (lemma:stiff_dissip's proof).
    """
    # V' = <Psi(t,x'), z' + (delta/k) z> + (terms in z, z', L): two velocities with the same z' = P x'
    # but different Psi give different V' at the same (z, z')
    f = lambda u: u + sp.sin(u) / 2            # strongly monotone (mu = 1/2), Lipschitz (C_f = 3/2)
    psi_a = (f(sp.Integer(0)) - f(sp.Integer(1)))   # x' = (0, 1), m = 1
    psi_b = (f(sp.Integer(1)) - f(sp.Integer(2)))   # x' = (1, 2): same z' = 1
    depends = sp.simplify(psi_a - psi_b) != 0 and sp.N(psi_a - psi_b, 30) != 0
    # the majorant W(X, Y) of eq:dotV with negative quadratic coefficients a, b -> -infinity; on the circle
    # X^2 + Y^2 = r^2, W <= -gamma r^2 + c_1 sqrt(2) r with gamma = min(-a, -b) > 0
    gamma, r = sp.symbols("gamma r", positive=True)
    W_radial = -gamma * r ** 2 + C1 * sp.sqrt(2) * r
    to_minus_inf = sp.limit(W_radial, r, sp.oo) == -sp.oo
    R = max(sp.solve(sp.Eq(W_radial, -1), r), key=lambda e: sp.N(e.subs({gamma: 1, C1: 1})))
    ok_fix = to_minus_inf and sp.simplify(W_radial.subs(r, R) + 1) == 0
    status = Status.GAP if depends and ok_fix else (Status.HOLDS if not depends else Status.FAILS)
    return Verdict(
        status=status,
        scope="n = 2, f(u) = u + sin(u)/2 (satisfies (A1)-(A4) and (A6)'s Lipschitz bound), exact; symbolic majorant",
        evidence=(f"Psi at x' = (0,1) and (1,2) (same z' = 1) differ by {tex(sp.simplify(psi_a - psi_b))} != 0, so "
                  "V'(z, theta) is not a function of (z, theta) and K_1 = {V' >= -1} is not defined as written; "
                  "replacing V' by the majorant W of eq:dotV (a function of ||z||, ||theta|| only) repairs it: "
                  f"W -> -infinity, {{W >= -1}} lies in the ball of radius {tex(R)}, and V' <= W gives forward invariance "
                  "of {V <= M_1} and the entry time t~0"),
        printed=r"K_1=\{(z,\theta)\colon \dot{\mathcal V}(z,\theta)\ge -1\}",
        corrected=r"K_1=\{(z,\theta)\colon W(\|z\|,\|\theta\|)\ge -1\},\ " + sp.latex(
            sp.Eq(sp.Symbol("W"), _norms(printed_dotV()))),
        consequences=("this step of lemma:stiff_dissip is repaired by defining K_1 through the majorant of eq:dotV; "
                      "the lemma's other gap (A_sh must commute with P P^T, eq:Vcoerc) remains."),
    )
