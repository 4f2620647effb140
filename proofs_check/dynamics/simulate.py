"""Forward integration of the crawler: a thin, checked wrapper around ``scipy.integrate.solve_ivp``.

Every integration goes through :func:`integrate`, which never ignores ``success``: a failed run raises
:class:`~proofs_check.errors.IntegrationError` with scipy's message, the parameters and a hint. The
variational equations (the monodromy integrated alongside the state) are written with the chain's
structure: ``J Phi`` is computed with ``apply_P``/``apply_PT`` in O(n) per column, never with a dense
(2n-1) x (2n-1) Jacobian, and the trace integral of Liouville's formula rides along as one more state.

Paper: eq:2n_system, eq:reduced, eq:linear (the variational system of eq:reduced), lemma:reconst.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Literal

import numpy as np

if TYPE_CHECKING:  # scipy.integrate costs ~0.5 s to import; the harmonic-balance path never needs it
    from scipy.integrate import OdeSolution

from proofs_check.errors import IntegrationError
from proofs_check.model import CrawlerModel, apply_P, apply_PT

#: DOP853 (8th order explicit RK): the systems are non-stiff for the paper's parameters and the
#: period map is needed to ~1e-12, where a high order pays off
DEFAULT_METHOD = "DOP853"
#: relative/absolute tolerance of every integration unless told: two orders of magnitude above
#: double rounding of one period's ~1e3 steps, so the period map is accurate to ~1e-12
DEFAULT_RTOL = 1e-12
DEFAULT_ATOL = 1e-12

#: tolerance of the monodromy columns in the variational equations: Newton converges quadratically with
#: a Jacobian accurate to ~1e-10, multipliers are needed to ~1e-8 and Liouville's check to 1e-6, while
#: the state itself keeps DEFAULT_RTOL; tightening the columns to 1e-12 costs ~5x more steps
VARIATIONAL_RTOL = 1e-10

Method = Literal["DOP853", "RK45", "Radau", "BDF", "LSODA"]
IMPLICIT_METHODS = ("Radau", "BDF")

#: stiffness ratio T max_{t, v} F_v(t, v) / m (the fastest friction decay, in periods) above which
#: eq:reduced is integrated with Radau: DOP853's stability bound |h lambda| <~ 6 then forces
#: > STIFF_RATIO / 6 ~ 300 steps per period, more than it needs for 1e-12 on the models here, and
#: measured: F = v + 20 tanh(500 v), one period, DOP853 26,858 evaluations (0.65 s) against Radau's
#: 1,779 (0.09 s) with the same result to 1e-15; F = 1000 v: 0.41 s against 0.33 s
STIFF_RATIO = 2000.0
#: velocities on which F_v is sampled for that ratio, in units of the forcing's velocity scale
#: max|L| / T (steep laws such as tanh(v/eps) are steepest at v = 0, which the grid contains)
STIFF_SAMPLE_V = np.linspace(-4.0, 4.0, 161)
STIFF_SAMPLE_T = 8
#: largest reduced system integrated implicitly (Radau factors the (d + d c)-dimensional Jacobian)
STIFF_MAX_D = 2 * 20 - 1

#: |y|_inf at which a forward integration stops as a blow-up: far above every bounded solution of the
#: models here (|y| < 1e3) and far below overflow, so the growth rate can still be measured
BLOWUP_NORM = 1e8
#: right-hand-side evaluations of one integration at most: ~10 s of pure-Python rhs for small n; the
#: paper's runs need far fewer (a period of ex:linear ~1e3); a chattering discontinuous law or a period
#: 1e6 times the oscillation scale needs billions and is stopped here with this limit in the message
MAX_RHS_EVALUATIONS = 500_000


#: right-hand-side evaluations of all the integrations of one command on one model (``verify model``'s
#: prediction: cycle search, horizon, attraction and uniqueness runs), at most: two integrations' worth;
#: the shipped models use 43,000 (ex:linear) to 342,000 (directional-four-block) of it, a stiff or
#: chattering law used to spend one integration's limit in each of ~10 runs (minutes)
MAX_COMMAND_EVALUATIONS = 2 * MAX_RHS_EVALUATIONS

_ACCOUNT: contextvars.ContextVar[list[int] | None] = contextvars.ContextVar("work_account", default=None)


@contextlib.contextmanager
def work_account(total: int = MAX_COMMAND_EVALUATIONS) -> Iterator[list[int]]:
    """Share ``total`` right-hand-side evaluations among the integrations inside (a count of work, so the
    same model stops at the same point on any machine). Yields ``[used]``; an integration started with
    nothing left, or that needs more than is left, raises WorkBudgetSpent naming this budget."""
    account = [0, total]
    token = _ACCOUNT.set(account)
    try:
        yield account
    finally:
        _ACCOUNT.reset(token)


class BlowUp(IntegrationError):
    """The solution left every bound (|y|_inf >= BLOWUP_NORM): no bounded solution from this start.

    ``rate`` is the fitted exponential growth rate (|y| ~ e^{rate t}), ``t`` the time it was reached.
    """

    fix = "the solutions grow without bound: no bounded or periodic solution is reachable from this start"

    def __init__(self, message: str, *, rate: float, t: float) -> None:
        super().__init__(message)
        self.rate = rate
        self.t = t


class WorkBudgetSpent(IntegrationError):
    """An integration needed more than MAX_RHS_EVALUATIONS right-hand-side evaluations."""

    fix = ("the system is too stiff, discontinuous or long for this integrator: shorten the horizon, or check the "
           "friction law (a sign(v) law chatters at v = 0) and the time scales (period against sqrt(m/k))")


class _Stop(Exception):
    pass


def _growth_rate(t: np.ndarray, norms: np.ndarray) -> float:
    """The exponential rate of |y|(t) over the second half of the samples (least squares on log|y|)."""
    ok = norms > 0
    t, norms = t[ok], norms[ok]
    if len(t) < 2 or t[-1] <= t[0]:
        return math.inf
    half = len(t) // 2
    tt, ln = t[half:] if len(t) - half >= 2 else t, np.log(norms[half:] if len(t) - half >= 2 else norms)
    return float(np.polyfit(tt, ln, 1)[0]) if len(tt) >= 2 and tt[-1] > tt[0] else math.inf


@dataclass(frozen=True)
class Trajectory:
    """A computed solution: times ``t`` shape (K,), states ``y`` shape (d, K).

    ``coords`` says which system: "reduced" (y = (z, v), d = 2n-1) or "full" (y = (x, v), d = 2n).
    ``sol`` is scipy's dense output when requested (else None); ``nfev`` counts rhs evaluations.
    """

    t: np.ndarray
    y: np.ndarray
    n: int
    coords: Literal["reduced", "full"]
    nfev: int
    sol: OdeSolution | None = None

    @property
    def z(self) -> np.ndarray:
        """Shape z = P x, shape (n-1, K)."""
        if self.coords == "reduced":
            return self.y[: self.n - 1]
        return apply_P(self.y[: self.n])

    @property
    def v(self) -> np.ndarray:
        """Velocities, shape (n, K)."""
        return self.y[-self.n:]

    @property
    def x(self) -> np.ndarray:
        """Positions, shape (n, K) (full coordinates only)."""
        assert self.coords == "full", "positions need the full system or lemma:reconst"
        return self.y[: self.n]

    @property
    def final(self) -> np.ndarray:
        """The state at the last time, shape (d,)."""
        return self.y[:, -1]


@contextlib.contextmanager
def _charged(account: list[int] | None, used: Callable[[], int]) -> Iterator[None]:
    """Charge an integration's evaluations to the open work account, however it ends."""
    try:
        yield
    finally:
        if account is not None:
            account[0] += used()


def integrate(fun: Callable[[float, np.ndarray], np.ndarray], y0: np.ndarray, t_span: tuple[float, float], *,
              what: str, method: Method = DEFAULT_METHOD, rtol: float | np.ndarray = DEFAULT_RTOL,
              atol: float | np.ndarray = DEFAULT_ATOL,
              t_eval: np.ndarray | None = None, dense_output: bool = False, max_step: float = np.inf,
              max_evaluations: int = MAX_RHS_EVALUATIONS, max_norm_components: int | None = None,
              scale: float = 1.0, jac: Callable | None = None):
    """``solve_ivp`` that raises on failure; ``what`` names the computation in the error message.

    Bounded work: more than ``max_evaluations`` right-hand-side evaluations raise WorkBudgetSpent; a
    state with |y|_inf >= BLOWUP_NORM * max(1, scale, |y0|_inf) (over the first ``max_norm_components``
    components, default all; ``scale`` is the size of the forcing) raises BlowUp with the fitted growth rate; a right-hand side that cannot be evaluated (a friction
    law undefined where the solution goes) raises IntegrationError. Implicit methods (Radau, BDF)
    take a scalar tolerance (the smallest given) and ``jac``, the Jacobian of ``fun`` (may be
    approximate: it only drives their Newton iteration).
    """
    from scipy.integrate import solve_ivp  # deferred: see the TYPE_CHECKING import above

    y0 = np.asarray(y0, dtype=float)
    if not np.all(np.isfinite(y0)):
        raise IntegrationError(f"{what}: initial state is not finite ({y0[:6]}...)",
                               fix="start from a finite state")
    calls = 0
    account = _ACCOUNT.get()
    shared = account is not None and account[1] - account[0] < max_evaluations
    if account is not None:
        max_evaluations = min(max_evaluations, account[1] - account[0])
        if max_evaluations <= 0:
            raise WorkBudgetSpent(f"{what}: not started, the {account[1]} right-hand-side evaluations of this "
                                  "command's integrations were spent")
    # growth history (t, |y|_inf) sampled along the way, for the rate of a blow-up
    hist_t: list[float] = []
    hist_n: list[float] = []
    blown: list[float] = []
    norm_of = slice(None) if max_norm_components is None else slice(0, max_norm_components)
    bound = BLOWUP_NORM * max(1.0, float(scale), float(np.max(np.abs(y0[norm_of]))) if y0.size else 1.0)

    def counted(t, y):
        nonlocal calls
        calls += 1
        if calls > max_evaluations:
            raise _Stop("budget")
        if calls % 16 == 1:
            size = float(np.max(np.abs(y[norm_of])))
            hist_t.append(float(t))
            hist_n.append(size)
            if size >= bound:
                blown.append(float(t))
                raise _Stop("blowup")
        return fun(t, y)

    extra = {}
    if method in IMPLICIT_METHODS:
        # scipy's Radau/BDF accept only a scalar rtol
        rtol, atol = float(np.min(rtol)), float(np.min(atol))
        if jac is not None:
            extra["jac"] = jac
    with np.errstate(over="raise", invalid="raise", divide="raise"), _charged(account, lambda: calls):
        try:
            res = solve_ivp(counted, t_span, y0, method=method, rtol=rtol, atol=atol, t_eval=t_eval,
                            dense_output=dense_output, max_step=max_step, **extra)
        except FloatingPointError as exc:
            raise IntegrationError(f"{what}: overflow or invalid value on t in {t_span} ({exc}); method {method}, "
                                   f"rtol {np.min(rtol):g}, atol {np.min(atol):g}") from exc
        except (ZeroDivisionError, OverflowError, ValueError) as exc:
            raise IntegrationError(f"{what}: the right-hand side cannot be evaluated ({type(exc).__name__}: {exc}) "
                                   f"on t in {t_span}", fix="the friction law is not defined at the states reached "
                                   "(hyp:A1): start elsewhere or change the law") from exc
        except _Stop as stop:
            if str(stop) == "blowup":
                rate = _growth_rate(np.array(hist_t), np.array(hist_n))
                raise BlowUp(f"{what}: the solution grows without bound, |y| reached {bound:.3g} at t = "
                             f"{blown[0]:.6g}; it grows like e^({rate:.4g} t)", rate=rate, t=blown[0]) from None
            limit = (f"the {account[1]} of this command's integrations" if shared and account is not None else
                     "the limit of one integration")
            raise WorkBudgetSpent(f"{what}: more than {max_evaluations} right-hand-side evaluations ({limit}) before "
                                  f"t = {hist_t[-1] if hist_t else t_span[0]:.6g} of {t_span}") from None
    if not res.success:
        t_fail = res.t[-1] if res.t.size else t_span[0]
        raise IntegrationError(f"{what}: solve_ivp failed at t = {t_fail:.6g} of {t_span}: {res.message} "
                               f"(method {method}, rtol {np.min(rtol):g}, atol {np.min(atol):g}, {res.nfev} evaluations)")
    if not np.all(np.isfinite(res.y)):
        raise IntegrationError(f"{what}: the solution became non-finite on {t_span} (method {method})")
    return res


def simulate(model: CrawlerModel, y0: np.ndarray, t_span: tuple[float, float], *,
             coords: Literal["reduced", "full"] = "reduced", method: Method = DEFAULT_METHOD,
             rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL, t_eval: np.ndarray | None = None,
             dense_output: bool = False, scale: float = 1.0) -> Trajectory:
    """Integrate eq:reduced (``coords="reduced"``, y0 = (z, v)) or eq:2n_system (y0 = (x, v)).

    Bounded work (see :func:`integrate`): BlowUp past BLOWUP_NORM * max(1, ``scale``, |y0|), WorkBudgetSpent
    past MAX_RHS_EVALUATIONS.

    Paper: eq:reduced, eq:2n_system.
    """
    rhs = fast_reduced_rhs(model) if coords == "reduced" else model.full_rhs
    expect = 2 * model.n - (1 if coords == "reduced" else 0)
    y0 = np.asarray(y0, dtype=float)
    if y0.shape != (expect,):
        raise IntegrationError(f"initial state has shape {y0.shape}; the {coords} system of {model.name} needs "
                               f"({expect},)", fix="give (z, v) for reduced, (x, v) for full coordinates")
    res = integrate(rhs, y0, t_span, what=f"{coords} system of {model.name}", method=method, rtol=rtol,
                    atol=atol, t_eval=t_eval, dense_output=dense_output, scale=scale)
    return Trajectory(t=res.t, y=res.y, n=model.n, coords=coords, nfev=res.nfev, sol=res.sol)


# ---------------------------------------------------------------------------------------------------
# variational equations


#: largest n for which the viscous coefficients are lambdified as one vector (one call per time
#: instead of one per friction group); beyond it the per-group path of the model is as fast
VISCOUS_VECTOR_MAX_N = 64


@lru_cache(maxsize=128)
def viscous_coefficients(model: CrawlerModel) -> Callable[[float], np.ndarray]:
    """t -> (mu_1(t), ..., mu_n(t)) for a viscous model (eq:viscous), as one lambdified function.

    The hot path of the linear case: F(t, v) = mu(t) v and F_v = mu(t), so one evaluation of mu gives
    both; pinned to ``model.dF`` by tests/test_simulate.py.
    """
    assert is_linear(model)
    if model.n > VISCOUS_VECTOR_MAX_N:
        zero = np.zeros(model.n)
        return lambda t: model.dF(t, zero)
    import sympy as sp  # sympy is loaded with the model anyway

    from proofs_check.symbols import T as T_SYM
    from proofs_check.symbols import V as V_SYM

    # dF/dv of a viscous law is mu(t) as it stands: no simplify (viscous_coefficient's, for printing),
    # which costs milliseconds a law and loads sympy.physics.units (0.1 s) into every `verify cycle`
    fn = sp.lambdify(T_SYM, [sp.diff(law.expr, V_SYM) for law in model.friction], modules="numpy")
    return lambda t: np.array(fn(t), dtype=float)


@lru_cache(maxsize=128)
def stiffness_ratio(model: CrawlerModel) -> float:
    """T max F_v(t, v) / m over a sample grid: the fastest friction decay rate times the period.

    Sampled at STIFF_SAMPLE_T times and velocities STIFF_SAMPLE_V * (1 + max|L| / T); an estimate to
    choose the integrator, not a bound.
    """
    Ts = model.T
    scale = 1.0 + float(np.max(np.abs(model.L(0.0)))) / Ts
    v = STIFF_SAMPLE_V * scale
    worst = 0.0
    for law, m in dict.fromkeys(zip(model.friction, model.m.tolist())):
        for t in np.linspace(0.0, Ts, STIFF_SAMPLE_T, endpoint=False):
            with np.errstate(all="ignore"):
                dv = np.asarray(law.dv(float(t), v), dtype=float)
            if np.any(np.isfinite(dv)):
                worst = max(worst, float(np.nanmax(np.abs(dv))) / m)
    return worst * Ts


def integration_method(model: CrawlerModel) -> Method:
    """Radau for stiff short chains (:data:`STIFF_RATIO`), else DOP853 (:data:`DEFAULT_METHOD`)."""
    if 2 * model.n - 1 <= STIFF_MAX_D and stiffness_ratio(model) > STIFF_RATIO:
        return "Radau"
    return DEFAULT_METHOD


def reduced_jacobian_fn(model: CrawlerModel) -> Callable[[float, np.ndarray], np.ndarray] | None:
    """``jac`` for :func:`integrate` of eq:reduced with ``integration_method(model)`` (None if explicit)."""
    return model.reduced_jacobian if integration_method(model) in IMPLICIT_METHODS else None


def fast_reduced_rhs(model: CrawlerModel) -> Callable[[float, np.ndarray], np.ndarray]:
    """eq:reduced's right-hand side, with the viscous shortcut F = mu(t) v where it applies."""
    if not is_linear(model):
        return model.reduced_rhs
    mu = viscous_coefficients(model)
    n = model.n
    inv_m = 1.0 / model.m

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        v = y[n - 1:]
        out = np.empty(2 * n - 1)
        out[: n - 1] = v[1:] - v[:-1]
        out[n - 1:] = -(mu(t) * v + model.elastic_force(y[: n - 1], t)) * inv_m
        return out

    return rhs


@lru_cache(maxsize=128)
def is_linear(model: CrawlerModel) -> bool:
    """True when every friction law is viscous (eq:viscous), so eq:reduced is affine (eq:linear).

    Cached per model: the test is a sympy simplification (milliseconds), the callers are hot loops.
    Each distinct law is tested once, by :func:`law_is_viscous` (bounded work).
    """
    return all(law_is_viscous(law) for law in dict.fromkeys(model.friction))


@lru_cache(maxsize=128)
def is_time_invariant_linear(model: CrawlerModel) -> bool:
    """True when every law is viscous with a constant coefficient (F_i = mu_i v): eq:reduced is then
    y' = J y + b(t) with J constant, and Phi(T) = expm(J T) exactly."""
    if not is_linear(model):
        return False
    import sympy as sp

    from proofs_check.symbols import T as T_SYM
    from proofs_check.symbols import V as V_SYM
    return all(T_SYM not in sp.diff(law.expr, V_SYM).free_symbols for law in dict.fromkeys(model.friction))


#: relative accuracy of scipy's expm (Pade with scaling and squaring: a few ulps of |Phi| per entry)
EXPM_ACCURACY = 1e-14


def constant_jacobian(model: CrawlerModel) -> np.ndarray:
    """J of eq:reduced for a time-invariant viscous model (dense, shape (2n-1, 2n-1))."""
    assert is_time_invariant_linear(model)
    return model.reduced_jacobian(0.0, np.zeros(2 * model.n - 1))


def lti_monodromy(model: CrawlerModel) -> VariationalResult:
    """Phi(T) = expm(J T) and int_0^T tr J = T tr J of a time-invariant viscous model, without
    integration (``final`` is the state from eta0 = 0, phi_T(0), integrated: the forcing is not
    constant). Exact up to expm's rounding even where the variational equations lose the smallest
    multipliers (strong damping).

    Paper: eq:linear, eq:linear_homogeneous.
    """
    import scipy.linalg as sla

    J = constant_jacobian(model)
    d = J.shape[0]
    res = integrate(fast_reduced_rhs(model), np.zeros(d), (0.0, model.T), what=f"period map of {model.name}",
                    method=integration_method(model), jac=reduced_jacobian_fn(model))
    return VariationalResult(final=res.y[:, -1], monodromy=sla.expm(J * model.T),
                             trace_integral=float(np.trace(J)) * model.T, nfev=res.nfev, entry_accuracy=EXPM_ACCURACY)


#: ``FrictionLaw.is_viscous`` (a sympy simplify, unbounded on large laws) is only asked for laws up
#: to this many operations; a larger law is viscous only if its second v-derivative vanishes structurally
VISCOUS_SIMPLIFY_MAX_OPS = 60


def law_is_viscous(law) -> bool:
    """F = mu(t) v (eq:viscous), decided with bounded work: structural zeros of d^2F/dv^2 and F(t, 0)
    first, ``law.is_viscous`` (simplify) only for small laws; False means "not shown viscous"."""
    import sympy as sp

    from proofs_check.symbols import V as V_SYM

    d2 = sp.diff(law.expr, V_SYM, 2)
    f0 = law.expr.subs(V_SYM, 0)
    if d2 == 0 and f0 == 0:
        return True
    if sp.count_ops(law.expr) > VISCOUS_SIMPLIFY_MAX_OPS:
        return False
    return law.is_viscous


def apply_reduced_jacobian(model: CrawlerModel, t: float, v: np.ndarray, W: np.ndarray,
                           d: np.ndarray | None = None) -> np.ndarray:
    """J(t) W for the Jacobian of eq:reduced at velocities v, W shape (2n-1, c): O(n c) for scalar k.

    J = [[0, P], [-M^{-1} P^T A_sh, -M^{-1} diag F_v(t, v)]] (eq:linear for viscous laws); ``d`` is
    F_v(t, v) when the caller has it already.
    """
    n = model.n
    Wz, Wv = W[: n - 1], W[n - 1:]
    d = model.dF(t, v) if d is None else d
    dv = -(apply_PT(model.apply_Ash(Wz)) + d[:, None] * Wv) / model.m[:, None]
    return np.concatenate([apply_P(Wv), dv])


def apply_full_jacobian(model: CrawlerModel, t: float, v: np.ndarray, W: np.ndarray,
                        d: np.ndarray | None = None) -> np.ndarray:
    """J(t) W for the Jacobian of eq:2n_system, W shape (2n, c)."""
    n = model.n
    Wx, Wv = W[:n], W[n:]
    d = model.dF(t, v) if d is None else d
    dv = -(apply_PT(model.apply_Ash(apply_P(Wx))) + d[:, None] * Wv) / model.m[:, None]
    return np.concatenate([Wv, dv])


#: tolerance of Liouville's check |log|det Phi(T)| - int_0^T tr A~| (see floquet.liouville_check): the
#: monodromy's columns carry ~1e-10 relative integration error, which moves log|det| by ~d * 1e-10 *
#: cond; 1e-6 leaves orders of margin for the models here, while a wrong Jacobian moves it by O(1)
LIOUVILLE_ATOL = 1e-6


def liouville_tolerance(trace_integral: float) -> float:
    """Allowed |log|det Phi(T)| - int tr A~|: LIOUVILLE_ATOL, scaled up by |int tr A~| when that is > 1.

    Strong damping makes Phi's columns as small as e^{int tr A~}; their absolute integration error
    (atol) is then a large relative one and log|det| loses digits in proportion. A wrong Jacobian still
    moves the discrepancy by O(|int tr A~|), far above 1e-6 of it.
    """
    return LIOUVILLE_ATOL * max(1.0, abs(trace_integral))


@dataclass(frozen=True)
class Liouville:
    """log|det Phi(T)| against int_0^T tr A~ (Liouville's formula), and whether they agree.

    ``informative`` False: det Phi(T) is below what the monodromy's entries resolve, so log|det Phi|
    carries an error (``sensitivity``, first order) larger than the tolerance and the check can
    neither confirm nor refute the monodromy in double precision; ``reason`` says so, and ``ok`` is
    True in the sense that no inconsistency was found (the check was skipped, not passed).
    """

    log_det: float
    trace_integral: float
    discrepancy: float
    ok: bool
    informative: bool = True
    sensitivity: float = 0.0
    reason: str = ""

    def to_dict(self) -> dict:
        out = {"log_abs_det": self.log_det, "trace_integral": self.trace_integral,
               "discrepancy": self.discrepancy, "tolerance": liouville_tolerance(self.trace_integral), "ok": self.ok}
        if not self.informative:
            out["skipped"] = self.reason
        return out


def liouville_check(monodromy: np.ndarray, trace_integral: float, *, what: str = "monodromy",
                    entry_accuracy: float = VARIATIONAL_RTOL) -> Liouville:
    """Compare log|det Phi| with int tr A~; raise IntegrationError when they disagree and the
    comparison is informative.

    ``entry_accuracy``: the relative accuracy of Phi's entries (of max |Phi_ij|, the integration
    tolerance of the columns). To first order a perturbation dPhi moves log|det Phi| by
    tr(Phi^{-1} dPhi), at most d |Phi^{-1}|_2 |dPhi|_max; when that exceeds the tolerance (strong
    damping: the smallest multipliers sit at the entries' rounding, e.g. det Phi ~ e^-75) the check is
    skipped with the reason instead of discarding a correct monodromy.

    Paper: eq:linear_homogeneous (Liouville's formula).
    """
    d = monodromy.shape[0]
    sign, logdet = np.linalg.slogdet(monodromy)
    disc = abs(float(logdet) - trace_integral) if sign != 0 else float("inf")
    tol = liouville_tolerance(trace_integral)
    sv = np.linalg.svd(monodromy, compute_uv=False)
    scale = max(1.0, float(np.max(np.abs(monodromy))))
    sens = d * entry_accuracy * scale / float(sv[-1]) if sv[-1] > 0 else float("inf")
    if not sens <= tol:
        reason = (f"Liouville's check skipped: det Phi(T) = e^({trace_integral:.4g}) is below what the monodromy's "
                  f"entries resolve (smallest singular value {float(sv[-1]):.2g} against entry accuracy "
                  f"{entry_accuracy * scale:.1g}, so log|det Phi(T)| is uncertain by ~{sens:.2g} > {tol:.2g}); it "
                  "cannot be informative in double precision")
        return Liouville(float(logdet), trace_integral, disc, True, False, sens, reason)
    if not disc <= tol:
        raise IntegrationError(f"{what}: Liouville's formula fails, log|det Phi(T)| = {logdet:.12g} but "
                               f"int_0^T tr A~ = {trace_integral:.12g} (difference {disc:.3g} > {tol:.3g})",
                               fix="the monodromy is inaccurate: tighten the integration tolerance")
    return Liouville(float(logdet), trace_integral, disc, True, True, sens)


@dataclass(frozen=True)
class VariationalResult:
    """The state at t0 + T and the monodromy Phi(T) (d x c), with int_0^T tr J dt (Liouville)."""

    final: np.ndarray
    monodromy: np.ndarray
    trace_integral: float
    nfev: int
    #: relative accuracy of the monodromy's entries (the columns' integration tolerance, or expm's)
    entry_accuracy: float = VARIATIONAL_RTOL

    def liouville(self, what: str) -> Liouville:
        """Liouville's check of a full (square) monodromy (:func:`liouville_check`)."""
        assert self.monodromy.shape[0] == self.monodromy.shape[1], "Liouville needs the full monodromy"
        return liouville_check(self.monodromy, self.trace_integral, what=what, entry_accuracy=self.entry_accuracy)


def integrate_variational(model: CrawlerModel, y0: np.ndarray, T: float, *,
                          coords: Literal["reduced", "full"] = "reduced", directions: np.ndarray | None = None,
                          method: Method | None = None, rtol: float = DEFAULT_RTOL,
                          atol: float = DEFAULT_ATOL, var_rtol: float = VARIATIONAL_RTOL) -> VariationalResult:
    """Integrate the state with the variational equations dW/dt = J(t, y(t)) W over [0, T].

    ``directions`` (shape (d, c), default the identity) are the initial columns of W; the trace of J,
    -sum_i F_i,v(t, v_i)/m_i (the same in both coordinates), is integrated as one extra component so
    that Liouville's formula det Phi(T) = exp(int_0^T tr J) can be checked on every monodromy.
    ``method`` None: :func:`integration_method` (Radau for stiff short chains, with the
    block-diagonal Jacobian diag(J, J (x) I_c, 0), which neglects only the second-order term).

    Paper: eq:linear, eq:linear_homogeneous.
    """
    n = model.n
    d = 2 * n - (1 if coords == "reduced" else 0)
    W0 = np.eye(d) if directions is None else np.asarray(directions, dtype=float).reshape(d, -1)
    c = W0.shape[1]
    m = model.m
    inv_m = 1.0 / m
    out = np.empty(d + d * c + 1)
    nz = n - 1 if coords == "reduced" else n
    # viscous laws (eq:viscous): F = F_v v, which saves the friction evaluations on the hot path
    linear = is_linear(model)
    mu = viscous_coefficients(model) if linear else None

    def fun(t: float, Y: np.ndarray) -> np.ndarray:
        # written out (not rhs + jac) because for short chains numpy's per-call overhead is the cost
        v = Y[d - n: d]
        W = Y[d: d + d * c].reshape(d, c)
        dF = mu(t) if linear else model.dF(t, v)
        if coords == "reduced":
            zdot = v[1:] - v[:-1]
            Wz = W[:nz]
        else:
            zdot = v
            Wz = apply_P(W[:nz])
        shape = Y[: n - 1] if coords == "reduced" else Y[1:n] - Y[: n - 1]
        out[:nz] = zdot
        F = dF * v if linear else model.F(t, v)
        out[nz:d] = -(F + model.elastic_force(shape, t)) * inv_m
        Wv = W[nz:]
        dW = np.empty_like(W)
        dW[:nz] = apply_P(Wv) if coords == "reduced" else Wv
        dW[nz:] = -(apply_PT(model.apply_Ash(Wz)) + dF[:, None] * Wv) * inv_m[:, None]
        out[d: d + d * c] = dW.ravel()
        out[-1] = -float(np.sum(dF * inv_m))
        return out.copy()

    Y0 = np.concatenate([np.asarray(y0, float), W0.ravel(), [0.0]])
    # per-component tolerances: the state at rtol/atol, the monodromy columns at var_rtol
    tol_vec = np.concatenate([np.full(d, 1.0), np.full(d * c, 0.0), [1.0]])
    rt = np.where(tol_vec > 0, rtol, max(var_rtol, rtol))
    at = np.where(tol_vec > 0, atol, max(var_rtol, atol))
    if method is None:
        method = integration_method(model) if coords == "reduced" else DEFAULT_METHOD
    jac = None
    if method in IMPLICIT_METHODS:
        from scipy import sparse

        def jac(t: float, Y: np.ndarray):
            J = model.reduced_jacobian(t, Y[:d])
            return sparse.block_diag([J, sparse.kron(J, sparse.eye(c)), sparse.csr_matrix((1, 1))], format="csc")
    res = integrate(fun, Y0, (0.0, T), what=f"variational equations of {model.name}", method=method,
                    rtol=rt, atol=at, max_norm_components=d, jac=jac)
    YT = res.y[:, -1]
    return VariationalResult(final=YT[:d], monodromy=YT[d: d + d * c].reshape(d, c),
                             trace_integral=float(YT[-1]), nfev=res.nfev, entry_accuracy=max(var_rtol, rtol))
