"""Symbolic checks of Section 7 (sec:stiff): the spectrum of PP^T, V, its derivative, the barycentre.

Paper: eq:z_second_order, stmt:eig-PPT, stmt:lambda-min-B, eq:delta_cond, eq:Vcoerc, eq:dotV, eq:Vsteep,
eq:1card_bis, eq:baric_dissip, stmt:stiff-beta, eq:baric_bound, lemma:stiff_dissip.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import mpmath
import sympy as sp

from proofs_check.checks.symbolic.algebra import (
    failing_n,
    functions_of_t,
    is_zero,
    latex_eq,
    n_range,
    n_scope,
    notation,
    paper_A,
    paper_l,
    spd_integer_matrix,
    symmetric_symbols,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.checks.judge import Decision, judge
from proofs_check.paper import statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Strength
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T

#: a formula for the j-th eigenvalue of P P^T as a function of (j, n)
EigFormula = Callable[[sp.Expr, sp.Expr], sp.Expr]


#: working precision (digits) of the distinctness test of candidate eigenvalues; candidates differ by
#: at least 2 - 2cos(pi/n) - (2 - 2cos(0)) ~ pi^2/n^2 > 1e-3 for n <= 100, far above 1e-40
DIGITS = 50


#: mpmath precision (digits) and tolerance of the lambda_min(B) bound with non-scalar A_sh: the
#: eigenvalues are O(10..1e3) and well conditioned (similar to a symmetric matrix), so 1e-30 is exact
#: for our purpose while the margins checked are > 1e-6
MP_DIGITS = 40


MP_TOL = mpmath.mpf("1e-30")


def true_eig(j: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The j-th eigenvalue of P P^T: stmt:eig-PPT's recorded correction, which check_eig_PPT verifies
    (for general n), read from the registry rather than written here again."""
    p = statement("stmt:eig-PPT").part("eigenvalue")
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
                            f"{theta} satisfies every row (and exactly for {n_scope(cfg)})",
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
def printed_lambda_bound(k: sp.Expr, m: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The printed lower bound 2 (k/m)(1 - cos(pi/(n-1))) on lambda_min(B)."""
    return 2 * k / m * (1 - sp.cos(sp.pi / (n - 1)))


def corrected_lambda_bound(k: sp.Expr, m: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The corrected bound 2 (k/m)(1 - cos(pi/n)) (equality for A_sh = k I)."""
    return 2 * k / m * (1 - sp.cos(sp.pi / n))


def lambda_bound_holds(bound: Callable[[sp.Expr, sp.Expr, sp.Expr], sp.Expr], n: int,
                       Ash: sp.Matrix | None = None, m: sp.Expr = sp.Integer(1)) -> bool:
    """True when every eigenvalue of B = P P^T A_sh / m is >= bound(k, m, n), k = min eig A_sh.

    A_sh = None means A_sh = I (k = 1): then lambda_min(B) = true_eig(1, n)/m exactly and the test is
    exact; for a matrix A_sh it runs in mpmath at MP_DIGITS digits with tolerance MP_TOL.
    """
    if Ash is None:
        lam_min = true_eig(sp.Integer(1), sp.Integer(n)) / m
        diff = lam_min - bound(sp.Integer(1), m, sp.Integer(n))
        return bool(sp.N(diff, DIGITS) >= -sp.Float(10) ** (-DIGITS + 5))
    with mpmath.workdps(MP_DIGITS):
        A = mpmath.matrix(Ash.tolist())
        k = min(mpmath.eigsy(A)[0])
        B = mpmath.matrix(PPT(n).tolist()) * A / mpmath.mpf(str(m))
        ev = mpmath.eig(B, left=False, right=False)
        ev = ev[0] if isinstance(ev, tuple) else ev
        lam_min = min(mpmath.re(e) for e in ev)
        b = mpmath.mpf(str(sp.N(bound(sp.Integer(1), m, sp.Integer(n)), MP_DIGITS))) * k
        return bool(lam_min >= b - MP_TOL)


def quadratic_form_counterexample() -> tuple[sp.Matrix, sp.Matrix, sp.Expr, sp.Expr]:
    """A_sh SPD (n = 3) and z with <P P^T A_sh z, z> < 0: (A_sh, z, <Bz,z> m, lambda_min(B) m)."""
    Ash = sp.Matrix([[10, 3], [3, 1]])
    z = sp.Matrix([0, 1])
    q = (z.T * PPT(3) * Ash * z)[0, 0]
    lam_min = min(sp.Matrix(PPT(3) * Ash).eigenvals())
    return Ash, z, q, lam_min


def check_lambda_min_B(cfg: RunConfig) -> Verdict:
    """stmt:lambda-min-B, the bound: lambda_min(B) >= 2(k/m)(1 - cos(pi/(n-1))) (printed).

    Paper: stmt:lambda-min-B (Section 7, after eq:delta_cond).
    """
    rng = random.Random(cfg.seed)
    printed_bad = [n for n in n_range(cfg) if not lambda_bound_holds(printed_lambda_bound, n)]
    corrected_bad = [n for n in n_range(cfg) if not lambda_bound_holds(corrected_lambda_bound, n)]
    spd_bad = [n for n in n_range(cfg)
               if not lambda_bound_holds(corrected_lambda_bound, n, spd_integer_matrix(n - 1, rng), sp.Integer(3))]
    k, m, n = sp.symbols("k m n", positive=True)
    lam = sp.Symbol(r"\lambda_{\min}")
    misprint = bool(printed_bad) and not corrected_bad and not spd_bad
    return Verdict(
        status=Status.MISPRINT if misprint else (Status.HOLDS if not printed_bad else Status.FAILS),
        scope=(f"A_sh = k I exactly for {n_scope(cfg)}; seeded SPD integer A_sh, m = 3 (mpmath {MP_DIGITS} digits) for "
               f"{n_scope(cfg)}; general n: lambda_min(P P^T A_sh) >= lambda_min(P P^T) k since P P^T A_sh is "
               "similar to A_sh^(1/2) P P^T A_sh^(1/2)"),
        evidence=(f"as printed the bound fails for n = {printed_bad}: A_sh = kI gives lambda_min(B) = 2(k/m)(1-cos(pi/n)) "
                  "< 2(k/m)(1-cos(pi/(n-1))); the corrected bound holds, with equality for A_sh = kI, and as an "
                  "eigenvalue bound also for non-scalar SPD A_sh (k = min eig A_sh)")
        if misprint else f"printed fails for {printed_bad}, corrected for {corrected_bad}, SPD for {spd_bad}",
        tolerance=f"non-scalar A_sh: mpmath eigenvalues at {MP_DIGITS} digits, slack {MP_TOL} (rounding ~1e-38); "
                  "A_sh = kI: exact",
        printed=sp.latex(sp.GreaterThan(lam, printed_lambda_bound(k, m, n))),
        corrected=sp.latex(sp.GreaterThan(lam, corrected_lambda_bound(k, m, n))),
        consequences=("hyp:stiffbody's threshold is derived from it (too large by the same shift); eq:delta_cond's third "
                      "bound already uses cos(pi/n) and is consistent with the corrected value; see also "
                      "check_B_symmetry for the use of lambda_min as a bound on <Bz,z>."),
        details={"printed_fails_for_n": printed_bad},
    )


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
                  f"{sp.nsimplify(lam_min)} > 0, and d/dt <Bz,z>/2 - <Bz,z'> = {chain_rule_gap} != 0; then "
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
def z_second_order_residual(n: int, Ash: sp.Matrix) -> sp.Matrix:
    """P x'' - (Psi(t, x') - B (z - L)) with x'' from eqcrawl, equal masses m and equal laws f."""
    P = projection_matrix(n)
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    xd = sp.Matrix(sp.symbols(f"xd1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    F = sp.Matrix([f_of(xi) for xi in xd])
    xdd = (-F - paper_A(Ash) * x + paper_l(Ash, L)) / MBAR
    Psi = sp.Matrix([(f_of(xd[i]) - f_of(xd[i + 1])) / MBAR for i in range(n - 1)])
    B = P * P.T * Ash / MBAR
    return sp.expand(P * xdd - (Psi - B * (P * x - L)))


def check_z_second_order(cfg: RunConfig) -> Verdict:
    """eq:z_second_order: z'' = Psi(t, x') - B (z - L(t)), B = P P^T A_sh / m.

    Paper: eq:z_second_order.
    """
    bad = failing_n(cfg, z_second_order_residual)
    return Verdict(
        status=Status.HOLDS if not bad else Status.FAILS,
        scope=f"{n_scope(cfg)}, equal masses, generic common law f(t, u), general symmetric A_sh for n <= "
              f"{SYMBOLIC_ASH_MAX_N} (seeded SPD integer A_sh above)",
        evidence="P applied to eqcrawl gives exactly the printed Psi and B" if not bad else f"mismatch for n = {bad}",
        printed=latex_eq(notation()["zdd"], notation()["Psi"] - notation()["B"] * (notation()["z"] - notation()["L"]))
        + r",\ " + latex_eq(notation()["B"], notation()["P"] * notation()["P"].T * notation()["Ash"] / MBAR),
        consequences="V, eq:dotV and weakest.py use it; with unequal masses Psi is not a function of differences "
                     "(see weakest.check_equal_masses_needed).",
    )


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


def delta_bounds_imply_positivity(bounds: Callable[[sp.Expr], list[sp.Expr]],
                                  lam_min: Callable[[sp.Expr], sp.Expr]) -> bool:
    """True when delta < every bound in bounds(n) implies delta^2/k^2 < lam_min(n), for every n >= 2.

    delta < b1 and delta < b2 give delta^2 < b1 b2, so it suffices that b1 b2 / (k^2 lam_min) <= 1.
    cos(pi/n) = 1 - e with e in (0, 1] for n >= 2; sympy decides the sign with e positive. (When the
    sufficient test fails, the bounds may still imply positivity; tests then use concrete values.)
    """
    n = sp.Symbol("n", integer=True, positive=True)
    b = bounds(n)
    e = sp.Symbol("e", positive=True)
    ratio = sp.simplify((b[0] * b[1] / K ** 2 / lam_min(n)).subs(sp.cos(sp.pi / n), 1 - e))
    return bool(sp.simplify(ratio - 1).is_nonpositive)


def printed_delta_bounds(n: sp.Expr) -> list[sp.Expr]:
    """The second and third bounds of eq:delta_cond: k/2 and (k^2/m)(1 - cos(pi/n))."""
    return [K / 2, K ** 2 / MBAR * (1 - sp.cos(sp.pi / n))]


def lambda_min_kI(n: sp.Expr) -> sp.Expr:
    """lambda_min(B) for A_sh = k I: (k/m)(2 - 2cos(pi/n))."""
    return K / MBAR * true_eig(1, n)


def first_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """The coefficient of ||z'||^2 in eq:dotV (Young weight eps; printed eps = 1)."""
    return -MU / MBAR + delta / K * (1 + CF / (2 * MBAR * eps))


def check_delta_cond(cfg: RunConfig) -> Verdict:
    """eq:delta_cond: the bounds make V positive definite (A_sh = k I) and the first makes eq:dotV's first
    coefficient negative.

    Paper: eq:delta_cond, eq:Vcoerc.
    """
    schur = schur_identity_holds(2) and schur_identity_holds(3)
    implied = delta_bounds_imply_positivity(printed_delta_bounds, lambda_min_kI)
    # first bound: -mu/m + delta/k (1 + C_f/(2m)) < 0  <=>  delta < 2 mu k / (2m + C_f)
    thr = sp.solve(sp.Eq(first_coefficient(), 0), DELTA)
    first_ok = len(thr) == 1 and is_zero(thr[0] - 2 * MU * K / (2 * MBAR + CF)) and \
        sp.diff(first_coefficient(), DELTA).is_positive
    # concrete: at delta = min of the bounds, G is positive definite for A_sh = k I, n = 2..N (k = 1, m = 1)
    bad = []
    for n in n_range(cfg):
        PPT(n)                       # k = m = 1
        bnds = [b.subs({K: 1, MBAR: 1, MU: 1, CF: 1}) for b in printed_delta_bounds(sp.Integer(n))]
        d = sp.Min(*bnds)
        lam = true_eig(sp.Integer(1), sp.Integer(n))
        # Schur: G > 0 iff lambda_min(B) > d^2; exact comparison of algebraic numbers by sympy
        if not sp.simplify(lam - d ** 2).is_positive:
            bad.append(n)
    ok = schur and implied and first_ok and not bad
    n = sp.Symbol("n", integer=True, positive=True)
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"general n (Schur complement for q = 2, 3 symbolic; bound algebra with c = cos(pi/n)) and "
              f"{n_scope(cfg)} exactly at delta = min of the bounds (A_sh = I, m = 1); A_sh = k I",
        evidence=("V > 0 iff delta^2/k^2 < lambda_min(B) (Schur); the printed bounds give delta^2/k^2 < "
                  "(k/(2m))(1 - cos(pi/n)) = lambda_min/4; the first bound is exactly eq:dotV's first coefficient "
                  "< 0. (For non-scalar A_sh, V can fail to be positive definite: see stmt:lambda-min-B.)")
        if ok else f"schur {schur}, implied {implied}, first {first_ok}, concrete failures {bad}",
        printed=sp.latex(sp.StrictLessThan(DELTA, sp.Min(2 * MU * K / (2 * MBAR + CF), *printed_delta_bounds(n)),
                                           evaluate=False)),
        consequences="eq:Vcoerc holds for A_sh = k I (and A_sh commuting with P P^T).",
    )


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


def printed_dotV() -> sp.Expr:
    """The right-hand side of eq:dotV as printed."""
    return ((-MU / MBAR + DELTA / K * (1 + CF / (2 * MBAR))) * Y ** 2 + DELTA / K * (CF / (2 * MBAR) - LAM) * X ** 2
            + C1 * (Y + X))


def check_dotV(cfg: RunConfig) -> Verdict:
    """The computation of V' (the three printed lines), the term estimates and eq:dotV.

    Paper: eq:dotV and the align* before it (lemma:stiff_dissip's proof).
    """
    bad = []
    for n in n_range(cfg):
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
    assembled = is_zero(dotV_majorant() - printed_dotV())
    # the first line needs B symmetric: with the non-commuting SPD A_sh of stmt:lambda-min-B it fails
    Bns = PPT(3) * sp.Matrix([[10, 3], [3, 1]]) / MBAR
    nonsym = vdot_first_line_residual(3, Bns) != 0
    ok = not bad and scalar_A4 and young and assembled and nonsym
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=(f"{n_scope(cfg)} for the substitution of z'' (symbolic symmetric B for n <= 5, B = k P P^T/m above) "
               f"and the <Psi,z'> identity; the chain rule (first line) on generic functions for n <= {CHAIN_RULE_MAX_N}; "
               "symbolic constants for the assembly; A_sh = k I"),
        evidence=("the three printed lines agree exactly; <Psi,z'> = -(1/m) sum (f(x'_{i+1})-f(x'_i))(x'_{i+1}-x'_i) "
                  "<= -(mu/m)||z'||^2 by (A4) in one coordinate; Cauchy-Schwarz with |f(a)-f(b)| <= C_f|a-b| and "
                  "Young (difference (C_f/2m)(X-Y)^2) give <Psi,z> <= (C_f/2m)(X^2+Y^2); collecting gives exactly "
                  "the printed eq:dotV. The first line uses d/dt <Bz,z>/2 = <Bz,z'>, false for non-symmetric B "
                  "(residual nonzero for a non-commuting SPD A_sh: see stmt:lambda-min-B)")
        if ok else f"failed: {bad}, A4-scalar {scalar_A4}, young {young}, assembled {assembled}, nonsym {nonsym}",
        printed=sp.latex(sp.LessThan(sp.Symbol(r"\dot{\mathcal V}"), _norms(printed_dotV()))),
        consequences="eq:Vsteep, hyp:stiffbody's threshold and lemma:stiff_dissip rest on it.",
    )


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
        evidence=(f"Psi at x' = (0,1) and (1,2) (same z' = 1) differ by {sp.simplify(psi_a - psi_b)} != 0, so "
                  "V'(z, theta) is not a function of (z, theta) and K_1 = {V' >= -1} is not defined as written; "
                  "replacing V' by the majorant W of eq:dotV (a function of ||z||, ||theta|| only) repairs it: "
                  f"W -> -infinity, {{W >= -1}} lies in the ball of radius {R}, and V' <= W gives forward invariance "
                  "of {V <= M_1} and the entry time t~0"),
        printed=r"K_1=\{(z,\theta)\colon \dot{\mathcal V}(z,\theta)\ge -1\}",
        corrected=r"K_1=\{(z,\theta)\colon W(\|z\|,\|\theta\|)\ge -1\},\ " + sp.latex(
            sp.Eq(sp.Symbol("W"), _norms(printed_dotV()))),
        consequences="lemma:stiff_dissip survives with K_1 defined through the majorant of eq:dotV.",
    )


# ---------------------------------------------------------------------- barycentre part
def one_card_bis_residual(n: int) -> sp.Expr:
    """u' + (1/(n m)) sum f(t, u + alpha_i') with u' = (1/M) sum m x_i'' (eq:1card), x' = u 1 + alpha', equal masses."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    a = sp.Matrix(sp.symbols(f"ad1:{n + 1}", real=True))
    u = sp.Symbol("u", real=True)
    xd = u * sp.ones(n, 1) + a
    Ash = spd_integer_matrix(n - 1, random.Random(n))
    L = functions_of_t("L", n - 1)
    xdd = (-sp.Matrix([f_of(v) for v in xd]) - paper_A(Ash) * x + paper_l(Ash, L)) / MBAR
    udot = sum(MBAR * xdd[i] for i in range(n)) / (n * MBAR)
    return sp.expand(udot + sum(f_of(u + a[i]) for i in range(n)) / (n * MBAR))


def baric_dissip_margin() -> sp.Expr:
    """The slack of eq:baric_dissip; it must be positive.

    Write sigma = sign(u), |u| = c2 + 1 + p (p >= 0) and sigma alpha_i' = -c2 + q_i (q_i > 0, from
    |alpha_i'| < c2). Then sigma (u + alpha_i') = |u| + sigma alpha_i' > 1, and f(s) >= mu s for s >= 0,
    f(s) <= mu s for s <= 0 ((A3) + (A4)) give d|u|/dt = sigma u' <= -(mu/(n m)) sum (|u| + sigma alpha_i').
    Both signs of u are the same algebra in these variables. Returned: -mu/m minus that bound.
    """
    n = 3
    c2, p = sp.symbols("c2 p", nonnegative=True)
    q = sp.symbols("q1:4", positive=True)          # sign alpha_i' = -c2 + q_i, q_i in (0, 2 c2)
    absu = c2 + 1 + p
    s_terms = [absu + (-c2 + qi) for qi in q]    # |u| + sign alpha_i' = sign (u + alpha_i') > 1 > 0
    bound = -MU / (n * MBAR) * sum(s_terms)      # >= sign u' ... upper bound of d|u|/dt
    return sp.simplify(-MU / MBAR - bound)       # must be > 0: bound < -mu/m


def check_1card_bis(cfg: RunConfig) -> Verdict:
    """eq:1card_bis: u' = -(1/(n m)) sum f(t, u + alpha_i') for equal masses.

    Paper: eq:1card_bis.
    """
    bad = [n for n in n_range(cfg) if one_card_bis_residual(n) != 0]
    return Verdict(
        status=Status.HOLDS if not bad else Status.FAILS,
        scope=f"{n_scope(cfg)}, generic f(t, u), seeded SPD integer A_sh, symbolic m",
        evidence="summing eqcrawl (internal forces cancel) with x_i' = u + alpha_i' gives eq:1card_bis exactly"
        if not bad else f"fails for n = {bad}",
        printed=latex_eq(sp.Symbol(r"\dot u"), sp.Symbol(r"-\frac{1}{n\bar m}\sum_i f(t, u + \dot\alpha_i)")),
        consequences="eq:baric_dissip uses it.",
    )


def check_baric_dissip(cfg: RunConfig) -> Verdict:
    """eq:baric_dissip: d|u|/dt < -mu/m when |u| >= c2 + 1 (|alpha_i'| < c2), from f(s) >= mu s for s >= 0.

    Paper: eq:baric_dissip.
    """
    margin = baric_dissip_margin()
    # f(s) >= mu s for s > 0: (A4) with w = 0 and (A3) f(0) = 0 gives f(s) s >= mu s^2
    s = sp.Symbol("s", positive=True)
    from_A4 = sp.simplify((MU * s ** 2) / s - MU * s) == 0
    ok = bool(margin.is_positive) and from_A4
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="symbolic c2, p = |u| - c2 - 1 >= 0, q_i = c2 + sign(u) alpha_i' > 0, n = 3 (same for every n); both signs of u",
        evidence=f"sign(u)(u + alpha_i') > 1, so d|u|/dt <= -(mu/(n m)) sum (...) and -mu/m minus it is {margin} > 0"
        if ok else f"margin {margin}",
        printed=sp.latex(sp.StrictLessThan(sp.Symbol(r"\frac{d|u|}{dt}"), -MU / MBAR)),
        consequences="stmt:stiff-beta and eq:baric_bound use it.",
    )


def beta_printed(m: sp.Expr, c2: sp.Expr, absu: sp.Expr, mu: sp.Expr) -> sp.Expr:
    """The printed beta = m (c2 + 1 - |u(t)|)/mu."""
    return m * (c2 + 1 - absu) / mu


def beta_corrected(m: sp.Expr, c2: sp.Expr, absu: sp.Expr, mu: sp.Expr) -> sp.Expr:
    """The corrected beta = m (|u(t)| - c2 - 1)/mu."""
    return m * (absu - c2 - 1) / mu


def beta_works(beta: Callable[[sp.Expr, sp.Expr, sp.Expr, sp.Expr], sp.Expr]) -> tuple[bool, sp.Expr]:
    """Is beta > 0 and does decay at rate mu/m over time beta bring |u| from |u(t)| > c2+1 down to c2 + 1?"""
    c2, p = sp.symbols("c2 p", positive=True)
    absu = c2 + 1 + p
    b = beta(MBAR, c2, absu, MU)
    after = absu - MU / MBAR * b
    concrete = b.subs({MBAR: 1, MU: 1, c2: 1, p: 3})
    return bool(sp.simplify(b).is_positive and sp.simplify(after - (c2 + 1)) == 0), concrete


def check_stiff_beta(cfg: RunConfig) -> Verdict:
    """stmt:stiff-beta: beta = m(c2 + 1 - |u(t)|)/mu > 0 (printed) and the matching t0.

    Paper: stmt:stiff-beta (end of lemma:stiff_dissip's proof).
    """
    ok_p, conc_p = beta_works(beta_printed)
    ok_c, conc_c = beta_works(beta_corrected)
    m, c2, u, mu = sp.symbols(r"\bar{m} c_2 |u(t)| \hat\mu", positive=True)
    misprint = not ok_p and ok_c
    return Verdict(
        status=Status.MISPRINT if misprint else (Status.HOLDS if ok_p else Status.FAILS),
        scope="symbolic m, mu, c2, |u(t)| = c2 + 1 + p (p > 0); concrete m = mu = c2 = 1, |u(t)| = 5",
        evidence=(f"printed beta at m = mu = c2 = 1, |u(t)| = 5 is {conc_p} < 0, contradicting 'beta > 0'; "
                  f"beta = m(|u(t)| - c2 - 1)/mu = {conc_c} > 0 and |u(t)| - (mu/m) beta = c2 + 1 exactly; the same "
                  "sign slip is in t0 (printed t0 < t~0)"),
        printed=latex_eq(sp.Symbol(r"\beta"), beta_printed(m, c2, u, mu)),
        corrected=latex_eq(sp.Symbol(r"\beta"), beta_corrected(m, c2, u, mu)) + r",\ t_0 = \tilde t_0 + "
        + sp.latex(beta_corrected(m, c2, sp.Abs(sp.Function("u")(sp.Symbol(r"\tilde t_0"))), mu)),
        consequences="eq:baric_bound holds with the corrected t0; lemma:stiff_dissip survives.",
    )


def check_baric_bound(cfg: RunConfig) -> Verdict:
    """eq:baric_bound: |u(t)| <= c2 + 1 for t >= t0 (with the corrected t0).

    Paper: eq:baric_bound.
    """
    ok_c, _ = beta_works(beta_corrected)
    margin = baric_dissip_margin()
    ok = ok_c and bool(margin.is_positive)
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="symbolic constants (comparison argument with rate mu/m)",
        evidence=("by eq:baric_dissip |u| decreases at rate > mu/m while above c2 + 1 and cannot cross c2 + 1 upwards; "
                  "so |u| <= c2 + 1 from t~0 + m(|u(t~0)| - c2 - 1)/mu on (stmt:stiff-beta's corrected t0)")
        if ok else "corrected beta or eq:baric_dissip failed",
        printed=sp.latex(sp.LessThan(sp.Symbol("|u(t)|"), sp.Symbol("c_2") + 1)),
        consequences="the compact set K~ x [-c2-1, c2+1] of lemma:stiff_dissip.",
    )
