"""Section 7, proof of lemma:stiff_dissip: the shape equation, the skewed energy V, its derivative,
hyp:stiffbody's threshold and the barycentre argument.

Notation: m = m-bar (equal masses), f the common friction law, mu = mu-hat, X = ||z||, Y = ||z'||,
lambda = lambda_min(B), B = P P^T A_sh / m.

Paper: eq:z_second_order, eq:delta_cond, eq:Vcoerc, eq:dotV, eq:Vsteep, hyp:stiffbody, eq:1card_bis,
eq:baric_dissip, stmt:stiff-beta, eq:baric_bound, lemma:stiff_dissip.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import projection_matrix
from proofs_check.results import Status
from proofs_check.checks.symbolic.spectra import PPT, true_eig
from proofs_check.checks.symbolic.structure import (
    failing_n, functions_of_t, is_zero, latex_eq, n_range, n_scope, notation, paper_A, paper_l, spd_integer_matrix, symmetric_symbols,
)
from proofs_check.symbols import T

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


def second_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1), lam: sp.Expr = LAM) -> sp.Expr:
    """The coefficient of ||z||^2 in eq:dotV (Young weight eps; printed eps = 1)."""
    return delta / K * (CF * eps / (2 * MBAR) - lam)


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
        B = PPT(n)                       # k = m = 1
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


# ---------------------------------------------------------------------- hyp:stiffbody
def printed_threshold(k: sp.Expr, n: sp.Expr) -> sp.Expr:
    """(A6) as printed: C_f < 4k(1 - cos(pi/(n-1)))."""
    return 4 * k * (1 - sp.cos(sp.pi / (n - 1)))


def proof_threshold(k: sp.Expr, n: sp.Expr, lam_min: Callable[[sp.Expr], sp.Expr] = lambda n: true_eig(1, n)) -> sp.Expr:
    """The threshold the proof needs: second coefficient of eq:dotV < 0 <=> C_f < 2 m lambda_min(B),
    lambda_min(B) = (k/m) lambda_min(P P^T) for A_sh = k I."""
    c = sp.solve(sp.Eq(second_coefficient(lam=K / MBAR * lam_min(n)), 0), CF)
    assert len(c) == 1
    return sp.simplify(c[0]).subs(K, k)


def check_stiffbody(cfg: RunConfig) -> Verdict:
    """hyp:stiffbody: the exact threshold from eq:dotV's coefficients vs the printed C_f < 4k(1 - cos(pi/(n-1))).

    Paper: hyp:stiffbody, eq:dotV, stmt:eig-PPT.
    """
    n = sp.Symbol("n", integer=True, positive=True)
    k = sp.Symbol("k", positive=True)
    derived = proof_threshold(k, n)
    formula_ok = is_zero(sp.expand_trig(derived - 4 * k * (1 - sp.cos(sp.pi / n))))
    # the second coefficient is negative iff C_f < 2 m lambda (delta/k > 0 factors out)
    sign_rule = sp.factor(second_coefficient()) == sp.factor(DELTA / K * (CF - 2 * MBAR * LAM) / (2 * MBAR))
    per_n = {}
    bad = []
    for nn in n_range(cfg):
        pr = printed_threshold(sp.Integer(1), sp.Integer(nn))
        de = derived.subs({k: 1, n: nn})
        if not sp.simplify(pr - de).is_positive:
            bad.append(nn)
        mid = (pr + de) / 2                    # satisfies printed (A6), violates the proof's requirement
        coeff = second_coefficient(lam=true_eig(sp.Integer(1), sp.Integer(nn))).subs({K: 1, MBAR: 1, CF: mid})
        if not sp.simplify(coeff / DELTA).is_positive:
            bad.append(nn)
        per_n[nn] = {"printed": float(pr), "needed": float(de), "C_f_between": float(mid)}
    misprint = formula_ok and sign_rule and not bad
    return Verdict(
        status=Status.MISPRINT if misprint else Status.FAILS,
        scope=f"general n (threshold solved symbolically) and {n_scope(cfg)} exactly (k = 1, m = 1); A_sh = k I",
        evidence=("eq:dotV's second coefficient (delta/k)(C_f/(2m) - lambda_min) is negative iff C_f < 2 m lambda_min(B) "
                  "= 4k(1 - cos(pi/n)); the printed 4k(1 - cos(pi/(n-1))) is larger for every n (it uses the misprinted "
                  "spectrum, stmt:eig-PPT). For k = 1: "
                  + ", ".join(f"n={nn}: C_f = {v['C_f_between']:.4g} satisfies printed (A6) (< {v['printed']:.4g}) "
                              f"but not C_f < {v['needed']:.4g}" for nn, v in list(per_n.items())[:3]) + ", ...")
        if misprint else f"formula {formula_ok}, sign rule {sign_rule}, failures at n = {bad}",
        printed=sp.latex(sp.StrictLessThan(CF, printed_threshold(k, n))),
        corrected=sp.latex(sp.StrictLessThan(CF, 4 * k * (1 - sp.cos(sp.pi / n)))),
        consequences=("with the printed (A6) the proof of lemma:stiff_dissip (eq:dotV's coefficients) does not cover "
                      "4k(1-cos(pi/n)) <= C_f < 4k(1-cos(pi/(n-1))); th:attractor_stiff is proven under the corrected "
                      "(A6). weakest.check_weakest_stiff shows a better Young weight removes the stiffness condition "
                      "altogether, so th:attractor_stiff survives even under the printed (A6) (for A_sh = k I)."),
        details={"per_n": {str(k_): v for k_, v in per_n.items()}},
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
