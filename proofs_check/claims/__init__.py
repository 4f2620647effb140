"""The claims of the paper, in the paper's order, one module per section.

``all_claims()`` is the ordered tuple of every claim; ``get`` finds one by id (with close matches in
the error); ``run_claims`` runs a selection.

The section modules import every check (and so sympy, scipy, hypothesis, python-flint); they are
imported on the first call that needs them, not when this package is, so that ``verify model`` and
the other model commands do not pay for them.
"""

from __future__ import annotations

import difflib
import importlib
from collections.abc import Callable, Iterable
from functools import cache

from proofs_check.claims.registry import Claim
from proofs_check.config import RunConfig
from proofs_check.errors import UnknownClaimError
from proofs_check.results import ClaimResult

#: the section modules, in the paper's order (sections 2-7, then the appendix; Section 4 in two parts)
SECTIONS = ("model", "relative", "massera", "resonance", "bound", "viscous", "stiff", "appendix")


@cache
def _registry() -> tuple[tuple[Claim, ...], dict[str, Claim]]:
    claims: tuple[Claim, ...] = ()
    for name in SECTIONS:
        claims += importlib.import_module(f"proofs_check.claims.{name}").CLAIMS
    by_id = {c.id: c for c in claims}
    assert len(by_id) == len(claims), "duplicate claim id"
    return claims, by_id


def all_claims() -> tuple[Claim, ...]:
    """Every claim of the paper, in the paper's order."""
    return _registry()[0]


def ids() -> list[str]:
    """All claim ids in the paper's order."""
    return [c.id for c in _registry()[0]]


def get(claim_id: str) -> Claim:
    """The claim with this id, or UnknownClaimError with close matches."""
    by_id = _registry()[1]
    try:
        return by_id[claim_id]
    except KeyError:
        close = difflib.get_close_matches(claim_id, by_id, n=3, cutoff=0.5)
        hint = f"did you mean {', '.join(close)}?" if close else "run 'verify claims --list' for the ids"
        raise UnknownClaimError(f"unknown claim id '{claim_id}'", fix=hint) from None


def run_claims(selected: Iterable[Claim], cfg: RunConfig,
               progress: Callable[[int, int, Claim], None] | None = None,
               cache: dict | None = None) -> list[ClaimResult]:
    """Run the checks of each selected claim, in order; ``progress(i, total, claim)`` before each.

    A check shared by several claims runs once per call (``cache``, fresh unless given): nothing is
    kept between calls, so no result outlives the run that computed it.
    """
    claims = list(selected)
    cache = {} if cache is None else cache
    out = []
    for i, claim in enumerate(claims):
        if progress is not None:
            progress(i, len(claims), claim)
        out.append(claim.run(cfg, cache))
    return out
