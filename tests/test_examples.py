"""The built-in models carry the data the paper states (proofs_check/examples.py).

Each number is compared with the paper's text: ex:linear and eq:example with fig:linear's caption,
ex:resonance and eq:example2 with fig:resonance's caption, and the remark after ex:resonance
(stmt:nonresonant). The right-hand sides are compared with the printed systems symbolically.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from proofs_check.examples import (
    BUILTIN_MODELS,
    EX_LINEAR_INITIALS,
    EX_RESONANCE_INITIAL,
    RESONANCE_A,
    RESONANCE_K,
    ex_linear,
    ex_nonresonant,
    ex_resonance,
)
from proofs_check.friction import smooth_dry
from proofs_check.symbols import T, V

R = sp.Rational
PI = sp.pi


def _system(model) -> tuple[list[sp.Symbol], list[sp.Symbol], sp.Matrix]:
    state, rhs = model.full_system()
    n = model.n
    return list(state[:n]), list(state[n:]), rhs[n:, 0]


def test_ex_linear_data() -> None:
    """Paper: ex:linear: n = 2, m_1 = m_2 = 1, A_sh = 1, mu_{1,2} = 2 +- sin 2 pi t, L_1 = 5 cos 2 pi t."""
    m = ex_linear()
    assert m.n == 2
    assert m.masses == (1, 1)
    assert m.scalar_stiffness and m.stiffness == 1
    assert m.period == 1  # the period of sin 2 pi t and cos 2 pi t
    assert sp.simplify(m.rest_length_exprs[0] - 5 * sp.cos(2 * PI * T)) == 0
    for law, sign in zip(m.friction, (1, -1), strict=True):
        assert law.is_viscous
        assert sp.simplify(law.viscous_coefficient() - (2 + sign * sp.sin(2 * PI * T))) == 0


def test_ex_linear_system_follows_from_the_stated_data() -> None:
    """Paper: ex:linear's data through eq:Aenergy (l = k(-L_1, L_1) for n = 2, Section 2's example):
    x1'' = -(2 + sin 2 pi t) x1' - x1 + x2 - 5 cos 2 pi t, x2'' = -(2 - sin 2 pi t) x2' + x1 - x2 + 5 cos 2 pi t."""
    (x1, x2), (v1, v2), acc = _system(ex_linear())
    s, c = sp.sin(2 * PI * T), sp.cos(2 * PI * T)
    derived = sp.Matrix([-(2 + s) * v1 - x1 + x2 - 5 * c, -(2 - s) * v2 + x1 - x2 + 5 * c])
    assert sp.simplify(acc - derived) == sp.zeros(2, 1)


def test_eq_example_as_printed_has_the_opposite_forcing() -> None:
    """Paper: eq:example prints +5 cos 2 pi t in x1'' and -5 cos 2 pi t in x2'': that is L_1 = -5 cos 2 pi t,
    not the L_1 = 5 cos 2 pi t stated in ex:linear's text (the model follows the text). This pins the
    discrepancy, to be reported as a misprint of eq:example, so neither side changes unnoticed."""
    (x1, x2), (v1, v2), acc = _system(ex_linear())
    s, c = sp.sin(2 * PI * T), sp.cos(2 * PI * T)
    printed = sp.Matrix([-(2 + s) * v1 - x1 + x2 + 5 * c, -(2 - s) * v2 + x1 - x2 - 5 * c])
    assert sp.simplify(acc - printed) == sp.Matrix([-10 * c, 10 * c])


def test_ex_linear_initial_conditions_of_fig_linear() -> None:
    """Paper: fig:linear's caption: (x1, x1', x2, x2')(0) = (1/6, -7, -1/6, 2), (5/2, 2, -5/2, 3), (3/2, 10, -3/2, 1)."""
    caption = [(R(1, 6), -7, R(-1, 6), 2), (R(5, 2), 2, R(-5, 2), 3), (R(3, 2), 10, R(-3, 2), 1)]
    assert len(EX_LINEAR_INITIALS) == 3
    for got, want in zip(EX_LINEAR_INITIALS, caption, strict=True):
        # stored as doubles: 1/6 to double rounding
        np.testing.assert_allclose(got, [float(w) for w in want], rtol=1e-15, atol=0)
    init = ex_linear().initial
    np.testing.assert_allclose([init.x[0], init.v[0], init.x[1], init.v[1]], [float(w) for w in caption[0]],
                               rtol=1e-15, atol=0)


def test_ex_resonance_data() -> None:
    """Paper: ex:resonance with fig:resonance's parameters: n = 2, m = 1, A_sh = k = 2, A = 3,
    L_1 = A cos(sqrt(2k) t), F_1 = F_2 = (1/4) atan(v) (5 - atan v)."""
    assert (RESONANCE_K, RESONANCE_A) == (2, 3)
    m = ex_resonance()
    assert m.n == 2 and m.masses == (1, 1)
    assert m.scalar_stiffness and m.stiffness == 2
    assert sp.simplify(m.rest_length_exprs[0] - 3 * sp.cos(sp.sqrt(4) * T)) == 0
    # the period is the natural period of eq:res_osc, 2 pi / sqrt(2k) = pi for k = 2
    assert sp.simplify(m.period - PI) == 0
    for law in m.friction:
        assert sp.simplify(law.expr - R(1, 4) * sp.atan(V) * (5 - sp.atan(V))) == 0
    assert m.friction[0] == m.friction[1] == smooth_dry()


@pytest.mark.parametrize(("k", "A"), [(RESONANCE_K, RESONANCE_A), (R(1, 2), 1), (5, R(7, 3))])
def test_ex_resonance_is_the_printed_system(k, A) -> None:
    """Paper: eq:example2, x1'' = -F_1 + k (x2 - x1) - k A cos(sqrt(2k) t), x2'' = -F_2 + k (x1 - x2) + k A cos."""
    (x1, x2), (v1, v2), acc = _system(ex_resonance(k=sp.sympify(k), amplitude=sp.sympify(A)))
    law = smooth_dry().expr
    c = sp.cos(sp.sqrt(2 * k) * T)
    printed = sp.Matrix([-law.subs(V, v1) + k * (x2 - x1) - k * A * c, -law.subs(V, v2) + k * (x1 - x2) + k * A * c])
    assert sp.simplify(acc - printed) == sp.zeros(2, 1)


def test_ex_resonance_initial_condition_of_fig_resonance() -> None:
    """Paper: fig:resonance's caption: (x1, x1', x2, x2')(0) = (0, 10, 15, 0)."""
    assert EX_RESONANCE_INITIAL == (0, 10, 15, 0)
    init = ex_resonance().initial
    assert (init.x[0], init.v[0], init.x[1], init.v[1]) == (0, 10, 15, 0)


def test_ex_nonresonant_data() -> None:
    """Paper: the remark after ex:resonance: the same crawler with L_1(t) = cos t (period 2 pi)."""
    m, r = ex_nonresonant(), ex_resonance()
    assert sp.simplify(m.rest_length_exprs[0] - sp.cos(T)) == 0
    assert sp.simplify(m.period - 2 * PI) == 0
    assert m.masses == r.masses and m.stiffness == r.stiffness and m.friction == r.friction


def test_builtin_names() -> None:
    assert set(BUILTIN_MODELS) == {"paper:ex-linear", "paper:ex-resonance", "paper:ex-nonresonant"}
    for name, factory in BUILTIN_MODELS.items():
        assert factory().name == name
