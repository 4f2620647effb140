"""Deciding the formulas a statement's parts give: signs of exact constants, inequalities over positive
parameters, and identities with a counterexample where they fail.

The decision helpers every symbolic check of a judged statement shares: a judged formula is compared
with what the derivation gives, exactly where sympy decides, by a search over exact sample values
where it does not (a hit is a certain counterexample); neither means undecided, never false.

Paper: used by the checks of Sections 4, 5 and 7 (eq:dotEb, eq:F_estimate, hyp:stiffbody, eq:dotV, ...).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero
from proofs_check.checks.symbolic.witness_export import record_sign

#: working precision (digits) of the sign of an exact constant; candidates compared in these checks
#: differ by at least ~pi^2/n^2 > 1e-3 for n <= 100, far above 1e-25
DIGITS = 50


#: exact sample values of a positive constant, where a statement that sympy cannot decide is searched
#: for a counterexample: powers of 4 from 1/64 to 64 (exact, so a hit is a certain counterexample)
SAMPLES = tuple(sp.Rational(4) ** e for e in range(-3, 4))


#: sympy's simplify is tried only on expressions up to this size: on constants such as
#: (1 - cos(pi/9))/(1 - cos(pi/10)) it can run for minutes, and constants are signed numerically
SIMPLIFY_MAX_OPS = 40


#: at most this many sample points per search (the grid is thinned for many symbols)
MAX_POINTS = 800


#: the balls that sign a constant: SIGN_START_BITS first, doubled up to SIGN_MAX_BITS (~1230 digits),
#: so a constant as close to 0 as e^-60 (or 2^-2000) is signed, and the work stays a few milliseconds
SIGN_START_BITS = 128
SIGN_MAX_BITS = 4096


def ball_sign(expr: sp.Expr) -> int | None:
    """The sign of an exact real constant from a certified ball (python-flint/Arb) at doubling precision,
    or None when every ball up to SIGN_MAX_BITS holds 0 or Arb cannot evaluate the constant."""
    from proofs_check.certified.arbexpr import eval_constant, working_precision
    from proofs_check.errors import ExpressionError

    bits = SIGN_START_BITS
    while bits <= SIGN_MAX_BITS:
        try:
            with working_precision(bits):
                ball = eval_constant(expr, real_analytic=True)
                if ball > 0:
                    return 1
                if ball < 0:
                    return -1
        except (ExpressionError, ValueError, ZeroDivisionError, TypeError):
            return None
        bits *= 2
    return None


def constant_sign(expr: sp.Expr) -> int | None:
    """The sign (-1, 0, 1) of an exact real constant, or None when it cannot be decided.

    Signed by a certified ball at doubling precision (:func:`ball_sign`); a constant whose balls all
    hold 0 is 0 only where it simplifies to exactly 0. Where Arb cannot evaluate it, a value at least
    10^-(DIGITS/2) from 0 at DIGITS digits (sympy's evalf tracks its accuracy) is signed.
    """
    expr = sp.sympify(expr)
    if expr.is_Rational:
        return int(sp.sign(expr))
    if expr.free_symbols:
        return None
    signed = ball_sign(expr)
    if signed is not None:
        record_sign(expr, signed)  # the sign, for the independent re-checker
        return signed
    if is_zero(expr):
        return 0
    try:
        v = sp.N(expr, DIGITS)
    except (TypeError, ValueError):
        return None
    if not (v.is_Number and v.is_real):
        return None
    if abs(v) > sp.Float(10) ** (-DIGITS // 2):
        record_sign(expr, 1 if v > 0 else -1)
        return 1 if v > 0 else -1
    return 0 if is_zero(expr) else None


#: work budget of the rewriting in :func:`proved_nonnegative` (sympy count_ops of the input) and the largest
#: total degree of a function's argument in it: cancel and factor expand exp((n-2)...(n-12)) into a product
#: over its monomials and factor polynomials in all of them (minutes); the paper's bounds have arguments of
#: degree <= 1 (cos(pi/n)) and < 60 operations
FACTOR_MAX_OPS = 400
FACTOR_MAX_ARG_DEGREE = 4


def _arg_degree(expr: sp.Expr) -> int:
    """An upper bound of the total degree of ``expr`` in its symbols, without expanding it (a function of
    a symbol counts as 1, a negative power as its base's degree)."""
    if not expr.free_symbols:
        return 0
    if expr.is_Add:
        return max(_arg_degree(a) for a in expr.args)
    if expr.is_Mul:
        return sum(_arg_degree(a) for a in expr.args)
    if expr.is_Pow and expr.exp.is_Integer:
        return abs(int(expr.exp)) * _arg_degree(expr.base)
    return 1


def within_factor_budget(expr: sp.Expr) -> bool:
    """True when :func:`proved_nonnegative` may rewrite ``expr``: at most FACTOR_MAX_OPS operations, and
    every function in it (cos, exp, ...) of an argument of degree <= FACTOR_MAX_ARG_DEGREE in the symbols."""
    if sp.count_ops(expr) > FACTOR_MAX_OPS:
        return False
    return all(_arg_degree(a) <= FACTOR_MAX_ARG_DEGREE for f in expr.atoms(sp.Function) for a in f.args)


def proved_nonnegative(expr: sp.Expr) -> bool | None:
    """True when sympy proves ``expr`` >= 0 for every value of its symbols (after cancel and factor),
    False when it proves it negative for every value, None otherwise (also past :func:`within_factor_budget`,
    a count of the work, so that the answer does not depend on the machine)."""
    expr = sp.sympify(expr)
    if not within_factor_budget(expr):
        return None
    e = sp.factor(sp.cancel(expr))     # no simplify: slow on these expressions, and rarely decisive
    if e.is_nonnegative:
        return True
    if e.is_negative:
        return False
    return None


def at_most_one(ratio: sp.Expr) -> bool:
    """True when ``ratio`` <= 1 is proved: exactly for a constant, by sympy for every value of its symbols."""
    if not ratio.free_symbols:
        s = constant_sign(1 - ratio)
        return s is not None and s >= 0
    return proved_nonnegative(1 - ratio) is True


def at_most(value: sp.Expr, truth: sp.Expr) -> int | None:
    """For constants: 1 if value < truth, 0 if equal, -1 if value > truth, None if undecided."""
    return constant_sign(truth - value)


def sample_points(symbols: tuple[sp.Symbol, ...]) -> list[dict[sp.Symbol, sp.Expr]]:
    """Every assignment of SAMPLES to ``symbols`` (7^len points; used for 1-2 symbols)."""
    points: list[dict[sp.Symbol, sp.Expr]] = [{}]
    for s in symbols:
        points = [{**p, s: v} for p in points for v in SAMPLES]
    return points


def _values(s: sp.Symbol, per: int) -> tuple[sp.Expr, ...]:
    """Sample values of ``s`` by its assumptions: positive powers of 4, also 0 and negatives as allowed."""
    pos = SAMPLES[:: max(1, (len(SAMPLES) - 1) // max(per - 1, 1))] if per < len(SAMPLES) else SAMPLES
    if s.is_positive:
        return pos
    if s.is_nonnegative:
        return (sp.Integer(0),) + pos
    return (sp.Integer(0),) + pos + tuple(-v for v in pos)


def grid(symbols: Iterable[sp.Symbol]) -> list[dict[sp.Symbol, sp.Expr]]:
    """Exact sample points for ``symbols`` (by their assumptions), thinned to about MAX_POINTS."""
    syms = sorted(set(symbols), key=str)
    per = len(SAMPLES)
    while per > 2 and max(1, per + 3) ** len(syms) > MAX_POINTS:
        per -= 2
    return [dict(zip(syms, vals)) for vals in itertools.product(*(_values(s, per) for s in syms))][:MAX_POINTS]


#: sample points whose value cannot be signed after which nonnegative_or_witness stops looking for a
#: negative one (it then answers None: undecided, never a wrong True or False)
MAX_UNDECIDED_POINTS = 3


def nonnegative_or_witness(expr: sp.Expr, points: Iterable[Mapping[sp.Symbol, sp.Expr]] | None = None
                           ) -> tuple[bool | None, dict]:
    """Is ``expr`` >= 0 for every value of its symbols (their assumptions)?

    (True, {}) when sympy proves it; (False, point) at the first exact sample point where it is negative;
    (None, {}) otherwise.
    """
    expr = sp.sympify(expr)
    if not expr.free_symbols:
        s = constant_sign(expr)
        return (None, {}) if s is None else ((True, {}) if s >= 0 else (False, {"value": expr}))
    if proved_nonnegative(expr) is True:
        return True, {}
    undecided = 0
    for pt in (grid(expr.free_symbols) if points is None else points):
        s = constant_sign(expr.subs(pt))
        if s is not None and s < 0:
            return False, {**{str(k): v for k, v in pt.items()}, "value": expr.subs(pt)}
        undecided += s is None
        if undecided >= MAX_UNDECIDED_POINTS:  # the values are constants sympy cannot sign (each try
            break                               # is a slow simplification): the verdict stays open
    return None, {}


def _atoms(expr: sp.Expr) -> list[sp.Basic]:
    """The variables of ``expr`` as a polynomial: its symbols, applied undefined functions, derivatives."""
    out = set(expr.atoms(sp.Derivative)) | set(expr.atoms(sp.core.function.AppliedUndef))
    inner = set().union(*(a.free_symbols for a in out)) if out else set()
    return sorted(out | (expr.free_symbols - inner), key=str)


def zero_or_term(expr: sp.Expr) -> tuple[bool | None, dict]:
    """Is ``expr`` identically 0 as a polynomial in its variables (symbols, undefined functions and
    their derivatives; rational in the symbols)?

    (True, {}) when exactly zero; (False, {"term", "coefficient"}) naming a monomial of the numerator
    whose exact coefficient is nonzero; (None, {}) when every coefficient is 0 in floating point but sympy
    cannot show it. The coefficients (constants) are decided one by one, so an undecidable constant
    costs a small simplification, not one of the whole expression.
    """
    e = sp.expand(expr)
    if e == 0:
        return True, {}
    num = sp.expand(sp.fraction(sp.together(e))[0])
    atoms = _atoms(num)
    dummies = [sp.Dummy(f"x{i}") for i in range(len(atoms))]
    poly_expr = num.xreplace(dict(zip(atoms, dummies)))
    try:
        poly = sp.Poly(poly_expr, *dummies) if dummies else None
    except sp.PolynomialError:
        poly = None
    if poly is None and dummies:  # not a polynomial in its variables: the old route, whole
        if is_zero(e):
            return True, {}
        return (False, {"term": "1", "coefficient": str(e)}) if constant_sign(e) in (-1, 1) else (None, {})
    terms = poly.terms() if poly is not None else [((), poly_expr)]
    undecided = False
    for monom, coeff in terms:
        sign = constant_sign(coeff)
        if sign in (-1, 1):
            term = sp.Mul(*(a ** k for a, k in zip(atoms, monom))) if monom else sp.Integer(1)
            return False, {"term": str(term), "coefficient": str(coeff)}
        undecided = undecided or sign is None
    return (None, {}) if undecided else (True, {})
