"""A crawler model as printable data: its parameters as text and as ``sympy.latex``, its reduced system.

One description serves ``verify model`` (its JSON and terminal output) and the per-model report: the
formulas are ``sympy.latex`` of the model's own expressions, the explicit reduced equations
``sympy.simplify`` of the right-hand side that the dynamics integrates.

Paper: eq:2n_system, eq:reduced.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from proofs_check.model import CrawlerModel

#: the per-model report writes the reduced equations explicitly up to this n; beyond, the general
#: form eq:reduced only (the explicit equations of a long chain fill pages and say nothing new)
EXPLICIT_MAX_N = 8
#: ``verify model`` prints them up to this n (simplifying 2n - 1 equations stays under a second)
CLI_EXPLICIT_MAX_N = 12


def general_form_latex(n: int) -> list[str]:
    """eq:reduced in matrix form, from sympy.latex of matrix symbols of the right shapes.

    Paper: eq:reduced.
    """
    z = sp.MatrixSymbol("z", n - 1, 1)
    v = sp.MatrixSymbol("v", n, 1)
    P = sp.MatrixSymbol("P", n - 1, n)
    M = sp.MatrixSymbol(r"\mathbb{M}", n, n)
    A = sp.MatrixSymbol(r"\Ash", n - 1, n - 1)
    F = sp.MatrixSymbol("F(t, v)", n, 1)
    ell = sp.MatrixSymbol(r"\ell(t)", n, 1)
    zdot = sp.MatrixSymbol(r"\dot{z}", n - 1, 1)
    vdot = sp.MatrixSymbol(r"\dot{v}", n, 1)
    first = sp.Eq(zdot, P * v, evaluate=False)
    second = sp.Eq(sp.MatAdd(M * vdot, F, P.T * A * z, -ell, evaluate=False), sp.ZeroMatrix(n, 1), evaluate=False)
    return [sp.latex(first, order="none"), sp.latex(second, order="none")]


#: simplify only right-hand sides this small, with constants this moderate: sympy's simplify factors
#: integers and expands trigonometric nestings, which takes tens of seconds on ``stiffness = 1e299``
#: or ten nested sines, and shows nothing a reader needs there
TIDY_MAX_OPS = 200
TIDY_MAX_CONSTANT = 10**15


def _tidy(expr: sp.Expr) -> sp.Expr:
    """``sympy.simplify(expr)`` when that is cheap (see TIDY_MAX_OPS), else ``expr`` as it is."""
    big = any(abs(a) > TIDY_MAX_CONSTANT for a in expr.atoms(sp.Number) if a.is_finite)
    if big or sp.count_ops(expr) > TIDY_MAX_OPS:
        return expr
    return sp.simplify(expr)


def describe_model(model: CrawlerModel, *, explicit_max_n: int = EXPLICIT_MAX_N) -> dict[str, Any]:
    """The model's data as JSON-ready values, each formula also as ``<key>_latex``, the general form of
    eq:reduced, and for n <= ``explicit_max_n`` its explicit equations (``reduced_system``: state name ->
    right-hand side; ``reduced_system_latex``: one equation each).

    Paper: eq:2n_system, eq:reduced.
    """
    n = model.n
    out: dict[str, Any] = {
        "name": model.name, "description": model.description, "n": n,
        "period": str(model.period), "period_latex": sp.latex(model.period),
        "masses": [str(m) for m in model.masses], "masses_latex": [sp.latex(m) for m in model.masses],
        "stiffness": (str(model.stiffness) if model.scalar_stiffness
                      else [[str(e) for e in row] for row in model.stiffness.tolist()]),
        "stiffness_latex": (sp.latex(model.stiffness) + r"\, I" if model.scalar_stiffness
                            else sp.latex(sp.Matrix(model.stiffness))),
        "friction": [str(law.expr) for law in model.friction],
        "friction_latex": [sp.latex(law.expr) for law in model.friction],
        "reduced_general_latex": general_form_latex(n),
    }
    if model.rest_length_template is None:
        out["rest_lengths"] = [str(L) for L in model.rest_lengths]
        out["rest_lengths_latex"] = [sp.latex(L) for L in model.rest_lengths]
    else:
        out["rest_lengths"] = {"template": str(model.rest_length_template)}
        out["rest_lengths_latex"] = [sp.latex(model.rest_length_template)]
    if model.initial is not None:
        out["initial"] = {"x": [float(x) for x in model.initial.x], "v": [float(v) for v in model.initial.v]}
    if n <= explicit_max_n:
        state, rhs = model.reduced_system()
        simplified = [_tidy(e) for e in rhs]
        out["reduced_system"] = {str(s): str(e) for s, e in zip(state, simplified)}
        out["reduced_system_latex"] = [sp.latex(sp.Eq(sp.Symbol(rf"\dot{{{sp.latex(s)}}}"), e))
                                       for s, e in zip(state, simplified)]
    return out
