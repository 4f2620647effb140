"""Symbolic checks of Section 7 (sec:stiff): the spectrum of PP^T, V and its derivative.

- :mod:`.spectra`: the eigenvalues of P P^T (stmt:eig-PPT), lambda_min(B) (stmt:lambda-min-B) and the symmetry of B;
- :mod:`.shape`: the shape equation eq:z_second_order, and the symbols of the section's computations;
- :mod:`.dotv`: V' (eq:dotV): its computation, the term estimates and their coefficients, and eq:Vsteep;
- :mod:`.lyapunov`: the Lyapunov function V: positivity (Schur) and the conditions on delta of eq:delta_cond.

The barycentre part (eq:1card_bis, eq:baric_dissip, stmt:stiff-beta, eq:baric_bound) is in
:mod:`~proofs_check.checks.symbolic.s7_stiff_barycentre`.

Paper: eq:z_second_order, stmt:eig-PPT, stmt:lambda-min-B, eq:delta_cond, eq:Vcoerc, eq:dotV, eq:Vsteep,
lemma:stiff_dissip.
"""

from proofs_check.checks.symbolic.inequalities import (
    constant_sign,  # imported from here by checks/certified/s7_stiff.py
)
from proofs_check.checks.symbolic.s7_stiff.dotv import (
    CHAIN_RULE_MAX_N,
    V_expr,
    X,
    Y,
    check_dotV,
    check_vsteep,
    decide_dotV,
    dotV_attained,
    dotV_coefficients,
    dotV_derivation_failures,
    dotV_majorant,
    first_coefficient,
    printed_dotV,
    psi_dot_identity_residual,
    second_coefficient,
    vdot_first_line_residual,
    vdot_last_lines_residual,
)
from proofs_check.checks.symbolic.s7_stiff.lyapunov import (
    V_matrix,
    check_delta_cond,
    check_Vcoerc,
    decide_delta_bounds,
    delta_lemmas,
    delta_statement,
    first_bound,
    pair_bounds_positivity,
    schur_identity_holds,
)
from proofs_check.checks.symbolic.s7_stiff.shape import (
    C1,
    CF,
    DELTA,
    LAM,
    MBAR,
    MU,
    SYMBOLIC_ASH_MAX_N,
    K,
    check_z_second_order,
    decide_z_second_order,
    f_of,
    z_second_order_residual,
    z_second_order_rows,
)
from proofs_check.checks.symbolic.s7_stiff.spectra import (
    MP_DIGITS,
    MP_TOL,
    PPT,
    EigFormula,
    check_B_symmetry,
    check_eig_PPT,
    check_lambda_min_B,
    decide_eigenvalues,
    decide_lambda_bound,
    eig_formula_holds,
    eigenvector_rows,
    general_n_eigen,
    general_n_theta,
    lambda_bound_holds,
    lambda_min_kI,
    quadratic_form_counterexample,
    true_eig,
)

__all__ = [
    "EigFormula", "MP_DIGITS", "MP_TOL", "true_eig", "PPT", "eig_formula_holds", "eigenvector_rows", "general_n_eigen",
    "general_n_theta", "decide_eigenvalues", "check_eig_PPT", "lambda_min_kI", "lambda_bound_holds",
    "decide_lambda_bound", "quadratic_form_counterexample", "check_lambda_min_B", "check_B_symmetry", "MU", "MBAR",
    "K", "CF", "DELTA", "LAM", "C1", "X", "Y", "CHAIN_RULE_MAX_N", "SYMBOLIC_ASH_MAX_N", "f_of", "z_second_order_rows",
    "z_second_order_residual", "decide_z_second_order", "check_z_second_order", "V_matrix", "schur_identity_holds",
    "pair_bounds_positivity", "first_bound", "delta_lemmas", "decide_delta_bounds", "first_coefficient",
    "second_coefficient", "delta_statement", "check_delta_cond", "check_Vcoerc", "V_expr", "vdot_first_line_residual",
    "vdot_last_lines_residual", "psi_dot_identity_residual", "dotV_majorant", "dotV_coefficients", "printed_dotV",
    "dotV_attained", "dotV_derivation_failures", "decide_dotV", "check_dotV", "check_vsteep",
]
