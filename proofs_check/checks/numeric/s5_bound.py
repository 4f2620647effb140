"""Numeric checks of Section 5 (sec:bound): the attractor for viscous friction and for a stiff body.

Paper: th:attractor_viscous, th:attractor_stiff, hyp:stiffbody.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from proofs_check.checks.numeric.cycles import (
    SAME_CYCLE_ATOL,
    counted,
    counterexample,
    paper_cycle,
    random_states,
    without_cycle,
)
from proofs_check.checks.properties.s5_bound import (
    DISSIPATIVITY_EXCESS,
    DISSIPATIVITY_GROWTH,
    dissipativity,
)
from proofs_check.config import RunConfig
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import convergence
from proofs_check.dynamics.periodic import newton_shooting
from proofs_check.errors import IntegrationError
from proofs_check.examples import (
    constant_viscous,
    ex_linear,
    lipschitz_chain,
    weak_stiff_model,
)
from proofs_check.friction import FrictionLaw
from proofs_check.model import CrawlerModel
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS
from proofs_check.prose import said
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


def check_attractor_viscous(cfg: RunConfig, *, rate_factor: float = 1.0,
                            models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:attractor_viscous: multipliers inside the unit circle, exponential convergence at rate -log(rho)/T.

    ``rate_factor`` scales the predicted rate (1 for the theorem; a test alters it); ``models`` (default
    ex:linear and constant-viscous chains n = 3, 5) lets a test feed a viscous model with no attractor.

    Paper: th:attractor_viscous, eq:linear.
    """
    periods = 18
    rows = []
    failures: list[dict] = []
    rng = np.random.default_rng(cfg.seed + 2)
    for model in ((ex_linear(), constant_viscous(3), constant_viscous(5)) if models is None else models):
        orbit = paper_cycle(model)
        fl = floquet(model, orbit)
        n = model.n
        y0 = np.concatenate([rng.standard_normal(n) * 3.0, rng.standard_normal(n) * 3.0])
        conv = convergence(model, orbit, y0, periods)
        rel = abs(conv.rate - rate_factor * fl.rate) / abs(rate_factor * fl.rate)
        good = fl.spectral_radius < 1.0 and rel <= 0.15
        rows.append({"model": model.name, "spectral_radius": fl.spectral_radius, "predicted_rate": fl.rate,
                     "fitted_rate": conv.rate, "relative_difference": rel,
                     "liouville_discrepancy": fl.liouville.discrepancy if fl.liouville else None})
        if not good:
            failures.append(counterexample(model, y0, spectral_radius=fl.spectral_radius, predicted_rate=fl.rate,
                                           claimed_rate=rate_factor * fl.rate, fitted_rate=conv.rate,
                                           relative_difference=rel,
                                           final_distance=float(max(conv.shape[-1], conv.velocity[-1]))))
    ok = not failures
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{counted(r['model'] for r in rows)} (linear case, all multipliers computed)",
        evidence=("rho = " + ", ".join(f"{r['spectral_radius']:.4g}" for r in rows) + (" < 1" if ok else "")
                  + "; fitted rates " + ", ".join(f"{r['fitted_rate']:.4g}" for r in rows) + " vs predicted "
                  + ", ".join(f"{r['predicted_rate']:.4g}" for r in rows)
                  + ("" if ok else f"; fails on {failures[0]['model']}")),
        tolerance=("fitted rate within 15% of -log(rho)/T: the max-norm of a sum of modes decays as rho^j times a "
                   "bounded oscillating factor (complex multipliers), which moves a fitted slope over ~15 periods "
                   "by a few percent; Liouville discrepancy <= 1e-6"),
        strength=Strength.EVIDENCE,
        details={"models": rows, **({"counterexample": failures[0]} if failures else {})})


def stiff_thresholds(n: int, k: float) -> dict:
    """(A6)'s threshold on C_f at (n, k), as printed and as corrected (the registry's part ``threshold``
    of hyp:stiffbody, parsed and evaluated), and 2k lambda_min(P P^T) computed from the matrix."""
    P = np.diff(np.eye(n), axis=0)
    lam = float(np.linalg.eigvalsh(P @ P.T)[0])
    part = paper_statement("hyp:stiffbody").part("threshold")
    at = {SYMBOLS["n"]: n, SYMBOLS["k"]: k}
    value = lambda text: float(part.parse(text, where="hyp:stiffbody.threshold").subs(at))  # noqa: E731
    return {"lambda_min_PPt": lam, "corrected": value(part.corrected), "printed": value(part.printed),
            "2k_lambda_min": 2 * k * lam}


def _lipschitz_on_grid(law: FrictionLaw, T_: float) -> float:
    """sup |f_v(t, v)| on a grid of t in [0, T] and v in [-10, 10] (the laws used here attain it in there)."""
    vs = np.linspace(-10, 10, 4001)
    return max(float(np.max(np.abs(law.dv(t, vs)))) for t in np.linspace(0, T_, 41))


def check_attractor_stiff(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """th:attractor_stiff under the corrected (A6) C_f < 4k(1 - cos(pi/n)): one attractor, found from many starts.

    Also records a model between the corrected and the printed threshold (where the printed (A6) holds
    but the proof's eigenvalue bound does not): the numerics find an attractor there too, so no
    counterexample to the theorem with the printed hypothesis is known from this check. ``model``
    replaces the main case (a test passes one that drops (A4)).

    Paper: th:attractor_stiff, hyp:stiffbody, lemma:stiff_dissip.
    """
    rng = np.random.default_rng(cfg.seed + 4)
    starts = cfg.budget(3, 10)
    # f = (3/2 + sin(2 pi t)/2) v + tanh(2 v)/2: mu_hat = 1, C_f = 2 + 1 = 3
    law_mu = sp.Rational(3, 2) + sp.sin(2 * sp.pi * T) / 2
    main = lipschitz_chain(4, 5, mu=law_mu, a=sp.Rational(1, 2), eps=sp.Rational(1, 2)) if model is None else model
    cases = [("main", main), ("between thresholds", lipschitz_chain(4, 2, mu=law_mu, a=sp.Rational(1, 2),
                                                                      eps=sp.Rational(1, 2)))]
    rows = []
    for label, mdl in cases:
        n, k = mdl.n, float(mdl.k_scalar)
        th = stiff_thresholds(n, k)
        C_f = _lipschitz_on_grid(mdl.friction[0], mdl.T)
        row = {"case": label, "model": mdl.name, "n": n, "k": k, "C_f": C_f, **th,
               "corrected_A6": bool(C_f < th["corrected"]), "printed_A6": bool(C_f < th["printed"])}
        try:
            base = paper_cycle(mdl)
            gaps = [(float(np.max(np.abs(newton_shooting(mdl, initial=y0).state0 - base.state0))), y0)
                    for y0 in random_states(rng, mdl, starts, 4.0)]
            spread, worst_start = max(gaps, key=lambda g: g[0])
            rho = floquet(mdl, base).spectral_radius
            row.update(fixed_point_spread=spread, spectral_radius=rho,
                       attractor_found=bool(spread <= SAME_CYCLE_ATOL and rho < 1))
            if not row["attractor_found"]:
                row["counterexample"] = counterexample(
                    mdl, worst_start if spread > SAME_CYCLE_ATOL else base.state0, fixed_point_spread=spread,
                    spectral_radius=rho, first_cycle=base.state0.tolist())
        except IntegrationError as exc:
            row.update(attractor_found=False, reason=exc.one_line())
            if label == "main":
                refuted, info = without_cycle(mdl, exc.one_line())
                row["counterexample" if refuted else "no_cycle"] = info
        rows.append(row)
    m0, gap = rows
    scope = (f"1 model: {m0['model']} (C_f = {m0['C_f']:.3g} < 4k(1 - cos(pi/n)) = {m0['corrected']:.4g}: corrected "
             "(A6) holds); a second between the thresholds recorded")
    if not m0["corrected_A6"]:
        return Verdict(Status.UNDETERMINED, scope=m0["model"],
                       evidence=f"the model does not satisfy the corrected (A6): C_f = {m0['C_f']:.4g} >= {m0['corrected']:.4g}",
                       strength=Strength.EVIDENCE, details={"cases": rows})
    ok = m0["attractor_found"]
    if not ok and "counterexample" not in m0:
        return Verdict(Status.UNDETERMINED, scope,
                       f"no cycle found on {m0['model']}, and its solutions are not measured unbounded: {m0['reason']}",
                       strength=Strength.EVIDENCE, details={"cases": rows})
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=scope,
        evidence=((f"one attracting cycle from {starts} starts (spread {m0['fixed_point_spread']:.2g}, rho = "
                   f"{m0['spectral_radius']:.4g})") if ok else
                  f"no attracting cycle on {m0['model']}: " + (
                      f"its solutions grow (exponent {m0['counterexample']['growth_exponent']:.3g})"
                      if "growth_exponent" in m0.get("counterexample", {}) else
                      f"fixed-point spread {m0.get('fixed_point_spread', float('nan')):.3g}, rho = "
                      f"{m0.get('spectral_radius', float('nan')):.4g}"))
        + (f"; between thresholds (k = 2: corrected {gap['corrected']:.4g} < C_f = {gap['C_f']:.3g} < printed "
           f"{gap['printed']:.4g}) an attractor is {said(gap['attractor_found'], 'found there too', 'not found there')}"),
        tolerance=(f"fixed points equal to {SAME_CYCLE_ATOL:g}; multipliers from a Liouville-checked monodromy; C_f "
                   "as sup |f_v| on a grid (the laws' sup is at v = 0, on the grid)"),
        consequences=("the theorem is checked under the corrected hyp:stiffbody (pi/n); with the printed pi/(n-1) "
                      "the proof's bound lambda_min(B) >= 2k(1 - cos(pi/(n-1)))/m is false, the theorem is not refuted"),
        strength=Strength.EVIDENCE,
        details={"cases": rows, **({} if ok else {"counterexample": m0["counterexample"]})})


# ----------------------------------------------------------------------------- weaker (A6)
def check_weaker_A6_numeric(cfg: RunConfig, *, model: CrawlerModel | None = None) -> Verdict:
    """The weakened (A6) in action: lemma:stiff_dissip's and th:attractor_stiff's conclusions on a model
    with C_f = 13 > 4 k (1 - cos(pi/(n-1))) = 4, which violates (A6) as printed and as corrected.

    Dissipativity is measured by :func:`dissipativity` (the solutions' window maxima stop growing and
    enter one set); the attractor by a cycle with spectral radius < 1. ``model`` replaces the weak-stiff
    model (a test passes the unbounded ex:resonance).

    Paper: hyp:stiffbody, lemma:stiff_dissip, th:attractor_stiff (are the hypotheses needed?).
    """
    from proofs_check.dynamics.floquet import floquet
    from proofs_check.dynamics.periodic import find_cycle

    model = weak_stiff_model() if model is None else model
    C_f = _lipschitz_on_grid(model.friction[0], model.T)
    row: dict = {"model": model.name, "n": model.n, "C_f": C_f}
    if model.k_scalar is not None:
        th = stiff_thresholds(model.n, float(model.k_scalar))
        row.update(k=float(model.k_scalar), printed_threshold=th["printed"], corrected_threshold=th["corrected"])
    scope = (f"1 model: {model.name} (n = {model.n}, C_f = {C_f:.3g}"
             + (f"; printed threshold {row['printed_threshold']:.3g}, corrected {row['corrected_threshold']:.3g}"
                if "k" in row else "") + ")")
    tolerance = (f"growth exponent of the window maxima <= {DISSIPATIVITY_GROWTH} and far-start excess <= "
                 f"{DISSIPATIVITY_EXCESS} (see check_prop_stiff_dissipative); cycle to 1e-10 with "
                 "Liouville-checked monodromy, rho < 1 strictly")
    try:
        found = dissipativity(model)
    except IntegrationError as exc:
        return Verdict(Status.UNDETERMINED, scope, f"dissipativity could not be decided: {exc.one_line()}",
                       tolerance=tolerance, strength=Strength.EVIDENCE, details=row)
    row.update(growth_exponent=found.growth, excess=found.excess, dissipativity_periods=found.periods)
    if not found.dissipative:
        return Verdict(Status.FAILS, scope,
                       f"not dissipative: {found.reason} (growth exponent {found.growth:.3g}, excess {found.excess:.3g})",
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={**row, "dissipativity": found.details(), "counterexample": found.counterexample()})
    try:
        orbit = find_cycle(model)
        rho = floquet(model, orbit).spectral_radius
    except IntegrationError as exc:
        return Verdict(Status.UNDETERMINED, scope, f"dissipative (growth exponent {found.growth:.2e}), but no cycle "
                       f"was found: {exc.one_line()}", tolerance=tolerance, strength=Strength.EVIDENCE, details=row)
    row.update(spectral_radius=rho)
    if not rho < 1:
        return Verdict(Status.FAILS, scope, f"the cycle is not attracting: rho = {rho:.6g} >= 1",
                       tolerance=tolerance, strength=Strength.EVIDENCE,
                       details={**row, "counterexample": {"model": model.name, "initial_state": list(orbit.state0),
                                                          "spectral_radius": rho}})
    below = "k" in row and C_f >= row["printed_threshold"] and C_f >= row["corrected_threshold"]
    return Verdict(Status.HOLDS, scope,
                   f"dissipative (window maxima stop growing: growth exponent {found.growth:.2e} <= "
                   f"{DISSIPATIVITY_GROWTH}; far start's excess {found.excess:.2e} <= {DISSIPATIVITY_EXCESS}) and an "
                   f"attracting cycle (rho = {rho:.4f} < 1)"
                   + (", although (A6) fails both as printed and corrected: the stiffness bound is not needed for "
                      "the conclusion, as the weakest-hypothesis check of hyp:stiffbody proves" if below else ""),
                   tolerance=tolerance, strength=Strength.EVIDENCE, details=row)
