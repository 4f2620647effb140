"""The checks of the claims of Appendix A, "Proof of Theorem th:glob_existence" (sec:globalexistence).

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.sa_appendix`.
"""

from proofs_check.checks.properties.s2_model import check_prop_energy
from proofs_check.checks.symbolic.sa_appendix import (
    check_energy_identity,
    check_young_gronwall,
)
from proofs_check.claims.registry import Check, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'stmt:app-energy-identity': (symbolic(check_energy_identity), prop(check_prop_energy),),
    'stmt:app-gronwall': (symbolic(check_young_gronwall),),
}
