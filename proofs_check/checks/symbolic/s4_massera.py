"""Symbolic checks of Section 4 (sec:massera): the Lyapunov function E and the contraction proof.

Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb, stmt:psi-bound, eq:conv_integral, eq:F_estimate, eq:integral_est,
cor:contrazione_lip, cor:Massera_loc.
"""

from __future__ import annotations

import itertools
import random
import re
from collections.abc import Callable

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    friction_functions,
    functions_of_t,
    is_zero,
    latex_eq,
    masses,
    n_range,
    n_scope,
    paper_l,
    row_witness,
    spd_integer_matrix,
    stiffness_for,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.dimensions import decide_dimension, unknown_components
from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference
from proofs_check.checks.symbolic.inequalities import SAMPLES, nonnegative_or_witness, zero_or_term
from proofs_check.checks.symbolic.matrix_n import decide_for_every_n
from proofs_check.checks.symbolic.s4_general_n import (
    CONV_ARGUMENT,
    DOTE_ARGUMENT,
    entries_match,
    general_n_component_row,
    general_n_dotE,
    general_n_kinetic_rate,
    general_n_PT_injective,
    two_state_matrices,
)
from proofs_check.checks.symbolic.witness_export import record_equal, record_integral, record_nonnegative
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged, Statement
from proofs_check.prose import tex
from proofs_check.results import Strength, Verdict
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


#: the claims check_dotE judges together (their parts have distinct names), eq:defE's E first
DOTE_CLAIMS = ("eq:defE", "eq:dotE", "eq:deriv1", "eq:dotEb")


def group_judged(statement: Judged | None, ids: tuple[str, ...]) -> Judged:
    """One statement made of the parts of the claims ``ids``, judged as ``statement`` gives its own
    parts (the paper's for the others): a check shared by several claims judges all of their formulas,
    so its verdict is the same whichever of them it runs for."""
    stmts = [paper_statement(i) for i in ids]
    first = stmts[0]
    combined = Statement(first.id, first.kind, first.section, first.title, first.printed,
                         parts=tuple(p for s in stmts for p in s.parts))
    if statement is None or statement.statement.id not in ids:
        return Judged(combined)
    return Judged(combined, statement.source, dict(statement.texts))


@witnesses.cached(maxsize=64)
def two_solution_scalars(n: int, seed: int) -> dict:
    """The squared norms and inner products of two solutions of eq:reduced for n blocks, as explicit
    expressions in the states (generic F_i, symbolic masses, A_sh from stiffness_for).

    Keys are the names of SYMBOLS; also "dE_dnv" and "dE_dnz": d(nv_M)/dt and d(nz_A)/dt along the flow.
    """
    Ash = stiffness_for(n, random.Random(seed * 1000 + n))
    s = two_solutions(n, Ash)
    dv, dz = s["v"] - s["w"], s["z"] - s["zeta"]
    ip = lambda a, b: sp.expand((a.T * b)[0, 0])
    Mdv = ip(dv, s["M"] * (s["vdot"] - s["wdot"]))
    return {"nv": ip(dv, dv), "nv_M": ip(dv, s["M"] * dv), "nz_A": ip(dz, Ash * dz), "ip_Mdv": Mdv,
            "ip_F": ip(dv, s["Fv"] - s["Fw"]), "ip_PA": ip(dv, s["P"].T * Ash * dz),
            "ip_Adz": ip(Ash * dz, s["P"] * dv), "d_nv_M": 2 * Mdv, "d_nz_A": 2 * ip(Ash * dz, s["P"] * dv)}


def _explicit(expr: sp.Expr, sc: dict) -> sp.Expr:
    """``expr`` in the SYMBOLS of the two-solution quantities, with each replaced by its explicit value."""
    return expr.xreplace({SYMBOLS[k]: v for k, v in sc.items() if k in SYMBOLS})


def derivative_along(expr: sp.Expr, sc: dict) -> sp.Expr:
    """d/dt of ``expr`` (a function of nv_M and nz_A) along two solutions, by the chain rule, explicit."""
    a, b = SYMBOLS["nv_M"], SYMBOLS["nz_A"]
    return _explicit(sp.diff(expr, a), sc) * sc["d_nv_M"] + _explicit(sp.diff(expr, b), sc) * sc["d_nz_A"]


def dotE_chain_rule_part(n: int, E: sp.Expr, dotE: sp.Expr, *, seed: int | None = None) -> sp.Expr:
    """d/dt E(t) minus the judged eq:dotE, on generic functions of t (E in nv_M, nz_A; dotE in ip_Mdv, ip_Adz);
    symbolic masses and A_sh, or with ``seed`` masses 1..n and a seeded SPD integer A_sh (an exact test at a
    large n: a nonzero residual there is a counterexample all the same)."""
    if seed is None:
        Mm, Ash = sp.diag(*masses(n)), symmetric_symbols(n - 1)
    else:
        Mm, Ash = sp.diag(*range(1, n + 1)), spd_integer_matrix(n - 1, random.Random(seed * 1000 + n))
    dv = functions_of_t("v", n) - functions_of_t("w", n)
    dz = functions_of_t("z", n - 1) - functions_of_t("zeta", n - 1)
    val = {"nv_M": (dv.T * Mm * dv)[0, 0], "nz_A": (dz.T * Ash * dz)[0, 0],
           "ip_Mdv": (dv.diff(T).T * Mm * dv)[0, 0], "ip_Adz": ((Ash * dz).T * dz.diff(T))[0, 0]}
    sub = {SYMBOLS[k]: v for k, v in val.items()}
    return sp.expand(sp.diff(E.xreplace(sub), T) - dotE.xreplace(sub))


def _norm_equivalence_points() -> tuple[dict, list[dict]]:
    """nv, nv_M, C_M for two components x with masses m_i = m_max/(1 + h_i) <= m_max and C_M = 1/m_max, and
    exact sample points of (m_max, h, x, mu_hat)."""
    mmax = sp.Symbol("m_max", positive=True)
    h = sp.symbols("h1:3", nonnegative=True)
    x = sp.symbols("x1:3", real=True)
    mi = [mmax / (1 + hi) for hi in h]
    sub = {SYMBOLS["nv"]: x[0] ** 2 + x[1] ** 2, SYMBOLS["nv_M"]: mi[0] * x[0] ** 2 + mi[1] * x[1] ** 2,
           SYMBOLS["C_M"]: 1 / mmax}
    pts = [{mmax: mm, h[0]: h0, h[1]: 0, x[0]: 1, x[1]: x1, SYMBOLS["mu_hat"]: mu}
           for mm in SAMPLES for h0 in (0, 1) for x1 in (0, 1) for mu in (1, 4)]
    return sub, pts


def _a4_points(extra: tuple[sp.Symbol, ...] = ()) -> tuple[sp.Symbol, list[dict]]:
    """The slack s >= 0 of (A4) (<F(v)-F(w), v-w> = mu_hat ||v-w||^2 + s) and sample points with
    ||v-w||^2 > 0 (where <P^T A_sh (z-zeta), v-w> takes any value, z - zeta being free), s = 0
    (F = mu_hat v attains (A4))."""
    s = sp.Symbol("s_A4", nonnegative=True)
    syms = [SYMBOLS[x] for x in ("nv", "mu_hat", "C_M", "nv_M")] + list(extra)
    pts = []
    for vals in itertools.product(SAMPLES[::3], SAMPLES[::3], SAMPLES[::3], SAMPLES[::3],
                                  *([(0,) + SAMPLES[::3] + tuple(-v for v in SAMPLES[::3])] * len(extra))):
        pts.append({s: 0, **dict(zip(syms, vals))})
    return s, pts


#: the parts of DOTE_CLAIMS that are identities decided for symbolic n (the two bounds are scalar inequalities)
DOTE_IDENTITIES = ("E", "dotE", "kinetic", "value")


def _dotE_identities(n: int, v: dict, seed: int, *, every: bool = False) -> list[tuple[str, Callable[[], sp.Expr]]]:
    """The identities of eq:deriv1, eq:defE/eq:dotEb and eq:dotE at one n (the judged parts with n put in),
    each as (name, a thunk giving the residual that must be 0); eq:dotE's chain rule only for n <=
    CHAIN_RULE_MAX_N unless ``every`` (then past it with concrete masses and A_sh)."""
    at_n = {SYMBOLS["n"]: sp.Integer(n)}
    E, dotE, kinetic, value = (v[k].xreplace(at_n) for k in DOTE_IDENTITIES)
    sc = two_solution_scalars(n, seed)
    checks = [("eq:deriv1: <M(v'-w'), v-w> - kinetic", lambda: sc["ip_Mdv"] - _explicit(kinetic, sc)),
              ("eq:defE/eq:dotEb: E' along two solutions - value",
               lambda: derivative_along(E, sc) - _explicit(value, sc))]
    if n <= CHAIN_RULE_MAX_N:
        checks.append(("eq:dotE: d/dt E - dotE", lambda: dotE_chain_rule_part(n, E, dotE)))
    elif every:
        checks.append(("eq:dotE: d/dt E - dotE", lambda: dotE_chain_rule_part(n, E, dotE, seed=seed)))
    return checks


def _dotE_exact_at(v: dict, seed: int) -> Callable[[int], bool | None]:
    """The exact test of the identities at one n (False at the first that fails, None if one is undecided).

    A residual zero_or_term cannot split into monomials (a state both alone and inside F_i(t, v_i)) is tried
    at points (algebra.row_witness: integers for the states and the function values, so the value is exact)."""
    def at(n: int) -> bool | None:
        oks = []
        for _, res in _dotE_identities(n, v, seed, every=True):
            r = res()
            ok = zero_or_term(r)[0]
            oks.append(_nonzero_at_a_point(r) if ok is None else ok)
        return False if False in oks else (None if None in oks else True)
    return at


def _nonzero_at_a_point(residual: sp.Expr) -> bool | None:
    """False when the residual is nonzero at an integer point (a counterexample), else None (undecided)."""
    return False if row_witness(residual) else None


def decide_dotE(cfg: RunConfig, v: dict) -> Decision:
    """eq:defE, eq:dotE, eq:deriv1, eq:dotEb as judged: each identity for symbolic n (:func:`general_n_dotE`,
    matrices of symbolic size n) and exactly for every n of the range as a cross-check (eq:dotE's chain rule on
    generic functions of t for n <= CHAIN_RULE_MAX_N), each inequality of the chain for every admissible value
    ((A4) is sharp for F = mu_hat v; C_M = 1/max m_i).

    Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb.
    """
    finite_scope = (f"{n_scope(cfg)} (eq:dotE's chain rule on generic functions of t for n <= {CHAIN_RULE_MAX_N}); "
                    "generic states, generic F_i(t, v_i), L_i(t), symbolic masses; "
                    f"general symmetric A_sh for n <= {SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above; "
                    "C_M = 1/max m_i (norm equivalence, coefficientwise)")
    scope = finite_scope
    s, pts = _a4_points((SYMBOLS["ip_PA"],))
    a4 = {SYMBOLS["ip_F"]: SYMBOLS["mu_hat"] * SYMBOLS["nv"] + s}
    ok1, w1 = nonnegative_or_witness((v["first_bound"] - v["value"]).xreplace(a4), pts)
    sub, npts = _norm_equivalence_points()
    ok2, w2 = nonnegative_or_witness((v["second_bound"] - v["first_bound"]).xreplace(sub), npts)
    links = [("E' = value <= first_bound under (A4) (sharp for F = mu_hat v)", ok1, w1),
             ("first_bound <= second_bound with C_M = 1/max m_i", ok2, w2)]
    undecided = [name for name, ok, _ in links if ok is None]
    for name, ok, w in links:
        if ok is False:
            return Decision(False, f"the link {name} is false at {w}", scope, Strength.PROOF, {"link": name, **w})
    stuck: set[str] = set()  # an identity sympy could not decide at some n is not tried again at larger n
    for n in n_range(cfg):
        for name, res in _dotE_identities(n, v, cfg.seed):
            if name in stuck:
                continue
            ok, w = zero_or_term(res())
            if ok is False:
                return Decision(False, f"{name} is not 0 for n = {n} (term {w['term']}, coefficient "
                                f"{w['coefficient']})", scope, Strength.FINITE, {"n": n, "identity": name, **w})
            if ok is None:
                undecided.append(f"{name} (n = {n} and up)")
                stuck.add(name)
    if undecided:
        return Decision(None, f"sympy cannot decide {undecided}", scope, Strength.FINITE)
    finite = ("eq:dotE is the chain rule for symmetric M, A_sh; eq:deriv1 follows from eq:reduced; the "
              "coupling terms cancel (<P^T y, u> = <y, P u>), so E' is the judged value exactly; (A4) and "
              "||x||^2 >= <Mx,x>/max m_i give the two inequalities")
    exact_at = _dotE_exact_at(v, cfg.seed)
    general: list[Decision] = []
    for name, residual in general_n_dotE(v):
        if residual is None:
            general.append(Decision(None, f"no general-n argument for {name}: the judged part is not linear in the "
                                    "inner products (or E not a function of the two squared norms)", finite_scope,
                                    Strength.FINITE))
            continue
        d = decide_for_every_n(residual, two_state_matrices()["facts"], argument=DOTE_ARGUMENT, exact_at=exact_at,
                               finite_scope=finite_scope)
        if d.holds is False:
            return cross_check(d, [], True, tested=list(n_range(cfg)))
        general.append(d if d.holds else Decision(None, f"{name}: {d.evidence}", finite_scope, Strength.FINITE))
    open_ = [d.evidence for d in general if d.holds is not True]
    if open_:
        return Decision(True, f"{finite}; {'; '.join(open_)}", finite_scope, Strength.FINITE)
    proved = Decision(True, f"{finite}; the three identities hold for symbolic n ({DOTE_ARGUMENT}); the two "
                      "inequalities are scalar", f"symbolic n: {DOTE_ARGUMENT}, the inequalities for every admissible "
                      f"value; exact for {n_scope(cfg)} as a cross-check", Strength.PROOF)
    return cross_check(proved, [], True, tested=list(n_range(cfg)))


def check_dotE(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:defE, eq:dotE, eq:deriv1, eq:dotEb: E' = -<F(t,v) - F(t,w), v - w> <= -mu ||v-w||^2 <= -mu C_M ||v-w||_M^2.

    Judges the parts of the four claims (``statement``'s own as given, the others as printed; the
    paper's eq:defE when None).

    Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb.
    """
    j = group_judged(statement, DOTE_CLAIMS)
    E, dE = sp.Symbol("E"), sp.Symbol(r"\dot E")
    return judge(j, ("E", "dotE", "kinetic", "value", "first_bound", "second_bound"), lambda v: decide_dotE(cfg, v),
                 latex=lambda v: (latex_eq(E, v["E"]) + r",\ " + latex_eq(dE, v["dotE"]) + r",\ "
                                  + latex_eq(SYMBOLS["ip_Mdv"], v["kinetic"]) + r",\ "
                                  + sp.latex(dE) + " = " + sp.latex(v["value"]) + r" \le " + sp.latex(v["first_bound"])
                                  + r" \le " + sp.latex(v["second_bound"])),
                 tolerance="none: exact (sympy)",
                 consequences="stmt:psi-bound and eq:convelo use it; they survive (with the square-root reading of ||.||_M).")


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


def _deriv1_kinetic() -> sp.Expr:
    """eq:deriv1's <M(v'-w'), v-w> as the registry prints it (the step stmt:psi-bound's proof uses)."""
    part = paper_statement("eq:deriv1").part("kinetic")
    return part.parse(part.printed, where="eq:deriv1.kinetic")


@witnesses.cached(maxsize=64)
def _kinetic_rate_identity(n: int, seed: int) -> bool:
    """d||v-w||_M^2/dt = 2 <M(v'-w'), v-w> with the latter as eq:deriv1 prints it, along two solutions,
    exactly for n (eq:deriv1 is what stmt:psi-bound uses; a misprint there makes psi' undecided here)."""
    sc = two_solution_scalars(n, seed)
    ok, _ = zero_or_term(sc["d_nv_M"] - _explicit(2 * _deriv1_kinetic(), sc))
    return ok is True


#: values of n at which a judged psi or majorant that uses n is sampled (a negative slack there is exact)
PSI_N_SAMPLES = (2, 3, 13, 51)


def decide_psi(cfg: RunConfig, psi: sp.Expr, majorant: sp.Expr) -> Decision:
    """psi' <= majorant along two solutions under (A4)?  psi' = psi_a d||v-w||_M^2/dt (chain rule, psi_a =
    d psi/d||v-w||_M^2), and d||v-w||_M^2/dt = 2 x eq:deriv1's right-hand side is proved for symbolic n
    (:func:`general_n_kinetic_rate`) and exactly for every n of the range as a cross-check; then
    majorant - psi' >= 0 is decided for every admissible value ((A4) sharp for F = mu_hat v; the
    coupling <P^T A_sh(z-zeta), v-w> takes any value when v != w, z - zeta being free; n >= 2 when the
    judged parts use it).

    Paper: stmt:psi-bound.
    """
    finite_scope = f"{n_scope(cfg)}, generic F_i(t, v_i), symbolic masses and mu, C_M"
    n = SYMBOLS["n"]
    if psi.free_symbols - {SYMBOLS["nv_M"], SYMBOLS["mu_hat"], SYMBOLS["C_M"], n}:
        return Decision(None, "psi must be a function of ||v-w||_M^2 (and constants) for its derivative", finite_scope,
                        Strength.FINITE)
    psi_a = sp.diff(psi, SYMBOLS["nv_M"])
    abstract = 2 * psi_a * _deriv1_kinetic()
    # psi is a function of ||v-w||_M^2 only, so psi' = psi_a d||v-w||_M^2/dt by the chain rule: what the
    # n-loop must show is d||v-w||_M^2/dt = 2 x eq:deriv1's right-hand side, which does not depend on psi
    failing = [k for k in n_range(cfg) if not _kinetic_rate_identity(k, cfg.seed)]
    general = general_n_kinetic_rate(_deriv1_kinetic())
    if failing:
        why = (f"the general-n identity holds but the exact one fails for n = {failing}: one of them is wrong"
               if general else f"d||v-w||_M^2/dt does not reduce to 2(-<dF, dv> - <P^T A dz, dv>) for n = {failing}")
        return Decision(None, why, finite_scope, Strength.FINITE, {"disagree_at_n": failing} if general else {})
    s, pts = _a4_points((SYMBOLS["ip_PA"],))
    slack = (majorant - abstract).xreplace({SYMBOLS["ip_F"]: SYMBOLS["mu_hat"] * SYMBOLS["nv"] + s})
    if n in slack.free_symbols:
        pts = [{**pt, n: k} for k in PSI_N_SAMPLES for pt in pts]
    ok, w = nonnegative_or_witness(slack, pts)
    if ok is False:
        return Decision(False, f"psi' = {abstract} exceeds the majorant for F = mu_hat v (sharp (A4)) at {w}",
                        finite_scope, Strength.FINITE, {"F": "mu_hat v", **{k: (int(x) if k == "n" else x)
                                                                            for k, x in w.items()}})
    if ok is None:
        return Decision(None, f"sympy cannot sign majorant - psi' = {slack}", finite_scope, Strength.FINITE)
    evidence = (f"psi' = {abstract} exactly; majorant - psi' = {sp.factor(slack)} >= 0 by (A4) "
                "(<F(v)-F(w), v-w> = mu ||v-w||^2 + s, s >= 0)")
    if not general:
        return Decision(True, f"{evidence} (no general-n argument: the symbolic-size identity did not close)",
                        finite_scope, Strength.FINITE)
    return Decision(True, evidence, f"symbolic n: d||v-w||_M^2/dt = 2<M(v'-w'), v-w> by {DOTE_ARGUMENT}, the sign "
                    f"for every admissible value; exact for {n_scope(cfg)} as a cross-check", Strength.PROOF)


def check_psi_bound(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """stmt:psi-bound: psi' <= -2 mu C_M <P^T A_sh (z - zeta), v - w> for psi = mu C_M ||v - w||_M^2.

    Paper: stmt:psi-bound (proof of th:contrazione).
    """
    j = statement if statement is not None else Judged(paper_statement("stmt:psi-bound"))
    return judge(j, ("psi", "majorant"), lambda v: decide_psi(cfg, v["psi"], v["majorant"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\psi"), v["psi"]) + r",\ " + sp.latex(sp.Symbol(r"\dot\psi"))
                 + r" \le " + sp.latex(v["majorant"]),
                 tolerance="none: exact (sympy)",
                 consequences="the bound psi' <= B and the Rouche-Habets-Laloy theorem give eq:convelo; it survives.")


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


#: the claims check_conv_integral judges (eq:doublereduced and eq:shape_comp_conv have no formula part)
CONV_CLAIMS = ("eq:conv_integral", "eq:F_estimate")


@witnesses.cached(maxsize=32)
def component_difference(n: int, seed: int) -> tuple[sp.Matrix, dict]:
    """(second - fourth line of eq:doublereduced, the meaning of each component's symbols), v' and w' free."""
    s = two_solutions(n, stiffness_for(n, random.Random(seed * 1000 + n)))
    P, l = s["P"], s["l"]
    vd = sp.Matrix(sp.symbols(f"vdot1:{n + 1}"))   # v', w' as free symbols: the identity is algebraic
    wd = sp.Matrix(sp.symbols(f"wdot1:{n + 1}"))
    line2 = s["M"] * vd + s["Fv"] + P.T * s["Ash"] * s["z"] - l
    line4 = s["M"] * wd + s["Fw"] + P.T * s["Ash"] * s["zeta"] - l
    cpl = P.T * s["Ash"] * (s["z"] - s["zeta"])
    rows = [{"m_i": s["m"][i], "dvdot_i": vd[i] - wd[i], "dF_i": s["Fv"][i] - s["Fw"][i], "cpl_i": cpl[i]}
            for i in range(n)]
    return line2 - line4, {"rows": rows}


def f_estimate_derived(friction_bound: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """What the estimates give: (int_t^{t+alpha} Lambda_K epsilon ds, the sum of |coefficient| x bound of the
    integrated component identity e_i^T P^T A_sh Theta = -(m_i [v_i - w_i]_t^{t+alpha} + I_F), with
    |v_i - w_i| < epsilon at both ends and |I_F| <= the judged friction_bound)."""
    mi, a, Lam, eps = (SYMBOLS[x] for x in ("m_i", "alpha", "Lambda_K", "epsilon"))
    s_ = sp.Symbol("s", real=True)
    friction = sp.integrate(Lam * eps, (s_, T, T + a))
    d, IF = sp.Function("d"), sp.Symbol("I_F")
    identity = sp.expand(sp.integrate(mi * sp.diff(d(s_), s_), (s_, T, T + a)) + IF)
    bounds = {d(T + a): eps, d(T): eps, IF: friction_bound}
    coeffs = {atom: identity.coeff(atom) for atom in bounds}
    assert is_zero(identity - sum(c * atom for atom, c in coeffs.items()))   # every term is bounded
    return sp.expand(friction), sp.expand(sum(sp.Abs(c) * bounds[atom] for atom, c in coeffs.items()))


def _conv_exact_at(integrand: sp.Expr, seed: int) -> Callable[[int], bool | None]:
    """The exact component test at one n (every component i)."""
    def at(n: int) -> bool | None:
        diff, meaning = component_difference(n, seed)
        judged = integrand.xreplace({SYMBOLS["n"]: sp.Integer(n)})
        oks = [zero_or_term(diff[i] - judged.xreplace({SYMBOLS[k]: x for k, x in row.items()}))[0]
               for i, row in enumerate(meaning["rows"])]
        return False if False in oks else (None if None in oks else True)
    return at


def decide_conv_integral(cfg: RunConfig, v: dict) -> Decision:
    """eq:conv_integral's integrand, the injectivity of P^T (so the rank of P^T A_sh), and eq:F_estimate's two
    bounds (each at least what the estimates give, which they attain). The first two for symbolic n
    (:func:`general_n_component_row`, :func:`general_n_PT_injective`) and exactly for every n of the range as a
    cross-check; the bounds are scalar.

    Paper: eq:conv_integral, eq:F_estimate.
    """
    finite_scope = (f"{n_scope(cfg)} for the component identity, the rank (seeded SPD integer A_sh) and the injectivity "
                    "of P^T (nullspace of the model's P^T); symbolic constants for eq:F_estimate's chain")
    scope = finite_scope
    friction, coupling = f_estimate_derived(v["friction_bound"])
    for name, judged, derived in (("friction_bound", v["friction_bound"], friction),
                                  ("coupling_bound", v["coupling_bound"], coupling)):
        ok, w = nonnegative_or_witness(judged - derived)
        if ok is False:
            return Decision(False, f"eq:F_estimate's {name} is below {derived}, which the estimates attain (|v_i - w_i| "
                            f"= epsilon of opposite signs at t, t + alpha, |F_i(v_i) - F_i(w_i)| = Lambda_K epsilon), at {w}",
                            scope, Strength.PROOF, {"part": name, "attained": str(derived), **w})
        if ok is None:
            return Decision(None, f"sympy cannot compare {name} with {derived}", scope, Strength.FINITE)
    rng = random.Random(cfg.seed)
    exact_at = _conv_exact_at(v["integrand"], cfg.seed)
    for n in n_range(cfg):
        diff, meaning = component_difference(n, cfg.seed)
        judged = v["integrand"].xreplace({SYMBOLS["n"]: sp.Integer(n)})
        for i, row in enumerate(meaning["rows"]):
            ok, w = zero_or_term(diff[i] - judged.xreplace({SYMBOLS[k]: x for k, x in row.items()}))
            if ok is not True:
                return Decision(False if ok is False else None, f"component {i + 1} of the difference of the two copies "
                                f"is not the judged integrand for n = {n} ({w})", scope, Strength.FINITE,
                                {"n": n, "i": i + 1, **w})
        if rank_PT_Ash(n, spd_integer_matrix(n - 1, rng)) != n - 1:
            return Decision(False, f"P^T A_sh has rank < n - 1 for n = {n}", scope, Strength.FINITE, {"n": n})
    injective = [n for n in n_range(cfg) if projection_matrix(n).T.nullspace()]
    if injective:
        return Decision(False, f"P^T is not injective for n = {injective}: P^T A_sh Theta -> 0 does not force Theta -> 0",
                        scope, Strength.FINITE, {"PT_not_injective": injective})
    finite = ("component i of the difference of the two copies of eq:reduced is the judged integrand (l "
              "cancels); int m_i (v_i - w_i)' = m_i [v_i - w_i]_t^{t+alpha}; P^T A_sh has rank n-1 (so "
              f"P^T A_sh Theta -> 0 forces Theta -> 0); the bounds add to {coupling} <= the judged majorant")
    reference = general_n_component_row()
    mismatch = entries_match(cfg)
    if reference is None or not general_n_PT_injective() or mismatch:
        why = (f"the argument's P differs from the model's for n = {mismatch}" if mismatch else
               "the symbolic-size derivation did not close")
        return Decision(True, f"{finite}; no general-n argument: {why}", finite_scope, Strength.FINITE)
    general = decide_against_reference(v["integrand"], reference, SYMBOLS["n"], reference_argument=CONV_ARGUMENT,
                                       exact_at=exact_at, finite_scope=finite_scope)
    if general.holds is None:
        return Decision(True, f"{finite}; {general.evidence}", finite_scope, Strength.FINITE)
    if general.holds is False:
        return cross_check(general, [], True, tested=list(n_range(cfg)))
    proved = Decision(True, f"{finite}; for every n: {CONV_ARGUMENT}, so P^T A_sh (A_sh invertible) is injective",
                      f"symbolic n: {CONV_ARGUMENT}; the bounds for symbolic constants; exact for {n_scope(cfg)} as a "
                      "cross-check", Strength.PROOF)
    return cross_check(proved, [], True, tested=list(n_range(cfg)))


def check_conv_integral(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:conv_integral, the rank argument and eq:F_estimate's chain (the paper's eq:conv_integral when None).

    Paper: eq:conv_integral, eq:F_estimate, eq:doublereduced, eq:shape_comp_conv (proof of th:contrazione).
    """
    j = group_judged(statement, CONV_CLAIMS)
    injective = [n for n in n_range(cfg) if projection_matrix(n).T.nullspace()]
    theta = sp.Symbol(r"|e_i^\top P^\top\mathbb{A}_{sh}\Theta(t)|")
    return judge(j, ("integrand", "friction_bound", "coupling_bound"), lambda v: decide_conv_integral(cfg, v),
                 latex=lambda v: (r"0=\int_t^{t+\alpha}\left[" + sp.latex(v["integrand"]) + r"\right]ds,\ "
                                  + sp.latex(sp.LessThan(sp.Symbol(r"\int_t^{t+\alpha}|F_i(v_i)-F_i(w_i)|"),
                                                         v["friction_bound"])) + r",\ "
                                  + sp.latex(sp.LessThan(theta, v["coupling_bound"]))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:shape_comp_conv and eq:convform follow; they survive.",
                 details={"PT_not_injective": injective})


def decide_integral_est(alpha_max: sp.Expr, lower: sp.Expr) -> Decision:
    """eq:integral_est with 0 < alpha < alpha_max and the judged lower bound: lower <= int (d0 - c(s - t_h)) ds
    (|z_i' - zeta_i'| < c), and lower > alpha delta/2 for every such alpha when d0 = |z_i - zeta_i|(t_h) > delta.

    Paper: eq:integral_est.
    """
    s, th = sp.Symbol("s", real=True), sp.Symbol("t_h", real=True)
    a, c, d0, delta = (SYMBOLS[x] for x in ("alpha", "c", "d0", "delta"))
    p, r = sp.symbols("p r", positive=True)
    scope = "symbolic c, delta > 0, |z_i - zeta_i|(t_h) = delta + p (p > 0), alpha = alpha_max/(1 + r), r > 0"
    integral = sp.expand(sp.integrate(d0 - c * (s - th), (s, th, th + a)))
    ok1, w1 = nonnegative_or_witness(sp.expand(integral - lower))
    if ok1 is False:
        return Decision(False, f"the lower bound exceeds the integral of |d(t_h)| - c(s - t_h), {integral}, "
                        f"which |z_i - zeta_i| can attain, at {w1}", scope, Strength.PROOF, {"part": "lower", **w1})
    at = {a: alpha_max / (1 + r), d0: delta + p}
    margin = sp.cancel(((lower - a * delta / 2) / a).xreplace(at))
    ok2, w2 = nonnegative_or_witness(margin)
    if ok2 is False:
        return Decision(False, f"(lower - alpha delta/2)/alpha = {margin} is negative at {w2} (alpha = alpha_max/(1 + r))",
                        scope, Strength.PROOF, {"part": "alpha_max", **w2})
    if ok1 is None or ok2 is None:
        return Decision(None, f"sympy cannot sign {integral - lower if ok1 is None else margin}", scope, Strength.PROOF)
    integrand = d0 - c * (s - th)
    record_integral(integrand, s, th, th + a, sp.integrate(integrand, s), integral, note="int of |d(t_h)| - c(s - t_h)")
    if sp.expand(integral - lower) == 0:
        record_equal(integral, lower, note="the integral is the lower bound")
    else:
        record_nonnegative(sp.expand(integral - lower), note="integral - lower")
    record_equal(((lower - a * delta / 2) / a).xreplace(at), margin, note="(lower - alpha delta/2)/alpha, cancelled")
    record_nonnegative(margin, note="(lower - alpha delta/2)/alpha at alpha = alpha_max/(1 + r)")
    return Decision(True, f"|z_i - zeta_i|(s) >= |d(t_h)| - c(s - t_h) integrates to {tex(integral)} >= the lower bound; "
                    f"(lower - alpha delta/2)/alpha = {sp.factor(margin)} > 0 for every 0 < alpha < alpha_max",
                    scope, Strength.PROOF)


def check_integral_est(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:integral_est: int_{t_h}^{t_h+alpha} |z_i - zeta_i| > alpha(|z_i - zeta_i|(t_h) - c alpha/2) > alpha delta/2
    for 0 < alpha < delta/c.

    Paper: eq:integral_est (proof of th:contrazione).
    """
    j = statement if statement is not None else Judged(paper_statement("eq:integral_est"))
    return judge(j, ("alpha_max", "lower"), lambda v: decide_integral_est(v["alpha_max"], v["lower"]),
                 latex=lambda v: (sp.latex(sp.StrictLessThan(SYMBOLS["alpha"], v["alpha_max"])) + r",\ "
                                  + sp.latex(v["lower"]) + r" > " + sp.latex(SYMBOLS["alpha"] * SYMBOLS["delta"] / 2)),
                 tolerance="none: exact (sympy)",
                 consequences="the contradiction with eq:shape_comp_conv, hence eq:convform; survives.")


def integral_est_holds(alpha_fraction_max: sp.Expr) -> tuple[bool, str]:
    """eq:integral_est with alpha < alpha_fraction_max * delta / c and the printed lower bound (printed: 1)."""
    lower = Judged(paper_statement("eq:integral_est")).printed("lower")
    d = decide_integral_est(alpha_fraction_max * SYMBOLS["delta"] / SYMBOLS["c"], lower)
    return d.holds is True, d.evidence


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
    # what was read, as data: a text reading has no algebra for the re-checker (it lists the kind as not
    # rechecked), but the names it compared are kept
    witnesses.record(witnesses.Witness("text-reading", {"introduced": list(introduced), "concluded": list(names),
                                                        "note": "the solutions the statement's LaTeX introduces"}))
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


def check_massera_loc_space(cfg: RunConfig, statement: Judged) -> Verdict:
    """cor:Massera_loc writes x° in W^{2,1}_loc([0, oo), R^dimension) (printed 2n); a solution of eqcrawl takes
    values in R^n.

    Paper: cor:Massera_loc, eqcrawl.
    """
    return judge(statement, ("dimension",),
                 lambda v: decide_dimension(cfg, v["dimension"], unknown_components, "x° (a solution of eqcrawl)"),
                 latex=lambda v: r"x^\circ \in W^{2,1}_{loc}([0,+\infty), \mathbb{R}^{" + sp.latex(v["dimension"]) + "})",
                 tolerance="none: exact",
                 consequences="notation only; the corollary and its proof are unaffected.")
