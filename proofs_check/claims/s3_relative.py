"""The checks of the claims of Section 3, "Relative-periodic solutions in rectilinear locomotion" (sec:relative).

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s3_relative`.
"""

from proofs_check.checks.numeric.s3_relative import (
    check_reconstruction,
    check_relative_periodic,
)
from proofs_check.checks.numeric.s4_massera import check_massera_loc
from proofs_check.checks.symbolic import s3_relative as symbolic_relative
from proofs_check.checks.symbolic.s2_model import check_2n_system
from proofs_check.checks.symbolic.s3_relative import check_reduced, check_symmetryaction
from proofs_check.claims.registry import Check, numeric, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'eq:2n_system': (symbolic(check_2n_system),),
    'eq:symmetryaction': (symbolic(check_symmetryaction),),
    'eq:reduced': (symbolic(check_reduced),),
    'def:relativeperiodic': (numeric(check_relative_periodic),),
    'lemma:reconst': (symbolic(symbolic_relative.check_reconstruction), numeric(check_reconstruction),),
    'eq:reconstruction': (symbolic(symbolic_relative.check_reconstruction), numeric(check_reconstruction),),
    'def:asympt_gait': (numeric(check_massera_loc),),
    'eq:conv_shape': (numeric(check_massera_loc),),
    'eq:conv_vel': (numeric(check_massera_loc),),
}
