"""Which of the paper's hypotheses (A1)-(A6) a crawler model satisfies, and which results then apply.

- :mod:`.laws`: one friction law F_i: (A1)-(A4), (A4*) = hyp:Dfric and the Lipschitz constant C_f,
  each a certified :class:`LawFinding`, cached per law in :class:`LawFacts`.
- :mod:`.model`: one model: :func:`check_hypotheses` -> :class:`HypothesesReport` of
  :class:`HypothesisVerdict` (the per-law findings combined over the blocks, and (A5), eq:viscous,
  (A6) = hyp:stiffbody printed and corrected), and :func:`applicable_theorems`.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
"""

from proofs_check.hypotheses.laws import (
    BNB_TOL,
    COVER_BOXES,
    MAX_BOXES,
    MIN_WIDTH,
    SAMPLE_T,
    SAMPLE_V,
    SIMPLIFY_MAX_OPS,
    TAIL_R,
    WITNESS_MU,
    LawFacts,
    LawFinding,
)
from proofs_check.hypotheses.model import HypothesesReport, HypothesisVerdict, applicable_theorems, check_hypotheses

__all__ = [
    "check_hypotheses", "applicable_theorems", "HypothesesReport", "HypothesisVerdict", "LawFacts", "LawFinding",
    "TAIL_R", "BNB_TOL", "MAX_BOXES", "COVER_BOXES", "MIN_WIDTH", "SAMPLE_T", "SAMPLE_V", "WITNESS_MU",
    "SIMPLIFY_MAX_OPS",
]
