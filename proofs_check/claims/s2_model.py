"""The checks of the claims of Section 2, "A model of rectilinear crawling locomotion" (sec:model), in the paper's order.

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s2_model`.
"""

from proofs_check.checks.certified.s2_model import (
    check_paper_A1,
    check_paper_A2,
    check_paper_A3,
    check_paper_A4,
    check_paper_A5,
    check_paper_Dfric,
)
from proofs_check.checks.numeric.s2_model import check_glob_existence
from proofs_check.checks.properties.s2_model import check_prop_energy
from proofs_check.checks.symbolic.s2_model import (
    check_2n_system,
    check_A4_consequences,
    check_aenergy,
    check_Dfric_weaker,
    check_example_kI,
    check_massmatrix,
    check_norm_Ash,
    check_norm_M,
)
from proofs_check.claims.registry import Check, certified, numeric, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'eq:massmatrix': (symbolic(check_massmatrix),),
    'stmt:norm-M': (symbolic(check_norm_M),),
    'eqcrawl': (symbolic(check_2n_system),),
    'hyp:A1': (certified(check_paper_A1),),
    'hyp:A2': (certified(check_paper_A2),),
    'hyp:A3': (certified(check_paper_A3),),
    'hyp:A4': (symbolic(check_A4_consequences), certified(check_paper_A4),),
    'hyp:A5': (symbolic(check_norm_Ash), certified(check_paper_A5),),
    'eq:Aenergy': (symbolic(check_aenergy), symbolic(check_example_kI),),
    'th:glob_existence': (numeric(check_glob_existence), prop(check_prop_energy),),
    'hyp:Dfric': (symbolic(check_Dfric_weaker), certified(check_paper_Dfric),),
}
