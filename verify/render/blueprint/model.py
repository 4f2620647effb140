"""The small graph of a model report: the paper's results that apply to a model and the hypotheses
they need, coloured by the model's verdicts.
"""


from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from proofs_check.results import Kind, Status
from verify.render.blueprint.graph import CONDITIONAL_MARK, VERDICT_COLOURS, _attrs, _graph_header, _q, node_style

if TYPE_CHECKING:  # only for the hints: importing them would load the dynamics
    from proofs_check.hypotheses.model import HypothesesReport
    from proofs_check.prediction import TheoremPrediction


# ------------------------------------------------------------------ the model report's graph


@dataclass(frozen=True)
class ModelNode:
    """A node of a model's graph: a result of the paper or a hypothesis (or an unlabelled condition)."""

    id: str
    kind: Kind | None
    status: Status | None
    label: str


def model_blueprint(hypotheses: HypothesesReport, theorems: Sequence[TheoremPrediction]
                    ) -> tuple[tuple[ModelNode, ...], tuple[tuple[str, str], ...]]:
    """The results of the paper for one model and the hypotheses they need, as (nodes, edges).

    ``hypotheses`` a :class:`~proofs_check.hypotheses.model.HypothesesReport` (its verdicts name the
    hypotheses' statuses), ``theorems`` the :class:`~proofs_check.prediction.TheoremPrediction` of
    each result. A hypothesis is coloured by the status the result's ``statuses`` give it (for
    hyp:stiffbody the corrected (A6), the one the proof needs); a result by what the model shows:
    ``holds`` when it applies and the dynamics confirm it, ``fails`` when they contradict it,
    ``undetermined`` when it applies or may apply but nothing decided, no verdict (grey, dashed) when
    it does not apply. A result whose proof has a gap this model falls into gets the dagger. Edges
    (hypothesis, result) in the order of each result's ``needs``.
    """
    from proofs_check import paper

    kinds = {s.id: s.kind for s in paper.statements()}
    verdicts = {v.id: v.status for v in hypotheses.verdicts}
    hyp_status: dict[str, Status] = {}
    nodes: list[ModelNode] = []
    edges: list[tuple[str, str]] = []
    for t in theorems:
        if t.applies == "no":
            status, word = None, "does not apply"
        elif t.confirmed is False:
            status, word = Status.FAILS, "contradicted"
        elif t.applies == "yes" and t.confirmed is True:
            status, word = Status.HOLDS, "applies, confirmed"
        else:
            status, word = Status.UNDETERMINED, "applies" if t.applies == "yes" else "may apply"
        mark = f" {CONDITIONAL_MARK}" if t.proof_gap else ""
        nodes.append(ModelNode(t.id, kinds.get(t.id, Kind.THEOREM), status, f"{t.id}{mark}\n{word}"))
        for h in t.needs:
            hyp_status.setdefault(h, Status(t.statuses.get(h, verdicts.get(h, Status.UNDETERMINED))))
            edges.append((h, t.id))
    # hyp:stiffbody is judged in its corrected form for the results (applicable_theorems)
    hyps = [ModelNode(h, Kind.HYPOTHESIS if h in kinds else None, s,
                      f"{h}\n{'corrected: ' if h == 'hyp:stiffbody' else ''}{s.value}") for h, s in hyp_status.items()]
    return tuple(hyps + nodes), tuple(edges)


def model_to_dot(hypotheses: HypothesesReport, theorems: Sequence[TheoremPrediction]) -> str:
    """A model's graph in Graphviz's language: the hypotheses in one row above the results."""
    nodes, edges = model_blueprint(hypotheses, theorems)
    lines = _graph_header("model blueprint")
    hyp_ids = {a for a, _ in edges}
    lines.append("  { rank=same; " + " ".join(_q(n.id) for n in nodes if n.id in hyp_ids) + " }")
    for n in nodes:
        style = node_style(n.kind, n.status, "solid" if n.status is not None else "none",
                           shape=None if n.kind is not None else "hexagon")
        lines.append(f"  {_q(n.id)} " + _attrs(label=n.label, **style) + ";")
    status = {n.id: n.status for n in nodes}
    for h, t in edges:
        colour = VERDICT_COLOURS[status[h]][0] if status[h] is not Status.HOLDS else "#8c959f"
        lines.append(f"  {_q(h)} -> {_q(t)} " + _attrs(color=colour) + ";")
    lines.append("}")
    return "\n".join(lines) + "\n"


#: the model graph's caption, for the report that shows it
MODEL_BLUEPRINT_CAPTION = ("The results of the paper for this model and the hypotheses each needs: a hypothesis "
                           "coloured by its verdict for the model, a result green when it applies and the dynamics "
                           "confirm it, red when they contradict it, grey when undecided, dashed when it does not "
                           f"apply; {CONDITIONAL_MARK}: the published proof has a gap this model falls into.")
