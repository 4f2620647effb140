"""The claims registry covers the paper: every label, in the paper's order, with valid references."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from proofs_check import claims as registry
from proofs_check.claims.registry import Check, Claim
from proofs_check.config import RunConfig
from proofs_check.errors import UnknownClaimError
from proofs_check.paper.index import index_paper, shipped_index
from proofs_check.results import Kind, Method, Status, Verdict

#: the paper's source, where one is at hand: $MASSERA_PAPER, else ../shared/paper/paper.tex beside the checkout
PAPER = Path(os.environ.get("MASSERA_PAPER") or Path(__file__).resolve().parents[1].parent / "shared" / "paper" / "paper.tex")
ROOT = Path(__file__).resolve().parents[1]

#: labels that name no claim: sections and figures
NOT_CLAIMS = ("sec:", "fig:", "subfig:")
#: ids the project gives to the paper's unlabelled claims
UNLABELLED = ("stmt:norm-M", "stmt:eig-PPT", "stmt:lambda-min-B", "stmt:psi-bound", "stmt:res-green",
              "stmt:res-integral", "stmt:res-alpha", "stmt:res-th", "stmt:nonresonant",
              "stmt:ex-linear-half-period", "stmt:ex-linear-competent", "stmt:stiff-beta")


def paper_labels() -> list[str]:
    """The labels of the paper that state something, in the paper's order (from the shipped index)."""
    return [x.label for x in shipped_index().labels if not x.label.startswith(NOT_CLAIMS)]


def test_the_shipped_index_is_the_papers() -> None:
    """The index the tests rely on was made from the paper's current source (when the source is here)."""
    if not PAPER.is_file():
        pytest.skip(f"no paper source at {PAPER} (set MASSERA_PAPER to check the shipped index against one)")
    fresh = index_paper(PAPER.read_text(encoding="utf-8"))
    assert fresh == shipped_index(), "the index is stale: run python -m verify.paperindex " + str(PAPER)


def test_the_index_numbers_what_the_paper_typesets() -> None:
    idx = shipped_index()
    assert [idx.get(k).number for k in ("th:Massera_red", "eq:dotV", "hyp:Dfric", "hyp:stiffbody", "eq:conv_vel")] == \
        ["Theorem 4.1", "(7.5)", "(A4*)", "(A6)", "(3.5b)"]


def add_a_claim_checklist() -> str:
    """The README's "Add a claim" checklist, as printed to a developer whose label has no claim."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    begin = text.index("<!-- add-a-claim:begin")
    return text[text.index("\n", begin) + 1:text.index("<!-- add-a-claim:end -->")].strip()


def test_every_label_has_a_claim():
    missing = [label for label in paper_labels() if label not in registry.ids()]
    assert not missing, f"labels of the paper without a claim: {missing}. To add one:\n{add_a_claim_checklist()}"


def test_the_checklist_names_the_three_places_a_claim_lives():
    steps = add_a_claim_checklist().splitlines()
    assert len(steps) == 5 and all(s.startswith(f"{i}. ") for i, s in enumerate(steps, start=1))
    text = "\n".join(steps)
    assert all(place in text for place in ("proofs_check/paper/", "proofs_check/checks/", "proofs_check/claims/"))


def test_labelled_claims_follow_the_papers_order():
    labels = paper_labels()
    ours = [i for i in registry.ids() if i in labels]
    assert ours == labels


def test_unlabelled_claims_are_registered():
    for claim_id in UNLABELLED:
        assert registry.get(claim_id).id == claim_id


def test_uses_refer_to_registered_claims():
    known = set(registry.ids())
    for claim in registry.all_claims():
        unknown = set(claim.uses) - known
        assert not unknown, f"{claim.id} uses unknown ids {unknown}"


def test_claims_quote_the_printed_statement():
    for claim in registry.all_claims():
        assert isinstance(claim.kind, Kind)
        assert claim.printed.strip(), claim.id
        assert claim.title.strip(), claim.id


def test_unknown_id_suggests_close_matches():
    with pytest.raises(UnknownClaimError) as info:
        registry.get("th:contrazion")
    assert "th:contrazione" in info.value.one_line()


def test_claim_status_comes_from_its_checks():
    def refuted(cfg: RunConfig) -> Verdict:
        return Verdict(Status.MISPRINT, "n = 2", "printed 4, true 2", corrected="2")

    def confirmed(cfg: RunConfig) -> Verdict:
        return Verdict(Status.HOLDS, "n = 2", "equal")

    claim = Claim("x:test", Kind.STATEMENT, "s", "t", "p",
                  checks=(Check("a", Method.SYMBOLIC, confirmed), Check("b", Method.NUMERIC, refuted)))
    result = claim.run(RunConfig())
    assert result.status is Status.MISPRINT and result.corrected == "2"
    assert [c.passed for c in result.checks] == [True, False]
    empty = Claim("x:none", Kind.STATEMENT, "s", "t", "p").run(RunConfig())
    assert empty.status is Status.UNDETERMINED and empty.reason == "no check implemented"


def test_a_result_resting_on_a_gap_or_a_major_misprint_is_conditional_on_it() -> None:
    """lemma:stiff_dissip rests on eq:Vsteep (a gap), eq:Vcoerc (false for the A_sh (A6) allows) and on (A6)
    (a misprint whose correction changes the hypothesis); eq:dotE rests on neither. (th:attractor_stiff
    rests on the lemma as well, through 42 claims: the lemma's 19 run here.)"""
    results = {r.id: r for r in registry.run_claims([registry.get("lemma:stiff_dissip"), registry.get("eq:dotE")],
                                                     RunConfig(n_max=6, examples=4))}
    assert {"eq:Vsteep", "eq:Vcoerc", "hyp:stiffbody"} <= set(results["lemma:stiff_dissip"].conditional_on)
    assert results["eq:dotE"].conditional_on == ()


def test_no_consequence_says_a_gap_or_a_failure_survives() -> None:
    """A check's "what it affects" never says that a claim survives which another check finds to be a gap
    or false (checked on the committed reports/claims.json, which the README's main command writes)."""
    import json

    data = json.loads((Path(__file__).resolve().parents[1] / "reports" / "claims.json").read_text(encoding="utf-8"))
    status = {c["id"]: c["status"] for c in data["claims"]}
    bad = []
    for claim in data["claims"]:
        for check in claim["checks"]:
            for sentence in re.split(r"(?<=[.;])\s+", check["consequences"]):
                if "surviv" not in sentence:
                    continue
                for cid, st in status.items():
                    if st in ("gap", "fails") and re.search(r"(?<![\w:])" + re.escape(cid) + r"(?!\w)", sentence):
                        bad.append(f"{claim['id']}/{check['name']}: {cid} ({st}) in {sentence!r}")
    assert not bad, bad
