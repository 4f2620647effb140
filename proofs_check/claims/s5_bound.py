"""The checks of the claims of Section 5, "Existence of a limit relative-periodic behaviour" (sec:bound).

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s5_bound`.
"""

from proofs_check.checks.certified.s5_bound import (
    check_attractor_viscous_certified,
    check_stiffbody_certified,
    check_viscous_remarks,
)
from proofs_check.checks.numeric.s5_bound import (
    check_attractor_stiff,
    check_attractor_viscous,
    check_weaker_A6_numeric,
)
from proofs_check.checks.properties.s5_bound import (
    check_prop_stiff_dissipative,
    check_prop_viscous,
)
from proofs_check.checks.properties.s7_stiff import check_prop_stiff_dotV
from proofs_check.checks.symbolic.s5_bound import (
    check_equal_masses_needed,
    check_initialvalue,
    check_stiffbody,
    check_weakest_stiff,
)
from proofs_check.checks.symbolic.s7_stiff import check_B_symmetry, check_vsteep
from proofs_check.claims.registry import Check, certified, numeric, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'th:attractor_viscous': (certified(check_attractor_viscous_certified), numeric(check_attractor_viscous), prop(check_prop_viscous),),
    'eq:viscous': (certified(check_viscous_remarks),),
    'hyp:stiffbody': (symbolic(check_stiffbody), certified(check_stiffbody_certified), symbolic(check_weakest_stiff), symbolic(check_equal_masses_needed), numeric(check_weaker_A6_numeric),),
    'th:attractor_stiff': (numeric(check_attractor_stiff), prop(check_prop_stiff_dissipative),),
    'lemma:stiff_dissip': (symbolic(check_B_symmetry), symbolic(check_vsteep), prop(check_prop_stiff_dotV), prop(check_prop_stiff_dissipative),),
    'eq:initialvalue': (symbolic(check_initialvalue),),
}
