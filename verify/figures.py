"""The report's figures, redrawn from arrays (no solver here): the paper's fig:crawler, fig:resonance,
fig:linear, plus convergence plots, phase portraits and a gait animation.

Each function writes ``<stem>.png`` (for REPORT.md) and ``<stem>.pdf`` (for report.tex) and returns a
:class:`FigureRef`. Output is byte-for-byte reproducible: the Agg backend, fixed rcParams (so no
user matplotlibrc leaks in), and no timestamps or software tags in the files' metadata.

``FigureRef.stem`` is relative to the report's directory: ``root`` if given, else the stem's
grandparent (the layout ``<report dir>/figures/<name>``), so ``reports/figures/fig-linear`` is
recorded as ``figures/fig-linear``.

Paper: fig:crawler, fig:resonance, fig:linear (Example ex:linear), th:contrazione (convergence).
"""

from __future__ import annotations

import os
import pathlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import matplotlib

matplotlib.use("Agg")  # before pyplot: files only, no display, identical output everywhere

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from verify.report import FigureRef  # noqa: E402

#: rcParams of every figure: the defaults spelled out, so a user's matplotlibrc cannot change the files
RC: dict[str, Any] = {
    "figure.dpi": 100, "savefig.dpi": 150, "font.family": "DejaVu Sans", "font.size": 9,
    "axes.grid": True, "grid.alpha": 0.3, "lines.linewidth": 1.4, "legend.fontsize": 8,
    "pdf.fonttype": 3, "pdf.compression": 6, "svg.hashsalt": "massera-check",
    "path.simplify": True, "axes.prop_cycle": matplotlib.cycler(color=["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]),
}
#: PNG and PDF metadata: no software version, no creation date (reproducible files)
PNG_METADATA = {"Software": None}
PDF_METADATA = {"Creator": None, "Producer": None, "CreationDate": None}
#: fig:linear's caption: orange solid, violet dash-dotted, green dashed, in EX_LINEAR_INITIALS' order
LINEAR_STYLES = ({"color": "#f28e2b", "linestyle": "-"}, {"color": "#8e44ad", "linestyle": "-."},
                 {"color": "#2ca02c", "linestyle": "--"})
#: frames and resolution of the gait animation: ~60 frames at 12 fps keep the GIF small (< 1 MB)
GIF_FRAMES = 60
GIF_FPS = 12
GIF_DPI = 80
#: floor of semilog plots: distances at or below it (exact zeros, rounding) are not drawn
LOG_FLOOR = 1e-300


@dataclass(frozen=True)
class Trajectory:
    """Samples of one solution for plotting: times shape (N,), shape z shape (N,) or (n-1, N),
    barycentre velocity shape (N,), barycentre position shape (N,) (optional)."""

    t: np.ndarray
    z: np.ndarray
    xbar_dot: np.ndarray
    xbar: np.ndarray | None = None
    label: str = ""


def _as_trajectory(traj: Any, with_position: bool) -> Trajectory:
    """A Trajectory from itself, a mapping with those keys, or a tuple (t, z, xbar_dot) /
    (t, z, xbar, xbar_dot)."""
    if isinstance(traj, Trajectory):
        return traj
    if isinstance(traj, Mapping):
        return Trajectory(**{k: traj[k] for k in ("t", "z", "xbar_dot", "xbar", "label") if k in traj})
    items = tuple(traj)
    if with_position and len(items) == 4:
        t, z, xbar, xbar_dot = items
        return Trajectory(t=t, z=z, xbar_dot=xbar_dot, xbar=xbar)
    if len(items) == 3:
        t, z, xbar_dot = items
        return Trajectory(t=t, z=z, xbar_dot=xbar_dot)
    raise ValueError(f"a trajectory needs (t, z, xbar_dot) or (t, z, xbar, xbar_dot), got {len(items)} arrays")


def _rows(z: np.ndarray) -> np.ndarray:
    z = np.asarray(z, dtype=float)
    return z[None, :] if z.ndim == 1 else z


def _ref_stem(stem: pathlib.Path, root: pathlib.Path | None) -> str:
    base = stem.parent.parent if root is None else pathlib.Path(root)
    try:
        return stem.resolve().relative_to(base.resolve()).as_posix()
    except ValueError:
        return stem.as_posix() if not stem.is_absolute() else f"{stem.parent.name}/{stem.name}"


def save_figure(fig: plt.Figure, stem: os.PathLike | str, *, label: str, title: str, caption: str,
          root: os.PathLike | str | None) -> FigureRef:
    """Write ``stem``.png and ``stem``.pdf reproducibly, close the figure, return its FigureRef."""
    stem = pathlib.Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(stem.with_name(stem.name + ".png"), format="png", metadata=PNG_METADATA)
    fig.savefig(stem.with_name(stem.name + ".pdf"), format="pdf", metadata=PDF_METADATA)
    plt.close(fig)
    return FigureRef(label=label, stem=_ref_stem(stem, None if root is None else pathlib.Path(root)),
                     title=title, caption=caption)


# ------------------------------------------------------------------ fig:crawler


def _spring(ax: plt.Axes, x0: float, x1: float, y: float, coils: int = 4) -> None:
    """A zigzag spring from x0 to x1 with an actuator box in its middle (the paper's active link)."""
    mid, half = (x0 + x1) / 2, (x1 - x0) * 0.12
    for a, b in ((x0, mid - half), (mid + half, x1)):
        xs = np.linspace(a, b, 2 * coils + 1)
        ys = y + 0.12 * np.array([0.0] + [(-1) ** k for k in range(2 * coils - 1)] + [0.0])
        ax.plot(xs, ys, color="black", lw=1.0)
    ax.add_patch(Rectangle((mid - half, y - 0.1), 2 * half, 0.2, fill=False, lw=1.0))
    ax.plot([mid - half * 0.4, mid + half * 1.4], [y, y], color="black", lw=1.0)


def fig_crawler(model: Any, stem: os.PathLike | str, *, label: str = "fig:crawler",
                title: str = "The crawler", caption: str = "", root: os.PathLike | str | None = None) -> FigureRef:
    """The paper's fig:crawler for ``model``: n blocks on a line joined by active elastic links,
    each labelled with its mass. Chains longer than 8 show blocks 1-3, an ellipsis and the last two.

    ``model`` needs ``masses`` (sympy or numbers) and optionally ``name``.

    Paper: fig:crawler.
    """
    import sympy as sp  # only for the mass labels

    masses = list(model.masses)
    n = len(masses)
    shown = list(range(n)) if n <= 8 else [0, 1, 2, None, n - 2, n - 1]
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(1.6 * len(shown) + 0.5, 1.6))
        width, gap = 0.75, 1.1
        for slot, i in enumerate(shown):
            x = slot * (width + gap)
            if i is None:
                ax.text(x + width / 2, 0.4, r"$\cdots$", ha="center", va="center", fontsize=14)
                _spring(ax, x + width, x + width + gap, 0.4)
                continue
            ax.add_patch(Rectangle((x, 0.0), width, 0.8, facecolor="0.8", edgecolor="black", lw=1.2))
            ax.text(x + width / 2, 0.4, f"$m_{{{i + 1}}}$", ha="center", va="center")
            ax.text(x + width / 2, -0.22, f"${sp.latex(sp.sympify(masses[i]))}$", ha="center", va="center", fontsize=7)
            if slot + 1 < len(shown):
                _spring(ax, x + width, x + width + gap, 0.4)
        total = len(shown) * (width + gap) - gap
        ax.plot([-0.3, total + 0.3], [0, 0], color="black", lw=1.5)
        ax.fill_between([-0.3, total + 0.3], -0.08, 0, hatch="////", facecolor="none", edgecolor="0.4", lw=0)
        ax.set_xlim(-0.4, total + 0.4)
        ax.set_ylim(-0.4, 1.0)
        ax.set_aspect("equal")
        ax.axis("off")
        name = getattr(model, "name", "")
        caption = caption or (f"The crawler {name}: {n} blocks joined by active elastic links "
                              "(masses below the blocks).").replace("  ", " ")
        return save_figure(fig, stem, label=label, title=title, caption=caption, root=root)


# ------------------------------------------------------------------ fig:resonance, fig:linear


def fig_resonance(traj: Any, stem: os.PathLike | str, *, label: str = "fig:resonance",
                  title: str = "Example ex:resonance: divergence by internal resonance",
                  caption: str = ("Shape z(t) (top) and barycentre velocity (x1' + x2')/2 (bottom) of the solution "
                                  "of eq:example2 with k = 2, A = 3, F = atan(v)(5 - atan v)/4, "
                                  "initial state (x1, x1', x2, x2') = (0, 10, 15, 0)."),
                  root: os.PathLike | str | None = None) -> FigureRef:
    """fig:resonance: two panels, the shape z(t) and the barycentre velocity, from ``traj`` =
    (t, z, xbar_dot) or a :class:`Trajectory`.

    Paper: fig:resonance, ex:resonance.
    """
    tr = _as_trajectory(traj, with_position=False)
    with plt.rc_context(RC):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 4.6), sharex=True)
        for row in _rows(tr.z):
            a1.plot(tr.t, row, color="#d62728")
        a1.set_ylabel("shape $z(t)$")
        a2.plot(tr.t, tr.xbar_dot, color="#1f77b4")
        a2.set_ylabel(r"$\dot{\bar x}(t)$")
        a2.set_xlabel("$t$")
        fig.tight_layout()
        return save_figure(fig, stem, label=label, title=title, caption=caption, root=root)


def fig_linear(trajs: Sequence[Any], stem: os.PathLike | str, *, period: float = 1.0, zoom_periods: float = 2.0,
               label: str = "fig:linear", title: str = "Example ex:linear: convergence to the gait",
               caption: str = ("Three solutions of eq:example (ex:linear): shape z(t), barycentre position, "
                               "barycentre velocity and a zoom of the velocity on the last periods. Initial states "
                               "(x1, x1', x2, x2') = (1/6, -7, -1/6, 2) orange solid, (5/2, 2, -5/2, 3) violet "
                               "dash-dotted, (3/2, 10, -3/2, 1) green dashed."),
               root: os.PathLike | str | None = None) -> FigureRef:
    """fig:linear: four panels (shape; barycentre position; barycentre velocity; velocity on the last
    ``zoom_periods`` periods) for up to three trajectories (t, z, xbar, xbar_dot), styled as in the
    paper's caption.

    Paper: fig:linear, ex:linear.
    """
    items = [_as_trajectory(tr, with_position=True) for tr in trajs]
    if not 1 <= len(items) <= len(LINEAR_STYLES):
        raise ValueError(f"fig_linear draws 1 to {len(LINEAR_STYLES)} trajectories, got {len(items)}")
    with plt.rc_context(RC):
        fig, axes = plt.subplots(2, 2, figsize=(8.0, 5.6))
        (a_shape, a_pos), (a_vel, a_zoom) = axes
        for tr, style in zip(items, LINEAR_STYLES):
            t = np.asarray(tr.t, dtype=float)
            for row in _rows(tr.z):
                a_shape.plot(t, row, **style, label=tr.label or None)
            if tr.xbar is not None:
                a_pos.plot(t, tr.xbar, **style)
            a_vel.plot(t, tr.xbar_dot, **style)
            last = t >= t[-1] - zoom_periods * period
            a_zoom.plot(t[last], np.asarray(tr.xbar_dot)[last], **style)
        a_shape.set_title("shape $z(t)$")
        a_pos.set_title(r"barycentre position $\bar x(t)$")
        a_vel.set_title(r"barycentre velocity $\dot{\bar x}(t)$")
        a_zoom.set_title(r"$\dot{\bar x}(t)$, last periods")
        for ax in axes.flat:
            ax.set_xlabel("$t$")
        if any(tr.label for tr in items):
            a_shape.legend()
        fig.tight_layout()
        return save_figure(fig, stem, label=label, title=title, caption=caption, root=root)


# ------------------------------------------------------------------ convergence, phase portrait


def fig_convergence(t: np.ndarray, distances: Mapping[str, np.ndarray] | np.ndarray, stem: os.PathLike | str, *,
                    ylabel: str = "$E(t)$", rate: float | None = None, label: str = "fig:convergence",
                    title: str = "Convergence of solutions",
                    caption: str = "Distance between solutions on a semilog scale; a straight line is exponential decay.",
                    root: os.PathLike | str | None = None) -> FigureRef:
    """A semilog plot of distances against time: E(t) between pairs of solutions, or the distance to
    the cycle. ``distances`` maps a legend label to an array shape (N,), or is one array shape (N,) or
    (k, N). With ``rate``, a dashed line C exp(-rate t) through the first point of the first curve.

    Paper: th:contrazione, eq:dotE.
    """
    t = np.asarray(t, dtype=float)
    if isinstance(distances, Mapping):
        curves = [(str(k), np.asarray(v, dtype=float)) for k, v in distances.items()]
    else:
        arr = np.asarray(distances, dtype=float)
        curves = [("", row) for row in (arr[None, :] if arr.ndim == 1 else arr)]
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        for name, d in curves:
            ax.semilogy(t, np.where(d > LOG_FLOOR, d, np.nan), label=name or None)
        if rate is not None and curves:
            d0 = curves[0][1]
            first = np.flatnonzero(d0 > LOG_FLOOR)
            if first.size:
                i = first[0]
                ax.semilogy(t, d0[i] * np.exp(-rate * (t - t[i])), color="black", linestyle="--", lw=1.0,
                            label=f"bound, rate {rate:.4g}")
        ax.set_xlabel("$t$")
        ax.set_ylabel(ylabel)
        if any(name for name, _ in curves) or rate is not None:
            ax.legend()
        fig.tight_layout()
        return save_figure(fig, stem, label=label, title=title, caption=caption, root=root)


def fig_phase(z: np.ndarray, zdot: np.ndarray, stem: os.PathLike | str, *, cycle: tuple[np.ndarray, np.ndarray] | None = None,
              label: str = "fig:phase", title: str = "Phase portrait of the shape",
              caption: str = "The shape z against its velocity z'; the black curve is the periodic cycle.",
              root: os.PathLike | str | None = None) -> FigureRef:
    """A phase portrait z vs z' of one or more solutions (``z``, ``zdot`` shape (N,) or (k, N)), with
    the limit cycle ``cycle = (z, z')`` drawn in black when given.

    Paper: th:Massera_red (the limit cycle in the shape variables).
    """
    zs, vs = _rows(z), _rows(zdot)
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(4.6, 4.2))
        for zz, vv in zip(zs, vs):
            ax.plot(zz, vv, lw=0.9, alpha=0.85)
            ax.plot(zz[:1], vv[:1], marker="o", color="0.3", markersize=3)
        if cycle is not None:
            ax.plot(np.asarray(cycle[0]), np.asarray(cycle[1]), color="black", lw=2.0, label="cycle")
            ax.legend()
        ax.set_xlabel("$z$")
        ax.set_ylabel(r"$\dot z$")
        fig.tight_layout()
        return save_figure(fig, stem, label=label, title=title, caption=caption, root=root)


# ------------------------------------------------------------------ animation


def gait_animation(t: np.ndarray, x: np.ndarray, stem: os.PathLike | str, *, frames: int = GIF_FRAMES,
                   spacing: float | None = None) -> pathlib.Path:
    """An animated GIF ``<stem>.gif`` of the blocks moving: positions ``x`` shape (n, N) at times ``t``
    shape (N,), ``frames`` evenly spaced samples. The view follows the barycentre; ground ticks move
    backwards as the crawler advances. Returns the path of the GIF.

    ``x`` are displacements from a reference configuration (rem:displacement), so blocks may cross
    in x; block i is drawn at ``x_i + i * spacing``, by default twice the largest |x_{i+1} - x_i|
    (at least 1), so the chain never overlaps itself.

    Paper: fig:crawler, rem:displacement, eq:reconstruction (the advance of the barycentre).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[1] != t.shape[0]:
        raise ValueError(f"x must have shape (n, {t.shape[0]}) for t of shape {t.shape}, got {x.shape}")
    idx = np.unique(np.linspace(0, t.size - 1, min(frames, t.size)).round().astype(int))
    n = x.shape[0]
    if spacing is None:
        spacing = max(1.0, 2.0 * float(np.max(np.abs(np.diff(x[:, idx], axis=0)))) if n > 1 else 1.0)
    x = x + spacing * np.arange(n)[:, None]
    width = 0.4 * spacing
    half = 0.5 * float(np.max(x[:, idx].max(axis=0) - x[:, idx].min(axis=0))) + 2 * width
    path = pathlib.Path(f"{os.fspath(stem)}.gif")
    path.parent.mkdir(parents=True, exist_ok=True)
    with plt.rc_context(RC | {"axes.grid": False}):
        fig, ax = plt.subplots(figsize=(5.0, 1.6))
        blocks = [ax.add_patch(Rectangle((0, 0), width, 0.6, facecolor="0.75", edgecolor="black")) for _ in x]
        (links,) = ax.plot([], [], color="black", lw=1.0)
        (ticks,) = ax.plot([], [], "|", color="0.4", markersize=8)
        stamp = ax.text(0.01, 0.9, "", transform=ax.transAxes, fontsize=7)
        ax.set_ylim(-0.2, 1.0)
        ax.set_yticks([])
        ax.axhline(0, color="black", lw=1.0)

        def draw(k: int) -> list:
            j = idx[k]
            xs, centre = x[:, j], float(np.mean(x[:, j]))
            for block, xi in zip(blocks, xs):
                block.set_x(xi - width / 2)
            links.set_data(np.repeat(xs, 2)[1:-1] + np.tile([width / 2, -width / 2], len(xs) - 1), np.full(2 * len(xs) - 2, 0.3))
            lo, hi = centre - half, centre + half
            step = 10 ** np.floor(np.log10(max(half, 1e-9)))
            grid = np.arange(np.ceil(lo / step) * step, hi, step)
            ticks.set_data(grid, np.zeros_like(grid))
            ax.set_xlim(lo, hi)
            stamp.set_text(f"t = {t[j]:.2f}")
            return [*blocks, links, ticks, stamp]

        anim = animation.FuncAnimation(fig, draw, frames=len(idx), blit=False)
        anim.save(path, writer=animation.PillowWriter(fps=GIF_FPS), dpi=GIF_DPI)
        plt.close(fig)
    return path
