"""The paper's claims as data, in the paper's order: one module per section (Section 4 in two parts).

It sits beside the model files (it parses formulas with the model files' safe parser), below the
dynamics, the hypotheses and the checks, so every layer above may read what the paper states (``verify model`` reads the hypotheses of each theorem from here;
the claims registry pairs each statement with its checks).

Paper: every label of the paper (and the ``stmt:`` ids of its unlabelled claims).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from functools import cache

from proofs_check.paper.statement import Judged, Part, Statement
from proofs_check.results import Kind

#: the section modules, in the paper's order (sections 2-7, then the appendix; Section 4 in two parts)
SECTIONS = ("s2_model", "s3_relative", "s4_massera", "s4_resonance", "s5_bound", "s6_viscous", "s7_stiff",
            "sa_appendix")

__all__ = ["SECTIONS", "Judged", "Part", "Statement", "TheoremNeeds", "statements", "statement", "theorem_needs"]


@cache
def statements() -> tuple[Statement, ...]:
    """Every statement of the paper, in the paper's order."""
    out: tuple[Statement, ...] = ()
    for name in SECTIONS:
        out += importlib.import_module(f"proofs_check.paper.{name}").STATEMENTS
    assert len({s.id for s in out}) == len(out), "duplicate claim id"
    return out


@cache
def _by_id() -> dict[str, Statement]:
    return {s.id: s for s in statements()}


def statement(claim_id: str) -> Statement:
    """The statement with this id (KeyError if there is none)."""
    return _by_id()[claim_id]


@dataclass(frozen=True)
class TheoremNeeds:
    """A result a model can satisfy: its id, the hypotheses its statement needs, what it predicts.

    ``needs`` are the hypothesis claims among the statement's ``uses`` (in that order), then its
    ``assumes``.
    """

    id: str
    needs: tuple[str, ...]
    predicts: str


def theorem_needs() -> tuple[TheoremNeeds, ...]:
    """Every result with a prediction for a model, in the paper's order.

    Paper: th:glob_existence, th:contrazione, th:Massera_red, cor:Massera_loc, cor:contrazione_lip,
    th:attractor_viscous, th:attractor_stiff, lemma:stiff_dissip, prop:incomp.
    """
    by_id = _by_id()
    out = []
    for s in statements():
        if not s.predicts:
            continue
        hyps = tuple(u for u in s.uses if u in by_id and by_id[u].kind is Kind.HYPOTHESIS)
        out.append(TheoremNeeds(s.id, hyps + s.assumes, s.predicts))
    return tuple(out)
