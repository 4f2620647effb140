"""Certified checks of Section 4 (sec:massera): a Krawczyk proof of a periodic orbit.

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: th:Massera_red.
"""

from __future__ import annotations

from proofs_check.certified.arbexpr import ball_dict
from proofs_check.checks.certified.common import TOLERANCE
from proofs_check.config import RunConfig
from proofs_check.results import Status, Verdict


def krawczyk_verdict(result, model_name: str) -> Verdict:
    """A unique periodic orbit in a box, proved by Krawczyk's operator K(X) inside X."""
    from proofs_check.certified.nonlinear import KrawczykResult
    assert isinstance(result, KrawczykResult)
    details = {"box": [ball_dict(b) for b in result.box], "image": [ball_dict(b) for b in result.image],
               "spectral_radius_DPi": ball_dict(result.spectral_radius)}
    scope = f"{model_name}: one nonlinear (cubic) model, a box of radius {float(result.box[0].rad()):.1g}"
    if result.proved:
        stable = " and locally exponentially stable (rho(D Pi) < 1 on the box)" if result.spectral_radius < 1 else ""
        return Verdict(Status.HOLDS, scope,
                       "Krawczyk's operator maps the box into its interior: a unique T-periodic solution starts in "
                       f"the box{stable}, as th:contrazione and cor:Massera_loc predict", tolerance=TOLERANCE,
                       details=details)
    return Verdict(Status.UNDETERMINED, scope, "K(X) is not inside X: no proof in this box", tolerance=TOLERANCE,
                   details=details)


def check_cubic_periodic_orbit_certified(cfg: RunConfig) -> Verdict:
    """A certified unique periodic orbit of a two-block crawler with cubic friction (stretch item)."""
    from proofs_check.certified.nonlinear import krawczyk_periodic_orbit
    from proofs_check.examples import cubic_two_block_model
    model = cubic_two_block_model()
    return krawczyk_verdict(krawczyk_periodic_orbit(model), model.name)
