"""The two-block search: does strong monotone friction overcome ex:resonance's internal resonance?

The paper's Example ex:resonance drives the two-block crawler at the natural frequency w = sqrt(2k)
of its shape oscillator eq:res_osc; with bounded friction (hyp:A4 fails) the shape grows without
bound. Section 1 and the remark after the example leave open whether strongly monotone friction
(hyp:A4) always keeps the shape bounded. This module searches the family

    f(v) = mu v + a tanh(v / eps) + c v^3,   mu > 0, a >= 0, eps > 0, c >= 0   (mu_hat >= mu),

on both blocks of ex:resonance's crawler (n = 2, m = 1, A_sh = k, L_1 = A cos(w t)), for the law with
the largest growth of the shape amplitude, and measures growth honestly: the per-period peaks of |z|
are fitted over the last quarter of a horizon long enough for the linear transient exp(-mu t / 2)
to have died (t >= HORIZON_DECAY / mu). A law is a *candidate* for unbounded growth only if its peaks
still grow at the end AND Newton shooting (periodic.find_cycle) finds no cycle; otherwise the shape
saturates and the saturated amplitude is set beside three predictions of the theory:

* the damped resonant oscillator: for a = c = 0 the shape obeys z'' + mu z' + 2k z = 2kA cos(w t)
  (the viscous part -mu z' of eq:res_osc), whose periodic solution has amplitude 2kA / (mu w);
* the harmonic balance of the whole law: on the attractor v_2 = -v_1 = z'/2 (the barycentre velocity
  u obeys u' = -(f(u + s) + f(u - s))/2, monotone in u, so u -> 0), hence z'' + 2 f(z'/2) + 2k z =
  2kA cos(w t); with z = Z sin(w t) the first harmonic balances when
  (1/pi) int_0^{2 pi} 2 f(Z w cos(theta) / 2) cos(theta) d theta = 2kA;
* a rigorous bound for every T-periodic solution (not only of this family): multiply the shape
  equation z'' + 2k z = -(f(v_2) - f(v_1)) + 2kA cos(w t) by z' = v_2 - v_1 and integrate over a
  period; the conservative terms vanish and strong monotonicity (hyp:A4) gives
  mu |z'|_2^2 <= 2kA sqrt(T/2) |z'|_2, i.e. the rms amplitude sqrt((2/T) int_0^T z'^2) / w <= 2kA / (mu w).

Paper: ex:resonance, eq:res_osc, hyp:A4, th:contrazione, th:Massera_red, Section 1 (the open question).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any, Literal

import numpy as np
import sympy as sp

from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import integrate, simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import EX_RESONANCE_INITIAL, RESONANCE_A, RESONANCE_K, ex_resonance
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel
from proofs_check.symbols import V

#: laws tried by default: ~20 keeps explore_resonance under ~30 s on one core
DEFAULT_BUDGET = 20
#: mu is drawn log-uniformly here: "small" viscous parts, down to where the horizon 16/mu is ~100 periods
MU_RANGE = (0.05, 0.5)
#: the tanh (regularised dry) part: a up to 2 (the dry limit alone cancels the resonance only for
#: a >= pi k A / 4 ~ 4.7 at the paper's k, A, so every a here leaves the resonance active)
A_RANGE = (0.0, 2.0)
#: the regularisation width of tanh, log-uniform: from nearly dry (0.01) to smooth (1)
EPS_RANGE = (0.01, 1.0)
#: the cubic coefficient, log-uniform when present (half of the draws have c = 0)
C_RANGE = (1e-3, 0.1)
C_ZERO_PROBABILITY = 0.5
#: horizon t_end >= HORIZON_DECAY / mu: the linear transient exp(-mu t / 2) is then e^-8 ~ 3e-4 of
#: its initial size, so a saturating law cannot look like a growing one at the end
HORIZON_DECAY = 16.0
#: and at least this many periods, so the last-quarter fit has >= 10 peaks
MIN_PERIODS = 40
#: samples of z per period; the per-period peak is refined by a parabola through the 3 top samples,
#: relative error O((2 pi / 128)^4) ~ 6e-6
SAMPLES_PER_PERIOD = 128
#: the growth is fitted over this last fraction of the horizon
WINDOW_FRACTION = 0.25
#: relative increase of the peaks over the last window that counts as "still growing": unbounded
#: resonant growth is linear, so over a quarter of >= 40 periods it adds >= 25% of the amplitude
#: gathered so far; a decayed transient (<= 3e-4) and the peak refinement (~1e-5) stay far below 1e-2
GROWTH_RTOL = 1e-2
#: integration tolerance of the long runs: amplitudes are needed to ~1e-6 relative, not 1e-12
SIM_RTOL = 1e-9
SIM_ATOL = 1e-9
#: accuracy asked of Newton shooting for the cycle (max norm of the state)
CYCLE_TOL = 1e-8
#: quadrature nodes of the harmonic-balance prediction (periodic trapezoid; the tanh kink at
#: eps = 0.01 leaves an O(h^2) ~ 1e-6 relative error)
HB_NODES = 4096

Classification = Literal["bounded", "candidate", "transient", "undecided"]


@dataclass(frozen=True)
class ResonantLaw:
    """f(v) = mu v + a tanh(v / eps) + c v^3 with mu > 0, a >= 0, eps > 0, c >= 0 (hyp:A4 with mu_hat >= mu).

    Paper: hyp:A4 (f' = mu + (a/eps) sech^2(v/eps) + 3 c v^2 >= mu).
    """

    mu: float
    a: float = 0.0
    eps: float = 1.0
    c: float = 0.0

    def __post_init__(self) -> None:
        assert self.mu > 0 and self.a >= 0 and self.eps > 0 and self.c >= 0, self

    def __call__(self, v: float | np.ndarray) -> float | np.ndarray:
        """f(v), the hand-written twin of :meth:`expr` (pinned by tests/test_explore.py)."""
        return self.mu * v + self.a * np.tanh(v / self.eps) + self.c * v**3

    def expr(self) -> sp.Expr:
        """The law as a sympy expression in v (exact rationals of the float parameters)."""
        q = sp.Rational
        return (q(repr(self.mu)) * V + q(repr(self.a)) * sp.tanh(V / q(repr(self.eps))) + q(repr(self.c)) * V**3)

    def friction(self) -> FrictionLaw:
        return FrictionLaw(self.expr(), name=self.label())

    def label(self) -> str:
        """The law as short text, zero terms left out: "0.1 v + 0.5 tanh(v/0.02) + 0.01 v^3"."""
        terms = [f"{self.mu:g} v"]
        if self.a:
            terms.append(f"{self.a:g} tanh(v/{self.eps:g})")
        if self.c:
            terms.append(f"{self.c:g} v^3")
        return " + ".join(terms)


def resonant_model(law: ResonantLaw, *, k: float = float(RESONANCE_K), amplitude: float = float(RESONANCE_A)) -> CrawlerModel:
    """ex:resonance's crawler (n = 2, m = 1, A_sh = k, L_1 = A cos(sqrt(2k) t)) with friction ``law`` on both blocks.

    Paper: ex:resonance, eq:example2.
    """
    base = ex_resonance(sp.nsimplify(k), sp.nsimplify(amplitude))
    f = law.friction()
    return replace(base, name=f"resonant crawler, f = {law.label()}", friction=(f, f), initial=None,
                   description="ex:resonance's forcing with a strongly monotone friction law (explore)")


def _reduced_rhs(law: ResonantLaw, k: float, amplitude: float):
    """eq:reduced for n = 2 written on floats: y = (z, v1, v2); about 10x faster than the generic rhs."""
    w = math.sqrt(2 * k)
    mu, a, eps, c = law.mu, law.a, law.eps, law.c

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        z, v1, v2 = y
        el = k * (z - amplitude * math.cos(w * t))
        f1 = mu * v1 + a * math.tanh(v1 / eps) + c * v1 * v1 * v1
        f2 = mu * v2 + a * math.tanh(v2 / eps) + c * v2 * v2 * v2
        return np.array([v2 - v1, -f1 + el, -f2 - el])

    return rhs


# ---------------------------------------------------------------------------------------------------
# measuring growth


def peak_amplitudes(t: np.ndarray, z: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray]:
    """max |z| over each whole period [jT, (j+1)T] of a uniformly sampled signal: (times, peaks).

    The discrete maximum is refined by the vertex of the parabola through it and its neighbours.
    """
    t = np.asarray(t, dtype=float)
    z = np.abs(np.asarray(z, dtype=float))
    per = int(round(period / (t[1] - t[0])))
    count = (len(t) - 1) // per
    times, peaks = np.empty(count), np.empty(count)
    for j in range(count):
        lo = j * per
        i = lo + int(np.argmax(z[lo: lo + per + 1]))
        y0, y1, y2 = z[max(i - 1, 0)], z[i], z[min(i + 1, len(z) - 1)]
        denom = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / denom if 0 < i < len(z) - 1 and denom < 0 else 0.0
        times[j] = t[i] + shift * (t[1] - t[0])
        peaks[j] = y1 - 0.25 * (y0 - y2) * shift
    return times, peaks


@dataclass(frozen=True)
class Growth:
    """Linear fit of the peaks over the last window: ``slope`` (amplitude per unit time),
    ``relative_change`` (the fitted increase over the window divided by the last peak), ``growing``."""

    slope: float
    relative_change: float
    window: tuple[float, float]
    last_peak: float
    peaks_in_window: int
    growing: bool


def fit_growth(times: np.ndarray, peaks: np.ndarray, *, window_fraction: float = WINDOW_FRACTION,
               rtol: float = GROWTH_RTOL) -> Growth:
    """Fit peaks = p0 + slope t over the last ``window_fraction`` of the horizon; growing if the
    fitted increase over the window exceeds ``rtol`` times the last peak."""
    t_end = float(times[-1])
    t_start = float(times[0]) + (1.0 - window_fraction) * (t_end - float(times[0]))
    sel = times >= t_start
    if np.count_nonzero(sel) < 3:
        raise IntegrationError(f"growth fit: only {np.count_nonzero(sel)} peaks in the last window",
                               fix="use a longer horizon")
    slope = float(np.polyfit(times[sel], peaks[sel], 1)[0])
    last = float(peaks[-1])
    rel = slope * (t_end - t_start) / last if last > 0 else 0.0
    return Growth(slope, rel, (t_start, t_end), last, int(np.count_nonzero(sel)), bool(rel > rtol))


# ---------------------------------------------------------------------------------------------------
# predictions of the theory


def linear_amplitude(law: ResonantLaw, *, k: float, amplitude: float) -> float:
    """2kA / (mu w): the resonant amplitude of z'' + mu z' + 2k z = 2kA cos(w t), w = sqrt(2k).

    Exact for a = c = 0; for every law of the family the rms bound of the periodic solution (module
    docstring). Paper: eq:res_osc with the viscous part of F.
    """
    return 2 * k * amplitude / (law.mu * math.sqrt(2 * k))


def harmonic_balance_amplitude(law: ResonantLaw, *, k: float, amplitude: float) -> float:
    """Z with (1/pi) int_0^{2pi} 2 f(Z w cos(theta)/2) cos(theta) d theta = 2kA (first-harmonic balance).

    The left side is increasing in Z (f monotone) and >= mu w Z, so the root lies in (0, 2kA/(mu w)].
    """
    from scipy.optimize import brentq

    w = math.sqrt(2 * k)
    theta = 2 * np.pi * np.arange(HB_NODES) / HB_NODES
    cos = np.cos(theta)

    def balance(Z: float) -> float:
        return float(np.mean(2 * law(Z * w * cos / 2) * cos) * 2) - 2 * k * amplitude

    hi = linear_amplitude(law, k=k, amplitude=amplitude)
    if balance(hi) <= 0:
        return hi
    return float(brentq(balance, 0.0, hi, xtol=1e-12, rtol=1e-12))


# ---------------------------------------------------------------------------------------------------
# one law


@dataclass(frozen=True)
class LawOutcome:
    """What one friction law did under resonant forcing.

    ``classification``: "bounded" (peaks saturate, a cycle was found), "candidate" (peaks still grow
    and shooting found no cycle), "transient" (peaks still grow but a cycle exists: the horizon was
    short), "undecided" (peaks saturate but shooting failed).
    """

    law: ResonantLaw
    t_end: float
    periods: int
    growth: Growth
    peak_first: float
    predicted_linear: float
    predicted_harmonic: float
    cycle_found: bool
    cycle_reason: str = ""
    cycle_amplitude: float | None = None
    cycle_rms_amplitude: float | None = None
    rms_bound_held: bool | None = None
    spectral_radius: float | None = None
    simulation_to_cycle: float | None = None
    classification: Classification = "undecided"

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["growth"]["window"] = list(self.growth.window)
        return out


def evaluate_law(law: ResonantLaw, *, k: float = float(RESONANCE_K), amplitude: float = float(RESONANCE_A),
                 initial: tuple[float, float, float] | None = None) -> LawOutcome:
    """Simulate the resonant crawler with ``law`` to the horizon, fit the peak growth, look for the cycle.

    ``initial`` = (z, v1, v2), default fig:resonance's start (x1, x1', x2, x2') = (0, 10, 15, 0).

    Paper: ex:resonance, th:Massera_red (a cycle attracts every solution once one is bounded).
    """
    w = math.sqrt(2 * k)
    T = 2 * math.pi / w
    periods = max(MIN_PERIODS, math.ceil(HORIZON_DECAY / law.mu / T))
    t_end = periods * T
    if initial is None:
        x1, v1, x2, v2 = EX_RESONANCE_INITIAL
        initial = (x2 - x1, v1, v2)
    ts = np.linspace(0.0, t_end, periods * SAMPLES_PER_PERIOD + 1)
    res = integrate(_reduced_rhs(law, k, amplitude), np.array(initial, dtype=float), (0.0, t_end),
                    what=f"resonant crawler, f = {law.label()}", rtol=SIM_RTOL, atol=SIM_ATOL, t_eval=ts)
    times, peaks = peak_amplitudes(ts, res.y[0], T)
    growth = fit_growth(times, peaks)
    common = dict(law=law, t_end=t_end, periods=periods, growth=growth, peak_first=float(peaks[0]),
                  predicted_linear=linear_amplitude(law, k=k, amplitude=amplitude),
                  predicted_harmonic=harmonic_balance_amplitude(law, k=k, amplitude=amplitude))
    model = resonant_model(law, k=k, amplitude=amplitude)
    try:
        # started from the end of the long run: if a cycle exists, the flow has brought us near it
        orbit = find_cycle(model, initial=res.y[:, -1], method="shooting", tol=CYCLE_TOL)
    except IntegrationError as exc:
        return LawOutcome(**common, cycle_found=False, cycle_reason=exc.one_line(),
                          classification="candidate" if growth.growing else "undecided")
    fl = floquet(model, orbit)
    one = np.linspace(0.0, T, SAMPLES_PER_PERIOD + 1)
    cyc = simulate(model, orbit.state0, (0.0, T), t_eval=one)
    zdot = cyc.v[1] - cyc.v[0]
    # the periodic trapezoid on the samples of one period (last sample = first) is spectrally accurate
    rms = math.sqrt(2.0 * float(np.mean(zdot[:-1] ** 2))) / w
    bound = common["predicted_linear"]
    return LawOutcome(**common, cycle_found=True, cycle_amplitude=float(np.max(np.abs(cyc.z[0]))),
                      cycle_rms_amplitude=rms, rms_bound_held=bool(rms <= bound * (1 + 1e-9)),
                      spectral_radius=fl.spectral_radius,
                      simulation_to_cycle=float(np.max(np.abs(res.y[:, -1] - orbit.state0))),
                      classification="transient" if growth.growing else "bounded")


# ---------------------------------------------------------------------------------------------------
# the search


@dataclass(frozen=True)
class ExploreResult:
    """The search's outcomes (in the order tried), the best (largest final growth) and the conclusion."""

    budget: int
    seed: int
    k: float
    amplitude: float
    outcomes: tuple[LawOutcome, ...]
    best: int
    candidates: tuple[int, ...]
    conclusion: str
    theory: str = field(default="")

    def to_dict(self) -> dict[str, Any]:
        return {"budget": self.budget, "seed": self.seed, "k": self.k, "amplitude": self.amplitude,
                "best": self.best, "candidates": list(self.candidates), "conclusion": self.conclusion,
                "theory": self.theory, "outcomes": [o.to_dict() for o in self.outcomes]}


def _draw(rng: np.random.Generator) -> ResonantLaw:
    def logu(lo: float, hi: float) -> float:
        return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))

    # three significant digits: readable in the report, and exactly the law the sympy model gets
    def r3(x: float) -> float:
        return float(f"{x:.3g}")

    c = 0.0 if rng.uniform() < C_ZERO_PROBABILITY else r3(logu(*C_RANGE))
    return ResonantLaw(mu=r3(logu(*MU_RANGE)), a=r3(rng.uniform(*A_RANGE)), eps=r3(logu(*EPS_RANGE)), c=c)


def _perturb(rng: np.random.Generator, law: ResonantLaw) -> ResonantLaw:
    """A local step of the (1+1) search: log-normal factors, clipped to the ranges."""
    def step(x: float, lo: float, hi: float) -> float:
        return float(f"{float(np.clip(x * np.exp(0.3 * rng.standard_normal()), lo, hi)):.3g}")

    a = step(max(law.a, 1e-3), 1e-3, A_RANGE[1]) if law.a > 0 else 0.0
    c = step(law.c, *C_RANGE) if law.c > 0 else 0.0
    return ResonantLaw(mu=step(law.mu, *MU_RANGE), a=a, eps=step(law.eps, *EPS_RANGE), c=c)


def explore_resonance(*, budget: int = DEFAULT_BUDGET, seed: int = 0, k: float = float(RESONANCE_K),
                      amplitude: float = float(RESONANCE_A)) -> ExploreResult:
    """Search strongly monotone laws for the largest late growth of the resonantly forced shape.

    The first law is the family's predicted worst case, the pure viscous law at the smallest mu (every
    other term only adds dissipation); half of the remaining budget are seeded random draws, the rest a
    (1+1) local search around the law with the largest fitted slope so far. Ranking by the slope of
    the peaks over the last window, the quantity that stays positive for unbounded (linear) growth.

    Paper: ex:resonance, Section 1 (the open question), hyp:A4, th:contrazione.
    """
    if budget < 1:
        raise ValueError(f"budget = {budget}: at least one law")
    rng = np.random.default_rng(seed)
    laws = [ResonantLaw(mu=MU_RANGE[0])]
    outcomes: list[LawOutcome] = []
    n_random = budget // 2  # laws 1..n_random are random draws, the rest local steps
    for i in range(budget):
        if i >= len(laws):
            if i <= n_random:
                laws.append(_draw(rng))
            else:
                best = max(outcomes, key=lambda o: o.growth.slope)
                laws.append(_perturb(rng, best.law))
        outcomes.append(evaluate_law(laws[i], k=k, amplitude=amplitude))
    best = max(range(len(outcomes)), key=lambda j: outcomes[j].growth.slope)
    cands = tuple(j for j, o in enumerate(outcomes) if o.classification == "candidate")
    b = outcomes[best]
    if cands:
        c = outcomes[cands[0]]
        conclusion = (f"candidate: f = {c.law.label()} keeps growing (slope {c.growth.slope:.4g} over the last "
                      f"{WINDOW_FRACTION:.0%} of t = {c.t_end:.1f}) and shooting found no cycle ({c.cycle_reason})")
    else:
        bounded = [o for o in outcomes if o.classification == "bounded"]
        others = [o for o in outcomes if o.classification != "bounded"]
        conclusion = (f"no candidate: the largest growth seen was {b.growth.slope:.3g} per unit time "
                      f"(relative {b.growth.relative_change:.2g} over the last window, f = {b.law.label()}); ")
        if not others:
            rho = max(o.spectral_radius for o in bounded)
            conclusion += (f"every tried law had a bounded shape (cycle found, rho <= {rho:.4g}"
                           + (" < 1)" if rho < 1 else ", NOT < 1: the cycle is not attracting)"))
        else:
            conclusion += (f"{len(bounded)} of {len(outcomes)} laws had a bounded shape (cycle found, rho < 1); "
                           + "; ".join(f"{o.law.label()}: {o.classification}" for o in others))
    broken = [o for o in outcomes if o.rms_bound_held is False]
    conclusion += ("; the rms bound 2kA/(mu w) held on every cycle found" if not broken else
                   "; the rms bound 2kA/(mu w) FAILED for " + ", ".join(o.law.label() for o in broken))
    theory = ("for mu > 0 the viscous part turns eq:res_osc into a damped resonant oscillator, "
              "z'' + mu z' + 2k z = 2kA cos(w t), amplitude 2kA/(mu w); the extra terms only dissipate, and for "
              "every periodic solution the rms amplitude sqrt(2/T int z'^2)/w <= 2kA/(mu w) (energy balance with "
              "hyp:A4). For n = 2 and equal odd laws the barycentre velocity decays and the shape obeys a forced "
              "Lienard equation with damping slope >= mu, a dissipative class: no candidate is expected in this "
              "family; one would need n >= 3, unequal or asymmetric laws")
    return ExploreResult(budget, seed, float(k), float(amplitude), tuple(outcomes), best, cands, conclusion, theory)
