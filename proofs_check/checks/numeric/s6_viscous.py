"""Numeric checks of Section 6 (sec:viscous): incompetence and Example ex:linear.

Paper: prop:incomp, ex:linear.
"""

from __future__ import annotations

import numpy as np

from proofs_check.checks.numeric.cycles import counted, counterexample, paper_cycle
from proofs_check.config import RunConfig
from proofs_check.dynamics.gait import cycle_initial_full, gait
from proofs_check.dynamics.simulate import simulate
from proofs_check.examples import (
    EX_LINEAR_INITIALS,
    constant_viscous,
    ex_linear,
    ex_linear_printed,
)
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.results import Status, Strength, Verdict


def check_incomp(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """prop:incomp: constant viscous friction gives zero geometric phase (incompetent crawler).

    Paper: prop:incomp.
    """
    rows = []
    for model in ((constant_viscous(3), constant_viscous(4)) if models is None else models):
        orbit = paper_cycle(model)
        rows.append({"model": model.name, "geometric_phase": gait(model, orbit).geometric_phase,
                     "initial_state": cycle_initial_full(model, orbit).tolist()})
    contrast = gait(ex_linear(), paper_cycle(ex_linear())).geometric_phase
    tol = 1e-10
    worst = max(abs(r["geometric_phase"]) for r in rows)
    ok = worst <= tol
    details: dict = {"models": rows, "ex_linear_geometric_phase": contrast}
    if not ok:
        bad = max(rows, key=lambda r: abs(r["geometric_phase"]))
        details["counterexample"] = counterexample(bad["model"], bad["initial_state"], geometric_phase=bad["geometric_phase"])
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=counted(r["model"] for r in rows) + (" (constant viscous, unequal masses and coefficients)"
                                                   if models is None else ""),
        evidence=(f"|g*| <= {worst:.2g} (zero to solver precision); contrast: time-dependent ex:linear has "
                  f"g* = {contrast:.6g}") if ok else f"g* = {details['counterexample']['geometric_phase']:.6g} != 0 on "
                                                     f"{details['counterexample']['model']}",
        tolerance=f"|g*| <= {tol:g}: x_1(T) - x_1(0) is integrated to ~1e-12 and the cycle is known to 1e-10",
        strength=Strength.EVIDENCE, details=details)


def _ex_linear_limits(model: CrawlerModel, periods: int) -> dict:
    orbit = paper_cycle(model)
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


def check_ex_linear(cfg: RunConfig, *, offsets_vanish: bool = False, model: CrawlerModel | None = None) -> Verdict:
    """ex:linear: the three solutions of fig:linear converge to one relative-periodic behaviour; the
    barycentre offsets converge to nonzero constants; the limit average velocity (both forms).

    ``offsets_vanish=True`` checks the altered claim that all solutions converge to the same solution;
    ``model`` replaces ex:linear (a two-block model; a test passes one with negative friction).

    Paper: ex:linear, fig:linear, eq:example.
    """
    periods = 25
    data = _ex_linear_limits(ex_linear() if model is None else model, periods)
    printed = _ex_linear_limits(ex_linear_printed(), periods)
    nonzero = min(abs(o) for o in data["offsets"]) > 1e-3
    converged = [d <= 1e-8 for d in data["distance_to_cycle"]]
    settled = [d <= 1e-8 for d in data["offset_drift"]]
    ok = all(converged) and all(settled) and (nonzero != offsets_vanish)
    details: dict = {"data_form": data, "printed_form": printed}
    if not ok:
        j = converged.index(False) if not all(converged) else (1 + settled.index(False) if not all(settled) else 0)
        q = EX_LINEAR_INITIALS[j]
        details["counterexample"] = counterexample(data["model"], [q[0], q[2], q[1], q[3]],
                                                   distance_to_cycle=data["distance_to_cycle"][j], periods=periods,
                                                   offsets=data["offsets"], offset_drift=data["offset_drift"])
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=(f"1 model: {data['model']}" + (" with the stated data (L_1 = 5 cos 2 pi t)" if model is None else "")
               + "; eq:example as printed recorded alongside"),
        evidence=((f"all three fig:linear solutions reach the cycle (distance <= {max(data['distance_to_cycle']):.2g}); "
                   if ok else f"the claim fails on {data['model']}: distances to the cycle after {periods} periods "
                   + ", ".join(f"{d:.3g}" for d in data["distance_to_cycle"]) + "; ")
                  + f"barycentre offsets -> {', '.join(f'{o:.6g}' for o in data['offsets'])} "
                  + ("(nonzero)" if nonzero else "(zero)") + f"; limit mean velocity "
                  f"{data['mean_velocity']:.10g} (data) and {printed['mean_velocity']:.10g} (eq:example as printed)"),
        tolerance="distances and offset drift <= 1e-8 after 25 periods (rho^25 = e^-25); offsets nonzero if > 1e-3",
        strength=Strength.EVIDENCE, details=details)


def _swap_shift(model: CrawlerModel, t: float, y: np.ndarray, shift: float = 0.5) -> float:
    """|f(t, y) - S f(t + shift, S y)|_inf with S swapping blocks 1, 2 (positions and velocities)."""
    S = np.array([1, 0, 3, 2])
    lhs = model.full_rhs(t, y)
    rhs = model.full_rhs(t + shift, y[S])[S]
    return float(np.max(np.abs(lhs - rhs)))


def check_ex_linear_half_period(cfg: RunConfig, *, shift_samples: int = 100,
                                models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """stmt:ex-linear-half-period: the barycentre velocity on the cycle is exactly 1/2-periodic.

    (x1, x2)(t) -> (x2, x1)(t + 1/2) maps solutions of the data system to solutions (mu_1(t + 1/2) =
    mu_2(t), L(t + 1/2) = -L(t)); the cycle is unique, so z*(t + 1/2) = -z*(t), v1*(t + 1/2) = v2*(t), and
    (v1* + v2*)/2 has period 1/2. Checked on the vector field at random points and on the cycle.

    ``shift_samples`` of 200 per period is the shift (100 = 1/2; a test alters it); ``models`` (default
    ex:linear in both forms) lets a test feed a two-block model without the symmetry.

    Paper: ex:linear, fig:linear (subfig:velzoom).
    """
    rng = np.random.default_rng(cfg.seed + 3)
    rows: dict = {}
    failures: list[dict] = []
    for model in ((ex_linear(), ex_linear_printed()) if models is None else models):
        points = [(float(rng.uniform(0, 1)), 5 * rng.standard_normal(4)) for _ in range(50)]
        defects = [_swap_shift(model, t, y, shift_samples / 200) for t, y in points]
        worst = int(np.argmax(defects))
        sym = defects[worst]
        orbit = paper_cycle(model)
        ts = np.linspace(0.0, 1.0, 201)
        start = cycle_initial_full(model, orbit)
        tr = simulate(model, start, (0.0, 1.0), coords="full", t_eval=ts)
        h = shift_samples  # index of t + shift
        z, v = tr.z[0], tr.v
        dz = float(np.max(np.abs(z[h:] + z[: 201 - h])))
        dv = float(np.max(np.abs(v[0, h:] - v[1, : 201 - h])))
        vb = 0.5 * (v[0] + v[1])
        dvb = float(np.max(np.abs(vb[h:] - vb[: 201 - h])))
        rows[model.name] = {"vector_field_symmetry_defect": sym, "z_antisymmetry": dz, "v_swap": dv,
                            "barycentre_velocity_half_period": dvb}
        if sym > 1e-12:
            failures.append(counterexample(model, points[worst][1], t=points[worst][0],
                                           vector_field_symmetry_defect=sym, shift=shift_samples / 200))
        elif max(dz, dv, dvb) > 1e-9:
            failures.append(counterexample(model, start, z_antisymmetry=dz, v_swap=dv,
                                           barycentre_velocity_half_period=dvb, shift=shift_samples / 200))
    ok = not failures
    d = next(iter(rows.values()))
    details = {**rows, **({} if ok else {"counterexample": failures[0]})}
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=counted(rows) + (" (ex:linear, data form and eq:example as printed)" if models is None else ""),
        evidence=(f"the 1/2-periodicity is exact: the symmetry holds on the vector field (defect {d['vector_field_symmetry_defect']:.1g}); "
                  f"on the cycle |z*(t+1/2)+z*(t)| <= {d['z_antisymmetry']:.1g}, |v1*(t+1/2)-v2*(t)| <= {d['v_swap']:.1g}")
        if ok else (f"the shift by {shift_samples / 200:g} period is not a symmetry of {failures[0]['model']}: "
                    + ", ".join(f"{k} = {v:.3g}" for k, v in failures[0].items() if isinstance(v, float))),
        tolerance="1e-12 on the vector field (rounding); 1e-9 on the cycle (cycle to 1e-10, integration to 1e-12)",
        strength=Strength.EVIDENCE, details=details)


def check_ex_linear_competent(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """stmt:ex-linear-competent: a nonzero limit average velocity (competent crawler).

    Paper: ex:linear.
    """
    model = ex_linear() if model is None else model
    orbit = paper_cycle(model)
    ga = gait(model, orbit)
    printed = gait(ex_linear_printed(), paper_cycle(ex_linear_printed())).mean_velocity
    ok = abs(ga.mean_velocity) > 1e3 * max(orbit.error_estimate, 1e-12)
    details = {"mean_velocity": ga.mean_velocity, "mean_velocity_printed_form": printed,
               "error_estimate": orbit.error_estimate}
    if not ok:
        details["counterexample"] = counterexample(model, cycle_initial_full(model, orbit), mean_velocity=ga.mean_velocity,
                                                   error_estimate=orbit.error_estimate)
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"1 model: {model.name}; eq:example as printed recorded",
        evidence=(f"limit mean velocity g*/T = {ga.mean_velocity:.10g} (eq:example as printed: {printed:.10g}, the "
                  "mirror image x -> -x)" + ("" if ok else ": zero within the cycle's error, not competent")),
        tolerance="nonzero if |g*/T| exceeds 1000 x the cycle's error estimate",
        strength=Strength.EVIDENCE, details=details)
