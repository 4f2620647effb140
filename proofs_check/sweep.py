"""Sweeps: the limit gait on a grid of one or two parameters of a model file, serial or in parallel.

Each point of the grid is a model of the file's :class:`~proofs_check.modelfile.ModelFamily`; its
cycle (th:Massera_red) is sought from the previous point's cycle state (a warm start), and reported
with the mean velocity g*/T (eq:reconstruction), the spectral radius of the monodromy
(th:attractor_viscous) and the verdicts on (A1)-(A6).

Determinism: the grid is walked in snake order (neighbours in the walk are neighbours in the
grid) and cut into contiguous blocks of BLOCK_POINTS points, independent of the number of jobs;
each block starts cold (the model's own initial state) and warm-starts within itself. A serial run
walks the same blocks, so ``jobs=1``, ``jobs=N`` and a Dask cluster give the same numbers point for
point.

Paper: th:Massera_red, th:attractor_viscous, eq:reconstruction, hyp:A4, hyp:stiffbody.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from proofs_check.errors import IntegrationError, MasseraCheckError, ModelError
from proofs_check.expressions import parse_constant
from proofs_check.modelfile import ModelFamily
from proofs_check.parallel import completed

#: points per block of the walk: small enough to balance 2-8 workers on a 100-point grid, large
#: enough that most points are warm-started (the first point of each block starts cold)
BLOCK_POINTS = 8
#: most points on one axis, and in a whole grid (each point is a cycle search, ~0.01-1 s)
MAX_AXIS_POINTS = 10_000
MAX_GRID_POINTS = 100_000
#: the hypotheses reported on every point (the plot shades where they hold), varying or not
SHADED = ("hyp:A4", "hyp:stiffbody")

Progress = Callable[[int, int], None]


class SweepError(ModelError):
    """A sweep's grid is malformed (a bad --param)."""

    fix = "write --param NAME=START:STOP:COUNT, e.g. --param A=0:10:11 (COUNT >= 1)"


@dataclass(frozen=True)
class Axis:
    """One swept parameter: ``count`` values from ``start`` to ``stop`` (inclusive, evenly spaced)."""

    name: str
    start: float
    stop: float
    count: int

    def values(self) -> np.ndarray:
        """The grid values, shape (count,)."""
        return np.linspace(self.start, self.stop, self.count)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def parse_axis(text: str, *, with_count: bool = True) -> Axis:
    """``"NAME=START:STOP:COUNT"`` (START and STOP numbers or constant expressions such as ``2*pi``), the
    grid of ``verify sweep --param``; without ``with_count``, ``"NAME=START:STOP"`` with two different
    ends, the interval of ``verify continue --param`` (an Axis of its two ends)."""
    form, fix = (("NAME=START:STOP:COUNT", SweepError.fix) if with_count else
                 ("NAME=START:STOP", "write --param NAME=START:STOP with two different values, e.g. --param w=1:3"))
    name, eq, grid = str(text).partition("=")
    parts = grid.split(":")
    if not eq or not name.strip() or len(parts) != (3 if with_count else 2):
        raise SweepError(f"--param {text!r}: not of the form {form}", fix=fix)
    count = 2
    if with_count:
        try:
            count = int(parts[2])
        except ValueError:
            raise SweepError(f"--param {text!r}: COUNT = {parts[2]!r} is not a whole number") from None
        if not 1 <= count <= MAX_AXIS_POINTS:
            raise SweepError(f"--param {text!r}: COUNT = {count} must be between 1 and {MAX_AXIS_POINTS}")
    ends = [float(parse_constant(p.strip(), where=f"--param {name.strip()} {what}"))
            for p, what in zip(parts[:2], ("START", "STOP"))]
    if not with_count and (not all(np.isfinite(ends)) or ends[0] == ends[1]):
        raise SweepError(f"--param {text!r}: START and STOP must be two different finite values", fix=fix)
    return Axis(name.strip(), ends[0], ends[1], count)


@dataclass(frozen=True)
class SweepPoint:
    """The gait at one grid point (``found`` False: ``reason`` says why, the numbers are None)."""

    parameters: dict[str, float]
    found: bool
    reason: str = ""
    method: str | None = None
    mean_velocity: float | None = None
    geometric_phase: float | None = None
    spectral_radius: float | None = None
    hypotheses: dict[str, str] = dataclasses.field(default_factory=dict)
    theorems: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        out = dataclasses.asdict(self)
        out["theorems"] = list(self.theorems)
        return out


@dataclass(frozen=True)
class Sweep:
    """A sweep's result: the axes, the points in grid order (first axis outermost), and which
    verdicts change along the grid (``varying``) or not (``constant``: id -> status)."""

    model: str
    axes: tuple[Axis, ...]
    points: tuple[SweepPoint, ...]
    varying: tuple[str, ...]
    constant: dict[str, str]
    block_points: int = BLOCK_POINTS

    def to_dict(self) -> dict[str, Any]:
        return {"sweep": {"model": self.model, "parameters": [a.to_dict() for a in self.axes],
                          "points": [p.to_dict() for p in self.points], "varying_hypotheses": list(self.varying),
                          "constant_hypotheses": dict(self.constant), "block_points": self.block_points}}

    def column(self, key: str) -> np.ndarray:
        """One numeric field over the points (NaN where not found), shape (points,)."""
        return np.array([np.nan if getattr(p, key) is None else getattr(p, key) for p in self.points], dtype=float)


def grid(axes: Sequence[Axis]) -> list[dict[str, float]]:
    """The grid points in output order (first axis outermost)."""
    if not 1 <= len(axes) <= 2:
        raise SweepError(f"{len(axes)} parameters given: a sweep takes one or two --param")
    names = [a.name for a in axes]
    if len(set(names)) != len(names):
        raise SweepError(f"--param {names[0]} given twice: each parameter is swept once")
    total = math.prod(a.count for a in axes)
    if total > MAX_GRID_POINTS:
        raise SweepError(f"the grid has {total} points, over the limit of {MAX_GRID_POINTS}")
    if len(axes) == 1:
        return [{axes[0].name: float(x)} for x in axes[0].values()]
    return [{axes[0].name: float(x), axes[1].name: float(y)} for x in axes[0].values() for y in axes[1].values()]


def walk_order(axes: Sequence[Axis]) -> list[int]:
    """Indices of the grid points in snake order: each row of the second axis reverses the last."""
    if len(axes) == 1:
        return list(range(axes[0].count))
    rows, cols = axes[0].count, axes[1].count
    return [r * cols + (c if r % 2 == 0 else cols - 1 - c) for r in range(rows) for c in range(cols)]


def blocks(axes: Sequence[Axis], block_points: int = BLOCK_POINTS) -> list[list[int]]:
    """The walk cut into contiguous blocks (grid indices), independent of the number of jobs."""
    order = walk_order(axes)
    return [order[k:k + block_points] for k in range(0, len(order), block_points)]


# ---------------------------------------------------------------------------------------------------
# one block of points (runs in a worker process or a Dask worker: module-level, picklable arguments)


def run_block(family: ModelFamily, points: Sequence[Mapping[str, float]], tol: float,
              fixed: Mapping[str, float | str] | None = None) -> list[SweepPoint]:
    """The points of one block, in order, each warm-started from the previous point's cycle
    (``fixed``: values of the parameters not swept, as ``--set``)."""
    cache: dict[Any, Any] = {}
    initial: np.ndarray | None = None
    out = []
    for values in points:
        point, state = solve_point(family, values, initial=initial, tol=tol, cache=cache, fixed=fixed)
        out.append(point)
        if state is not None:
            initial = state
    return out


def solve_point(family: ModelFamily, values: Mapping[str, float], *, initial: np.ndarray | None, tol: float,
                cache: dict[Any, Any] | None = None,
                fixed: Mapping[str, float | str] | None = None) -> tuple[SweepPoint, np.ndarray | None]:
    """The gait at one point and its cycle state eta*(0) (the next point's warm start), or None.

    Paper: th:Massera_red, th:attractor_viscous, eq:reconstruction.
    """
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.gait import GAIT_INTEGRATION_MAX_N, gait
    from proofs_check.dynamics.periodic import find_cycle
    from proofs_check.prediction import dynamics_scope

    params = dict(values)
    try:
        model = family.at(**dict(fixed or {}), **params)
    except MasseraCheckError as exc:
        return SweepPoint(params, found=False, reason=exc.one_line()), None
    hyps, theorems = point_hypotheses(model, {} if cache is None else cache)
    head = dict(hypotheses=hyps, theorems=theorems)
    scope = dynamics_scope(model)
    if not scope.cycle:
        return SweepPoint(params, found=False, reason=scope.cycle_reason, **head), None
    if initial is not None and initial.shape != (2 * model.n - 1,):
        initial = None
    try:
        orbit = find_cycle(model, initial=initial, tol=tol)
        rho = floquet(model, orbit).spectral_radius
        if orbit.method == "harmonic" and model.n > GAIT_INTEGRATION_MAX_N:
            g = float(orbit.details["velocity_drift"]) * model.T  # as cycle_summary: x* = c t 1 + p(t)
        else:
            g = gait(model, orbit).geometric_phase
    except IntegrationError as exc:
        return SweepPoint(params, found=False, reason=exc.one_line(), **head), None
    point = SweepPoint(params, found=True, method=orbit.method, mean_velocity=g / model.T, geometric_phase=g,
                       spectral_radius=float(rho), **head)
    return point, np.asarray(orbit.state0, dtype=float)


def point_hypotheses(model: Any, cache: dict[Any, Any]) -> tuple[dict[str, str], tuple[str, ...]]:
    """Status of each hypothesis (id -> holds/fails/undetermined) and the theorems that apply.

    Cheap along a sweep: only hyp:A5 reads the rest lengths, so the full report is computed once per
    (period, masses, stiffness, friction) and hyp:A5 alone again when only the forcing changed.

    Paper: hyp:A1-hyp:A5, hyp:Dfric, eq:viscous, hyp:stiffbody.
    """
    from proofs_check.hypotheses import model as hm

    key = (model.period, model.masses, model.stiffness, tuple(law.expr for law in model.friction))
    report = cache.get(key)
    if report is None:
        report = hm.check_hypotheses(model)
        cache.clear()  # one entry: a sweep moves along; a cache per distinct law set would grow without bound
        cache[key] = report
    else:
        k_int, k_how = hm._stiffness_bracket(model)
        a5 = hm._a5_verdict(model, k_int, k_how)
        report = dataclasses.replace(report, model=model.name,
                                     verdicts=tuple(a5 if v.id == "hyp:A5" else v for v in report.verdicts))
    statuses = {v.id: v.status.value for v in report.verdicts}
    applies = tuple(t["id"] for t in hm.applicable_theorems(model, report) if t["applies"] == "yes")
    return statuses, applies


# ---------------------------------------------------------------------------------------------------
# the whole grid


def run_sweep(family: ModelFamily, axes: Sequence[Axis], *, fixed: Mapping[str, float | str] | None = None,
              tol: float = 1e-10, jobs: int = 1,
              scheduler: Any = None, progress: Progress | None = None,
              block_points: int = BLOCK_POINTS) -> Sweep:
    """The sweep of ``family`` over the grid of ``axes`` (one or two), in ``jobs`` local processes
    or on a Dask cluster (``scheduler``: an address, or a ``distributed.Client``).

    ``fixed``: values of parameters not swept (``--set``). ``progress(done, total)`` is called after
    each block. The result is the same for every choice
    of jobs/scheduler (see the module docstring).
    """
    unknown = [a.name for a in axes if a.name not in family.parameters]
    if unknown:
        known = ", ".join(family.parameters) or "none"
        raise SweepError(f"--param {unknown[0]}: not a parameter of {family.label or 'the model'} "
                         f"(its parameters: {known})", fix="sweep a name of the file's [parameters] table")
    both = sorted(set(fixed or {}) & {a.name for a in axes})
    if both:
        raise SweepError(f"--set {both[0]} and --param {both[0]}: a parameter is either fixed or swept")
    points = grid(axes)
    cut = blocks(axes, block_points)
    total = len(points)
    results: list[SweepPoint | None] = [None] * total
    done = 0
    work = [[points[i] for i in b] for b in cut]
    for idx, block_result in _execute(family, work, tol, dict(fixed or {}), jobs, scheduler):
        for i, r in zip(cut[idx], block_result, strict=True):
            results[i] = r
        done += len(block_result)
        if progress is not None:
            progress(done, total)
    found = tuple(r for r in results if r is not None)
    assert len(found) == total
    final, varying, constant = _split_verdicts(found)
    return Sweep(model=family.label, axes=tuple(axes), points=final, varying=varying, constant=constant,
                 block_points=block_points)


def _execute(family: ModelFamily, work: list[list[dict[str, float]]], tol: float, fixed: dict[str, Any],
             jobs: int, scheduler: Any) -> Iterator[tuple[int, list[SweepPoint]]]:
    """(block index, its points) as blocks complete: serial, a process pool, or a Dask cluster."""
    yield from completed(run_block, [(pts, tol, fixed) for pts in work], jobs=jobs, scheduler=scheduler,
                         shared=(family,))


def _split_verdicts(points: Sequence[SweepPoint]) -> tuple[tuple[SweepPoint, ...], tuple[str, ...], dict[str, str]]:
    """The points keeping only the verdicts that change along the grid (and SHADED), the ids of
    those, and the constant ones (id -> status)."""
    ids = list(dict.fromkeys(k for p in points for k in p.hypotheses))
    varying = tuple(h for h in ids if len({p.hypotheses.get(h) for p in points}) > 1)
    constant = {h: next(p.hypotheses[h] for p in points if h in p.hypotheses) for h in ids if h not in varying}
    keep = set(varying) | set(SHADED)
    kept = tuple(dataclasses.replace(p, hypotheses={h: s for h, s in p.hypotheses.items() if h in keep})
                 for p in points)
    return kept, varying, constant
