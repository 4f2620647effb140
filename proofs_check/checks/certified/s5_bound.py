"""Certified checks of Section 5 (sec:bound): the viscous attractor and the (A6) thresholds.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: th:attractor_viscous, hyp:stiffbody, eq:viscous.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, eval_constant, working_precision
from proofs_check.certified.constants import SpectrumCertificate, certify_spectrum
from proofs_check.certified.linear import CertifiedGait
from proofs_check.checks.certified.common import (
    EX_LINEAR_CONSTANTS,
    TOLERANCE,
    certified_ex_linear,
    gait_details,
    spectral_n_range,
)
from proofs_check.checks.certified.s7_stiff import (
    KM_SAMPLES,
    SPECTRUM_TOLERANCE,
    compare_with_lambda_min,
    sweep_lambda_min,
)
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.s5_bound import proof_threshold
from proofs_check.config import RunConfig
from proofs_check.errors import ExpressionError
from proofs_check.examples import viscous_two_block
from proofs_check.hypotheses import check_hypotheses
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import said
from proofs_check.results import Status, Strength, Verdict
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


def decide_threshold_certified(ns: range, threshold: sp.Expr) -> Decision:
    """Is threshold(k, n) <= 2 m lambda_min(B) = proof_threshold, with lambda_1(P P^T) certified from the matrix?

    A smaller threshold is a stronger hypothesis, still sufficient. When threshold/k does not involve k
    (sympy), k = 1 covers every k > 0; otherwise k in {1/4, 1, 4} is sampled.

    Paper: hyp:stiffbody, eq:dotV.
    """
    k, n = SYMBOLS["k"], SYMBOLS["n"]
    lam1 = sp.Symbol("lambda_1", positive=True)
    per_lambda = sp.cancel(proof_threshold(k, n, lam_min=lambda _n: lam1) / lam1)   # the proof needs C_f < this * lambda_1
    unit = sp.cancel(threshold / per_lambda)                                       # compared with lambda_1
    scale_free = k not in unit.free_symbols
    ks = (sp.Integer(1),) if scale_free else KM_SAMPLES
    where = f"n = {ns.start}..{ns.stop - 1}"
    scope = (f"A_sh = k I, every k > 0 (thresholds scale with k), {where}" if scale_free
             else f"A_sh = k I, k in {{1/4, 1, 4}}, {where}")
    strength = Strength.FINITE if scale_free else Strength.INSTANCE

    def compare(nn: int, kk: sp.Expr, cert: SpectrumCertificate) -> tuple[str, dict | None]:
        s = compare_with_lambda_min(unit.subs({k: kk, n: nn}), cert)
        if s is not None and s < 0:
            need = eval_constant(per_lambda.subs(k, kk)) * cert.lambda_min
            return "bad", {"n": nn, "k": kk, "threshold": ball_dict(eval_constant(threshold.subs({k: kk, n: nn}))),
                           "needed": ball_dict(need)}
        return ("unknown" if s is None else "equal" if s == 0 else "ok"), None

    found = sweep_lambda_min(ns, ks, compare)
    bad, unknown = found.bad, found.unknown
    rule = "eq:dotV's |z|^2 coefficient (delta/k)(C_f/(2m) - lambda_min(B)) is negative iff C_f < 2 m lambda_min(B)"
    if bad:
        c, fails = bad[0], [b["n"] for b in bad]
        which = "every n" if len(bad) == len(ns) else f"n = {fails}"
        return Decision(False, f"{rule}; the threshold exceeds the certified 2 m lambda_min(B) for {which} (n = {c['n']}, "
                        f"k = {c['k']}: {c['threshold']['mid']:.6g} vs {c['needed']['mid']:.6g}), so a C_f between "
                        "the two satisfies the judged (A6) while the coefficient is >= 0 and the proof of "
                        "lemma:stiff_dissip stops", scope, Strength.PROOF, {**c, "fails_for_n": fails})
    if unknown:
        return Decision(None, f"the threshold could not be compared with the certified 2 m lambda_min(B) for n = "
                        f"{sorted(set(unknown))}", scope, strength)
    eq = found.equality_note(ns, "equal to it")
    return Decision(True, f"{rule}; the threshold is <= the certified 2 m lambda_min(B) for each n = {ns.start}.."
                    f"{ns.stop - 1}{eq}", scope, strength)


def stiffbody_verdict(ns: range, statement: Judged) -> Verdict:
    """hyp:stiffbody judged for n in ``ns``; ``details`` also hold the judged threshold at ex:linear's constants."""
    k, n = SYMBOLS["k"], SYMBOLS["n"]
    threshold = statement.value("threshold")
    with working_precision():
        ex = EX_LINEAR_CONSTANTS
        cert = certify_spectrum(ex["n"])
        at = {k: ex["k"], n: ex["n"]}
        lam1 = sp.Symbol("lambda_1", positive=True)
        per_lambda = sp.cancel(proof_threshold(k, n, lam_min=lambda _n: lam1) / lam1).subs(k, ex["k"])
        try:
            t_ball = ball_dict(eval_constant(threshold.subs(at)))
        except ExpressionError:
            t_ball = None
        example = {"n": ex["n"], "k": ex["k"], "m": ex["m"], "C_f": ex["C_f"], "threshold": t_ball,
                   "needed": ball_dict(eval_constant(per_lambda) * cert.lambda_min)}
    cf = sp.Symbol("C_f")
    return judge(statement, ("threshold",), lambda v: decide_threshold_certified(ns, v["threshold"]),
                 latex=lambda v: sp.latex(sp.Lt(cf, v["threshold"])), tolerance=SPECTRUM_TOLERANCE,
                 consequences=("lemma:stiff_dissip and th:attractor_stiff hold under the corrected (A6) "
                               "C_f < 4k(1 - cos(pi/n)), which is stronger than the printed one"),
                 details={"ex_linear": example})


def check_stiffbody_certified(cfg: RunConfig, statement: Judged) -> Verdict:
    """hyp:stiffbody: the judged threshold against the certified 2 m lambda_min(B), n = 2..50 (A_sh = k I).

    Paper: hyp:stiffbody.
    """
    return stiffbody_verdict(spectral_n_range(cfg), statement)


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
                   f"(A1)-(A3) and eq:viscous hold for both laws: {said(auto)}; (A4) holds with certified mu_hat = "
                   f"{mu_hat} = min mu for the first and fails for the second (min mu = 0): {said(iff)}",
                   tolerance="certified lower bound of inf dF/dv compared with min mu to 1e-9")
