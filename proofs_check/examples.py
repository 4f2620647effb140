"""Every named crawler model, defined once: the paper's examples and the models the checks, tests,
demos and benchmarks use. Model files in ``models/`` that have a twin here are pinned to it by
``tests/test_examples.py`` (:data:`MODEL_FILE_TWINS`).

Paper: ex:linear (Section 6, fig:linear), ex:resonance (Section 4, fig:resonance), stmt:nonresonant.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.friction import (
    directional,
    linear_cubic,
    saturating,
    smooth_dry,
    viscous,
)
from proofs_check.model import CrawlerModel, InitialState
from proofs_check.symbols import I_SYM, N_SYM, T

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


# ---------------------------------------------------------------------------------------------------
# models that are not the paper's: each satisfies (or, as a control, violates) the hypotheses of a claim;
# used by the checks, the tests, the demos and the benchmarks



def cubic_chain(n: int = 3, k: int = 20) -> CrawlerModel:
    """n equal blocks, f = (1 + sin(2 pi t)/2) v + 0.3 v^3 (A1-A4 with mu = 1/2), travelling-wave L."""
    law = linear_cubic(1 + sp.sin(2 * sp.pi * T) / 2, sp.Rational(3, 10))
    return CrawlerModel(name=f"cubic-chain-{n}", period=sp.Integer(1), masses=(sp.Integer(1),) * n,
                        stiffness=sp.Integer(k), friction=(law,) * n,
                        rest_length_template=sp.Rational(3, 10) * sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


def lipschitz_chain(n: int = 3, k: int = 5, mu: sp.Expr = sp.Integer(1), a: sp.Expr = sp.Rational(1, 2),
                    eps: sp.Expr = sp.Rational(1, 2)) -> CrawlerModel:
    """n equal blocks, f = mu v + a tanh(v/eps): strongly monotone (mu_hat = min mu), Lipschitz mu + a/eps."""
    law = saturating(mu, a, eps)
    return CrawlerModel(name=f"lipschitz-chain-{n}-k{k}", period=sp.Integer(1), masses=(sp.Integer(1),) * n,
                        stiffness=sp.Integer(k), friction=(law,) * n,
                        rest_length_template=sp.Rational(1, 2) * sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


def constant_viscous(n: int = 3) -> CrawlerModel:
    """Constant viscous friction, different per block, unequal masses (prop:incomp's setting)."""
    mus = [1 + j for j in range(n)]
    return CrawlerModel(name=f"constant-viscous-{n}", period=sp.Integer(1),
                        masses=tuple(sp.Integer(1 + (j % 2)) for j in range(n)), stiffness=sp.Integer(3),
                        friction=tuple(viscous(mu) for mu in mus),
                        rest_length_template=sp.Rational(1, 2) * sp.cos(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


def directional_chain(n: int = 4) -> CrawlerModel:
    """models/directional-four-block.toml in code: friction 2v forward, 4v backward, a peristaltic wave.

    Constant coefficients, yet competent: the law is not viscous (eq:viscous fails), so prop:incomp
    does not apply.
    """
    return CrawlerModel(name=f"directional-{n}-block", period=sp.Integer(1), masses=(sp.Integer(1),) * n,
                        stiffness=sp.Integer(10), friction=(directional(2, 4),) * n,
                        rest_length_template=sp.Rational(1, 5) * sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


def ex_linear_printed() -> CrawlerModel:
    """eq:example as printed: the forcing's sign flipped, i.e. L_1 = -5 cos 2 pi t in the data model."""
    base = ex_linear()
    return CrawlerModel(name="paper:ex-linear (eq:example as printed)", period=base.period, masses=base.masses,
                        stiffness=base.stiffness, friction=base.friction,
                        rest_lengths=(-5 * sp.cos(2 * sp.pi * T),), initial=base.initial)


def weak_stiff_model() -> CrawlerModel:
    """n = 3, m = 1, A_sh = I, f = 8v + tanh(v/0.1)/2: C_f = 13, far above both (A6) thresholds (4 and 2).

    It satisfies only the weakened hypothesis of the check check_weakest_stiff (hyp:stiffbody) (equal blocks,
    A_sh = k I, f globally Lipschitz and strongly monotone), not (A6) as printed or corrected.
    """
    return CrawlerModel(name="weak-stiff-3", period=sp.Integer(1), masses=(sp.Integer(1),) * 3, stiffness=sp.Integer(1),
                        friction=(saturating(8, sp.Rational(1, 2), sp.Rational(1, 10)),) * 3,
                        rest_lengths=(sp.cos(2 * sp.pi * T), sp.sin(2 * sp.pi * T)))


def cubic_two_block_model() -> CrawlerModel:
    """ex:linear's crawler with cubic friction added, mu_i(t) v + v^3, A_sh = 2, L_1 = cos 2 pi t.

    Not a model of the paper: the test case of the nonlinear certificate (th:Massera_red, certified).
    """
    s = sp.sin(2 * sp.pi * T)
    return CrawlerModel(name="two-block cubic (certified stretch model)", period=sp.Integer(1),
                        masses=(sp.Integer(1), sp.Integer(1)), stiffness=sp.Integer(2),
                        friction=(linear_cubic(2 + s, 1), linear_cubic(2 - s, 1)),
                        rest_lengths=(sp.cos(2 * sp.pi * T),),
                        description="mu_{1,2} = 2 +- sin 2 pi t plus v^3: strongly monotone (hyp:A4), not viscous")


def viscous_two_block(mu: sp.Expr) -> CrawlerModel:
    """Two unit blocks with the same viscous law mu(t) v, A_sh = 1, L_1 = cos 2 pi t (eq:viscous's remarks)."""
    return CrawlerModel(name=f"viscous {mu}", period=sp.Integer(1), masses=(sp.Integer(1),) * 2,
                        stiffness=sp.Integer(1), friction=(viscous(mu),) * 2, rest_lengths=(sp.cos(2 * sp.pi * T),))


def benchmark_chain(n: int) -> CrawlerModel:
    """The benchmark chain (models/chain-1000.toml for n = 1000): m = 1, k = 10,
    f = (1 + sin(2 pi t)/2) v + 0.3 v^3, L_i = 0.2 sin(2 pi t - 2 pi i/n), T = 1."""
    law = linear_cubic(1 + sp.sin(2 * sp.pi * T) / 2, sp.Rational(3, 10))
    return CrawlerModel(name=f"chain-{n}", period=sp.Integer(1), masses=(sp.Integer(1),) * n,
                        stiffness=sp.Integer(10), friction=(law,) * n,
                        rest_length_template=sp.Rational(1, 5) * sp.sin(2 * sp.pi * T - 2 * sp.pi * I_SYM / N_SYM))


#: built-in names accepted wherever a model file path is
def four_block_crawler() -> CrawlerModel:
    """The four-block chain of fig:crawler (unit masses, unit links; data for the drawing only)."""
    s = sp.sin(2 * sp.pi * T)
    return CrawlerModel(name="fig:crawler", period=sp.Integer(1), masses=(sp.Integer(1),) * 4, stiffness=sp.Integer(1),
                        friction=(viscous(2 + s),) * 4, rest_lengths=(sp.Integer(0),) * 3)


BUILTIN_MODELS = {
    "paper:ex-linear": ex_linear,
    "paper:ex-resonance": ex_resonance,
    "paper:ex-nonresonant": ex_nonresonant,
}

#: the model files of ``models/`` that are a named model here: file name -> factory
MODEL_FILE_TWINS = {
    "paper-ex-linear.toml": ex_linear,
    "paper-ex-resonance.toml": ex_resonance,
    "constant-viscous.toml": lambda: constant_viscous(3),
    "directional-four-block.toml": lambda: directional_chain(4),
    "chain-1000.toml": lambda: benchmark_chain(1000),
}
