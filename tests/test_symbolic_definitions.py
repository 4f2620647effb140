"""Section 2's definitions and remarks (proofs_check.checks.symbolic.definitions): pass as printed, reject alterations."""

from __future__ import annotations

import sympy as sp

from proofs_check.checks.symbolic.s2_model import (
    check_A4_consequences,
    check_Dfric_weaker,
    check_massmatrix,
    check_norm_Ash,
    mass_matrix_positive,
    monotone_sum_residual,
)
from proofs_check.checks.symbolic.s4_resonance import check_displacement, displacement_residual
from proofs_check.checks.symbolic.s5_bound import check_initialvalue
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, statement
from proofs_check.results import Status

CFG = RunConfig(n_max=4)


def test_mass_matrix_is_positive_definite_only_for_positive_masses():
    # the model's own M (not a form built to equal sum m_i x_i^2): positive definite for m_i > 0,
    # and the same test rejects a chain with one non-positive mass
    from proofs_check.examples import ex_linear

    M = ex_linear().mass_matrix()
    x = sp.Matrix(sp.symbols("x1:3", real=True))
    assert sp.expand((x.T * M * x)[0, 0] - sum(m * xi**2 for m, xi in zip(ex_linear().masses, x))) == 0
    assert M.is_positive_definite
    assert not sp.diag(1, 0, 2).is_positive_definite and not sp.diag(1, -1, 2).is_positive_definite
    assert not mass_matrix_positive(3, sign=-1)
    assert check_massmatrix(CFG).status is Status.HOLDS


def test_A4_is_componentwise():
    assert monotone_sum_residual(4) == 0
    # what componentwise (A4) gives, on laws where it could fail: F_i(v) = mu v + c_i v^3 (c_i >= 0)
    # satisfies <F(v) - F(w), v - w> >= mu |v - w|^2 at every sampled pair; F_i(v) = v - v^3 does not
    import numpy as np

    rng = np.random.default_rng(0)
    v, w = rng.normal(size=(2, 500, 4)) * 2
    mu, c = 0.5, np.array([0.0, 1.0, 0.3, 2.0])

    def gap(F):
        return np.sum((F(v) - F(w)) * (v - w), axis=1) - mu * np.sum((v - w) ** 2, axis=1)

    assert np.all(gap(lambda u: mu * u + c * u**3) >= -1e-12)
    assert np.any(gap(lambda u: u - u**3) < 0)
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
    v = check_norm_Ash(CFG, Judged(statement("hyp:A5")))
    assert v.status is Status.MISPRINT
    assert r"\sqrt" in v.corrected and "homogeneity" in v.evidence
