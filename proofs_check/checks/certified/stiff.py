"""Certified checks of Section 7 (sec:stiff): the spectrum of PP^T, lambda_min(B), the bounds on delta.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: stmt:eig-PPT, stmt:lambda-min-B, eq:delta_cond.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, eval_constant, working_precision
from proofs_check.certified.constants import (
    EIG_CORRECTED,
    EIG_PRINTED,
    J_SYM,
    K_SYM,
    N_SYM_LOCAL,
    compare_spectrum,
    stiff_constants,
)
from proofs_check.checks.certified.common import (
    EX_LINEAR_CONSTANTS,
    TOLERANCE,
    spectral_n_range,
)
from proofs_check.config import RunConfig
from proofs_check.results import Status, Verdict


def eig_verdict(ns: range, printed: sp.Expr = EIG_PRINTED, corrected: sp.Expr = EIG_CORRECTED) -> Verdict:
    """stmt:eig-PPT: certify the spectrum of P P^T from ``corrected``, test ``printed`` against it."""
    comps = [compare_spectrum(n, printed, corrected) for n in ns]
    scope = f"n = {ns.start}..{ns.stop - 1}, j = 1..n-1"
    details = {"per_n": {c.n: {"printed_excluded": list(c.printed_excluded),
                               "printed_contained": list(c.printed_contained),
                               "lambda_min": ball_dict(c.lambda_min) if c.lambda_min is not None else None}
                      for c in comps}}
    tol = ("none: Sylvester-inertia counts of P P^T - x I in 128-bit ball arithmetic at x = c_j -+ 2^-80 prove one "
           "eigenvalue in each interval; a value outside all intervals is not an eigenvalue")
    if not all(c.corrected_all_contained for c in comps):
        bad = [c.n for c in comps if not c.corrected_all_contained]
        return Verdict(Status.UNDETERMINED, scope, f"the corrected formula could not be certified for n = {bad}",
                       tolerance=tol, printed=sp.latex(printed), details=details)
    wrong = [c.n for c in comps if c.printed_excluded]
    if not wrong:
        if all(len(c.printed_contained) == c.n - 1 for c in comps):
            return Verdict(Status.HOLDS, scope, "every printed value lies in a certified eigenvalue enclosure",
                           tolerance=tol, printed=sp.latex(printed), details=details)
        return Verdict(Status.UNDETERMINED, scope, "some printed values are neither contained nor excluded",
                       tolerance=tol, printed=sp.latex(printed), details=details)
    n0 = wrong[0]
    lam0 = ball_dict(comps[0].lambda_min)["mid"]
    with working_precision():
        p0 = float(eval_constant(printed.subs({J_SYM: 1, N_SYM_LOCAL: n0})).mid())
    every = "every" if len(wrong) == len(comps) else f"{len(wrong)} of {len(comps)}"
    return Verdict(Status.MISPRINT, scope,
                   f"for {every} n in {ns.start}..{ns.stop - 1} the printed values are certified not to be "
                   f"eigenvalues (e.g. n = {n0}: smallest eigenvalue {lam0:.15g}, printed j = 1 value {p0:.15g}); "
                   "the corrected values enclose all n-1 eigenvalues (each in a certified interval of width 2^-79)",
                   tolerance=tol, printed=sp.latex(printed), corrected=sp.latex(corrected),
                   consequences=("stmt:lambda-min-B and hyp:stiffbody inherit the misprint (pi/(n-1) -> pi/n); they "
                                 "survive with the corrected constants; eq:delta_cond already uses pi/n"),
                   details=details)


def check_eig_PPT_certified(cfg: RunConfig) -> Verdict:
    """stmt:eig-PPT: the eigenvalues of P P^T for n = 2..50, printed vs corrected formula."""
    return eig_verdict(spectral_n_range(cfg))


def check_lambda_min_B_certified(cfg: RunConfig) -> Verdict:
    """stmt:lambda-min-B: lambda_min(B) >= 2(k/m)(1 - cos(pi/(n-1))) for B = (k/m) P P^T (A_sh = k I).

    With k/m = 1 (both sides scale with k/m): the certified lambda_min(P P^T) lies below the printed
    bound for every n, so the inequality is false as printed; the corrected 2(1 - cos(pi/n)) is the
    certified smallest eigenvalue.
    """
    ns = spectral_n_range(cfg)
    printed = 2 * (1 - sp.cos(sp.pi / (N_SYM_LOCAL - 1)))
    corrected = 2 * (1 - sp.cos(sp.pi / N_SYM_LOCAL))
    below, contained = [], []
    with working_precision():
        for n in ns:
            lam = compare_spectrum(n).lambda_min
            assert lam is not None, "the spectrum of P P^T is certified for every n (stmt:eig-PPT)"
            pb = eval_constant(printed.subs(N_SYM_LOCAL, n))
            cb = eval_constant(corrected.subs(N_SYM_LOCAL, n))
            if lam < pb:
                below.append(n)
            if cb.overlaps(lam):
                contained.append(n)
    lhs = sp.Symbol(r"\lambda_{\min}")
    scope = f"A_sh = k I, equal masses, n = {ns.start}..{ns.stop - 1}"
    if len(below) == len(ns) and len(contained) == len(ns):
        return Verdict(Status.MISPRINT, scope,
                       "for every n the certified lambda_min(B) = (k/m)(2 - 2cos(pi/n)) lies strictly below the printed "
                       "lower bound 2(k/m)(1 - cos(pi/(n-1))); the corrected bound holds with equality",
                       tolerance=TOLERANCE, printed=sp.latex(sp.Ge(lhs, K_SYM * printed)),
                       corrected=sp.latex(sp.Ge(lhs, K_SYM * corrected)),
                       consequences="eq:Vcoerc and eq:dotV use lambda_min > 0 only, which survives; hyp:stiffbody's "
                                    "threshold must use the corrected value", details={"n_below": below})
    return Verdict(Status.UNDETERMINED, scope, f"printed bound exceeded for n = {below}, corrected contained for "
                   f"n = {contained}", tolerance=TOLERANCE)


def delta_verdict(n: int, k: sp.Expr, m: sp.Expr, mu_hat: sp.Expr, C_f: sp.Expr, label: str) -> Verdict:
    """eq:delta_cond for one set of constants: the interval (0, delta_sup) is nonempty and at delta_sup
    V is positive definite and both quadratic coefficients of eq:dotV are <= 0 (< 0 below delta_sup)."""
    c = stiff_constants(n, k, m, mu_hat, C_f)
    details = {"delta_bounds": [ball_dict(b) for b in c.delta_bounds], "delta_sup": ball_dict(c.delta_sup),
               "lambda_min_B": ball_dict(c.lambda_min_B), "coercive_margin": ball_dict(c.coercive_margin),
               "dotV_z_coeff": ball_dict(c.dotV_z_coeff), "dotV_zdot_coeff_at_sup": ball_dict(c.dotV_zdot_coeff),
               "stiff_printed": ball_dict(c.stiff_printed), "stiff_corrected": ball_dict(c.stiff_corrected)}
    ok = (c.delta_sup > 0 and c.coercive_margin > 0 and c.dotV_z_coeff < 0
          and not c.dotV_zdot_coeff > 0)
    d = details["delta_sup"]
    scope = f"{label}: n = {n}, k = {k}, m = {m}, mu_hat = {mu_hat}, C_f = {C_f}, A_sh = k I"
    delta = sp.Symbol(r"\delta")
    kk, mm, mh, cf, nn = sp.symbols(r"k \bar{m} \hat{\mu} C_f n", positive=True)
    printed = sp.latex(sp.And(sp.Lt(0, delta), sp.Lt(delta, sp.Min(2 * mh * kk / (2 * mm + cf), kk / 2,
                                                              kk ** 2 / mm * (1 - sp.cos(sp.pi / nn))))))
    if ok:
        return Verdict(Status.HOLDS, scope,
                       f"certified: delta_sup = {d['mid']:.6g} > 0; at delta_sup lambda_min(B) - (delta/k)^2 > 0 "
                       "(V positive definite) and the |z|^2 and |z'|^2 coefficients of eq:dotV are < 0 and <= 0 "
                       "(< 0 for every admissible delta)", tolerance=TOLERANCE, printed=printed, details=details)
    return Verdict(Status.FAILS, scope, "for these constants no admissible delta makes eq:dotV's quadratic part "
                   "negative definite (see details)", tolerance=TOLERANCE, printed=printed, details=details)


def check_delta_cond_certified(cfg: RunConfig) -> Verdict:
    """eq:delta_cond evaluated for ex:linear's constants (n = 2, k = 1, m = 1, mu_hat = 1, C_f = 3).

    ex:linear is used for its constants only: its two friction laws differ, so it is not an (A6) model.
    """
    return delta_verdict(label="ex:linear's constants (not an (A6) model: F_1 != F_2)", **EX_LINEAR_CONSTANTS)
