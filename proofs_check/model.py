"""The crawler of Section 2: n blocks on a line, active elastic links, friction; its reduced system.

M x'' + F(t, x') + A x - l(t) = 0 with A = P^T A_sh P and l(t) = P^T A_sh L(t) (eq:Aenergy). The
reduced system in the shape z = P x and the velocities v is eq:reduced; the reconstruction of x from
(z, v) is lemma:reconst, with geometric phase g = int_0^T v_1 dt (eq:reconstruction).

The sympy forms are the definitions; the numeric right-hand sides are written by hand on the hot path
(O(n) per evaluation, no dense n x n matrix for scalar stiffness) and pinned to the lambdified sympy
forms by ``tests/test_model.py``.

Paper: eq:massmatrix, hyp:A5, eq:Aenergy, eq:2n_system, eq:reduced, lemma:reconst, eq:reconstruction.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import sympy as sp

from proofs_check.errors import ModelError
from proofs_check.expressions import ExpressionFamily, ExpressionList
from proofs_check.friction import FrictionLaw
from proofs_check.symbols import I_SYM, N_SYM, T, V

#: relative tolerance of the positive-definiteness test of A_sh: min eig > PD_RTOL * max |eig|;
#: far above rounding of eigvalsh (~1e-15 relative), far below any physically meaningful stiffness
PD_RTOL = 1e-12
#: points of the grid on which periodicity is checked when sympy cannot decide it
PERIODICITY_GRID = 97
#: tolerance of that grid check, relative to the size of the function (double rounding of trig
#: functions of arguments up to ~1e3 is ~1e-13; a real aperiodicity is many orders larger)
PERIODICITY_RTOL = 1e-9
#: largest n for which sympy matrices of the model are built on request (they are O(n^2))
SYMBOLIC_MAX_N = 60
#: the budget of sympy's periodicity decision (expand, then simplify): larger expressions go to the
#: frequency test and the grid. simplify of (sin t + cos t)**100 or of ten nested sin does not finish
#: in minutes; every rest length in models/ and in the tests is well inside these limits
#: - tree nodes
PERIODIC_SYMBOLIC_MAX_NODES = 150
#: - integer power of a non-atomic base (expand makes O(p^k) terms of a k-term base to the power p)
PERIODIC_SYMBOLIC_MAX_POWER = 8
#: - nesting of functions (simplify tries rewrites at every level: exponential in the depth)
PERIODIC_SYMBOLIC_MAX_NESTING = 3
#: points per period on which a possible pole (tan, a negative power, log) of a rest length is
#: looked for: a sign change or a zero of the denominator between two points is a pole
POLE_GRID = 1025
#: |denominator| below this fraction of its largest value on the grid counts as a zero (a double
#: zero such as sin(2 pi t)**2 touches 0 without changing sign; rounding gives ~1e-32 there)
POLE_RTOL = 1e-12
#: links of a rest-length template evaluated at once (memory: chunk x grid doubles, ~8 MB)
TEMPLATE_CHUNK = 1024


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


def _check_periodic(expr: sp.Expr, period: sp.Expr, per: float, where: str, index: bool = False,
                    n_links: int = 3) -> str:
    """Raise unless L is T-periodic and bounded (hyp:A5); return how that was decided.

    Periodicity, by the first method that decides: the frequency test (every ``t`` sits in a sin,
    cos or tan whose argument is a t + b with a T an integer multiple of the function's period:
    sufficient, and linear in the size), sympy (``expand``, then ``simplify``, only within the
    PERIODIC_SYMBOLIC_* budget), and a grid of PERIODICITY_GRID points. A template in the link index
    ``i`` is evaluated on EVERY link i = 1..n-1 (vectorised), so a division by zero at one link is
    found. Boundedness: see :func:`_check_bounded`.

    Paper: hyp:A5 (L T-periodic, L in L^infinity).
    """
    expr = sp.sympify(expr)
    how = "frequency test" if _periodic_by_frequencies(expr, period) else None
    if how is None and _within_symbolic_budget(expr):
        diff = expr.subs(T, T + period) - expr
        # expand first: it distributes 2 pi (t + T)/T inside cos/sin, whose auto-evaluation then drops
        # whole periods; that decides trigonometric polynomials in well under a millisecond
        expanded = sp.expand(diff)
        if expanded == 0:
            how = "sympy"
        elif expanded.is_Number:
            # decided symbolically: L(t + T) - L(t) is a nonzero constant (e.g. a drift c t)
            raise ModelError(f"{where} = {expr} is not T-periodic with T = {period}: L(t+T) - L(t) = {expanded} "
                             "(decided by sympy) (hyp:A5)")
        else:
            try:
                if sp.simplify(sp.expand_trig(diff)) == 0 or sp.simplify(diff) == 0:
                    how = "sympy"
            except Exception:  # noqa: BLE001 - sympy may fail to simplify exotic input; the grid decides then
                pass
    links = np.arange(1, n_links + 1, dtype=float) if index else None
    parts = _singular_parts(expr)
    if how is None or parts:
        # without tan, log or negative/fractional powers L is finite and real everywhere (and on every
        # link); otherwise it is evaluated, which finds a division by zero at one link of a template
        _grid_check(expr, per, where, links, periodic_known=how is not None, period=period)
    bounded = _check_bounded(expr, per, where, links, parts)
    return f"T-periodic: {how or 'grid'}{' (every link)' if index else ''}; bounded: {bounded}"


def _periodic_by_frequencies(expr: sp.Expr, period: sp.Expr) -> bool:
    """True when every occurrence of t is inside sin/cos/tan(a t + b) with a T / (2 pi) (pi for tan)
    an integer: then expr(t + T) = expr(t) whatever surrounds those functions (a sufficient test)."""
    if T not in expr.free_symbols:
        return True
    stack = [expr]
    while stack:
        node = stack.pop()
        if T not in node.free_symbols:
            continue
        if isinstance(node, (sp.sin, sp.cos, sp.tan)):
            arg = node.args[0]
            a = sp.diff(arg, T)
            if T in a.free_symbols:
                return False
            base = sp.pi if isinstance(node, sp.tan) else 2 * sp.pi
            if (a * period / base).is_integer is not True:
                return False
            continue
        if node == T or not node.args:
            return False
        stack.extend(node.args)
    return True


def _check_periodic_family(fam: ExpressionFamily, period: sp.Expr, per: float) -> dict[int, str]:
    """:func:`_check_periodic` for every member of a family of rest lengths, mostly at once.

    The frequency test runs on the template: each frequency a(p) of t (inside sin, cos, tan) gives
    q(p) = a T / (2 pi) (pi for tan), decided EXACTLY (sympy, exact literals) once per distinct value
    of the literals q depends on; a template without tan, log or non-integer/negative powers has no
    pole, and the members are evaluated on the grid of PERIODICITY_GRID points (one vectorised call)
    to see that they are finite. Members not settled so (t outside a trig function, a possible pole,
    a frequency that is not a multiple) are checked one by one by :func:`_check_periodic`, whose
    errors name them. Returns how each member was decided.

    Paper: hyp:A5.
    """
    n_mem = len(fam.members)
    settled = np.ones(n_mem, dtype=bool)
    if _singular_parts(fam.template):
        settled[:] = False
    freqs = []
    for node in sp.preorder_traversal(fam.template):
        if isinstance(node, (sp.sin, sp.cos, sp.tan)) and T in node.free_symbols:
            a = sp.diff(node.args[0], T)
            if T in a.free_symbols:
                settled[:] = False
                break
            freqs.append(a * period / (sp.pi if isinstance(node, sp.tan) else 2 * sp.pi))
    if not _t_only_in_trig(fam.template):
        settled[:] = False
    for q in freqs if settled.any() else ():
        used = [k for k, p in enumerate(fam.params) if p in q.free_symbols]
        verdict: dict[tuple, bool] = {}
        for j in range(n_mem):
            if not settled[j]:
                continue
            key = tuple(fam.exact[j][k] for k in used)
            if key not in verdict:
                val = q.xreplace({fam.params[k]: sp.Rational(v.numerator, v.denominator) for k, v in zip(used, key)})
                verdict[key] = bool(val.is_integer)
            settled[j] = verdict[key]
    if settled.any():
        ts = np.linspace(0.0, per, PERIODICITY_GRID)
        fn = fam.numeric((T,))
        with np.errstate(all="ignore"):
            vals = np.stack([fn(t) for t in ts])
        settled &= np.all(np.isfinite(vals), axis=0)
    out = {}
    how_family = "T-periodic: frequency test (family of one template); bounded: no pole possible (structural)"
    for j, i in enumerate(fam.members.tolist()):
        if settled[j]:
            out[i] = how_family
        else:
            out[i] = _check_periodic(fam.member(j), period, per, f"rest_lengths[{i}]")
    return out


def _t_only_in_trig(expr: sp.Expr) -> bool:
    """True when every occurrence of t is inside a sin, cos or tan (the frequency test's structure)."""
    stack = [expr]
    while stack:
        node = stack.pop()
        if T not in node.free_symbols or isinstance(node, (sp.sin, sp.cos, sp.tan)):
            continue
        if node == T or not node.args:
            return False
        stack.extend(node.args)
    return True


def _within_symbolic_budget(expr: sp.Expr) -> bool:
    """True when sympy's expand/simplify may decide periodicity in bounded time (the PERIODIC_SYMBOLIC_*
    limits: tree size, integer powers of non-atomic bases, nesting of functions)."""
    nodes = 0
    stack: list[tuple[sp.Basic, int]] = [(expr, 0)]
    while stack:
        node, nesting = stack.pop()
        nodes += 1
        if nodes > PERIODIC_SYMBOLIC_MAX_NODES:
            return False
        if node.is_Pow and node.exp.is_Number and not node.base.is_Atom and abs(node.exp) > PERIODIC_SYMBOLIC_MAX_POWER:
            return False
        if isinstance(node, sp.Function):
            nesting += 1
            if nesting > PERIODIC_SYMBOLIC_MAX_NESTING:
                return False
        stack.extend((a, nesting) for a in node.args)
    return True


def _evaluate(expr: sp.Expr, ts: np.ndarray, links: np.ndarray | None) -> np.ndarray:
    """expr on the grid ts (shape (K,)), or on ts x links (shape (K, len(links))) for a template."""
    if links is None:
        fn = sp.lambdify(T, expr, modules="numpy")
        with np.errstate(all="ignore"):
            return np.broadcast_to(np.asarray(fn(ts), dtype=complex), ts.shape)
    fn = sp.lambdify((T, I_SYM), expr, modules="numpy")
    with np.errstate(all="ignore"):
        return np.broadcast_to(np.asarray(fn(ts[:, None], links[None, :]), dtype=complex), (ts.size, links.size))


def _chunks(links: np.ndarray | None):
    if links is None:
        yield None
        return
    for k in range(0, links.size, TEMPLATE_CHUNK):
        yield links[k:k + TEMPLATE_CHUNK]


def _link_text(links: np.ndarray | None, col: int) -> str:
    return "" if links is None else f" on link i = {int(links[col])}"


def _grid_check(expr: sp.Expr, per: float, where: str, links: np.ndarray | None, *, periodic_known: bool,
                period: sp.Expr) -> None:
    """Finite and real on a grid of [0, T] (every link of a template); T-periodic there unless known."""
    ts = np.linspace(0.0, per, PERIODICITY_GRID)
    for chunk in _chunks(links):
        a = _evaluate(expr, ts, chunk)
        b = None if periodic_known else _evaluate(expr, ts + per, chunk)
        for vals in (a, b):
            if vals is None:
                continue
            bad = ~np.isfinite(vals)
            if bad.any():
                k = np.argwhere(bad)[0]
                t0 = float(ts[k[0]]) + (per if vals is b else 0.0)
                raise ModelError(f"{where} = {expr} is not defined (or not finite) at t = {t0:.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: rest lengths must be "
                                 "bounded, L in L^infinity (hyp:A5)")
            if np.any(np.abs(vals.imag) > PERIODICITY_RTOL * (1.0 + np.abs(vals.real))):
                k = np.argwhere(np.abs(vals.imag) > PERIODICITY_RTOL * (1.0 + np.abs(vals.real)))[0]
                raise ModelError(f"{where} = {expr} is not real at t = {float(ts[k[0]]):.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: rest lengths are real "
                                 "lengths (hyp:A5)")
        if b is None:
            continue
        gap_all = np.abs(a - b)
        scale = 1.0 + np.max(np.abs(a), axis=0)
        rel = gap_all / scale
        if np.max(rel) > PERIODICITY_RTOL:
            k = np.unravel_index(int(np.argmax(rel)), rel.shape)
            link = _link_text(chunk, k[1]) if chunk is not None else ""
            raise ModelError(f"{where} = {expr} is not T-periodic with T = {period}: L(t+T) - L(t) = "
                             f"{float(gap_all[k]):.3g} at t = {float(ts[k[0]]):.4g}{link} (decided on a grid of "
                             f"{PERIODICITY_GRID} points) (hyp:A5)")


def _singular_parts(expr: sp.Expr) -> list[tuple[sp.Expr, str]]:
    """The subexpressions where expr can blow up or leave the reals, as (g, kind): a pole where g = 0
    (negative powers, tan via cos, log), not real where g < 0 (fractional powers, log)."""
    out = []
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.tan):
            out.append((sp.cos(node.args[0]), "pole"))
        elif isinstance(node, sp.log):
            out.append((node.args[0], "pole+real"))
        elif node.is_Pow and node.base.free_symbols:
            e = node.exp
            kind = ("pole" if e.is_negative else "") + ("" if e.is_integer else "+real")
            if kind:
                out.append((node.base, kind.lstrip("+")))
    return [(g, k) for g, k in out if g.free_symbols & {T, I_SYM}]


def _check_bounded(expr: sp.Expr, per: float, where: str, links: np.ndarray | None,
                   parts: list[tuple[sp.Expr, str]]) -> str:
    """Raise when L has a pole or leaves the reals on [0, T] (hyp:A5 asks L in L^infinity).

    Structural first: without tan, log, negative or fractional powers, L is a composition of
    functions continuous on R, hence bounded on the period. Otherwise each denominator g is
    evaluated on POLE_GRID points (every link of a template): a sign change, or |g| below
    POLE_RTOL max |g|, is a pole (a zero of a continuous g, by the intermediate value theorem).
    """
    if not parts:
        return "no pole possible (structural)"
    ts = np.linspace(0.0, per, POLE_GRID)
    for g, kind in parts:
        for chunk in _chunks(links):
            vals = _evaluate(g, ts, chunk)
            re = vals.real if vals.ndim == 2 else vals.real[:, None]
            bad_imag = np.abs(vals.imag) > 0
            bad_imag = bad_imag if bad_imag.ndim == 2 else bad_imag[:, None]
            if "real" in kind and (np.any(re < 0) or np.any(bad_imag)):
                k = np.argwhere((re < 0) | bad_imag)[0]
                raise ModelError(f"{where} = {expr} is not real at t = {float(ts[k[0]]):.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}: {g} < 0 there; rest "
                                 "lengths are real (hyp:A5)")
            if "pole" not in kind:
                continue
            scale = np.max(np.abs(np.where(np.isfinite(re), re, 0.0)), axis=0)
            near = (np.abs(re) <= POLE_RTOL * scale) | ~np.isfinite(re)
            flips = np.zeros_like(near)
            flips[:-1] = np.sign(re[:-1]) * np.sign(re[1:]) < 0
            hit = near | flips
            if hit.any():
                k = np.argwhere(hit)[0]
                t0 = float(ts[k[0]]) if near[tuple(k)] else 0.5 * float(ts[k[0]] + ts[k[0] + 1])
                raise ModelError(f"{where} = {expr} is unbounded: {g} vanishes near t = {t0:.4g}"
                                 f"{_link_text(chunk, k[1]) if chunk is not None else ''}, a pole; rest lengths "
                                 "must be bounded, L in L^infinity (hyp:A5)")
    return f"no pole found on a grid of {POLE_GRID} points"
