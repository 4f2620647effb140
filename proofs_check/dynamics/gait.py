"""The gait of the limit cycle: geometric phase, mean velocity, the relative-periodic x*(t), convergence.

The reconstruction (lemma:reconst) integrates the full system eq:2n_system from x*(0) = (0, z*(0)
cumulated), v*(0); then x*(T) - x*(0) = g* 1 and v*(T) = v*(0) (def:relativeperiodic), with the
geometric phase g* = int_0^T v_1* (eq:reconstruction) read off x_1*(T) - x_1*(0).

Paper: lemma:reconst, eq:reconstruction, def:relativeperiodic, def:asympt_gait, eq:conv_shape, eq:conv_vel.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.periodic import DEFAULT_TOL, PeriodicOrbit, find_cycle, period_residual
from proofs_check.dynamics.simulate import Trajectory, simulate
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel, apply_P

#: samples per period of reconstructed trajectories handed to figures and checks
SAMPLES_PER_PERIOD = 200
#: cycle_summary reconstructs x*(t) by integration up to this n (a check of def:relativeperiodic);
#: beyond it the harmonic balance's drift c gives g* = c T directly
GAIT_INTEGRATION_MAX_N = 60


def cycle_initial_full(model: CrawlerModel, orbit: PeriodicOrbit, x1_0: float = 0.0) -> np.ndarray:
    """(x*(0), v*(0)) of the reconstructed relative-periodic solution, x_1*(0) = x1_0 (lemma:reconst)."""
    z0 = orbit.z0(model.n)
    x0 = x1_0 + np.concatenate([[0.0], np.cumsum(z0)])
    return np.concatenate([x0, orbit.v0(model.n)])


@dataclass(frozen=True)
class Gait:
    """Geometric phase g* per period, mean velocity g*/T, and the relative-periodicity defect.

    ``translation_spread`` = max_i |x_i(T) - x_i(0) - g*| and ``velocity_defect`` = |v(T) - v(0)|_inf
    measure def:relativeperiodic on the computed cycle.
    """

    geometric_phase: float
    mean_velocity: float
    translation_spread: float
    velocity_defect: float
    trajectory: Trajectory


def gait(model: CrawlerModel, orbit: PeriodicOrbit, *, samples: int = SAMPLES_PER_PERIOD) -> Gait:
    """Reconstruct x*(t) on [0, T] and read off g* = x_1*(T) - x_1*(0) = int_0^T v_1*.

    Paper: lemma:reconst, eq:reconstruction, def:relativeperiodic.
    """
    y0 = cycle_initial_full(model, orbit)
    ts = np.linspace(0.0, model.T, samples + 1)
    tr = simulate(model, y0, (0.0, model.T), coords="full", t_eval=ts)
    n = model.n
    dx = tr.y[:n, -1] - y0[:n]
    g = float(dx[0])
    return Gait(g, g / model.T, float(np.max(np.abs(dx - g))), float(np.max(np.abs(tr.y[n:, -1] - y0[n:]))), tr)


def relative_periodic_solution(model: CrawlerModel, orbit: PeriodicOrbit, ts: np.ndarray,
                               g: float | None = None) -> np.ndarray:
    """x*(t) of the relative-periodic solution at times ``ts`` >= 0, shape (n, len(ts)).

    One period is integrated densely; later times use x*(t + jT) = x*(t) + j g* 1 (def:relativeperiodic).

    Paper: lemma:reconst, def:relativeperiodic.
    """
    ts = np.asarray(ts, dtype=float)
    y0 = cycle_initial_full(model, orbit)
    tr = simulate(model, y0, (0.0, model.T), coords="full", dense_output=True)
    if g is None:
        g = float(tr.y[0, -1] - y0[0])
    j = np.floor(ts / model.T)
    return tr.sol(ts - j * model.T)[: model.n] + g * j


@dataclass(frozen=True)
class Convergence:
    """Distances of a solution to the cycle at t = jT, j = 0..periods, and the fitted rate.

    ``shape``/``velocity`` shape (periods+1,): |z(jT) - z*(0)|_inf, |v(jT) - v*(0)|_inf (eq:conv_shape,
    eq:conv_vel); ``rate`` = -slope of log(distance) per unit time over the decaying stretch;
    ``offset`` shape (periods+1,): barycentre of the solution minus that of the reconstructed cycle.
    """

    times: np.ndarray
    shape: np.ndarray
    velocity: np.ndarray
    rate: float
    offset: np.ndarray


def fitted_rate(times: np.ndarray, dist: np.ndarray, floor: float = 1e-10) -> float:
    """-slope of log(dist) against time, fitted where dist is above ``floor`` (the integration noise)."""
    mask = dist > floor
    if np.count_nonzero(mask) < 3:
        raise IntegrationError(f"fitted rate: only {np.count_nonzero(mask)} distances above {floor:g}",
                               fix="start farther from the cycle or use fewer periods")
    idx = np.nonzero(mask)[0]
    # skip the first period: the transient of fast modes decays before the slowest one dominates
    idx = idx[1:] if len(idx) > 4 else idx
    slope = np.polyfit(times[idx], np.log(dist[idx]), 1)[0]
    return float(-slope)


def convergence(model: CrawlerModel, orbit: PeriodicOrbit, y0_full: np.ndarray, periods: int,
                g: float | None = None) -> Convergence:
    """Convergence of the solution from (x(0), v(0)) = y0_full to the cycle (def:asympt_gait ii).

    Paper: eq:conv_shape, eq:conv_vel, th:contrazione.
    """
    n = model.n
    times = model.T * np.arange(periods + 1)
    tr = simulate(model, y0_full, (0.0, times[-1]), coords="full", t_eval=times)
    z = apply_P(tr.y[:n])
    v = tr.y[n:]
    ds = np.max(np.abs(z - orbit.z0(n)[:, None]), axis=0)
    dv = np.max(np.abs(v - orbit.v0(n)[:, None]), axis=0)
    if g is None:
        g = gait(model, orbit).geometric_phase
    star0 = cycle_initial_full(model, orbit)
    mass = model.m / np.sum(model.m)
    bary_star = float(mass @ star0[:n]) + g * np.arange(periods + 1)
    offset = mass @ tr.y[:n] - bary_star
    dist = np.maximum(ds, dv)
    try:
        rate = fitted_rate(times, dist)
    except IntegrationError:
        rate = float("nan")
    return Convergence(times, ds, dv, rate, offset)


def barycentre_offset(model: CrawlerModel, y0_a: np.ndarray, y0_b: np.ndarray, periods: int) -> np.ndarray:
    """x̄_a(jT) - x̄_b(jT), j = 0..periods, for two solutions of eq:2n_system (ex:linear's remark).

    All solutions converge to the same relative-periodic behaviour, not the same solution: this
    difference tends to a constant, generally nonzero.
    """
    times = model.T * np.arange(periods + 1)
    mass = model.m / np.sum(model.m)
    ta = simulate(model, y0_a, (0.0, times[-1]), coords="full", t_eval=times)
    tb = simulate(model, y0_b, (0.0, times[-1]), coords="full", t_eval=times)
    return mass @ ta.y[: model.n] - mass @ tb.y[: model.n]


@dataclass(frozen=True)
class CycleState:
    """eta*(0) = (z*(0), v*(0)) of the limit cycle of eq:reduced: shape (n-1,) and velocities (n,)."""

    z: tuple[float, ...]
    v: tuple[float, ...]

    def array(self) -> np.ndarray:
        """eta*(0) as one vector, shape (2n-1,)."""
        return np.array(self.z + self.v, dtype=float)

    def to_dict(self) -> dict[str, list[float]]:
        return {"z": list(self.z), "v": list(self.v)}


@dataclass(frozen=True)
class RelativePeriodicity:
    """max_i |x_i*(T) - x_i*(0) - g*| and |v*(T) - v*(0)|_inf of the reconstructed x*(t) (def:relativeperiodic)."""

    translation_spread: float
    velocity_defect: float

    def to_dict(self) -> dict[str, float]:
        return {"translation_spread": self.translation_spread, "velocity_defect": self.velocity_defect}


@dataclass(frozen=True)
class CycleSummary:
    """The limit cycle of eq:reduced, its Floquet multipliers and its gait, for ``verify cycle`` and
    ``verify model``.

    ``found`` False: ``reason`` says why (the one line of the solver's IntegrationError) and every
    field after ``reason`` is None. Found: ``method`` ("linear", "shooting", "harmonic"), ``state0``
    eta*(0), ``residual`` |phi_T(eta0) - eta0|_inf, ``error_estimate`` (the Newton correction),
    ``iterations``, ``warm_periods``, ``solver`` (the solver's scalar details, or None). Floquet:
    ``floquet_multipliers`` (None when the variational equations failed; then ``floquet_note`` says
    why and ``rate``/``multipliers_complete`` are None), ``spectral_radius``, ``rate`` = -log(rho)/T,
    ``multipliers_complete`` (False for a harmonic-balance estimate of long chains), ``liouville``
    (the Liouville-formula check as data, or None). Gait: ``geometric_phase`` g*, ``mean_velocity``
    g*/T, ``relative_periodicity`` (None when g* is read off the harmonic balance's drift).
    ``warnings``: checks that could not be informative (e.g. Liouville's formula under strong damping),
    reported beside a found cycle; they never turn it into ``found = False``.

    :meth:`to_dict` is the JSON of ``verify cycle --json``: the keys present are those of the case.

    Paper: th:Massera_red, th:attractor_viscous, eq:reconstruction, def:relativeperiodic.
    """

    model: str
    n: int
    period: float
    found: bool
    reason: str = ""
    method: str | None = None
    state0: CycleState | None = None
    residual: float | None = None
    error_estimate: float | None = None
    iterations: int | None = None
    warm_periods: int | None = None
    solver: dict[str, Any] | None = None
    floquet_multipliers: tuple[complex, ...] | None = None
    spectral_radius: float | None = None
    rate: float | None = None
    multipliers_complete: bool | None = None
    floquet_note: str = ""
    liouville: dict[str, Any] | None = None
    geometric_phase: float | None = None
    mean_velocity: float | None = None
    relative_periodicity: RelativePeriodicity | None = None
    warnings: tuple[str, ...] = ()

    @property
    def floquet_computed(self) -> bool:
        """Whether the Floquet multipliers were computed (the variational equations integrated)."""
        return self.floquet_multipliers is not None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict, keys in the order ``verify cycle --json`` has always written them."""
        out: dict[str, Any] = {"model": self.model, "n": self.n, "period": self.period}
        if not self.found:
            out.update(found=False, reason=self.reason)
            return out
        assert self.state0 is not None
        out.update(found=True, reason=self.reason, method=self.method, state0=self.state0.to_dict(),
                   residual=self.residual, error_estimate=self.error_estimate, iterations=self.iterations,
                   warm_periods=self.warm_periods)
        if self.solver is not None:
            out["solver"] = dict(self.solver)
        if self.floquet_multipliers is not None:
            out.update(floquet_multipliers=[[float(z.real), float(z.imag)] for z in self.floquet_multipliers],
                       spectral_radius=self.spectral_radius, rate=self.rate,
                       multipliers_complete=self.multipliers_complete, floquet_note=self.floquet_note,
                       liouville=self.liouville)
        else:
            out.update(floquet_multipliers=None, spectral_radius=None, floquet_note=self.floquet_note, liouville=None)
        out.update(geometric_phase=self.geometric_phase, mean_velocity=self.mean_velocity)
        if self.relative_periodicity is not None:
            out["relative_periodicity"] = self.relative_periodicity.to_dict()
        if self.warnings:
            out["warnings"] = list(self.warnings)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> CycleSummary:
        """The summary written by :meth:`to_dict` (also after a JSON round trip)."""
        base = {"model": data["model"], "n": data["n"], "period": data["period"], "found": data["found"],
                "reason": data.get("reason", "")}
        if not data["found"]:
            return cls(**base)
        mult = data.get("floquet_multipliers")
        rp = data.get("relative_periodicity")
        return cls(**base, method=data["method"], state0=CycleState(tuple(data["state0"]["z"]), tuple(data["state0"]["v"])),
                   residual=data["residual"], error_estimate=data["error_estimate"], iterations=data["iterations"],
                   warm_periods=data["warm_periods"], solver=data.get("solver"),
                   floquet_multipliers=None if mult is None else tuple(complex(re, im) for re, im in mult),
                   spectral_radius=data.get("spectral_radius"), rate=data.get("rate"),
                   multipliers_complete=data.get("multipliers_complete"), floquet_note=data.get("floquet_note", ""),
                   liouville=data.get("liouville"), geometric_phase=data.get("geometric_phase"),
                   mean_velocity=data.get("mean_velocity"),
                   relative_periodicity=None if rp is None else RelativePeriodicity(**rp),
                   warnings=tuple(data.get("warnings", ())))


def cycle_summary(model: CrawlerModel, tol: float = DEFAULT_TOL) -> CycleSummary:
    """The limit cycle of ``model`` (``find_cycle`` to ``tol``), its Floquet multipliers and its gait.

    A cycle search that fails gives ``found=False`` with the reason; a failure of the variational
    equations leaves the multipliers None with the reason in ``floquet_note``.

    Paper: th:Massera_red, th:attractor_viscous, eq:reconstruction.
    """
    head = {"model": model.name, "n": model.n, "period": model.T}
    try:
        orbit = find_cycle(model, tol=tol)
    except IntegrationError as exc:
        return CycleSummary(**head, found=False, reason=exc.one_line())
    n = model.n
    residual = orbit.residual
    check = None
    if residual is None:
        # harmonic balance: its residual is the BVP's; the period map's is one O(n) integration away
        # (it does not bound the error: that is error_estimate, the Newton correction), integrated to
        # a tenth of tol (period_residual), not to the 1e-12 of period_map
        try:
            residual, check = period_residual(model, orbit.state0, tol=tol)
        except IntegrationError as exc:
            return CycleSummary(**head, found=False, reason="harmonic balance converged, but the period map at its "
                                f"state could not be integrated to confirm it: {exc.one_line()}")
    found = dict(found=True, reason="", method=orbit.method,
                 state0=CycleState(tuple(orbit.z0(n).tolist()), tuple(orbit.v0(n).tolist())),
                 residual=residual, error_estimate=orbit.error_estimate, iterations=orbit.iterations,
                 warm_periods=orbit.warm_periods,
                 solver=({k: v for k, v in orbit.details.items() if not isinstance(v, np.ndarray)}
                         | ({"period_check": check} if check else {}) if orbit.details else None))
    try:
        fl = floquet(model, orbit)
        flo = dict(floquet_multipliers=tuple(complex(z) for z in fl.multipliers), spectral_radius=fl.spectral_radius,
                   rate=fl.rate, multipliers_complete=fl.exact, floquet_note=fl.note,
                   liouville=fl.liouville.to_dict() if fl.liouville else None)
        skipped = (fl.liouville.reason,) if fl.liouville is not None and not fl.liouville.informative else ()
    except IntegrationError as exc:
        flo = dict(floquet_note=exc.one_line())
        skipped = ()
    found["warnings"] = tuple(dict.fromkeys(orbit.warnings + skipped))
    if orbit.method == "harmonic" and n > GAIT_INTEGRATION_MAX_N:
        # x* = c t 1 + p(t) with p periodic, so g* = c T exactly (def:relativeperiodic)
        g = float(orbit.details["velocity_drift"]) * model.T
        gt = dict(geometric_phase=g, mean_velocity=g / model.T)
    else:
        try:
            ga = gait(model, orbit)
        except IntegrationError as exc:
            return CycleSummary(**head, found=False, reason=f"cycle found ({orbit.method}) but its gait could not be "
                                f"reconstructed: {exc.one_line()}")
        gt = dict(geometric_phase=ga.geometric_phase, mean_velocity=ga.mean_velocity,
                  relative_periodicity=RelativePeriodicity(ga.translation_spread, ga.velocity_defect))
    return CycleSummary(**head, **found, **flo, **gt)


# ---------------------------------------------------------------------------------------------------
# arrays for the figures (another module draws them)


def trajectory_arrays(model: CrawlerModel, quad_or_state: tuple[float, ...], t_end: float, samples: int) -> dict:
    """t, shape z (n-1, K), barycentre position and velocity (K,) of one solution of eq:2n_system.

    ``quad_or_state``: (x1, x1', x2, x2') for n = 2 (the paper's captions) or (x, v) of length 2n.
    """
    n = model.n
    if n == 2 and len(quad_or_state) == 4:
        x1, v1, x2, v2 = quad_or_state
        y0 = np.array([x1, x2, v1, v2], dtype=float)
    else:
        y0 = np.asarray(quad_or_state, dtype=float)
    ts = np.linspace(0.0, t_end, samples)
    tr = simulate(model, y0, (0.0, t_end), coords="full", t_eval=ts)
    mass = model.m / np.sum(model.m)
    return {"t": ts, "z": tr.z, "x": tr.x, "v": tr.v, "barycentre": mass @ tr.x, "barycentre_velocity": mass @ tr.v}


def ex_linear_figure_data(periods: int = 10, samples_per_period: int = SAMPLES_PER_PERIOD) -> list[dict]:
    """fig:linear: the three solutions of EX_LINEAR_INITIALS over ``periods`` periods.

    Paper: ex:linear, fig:linear.
    """
    from proofs_check.examples import EX_LINEAR_INITIALS, ex_linear
    model = ex_linear()
    return [trajectory_arrays(model, q, periods * model.T, periods * samples_per_period + 1) | {"initial": q}
            for q in EX_LINEAR_INITIALS]


def ex_resonance_figure_data(t_end: float = 30.0, samples: int = 3001) -> dict:
    """fig:resonance: the solution from EX_RESONANCE_INITIAL over [0, t_end].

    Paper: ex:resonance, fig:resonance.
    """
    from proofs_check.examples import EX_RESONANCE_INITIAL, ex_resonance
    return trajectory_arrays(ex_resonance(), EX_RESONANCE_INITIAL, t_end, samples) | {"initial": EX_RESONANCE_INITIAL}
