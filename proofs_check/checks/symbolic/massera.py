"""Symbolic checks of Section 4 (sec:massera): the Lyapunov function E and the contraction proof.

Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb, stmt:psi-bound, eq:conv_integral, eq:F_estimate, eq:integral_est,
cor:contrazione_lip, cor:Massera_loc.
"""

from __future__ import annotations

import random
import re

import sympy as sp

from proofs_check.checks.symbolic.algebra import (
    friction_functions,
    functions_of_t,
    is_zero,
    latex_eq,
    masses,
    n_range,
    n_scope,
    notation,
    paper_l,
    spd_integer_matrix,
    stiffness_for,
)
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.model import zero_or_witness
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T

#: largest n with a fully symbolic symmetric A_sh in these checks (beyond, a seeded SPD integer A_sh;
#: the identities are linear in A_sh, so the symbolic range already covers the structure)
SYMBOLIC_ASH_MAX_N = 7


#: eq:dotE (the chain rule on generic functions of t) is checked up to this n: it is the same
#: product rule for every n, and undefined-function derivatives make sympy slow
CHAIN_RULE_MAX_N = 4


def two_solutions(n: int, Ash: sp.Matrix) -> dict:
    """Two states (z, v), (zeta, w) as plain symbols and the flow of eq:reduced on them.

    The symbols stand for the values at time t; v' and w' are eq:reduced's right-hand sides, z' = P v
    and zeta' = P w. Time derivatives of quadratic forms are taken by the chain rule, itself checked on
    generic functions of t by ``dotE_chain_rule_residual``.
    """
    P = projection_matrix(n)
    m = masses(n)
    Minv = sp.diag(*[1 / mi for mi in m])
    z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
    zeta = sp.Matrix(sp.symbols(f"zeta1:{n}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    w = sp.Matrix(sp.symbols(f"w1:{n + 1}", real=True))
    L = functions_of_t("L", n - 1)
    l = paper_l(Ash, L)
    Fv, Fw = friction_functions(v), friction_functions(w)
    vdot = Minv * (-Fv - P.T * Ash * z + l)
    wdot = Minv * (-Fw - P.T * Ash * zeta + l)
    return dict(P=P, m=m, M=sp.diag(*m), z=z, zeta=zeta, v=v, w=w, Fv=Fv, Fw=Fw, Ash=Ash, l=l,
                vdot=vdot, wdot=wdot)


def dotE_residual(n: int, Ash: sp.Matrix, dissipation_sign: int = -1) -> sp.Matrix:
    """E' along two solutions minus (dissipation_sign) <F(v) - F(w), v - w>, as the vector R with
    residual = <v - w, R>; R = 0 iff eq:dotEb's identity holds (for every v - w).

    E = 1/2||v-w||_M^2 + 1/2||z-zeta||_{A_sh}^2 (eq:defE, square-root norms). By the chain rule
    (eq:dotE, verified on generic functions by dotE_chain_rule_residual) E' = <M(v'-w'), v-w> +
    <A_sh(z-zeta), P(v-w)> = <v-w, M(v'-w') + P^T A_sh (z-zeta)>, with v', w' from eq:reduced.
    Working with R avoids expanding the products with v - w.
    """
    s = two_solutions(n, Ash)
    dz = s["z"] - s["zeta"]
    R = s["M"] * (s["vdot"] - s["wdot"]) + s["P"].T * Ash * dz - dissipation_sign * (s["Fv"] - s["Fw"])
    return sp.expand(R)


def dotE_chain_rule_residual(n: int, Ash: sp.Matrix) -> sp.Expr:
    """d/dt E minus the printed eq:dotE <M(v'-w'), v-w> + <A_sh(z-zeta), z'-zeta'>, generic functions of t."""
    m = masses(n)
    Mm = sp.diag(*m)
    dv = functions_of_t("v", n) - functions_of_t("w", n)
    dz = functions_of_t("z", n - 1) - functions_of_t("zeta", n - 1)
    E = sp.Rational(1, 2) * (dv.T * Mm * dv)[0, 0] + sp.Rational(1, 2) * (dz.T * Ash * dz)[0, 0]
    printed = (dv.diff(T).T * Mm * dv)[0, 0] + ((Ash * dz).T * dz.diff(T))[0, 0]
    return sp.expand(sp.diff(E, T) - printed)


def deriv1_residual(n: int, Ash: sp.Matrix) -> sp.Matrix:
    """eq:deriv1 as the vector R with <M(v'-w'), v-w> + <F(v)-F(w), v-w> + <P^T A_sh (z-zeta), v-w> = <v-w, R>."""
    s = two_solutions(n, Ash)
    dz = s["z"] - s["zeta"]
    R = s["M"] * (s["vdot"] - s["wdot"]) + (s["Fv"] - s["Fw"]) + s["P"].T * Ash * dz
    return sp.expand(R)


def check_dotE(cfg: RunConfig) -> Verdict:
    """eq:defE, eq:dotE, eq:deriv1, eq:dotEb: E' = -<F(t,v) - F(t,w), v - w> <= -mu ||v-w||^2 <= -mu C_M ||v-w||_M^2.

    Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb.
    """
    rng = random.Random(cfg.seed)
    bad = []
    for n in n_range(cfg):
        Ash = stiffness_for(n, rng)
        checks = [("eq:deriv1", deriv1_residual(n, Ash)), ("eq:dotEb", dotE_residual(n, Ash))]
        if n <= CHAIN_RULE_MAX_N:
            checks.append(("eq:dotE", dotE_chain_rule_residual(n, Ash)))
        for name, res in checks:
            if not is_zero(res):
                bad.append(f"{name} n={n}")
    # second inequality of eq:dotEb: ||x||^2 >= C_M <M x, x> with C_M = 1/max m_i: the difference is
    # sum (1 - m_i/m_max) x_i^2 with every coefficient >= 0
    mmax = sp.Symbol("m_max", positive=True)
    gaps = sp.symbols("g1:4", nonnegative=True)          # m_i = m_max - g_i <= m_max
    coeffs = [sp.simplify(1 - (mmax - g) / mmax) for g in gaps]
    norm_equiv = all(c.is_nonnegative for c in coeffs)
    ok = not bad and norm_equiv
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=(f"{n_scope(cfg)} (eq:dotE's chain rule on generic functions of t for n <= {CHAIN_RULE_MAX_N}); generic "
               "states, generic F_i(t, v_i), L_i(t), symbolic masses; "
               f"general symmetric A_sh for n <= {SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above; "
               "C_M = 1/max m_i (norm equivalence, coefficientwise)"),
        evidence=("eq:dotE is the chain rule for symmetric M, A_sh; eq:deriv1 follows from eq:reduced; the "
                  "coupling terms cancel (<P^T y, u> = <y, P u>), so E' = -<F(v)-F(w), v-w> exactly; (A4) and "
                  "||x||^2 >= <Mx,x>/max m_i give the two inequalities") if ok else f"failed: {bad}",
        printed=latex_eq(sp.Symbol(r"\dot E"), -(notation()["v"] - notation()["w"]).T
                         * (notation()["F"] - notation()["Fw"])),
        consequences="stmt:psi-bound and eq:convelo use it; they survive (with the square-root reading of ||.||_M).",
        details={"failures": bad},
    )


def psi_remainder(n: int, Ash: sp.Matrix, factor: sp.Expr = sp.Integer(2)) -> sp.Matrix:
    """psi' - (-factor mu C_M <P^T A_sh (z-zeta), v-w>) - (-factor mu C_M <F(v)-F(w), v-w>), as the vector R
    with remainder = <v - w, R>.

    psi = mu C_M ||v-w||_M^2 has psi' = 2 mu C_M <M(v'-w'), v-w> (chain rule, M symmetric). R = 0 iff psi'
    splits into the printed majorant plus -2 mu C_M <F(v)-F(w), v-w> (which is <= 0 by (A4)).
    """
    s = two_solutions(n, Ash)
    mu, CM = sp.symbols("mu C_M", positive=True)
    dz = s["z"] - s["zeta"]
    psidot_vec = 2 * mu * CM * s["M"] * (s["vdot"] - s["wdot"])
    majorant_vec = -factor * mu * CM * s["P"].T * Ash * dz
    rest_vec = -factor * mu * CM * (s["Fv"] - s["Fw"])
    return sp.expand(psidot_vec - majorant_vec - rest_vec)


def check_psi_bound(cfg: RunConfig) -> Verdict:
    """stmt:psi-bound: psi' <= -2 mu C_M <P^T A_sh (z - zeta), v - w> for psi = mu C_M ||v - w||_M^2.

    Paper: stmt:psi-bound (proof of th:contrazione).
    """
    rng = random.Random(cfg.seed)
    bad = [n for n in n_range(cfg) if not is_zero(psi_remainder(n, stiffness_for(n, rng)))]
    ok = not bad
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"{n_scope(cfg)}, generic F_i(t, v_i), symbolic masses and mu, C_M",
        evidence=("psi' = -2 mu C_M <P^T A_sh(z-zeta), v-w> - 2 mu C_M <F(v)-F(w), v-w> exactly; the second "
                  "term is <= -2 mu^2 C_M ||v-w||^2 <= 0 by (A4)") if ok else f"psi' split fails for n = {bad}",
        printed=_printed_psi(),
        consequences="the bound psi' <= B and the Rouche-Habets-Laloy theorem give eq:convelo; it survives.",
    )


def conv_integral_residual(n: int, Ash: sp.Matrix) -> sp.Matrix:
    """(second - fourth line of eq:doublereduced) minus the integrands of eq:conv_integral, all i at once."""
    s = two_solutions(n, Ash)
    P, l = s["P"], s["l"]
    vd = sp.Matrix(sp.symbols(f"vdot1:{n + 1}"))   # v', w' as free symbols: the identity is algebraic
    wd = sp.Matrix(sp.symbols(f"wdot1:{n + 1}"))
    line2 = s["M"] * vd + s["Fv"] + P.T * Ash * s["z"] - l
    line4 = s["M"] * wd + s["Fw"] + P.T * Ash * s["zeta"] - l
    integrand = sp.Matrix([s["m"][i] * (vd[i] - wd[i]) + s["Fv"][i] - s["Fw"][i]
                           + (P.T * Ash * (s["z"] - s["zeta"]))[i] for i in range(n)])
    return sp.expand(line2 - line4 - integrand)


def rank_PT_Ash(n: int, Ash: sp.Matrix) -> int:
    """rank of the n x (n-1) matrix P^T A_sh."""
    return (projection_matrix(n).T * Ash).rank()


def check_conv_integral(cfg: RunConfig) -> Verdict:
    """eq:conv_integral, the rank argument and eq:F_estimate's chain.

    Paper: eq:conv_integral, eq:F_estimate (proof of th:contrazione).
    """
    rng = random.Random(cfg.seed)
    bad = []
    for n in n_range(cfg):
        Ash = stiffness_for(n, rng)
        if not is_zero(conv_integral_residual(n, Ash)):
            bad.append(f"conv_integral n={n}")
        if rank_PT_Ash(n, spd_integer_matrix(n - 1, rng)) != n - 1:
            bad.append(f"rank n={n}")
    # P^T injective (so P^T A_sh has rank n - 1 for every invertible A_sh), from the model's P for each n
    injective = [n for n in n_range(cfg) if projection_matrix(n).T.nullspace()]
    forced = not injective
    # eq:F_estimate's chain, from the integrated component identity: e_i^T P^T A_sh Theta = -(int_t^{t+a} m_i d'
    # + I_F), d = v_i - w_i and I_F = int (F_i(v_i) - F_i(w_i)); each term bounded (|d| < eps at both ends,
    # |I_F| <= a Lambda_K eps), the sum of |coefficient| x bound is the majorant
    mi, a, Lam, eps = sp.symbols("m_i alpha Lambda_K epsilon", positive=True)
    s_ = sp.Symbol("s", real=True)
    d, IF = sp.Function("d"), sp.Symbol("I_F")
    identity = sp.expand(sp.integrate(mi * sp.diff(d(s_), s_), (s_, T, T + a)) + IF)
    bounds = {d(T + a): eps, d(T): eps, IF: a * Lam * eps}
    coeffs = {atom: identity.coeff(atom) for atom in bounds}
    fund = is_zero(identity - sum(c * atom for atom, c in coeffs.items()))   # every term is bounded
    derived = sp.expand(sum(sp.Abs(c) * bounds[atom] for atom, c in coeffs.items()))
    chain = is_zero(derived - (2 * mi + a * Lam) * eps)
    ok = not bad and forced and chain and fund
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=(f"{n_scope(cfg)} for the component identity, the rank (seeded SPD integer A_sh) and the injectivity of "
               "P^T (nullspace of the model's P^T); symbolic constants for eq:F_estimate's chain"),
        strength=Strength.FINITE,
        evidence=("component i of the difference of the two copies of eq:reduced is the printed integrand (l "
                  "cancels); int m_i (v_i - w_i)' = m_i [v_i - w_i]_t^{t+alpha}; P^T A_sh has rank n-1 (so "
                  "P^T A_sh Theta -> 0 forces Theta -> 0); the three bounds add to (2 m_i + alpha Lambda_K) eps")
        if ok else f"failed: {bad}, P^T not injective for n = {injective}, chain {chain} (majorant {derived}), "
                   f"fundamental theorem {fund}",
        printed=sp.latex(sp.LessThan(sp.Symbol(r"|e_i^\top P^\top\mathbb{A}_{sh}\Theta(t)|"),
                                     (2 * mi + a * Lam) * eps)),
        consequences="eq:shape_comp_conv and eq:convform follow; they survive.",
        details={"failures": bad, "PT_not_injective": injective},
    )


def check_integral_est(cfg: RunConfig) -> Verdict:
    """eq:integral_est: int_{t_h}^{t_h+alpha} |z_i - zeta_i| > alpha(|z_i - zeta_i|(t_h) - c alpha/2) > alpha delta/2
    for 0 < alpha < delta/c.

    Paper: eq:integral_est (proof of th:contrazione).
    """
    ok, detail = integral_est_holds(sp.Integer(1))
    c, delta, a = sp.symbols("c delta alpha", positive=True)
    d0 = sp.Abs(sp.Function("d_i")(sp.Symbol("t_h")))      # d_i = z_i - zeta_i
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="symbolic c, delta > 0, |z_i - zeta_i|(t_h) = delta + p (p > 0), alpha = q delta/c with 0 < q < 1",
        evidence=(f"|z_i - zeta_i|(s) >= |d(t_h)| - c(s - t_h) integrates to alpha(|d(t_h)| - c alpha/2); {detail} > 0 "
                  "for 0 < q < 1 (for alpha up to 2 delta/c it can be negative)") if ok else f"fails: {detail}",
        printed=sp.latex(a * (d0 - c * a / 2)) + r" > " + sp.latex(a * (delta - delta / 2)),
        consequences="the contradiction with eq:shape_comp_conv, hence eq:convform; survives.",
    )


def integral_est_holds(alpha_fraction_max: sp.Expr) -> tuple[bool, str]:
    """eq:integral_est with alpha < alpha_fraction_max * delta / c (printed: 1).

    |z_i - zeta_i|(s) >= |d_0| - c (s - t_h) (|(z_i - zeta_i)'| < c), so the integral over
    [t_h, t_h + alpha] is >= alpha(|d_0| - c alpha/2); with |d_0| = delta + p (p > 0) and
    alpha = q delta/c, 0 < q < alpha_fraction_max, the margin over alpha delta/2 must be positive.
    """
    s, th = sp.symbols("s t_h", real=True)
    c, delta, p, q = sp.symbols("c delta p q", positive=True)
    alpha = q * delta / c
    d0 = delta + p
    lower = sp.integrate(d0 - c * (s - th), (s, th, th + alpha))
    first = sp.simplify(lower - alpha * (d0 - c * alpha / 2)) == 0
    margin = sp.factor(sp.expand(alpha * (d0 - c * alpha / 2) - alpha * (delta - delta / 2)))
    # q ranges over (0, alpha_fraction_max): the margin is positive for every such q iff at the worst end
    worst = sp.simplify(margin.subs(q, alpha_fraction_max) / alpha.subs(q, alpha_fraction_max))
    positive = sp.simplify(worst.subs(p, 0)) >= 0 and sp.diff(worst, p).is_positive
    return bool(first and positive), f"alpha(|d|-c alpha/2) - alpha delta/2 = {margin}"


def _printed_psi() -> str:
    """stmt:psi-bound rendered from matrix symbols."""
    N = notation()
    mu, CM = sp.Symbol(r"\hat\mu"), sp.Symbol("C_{\\mathbb{M}}")
    rhs = -2 * mu * CM * (N["v"] - N["w"]).T * N["P"].T * N["Ash"] * (N["z"] - N["zeta"])
    return sp.latex(sp.Symbol(r"\dot\psi")) + r" \le " + sp.latex(rhs)


t = sp.Symbol("t", real=True)


def foreign_symbols(concluded: list[sp.Expr], introduced: set[sp.Function]) -> set[str]:
    """Names of the functions in ``concluded`` that the statement did not introduce."""
    used = set()
    for expr in concluded:
        used |= {type(f) for f in expr.atoms(sp.Function) if isinstance(f, sp.core.function.AppliedUndef)}
    return {str(f) for f in used - introduced}


#: how the corollary introduces its solutions: "Let $(z,v)$ and $(\xi,w)$ be two solutions of ..."
_INTRODUCED = re.compile(r"Let \$\(([^$]*)\)\$ and \$\(([^$]*)\)\$ be two solutions")


def introduced_solutions(printed: str) -> tuple[str, ...] | None:
    """The names of the solutions a statement's LaTeX introduces ("Let $(z,v)$ and $(\\xi,w)$ be two
    solutions"), LaTeX commands without the backslash; None if the text introduces none that way."""
    m = _INTRODUCED.search(printed)
    if m is None:
        return None
    return tuple(x.strip().lstrip("\\") for pair in m.groups() for x in pair.split(","))


def decide_concluded_names(printed: str, names: tuple[str, ...]) -> Decision:
    """Does the conclusion speak only of solutions the statement introduces?  From the statement's text.

    Paper: cor:contrazione_lip.
    """
    scope = "the solutions the corollary's statement introduces (read from its printed text)"
    introduced = introduced_solutions(printed)
    if introduced is None:
        return Decision(None, "the statement introduces no solutions in the form 'Let $(..)$ and $(..)$ be two "
                        "solutions'", scope, Strength.PROOF)
    foreign = sorted(set(names) - set(introduced))
    if foreign:
        return Decision(False, f"the conclusion speaks of {foreign}, which the corollary does not introduce; the two "
                        f"solutions it introduces are {', '.join(introduced)}", scope, Strength.PROOF,
                        {"foreign": foreign, "introduced": list(introduced)})
    return Decision(True, f"the conclusion speaks of {', '.join(names)}, all introduced by the corollary "
                    f"({', '.join(introduced)})", scope, Strength.PROOF)


def check_contrazione_lip_refs(cfg: RunConfig, statement: Judged) -> Verdict:
    """cor:contrazione_lip concludes eq:conv_shape-eq:conv_vel, which are about x* and xi of def:asympt_gait.

    The corollary introduces two solutions (z, v) and (xi, w) of eq:reduced; eq:conv_shape and
    eq:conv_vel state P(x* - xi) -> 0 and x*' - xi' -> 0 for a relative-periodic x* of eqcrawl,
    which the corollary never mentions. The conclusion meant is th:contrazione's eq:convform-eq:convelo
    for the two solutions: z - xi -> 0 and v - w -> 0 (the numeric check of this claim verifies that).
    The judged part is the list of solutions the conclusion speaks of.

    Paper: cor:contrazione_lip, eq:conv_shape, eq:conv_vel, eq:convform, eq:convelo.
    """
    return judge(statement, ("concluded_about",),
                 lambda v: decide_concluded_names(statement.statement.printed, v["concluded_about"]),
                 latex=lambda v: r"\text{the conclusion speaks of } " + ", ".join(
                     sp.latex(sp.Symbol(x if len(x) == 1 or x.endswith("*") else "\\" + x)) for x in v["concluded_about"]),
                 tolerance="none: exact (the names in the statement)",
                 consequences="a wrong cross-reference only: the corrected conclusion is th:contrazione's "
                              "eq:convform-eq:convelo, which the corollary's proof establishes and which "
                              "th:attractor_viscous uses; nothing downstream changes.")


def unknown_dimension(n: int) -> int:
    """The number of components of eqcrawl's unknown x for n blocks, from the model: P x is defined, so x
    has as many components as P = projection_matrix(n) has columns."""
    return projection_matrix(n).shape[1]


def decide_dimension(cfg: RunConfig, dim: sp.Expr) -> Decision:
    """Is R^dim(n) the space of eqcrawl's unknown, for each n of the n-range?  Exact.

    Paper: cor:Massera_loc, eqcrawl.
    """
    nn = SYMBOLS["n"]
    scope = f"{n_scope(cfg)} (the number of columns of the model's P, on which x lives)"
    unknown = []
    for n in n_range(cfg):
        true = unknown_dimension(n)
        ok, wit = zero_or_witness(dim.subs(nn, n) - true, [{}])
        if ok is False:
            phase = "; R^{2n} is the phase space of (x, x')" if is_zero(dim.subs(nn, n) - 2 * true) else ""
            return Decision(False, f"x° solves eqcrawl, whose unknown has {true} components for n = {n}, not "
                            f"{dim.subs(nn, n)}{phase}", scope, Strength.FINITE,
                            {"n": n, "judged": str(dim.subs(nn, n)), "components": true})
        if ok is None:
            unknown.append(n)
    if unknown:
        return Decision(None, f"sympy cannot simplify the dimension for n = {unknown} (numerically right)", scope,
                        Strength.FINITE)
    return Decision(True, "x° takes values in R^n: the unknown of eqcrawl has as many components as P has columns",
                    scope, Strength.FINITE)


def check_massera_loc_space(cfg: RunConfig, statement: Judged) -> Verdict:
    """cor:Massera_loc writes x° in W^{2,1}_loc([0, oo), R^dimension) (printed 2n); a solution of eqcrawl takes
    values in R^n.

    Paper: cor:Massera_loc, eqcrawl.
    """
    return judge(statement, ("dimension",), lambda v: decide_dimension(cfg, v["dimension"]),
                 latex=lambda v: r"x^\circ \in W^{2,1}_{loc}([0,+\infty), \mathbb{R}^{" + sp.latex(v["dimension"]) + "})",
                 tolerance="none: exact",
                 consequences="notation only; the corollary and its proof are unaffected.")
