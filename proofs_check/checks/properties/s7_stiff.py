"""Property checks of Section 7 (sec:stiff): the terms of eq:dotV on drawn stiff models.

Paper: eq:dotV, lemma:stiff_dissip.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp
from hypothesis import strategies as st

from proofs_check import strategies as strat
from proofs_check.checks.properties.runner import (
    PropertyFailure,
    describe_model,
    property_verdict,
    run_configured,
    with_models,
)
from proofs_check.config import RunConfig
from proofs_check.model import CrawlerModel, apply_P
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Verdict


# ----------------------------------------------------------------------------- lemma:stiff_dissip
@st.composite
def _scalar_stiff_models(draw) -> tuple[CrawlerModel, float, float, float]:
    """(model, mu_hat, C_f, k): equal masses m, one law, A_sh = k I with C_f < 4k(1 - cos(pi/n))."""
    n = draw(st.integers(2, 6))
    period = draw(strat.periods())
    law, mu_hat, lip = draw(strat.lipschitz_friction_laws(period))
    margin = draw(st.integers(2, 30)) / 10
    k = sp.Rational(math.ceil(float(lip) * (1 + margin) / strat.stiff_bound(1.0, n) * 100), 100)
    m = draw(st.sampled_from([sp.Integer(1), sp.Rational(1, 2), sp.Integer(2)]))
    model = CrawlerModel(name=f"drawn stiff n={n}", period=period, masses=(m,) * n, stiffness=k,
                         friction=(law,) * n, rest_lengths=draw(strat.rest_lengths(n, period)))
    return model, float(mu_hat), float(lip), float(k)



@functools.lru_cache(maxsize=1)
def dotV_coefficients():
    """eq:dotV's two coefficients as the registry prints them (parts coef_dz, coef_z), as numeric
    functions of (mu_hat, m, delta, k, C_f, lambda_min)."""
    st = paper_statement("eq:dotV")
    args = [SYMBOLS[s] for s in ("mu_hat", "m", "delta", "k", "C_f", "lambda_min")]
    return tuple(sp.lambdify(args, st.part(name).parse(st.part(name).printed, where=f"eq:dotV.{name}"), "math")
                 for name in ("coef_dz", "coef_z"))


def dotV_terms(model: CrawlerModel, delta: float, mu: float, C_f: float, t: float, z: np.ndarray,
               xdot: np.ndarray) -> tuple[float, float]:
    """V' along the orbit at (t, z, x') exactly, and the right-hand side of eq:dotV before c_1.

    z'' = P x'' = -P M^-1 F - B (z - L) with B = P M^-1 P^T A_sh (eq:z_second_order: Psi - B (z - L) for
    equal masses m, B = P P^T A_sh / m), and V = |z'|^2/2 + <B z, z>/2 + (delta/k) <z, z'> differentiated
    as it is: d/dt <B z, z>/2 = <(B + B^T)/2 z, z'>, which the paper writes <B z, z'> (the same when B is
    symmetric, as for A_sh = k I; not for a general SPD A_sh: the gap of check_dotV). k is the smallest
    eigenvalue of A_sh, lambda_min the smallest eigenvalue of B (real: B is similar to a symmetric
    matrix), m the mean mass (the paper's m for equal masses). The bound is eq:dotV with its linear term
    written out, c_1(|zd| + |z|) -> |<B L, zd>| + (delta/k)|<B L, z>|, which is what the proof bounds by
    c_1(...).
    """
    n = model.n
    masses = np.asarray(model.m, dtype=float)
    m = float(np.mean(masses))
    Ash = np.asarray(model.Ash, dtype=float)
    k = float(np.linalg.eigvalsh(Ash)[0])
    P = np.diff(np.eye(n), axis=0)
    B = P @ np.diag(1 / masses) @ P.T @ Ash
    f = model.F(t, xdot)
    zd = apply_P(xdot)
    L = model.L(t)
    zdd = -P @ (f / masses) - B @ (z - L)
    sym = (B + B.T) / 2
    vdot = zdd @ zd + (sym @ z) @ zd + delta / k * zd @ zd + delta / k * z @ zdd
    lam = float(np.min(np.linalg.eigvals(B).real))
    coef_dz, coef_z = dotV_coefficients()
    values = (mu, m, delta, k, C_f, lam)
    quad = coef_dz(*values) * (zd @ zd) + coef_z(*values) * (z @ z)
    linear = abs((B @ L) @ zd) + delta / k * abs((B @ L) @ z)
    return float(vdot), float(quad + linear)


#: the seed of each example's sampled states, drawn with the model (so an example is a function of
#: its drawn value alone, wherever it is computed, and hypothesis shrinks the seed with the model)
SAMPLE_SEEDS = st.integers(0, 2**32 - 1)

#: states sampled along each drawn model by check_prop_stiff_dotV
DOTV_STATES = 50


def dotV_example(drawn: tuple[tuple[CrawlerModel, float, float, float], int]) -> float:
    """One example of :func:`check_prop_stiff_dotV`: the largest relative slack of eq:dotV over
    DOTV_STATES states sampled with the drawn seed, or the failure."""
    (model, mu, lip, k), sample_seed = drawn
    rng = np.random.default_rng(sample_seed)
    m = float(np.mean(model.m))
    n = model.n
    bound = min(2 * mu * k / (2 * m + lip), k / 2, k * k / m * (1 - math.cos(math.pi / n)))
    delta = 0.5 * bound  # inside eq:delta_cond
    worst = -math.inf
    for _ in range(DOTV_STATES):
        t = float(rng.uniform(0, model.T))
        scale = 10.0 ** rng.uniform(-1, 3)
        z = rng.normal(size=n - 1) * scale
        xdot = rng.normal(size=n) * scale
        vdot, rhs = dotV_terms(model, delta, mu, lip, t, z, xdot)
        slack = (vdot - rhs) / (1 + abs(rhs))
        worst = max(worst, slack)
        if slack > 1e-9:
            raise PropertyFailure(f"V' = {vdot:.6g} exceeds the bound {rhs:.6g} of eq:dotV on {model.name}",
                                  {"model": describe_model(model), "t": t, "initial_state": [*z.tolist(), *xdot.tolist()],
                                   "z": z.tolist(), "xdot": xdot.tolist(), "V_dot": vdot, "bound": rhs,
                                   "relative_slack": slack, "delta": delta, "C_f": lip, "mu_hat": mu,
                                   "sample_seed": sample_seed})
    return worst


def check_prop_stiff_dotV(cfg: RunConfig, *,
                          models: tuple[tuple[CrawlerModel, float, float], ...] | None = None) -> Verdict:
    """eq:dotV at sampled states of drawn stiff models, and dissipativity (lemma:stiff_dissip).

    ``models`` replaces the drawn models by (model, mu_hat, C_f), the constants eq:dotV is asserted with;
    any masses and SPD A_sh (the tests pass controls where the bound must fail: F = -v/2, which violates
    (A4), asserted with mu_hat = 1/2; unequal masses, outside (A6); a general SPD A_sh, the gap of
    check_dotV, where d/dt <B z, z>/2 is not <B z, z'>). The drawn models are the case the proof covers:
    equal masses and A_sh = k I.

    Paper: lemma:stiff_dissip, eq:dotV, eq:delta_cond.
    """
    if models is None:
        strategy = st.tuples(_scalar_stiff_models(), SAMPLE_SEEDS)
        drawn = "drawn stiff models (corrected (A6), A_sh = k I, n = 2..6)"
    else:
        given = tuple((mdl, float(mu), float(C_f), float(np.linalg.eigvalsh(mdl.Ash)[0])) for mdl, mu, C_f in models)
        strategy = with_models(given, SAMPLE_SEEDS)
        drawn = "given models " + ", ".join(f"{mdl.name} (mu_hat = {mu:g}, C_f = {C_f:g})" for mdl, mu, C_f, _ in given)
    run = run_configured(strategy, dotV_example, cfg, default=15, thorough=300)
    return property_verdict(run, scope=f"{drawn}, {DOTV_STATES} random states each over 4 decades of amplitude",
                    holds="V' <= the bound of eq:dotV at every sampled state; largest relative slack {worst:.2e} "
                          "(negative: the bound held with room)",
                    tolerance="V' - bound <= 1e-9 (1 + |bound|): exact arithmetic up to double rounding",
                    what="eq:dotV")
