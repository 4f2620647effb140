"""Judging a statement: one decision procedure, run on the judged text, then on the paper's correction.

A check that judges formulas of the paper computes the truth with its own method and hands
:func:`judge` a *decision procedure* ``decide(values) -> Decision``. The statement's judged parts
(the paper's, a revision's, a test's mutant) go through it; the verdict is then

- ``holds`` when the judged statement is true (with the decision's strength and scope),
- ``misprint`` when it is the paper's printed text, false, and the paper's recorded correction is true,
- ``fails`` when it is false otherwise (the counterexample in ``details``; strength ``proof`` when the
  counterexample is exact or certified: one n where the statement fails refutes it for certain),
- ``undetermined`` when the procedure cannot decide (never ``fails``).

So a corrected statement gets ``holds`` and a false variant does not, from the same computation.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from proofs_check.paper.statement import Judged
from proofs_check.results import Status, Strength, Verdict


@dataclass(frozen=True)
class Decision:
    """What a decision procedure found for one set of part values.

    ``holds``: True, False, or None (could not decide); ``evidence``: one line on what was computed;
    ``counterexample``: where a false statement fails (JSON values); ``strength`` and ``scope`` of a
    decided answer.
    """

    holds: bool | None
    evidence: str
    scope: str
    strength: Strength
    counterexample: Mapping[str, Any] = field(default_factory=dict)


Decide = Callable[[Mapping[str, Any]], Decision]


def judge(statement: Judged, parts: tuple[str, ...], decide: Decide, *, latex: Callable[[Mapping[str, Any]], str],
          tolerance: str = "", consequences: str = "", details: Mapping[str, Any] | None = None) -> Verdict:
    """The verdict on ``parts`` of ``statement`` (see the module docstring).

    ``latex(values)`` typesets the statement for the given part values (from ``sympy.latex``);
    ``consequences`` is reported with a misprint (what the correction changes downstream).
    """
    values = {p: statement.value(p) for p in parts}
    d = decide(values)
    base = dict(details or {})
    if d.holds is None:
        return Verdict(Status.UNDETERMINED, d.scope, f"could not decide: {d.evidence}", tolerance=tolerance,
                       printed=latex(values), details=base, strength=d.strength)
    if d.holds:
        return Verdict(Status.HOLDS, d.scope, d.evidence, tolerance=tolerance, printed=latex(values),
                       details=base, strength=d.strength)
    failure = {**base, "counterexample": dict(d.counterexample), "judged": {p: statement.text(p) for p in parts}}
    printed_text = all(statement.is_printed(p) for p in parts)
    corrections = {p: statement.corrected(p) for p in parts}
    if printed_text and any(c is not None for c in corrections.values()):
        fixed = {p: (corrections[p] if corrections[p] is not None else values[p]) for p in parts}
        dc = decide(fixed)
        if dc.holds:
            return Verdict(Status.MISPRINT, d.scope, f"as printed: {d.evidence}; corrected: {dc.evidence}",
                           tolerance=tolerance, printed=latex(values), corrected=latex(fixed),
                           consequences=consequences, details=failure, strength=misprint_strength(d, dc))
        failure["correction"] = "the recorded correction could not be verified: " + dc.evidence
    return Verdict(Status.FAILS, d.scope, d.evidence, tolerance=tolerance, printed=latex(values), details=failure,
                   strength=refutation_strength(d))


#: the strengths of a refutation by an exact or certified counterexample: the printed form is false for
#: certain, whatever range of n the check covers (one n where it fails is enough)
CERTAIN_REFUTATION = (Strength.PROOF, Strength.FINITE, Strength.INSTANCE)


def refutation_strength(printed: Decision) -> Strength:
    """The strength of ``fails``: a statement refuted by an exact or certified counterexample is false for
    certain (``proof``; the scope says where the counterexample lies, e.g. "n = 13 (exact test)"); a
    refutation that is only evidence keeps its strength."""
    return Strength.PROOF if printed.strength in CERTAIN_REFUTATION else printed.strength


def misprint_strength(printed: Decision, corrected: Decision) -> Strength:
    """A misprint's strength: that of the corrected side when the printed form is refuted by an exact
    or certified counterexample (false for certain), else the weaker of the two (a refutation that is
    only evidence weakens the finding)."""
    if printed.strength in CERTAIN_REFUTATION:
        return corrected.strength
    return min_strength(printed, corrected)


def min_strength(*decisions: Decision) -> Strength:
    """The weaker of the decisions' strengths (a misprint is as strong as its weaker half)."""
    order = list(Strength)
    return max((d.strength for d in decisions), key=order.index)
