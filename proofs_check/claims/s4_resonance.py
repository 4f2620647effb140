"""The checks of the claims of Section 4 from Example ex:resonance on: unbounded solutions under resonance, the remarks after it.

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s4_resonance`.
"""

from proofs_check.checks.certified.s4_resonance import check_nonresonant_certified, check_res_alpha_certified
from proofs_check.checks.numeric.s4_resonance import (
    check_nonresonant,
    check_resonance_bound,
    check_unbounded_minus,
    check_unbounded_plus,
)
from proofs_check.checks.symbolic.s4_resonance import (
    check_displacement,
    check_example2,
    check_res_alpha,
    check_res_bound,
    check_res_green,
    check_res_integral,
    check_res_osc,
    check_res_th,
)
from proofs_check.claims.registry import Check, certified, numeric, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'ex:resonance': (symbolic(check_res_th), numeric(check_unbounded_plus), numeric(check_unbounded_minus),),
    'eq:bound': (symbolic(check_res_alpha),),
    'eq:example2': (symbolic(check_example2),),
    'eq:res_osc': (symbolic(check_res_osc),),
    'eq:unboundedplus': (symbolic(check_res_th), numeric(check_unbounded_plus),),
    'eq:unboundedminus': (symbolic(check_res_th), numeric(check_unbounded_minus),),
    'stmt:res-green': (symbolic(check_res_green),),
    'stmt:res-integral': (symbolic(check_res_integral), symbolic(check_res_bound), numeric(check_resonance_bound),),
    'stmt:res-th': (symbolic(check_res_th),),
    'stmt:res-alpha': (symbolic(check_res_alpha), certified(check_res_alpha_certified),),
    'stmt:nonresonant': (numeric(check_nonresonant), certified(check_nonresonant_certified),),
    'rem:displacement': (symbolic(check_displacement),),
}
