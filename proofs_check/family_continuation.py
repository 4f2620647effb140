"""``verify continue``'s computation: the gait of a model file's family continued in one of its
``[parameters]``, and what the paper predicts for the branch (one fold-free branch where (A4) holds at
both ends, th:Massera_red; possibly an unbounded one where it fails, ex:resonance).

The engine is :func:`proofs_check.dynamics.continuation.continue_branch`; the (A4) decision needs the
hypotheses, which the dynamics sit beside, so it is made here, one layer up.

Paper: th:Massera_red, hyp:A4, ex:resonance.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import sympy as sp

from proofs_check.dynamics.continuation import AMPLITUDE_LIMIT, DEFAULT_TOL, MAX_STEPS, Branch, continue_branch
from proofs_check.hypotheses.model import check_hypotheses
from proofs_check.model import CrawlerModel
from proofs_check.modelfile import ModelFamily
from proofs_check.results import Status


@dataclass(frozen=True)
class FamilyBranch:
    """A continued branch and ``a4``: whether (A4) holds at both ends (True), fails at one (False), or
    is undecided (None)."""

    branch: Branch
    a4: bool | None

    def to_dict(self) -> dict[str, Any]:
        """The branch as JSON data, with the (A4) verdict and what the paper predicts."""
        return self.branch.to_dict(self.a4)


def model_at(family: ModelFamily, overrides: Mapping[str, float | str], name: str, value: float) -> CrawlerModel:
    """The family's model with ``name`` = ``value`` and the ``overrides``; the value is passed as the
    exact rational of the float, so the rest lengths' periodicity is decided by the frequency test
    instead of sympy (measured ~10 ms against ~60 ms per model)."""
    return family.at(**overrides, **{name: str(sp.Rational(repr(float(value))))})


def a4_at_ends(models: tuple[CrawlerModel, ...]) -> bool | None:
    """True when hyp:A4 holds for every model, False when it fails for one, None otherwise."""
    ends = [check_hypotheses(m).status("hyp:A4") for m in models]
    if all(s is Status.HOLDS for s in ends):
        return True
    return False if Status.FAILS in ends else None


def continue_family(family: ModelFamily, name: str, start: float, stop: float, *,
                    overrides: Mapping[str, float | str] | None = None, tol: float = DEFAULT_TOL,
                    max_steps: int = MAX_STEPS, amplitude_limit: float | None = None) -> FamilyBranch:
    """Continue the gait of ``family`` in the parameter ``name`` from ``start`` to ``stop`` (the other
    parameters at their values, or ``overrides``); an unknown name or a bad value raises before any work.

    Paper: th:Massera_red, hyp:A4, ex:resonance.
    """
    fixed = dict(overrides or {})
    family.values(**fixed, **{name: start})  # an unknown name or a bad value fails here, before any work
    at = lambda v: model_at(family, fixed, name, v)  # noqa: E731
    a4 = a4_at_ends((at(start), at(stop)))
    branch = continue_branch(at, start, stop, parameter_name=name, tol=tol, max_steps=max_steps,
                             amplitude_limit=AMPLITUDE_LIMIT if amplitude_limit is None else amplitude_limit)
    return FamilyBranch(branch, a4)
