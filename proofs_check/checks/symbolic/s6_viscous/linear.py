"""Section 6's linear system: eq:linear (eq:reduced for viscous friction F = V(t) v), checked row by row,
and Liouville's formula for its monodromy (eq:linear_homogeneous).

Paper: eq:linear, eq:linear_homogeneous, eq:viscous.
"""

from __future__ import annotations

import random

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    SYMBOLIC_ASH_MAX_N,
    at_component,
    functions_of_t,
    is_zero,
    judged_or_printed,
    latex_eq,
    masses,
    n_range,
    n_scope,
    notation,
    paper_l,
    spd_integer_matrix,
    stiffness_for,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.matrix_facts import (
    N,
    as_vector,
    decide_rows,
    diagonal_entry,
    exact_decision,
    matrix_zero,
    p_entry,
    paper_facts,
    row_at,
    row_of,
    shapes,
)
from proofs_check.checks.symbolic.witness_export import record_equal, record_integral
from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear
from proofs_check.model import projection_matrix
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


def _linear_rows_at(n: int, values, Ash: sp.Matrix, scope: str) -> Decision | None:
    """The exact test of the judged rows at one n (symbolic masses, mu_i, generic L_i(t)): None when every
    row is exactly eq:reduced's, else the failing (or undecided) row's Decision. The judged n is put to n."""
    values = {k: sp.sympify(e).xreplace({SYMBOLS["n"]: sp.Integer(n)}) for k, e in values.items()}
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
        d = exact_decision(sp.expand((row - reduced_v[i]) * m[i]), scope=scope,
                              failed=f"n = {n}, row {i + 1} of the velocity block: {tex(row)}, but eq:reduced "
                              f"gives {tex(reduced_v[i])}", where={"n": n, "row": i + 1})
        if d is not None:
            return d
    for i in range(n - 1):
        judged = at_component(values["shape_rate"], i, v_i=v, v_next=v)
        d = exact_decision(sp.expand(judged - (P * v)[i]), scope=scope,
                              failed=f"n = {n}, row {i + 1} of the shape block: {tex(judged)}, but P v gives "
                              f"{tex((P * v)[i])}", where={"n": n, "row": i + 1})
        if d is not None:
            return d
    return None


@witnesses.cached()
def general_n_linear() -> tuple[sp.Expr, sp.Expr] | None:
    """Row i of eq:linear's velocity block and of its shape block, derived for every n: with matrices of
    symbolic size, A~ eta + B~ - (P v, M^-1(-V v - P^T A_sh z + l)) is the zero matrix (block algebra alone);
    then (M^-1 w)_i = sum_k delta_ik w_k / m_k and (V v)_k = mu_k v_k (M, V diagonal) give the velocity row
    (-mu_i v_i - (P^T A_sh z)_i + l_i)/m_i for every 1 <= i <= n, and P_ik = delta_{k,i+1} - delta_{k,i} gives
    the shape row v_{i+1} - v_i for every 1 <= i <= n - 1. In the statement's symbols; None if a step fails.

    Paper: eq:linear, eq:reduced.
    """
    S = shapes()
    n, P, Ash, M, V, z, v = N, S["P"], S["A_sh"], S["M"], S["V"], S["z"], S["v"]
    l = sp.MatrixSymbol("l", n, 1)
    At = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, n - 1), P], [-M.I * P.T * Ash, -M.I * V]])
    Bt = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, 1)], [M.I * l]])
    reduced = sp.BlockMatrix([[P * v], [M.I * (-V * v - P.T * Ash * z + l)]])
    if not matrix_zero(At * sp.BlockMatrix([[z], [v]]) + Bt - reduced, paper_facts(S)):
        return None
    m, mu, vv, w, ell = (sp.IndexedBase(name) for name in ("m", "mu", "v", "PtAz", "ell"))
    try:
        Vv = as_vector(lambda i: row_of(diagonal_entry(mu), lambda c: vv[c], i, n))       # (V v)_k, 1 <= k <= n
    except ValueError:
        return None
    vel = row_at(lambda i: row_of(lambda r, c: sp.KroneckerDelta(r, c) / m[c], lambda k: -Vv(k) - w[k] + ell[k], i, n),
                 lo=1, gap=0)
    shape = row_at(lambda i: row_of(p_entry, lambda c: vv[c], i, n), lo=1, gap=1)
    if vel is None or shape is None:
        return None
    i = sp.Symbol("i", integer=True)
    on = {m[i]: SYMBOLS["m_i"], mu[i]: SYMBOLS["mu_i"], vv[i]: SYMBOLS["v_i"], vv[i + 1]: SYMBOLS["v_next"],
          w[i]: SYMBOLS["PtAz_i"], ell[i]: SYMBOLS["ell_i"]}
    vel, shape = vel.xreplace(on), shape.xreplace(on)
    if vel.has(sp.Indexed) or shape.has(sp.Indexed):
        return None
    return vel, shape


def decide_linear(cfg: RunConfig, values) -> Decision:
    """Is A~(t) eta + B~(t), with the judged blocks (row i), the right-hand side of eq:reduced for viscous
    friction F = V(t) v?  Exact for each n of the n-range (symbolic masses, mu_i, generic L_i(t)), then for
    every n against the rows derived at symbolic size and symbolic index (:func:`general_n_linear`).

    Paper: eq:linear.
    """
    rng = random.Random(cfg.seed)
    scope = (f"{n_scope(cfg)}, symbolic masses, generic mu_i(t), L_i(t); general symmetric A_sh for n <= "
             f"{SYMBOLIC_ASH_MAX_N}, seeded SPD integer A_sh above")
    for n in n_range(cfg):
        d = _linear_rows_at(n, values, stiffness_for(n, rng), scope)
        if d is not None:
            return d
    finite = Decision(True, "A~ eta + B~ equals eq:reduced's right-hand side exactly, row by row", scope,
                      Strength.FINITE)
    derived = general_n_linear()
    if derived is None:
        return Decision(True, f"{finite.evidence}; no general-n argument: the symbolic-size derivation did not close",
                        scope, Strength.FINITE)
    velocity, shape = derived

    def exact_at(n0: int) -> bool | None:
        d = _linear_rows_at(n0, values, spd_integer_matrix(n0 - 1, random.Random(n0)), scope)
        return True if d is None else d.holds

    return decide_rows([("velocity row", values["shape_block"] + values["friction_block"] + values["forcing"], velocity),
                        ("shape row", values["shape_rate"], shape)],
                       argument=("block algebra at symbolic size n and rows at a symbolic index i (Kronecker-delta "
                                 "sums: M, V diagonal, P_ik = delta_{k,i+1} - delta_{k,i})"),
                       exact_at=exact_at, finite=finite, tested=n_range(cfg))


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


@witnesses.cached()
def general_n_trace(shift: int = 0) -> sp.Expr | None:
    """tr A~(t) for every n: the trace of the block matrix is the sum of its diagonal blocks' traces (sympy's
    block trace at symbolic size: tr 0 + tr(-M^-1 V)), and (M^-1 V)_ii = sum_k (delta_ik / m_k)(delta_ki mu_k) =
    mu_i / m_i at a symbolic index i (M, V diagonal). Returns -sum_{i=1}^n mu_i/m_i as a Sum over a symbolic
    range, or None if a step does not close. ``shift`` adds shift * I to the friction block (a wrong A~, the
    control of the tests).

    Paper: eq:linear_homogeneous, eq:linear.
    """
    S = shapes()
    P, Ash, M, V = S["P"], S["A_sh"], S["M"], S["V"]
    friction = -M.I * V + shift * sp.Identity(N) if shift else -M.I * V
    At = sp.BlockMatrix([[sp.ZeroMatrix(N - 1, N - 1), P], [-M.I * P.T * Ash, friction]])
    if sp.expand(sp.trace(At) + sp.Trace(M.I * V)) != 0:
        return None
    m, mu = sp.IndexedBase("m"), sp.IndexedBase("mu")
    diagonal = row_at(lambda i: row_of(lambda r, c: sp.KroneckerDelta(r, c) / m[c],
                                       lambda k: sp.KroneckerDelta(k, i) * mu[k], i, N), lo=1, gap=0)
    if diagonal is None:
        return None
    i = sp.Symbol("i", integer=True)
    return -sp.Sum(diagonal, (i, 1, N))


def check_liouville(cfg: RunConfig) -> Verdict:
    """Liouville: det Phi(T) = exp(int_0^T tr A~) = exp(-int_0^T sum mu_i/m_i); e^{-4} for ex:linear.

    Paper: eq:linear_homogeneous (a consequence used to cross-check the numerical monodromy).
    """
    bad = []
    for n in n_range(cfg):
        mu = viscous_coefficients(n)
        m = masses(n)
        trace, expected = liouville_trace(n), -sum(mu[i] / m[i] for i in range(n))
        if not is_zero(trace - expected):
            bad.append(n)
        else:  # the sum cancels on construction: the witness is the two sides as they are
            record_equal(trace, expected, note=f"tr A~ = -sum mu_i/m_i at n = {n}")
    general = general_n_trace()
    i = sp.Symbol("i", integer=True)
    m_i, mu_i = sp.IndexedBase("m"), sp.IndexedBase("mu")
    general_ok = general is not None and sp.expand((general + sp.Sum(mu_i[i] / m_i[i], (i, 1, N))).doit()) == 0
    model = ex_linear()
    mus = [law.viscous_coefficient() for law in model.friction]
    tr = -sum(mu_i / m_i for mu_i, m_i in zip(mus, model.masses))
    integral = sp.integrate(tr, (T, 0, model.period))
    det = sp.exp(integral)
    ok = not bad and det == sp.exp(-4)
    if det == sp.exp(-4):
        record_integral(tr, T, sp.Integer(0), model.period, sp.integrate(tr, T), integral, note="int_0^T tr A~ (ex:linear)")
        record_equal(integral, sp.Integer(-4), note="so det Phi(T) = e^-4")
    if general_ok and bad:
        return Verdict(Status.UNDETERMINED, n_scope(cfg), f"the symbolic-n trace and the exact trace at n = {bad} "
                       "disagree", strength=Strength.FINITE, details={"disagree_at_n": bad})
    scope = (f"symbolic n: block trace at symbolic size and (M^-1 V)_ii = mu_i/m_i at a symbolic index; and "
             f"{n_scope(cfg)} exactly (symbolic masses, generic mu_i(t)); ex:linear exactly" if general_ok else
             f"{n_scope(cfg)} (trace, symbolic masses, generic mu_i(t)); ex:linear exactly")
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope=scope,
        evidence=f"tr A~ = -sum mu_i/m_i; for ex:linear det Phi(1) = {det}" if ok else f"trace fails for n = {bad}, det {det}",
        printed=latex_eq(sp.Symbol(r"\det\Phi(T)"), sp.exp(sp.Integral(sp.Symbol(r"\operatorname{tr}\widetilde A"), (T, 0, sp.Symbol("T"))))),
        consequences="the numeric monodromy of ex:linear must have determinant e^{-4}.",
        details={"ex_linear_det": str(det)},
        strength=Strength.PROOF if general_ok and ok else Strength.FINITE,
    )


def _printed_linear() -> str:
    """eq:linear's A~(t), B~(t) rendered from matrix symbols."""
    N = notation()
    n, Mi = N["n"], N["M"].I
    At = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, n - 1), N["P"]], [-Mi * N["P"].T * N["Ash"], -Mi * N["V"]]])
    Bt = sp.BlockMatrix([[sp.ZeroMatrix(n - 1, 1)], [Mi * N["l"]]])
    return (latex_eq(sp.MatrixSymbol(r"\widetilde A", 2 * n - 1, 2 * n - 1), At) + r",\ "
            + latex_eq(sp.MatrixSymbol(r"\widetilde B", 2 * n - 1, 1), Bt))
