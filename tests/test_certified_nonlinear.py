"""Tests of proofs_check.certified.nonlinear: Krawczyk certificates of nonlinear gaits.

The references share no code with the certified integrator: the state of stmt:nonresonant computed
independently, and for two further models a 30-digit shooting solution in mpmath, by a
Gragg-Bulirsch-Stoer integrator (modified midpoint, Aitken-Neville extrapolation in h^2) of the
right-hand side and its variational equation lambdified from sympy, and Newton's method. Its error
(~1e-20) is far below the certified radii (~1e-13), so "contains the reference" is a real test.
"""

from __future__ import annotations

import json
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from flint import arb

from proofs_check.certified.arbexpr import compile_ball_multi, exact_arb, working_precision
from proofs_check.certified.nonlinear import (
    KRAWCZYK_RADIUS,
    ReducedSystem,
    krawczyk_periodic_orbit,
    non_analytic_reason,
    numerical_periodic_state,
)
from proofs_check.checks.certified.s4_massera import (
    check_massera_red_instance_certified,
    massera_instance_verdict,
    theorem_instance,
)
from proofs_check.checks.certified.s4_resonance import nonresonant_verdict
from proofs_check.config import RunConfig
from proofs_check.errors import ExpressionError
from proofs_check.examples import cubic_two_block_model, ex_nonresonant, lipschitz_chain
from proofs_check.friction import directional
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength
from proofs_check.symbols import T

#: the state (z, v_1, v_2) and g* of stmt:nonresonant, computed independently (a 30-digit shooting solution)
NONRESONANT_STATE = (1.17351307132, -0.167214155235, 0.257571965081)
NONRESONANT_PHASE = 0.24966688172652
#: the digits quoted: the references are rounded at 1e-12 (the state) and 1e-13 (the phase)
QUOTED = 1e-11
REF_DPS = 30


def _contains(ball: dict, value: float, slack: float = 0.0) -> bool:
    return abs(ball["mid"] - value) <= ball["rad"] + slack


# ------------------------------------------------------------------ the 30-digit reference
def _gbs_flow(f, y0: list, t1, macro: int = 20, k: int = 12) -> list:
    """y(t1) of y' = f(t, y), y(0) = y0: macro steps of Gragg-Bulirsch-Stoer, n_j = 2j, j <= k."""
    h = mpmath.mpf(t1) / macro
    y, t = list(y0), mpmath.mpf(0)
    for _ in range(macro):
        table = []
        for j in range(1, k + 1):
            n = 2 * j
            s = h / n
            z0, z1 = y, [a + s * b for a, b in zip(y, f(t, y))]
            for i in range(1, n):
                z0, z1 = z1, [a + 2 * s * b for a, b in zip(z0, f(t + i * s, z1))]
            row = [[(a + b + s * c) / 2 for a, b, c in zip(z1, z0, f(t + h, z1))]]
            for m in range(1, j):
                fac = (mpmath.mpf(n) / (n - 2 * m)) ** 2 - 1
                row.append([a + (a - b) / fac for a, b in zip(row[m - 1], table[-1][m - 1])])
            table.append(row)
        y, t = table[-1][-1], t + h
    return y


def mpmath_periodic_state(model: CrawlerModel) -> list:
    """The periodic state of eq:reduced at REF_DPS digits: Newton on Pi(y) - y from the scipy state."""
    state, rhs = model.reduced_system()
    d = len(state)
    f = sp.lambdify((T, list(state)), list(rhs), modules="mpmath")
    jac = sp.lambdify((T, list(state)), rhs.jacobian(state), modules="mpmath")

    def augmented(t, w):
        y, Phi = w[:d], mpmath.matrix(d, d)
        for i in range(d):
            for j in range(d):
                Phi[i, j] = w[d + i * d + j]
        dPhi = mpmath.matrix(jac(t, y)) * Phi
        return list(f(t, y)) + [dPhi[i, j] for i in range(d) for j in range(d)]

    with mpmath.workdps(REF_DPS):
        y = [mpmath.mpf(float(x)) for x in numerical_periodic_state(model)]
        for _ in range(2):  # quadratic from ~1e-13: ~1e-25, then the integrator accuracy (~1e-22)
            w = _gbs_flow(augmented, y + [mpmath.mpf(1 if i == j else 0) for i in range(d) for j in range(d)],
                          model.period)
            Phi = mpmath.matrix(d, d)
            for i in range(d):
                for j in range(d):
                    Phi[i, j] = w[d + i * d + j]
            step = mpmath.lu_solve(Phi - mpmath.eye(d), mpmath.matrix([w[i] - y[i] for i in range(d)]))
            y = [y[i] - step[i] for i in range(d)]
        return y


def _arb_contains(ball: arb, ref) -> bool:
    with working_precision(256):
        return bool(ball.contains(arb(mpmath.nstr(ref, REF_DPS))))


# ------------------------------------------------------------------ stmt:nonresonant
@pytest.fixture(scope="module")
def nonresonant():
    return krawczyk_periodic_orbit(ex_nonresonant())


def test_nonresonant_gait_contains_the_independent_state(nonresonant) -> None:
    d = nonresonant.to_dict()
    assert nonresonant.proved and nonresonant.stable, nonresonant.reason
    balls = d["state0"]["z"] + d["state0"]["v"]
    for ball, ref in zip(balls, NONRESONANT_STATE):
        assert ball["rad"] <= 1e-8
        assert _contains(ball, ref, QUOTED)
    assert d["geometric_phase"]["rad"] <= 1e-8 and _contains(d["geometric_phase"], NONRESONANT_PHASE, QUOTED)
    assert _contains(d["mean_velocity"], NONRESONANT_PHASE / (2 * np.pi), QUOTED)
    assert d["spectral_radius"]["mid"] + d["spectral_radius"]["rad"] < 1
    assert "unique T-periodic solution" in d["proved"] and "locally exponentially stable" in d["proved"]


def test_nonresonant_check_says_global_attraction_is_evidence(nonresonant) -> None:
    v = nonresonant_verdict(nonresonant, Status.FAILS)
    assert v.status is Status.HOLDS and v.strength is Strength.INSTANCE
    assert "globally" in v.evidence and "evidence" in v.evidence and "(A4) fails" in v.evidence
    assert theorem_instance(ex_nonresonant())["applies"] is False  # (A4) fails: th:Massera_red is silent


def test_new_certified_checks_are_registered() -> None:
    from proofs_check.claims.s4_massera import CHECKS as MASSERA
    from proofs_check.claims.s4_resonance import CHECKS as RESONANCE
    assert ("check_nonresonant_certified", "certified") in [(c.name, c.method.value) for c in RESONANCE["stmt:nonresonant"]]
    assert "check_massera_red_instance_certified" in [c.name for c in MASSERA["th:Massera_red"]]


# ------------------------------------------------------------------ the certificate fails off the orbit
def test_wrong_box_proves_nothing() -> None:
    """A box moved 1e-6 (1e4 radii) off the periodic state holds no periodic state: no box is proved."""
    model = cubic_two_block_model()
    off = numerical_periodic_state(model) + np.array([1e-6, -1e-6, 1e-6])
    result = krawczyk_periodic_orbit(model, centre=off)
    assert not result.proved and "K(X) is not inside X" in result.reason
    assert result.to_dict()["status"] == "undetermined"
    assert massera_instance_verdict(model, result).status is Status.UNDETERMINED


def test_slightly_wrong_box_proves_nothing() -> None:
    """Moved by 3 radii: the true state is just outside the box, and the proof fails."""
    model = cubic_two_block_model()
    off = numerical_periodic_state(model) + 3 * KRAWCZYK_RADIUS
    assert not krawczyk_periodic_orbit(model, centre=off).proved


# ------------------------------------------------------------------ two further models vs mpmath
@pytest.mark.parametrize("model", [cubic_two_block_model(), lipschitz_chain(2)], ids=["cubic", "tanh"])
def test_enclosure_contains_mpmath_shooting(model: CrawlerModel) -> None:
    result = krawczyk_periodic_orbit(model)
    assert result.proved, result.reason
    ref = mpmath_periodic_state(model)
    for ball, y in zip(result.state, ref):
        assert _arb_contains(ball, y), (str(ball), y)
        assert float(ball.rad()) <= 1e-10
    # and a reference moved by twice the radius is excluded: the balls are tight, not just large
    with working_precision(256):
        moved = arb(mpmath.nstr(ref[0], REF_DPS)) + 2.001 * float(result.state[0].rad())
    assert not result.state[0].contains(moved)


def test_massera_instance_for_a_nonlinear_model() -> None:
    v = check_massera_red_instance_certified(RunConfig())
    assert v.status is Status.HOLDS and v.strength is Strength.INSTANCE, v.evidence
    assert "unique globally attracting relative-periodic gait" in v.consequences
    inst = theorem_instance(cubic_two_block_model())
    assert inst["applies"] and inst["strength"] == "proof" and inst["scope"].startswith("instance")


# ------------------------------------------------------------------ analytic laws only
def test_real_analytic_functions_enclose_sympy() -> None:
    x, y = sp.symbols("x y")
    expr = sp.atan(x) * sp.tanh(y) + sp.log(1 + x ** 2) - sp.sqrt(2 + y) + sp.tan(x / 3) + (3 + x) ** sp.Rational(3, 2)
    f = compile_ball_multi(expr, (x, y), real_analytic=True)
    with working_precision():
        for a, b in ((sp.Rational(1, 3), sp.Rational(-1, 2)), (sp.Rational(-7, 5), sp.Rational(3, 4))):
            exact = sp.N(expr.subs({x: a, y: b}), 45)
            val = f((exact_arb(a), exact_arb(b)))
            assert val.overlaps(arb(str(exact), "1e-44")) and val.rad() < 1e-30
        assert not f((arb(0), arb(-2, 0.1))).is_finite()  # sqrt reaching 0: nan, never a wrong value


def test_real_analytic_only_on_request() -> None:
    x = sp.Symbol("x")
    with pytest.raises(ExpressionError, match="whitelist"):
        compile_ball_multi(sp.atan(x), (x,))


def test_non_analytic_law_is_refused() -> None:
    model = CrawlerModel(name="directional", period=sp.Integer(1), masses=(sp.Integer(1),) * 2,
                         stiffness=sp.Integer(2), friction=(directional(2, 4),) * 2,
                         rest_lengths=(sp.cos(2 * sp.pi * T),))
    assert "Abs" in non_analytic_reason(model) and "not analytic" in non_analytic_reason(model)
    with pytest.raises(ExpressionError, match="not analytic"):
        ReducedSystem.from_model(model)


def test_cli_non_analytic_is_undetermined(tmp_path: Path, capsys) -> None:
    from verify.cli import main
    path = tmp_path / "kink.toml"
    path.write_text('name = "kink"\nperiod = 1\nmasses = [1, 1]\nstiffness = 2\nrest_lengths = ["cos(2*pi*t)"]\n'
                    'friction = "v + 0.5*abs(v)*v"\n', encoding="utf-8")
    assert main(["certify", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "undetermined" and "not analytic" in out["reason"]


# ------------------------------------------------------------------ the mean value step of g*
def test_mean_value_box_holds_the_centre_and_the_narrowed_box() -> None:
    """g* = x_1(T; c) + D x_1(T; xi)(x* - c) needs D x_1 on a box holding the segment [c, x*]: the hull of c and
    the narrowed box X*, which need not hold c itself."""
    from proofs_check.certified.nonlinear import mean_value_box

    with working_precision():
        state = [arb(1, 1e-12), arb(-2, 1e-12)]
        centre = [arb(1 + 1e-9), arb(-2)]
        assert not state[0].contains(centre[0])
        hull = mean_value_box(state, centre)
        assert all(h.contains(s) and h.contains(c) for h, s, c in zip(hull, state, centre))
        assert float(hull[0].rad()) <= 1e-9  # the hull, not a wide box


def test_an_off_centre_box_encloses_the_phase() -> None:
    """A box centred half a radius off the periodic state still proves it; the narrowed X* then excludes the
    centre, and g* (by the mean value step on the hull) still contains the independent phase."""
    model = ex_nonresonant()
    off = numerical_periodic_state(model) + 0.5 * KRAWCZYK_RADIUS
    result = krawczyk_periodic_orbit(model, centre=off)
    assert result.proved, result.reason
    with working_precision():
        assert not all(s.contains(arb(float(c))) for s, c in zip(result.state, off))
    d = result.to_dict()
    assert _contains(d["geometric_phase"], NONRESONANT_PHASE, QUOTED), d["geometric_phase"]
