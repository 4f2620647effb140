"""Run options and the numerical defaults shared by several layers.

The bottom of the import graph, beside :mod:`proofs_check.results`: it imports nothing of the project.
A default used by one module only lives in that module, with its reason; the ones here are read by
more than one layer (checks, demos, the reports' metadata).
"""

from __future__ import annotations

from dataclasses import dataclass

#: default seed of every randomised computation (property checks, random initial states of the
#: numeric checks and of ``verify model``); recorded in every report
DEFAULT_SEED = 20261213

#: largest relative increase of E (eq:defE) between samples that still counts as "E does not increase",
#: at the numeric checks' integrator rtol 1e-12: integration noise is ~1e-11 relative, so 1e-8 leaves
#: three orders of margin while any real increase (which would be O(1) relative) is far above it
E_INCREASE_RTOL = 1e-8
#: the same bound for the property checks, which integrate at rtol 1e-10 (PROPERTY_RTOL): noise there
#: is ~1e-9 relative, so the bound is ten times looser than E_INCREASE_RTOL
PROPERTY_E_INCREASE_RTOL = 1e-7


@dataclass(frozen=True)
class RunConfig:
    """Options every check receives.

    ``n_max`` bounds the concrete-n loops of symbolic checks (the general-n argument is separate);
    ``thorough`` raises the budgets of property checks; ``seed`` seeds every random draw;
    ``examples`` overrides the property checks' example counts (0: each check's own default);
    ``jobs`` and ``scheduler`` say where a property check may compute its drawn examples (local
    processes, or the address of a Dask scheduler): they change how long a check takes, never its
    result, so reports do not record them.
    """

    seed: int = DEFAULT_SEED
    thorough: bool = False
    n_max: int = 12
    examples: int = 0
    jobs: int = 1
    scheduler: str | None = None

    def budget(self, default: int, thorough: int) -> int:
        """The number of drawn examples for a property check."""
        if self.examples:
            return self.examples
        return thorough if self.thorough else default
