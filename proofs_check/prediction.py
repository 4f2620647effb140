"""What the paper predicts for a crawler model, and whether the dynamics confirms it.

:func:`predict_and_confirm` decides the hypotheses (proofs_check.hypotheses), lists the results that
apply, and then, independently of which apply, computes the limit behaviour with the dynamics engine:

- the cycle: the T-periodic solution of eq:reduced with its Floquet multipliers and gait
  (:func:`proofs_check.dynamics.gait.cycle_summary`);
- attraction: forward solutions of eq:reduced from ATTRACTION_STARTS seeded random starts, sampled at
  t = jT; converged when |eta(jT) - eta*|_inf <= CONVERGED_ATOL, with the fitted exponential rate set
  beside Floquet's -log(rho)/T;
- uniqueness: Newton shooting from UNIQUENESS_STARTS other seeded starts must return eta* within
  UNIQUE_ATOL;
- the horizon run: HORIZON_PERIODS periods from the model's initial state (zero when none), with
  max |z| per period and its trend (the growth report when no cycle is found, cf. ex:resonance).

Each result of the paper then gets ``confirmed``: True or False from these computations, or None with
the reason when they cannot decide (a theorem whose premise, one bounded solution, was not exhibited).
A result whose hypotheses do not hold gets ``confirmed = None`` and, separately, ``observed``: whether
its conclusion nevertheless holds numerically for this model.

Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check.config import DEFAULT_SEED
from proofs_check.errors import IntegrationError
from proofs_check.dynamics.gait import cycle_summary, fitted_rate
from proofs_check.hypotheses import HypothesesReport, applicable_theorems, check_hypotheses
from proofs_check.model import CrawlerModel
from proofs_check.results import to_json_value
from proofs_check.dynamics.periodic import DEFAULT_TOL, newton_shooting
from proofs_check.dynamics.simulate import simulate

#: forward solutions tested for attraction, and shooting starts tested for uniqueness (the brief's 3)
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
#: the horizon run of th:glob_existence and of the growth report: ~40 periods (the brief's), sampled
#: GROWTH_SAMPLES times per period for max |z| per period
HORIZON_PERIODS = 40
GROWTH_SAMPLES = 64
#: the trend is "growing" when max |z| over the last GROWTH_WINDOW periods exceeds GROWTH_FACTOR times
#: that over the first window after the transient (linear resonant growth, cf. ex:resonance, gives
#: a factor ~3 over 40 periods; a bounded solution gives ~1)
GROWTH_WINDOW = 10
GROWTH_FACTOR = 1.5
#: |g*| <= GEOMETRIC_PHASE_ATOL * scale counts as zero geometric phase (prop:incomp); scale =
#: max(1, |eta*|_inf); the gait's x*(T) - x*(0) is integrated at rtol 1e-12 over one period, so a
#: competent gait (|g*| ~ 1e-3 .. 1) is four or more orders above the threshold
GEOMETRIC_PHASE_ATOL = 1e-8

#: the results whose conclusion is "a unique globally attracting cycle of eq:reduced"; the first two
#: are conditional on one bounded solution (so without one they predict nothing), the others are not
_CONDITIONAL_ATTRACTOR = ("th:Massera_red", "cor:Massera_loc")
_UNCONDITIONAL_ATTRACTOR = ("th:attractor_viscous", "th:attractor_stiff")
_CONTRACTION = ("th:contrazione", "cor:contrazione_lip")
ATTRACTOR_PREDICTION = "a unique globally attracting cycle of the reduced system"


@dataclass(frozen=True)
class Prediction:
    """The hypotheses, the applicable results with their confirmation, and the computed limit behaviour.

    ``theorems``: one dict per result of the paper (id, applies, needs, missing, predicts, confirmed,
    evidence, observed, observed_evidence); ``cycle``: cycle_summary's dict; ``attraction``,
    ``uniqueness``, ``growth`` (the horizon run): the computations of the module docstring;
    ``tolerances``: every threshold used, with why.
    """

    model: str
    seed: int
    hypotheses: HypothesesReport
    theorems: tuple[dict[str, Any], ...]
    cycle: dict[str, Any]
    attraction: dict[str, Any]
    uniqueness: dict[str, Any]
    growth: dict[str, Any]
    tolerances: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        """JSON data (numbers, strings, booleans, null, lists, dicts only; non-finite floats as the
        strings "NaN", "Infinity", "-Infinity", by :func:`proofs_check.results.to_json_value`)."""
        return to_json_value({
            "model": self.model, "seed": self.seed, "hypotheses": self.hypotheses.to_dict(),
            "theorems": list(self.theorems), "cycle": self.cycle, "attraction": self.attraction,
            "uniqueness": self.uniqueness, "growth": self.growth, "tolerances": self.tolerances,
        })


# ---------------------------------------------------------------------------------------------------
# the computations


def _cycle_state(cycle: dict[str, Any]) -> np.ndarray:
    return np.array(cycle["state0"]["z"] + cycle["state0"]["v"], dtype=float)


def _random_starts(rng: np.random.Generator, centre: np.ndarray, count: int) -> list[np.ndarray]:
    """``count`` starts centre + s U(-1, 1)^d with s = 1 + |centre|_inf: O(1) away from the cycle, on
    the scale of the cycle itself, so that attraction is tested beyond the linearisation."""
    s = 1.0 + float(np.max(np.abs(centre)))
    return [centre + s * rng.uniform(-1.0, 1.0, centre.shape) for _ in range(count)]


def _attraction(model: CrawlerModel, eta_star: np.ndarray, rho: float | None,
                starts: list[np.ndarray]) -> dict[str, Any]:
    """Forward solutions of eq:reduced from ``starts``: distances to eta* at t = jT and the fitted rate.

    Paper: th:Massera_red (every solution converges to the cycle), th:attractor_viscous (exponentially).
    """
    expected = -math.log(rho) / model.T if rho is not None and 0.0 < rho < 1.0 else None
    runs, all_ok = [], True
    for k, y0 in enumerate(starts):
        d0 = float(np.max(np.abs(y0 - eta_star)))
        if rho is not None and 0.0 < rho < 1.0:
            periods = math.ceil(math.log(ATTRACTION_TARGET / d0) / math.log(rho))
            periods = min(MAX_ATTRACTION_PERIODS, max(MIN_ATTRACTION_PERIODS, periods))
        else:
            periods = MAX_ATTRACTION_PERIODS
        times = model.T * np.arange(periods + 1)
        run: dict[str, Any] = {"start": y0.tolist(), "periods": periods, "initial_distance": d0}
        try:
            tr = simulate(model, y0, (0.0, float(times[-1])), coords="reduced", t_eval=times)
        except IntegrationError as exc:
            run.update(completed=False, converged=False, reason=exc.one_line())
            runs.append(run)
            all_ok = False
            continue
        dist = np.max(np.abs(tr.y - eta_star[:, None]), axis=0)
        try:
            rate = fitted_rate(times, dist, floor=RATE_FLOOR)
        except IntegrationError:
            rate = None
        converged = bool(dist[-1] <= CONVERGED_ATOL)
        run.update(completed=True, converged=converged, final_distance=float(dist[-1]),
                   distances=dist.tolist(), fitted_rate=rate,
                   rate_agrees=(None if rate is None or expected is None
                                else bool(abs(rate - expected) <= RATE_RTOL * expected)))
        all_ok = all_ok and converged
        runs.append(run)
    return {"computed": True, "starts": len(starts), "all_converge": all_ok, "expected_rate": expected,
            "runs": runs, "times_step": model.T}


def _uniqueness(model: CrawlerModel, eta_star: np.ndarray, starts: list[np.ndarray], tol: float) -> dict[str, Any]:
    """Newton shooting from ``starts``: each must return eta* within UNIQUE_ATOL.

    Paper: th:Massera_red (uniqueness of the periodic solution follows from the attraction).
    """
    runs, unique = [], True
    for y0 in starts:
        run: dict[str, Any] = {"start": y0.tolist()}
        try:
            orbit = newton_shooting(model, initial=y0, tol=tol)
        except IntegrationError as exc:
            run.update(found=False, reason=exc.one_line())
            unique = None if unique is not False else False
            runs.append(run)
            continue
        diff = float(np.max(np.abs(orbit.state0 - eta_star)))
        same = diff <= UNIQUE_ATOL
        run.update(found=True, state0=orbit.state0.tolist(), distance_to_cycle=diff, same=same,
                   iterations=orbit.iterations, warm_periods=orbit.warm_periods)
        if not same:
            unique = False
        runs.append(run)
    return {"computed": True, "starts": len(starts), "unique": unique, "runs": runs}


def _horizon(model: CrawlerModel) -> dict[str, Any]:
    """HORIZON_PERIODS periods of eq:reduced from the model's initial state: max |z| per period, trend.

    Paper: th:glob_existence (forward existence), ex:resonance (unbounded shape).
    """
    y0 = model.initial_reduced() if model.initial is not None else np.zeros(2 * model.n - 1)
    samples = HORIZON_PERIODS * GROWTH_SAMPLES + 1
    ts = np.linspace(0.0, HORIZON_PERIODS * model.T, samples)
    out: dict[str, Any] = {"periods": HORIZON_PERIODS, "start": y0.tolist(),
                           "start_is": "model initial state" if model.initial is not None else "rest state (zero)"}
    try:
        tr = simulate(model, y0, (0.0, float(ts[-1])), coords="reduced", t_eval=ts)
    except IntegrationError as exc:
        out.update(completed=False, reason=exc.one_line(), trend="blow-up or integration failure")
        return out
    zmax = np.max(np.abs(tr.z), axis=0)
    per = [float(np.max(zmax[j * GROWTH_SAMPLES:(j + 1) * GROWTH_SAMPLES + 1])) for j in range(HORIZON_PERIODS)]
    per_arr = np.array(per)
    # slope of max|z| against the period index, after the first window (transient)
    idx = np.arange(GROWTH_WINDOW, HORIZON_PERIODS)
    slope = float(np.polyfit(idx, per_arr[idx], 1)[0])
    first = float(np.max(per_arr[GROWTH_WINDOW:2 * GROWTH_WINDOW]))
    last = float(np.max(per_arr[-GROWTH_WINDOW:]))
    ratio = last / first if first > 0 else (math.inf if last > 0 else 1.0)
    out.update(completed=True, max_abs_z_per_period=per, slope_per_period=slope, window_ratio=ratio,
               trend="growing" if ratio > GROWTH_FACTOR else "bounded",
               final_max_abs_v=float(np.max(np.abs(tr.v[:, -1]))))
    return out


# ---------------------------------------------------------------------------------------------------
# which predictions are confirmed


def _attractor_observed(cycle: dict, attraction: dict, uniqueness: dict) -> tuple[bool | None, str]:
    """(observed, evidence) for "a unique globally attracting cycle of eq:reduced"."""
    if not cycle.get("found"):
        return False, f"no periodic solution found: {cycle.get('reason', '')}"
    rho = cycle.get("spectral_radius")
    parts = [f"cycle found ({cycle.get('method')}), spectral radius rho = {rho:.6g}" if rho is not None
             else "cycle found, spectral radius not computed"]
    ok: bool | None = True
    if rho is None:
        ok = None
    elif not rho < 1.0:
        ok = False
        parts.append("rho >= 1: the cycle is not asymptotically stable")
    n_conv = sum(1 for r in attraction["runs"] if r.get("converged"))
    parts.append(f"{n_conv}/{attraction['starts']} forward solutions converge to it "
                 f"(|eta(jT) - eta*| <= {CONVERGED_ATOL:g})")
    if not attraction["all_converge"]:
        ok = False
    u = uniqueness["unique"]
    n_same = sum(1 for r in uniqueness["runs"] if r.get("same"))
    parts.append(f"{n_same}/{uniqueness['starts']} shooting starts return it (within {UNIQUE_ATOL:g})")
    if u is False:
        ok = False
    elif u is None and ok is True:
        ok = None
        parts.append("some shooting runs did not converge, so uniqueness is not decided")
    return ok, "; ".join(parts)


def _observe(tid: str, cycle: dict, attraction: dict, uniqueness: dict, horizon: dict) -> tuple[bool | None, str]:
    """Whether the conclusion of result ``tid`` holds for the computed dynamics: (True/False/None, evidence)."""
    if tid == "th:glob_existence":
        if horizon["completed"]:
            return True, f"the forward solution from the {horizon['start_is']} exists on [0, {horizon['periods']} T]"
        return False, f"the forward integration failed: {horizon['reason']}"
    if tid in _UNCONDITIONAL_ATTRACTOR:
        return _attractor_observed(cycle, attraction, uniqueness)
    if tid in _CONDITIONAL_ATTRACTOR:
        if not cycle.get("found"):
            if horizon.get("trend") == "growing" or not horizon["completed"]:
                return None, ("the premise (one bounded solution) is not exhibited: no cycle found and the "
                              f"horizon run is {horizon.get('trend')}; the theorem then predicts nothing")
            return False, f"the horizon run stays bounded but no periodic solution was found: {cycle.get('reason', '')}"
        return _attractor_observed(cycle, attraction, uniqueness)
    if tid in _CONTRACTION or tid == "lemma:stiff_dissip":
        if not cycle.get("found"):
            return None, "no bounded reference solution was found, so convergence of solutions to each other is not tested"
        n_conv = sum(1 for r in attraction["runs"] if r.get("converged"))
        ok = attraction["all_converge"]
        what = ("so they converge to each other" if tid in _CONTRACTION
                else "so they enter every neighbourhood of the cycle, a compact absorbing set")
        return ok, f"{n_conv}/{attraction['starts']} forward solutions converge to the cycle, {what}"
    if tid == "prop:incomp":
        if not cycle.get("found"):
            return None, "no cycle found, so no geometric phase"
        g = float(cycle["geometric_phase"])
        scale = max(1.0, float(np.max(np.abs(_cycle_state(cycle)))))
        ok = abs(g) <= GEOMETRIC_PHASE_ATOL * scale
        return ok, f"geometric phase g* = {g:.6g}, threshold {GEOMETRIC_PHASE_ATOL:g} * {scale:.6g}"
    return None, f"no numerical test of {tid}'s conclusion is implemented"


def _theorem_entries(applicable: list[dict], cycle: dict, attraction: dict, uniqueness: dict,
                     horizon: dict) -> tuple[dict[str, Any], ...]:
    out = []
    for entry in applicable:
        tid = entry["id"]
        observed, evidence = _observe(tid, cycle, attraction, uniqueness, horizon)
        e = dict(entry)
        if tid in _CONDITIONAL_ATTRACTOR + _UNCONDITIONAL_ATTRACTOR:
            e["predicts"] = ATTRACTOR_PREDICTION + f" ({entry['predicts']})"
        e["observed"], e["observed_evidence"] = observed, evidence
        if entry["applies"] == "yes":
            e["confirmed"], e["evidence"] = observed, evidence
        else:
            missing = ", ".join(entry["missing"])
            e["confirmed"] = None
            e["evidence"] = (f"not applicable ({entry['applies']}: {missing}); the conclusion observed "
                             f"numerically: {observed} ({evidence})")
        out.append(e)
    return tuple(out)


def _tolerances(tol: float) -> dict[str, str]:
    return {
        "cycle": f"|eta0 - eta*|_inf <= {tol:g} (Newton-correction estimate of the true error)",
        "converged": f"|eta(jT) - eta*|_inf <= {CONVERGED_ATOL:g}: four orders above the cycle's accuracy and "
                     "the integration error (rtol = atol = 1e-12) over the run",
        "unique": f"two cycles agree when |eta_a - eta_b|_inf <= {UNIQUE_ATOL:g}: two orders above the solvers' "
                  "error estimates",
        "rate": f"fitted rate within {RATE_RTOL:g} (relative) of -log(rho)/T, distances above {RATE_FLOOR:g} only",
        "growth": f"'growing' when max |z| over the last {GROWTH_WINDOW} of {HORIZON_PERIODS} periods exceeds "
                  f"{GROWTH_FACTOR:g} x that over periods {GROWTH_WINDOW}..{2 * GROWTH_WINDOW - 1}",
        "geometric_phase": f"|g*| <= {GEOMETRIC_PHASE_ATOL:g} * max(1, |eta*|_inf) counts as zero (one period "
                           "integrated at rtol 1e-12)",
    }


def predict_and_confirm(model: CrawlerModel, *, tol: float = DEFAULT_TOL, seed: int = DEFAULT_SEED) -> Prediction:
    """Hypotheses, applicable results, and the numerical confirmation of each prediction for ``model``.

    ``tol``: accuracy of the cycle (max norm); ``seed``: of the random starts (attraction, uniqueness).

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, th:attractor_viscous,
    th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
    """
    report = check_hypotheses(model)
    applicable = applicable_theorems(model, report)
    cycle = cycle_summary(model, tol=tol)
    rng = np.random.default_rng(seed)
    horizon = _horizon(model)
    if cycle.get("found"):
        eta_star = _cycle_state(cycle)
        rho = cycle.get("spectral_radius")
        attraction = _attraction(model, eta_star, rho, _random_starts(rng, eta_star, ATTRACTION_STARTS))
        uniqueness = _uniqueness(model, eta_star, _random_starts(rng, eta_star, UNIQUENESS_STARTS), tol)
    else:
        why = "no cycle found, nothing to converge to"
        attraction = {"computed": False, "reason": why, "starts": 0, "all_converge": None, "runs": []}
        uniqueness = {"computed": False, "reason": why, "starts": 0, "unique": None, "runs": []}
    theorems = _theorem_entries(applicable, cycle, attraction, uniqueness, horizon)
    return Prediction(model=model.name, seed=seed, hypotheses=report, theorems=theorems, cycle=cycle,
                      attraction=attraction, uniqueness=uniqueness, growth=horizon, tolerances=_tolerances(tol))
