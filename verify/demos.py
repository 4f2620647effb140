"""Teaching demos: each runs one of the paper's phenomena, writes its figures and explains, with the
numbers of this run, what the reader sees and which statement of the paper it illustrates.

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

import math
import pathlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from proofs_check.errors import MasseraCheckError
from verify import figures
from verify.report import FigureRef

#: time span of the resonance demo: ~19 periods T = pi, enough for a clean linear fit of the peaks
RESONANCE_T_END = 60.0
#: samples per unit time of the resonance runs (z oscillates with period pi; 100 resolves it for plots)
RESONANCE_SAMPLES_PER_TIME = 100
#: periods of ex:linear shown (the transient is over after ~6, as in fig:linear)
LINEAR_PERIODS = 10
#: periods over which the barycentre offsets of ex:linear's solutions are followed (rho^20 ~ 2e-9)
OFFSET_PERIODS = 20
#: periods of the incompetent/competent comparison
COMPARE_PERIODS = 10
#: periods of the contraction demo, samples per period: E falls by rho^2 ~ 0.14 per period
CONTRACTION_PERIODS = 12
CONTRACTION_SAMPLES = 50
#: E below this is integration noise (distances ~1e-10) and is left out of the rate fit
E_FLOOR = 1e-18



@dataclass(frozen=True)
class DemoResult:
    """What a demo did: a teaching ``explanation`` (plain text, 5-12 lines, this run's numbers in it),
    the figures written (FigureRef for PNG/PDF pairs, a path for a GIF), and the numbers as data."""

    name: str
    title: str
    section: str
    explanation: str
    figures: tuple[FigureRef | pathlib.Path, ...]
    values: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        figs = [f.stem if isinstance(f, FigureRef) else f.name for f in self.figures]
        return {"name": self.name, "title": self.title, "section": self.section,
                "explanation": self.explanation, "figures": figs, "values": self.values}


@dataclass(frozen=True)
class Demo:
    """A demo: its name, title, the paper's section and labels it illustrates, and the function running it."""

    name: str
    title: str
    section: str
    run: Callable[[pathlib.Path], DemoResult]


def _lines(*items: str) -> str:
    text = "\n".join(items)
    assert 5 <= len(items) <= 12, f"an explanation has 5-12 lines, got {len(items)}"
    return text


def _save_plot(fig: Any, out: pathlib.Path, stem: str, *, label: str, title: str, caption: str) -> FigureRef:
    """Write a demo's own figure with the report's reproducible settings (figures.save_figure)."""
    return figures.save_figure(fig, out / stem, label=label, title=title, caption=caption, root=out)


# ---------------------------------------------------------------------------------------------------
# resonance


def _demo_resonance(out: pathlib.Path) -> DemoResult:
    """ex:resonance: z(t_h) grows at least like (kA - alpha) t / sqrt(2k); off resonance a cycle attracts."""
    import matplotlib.pyplot as plt

    from proofs_check.explore import fit_growth, peak_amplitudes
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.hypotheses import check_hypotheses
    from proofs_check.examples import EX_RESONANCE_INITIAL, RESONANCE_A, RESONANCE_K, ex_nonresonant, ex_resonance
    from proofs_check.dynamics.periodic import find_cycle
    from proofs_check.dynamics.simulate import simulate

    k, A = float(RESONANCE_K), float(RESONANCE_A)
    w = math.sqrt(2 * k)
    model = ex_resonance()
    x1, v1, x2, v2 = EX_RESONANCE_INITIAL
    y0 = np.array([x1, x2, v1, v2])
    ts = np.linspace(0.0, RESONANCE_T_END, int(RESONANCE_SAMPLES_PER_TIME * RESONANCE_T_END) + 1)
    tr = simulate(model, y0, (0.0, RESONANCE_T_END), coords="full", t_eval=ts, dense_output=True)
    z = tr.z[0]
    # alpha of eq:bound from the law itself: |F| tends to its sup as v -> -infinity (atan -> -pi/2)
    law = model.friction[0]
    vs = np.linspace(-1e8, 1e8, 200001)
    alpha = 2.0 * float(np.max(np.abs(law(0.0, vs))))
    alpha_paper = 5 * math.pi / 4 + math.pi**2 / 8
    # the paper's peak times t_h = (2h + 1/2) pi / w, where the lower bound of w(t) is largest
    h = np.arange(int(RESONANCE_T_END * w / (2 * math.pi)))
    th = (2 * h + 0.5) * math.pi / w
    z_th = tr.sol(th)[1] - tr.sol(th)[0]
    slope_th = float(np.polyfit(th[1:], z_th[1:], 1)[0])
    bound = (k * A - alpha_paper) / w
    w_h = (x2 - x1) * np.cos(w * th) + (v2 - v1) / w * np.sin(w * th)
    growth = fit_growth(*peak_amplitudes(ts, z, model.T))
    a4 = check_hypotheses(model)["hyp:A4"]

    off = ex_nonresonant()
    orbit = find_cycle(off)
    rho = floquet(off, orbit).spectral_radius
    off_tr = simulate(off, y0, (0.0, RESONANCE_T_END), coords="full", t_eval=ts)
    cyc = simulate(off, orbit.state0, (0.0, off.T), t_eval=np.linspace(0.0, off.T, 401))
    cyc_amp = float(np.max(np.abs(cyc.z[0])))
    off_late = float(np.max(np.abs(off_tr.z[0][ts >= RESONANCE_T_END - off.T])))

    refs: list[FigureRef | pathlib.Path] = []
    refs.append(figures.fig_resonance(
        figures.Trajectory(t=ts, z=z, xbar_dot=0.5 * (tr.v[0] + tr.v[1])), out / "demo-resonance-shape", root=out,
        label="demo:resonance", title="ex:resonance: the shape grows under bounded friction"))
    with plt.rc_context(figures.RC):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 5.0), sharex=True)
        a1.plot(ts, z, color="#d62728", lw=0.9, label="z(t), resonant forcing")
        a1.plot(th, z_th, "o", color="black", markersize=3, label="z(t_h)")
        a1.plot(th, bound * th + w_h, "--", color="black", lw=1.0, label="lower bound (kA - alpha) t / sqrt(2k) + w_h")
        a1.set_ylabel("$z(t)$")
        a1.legend(loc="upper left")
        a2.plot(ts, off_tr.z[0], color="#1f77b4", lw=0.9, label="z(t), L_1 = cos t")
        for s in (1, -1):
            a2.axhline(s * cyc_amp, color="black", lw=0.8, linestyle=":")
        a2.set_ylabel("$z(t)$")
        a2.set_xlabel("$t$")
        a2.legend(loc="upper right")
        fig.tight_layout()
        refs.append(_save_plot(fig, out, "demo-resonance-contrast", label="demo:resonance-contrast",
                               title="Resonant and non-resonant forcing",
                               caption="Top: ex:resonance, z(t) with the values at t_h and the corrected lower bound. "
                                       "Bottom: the same crawler forced by L_1 = cos t; dotted: the cycle's amplitude."))
    values = {"alpha": alpha, "alpha_paper": alpha_paper, "slope_at_peaks": slope_th, "lower_bound_slope": bound,
              "undamped_slope": k * A / w, "upper_bound_slope": (k * A + alpha_paper) / w,
              "last_peak": float(z_th[-1]), "peak_growth_relative": growth.relative_change, "growing": growth.growing,
              "a4_status": a4.status.value, "nonresonant_spectral_radius": rho,
              "nonresonant_cycle_amplitude": cyc_amp, "nonresonant_late_amplitude": off_late}
    text = _lines(
        "ex:resonance: n = 2, k = 2, A = 3, L_1 = A cos(2t), friction F = atan(v)(5 - atan v)/4 on both blocks.",
        f"The friction is bounded: |F_1| + |F_2| <= alpha = {alpha:.4f} (the paper's 5pi/4 + pi^2/8 = {alpha_paper:.4f}),"
        f" so hyp:A4 {a4.status.value}.",
        f"The forcing is at the shape's natural frequency sqrt(2k) = {w:g}: energy is pumped in every period (eq:res_osc).",
        f"Measured: z(t_h) grows with slope {slope_th:.4f} per unit time (z = {z_th[-1]:.1f} at t = {th[-1]:.1f}).",
        f"The corrected lower bound (kA - alpha)/sqrt(2k) = {bound:.4f} holds; without friction the slope would be "
        f"kA/sqrt(2k) = {k * A / w:.1f}.",
        f"The peaks of |z| still grow by {growth.relative_change:.0%} over the last quarter: no bounded solution, so"
        " th:Massera_red has nothing to start from.",
        f"Off resonance (L_1 = cos t, stmt:nonresonant) the same crawler settles on a cycle of amplitude {cyc_amp:.3f}",
        f"(spectral radius rho = {rho:.4f} < 1; late |z| <= {off_late:.3f}): bounded, as the paper's simulations suggest.",
    )
    return DemoResult("resonance", DEMOS["resonance"].title, DEMOS["resonance"].section, text, tuple(refs), values)


# ---------------------------------------------------------------------------------------------------
# competent


def _demo_competent(out: pathlib.Path) -> DemoResult:
    """ex:linear: one gait, mean velocity g*/T; barycentre offsets tend to nonzero constants."""
    from proofs_check.dynamics import gait
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.examples import EX_LINEAR_INITIALS, ex_linear
    from proofs_check.dynamics.periodic import find_cycle
    from proofs_check.dynamics.trajectories import cycle_shape

    model = ex_linear()
    orbit = find_cycle(model)
    fl = floquet(model, orbit)
    ga = gait.gait(model, orbit)
    lin = gait.ex_linear_figure_data(periods=LINEAR_PERIODS)
    T = model.T
    per = round(T / (lin[0]["t"][1] - lin[0]["t"][0]))
    last_speed = [float(d["barycentre"][-1] - d["barycentre"][-1 - per]) / T for d in lin]
    starts = [np.array([q[0], q[2], q[1], q[3]]) for q in EX_LINEAR_INITIALS]
    offsets = [gait.barycentre_offset(model, starts[0], starts[j], OFFSET_PERIODS) for j in (1, 2)]
    final = [float(o[-1]) for o in offsets]
    drift = [float(abs(o[-1] - o[-2])) for o in offsets]

    def traj(d: dict) -> figures.Trajectory:
        return figures.Trajectory(t=d["t"], z=np.asarray(d["z"])[0], xbar_dot=d["barycentre_velocity"], xbar=d["barycentre"])

    refs: list[FigureRef | pathlib.Path] = [
        figures.fig_linear([traj(d) for d in lin], out / "demo-competent-solutions", root=out, label="demo:competent",
                           title="ex:linear: three solutions, one gait"),
        figures.fig_phase(np.vstack([np.asarray(d["z"])[0] for d in lin]), np.vstack([d["v"][1] - d["v"][0] for d in lin]),
                          out / "demo-competent-phase", root=out, cycle=cycle_shape(model), label="demo:competent-phase",
                          title="ex:linear: the shapes wind onto one cycle"),
        figures.gait_animation(lin[0]["t"], lin[0]["x"], out / "demo-competent-gait"),
    ]
    values = {"mean_velocity": ga.mean_velocity, "geometric_phase": ga.geometric_phase, "spectral_radius": fl.spectral_radius,
              "rate": fl.rate, "last_period_speeds": last_speed, "offsets": final, "offset_drift": drift}
    text = _lines(
        "ex:linear: n = 2, mu_1,2 = 2 +- sin(2 pi t), L_1 = 5 cos(2 pi t), T = 1: viscous friction that changes in time.",
        f"th:attractor_viscous: one cycle of the reduced system attracts every solution; its multipliers have "
        f"rho = {fl.spectral_radius:.4f} < 1,",
        f"so the distance to the cycle shrinks by that factor every period (rate {fl.rate:.4f} per unit time).",
        f"The gait advances: geometric phase g* = {ga.geometric_phase:.5f} per period, mean velocity "
        f"g*/T = {ga.mean_velocity:.5f} (eq:reconstruction).",
        "The three solutions of fig:linear move at "
        + ", ".join(f"{s:.5f}" for s in last_speed) + f" during period {LINEAR_PERIODS}: the same speed.",
        f"But not the same place: their barycentres differ by {final[0]:.4f} and {final[1]:.4f} after {OFFSET_PERIODS} periods,",
        f"constants (last change {max(drift):.1e}) that are not 0: same relative-periodic behaviour, different solutions.",
        "The GIF demo-competent-gait.gif shows the two blocks inching forward (two-anchor crawling).",
    )
    return DemoResult("competent", DEMOS["competent"].title, DEMOS["competent"].section, text, tuple(refs), values)


# ---------------------------------------------------------------------------------------------------
# incompetent


def _demo_incompetent(out: pathlib.Path) -> DemoResult:
    """prop:incomp: constant viscous friction, zero geometric phase; directional friction advances."""
    from proofs_check.dynamics import gait
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.hypotheses import check_hypotheses
    from proofs_check.examples import constant_viscous, directional_chain
    from proofs_check.dynamics.periodic import find_cycle

    still = constant_viscous(3)
    o_still = find_cycle(still)
    g_still = gait.gait(still, o_still)
    moving = directional_chain(4)
    o_moving = find_cycle(moving)
    g_moving = gait.gait(moving, o_moving)
    rho_still = floquet(still, o_still).spectral_radius
    rho_moving = floquet(moving, o_moving).spectral_radius
    visc = check_hypotheses(moving)["eq:viscous"]

    samples = COMPARE_PERIODS * gait.SAMPLES_PER_PERIOD + 1
    runs = []
    for model, label in ((still, "constant viscous (n = 3)"), (moving, "directional (n = 4)")):
        d = gait.trajectory_arrays(model, np.zeros(2 * model.n), COMPARE_PERIODS * model.T, samples)
        # the first link's shape only: one legend entry per crawler
        runs.append(figures.Trajectory(t=d["t"], z=np.asarray(d["z"])[0], xbar_dot=d["barycentre_velocity"],
                                       xbar=d["barycentre"], label=label))
    travel = [float(r.xbar[-1] - r.xbar[0]) for r in runs]
    refs: list[FigureRef | pathlib.Path] = [figures.fig_linear(
        runs, out / "demo-incompetent-compare", root=out, period=1.0, label="demo:incompetent",
        title="Incompetent and competent crawlers with constant coefficients",
        caption=("From rest: constant viscous friction (orange, n = 3) oscillates in place; directional friction "
                 "2v forward, 4v backward (violet, n = 4) advances. First link's shape, barycentre position and velocity."))]
    values = {"geometric_phase_viscous": g_still.geometric_phase, "geometric_phase_directional": g_moving.geometric_phase,
              "mean_velocity_directional": g_moving.mean_velocity, "spectral_radius_viscous": rho_still,
              "spectral_radius_directional": rho_moving, "travel": travel, "directional_viscous_status": visc.status.value}
    text = _lines(
        f"prop:incomp: with constant viscous friction (here {still.name}: mu = 1, 2, 3, masses 1, 2, 1) the gait",
        f"does not advance: the cycle (rho = {rho_still:.4f}) has geometric phase g* = {g_still.geometric_phase:.1e},",
        f"zero to solver precision; from rest the barycentre moves {travel[0]:.2e} in {COMPARE_PERIODS} periods.",
        "The shape oscillates, but with F = mu v the mean barycentre velocity is forced to 0 (the GiMaRe argument).",
        f"Directional friction ({moving.name}: 2v forward, 4v backward) is also constant in time but not viscous",
        f"(eq:viscous {visc.status.value}), so prop:incomp does not apply: g* = {g_moving.geometric_phase:.5f} per period,",
        f"mean velocity {g_moving.mean_velocity:.5f}, cycle rho = {rho_moving:.4f}; from rest it travels {travel[1]:.3f}.",
        "Competence needs friction that breaks the symmetry: in time (ex:linear) or in the direction of motion.",
    )
    return DemoResult("incompetent", DEMOS["incompetent"].title, DEMOS["incompetent"].section, text, tuple(refs), values)


# ---------------------------------------------------------------------------------------------------
# contraction


def _demo_contraction(out: pathlib.Path) -> DemoResult:
    """th:contrazione: E(t) between two solutions of a cubic-friction chain is non-increasing and tends to 0."""
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.gait import fitted_rate
    from proofs_check.hypotheses import check_hypotheses
    from proofs_check.examples import cubic_chain
    from proofs_check.dynamics.periodic import find_cycle
    from proofs_check.dynamics.simulate import fast_reduced_rhs, integrate

    model = cubic_chain(3)
    n, d = model.n, 2 * model.n - 1
    rng = np.random.default_rng(2)
    ya, yb = 3.0 * rng.standard_normal(d), 3.0 * rng.standard_normal(d)
    rhs = fast_reduced_rhs(model)

    def joint(t: float, y: np.ndarray) -> np.ndarray:
        # both solutions and the dissipated energy D' = <F(t, v) - F(t, w), v - w> (eq:dotEb)
        a, b = y[:d], y[d: 2 * d]
        va, vb = a[n - 1:], b[n - 1:]
        diss = float(np.dot(model.F(t, va) - model.F(t, vb), va - vb))
        return np.concatenate([rhs(t, a), rhs(t, b), [diss]])

    ts = np.linspace(0.0, CONTRACTION_PERIODS * model.T, CONTRACTION_PERIODS * CONTRACTION_SAMPLES + 1)
    res = integrate(joint, np.concatenate([ya, yb, [0.0]]), (0.0, ts[-1]), what="two solutions of cubic-chain-3",
                    t_eval=ts)
    dz = res.y[: n - 1] - res.y[d: d + n - 1]
    dv = res.y[n - 1: d] - res.y[d + n - 1: 2 * d]
    E = 0.5 * (model.m @ dv**2) + 0.5 * np.sum(dz * (model.Ash @ dz), axis=0)  # eq:defE
    E0 = float(E[0])
    increase = float(np.max(np.diff(E))) / E0
    identity = float(np.max(np.abs(E + res.y[-1] - E0))) / E0
    late = ts >= ts[-1] / 2
    rate = fitted_rate(ts[late], E[late], floor=E_FLOOR)
    orbit = find_cycle(model)
    rho = floquet(model, orbit).spectral_radius
    predicted = -2.0 * math.log(rho) / model.T
    mu_hat = check_hypotheses(model)["hyp:A4"].constants.get("mu_hat_lower")
    refs: list[FigureRef | pathlib.Path] = [figures.fig_convergence(
        ts, {"E(t)": E, "|v - w|^2_M / 2": 0.5 * (model.m @ dv**2)}, out / "demo-contraction-E", root=out,
        label="demo:contraction", title="th:contrazione: E between two solutions of a cubic-friction chain",
        caption=("E(z, zeta, v, w) of eq:defE between two solutions of cubic-chain-3 (f = (1 + sin 2 pi t / 2) v + 0.3 v^3, "
                 "k = 20) on a semilog scale, with its kinetic part."))]
    values = {"E0": E0, "E_end": float(E[-1]), "max_relative_increase": increase, "energy_identity_residual": identity,
              "fitted_rate": rate, "predicted_rate": predicted, "spectral_radius": rho, "mu_hat": mu_hat}
    text = _lines(
        f"th:contrazione on {model.name}: f = (1 + sin(2 pi t)/2) v + 0.3 v^3, a nonlinear law with mu_hat = {mu_hat:.3f} (hyp:A4).",
        "E = |v - w|_M^2/2 + |z - zeta|_Ash^2/2 (eq:defE) measures how far apart two solutions are.",
        f"By eq:dotEb, E' = -<F(t,v) - F(t,w), v - w> <= -mu_hat |v - w|^2: E never increases (largest change between "
        f"samples {increase:+.1e} E(0)).",
        f"Energy bookkeeping: E(t) + (dissipated energy) = E(0) to {identity:.1e} relative.",
        f"E falls from {E0:.3g} to {E[-1]:.2e} in {CONTRACTION_PERIODS} periods: the solutions merge (eq:convform, eq:convelo).",
        f"Near the cycle the decay is exponential: fitted rate {rate:.3f} per unit time, against "
        f"2 log(1/rho)/T = {predicted:.3f} from its multipliers (rho = {rho:.4f}).",
        "E flattens where its kinetic part (red) dips, v close to w: E' vanishes there, the dissipation acts on velocities only.",
    )
    return DemoResult("contraction", DEMOS["contraction"].title, DEMOS["contraction"].section, text, tuple(refs), values)


DEMOS: dict[str, Demo] = {
    "resonance": Demo("resonance", "Internal resonance beats bounded friction",
                      "Section 4, Example ex:resonance (eq:res_osc, eq:unboundedplus) and stmt:nonresonant", _demo_resonance),
    "competent": Demo("competent", "A competent crawler: one gait, one speed",
                      "Section 6, Example ex:linear (fig:linear), th:attractor_viscous", _demo_competent),
    "incompetent": Demo("incompetent", "Constant viscous friction does not crawl",
                        "Section 6, Proposition prop:incomp", _demo_incompetent),
    "contraction": Demo("contraction", "Two solutions contract onto each other",
                        "Section 4, Theorem th:contrazione (eq:defE, eq:dotEb)", _demo_contraction),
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
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return DEMOS[name].run(out)
