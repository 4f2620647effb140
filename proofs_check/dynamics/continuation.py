"""Pseudo-arclength continuation of the limit cycle of eq:reduced in one parameter.

The cycle is the fixed point of the period map, G(eta, lam) = phi_T(lam)(eta; lam) - eta = 0
(periodic.period_map, here integrated by :func:`_flow`); here lam is a parameter of the model (the forcing frequency, its amplitude, a
stiffness, a friction coefficient) and the model at lam is given by a callable ``model_at(lam)``. The
branch X(s) = (eta(s), lam(s)) is followed by arclength s (Keller's pseudo-arclength method):

* predictor: X + ds tau, with tau the unit tangent, the null vector of DG = [Phi(T) - I, dG/dlam];
* corrector: Newton on (G(X), <tau, X - X_pred>) = 0, Phi(T) from the variational equations at the
  iterate, dG/dlam by a forward difference of the period map;
* step control: ds halves when the corrector fails (no convergence in MAX_CORRECTOR iterations, a
  growing correction, or an integration that blows up) and grows by STEP_GROWTH after an easy step.

Along the branch: the Floquet multipliers (checked by Liouville's formula, simulate.liouville_check), the
mean velocity g*/T (the geometric phase g* = int_0^T v_1, eq:reconstruction) and max_t |z(t)|_inf. Events between consecutive points:

* a *fold*: the parameter component of the tangent changes sign (the branch turns back in lam);
* a *crossing* of the unit circle by the multipliers: a real one through +1, a real one through -1
  (period doubling), or a complex pair (torus).

Under hyp:A1-hyp:A5, wherever a bounded solution exists th:Massera_red gives exactly one T-periodic
solution, and it attracts every solution: the branch is a graph over lam (no fold) and no multiplier
leaves the unit disc. A branch whose shape amplitude grows past AMPLITUDE_LIMIT times its start (or
whose corrector fails with a growing amplitude, or whose integration blows up) is reported as
*unbounded*: the numerical signature of ex:resonance, where (A4) fails and no bounded solution exists.

Paper: eq:reduced, th:Massera_red, th:contrazione, hyp:A4, ex:resonance, def:relativeperiodic.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import IMPLICIT_METHODS, integrate, integration_method, liouville_check
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel, apply_P, apply_PT

ModelAt = Callable[[float], CrawlerModel]

#: accuracy of each branch point (max norm of the Newton correction in (eta, lam)); a continuation
#: is a survey, 1e-8 is far below what a plot or a fold location needs
DEFAULT_TOL = 1e-8
#: integration tolerance of the states, relative to the corrector's ``tol``: two orders below it,
#: so that Newton's quadratic phase is not stopped by integration noise (the monodromy columns are
#: integrated to ``tol`` itself: they only steer Newton and locate events); clipped to this range
STATE_RTOL_FACTOR = 1e-2
STATE_RTOL_RANGE = (1e-12, 1e-7)
#: samples of z over a period for max|z| (a plot quantity: relative error ~ (2 pi / 128)^2 / 2 ~ 1e-3)
SHAPE_SAMPLES = 128
#: relative step of the forward difference dG/dlam: ~sqrt of the integration's accuracy, the
#: balance of truncation (O(h)) and integration noise (O(rtol / h))
FD_STEP = 1e-5
#: corrector iterations per step at most: from a tangent predictor Newton needs 2-4
MAX_CORRECTOR = 8
#: a step that converged in at most this many iterations is easy: the next one is STEP_GROWTH longer
EASY_ITERATIONS = 3
STEP_GROWTH = 1.6
#: failed corrector: the step is multiplied by this
STEP_SHRINK = 0.5
#: default steps of a branch at most
MAX_STEPS = 200
#: default first step, smallest step and largest step as fractions of |stop - start|
FIRST_STEP = 0.05
MIN_STEP = 1e-4
MAX_STEP = 0.25
#: the largest step is also allowed to reach this fraction of |X|: near an internal resonance without
#: (A4) the branch runs off in the state direction (amplitude ~ 1/|lam - lam_res|) and a step bounded
#: only in absolute terms would need thousands of steps to show it
RELATIVE_MAX_STEP = 1.0
#: max|z| beyond this multiple of its value at the start (at least 1) makes the branch "unbounded":
#: under (A4) amplitudes stay within energy bounds of the type 2kA/(mu w) (explore.py); a resonance
#: peak of a well damped chain is a few times its off-resonance amplitude (weakly damped laws may
#: need a larger ``amplitude_limit``)
AMPLITUDE_LIMIT = 100.0
#: a corrector that fails at the smallest step after max|z| grew by this factor is "unbounded" too
#: (measured on ex:resonance's law: the corrector stops contracting at |X| ~ 1e4, integration noise)
STALL_GROWTH = 10.0
#: a multiplier with | |mu| - 1 | <= UNIT_TOL counts as on the circle, not across it
UNIT_TOL = 1e-6
#: |Im mu| <= REAL_TOL |mu| counts as real when a crossing is classified
REAL_TOL = 1e-7

Status = Literal["complete", "unbounded", "stalled", "returned", "max_steps"]
EventKind = Literal["fold", "multiplier +1", "multiplier -1", "complex pair"]


@dataclass(frozen=True)
class BranchPoint:
    """One cycle on the branch: parameter, state (z*(0), v*(0)) shape (2n-1,), mean velocity g*/T,
    max_t |z*(t)|_inf, the multipliers (decreasing modulus) and spectral radius, dlam/ds of the
    unit tangent, the corrector's iterations and the arclength step that reached it."""

    parameter: float
    state: np.ndarray
    mean_velocity: float
    max_shape: float
    multipliers: np.ndarray
    spectral_radius: float
    tangent_parameter: float
    iterations: int
    step: float

    @property
    def outside(self) -> int:
        """Multipliers outside the unit circle (beyond UNIT_TOL)."""
        return int(np.sum(np.abs(self.multipliers) > 1.0 + UNIT_TOL))

    def to_dict(self) -> dict[str, Any]:
        return {"parameter": self.parameter, "state": [float(x) for x in self.state],
                "mean_velocity": self.mean_velocity, "max_shape": self.max_shape,
                "spectral_radius": self.spectral_radius,
                "multipliers": [[float(m.real), float(m.imag)] for m in self.multipliers],
                "tangent_parameter": self.tangent_parameter, "iterations": self.iterations, "step": self.step}


@dataclass(frozen=True)
class BranchEvent:
    """A fold or a crossing of the unit circle between points ``index - 1`` and ``index``."""

    kind: EventKind
    index: int
    parameter: float
    detail: str

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "index": self.index, "parameter": self.parameter, "detail": self.detail}


@dataclass(frozen=True)
class Branch:
    """A continued branch of cycles, its events and why it ended.

    ``status``: "complete" (reached ``stop``), "unbounded" (the amplitude ran away: AMPLITUDE_LIMIT,
    a blow-up, or corrector failure with a growing amplitude), "stalled" (the corrector failed at the
    smallest step, amplitude not growing), "returned" (past a fold the branch left the interval
    through ``start``), "max_steps".
    """

    parameter_name: str
    start: float
    stop: float
    points: tuple[BranchPoint, ...]
    events: tuple[BranchEvent, ...]
    status: Status
    reason: str
    model_name: str = ""
    failures: int = 0
    details: dict = field(default_factory=dict)

    @property
    def folds(self) -> tuple[BranchEvent, ...]:
        return tuple(e for e in self.events if e.kind == "fold")

    @property
    def crossings(self) -> tuple[BranchEvent, ...]:
        return tuple(e for e in self.events if e.kind != "fold")

    @property
    def all_inside(self) -> bool:
        """Every multiplier at every point strictly inside the unit circle."""
        return all(p.spectral_radius < 1.0 - UNIT_TOL for p in self.points)

    @property
    def fold_free(self) -> bool:
        return not self.folds

    @property
    def as_predicted(self) -> bool:
        """th:Massera_red's picture: one branch over the whole interval, no fold, every multiplier inside."""
        return self.status == "complete" and self.fold_free and not self.crossings and self.all_inside

    def conclusion(self, a4: bool | None = None) -> str:
        """One paragraph: what was observed, set beside th:Massera_red's prediction.

        ``a4``: whether hyp:A4 holds for the family (True, False, or None when not known).
        """
        name = self.parameter_name
        if self.as_predicted:
            text = ("one fold-free branch, all multipliers inside the unit circle: as th:Massera_red predicts "
                    "under (A1)-(A5)")
            if a4 is False:
                text += " (here (A4) fails, so the theorem does not apply; the branch behaves as if it did)"
            return text
        found = []
        if self.status == "unbounded":
            found.append(f"unbounded: {self.reason}")
        elif self.status != "complete":
            found.append(f"the branch ended before {name} = {self.stop:g} ({self.status}: {self.reason})")
        if self.folds:
            found.append(f"{len(self.folds)} fold(s) at {name} ~ "
                         + ", ".join(f"{e.parameter:.6g}" for e in self.folds))
        if self.crossings:
            found.append("multipliers cross the unit circle: "
                         + "; ".join(f"{e.kind} at {name} ~ {e.parameter:.6g}" for e in self.crossings))
        elif not self.all_inside:
            worst = max(self.points, key=lambda p: p.spectral_radius)
            found.append(f"spectral radius {worst.spectral_radius:.6g} >= 1 at {name} = {worst.parameter:.6g}")
        text = "; ".join(found)
        if a4 is True:
            text += ("; (A4) holds, so th:Massera_red predicts one attracting fold-free branch wherever a bounded "
                     "solution exists: check the numerics (tolerances, steps) before believing this")
        elif a4 is False:
            text += "; (A4) fails, so th:Massera_red does not apply (cf. ex:resonance)"
        return text

    def to_dict(self, a4: bool | None = None) -> dict[str, Any]:
        return {"parameter": self.parameter_name, "start": self.start, "stop": self.stop,
                "model": self.model_name, "status": self.status, "reason": self.reason,
                "fold_free": self.fold_free, "all_inside": self.all_inside, "as_predicted": self.as_predicted,
                "a4": a4, "conclusion": self.conclusion(a4), "failures": self.failures,
                "events": [e.to_dict() for e in self.events], "points": [p.to_dict() for p in self.points]}


class _Family:
    """``model_at`` with a cache: the corrector asks for lam and lam + h again and again."""

    def __init__(self, model_at: ModelAt, size: int = 64) -> None:
        self._fn = model_at
        self._cache: dict[float, CrawlerModel] = {}
        self._size = size

    def __call__(self, lam: float) -> CrawlerModel:
        lam = float(lam)
        model = self._cache.get(lam)
        if model is None:
            if len(self._cache) >= self._size:
                self._cache.pop(next(iter(self._cache)))
            model = self._cache[lam] = self._fn(lam)
        return model


@dataclass
class _Flow:
    """One period of eq:reduced from eta with its variational equations: phi_T(eta), Phi(T),
    int_0^T tr J (Liouville), the geometric phase g = int_0^T v_1 (eq:reconstruction) and the
    shape z at SHAPE_SAMPLES + 1 equispaced times, shape (n-1, SHAPE_SAMPLES + 1)."""

    final: np.ndarray
    monodromy: np.ndarray
    trace_integral: float
    phase: float
    shape: np.ndarray | None


def _state_rtol(tol: float) -> float:
    return float(np.clip(tol * STATE_RTOL_FACTOR, *STATE_RTOL_RANGE))


def _flow(model: CrawlerModel, eta: np.ndarray, *, rtol: float, var_rtol: float, samples: bool = False) -> _Flow:
    """Integrate (eta, Phi, tr J, g) over a period with the model's own rhs and Jacobian.

    Written here (not simulate.integrate_variational) because a continuation meets a new model at
    every corrector iteration, and the simulate helpers decide per model whether the friction is
    viscous with a sympy simplification (~0.5 s for a tanh law, measured), ten times the integration
    itself. The formulas are the model's maps (F, dF, elastic_force, apply_Ash: eq:reduced, eq:linear),
    as in simulate.integrate_variational; pinned to it by tests/test_continuation.py.
    """
    n = model.n
    d = 2 * n - 1
    inv_m = 1.0 / model.m
    out = np.empty(d + d * d + 2)

    def fun(t: float, Y: np.ndarray) -> np.ndarray:
        # J W written out with the model's O(n) maps (model.reduced_jacobian builds a sympy P per
        # call, measured 0.4 ms: most of a period's cost): J = [[0, P], [-M^-1 P^T A_sh, -M^-1 F_v]]
        z, v = Y[: n - 1], Y[n - 1: d]
        W = Y[d: d + d * d].reshape(d, d)
        Fv = model.dF(t, v)
        out[: n - 1] = apply_P(v)
        out[n - 1: d] = -(model.F(t, v) + model.elastic_force(z, t)) * inv_m
        dW = np.empty_like(W)
        dW[: n - 1] = apply_P(W[n - 1:])
        dW[n - 1:] = -(apply_PT(model.apply_Ash(W[: n - 1])) + Fv[:, None] * W[n - 1:]) * inv_m[:, None]
        out[d: d + d * d] = dW.ravel()
        out[-2] = -float(np.sum(Fv * inv_m))
        out[-1] = v[0]
        return out.copy()

    Y0 = np.concatenate([eta, np.eye(d).ravel(), [0.0, 0.0]])
    rt = np.concatenate([np.full(d, rtol), np.full(d * d, var_rtol), [rtol, rtol]])
    method = integration_method(model)
    jac = None
    if method in IMPLICIT_METHODS:
        from scipy import sparse

        def jac(t: float, Y: np.ndarray):
            # diag(J, J (x) I, 0): the second-order term of the variational block is neglected (it only
            # drives the implicit solver's Newton iteration), as in simulate.integrate_variational
            J = model.reduced_jacobian(t, Y[:d])
            return sparse.block_diag([J, sparse.kron(J, sparse.eye(d)), sparse.csr_matrix((2, 2))], format="csc")
    t_eval = np.linspace(0.0, model.T, SHAPE_SAMPLES + 1) if samples else None
    res = integrate(fun, Y0, (0.0, model.T), what=f"period map of {model.name} (continuation)", method=method,
                    rtol=rt, atol=rt, t_eval=t_eval, max_norm_components=d, jac=jac)
    YT = res.y[:, -1]
    return _Flow(YT[:d], YT[d: d + d * d].reshape(d, d), float(YT[-2]), float(YT[-1]),
                 res.y[: n - 1] if samples else None)


def _state_after_period(model: CrawlerModel, eta: np.ndarray, rtol: float) -> np.ndarray:
    """phi_T(eta) alone (the forward difference in lam), with the model's rhs (see :func:`_flow`)."""
    res = integrate(model.reduced_rhs, eta, (0.0, model.T), what=f"period map of {model.name} (continuation)",
                    method=integration_method(model), rtol=rtol, atol=rtol,
                    jac=model.reduced_jacobian if integration_method(model) in IMPLICIT_METHODS else None)
    return res.y[:, -1]


@dataclass
class _Linearisation:
    """G, DG = [Phi - I, dG/dlam] at (eta, lam)."""

    G: np.ndarray
    DG: np.ndarray


def _linearise(family: _Family, eta: np.ndarray, lam: float, tol: float) -> _Linearisation:
    model = family(lam)
    rtol = _state_rtol(tol)
    fl = _flow(model, eta, rtol=rtol, var_rtol=tol)
    h = FD_STEP * (1.0 + abs(lam))
    shifted = _state_after_period(family(lam + h), eta, rtol)
    d = eta.size
    DG = np.empty((d, d + 1))
    DG[:, :d] = fl.monodromy - np.eye(d)
    DG[:, d] = (shifted - fl.final) / h
    return _Linearisation(fl.final - eta, DG)


def _tangent(DG: np.ndarray, previous: np.ndarray | None, direction: float) -> np.ndarray:
    """Unit null vector of DG (shape (d, d+1)), oriented along ``previous`` (or with sign(dlam) = direction)."""
    if previous is None:
        tau = np.linalg.svd(DG)[2][-1]
        return tau * (np.sign(tau[-1]) * direction if tau[-1] != 0 else 1.0)
    # [DG; tau_prev^T] tau = (0, 1): the standard bordered system, regular at folds
    A = np.vstack([DG, previous[None, :]])
    b = np.zeros(A.shape[0])
    b[-1] = 1.0
    tau = np.linalg.solve(A, b)
    return tau / np.linalg.norm(tau)


def _correct(family: _Family, X_pred: np.ndarray, tau: np.ndarray, *, tol: float,
             fixed_parameter: bool = False) -> tuple[np.ndarray, int, _Linearisation]:
    """Newton on (G(X), <tau, X - X_pred>) = 0 (or lam = lam_pred when ``fixed_parameter``).

    Returns the corrected X, the iterations and the linearisation at the last iterate; raises
    IntegrationError when it does not converge.
    """
    X = X_pred.copy()
    d = X.size - 1
    last = np.inf
    for it in range(1, MAX_CORRECTOR + 1):
        lin = _linearise(family, X[:d], float(X[d]), tol)
        row = np.zeros(d + 1)
        if fixed_parameter:
            row[d] = 1.0
            extra = X[d] - X_pred[d]
        else:
            row = tau
            extra = float(tau @ (X - X_pred))
        A = np.vstack([lin.DG, row[None, :]])
        try:
            delta = np.linalg.solve(A, -np.concatenate([lin.G, [extra]]))
        except np.linalg.LinAlgError as exc:
            raise IntegrationError("continuation: the bordered Jacobian is singular") from exc
        size = float(np.max(np.abs(delta)))
        X = X + delta
        if not np.all(np.isfinite(X)):
            raise IntegrationError("continuation: the corrector produced a non-finite state")
        if size <= tol * (1.0 + float(np.max(np.abs(X)))):
            return X, it, lin
        if it >= 3 and size > 0.5 * last:
            raise IntegrationError(f"continuation: the corrector does not contract (|dX| = {size:.3g} after {it} "
                                   "iterations)")
        last = size
    raise IntegrationError(f"continuation: the corrector did not converge in {MAX_CORRECTOR} iterations")


def _point(family: _Family, X: np.ndarray, tangent_parameter: float, iterations: int, step: float,
           tol: float) -> BranchPoint:
    """The branch point at X: multipliers (Liouville-checked monodromy), mean velocity g*/T, max|z|."""
    d = X.size - 1
    lam = float(X[d])
    model = family(lam)
    rtol = _state_rtol(tol)
    fl = _flow(model, X[:d], rtol=rtol, var_rtol=rtol, samples=True)
    liouville_check(fl.monodromy, fl.trace_integral, what=f"monodromy of {model.name} (continuation)",
                    entry_accuracy=rtol)
    mult = np.linalg.eigvals(fl.monodromy)
    mult = mult[np.argsort(-np.abs(mult), kind="stable")]
    max_shape = float(np.max(np.abs(fl.shape))) if fl.shape.size else 0.0
    return BranchPoint(lam, X[:d].copy(), fl.phase / model.T, max_shape, mult, float(np.abs(mult[0])),
                       float(tangent_parameter), iterations, float(step))


def _crossing(before: BranchPoint, after: BranchPoint, index: int) -> BranchEvent | None:
    """The crossing of the unit circle between two points, classified by the multipliers that crossed."""
    if before.outside == after.outside:
        return None
    more = after if after.outside > before.outside else before
    k = abs(after.outside - before.outside)
    mods = np.abs(more.multipliers)
    out = np.flatnonzero(mods > 1.0 + UNIT_TOL)
    crossed = more.multipliers[out[np.argsort(mods[out])][:k]]
    mu = crossed[0]
    if abs(mu.imag) > REAL_TOL * abs(mu):
        kind: EventKind = "complex pair"
    else:
        kind = "multiplier +1" if mu.real > 0 else "multiplier -1"
    way = "leaves" if after.outside > before.outside else "enters"
    lam = _interpolate_unit(before, after)
    detail = (f"{k} multiplier(s) {way} the unit disc (|mu| = {abs(mu):.6g} at the point beyond); "
              f"outside: {before.outside} -> {after.outside}")
    return BranchEvent(kind, index, lam, detail)


def _interpolate_unit(a: BranchPoint, b: BranchPoint) -> float:
    """lam where the spectral radius (linearly interpolated) is 1; the midpoint when it does not cross."""
    ra, rb = a.spectral_radius - 1.0, b.spectral_radius - 1.0
    if ra * rb < 0:
        return a.parameter + (b.parameter - a.parameter) * ra / (ra - rb)
    return 0.5 * (a.parameter + b.parameter)


def _fold_parameter(p0: BranchPoint, p1: BranchPoint, p2: BranchPoint | None) -> float:
    """The turning value of lam: vertex of the parabola lam(s) through the last points (else the extreme)."""
    if p2 is None:
        return max(p0.parameter, p1.parameter, key=lambda x: x * np.sign(p0.tangent_parameter))
    s = np.array([0.0, p1.step, p1.step + p2.step])
    lam = np.array([p0.parameter, p1.parameter, p2.parameter])
    a, b, _ = np.polyfit(s, lam, 2)
    if a == 0:
        return float(p1.parameter)
    s_star = float(np.clip(-b / (2 * a), s[0], s[-1]))
    return float(np.polyval(np.polyfit(s, lam, 2), s_star))


def continue_branch(model_at: ModelAt, start: float, stop: float, *, parameter_name: str = "p",
                    tol: float = DEFAULT_TOL, max_steps: int = MAX_STEPS, first_step: float | None = None,
                    min_step: float | None = None, max_step: float | None = None,
                    initial: np.ndarray | None = None, amplitude_limit: float = AMPLITUDE_LIMIT) -> Branch:
    """Continue the cycle of ``model_at(lam)`` from lam = ``start`` towards ``stop`` by pseudo-arclength.

    The first cycle is found by periodic.find_cycle (from ``initial`` if given), so at ``start`` a
    bounded solution must exist. Steps are arclengths in (eta, lam) (Euclidean); defaults relative
    to |stop - start|: FIRST_STEP, MIN_STEP, MAX_STEP (the latter also up to RELATIVE_MAX_STEP |X|).
    The last step lands on lam = stop exactly (Newton at fixed lam). ``tol`` is the corrector's
    accuracy; the integrations follow it (STATE_RTOL_FACTOR). ``amplitude_limit``: max|z| beyond this
    multiple of its start (at least 1) ends the branch as "unbounded".

    Paper: th:Massera_red (one attracting cycle for each lam under (A1)-(A5)), ex:resonance.
    """
    if not (np.isfinite(start) and np.isfinite(stop)) or start == stop:
        raise ValueError(f"continuation from {start} to {stop}: give two different finite values")
    family = _Family(model_at)
    width = abs(stop - start)
    direction = float(np.sign(stop - start))
    ds = (first_step if first_step is not None else FIRST_STEP) * (width if first_step is None else 1.0)
    ds_min = min_step if min_step is not None else MIN_STEP * width
    ds_max = max_step if max_step is not None else MAX_STEP * width
    model0 = family(start)
    orbit = find_cycle(model0, initial=initial, tol=min(tol, 1e-8))
    X = np.concatenate([orbit.state0, [float(start)]])
    lin = _linearise(family, X[:-1], start, tol)
    tau = _tangent(lin.DG, None, direction)
    points = [_point(family, X, tau[-1], 0, 0.0, tol)]
    events: list[BranchEvent] = []
    status: Status = "max_steps"
    reason = f"{max_steps} steps taken"
    failures = 0
    amp0 = max(1.0, points[0].max_shape)
    force_landing = False
    for _step in range(max_steps):
        lam = float(X[-1])
        # land on stop exactly when the predictor (or the last corrector) would pass it
        landing = direction * tau[-1] > 0 and (force_landing or direction * (lam + ds * tau[-1] - stop) >= 0)
        force_landing = False
        if landing:
            t_land = (stop - lam) / tau[-1]
            X_pred = X + t_land * tau
            X_pred[-1] = stop
        else:
            X_pred = X + ds * tau
        try:
            X_new, its, lin = _correct(family, X_pred, tau, tol=tol, fixed_parameter=landing)
            tau_new = _tangent(lin.DG, tau, direction)
            pt = _point(family, X_new, tau_new[-1], its, float(np.linalg.norm(X_new - X)), tol)
        except IntegrationError as exc:
            failures += 1
            ds *= STEP_SHRINK
            if ds < ds_min:
                growing = len(points) >= 3 and points[-1].max_shape > points[-2].max_shape > points[-3].max_shape
                grown = points[-1].max_shape > STALL_GROWTH * amp0
                if (growing and grown) or "grows without bound" in str(exc) or "unbounded" in str(exc):
                    status = "unbounded"
                    reason = (f"the corrector fails near {parameter_name} = {lam:.6g} with max|z| growing "
                              f"({points[0].max_shape:.4g} -> {points[-1].max_shape:.4g}): {exc}")
                else:
                    status = "stalled"
                    reason = f"the corrector fails near {parameter_name} = {lam:.6g} at the smallest step: {exc}"
                break
            continue
        if not landing and direction * (pt.parameter - stop) > 0 and direction * tau_new[-1] > 0:
            force_landing = True  # the corrector slid past stop along the hyperplane: land from X instead
            continue
        if abs(pt.parameter - lam) > MAX_STEP * width:
            ds *= STEP_SHRINK  # keep the parameter resolved: at most MAX_STEP of the interval per step
            continue
        prev = points[-1]
        points.append(pt)
        if np.sign(tau_new[-1]) != np.sign(tau[-1]) and tau[-1] != 0 and not landing:
            events.append(BranchEvent("fold", len(points) - 1, prev.parameter,
                                      f"dlam/ds changes sign ({tau[-1]:.3g} -> {tau_new[-1]:.3g})"))
        crossing = _crossing(prev, pt, len(points) - 1)
        if crossing is not None:
            events.append(crossing)
        X, tau = X_new, tau_new
        if landing:
            status, reason = "complete", f"reached {parameter_name} = {stop:g}"
            break
        if pt.max_shape > amplitude_limit * amp0:
            status = "unbounded"
            reason = (f"max|z| grew from {points[0].max_shape:.4g} to {pt.max_shape:.4g} (over {amplitude_limit:g} "
                      f"times its start) while {parameter_name} went from {start:g} only to {pt.parameter:.6g}")
            break
        if direction * (pt.parameter - start) < 0:
            status = "returned"
            reason = f"past a fold the branch left the interval through {parameter_name} = {start:g}"
            break
        if its <= EASY_ITERATIONS:
            ds = min(ds * STEP_GROWTH, max(ds_max, RELATIVE_MAX_STEP * float(np.linalg.norm(X))))
    # refine the fold locations now that the points after them are known
    refined = []
    for e in events:
        if e.kind == "fold" and e.index + 1 < len(points):
            e = replace(e, parameter=_fold_parameter(points[e.index - 1], points[e.index], points[e.index + 1]))
        refined.append(e)
    return Branch(parameter_name, float(start), float(stop), tuple(points), tuple(refined), status, reason,
                  model_name=model0.name, failures=failures)
