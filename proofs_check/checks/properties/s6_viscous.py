"""Property checks of Section 6 (sec:viscous): incompetence under constant viscous friction.

Paper: prop:incomp.
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import strategies as st

from proofs_check import strategies as strat
from proofs_check.checks.properties.runner import (
    PropertyFailure,
    describe_model,
    property_verdict,
    run_configured,
)
from proofs_check.config import RunConfig
from proofs_check.model import CrawlerModel
from proofs_check.results import Verdict


@st.composite
def _constant_viscous_models(draw) -> CrawlerModel:
    """A crawler with constant viscous friction mu_i v, mu_i in {0.1, ..., 4} (prop:incomp's setting)."""
    from proofs_check.friction import viscous

    n = draw(st.integers(2, 6))
    period = draw(strat.periods())
    mus = draw(st.lists(st.integers(1, 40), min_size=n, max_size=n))
    return CrawlerModel(name=f"drawn constant viscous n={n}", period=period, masses=draw(strat.masses(n)),
                        stiffness=draw(strat.stiffness_matrices(n)),
                        friction=tuple(viscous(sp.Rational(mu, 10)) for mu in mus),
                        rest_lengths=draw(strat.rest_lengths(n, period)))


def incomp_example(model: CrawlerModel) -> float:
    """One example of :func:`check_prop_incomp`: the relative geometric phase, or the failure."""
    from proofs_check.dynamics.gait import gait
    from proofs_check.dynamics.periodic import solve_linear

    orbit = solve_linear(model)
    g = gait(model, orbit)
    scale = float(np.max(np.abs(orbit.state0))) * model.T + 1e-300
    rel = abs(g.geometric_phase) / scale
    if rel > 1e-8:
        raise PropertyFailure(f"geometric phase {g.geometric_phase:.3g} is not 0 (relative {rel:.2g}) on {model.name}",
                              {"model": describe_model(model), "initial_state": [float(x) for x in orbit.state0],
                               "geometric_phase": g.geometric_phase, "relative_phase": rel})
    return rel


def check_prop_incomp(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """prop:incomp on drawn constant-viscous models: the cycle's geometric phase vanishes.

    ``models`` replaces the drawn models (a test passes ex:linear, time-dependent and competent).

    Paper: prop:incomp.
    """
    strategy = _constant_viscous_models() if models is None else st.sampled_from(models)
    run = run_configured(strategy, incomp_example, cfg, default=10, thorough=300)
    drawn = ("drawn constant viscous models, n = 2..6" if models is None
             else "given models " + ", ".join(m.name for m in models))
    return property_verdict(run, scope=drawn,
                    holds="geometric phase of the limit cycle vanishes on every model: largest |g*|/(T |eta*|) = {worst:.2e}",
                    tolerance="|g*| <= 1e-8 T |eta*|_inf: the cycle and its reconstruction are computed at rtol 1e-12",
                    what="prop:incomp")
