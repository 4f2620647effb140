"""The gait: an animated GIF of the blocks moving (blocks, springs and actuators under a fixed camera,
the barycentre's trace below) and its poster, the block positions and the barycentre against t.

Drawn from arrays like every figure of :mod:`verify.figures` (same rcParams, same reproducible
files); the GIF's frames are blitted (the still parts rendered once) with one palette.

Paper: fig:crawler, rem:displacement, eq:reconstruction (the advance of the barycentre per period,
the geometric phase), def:relativeperiodic.
"""

from __future__ import annotations

import io
import os
import pathlib
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import matplotlib

matplotlib.use("Agg")  # before pyplot, as in verify.figures: files only, identical output everywhere

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from verify.figures import LINEAR_STYLES, RC, draw_spring, save_figure  # noqa: E402
from verify.files import write_bytes  # noqa: E402
from verify.report import FigureRef  # noqa: E402

#: the gait animation: 30 frames a period (the shape's one oscillation reads smoothly) at 15 fps, two
#: seconds a period; 3 periods show the advance per period three times; 8.4 in at 100 dpi is 840 px wide
GIF_FRAMES_PER_PERIOD = 30
GIF_PERIODS = 3
GIF_FPS = 15
GIF_DPI = 100
GIF_WIDTH_IN = 8.4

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
                springs.extend(draw_spring(top, a + width / 2, b - width / 2, 0.4))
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
    buf = io.BytesIO()
    frames_p[0].save(buf, format="GIF", save_all=True, append_images=frames_p[1:], duration=round(1000 / GIF_FPS),
                     loop=0)
    write_bytes(path, buf.getvalue())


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
