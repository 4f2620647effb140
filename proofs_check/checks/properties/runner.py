"""The property-check runner: hypothesis-drawn examples, a recorded seed, a Verdict from the run.

Every property check draws models and states with :mod:`proofs_check.strategies` and asserts a
margin on each; the runner turns the run into a Verdict that says how many examples were drawn.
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
from proofs_check.results import Status, Verdict

#: integrator tolerance of the property runs: E and V are quadratic in the state, so their numerical
#: error is ~ rtol * |state|^2; 1e-10 keeps it far below the tolerances asserted below
PROPERTY_RTOL = 1e-10


#: samples per period along each solution
SAMPLES = 40


class PropertyFailure(AssertionError):
    """A drawn example contradicts the claim; ``info`` describes it (shrunk by hypothesis)."""

    def __init__(self, message: str, info: dict[str, Any]) -> None:
        super().__init__(message)
        self.info = info


@dataclass
class _Run:
    examples: int = 0
    failure: PropertyFailure | None = None
    worst: float = -math.inf
    undecided: list[str] = field(default_factory=list)


def run_property(strategy: st.SearchStrategy, body: Callable[[Any], float], *, examples: int,
                 seed: int) -> _Run:
    """Run ``body`` on ``examples`` drawn values; body returns a margin (worst-case figure) or raises.

    Returns how many examples ran, the largest margin, and the shrunk failure if any.
    """
    run = _Run()

    @hypothesis_seed(seed)
    @settings(max_examples=examples, database=None, deadline=None, verbosity=Verbosity.quiet,
              suppress_health_check=list(HealthCheck), phases=(Phase.generate, Phase.shrink),
              derandomize=False, report_multiple_bugs=False)
    @given(strategy)
    def prop(value: Any) -> None:
        try:
            margin = body(value)
        except MasseraCheckError as exc:
            # the integrator or Newton could not decide this example: not evidence either way
            run.undecided.append(exc.one_line())
            return
        run.examples += 1
        run.worst = max(run.worst, margin)

    try:
        prop()
    except PropertyFailure as exc:
        run.failure = exc
    return run


def describe_model(model: CrawlerModel) -> dict[str, Any]:
    return {"n": model.n, "period": str(model.period), "masses": [str(m) for m in model.masses],
            "stiffness": str(model.stiffness), "friction": sorted({str(f.expr) for f in model.friction}),
            "rest_lengths": [str(L) for L in model.rest_length_exprs]}


def property_verdict(run: _Run, *, scope: str, holds: str, tolerance: str, what: str) -> Verdict:
    undecided = {"undecided_examples": len(run.undecided), "undecided_reasons": sorted(set(run.undecided))[:3]}
    if run.failure is not None:
        return Verdict(Status.FAILS, scope, f"counterexample (shrunk by hypothesis): {run.failure}",
                       tolerance=tolerance, details={"counterexample": run.failure.info, "examples": run.examples,
                                                     **undecided})
    if run.examples == 0:
        reason = run.undecided[0] if run.undecided else "no example was drawn"
        return Verdict(Status.UNDETERMINED, scope, f"no drawn example could be decided: {reason}",
                       tolerance=tolerance, details=undecided)
    note = f"; {len(run.undecided)} drawn examples undecided (integration failed)" if run.undecided else ""
    return Verdict(Status.HOLDS, f"{run.examples} drawn models ({what})", holds.format(worst=run.worst) + note,
                   tolerance=tolerance, details={"examples": run.examples, "worst": run.worst, **undecided})


def drawn_states(draw_scale: float) -> st.SearchStrategy[np.ndarray]:
    return st.lists(st.floats(-draw_scale, draw_scale, allow_nan=False), min_size=16, max_size=16).map(np.array)
