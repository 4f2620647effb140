"""Section 4's identities for every n: the two solutions (z, v), (zeta, w) of eq:reduced as matrices of
symbolic size n, the squared norms and inner products of the statements as 1 x 1 matrix expressions, and
the arguments the checks of :mod:`.s4_massera` run for symbolic n (with :mod:`.matrix_n`): eq:deriv1, eq:dotE
and E' along two solutions (check_dotE), d||v-w||_M^2/dt (check_psi_bound), the component identity and the
injectivity of P^T (check_conv_integral).

Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb, stmt:psi-bound, eq:doublereduced, eq:shape_comp_conv, eq:conv_integral.
"""

from __future__ import annotations

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.symbolic.algebra import n_range
from proofs_check.checks.symbolic.matrix_n import (
    Facts,
    ddt,
    diagonal_product_row,
    injective_by_induction,
    is_zero_given,
    linear_in,
    transpose_rows,
)
from proofs_check.checks.symbolic.matrix_n import N as MATRIX_N
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper.statement import SYMBOLS


@witnesses.cached(maxsize=1)
def two_state_matrices() -> dict:
    """Two states (z, v), (zeta, w) of eq:reduced as matrices of symbolic size n, the squared norms and inner
    products of SYMBOLS as 1 x 1 matrix expressions in them, and the rates: generic (v', w', z', zeta') and
    along eq:reduced (v' = M^-1(-F(v) - P^T A_sh z + l), z' = P v; w, zeta alike).

    Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb.
    """
    n = MATRIX_N
    M, A, P = sp.MatrixSymbol("M", n, n), sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("P", n - 1, n)
    v, w, vd, wd, Fv, Fw, l = (sp.MatrixSymbol(s, n, 1) for s in ("v", "w", "vd", "wd", "F(v)", "F(w)", "l"))
    z, zeta, zd, zetad = (sp.MatrixSymbol(s, n - 1, 1) for s in ("z", "zeta", "zd", "zetad"))
    dv, dz = v - w, z - zeta
    inner = {"nv_M": dv.T * M * dv, "nz_A": dz.T * A * dz, "nv": dv.T * dv, "ip_Mdv": (M * (vd - wd)).T * dv,
             "ip_Adz": (A * dz).T * (zd - zetad), "ip_F": (Fv - Fw).T * dv, "ip_PA": (P.T * A * dz).T * dv}
    flow = {vd: M.I * (-Fv - P.T * A * z + l), wd: M.I * (-Fw - P.T * A * zeta + l), zd: P * v, zetad: P * w}
    return {"inner": {SYMBOLS[k]: e for k, e in inner.items()}, "generic": {v: vd, w: wd, z: zd, zeta: zetad},
            "flow": flow, "along": {v: flow[vd], w: flow[wd], z: P * v, zeta: P * w},
            "facts": Facts((M, A), (), "M diagonal so M^T = M, A_sh^T = A_sh")}


#: what general_n_dotE runs, for the scope
DOTE_ARGUMENT = ("MatrixSymbol calculus of size n (Leibniz rule, M^T = M, A_sh^T = A_sh, M M^-1 = I, a scalar "
                 "equals its transpose)")


def general_n_dotE(v: dict) -> list[tuple[str, sp.MatrixExpr | None]]:
    """The three identities of check_dotE as matrix expressions of symbolic size n that must be 0 (None when a
    judged part is not of the shape the argument handles: dotE, kinetic and value linear in the inner products,
    E a function of ||v-w||_M^2 and ||z-zeta||_A^2).

    - eq:deriv1: <M(v'-w'), v-w> along eq:reduced minus the judged kinetic part;
    - eq:dotE: the chain rule dE/dt = E_a d||v-w||_M^2/dt + E_b d||z-zeta||_A^2/dt with the Leibniz rule on
      generic rates, minus the judged dotE;
    - eq:defE/eq:dotEb: the same along eq:reduced, minus the judged value.

    Paper: eq:defE, eq:dotE, eq:deriv1, eq:dotEb.
    """
    tm = two_state_matrices()
    inner = tm["inner"]
    a, b = SYMBOLS["nv_M"], SYMBOLS["nz_A"]
    E = v["E"]
    chain_ok = not (E.free_symbols - {a, b, SYMBOLS["n"]})

    def along(rates: dict) -> sp.MatrixExpr | None:
        if not chain_ok:
            return None
        return sp.MatAdd(sp.diff(E, a) * ddt(inner[a], rates), sp.diff(E, b) * ddt(inner[b], rates))

    def minus(lhs: sp.MatrixExpr | None, judged: sp.Expr) -> sp.MatrixExpr | None:
        rhs = linear_in(judged, inner)
        return None if lhs is None or rhs is None else lhs - rhs

    return [("eq:deriv1: <M(v'-w'), v-w> - kinetic", minus(inner[SYMBOLS["ip_Mdv"]].xreplace(tm["flow"]), v["kinetic"])),
            ("eq:dotE: d/dt E - dotE", minus(along(tm["generic"]), v["dotE"])),
            ("eq:defE/eq:dotEb: E' along two solutions - value", minus(along(tm["along"]), v["value"]))]


@witnesses.cached(maxsize=4)
def general_n_kinetic_rate(kinetic: sp.Expr) -> bool:
    """d||v-w||_M^2/dt = 2 ``kinetic`` (eq:deriv1's right-hand side, in ip_F and ip_PA) along two solutions of
    eq:reduced, for matrices of symbolic size n (Leibniz rule, M^T = M, A_sh^T = A_sh, M M^-1 = I): what
    stmt:psi-bound's proof uses, with eq:deriv1 as printed.

    Paper: stmt:psi-bound, eq:deriv1.
    """
    tm = two_state_matrices()
    rate = linear_in(2 * kinetic, tm["inner"])
    if rate is None:
        return False
    return is_zero_given(ddt(tm["inner"][SYMBOLS["nv_M"]], tm["along"]) - rate, tm["facts"])


def projection_entry() -> sp.Lambda:
    """P_ij = delta_{j,i+1} - delta_{j,i} (z_i = x_{i+1} - x_i), the model's P as a function of symbolic indices."""
    i, j = sp.symbols("i j", integer=True, positive=True)
    return sp.Lambda((i, j), sp.KroneckerDelta(j, i + 1) - sp.KroneckerDelta(j, i))


@witnesses.cached(maxsize=1)
def general_n_component_row() -> sp.Expr | None:
    """Row i of the difference of the two copies of eq:reduced for every n, in the statement symbols (m_i
    dvdot_i + dF_i + cpl_i), or None when a step does not close: the difference is M(v' - w') + (F(v) - F(w))
    + P^T A_sh (z - zeta) (l cancels; matrices of symbolic size n), and row i of M y is m_i y_i (Kronecker-delta
    sum, generic i); dF_i and cpl_i are by definition the rows of F(v) - F(w) and P^T A_sh (z - zeta).

    Paper: eq:doublereduced, eq:conv_integral.
    """
    tm = two_state_matrices()
    n = MATRIX_N
    M, A, P = sp.MatrixSymbol("M", n, n), sp.MatrixSymbol("A_sh", n - 1, n - 1), sp.MatrixSymbol("P", n - 1, n)
    v, w, vd, wd, Fv, Fw, l = (sp.MatrixSymbol(x, n, 1) for x in ("v", "w", "vd", "wd", "F(v)", "F(w)", "l"))
    z, zeta = sp.MatrixSymbol("z", n - 1, 1), sp.MatrixSymbol("zeta", n - 1, 1)
    difference = (M * vd + Fv + P.T * A * z - l) - (M * wd + Fw + P.T * A * zeta - l)
    if not is_zero_given(difference - (M * (vd - wd) + (Fv - Fw) + P.T * A * (z - zeta)), tm["facts"]):
        return None
    i = sp.Symbol("i", integer=True, positive=True)
    m, y = sp.IndexedBase("m", positive=True), sp.IndexedBase("y")
    if diagonal_product_row(m, y, i) != m[i] * y[i]:
        return None
    S = SYMBOLS
    return S["m_i"] * S["dvdot_i"] + S["dF_i"] + S["cpl_i"]


@witnesses.cached(maxsize=1)
def general_n_PT_injective() -> bool:
    """P^T y = 0 forces y = 0 for every n (:func:`matrix_n.injective_by_induction` on the rows of P^T y with the
    entries :func:`projection_entry`: row 1 is -y_1, the generic row k is y_{k-1} - y_k).

    Paper: eq:shape_comp_conv (P^T A_sh Theta -> 0 forces Theta -> 0, A_sh being invertible).
    """
    y = sp.IndexedBase("y")
    rows = transpose_rows(projection_entry(), y)
    return rows is not None and injective_by_induction(rows, y)


def entries_match(cfg: RunConfig) -> list[int]:
    """The n of the range where :func:`projection_entry` is not the model's P (a cross-check of the argument's P)."""
    e = projection_entry()
    return [n for n in n_range(cfg)
            if sp.Matrix(n - 1, n, lambda i, j: e(i + 1, j + 1)) != sp.Matrix(projection_matrix(n))]


#: what the general-n arguments of check_conv_integral run, for the scope
CONV_ARGUMENT = ("the difference of the two copies as matrices of symbolic size n and (M y)_i = m_i y_i (Kronecker-delta "
                 "sum, generic i); P^T injective by induction on its rows (row 1: -y_1, generic row k: y_{k-1} - y_k)")
