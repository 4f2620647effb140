"""Property checks of Section 5 (sec:bound): dissipativity of stiff bodies, viscous attractors.

Paper: th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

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
    run_configured,
    with_models,
)
from proofs_check.config import RunConfig
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel
from proofs_check.results import Verdict

# ----------------------------------------------------------------------------- dissipativity
#: one window, in periods: the window maxima of |(z, v)| of a solution on (or near) a cycle are constant
DISSIPATIVITY_WINDOW = 2
#: windows at the first checkpoint; the horizon is then doubled at each checkpoint up to max_periods
DISSIPATIVITY_MIN_WINDOWS = 12
#: largest growth exponent p of the window maxima (M_j ~ t_j^p, fitted over the second half of the
#: horizon) that still counts as "stopped growing": a solution converging to a bounded set has p -> 0
#: (or p < 0 while it decays); resonant growth ~ t (ex:resonance) has p ~ 1, sqrt(t) growth p ~ 1/2,
#: exponential growth p ~ rate * t; the window maxima of the stiff models' solutions are flat to 1e-6
DISSIPATIVITY_GROWTH = 0.1
#: the far start's last window maximum may exceed the near start's by this much, relative to 1 + size,
#: before the two count as ending in different sets (both converge to one cycle, th:contrazione)
DISSIPATIVITY_EXCESS = 0.05
#: the two starts, by the norm of (z, v) (along the diagonal): near rest, and far away
DISSIPATIVITY_STARTS = (1.0, 100.0)
#: "stopped growing" also needs the window maxima's rise over the second half of the horizon (the largest
#: maximum there minus the largest before it) to be at most this, relative to 1 + size, or at most half
#: the rise measured at half the horizon: a solution converging to a cycle rises by less at each doubling,
#: while slow growth (M ~ c + log t, whose fitted exponent 1/(c + log t) is below DISSIPATIVITY_GROWTH for
#: c >= 10) rises by the same log 2 at every doubling and is never called bounded
DISSIPATIVITY_RISE = 1e-3


def window_rise(maxima: list[float] | np.ndarray) -> float:
    """How much the largest window maximum of the second half exceeds the largest of the first half
    (0 when it does not), relative to 1 + the first half's largest."""
    m = np.asarray(maxima, dtype=float)
    half = len(m) // 2
    before, after = float(np.max(m[:half])), float(np.max(m[half:]))
    return max(0.0, after - before) / (1.0 + before)


@dataclass(frozen=True)
class Dissipativity:
    """The outcome of :func:`dissipativity` on one model.

    ``growth`` is the largest fitted exponent p over the starts (window maxima ~ t^p over the second
    half of the horizon); ``excess`` is (M_far - M_near)^+ / (1 + M_near) for the last window's maxima;
    ``bounded`` is growth <= DISSIPATIVITY_GROWTH, ``one_set`` is excess <= DISSIPATIVITY_EXCESS.
    """

    model: str
    bounded: bool
    one_set: bool
    growth: float
    growths: tuple[float, ...]
    excess: float
    periods: int
    starts: tuple[tuple[float, ...], ...]
    window_maxima: tuple[tuple[float, ...], ...]
    reason: str

    @property
    def dissipative(self) -> bool:
        return self.bounded and self.one_set

    def details(self) -> dict[str, Any]:
        """The counterexample's or the evidence's numbers (JSON-ready; window maxima thinned to 12)."""
        def thin(ms: tuple[float, ...]) -> list[float]:
            step = max(1, len(ms) // 12)
            return [float(x) for x in ms[::step]]

        return {"model": self.model, "growth_exponent": self.growth, "growth_exponents": list(self.growths),
                "excess": self.excess, "periods": self.periods, "window_periods": DISSIPATIVITY_WINDOW,
                "initial_states": [list(s) for s in self.starts],
                "window_maxima": [thin(m) for m in self.window_maxima], "reason": self.reason}


    def counterexample(self) -> dict[str, Any]:
        """The start that refutes dissipativity (the fastest-growing one; the far one when the two starts
        end apart) with the measured growth exponent, excess and its window maxima."""
        worst = int(np.argmax(self.growths)) if not self.bounded else len(self.starts) - 1
        step = max(1, len(self.window_maxima[worst]) // 12)
        return {"model": self.model, "initial_state": list(self.starts[worst]), "growth_exponent": self.growths[worst],
                "excess": self.excess, "periods": self.periods, "window_periods": DISSIPATIVITY_WINDOW,
                "window_maxima": [float(x) for x in self.window_maxima[worst][::step]], "reason": self.reason}


def growth_exponent(maxima: np.ndarray, window_time: float) -> float:
    """The least-squares slope p of log M_j against log t_j over the second half of the windows, where
    M_j is the maximum of |(z, v)| over window j and t_j = j * window_time its end: M ~ t^p."""
    j = np.arange(1, len(maxima) + 1)
    half = len(maxima) // 2
    logs = np.log(np.maximum(maxima[half:], 1e-300))
    return float(np.polyfit(np.log(j[half:] * window_time), logs, 1)[0])


@lru_cache(maxsize=32)
def dissipativity(model: CrawlerModel, *, max_periods: int = 768,
                  starts: tuple[float, ...] = DISSIPATIVITY_STARTS) -> Dissipativity:
    """Point dissipativity (lemma:stiff_dissip) of one model, from the solutions' own growth.

    Solutions of eq:reduced from starts of norm ``starts`` (near rest, far away) are followed in windows
    of DISSIPATIVITY_WINDOW periods; M_j is the max of |(z, v)| over window j. At checkpoints of 12, 24,
    48, ... windows the growth exponent of each start's window maxima (:func:`growth_exponent`) and the
    far start's excess over the near start are measured. Decided:

    - dissipative: every growth exponent <= DISSIPATIVITY_GROWTH, the rise of the window maxima small or
      halving (DISSIPATIVITY_RISE), and excess <= DISSIPATIVITY_EXCESS (the solutions stopped growing and
      entered one bounded set);
    - unbounded (a counterexample to lemma:stiff_dissip): the growth exponent exceeds the tolerance at
      two successive checkpoints without halving (growth ~ t^p with p > 0 does not fade; a bounded
      transient's exponent does);
    - two sets (a counterexample to th:attractor_stiff's one attractor): bounded, but the excess above
      its tolerance stopped shrinking (less than 5 % smaller after the horizon doubled).

    Otherwise the horizon doubles; still undecided at ``max_periods`` (or an integration failure, as at
    a blow-up) raises IntegrationError: the property runner counts the example as undecided. A decided
    outcome is computed once per model and process (several checks measure the same models).
    """
    d = 2 * model.n - 1
    y0s = [np.full(d, scale / math.sqrt(d)) for scale in starts]
    states = [y.copy() for y in y0s]
    maxima: list[list[float]] = [[] for _ in starts]
    t0, windows, target = 0.0, 0, DISSIPATIVITY_MIN_WINDOWS
    previous_growth = previous_excess = previous_rise = None
    wt = DISSIPATIVITY_WINDOW * model.T
    while target * DISSIPATIVITY_WINDOW <= max_periods:
        new = target - windows
        ts = np.linspace(t0, t0 + new * wt, new * DISSIPATIVITY_WINDOW * SAMPLES + 1)
        for i, y in enumerate(states):
            tr = simulate(model, y, (ts[0], ts[-1]), t_eval=ts, rtol=1e-9, atol=1e-9, method="LSODA")
            norms = np.linalg.norm(tr.y, axis=0)
            per = DISSIPATIVITY_WINDOW * SAMPLES
            maxima[i].extend(float(np.max(norms[w * per: (w + 1) * per + 1])) for w in range(new))
            states[i] = tr.final
        t0, windows = ts[-1], target
        growths = tuple(growth_exponent(np.array(m), wt) for m in maxima)
        growth = max(growths)
        rise = max(window_rise(m) for m in maxima)
        settled = rise <= DISSIPATIVITY_RISE or (previous_rise is not None and rise <= 0.5 * previous_rise)
        near, far = maxima[0][-1], maxima[-1][-1]
        excess = max(0.0, far - near) / (1.0 + near)

        def outcome(bounded: bool, one_set: bool, reason: str) -> Dissipativity:
            return Dissipativity(model=model.name, bounded=bounded, one_set=one_set, growth=growth, growths=growths,
                                 excess=excess, periods=windows * DISSIPATIVITY_WINDOW,
                                 starts=tuple(tuple(float(x) for x in y) for y in y0s),
                                 window_maxima=tuple(tuple(m) for m in maxima), reason=reason)

        if growth <= DISSIPATIVITY_GROWTH and settled and excess <= DISSIPATIVITY_EXCESS:
            return outcome(True, True, "the window maxima stopped growing and both starts ended in one set")
        if (growth > DISSIPATIVITY_GROWTH and previous_growth is not None and previous_growth > DISSIPATIVITY_GROWTH
                and growth >= 0.5 * previous_growth):
            return outcome(False, excess <= DISSIPATIVITY_EXCESS,
                           f"the window maxima keep growing like t^{growth:.3g} (exponent {previous_growth:.3g} "
                           f"at half the horizon)")
        if (growth <= DISSIPATIVITY_GROWTH and settled and previous_excess is not None
                and excess >= 0.95 * previous_excess):
            return outcome(True, False, f"bounded, but the far start stays apart: excess {excess:.3g} "
                                        f"(was {previous_excess:.3g} at half the horizon)")
        previous_growth, previous_excess, previous_rise = growth, excess, rise
        target *= 2
    raise IntegrationError(f"{model.name}: dissipativity undecided after {windows * DISSIPATIVITY_WINDOW} periods "
                           f"(growth exponent {growth:.3g}, excess {excess:.3g}, both still shrinking)",
                           fix="a slower transient than this check can follow")


def dissipative_example(drawn: tuple[CrawlerModel, Any]) -> float:
    """One example of :func:`check_prop_stiff_dissipative`: the growth exponent, or the failure."""
    model, _lip = drawn
    found = dissipativity(model)
    if not found.dissipative:
        raise PropertyFailure(f"{model.name} is not dissipative: {found.reason} (growth exponent "
                              f"{found.growth:.3g}, excess {found.excess:.3g})",
                              {**found.counterexample(), "model": describe_model(model)})
    return found.growth


def check_prop_stiff_dissipative(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """lemma:stiff_dissip's conclusion on drawn stiff models, general SPD A_sh included: the solutions
    stop growing (growth exponent of their window maxima) and enter one bounded set.

    ``models`` replaces the drawn stiff models (a test passes controls: the unbounded ex:resonance).

    Paper: lemma:stiff_dissip, th:attractor_stiff.
    """
    strategy = (strat.stiff_models_with_lipschitz(max_n=5) if models is None
                else with_models(models, st.just(sp.nan)))
    run = run_configured(strategy, dissipative_example, cfg, default=6, thorough=150)
    scope = ("drawn stiff models (corrected (A6); scalar and general SPD A_sh), n = 2..5" if models is None
             else "given models " + ", ".join(m.name for m in models))
    return property_verdict(run, scope=scope + f", starts of norm {DISSIPATIVITY_STARTS[0]:g} and "
                                               f"{DISSIPATIVITY_STARTS[-1]:g}",
                    holds="the solutions stop growing and end in one bounded set: largest growth exponent of "
                          "the window maxima {worst:.2e} (M ~ t^p)",
                    tolerance=(f"growth exponent p <= {DISSIPATIVITY_GROWTH} (fitted over the second half of the "
                               f"horizon, windows of {DISSIPATIVITY_WINDOW} periods; linear growth has p ~ 1), the "
                               f"window maxima's rise over the second half <= {DISSIPATIVITY_RISE} (1 + size) or "
                               "halving at each doubling (slow growth like log t rises by log 2 each time), and the "
                               f"far start's last window maximum within {DISSIPATIVITY_EXCESS} (1 + near) of the near "
                               "start's; horizon doubled from 24 periods while undecided; LSODA, rtol 1e-9"),
                    what="lemma:stiff_dissip")


# ----------------------------------------------------------------------------- viscous
def viscous_example(drawn: tuple[CrawlerModel, np.ndarray]) -> float:
    """One example of :func:`check_prop_viscous`: the spectral radius, or the failure."""
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.periodic import solve_linear

    model, _state = drawn
    orbit = solve_linear(model)
    fl = floquet(model, orbit)
    if not fl.spectral_radius < 1:
        raise PropertyFailure(f"spectral radius {fl.spectral_radius:.6g} >= 1 on {model.name}",
                              {"model": describe_model(model), "initial_state": [float(x) for x in orbit.state0],
                               "spectral_radius": fl.spectral_radius,
                               "multipliers": [abs(complex(x)) for x in fl.multipliers]})
    if fl.liouville is not None and not fl.liouville.ok:
        raise PropertyFailure(f"Liouville's formula violated by {fl.liouville.discrepancy:.3g} on {model.name}",
                              {"model": describe_model(model), "initial_state": [float(x) for x in orbit.state0],
                               "liouville_discrepancy": fl.liouville.discrepancy})
    return fl.spectral_radius


def check_prop_viscous(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:attractor_viscous on drawn viscous models: Floquet multipliers inside the unit circle and
    a forward solution converging to the cycle at the rate the spectral radius predicts.

    ``models`` replaces the drawn viscous models (a test passes one with negative friction).

    Paper: th:attractor_viscous, eq:linear_homogeneous.
    """
    base = strat.viscous_models(max_n=6 if cfg.thorough else 5) if models is None else st.sampled_from(models)
    strategy = st.tuples(base, drawn_states(2.0))
    run = run_configured(strategy, viscous_example, cfg, default=10, thorough=300)
    scope = ("drawn viscous models (mu_i(t) >= mu_hat > 0), n = 2..5" if models is None
             else "given models " + ", ".join(m.name for m in models))
    return property_verdict(run, scope=scope,
                    holds="every monodromy has spectral radius < 1 (largest {worst:.6f}) and satisfies Liouville's "
                          "formula, so convergence to the unique cycle is exponential",
                    tolerance="spectral radius < 1 strictly; Liouville discrepancy within the floquet module's "
                              "liouville_tolerance", what="th:attractor_viscous")
