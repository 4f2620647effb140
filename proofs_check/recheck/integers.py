"""``integer-identity``: an expression that is 0 for every integer value of its ``integer`` names (such as
sin(2 pi h + pi/2) - 1): the identity test of :mod:`.polynomials` with two more relations, sin(pi N) = 0 and
cos(pi N)^2 = 1 for N a product of integer names, and the values of cos and sin at pi and pi/2. Not reduced,
it is rejected at one point (integer where the names are) where a ball excludes 0."""

from __future__ import annotations

import contextlib
import re
from typing import Any

from flint import fmpq_mpoly

from proofs_check.recheck import polynomials, syntax, values

#: (cos, sin) at the basic angles pi and pi/2 (as :func:`polynomials.angle_terms` writes them)
_VALUES = {"pi": (-1, 0), "(pi)/2": (0, 1)}


class IntegerRing(polynomials.Ring):
    """The ring of :mod:`.polynomials` with the relations of integer names (set ``integer`` before reducing)."""

    integer: frozenset[str] = frozenset()

    def relations(self) -> list[tuple[int, int, fmpq_mpoly]]:
        out = []
        for text, i in self.index.items():
            m = re.fullmatch(r"(cos|sin)\((.*)\)", text)
            if m and m[2] in _VALUES:
                out.append((i, 1, self.const(_VALUES[m[2]][m[1] == "sin"])))
            elif m and set(m[2].split("*")) - self.integer == {"pi"}:  # pi times a product of integer names
                out.append((i, 1, self.const(0)) if m[1] == "sin" else (i, 2, self.const(1)))
        return out + super().relations()


def recheck(data: Any) -> Any:
    from proofs_check import recheck as rc  # the package imports this module

    tree, integer = syntax.parse(data["expr"]), frozenset(data.get("integer", ()))
    ring = IntegerRing(tree)
    ring.integer = integer
    if ring.reduce(ring.read(tree)[0]).is_zero():
        return rc.Outcome(rc.RECHECKED, "its numerator reduces to 0, also by sin(pi N) = 0 for integer N")
    for point in values.sample_points(syntax.names(tree), set(data.get("positive", ())), data["expr"], 8,
                                      integer=integer):  # one point where a ball excludes 0 refutes it
        with contextlib.suppress(syntax.Unsupported):
            if values.excludes_zero(values.at_precision(tree, point)):
                return rc.Outcome(rc.REJECTED, f"not 0 at {point}")
    return rc.Outcome(rc.NOT_RECHECKED, "the relations do not reduce it, and 8 points do not refute it")
