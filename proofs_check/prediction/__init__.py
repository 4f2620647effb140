"""What the paper predicts for a crawler model, and whether the dynamics confirms it.

- :mod:`.records`: the results as typed data (runs, :class:`Attraction`, :class:`Uniqueness`,
  :class:`HorizonRun`, :class:`TheoremPrediction`, :class:`Prediction`), with their JSON round trip;
- :mod:`.runs`: the computations: forward runs for attraction, shooting for uniqueness, the horizon run;
- :mod:`.scope`: what the numerics may compute for a model outside the hypotheses (:func:`dynamics_scope`,
  :func:`gated_cycle_summary`);
- :mod:`.confirmation`: which predictions the computed dynamics confirm, and :func:`predict_and_confirm`.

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

from proofs_check.prediction.confirmation import (
    ATTRACTOR_PREDICTION,
    GEOMETRIC_PHASE_ATOL,
    _observe,
    predict_and_confirm,
)
from proofs_check.prediction.records import (
    Attraction,
    AttractionRun,
    Confirmation,
    HorizonRun,
    Prediction,
    TheoremPrediction,
    Uniqueness,
    UniquenessRun,
)
from proofs_check.prediction.runs import (
    ATTRACTION_STARTS,
    ATTRACTION_TARGET,
    ATTRACTION_WORK,
    CONVERGED_ATOL,
    GROWTH_FACTOR,
    GROWTH_SAMPLES,
    GROWTH_WINDOW,
    HORIZON_PERIODS,
    MAX_ATTRACTION_PERIODS,
    MIN_ATTRACTION_PERIODS,
    RATE_FLOOR,
    RATE_RTOL,
    UNIQUE_ATOL,
    UNIQUENESS_STARTS,
    _attraction,
    _uniqueness,
)
from proofs_check.prediction.scope import SMOOTHING_EPS, DynamicsScope, dynamics_scope, gated_cycle_summary

__all__ = [
    "ATTRACTION_STARTS", "UNIQUENESS_STARTS", "CONVERGED_ATOL", "ATTRACTION_TARGET", "MIN_ATTRACTION_PERIODS",
    "MAX_ATTRACTION_PERIODS", "UNIQUE_ATOL", "RATE_RTOL", "RATE_FLOOR", "HORIZON_PERIODS", "GROWTH_SAMPLES",
    "GROWTH_WINDOW", "GROWTH_FACTOR", "GEOMETRIC_PHASE_ATOL", "ATTRACTOR_PREDICTION", "AttractionRun", "Attraction",
    "UniquenessRun", "Uniqueness", "HorizonRun", "Confirmation", "TheoremPrediction", "Prediction", "SMOOTHING_EPS",
    "ATTRACTION_WORK", "DynamicsScope", "dynamics_scope", "gated_cycle_summary", "predict_and_confirm",
]
