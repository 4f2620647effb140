"""Section 2's definitions and remarks: the inertia matrix, what (A3)-(A4) imply, the displacement
remark, and the dimension bookkeeping of the reduced state.

Paper: eq:massmatrix, hyp:A4, hyp:Dfric, rem:displacement, eq:initialvalue, eq:doublereduced.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import projection_matrix
from proofs_check.results import Status
from proofs_check.checks.symbolic.structure import is_zero, latex_eq, n_range, n_scope
from proofs_check.symbols import T


def mass_matrix_positive(n: int, sign: int = 1) -> bool:
    """<M x, x> = sum m_i x_i^2 > 0 for x != 0 when every m_i > 0 (``sign=-1`` tries m_i < 0)."""
    m = [sp.Symbol(f"m{i}", positive=True) * sign for i in range(1, n + 1)]
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    form = sp.expand((x.T * sp.diag(*m) * x)[0, 0])
    return bool(sp.Eq(form, sum(mi * xi**2 for mi, xi in zip(m, x)))) and all(mi.is_positive for mi in m)


def check_massmatrix(cfg: RunConfig) -> Verdict:
    """eq:massmatrix: M = diag(m_i) with m_i > 0 is symmetric positive definite.

    Paper: eq:massmatrix.
    """
    ok = all(mass_matrix_positive(n) for n in n_range(cfg))
    refuted = not any(mass_matrix_positive(n, sign=-1) for n in (2, 3))
    status = Status.HOLDS if ok and refuted else Status.FAILS
    m = sp.Symbol("m_i", positive=True)
    return Verdict(status, n_scope(cfg), "<M x, x> = sum m_i x_i^2 is a positive definite form exactly when all "
                   "m_i > 0 (the same test rejects negative masses)",
                   printed=latex_eq(sp.Symbol(r"\mathbb{M}"), sp.Function("diag")(sp.Symbol("m_1"), sp.Symbol(r"\dots"),
                                                                                sp.Symbol("m_n"))) + r",\ " + sp.latex(m > 0))


def monotone_sum_residual(n: int) -> sp.Expr:
    """<F(v) - F(w), v - w> - sum_i (F_i(v_i) - F_i(w_i))(v_i - w_i) for generic F_i (zero: (A4) is componentwise)."""
    v = sp.symbols(f"v1:{n + 1}", real=True)
    w = sp.symbols(f"w1:{n + 1}", real=True)
    F = [sp.Function(f"F{i + 1}") for i in range(n)]
    vec = sp.Matrix([F[i](T, v[i]) - F[i](T, w[i]) for i in range(n)])
    dif = sp.Matrix([v[i] - w[i] for i in range(n)])
    return sp.expand((vec.T * dif)[0, 0] - sum((F[i](T, v[i]) - F[i](T, w[i])) * (v[i] - w[i]) for i in range(n)))


def check_A4_consequences(cfg: RunConfig) -> Verdict:
    """hyp:A4: (A4) is the strong monotonicity of each F_i, and with (A3) it makes friction oppose motion.

    Checks the identity <F(v)-F(w), v-w> = sum_i (F_i(v_i)-F_i(w_i))(v_i-w_i) for generic F_i
    (so (A4) restricted to v, w differing in one coordinate is each F_i's strong monotonicity, and the
    sum of those gives (A4)), and the chain (A3)+(A4) => F_i(t,v) v >= mu v^2 >= 0, i.e. (A4*).

    Paper: hyp:A4, hyp:A3, hyp:Dfric.
    """
    ok_sum = all(is_zero(monotone_sum_residual(n)) for n in range(2, min(cfg.n_max, 8) + 1))
    # the chain (A3)+(A4) => (A4*): F(v) v = (F(v) - F(0)) (v - 0) >= mu v^2 by (A4) with w = 0
    v, mu = sp.Symbol("v", real=True), sp.Symbol("mu", positive=True)
    F = sp.Function("F")
    chain = sp.expand((F(T, v) - F(T, 0)) * (v - 0)).subs(F(T, 0), 0) - F(T, v) * v
    ok_chain = chain == 0
    status = Status.HOLDS if ok_sum and ok_chain else Status.FAILS
    return Verdict(status, "generic friction functions F_i(t, v_i), n = 2..8",
                   "(A4) splits into the strong monotonicity of each F_i (sum identity, verified), and with "
                   "F_i(t, 0) = 0 (A3) it gives F_i(t, v) v >= mu v^2, so friction opposes motion and (A4*) follows",
                   printed=sp.latex(sp.GreaterThan(F(T, v) * v, mu * v**2)))


def check_Dfric_weaker(cfg: RunConfig) -> Verdict:
    """hyp:Dfric: (A4*) is more general than (A4): implied by (A3)+(A4), not conversely.

    The converse fails for the law of ex:resonance, F = atan(v)(5 - atan v)/4: F v >= 0 everywhere,
    but F' -> 0 as |v| -> infinity, so no mu > 0 works.

    Paper: hyp:Dfric, th:glob_existence, ex:resonance.
    """
    v = sp.Symbol("v", real=True)
    F = sp.atan(v) * (5 - sp.atan(v)) / 4
    # F v >= 0: atan(v) v >= 0 and 5 - atan v > 5 - pi/2 > 0
    factor_ok = bool((5 - sp.pi / 2).is_positive)
    dF = sp.diff(F, v)
    limit = sp.limit(dF, v, sp.oo)
    status = Status.HOLDS if factor_ok and limit == 0 else Status.FAILS
    return Verdict(status, "the friction law of ex:resonance (symbolic)",
                   f"(A3)+(A4) imply (A4*) (see hyp:A4); the converse fails: F = atan(v)(5 - atan v)/4 has "
                   f"F v = atan(v) v (5 - atan v)/4 >= 0 since 5 - atan v > 5 - pi/2 > 0, while dF/dv -> {limit} "
                   "as v -> oo, so (A4*) holds and (A4) does not",
                   printed=sp.latex(sp.GreaterThan(sp.Symbol(r"\langle F(t,v), v\rangle"), 0)))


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


def check_initialvalue(cfg: RunConfig) -> Verdict:
    """eq:initialvalue: the reduced state (z, v) has (n-1) + n = 2n-1 components, matching R^{2n-1}.

    Paper: eq:initialvalue, eq:reduced.
    """
    ok = all(projection_matrix(n).shape[0] + n == 2 * n - 1 for n in n_range(cfg))
    nn = sp.Symbol("n", integer=True, positive=True)
    general = sp.simplify((nn - 1) + nn - (2 * nn - 1)) == 0
    return Verdict(Status.HOLDS if ok and general else Status.FAILS, "general n and " + n_scope(cfg),
                   "z = P x has n-1 components (P is (n-1) x n) and v has n, so (z_0, v_0) lies in R^{2n-1}",
                   printed=sp.latex(sp.Eq((nn - 1) + nn, 2 * nn - 1)))


def check_norm_Ash(cfg: RunConfig) -> Verdict:
    """hyp:A5: ||.||_{A_sh} := <A_sh ., .> (printed, no square root) and E = 1/2 ||z - L||^2_{A_sh}.

    Read literally, E would be 1/2 <A_sh(z-L), z-L>^2, a quartic whose gradient is not eq:Aenergy's
    A x - l; with the square root, E = 1/2 <A_sh(z-L), z-L> and eq:Aenergy holds. The same norm test
    as stmt:norm-M (homogeneity fails for the quadratic form) applies to any SPD weight.

    Paper: hyp:A5, eq:Aenergy, stmt:norm-M.
    """
    from proofs_check.checks.symbolic import structure as st

    printed_fail = st.norm_axioms_counterexample(st.quadratic_form)
    squared = lambda x, Ash, L: sp.Rational(1, 2) * st.quadratic_form(Ash, projection_matrix(len(x)) * x - L) ** 2  # noqa: E731
    literal_ok = st.gradient_matches(2, st.paper_A, st.paper_l, energy_fn=squared)
    root_ok = st.gradient_matches(2, st.paper_A, st.paper_l)
    status = Status.MISPRINT if printed_fail and not literal_ok and root_ok else (
        Status.HOLDS if not printed_fail else Status.FAILS)
    x = sp.Symbol(r"\langle \mathbb{A}_{sh} x, x\rangle")
    return Verdict(status, "n = 2 with a general symmetric A_sh; the norm axioms on an SPD weight",
                   f"the quadratic form <A_sh x, x> violates {printed_fail}; with the literal reading E = 1/2 "
                   f"<A_sh(z-L), z-L>^2 the gradient is A x - l: {literal_ok}; with the square-root norm: {root_ok}",
                   printed=latex_eq(sp.Symbol(r"\|x\|_{\mathbb{A}_{sh}}"), x),
                   corrected=latex_eq(sp.Symbol(r"\|x\|_{\mathbb{A}_{sh}}"), sp.sqrt(x)),
                   consequences="eq:Aenergy, eq:defE and eq:Vcoerc use the square-root reading and hold with it; "
                                "(A5) itself is otherwise as printed (A_sh SPD, L T-periodic and bounded).")
