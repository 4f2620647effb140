"""The paper's assertions about its hypotheses, checked with the hypotheses checker.

The paper says which hypotheses its examples satisfy (ex:resonance: (A1), (A2), (A3), (A4*) and not
(A4); ex:linear: viscous with mu_i >= 1) and what eq:viscous implies ((A1)-(A3) automatically; (A4)
iff mu_i >= mu_hat). Each check runs :func:`proofs_check.hypotheses.check_hypotheses` on those models
and compares its certified verdicts with the paper's words.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:A5, hyp:Dfric, eq:viscous, ex:resonance, ex:linear.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.friction import viscous
from proofs_check.hypotheses import HypothesesReport, check_hypotheses
from proofs_check.model import CrawlerModel
from proofs_check.examples import ex_linear, ex_resonance
from proofs_check.results import Status
from proofs_check.symbols import T

#: what the paper asserts: hypothesis id -> {model name: expected status}
PAPER_ASSERTIONS: dict[str, dict[str, Status]] = {
    "hyp:A1": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.HOLDS},
    "hyp:A2": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.HOLDS},
    "hyp:A3": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.HOLDS},
    "hyp:A4": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.FAILS},
    "hyp:A5": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.HOLDS},
    "hyp:Dfric": {"paper:ex-linear": Status.HOLDS, "paper:ex-resonance": Status.HOLDS},
}
WHERE = {"paper:ex-linear": "Example ex:linear (viscous, mu_i = 2 +- sin 2 pi t >= 1)",
         "paper:ex-resonance": "Example ex:resonance (A1-A3, A4* hold; bounded friction, so A4 fails)"}


@cache
def _report(name: str) -> HypothesesReport:
    model = {"paper:ex-linear": ex_linear, "paper:ex-resonance": ex_resonance}[name]()
    return check_hypotheses(model)


def compare(hid: str, assertions: dict[str, Status], reports: dict[str, HypothesesReport]) -> Verdict:
    """The verdict on the paper's assertions about ``hid`` given the checker's reports per model."""
    rows, undecided, contradicted = [], [], []
    for name, expected in assertions.items():
        got = reports[name][hid]
        rows.append(f"{name}: {got.status.value} (paper: {expected.value})")
        if got.status is Status.UNDETERMINED:
            undecided.append(f"{name}: {got.evidence}")
        elif got.status is not expected:
            contradicted.append(f"{name}: the paper says {expected.value}, the checker finds {got.status.value} "
                                f"({got.evidence})")
    scope = "the paper's examples: " + "; ".join(WHERE.get(n, n) for n in assertions)
    if contradicted:
        return Verdict(Status.FAILS, scope, "; ".join(contradicted))
    if undecided:
        return Verdict(Status.UNDETERMINED, scope, "the checker could not decide: " + "; ".join(undecided))
    constants = {n: reports[n][hid].constants for n in assertions}
    return Verdict(Status.HOLDS, scope, "as the paper says: " + "; ".join(rows),
                   tolerance="certified: interval (Arb) bounds and symbolic identities; sampling only finds witnesses",
                   details={"constants": constants})


def _paper_check(hid: str):
    def check(cfg: RunConfig) -> Verdict:
        reports = {name: _report(name) for name in PAPER_ASSERTIONS[hid]}
        return compare(hid, PAPER_ASSERTIONS[hid], reports)

    check.__name__ = f"check_paper_{hid.split(':')[1]}"
    check.__doc__ = f"{hid} on the paper's examples: the certified verdicts agree with what the paper asserts."
    return check


check_paper_A1 = _paper_check("hyp:A1")
check_paper_A2 = _paper_check("hyp:A2")
check_paper_A3 = _paper_check("hyp:A3")
check_paper_A4 = _paper_check("hyp:A4")
check_paper_A5 = _paper_check("hyp:A5")
check_paper_Dfric = _paper_check("hyp:Dfric")


def _viscous_model(mu: sp.Expr) -> CrawlerModel:
    return CrawlerModel(name=f"viscous {mu}", period=sp.Integer(1), masses=(sp.Integer(1),) * 2,
                        stiffness=sp.Integer(1), friction=(viscous(mu),) * 2, rest_lengths=(sp.cos(2 * sp.pi * T),))


def check_viscous_remarks(cfg: RunConfig) -> Verdict:
    """eq:viscous: (A1)-(A3) hold automatically, and (A4) holds iff mu_i >= mu_hat > 0.

    On mu = 2 + sin(2 pi t) (min 1: (A4) with mu_hat = 1) and mu = 1 + sin(2 pi t) (min 0: (A4) fails),
    the checker must find (A1)-(A3) and eq:viscous hold in both, (A4) hold with certified mu_hat equal to
    min mu in the first and fail in the second.

    Paper: eq:viscous, th:attractor_viscous.
    """
    good, bad = check_hypotheses(_viscous_model(2 + sp.sin(2 * sp.pi * T))), \
        check_hypotheses(_viscous_model(1 + sp.sin(2 * sp.pi * T)))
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
