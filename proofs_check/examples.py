"""The paper's named parameter sets, defined once: used by tests, CLI, figures and reports alike.

Paper: ex:linear (Section 6, fig:linear), ex:resonance (Section 4, fig:resonance), stmt:nonresonant.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.friction import T, smooth_dry, viscous
from proofs_check.model import CrawlerModel, InitialState

#: the three initial conditions (x1(0), x1'(0), x2(0), x2'(0)) of fig:linear, in the caption's order
EX_LINEAR_INITIALS: tuple[tuple[float, float, float, float], ...] = (
    (1 / 6, -7.0, -1 / 6, 2.0),
    (5 / 2, 2.0, -5 / 2, 3.0),
    (3 / 2, 10.0, -3 / 2, 1.0),
)
#: the initial condition of fig:resonance
EX_RESONANCE_INITIAL: tuple[float, float, float, float] = (0.0, 10.0, 15.0, 0.0)

#: ex:resonance's parameters k and A (fig:resonance's caption)
RESONANCE_K = sp.Integer(2)
RESONANCE_A = sp.Integer(3)


def _initial(quad: tuple[float, float, float, float]) -> InitialState:
    x1, v1, x2, v2 = quad
    return InitialState(x=(x1, x2), v=(v1, v2))


def ex_linear() -> CrawlerModel:
    """Example ex:linear: n = 2, m = 1, A_sh = 1, mu_{1,2} = 2 +- sin 2 pi t, L_1 = 5 cos 2 pi t, T = 1."""
    s = sp.sin(2 * sp.pi * T)
    return CrawlerModel(
        name="paper:ex-linear",
        period=sp.Integer(1),
        masses=(sp.Integer(1), sp.Integer(1)),
        stiffness=sp.Integer(1),
        friction=(viscous(2 + s), viscous(2 - s)),
        rest_lengths=(5 * sp.cos(2 * sp.pi * T),),
        initial=_initial(EX_LINEAR_INITIALS[0]),
        description="Example ex:linear: a competent crawler with time-dependent viscous friction",
    )


def ex_resonance(k: sp.Expr = RESONANCE_K, amplitude: sp.Expr = RESONANCE_A) -> CrawlerModel:
    """Example ex:resonance: n = 2, m = 1, A_sh = k, L_1 = A cos(sqrt(2k) t), F = atan(v)(5 - atan v)/4.

    The period is T = 2 pi / sqrt(2k), the natural period of the shape oscillator eq:res_osc.
    """
    omega = sp.sqrt(2 * k)
    law = smooth_dry()
    return CrawlerModel(
        name="paper:ex-resonance",
        period=2 * sp.pi / omega,
        masses=(sp.Integer(1), sp.Integer(1)),
        stiffness=sp.sympify(k),
        friction=(law, law),
        rest_lengths=(amplitude * sp.cos(omega * T),),
        initial=_initial(EX_RESONANCE_INITIAL),
        description="Example ex:resonance: bounded friction and internal resonance, unbounded shape",
    )


def ex_nonresonant() -> CrawlerModel:
    """stmt:nonresonant: ex:resonance's crawler (k = 2) with L_1(t) = cos t, period 2 pi."""
    law = smooth_dry()
    return CrawlerModel(
        name="paper:ex-nonresonant",
        period=2 * sp.pi,
        masses=(sp.Integer(1), sp.Integer(1)),
        stiffness=RESONANCE_K,
        friction=(law, law),
        rest_lengths=(sp.cos(T),),
        initial=_initial(EX_RESONANCE_INITIAL),
        description="Remark after ex:resonance: the same crawler forced off resonance, L_1 = cos t",
    )


#: built-in names accepted wherever a model file path is
BUILTIN_MODELS = {
    "paper:ex-linear": ex_linear,
    "paper:ex-resonance": ex_resonance,
    "paper:ex-nonresonant": ex_nonresonant,
}
