"""Symbolic checks of Example ex:resonance (Section 4) and Remark rem:displacement.

Paper: ex:resonance, eq:bound, eq:example2, eq:res_osc, stmt:res-green, stmt:res-integral, stmt:res-th,
stmt:res-alpha, rem:displacement.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp
from sympy.simplify.fu import TR8

from proofs_check.checks.symbolic.algebra import (
    is_zero,
    latex_eq,
    n_range,
    n_scope,
    paper_A,
    paper_l,
)
from proofs_check.config import RunConfig
from proofs_check.examples import RESONANCE_A, RESONANCE_K
from proofs_check.friction import smooth_dry
from proofs_check.model import projection_matrix
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T, V


def displacement_residual(n: int, sign: int = 1) -> sp.Matrix:
    """Equation of motion in actual positions y = xi + x minus that in displacements x with L_i - (xi_{i+1} - xi_i).

    ``sign = -1`` embeds the reference shape with the wrong sign (an altered statement, for tests).

    Paper: rem:displacement.
    """
    P = projection_matrix(n)
    xi = sp.Matrix(sp.symbols(f"xi1:{n + 1}", real=True))
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    Lact = sp.Matrix([sp.Function(f"Lt{i}")(T) for i in range(1, n)])  # rest lengths between actual positions
    a = sp.symbols(f"k1:{n}", positive=True)
    Ash = sp.diag(*a)
    y = xi + x
    force_actual = P.T * Ash * (P * y - Lact)
    force_displ = P.T * Ash * (P * x - (Lact - sign * P * xi))
    return sp.expand(force_actual - force_displ)


def check_displacement(cfg: RunConfig) -> Verdict:
    """rem:displacement: a constant reference configuration xi changes eqcrawl only through L_i -> L_i - (xi_{i+1} - xi_i).

    Paper: rem:displacement.
    """
    ok = all(is_zero(displacement_residual(n)) for n in n_range(cfg))
    return Verdict(Status.HOLDS if ok else Status.FAILS, n_scope(cfg) + ", diagonal A_sh with symbolic k_i",
                   "the elastic force P^T A_sh (P(xi + x) - L) equals P^T A_sh (P x - (L - P xi)), and the inertia "
                   "and friction terms see only x'' and x', so positions may be read as displacements",
                   printed=r"\xi_{i+1}+x_{i+1}-\xi_i-x_i=z_i+(\xi_{i+1}-\xi_i)")


K, AMP = sp.symbols("k A", positive=True)


S = sp.Symbol("s", real=True)


OMEGA = sp.sqrt(2 * K)


#: a positive symbol standing for omega inside integrals (sympy integrates faster; substituted back)
W = sp.Symbol("omega", positive=True)


def integrate_trig(integrand: sp.Expr) -> sp.Expr:
    """int_0^t integrand ds for products of sines and cosines: product-to-sum (TR8) first, with omega
    kept as a positive symbol, then omega = sqrt(2k) substituted back."""
    f = sp.expand(TR8(integrand.subs(OMEGA, W)))
    return sp.simplify(sp.integrate(f, (S, 0, T))).subs(W, OMEGA)


def example2_printed() -> tuple[sp.Expr, sp.Expr]:
    """The right-hand sides of eq:example2 as printed (x1'', x2'')."""
    x1, x2 = sp.Function("x1")(T), sp.Function("x2")(T)
    F1, F2 = sp.Function("F1")(T, x1.diff(T)), sp.Function("F2")(T, x2.diff(T))
    c = sp.cos(OMEGA * T)
    return (-F1 + K * (x2 - x1) - K * AMP * c, -F2 + K * (x1 - x2) + K * AMP * c)


def example2_derived() -> tuple[sp.Expr, sp.Expr]:
    """x'' = -F - (A x - l) from eqcrawl + eq:Aenergy with n = 2, m = 1, A_sh = k, L_1 = A cos(omega t)."""
    x = sp.Matrix([sp.Function("x1")(T), sp.Function("x2")(T)])
    F = sp.Matrix([sp.Function("F1")(T, x[0].diff(T)), sp.Function("F2")(T, x[1].diff(T))])
    Ash = sp.Matrix([[K]])
    L = sp.Matrix([AMP * sp.cos(OMEGA * T)])
    rhs = -F - (paper_A(Ash) * x - paper_l(Ash, L))
    return rhs[0], rhs[1]


def check_example2(cfg: RunConfig) -> Verdict:
    """eq:example2 follows from eqcrawl with ex:resonance's data.

    Paper: eq:example2.
    """
    pr, de = example2_printed(), example2_derived()
    ok = all(is_zero(a - b) for a, b in zip(pr, de))
    x1dd = sp.Derivative(sp.Function("x1")(T), (T, 2))
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="symbolic k, A > 0, generic F_1, F_2",
        evidence="both printed equations equal -F - (A x - l) term by term" if ok
        else f"printed - derived = {[sp.simplify(a - b) for a, b in zip(pr, de)]}",
        printed=latex_eq(x1dd, pr[0]),
        consequences="eq:res_osc is derived from it.",
    )


def res_osc_residual() -> sp.Expr:
    """z'' + 2k z - p - 2kA cos(omega t) for z = x2 - x1 and eq:example2; zero iff eq:res_osc holds."""
    x1, x2 = sp.Function("x1")(T), sp.Function("x2")(T)
    r1, r2 = example2_printed()
    F1, F2 = sp.Function("F1")(T, x1.diff(T)), sp.Function("F2")(T, x2.diff(T))
    p = -F2 + F1
    zdd = r2 - r1
    return sp.expand(zdd + 2 * K * (x2 - x1) - p - 2 * K * AMP * sp.cos(OMEGA * T))


def check_res_osc(cfg: RunConfig) -> Verdict:
    """eq:res_osc: the shape z = x2 - x1 solves w'' + 2k w = p(t) + 2kA cos(omega t).

    Paper: eq:res_osc.
    """
    r = res_osc_residual()
    return Verdict(
        status=Status.HOLDS if r == 0 else Status.FAILS,
        scope="symbolic k, A, generic F_1, F_2",
        evidence="z'' = x2'' - x1'' gives exactly the printed oscillator with p = F1 - F2" if r == 0
        else f"residual {r}",
        printed=latex_eq(sp.Symbol(r"\ddot w + 2kw"), sp.Symbol("p(t)") + 2 * K * AMP * sp.cos(OMEGA * T)),
        consequences="stmt:res-green and the unboundedness argument start from it.",
    )


def green_residual(prefactor: sp.Expr) -> sp.Expr:
    """w'' + omega^2 w - g(t) for w = w_h + prefactor int_0^t sin(omega(t-s)) g(s) ds, generic g."""
    g = sp.Function("g")
    C1, C2 = sp.symbols("C1 C2", real=True)
    wh = C1 * sp.cos(OMEGA * T) + C2 * sp.sin(OMEGA * T)
    w = wh + prefactor * sp.Integral(sp.sin(OMEGA * (T - S)) * g(S), (S, 0, T))
    res = sp.diff(w, T, 2) + OMEGA ** 2 * w - g(T)
    # the two integrals differ only in sin(omega(s-t)) vs sin(omega(t-s)); normalise, then collect
    res = res.replace(sp.Integral, lambda f, lim: sp.Integral(sp.expand_trig(sp.expand(f)), lim))
    res = sp.expand(res)
    res = res.replace(sp.Integral, lambda f, lim: sp.Integral(f, lim).expand())
    return sp.simplify(res)


def check_res_green(cfg: RunConfig) -> Verdict:
    """stmt:res-green: w = w_h + int_0^t sin(omega(t-s))[p(s) + 2kA cos(omega s)] ds solves eq:res_osc (printed).

    Paper: stmt:res-green (ex:resonance).
    """
    printed = green_residual(sp.Integer(1))
    corrected = green_residual(1 / OMEGA)
    misprint = not is_zero(printed) and is_zero(corrected)
    g = sp.Function("g")
    w = sp.Symbol("w(t)")
    integral = sp.Integral(sp.sin(OMEGA * (T - S)) * g(S), (S, 0, T))
    return Verdict(
        status=Status.MISPRINT if misprint else (Status.HOLDS if is_zero(printed) else Status.FAILS),
        scope="symbolic k > 0, generic forcing g(s) = p(s) + 2kA cos(omega s) (Leibniz rule under the integral)",
        evidence=(f"as printed, w'' + 2k w - g = {printed} (zero only if omega = sqrt(2k) = 1); with the factor "
                  "1/sqrt(2k) the residual is 0") if misprint else f"printed residual {printed}, corrected {corrected}",
        printed=latex_eq(w, sp.Symbol("w_h") + integral),
        corrected=latex_eq(w, sp.Symbol("w_h") + integral / OMEGA),
        consequences=("stmt:res-integral's use and the two-sided bound inherit the missing 1/sqrt(2k); "
                      "eq:unboundedplus/minus survive since (kA - alpha)/sqrt(2k) > 0."),
    )


def resonance_integral(arg_of_cos: Callable[[sp.Expr], sp.Expr]) -> sp.Expr:
    """int_0^t sin(omega(t-s)) cos(arg(s)) ds, simplified."""
    return integrate_trig(sp.sin(OMEGA * (T - S)) * sp.cos(arg_of_cos(S)))


def check_res_integral(cfg: RunConfig) -> Verdict:
    """stmt:res-integral: int_0^t sin(omega(t-s)) cos(omega t) ds = t/2 sin(omega t) (printed).

    Paper: stmt:res-integral (ex:resonance).
    """
    target = T / 2 * sp.sin(OMEGA * T)
    as_printed = integrate_trig(sp.sin(OMEGA * (T - S)) * sp.cos(OMEGA * T))
    intended = resonance_integral(lambda s: OMEGA * s)
    printed_ok = is_zero(sp.expand_trig(as_printed - target))
    intended_ok = is_zero(sp.expand_trig(intended - target))
    lhs_p = sp.Integral(sp.sin(OMEGA * (T - S)) * sp.cos(OMEGA * T), (S, 0, T))
    lhs_c = sp.Integral(sp.sin(OMEGA * (T - S)) * sp.cos(OMEGA * S), (S, 0, T))
    return Verdict(
        status=Status.MISPRINT if (not printed_ok and intended_ok) else (Status.HOLDS if printed_ok else Status.FAILS),
        scope="symbolic k > 0, t",
        evidence=(f"as printed the integral is {as_printed} != t/2 sin(omega t); with cos(omega s) it is "
                  f"{intended} = t/2 sin(omega t)"),
        printed=latex_eq(lhs_p, target),
        corrected=latex_eq(lhs_c, target),
        consequences="only the argument is misprinted; the bound and eq:unboundedplus/minus use the intended form.",
    )


def bound_violation(k: sp.Expr, amp: sp.Expr, alpha: sp.Expr, prefactor: sp.Expr) -> sp.Expr:
    """Printed-type lower bound (-alpha + kA sin(omega t)) t * prefactor + w_h minus w(t_0), at the first
    t_0 with sin(omega t_0) = 1, for the solution with p = 0 (F = 0 is admissible), w_h = 0.

    Positive means the lower bound exceeds the solution: the bound fails.
    """
    om = sp.sqrt(2 * k)
    t0 = sp.pi / (2 * om)
    w_at = k * amp * t0 / om          # w = (kA t / omega) sin(omega t) for p = 0, C1 = C2 = 0
    return sp.simplify((-alpha + k * amp) * t0 * prefactor - w_at)


def corrected_bound_holds() -> bool:
    """w - w_h - (kA t/omega) sin(omega t) = (1/omega) int_0^t sin(omega(t-s)) p(s) ds exactly, so
    |w - w_h - kA t sin(omega t)/omega| <= alpha t / omega when |p| <= alpha."""
    forcing = (2 * K * AMP * sp.cos(OMEGA * S))
    part = integrate_trig(sp.sin(OMEGA * (T - S)) * forcing) / OMEGA
    return is_zero(sp.expand_trig(part - K * AMP * T * sp.sin(OMEGA * T) / OMEGA))


def check_res_bound(cfg: RunConfig) -> Verdict:
    """The two-sided bound (-alpha + kA sin(omega t)) t + w_h <= w <= (alpha + kA sin(omega t)) t + w_h (printed).

    Paper: ex:resonance (the inequality after stmt:res-integral), from eq:bound.
    """
    # a concrete admissible case: F = 0 satisfies (A1)-(A3), (A4*), eq:bound for every alpha in (0, kA)
    k, amp, alpha = sp.Integer(2), sp.Integer(3), sp.Integer(1)
    printed_gap = bound_violation(k, amp, alpha, sp.Integer(1))
    corrected_gap = bound_violation(k, amp, alpha, 1 / sp.sqrt(2 * k))
    corrected_general = corrected_bound_holds()
    # also the paper's own alpha = 5 pi/4 + pi^2/8 for k = 2, A = 3: the p = 0 case then satisfies the
    # printed bound, so the failure needs a smaller admissible alpha
    paper_alpha = 5 * sp.pi / 4 + sp.pi ** 2 / 8
    paper_case = bound_violation(k, amp, paper_alpha, sp.Integer(1))
    printed_fails = bool(printed_gap.is_positive)
    corrected_ok = bool(corrected_gap.is_nonpositive) and corrected_general
    status = (Status.MISPRINT if printed_fails and corrected_ok else
              Status.HOLDS if not printed_fails and corrected_ok else Status.FAILS)
    sn = sp.sin(OMEGA * T)
    wh = sp.Symbol("w_h")
    return Verdict(
        status=status,
        scope="symbolic k, A for the corrected bound; concrete k = 2, A = 3, alpha = 1, F = 0 for the counterexample",
        evidence=(f"with F = 0 (admissible), w = (kA t/omega) sin(omega t); at t = pi/(2 omega) the printed lower bound "
                  f"exceeds w by {printed_gap} > 0; with the factor 1/omega the bound holds (gap {corrected_gap}), "
                  "since w - w_h - kA t sin(omega t)/omega = (1/omega) int sin(omega(t-s)) p(s) ds, |p| <= alpha. "
                  f"(For the paper's alpha = 5pi/4 + pi^2/8 the same case gives {sp.N(paper_case, 6)} <= 0: the "
                  "printed bound then happens to hold there.)"),
        printed=sp.latex(sp.LessThan((-sp.Symbol(r"\alpha") + K * AMP * sn) * T + wh, sp.Symbol("w(t)"))) + r",\ "
        + sp.latex(sp.LessThan(sp.Symbol("w(t)"), (sp.Symbol(r"\alpha") + K * AMP * sn) * T + wh)),
        corrected=sp.latex(sp.LessThan((-sp.Symbol(r"\alpha") + K * AMP * sn) * T / OMEGA + wh, sp.Symbol("w(t)")))
        + r",\ " + sp.latex(sp.LessThan(sp.Symbol("w(t)"), (sp.Symbol(r"\alpha") + K * AMP * sn) * T / OMEGA + wh)),
        consequences="eq:unboundedplus/minus survive: (kA - alpha) t_h / sqrt(2k) -> +infinity (see stmt:res-th).",
        details={"printed_gap": float(printed_gap), "corrected_gap": float(corrected_gap)},
    )


def sup_abs_friction() -> tuple[sp.Expr, sp.Expr]:
    """(inf, sup) of F(v) = atan(v)(5 - atan v)/4: F = g(atan v), g(a) = a(5-a)/4 increasing on (-pi/2, pi/2)."""
    a = sp.Symbol("a", real=True)
    g = smooth_dry().expr.subs(sp.atan(V), a)
    assert sp.atan(V) not in g.atoms(sp.atan)
    increasing = sp.solve_univariate_inequality(sp.diff(g, a) > 0, a, relational=False)
    assert sp.Interval(-sp.pi / 2, sp.pi / 2).is_subset(increasing)
    return sp.expand(g.subs(a, -sp.pi / 2)), sp.expand(g.subs(a, sp.pi / 2))


def check_res_alpha(cfg: RunConfig) -> Verdict:
    """stmt:res-alpha: for F = atan(v)(5 - atan v)/4 one can take alpha = 5pi/4 + pi^2/8 in (0, 6) = (0, kA).

    Paper: stmt:res-alpha, eq:bound (k = 2, A = 3).
    """
    lo, hi = sup_abs_friction()
    sup_abs = sp.Max(sp.Abs(lo), sp.Abs(hi))
    alpha = 2 * sup_abs                     # |F1| + |F2| <= 2 sup|F|
    printed_alpha = 5 * sp.pi / 4 + sp.pi ** 2 / 8
    same = is_zero(alpha - printed_alpha)
    kA = RESONANCE_K * RESONANCE_A
    # exact: alpha is increasing in pi and pi < 22/7 gives alpha < 5*22/28 + (22/7)^2/8 < 6
    bound = printed_alpha.subs(sp.pi, sp.Rational(22, 7))
    below = bound < kA and sp.pi < sp.Rational(22, 7)
    # hypotheses the example needs: F(0) = 0 (A3) and v F(v) >= 0 (A4*): F = g(atan v) with g(a) a(5-a)/4
    law = smooth_dry().expr
    a3 = law.subs(V, 0) == 0
    a = sp.Symbol("a", real=True)
    sign_ok = (a * (5 - a)).subs(a, sp.pi / 2).is_positive and (a * (5 - a)).subs(a, -sp.pi / 2).is_negative
    ok = same and bool(below) and a3 and sign_ok
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="exact (sympy interval of monotonicity; rational bound pi < 22/7)",
        evidence=(f"F ranges over ({lo}, {hi}); sup|F| = {sp.simplify(sup_abs)}, so |F1| + |F2| < {printed_alpha} = alpha; "
                  f"alpha < {bound} < 6 = kA; F(0) = 0 and v F(v) > 0 for v != 0") if ok
        else f"sup|F| doubled = {alpha} vs printed {printed_alpha}, below 6: {below}",
        printed=sp.latex(sp.Eq(sp.Symbol(r"\alpha"), printed_alpha)),
        consequences="fig:resonance's parameters satisfy eq:bound; the example applies to them.",
    )


def check_res_th(cfg: RunConfig) -> Verdict:
    """stmt:res-th: sin(omega t_h) = 1 for t_h = (2h + 1/2) pi/omega, sin(omega tau_h) = -1 for tau_h = t_h + pi/omega;
    with the corrected bound w(t_h) -> +infinity, w(tau_h) -> -infinity (eq:unboundedplus/minus).

    Paper: stmt:res-th, eq:unboundedplus, eq:unboundedminus.
    """
    h = sp.Symbol("h", integer=True, nonnegative=True)
    alpha = sp.Symbol("alpha", positive=True)
    C2 = sp.Symbol("C2", real=True)
    C1 = sp.Symbol("C1", real=True)
    th = (2 * h + sp.Rational(1, 2)) * sp.pi / OMEGA
    tau = th + sp.pi / OMEGA
    s1 = sp.simplify(sp.sin(OMEGA * th))
    s2 = sp.simplify(sp.sin(OMEGA * tau))
    wh = lambda t: C1 * sp.cos(OMEGA * t) + C2 * sp.sin(OMEGA * t)
    gap = sp.Symbol("gamma", positive=True)          # kA - alpha > 0 (eq:bound)
    lower = ((-alpha + K * AMP * s1) * th / OMEGA + sp.simplify(wh(th))).subs(alpha, K * AMP - gap)
    upper = ((alpha + K * AMP * s2) * tau / OMEGA + sp.simplify(wh(tau))).subs(alpha, K * AMP - gap)
    lim_plus = sp.limit(lower, h, sp.oo)
    lim_minus = sp.limit(upper, h, sp.oo)
    ok = s1 == 1 and s2 == -1 and lim_plus == sp.oo and lim_minus == -sp.oo
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="symbolic k, A, alpha = kA - gamma (gamma > 0), integer h >= 0, constants C1, C2",
        evidence=(f"sin(omega t_h) = {s1}, sin(omega tau_h) = {s2}; the corrected lower bound at t_h tends to "
                  f"{lim_plus} and the upper bound at tau_h to {lim_minus} (the printed bound, without 1/omega, "
                  "has the same limits)"),
        printed=latex_eq(sp.Symbol("t_h"), th),
        consequences="eq:unboundedplus and eq:unboundedminus hold; the shape z of every solution is unbounded.",
    )
