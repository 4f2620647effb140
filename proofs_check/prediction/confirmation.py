"""Which predictions the computed dynamics confirm, and :func:`predict_and_confirm`, which computes them all.

Each result of the paper gets ``confirmed``: True from the computations, False only when the
computed dynamics contradict its prediction (a cycle that does not attract, a second cycle, a nonzero
geometric phase), or None ("undetermined") with the reason when they cannot decide; a numerical
failure is never evidence against a theorem. A result whose hypotheses do not hold gets
``confirmed = None`` and, separately, ``observed``.

Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from proofs_check.config import DEFAULT_SEED
from proofs_check.dynamics.gait import CycleSummary
from proofs_check.dynamics.periodic import DEFAULT_TOL
from proofs_check.dynamics.simulate import work_account
from proofs_check.hypotheses import applicable_theorems, check_hypotheses
from proofs_check.model import CrawlerModel
from proofs_check.prediction.records import (
    Attraction,
    Confirmation,
    HorizonRun,
    Prediction,
    TheoremPrediction,
    Uniqueness,
)
from proofs_check.prediction.runs import (
    ATTRACTION_STARTS,
    CONVERGED_ATOL,
    GROWTH_FACTOR,
    GROWTH_WINDOW,
    HORIZON_PERIODS,
    RATE_FLOOR,
    RATE_RTOL,
    UNIQUE_ATOL,
    UNIQUENESS_STARTS,
    _attraction,
    _horizon,
    _random_starts,
    _uniqueness,
)
from proofs_check.prediction.scope import dynamics_scope, gated_cycle_summary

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


def predict_and_confirm(model: CrawlerModel, *, tol: float = DEFAULT_TOL, seed: int = DEFAULT_SEED) -> Prediction:
    """Hypotheses, applicable results, and the numerical confirmation of each prediction for ``model``.

    ``tol``: accuracy of the cycle (max norm); ``seed``: of the random starts (attraction, uniqueness).

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, th:attractor_viscous,
    th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
    """
    report = check_hypotheses(model)
    applicable = applicable_theorems(model, report)
    scope = dynamics_scope(model)
    with work_account():  # the integrations below share one count of work (MAX_COMMAND_EVALUATIONS)
        return _predicted(model, report, applicable, scope, tol=tol, seed=seed)


def _predicted(model: CrawlerModel, report, applicable, scope, *, tol: float, seed: int) -> Prediction:
    """predict_and_confirm's runs, inside its work account."""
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
