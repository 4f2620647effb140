"""Certified constants of Sections 4 and 7: the spectrum of P P^T, the (A6) and delta thresholds, alpha.

The eigenvalues of the symmetric tridiagonal matrix P P^T (size n-1) are enclosed by Sylvester's law
of inertia: the number of negative pivots of the LDL^T factorisation of P P^T - x I equals the number
of eigenvalues below x, and in ball arithmetic the count is exact as soon as no pivot ball contains
0. Counting at x_j -+ eps around each candidate c_j proves that exactly one eigenvalue lies in each of
n-1 disjoint intervals, i.e. encloses the whole spectrum; a candidate outside every interval is
certified not to be an eigenvalue.

Paper: stmt:eig-PPT, stmt:lambda-min-B, hyp:stiffbody, eq:delta_cond (Section 7); stmt:res-alpha
(Example ex:resonance, Section 4).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from flint import arb

from proofs_check.certified.arbexpr import eval_constant, working_precision
from proofs_check.model import projection_matrix

#: half-width of the eigenvalue enclosures: far above the rounding of 128-bit ball arithmetic
#: (~1e-36 on the pivots), far below the gaps of the spectrum (> 1e-4 for n <= 50)
EIG_EPS = arb(2) ** -80

J_SYM = sp.Symbol("j", integer=True, positive=True)
N_SYM_LOCAL = sp.Symbol("n", integer=True, positive=True)
K_SYM = sp.Symbol("k", positive=True)
#: the formulas as printed in Section 7 and as corrected
EIG_PRINTED = 2 - 2 * sp.cos(J_SYM * sp.pi / (N_SYM_LOCAL - 1))
EIG_CORRECTED = 2 - 2 * sp.cos(J_SYM * sp.pi / N_SYM_LOCAL)
STIFF_PRINTED = 4 * K_SYM * (1 - sp.cos(sp.pi / (N_SYM_LOCAL - 1)))
STIFF_CORRECTED = 4 * K_SYM * (1 - sp.cos(sp.pi / N_SYM_LOCAL))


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


@dataclass(frozen=True)
class SpectrumCertificate:
    """Disjoint intervals (lo_j, hi_j), j = 1..n-1, each holding exactly one eigenvalue of P P^T."""

    n: int
    intervals: tuple[tuple[arb, arb], ...]

    def contains(self, value: arb) -> bool:
        """True if ``value`` lies in some interval (certified)."""
        return any(lo < value and value < hi for lo, hi in self.intervals)

    def excludes(self, value: arb) -> bool:
        """True if ``value`` is certified outside every interval, hence not an eigenvalue."""
        return all(value < lo or value > hi for lo, hi in self.intervals)


def certify_spectrum(n: int, centres: list[arb] | None = None) -> SpectrumCertificate | None:
    """Enclose the spectrum of P P^T around ``centres`` (default: the corrected formula 2 - 2 cos(j pi/n)).

    Returns None when the counts do not prove one eigenvalue per interval (wrong centres).
    """
    if centres is None:
        return _corrected_spectrum(n)
    return _certify_spectrum(n, centres)


@lru_cache(maxsize=256)  # three checks need the same spectra
def _corrected_spectrum(n: int) -> SpectrumCertificate | None:
    with working_precision():
        centres = [eval_constant(EIG_CORRECTED.subs({J_SYM: j, N_SYM_LOCAL: n})) for j in range(1, n)]
        return _certify_spectrum(n, centres)


def _certify_spectrum(n: int, centres: list[arb]) -> SpectrumCertificate | None:
    diag_s, off_s = tridiagonal_PPT(n)
    diag = [eval_constant(a) for a in diag_s]
    off = [eval_constant(b) for b in off_s]
    intervals = []
    for c in sorted(centres, key=lambda b: float(b.mid())):
        lo, hi = arb(c.mid()) - EIG_EPS, arb(c.mid()) + EIG_EPS  # exact points
        if not (lo < c and c < hi):
            return None
        below_lo, below_hi = count_below(diag, off, lo), count_below(diag, off, hi)
        if below_lo is None or below_hi is None or below_hi - below_lo != 1:
            return None
        intervals.append((lo, hi))
    if len(intervals) != n - 1 or any(intervals[i][1] >= intervals[i + 1][0] for i in range(len(intervals) - 1)):
        return None
    return SpectrumCertificate(n, tuple(intervals))


@dataclass(frozen=True)
class SpectrumComparison:
    """For one n: how the printed and corrected formulas relate to the certified spectrum."""

    n: int
    corrected_all_contained: bool
    printed_contained: tuple[int, ...]   # j with 2 - 2cos(j pi/(n-1)) certified an eigenvalue enclosure
    printed_excluded: tuple[int, ...]    # j with the printed value certified not an eigenvalue
    lambda_min: arb | None               # a ball enclosing the smallest eigenvalue (None: not certified)


def compare_spectrum(n: int, printed: sp.Expr = EIG_PRINTED, corrected: sp.Expr = EIG_CORRECTED) -> SpectrumComparison:
    """Certify the spectrum of P P^T from ``corrected`` and test each value of ``printed`` against it."""
    with working_precision():
        if corrected == EIG_CORRECTED:
            cert = certify_spectrum(n)
        else:
            cert = certify_spectrum(n, [eval_constant(corrected.subs({J_SYM: j, N_SYM_LOCAL: n})) for j in range(1, n)])
        if cert is None:
            return SpectrumComparison(n, False, (), (), None)
        contained, excluded = [], []
        for j in range(1, n):
            p = eval_constant(printed.subs({J_SYM: j, N_SYM_LOCAL: n}))
            if cert.contains(p):
                contained.append(j)
            elif cert.excludes(p):
                excluded.append(j)
        return SpectrumComparison(n, True, tuple(contained), tuple(excluded), _interval_ball(*cert.intervals[0]))


def _interval_ball(lo: arb, hi: arb) -> arb:
    """A ball containing the interval [lo, hi] (midpoint and radius rounded outward by arb)."""
    mid = (lo + hi) / 2
    return arb(mid.mid(), (mid.rad() + (hi - lo) / 2).upper())


@dataclass(frozen=True)
class StiffConstants:
    """The thresholds of hyp:stiffbody and eq:delta_cond for one model's constants, as balls."""

    n: int
    k: arb
    m: arb
    mu_hat: arb
    C_f: arb
    lambda_min_B: arb              # (k/m) lambda_min(P P^T) for A_sh = k I, from the certified spectrum
    stiff_printed: arb             # 4k(1 - cos(pi/(n-1)))
    stiff_corrected: arb           # 4k(1 - cos(pi/n)) = 2 m lambda_min(B)
    delta_bounds: tuple[arb, arb, arb]
    delta_sup: arb
    coercive_margin: arb           # lambda_min(B) - (delta_sup/k)^2 > 0: V positive definite
    dotV_z_coeff: arb              # C_f/(2m) - lambda_min(B) < 0 needed in eq:dotV
    dotV_zdot_coeff: arb           # -mu_hat/m + (delta_sup/k)(1 + C_f/(2m)) <= 0 (= 0 when the first bound is active)


def stiff_constants(n: int, k: sp.Expr, m: sp.Expr, mu_hat: sp.Expr, C_f: sp.Expr) -> StiffConstants:
    """Evaluate the thresholds of Section 7 in ball arithmetic for A_sh = k I and equal masses m.

    Paper: hyp:stiffbody, eq:delta_cond, eq:dotV, stmt:lambda-min-B.
    """
    with working_precision():
        kb, mb, mub, cb = (eval_constant(x) for x in (k, m, mu_hat, C_f))
        cert = certify_spectrum(n)
        assert cert is not None, "the spectrum of P P^T is certified for every n (see stmt:eig-PPT)"
        lam_ppt = _interval_ball(*cert.intervals[0])
        lam_B = kb / mb * lam_ppt
        subs = {K_SYM: k, N_SYM_LOCAL: n}
        printed = eval_constant(STIFF_PRINTED.subs(subs))
        corrected = eval_constant(STIFF_CORRECTED.subs(subs))
        cos_n = (arb.pi() / n).cos()
        bounds = (2 * mub * kb / (2 * mb + cb), kb / 2, kb ** 2 / mb * (1 - cos_n))
        sup = arb.min(arb.min(bounds[0], bounds[1]), bounds[2])
        return StiffConstants(
            n=n, k=kb, m=mb, mu_hat=mub, C_f=cb, lambda_min_B=lam_B, stiff_printed=printed,
            stiff_corrected=corrected, delta_bounds=bounds, delta_sup=sup,
            coercive_margin=lam_B - (sup / kb) ** 2,
            dotV_z_coeff=cb / (2 * mb) - lam_B,
            dotV_zdot_coeff=-mub / mb + sup / kb * (1 + cb / (2 * mb)))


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
