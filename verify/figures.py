"""The report's figures, redrawn from arrays (no solver here): the paper's fig:crawler, fig:resonance,
fig:linear, plus convergence plots, phase portraits, Floquet multipliers, the stroboscopic map and a
gait animation with its poster. The three solutions of Example ex:linear keep their colours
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
th:attractor_viscous (multipliers), th:Massera_red (the period map), eq:reconstruction (the gait).
"""

from __future__ import annotations

import os
import pathlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import matplotlib

matplotlib.use("Agg")  # before pyplot: files only, no display, identical output everywhere

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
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
#: the gait animation: 30 frames a period (the shape's one oscillation reads smoothly) at 15 fps, two
#: seconds a period; 3 periods show the advance per period three times; 8.4 in at 100 dpi is 840 px wide
GIF_FRAMES_PER_PERIOD = 30
GIF_PERIODS = 3
GIF_FPS = 15
GIF_DPI = 100
GIF_WIDTH_IN = 8.4
#: multipliers within this of |lambda| = 1 count as on the unit circle (the full system's exact 1
#: comes out of a monodromy to ~1e-10; the reduced multipliers of the paper's examples are far from 1)
UNIT_CIRCLE_TOL = 1e-8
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
                root: os.PathLike | str | None, claim: str = "", animation: str = "") -> FigureRef:
    """Write ``stem``.png and ``stem``.pdf reproducibly (under RC), close the figure, return its FigureRef."""
    stem = pathlib.Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    with plt.rc_context(RC):  # savefig reads savefig.* and pdf.* at save time
        fig.savefig(stem.with_name(stem.name + ".png"), format="png", metadata=PNG_METADATA)
        fig.savefig(stem.with_name(stem.name + ".pdf"), format="pdf", metadata=PDF_METADATA)
    plt.close(fig)
    return FigureRef(label=label, stem=_ref_stem(stem, None if root is None else pathlib.Path(root)),
                     title=title, caption=caption, claim=claim, animation=animation)


# ------------------------------------------------------------------ fig:crawler


def _spring(ax: plt.Axes, x0: float, x1: float, y: float, coils: int = 4) -> list:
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


def unit_circle_position(multipliers: Sequence[complex] | np.ndarray, *, tol: float = UNIT_CIRCLE_TOL) -> np.ndarray:
    """For each multiplier: -1 inside the unit circle (|lambda| < 1 - tol), 0 on it, +1 outside."""
    r = np.abs(np.asarray(multipliers, dtype=complex))
    return np.where(r < 1 - tol, -1, np.where(r > 1 + tol, 1, 0))


def multiplier_verdict(multipliers: Sequence[complex] | np.ndarray) -> str:
    """One sentence on where the multipliers lie, e.g. "all 3 multipliers lie inside the unit circle
    (spectral radius 0.368 < 1): the cycle attracts exponentially"."""
    pos = unit_circle_position(multipliers)
    rho = float(np.max(np.abs(np.asarray(multipliers, dtype=complex))))
    n_out, n_on = int(np.sum(pos > 0)), int(np.sum(pos == 0))
    if n_out:
        return (f"{n_out} of {len(pos)} multipliers lie outside the unit circle (spectral radius {rho:.3g} > 1): "
                "the cycle is unstable")
    if n_on:
        return (f"{n_on} of {len(pos)} multipliers lie on the unit circle (spectral radius {rho:.3g}): "
                "the linearisation does not decide attraction")
    return (f"all {len(pos)} multipliers lie inside the unit circle (spectral radius {rho:.3g} < 1): "
            "the cycle attracts exponentially")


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


# ------------------------------------------------------------------ animation


@dataclass(frozen=True)
class GaitFrames:
    """What the gait animation shows: frame times shape (F,), drawn block positions shape (n, F)
    (displacements plus i * spacing), drawn barycentre shape (F,), block width and the fixed x-range."""

    t: np.ndarray
    x: np.ndarray
    barycentre: np.ndarray
    width: float
    xlim: tuple[float, float]
    frames_per_period: int


def gait_frames(t: np.ndarray, x: np.ndarray, *, period: float = 1.0, periods: int = GIF_PERIODS,
                frames_per_period: int = GIF_FRAMES_PER_PERIOD, spacing: float | None = None,
                masses: Sequence[float] | None = None) -> GaitFrames:
    """The frames of :func:`gait_animation`: the last ``periods`` periods of the run (all of it when
    shorter), ``frames_per_period`` frames each plus the last instant, positions interpolated at those
    times; the x-range covers every drawn block at every frame (the camera is fixed)."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[1] != t.shape[0]:
        raise ValueError(f"x must have shape (n, {t.shape[0]}) for t of shape {t.shape}, got {x.shape}")
    if frames_per_period < 1 or period <= 0:
        raise ValueError(f"frames_per_period = {frames_per_period} must be >= 1 and period = {period} > 0")
    span = min(periods * period, t[-1] - t[0])
    count = max(1, int(round(span / period * frames_per_period)))
    ts = t[-1] - span + span * np.arange(count + 1) / count
    xs = np.vstack([np.interp(ts, t, row) for row in x])
    n = x.shape[0]
    if spacing is None:
        spacing = max(1.0, 2.0 * float(np.max(np.abs(np.diff(xs, axis=0))))) if n > 1 else 1.0
    xs = xs + spacing * np.arange(n)[:, None]
    m = np.ones(n) if masses is None else np.asarray(masses, dtype=float)
    bary = (m / m.sum()) @ xs
    width = 0.4 * spacing
    lo, hi = float(xs.min()) - width, float(xs.max()) + width
    pad = 0.05 * (hi - lo)
    return GaitFrames(ts, xs, bary, width, (lo - pad, hi + pad), frames_per_period)


def gait_animation(t: np.ndarray, x: np.ndarray, stem: os.PathLike | str, *, period: float = 1.0,
                   periods: int = GIF_PERIODS, frames_per_period: int = GIF_FRAMES_PER_PERIOD,
                   spacing: float | None = None, masses: Sequence[float] | None = None,
                   colour: str = LINEAR_STYLES[0]["color"]) -> pathlib.Path:
    """An animated GIF ``<stem>.gif`` of the blocks moving: positions ``x`` shape (n, N) at times ``t``
    shape (N,); the last ``periods`` periods at ``frames_per_period`` frames each (GIF_FPS frames a second).
    Returns the path of the GIF.

    Top: the blocks on the ground joined by springs with their actuators (as in fig:crawler), the
    barycentre marked above them, under a fixed camera covering the whole animated run. Bottom, on
    the same x-axis: the trace of the barycentre's past positions against time (time runs down), with
    a dot at each t = kT, so the advance per period (the geometric phase g*) reads off the dots.

    ``x`` are displacements from a reference configuration (rem:displacement), so blocks may cross
    in x; block i is drawn at ``x_i + i * spacing``, by default twice the largest |x_{i+1} - x_i|
    (at least 1), so the chain never overlaps itself.

    Paper: fig:crawler, rem:displacement, eq:reconstruction (the advance of the barycentre).
    """
    g = gait_frames(t, x, period=period, periods=periods, frames_per_period=frames_per_period, spacing=spacing,
                    masses=masses)
    path = pathlib.Path(f"{os.fspath(stem)}.gif")
    path.parent.mkdir(parents=True, exist_ok=True)
    width = g.width
    phase = (g.t - g.t[0]) / period
    at_period = np.isclose(phase, np.round(phase), rtol=0, atol=1e-9)  # the frames at t = t_0 + kT
    with plt.rc_context(RC | {"axes.grid": False}):
        fig, (top, trace) = plt.subplots(2, 1, figsize=(GIF_WIDTH_IN, 4.2), sharex=True,
                                         gridspec_kw={"height_ratios": [1.0, 1.5]})
        top.set_xlim(*g.xlim)
        top.set_ylim(-0.35, 1.35)
        top.set_yticks([])
        top.axhline(0, color="black", lw=1.5)
        top.fill_between(g.xlim, -0.1, 0, hatch="////", facecolor="none", edgecolor="0.5", lw=0)
        blocks = [top.add_patch(Rectangle((0, 0), width, 0.8, facecolor="0.8", edgecolor="black", lw=1.2)) for _ in g.x]
        (marker,) = top.plot([], [], "v", color=colour, markersize=9, label=r"barycentre $\bar x$")
        stamp = top.text(0.005, 0.97, "", transform=top.transAxes, fontsize=9, va="top")
        top.legend(loc="upper right", fontsize=8)
        springs: list = []
        trace.plot(g.x.T, g.t, color="0.8", lw=0.8)  # the blocks' paths, faint, for scale
        (trail,) = trace.plot([], [], color=colour, lw=2.0, label=r"$\bar x(t)$, past positions")
        (ticks,) = trace.plot([], [], "o", color="black", markersize=4, label=r"$\bar x(kT)$")
        trace.set_ylim(g.t[-1], g.t[0])
        trace.set_ylabel("$t$")
        trace.set_xlabel("position (block i drawn at $x_i$ + i spacing)")
        trace.legend(loc="lower right", fontsize=8)
        fig.tight_layout()

        def draw(k: int) -> list:
            for artist in springs:
                artist.remove()
            springs.clear()
            xs = g.x[:, k]
            for block, xi in zip(blocks, xs):
                block.set_x(xi - width / 2)
            for a, b in zip(xs[:-1], xs[1:]):
                springs.extend(_spring(top, a + width / 2, b - width / 2, 0.4))
            marker.set_data([g.barycentre[k]], [1.05])
            trail.set_data(g.barycentre[: k + 1], g.t[: k + 1])
            sel = at_period[: k + 1]
            ticks.set_data(g.barycentre[: k + 1][sel], g.t[: k + 1][sel])
            stamp.set_text(f"t = {g.t[k]:.2f}")
            return [*blocks, *springs, marker, trail, ticks, stamp]

        _write_gif(fig, draw, g.t.size, path, legends=[top.get_legend(), trace.get_legend()],
                   moving=[*blocks, marker, trail, ticks, stamp])
        plt.close(fig)
    return path


def _write_gif(fig: plt.Figure, draw: Any, frames: int, path: pathlib.Path, *, legends: list, moving: list) -> None:
    """The frames of ``draw(k)`` (which returns the artists it moved or made) written as a GIF.

    The still parts (axes, ticks, labels, the faint paths) are rendered once and each frame restores
    them and draws only the moving artists, then the legends over them (blitting, about ten times
    faster than a full redraw and save per frame). One palette, taken from the last frame (where
    every colour of the run is on screen), serves all frames, without dithering: the frames are
    flat-coloured line art, and one palette keeps the GIF free of flicker and deterministic.
    """
    from PIL import Image

    for artist in [*moving, *legends]:
        artist.set_animated(True)
    fig.set_dpi(GIF_DPI)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    images = []
    for k in range(frames):
        canvas.restore_region(background)
        for artist in draw(k):
            artist.set_animated(True)
            fig.draw_artist(artist)
        for legend in legends:
            fig.draw_artist(legend)
        images.append(Image.fromarray(np.asarray(canvas.buffer_rgba())[:, :, :3].copy()))
    palette = images[-1].quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    frames_p = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    frames_p[0].save(path, save_all=True, append_images=frames_p[1:], duration=round(1000 / GIF_FPS), loop=0)


def draw_gait_poster(t: np.ndarray, x: np.ndarray, *, period: float = 1.0, periods: int = GIF_PERIODS,
                     masses: Sequence[float] | None = None, colour: str = LINEAR_STYLES[0]["color"]) -> plt.Figure:
    """The poster of the gait animation (see :func:`fig_gait`), not yet saved."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[1] != t.shape[0]:
        raise ValueError(f"x must have shape (n, {t.shape[0]}) for t of shape {t.shape}, got {x.shape}")
    m = np.ones(x.shape[0]) if masses is None else np.asarray(masses, dtype=float)
    bary = (m / m.sum()) @ x
    k = np.arange(int(np.floor((t[-1] - t[0]) / period + 1e-9)) + 1)
    tk = t[0] + k * period
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(7.2, 3.6))
        greys = ("0.25", "0.55", "0.4", "0.7")
        dashes = ("-", "--", "-.", ":")
        for i, row in enumerate(x):
            ax.plot(t, row, color=greys[i % 4], linestyle=dashes[i % 4], lw=1.0, label=f"$x_{{{i + 1}}}(t)$")
        ax.plot(t, bary, color=colour, lw=2.0, label=r"barycentre $\bar x(t)$")
        ax.plot(tk, np.interp(tk, t, bary), "o", color="black", markersize=4, label=r"$\bar x(kT)$")
        start = max(t[0], t[-1] - periods * period)
        ax.axvspan(start, t[-1], color="0.9", zorder=0, label="animated")
        ax.set_xlabel("$t$")
        ax.set_ylabel("position")
        ax.legend(loc="best", ncol=2)
        fig.tight_layout()
    return fig


def fig_gait(t: np.ndarray, x: np.ndarray, stem: os.PathLike | str, *, period: float = 1.0,
             periods: int = GIF_PERIODS, frames_per_period: int = GIF_FRAMES_PER_PERIOD,
             masses: Sequence[float] | None = None, colour: str = LINEAR_STYLES[0]["color"],
             label: str = "fig:gait", title: str = "The gait", caption: str = "",
             root: os.PathLike | str | None = None) -> FigureRef:
    """The gait animation ``<stem>.gif`` (:func:`gait_animation`) and its poster ``<stem>.png/.pdf``:
    the block positions x_i(t) and the barycentre against t over the whole run, the animated stretch
    shaded, a dot at each t = kT. The FigureRef's ``animation`` is the GIF's path relative to the report.

    Paper: eq:reconstruction, def:relativeperiodic.
    """
    gif = gait_animation(t, x, stem, period=period, periods=periods, frames_per_period=frames_per_period,
                         masses=masses, colour=colour)
    ref = save_figure(draw_gait_poster(t, x, period=period, periods=periods, masses=masses, colour=colour), stem,
                      label=label, title=title, caption=caption or "Positions of the blocks and of the barycentre; "
                      "the shaded stretch is animated.", root=root)
    assert gif.name == pathlib.Path(ref.stem).name + ".gif"  # the GIF sits beside the poster
    return replace(ref, animation=f"{ref.stem}.gif")
