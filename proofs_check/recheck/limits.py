"""``limit``: a rational function of ``variable`` tends to ``value`` (oo or -oo) as it tends to +oo: the
numerator's degree in it exceeds the denominator's, and both leading coefficients have coefficients of one
sign in positive unknowns (positive names, pi, E, roots of polynomials with positive coefficients in them)."""

from __future__ import annotations

import re
from typing import Any

from proofs_check.recheck import polynomials, syntax


def _lead_sign(ring: polynomials.Ring, p: Any, i: int, positive: set[str]) -> tuple[int, int]:
    """(degree of p in variable i, the sign of its leading coefficient or 0 when the pattern does not show it)."""
    terms = list(p.terms())
    top = max((e[i] for e, _ in terms), default=-1)
    lead = [(e, c) for e, c in terms if e[i] == top]
    for text, j in ring.index.items():
        atom = ring.atoms[text]
        if j != i and any(e[j] for e, _ in lead) and not (text in positive or text in ("pi", "E") or (
                atom.root and atom.radicand is not None and text != "I"
                and polynomials.positive_coefficients(atom.radicand, positive, strict=True))):
            return top, 0
    signs = {1 if c > 0 else -1 for _, c in lead}
    return top, (signs.pop() if len(signs) == 1 else 0)


def recheck(data: Any) -> Any:
    from proofs_check import recheck as rc  # the package imports this module

    var, target = str(data["variable"]), {"oo": 1, "-oo": -1}[data["value"]]
    tree = syntax.parse(data["expr"])
    ring = polynomials.Ring(tree)
    if var not in ring.index or any(var in re.findall(r"\w+", t) for t in ring.index if t != var):
        return rc.Outcome(rc.NOT_RECHECKED, f"{var} is not one unknown of a rational function")
    positive = set(data.get("positive", ()))
    (dn, sn), (dd, sd) = (_lead_sign(ring, ring.reduce(p), ring.index[var], positive) for p in ring.read(tree))
    if dn > dd and sn * sd == target:
        return rc.Outcome(rc.RECHECKED, f"degree {dn} over degree {dd} in {var}, leading coefficients of signs {sn}, {sd}")
    return rc.Outcome(rc.REJECTED if dn <= dd or sn * sd == -target else rc.NOT_RECHECKED,
                      f"degrees {dn}, {dd} in {var} and leading signs {sn}, {sd} do not give {data['value']}")
