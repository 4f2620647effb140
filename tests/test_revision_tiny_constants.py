"""Revisions that once got ``holds`` (a judged formula off by a constant within 1e-26 of the
truth, whose judging checks used to be undecided), two per claim: each is refuted now, exactly (Arb balls
at doubling precision, then an exact zero test), by the checks that judge the revision. The revisions of
hyp:stiffbody, stmt:eig-PPT, stmt:r-bound, stmt:lambda-min-B, eq:1card_bis, eq:linearsol and
eq:baric_dissip are tests/test_revision_budget.py's (through the CLI)."""

from __future__ import annotations

import pytest

from proofs_check import claims as registry
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.results import Status

CASES = [
    ("stmt:res-alpha", {"alpha": "(5*pi/4 + pi**2/8)*(1 - exp(-60))"}),
    ("stmt:res-alpha", {"alpha": "5*pi/4 + pi**2/8 - log(1 + exp(-80))"}),
    ("cor:Massera_loc", {"dimension": "n*(1 + exp(-60))"}),
    ("cor:Massera_loc", {"dimension": "n + log(1 + exp(-80))"}),
    ("stmt:app-energy-identity", {"energy": "(qM/2 + qA/2)*(1 + exp(-60))"}),
    ("stmt:app-energy-identity", {"supply": "lv*(1 + exp(-60))"}),
    ("eq:reconstruction", {"phase": "V1*(1 + exp(-60))"}),
    ("eq:reconstruction", {"phase": "V1 + log(1 + exp(-80))"}),
]


@pytest.mark.parametrize(("claim", "texts"), CASES, ids=[f"{c}:{list(t.values())[0]}" for c, t in CASES])
def test_a_revision_off_by_a_tiny_constant_fails(claim: str, texts: dict[str, str]) -> None:
    result = registry.get(claim).run(RunConfig(), judged=Judged(statement(claim)).with_texts("test", texts))
    assert result.status is Status.FAILS, (result.status, result.reason)


@pytest.mark.parametrize("claim", sorted({c for c, _ in CASES}))
def test_the_recorded_correction_or_the_printed_truth_is_not_refuted(claim: str) -> None:
    # the control: the same claims on their printed statements (a correction where there is one) hold
    result = registry.get(claim).run(RunConfig())
    assert result.status in (Status.HOLDS, Status.MISPRINT), (result.status, result.reason)
