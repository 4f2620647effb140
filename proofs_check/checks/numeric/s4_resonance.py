"""Numeric checks of Example ex:resonance (Section 4) and the remark after it.

Paper: ex:resonance, eq:unboundedplus, eq:unboundedminus, stmt:res-integral, stmt:nonresonant.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.numeric.cycles import (
    SAME_CYCLE_ATOL,
    paper_cycle,
    random_states,
)
from proofs_check.config import RunConfig
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import gait
from proofs_check.dynamics.periodic import newton_shooting
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import (
    EX_RESONANCE_INITIAL,
    RESONANCE_A,
    RESONANCE_K,
    ex_nonresonant,
    ex_resonance,
)
from proofs_check.friction import FrictionLaw, smooth_dry
from proofs_check.model import CrawlerModel
from proofs_check.paper import Judged
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Status, Strength, Verdict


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
    """``scale`` times stmt:res-alpha's alpha as the registry prints it."""
    part = paper_statement("stmt:res-alpha").part("alpha")
    return scale * float(part.parse(part.printed, where="stmt:res-alpha.alpha"))


#: a judged bound holds on a run if its margin is >= -BOUND_TOL (the trajectory is accurate to ~1e-9 on
#: this horizon) and is violated if the margin is < -BOUND_VIOLATION (far above the integration error)
BOUND_TOL, BOUND_VIOLATION = 1e-6, 1e-3


def _bound_margins(law: FrictionLaw, alpha: float, t_end: float, lower, upper) -> dict:
    """Simulate ex:resonance with friction ``law``; the smallest margins of w - w_h above ``lower(alpha, t)``
    and below ``upper(alpha, t)`` (numpy functions of the judged bounds with k, A of the example)."""
    k = float(RESONANCE_K)
    base = ex_resonance()
    model = CrawlerModel(name="ex:resonance", period=base.period, masses=base.masses, stiffness=base.stiffness,
                         friction=(law, law), rest_lengths=base.rest_lengths)
    w = np.sqrt(2 * k)
    x1, v1, x2, v2 = EX_RESONANCE_INITIAL
    ts = np.linspace(0.0, t_end, int(200 * t_end) + 1)
    tr = simulate(model, np.array([x1, x2, v1, v2]), (0.0, t_end), coords="full", t_eval=ts)
    wh = (x2 - x1) * np.cos(w * ts) + (v2 - v1) / w * np.sin(w * ts)
    dev = tr.z[0] - wh
    low, up = dev - lower(alpha, ts), upper(alpha, ts) - dev
    return {"law": law.name, "alpha": alpha, "t_end": t_end, "lower_margin": float(np.min(low)),
            "upper_margin": float(np.min(up)), "t_lower": float(ts[np.argmin(low)]), "t_upper": float(ts[np.argmin(up)])}


def check_resonance_bound(cfg: RunConfig, statement: Judged | None = None, *, alpha_scale: float = 1.0) -> Verdict:
    """ex:resonance's two-sided bound lower(t) <= w - w_h <= upper(t), the judged parts of stmt:res-integral.

    Printed: (-+alpha + kA sin(sqrt(2k) t)) t; corrected: the same divided by sqrt(2k). Checked along
    simulated solutions with the paper's friction and with the same law scaled by 1/10 (alpha/10, still
    in (0, kA)), where the printed lower bound fails at the peaks. ``alpha_scale`` multiplies alpha in
    both bounds (1 for the paper; a test alters it). ``statement`` defaults to the paper's.

    Paper: ex:resonance, eq:res_osc, stmt:res-integral.
    """
    statement = Judged(paper_statement("stmt:res-integral")) if statement is None else statement
    t_end = 100.0 if cfg.thorough else 30.0
    k, A, al, t = (SYMBOLS[x] for x in ("k", "A", "alpha", "t"))
    data = {k: RESONANCE_K, A: RESONANCE_A}
    laws = ((smooth_dry(), _resonance_alpha(1.0)),
            (FrictionLaw(smooth_dry().expr / 10, name="smooth dry / 10"), _resonance_alpha(0.1)))
    scope = f"ex:resonance (k = 2, A = 3) over [0, {t_end:g}], friction of fig:resonance and the same law / 10"

    def decide(v) -> Decision:
        lower, upper = (sp.lambdify((al, t), v[side].subs(data), "numpy") for side in ("lower", "upper"))
        runs = [_bound_margins(law, alpha_scale * a, t_end, lower, upper) for law, a in laws]
        worst = min(min(r["lower_margin"], r["upper_margin"]) for r in runs)
        text = "; ".join(f"{r['law']} (alpha = {r['alpha']:.4g}): margins {r['lower_margin']:.4g} (lower, t = "
                         f"{r['t_lower']:.4g}), {r['upper_margin']:.4g} (upper, t = {r['t_upper']:.4g})" for r in runs)
        if worst >= -BOUND_TOL:
            return Decision(True, f"both bounds hold along the runs: {text}", scope, Strength.EVIDENCE)
        bad = next(r for r in runs if min(r["lower_margin"], r["upper_margin"]) == worst)
        if worst < -BOUND_VIOLATION:
            return Decision(False, f"bound violated: {text}", scope, Strength.EVIDENCE, bad)
        return Decision(None, f"margin {worst:.3g} within the integration error: {text}", scope, Strength.EVIDENCE)

    return judge(statement, ("lower", "upper"), decide,
                 latex=lambda v: sp.latex(sp.Le(v["lower"] + sp.Symbol("w_h"), sp.Symbol("w(t)"))) + r",\ "
                 + sp.latex(sp.Le(sp.Symbol("w(t)"), v["upper"] + sp.Symbol("w_h"))),
                 tolerance=f"bounds hold if the margin >= -{BOUND_TOL:g} (trajectory accurate to ~1e-9 on this "
                           f"horizon); a violation counts if < -{BOUND_VIOLATION:g}",
                 consequences="eq:unboundedplus and eq:unboundedminus survive: the corrected bound still grows like "
                              "(kA - alpha) t / sqrt(2k)")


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
        base = paper_cycle(model)
    except IntegrationError as exc:
        return Verdict(Status.FAILS, scope=f"{model.name}, shooting from rest",
                       evidence=f"no periodic attractor found: {exc.one_line()}",
                       tolerance="Newton stalls when |G| does not halve in 5 iterations (an attracting cycle halves it)",
                       details={"reason": exc.one_line()})
    found = []
    for y0 in [model.initial_reduced()] + random_states(rng, model, starts, 5.0):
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
