"""Example ex:linear: eq:example's system against eqcrawl with the example's data, and its half-period
symmetry (stmt:ex-linear-half-period).

Paper: ex:linear, eq:example, stmt:ex-linear-half-period.
"""

from __future__ import annotations

import contextlib

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import is_zero, judged_or_printed, latex_eq
from proofs_check.checks.symbolic.s2_model import zero_or_witness
from proofs_check.checks.symbolic.witness_export import record_integer_zero
from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T

# ---------------------------------------------------------------------- ex:linear
#: the state symbols of a two-block system written as x'' = rhs(t, X, D) (X positions, D velocities): the
#: statement symbols x1, x2, v1, v2 of eq:example's parts
STATE = tuple(SYMBOLS[x] for x in ("x1", "x2", "v1", "v2"))

#: eq:example's parts per equation: (friction, elastic, forcing)
EXAMPLE_PARTS = (("friction_1", "elastic_1", "forcing_1"), ("friction_2", "elastic_2", "forcing_2"))


def _display(expr: sp.Expr) -> sp.Expr:
    """The system as printed (the state symbols already print as x_1, dot x_1)."""
    return expr


def example_derived() -> tuple[sp.Expr, sp.Expr]:
    """x'' = -V x' - (A x - l) from eqcrawl with ex:linear's data (n = 2, m = 1, A_sh = 1, L_1 = 5 cos 2 pi t),
    in the state symbols."""
    model = ex_linear()
    X1, X2, D1, D2 = STATE
    mus = [law.viscous_coefficient() for law in model.friction]
    rhs = -sp.diag(*mus) * sp.Matrix([D1, D2]) - (model.elasticity_matrix() * sp.Matrix([X1, X2]) - model.load())
    return sp.expand(rhs[0]), sp.expand(rhs[1])


def example_terms(system: tuple[sp.Expr, sp.Expr]) -> tuple[tuple[sp.Expr, sp.Expr, sp.Expr], ...]:
    """Each equation of a system linear in the state split into (friction: the terms in x', elastic: the terms
    in x, forcing: the rest)."""
    X1, X2, D1, D2 = STATE
    out = []
    for e in system:
        e = sp.expand(e)
        fric = sp.expand(D1 * e.coeff(D1) + D2 * e.coeff(D2))
        elas = sp.expand(X1 * e.coeff(X1) + X2 * e.coeff(X2))
        out.append((fric, elas, sp.expand(e - fric - elas)))
    return tuple(out)


def example_forcing(system: tuple[sp.Expr, sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    """The forcing terms of a system in the state symbols: its value at x = x' = 0."""
    zero = {x: 0 for x in STATE}
    return tuple(sp.expand(e.xreplace(zero)) for e in system)


def example_system(values) -> tuple[sp.Expr, sp.Expr]:
    """eq:example as the judged parts give it: x_i'' = friction_i + elastic_i + forcing_i (a term that is not a
    part of the statement is eqcrawl's with the data)."""
    derived = example_terms(example_derived())
    return tuple(sp.expand(sum(values.get(p, d) for p, d in zip(parts, terms)))
                 for parts, terms in zip(EXAMPLE_PARTS, derived))


def example_printed() -> tuple[sp.Expr, sp.Expr]:
    """eq:example as printed, in the state symbols: the registry's printed parts."""
    st = Judged(paper_statement("eq:example"))
    return example_system({p.name: st.value(p.name) for p in st.statement.parts})


def maps_solutions(system: tuple[sp.Expr, sp.Expr], target: tuple[sp.Expr, sp.Expr],
                   S: sp.Matrix, shift: sp.Expr, *, witness: bool = False) -> bool:
    """True when y(t) = S x(t + shift) solves ``target`` whenever x solves ``system``.

    With X, D the state of x at tau = t + shift: y = S X, y' = S D and y'' = S x''(tau) = S system(tau);
    this must equal target(t, S X, S D) identically in t, X, D.
    """
    X = sp.Matrix(STATE[:2])
    D = sp.Matrix(STATE[2:])
    y, yd = S * X, S * D
    ydd = S * sp.Matrix([e.subs(T, T + shift) for e in system])
    on_y = dict(zip(STATE, list(y) + list(yd)))
    tgt = sp.Matrix([e.xreplace(on_y) for e in target])
    with witnesses.suspended() if witness else contextlib.nullcontext():  # its rows, unevaluated, are the witness
        ok = is_zero(sp.expand_trig(sp.expand(ydd - tgt)))
    if witness:
        _record_mapping(system, tgt, S, shift, ok)
    return ok


def _record_mapping(system: tuple[sp.Expr, sp.Expr], tgt: sp.Matrix, S: sp.Matrix, shift: sp.Expr, ok: bool) -> None:
    """The witnesses of :func:`maps_solutions`: each row of S x''(t + shift) - target(t, S X, S D) with the shift
    substituted but not evaluated (sympy turns sin(2 pi (t + 1/2)) into -sin(2 pi t) on construction), 0 by
    the values of cos and sin at pi; or, when it is not 0, a point where a row is nonzero."""
    with sp.evaluate(False):
        shifted = [e.xreplace({T: T + shift}) for e in system]
    rows = [sp.Add(*(sp.Mul(S[i, j], shifted[j], evaluate=False) for j in range(S.cols) if S[i, j] != 0),
                   sp.Mul(-1, tgt[i], evaluate=False), evaluate=False) for i in range(S.rows)]
    if ok:
        for row in rows:
            record_integer_zero(row, note=f"row of S x''(t + {shift}) - target, the shift unevaluated")
        return
    points = [{T: tv, **dict(zip(STATE, (1, 2, 3, -1)))} for tv in (sp.Rational(1, 8), sp.Rational(1, 3))]
    for row in rows:
        if zero_or_witness(sp.expand(row), points)[0] is False:
            return


def decide_example(values) -> Decision:
    """Are the judged terms (friction, elastic, forcing of each equation) those of eqcrawl with ex:linear's data?
    Exact, from the model ex_linear().

    Paper: eq:example.
    """
    der = example_derived()
    target = example_terms(der)
    scope = "exact, from the model ex_linear() (m = 1, A_sh = 1, mu = 2 +- sin 2 pi t, L_1 = 5 cos 2 pi t)"
    t = SYMBOLS["t"]
    points = [{t: tv, **dict(zip(STATE, (1, 2, 3, -1)))} for tv in (sp.Rational(1, 8), sp.Rational(1, 3), sp.Rational(7, 10))]
    for i, (parts, terms) in enumerate(zip(EXAMPLE_PARTS, target), start=1):
        for name, f0 in zip(parts, terms):
            if name not in values:          # a term the statement does not state as a part is not judged
                continue
            f = values[name]
            ok, wit = zero_or_witness(sp.expand(f - f0), points)
            kind = name.split("_")[0]
            if ok is False:
                maps = ""
                if kind == "forcing":
                    # y(t) = -(x2, x1)(t + 1/2) maps solutions of the data system onto those of the judged one?
                    relates = maps_solutions(der, example_system(values), -sp.Matrix([[0, 1], [1, 0]]), sp.Rational(1, 2))
                    maps = ("; y(t) = -(x2, x1)(t + 1/2) maps solutions of the data system to solutions of the judged "
                            "one, so the slip flips only the sign of the mean velocity" if relates else "; y(t) = -(x2, "
                            "x1)(t + 1/2) does not map solutions of the data system to solutions of the judged one")
                return Decision(False, f"equation {i}: {kind} term {tex(f)}, but eqcrawl with the data gives {tex(f0)}"
                                f"{maps}", scope, Strength.PROOF, {"equation": i, "term": kind, **wit})
            if ok is None:
                return Decision(None, f"sympy cannot simplify the {kind} term of equation {i}, {f} - ({f0}) "
                                "(only its floating-point samples are 0)", scope, Strength.PROOF)
    kinds = sorted({name.split("_")[0] for name in values})
    return Decision(True, f"the judged {', '.join(kinds)} terms are eqcrawl's with ex:linear's data (forcing "
                    f"{tex(target[0][2])}, {tex(target[1][2])})", scope, Strength.PROOF)


def check_example(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:example's friction, elastic and forcing terms vs eqcrawl with ex:linear's data; the misprinted forcing
    sign only flips the mean velocity.

    Paper: eq:example (ex:linear).
    """
    x1dd, x2dd = sp.Symbol(r"\ddot x_1"), sp.Symbol(r"\ddot x_2")
    st = judged_or_printed(statement, "eq:example")
    names = tuple(p.name for p in st.statement.parts)

    def latex(v) -> str:
        sys_ = example_system(v)
        return latex_eq(x1dd, _display(sys_[0])) + r",\ " + latex_eq(x2dd, _display(sys_[1]))
    return judge(st, names, decide_example, latex=latex, tolerance="none: exact (sympy)",
                 consequences=("fig:linear was presumably simulated from one of the two forms; the sign of the limit "
                               "mean velocity in stmt:ex-linear-competent depends on which; its modulus and competence "
                               "do not."))


def check_ex_linear_half_period(cfg: RunConfig) -> Verdict:
    """stmt:ex-linear-half-period: (x1, x2)(t) -> (x2, x1)(t + 1/2) maps solutions of eq:example (data form)
    to solutions, so the barycentre velocity of the unique cycle is 1/2-periodic.

    Paper: stmt:ex-linear-half-period (ex:linear, fig:linear's zoom).
    """
    der = example_derived()
    half = sp.Rational(1, 2)
    swap = sp.Matrix([[0, 1], [1, 0]])
    holds = maps_solutions(der, der, swap, half, witness=True)
    holds_printed = maps_solutions(example_printed(), example_printed(), swap, half, witness=True)
    # the swap without the time shift is not a symmetry (it would also need mu1 <-> mu2 and L -> -L)
    no_shift = maps_solutions(der, der, swap, sp.Integer(0), witness=True)
    ok = holds and holds_printed and not no_shift
    return Verdict(
        status=Status.HOLDS if ok else Status.FAILS,
        scope="exact, ex:linear's system in the data form and in the printed form",
        evidence=("y = (x2, x1)(t + 1/2) solves the system whenever x does (both forms); without the half-period "
                  "shift it does not. By uniqueness of the limit cycle (th:attractor_viscous) the cycle is mapped to "
                  "itself: v*(t + 1/2) = (v2*, v1*)(t), so u* = (v1* + v2*)/2 is 1/2-periodic and z*(t + 1/2) = -z*(t)")
        if ok else f"data form {holds}, printed form {holds_printed}, unshifted swap {no_shift}",
        printed=r"(y_1, y_2)(t) = (x_2, x_1)\left(t + \tfrac{1}{2}\right)",
        consequences="explains fig:linear's 1/2-periodic barycentre velocity.",
        strength=Strength.PROOF,
    )
