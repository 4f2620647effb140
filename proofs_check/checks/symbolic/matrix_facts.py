"""Identities for every chain length n: matrices of symbolic size, and rows at a symbolic index.

Two procedures, both exact and free of any concrete n.

- **Matrix level** (:func:`matrix_zero`): an expression in sympy ``MatrixSymbol``s of symbolic size
  (P of shape (n-1, n), A_sh (n-1, n-1), M, V (n, n), vectors (n, 1)), block matrices allowed, is
  reduced to the zero matrix using only *facts* the paper states, given as rewrite rules: M^T = M and
  V^T = V (diagonal), A_sh^T = A_sh, P 1 = 0 (and its transpose 1^T P^T = 0). Nothing else is known about
  the symbols, so a zero found holds for every n and every matrix with these properties.
- **Row level** (:func:`row_at`): row i of a product whose entries the paper gives by formulas in i and
  k (P_ik = delta_{k,i+1} - delta_{k,i}, (M^-1)_ik = delta_ik / m_i, 1_k = 1) is the sum over k of
  Kronecker deltas with symbolic bounds, evaluated by sympy. The index and n are written with
  nonnegative integer slacks (i = lo + a, n = i + c + b), so every case of the resulting Piecewise is
  decided for all admissible i and n at once: a generic interior row, and each boundary row separately.

A judged row formula is then compared with the row derived here by
:func:`proofs_check.checks.symbolic.general_n.decide_against_reference` (identically equal: ``proof``;
different: refuted at an n0 by the check's own exact test, or undetermined). :func:`decide_rows` does
that for several rows and combines the answers.

Paper: eq:linear, eq:1card, eq:linearsol, eq:z_second_order, stmt:app-energy-identity, eq:linear_homogeneous,
rem:displacement, lemma:stiff_dissip (B symmetric when A_sh commutes with P P^T).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import sympy as sp

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic.algebra import residual_decision, row_witness
from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference
from proofs_check.checks.symbolic.witness_export import record_matrix_zero
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Strength

#: the number of blocks, as the statements write it (integer, positive)
N = SYMBOLS["n"]

#: slacks of a symbolic index: i = lo + A_SLACK, n = i + offset + B_SLACK (both >= 0)
A_SLACK = sp.Symbol("a", integer=True, nonnegative=True)
B_SLACK = sp.Symbol("b", integer=True, nonnegative=True)

#: the summation index of a row
K = sp.Symbol("k", integer=True)

#: bound of sympy count_ops of a matrix expression that is rewritten (the paper's are < 60)
MAX_MATRIX_OPS = 400


def shapes() -> dict[str, sp.MatrixSymbol]:
    """The paper's matrices and vectors at symbolic size n (eq:massmatrix, eqcrawl, eq:reduced)."""
    n = N
    return {"P": sp.MatrixSymbol("P", n - 1, n), "A_sh": sp.MatrixSymbol("A_sh", n - 1, n - 1),
            "M": sp.MatrixSymbol("M", n, n), "V": sp.MatrixSymbol("V", n, n), "1": sp.MatrixSymbol("1", n, 1),
            "x": sp.MatrixSymbol("x", n, 1), "v": sp.MatrixSymbol("v", n, 1), "z": sp.MatrixSymbol("z", n - 1, 1),
            "L": sp.MatrixSymbol("L", n - 1, 1), "F": sp.MatrixSymbol("F", n, 1)}


def paper_facts(S: Mapping[str, sp.MatrixSymbol]) -> list[tuple[sp.Basic, sp.Basic]]:
    """The facts as rewrite rules: M, V diagonal (so symmetric), A_sh symmetric, P 1 = 0, 1^T P^T = 0."""
    P, one = S["P"], S["1"]
    return [(sp.Transpose(S["M"]), S["M"]), (sp.Transpose(S["V"]), S["V"]), (sp.Transpose(S["A_sh"]), S["A_sh"]),
            (P * one, sp.ZeroMatrix(P.shape[0], 1)), ((P * one).T, sp.ZeroMatrix(1, P.shape[0])),
            (one.T * P.T, sp.ZeroMatrix(1, P.shape[0]))]


def _blocks(expr: sp.MatrixExpr) -> list[sp.MatrixExpr]:
    """The blocks of a (collapsed) block matrix, or the expression itself."""
    collapsed = sp.block_collapse(expr)
    if isinstance(collapsed, sp.BlockMatrix):
        return list(collapsed.blocks)
    return [collapsed]


def _is_zero_matrix(e: sp.Basic) -> bool:
    return bool(getattr(e, "is_ZeroMatrix", False)) or e == 0


def rewrite(expr: sp.MatrixExpr, facts: Sequence[tuple[sp.Basic, sp.Basic]]) -> sp.MatrixExpr:
    """``expr`` expanded, with the facts applied until nothing changes (at most 8 rounds)."""
    e = sp.expand(expr.doit())
    for _ in range(8):
        before = e
        for old, new in facts:
            e = e.xreplace({old: new}).subs(old, new)
        e = sp.expand(e.doit())
        if e == before:
            break
    return e


def scalar_canonical(expr: sp.MatrixExpr, facts: Sequence[tuple[sp.Basic, sp.Basic]]) -> sp.MatrixExpr:
    """A 1 x 1 expression with each term replaced by the first (in sympy's order) of it and its transpose:
    a 1 x 1 matrix is its own transpose (x'^T A x = x^T A^T x'), the one fact about scalars used."""
    if tuple(expr.shape) != (1, 1):
        return expr
    terms = expr.args if isinstance(expr, sp.MatAdd) else (expr,)
    chosen = [min(t, rewrite(sp.Transpose(t).doit(), facts), key=sp.default_sort_key) for t in terms]
    return sp.expand(sp.MatAdd(*chosen).doit())


def matrix_zero(expr: sp.MatrixExpr, facts: Sequence[tuple[sp.Basic, sp.Basic]], *,
                scalar_transposes: bool = False) -> bool | None:
    """Is the matrix expression (of symbolic size) the zero matrix, by the facts alone?

    True: every block reduces to the zero matrix by expansion and the rewrite rules (and, with
    ``scalar_transposes``, by :func:`scalar_canonical` on a 1 x 1 result). None: not shown (a nonzero
    symbolic residue is no proof of a nonzero matrix: the facts given may be too few).
    """
    if sp.count_ops(expr) > MAX_MATRIX_OPS:
        return None
    blocks = _blocks(expr)
    for b in blocks:
        r = rewrite(b, facts)
        if scalar_transposes and not _is_zero_matrix(r):
            r = scalar_canonical(r, facts)
        if not _is_zero_matrix(r):
            return None
    symmetric = tuple(str(new.name) for old, new in facts
                      if isinstance(old, sp.Transpose) and isinstance(new, sp.MatrixSymbol) and old.arg == new)
    zero = tuple((str(old.args[0].name), str(old.args[1].name)) for old, new in facts
                 if isinstance(old, sp.MatMul) and len(old.args) == 2 and _is_zero_matrix(new)
                 and all(isinstance(a, sp.MatrixSymbol) for a in old.args))
    implied = {(b, a) for a, b in zero}  # Y^T X^T = 0 follows from X Y = 0

    def transposed_pair(old: sp.Basic) -> bool:
        if isinstance(old, sp.Transpose):
            old = sp.Transpose(old.arg).doit()
        return (isinstance(old, sp.MatMul) and len(old.args) == 2
                and all(isinstance(a, sp.Transpose) and isinstance(a.arg, sp.MatrixSymbol) for a in old.args)
                and (str(old.args[0].arg.name), str(old.args[1].arg.name)) in implied)

    # X W -> W X (X a name): the fact X W = W X, a hypothesis such as A_sh commuting with P P^T
    commutes = tuple((old.args[0], sp.MatMul(*old.args[1:])) for old, new in facts
                     if isinstance(old, sp.MatMul) and isinstance(new, sp.MatMul) and len(old.args) > 1
                     and isinstance(old.args[0], sp.MatrixSymbol) and new.args == (*old.args[1:], old.args[0]))
    expressible = len(symmetric) + len(zero) + len(commutes) + sum(
        1 for old, new in facts if _is_zero_matrix(new) and transposed_pair(old))
    for b in blocks:  # the witnesses: each block is 0 given the facts (checked again by proofs_check.recheck)
        if expressible == len(facts):
            record_matrix_zero(b, symmetric=symmetric, annihilates=zero, commutes=commutes)
        else:  # a fact the witness syntax has no form for (e.g. A_sh commuting with P P^T): not exported
            record_matrix_zero(b, symmetric=symmetric, annihilates=zero, unexpressed_facts=True)
    return True


# ---------------------------------------------------------------------- entries and rows
def p_entry(r: sp.Expr, c: sp.Expr) -> sp.Expr:
    """P_rc = delta_{c, r+1} - delta_{c, r} (1-based; P is (n-1) x n, (P x)_i = x_{i+1} - x_i)."""
    return sp.KroneckerDelta(r + 1, c) - sp.KroneckerDelta(r, c)


def pt_entry(r: sp.Expr, c: sp.Expr) -> sp.Expr:
    """(P^T)_rc = P_cr."""
    return p_entry(c, r)


def diagonal_entry(d: sp.IndexedBase) -> Callable[[sp.Expr, sp.Expr], sp.Expr]:
    """The entries of diag(d_1, ..., d_n): delta_rc d_r."""
    return lambda r, c: sp.KroneckerDelta(r, c) * d[r]


def row_of(entry: Callable[[sp.Expr, sp.Expr], sp.Expr], vector: Callable[[sp.Expr], sp.Expr],
           i: sp.Expr, length: sp.Expr, *, index: sp.Symbol = K) -> sp.Expr:
    """Row i of (matrix) * (vector): sum_{k=1}^{length} entry(i, k) vector(k), with symbolic bounds
    (``index`` is the summation index: a nested row needs its own)."""
    return sp.Sum(entry(i, index) * vector(index), (index, 1, length)).doit()


def row_at(row: Callable[[sp.Expr], sp.Expr], *, lo: int, gap: int) -> sp.Expr | None:
    """The row ``row(i)`` (a Piecewise in i and n from :func:`row_of`) at every i >= lo with i <= n - gap:
    i = lo + a, n = i + gap + b with a, b >= 0 integers, so each condition is decided for all such i, n.
    Returned with a -> i - lo and b -> n - i - gap (so in the generic index i and n again); None if a
    condition stays undecided."""
    i = sp.Symbol("i", integer=True)
    e = row(i).subs({N: i + gap + B_SLACK}).subs({i: lo + A_SLACK})
    e = sp.piecewise_fold(e)
    if e.has(sp.Piecewise) or e.has(sp.KroneckerDelta) or e.has(sp.Sum):
        return None
    return sp.expand(sp.expand(e).xreplace({A_SLACK: i - lo, B_SLACK: N - i - gap}))


def as_vector(row: Callable[[sp.Expr], sp.Expr], *, lo: int = 1, gap: int = 0) -> Callable[[sp.Expr], sp.Expr]:
    """The row ``row(i)``, derived for every lo <= i <= n - gap by :func:`row_at`, as a vector k -> entry k
    (valid over that range of k only: use it in a sum over the same range). Raises ValueError if the
    row did not reduce."""
    i = sp.Symbol("i", integer=True)
    entry = row_at(row, lo=lo, gap=gap)
    if entry is None:
        raise ValueError("the row did not reduce to one formula for every index")
    return lambda k: entry.xreplace({i: k})


def row_at_boundary(row: Callable[[sp.Expr], sp.Expr], index: Callable[[sp.Expr], sp.Expr], *,
                    n_min: int) -> sp.Expr | None:
    """The row at a boundary index ``index(n)`` (e.g. 1, or n) for every n >= n_min: n = n_min + b."""
    n_val = n_min + B_SLACK
    e = sp.piecewise_fold(row(index(n_val)).subs(N, n_val))
    if e.has(sp.Piecewise) or e.has(sp.KroneckerDelta) or e.has(sp.Sum):
        return None
    return sp.expand(e).subs(B_SLACK, N - n_min)


# ---------------------------------------------------------------------- exact tests at one n
def polynomial_nonzero(expr: sp.Expr) -> bool:
    """True when ``expr``, expanded, is a nonzero polynomial with rational coefficients in symbols and
    generic functions (independent indeterminates): then it is not identically 0, shown without
    simplify (which is slow on the large residuals of a test at n = 13). False means "not shown"."""
    e = sp.expand(expr)
    if e == 0:
        return False
    functions = e.atoms(sp.core.function.AppliedUndef)
    # a symbol inside a generic function's argument (t in L(t)) is no generator: if it also appears
    # outside the functions, the Poly below fails and nothing is concluded
    inner = set().union(*(f.free_symbols for f in functions))
    gens = sorted((e.atoms(sp.Symbol) - inner) | functions, key=sp.default_sort_key)
    if not gens:
        return False
    try:
        poly = sp.Poly(e, *gens, domain=sp.QQ)
    except (sp.PolificationFailed, sp.GeneratorsNeeded, sp.CoercionFailed, sp.polys.polyerrors.PolynomialError):
        return False
    return not poly.is_zero


def exact_decision(residual: sp.Expr, *, failed: str, scope: str, where: dict) -> Decision | None:
    """algebra.residual_decision (strength finite), with a nonzero polynomial residual refuted at once."""
    if polynomial_nonzero(residual):
        return Decision(False, failed, scope, Strength.FINITE, {**where, **row_witness(residual)})
    return residual_decision(residual, failed=failed, scope=scope, strength=Strength.FINITE, where=where)


# ---------------------------------------------------------------------- deciding judged rows
def decide_rows(rows: Sequence[tuple[str, sp.Expr, sp.Expr]], *, argument: str,
                exact_at: Callable[[int], bool | None], finite: Decision, tested: Sequence[int]) -> Decision:
    """Decide judged rows against rows derived for symbolic n, after the check's exact finite loop.

    Parameters
    ----------
    rows:
        (label, judged, reference): the judged row formula and the one derived for every n (in the
        statement's symbols, n among them).
    argument:
        one sentence naming the derivation that ran (it covers every n >= 2).
    exact_at:
        the check's exact test at one n (True holds, False fails, None undecided), called past its range
        where a judged row differs from the reference (see decide_against_reference).
    finite:
        the decision of the finite loop over ``tested`` (it held there: a failure is returned before).

    Returns
    -------
    Decision
        ``proof`` when every judged row is identically its reference; a refutation at n0 (finite strength,
        exact) when one differs and the exact test fails there; otherwise ``finite``'s decision, with the
        reason no general-n argument covers the judged form. A disagreement between the two arguments is
        undetermined (general_n.cross_check).
    """
    evidence = []
    for label, judged, reference in rows:
        general = decide_against_reference(judged, reference, N, reference_argument=argument, exact_at=exact_at,
                                           finite_scope=finite.scope)
        general = cross_check(general, [], True, tested=list(tested))
        if general.holds is None:
            return Decision(True, f"{finite.evidence}; {label}: {general.evidence}", finite.scope, Strength.FINITE)
        if general.holds is False:
            return Decision(False, f"{label}: {general.evidence}", general.scope, general.strength,
                            general.counterexample)
        evidence.append(label)
    what = f"{evidence[0]} is identically the derived one" if len(evidence) == 1 else \
        f"{', '.join(evidence)} are identically the derived ones"
    return Decision(True, f"{finite.evidence}; for every n: {argument}, and the judged {what}",
                    f"symbolic n: {argument}; and {finite.scope} exactly",
                    Strength.PROOF)
