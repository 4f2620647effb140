"""Section 2's definitions and remarks (proofs_check.checks.symbolic.definitions): pass as printed, reject alterations."""

from __future__ import annotations

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic.bound import check_initialvalue
from proofs_check.checks.symbolic.model import check_A4_consequences, check_Dfric_weaker, check_massmatrix, check_norm_Ash, mass_matrix_positive, monotone_sum_residual
from proofs_check.checks.symbolic.resonance import check_displacement, displacement_residual

CFG = RunConfig(n_max=4)


def test_mass_matrix_is_positive_definite_only_for_positive_masses():
    assert mass_matrix_positive(3)
    assert not mass_matrix_positive(3, sign=-1)
    assert check_massmatrix(CFG).status is Status.HOLDS


def test_A4_is_componentwise():
    assert monotone_sum_residual(4) == 0
    assert check_A4_consequences(CFG).status is Status.HOLDS


def test_Dfric_is_weaker_than_A4():
    v = check_Dfric_weaker(CFG)
    assert v.status is Status.HOLDS and "-> 0" in v.evidence


def test_displacement_remark_and_a_wrong_sign():
    assert all(e == 0 for e in displacement_residual(3))
    assert any(sp.simplify(e) != 0 for e in displacement_residual(3, sign=-1))
    assert check_displacement(CFG).status is Status.HOLDS


def test_reduced_state_dimension():
    assert check_initialvalue(CFG).status is Status.HOLDS


def test_norm_of_Ash_is_misprinted_and_corrected():
    v = check_norm_Ash(CFG)
    assert v.status is Status.MISPRINT
    assert r"\sqrt" in v.corrected and "homogeneity" in v.evidence
