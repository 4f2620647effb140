"""Symbolic checks of Section 2 (sec:model): the model, its norms and hypotheses.

- :mod:`.witness`: judging a formula: zero or of one sign exactly, else a numeric witness (the other
  sections' checks use it too);
- :mod:`.equations`: the equations of motion: eq:Aenergy's gradient, its example A_sh = k I, eq:2n_system;
- :mod:`.norms`: the norms ||.||_M (stmt:norm-M) and ||.||_{A_sh} (hyp:A5);
- :mod:`.assumptions`: the masses (eq:massmatrix) and the friction hypotheses hyp:A4 (componentwise, with its
  consequences) and hyp:Dfric, weaker than it.

Paper: eq:massmatrix, stmt:norm-M, eqcrawl, hyp:A4, hyp:A5, eq:Aenergy, hyp:Dfric, eq:2n_system.
"""

from proofs_check.checks.symbolic.s2_model.assumptions import (
    check_A4_consequences,
    check_Dfric_weaker,
    check_massmatrix,
    mass_matrix_positive,
    monotone_sum_residual,
)
from proofs_check.checks.symbolic.s2_model.equations import (
    KI_ROWS,
    check_2n_system,
    check_aenergy,
    check_example_kI,
    decide_2n_system,
    decide_aenergy,
    decide_example_kI,
    energy,
    example_kI_holds,
    general_n_gradient,
    generic_row_gradient,
    gradient_matches,
    judged_gradient,
    judged_phi,
    printed_example_A,
    printed_example_l,
    two_n_system_residual,
)
from proofs_check.checks.symbolic.s2_model.norms import (
    cauchy_schwarz_spd,
    check_norm_Ash,
    check_norm_M,
    decide_norm,
    energy_reading,
    general_n_cauchy_schwarz,
    norm_axioms_counterexample,
    norm_from_form,
    quadratic_form,
    root_norm,
    weighted_lagrange_identity,
)
from proofs_check.checks.symbolic.s2_model.witness import WITNESS_DIGITS, WITNESS_TOL, sign_or_witness, zero_or_witness

__all__ = [
    "energy", "gradient_matches", "judged_gradient", "general_n_gradient", "decide_aenergy", "check_aenergy",
    "KI_ROWS", "printed_example_A", "printed_example_l", "generic_row_gradient", "example_kI_holds",
    "decide_example_kI", "check_example_kI", "two_n_system_residual", "judged_phi", "decide_2n_system",
    "check_2n_system", "WITNESS_DIGITS", "WITNESS_TOL", "zero_or_witness", "sign_or_witness", "quadratic_form",
    "norm_from_form", "norm_axioms_counterexample", "weighted_lagrange_identity", "root_norm", "cauchy_schwarz_spd",
    "decide_norm", "energy_reading", "general_n_cauchy_schwarz", "check_norm_M", "mass_matrix_positive", "check_massmatrix",
    "monotone_sum_residual", "check_A4_consequences", "check_Dfric_weaker", "check_norm_Ash",
]
