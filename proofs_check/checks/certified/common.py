"""What the certified checks share: the certified gait of Example ex:linear, the tolerance statement.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: ex:linear.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from proofs_check.certified.linear import CertifiedGait, certify, max_radius
from proofs_check.config import RunConfig
from proofs_check.examples import ex_linear

#: the range of n of the spectral checks: n = 2..50 (thorough runs go to 100)
N_RANGE = (2, 50)


N_RANGE_THOROUGH = (2, 100)


#: ex:linear's constants for Section 7's thresholds: mu_hat = min mu_i = 1, C_f = sup mu_i = 3
EX_LINEAR_CONSTANTS = {"n": 2, "k": sp.Integer(1), "m": sp.Integer(1), "mu_hat": sp.Integer(1), "C_f": sp.Integer(3)}


TOLERANCE = ("none: ball arithmetic (python-flint/Arb, 128 bits) with a rigorous Cauchy-majorant bound on each "
             "Taylor step's remainder; the decision is a strict comparison of balls, so it is a proof")


@lru_cache(maxsize=4)
def certified_ex_linear() -> CertifiedGait:
    # ex:linear's certificate is shared by three checks; it takes ~0.3 s
    return certify(ex_linear())


def gait_details(g: CertifiedGait) -> dict:
    # no timing here: details go into the reports, which must not change between runs (benchmarks time it)
    d = g.to_dict()
    return {k: d[k] for k in ("state0", "geometric_phase", "mean_velocity", "spectral_radius", "det_monodromy",
                              "liouville_det", "multipliers", "spectral_radius_norm_bound", "steps", "order", "max_tail")} | {
        "monodromy_max_radius": max_radius(g.monodromy)}


# ---------------------------------------------------------------------------------------- Section 7
def spectral_n_range(cfg: RunConfig) -> range:
    lo, hi = N_RANGE_THOROUGH if cfg.thorough else N_RANGE
    return range(lo, hi + 1)
