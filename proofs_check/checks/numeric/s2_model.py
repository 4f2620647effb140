"""Numeric checks of Section 2 (sec:model): global existence of solutions.

Paper: th:glob_existence.
"""

from __future__ import annotations

import numpy as np

from proofs_check.checks.numeric.cycles import counted, counterexample
from proofs_check.config import RunConfig
from proofs_check.dynamics.simulate import simulate
from proofs_check.errors import IntegrationError
from proofs_check.examples import EX_RESONANCE_INITIAL, ex_nonresonant, ex_resonance
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.results import Status, Strength, Verdict


def check_glob_existence(cfg: RunConfig, *, models: tuple[CrawlerModel, ...] | None = None) -> Verdict:
    """th:glob_existence: forward existence with growing energy input (ex:resonance over long horizons), and
    the kinetic energy below the appendix's Gronwall bound (C_0 + C^ t / 2) e^{C^ t}, C^ = |l|_inf / sqrt(m_min).

    Paper: th:glob_existence, sec:globalexistence.
    """
    t_end = 1000.0 if cfg.thorough else 100.0
    rows = []
    ok = True
    for model in ((ex_resonance(), ex_nonresonant()) if models is None else models):
        x1, v1, x2, v2 = EX_RESONANCE_INITIAL
        y0 = np.array([x1, x2, v1, v2])
        ts = np.linspace(0.0, t_end, int(20 * t_end) + 1)
        try:
            tr = simulate(model, y0, (0.0, t_end), coords="full", t_eval=ts, rtol=1e-10, atol=1e-10)
        except IntegrationError as exc:
            rows.append({"model": model.name, "error": exc.one_line(), "initial_state": y0.tolist()})
            ok = False
            continue
        kin = 0.5 * np.sum(model.m[:, None] * tr.v**2, axis=0)
        z = tr.z
        C0 = 0.5 * float(model.m @ y0[2:] ** 2) + 0.5 * float(np.sum(model.apply_Ash(apply_P(y0[:2])) * apply_P(y0[:2])))
        ell = np.max(np.abs(np.stack([model.ell(t) for t in np.linspace(0, model.T, 401)])))
        Chat = float(np.sqrt(model.n) * ell / np.sqrt(np.min(model.m)))
        log_bound = np.log(C0 + Chat * ts / 2) + Chat * ts
        margin = float(np.min(log_bound - np.log(np.maximum(kin, 1e-300))))
        good = margin > 0
        ok &= good
        rows.append({"model": model.name, "t_end": t_end, "max_kinetic": float(np.max(kin)),
                     "max_shape": float(np.max(np.abs(z))), "C_hat": Chat, "log_margin_to_gronwall": margin})
        if not good:
            rows[-1]["initial_state"] = y0.tolist()
    details: dict = {"models": rows}
    if not ok:
        bad = next(r for r in rows if "error" in r or r["log_margin_to_gronwall"] <= 0)
        details["counterexample"] = counterexample(
            bad["model"], bad["initial_state"], **({"integration_failed": bad["error"]} if "error" in bad else
                                                   {"log_margin_to_gronwall": bad["log_margin_to_gronwall"],
                                                    "max_kinetic": bad["max_kinetic"]}))
    return Verdict(
        Status.HOLDS if ok else Status.FAILS,
        scope=f"{counted(r['model'] for r in rows)} over [0, {t_end:g}] (ex:resonance's energy grows)",
        evidence=("solutions exist on the whole horizon; kinetic energy (max " + ", ".join(
            f"{r.get('max_kinetic', float('nan')):.4g}" for r in rows) + ") below the Gronwall bound (log margin >= "
            f"{min(r.get('log_margin_to_gronwall', -1.0) for r in rows):.3g})") if ok else
        (f"the solution of {details['counterexample']['model']} from the recorded start "
         + ("does not exist on the whole horizon: " + details["counterexample"]["integration_failed"]
            if "integration_failed" in details["counterexample"] else
            f"exceeds the Gronwall bound (log margin {details['counterexample']['log_margin_to_gronwall']:.3g})")),
        tolerance="integration at rtol 1e-10 (the bound is many orders above the energy; only blow-up would matter)",
        strength=Strength.EVIDENCE, details=details)
