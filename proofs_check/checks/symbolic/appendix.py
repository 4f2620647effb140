"""Symbolic checks of Appendix A (sec:globalexistence): the energy estimate of the existence proof.

Paper: th:glob_existence, stmt:app-gronwall.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check.checks.symbolic.algebra import (
    friction_functions,
    functions_of_t,
    masses,
    n_range,
    notation,
    paper_A,
    paper_l,
    symmetric_symbols,
)
from proofs_check.config import RunConfig
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T

#: the energy identity is checked on generic functions x_i(t) up to this n (the same product rule for
#: every n; beyond it sympy's undefined-function derivatives dominate the run time)
ENERGY_MAX_N = 6


Energy = Callable[[sp.Matrix, sp.Matrix, sp.Matrix], sp.Expr]


def energy_root_norm(Mm: sp.Matrix, A: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """1/2 ||x'||_M^2 + 1/2 <A x, x> with ||y||_M = <M y, y>^(1/2)."""
    xd = x.diff(T)
    return (xd.T * Mm * xd)[0, 0] / 2 + (x.T * A * x)[0, 0] / 2


def energy_printed_norm(Mm: sp.Matrix, A: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """The same with the printed ||y||_M = <M y, y>: 1/2 <M x', x'>^2 + 1/2 <A x, x>."""
    xd = x.diff(T)
    return (xd.T * Mm * xd)[0, 0] ** 2 / 2 + (x.T * A * x)[0, 0] / 2


def energy_identity_residual(n: int, energy: Energy = energy_root_norm) -> sp.Expr:
    """d/dt energy - <l - F(t, x'), x'> along solutions of eqcrawl (x'' from eqcrawl), generic F_i, L_i."""
    m = masses(n)
    Mm = sp.diag(*m)
    Ash = symmetric_symbols(n - 1)
    A = paper_A(Ash)
    L = functions_of_t("L", n - 1)
    l = paper_l(Ash, L)
    x = functions_of_t("x", n)
    xd = x.diff(T)
    F = friction_functions(xd)
    xdd = Mm.inv() * (l - F - A * x)
    dE = sp.diff(energy(Mm, A, x), T).subs({x[i].diff(T, 2): xdd[i] for i in range(n)})
    return sp.expand(dE - ((l - F).T * xd)[0, 0])


def check_energy_identity(cfg: RunConfig) -> Verdict:
    """The energy identity of th:glob_existence's proof: d/dt (1/2||x'||_M^2 + 1/2<Ax,x>) = <l - F, x'>.

    Paper: th:glob_existence (proof, first display).
    """
    ns = [n for n in n_range(cfg) if n <= ENERGY_MAX_N]
    bad = [n for n in ns if energy_identity_residual(n) != 0]
    printed_reading = energy_identity_residual(2, energy_printed_norm) != 0
    ok = not bad and printed_reading
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"n = 2..{ns[-1]}, generic x_i(t), F_i(t, v_i), L_i(t), general symmetric A_sh, symbolic masses "
              "(the same product rule for every n); with the square-root norm (stmt:norm-M)",
        evidence=("taking <eqcrawl, x'> gives d/dt(1/2<Mx',x'> + 1/2<Ax,x>) = <l - F, x'> exactly (A symmetric); "
                  "with the printed ||.||_M (no root) the identity fails (residual nonzero), so it needs the corrected "
                  "definition") if ok else f"failed for n = {bad}; printed reading differs: {printed_reading}",
        printed=_printed_energy(),
        consequences="the a priori bound of th:glob_existence; survives with ||.||_M = <M.,.>^(1/2).",
    )


def check_young_gronwall(cfg: RunConfig) -> Verdict:
    """The Cauchy-Schwarz, Young and Gronwall steps, and the endpoint notation J = [t0, t0 + omega).

    Paper: th:glob_existence (proof): C* = m_min^(-1/2); a <= (1 + a^2)/2; alpha(t) increasing; the bound
    alpha(omega) e^{C^(omega - t0)} (printed) vs alpha(t0 + omega) e^{C^ omega} for J = [t0, t0 + omega).
    """
    # Cauchy-Schwarz + equivalence: |<l, x'>| <= ||l|| ||x'|| <= ||l|| ||x'||_M / sqrt(m_min): ||y||^2 m_min <= <My,y>
    g = sp.symbols("g1:4", nonnegative=True)
    mmin = sp.Symbol("m_min", positive=True)
    y = sp.symbols("y1:4", real=True)
    equiv = sp.expand(sum((mmin + gi) * yi ** 2 for gi, yi in zip(g, y)) - mmin * sum(yi ** 2 for yi in y))
    equiv_ok = all(c.is_nonnegative for c in sp.Poly(equiv, *y).coeffs())
    # Young: a <= (1 + a^2)/2 since the difference is (a - 1)^2/2
    a = sp.Symbol("a", nonnegative=True)
    young_ok = sp.factor((1 + a ** 2) / 2 - a) == (a - 1) ** 2 / 2
    # Gronwall with increasing alpha: phi <= alpha + C int phi gives phi <= alpha(t) e^{C(t - t0)}; the
    # exact Gronwall majorant G = alpha(t) + C int_t0^t alpha(s) e^{C(t-s)} ds is <= alpha(t) e^{C(t-t0)}
    t0, s = sp.symbols("t0 s", real=True)
    C0, Ch, om, h = sp.symbols("C0 Chat omega h", positive=True)
    alpha = lambda t: C0 + Ch / 2 * (t - t0)
    increasing = sp.diff(alpha(T), T).is_positive
    G = alpha(T) + Ch * sp.integrate(alpha(s) * sp.exp(Ch * (T - s)), (s, t0, T))
    slack = sp.simplify((alpha(T) * sp.exp(Ch * (T - t0)) - G).subs(T, t0 + h))   # h = t - t0 > 0
    gronwall_ok = _positive_on_h(slack, h)
    # endpoint: for t in J = [t0, t0 + omega) the bound must be uniform: corrected alpha(t0+omega) e^{C omega}
    corrected_bound = alpha(t0 + om) * sp.exp(Ch * om)
    uniform_ok = _dominates(corrected_bound, alpha(t0 + h) * sp.exp(Ch * h), h, om)
    # printed alpha(omega) e^{C(omega - t0)}: fails for t0 = 1, omega = 1, t close to t0 + omega = 2
    printed_bound = alpha(om) * sp.exp(Ch * (om - t0))
    case = {t0: 1, om: 1, C0: 1, Ch: 1}
    value_printed = printed_bound.subs(case)
    value_at = (alpha(T) * sp.exp(Ch * (T - t0))).subs(case).subs(T, sp.Rational(19, 10))
    printed_fails = sp.N(value_at - value_printed) > 0
    ok = equiv_ok and young_ok and increasing and gronwall_ok and uniform_ok
    return Verdict(
        status=Status.MISPRINT if ok and printed_fails else (Status.HOLDS if ok else Status.FAILS),
        scope="symbolic constants C0, C^, t0, omega; concrete t0 = omega = C0 = C^ = 1 for the endpoint slip",
        evidence=("C* = m_min^(-1/2) works; Young a <= (1+a^2)/2 (difference (a-1)^2/2); alpha(t) = C0 + C^(t-t0)/2 is "
                  "increasing and the Gronwall majorant is <= alpha(t) e^{C^(t-t0)}; but with J = [t0, t0+omega) the "
                  f"printed uniform bound alpha(omega) e^{{C^(omega-t0)}} is exceeded: at t0 = omega = 1, t = 1.9 the "
                  f"bound alpha(t)e^{{C^(t-t0)}} = {sp.N(value_at, 5)} > {sp.N(value_printed, 5)}; the proof mixes "
                  "J = [t0, t0+omega) with [t0, omega) (its last sentence); the corrected uniform bound "
                  "alpha(t0+omega) e^{C^ omega} holds")
        if ok else f"equiv {equiv_ok}, young {young_ok}, increasing {increasing}, gronwall {gronwall_ok}, uniform {uniform_ok}",
        printed=sp.latex(sp.LessThan(sp.Symbol(r"\tfrac12\|\dot x(t)\|_{\mathbb M}^2"),
                                     sp.Function(r"\alpha")(om) * sp.exp(Ch * (om - t0)))),
        corrected=sp.latex(sp.LessThan(sp.Symbol(r"\tfrac12\|\dot x(t)\|_{\mathbb M}^2"),
                                       sp.Function(r"\alpha")(t0 + om) * sp.exp(Ch * om))) + r",\ t\in[t_0,t_0+\omega)",
        consequences="a notation slip (with t0 = 0 both readings agree); the conclusion omega = +infinity survives.",
        details={"printed_bound": float(value_printed), "value_at_t": float(value_at), "t": 1.9},
    )


def _positive_on_h(expr: sp.Expr, h: sp.Symbol) -> bool:
    """expr(h) >= 0 for h > 0: expr(0) = 0 and expr'(h) >= 0, with the derivative's sign decided by sympy."""
    at0 = sp.simplify(expr.subs(h, 0))
    d = sp.simplify(sp.diff(expr, h))
    return at0 == 0 and bool(d.is_nonnegative or sp.simplify(d.rewrite(sp.exp)).is_nonnegative)


def _dominates(upper: sp.Expr, f: sp.Expr, h: sp.Symbol, om: sp.Symbol) -> bool:
    """upper >= f(h) for 0 <= h < omega: f is increasing in h (positive factors) and f(omega) = upper."""
    inc = sp.simplify(sp.diff(f, h)).is_positive
    return bool(inc) and sp.simplify(f.subs(h, om) - upper) == 0


def _printed_energy() -> str:
    """The differentiated energy identity rendered from matrix symbols (root-norm reading)."""
    N = notation()
    energy = N["xd"].T * N["M"] * N["xd"] / 2 + N["x"].T * N["A"] * N["x"] / 2
    return r"\frac{d}{dt}\left(" + sp.latex(energy) + r"\right) = " + sp.latex((N["l"] - N["F"]).T * N["xd"])
