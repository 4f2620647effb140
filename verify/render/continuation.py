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
