"""Symbolic checks of Section 6 (sec:viscous): the linear system, the barycentre, Example ex:linear.

Paper: eq:linear, eq:linear_homogeneous, eq:1card, eq:baric_decomp, eq:linearsol, stmt:r-bound,
prop:incomp, ex:linear, eq:example.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    SYMBOLIC_ASH_MAX_N,
    at_component,
    friction_functions,
    functions_of_t,
    is_zero,
    judged_or_printed,
    latex_eq,
    masses,
    n_range,
    n_scope,
    notation,
    ones,
    paper_A,
    paper_l,
    residual_decision,
    residual_or_witness,
    stiffness_for,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.model import sign_or_witness, zero_or_witness
from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


def viscous_coefficients(n: int) -> sp.Matrix:
    """mu_1, ..., mu_n: the values mu_i(t) at the current time (the identities here hold pointwise in t,
    so plain symbols stand for generic time-dependent coefficients) (eq:viscous)."""
    return sp.Matrix(sp.symbols(f"mu1:{n + 1}", real=True))


# ---------------------------------------------------------------------- eq:linear
def linear_residual(n: int, Ash: sp.Matrix) -> sp.Matrix:
    """A~(t) eta + B~(t) minus the right-hand side of eq:reduced with F = V(t) v; zero iff eq:linear holds."""
    P = projection_matrix(n)
    m = masses(n)
    Minv = sp.diag(*[1 / mi for mi in m])
    Vm = sp.diag(*viscous_coefficients(n))
    L = functions_of_t("L", n - 1)
    z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    At = sp.BlockMatrix([[sp.zeros(n - 1, n - 1), P], [-Minv * P.T * Ash, -Minv * Vm]]).as_explicit()
    Bt = sp.Matrix.vstack(sp.zeros(n - 1, 1), Minv * paper_l(Ash, L))
    eta = sp.Matrix.vstack(z, v)
    reduced = sp.Matrix.vstack(P * v, Minv * (-Vm * v - P.T * Ash * z + paper_l(Ash, L)))
    return sp.expand(At * eta + Bt - reduced)


def decide_linear(cfg: RunConfig, values) -> Decision:
    """Is A~(t) eta + B~(t), with the judged blocks (row i), the right-hand side of eq:reduced for viscous
    friction F = V(t) v?  Exact for each n of the n-range (symbolic masses, mu_i, generic L_i(t)).

    Paper: eq:linear.
    """
    rng = random.Random(cfg.seed)
    scope = (f"{n_scope(cfg)}, symbolic masses, generic mu_i(t), L_i(t); general symmetric A_sh for n <= "
             f"{SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above")
    for n in n_range(cfg):
        Ash = stiffness_for(n, rng)
        P = projection_matrix(n)
        m = masses(n)
        mu = viscous_coefficients(n)
        L = functions_of_t("L", n - 1)
        z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
        v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
        l, PtAz = paper_l(Ash, L), P.T * Ash * z
        reduced_v = sp.diag(*[1 / mi for mi in m]) * (-sp.diag(*mu) * v - PtAz + l)
        for i in range(n):
            row = sum(at_component(values[p], i, m_i=m, mu_i=mu, v_i=v, ell_i=l, PtAz_i=PtAz)
                      for p in ("shape_block", "friction_block", "forcing"))
            d = residual_decision(sp.expand((row - reduced_v[i]) * m[i]), scope=scope, strength=Strength.FINITE,
                                  failed=f"n = {n}, row {i + 1} of the velocity block: {tex(row)}, but eq:reduced "
                                  f"gives {tex(reduced_v[i])}", where={"n": n, "row": i + 1})
            if d is not None:
                return d
        for i in range(n - 1):
            judged = at_component(values["shape_rate"], i, v_i=v, v_next=v)
            d = residual_decision(sp.expand(judged - (P * v)[i]), scope=scope, strength=Strength.FINITE,
                                  failed=f"n = {n}, row {i + 1} of the shape block: {tex(judged)}, but P v gives "
                                  f"{tex((P * v)[i])}", where={"n": n, "row": i + 1})
            if d is not None:
                return d
    return Decision(True, "A~ eta + B~ equals eq:reduced's right-hand side exactly, row by row", scope, Strength.FINITE)


def check_linear(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:linear: the judged blocks of A~(t), B~(t) (row i: -P^T A_sh z/m_i, -mu_i v_i/m_i, l_i/m_i; v_{i+1} - v_i)
    reproduce eq:reduced for viscous friction.

    Paper: eq:linear.
    """
    return judge(judged_or_printed(statement, "eq:linear"), ("shape_block", "friction_block", "forcing", "shape_rate"),
                 lambda v: decide_linear(cfg, v),
                 latex=lambda v: latex_eq(sp.Symbol(r"\dot v_i"), v["shape_block"] + v["friction_block"] + v["forcing"])
                 + r",\ " + latex_eq(sp.Symbol(r"\dot z_i"), v["shape_rate"]),
                 tolerance="none: exact (sympy)",
                 consequences="eq:linear_homogeneous and th:attractor_viscous's proof use it; they survive.")


def liouville_trace(n: int) -> sp.Expr:
    """tr A~(t) for eq:linear_homogeneous: -sum mu_i / m_i (the shape block is zero)."""
    P = projection_matrix(n)
    m = masses(n)
    Minv = sp.diag(*[1 / mi for mi in m])
    Vm = sp.diag(*viscous_coefficients(n))
    At = sp.BlockMatrix([[sp.zeros(n - 1, n - 1), P], [-Minv * P.T * symmetric_symbols(n - 1), -Minv * Vm]])
    return sp.expand(At.as_explicit().trace())


def check_liouville(cfg: RunConfig) -> Verdict:
    """Liouville: det Phi(T) = exp(int_0^T tr A~) = exp(-int_0^T sum mu_i/m_i); e^{-4} for ex:linear.

    Paper: eq:linear_homogeneous (a consequence used to cross-check the numerical monodromy).
    """
    bad = []
    for n in n_range(cfg):
        mu = viscous_coefficients(n)
        m = masses(n)
        if not is_zero(liouville_trace(n) + sum(mu[i] / m[i] for i in range(n))):
            bad.append(n)
    model = ex_linear()
    mus = [law.viscous_coefficient() for law in model.friction]
    tr = -sum(mu_i / m_i for mu_i, m_i in zip(mus, model.masses))
    det = sp.exp(sp.integrate(tr, (T, 0, model.period)))
    ok = not bad and det == sp.exp(-4)
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"{n_scope(cfg)} (trace, symbolic masses, generic mu_i(t)); ex:linear exactly",
        evidence=f"tr A~ = -sum mu_i/m_i; for ex:linear det Phi(1) = {det}" if ok else f"trace fails for n = {bad}, det {det}",
        printed=latex_eq(sp.Symbol(r"\det\Phi(T)"), sp.exp(sp.Integral(sp.Symbol(r"\operatorname{tr}\widetilde A"), (T, 0, sp.Symbol("T"))))),
        consequences="the numeric monodromy of ex:linear must have determinant e^{-4}.",
        details={"ex_linear_det": str(det)},
    )


# ---------------------------------------------------------------------- eq:1card, eq:baric_decomp
#: the total mass as its own symbol: identities are multiplied by M and M = sum m_i is substituted
#: afterwards, which keeps everything polynomial (expanding 1/(m_1 + ... + m_12) is slow)
MTOT = sp.Symbol("M", positive=True)


def zero_with_total_mass(expr: sp.Basic, m: tuple) -> bool:
    """Exact zero test of an expression whose denominators are powers of M (the symbol MTOT)."""
    if isinstance(expr, sp.MatrixBase):
        return all(zero_with_total_mass(e, m) for e in expr)
    return sp.expand(sp.expand(expr * MTOT ** 2).subs(MTOT, sum(m))) == 0


def Q_matrix(m: tuple, M: sp.Expr = MTOT) -> sp.Matrix:
    """Q with alpha = Q z (eq:baric_decomp): Q_ih = [h < i] - (1/M) sum_{j > h} m_j (1-based i, h)."""
    n = len(m)
    return sp.Matrix(n, n - 1, lambda i, h: (1 if h < i else 0) - sum(m[h + 1:]) / M)


def baric_decomp_holds(n: int, Q_fn: Callable[[tuple], sp.Matrix] = Q_matrix, summand: sp.Expr | None = None) -> bool:
    """alpha_i = x_i - xbar = sum_j summand (printed m_j (x_i - x_j)/M) = (Q P x)_i, and Q P = I - 1 m^T / M."""
    return not baric_decomp_failure(n, Q_fn, summand)


def baric_decomp_failure(n: int, Q_fn: Callable[[tuple], sp.Matrix] = Q_matrix, summand: sp.Expr | None = None) -> dict:
    """Where eq:baric_decomp fails for this n ({} when it holds): the summand identity or the Q of alpha = Q z."""
    m = masses(n)
    M = MTOT
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    summand = SUMMAND_BARIC if summand is None else summand
    xbar = sum(mi * xi for mi, xi in zip(m, x)) / M
    alpha = x - xbar * ones(n)
    mj, xi_, xj = SYMBOLS["m_j"], SYMBOLS["x_i"], SYMBOLS["x_j"]
    judged = sp.Matrix([sum(summand.xreplace({mj: m[j], xi_: x[i], xj: x[j]}) for j in range(n)) for i in range(n)])
    for i in range(n):
        if not zero_with_total_mass(alpha[i] - judged[i], m):
            res = sp.expand(sp.expand((alpha[i] - judged[i]) * MTOT ** 2).subs(MTOT, sum(m)))
            ok, wit = residual_or_witness(res)
            if ok is None:
                return {"n": n, "i": i + 1, "undecided": True}
            if not ok:
                return {"n": n, "i": i + 1, **wit}
    Q = Q_fn(m)
    QP = Q * projection_matrix(n)
    if not (zero_with_total_mass(alpha - QP * x, m) and zero_with_total_mass(QP - (sp.eye(n) - ones(n) * sp.Matrix([m]) / M), m)):
        return {"n": n, "Q": "alpha != Q z"}
    return {}


#: eq:baric_decomp's summand as the registry prints it (the default of the helpers above)
SUMMAND_BARIC = Judged(paper_statement("eq:baric_decomp")).value("summand")


def general_n_summand(summand: sp.Expr) -> bool:
    """Is sum_{j=1}^n summand = x_i - xbar for symbolic n?  A summand polynomial in m_j, x_i, x_j sums, term by term,
    to x_i^b S_(a,c) with the power sums S_(a,c) = sum_j m_j^a x_j^c (S_(1,0) = M, S_(0,0) = n), and x_i - xbar =
    x_i - S_(1,1)/M; the identity is then one of polynomials. False when the summand is not of that form."""
    mj, xi, xj = SYMBOLS["m_j"], SYMBOLS["x_i"], SYMBOLS["x_j"]
    try:
        poly = sp.Poly(sp.expand(summand), mj, xi, xj)
    except sp.PolynomialError:
        return False
    nn = sp.Symbol("n", integer=True, positive=True)

    def power_sum(a: int, c: int) -> sp.Expr:
        return {(1, 0): MTOT, (0, 0): nn}.get((a, c), sp.Symbol(f"S_{a}_{c}"))
    total = sum(coef * xi ** b * power_sum(a, c) for (a, b, c), coef in poly.terms())
    return sp.expand(total - (xi - power_sum(1, 1) / MTOT)) == 0


def decide_baric_decomp(cfg: RunConfig, summand: sp.Expr) -> Decision:
    """Is x_i - xbar = sum_j summand for every i (symbolic masses, each n of the n-range), and alpha = Q z with
    the constant Q_ih = [h < i] - (1/M) sum_{j > h} m_j (for general n: telescoping tail sums)?

    Paper: eq:baric_decomp.
    """
    # general n: (Q P)_ij = Q_{i,j-1} - Q_{i,j} = ([j-1 < i] - [j < i]) - (S_{j-1} - S_j)/M with the tail
    # sums S_h = sum_{r > h} m_r = C(n) - C(h), C the cumulative mass (C(h) - C(h-1) = m_h); the
    # indicator difference is delta_ij for integers; the tail difference telescopes to m_j
    j = sp.Symbol("j", integer=True, positive=True)
    nn = sp.Symbol("n", integer=True, positive=True)
    C = sp.Function("C")
    tail = lambda h: C(nn) - C(h)
    general = sp.expand((tail(j - 1) - tail(j)) - (C(j) - C(j - 1))) == 0
    scope = (f"general n (the judged summand by power sums; Q's entry (Q P)_ij by telescoping tail sums, symbolic n, "
             f"j) and {n_scope(cfg)} with symbolic masses")
    for n in n_range(cfg):
        bad = baric_decomp_failure(n, summand=summand)
        if bad.get("undecided"):
            return Decision(None, f"n = {n}: sympy cannot simplify x_i - xbar - sum_j {tex(summand)} (numerically 0)",
                            scope, Strength.FINITE)
        if bad:
            return Decision(False, f"n = {n}: x_i - xbar is not sum_j {tex(summand)}", scope, Strength.FINITE, bad)
    if not general:
        return Decision(False, "the telescoping of Q's tail sums failed", scope, Strength.PROOF, {"Q": "general n"})
    if not general_n_summand(summand):
        return Decision(True, f"x_i - xbar = sum_j {tex(summand)} exactly for each n (no power-sum form for general n); "
                        "Q_ih = [h < i] - (1/M) sum_(j>h) m_j gives alpha = Q z and Q P = I - 1 m^T/M",
                        f"{n_scope(cfg)} with symbolic masses for the summand; general n for Q", Strength.FINITE)
    return Decision(True, f"x_i - xbar = sum_j {tex(summand)} exactly; Q_ih = [h < i] - (1/M) sum_(j>h) m_j gives "
                    "alpha = Q z and Q P = I - 1 m^T/M", scope, Strength.PROOF)


def check_baric_decomp(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:baric_decomp: alpha_i = sum_j summand (printed (1/M) m_j (x_i - x_j)) = (Q z)_i with an explicit constant Q.

    Paper: eq:baric_decomp.
    """
    st = judged_or_printed(statement, "eq:baric_decomp")
    return judge(st, ("summand",), lambda v: decide_baric_decomp(cfg, v["summand"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\alpha_i"), sp.Sum(v["summand"], (sp.Symbol("j"), 1, sp.Symbol("n")))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:1card_bis, eq:linearsol (b(t)) and prop:incomp use alpha = Q z; they survive.")


def one_card_residual(n: int, Ash: sp.Matrix) -> sp.Expr:
    """M xbar'' + sum F_i(t, x_i') for x'' from eq:2n_system: zero iff eq:1card (general friction)."""
    m = masses(n)
    Minv = sp.diag(*[1 / mi for mi in m])
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    F = friction_functions(v)
    xdd = Minv * (-F - paper_A(Ash) * x + paper_l(Ash, L))
    return sp.expand(sum(m[i] * xdd[i] for i in range(n)) + sum(F))


def decide_1card(cfg: RunConfig, summand: sp.Expr) -> Decision:
    """Is xbar'' = sum_i summand (printed -mu_i v_i/M) along eq:2n_system with viscous friction F_i = mu_i v_i?
    Exact for each n of the n-range (symbolic masses, mu_i, general A_sh, generic L_i(t)).

    Paper: eq:1card.
    """
    rng = random.Random(cfg.seed)
    scope = (f"{n_scope(cfg)} with F_i = mu_i(t) v_i (eq:viscous), symbolic masses; the internal forces cancel since "
             "1^T A = (P 1)^T A_sh P and P 1 = 0, computed for each n (no symbolic-n form of P)")
    mu_s, v_s, M = SYMBOLS["mu_i"], SYMBOLS["v_i"], SYMBOLS["M"]
    for n in n_range(cfg):
        Ash = stiffness_for(n, rng)
        m = masses(n)
        mu = viscous_coefficients(n)
        x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
        v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
        L = functions_of_t("L", n - 1)
        xdd = sp.diag(*[1 / mi for mi in m]) * (-sp.diag(*mu) * v - paper_A(Ash) * x + paper_l(Ash, L))
        judged = sum(summand.xreplace({mu_s: mu[i], v_s: v[i]}) for i in range(n))
        res = sp.expand(sum(m[i] * xdd[i] for i in range(n)) - M * judged)   # M (xbar'' - judged)
        d = residual_decision(sp.expand(sp.expand(res * M).subs(M, sum(m))), scope=scope, strength=Strength.FINITE,
                              failed=f"n = {n}: M xbar'' = -sum_i mu_i v_i, but M sum_i {tex(summand)} differs",
                              where={"n": n})
        if d is not None:
            return d
    return Decision(True, f"sum_i m_i x_i'' = -sum_i mu_i x_i' exactly, so xbar'' = sum_i {tex(summand)}", scope,
                    Strength.FINITE)


def check_1card(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:1card: xbar'' = sum_i summand (printed -(1/M) mu_i x_i'): internal forces cancel.

    Paper: eq:1card.
    """
    st = judged_or_printed(statement, "eq:1card")
    return judge(st, ("summand",), lambda v: decide_1card(cfg, v["summand"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\ddot{\bar x}"), sp.Sum(v["summand"], (sp.Symbol("i"), 1, sp.Symbol("n")))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:linearsol, prop:incomp and eq:1card_bis use it; they survive.")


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


def _linearsol_witness(residual: sp.Expr) -> dict:
    """The residual for r(t) = 1 + t/2, b(t) = cos t, u0 = 1 at t = 1/2, where it is clearly nonzero ({} if not)."""
    e = residual.replace(sp.Function("r"), lambda y: 1 + y / 2).replace(sp.Function("b"), lambda y: sp.cos(y))
    val = sp.N(e.subs({sp.Symbol("u0", real=True): 1, T: sp.Rational(1, 2)}).doit(), 20)
    if val.is_number and abs(val) > 1e-12:
        return {"r": "1 + t/2", "b": "cos(t)", "u0": "1", "t": "1/2", "value": float(val)}
    return {}


def decide_linearsol(cfg: RunConfig, homogeneous: sp.Expr, kernel: sp.Expr) -> Decision:
    """Is u = homogeneous u(0) + int_0^t kernel b ds the solution of u' = -r u + b for generic r(t), b(t) (u' + r u
    - b = 0 by the Leibniz rule, and the value u(0) at t = 0)?  And is u' = -r u + b what eq:1card gives with
    x' = u 1 + Q z' (each n of the n-range)?

    Paper: eq:linearsol (and the equation before it).
    """
    scope = f"{n_scope(cfg)} for u' = -r u + b (symbolic masses, generic mu_i(t)); generic r(t), b(t) for the formula"
    bad = [n for n in n_range(cfg) if not zero_with_total_mass(u_equation_residual(n), masses(n))]
    if bad:
        return Decision(False, f"the u-equation fails for n = {bad}", scope, Strength.FINITE, {"n": bad[0]})
    formula = linearsol_formula(homogeneous, kernel)
    for what, res in (("u' + r u - b", linearsol_residual(formula)), ("u(0) - u0", linearsol_residual(formula, True))):
        if res == 0:
            continue
        wit = _linearsol_witness(res)
        if wit:
            return Decision(False, f"{what} = {tex(res)} is not 0", scope, Strength.FINITE, {"residual": what, **wit})
        return Decision(None, f"sympy cannot simplify {what} = {tex(res)} (numerically 0)", scope, Strength.FINITE)
    return Decision(True, "x' = u 1 + Q z' in eq:1card gives u' = -r u + b exactly; the judged u(t) satisfies it "
                    "(Leibniz rule) and takes the value u(0) at t = 0", scope, Strength.FINITE)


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
    nn, mu, M = SYMBOLS["n"], SYMBOLS["mu_hat"], SYMBOLS["M"]
    scope = f"{n_scope(cfg)}, symbolic masses m_i and mu_hat, mu_i = mu_hat + d_i with symbolic d_i >= 0"
    undecided = []
    for n in n_range(cfg):
        m = masses(n)
        d = sp.symbols(f"d1:{n + 1}", nonnegative=True)
        total = sum(m)
        diff = sp.together(sum(mu + di for di in d) / total - bound.subs({nn: n, M: total}))
        points = [{**{mi: mv for mi, mv in zip(m, ms)}, **{di: dv for di, dv in zip(d, ds)}, mu: muv}
                  for ms in ((1,) * n, tuple(range(1, n + 1)))
                  for ds in ((0,) * n, (1,) + (0,) * (n - 1), (10,) * n) for muv in (1, sp.Rational(1, 10))]
        ok, wit = relation_holds(rel, diff, points)
        if ok is False:
            return Decision(False, f"r - bound = {sp.factor(diff)} is not {rel} 0 for n = {n} at "
                            f"{', '.join(f'{a} = {b}' for a, b in wit.items() if a != 'value')} (mu_i = mu_hat + d_i "
                            "satisfies (A4))", scope, Strength.FINITE, {"n": n, **wit})
        if ok is None:
            undecided.append(n)
    if undecided:
        return Decision(None, f"sympy cannot decide r - bound {rel} 0 for n = {undecided}", scope, Strength.FINITE)
    return Decision(True, f"r - bound {rel} 0 for every d_i >= 0 (exact, symbolic masses)", scope, Strength.FINITE)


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
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="n = 3, symbolic masses and constant mu_i, generic T-periodic u, alpha_i (same argument for every n)",
        evidence=f"averaged eq:1card: r int_0^T u = 0 with r = sum mu_i/M > 0, so int_0^T u = {tex(mean[0])}" if ok
        else f"averaging gave {eq}",
        printed=latex_eq(sp.Integral(sp.Symbol(r"\dot{\bar x}^*"), (T, 0, Tp)), 0),
        consequences="the asymptotic incompetence for constant V; contrasts with ex:linear (stmt:ex-linear-competent).",
    )


# ---------------------------------------------------------------------- ex:linear
#: the state symbols of a two-block system written as x'' = rhs(t, X, D) (X positions, D velocities): the
#: statement symbols x1, x2, v1, v2 of eq:example's parts
STATE = tuple(SYMBOLS[x] for x in ("x1", "x2", "v1", "v2"))

#: eq:example's parts per equation: (friction, elastic, forcing)
EXAMPLE_PARTS = (("friction_1", "elastic_1", "forcing_1"), ("friction_2", "elastic_2", "forcing_2"))


def _display(expr: sp.Expr) -> sp.Expr:
    """The system as printed (the state symbols already print as x_1, dot x_1)."""
    return expr


def example_derived() -> tuple[sp.Expr, sp.Expr]:
    """x'' = -V x' - (A x - l) from eqcrawl with ex:linear's data (n = 2, m = 1, A_sh = 1, L_1 = 5 cos 2 pi t),
    in the state symbols."""
    model = ex_linear()
    X1, X2, D1, D2 = STATE
    mus = [law.viscous_coefficient() for law in model.friction]
    rhs = -sp.diag(*mus) * sp.Matrix([D1, D2]) - (model.elasticity_matrix() * sp.Matrix([X1, X2]) - model.load())
    return sp.expand(rhs[0]), sp.expand(rhs[1])


def example_terms(system: tuple[sp.Expr, sp.Expr]) -> tuple[tuple[sp.Expr, sp.Expr, sp.Expr], ...]:
    """Each equation of a system linear in the state split into (friction: the terms in x', elastic: the terms
    in x, forcing: the rest)."""
    X1, X2, D1, D2 = STATE
    out = []
    for e in system:
        e = sp.expand(e)
        fric = sp.expand(D1 * e.coeff(D1) + D2 * e.coeff(D2))
        elas = sp.expand(X1 * e.coeff(X1) + X2 * e.coeff(X2))
        out.append((fric, elas, sp.expand(e - fric - elas)))
    return tuple(out)


def example_forcing(system: tuple[sp.Expr, sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    """The forcing terms of a system in the state symbols: its value at x = x' = 0."""
    zero = {x: 0 for x in STATE}
    return tuple(sp.expand(e.xreplace(zero)) for e in system)


def example_system(values) -> tuple[sp.Expr, sp.Expr]:
    """eq:example as the judged parts give it: x_i'' = friction_i + elastic_i + forcing_i (a term that is not a
    part of the statement is eqcrawl's with the data)."""
    derived = example_terms(example_derived())
    return tuple(sp.expand(sum(values.get(p, d) for p, d in zip(parts, terms)))
                 for parts, terms in zip(EXAMPLE_PARTS, derived))


def example_printed() -> tuple[sp.Expr, sp.Expr]:
    """eq:example as printed, in the state symbols: the registry's printed parts."""
    st = Judged(paper_statement("eq:example"))
    return example_system({p.name: st.value(p.name) for p in st.statement.parts})


def maps_solutions(system: tuple[sp.Expr, sp.Expr], target: tuple[sp.Expr, sp.Expr],
                   S: sp.Matrix, shift: sp.Expr) -> bool:
    """True when y(t) = S x(t + shift) solves ``target`` whenever x solves ``system``.

    With X, D the state of x at tau = t + shift: y = S X, y' = S D and y'' = S x''(tau) = S system(tau);
    this must equal target(t, S X, S D) identically in t, X, D.
    """
    X = sp.Matrix(STATE[:2])
    D = sp.Matrix(STATE[2:])
    y, yd = S * X, S * D
    ydd = S * sp.Matrix([e.subs(T, T + shift) for e in system])
    on_y = dict(zip(STATE, list(y) + list(yd)))
    tgt = sp.Matrix([e.xreplace(on_y) for e in target])
    return is_zero(sp.expand_trig(sp.expand(ydd - tgt)))


def decide_example(values) -> Decision:
    """Are the judged terms (friction, elastic, forcing of each equation) those of eqcrawl with ex:linear's data?
    Exact, from the model ex_linear().

    Paper: eq:example.
    """
    der = example_derived()
    target = example_terms(der)
    scope = "exact, from the model ex_linear() (m = 1, A_sh = 1, mu = 2 +- sin 2 pi t, L_1 = 5 cos 2 pi t)"
    t = SYMBOLS["t"]
    points = [{t: tv, **dict(zip(STATE, (1, 2, 3, -1)))} for tv in (sp.Rational(1, 8), sp.Rational(1, 3), sp.Rational(7, 10))]
    for i, (parts, terms) in enumerate(zip(EXAMPLE_PARTS, target), start=1):
        for name, f0 in zip(parts, terms):
            if name not in values:          # a term the statement does not state as a part is not judged
                continue
            f = values[name]
            ok, wit = zero_or_witness(sp.expand(f - f0), points)
            kind = name.split("_")[0]
            if ok is False:
                maps = ""
                if kind == "forcing":
                    # y(t) = -(x2, x1)(t + 1/2) maps solutions of the data system onto those of the judged one?
                    relates = maps_solutions(der, example_system(values), -sp.Matrix([[0, 1], [1, 0]]), sp.Rational(1, 2))
                    maps = ("; y(t) = -(x2, x1)(t + 1/2) maps solutions of the data system to solutions of the judged "
                            "one, so the slip flips only the sign of the mean velocity" if relates else "; y(t) = -(x2, "
                            "x1)(t + 1/2) does not map solutions of the data system to solutions of the judged one")
                return Decision(False, f"equation {i}: {kind} term {tex(f)}, but eqcrawl with the data gives {tex(f0)}"
                                f"{maps}", scope, Strength.PROOF, {"equation": i, "term": kind, **wit})
            if ok is None:
                return Decision(None, f"sympy cannot simplify the {kind} term of equation {i}, {f} - ({f0}) "
                                "(numerically 0)", scope, Strength.PROOF)
    kinds = sorted({name.split("_")[0] for name in values})
    return Decision(True, f"the judged {', '.join(kinds)} terms are eqcrawl's with ex:linear's data (forcing "
                    f"{tex(target[0][2])}, {tex(target[1][2])})", scope, Strength.PROOF)


def check_example(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:example's friction, elastic and forcing terms vs eqcrawl with ex:linear's data; the misprinted forcing
    sign only flips the mean velocity.

    Paper: eq:example (ex:linear).
    """
    x1dd, x2dd = sp.Symbol(r"\ddot x_1"), sp.Symbol(r"\ddot x_2")
    st = judged_or_printed(statement, "eq:example")
    names = tuple(p.name for p in st.statement.parts)

    def latex(v) -> str:
        sys_ = example_system(v)
        return latex_eq(x1dd, _display(sys_[0])) + r",\ " + latex_eq(x2dd, _display(sys_[1]))
    return judge(st, names, decide_example, latex=latex, tolerance="none: exact (sympy)",
                 consequences=("fig:linear was presumably simulated from one of the two forms; the sign of the limit "
                               "mean velocity in stmt:ex-linear-competent depends on which; its modulus and competence "
                               "do not."))


def check_ex_linear_half_period(cfg: RunConfig) -> Verdict:
    """stmt:ex-linear-half-period: (x1, x2)(t) -> (x2, x1)(t + 1/2) maps solutions of eq:example (data form)
    to solutions, so the barycentre velocity of the unique cycle is 1/2-periodic.

    Paper: stmt:ex-linear-half-period (ex:linear, fig:linear's zoom).
    """
    der = example_derived()
    half = sp.Rational(1, 2)
    swap = sp.Matrix([[0, 1], [1, 0]])
    holds = maps_solutions(der, der, swap, half)
    holds_printed = maps_solutions(example_printed(), example_printed(), swap, half)
    # the swap without the time shift is not a symmetry (it would also need mu1 <-> mu2 and L -> -L)
    no_shift = maps_solutions(der, der, swap, sp.Integer(0))
    ok = holds and holds_printed and not no_shift
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="exact, ex:linear's system in the data form and in the printed form",
        evidence=("y = (x2, x1)(t + 1/2) solves the system whenever x does (both forms); without the half-period "
                  "shift it does not. By uniqueness of the limit cycle (th:attractor_viscous) the cycle is mapped to "
                  "itself: v*(t + 1/2) = (v2*, v1*)(t), so u* = (v1* + v2*)/2 is 1/2-periodic and z*(t + 1/2) = -z*(t)")
        if ok else f"data form {holds}, printed form {holds_printed}, unshifted swap {no_shift}",
        printed=r"(y_1, y_2)(t) = (x_2, x_1)\left(t + \tfrac{1}{2}\right)",
        consequences="explains fig:linear's 1/2-periodic barycentre velocity.",
    )


def _printed_linear() -> str:
    """eq:linear's A~(t), B~(t) rendered from matrix symbols."""
    N = notation()
    n, Mi = N["n"], N["M"].I
    At = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, n - 1), N["P"]], [-Mi * N["P"].T * N["Ash"], -Mi * N["V"]]])
    Bt = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, 1)], [Mi * N["l"]]])
    return (latex_eq(sp.MatrixSymbol(r"\widetilde A", 2 * n - 1, 2 * n - 1), At) + r",\ "
            + latex_eq(sp.MatrixSymbol(r"\widetilde B", 2 * n - 1, 1), Bt))
