"""Tests of proofs_check.checks.symbolic.existence and proofs_check.checks.symbolic.weakest."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic import existence as e
from proofs_check.checks.symbolic import weakest as w

CFG = RunConfig()


def test_energy_identity():
    assert e.check_energy_identity(CFG).status is Status.HOLDS
    assert e.energy_identity_residual(2) == 0
    assert e.energy_identity_residual(2, e.energy_printed_norm) != 0
    half_off = lambda Mm, A, x: e.energy_root_norm(Mm, A, x) + (x.T * A * x)[0, 0] / 2   # 1/2 -> 1 on <Ax,x>
    assert e.energy_identity_residual(2, half_off) != 0


def test_young_gronwall_endpoint_misprint():
    v = e.check_young_gronwall(CFG)
    assert v.status is Status.MISPRINT
    h, om = sp.symbols("h omega", positive=True)
    assert e._dominates(sp.exp(om), sp.exp(h), h, om)
    assert not e._dominates(sp.exp(om) / 2, sp.exp(h), h, om)


def test_weakest_stiff():
    v = w.check_weakest_stiff(CFG)
    assert v.status is Status.HOLDS
    assert w.negative_definite_at(w.delta_window() / 2)
    assert not w.negative_definite_at(2 * w.delta_window())


def test_equal_masses_needed():
    assert w.check_equal_masses_needed(CFG).status is Status.HOLDS
