"""Symbolic checks of Section 2 (sec:model): the model, its norms and hypotheses.

Paper: eq:massmatrix, stmt:norm-M, eqcrawl, hyp:A4, hyp:A5, eq:Aenergy, hyp:Dfric, eq:2n_system.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable, Mapping
from dataclasses import replace

import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    SYMBOLIC_ASH_MAX_N,
    at_component,
    friction_functions,
    functions_of_t,
    is_zero,
    judged_or_printed,
    latex_eq,
    masses,
    n_range,
    n_scope,
    notation,
    ones,
    paper_A,
    paper_l,
    phi,
    residual_decision,
    spd_integer_matrix,
    stiffness_for,
    symmetric_symbols,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import said, tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


# ---------------------------------------------------------------------- eq:Aenergy
def energy(x: sp.Matrix, Ash: sp.Matrix, L: sp.Matrix) -> sp.Expr:
    """E(t, x) = 1/2 <A_sh (P x - L), P x - L> (hyp:A5, read with the square-root norm)."""
    d = projection_matrix(len(x)) * x - L
    return sp.Rational(1, 2) * (d.T * Ash * d)[0, 0]


def gradient_matches(n: int, A_fn: Callable[[sp.Matrix], sp.Matrix],
                     l_fn: Callable[[sp.Matrix, sp.Matrix], sp.Matrix],
                     Ash: sp.Matrix | None = None,
                     energy_fn: Callable[[sp.Matrix, sp.Matrix, sp.Matrix], sp.Expr] = energy) -> bool:
    """True when grad_x E = A x - l(t) for the candidate A = A_fn(Ash), l = l_fn(Ash, L).

    Paper: eq:Aenergy. ``Ash`` defaults to a general symmetric symbol matrix.
    """
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    L = sp.Matrix(sp.symbols(f"L1:{n}", real=True))
    Ash = symmetric_symbols(n - 1) if Ash is None else Ash
    E = energy_fn(x, Ash, L)
    E = sp.expand(E)                      # a polynomial: differentiate it expanded (much faster)
    grad = sp.Matrix([sp.diff(E, xi) for xi in x])
    return is_zero(grad - (A_fn(Ash) * x - l_fn(Ash, L)))


def judged_gradient(gradient: sp.Expr) -> Callable:
    """The judged row formula of grad_x E (in (A x)_i, l_i) as gradient_matches' candidate, i.e. as A and l:
    gradient = a (A x)_i + b l_i gives A_fn = a P^T A_sh P, l_fn = -b P^T A_sh L; None when it is not of that form."""
    Ax_s, l_s = SYMBOLS["Ax_i"], SYMBOLS["ell_i"]
    g = sp.expand(gradient)
    a, b = g.coeff(Ax_s), g.coeff(l_s)
    if sp.expand(g - a * Ax_s - b * l_s) != 0 or a.free_symbols or b.free_symbols:
        return None
    return a, b


def general_n_gradient(a: sp.Expr | int = 1, b: sp.Expr | int = -1) -> bool:
    """grad_x of 1/2 (P x - L)^T A (P x - L) = a P^T A P x + b P^T A L for symbolic n (MatrixSymbol calculus);
    a = 1, b = -1 is eq:Aenergy as printed."""
    n = sp.Symbol("n", integer=True, positive=True)
    x = sp.MatrixSymbol("x", n, 1)
    L = sp.MatrixSymbol("L", n - 1, 1)
    P = sp.MatrixSymbol("P", n - 1, n)
    A = sp.MatrixSymbol("A", n - 1, n - 1)
    E = sp.Rational(1, 2) * ((P * x - L).T * A * (P * x - L))
    grad = E.diff(x).subs(A.T, A)  # A_sh symmetric (hyp:A5)
    diff = sp.expand((grad - a * P.T * A * P * x - b * P.T * A * L).doit())
    return diff == sp.ZeroMatrix(n, 1) or diff == 0


def decide_aenergy(cfg: RunConfig, gradient: sp.Expr) -> Decision:
    """Is grad_x E = the judged row formula (printed (A x)_i - l_i), A = P^T A_sh P, l = P^T A_sh L, with A PSD of
    rank n-1 and kernel span(1)?  The gradient for symbolic n (MatrixSymbol calculus) and n = 2..N.

    Paper: eq:Aenergy, hyp:A5.
    """
    rng = random.Random(cfg.seed)
    scope = (f"the gradient identity for symbolic n (MatrixSymbol calculus); {n_scope(cfg)} for P 1 = 0, the "
             f"gradient with the explicit P (general symmetric A_sh symbols for n <= {SYMBOLIC_ASH_MAX_N}, seeded SPD "
             "integer A_sh above), PSD, rank and kernel (seeded SPD integer A_sh)")
    coeffs = judged_gradient(gradient)
    if coeffs is None:
        return Decision(False, f"{tex(gradient)} is not linear in (A x)_i and l_i with constant coefficients, while "
                        "grad_x E = A x - l", scope, Strength.FINITE, {"n": 2, "gradient": str(gradient)})
    a, b = coeffs
    # grad_x E = A x - l: the judged coefficients must be 1 and -1 (a witness, or undecided when numerically equal)
    for what, d in (("coefficient of (A x)_i", a - 1), ("coefficient of l_i", b + 1)):
        if is_zero(d):
            continue
        val = sp.N(d, 30)
        if abs(val) > 1e-20:
            return Decision(False, f"{tex(gradient)}: its {what} differs from grad_x E = A x - l by {tex(d)}", scope,
                            Strength.FINITE, {"n": 2, "part": what, "value": float(val)})
        return Decision(None, f"sympy cannot simplify the {what} of {tex(gradient)} (numerically that of A x - l)",
                        scope, Strength.FINITE)
    general = general_n_gradient(a, b)
    kernel_ones = all(is_zero(projection_matrix(n) * ones(n)) for n in n_range(cfg))
    bad: list[str] = []
    for n in n_range(cfg):
        Ash = stiffness_for(n, rng)
        if not gradient_matches(n, lambda S: a * paper_A(S), lambda S, L: -b * paper_l(S, L), Ash):
            return Decision(False, f"n = {n}: grad_x E = A x - l, not {tex(gradient)} row by row", scope,
                            Strength.FINITE, {"n": n, "coefficient_of_Ax": str(a), "coefficient_of_l": str(b)})
        P = projection_matrix(n)
        x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
        # <A x, x> = <A_sh P x, P x>: a quadratic form of the PD A_sh, hence A is PSD
        if not is_zero((x.T * paper_A(Ash) * x)[0, 0] - ((P * x).T * Ash * (P * x))[0, 0]):
            bad.append(f"PSD identity n={n}")
        Anum = paper_A(spd_integer_matrix(n - 1, rng))
        ker = Anum.nullspace()
        if Anum.rank() != n - 1 or len(ker) != 1 or not is_zero(Anum * ones(n)):
            bad.append(f"rank/kernel n={n}")
    # the printed reason "PSD since it has rank n-1" is not an inference: diag(1,-1,0) has rank 2 = n-1
    counter = sp.diag(1, -1, 0)
    non_sequitur = counter.rank() == 2 and min(counter.eigenvals()) < 0   # True: rank says nothing of sign
    if bad or not general or not kernel_ones:
        return Decision(False, f"failed: {bad}, general-n gradient {said(general)}, P 1 = 0 {said(kernel_ones)}", scope,
                        Strength.FINITE, {"failures": bad})
    return Decision(True, (f"grad_x 1/2<A_sh(Px-L),Px-L> = P^T A_sh P x - P^T A_sh L exactly, row i {tex(gradient)}; "
                           "<Ax,x> = <A_sh Px,Px> so A is PSD; rank n-1 and kernel span(1) for every n. Note: the printed "
                           "reason 'PSD since it has rank n-1' is not an inference (diag(1,-1,0) has rank 2 = n-1 and "
                           f"{said(non_sequitur, 'a negative eigenvalue', 'no negative eigenvalue')}); PSD follows from "
                           "<Ax,x> = <A_sh Px,Px> >= 0."), scope, Strength.FINITE)


def check_aenergy(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:Aenergy: grad_x E = the judged row formula (printed A x - l), A = P^T A_sh P of rank n-1, PSD, kernel span(1).

    Paper: eq:Aenergy, hyp:A5.
    """
    N = notation()
    rest = r",\ " + latex_eq(N["A"], N["P"].T * N["Ash"] * N["P"]) + r",\ " + latex_eq(N["l"], N["P"].T * N["Ash"] * N["L"])
    return judge(judged_or_printed(statement, "eq:Aenergy"), ("gradient",), lambda v: decide_aenergy(cfg, v["gradient"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"(\nabla_x\mathcal{E})_i"), v["gradient"]) + rest,
                 tolerance="none: exact (sympy)",
                 consequences="eq:2n_system, eq:reduced and every later use of A x - l rest on this; all survive.")


# ---------------------------------------------------------------------- example A_sh = k I
#: the rows of the Example after eq:Aenergy, by kind: (row of A x, row of l)
KI_ROWS = {"first": ("kI_Ax_first", "kI_ell_first"), "interior": ("kI_Ax_interior", "kI_ell_interior"),
           "last": ("kI_Ax_last", "kI_ell_last")}


def _printed_kI() -> dict:
    """The Example's rows as printed (the registry's parts of eq:Aenergy)."""
    st = Judged(paper_statement("eq:Aenergy"))
    return {name: st.value(name) for rows in KI_ROWS.values() for name in rows}


def _kI_row(expr: sp.Expr, i: int, x, L, k: sp.Expr) -> sp.Expr:
    """A judged row formula at row i (0-based) of concrete x (and L, 0-based; L_i is the link after block i)."""
    def at(seq, j):
        return seq[j] if 0 <= j < len(seq) else sp.Integer(0)
    on = {SYMBOLS["x_prev"]: at(x, i - 1), SYMBOLS["x_i"]: x[i], SYMBOLS["x_next"]: at(x, i + 1),
          SYMBOLS["L_prev"]: at(L, i - 1), SYMBOLS["L_i"]: at(L, i), SYMBOLS["k"]: k}
    return expr.xreplace(on)


def _kI_kind(i: int, n: int) -> str:
    return "first" if i == 0 else "last" if i == n - 1 else "interior"


def printed_example_A(n: int, k: sp.Expr, values: dict | None = None) -> sp.Matrix:
    """A = k tridiag as the judged rows of A x give it (default: as printed, diagonal (1, 2, ..., 2, 1))."""
    values = _printed_kI() if values is None else values
    x = sp.symbols(f"y1:{n + 1}", real=True)
    Ax = [_kI_row(values[KI_ROWS[_kI_kind(i, n)][0]], i, x, (), k) for i in range(n)]
    return sp.Matrix(n, n, lambda i, j: sp.expand(Ax[i]).coeff(x[j]))


def printed_example_l(n: int, k: sp.Expr, L: sp.Matrix, values: dict | None = None) -> sp.Matrix:
    """l(t) as the judged rows give it (default: as printed, k(-L_1, L_1 - L_2, ..., L_{n-1}))."""
    values = _printed_kI() if values is None else values
    return sp.Matrix([_kI_row(values[KI_ROWS[_kI_kind(i, n)][1]], i, [0] * n, list(L), k) for i in range(n)])


def generic_row_gradient(boundary: str, values: dict | None = None) -> sp.Expr:
    """d/dx_i of the energy terms containing x_i, minus the judged row i of A x - l; 0 if it matches.

    E = sum_r k/2 (x_{r+1} - x_r - L_r)^2; x_i appears only in links r = i-1 and r = i (interior i),
    only in link 1 (i = 1), only in link n-1 (i = n). Symbolic index i, so valid for every n.
    """
    values = _printed_kI() if values is None else values
    i = sp.Symbol("i", integer=True)
    k = sp.Symbol("k", positive=True)
    x, L = sp.IndexedBase("x"), sp.IndexedBase("L")
    row = 1 if boundary == "first" else i
    if boundary == "interior":
        Ei = k / 2 * (x[i] - x[i - 1] - L[i - 1]) ** 2 + k / 2 * (x[i + 1] - x[i] - L[i]) ** 2
    elif boundary == "first":
        Ei = k / 2 * (x[2] - x[1] - L[1]) ** 2
    else:
        Ei = k / 2 * (x[i] - x[i - 1] - L[i - 1]) ** 2  # i = n, link n-1
    on = {SYMBOLS["x_prev"]: x[row - 1], SYMBOLS["x_i"]: x[row], SYMBOLS["x_next"]: x[row + 1],
          SYMBOLS["L_prev"]: L[row - 1], SYMBOLS["L_i"]: L[row], SYMBOLS["k"]: k}
    if boundary == "last":
        on[SYMBOLS["x_next"]] = on[SYMBOLS["L_i"]] = sp.Integer(0)     # no block n+1, no link n
    if boundary == "first":
        on[SYMBOLS["x_prev"]] = on[SYMBOLS["L_prev"]] = sp.Integer(0)  # no block 0, no link 0
    Ax_row, l_row = (values[name].xreplace(on) for name in KI_ROWS[boundary])
    return sp.expand(sp.diff(Ei, x[row]) - (Ax_row - l_row))


def example_kI_holds(n: int, A_fn: Callable[[int, sp.Expr], sp.Matrix] = printed_example_A,
                     l_fn: Callable[[int, sp.Expr, sp.Matrix], sp.Matrix] = printed_example_l) -> bool:
    """True when the candidate (A, l) equal P^T (kI) P and P^T (kI) L for this n."""
    k = sp.Symbol("k", positive=True)
    L = sp.Matrix([sp.Function(f"L{i + 1}", real=True)(T) for i in range(n - 1)])
    Ash = k * sp.eye(n - 1)
    return is_zero(A_fn(n, k) - paper_A(Ash)) and is_zero(l_fn(n, k, L) - paper_l(Ash, L))


def decide_example_kI(cfg: RunConfig, values) -> Decision:
    """Are the judged rows of A x and l(t) (first, interior, last) those of P^T (kI) P x and P^T (kI) L?  For a
    generic interior index i and the boundary rows (every n), and exactly for each n of the n-range.

    Paper: eq:Aenergy (the Example in Section 2).
    """
    scope = f"general n (generic interior index i and the boundary rows 1, n) and {n_scope(cfg)}"
    k = SYMBOLS["k"]
    for n in n_range(cfg):
        L = sp.Matrix([sp.Function(f"L{i + 1}", real=True)(T) for i in range(n - 1)])
        x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
        judged = printed_example_A(n, k, values) * x - printed_example_l(n, k, L, values)
        true = paper_A(k * sp.eye(n - 1)) * x - paper_l(k * sp.eye(n - 1), L)
        for i in range(n):
            d = residual_decision(sp.expand(judged[i] - true[i]), scope=scope, strength=Strength.PROOF,
                                  failed=f"n = {n}, row {i + 1} ({_kI_kind(i, n)}): {tex(judged[i])}, but P^T kI (P x - L) "
                                  f"gives {tex(true[i])}", where={"n": n, "row": i + 1})
            if d is not None:
                return d
    for b in KI_ROWS:
        r = generic_row_gradient(b, values)
        if not is_zero(r):
            return Decision(False, f"the {b} row for a generic index i leaves {tex(r)}", scope, Strength.PROOF,
                            {"row": b, "residual": str(r)})
    return Decision(True, "the judged A and l equal P^T kI P and P^T kI L exactly, row by row", scope, Strength.PROOF)


def check_example_kI(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """The Example after eq:Aenergy: A_sh = k I gives the judged tridiagonal A and l(t) (printed diagonal
    (1, 2, ..., 2, 1), off-diagonals -1; l = k(-L_1, L_1 - L_2, ..., L_{n-1})).

    Paper: eq:Aenergy (Example in Section 2).
    """
    n, k = 4, SYMBOLS["k"]
    L = sp.Matrix(sp.symbols("L1:4"))
    names = tuple(name for rows in KI_ROWS.values() for name in rows)
    return judge(judged_or_printed(statement, "eq:Aenergy"), names, lambda v: decide_example_kI(cfg, v),
                 latex=lambda v: sp.latex(sp.Eq(sp.MatrixSymbol("A", n, n), printed_example_A(n, k, v), evaluate=False))
                 + r",\ " + sp.latex(sp.Eq(sp.Symbol(r"\ell"), printed_example_l(n, k, L, v), evaluate=False)) + r"\ (n=4)",
                 tolerance="none: exact (sympy)",
                 consequences="eq:example2 and eq:example are instances (n = 2).")


def two_n_system_residual(n: int, phi_fn: Callable = phi) -> sp.Matrix:
    """M v' + F(t, v) + grad_x E with v' from phi_fn: zero iff eq:2n_system is eqcrawl (eq:Aenergy)."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    m = masses(n)
    Ash = symmetric_symbols(n - 1)
    L = functions_of_t("L", n - 1)
    out = phi_fn(x, v, m, Ash, L)
    E = energy(x, Ash, L)
    E = sp.expand(E)                      # a polynomial: differentiate it expanded (much faster)
    grad = sp.Matrix([sp.diff(E, xi) for xi in x])
    return sp.Matrix.vstack(out[:n, 0] - v, sp.diag(*m) * out[n:, 0] + friction_functions(v) + grad)


def judged_phi(values) -> Callable:
    """Phi(t, x, v) as the judged rows of eq:2n_system give it (velocity, acceleration), in phi's signature."""
    def phi_fn(x: sp.Matrix, v: sp.Matrix, m: tuple, Ash: sp.Matrix, L: sp.Matrix) -> sp.Matrix:
        n = len(x)
        F, Ax, l = friction_functions(v), paper_A(Ash) * x, paper_l(Ash, L)
        rows = [at_component(values["velocity"], i, v_i=v, x_i=x) for i in range(n)]
        rows += [at_component(values["acceleration"], i, F_i=F, m_i=m, Ax_i=Ax, ell_i=l, v_i=v, x_i=x) for i in range(n)]
        return sp.Matrix(rows)
    return phi_fn


def decide_2n_system(cfg: RunConfig, values) -> Decision:
    """Is the judged Phi (row i: x_i' = velocity, v_i' = acceleration) eqcrawl as a first-order system?  Exact,
    general symmetric A_sh, symbolic masses, generic F_i(t, v_i), L_i(t), for n = 2..SYMBOLIC_ASH_MAX_N + 2.

    Paper: eq:2n_system, eqcrawl.
    """
    ns = [n for n in n_range(cfg) if n <= SYMBOLIC_ASH_MAX_N + 2]
    scope = (f"n = 2..{ns[-1]} with general symmetric A_sh, symbolic masses, generic F_i(t, v_i), L_i(t) "
             "(for larger n the same matrix identity M M^{-1} = I with eq:Aenergy's general-n gradient)")
    for n in ns:
        res = two_n_system_residual(n, judged_phi(values))
        for r, e in enumerate(res):
            what = f"x_{r + 1}' - v_{r + 1}" if r < n else f"(M v' + F + grad E)_{r - n + 1}"
            d = residual_decision(sp.expand(e), scope=scope, strength=Strength.FINITE,
                                  failed=f"n = {n}: {what} = {tex(sp.expand(e))} is not 0", where={"n": n, "row": r + 1})
            if d is not None:
                return d
    return Decision(True, "M (rhs of v) + F + grad_x E = 0 and x' = v identically", scope, Strength.FINITE)


def check_2n_system(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:2n_system is eqcrawl as a first-order system: the judged rows x_i' = v_i, v_i' = (-F_i - (A x)_i + l_i)/m_i.

    eqcrawl (the model's equation, no parts of its own) is checked through eq:2n_system's printed rows.

    Paper: eq:2n_system, eqcrawl.
    """
    st = judged_or_printed(statement, "eq:2n_system")
    return judge(st, ("velocity", "acceleration"), lambda v: decide_2n_system(cfg, v),
                 latex=lambda v: latex_eq(sp.Symbol(r"\dot x_i"), v["velocity"]) + r",\ "
                 + latex_eq(sp.Symbol(r"\dot v_i"), v["acceleration"]),
                 tolerance="none: exact (sympy)",
                 consequences="eq:symmetryaction, eq:reduced use it; they survive.")


# ---------------------------------------------------------------------- judging a formula
#: digits of the numeric search for a witness, and the size a residual must exceed there to count
#: as nonzero: far above the rounding of a 40-digit evaluation, far below any real discrepancy
WITNESS_DIGITS = 40
WITNESS_TOL = sp.Float(10) ** -25


def _numeric(expr: sp.Expr, point: Mapping[sp.Symbol, sp.Expr]) -> sp.Expr | None:
    """expr at ``point`` to WITNESS_DIGITS digits, or None when it is not a finite real number there."""
    try:
        val = sp.N(sp.sympify(expr).subs(point), WITNESS_DIGITS)
    except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - sympy refusing a value
        return None
    if not val.is_number or val.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        return None
    re, im = val.as_real_imag()
    return re if abs(im) <= WITNESS_TOL else None


def _witness(point: Mapping[sp.Symbol, sp.Expr], value: sp.Expr) -> dict:
    """A counterexample as JSON values: the point and the value found there."""
    return {**{str(k): str(v) for k, v in point.items()}, "value": float(value)}


def zero_or_witness(expr: sp.Expr, points: Iterable[Mapping[sp.Symbol, sp.Expr]]) -> tuple[bool | None, dict]:
    """Is ``expr`` identically 0?  (True, {}) when exactly zero (is_zero), (False, witness) at the first
    point where it is clearly nonzero, (None, {}) when sympy cannot simplify it and every point gives 0."""
    if is_zero(expr):
        return True, {}
    for p in points:
        val = _numeric(expr, p)
        if val is not None and abs(val) > WITNESS_TOL:
            return False, _witness(p, val)
    return None, {}


def sign_or_witness(expr: sp.Expr, points: Iterable[Mapping[sp.Symbol, sp.Expr]], *,
                    strict: bool) -> tuple[bool | None, dict]:
    """Is ``expr`` > 0 (strict) or >= 0 for all values of its symbols (their sympy assumptions)?

    True when sympy decides it from the assumptions; (False, witness) at the first point where it is
    clearly negative (or exactly 0, when strict); None when neither.
    """
    e = sp.simplify(expr)
    if (e.is_positive if strict else (e.is_nonnegative or is_zero(e))):
        return True, {}
    for p in points:
        val = _numeric(e, p)
        if val is None:
            continue
        if val < -WITNESS_TOL or (strict and is_zero(e.subs(p))):
            return False, _witness(p, val)
    return None, {}


# ---------------------------------------------------------------------- stmt:norm-M, hyp:A5
def quadratic_form(Mm: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """<M x, x>: the printed definition of ||x||_M (eq:massmatrix)."""
    return (x.T * Mm * x)[0, 0]


def norm_from_form(g: sp.Expr) -> Callable[[sp.Matrix, sp.Matrix], sp.Expr]:
    """The norm ||x||_W = g(<W x, x>) that a judged part ``g`` (in q = <W x, x>) defines."""
    q = SYMBOLS["q"]
    return lambda W, x: g.subs(q, quadratic_form(W, x))


def norm_axioms_counterexample(norm: Callable[[sp.Matrix, sp.Matrix], sp.Expr], n: int = 2,
                               weight: sp.Matrix | None = None) -> str:
    """A violated norm axiom for ``norm`` with the weight W (default M = diag(m_i)), or '' if homogeneity
    and the triangle inequality hold on the exact test vectors (homogeneity with symbolic c, triangle
    with x = y = e_1).
    """
    Mm = sp.diag(*masses(n)) if weight is None else weight
    n = Mm.shape[0]
    x = sp.Matrix(sp.symbols(f"y1:{n + 1}", real=True))
    c = sp.Symbol("c", real=True)
    if not is_zero(norm(Mm, c * x) - sp.Abs(c) * norm(Mm, x)):
        return f"homogeneity: ||c x|| - |c| ||x|| = {tex(sp.factor(norm(Mm, c * x) - sp.Abs(c) * norm(Mm, x)))}"
    e1 = sp.Matrix([1] + [0] * (n - 1))
    gap = sp.simplify(norm(Mm, 2 * e1) - 2 * norm(Mm, e1))
    if gap.is_positive:
        return f"triangle: ||e1 + e1|| - 2||e1|| = {gap} > 0"
    return ""


def weighted_lagrange_identity(n: int, weights: tuple | None = None) -> bool:
    """(sum m x^2)(sum m y^2) - (sum m x y)^2 = sum_{i<j} m_i m_j (x_i y_j - x_j y_i)^2: Cauchy-Schwarz,
    hence the triangle inequality, for <M., .>^{1/2} (``weights`` default: symbolic masses)."""
    m = masses(n) if weights is None else weights
    x = sp.symbols(f"x1:{n + 1}", real=True)
    y = sp.symbols(f"y1:{n + 1}", real=True)
    lhs = sum(m[i] * x[i] ** 2 for i in range(n)) * sum(m[i] * y[i] ** 2 for i in range(n)) \
        - sum(m[i] * x[i] * y[i] for i in range(n)) ** 2
    rhs = sum(m[i] * m[j] * (x[i] * y[j] - x[j] * y[i]) ** 2 for i in range(n) for j in range(i + 1, n))
    return sp.expand(lhs - rhs) == 0


def root_norm(Mm: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """The corrected ||x||_M = <M x, x>^{1/2}."""
    return sp.sqrt(quadratic_form(Mm, x))


def cauchy_schwarz_spd(cfg: RunConfig, weight: str) -> tuple[bool, str]:
    """Cauchy-Schwarz for <W., .> (so the triangle inequality for <W., .>^{1/2}), for every dimension of
    the n-range: W = diag(m_i) by the weighted Lagrange identity (symbolic masses); W = A_sh SPD by
    W = R^T R (exact Cholesky of seeded SPD integer matrices), so <Wx, y> = <Rx, Ry>, and the
    Euclidean Lagrange identity in Rx, Ry. Returns (verified, scope text)."""
    if weight == "mass":
        return all(weighted_lagrange_identity(n) for n in n_range(cfg)), \
            f"weighted Lagrange identity with symbolic masses for {n_scope(cfg)}"
    rng = random.Random(cfg.seed)
    ok = True
    for n in n_range(cfg):
        d = n - 1
        W = spd_integer_matrix(d, rng)
        R = W.cholesky(hermitian=False)            # W = R R^T, R lower triangular, exact
        ok = ok and is_zero(R * R.T - W) and weighted_lagrange_identity(d, (1,) * d)
    return ok, f"A_sh = R R^T (exact Cholesky of seeded SPD integer A_sh) and the Lagrange identity, {n_scope(cfg)}"


def _axiom_points() -> list[dict]:
    """Points (c, q) where a homogeneity residual is evaluated when sympy cannot simplify it."""
    c, q = sp.Symbol("c", real=True), SYMBOLS["q"]
    return [{c: cv, q: qv} for cv in (2, -3, sp.Rational(1, 2)) for qv in (1, 2, sp.Rational(7, 3))]


def decide_norm(cfg: RunConfig, g: sp.Expr, weight: str) -> Decision:
    """Is ||x||_W := g(<W x, x>) a norm for every SPD weight W (the masses, or A_sh)?

    Homogeneity g(c^2 q) = |c| g(q) for symbolic c, q forces g(q) = g(1) q^{1/2} (q > 0) and g(0) = 0;
    then definiteness is g(1) > 0, and the triangle inequality is Cauchy-Schwarz for <W., .>,
    verified for every dimension of the n-range (:func:`cauchy_schwarz_spd`).

    Paper: stmt:norm-M (W = M), hyp:A5 (W = A_sh).
    """
    q, c = SYMBOLS["q"], sp.Symbol("c", real=True)
    Wn = sp.diag(*masses(2)) if weight == "mass" else symmetric_symbols(2)
    scope_hom = "homogeneity for symbolic c, q (every dimension)"
    hom = g.subs(q, c ** 2 * q) - sp.Abs(c) * g
    ok, wit = zero_or_witness(hom, _axiom_points())
    if ok is False:
        shown = norm_axioms_counterexample(norm_from_form(g), weight=Wn)
        return Decision(False, f"not a norm: {shown or 'homogeneity fails'} (W = {Wn.tolist()})", scope_hom,
                        Strength.PROOF, {"axiom": "homogeneity", **wit})
    if ok is None:
        return Decision(None, f"sympy cannot simplify g(c^2 q) - |c| g(q) = {hom}, numerically 0", scope_hom,
                        Strength.PROOF)
    g1 = g.subs(q, 1)
    val = _numeric(g1, {})
    if is_zero(g1) or (val is not None and val < -WITNESS_TOL):
        return Decision(False, f"not a norm: g(1) = {g1} is not > 0, so ||x|| <= 0 for x != 0", scope_hom,
                        Strength.PROOF, {"axiom": "definiteness", "q": "1", "value": float(val or 0)})
    if val is None or val <= WITNESS_TOL:
        return Decision(None, f"the sign of g(1) = {g1} (numerically 0)", scope_hom, Strength.PROOF)
    cs, cs_scope = cauchy_schwarz_spd(cfg, weight)
    scope = f"{scope_hom}; triangle inequality: {cs_scope}"
    if not cs:
        return Decision(False, "Cauchy-Schwarz identity failed", scope, Strength.FINITE)
    return Decision(True, f"g(c^2 q) = |c| g(q) exactly, so ||x|| = g(1) <W x, x>^(1/2) with g(1) = {g1} > 0; "
                    "the triangle inequality is Cauchy-Schwarz for <W., .>", scope, Strength.FINITE)


def energy_reading(g: sp.Expr) -> bool:
    """Does E = 1/2 ||P x - L||^2_{A_sh}, with the judged norm, have eq:Aenergy's gradient A x - l (n = 2)?"""
    norm = norm_from_form(g)
    return gradient_matches(2, paper_A, paper_l,
                            energy_fn=lambda x, Ash, L: sp.Rational(1, 2) * norm(Ash, projection_matrix(len(x)) * x - L) ** 2)


def _judge_norm(cfg: RunConfig, statement: Judged, weight: str, name: str, consequences: str) -> Verdict:
    """The verdict of decide_norm on the part ``norm``, with the reading of E in the evidence."""
    def decide(v: Mapping) -> Decision:
        d = decide_norm(cfg, v["norm"], weight)
        usage = energy_reading(v["norm"])
        return replace(d, evidence=f"{d.evidence}; with this norm E = 1/2||Px-L||^2_{{A_sh}} has eq:Aenergy's "
                       f"gradient A x - l: {said(usage)}")
    form = sp.Symbol(rf"\langle {name} x, x\rangle")
    lhs = sp.Symbol(rf"\|x\|_{{{name}}}")
    return judge(statement, ("norm",), decide,
                 latex=lambda v: latex_eq(lhs, v["norm"].subs(SYMBOLS["q"], form)),
                 tolerance="none: exact (sympy); a numeric witness at 40 digits only to exhibit a failure",
                 consequences=consequences)


def check_norm_M(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:norm-M: ||.||_M := g(<M., .>), printed g(q) = q (no square root), is a norm; the paper uses it as one.

    Paper: eq:massmatrix, stmt:norm-M (and the same definition of ||.||_{A_sh} in hyp:A5).
    """
    return _judge_norm(cfg, statement, "mass", r"\mathbb{M}", (
        "hyp:A5 has the same slip for ||.||_{A_sh}. eq:defE, eq:dotE, eq:dotEb, stmt:psi-bound and the appendix "
        "(th:glob_existence) are correct with the square-root reading; none survives the literal reading, all "
        "survive the corrected one."))


def _printed_2n() -> str:
    """eq:2n_system rendered from matrix symbols."""
    N = notation()
    Mi = N["M"].I
    return latex_eq(N["xd"], N["v"]) + r",\ " + latex_eq(N["vd"], -Mi * N["F"] - Mi * N["A"] * N["x"] + Mi * N["l"])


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
                                                                                sp.Symbol("m_n"))) + r",\ " + sp.latex(sp.StrictGreaterThan(m, 0, evaluate=False)))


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


def check_norm_Ash(cfg: RunConfig, statement: Judged) -> Verdict:
    """hyp:A5: ||.||_{A_sh} := g(<A_sh ., .>), printed g(q) = q (no square root), is a norm on R^{n-1}.

    Read literally, E = 1/2 ||z - L||^2_{A_sh} would be 1/2 <A_sh(z-L), z-L>^2, a quartic whose gradient is
    not eq:Aenergy's A x - l (reported in the evidence); the norm axioms are tested with A_sh weights.

    Paper: hyp:A5, eq:Aenergy, stmt:norm-M.
    """
    return _judge_norm(cfg, statement, "A_sh", r"\mathbb{A}_{sh}", (
        "eq:Aenergy, eq:defE and eq:Vcoerc use the square-root reading and hold with it; (A5) itself is "
        "otherwise as printed (A_sh SPD, L T-periodic and bounded)."))
