"""The figure of ``verify sweep``: the gait against one parameter, or a heat map over two.

Draws what :mod:`proofs_check.sweep` computed; written reproducibly under :data:`verify.figures.RC`
with its metadata (no software tag, no date), like every figure of the reports.
"""

from __future__ import annotations

import os
import pathlib
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from verify.figures import RC, figure_bytes  # noqa: E402
from verify.files import plot_paths, write_bytes  # noqa: E402

#: the shading of each hypothesis' region (where it holds), and its legend text
SHADES = {"hyp:A4": ("#59a14f", "(A4) holds"), "hyp:stiffbody": ("#4e79a7", "(A6) holds")}


def _holds(sweep: Any, hyp: str) -> np.ndarray:
    return np.array([p.hypotheses.get(hyp) == "holds" for p in sweep.points], dtype=bool)


def draw_sweep(sweep: Any) -> plt.Figure:
    """Mean velocity g*/T and spectral radius against the parameter (one axis), or a heat map of the
    mean velocity with the spectral radius as contours (two axes); the regions where hyp:A4 and
    hyp:stiffbody hold are shaded (one axis) or hatched (two axes)."""
    with plt.rc_context(RC):
        if len(sweep.axes) == 1:
            return _draw_line(sweep)
        return _draw_map(sweep)


def _draw_line(sweep: Any) -> plt.Figure:
    axis = sweep.axes[0]
    x = axis.values()
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    top.plot(x, sweep.column("mean_velocity"), "o-", color="#f28e2b", ms=3, label="mean velocity $g^*/T$")
    bottom.plot(x, sweep.column("spectral_radius"), "s-", color="#8e44ad", ms=3, label=r"spectral radius $\rho$")
    bottom.axhline(1.0, color="gray", lw=0.8, ls=":", label=r"$\rho = 1$")
    step = (x[1] - x[0]) if len(x) > 1 else 1.0
    for hyp, (color, text) in SHADES.items():
        mask = _holds(sweep, hyp)
        first = True
        for ax in (top, bottom):
            for i in np.flatnonzero(mask):
                ax.axvspan(x[i] - step / 2, x[i] + step / 2, color=color, alpha=0.12, lw=0,
                           label=text if first and ax is top else None)
                first = False
    top.set_ylabel("$g^*/T$")
    bottom.set_ylabel(r"$\rho$")
    bottom.set_xlabel(axis.name)
    top.set_title(f"{sweep.model}: the limit gait against {axis.name}")
    top.legend(loc="best", fontsize="small")
    bottom.legend(loc="best", fontsize="small")
    fig.tight_layout()
    return fig


def _draw_map(sweep: Any) -> plt.Figure:
    ax0, ax1 = sweep.axes
    shape = (ax0.count, ax1.count)
    mv = sweep.column("mean_velocity").reshape(shape)
    rho = sweep.column("spectral_radius").reshape(shape)
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    extent = (ax1.start, ax1.stop, ax0.start, ax0.stop)
    im = ax.imshow(mv, origin="lower", aspect="auto", extent=extent, cmap="viridis", interpolation="nearest")
    fig.colorbar(im, ax=ax, label="mean velocity $g^*/T$")
    if min(shape) >= 2 and np.isfinite(rho).sum() >= 4:
        X, Y = np.meshgrid(ax1.values(), ax0.values())
        cs = ax.contour(X, Y, rho, colors="white", linewidths=0.7)
        ax.clabel(cs, fontsize="x-small")
    handles = []
    for (hyp, (color, text)), hatch in zip(SHADES.items(), ("//", "\\\\")):
        mask = _holds(sweep, hyp).reshape(shape)
        if mask.any():
            ax.contourf(*np.meshgrid(ax1.values(), ax0.values()), mask.astype(float), levels=[0.5, 1.5],
                        colors="none", hatches=[hatch])
            handles.append(plt.Rectangle((0, 0), 1, 1, fill=False, hatch=hatch, edgecolor=color, label=text))
    if handles:
        ax.legend(handles=handles, loc="upper right", fontsize="small")
    ax.set_xlabel(ax1.name)
    ax.set_ylabel(ax0.name)
    ax.set_title(f"{sweep.model}: mean velocity, contours of " + r"$\rho$")
    fig.tight_layout()
    return fig


def save_sweep_plot(sweep: Any, path: os.PathLike | str) -> list[pathlib.Path]:
    """Write the sweep's figure to ``path`` (.png or .pdf), or to ``path``.png and .pdf for a stem
    (:func:`verify.files.plot_paths`), through :mod:`verify.files`."""
    fig = draw_sweep(sweep)
    written = [write_bytes(p, figure_bytes(fig, p.suffix.lower()[1:])) for p in plot_paths(path)]
    plt.close(fig)
    return written
