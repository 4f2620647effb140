"""One claim of the paper as data: its label, kind, place, the statement as printed, what it uses.

Paper: every label of the paper (and the ``stmt:`` ids of its unlabelled claims).
"""

from __future__ import annotations

from dataclasses import dataclass

from proofs_check.results import Kind


@dataclass(frozen=True)
class Statement:
    """A claim of the paper, without its checks.

    ``printed`` quotes the paper's LaTeX; ``uses`` lists the ids of the claims its statement and proof
    rest on (the hypotheses among them are the statement's hypotheses); ``assumes`` names conditions
    the statement states that have no label of their own (e.g. "global Lipschitz"); ``predicts``
    says, for a result a model can satisfy, what it then predicts for that model (``verify model``).
    """

    id: str
    kind: Kind
    section: str
    title: str
    printed: str
    uses: tuple[str, ...] = ()
    assumes: tuple[str, ...] = ()
    predicts: str = ""
