"""The claims registry's building blocks: a claim of the paper, a check of it, running them.

The registry says *what* is checked (claims/<section>.py, in the paper's order); the concept modules
(symbolic, simulate, periodic, floquet, ...) say *how*. A check is a function ``cfg -> Verdict``;
the runner names it and stamps its method, so a verdict always comes from a computation that ran.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from proofs_check.results import CheckResult, ClaimResult, Kind, Method, Status, combine

#: default seed of every randomised check (recorded in reports)
DEFAULT_SEED = 20261213


@dataclass(frozen=True)
class RunConfig:
    """Options every check receives.

    ``n_max`` bounds the concrete-n loops of symbolic checks (the general-n argument is separate);
    ``thorough`` raises the budgets of property checks; ``seed`` seeds every random draw.
    """

    seed: int = DEFAULT_SEED
    thorough: bool = False
    n_max: int = 12
    examples: int = 0  # property-check examples; 0 means the check's own default

    def budget(self, default: int, thorough: int) -> int:
        """The number of drawn examples for a property check."""
        if self.examples:
            return self.examples
        return thorough if self.thorough else default


@dataclass(frozen=True)
class Verdict:
    """What a check function returns; the runner adds its name and method.

    Fields as in :class:`proofs_check.results.CheckResult`: ``scope`` ("general n", "n = 2..12",
    "400 drawn models"), ``evidence`` (one line), ``tolerance`` (value and why it suffices),
    ``printed``/``corrected`` (``sympy.latex`` of the expressions checked), ``consequences`` (which
    later claims use it and whether they survive), ``details`` (JSON numbers).
    """

    status: Status
    scope: str
    evidence: str
    tolerance: str = ""
    printed: str = ""
    corrected: str = ""
    consequences: str = ""
    details: dict[str, Any] = field(default_factory=dict)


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
        fields = {f.name: getattr(v, f.name) for f in dataclasses.fields(v)}  # Verdict is CheckResult less name, method
        result = CheckResult(name=self.name, method=self.method, **fields)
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
