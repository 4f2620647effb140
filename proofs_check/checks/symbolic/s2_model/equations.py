"""Section 2's equations of motion: the gradient of the elastic energy (eq:Aenergy), its example
A_sh = k I, and the first-order system eq:2n_system, which is eqcrawl.

Paper: eq:Aenergy, hyp:A5, eq:2n_system, eqcrawl.
"""

from __future__ import annotations

import random
from collections.abc import Callable

import sympy as sp

from proofs_check import witnesses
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
from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference
from proofs_check.checks.symbolic.matrix_n import N, diagonal_product_row, is_diagonal_inverse, is_zero_given
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import said, tex
from proofs_check.results import Strength, Verdict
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
            d = residual_decision(judged[i] - true[i], scope=scope, strength=Strength.PROOF,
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


def two_n_system_residual(n: int, phi_fn: Callable = phi, Ash: sp.Matrix | None = None) -> sp.Matrix:
    """M v' + F(t, v) + grad_x E with v' from phi_fn: zero iff eq:2n_system is eqcrawl (eq:Aenergy).
    ``Ash`` defaults to a general symmetric symbol matrix."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    m = masses(n)
    Ash = symmetric_symbols(n - 1) if Ash is None else Ash
    L = functions_of_t("L", n - 1)
    out = phi_fn(x, v, m, Ash, L)
    E = energy(x, Ash, L)
    E = sp.expand(E)                      # a polynomial: differentiate it expanded (much faster)
    grad = sp.Matrix([sp.diff(E, xi) for xi in x])
    return sp.Matrix.vstack(out[:n, 0] - v, sp.diag(*m) * out[n:, 0] + friction_functions(v) + grad)


def judged_phi(values) -> Callable:
    """Phi(t, x, v) as the judged rows of eq:2n_system give it (velocity, acceleration), in phi's signature
    (a judged row may use n, the number of blocks: it is the length of x)."""
    def phi_fn(x: sp.Matrix, v: sp.Matrix, m: tuple, Ash: sp.Matrix, L: sp.Matrix) -> sp.Matrix:
        n = len(x)
        F, Ax, l = friction_functions(v), paper_A(Ash) * x, paper_l(Ash, L)
        at_n = {SYMBOLS["n"]: sp.Integer(n)}
        vel, acc = values["velocity"].xreplace(at_n), values["acceleration"].xreplace(at_n)
        rows = [at_component(vel, i, v_i=v, x_i=x) for i in range(n)]
        rows += [at_component(acc, i, F_i=F, m_i=m, Ax_i=Ax, ell_i=l, v_i=v, x_i=x) for i in range(n)]
        return sp.Matrix(rows)
    return phi_fn


@witnesses.cached(maxsize=1)
def general_n_first_order_rows() -> tuple[sp.Expr, sp.Expr] | None:
    """Row i of Phi = (x', v') for every n, derived with matrices of symbolic size n, or None when a step
    does not close.

    Steps: grad_x E = A x - l (:func:`general_n_gradient`, MatrixSymbol calculus); with v = x', eqcrawl
    M v' + F + A x - l = 0 is solved by v' = M^{-1}(-F - A x + l) (M (M^{-1} y) = y, symbolic size);
    M^{-1} = diag(1/m_i) (Kronecker-delta sums, generic i, j) acts on row i as y_i/m_i (generic i).
    Returns (row i of x', row i of v') in the statement symbols v_i, F_i, m_i, Ax_i, ell_i.

    Paper: eq:2n_system, eqcrawl.
    """
    if not general_n_gradient():
        return None
    M, A = sp.MatrixSymbol("M", N, N), sp.MatrixSymbol("A", N, N)
    F, x, l = (sp.MatrixSymbol(s, N, 1) for s in ("F", "x", "l"))
    vdot = M.I * (-F - A * x + l)
    if not is_zero_given(M * vdot + F + A * x - l):
        return None
    i, j = sp.symbols("i j", integer=True, positive=True)
    m, y = sp.IndexedBase("m", positive=True), sp.IndexedBase("y")
    k = sp.Dummy("k", integer=True, positive=True)
    if not is_diagonal_inverse(m, sp.Lambda(k, 1 / m[k]), i, j):
        return None
    row = diagonal_product_row(sp.IndexedBase("d"), y, i).xreplace({sp.IndexedBase("d")[i]: 1 / m[i]})
    S = SYMBOLS
    acceleration = row.xreplace({y[i]: -S["F_i"] - S["Ax_i"] + S["ell_i"], m[i]: S["m_i"]})
    if acceleration.has(sp.Indexed, sp.Sum, sp.Piecewise):
        return None
    return S["v_i"], acceleration


#: the argument general_n_first_order_rows runs, for the scope
FIRST_ORDER_ARGUMENT = ("MatrixSymbol calculus of size n (grad_x E = A x - l with A_sh^T = A_sh, M M^{-1} = I) and "
                        "Kronecker-delta sums with a generic index i (M^{-1} = diag(1/m_i))")


def _two_n_exact_at(values, seed: int) -> Callable[[int], bool | None]:
    """The exact test of the judged rows at one n (seeded SPD integer A_sh past the symbolic range)."""
    def at(n: int) -> bool | None:
        Ash = symmetric_symbols(n - 1) if n <= SYMBOLIC_ASH_MAX_N + 2 else spd_integer_matrix(n - 1, random.Random(seed + n))
        res = two_n_system_residual(n, judged_phi(values), Ash)
        oks = [residual_decision(sp.expand(e), scope="", strength=Strength.FINITE, failed="row", where={})
               for e in res]
        if any(d is not None and d.holds is False for d in oks):
            return False
        return True if all(d is None for d in oks) else None
    return at


def decide_2n_system(cfg: RunConfig, values) -> Decision:
    """Is the judged Phi (row i: x_i' = velocity, v_i' = acceleration) eqcrawl as a first-order system?  For
    symbolic n against the rows derived with matrices of symbolic size (:func:`general_n_first_order_rows`),
    and exactly (general symmetric A_sh, symbolic masses, generic F_i(t, v_i), L_i(t)) for n = 2..SYMBOLIC_ASH_MAX_N + 2
    as a cross-check.

    Paper: eq:2n_system, eqcrawl.
    """
    ns = [n for n in n_range(cfg) if n <= SYMBOLIC_ASH_MAX_N + 2]
    finite_scope = (f"n = 2..{ns[-1]} with general symmetric A_sh, symbolic masses, generic F_i(t, v_i), L_i(t) "
                    "(no general-n argument for this form)")
    for n in ns:
        res = two_n_system_residual(n, judged_phi(values))
        for r, e in enumerate(res):
            what = f"x_{r + 1}' - v_{r + 1}" if r < n else f"(M v' + F + grad E)_{r - n + 1}"
            d = residual_decision(e, scope=finite_scope, strength=Strength.FINITE,
                                  failed=f"n = {n}: {what} = {tex(sp.expand(e))} is not 0", where={"n": n, "row": r + 1})
            if d is not None:
                return d
    finite = "M (rhs of v) + F + grad_x E = 0 and x' = v identically"
    rows = general_n_first_order_rows()
    if rows is None:
        return Decision(True, f"{finite}; no general-n argument: the symbolic-size derivation did not close",
                        finite_scope, Strength.FINITE)
    exact_at = _two_n_exact_at(values, cfg.seed)
    decisions = []
    for name, reference in zip(("velocity", "acceleration"), rows):
        d = decide_against_reference(values[name], reference, SYMBOLS["n"], finite_scope=finite_scope,
                                     reference_argument=FIRST_ORDER_ARGUMENT, exact_at=exact_at)
        if d.holds is False:
            return cross_check(d, [], True, tested=ns)
        decisions.append(d)
    if any(d.holds is None for d in decisions):
        why = "; ".join(d.evidence for d in decisions if d.holds is None)
        return Decision(True, f"{finite} for n = 2..{ns[-1]}; {why}", finite_scope, Strength.FINITE)
    general = Decision(True, f"{finite}: row i is x_i' = {tex(rows[0])}, v_i' = {tex(rows[1])} for every n, and the "
                       "judged rows equal them identically",
                       f"symbolic n: {FIRST_ORDER_ARGUMENT}; the exact rows for n = 2..{ns[-1]} as a cross-check",
                       Strength.PROOF)
    return cross_check(general, [], True, tested=ns)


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


def _printed_2n() -> str:
    """eq:2n_system rendered from matrix symbols."""
    N = notation()
    Mi = N["M"].I
    return latex_eq(N["xd"], N["v"]) + r",\ " + latex_eq(N["vd"], -Mi * N["F"] - Mi * N["A"] * N["x"] + Mi * N["l"])
