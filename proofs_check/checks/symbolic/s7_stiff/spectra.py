"""The spectra of Section 7: the eigenvalues of P P^T, the lower bound on lambda_min(B), and the symmetry of B.

stmt:eig-PPT (lambda_j of P P^T, exact for n = 2..N and by the eigenvector argument for general n),
stmt:lambda-min-B (lambda_min(B) >= the judged bound, B = P P^T A_sh / m) and its use, which needs B
symmetric (A_sh commuting with P P^T).

Paper: stmt:eig-PPT, stmt:lambda-min-B, eq:Vcoerc, eq:dotV (lemma:stiff_dissip).
"""

from __future__ import annotations

import random
from collections.abc import Callable

import mpmath
import sympy as sp
from sympy.polys.polyerrors import BasePolynomialError

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import is_zero, n_range, n_scope, spd_integer_matrix, symmetric_symbols
from proofs_check.checks.symbolic.inequalities import (
    DIGITS,
    SIMPLIFY_MAX_OPS,
    at_most,
    constant_sign,
    proved_nonnegative,
    sample_points,
)
from proofs_check.checks.symbolic.matrix_facts import matrix_zero, paper_facts, shapes
from proofs_check.checks.symbolic.witness_export import (
    record_counterexample,
    record_equal,
    record_nonnegative,
    record_sign,
    record_zero,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict

#: a formula for the j-th eigenvalue of P P^T as a function of (j, n)
EigFormula = Callable[[sp.Expr, sp.Expr], sp.Expr]


#: mpmath precision (digits) and tolerance of the lambda_min(B) bound with non-scalar A_sh: the
#: eigenvalues are O(10..1e3) and well conditioned (similar to a symmetric matrix), so 1e-30 is exact
#: for our purpose while the margins checked are > 1e-6
MP_DIGITS = 40


MP_TOL = mpmath.mpf("1e-30")


def true_eig(j: sp.Expr, n: sp.Expr) -> sp.Expr:
    """The j-th eigenvalue of P P^T: stmt:eig-PPT's recorded correction, which check_eig_PPT verifies
    (for general n), read from the registry rather than written here again."""
    p = paper_statement("stmt:eig-PPT").part("eigenvalue")
    return p.parse(p.corrected).subs({SYMBOLS["j"]: j, SYMBOLS["n"]: n})


def PPT(n: int) -> sp.Matrix:
    """P P^T, (n-1) x (n-1) tridiagonal (2, -1)."""
    P = projection_matrix(n)
    return sp.Matrix(P * P.T)


#: precision (bits) of the first ball in which det(v I - P P^T) is evaluated at a judged value v, doubled
#: up to ROOT_MAX_BITS: a value e^-60 off an eigenvalue gives a determinant ~1e-26, signed at 128 bits; the
#: largest (~1230 digits) bounds the work of a value that is an eigenvalue (its ball always holds 0)
ROOT_START_BITS = 128
ROOT_MAX_BITS = 4096


def not_an_eigenvalue(value: sp.Expr, n: int) -> str | None:
    """A certificate that the exact real constant ``value`` is not an eigenvalue of P P^T (size n - 1), or None.

    det(v I - P P^T) (the integer characteristic polynomial, from the matrix) is evaluated on a ball of v
    (python-flint/Arb, rounded outward) at doubling precision; a ball that excludes 0 proves v is not a
    root, however close to one it lies (2 + e^-60 at n = 2). Returns the certificate as text (the ball),
    None when every ball up to ROOT_MAX_BITS holds 0 (v may be an eigenvalue) or Arb cannot evaluate v.
    """
    from proofs_check.certified.arbexpr import eval_constant, working_precision
    from proofs_check.certified.constants import charpoly_PPT
    from proofs_check.errors import ExpressionError

    poly = charpoly_PPT(n)
    bits = ROOT_START_BITS
    while bits <= ROOT_MAX_BITS:
        try:
            with working_precision(bits):
                det = poly(eval_constant(value, real_analytic=True))
                if det > 0 or det < 0:
                    return f"det(v I - P P^T) in {det.str(5, radius=True)} != 0 (Arb, {bits} bits)"
        except (ExpressionError, ValueError, ZeroDivisionError, TypeError):
            return None
        bits *= 2
    return None


#: the largest degree bound (see :func:`degree_bound`) of a value whose minimal polynomial sympy is asked
#: for, when the value is not in a cyclotomic field this module reduces in (a radical): sympy's cost grows
#: with the degrees it composes (sqrt(2) + sqrt(3) - sqrt(5 + 2 sqrt(6)) at n = 12 is ~2 s with a bound of 64)
MINPOLY_MAX_DEGREE = 256


def degree_bound(value: sp.Expr) -> int | None:
    """An upper bound of the degree over Q of the algebraic constant ``value``, or None when ``value`` has a
    node other than rationals, +, *, integer and rational powers, and cos/sin of rational multiples of pi.

    The value lies in Q(zeta_L)(radicals): its degree divides phi(L) times the product of the radicals'
    indices (each radical q-th root of an element adds a factor <= q, its base's own bound counted in)."""
    from proofs_check.checks.symbolic.cyclotomic import NotCyclotomic, field_order

    try:
        bound = int(sp.totient(field_order(value, {})))
    except NotCyclotomic:
        return None
    for node in sp.preorder_traversal(value):
        if node.is_Rational or isinstance(node, (sp.Add, sp.Mul, sp.cos, sp.sin)):
            continue
        if isinstance(node, sp.Pow) and node.exp.is_Rational:
            bound *= int(node.exp.q)
            continue
        if node is sp.pi:  # inside a cos/sin argument (rational, checked above); elsewhere sympy says NotAlgebraic
            continue
        return None
    return bound


def spectrum_mismatch(expr: sp.Expr, n: int) -> tuple[bool | None, str]:
    """Is {expr(j, n): j = 1..n-1} exactly the spectrum of P P^T (with multiplicity)?  (decided, why)

    ``expr`` is in the paper's symbols j, n. False when a value is certified not to be an eigenvalue
    (:func:`not_an_eigenvalue`: det(v I - P P^T) signed in ball arithmetic) or shown exactly not to be
    one, or when the values are all eigenvalues but two coincide. True when each value is an exact root
    of the characteristic polynomial and the n - 1 values are distinct (P P^T is symmetric with n - 1
    simple eigenvalues, so the multisets agree). A value is an exact root when its reduction in a
    cyclotomic field (:mod:`~proofs_check.checks.symbolic.cyclotomic`) vanishes, or else when its minimal
    polynomial (sympy, for a degree bound <= MINPOLY_MAX_DEGREE) divides the characteristic polynomial.
    None when neither is shown: a value that is not algebraic (exp(-60)) or past those budgets, and is not
    separated from the spectrum.
    """
    from proofs_check.certified.constants import charpoly_PPT
    from proofs_check.checks.symbolic.cyclotomic import MAX_FIELD_DEGREE, is_root

    j_, n_ = SYMBOLS["j"], SYMBOLS["n"]
    lam = sp.Symbol("lam")
    charpoly = charpoly_PPT(n)
    vals = [expr.subs({j_: j, n_: n}) for j in range(1, n)]
    for j, v in enumerate(vals, start=1):
        certificate = not_an_eigenvalue(v, n)
        if certificate is not None:
            if witnesses.active():  # the same integer polynomial, at the exact judged value
                x = sp.Symbol("x")
                det = sp.Add(*(int(c) * x ** i for i, c in enumerate(charpoly.coeffs())))
                record_counterexample(det, {x: v}, det.subs(x, v), note=(
                    f"det(x I - P P^T) at n = {n} is nonzero at the judged value x = lambda_{j}: not an eigenvalue"))
            return False, f"the value at j = {j} is not an eigenvalue: {certificate}"
    for j, v in enumerate(vals, start=1):
        root = is_root(expr, {j_: sp.Integer(j), n_: sp.Integer(n)}, charpoly)
        if root is False:
            return False, (f"the value at j = {j} is not an eigenvalue: det(v I - P P^T) reduces to a nonzero element "
                           "of a cyclotomic field (exact)")
        if root:
            continue
        bound = degree_bound(v)
        if bound is None:
            return None, (f"the value at j = {j} is not shown algebraic (no cyclotomic form with phi(L) <= "
                          f"{MAX_FIELD_DEGREE}, and a node other than rationals, radicals and cos/sin of rational "
                          "multiples of pi), and its ball is not separated from the spectrum")
        if bound > MINPOLY_MAX_DEGREE:
            return None, (f"the value at j = {j} has degree bound {bound} > MINPOLY_MAX_DEGREE = {MINPOLY_MAX_DEGREE}: "
                          "its minimal polynomial is not computed (work budget)")
        try:
            q = sp.minimal_polynomial(v, lam)
        except (NotImplementedError, ValueError, TypeError, BasePolynomialError) as exc:
            return None, f"sympy finds no minimal polynomial of the value at j = {j} ({type(exc).__name__})"
        if sp.rem(PPT(n).charpoly(lam).as_expr(), q, lam) != 0:
            return False, f"the minimal polynomial of the value at j = {j} does not divide the characteristic polynomial"
    # every value is an exact eigenvalue and the eigenvalues are > 1e-3 apart (n <= 50), so two values
    # within 10^-(DIGITS/2) of each other are the same eigenvalue
    nums = sorted(sp.N(v, DIGITS) for v in vals)
    if all(b - a > sp.Float(10) ** (-DIGITS // 2) for a, b in zip(nums, nums[1:])):
        return True, "each value is an exact root of the characteristic polynomial, and they are distinct"
    return False, "every value is an eigenvalue, but two coincide (an eigenvalue is missed)"


def eig_formula_holds(formula: EigFormula, n: int) -> bool | None:
    """True when {formula(j, n): j = 1..n-1} is exactly the spectrum of P P^T (with multiplicity), False
    when it is certainly not, None when neither is shown (see :func:`spectrum_mismatch`)."""
    return spectrum_mismatch(formula(SYMBOLS["j"], SYMBOLS["n"]), n)[0]


def eigenvector_rows(theta_of_j: Callable[[sp.Expr, sp.Expr], sp.Expr]) -> dict[str, sp.Expr]:
    """Residuals of (P P^T v - lambda v)_i for v_i = sin(i theta), lambda = 2 - 2cos(theta).

    Rows: 'interior' (generic i, 2 <= i <= n-2), 'first' (i = 1: v_0 = sin 0 = 0 drops), 'last'
    (i = n-1: v_n is absent). The residuals are reduced with expand_trig; the last one is
    sin(n theta) (identically), so it vanishes iff sin(n theta) = 0.
    """
    i = sp.Symbol("i", integer=True)
    n = sp.Symbol("n", integer=True, positive=True)
    j = sp.Symbol("j", integer=True, positive=True)
    th = theta_of_j(j, n)
    lam = 2 - 2 * sp.cos(th)
    v = lambda idx: sp.sin(idx * th)
    rows = {
        "interior": -v(i - 1) + 2 * v(i) - v(i + 1) - lam * v(i),
        "first": 2 * v(1) - v(2) - lam * v(1),
        "last": -v(n - 2) + 2 * v(n - 1) - lam * v(n - 1),
    }
    return {k: sp.simplify(sp.expand_trig(r)) for k, r in rows.items()}


def eigenvector_identities() -> dict[str, sp.Expr]:
    """The rows of (P P^T - lambda) v for v_i = sin(i t), lambda = 2 - 2cos(t), as trig identities in a
    generic angle t, the index i and n: 'interior' (generic i), 'first' (i = 1: v_0 = sin 0 = 0 drops) and
    'last' (i = n - 1, v_n absent: the row is sin(n t) identically, so the residual minus sin(n t))."""
    i, t = sp.Symbol("i", integer=True), sp.Symbol("t", real=True)
    n = sp.Symbol("n", integer=True, positive=True)
    lam = 2 - 2 * sp.cos(t)
    v = lambda idx: sp.sin(idx * t)
    return {"interior": -v(i - 1) + 2 * v(i) - v(i + 1) - lam * v(i),
            "first": 2 * v(1) - v(2) - lam * v(1),
            "last": -v(n - 2) + 2 * v(n - 1) - lam * v(n - 1) - v(n)}


def _trig_zero(row: sp.Expr) -> bool:
    """Is ``row`` identically 0, by sympy's expand_trig and :func:`is_zero`?  The row itself (not its
    expansion) is recorded as the ``identity`` witness: the re-checker has the addition formulas."""
    with witnesses.suspended():
        zero = is_zero(sp.expand_trig(sp.expand(row)))
    if zero:
        record_zero(row, note="a row of (P P^T - (2 - 2cos t)) v = 0 with v_i = sin(i t), for every t")
    return zero


def general_n_eigen(theta_of_j: Callable[[sp.Expr, sp.Expr], sp.Expr]) -> tuple[bool, str]:
    """The closed-form eigenvector argument for symbolic n: (all rows vanish, text of the last row).

    The three rows of :func:`eigenvector_identities` are identities in t (zero tests, each recorded as a
    witness); at t = theta_j the last row is sin(n theta_j), which vanishes when n theta_j is pi times an
    integer polynomial in the integers j, n (recorded as a ``sine-zero`` witness)."""
    from proofs_check.checks.symbolic.s7_stiff.witness import sine_vanishes

    n = sp.Symbol("n", integer=True, positive=True)
    j = sp.Symbol("j", integer=True, positive=True)
    rows = [_trig_zero(r) for r in eigenvector_identities().values()]
    th = theta_of_j(j, n)
    record_equal(sp.Mul(n, th, evaluate=False), n * th, note="n theta_j")
    last_vanishes = sine_vanishes(n * th, (j, n), note="the row i = n - 1 at t = theta_j: v_n = sin(n theta_j) = 0")
    return all(rows) and last_vanishes, str(sp.sin(n * th))


def _as_formula(expr: sp.Expr) -> EigFormula:
    """``expr`` in the paper's symbols j, n as a function of (j, n)."""
    j, n = SYMBOLS["j"], SYMBOLS["n"]
    return lambda jj, nn: expr.subs({j: jj, n: nn})


def general_n_theta(expr: sp.Expr) -> sp.Expr | None:
    """theta(j, n) when ``expr`` has the form 2 - 2 cos(theta) (the form the eigenvector argument needs)."""
    w = sp.Wild("w")
    match = sp.expand(expr).match(2 - 2 * sp.cos(w))
    return match[w] if match else None


def decide_eigenvalues(cfg: RunConfig, expr: sp.Expr) -> Decision:
    """Is {expr(j, n) : j = 1..n-1} the spectrum of P P^T?  Exact for n = 2..n_max; for general n by the
    eigenvector argument (v_i = sin(i theta)) when expr = 2 - 2 cos(theta(j, n)).

    Paper: stmt:eig-PPT.
    """
    formula = _as_formula(expr)
    bad, unknown, why = [], [], {}
    for n in n_range(cfg):
        ok, why[n] = spectrum_mismatch(expr, n)
        if ok is None:
            unknown.append(n)
        elif not ok:
            bad.append(n)
    if bad:
        n0 = bad[0]
        spectrum = sorted(float(x) for x in PPT(n0).eigenvals(multiple=True))
        values = sorted(float(sp.N(formula(sp.Integer(j), sp.Integer(n0)))) for j in range(1, n0))
        return Decision(False, f"not the spectrum of P P^T for n = {bad} (n = {n0}: {why[n0]}; spectrum {spectrum}, "
                        f"formula gives {values} to 15 digits)", n_scope(cfg), Strength.FINITE,
                        {"n": n0, "spectrum": spectrum, "values": values, "fails_for_n": bad, "why": why[n0]})
    if unknown:
        return Decision(None, f"not decided for n = {unknown} (n = {unknown[0]}: {why[unknown[0]]})",
                        n_scope(cfg), Strength.FINITE)
    return _for_every_n(cfg, expr)


#: the largest n at which the exact minimal-polynomial test runs (its cost grows fast: ~1 s at n = 24);
#: past it, the judged values are separated from the proved spectrum in ball arithmetic
EXACT_SPECTRUM_MAX_N = 24
#: bits of the balls that separate a judged value from the spectrum past EXACT_SPECTRUM_MAX_N
SEPARATION_BITS = 128


def reference_spectrum_argument() -> tuple[bool, str]:
    """The proof, for symbolic n, that the registry's correction 2 - 2cos(theta_j) is the spectrum of
    P P^T: the eigenvector rows (generic i, i = 1, i = n - 1) vanish with v_i = sin(i theta_j), and
    theta_j increases strictly in j with 0 < theta_1 and theta_{n-1} < pi, so the n - 1 values are
    distinct (cos decreases strictly on (0, pi)) and each v has v_1 = sin(theta_j) > 0: n - 1
    eigenpairs of a matrix of size n - 1, the whole spectrum. Returns (proved, the argument in words).

    Paper: stmt:eig-PPT.
    """
    j, n = SYMBOLS["j"], SYMBOLS["n"]
    theta = general_n_theta(true_eig(j, n))
    if theta is None:
        return False, "the correction is not of the form 2 - 2 cos(theta_j)"
    record_equal(true_eig(j, n), 2 - 2 * sp.cos(theta), note="the correction is 2 - 2 cos(theta_j)")
    rows, _ = general_n_eigen(lambda jj, nn: theta.subs({j: jj, n: nn}))
    gaps = [sp.simplify(theta.subs(j, j + 1) - theta), sp.simplify(theta.subs(j, 1)),
            sp.simplify(sp.pi - theta.subs(j, n - 1))]
    distinct = all(g.is_positive for g in gaps)
    if distinct:
        raw = (theta.subs(j, j + 1) - theta, theta.subs(j, 1), sp.pi - theta.subs(j, n - 1))
        for r, g, what in zip(raw, gaps, ("theta_{j+1} - theta_j", "theta_1", "pi - theta_{n-1}")):
            if r != g:
                record_equal(r, g, note=f"{what}, simplified")
            record_nonnegative(g, strict=True, note=(
                f"{what} > 0, so 0 < theta_1 < ... < theta_{{n-1}} < pi; the n - 1 values 2 - 2cos(theta_j) are "
                "then distinct by the cited fact that cos decreases strictly on (0, pi) (not computed), and "
                "v_1 = sin(theta_j) > 0 (v != 0)"))
    return bool(rows and distinct), (f"v_i = sin(i theta_j), theta_j = {theta}, satisfies the generic "
                                     "row and the boundary rows i = 1, n - 1; theta_j increases strictly in (0, pi), "
                                     "so the n - 1 eigenvalues are distinct")


def _spectrum_at(expr: sp.Expr, n0: int) -> bool | None:
    """The judged formula at n = n0 against the spectrum: exactly (:func:`spectrum_mismatch`) up to
    EXACT_SPECTRUM_MAX_N; past it False when a judged value's ball is disjoint from every ball of the
    proved spectrum 2 - 2cos(k pi/n0) (a certified counterexample), else None."""
    formula = _as_formula(expr)
    if n0 <= EXACT_SPECTRUM_MAX_N:
        return spectrum_mismatch(expr, n0)[0]
    from proofs_check.certified.arbexpr import eval_constant, working_precision
    from proofs_check.errors import ExpressionError

    try:
        with working_precision(SEPARATION_BITS):
            spectrum = [eval_constant(true_eig(sp.Integer(k), sp.Integer(n0))) for k in range(1, n0)]
            for jj in range(1, n0):
                value = eval_constant(formula(sp.Integer(jj), sp.Integer(n0)))
                if not any(value.overlaps(ball) for ball in spectrum):
                    return False
    except (ExpressionError, ValueError, ZeroDivisionError):
        return None
    return None


def _for_every_n(cfg: RunConfig, expr: sp.Expr) -> Decision:
    """After the exact finite loop agreed: the judged formula against the proved spectrum for every n
    (:func:`~proofs_check.checks.symbolic.general_n.decide_against_reference`), the reversed order
    j -> n - j an alternative. Undecided there, the verdict stays the finite loop's, with the reason."""
    from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference

    j, n = SYMBOLS["j"], SYMBOLS["n"]
    proved, argument = reference_spectrum_argument()
    finite = Decision(True, f"the spectrum of P P^T for {n_scope(cfg)} (exact: each value a root of the "
                      "characteristic polynomial, values distinct)", n_scope(cfg), Strength.FINITE)
    if not proved:
        return Decision(True, f"{finite.evidence}; no general-n argument: {argument}", finite.scope, Strength.FINITE)
    reference = true_eig(j, n)
    general = decide_against_reference(expr, reference, n, reference_argument=argument,
                                       exact_at=lambda n0: _spectrum_at(expr, n0), finite_scope=n_scope(cfg),
                                       alternatives=(reference.subs(j, n - j),))
    tested = list(n_range(cfg))
    if general.holds is None:
        return Decision(True, f"{finite.evidence}; {general.evidence}", finite.scope, Strength.FINITE)
    decided = cross_check(general, [], True, tested=tested)
    if decided.holds is True:
        return Decision(True, f"the spectrum of P P^T for every n: {general.evidence} (and exactly for "
                        f"{n_scope(cfg)})", f"{general.scope}; and {n_scope(cfg)} exactly", Strength.PROOF)
    return decided


def check_eig_PPT(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:eig-PPT: the eigenvalues of P P^T are the judged formula lambda_j(j, n), j = 1..n-1.

    The paper prints 2 - 2cos(j pi/(n-1)); the spectrum is 2 - 2cos(j pi/n).

    Paper: stmt:eig-PPT (Section 7, citing Gregory-Karney Example 7.4).
    """
    lam = sp.Symbol(r"\lambda_j")
    return judge(statement, ("eigenvalue",), lambda v: decide_eigenvalues(cfg, v["eigenvalue"]),
                 latex=lambda v: sp.latex(sp.Eq(lam, v["eigenvalue"])),
                 tolerance=("none: exact for the finite n (ball signs of det(v I - P P^T), cyclotomic reduction or "
                            "minimal polynomials); symbolic for general n"),
                 consequences=("stmt:lambda-min-B, hyp:stiffbody and eq:dotV depend on lambda_min(P P^T), which is "
                               "2 - 2cos(pi/n) < 2 - 2cos(pi/(n-1)): the printed lambda_min bound and the printed (A6) "
                               "threshold are too large; eq:delta_cond's third bound already uses cos(pi/n)."))


# ---------------------------------------------------------------------- lambda_min(B)
def lambda_min_kI(n: sp.Expr) -> sp.Expr:
    """lambda_min(B) for A_sh = k I: (k/m) lambda_1(P P^T), lambda_1 from stmt:eig-PPT's verified correction."""
    return SYMBOLS["k"] / SYMBOLS["m"] * true_eig(sp.Integer(1), n)


def lambda_bound_holds(bound: sp.Expr, n: int, Ash: sp.Matrix | None = None, m: sp.Expr = sp.Integer(1)) -> bool:
    """True when every eigenvalue of B = P P^T A_sh / m is >= bound(k, m, n), k = min eig A_sh.

    ``bound`` is an expression in the paper's k, m, n. A_sh = None means A_sh = I (k = 1): then
    lambda_min(B) = lambda_min_kI exactly and the test is exact; for a matrix A_sh it runs in mpmath
    at MP_DIGITS digits with tolerance MP_TOL.
    """
    k_, m_, n_ = SYMBOLS["k"], SYMBOLS["m"], SYMBOLS["n"]
    if Ash is None:
        s = at_most(bound.subs({k_: 1, m_: m, n_: n}), lambda_min_kI(n).subs({k_: 1, m_: m}))
        return s is not None and s >= 0
    with mpmath.workdps(MP_DIGITS):
        A = mpmath.matrix(Ash.tolist())
        k = min(mpmath.eigsy(A)[0])
        B = mpmath.matrix(PPT(n).tolist()) * A / mpmath.mpf(str(m))
        ev = mpmath.eig(B, left=False, right=False)
        ev = ev[0] if isinstance(ev, tuple) else ev
        lam_min = min(mpmath.re(e) for e in ev)
        b = sp.lambdify(k_, bound.subs({m_: m, n_: n}), "mpmath")(k)
        return bool(lam_min >= b - MP_TOL)


def _lambda_bound_at(bound: sp.Expr, n: int) -> tuple[bool | None, dict]:
    """Is 0 < bound(k, m, n) <= lambda_min(B) for every k, m > 0 at this n?  (decided, counterexample)"""
    k, m = SYMBOLS["k"], SYMBOLS["m"]
    b, lam = bound.subs(SYMBOLS["n"], n), lambda_min_kI(sp.Integer(n))
    ratio = sp.cancel(b / lam)
    points = [{k: 1, m: 1}] if not ratio.free_symbols else sample_points((k, m))
    if ratio.free_symbols and proved_nonnegative(lam - b) and b.is_positive:
        return True, {}
    unknown = False
    for pt in points:
        up, pos = at_most(b.subs(pt), lam.subs(pt)), constant_sign(b.subs(pt))
        if (up is not None and up < 0) or (pos is not None and pos <= 0):
            return False, {"n": n, "k": pt[k], "m": pt[m], "lambda_min_B": lam.subs(pt), "bound": b.subs(pt),
                           "why": "bound > lambda_min(B)" if up is not None and up < 0 else "bound <= 0"}
        unknown = unknown or up is None or pos is None
    return (None if unknown or ratio.free_symbols else True), {}


def reduction_to_kI(square: Callable[[sp.MatrixExpr], sp.MatrixExpr] = lambda S: S * S) -> tuple[bool, str]:
    """The step from A_sh = k I to every SPD A_sh with min eig k, for every size q (MatrixSymbols): with
    A_sh = S S, S symmetric and invertible (S = A_sh^(1/2)) and G = P P^T,

    (1) S (G A_sh) S^-1 = S G S, so m B = G A_sh and S G S have the same eigenvalues;
    (2) x^T (S G S) x = (S x)^T G (S x) >= lambda_min(G) |S x|^2 (G symmetric);
    (3) |S x|^2 = x^T A_sh x >= k |x|^2.

    The identities (1)-(3) are reduced to 0 by sympy (``square`` writes A_sh in S; a wrong one, such as
    A_sh = S, fails them); the inequalities are the Rayleigh quotient's definition. So m lambda_min(B) >= k lambda_min(P P^T), with equality for A_sh = k I (S = sqrt(k) I).
    Returns (the identities reduced to 0, the argument in words).

    Paper: stmt:lambda-min-B.
    """
    q = sp.Symbol("q", integer=True, positive=True)
    S, G, x = sp.MatrixSymbol("S", q, q), sp.MatrixSymbol("G", q, q), sp.MatrixSymbol("x", q, 1)
    A = square(S)
    identities = (S * (G * A) * S.I - S * G * S,
                  ((S * x).T * G * (S * x)).subs(S.T, S) - x.T * S * G * S * x,
                  ((S * x).T * (S * x)).subs(S.T, S) - x.T * A * x)
    reduced = [sp.simplify(sp.expand(e)) for e in identities]
    ok = all(r == 0 or isinstance(r, sp.ZeroMatrix) for r in reduced)
    return ok, ("for every size q (symbolic): S (P P^T A_sh) S^-1 = S P P^T S with A_sh = S^2, and x^T S P P^T S x "
                ">= lambda_min(P P^T) x^T A_sh x >= k lambda_min(P P^T) |x|^2, so lambda_min(B) >= (k/m) lambda_min(P P^T)")


def decide_lambda_bound(cfg: RunConfig, bound: sp.Expr) -> Decision:
    """Is lambda_min(B) >= bound(k, m, n) > 0 for every n >= 2, m > 0 and SPD A_sh with min eig k?

    For A_sh = k I, lambda_min(B) = (k/m) lambda_1(P P^T) (stmt:eig-PPT); that case is extremal, since
    P P^T A_sh is similar to A_sh^(1/2) P P^T A_sh^(1/2), whose eigenvalues are >= k lambda_1. Exact for
    n = 2..N; for general n when bound = r (k/m) lambda_1 with 0 < r(n) <= 1 proved by sympy; and, as
    evidence, seeded SPD integer A_sh (mpmath).

    Paper: stmt:lambda-min-B.
    """
    n = SYMBOLS["n"]
    bad, unknown = [], []
    for nn in n_range(cfg):
        ok, cex = _lambda_bound_at(bound, nn)
        if ok is False:
            bad.append(cex)
        elif ok is None:
            unknown.append(nn)
    scope = f"A_sh = k I exactly for {n_scope(cfg)}"
    if bad:
        c = bad[0]
        return Decision(False, f"the bound fails for n = {[b['n'] for b in bad]}: at n = {c['n']}, k = {c['k']}, "
                        f"m = {c['m']}, lambda_min(B) = {sp.N(c['lambda_min_B'], 6)} but the bound is "
                        f"{sp.N(c['bound'], 6)} ({c['why']}; A_sh = kI attains lambda_min(B) = (k/m)(2 - 2cos(pi/n)))",
                        scope, Strength.PROOF, {**c, "fails_for_n": [b["n"] for b in bad]})
    if unknown:
        return Decision(None, f"sympy cannot compare the bound with lambda_min(B) for n = {unknown}", scope,
                        Strength.FINITE)
    rng = random.Random(cfg.seed)
    spd_bad = [nn for nn in n_range(cfg)
               if not lambda_bound_holds(bound, nn, spd_integer_matrix(nn - 1, rng), sp.Integer(3))]
    if spd_bad:
        return Decision(False, f"the bound exceeds lambda_min(B) for a seeded SPD A_sh (m = 3) at n = {spd_bad}",
                        scope + f"; seeded SPD A_sh (mpmath {MP_DIGITS} digits)", Strength.EVIDENCE,
                        {"n": spd_bad[0], "fails_for_n": spd_bad})
    ratio = sp.cancel(bound / lambda_min_kI(n))
    ratio = sp.simplify(ratio) if sp.count_ops(ratio) <= SIMPLIFY_MAX_OPS else ratio
    general = not ratio.free_symbols - {n} and bool(ratio.is_positive) and proved_nonnegative(1 - ratio) is True
    reduced, reduction = reduction_to_kI()
    spd = (f"seeded SPD integer A_sh, m = 3 (mpmath {MP_DIGITS} digits) for {n_scope(cfg)}; general A_sh: "
           + (reduction if reduced else "the reduction to A_sh = k I did not reduce to 0 (not shown)"))
    if general and not reduced:
        return Decision(True, f"the bound is r (k/m) lambda_min(P P^T) with r = {ratio}, 0 < r <= 1 for every n, "
                        "for A_sh = k I; the reduction of a general SPD A_sh to it did not verify",
                        f"general n, A_sh = k I; {scope}; {spd}", Strength.FINITE)
    if general:
        return Decision(True, f"the bound is r (k/m) lambda_min(P P^T) with r = {ratio}, 0 < r <= 1 for every n "
                        f"(lambda_min(B) = (k/m)(2 - 2cos(pi/n)) for A_sh = kI, the extremal case){'' if ratio != 1 else ', with equality for A_sh = kI'}; "
                        "also for seeded non-scalar SPD A_sh", f"general n and {scope}; {spd}", Strength.PROOF)
    return Decision(True, f"0 < bound <= lambda_min(B) exactly for {n_scope(cfg)} (no general-n argument for this "
                    "form); also for seeded non-scalar SPD A_sh", f"{scope}; {spd}", Strength.FINITE)


def quadratic_form_counterexample() -> tuple[sp.Matrix, sp.Matrix, sp.Expr, sp.Expr]:
    """A_sh SPD (n = 3) and z with <P P^T A_sh z, z> < 0: (A_sh, z, <Bz,z> m, lambda_min(B) m)."""
    Ash = sp.Matrix([[10, 3], [3, 1]])
    z = sp.Matrix([0, 1])
    q = (z.T * PPT(3) * Ash * z)[0, 0]
    lam_min = min(sp.Matrix(PPT(3) * Ash).eigenvals())
    return Ash, z, q, lam_min


def record_quadratic_form_counterexample(Ash: sp.Matrix, z: sp.Matrix, lam_min: sp.Expr) -> None:
    """The witnesses of :func:`quadratic_form_counterexample`: m <Bz, z> = z^T P P^T A_sh z (n = 3, A_sh general
    symmetric) at the point A_sh, z is the recorded negative value (a ``counterexample``); A_sh's eigenvalues and
    m lambda_min(B) are > 0 (``sign`` witnesses: A_sh is SPD, and lambda_min(B) is no help)."""
    a = symmetric_symbols(2, "a")
    zs = sp.Matrix(sp.symbols("z1 z2", real=True))
    form = (zs.T * PPT(3) * a * zs)[0, 0]
    point = {a[0, 0]: Ash[0, 0], a[0, 1]: Ash[0, 1], a[1, 1]: Ash[1, 1], zs[0]: z[0], zs[1]: z[1]}
    record_counterexample(form, point, form.xreplace(point), note="m <B z, z> at n = 3 for an SPD A_sh: negative")
    for e in Ash.eigenvals():
        record_sign(e, 1, note="an eigenvalue of A_sh: A_sh is SPD")
    record_sign(lam_min, 1, note="m lambda_min(B) > 0 at the same A_sh")


def check_lambda_min_B(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:lambda-min-B, the bound: lambda_min(B) >= the judged lower_bound(k, m, n) > 0.

    The paper prints 2(k/m)(1 - cos(pi/(n-1))); A_sh = k I gives lambda_min(B) = 2(k/m)(1 - cos(pi/n)).

    Paper: stmt:lambda-min-B (Section 7, after eq:delta_cond).
    """
    lam = sp.Symbol(r"\lambda_{\min}")
    return judge(statement, ("lower_bound",), lambda v: decide_lambda_bound(cfg, v["lower_bound"]),
                 latex=lambda v: sp.latex(sp.GreaterThan(lam, v["lower_bound"])),
                 tolerance=f"A_sh = kI: exact; non-scalar A_sh: mpmath eigenvalues at {MP_DIGITS} digits, slack {MP_TOL}",
                 consequences=("hyp:stiffbody's threshold is derived from it (too large by the same shift); eq:delta_cond's "
                               "third bound already uses cos(pi/n) and is consistent with the corrected value. Using lambda_min as a "
                               "bound on <Bz,z> also needs B symmetric, which is eq:Vcoerc's gap."))


def general_n_commuting_B(*, commuting: bool = True, scalar: bool = True) -> bool:
    """The repair of lemma:stiff_dissip's gap for every n, at symbolic size (P of shape (n-1, n)): A_sh = k I
    commutes with P P^T; if A_sh commutes with P P^T (a rewrite rule A_sh P P^T -> P P^T A_sh), then
    B = P P^T A_sh / m is symmetric (B^T = A_sh P P^T / m, with A_sh^T = A_sh), and d/dt <B z, z>/2 = <B z, z'>
    (z'^T B z = z^T B z' for symmetric B: a 1 x 1 matrix is its transpose). ``commuting`` and ``scalar``
    drop the commutation fact or the A_sh = k I step (the controls of the tests).

    Paper: stmt:lambda-min-B, eq:Vcoerc, eq:dotV (lemma:stiff_dissip).
    """
    S = shapes()
    P, Ash = S["P"], S["A_sh"]
    z, zd = sp.MatrixSymbol("z", P.shape[0], 1), sp.MatrixSymbol("zdot", P.shape[0], 1)
    k, m = sp.Symbol("k", positive=True), SYMBOLS["m"]
    q = P.shape[0]
    kI = (k * sp.Identity(q)) if scalar else sp.MatrixSymbol("K", q, q)
    facts = paper_facts(S) + ([(Ash * P * P.T, P * P.T * Ash)] if commuting else [])
    B = P * P.T * Ash / m
    return bool(matrix_zero(P * P.T * kI - kI * P * P.T, paper_facts(S))
                and matrix_zero(B.T - B, facts)
                and matrix_zero((zd.T * B * z + z.T * B * zd) / 2 - z.T * B * zd, facts, scalar_transposes=True))


def check_B_symmetry(cfg: RunConfig) -> Verdict:
    """stmt:lambda-min-B, its use: <Bz,z> >= lambda_min ||z||^2 and d/dt <Bz,z>/2 = <Bz,z'> need B symmetric.

    B = P P^T A_sh / m is symmetric iff A_sh commutes with P P^T (true for A_sh = k I). For a general SPD
    A_sh, as hyp:stiffbody ('k = min eig A_sh') allows, both steps of lemma:stiff_dissip's proof fail.

    Paper: stmt:lambda-min-B, eq:Vcoerc, eq:dotV (lemma:stiff_dissip).
    """
    Ash, z, q, lam_min = quadratic_form_counterexample()
    spd = all(e > 0 for e in Ash.eigenvals())
    t = sp.Symbol("t")
    zt = sp.Matrix([sp.Function("z1")(t), sp.Function("z2")(t)])
    Bm = PPT(3) * Ash
    ddt = sp.diff(sp.Rational(1, 2) * (zt.T * Bm * zt)[0, 0], t)
    chain_rule_gap = sp.expand(ddt - (zt.diff(t).T * Bm * zt)[0, 0])
    commutes_kI = all(is_zero(PPT(n) * sp.eye(n - 1) * 7 - 7 * sp.eye(n - 1) * PPT(n)) for n in n_range(cfg))
    general = general_n_commuting_B()
    gap = spd and q < 0 and lam_min > 0 and chain_rule_gap != 0 and commutes_kI
    if gap:
        record_quadratic_form_counterexample(Ash, z, lam_min)
        at = {zt[0]: 0, zt[1]: 1, zt[0].diff(t): 1, zt[1].diff(t): 0}
        record_counterexample(chain_rule_gap, at, chain_rule_gap.xreplace(at),
                              note="d/dt <Bz,z>/2 - <Bz,z'> (m = 1, n = 3) at z = e_2, z' = e_1: nonzero")
    repair = ("for every n (matrices of symbolic size): A_sh = k I commutes with P P^T, and commuting makes B "
              f"symmetric and d/dt <Bz,z>/2 = <Bz,z'>; exactly for {n_scope(cfg)}" if general else
              f"A_sh = k I commutes with P P^T for {n_scope(cfg)}")
    return Verdict(
        status=Status.GAP if gap else Status.HOLDS,
        scope=f"explicit SPD counterexample, n = 3, exact; {repair}",
        evidence=(f"for A_sh = {Ash.tolist()} (SPD) and z = e_2, m<Bz,z> = {q} < 0 although m lambda_min(B) = "
                  f"{tex(sp.nsimplify(lam_min))} > 0, and d/dt <Bz,z>/2 - <Bz,z'> = {tex(chain_rule_gap)} != 0; then "
                  "V(z, 0) = <Bz,z>/2 < 0, so eq:Vcoerc fails. The proof needs A_sh P P^T = P P^T A_sh (e.g. "
                  "A_sh = k I), or V rebuilt on the A_sh-inner product, in which B is self-adjoint")
        if gap else "no counterexample found",
        printed=r"\langle \mathbb{B}z,z\rangle \ge \lambda_{\min}\|z\|^2,\quad \mathbb{B}=\tfrac{1}{\bar m}PP^\top\mathbb{A}_{sh}",
        corrected=r"\text{valid if } \mathbb{A}_{sh}PP^\top = PP^\top\mathbb{A}_{sh}\ (\text{e.g. } \mathbb{A}_{sh}=k\,\mathbb{I})",
        consequences=("eq:Vcoerc, eq:dotV, lemma:stiff_dissip and th:attractor_stiff are proven only for A_sh commuting "
                      "with P P^T; for a general SPD A_sh the statement is not covered by the proof."),
        details={"counterexample_Ash": Ash.tolist(), "m_Bzz": int(q)},
        # the gap rests on one exact counterexample (certain); the repair's strength is that of its argument
        strength=Strength.PROOF if general and gap else Strength.FINITE,
    )
