"""The checks of the claims of Section 6, "Time-dependent viscous friction" (sec:viscous), with Example ex:linear.

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s6_viscous`.
"""

from proofs_check.checks.certified.s6_viscous import (
    check_ex_linear_competent_certified,
    check_linear_homogeneous_certified,
)
from proofs_check.checks.numeric.s6_viscous import (
    check_ex_linear,
    check_ex_linear_competent,
    check_ex_linear_half_period,
    check_incomp,
)
from proofs_check.checks.properties.s6_viscous import check_prop_incomp
from proofs_check.checks.symbolic import s6_viscous as symbolic_viscous
from proofs_check.checks.symbolic.s6_viscous import (
    check_1card,
    check_baric_decomp,
    check_example,
    check_linear,
    check_linearsol,
    check_liouville,
    check_r_bound,
)
from proofs_check.claims.registry import Check, certified, numeric, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'eq:linear': (symbolic(check_linear),),
    'eq:linear_homogeneous': (symbolic(check_liouville), certified(check_linear_homogeneous_certified),),
    'eq:1card': (symbolic(check_1card),),
    'eq:baric_decomp': (symbolic(check_baric_decomp),),
    'stmt:r-bound': (symbolic(check_r_bound),),
    'eq:linearsol': (symbolic(check_linearsol),),
    'prop:incomp': (symbolic(symbolic_viscous.check_incomp), numeric(check_incomp), prop(check_prop_incomp),),
    'ex:linear': (numeric(check_ex_linear),),
    'eq:example': (symbolic(check_example),),
    'stmt:ex-linear-half-period': (symbolic(symbolic_viscous.check_ex_linear_half_period), numeric(check_ex_linear_half_period),),
    'stmt:ex-linear-competent': (certified(check_ex_linear_competent_certified), numeric(check_ex_linear_competent),),
}
