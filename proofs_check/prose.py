"""How checks write mathematics and values into the evidence a report shows.

A formula that a check computed goes into its evidence as ``$<sympy.latex of it>$``: the reports
typeset it (MathJax in REPORT.md, math mode in report.tex), and no sympy syntax (``**``, ``Abs(``,
``Derivative(``) reaches a reader. A truth value is said in words chosen by the check ("yes"/"no",
"found"/"not found"), never as ``True``/``False``.
"""

from __future__ import annotations

from typing import Any

import sympy as sp


def tex(expr: Any) -> str:
    """``$latex$`` of a sympy expression (or anything sympify accepts), on one line.

    Derivatives of functions of t print as dots (``\\dot{z}_{1}``) and the function's argument is
    dropped, as the paper writes them.
    """
    expr = sp.sympify(expr)
    t = sp.Symbol("t", real=True)
    reps = {}
    for d in expr.atoms(sp.Derivative):
        f = d.expr
        if isinstance(f, sp.core.function.AppliedUndef) and d.variables == (t,) * len(d.variables) and len(d.variables) <= 2:
            name = f.func.__name__
            base, _, index = name.partition("_") if "_" in name else (name.rstrip("0123456789"), "", name[len(name.rstrip("0123456789")):])
            dots = r"\dot" if len(d.variables) == 1 else r"\ddot"
            sym = rf"{dots}{{{base}}}" + (f"_{{{index}}}" if index else "")
            reps[d] = sp.Symbol(sym)
    expr = expr.xreplace(reps) if reps else expr
    funcs = {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef) if f.args == (t,)}
    expr = expr.xreplace(funcs) if funcs else expr
    return "$" + " ".join(sp.latex(expr).split()) + "$"


def said(flag: bool | None, yes: str = "yes", no: str = "no", unknown: str = "undecided") -> str:
    """A truth value in words: ``yes`` for True, ``no`` for False, ``unknown`` for None."""
    return unknown if flag is None else yes if flag else no
