"""Item 10, "are the hypotheses needed?": how far (A6) can be weakened in lemma:stiff_dissip's proof.

(i) The stiffness bound. eq:dotV comes from the Young split (C_f/m) X Y <= (C_f/(2m))(X^2 + Y^2). With
a free weight, (C_f/m) X Y <= (C_f/(2m))(eps X^2 + Y^2/eps), the ||z||^2 coefficient is
(delta/k)(C_f eps/(2m) - lambda) (negative for eps < 2 m lambda/C_f) and the ||z'||^2 coefficient
-mu/m + (delta/k)(1 + C_f/(2 m eps)) (negative for delta small): for *every* C_f some (eps, delta)
works. Equivalently, without Young, the quadratic form in (X, Y) is negative definite iff
delta (C_f^2 + 4 lambda m^2) < 4 mu lambda k m, which has solutions delta > 0 for every C_f. So the
stiffness condition of (A6) is not needed by the argument (with B symmetric, e.g. A_sh = k I).

(ii) Equal masses and equal laws. With unequal masses Psi_i = F_i(x_i')/m_i - F_{i+1}(x_{i+1}')/m_{i+1}
is not a function of the differences x_{i+1}' - x_i', and <Psi, z'> <= -c ||z'||^2 fails; what the
argument needs is F_i = m_i g with one law g (friction proportional to mass).

Paper: hyp:stiffbody, eq:dotV, eq:delta_cond, eq:z_second_order, lemma:stiff_dissip.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import projection_matrix
from proofs_check.results import Status
from proofs_check.checks.symbolic.spectra import true_eig
from proofs_check.checks.symbolic.stiff import CF, DELTA, K, LAM, MBAR, MU, first_coefficient, second_coefficient
from proofs_check.checks.symbolic.structure import is_zero, n_range, n_scope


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
