"""What several numeric checks share: the paper's cycles computed once per process, random starts, E.

Paper: th:contrazione (eq:defE), def:relativeperiodic.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from proofs_check.dynamics.periodic import PeriodicOrbit, find_cycle
from proofs_check.model import CrawlerModel

#: agreement of two computed cycles (max norm): shooting converges to <= 1e-10 each, integration
#: noise of the period map is ~1e-12; 1e-8 leaves a factor 100 margin, a second cycle would be O(1) away
SAME_CYCLE_ATOL = 1e-8


#: relative-periodicity defects on computed cycles: cycle error <= 1e-10 propagated over one period
RELPER_ATOL = 1e-9


@lru_cache(maxsize=32)
def paper_cycle(model: CrawlerModel) -> PeriodicOrbit:
    """The model's cycle, computed once per process (several checks use the same examples).

    Started from rest: the models' stored initial states are the figures' far-away starts.
    """
    return find_cycle(model, initial=np.zeros(2 * model.n - 1))


def random_states(rng: np.random.Generator, model: CrawlerModel, count: int, scale: float) -> list[np.ndarray]:
    return [scale * rng.standard_normal(2 * model.n - 1) for _ in range(count)]


def counterexample(model: CrawlerModel | str, initial_state, **measured) -> dict:
    """The ``counterexample`` entry of a failing numeric verdict's details: the model's name, the initial
    state the failing solution started from (or the sampled point), and the measured quantities."""
    name = model if isinstance(model, str) else model.name
    state = None if initial_state is None else [float(x) for x in np.ravel(initial_state)]
    return {"model": name, "initial_state": state, **measured}


def counted(names) -> str:
    """'2 models: a, b' (the start of a numeric check's scope)."""
    names = list(names)
    return f"{len(names)} model{'' if len(names) == 1 else 's'}: {', '.join(names)}"


def without_cycle(model: CrawlerModel, reason: str) -> tuple[bool, dict]:
    """What a failed cycle search on ``model`` means: (True, counterexample) when the solutions are
    unbounded (then there is no cycle to find: a counterexample to the claim of an attractor), (False,
    row) when they stay bounded or that cannot be decided (the search failed, nothing is refuted).

    Measured by the dissipativity check's growth exponent (properties.s5_bound.dissipativity).
    """
    from proofs_check.checks.properties.s5_bound import dissipativity
    from proofs_check.errors import IntegrationError

    row: dict = {"model": model.name, "no_cycle": reason}
    try:
        found = dissipativity(model)
    except IntegrationError as exc:
        return False, {**row, "dissipativity": exc.one_line()}
    if not found.bounded:
        return True, {**found.counterexample(), "no_cycle": reason}
    return False, {**row, "growth_exponent": found.growth, "bounded": True}
