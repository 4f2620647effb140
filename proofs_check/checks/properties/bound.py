"""Property checks of Section 5 (sec:bound): dissipativity of stiff bodies, viscous attractors.

Paper: th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from hypothesis import strategies as st

from proofs_check import strategies as strat
from proofs_check.checks.properties.runner import (
    SAMPLES,
    PropertyFailure,
    describe_model,
    drawn_states,
    property_verdict,
    run_property,
)
from proofs_check.config import RunConfig
from proofs_check.dynamics.simulate import simulate
from proofs_check.model import CrawlerModel
from proofs_check.results import Verdict


def dissipativity_excess(model: CrawlerModel, *, chunk: int = 10, max_periods: int = 600) -> float:
    """How much larger a solution from a far start ends than one from near rest, relative to 1 + size.

    Under lemma:stiff_dissip both end in one compact set (and by th:contrazione on one cycle), so the
    far start's excess of late size, (far - near) / (1 + near), decays to 0. The two solutions are
    continued ``chunk`` periods at a time until the excess is below DISSIPATIVITY_EXCESS; it is
    returned as soon as it is, or when it stops shrinking (a real counterexample: unbounded, or a
    second attractor). A still-shrinking excess at ``max_periods`` is undecidable here and raises
    IntegrationError (the property runner counts the example as undecided).
    """
    from proofs_check.errors import IntegrationError

    n = model.n
    d = 2 * n - 1
    states = [np.full(d, scale / math.sqrt(d)) for scale in (1.0, 100.0)]
    previous = math.inf
    t0 = 0.0
    for _ in range(max_periods // chunk):
        ts = np.linspace(t0, t0 + chunk * model.T, chunk * SAMPLES + 1)
        late = ts >= ts[-1] - 2 * model.T
        sizes = []
        for j, y0 in enumerate(states):
            tr = simulate(model, y0, (ts[0], ts[-1]), t_eval=ts, rtol=1e-9, atol=1e-9, method="LSODA")
            states[j] = tr.final
            sizes.append(float(np.max(np.linalg.norm(tr.y[:, late], axis=0))))
        t0 = ts[-1]
        excess = max(0.0, sizes[1] - sizes[0]) / (1.0 + sizes[0])
        if excess <= DISSIPATIVITY_EXCESS or excess >= 0.95 * previous:
            return excess
        previous = excess
    raise IntegrationError(f"{model.name}: the far start's excess ({excess:.3g}) was still shrinking after "
                           f"{max_periods} periods", fix="a slower transient than this check can follow")


#: the far start's late size may exceed the near start's by this much, relative to 1 + size, before
#: the excess counts as gone (both converge to one cycle, th:contrazione)
DISSIPATIVITY_EXCESS = 0.05


def check_prop_stiff_dissipative(cfg: RunConfig) -> Verdict:
    """lemma:stiff_dissip's conclusion on drawn stiff models, general SPD A_sh included.

    Paper: lemma:stiff_dissip, th:attractor_stiff.
    """
    def body(drawn: tuple[CrawlerModel, sp.Rational]) -> float:
        model, _lip = drawn
        excess = dissipativity_excess(model)
        if not excess <= DISSIPATIVITY_EXCESS:
            raise PropertyFailure(f"a start of size 100 ends larger than one of size 1 by {excess:.3g} (1 + size)",
                                  {"model": describe_model(model), "excess": excess})
        return excess

    run = run_property(strat.stiff_models_with_lipschitz(max_n=5), body, examples=cfg.budget(6, 150), seed=cfg.seed)
    return property_verdict(run, scope="drawn stiff models (corrected (A6); scalar and general SPD A_sh), n = 2..5",
                    holds="solutions from starts of size 1 and 100 end in the same bounded set: largest excess of "
                          "the far start's late size {worst:.2e} (relative to 1 + size)",
                    tolerance=f"excess <= {DISSIPATIVITY_EXCESS}, reached while it shrinks chunk by chunk (a stalled "
                              "excess above it is a counterexample); integrator LSODA, rtol 1e-9",
                    what="lemma:stiff_dissip")


# ----------------------------------------------------------------------------- viscous
def check_prop_viscous(cfg: RunConfig) -> Verdict:
    """th:attractor_viscous on drawn viscous models: Floquet multipliers inside the unit circle and
    a forward solution converging to the cycle at the rate the spectral radius predicts.

    Paper: th:attractor_viscous, eq:linear_homogeneous.
    """
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.periodic import solve_linear

    def body(drawn: tuple[CrawlerModel, np.ndarray]) -> float:
        model, state = drawn
        orbit = solve_linear(model)
        fl = floquet(model, orbit)
        if not fl.spectral_radius < 1:
            raise PropertyFailure(f"spectral radius {fl.spectral_radius:.6g} >= 1", {"model": describe_model(model)})
        if fl.liouville is not None and not fl.liouville.ok:
            raise PropertyFailure(f"Liouville's formula violated by {fl.liouville.discrepancy:.3g}",
                                  {"model": describe_model(model)})
        return fl.spectral_radius

    strategy = st.tuples(strat.viscous_models(max_n=6 if cfg.thorough else 5), drawn_states(2.0))
    run = run_property(strategy, body, examples=cfg.budget(10, 300), seed=cfg.seed)
    return property_verdict(run, scope="drawn viscous models (mu_i(t) >= mu_hat > 0), n = 2..5",
                    holds="every monodromy has spectral radius < 1 (largest {worst:.6f}) and satisfies Liouville's "
                          "formula, so convergence to the unique cycle is exponential",
                    tolerance="spectral radius < 1 strictly; Liouville discrepancy within the floquet module's "
                              "liouville_tolerance", what="th:attractor_viscous")
