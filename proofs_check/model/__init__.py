"""The crawler of Section 2: n blocks on a line, active elastic links, friction; its reduced system.

- :mod:`.crawler`: the model, :class:`CrawlerModel` (validated on construction; its sympy forms and its
  numeric right-hand sides), P and P^T, and :func:`reconstruct` (lemma:reconst);
- :mod:`.rest_lengths`: the load-time checks of hyp:A5 on the rest lengths L_i: T-periodic (frequency
  test, sympy, a grid) and bounded (no pole, real).

M x'' + F(t, x') + A x - l(t) = 0 with A = P^T A_sh P and l(t) = P^T A_sh L(t) (eq:Aenergy). The
reduced system in the shape z = P x and the velocities v is eq:reduced; the reconstruction of x from
(z, v) is lemma:reconst, with geometric phase g = int_0^T v_1 dt (eq:reconstruction).

The sympy forms are the definitions; the numeric right-hand sides are written by hand on the hot path
(O(n) per evaluation, no dense n x n matrix for scalar stiffness) and pinned to the lambdified sympy
forms by ``tests/test_model.py``.

Paper: eq:massmatrix, hyp:A5, eq:Aenergy, eq:2n_system, eq:reduced, lemma:reconst, eq:reconstruction.
"""

from proofs_check.model.crawler import (
    PD_RTOL,
    SYMBOLIC_MAX_N,
    CrawlerModel,
    InitialState,
    apply_P,
    apply_PT,
    projection_matrix,
    reconstruct,
)
from proofs_check.model.rest_lengths import (
    PERIODIC_SYMBOLIC_MAX_NESTING,
    PERIODIC_SYMBOLIC_MAX_NODES,
    PERIODIC_SYMBOLIC_MAX_POWER,
    PERIODICITY_GRID,
    PERIODICITY_NOT_SHOWN,
    PERIODICITY_RTOL,
    POLE_GRID,
    POLE_RTOL,
    TEMPLATE_CHUNK,
    _check_periodic_family,
)

__all__ = [
    "PD_RTOL", "PERIODICITY_GRID", "PERIODICITY_NOT_SHOWN", "PERIODICITY_RTOL", "SYMBOLIC_MAX_N", "PERIODIC_SYMBOLIC_MAX_NODES",
    "PERIODIC_SYMBOLIC_MAX_POWER", "PERIODIC_SYMBOLIC_MAX_NESTING", "POLE_GRID", "POLE_RTOL", "TEMPLATE_CHUNK",
    "projection_matrix", "apply_P", "apply_PT", "InitialState", "CrawlerModel", "reconstruct",
]
