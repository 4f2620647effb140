"""Dimension-free matrix algebra: identities between matrices of symbolic size n, decided from the facts
the paper states.

The paper's Sections 2-4 manipulate M (n x n, diagonal with m_i > 0), A_sh ((n-1) x (n-1), symmetric),
P ((n-1) x n, with P 1 = 0) and vectors of sizes n and n - 1. Their identities use only these facts, so
they are proved once with sympy ``MatrixSymbol``s whose dimension is the symbol n:

- :func:`normal_form` writes an expression as a sum of scalar coefficients times canonical products of
  matrix symbols. It expands (sympy distributes products and transposes), then rewrites with the
  :class:`Facts`: X^T -> X for a symmetric X, a product containing a factor run stated to be 0 (P 1)
  or its transpose (1^T P^T) is dropped, and a 1 x 1 product, a scalar, is identified with its
  transpose (u^T X w = w^T X^T u), the smaller of the two (sympy's sort key) being kept. Two products
  with the same canonical form are the same matrix for every n and every value of the symbols; so a
  normal form with only zero coefficients proves the identity for every n. The converse is not
  claimed: a nonzero coefficient means "not shown" (the caller's exact finite test decides).
- :func:`ddt` is the time derivative by the Leibniz rule on non-commutative products, with the rates
  of the time-dependent symbols given (M, A_sh, P are constant; scalar coefficients are constants).
- :func:`decide_for_every_n` turns a normal form into a decision: ``proof`` when every coefficient is
  identically 0 in n; a coefficient that is not (a judged formula true for small n only) is handed to
  :func:`general_n.decide_against_reference`, which runs the caller's exact test at an n0 past the roots
  of its polynomial factors in n; a refutation is that exact test's. :func:`linear_in` reads a judged scalar
  formula in the statement's inner-product symbols as the matrix expression it stands for.
- Index-level identities with a generic index (sympy ``Sum`` over a symbolic range with ``KroneckerDelta``;
  the range's end is written index + p, p >= 0, so that sympy sees the index inside it):
  :func:`diagonal_product_row` (row i of diag(d) y is d_i y_i), :func:`is_diagonal_inverse` (M^{-1} =
  diag(1/m_i)), :func:`quadratic_form_summand` with :func:`positive_square_coefficient` (<M x, x> =
  sum_k m_k x_k^2 > 0), :func:`transpose_rows` with :func:`injective_by_induction` (the first, a generic
  interior and the last row of W^T y; W^T y = 0 forces y = 0 when row 1 fixes y_1 and the generic row k
  fixes y_k from y_{k-1}: an induction whose step is one decided identity).

Paper: eq:massmatrix, eqcrawl, eq:2n_system, stmt:norm-M, hyp:A5, eq:defE, eq:dotE, eq:deriv1, eq:dotEb,
stmt:psi-bound, eq:doublereduced, eq:shape_comp_conv, eq:conv_integral.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import sympy as sp
from sympy.matrices.expressions.matexpr import MatrixExpr

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic.general_n import decide_against_reference, identically_zero_in_n
from proofs_check.checks.symbolic.witness_export import record_matrix_zero
from proofs_check.results import Strength

#: the number of blocks, as the statements' symbol n (integer, positive); every matrix below has a size
#: in n, and a symbolic-n argument is one about this symbol
N = sp.Symbol("n", integer=True, positive=True)

#: expressions whose expansion may have more terms than this (:func:`term_bound`, counted before
#: expanding) are not normalised: a product of k sums of two terms expands to 2^k terms; the paper's
#: identities have < 40 terms
MAX_TERMS = 400


@dataclass(frozen=True)
class Facts:
    """What the paper states about the matrices, as rewrite rules.

    ``symmetric``: symbols X with X^T = X (M diagonal, A_sh symmetric); ``zero_products``: runs of
    consecutive factors whose product is the zero matrix (P 1 = 0 as ``(P, one)``; its transpose
    1^T P^T = 0 is implied); ``said``: the facts in words, for a scope.
    """

    symmetric: tuple[sp.MatrixSymbol, ...] = ()
    zero_products: tuple[tuple[MatrixExpr, ...], ...] = ()
    said: str = ""


NO_FACTS = Facts()


def _transpose(factor: MatrixExpr, facts: Facts) -> MatrixExpr:
    """The transpose of one factor of a product, with X^T -> X for the symmetric X ((X^-1)^T = (X^T)^-1)."""
    if isinstance(factor, sp.Transpose):
        return _symmetric(factor.arg, facts)
    if isinstance(factor, sp.Inverse):
        return sp.Inverse(_transpose(factor.arg, facts))
    return _symmetric(factor.T, facts)


def _cancel(factors: Sequence[MatrixExpr]) -> tuple[MatrixExpr, ...]:
    """The product with identities dropped and adjacent X X^-1, X^-1 X cancelled (M is invertible: m_i > 0)."""
    out: list[MatrixExpr] = []
    for f in factors:
        if isinstance(f, sp.Identity):
            continue
        if out and (sp.Inverse(f) == out[-1] or (isinstance(f, sp.Inverse) and f.arg == out[-1])):
            out.pop()
            continue
        out.append(f)
    return tuple(out)


def _symmetric(factor: MatrixExpr, facts: Facts) -> MatrixExpr:
    """``factor`` with X^T replaced by X for every symmetric X (also inside an inverse)."""
    return factor.xreplace({sp.Transpose(x): x for x in facts.symmetric}) if facts.symmetric else factor


def _has_run(factors: Sequence[MatrixExpr], run: Sequence[MatrixExpr]) -> bool:
    """True when ``run`` occurs as consecutive factors of ``factors``."""
    k = len(run)
    return any(tuple(factors[i:i + k]) == tuple(run) for i in range(len(factors) - k + 1))


def _vanishes(factors: Sequence[MatrixExpr], facts: Facts) -> bool:
    """True when the product contains a run stated to be 0, or the transpose of one."""
    for run in facts.zero_products:
        transposed = tuple(_transpose(f, facts) for f in reversed(run))
        if _has_run(factors, run) or _has_run(factors, transposed):
            return True
    return False


def _key(factors: Sequence[MatrixExpr]) -> tuple[str, ...]:
    return tuple(sp.srepr(f) for f in factors)


def term_bound(expr: sp.Basic) -> int:
    """An upper bound of the number of matrix terms of ``expr`` once expanded, counted on its tree without
    expanding (a sum adds its terms' bounds, a product multiplies them; a scalar factor counts as one: it
    becomes a coefficient, however long)."""
    if not getattr(expr, "is_Matrix", False):
        return 1
    if isinstance(expr, sp.MatAdd):
        return sum(term_bound(a) for a in expr.args)
    if isinstance(expr, sp.MatMul):
        out = 1
        for a in expr.args:
            out *= term_bound(a)
        return out
    if isinstance(expr, (sp.Transpose, sp.Inverse)):
        return term_bound(expr.args[0])
    if isinstance(expr, sp.MatPow) and expr.args[1].is_Integer and expr.args[1] > 0:
        return term_bound(expr.args[0]) ** int(expr.args[1])
    return 1


def _abstract_scalars(expr: sp.Basic, table: dict[sp.Dummy, sp.Expr]) -> sp.Basic:
    """``expr`` with each scalar coefficient of a product that is not a number replaced by a fresh symbol
    (recorded in ``table``): sympy's matrix simplification asks for the sign and zero-ness of every
    coefficient, which for (n-2)...(n-50) costs seconds; the symbols are put back in the coefficients."""
    if isinstance(expr, sp.MatMul):
        args = []
        for a in expr.args:
            if not getattr(a, "is_Matrix", False) and not a.is_Number:
                d = sp.Dummy("c")
                table[d] = a
                args.append(d)
            else:
                args.append(_abstract_scalars(a, table))
        return sp.MatMul(*args)
    if isinstance(expr, (sp.MatAdd, sp.Transpose)):
        return type(expr)(*(_abstract_scalars(a, table) for a in expr.args))
    return expr


def normal_form(expr: MatrixExpr, facts: Facts = NO_FACTS) -> dict[tuple[MatrixExpr, ...], sp.Expr] | None:
    """``expr`` as {canonical product of matrix factors: scalar coefficient} (see the module docstring).

    Coefficients are summed but not expanded (a coefficient may be 0 without looking it). An empty dict means ``expr`` is the zero matrix for every n. None when the expanded form may have
    more than MAX_TERMS terms (:func:`term_bound`; not attempted).

    Paper: eq:2n_system, eq:dotE.
    """
    if term_bound(expr) > MAX_TERMS:
        return None
    table: dict[sp.Dummy, sp.Expr] = {}
    e = sp.expand(sp.expand(_abstract_scalars(expr, table)).doit())
    if e == 0 or getattr(e, "is_ZeroMatrix", False):
        return {}
    args = e.args if isinstance(e, sp.MatAdd) else (e,)
    out: dict[tuple[MatrixExpr, ...], sp.Expr] = {}
    keys: dict[tuple[MatrixExpr, ...], tuple[str, ...]] = {}
    for term in args:
        if getattr(term, "is_ZeroMatrix", False):
            continue
        coeff, mats = (term.as_coeff_matrices() if isinstance(term, sp.MatMul) else (sp.Integer(1), [term]))
        factors = _cancel(tuple(_symmetric(f, facts) for f in mats))
        if _vanishes(factors, facts):
            continue
        if term.shape == (1, 1):
            flipped = _cancel(tuple(_transpose(f, facts) for f in reversed(factors)))
            factors = min(factors, flipped, key=_key)
        keys[factors] = _key(factors)
        out[factors] = out.get(factors, sp.Integer(0)) + coeff
    # coefficients stay unexpanded (expanding (n-2)...(n-50) costs seconds); the zero test is the caller's
    back = {f: c.xreplace(table) for f, c in out.items()}
    return {f: c for f, c in sorted(back.items(), key=lambda fc: keys[fc[0]]) if c != 0}


def is_zero_given(expr: MatrixExpr, facts: Facts = NO_FACTS) -> bool:
    """True when ``expr`` is the zero matrix for every n by the facts: every coefficient of its normal form
    is identically 0 in n and the other scalars (:func:`general_n.identically_zero_in_n`); False means
    "not shown", not "nonzero".

    Paper: eq:2n_system, eq:dotE.
    """
    form = normal_form(expr, facts)
    zero = form is not None and all(identically_zero_in_n(c, N) is True for c in form.values())
    if zero:
        record_given(expr, facts)
    return zero


def record_given(expr: MatrixExpr, facts: Facts) -> None:
    """Record ``expr`` = 0 given ``facts`` as a ``matrix-identity`` witness (its facts as names)."""
    pairs = tuple((str(a.name), str(b.name)) for run in facts.zero_products if len(run) == 2
                  for a, b in [run] if isinstance(a, sp.MatrixSymbol) and isinstance(b, sp.MatrixSymbol))
    record_matrix_zero(expr, symmetric=tuple(str(x.name) for x in facts.symmetric), annihilates=pairs,
                       note=facts.said, unexpressed_facts=len(pairs) < len(facts.zero_products))


def ddt(expr: MatrixExpr, rates: Mapping[sp.MatrixSymbol, MatrixExpr]) -> MatrixExpr:
    """d/dt of a matrix expression by the Leibniz rule on non-commutative products.

    ``rates`` gives X' for each time-dependent symbol X; every other matrix symbol (M, A_sh, P) and every
    scalar coefficient is constant. Sums, products with scalar coefficients, transposes and matrix symbols
    are differentiated; anything else raises ValueError (an inverse of a time-dependent matrix is not met).

    Paper: eq:dotE.
    """
    if isinstance(expr, sp.MatAdd):
        return sp.MatAdd(*(ddt(a, rates) for a in expr.args))
    if isinstance(expr, sp.MatMul):
        coeff, mats = expr.as_coeff_matrices()
        terms = []
        for k, f in enumerate(mats):
            d = ddt(f, rates)
            if not getattr(d, "is_ZeroMatrix", False):
                terms.append(coeff * sp.MatMul(*mats[:k], d, *mats[k + 1:]))
        return sp.MatAdd(*terms) if terms else sp.ZeroMatrix(*expr.shape)
    if isinstance(expr, sp.Transpose):
        return ddt(expr.arg, rates).T
    if isinstance(expr, sp.MatrixSymbol):
        return rates.get(expr, sp.ZeroMatrix(*expr.shape))
    if isinstance(expr, (sp.ZeroMatrix, sp.Identity)):
        return sp.ZeroMatrix(*expr.shape)
    if isinstance(expr, sp.Inverse) and not ddt(expr.arg, rates).is_ZeroMatrix:
        raise ValueError(f"d/dt of the inverse of a time-dependent {expr.arg} is not written")
    if isinstance(expr, sp.Inverse):
        return sp.ZeroMatrix(*expr.shape)
    raise ValueError(f"cannot differentiate {expr!r} ({type(expr).__name__})")


def diagonal_product_row(d: sp.IndexedBase, y: sp.IndexedBase, i: sp.Symbol, n: sp.Expr = N) -> sp.Expr:
    """Row i of D y, D = diag(d_1, ..., d_n), as the sum over k = 1..n of delta_ik d_k y_k, evaluated for a
    generic index 1 <= i <= n (n is written i + p with p >= 0 so that sympy sees i <= n).

    The result is d_i y_i for every n; a caller compares it with the row it needs.

    Paper: eq:2n_system (M^{-1} = diag(1/m_i) acts row by row), eq:massmatrix.
    """
    k = sp.Dummy("k", integer=True, positive=True)
    p = sp.Dummy("p", integer=True, nonnegative=True)
    return sp.Sum(sp.KroneckerDelta(i, k) * d[k] * y[k], (k, 1, n)).subs(n, i + p).doit()


def is_diagonal_inverse(m: sp.IndexedBase, d: sp.IndexedBase | sp.Expr, i: sp.Symbol, j: sp.Symbol) -> bool:
    """(M D)_ij = delta_ij for M = diag(m_k), D = diag(d_k), generic indices i, j in 1..n, by sympy's
    Kronecker-delta summation over k = 1..n: then D = M^{-1} for every n. ``d`` is an IndexedBase or a
    function of the summation index given as a Lambda (d = Lambda(k, 1/m[k]) is the true inverse).

    The sum is delta_ij m_i d_j; it is decided in the two cases i = j and i != j (where the delta is 0).

    Paper: eq:massmatrix, eq:2n_system.
    """
    k = sp.Dummy("k", integer=True, positive=True)
    p = sp.Dummy("p", integer=True, nonnegative=True)
    q = sp.Dummy("q", integer=True, nonnegative=True)
    dk = d(k) if isinstance(d, sp.Lambda) else d[k]
    # the sum over k = 1..n with i, j <= n (n = i + j + p + q is at least both)
    s = sp.Sum(sp.KroneckerDelta(i, k) * m[k] * sp.KroneckerDelta(k, j) * dk, (k, 1, i + j + p + q)).doit()
    diff = s - sp.KroneckerDelta(i, j)
    if diff.has(sp.Sum, sp.Piecewise):
        return False
    on_diagonal = sp.simplify(diff.subs(j, i)) == 0
    off_diagonal = sp.simplify(diff.xreplace({sp.KroneckerDelta(i, j): 0, sp.KroneckerDelta(j, i): 0})) == 0
    return bool(on_diagonal and off_diagonal)


def quadratic_form_summand(entry: sp.Lambda, x: sp.IndexedBase, k: sp.Symbol, n: sp.Expr = N) -> sp.Expr | None:
    """The summand s_k of <W x, x> = sum_{k=1..n} s_k for W_kj = entry(k, j): the inner sum over j = 1..n of
    x_k W_kj x_j, evaluated for a generic index 1 <= k <= n (Kronecker-delta summation). None when the inner
    sum does not collapse to a closed term, or when a term of W_kj has no factor delta_kj (W is not diagonal
    in a form seen here: sympy's summation of a dense term over a symbolic range can take minutes).

    Paper: eq:massmatrix.
    """
    j = sp.Dummy("j", integer=True, positive=True)
    p = sp.Dummy("p", integer=True, nonnegative=True)
    delta = sp.KroneckerDelta(k, j)
    if not all(delta in sp.Mul.make_args(term) for term in sp.Add.make_args(sp.expand(entry(k, j), deep=False))):
        return None
    inner = sp.Sum(x[k] * entry(k, j) * x[j], (j, 1, n)).subs(n, k + p).doit()
    inner = inner.subs(p, n - k)
    return None if inner.has(sp.Sum, sp.Piecewise) else inner


def positive_square_coefficient(summand: sp.Expr, xk: sp.Expr) -> sp.Expr | None:
    """c when ``summand`` = c x_k^2 with c free of x_k and positive by its symbols' assumptions, else None;
    then a sum of such summands over k = 1..n is > 0 unless every x_k = 0, for every n.

    Paper: eq:massmatrix.
    """
    c = sp.cancel(summand / xk ** 2)
    return c if not c.has(xk) and c.is_positive is True else None


def linear_in(expr: sp.Expr, table: Mapping[sp.Symbol, MatrixExpr]) -> MatrixExpr | None:
    """The matrix expression sum_s c_s table[s] when the scalar ``expr`` is sum_s c_s s, linear in the
    symbols of ``table`` (each standing for a 1 x 1 product, an inner product or a squared norm) with
    coefficients c_s free of them and no other term; None otherwise (a judged formula of another shape).

    Paper: eq:dotE, eq:deriv1, eq:dotEb.
    """
    e = sp.expand(expr)
    syms = [s for s in table if e.has(s)]
    coeffs = {s: e.coeff(s) for s in syms}
    if any(c.has(*table) for c in coeffs.values()) or sp.expand(e - sum(c * s for s, c in coeffs.items())) != 0:
        return None
    if not coeffs:
        return None
    return sp.MatAdd(*(c * table[s] for s, c in coeffs.items()))


def decide_for_every_n(residual: MatrixExpr, facts: Facts, *, argument: str, exact_at: Callable[[int], bool | None],
                       finite_scope: str) -> Decision:
    """Is the matrix expression ``residual`` (sizes in n, scalar coefficients possibly in n) zero for every n?

    ``holds`` with strength ``proof`` when every coefficient of its :func:`normal_form` is identically 0 in n
    and the other scalars (``argument`` names what ran, for the scope). Otherwise each nonzero coefficient
    is a scalar in n; :func:`general_n.decide_against_reference` (against 0) looks for an n0 past the integer
    roots of its polynomial factors in n and runs the caller's exact test ``exact_at(n0)`` there: a failure
    is an exact counterexample at n0. Undetermined (strength finite, ``finite_scope``) when neither.

    Paper: eq:dotE, eq:deriv1, eq:dotEb.
    """
    form = normal_form(residual, facts)
    if form is None:
        return Decision(None, f"the expression is too large to normalise (more than {MAX_TERMS} terms)", finite_scope,
                        Strength.FINITE)
    undecided = []
    for factors, c in form.items():
        if identically_zero_in_n(c, N) is True:
            continue
        d = decide_against_reference(c, sp.Integer(0), N, reference_argument=argument, exact_at=exact_at,
                                     finite_scope=finite_scope)
        if d.holds is False:
            return d
        undecided.append(f"{sp.sstr(c)[:80]} (of {'*'.join(map(str, factors))})")
    if undecided:
        return Decision(None, f"no general-n argument: the coefficients {undecided} of the normal form are not shown "
                        "to be 0", finite_scope, Strength.FINITE)
    record_given(residual, facts)
    return Decision(True, f"the normal form is 0 ({argument})", f"symbolic n: {argument}", Strength.PROOF)


def transpose_rows(entry: sp.Lambda, y: sp.IndexedBase, n: sp.Expr = N) -> dict[str, sp.Expr] | None:
    """Row k of W^T y for W of size (n-1) x n with W_ij = entry(i, j): sum over i = 1..n-1 of W_ik y_i, for the
    boundary rows k = 1 and k = n and a generic interior row 2 <= k <= n - 1 (Kronecker-delta summation).

    Returns {"first": row 1, "interior": row k, "last": row n, "k": the generic k} with k = 2 + r and
    n - 1 = k + p (r, p >= 0 symbols), so every row is the one for every n >= 2 (the interior rows for n >= 3);
    None when a sum does not collapse.

    Paper: eq:shape_comp_conv (P^T is injective), eq:conv_integral.
    """
    i = sp.Dummy("i", integer=True, positive=True)
    r = sp.Symbol("r", integer=True, nonnegative=True)
    p = sp.Symbol("p", integer=True, nonnegative=True)
    k = 2 + r
    try:
        rows = {"first": sp.Sum(entry(i, 1) * y[i], (i, 1, 1 + p)).doit(),          # n - 1 = 1 + p
                "interior": sp.Sum(entry(i, k) * y[i], (i, 1, k + p)).doit(),        # n - 1 = k + p >= k
                "last": sp.Sum(entry(i, 2 + p) * y[i], (i, 1, 1 + p)).doit()}        # k = n = 2 + p
    except RecursionError:       # sympy's delta summation recurses without end on some products of deltas
        return None
    if any(row.has(sp.Sum, sp.Piecewise) for row in rows.values()):
        return None
    return {**rows, "k": k}


def injective_by_induction(rows: Mapping[str, sp.Expr], y: sp.IndexedBase) -> bool:
    """W^T y = 0 forces y = 0 (y of size n - 1), by induction on the rows of :func:`transpose_rows`: row 1 = 0
    gives y_1 = 0 (row 1 is c y_1 with c != 0), and the generic row k (2 <= k <= n - 1) = 0 with y_{k-1} = 0 is
    c y_k with c != 0, so y_k = 0. False when a step does not force it.

    Paper: eq:shape_comp_conv.
    """
    k = rows["k"]

    def forces_zero(row: sp.Expr, unknown: sp.Expr) -> bool:
        c = sp.cancel(sp.expand(row) / unknown)
        return not c.has(sp.Indexed) and c.is_zero is False

    step = rows["interior"].xreplace({y[k - 1]: 0})
    return forces_zero(rows["first"], y[1]) and forces_zero(step, y[k])
