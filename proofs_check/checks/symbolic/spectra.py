"""Spectra used in Section 7: the eigenvalues of P P^T and lambda_min of B = P P^T A_sh / m.

The general-n argument is the closed-form eigenvector v_j = (sin(i j pi / n))_i: the interior rows of
P P^T v = lambda v are a trig identity in a symbolic index i, the first row uses sin 0 = 0 and the last
row holds iff sin(n theta) = 0. The concrete check compares, for every n, the candidate values with
the roots of the characteristic polynomial exactly (minimal polynomials, exact remainders).

Paper: stmt:eig-PPT, stmt:lambda-min-B (Section 7, after eq:delta_cond), lemma:stiff_dissip.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import mpmath
import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import projection_matrix
from proofs_check.results import Status
from proofs_check.checks.symbolic.structure import is_zero, n_range, n_scope, spd_integer_matrix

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


def printed_eig(j: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The printed eigenvalues 2 - 2 cos(j pi / (n-1)), j = 1..n-1."""
    return 2 - 2 * sp.cos(j * sp.pi / (n - 1))


def true_eig(j: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The corrected eigenvalues 2 - 2 cos(j pi / n), j = 1..n-1."""
    return 2 - 2 * sp.cos(j * sp.pi / n)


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


def check_eig_PPT(cfg: RunConfig) -> Verdict:
    """stmt:eig-PPT: the eigenvalues of P P^T are 2 - 2cos(j pi/(n-1)) (printed) -- they are 2 - 2cos(j pi/n).

    Paper: stmt:eig-PPT (Section 7, citing Gregory-Karney Example 7.4).
    """
    printed_bad = [n for n in n_range(cfg) if not eig_formula_holds(printed_eig, n)]
    true_bad = [n for n in n_range(cfg) if not eig_formula_holds(true_eig, n)]
    gen_true, _ = general_n_eigen(lambda j, n: j * sp.pi / n)
    gen_printed, last_printed = general_n_eigen(lambda j, n: j * sp.pi / (n - 1))
    j, n = sp.symbols("j n", integer=True, positive=True)
    lam = sp.Symbol(r"\lambda_j")
    misprint = bool(printed_bad) and not true_bad and gen_true and not gen_printed
    return Verdict(
        status=Status.MISPRINT if misprint else (Status.HOLDS if not printed_bad else Status.FAILS),
        scope=f"general n (eigenvectors sin(i j pi/n), generic row i and boundary rows) and {n_scope(cfg)} "
              "(exact: minimal polynomials divide the characteristic polynomial, candidates distinct)",
        evidence=(f"the printed values are not the spectrum for n = {printed_bad} (e.g. n = 2: P P^T = (2), "
                  "printed 4); 2 - 2cos(j pi/n) is the spectrum for every n checked, and for general n "
                  "v_j = (sin(i j pi/n)) satisfies every row; with theta = j pi/(n-1) the last row leaves "
                  f"{last_printed} != 0; the index is shifted by one)"),
        printed=sp.latex(sp.Eq(lam, printed_eig(j, n))),
        corrected=sp.latex(sp.Eq(lam, true_eig(j, n))),
        consequences=("stmt:lambda-min-B, eq:delta_cond (its third bound already uses cos(pi/n)), hyp:stiffbody "
                      "and eq:dotV depend on lambda_min(P P^T) = 2 - 2cos(pi/n) < 2 - 2cos(pi/(n-1)): "
                      "the printed lambda_min bound and the printed (A6) threshold are too large."),
        details={"printed_fails_for_n": printed_bad, "true_fails_for_n": true_bad},
    )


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
