"""The results of :func:`~proofs_check.prediction.predict_and_confirm` as typed data, with their JSON round trip.

:class:`AttractionRun` / :class:`Attraction` (forward solutions), :class:`UniquenessRun` /
:class:`Uniqueness` (Newton shooting), :class:`HorizonRun` (the horizon run), :class:`TheoremPrediction`
(one result of the paper for one model) and :class:`Prediction` (all of them); ``to_dict`` writes
JSON data and ``from_dict`` reads it back.

Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from proofs_check.dynamics.gait import CycleSummary
from proofs_check.hypotheses import HypothesesReport
from proofs_check.results import to_json_value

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
