"""proofs_check.checks.symbolic.notation: a conclusion about symbols a statement never introduced is flagged."""

from __future__ import annotations

import sympy as sp

from proofs_check.checks.symbolic import s4_massera as symbolic_massera
from proofs_check.checks.symbolic.s4_massera import check_contrazione_lip_refs, check_massera_loc_space, foreign_symbols
from proofs_check.config import RunConfig
from proofs_check.paper import Judged, statement
from proofs_check.results import Status

t = symbolic_massera.t


def test_foreign_symbols_found_and_not_found():
    z, xi, xs = sp.Function("z"), sp.Function("xi"), sp.Function("x^*")
    assert foreign_symbols([xs(t) - xi(t)], {z, xi}) == {"x^*"}
    assert foreign_symbols([z(t) - xi(t)], {z, xi}) == set()


def test_contrazione_lip_reference_is_a_misprint():
    v = check_contrazione_lip_refs(RunConfig(), Judged(statement("cor:contrazione_lip")))
    assert v.status is Status.MISPRINT and "x*" in v.evidence and r"\xi" in v.corrected


def test_massera_loc_space_is_a_misprint():
    v = check_massera_loc_space(RunConfig(), Judged(statement("cor:Massera_loc")))
    assert v.status is Status.MISPRINT and "R}^{n}" in v.corrected.replace("\\mathbb", "")
