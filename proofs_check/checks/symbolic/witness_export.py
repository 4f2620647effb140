"""sympy expressions as witnesses (proofs_check.witnesses): what a symbolic check's zero tests and
refutations export for the re-checker.

An expression becomes a string in the safe syntax the re-checker parses (``sympy.sstr`` with full
precision: integers, rationals as ``p/q``, names, ``+ - * / **`` and calls of ``cos``, ``sin``, ``sqrt``,
``exp``, ``log``). What the re-checker should treat as an independent unknown is replaced by a name first:
generic functions of the paper (F_1(t, v_1), L_1(t)), their derivatives and any other sympy object the
re-checker has no rule for; ``atoms`` keeps what each name stands for.

Paper: every claim whose check decides by an exact zero test or an exact counterexample.
"""

from __future__ import annotations

import keyword
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import sympy as sp

from proofs_check import witnesses
from proofs_check.witnesses import Witness

#: the functions the re-checker evaluates and reduces (the rest become opaque names)
KNOWN_FUNCTIONS = {sp.cos: "cos", sp.sin: "sin", sp.exp: "exp", sp.log: "log", sp.Abs: "Abs"}

#: an expression larger than this (sympy count_ops) is not exported: printing it costs more than the
#: check (it is counted as omitted)
MAX_EXPORT_OPS = 4000


def _opaque(expr: sp.Expr) -> bool:
    """A subexpression the re-checker must see as one unknown."""
    if isinstance(expr, (sp.Derivative, sp.Subs, sp.core.function.AppliedUndef)):
        return True
    if isinstance(expr, sp.Function) and type(expr) not in KNOWN_FUNCTIONS:
        return True
    return isinstance(expr, (sp.MatrixExpr, sp.Indexed, sp.Sum, sp.Product, sp.Integral, sp.Piecewise,
                             sp.core.relational.Relational, sp.KroneckerDelta))


@dataclass(frozen=True)
class Exported:
    """An expression as the re-checker reads it: ``text``, what each opaque name stands for (``atoms``), the
    names assumed positive, and the sympy subexpression each opaque name replaced."""

    text: str
    atoms: dict[str, str]
    positive: list[str]
    integer: list[str]
    replaced: dict[sp.Basic, str]
    #: every unknown of ``text`` (the names a point must give a value to)
    names: frozenset[str] = frozenset()

    @property
    def opaque(self) -> bool:
        """Does the text hold opaque names (generic functions, objects the re-checker has no rule for)?"""
        return any(name.startswith("_a") for name in self.atoms)


def exportable(expr: sp.Basic) -> Exported | None:
    """``expr`` in the re-checker's syntax, or None when it holds floats or is too large to export."""
    if not isinstance(expr, sp.Expr) or expr.atoms(sp.Float):
        return None
    if sp.count_ops(expr) > MAX_EXPORT_OPS:
        return None
    if any(str(s).startswith(("_a", "_s", "_i")) for s in expr.free_symbols):
        return None  # a user symbol that collides with the generated names
    atoms: dict[str, str] = {}
    mapping: dict[sp.Basic, sp.Symbol] = {}
    # symbols whose names are not Python names (LaTeX ones such as \hat{\mu}) get one, with their assumptions
    # (and Python's keywords, such as lambda, which the re-checker's parser refuses as names)
    renamed = {s: sp.Symbol(f"_s{i}", **s.assumptions0)
               for i, s in enumerate(sorted((s for s in expr.free_symbols
                                             if not str(s).isidentifier() or keyword.iskeyword(str(s))), key=str))}
    if renamed:
        atoms.update({str(v): str(k) for k, v in renamed.items()})
        mapping.update(renamed)
        expr = expr.xreplace(renamed)

    def walk(e: sp.Basic) -> sp.Basic:
        if _opaque(e):
            if e not in mapping:
                # an indexed unknown (m[k]) is a plain unknown with its assumptions; other opaque objects
                # (generic functions, derivatives) are unknowns the re-checker knows nothing of
                indexed = isinstance(e, sp.Indexed)
                mapping[e] = sp.Symbol(f"_i{len(mapping)}" if indexed else f"_a{len(mapping)}",
                                       **({"positive": True} if indexed and e.is_positive else {}))
                atoms[str(mapping[e])] = sp.sstr(e)
            return mapping[e]
        if e.is_Atom or not e.args:
            return e
        return e.func(*(walk(a) for a in e.args), evaluate=False)

    walked = walk(expr)
    text = sp.sstr(walked, full_prec=True, order="none")
    positive = sorted(str(s) for s in walked.free_symbols if s.is_positive)
    integer = sorted(str(s) for s in walked.free_symbols if s.is_integer)
    return Exported(text, atoms, positive, integer, {k: str(v) for k, v in mapping.items()},
                    frozenset(str(s) for s in walked.free_symbols))


def record_zero(expr: sp.Basic, note: str = "") -> None:
    """Record that ``expr`` was found identically 0 (an ``identity`` witness), if a recording is open."""
    if not witnesses.active():
        return
    exported = exportable(expr)
    if exported is None:
        witnesses.record(Witness("identity-unexported", {"why": "floats or over the export size", "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "equals": "0", "positive": exported.positive,
                            "integer": exported.integer}
    if exported.atoms:
        data["atoms"] = exported.atoms
    if note:
        data["note"] = note
    witnesses.record(Witness("identity", data))


def record_counterexample(expr: sp.Basic, point: Mapping[sp.Basic, sp.Basic], value: sp.Basic,
                          note: str = "") -> None:
    """Record that ``expr`` at the exact ``point`` (each free symbol and generic function of it -> a rational)
    is ``value`` != 0 (a ``counterexample`` witness); the value is kept to 30 digits, so that a moved point
    is seen."""
    if not witnesses.active():
        return
    exported = exportable(sp.sympify(expr))
    at: dict[str, str] = {}
    if exported is not None:
        for key, val in point.items():
            name = exported.replaced.get(key, str(key))
            v = sp.sympify(val)
            if v.is_Rational:
                at[name] = sp.sstr(v)
            elif v.is_number and not v.atoms(sp.Float):  # an exact constant such as pi/4
                ev = exportable(v)
                if ev is not None and not ev.atoms:
                    at[name] = ev.text
    if exported is None or not at or not exported.names <= set(at):
        witnesses.record(Witness("counterexample-unexported", {"why": "floats, size, an inexact point or unknowns "
                                                                      "(a function the re-checker lacks) it does "
                                                                      "not fix", "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "point": at, "value": sp.sstr(sp.N(value, 30))}
    if exported.atoms:
        data["atoms"] = exported.atoms
    if note:
        data["note"] = note
    witnesses.record(Witness("counterexample", data))


def _matrix_text(e: sp.Basic, names: dict[str, str]) -> str | None:
    """A matrix expression in the re-checker's non-commutative syntax (T(X), inv(X), products in order)."""
    def sub(a: sp.Basic) -> str | None:
        t = _matrix_text(a, names)
        return None if t is None else f"({t})"

    if isinstance(e, sp.MatrixSymbol):
        name = str(e.name)
        if name not in names:  # a safe name (F(v), \mathbb{M} are not Python names), and the shape
            safe = name if name.isidentifier() and name not in ("T", "inv") and not name.startswith("_m") \
                else f"_m{len(names)}"
            names[name] = f"{safe}|{sp.sstr(e.shape[0])}|{sp.sstr(e.shape[1])}"
        return names[name].split("|")[0]
    if isinstance(e, sp.ZeroMatrix):
        return "0"
    if isinstance(e, sp.Identity):
        return "1"
    if isinstance(e, (sp.MatAdd, sp.MatMul)):
        parts = [sub(a) for a in e.args]
        if any(p is None for p in parts):
            return None
        return (" + " if isinstance(e, sp.MatAdd) else "*").join(p for p in parts if p is not None)
    if isinstance(e, sp.Transpose):
        inner = _matrix_text(e.arg, names)
        return None if inner is None else f"T({inner})"
    if isinstance(e, sp.Inverse) or (isinstance(e, sp.MatPow) and e.exp == -1):
        inner = _matrix_text(e.args[0], names)
        return None if inner is None else f"inv({inner})"
    if isinstance(e, sp.MatPow) and e.exp.is_Integer and e.exp > 0:
        inner = sub(e.base)
        return None if inner is None else f"{inner}**{int(e.exp)}"
    if isinstance(e, sp.Expr) and not isinstance(e, sp.MatrixExpr):
        if e.atoms(sp.Float) or any(not str(s).isidentifier() for s in e.free_symbols):
            return None
        if e.atoms(sp.Function) or any(not (p.exp.is_Integer and p.base.is_Symbol) for p in e.atoms(sp.Pow)):
            return None  # scalars: polynomials in names, and integer powers of single names (1/m)
        return sp.sstr(e, order="none")
    return None


def record_matrix_zero(expr: sp.Basic, *, symmetric: tuple[str, ...] = (), annihilates: tuple[tuple[str, str], ...] = (),
                       note: str = "", unexpressed_facts: bool = False,
                       commutes: tuple[tuple[sp.MatrixSymbol, sp.MatrixExpr], ...] = ()) -> None:
    """Record that the matrix expression ``expr`` (MatrixSymbols of symbolic size) is 0 given the facts: the names
    in ``symmetric`` are symmetric, each pair (X, Y) of ``annihilates`` has X Y = 0, each pair (X, W) of
    ``commutes`` (a matrix name and a product) has X W = W X (a ``matrix-identity``)."""
    if not witnesses.active() or expr == 0 or getattr(expr, "is_ZeroMatrix", False):
        return  # a literal zero (sympy's constructors cancelled it) carries no argument
    if unexpressed_facts:  # the zero test used a fact the witness cannot state: the witness would be false
        witnesses.record(Witness("matrix-identity-unexported", {"why": "a fact outside the witness syntax (only "
                                                                       "X^T = X, X Y = 0 and X W = W X are stated)", "note": note}))
        return
    names: dict[str, str] = {}
    text = _matrix_text(expr, names)
    commuting = [(_matrix_text(x, names), _matrix_text(w, names)) for x, w in commutes]
    if text is None or any(x is None or w is None for x, w in commuting):
        witnesses.record(Witness("matrix-identity-unexported", {"why": "a matrix expression outside the re-checker's "
                                                                       "syntax", "note": note}))
        return
    safe = {name: v.split("|")[0] for name, v in names.items()}
    data: dict[str, Any] = {"expr": text, "matrices": sorted(safe.values()),
                            "symmetric": sorted(safe[x] for x in symmetric if x in safe),
                            "annihilates": [[safe[a], safe[b]] for a, b in annihilates if a in safe and b in safe],
                            "shapes": {v.split("|")[0]: v.split("|")[1:] for v in names.values()}}
    if commuting:
        data["commutes"] = [list(pair) for pair in commuting]
    renamed = {v: k for k, v in safe.items() if k != v}
    if renamed:
        data["atoms"] = renamed
    if note:
        data["note"] = note
    witnesses.record(Witness("matrix-identity", data))


def record_sign(expr: sp.Basic, sign: int, note: str = "") -> None:
    """Record that the exact real constant ``expr`` has the sign ``sign`` (-1, 0, 1): a ``sign`` witness."""
    if not witnesses.active():
        return
    exported = exportable(sp.sympify(expr))
    if exported is None or exported.opaque or exported.positive or sp.sympify(expr).free_symbols:
        witnesses.record(Witness("sign-unexported", {"why": "floats, size, unknowns or atoms outside the syntax",
                                                     "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "sign": int(sign)}
    if note:
        data["note"] = note
    witnesses.record(Witness("sign", data))


def record_equal(lhs: sp.Basic, rhs: sp.Basic, note: str = "") -> None:
    """Record that ``lhs`` = ``rhs`` identically: the ``identity`` witness lhs - rhs, the two sides printed as
    they are (not subtracted by sympy first, which may cancel them to a literal 0 that says nothing)."""
    if not witnesses.active():
        return
    record_zero(sp.Add(lhs, sp.Mul(-1, rhs, evaluate=False), evaluate=False), note)


def record_integral(integrand: sp.Expr, variable: sp.Symbol, lower: sp.Expr, upper: sp.Expr,
                    antiderivative: sp.Expr, value: sp.Expr, note: str = "") -> None:
    """Record int_lower^upper integrand d(variable) = value with its antiderivative (an ``integral`` witness)."""
    if not witnesses.active():
        return
    given = {"integrand": integrand, "antiderivative": antiderivative, "value": value, "lower": lower, "upper": upper}
    # the parts are exported one by one, so names that are not Python names get one name for all of them
    # first (exporting each alone would call two different LaTeX symbols both _s0)
    symbols = set().union(*(sp.sympify(e).free_symbols for e in given.values())) | {variable}
    if any(str(x).startswith("_q") for x in symbols):
        witnesses.record(Witness("integral-unexported", {"why": "a name that collides with the export's", "note": note}))
        return
    shared = {x: sp.Symbol(f"_q{i}", **x.assumptions0) for i, x in enumerate(sorted(
        (x for x in symbols if not str(x).isidentifier() or keyword.iskeyword(str(x))), key=str))}
    given = {name: sp.sympify(e).xreplace(shared) for name, e in given.items()}
    variable = shared.get(variable, variable)
    parts = {name: exportable(e) for name, e in given.items()}
    if any(p is None or p.opaque for p in parts.values()):
        witnesses.record(Witness("integral-unexported", {"why": "floats, size or atoms outside the syntax",
                                                         "note": note}))
        return
    symbols = set().union(*(e.free_symbols for e in given.values()))
    data: dict[str, Any] = {name: p.text for name, p in parts.items() if p is not None}
    if shared:
        data["atoms"] = {str(v): str(k) for k, v in shared.items()}
    data.update(variable=str(variable), positive=sorted(str(s) for s in symbols if s.is_positive),
                integer=sorted(str(s) for s in symbols if s.is_integer))
    if note:
        data["note"] = note
    witnesses.record(Witness("integral", data))


def record_nonnegative(expr: sp.Basic, *, strict: bool = False, note: str = "") -> None:
    """Record that ``expr`` is >= 0 (> 0 when ``strict``) for all values of its names, which are assumed
    positive or, those listed in ``nonnegative``, >= 0 (a ``nonnegative`` witness: sympy decided it from the
    assumptions)."""
    if not witnesses.active():
        return
    exported = exportable(sp.sympify(expr))
    if exported is None or exported.opaque:
        witnesses.record(Witness("nonnegative-unexported", {"why": "floats, size or atoms outside the syntax",
                                                            "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "strict": bool(strict), "positive": exported.positive}
    zero_too = sorted(exported.replaced.get(s, str(s)) for s in sp.sympify(expr).free_symbols
                      if s.is_nonnegative and not s.is_positive)
    if zero_too:
        data["nonnegative"] = zero_too
    if note:
        data["note"] = note
    witnesses.record(Witness("nonnegative", data))


def record_integer_zero(expr: sp.Basic, note: str = "") -> None:
    """Record that ``expr`` is 0 for every integer value of its integer symbols (sin(pi (2h + 1/2)) - 1): an
    ``integer-identity`` witness. Pass it unevaluated (``evaluate=False``): sympy's own evaluation of
    sin(pi (2h + 1/2)) to 1 would leave a literal 0 that says nothing."""
    if not witnesses.active():
        return
    exported = exportable(expr)
    if exported is None or exported.opaque:
        witnesses.record(Witness("integer-identity-unexported", {"why": "floats, size or opaque atoms", "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "equals": "0", "positive": exported.positive,
                            "integer": exported.integer}
    if note:
        data["note"] = note
    witnesses.record(Witness("integer-identity", data))


def record_limit(expr: sp.Expr, variable: sp.Symbol, value: sp.Expr, note: str = "") -> None:
    """Record lim_{variable -> +oo} expr = value (oo or -oo): a ``limit`` witness."""
    if not witnesses.active():
        return
    exported = exportable(sp.sympify(expr))
    if exported is None or exported.opaque or value not in (sp.oo, -sp.oo):
        witnesses.record(Witness("limit-unexported", {"why": "floats, size, opaque atoms or a finite limit",
                                                      "note": note}))
        return
    data: dict[str, Any] = {"expr": exported.text, "variable": str(variable), "value": str(value),
                            "positive": exported.positive}
    if note:
        data["note"] = note
    witnesses.record(Witness("limit", data))


def record_sine_zero(angle: sp.Expr, integer: Iterable[sp.Symbol], note: str = "") -> None:
    """Record that sin(``angle``) = 0, the angle pi times an integer polynomial in the names ``integer`` (a
    ``sine-zero`` witness), if a recording is open."""
    if not witnesses.active():
        return
    exported = exportable(sp.sympify(angle))
    if exported is None or exported.opaque:
        witnesses.record(Witness("sine-zero-unexported", {"why": "floats, size or atoms outside the syntax",
                                                          "note": note}))
        return
    witnesses.record(Witness("sine-zero", {"angle": exported.text, "integer": sorted(map(str, integer)),
                                           **({"note": note} if note else {})}))
