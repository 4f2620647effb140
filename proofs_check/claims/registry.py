"""The claims registry's building blocks: a claim of the paper, a check of it, running them.

The registry says *what* is checked (claims/<section>.py, in the paper's order); the concept modules
(symbolic, simulate, periodic, floquet, ...) say *how*. A check is a function ``cfg -> Verdict``;
the runner names it and stamps its method, so a verdict always comes from a computation that ran.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from proofs_check.config import RunConfig
from proofs_check.results import (
    CheckResult,
    ClaimResult,
    Kind,
    Method,
    Verdict,
    combine,
)

CheckFn = Callable[[RunConfig], Verdict]


@dataclass(frozen=True)
class Check:
    """A named check of a claim by one method."""

    name: str
    method: Method
    fn: CheckFn

    def run(self, cfg: RunConfig, cache: dict[CheckFn, CheckResult] | None = None) -> CheckResult:
        """Run the check; ``cache`` (one per run) lets claims that share a check run it once."""
        if cache is not None and self.fn in cache:
            return cache[self.fn]
        v = self.fn(cfg)
        assert isinstance(v, Verdict), f"check {self.name} returned {type(v).__name__}, not a Verdict"
        result = CheckResult.stamp(v, name=self.name, method=self.method)
        if cache is not None:
            cache[self.fn] = result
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

    def run(self, cfg: RunConfig, cache: dict[CheckFn, CheckResult] | None = None) -> ClaimResult:
        """Run every check of the claim and combine their verdicts (results.combine)."""
        results = tuple(c.run(cfg, cache) for c in self.checks)
        status, reason, corrected = combine(results)
        return ClaimResult(id=self.id, kind=self.kind, section=self.section, title=self.title,
                           printed=self.printed, checks=results, status=status, reason=reason,
                           corrected=corrected, uses=self.uses)
