"""Figures from synthetic arrays: files written, FigureRefs relative to the report, byte-identical
renders (PNG, PDF and GIF), input shapes checked."""

from __future__ import annotations

import pathlib
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp
from PIL import Image

from proofs_check.examples import ex_linear
from verify import figures
from verify.figures import Trajectory

T = np.linspace(0.0, 6.0, 301)
Z = 5 * np.cos(2 * np.pi * T) + 3 * np.exp(-T)
XBAR = 0.1 * T + 0.05 * np.sin(2 * np.pi * T)
XDOT = 0.1 + 0.2 * np.cos(4 * np.pi * T) + np.exp(-T)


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
    ]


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


def test_gait_animation(tmp_path: pathlib.Path) -> None:
    x = np.vstack([XBAR - 1 - Z / 4, XBAR + 1 + Z / 4])
    a = figures.gait_animation(T, x, tmp_path / "a" / "gait", frames=20)  # 20 frames keep the test short
    b = figures.gait_animation(T, x, tmp_path / "b" / "gait", frames=20)
    assert a.suffix == ".gif" and a.read_bytes() == b.read_bytes()
    with Image.open(a) as gif:
        assert gif.n_frames == 20


def test_bad_shapes_are_rejected(tmp_path: pathlib.Path) -> None:
    with pytest.raises(ValueError, match="shape"):
        figures.gait_animation(T, np.zeros((2, 5)), tmp_path / "gait")
    with pytest.raises(ValueError, match="1 to 3 trajectories"):
        figures.fig_linear([(T, Z, XBAR, XDOT)] * 4, tmp_path / "lin")
    with pytest.raises(ValueError, match="trajectory needs"):
        figures.fig_resonance((T, Z), tmp_path / "res")
