"""Certified monodromy, multipliers and gait of a crawler with viscous friction (Section 6).

With F(t, v) = V(t) v (eq:viscous) the reduced system eq:reduced is linear, eq:linear:
eta' = A~(t) eta + B~(t), eta = (z, v), A~ = [[0, P], [-M^-1 P^T A_sh, -M^-1 V(t)]],
B~ = (0, M^-1 l(t)). Appending x_1' = v_1 (the geometric phase, eq:reconstruction) and a constant
state c' = 0 standing for the forcing turns it into one homogeneous system of size 2n + 1,

    d/dt (eta, x_1, c) = [[A~, 0, B~], [e_1^T, 0, 0], [0, 0, 0]] (eta, x_1, c),

whose fundamental matrix over a period is block triangular [[Phi, 0, p], [w^T, 1, q], [0, 0, 1]]:
Phi = Phi(T) is the monodromy of eq:linear_homogeneous, p the state at T from eta(0) = 0, w^T and q
the geometric phase as a linear function of eta(0). The periodic state solves (I - Phi) eta0 = p,
and the geometric phase of the gait is g* = w^T eta0 + q, its mean velocity g*/T.

Liouville's formula gives the check det Phi(T) = exp(int_0^T tr A~) = exp(-int_0^T sum mu_i/m_i),
the integral computed independently by Arb's rigorous quadrature (acb.integral).

Paper: th:attractor_viscous, eq:viscous, eq:linear, eq:linear_homogeneous, ex:linear.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import sympy as sp
from flint import acb, acb_mat, arb, arb_mat

from proofs_check.certified.arbexpr import ball_dict, compile_ball, eval_constant, working_precision
from proofs_check.certified.taylor import LinearSystem, StepReport, fundamental_matrix
from proofs_check.errors import IntegrationError, ModelError
from proofs_check.model import CrawlerModel, projection_matrix
from proofs_check.symbols import T

#: Taylor order per step: with the step below the tail bound per step is ~1e-20 for ex:linear
TAYLOR_ORDER = 30
#: fewest steps per period; more are taken when the coefficients are large (see _steps_for)
MIN_STEPS = 16
#: target on h * sup||A~||: keeps rho = h/r and alpha = a r of the Cauchy majorant small
STEP_NORM = 0.5
#: largest number of steps before giving up (the model is then too stiff for this integrator)
MAX_STEPS = 4096
#: powers tried by the norm bound rho(Phi) <= ||Phi^k||^(1/k) when the eigenvalues cannot be isolated
NORM_POWERS = (1, 2, 4, 8, 16, 32, 64)
#: largest chain certified (the integrator is dense, O(n^3) per matrix product)
MAX_CERTIFIED_N = 12


@dataclass(frozen=True)
class CertifiedGait:
    """Ball enclosures of the periodic gait of a viscous crawler and of its monodromy.

    All ``arb`` values are enclosures: the exact value lies in the ball. ``spectral_radius`` is a
    ball whose upper end is a certified upper bound of max |multiplier|; ``multipliers`` are complex
    balls, each containing one eigenvalue of Phi(T) (empty when they could not be isolated and the
    norm bound was used instead).
    """

    model: str
    z0: tuple[arb, ...]
    v0: tuple[arb, ...]
    geometric_phase: arb
    mean_velocity: arb
    spectral_radius: arb
    spectral_method: str
    spectral_radius_norm: arb      # the independent bound min_k ||Phi^k||^(1/k) (upper end)
    multipliers: tuple[acb, ...]
    monodromy: tuple[tuple[arb, ...], ...]
    det_monodromy: arb
    liouville_det: arb
    steps: int
    order: int
    max_tail: float
    seconds: float

    @property
    def liouville_consistent(self) -> bool:
        """True when the enclosure of det Phi(T) overlaps the exact Liouville value's ball."""
        return bool(self.det_monodromy.overlaps(self.liouville_det))

    @property
    def contracting(self) -> bool:
        """True when the certified bound on the spectral radius is < 1 (th:attractor_viscous)."""
        return bool(self.spectral_radius < 1 or self.spectral_radius_norm < 1)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: every ball as {"mid", "rad"} (the float interval still contains the ball)."""
        return {
            "model": self.model,
            "state0": {"z": [ball_dict(b) for b in self.z0], "v": [ball_dict(b) for b in self.v0]},
            "geometric_phase": ball_dict(self.geometric_phase),
            "mean_velocity": ball_dict(self.mean_velocity),
            "spectral_radius": ball_dict(self.spectral_radius),
            "spectral_method": self.spectral_method,
            "spectral_radius_norm_bound": ball_dict(self.spectral_radius_norm),
            "multipliers": [{"re": ball_dict(m.real), "im": ball_dict(m.imag)} for m in self.multipliers],
            "monodromy": [[ball_dict(b) for b in row] for row in self.monodromy],
            "det_monodromy": ball_dict(self.det_monodromy),
            "liouville_det": ball_dict(self.liouville_det),
            "liouville_consistent": self.liouville_consistent,
            "steps": self.steps,
            "order": self.order,
            "max_tail": self.max_tail,
            "seconds": self.seconds,
        }


def viscous_coefficients(model: CrawlerModel) -> tuple[sp.Expr, ...]:
    """mu_1(t), ..., mu_n(t) of eq:viscous, or ModelError for a non-viscous law."""
    out = []
    from proofs_check.dynamics.simulate import law_is_viscous

    for i, law in enumerate(model.friction):
        if not law_is_viscous(law):
            raise ModelError(f"friction[{i}] = {law.expr} of model {model.name}: certify handles viscous friction "
                             "(eq:viscous) only, F_i(t, v) = mu_i(t) v",
                             fix="use the numeric Floquet checks for nonlinear friction laws")
        out.append(law.viscous_coefficient())
    return tuple(out)


def augmented_matrix(model: CrawlerModel, mus: tuple[sp.Expr, ...] | None = None) -> sp.ImmutableMatrix:
    """The (2n+1) x (2n+1) matrix of the augmented homogeneous system (module docstring), in t.

    Rows/columns: z_1..z_{n-1}, v_1..v_n, x_1, c. ``mus`` overrides the friction coefficients (tests
    build deliberately wrong models this way).
    """
    n = model.n
    if n > MAX_CERTIFIED_N:
        raise ModelError(f"n = {n}: certified monodromies are computed for n <= {MAX_CERTIFIED_N}",
                         fix="use the numeric Floquet checks for long chains")
    mus = viscous_coefficients(model) if mus is None else tuple(sp.sympify(m) for m in mus)
    P = projection_matrix(n)
    Ash = model.stiffness_matrix()
    Minv = sp.diag(*[1 / m for m in model.masses])
    ell = model.load()
    d = 2 * n + 1
    A = sp.zeros(d, d)
    A[: n - 1, n - 1: 2 * n - 1] = P
    A[n - 1: 2 * n - 1, : n - 1] = -Minv * P.T * Ash
    A[n - 1: 2 * n - 1, n - 1: 2 * n - 1] = -Minv * sp.diag(*mus)
    A[n - 1: 2 * n - 1, 2 * n] = Minv * ell
    A[2 * n - 1, n - 1] = 1
    return sp.ImmutableMatrix(A)


def liouville_exponent(model: CrawlerModel, mus: tuple[sp.Expr, ...] | None = None) -> arb:
    """An enclosure of int_0^T tr A~(t) dt = -int_0^T sum_i mu_i(t)/m_i dt (Arb's rigorous quadrature)."""
    mus = viscous_coefficients(model) if mus is None else mus
    trace = -sum((mu / m for mu, m in zip(mus, model.masses)), sp.Integer(0))
    f = compile_ball(sp.sympify(trace), T, where="tr A~(t)")
    period = eval_constant(model.period, where="period")
    val = acb.integral(lambda x, _analytic: acb(f(x)), 0, period)
    return val.real


def spectral_radius_bound(phi: arb_mat) -> tuple[arb, str, tuple[acb, ...]]:
    """A ball whose upper end bounds the spectral radius of every matrix in the ball matrix ``phi``.

    First Rump's verified eigenvalue enclosures (acb_mat.eig(algorithm="rump")); when the
    eigenvalues cannot be isolated (multiple or clustered), rho <= min_k ||phi^k||_inf^(1/k).
    """
    try:
        eigs = tuple(acb_mat(phi).eig(algorithm="rump"))
    except ValueError:
        return norm_power_bound(phi), "norm of a power, ||Phi^k||^(1/k)", ()
    rho = arb(0)
    for e in eigs:
        rho = arb.max(rho, abs(e))
    return rho, "eigenvalue enclosures (Rump)", eigs


def norm_power_bound(phi: arb_mat) -> arb:
    """rho(phi) <= min_k ||phi^k||_inf^(1/k) over NORM_POWERS, as the ball [0, bound]; independent of eig."""
    best = None
    power, k = phi, 1
    for target in NORM_POWERS:
        while k < target:
            power, k = power * phi, k + 1
        norm = arb(0)
        for i in range(phi.nrows()):
            norm = arb.max(norm, sum((abs(power[i, j]) for j in range(phi.ncols())), arb(0)))
        bound = arb(norm.upper()) ** (arb(1) / k)
        if best is None or bound.upper() < best.upper():
            best = bound
    ub = arb(best.upper())
    return arb(ub / 2, (ub / 2).upper())


def _steps_for(system: LinearSystem, period: arb) -> int:
    """A power of two >= MIN_STEPS with h * sup||A~|| <= STEP_NORM (sampled on the real axis)."""
    with working_precision():
        samples = [system.disc_bound(period * j / 16, arb(0)) for j in range(16)]
    a = max(float(s.upper()) for s in samples)
    need = max(MIN_STEPS, math.ceil(float(period.upper()) * a / STEP_NORM))
    steps = 1 << max(0, (need - 1).bit_length())
    if steps > MAX_STEPS:
        raise ModelError(f"the coefficients of A~(t) reach {a:.3g}: more than {MAX_STEPS} steps would be needed",
                         fix="rescale time or use the numeric Floquet checks")
    return steps


def certify(model: CrawlerModel, *, mus: tuple[sp.Expr, ...] | None = None, steps: int | None = None,
            order: int = TAYLOR_ORDER) -> CertifiedGait:
    """Certified monodromy, multipliers, periodic state and geometric phase of a viscous crawler.

    Parameters
    ----------
    model: a crawler whose friction laws are all viscous (eq:viscous).
    mus: override the friction coefficients mu_i(t) (for deliberately altered models in tests).
    steps, order: integrator settings; ``steps`` defaults to a power of two fitted to |A~|.

    Raises
    ------
    ModelError
        for a non-viscous friction law ("certify handles viscous friction (eq:viscous) only").

    Paper: th:attractor_viscous, eq:linear, eq:linear_homogeneous, ex:linear.
    """
    start = time.perf_counter()
    n = model.n
    system = LinearSystem.from_sympy(augmented_matrix(model, mus), T, where="augmented A~(t)")
    with working_precision():
        period = eval_constant(model.period, where="period")
        steps = steps or _steps_for(system, period)
        big, reports = fundamental_matrix(system, arb(0), period, steps=steps, order=order)
        N = 2 * n - 1
        phi = arb_mat(N, N)
        p = arb_mat(N, 1)
        for i in range(N):
            for j in range(N):
                phi[i, j] = big[i, j]
            p[i, 0] = big[i, 2 * n]
        eye_minus = arb_mat(N, N)
        for i in range(N):
            for j in range(N):
                eye_minus[i, j] = (1 if i == j else 0) - phi[i, j]
        try:
            eta0 = eye_minus.solve(p)
        except ZeroDivisionError:
            raise IntegrationError(f"I - Phi(T) of model {model.name} is not certified invertible (largest radius of "
                                   f"Phi(T) {max_radius(phi):.2g}): the enclosure is too wide, or a characteristic "
                                   "multiplier equals 1 and the periodic state is not unique",
                                   fix="raise steps/order; check mu_i >= mu_hat > 0 (eq:viscous, hyp:A4)") from None
        g = big[2 * n - 1, 2 * n]
        for j in range(N):
            g += big[2 * n - 1, j] * eta0[j, 0]
        rho, method, eigs = spectral_radius_bound(phi)
        det = phi.det()
        liou = liouville_exponent(model, mus).exp()
        gait = CertifiedGait(
            model=model.name,
            z0=tuple(eta0[i, 0] for i in range(n - 1)),
            v0=tuple(eta0[i, 0] for i in range(n - 1, N)),
            geometric_phase=g, mean_velocity=g / period,
            spectral_radius=rho, spectral_method=method, spectral_radius_norm=norm_power_bound(phi), multipliers=eigs,
            monodromy=tuple(tuple(phi[i, j] for j in range(N)) for i in range(N)),
            det_monodromy=det, liouville_det=liou, steps=steps, order=order,
            max_tail=max(r.tail for r in reports), seconds=0.0)
    return replace(gait, seconds=time.perf_counter() - start)


def max_radius(balls: Any) -> float:
    """The largest radius among nested tuples of balls (arb or acb), as a float rounded up."""
    if isinstance(balls, arb):
        return math.nextafter(float(balls.rad()), math.inf)
    if isinstance(balls, acb):
        return max(max_radius(balls.real), max_radius(balls.imag))
    return max((max_radius(b) for b in balls), default=0.0)


__all__ = ["CertifiedGait", "StepReport", "augmented_matrix", "certify", "liouville_exponent", "max_radius",
           "norm_power_bound", "spectral_radius_bound", "viscous_coefficients"]
