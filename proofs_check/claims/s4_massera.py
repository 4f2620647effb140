"""The checks of the claims of Section 4, "A Massera-type Theorem" (sec:massera), up to Example ex:resonance (s4_resonance.py).

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s4_massera`.
"""

from proofs_check.checks.certified.s4_massera import (
    check_cubic_periodic_orbit_certified,
    check_massera_red_instance_certified,
)
from proofs_check.checks.numeric.s4_massera import (
    check_contraction,
    check_contraction_lip,
    check_massera_loc,
    check_massera_red,
)
from proofs_check.checks.properties.s4_massera import check_prop_contraction
from proofs_check.checks.symbolic.s4_massera import (
    check_contrazione_lip_refs,
    check_conv_integral,
    check_dotE,
    check_integral_est,
    check_massera_loc_space,
    check_psi_bound,
)
from proofs_check.claims.registry import Check, certified, numeric, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'th:Massera_red': (certified(check_cubic_periodic_orbit_certified), numeric(check_massera_red),
                       certified(check_massera_red_instance_certified),),
    'cor:Massera_loc': (numeric(check_massera_loc), symbolic(check_massera_loc_space),),
    'th:contrazione': (numeric(check_contraction), prop(check_prop_contraction),),
    'eq:convform': (numeric(check_contraction),),
    'eq:convelo': (numeric(check_contraction),),
    'eq:defE': (symbolic(check_dotE),),
    'eq:dotE': (symbolic(check_dotE),),
    'eq:deriv1': (symbolic(check_dotE),),
    'eq:dotEb': (symbolic(check_dotE),),
    'stmt:psi-bound': (symbolic(check_psi_bound),),
    'eq:doublereduced': (symbolic(check_conv_integral),),
    'eq:shape_comp_conv': (symbolic(check_conv_integral),),
    'eq:conv_integral': (symbolic(check_conv_integral),),
    'eq:F_estimate': (symbolic(check_conv_integral),),
    'eq:integral_est': (symbolic(check_integral_est),),
    'cor:contrazione_lip': (numeric(check_contraction_lip), symbolic(check_contrazione_lip_refs),),
}
