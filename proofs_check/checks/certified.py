"""Certified checks ``cfg -> Verdict`` for the lead to wire into the claims registry (method certified).

Each decision is a comparison of balls (a ball entirely below 1, a ball excluding 0, a value
outside every eigenvalue interval), so it is a proof modulo the correctness of Arb and of the
integrator's remainder bound; no tolerance is involved. Each check has a parametrised core (model,
formula) that the tests call with deliberately wrong input.

Paper: th:attractor_viscous, eq:linear_homogeneous, stmt:ex-linear-competent (Section 6);
stmt:eig-PPT, stmt:lambda-min-B, hyp:stiffbody, eq:delta_cond (Section 7); stmt:res-alpha (Section 4).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from proofs_check.certified.arbexpr import ball_dict, eval_constant, working_precision
from proofs_check.certified.constants import (EIG_CORRECTED, EIG_PRINTED, J_SYM, K_SYM, N_SYM_LOCAL,
                                              STIFF_CORRECTED, STIFF_PRINTED, certify_alpha, compare_spectrum,
                                              stiff_constants)
from proofs_check.certified.linear import CertifiedGait, certify, max_radius
from proofs_check.config import RunConfig
from proofs_check.results import Verdict
from proofs_check.model import CrawlerModel
from proofs_check.examples import ex_linear
from proofs_check.results import Status
from proofs_check.symbols import T

#: the range of n of the spectral checks (the brief: n = 2..50; thorough runs go to 100)
N_RANGE = (2, 50)
N_RANGE_THOROUGH = (2, 100)
#: ex:linear's constants for Section 7's thresholds: mu_hat = min mu_i = 1, C_f = sup mu_i = 3
EX_LINEAR_CONSTANTS = {"n": 2, "k": sp.Integer(1), "m": sp.Integer(1), "mu_hat": sp.Integer(1), "C_f": sp.Integer(3)}

TOLERANCE = ("none: ball arithmetic (python-flint/Arb, 128 bits) with a rigorous Cauchy-majorant bound on each "
             "Taylor step's remainder; the decision is a strict comparison of balls, so it is a proof")


@lru_cache(maxsize=4)
def _certified_ex_linear() -> CertifiedGait:
    # ex:linear's certificate is shared by three checks; it takes ~0.3 s
    return certify(ex_linear())


def _gait_details(g: CertifiedGait) -> dict:
    # no timing here: details go into the reports, which must not change between runs (benchmarks time it)
    d = g.to_dict()
    return {k: d[k] for k in ("state0", "geometric_phase", "mean_velocity", "spectral_radius", "det_monodromy",
                              "liouville_det", "multipliers", "spectral_radius_norm_bound", "steps", "order", "max_tail")} | {
        "monodromy_max_radius": max_radius(g.monodromy)}


# ---------------------------------------------------------------------------------------- Section 6
def attractor_verdict(gait: CertifiedGait) -> Verdict:
    """th:attractor_viscous for one model: certified spectral radius of Phi(T) < 1, Liouville consistent."""
    rho = ball_dict(gait.spectral_radius)
    if not gait.liouville_consistent:
        return Verdict(Status.UNDETERMINED, f"model {gait.model}",
                       "the certified det Phi(T) disagrees with Liouville's formula: the certificate is invalid",
                       tolerance=TOLERANCE, details=_gait_details(gait))
    if gait.contracting:
        status, what = Status.HOLDS, "< 1: all characteristic multipliers lie inside the unit disc"
    elif gait.spectral_radius > 1:
        status, what = Status.FAILS, "> 1: a multiplier lies outside the unit disc"
    else:
        status, what = Status.UNDETERMINED, "straddles 1"
    return Verdict(status, f"model {gait.model} (n = {len(gait.v0)}), one viscous model",
                   f"certified spectral radius of the monodromy Phi(T) in [{rho['mid'] - rho['rad']:.6g}, "
                   f"{rho['mid'] + rho['rad']:.6g}] {what} ({gait.spectral_method}; independently "
                   f"rho <= min_k ||Phi^k||^(1/k) <= {float(gait.spectral_radius_norm.upper()):.6g}); exponential "
                   "convergence with rate at least -log(rho)/T", tolerance=TOLERANCE,
                   consequences="the exponential convergence of th:attractor_viscous and the unique gait of ex:linear",
                   details=_gait_details(gait))


def check_attractor_viscous_certified(cfg: RunConfig) -> Verdict:
    """th:attractor_viscous on ex:linear: the certified spectral radius of Phi(T) is < 1."""
    return attractor_verdict(_certified_ex_linear())


def liouville_verdict(model: CrawlerModel, gait: CertifiedGait, formula: sp.Expr) -> Verdict:
    """eq:linear_homogeneous via Liouville: the certified det Phi(T) must contain ``formula``'s value.

    ``formula`` is a sympy constant (the closed form of det Phi(T) being tested), e.g.
    exp(-int_0^T sum mu_i/m_i dt) = e^{-4} for ex:linear.
    """
    printed_eq = sp.latex(sp.Eq(sp.Symbol(r"\det \Phi(T)"), formula, evaluate=False))
    with working_precision():
        exact = eval_constant(formula, where="Liouville formula")
        det = gait.det_monodromy
        details = {"det_monodromy": ball_dict(det), "formula_value": ball_dict(exact),
                   "liouville_quadrature": ball_dict(gait.liouville_det)}
        if det.contains(exact) and det.overlaps(gait.liouville_det):
            return Verdict(Status.HOLDS, f"model {model.name}",
                           f"the enclosure of det Phi(T) (radius {float(det.rad()):.2g}) contains the Liouville value "
                           f"{sp.latex(formula)} = exp(int_0^T tr A~) and overlaps Arb's quadrature of it",
                           tolerance=TOLERANCE, printed=printed_eq, details=details)
        if det.overlaps(exact):
            return Verdict(Status.UNDETERMINED, f"model {model.name}",
                           f"the enclosure of det Phi(T) = {det} overlaps {sp.latex(formula)} = {exact} without "
                           "containing it", tolerance=TOLERANCE, printed=printed_eq, details=details)
        return Verdict(Status.FAILS, f"model {model.name}",
                       f"the enclosure of det Phi(T) = {det} excludes {sp.latex(formula)} = {exact}",
                       tolerance=TOLERANCE, printed=printed_eq, details=details)


def ex_linear_liouville_formula(model: CrawlerModel | None = None) -> sp.Expr:
    """exp(-int_0^T sum mu_i/m_i dt) in closed form (sympy integrate), e^{-4} for ex:linear."""
    model = model or ex_linear()
    trace = sum(law.viscous_coefficient() / m for law, m in zip(model.friction, model.masses))
    return sp.exp(-sp.integrate(trace, (T, 0, model.period)))


def check_linear_homogeneous_certified(cfg: RunConfig) -> Verdict:
    """eq:linear_homogeneous on ex:linear: Liouville's det Phi(T) = e^{-4} contained, multipliers inside |z| < 1."""
    gait = _certified_ex_linear()
    v = liouville_verdict(ex_linear(), gait, ex_linear_liouville_formula())
    if v.status is not Status.HOLDS or not gait.contracting:
        return v if v.status is not Status.HOLDS else attractor_verdict(gait)
    mods = [ball_dict(abs(m)) for m in gait.multipliers]
    return Verdict(Status.HOLDS, "ex:linear (n = 2)",
                   v.evidence + f"; the {len(mods)} certified multipliers have moduli "
                   + ", ".join(f"{d['mid']:.6f}" for d in mods) + " < 1",
                   tolerance=TOLERANCE, printed=v.printed, details=v.details | _gait_details(gait))


def competent_verdict(gait: CertifiedGait) -> Verdict:
    """stmt:ex-linear-competent: the certified mean velocity g*/T of the gait excludes 0."""
    mv = ball_dict(gait.mean_velocity)
    if gait.mean_velocity.contains(0):
        return Verdict(Status.UNDETERMINED, f"model {gait.model}",
                       f"the enclosure of the mean velocity {mv['mid']:.3g} +- {mv['rad']:.2g} contains 0",
                       tolerance=TOLERANCE, details=_gait_details(gait))
    return Verdict(Status.HOLDS, f"model {gait.model}, its unique gait",
                   f"certified mean velocity of the limit gait g*/T = {mv['mid']:.12f} +- {mv['rad']:.1e} != 0 "
                   f"(geometric phase per period g* = int_0^T v_1*)", tolerance=TOLERANCE,
                   consequences="ex:linear is competent, in contrast with prop:incomp (constant friction)",
                   details=_gait_details(gait))


def check_ex_linear_competent_certified(cfg: RunConfig) -> Verdict:
    """stmt:ex-linear-competent: ex:linear's certified limit mean velocity is nonzero."""
    return competent_verdict(_certified_ex_linear())


# ---------------------------------------------------------------------------------------- Section 7
def _n_range(cfg: RunConfig) -> range:
    lo, hi = N_RANGE_THOROUGH if cfg.thorough else N_RANGE
    return range(lo, hi + 1)


def eig_verdict(ns: range, printed: sp.Expr = EIG_PRINTED, corrected: sp.Expr = EIG_CORRECTED) -> Verdict:
    """stmt:eig-PPT: certify the spectrum of P P^T from ``corrected``, test ``printed`` against it."""
    comps = [compare_spectrum(n, printed, corrected) for n in ns]
    scope = f"n = {ns.start}..{ns.stop - 1}, j = 1..n-1"
    details = {"per_n": {c.n: {"printed_excluded": list(c.printed_excluded),
                               "printed_contained": list(c.printed_contained),
                               "lambda_min": ball_dict(c.lambda_min) if c.lambda_min is not None else None}
                      for c in comps}}
    tol = ("none: Sylvester-inertia counts of P P^T - x I in 128-bit ball arithmetic at x = c_j -+ 2^-80 prove one "
           "eigenvalue in each interval; a value outside all intervals is not an eigenvalue")
    if not all(c.corrected_all_contained for c in comps):
        bad = [c.n for c in comps if not c.corrected_all_contained]
        return Verdict(Status.UNDETERMINED, scope, f"the corrected formula could not be certified for n = {bad}",
                       tolerance=tol, printed=sp.latex(printed), details=details)
    wrong = [c.n for c in comps if c.printed_excluded]
    if not wrong:
        if all(len(c.printed_contained) == c.n - 1 for c in comps):
            return Verdict(Status.HOLDS, scope, "every printed value lies in a certified eigenvalue enclosure",
                           tolerance=tol, printed=sp.latex(printed), details=details)
        return Verdict(Status.UNDETERMINED, scope, "some printed values are neither contained nor excluded",
                       tolerance=tol, printed=sp.latex(printed), details=details)
    n0 = wrong[0]
    lam0 = ball_dict(comps[0].lambda_min)["mid"]
    with working_precision():
        p0 = float(eval_constant(printed.subs({J_SYM: 1, N_SYM_LOCAL: n0})).mid())
    every = "every" if len(wrong) == len(comps) else f"{len(wrong)} of {len(comps)}"
    return Verdict(Status.MISPRINT, scope,
                   f"for {every} n in {ns.start}..{ns.stop - 1} the printed values are certified not to be "
                   f"eigenvalues (e.g. n = {n0}: smallest eigenvalue {lam0:.15g}, printed j = 1 value {p0:.15g}); "
                   "the corrected values enclose all n-1 eigenvalues (each in a certified interval of width 2^-79)",
                   tolerance=tol, printed=sp.latex(printed), corrected=sp.latex(corrected),
                   consequences=("stmt:lambda-min-B and hyp:stiffbody inherit the misprint (pi/(n-1) -> pi/n); they "
                                 "survive with the corrected constants; eq:delta_cond already uses pi/n"),
                   details=details)


def check_eig_PPT_certified(cfg: RunConfig) -> Verdict:
    """stmt:eig-PPT: the eigenvalues of P P^T for n = 2..50, printed vs corrected formula."""
    return eig_verdict(_n_range(cfg))


def check_lambda_min_B_certified(cfg: RunConfig) -> Verdict:
    """stmt:lambda-min-B: lambda_min(B) >= 2(k/m)(1 - cos(pi/(n-1))) for B = (k/m) P P^T (A_sh = k I).

    With k/m = 1 (both sides scale with k/m): the certified lambda_min(P P^T) lies below the printed
    bound for every n, so the inequality is false as printed; the corrected 2(1 - cos(pi/n)) is the
    certified smallest eigenvalue.
    """
    ns = _n_range(cfg)
    printed = 2 * (1 - sp.cos(sp.pi / (N_SYM_LOCAL - 1)))
    corrected = 2 * (1 - sp.cos(sp.pi / N_SYM_LOCAL))
    below, contained = [], []
    with working_precision():
        for n in ns:
            lam = compare_spectrum(n).lambda_min
            assert lam is not None, "the spectrum of P P^T is certified for every n (stmt:eig-PPT)"
            pb = eval_constant(printed.subs(N_SYM_LOCAL, n))
            cb = eval_constant(corrected.subs(N_SYM_LOCAL, n))
            if lam < pb:
                below.append(n)
            if cb.overlaps(lam):
                contained.append(n)
    lhs = sp.Symbol(r"\lambda_{\min}")
    scope = f"A_sh = k I, equal masses, n = {ns.start}..{ns.stop - 1}"
    if len(below) == len(ns) and len(contained) == len(ns):
        return Verdict(Status.MISPRINT, scope,
                       "for every n the certified lambda_min(B) = (k/m)(2 - 2cos(pi/n)) lies strictly below the printed "
                       "lower bound 2(k/m)(1 - cos(pi/(n-1))); the corrected bound holds with equality",
                       tolerance=TOLERANCE, printed=sp.latex(sp.Ge(lhs, K_SYM * printed)),
                       corrected=sp.latex(sp.Ge(lhs, K_SYM * corrected)),
                       consequences="eq:Vcoerc and eq:dotV use lambda_min > 0 only, which survives; hyp:stiffbody's "
                                    "threshold must use the corrected value", details={"n_below": below})
    return Verdict(Status.UNDETERMINED, scope, f"printed bound exceeded for n = {below}, corrected contained for "
                   f"n = {contained}", tolerance=TOLERANCE)


def stiffbody_verdict(ns: range, printed: sp.Expr = STIFF_PRINTED, corrected: sp.Expr = STIFF_CORRECTED) -> Verdict:
    """hyp:stiffbody: the printed threshold vs 2 m lambda_min(B), the value eq:dotV needs, for A_sh = k I."""
    larger, equal = [], []
    per_n = {}
    with working_precision():
        for n in ns:
            c = stiff_constants(n, sp.Integer(1), sp.Integer(1), sp.Integer(1), sp.Integer(0))
            need = 2 * c.m * c.lambda_min_B        # C_f < 2 m lambda_min(B) makes eq:dotV's |z|^2 coefficient < 0
            pb = eval_constant(printed.subs({K_SYM: 1, N_SYM_LOCAL: n}))
            cb = eval_constant(corrected.subs({K_SYM: 1, N_SYM_LOCAL: n}))
            if pb > need:
                larger.append(n)
            if cb.overlaps(need):
                equal.append(n)
            per_n[n] = {"printed": ball_dict(pb), "needed": ball_dict(need)}
        ex = stiff_constants(**EX_LINEAR_CONSTANTS)
    example = {"n": 2, "k": 1, "m": 1, "C_f": 3, "printed_threshold": ball_dict(ex.stiff_printed),
               "corrected_threshold": ball_dict(ex.stiff_corrected)}
    scope = f"A_sh = k I (k = 1; thresholds scale with k), n = {ns.start}..{ns.stop - 1}; ex:linear's constants"
    cf = sp.Symbol("C_f")
    if len(larger) == len(ns) and len(equal) == len(ns):
        return Verdict(Status.MISPRINT, scope,
                       "the printed threshold 4k(1 - cos(pi/(n-1))) exceeds 2 m lambda_min(B) = 4k(1 - cos(pi/n)) for "
                       f"every n (n = {ns.start}: {per_n[ns.start]['printed']['mid']:.6g}k vs "
                       f"{per_n[ns.start]['needed']['mid']:.6g}k), so a C_f between the two satisfies the printed (A6) while the "
                       "|z|^2 coefficient of eq:dotV, (delta/k)(C_f/(2m) - lambda_min), is >= 0 and the proof of "
                       "lemma:stiff_dissip stops; with the corrected threshold it is negative. ex:linear's constants "
                       f"(C_f = 3) satisfy both ({float(ex.stiff_corrected.mid()):g} and "
                       f"{float(ex.stiff_printed.mid()):g})",
                       tolerance=TOLERANCE, printed=sp.latex(sp.Lt(cf, printed)), corrected=sp.latex(sp.Lt(cf, corrected)),
                       consequences=("lemma:stiff_dissip and th:attractor_stiff hold under the corrected (A6) "
                                     "C_f < 4k(1 - cos(pi/n)), which is stronger than the printed one"),
                       details={"per_n": per_n, "ex_linear": example})
    if len(equal) == len(ns):
        return Verdict(Status.HOLDS, scope, "the threshold equals 2 m lambda_min(B) for every n", tolerance=TOLERANCE,
                       printed=sp.latex(sp.Lt(cf, printed)), details={"per_n": per_n, "ex_linear": example})
    return Verdict(Status.UNDETERMINED, scope, f"printed > needed for n = {larger}; corrected = needed for n = {equal}",
                   tolerance=TOLERANCE, details={"per_n": per_n})


def check_stiffbody_certified(cfg: RunConfig) -> Verdict:
    """hyp:stiffbody: printed vs corrected threshold, certified for n = 2..50 and ex:linear's constants."""
    return stiffbody_verdict(_n_range(cfg))


def delta_verdict(n: int, k: sp.Expr, m: sp.Expr, mu_hat: sp.Expr, C_f: sp.Expr, label: str) -> Verdict:
    """eq:delta_cond for one set of constants: the interval (0, delta_sup) is nonempty and at delta_sup
    V is positive definite and both quadratic coefficients of eq:dotV are <= 0 (< 0 below delta_sup)."""
    c = stiff_constants(n, k, m, mu_hat, C_f)
    details = {"delta_bounds": [ball_dict(b) for b in c.delta_bounds], "delta_sup": ball_dict(c.delta_sup),
               "lambda_min_B": ball_dict(c.lambda_min_B), "coercive_margin": ball_dict(c.coercive_margin),
               "dotV_z_coeff": ball_dict(c.dotV_z_coeff), "dotV_zdot_coeff_at_sup": ball_dict(c.dotV_zdot_coeff),
               "stiff_printed": ball_dict(c.stiff_printed), "stiff_corrected": ball_dict(c.stiff_corrected)}
    ok = (c.delta_sup > 0 and c.coercive_margin > 0 and c.dotV_z_coeff < 0
          and not c.dotV_zdot_coeff > 0)
    d = details["delta_sup"]
    scope = f"{label}: n = {n}, k = {k}, m = {m}, mu_hat = {mu_hat}, C_f = {C_f}, A_sh = k I"
    delta = sp.Symbol(r"\delta")
    kk, mm, mh, cf, nn = sp.symbols(r"k \bar{m} \hat{\mu} C_f n", positive=True)
    printed = sp.latex(sp.And(sp.Lt(0, delta), sp.Lt(delta, sp.Min(2 * mh * kk / (2 * mm + cf), kk / 2,
                                                              kk ** 2 / mm * (1 - sp.cos(sp.pi / nn))))))
    if ok:
        return Verdict(Status.HOLDS, scope,
                       f"certified: delta_sup = {d['mid']:.6g} > 0; at delta_sup lambda_min(B) - (delta/k)^2 > 0 "
                       "(V positive definite) and the |z|^2 and |z'|^2 coefficients of eq:dotV are < 0 and <= 0 "
                       "(< 0 for every admissible delta)", tolerance=TOLERANCE, printed=printed, details=details)
    return Verdict(Status.FAILS, scope, "for these constants no admissible delta makes eq:dotV's quadratic part "
                   "negative definite (see details)", tolerance=TOLERANCE, printed=printed, details=details)


def check_delta_cond_certified(cfg: RunConfig) -> Verdict:
    """eq:delta_cond evaluated for ex:linear's constants (n = 2, k = 1, m = 1, mu_hat = 1, C_f = 3).

    ex:linear is used for its constants only: its two friction laws differ, so it is not an (A6) model.
    """
    return delta_verdict(label="ex:linear's constants (not an (A6) model: F_1 != F_2)", **EX_LINEAR_CONSTANTS)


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


# ---------------------------------------------------------------------------------------- Section 4
def alpha_verdict(k: sp.Expr = sp.Integer(2), A: sp.Expr = sp.Integer(3),
                  alpha: sp.Expr = 5 * sp.pi / 4 + sp.pi ** 2 / 8) -> Verdict:
    """stmt:res-alpha: alpha bounds |F_1| + |F_2| for F = atan(v)(5 - atan v)/4 and 0 < alpha < kA."""
    cert = certify_alpha(k, A, alpha)
    with working_precision():
        two_sup = 2 * cert.sup_abs_F
        bound_ok = two_sup < cert.alpha or (two_sup.overlaps(cert.alpha) and sp.simplify(
            2 * (sp.pi / 2) * (5 + sp.pi / 2) / 4 - alpha) == 0)
        details = {"alpha": ball_dict(cert.alpha), "kA": ball_dict(cert.kA), "sup_F1_plus_F2": ball_dict(two_sup),
                   "dg_range": ball_dict(cert.derivative_range)}
        printed = sp.latex(sp.And(sp.Lt(0, alpha, evaluate=False), sp.Lt(alpha, k * A, evaluate=False), evaluate=False))
        scope = f"ex:resonance with k = {k}, A = {A}, F = atan(v)(5 - atan v)/4"
        if cert.derivative_range > 0 and bound_ok and cert.alpha > 0 and cert.alpha < cert.kA:
            return Verdict(Status.HOLDS, scope,
                           f"certified alpha = {details['alpha']['mid']:.12f} in (0, {details['kA']['mid']:g}); "
                           "g(a) = a(5 - a)/4 is increasing on a = atan v in [-pi/2, pi/2] (g' ball > 0), so "
                           "sup |F_1| + |F_2| = 2|g(-pi/2)| = alpha (symbolically equal, balls overlap)",
                           tolerance=TOLERANCE, printed=printed, details=details)
        if not bound_ok:
            return Verdict(Status.FAILS, scope, f"sup |F_1| + |F_2| = {two_sup} exceeds alpha = {cert.alpha}",
                           tolerance=TOLERANCE, printed=printed, details=details)
        return Verdict(Status.FAILS, scope, f"alpha = {cert.alpha} is not in (0, kA = {cert.kA})",
                       tolerance=TOLERANCE, printed=printed, details=details)


def check_res_alpha_certified(cfg: RunConfig) -> Verdict:
    """stmt:res-alpha: alpha = 5pi/4 + pi^2/8 < kA = 6 (k = 2, A = 3) and alpha bounds the friction."""
    return alpha_verdict()


__all__ = ["alpha_verdict", "attractor_verdict", "check_attractor_viscous_certified", "check_delta_cond_certified",
           "check_cubic_periodic_orbit_certified", "krawczyk_verdict",
           "check_eig_PPT_certified", "check_ex_linear_competent_certified", "check_lambda_min_B_certified",
           "check_linear_homogeneous_certified", "check_res_alpha_certified", "check_stiffbody_certified",
           "competent_verdict", "delta_verdict", "eig_verdict", "liouville_verdict", "stiffbody_verdict",
           "ex_linear_liouville_formula"]
