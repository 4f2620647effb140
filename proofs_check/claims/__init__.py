"""The claims of the paper, in the paper's order, one module per section.

``REGISTRY`` is the ordered tuple of every claim; ``get`` finds one by id (with close matches in the
error); ``run_claims`` runs a selection.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterable

from proofs_check.claims import appendix, bound, massera, model, relative, stiff, viscous
from proofs_check.claims.registry import Claim, RunConfig
from proofs_check.errors import UnknownClaimError
from proofs_check.results import ClaimResult

#: every claim, in the paper's order (sections 2-7, then the appendix)
REGISTRY: tuple[Claim, ...] = (model.CLAIMS + relative.CLAIMS + massera.CLAIMS + bound.CLAIMS
                               + viscous.CLAIMS + stiff.CLAIMS + appendix.CLAIMS)
_BY_ID = {c.id: c for c in REGISTRY}
assert len(_BY_ID) == len(REGISTRY), "duplicate claim id"


def ids() -> list[str]:
    """All claim ids in the paper's order."""
    return [c.id for c in REGISTRY]


def get(claim_id: str) -> Claim:
    """The claim with this id, or UnknownClaimError with close matches."""
    try:
        return _BY_ID[claim_id]
    except KeyError:
        close = difflib.get_close_matches(claim_id, _BY_ID, n=3, cutoff=0.5)
        hint = f"did you mean {', '.join(close)}?" if close else "run 'verify claims --list' for the ids"
        raise UnknownClaimError(f"unknown claim id '{claim_id}'", fix=hint) from None


def run_claims(selected: Iterable[Claim], cfg: RunConfig,
               progress: Callable[[int, int, Claim], None] | None = None) -> list[ClaimResult]:
    """Run the checks of each selected claim, in order; ``progress(i, total, claim)`` before each."""
    claims = list(selected)
    out = []
    for i, claim in enumerate(claims):
        if progress is not None:
            progress(i, len(claims), claim)
        out.append(claim.run(cfg))
    return out
