"""Property checks of Section 2 and the appendix: the energy identity behind global existence.

Paper: th:glob_existence.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from proofs_check import strategies as strat
from proofs_check.checks.properties.runner import (
    PROPERTY_RTOL,
    PropertyFailure,
    describe_model,
    drawn_states,
    property_verdict,
    run_configured,
    with_models,
)
from proofs_check.config import RunConfig
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.results import Verdict


# ----------------------------------------------------------------------------- th:glob_existence
def energy_identity_defect(model: CrawlerModel, y0: np.ndarray, t_end: float, *, load_sign: float = 1.0) -> float:
    """The defect of the appendix's energy identity along a solution of eqcrawl, relative to its size.

    1/2|x'|_M^2 + 1/2<Ax, x> + int <F, x'> = C_0 + int <l, x'>, with both integrals carried as extra
    ODE components so that they are integrated to the solver's tolerance. ``load_sign = -1`` tests
    the identity with the sign of int <l, x'> flipped (an altered statement, for tests).
    """
    n = model.n

    def rhs(t: float, Y: np.ndarray) -> np.ndarray:
        y = Y[: 2 * n]
        v = y[n:]
        return np.concatenate([model.full_rhs(t, y), [model.F(t, v) @ v, model.ell(t) @ v]])

    from proofs_check.dynamics.simulate import integrate
    Y0 = np.concatenate([y0, [0.0, 0.0]])
    res = integrate(rhs, Y0, (0.0, t_end), what=f"energy identity of {model.name}", rtol=PROPERTY_RTOL,
                    atol=PROPERTY_RTOL)

    def energy(y: np.ndarray) -> float:
        x, v = y[:n], y[n:]
        return 0.5 * float(model.m @ v**2) + 0.5 * float(apply_P(x) @ model.apply_Ash(apply_P(x)))

    Y = res.y[:, -1]
    lhs = energy(Y[: 2 * n]) + Y[2 * n]
    rhs_val = energy(y0) + load_sign * Y[2 * n + 1]
    return abs(lhs - rhs_val) / (1 + abs(lhs) + abs(rhs_val))


def energy_example(drawn: tuple[CrawlerModel, np.ndarray]) -> float:
    """One example of :func:`check_prop_energy`: the relative defect over 3 periods, or the failure."""
    model, s = drawn
    y0 = s[: 2 * model.n]
    defect = energy_identity_defect(model, y0, 3 * model.T)
    if defect > 1e-7:
        raise PropertyFailure(f"energy identity defect {defect:.3g} on {model.name}",
                              {"model": describe_model(model), "initial_state": y0.tolist(), "t_end": 3 * model.T,
                               "relative_defect": defect})
    return defect


def check_prop_energy(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """The energy identity of th:glob_existence's proof along solutions of drawn models.

    ``models`` replaces the drawn models (a test passes the blow-up law F = -v^3, on which most solutions
    do not live 3 periods: those examples are undecided, and so is the check).

    Paper: th:glob_existence (Appendix A).
    """
    strategy = (st.tuples(strat.crawler_models(max_n=4), drawn_states(2.0)) if models is None
                else with_models(models, drawn_states(2.0)))
    run = run_configured(strategy, energy_example, cfg, default=8, thorough=200)
    drawn = ("drawn (A1)-(A5) models, n = 2..4" if models is None
             else "given models " + ", ".join(m.name for m in models))
    return property_verdict(run, scope=f"{drawn}, 3 periods",
                    holds="the energy identity holds along every solution: largest relative defect {worst:.2e}",
                    tolerance="relative defect <= 1e-7 (integrals carried in the ODE at rtol 1e-10)",
                    what="th:glob_existence")
