"""Figures from synthetic arrays: files written, FigureRefs relative to the report, byte-identical
renders (PNG, PDF and GIF), input shapes checked; ex:linear's colours and legends, the captions' form of
eq:example, the multiplier plot inside/outside the unit circle, the stroboscopic map and the gait
animation's size."""

from __future__ import annotations

import pathlib
from types import SimpleNamespace

import matplotlib.colors as mcolors
import numpy as np
import pytest
import sympy as sp
from PIL import Image

from proofs_check import paper
from proofs_check.dynamics.floquet import floquet, multiplier_verdict, unit_circle_position
from proofs_check.dynamics.gait import cycle_summary
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.trajectories import stroboscopic_samples
from proofs_check.examples import EX_LINEAR_INITIALS, ex_linear, ex_linear_printed
from verify import animation, figures, paper_figures
from verify.figures import Trajectory

T = np.linspace(0.0, 6.0, 301)
Z = 5 * np.cos(2 * np.pi * T) + 3 * np.exp(-T)
XBAR = 0.1 * T + 0.05 * np.sin(2 * np.pi * T)
XDOT = 0.1 + 0.2 * np.cos(4 * np.pi * T) + np.exp(-T)
#: three synthetic reduced states (z, v1, v2) converging to ETA_STAR by a factor 0.4 a period
ETA_STAR = np.array([-0.25, -0.05, 0.4])
STROBE = ETA_STAR + 0.4 ** np.arange(8)[None, :, None] * np.array([[1.0, -2.0, 0.5], [-3.0, 1.0, 1.0], [2.0, 2.0, -1.0]])[:, None, :]
MULT_INSIDE = np.array([0.19 + 0.31j, 0.19 - 0.31j, 0.135])
#: a negative control: one multiplier outside the unit circle
MULT_OUTSIDE = np.array([1.5, 0.5 + 0.2j, 0.5 - 0.2j])


def _draw_all(out: pathlib.Path) -> list:
    figs = out / "figures"
    return [
        figures.fig_crawler(ex_linear(), figs / "fig-crawler"),
        figures.fig_crawler(SimpleNamespace(masses=[sp.Rational(1, 2)] * 12, name="chain"), figs / "fig-chain"),
        figures.fig_resonance((T, Z * T, XDOT), figs / "fig-resonance"),
        figures.fig_linear([(T, Z, XBAR, XDOT), Trajectory(T, Z + 1, XDOT + 0.1, XBAR + 1, label="second"),
                            {"t": T, "z": Z - 1, "xbar": XBAR - 1, "xbar_dot": XDOT - 0.1}], figs / "fig-linear"),
        figures.fig_convergence(T, {"pair 1": np.exp(-0.4 * T), "pair 2": np.r_[0.0, 2 * np.exp(-0.4 * T[1:])]},
                                figs / "fig-convergence", rate=0.4),
        figures.fig_phase(np.vstack([Z, Z + 1]), np.vstack([np.gradient(Z, T), np.gradient(Z, T)]), figs / "fig-phase",
                          cycle=(5 * np.cos(2 * np.pi * T), -10 * np.pi * np.sin(2 * np.pi * T))),
        figures.fig_multipliers(MULT_INSIDE, figs / "fig-multipliers"),
        figures.fig_stroboscopic(STROBE, ETA_STAR, figs / "fig-strobe", n=2, rho=0.4, styles=figures.LINEAR_STYLES),
    ]


def _legend_texts(ax) -> list[str]:
    legend = ax.get_legend()
    assert legend is not None, f"axes {ax.get_title()!r} has no legend"
    return [t.get_text() for t in legend.get_texts()]


def _same_colour(a: str, b: str) -> bool:
    return mcolors.to_hex(a) == mcolors.to_hex(b)


def test_figures_are_written_and_reproducible(tmp_path: pathlib.Path) -> None:
    refs = _draw_all(tmp_path / "a")
    _draw_all(tmp_path / "b")
    for ref in refs:
        assert not pathlib.PurePosixPath(ref.stem).is_absolute() and ref.stem.startswith("figures/")
        assert ref.title and ref.caption
        for ext in (".png", ".pdf"):
            a = (tmp_path / "a" / (ref.stem + ext)).read_bytes()
            b = (tmp_path / "b" / (ref.stem + ext)).read_bytes()
            assert len(a) > 1000, f"{ref.stem}{ext} is suspiciously small"
            assert a == b, f"{ref.stem}{ext} differs between two renders"
    pdf = (tmp_path / "a" / "figures" / "fig-linear.pdf").read_bytes()
    assert b"CreationDate" not in pdf and b"Matplotlib" not in pdf
    assert {r.label for r in refs} >= {"fig:crawler", "fig:resonance", "fig:linear"}


def test_root_makes_the_stem_relative(tmp_path: pathlib.Path) -> None:
    ref = figures.fig_crawler(ex_linear(), tmp_path / "out" / "img" / "crawler", root=tmp_path / "out")
    assert ref.stem == "img/crawler"


# ------------------------------------------------------------------ colours and legends


def test_fig_linear_keeps_the_three_styles_and_names_them() -> None:
    trajs = [Trajectory(T, Z + k, XDOT, XBAR + k, label=lab) for k, lab in enumerate(paper_figures.LINEAR_LABELS)]
    fig = figures.draw_linear(trajs)
    a_shape, a_pos = fig.axes[0], fig.axes[1]
    assert _legend_texts(a_pos) == list(paper_figures.LINEAR_LABELS)
    for line, style in zip(a_shape.get_lines(), figures.LINEAR_STYLES):
        assert _same_colour(line.get_color(), style["color"]) and line.get_linestyle() == style["linestyle"]
    # the labels name the initial states of the paper's caption, in its order
    assert paper_figures.LINEAR_LABELS[0] == "orange (1/6, -7, -1/6, 2)"
    assert paper_figures.LINEAR_LABELS[1].startswith("violet (5/2") and paper_figures.LINEAR_LABELS[2].startswith("green")
    # unlabelled trajectories still get a legend
    assert _legend_texts(figures.draw_linear([(T, Z, XBAR, XDOT)] * 2).axes[1]) == ["solution 1", "solution 2"]


def test_contraction_pairs_are_drawn_in_both_colours() -> None:
    names = figures.LINEAR_NAMES
    curves = {f"E({a}, {b})": np.exp(-0.3 * T) * (k + 1)
              for k, (a, b) in enumerate([(names[0], names[1]), (names[0], names[2]), (names[1], names[2])])}
    ax = figures.draw_convergence(T, curves, styles=figures.LINEAR_PAIR_STYLES).axes[0]
    assert _legend_texts(ax) == ["E(orange, violet)", "E(orange, green)", "E(violet, green)"]
    colours = [mcolors.to_hex(line.get_color()) for line in ax.get_lines()]
    orange, violet, green = (s["color"] for s in figures.LINEAR_STYLES)
    assert colours == [orange, violet, orange, green, violet, green]  # each pair: its first under its second
    assert set(figures.LINEAR_PAIR_STYLES) == set(curves)


def test_phase_portrait_uses_the_styles_and_has_a_legend() -> None:
    fig = figures.draw_phase(np.vstack([Z, Z + 1, Z - 1]), np.vstack([Z, Z, Z]), cycle=(Z, Z),
                             labels=paper_figures.LINEAR_LABELS, styles=figures.LINEAR_STYLES)
    ax = fig.axes[0]
    assert _legend_texts(ax) == [*paper_figures.LINEAR_LABELS, "limit cycle"]
    drawn = [line for line in ax.get_lines() if line.get_label() in paper_figures.LINEAR_LABELS]
    assert [mcolors.to_hex(line.get_color()) for line in drawn] == [s["color"] for s in figures.LINEAR_STYLES]
    assert _legend_texts(figures.draw_phase(np.vstack([Z, Z]), np.vstack([Z, Z])).axes[0]) == ["solution 1", "solution 2"]


# ------------------------------------------------------------------ the caption's form of eq:example


def test_fig_linear_caption_states_the_corrected_form() -> None:
    cap = figures.LINEAR_CAPTION
    assert "eqcrawl with ex:linear's data" in cap and "forcing signs corrected" in cap
    assert "mirror-image gait travelling the other way" in cap
    assert "orange solid" in cap and "violet dash-dotted" in cap and "green dashed" in cap


def test_the_caption_is_true_of_the_plotted_model() -> None:
    """The data of fig:linear are solutions of ex_linear(): its forcing P^T A_sh L(t) = (-5, 5) cos 2 pi t,
    while eq:example prints +5 cos 2 pi t in the first equation; the printed form's gait is the mirror image,
    travelling with the opposite mean velocity."""
    model, printed = ex_linear(), ex_linear_printed()
    for t in (0.0, 0.1, 0.37):
        c = 5 * np.cos(2 * np.pi * t)
        np.testing.assert_allclose(model.ell(t), [-c, c], rtol=0, atol=1e-12)
        np.testing.assert_allclose(printed.ell(t), [c, -c], rtol=0, atol=1e-12)
    ours, theirs = cycle_summary(model), cycle_summary(printed)
    assert ours.mean_velocity > 0.1
    assert theirs.mean_velocity == pytest.approx(-ours.mean_velocity, rel=1e-8, abs=1e-10)
    assert ours.state0.z == pytest.approx(tuple(-z for z in theirs.state0.z), rel=1e-8, abs=1e-10)


# ------------------------------------------------------------------ Floquet multipliers, stroboscopic map


def test_ex_linear_multipliers_are_inside_the_unit_circle() -> None:
    model = ex_linear()
    mult = floquet(model, find_cycle(model)).multipliers
    assert mult.shape == (3,)  # the reduced system of n = 2 blocks: dimension 2n - 1
    assert np.all(unit_circle_position(mult) == -1)
    ax = figures.draw_multipliers(mult).axes[0]
    texts = _legend_texts(ax)
    assert "unit circle" in texts and "inside (3)" in texts and not any(t.startswith("outside") for t in texts)
    assert multiplier_verdict(mult).startswith("all 3 multipliers lie inside the unit circle")


def test_a_multiplier_outside_is_drawn_and_reported(tmp_path: pathlib.Path) -> None:
    assert unit_circle_position(MULT_OUTSIDE).tolist() == [1, -1, -1]
    ax = figures.draw_multipliers(MULT_OUTSIDE).axes[0]
    assert "outside (1)" in _legend_texts(ax) and "inside (2)" in _legend_texts(ax)
    assert any("> 1" in t.get_text() for t in ax.texts), "the spectral radius is not annotated as > 1"
    assert ax.get_xlim()[1] > 1.5  # the outside multiplier is in view
    ref = figures.fig_multipliers(MULT_OUTSIDE, tmp_path / "figures" / "mult", caption="A control.")
    assert ref.caption.startswith("A control. 1 of 3 multipliers lie outside the unit circle (spectral radius 1.5 > 1)")
    on = multiplier_verdict(np.array([1.0, 0.3]))
    assert "on the unit circle" in on
    with pytest.raises(ValueError, match="shape"):
        figures.draw_multipliers(np.array([]))


def test_stroboscopic_map_converges_for_ex_linear() -> None:
    model = ex_linear()
    orbit = find_cycle(model)
    starts = [model.reduce(np.array([x1, x2]), np.array([v1, v2])) for x1, v1, x2, v2 in EX_LINEAR_INITIALS]
    samples = stroboscopic_samples(model, starts, 6)
    assert samples.shape == (3, 7, 3)
    np.testing.assert_allclose(samples[:, 0], starts, rtol=0, atol=0)
    d = np.max(np.abs(samples - orbit.state0[None, None, :]), axis=2)
    rho = floquet(model, orbit).spectral_radius
    assert np.all(d[:, -1] < 0.01 * d[:, 0])
    assert np.all(d[:, -1] / d[:, -3] < 1.5 * rho**2)  # the decay per period is the spectral radius
    ax_plane, ax_dist = figures.draw_stroboscopic(samples, orbit.state0, n=2, labels=paper_figures.LINEAR_LABELS,
                                                  styles=figures.LINEAR_STYLES, rho=rho).axes
    assert _legend_texts(ax_plane)[:3] == list(paper_figures.LINEAR_LABELS)
    assert "fixed point (the cycle at t = 0)" in _legend_texts(ax_plane)
    assert any(t.startswith(r"$\rho^k$") for t in _legend_texts(ax_dist))
    assert ax_dist.get_yscale() == "log"
    with pytest.raises(ValueError, match="shape"):
        figures.draw_stroboscopic(samples[:, :, :2], orbit.state0, n=2)


def test_every_figure_claim_is_a_registered_claim() -> None:
    known = {st.id for st in paper.statements()}  # the registry's printed statements, one per claim
    assert set(paper_figures.FIGURE_CLAIMS.values()) <= known
    assert paper_figures.FIGURE_CLAIMS["fig:multipliers-linear"] == "th:attractor_viscous"
    assert paper_figures.FIGURE_CLAIMS["fig:stroboscopic-linear"] == "th:Massera_red"
    assert paper_figures.FIGURE_CLAIMS["fig:gait-linear"] == "stmt:ex-linear-competent"


# ------------------------------------------------------------------ the gait animation


def test_gait_frames_fixed_camera_and_frame_rate() -> None:
    t = np.linspace(0.0, 10.0, 2001)
    x = np.vstack([0.2 * t - 0.3 * np.cos(2 * np.pi * t), 0.2 * t + 0.3 * np.cos(2 * np.pi * t)])
    g = animation.gait_frames(t, x, period=1.0)
    assert animation.GIF_FRAMES_PER_PERIOD >= 30 and g.frames_per_period == animation.GIF_FRAMES_PER_PERIOD
    assert g.t.size == animation.GIF_PERIODS * animation.GIF_FRAMES_PER_PERIOD + 1
    assert g.t[0] == pytest.approx(10.0 - animation.GIF_PERIODS, abs=1e-12) and g.t[-1] == pytest.approx(10.0, abs=1e-12)
    # the fixed x-range covers every block (with its width) at every frame
    assert g.xlim[0] < float(np.min(g.x)) - g.width / 2 and g.xlim[1] > float(np.max(g.x)) + g.width / 2
    assert animation.GIF_WIDTH_IN * animation.GIF_DPI >= 800


def test_gait_animation_and_poster(tmp_path: pathlib.Path) -> None:
    t = np.linspace(0.0, 0.5, 101)  # half a period: 16 frames keep the test short
    x = np.vstack([0.2 * t - 0.3 * np.cos(2 * np.pi * t), 0.2 * t + 0.3 * np.cos(2 * np.pi * t)])
    refs = [animation.fig_gait(t, x, tmp_path / d / "figures" / "gait", root=tmp_path / d, label="fig:gait")
            for d in ("a", "b")]
    assert refs[0].animation == "figures/gait.gif" and refs[0].stem == "figures/gait"
    for ext in (".gif", ".png", ".pdf"):
        a, b = ((tmp_path / d / "figures" / f"gait{ext}").read_bytes() for d in ("a", "b"))
        assert a == b, f"gait{ext} differs between two renders"
    with Image.open(tmp_path / "a" / "figures" / "gait.gif") as gif:
        assert gif.size[0] >= 800
        assert gif.n_frames == animation.GIF_FRAMES_PER_PERIOD // 2 + 1
        first = np.asarray(gif.convert("RGB"))
        gif.seek(gif.n_frames - 1)
        last = np.asarray(gif.convert("RGB"))
    # the blocks move (each frame redraws the moving artists over the still background), the still
    # parts stay: the frames differ in a small part of the picture only
    changed = np.any(first != last, axis=2).mean()
    assert 0.001 < changed < 0.3
    poster = animation.draw_gait_poster(t, x).axes[0]
    assert {"$x_{1}(t)$", "$x_{2}(t)$", r"barycentre $\bar x(t)$", "animated"} <= set(_legend_texts(poster))


def test_bad_shapes_are_rejected(tmp_path: pathlib.Path) -> None:
    with pytest.raises(ValueError, match="shape"):
        animation.gait_animation(T, np.zeros((2, 5)), tmp_path / "gait")
    with pytest.raises(ValueError, match="1 to 3 trajectories"):
        figures.fig_linear([(T, Z, XBAR, XDOT)] * 4, tmp_path / "lin")
    with pytest.raises(ValueError, match="trajectory needs"):
        figures.fig_resonance((T, Z), tmp_path / "res")
