"""Sampled solutions for the figures: what a drawing of a model's dynamics needs, computed here.

The per-model report draws a few solutions of eq:2n_system (from the attraction starts of the
prediction, else from the horizon start and two seeded perturbations of it) and the limit cycle in
the shape plane; the paper's figures need the cycle of ex:linear and the contraction functional E
between its solutions. Figures (in ``verify``) receive these arrays and only draw them.

:func:`paper_figure_data` computes everything the paper's figures and their teaching extras show
(ex:resonance's solution, ex:linear's three solutions, E between them, the cycle, its multipliers,
the stroboscopic map, the geometric phase), so that :mod:`verify.paper_figures` only draws.

Paper: fig:linear, th:Massera_red, th:contrazione, eq:defE, lemma:reconst.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check.dynamics import gait
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import trajectory_arrays
from proofs_check.dynamics.periodic import find_cycle, period_map
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import EX_LINEAR_INITIALS, ex_linear
from proofs_check.model import CrawlerModel

#: periods and samples per period of the solutions drawn in a model's figures (the transient of the
#: paper's examples is over after ~6 periods; 100 samples resolve one period of the shape)
FIGURE_PERIODS = 10
FIGURE_SAMPLES_PER_PERIOD = 100
#: shape components drawn at most (long chains would make the shape panel unreadable)
FIGURE_MAX_SHAPE_ROWS = 4
#: samples of one period of the cycle drawn in a phase portrait
CYCLE_SHAPE_SAMPLES = 400


@dataclass(frozen=True)
class SolutionSamples:
    """One solution of eq:2n_system sampled at ``t`` shape (K,): shape ``z`` (n-1, K), velocities ``v``
    (n, K), barycentre position and velocity (K,); ``index`` numbers it among the starts (from 1)."""

    index: int
    t: np.ndarray
    z: np.ndarray
    v: np.ndarray
    barycentre: np.ndarray
    barycentre_velocity: np.ndarray


@dataclass(frozen=True)
class ModelFigureData:
    """The solutions a model's figures draw, and the cycle (z_1*, v_2* - v_1*) over one period or None."""

    solutions: tuple[SolutionSamples, ...]
    cycle_shape: tuple[np.ndarray, np.ndarray] | None


def full_from_reduced(eta: np.ndarray, n: int) -> np.ndarray:
    """(x, v) with x_1 = 0 from (z, v).

    Paper: lemma:reconst.
    """
    z, v = eta[: n - 1], eta[n - 1:]
    return np.concatenate([[0.0], np.cumsum(z), v])


def figure_starts(model: CrawlerModel, pred: Mapping[str, Any]) -> list[np.ndarray]:
    """Initial states (x, v) of the drawn solutions: the first three attraction starts of the
    prediction (its ``to_dict()``), else the horizon start and two seeded perturbations of it."""
    n = model.n
    runs = pred["attraction"]["runs"]
    if runs:
        return [full_from_reduced(np.array(r["start"]), n) for r in runs[:3]]
    eta = np.array(pred["growth"]["start"], dtype=float)
    rng = np.random.default_rng(pred["seed"])
    others = [eta + 0.1 * (1.0 + np.max(np.abs(eta))) * rng.uniform(-1, 1, eta.shape) for _ in range(2)]
    return [full_from_reduced(e, n) for e in [eta, *others]]


def model_figure_data(model: CrawlerModel, pred: Mapping[str, Any]) -> ModelFigureData:
    """FIGURE_PERIODS periods of the solutions from :func:`figure_starts` (a start whose solution
    leaves the integrable range is left out), and the cycle's shape when the prediction found one.

    Paper: fig:linear, th:Massera_red.
    """
    T = model.T
    solutions = []
    for k, y0 in enumerate(figure_starts(model, pred), start=1):
        samples = FIGURE_PERIODS * FIGURE_SAMPLES_PER_PERIOD + 1
        try:
            a = trajectory_arrays(model, tuple(y0), FIGURE_PERIODS * T, samples)
        except IntegrationError:
            continue
        solutions.append(SolutionSamples(k, a["t"], a["z"], a["v"], a["barycentre"], a["barycentre_velocity"]))
    cycle = None
    if solutions and pred["cycle"].get("found"):
        c = pred["cycle"]["state0"]
        ts = np.linspace(0.0, T, FIGURE_SAMPLES_PER_PERIOD + 1)
        tr = simulate(model, np.array(c["z"] + c["v"]), (0.0, T), coords="reduced", t_eval=ts)
        cycle = (tr.z[0], tr.v[1] - tr.v[0])
    return ModelFigureData(tuple(solutions), cycle)


def cycle_shape(model: CrawlerModel, samples: int = CYCLE_SHAPE_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """(z*(t), z*'(t)) of the first link over one period of the limit cycle.

    Paper: th:Massera_red.
    """
    orbit = find_cycle(model)
    ts = np.linspace(0.0, model.T, samples + 1)
    tr = simulate(model, orbit.state0, (0.0, model.T), t_eval=ts)
    return tr.z[0], tr.v[1] - tr.v[0]


def pairwise_energy(model: CrawlerModel, runs: Sequence[Mapping[str, Any]],
                    names: Sequence[str]) -> dict[str, np.ndarray]:
    """E(z, zeta, v, w) = |v - w|_M^2 / 2 + <z - zeta, Ash (z - zeta)> / 2 between each pair of
    ``runs`` (trajectory_arrays dicts on common times), keyed ``"E(name_i, name_j)"``.

    Paper: eq:defE, th:contrazione.
    """
    out = {}
    for i in range(len(runs)):
        for j in range(i + 1, len(runs)):
            dv = runs[i]["v"] - runs[j]["v"]
            dz = np.asarray(runs[i]["z"]) - np.asarray(runs[j]["z"])
            out[f"E({names[i]}, {names[j]})"] = 0.5 * (model.m @ dv**2) + 0.5 * np.sum(dz * model.apply_Ash(dz), axis=0)
    return out


def stroboscopic_samples(model: CrawlerModel, starts: Sequence[np.ndarray], periods: int) -> np.ndarray:
    """eta(kT), k = 0..periods, of the solutions of eq:reduced from the reduced states ``starts``:
    the iterates of the period map, shape (len(starts), periods + 1, 2n - 1).

    Paper: th:Massera_red, eq:reduced.
    """
    out = np.empty((len(starts), periods + 1, 2 * model.n - 1))
    for j, eta in enumerate(starts):
        out[j, 0] = eta
        for k in range(periods):
            out[j, k + 1] = period_map(model, out[j, k])
    return out


@dataclass(frozen=True)
class PaperFigureData:
    """What the paper's figures show, computed: ``resonance`` (ex:resonance's solution, as
    :func:`~proofs_check.dynamics.gait.ex_resonance_figure_data`), ``linear`` (ex:linear's three
    solutions), ``distances`` (E of eq:defE between each pair, by the pair's name), ``cycle`` (one period
    of the cycle's shape and its derivative), ``multipliers`` (shape (2n - 1,), complex) and
    ``spectral_radius`` of the cycle, ``state0`` (the period map's fixed point), ``stroboscopic``
    (:func:`stroboscopic_samples` of the three solutions), ``geometric_phase`` (g* per period), and
    ex:linear's ``period`` and ``masses``."""

    resonance: Mapping[str, Any]
    linear: Sequence[Mapping[str, Any]]
    distances: Mapping[str, np.ndarray]
    cycle: tuple[np.ndarray, np.ndarray]
    multipliers: np.ndarray
    spectral_radius: float
    state0: np.ndarray
    stroboscopic: np.ndarray
    geometric_phase: float
    period: float
    masses: np.ndarray


def paper_figure_data(*, linear_periods: int, resonance_t_end: float, stroboscopic_periods: int,
                      names: Sequence[str]) -> PaperFigureData:
    """The data of the paper's figures (see :class:`PaperFigureData`); ``names`` label ex:linear's three
    solutions in the pairs of ``distances`` (e.g. "orange-violet").

    Paper: fig:resonance, fig:linear, th:contrazione, th:attractor_viscous, th:Massera_red, eq:reconstruction.
    """
    model = ex_linear()  # eqcrawl with ex:linear's data: the corrected eq:example
    lin = gait.ex_linear_figure_data(periods=linear_periods)
    orbit = find_cycle(model)
    fl = floquet(model, orbit)
    # (x1, x1', x2, x2') -> eta = (P x, v) of eq:reduced
    starts = [model.reduce(np.array([x1, x2]), np.array([v1, v2])) for x1, v1, x2, v2 in EX_LINEAR_INITIALS]
    return PaperFigureData(
        resonance=gait.ex_resonance_figure_data(t_end=resonance_t_end), linear=lin,
        distances=pairwise_energy(model, lin, names), cycle=cycle_shape(model),
        multipliers=np.asarray(fl.multipliers), spectral_radius=float(fl.spectral_radius),
        state0=np.asarray(orbit.state0), stroboscopic=stroboscopic_samples(model, starts, stroboscopic_periods),
        geometric_phase=float(gait.gait(model, orbit).geometric_phase), period=model.T, masses=model.m)
