"""The computations of the teaching demos: each function runs one of the paper's phenomena and returns
its numbers and sampled arrays as a frozen dataclass; :mod:`verify.demos` draws and explains them.

* :func:`resonance`: ex:resonance, the shape amplitude growing linearly under bounded friction, against
  the off-resonance contrast (stmt:nonresonant);
* :func:`competent`: ex:linear, three solutions converging to one gait that advances;
* :func:`incompetent`: prop:incomp, constant viscous friction gives zero geometric phase; a directional
  (non-viscous) law with constant coefficients advances;
* :func:`contraction`: th:contrazione, E (eq:defE) between two solutions decreasing to 0.

The models are the named ones of :mod:`proofs_check.examples`. Arrays are numpy arrays: the
dataclasses are results to draw, not JSON; each has ``values()``, its numbers as JSON-ready data.

Paper: ex:resonance, stmt:nonresonant, ex:linear, prop:incomp, th:contrazione, eq:defE, eq:dotEb.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check.dynamics import gait
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.lyapunov import contraction_energy
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import fast_reduced_rhs, integrate, simulate
from proofs_check.dynamics.trajectories import cycle_shape
from proofs_check.examples import (
    EX_LINEAR_INITIALS,
    EX_RESONANCE_INITIAL,
    RESONANCE_A,
    RESONANCE_K,
    constant_viscous,
    cubic_chain,
    directional_chain,
    ex_linear,
    ex_nonresonant,
    ex_resonance,
)
from proofs_check.explore import Growth, fit_growth, peak_amplitudes
from proofs_check.hypotheses import check_hypotheses

#: time span of the resonance demo: ~19 periods T = pi, enough for a clean linear fit of the peaks
RESONANCE_T_END = 60.0
#: samples per unit time of the resonance runs (z oscillates with period pi; 100 resolves it for plots)
RESONANCE_SAMPLES_PER_TIME = 100
#: samples of one period of the off-resonance cycle, for its amplitude
CYCLE_SAMPLES = 400
#: periods of ex:linear shown (the transient is over after ~6, as in fig:linear)
LINEAR_PERIODS = 10
#: periods over which the barycentre offsets of ex:linear's solutions are followed (rho^20 ~ 2e-9)
OFFSET_PERIODS = 20
#: periods of the incompetent/competent comparison
COMPARE_PERIODS = 10
#: periods of the contraction demo, samples per period: E falls by rho^2 ~ 0.14 per period
CONTRACTION_PERIODS = 12
CONTRACTION_SAMPLES = 50
#: E below this is integration noise (distances ~1e-10) and is left out of the rate fit
E_FLOOR = 1e-18
#: seed and scale of the two random starts of the contraction demo (O(3) away from each other)
CONTRACTION_SEED = 2
CONTRACTION_START_SCALE = 3.0


def _full_from_quad(q: tuple[float, float, float, float]) -> np.ndarray:
    """(x1, x1', x2, x2') of the paper's captions as the state (x1, x2, v1, v2)."""
    x1, v1, x2, v2 = q
    return np.array([x1, x2, v1, v2], dtype=float)


# ---------------------------------------------------------------------------------------------------
# resonance


@dataclass(frozen=True)
class ResonanceDemo:
    """ex:resonance and its off-resonance contrast, sampled at ``t`` shape (K,).

    ``z``, ``xbar_dot``: the resonant solution's shape and barycentre velocity; ``peak_times`` t_h =
    (2h + 1/2) pi / w with ``z_at_peaks`` and ``w_h`` (the homogeneous part of the lower bound there);
    ``alpha`` the bound of eq:bound computed from the law, ``alpha_paper`` the paper's 5pi/4 + pi^2/8;
    ``nonresonant_z`` the same crawler forced by L_1 = cos t, with its cycle's amplitude.
    """

    k: float
    amplitude: float
    frequency: float
    t: np.ndarray
    z: np.ndarray
    xbar_dot: np.ndarray
    peak_times: np.ndarray
    z_at_peaks: np.ndarray
    w_h: np.ndarray
    alpha: float
    alpha_paper: float
    slope_at_peaks: float
    lower_bound_slope: float
    growth: Growth
    a4_status: str
    nonresonant_z: np.ndarray
    nonresonant_period: float
    nonresonant_spectral_radius: float
    nonresonant_cycle_amplitude: float
    nonresonant_late_amplitude: float

    @property
    def undamped_slope(self) -> float:
        """kA / sqrt(2k): the growth rate of z(t_h) without friction."""
        return self.k * self.amplitude / self.frequency

    @property
    def upper_bound_slope(self) -> float:
        return (self.k * self.amplitude + self.alpha_paper) / self.frequency

    def values(self) -> dict[str, Any]:
        return {"alpha": self.alpha, "alpha_paper": self.alpha_paper, "slope_at_peaks": self.slope_at_peaks,
                "lower_bound_slope": self.lower_bound_slope, "undamped_slope": self.undamped_slope,
                "upper_bound_slope": self.upper_bound_slope, "last_peak": float(self.z_at_peaks[-1]),
                "peak_growth_relative": self.growth.relative_change, "growing": self.growth.growing,
                "a4_status": self.a4_status, "nonresonant_spectral_radius": self.nonresonant_spectral_radius,
                "nonresonant_cycle_amplitude": self.nonresonant_cycle_amplitude,
                "nonresonant_late_amplitude": self.nonresonant_late_amplitude}


def resonance(t_end: float = RESONANCE_T_END) -> ResonanceDemo:
    """ex:resonance: z(t_h) grows at least like (kA - alpha) t / sqrt(2k); off resonance a cycle attracts.

    Paper: ex:resonance, eq:res_osc, eq:unboundedplus, stmt:nonresonant.
    """
    k, A = float(RESONANCE_K), float(RESONANCE_A)
    w = math.sqrt(2 * k)
    model = ex_resonance()
    y0 = _full_from_quad(EX_RESONANCE_INITIAL)
    ts = np.linspace(0.0, t_end, int(RESONANCE_SAMPLES_PER_TIME * t_end) + 1)
    tr = simulate(model, y0, (0.0, t_end), coords="full", t_eval=ts, dense_output=True)
    z = tr.z[0]
    # alpha of eq:bound from the law itself: |F| tends to its sup as v -> -infinity (atan -> -pi/2)
    law = model.friction[0]
    vs = np.linspace(-1e8, 1e8, 200001)
    alpha = 2.0 * float(np.max(np.abs(law(0.0, vs))))
    alpha_paper = 5 * math.pi / 4 + math.pi**2 / 8
    # the paper's peak times t_h = (2h + 1/2) pi / w, where the lower bound of w(t) is largest
    h = np.arange(int(t_end * w / (2 * math.pi)))
    th = (2 * h + 0.5) * math.pi / w
    z_th = tr.sol(th)[1] - tr.sol(th)[0]
    slope_th = float(np.polyfit(th[1:], z_th[1:], 1)[0])
    x1, v1, x2, v2 = EX_RESONANCE_INITIAL
    w_h = (x2 - x1) * np.cos(w * th) + (v2 - v1) / w * np.sin(w * th)
    growth = fit_growth(*peak_amplitudes(ts, z, model.T))
    a4 = check_hypotheses(model)["hyp:A4"]

    off = ex_nonresonant()
    orbit = find_cycle(off)
    rho = floquet(off, orbit).spectral_radius
    off_tr = simulate(off, y0, (0.0, t_end), coords="full", t_eval=ts)
    cyc = simulate(off, orbit.state0, (0.0, off.T), t_eval=np.linspace(0.0, off.T, CYCLE_SAMPLES + 1))
    return ResonanceDemo(
        k=k, amplitude=A, frequency=w, t=ts, z=z, xbar_dot=0.5 * (tr.v[0] + tr.v[1]), peak_times=th, z_at_peaks=z_th,
        w_h=w_h, alpha=alpha, alpha_paper=alpha_paper, slope_at_peaks=slope_th, lower_bound_slope=(k * A - alpha_paper) / w,
        growth=growth, a4_status=a4.status.value, nonresonant_z=off_tr.z[0], nonresonant_period=off.T,
        nonresonant_spectral_radius=rho, nonresonant_cycle_amplitude=float(np.max(np.abs(cyc.z[0]))),
        nonresonant_late_amplitude=float(np.max(np.abs(off_tr.z[0][ts >= t_end - off.T]))))


# ---------------------------------------------------------------------------------------------------
# competent


@dataclass(frozen=True)
class CompetentDemo:
    """ex:linear's gait: Floquet data, g* and g*/T, the three solutions of fig:linear
    (:func:`proofs_check.dynamics.gait.ex_linear_figure_data` dicts), their speeds over the last
    period, the barycentre offsets of solutions 2 and 3 from solution 1 after OFFSET_PERIODS periods
    with their last change, and the cycle in the shape plane."""

    period: float
    spectral_radius: float
    rate: float
    geometric_phase: float
    mean_velocity: float
    solutions: tuple[dict[str, Any], ...]
    last_period_speeds: tuple[float, ...]
    offsets: tuple[float, ...]
    offset_drift: tuple[float, ...]
    cycle_shape: tuple[np.ndarray, np.ndarray]

    def values(self) -> dict[str, Any]:
        return {"mean_velocity": self.mean_velocity, "geometric_phase": self.geometric_phase,
                "spectral_radius": self.spectral_radius, "rate": self.rate,
                "last_period_speeds": list(self.last_period_speeds), "offsets": list(self.offsets),
                "offset_drift": list(self.offset_drift)}


def competent(periods: int = LINEAR_PERIODS, offset_periods: int = OFFSET_PERIODS) -> CompetentDemo:
    """ex:linear: one gait, mean velocity g*/T; barycentre offsets tend to nonzero constants.

    Paper: ex:linear, fig:linear, th:attractor_viscous, eq:reconstruction.
    """
    model = ex_linear()
    orbit = find_cycle(model)
    fl = floquet(model, orbit)
    ga = gait.gait(model, orbit)
    lin = gait.ex_linear_figure_data(periods=periods)
    T = model.T
    per = round(T / (lin[0]["t"][1] - lin[0]["t"][0]))
    last_speed = tuple(float(d["barycentre"][-1] - d["barycentre"][-1 - per]) / T for d in lin)
    starts = [_full_from_quad(q) for q in EX_LINEAR_INITIALS]
    offsets = [gait.barycentre_offset(model, starts[0], starts[j], offset_periods) for j in (1, 2)]
    return CompetentDemo(period=T, spectral_radius=fl.spectral_radius, rate=fl.rate,
                         geometric_phase=ga.geometric_phase, mean_velocity=ga.mean_velocity, solutions=tuple(lin),
                         last_period_speeds=last_speed, offsets=tuple(float(o[-1]) for o in offsets),
                         offset_drift=tuple(float(abs(o[-1] - o[-2])) for o in offsets),
                         cycle_shape=cycle_shape(model))


# ---------------------------------------------------------------------------------------------------
# incompetent


@dataclass(frozen=True)
class CrawlerRun:
    """One crawler from rest: ``t`` shape (K,), first link's shape ``z``, barycentre and its velocity."""

    model: str
    t: np.ndarray
    z: np.ndarray
    barycentre: np.ndarray
    barycentre_velocity: np.ndarray

    @property
    def travel(self) -> float:
        """Distance the barycentre moved over the run."""
        return float(self.barycentre[-1] - self.barycentre[0])


@dataclass(frozen=True)
class IncompetentDemo:
    """prop:incomp's constant viscous crawler (``viscous``) against a directional one: their cycles'
    geometric phases and spectral radii, runs from rest, and the status of eq:viscous for the latter."""

    viscous_model: str
    directional_model: str
    geometric_phase_viscous: float
    geometric_phase_directional: float
    mean_velocity_directional: float
    spectral_radius_viscous: float
    spectral_radius_directional: float
    runs: tuple[CrawlerRun, CrawlerRun]
    directional_viscous_status: str

    @property
    def travel(self) -> tuple[float, float]:
        return (self.runs[0].travel, self.runs[1].travel)

    def values(self) -> dict[str, Any]:
        return {"geometric_phase_viscous": self.geometric_phase_viscous,
                "geometric_phase_directional": self.geometric_phase_directional,
                "mean_velocity_directional": self.mean_velocity_directional,
                "spectral_radius_viscous": self.spectral_radius_viscous,
                "spectral_radius_directional": self.spectral_radius_directional, "travel": list(self.travel),
                "directional_viscous_status": self.directional_viscous_status}


def incompetent(periods: int = COMPARE_PERIODS) -> IncompetentDemo:
    """prop:incomp: constant viscous friction, zero geometric phase; directional friction advances.

    Paper: prop:incomp, eq:viscous, eq:reconstruction.
    """
    still, moving = constant_viscous(3), directional_chain(4)
    o_still, o_moving = find_cycle(still), find_cycle(moving)
    g_still, g_moving = gait.gait(still, o_still), gait.gait(moving, o_moving)
    samples = periods * gait.SAMPLES_PER_PERIOD + 1
    runs = []
    for model in (still, moving):
        d = gait.trajectory_arrays(model, np.zeros(2 * model.n), periods * model.T, samples)
        runs.append(CrawlerRun(model.name, d["t"], np.asarray(d["z"])[0], d["barycentre"], d["barycentre_velocity"]))
    return IncompetentDemo(
        viscous_model=still.name, directional_model=moving.name, geometric_phase_viscous=g_still.geometric_phase,
        geometric_phase_directional=g_moving.geometric_phase, mean_velocity_directional=g_moving.mean_velocity,
        spectral_radius_viscous=floquet(still, o_still).spectral_radius,
        spectral_radius_directional=floquet(moving, o_moving).spectral_radius, runs=(runs[0], runs[1]),
        directional_viscous_status=check_hypotheses(moving)["eq:viscous"].status.value)


# ---------------------------------------------------------------------------------------------------
# contraction


@dataclass(frozen=True)
class ContractionDemo:
    """E (eq:defE) between two solutions of ``model``, sampled at ``t`` shape (K,), with its kinetic part
    |v - w|_M^2 / 2, the dissipated energy int_0^t <F(s, v) - F(s, w), v - w> ds, and the checks of
    th:contrazione: largest increase between samples and the energy identity E + D = E(0), relative
    to E(0); the fitted decay rate over the second half against 2 log(1/rho)/T."""

    model: str
    t: np.ndarray
    E: np.ndarray
    kinetic: np.ndarray
    dissipated: np.ndarray
    fitted_rate: float
    predicted_rate: float
    spectral_radius: float
    mu_hat: float | None

    @property
    def E0(self) -> float:
        return float(self.E[0])

    @property
    def max_relative_increase(self) -> float:
        return float(np.max(np.diff(self.E))) / self.E0

    @property
    def energy_identity_residual(self) -> float:
        return float(np.max(np.abs(self.E + self.dissipated - self.E0))) / self.E0

    def values(self) -> dict[str, Any]:
        return {"E0": self.E0, "E_end": float(self.E[-1]), "max_relative_increase": self.max_relative_increase,
                "energy_identity_residual": self.energy_identity_residual, "fitted_rate": self.fitted_rate,
                "predicted_rate": self.predicted_rate, "spectral_radius": self.spectral_radius, "mu_hat": self.mu_hat}


def contraction(periods: int = CONTRACTION_PERIODS, samples_per_period: int = CONTRACTION_SAMPLES) -> ContractionDemo:
    """th:contrazione: E(t) between two solutions of a cubic-friction chain is non-increasing and tends to 0.

    Paper: th:contrazione, eq:defE, eq:dotEb.
    """
    model = cubic_chain(3)
    n, d = model.n, 2 * model.n - 1
    rng = np.random.default_rng(CONTRACTION_SEED)
    ya, yb = CONTRACTION_START_SCALE * rng.standard_normal(d), CONTRACTION_START_SCALE * rng.standard_normal(d)
    rhs = fast_reduced_rhs(model)

    def joint(t: float, y: np.ndarray) -> np.ndarray:
        # both solutions and the dissipated energy D' = <F(t, v) - F(t, w), v - w> (eq:dotEb)
        a, b = y[:d], y[d: 2 * d]
        va, vb = a[n - 1:], b[n - 1:]
        diss = float(np.dot(model.F(t, va) - model.F(t, vb), va - vb))
        return np.concatenate([rhs(t, a), rhs(t, b), [diss]])

    ts = np.linspace(0.0, periods * model.T, periods * samples_per_period + 1)
    res = integrate(joint, np.concatenate([ya, yb, [0.0]]), (0.0, ts[-1]), what=f"two solutions of {model.name}",
                    t_eval=ts)
    a, b = res.y[:d], res.y[d: 2 * d]
    E = contraction_energy(model, a, b)
    dv = a[n - 1:] - b[n - 1:]
    late = ts >= ts[-1] / 2
    rate = gait.fitted_rate(ts[late], E[late], floor=E_FLOOR)
    rho = floquet(model, find_cycle(model)).spectral_radius
    return ContractionDemo(model=model.name, t=ts, E=E, kinetic=0.5 * (model.m @ dv**2), dissipated=res.y[-1],
                           fitted_rate=rate, predicted_rate=-2.0 * math.log(rho) / model.T, spectral_radius=rho,
                           mu_hat=check_hypotheses(model)["hyp:A4"].constants.get("mu_hat_lower"))
