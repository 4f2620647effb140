"""The figure of a continued branch (verify continue --plot): the parameter against the mean velocity
g*/T and against max|z|, folds and unit-circle crossings marked, the spectral radius as colour.

Drawn from a :class:`proofs_check.dynamics.continuation.Branch` (no solver here) under
:data:`verify.figures.RC`, written by :mod:`verify.files` (reproducible PNG and PDF).

Paper: th:Massera_red (one fold-free branch under (A1)-(A5)), ex:resonance (unbounded without (A4)).
"""

from __future__ import annotations

import os
import pathlib
from typing import Any

import matplotlib.pyplot as plt
import numpy as np

from verify.figures import RC, figure_bytes
from verify.files import plot_paths, write_bytes

#: markers of the events: a fold is a black triangle, a crossing a red circle
FOLD_STYLE = {"marker": "v", "color": "black", "markersize": 8, "linestyle": "none"}
CROSSING_STYLE = {"marker": "o", "markerfacecolor": "none", "markeredgecolor": "#d62728", "markersize": 9,
                  "markeredgewidth": 1.8, "linestyle": "none"}


def draw_branch(branch: Any) -> plt.Figure:
    """Two panels sharing the parameter axis: g*/T and max|z| along the branch, events marked."""
    lam = np.array([p.parameter for p in branch.points])
    vel = np.array([p.mean_velocity for p in branch.points])
    amp = np.array([p.max_shape for p in branch.points])
    rho = np.array([p.spectral_radius for p in branch.points])
    with plt.rc_context(RC):
        fig, axes = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
        for ax, y, label in ((axes[0], vel, r"mean velocity $g^*/T$"), (axes[1], amp, r"$\max_t |z^*(t)|$")):
            ax.plot(lam, y, color="#1f77b4", lw=1.2, label="branch")
            sc = ax.scatter(lam, y, c=rho, cmap="viridis", vmin=0.0, vmax=max(1.0, float(rho.max())), s=14,
                            zorder=3)
            for kind, style, text in (("fold", FOLD_STYLE, "fold"), ("crossing", CROSSING_STYLE, "multiplier crosses |mu| = 1")):
                evs = branch.folds if kind == "fold" else branch.crossings
                if evs:
                    idx = [e.index for e in evs]
                    ax.plot([e.parameter for e in evs], y[idx], label=f"{text} ({len(evs)})", **style)
            ax.set_ylabel(label)
            ax.legend(loc="best")
        if branch.status == "unbounded":
            axes[1].set_yscale("log")
            axes[1].annotate("unbounded", xy=(lam[-1], amp[-1]), xytext=(-60, -10), textcoords="offset points",
                             color="#d62728", arrowprops={"arrowstyle": "->", "color": "#d62728"})
        axes[1].set_xlabel(branch.parameter_name)
        fig.colorbar(sc, ax=axes, label=r"spectral radius $\rho$", shrink=0.8)
        axes[0].set_title(f"{branch.model_name}: {branch.status}", fontsize=9)
    return fig


def save_branch_plot(branch: Any, path: os.PathLike | str) -> list[pathlib.Path]:
    """Write the branch figure: ``path`` with .png or .pdf writes that file, a bare stem writes both
    (:func:`verify.files.plot_paths`), through :mod:`verify.files`."""
    fig = draw_branch(branch)
    written = [write_bytes(p, figure_bytes(fig, p.suffix.lower()[1:])) for p in plot_paths(path)]
    plt.close(fig)
    return written
