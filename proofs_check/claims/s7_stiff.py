"""The checks of the claims of Section 7, "Proof of Lemma lemma:stiff_dissip" (sec:stiff), in the paper's order.

Claim id -> its checks; the statements are data in :mod:`proofs_check.paper.s7_stiff`.
"""

from proofs_check.checks.certified.s7_stiff import (
    check_delta_cond_certified,
    check_eig_PPT_certified,
    check_lambda_min_B_certified,
)
from proofs_check.checks.properties.s7_stiff import check_prop_stiff_dotV
from proofs_check.checks.symbolic.s7_stiff import (
    check_B_symmetry,
    check_delta_cond,
    check_dotV,
    check_eig_PPT,
    check_lambda_min_B,
    check_Vcoerc,
    check_vsteep,
    check_z_second_order,
)
from proofs_check.checks.symbolic.s7_stiff_barycentre import (
    check_1card_bis,
    check_baric_bound,
    check_baric_dissip,
    check_stiff_beta,
)
from proofs_check.claims.registry import Check, certified, prop, symbolic

CHECKS: dict[str, tuple[Check, ...]] = {
    'eq:z_second_order': (symbolic(check_z_second_order),),
    'eq:delta_cond': (symbolic(check_delta_cond), certified(check_delta_cond_certified),),
    'stmt:eig-PPT': (symbolic(check_eig_PPT), certified(check_eig_PPT_certified),),
    'stmt:lambda-min-B': (symbolic(check_lambda_min_B), certified(check_lambda_min_B_certified),),
    'eq:Vcoerc': (symbolic(check_delta_cond), symbolic(check_B_symmetry), symbolic(check_Vcoerc),),
    'eq:dotV': (symbolic(check_dotV), symbolic(check_B_symmetry), prop(check_prop_stiff_dotV),),
    'eq:Vsteep': (symbolic(check_vsteep),),
    'eq:1card_bis': (symbolic(check_1card_bis),),
    'eq:baric_bound': (symbolic(check_baric_bound),),
    'eq:baric_dissip': (symbolic(check_baric_dissip),),
    'stmt:stiff-beta': (symbolic(check_stiff_beta),),
}
