"""Section 6's barycentre velocity: u' = -r(t) u + b(t) and its solution eq:linearsol, the bound on r(t)
(stmt:r-bound), and the incompetence of constant viscous friction (prop:incomp).

Paper: eq:linearsol, stmt:r-bound, prop:incomp.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import judged_or_printed, latex_eq, masses, n_range, n_scope, ones
from proofs_check.checks.symbolic.general_n import decide_against_reference
from proofs_check.checks.symbolic.matrix_facts import N, matrix_zero, paper_facts, shapes
from proofs_check.checks.symbolic.s2_model import sign_or_witness, zero_or_witness
from proofs_check.checks.symbolic.s6_viscous.barycentre import MTOT, Q_matrix, general_n_1card, zero_with_total_mass
from proofs_check.checks.symbolic.s6_viscous.linear import viscous_coefficients
from proofs_check.checks.symbolic.witness_export import record_equal, record_nonnegative
from proofs_check.config import RunConfig
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


# ---------------------------------------------------------------------- eq:linearsol, r(t)
def u_equation_residual(n: int) -> sp.Expr:
    """u' + r u - b with u = xbar', r = (1/M) sum mu_i, b = -(1/M) 1^T V Q z', using eq:1card and x' = u 1 + Q z'."""
    m = masses(n)
    M = MTOT
    mu = viscous_coefficients(n)
    zd = sp.Matrix(sp.symbols(f"zdot1:{n}", real=True))
    u = sp.Symbol("u", real=True)
    xdot = u * ones(n) + Q_matrix(m) * zd
    udot = -sum(mu[i] * xdot[i] for i in range(n)) / M           # eq:1card
    r = sum(mu) / M
    b = -(ones(n).T * sp.diag(*mu) * Q_matrix(m) * zd)[0, 0] / M
    return sp.expand(udot + r * u - b)


def linearsol_formula(homogeneous: sp.Expr, kernel: sp.Expr) -> Callable[[sp.Expr, sp.Expr, sp.Expr], sp.Expr]:
    """u(t) = homogeneous u0 + int_0^t kernel b(s) ds with R_t = int_0^t r, R_s = int_0^s r (generic r, b)."""
    s, tau = sp.symbols("s tau", real=True)

    def formula(r, b, u0):
        Rt, Rs = sp.Integral(r(tau), (tau, 0, T)), sp.Integral(r(tau), (tau, 0, s))
        on = {SYMBOLS["R_t"]: Rt, SYMBOLS["R_s"]: Rs}
        return homogeneous.xreplace(on) * u0 + sp.Integral(kernel.xreplace(on) * b(s), (s, 0, T))
    return formula


def linearsol_residual(formula: Callable[[sp.Expr, sp.Expr, sp.Expr], sp.Expr] | None = None,
                       initial: bool = False) -> sp.Expr:
    """u' + r(t) u - b(t) (or, ``initial``, u(0) - u0) for the u(t) that ``formula(r, b, u0)`` builds (default:
    eq:linearsol as printed), generic r, b, u0; zero iff it solves the equation (takes the value u0 at 0)."""
    r, b = sp.Function("r"), sp.Function("b")
    u0 = sp.Symbol("u0", real=True)
    if formula is None:
        st = Judged(paper_statement("eq:linearsol"))
        formula = linearsol_formula(st.value("homogeneous"), st.value("kernel"))
    u = formula(r, b, u0)
    if initial:
        return sp.simplify(u.subs(T, 0).doit() - u0)
    return sp.simplify(sp.diff(u, T) + r(T) * u - b(T))


#: the points of _linearsol_witness, cheapest first: with r = 1 the integrals are elementary (R_t = t), so a
#: wrong formula is usually shown at once; r = 1 + t/2 separates forms that agree for constant r
WITNESS_RATES = ((sp.Integer(1), "1"), (1 + T / 2, "1 + t/2"))


def _linearsol_witness(residual: sp.Expr) -> dict:
    """The residual for r(t) = 1 (then 1 + t/2), b(t) = cos t, u0 = 1 at t = 1/2, where it is certainly nonzero
    ({} if not): above 1e-12 at 20 digits, or signed by a certified ball (a residual e^-60 b(t) is a witness)."""
    from proofs_check.checks.symbolic.inequalities import ball_sign

    for rate, text in WITNESS_RATES:
        e = residual.replace(sp.Function("r"), lambda y, rate=rate: rate.subs(T, y)).replace(
            sp.Function("b"), lambda y: sp.cos(y))
        exact = e.subs({sp.Symbol("u0", real=True): 1, T: sp.Rational(1, 2)}).doit()
        val = sp.N(exact, 20)
        signed = (exact.is_number and not exact.free_symbols and not exact.has(sp.Integral)
                  and ball_sign(exact) in (-1, 1))
        if val.is_number and (abs(val) > 1e-12 or signed):
            return {"r": text, "b": "cos(t)", "u0": "1", "t": "1/2", "value": float(val)}
    return {}


@witnesses.cached()
def general_n_u_equation() -> bool:
    """u' = -r u + b for every n, at symbolic size: eq:1card for every n (xbar'' = -(1/M) 1^T V x',
    barycentre.general_n_1card) with x' = u 1 + Q z' gives -(1/M) 1^T V 1 u - (1/M) 1^T V Q z', which is
    -r u + b with r = (1/M) 1^T V 1 = (1/M) sum_i mu_i and b = -(1/M) 1^T V Q z' (block algebra alone).

    Paper: eq:linearsol (the equation before it), eq:1card.
    """
    if general_n_1card() is None:  # eq:1card's derivation at symbolic size did not close
        return False
    S = shapes()
    V, one = S["V"], S["1"]
    Q, zd, u = sp.MatrixSymbol("Q", N, N - 1), sp.MatrixSymbol("zdot", N - 1, 1), sp.MatrixSymbol("u", 1, 1)
    Mt = SYMBOLS["M"]
    xdot = one * u + Q * zd
    r, b = one.T * V * one / Mt, -one.T * V * Q * zd / Mt
    return bool(matrix_zero(-one.T * V * xdot / Mt - (-r * u + b), paper_facts(S)))


def _formula_failure(homogeneous: sp.Expr, kernel: sp.Expr, scope: str) -> Decision | None:
    """The judged u(t) against u' = -r u + b and u(0) = u0 (generic r, b): None when both residuals are 0."""
    formula = linearsol_formula(homogeneous, kernel)
    for what, res in (("u' + r u - b", linearsol_residual(formula)), ("u(0) - u0", linearsol_residual(formula, True))):
        if res == 0:
            continue
        wit = _linearsol_witness(res)
        if wit:
            return Decision(False, f"{what} = {tex(res)} is not 0", scope, Strength.FINITE, {"residual": what, **wit})
        return Decision(None, f"sympy cannot simplify {what} = {tex(res)} (only its floating-point samples are 0)", scope, Strength.FINITE)
    return None


def _formula_in_n(homogeneous: sp.Expr, kernel: sp.Expr, scope: str) -> Decision | None:
    """A judged u(t) whose parts use n, for every n: each part against the printed one, which the Leibniz
    computation (free of n) proves (general_n.decide_against_reference: identically equal, or refuted by the
    exact test at an n0 past the roots of the difference's polynomial factors in n). None when both match."""
    n = SYMBOLS["n"]
    printed = Judged(paper_statement("eq:linearsol"))
    reference = {p: printed.printed(p) for p in ("homogeneous", "kernel")}
    if _formula_failure(reference["homogeneous"], reference["kernel"], scope) is not None:
        return Decision(None, "the printed u(t), the reference, did not verify", scope, Strength.FINITE)

    def exact_at(n0: int) -> bool | None:
        at = {n: sp.Integer(n0)}
        d = _formula_failure(homogeneous.xreplace(at), kernel.xreplace(at), scope)
        return True if d is None else d.holds

    for name, judged in (("homogeneous", homogeneous), ("kernel", kernel)):
        d = decide_against_reference(judged, reference[name], n, exact_at=exact_at, finite_scope=scope,
                                     reference_argument="the Leibniz rule with generic r(t), b(t), free of n")
        if d.holds is not True:
            if d.holds is False:
                at = {n: sp.Integer(d.counterexample["n"])}
                found = _formula_failure(homogeneous.xreplace(at), kernel.xreplace(at), scope)
                extra = dict(found.counterexample) if found is not None else {}
                return Decision(False, f"the judged {name}: {d.evidence}", d.scope, d.strength,
                                {**extra, **d.counterexample})
            return Decision(None, f"the judged {name} uses n: {d.evidence}", scope, Strength.FINITE)
    return None


def decide_linearsol(cfg: RunConfig, homogeneous: sp.Expr, kernel: sp.Expr) -> Decision:
    """Is u = homogeneous u(0) + int_0^t kernel b ds the solution of u' = -r u + b for generic r(t), b(t) (u' + r u
    - b = 0 by the Leibniz rule, and the value u(0) at t = 0)?  And is u' = -r u + b what eq:1card gives with
    x' = u 1 + Q z'?  The latter for every n at symbolic size (:func:`general_n_u_equation`), and exactly for
    each n of the n-range as a cross-check.

    Paper: eq:linearsol (and the equation before it).
    """
    formula_scope = "generic r(t), b(t) for the formula (a judged n: for every n, against the printed form)"
    finite_scope = f"{n_scope(cfg)} for u' = -r u + b (symbolic masses, generic mu_i(t)); {formula_scope}"
    bad = [n for n in n_range(cfg) if not zero_with_total_mass(u_equation_residual(n), masses(n))]
    general = general_n_u_equation()
    if general and bad:
        return Decision(None, f"the symbolic-size derivation of u' = -r u + b and the exact test disagree at n = {bad}",
                        finite_scope, Strength.FINITE, {"disagree_at_n": bad})
    if bad:
        return Decision(False, f"the u-equation fails for n = {bad}", finite_scope, Strength.FINITE, {"n": bad[0]})
    scope = (f"symbolic n: eq:1card at symbolic size with x' = u 1 + Q z' gives u' = -r u + b; {formula_scope}; "
             f"and {n_scope(cfg)} exactly" if general else finite_scope)
    uses_n = SYMBOLS["n"] in (homogeneous.free_symbols | kernel.free_symbols)
    failure = (_formula_in_n if uses_n else _formula_failure)(homogeneous, kernel, scope)
    if failure is not None:
        return failure
    return Decision(True, "x' = u 1 + Q z' in eq:1card gives u' = -r u + b exactly"
                    + (" for every n (symbolic size)" if general else f" for {n_scope(cfg)}")
                    + "; the judged u(t) satisfies it (Leibniz rule) and takes the value u(0) at t = 0", scope,
                    Strength.PROOF if general else Strength.FINITE)


def check_linearsol(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:linearsol: u' = -r(t) u + b(t), and its solution u = homogeneous u(0) + int_0^t kernel b(s) ds (printed
    e^{-int_0^t r}, e^{-int_s^t r}).

    Paper: eq:linearsol (and the equation before it).
    """
    s = sp.Symbol("s")
    return judge(judged_or_printed(statement, "eq:linearsol"), ("homogeneous", "kernel"),
                 lambda v: decide_linearsol(cfg, v["homogeneous"], v["kernel"]),
                 latex=lambda v: latex_eq(sp.Symbol("u(t)"), v["homogeneous"] * sp.Symbol("u(0)")
                                          + sp.Integral(v["kernel"] * sp.Function("b")(s), (s, 0, T))),
                 tolerance="none: exact (sympy)", consequences="prop:incomp uses the u equation; it survives.")


def r_bound_counterexample(strict: bool) -> tuple[bool, sp.Expr]:
    """Does r = (1/M) sum mu_i satisfy r > n mu/M (strict) or >= (not strict) for mu_i = mu (allowed by (A4))?"""
    n = 3
    m = masses(n)
    M = sum(m)
    mu = sp.Symbol("mu", positive=True)
    r = sum([mu] * n) / M
    diff = sp.simplify(r - n * mu / M)
    return (diff.is_positive if strict else diff.is_nonnegative), diff


def relation_holds(rel: str, diff: sp.Expr, points: list[dict]) -> tuple[bool | None, dict]:
    """Does ``diff <rel> 0`` hold for every value of its symbols (their assumptions)?  As
    :func:`sign_or_witness`: True, (False, witness) or (None, {})."""
    if rel == "=":
        return zero_or_witness(diff, points)
    sign = 1 if rel in (">", ">=") else -1
    return sign_or_witness(sign * diff, points, strict=rel in (">", "<"))


def decide_r_bound(cfg: RunConfig, rel: str, bound: sp.Expr) -> Decision:
    """Is r = (1/M) sum mu_i <rel> bound(n, mu_hat, M) for every admissible viscous friction?

    Viscous friction satisfies (A4) with constant mu_hat iff every mu_i(t) >= mu_hat: mu_i = mu_hat + d_i,
    d_i >= 0, is every admissible value. Exact, symbolic masses, for each n of the n-range.

    Paper: stmt:r-bound.
    """
    scope = f"{n_scope(cfg)}, symbolic masses m_i and mu_hat, mu_i = mu_hat + d_i with symbolic d_i >= 0"
    undecided = []
    for n in n_range(cfg):
        ok, wit, diff = _r_bound_at(rel, bound, n)
        if ok is False:
            return Decision(False, f"r - bound = {sp.factor(diff)} is not {rel} 0 for n = {n} at "
                            f"{', '.join(f'{a} = {b}' for a, b in wit.items() if a != 'value')} (mu_i = mu_hat + d_i "
                            "satisfies (A4))", scope, Strength.FINITE, {"n": n, **wit})
        if ok is None:
            undecided.append(n)
    if undecided:
        return Decision(None, f"sympy cannot decide r - bound {rel} 0 for n = {undecided}", scope, Strength.FINITE)
    finite = f"r - bound {rel} 0 for every d_i >= 0 (exact, symbolic masses) for {n_scope(cfg)}"
    return _r_bound_every_n(cfg, rel, bound, finite, scope)


def _r_bound_at(rel: str, bound: sp.Expr, n: int) -> tuple[bool | None, dict, sp.Expr]:
    """stmt:r-bound at one n: (decided, witness, r - bound) over symbolic masses and d_i >= 0."""
    nn, mu, M = SYMBOLS["n"], SYMBOLS["mu_hat"], SYMBOLS["M"]
    m = masses(n)
    d = sp.symbols(f"d1:{n + 1}", nonnegative=True)
    total = sum(m)
    diff = sp.together(sum(mu + di for di in d) / total - bound.subs({nn: n, M: total}))
    points = [{**{mi: mv for mi, mv in zip(m, ms)}, **{di: dv for di, dv in zip(d, ds)}, mu: muv}
              for ms in ((1,) * n, tuple(range(1, n + 1)))
              for ds in ((0,) * n, (1,) + (0,) * (n - 1), (10,) * n) for muv in (1, sp.Rational(1, 10))]
    ok, wit = relation_holds(rel, diff, points)
    return ok, wit, diff


def r_infimum() -> sp.Expr:
    """inf r over the admissible friction, for symbolic n: r = (1/M) sum_{i=1}^n (mu_hat + d_i) with
    d_i >= 0, smallest at d = 0, where the sum (a Sum over a symbolic range) is n mu_hat.

    Paper: stmt:r-bound.
    """
    i = sp.Symbol("i", integer=True, positive=True)
    return sp.Sum(SYMBOLS["mu_hat"], (i, 1, SYMBOLS["n"])).doit() / SYMBOLS["M"]


def _r_bound_every_n(cfg: RunConfig, rel: str, bound: sp.Expr, finite: str, scope: str) -> Decision:
    """After the finite loop agreed: r >= inf r = n mu_hat/M (attained at d = 0) for symbolic n, so the
    claim holds for every n when inf r - bound is >= 0 ('>=') or > 0 ('>') for symbolic n; a bound that
    differs from inf r is tested, past the roots of the difference's polynomial factors in n, by the
    exact test at that n (general_n.decide_against_reference). Undecided, the finite verdict stays."""
    from proofs_check.checks.symbolic.general_n import decide_against_reference, negative_beyond
    from proofs_check.checks.symbolic.inequalities import proved_nonnegative, within_factor_budget

    inf_r = r_infimum()
    infimum = f"symbolic n: r = (1/M) sum_(i=1)^n (mu_hat + d_i) >= {tex(inf_r)}, attained at d = 0"
    rewrite = within_factor_budget(inf_r - bound)  # factor expands exp((n-2)...(n-12)) without end
    gap = sp.factor(sp.cancel(inf_r - bound)) if rewrite else inf_r - bound
    argument = f"{infimum}, and inf r - bound = {tex(gap)}"
    if rel in (">=", ">") and (proved_nonnegative(gap) if rel == ">=" else bool(gap.is_positive)):
        record_nonnegative(gap, strict=rel == ">", note="inf r - bound, symbolic n")
        return Decision(True, f"r {rel} bound for every n: {argument} is {'>= 0' if rel == '>=' else '> 0'} "
                        f"(and exactly for {n_scope(cfg)})", f"{infimum}; {n_scope(cfg)} exactly",
                        Strength.PROOF)
    n0 = negative_beyond(gap, SYMBOLS["n"], strict=rel == ">") if rewrite else None  # where inf r falls short
    if n0 is not None:
        ok, wit, diff = _r_bound_at(rel, bound, n0)
        if ok is False:
            return Decision(False, f"inf r - bound = {tex(gap)} changes sign in n: at n = {n0} (past the real roots "
                            f"of its numerator at a sample point), r - bound = {sp.factor(diff)} is not {rel} 0 at "
                            f"{', '.join(f'{a} = {b}' for a, b in wit.items() if a != 'value')} (exact)",
                            f"n = {n0} (exact test), found by the sign of inf r - bound in symbolic n",
                            Strength.FINITE, {"n": n0, **wit})
    general = decide_against_reference(
        bound, inf_r, SYMBOLS["n"], reference_argument=argument, finite_scope=scope,
        exact_at=lambda n0: _r_bound_at(rel, bound, n0)[0])
    if general.holds is False:
        return general
    why = general.evidence if general.holds is None else "the bound equals inf r, which '>' does not reach"
    return Decision(True, f"{finite}; {why}", scope, Strength.FINITE)


def check_r_bound(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:r-bound: r(t) = (1/M) sum mu_i(t) <relation> lower_bound (printed '>' n mu_hat/M); (A4) gives
    mu_i >= mu_hat only, so only '>=' follows.

    Paper: the definition of r(t) before eq:linearsol, and r = tr V / M before prop:incomp.
    """
    r = sp.Symbol("r")
    rels = {">": sp.StrictGreaterThan, ">=": sp.GreaterThan, "<": sp.StrictLessThan, "<=": sp.LessThan, "=": sp.Eq}
    return judge(statement, ("relation", "lower_bound"),
                 lambda v: decide_r_bound(cfg, v["relation"], v["lower_bound"]),
                 latex=lambda v: sp.latex(rels[v["relation"]](r, v["lower_bound"], evaluate=False)),
                 tolerance="none: exact (sympy assumptions on symbolic masses and d_i >= 0)",
                 consequences="nothing downstream needs strictness: eq:linearsol and prop:incomp need only r > 0, "
                              "which follows from r >= n mu/M > 0.")


def general_n_incomp(*, constant: bool = True, periodic: bool = True) -> bool:
    """prop:incomp's averaging for every n, with sums over a symbolic range i = 1..n: over a period,
    int_0^T u' = u(T) - u(0) = 0 and int_0^T b = -(1/M) sum_i mu_i (alpha_i(T) - alpha_i(0)) = 0 (constant mu_i,
    T-periodic alpha_i; the integral of a finite sum is the sum of the integrals), so r int_0^T u = 0 with
    r = (1/M) sum_i mu_i > 0 (n >= 1 positive terms), hence int_0^T u = 0. ``constant`` = False makes mu_i depend
    on t and ``periodic`` = False drops the periodicity (the controls of the tests): the argument then fails.

    Paper: prop:incomp.
    """
    n, M = SYMBOLS["n"], SYMBOLS["M"]
    i = sp.Symbol("i", integer=True, positive=True)
    t, Tp = sp.Symbol("t", real=True), sp.Symbol("T", positive=True)
    u, alpha = sp.Function("u"), sp.Function("alpha")
    mu = sp.IndexedBase("mu", positive=True)
    coefficient = mu[i] if constant else mu[i] * (1 + sp.Function("g")(i, t))
    udot_mean = sp.integrate(sp.diff(u(t), t), (t, 0, Tp))
    b_mean = -sp.Sum(sp.integrate(coefficient * sp.diff(alpha(i, t), t), (t, 0, Tp)), (i, 1, n)) / M
    if periodic:
        udot_mean, b_mean = (e.subs({u(Tp): u(0), alpha(i, Tp): alpha(i, 0)}) for e in (udot_mean, b_mean))
    r = sp.Sum(mu[i], (i, 1, n)) / M
    mean = sp.Symbol("int_u")
    # u' = -r u + b averaged: udot_mean = -r mean + b_mean, so mean = (b_mean - udot_mean)/r when r != 0
    solved = sp.simplify((b_mean - udot_mean).doit())
    r_positive = bool(mu[i].is_positive) and bool((n - 1).is_nonnegative)   # a nonempty sum of positive terms
    return solved == 0 and r_positive and sp.solve(sp.Eq(udot_mean.doit(), -r * mean + b_mean.doit()), mean) == [0]


def check_incomp(cfg: RunConfig) -> Verdict:
    """prop:incomp: for constant V the relative-periodic barycentre velocity has zero mean.

    Averaging u' = -r u - (1/M) sum mu_i alpha_i' over a period: int u' = 0 and int alpha_i' = 0
    (u, alpha = Q z T-periodic), so r int u = 0 and r > 0.

    Paper: prop:incomp.
    """
    n = 3
    m = masses(n)
    M = sum(m)
    mu = sp.symbols("mu1:4", positive=True)
    Tp = sp.Symbol("T", positive=True)
    u = sp.Function("u")
    alpha = [sp.Function(f"alpha{i + 1}") for i in range(n)]
    r = sum(mu) / M
    # integrate the u equation over [0, T] (linear in u, alpha): int u' = u(T) - u(0), int alpha' likewise
    lhs = sp.integrate(sp.diff(u(T), T), (T, 0, Tp))
    rhs = -r * sp.Integral(u(T), (T, 0, Tp)) - sum(mu[i] * sp.integrate(sp.diff(alpha[i](T), T), (T, 0, Tp))
                                                  for i in range(n)) / M
    periodic = {u(Tp): u(0), **{a(Tp): a(0) for a in alpha}}
    eq = sp.expand((lhs - rhs).subs(periodic))
    mean = sp.solve(eq, sp.Integral(u(T), (T, 0, Tp)))
    # with time-dependent mu_i the term int mu_i(t) alpha_i' does not vanish in general: ex:linear is competent
    ok = mean == [0] and r.is_positive
    if ok:  # the averaged equation is r int_0^T u = 0 (after the periodicity), and r > 0, so int_0^T u = 0
        mean_u = sp.Integral(u(T), (T, 0, Tp))
        record_equal((lhs - rhs).subs(periodic), r * mean_u, note="the averaged u-equation at n = 3: r int_0^T u")
        record_nonnegative(r, strict=True, note="r = sum mu_i / M > 0")
    general = general_n_incomp()
    if general and not ok:
        return Verdict(Status.UNDETERMINED, "n = 3 and symbolic n", "the averaging for symbolic n and at n = 3 disagree",
                       strength=Strength.FINITE)
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=("symbolic n: the averaged u-equation with sums over i = 1..n (constant mu_i, T-periodic u, alpha_i, "
               "r = sum mu_i/M > 0); and n = 3 exactly" if general else
               "n = 3, symbolic masses and constant mu_i, generic T-periodic u, alpha_i"),
        evidence=f"averaged eq:1card: r int_0^T u = 0 with r = sum mu_i/M > 0, so int_0^T u = {tex(mean[0])}" if ok
        else f"averaging gave {eq}",
        printed=latex_eq(sp.Integral(sp.Symbol(r"\dot{\bar x}^*"), (T, 0, Tp)), 0),
        consequences="the asymptotic incompetence for constant V; contrasts with ex:linear (stmt:ex-linear-competent).",
        strength=Strength.PROOF if general and ok else Strength.FINITE,
    )
