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

Each result of the paper then gets ``confirmed``: True from these computations, False only when the
computed dynamics contradict its prediction (a cycle that does not attract, a second cycle, a nonzero
geometric phase), or None ("undetermined") with the reason when they cannot decide: a theorem whose
premise, one bounded solution, was not exhibited, or a numerical failure (an integration that fails
or overflows, a cycle search that does not converge), which is never evidence against a theorem.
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
from proofs_check.dynamics.gait import CycleSummary, cycle_summary, fitted_rate
from proofs_check.hypotheses import HypothesesReport, applicable_theorems, check_hypotheses
from proofs_check.hypotheses.budget import MAX_DISTINCT_LAWS
from proofs_check.model import CrawlerModel
from proofs_check.results import to_json_value
from proofs_check.dynamics.periodic import DEFAULT_TOL, DENSE_MAX_N, newton_shooting
from proofs_check.dynamics.simulate import BLOWUP_NORM, BlowUp, simulate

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


# ---------------------------------------------------------------------------------------------------
# the results, as typed data


def _float(x: Any) -> float | None:
    """A float read back from JSON: the strings "NaN", "Infinity", "-Infinity" of to_json_value as floats."""
    if x is None or isinstance(x, bool):
        return x
    if isinstance(x, str):
        return {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}[x]
    return float(x)


@dataclass(frozen=True)
class AttractionRun:
    """One forward solution of eq:reduced from ``start``, sampled at t = jT, j = 0..periods.

    ``completed`` False: the integration failed (``reason``), which decides nothing. Completed:
    ``distances`` |eta(jT) - eta*|_inf shape (periods+1,), ``final_distance`` the last of them,
    ``converged`` = final_distance <= CONVERGED_ATOL, ``fitted_rate`` (None when too few distances
    lie above RATE_FLOOR) and ``rate_agrees`` with Floquet's -log(rho)/T (None when either is missing).
    """

    start: tuple[float, ...]
    periods: int
    initial_distance: float
    completed: bool
    converged: bool
    reason: str = ""
    final_distance: float | None = None
    distances: tuple[float, ...] = ()
    fitted_rate: float | None = None
    rate_agrees: bool | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"start": list(self.start), "periods": self.periods,
                               "initial_distance": self.initial_distance, "completed": self.completed,
                               "converged": self.converged}
        if not self.completed:
            out["reason"] = self.reason
            return out
        out.update(final_distance=self.final_distance, distances=list(self.distances), fitted_rate=self.fitted_rate,
                   rate_agrees=self.rate_agrees)
        return out

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> AttractionRun:
        return cls(start=tuple(d["start"]), periods=d["periods"], initial_distance=_float(d["initial_distance"]),
                   completed=d["completed"], converged=d["converged"], reason=d.get("reason", ""),
                   final_distance=_float(d.get("final_distance")),
                   distances=tuple(_float(x) for x in d.get("distances", ())),
                   fitted_rate=_float(d.get("fitted_rate")), rate_agrees=d.get("rate_agrees"))


@dataclass(frozen=True)
class Attraction:
    """Forward solutions from ``starts`` seeded random starts (th:Massera_red, th:attractor_viscous).

    ``all_converge``: True when every run completed and converged, False when a completed run did
    not converge (the computed dynamics contradict attraction), None when some runs failed to
    integrate and none contradicts, or when nothing was computed (``computed`` False, ``reason``).
    """

    computed: bool
    starts: int
    all_converge: bool | None
    runs: tuple[AttractionRun, ...] = ()
    expected_rate: float | None = None
    times_step: float | None = None
    reason: str = ""

    @property
    def converged_count(self) -> int:
        return sum(1 for r in self.runs if r.converged)

    @property
    def failed_count(self) -> int:
        """Runs whose integration failed (numerical failures, not evidence either way)."""
        return sum(1 for r in self.runs if not r.completed)

    def to_dict(self) -> dict[str, Any]:
        runs = [r.to_dict() for r in self.runs]
        if not self.computed:
            return {"computed": False, "reason": self.reason, "starts": self.starts, "all_converge": self.all_converge,
                    "runs": runs}
        return {"computed": True, "starts": self.starts, "all_converge": self.all_converge,
                "expected_rate": self.expected_rate, "runs": runs, "times_step": self.times_step}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Attraction:
        return cls(computed=d["computed"], starts=d["starts"], all_converge=d["all_converge"],
                   runs=tuple(AttractionRun.from_dict(r) for r in d["runs"]), expected_rate=_float(d.get("expected_rate")),
                   times_step=_float(d.get("times_step")), reason=d.get("reason", ""))


@dataclass(frozen=True)
class UniquenessRun:
    """Newton shooting from ``start``: ``found`` (else ``reason``), the ``state0`` it returned, its
    ``distance_to_cycle`` |eta0 - eta*|_inf, ``same`` = distance <= UNIQUE_ATOL."""

    start: tuple[float, ...]
    found: bool
    reason: str = ""
    state0: tuple[float, ...] | None = None
    distance_to_cycle: float | None = None
    same: bool | None = None
    iterations: int | None = None
    warm_periods: int | None = None

    def to_dict(self) -> dict[str, Any]:
        if not self.found:
            return {"start": list(self.start), "found": False, "reason": self.reason}
        assert self.state0 is not None
        return {"start": list(self.start), "found": True, "state0": list(self.state0),
                "distance_to_cycle": self.distance_to_cycle, "same": self.same, "iterations": self.iterations,
                "warm_periods": self.warm_periods}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> UniquenessRun:
        return cls(start=tuple(d["start"]), found=d["found"], reason=d.get("reason", ""),
                   state0=tuple(d["state0"]) if "state0" in d else None,
                   distance_to_cycle=_float(d.get("distance_to_cycle")), same=d.get("same"),
                   iterations=d.get("iterations"), warm_periods=d.get("warm_periods"))


@dataclass(frozen=True)
class Uniqueness:
    """Newton shooting from ``starts`` other seeded starts (th:Massera_red: the cycle is unique).

    ``unique``: False when a run found another cycle, None when some run did not converge (and none
    found another) or nothing was computed, True otherwise.
    """

    computed: bool
    starts: int
    unique: bool | None
    runs: tuple[UniquenessRun, ...] = ()
    reason: str = ""

    @property
    def same_count(self) -> int:
        return sum(1 for r in self.runs if r.same)

    def to_dict(self) -> dict[str, Any]:
        runs = [r.to_dict() for r in self.runs]
        if not self.computed:
            return {"computed": False, "reason": self.reason, "starts": self.starts, "unique": self.unique, "runs": runs}
        return {"computed": True, "starts": self.starts, "unique": self.unique, "runs": runs}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Uniqueness:
        return cls(computed=d["computed"], starts=d["starts"], unique=d["unique"],
                   runs=tuple(UniquenessRun.from_dict(r) for r in d["runs"]), reason=d.get("reason", ""))


@dataclass(frozen=True)
class HorizonRun:
    """HORIZON_PERIODS periods of eq:reduced from ``start`` (``start_is`` says which state that is).

    ``completed`` False: the integration failed (``reason``). Completed: ``max_abs_z_per_period``
    shape (periods,), its ``slope_per_period`` after the transient, ``window_ratio`` last/first
    window, ``trend`` "growing" or "bounded", ``final_max_abs_v`` |v(end)|_inf.
    """

    periods: int
    start: tuple[float, ...]
    start_is: str
    completed: bool
    trend: str
    reason: str = ""
    max_abs_z_per_period: tuple[float, ...] = ()
    slope_per_period: float | None = None
    window_ratio: float | None = None
    final_max_abs_v: float | None = None
    #: how the right-hand side was treated when it is not the model's own ("" = as given), e.g. the
    #: smoothing of sign(v) for a law outside hyp:A1
    treatment: str = ""

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"periods": self.periods, "start": list(self.start), "start_is": self.start_is}
        if self.treatment:
            out["treatment"] = self.treatment
        if not self.completed:
            out.update(completed=False, reason=self.reason, trend=self.trend)
            return out
        out.update(completed=True, max_abs_z_per_period=list(self.max_abs_z_per_period),
                   slope_per_period=self.slope_per_period, window_ratio=self.window_ratio, trend=self.trend,
                   final_max_abs_v=self.final_max_abs_v)
        return out

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> HorizonRun:
        return cls(periods=d["periods"], start=tuple(d["start"]), start_is=d["start_is"], completed=d["completed"],
                   trend=d["trend"], reason=d.get("reason", ""),
                   max_abs_z_per_period=tuple(_float(x) for x in d.get("max_abs_z_per_period", ())),
                   slope_per_period=_float(d.get("slope_per_period")), window_ratio=_float(d.get("window_ratio")),
                   final_max_abs_v=_float(d.get("final_max_abs_v")), treatment=d.get("treatment", ""))


#: the value of ``confirmed`` / ``observed``: True, False (the computed dynamics contradict), None (undetermined)
Confirmation = bool | None


@dataclass(frozen=True)
class TheoremPrediction:
    """One result of the paper for this model: whether it applies, what it predicts, and whether the
    computed dynamics confirm it.

    ``applies`` "yes", "no" or "undetermined"; ``needs`` its hypotheses, ``missing`` those that do not
    hold, ``statuses`` the status of each need; ``a6`` (stiff-body results: which (A6) holds) and
    ``note``, or None. ``observed``: whether the conclusion holds numerically (True, False when the
    computed dynamics contradict it, None when undetermined, e.g. a numerical failure), with
    ``observed_evidence``. ``confirmed`` = ``observed`` when the result applies, else None;
    ``evidence`` says why.
    """

    id: str
    applies: str
    needs: tuple[str, ...]
    missing: tuple[str, ...]
    statuses: dict[str, str]
    predicts: str
    observed: Confirmation
    observed_evidence: str
    confirmed: Confirmation
    evidence: str
    a6: dict[str, str] | None = None
    note: str | None = None
    #: where the result applies but its published proof has a gap this model falls into (the theorem's
    #: conclusion is then not covered by the paper; the numerics are evidence, not the theorem)
    proof_gap: str | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"id": self.id, "applies": self.applies, "needs": list(self.needs),
                               "missing": list(self.missing), "statuses": dict(self.statuses), "predicts": self.predicts}
        if self.a6 is not None:
            out["a6"] = dict(self.a6)
        if self.note is not None:
            out["note"] = self.note
        if self.proof_gap is not None:
            out["proof_gap"] = self.proof_gap
        out.update(observed=self.observed, observed_evidence=self.observed_evidence, confirmed=self.confirmed,
                   evidence=self.evidence)
        return out

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TheoremPrediction:
        return cls(id=d["id"], applies=d["applies"], needs=tuple(d["needs"]), missing=tuple(d["missing"]),
                   statuses=dict(d["statuses"]), predicts=d["predicts"], observed=d["observed"],
                   observed_evidence=d["observed_evidence"], confirmed=d["confirmed"], evidence=d["evidence"],
                   a6=d.get("a6"), note=d.get("note"), proof_gap=d.get("proof_gap"))


@dataclass(frozen=True)
class Prediction:
    """The hypotheses, the applicable results with their confirmation, and the computed limit behaviour.

    ``theorems``: one :class:`TheoremPrediction` per result of the paper; ``cycle``: the
    :class:`~proofs_check.dynamics.gait.CycleSummary`; ``attraction``, ``uniqueness``, ``growth``
    (the horizon run): the computations of the module docstring; ``tolerances``: every threshold
    used, with why.
    """

    model: str
    seed: int
    hypotheses: HypothesesReport
    theorems: tuple[TheoremPrediction, ...]
    cycle: CycleSummary
    attraction: Attraction
    uniqueness: Uniqueness
    growth: HorizonRun
    tolerances: dict[str, str]

    def theorem(self, tid: str) -> TheoremPrediction:
        """The prediction of result ``tid``; KeyError when the paper has no such result."""
        for t in self.theorems:
            if t.id == tid:
                return t
        raise KeyError(tid)

    def to_dict(self) -> dict[str, Any]:
        """JSON data (numbers, strings, booleans, null, lists, dicts only; non-finite floats as the
        strings "NaN", "Infinity", "-Infinity", by :func:`proofs_check.results.to_json_value`)."""
        return to_json_value({
            "model": self.model, "seed": self.seed, "hypotheses": self.hypotheses.to_dict(),
            "theorems": [t.to_dict() for t in self.theorems], "cycle": self.cycle.to_dict(),
            "attraction": self.attraction.to_dict(), "uniqueness": self.uniqueness.to_dict(),
            "growth": self.growth.to_dict(), "tolerances": self.tolerances,
        })

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Prediction:
        """The prediction written by :meth:`to_dict` (model.json's ``prediction``)."""
        return cls(model=d["model"], seed=d["seed"], hypotheses=HypothesesReport.from_dict(d["hypotheses"]),
                   theorems=tuple(TheoremPrediction.from_dict(t) for t in d["theorems"]),
                   cycle=CycleSummary.from_dict(d["cycle"]), attraction=Attraction.from_dict(d["attraction"]),
                   uniqueness=Uniqueness.from_dict(d["uniqueness"]), growth=HorizonRun.from_dict(d["growth"]),
                   tolerances=dict(d["tolerances"]))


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
    for y0 in starts:
        d0 = float(np.max(np.abs(y0 - eta_star)))
        if rho is not None and 0.0 < rho < 1.0:
            periods = math.ceil(math.log(ATTRACTION_TARGET / d0) / math.log(rho))
            periods = min(cap, max(MIN_ATTRACTION_PERIODS, periods))
        else:
            periods = cap
        times = model.T * np.arange(periods + 1)
        head = {"start": tuple(y0.tolist()), "periods": periods, "initial_distance": d0}
        try:
            tr = simulate(model, y0, (0.0, float(times[-1])), coords="reduced", t_eval=times, scale=_scale(model, y0))
        except BlowUp as exc:
            # computed dynamics, not a numerical failure: this solution does not approach the cycle
            runs.append(AttractionRun(**head, completed=True, converged=False, reason=exc.one_line(),
                                      final_distance=BLOWUP_NORM, distances=(d0,)))
            continue
        except IntegrationError as exc:
            runs.append(AttractionRun(**head, completed=False, converged=False, reason=exc.one_line()))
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
    for y0 in starts:
        start = tuple(y0.tolist())
        try:
            orbit = newton_shooting(model, initial=y0, tol=tol)
        except IntegrationError as exc:
            runs.append(UniquenessRun(start, found=False, reason=exc.one_line()))
            unique = None if unique is not False else False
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


# ---------------------------------------------------------------------------------------------------
# which predictions are confirmed: False only when the computed dynamics contradict the prediction;
# a numerical failure (an integration that fails, a cycle search that does not converge) is None


def _no_cycle(cycle: CycleSummary) -> str:
    return ("undetermined: no periodic solution found, the cycle search failed for a numerical reason: "
            f"{cycle.reason}")


def _attractor_observed(cycle: CycleSummary, attraction: Attraction, uniqueness: Uniqueness) -> tuple[Confirmation, str]:
    """(observed, evidence) for "a unique globally attracting cycle of eq:reduced", the cycle found."""
    rho = cycle.spectral_radius
    parts = [f"cycle found ({cycle.method}), spectral radius rho = {rho:.6g}" if rho is not None
             else "cycle found, spectral radius not computed"]
    ok: Confirmation = True
    if rho is None:
        ok = None
    elif not rho < 1.0:
        ok = False
        parts.append("rho >= 1: the cycle is not asymptotically stable")
    parts.append(f"{attraction.converged_count}/{attraction.starts} forward solutions converge to it "
                 f"(|eta(jT) - eta*| <= {CONVERGED_ATOL:g})")
    if attraction.all_converge is False:
        ok = False
    elif attraction.all_converge is None and ok is True:
        ok = None
        parts.append(f"{attraction.failed_count} forward integrations failed, so attraction is not decided")
    u = uniqueness.unique
    parts.append(f"{uniqueness.same_count}/{uniqueness.starts} shooting starts return it (within {UNIQUE_ATOL:g})")
    if u is False:
        ok = False
    elif u is None and ok is True:
        ok = None
        parts.append("some shooting runs did not converge, so uniqueness is not decided")
    return ok, "; ".join(parts)


def _observe(tid: str, cycle: CycleSummary, attraction: Attraction, uniqueness: Uniqueness,
             horizon: HorizonRun) -> tuple[Confirmation, str]:
    """Whether the conclusion of result ``tid`` holds for the computed dynamics: (True/False/None, evidence)."""
    if tid == "th:glob_existence":
        if horizon.completed:
            return True, f"the forward solution from the {horizon.start_is} exists on [0, {horizon.periods} T]"
        return None, f"undetermined: the forward integration failed for a numerical reason: {horizon.reason}"
    if tid in _UNCONDITIONAL_ATTRACTOR:
        if not cycle.found:
            if horizon.trend == "blow-up":
                return False, f"no periodic solution found and the horizon run blows up ({horizon.reason}): {cycle.reason}"
            if horizon.completed and horizon.trend == "growing":
                # computed dynamics, not a numerical failure: the shape keeps growing (cf. ex:resonance)
                return False, (f"no periodic solution found and the horizon run grows (max |z| over the last "
                               f"window / the first: {horizon.window_ratio:.6g}): {cycle.reason}")
            return None, _no_cycle(cycle)
        return _attractor_observed(cycle, attraction, uniqueness)
    if tid in _CONDITIONAL_ATTRACTOR:
        if not cycle.found:
            if horizon.trend == "growing" or not horizon.completed:
                return None, ("the premise (one bounded solution) is not exhibited: no cycle found and the "
                              f"horizon run is {horizon.trend}; the theorem then predicts nothing")
            return None, "the horizon run stays bounded, but " + _no_cycle(cycle)
        return _attractor_observed(cycle, attraction, uniqueness)
    if tid in _CONTRACTION or tid == "lemma:stiff_dissip":
        if not cycle.found:
            return None, "no bounded reference solution was found, so convergence of solutions to each other is not tested"
        what = ("so they converge to each other" if tid in _CONTRACTION
                else "so they enter every neighbourhood of the cycle, a compact absorbing set")
        evidence = f"{attraction.converged_count}/{attraction.starts} forward solutions converge to the cycle, {what}"
        if attraction.all_converge is None:
            evidence += f"; {attraction.failed_count} forward integrations failed, so this is undetermined"
        return attraction.all_converge, evidence
    if tid == "prop:incomp":
        if not cycle.found or cycle.geometric_phase is None:
            return None, "no cycle found, so no geometric phase"
        assert cycle.state0 is not None
        g = float(cycle.geometric_phase)
        scale = max(1.0, float(np.max(np.abs(cycle.state0.array()))))
        ok = abs(g) <= GEOMETRIC_PHASE_ATOL * scale
        return ok, f"geometric phase g* = {g:.6g}, threshold {GEOMETRIC_PHASE_ATOL:g} * {scale:.6g}"
    return None, f"no numerical test of {tid}'s conclusion is implemented"


def _theorem_entries(applicable: list[dict[str, Any]], cycle: CycleSummary, attraction: Attraction,
                     uniqueness: Uniqueness, horizon: HorizonRun) -> tuple[TheoremPrediction, ...]:
    out = []
    for entry in applicable:
        tid = entry["id"]
        observed, evidence = _observe(tid, cycle, attraction, uniqueness, horizon)
        predicts = entry["predicts"]
        if tid in _CONDITIONAL_ATTRACTOR + _UNCONDITIONAL_ATTRACTOR:
            predicts = ATTRACTOR_PREDICTION + f" ({entry['predicts']})"
        if entry["applies"] == "yes" and observed is False and horizon.trend == "blow-up":
            # the hypotheses exclude unbounded growth: a run past the bound is a numerical failure here
            confirmed, why = None, ("undetermined: the horizon run exceeded the growth bound, which the hypotheses "
                                    f"exclude, so the numerics failed ({horizon.reason})")
        elif entry["applies"] == "yes":
            confirmed, why = observed, evidence
        else:
            missing = ", ".join(entry["missing"])
            confirmed = None
            why = (f"not applicable ({entry['applies']}: {missing}); the conclusion observed "
                   f"numerically: {observed} ({evidence})")
        out.append(TheoremPrediction(id=tid, applies=entry["applies"], needs=tuple(entry["needs"]),
                                     missing=tuple(entry["missing"]), statuses=dict(entry["statuses"]),
                                     predicts=predicts, observed=observed, observed_evidence=evidence,
                                     confirmed=confirmed, evidence=why, a6=entry.get("a6"), note=entry.get("note"),
                                     proof_gap=entry.get("proof_gap")))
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


# ---------------------------------------------------------------------------------------------------
# what the dynamics may compute for a model outside the hypotheses


#: width of the smoothing sign(g) -> tanh(g / SMOOTHING_EPS) of discontinuous laws in forward runs:
#: a velocity scale far below the models' (|v| ~ 0.1-1) and a slope 1/eps = 100 that DOP853 still
#: resolves at ~100 steps per unit time
SMOOTHING_EPS = 1e-2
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


@dataclass(frozen=True)
class DynamicsScope:
    """What the numerics may compute for a model, read off the per-law checks of hyp:A1 and hyp:A2.

    ``cycle`` False: no T-periodic solution is sought (``cycle_reason`` says why: F not T-periodic, or
    not locally Lipschitz so that the period map is not differentiable and Newton / Floquet do not
    apply). ``forward_model`` is the model the forward runs integrate: the model itself, or with each
    sign(g) replaced by tanh(g / SMOOTHING_EPS) (and Heaviside likewise) when a jump is the only
    obstacle, stated in ``treatment``.

    Paper: hyp:A1, hyp:A2 (what the existence theory and the numerics need).
    """

    cycle: bool
    cycle_reason: str
    forward_model: CrawlerModel
    treatment: str = ""


def _smoothed(expr: Any) -> Any:
    import sympy as sp

    return expr.replace(sp.sign, lambda g: sp.tanh(g / sp.Float(SMOOTHING_EPS))) \
        .replace(sp.Heaviside, lambda g, *_: (1 + sp.tanh(g / sp.Float(SMOOTHING_EPS))) / 2)


def dynamics_scope(model: CrawlerModel) -> DynamicsScope:
    """Which dynamics can be computed honestly for ``model`` (see :class:`DynamicsScope`).

    Paper: hyp:A1, hyp:A2.
    """
    import dataclasses

    from proofs_check.friction import FrictionLaw
    from proofs_check.hypotheses.model import law_facts
    from proofs_check.results import Status

    distinct = list(dict.fromkeys(law.expr for law in model.friction))
    for j, expr in enumerate(distinct):
        if j >= MAX_DISTINCT_LAWS:  # the remaining laws are not checked
            break
        per = law_facts(expr, model.period).periodicity
        if per.status is Status.FAILS:
            return DynamicsScope(False, f"F = {expr} is not T-periodic in t (hyp:A1 fails: {per.evidence}): the "
                                        "period map is not one fixed map, there is no T-periodic gait to seek",
                                 model)
    rough = []
    for expr in distinct[:MAX_DISTINCT_LAWS]:
        facts = law_facts(expr, model.period)
        for finding in (facts.continuity, facts.local_lipschitz):
            if finding.status is Status.FAILS:
                rough.append((expr, finding))
                break
    if not rough:
        return DynamicsScope(True, "", model)
    expr, finding = rough[0]
    reason = (f"F = {expr} is not locally Lipschitz in v (hyp:A1/hyp:A2 fail: {finding.evidence}): the period map "
              "is not differentiable, so Newton shooting, harmonic balance and Floquet multipliers do not apply")
    import sympy as sp

    jumps_only = all(e.has(sp.sign, sp.Heaviside) for e, _ in rough)
    if jumps_only:
        smooth = [_smoothed(law.expr) for law in model.friction]
        if all(law_facts(e, model.period).continuity.status is Status.HOLDS for e in dict.fromkeys(smooth)):
            fm = dataclasses.replace(model, friction=tuple(FrictionLaw(e) for e in smooth))
            return DynamicsScope(False, reason, fm,
                                 f"smoothed: sign(g) replaced by tanh(g/{SMOOTHING_EPS:g}) (and Heaviside(g) by "
                                 f"(1 + tanh(g/{SMOOTHING_EPS:g}))/2) in the forward run; a regularisation of the "
                                 "discontinuous law, not the law itself")
    return DynamicsScope(False, reason, model,
                         "as given: the forward run integrates the law where it is defined and stops where it is not")


def gated_cycle_summary(model: CrawlerModel, *, tol: float = DEFAULT_TOL,
                        scope: DynamicsScope | None = None) -> CycleSummary:
    """The cycle of ``model`` (``cycle_summary``), or found = False with the reason when none can be
    sought (F not T-periodic, or not locally Lipschitz: :func:`dynamics_scope`).

    Paper: hyp:A1, hyp:A2, th:Massera_red.
    """
    scope = dynamics_scope(model) if scope is None else scope
    if not scope.cycle:
        return CycleSummary(model=model.name, n=model.n, period=model.T, found=False, reason=scope.cycle_reason)
    return cycle_summary(model, tol=tol)


def predict_and_confirm(model: CrawlerModel, *, tol: float = DEFAULT_TOL, seed: int = DEFAULT_SEED) -> Prediction:
    """Hypotheses, applicable results, and the numerical confirmation of each prediction for ``model``.

    ``tol``: accuracy of the cycle (max norm); ``seed``: of the random starts (attraction, uniqueness).

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, th:attractor_viscous,
    th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
    """
    report = check_hypotheses(model)
    applicable = applicable_theorems(model, report)
    scope = dynamics_scope(model)
    cycle = gated_cycle_summary(model, tol=tol, scope=scope)
    rng = np.random.default_rng(seed)
    horizon = _horizon(scope.forward_model, scope.treatment)
    if cycle.found:
        assert cycle.state0 is not None
        eta_star = cycle.state0.array()
        attraction = _attraction(model, eta_star, cycle.spectral_radius, _random_starts(rng, eta_star, ATTRACTION_STARTS))
        uniqueness = _uniqueness(model, eta_star, _random_starts(rng, eta_star, UNIQUENESS_STARTS), tol)
    else:
        why = "no cycle found, nothing to converge to"
        attraction = Attraction(computed=False, starts=0, all_converge=None, reason=why)
        uniqueness = Uniqueness(computed=False, starts=0, unique=None, reason=why)
    theorems = _theorem_entries(applicable, cycle, attraction, uniqueness, horizon)
    return Prediction(model=model.name, seed=seed, hypotheses=report, theorems=theorems, cycle=cycle,
                      attraction=attraction, uniqueness=uniqueness, growth=horizon, tolerances=_tolerances(tol))
