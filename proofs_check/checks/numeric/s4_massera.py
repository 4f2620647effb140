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
    counted,
    counterexample,
    paper_cycle,
    random_states,
    without_cycle,
)
from proofs_check.config import E_INCREASE_RTOL, RunConfig
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import convergence, gait
from proofs_check.dynamics.lyapunov import contraction_energy
from proofs_check.dynamics.periodic import newton_shooting
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import cubic_chain, ex_linear, lipschitz_chain
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength, Verdict


def _contraction_runs(model: CrawlerModel, cfg: RunConfig, scale: float, periods: int) -> dict:
    rng = np.random.default_rng(cfg.seed)
    pairs = cfg.budget(2, 10)
    ts = np.linspace(0.0, periods * model.T, 25 * periods + 1)
    worst_increase, worst_final = 0.0, 0.0
    worst_pair: list = []
    for _ in range(pairs):
        a, b = random_states(rng, model, 2, scale)
        ta = simulate(model, a, (0.0, ts[-1]), t_eval=ts)
        tb = simulate(model, b, (0.0, ts[-1]), t_eval=ts)
        E = contraction_energy(model, ta.y, tb.y)
        increase, final = float(np.max(np.diff(E)) / E[0]), float(E[-1] / E[0])
        if not worst_pair or (increase, final) > (worst_increase, worst_final):
            worst_pair = [a.tolist(), b.tolist()]
        worst_increase = max(worst_increase, increase)
        worst_final = max(worst_final, final)
    return {"model": model.name, "pairs": pairs, "periods": periods, "max_relative_increase": worst_increase,
            "max_E_end_over_E0": worst_final, "worst_pair": worst_pair}


def _contraction_counterexample(runs: list[dict]) -> dict:
    """The pair of the run whose E rose (or decayed) worst: its starts and the measured E figures."""
    bad = max(runs, key=lambda r: (r["max_relative_increase"] > E_INCREASE_RTOL, r["max_relative_increase"],
                                   r["max_E_end_over_E0"]))
    return counterexample(bad["model"], bad["worst_pair"][0], other_initial_state=bad["worst_pair"][1],
                          max_relative_increase=bad["max_relative_increase"], E_end_over_E0=bad["max_E_end_over_E0"])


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
        scope=f"{counted(r['model'] for r in runs)}; {sum(r['pairs'] for r in runs)} random pairs over {periods} periods",
        evidence=(f"E(t) never increased by more than {inc:.2g} E(0) between samples; E(end)/E(0) <= {fin:.2g}"
                  if ok else f"E increased by {inc:.3g} E(0) or E(end)/E(0) = {fin:.3g} did not decay"),
        tolerance=(f"increments <= {E_INCREASE_RTOL:g} E(0) (rtol 1e-12 integration noise ~1e-11 relative); "
                   "decay to <= 1e-6 E(0) (rho^periods of the slowest multiplier is below 1e-3)"),
        strength=Strength.EVIDENCE,
        details={"runs": runs, **({} if ok else {"counterexample": _contraction_counterexample(runs)})})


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
        scope=f"1 model: {model.name}; {run['pairs']} random pairs, |v(0)| ~ 20",
        evidence=(f"E decreasing (max increment {run['max_relative_increase']:.2g} E(0)), "
                  f"E(end)/E(0) = {run['max_E_end_over_E0']:.2g}"),
        tolerance=f"as th:contrazione: increments <= {E_INCREASE_RTOL:g} E(0), decay to <= 1e-6 E(0)",
        strength=Strength.EVIDENCE,
        details={"run": run, **({} if ok else {"counterexample": _contraction_counterexample([run])})})


def _massera_models() -> list[CrawlerModel]:
    return [cubic_chain(3), lipschitz_chain(3)]


def check_massera_red(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:Massera_red: one periodic attractor; shooting from many starts finds one fixed point, forward
    solutions converge to it.

    ``models`` (default: two models satisfying (A1)-(A5)) lets a test feed one outside the hypotheses; a
    model on which no cycle is found is a counterexample only if its solutions are measured unbounded
    (numeric.cycles.without_cycle), otherwise the verdict is undetermined.

    Paper: th:Massera_red.
    """
    rng = np.random.default_rng(cfg.seed)
    starts = cfg.budget(3, 12)
    periods = 60 if cfg.thorough else 30
    rows = []
    failures: list[dict] = []
    unknown: list[dict] = []
    for model in (_massera_models() if models is None else models):
        try:
            base = paper_cycle(model)
            spread, worst_start = 0.0, None
            for y0 in random_states(rng, model, starts, 3.0):
                other = newton_shooting(model, initial=y0)
                gap = float(np.max(np.abs(other.state0 - base.state0)))
                if gap >= spread:
                    spread, worst_start = gap, y0
            y0 = 3.0 * rng.standard_normal(2 * model.n - 1)
            final = simulate(model, y0, (0.0, periods * model.T)).final
            rho = floquet(model, base).spectral_radius
        except IntegrationError as exc:
            refuted, info = without_cycle(model, exc.one_line())
            rows.append({"model": model.name, "no_cycle": exc.one_line()})
            (failures if refuted else unknown).append(info)
            continue
        dist = float(np.max(np.abs(final - base.state0)))
        bound = 10.0 * rho**periods * (1.0 + float(np.max(np.abs(y0 - base.state0))))
        rows.append({"model": model.name, "starts": starts, "fixed_point_spread": spread,
                     "forward_distance": dist, "forward_periods": periods, "spectral_radius": rho,
                     "residual": base.residual, "error_estimate": base.error_estimate})
        if spread > SAME_CYCLE_ATOL:
            failures.append(counterexample(model, worst_start, fixed_point_spread=spread,
                                           first_cycle=base.state0.tolist()))
        elif dist > max(bound, 1e-9):
            failures.append(counterexample(model, y0, forward_distance=dist, forward_periods=periods,
                                           allowed=max(bound, 1e-9), spectral_radius=rho))
    scope = f"{counted(r['model'] for r in rows)}; {starts} shooting starts each + a forward solution"
    tolerance = (f"fixed points equal to {SAME_CYCLE_ATOL:g} (each to 1e-10 by the Newton estimate); forward "
                 "distance <= 10 rho^periods |y0 - eta*| (the Floquet rate), floored at 1e-9")
    if failures:
        bad = failures[0]
        return Verdict(Status.FAILS, scope, f"no single attracting fixed point on {bad['model']}: "
                       + (f"its solutions grow (growth exponent {bad['growth_exponent']:.3g}), there is no cycle"
                          if "growth_exponent" in bad else
                          f"two starts reach fixed points {bad['fixed_point_spread']:.3g} apart" if "fixed_point_spread" in bad
                          else f"a forward solution is {bad['forward_distance']:.3g} from the cycle after {periods} "
                               f"periods (allowed {bad['allowed']:.3g})"),
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={"models": rows, "counterexample": failures[0], "undecided": unknown})
    if unknown:
        return Verdict(Status.UNDETERMINED, scope, f"no cycle found on {unknown[0]['model']}, and its solutions are "
                       f"not measured unbounded: {unknown[0]['no_cycle']}", tolerance=tolerance,
                       strength=Strength.EVIDENCE, details={"models": rows, "undecided": unknown})
    return Verdict(
        Status.HOLDS, scope,
        ("every start found the same fixed point (spread <= "
         f"{max(r['fixed_point_spread'] for r in rows):.2g}); forward solutions within "
         f"{max(r['forward_distance'] for r in rows):.2g} after {periods} periods"),
        tolerance=tolerance, strength=Strength.EVIDENCE, details={"models": rows})


def check_massera_loc(cfg: RunConfig, *, positions: bool = False,
                      models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """cor:Massera_loc: a unique relative-periodic behaviour attracting shape and velocities (def:asympt_gait).

    The reconstructed x* is relative-periodic; translates Gamma_g x* are solutions; an arbitrary solution
    converges in shape and velocity (eq:conv_shape, eq:conv_vel) with its barycentre at a constant offset.

    ``positions=True`` checks the stronger, false statement x - x* -> 0 (tests use it as the altered claim);
    ``models`` (default cubic-chain-3 and ex:linear) lets a test feed a model outside the hypotheses.

    Paper: cor:Massera_loc, def:asympt_gait, eq:conv_shape, eq:conv_vel.
    """
    rng = np.random.default_rng(cfg.seed + 1)
    periods = 30 if cfg.thorough else 20
    rows = []
    failures: list[dict] = []
    unknown: list[dict] = []
    for model in ((cubic_chain(3), ex_linear()) if models is None else models):
        n = model.n
        try:
            orbit = paper_cycle(model)
            ga = gait(model, orbit)
            y0 = np.concatenate([rng.standard_normal(n) * 2.0, rng.standard_normal(n) * 2.0])
            conv = convergence(model, orbit, y0, periods, g=ga.geometric_phase)
        except IntegrationError as exc:
            refuted, info = without_cycle(model, exc.one_line())
            rows.append({"model": model.name, "no_cycle": exc.one_line()})
            (failures if refuted else unknown).append(info)
            continue
        offset_change = float(abs(conv.offset[-1] - conv.offset[-2]))
        good = (conv.shape[-1] <= 1e-7 and conv.velocity[-1] <= 1e-7 and offset_change <= 1e-7
                and ga.translation_spread <= RELPER_ATOL and ga.velocity_defect <= RELPER_ATOL)
        if positions:
            good &= abs(float(conv.offset[-1])) <= 1e-7
        rows.append({"model": model.name, "shape_distance": float(conv.shape[-1]),
                     "velocity_distance": float(conv.velocity[-1]), "barycentre_offset": float(conv.offset[-1]),
                     "offset_change_last_period": offset_change, "rate": conv.rate,
                     "geometric_phase": ga.geometric_phase})
        if not good:
            failures.append(counterexample(model, y0, **{k: v for k, v in rows[-1].items() if k != "model"},
                                           translation_spread=ga.translation_spread,
                                           velocity_defect=ga.velocity_defect, periods=periods))
    scope = f"{counted(r['model'] for r in rows)}; a random start each, {periods} periods"
    tolerance = "distances <= 1e-7 after the transient (rho^periods < 1e-8); offset change per period <= 1e-7"
    if failures:
        bad = failures[0]
        return Verdict(Status.FAILS, scope,
                       f"the claimed convergence to x* fails on {bad['model']}: "
                       + (f"the solution from the recorded start is {bad['shape_distance']:.3g} (shape), "
                          f"{bad['velocity_distance']:.3g} (velocity) from x* after {periods} periods, its barycentre "
                          f"offset {bad['barycentre_offset']:.4g}" if "shape_distance" in bad
                          else f"its solutions grow (exponent {bad['growth_exponent']:.3g}), no cycle exists"),
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={"models": rows, "counterexample": bad, "undecided": unknown})
    if unknown:
        return Verdict(Status.UNDETERMINED, scope, f"no cycle found on {unknown[0]['model']}, and its solutions are "
                       f"not measured unbounded: {unknown[0]['no_cycle']}", tolerance=tolerance,
                       strength=Strength.EVIDENCE, details={"models": rows, "undecided": unknown})
    return Verdict(
        Status.HOLDS, scope,
        (f"shape/velocity distances to x* <= {max(max(r['shape_distance'], r['velocity_distance']) for r in rows):.2g}; "
         f"barycentre offsets settle ({', '.join(format(r['barycentre_offset'], '.4g') for r in rows)})"),
        tolerance=tolerance, strength=Strength.EVIDENCE, details={"models": rows})
