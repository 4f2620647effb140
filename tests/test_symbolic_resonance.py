"""Tests of proofs_check.checks.symbolic.s4_resonance."""

import sympy as sp

from proofs_check.checks.symbolic.s4_resonance import (
    OMEGA,
    bound_violation,
    check_example2,
    check_res_alpha,
    check_res_bound,
    check_res_green,
    check_res_integral,
    check_res_osc,
    check_res_th,
    corrected_bound_holds,
    decide_res_osc,
    example2_derived,
    green_residual,
    resonance_integral,
    sup_abs_friction,
)
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, statement
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Status
from proofs_check.symbols import T

CFG = RunConfig()


def test_example2_and_res_osc_hold():
    assert check_example2(CFG).status is Status.HOLDS
    assert check_res_osc(CFG).status is Status.HOLDS
    st = statement("eq:res_osc")
    forcing, p_def = (st.part(p).parse(st.part(p).printed) for p in ("forcing", "p_def"))
    k = SYMBOLS["k"]
    assert decide_res_osc(2 * k, forcing, p_def).holds
    assert decide_res_osc(k, forcing, p_def).holds is False
    assert len(example2_derived()) == 2


def test_green_formula():
    assert check_res_green(CFG, Judged(statement("stmt:res-green"))).status is Status.MISPRINT
    assert green_residual(1 / OMEGA) == 0
    assert green_residual(sp.Integer(1)) != 0
    assert green_residual(2 / OMEGA) != 0          # a changed constant is rejected


def test_resonance_integral():
    assert check_res_integral(CFG, Judged(statement("stmt:res-integral"))).status is Status.MISPRINT
    target = T / 2 * sp.sin(OMEGA * T)
    assert sp.simplify(resonance_integral(lambda s: OMEGA * s) - target) == 0
    assert sp.simplify(resonance_integral(lambda s: 2 * OMEGA * s) - target) != 0


def test_two_sided_bound():
    v = check_res_bound(CFG, Judged(statement("stmt:res-integral")))
    assert v.status is Status.MISPRINT
    two, three, one = sp.Integer(2), sp.Integer(3), sp.Integer(1)
    assert bound_violation(two, three, one, one).is_positive
    assert bound_violation(two, three, one, 1 / sp.sqrt(4)).is_nonpositive
    assert corrected_bound_holds()


def test_alpha_and_limits():
    assert check_res_alpha(CFG).status is Status.HOLDS
    lo, hi = sup_abs_friction()
    assert sp.simplify(-lo - (5 * sp.pi / 8 + sp.pi ** 2 / 16)) == 0
    assert check_res_th(CFG).status is Status.HOLDS
