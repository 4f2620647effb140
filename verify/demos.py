"""Teaching demos: each draws one of the paper's phenomena, computed by :mod:`proofs_check.demos`,
writes its figures and explains, with the numbers of this run, what the reader sees and which
statement of the paper it illustrates. Nothing is integrated here.

``verify demo NAME [--out DIR]`` calls :func:`run_demo`; the names are the keys of :data:`DEMOS`:

* ``resonance``: ex:resonance, the shape amplitude growing linearly under bounded friction, against the
  off-resonance contrast (stmt:nonresonant);
* ``competent``: ex:linear, three solutions converging to one gait that advances;
* ``incompetent``: prop:incomp, constant viscous friction gives zero geometric phase; a directional
  (non-viscous) law with constant coefficients advances;
* ``contraction``: th:contrazione, E (eq:defE) between two solutions decreasing to 0.

Each demo takes a few seconds; figures go to ``out/demo-<name>-<what>.png/.pdf`` (and ``.gif``).

Paper: ex:resonance, stmt:nonresonant, ex:linear, prop:incomp, th:contrazione, eq:defE, eq:dotEb.
"""

from __future__ import annotations

import pathlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check import demos as computed
from proofs_check.errors import MasseraCheckError
from verify import animation, figures
from verify.files import make_dir
from verify.report import DemoResult, FigureRef


@dataclass(frozen=True)
class Demo:
    """A demo: its name, title, the paper's section and labels it illustrates, the computation
    (:mod:`proofs_check.demos`) and the function drawing and explaining its result under a directory."""

    name: str
    title: str
    section: str
    compute: Callable[[], Any]
    render: Callable[[Any, pathlib.Path], DemoResult]

    def run(self, out: pathlib.Path) -> DemoResult:
        """Compute, then draw into ``out`` and explain."""
        return self.render(self.compute(), out)


def _lines(*items: str) -> str:
    text = "\n".join(items)
    assert 5 <= len(items) <= 12, f"an explanation has 5-12 lines, got {len(items)}"
    return text


def _save_plot(fig: Any, out: pathlib.Path, stem: str, *, label: str, title: str, caption: str) -> FigureRef:
    """Write a demo's own figure with the report's reproducible settings (figures.save_figure)."""
    return figures.save_figure(fig, out / stem, label=label, title=title, caption=caption, root=out)


# ---------------------------------------------------------------------------------------------------
# resonance


def _render_resonance(r: computed.ResonanceDemo, out: pathlib.Path) -> DemoResult:
    """ex:resonance: z(t_h) against the corrected lower bound; off resonance a cycle attracts."""
    import matplotlib.pyplot as plt

    ts, th, z_th, bound = r.t, r.peak_times, r.z_at_peaks, r.lower_bound_slope
    refs: list[FigureRef | pathlib.Path] = []
    refs.append(figures.fig_resonance(
        figures.Trajectory(t=ts, z=r.z, xbar_dot=r.xbar_dot), out / "demo-resonance-shape", root=out,
        label="demo:resonance", title="ex:resonance: the shape grows under bounded friction"))
    with plt.rc_context(figures.RC):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 5.0), sharex=True)
        a1.plot(ts, r.z, color="#d62728", lw=0.9, label="z(t), resonant forcing")
        a1.plot(th, z_th, "o", color="black", markersize=3, label="z(t_h)")
        a1.plot(th, bound * th + r.w_h, "--", color="black", lw=1.0, label="lower bound (kA - alpha) t / sqrt(2k) + w_h")
        a1.set_ylabel("$z(t)$")
        a1.legend(loc="upper left")
        a2.plot(ts, r.nonresonant_z, color="#1f77b4", lw=0.9, label="z(t), L_1 = cos t")
        for s in (1, -1):
            a2.axhline(s * r.nonresonant_cycle_amplitude, color="black", lw=0.8, linestyle=":")
        a2.set_ylabel("$z(t)$")
        a2.set_xlabel("$t$")
        a2.legend(loc="upper right")
        fig.tight_layout()
        refs.append(_save_plot(fig, out, "demo-resonance-contrast", label="demo:resonance-contrast",
                               title="Resonant and non-resonant forcing",
                               caption="Top: ex:resonance, z(t) with the values at t_h and the corrected lower bound. "
                                       "Bottom: the same crawler forced by L_1 = cos t; dotted: the cycle's amplitude."))
    alpha, alpha_paper, w = r.alpha, r.alpha_paper, r.frequency
    text = _lines(
        "ex:resonance: n = 2, k = 2, A = 3, L_1 = A cos(2t), friction F = atan(v)(5 - atan v)/4 on both blocks.",
        f"The friction is bounded: |F_1| + |F_2| <= alpha = {alpha:.4f} (the paper's 5pi/4 + pi^2/8 = {alpha_paper:.4f}),"
        f" so hyp:A4 {r.a4_status}.",
        f"The forcing is at the shape's natural frequency sqrt(2k) = {w:g}: energy is pumped in every period (eq:res_osc).",
        f"Measured: z(t_h) grows with slope {r.slope_at_peaks:.4f} per unit time (z = {z_th[-1]:.1f} at t = {th[-1]:.1f}).",
        f"The corrected lower bound (kA - alpha)/sqrt(2k) = {bound:.4f} holds; without friction the slope would be "
        f"kA/sqrt(2k) = {r.undamped_slope:.1f}.",
        f"The peaks of |z| still grow by {r.growth.relative_change:.0%} over the last quarter: no bounded solution, so"
        " th:Massera_red has nothing to start from.",
        f"Off resonance (L_1 = cos t, stmt:nonresonant) the same crawler settles on a cycle of amplitude "
        f"{r.nonresonant_cycle_amplitude:.3f}",
        f"(spectral radius rho = {r.nonresonant_spectral_radius:.4f} < 1; late |z| <= {r.nonresonant_late_amplitude:.3f}):"
        " bounded, as the paper's simulations suggest.",
    )
    return DemoResult("resonance", DEMOS["resonance"].title, DEMOS["resonance"].section, text, tuple(refs), r.values())


# ---------------------------------------------------------------------------------------------------
# competent


def _render_competent(r: computed.CompetentDemo, out: pathlib.Path) -> DemoResult:
    """ex:linear: three solutions, one gait, and the animation of the first."""
    lin = r.solutions

    def traj(d: dict) -> figures.Trajectory:
        return figures.Trajectory(t=d["t"], z=np.asarray(d["z"])[0], xbar_dot=d["barycentre_velocity"], xbar=d["barycentre"])

    refs: list[FigureRef | pathlib.Path] = [
        figures.fig_linear([traj(d) for d in lin], out / "demo-competent-solutions", root=out, label="demo:competent",
                           title="ex:linear: three solutions, one gait"),
        figures.fig_phase(np.vstack([np.asarray(d["z"])[0] for d in lin]), np.vstack([d["v"][1] - d["v"][0] for d in lin]),
                          out / "demo-competent-phase", root=out, cycle=r.cycle_shape, label="demo:competent-phase",
                          title="ex:linear: the shapes wind onto one cycle"),
        animation.gait_animation(lin[0]["t"], lin[0]["x"], out / "demo-competent-gait"),
    ]
    final, drift = r.offsets, r.offset_drift
    text = _lines(
        "ex:linear: n = 2, mu_1,2 = 2 +- sin(2 pi t), L_1 = 5 cos(2 pi t), T = 1: viscous friction that changes in time.",
        f"th:attractor_viscous: one cycle of the reduced system attracts every solution; its multipliers have "
        f"rho = {r.spectral_radius:.4f} < 1,",
        f"so the distance to the cycle shrinks by that factor every period (rate {r.rate:.4f} per unit time).",
        f"The gait advances: geometric phase g* = {r.geometric_phase:.5f} per period, mean velocity "
        f"g*/T = {r.mean_velocity:.5f} (eq:reconstruction).",
        "The three solutions of fig:linear move at "
        + ", ".join(f"{s:.5f}" for s in r.last_period_speeds) + f" during period {computed.LINEAR_PERIODS}: the same speed.",
        f"But not the same place: their barycentres differ by {final[0]:.4f} and {final[1]:.4f} after "
        f"{computed.OFFSET_PERIODS} periods,",
        f"constants (last change {max(drift):.1e}) that are not 0: same relative-periodic behaviour, different solutions.",
        "The GIF demo-competent-gait.gif shows the two blocks inching forward (two-anchor crawling).",
    )
    return DemoResult("competent", DEMOS["competent"].title, DEMOS["competent"].section, text, tuple(refs), r.values())


# ---------------------------------------------------------------------------------------------------
# incompetent


def _render_incompetent(r: computed.IncompetentDemo, out: pathlib.Path) -> DemoResult:
    """prop:incomp: the two crawlers from rest, side by side."""
    labels = ("constant viscous (n = 3)", "directional (n = 4)")
    runs = [figures.Trajectory(t=c.t, z=c.z, xbar_dot=c.barycentre_velocity, xbar=c.barycentre, label=label)
            for c, label in zip(r.runs, labels)]
    travel = r.travel
    refs: list[FigureRef | pathlib.Path] = [figures.fig_linear(
        runs, out / "demo-incompetent-compare", root=out, period=1.0, label="demo:incompetent",
        title="Incompetent and competent crawlers with constant coefficients",
        caption=("From rest: constant viscous friction (orange, n = 3) oscillates in place; directional friction "
                 "2v forward, 4v backward (violet, n = 4) advances. First link's shape, barycentre position and velocity."))]
    visc = r.directional_viscous_status
    text = _lines(
        f"prop:incomp: with constant viscous friction (here {r.viscous_model}: mu = 1, 2, 3, masses 1, 2, 1) the gait",
        f"does not advance: the cycle (rho = {r.spectral_radius_viscous:.4f}) has geometric phase "
        f"g* = {r.geometric_phase_viscous:.1e},",
        f"zero to solver precision; from rest the barycentre moves {travel[0]:.2e} in {computed.COMPARE_PERIODS} periods.",
        "The shape oscillates, but with F = mu v the mean barycentre velocity is forced to 0 (the GiMaRe argument).",
        f"Directional friction ({r.directional_model}: 2v forward, 4v backward) is also constant in time but not viscous",
        f"(eq:viscous {visc}), so prop:incomp does not apply: g* = {r.geometric_phase_directional:.5f} per period,",
        f"mean velocity {r.mean_velocity_directional:.5f}, cycle rho = {r.spectral_radius_directional:.4f}; from rest it "
        f"travels {travel[1]:.3f}.",
        "Competence needs friction that breaks the symmetry: in time (ex:linear) or in the direction of motion.",
    )
    return DemoResult("incompetent", DEMOS["incompetent"].title, DEMOS["incompetent"].section, text, tuple(refs),
                      r.values())


# ---------------------------------------------------------------------------------------------------
# contraction


def _render_contraction(r: computed.ContractionDemo, out: pathlib.Path) -> DemoResult:
    """th:contrazione: E(t) between two solutions on a semilog scale, with its kinetic part."""
    refs: list[FigureRef | pathlib.Path] = [figures.fig_convergence(
        r.t, {"E(t)": r.E, "|v - w|^2_M / 2": r.kinetic}, out / "demo-contraction-E", root=out,
        label="demo:contraction", title="th:contrazione: E between two solutions of a cubic-friction chain",
        caption=(f"E(z, zeta, v, w) of eq:defE between two solutions of {r.model} (f = (1 + sin 2 pi t / 2) v + 0.3 v^3, "
                 "k = 20) on a semilog scale, with its kinetic part."))]
    mu_hat = r.mu_hat
    text = _lines(
        f"th:contrazione on {r.model}: f = (1 + sin(2 pi t)/2) v + 0.3 v^3, a nonlinear law with mu_hat = {mu_hat:.3f} (hyp:A4).",
        "E = |v - w|_M^2/2 + |z - zeta|_Ash^2/2 (eq:defE) measures how far apart two solutions are.",
        f"By eq:dotEb, E' = -<F(t,v) - F(t,w), v - w> <= -mu_hat |v - w|^2: E never increases (largest change between "
        f"samples {r.max_relative_increase:+.1e} E(0)).",
        f"Energy bookkeeping: E(t) + (dissipated energy) = E(0) to {r.energy_identity_residual:.1e} relative.",
        f"E falls from {r.E0:.3g} to {r.E[-1]:.2e} in {computed.CONTRACTION_PERIODS} periods: the solutions merge "
        "(eq:convform, eq:convelo).",
        f"Near the cycle the decay is exponential: fitted rate {r.fitted_rate:.3f} per unit time, against "
        f"2 log(1/rho)/T = {r.predicted_rate:.3f} from its multipliers (rho = {r.spectral_radius:.4f}).",
        "E flattens where its kinetic part (red) dips, v close to w: E' vanishes there, the dissipation acts on velocities only.",
    )
    return DemoResult("contraction", DEMOS["contraction"].title, DEMOS["contraction"].section, text, tuple(refs),
                      r.values())


DEMOS: dict[str, Demo] = {
    "resonance": Demo("resonance", "Internal resonance beats bounded friction",
                      "Section 4, Example ex:resonance (eq:res_osc, eq:unboundedplus) and stmt:nonresonant",
                      computed.resonance, _render_resonance),
    "competent": Demo("competent", "A competent crawler: one gait, one speed",
                      "Section 6, Example ex:linear (fig:linear), th:attractor_viscous", computed.competent,
                      _render_competent),
    "incompetent": Demo("incompetent", "Constant viscous friction does not crawl",
                        "Section 6, Proposition prop:incomp", computed.incompetent, _render_incompetent),
    "contraction": Demo("contraction", "Two solutions contract onto each other",
                        "Section 4, Theorem th:contrazione (eq:defE, eq:dotEb)", computed.contraction,
                        _render_contraction),
}


def run_demo(name: str, out: pathlib.Path) -> DemoResult:
    """Run the demo ``name``, writing its figures under ``out``; MasseraCheckError for an unknown name.

    Paper: see the demo's ``section``.
    """
    if name not in DEMOS:
        import difflib

        close = difflib.get_close_matches(name, DEMOS, n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise MasseraCheckError(f"unknown demo '{name}'", fix=f"{hint}demos are: {', '.join(DEMOS)}")
    out = make_dir(out)
    return DEMOS[name].run(out)
