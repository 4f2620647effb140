"""The crawler of Section 2 as data: :class:`CrawlerModel`, validated on construction, and its reduced system.

M x'' + F(t, x') + A x - l(t) = 0 with A = P^T A_sh P and l(t) = P^T A_sh L(t) (eq:Aenergy). The
reduced system in the shape z = P x and the velocities v is eq:reduced; the reconstruction of x from
(z, v) is lemma:reconst, with geometric phase g = int_0^T v_1 dt (eq:reconstruction).

The sympy forms are the definitions; the numeric right-hand sides are written by hand on the hot path
(O(n) per evaluation, no dense n x n matrix for scalar stiffness) and pinned to the lambdified sympy
forms by ``tests/test_model.py``. The rest lengths are checked by :mod:`.rest_lengths`.

Paper: eq:massmatrix, hyp:A5, eq:Aenergy, eq:2n_system, eq:reduced, lemma:reconst, eq:reconstruction.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import sympy as sp

from proofs_check.errors import ModelError
from proofs_check.expressions import ExpressionList
from proofs_check.friction import FrictionLaw
from proofs_check.model.rest_lengths import _check_periodic, _check_periodic_family
from proofs_check.symbols import I_SYM, N_SYM, T, V

#: relative tolerance of the positive-definiteness test of A_sh: min eig > PD_RTOL * max |eig|;
#: far above rounding of eigvalsh (~1e-15 relative), far below any physically meaningful stiffness
PD_RTOL = 1e-12
#: largest n for which sympy matrices of the model are built on request (they are O(n^2))
SYMBOLIC_MAX_N = 60


def projection_matrix(n: int) -> sp.ImmutableMatrix:
    """P in R^{(n-1) x n}, (P x)_i = x_{i+1} - x_i (Section 2)."""
    return sp.ImmutableMatrix(n - 1, n, lambda i, j: -1 if j == i else (1 if j == i + 1 else 0))


def apply_P(x: np.ndarray) -> np.ndarray:
    """P x along the first axis: x shape (n, ...) -> shape (n-1, ...)."""
    return x[1:] - x[:-1]


def apply_PT(y: np.ndarray) -> np.ndarray:
    """P^T y along the first axis: y shape (n-1, ...) -> shape (n, ...)."""
    zeros = np.zeros((1,) + y.shape[1:])
    return np.concatenate([zeros, y]) - np.concatenate([y, zeros])


@dataclass(frozen=True)
class InitialState:
    """Initial positions and velocities x(0), v(0), each shape (n,)."""

    x: tuple[float, ...]
    v: tuple[float, ...]


@dataclass(frozen=True)
class CrawlerModel:
    """A crawler of Section 2, validated on construction.

    Parameters
    ----------
    name: label used in reports.
    period: T > 0, the period of the actuation (hyp:A1, hyp:A5).
    masses: m_1..m_n > 0 (eq:massmatrix), sympy constants.
    stiffness: A_sh, a sympy constant k (meaning k I_{n-1}) or an (n-1) x (n-1) symmetric positive
        definite sympy matrix (hyp:A5).
    friction: n friction laws F_i(t, v).
    rest_lengths: L_1..L_{n-1}, T-periodic sympy expressions in t; or leave empty and give
        ``rest_length_template``, an expression in t, i, n for L_i (large chains).
    initial: optional initial state for simulations and figures.
    """

    name: str
    period: sp.Expr
    masses: tuple[sp.Expr, ...]
    stiffness: sp.Expr | sp.ImmutableMatrix
    friction: tuple[FrictionLaw, ...]
    rest_lengths: tuple[sp.Expr, ...] = ()
    rest_length_template: sp.Expr | None = None
    initial: InitialState | None = None
    description: str = ""
    _num: dict = field(init=False, repr=False, compare=False, default_factory=dict)
    _validation: dict = field(init=False, repr=False, compare=False, default_factory=dict)

    # ------------------------------------------------------------------ validation
    def __post_init__(self) -> None:
        n = len(self.masses)
        if n < 2:
            raise ModelError(f"masses has {n} entr{'y' if n == 1 else 'ies'}: a crawler needs n >= 2 blocks (Section 2)")
        for i, m in enumerate(self.masses):
            val = _constant_value(m, f"masses[{i}]")
            if not val > 0:
                raise ModelError(f"masses[{i}] = {m}: masses must be > 0 (eq:massmatrix)")
        per = _constant_value(self.period, "period")
        if not per > 0:
            raise ModelError(f"period = {self.period}: the period T must be > 0 (hyp:A1)")
        if len(self.friction) != n:
            raise ModelError(f"friction has {len(self.friction)} laws for {n} blocks: give n laws or one for all (hyp:A1)")
        self._validate_stiffness(n)
        self._validate_rest_lengths(n, per)
        if self.initial is not None:
            for key in ("x", "v"):
                vals = getattr(self.initial, key)
                if len(vals) != n:
                    raise ModelError(f"initial.{key} has {len(vals)} entries for {n} blocks: give n values")
                if not all(np.isfinite(vals)):
                    raise ModelError(f"initial.{key} = {list(vals)}: values must be finite numbers")

    def _validate_stiffness(self, n: int) -> None:
        k = self.stiffness
        if isinstance(k, sp.MatrixBase):
            if k.shape != (n - 1, n - 1):
                raise ModelError(f"stiffness is {k.shape[0]}x{k.shape[1]} for {n} blocks: A_sh must be "
                                 f"{n - 1}x{n - 1} (hyp:A5)")
            arr = np.array([[_constant_value(k[i, j], f"stiffness[{i}][{j}]") for j in range(n - 1)]
                            for i in range(n - 1)])
            for i in range(n - 1):
                for j in range(i + 1, n - 1):
                    d = k[i, j] - k[j, i]
                    # numbers compare exactly; only symbolic constants (pi, sqrt 2) need simplify
                    if d != 0 and (d.is_Number or sp.simplify(d) != 0):
                        raise ModelError(f"stiffness[{i}][{j}] = {k[i, j]} but stiffness[{j}][{i}] = {k[j, i]}: "
                                         "A_sh must be symmetric (hyp:A5)")
            eig = np.linalg.eigvalsh(arr)
            if not eig[0] > PD_RTOL * max(1.0, float(np.max(np.abs(eig)))):
                raise ModelError(f"stiffness has smallest eigenvalue {eig[0]:.6g}: A_sh must be positive "
                                 "definite (hyp:A5)")
        else:
            val = _constant_value(k, "stiffness")
            if not val > 0:
                raise ModelError(f"stiffness = {k}: a scalar stiffness k (A_sh = k I) must be > 0 (hyp:A5)")

    def _validate_rest_lengths(self, n: int, period: float) -> None:
        if self.rest_length_template is not None:
            if self.rest_lengths:
                raise ModelError("give rest_lengths as a list or as one template in i, not both")
            extra = self.rest_length_template.free_symbols - {T, I_SYM, N_SYM}
            if extra:
                raise ModelError(f"rest_lengths template uses {sorted(map(str, extra))}: only t, i, n are allowed")
            sym_check = self.rest_length_template.subs(N_SYM, n)
            how = _check_periodic(sym_check, self.period, period, "rest_lengths (template)", index=True,
                                  n_links=n - 1)
            self._validation["rest_lengths (template)"] = how
            return
        if len(self.rest_lengths) != n - 1:
            raise ModelError(f"rest_lengths has {len(self.rest_lengths)} entries for {n} blocks: give n-1 = {n - 1} "
                             "expressions in t (hyp:A5)")
        if isinstance(self.rest_lengths, ExpressionList):
            # families of generated per-link lists: decided once per family, members one by one only
            # where the family's frequency test does not settle them
            for fam in self.rest_lengths.families:
                extra = fam.template.free_symbols - {T, *fam.params}
                if extra:
                    i = int(fam.members[0])
                    raise ModelError(f"rest_lengths[{i}] = {self.rest_lengths[i]} uses {sorted(map(str, extra))}: "
                                     "rest lengths depend on t only")
                for i, how in _check_periodic_family(fam, self.period, period).items():
                    self._validation[f"rest_lengths[{i}]"] = how
            items = self.rest_lengths.singles.items()
        else:
            items = enumerate(self.rest_lengths)
        for i, L in items:
            extra = sp.sympify(L).free_symbols - {T}
            if extra:
                raise ModelError(f"rest_lengths[{i}] = {L} uses {sorted(map(str, extra))}: rest lengths depend on t only")
            self._validation[f"rest_lengths[{i}]"] = _check_periodic(L, self.period, period, f"rest_lengths[{i}]")

    @property
    def validation(self) -> dict[str, str]:
        """How the load-time checks were decided, by field: e.g. ``{"rest_lengths[0]": "T-periodic:
        frequency test; bounded: no pole possible"}`` (for the evidence of hyp:A5)."""
        return dict(self._validation)

    # ------------------------------------------------------------------ basic data
    @property
    def n(self) -> int:
        """Number of blocks."""
        return len(self.masses)

    @property
    def scalar_stiffness(self) -> bool:
        """True when A_sh = k I_{n-1}."""
        return not isinstance(self.stiffness, sp.MatrixBase)

    @cached_property
    def rest_length_exprs(self) -> tuple[sp.Expr, ...]:
        """L_1(t)..L_{n-1}(t) as sympy expressions."""
        if self.rest_length_template is None:
            return tuple(sp.sympify(L) for L in self.rest_lengths)
        return tuple(self.rest_length_template.subs({I_SYM: i, N_SYM: self.n}) for i in range(1, self.n))

    def stiffness_matrix(self) -> sp.ImmutableMatrix:
        """A_sh as an (n-1) x (n-1) sympy matrix."""
        self._require_symbolic_size()
        if self.scalar_stiffness:
            return sp.ImmutableMatrix(self.stiffness * sp.eye(self.n - 1))
        return sp.ImmutableMatrix(self.stiffness)

    def mass_matrix(self) -> sp.ImmutableMatrix:
        """M = diag(m_1, ..., m_n) (eq:massmatrix)."""
        return sp.ImmutableMatrix(sp.diag(*self.masses))

    def elasticity_matrix(self) -> sp.ImmutableMatrix:
        """A = P^T A_sh P (Section 2)."""
        P = projection_matrix(self.n)
        return sp.ImmutableMatrix(P.T * self.stiffness_matrix() * P)

    def load(self) -> sp.ImmutableMatrix:
        """l(t) = P^T A_sh L(t), shape (n, 1) (eq:Aenergy)."""
        P = projection_matrix(self.n)
        return sp.ImmutableMatrix(P.T * self.stiffness_matrix() * sp.Matrix(self.rest_length_exprs))

    def elastic_energy(self, x: sp.Matrix) -> sp.Expr:
        """E(t, x) = 1/2 <A_sh (P x - L), P x - L> (hyp:A5)."""
        d = projection_matrix(self.n) * x - sp.Matrix(self.rest_length_exprs)
        return sp.Rational(1, 2) * (d.T * self.stiffness_matrix() * d)[0, 0]

    def friction_vector(self, v: sp.Matrix) -> sp.Matrix:
        """F(t, v) = (F_1(t, v_1), ..., F_n(t, v_n)) as sympy."""
        return sp.Matrix([law.expr.subs(V, v[i]) for i, law in enumerate(self.friction)])

    def full_system(self) -> tuple[sp.Matrix, sp.Matrix]:
        """eq:2n_system: the state (x, v) as symbols and the right-hand side Phi(t, x, v)."""
        n = self.n
        x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
        v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
        Minv = self.mass_matrix().inv()
        vdot = -Minv * self.friction_vector(v) - Minv * self.elasticity_matrix() * x + Minv * self.load()
        return sp.Matrix.vstack(x, v), sp.Matrix.vstack(v, vdot)

    def reduced_system(self) -> tuple[sp.Matrix, sp.Matrix]:
        """eq:reduced: the state (z, v) as symbols and the right-hand side."""
        n = self.n
        z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
        v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
        P = projection_matrix(n)
        Minv = self.mass_matrix().inv()
        vdot = -Minv * (self.friction_vector(v) + P.T * self.stiffness_matrix() * z - self.load())
        return sp.Matrix.vstack(z, v), sp.Matrix.vstack(P * v, vdot)

    def _require_symbolic_size(self) -> None:
        if self.n > SYMBOLIC_MAX_N:
            raise ModelError(f"n = {self.n}: symbolic matrices are built for n <= {SYMBOLIC_MAX_N} only; "
                             "use the numeric methods")

    # ------------------------------------------------------------------ numerics
    @cached_property
    def m(self) -> np.ndarray:
        """Masses, shape (n,)."""
        return np.array([float(m) for m in self.masses])

    @cached_property
    def T(self) -> float:
        """The period as a float."""
        return float(self.period)

    @cached_property
    def k_scalar(self) -> float | None:
        """k when A_sh = k I, else None."""
        return float(self.stiffness) if self.scalar_stiffness else None

    @cached_property
    def Ash(self) -> np.ndarray:
        """A_sh as a dense array, shape (n-1, n-1) (avoid for large chains: use apply_Ash)."""
        if self.scalar_stiffness:
            return float(self.stiffness) * np.eye(self.n - 1)
        return np.array(self.stiffness.evalf(), dtype=float)

    def apply_Ash(self, z: np.ndarray) -> np.ndarray:
        """A_sh z along the first axis."""
        if self.scalar_stiffness:
            return self.k_scalar * z
        return self.Ash @ z

    def __getstate__(self) -> dict:
        """The state a pickle carries (to a worker process): the definition and the cheap caches,
        without the compiled rest lengths, which do not pickle and are rebuilt on first use."""
        state = dict(self.__dict__)
        state.pop("_L_fn", None)
        return state

    @cached_property
    def _L_fn(self):
        if isinstance(self.rest_lengths, ExpressionList):
            return self.rest_lengths.numeric((T,))
        if self.rest_length_template is not None:
            fn = sp.lambdify((T, I_SYM, N_SYM), self.rest_length_template, modules="numpy")
            idx = np.arange(1, self.n, dtype=float)
            n = float(self.n)
            return lambda t: np.broadcast_to(np.asarray(fn(t, idx, n), dtype=float), idx.shape)
        fn = sp.lambdify(T, list(self.rest_length_exprs), modules="numpy")
        return lambda t: np.asarray(fn(t), dtype=float)

    def L(self, t: float) -> np.ndarray:
        """Rest lengths L(t), shape (n-1,)."""
        return self._L_fn(t)

    def ell(self, t: float) -> np.ndarray:
        """l(t) = P^T A_sh L(t), shape (n,) (eq:Aenergy)."""
        return apply_PT(self.apply_Ash(self.L(t)))

    @cached_property
    def _friction_groups(self) -> list[tuple[FrictionLaw, np.ndarray]]:
        groups: dict[sp.Expr, list[int]] = {}
        laws: dict[sp.Expr, FrictionLaw] = {}
        for i, law in enumerate(self.friction):
            groups.setdefault(law.expr, []).append(i)
            laws.setdefault(law.expr, law)
        return [(laws[e], np.array(idx)) for e, idx in groups.items()]

    def F(self, t: float, v: np.ndarray) -> np.ndarray:
        """F(t, v), shape (n,) (or (n, ...) for stacked velocities)."""
        if len(self._friction_groups) == 1:
            return self._friction_groups[0][0](t, v)
        out = np.empty_like(v, dtype=float)
        for law, idx in self._friction_groups:
            out[idx] = law(t, v[idx])
        return out

    def dF(self, t: float, v: np.ndarray) -> np.ndarray:
        """The diagonal of dF/dv(t, v), shape (n,)."""
        if len(self._friction_groups) == 1:
            return self._friction_groups[0][0].dv(t, v)
        out = np.empty_like(v, dtype=float)
        for law, idx in self._friction_groups:
            out[idx] = law.dv(t, v[idx])
        return out

    def elastic_force(self, z: np.ndarray, t: float) -> np.ndarray:
        """P^T A_sh (z - L(t)) = A x - l(t), shape (n,)."""
        return apply_PT(self.apply_Ash(z - self.L(t)))

    def full_rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """eq:2n_system with y = (x, v), shape (2n,)."""
        n = self.n
        x, v = y[:n], y[n:]
        vdot = -(self.F(t, v) + self.elastic_force(apply_P(x), t)) / self.m
        return np.concatenate([v, vdot])

    def reduced_rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """eq:reduced with y = (z, v), shape (2n-1,)."""
        n = self.n
        z, v = y[: n - 1], y[n - 1:]
        vdot = -(self.F(t, v) + self.elastic_force(z, t)) / self.m
        return np.concatenate([apply_P(v), vdot])

    def reduced_jacobian(self, t: float, y: np.ndarray) -> np.ndarray:
        """d(reduced_rhs)/dy, dense, shape (2n-1, 2n-1); for small and medium n."""
        n = self.n
        v = y[n - 1:]
        J = np.zeros((2 * n - 1, 2 * n - 1))
        Pm = np.array(projection_matrix(n), dtype=float)
        J[: n - 1, n - 1:] = Pm
        J[n - 1:, : n - 1] = -(Pm.T @ self.Ash) / self.m[:, None]
        J[n - 1:, n - 1:] = np.diag(-self.dF(t, v) / self.m)
        return J

    # ------------------------------------------------------------------ state maps
    def reduce(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(x, v) -> (z, v) = (P x, v), the quotient by translations (Section 3)."""
        return np.concatenate([apply_P(np.asarray(x, float)), np.asarray(v, float)])

    def initial_reduced(self) -> np.ndarray:
        """The model's initial state in reduced coordinates, shape (2n-1,)."""
        if self.initial is None:
            return np.zeros(2 * self.n - 1)
        return self.reduce(np.array(self.initial.x), np.array(self.initial.v))


def reconstruct(t: np.ndarray, z: np.ndarray, v1: np.ndarray, x1_0: float = 0.0) -> np.ndarray:
    """Positions x(t) from a reduced trajectory (lemma:reconst).

    x_1(t) = x_1(0) + int_0^t v_1, x_i = x_{i-1} + z_{i-1}. ``t`` shape (K,), ``z`` shape (n-1, K),
    ``v1`` shape (K,); returns shape (n, K). The integral is the cumulative trapezoid rule, so its
    error is O(h^2) in the sampling step; pass dense samples (or integrate x_1 with the ODE).
    """
    from scipy.integrate import cumulative_trapezoid
    x1 = x1_0 + cumulative_trapezoid(v1, t, initial=0.0)
    return np.vstack([x1, x1 + np.cumsum(z, axis=0)])


def _constant_value(expr: object, where: str) -> float:
    """A finite float from a sympy constant, or a ModelError naming the field."""
    if isinstance(expr, (sp.Integer, sp.Rational, sp.Float, int, float)) and not isinstance(expr, bool):
        val = float(expr)  # the common case (a model file's numbers): no evalf, O(1) per entry of a long chain
        if np.isfinite(val):
            return val
    try:
        e = sp.sympify(expr)
    except (sp.SympifyError, TypeError) as exc:  # pragma: no cover - callers pass sympy objects
        raise ModelError(f"{where} = {expr!r}: not a number") from exc
    if e.free_symbols:
        raise ModelError(f"{where} = {e}: must be a constant, but depends on {sorted(map(str, e.free_symbols))}")
    try:
        val = complex(e.evalf())
    except (OverflowError, ValueError, TypeError) as exc:  # a constant too large for a float
        raise ModelError(f"{where} = {str(e)[:60]}: must be a finite real number below 1e308") from exc
    if val.imag != 0 or not np.isfinite(val.real):
        raise ModelError(f"{where} = {e}: must be a finite real number")
    return val.real
