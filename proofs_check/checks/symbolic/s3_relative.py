"""Symbolic checks of Section 3 (sec:relative): symmetry, reduced system, reconstruction.

Paper: eq:symmetryaction, eq:reduced, lemma:reconst, eq:reconstruction.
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
    paper_l,
    phi,
    residual_decision,
    stiffness_for,
)
from proofs_check.checks.symbolic.witness_export import record_equal
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Strength, Verdict
from proofs_check.symbols import T


def symmetry_residual(n: int, Ash: sp.Matrix, phi_fn: Callable = phi, action: Callable | None = None) -> sp.Matrix:
    """Phi(t, Gamma_g(x, v)) - Phi(t, x, v) (eq:symmetryaction); ``action(x, v, g)`` defaults to (x + g 1, v)."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    g = SYMBOLS["g"]
    L = functions_of_t("L", n - 1)
    m = masses(n)
    gx, gv = (x + g * ones(n), v) if action is None else action(x, v, g)
    return phi_fn(gx, gv, m, Ash, L) - phi_fn(x, v, m, Ash, L)


def judged_action(values) -> Callable:
    """Gamma_g as the judged rows give it: (x, v, g) -> (shift_x, shift_v) row by row."""
    def action(x: sp.Matrix, v: sp.Matrix, g: sp.Symbol) -> tuple[sp.Matrix, sp.Matrix]:
        n = len(x)
        return (sp.Matrix([at_component(values["shift_x"], i, x_i=x, v_i=v) for i in range(n)]),
                sp.Matrix([at_component(values["shift_v"], i, x_i=x, v_i=v) for i in range(n)]))
    return action


def decide_symmetryaction(cfg: RunConfig, values) -> Decision:
    """Is Phi(t, Gamma_g(x, v)) = Phi(t, x, v) for every (t, x, v, g), with the judged Gamma_g (printed
    (x + g 1, v))?  Exact for each n of the n-range.

    Paper: eq:symmetryaction.
    """
    rng = random.Random(cfg.seed)
    scope = f"{n_scope(cfg)} with the model's P (A 1 = P^T A_sh (P 1) and P 1 = 0 for each n)"
    for n in n_range(cfg):
        res = symmetry_residual(n, stiffness_for(n, rng), action=judged_action(values))
        for r, e in enumerate(res):  # not expanded first: the residual as built is the witness of its zero test
            d = residual_decision(e, scope=scope, strength=Strength.FINITE, where={"n": n, "row": r + 1},
                                  failed=f"n = {n}: row {r + 1} of Phi(t, Gamma_g(x, v)) - Phi(t, x, v) = "
                                         f"{tex(sp.expand(e))}")
            if d is not None:
                return d
    general = general_n_symmetry(values)
    if general is None:
        return Decision(True, "Phi(t, Gamma_g(x, v)) - Phi(t, x, v) = 0 exactly (A 1 = 0)", scope, Strength.FINITE)
    return Decision(True, f"Phi(t, Gamma_g(x, v)) = Phi(t, x, v) for every n: {general} (and exactly for "
                    f"{n_scope(cfg)})", f"general n (matrices of symbolic size n, P 1 = 0) and {n_scope(cfg)} exactly",
                    Strength.PROOF)


def general_n_symmetry(values) -> str | None:
    """The argument for every n, when the judged action has the form the paper's has: Phi's first block
    is v, so the judged shift_v must be v_i; its second block changes by -M^-1 A (X - x), and with
    X_i - x_i = c free of x_i and v_i (the same c for every block) that is -c M^-1 P^T A_sh (P 1) = 0,
    derived with matrices of symbolic size n. None when the judged rows have another form.

    Paper: eq:symmetryaction.
    """
    xi, vi, n = SYMBOLS["x_i"], SYMBOLS["v_i"], SYMBOLS["n"]
    if sp.expand(values["shift_v"] - vi) != 0:
        return None
    c = sp.expand(values["shift_x"] - xi)
    if c.free_symbols & {xi, vi}:
        return None
    P, Ash, one = sp.MatrixSymbol("P", n - 1, n), sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("1", n, 1)
    change = (P.T * Ash * P * (c * one)).subs(P * one, sp.ZeroMatrix(n - 1, 1)).doit()   # A (X - x), P 1 = 0
    if not getattr(change, "is_ZeroMatrix", False) and change != 0:
        return None
    return (f"the judged action moves every block by the same c = {tex(c)} and keeps v, so the velocity block is "
            "unchanged and the force block changes by -c M^-1 P^T A_sh (P 1) = 0 (symbolic size n)")


def check_symmetryaction(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:symmetryaction: Phi(t, Gamma_g(x, v)) = Phi(t, x, v) with the judged action (printed (x + g 1, v)).

    Paper: eq:symmetryaction.
    """
    return judge(judged_or_printed(statement, "eq:symmetryaction"), ("shift_x", "shift_v"),
                 lambda v: decide_symmetryaction(cfg, v),
                 latex=lambda v: _printed_symmetry() + r",\ " + latex_eq(sp.Symbol(r"\Gamma_g(x, v)_i"),
                                                                         sp.Tuple(v["shift_x"], v["shift_v"])),
                 tolerance="none: exact (sympy)",
                 consequences="the reduction of Section 3 (eq:reduced) relies on it; it survives.")


def reduced_residual(n: int, Ash: sp.Matrix, values=None) -> sp.Matrix:
    """eq:reduced (row i: the judged shape_rate - z_i', and the judged momentum) at (z, v) = (P x, v) of a solution of
    eq:2n_system; zero iff it is the projection. ``values`` defaults to the printed parts."""
    values = values if values is not None else _printed_values()
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    m = masses(n)
    L = functions_of_t("L", n - 1)
    P = projection_matrix(n)
    full = phi(x, v, m, Ash, L)
    zdot = P * full[:n, 0]              # d/dt (P x) = P x'
    vdot = full[n:, 0]
    PtAz = P.T * Ash * (P * x)
    F, l = friction_functions(v), paper_l(Ash, L)
    shape = [at_component(values["shape_rate"], i, v_i=v, v_next=v) - zdot[i] for i in range(n - 1)]
    mom = [at_component(values["momentum"], i, m_i=m, vdot_i=vdot, F_i=F, PtAz_i=PtAz, ell_i=l) for i in range(n)]
    return sp.Matrix(shape + mom)


def _printed_values() -> dict:
    """eq:reduced's parts as printed."""
    st = Judged(paper_statement("eq:reduced"))
    return {p.name: st.value(p.name) for p in st.statement.parts}


def general_n_reduced(momentum: sp.Expr | None = None) -> bool:
    """For symbolic n (MatrixSymbols of the right shapes): with v' from eq:2n_system, v' = M^{-1}(-F - A x + l)
    and A = P^T A_sh P, the pair (z, v) = (P x, v) makes the judged momentum row (printed M v' + F + P^T A_sh z - l,
    read as a matrix identity: m_i -> M) zero. False when the row is not linear in (v', F, P^T A_sh z, l) with
    coefficients polynomial in m_i (v') or constant (the others)."""
    momentum = _printed_values()["momentum"] if momentum is None else momentum
    names = ("vdot_i", "F_i", "PtAz_i", "ell_i")
    e = sp.expand(momentum)
    c = {k: e.coeff(SYMBOLS[k]) for k in names}
    if sp.expand(e - sum(c[k] * SYMBOLS[k] for k in names)) != 0:
        return False
    mi = SYMBOLS["m_i"]
    if any(c[k].free_symbols for k in names[1:]) or not c["vdot_i"].is_polynomial(mi) or c["vdot_i"].free_symbols - {mi}:
        return False
    n = sp.Symbol("n", integer=True, positive=True)
    P = sp.MatrixSymbol("P", n - 1, n)
    x, F, l = (sp.MatrixSymbol(name, n, 1) for name in ("x", "F", "l"))
    Ash, M = sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("M", n, n)
    vdot = M.I * (-F - (P.T * Ash * P) * x + l)
    poly = sp.Poly(c["vdot_i"], mi)
    cM = sum((coef * (M ** k if k else sp.Identity(n)) for (k,), coef in poly.terms()), sp.ZeroMatrix(n, n))
    residual = sp.expand((cM * vdot + c["F_i"] * F + c["PtAz_i"] * (P.T * Ash * (P * x)) + c["ell_i"] * l).doit())
    return residual == 0 or residual == sp.ZeroMatrix(n, 1)


def decide_reduced(cfg: RunConfig, values) -> Decision:
    """Is (P x, v) of every solution of eq:2n_system a solution of the judged eq:reduced (rows z_i' = shape_rate,
    momentum = 0)?  Exact for each n of the n-range, and for symbolic n (MatrixSymbol identity).

    Paper: eq:reduced.
    """
    rng = random.Random(cfg.seed)
    scope = (f"general n (MatrixSymbol identity, A = P^T A_sh P) and {n_scope(cfg)} with the explicit P "
             f"(general symmetric A_sh for n <= {SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above)")
    for n in n_range(cfg):
        res = reduced_residual(n, stiffness_for(n, rng), values)
        for r, e in enumerate(res):
            what = f"z_{r + 1}' row" if r < n - 1 else f"momentum row {r - n + 2}"
            d = residual_decision(e, scope=scope, strength=Strength.FINITE, where={"n": n, "row": r + 1},
                                  failed=f"n = {n}: the {what} leaves {tex(sp.expand(e))}")
            if d is not None:
                return d
    if not general_n_reduced(values["momentum"]):
        return Decision(True, "(P x, v) satisfies the judged rows exactly for each n; no general-n matrix form ran",
                        scope.replace("general n (MatrixSymbol identity, A = P^T A_sh P) and ", ""), Strength.FINITE)
    return Decision(True, "(P x, v) satisfies z' = P v and M v' + F + P^T A_sh z - l = 0 exactly", scope, Strength.PROOF)


def check_reduced(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:reduced is the projection (P x, v) of eq:2n_system: the judged rows (printed z_i' = v_{i+1} - v_i,
    m_i v_i' + F_i + (P^T A_sh z)_i - l_i = 0).

    Paper: eq:reduced.
    """
    return judge(judged_or_printed(statement, "eq:reduced"), ("shape_rate", "momentum"),
                 lambda v: decide_reduced(cfg, v),
                 latex=lambda v: latex_eq(sp.Symbol(r"\dot z_i"), v["shape_rate"]) + r",\ " + latex_eq(v["momentum"], 0),
                 tolerance="none: exact (sympy)",
                 consequences="all of Sections 4-7 work on eq:reduced; they survive.")


# ---------------------------------------------------------------------- lemma:reconst
def reconstruction_residuals(n: int, build: Callable | None = None, *,
                             expand: bool = True) -> tuple[sp.Matrix, sp.Matrix]:
    """(P x - z, x' - v) for x built by the proof's induction from a solution (z, v) of eq:reduced.

    ``build(z, v)`` may replace the induction (tests). z' is replaced by P v (first line of eq:reduced).
    ``expand`` False keeps the residuals as built (the witnesses of their zero tests).
    """
    z = functions_of_t("z", n - 1)
    v = functions_of_t("v", n)
    s = sp.Symbol("s", real=True)
    if build is None:
        x1 = sp.Integral(v[0].subs(T, s), (s, 0, T))
        xs = [x1]
        for i in range(1, n):
            xs.append(xs[-1] + z[i - 1])   # x_i = x_{i-1} + z_{i-1}
        x = sp.Matrix(xs)
    else:
        x = build(z, v)
    P = projection_matrix(n)
    zdot = {sp.Derivative(z[i], T): (P * v)[i] for i in range(n - 1)}
    xdot = sp.Matrix([sp.diff(xi, T).subs(zdot) for xi in x])
    if not expand:
        return P * x - z, xdot - v
    return sp.expand(P * x - z), sp.expand(xdot - v)


def decide_reconstruction(cfg: RunConfig, phase: sp.Expr) -> Decision:
    """Does the proof's induction give a solution x with P x = z, x' = v, and, for T-periodic (z, v),
    x(T) - x(0) = phase 1 (phase in V_i = int_0^T v_i, computed as x_i(T) - x_i(0))?  Each n of the n-range,
    generic z_i(t), v_i(t); the induction step for a generic index.

    Paper: lemma:reconst, eq:reconstruction.
    """
    scope = f"general n (generic induction step for x_i' = v_i) and {n_scope(cfg)} with generic z_i(t), v_i(t)"
    Tp = sp.Symbol("T", positive=True)
    s = sp.Symbol("s", real=True)
    for n in n_range(cfg):
        r1, r2 = reconstruction_residuals(n, expand=False)
        if not (is_zero(r1) and is_zero(r2)):
            return Decision(False, f"n = {n}: the induction does not give P x = z, x' = v", scope, Strength.PROOF,
                            {"n": n})
        z, v = functions_of_t("z", n - 1), functions_of_t("v", n)
        xs = [sp.Integral(v[0].subs(T, s), (s, 0, T))]
        for i in range(1, n):
            xs.append(xs[-1] + z[i - 1])   # x_i = x_{i-1} + z_{i-1}
        gain = [(xi.subs(T, Tp) - xi.subs(T, 0)).doit() for xi in xs]          # x_i(T) - x_i(0) = int_0^T v_i
        periodic = {zi.subs(T, Tp): zi.subs(T, 0) for zi in z}
        judged = phase.xreplace({SYMBOLS["V1"]: gain[0], SYMBOLS["V2"]: gain[1]}).subs(periodic)
        for i in range(n):
            d = residual_decision(sp.expand(judged - gain[i].subs(periodic)), scope=scope, strength=Strength.PROOF,
                                  failed=f"n = {n}: x_{i + 1}(T) - x_{i + 1}(0) = int_0^T v_1, not {tex(phase)}",
                                  where={"n": n, "block": i + 1})
            if d is not None:
                return d
    # every n, generic index i: x_i' = x_{i-1}' + z_{i-1}' = v_{i-1} + (v_i - v_{i-1}) = v_i (z = P v), and
    # x_i(T) - x_i(0) = x_{i-1}(T) - x_{i-1}(0) + z_{i-1}(T) - z_{i-1}(0), where T-periodic z drops its term:
    # every gain is x_1(T) - x_1(0) = V_1, and V_i = x_i(T) - x_i(0), so every V_i is V_1. The judged phase,
    # a formula in the V_i, is then g* for every n iff it reduces to V_1 when all V_i are one value V.
    i = sp.Symbol("i", integer=True)
    vv, gain_i, zT, z0 = (sp.IndexedBase(name) for name in ("v", "G", "zT", "z0"))
    step = sp.expand(vv[i - 1] + (vv[i] - vv[i - 1]) - vv[i])
    carried = sp.expand((gain_i[i - 1] + zT[i - 1] - z0[i - 1]).subs(zT[i - 1], z0[i - 1]) - gain_i[i - 1])
    record_equal(vv[i - 1] + (vv[i] - vv[i - 1]), vv[i], note="the induction step x_i' = x_{i-1}' + z_{i-1}' = v_i")
    record_equal((gain_i[i - 1] + zT[i - 1] - z0[i - 1]).subs(zT[i - 1], z0[i - 1]), gain_i[i - 1],
                 note="the gain carried: z T-periodic")
    if step != 0 or carried != 0:
        return Decision(False, "the generic induction step fails", scope, Strength.PROOF, {"step": "x_i' = v_i"})
    V = sp.Symbol("V", real=True)
    reduced = sp.expand(phase.xreplace({SYMBOLS["V1"]: V, SYMBOLS["V2"]: V}) - V)
    if reduced == 0:
        record_equal(phase.xreplace({SYMBOLS["V1"]: V, SYMBOLS["V2"]: V}), V, note="the judged phase with every V_i = V")
    if reduced != 0:
        return Decision(True, f"the induction gives P x = z and x' = v exactly, and g* = {tex(phase)} for "
                        f"{n_scope(cfg)}; the judged phase does not reduce to V_1 when all V_i are equal, so no "
                        "argument for every n", f"{n_scope(cfg)} with generic z_i(t), v_i(t)", Strength.FINITE)
    return Decision(True, "the induction x_1 = int v_1, x_i = x_{i-1} + z_{i-1} gives P x = z and x' = v exactly; "
                    f"T-periodic z gives x_i(T) - x_i(0) = int_0^T v_1 = V_1 for every i and every n, and the judged "
                    f"g* = {tex(phase)} is V_1 when all V_i are equal",
                    "general n (the induction for a generic index with z T-periodic, and the judged phase with "
                    f"every V_i = V_1) and {n_scope(cfg)} exactly", Strength.PROOF)


def check_reconstruction(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """lemma:reconst and eq:reconstruction: the induction gives P x = z, x' = v, a solution of eqcrawl;
    T-periodic z gives x(T) - x(0) = g* 1 with the judged phase (printed int_0^T v_1).

    lemma:reconst (no parts of its own) is checked through eq:reconstruction's printed phase.

    Paper: lemma:reconst, eq:reconstruction.
    """
    return judge(judged_or_printed(statement, "eq:reconstruction"), ("phase",),
                 lambda v: decide_reconstruction(cfg, v["phase"]),
                 latex=lambda v: latex_eq(sp.Symbol("g^*"), v["phase"]) + r",\ V_i = \int_0^T v_i(t)\,dt",
                 tolerance="none: exact (sympy)",
                 consequences="cor:Massera_loc and def:relativeperiodic use it; they survive.")


def _printed_reduced() -> str:
    """eq:reduced rendered from matrix symbols."""
    N = notation()
    return latex_eq(N["zd"], N["P"] * N["v"]) + r",\ " + latex_eq(
        N["M"] * N["vd"] + N["F"] + N["P"].T * N["Ash"] * N["z"] - N["l"], sp.ZeroMatrix(N["n"], 1))


def _printed_symmetry() -> str:
    """eq:symmetryaction rendered: the v-component of Phi at x + g 1 equals that at x (A 1 = 0)."""
    N = notation()
    Mi = N["M"].I
    lhs = -Mi * N["F"] - Mi * N["A"] * (N["x"] + N["g"] * N["one"]) + Mi * N["l"]
    rhs = -Mi * N["F"] - Mi * N["A"] * N["x"] + Mi * N["l"]
    return latex_eq(lhs, rhs)
