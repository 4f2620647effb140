"""reports/witnesses/<claim>.json: the witnesses of each claim's exact checks, a pure function of the results.

One file a claim that has a check which decided exactly (``claims.registry.exact``): ``{"claim": id,
"statement": ..., "checks": {name: {"status", "strength", "rechecked", "recheck", "witnesses": [...],
"omitted": k}}}``, keys sorted, indent 1. ``verify recheck DIR`` (``proofs_check.recheck``) reads them
back without sympy. The file name is the claim id with ``:`` written ``.`` (``eq:dotE`` ->
``eq.dotE.json``), which every file system accepts.
"""

from __future__ import annotations

import json
from collections.abc import Iterable

from proofs_check.results import ClaimResult, to_json_value

#: the directory of a full run's --out that holds the witness files
WITNESS_DIR = "witnesses"


def witness_file_name(claim_id: str) -> str:
    """``eq:dotE`` -> ``eq.dotE.json``."""
    return claim_id.replace(":", ".") + ".json"


def render_witnesses(results: Iterable[ClaimResult]) -> dict[str, str]:
    """File name -> JSON text, for each claim with a check that recorded witnesses or was rechecked."""
    out = {}
    for r in results:
        checks = {c.name: {"status": c.status.value, "strength": c.strength.value if c.strength else None,
                           "rechecked": c.rechecked, "recheck": c.recheck, "witnesses": list(c.witnesses),
                           "omitted": c.witnesses_omitted}
                  for c in r.checks if c.witnesses or c.recheck}
        if checks:
            doc = {"claim": r.id, "statement": r.statement, "checks": checks}
            out[witness_file_name(r.id)] = json.dumps(to_json_value(doc), indent=1, sort_keys=True,
                                                      ensure_ascii=False) + "\n"
    return out
