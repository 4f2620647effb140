"""Certified checks of Section 2 (sec:model): what the paper asserts about its examples' hypotheses.

The paper says which hypotheses its examples satisfy (ex:resonance: (A1), (A2), (A3), (A4*) and not
(A4); ex:linear: viscous with mu_i >= 1). Each check runs :func:`proofs_check.hypotheses.check_hypotheses`
(certified interval enclosures) on those models and compares its verdicts with the paper's words.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:A5, hyp:Dfric, ex:resonance, ex:linear.
"""

from __future__ import annotations

from functools import cache

from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear, ex_resonance
from proofs_check.hypotheses import HypothesesReport, check_hypotheses
from proofs_check.results import Status, Verdict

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
