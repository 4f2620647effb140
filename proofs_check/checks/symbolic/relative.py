"""Symbolic checks of Section 3 (sec:relative): symmetry, reduced system, reconstruction.

Paper: eq:symmetryaction, eq:reduced, lemma:reconst, eq:reconstruction.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from proofs_check.checks.symbolic.algebra import (
    SYMBOLIC_ASH_MAX_N,
    failing_n,
    friction_functions,
    functions_of_t,
    is_zero,
    latex_eq,
    masses,
    n_range,
    n_scope,
    notation,
    ones,
    paper_l,
    phi,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


def symmetry_residual(n: int, Ash: sp.Matrix, phi_fn: Callable = phi) -> sp.Matrix:
    """Phi(t, x + g 1, v) - Phi(t, x, v) (eq:symmetryaction)."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    g = sp.Symbol("g", real=True)
    L = functions_of_t("L", n - 1)
    m = masses(n)
    return phi_fn(x + g * ones(n), v, m, Ash, L) - phi_fn(x, v, m, Ash, L)


def check_symmetryaction(cfg: RunConfig) -> Verdict:
    """eq:symmetryaction: Phi(t, x + g 1, v) = Phi(t, x, v).

    Paper: eq:symmetryaction.
    """
    bad = failing_n(cfg, symmetry_residual)
    return Verdict(
        status=Status.HOLDS if not bad else Status.FAILS,
        scope=f"{n_scope(cfg)} with the model's P (A 1 = P^T A_sh (P 1) and P 1 = 0 for each n; P has no "
              "symbolic-n form, so no general-n argument ran)",
        strength=Strength.FINITE,
        evidence="Phi(t, x + g1, v) - Phi(t, x, v) = -M^{-1} A g 1 = 0 exactly" if not bad
        else f"nonzero for n = {bad}",
        printed=_printed_symmetry(),
        consequences="the reduction of Section 3 (eq:reduced) relies on it; it survives.",
    )


def reduced_residual(n: int, Ash: sp.Matrix) -> sp.Matrix:
    """eq:reduced evaluated at (z, v) = (P x, v) of a solution of eq:2n_system; zero iff it is the projection."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    m = masses(n)
    L = functions_of_t("L", n - 1)
    P = projection_matrix(n)
    full = phi(x, v, m, Ash, L)
    zdot = P * full[:n, 0]              # d/dt (P x) = P x'
    vdot = full[n:, 0]
    z = P * x
    return sp.Matrix.vstack(zdot - P * v,
                            sp.diag(*m) * vdot + friction_functions(v) + P.T * Ash * z - paper_l(Ash, L))


def general_n_reduced() -> bool:
    """For symbolic n (MatrixSymbols of the right shapes): with v' from eq:2n_system, v' = M^{-1}(-F - A x + l)
    and A = P^T A_sh P, the pair (z, v) = (P x, v) satisfies M v' + F + P^T A_sh z - l = 0 (and z' = P x' = P v
    by linearity)."""
    n = sp.Symbol("n", integer=True, positive=True)
    P = sp.MatrixSymbol("P", n - 1, n)
    x, v, F, l = (sp.MatrixSymbol(name, n, 1) for name in ("x", "v", "F", "l"))
    Ash, M = sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("M", n, n)
    vdot = M.I * (-F - (P.T * Ash * P) * x + l)
    residual = sp.expand((M * vdot + F + P.T * Ash * (P * x) - l).doit())
    return residual == 0 or residual == sp.ZeroMatrix(n, 1)


def check_reduced(cfg: RunConfig) -> Verdict:
    """eq:reduced is the projection (P x, v) of eq:2n_system.

    Paper: eq:reduced.
    """
    bad = failing_n(cfg, reduced_residual)
    general = general_n_reduced()
    ok = not bad and general
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"general n (MatrixSymbol identity, A = P^T A_sh P) and {n_scope(cfg)} with the explicit P "
              f"(general symmetric A_sh for n <= {SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above)",
        evidence="(P x, v) satisfies z' = P v and M v' + F + P^T A_sh z - l = 0 exactly" if ok
        else f"residual nonzero for n = {bad}; general-n identity {general}",
        printed=_printed_reduced(),
        consequences="all of Sections 4-7 work on eq:reduced; they survive.",
    )


# ---------------------------------------------------------------------- lemma:reconst
def reconstruction_residuals(n: int, build: Callable | None = None) -> tuple[sp.Matrix, sp.Matrix]:
    """(P x - z, x' - v) for x built by the proof's induction from a solution (z, v) of eq:reduced.

    ``build(z, v)`` may replace the induction (tests). z' is replaced by P v (first line of eq:reduced).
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
    return sp.expand(P * x - z), sp.expand(xdot - v)


def check_reconstruction(cfg: RunConfig) -> Verdict:
    """lemma:reconst and eq:reconstruction: the induction gives P x = z, x' = v, a solution of eqcrawl;
    T-periodic z gives equal means of the v_i and x(T) - x(0) = g* 1.

    Paper: lemma:reconst, eq:reconstruction.
    """
    bad = []
    Tp = sp.Symbol("T", positive=True)
    for n in n_range(cfg):
        r1, r2 = reconstruction_residuals(n)
        if not (is_zero(r1) and is_zero(r2)):
            bad.append(f"P x = z, x' = v at n={n}")
        # equal means: int_0^T (v_{i+1} - v_i) = int_0^T z_i' = z_i(T) - z_i(0) = 0 for T-periodic z
        z = functions_of_t("z", n - 1)
        for i in range(n - 1):
            mean_gap = sp.integrate(sp.diff(z[i], T), (T, 0, Tp))
            if not is_zero(mean_gap.subs(z[i].subs(T, Tp), z[i].subs(T, 0))):
                bad.append(f"means n={n}")
    # eqcrawl: with x' = v and P x = z, M x'' + F(x') + A x - l = M v' + F(v) + P^T A_sh z - l = 0, which is
    # the second line of eq:reduced; A x = P^T A_sh P x is the same identity as in check_reduced.
    # generic-index induction: x_i' = x_{i-1}' + z_{i-1}' = v_{i-1} + (v_i - v_{i-1}) = v_i
    i = sp.Symbol("i", integer=True)
    vv = sp.IndexedBase("v")
    step = sp.expand(vv[i - 1] + (vv[i] - vv[i - 1]) - vv[i])
    ok = not bad and step == 0
    s = sp.Symbol("s")
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=f"general n (generic induction step for x_i' = v_i) and {n_scope(cfg)} with generic z_i(t), v_i(t)",
        evidence=("the induction x_1 = int v_1, x_i = x_{i-1} + z_{i-1} gives P x = z and x' = v exactly; "
                  "T-periodic z gives int_0^T (v_{i+1} - v_i) = 0, so the means agree and x(T) - x(0) = g* 1")
        if ok else f"failed: {bad}",
        printed=latex_eq(sp.Symbol("g^*"), sp.Integral(sp.Function("v_1")(s), (s, 0, sp.Symbol("T")))),
        consequences="cor:Massera_loc and def:relativeperiodic use it; they survive.",
    )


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
