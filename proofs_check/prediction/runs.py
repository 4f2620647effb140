"""The computations behind the predictions: attraction, uniqueness and the horizon run of eq:reduced.

- attraction: forward solutions of eq:reduced from seeded random starts, sampled at t = jT; converged
  when |eta(jT) - eta*|_inf <= CONVERGED_ATOL, with the fitted exponential rate set beside Floquet's
  -log(rho)/T;
- uniqueness: Newton shooting from other seeded starts must return eta* within UNIQUE_ATOL;
- the horizon run: HORIZON_PERIODS periods from the model's initial state (zero when none), with
  max |z| per period and its trend (the growth report when no cycle is found, cf. ex:resonance).

Paper: th:glob_existence, th:Massera_red, th:attractor_viscous, ex:resonance.
"""

from __future__ import annotations

import math

import numpy as np

from proofs_check.dynamics.gait import fitted_rate
from proofs_check.dynamics.periodic import DENSE_MAX_N, newton_shooting
from proofs_check.dynamics.simulate import BLOWUP_NORM, BlowUp, WorkBudgetSpent, simulate
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel
from proofs_check.prediction.records import Attraction, AttractionRun, HorizonRun, Uniqueness, UniquenessRun

#: forward solutions tested for attraction, and shooting starts tested for uniqueness (3: enough to see two distinct limits)
ATTRACTION_STARTS = 3
UNIQUENESS_STARTS = 3
#: |eta(jT) - eta*|_inf below which a forward solution counts as converged: four orders above the
#: cycle's accuracy (DEFAULT_TOL) and the integration error of a few hundred periods at rtol 1e-12
CONVERGED_ATOL = 1e-6
#: forward runs go on until the predicted distance d0 rho^j is below this (two orders under
#: CONVERGED_ATOL, so the fitted rate sees a long decaying stretch), within the period bounds below
ATTRACTION_TARGET = 1e-8
MIN_ATTRACTION_PERIODS = 10
MAX_ATTRACTION_PERIODS = 200
#: two shooting solutions are the same cycle when they agree to this (max norm): two orders above
#: the solvers' error estimates (<= DEFAULT_TOL), far below the distance between distinct cycles
UNIQUE_ATOL = 1e-8
#: fitted rate and Floquet's -log(rho)/T agree when within this relative difference: the fit over a
#: finite stretch sees the slowest mode plus transients of faster ones (and rounding near the floor)
RATE_RTOL = 0.25
#: distances at or below this are rounding noise and are not used in the fitted rate
RATE_FLOOR = 1e-10
#: the horizon run of th:glob_existence and of the growth report: ~40 periods, sampled
#: GROWTH_SAMPLES times per period for max |z| per period
HORIZON_PERIODS = 40
GROWTH_SAMPLES = 64
#: the trend is "growing" when max |z| over the last GROWTH_WINDOW periods exceeds GROWTH_FACTOR times
#: that over the first window after the transient (linear resonant growth, cf. ex:resonance, gives
#: a factor ~3 over 40 periods; a bounded solution gives ~1)
GROWTH_WINDOW = 10
GROWTH_FACTOR = 1.5


# ---------------------------------------------------------------------------------------------------
# the computations


def _random_starts(rng: np.random.Generator, centre: np.ndarray, count: int) -> list[np.ndarray]:
    """``count`` starts centre + s U(-1, 1)^d with s = 1 + |centre|_inf: O(1) away from the cycle, on
    the scale of the cycle itself, so that attraction is tested beyond the linearisation."""
    s = 1.0 + float(np.max(np.abs(centre)))
    return [centre + s * rng.uniform(-1.0, 1.0, centre.shape) for _ in range(count)]


def _attraction(model: CrawlerModel, eta_star: np.ndarray, rho: float | None, starts: list[np.ndarray]) -> Attraction:
    """Forward solutions of eq:reduced from ``starts``: distances to eta* at t = jT and the fitted rate.

    Paper: th:Massera_red (every solution converges to the cycle), th:attractor_viscous (exponentially).
    """
    expected = -math.log(rho) / model.T if rho is not None and 0.0 < rho < 1.0 else None
    cap = _attraction_periods_cap(model)
    runs = []
    spent = ""
    for y0 in starts:
        d0 = float(np.max(np.abs(y0 - eta_star)))
        if rho is not None and 0.0 < rho < 1.0:
            periods = math.ceil(math.log(ATTRACTION_TARGET / d0) / math.log(rho))
            periods = min(cap, max(MIN_ATTRACTION_PERIODS, periods))
        else:
            periods = cap
        times = model.T * np.arange(periods + 1)
        head = {"start": tuple(y0.tolist()), "periods": periods, "initial_distance": d0}
        if spent:
            # bounded work: an earlier start ran out of the evaluations of one integration, and the same
            # system from another start would too
            runs.append(AttractionRun(**head, completed=False, converged=False, reason=f"not run: {spent}"))
            continue
        try:
            tr = simulate(model, y0, (0.0, float(times[-1])), coords="reduced", t_eval=times, scale=_scale(model, y0))
        except BlowUp as exc:
            # computed dynamics, not a numerical failure: this solution does not approach the cycle
            runs.append(AttractionRun(**head, completed=True, converged=False, reason=exc.one_line(),
                                      final_distance=BLOWUP_NORM, distances=(d0,)))
            continue
        except IntegrationError as exc:
            runs.append(AttractionRun(**head, completed=False, converged=False, reason=exc.one_line()))
            if isinstance(exc, WorkBudgetSpent):
                spent = f"an earlier start spent the work budget of one integration ({exc.one_line()})"
            continue
        dist = np.max(np.abs(tr.y - eta_star[:, None]), axis=0)
        try:
            rate = fitted_rate(times, dist, floor=RATE_FLOOR)
        except IntegrationError:
            rate = None
        runs.append(AttractionRun(**head, completed=True, converged=bool(dist[-1] <= CONVERGED_ATOL),
                                  final_distance=float(dist[-1]), distances=tuple(dist.tolist()), fitted_rate=rate,
                                  rate_agrees=(None if rate is None or expected is None
                                               else bool(abs(rate - expected) <= RATE_RTOL * expected))))
    # a run that failed to integrate neither confirms nor contradicts attraction; nor does one cut short
    # by the period bound while still approaching the cycle (slow contraction, e.g. rho = 1 - 1e-4)
    def cut_short(r: AttractionRun) -> bool:
        return (r.completed and not r.converged and r.periods >= cap and r.fitted_rate is not None
                and r.fitted_rate > 0 and r.final_distance is not None and r.final_distance < r.initial_distance)

    all_ok: bool | None
    if any(r.completed and not r.converged and not cut_short(r) for r in runs):
        all_ok = False
    elif any(not r.completed or cut_short(r) for r in runs):
        all_ok = None
    else:
        all_ok = True
    return Attraction(computed=True, starts=len(starts), all_converge=all_ok, runs=tuple(runs), expected_rate=expected,
                      times_step=model.T)


def _uniqueness(model: CrawlerModel, eta_star: np.ndarray, starts: list[np.ndarray], tol: float) -> Uniqueness:
    """Newton shooting from ``starts``: each must return eta* within UNIQUE_ATOL.

    Paper: th:Massera_red (uniqueness of the periodic solution follows from the attraction).
    """
    if model.n > DENSE_MAX_N:
        return Uniqueness(computed=False, starts=0, unique=None,
                          reason=f"not computed: n = {model.n} > {DENSE_MAX_N}, and dense shooting integrates "
                                 f"(2n-1)^2 = {(2 * model.n - 1) ** 2} variational states per period (the memory "
                                 "and time bound of the uniqueness test)")
    runs = []
    unique: bool | None = True
    spent = ""
    for y0 in starts:
        start = tuple(y0.tolist())
        if spent:
            runs.append(UniquenessRun(start, found=False, reason=f"not run: {spent}"))
            unique = None if unique is not False else False
            continue
        try:
            orbit = newton_shooting(model, initial=y0, tol=tol)
        except IntegrationError as exc:
            runs.append(UniquenessRun(start, found=False, reason=exc.one_line()))
            unique = None if unique is not False else False
            if isinstance(exc, WorkBudgetSpent):
                spent = f"an earlier start spent the work budget of one integration ({exc.one_line()})"
            continue
        diff = float(np.max(np.abs(orbit.state0 - eta_star)))
        same = diff <= UNIQUE_ATOL
        runs.append(UniquenessRun(start, found=True, state0=tuple(orbit.state0.tolist()), distance_to_cycle=diff,
                                  same=same, iterations=orbit.iterations, warm_periods=orbit.warm_periods))
        if not same:
            unique = False
    return Uniqueness(computed=True, starts=len(starts), unique=unique, runs=tuple(runs))


def _horizon(model: CrawlerModel, treatment: str = "") -> HorizonRun:
    """HORIZON_PERIODS periods of eq:reduced from the model's initial state: max |z| per period, trend.

    ``treatment`` says how ``model``'s friction was altered (e.g. sign smoothed), "" when it is the user's.

    Paper: th:glob_existence (forward existence), ex:resonance (unbounded shape).
    """
    y0 = model.initial_reduced() if model.initial is not None else np.zeros(2 * model.n - 1)
    samples = HORIZON_PERIODS * GROWTH_SAMPLES + 1
    ts = np.linspace(0.0, HORIZON_PERIODS * model.T, samples)
    head = {"periods": HORIZON_PERIODS, "start": tuple(y0.tolist()),
            "start_is": "model initial state" if model.initial is not None else "rest state (zero)"}
    try:
        tr = simulate(model, y0, (0.0, float(ts[-1])), coords="reduced", t_eval=ts, scale=_scale(model, y0))
    except BlowUp as exc:
        return HorizonRun(**head, completed=False, reason=f"solutions grow like e^({exc.rate:.4g} t): {exc.one_line()}",
                          trend="blow-up", treatment=treatment)
    except IntegrationError as exc:
        return HorizonRun(**head, completed=False, reason=exc.one_line(), trend="blow-up or integration failure",
                          treatment=treatment)
    zmax = np.max(np.abs(tr.z), axis=0)
    per = [float(np.max(zmax[j * GROWTH_SAMPLES:(j + 1) * GROWTH_SAMPLES + 1])) for j in range(HORIZON_PERIODS)]
    per_arr = np.array(per)
    # slope of max|z| against the period index, after the first window (transient)
    idx = np.arange(GROWTH_WINDOW, HORIZON_PERIODS)
    slope = float(np.polyfit(idx, per_arr[idx], 1)[0])
    first = float(np.max(per_arr[GROWTH_WINDOW:2 * GROWTH_WINDOW]))
    last = float(np.max(per_arr[-GROWTH_WINDOW:]))
    ratio = last / first if first > 0 else (math.inf if last > 0 else 1.0)
    return HorizonRun(**head, completed=True, max_abs_z_per_period=tuple(per), slope_per_period=slope,
                      window_ratio=ratio, trend="growing" if ratio > GROWTH_FACTOR else "bounded",
                      final_max_abs_v=float(np.max(np.abs(tr.v[:, -1]))), treatment=treatment)


#: the attraction runs integrate at most this many block-periods (n x periods): 200 periods for
#: n <= 5, 40 periods at n = 1000 (each period of a 1000-block chain costs ~50 ms)
ATTRACTION_WORK = 40_000


def _attraction_periods_cap(model: CrawlerModel) -> int:
    """Periods of one attraction run at most: MAX_ATTRACTION_PERIODS, fewer for long chains (ATTRACTION_WORK)."""
    return max(MIN_ATTRACTION_PERIODS, min(MAX_ATTRACTION_PERIODS, ATTRACTION_WORK // model.n))


def _scale(model: CrawlerModel, y0: np.ndarray) -> float:
    """The size of the forcing and of the start: the blow-up test is relative to it (amplitude 1e299 is not growth)."""
    try:
        with np.errstate(all="ignore"):
            L = max(float(np.max(np.abs(model.L(t)))) for t in np.linspace(0.0, model.T, 9))
    except (ValueError, TypeError, ArithmeticError):
        L = 1.0
    size = max(1.0, L if math.isfinite(L) else 1.0, float(np.max(np.abs(y0))) if y0.size else 1.0)
    return size
