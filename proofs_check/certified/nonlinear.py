"""Certified period map of a nonlinear crawler and a Krawczyk proof of a unique periodic orbit.

The reduced system eq:reduced, y' = f(t, y), is integrated together with its variational equation
J' = D_y f(t, y) J by the interval Taylor method: over a step [t0, t0 + h] from a box Y0,

    Y(t0 + h) in sum_{k<=K} Y_k(t0, Y0) h^k + Y_{K+1}([t0, t0+h], B) h^{K+1},

where Y_k are the Taylor coefficients of the solution (computed by series arithmetic, arb_series)
and B is an a-priori enclosure of the solution over the step, found by the Picard test
Y0 + [0, h] f([t0, t0+h], E) subset of E (then E contains the solution, by Schauder's theorem).
The second term is Taylor's theorem with Lagrange remainder, componentwise. This gives enclosures
of the period map Pi(x) (from a point) and of D Pi over a box X (from the box).

Krawczyk's operator for G(x) = Pi(x) - x on a box X with centre c and any matrix C,
K(X) = c - C G(c) + (I - C DG(X)) (X - c), proves a unique zero of G in X, i.e. a unique
T-periodic solution with initial state in X, when K(X) lies in the interior of X.

Paper: th:Massera_red, th:contrazione (the periodic solution whose existence they assert), for
friction laws beyond eq:viscous (the stretch item of issue 7).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import arb, arb_mat, arb_series
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from proofs_check.certified.arbexpr import coefficient_values, compile_ball_multi, eval_constant, working_precision
from proofs_check.certified.linear import spectral_radius_bound
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel
from proofs_check.symbols import T

#: Taylor order of the interval method: high enough that the Lagrange term (over the wide
#: a-priori box) is small, low enough that the wide-box coefficients do not blow up
NL_ORDER = 10
#: steps per period (32 steps of order 10 give Jacobian radii ~5e-6 for a box of radius 1e-7)
NL_STEPS = 32
#: inflation of the Picard candidate box (relative, plus absolute)
PICARD_INFLATE = 0.5
PICARD_ABS = 1e-12
PICARD_ITERATIONS = 30
#: half-width of the Krawczyk box around the numerical periodic state: far above scipy's error
#: (~1e-10 at rtol 1e-12) and small enough that the box-propagated Jacobian stays tight
KRAWCZYK_RADIUS = 1e-7


@dataclass(frozen=True)
class NonlinearSystem:
    """y' = f(t, y) with its Jacobian, compiled for balls and series: the augmented state (y, J)."""

    dim: int
    rhs: tuple                  # compiled f_i((t, y_1..y_d))
    jac: tuple                  # compiled (D_y f)_ij, row major

    @classmethod
    def from_model(cls, model: CrawlerModel) -> "NonlinearSystem":
        state, rhs = model.reduced_system()
        variables = (T, *state)
        d = len(state)
        J = rhs.jacobian(state)
        f = tuple(compile_ball_multi(rhs[i], variables, where=f"f[{i}]") for i in range(d))
        jac = tuple(compile_ball_multi(J[i, j], variables, where=f"Df[{i}][{j}]") for i in range(d) for j in range(d))
        return cls(d, f, jac)

    def augmented(self, t, Y: list) -> list:
        """The right-hand side of (y, J)' = (f(t, y), D_y f(t, y) J), J row major, on balls or series."""
        d = self.dim
        args = (t, *Y[:d])
        out = [fi(args) for fi in self.rhs]
        Df = [g(args) for g in self.jac]
        for i in range(d):
            for j in range(d):
                acc = None
                for m in range(d):
                    term = Df[i * d + m] * Y[d + m * d + j]
                    acc = term if acc is None else acc + term
                out.append(acc)
        return out


def _taylor_coefficients(system: NonlinearSystem, t0: arb, Y0: list, order: int) -> list[list[arb]]:
    """Taylor coefficients Y_0..Y_order of the solution through (t0, Y0), by series arithmetic."""
    coeffs = [list(Y0)]
    for k in range(order):
        length = k + 1
        ts = arb_series([t0, 1], prec=length)
        Ys = [arb_series([coeffs[m][i] for m in range(length)], prec=length) for i in range(len(Y0))]
        F = system.augmented(ts, Ys)
        coeffs.append([coefficient_values(Fi, length)[k] / (k + 1) for Fi in F])
    return coeffs


def _picard_box(system: NonlinearSystem, t_int: arb, h: arb, Y0: list) -> list[arb]:
    """An a-priori enclosure E of the solution over the step: Y0 + [0, h] f(t_int, E) inside E."""
    zero_h = arb(h / 2, (h / 2).upper())
    B = [y + zero_h * fy for y, fy in zip(Y0, system.augmented(t_int, Y0))]
    for _ in range(PICARD_ITERATIONS):
        E = [b + arb(0, (b.rad() * PICARD_INFLATE + abs(b.mid()) * 1e-12 + PICARD_ABS)) for b in B]
        new = [y + zero_h * fy for y, fy in zip(Y0, system.augmented(t_int, E))]
        if all(e.contains(nb) for e, nb in zip(E, new)):
            return new
        B = [b.union(nb) for b, nb in zip(B, new)]
    raise IntegrationError(f"no a-priori enclosure found at t = {float(t_int.mid()):.4g}",
                           fix="use more steps (a shorter step) for the nonlinear certified integrator")


def flow(system: NonlinearSystem, y0: list[arb], period: arb, *, steps: int = NL_STEPS,
         order: int = NL_ORDER) -> tuple[list[arb], arb_mat]:
    """Enclosures of y(T) and of D_y0 y(T) for every initial state in the box ``y0``."""
    d = system.dim
    Y = list(y0) + [arb(1 if i == j else 0) for i in range(d) for j in range(d)]
    h = period / steps
    with working_precision(cap=order + 2):
        for s in range(steps):
            t0 = h * s
            centre = t0 + h / 2
            t_int = arb(centre.mid(), ((h / 2).upper() + centre.rad()).upper())  # contains [t0, t0 + h]
            coeffs = _taylor_coefficients(system, t0, Y, order)
            B = _picard_box(system, t_int, h, Y)
            rem = _taylor_coefficients(system, t_int, B, order + 1)[order + 1]
            newY = []
            for i in range(len(Y)):
                acc = rem[i]
                for k in range(order, -1, -1):
                    acc = acc * h + coeffs[k][i]
                newY.append(acc)
            Y = newY
    J = arb_mat(d, d)
    for i in range(d):
        for j in range(d):
            J[i, j] = Y[d + i * d + j]
    return Y[:d], J


@dataclass(frozen=True)
class KrawczykResult:
    """The box X, its image K(X), and whether K(X) is inside X (a unique periodic orbit in X)."""

    box: tuple[arb, ...]
    image: tuple[arb, ...]
    proved: bool
    monodromy_box: arb_mat         # D Pi(x) for all x in the box
    spectral_radius: arb           # upper end bounds rho(D Pi(x)) on the box (local exponential stability if < 1)


def numerical_periodic_state(model: CrawlerModel) -> np.ndarray:
    """The periodic state by scipy shooting (non-rigorous; only the Krawczyk box's centre)."""
    def residual(y0: np.ndarray) -> np.ndarray:
        sol = solve_ivp(model.reduced_rhs, (0.0, model.T), y0, rtol=1e-12, atol=1e-13, method="DOP853")
        if not sol.success:
            raise IntegrationError(f"shooting failed: {sol.message}")
        return sol.y[:, -1] - y0
    y = np.zeros(2 * model.n - 1)
    for _ in range(50):  # a few periods first: the attractor of th:contrazione pulls the guess in
        sol = solve_ivp(model.reduced_rhs, (0.0, model.T), y, rtol=1e-10, atol=1e-12)
        y = sol.y[:, -1]
    # xtol 1e-10: the centre only needs to be well inside the box of radius KRAWCZYK_RADIUS
    return fsolve(residual, y, xtol=1e-10)


def krawczyk_periodic_orbit(model: CrawlerModel, *, radius: float = KRAWCZYK_RADIUS, steps: int = NL_STEPS,
                            order: int = NL_ORDER, centre: np.ndarray | None = None) -> KrawczykResult:
    """Prove existence and uniqueness of a T-periodic solution with initial state in a small box.

    ``centre`` overrides the numerical periodic state (tests move the box off the orbit).

    Paper: th:Massera_red / th:contrazione for a nonlinear (cubic) friction law.
    """
    system = NonlinearSystem.from_model(model)
    c_float = numerical_periodic_state(model) if centre is None else np.asarray(centre, dtype=float)
    d = system.dim
    with working_precision():
        period = eval_constant(model.period)
        c = [arb(float(x)) for x in c_float]
        X = [arb(float(x), radius) for x in c_float]
        pc, _ = flow(system, c, period, steps=steps, order=order)
        _, DPi = flow(system, X, period, steps=steps, order=order)
        DG = DPi - arb_mat(d, d, [1 if i == j else 0 for i in range(d) for j in range(d)])
        mid = arb_mat(d, d, [DG[i, j].mid() for i in range(d) for j in range(d)])
        Cb = mid.inv()
        C = arb_mat(d, d, [Cb[i, j].mid() for i in range(d) for j in range(d)])
        Gc = arb_mat(d, 1, [pc[i] - c[i] for i in range(d)])
        eye = arb_mat(d, d, [1 if i == j else 0 for i in range(d) for j in range(d)])
        Xc = arb_mat(d, 1, [X[i] - c[i] for i in range(d)])
        K = arb_mat(d, 1, c) - C * Gc + (eye - C * DG) * Xc
        image = tuple(K[i, 0] for i in range(d))
        proved = all(X[i].contains_interior(image[i]) for i in range(d))
        rho, _, _ = spectral_radius_bound(DPi)
    return KrawczykResult(tuple(X), image, proved, DPi, rho)
