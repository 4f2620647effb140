"""Certified checks of Example ex:resonance: the friction bound alpha.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: stmt:res-alpha, eq:bound.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, working_precision
from proofs_check.certified.constants import certify_alpha
from proofs_check.checks.certified.common import TOLERANCE
from proofs_check.config import RunConfig
from proofs_check.results import Status, Verdict


# ---------------------------------------------------------------------------------------- Section 4
def alpha_verdict(k: sp.Expr = sp.Integer(2), A: sp.Expr = sp.Integer(3),
                  alpha: sp.Expr = 5 * sp.pi / 4 + sp.pi ** 2 / 8) -> Verdict:
    """stmt:res-alpha: alpha bounds |F_1| + |F_2| for F = atan(v)(5 - atan v)/4 and 0 < alpha < kA."""
    cert = certify_alpha(k, A, alpha)
    with working_precision():
        two_sup = 2 * cert.sup_abs_F
        bound_ok = two_sup < cert.alpha or (two_sup.overlaps(cert.alpha) and sp.simplify(
            2 * (sp.pi / 2) * (5 + sp.pi / 2) / 4 - alpha) == 0)
        details = {"alpha": ball_dict(cert.alpha), "kA": ball_dict(cert.kA), "sup_F1_plus_F2": ball_dict(two_sup),
                   "dg_range": ball_dict(cert.derivative_range)}
        printed = sp.latex(sp.And(sp.Lt(0, alpha, evaluate=False), sp.Lt(alpha, k * A, evaluate=False), evaluate=False))
        scope = f"ex:resonance with k = {k}, A = {A}, F = atan(v)(5 - atan v)/4"
        if cert.derivative_range > 0 and bound_ok and cert.alpha > 0 and cert.alpha < cert.kA:
            return Verdict(Status.HOLDS, scope,
                           f"certified alpha = {details['alpha']['mid']:.12f} in (0, {details['kA']['mid']:g}); "
                           "g(a) = a(5 - a)/4 is increasing on a = atan v in [-pi/2, pi/2] (g' ball > 0), so "
                           "sup |F_1| + |F_2| = 2|g(-pi/2)| = alpha (symbolically equal, balls overlap)",
                           tolerance=TOLERANCE, printed=printed, details=details)
        if not bound_ok:
            return Verdict(Status.FAILS, scope, f"sup |F_1| + |F_2| = {two_sup} exceeds alpha = {cert.alpha}",
                           tolerance=TOLERANCE, printed=printed, details=details)
        return Verdict(Status.FAILS, scope, f"alpha = {cert.alpha} is not in (0, kA = {cert.kA})",
                       tolerance=TOLERANCE, printed=printed, details=details)


def check_res_alpha_certified(cfg: RunConfig) -> Verdict:
    """stmt:res-alpha: alpha = 5pi/4 + pi^2/8 < kA = 6 (k = 2, A = 3) and alpha bounds the friction."""
    return alpha_verdict()
