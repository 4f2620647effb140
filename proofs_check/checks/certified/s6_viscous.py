"""Certified checks of Section 6 (sec:viscous): Liouville's formula and Example ex:linear's gait.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: eq:linear_homogeneous, ex:linear.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, eval_constant, working_precision
from proofs_check.certified.linear import CertifiedGait
from proofs_check.checks.certified.common import (
    TOLERANCE,
    certified_ex_linear,
    gait_details,
)
from proofs_check.checks.certified.s5_bound import attractor_verdict
from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Verdict
from proofs_check.symbols import T


def liouville_verdict(model: CrawlerModel, gait: CertifiedGait, formula: sp.Expr) -> Verdict:
    """eq:linear_homogeneous via Liouville: the certified det Phi(T) must contain ``formula``'s value.

    ``formula`` is a sympy constant (the closed form of det Phi(T) being tested), e.g.
    exp(-int_0^T sum mu_i/m_i dt) = e^{-4} for ex:linear.
    """
    printed_eq = sp.latex(sp.Eq(sp.Symbol(r"\det \Phi(T)"), formula, evaluate=False))
    with working_precision():
        exact = eval_constant(formula, where="Liouville formula")
        det = gait.det_monodromy
        details = {"det_monodromy": ball_dict(det), "formula_value": ball_dict(exact),
                   "liouville_quadrature": ball_dict(gait.liouville_det)}
        if det.contains(exact) and det.overlaps(gait.liouville_det):
            return Verdict(Status.HOLDS, f"model {model.name}",
                           f"the enclosure of det Phi(T) (radius {float(det.rad()):.2g}) contains the Liouville value "
                           f"{sp.latex(formula)} = exp(int_0^T tr A~) and overlaps Arb's quadrature of it",
                           tolerance=TOLERANCE, printed=printed_eq, details=details)
        if det.overlaps(exact):
            return Verdict(Status.UNDETERMINED, f"model {model.name}",
                           f"the enclosure of det Phi(T) = {det} overlaps {sp.latex(formula)} = {exact} without "
                           "containing it", tolerance=TOLERANCE, printed=printed_eq, details=details)
        return Verdict(Status.FAILS, f"model {model.name}",
                       f"the enclosure of det Phi(T) = {det} excludes {sp.latex(formula)} = {exact}",
                       tolerance=TOLERANCE, printed=printed_eq, details=details)


def ex_linear_liouville_formula(model: CrawlerModel | None = None) -> sp.Expr:
    """exp(-int_0^T sum mu_i/m_i dt) in closed form (sympy integrate), e^{-4} for ex:linear."""
    model = model or ex_linear()
    trace = sum(law.viscous_coefficient() / m for law, m in zip(model.friction, model.masses))
    return sp.exp(-sp.integrate(trace, (T, 0, model.period)))


def check_linear_homogeneous_certified(cfg: RunConfig) -> Verdict:
    """eq:linear_homogeneous on ex:linear: Liouville's det Phi(T) = e^{-4} contained, multipliers inside |z| < 1."""
    gait = certified_ex_linear()
    v = liouville_verdict(ex_linear(), gait, ex_linear_liouville_formula())
    if v.status is not Status.HOLDS or not gait.contracting:
        return v if v.status is not Status.HOLDS else attractor_verdict(gait)
    mods = [ball_dict(abs(m)) for m in gait.multipliers]
    return Verdict(Status.HOLDS, "ex:linear (n = 2)",
                   v.evidence + f"; the {len(mods)} certified multipliers have moduli "
                   + ", ".join(f"{d['mid']:.6f}" for d in mods) + " < 1",
                   tolerance=TOLERANCE, printed=v.printed, details=v.details | gait_details(gait))


def competent_verdict(gait: CertifiedGait) -> Verdict:
    """stmt:ex-linear-competent: the certified mean velocity g*/T of the gait excludes 0."""
    mv = ball_dict(gait.mean_velocity)
    if gait.mean_velocity.contains(0):
        return Verdict(Status.UNDETERMINED, f"model {gait.model}",
                       f"the enclosure of the mean velocity {mv['mid']:.3g} +- {mv['rad']:.2g} contains 0",
                       tolerance=TOLERANCE, details=gait_details(gait))
    return Verdict(Status.HOLDS, f"model {gait.model}, its unique gait",
                   f"certified mean velocity of the limit gait g*/T = {mv['mid']:.12f} +- {mv['rad']:.1e} != 0 "
                   f"(geometric phase per period g* = int_0^T v_1*)", tolerance=TOLERANCE,
                   consequences="ex:linear is competent, in contrast with prop:incomp (constant friction)",
                   details=gait_details(gait))


def check_ex_linear_competent_certified(cfg: RunConfig) -> Verdict:
    """stmt:ex-linear-competent: ex:linear's certified limit mean velocity is nonzero."""
    return competent_verdict(certified_ex_linear())
