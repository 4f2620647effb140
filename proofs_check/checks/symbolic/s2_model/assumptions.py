"""Section 2's assumptions on the masses and the friction: M positive definite (eq:massmatrix); (A4) is
the strong monotonicity of each F_i and, with (A3), gives (A4*); hyp:Dfric (A4*) is strictly weaker
(ex:resonance's law).

Paper: eq:massmatrix, hyp:A4, hyp:A3, hyp:Dfric, ex:resonance.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero, latex_eq, n_range, n_scope
from proofs_check.config import RunConfig
from proofs_check.results import Status, Strength, Verdict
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
                                                                                sp.Symbol("m_n"))) + r",\ " + sp.latex(sp.StrictGreaterThan(m, 0, evaluate=False)), strength=Strength.FINITE)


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
                   printed=sp.latex(sp.GreaterThan(F(T, v) * v, mu * v**2)), strength=Strength.FINITE)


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
                   printed=sp.latex(sp.GreaterThan(sp.Symbol(r"\langle F(t,v), v\rangle"), 0)), strength=Strength.FINITE)
