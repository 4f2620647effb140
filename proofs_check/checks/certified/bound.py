"""Certified checks of Section 5 (sec:bound): the viscous attractor and the (A6) thresholds.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: th:attractor_viscous, hyp:stiffbody, eq:viscous.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, eval_constant, working_precision
from proofs_check.certified.constants import (
    K_SYM,
    N_SYM_LOCAL,
    STIFF_CORRECTED,
    STIFF_PRINTED,
    stiff_constants,
)
from proofs_check.certified.linear import CertifiedGait
from proofs_check.checks.certified.common import (
    EX_LINEAR_CONSTANTS,
    TOLERANCE,
    certified_ex_linear,
    gait_details,
    spectral_n_range,
)
from proofs_check.config import RunConfig
from proofs_check.examples import viscous_two_block
from proofs_check.hypotheses import check_hypotheses
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T


# ---------------------------------------------------------------------------------------- Section 6
def attractor_verdict(gait: CertifiedGait) -> Verdict:
    """th:attractor_viscous for one model: certified spectral radius of Phi(T) < 1, Liouville consistent."""
    rho = ball_dict(gait.spectral_radius)
    if not gait.liouville_consistent:
        return Verdict(Status.UNDETERMINED, f"model {gait.model}",
                       "the certified det Phi(T) disagrees with Liouville's formula: the certificate is invalid",
                       tolerance=TOLERANCE, details=gait_details(gait))
    if gait.contracting:
        status, what = Status.HOLDS, "< 1: all characteristic multipliers lie inside the unit disc"
    elif gait.spectral_radius > 1:
        status, what = Status.FAILS, "> 1: a multiplier lies outside the unit disc"
    else:
        status, what = Status.UNDETERMINED, "straddles 1"
    return Verdict(status, f"model {gait.model} (n = {len(gait.v0)}), one viscous model",
                   f"certified spectral radius of the monodromy Phi(T) in [{rho['mid'] - rho['rad']:.6g}, "
                   f"{rho['mid'] + rho['rad']:.6g}] {what} ({gait.spectral_method}; independently "
                   f"rho <= min_k ||Phi^k||^(1/k) <= {float(gait.spectral_radius_norm.upper()):.6g}); exponential "
                   "convergence with rate at least -log(rho)/T", tolerance=TOLERANCE,
                   consequences="the exponential convergence of th:attractor_viscous and the unique gait of ex:linear",
                   details=gait_details(gait))


def check_attractor_viscous_certified(cfg: RunConfig) -> Verdict:
    """th:attractor_viscous on ex:linear: the certified spectral radius of Phi(T) is < 1."""
    return attractor_verdict(certified_ex_linear())


def stiffbody_verdict(ns: range, printed: sp.Expr = STIFF_PRINTED, corrected: sp.Expr = STIFF_CORRECTED) -> Verdict:
    """hyp:stiffbody: the printed threshold vs 2 m lambda_min(B), the value eq:dotV needs, for A_sh = k I."""
    larger, equal = [], []
    per_n = {}
    with working_precision():
        for n in ns:
            c = stiff_constants(n, sp.Integer(1), sp.Integer(1), sp.Integer(1), sp.Integer(0))
            need = 2 * c.m * c.lambda_min_B        # C_f < 2 m lambda_min(B) makes eq:dotV's |z|^2 coefficient < 0
            pb = eval_constant(printed.subs({K_SYM: 1, N_SYM_LOCAL: n}))
            cb = eval_constant(corrected.subs({K_SYM: 1, N_SYM_LOCAL: n}))
            if pb > need:
                larger.append(n)
            if cb.overlaps(need):
                equal.append(n)
            per_n[n] = {"printed": ball_dict(pb), "needed": ball_dict(need)}
        ex = stiff_constants(**EX_LINEAR_CONSTANTS)
    example = {"n": 2, "k": 1, "m": 1, "C_f": 3, "printed_threshold": ball_dict(ex.stiff_printed),
               "corrected_threshold": ball_dict(ex.stiff_corrected)}
    scope = f"A_sh = k I (k = 1; thresholds scale with k), n = {ns.start}..{ns.stop - 1}; ex:linear's constants"
    cf = sp.Symbol("C_f")
    if len(larger) == len(ns) and len(equal) == len(ns):
        return Verdict(Status.MISPRINT, scope,
                       "the printed threshold 4k(1 - cos(pi/(n-1))) exceeds 2 m lambda_min(B) = 4k(1 - cos(pi/n)) for "
                       f"every n (n = {ns.start}: {per_n[ns.start]['printed']['mid']:.6g}k vs "
                       f"{per_n[ns.start]['needed']['mid']:.6g}k), so a C_f between the two satisfies the printed (A6) while the "
                       "|z|^2 coefficient of eq:dotV, (delta/k)(C_f/(2m) - lambda_min), is >= 0 and the proof of "
                       "lemma:stiff_dissip stops; with the corrected threshold it is negative. ex:linear's constants "
                       f"(C_f = 3) satisfy both ({float(ex.stiff_corrected.mid()):g} and "
                       f"{float(ex.stiff_printed.mid()):g})",
                       tolerance=TOLERANCE, printed=sp.latex(sp.Lt(cf, printed)), corrected=sp.latex(sp.Lt(cf, corrected)),
                       consequences=("lemma:stiff_dissip and th:attractor_stiff hold under the corrected (A6) "
                                     "C_f < 4k(1 - cos(pi/n)), which is stronger than the printed one"),
                       details={"per_n": per_n, "ex_linear": example})
    if len(equal) == len(ns):
        return Verdict(Status.HOLDS, scope, "the threshold equals 2 m lambda_min(B) for every n", tolerance=TOLERANCE,
                       printed=sp.latex(sp.Lt(cf, printed)), details={"per_n": per_n, "ex_linear": example})
    return Verdict(Status.UNDETERMINED, scope, f"printed > needed for n = {larger}; corrected = needed for n = {equal}",
                   tolerance=TOLERANCE, details={"per_n": per_n})


def check_stiffbody_certified(cfg: RunConfig) -> Verdict:
    """hyp:stiffbody: printed vs corrected threshold, certified for n = 2..50 and ex:linear's constants."""
    return stiffbody_verdict(spectral_n_range(cfg))


def check_viscous_remarks(cfg: RunConfig) -> Verdict:
    """eq:viscous: (A1)-(A3) hold automatically, and (A4) holds iff mu_i >= mu_hat > 0.

    On mu = 2 + sin(2 pi t) (min 1: (A4) with mu_hat = 1) and mu = 1 + sin(2 pi t) (min 0: (A4) fails),
    the checker must find (A1)-(A3) and eq:viscous hold in both, (A4) hold with certified mu_hat equal to
    min mu in the first and fail in the second.

    Paper: eq:viscous, th:attractor_viscous.
    """
    good, bad = check_hypotheses(viscous_two_block(2 + sp.sin(2 * sp.pi * T))), \
        check_hypotheses(viscous_two_block(1 + sp.sin(2 * sp.pi * T)))
    auto = all(r[h].status is Status.HOLDS for r in (good, bad) for h in ("hyp:A1", "hyp:A2", "hyp:A3", "eq:viscous"))
    mu_hat = good["hyp:A4"].constants.get("mu_hat_lower")
    iff = (good["hyp:A4"].status is Status.HOLDS and mu_hat is not None and abs(float(mu_hat) - 1) < 1e-9
           and bad["hyp:A4"].status is Status.FAILS)
    undecided = [r[h] for r in (good, bad) for h in ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "eq:viscous")
                 if r[h].status is Status.UNDETERMINED]
    scope = "mu(t) = 2 + sin(2 pi t) and 1 + sin(2 pi t), n = 2"
    if undecided:
        return Verdict(Status.UNDETERMINED, scope, "the checker could not decide: " + undecided[0].evidence)
    status = Status.HOLDS if auto and iff else Status.FAILS
    return Verdict(status, scope,
                   f"(A1)-(A3) and eq:viscous hold for both laws: {auto}; (A4) holds with certified mu_hat = "
                   f"{mu_hat} = min mu for the first and fails for the second (min mu = 0): {iff}",
                   tolerance="certified lower bound of inf dF/dv compared with min mu to 1e-9")
