"""Tests of proofs_check.checks.symbolic.existence and proofs_check.checks.symbolic.weakest."""

import sympy as sp

from proofs_check.checks.symbolic.s5_bound import (
    check_equal_masses_needed,
    check_weakest_stiff,
    delta_window,
    negative_definite_at,
)
from proofs_check.checks.symbolic.sa_appendix import (
    _dominates,
    check_energy_identity,
    check_young_gronwall,
    energy_identity_residual,
    energy_printed_norm,
    energy_root_norm,
)
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, statement
from proofs_check.results import Status

CFG = RunConfig()


def test_energy_identity():
    assert check_energy_identity(CFG).status is Status.HOLDS
    assert energy_identity_residual(2) == 0
    assert energy_identity_residual(2, energy_printed_norm) != 0
    half_off = lambda Mm, A, x: energy_root_norm(Mm, A, x) + (x.T * A * x)[0, 0] / 2   # 1/2 -> 1 on <Ax,x>
    assert energy_identity_residual(2, half_off) != 0


def test_young_gronwall_endpoint_misprint():
    v = check_young_gronwall(CFG, Judged(statement("stmt:app-gronwall")))
    assert v.status is Status.MISPRINT
    h, om = sp.symbols("h omega", positive=True)
    assert _dominates(sp.exp(om), sp.exp(h), h, om)
    assert not _dominates(sp.exp(om) / 2, sp.exp(h), h, om)


def test_weakest_stiff():
    v = check_weakest_stiff(CFG)
    assert v.status is Status.HOLDS
    assert negative_definite_at(delta_window() / 2)
    assert not negative_definite_at(2 * delta_window())


def test_equal_masses_needed():
    assert check_equal_masses_needed(CFG).status is Status.HOLDS
