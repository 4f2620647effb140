"""Property checks of Section 4 (sec:massera): contraction of E over drawn models.

Paper: th:contrazione.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from proofs_check import strategies as strat
from proofs_check.checks.properties.runner import (
    PROPERTY_RTOL,
    SAMPLES,
    PropertyFailure,
    describe_model,
    drawn_states,
    property_verdict,
    run_configured,
    with_models,
)
from proofs_check.config import PROPERTY_E_INCREASE_RTOL as E_INCREASE_RTOL
from proofs_check.config import RunConfig
from proofs_check.dynamics.lyapunov import contraction_energy
from proofs_check.dynamics.simulate import simulate
from proofs_check.model import CrawlerModel
from proofs_check.results import Verdict


# ----------------------------------------------------------------------------- th:contrazione
def contraction_margin(model: CrawlerModel, ya0: np.ndarray, yb0: np.ndarray, periods: int) -> tuple[float, float]:
    """The largest relative increase of E between samples, and E(end)/E(0), for two solutions."""
    ts = np.linspace(0.0, periods * model.T, periods * SAMPLES + 1)
    a = simulate(model, ya0, (0.0, ts[-1]), t_eval=ts, rtol=PROPERTY_RTOL, atol=PROPERTY_RTOL)
    b = simulate(model, yb0, (0.0, ts[-1]), t_eval=ts, rtol=PROPERTY_RTOL, atol=PROPERTY_RTOL)
    E = contraction_energy(model, a.y, b.y)
    assert E[0] > 0, "the two starts must differ"
    return float(np.max(np.diff(E)) / E[0]), float(E[-1] / E[0])


#: periods over which check_prop_contraction follows each pair of solutions
CONTRACTION_PERIODS = 4
#: the least relative decrease of E over those periods that counts as contraction: th:contrazione's
#: conclusion is z - zeta -> 0 and v - w -> 0, so E must fall, not only not rise. Its numerical error
#: is ~1e-9 relative, and the drawn (A4) models lose far more than 1e-6 of E in 4 periods; a
#: frictionless chain (E conserved) stays within 1e-9 of its start
CONTRACTION_MIN_DECREASE = 1e-6


def contraction_example(drawn: tuple[CrawlerModel, np.ndarray, np.ndarray]) -> tuple[float, float]:
    """One example of :func:`check_prop_contraction`: (largest relative increase of E, E(end)/E(0)),
    or the failure."""
    model, sa, diff = drawn
    d = 2 * model.n - 1
    step = diff[:d].copy()
    step[0] += 0.5 if step[0] >= 0 else -0.5  # the two starts differ: |step[0]| >= 0.5
    sb = sa[:d] + step
    increase, ratio = contraction_margin(model, sa[:d], sb, CONTRACTION_PERIODS)
    if increase > E_INCREASE_RTOL:
        raise PropertyFailure(f"E increased by {increase:.3g} E(0) on {model.name}",
                              {"model": describe_model(model), "initial_state": sa[:d].tolist(), "start_b": sb.tolist(),
                               "relative_increase": increase})
    if ratio > 1 - CONTRACTION_MIN_DECREASE:
        raise PropertyFailure(f"E did not decrease on {model.name}: E({CONTRACTION_PERIODS}T)/E(0) = {ratio:.12g}, so "
                              "the two solutions do not converge (z - zeta, v - w do not tend to 0)",
                              {"model": describe_model(model), "initial_state": sa[:d].tolist(), "start_b": sb.tolist(),
                               "ratio": ratio})
    return increase, ratio


def check_prop_contraction(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:contrazione: along pairs of solutions of drawn (A1)-(A5) models, E is non-increasing and falls
    (by at least CONTRACTION_MIN_DECREASE of E(0) over CONTRACTION_PERIODS periods): the theorem's
    conclusion, z - zeta -> 0 and v - w -> 0, seen on a finite horizon.

    ``models`` replaces the drawn models (a test passes a law violating (A4), F = -v/2 + v^3).

    Paper: th:contrazione, eq:dotEb.
    """
    strategy = (st.tuples(strat.crawler_models(max_n=5 if cfg.thorough else 4), drawn_states(2.0), drawn_states(2.0))
                if models is None else with_models(models, drawn_states(2.0), drawn_states(2.0)))
    run = run_configured(strategy, contraction_example, cfg, default=8, thorough=200)
    ratios = run.notes
    drawn = ("drawn (A1)-(A5) models, n = 2..4" if models is None
             else "given models " + ", ".join(m.name for m in models))
    verdict = property_verdict(run, scope=f"{drawn}, 2 solutions each, {CONTRACTION_PERIODS} periods",
                       holds="E non-increasing and falling along every pair; largest change between samples "
                             "{worst:.2e} E(0) (negative: a decrease); median E(4T)/E(0) = " + f"{np.median(ratios) if ratios else float('nan'):.3g}",
                       tolerance=f"relative increase <= {E_INCREASE_RTOL:g} between samples and a decrease >= "
                                 f"{CONTRACTION_MIN_DECREASE:g} E(0) over {CONTRACTION_PERIODS} periods (integrator rtol "
                                 f"{PROPERTY_RTOL:g}; E's numerical error is ~1e-9 relative)",
                       what="th:contrazione")
    return verdict
