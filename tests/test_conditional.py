"""conditional_on per part: a claim that takes only the equal blocks of (A6) is not conditional on (A6)'s
misprinted threshold; one that takes the threshold, or the whole claim, is; a gap is taken by every use."""

from __future__ import annotations

import pytest

from proofs_check import paper
from proofs_check.claims import _takes_finding, all_claims
from proofs_check.results import Status

EQUAL_BLOCKS_ONLY = ("eq:z_second_order", "eq:delta_cond", "eq:Vcoerc", "eq:dotV", "eq:1card_bis", "eq:baric_bound",
                     "eq:baric_dissip", "stmt:stiff-beta")
TAKE_THE_THRESHOLD = ("eq:Vsteep", "lemma:stiff_dissip", "th:attractor_stiff")


def test_the_threshold_is_what_is_misprinted() -> None:
    assert {p.name for p in paper.statement("hyp:stiffbody").parts if p.corrected} == {"threshold"}


@pytest.mark.parametrize("claim", EQUAL_BLOCKS_ONLY)
def test_equal_blocks_do_not_take_the_threshold(claim: str) -> None:
    assert not _takes_finding(claim, "hyp:stiffbody", Status.MISPRINT)
    assert _takes_finding(claim, "hyp:stiffbody", Status.GAP)  # a gap would be in the proof: every use takes it


@pytest.mark.parametrize("claim", TAKE_THE_THRESHOLD)
def test_the_threshold_is_taken_where_the_paper_uses_it(claim: str) -> None:
    assert _takes_finding(claim, "hyp:stiffbody", Status.MISPRINT)


def test_uses_only_names_a_used_claim() -> None:
    for claim in all_claims():
        if claim.statement is None:
            continue
        for dep, items in claim.statement.uses_only:
            assert dep in claim.uses and items, (claim.id, dep)
