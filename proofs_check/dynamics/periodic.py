"""The period map of eq:reduced and its fixed point, the limit cycle (z*(0), v*(0)).

Three solvers, chosen by :func:`find_cycle` (``method="auto"``):

* ``"linear"``: viscous friction (eq:viscous) makes eq:reduced affine, eta(T) = Phi(T) eta0 + p; one
  integration from eta0 = 0 gives Phi(T) and p, and (I - Phi(T)) eta0 = p is solved directly, then
  refined once by a Newton step on the computed residual.
* ``"shooting"``: Newton's method on G(eta0) = phi_T(eta0) - eta0 with the monodromy integrated
  alongside (variational equations), a backtracking line search on |G|, and forward integration
  (the attractor of th:Massera_red pulls every start in) as a warm start and as the fallback when the
  line search stalls.
* ``"harmonic"``: for long chains (scalar stiffness) a Fourier-Galerkin (pseudo-spectral) periodic
  BVP in the relative-periodic form x(t) = c t 1 + p(t), p T-periodic, on N = 2K+1 nodes; inexact
  Newton-Krylov (right-preconditioned GMRES) whose preconditioner is the averaged linear chain at the
  frequencies q >= 1 (tridiagonal in space, one banded solve per frequency) coupled exactly into the
  zero frequency (block upper-triangular). One application costs O(n N log N); the Krylov count is
  independent of n (measured 13-18 per solve for n = 10..10,000); no monodromy is ever formed.
  Chosen over matrix-free Newton-Krylov shooting by measurement: each Krylov step of the shooting is
  a period of the variational equations (~25 ms at n = 1000 here), against ~1 ms for an HB step.

Every solver returns the TRUE-error estimate of the returned state: the length of the Newton
correction computed with the (exact or preconditioned-Krylov) Jacobian at the returned state, i.e.
|(I - Phi)^{-1} G|, never the size of a last increment of a fixed-point iteration, which would
under-report the error by the factor 1/(1 - rho) of a slow contraction.

Paper: eq:reduced, def:relativeperiodic, th:Massera_red, th:attractor_viscous, eq:linear.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import scipy.linalg as sla

from proofs_check.dynamics.simulate import (
    fast_reduced_rhs,
    integrate,
    integrate_variational,
    integration_method,
    is_linear,
    is_time_invariant_linear,
    lti_monodromy,
    reduced_jacobian_fn,
)
from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel, apply_P, apply_PT

#: default accuracy of the cycle's initial state (max norm): 1e-10, far below every difference the checks compare
DEFAULT_TOL = 1e-10
#: Newton iterations before giving up (quadratic convergence needs ~5 from a warm start)
MAX_NEWTON = 30
#: forward periods of warm start at most; the attractor contracts by rho per period
MAX_WARM_PERIODS = 20
#: warm start while |G| > WARM_RESIDUAL * (1 + |eta|): far from the cycle Newton's model is poor
WARM_RESIDUAL = 0.5
#: Newton gives up when |G| has not halved in this many iterations (a bounded problem with an
#: attracting cycle halves it at every iteration once warm; no decrease means no reachable cycle)
STALL_ITERATIONS = 5
#: smallest line-search step before falling back to forward integration
MIN_DAMPING = 1.0 / 64
#: chains longer than this use the harmonic-balance solver in "auto" (a dense monodromy is O(n^2)
#: states to integrate, O(n^3) to factor)
DENSE_MAX_N = 40
#: longest chain for which "auto" falls back to dense shooting when harmonic balance fails
SHOOTING_FALLBACK_MAX_N = 120
#: |eta| beyond which a trajectory counts as diverging (no bounded solution, cf. ex:resonance)
DIVERGENCE = 1e8
#: Fourier modes of the harmonic-balance solver: start with 2K+1 = 33 nodes, double K until the
#: truncation estimate (top quarter of the spectrum, in z and v units) is below tol / 10
HB_START_K = 16
HB_MAX_K = 512
#: Krylov iterations per Newton step at most (measured: 3-6 with the block preconditioner, any n)
HB_MAX_KRYLOV = 60

#: the period-map check of a harmonic-balance cycle integrates to this fraction of the cycle's tol
PERIOD_CHECK_FRACTION = 0.1

Solver = Literal["auto", "linear", "shooting", "harmonic"]


@dataclass(frozen=True)
class PeriodicOrbit:
    """A computed T-periodic solution of eq:reduced.

    ``state0`` shape (2n-1,) is (z*(0), v*(0)); ``residual`` = |phi_T(state0) - state0|_inf (None for
    the harmonic solver, whose residual is the BVP's, ``bvp_residual``); ``error_estimate`` is the
    Newton-correction estimate of |state0 - eta*|_inf; ``monodromy`` is Phi(T) (dense, small n only)
    with ``trace_integral`` = int_0^T tr A~ for Liouville's formula. ``warnings``: what could not be
    checked (e.g. Liouville's formula where it cannot be informative), reported beside the cycle.
    """

    model_name: str
    period: float
    state0: np.ndarray
    residual: float | None
    error_estimate: float
    iterations: int
    method: str
    monodromy: np.ndarray | None = None
    trace_integral: float | None = None
    warm_periods: int = 0
    history: tuple[float, ...] = ()
    details: dict = field(default_factory=dict)
    warnings: tuple[str, ...] = ()

    def z0(self, n: int) -> np.ndarray:
        """z*(0), shape (n-1,)."""
        return self.state0[: n - 1]

    def v0(self, n: int) -> np.ndarray:
        """v*(0), shape (n,)."""
        return self.state0[n - 1:]


def period_map(model: CrawlerModel, eta0: np.ndarray, *, periods: int = 1, rtol: float = 1e-12,
               atol: float = 1e-12) -> np.ndarray:
    """phi_T^periods(eta0): the reduced state after ``periods`` periods, shape (2n-1,).

    Paper: eq:reduced.
    """
    eta = np.asarray(eta0, dtype=float)
    rhs = fast_reduced_rhs(model)
    for _ in range(periods):
        res = integrate(rhs, eta, (0.0, model.T), what=f"period map of {model.name}",
                        rtol=rtol, atol=atol, method=integration_method(model), jac=reduced_jacobian_fn(model))
        eta = res.y[:, -1]
        if np.max(np.abs(eta)) > DIVERGENCE:
            raise IntegrationError(f"period map of {model.name}: |eta| = {np.max(np.abs(eta)):.3g} exceeds "
                                   f"{DIVERGENCE:g}; the reduced dynamics appears unbounded (cf. ex:resonance)",
                                   fix="no periodic attractor can be found from this start")
    return eta


def period_residual(model: CrawlerModel, eta: np.ndarray, *, tol: float) -> tuple[float, dict]:
    """|phi_T(eta) - eta|_inf by one forward period at a tolerance matched to ``tol`` (the check of a
    harmonic-balance cycle), and how it was integrated.

    DOP853 at rtol = atol = PERIOD_CHECK_FRACTION * tol (but not below the 1e-12 of :func:`period_map`):
    the residual only has to confirm a cycle whose error the Newton correction already bounds by tol.
    (A fixed-step RK4 check was measured: 2048 steps per period for 1e-11 on the benchmark chain, ~25x
    DOP853's evaluations.)
    """
    rt = max(PERIOD_CHECK_FRACTION * tol, 1e-12)
    resid = float(np.max(np.abs(period_map(model, eta, rtol=rt, atol=rt) - eta)))
    return resid, {"method": "DOP853", "rtol": rt}


def find_cycle(model: CrawlerModel, *, initial: np.ndarray | None = None, tol: float = DEFAULT_TOL,
               method: Solver = "auto", max_iter: int = MAX_NEWTON) -> PeriodicOrbit:
    """The T-periodic solution of eq:reduced to |error|_inf <= tol, or IntegrationError.

    ``method="auto"``: the direct linear solve for viscous friction (n <= DENSE_MAX_N); else harmonic
    balance for scalar stiffness (falling back to shooting up to SHOOTING_FALLBACK_MAX_N blocks when
    the Fourier series does not resolve, e.g. for kinked |v| laws); else Newton shooting. ``initial`` is the shooting's start (default: the model's initial state).

    Paper: th:Massera_red, th:attractor_viscous.
    """
    auto = method == "auto"
    if auto:
        if is_linear(model) and model.n <= DENSE_MAX_N:
            method = "linear"
        elif model.scalar_stiffness:
            # measured (benchmarks/bench_cycle.py): 7x faster than shooting already at n = 10
            method = "harmonic"
        else:
            method = "shooting"
    if method == "linear":
        return solve_linear(model, tol=tol)
    if method == "shooting":
        return newton_shooting(model, initial=initial, tol=tol, max_iter=max_iter)
    if method == "harmonic":
        try:
            return harmonic_balance(model, tol=tol, max_iter=max_iter)
        except IntegrationError:
            # non-smooth friction (e.g. directional |v| laws) resolves slowly in Fourier modes; medium
            # chains can still afford dense shooting
            if auto and model.n <= SHOOTING_FALLBACK_MAX_N:
                return newton_shooting(model, initial=initial, tol=tol, max_iter=max_iter)
            raise
    raise ValueError(f"unknown method {method!r}")


def solve_linear(model: CrawlerModel, *, tol: float = DEFAULT_TOL) -> PeriodicOrbit:
    """Viscous case: solve (I - Phi(T)) eta0 = p, p = phi_T(0), then one refinement step.

    Constant coefficients (F_i = mu_i v): Phi(T) = expm(J T), exact up to rounding, so strong damping
    (multipliers far below the variational equations' resolution) costs nothing in accuracy; else the
    monodromy is integrated. The error estimate is the refinement step |(I - Phi)^{-1} G|.

    Paper: th:attractor_viscous, eq:linear.
    """
    assert is_linear(model), "solve_linear needs viscous friction (eq:viscous)"
    d = 2 * model.n - 1
    what = f"linear cycle of {model.name}"
    var = lti_monodromy(model) if is_time_invariant_linear(model) else integrate_variational(model, np.zeros(d), model.T)
    liouville = var.liouville(what)
    Phi, p = var.monodromy, var.final
    ImP = np.eye(d) - Phi
    lu = sla.lu_factor(ImP)
    eta = sla.lu_solve(lu, p)
    G = period_map(model, eta) - eta
    corr = sla.lu_solve(lu, G)
    eta = eta + corr
    # the correction is the Newton estimate of the error of the first solve; after applying it the
    # error is the integration error of G amplified by |(I - Phi)^{-1}|, which |corr| bounds above
    err = float(np.max(np.abs(corr)))
    if not err <= tol:
        raise IntegrationError(f"{what}: Newton correction {err:.3g} > tol {tol:g} after one refinement",
                               fix="tighten the integration tolerance or check that (A4) holds")
    return PeriodicOrbit(model.name, model.T, eta, float(np.max(np.abs(G))), err, 1, "linear", Phi,
                         var.trace_integral, history=(float(np.max(np.abs(G))),),
                         details=_liouville_details(liouville), warnings=_liouville_warnings(liouville))


def _liouville_details(lv) -> dict:
    return {"liouville_discrepancy": lv.discrepancy if lv.informative else None}


def _liouville_warnings(lv) -> tuple[str, ...]:
    return () if lv.informative else (lv.reason,)


def newton_shooting(model: CrawlerModel, *, initial: np.ndarray | None = None, tol: float = DEFAULT_TOL,
                    max_iter: int = MAX_NEWTON) -> PeriodicOrbit:
    """Damped Newton shooting on G(eta) = phi_T(eta) - eta with the monodromy from the variational equations.

    Warm start: forward periods while |G| is large relative to |eta|. Globalisation: backtracking on
    |G|_inf; when the step shrinks below MIN_DAMPING, one forward period replaces it (the attractor
    contracts). Converged when the Newton correction |(Phi - I)^{-1} G|_inf <= tol at the current
    state (a first-order estimate of the TRUE error, sharp since Newton converges quadratically).

    Paper: th:Massera_red (the fixed point of the period map is the periodic solution).
    """
    d = 2 * model.n - 1
    eta = model.initial_reduced() if initial is None else np.asarray(initial, dtype=float).copy()
    warm = 0
    G_norm = np.inf
    while warm < MAX_WARM_PERIODS:
        nxt = period_map(model, eta)
        G_norm = float(np.max(np.abs(nxt - eta)))
        if G_norm <= WARM_RESIDUAL * (1.0 + float(np.max(np.abs(eta)))):
            break
        eta, warm = nxt, warm + 1
    history: list[float] = []
    best, since_best = np.inf, 0
    var = None  # the variational integration at eta, reused when a full Newton step is accepted
    for it in range(1, max_iter + 1):
        if var is None:
            var = integrate_variational(model, eta, model.T)
        G = var.final - eta
        G_norm = float(np.max(np.abs(G)))
        history.append(G_norm)
        if G_norm < 0.5 * best:
            best, since_best = G_norm, 0
        else:
            since_best += 1
        if since_best >= STALL_ITERATIONS:
            raise IntegrationError(f"shooting for {model.name}: Newton stalled, |G| = {G_norm:.3g} has not halved "
                                   f"in {STALL_ITERATIONS} iterations (history {[f'{h:.2g}' for h in history[-6:]]}, "
                                   f"{warm} forward periods): no attracting fixed point found from this start",
                                   fix="the reduced dynamics may be unbounded (cf. ex:resonance) or the start too far")
        J = var.monodromy - np.eye(d)
        try:
            step = np.linalg.solve(J, -G)
        except np.linalg.LinAlgError as exc:
            raise IntegrationError(f"shooting for {model.name}: Phi(T) - I is singular at iteration {it} "
                                   f"(|G| = {G_norm:.3g}): a multiplier equals 1",
                                   fix="the cycle is not isolated; check (A4) and (A5)") from exc
        step_norm = float(np.max(np.abs(step)))
        if step_norm <= tol:
            liouville = var.liouville(f"shooting for {model.name}")
            eta = eta + step
            resid = float(np.max(np.abs(period_map(model, eta) - eta)))
            return PeriodicOrbit(model.name, model.T, eta, resid, step_norm, it, "shooting", var.monodromy,
                                 var.trace_integral, warm, tuple(history), details=_liouville_details(liouville),
                                 warnings=_liouville_warnings(liouville))
        # the full step is tried with the variational equations, so that accepting it costs nothing extra
        trial = eta + step
        try:
            var_t = integrate_variational(model, trial, model.T)
            Gt = float(np.max(np.abs(var_t.final - trial)))
        except IntegrationError:
            var_t, Gt = None, np.inf
        # accept a sufficient decrease; near the solution, rounding floors |G| at ~1e-13, where
        # a step that does not increase |G| by much is still the right Newton step
        if Gt <= (1.0 - 1e-4) * G_norm or Gt <= 1e-11:
            eta, var = trial, var_t
            continue
        var = None
        lam = 0.5
        while True:
            trial = eta + lam * step
            try:
                Gt = float(np.max(np.abs(period_map(model, trial) - trial)))
            except IntegrationError:
                Gt = np.inf
            if Gt <= (1.0 - 1e-4 * lam) * G_norm:
                eta = trial
                break
            lam /= 2.0
            if lam < MIN_DAMPING:
                eta = period_map(model, eta)  # globalise by the flow: one forward period
                warm += 1
                break
    raise IntegrationError(f"shooting for {model.name}: Newton did not converge in {max_iter} iterations "
                           f"(|G| = {G_norm:.3g}, history {[f'{h:.2g}' for h in history[-5:]]})",
                           fix="try another start, more iterations, or check that a bounded solution exists")


# ---------------------------------------------------------------------------------------------------
# harmonic balance for long chains


@dataclass
class _HB:
    """The Fourier-Galerkin discretisation with N = 2K+1 nodes t_j = j T / N."""

    model: CrawlerModel
    K: int

    def __post_init__(self) -> None:
        self.N = 2 * self.K + 1
        self.t = np.arange(self.N) * self.model.T / self.N
        self.omega = 2.0 * np.pi * np.arange(self.K + 1) / self.model.T
        self.ell = np.stack([self.model.ell(tj) for tj in self.t], axis=1)  # (n, N)

    def deriv(self, p: np.ndarray, order: int) -> np.ndarray:
        ph = np.fft.rfft(p, axis=1)
        return np.fft.irfft(ph * (1j * self.omega) ** order, n=self.N, axis=1)

    def velocity(self, p: np.ndarray, c: float) -> np.ndarray:
        return c + self.deriv(p, 1)

    def F(self, v: np.ndarray) -> np.ndarray:
        return np.stack([self.model.F(tj, v[:, j]) for j, tj in enumerate(self.t)], axis=1)

    def dF(self, v: np.ndarray) -> np.ndarray:
        return np.stack([self.model.dF(tj, v[:, j]) for j, tj in enumerate(self.t)], axis=1)

    def A(self, p: np.ndarray) -> np.ndarray:
        return apply_PT(self.model.apply_Ash(apply_P(p)))

    def residual(self, p: np.ndarray, c: float) -> np.ndarray:
        """m p'' + F(t, c + p') + A p - l(t) at the nodes, shape (n, N)."""
        m = self.model.m[:, None]
        return m * self.deriv(p, 2) + self.F(self.velocity(p, c)) + self.A(p) - self.ell


def _banded_A(model: CrawlerModel) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal and off-diagonal of A = k P^T P (scalar stiffness), shapes (n,), (n-1,)."""
    k = model.k_scalar
    n = model.n
    diag = np.full(n, 2.0 * k)
    diag[0] = diag[-1] = k
    return diag, np.full(n - 1, -k)


def _preconditioner(hb: _HB, D: np.ndarray):
    """Block upper-triangular inverse of the HB Jacobian: averaged chain at q >= 1, exact mean coupling.

    At the frequencies q >= 1 the Jacobian is replaced by the averaged linear chain
    -m w^2 + i w Dbar + A (tridiagonal in space, one banded solve per q). The zero frequency is then
    solved exactly given those: its equation is Dbar dc + A y0 = r0 - mean_t(D(t) y_h'(t)), with y0[0]
    fixed by the phase condition. Taking the coupling mean_t(D y_h') exactly matters: A^{-1} amplifies
    by ~ n^2/k on the slow (overdamped, heat-equation-like) modes, so an approximate coupling would
    leave an error growing with n and a GMRES count growing with it. The reverse coupling (zero
    frequency -> q >= 1) is only through the scalar dc, which is not amplified, so the preconditioned
    operator is I + (bounded, small) and the Krylov count is independent of n.
    """
    model, N, K = hb.model, hb.N, hb.K
    n = model.n
    m = model.m
    Dbar = np.mean(D, axis=1)
    if not (np.all(np.isfinite(Dbar)) and float(np.sum(Dbar)) > 0):
        # the averaged chain needs positive mean damping (what hyp:A4 guarantees); without it the
        # zero-frequency block is singular and the preconditioner does not exist
        raise IntegrationError(f"harmonic balance for {model.name}: the mean friction slope sum_i mean_t dF_i/dv = "
                               f"{float(np.sum(Dbar)):.3g} is not > 0 along the iterate, so the averaged-chain "
                               "preconditioner is singular", fix="harmonic balance needs strongly monotone friction "
                               "(hyp:A4); use method='shooting'")
    dA, off = _banded_A(model)
    bands = []
    for q in range(1, K + 1):
        w = hb.omega[q]
        ab = np.zeros((3, n), dtype=complex)
        ab[0, 1:] = off
        ab[1] = -m * w * w + 1j * w * Dbar + dA
        ab[2, :-1] = off
        bands.append(ab)
    # zero frequency: A y0 + N Dbar dc = r0 with y0[0] fixed by the phase condition; A[1:,1:] is SPD
    ab0 = np.zeros((3, n - 1))
    ab0[0, 1:] = off[1:]
    ab0[1] = dA[1:]
    ab0[2, :-1] = off[1:]
    sumD = float(np.sum(Dbar))
    iw = 1j * hb.omega

    def apply(rvec: np.ndarray) -> np.ndarray:
        r = rvec[:-1].reshape(n, N)
        rphase = rvec[-1]
        rh = np.fft.rfft(r, axis=1)
        yh = np.empty_like(rh)
        for q in range(1, K + 1):
            yh[:, q] = sla.solve_banded((1, 1), bands[q - 1], rh[:, q], check_finite=False)
        yh[:, 0] = 0.0
        # the exact coupling of the oscillating part into the mean force: N mean_t(D y_h')
        coupling = np.sum(D * np.fft.irfft(yh * iw, n=N, axis=1), axis=1)
        r0 = rh[:, 0].real - coupling
        dc = float(np.sum(r0)) / (N * sumD)
        b = r0 - N * Dbar * dc
        y00 = N * rphase
        rhs = b[1:].copy()
        rhs[0] -= off[0] * y00
        y0 = np.empty(n)
        y0[0] = y00
        y0[1:] = sla.solve_banded((1, 1), ab0, rhs, check_finite=False)
        yh[:, 0] = y0
        y = np.fft.irfft(yh, n=N, axis=1)
        return np.concatenate([y.ravel(), [dc]])

    return apply


def _dot(a: np.ndarray, b: np.ndarray) -> float:
    """Inner product by a ufunc reduction: BLAS ddot spawns OpenBLAS threads, which on a loaded
    machine made one 3e4-long product cost ~5 ms (measured; 6x the whole solve at n = 1000)."""
    return float(np.add.reduce(a * b))


def _norm(a: np.ndarray) -> float:
    return float(np.sqrt(_dot(a, a)))


def _gmres_right(A, M, b: np.ndarray, *, rtol: float, atol: float, maxiter: int) -> tuple[np.ndarray, int]:
    """Right-preconditioned GMRES without restarts: solve A x = b with x = M y, |b - A x| <= max(rtol |b|, atol).

    Written out (instead of scipy's ``gmres``) because here the Krylov count is small (~5 per Newton
    step) and scipy's restarted implementation spends more time on its basis bookkeeping than on the
    operator; the residual is the true, unpreconditioned one, so the tolerance means what it says.
    """
    beta = _norm(b)
    if beta == 0.0:
        return np.zeros_like(b), 0
    target = max(rtol * beta, atol)
    V = [b / beta]
    Z = []
    H = np.zeros((maxiter + 1, maxiter))
    e1 = np.zeros(maxiter + 1)
    e1[0] = beta
    y = np.zeros(0)
    for j in range(maxiter):
        z = M(V[j])
        w = A(z)
        Z.append(z)
        for i in range(j + 1):
            H[i, j] = _dot(V[i], w)
            w = w - H[i, j] * V[i]
        H[j + 1, j] = _norm(w)
        if not np.all(np.isfinite(H[: j + 2, : j + 1])):
            raise IntegrationError(f"harmonic balance: the Krylov basis became non-finite at step {j + 1}",
                                   fix="the friction law is singular or grows too fast along the iterate")
        y, *_ = np.linalg.lstsq(H[: j + 2, : j + 1], e1[: j + 2], rcond=None)
        res = float(np.linalg.norm(H[: j + 2, : j + 1] @ y - e1[: j + 2]))
        if res <= target or H[j + 1, j] <= 1e-300:
            break
        V.append(w / H[j + 1, j])
    else:
        raise IntegrationError(f"harmonic balance: GMRES did not reach {target:.2g} in {maxiter} iterations "
                               f"(residual {res:.2g})", fix="the preconditioner does not fit: check (A4)")
    x = np.zeros_like(b)
    for i, yi in enumerate(y):
        x += yi * Z[i]
    return x, len(y)


def _hb_newton(hb: _HB, p: np.ndarray, c: float, *, tol: float, max_iter: int) -> tuple[np.ndarray, float, dict]:
    """Inexact Newton-Krylov on the HB equations; returns p, c and diagnostics."""
    model, N = hb.model, hb.N
    n = model.n
    m = model.m[:, None]
    history: list[float] = []
    krylov = 0
    force_scale = 1.0 + float(np.max(np.abs(hb.ell)))
    for it in range(1, max_iter + 1):
        v = hb.velocity(p, c)
        with np.errstate(all="ignore"):
            R = hb.residual(p, c)
            D = hb.dF(v)
        phase = float(np.mean(p[0]))
        Rvec = np.concatenate([R.ravel(), [phase]])
        rnorm = float(np.max(np.abs(Rvec)))
        if not (np.all(np.isfinite(Rvec)) and np.all(np.isfinite(D))):
            raise IntegrationError(f"harmonic balance for {model.name}: the friction law is not finite along the "
                                   f"iterate at Newton step {it} (|v| up to {float(np.max(np.abs(v))):.3g})",
                                   fix="the law is singular or undefined there (hyp:A1)")
        history.append(rnorm)

        iw = 1j * hb.omega

        def jac(x: np.ndarray) -> np.ndarray:
            dp = x[:-1].reshape(n, N)
            dc = x[-1]
            ph = np.fft.rfft(dp, axis=1)
            d1 = np.fft.irfft(ph * iw, n=N, axis=1)
            d2 = np.fft.irfft(ph * iw * iw, n=N, axis=1)
            out = m * d2 + D * (dc + d1) + hb.A(dp)
            return np.concatenate([out.ravel(), [np.mean(dp[0])]])

        Pc = _preconditioner(hb, D)
        # inexact Newton: a loose Krylov tolerance far away, a tight one near the solution
        near = rnorm < 1e-6 * force_scale
        ktol = 1e-8 if near else 1e-4
        # absolute floor: rounding of the residual's evaluation (~1e-16 of the forces per entry)
        katol = 1e-15 * force_scale * np.sqrt(n * N)
        dx, its = _gmres_right(jac, Pc, -Rvec, rtol=ktol, atol=katol, maxiter=HB_MAX_KRYLOV)
        krylov += its
        dp = dx[:-1].reshape(n, N)
        dc = float(dx[-1])
        # the correction in the cycle's coordinates (z(0), v(0)): the TRUE-error estimate
        dz0 = apply_P(dp[:, 0])
        dv0 = dc + hb.deriv(dp, 1)[:, 0]
        corr = max(float(np.max(np.abs(dz0))), float(np.max(np.abs(dv0))))
        p = p + dp
        c = c + dc
        if not np.all(np.isfinite(p)) or abs(c) > DIVERGENCE:
            raise IntegrationError(f"harmonic balance for {model.name}: Newton diverged at iteration {it}")
        if corr <= 0.1 * tol and near:
            return p, c, {"newton": it, "krylov": krylov, "history": history, "correction": corr}
    raise IntegrationError(f"harmonic balance for {model.name}: Newton did not converge in {max_iter} iterations "
                           f"(BVP residual history {[f'{h:.2g}' for h in history[-5:]]})",
                           fix="check that the friction satisfies (A4) so that the cycle is attracting")


def _resample(p: np.ndarray, K_new: int) -> np.ndarray:
    """Spectral interpolation of node values to 2 K_new + 1 nodes (zero-padding)."""
    N_old = p.shape[1]
    ph = np.fft.rfft(p, axis=1)
    N_new = 2 * K_new + 1
    out = np.zeros((p.shape[0], K_new + 1), dtype=complex)
    out[:, : ph.shape[1]] = ph
    return np.fft.irfft(out * (N_new / N_old), n=N_new, axis=1)


def harmonic_balance(model: CrawlerModel, *, tol: float = DEFAULT_TOL, max_iter: int = MAX_NEWTON) -> PeriodicOrbit:
    """The cycle of a long chain by Fourier-Galerkin collocation, cost ~ O(n N log N) per Krylov step.

    Resolution: K is doubled until the truncation estimate (the amplitudes of the top quarter of the
    spectrum, scaled to z and v) is below tol/10. The returned ``error_estimate`` is the larger of
    the last Newton correction and the truncation estimate; the change of the state from the previous
    resolution is recorded as an independent check (``resolution_change``).

    Paper: def:relativeperiodic (x* = c t 1 + p, p periodic), eq:reduced.
    """
    if not model.scalar_stiffness:
        raise IntegrationError(f"harmonic balance for {model.name}: implemented for scalar stiffness A_sh = k I",
                               fix="use method='shooting' for a general A_sh")
    n = model.n
    K = HB_START_K
    hb = _HB(model, K)
    # start: the averaged linear chain's periodic solution (one preconditioner solve from zero)
    p = np.zeros((n, hb.N))
    c = 0.0
    D0 = np.maximum(hb.dF(np.zeros((n, hb.N))), 1e-12)
    R0 = hb.residual(p, c)
    x = _preconditioner(hb, D0)(np.concatenate([-R0.ravel(), [0.0]]))
    p = x[:-1].reshape(n, hb.N)
    c = float(x[-1])
    prev_state = None
    total = {"newton": 0, "krylov": 0}
    change = np.inf
    while True:
        p, c, diag = _hb_newton(hb, p, c, tol=tol, max_iter=max_iter)
        total["newton"] += diag["newton"]
        total["krylov"] += diag["krylov"]
        # truncation estimate in the cycle's coordinates: the amplitudes (2/N |p_q|) of the top
        # quarter of the spectrum, times 2 for z = P p and times w_q for v = p'; with geometric decay
        # the omitted modes are smaller still
        amp = 2.0 * np.abs(np.fft.rfft(p, axis=1)) / hb.N
        top = slice(3 * (K + 1) // 4, K + 1)
        trunc = float(np.max(amp[:, top] * np.maximum(2.0, hb.omega[top])))
        tail = float(np.max(amp[:, top])) / max(float(np.max(amp[:, 1:])), 1e-300)
        state = np.concatenate([apply_P(p[:, 0]), hb.velocity(p, c)[:, 0]])
        if prev_state is not None:
            change = float(np.max(np.abs(state - prev_state)))
        if trunc <= 0.1 * tol:
            break
        if K >= HB_MAX_K:
            raise IntegrationError(f"harmonic balance for {model.name}: spectrum not resolved with {2 * K + 1} "
                                   f"nodes (truncation estimate {trunc:.2g} > {0.1 * tol:g})",
                                   fix="the cycle is not smooth enough for HB; use method='shooting'")
        prev_state = state
        K *= 2
        p = _resample(p, K)
        hb = _HB(model, K)
    err = max(diag["correction"], trunc)
    return PeriodicOrbit(model.name, model.T, state, None, err, total["newton"], "harmonic",
                         details={"nodes": hb.N, "krylov": total["krylov"], "spectral_tail": tail,
                                  "truncation_estimate": trunc, "newton_correction": diag["correction"],
                                  "velocity_drift": c, "bvp_residual": diag["history"][-1],
                                  "resolution_change": change if np.isfinite(change) else None,
                                  # the cycle itself, p at the nodes (shape (n, N)): floquet interpolates
                                  # v*(t) = c + p'(t) from it instead of integrating the state again
                                  "hb_nodes": p})
