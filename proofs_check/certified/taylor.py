"""A rigorous integrator for linear ODEs d' = A(t) d with analytic coefficients, in ball arithmetic.

Over a step [t0, t0 + h] the fundamental matrix Phi(t0 + s, t0) = sum_k Phi_k s^k is computed from
the Taylor coefficients A_k of A(t0 + s) (python-flint's ``arb_series``, rigorous enclosures) by the
recursion Phi_0 = I, Phi_{k+1} = (1/(k+1)) sum_{j<=k} A_j Phi_{k-j}, truncated after order K. The
tail sum_{k>K} Phi_k h^k is bounded by a Cauchy majorant: if |A_ij(tau)| <= M_ij on the complex disc
|tau - t0| <= r and a = ||M||_inf, then ||A_k||_inf <= a r^-k, and by induction on the recursion
||Phi_k||_inf <= c_k, the Taylor coefficients of the solution (1 - s/r)^(-a r) of the scalar majorant
equation y' = a/(1 - s/r) y, y(0) = 1. With rho = h/r and alpha = a r,
    c_k h^k = (alpha)_k / k! rho^k,   and the term ratio (alpha + k)/(k + 1) rho <= q < 1 for k > K,
so the tail is at most c_{K+1} h^{K+1} / (1 - q) in every entry. The bound M_ij is the maximum of
|A_ij| over complex boxes (``acb``) covering the disc; a pole or a non-finite value makes the step
fail loudly rather than pass. Steps are composed by ball matrix products.

Paper: eq:linear, eq:linear_homogeneous (the monodromy matrix whose spectrum th:attractor_viscous
is about).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from flint import acb, arb, arb_mat, arb_series

from proofs_check.certified.arbexpr import BallFn, coefficient_values, compile_ball, working_precision
from proofs_check.errors import IntegrationError

#: boxes per side of the grid covering the square around a Cauchy disc: 4 x 4 boxes keep the
#: overestimate of |A| on the disc to a few per cent for coefficients like sin(2 pi t) at r ~ h
DISC_GRID = 4
#: candidate Cauchy radii, in multiples of the step: the integrator takes the one with the smallest
#: tail bound (a larger radius lowers rho = h/r but raises sup |A| on the disc)
RADIUS_FACTORS = (1.5, 2.0, 3.0, 4.0, 6.0, 8.0)


@dataclass(frozen=True)
class LinearSystem:
    """d' = A(t) d with A given entrywise; ``entries[i][j]`` is a compiled ball function or None (zero).

    Build with :meth:`from_sympy`; ``exprs`` keeps the sympy entries for reports and tests.
    """

    dim: int
    entries: tuple[tuple[BallFn | None, ...], ...]
    constant: tuple[tuple[bool, ...], ...]
    exprs: sp.ImmutableMatrix

    @classmethod
    def from_sympy(cls, matrix: sp.MatrixBase, var: sp.Symbol, *, where: str = "A(t)") -> LinearSystem:
        """Compile a square sympy matrix in ``var`` (whitelisted nodes only, see arbexpr.ALLOWED)."""
        m = sp.ImmutableMatrix(matrix)
        assert m.shape[0] == m.shape[1], m.shape
        d = m.shape[0]
        entries, const = [], []
        for i in range(d):
            row, crow = [], []
            for j in range(d):
                e = m[i, j]
                row.append(None if e == 0 else compile_ball(e, var, where=f"{where}[{i}][{j}]"))
                crow.append(not e.free_symbols)
            entries.append(tuple(row))
            const.append(tuple(crow))
        return cls(d, tuple(entries), tuple(const), m)

    def taylor_matrices(self, t0: arb, order: int) -> list[arb_mat]:
        """Enclosures of the Taylor coefficients A_0..A_order of A(t0 + s), as ball matrices."""
        s = arb_series([t0, 1], prec=order + 1)
        mats = [arb_mat(self.dim, self.dim) for _ in range(order + 1)]
        for i, row in enumerate(self.entries):
            for j, f in enumerate(row):
                if f is None:
                    continue
                coeffs = coefficient_values(f(arb(t0)) if self.constant[i][j] else f(s), order + 1)
                for k, c in enumerate(coeffs):
                    mats[k][i, j] = c
        return mats

    def disc_bound(self, t0: arb, r: arb) -> arb:
        """An upper bound of ||M||_inf, M_ij = sup |A_ij| over the complex disc of radius r about t0.

        The square [t0 - R, t0 + R] x i[-R, R], R = r + rad(t0), which contains the disc around
        every point of the ball t0, is covered by DISC_GRID^2 complex boxes.
        """
        R = arb(r.upper()) + arb(t0.rad())
        w = R / DISC_GRID
        c0 = arb(t0.mid())
        boxes = [acb(c0 - R + (2 * a + 1) * w + arb(0, w.upper()), -R + (2 * b + 1) * w + arb(0, w.upper()))
                 for a in range(DISC_GRID) for b in range(DISC_GRID)]
        norm = arb(0)
        for i, row in enumerate(self.entries):
            total = arb(0)
            for j, f in enumerate(row):
                if f is None:
                    continue
                if self.constant[i][j]:
                    total += arb(abs(f(arb(0))).upper())
                    continue
                sup = arb(0)
                for box in boxes:
                    val = f(box)
                    if not val.is_finite():
                        raise IntegrationError(
                            f"A[{i}][{j}] = {self.exprs[i, j]} is not finite on the complex disc of radius "
                            f"{float(r):.3g} about t = {float(t0.mid()):.6g}: the certified integrator needs "
                            "coefficients analytic near the real axis",
                            fix="use more steps (a smaller disc) or a friction law without poles")
                    sup = arb.max(sup, arb(abs(val).upper()))
                total += sup
            norm = arb.max(norm, total)
        return norm


@dataclass(frozen=True)
class StepReport:
    """Diagnostics of one step: the tail bound added to every entry and the Cauchy radius used."""

    t0: float
    tail: float
    radius: float


def tail_bound(a: arb, r: arb, h: arb, order: int) -> arb:
    """Upper bound of sum_{k > order} (alpha)_k / k! rho^k, alpha = a r, rho = h / r (module docstring).

    Returns +inf (a non-finite ball) when the majorant series does not converge fast enough (q >= 1).
    """
    alpha = a * r
    rho = arb(h.upper()) / r
    K1 = order + 1
    term = alpha.rising(K1) / arb.fac_ui(K1) * rho ** K1
    ratio = (alpha + K1) / (K1 + 1)
    q = rho * arb.max(ratio, arb(1))  # the term ratio is monotone in k, tending to rho; bound it by q
    if not q < 1:
        return arb("inf")
    return arb((term / (1 - q)).upper())


def step_transition(system: LinearSystem, t0: arb, h: arb, order: int) -> tuple[arb_mat, StepReport]:
    """An enclosure of Phi(t0 + h, t0) for d' = A(t) d, with the tail bound used."""
    d = system.dim
    A = system.taylor_matrices(t0, order)
    nonzero = [k for k in range(order + 1) if any(not A[k][i, j].is_zero() for i in range(d) for j in range(d))]
    phi = [_eye(d)]
    for k in range(order):
        acc = arb_mat(d, d)
        for j in nonzero:
            if j > k:
                break
            acc += A[j] * phi[k - j]
        phi.append(acc / (k + 1))
    # Horner evaluation of sum_k Phi_k h^k
    S = phi[order]
    for k in range(order - 1, -1, -1):
        S = S * h + phi[k]
    best, best_r = arb("inf"), arb(0)
    for factor in RADIUS_FACTORS:
        r = arb(h.upper()) * arb(factor)
        tail = tail_bound(system.disc_bound(t0, r), r, h, order)
        if tail.is_finite() and (not best.is_finite() or tail < best):
            best, best_r = tail, r
    if not best.is_finite():
        raise IntegrationError(f"no Cauchy radius gives a convergent tail bound at t = {float(t0.mid()):.6g} with "
                               f"step {float(h.mid()):.3g} and order {order}", fix="use more steps or a higher order")
    err = arb(0, best.upper())
    for i in range(d):
        for j in range(d):
            S[i, j] = S[i, j] + err
    return S, StepReport(float(t0.mid()), float(best.upper()), float(best_r.mid()))


def _eye(d: int) -> arb_mat:
    out = arb_mat(d, d)
    for i in range(d):
        out[i, i] = arb(1)
    return out


def fundamental_matrix(system: LinearSystem, t_start: arb, t_end: arb, *, steps: int, order: int,
                       prec: int | None = None) -> tuple[arb_mat, list[StepReport]]:
    """An enclosure of Phi(t_end, t_start), by ``steps`` equal steps of Taylor order ``order``.

    Paper: eq:linear_homogeneous (with t_start = 0, t_end = T this is the monodromy matrix).
    """
    assert steps >= 1 and order >= 1
    kwargs = {} if prec is None else {"bits": prec}
    with working_precision(**kwargs, cap=order + 1):
        t_start, t_end = arb(t_start), arb(t_end)
        h = (t_end - t_start) / steps
        total = _eye(system.dim)
        reports = []
        for j in range(steps):
            step, rep = step_transition(system, t_start + h * j, h, order)
            total = step * total
            reports.append(rep)
    return total, reports
