"""The report's figures: the paper's fig:crawler, fig:resonance and fig:linear redrawn from the
computed solutions, plus, for Example ex:linear, the contraction of E, a phase portrait, the Floquet
multipliers, the stroboscopic map and a gait animation with its poster, for teaching.

The three solutions of ex:linear keep fig:linear's colours everywhere (orange, violet, green:
figures.LINEAR_STYLES) and the legends name their initial states. Every array comes from
:func:`proofs_check.dynamics.trajectories.paper_figure_data` (nothing is computed here); the drawing
from :mod:`verify.figures`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

from proofs_check.dynamics.trajectories import paper_figure_data
from proofs_check.examples import EX_LINEAR_INITIALS, four_block_crawler
from verify import animation, figures
from verify.report import FigureRef

#: the claim each figure illustrates (by the figure's label): the report shows the figure in that
#: claim's section. The multipliers inside the unit disc are th:attractor_viscous's exponential
#: convergence; the period map's iterates converging to its fixed point are th:Massera_red's conclusion
#: for the reduced state; the gait's advance per period is stmt:ex-linear-competent.
FIGURE_CLAIMS = {"fig:crawler": "eqcrawl", "fig:resonance": "ex:resonance", "fig:linear": "ex:linear",
                 "th:contrazione": "th:contrazione", "th:Massera_red": "th:Massera_red",
                 "fig:multipliers-linear": "th:attractor_viscous", "fig:stroboscopic-linear": "th:Massera_red",
                 "fig:gait-linear": "stmt:ex-linear-competent"}
#: periods of ex:linear drawn in fig:linear (the transient is over after ~6; the paper shows ~10)
LINEAR_PERIODS = 10
#: periods of the stroboscopic map: at rho ~ 0.37 per period, 15 iterates take the distance down ~6
#: decades, well above the period map's integration tolerance (1e-12)
STROBOSCOPIC_PERIODS = 15
#: time span of fig:resonance (the amplitude grows linearly; 30 shows several beats of growth)
RESONANCE_T_END = 30.0


def _plot_traj(data: Mapping[str, Any], label: str = "") -> figures.Trajectory:
    z = np.asarray(data["z"])
    return figures.Trajectory(t=data["t"], z=z[0] if z.shape[0] == 1 else z, xbar_dot=data["barycentre_velocity"],
                              xbar=data["barycentre"], label=label)


def initial_label(name: str, quad: Sequence[float]) -> str:
    """A legend entry naming a solution by its colour and initial state, e.g.
    "orange (1/6, -7, -1/6, 2)" for (x1, x1', x2, x2')."""
    return f"{name} ({', '.join(str(Fraction(q).limit_denominator(1000)) for q in quad)})"


#: the legend entries of ex:linear's three solutions, in EX_LINEAR_INITIALS' (and the styles') order
LINEAR_LABELS = tuple(initial_label(name, q) for name, q in zip(figures.LINEAR_NAMES, EX_LINEAR_INITIALS))


def draw_all(out: Path) -> tuple[FigureRef, ...]:
    """Draw every figure into ``out / "figures"``; returns their references (relative to ``out``)."""
    fig_dir = out / "figures"
    refs = [figures.fig_crawler(four_block_crawler(), fig_dir / "fig-crawler", root=out)]
    data = paper_figure_data(linear_periods=LINEAR_PERIODS, resonance_t_end=RESONANCE_T_END,
                             stroboscopic_periods=STROBOSCOPIC_PERIODS, names=figures.LINEAR_NAMES)
    refs.append(figures.fig_resonance(_plot_traj(data.resonance), fig_dir / "fig-resonance", root=out))

    # ex_linear() is eqcrawl with ex:linear's data, the corrected eq:example (figures.LINEAR_CAPTION)
    lin = data.linear
    refs.append(figures.fig_linear([_plot_traj(d, lab) for d, lab in zip(lin, LINEAR_LABELS)], fig_dir / "fig-linear",
                                   root=out))
    refs.append(figures.fig_convergence(
        lin[0]["t"], data.distances, fig_dir / "fig-contraction", root=out, label="th:contrazione",
        styles=figures.LINEAR_PAIR_STYLES,
        title="Contraction: E between the three solutions of ex:linear",
        caption="E(z, zeta, v, w) of eq:defE between each pair of the three solutions of fig:linear, each curve "
                "dashed in its pair's two colours (orange-violet, orange-green, violet-green); th:contrazione says "
                "it decreases to 0 (here exponentially, th:attractor_viscous)."))

    zs = np.vstack([np.asarray(d["z"])[0] for d in lin])
    zdots = np.vstack([d["v"][1] - d["v"][0] for d in lin])
    refs.append(figures.fig_phase(zs, zdots, fig_dir / "fig-phase-linear", root=out, label="th:Massera_red",
                                  cycle=data.cycle, labels=LINEAR_LABELS, styles=figures.LINEAR_STYLES,
                                  title="Phase portrait of ex:linear's shape",
                                  caption="Shape z against z' for the three solutions of fig:linear (same colours; a "
                                          "dot marks each start, initial states (x1, x1', x2, x2') in the legend): all "
                                          "wind onto one limit cycle, black (th:Massera_red)."))

    refs.append(figures.fig_multipliers(
        data.multipliers, fig_dir / "fig-multipliers-linear", root=out, label="fig:multipliers-linear",
        title="Floquet multipliers of ex:linear's limit cycle",
        caption="The characteristic multipliers of eq:reduced (n = 2: three of them) linearised at the T-periodic "
                "solution of ex:linear, in the complex plane with the unit circle. th:attractor_viscous promises "
                "exponential convergence, i.e. every multiplier inside the unit disc, and the distance to the "
                "cycle then shrinks like rho^k over k periods (fig:stroboscopic-linear)."))

    refs.append(figures.fig_stroboscopic(
        data.stroboscopic, data.state0, fig_dir / "fig-stroboscopic-linear", n=2, labels=LINEAR_LABELS,
        styles=figures.LINEAR_STYLES, cycle=data.cycle, rho=data.spectral_radius, root=out,
        label="fig:stroboscopic-linear", title="The stroboscopic map of ex:linear",
        caption="The reduced state eta = (z, v) of the three solutions of fig:linear sampled at t = kT (the iterates "
                "of the period map, same colours): left, (z, z') with the limit cycle faint and its state at t = 0, "
                "the map's fixed point, as a star; right, the distance |eta(kT) - eta*(0)| on a semilog scale, "
                "parallel to rho^k (the spectral radius of the multiplier plot). Every solution converges to the "
                "periodic one (th:Massera_red)."))

    refs.append(animation.fig_gait(
        lin[0]["t"], lin[0]["x"], fig_dir / "gait-ex-linear", period=data.period, masses=data.masses,
        root=out, label="fig:gait-linear", title="The gait of ex:linear",
        caption=f"The orange solution of fig:linear: block positions x1, x2 and the barycentre against t, a dot at "
                f"each t = kT; after the transient the barycentre advances by the same g* = {data.geometric_phase:.3g} "
                f"every period (stmt:ex-linear-competent). The animation shows the shaded last "
                f"{animation.GIF_PERIODS} periods: the blocks, springs and actuator under a fixed camera, and the "
                "barycentre's trace against time."))
    return tuple(replace(r, claim=FIGURE_CLAIMS.get(r.label, "")) for r in refs)
