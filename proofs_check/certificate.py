"""The certificate of a model's gait (``verify certify``, ``verify model --certify``): ball-arithmetic
enclosures (python-flint/Arb) of the periodic state, the geometric phase, the mean velocity and the
monodromy's spectral radius, what was proved in words, and the theorem instance it gives
(th:Massera_red with the certified orbit as the bounded solution).

It composes the certified engines (:mod:`proofs_check.certified`: the exact linear certificate of
viscous models, Krawczyk's operator for the others) with the hypotheses (A1)-(A5) and the dynamics'
scope, so it lives above all three, beside :mod:`proofs_check.prediction`.

Paper: th:Massera_red, eq:linear (viscous models), stmt:nonresonant.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from proofs_check.errors import IntegrationError, MasseraCheckError
from proofs_check.model import PERIODICITY_NOT_SHOWN, CrawlerModel
from proofs_check.results import Method, Status, Strength

#: the hypotheses of th:Massera_red
MASSERA_HYPOTHESES = ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5")
#: the consequence th:Massera_red gives a certified orbit of a model satisfying (A1)-(A5)
MASSERA_CONSEQUENCE = ("unique globally attracting relative-periodic gait (th:Massera_red with the certified orbit "
                       "as the bounded solution)")


def massera_hypotheses(model: CrawlerModel) -> tuple[bool, list[str]]:
    """Whether (A1)-(A5) are all decided ``holds`` by certified or symbolic checks, and one line per hypothesis."""
    from proofs_check.hypotheses import check_hypotheses

    report = check_hypotheses(model)
    rows, ok = [], True
    for hid in MASSERA_HYPOTHESES:
        v = report[hid]
        exact = v.method in (Method.CERTIFIED, Method.SYMBOLIC)
        ok = ok and v.status is Status.HOLDS and exact
        rows.append(f"{hid}: {v.status.value} ({v.method.value})")
    return ok, rows


def theorem_instance(model: CrawlerModel) -> dict[str, Any]:
    """What th:Massera_red gives a certified periodic orbit of ``model`` (a bounded solution of eq:reduced).

    With (A1)-(A5) certified (``applies``), the model has a unique globally attracting
    relative-periodic gait, the one enclosed: strength ``proof``, scope this instance. Otherwise the
    hypotheses' verdicts say why the theorem is silent.
    """
    ok, rows = massera_hypotheses(model)
    if not ok:
        return {"claim": "th:Massera_red", "applies": False, "hypotheses": rows,
                "consequence": "none: (A1)-(A5) are not all certified, so global attraction is not proved"}
    return {"claim": "th:Massera_red", "applies": True, "consequence": MASSERA_CONSEQUENCE,
            "strength": Strength.PROOF.value, "scope": f"instance: the model {model.name}", "hypotheses": rows}


@dataclass(frozen=True)
class GaitCertificate:
    """A model's certified gait: ``status`` ("proved", "undetermined", or the Krawczyk result's own),
    ``proved`` (what was proved, in words; "nothing: <why>" when nothing was), ``viscous`` (which
    certifier ran: the exact linear one for viscous laws), ``enclosures`` (the certifier's JSON data:
    balls ``{mid, rad}`` of the state, phase, mean velocity, spectral radius, ...), ``reason`` (why
    nothing was certified) and ``consequence`` (:func:`theorem_instance`, when an orbit was proved)."""

    model: str
    status: str
    proved: str
    viscous: bool
    enclosures: Mapping[str, Any] = field(default_factory=dict)
    reason: str | None = None
    consequence: Mapping[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        """The certificate as JSON data (``verify certify --json``, model.json's ``certificate``)."""
        out = {**self.enclosures, "model": self.model, "status": self.status, "proved": self.proved}
        if self.reason is not None:
            out["reason"] = self.reason
        if self.consequence is not None:
            out["consequence"] = dict(self.consequence)
        return out


def certify_gait(model: CrawlerModel) -> GaitCertificate:
    """The certificate of ``model``'s gait (see :class:`GaitCertificate`); ``status: undetermined`` with
    its ``reason`` when nothing could be certified (a non-analytic law, no a-priori enclosure). Raises
    MasseraCheckError when the model has no T-periodic state to certify.

    Paper: th:Massera_red, eq:linear, stmt:nonresonant.
    """
    from proofs_check.certified.linear import certify
    from proofs_check.certified.nonlinear import krawczyk_periodic_orbit, non_analytic_reason
    from proofs_check.dynamics.simulate import law_is_viscous
    from proofs_check.prediction import dynamics_scope

    scope = dynamics_scope(model)
    if not scope.cycle:  # no T-periodic state exists to certify (F not T-periodic, or not Lipschitz)
        raise MasseraCheckError(f"no certificate for {model.name}: {scope.cycle_reason}",
                                fix="certify needs T-periodic, locally Lipschitz friction (hyp:A1, hyp:A2)")
    _require_shown_periodic(model)
    viscous = all(law_is_viscous(law) for law in model.friction)
    reason = None if viscous else non_analytic_reason(model)
    if reason:  # a kink: Taylor's theorem does not apply, so nothing is certified (a result, not an error)
        return GaitCertificate(model.name, "undetermined", f"nothing: {reason}", viscous, reason=reason)
    if viscous:
        data = certify(model).to_dict()
        rho = data["spectral_radius"]
        return _finished(model, data, "proved", True, viscous,
                         "the unique T-periodic state of the linear system eq:linear lies in state0; spectral radius "
                         f"of the monodromy <= {rho['mid'] + rho['rad']:.6g}")
    try:
        orbit = krawczyk_periodic_orbit(model)
    except IntegrationError as exc:  # no a-priori enclosure: nothing certified, which is a result
        return GaitCertificate(model.name, "undetermined", f"nothing: {exc.one_line()}", viscous,
                               reason=exc.one_line())
    data = orbit.to_dict()
    return _finished(model, data, str(data.get("status")), orbit.proved, viscous, data["proved"])


def _require_shown_periodic(model: CrawlerModel) -> None:
    """Refuse a model whose T-periodicity is not shown by an argument: a certificate of "a unique
    T-periodic solution" needs F(t + T, v) = F(t, v) (hyp:A1) and L(t + T) = L(t) proved, not only
    unrefuted on a grid of times (t sin(16 pi t) vanishes on every t = j/16).

    Paper: hyp:A1, hyp:A5.
    """
    from proofs_check.hypotheses.model import law_facts
    from proofs_check.results import Status

    for expr in dict.fromkeys(law.expr for law in model.friction):
        found = law_facts(expr, model.period).periodicity
        if found.status is not Status.HOLDS:
            raise MasseraCheckError(f"no certificate for {model.name}: F = {expr} is not shown to be T-periodic "
                                    f"({found.evidence})", fix="certify needs friction shown T-periodic (hyp:A1)")
    for field_name, how in (model.validation or {}).items():
        if field_name.startswith("rest_lengths") and f"T-periodic: {PERIODICITY_NOT_SHOWN}" in str(how):
            raise MasseraCheckError(f"no certificate for {model.name}: the rest lengths are T-periodic only on a grid "
                                    "of times, not shown by the frequency test or sympy",
                                    fix="write the rest lengths so that every t sits in sin, cos or tan (hyp:A5)")


def _finished(model: CrawlerModel, data: dict[str, Any], status: str, proved: bool, viscous: bool,
              in_words: str) -> GaitCertificate:
    rest = {k: v for k, v in data.items() if k not in ("model", "status", "proved", "reason", "consequence")}
    consequence = theorem_instance(model) if status != "undetermined" and proved else None
    return GaitCertificate(str(data.get("model", model.name)), status, in_words, viscous, rest,
                           reason=data.get("reason"), consequence=consequence)
