"""Certified checks of Section 4 (sec:massera): Krawczyk proofs of periodic orbits, and theorem instances.

A certified periodic orbit is a bounded solution of eq:reduced. Where (A1)-(A5) are certified for
the model, th:Massera_red then turns it into a proof, for that model, of a unique globally attracting
relative-periodic gait (the orbit the Krawczyk box holds).

Ball arithmetic (python-flint/Arb); each verdict states the working precision.

Paper: th:Massera_red, th:contrazione, cor:Massera_loc.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from proofs_check.certificate import MASSERA_CONSEQUENCE, MASSERA_HYPOTHESES, massera_hypotheses, theorem_instance  # noqa: F401 (re-export)
from proofs_check.certified.arbexpr import ball_dict
from proofs_check.config import RunConfig
from proofs_check.model import CrawlerModel
from proofs_check.results import Status, Strength, Verdict

ORBIT_TOLERANCE = ("none: ball arithmetic (python-flint/Arb, 128 bits); interval Taylor flow with Lagrange remainder "
                   "over a Picard a-priori box, variational equation on the box; the decision K(X) inside int X is a "
                   "strict comparison of balls, so it is a proof")


def krawczyk_verdict(result, model_name: str) -> Verdict:
    """A unique periodic orbit in a box, proved by Krawczyk's operator K(X) inside X."""
    from proofs_check.certified.nonlinear import KrawczykResult
    assert isinstance(result, KrawczykResult)
    details = orbit_details(result)
    scope = f"{model_name}: one nonlinear model, a box of radius {float(result.box[0].rad()):.1g}"
    if result.proved:
        stable = " and locally exponentially stable (rho(D Pi) < 1 on the box)" if result.stable else ""
        return Verdict(Status.HOLDS, scope,
                       "Krawczyk's operator maps the box into its interior: a unique T-periodic solution starts in "
                       f"the box{stable}, as th:contrazione and cor:Massera_loc predict", tolerance=ORBIT_TOLERANCE,
                       details=details)
    return Verdict(Status.UNDETERMINED, scope, "K(X) is not inside X: no proof in this box", tolerance=ORBIT_TOLERANCE,
                   details=details)


def orbit_details(result) -> dict[str, Any]:
    """The JSON numbers of a Krawczyk result a report keeps (no timing: reports are deterministic)."""
    d = result.to_dict()
    return {"box": d["box"], "image": d["krawczyk_image"], "state0": d["state0"],
            "geometric_phase": d["geometric_phase"], "mean_velocity": d["mean_velocity"],
            "spectral_radius_DPi": d["spectral_radius"], "steps": d["steps"], "order": d["order"],
            "point_steps": d["point_steps"], "point_order": d["point_order"]}


@lru_cache(maxsize=2)
def _cubic_orbit():
    # shared by the two checks below (~2 s)
    from proofs_check.certified.nonlinear import krawczyk_periodic_orbit
    from proofs_check.examples import cubic_two_block_model
    return krawczyk_periodic_orbit(cubic_two_block_model())


def check_cubic_periodic_orbit_certified(cfg: RunConfig) -> Verdict:
    """A certified unique periodic orbit of a two-block crawler with cubic friction (stretch item)."""
    from proofs_check.examples import cubic_two_block_model
    return krawczyk_verdict(_cubic_orbit(), cubic_two_block_model().name)


def massera_instance_verdict(model: CrawlerModel, result) -> Verdict:
    """th:Massera_red for one model: (A1)-(A5) certified, a certified periodic orbit, hence the theorem's gait."""
    ok, rows = massera_hypotheses(model)
    details = orbit_details(result) | {"hypotheses": rows}
    scope = f"the model {model.name} (n = {model.n}, non-viscous friction), an instance of th:Massera_red"
    if not result.proved:
        return Verdict(Status.UNDETERMINED, scope, f"no certified orbit: {result.reason}", tolerance=ORBIT_TOLERANCE,
                       details=details)
    if not ok:
        return Verdict(Status.UNDETERMINED, scope, "a certified orbit, but (A1)-(A5) are not all certified: "
                       + "; ".join(rows), tolerance=ORBIT_TOLERANCE, details=details)
    g = ball_dict(result.geometric_phase)
    return Verdict(Status.HOLDS, scope,
                   f"(A1)-(A5) certified ({'; '.join(rows)}) and a certified T-periodic solution (a bounded one): "
                   f"{result.proved_text()}; so th:Massera_red applies, and the periodic solution it asserts is this "
                   f"one (geometric phase {g['mid']:.12g} +- {g['rad']:.1e})",
                   tolerance=ORBIT_TOLERANCE, details=details, strength=Strength.INSTANCE,
                   consequences=f"{MASSERA_CONSEQUENCE}: proved for this model")


def check_massera_red_instance_certified(cfg: RunConfig) -> Verdict:
    """th:Massera_red's conclusion proved for a nonlinear model satisfying (A1)-(A5) (mu_i v + v^3 friction)."""
    from proofs_check.examples import cubic_two_block_model
    return massera_instance_verdict(cubic_two_block_model(), _cubic_orbit())
