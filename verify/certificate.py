"""The certificate of a model's gait, as ``verify certify`` prints it and ``verify model --certify``
adds it to the model report: ball-arithmetic enclosures (python-flint/Arb) of the periodic state, the
geometric phase, the mean velocity and the monodromy's spectral radius, what was proved in words, and
the theorem instance it gives (th:Massera_red with the certified orbit as the bounded solution).

Paper: th:Massera_red, eq:linear (viscous models), stmt:nonresonant.
"""

from __future__ import annotations

from typing import Any

from proofs_check.errors import MasseraCheckError
from proofs_check.model import CrawlerModel


def certificate(model: CrawlerModel) -> dict[str, Any]:
    """The certificate of ``model`` as JSON data: ``status``, the balls ``{mid, rad}``, ``proved``, and
    ``consequence`` when an orbit was proved; ``status: undetermined`` with ``reason`` when nothing
    could be certified (a non-analytic law, no a-priori enclosure). Raises MasseraCheckError when the
    model has no T-periodic state to certify."""
    from proofs_check.certified.linear import certify
    from proofs_check.certified.nonlinear import krawczyk_periodic_orbit, non_analytic_reason
    from proofs_check.checks.certified.massera import theorem_instance
    from proofs_check.dynamics.simulate import law_is_viscous
    from proofs_check.errors import IntegrationError
    from proofs_check.prediction import dynamics_scope

    scope = dynamics_scope(model)
    if not scope.cycle:  # no T-periodic state exists to certify (F not T-periodic, or not Lipschitz)
        raise MasseraCheckError(f"no certificate for {model.name}: {scope.cycle_reason}",
                                fix="certify needs T-periodic, locally Lipschitz friction (hyp:A1, hyp:A2)")
    viscous = all(law_is_viscous(law) for law in model.friction)
    reason = None if viscous else non_analytic_reason(model)
    proved = False
    if reason:  # a kink: Taylor's theorem does not apply, so nothing is certified (a result, not an error)
        cert = {"model": model.name, "status": "undetermined", "reason": reason, "proved": f"nothing: {reason}"}
    elif viscous:
        cert = certify(model).to_dict()
        cert["status"] = "proved"
        cert["proved"] = ("the unique T-periodic state of the linear system eq:linear lies in state0; spectral radius "
                          f"of the monodromy <= {cert['spectral_radius']['mid'] + cert['spectral_radius']['rad']:.6g}")
        proved = True
    else:
        try:
            orbit = krawczyk_periodic_orbit(model)
            cert, proved = orbit.to_dict(), orbit.proved
        except IntegrationError as exc:  # no a-priori enclosure: nothing certified, which is a result
            cert = {"model": model.name, "status": "undetermined", "reason": exc.one_line(),
                    "proved": f"nothing: {exc.one_line()}"}
    cert["viscous"] = viscous
    if cert.get("status") != "undetermined" and proved:
        cert["consequence"] = theorem_instance(model)
    return cert
