"""Certified checks of Example ex:resonance and the remark after it: the friction bound alpha, the
periodic gait off resonance.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: stmt:res-alpha, eq:bound, stmt:nonresonant.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, working_precision
from proofs_check.certified.constants import certify_alpha
from proofs_check.checks.certified.common import TOLERANCE
from proofs_check.config import RunConfig
from proofs_check.paper import statement as paper_statement
from proofs_check.results import Status, Strength, Verdict


# ---------------------------------------------------------------------------------------- Section 4
def printed_alpha() -> sp.Expr:
    """stmt:res-alpha's alpha as the registry has it (the paper's printed value)."""
    part = paper_statement("stmt:res-alpha").part("alpha")
    return part.parse(part.printed, where="stmt:res-alpha.alpha")


def alpha_verdict(k: sp.Expr = sp.Integer(2), A: sp.Expr = sp.Integer(3), alpha: sp.Expr | None = None) -> Verdict:
    """stmt:res-alpha: alpha (default: as printed) bounds |F_1| + |F_2| for F = atan(v)(5 - atan v)/4 and 0 < alpha < kA."""
    alpha = printed_alpha() if alpha is None else alpha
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


def nonresonant_verdict(result, a4_status: Status) -> Verdict:
    """stmt:nonresonant from a Krawczyk result: existence and local attractivity proved, global attraction evidence.

    ``a4_status`` is the certified verdict on (A4) for the model: where it fails, no theorem of the
    paper gives global attraction, so that part stays the numerical evidence of check_nonresonant.
    """
    from proofs_check.checks.certified.s4_massera import ORBIT_TOLERANCE, orbit_details

    details = orbit_details(result) | {"hyp:A4": a4_status.value}
    scope = (f"{result.model}: L_1 = cos t, k = 2, F = atan(v)(5 - atan v)/4, T = 2 pi; existence and local "
             "attractivity (global attraction is not certified)")
    if not result.proved:
        return Verdict(Status.UNDETERMINED, scope, f"no certified orbit: {result.reason}", tolerance=ORBIT_TOLERANCE,
                       details=details)
    why = ("(A4) fails (the friction is bounded), so th:Massera_red does not apply"
           if a4_status is Status.FAILS else f"(A4) is {a4_status.value} here")
    if not result.stable:
        return Verdict(Status.UNDETERMINED, scope, f"a certified periodic orbit, but {result.proved_text()}",
                       tolerance=ORBIT_TOLERANCE, details=details)
    return Verdict(Status.HOLDS, scope,
                   f"proved: {result.proved_text()}. The periodic attractor the simulations suggest exists and "
                   f"attracts locally; that it attracts every solution (globally) remains numerical evidence: {why}",
                   tolerance=ORBIT_TOLERANCE, details=details, strength=Strength.INSTANCE,
                   consequences="global attraction: evidence only (check_nonresonant); no theorem of the paper covers "
                                "this model")


def check_nonresonant_certified(cfg: RunConfig) -> Verdict:
    """stmt:nonresonant: a certified unique, locally exponentially stable periodic gait off resonance (~5 s)."""
    from proofs_check.certified.nonlinear import krawczyk_periodic_orbit
    from proofs_check.examples import ex_nonresonant
    from proofs_check.hypotheses import check_hypotheses

    model = ex_nonresonant()
    return nonresonant_verdict(krawczyk_periodic_orbit(model), check_hypotheses(model).status("hyp:A4"))
