"""The paper's symbolic objects, shared by the symbolic checks of every section.

The projection P, A = P^T A_sh P, l(t), symbolic masses, friction and stiffness for a given n,
the ranges of n the finite checks loop over, and the zero test every identity uses.

Paper: eq:massmatrix, hyp:A5, eq:Aenergy.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import sympy as sp

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic.witness_export import record_counterexample, record_zero
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import Judged
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS
from proofs_check.symbols import T

#: smallest n_max the concrete loops accept: every loop over n covers 2..12 at least (a cross-check of the
#: general-n arguments, and the finite range where none exists)
MIN_N_MAX = 12


#: fully symbolic symmetric A_sh up to this n in the structure checks; beyond, a seeded SPD integer
#: matrix (the identities are linear in A_sh, so the symbolic range already covers the structure)
SYMBOLIC_ASH_MAX_N = 6


# ---------------------------------------------------------------------- shared helpers
def n_range(cfg: RunConfig) -> range:
    """The concrete chain lengths n = 2..max(cfg.n_max, 12) of every concrete-n loop."""
    return range(2, max(cfg.n_max, MIN_N_MAX) + 1)


def n_scope(cfg: RunConfig) -> str:
    """'n = 2..N' for scope strings."""
    r = n_range(cfg)
    return f"n = {r.start}..{r.stop - 1}"


def is_zero(expr: sp.Basic) -> bool:
    """Exact zero test: expand (decisive for polynomials), then cancel (rational functions), then simplify.
    An expression found 0 is recorded as an ``identity`` witness (when a check's recording is open)."""
    if isinstance(expr, sp.MatrixBase):
        return all(is_zero(e) for e in expr)
    e = sp.expand(expr)
    zero = e == 0 or sp.cancel(sp.together(e)) == 0 or sp.simplify(e) == 0
    if zero and expr != 0:
        record_zero(expr)  # the identity, for the independent re-checker (proofs_check.recheck)
    return bool(zero)


def stiffness_for(n: int, rng: random.Random) -> sp.Matrix:
    """A_sh for the n-block checks: general symmetric symbols up to SYMBOLIC_ASH_MAX_N, a seeded SPD
    integer matrix above (the identities are linear in A_sh)."""
    return symmetric_symbols(n - 1) if n <= SYMBOLIC_ASH_MAX_N else spd_integer_matrix(n - 1, rng)


def failing_n(cfg: RunConfig, residual: Callable[[int, sp.Matrix], sp.Matrix]) -> list[int]:
    """The n in n_range(cfg) for which ``residual(n, A_sh)`` is not exactly zero (A_sh from stiffness_for)."""
    rng = random.Random(cfg.seed)
    return [n for n in n_range(cfg) if not is_zero(residual(n, stiffness_for(n, rng)))]


def symmetric_symbols(q: int, name: str = "a") -> sp.Matrix:
    """A general symmetric q x q matrix of real symbols a_ij = a_ji (A_sh in hyp:A5)."""
    syms = {}
    for i in range(q):
        for j in range(i, q):
            syms[(i, j)] = sp.Symbol(f"{name}{i + 1}_{j + 1}", real=True)
    return sp.Matrix(q, q, lambda i, j: syms[(min(i, j), max(i, j))])


def spd_integer_matrix(q: int, rng: random.Random) -> sp.Matrix:
    """A seeded symmetric positive-definite integer matrix R^T R + I (a concrete non-scalar A_sh)."""
    R = sp.Matrix(q, q, lambda i, j: rng.randint(-3, 3))
    return R.T * R + sp.eye(q)


def masses(n: int) -> tuple[sp.Symbol, ...]:
    """Positive mass symbols m_1..m_n (eq:massmatrix)."""
    return sp.symbols(f"m1:{n + 1}", positive=True)


def functions_of_t(prefix: str, count: int) -> sp.Matrix:
    """Column of generic functions prefix_1(t)..prefix_count(t)."""
    return sp.Matrix([sp.Function(f"{prefix}{i + 1}", real=True)(T) for i in range(count)])


def friction_functions(v: sp.Matrix) -> sp.Matrix:
    """F(t, v) = (F_1(t, v_1), ..., F_n(t, v_n)) with undefined functions F_i (hyp:A1)."""
    return sp.Matrix([sp.Function(f"F{i + 1}", real=True)(T, v[i]) for i in range(len(v))])


def ones(n: int) -> sp.Matrix:
    """The vector 1_n."""
    return sp.ones(n, 1)


def latex_eq(lhs: sp.Basic, rhs: sp.Basic) -> str:
    """sympy.latex of the equation lhs = rhs (evaluate=False keeps both sides visible)."""
    return sp.latex(sp.Eq(lhs, rhs, evaluate=False))


def notation() -> dict[str, sp.Basic]:
    """The paper's objects as matrix symbols of symbolic size n, for rendering printed statements with
    sympy.latex (x, v, z, L, l, F, P, A_sh, M, B, Psi and their time derivatives)."""
    n = sp.Symbol("n", integer=True, positive=True)
    ms = sp.MatrixSymbol
    return {
        "n": n, "x": ms("x", n, 1), "v": ms("v", n, 1), "w": ms("w", n, 1), "z": ms("z", n - 1, 1),
        "zeta": ms(r"\zeta", n - 1, 1), "L": ms("L", n - 1, 1), "l": ms(r"\ell", n, 1), "F": ms("F", n, 1),
        "Fw": ms("F_w", n, 1), "P": ms("P", n - 1, n), "Ash": ms(r"\mathbb{A}_{\mathrm{sh}}", n - 1, n - 1),
        "A": ms(r"\mathbb{A}", n, n), "M": ms(r"\mathbb{M}", n, n), "B": ms(r"\mathbb{B}", n - 1, n - 1),
        "Psi": ms(r"\Psi", n - 1, 1), "V": ms(r"\mathbb{V}", n, n), "one": ms(r"\mathbb{1}", n, 1),
        "xd": ms(r"\dot x", n, 1), "vd": ms(r"\dot v", n, 1), "wd": ms(r"\dot w", n, 1),
        "zd": ms(r"\dot z", n - 1, 1), "zdd": ms(r"\ddot z", n - 1, 1), "xdd": ms(r"\ddot x", n, 1),
        "gradE": ms(r"\nabla_x\mathcal{E}", n, 1), "Phi": ms(r"\Phi", 2 * n, 1), "g": sp.Symbol("g"),
    }


def paper_A(Ash: sp.Matrix) -> sp.Matrix:
    """A = P^T A_sh P (Section 2)."""
    P = projection_matrix(Ash.shape[0] + 1)
    return P.T * Ash * P


def paper_l(Ash: sp.Matrix, L: sp.Matrix) -> sp.Matrix:
    """l(t) = P^T A_sh L(t) (eq:Aenergy)."""
    return projection_matrix(Ash.shape[0] + 1).T * Ash * L


# ---------------------------------------------------------------------- eq:2n_system, eq:reduced
def phi(x: sp.Matrix, v: sp.Matrix, m: tuple, Ash: sp.Matrix, L: sp.Matrix) -> sp.Matrix:
    """Phi(t, x, v) of eq:2n_system."""
    Minv = sp.diag(*[1 / mi for mi in m])
    return sp.Matrix.vstack(v, -Minv * friction_functions(v) - Minv * paper_A(Ash) * x + Minv * paper_l(Ash, L))


def judged_or_printed(statement, claim_id: str):
    """The statement a check judges: ``statement`` when it has parts, else ``claim_id``'s as printed (a check
    shared with a claim that has no parts of its own, or called without a statement)."""
    if statement is not None and statement.statement.parts:
        return statement
    return Judged(paper_statement(claim_id))


def at_component(expr: sp.Expr, i: int, **vectors) -> sp.Expr:
    """A judged row formula (statement symbols m_i, v_i, F_i, ...) at row i (0-based): each statement symbol
    ``name`` given in ``vectors`` replaced by vectors[name][i]; ``v_next`` by vectors["v_next"][i + 1]."""
    on = {SYMBOLS[name]: (vec[i + 1] if name == "v_next" else vec[i]) for name, vec in vectors.items()}
    return expr.xreplace(on)


def _certainly_nonzero(value: sp.Expr) -> bool:
    """True when the constant ``value`` is signed by a certified ball (inequalities.ball_sign): a residual
    as small as e^-60 at a point is a witness, which 30 digits cannot show."""
    from proofs_check.checks.symbolic.inequalities import ball_sign

    value = value.doit() if value.has(sp.Integral) else value   # an integral of a constant (a generic v_i)
    return bool(value.is_number) and not value.free_symbols and ball_sign(value) in (-1, 1)


def row_witness(residual: sp.Expr) -> dict:
    """A point where ``residual`` (in symbols and generic functions of t) is certainly nonzero: symbols and
    functions at small distinct integers, t = 1/3; nonzero above 1e-20 at 30 digits, or signed by a certified
    ball. Empty if none of the tried points shows it."""
    residual = sp.sympify(residual)
    atoms = sorted(residual.free_symbols - {T}, key=str)
    for shift in (1, 2, 5):
        # derivatives first (innermost), then the generic functions whose arguments they were, then symbols
        e, on_f = residual, {}
        for kind in (sp.Derivative, sp.core.function.AppliedUndef):
            while (found := sorted(e.atoms(kind), key=lambda a: (sp.count_ops(a), str(a)))):
                f = found[0]
                on_f[f] = sp.Integer(len(on_f) + shift + 3)
                e = e.xreplace({f: on_f[f]})
        # signs alternate, except where the symbol's assumptions (a mass, mu_i) ask for a positive value
        point = {a: sp.Integer((i + shift) * (1 if a.is_nonnegative else (-1) ** i)) for i, a in enumerate(atoms)}
        exact = e.xreplace(point).subs(T, sp.Rational(1, 3))
        val = sp.N(exact, 30)
        if val.is_number and (abs(val) > 1e-20 or _certainly_nonzero(exact)):
            record_counterexample(residual, {**on_f, **point, T: sp.Rational(1, 3)}, val)
            return {**{str(k): str(v) for k, v in point.items()}, **{str(k): str(v) for k, v in on_f.items()},
                    "value": float(val)}
    return {}


def residual_or_witness(residual: sp.Expr) -> tuple[bool | None, dict]:
    """Is ``residual`` identically 0?  (True, {}) when exactly zero (:func:`is_zero`), (False, witness) at a point
    where it is clearly nonzero (:func:`row_witness`), (None, {}) when sympy cannot simplify it and it vanishes
    at every tried point."""
    # a witness first: it is certain where found, and cheap, while is_zero's simplify of a false revision's
    # residual (eq:linear with a factor 1 + e^-60) is the slow part
    wit = row_witness(residual)
    if wit:
        return False, wit
    return (True, {}) if is_zero(residual) else (None, {})


def residual_decision(residual: sp.Expr, *, failed: str, scope: str, strength, where: dict):
    """None when ``residual`` is identically 0; else the Decision: ``fails`` (``failed``, with ``where`` and a
    witness point as the counterexample) or ``undetermined`` when sympy cannot simplify a residual that vanishes
    at every tried point."""
    ok, wit = residual_or_witness(residual)
    if ok:
        return None
    if ok is None:
        return Decision(None, f"{failed.split(':')[0]}: sympy cannot simplify the residual (only its floating-point samples are 0)", scope,
                        strength)
    return Decision(False, failed, scope, strength, {**where, **wit})
