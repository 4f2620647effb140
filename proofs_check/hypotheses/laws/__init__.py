"""Per-friction-law analysis: which of (A1)-(A4), (A4*) one law F_i satisfies, and its C_f.

- :mod:`.base`: the budgets and tolerances of the checks, :class:`LawFinding`, and the symbolic and
  interval helpers they share (is_zero, simplified, the structural Lipschitz certificate, box budgets);
- :mod:`.facts`: :class:`LawFacts`, the checks of one law, each a cached property.

For one friction law F(t, v) and period T, :class:`LawFacts` decides, by symbolic computation and
certified interval enclosures (:mod:`proofs_check.certified.interval`), never by sampling alone:

- hyp:A1   Caratheodory and T-periodic: F defined and continuous in v (``sign`` of a vanishing
           argument is the only source of jumps in the grammar; the jump is computed symbolically),
           F(t + T, v) - F(t, v) = 0 symbolically, else a certified non-zero difference, else undetermined;
- hyp:A2   locally Lipschitz in v uniformly in t: dF/dv (a.e.) bounded on every compact;
- hyp:A3   F(t, 0) = 0 symbolically;
- hyp:A4   strong monotonicity: mu_hat = inf dF/dv (equivalent for laws absolutely continuous in v)
           as a certified lower bound (branch and bound on [0, T] x [-R, R] and on the tail boxes
           [R, +inf], [-inf, -R] in extended interval arithmetic), a certified witness when it fails;
- hyp:Dfric (A4*) v F(t, v) >= 0;
- C_f = ess sup |dF/dv|, the global Lipschitz constant of hyp:stiffbody, as a certified upper bound.

Each answer is a :class:`LawFinding` (status, evidence, witness, constants), computed once per law
and cached; :mod:`proofs_check.hypotheses.model` combines the findings of the n blocks into the
verdicts on a model. Sampling is used only to find failure witnesses quickly; every witness is then
certified.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:stiffbody.
"""

from proofs_check.hypotheses.laws.base import (
    BNB_TOL,
    BOX_BUDGET_NODES,
    CHECK_SECONDS,
    COVER_BOXES,
    MAX_BOXES,
    MIN_BOX_BUDGET,
    MIN_WIDTH,
    SAMPLE_T,
    SAMPLE_V,
    SIMPLIFY_MAX_OPS,
    STRUCTURAL_TEXT,
    TAIL_R,
    WITNESS_MU,
    LawFinding,
    box_budget,
    budget_limit,
    fmt,
    is_zero,
    real_or_none,
    simplified,
    structurally_lipschitz,
)
from proofs_check.hypotheses.laws.facts import LawFacts

__all__ = [
    "TAIL_R", "BNB_TOL", "MAX_BOXES", "COVER_BOXES", "MIN_WIDTH", "SAMPLE_T", "SAMPLE_V", "WITNESS_MU",
    "SIMPLIFY_MAX_OPS", "CHECK_SECONDS", "BOX_BUDGET_NODES", "MIN_BOX_BUDGET", "STRUCTURAL_TEXT", "LawFinding", "fmt",
    "is_zero", "simplified", "real_or_none", "budget_limit", "structurally_lipschitz", "box_budget", "LawFacts",
]
