"""What the general-n tests share: the late factor that makes a mutant agree with the truth for small n only,
a constant equal to 1 that sympy does not simplify, and a check run on a revision of its claim's parts."""

from __future__ import annotations

from collections.abc import Callable

from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged

#: 2(cos(pi/7) - cos(2 pi/7) + cos(3 pi/7)) = 1, an identity sympy does not see
DISGUISED_ONE = "2*(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7))"


def product(last: int) -> str:
    """(n-2)(n-3)...(n-last): zero for n = 2..last, nonzero after."""
    return "*".join(f"(n - {k})" for k in range(2, last + 1))


def run_revised(fn: Callable, claim: str, texts: dict[str, str] | None = None, cfg: RunConfig | None = None):
    """``fn`` (a check that judges ``claim``'s statement) on the statement with ``texts`` replacing parts (as
    printed when None)."""
    j = Judged(statement(claim))
    return fn(cfg if cfg is not None else RunConfig(), j.with_texts("test", texts) if texts else j)
