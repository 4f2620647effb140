"""Terminal text of a continued branch (``verify continue``) and of the resonance exploration
(``verify explore resonance``): pure functions from results to text.

Kept beside :mod:`.text` rather than in it because both results are new and large; the float format
is the one of the other terminal tables (``.6g`` numbers, ``.4g`` radii).
"""

from __future__ import annotations

from typing import Any


def format_branch(branch: Any, *, a4: bool | None = None) -> str:
    """One line per branch point (parameter, g*/T, max|z|, rho, Newton iterations), the events, the conclusion."""
    name = branch.parameter_name
    lines = [f"continuation of the cycle of {branch.model_name} in {name} from {branch.start:g} to {branch.stop:g}: "
             f"{len(branch.points)} points, {branch.status} ({branch.reason})",
             f"{name:>12} {'g*/T':>14} {'max|z|':>12} {'rho':>9} {'outside':>7} {'newton':>6}"]
    for p in branch.points:
        lines.append(f"{p.parameter:>12.6g} {p.mean_velocity:>14.6g} {p.max_shape:>12.6g} {p.spectral_radius:>9.4g} "
                     f"{p.outside:>7d} {p.iterations:>6d}")
    for e in branch.events:
        lines.append(f"  {e.kind} at {name} ~ {e.parameter:.6g}: {e.detail}")
    a4_text = {True: "holds", False: "fails", None: "not decided"}[a4]
    lines.append(f"(A4) at the interval's ends: {a4_text}")
    lines.append(f"conclusion: {branch.conclusion(a4)}")
    return "\n".join(lines)


def format_chain_exploration(result: Any) -> str:
    """Plain text of an :class:`proofs_check.explore.ChainExploreResult`: one line per chain, the control, the conclusion."""
    lines = ["internal resonances of n >= 3 chains, forcing frequency w continued through the eigenfrequencies "
             f"(seed {result.seed}):",
             f"{'chain':<58} {'eigenfrequencies':<24} {'peak max|z|':>11} {'at w':>8} {'gain':>7}  branch"]
    for o in (*result.outcomes, result.control):
        om = ", ".join(f"{x:.4g}" for x in o.eigenfrequencies)
        verdict = "as th:Massera_red predicts" if o.branch.as_predicted else o.branch.status
        lines.append(f"{o.chain.name():<58} {om:<24} {o.peak_amplitude:>11.4g} {o.peak_frequency:>8.4g} "
                     f"{o.gain:>7.3g}  {verdict}")
    best = result.outcomes[result.best].chain
    lines.append("laws of the largest gain (F_i(t, v), block by block):")
    lines.extend(f"  F_{i + 1} = {law.label()}  (mu_hat = {law.mu_hat:.3g})" for i, law in enumerate(best.laws))
    lines.append(f"conclusion: {result.conclusion}")
    return "\n".join(lines)
