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
