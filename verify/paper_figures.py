"""The report's figures: the paper's fig:crawler, fig:resonance and fig:linear redrawn from the
computed solutions, plus a convergence plot, a phase portrait and a gait animation for teaching.

The arrays come from :mod:`proofs_check.dynamics.gait` and :mod:`proofs_check.dynamics.trajectories`
(nothing is integrated here); the drawing from :mod:`verify.figures`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp

from proofs_check.dynamics import gait, trajectories
from proofs_check.friction import viscous
from proofs_check.model import CrawlerModel
from proofs_check.examples import ex_linear
from proofs_check.symbols import T
from verify import figures
from verify.report import FigureRef

#: periods of ex:linear drawn in fig:linear (the transient is over after ~6; the paper shows ~10)
LINEAR_PERIODS = 10
#: time span of fig:resonance (the amplitude grows linearly; 30 shows several beats of growth)
RESONANCE_T_END = 30.0


def _plot_traj(data: dict, label: str = "") -> figures.Trajectory:
    z = np.asarray(data["z"])
    return figures.Trajectory(t=data["t"], z=z[0] if z.shape[0] == 1 else z, xbar_dot=data["barycentre_velocity"],
                              xbar=data["barycentre"], label=label)


def four_block_crawler() -> CrawlerModel:
    """The four-block chain of fig:crawler (unit masses, unit links; data only for the drawing)."""
    s = sp.sin(2 * sp.pi * T)
    return CrawlerModel(name="fig:crawler", period=sp.Integer(1), masses=(sp.Integer(1),) * 4, stiffness=sp.Integer(1),
                        friction=(viscous(2 + s),) * 4, rest_lengths=(sp.Integer(0),) * 3)


def draw_all(out: Path) -> tuple[FigureRef, ...]:
    """Draw every figure into ``out / "figures"``; returns their references (relative to ``out``)."""
    fig_dir = out / "figures"
    refs = [figures.fig_crawler(four_block_crawler(), fig_dir / "fig-crawler", root=out)]

    res = gait.ex_resonance_figure_data(t_end=RESONANCE_T_END)
    refs.append(figures.fig_resonance(_plot_traj(res), fig_dir / "fig-resonance", root=out))

    lin = gait.ex_linear_figure_data(periods=LINEAR_PERIODS)
    refs.append(figures.fig_linear([_plot_traj(d) for d in lin], fig_dir / "fig-linear", root=out))

    model = ex_linear()
    distances = trajectories.pairwise_energy(model, lin, ("orange", "violet", "green"))
    refs.append(figures.fig_convergence(
        lin[0]["t"], distances, fig_dir / "fig-contraction", root=out, label="th:contrazione",
        title="Contraction: E between the three solutions of ex:linear",
        caption="E(z, zeta, v, w) of eq:defE between each pair of the three solutions of fig:linear; "
                "th:contrazione says it decreases to 0 (here exponentially, th:attractor_viscous)."))

    orbit_data = trajectories.cycle_shape(model)
    zs = np.vstack([np.asarray(d["z"])[0] for d in lin])
    zdots = np.vstack([d["v"][1] - d["v"][0] for d in lin])
    refs.append(figures.fig_phase(zs, zdots, fig_dir / "fig-phase-linear", root=out, label="th:Massera_red",
                                  cycle=orbit_data,
                                  title="Phase portrait of ex:linear's shape",
                                  caption="Shape z against z' for the three solutions of fig:linear: all wind onto "
                                          "one limit cycle (th:Massera_red)."))
    figures.gait_animation(lin[0]["t"], lin[0]["x"], fig_dir / "gait-ex-linear")
    return tuple(refs)
