"""Numeric checks of Section 3 (sec:relative): relative-periodic solutions and the reconstruction.

Paper: def:relativeperiodic, lemma:reconst, eq:reconstruction.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import quad

from proofs_check.checks.numeric.cycles import RELPER_ATOL, counted, counterexample, paper_cycle
from proofs_check.config import RunConfig
from proofs_check.dynamics.floquet import floquet, full_floquet
from proofs_check.dynamics.gait import cycle_initial_full, gait
from proofs_check.dynamics.simulate import simulate
from proofs_check.examples import cubic_chain, ex_linear, ex_nonresonant
from proofs_check.results import Status, Strength, Verdict


def check_reconstruction(cfg: RunConfig, *, sign: int = 1) -> Verdict:
    """lemma:reconst / eq:reconstruction: x_1 = int v_1, x_i = x_{i-1} + z_{i-1} solves eq:2n_system, and on
    the cycle x(T) - x(0) = g* 1 with g* = int_0^T v_1 computed by quadrature of the reduced solution.

    ``sign = -1`` reconstructs with x_i = x_{i-1} - z_{i-1} (the altered lemma a test feeds in).

    Paper: lemma:reconst, eq:reconstruction.
    """
    rows = []
    ok = True
    for model in (cubic_chain(3), ex_linear()):
        orbit = paper_cycle(model)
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
                     "x(T)-x(0)-g*1": phase_defect, "initial_state": cycle_initial_full(model, orbit).tolist()})
    details: dict = {"models": rows}
    if not ok:
        bad = max(rows, key=lambda r: max(r["reconstruction_vs_full_solution"], r["x(T)-x(0)-g*1"]))
        details["counterexample"] = counterexample(bad["model"], bad["initial_state"],
                                                   reconstruction_vs_full_solution=bad["reconstruction_vs_full_solution"],
                                                   phase_defect=bad["x(T)-x(0)-g*1"])
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"the cycles of {counted(r['model'] for r in rows)}",
        evidence=(f"reconstructed x agrees with an independent integration of eq:2n_system to "
                  f"{max(r['reconstruction_vs_full_solution'] for r in rows):.2g}; x(T) - x(0) = g* 1 to "
                  f"{max(r['x(T)-x(0)-g*1'] for r in rows):.2g}"),
        tolerance="1e-9: both integrations at rtol 1e-12 and quad to 1e-13 over one period",
        strength=Strength.EVIDENCE, details=details)


def check_relative_periodic(cfg: RunConfig, *, periodic: bool = False) -> Verdict:
    """def:relativeperiodic: on the computed cycle (x(T), x'(T)) = Gamma_g (x(0), x'(0)).

    ``periodic=True`` checks the altered claim g = 0 (plain periodicity of x), false for competent gaits.

    Paper: def:relativeperiodic, eq:symmetryaction.
    """
    rows = []
    for model in (ex_linear(), cubic_chain(3), ex_nonresonant()):
        orbit = paper_cycle(model)
        ga = gait(model, orbit)
        full = full_floquet(model, orbit)
        one = float(np.min(np.abs(full.multipliers - 1.0)))
        red = float(np.min(np.abs(floquet(model, orbit).multipliers - 1.0)))
        spread = ga.translation_spread if not periodic else ga.translation_spread + abs(ga.geometric_phase)
        rows.append({"model": model.name, "g": ga.geometric_phase, "translation_spread": spread,
                     "velocity_defect": ga.velocity_defect, "full_multiplier_1_distance": one,
                     "reduced_multiplier_1_distance": red, "initial_state": cycle_initial_full(model, orbit).tolist()})

    def good(r: dict) -> bool:
        return (r["translation_spread"] <= RELPER_ATOL and r["velocity_defect"] <= RELPER_ATOL
                and r["full_multiplier_1_distance"] <= 1e-9)

    ok = all(good(r) for r in rows)
    details: dict = {"models": rows}
    if not ok:
        bad = next(r for r in rows if not good(r))
        details["counterexample"] = counterexample(bad["model"], bad["initial_state"], g=bad["g"],
                                                   translation_spread=bad["translation_spread"],
                                                   velocity_defect=bad["velocity_defect"],
                                                   full_multiplier_1_distance=bad["full_multiplier_1_distance"])
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"the cycles of {counted(r['model'] for r in rows)}",
        evidence=(f"x(T) - x(0) = g 1 to {max(r['translation_spread'] for r in rows):.2g}, v(T) = v(0) to "
                  f"{max(r['velocity_defect'] for r in rows):.2g}; the full monodromy has the multiplier 1 (to "
                  f"{max(r['full_multiplier_1_distance'] for r in rows):.1g}), the reduced one not (>= "
                  f"{min(r['reduced_multiplier_1_distance'] for r in rows):.3g})"),
        tolerance=f"{RELPER_ATOL:g}: cycle to 1e-10 carried over one period by the flow at rtol 1e-12",
        strength=Strength.EVIDENCE, details=details)
