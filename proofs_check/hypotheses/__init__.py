"""Which of the paper's hypotheses (A1)-(A6) a crawler model satisfies.

Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4, hyp:Dfric, hyp:A5, eq:viscous, hyp:stiffbody.
"""

from proofs_check.hypotheses.model import *  # noqa: F401,F403  (split into laws/model next)
