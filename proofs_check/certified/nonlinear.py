"""Certified period map of a nonlinear crawler, and a Krawczyk proof of a unique periodic gait.

The reduced system eq:reduced, y' = f(t, y), y = (z, v), is extended by the geometric phase
x_1' = v_1 (eq:reconstruction) and, for boxes of initial states, by the variational equation
J' = D_y f(t, y) J. It is integrated by the interval Taylor method: over a step [t0, t0 + h],

    Y(t0 + h) in sum_{k<=K} Y_k(t0, Y0) h^k + Y_{K+1}([t0, t0+h], B) h^{K+1},

where Y_k are the Taylor coefficients of the solution, computed by automatic differentiation in
series arithmetic (python-flint's ``arb_series``), and B is an a-priori enclosure of the solution
over the step, found by the Picard test Y0 + [0, h] f([t0, t0+h], E) inside E (then E contains the
solution, by Schauder's fixed point theorem). The second term is Taylor's theorem with Lagrange
remainder, componentwise. This encloses the period map Pi(c) at a point and Pi, D Pi over a box X.

The right-hand side may use the analytic functions of the model-file whitelist (polynomials, sin,
cos, exp, atan, tanh, tan, sqrt, log): the method needs f to be C^{K+1} on the real boxes it meets,
and a singularity there (sqrt or log at 0, a pole) gives a non-finite ball and a loud failure.
Non-analytic laws (abs, sign, piecewise) are refused: Taylor's theorem does not apply across a kink.

Krawczyk's operator for G(x) = Pi(x) - x on a box X with centre c and a matrix C,
K(X) = c - C G(c) + (I - C DG(X)) (X - c), proves a unique zero of G in X, i.e. a unique
T-periodic solution with initial state in X, when K(X) lies in the interior of X. The zero then lies
in K(Y) for every box Y in X containing it, which narrows the box without integrating again.
The geometric phase of the gait is g* = x_1(T; c) + D x_1(T; H) (X* - c) by the mean value theorem, H the
hull of c and X* (which holds the segment from c to x*), and rho(D Pi(x*)) is bounded for every matrix of the
enclosure D Pi(H).

Paper: th:Massera_red (the periodic solution it asserts), th:contrazione, eq:reduced,
eq:reconstruction, stmt:nonresonant.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import sympy as sp
from flint import arb, arb_mat, arb_series
from scipy.integrate import solve_ivp

from proofs_check.certified.arbexpr import (
    ball_dict,
    coefficient_values,
    compile_ball_multi,
    eval_constant,
    working_precision,
)
from proofs_check.certified.linear import max_radius, spectral_radius_bound
from proofs_check.errors import ExpressionError, IntegrationError
from proofs_check.model import CrawlerModel
from proofs_check.symbols import T

#: Taylor order of the box flow (state and variational equation): the wide a-priori box makes
#: high-order coefficients of the remainder grow, so a moderate order with more steps is tighter
NL_ORDER = 10
#: Taylor order of the point flow Pi(c), which decides the radius of the state: a point's
#: coefficients stay tight, so a higher order pays
POINT_ORDER = 16
#: step size targets h * L, L = max over the numerical orbit of ||D_y f||_inf: the Picard test needs
#: h L well below 1; the box flow's Jacobian widths shrink with h, the point flow is tight anyway
STEP_LIPSCHITZ_BOX = 0.1
STEP_LIPSCHITZ_POINT = 0.25
#: the point flow's steps are doubled (at most POINT_DOUBLINGS times) until its radius is <= POINT_TARGET
POINT_TARGET = 1e-13
POINT_DOUBLINGS = 4
#: fewest steps per period
MIN_STEPS = 8
#: most Taylor steps a period the certified flow may take (its work estimate, before it starts): the
#: shipped models need 40-415 (the estimate at rest), so the budget leaves them a factor ~50
MAX_CERTIFIED_STEPS = 20_000
#: inflation of the Picard candidate box (relative, plus absolute)
PICARD_INFLATE = 0.5
PICARD_ABS = 1e-12
PICARD_ITERATIONS = 30
#: half-width of the Krawczyk box around the refined periodic state: far above the refined centre's
#: error (~1e-14) and small because the box flow wraps: without a Lohner frame the box grows by
#: ||exp(T |A|)|| (~1e7 for the non-resonant example), so 1e-10 leaves D Pi(X) radii ~1e-3
KRAWCZYK_RADIUS = 1e-10
#: forward periods before Newton (stopped once a period moves the state by < PRE_TOL), Newton steps
PRE_PERIODS = 50
PRE_TOL = 1e-3
NEWTON_ITERATIONS = 8
#: quasi-Newton steps refining the scipy centre on the certified point flow (each one point flow)
REFINE = 2
#: narrowing iterations X <- K(X) cap X after the proof (each is one matrix product, no integration)
NARROWING = 6
#: sympy nodes that make a law non-analytic (a kink or a jump): the Taylor method is refused
NON_ANALYTIC = (sp.Abs, sp.sign, sp.Piecewise, sp.Heaviside, sp.Max, sp.Min, sp.floor, sp.ceiling)


def non_analytic_reason(model: CrawlerModel) -> str | None:
    """Why the Taylor method cannot be applied to ``model`` (a non-analytic law), or None."""
    items = [(f"F_{i + 1}", law.expr) for i, law in enumerate(model.friction)]
    items += [(f"L_{i + 1}", L) for i, L in enumerate(model.rest_lengths or ())]
    for name, expr in items:
        bad = sorted({type(node).__name__ for node in sp.preorder_traversal(expr) if isinstance(node, NON_ANALYTIC)})
        if bad:
            return (f"{name} = {expr} uses {', '.join(bad)}: not analytic, so the Taylor enclosure of the flow "
                    "(Lagrange remainder) does not apply across its kink")
    return None


@dataclass(frozen=True)
class ReducedSystem:
    """eq:reduced extended by x_1' = v_1, compiled for balls and series, with the sparse D_y f.

    ``rhs`` holds d + 1 functions of (t, y_1..y_d), the last one v_1; ``jac`` the nonzero entries
    (i, j, function) of the (d + 1) x d Jacobian.
    """

    dim: int
    rhs: tuple
    jac: tuple

    @classmethod
    def from_model(cls, model: CrawlerModel) -> ReducedSystem:
        reason = non_analytic_reason(model)
        if reason:
            raise ExpressionError(reason, fix="the certified nonlinear integrator needs analytic laws (no abs, sign)")
        state, rhs = model.reduced_system()
        d = len(state)
        ext = rhs.col_join(sp.Matrix([state[model.n - 1]]))   # x_1' = v_1
        variables = (T, *state)
        f = tuple(compile_ball_multi(ext[i], variables, where=f"f[{i}]", real_analytic=True) for i in range(d + 1))
        J = ext.jacobian(state)
        jac = tuple((i, j, compile_ball_multi(J[i, j], variables, where=f"Df[{i}][{j}]", real_analytic=True))
                    for i in range(d + 1) for j in range(d) if J[i, j] != 0)
        return cls(d, f, jac)

    def field(self, t, Y: list, variational: bool) -> list:
        """The right-hand side of (y, x_1) or (y, x_1, J) on balls or series; J is (d + 1) x d, row major."""
        d = self.dim
        args = (t, *Y[:d])
        out = [fi(args) for fi in self.rhs]
        if not variational:
            return out
        rows: list[list] = [[None] * d for _ in range(d + 1)]
        for i, m, g in self.jac:
            dfim = g(args)
            for j in range(d):
                term = dfim * Y[d + 1 + m * d + j]
                rows[i][j] = term if rows[i][j] is None else rows[i][j] + term
        zero = arb(0)
        out.extend(zero if x is None else x for row in rows for x in row)
        return out


def _taylor_coefficients(system: ReducedSystem, t0: arb, Y0: list, order: int, variational: bool) -> list[list]:
    """Taylor coefficients Y_0..Y_order of the solution through (t0, Y0), by series arithmetic."""
    coeffs = [list(Y0)]
    for k in range(order):
        length = k + 1
        ts = arb_series([t0, 1], prec=length)
        Ys = [arb_series([coeffs[m][i] for m in range(length)], prec=length) for i in range(len(Y0))]
        F = system.field(ts, Ys, variational)
        coeffs.append([coefficient_values(Fi, length)[k] / (k + 1) for Fi in F])
    return coeffs


def _picard_box(system: ReducedSystem, t_int: arb, h: arb, Y0: list, variational: bool) -> list[arb]:
    """An a-priori enclosure E of the solution over the step: Y0 + [0, h] f(t_int, E) inside E."""
    zero_h = arb(h / 2, (h / 2).upper())
    B = [y + zero_h * fy for y, fy in zip(Y0, system.field(t_int, Y0, variational))]
    for _ in range(PICARD_ITERATIONS):
        E = [b + arb(0, (b.rad() * PICARD_INFLATE + abs(b.mid()) * 1e-12 + PICARD_ABS)) for b in B]
        new = [y + zero_h * fy for y, fy in zip(Y0, system.field(t_int, E, variational))]
        if all(e.is_finite() and e.contains(nb) for e, nb in zip(E, new)):
            return new
        B = [b.union(nb) for b, nb in zip(B, new)]
    raise IntegrationError(f"no a-priori enclosure found at t = {float(t_int.mid()):.4g}",
                           fix="use more steps (a shorter step) for the nonlinear certified integrator")


def flow(system: ReducedSystem, y0: list[arb], period: arb, *, steps: int, order: int,
         variational: bool) -> tuple[list[arb], arb_mat | None]:
    """Enclosures of (y(T), x_1(T)) from x_1(0) = 0 and, if ``variational``, of D_y0 (y, x_1)(T), (d+1) x d,
    for every initial state in the box ``y0``."""
    d = system.dim
    Y = list(y0) + [arb(0)]
    if variational:
        Y += [arb(1 if i == j else 0) for i in range(d + 1) for j in range(d)]
    h = period / steps
    with working_precision(cap=order + 2):
        for s in range(steps):
            t0 = h * s
            centre = t0 + h / 2
            t_int = arb(centre.mid(), ((h / 2).upper() + centre.rad()).upper())  # contains [t0, t0 + h]
            coeffs = _taylor_coefficients(system, t0, Y, order, variational)
            B = _picard_box(system, t_int, h, Y, variational)
            rem = _taylor_coefficients(system, t_int, B, order + 1, variational)[order + 1]
            newY = []
            for i in range(len(Y)):
                acc = rem[i]
                for k in range(order, -1, -1):
                    acc = acc * h + coeffs[k][i]
                newY.append(acc)
            if not all(y.is_finite() for y in newY):
                raise IntegrationError(f"the enclosure is not finite at t = {float((t0 + h).mid()):.4g}",
                                       fix="use more steps, or check that the laws are smooth on the orbit")
            Y = newY
    if not variational:
        return Y, None
    J = arb_mat(d + 1, d)
    for i in range(d + 1):
        for j in range(d):
            J[i, j] = Y[d + 1 + i * d + j]
    return Y[: d + 1], J


def orbit_lipschitz(model: CrawlerModel, y0: np.ndarray, samples: int = 64) -> float:
    """max ||D_y f(t, y(t))||_inf over ``samples`` times of the numerical orbit from y0 (step-size choice only)."""
    ts = np.linspace(0.0, model.T, samples)
    sol = solve_ivp(model.reduced_rhs, (0.0, model.T), y0, t_eval=ts, rtol=1e-8, atol=1e-10)
    ys = sol.y.T if sol.success else np.repeat(y0[None, :], samples, axis=0)
    return max(float(np.abs(model.reduced_jacobian(t, y)).sum(axis=1).max()) for t, y in zip(ts, ys))


def _steps(period: float, lipschitz: float, target: float) -> int:
    return max(MIN_STEPS, math.ceil(period * lipschitz / target))


def _within_work_budget(model: CrawlerModel, dim: int, steps: int | None) -> None:
    """Refuse, before any integration, a model whose certified flow would need more than MAX_CERTIFIED_STEPS
    Taylor steps a period: estimated from ||D_y f||_inf at the rest state at 8 times (the linear part's
    time scales, sqrt(k/m) and mu/m, which a stiff model makes huge). Raises IntegrationError with the
    estimate (certify then proves nothing and says why)."""
    if steps is None:
        rest = np.zeros(dim)
        lip = max(float(np.abs(model.reduced_jacobian(float(t), rest)).sum(axis=1).max())
                  for t in np.linspace(0.0, float(model.T), 8))
        steps = _steps(model.T, lip, STEP_LIPSCHITZ_BOX) if math.isfinite(lip) else MAX_CERTIFIED_STEPS + 1
    if steps > MAX_CERTIFIED_STEPS:
        raise IntegrationError(f"the certified flow of {model.name} would need about {steps:.3g} Taylor steps a period "
                               f"(||Df|| at rest times T over {STEP_LIPSCHITZ_BOX}), over the budget of "
                               f"{MAX_CERTIFIED_STEPS}: the model's time scales (sqrt(k/m), mu/m) are too far from "
                               "its period", fix="certify a model whose period is within a few thousand of its "
                               "fastest time scale (masses, stiffness and friction against the period)")


@dataclass(frozen=True)
class KrawczykResult:
    """The box X, its image K(X), whether K(X) is inside X (a unique periodic orbit in X), and the gait.

    ``state`` is the narrowed enclosure X* of the periodic state (the box X when nothing was proved);
    ``monodromy_box`` encloses D Pi(x) for all x in X; the upper end of ``spectral_radius`` bounds
    rho(D Pi(x)) on X (local exponential stability of the orbit if < 1).
    """

    model: str
    box: tuple[arb, ...]
    image: tuple[arb, ...]
    proved: bool
    state: tuple[arb, ...]
    geometric_phase: arb
    mean_velocity: arb
    monodromy_box: arb_mat
    spectral_radius: arb
    spectral_method: str
    n: int
    steps: int
    order: int
    point_steps: int
    point_order: int
    seconds: float = 0.0
    reason: str = ""

    @property
    def stable(self) -> bool:
        return bool(self.proved and self.spectral_radius < 1)

    def proved_text(self) -> str:
        """What was proved, in words."""
        if not self.proved:
            return f"nothing: {self.reason}"
        rho = float(self.spectral_radius.upper())
        r = float(self.box[0].rad())
        text = (f"a unique T-periodic solution of eq:reduced with initial state in the box of radius {r:.1g} about the "
                f"numerical periodic state (Krawczyk: K(X) inside the interior of X); its state lies in state0 "
                f"(radius <= {max_radius(self.state):.1g}), its geometric phase in geometric_phase; ")
        if rho < 1:
            return text + f"spectral radius of the monodromy <= {rho:.6g} < 1: the orbit is locally exponentially stable"
        return text + f"spectral radius of the monodromy <= {rho:.6g}: local stability not proved"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready, the keys of CertifiedGait.to_dict where they apply; every ball as {"mid", "rad"}."""
        n = self.n
        d = 2 * n - 1
        return {
            "model": self.model,
            "method": "Krawczyk operator on the period map; interval Taylor flow with variational equation (Arb)",
            "proved": self.proved_text(),
            "status": "proved" if self.proved else "undetermined",
            "state0": {"z": [ball_dict(b) for b in self.state[: n - 1]], "v": [ball_dict(b) for b in self.state[n - 1:]]},
            "box": [ball_dict(b) for b in self.box],
            "krawczyk_image": [ball_dict(b) for b in self.image],
            "geometric_phase": ball_dict(self.geometric_phase),
            "mean_velocity": ball_dict(self.mean_velocity),
            "spectral_radius": ball_dict(self.spectral_radius),
            "spectral_method": self.spectral_method,
            "monodromy": [[ball_dict(self.monodromy_box[i, j]) for j in range(d)] for i in range(d)],
            "steps": self.steps, "order": self.order, "point_steps": self.point_steps, "point_order": self.point_order,
            "seconds": self.seconds,
        }


def numerical_periodic_state(model: CrawlerModel) -> np.ndarray:
    """The periodic state by scipy shooting (non-rigorous; only the Krawczyk box's centre).

    Forward periods first (the attractor of th:contrazione pulls the guess in), stopped early once a
    period moves the state by less than PRE_TOL, then Newton on Pi(y) - y with the variational equation.
    """
    y = np.zeros(2 * model.n - 1)
    for _ in range(PRE_PERIODS):
        sol = solve_ivp(model.reduced_rhs, (0.0, model.T), y, rtol=1e-10, atol=1e-12)
        if not sol.success:
            raise IntegrationError(f"forward run failed: {sol.message}")
        moved, y = float(np.max(np.abs(sol.y[:, -1] - y))), sol.y[:, -1]
        if moved < PRE_TOL:
            break
    d = len(y)
    for _ in range(NEWTON_ITERATIONS):
        end, phi = _variational(model, y)
        step = np.linalg.solve(phi - np.eye(d), end - y)
        y = y - step
        if float(np.max(np.abs(step))) < 1e-13 * (1 + float(np.max(np.abs(y)))):
            break
    return y


def _variational(model: CrawlerModel, y0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = len(y0)

    def rhs(t: float, w: np.ndarray) -> np.ndarray:
        y, Phi = w[:d], w[d:].reshape(d, d)
        return np.concatenate([model.reduced_rhs(t, y), (model.reduced_jacobian(t, y) @ Phi).ravel()])
    sol = solve_ivp(rhs, (0.0, model.T), np.concatenate([y0, np.eye(d).ravel()]), rtol=1e-12, atol=1e-13,
                    method="DOP853")
    if not sol.success:
        raise IntegrationError(f"variational equation failed: {sol.message}")
    return sol.y[:d, -1], sol.y[d:, -1].reshape(d, d)


def numerical_monodromy(model: CrawlerModel, y0: np.ndarray) -> np.ndarray:
    """D Pi(y0) by scipy (variational equation; non-rigorous: only the Newton matrix C), shape (d, d)."""
    return _variational(model, y0)[1]


def _eye(rows: int, cols: int) -> arb_mat:
    return arb_mat(rows, cols, [1 if i == j else 0 for i in range(rows) for j in range(cols)])


def _mid_matrix(a: arb_mat) -> arb_mat:
    return arb_mat(a.nrows(), a.ncols(), [a[i, j].mid() for i in range(a.nrows()) for j in range(a.ncols())])


def mean_value_box(state: list[arb], centre: list[arb]) -> list[arb]:
    """The componentwise hull of the box ``state`` (the narrowed enclosure of x*) and the point ``centre`` c:
    a box holding the whole segment [c, x*], where the mean value theorem puts its intermediate point. The
    narrowed box alone need not hold c (when c is not the periodic state to the box's width).

    Paper: eq:reconstruction (g* by the mean value theorem).
    """
    return [s.union(ci) for s, ci in zip(state, centre)]


def krawczyk_periodic_orbit(model: CrawlerModel, *, radius: float | None = None, steps: int | None = None,
                            order: int = NL_ORDER, point_steps: int | None = None, point_order: int = POINT_ORDER,
                            centre: np.ndarray | None = None) -> KrawczykResult:
    """Prove existence and uniqueness of a T-periodic solution with initial state in a small box.

    The box is X = c +- radius: c is the numerical periodic state refined by quasi-Newton steps on
    the certified point flow's midpoints, or ``centre`` as given (tests move the box off the orbit;
    no refinement then); ``radius`` defaults to KRAWCZYK_RADIUS. ``steps`` and ``point_steps``
    default to NL_STEPS and POINT_STEPS per unit of time.

    Raises ExpressionError for a non-analytic law (see :func:`non_analytic_reason`), IntegrationError
    when no a-priori enclosure is found.

    Paper: th:Massera_red / th:contrazione (the periodic solution), eq:reconstruction (g*).
    """
    start = time.perf_counter()
    system = ReducedSystem.from_model(model)
    d = system.dim
    _within_work_budget(model, d, steps)
    radius = KRAWCZYK_RADIUS if radius is None else radius
    given = centre is not None
    c_float = np.asarray(centre, dtype=float) if given else numerical_periodic_state(model)
    lip = orbit_lipschitz(model, c_float)
    steps = steps or _steps(model.T, lip, STEP_LIPSCHITZ_BOX)
    _within_work_budget(model, d, steps)  # along the orbit the field may be steeper than at rest
    point_steps = point_steps or _steps(model.T, lip, STEP_LIPSCHITZ_POINT)
    with working_precision():
        period = eval_constant(model.period)

        def point(cf: np.ndarray) -> tuple[list[arb], list[arb]]:
            cb = [arb(float(x)) for x in cf]
            return cb, flow(system, cb, period, steps=point_steps, order=point_order, variational=False)[0]

        c, pc = point(c_float)
        for _ in range(POINT_DOUBLINGS):
            # h L bounds the real growth, not the complex singularities (tanh, atan) that slow the series
            if max_radius(pc) <= POINT_TARGET:
                break
            point_steps *= 2
            c, pc = point(c_float)
        if not given:
            # quasi-Newton on the certified midpoints: the scipy centre (~1e-11) to the point flow's accuracy
            Cf = np.linalg.inv(numerical_monodromy(model, c_float) - np.eye(d))
            for _ in range(REFINE):
                resid = np.array([float(pc[i].mid()) - c_float[i] for i in range(d)])
                c_float = c_float - Cf @ resid
                c, pc = point(c_float)
        X = [arb(float(x), radius) for x in c_float]
        _, Jx = flow(system, X, period, steps=steps, order=order, variational=True)
        DPi = arb_mat(d, d, [Jx[i, j] for i in range(d) for j in range(d)])
        DG = DPi - _eye(d, d)
        C = _mid_matrix(_mid_matrix(DG).inv())
        base = arb_mat(d, 1, c) - C * arb_mat(d, 1, [pc[i] - c[i] for i in range(d)])
        M = _eye(d, d) - C * DG

        def krawczyk(box: list[arb]) -> list[arb]:
            K = base + M * arb_mat(d, 1, [box[i] - c[i] for i in range(d)])
            return [K[i, 0] for i in range(d)]

        image = krawczyk(X)
        proved = all(X[i].contains_interior(image[i]) for i in range(d))
        state, Jstate = list(X), Jx
        if proved:
            state = [x.intersection(k) for x, k in zip(X, image)]
            for _ in range(NARROWING):
                state = [s.intersection(k) for s, k in zip(state, krawczyk(state))]
            # the derivatives on the hull of the narrowed box and the centre: it holds x* (so D Pi(x*), far
            # tighter than D Pi(X)) and the segment from c to x* (the mean value step of g* below); it lies
            # in X (a ball around c), so the enclosure on X may cut it
            _, Jstate = flow(system, mean_value_box(state, c), period, steps=steps, order=order, variational=True)
            for i in range(d + 1):
                for j in range(d):
                    Jstate[i, j] = Jstate[i, j].intersection(Jx[i, j])
        # g* = x_1(T; c) + D x_1(T; xi) (x* - c) with xi on the segment [c, x*], inside the box of Jstate
        g = pc[d]
        for j in range(d):
            g += Jstate[d, j] * (state[j] - c[j])
        mono = arb_mat(d, d, [Jstate[i, j] for i in range(d) for j in range(d)])
        rho, method, _ = spectral_radius_bound(mono)
        reason = "" if proved else (
            "K(X) is not inside X: the box contains no periodic state, or the enclosures are too wide to show one "
            f"(largest radius of K(X): {max_radius(image):.2g}, box radius {radius:.2g})")
        result = KrawczykResult(model.name, tuple(X), tuple(image), proved, tuple(state), g, g / period, mono, rho,
                                method, model.n, steps, order, point_steps, point_order, reason=reason)
    return replace(result, seconds=time.perf_counter() - start)


__all__ = ["KRAWCZYK_RADIUS", "KrawczykResult", "ReducedSystem", "flow", "krawczyk_periodic_orbit", "mean_value_box",
           "non_analytic_reason", "numerical_monodromy", "numerical_periodic_state"]
