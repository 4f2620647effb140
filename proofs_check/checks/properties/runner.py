"""The property-check runner: hypothesis-drawn examples, a recorded seed, a Verdict from the run.

Every property check draws models and states with :mod:`proofs_check.strategies` and asserts a
margin on each; the runner turns the run into a Verdict that says how many examples were drawn,
how many of them were decided, and why the others were not.

An example is *decided* when its body returned a finite margin or raised :class:`PropertyFailure`;
it is *undecided* when the integrator or Newton failed on it (a :class:`MasseraCheckError`) or its
margin could not be computed (not a finite number). A property holds only if at least
:data:`DECIDED_FRACTION` of its drawn examples were decided: a check that could not look at most of
its examples has not seen them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from hypothesis import HealthCheck, Phase, Verbosity, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st

from proofs_check.errors import MasseraCheckError
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength, Verdict

#: integrator tolerance of the property runs: E and V are quadratic in the state, so their numerical
#: error is ~ rtol * |state|^2; 1e-10 keeps it far below the tolerances asserted below
PROPERTY_RTOL = 1e-10


#: samples per period along each solution
SAMPLES = 40

#: a property check is undetermined unless at least this fraction of its drawn examples was decided
DECIDED_FRACTION = 0.9


class PropertyFailure(AssertionError):
    """A drawn example contradicts the claim; ``info`` describes it (shrunk by hypothesis).

    ``info`` is the counterexample: the model (``describe_model``), the initial state or sampled
    point, and the measured quantity that broke the claim.
    """

    def __init__(self, message: str, info: dict[str, Any]) -> None:
        super().__init__(message)
        self.info = info


@dataclass
class _Run:
    """What a property run saw, counted over the examples drawn before the first failure.

    Hypothesis re-runs the body while it shrinks a failure; those re-runs are not drawn examples
    and are not counted (``shrink_runs`` says how many there were).
    """

    drawn: int = 0
    decided: int = 0
    failure: PropertyFailure | None = None
    worst: float = -math.inf
    undecided: list[str] = field(default_factory=list)
    shrink_runs: int = 0

    @property
    def examples(self) -> int:
        """The decided examples (the figure the evidence rests on)."""
        return self.decided

    @property
    def decided_fraction(self) -> float:
        return self.decided / self.drawn if self.drawn else 0.0

    def counts(self) -> dict[str, Any]:
        return {"drawn": self.drawn, "decided": self.decided, "undecided": len(self.undecided),
                "examples": self.decided, "undecided_examples": len(self.undecided),
                "undecided_reasons": sorted(set(self.undecided))[:3],
                "decided_fraction_required": DECIDED_FRACTION}


def run_property(strategy: st.SearchStrategy, body: Callable[[Any], float], *, examples: int,
                 seed: int) -> _Run:
    """Run ``body`` on ``examples`` drawn values; body returns a margin (worst-case figure) or raises.

    Returns the counts (drawn, decided, undecided with reasons), the largest margin, and the shrunk
    failure if any. A body that raises :class:`MasseraCheckError` or returns a non-finite margin
    leaves its example undecided.
    """
    run = _Run()

    @hypothesis_seed(seed)
    @settings(max_examples=examples, database=None, deadline=None, verbosity=Verbosity.quiet,
              suppress_health_check=list(HealthCheck), phases=(Phase.generate, Phase.shrink),
              derandomize=False, report_multiple_bugs=False)
    @given(strategy)
    def prop(value: Any) -> None:
        counting = run.failure is None  # after the first failure hypothesis is shrinking it
        if counting:
            run.drawn += 1
        else:
            run.shrink_runs += 1
        try:
            margin = body(value)
        except PropertyFailure as exc:
            if counting:
                run.decided += 1
                run.failure = exc  # provisional: replaced by the shrunk one below
            raise
        except MasseraCheckError as exc:
            # the integrator or Newton could not decide this example: not evidence either way
            if counting:
                run.undecided.append(exc.one_line())
            return
        if not (isinstance(margin, (int, float)) and math.isfinite(margin)):
            if counting:
                run.undecided.append(f"the margin could not be computed ({margin!r})")
            return
        if counting:
            run.decided += 1
            run.worst = max(run.worst, float(margin))

    try:
        prop()
    except PropertyFailure as exc:
        run.failure = exc
    return run


def describe_model(model: CrawlerModel) -> dict[str, Any]:
    return {"name": model.name, "n": model.n, "period": str(model.period), "masses": [str(m) for m in model.masses],
            "stiffness": str(model.stiffness), "friction": sorted({str(f.expr) for f in model.friction}),
            "rest_lengths": [str(L) for L in model.rest_length_exprs]}


def property_verdict(run: _Run, *, scope: str, holds: str, tolerance: str, what: str) -> Verdict:
    """The verdict of a property run: fails (with the shrunk counterexample), undetermined (fewer than
    DECIDED_FRACTION of the drawn examples decided), or holds; always ``Strength.EVIDENCE``.

    ``scope`` describes the drawn models; the verdict's scope prefixes it with the counts.
    """
    counts = run.counts()
    tally = f"{run.drawn} drawn, {run.decided} decided, {len(run.undecided)} undecided"
    full_scope = f"{run.drawn} drawn model{'' if run.drawn == 1 else 's'}, {run.decided} decided ({what}; {scope})"
    if run.failure is not None:
        return Verdict(Status.FAILS, full_scope,
                       f"counterexample (shrunk by hypothesis): {run.failure} [{tally}]",
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={"counterexample": run.failure.info, **counts, "shrink_runs": run.shrink_runs})
    reasons = "; ".join(counts["undecided_reasons"]) or "no example was drawn"
    if run.drawn == 0 or run.decided < DECIDED_FRACTION * run.drawn:
        return Verdict(Status.UNDETERMINED, full_scope,
                       f"only {run.decided} of {run.drawn} drawn examples could be decided (at least "
                       f"{DECIDED_FRACTION:.0%} needed): {reasons}",
                       tolerance=tolerance, strength=Strength.EVIDENCE, details={**counts, "worst": run.worst})
    note = f"; {len(run.undecided)} undecided: {reasons}" if run.undecided else ""
    return Verdict(Status.HOLDS, full_scope, holds.format(worst=run.worst) + f" [{tally}]" + note,
                   tolerance=tolerance, strength=Strength.EVIDENCE, details={**counts, "worst": run.worst})


def drawn_states(draw_scale: float) -> st.SearchStrategy[np.ndarray]:
    return st.lists(st.floats(-draw_scale, draw_scale, allow_nan=False), min_size=16, max_size=16).map(np.array)


def with_models(models: tuple[CrawlerModel, ...], *rest: st.SearchStrategy) -> st.SearchStrategy:
    """A strategy drawing one of ``models`` (and, if given, values of ``rest`` beside it, as a tuple):
    the override the property checks' ``models=`` knob builds, for controls outside the hypotheses."""
    pick = st.sampled_from(models)
    return st.tuples(pick, *rest) if rest else pick
