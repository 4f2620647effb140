"""``sine-zero`` witnesses: sin(angle) = 0 because the angle is pi times an integer.

The angle is read as a sum of rational multiples of products of names (:mod:`.polynomials`); it is
**rechecked** when every term is pi times an integer coefficient times nonnegative powers of names the
witness lists as ``integer`` (so angle / pi is an integer at every integer point). Otherwise sin(angle)
is evaluated at seeded integer points: a ball without 0 **rejects** it; else it is not rechecked.
"""

from __future__ import annotations

import ast
from collections.abc import Mapping
from typing import Any

from proofs_check.recheck import polynomials, syntax, values


def recheck(data: Mapping[str, Any]) -> Any:
    """Decide a ``sine-zero`` witness (returns the package's Outcome)."""
    from proofs_check.recheck import NOT_RECHECKED, RECHECKED, REJECTED, Outcome

    angle, integer = syntax.parse(data["angle"]), {str(x) for x in data.get("integer", ())}
    terms = polynomials._laurent(angle)
    if terms is not None and all(c.denominator == 1 and dict(m).get("pi") == 1
                                 and all(e > 0 and (x == "pi" or x in integer and x.isidentifier()) for x, e in m) for m, c in terms.items()):
        return Outcome(RECHECKED, "the angle is pi times a polynomial with integer coefficients in integer names")
    sine = ast.Call(ast.Name("sin", ast.Load()), [angle], [])
    for point in values.sample_points(syntax.names(angle), syntax.names(angle), data["angle"], 3, integer=integer):
        try:
            if values.excludes_zero(values.at_precision(sine, point)):
                return Outcome(REJECTED, f"sin(angle) is not 0 at the integer point {point}")
        except (syntax.Unsupported, ZeroDivisionError):
            continue
    return Outcome(NOT_RECHECKED, "the angle is not shown pi times an integer, and no point refutes it")
