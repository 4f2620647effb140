"""Results as data (proofs_check/results.py): round trips and the precedence of combine()."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from proofs_check.results import CheckResult, ClaimResult, Kind, Method, Status, Strength, combine

#: the documented precedence, weakest first: a refutation outranks a confirmation
ORDER = [Status.UNDETERMINED, Status.HOLDS, Status.GAP, Status.MISPRINT, Status.FAILS]

_text = st.text(st.characters(min_codepoint=32, max_codepoint=0x2FFF), min_size=1, max_size=30)
_json_scalars = st.one_of(st.integers(-10**6, 10**6), st.floats(allow_nan=False, allow_infinity=False),
                          st.booleans(), st.none(), _text)
_details = st.dictionaries(_text, st.one_of(_json_scalars, st.lists(_json_scalars, max_size=3)), max_size=4)


@st.composite
def check_results(draw, status: Status | None = None) -> CheckResult:
    status = draw(st.sampled_from(list(Status))) if status is None else status
    corrected = draw(_text) if status is Status.MISPRINT else draw(st.one_of(st.just(""), _text))
    return CheckResult(name=draw(_text), method=draw(st.sampled_from(list(Method))), status=status,
                       scope=draw(_text), evidence=draw(_text), tolerance=draw(st.one_of(st.just(""), _text)),
                       printed=draw(st.one_of(st.just(""), _text)), corrected=corrected,
                       consequences=draw(st.one_of(st.just(""), _text)), details=draw(_details))


@st.composite
def claim_results(draw) -> ClaimResult:
    checks = tuple(draw(st.lists(check_results(), max_size=4)))
    c = combine(checks)
    status, reason, corrected = c.status, c.reason, c.corrected
    return ClaimResult(id=draw(_text), kind=draw(st.sampled_from(list(Kind))), section=draw(_text),
                       title=draw(_text), printed=draw(_text), checks=checks, status=status, reason=reason,
                       corrected=corrected, uses=tuple(draw(st.lists(_text, max_size=3))))


@given(check_results())
def test_check_result_round_trip(result: CheckResult) -> None:
    data = result.to_dict()
    assert data["status"] == result.status.value and data["method"] == result.method.value
    assert data["passed"] is (result.status is Status.HOLDS)
    assert CheckResult.from_dict(data) == result
    assert CheckResult.from_dict(json.loads(json.dumps(data))) == result  # JSON-safe


@given(claim_results())
def test_claim_result_round_trip(result: ClaimResult) -> None:
    data = result.to_dict()
    assert [CheckResult.from_dict(c) for c in data["checks"]] == list(result.checks)
    assert data["uses"] == list(result.uses) and data["kind"] == result.kind.value
    assert ClaimResult.from_dict(data) == result
    assert ClaimResult.from_dict(json.loads(json.dumps(data))) == result


@given(st.lists(st.sampled_from(list(Status)), min_size=1, max_size=6), st.data())
def test_combine_takes_the_most_severe_status(statuses: list[Status], data) -> None:
    checks = tuple(data.draw(check_results(s)) for s in statuses)
    c = combine(checks)
    status, reason, corrected = c.status, c.reason, c.corrected
    assert status is max(statuses, key=ORDER.index)
    if status is Status.UNDETERMINED:
        assert reason == "; ".join(dict.fromkeys(c.evidence for c in checks))
    elif status is Status.HOLDS:
        assert reason == ""
    else:
        # the reason is the evidence of the first check with that status
        assert reason == next(c.evidence for c in checks if c.status is status)
    if status is Status.MISPRINT:
        # every distinct correction of the misprint checks, joined (a sentence with $ stands alone)
        forms = list(dict.fromkeys(c.corrected for c in checks if c.status is Status.MISPRINT and c.corrected))
        if forms and not any("$" in f for f in forms):
            assert corrected == r";\qquad ".join(forms)
        else:
            assert corrected == (forms[0] if forms else "")


@pytest.mark.parametrize(("stronger", "weaker"), list(zip(ORDER[1:], ORDER[:-1])))
def test_combine_pairwise_precedence(stronger: Status, weaker: Status) -> None:
    def make(status: Status) -> CheckResult:
        return CheckResult(name=status.value, method=Method.NUMERIC, status=status, scope="n = 2",
                           evidence=f"{status.value} evidence",
                           corrected="c" if status is Status.MISPRINT else "")

    for order in ((make(stronger), make(weaker)), (make(weaker), make(stronger))):
        assert combine(order).status is stronger


def test_combine_of_nothing_is_undetermined() -> None:
    c = combine(())
    assert (c.status, c.reason, c.corrected) == (Status.UNDETERMINED, "no check implemented", "")


def test_only_undetermined_checks_join_their_reasons() -> None:
    checks = tuple(CheckResult(name=f"c{i}", method=Method.SYMBOLIC, status=Status.UNDETERMINED, scope="s",
                               evidence=e) for i, e in enumerate(["timeout", "no closed form", "timeout"]))
    c = combine(checks)
    assert (c.status, c.reason, c.corrected) == (Status.UNDETERMINED, "timeout; no closed form", "")


def test_invariants_of_a_check_result() -> None:
    with pytest.raises(AssertionError, match="corrected"):
        CheckResult(name="x", method=Method.SYMBOLIC, status=Status.MISPRINT, scope="s", evidence="e")
    with pytest.raises(AssertionError, match="scope"):
        CheckResult(name="x", method=Method.SYMBOLIC, status=Status.HOLDS, scope="", evidence="e")


def test_status_values_are_the_report_vocabulary() -> None:
    assert [s.value for s in ORDER] == ["undetermined", "holds", "gap", "misprint", "fails"]
    assert {m.value for m in Method} == {"symbolic", "numeric", "property", "certified"}


def test_combine_keeps_every_correction_of_the_deciding_checks() -> None:
    """stmt:res-integral is misprinted in its integral and in its bound: the claim's corrected statement
    carries both; a correction of a check that did not decide (here the holding one) is left out."""
    a = CheckResult(name="a", method=Method.SYMBOLIC, status=Status.MISPRINT, scope="s", evidence="e1", corrected="x = 1")
    b = CheckResult(name="b", method=Method.SYMBOLIC, status=Status.MISPRINT, scope="s", evidence="e2", corrected="y = 2")
    c = CheckResult(name="c", method=Method.SYMBOLIC, status=Status.HOLDS, scope="s", evidence="e3", corrected="z = 3")
    assert combine((a, b, c)).corrected == r"x = 1;\qquad y = 2"
    assert combine((a, a, c)).corrected == "x = 1"
    sentence = CheckResult(name="d", method=Method.SYMBOLIC, status=Status.MISPRINT, scope="s", evidence="e",
                           corrected="valid for $x > 0$")
    assert combine((sentence, b)).corrected == "valid for $x > 0$"


@pytest.mark.parametrize(("method", "expected"), [(Method.SYMBOLIC, Strength.FINITE), (Method.CERTIFIED, Strength.INSTANCE),
                                                  (Method.NUMERIC, Strength.EVIDENCE), (Method.PROPERTY, Strength.EVIDENCE)])
def test_a_strength_not_declared_comes_from_the_method_not_the_scope_text(method, expected) -> None:
    """'general n' in a scope proves nothing: a check that argues for every n declares Strength.PROOF."""
    for scope in ("general n", "n = 2..12", "one law"):
        r = CheckResult(name="c", method=method, status=Status.HOLDS, scope=scope, evidence="e")
        assert r.strength is expected, (method, scope, r.strength)
