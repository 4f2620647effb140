"""Tests of proofs_check.checks.symbolic.resonance."""

import sympy as sp

from proofs_check.config import RunConfig
from proofs_check.results import Status
from proofs_check.checks.symbolic import resonance as r

CFG = RunConfig()


def test_example2_and_res_osc_hold():
    assert r.check_example2(CFG).status is Status.HOLDS
    assert r.check_res_osc(CFG).status is Status.HOLDS
    assert r.res_osc_residual() == 0


def test_green_formula():
    assert r.check_res_green(CFG).status is Status.MISPRINT
    assert r.green_residual(1 / r.OMEGA) == 0
    assert r.green_residual(sp.Integer(1)) != 0
    assert r.green_residual(2 / r.OMEGA) != 0          # a changed constant is rejected


def test_resonance_integral():
    assert r.check_res_integral(CFG).status is Status.MISPRINT
    target = r.T / 2 * sp.sin(r.OMEGA * r.T)
    assert sp.simplify(r.resonance_integral(lambda s: r.OMEGA * s) - target) == 0
    assert sp.simplify(r.resonance_integral(lambda s: 2 * r.OMEGA * s) - target) != 0


def test_two_sided_bound():
    v = r.check_res_bound(CFG)
    assert v.status is Status.MISPRINT
    two, three, one = sp.Integer(2), sp.Integer(3), sp.Integer(1)
    assert r.bound_violation(two, three, one, one).is_positive
    assert r.bound_violation(two, three, one, 1 / sp.sqrt(4)).is_nonpositive
    assert r.corrected_bound_holds()


def test_alpha_and_limits():
    assert r.check_res_alpha(CFG).status is Status.HOLDS
    lo, hi = r.sup_abs_friction()
    assert sp.simplify(-lo - (5 * sp.pi / 8 + sp.pi ** 2 / 16)) == 0
    assert r.check_res_th(CFG).status is Status.HOLDS
