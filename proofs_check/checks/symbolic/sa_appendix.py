"""Symbolic checks of Appendix A (sec:globalexistence): the energy estimate of the existence proof.

Paper: th:glob_existence, stmt:app-gronwall.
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
    masses,
    n_range,
    paper_A,
    paper_l,
    residual_decision,
    spd_integer_matrix,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.matrix_facts import (
    N,
    decide_rows,
    matrix_zero,
    paper_facts,
    polynomial_nonzero,
    shapes,
)
from proofs_check.checks.symbolic.s2_model import sign_or_witness
from proofs_check.config import RunConfig
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import said, tex
from proofs_check.results import Strength, Verdict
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
    """The same with stmt:norm-M's printed ||y||_M (<M y, y>, no root): 1/2 <M x', x'>^2 + 1/2 <A x, x>."""
    g = Judged(paper_statement("stmt:norm-M")).printed("norm")
    return judged_energy(_PRINTED["energy"]().subs(SYMBOLS["qM"], g.subs(SYMBOLS["q"], SYMBOLS["qM"]) ** 2))(Mm, A, x)


def judged_energy(energy: sp.Expr) -> Energy:
    """The judged energy (in qM = <M x', x'>, qA = <A x, x>) as a function of (M, A, x)."""
    def fn(Mm: sp.Matrix, A: sp.Matrix, x: sp.Matrix) -> sp.Expr:
        xd = x.diff(T)
        return energy.xreplace({SYMBOLS["qM"]: (xd.T * Mm * xd)[0, 0], SYMBOLS["qA"]: (x.T * A * x)[0, 0]})
    return fn


#: the appendix's energy identity as the registry prints it (read lazily)
_PRINTED = {name: (lambda name=name: Judged(paper_statement("stmt:app-energy-identity")).value(name))
            for name in ("energy", "dissipation", "supply")}


def energy_identity_residual(n: int, energy: Energy = energy_root_norm, dissipation: sp.Expr | None = None,
                             supply: sp.Expr | None = None) -> sp.Expr:
    """d/dt energy - (supply - dissipation) along solutions of eqcrawl (x'' from eqcrawl), generic F_i, L_i; the
    integrands in Fv = <F(t, x'), x'> and lv = <l, x'> (default: as printed, <l - F, x'>)."""
    dissipation = _PRINTED["dissipation"]() if dissipation is None else dissipation
    supply = _PRINTED["supply"]() if supply is None else supply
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
    on = {SYMBOLS["Fv"]: (F.T * xd)[0, 0], SYMBOLS["lv"]: (l.T * xd)[0, 0]}
    return sp.expand(dE - (supply - dissipation).xreplace(on))


#: <A x, x'>, the third quantity of the derivation for every n (with qM, qA, Fv, lv)
AXV = sp.Symbol(r"\langle\mathbb{A}x,\dot x\rangle", real=True)


@witnesses.cached()
def general_n_energy_rates() -> tuple[sp.Expr, sp.Expr] | None:
    """d/dt qM and d/dt qA along eqcrawl for every n, at symbolic size: d/dt <M x', x'> = x''^T M x' + x'^T M x''
    is 2 (<l, x'> - <F, x'> - <A x, x'>) with M x'' = l - F - A x, and d/dt <A x, x> = 2 <A x, x'>, using only
    M^T = M, A = P^T A_sh P with A_sh^T = A_sh, and that a 1 x 1 matrix is its transpose. In the statement's
    symbols (qM, qA, Fv, lv) and <A x, x'>; None if a step does not close.

    Paper: th:glob_existence (proof, first display), eq:Aenergy.
    """
    S = shapes()
    P, Ash, M, x, F = S["P"], S["A_sh"], S["M"], S["x"], S["F"]
    xd, xdd, l = sp.MatrixSymbol("xdot", N, 1), sp.MatrixSymbol("xddot", N, 1), sp.MatrixSymbol("l", N, 1)
    A = P.T * Ash * P
    dqM = (xdd.T * M * xd + xd.T * M * xdd).subs(xdd, M.I * (l - F - A * x))
    dqA = xd.T * A * x + x.T * A * xd
    rate_M, rate_A = 2 * (xd.T * l - xd.T * F - xd.T * A * x), 2 * xd.T * A * x
    if not (matrix_zero(dqM - rate_M, paper_facts(S), scalar_transposes=True)
            and matrix_zero(dqA - rate_A, paper_facts(S), scalar_transposes=True)):
        return None
    return 2 * (SYMBOLS["lv"] - SYMBOLS["Fv"] - AXV), 2 * AXV


def energy_identity_at_point(n: int, values, Ash: sp.Matrix) -> sp.Expr:
    """The exact test at one n without generic functions (fast at any n): at one instant x, x', F, l are
    symbol vectors, x'' = M^{-1}(l - F - A x), and d/dt energy(qM, qA) is the chain rule with the explicit
    derivatives of qM = x'^T M x' and qA = x^T A x. Returns d/dt energy - (supply - dissipation)."""
    at = {SYMBOLS["n"]: sp.Integer(n)}
    energy, dissipation, supply = (values[k].xreplace(at) for k in ("energy", "dissipation", "supply"))
    m = masses(n)
    Mm, A = sp.diag(*m), paper_A(Ash)
    x, xd, F, l = (sp.Matrix(sp.symbols(f"{name}1:{n + 1}", real=True)) for name in ("x", "xd", "F", "l"))
    xdd = sp.diag(*[1 / mi for mi in m]) * (l - F - A * x)
    qM, qA = (xd.T * Mm * xd)[0, 0], (x.T * A * x)[0, 0]
    dqM, dqA = 2 * (xd.T * Mm * xdd)[0, 0], (xd.T * A * x + x.T * A * xd)[0, 0]
    on = {SYMBOLS["qM"]: qM, SYMBOLS["qA"]: qA}
    dE = sp.diff(energy, SYMBOLS["qM"]).xreplace(on) * dqM + sp.diff(energy, SYMBOLS["qA"]).xreplace(on) * dqA
    flux = {SYMBOLS["Fv"]: (F.T * xd)[0, 0], SYMBOLS["lv"]: (l.T * xd)[0, 0]}
    return sp.expand(dE - (supply - dissipation).xreplace(flux))


def decide_energy_identity(cfg: RunConfig, values) -> Decision:
    """Is energy(t) + int_t0^t dissipation = C_0 + int_t0^t supply along every solution of eqcrawl, i.e.
    d/dt energy = supply - dissipation (C_0 the energy at t_0)?  Exact for n = 2..ENERGY_MAX_N on generic
    functions, then for every n by the rates of qM and qA derived at symbolic size
    (:func:`general_n_energy_rates`): the judged identity must hold identically in qM, qA, <A x, x'>, <F, x'>,
    <l, x'>, which a solution of eqcrawl takes independently (x, x', F, l free at one instant).

    Paper: th:glob_existence (proof, first display).
    """
    ns = [n for n in n_range(cfg) if n <= ENERGY_MAX_N]
    scope = (f"n = 2..{ns[-1]}, generic x_i(t), F_i(t, v_i), L_i(t), general symmetric A_sh, symbolic masses; "
             "with the square-root norm (stmt:norm-M)")
    for n in ns:
        at = {SYMBOLS["n"]: sp.Integer(n)}
        energy, dissipation, supply = (values[k].xreplace(at) for k in ("energy", "dissipation", "supply"))
        res = energy_identity_residual(n, judged_energy(energy), dissipation, supply)
        d = residual_decision(res, scope=scope, strength=Strength.FINITE, where={"n": n},
                              failed=f"n = {n}: d/dt ({tex(energy)}) - ({tex(supply - dissipation)}) "
                              "is not 0 along solutions of eqcrawl")
        if d is not None:
            return d
    literal = energy_identity_residual(2, energy_printed_norm) != 0
    finite = Decision(True, "taking <eqcrawl, x'> gives d/dt(1/2<Mx',x'> + 1/2<Ax,x>) = <l - F, x'> exactly (A "
                      f"symmetric); with the printed ||.||_M (no root) the identity fails: {said(literal)}, so it needs "
                      "the corrected definition", scope, Strength.FINITE)
    rates = general_n_energy_rates()
    if rates is None:
        return Decision(True, f"{finite.evidence}; no general-n argument: the symbolic-size derivation did not close",
                        scope, Strength.FINITE)
    rate_M, rate_A = rates
    q = {SYMBOLS["qM"], SYMBOLS["qA"]}
    if (values["dissipation"].free_symbols | values["supply"].free_symbols) & q:
        return Decision(True, f"{finite.evidence}; no general-n argument for a flux in qM, qA", scope, Strength.FINITE)
    energy = values["energy"]
    judged = (sp.diff(energy, SYMBOLS["qM"]) * rate_M + sp.diff(energy, SYMBOLS["qA"]) * rate_A
              - (values["supply"] - values["dissipation"]))
    rng = random.Random(cfg.seed)
    return decide_rows([("d/dt energy - (supply - dissipation)", judged, sp.Integer(0))],
                       argument=("d/dt <M x', x'> = 2(<l, x'> - <F, x'> - <A x, x'>) and d/dt <A x, x> = 2 <A x, x'> at "
                                 "symbolic size n (M^T = M, A_sh^T = A_sh), and the chain rule in qM, qA"),
                       exact_at=lambda n0: _point_test(n0, values, rng),
                       finite=finite, tested=ns)


def _point_test(n0: int, values, rng: random.Random) -> bool | None:
    """energy_identity_at_point as the exact test of decide_rows: True (0), False (a nonzero polynomial), None."""
    res = energy_identity_at_point(n0, values, spd_integer_matrix(n0 - 1, rng))
    if res == 0:
        return True
    return False if polynomial_nonzero(sp.numer(sp.together(res))) else None


def check_energy_identity(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """The energy identity of th:glob_existence's proof: energy + int dissipation = C_0 + int supply (printed
    1/2||x'||_M^2 + 1/2<Ax,x>, <F, x'>, <l, x'>).

    Paper: th:glob_existence (proof, first display).
    """
    s = sp.Symbol("s")

    def latex(v) -> str:
        return sp.latex(sp.Eq(v["energy"] + sp.Integral(v["dissipation"], (s, SYMBOLS["t0"], T)),
                              SYMBOLS["C0"] + sp.Integral(v["supply"], (s, SYMBOLS["t0"], T)), evaluate=False))
    return judge(judged_or_printed(statement, "stmt:app-energy-identity"), ("energy", "dissipation", "supply"),
                 lambda v: decide_energy_identity(cfg, v), latex=latex, tolerance="none: exact (sympy)",
                 consequences="the a priori bound of th:glob_existence; survives with ||.||_M = <M.,.>^(1/2).")


def gronwall_steps() -> tuple[bool, str]:
    """The Cauchy-Schwarz, Young and Gronwall steps before the uniform bound, in symbolic constants:
    (all verified, what failed)."""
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
    C0, Ch, t0 = (SYMBOLS[x] for x in ("C0", "Chat", "t0"))
    s, h = sp.Symbol("s", real=True), sp.Symbol("h", positive=True)
    increasing = sp.diff(_alpha(T), T).is_positive
    G = _alpha(T) + Ch * sp.integrate(_alpha(s) * sp.exp(Ch * (T - s)), (s, t0, T))
    slack = sp.simplify((_alpha(T) * sp.exp(Ch * (T - t0)) - G).subs(T, t0 + h))   # h = t - t0 > 0
    gronwall_ok = _positive_on_h(slack, h)
    steps = {"norm equivalence": equiv_ok, "Young": young_ok, "alpha increasing": bool(increasing),
             "Gronwall majorant": gronwall_ok}
    return all(steps.values()), ", ".join(k for k, v in steps.items() if not v)


def _alpha(t: sp.Expr) -> sp.Expr:
    """alpha(t) = C_0 + C^(t - t_0)/2 (the proof's increasing function)."""
    return SYMBOLS["C0"] + SYMBOLS["Chat"] / 2 * (t - SYMBOLS["t0"])


def decide_uniform_bound(bound: sp.Expr) -> Decision:
    """Is alpha(t) e^{C^(t - t_0)} <= bound for every t in J = [t_0, t_0 + omega) and all constants?

    alpha(t) e^{C^(t - t_0)} is increasing with supremum alpha(t_0 + omega) e^{C^ omega} on J, so the
    bound holds iff bound - alpha(t_0 + omega) e^{C^ omega} >= 0 (checked for symbolic C_0, C^, omega > 0
    and real t_0; a witness for a failure).

    Paper: stmt:app-gronwall (th:glob_existence, proof).
    """
    C0, Ch, om, t0 = (SYMBOLS[x] for x in ("C0", "Chat", "omega", "t0"))
    scope = "symbolic constants C0, C^, omega > 0, t0 real; J = [t0, t0 + omega)"
    steps_ok, failed = gronwall_steps()
    if not steps_ok:
        return Decision(False, f"the proof's steps failed: {failed}", scope, Strength.PROOF)
    h = sp.Symbol("h", positive=True)
    f = _alpha(t0 + h) * sp.exp(Ch * h)                    # the Gronwall bound at t = t0 + h
    sup = f.subs(h, om)
    if not _dominates(sup, f, h, om):
        return Decision(False, "alpha(t) e^{C^(t-t0)} is not increasing on J", scope, Strength.PROOF)
    points = [{C0: c, Ch: ch, om: o, t0: s} for c in (1, sp.Rational(1, 10)) for ch in (1, 3)
              for o in (1, sp.Rational(1, 2)) for s in (1, 0, -2, 5)]
    ok, wit = _nonnegative(bound - sup, points)
    if ok is None:
        return Decision(None, f"sympy cannot decide the sign of {bound} - alpha(t0 + omega) e^(C^ omega)", scope,
                        Strength.PROOF)
    if ok:
        return Decision(True, "C* = m_min^(-1/2) works; Young a <= (1+a^2)/2; alpha is increasing and the Gronwall "
                        "majorant is <= alpha(t) e^{C^(t-t0)}, whose supremum on J = [t0, t0+omega) is alpha(t0+omega) "
                        f"e^(C^ omega) <= {bound}", scope, Strength.PROOF)
    return Decision(False, f"for t in J close to t0 + omega, alpha(t) e^(C^(t-t0)) -> alpha(t0+omega) e^(C^ omega), "
                    f"which exceeds {bound} (by {-wit['value']:.5g}) at "
                    f"{', '.join(f'{a} = {b}' for a, b in wit.items() if a != 'value')}; the proof mixes J = [t0, t0+omega) "
                    "with [t0, omega) (its last sentence)", scope, Strength.PROOF, wit)


def check_young_gronwall(cfg: RunConfig, statement: Judged) -> Verdict:
    """The Cauchy-Schwarz, Young and Gronwall steps, and the judged uniform bound on J = [t0, t0 + omega).

    Paper: th:glob_existence (proof): C* = m_min^(-1/2); a <= (1 + a^2)/2; alpha(t) increasing; the bound
    alpha(omega) e^{C^(omega - t0)} (printed) vs alpha(t0 + omega) e^{C^ omega} for J = [t0, t0 + omega).
    """
    lhs = sp.Symbol(r"\tfrac12\|\dot x(t)\|_{\mathbb M}^2")
    return judge(statement, ("uniform_bound",), lambda v: decide_uniform_bound(v["uniform_bound"]),
                 latex=lambda v: sp.latex(sp.LessThan(lhs, v["uniform_bound"])) + r",\ t\in[t_0,t_0+\omega)",
                 tolerance="none: exact (sympy); a witness is evaluated at 40 digits",
                 consequences="a notation slip (with t0 = 0 both readings agree); the conclusion omega = +infinity survives.")


def _nonnegative(expr: sp.Expr, points: list[dict]) -> tuple[bool | None, dict]:
    """expr >= 0 for all constants (sympy assumptions), else a witness, else None (:func:`sign_or_witness`).

    First with e^{C^ omega} written 1 + u, u > 0 (C^ omega > 0): a polynomial in positive symbols whose
    expanded terms are all positive is decided by sympy's assumptions.
    """
    Ch, om = SYMBOLS["Chat"], SYMBOLS["omega"]
    u = sp.Symbol("u", positive=True)
    if sp.expand(expr.subs(sp.exp(Ch * om), 1 + u)).is_nonnegative:
        return True, {}
    return sign_or_witness(sp.factor(sp.expand(expr)), points, strict=False)


def _positive_on_h(expr: sp.Expr, h: sp.Symbol) -> bool:
    """expr(h) >= 0 for h > 0: expr(0) = 0 and expr'(h) >= 0, with the derivative's sign decided by sympy."""
    at0 = sp.simplify(expr.subs(h, 0))
    d = sp.simplify(sp.diff(expr, h))
    return at0 == 0 and bool(d.is_nonnegative or sp.simplify(d.rewrite(sp.exp)).is_nonnegative)


def _dominates(upper: sp.Expr, f: sp.Expr, h: sp.Symbol, om: sp.Symbol) -> bool:
    """upper >= f(h) for 0 <= h < omega: f is increasing in h (positive factors) and f(omega) = upper."""
    inc = sp.simplify(sp.diff(f, h)).is_positive
    return bool(inc) and sp.simplify(f.subs(h, om) - upper) == 0
