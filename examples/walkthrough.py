"""A walk through Gidoni & Margheri's paper with the massera-check API, section by section.

Run from a checkout:  python3 examples/walkthrough.py   (about 10-15 s)

Each block prints a header naming the paper's section and labels, computes something with the
toolkit and prints what it found; read the source next to the output. Nothing here is hard-coded:
every number printed was computed in this run.

Paper: Sections 2-7 (eqcrawl, eq:reduced, th:contrazione, ex:resonance, th:attractor_viscous,
ex:linear, prop:incomp, stmt:eig-PPT).
"""

from __future__ import annotations

import pathlib
import sys

try:
    import proofs_check  # noqa: F401
except ImportError:  # run from a checkout without installing: the package sits next to examples/
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

import numpy as np
import sympy as sp

from proofs_check import claims
from proofs_check.config import RunConfig
from proofs_check.dynamics.floquet import floquet
from proofs_check.dynamics.gait import gait
from proofs_check.dynamics.periodic import find_cycle
from proofs_check.dynamics.simulate import simulate
from proofs_check.examples import EX_RESONANCE_INITIAL, ex_linear, ex_resonance
from proofs_check.explore import ResonantLaw, evaluate_law, fit_growth, peak_amplitudes

try:  # the hypothesis checker is optional in older checkouts
    from proofs_check.hypotheses import check_hypotheses
except ImportError:  # pragma: no cover - present in this repository
    check_hypotheses = None


def header(text: str) -> None:
    print()
    print("=" * 78)
    print(text)
    print("=" * 78)


def show_claim(claim_id: str) -> None:
    """Run one claim of the registry and print its verdict and the evidence of each check."""
    result = claims.get(claim_id).run(RunConfig())
    print(f"claim {claim_id}: {result.status.value}  ({result.title})")
    for check in result.checks:
        print(f"  - {check.method.value} check {check.name}: {check.status.value}")
        print(f"    evidence: {check.evidence}")
        if check.corrected:
            print(f"    corrected statement (LaTeX): {check.corrected}")


def main() -> None:
    """Print the walkthrough."""
    lin, res = ex_linear(), ex_resonance()

    header("Section 2 (sec:model, eqcrawl): the crawler, a chain of blocks with active elastic links")
    for model in (lin, res):
        print(f"{model.name}: n = {model.n}, T = {sp.sstr(model.period)}, masses {[sp.sstr(m) for m in model.masses]}, "
              f"A_sh = {sp.sstr(model.stiffness)}")
        print(f"  rest length L_1(t) = {sp.sstr(model.rest_length_exprs[0])}")
        for i, law in enumerate(model.friction, start=1):
            print(f"  friction F_{i}(t, v) = {sp.sstr(law.expr)}")

    if check_hypotheses is not None:
        header("Section 2 (hyp:A1-hyp:A5): which hypotheses each example satisfies (certified)")
        for model in (lin, res):
            report = check_hypotheses(model)
            print(f"{model.name}: " + ", ".join(f"{v.id} {v.status.value}" for v in report.verdicts
                                                 if v.id.startswith("hyp:A") or v.id == "eq:viscous"))
            print(f"  hyp:A4: {report['hyp:A4'].evidence}")

    header("Section 3 (eq:reduced): the reduced system in the shape z = P x and the velocities v")
    state, rhs = lin.reduced_system()
    for s, r in zip(state, rhs):
        print(f"  d/dt {s} = {sp.sstr(sp.simplify(r))}")
    print("The position of the crawler drops out (translation symmetry eq:symmetryaction); lemma:reconst rebuilds it.")

    header("Section 4 (ex:resonance, eq:res_osc): bounded friction loses against internal resonance")
    x1, v1, x2, v2 = EX_RESONANCE_INITIAL
    t_end = 60.0
    ts = np.linspace(0.0, t_end, 6001)
    tr = simulate(res, np.array([x1, x2, v1, v2]), (0.0, t_end), coords="full", t_eval=ts)
    growth = fit_growth(*peak_amplitudes(ts, tr.z[0], res.T))
    print(f"fig:resonance's solution: peak |z| = {growth.last_peak:.2f} at t = {t_end:g}, still growing "
          f"{growth.slope:.3f} per unit time ({growth.relative_change:.0%} over the last quarter)")
    strong = ResonantLaw(mu=0.3)
    out = evaluate_law(strong)
    print(f"the same forcing with strongly monotone f = {strong.label()}: {out.classification}, cycle amplitude "
          f"{out.cycle_amplitude:.4f} vs the damped-oscillator prediction 2kA/(mu sqrt(2k)) = {out.predicted_linear:.4f}")
    print("(the open question, whether hyp:A4 always wins, is searched by proofs_check.explore.explore_resonance)")

    header("Section 5 (th:attractor_viscous) and Section 6 (ex:linear): the limit cycle and the gait")
    orbit = find_cycle(lin)
    fl = floquet(lin, orbit)
    ga = gait(lin, orbit)
    print(f"cycle of {lin.name} found by '{orbit.method}', error estimate {orbit.error_estimate:.1e}")
    print("Floquet multipliers: " + ", ".join(f"{m.real:+.5f}{m.imag:+.5f}i" for m in fl.multipliers))
    print(f"spectral radius rho = {fl.spectral_radius:.5f} < 1 (th:attractor_viscous: exponential attraction)")
    print(f"geometric phase g* = {ga.geometric_phase:.6f}")
    print(f"mean velocity = {ga.mean_velocity:.5f} per unit time")

    header("Section 6 (prop:incomp) and Section 7 (stmt:eig-PPT): claims from the registry")
    show_claim("prop:incomp")
    show_claim("stmt:eig-PPT")
    print()
    print("More: 'verify claims --list', 'verify demo resonance', 'verify explore resonance'.")


if __name__ == "__main__":
    main()
