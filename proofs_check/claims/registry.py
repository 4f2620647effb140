"""The claims registry's building blocks: a claim of the paper, a check of it, running them.

The registry says *what* is checked (claims/<section>.py, in the paper's order); the concept modules
(symbolic, simulate, periodic, floquet, ...) say *how*. A check is a function ``cfg -> Verdict``;
the runner names it and stamps its method, so a verdict always comes from a computation that ran.
"""

from __future__ import annotations

import dataclasses
import inspect
from collections.abc import Callable
from dataclasses import dataclass

from proofs_check import recheck, witnesses
from proofs_check.config import RunConfig
from proofs_check.paper.findings import place
from proofs_check.paper.statement import Judged, Statement
from proofs_check.results import (
    CheckResult,
    ClaimResult,
    Kind,
    Method,
    Status,
    Strength,
    Verdict,
    combine,
)

CheckFn = Callable[[RunConfig], Verdict]
#: the mark on the evidence of a check that ignores a revision (it judged the printed statement)
PRINTED_ONLY = "about the printed statement, not the revision"


def judges_statement(fn: Callable) -> bool:
    """True when ``fn`` takes the statement it judges (a second parameter named ``statement``)."""
    return "statement" in inspect.signature(fn).parameters


@dataclass(frozen=True)
class Check:
    """A named check of a claim by one method.

    A check is ``fn(cfg) -> Verdict``, or ``fn(cfg, statement) -> Verdict`` when it judges the parts of
    its claim's statement (:class:`proofs_check.paper.Judged`): then it decides from the parts it is
    given, so a corrected statement gets ``holds`` and a false one does not.
    """

    name: str
    method: Method
    fn: CheckFn

    def run(self, cfg: RunConfig, cache: dict | None = None, judged: Judged | None = None) -> CheckResult:
        """Run the check; ``cache`` (one per run) lets claims that share a check run it once."""
        takes = judges_statement(self.fn)
        assert not takes or judged is not None, f"check {self.name} judges a statement; none was given"
        key = (self.fn, (judged.source, tuple(sorted(judged.texts.items()))) if takes else None)
        if cache is not None and key in cache:
            return cache[key]
        with witnesses.recording() as log:
            v = self.fn(cfg, judged) if takes else self.fn(cfg)
        assert isinstance(v, Verdict), f"check {self.name} returned {type(v).__name__}, not a Verdict"
        result = rechecked(CheckResult.stamp(v, name=self.name, method=self.method), log)
        if cache is not None:
            cache[key] = result
        return result


def exact(result: CheckResult) -> bool:
    """Did ``result`` decide by exact steps (a symbolic verdict of strength proof or finite, or a certified
    one), so that its witnesses are kept and checked again?"""
    if result.status is Status.UNDETERMINED:
        return False
    if result.method is Method.SYMBOLIC:
        return result.strength in (Strength.PROOF, Strength.FINITE) or result.status is not Status.HOLDS
    return False


def rechecked(result: CheckResult, log: witnesses.Log) -> CheckResult:
    """``result`` with the witnesses it recorded and the independent re-checker's answer on them. A rejected
    witness makes the check undetermined: the two engines disagree, and neither verdict is taken."""
    if not exact(result):
        if result.method is Method.CERTIFIED and result.strength in (Strength.PROOF, Strength.FINITE) \
                and result.status is not Status.UNDETERMINED:
            return dataclasses.replace(result, recheck="not rechecked: the kind 'enclosure' (its Arb balls and "
                                       "exact root tests) has no re-checker yet")
        return result
    kept = tuple(w.as_json() for w in log.witnesses)
    outcome = recheck.recheck_check({"witnesses": kept, "omitted": log.omitted})
    result = dataclasses.replace(result, witnesses=kept, witnesses_omitted=log.omitted, rechecked=outcome.flag,
                                 recheck=outcome.why)
    if outcome.status == recheck.REJECTED:
        result = dataclasses.replace(result, status=Status.UNDETERMINED,
                                     evidence=f"the independent re-checker rejects this check's argument "
                                              f"({outcome.why}); sympy found: {result.evidence}")
    return result


def symbolic(fn: CheckFn) -> Check:
    """Declare ``fn`` a symbolic check (sympy)."""
    return Check(fn.__name__, Method.SYMBOLIC, fn)


def numeric(fn: CheckFn) -> Check:
    """Declare ``fn`` a numeric check (floating point, with a stated tolerance)."""
    return Check(fn.__name__, Method.NUMERIC, fn)


def prop(fn: CheckFn) -> Check:
    """Declare ``fn`` a property check (hypothesis-drawn models, recorded seed)."""
    return Check(fn.__name__, Method.PROPERTY, fn)


def certified(fn: CheckFn) -> Check:
    """Declare ``fn`` a certified check (ball arithmetic)."""
    return Check(fn.__name__, Method.CERTIFIED, fn)


@dataclass(frozen=True)
class Claim:
    """One claim of the paper: its label, kind, the statement as printed, and its checks.

    ``printed`` quotes the paper's LaTeX (the claim under test); ``uses`` lists the ids of earlier
    claims its proof relies on, so a finding can say what it affects.
    """

    id: str
    kind: Kind
    section: str
    title: str
    printed: str
    checks: tuple[Check, ...] = ()
    uses: tuple[str, ...] = ()
    statement: Statement | None = None

    def judged(self) -> Judged | None:
        """The paper's statement of this claim, as printed (None for a claim built without one)."""
        return Judged(self.statement) if self.statement is not None else None

    def run(self, cfg: RunConfig, cache: dict | None = None, judged: Judged | None = None) -> ClaimResult:
        """Run every check of the claim on ``judged`` (default: the statement as printed) and
        combine their verdicts (results.combine).

        For a revision (``judged.source`` other than "paper"), only the checks that judge the
        statement's parts decide: a check that ignores them still runs, but its evidence is marked as
        about the printed statement and it does not vote, so a revision its judging checks cannot
        decide is undetermined (not the verdict of checks that never saw it)."""
        judged = judged if judged is not None else self.judged()
        results = tuple(c.run(cfg, cache, judged) for c in self.checks)
        voting = results
        if judged is not None and judged.source != "paper":
            judging = {c.name for c in self.checks if judges_statement(c.fn)}
            results = tuple(r if r.name in judging else
                            dataclasses.replace(r, evidence=f"{PRINTED_ONLY}: {r.evidence}") for r in results)
            voting = tuple(r for r in results if r.name in judging)
            if not voting:
                voting = (CheckResult.stamp(Verdict(Status.UNDETERMINED, f"the revision {judged.source}",
                                                    "no check of this claim judges its statement's parts, so the "
                                                    "revision cannot be decided"),
                                            name="revision", method=Method.SYMBOLIC),)
        c = combine(voting)
        line, number = place(self.id) if self.statement is not None else (0, "")
        return ClaimResult(line=line, number=number, id=self.id, kind=self.kind, section=self.section, title=self.title,
                           printed=self.printed, checks=results, status=c.status, reason=c.reason,
                           corrected=c.corrected, uses=self.uses, strength=c.strength, undecided=c.undecided,
                           statement=judged.source if judged is not None else "paper")
