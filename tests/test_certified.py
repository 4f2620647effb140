"""Tests of proofs_check.certified: enclosures contain 50-digit references and exclude perturbed values.

The reference for Example ex:linear is a fixed-step Taylor method of order 40 in mpmath at 50
digits, written from eq:example's right-hand side with the forcing of ex:linear's parameters
(L_1 = 5 cos 2 pi t, l = P^T A_sh L); it shares no code with the certified integrator. Its error
(~1e-45) is far below the certified radii (~1e-20), so "contains the reference" is a real test.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp
from flint import acb, arb, arb_mat
from scipy.integrate import solve_ivp

from proofs_check.certified.arbexpr import ball_dict, compile_ball, eval_constant, exact_arb, working_precision
from proofs_check.certified.constants import certify_spectrum, count_below, is_eigenvalue
from proofs_check.certified.linear import certify, max_radius, spectral_radius_bound
from proofs_check.certified.taylor import LinearSystem, fundamental_matrix
from proofs_check.checks.certified.s4_resonance import alpha_verdict, check_res_alpha_certified
from proofs_check.checks.certified.s5_bound import (
    attractor_verdict,
    check_attractor_viscous_certified,
    check_stiffbody_certified,
    stiffbody_verdict,
)
from proofs_check.checks.certified.s6_viscous import (
    check_ex_linear_competent_certified,
    check_linear_homogeneous_certified,
    competent_verdict,
    ex_linear_liouville_formula,
    liouville_verdict,
)
from proofs_check.checks.certified.s7_stiff import (
    check_delta_cond_certified,
    check_eig_PPT_certified,
    check_lambda_min_B_certified,
    delta_verdict,
)
from proofs_check.config import RunConfig
from proofs_check.errors import ExpressionError, ModelError
from proofs_check.examples import ex_linear, ex_resonance
from proofs_check.friction import linear_cubic, viscous
from proofs_check.model import CrawlerModel
from proofs_check.paper import statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status
from proofs_check.symbols import T

REF_DPS = 50
REF_ORDER = 40
REF_STEPS = 20


# ------------------------------------------------------------------ the 50-digit reference
def _reference_flow(y0: list, a1: str = "1", b1: str = "2") -> list:
    """y = (z, v1, v2, x1, c) at t = 1 for mu1 = b1 + a1 sin 2pi t, mu2 = 2 - sin 2pi t (ex:linear for 1, 2).

    z' = v2 - v1, v1' = z - mu1 v1 + l1 c, v2' = -z - mu2 v2 + l2 c, x1' = v1, c' = 0, with
    l = P^T A_sh L = (-5 cos 2pi t, 5 cos 2pi t).
    """
    with mpmath.workdps(REF_DPS):
        w = 2 * mpmath.pi
        a1, b1 = mpmath.mpf(a1), mpmath.mpf(b1)
        h = mpmath.mpf(1) / REF_STEPS
        y = [mpmath.mpf(v) for v in y0]
        for step in range(REF_STEPS):
            t0 = step * h
            # Taylor coefficients of sin(w (t0 + s)) and cos(w (t0 + s))
            sn = [w ** k / mpmath.factorial(k) * mpmath.sin(w * t0 + k * mpmath.pi / 2) for k in range(REF_ORDER + 1)]
            cs = [w ** k / mpmath.factorial(k) * mpmath.cos(w * t0 + k * mpmath.pi / 2) for k in range(REF_ORDER + 1)]
            Y = [y]
            for k in range(REF_ORDER):
                z, v1, v2, x1, c = Y[k]
                mu1v1 = b1 * v1 + a1 * sum(sn[j] * Y[k - j][1] for j in range(k + 1))
                mu2v2 = 2 * v2 - sum(sn[j] * Y[k - j][2] for j in range(k + 1))
                lc = 5 * sum(cs[j] * Y[k - j][4] for j in range(k + 1))
                d = [v2 - v1, z - mu1v1 - lc, -z - mu2v2 + lc, v1, mpmath.mpf(0)]
                Y.append([di / (k + 1) for di in d])
            y = [sum(Y[k][i] * h ** k for k in range(REF_ORDER + 1)) for i in range(5)]
        return y


@pytest.fixture(scope="module")
def reference() -> dict:
    """Monodromy, forced response, periodic state and geometric phase of ex:linear at 50 digits."""
    with mpmath.workdps(REF_DPS):
        cols = [_reference_flow([1 if i == j else 0 for i in range(3)] + [0, 0]) for j in range(3)]
        phi = mpmath.matrix([[cols[j][i] for j in range(3)] for i in range(3)])
        forced = _reference_flow([0, 0, 0, 0, 1])
        p = mpmath.matrix(forced[:3])
        eta0 = mpmath.lu_solve(mpmath.eye(3) - phi, p)
        g = forced[3] + sum(cols[j][3] * eta0[j] for j in range(3))
        return {"phi": phi, "eta0": eta0, "g": g, "det": mpmath.det(phi)}


@pytest.fixture(scope="module")
def gait():
    return certify(ex_linear())


def _ball(x) -> arb:
    """A 50-digit mpmath number as an arb ball of radius 1e-45 (its own error), converted at 256 bits."""
    with working_precision(256):
        return arb(mpmath.nstr(x, 50, strip_zeros=False), "1e-45")


def _outside(ball: arb, ref, factor: float = 2.001) -> arb:
    """ref moved by factor * radius of ``ball``: outside the ball whenever ref is inside."""
    r = float(ball.rad()) or 1e-30
    with working_precision(256):
        return arb(mpmath.nstr(ref, 50)) + arb(factor * r)


# ------------------------------------------------------------------ arbexpr
def test_compile_ball_matches_sympy_on_arb_and_acb() -> None:
    # Rationals, not Floats: sympy's evalf limits a sum's accuracy to its least precise Float term
    expr = (2 + sp.sin(2 * sp.pi * T)) * sp.exp(-T / 3) + sp.cos(T) ** 2 - sp.Rational(1, 10) * T ** -2 + sp.cosh(T)
    f = compile_ball(expr, T)
    with working_precision():
        for t in (sp.Rational(1, 3), sp.Rational(7, 5)):
            exact = sp.N(expr.subs(T, t), 45)
            assert f(exact_arb(t)).overlaps(arb(str(exact), "1e-44"))
            assert f(exact_arb(t)).rad() < 1e-30
        z = complex(sp.N(expr.subs(T, sp.Rational(1, 2) + sp.I / 4), 30))
        val = f(acb(arb(1) / 2, arb(1) / 4))
        assert abs(complex(val.real.mid(), val.imag.mid()) - z) <= 1e-12 * abs(z)  # rtol 1e-12, atol 0


def test_exact_float_conversion_is_exact() -> None:
    with working_precision():
        assert exact_arb(sp.Float(0.1)).is_exact()
        assert float(exact_arb(sp.Float(0.1)).mid()) == 0.1


@pytest.mark.parametrize("expr", [sp.Abs(T), sp.tanh(T), sp.atan(T), sp.log(1 + T ** 2), sp.sqrt(T), sp.sign(T)])
def test_compile_ball_rejects_non_whitelisted(expr: sp.Expr) -> None:
    with pytest.raises(ExpressionError, match="whitelist"):
        compile_ball(expr, T)


def test_compile_ball_rejects_other_symbols() -> None:
    with pytest.raises(ExpressionError, match="depends on"):
        compile_ball(T * sp.Symbol("v"), T)


def test_ball_dict_contains_ball() -> None:
    with working_precision():
        x = arb(1) / 3 + arb(0, 1e-30)
        d = ball_dict(x)
        lo, hi = arb(d["mid"]) - arb(d["rad"]), arb(d["mid"]) + arb(d["rad"])
        assert lo < x.lower() or lo <= x.lower()
        assert hi >= x.upper()


# ------------------------------------------------------------------ the integrator
def test_constant_coefficients_contain_expm() -> None:
    """A constant matrix: Phi(t) = expm(t A), computed at 50 digits by mpmath."""
    A = sp.Matrix([[0, 1, 0], [-2, -sp.Rational(1, 2), 1], [0, -1, -3]])
    system = LinearSystem.from_sympy(A, T)
    phi, reports = fundamental_matrix(system, arb(0), arb(2), steps=16, order=25)
    with mpmath.workdps(REF_DPS):
        ref = mpmath.expm(2 * mpmath.matrix(A.tolist()))
        for i in range(3):
            for j in range(3):
                assert phi[i, j].contains(_ball(ref[i, j]))
                assert not phi[i, j].contains(_outside(phi[i, j], ref[i, j]))
    assert max(r.tail for r in reports) < 1e-15


def test_pole_on_the_disc_fails_loudly() -> None:
    """1/(t - 0.55) has a pole within the Cauchy disc of some step: IntegrationError, not a pass."""
    from proofs_check.errors import IntegrationError
    system = LinearSystem.from_sympy(sp.Matrix([[1 / (T - sp.Rational(11, 20))]]), T)
    with pytest.raises(IntegrationError, match="not finite"):
        fundamental_matrix(system, arb(0), arb(1), steps=4, order=10)


# ------------------------------------------------------------------ ex:linear: monodromy, Liouville, gait
def test_ex_linear_monodromy_contains_reference(gait, reference) -> None:
    for i in range(3):
        for j in range(3):
            b = gait.monodromy[i][j]
            assert b.contains(_ball(reference["phi"][i, j]))
            assert not b.contains(_outside(b, reference["phi"][i, j]))
    assert max_radius(gait.monodromy) <= 1e-12


def test_remainder_dominated_enclosure_still_contains_reference(reference) -> None:
    """Low order (10) on 32 steps: the Cauchy-majorant tail dominates the radii (~1e-5), and the
    enclosure must still contain the reference (an underestimated tail would show here)."""
    g = certify(ex_linear(), steps=32, order=10)
    assert 1e-9 < max_radius(g.monodromy) < 1e-3
    assert all(g.monodromy[i][j].contains(_ball(reference["phi"][i, j])) for i in range(3) for j in range(3))
    assert g.geometric_phase.contains(_ball(reference["g"]))


def test_truncated_series_is_refused() -> None:
    """Taylor matrices asked for beyond flint.ctx.cap must not be silently zero-padded."""
    system = LinearSystem.from_sympy(sp.Matrix([[sp.sin(T)]]), T)
    with working_precision(cap=5), pytest.raises(AssertionError, match="ctx.cap"):
        system.taylor_matrices(arb(0), 10)


def test_ex_linear_liouville(gait) -> None:
    with mpmath.workdps(REF_DPS):
        assert gait.det_monodromy.contains(_ball(mpmath.exp(-4)))
    assert gait.liouville_consistent
    assert liouville_verdict(ex_linear(), gait, ex_linear_liouville_formula()).status is Status.HOLDS
    assert sp.simplify(ex_linear_liouville_formula() - sp.exp(-4)) == 0


def test_ex_linear_gait_contains_reference(gait, reference) -> None:
    state = list(gait.z0) + list(gait.v0)
    for b, ref in zip(state, reference["eta0"]):
        assert b.contains(_ball(ref)) and not b.contains(_outside(b, ref))
        assert float(b.rad()) <= 1e-10
    assert gait.geometric_phase.contains(_ball(reference["g"]))
    assert not gait.geometric_phase.contains(_outside(gait.geometric_phase, reference["g"]))
    assert gait.mean_velocity.contains(_ball(reference["g"]))  # T = 1
    assert not gait.mean_velocity.contains(0)
    assert float(gait.geometric_phase.rad()) <= 1e-10 and float(gait.mean_velocity.rad()) <= 1e-10


def test_ex_linear_to_dict_and_speed(gait) -> None:
    d = gait.to_dict()
    assert set(d) >= {"state0", "geometric_phase", "mean_velocity", "spectral_radius", "monodromy",
                      "det_monodromy", "liouville_det", "seconds"}
    assert set(d["state0"]) == {"z", "v"} and len(d["state0"]["z"]) == 1 and len(d["state0"]["v"]) == 2
    assert set(d["mean_velocity"]) == {"mid", "rad"}
    assert d["spectral_radius"]["mid"] + d["spectral_radius"]["rad"] < 1
    assert d["seconds"] < 30


def test_scipy_agrees_with_ex_linear_gait(gait) -> None:
    """The scipy simulation of the model from the certified periodic state returns to it after T."""
    m = ex_linear()
    y0 = np.array([float(b.mid()) for b in (*gait.z0, *gait.v0)])
    sol = solve_ivp(m.reduced_rhs, (0.0, 1.0), y0, rtol=1e-12, atol=1e-13, method="DOP853")
    np.testing.assert_allclose(sol.y[:, -1], y0, rtol=0, atol=1e-9)


# ------------------------------------------------------------------ a deliberately wrong model fails
def test_changed_mu_excludes_true_reference(reference) -> None:
    """mu_1 = 2 + 1.01 sin 2pi t (same mean, so Liouville cannot tell): the enclosure excludes the truth."""
    s = sp.sin(2 * sp.pi * T)
    wrong = certify(ex_linear(), mus=(2 + sp.Rational(101, 100) * s, 2 - s))
    excluded = [not wrong.monodromy[i][j].contains(_ball(reference["phi"][i, j])) for i in range(3) for j in range(3)]
    assert any(excluded)
    assert not wrong.geometric_phase.contains(_ball(reference["g"]))
    # and the wrong model's own reference is contained: the exclusion is not a loose integrator
    cols = [_reference_flow([1 if i == j else 0 for i in range(3)] + [0, 0], a1="1.01") for j in range(3)]
    assert all(wrong.monodromy[i][j].contains(_ball(cols[j][i])) for i in range(3) for j in range(3))


def test_changed_mean_of_mu_fails_liouville() -> None:
    """mu_1 = 2.01 + sin: its det is e^{-4.01}, so against ex:linear's e^{-4} Liouville fails."""
    s = sp.sin(2 * sp.pi * T)
    wrong = certify(ex_linear(), mus=(sp.Rational(201, 100) + s, 2 - s))
    assert wrong.liouville_consistent  # consistent with its own coefficients
    assert liouville_verdict(ex_linear(), wrong, ex_linear_liouville_formula()).status is Status.FAILS


def test_wrong_liouville_formula_fails(gait) -> None:
    assert liouville_verdict(ex_linear(), gait, sp.exp(-sp.Rational(399, 100))).status is Status.FAILS
    assert liouville_verdict(ex_linear(), gait, sp.exp(4)).status is Status.FAILS


def test_non_viscous_model_is_rejected() -> None:
    with pytest.raises(ModelError, match=r"certify handles viscous friction \(eq:viscous\) only"):
        certify(ex_resonance())


# ------------------------------------------------------------------ other viscous models
def _three_blocks(mu_const: bool = False) -> CrawlerModel:
    s = sp.sin(2 * sp.pi * T)
    mus = (1, 3, 2) if mu_const else (1 + s / 2, 3 - sp.cos(2 * sp.pi * T), 2 + s ** 2)
    return CrawlerModel(
        name="three-block viscous", period=sp.Integer(1), masses=(sp.Integer(1), sp.Integer(2), sp.Integer(1)),
        stiffness=sp.ImmutableMatrix([[3, 1], [1, 3]]), friction=tuple(viscous(m) for m in mus),
        rest_lengths=(sp.cos(2 * sp.pi * T) / 2, sp.sin(2 * sp.pi * T) / 2))


def test_three_block_model_agrees_with_scipy() -> None:
    model = _three_blocks()
    g = certify(model)
    assert g.liouville_consistent and g.contracting
    y0 = np.array([float(b.mid()) for b in (*g.z0, *g.v0)])
    sol = solve_ivp(model.reduced_rhs, (0.0, 1.0), y0, rtol=1e-12, atol=1e-13, method="DOP853")
    np.testing.assert_allclose(sol.y[:, -1], y0, rtol=0, atol=1e-9)
    assert max_radius(g.monodromy) <= 1e-12


def test_constant_friction_is_incompetent() -> None:
    """prop:incomp as a sanity check of the gait: constant V gives geometric phase 0, enclosed."""
    g = certify(_three_blocks(mu_const=True))
    assert g.geometric_phase.contains(0) and float(g.geometric_phase.rad()) < 1e-12
    assert competent_verdict(g).status is Status.UNDETERMINED


def test_cubic_friction_rejected_by_certify() -> None:
    m = CrawlerModel(name="cubic", period=sp.Integer(1), masses=(sp.Integer(1), sp.Integer(1)),
                     stiffness=sp.Integer(2), friction=(linear_cubic(1, 1), linear_cubic(1, 1)),
                     rest_lengths=(sp.cos(2 * sp.pi * T),))
    with pytest.raises(ModelError, match="friction\\[0\\]"):
        certify(m)


def test_spectral_radius_fallback_on_double_eigenvalue() -> None:
    """A Jordan block: eigenvalues cannot be isolated; the norm-power bound still bounds rho = 0.5."""
    with working_precision():
        phi = arb_mat([[arb(1) / 2, 1], [0, arb(1) / 2]])
        rho, method, eigs = spectral_radius_bound(phi)
        assert "norm" in method and eigs == ()
        assert rho.upper() >= 0.5 and rho < 1.2


def test_attractor_verdict_fails_for_expanding_model() -> None:
    """Negative friction mu = -1/2 on both blocks: a multiplier leaves the unit disc -> FAILS, not HOLDS."""
    base = ex_linear()
    g = certify(base, mus=(-sp.Rational(1, 2), -sp.Rational(1, 2)))
    assert g.liouville_consistent
    assert attractor_verdict(g).status is Status.FAILS


# ------------------------------------------------------------------ Section 7 constants
def _judged(claim_id: str, **texts: str) -> Judged:
    j = Judged(statement(claim_id))
    return j.with_texts("test", texts) if texts else j


def test_spectrum_counts_and_enclosures() -> None:
    with working_precision():
        for n in (2, 3, 7, 50):
            cert = certify_spectrum(n)
            assert cert is not None and len(cert.intervals) == n - 1
            # disjoint, increasing, each of width 2^-60
            assert all(hi < lo2 for (_, hi), (lo2, _) in zip(cert.intervals, cert.intervals[1:]))
            assert all(float((hi - lo).mid()) == pytest.approx(2.0 ** -60, rel=1e-12, abs=0) for lo, hi in cert.intervals)
        # the printed values 2 - 2cos(j pi/(n-1)) are not eigenvalues: n = 6, j = 1 lies outside every enclosure
        printed = Judged(statement("stmt:eig-PPT")).printed("eigenvalue")
        value = eval_constant(printed.subs({SYMBOLS["j"]: 1, SYMBOLS["n"]: 6}))
        assert certify_spectrum(6).excludes(value)
        assert count_below([arb(2)], [], arb(3)) == 1 and count_below([arb(2)], [], arb(2)) is None


def test_spectrum_agrees_with_numpy() -> None:
    for n in (4, 9, 30):
        G = np.diag(2.0 * np.ones(n - 1)) - np.diag(np.ones(n - 2), 1) - np.diag(np.ones(n - 2), -1)
        ev = np.sort(np.linalg.eigvalsh(G))
        np.testing.assert_allclose(ev, 2 - 2 * np.cos(np.arange(1, n) * np.pi / n), rtol=0, atol=1e-12)
        cert = certify_spectrum(n)
        mids = [float(cert.ball(j).mid()) for j in range(1, n)]
        np.testing.assert_allclose(mids, ev, rtol=0, atol=1e-12)


def test_exact_eigenvalue() -> None:
    assert is_eigenvalue(2 - 2 * sp.cos(sp.pi / 7), 7, 1)
    assert not is_eigenvalue(2 - 2 * sp.cos(sp.pi / 6), 7, 1)
    assert not is_eigenvalue(2 - 2 * sp.cos(sp.pi / 7), 7, 2)   # an eigenvalue, but not the second one


def test_eig_PPT_printed_is_misprint_and_corrected_holds() -> None:
    v = check_eig_PPT_certified(RunConfig(), _judged("stmt:eig-PPT"))
    assert v.status is Status.MISPRINT and v.corrected
    assert check_eig_PPT_certified(RunConfig(), _judged("stmt:eig-PPT", eigenvalue="2 - 2*cos(j*pi/n)")).status \
        is Status.HOLDS
    wrong = check_eig_PPT_certified(RunConfig(), _judged("stmt:eig-PPT", eigenvalue="2 - 2*cos(j*pi/(n + 1))"))
    assert wrong.status is Status.FAILS and wrong.details["counterexample"]["n"] == 2


def test_lambda_min_B_misprint() -> None:
    assert check_lambda_min_B_certified(RunConfig(), _judged("stmt:lambda-min-B")).status is Status.MISPRINT


def test_stiffbody_threshold() -> None:
    v = check_stiffbody_certified(RunConfig(), _judged("hyp:stiffbody"))
    assert v.status is Status.MISPRINT
    assert v.details["ex_linear"]["threshold"]["mid"] == pytest.approx(8, rel=0, abs=1e-15)
    assert v.details["ex_linear"]["needed"]["mid"] == pytest.approx(4, rel=0, abs=1e-15)
    corrected = _judged("hyp:stiffbody", threshold="4*k*(1 - cos(pi/n))")
    assert stiffbody_verdict(range(2, 10), corrected).status is Status.HOLDS


def test_delta_cond() -> None:
    v = check_delta_cond_certified(RunConfig(), _judged("eq:delta_cond"))
    assert v.status is Status.HOLDS
    assert v.details["first_instance"]["delta_sup"]["mid"] == pytest.approx(0.4, rel=0, abs=1e-15)
    one = lambda **c: ({"n": 2, "k": sp.Integer(1), "m": sp.Integer(1), "mu_hat": sp.Integer(1), "C_f": sp.Integer(3)} | c,)
    # C_f = 5 >= 4k(1 - cos(pi/2)) = 4: eq:delta_cond's conclusions hold, but the |z|^2 coefficient of eq:dotV
    # is >= 0, so these constants violate (A6) and the proof needs it separately
    v5 = delta_verdict(_judged("eq:delta_cond"), one(C_f=sp.Integer(5)), "C_f = 5")
    assert v5.status is Status.HOLDS and v5.details["first_instance"]["dotV_z_coeff"]["mid"] > 0
    # mu_hat = 0 (ex:resonance violates A4): the delta interval is empty
    v0 = delta_verdict(_judged("eq:delta_cond"), one(k=sp.Integer(2), mu_hat=sp.Integer(0), C_f=sp.Integer(1)), "mu_hat = 0")
    assert v0.status is Status.FAILS and "no admissible delta" in v0.details["counterexample"]["why"]


def test_res_alpha() -> None:
    assert check_res_alpha_certified(RunConfig()).status is Status.HOLDS
    assert alpha_verdict(k=sp.Integer(1)).status is Status.FAILS            # kA = 3 < alpha
    assert alpha_verdict(alpha=5 * sp.pi / 4).status is Status.FAILS        # too small to bound |F1| + |F2|


def test_section_6_checks_hold() -> None:
    cfg = RunConfig()
    for check in (check_attractor_viscous_certified, check_linear_homogeneous_certified,
                  check_ex_linear_competent_certified):
        v = check(cfg)
        assert v.status is Status.HOLDS, v.evidence
        assert v.tolerance


# ------------------------------------------------------------------ stretch: Krawczyk for cubic friction
def test_krawczyk_proves_cubic_periodic_orbit() -> None:
    from proofs_check.checks.certified.s4_massera import check_cubic_periodic_orbit_certified
    v = check_cubic_periodic_orbit_certified(RunConfig())
    assert v.status is Status.HOLDS, v.evidence
    # the proved box contains the scipy shooting solution's periodic state (atol = the box radius)
    from proofs_check.certified.nonlinear import numerical_periodic_state
    from proofs_check.examples import cubic_two_block_model
    y = numerical_periodic_state(cubic_two_block_model())
    for b, yi in zip(v.details["box"], y):
        assert abs(b["mid"] - yi) <= b["rad"]


@pytest.mark.slow
def test_krawczyk_fails_off_the_orbit() -> None:
    """A box moved 20 radii away from the periodic state contains no periodic orbit: no proof."""
    from proofs_check.certified.nonlinear import KRAWCZYK_RADIUS, krawczyk_periodic_orbit, numerical_periodic_state
    from proofs_check.examples import cubic_two_block_model
    model = cubic_two_block_model()
    off = numerical_periodic_state(model) + 20 * KRAWCZYK_RADIUS
    assert not krawczyk_periodic_orbit(model, centre=off).proved
