"""``limit``: a rational function of ``variable`` tends to ``value`` (oo or -oo) as it tends to +oo: the
numerator's degree in it exceeds the denominator's, and both leading coefficients have coefficients of one
sign in positive unknowns (positive names, pi, E, roots of polynomials with positive coefficients in them).
Rejected when the degrees or the signs give another limit."""

from __future__ import annotations

import re
from typing import Any

from proofs_check.recheck import polynomials, syntax


def _lead(ring: polynomials.Ring, p: Any, i: int, positive: set[str]) -> tuple[int, int]:
    """(p's degree in variable i, the sign of its leading coefficient, 0 when the pattern does not show it)."""
    top = max((e[i] for e, _ in p.terms()), default=-1)
    lead = [(e, c) for e, c in p.terms() if e[i] == top]
    for text, j in ring.index.items():
        a = ring.atoms[text]
        if j != i and any(e[j] for e, _ in lead) and text not in positive | {"pi", "E"} and not (
                a.root and a.radicand is not None and text != "I"
                and polynomials.positive_coefficients(a.radicand, positive, strict=True)):
            return top, 0
    signs = {1 if c > 0 else -1 for _, c in lead}
    return top, (signs.pop() if len(signs) == 1 else 0)


def recheck(data: Any) -> Any:
    from proofs_check import recheck as rc  # the package imports this module

    var, target, tree = str(data["variable"]), {"oo": 1, "-oo": -1}[data["value"]], syntax.parse(data["expr"])
    ring = polynomials.Ring(tree)
    if var not in ring.index or any(var in re.findall(r"\w+", t) for t in ring.index if t != var):
        return rc.Outcome(rc.NOT_RECHECKED, f"{var} is not one unknown of a rational function")
    (dn, sn), (dd, sd) = (_lead(ring, ring.reduce(p), ring.index[var], set(data.get("positive", ())))
                          for p in ring.read(tree))
    why = f"degrees {dn}, {dd} in {var}, leading signs {sn}, {sd}"
    if dn > dd and sn * sd == target:
        return rc.Outcome(rc.RECHECKED, why)
    return rc.Outcome(rc.REJECTED if dn <= dd or sn * sd == -target else rc.NOT_RECHECKED,
                      f"{why}: not {data['value']}")
