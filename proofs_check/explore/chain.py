"""Beyond the two-block class: chains of n >= 3 blocks continued in the forcing frequency through their resonances.

Chains of n >= 3 blocks with unequal masses and unequal, asymmetric, time-dependent strongly monotone
laws, whose forcing frequency is continued (dynamics.continuation) through every eigenfrequency of
the elastic chain, beside a control with bounded friction that must run away
(:func:`explore_chain_resonance`, ``verify explore resonance``).

Paper: ex:resonance, hyp:A4, th:Massera_red, Section 1 (the open question).
"""

from __future__ import annotations

import functools
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import sympy as sp

from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel
from proofs_check.symbols import T, V

# ---------------------------------------------------------------------------------------------------
# n >= 3: continuation of the forcing frequency through the internal resonances of the chain
#
# The n = 2 search (two_block.py) lives in a dissipative class (equal odd laws make the shape a forced Lienard
# oscillator with damping slope >= mu). Below, chains of n >= 3 blocks with unequal masses, unequal,
# asymmetric (direction-dependent) and time-dependent strongly monotone laws are forced by a
# travelling wave L_i = a cos(w t - 2 pi i / n), and the forcing frequency w is continued
# (dynamics.continuation) through every eigenfrequency of the elastic chain. The largest resonance
# gain (the branch's peak max|z| over its off-resonance value) is reported with the model, as
# evidence about the open question, never as a proof; beside it a control with bounded friction (hyp:A4
# fails, as in ex:resonance) continued into its first eigenfrequency, where the amplitude must run away.

#: the chains' laws F_i(t, v) = mu_i (1 + s_i sin(w t + psi_i)) v + b_i (sqrt(v^2 + eps^2) - eps):
#: d/dv >= mu_i (1 - |s_i|) - |b_i| = mu_hat_i > 0 (hyp:A4), time-dependent (s_i) and asymmetric (b_i:
#: forward and backward slopes mu_i +- b_i at |v| >> eps); ranges of the draws
CHAIN_MU_RANGE = (0.2, 1.0)
CHAIN_MODULATION = 0.5
#: |b_i| <= this fraction of mu_i (1 - |s_i|), so mu_hat_i >= (1 - fraction) mu_i (1 - |s_i|) > 0
CHAIN_ASYMMETRY = 0.8
CHAIN_EPS = 0.1
CHAIN_MASS_RANGE = (0.5, 2.0)
CHAIN_K = 2
CHAIN_FORCING = 1
#: the continued interval: from below the lowest eigenfrequency to above the highest
CHAIN_W_LOW, CHAIN_W_HIGH = 0.6, 1.25
#: accuracy of the branch points (a survey of amplitudes, not a fixed point to 1e-10)
CHAIN_TOL = 1e-5
#: the A4 branches may peak far above their start (weak damping); only the control is stopped at 100x
CHAIN_AMPLITUDE_LIMIT = 1e4
#: the control: bounded friction c atan(v)(5 - atan v)/4 (ex:resonance's law scaled by c; |F| <= c
#: (5 pi/8 + pi^2/16) ~ 2.6 c) on every block, continued from CONTROL_W_LOW omega_1 up to omega_1 exactly
CONTROL_SCALE = sp.Rational(1, 5)
CONTROL_W_LOW = 0.9
#: the control's amplitude limit: max|z| 10x its start at a forcing below resonance is the runaway
CONTROL_AMPLITUDE_LIMIT = 10.0
#: default chains and the --thorough ones: (n, seed offset) pairs
DEFAULT_CHAINS = (3,)
THOROUGH_CHAINS = (3, 3, 4, 4, 5)


@dataclass(frozen=True)
class ChainLaw:
    """mu (1 + s sin(w t + psi)) v + b (sqrt(v^2 + eps^2) - eps), strongly monotone with mu_hat = mu (1 - |s|) - |b|."""

    mu: float
    s: float
    psi: float
    b: float
    eps: float = CHAIN_EPS

    def __post_init__(self) -> None:
        assert self.mu > 0 and abs(self.s) < 1 and self.eps > 0 and self.mu_hat > 0, self

    @property
    def mu_hat(self) -> float:
        return self.mu * (1 - abs(self.s)) - abs(self.b)

    def expr(self, w: sp.Expr) -> sp.Expr:
        """The law as sympy in t, v at forcing frequency ``w`` (a sympy number or the symbol _W)."""
        q = sp.Rational
        mu, s, psi, b, eps = (q(repr(x)) for x in (self.mu, self.s, self.psi, self.b, self.eps))
        return mu * (1 + s * sp.sin(w * T + psi)) * V + b * (sp.sqrt(V**2 + eps**2) - eps)

    def friction(self, w: sp.Expr) -> FrictionLaw:
        """The FrictionLaw at frequency w, its numeric twins lambdified once for all w.

        A continuation in w meets a new law at every corrector iteration; lambdify and the derivative
        cost ~20 ms a law (measured: a third of the run), so the pair (F, dF/dv) is compiled once
        from :meth:`expr` with w a symbol and bound to each w's law: the same formula, evaluated.
        """
        law = FrictionLaw(self.expr(w), name=self.label())
        f, df = _chain_numeric(self)
        wf = float(w)
        object.__setattr__(law, "_f", lambda t, v: np.broadcast_to(np.asarray(f(t, v, wf), dtype=float), np.shape(v)))
        object.__setattr__(law, "_df", lambda t, v: np.broadcast_to(np.asarray(df(t, v, wf), dtype=float), np.shape(v)))
        return law

    def label(self) -> str:
        return f"{self.mu:g}(1 {'+' if self.s >= 0 else '-'} {abs(self.s):g} sin(w t + {self.psi:g})) v " \
               f"{'+' if self.b >= 0 else '-'} {abs(self.b):g} (sqrt(v^2 + {self.eps:g}^2) - {self.eps:g})"

    def to_dict(self) -> dict[str, float]:
        return {**asdict(self), "mu_hat": self.mu_hat}


#: the frequency as a symbol, for the numeric twins of the chain laws compiled once
_W = sp.Symbol("w", positive=True)


@functools.lru_cache(maxsize=256)
def _chain_numeric(law: ChainLaw):
    expr = law.expr(_W)
    return (sp.lambdify((T, V, _W), expr, modules="numpy"), sp.lambdify((T, V, _W), sp.diff(expr, V), modules="numpy"))


@dataclass(frozen=True)
class Chain:
    """A drawn crawler: masses, scalar stiffness k, one law per block, travelling-wave forcing amplitude."""

    masses: tuple[float, ...]
    laws: tuple[ChainLaw, ...] | None  # None: the bounded control law on every block
    k: int = CHAIN_K
    forcing: int = CHAIN_FORCING

    @property
    def n(self) -> int:
        return len(self.masses)

    def model_at(self, w: float) -> CrawlerModel:
        """The crawler forced at frequency w: T = 2 pi / w, L_i = a cos(w t - 2 pi i / n)."""
        W = sp.Rational(repr(float(w)))
        n = self.n
        if self.laws is None:
            law = FrictionLaw(CONTROL_SCALE * sp.atan(V) * (5 - sp.atan(V)) / 4, name="bounded (control)")
            friction = (law,) * n
        else:
            friction = tuple(law.friction(W) for law in self.laws)
        return CrawlerModel(name=self.name(), period=2 * sp.pi / W,
                            masses=tuple(sp.Rational(repr(m)) for m in self.masses), stiffness=sp.Integer(self.k),
                            friction=friction,
                            rest_lengths=tuple(self.forcing * sp.cos(W * T - 2 * sp.pi * sp.Rational(i, n))
                                               for i in range(1, n)),
                            description="explore resonance: a chain forced by a travelling wave at frequency w")

    def name(self) -> str:
        kind = "bounded friction (control)" if self.laws is None else "strongly monotone"
        return f"{self.n}-block chain, {kind}, m = {list(self.masses)}"

    def to_dict(self) -> dict[str, Any]:
        return {"n": self.n, "masses": list(self.masses), "k": self.k, "forcing": self.forcing,
                "laws": None if self.laws is None else [law.to_dict() for law in self.laws],
                "control_law": f"{CONTROL_SCALE} atan(v)(5 - atan v)/4" if self.laws is None else None}


def chain_eigenfrequencies(model: CrawlerModel) -> np.ndarray:
    """sqrt of the nonzero eigenvalues of M^-1 A (A = P^T A_sh P), increasing: the n - 1 shape modes.

    The zero eigenvalue (eigenvector 1_n, the translation of eq:symmetryaction) is dropped: it is not a
    shape. Paper: Section 2 (A, M), ex:resonance (omega = sqrt(2k) for n = 2, m = 1).
    """
    import scipy.linalg as sla

    P = np.diff(np.eye(model.n), axis=0)  # (P x)_i = x_{i+1} - x_i
    lam = sla.eigh(P.T @ model.Ash @ P, np.diag(model.m), eigvals_only=True)
    return np.sqrt(np.sort(lam)[1:])


def draw_chain(rng: np.random.Generator, n: int) -> Chain:
    """A chain of n blocks with seeded masses and laws in the CHAIN_* ranges (hyp:A4 by construction)."""
    def r3(x: float) -> float:
        return float(f"{x:.3g}")

    masses = tuple(r3(np.exp(rng.uniform(*np.log(CHAIN_MASS_RANGE)))) for _ in range(n))
    laws = []
    for _ in range(n):
        mu = r3(np.exp(rng.uniform(*np.log(CHAIN_MU_RANGE))))
        s = r3(rng.uniform(-CHAIN_MODULATION, CHAIN_MODULATION))
        b = r3(rng.uniform(-1, 1) * CHAIN_ASYMMETRY * mu * (1 - abs(s)))
        laws.append(ChainLaw(mu=mu, s=s, psi=r3(rng.uniform(0, 2 * np.pi)), b=b))
    return Chain(masses, tuple(laws))


@dataclass(frozen=True)
class ChainOutcome:
    """One chain's branch in w: eigenfrequencies, the peak max|z| (where), its gain over the start."""

    chain: Chain
    eigenfrequencies: tuple[float, ...]
    branch: Any  # continuation.Branch
    peak_amplitude: float
    peak_frequency: float
    gain: float

    def to_dict(self) -> dict[str, Any]:
        return {"chain": self.chain.to_dict(), "eigenfrequencies": list(self.eigenfrequencies),
                "peak_amplitude": self.peak_amplitude, "peak_frequency": self.peak_frequency, "gain": self.gain,
                "status": self.branch.status, "fold_free": self.branch.fold_free,
                "all_inside": self.branch.all_inside, "conclusion": self.branch.conclusion(self.chain.laws is not None),
                "branch": self.branch.to_dict(self.chain.laws is not None)}


def _continue_chain(chain: Chain, low: float, high: float, *, amplitude_limit: float) -> ChainOutcome:
    from proofs_check.dynamics.continuation import continue_branch

    om = chain_eigenfrequencies(chain.model_at(1.0))  # the eigenfrequencies do not depend on w
    branch = continue_branch(chain.model_at, low, high, parameter_name="w", tol=CHAIN_TOL,
                             amplitude_limit=amplitude_limit)
    peak = max(branch.points, key=lambda p: p.max_shape)
    gain = peak.max_shape / max(branch.points[0].max_shape, 1e-300)
    return ChainOutcome(chain, tuple(float(x) for x in om), branch, peak.max_shape, peak.parameter, float(gain))


@dataclass(frozen=True)
class ChainExploreResult:
    """The strongly monotone chains' branches, the largest gain, the control, the conclusion."""

    seed: int
    outcomes: tuple[ChainOutcome, ...]
    best: int
    control: ChainOutcome
    conclusion: str

    def to_dict(self) -> dict[str, Any]:
        return {"seed": self.seed, "best": self.best, "conclusion": self.conclusion,
                "outcomes": [o.to_dict() for o in self.outcomes], "control": self.control.to_dict()}


def explore_chain_resonance(*, seed: int = 0, sizes: tuple[int, ...] = DEFAULT_CHAINS) -> ChainExploreResult:
    """Continue w through the eigenfrequencies of drawn (A4) chains of the given sizes, and the control.

    Each chain: w from CHAIN_W_LOW omega_1 to CHAIN_W_HIGH omega_{n-1}. The control (the first chain's
    masses with bounded friction): w from CONTROL_W_LOW omega_1 to omega_1, where without (A4) the
    amplitude must run away (ex:resonance's mechanism in the first shape mode).

    Paper: ex:resonance, hyp:A4, th:Massera_red, Section 1 (the open question).
    """
    if not sizes or min(sizes) < 3:
        raise ValueError(f"sizes = {sizes}: chains of n >= 3 blocks")
    rng = np.random.default_rng(seed)
    outcomes = []
    for n in sizes:
        chain = draw_chain(rng, n)
        om = chain_eigenfrequencies(chain.model_at(1.0))
        outcomes.append(_continue_chain(chain, CHAIN_W_LOW * om[0], CHAIN_W_HIGH * om[-1],
                                        amplitude_limit=CHAIN_AMPLITUDE_LIMIT))
    control_chain = Chain(outcomes[0].chain.masses, None)
    om = chain_eigenfrequencies(control_chain.model_at(1.0))
    control = _continue_chain(control_chain, CONTROL_W_LOW * om[0], float(om[0]),
                              amplitude_limit=CONTROL_AMPLITUDE_LIMIT)
    best = max(range(len(outcomes)), key=lambda j: outcomes[j].gain)
    b = outcomes[best]
    bounded = [o for o in outcomes if o.branch.as_predicted]
    text = (f"evidence, not proof: {len(bounded)} of {len(outcomes)} strongly monotone chains gave one fold-free "
            f"branch with all multipliers inside the unit circle through every internal resonance; the largest "
            f"amplitude growth was a gain of {b.gain:.3g} (max|z| {b.peak_amplitude:.4g} at w = {b.peak_frequency:.4g}, "
            f"eigenfrequencies {', '.join(f'{x:.4g}' for x in b.eigenfrequencies)}) for the {b.chain.name()}")
    others = [o for o in outcomes if not o.branch.as_predicted]
    if others:
        text += "; NOT as th:Massera_red predicts: " + "; ".join(
            f"{o.chain.name()}: {o.branch.conclusion(True)}" for o in others)
    if control.branch.status == "unbounded":
        text += (f"; the control (bounded friction, (A4) fails) runs away at its first eigenfrequency "
                 f"{om[0]:.4g}: {control.branch.reason}")
    else:
        text += (f"; the control (bounded friction) did NOT show growth ({control.branch.status}: "
                 f"{control.branch.reason}): the search cannot tell a runaway from a bounded branch here")
    return ChainExploreResult(seed, tuple(outcomes), best, control, text)
