"""Hypothesis strategies for the objects of the paper: friction laws, stiffness matrices, crawlers.

Every strategy *builds* a valid value from drawn parameters (no ``filter``/``assume``), so each
draw succeeds and shrinks towards simple parameters. All numbers are small rationals and all time
dependence is a trigonometric polynomial of period T, so sympy stays fast (a drawn model is built
in a few milliseconds) and symbolic checks on drawn values are exact.

Usable outside the test suite::

    from hypothesis import given
    from proofs_check.strategies import crawler_models

    @given(crawler_models(max_n=4))
    def test_my_property(model): ...

Paper: hyp:A1-hyp:A5 (what the drawn laws and models satisfy), hyp:stiffbody (stiff_models, in its
corrected form C_f < 4 k (1 - cos(pi/n)); the printed pi/(n-1) rests on the misprinted eigenvalues
of P P^T, stmt:eig-PPT).
"""

from __future__ import annotations

import math

import sympy as sp
from hypothesis import strategies as st

from proofs_check.friction import FrictionLaw, directional, linear_cubic, saturating, smooth_dry, viscous
from proofs_check.model import CrawlerModel, InitialState
from proofs_check.symbols import T, V

__all__ = [
    "periods", "time_coefficients", "friction_laws_with_constant", "friction_laws",
    "lipschitz_friction_laws", "non_monotone_friction_laws", "stiffness_matrices", "rest_lengths",
    "masses", "crawler_models", "viscous_models", "stiff_models_with_lipschitz", "stiff_models",
]

Law = FrictionLaw
#: the families of friction_laws_with_constant, each satisfying (A1)-(A4)
MONOTONE_KINDS = ("viscous", "cubic", "tanh", "directional")
#: periods drawn by default: integers, a fraction, and an irrational one (2 pi: sympy must still
#: decide periodicity of cos(j t) exactly)
PERIODS = (sp.Integer(1), sp.Integer(2), sp.Rational(1, 2), 2 * sp.pi)


def _rationals(lo: int, hi: int, den: int) -> st.SearchStrategy[sp.Rational]:
    """k/den for integers lo <= k <= hi (shrinks towards lo)."""
    return st.integers(lo, hi).map(lambda k: sp.Rational(k, den))


def periods() -> st.SearchStrategy[sp.Expr]:
    """A period T > 0 (hyp:A1)."""
    return st.sampled_from(PERIODS)


def _omega(period: sp.Expr) -> sp.Expr:
    return 2 * sp.pi / sp.sympify(period)


def _abc(draw, period: sp.Expr, max_a: int) -> tuple[sp.Expr, sp.Rational, sp.Rational]:
    """(mu, a, |b|) for mu(t) = a + b sin(2 pi t/T), a in 1/10..max_a/10, b = a p/10 with |p| <= 9."""
    a = draw(_rationals(1, max_a, 10))
    b = a * sp.Rational(draw(st.integers(-9, 9)), 10)
    mu = a + b * sp.sin(_omega(period) * T) if b != 0 else a
    return mu, a, abs(b)


@st.composite
def time_coefficients(draw, period: sp.Expr = sp.Integer(1), max_a: int = 50) -> tuple[sp.Expr, sp.Rational]:
    """mu(t) = a + b sin(2 pi t / T) with a > |b| >= 0, and its minimum a - |b| > 0 (eq:viscous).

    ``a`` ranges over 1/10..max_a/10 and b = a p/10 with |p| <= 9, so min mu >= a/10 >= 1/100.
    """
    mu, a, b = _abc(draw, period, max_a)
    return mu, a - b


def _monotone_law(draw, kind: str, period: sp.Expr, small: bool) -> tuple[FrictionLaw, sp.Rational, sp.Rational | None]:
    """(law, mu_hat, C_f): the law, its best (A4) constant, its global Lipschitz constant (None if unbounded)."""
    max_a = 20 if small else 50
    if kind == "directional":
        fwd = draw(_rationals(1, max_a, 10))
        bwd = draw(_rationals(1, max_a, 10))
        # ((a+b)/2) v + ((a-b)/2)|v|: slope a for v > 0, b for v < 0 (friction.directional)
        return directional(fwd, bwd), min(fwd, bwd), max(fwd, bwd)
    mu, a, b = _abc(draw, period, max_a)
    mu_hat, mu_max = a - b, a + b
    if kind == "viscous":
        return viscous(mu), mu_hat, mu_max
    if kind == "cubic":
        c = draw(_rationals(0, 20, 10))
        # d/dv = mu(t) + 3 c v^2 >= mu(t): inf over v is at v = 0; not globally Lipschitz if c > 0
        return linear_cubic(mu, c), mu_hat, (mu_max if c == 0 else None)
    if kind == "tanh":
        s = draw(_rationals(0, 10 if small else 20, 10))
        eps = draw(st.sampled_from([sp.Rational(1, 2), sp.Integer(1), sp.Integer(2)] if small
                                   else [sp.Rational(1, 10), sp.Rational(1, 2), sp.Integer(1)]))
        # d/dv = mu(t) + (s/eps) sech^2(v/eps): inf mu_hat approached as |v| -> oo, sup at v = 0
        return saturating(mu, s, eps), mu_hat, mu_max + s / eps
    raise AssertionError(kind)


@st.composite
def friction_laws_with_constant(draw, period: sp.Expr = sp.Integer(1),
                                kinds: tuple[str, ...] = MONOTONE_KINDS) -> tuple[FrictionLaw, sp.Rational]:
    """A friction law satisfying (A1)-(A4) and its strong-monotonicity constant mu_hat.

    Families: time-dependent viscous mu(t) v with mu = a + b sin(2 pi t/T), a > |b| >= 0; linear +
    cubic mu(t) v + c v^3, c >= 0; linear + saturation mu(t) v + s tanh(v/eps), s >= 0; directional
    (slope a forward, b backward). ``mu_hat`` is the best constant, inf_{t,v} dF/dv (attained or
    approached), so (F(t,v) - F(t,w))(v - w) >= mu_hat (v - w)^2 and no larger constant works.

    Paper: hyp:A1, hyp:A2, hyp:A3, hyp:A4.
    """
    kind = draw(st.sampled_from(kinds))
    law, mu_hat, _ = _monotone_law(draw, kind, period, small=False)
    return law, mu_hat


def friction_laws(period: sp.Expr = sp.Integer(1), kinds: tuple[str, ...] = MONOTONE_KINDS) -> st.SearchStrategy[FrictionLaw]:
    """A friction law satisfying (A1)-(A4) (see friction_laws_with_constant)."""
    return friction_laws_with_constant(period, kinds).map(lambda pair: pair[0])


@st.composite
def lipschitz_friction_laws(draw, period: sp.Expr = sp.Integer(1)) -> tuple[FrictionLaw, sp.Rational, sp.Rational]:
    """A globally Lipschitz law satisfying (A1)-(A4): (law, mu_hat, C_f), C_f = sup |dF/dv| exactly.

    Moderate parameters (C_f <= ~7), so stiff chains built around it stay mildly stiff.
    Paper: hyp:stiffbody (C_f), cor:contrazione_lip.
    """
    kind = draw(st.sampled_from(("viscous", "tanh", "directional")))
    law, mu_hat, lip = _monotone_law(draw, kind, period, small=True)
    assert lip is not None
    return law, mu_hat, lip


@st.composite
def non_monotone_friction_laws(draw) -> FrictionLaw:
    """A law satisfying (A1)-(A3) but violating (A4): no mu_hat > 0 works.

    Bounded laws s atan(v), s tanh(v/eps) and the law of ex:resonance (dF/dv -> 0 as |v| -> oo,
    though <F(v), v> >= 0, i.e. hyp:Dfric holds), and laws with a negative-slope window near v = 0,
    mu v - s atan(v) with s > mu (slope mu - s < 0 at 0) and v^3 - c v; these two also violate
    hyp:Dfric near v = 0 (F(v) v < 0 there).
    """
    kind = draw(st.sampled_from(("atan", "tanh", "smooth_dry", "stribeck", "cubic_dip")))
    s = draw(_rationals(1, 30, 10))
    if kind == "atan":
        return FrictionLaw(s * sp.atan(V), name="bounded atan")
    if kind == "tanh":
        eps = draw(st.sampled_from([sp.Rational(1, 10), sp.Rational(1, 2), sp.Integer(1)]))
        return FrictionLaw(s * sp.tanh(V / eps), name="bounded tanh")
    if kind == "smooth_dry":
        return smooth_dry()
    if kind == "stribeck":
        mu = s * draw(_rationals(1, 9, 10))  # mu < s: negative slope mu - s at v = 0
        return FrictionLaw(mu * V - s * sp.atan(V), name="negative-slope window")
    return FrictionLaw(V**3 - s * V, name="cubic with a dip")


@st.composite
def stiffness_matrices(draw, n: int, min_eigenvalue: sp.Rational | None = None) -> sp.Expr | sp.ImmutableMatrix:
    """A_sh for n blocks: a scalar k (A_sh = k I), a diagonal of link constants, or L L^T + eps I.

    ``n`` is the number of blocks, so matrices are (n-1) x (n-1); entries are small rationals. With
    ``min_eigenvalue`` the smallest eigenvalue is >= it (k >= it, every link constant >= it, eps >= it).

    Paper: hyp:A5.
    """
    size = n - 1
    floor = sp.Rational(1, 2) if min_eigenvalue is None else sp.nsimplify(min_eigenvalue)
    extra = draw(_rationals(0, 40, 10))  # headroom above the floor
    shape = draw(st.sampled_from(("scalar", "diagonal", "cholesky")))
    if shape == "scalar":
        return floor + extra
    if shape == "diagonal":
        ks = [floor + draw(_rationals(0, 40, 10)) for _ in range(size)]
        return sp.ImmutableMatrix(sp.diag(*ks))
    # L lower triangular with entries in {-3/2, ..., 3/2}: L L^T is PSD, + eps I makes min eig >= eps
    entries = draw(st.lists(_rationals(-3, 3, 2), min_size=size * (size + 1) // 2,
                            max_size=size * (size + 1) // 2))
    it = iter(entries)
    L = sp.Matrix(size, size, lambda i, j: next(it) if j <= i else 0)
    return sp.ImmutableMatrix(L * L.T + (floor + extra) * sp.eye(size))


@st.composite
def rest_lengths(draw, n: int, period: sp.Expr = sp.Integer(1), max_harmonic: int = 2) -> tuple[sp.Expr, ...]:
    """n-1 rest lengths L_i(t), trigonometric polynomials of period T with small rational coefficients.

    L_i(t) = c_0 + sum_{j=1..J} (a_j cos(2 pi j t/T) + b_j sin(2 pi j t/T)), J <= max_harmonic.
    Paper: hyp:A5.
    """
    w = _omega(period)
    coeff = _rationals(-10, 10, 10)
    out = []
    for _ in range(n - 1):
        expr = draw(coeff)
        for j in range(1, draw(st.integers(0, max_harmonic)) + 1):
            expr += draw(coeff) * sp.cos(j * w * T) + draw(coeff) * sp.sin(j * w * T)
        out.append(sp.sympify(expr))
    return tuple(out)


@st.composite
def masses(draw, n: int, equal: bool | None = None) -> tuple[sp.Rational, ...]:
    """n positive masses in 1/2..3 (eq:massmatrix); all equal when ``equal`` is True."""
    mass = _rationals(2, 12, 4)
    if equal is None:
        equal = draw(st.booleans())
    if equal:
        return (draw(mass),) * n
    return tuple(draw(mass) for _ in range(n))


@st.composite
def _initial_states(draw, n: int) -> InitialState | None:
    small = st.integers(-20, 20).map(lambda k: k / 10)
    if not draw(st.booleans()):
        return None
    return InitialState(x=tuple(draw(small) for _ in range(n)), v=tuple(draw(small) for _ in range(n)))


@st.composite
def crawler_models(draw, min_n: int = 2, max_n: int = 8, equal_masses: bool | None = None) -> CrawlerModel:
    """A crawler satisfying (A1)-(A5): masses, A_sh, T-periodic rest lengths, monotone friction.

    Friction is one law for all blocks or one drawn law per block (exercising both numeric paths).
    Paper: Section 2 (eq:massmatrix, hyp:A1-hyp:A5).
    """
    n = draw(st.integers(min_n, max_n))
    period = draw(periods())
    if draw(st.booleans()):
        friction = (draw(friction_laws(period)),) * n
    else:
        friction = tuple(draw(friction_laws(period)) for _ in range(n))
    return CrawlerModel(name=f"drawn n={n}", period=period, masses=draw(masses(n, equal_masses)),
                        stiffness=draw(stiffness_matrices(n)), friction=friction,
                        rest_lengths=draw(rest_lengths(n, period)), initial=draw(_initial_states(n)))


@st.composite
def viscous_models(draw, min_n: int = 2, max_n: int = 8) -> CrawlerModel:
    """A crawler with time-dependent viscous friction mu_i(t) v, min mu_i > 0 (eq:viscous, hyp:A4)."""
    n = draw(st.integers(min_n, max_n))
    period = draw(periods())
    laws = tuple(viscous(draw(time_coefficients(period))[0]) for _ in range(n))
    return CrawlerModel(name=f"drawn viscous n={n}", period=period, masses=draw(masses(n)),
                        stiffness=draw(stiffness_matrices(n)), friction=laws,
                        rest_lengths=draw(rest_lengths(n, period)), initial=draw(_initial_states(n)))


def stiff_bound(k: float, n: int) -> float:
    """4 k (1 - cos(pi/n)) = 2 k lambda_min(P P^T): the corrected bound of hyp:stiffbody."""
    return 4.0 * k * (1.0 - math.cos(math.pi / n))


@st.composite
def stiff_models_with_lipschitz(draw, min_n: int = 2, max_n: int = 8) -> tuple[CrawlerModel, sp.Rational]:
    """A crawler satisfying hyp:stiffbody (corrected) and the Lipschitz constant C_f of its law.

    Equal masses, one globally Lipschitz law f for every block, and A_sh with smallest eigenvalue
    k >= k_floor where 4 k_floor (1 - cos(pi/n)) = (1 + margin) C_f, margin in [1/10, 2]: the
    stiffness is built around the friction, not filtered.

    Paper: hyp:stiffbody with pi/n (corrected), th:attractor_stiff, lemma:stiff_dissip.
    """
    n = draw(st.integers(min_n, max_n))
    period = draw(periods())
    law, _, lip = draw(lipschitz_friction_laws(period))
    margin = draw(_rationals(1, 20, 10))
    needed = float(lip) * (1 + float(margin)) / stiff_bound(1.0, n)
    # round up to hundredths: k_floor >= needed, so C_f < 4 k (1 - cos(pi/n)) with room to spare
    k_floor = sp.Rational(math.ceil(needed * 100), 100)
    stiffness = draw(stiffness_matrices(n, min_eigenvalue=k_floor))
    model = CrawlerModel(name=f"drawn stiff n={n}", period=period, masses=draw(masses(n, equal=True)),
                         stiffness=stiffness, friction=(law,) * n, rest_lengths=draw(rest_lengths(n, period)),
                         initial=draw(_initial_states(n)))
    return model, lip


def stiff_models(min_n: int = 2, max_n: int = 8) -> st.SearchStrategy[CrawlerModel]:
    """A crawler satisfying the corrected hyp:stiffbody (see stiff_models_with_lipschitz)."""
    return stiff_models_with_lipschitz(min_n, max_n).map(lambda pair: pair[0])
