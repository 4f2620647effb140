"""Symbolic checks of Section 6 (sec:viscous): the linear system, the barycentre, Example ex:linear.

- :mod:`.linear`: eq:linear, the reduced system for viscous friction, and Liouville's formula (eq:linear_homogeneous);
- :mod:`.barycentre`: the barycentre decomposition eq:baric_decomp and the barycentre's equation eq:1card;
- :mod:`.linearsol`: the barycentre velocity u' = -r u + b and its solution eq:linearsol, stmt:r-bound, prop:incomp;
- :mod:`.example`: Example ex:linear: eq:example's system and its half-period symmetry.

Paper: eq:linear, eq:linear_homogeneous, eq:1card, eq:baric_decomp, eq:linearsol, stmt:r-bound,
prop:incomp, ex:linear, eq:example.
"""

from proofs_check.checks.symbolic.s6_viscous.barycentre import (
    MTOT,
    SUMMAND_BARIC,
    Q_matrix,
    baric_decomp_failure,
    baric_decomp_holds,
    check_1card,
    check_baric_decomp,
    decide_1card,
    decide_baric_decomp,
    general_n_summand,
    one_card_residual,
    zero_with_total_mass,
)
from proofs_check.checks.symbolic.s6_viscous.example import (
    EXAMPLE_PARTS,
    STATE,
    check_ex_linear_half_period,
    check_example,
    decide_example,
    example_derived,
    example_forcing,
    example_printed,
    example_system,
    example_terms,
    maps_solutions,
)
from proofs_check.checks.symbolic.s6_viscous.linear import (
    check_linear,
    check_liouville,
    decide_linear,
    linear_residual,
    liouville_trace,
    viscous_coefficients,
)
from proofs_check.checks.symbolic.s6_viscous.linearsol import (
    check_incomp,
    check_linearsol,
    check_r_bound,
    decide_linearsol,
    decide_r_bound,
    linearsol_formula,
    linearsol_residual,
    r_bound_counterexample,
    relation_holds,
    u_equation_residual,
)

__all__ = [
    "viscous_coefficients", "linear_residual", "decide_linear", "check_linear", "liouville_trace", "check_liouville",
    "MTOT", "zero_with_total_mass", "Q_matrix", "baric_decomp_holds", "baric_decomp_failure", "SUMMAND_BARIC",
    "general_n_summand", "decide_baric_decomp", "check_baric_decomp", "one_card_residual", "decide_1card",
    "check_1card", "u_equation_residual", "linearsol_formula", "linearsol_residual", "decide_linearsol",
    "check_linearsol", "r_bound_counterexample", "relation_holds", "decide_r_bound", "check_r_bound", "check_incomp",
    "STATE", "EXAMPLE_PARTS", "example_derived", "example_terms", "example_forcing", "example_system",
    "example_printed", "maps_solutions", "decide_example", "check_example", "check_ex_linear_half_period",
]
