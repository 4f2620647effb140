"""What the dynamics may compute for a model outside the hypotheses: :func:`dynamics_scope`.

No T-periodic solution is sought when F is not T-periodic or not locally Lipschitz (hyp:A1, hyp:A2);
a law whose only obstacle is a jump is smoothed for the forward runs (sign(g) -> tanh(g / SMOOTHING_EPS)).
:func:`gated_cycle_summary` is the cycle search behind that gate.

Paper: hyp:A1, hyp:A2, th:Massera_red.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from proofs_check.dynamics.gait import CycleSummary, cycle_summary
from proofs_check.dynamics.periodic import DEFAULT_TOL
from proofs_check.hypotheses.budget import MAX_DISTINCT_LAWS
from proofs_check.model import PERIODICITY_NOT_SHOWN, CrawlerModel

# ---------------------------------------------------------------------------------------------------
# what the dynamics may compute for a model outside the hypotheses


#: width of the smoothing sign(g) -> tanh(g / SMOOTHING_EPS) of discontinuous laws in forward runs:
#: a velocity scale far below the models' (|v| ~ 0.1-1) and a slope 1/eps = 100 that DOP853 still
#: resolves at ~100 steps per unit time
SMOOTHING_EPS = 1e-2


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


def friction_sign(laws: list[sp.Expr]) -> int:
    """+1 when sympy proves every law F(t, v) > 0 for all real t, v, -1 when it proves every one < 0,
    0 otherwise (undecided within the budget of each step, or of mixed sign).

    Paper: eq:reduced (summed: the total momentum changes by -sum F_i, the elastic forces cancel).
    """
    from proofs_check.hypotheses.budget import BudgetSpent, sympy_call

    signs = set()
    for expr in laws[:MAX_DISTINCT_LAWS]:
        try:
            positive = sympy_call(lambda e: e.is_positive, expr)
            negative = None if positive else sympy_call(lambda e: e.is_negative, expr)
        except BudgetSpent:
            return 0
        if positive:
            signs.add(1)
        elif negative:
            signs.add(-1)
        else:
            return 0
    return signs.pop() if len(signs) == 1 else 0


def dynamics_scope(model: CrawlerModel) -> DynamicsScope:
    """Which dynamics can be computed honestly for ``model`` (see :class:`DynamicsScope`): no cycle is
    sought where F is not T-periodic, where every friction force has one strict sign (no periodic
    solution exists: :func:`friction_sign`), or where F is not locally Lipschitz.

    Paper: hyp:A1, hyp:A2, eq:reduced.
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
    one_sign = friction_sign(distinct)
    if one_sign:
        word, trend = ("positive", "decreases") if one_sign > 0 else ("negative", "increases")
        return DynamicsScope(False, f"every friction force is {word} for all t and v, so the total momentum "
                                    f"sum_i m_i v_i strictly {trend} along every solution ((sum_i m_i v_i)' = "
                                    "-sum_i F_i(t, v_i): the elastic forces cancel, 1^T P^T = (P 1)^T = 0): no "
                                    "T-periodic solution of eq:reduced exists", model)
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
    summary = cycle_summary(model, tol=tol)
    unshown = periodicity_not_shown(model)
    if unshown and summary.found:
        import dataclasses

        summary = dataclasses.replace(summary, warnings=(*summary.warnings, unshown))
    return summary


def periodicity_not_shown(model: CrawlerModel) -> str:
    """Why the model is not shown to be T-periodic (its friction, or its rest lengths, checked only on a grid
    of times), or "" when it is: a cycle found is then a fixed point of the map over [0, T] from t = 0, and
    only an argument for F(t + T, v) = F(t, v) and L(t + T) = L(t) makes it a T-periodic gait (hyp:A1).

    Paper: hyp:A1, hyp:A5.
    """
    from proofs_check.hypotheses.model import law_facts
    from proofs_check.results import Status

    for expr in list(dict.fromkeys(law.expr for law in model.friction))[:MAX_DISTINCT_LAWS]:
        found = law_facts(expr, model.period).periodicity
        if found.status is Status.UNDETERMINED:
            return (f"F = {expr} is not shown to be T-periodic ({found.evidence}): the cycle is a fixed point of "
                    "the period map from t = 0 only, not shown to be a T-periodic gait (hyp:A1)")
    for field_name, how in (model.validation or {}).items():
        if field_name.startswith("rest_lengths") and f"T-periodic: {PERIODICITY_NOT_SHOWN}" in str(how):
            return ("the rest lengths are not shown to be T-periodic (checked on a grid of times only): the cycle is "
                    "a fixed point of the period map from t = 0 only, not shown to be a T-periodic gait (hyp:A5)")
    return ""
