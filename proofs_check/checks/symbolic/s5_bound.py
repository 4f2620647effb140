"""Symbolic checks of Section 5 (sec:bound): hypothesis (A6) and how weak it can be.

Paper: hyp:stiffbody, eq:initialvalue.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import is_zero, n_range, n_scope
from proofs_check.checks.symbolic.dimensions import decide_dimension, reduced_components
from proofs_check.checks.symbolic.inequalities import (
    SAMPLES,
    SIMPLIFY_MAX_OPS,
    at_most,
    proved_nonnegative,
)
from proofs_check.checks.symbolic.s7_stiff import (
    CF,
    DELTA,
    LAM,
    MBAR,
    MU,
    K,
    first_coefficient,
    second_coefficient,
    true_eig,
)
from proofs_check.checks.symbolic.witness_export import record_equal, record_nonnegative, record_zero
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict


def check_initialvalue(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:initialvalue: the reduced state (z, v) has (n-1) + n = 2n-1 components, matching R^{2n-1}.

    Paper: eq:initialvalue, eq:reduced.
    """
    j = statement if statement is not None else Judged(paper_statement("eq:initialvalue"))
    return judge(j, ("dimension",),
                 lambda v: decide_dimension(cfg, v["dimension"], reduced_components, "the reduced state (z_0, v_0)"),
                 latex=lambda v: r"(z_0, v_0) \in \mathbb{R}^{" + sp.latex(v["dimension"]) + "}",
                 tolerance="none: exact")


# ---------------------------------------------------------------------- hyp:stiffbody
def proof_threshold(k: sp.Expr, n: sp.Expr, lam_min: Callable[[sp.Expr], sp.Expr] = lambda n: true_eig(1, n)) -> sp.Expr:
    """The threshold the proof needs: second coefficient of eq:dotV < 0 <=> C_f < 2 m lambda_min(B),
    lambda_min(B) = (k/m) lambda_min(P P^T) for A_sh = k I."""
    c = sp.solve(sp.Eq(second_coefficient(lam=K / MBAR * lam_min(n)), 0), CF)
    assert len(c) == 1
    return sp.simplify(c[0]).subs(K, k)


def _threshold_at(threshold: sp.Expr, needed: sp.Expr, n: int) -> tuple[bool | None, dict]:
    """Is threshold(k, n) <= needed(k, n) for every k > 0 at this n?  (decided, counterexample at k)"""
    k = SYMBOLS["k"]
    t, need = threshold.subs(SYMBOLS["n"], n), needed.subs(SYMBOLS["n"], n)
    ratio = sp.cancel(t / need)
    if ratio.free_symbols and proved_nonnegative(need - t):
        return True, {}
    unknown = False
    for kk in ([sp.Integer(1)] if not ratio.free_symbols else SAMPLES):
        s = at_most(t.subs(k, kk), need.subs(k, kk))
        if s is not None and s < 0:
            tv, nv = t.subs(k, kk), need.subs(k, kk)
            between = (tv + nv) / 2            # satisfies the judged (A6), violates the proof's requirement
            coeff = second_coefficient(lam=true_eig(sp.Integer(1), sp.Integer(n))).subs({K: kk, MBAR: 1, CF: between})
            return False, {"n": n, "k": kk, "threshold": tv, "needed": nv, "C_f_between": between,
                           "second_coefficient_over_delta": sp.nsimplify(coeff / DELTA)}
        unknown = unknown or s is None
    return (None if unknown or ratio.free_symbols else True), {}


def decide_threshold(cfg: RunConfig, threshold: sp.Expr) -> Decision:
    """Is C_f < threshold(k, n) enough for the proof, i.e. threshold <= 2 m lambda_min(B) = proof_threshold
    for every n >= 2, k > 0 (A_sh = k I)?  A smaller threshold is a stronger hypothesis, still sufficient.

    Exact for n = 2..N; for general n when threshold = r proof_threshold with r(n) <= 1 proved by sympy.

    Paper: hyp:stiffbody, eq:dotV, stmt:eig-PPT.
    """
    n, k = SYMBOLS["n"], SYMBOLS["k"]
    needed = proof_threshold(k, n)
    # the second coefficient is negative iff C_f < 2 m lambda (delta/k > 0 factors out)
    sign_rule = sp.factor(second_coefficient()) == sp.factor(DELTA / K * (CF - 2 * MBAR * LAM) / (2 * MBAR))
    scope = f"{n_scope(cfg)} exactly (all k > 0, m = 1: the thresholds do not involve m); A_sh = k I"
    if not sign_rule:
        return Decision(None, "eq:dotV's second coefficient does not factor as (delta/k)(C_f - 2 m lambda)/(2m)",
                        scope, Strength.FINITE)
    bad, unknown = [], []
    for nn in n_range(cfg):
        ok, cex = _threshold_at(threshold, needed, nn)
        if ok is False:
            bad.append(cex)
        elif ok is None:
            unknown.append(nn)
    rule = (f"eq:dotV's second coefficient (delta/k)(C_f/(2m) - lambda_min) is negative iff C_f < 2 m lambda_min(B) "
            f"= {tex(needed)}")
    if bad:
        shown = ", ".join(f"n={c['n']}: C_f = {float(c['C_f_between']):.4g} satisfies the judged (A6) (< "
                          f"{float(c['threshold']):.4g}) but not C_f < {float(c['needed']):.4g}" for c in bad[:3])
        return Decision(False, f"{rule}; the judged threshold is larger for n = {[c['n'] for c in bad]} (k = "
                        f"{bad[0]['k']}: {shown}{', ...' if len(bad) > 3 else ''})", scope, Strength.PROOF,
                        {**bad[0], "fails_for_n": [c["n"] for c in bad],
                         "per_n": {str(c["n"]): {"threshold": float(c["threshold"]), "needed": float(c["needed"]),
                                                 "C_f_between": float(c["C_f_between"])} for c in bad}})
    if unknown:
        return Decision(None, f"sympy cannot compare the threshold with 2 m lambda_min(B) for n = {unknown}", scope,
                        Strength.FINITE)
    ratio = sp.cancel(threshold / needed)
    ratio = sp.simplify(ratio) if sp.count_ops(ratio) <= SIMPLIFY_MAX_OPS else ratio
    if not ratio.free_symbols - {n} and proved_nonnegative(1 - ratio) is True:
        return Decision(True, f"{rule}; the threshold is r times it with r = {ratio} <= 1 for every n, so C_f below "
                        "it makes the coefficient negative", f"general n (threshold solved symbolically) and {scope}",
                        Strength.PROOF)
    return Decision(True, f"{rule}; the threshold is <= it exactly for {n_scope(cfg)} (no general-n argument for "
                    "this form)", scope, Strength.FINITE)


def check_stiffbody(cfg: RunConfig, statement: Judged) -> Verdict:
    """hyp:stiffbody: C_f < the judged threshold(k, n) is what eq:dotV's second coefficient needs.

    The paper prints 4k(1 - cos(pi/(n-1))); the proof needs C_f < 2 m lambda_min(B) = 4k(1 - cos(pi/n)).

    Paper: hyp:stiffbody, eq:dotV, stmt:eig-PPT.
    """
    return judge(statement, ("threshold",), lambda v: decide_threshold(cfg, v["threshold"]),
                 latex=lambda v: sp.latex(sp.StrictLessThan(sp.Symbol("C_f"), v["threshold"])),
                 tolerance="none: exact (sympy)",
                 consequences=("with the printed (A6) the proof of lemma:stiff_dissip (eq:dotV's coefficients) does not "
                               "cover 4k(1-cos(pi/n)) <= C_f < 4k(1-cos(pi/(n-1))); th:attractor_stiff is proven under "
                               "the corrected (A6). A better Young weight removes the stiffness condition altogether (the "
                               "weakest-hypothesis check of hyp:stiffbody), so for A_sh = k I th:attractor_stiff "
                               "survives even under the printed (A6)."))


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
    record_zero(det.subs(DELTA, roots[0]), note="det of the quadratic part vanishes at the window's end")
    window = sp.simplify(roots[0])
    record_equal(roots[0], window, note="the window's end, simplified")
    return window


def negative_definite_at(delta: sp.Expr) -> bool:
    """quadratic_part(delta) negative definite, decided by sympy for all positive parameters."""
    Q = quadratic_part(delta)
    a = sp.simplify(-Q[0, 0])
    d = sp.simplify(Q.det())
    c = sp.simplify(-Q[1, 1])
    ok = bool(a.is_positive and c.is_positive and d.is_positive)
    if ok:
        for name, entry, e in (("-Q[0, 0]", -Q[0, 0], a), ("det Q", Q.det(), d), ("-Q[1, 1]", -Q[1, 1], c)):
            record_equal(entry, e, note=f"{name}, simplified")
            record_nonnegative(e, strict=True, note=f"{name} > 0")
    return ok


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
    if young_ok:
        record_nonnegative(-sp.simplify(second / DELTA), strict=True, note="the second coefficient / delta < 0")
        record_nonnegative(-first, strict=True, note="the first coefficient at half its root < 0")
    if window_ok:
        record_equal(window, expected, note="the window's end")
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
                  f"{tex(window)} (exact), a nonempty window for every C_f; equivalently Young with weight "
                  f"eps = m lambda/C_f and delta = half the first coefficient's root makes both eq:dotV coefficients "
                  f"negative. The printed weight eps = 1 is what imposes C_f < {tex(printed_cond)} (= 4k(1-cos(pi/n)) for "
                  "A_sh = kI). So the stiffness bound of (A6) can be dropped: any globally Lipschitz, strongly "
                  "monotone common law f works (with V positive definite for delta < k sqrt(lambda) as well)")
        if ok else f"window {window_ok}, half {half_ok}, young {young_ok}",
        printed=sp.latex(sp.StrictLessThan(CF, 2 * MBAR * LAM)),
        corrected=sp.latex(sp.StrictLessThan(DELTA, expected)) + r"\ \text{(no condition on } C_f\text{)}",
        consequences=("th:attractor_stiff holds without (A6)'s stiffness inequality (still needs equal masses and laws "
                      "or F_i = m_i g, global Lipschitz f, and B symmetric); this also makes the printed-vs-corrected "
                      "threshold misprint in hyp:stiffbody harmless for the theorem."),
        details={"needed_threshold_printed_weight_k1": {str(k): v for k, v in per_n.items()}},
        strength=Strength.FINITE,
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
        strength=Strength.FINITE,
    )
