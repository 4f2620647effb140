"""Floquet analysis of the limit cycle: multipliers, spectral radius, exponential rate, Liouville's check.

Every monodromy is checked against Liouville's formula det Phi(T) = exp(int_0^T tr A~(t) dt), with
tr A~ = -sum_i F_i,v(t, v_i)/m_i integrated alongside the variational equations; a mismatch beyond
liouville_tolerance (in log|det|) raises IntegrationError, so no multiplier from an inaccurate monodromy
is ever reported. Where the check cannot be informative in double precision (det Phi below what the
entries resolve, as under strong damping) it is skipped and the reason is the result's ``note``;
constant-coefficient viscous models take their multipliers exactly, e^{lambda(J) T}. For long chains the dense monodromy is out of reach: the spectral radius is then
estimated by Arnoldi iteration (ARPACK) on the matrix-free action w -> Phi(T) w, one period of the
variational equations per product (along a harmonic-balance cycle: RK4 on the tangent equation alone,
the cycle's D(t) tabulated from its Fourier series, :class:`TangentFlow`), and reported as an estimate
with its residual and the products' Richardson error.

Paper: th:attractor_viscous (multipliers inside the unit circle, exponential convergence), eq:linear_homogeneous,
eq:symmetryaction (the multiplier 1 of the full system).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from proofs_check.dynamics.periodic import PeriodicOrbit
from proofs_check.dynamics.simulate import (  # noqa: F401 (re-export)
    EXPM_ACCURACY,
    VARIATIONAL_RTOL,
    Liouville,
    constant_jacobian,
    integrate_variational,
    is_time_invariant_linear,
    liouville_check,
)
from proofs_check.model import CrawlerModel

#: multipliers within this of |lambda| = 1 count as on the unit circle (the full system's exact 1
#: comes out of a monodromy to ~1e-10; the reduced multipliers of the paper's examples are far from 1)
UNIT_CIRCLE_TOL = 1e-8
#: Arnoldi steps (monodromy products) at most of the matrix-free spectral radius estimate for long chains
ARNOLDI_STEPS = 12
#: the Arnoldi iteration stops when the top Ritz value moved by less than this (relative) in the last
#: step: from the averaged chain's slowest mode it settles in 3 products (measured at n = 1000: the
#: value after 3 products agrees with the one after 12 to 1e-9), each a period of the variational
#: equations of one direction, O(n)
ARNOLDI_RTOL = 1e-10
#: RK4 steps per period of the tangent products along a harmonic-balance cycle to start with: at the
#: benchmark chain's fastest frequency sqrt(4 k/m) ~ 6.3 / T, h w ~ 0.05 and RK4's relative error
#: over a period ~1e-12 (measured: 3e-12 at n = 1000); doubled until the Richardson estimate is <= TANGENT_RTOL
TANGENT_START_STEPS = 128
TANGENT_MAX_STEPS = 4096
#: relative accuracy of a tangent product: two orders below the Ritz residuals of long chains
#: (1e-6 .. 1e-8), so the products never dominate rho's error estimate
TANGENT_RTOL = 1e-10
#: memory of the tabulated D(t) (n x 2 steps floats) at most: 256 MB stops the doubling at n = 100,000
TANGENT_TABLE_BYTES = 256 * 2**20


@dataclass(frozen=True)
class FloquetResult:
    """Characteristic multipliers (sorted by decreasing modulus), spectral radius rho, rate -log(rho)/T."""

    multipliers: np.ndarray
    spectral_radius: float
    rate: float
    liouville: Liouville | None
    exact: bool  # True: all multipliers from a dense monodromy; False: Arnoldi estimate of rho only
    note: str = ""
    #: for an Arnoldi estimate: max(change of the Ritz value in the last step, Ritz residual)
    error_estimate: float | None = None


def _from_monodromy(Phi: np.ndarray, trace_integral: float, T: float, what: str, *,
                    entry_accuracy: float = VARIATIONAL_RTOL, exponents: np.ndarray | None = None) -> FloquetResult:
    """Multipliers of ``Phi``, checked by Liouville's formula (skipped, with the reason in ``note``,
    where it cannot be informative). ``exponents``: the eigenvalues of a constant J, whose
    exponentials e^{lambda T} are the multipliers exactly (even those far below |Phi|'s rounding)."""
    lv = liouville_check(Phi, trace_integral, what=what, entry_accuracy=entry_accuracy)
    mult = np.exp(exponents * T) if exponents is not None else np.linalg.eigvals(Phi)
    mult = mult[np.argsort(-np.abs(mult), kind="stable")]
    rho = float(np.abs(mult[0]))
    rate = -np.log(rho) / T if rho > 0 else np.inf
    note = lv.reason
    if exponents is None and not lv.informative:
        note += (f"; the multipliers below ~{entry_accuracy:.0e} |Phi| are at the entries' rounding (rho is not)"
                 )
    return FloquetResult(mult, rho, float(rate), lv, True, note)


def floquet(model: CrawlerModel, orbit: PeriodicOrbit) -> FloquetResult:
    """Multipliers of eq:reduced linearised at the cycle (dense; Arnoldi estimate for long chains).

    Constant-coefficient viscous models: the multipliers are e^{lambda T} for the eigenvalues lambda of
    the constant J (exact; the monodromy expm(J T) for Liouville's check).

    Paper: th:attractor_viscous, eq:linear_homogeneous.
    """
    what = f"reduced monodromy of {model.name}"
    if 2 * model.n - 1 <= 2 * 60 and is_time_invariant_linear(model):
        import scipy.linalg as sla

        J = constant_jacobian(model)
        return _from_monodromy(sla.expm(J * model.T), float(np.trace(J)) * model.T, model.T, what,
                               entry_accuracy=EXPM_ACCURACY, exponents=np.linalg.eigvals(J))
    if orbit.monodromy is not None and orbit.trace_integral is not None:
        Phi, tr = orbit.monodromy, orbit.trace_integral
        # the shooting's monodromy is taken at the last Newton iterate, within error_estimate of the
        # cycle; recompute at the returned state only if that distance could matter
        if orbit.error_estimate > 1e-8:
            var = integrate_variational(model, orbit.state0, model.T)
            Phi, tr = var.monodromy, var.trace_integral
        return _from_monodromy(Phi, tr, model.T, what)
    if 2 * model.n - 1 <= 2 * 60:
        var = integrate_variational(model, orbit.state0, model.T)
        return _from_monodromy(var.monodromy, var.trace_integral, model.T, what)
    return spectral_radius_estimate(model, orbit)


def full_floquet(model: CrawlerModel, orbit: PeriodicOrbit) -> FloquetResult:
    """Multipliers of the full system eq:2n_system along the reconstructed cycle (contains 1).

    The translation symmetry eq:symmetryaction makes 1_n (in x) an invariant direction with
    multiplier exactly 1; the reduced system has it quotiented out.
    """
    n = model.n
    z0, v0 = orbit.z0(n), orbit.v0(n)
    x0 = np.concatenate([[0.0], np.cumsum(z0)])
    var = integrate_variational(model, np.concatenate([x0, v0]), model.T, coords="full")
    return _from_monodromy(var.monodromy, var.trace_integral, model.T, f"full monodromy of {model.name}")


def _slow_mode(model: CrawlerModel) -> np.ndarray:
    """Start vector for Arnoldi: the slowest shape mode of the averaged chain, z_i = sin(pi i / n), v = 0.

    For equal masses and scalar stiffness it is the eigenvector of P P^T for the smallest eigenvalue
    2 - 2 cos(pi/n), the mode whose multiplier 1 - O(k/n^2) is the spectral radius of long chains; for
    other models a fixed pseudo-random vector.
    """
    n = model.n
    if model.scalar_stiffness and np.allclose(model.m, model.m[0]):
        z = np.sin(np.pi * np.arange(1, n) / n)
        return np.concatenate([z, np.zeros(n)])
    return np.random.default_rng(0).standard_normal(2 * n - 1)


class TangentFlow:
    """w -> Phi(T) w along a harmonic-balance cycle: classical RK4 on the tangent equation alone.

    The cycle is known as a trigonometric polynomial (x* = c t 1 + p(t), ``orbit.details["hb_nodes"]``),
    so its velocity v*(t) = c + p'(t), and with it D(t) = diag F_v(t, v*(t)) / m, is tabulated once on
    a grid of 2 ``steps`` points by spectral interpolation (one FFT) and one vectorised evaluation of
    F_v per grid time; the state is never integrated again and the product is O(n) per step with no
    friction evaluation. The tangent equation of eq:reduced is s' = P u, u' = -(P^T A_sh s + D u)/m.
    :meth:`error` is the Richardson estimate |Phi_h w - Phi_2h w| / 15 of RK4's error (order 4).

    Paper: eq:linear (the variational system of eq:reduced), def:relativeperiodic.
    """

    def __init__(self, model: CrawlerModel, orbit: PeriodicOrbit, steps: int) -> None:
        p = np.asarray(orbit.details["hb_nodes"], dtype=float)
        c = float(orbit.details["velocity_drift"])
        n, N = p.shape
        steps = max(int(steps), N)  # the grid must resolve every mode of p
        grid = 2 * steps
        ph = np.fft.rfft(p, axis=1)
        omega = 2.0 * np.pi * np.arange(ph.shape[1]) / model.T
        padded = np.zeros((n, grid // 2 + 1), dtype=complex)
        padded[:, : ph.shape[1]] = ph * (1j * omega) * (grid / N)
        v = c + np.fft.irfft(padded, n=grid, axis=1).T  # (grid, n): each time's row contiguous
        times = np.arange(grid) * model.T / grid
        inv_m = 1.0 / model.m
        self.Dm = np.empty((grid, n))
        for j, tj in enumerate(times):
            self.Dm[j] = model.dF(tj, v[j]) * inv_m
        assert model.scalar_stiffness  # harmonic balance's cycles only
        self.k_m = model.k_scalar * inv_m
        self.model, self.n, self.steps = model, n, steps

    def _f(self, j: int, s: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # P^T s written out (no concatenation): (P^T s)_1 = -s_1, (P^T s)_i = s_{i-1} - s_i, (P^T s)_n = s_{n-1}
        pts = np.empty(self.n)
        pts[0] = -s[0]
        np.subtract(s[:-1], s[1:], out=pts[1:-1])
        pts[-1] = s[-1]
        return u[1:] - u[:-1], -(self.k_m * pts + self.Dm[j] * u)

    def apply(self, w: np.ndarray, *, stride: int = 1) -> np.ndarray:
        """Phi(T) w, w shape (2n-1,), with ``steps / stride`` RK4 steps."""
        n = self.n
        s, u = w[: n - 1].astype(float), w[n - 1:].astype(float)
        steps = self.steps // stride
        h = self.model.T / steps
        f = self._f
        grid = 2 * self.steps
        for i in range(steps):
            j0, j1, j2 = (2 * i * stride) % grid, (2 * i * stride + stride) % grid, (2 * i * stride + 2 * stride) % grid
            a_s, a_u = f(j0, s, u)
            b_s, b_u = f(j1, s + 0.5 * h * a_s, u + 0.5 * h * a_u)
            c_s, c_u = f(j1, s + 0.5 * h * b_s, u + 0.5 * h * b_u)
            d_s, d_u = f(j2, s + h * c_s, u + h * c_u)
            s = s + (h / 6.0) * (a_s + 2.0 * (b_s + c_s) + d_s)
            u = u + (h / 6.0) * (a_u + 2.0 * (b_u + c_u) + d_u)
        return np.concatenate([s, u])

    def error(self, w: np.ndarray, fine: np.ndarray) -> float:
        """Richardson estimate of the relative error of ``fine`` = apply(w) (max norm)."""
        coarse = self.apply(w, stride=2)
        return float(np.max(np.abs(fine - coarse))) / 15.0 / max(float(np.max(np.abs(fine))), 1e-300)


def _tangent_flow(model: CrawlerModel, orbit: PeriodicOrbit,
                  start: np.ndarray) -> tuple[TangentFlow, float, np.ndarray]:
    """A TangentFlow whose RK4 error on ``start`` is <= TANGENT_RTOL (steps doubled from
    TANGENT_START_STEPS while the table of D fits TANGENT_TABLE_BYTES), that error and Phi(T) start."""
    steps = TANGENT_START_STEPS
    while True:
        flow = TangentFlow(model, orbit, steps)
        fine = flow.apply(start)
        err = flow.error(start, fine)
        bigger = 2 * flow.steps * 2 * flow.n * 8 <= TANGENT_TABLE_BYTES and 2 * flow.steps <= TANGENT_MAX_STEPS
        if err <= TANGENT_RTOL or not bigger:
            return flow, err, fine
        steps = 2 * flow.steps


def spectral_radius_estimate(model: CrawlerModel, orbit: PeriodicOrbit, *, krylov: int = ARNOLDI_STEPS) -> FloquetResult:
    """rho(Phi(T)) by a short Arnoldi iteration on the matrix-free action w -> Phi(T) w (long chains).

    Each product integrates the cycle and one direction over a period (O(n) per step). Long chains
    have their slow multipliers clustered at 1 - O(k/n^2), where restarted Arnoldi from a random vector
    does not converge in any reasonable budget (measured: ARPACK, 800 products at n = 1000, no Ritz
    value); started from the averaged chain's slowest mode, ``krylov`` steps suffice. The Ritz value of
    largest modulus is returned with its residual |Phi y - theta y| / |y| in ``note``: an estimate of
    rho, not a bound (Phi is not normal), and only rho: the other multipliers are not computed. Valid
    in the regime it is made for, long chains whose slowest mode is the smooth overdamped one (checked
    against the dense rho at n = 30 in the tests); for short stiff chains with complex dominant
    multipliers the start vector misses them and the value is a lower estimate.
    """
    d = 2 * model.n - 1
    q = _slow_mode(model)
    q = q / np.linalg.norm(q)
    product_error = 0.0
    flow = None
    if orbit.method == "harmonic" and "hb_nodes" in orbit.details:
        # along the trigonometric cycle: RK4 on the tangent equation alone (TangentFlow), ~10x cheaper
        # than a period of the state and its variational equations at the state's 1e-12
        flow, product_error, first = _tangent_flow(model, orbit, q)
        how = f"RK4 tangent products along the harmonic-balance cycle, {flow.steps} steps, error {product_error:.1g}"

        def matvec(w: np.ndarray) -> np.ndarray:
            return first if np.array_equal(w, q) else flow.apply(w)  # the first product is done
    else:
        how = "variational equations"

        def matvec(w: np.ndarray) -> np.ndarray:
            return integrate_variational(model, orbit.state0, model.T, directions=w.reshape(d, 1)).monodromy[:, 0]

    Q = np.zeros((d, krylov + 1))
    H = np.zeros((krylov + 1, krylov))
    Q[:, 0] = q
    m = krylov
    theta, change = 0j, np.inf
    vecs = np.ones((1, 1))
    top = 0
    for j in range(krylov):
        w = matvec(Q[:, j])
        for _ in range(2):  # modified Gram-Schmidt, repeated once for orthogonality to rounding
            for i in range(j + 1):
                c = float(np.add.reduce(Q[:, i] * w))  # no BLAS: see periodic._dot
                H[i, j] += c
                w = w - c * Q[:, i]
        H[j + 1, j] = float(np.sqrt(np.add.reduce(w * w)))
        vals, vecs = np.linalg.eig(H[: j + 1, : j + 1])
        top = int(np.argmax(np.abs(vals)))
        change, theta = abs(abs(vals[top]) - abs(theta)), vals[top]
        m = j + 1
        if H[j + 1, j] < 1e-14 or (j >= 1 and change <= ARNOLDI_RTOL * abs(theta)):
            break
        Q[:, j + 1] = w / H[j + 1, j]
    if flow is not None and m > 1:
        # the later Krylov vectors carry faster components than the start: their product's error too
        product_error = max(product_error, flow.error(Q[:, m - 1], flow.apply(Q[:, m - 1])))
        how = f"RK4 tangent products along the harmonic-balance cycle, {flow.steps} steps, error {product_error:.1g}"
    resid = float(abs(H[m, m - 1] * vecs[m - 1, top]) / np.linalg.norm(vecs[:, top]))
    rho = float(abs(theta))
    note = (f"Arnoldi estimate of rho only ({m} monodromy products ({how}) from the averaged chain's slowest mode; "
            f"last change of the Ritz value {change:.2g}, Ritz residual {resid:.2g}); the {d} multipliers are not all "
            "computed")
    return FloquetResult(np.array([theta]), rho, float(-np.log(rho) / model.T), None, False, note,
                         error_estimate=max(change, resid, product_error * rho))


def averaged_chain_radius(model: CrawlerModel, mu_bar: float) -> float:
    """rho of the constant-coefficient chain m q'' + mu_bar q' + A q = 0 (equal masses, scalar k).

    The slowest shape mode has stiffness k (2 - 2 cos(pi/n)) (the smallest eigenvalue of P P^T); an
    overdamped mode decays with exponent -mu/(2m) + sqrt(mu^2/(4 m^2) - lambda/m). A reference for
    long chains where the dense multipliers cannot be computed.
    """
    assert model.scalar_stiffness
    m = float(model.m[0])
    lam = model.k_scalar * (2.0 - 2.0 * np.cos(np.pi / model.n))
    disc = complex(mu_bar**2 / (4 * m * m) - lam / m)
    expo = -mu_bar / (2 * m) + np.sqrt(disc)
    return float(np.exp(expo.real * model.T))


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
