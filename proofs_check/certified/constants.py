"""Certified constants of Sections 4 and 7: the spectrum of P P^T, alpha.

The eigenvalues of the symmetric tridiagonal matrix P P^T (size n-1) are isolated by Sturm counts:
the number of negative pivots of the LDL^T factorisation of P P^T - x I equals the number of
eigenvalues below x (Sylvester's law of inertia), and in ball arithmetic the count is exact as soon
as no pivot ball contains 0. Bisection of the Gershgorin interval (refined by Newton steps whose
result is again proved by two counts) encloses each eigenvalue in an interval of width 2^-60, found
from the matrix alone: no formula for the eigenvalues is used. A statement's formula is then judged
against these enclosures (checks/certified/s7_stiff.py).

Paper: stmt:eig-PPT, stmt:lambda-min-B, hyp:stiffbody, eq:delta_cond (Section 7); stmt:res-alpha
(Example ex:resonance, Section 4).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from flint import arb, fmpz_poly
from sympy.polys.polyerrors import BasePolynomialError

from proofs_check.certified.arbexpr import CERTIFIED_PREC, eval_constant, working_precision
from proofs_check.errors import ExpressionError
from proofs_check.model import projection_matrix

#: the enclosures of the eigenvalues have width 2^-EIG_BITS: far above the rounding of 128-bit ball
#: arithmetic on the pivots (~1e-36), far below the gaps of the spectrum (> 1e-3 for n <= 100)
EIG_BITS = 60


#: Newton steps tried on an isolating interval before bisecting it again; from an interval of width
#: ~1e-2 quadratic convergence reaches 2^-60 in 4-5 steps, and the result is proved by counts anyway
NEWTON_STEPS = 8


def tridiagonal_PPT(n: int) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """Diagonal and off-diagonal of P P^T (size n-1), read off the product of the paper's P."""
    P = projection_matrix(n)
    G = P * P.T
    m = n - 1
    for i in range(m):
        for j in range(m):
            assert abs(i - j) <= 1 or G[i, j] == 0, "P P^T is tridiagonal"
    return [G[i, i] for i in range(m)], [G[i, i + 1] for i in range(m - 1)]


def count_below(diag: list[arb], off: list[arb], x: arb) -> int | None:
    """Number of eigenvalues < x of the symmetric tridiagonal matrix, or None if a pivot is not signed."""
    negative = 0
    d = diag[0] - x
    for i in range(len(diag)):
        if i > 0:
            d = diag[i] - x - off[i - 1] ** 2 / d
        if d < 0:
            negative += 1
        elif not d > 0:
            return None
    return negative


def _charpoly_and_derivative(diag: list[arb], off: list[arb], x: arb) -> tuple[arb, arb]:
    """det(T - x I) and its x-derivative by the three-term recurrence (for Newton guesses only)."""
    p_prev, p = arb(1), diag[0] - x
    dp_prev, dp = arb(0), arb(-1)
    for i in range(1, len(diag)):
        o2 = off[i - 1] ** 2
        p_prev, p, dp_prev, dp = p, (diag[i] - x) * p - o2 * p_prev, dp, -p + (diag[i] - x) * dp - o2 * dp_prev
    return p, dp


@dataclass(frozen=True)
class SpectrumCertificate:
    """Disjoint intervals (lo_j, hi_j), j = 1..n-1 in increasing order, each holding exactly one
    eigenvalue of P P^T (so the eigenvalues are simple and lambda_j lies in the j-th interval)."""

    n: int
    intervals: tuple[tuple[arb, arb], ...]

    def ball(self, j: int) -> arb:
        """A ball containing the j-th smallest eigenvalue (j = 1..n-1)."""
        lo, hi = self.intervals[j - 1]
        return _interval_ball(lo, hi)

    @property
    def lambda_min(self) -> arb:
        """A ball containing the smallest eigenvalue."""
        return self.ball(1)

    def locate(self, value: arb) -> int | None:
        """The j whose interval certainly contains ``value``, or None."""
        for j, (lo, hi) in enumerate(self.intervals, start=1):
            if lo < value and value < hi:
                return j
        return None

    def contains(self, value: arb) -> bool:
        """True if ``value`` lies in some interval (certified)."""
        return self.locate(value) is not None

    def excludes(self, value: arb) -> bool:
        """True if ``value`` is certified outside every interval, hence not an eigenvalue."""
        return all(value < lo or value > hi for lo, hi in self.intervals)

    def nearest(self, value: float) -> int:
        """The j of the interval nearest to ``value`` (for reports)."""
        mids = [float(_interval_ball(lo, hi).mid()) for lo, hi in self.intervals]
        return min(range(len(mids)), key=lambda i: abs(mids[i] - value)) + 1


def certify_spectrum(n: int) -> SpectrumCertificate | None:
    """Isolate every eigenvalue of P P^T (size n-1) in an interval of width 2^-EIG_BITS.

    Only the matrix is used: Sturm counts bisect its Gershgorin interval. Returns None if a count
    could not be decided (a pivot ball containing 0 at every trial point), which does not happen
    for P P^T at the working precision.
    """
    return _spectrum(n)


@lru_cache(maxsize=256)  # the checks of stmt:eig-PPT, stmt:lambda-min-B, hyp:stiffbody share the spectra
def _spectrum(n: int) -> SpectrumCertificate | None:
    diag, off = tridiagonal_PPT(n)
    with working_precision():
        intervals = isolate_eigenvalues(diag, off, EIG_BITS)
    if intervals is None or len(intervals) != n - 1:
        return None
    return SpectrumCertificate(n, tuple(intervals))


def _gershgorin(diag_s: list[sp.Expr], off_s: list[sp.Expr]) -> tuple[int, int]:
    """Integer points strictly below and strictly above the Gershgorin interval of the matrix."""
    q = len(diag_s)
    radius = [abs(off_s[i - 1]) if i > 0 else 0 for i in range(q)]
    radius = [r + (abs(off_s[i]) if i < q - 1 else 0) for i, r in enumerate(radius)]
    lo = min(sp.floor(diag_s[i] - radius[i]) for i in range(q)) - 1
    hi = max(sp.ceiling(diag_s[i] + radius[i]) for i in range(q)) + 1
    return int(lo), int(hi)


def isolate_eigenvalues(diag: list[sp.Expr], off: list[sp.Expr], bits: int) -> list[tuple[arb, arb]] | None:
    """Intervals (lo, hi) of width <= 2^-bits with exact endpoints, in increasing order, each holding
    exactly one eigenvalue of the symmetric tridiagonal matrix with rational entries ``diag``, ``off``
    (count_below(hi) - count_below(lo) = 1); None if some count stays undecided.

    Bisection from the Gershgorin interval; once an interval holds one eigenvalue, Newton steps on
    det(T - xI) propose a narrow interval, which is kept only if two counts prove it.
    """
    diag_b = [eval_constant(d) for d in diag]
    off_b = [eval_constant(o) for o in off]
    lo0, hi0 = _gershgorin(diag, off)
    width = arb(1) / 2 ** bits
    a, b = arb(lo0), arb(hi0)
    ca, cb = count_below(diag_b, off_b, a), count_below(diag_b, off_b, b)
    if ca != 0 or cb != len(diag):
        return None
    out: list[tuple[arb, arb]] = []
    stack = [(a, b, ca, cb)]
    while stack:
        a, b, ca, cb = stack.pop()
        if cb == ca:
            continue
        if cb - ca == 1:
            if (b - a) <= width:
                out.append((a, b))
                continue
            narrow = _newton_interval(diag_b, off_b, a, b, ca, bits)
            if narrow is not None:
                out.append(narrow)
                continue
        split = _split(diag_b, off_b, a, b)
        if split is None:
            return None
        mid, cm = split
        stack += [(mid, b, cm, cb), (a, mid, ca, cm)]
    return sorted(out, key=lambda iv: float(iv[0].mid()))


def _split(diag: list[arb], off: list[arb], a: arb, b: arb) -> tuple[arb, int] | None:
    """An exact point strictly inside (a, b) with a decided count (the midpoint, else nearby points)."""
    for frac in (arb(1) / 2, arb(3) / 8, arb(5) / 8, arb(1) / 4, arb(3) / 4):
        x = a + (b - a) * frac
        if not x.is_exact():
            x = arb(x.mid())
        c = count_below(diag, off, x)
        if c is not None:
            return x, c
    return None


def _newton_interval(diag: list[arb], off: list[arb], a: arb, b: arb, ca: int, bits: int) -> tuple[arb, arb] | None:
    """A sub-interval of (a, b) of width 2^-bits proved (by two counts) to hold eigenvalue number
    ca + 1, found by Newton steps from the midpoint; None when the steps do not land."""
    x = arb(((a + b) / 2).mid())
    tiny = arb(1) / 2 ** (bits + 8)
    # the recurrence's error bound grows like 3^size in ball arithmetic, and arb drops midpoint bits
    # below the radius: 2 extra bits per row keep the midpoints accurate to far below 2^-bits
    with working_precision(CERTIFIED_PREC + 2 * len(diag)):
        for _ in range(NEWTON_STEPS):
            p, dp = _charpoly_and_derivative(diag, off, x)
            if dp.contains(0):
                return None
            step = arb((p / dp).mid())
            x = arb((x - step).mid())
            if not (a < x and x < b):
                return None
            if abs(step) < tiny:
                break
    scale = 2 ** (bits + 4)
    centre = arb(int((x * scale).mid().floor().unique_fmpz())) / scale   # exact: an integer over a power of two
    half = arb(1) / 2 ** (bits + 1)
    lo, hi = centre - half, centre + half
    if not (lo.is_exact() and hi.is_exact() and a <= lo and hi <= b):
        return None
    if count_below(diag, off, lo) == ca and count_below(diag, off, hi) == ca + 1:
        return lo, hi
    return None


def _interval_ball(lo: arb, hi: arb) -> arb:
    """A ball containing the interval [lo, hi] (midpoint and radius rounded outward by arb)."""
    mid = (lo + hi) / 2
    return arb(mid.mid(), (mid.rad() + (hi - lo) / 2).upper())


@lru_cache(maxsize=128)
def charpoly_PPT(n: int) -> fmpz_poly:
    """det(x I - P P^T) with integer coefficients, by the three-term recurrence of a tridiagonal matrix."""
    diag, off = tridiagonal_PPT(n)
    x = fmpz_poly([0, 1])
    p_prev, p = fmpz_poly([1]), x - int(diag[0])
    for i in range(1, len(diag)):
        p_prev, p = p, (x - int(diag[i])) * p - int(off[i - 1]) ** 2 * p_prev
    return p


def is_eigenvalue(value: sp.Expr, n: int, j: int) -> bool:
    """True when the exact number ``value`` is the j-th eigenvalue of P P^T.

    Exact: the minimal polynomial of ``value`` divides the characteristic polynomial (so ``value`` is
    an eigenvalue), and its ball lies in the j-th certified interval, which holds only lambda_j.
    False when this cannot be shown (no minimal polynomial found, or a value other than a rational
    function of one cos/sin of a rational multiple of pi or of one radical, see _simple_algebraic).
    """
    cert = certify_spectrum(n)
    if cert is None:
        return False
    with working_precision():
        try:
            ball = eval_constant(value)
        except ExpressionError:  # a value outside the certified whitelist: not shown
            return False
        if cert.locate(ball) != j:
            return False
    value = sp.Rational(value) if value.is_Float else value
    if not _simple_algebraic(value):
        return False
    q = _minimal_polynomial(value)
    return q is not None and charpoly_PPT(n) % q == 0


def _simple_algebraic(value: sp.Expr) -> bool:
    """True for an algebraic number built from rationals, radicals and at most one cos or sin of a
    rational multiple of pi (sympy writes e.g. cos(pi/8) with nested radicals): the values whose
    minimal polynomial sympy finds in well under a second. For sums of several cosines it can run
    for minutes, so those are not attempted."""
    funcs = value.atoms(sp.Function)
    if len(funcs) > 1 or not all(isinstance(f, (sp.cos, sp.sin)) and (f.args[0] / sp.pi).is_Rational for f in funcs):
        return False
    return all(p.exp.is_Rational and not p.base.atoms(sp.Function) for p in value.atoms(sp.Pow))


@lru_cache(maxsize=512)  # stmt:lambda-min-B and hyp:stiffbody ask for the same values
def _minimal_polynomial(value: sp.Expr) -> fmpz_poly | None:
    x = sp.Dummy("x")
    try:
        q = sp.Poly(sp.minimal_polynomial(value, x), x)
    except (NotImplementedError, ValueError, TypeError, BasePolynomialError):
        return None
    coeffs = q.all_coeffs()[::-1]
    if not all(c.is_Integer for c in coeffs):
        return None
    return fmpz_poly([int(c) for c in coeffs])


@dataclass(frozen=True)
class AlphaCertificate:
    """stmt:res-alpha: alpha = 5pi/4 + pi^2/8, the sup of |F_1| + |F_2|, and kA, as balls."""

    alpha: arb
    kA: arb
    sup_abs_F: arb                 # sup over v of |F(v)| = |g(-pi/2)|, g(a) = a(5 - a)/4
    derivative_range: arb          # g'(a) on [-pi/2, pi/2]: positive, so g is monotone there


def certify_alpha(k: sp.Expr = sp.Integer(2), A: sp.Expr = sp.Integer(3),
                  alpha: sp.Expr = 5 * sp.pi / 4 + sp.pi ** 2 / 8) -> AlphaCertificate:
    """Enclose alpha, kA and sup |F| for F(v) = atan(v)(5 - atan v)/4 (ex:resonance).

    With a = atan v ranging over (-pi/2, pi/2), F = g(a), g(a) = a(5 - a)/4, g'(a) = (5 - 2a)/4.
    The ball of g' over the whole interval is positive, so g is increasing and
    sup |F| = max(|g(-pi/2)|, |g(pi/2)|) = |g(-pi/2)| (not attained: v -> -inf).

    Paper: stmt:res-alpha, eq:bound.
    """
    with working_precision():
        half = arb.pi() / 2
        a_range = arb(0, half.upper())
        dg = (5 - 2 * a_range) / 4
        g_lo, g_hi = (-half) * (5 + half) / 4, half * (5 - half) / 4
        sup = arb.max(abs(g_lo), abs(g_hi))
        return AlphaCertificate(alpha=eval_constant(alpha), kA=eval_constant(k * A), sup_abs_F=sup,
                                derivative_range=dg)
