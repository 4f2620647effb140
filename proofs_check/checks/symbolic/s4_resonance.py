"""Symbolic checks of Example ex:resonance (Section 4) and Remark rem:displacement.

Paper: ex:resonance, eq:bound, eq:example2, eq:res_osc, stmt:res-green, stmt:res-integral, stmt:res-th,
stmt:res-alpha, rem:displacement.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp
from sympy.simplify.fu import TR8

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    is_zero,
    judged_or_printed,
    latex_eq,
    n_range,
    n_scope,
    paper_A,
    paper_l,
)
from proofs_check.checks.symbolic.matrix_facts import N, matrix_zero, p_entry, paper_facts, row_at, row_of, shapes
from proofs_check.checks.symbolic.s2_model import sign_or_witness, zero_or_witness
from proofs_check.checks.symbolic.witness_export import (
    record_equal,
    record_integer_zero,
    record_integral,
    record_limit,
    record_sign,
)
from proofs_check.config import RunConfig
from proofs_check.examples import RESONANCE_A, RESONANCE_K
from proofs_check.friction import smooth_dry
from proofs_check.model import projection_matrix
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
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


def general_n_displacement(sign: int = 1) -> bool:
    """rem:displacement for every n, at symbolic size and symbolic index: P^T A_sh (P (xi + x) - L) -
    P^T A_sh (P x - (L - sign P xi)) is the zero matrix for any A_sh (block algebra alone, sign = 1), and
    (P xi)_i = xi_{i+1} - xi_i for every 1 <= i <= n - 1 (P_ik = delta_{k,i+1} - delta_{k,i}), the constant
    embedded in L_i. ``sign = -1`` is the altered statement of the tests.

    Paper: rem:displacement.
    """
    S = shapes()
    P, Ash, x, L = S["P"], S["A_sh"], S["x"], S["L"]
    xi = sp.MatrixSymbol("xi", N, 1)
    if not matrix_zero(P.T * Ash * (P * (xi + x) - L) - P.T * Ash * (P * x - (L - sign * P * xi)), paper_facts(S)):
        return False
    e = sp.IndexedBase("xi")
    i = sp.Symbol("i", integer=True)
    row = row_at(lambda r: row_of(p_entry, lambda c: e[c], r, N), lo=1, gap=1)
    return row is not None and sp.expand(row - (e[i + 1] - e[i])) == 0


def check_displacement(cfg: RunConfig) -> Verdict:
    """rem:displacement: a constant reference configuration xi changes eqcrawl only through L_i -> L_i - (xi_{i+1} - xi_i).

    Paper: rem:displacement.
    """
    ok = all(is_zero(displacement_residual(n)) for n in n_range(cfg))
    general = general_n_displacement()
    if general and not ok:
        return Verdict(Status.UNDETERMINED, n_scope(cfg), "the symbolic-size derivation and the exact test at some n "
                       "disagree", strength=Strength.FINITE)
    scope = (f"symbolic n: P^T A_sh (P (xi + x) - L) = P^T A_sh (P x - (L - P xi)) at symbolic size for any A_sh, and "
             f"(P xi)_i = xi_(i+1) - xi_i at a symbolic index; and {n_scope(cfg)} exactly, diagonal A_sh with "
             "symbolic k_i" if general else n_scope(cfg) + ", diagonal A_sh with symbolic k_i")
    return Verdict(Status.HOLDS if ok else Status.FAILS, scope,
                   "the elastic force P^T A_sh (P(xi + x) - L) equals P^T A_sh (P x - (L - P xi)), and the inertia "
                   "and friction terms see only x'' and x', so positions may be read as displacements",
                   printed=r"\xi_{i+1}+x_{i+1}-\xi_i-x_i=z_i+(\xi_{i+1}-\xi_i)",
                   strength=Strength.PROOF if general and ok else Strength.FINITE)


K, AMP = sp.symbols("k A", positive=True)


S = sp.Symbol("s", real=True)


OMEGA = sp.sqrt(2 * K)


#: a positive symbol standing for omega inside integrals (sympy integrates faster; substituted back)
W = sp.Symbol("omega", positive=True)


def integrate_trig(integrand: sp.Expr) -> sp.Expr:
    """int_0^t integrand ds for products of sines and cosines: product-to-sum (TR8) first, with omega
    kept as a positive symbol, then omega = sqrt(2k) substituted back."""
    f = sp.expand(TR8(integrand.subs(OMEGA, W)))
    value = sp.simplify(sp.integrate(f, (S, 0, T)))
    if witnesses.active():  # the witness: product-to-sum as an identity, and the antiderivative
        record_equal(integrand.subs(OMEGA, W), f, note="product-to-sum (TR8)")
        record_integral(f, S, sp.Integer(0), T, sp.integrate(f, S), value)
    return value.subs(W, OMEGA)


def example2_derived() -> tuple[sp.Expr, sp.Expr]:
    """x'' = -F - (A x - l) from eqcrawl + eq:Aenergy with n = 2, m = 1, A_sh = k, L_1 = A cos(omega t), in the
    statement symbols (x1, x2 the positions at t, F1, F2 the forces F_i(t, x_i'))."""
    k, A, t = (SYMBOLS[x] for x in ("k", "A", "t"))
    x = sp.Matrix([SYMBOLS["x1"], SYMBOLS["x2"]])
    F = sp.Matrix([SYMBOLS["F1"], SYMBOLS["F2"]])
    rhs = -F - (paper_A(sp.Matrix([[k]])) * x - paper_l(sp.Matrix([[k]]), sp.Matrix([A * sp.cos(sp.sqrt(2 * k) * t)])))
    return sp.expand(rhs[0]), sp.expand(rhs[1])


def _sample(*names: str) -> list[dict]:
    """Sample points of the statement symbols ``names`` for numeric witnesses (positions, forces, k, A, t)."""
    grid = {"k": (2, sp.Rational(1, 2)), "A": (3, 1), "t": (1, sp.Rational(7, 3)), "x1": (1, -2), "x2": (3,),
            "F1": (sp.Rational(1, 2), 0), "F2": (-1,), "p": (2, 0)}
    pts: list[dict] = [{}]
    for name in names:
        pts = [{**q, SYMBOLS[name]: v} for q in pts for v in grid[name]]
    return pts


def decide_equations(judged: tuple[sp.Expr, ...], derived: tuple[sp.Expr, ...], names: tuple[str, ...],
                     scope: str, what: str) -> Decision:
    """Is each judged right-hand side identically the derived one?  Exact (sympy), a witness for a failure."""
    points = _sample(*names)
    for i, (f, f0) in enumerate(zip(judged, derived), start=1):
        ok, wit = zero_or_witness(sp.expand(f - f0), points, sides=(f, f0))
        if ok is False:
            return Decision(False, f"equation {i}: {tex(f)}, but {what} gives {tex(f0)}", scope, Strength.PROOF,
                            {"equation": i, **wit})
        if ok is None:
            return Decision(None, f"sympy cannot simplify equation {i}: {tex(f - f0)} (only its floating-point samples are 0)", scope,
                            Strength.PROOF)
    return Decision(True, f"every equation equals {what} term by term", scope, Strength.PROOF)


def check_example2(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:example2: the judged right-hand sides x_1'', x_2'' are eqcrawl's with ex:resonance's data.

    Paper: eq:example2.
    """
    x1dd, x2dd = sp.Symbol(r"\ddot x_1"), sp.Symbol(r"\ddot x_2")
    return judge(judged_or_printed(statement, "eq:example2"), ("rhs_1", "rhs_2"),
                 lambda v: decide_equations((v["rhs_1"], v["rhs_2"]), example2_derived(),
                                            ("F1", "F2", "x1", "x2", "k", "A", "t"),
                                            "symbolic k, A > 0, generic F_1, F_2", "-F - (A x - l) from eqcrawl"),
                 latex=lambda v: latex_eq(x1dd, v["rhs_1"]) + r",\ " + latex_eq(x2dd, v["rhs_2"]),
                 tolerance="none: exact (sympy)", consequences="eq:res_osc is derived from it.")


def decide_res_osc(stiffness: sp.Expr, forcing: sp.Expr, p_def: sp.Expr) -> Decision:
    """Does the shape w = x_2 - x_1 of every solution of eqcrawl with ex:resonance's data solve
    w'' + stiffness w = forcing, with p = p_def?  w'' = x_2'' - x_1'' from the derived system; exact.

    Paper: eq:res_osc.
    """
    r1, r2 = example2_derived()
    x1, x2 = SYMBOLS["x1"], SYMBOLS["x2"]
    residual = sp.expand((r2 - r1) + stiffness * (x2 - x1) - forcing.subs(SYMBOLS["p"], p_def))
    return decide_equations((residual,), (sp.Integer(0),), ("F1", "F2", "x1", "x2", "k", "A", "t"),
                            "symbolic k, A > 0, generic F_1, F_2",
                            "w'' + stiffness w - forcing = 0 with w'' = x_2'' - x_1''")


def check_res_osc(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:res_osc: the shape z = x2 - x1 solves w'' + stiffness w = forcing (printed 2k, p + 2kA cos(omega t),
    p = F_1 - F_2).

    Paper: eq:res_osc.
    """
    w = sp.Symbol("w")
    return judge(judged_or_printed(statement, "eq:res_osc"), ("stiffness", "forcing", "p_def"),
                 lambda v: decide_res_osc(v["stiffness"], v["forcing"], v["p_def"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\ddot w") + v["stiffness"] * w, v["forcing"]) + r",\ "
                 + latex_eq(SYMBOLS["p"], v["p_def"]),
                 tolerance="none: exact (sympy)",
                 consequences="stmt:res-green and the unboundedness argument start from it.")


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


def green_conditions(kernel: sp.Expr) -> dict[str, sp.Expr]:
    """The residuals that must vanish for w = w_h + int_0^t K(t, s) g(s) ds to solve w'' + 2k w = g for
    every forcing g: by the Leibniz rule w'' + 2k w - g = int_0^t (K_tt + 2k K) g ds + (d/dt K(t,t) +
    K_t(t,t)) g(t) + K(t,t) g'(t) - g(t), which is 0 for every g iff these three are 0."""
    return {"K_tt + 2k K = 0": sp.diff(kernel, T, 2) + OMEGA ** 2 * kernel,
            "K(t, t) = 0": kernel.subs(S, T),
            "K_t(t, t) = 1": sp.diff(kernel, T).subs(S, T) - 1}


def _points(*names: str) -> list[dict]:
    """Sample points of the statement symbols ``names`` (k, A, t, s, alpha), for numeric witnesses."""
    grid = {"k": (2, sp.Rational(1, 2), 3), "A": (3, 1), "t": (1, sp.Rational(7, 3), 5),
            "s": (sp.Rational(1, 3), sp.Rational(1, 2)), "alpha": (1, sp.Rational(1, 4))}
    pts: list[dict] = [{}]
    for name in names:
        pts = [{**p, SYMBOLS[name]: v} for p in pts for v in grid[name]]
    return pts


def decide_green(kernel: sp.Expr) -> Decision:
    """Is w = w_h + int_0^t K(t, s) g(s) ds a solution of w'' + 2k w = g for every g?  Exact, symbolic k.

    Paper: stmt:res-green.
    """
    scope = "symbolic k > 0, t, s; every forcing g (Leibniz rule under the integral)"
    for name, res in green_conditions(kernel).items():
        ok, wit = zero_or_witness(res, _points("k", "t", "s"))
        if ok is False:
            return Decision(False, f"{name} fails: residual {tex(sp.simplify(res))}", scope, Strength.PROOF,
                            {"condition": name, **wit})
        if ok is None:
            return Decision(None, f"sympy cannot simplify the residual of {name}, {tex(res)} (only its floating-point samples are 0)", scope,
                            Strength.PROOF)
    return Decision(True, "K_tt + 2k K = 0, K(t, t) = 0 and K_t(t, t) = 1 exactly, so w'' + 2k w = g for every g",
                    scope, Strength.PROOF)


def check_res_green(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:res-green: every solution of eq:res_osc is w_h + int_0^t K(t, s)[p(s) + 2kA cos(omega s)] ds with the
    judged kernel K (printed sin(omega(t-s)), without the factor 1/omega).

    Paper: stmt:res-green (ex:resonance).
    """
    g = sp.Function("g")
    w = sp.Symbol("w(t)")
    return judge(statement, ("kernel",), lambda v: decide_green(v["kernel"]),
                 latex=lambda v: latex_eq(w, sp.Symbol("w_h") + sp.Integral(v["kernel"] * g(S), (S, 0, T))),
                 tolerance="none: exact (sympy)",
                 consequences=("stmt:res-integral's use and the two-sided bound inherit the missing 1/sqrt(2k); "
                               "eq:unboundedplus/minus survive since (kA - alpha)/sqrt(2k) > 0."))


def resonance_integral(arg_of_cos: Callable[[sp.Expr], sp.Expr]) -> sp.Expr:
    """int_0^t sin(omega(t-s)) cos(arg(s)) ds, simplified."""
    return integrate_trig(sp.sin(OMEGA * (T - S)) * sp.cos(arg_of_cos(S)))


def decide_integral(factor: sp.Expr, value: sp.Expr) -> Decision:
    """Is int_0^t sin(omega(t-s)) factor(s, t) ds = value(t) for every t and k > 0?  Exact (sympy integrate).

    Paper: stmt:res-integral.
    """
    scope = "symbolic k > 0, t"
    integral = integrate_trig(sp.sin(OMEGA * (T - S)) * factor)
    if integral.has(sp.Integral):
        return Decision(None, f"sympy cannot integrate sin(omega(t-s)) {factor}", scope, Strength.PROOF)
    ok, wit = zero_or_witness(sp.expand_trig(integral - value), _points("k", "t"))
    if ok is None:
        return Decision(None, f"sympy cannot simplify {integral} - ({value}) (only its floating-point samples are 0)", scope, Strength.PROOF)
    return Decision(ok, f"the integral is {tex(integral)}" + ("" if ok else f", not {tex(value)}"), scope, Strength.PROOF, wit)


def check_res_integral(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:res-integral: int_0^t sin(omega(t-s)) factor ds = value (printed factor cos(omega t), value t/2 sin(omega t)).

    Paper: stmt:res-integral (ex:resonance).
    """
    return judge(statement, ("factor", "value"), lambda v: decide_integral(v["factor"], v["value"]),
                 latex=lambda v: latex_eq(sp.Integral(sp.sin(OMEGA * (T - S)) * v["factor"], (S, 0, T)), v["value"]),
                 tolerance="none: exact (sympy)",
                 consequences="only the argument is misprinted; the bound and eq:unboundedplus/minus use the intended form.")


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


def _bound_points() -> list[dict]:
    """Admissible (k, A, alpha in (0, kA)) and times t >= 0 (peaks, troughs and others) for witnesses."""
    k, A, al, t = (SYMBOLS[x] for x in ("k", "A", "alpha", "t"))
    pts = []
    for kv, Av, av in ((2, 3, 1), (2, 3, 5), (sp.Rational(1, 2), 1, sp.Rational(1, 4)), (8, 1, 4)):
        om = sp.sqrt(2 * kv)
        times = [(2 * h + sp.Rational(1, 2)) * sp.pi / om for h in (0, 1, 3)]
        times += [tt + sp.pi / om for tt in times] + [sp.Integer(1), sp.Rational(5, 2)]
        pts += [{k: kv, A: Av, al: av, t: tv} for tv in times]
    return pts


def decide_res_bound(lower: sp.Expr, upper: sp.Expr) -> Decision:
    """Is lower(t) <= w(t) - w_h(t) <= upper(t) for t >= 0, every solution of eq:res_osc with |p| <= alpha?

    True when the judged bounds contain [exact - alpha t/omega, exact + alpha t/omega], exact = (kA t/omega)
    sin(omega t): w - w_h - exact = (1/omega) int_0^t sin(omega(t-s)) p(s) ds (stmt:res-green corrected), of
    modulus <= alpha t/omega. False when F = 0 (admissible: (A1)-(A3), (A4*), eq:bound for every alpha in
    (0, kA)), whose w - w_h is exactly ``exact``, leaves the bounds at some admissible (k, A, alpha, t).

    Paper: the two-sided bound of ex:resonance (stmt:res-integral).
    """
    k, A, al, t = (SYMBOLS[x] for x in ("k", "A", "alpha", "t"))
    tau = sp.Symbol("tau", positive=True)          # t >= 0 (t = 0 is the trivial 0 <= 0)
    om = sp.sqrt(2 * k)
    if not corrected_bound_holds():
        return Decision(False, "the Green's-function identity behind the bound failed", "", Strength.PROOF)
    exact = k * A * t * sp.sin(om * t) / om
    slack = al * t / om
    scope = "symbolic k, A, alpha > 0, t > 0 for the bound; F = 0 at admissible (k, A, alpha, t) for a counterexample"
    contains = [sign_or_witness((exact - slack - lower).subs(t, tau), [], strict=False)[0],
                sign_or_witness((upper - exact - slack).subs(t, tau), [], strict=False)[0]]
    if all(contains):
        return Decision(True, "the bounds contain (kA t/omega) sin(omega t) -+ alpha t/omega, the range of w - w_h "
                        "when |p| <= alpha (w - w_h - (kA t/omega) sin(omega t) = (1/omega) int sin(omega(t-s)) p(s) ds)",
                        scope, Strength.PROOF)
    for side, gap in (("lower", exact - lower), ("upper", upper - exact)):
        ok, wit = sign_or_witness(gap, _bound_points(), strict=False)
        if ok is False:
            return Decision(False, f"with F = 0 (admissible), w - w_h = (kA t/omega) sin(omega t) leaves the {side} bound "
                            f"(by {-wit['value']:.6g} at {', '.join(f'{a} = {b}' for a, b in wit.items() if a != 'value')})",
                            scope, Strength.PROOF, {"side": side, "solution": "F = 0, p = 0", **wit})
    return Decision(None, "the bounds neither contain (kA t/omega) sin(omega t) -+ alpha t/omega nor exclude the F = 0 "
                    "solution at the sampled (k, A, alpha, t)", scope, Strength.PROOF)


def check_res_bound(cfg: RunConfig, statement: Judged) -> Verdict:
    """The two-sided bound lower(t) + w_h <= w <= upper(t) + w_h (printed (-+alpha + kA sin(omega t)) t, without 1/omega).

    Paper: ex:resonance (the inequality after stmt:res-integral), from eq:bound.
    """
    w, wh = sp.Symbol("w(t)"), sp.Symbol("w_h")
    return judge(statement, ("lower", "upper"), lambda v: decide_res_bound(v["lower"], v["upper"]),
                 latex=lambda v: sp.latex(sp.LessThan(v["lower"] + wh, w)) + r",\ "
                 + sp.latex(sp.LessThan(w, v["upper"] + wh)),
                 tolerance="none: exact (sympy); a counterexample is evaluated at 40 digits",
                 consequences="eq:unboundedplus/minus survive: (kA - alpha) t_h / sqrt(2k) -> +infinity (see stmt:res-th).")


def sup_abs_friction() -> tuple[sp.Expr, sp.Expr]:
    """(inf, sup) of F(v) = atan(v)(5 - atan v)/4: F = g(atan v), g(a) = a(5-a)/4 increasing on (-pi/2, pi/2)."""
    a = sp.Symbol("a", real=True)
    g = smooth_dry().expr.subs(sp.atan(V), a)
    assert sp.atan(V) not in g.atoms(sp.atan)
    increasing = sp.solve_univariate_inequality(sp.diff(g, a) > 0, a, relational=False)
    assert sp.Interval(-sp.pi / 2, sp.pi / 2).is_subset(increasing)
    if isinstance(increasing, sp.Interval) and increasing.sup.is_finite:  # g' > 0 up to sup > pi/2
        record_sign(increasing.sup - sp.pi / 2, 1, note="g' > 0 on (-pi/2, pi/2): the end of g' > 0 is past pi/2")
    return sp.expand(g.subs(a, -sp.pi / 2)), sp.expand(g.subs(a, sp.pi / 2))


def decide_res_alpha(alpha: sp.Expr) -> Decision:
    """Is |F_1| + |F_2| <= alpha < kA (k = 2, A = 3) for F_1 = F_2 = atan(v)(5 - atan v)/4?

    |F_1| + |F_2| has supremum 2 sup|F| (each F_i reaches its range independently), computed exactly from F's
    interval of monotonicity; both inequalities are decided by sympy (a 40-digit witness for a failure).

    Paper: stmt:res-alpha, eq:bound.
    """
    lo, hi = sup_abs_friction()
    need = 2 * sp.Max(sp.Abs(lo), sp.Abs(hi))          # sup (|F_1| + |F_2|)
    kA = sp.Integer(RESONANCE_K * RESONANCE_A)
    scope = "exact (sympy: F's interval of monotonicity; the sign of alpha - sup and kA - alpha)"
    law = smooth_dry().expr
    a = sp.Symbol("a", real=True)
    if law.subs(V, 0) != 0 or not ((a * (5 - a)).subs(a, sp.pi / 2).is_positive
                                   and (a * (5 - a)).subs(a, -sp.pi / 2).is_negative):
        return Decision(False, "the law violates (A3) or (A4*)", scope, Strength.PROOF, {"law": str(law)})
    # the signs sympy decided in Abs and Max (lo < 0 < hi, |lo| > |hi|), and alpha against the supremum
    for value, sign, note in ((lo, -1, "inf F < 0"), (hi, 1, "sup F > 0"), (-lo - hi, 1, "|inf F| > |sup F|")):
        if sp.sign(value) == sign:
            record_sign(value, sign, note=note)
    if need == 2 * -lo and alpha - need == 0:
        record_equal(alpha, 2 * -lo, note="alpha = sup(|F_1| + |F_2|) = 2 |inf F|")
    for what, gap, strict in (("|F_1| + |F_2| <= alpha", alpha - need, False), ("alpha < kA = 6", kA - alpha, True)):
        ok, wit = sign_or_witness(gap, [{}], strict=strict)
        if ok is False:
            return Decision(False, f"{what} fails: alpha = {tex(alpha)}, sup(|F_1| + |F_2|) = {tex(need)}", scope,
                            Strength.PROOF, {"inequality": what, **wit})
        if ok is None:
            return Decision(None, f"sympy cannot decide {what} for alpha = {tex(alpha)} (numerically on the edge)",
                            scope, Strength.PROOF)
    return Decision(True, f"F ranges over ({tex(lo)}, {tex(hi)}), so |F_1| + |F_2| < {tex(need)} <= alpha = {tex(alpha)} "
                    f"< 6 = kA; F(0) = 0 and v F(v) > 0 for v != 0", scope, Strength.PROOF)


def check_res_alpha(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """stmt:res-alpha: for F = atan(v)(5 - atan v)/4 the judged alpha (printed 5pi/4 + pi^2/8) satisfies eq:bound,
    |F_1| + |F_2| <= alpha in (0, 6) = (0, kA).

    eq:bound (a hypothesis, no parts of its own) is checked through this instance: its statement judges
    stmt:res-alpha's printed alpha.

    Paper: stmt:res-alpha, eq:bound (k = 2, A = 3).
    """
    st = judged_or_printed(statement, "stmt:res-alpha")
    return judge(st, ("alpha",), lambda v: decide_res_alpha(v["alpha"]),
                 latex=lambda v: sp.latex(sp.Eq(sp.Symbol(r"\alpha"), v["alpha"], evaluate=False)),
                 tolerance="none: exact (sympy)",
                 consequences="fig:resonance's parameters satisfy eq:bound; the example applies to them.")


def _limit_is(expr: sp.Expr, h: sp.Symbol, target: sp.Expr) -> bool:
    """lim_{h -> oo} expr == target (False where sympy returns anything else or gives up)."""
    try:
        return sp.limit(expr, h, sp.oo) == target
    except (NotImplementedError, ValueError):  # pragma: no cover - sympy giving up
        return False


def decide_res_th(t_h: sp.Expr, tau_h: sp.Expr) -> Decision:
    """Does w(t_h) -> +infinity and w(tau_h) -> -infinity for every solution of eq:res_osc under eq:bound?

    True when sin(omega t_h) = 1, sin(omega tau_h) = -1 for every integer h >= 0 (so the corrected bound of
    stmt:res-integral gives w(t_h) >= (kA - alpha) t_h/omega + C_2 and w(tau_h) <= -(kA - alpha) tau_h/omega - C_2)
    and t_h, tau_h -> +infinity. False when the solution with F = 0 (admissible), w = (kA t/omega) sin(omega t),
    is <= 0 at t_h (or >= 0 at tau_h) for sampled large h, or the sequence does not tend to +infinity.

    Paper: stmt:res-th, eq:unboundedplus, eq:unboundedminus.
    """
    k, A, h = SYMBOLS["k"], SYMBOLS["A"], SYMBOLS["h"]
    om = sp.sqrt(2 * k)
    tau = tau_h.subs(SYMBOLS["t_h"], t_h)
    scope = "symbolic k, A, alpha = kA - gamma (gamma > 0), integer h >= 0, constants C1, C2"
    C1, C2, gap = sp.Symbol("C1", real=True), sp.Symbol("C2", real=True), sp.Symbol("gamma", positive=True)
    late = range(100, 108)
    pts = [{k: kv, A: 1} for kv in (2, sp.Rational(1, 2))]
    for name, seq, peak, sign in (("t_h", t_h, 1, 1), ("tau_h", tau, -1, -1)):
        s = sp.simplify(sp.sin(om * seq))
        if s == peak and _limit_is(seq, h, sp.oo):
            c = sp.simplify(sp.cos(om * seq))
            wh = C1 * c + C2 * s
            bound = sign * (-(K * AMP - gap) + K * AMP * s * sign) * seq / om + wh
            if _limit_is(bound, h, sign * sp.oo):
                _record_at_integer_h(om * seq, s, c)
                record_limit(seq, h, sp.oo, note=f"{name} -> oo")
                record_limit(bound, h, sign * sp.oo, note=f"the corrected bound at {name}")
                continue
        # the F = 0 solution w = (kA t/omega) sin(omega t) (w_h = 0) along the judged sequence
        for p in pts:
            for hv in late:
                val = _numeric_value(sign * K * AMP * seq * sp.sin(om * seq) / om, {**p, h: hv})
                if val is not None and val <= 0:
                    return Decision(False, f"{name} = {tex(seq)}: the solution with F = 0 (admissible), w = (kA t/omega) "
                                    f"sin(omega t), has {'w <= 0' if sign > 0 else 'w >= 0'} at {name} for h = {hv}, "
                                    f"so w({name}) does not tend to {'+' if sign > 0 else '-'}infinity", scope,
                                    Strength.PROOF, {"sequence": name, "h": hv, "k": str(p[k]), "A": "1",
                                                     "solution": "F = 0", "value": val})
        if not _limit_is(seq, h, sp.oo):
            return Decision(False, f"{name} = {tex(seq)} does not tend to +infinity", scope, Strength.PROOF,
                            {"sequence": name, "limit": str(sp.limit(seq, h, sp.oo))})
        return Decision(None, f"sympy cannot simplify sin(omega {name}) = {tex(s)} to {peak}, and the F = 0 solution "
                        f"does not refute the limit at the sampled h", scope, Strength.PROOF)
    return Decision(True, "sin(omega t_h) = 1 and sin(omega tau_h) = -1 for every integer h; the corrected bound of "
                    "stmt:res-integral at t_h tends to +oo and at tau_h to -oo (the printed bound, without 1/omega, has "
                    "the same limits)", scope, Strength.PROOF)


def _record_at_integer_h(angle: sp.Expr, sine: sp.Expr, cosine: sp.Expr) -> None:
    """The witnesses of sin(angle) = sine and cos(angle) = cosine for integer h (sympy evaluates both on
    construction): the angle expanded (an identity), and the two values at it (integer identities)."""
    flat = sp.expand(angle)
    record_equal(angle, flat, note="the angle omega t, expanded")
    for fn, value in ((sp.sin, sine), (sp.cos, cosine)):
        record_integer_zero(sp.Add(fn(flat, evaluate=False), sp.Mul(-1, value, evaluate=False), evaluate=False),
                            note=f"{fn.__name__}(omega t) at integer h")


def _numeric_value(expr: sp.Expr, point: dict) -> float | None:
    """expr at ``point`` as a float (None if not a finite real number)."""
    val = sp.N(expr.subs(point), 30)
    return float(val) if val.is_real and val.is_finite else None


def check_res_th(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """stmt:res-th: along the judged t_h (printed (2h + 1/2) pi/omega) w -> +infinity, along tau_h (printed
    t_h + pi/omega) w -> -infinity, from the corrected two-sided bound (eq:unboundedplus/minus).

    ex:resonance and eq:unboundedplus/minus (no parts of their own) are checked through stmt:res-th's printed parts.

    Paper: stmt:res-th, eq:unboundedplus, eq:unboundedminus.
    """
    st = judged_or_printed(statement, "stmt:res-th")
    return judge(st, ("t_h", "tau_h"), lambda v: decide_res_th(v["t_h"], v["tau_h"]),
                 latex=lambda v: latex_eq(SYMBOLS["t_h"], v["t_h"]) + r",\ " + latex_eq(sp.Symbol(r"\tau_h"), v["tau_h"]),
                 tolerance="none: exact (sympy); a counterexample is evaluated at 30 digits",
                 consequences="eq:unboundedplus and eq:unboundedminus hold; the shape z of every solution is unbounded.")
