"""The open question after ex:resonance: does strong monotone friction always overcome internal resonance?

- :mod:`.two_block`: the two-block search: laws f(v) = mu v + a tanh(v / eps) + c v^3 on ex:resonance's crawler,
  the growth measured, the theory's predictions, :func:`explore_resonance`;
- :mod:`.chain`: chains of n >= 3 blocks continued in the forcing frequency through their internal resonances,
  beside a bounded-friction control, :func:`explore_chain_resonance`.

The paper's Example ex:resonance drives the two-block crawler at the natural frequency w = sqrt(2k)
of its shape oscillator eq:res_osc; with bounded friction (hyp:A4 fails) the shape grows without
bound. Section 1 and the remark after the example leave open whether strongly monotone friction
(hyp:A4) always keeps the shape bounded. This module searches the family

    f(v) = mu v + a tanh(v / eps) + c v^3,   mu > 0, a >= 0, eps > 0, c >= 0   (mu_hat >= mu),

on both blocks of ex:resonance's crawler (n = 2, m = 1, A_sh = k, L_1 = A cos(w t)), for the law with
the largest growth of the shape amplitude, and measures growth honestly: the per-period peaks of |z|
are fitted over the last quarter of a horizon long enough for the linear transient exp(-mu t / 2)
to have died (t >= HORIZON_DECAY / mu). A law is a *candidate* for unbounded growth only if its peaks
still grow at the end AND Newton shooting (periodic.find_cycle) finds no cycle; otherwise the shape
saturates and the saturated amplitude is set beside three predictions of the theory:

* the damped resonant oscillator: for a = c = 0 the shape obeys z'' + mu z' + 2k z = 2kA cos(w t)
  (the viscous part -mu z' of eq:res_osc), whose periodic solution has amplitude 2kA / (mu w);
* the harmonic balance of the whole law: on the attractor v_2 = -v_1 = z'/2 (the barycentre velocity
  u obeys u' = -(f(u + s) + f(u - s))/2, monotone in u, so u -> 0), hence z'' + 2 f(z'/2) + 2k z =
  2kA cos(w t); with z = Z sin(w t) the first harmonic balances when
  (1/pi) int_0^{2 pi} 2 f(Z w cos(theta) / 2) cos(theta) d theta = 2kA;
* a rigorous bound for every T-periodic solution (not only of this family): multiply the shape
  equation z'' + 2k z = -(f(v_2) - f(v_1)) + 2kA cos(w t) by z' = v_2 - v_1 and integrate over a
  period; the conservative terms vanish and strong monotonicity (hyp:A4) gives
  mu |z'|_2^2 <= 2kA sqrt(T/2) |z'|_2, i.e. the rms amplitude sqrt((2/T) int_0^T z'^2) / w <= 2kA / (mu w).

The second half of the module leaves that class: chains of n >= 3 blocks with unequal masses and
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
