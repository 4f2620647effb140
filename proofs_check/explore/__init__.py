"""The open question after ex:resonance: does strong monotone friction always overcome internal resonance?

- :mod:`.two_block`: the two-block search: laws f(v) = mu v + a tanh(v / eps) + c v^3 on ex:resonance's crawler,
  the growth measured, the theory's predictions, :func:`explore_resonance`;
- :mod:`.chain`: chains of n >= 3 blocks continued in the forcing frequency through their internal resonances,
  beside a bounded-friction control, :func:`explore_chain_resonance`.

The paper's Example ex:resonance drives the two-block crawler at the natural frequency of its shape
oscillator; with bounded friction (hyp:A4 fails) the shape grows without bound, and the paper leaves
open whether strongly monotone friction always keeps it bounded. :mod:`.two_block` searches a family
of (A4) laws on that crawler and sets each saturated amplitude beside three predictions of the theory
(its docstring gives them).

The chains (:mod:`.chain`) leave that class: chains of n >= 3 blocks with unequal masses and
unequal, asymmetric, time-dependent strongly monotone laws, whose forcing frequency is continued
(dynamics.continuation) through every eigenfrequency of the elastic chain, beside a control with
bounded friction that must run away (:func:`explore_chain_resonance`, ``verify explore resonance``).

Paper: ex:resonance, eq:res_osc, hyp:A4, th:contrazione, th:Massera_red, Section 1 (the open question).
"""

from proofs_check.explore.chain import (
    CHAIN_AMPLITUDE_LIMIT,
    CHAIN_ASYMMETRY,
    CHAIN_EPS,
    CHAIN_FORCING,
    CHAIN_K,
    CHAIN_MASS_RANGE,
    CHAIN_MODULATION,
    CHAIN_MU_RANGE,
    CHAIN_TOL,
    CHAIN_W_HIGH,
    CHAIN_W_LOW,
    CONTROL_AMPLITUDE_LIMIT,
    CONTROL_SCALE,
    CONTROL_W_LOW,
    DEFAULT_CHAINS,
    THOROUGH_CHAINS,
    Chain,
    ChainExploreResult,
    ChainLaw,
    ChainOutcome,
    _continue_chain,
    chain_eigenfrequencies,
    draw_chain,
    explore_chain_resonance,
)
from proofs_check.explore.two_block import (
    A_RANGE,
    C_RANGE,
    C_ZERO_PROBABILITY,
    CYCLE_TOL,
    DEFAULT_BUDGET,
    EPS_RANGE,
    GROWTH_RTOL,
    HB_NODES,
    HORIZON_DECAY,
    MIN_PERIODS,
    MU_RANGE,
    SAMPLES_PER_PERIOD,
    SIM_ATOL,
    SIM_RTOL,
    WINDOW_FRACTION,
    Classification,
    ExploreResult,
    Growth,
    LawOutcome,
    ResonantLaw,
    _draw,
    _reduced_rhs,
    evaluate_law,
    explore_resonance,
    fit_growth,
    harmonic_balance_amplitude,
    linear_amplitude,
    peak_amplitudes,
    resonant_model,
)

__all__ = [
    "DEFAULT_BUDGET", "MU_RANGE", "A_RANGE", "EPS_RANGE", "C_RANGE", "C_ZERO_PROBABILITY", "HORIZON_DECAY",
    "MIN_PERIODS", "SAMPLES_PER_PERIOD", "WINDOW_FRACTION", "GROWTH_RTOL", "SIM_RTOL", "SIM_ATOL", "CYCLE_TOL",
    "HB_NODES", "Classification", "ResonantLaw", "resonant_model", "peak_amplitudes", "Growth", "fit_growth",
    "linear_amplitude", "harmonic_balance_amplitude", "LawOutcome", "evaluate_law", "ExploreResult",
    "explore_resonance", "CHAIN_MU_RANGE", "CHAIN_MODULATION", "CHAIN_ASYMMETRY", "CHAIN_EPS", "CHAIN_MASS_RANGE",
    "CHAIN_K", "CHAIN_FORCING", "CHAIN_W_LOW", "CHAIN_W_HIGH", "CHAIN_TOL", "CHAIN_AMPLITUDE_LIMIT", "CONTROL_SCALE",
    "CONTROL_W_LOW", "CONTROL_AMPLITUDE_LIMIT", "DEFAULT_CHAINS", "THOROUGH_CHAINS", "ChainLaw", "Chain",
    "chain_eigenfrequencies", "draw_chain", "ChainOutcome", "ChainExploreResult", "explore_chain_resonance",
]
