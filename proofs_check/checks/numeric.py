"""Numeric checks of the paper's dynamic claims: functions ``check_xxx(cfg) -> Verdict``.

Each check runs the dynamics engine (simulate, periodic, floquet, gait) on the paper's examples and on
small models built here that satisfy the claim's hypotheses, states its tolerance and why it
suffices, and returns HOLDS / MISPRINT / FAILS / UNDETERMINED from what it computed. The registry
(proofs_check/claims/) wires them to claim ids. Default budgets keep each check to a few seconds;
``cfg.thorough`` lengthens horizons and draws more starts.

Paper: th:contrazione, cor:contrazione_lip, th:Massera_red, cor:Massera_loc, th:attractor_viscous,
th:attractor_stiff, prop:incomp, ex:linear, ex:resonance, stmt:nonresonant, lemma:reconst,
th:glob_existence, def:relativeperiodic.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import quad

from proofs_check.config import E_INCREASE_RTOL, RunConfig
from proofs_check.results import Verdict
from proofs_check.errors import IntegrationError
from proofs_check.dynamics.floquet import floquet, full_floquet
from proofs_check.friction import FrictionLaw, smooth_dry
from proofs_check.dynamics.gait import convergence, cycle_initial_full, gait
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.examples import (EX_LINEAR_INITIALS, EX_RESONANCE_INITIAL, RESONANCE_A, RESONANCE_K, constant_viscous,
                                   cubic_chain, ex_linear_printed, lipschitz_chain,
                                         ex_linear, ex_nonresonant, ex_resonance)
from proofs_check.dynamics.periodic import PeriodicOrbit, find_cycle, newton_shooting
from proofs_check.results import Status
from proofs_check.dynamics.simulate import simulate
from proofs_check.symbols import T

#: agreement of two computed cycles (max norm): shooting converges to <= 1e-10 each, integration
#: noise of the period map is ~1e-12; 1e-8 leaves a factor 100 margin, a second cycle would be O(1) away
SAME_CYCLE_ATOL = 1e-8
#: relative-periodicity defects on computed cycles: cycle error <= 1e-10 propagated over one period
RELPER_ATOL = 1e-9


@lru_cache(maxsize=32)
def _cycle(model: CrawlerModel) -> PeriodicOrbit:
    """The model's cycle, computed once per process (several checks use the same examples).

    Started from rest: the models' stored initial states are the figures' far-away starts.
    """
    return find_cycle(model, initial=np.zeros(2 * model.n - 1))


def _random_states(rng: np.random.Generator, model: CrawlerModel, count: int, scale: float) -> list[np.ndarray]:
    return [scale * rng.standard_normal(2 * model.n - 1) for _ in range(count)]


def _energy_gap(model: CrawlerModel, ya: np.ndarray, yb: np.ndarray) -> np.ndarray:
    """E of eq:defE along two reduced trajectories, shape (K,)."""
    n = model.n
    dz, dv = ya[: n - 1] - yb[: n - 1], ya[n - 1:] - yb[n - 1:]
    return 0.5 * np.sum(model.m[:, None] * dv**2, axis=0) + 0.5 * np.sum(dz * model.apply_Ash(dz), axis=0)


# ---------------------------------------------------------------------------------------------------
# Section 4: contraction and Massera


def _contraction_runs(model: CrawlerModel, cfg: RunConfig, scale: float, periods: int) -> dict:
    rng = np.random.default_rng(cfg.seed)
    pairs = cfg.budget(2, 10)
    ts = np.linspace(0.0, periods * model.T, 25 * periods + 1)
    worst_increase, worst_final = 0.0, 0.0
    for _ in range(pairs):
        a, b = _random_states(rng, model, 2, scale)
        ta = simulate(model, a, (0.0, ts[-1]), t_eval=ts)
        tb = simulate(model, b, (0.0, ts[-1]), t_eval=ts)
        E = _energy_gap(model, ta.y, tb.y)
        worst_increase = max(worst_increase, float(np.max(np.diff(E))) / E[0])
        worst_final = max(worst_final, float(E[-1] / E[0]))
    return {"model": model.name, "pairs": pairs, "periods": periods, "max_relative_increase": worst_increase,
            "max_E_end_over_E0": worst_final}


def check_contraction(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:contrazione (with eq:convform, eq:convelo): E between two solutions decreases to 0.

    ``models`` (default cubic-chain-3 and ex:linear, both satisfying (A1)-(A5)) lets a test feed a
    model outside the hypotheses.

    Paper: th:contrazione, eq:defE, eq:dotEb.
    """
    periods = 40 if cfg.thorough else 12
    models = (cubic_chain(3), ex_linear()) if models is None else models
    runs = [_contraction_runs(m, cfg, 2.0, periods) for m in models]
    inc = max(r["max_relative_increase"] for r in runs)
    fin = max(r["max_E_end_over_E0"] for r in runs)
    ok = inc <= E_INCREASE_RTOL and fin <= 1e-6
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{sum(r['pairs'] for r in runs)} random pairs on {', '.join(r['model'] for r in runs)} over {periods} periods",
        evidence=(f"E(t) never increased by more than {inc:.2g} E(0) between samples; E(end)/E(0) <= {fin:.2g}"
                  if ok else f"E increased by {inc:.3g} E(0) or E(end)/E(0) = {fin:.3g} did not decay"),
        tolerance=(f"increments <= {E_INCREASE_RTOL:g} E(0) (rtol 1e-12 integration noise ~1e-11 relative); "
                   "decay to <= 1e-6 E(0) (rho^periods of the slowest multiplier is below 1e-3)"),
        details={"runs": runs})


def check_contraction_lip(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """cor:contrazione_lip: globally Lipschitz friction, no bound on v assumed; large initial velocities.

    Paper: cor:contrazione_lip.
    """
    periods = 40 if cfg.thorough else 12
    model = lipschitz_chain(3) if model is None else model
    run = _contraction_runs(model, cfg, 20.0, periods)
    ok = run["max_relative_increase"] <= E_INCREASE_RTOL and run["max_E_end_over_E0"] <= 1e-6
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{run['pairs']} random pairs, |v(0)| ~ 20, on {model.name}",
        evidence=(f"E decreasing (max increment {run['max_relative_increase']:.2g} E(0)), "
                  f"E(end)/E(0) = {run['max_E_end_over_E0']:.2g}"),
        tolerance=f"as th:contrazione: increments <= {E_INCREASE_RTOL:g} E(0), decay to <= 1e-6 E(0)",
        details={"run": run})


def _massera_models() -> list[CrawlerModel]:
    return [cubic_chain(3), lipschitz_chain(3)]


def check_massera_red(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:Massera_red: one periodic attractor; shooting from many starts finds one fixed point, forward
    solutions converge to it.

    Paper: th:Massera_red.
    """
    rng = np.random.default_rng(cfg.seed)
    starts = cfg.budget(3, 12)
    periods = 60 if cfg.thorough else 30
    rows = []
    ok = True
    for model in (_massera_models() if models is None else models):
        try:
            base = _cycle(model)
            spread = 0.0
            for y0 in _random_states(rng, model, starts, 3.0):
                other = newton_shooting(model, initial=y0)
                spread = max(spread, float(np.max(np.abs(other.state0 - base.state0))))
        except IntegrationError as exc:
            ok = False
            rows.append({"model": model.name, "no_cycle": exc.one_line()})
            continue
        y0 = 3.0 * rng.standard_normal(2 * model.n - 1)
        final = simulate(model, y0, (0.0, periods * model.T)).final
        dist = float(np.max(np.abs(final - base.state0)))
        rho = floquet(model, base).spectral_radius
        bound = 10.0 * rho**periods * (1.0 + float(np.max(np.abs(y0 - base.state0))))
        good = spread <= SAME_CYCLE_ATOL and dist <= max(bound, 1e-9)
        ok &= good
        rows.append({"model": model.name, "starts": starts, "fixed_point_spread": spread,
                     "forward_distance": dist, "forward_periods": periods, "spectral_radius": rho,
                     "residual": base.residual, "error_estimate": base.error_estimate})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{len(rows)} models satisfying (A1)-(A5), {starts} shooting starts each + a forward solution",
        evidence=("every start found the same fixed point (spread <= "
                  f"{max(r.get('fixed_point_spread', 0.0) for r in rows):.2g}); forward solutions within "
                  f"{max(r.get('forward_distance', 0.0) for r in rows):.2g} after {periods} periods") if ok else
        f"no single attracting fixed point: {rows}",
        tolerance=(f"fixed points equal to {SAME_CYCLE_ATOL:g} (each to 1e-10 by the Newton estimate); forward "
                   "distance <= 10 rho^periods |y0 - eta*| (the Floquet rate), floored at 1e-9"),
        details={"models": rows})


def check_massera_loc(cfg: RunConfig, *, positions: bool = False) -> Verdict:
    """cor:Massera_loc: a unique relative-periodic behaviour attracting shape and velocities (def:asympt_gait).

    The reconstructed x* is relative-periodic; translates Gamma_g x* are solutions; an arbitrary solution
    converges in shape and velocity (eq:conv_shape, eq:conv_vel) with its barycentre at a constant offset.

    ``positions=True`` checks the stronger, false statement x - x* -> 0 (tests use it as the altered claim).

    Paper: cor:Massera_loc, def:asympt_gait, eq:conv_shape, eq:conv_vel.
    """
    rng = np.random.default_rng(cfg.seed + 1)
    periods = 30 if cfg.thorough else 20
    rows = []
    ok = True
    for model in (cubic_chain(3), ex_linear()):
        orbit = _cycle(model)
        ga = gait(model, orbit)
        n = model.n
        y0 = np.concatenate([rng.standard_normal(n) * 2.0, rng.standard_normal(n) * 2.0])
        conv = convergence(model, orbit, y0, periods, g=ga.geometric_phase)
        offset_change = float(abs(conv.offset[-1] - conv.offset[-2]))
        good = (conv.shape[-1] <= 1e-7 and conv.velocity[-1] <= 1e-7 and offset_change <= 1e-7
                and ga.translation_spread <= RELPER_ATOL and ga.velocity_defect <= RELPER_ATOL)
        if positions:
            good &= abs(float(conv.offset[-1])) <= 1e-7
        ok &= good
        rows.append({"model": model.name, "shape_distance": float(conv.shape[-1]),
                     "velocity_distance": float(conv.velocity[-1]), "barycentre_offset": float(conv.offset[-1]),
                     "offset_change_last_period": offset_change, "rate": conv.rate,
                     "geometric_phase": ga.geometric_phase})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"cubic-chain-3 and ex:linear, a random start each, {periods} periods",
        evidence=(f"shape/velocity distances to x* <= {max(max(r['shape_distance'], r['velocity_distance']) for r in rows):.2g}; "
                  f"barycentre offsets settle ({', '.join(format(r['barycentre_offset'], '.4g') for r in rows)})"),
        tolerance="distances <= 1e-7 after the transient (rho^periods < 1e-8); offset change per period <= 1e-7",
        details={"models": rows})


# ---------------------------------------------------------------------------------------------------
# Section 5-6: viscous friction


def check_attractor_viscous(cfg: RunConfig, *, rate_factor: float = 1.0) -> Verdict:
    """th:attractor_viscous: multipliers inside the unit circle, exponential convergence at rate -log(rho)/T.

    ``rate_factor`` scales the predicted rate (1 for the theorem; a test alters it).

    Paper: th:attractor_viscous, eq:linear.
    """
    periods = 18
    rows = []
    ok = True
    rng = np.random.default_rng(cfg.seed + 2)
    for model in (ex_linear(), constant_viscous(3), constant_viscous(5)):
        orbit = _cycle(model)
        fl = floquet(model, orbit)
        n = model.n
        y0 = np.concatenate([rng.standard_normal(n) * 3.0, rng.standard_normal(n) * 3.0])
        conv = convergence(model, orbit, y0, periods)
        rel = abs(conv.rate - rate_factor * fl.rate) / (rate_factor * fl.rate)
        good = fl.spectral_radius < 1.0 and rel <= 0.15
        ok &= good
        rows.append({"model": model.name, "spectral_radius": fl.spectral_radius, "predicted_rate": fl.rate,
                     "fitted_rate": conv.rate, "relative_difference": rel,
                     "liouville_discrepancy": fl.liouville.discrepancy if fl.liouville else None})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope="ex:linear and constant-viscous chains n = 3, 5 (linear case, all multipliers computed)",
        evidence=("rho = " + ", ".join(f"{r['spectral_radius']:.4g}" for r in rows) + " < 1; fitted rates "
                  + ", ".join(f"{r['fitted_rate']:.4g}" for r in rows) + " vs predicted "
                  + ", ".join(f"{r['predicted_rate']:.4g}" for r in rows)),
        tolerance=("fitted rate within 15% of -log(rho)/T: the max-norm of a sum of modes decays as rho^j times a "
                   "bounded oscillating factor (complex multipliers), which moves a fitted slope over ~15 periods "
                   "by a few percent; Liouville discrepancy <= 1e-6"),
        details={"models": rows})


def check_incomp(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """prop:incomp: constant viscous friction gives zero geometric phase (incompetent crawler).

    Paper: prop:incomp.
    """
    rows = []
    for model in ((constant_viscous(3), constant_viscous(4)) if models is None else models):
        orbit = _cycle(model)
        rows.append({"model": model.name, "geometric_phase": gait(model, orbit).geometric_phase})
    contrast = gait(ex_linear(), _cycle(ex_linear())).geometric_phase
    tol = 1e-10
    worst = max(abs(r["geometric_phase"]) for r in rows)
    ok = worst <= tol
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=", ".join(r["model"] for r in rows) + " (constant viscous, unequal masses and coefficients)",
        evidence=(f"|g*| <= {worst:.2g} (zero to solver precision); contrast: time-dependent ex:linear has "
                  f"g* = {contrast:.6g}"),
        tolerance=f"|g*| <= {tol:g}: x_1(T) - x_1(0) is integrated to ~1e-12 and the cycle is known to 1e-10",
        details={"models": rows, "ex_linear_geometric_phase": contrast})


def _ex_linear_limits(model: CrawlerModel, periods: int) -> dict:
    orbit = _cycle(model)
    ga = gait(model, orbit)
    times = model.T * np.arange(periods + 1)
    runs = [simulate(model, np.array([q[0], q[2], q[1], q[3]]), (0.0, times[-1]), coords="full", t_eval=times)
            for q in EX_LINEAR_INITIALS]
    lims = [float(np.max(np.abs(np.concatenate([apply_P(r.y[:2, -1]), r.y[2:, -1]]) - orbit.state0))) for r in runs]
    bary = [0.5 * (r.y[0] + r.y[1]) for r in runs]
    offsets = [bary[0] - b for b in bary[1:]]
    return {"model": model.name, "mean_velocity": ga.mean_velocity, "geometric_phase": ga.geometric_phase,
            "distance_to_cycle": lims, "offsets": [float(o[-1]) for o in offsets],
            "offset_drift": [float(abs(o[-1] - o[-2])) for o in offsets], "error_estimate": orbit.error_estimate}


def check_ex_linear(cfg: RunConfig, *, offsets_vanish: bool = False) -> Verdict:
    """ex:linear: the three solutions of fig:linear converge to one relative-periodic behaviour; the
    barycentre offsets converge to nonzero constants; the limit average velocity (both forms).

    ``offsets_vanish=True`` checks the altered claim that all solutions converge to the same solution.

    Paper: ex:linear, fig:linear, eq:example.
    """
    periods = 25
    data = _ex_linear_limits(ex_linear(), periods)
    printed = _ex_linear_limits(ex_linear_printed(), periods)
    nonzero = min(abs(o) for o in data["offsets"]) > 1e-3
    ok = (max(data["distance_to_cycle"]) <= 1e-8 and max(data["offset_drift"]) <= 1e-8
          and (nonzero != offsets_vanish))
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope="ex:linear with the stated data (L_1 = 5 cos 2 pi t); eq:example as printed recorded alongside",
        evidence=(f"all three fig:linear solutions reach the cycle (distance <= {max(data['distance_to_cycle']):.2g}); "
                  f"barycentre offsets -> {', '.join(f'{o:.6g}' for o in data['offsets'])} (nonzero); limit mean velocity "
                  f"{data['mean_velocity']:.10g} (data) and {printed['mean_velocity']:.10g} (eq:example as printed)"),
        tolerance="distances and offset drift <= 1e-8 after 25 periods (rho^25 = e^-25); offsets nonzero if > 1e-3",
        details={"data_form": data, "printed_form": printed})


def _swap_shift(model: CrawlerModel, t: float, y: np.ndarray, shift: float = 0.5) -> float:
    """|f(t, y) - S f(t + shift, S y)|_inf with S swapping blocks 1, 2 (positions and velocities)."""
    S = np.array([1, 0, 3, 2])
    lhs = model.full_rhs(t, y)
    rhs = model.full_rhs(t + shift, y[S])[S]
    return float(np.max(np.abs(lhs - rhs)))


def check_ex_linear_half_period(cfg: RunConfig, *, shift_samples: int = 100) -> Verdict:
    """stmt:ex-linear-half-period: the barycentre velocity on the cycle is exactly 1/2-periodic.

    (x1, x2)(t) -> (x2, x1)(t + 1/2) maps solutions of the data system to solutions (mu_1(t + 1/2) =
    mu_2(t), L(t + 1/2) = -L(t)); the cycle is unique, so z*(t + 1/2) = -z*(t), v1*(t + 1/2) = v2*(t), and
    (v1* + v2*)/2 has period 1/2. Checked on the vector field at random points and on the cycle.

    ``shift_samples`` of 200 per period is the shift (100 = 1/2; a test alters it).

    Paper: ex:linear, fig:linear (subfig:velzoom).
    """
    rng = np.random.default_rng(cfg.seed + 3)
    rows = {}
    ok = True
    for model in (ex_linear(), ex_linear_printed()):
        sym = max(_swap_shift(model, float(rng.uniform(0, 1)), 5 * rng.standard_normal(4), shift_samples / 200)
                  for _ in range(50))
        orbit = _cycle(model)
        ts = np.linspace(0.0, 1.0, 201)
        tr = simulate(model, cycle_initial_full(model, orbit), (0.0, 1.0), coords="full", t_eval=ts)
        h = shift_samples  # index of t + shift
        z, v = tr.z[0], tr.v
        dz = float(np.max(np.abs(z[h:] + z[: 201 - h])))
        dv = float(np.max(np.abs(v[0, h:] - v[1, : 201 - h])))
        vb = 0.5 * (v[0] + v[1])
        dvb = float(np.max(np.abs(vb[h:] - vb[: 201 - h])))
        good = sym <= 1e-12 and max(dz, dv, dvb) <= 1e-9
        ok &= good
        rows[model.name] = {"vector_field_symmetry_defect": sym, "z_antisymmetry": dz, "v_swap": dv,
                            "barycentre_velocity_half_period": dvb}
    d = rows[ex_linear().name]
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope="ex:linear, data form and eq:example as printed",
        evidence=(f"the 1/2-periodicity is exact: the symmetry holds on the vector field (defect {d['vector_field_symmetry_defect']:.1g}); "
                  f"on the cycle |z*(t+1/2)+z*(t)| <= {d['z_antisymmetry']:.1g}, |v1*(t+1/2)-v2*(t)| <= {d['v_swap']:.1g}"),
        tolerance="1e-12 on the vector field (rounding); 1e-9 on the cycle (cycle to 1e-10, integration to 1e-12)",
        details=rows)


def check_ex_linear_competent(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """stmt:ex-linear-competent: a nonzero limit average velocity (competent crawler).

    Paper: ex:linear.
    """
    model = ex_linear() if model is None else model
    orbit = _cycle(model)
    ga = gait(model, orbit)
    printed = gait(ex_linear_printed(), _cycle(ex_linear_printed())).mean_velocity
    ok = abs(ga.mean_velocity) > 1e3 * max(orbit.error_estimate, 1e-12)
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{model.name}; eq:example as printed recorded",
        evidence=(f"limit mean velocity g*/T = {ga.mean_velocity:.10g} (eq:example as printed: {printed:.10g}, the "
                  "mirror image x -> -x)"),
        tolerance="nonzero if |g*/T| exceeds 1000 x the cycle's error estimate",
        details={"mean_velocity": ga.mean_velocity, "mean_velocity_printed_form": printed,
                 "error_estimate": orbit.error_estimate})


# ---------------------------------------------------------------------------------------------------
# Section 6-7: stiff body


def stiff_thresholds(n: int, k: float) -> dict:
    """(A6)'s threshold on C_f: printed 4k(1 - cos(pi/(n-1))), corrected 4k(1 - cos(pi/n)) = 2k lambda_min(P P^T)."""
    P = np.diff(np.eye(n), axis=0)
    lam = float(np.linalg.eigvalsh(P @ P.T)[0])
    return {"lambda_min_PPt": lam, "corrected": 4 * k * (1 - np.cos(np.pi / n)), "printed": 4 * k * (1 - np.cos(np.pi / (n - 1))),
            "2k_lambda_min": 2 * k * lam}


def _lipschitz_on_grid(law: FrictionLaw, T_: float) -> float:
    """sup |f_v(t, v)| on a grid of t in [0, T] and v in [-10, 10] (the laws used here attain it in there)."""
    vs = np.linspace(-10, 10, 4001)
    return max(float(np.max(np.abs(law.dv(t, vs)))) for t in np.linspace(0, T_, 41))


def check_attractor_stiff(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """th:attractor_stiff under the corrected (A6) C_f < 4k(1 - cos(pi/n)): one attractor, found from many starts.

    Also records a model between the corrected and the printed threshold (where the printed (A6) holds
    but the proof's eigenvalue bound does not): the numerics find an attractor there too, so no
    counterexample to the theorem with the printed hypothesis is known from this check. ``model``
    replaces the main case (a test passes one that drops (A4)).

    Paper: th:attractor_stiff, hyp:stiffbody, lemma:stiff_dissip.
    """
    rng = np.random.default_rng(cfg.seed + 4)
    starts = cfg.budget(3, 10)
    # f = (3/2 + sin(2 pi t)/2) v + tanh(2 v)/2: mu_hat = 1, C_f = 2 + 1 = 3
    law_mu = sp.Rational(3, 2) + sp.sin(2 * sp.pi * T) / 2
    main = lipschitz_chain(4, 5, mu=law_mu, a=sp.Rational(1, 2), eps=sp.Rational(1, 2)) if model is None else model
    cases = [("main", main), ("between thresholds", lipschitz_chain(4, 2, mu=law_mu, a=sp.Rational(1, 2),
                                                                      eps=sp.Rational(1, 2)))]
    rows = []
    for label, mdl in cases:
        n, k = mdl.n, float(mdl.k_scalar)
        th = stiff_thresholds(n, k)
        C_f = _lipschitz_on_grid(mdl.friction[0], mdl.T)
        row = {"case": label, "model": mdl.name, "n": n, "k": k, "C_f": C_f, **th,
               "corrected_A6": bool(C_f < th["corrected"]), "printed_A6": bool(C_f < th["printed"])}
        try:
            base = _cycle(mdl)
            spread = max(float(np.max(np.abs(newton_shooting(mdl, initial=y0).state0 - base.state0)))
                         for y0 in _random_states(rng, mdl, starts, 4.0))
            rho = floquet(mdl, base).spectral_radius
            row.update(fixed_point_spread=spread, spectral_radius=rho,
                       attractor_found=bool(spread <= SAME_CYCLE_ATOL and rho < 1))
        except IntegrationError as exc:
            row.update(attractor_found=False, reason=exc.one_line())
        rows.append(row)
    m0, gap = rows
    if not m0["corrected_A6"]:
        return Verdict(Status.UNDETERMINED, scope=m0["model"],
                       evidence=f"the model does not satisfy the corrected (A6): C_f = {m0['C_f']:.4g} >= {m0['corrected']:.4g}",
                       details={"cases": rows})
    ok = m0["attractor_found"]
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{m0['model']} (C_f = {m0['C_f']:.3g} < 4k(1 - cos(pi/n)) = {m0['corrected']:.4g}: corrected (A6) holds)",
        evidence=((f"one attracting cycle from {starts} starts (spread {m0['fixed_point_spread']:.2g}, rho = "
                   f"{m0['spectral_radius']:.4g})") if ok else f"no attracting cycle: {m0.get('reason', m0)}")
        + (f"; between thresholds (k = 2: corrected {gap['corrected']:.4g} < C_f = {gap['C_f']:.3g} < printed "
           f"{gap['printed']:.4g}) an attractor is found too ({gap['attractor_found']})"),
        tolerance=(f"fixed points equal to {SAME_CYCLE_ATOL:g}; multipliers from a Liouville-checked monodromy; C_f "
                   "as sup |f_v| on a grid (the laws' sup is at v = 0, on the grid)"),
        consequences=("the theorem is checked under the corrected hyp:stiffbody (pi/n); with the printed pi/(n-1) "
                      "the proof's bound lambda_min(B) >= 2k(1 - cos(pi/(n-1)))/m is false, the theorem is not refuted"),
        details={"cases": rows})


# ---------------------------------------------------------------------------------------------------
# Section 4: ex:resonance and the non-resonant remark


def _resonance_run(law: FrictionLaw, alpha: float, t_end: float, forcing: CrawlerModel | None = None) -> dict:
    """Simulate ex:resonance with friction ``law`` (|F_1| + |F_2| <= alpha); bounds and peak growth of w = z.

    ``forcing`` takes period and rest lengths from another model (a test's non-resonant alteration).
    """
    k, A = float(RESONANCE_K), float(RESONANCE_A)
    base = ex_resonance() if forcing is None else forcing
    model = CrawlerModel(name="ex:resonance", period=base.period, masses=base.masses, stiffness=base.stiffness,
                         friction=(law, law), rest_lengths=base.rest_lengths)
    w = np.sqrt(2 * k)
    x1, v1, x2, v2 = EX_RESONANCE_INITIAL
    ts = np.linspace(0.0, t_end, int(200 * t_end) + 1)
    tr = simulate(model, np.array([x1, x2, v1, v2]), (0.0, t_end), coords="full", t_eval=ts)
    z = tr.z[0]
    wh = (x2 - x1) * np.cos(w * ts) + (v2 - v1) / w * np.sin(w * ts)
    s = np.sin(w * ts)
    corr = ((k * A * s - alpha) * ts / w + wh, (k * A * s + alpha) * ts / w + wh)
    printed = ((k * A * s - alpha) * ts + wh, (k * A * s + alpha) * ts + wh)
    # the peaks t_h = (2h + 1/2) pi / w and troughs tau_h = t_h + pi / w
    hs = np.arange(int(t_end * w / (2 * np.pi)))
    th = (2 * hs + 0.5) * np.pi / w
    tau = th + np.pi / w
    tau = tau[tau <= t_end]
    zp, zm = np.interp(th, ts, z), np.interp(tau, ts, z)
    return {"alpha": alpha, "t_end": t_end,
            "corrected_lower_margin": float(np.min(z - corr[0])), "corrected_upper_margin": float(np.min(corr[1] - z)),
            "printed_lower_margin": float(np.min(z - printed[0])), "printed_upper_margin": float(np.min(printed[1] - z)),
            "peak_slope": float(np.polyfit(th[1:], zp[1:], 1)[0]), "trough_slope": float(np.polyfit(tau[1:], zm[1:], 1)[0]),
            "corrected_slope_bound": float((k * A - alpha) / w), "printed_slope_bound": float(k * A - alpha),
            "last_peak": float(zp[-1]), "last_trough": float(zm[-1])}


def _resonance_alpha(scale: float) -> float:
    return scale * float(5 * sp.pi / 4 + sp.pi**2 / 8)


def check_resonance_bound(cfg: RunConfig, *, alpha_scale: float = 1.0) -> Verdict:
    """ex:resonance's two-sided bound on w(t): printed without the 1/sqrt(2k) of the Green's function.

    Printed: (-alpha + kA sin(sqrt(2k) t)) t + w_h <= w <= (alpha + kA sin(sqrt(2k) t)) t + w_h.
    Corrected: the same with t replaced by t / sqrt(2k). Checked on the paper's friction and on the same
    law scaled by 1/10 (alpha/10, still in (0, kA)), where the printed lower bound fails at the peaks.
    ``alpha_scale`` multiplies alpha in both bounds (1 for the paper; a test alters it).

    Paper: ex:resonance, eq:res_osc.
    """
    t_end = 100.0 if cfg.thorough else 30.0
    tt, kk, AA, aa, wh = sp.symbols("t k A alpha w_h", positive=True)
    om = sp.sqrt(2 * kk)
    printed = sp.latex(sp.Le((-aa + kk * AA * sp.sin(om * tt)) * tt + wh, sp.Symbol("w(t)")))
    corrected = sp.latex(sp.Le((-aa + kk * AA * sp.sin(om * tt)) * tt / om + wh, sp.Symbol("w(t)")))
    paper = _resonance_run(smooth_dry(), alpha_scale * _resonance_alpha(1.0), t_end)
    weak = _resonance_run(FrictionLaw(smooth_dry().expr / 10, name="smooth dry / 10"),
                          alpha_scale * _resonance_alpha(0.1), t_end)
    tol = 1e-6
    corrected_ok = all(r["corrected_lower_margin"] >= -tol and r["corrected_upper_margin"] >= -tol for r in (paper, weak))
    printed_fails = any(r["printed_lower_margin"] < -1e-3 or r["printed_upper_margin"] < -1e-3 for r in (paper, weak))
    status = (Status.MISPRINT if printed_fails and corrected_ok else Status.HOLDS if corrected_ok and not printed_fails
              else Status.FAILS)
    return Verdict(
        status,
        scope=f"ex:resonance (k = 2, A = 3) over [0, {t_end:g}], friction of fig:resonance and the same law / 10",
        evidence=(f"printed bounds violated by {-weak['printed_lower_margin']:.4g} (lower) and "
                  f"{-weak['printed_upper_margin']:.4g} (upper) for the law / 10 (alpha = {weak['alpha']:.4g}); "
                  f"corrected bounds hold with margins >= {min(paper['corrected_lower_margin'], weak['corrected_lower_margin']):.3g}"),
        tolerance=f"bounds hold if the margin >= -{tol:g} (trajectory accurate to ~1e-9 on this horizon); a violation counts if < -1e-3",
        printed=printed, corrected=corrected,
        consequences="eq:unboundedplus and eq:unboundedminus survive: the corrected bound still grows like (kA - alpha) t / sqrt(2k)",
        details={"paper_friction": paper, "scaled_friction": weak})


def _check_unbounded(cfg: RunConfig, sign: int, forcing: CrawlerModel | None) -> Verdict:
    t_end = 100.0 if cfg.thorough else 30.0
    run = _resonance_run(smooth_dry(), _resonance_alpha(1.0), t_end, forcing)
    slope = run["peak_slope"] if sign > 0 else -run["trough_slope"]
    bound = run["corrected_slope_bound"]
    ok = slope >= bound - 1e-6
    what = "limsup w = +infinity" if sign > 0 else "liminf w = -infinity"
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"ex:resonance, fig:resonance's data, [0, {t_end:g}]",
        evidence=(f"{what}: w at the {'peaks t_h' if sign > 0 else 'troughs tau_h'} grows linearly with slope "
                  f"{slope:.4g} >= (kA - alpha)/sqrt(2k) = {bound:.4g} (last value {run['last_peak' if sign > 0 else 'last_trough']:.4g})"),
        tolerance="linear fit over the peaks; the slope must reach the corrected lower bound (the only rigorous one)",
        details=run)


def check_unbounded_plus(cfg: RunConfig, *, forcing: CrawlerModel | None = None) -> Verdict:
    """eq:unboundedplus: limsup w = +infinity, with growth at the peaks >= (kA - alpha)/sqrt(2k).

    Paper: eq:unboundedplus, ex:resonance.
    """
    return _check_unbounded(cfg, +1, forcing)


def check_unbounded_minus(cfg: RunConfig, *, forcing: CrawlerModel | None = None) -> Verdict:
    """eq:unboundedminus: liminf w = -infinity, with growth at the troughs >= (kA - alpha)/sqrt(2k).

    Paper: eq:unboundedminus, ex:resonance.
    """
    return _check_unbounded(cfg, -1, forcing)


def check_nonresonant(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """stmt:nonresonant: L_1 = cos t, k = 2, the same friction: a periodic attractor is found and attracts.

    The statement only says numerics 'suggest' an attractor; HOLDS means: shooting from several starts
    converged to one fixed point with multipliers inside the unit circle and forward solutions reach it.

    Paper: stmt:nonresonant.
    """
    model = ex_nonresonant() if model is None else model
    rng = np.random.default_rng(cfg.seed + 5)
    starts = cfg.budget(2, 10)
    try:
        base = _cycle(model)
    except IntegrationError as exc:
        return Verdict(Status.FAILS, scope=f"{model.name}, shooting from rest",
                       evidence=f"no periodic attractor found: {exc.one_line()}",
                       tolerance="Newton stalls when |G| does not halve in 5 iterations (an attracting cycle halves it)",
                       details={"reason": exc.one_line()})
    found = []
    for y0 in [model.initial_reduced()] + _random_states(rng, model, starts, 5.0):
        try:
            found.append(float(np.max(np.abs(newton_shooting(model, initial=y0).state0 - base.state0))))
        except IntegrationError as exc:
            found.append(float("nan"))
            del exc
    fl = floquet(model, base)
    final = simulate(model, model.initial_reduced(), (0.0, 12 * model.T)).final
    dist = float(np.max(np.abs(final - base.state0)))
    ga = gait(model, base)
    ok = all(np.isfinite(found)) and max(found) <= SAME_CYCLE_ATOL and fl.spectral_radius < 1 and dist <= 1e-8
    return Verdict(
        Status.HOLDS if ok else Status.UNDETERMINED,
        scope=f"L_1 = cos t, k = 2, F of fig:resonance; {len(found)} shooting starts, one forward solution of 12 periods",
        evidence=(f"one cycle from every start (spread {np.nanmax(found):.2g}), rho = {fl.spectral_radius:.4g}, forward "
                  f"solution within {dist:.2g}; mean velocity {ga.mean_velocity:.6g}") if ok else
        f"no single attracting cycle: spreads {found}, rho {fl.spectral_radius:.4g}, forward distance {dist:.3g}",
        tolerance=f"fixed points equal to {SAME_CYCLE_ATOL:g}; forward distance <= 1e-8 (rho^12 ~ 1e-17 once in the linear regime; the far start needs a few periods to get there)",
        details={"spreads": found, "spectral_radius": fl.spectral_radius, "forward_distance": dist,
                 "mean_velocity": ga.mean_velocity, "state0": base.state0.tolist()})


# ---------------------------------------------------------------------------------------------------
# Section 3: reconstruction and relative periodicity; Section 2 / appendix: global existence


def check_reconstruction(cfg: RunConfig, *, sign: int = 1) -> Verdict:
    """lemma:reconst / eq:reconstruction: x_1 = int v_1, x_i = x_{i-1} + z_{i-1} solves eq:2n_system, and on
    the cycle x(T) - x(0) = g* 1 with g* = int_0^T v_1 computed by quadrature of the reduced solution.

    ``sign = -1`` reconstructs with x_i = x_{i-1} - z_{i-1} (the altered lemma a test feeds in).

    Paper: lemma:reconst, eq:reconstruction.
    """
    rows = []
    ok = True
    for model in (cubic_chain(3), ex_linear()):
        orbit = _cycle(model)
        n = model.n
        red = simulate(model, orbit.state0, (0.0, model.T), dense_output=True)
        g_quad, _ = quad(lambda s: float(red.sol(s)[n - 1]), 0.0, model.T, epsabs=1e-13, epsrel=1e-13, limit=200)
        ts = np.linspace(0.0, model.T, 101)
        x1 = np.array([quad(lambda s: float(red.sol(s)[n - 1]), 0.0, tj, epsabs=1e-13, limit=200)[0] for tj in ts])
        zs = red.sol(ts)[: n - 1]
        x_rec = np.vstack([x1, x1 + sign * np.cumsum(zs, axis=0)])  # lemma:reconst: x_i = x_{i-1} + z_{i-1}
        full = simulate(model, cycle_initial_full(model, orbit), (0.0, model.T), coords="full", t_eval=ts)
        sol_defect = float(np.max(np.abs(full.x - x_rec)))
        trans = full.x[:, -1] - full.x[:, 0]
        phase_defect = float(np.max(np.abs(trans - g_quad)))
        good = sol_defect <= 1e-9 and phase_defect <= 1e-9
        ok &= good
        rows.append({"model": model.name, "reconstruction_vs_full_solution": sol_defect, "g_quadrature": g_quad,
                     "x(T)-x(0)-g*1": phase_defect})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope="cubic-chain-3 and ex:linear cycles",
        evidence=(f"reconstructed x agrees with an independent integration of eq:2n_system to "
                  f"{max(r['reconstruction_vs_full_solution'] for r in rows):.2g}; x(T) - x(0) = g* 1 to "
                  f"{max(r['x(T)-x(0)-g*1'] for r in rows):.2g}"),
        tolerance="1e-9: both integrations at rtol 1e-12 and quad to 1e-13 over one period",
        details={"models": rows})


def check_relative_periodic(cfg: RunConfig, *, periodic: bool = False) -> Verdict:
    """def:relativeperiodic: on the computed cycle (x(T), x'(T)) = Gamma_g (x(0), x'(0)).

    ``periodic=True`` checks the altered claim g = 0 (plain periodicity of x), false for competent gaits.

    Paper: def:relativeperiodic, eq:symmetryaction.
    """
    rows = []
    for model in (ex_linear(), cubic_chain(3), ex_nonresonant()):
        orbit = _cycle(model)
        ga = gait(model, orbit)
        full = full_floquet(model, orbit)
        one = float(np.min(np.abs(full.multipliers - 1.0)))
        red = float(np.min(np.abs(floquet(model, orbit).multipliers - 1.0)))
        spread = ga.translation_spread if not periodic else ga.translation_spread + abs(ga.geometric_phase)
        rows.append({"model": model.name, "g": ga.geometric_phase, "translation_spread": spread,
                     "velocity_defect": ga.velocity_defect, "full_multiplier_1_distance": one,
                     "reduced_multiplier_1_distance": red})
    ok = all(r["translation_spread"] <= RELPER_ATOL and r["velocity_defect"] <= RELPER_ATOL
             and r["full_multiplier_1_distance"] <= 1e-9 for r in rows)
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope="cycles of ex:linear, cubic-chain-3, the non-resonant example",
        evidence=(f"x(T) - x(0) = g 1 to {max(r['translation_spread'] for r in rows):.2g}, v(T) = v(0) to "
                  f"{max(r['velocity_defect'] for r in rows):.2g}; the full monodromy has the multiplier 1 (to "
                  f"{max(r['full_multiplier_1_distance'] for r in rows):.1g}), the reduced one not (>= "
                  f"{min(r['reduced_multiplier_1_distance'] for r in rows):.3g})"),
        tolerance=f"{RELPER_ATOL:g}: cycle to 1e-10 carried over one period by the flow at rtol 1e-12",
        details={"models": rows})


def check_glob_existence(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:glob_existence: forward existence with growing energy input (ex:resonance over long horizons), and
    the kinetic energy below the appendix's Gronwall bound (C_0 + C^ t / 2) e^{C^ t}, C^ = |l|_inf / sqrt(m_min).

    Paper: th:glob_existence, sec:globalexistence.
    """
    t_end = 1000.0 if cfg.thorough else 100.0
    rows = []
    ok = True
    for model in ((ex_resonance(), ex_nonresonant()) if models is None else models):
        x1, v1, x2, v2 = EX_RESONANCE_INITIAL
        y0 = np.array([x1, x2, v1, v2])
        ts = np.linspace(0.0, t_end, int(20 * t_end) + 1)
        try:
            tr = simulate(model, y0, (0.0, t_end), coords="full", t_eval=ts, rtol=1e-10, atol=1e-10)
        except IntegrationError as exc:
            rows.append({"model": model.name, "error": exc.one_line()})
            ok = False
            continue
        kin = 0.5 * np.sum(model.m[:, None] * tr.v**2, axis=0)
        z = tr.z
        C0 = 0.5 * float(model.m @ y0[2:] ** 2) + 0.5 * float(np.sum(model.apply_Ash(apply_P(y0[:2])) * apply_P(y0[:2])))
        ell = np.max(np.abs(np.stack([model.ell(t) for t in np.linspace(0, model.T, 401)])))
        Chat = float(np.sqrt(model.n) * ell / np.sqrt(np.min(model.m)))
        log_bound = np.log(C0 + Chat * ts / 2) + Chat * ts
        margin = float(np.min(log_bound - np.log(np.maximum(kin, 1e-300))))
        good = margin > 0
        ok &= good
        rows.append({"model": model.name, "t_end": t_end, "max_kinetic": float(np.max(kin)),
                     "max_shape": float(np.max(np.abs(z))), "C_hat": Chat, "log_margin_to_gronwall": margin})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{', '.join(r['model'] for r in rows)} over [0, {t_end:g}] (ex:resonance's energy grows)",
        evidence=("solutions exist on the whole horizon; kinetic energy (max " + ", ".join(
            f"{r.get('max_kinetic', float('nan')):.4g}" for r in rows) + ") below the Gronwall bound (log margin >= "
            f"{min(r.get('log_margin_to_gronwall', -1.0) for r in rows):.3g})"),
        tolerance="integration at rtol 1e-10 (the bound is many orders above the energy; only blow-up would matter)",
        details={"models": rows})
