"""Symbolic checks of Section 5 (sec:bound): hypothesis (A6) and how weak it can be.

Paper: hyp:stiffbody, eq:initialvalue.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero, n_range, n_scope
from proofs_check.checks.symbolic.stiff import (
    CF,
    DELTA,
    LAM,
    MBAR,
    MU,
    K,
    first_coefficient,
    true_eig,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.results import Status, Verdict


def check_initialvalue(cfg: RunConfig) -> Verdict:
    """eq:initialvalue: the reduced state (z, v) has (n-1) + n = 2n-1 components, matching R^{2n-1}.

    Paper: eq:initialvalue, eq:reduced.
    """
    ok = all(projection_matrix(n).shape[0] + n == 2 * n - 1 for n in n_range(cfg))
    nn = sp.Symbol("n", integer=True, positive=True)
    general = sp.simplify((nn - 1) + nn - (2 * nn - 1)) == 0
    return Verdict(Status.HOLDS if ok and general else Status.FAILS, "general n and " + n_scope(cfg),
                   "z = P x has n-1 components (P is (n-1) x n) and v has n, so (z_0, v_0) lies in R^{2n-1}",
                   printed=sp.latex(sp.Eq((nn - 1) + nn, 2 * nn - 1)))


def second_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1), lam: sp.Expr = LAM) -> sp.Expr:
    """The coefficient of ||z||^2 in eq:dotV (Young weight eps; printed eps = 1)."""
    return delta / K * (CF * eps / (2 * MBAR) - lam)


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


def quadratic_part(delta: sp.Expr = DELTA) -> sp.Matrix:
    """The symmetric matrix of V''s quadratic majorant in (X, Y) before any Young split:
    -(delta/k) lambda X^2 + (delta/k)(C_f/m) X Y + (-(mu/m) + delta/k) Y^2."""
    off = delta / K * CF / MBAR / 2
    return sp.Matrix([[-delta / K * LAM, off], [off, -MU / MBAR + delta / K]])


def delta_window() -> sp.Expr:
    """The largest delta for which quadratic_part is negative definite: 4 mu lambda k m / (C_f^2 + 4 lambda m^2)."""
    Q = quadratic_part()
    # negative definite iff Q[0,0] < 0 (true for delta > 0) and det Q > 0; det is linear-over-delta^2
    det = sp.factor(Q.det())
    roots = [r for r in sp.solve(sp.Eq(det, 0), DELTA) if r != 0]
    assert len(roots) == 1, roots
    return sp.simplify(roots[0])


def negative_definite_at(delta: sp.Expr) -> bool:
    """quadratic_part(delta) negative definite, decided by sympy for all positive parameters."""
    Q = quadratic_part(delta)
    a = sp.simplify(-Q[0, 0])
    d = sp.simplify(Q.det())
    c = sp.simplify(-Q[1, 1])
    return bool(a.is_positive and c.is_positive and d.is_positive)


def check_weakest_stiff(cfg: RunConfig) -> Verdict:
    """Item 10 for (A6)'s stiffness bound: for every C_f some delta > 0 makes eq:dotV's quadratic part negative.

    Paper: hyp:stiffbody, eq:dotV.
    """
    window = delta_window()
    expected = 4 * MU * LAM * K * MBAR / (CF ** 2 + 4 * LAM * MBAR ** 2)
    window_ok = is_zero(window - expected)
    # half the window works for all positive mu, lambda, k, m, C_f (no condition on C_f)
    half_ok = negative_definite_at(window / 2)
    # the Young route: eps = m lambda / C_f (half the limit 2 m lambda/C_f) and delta below the first
    # coefficient's root make both printed-type coefficients negative
    eps = MBAR * LAM / CF
    second = sp.simplify(second_coefficient(eps=eps))
    root = sp.solve(sp.Eq(first_coefficient(eps=eps), 0), DELTA)[0]
    first = sp.simplify(first_coefficient(delta=root / 2, eps=eps))
    young_ok = bool(sp.simplify(second / DELTA).is_negative) and bool(first.is_negative)
    # V positive definite also needs delta < k sqrt(lambda): compatible, both are positive upper bounds
    # and the printed Young weight eps = 1 is what creates the condition C_f < 2 m lambda
    printed_cond = sp.solve(sp.Eq(second_coefficient(eps=sp.Integer(1)), 0), CF)[0]
    per_n = {n: float((2 * MBAR * K / MBAR * true_eig(sp.Integer(1), sp.Integer(n))).subs({K: 1}))
             for n in n_range(cfg)}
    ok = window_ok and half_ok and young_ok
    return Verdict(
        status=Status.HOLDS if ok else Status.UNDETERMINED,
        scope=f"symbolic mu, lambda, k, m, C_f > 0 (any n; lambda = lambda_min(B) > 0, B symmetric); {n_scope(cfg)} "
              "for the printed-weight thresholds",
        evidence=("the quadratic part of V''s majorant is negative definite iff 0 < delta < "
                  f"{window} (exact), a nonempty window for every C_f; equivalently Young with weight "
                  f"eps = m lambda/C_f and delta = half the first coefficient's root makes both eq:dotV coefficients "
                  f"negative. The printed weight eps = 1 is what imposes C_f < {printed_cond} (= 4k(1-cos(pi/n)) for "
                  "A_sh = kI). So the stiffness bound of (A6) can be dropped: any globally Lipschitz, strongly "
                  "monotone common law f works (with V positive definite for delta < k sqrt(lambda) as well)")
        if ok else f"window {window_ok}, half {half_ok}, young {young_ok}",
        printed=sp.latex(sp.StrictLessThan(CF, 2 * MBAR * LAM)),
        corrected=sp.latex(sp.StrictLessThan(DELTA, expected)) + r"\ \text{(no condition on } C_f\text{)}",
        consequences=("th:attractor_stiff holds without (A6)'s stiffness inequality (still needs equal masses and laws "
                      "or F_i = m_i g, global Lipschitz f, and B symmetric); this also makes the printed-vs-corrected "
                      "threshold misprint in hyp:stiffbody harmless for the theorem."),
        details={"needed_threshold_printed_weight_k1": {str(k): v for k, v in per_n.items()}},
    )


def unequal_mass_psi(m: tuple[sp.Expr, ...], laws: tuple) -> tuple[sp.Expr, sp.Expr]:
    """(<Psi, z'>, ||z'||^2) for n = 2 at x' = (u, u + e), Psi_1 = F_1(x_1')/m_1 - F_2(x_2')/m_2."""
    u, e = sp.symbols("u e", real=True)
    xd = sp.Matrix([u, u + e])
    zd = projection_matrix(2) * xd
    psi = laws[0](xd[0]) / m[0] - laws[1](xd[1]) / m[1]
    return sp.expand(psi * zd[0]), sp.expand(zd[0] ** 2)


def check_equal_masses_needed(cfg: RunConfig) -> Verdict:
    """Item 10 for (A6)'s equal masses/laws: with m_1 != m_2, <Psi, z'> <= -c||z'||^2 fails; F_i = m_i g suffices.

    Paper: hyp:stiffbody, eq:z_second_order.
    """
    mu = sp.Integer(1)
    visc = lambda v: mu * v
    u, e = sp.symbols("u e", real=True)
    ip, nz = unequal_mass_psi((sp.Integer(1), sp.Integer(2)), (visc, visc))
    at = ip.subs({u: 2, e: sp.Rational(1, 10)})
    fails = at.is_positive                      # <Psi,z'> > 0 although z' != 0: no bound -c||z'||^2 with c > 0
    # proportional friction F_i = m_i g: Psi_i = g(x_i') - g(x_{i+1}') and <Psi,z'> = -(g(a+e) - g(a)) e
    g = lambda v: sp.Function("g")(v)
    m1, m2 = sp.symbols("m1 m2", positive=True)
    ip2, _ = unequal_mass_psi((m1, m2), (lambda v: m1 * g(v), lambda v: m2 * g(v)))
    proportional = is_zero(ip2 + (g(u + e) - g(u)) * e)
    ok = bool(fails) and proportional
    return Verdict(
        status=Status.HOLDS if ok else Status.UNDETERMINED,
        scope="n = 2, viscous F = v with m = (1, 2) (exact); proportional friction F_i = m_i g with symbolic masses",
        evidence=(f"with m = (1, 2), F_i = v, x' = (2, 2.1): <Psi, z'> = {at} > 0 while ||z'||^2 = {nz.subs(e, sp.Rational(1, 10))}, "
                  "so the first estimate of eq:dotV (<= -(mu/m)||z'||^2) fails: equal masses (or equal F_i/m_i) are "
                  "needed by this proof; with F_i = m_i g the estimate is restored (<Psi,z'> = -(g(u+e)-g(u)) e), and "
                  "B = P M^{-1} P^T A_sh (symmetric for A_sh = kI), so (A6) can be weakened to 'F_i/m_i equal'. "
                  "This is a limitation of the proof, not a counterexample to th:attractor_stiff (cf. th:attractor_viscous "
                  "for arbitrary masses)") if ok else f"unequal-mass test {fails}, proportional {proportional}",
        printed=r"m_1=\dots=m_n,\ F_1=\dots=F_n",
        corrected=r"F_i = m_i\, g\ \text{for one law } g \text{ (sufficient for the proof)}",
        consequences="none for the paper as stated; a possible generalisation of th:attractor_stiff.",
    )
