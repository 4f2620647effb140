"""Deciding a judged formula for every chain length n, against a form already proved for every n.

Several claims hold for every n >= 2, and their checks know a *reference*: a form of the truth proved
for symbolic n by an argument that ran (stmt:eig-PPT: the eigenvectors sin(i theta_j) satisfy the
generic and the boundary rows of P P^T; eq:1card_bis: summing eqcrawl with x_i' = u + alpha_i'). A
judged formula (the paper's, a revision's, a mutant) is then decided for every n as follows.

- **Proof for every n** (``holds``, strength ``proof``) means: judged - reference is identically 0 as
  an expression in a symbol n (declared ``integer=True, positive=True``) and the other symbols, shown
  by exact rewriting (expand, cancel, bounded simplify). The reference's argument covers every n, so
  the judged form does too. Nothing is concluded from finitely many n.
- **Refutation** (``fails``): judged - reference = P(n) R, where P is the product of the factors that
  are polynomials in n alone (rational coefficients; found as the content in Q[n] of each factor of the
  numerator and the denominator, by Gauss's lemma, then factored over Q) and R the rest. A nonzero
  polynomial of degree d has at most d roots, all of modulus below its Cauchy bound 1 + max|a_i/a_d|,
  and the integer ones are the roots of its linear factors over Q; so every integer n0 past the
  largest of them has P(n0) != 0, and if R(n0) is exactly nonzero (a nonzero value at a point of the
  other symbols), the judged form and the reference differ *as formulas* at n0. The check's own exact finite test at n0
  then decides that n: if it fails, n0 is an exact counterexample, which is certain whatever
  the rest of the argument. So a formula that agrees with the truth for n <= 50 only (plus a product
  (n-2)...(n-50)) is tested at n0 = 51 and refuted there, however small the check's own range of n.
- **Undetermined** otherwise: when the judged form differs from every proved form as an expression
  but no n0 was found, or the exact test at n0 holds (the forms differ as expressions but agree on the
  values the claim uses, e.g. the eigenvalues in another order), there is no argument for every n;
  the honest answer is undetermined, never ``holds`` with strength ``proof`` nor ``finite``.

The soundness of a refutation rests on the caller's exact test alone; the polynomial factors only
choose where to look. The soundness of a proof rests on the reference's argument and on exact
rewriting to 0. Only equality is decided: a judged *bound* weaker than a proved one (stmt:r-bound with
n mu_hat/(2M)) differs from it as an expression and is undetermined here; it needs a sign argument in n.

Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import sympy as sp

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic.algebra import is_zero
from proofs_check.results import Strength
from proofs_check.witnesses import cached

#: bound of the total degree (in all generators) of a numerator or denominator that is split: the paper's
#: small-n mutants have degree ~50; only the univariate content in n is factored (a product of 49 linear
#: factors, expanded, in ~0.03 s) and the Poly arithmetic before it is quadratic in the degree, so 500 stays
#: within a second; a formula of higher degree is not one a user submits on purpose
MAX_DEGREE = 500

#: at most this many generators (n, the other symbols, cos(j pi/n), ...) in a factor that is split: the
#: number of coefficients (in Q[n]) whose gcd is taken grows fast with them; the paper's parts use at most 4
MAX_GENERATORS = 10

#: expressions larger than this (sympy count_ops) are not rewritten: ``together`` and ``factor`` can
#: grow them without bound; the parser accepts 2000 characters, which stays well below
MAX_OPS = 4000

#: sympy's simplify (the last and slowest rewriting of the zero test) only below this size: it tries
#: many rewritings, each of which can grow an expression; the paper's differences have < 100 ops
SIMPLIFY_MAX_OPS = 400

#: candidates n0 tried past the largest integer root of the polynomial factors: the remaining factor
#: R vanishes at most at isolated n for the forms met (sin(n pi/2), (-1)^n + 1); 64 finds a non-root
#: of any such periodic factor of period <= 64, and bounds the work
MAX_CANDIDATES = 64

#: points of the other symbols at which the remaining factor is evaluated exactly (seeded): a nonzero
#: value at one point shows it is not identically 0; four points make a coincidental root unlikely
POINTS = 4
SEED = 20250101

#: draws of a value for a symbol with unusual assumptions (odd, prime, ...) before giving up that point
SAMPLE_TRIES = 16

#: digits of the mpmath look before the exact test of a point: only a speed-up (a value below
#: 10^-PRESCREEN_DIGITS is not used as a witness; a witness is always confirmed exactly)
PRESCREEN_DIGITS = 20

#: the strength of a refutation by an exact test at one n0: the project grades an exact counterexample
#: found at a concrete n as ``finite`` (decide_eigenvalues, decide_1card_bis, decide_r_bound), so a
#: misprint (judge.min_strength of its two halves) is graded alike whichever of the two finds it
REFUTATION_STRENGTH = Strength.FINITE


@dataclass(frozen=True)
class Beyond:
    """Where an expression in n is certainly nonzero: the point n0 and why.

    ``roots``: the integer roots of its factors that are polynomials in n alone (numerator and
    denominator, sorted); ``polynomial``: the product of those factors (numerator over denominator);
    ``rest``: the remaining factor, which was evaluated exactly at n0 and found nonzero there.
    """

    n0: int
    roots: tuple[int, ...]
    polynomial: sp.Expr
    rest: sp.Expr


def cauchy_bound(poly: sp.Poly) -> sp.Rational:
    """1 + max |a_i / a_d| for poly = a_d n^d + ... + a_0 (d >= 1): every complex root has a smaller modulus."""
    coeffs = poly.all_coeffs()
    lead = coeffs[0]
    return 1 + max(abs(sp.Rational(c) / lead) for c in coeffs[1:])


def _exact(expr: sp.Expr) -> sp.Expr:
    """``expr`` with each Float replaced by the exact rational it stores (a binary fraction), so that the
    factoring runs over Q; only the choice of n0 uses this, never a verdict."""
    floats = expr.atoms(sp.Float)
    return expr.xreplace({f: sp.Rational(f) for f in floats}) if floats else expr


def _generators(expr: sp.Expr) -> set[sp.Expr] | None:
    """The generators of ``expr`` as a polynomial over Q: its symbols and every other non-rational atom
    (cos(j pi/n), sqrt(2), pi, 1/n, ...). An irrational number taken as an indeterminate is sound here:
    a polynomial identity in an indeterminate stays true when a number is put in for it."""
    if expr.is_Rational:
        return set()
    if expr.is_Add or expr.is_Mul:
        gens: set[sp.Expr] = set()
        for a in expr.args:
            g = _generators(a)
            if g is None:
                return None
            gens |= g
        return gens
    if expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
        return _generators(expr.base)
    return {expr}


def _degree_bound(expr: sp.Expr) -> int:
    """An upper bound of the total degree of ``expr`` in its generators, without expanding it."""
    if expr.is_Rational:
        return 0
    if expr.is_Add:
        return max(_degree_bound(a) for a in expr.args)
    if expr.is_Mul:
        return sum(_degree_bound(a) for a in expr.args)
    if expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
        return int(expr.exp) * _degree_bound(expr.base)
    return 1


def _to_poly(expr: sp.Expr, gens: Sequence[sp.Expr]) -> sp.Poly:
    """``expr`` as a Poly over Q in ``gens``, built by Poly arithmetic along the tree (sympy's Poly(expr)
    expands a product of 50 linear factors through expressions, ~100 times slower)."""
    if expr.is_Add:
        out = sp.Poly(0, *gens, domain=sp.QQ)
        for a in expr.args:
            out += _to_poly(a, gens)
        return out
    if expr.is_Mul:
        out = sp.Poly(1, *gens, domain=sp.QQ)
        for a in expr.args:
            out *= _to_poly(a, gens)
        return out
    if expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
        return _to_poly(expr.base, gens) ** int(expr.exp)
    if expr.is_Rational:
        return sp.Poly(expr, *gens, domain=sp.QQ)
    return sp.Poly.from_dict({tuple(int(g == expr) for g in gens): 1}, *gens, domain=sp.QQ)


def _split(expr: sp.Expr, n: sp.Symbol) -> tuple[list[sp.Poly], sp.Expr] | None:
    """(the irreducible factors over Q that are polynomials in n alone, the rest) of the polynomial ``expr``;
    None when ``expr`` is past the work bounds (MAX_DEGREE, MAX_GENERATORS).

    Each factor of the product ``expr`` is split on its own (:func:`_split_factor`), so a product of 50
    linear factors is never expanded.
    """
    if _degree_bound(expr) > MAX_DEGREE:
        return None
    pure: list[sp.Poly] = []
    rest: sp.Expr = sp.Integer(1)
    for arg in sp.Mul.make_args(expr):
        base, exp = arg.as_base_exp()
        if not (exp.is_Integer and exp > 0):
            base, exp = arg, sp.Integer(1)
        split = _split_factor(base, n)
        if split is None:
            return None
        pure.extend(split[0] * int(exp))
        rest *= split[1] ** exp
    return pure, rest


def _split_factor(expr: sp.Expr, n: sp.Symbol) -> tuple[list[sp.Poly], sp.Expr] | None:
    """:func:`_split` of one factor.

    The factors in n alone are those of the content of ``expr`` seen as a polynomial in its other generators
    with coefficients in Q[n] (the gcd of those coefficients, Gauss's lemma); only this univariate content is
    factored. The rest is ``expr`` / content, kept as an unexpanded quotient (exact at every n where the
    content is nonzero).
    """
    gens = _generators(expr)
    if gens is None or len(gens) > MAX_GENERATORS:
        return None
    if n not in gens:
        return [], expr
    others = sorted(gens - {n}, key=sp.default_sort_key)
    poly = _to_poly(expr, (n, *others))
    if poly.is_zero:
        return None
    by_others: dict[tuple[int, ...], dict[tuple[int], object]] = {}
    for (e_n, *e_o), c in poly.terms():
        by_others.setdefault(tuple(e_o), {})[(e_n,)] = c
    content = None
    for coeffs in by_others.values():
        c = sp.Poly.from_dict(coeffs, n, domain=sp.QQ)
        content = c if content is None else content.gcd(c)
        if content.degree() == 0:
            return [], expr
    assert content is not None  # the polynomial has at least one term
    _, factors = content.factor_list()
    pure = [f for f, k in factors for _ in range(k)]
    return pure, expr / content.monic().as_expr()


def _integer_roots(factors: Sequence[sp.Poly]) -> set[int]:
    """The integer roots of the irreducible (over Q) polynomials ``factors`` in n: those of the linear
    ones (an irreducible factor of degree >= 2 has no rational root)."""
    roots = set()
    for p in factors:
        if p.degree() == 1:
            a, b = p.all_coeffs()
            r = -sp.Rational(b) / sp.Rational(a)
            if r.is_Integer:
                assert abs(r) < cauchy_bound(p)
                roots.add(int(r))
    return roots


def _admissible(value: sp.Rational, symbol: sp.Symbol) -> bool:
    """True when ``value`` has every property the assumptions of ``symbol`` state (integer, positive,
    odd, nonzero, ...), so that a value of an expression there is one the expression can take."""
    return all(getattr(value, f"is_{key}") is fact for key, fact in symbol.assumptions0.items()
               if fact is not None and hasattr(value, f"is_{key}"))


def _sample_value(symbol: sp.Symbol, rng: random.Random) -> sp.Rational | None:
    """A value for ``symbol`` that its assumptions allow (:func:`_admissible`): a small integer for an
    integer symbol, else a rational, of either sign; None when SAMPLE_TRIES draws found none."""
    for _ in range(SAMPLE_TRIES):
        if symbol.is_integer:
            v = sp.Integer(rng.randint(1, 7))
        else:
            v = sp.Rational(rng.randint(1, 29), rng.randint(1, 13))
        for candidate in ((v, -v) if rng.random() < 0.5 else (-v, v)):
            if _admissible(candidate, symbol):
                return candidate
    return None


def _generic(expr: sp.Expr) -> sp.Expr:
    """``expr`` with its derivatives and undefined functions replaced by fresh real symbols (an
    undefined function can take any value at a point, and so can its derivatives)."""
    for kind in (sp.Derivative, sp.core.function.AppliedUndef):
        atoms = expr.atoms(kind)
        if atoms:
            expr = expr.xreplace({a: sp.Dummy(f"g{i}", real=True) for i, a in enumerate(sorted(atoms, key=str))})
    return expr


def _numeric(expr: sp.Expr, args: Sequence[sp.Symbol]) -> Callable[..., object] | None:
    """``expr`` as an mpmath function of ``args`` (the cheap look before an exact test), or None."""
    try:
        return sp.lambdify(args, expr, modules="mpmath")
    except (TypeError, ValueError, NameError, SyntaxError, KeyError):
        return None


def _looks_zero(f: Callable[..., object] | None, values: Sequence[sp.Rational]) -> bool:
    """True when the mpmath value of ``f`` at ``values`` is below 10^-PRESCREEN_DIGITS (so the exact test,
    which for a number that is 0 raises sympy's precision for ~10 ms before answering None, is skipped)."""
    if f is None:
        return False
    try:
        with mpmath.workdps(PRESCREEN_DIGITS + 10):
            value: Any = f(*(mpmath.mpf(v.p) / v.q for v in values))
            return bool(abs(value) < mpmath.mpf(10) ** (-PRESCREEN_DIGITS))
    except (ArithmeticError, ValueError, TypeError, NameError):
        return False


def nonzero_witness(expr: sp.Expr, n: sp.Symbol) -> Callable[[int], bool]:
    """A test ``at(k)``: is ``expr`` at n = k certainly not identically 0 in its other symbols?

    True when it has a nonzero value at one of POINTS seeded points of the other symbols (values their
    assumptions allow), decided exactly: a nonzero rational, or sympy's ``is_zero is False`` (numbers are
    evaluated with tracked precision; it answers None when unsure). False means "not shown", not "zero".
    """
    expr = _generic(sp.sympify(expr))
    others = sorted(expr.free_symbols - {n}, key=str)
    rng = random.Random(SEED)
    drawn = [[_sample_value(s, rng) for s in others] for _ in range(POINTS if others else 1)]
    points = [values for values in drawn if None not in values]
    approx = _numeric(expr, (n, *others))

    def at(k: int) -> bool:
        for values in points:
            if _looks_zero(approx, (sp.Integer(k), *values)):
                continue
            v = expr.xreplace({n: sp.Integer(k), **dict(zip(others, values))})
            if v.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
                continue
            if (v.is_Rational and v != 0) or (not v.is_Rational and v.is_zero is False):
                return True
        return False

    return at


def exactly_nonzero(value: sp.Expr) -> bool:
    """True when ``value`` (in any symbols) is certainly not identically 0 (see :func:`nonzero_witness`)."""
    return nonzero_witness(value, sp.Dummy("n"))(0)


@cached(maxsize=256)
def nonzero_point(expr: sp.Expr, n: sp.Symbol, *, n_min: int = 2) -> Beyond | None:
    """The smallest integer n0 >= ``n_min`` past every integer root of the factors of ``expr`` that are
    polynomials in n alone, at which the remaining factor is exactly nonzero, with the roots found.

    ``expr`` (not identically 0) is put over a common denominator and both sides factored over Q; the
    factors in n alone vanish at no integer past their largest integer root (see the module docstring),
    and MAX_CANDIDATES such n are tried for the rest. None when nothing was found within the bounds
    (MAX_OPS, MAX_DEGREE, MAX_GENERATORS, MAX_CANDIDATES), or when ``expr`` is 0. Cached: a check asks
    for the same differences in :func:`identically_zero_in_n` and in :func:`decide_against_reference`.

    Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound (the small-n mutants of their general-n checks).
    """
    expr = _exact(sp.sympify(expr))
    if expr == 0 or sp.count_ops(expr) > MAX_OPS:
        return None
    num, den = sp.fraction(sp.together(expr))
    split_num, split_den = _split(num, n), _split(den, n)
    if split_num is None or split_den is None:
        return None
    (pure_num, rest_num), (pure_den, rest_den) = split_num, split_den
    roots = _integer_roots(pure_num) | _integer_roots(pure_den)
    polynomial = sp.Mul(*(f.as_expr() for f in pure_num)) / sp.Mul(*(f.as_expr() for f in pure_den))
    start = max([n_min] + [r + 1 for r in roots])
    num_nonzero, den_nonzero = nonzero_witness(rest_num, n), nonzero_witness(rest_den, n)
    for n0 in range(start, start + MAX_CANDIDATES):
        p = polynomial.xreplace({n: sp.Integer(n0)})
        assert p.is_Rational and p != 0, f"{polynomial} vanishes at n = {n0}, past its integer roots {roots}"
        # a denominator not shown nonzero at n0 may make the expression undefined there: the next n0
        if den_nonzero(n0) and num_nonzero(n0):
            return Beyond(n0, tuple(sorted(roots)), polynomial, rest_num / rest_den)
    return None


def nonzero_beyond(expr: sp.Expr, n: sp.Symbol, *, n_min: int = 2) -> int | None:
    """The n0 of :func:`nonzero_point`: an integer n0 >= ``n_min`` at which ``expr`` is certainly
    nonzero for a reason general in n (past every integer root of its polynomial factors in n), or None.

    Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound.
    """
    point = nonzero_point(expr, n, n_min=n_min)
    return None if point is None else point.n0


def negative_beyond(expr: sp.Expr, n: sp.Symbol, *, strict: bool, n_min: int = 2) -> int | None:
    """An integer n0 >= n_min where ``expr`` is negative (with ``strict``: <= 0) at some admissible point
    of its other symbols, or None: the candidates for a bound that holds for small n only.

    At each of POINTS seeded points of the other symbols, ``expr`` is a rational function of n; its
    sign changes only at the real roots of its numerator and denominator, so the candidates are n_min
    and the first integer past each real root (isolated exactly, :meth:`sympy.Poly.intervals`). Only
    where to look is found here: the caller's exact test at n0 decides (a refutation is that test's).

    Paper: stmt:r-bound.
    """
    others = sorted(expr.free_symbols - {n}, key=str)
    rng = random.Random(SEED)
    for _ in range(POINTS):
        values = {x: _sample_value(x, rng) for x in others}
        if any(v is None for v in values.values()):
            return None
        g = sp.cancel(sp.together(expr.xreplace(values)))
        num, den = sp.fraction(g)
        if g.free_symbols - {n} or not (num.is_polynomial(n) and den.is_polynomial(n)):
            return None
        candidates = {n_min}
        for part in (num, den):
            poly = sp.Poly(part, n, domain=sp.QQ)
            if poly.degree() > MAX_DEGREE:
                return None
            if poly.degree() > 0:
                for (_lo, hi), _multiplicity in poly.intervals():
                    top = int(sp.floor(hi)) + 1
                    if top >= n_min:
                        candidates.add(top)
        for n0 in sorted(candidates)[:MAX_CANDIDATES]:
            value = g.subs(n, n0)
            if value.is_negative or (strict and value.is_zero):
                return n0
    return None


def identically_zero_in_n(expr: sp.Expr, n: sp.Symbol, *, n_min: int = 2) -> bool | None:
    """Is ``expr`` identically 0 as an expression in the symbol n (integer, >= ``n_min``) and its other symbols?

    True: exact rewriting (expand, cancel, then :func:`algebra.is_zero`'s simplify below SIMPLIFY_MAX_OPS)
    gives 0. False: it is exactly nonzero somewhere (:func:`nonzero_beyond` found an n0, or an integer n in
    n_min..n_min+7 with seeded values of the other symbols gives a nonzero value). None: undecided.

    Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound.
    """
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    size = sp.count_ops(expr)
    # a point first: it is decisive and cheap for the products of the small-n mutants, which expand slowly
    if nonzero_beyond(expr, n, n_min=n_min) is not None:
        return False
    if size <= MAX_OPS:
        e = sp.expand(expr)
        if e == 0 or sp.cancel(sp.together(e)) == 0:
            return True
    at = nonzero_witness(expr, n)
    if any(at(k) for k in range(n_min, n_min + 8)):
        return False
    if size <= SIMPLIFY_MAX_OPS and is_zero(expr):
        return True
    return None


def _ranges(values: Sequence[int]) -> str:
    """Sorted integers as text, runs shortened: [0, 2, 3, 4, 9] -> '{0, 2..4, 9}'."""
    runs: list[list[int]] = []
    for v in sorted(values):
        if runs and v == runs[-1][-1] + 1:
            runs[-1].append(v)
        else:
            runs.append([v])
    return "{" + ", ".join(str(r[0]) if len(r) == 1 else f"{r[0]}..{r[-1]}" for r in runs) + "}"


def _short(expr: sp.Expr, limit: int = 160) -> str:
    """``expr`` as text, cut to ``limit`` characters (evidence is one line)."""
    text = sp.sstr(expr)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def decide_against_reference(judged: sp.Expr, reference: sp.Expr, n: sp.Symbol, *, reference_argument: str,
                             exact_at: Callable[[int], bool | None], finite_scope: str,
                             alternatives: Sequence[sp.Expr] = ()) -> Decision:
    """Decide the judged formula for every n against a reference proved for every n.

    Parameters
    ----------
    judged, reference:
        expressions in the symbol n (``integer=True, positive=True``) and the claim's other symbols;
        ``reference`` is proved correct for every n by the argument ``reference_argument`` (one line,
        e.g. "generic row + boundary rows + distinctness, symbolic n"), which the caller has run.
    exact_at:
        the check's own exact finite test at one n: True (the judged claim holds at that n), False
        (it fails: an exact counterexample), None (cannot decide). It is called at most once per
        distinct n0 (at most 2 + len(alternatives) times), at an n that may lie past the check's own
        range (n = 51 for a mutant with (n-2)...(n-50)); it should answer None rather than raise
        where it cannot decide (as decide_eigenvalues does for a missing minimal polynomial).
    finite_scope:
        the scope of the caller's finite loop ("n = 2..12"), named in an undetermined answer.
    alternatives:
        other forms proved correct for every n (e.g. j -> n - j for the eigenvalues); any may match.

    Returns
    -------
    Decision
        ``holds`` True with strength ``proof`` when judged - reference (or - an alternative) is
        identically 0 (:func:`identically_zero_in_n`); False with an exact counterexample
        ``{"n": n0, ...}`` when ``exact_at(n0)`` fails at an n0 past the integer roots of the
        difference's polynomial factors (:func:`nonzero_point`); None otherwise. In particular, when
        the judged form differs from every proved form as an expression and no counterexample is
        found, the answer is undetermined: a finite loop that agrees with it is no argument for every
        n, and must not become ``holds`` (not even with strength ``finite``).

    Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound.
    """
    judged, reference = sp.sympify(judged), sp.sympify(reference)
    forms = (reference, *map(sp.sympify, alternatives))
    names = ["reference"] + [f"the proved alternative {_short(a, 60)}" for a in forms[1:]]
    diffs = [judged - f for f in forms]
    zero = []
    for name, d in zip(names, diffs):
        z = identically_zero_in_n(d, n)
        if z:
            return Decision(True, f"judged - {name} is identically 0 in symbolic n, and the {name} holds for every "
                            f"n by {reference_argument}", f"symbolic n: {reference_argument}; judged = {name} "
                            "identically", Strength.PROOF)
        zero.append(z)
    # where the judged form differs from every proved form (the product of the differences), then from each
    labelled = [("judged - reference", diffs[0])]
    if len(diffs) > 1:
        labelled = [("the product of judged - f over the proved forms f", sp.Mul(*diffs))] + labelled + [
            (f"judged - {name}", d) for name, d in zip(names[1:], diffs[1:])]
    seen: set[int] = set()
    agreed: list[int] = []
    undecided: list[int] = []
    for label, expr in labelled:
        point = nonzero_point(expr, n)
        if point is None or point.n0 in seen:
            continue
        seen.add(point.n0)
        ok = exact_at(point.n0)
        if ok is False:
            roots = list(point.roots)
            why = (f"has polynomial factors in n that vanish only at n in {_ranges(roots)}, and past them, at "
                   f"n = {point.n0}, its other factor is exactly nonzero" if roots else
                   f"has no polynomial factor in n with an integer root, and is exactly nonzero at n = {point.n0} "
                   f"(the first n >= 2 where it is)")
            return Decision(False, f"the judged form and the reference differ by {_short(diffs[0])}; {label} "
                            f"{why}: so the forms differ at n = {point.n0}, and the exact test fails there",
                            f"n = {point.n0} (exact test), past the integer roots of {label}", REFUTATION_STRENGTH,
                            {"n": point.n0, "roots": roots, "difference": _short(diffs[0], 400)})
        (agreed if ok else undecided).append(point.n0)
    if agreed:
        why = (f"judged - reference = {_short(diffs[0])} is not identically 0, yet the exact test holds at "
               f"n = {agreed} (the forms agree on the values the claim uses)")
    elif undecided:
        why = f"the exact test cannot decide n = {undecided}"
    elif all(z is False for z in zero):
        why = (f"judged - reference = {_short(diffs[0])} is not identically 0, and no n past the roots of its "
               "polynomial factors was found where it is provably nonzero")
    else:
        why = f"sympy cannot decide whether judged - reference = {_short(diffs[0])} is identically 0"
    return Decision(None, f"no general-n argument for this form: {why}", finite_scope, Strength.FINITE)


def cross_check(general: Decision, finite_failures: Sequence[int], finite_ok: bool, *,
                tested: Sequence[int] = ()) -> Decision:
    """Combine the general-n decision with the caller's exact finite loop.

    Parameters
    ----------
    general:
        the decision of :func:`decide_against_reference`.
    finite_failures:
        the n at which the finite loop's exact test found the judged claim false (increasing).
    finite_ok:
        True when the finite loop decided every n it tried (none left undecided).
    tested:
        the n the finite loop tried (to see whether a general refutation at n0 contradicts it).

    Returns
    -------
    Decision
        undetermined, naming the n, when the two disagree (a proof and a finite failure, or a
        refutation at an n0 the loop tested and passed): one of them is wrong; a refutation when the
        loop found one and the general decision did not decide (strength ``finite``); otherwise
        ``general`` (undetermined stays undetermined: an agreeing finite loop is no argument for every n).

    Paper: stmt:eig-PPT, eq:1card_bis, stmt:r-bound.
    """
    failures = sorted(finite_failures)
    if general.holds is True and failures:
        return Decision(None, f"the general-n argument ({general.evidence}) and the exact finite test disagree at "
                        f"n = {failures}: one of them is wrong", general.scope, Strength.FINITE,
                        {"disagree_at_n": failures})
    if general.holds is False:
        n0 = general.counterexample.get("n")
        if n0 in tested and n0 not in failures:
            return Decision(None, f"the exact test failed at n = {n0} in the general-n search but passed there in "
                            "the finite loop: one of them is wrong", general.scope, Strength.FINITE,
                            {"disagree_at_n": [n0]})
        return general
    if general.holds is None and failures:
        return Decision(False, f"the exact finite test fails at n = {failures}", f"n = {failures[0]} (exact test)",
                        REFUTATION_STRENGTH, {"n": failures[0], "fails_for_n": failures})
    if general.holds is None:
        loop = "agrees for every n it tried" if finite_ok else "left some n undecided"
        return Decision(None, f"{general.evidence} (the exact finite loop {loop}; that is no argument for every n)",
                        general.scope, general.strength, dict(general.counterexample))
    return general
