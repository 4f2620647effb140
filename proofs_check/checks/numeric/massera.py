"""Numeric checks of Section 4 (sec:massera): contraction and the Massera-type theorems.

Each check runs the dynamics (simulate, periodic, floquet, gait) on the paper's examples and on
named models that satisfy the claim's hypotheses, states its tolerance and why it suffices.

Paper: th:contrazione, cor:contrazione_lip, th:Massera_red, cor:Massera_loc.
"""

from __future__ import annotations

import numpy as np

from proofs_check.checks.numeric.cycles import (
    RELPER_ATOL,
    SAME_CYCLE_ATOL,
    paper_cycle,
    random_states,
)
from proofs_check.config import E_INCREASE_RTOL, RunConfig
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import convergence, gait
from proofs_check.dynamics.periodic import newton_shooting
from proofs_check.dynamics.lyapunov import contraction_energy
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import cubic_chain, ex_linear, lipschitz_chain
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Verdict


def _contraction_runs(model: CrawlerModel, cfg: RunConfig, scale: float, periods: int) -> dict:
    rng = np.random.default_rng(cfg.seed)
    pairs = cfg.budget(2, 10)
    ts = np.linspace(0.0, periods * model.T, 25 * periods + 1)
    worst_increase, worst_final = 0.0, 0.0
    for _ in range(pairs):
        a, b = random_states(rng, model, 2, scale)
        ta = simulate(model, a, (0.0, ts[-1]), t_eval=ts)
        tb = simulate(model, b, (0.0, ts[-1]), t_eval=ts)
        E = contraction_energy(model, ta.y, tb.y)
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
            base = paper_cycle(model)
            spread = 0.0
            for y0 in random_states(rng, model, starts, 3.0):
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
        orbit = paper_cycle(model)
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
