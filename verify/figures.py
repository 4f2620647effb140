"""The report's figures, redrawn from arrays (no solver here): the paper's fig:crawler, fig:resonance,
fig:linear, plus convergence plots, phase portraits,
Floquet multipliers and the stroboscopic map (the gait animation and its poster are
:mod:`verify.animation`'s). The three solutions of Example ex:linear keep their colours
(LINEAR_STYLES) in every figure, and every figure of several curves has a legend.

Each ``draw_*`` function builds a figure and returns it unsaved (tests inspect its legends and
artists); the matching ``fig_*`` function saves it.

Each ``fig_*`` function writes ``<stem>.png`` (for REPORT.md) and ``<stem>.pdf`` (for report.tex) and returns a
:class:`FigureRef`. Output is byte-for-byte reproducible: the Agg backend, fixed rcParams (so no
user matplotlibrc leaks in), and no timestamps or software tags in the files' metadata.

``FigureRef.stem`` is relative to the report's directory: ``root`` if given, else the stem's
grandparent (the layout ``<report dir>/figures/<name>``), so ``reports/figures/fig-linear`` is
recorded as ``figures/fig-linear``.

Paper: fig:crawler, fig:resonance, fig:linear (Example ex:linear), th:contrazione (convergence),
th:attractor_viscous (multipliers), th:Massera_red (the period map).
"""

from __future__ import annotations

import io
import os
import pathlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import matplotlib

matplotlib.use("Agg")  # before pyplot: files only, no display, identical output everywhere

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from proofs_check.dynamics.floquet import UNIT_CIRCLE_TOL, multiplier_verdict, unit_circle_position  # noqa: E402
from verify.files import write_bytes  # noqa: E402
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
#: their names, in the same order: legends and the pairs of the contraction plot say "orange-violet"
LINEAR_NAMES = ("orange", "violet", "green")
#: fig:linear's default caption. ex_linear() is eqcrawl with ex:linear's data, whose forcing P^T A_sh L
#: is (-5 cos 2 pi t, +5 cos 2 pi t); eq:example as printed has +5 cos in the first equation (the
#: misprint the check eq:example finds), and y(t) = -(x_2, x_1)(t + 1/2) maps its solutions to ours
LINEAR_CAPTION = ("Three solutions of eqcrawl with ex:linear's data (eq:example with its forcing signs corrected; "
                  "the printed form gives the mirror-image gait travelling the other way): shape z(t), "
                  "barycentre position, barycentre velocity and a zoom of the velocity on the last periods. "
                  "Initial states (x1, x1', x2, x2') = (1/6, -7, -1/6, 2) orange solid, (5/2, 2, -5/2, 3) violet "
                  "dash-dotted, (3/2, 10, -3/2, 1) green dashed.")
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


def figure_bytes(fig: plt.Figure, fmt: str) -> bytes:
    """The figure as a reproducible ``fmt`` ("png" or "pdf") file's bytes (under RC, without metadata):
    drawn in memory, so that every file is written by :mod:`verify.files`."""
    buf = io.BytesIO()
    with plt.rc_context(RC):  # savefig reads savefig.* and pdf.* at save time
        fig.savefig(buf, format=fmt, metadata=PNG_METADATA if fmt == "png" else PDF_METADATA)
    return buf.getvalue()


def save_figure(fig: plt.Figure, stem: os.PathLike | str, *, label: str, title: str, caption: str,
                root: os.PathLike | str | None, claim: str = "", animation: str = "") -> FigureRef:
    """Write ``stem``.png and ``stem``.pdf reproducibly (under RC), close the figure, return its FigureRef."""
    stem = pathlib.Path(stem)
    for fmt in ("png", "pdf"):
        write_bytes(stem.with_name(f"{stem.name}.{fmt}"), figure_bytes(fig, fmt))
    plt.close(fig)
    return FigureRef(label=label, stem=_ref_stem(stem, None if root is None else pathlib.Path(root)),
                     title=title, caption=caption, claim=claim, animation=animation)


# ------------------------------------------------------------------ fig:crawler


def draw_spring(ax: plt.Axes, x0: float, x1: float, y: float, coils: int = 4) -> list:
    """A zigzag spring from x0 to x1 with an actuator box in its middle (the paper's active link);
    returns the artists drawn (the animation removes them before drawing the next frame's)."""
    mid, half = (x0 + x1) / 2, (x1 - x0) * 0.12
    drawn = []
    for a, b in ((x0, mid - half), (mid + half, x1)):
        xs = np.linspace(a, b, 2 * coils + 1)
        ys = y + 0.12 * np.array([0.0] + [(-1) ** k for k in range(2 * coils - 1)] + [0.0])
        drawn += ax.plot(xs, ys, color="black", lw=1.0)
    drawn.append(ax.add_patch(Rectangle((mid - half, y - 0.1), 2 * half, 0.2, fill=False, lw=1.0)))
    drawn += ax.plot([mid - half * 0.4, mid + half * 1.4], [y, y], color="black", lw=1.0)
    return drawn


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
                draw_spring(ax, x + width, x + width + gap, 0.4)
                continue
            ax.add_patch(Rectangle((x, 0.0), width, 0.8, facecolor="0.8", edgecolor="black", lw=1.2))
            ax.text(x + width / 2, 0.4, f"$m_{{{i + 1}}}$", ha="center", va="center")
            ax.text(x + width / 2, -0.22, f"${sp.latex(sp.sympify(masses[i]))}$", ha="center", va="center", fontsize=7)
            if slot + 1 < len(shown):
                draw_spring(ax, x + width, x + width + gap, 0.4)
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


def _labels(items: Sequence[str], n: int) -> list[str]:
    """Legend labels of ``n`` curves: the given ones, else "solution k" (every multi-curve figure has a legend)."""
    given = list(items)[:n]
    return [lab or f"solution {k}" for k, lab in enumerate(given + [""] * (n - len(given)), start=1)]


def draw_linear(trajs: Sequence[Any], *, period: float = 1.0, zoom_periods: float = 2.0) -> plt.Figure:
    """The four panels of fig:linear (see :func:`fig_linear`), not yet saved; the legend names each
    trajectory (its ``label``, else "solution k")."""
    items = [_as_trajectory(tr, with_position=True) for tr in trajs]
    if not 1 <= len(items) <= len(LINEAR_STYLES):
        raise ValueError(f"fig_linear draws 1 to {len(LINEAR_STYLES)} trajectories, got {len(items)}")
    names = _labels([tr.label for tr in items], len(items))
    with plt.rc_context(RC):
        fig, axes = plt.subplots(2, 2, figsize=(8.0, 5.6))
        (a_shape, a_pos), (a_vel, a_zoom) = axes
        for tr, style, name in zip(items, LINEAR_STYLES, names):
            t = np.asarray(tr.t, dtype=float)
            for r, row in enumerate(_rows(tr.z)):
                a_shape.plot(t, row, **style, label=name if r == 0 else None)
            if tr.xbar is not None:
                a_pos.plot(t, tr.xbar, **style, label=name)
            a_vel.plot(t, tr.xbar_dot, **style, label=name)
            last = t >= t[-1] - zoom_periods * period
            a_zoom.plot(t[last], np.asarray(tr.xbar_dot)[last], **style, label=name)
        a_shape.set_title("shape $z(t)$")
        a_pos.set_title(r"barycentre position $\bar x(t)$")
        a_vel.set_title(r"barycentre velocity $\dot{\bar x}(t)$")
        a_zoom.set_title(r"$\dot{\bar x}(t)$, last periods")
        for ax in axes.flat:
            ax.set_xlabel("$t$")
        # one legend, in the panel with most room (the shape's curves overlap after the transient)
        (a_pos if any(tr.xbar is not None for tr in items) else a_shape).legend(title="initial state", loc="best")
        fig.tight_layout()
    return fig


def fig_linear(trajs: Sequence[Any], stem: os.PathLike | str, *, period: float = 1.0, zoom_periods: float = 2.0,
               label: str = "fig:linear", title: str = "Example ex:linear: convergence to the gait",
               caption: str = LINEAR_CAPTION, root: os.PathLike | str | None = None) -> FigureRef:
    """fig:linear: four panels (shape; barycentre position; barycentre velocity; velocity on the last
    ``zoom_periods`` periods) for up to three trajectories (t, z, xbar, xbar_dot), styled as in the
    paper's caption (LINEAR_STYLES), with a legend of their labels.

    Paper: fig:linear, ex:linear.
    """
    return save_figure(draw_linear(trajs, period=period, zoom_periods=zoom_periods), stem, label=label, title=title,
                       caption=caption, root=root)


# ------------------------------------------------------------------ convergence, phase portrait


def pair_style(a: Mapping[str, Any], b: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """The two layers of a curve that compares solutions a and b: a solid line in a's colour under a
    dashed line in b's, so the curve reads as alternating a-b dashes."""
    return {"color": a["color"], "linestyle": "-"}, {"color": b["color"], "linestyle": (0, (3.0, 3.0))}


#: the style of E between each pair of ex:linear's solutions, keyed like trajectories.pairwise_energy's output
LINEAR_PAIR_STYLES: dict[str, tuple[dict[str, Any], dict[str, Any]]] = {
    f"E({LINEAR_NAMES[i]}, {LINEAR_NAMES[j]})": pair_style(LINEAR_STYLES[i], LINEAR_STYLES[j])
    for i in range(3) for j in range(i + 1, 3)}


def draw_convergence(t: np.ndarray, distances: Mapping[str, np.ndarray] | np.ndarray, *, ylabel: str = "$E(t)$",
                     rate: float | None = None,
                     styles: Mapping[str, Mapping[str, Any] | tuple[Mapping[str, Any], Mapping[str, Any]]] | None = None,
                     ) -> plt.Figure:
    """The semilog plot of :func:`fig_convergence`, not yet saved."""
    from matplotlib.legend_handler import HandlerTuple

    t = np.asarray(t, dtype=float)
    if isinstance(distances, Mapping):
        curves = [(str(k), np.asarray(v, dtype=float)) for k, v in distances.items()]
    else:
        arr = np.asarray(distances, dtype=float)
        curves = [("", row) for row in (arr[None, :] if arr.ndim == 1 else arr)]
    names = _labels([name for name, _ in curves], len(curves))
    styles = styles or {}
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        handles, texts = [], []
        for (key, d), name in zip(curves, names):
            y = np.where(d > LOG_FLOOR, d, np.nan)
            style = styles.get(key, {})
            layers = style if isinstance(style, tuple) else (style,)
            drawn = tuple(ax.semilogy(t, y, **dict(layer))[0] for layer in layers)
            handles.append(drawn if len(drawn) > 1 else drawn[0])
            texts.append(name)
        if rate is not None and curves:
            d0 = curves[0][1]
            first = np.flatnonzero(d0 > LOG_FLOOR)
            if first.size:
                i = first[0]
                (ref,) = ax.semilogy(t, d0[i] * np.exp(-rate * (t - t[i])), color="black", linestyle="--", lw=1.0)
                handles.append(ref)
                texts.append(f"bound, rate {rate:.4g}")
        ax.set_xlabel("$t$")
        ax.set_ylabel(ylabel)
        if len(handles) > 1 or any(name for name, _ in curves):
            ax.legend(handles, texts, handler_map={tuple: HandlerTuple(ndivide=1, pad=0.0)})
        fig.tight_layout()
    return fig


def fig_convergence(t: np.ndarray, distances: Mapping[str, np.ndarray] | np.ndarray, stem: os.PathLike | str, *,
                    ylabel: str = "$E(t)$", rate: float | None = None, label: str = "fig:convergence",
                    title: str = "Convergence of solutions",
                    caption: str = "Distance between solutions on a semilog scale; a straight line is exponential decay.",
                    styles: Mapping[str, Any] | None = None, root: os.PathLike | str | None = None) -> FigureRef:
    """A semilog plot of distances against time: E(t) between pairs of solutions, or the distance to
    the cycle. ``distances`` maps a legend label to an array shape (N,), or is one array shape (N,) or
    (k, N). ``styles`` maps a label to a line style, or to two (a pair's two colours, :func:`pair_style`).
    With ``rate``, a dashed line C exp(-rate t) through the first point of the first curve.

    Paper: th:contrazione, eq:dotE.
    """
    return save_figure(draw_convergence(t, distances, ylabel=ylabel, rate=rate, styles=styles), stem, label=label,
                       title=title, caption=caption, root=root)


def draw_phase(z: np.ndarray, zdot: np.ndarray, *, cycle: tuple[np.ndarray, np.ndarray] | None = None,
               labels: Sequence[str] = (), styles: Sequence[Mapping[str, Any]] = ()) -> plt.Figure:
    """The phase portrait of :func:`fig_phase`, not yet saved."""
    zs, vs = _rows(z), _rows(zdot)
    names = _labels(labels, len(zs))
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(4.6, 4.2))
        for k, (zz, vv) in enumerate(zip(zs, vs)):
            style = dict(styles[k]) if k < len(styles) else {}
            (line,) = ax.plot(zz, vv, lw=0.9, alpha=0.85, label=names[k], **style)
            ax.plot(zz[:1], vv[:1], marker="o", color=line.get_color(), markersize=4)
        if cycle is not None:
            ax.plot(np.asarray(cycle[0]), np.asarray(cycle[1]), color="black", lw=2.0, label="limit cycle")
        if len(zs) > 1 or cycle is not None or labels:
            ax.legend(loc="best")
        ax.set_xlabel("$z$")
        ax.set_ylabel(r"$\dot z$")
        fig.tight_layout()
    return fig


def fig_phase(z: np.ndarray, zdot: np.ndarray, stem: os.PathLike | str, *, cycle: tuple[np.ndarray, np.ndarray] | None = None,
              label: str = "fig:phase", title: str = "Phase portrait of the shape",
              caption: str = "The shape z against its velocity z'; the black curve is the periodic cycle.",
              labels: Sequence[str] = (), styles: Sequence[Mapping[str, Any]] = (),
              root: os.PathLike | str | None = None) -> FigureRef:
    """A phase portrait z vs z' of one or more solutions (``z``, ``zdot`` shape (N,) or (k, N); a dot
    marks each start), with the limit cycle ``cycle = (z, z')`` drawn in black when given. ``labels``
    and ``styles`` name and style the solutions in order (LINEAR_STYLES for ex:linear's).

    Paper: th:Massera_red (the limit cycle in the shape variables).
    """
    return save_figure(draw_phase(z, zdot, cycle=cycle, labels=labels, styles=styles), stem, label=label, title=title,
                       caption=caption, root=root)


# ------------------------------------------------------------------ Floquet multipliers, stroboscopic map


def draw_multipliers(multipliers: Sequence[complex] | np.ndarray) -> plt.Figure:
    """The multipliers in the complex plane with the unit circle; inside ones as dots, others as red
    crosses; the spectral radius drawn as a dotted circle and annotated."""
    mult = np.asarray(multipliers, dtype=complex)
    if mult.ndim != 1 or mult.size == 0:
        raise ValueError(f"multipliers must have shape (k,) with k >= 1, got {mult.shape}")
    pos = unit_circle_position(mult)
    rho = float(np.max(np.abs(mult)))
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(4.6, 4.4))
        s = np.linspace(0.0, 2 * np.pi, 361)
        ax.plot(np.cos(s), np.sin(s), color="black", lw=1.2, label="unit circle")
        ax.plot(rho * np.cos(s), rho * np.sin(s), color="0.45", lw=1.0, linestyle=":",
                label=f"spectral radius {rho:.3g}")
        for where, marker, colour, text in ((-1, "o", "#1f77b4", "inside"), (0, "D", "#9467bd", "on the circle"),
                                            (1, "x", "#d62728", "outside")):
            sel = mult[pos == where]
            if sel.size:
                ax.plot(sel.real, sel.imag, linestyle="none", marker=marker, color=colour, markersize=7,
                        markeredgewidth=2.0 if marker == "x" else 1.0, label=f"{text} ({sel.size})")
        top = mult[int(np.argmax(np.abs(mult)))]
        ax.annotate(rf"$\rho = {rho:.3g}$" + (" > 1" if rho > 1 + UNIT_CIRCLE_TOL else ""),
                    xy=(top.real, top.imag), xytext=(10, 10), textcoords="offset points", fontsize=9,
                    arrowprops={"arrowstyle": "-", "color": "0.4", "lw": 0.8})
        lim = 1.25 * max(1.0, rho)
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.axhline(0, color="0.6", lw=0.6)
        ax.axvline(0, color="0.6", lw=0.6)
        ax.set_xlabel(r"Re $\lambda$")
        ax.set_ylabel(r"Im $\lambda$")
        ax.legend(loc="lower left")
        fig.tight_layout()
    return fig


def fig_multipliers(multipliers: Sequence[complex] | np.ndarray, stem: os.PathLike | str, *,
                    label: str = "fig:multipliers", title: str = "Floquet multipliers of the cycle",
                    caption: str = "", root: os.PathLike | str | None = None) -> FigureRef:
    """The Floquet multipliers (shape (k,), complex) in the complex plane with the unit circle and
    the spectral radius; the caption, ``caption`` followed by :func:`multiplier_verdict`, says whether
    they all lie inside (exponential attraction) or which lie on or outside the circle.

    Paper: th:attractor_viscous (exponential convergence: rho < 1), th:Massera_red.
    """
    verdict = multiplier_verdict(multipliers)
    caption = f"{caption.rstrip()} {verdict[:1].upper()}{verdict[1:]}." if caption else f"{verdict[:1].upper()}{verdict[1:]}."
    return save_figure(draw_multipliers(multipliers), stem, label=label, title=title, caption=caption, root=root)


def draw_stroboscopic(samples: np.ndarray, fixed_point: np.ndarray, *, n: int, labels: Sequence[str] = (),
                      styles: Sequence[Mapping[str, Any]] = (), cycle: tuple[np.ndarray, np.ndarray] | None = None,
                      rho: float | None = None) -> plt.Figure:
    """The period map of :func:`fig_stroboscopic`, not yet saved."""
    samples = np.asarray(samples, dtype=float)
    eta = np.asarray(fixed_point, dtype=float)
    if samples.ndim != 3 or samples.shape[2] != eta.shape[0] or eta.shape[0] != 2 * n - 1:
        raise ValueError(f"samples must have shape (k, K, {2 * n - 1}) and the fixed point ({2 * n - 1},) for n = {n}, "
                         f"got {samples.shape} and {eta.shape}")
    names = _labels(labels, samples.shape[0])
    markers = ("o", "s", "^", "D", "v")
    k = np.arange(samples.shape[1])
    with plt.rc_context(RC):
        fig, (a_plane, a_dist) = plt.subplots(1, 2, figsize=(8.6, 3.8))
        if cycle is not None:
            a_plane.plot(np.asarray(cycle[0]), np.asarray(cycle[1]), color="0.6", lw=1.0, label="limit cycle")
        for j, run in enumerate(samples):
            style = {"color": f"C{j}", "linestyle": "-"} | (dict(styles[j]) if j < len(styles) else {})
            zk, zdk = run[:, 0], run[:, n] - run[:, n - 1]  # z_1 and z_1' = v_2 - v_1 at t = kT
            a_plane.plot(zk, zdk, lw=0.8, alpha=0.7, marker=markers[j % len(markers)], markersize=4, label=names[j],
                         **style)
            d = np.max(np.abs(run - eta[None, :]), axis=1)
            a_dist.semilogy(k, np.where(d > LOG_FLOOR, d, np.nan), marker=markers[j % len(markers)], markersize=4,
                            label=names[j], **style)
        a_plane.plot([eta[0]], [eta[n] - eta[n - 1]], linestyle="none", marker="*", color="black", markersize=12,
                     label="fixed point (the cycle at t = 0)")
        if rho is not None:
            d0 = np.max(np.abs(samples[:, 0, :] - eta[None, :]))
            a_dist.semilogy(k, d0 * rho ** k, color="black", linestyle="--", lw=1.0, label=rf"$\rho^k$, $\rho = {rho:.3g}$")
        a_plane.set_xlabel("$z(kT)$")
        a_plane.set_ylabel(r"$\dot z(kT)$")
        a_plane.set_title("the period map in the shape plane")
        a_dist.set_xlabel("period $k$")
        a_dist.set_ylabel(r"$|\eta(kT) - \eta^*(0)|_\infty$")
        a_dist.set_title("distance to the fixed point")
        a_plane.legend(loc="best", fontsize=7)
        a_dist.legend(loc="best", fontsize=7)
        fig.tight_layout()
    return fig


def fig_stroboscopic(samples: np.ndarray, fixed_point: np.ndarray, stem: os.PathLike | str, *, n: int,
                     labels: Sequence[str] = (), styles: Sequence[Mapping[str, Any]] = (),
                     cycle: tuple[np.ndarray, np.ndarray] | None = None, rho: float | None = None,
                     label: str = "fig:stroboscopic", title: str = "The stroboscopic (period) map",
                     caption: str = "The reduced state sampled once per period converges to the fixed point.",
                     root: os.PathLike | str | None = None) -> FigureRef:
    """The period map eta -> phi_T(eta) of eq:reduced: ``samples`` shape (k, K, 2n-1) are the reduced
    states eta(jT) = (z, v)(jT), j < K, of k solutions; ``fixed_point`` eta*(0) shape (2n-1,). Left:
    (z_1, z_1') at t = jT with the fixed point (and the cycle, faint); right: |eta(jT) - eta*(0)|_inf
    against j on a semilog scale, with rho^j (the spectral radius) for the slope when given.

    Paper: th:Massera_red (every solution converges to the periodic one), def:asympt_gait.
    """
    return save_figure(draw_stroboscopic(samples, fixed_point, n=n, labels=labels, styles=styles, cycle=cycle, rho=rho),
                       stem, label=label, title=title, caption=caption, root=root)
