"""Certified checks of Section 7 (sec:stiff): the spectrum of PP^T, lambda_min(B), the bounds on delta.

Ball arithmetic (python-flint/Arb); each verdict states the working precision. The spectrum of P P^T
is certified from the matrix alone (certified/constants.py: Sturm counts and bisection); the
statement's formulas, as judged, are then compared with it.

Paper: stmt:eig-PPT, stmt:lambda-min-B, eq:delta_cond.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp
from flint import arb

from proofs_check.certified.arbexpr import ball_dict, compile_ball_multi, eval_constant, working_precision
from proofs_check.certified.constants import EIG_BITS, SpectrumCertificate, certify_spectrum, is_eigenvalue
from proofs_check.checks.certified.common import (
    EX_LINEAR_CONSTANTS,
    TOLERANCE,
    spectral_n_range,
)
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.s7_stiff import CF, MU, constant_sign, delta_statement, first_coefficient
from proofs_check.config import RunConfig
from proofs_check.errors import ExpressionError
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Strength, Verdict

SPECTRUM_TOLERANCE = (f"none: Sturm counts (Sylvester inertia of P P^T - x I in 128-bit ball arithmetic) isolate each "
                      f"eigenvalue in an interval of width 2^-{EIG_BITS}, found by bisecting the Gershgorin interval "
                      "of the matrix alone; equality with an eigenvalue is shown exactly (minimal polynomial dividing "
                      "det(xI - P P^T))")


def _range_text(ns: range) -> str:
    return f"n = {ns.start}..{ns.stop - 1}"


def _interval_dict(cert: SpectrumCertificate, j: int) -> dict[str, float]:
    lo, hi = cert.intervals[j - 1]
    return {"j": j, "lo": float(lo.mid()), "hi": float(hi.mid())}


# ---------------------------------------------------------------------- stmt:eig-PPT
def _spectrum_at(f, cert: SpectrumCertificate) -> tuple[bool | None, dict]:
    """Are the values f(j, n), j = 1..n-1, in distinct enclosures of the certified spectrum?"""
    n = cert.n
    values = [f((arb(j), arb(n))) for j in range(1, n)]
    if not all(v.is_finite() for v in values):
        return None, {}
    for j, v in enumerate(values, start=1):
        if cert.excludes(v):
            near = cert.nearest(float(v.mid()))
            return False, {"n": n, "j": j, "value": ball_dict(v), "nearest_enclosure": _interval_dict(cert, near),
                           "why": "the value is certified outside every eigenvalue enclosure"}
    where = [cert.locate(v) for v in values]
    if None in where:
        return None, {}
    if len(set(where)) == n - 1:
        return True, {}
    missed = min(set(range(1, n)) - set(where))
    return False, {"n": n, "missed_eigenvalue": _interval_dict(cert, missed), "values_enclosures": where,
                   "why": "two values share one enclosure, so an eigenvalue (certified different from every value) "
                          "is missing"}


def decide_spectrum(ns: range, formula: sp.Expr) -> Decision:
    """Are {formula(j, n) : j = 1..n-1} the eigenvalues of P P^T for n in ``ns``, to 2^-EIG_BITS?

    Holds when each value lies in its own certified enclosure; fails when a value is certified outside
    every enclosure, or two values share one (then an eigenvalue is missed).

    Paper: stmt:eig-PPT.
    """
    scope = f"{_range_text(ns)}, j = 1..n-1, certified to 2^-{EIG_BITS}"
    try:
        f = compile_ball_multi(formula, (SYMBOLS["j"], SYMBOLS["n"]), where="stmt:eig-PPT.eigenvalue")
    except ExpressionError as exc:
        return Decision(None, f"the formula cannot be evaluated in ball arithmetic ({exc.one_line()})", scope,
                        Strength.FINITE)
    bad, unknown, lam_min = [], [], {}
    with working_precision():
        for n in ns:
            cert = certify_spectrum(n)
            if cert is None:
                unknown.append(n)
                continue
            if n in (ns.start, ns.stop - 1):
                lam_min[n] = ball_dict(cert.lambda_min)
            ok, cex = _spectrum_at(f, cert)
            if ok is False:
                bad.append(cex)
            elif ok is None:
                unknown.append(n)
    if bad:
        c = bad[0]
        every = "every" if len(bad) == len(ns) else f"{len(bad)} of {len(ns)}"
        shown = (f"j = {c['j']} gives {c['value']['mid']:.15g}, nearest enclosure lambda_{c['nearest_enclosure']['j']} "
                 f"in [{c['nearest_enclosure']['lo']:.15g}, {c['nearest_enclosure']['hi']:.15g}]") if "j" in c else c["why"]
        return Decision(False, f"for {every} n in {ns.start}..{ns.stop - 1} the values are not the spectrum (e.g. n = "
                        f"{c['n']}: {shown})", scope, Strength.PROOF,
                        {**c, "fails_for_n": [b["n"] for b in bad], "lambda_min": lam_min})
    if unknown:
        return Decision(None, f"some values are neither in an enclosure nor outside all of them for n = {unknown}",
                        scope, Strength.FINITE)
    # inside an enclosure of width 2^-EIG_BITS a value is only near its eigenvalue: equality is not shown
    # (2 - 2cos(j pi/n) + 2^-80 lies there too), so this side is evidence; a refutation above is certain
    return Decision(True, f"for each n = {ns.start}..{ns.stop - 1} each of the n-1 values lies in its own certified "
                    f"eigenvalue enclosure, within 2^-{EIG_BITS} of the eigenvalue (the enclosures come from the "
                    "matrix, not from a formula; equality is not shown this way)", scope, Strength.EVIDENCE)


def check_eig_PPT_certified(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:eig-PPT: the judged formula lambda_j(j, n) against the certified spectrum of P P^T, n = 2..50.

    Paper: stmt:eig-PPT.
    """
    lam = sp.Symbol(r"\lambda_j")
    return judge(statement, ("eigenvalue",), lambda v: decide_spectrum(spectral_n_range(cfg), v["eigenvalue"]),
                 latex=lambda v: sp.latex(sp.Eq(lam, v["eigenvalue"])), tolerance=SPECTRUM_TOLERANCE,
                 consequences=("stmt:lambda-min-B and hyp:stiffbody inherit the misprint (pi/(n-1) -> pi/n); they "
                               "survive with the corrected constants; eq:delta_cond already uses pi/n"))


# ---------------------------------------------------------------------- comparisons with lambda_1
def compare_with_lambda_min(value: sp.Expr, cert: SpectrumCertificate) -> int | None:
    """For an exact constant: 1 if value < lambda_1(P P^T), 0 if equal, -1 if greater, None if undecided.

    Certified: balls against lambda_1's enclosure; inside the enclosure, equality is shown exactly.
    """
    try:
        ball = eval_constant(value)
    except ExpressionError:
        return None
    lo, hi = cert.intervals[0]
    if ball < lo:
        return 1
    if ball > hi:
        return -1
    if lo < ball and ball < hi and is_eigenvalue(value, cert.n, 1):
        return 0
    return None


def ball_sign(value: sp.Expr) -> int | None:
    """The sign of an exact constant: certified by a ball, or exactly 0 (constant_sign) when the ball holds 0."""
    try:
        ball = eval_constant(value)
    except ExpressionError:
        return None
    if ball > 0:
        return 1
    if ball < 0:
        return -1
    return constant_sign(value)


# ---------------------------------------------------------------------- stmt:lambda-min-B
#: sample values of k and m for a bound that is not k/m times a function of n (exact in binary)
KM_SAMPLES = (sp.Rational(1, 4), sp.Integer(1), sp.Integer(4))


@dataclass
class LambdaSweep:
    """What :func:`sweep_lambda_min` found: the failing points (the first of each n), the n whose
    comparison was undecided, and the n where a point was shown equal."""

    bad: list[dict] = field(default_factory=list)
    unknown: list[int] = field(default_factory=list)
    equal: list[int] = field(default_factory=list)

    def equality_note(self, ns: range, phrase: str) -> str:
        """"; <phrase> (shown exactly) for each n = a..b" / "... for n = [...]", or "" without equalities."""
        if not self.equal:
            return ""
        where = f"each n = {ns.start}..{ns.stop - 1}" if len(set(self.equal)) == len(ns) else f"n = {sorted(set(self.equal))}"
        return f"; {phrase} (shown exactly) for {where}"


def sweep_lambda_min(ns: range, points: Sequence[Any],
                     compare: Callable[[int, Any, SpectrumCertificate], tuple[str, dict | None]]) -> LambdaSweep:
    """For each n of ``ns``, certify lambda_1(P P^T) and call ``compare(n, point, cert)`` at each
    sample point; it returns ("bad", the failing point's facts), ("unknown", None), ("equal", None)
    or ("ok", None). A bad point ends its n; an n without a certificate is unknown."""
    out = LambdaSweep()
    with working_precision():
        for nn in ns:
            cert = certify_spectrum(nn)
            if cert is None:
                out.unknown.append(nn)
                continue
            for point in points:
                kind, facts = compare(nn, point, cert)
                if kind == "bad":
                    out.bad.append(facts)
                    break
                if kind == "unknown":
                    out.unknown.append(nn)
                elif kind == "equal":
                    out.equal.append(nn)
    return out


def decide_lambda_bound_certified(ns: range, bound: sp.Expr) -> Decision:
    """Is 0 < bound(k, m, n) <= lambda_min(B) = (k/m) lambda_1(P P^T) (A_sh = k I, the extremal case)?

    With lambda_1 certified from the matrix. When bound m/k does not involve k, m (sympy), k = m = 1
    covers every k, m > 0; otherwise a few (k, m) are sampled.

    Paper: stmt:lambda-min-B.
    """
    k, m, n = SYMBOLS["k"], SYMBOLS["m"], SYMBOLS["n"]
    unit = sp.cancel(bound * m / k)               # the bound in units of k/m
    scale_free = not unit.free_symbols & {k, m}
    points = [(sp.Integer(1), sp.Integer(1))] if scale_free else list(itertools.product(KM_SAMPLES, repeat=2))
    extremal = "A_sh = k I (extremal: lambda_min(P P^T A_sh) >= k lambda_min(P P^T) for SPD A_sh)"
    scope = (f"{extremal}, every k, m > 0 (the bound is k/m times a function of n), {_range_text(ns)}" if scale_free
             else f"{extremal}, (k, m) in {{1/4, 1, 4}}^2, {_range_text(ns)}")
    strength = Strength.FINITE if scale_free else Strength.INSTANCE

    def compare(nn: int, point: tuple[sp.Expr, sp.Expr], cert: SpectrumCertificate) -> tuple[str, dict | None]:
        kk, mm = point
        x = unit.subs({k: kk, m: mm, n: nn})
        below, sign = compare_with_lambda_min(x, cert), ball_sign(x)
        if (below is not None and below < 0) or (sign is not None and sign <= 0):
            return "bad", {"n": nn, "k": kk, "m": mm, "bound_over_k_m": ball_dict(eval_constant(x)),
                           "lambda_min_PPT": ball_dict(cert.lambda_min),
                           "why": "bound > lambda_min(B)" if below is not None and below < 0 else "bound <= 0"}
        if below is None or sign is None:
            return "unknown", None
        return ("equal" if below == 0 else "ok"), None

    found = sweep_lambda_min(ns, points, compare)
    bad, unknown = found.bad, found.unknown
    if bad:
        c, fails = bad[0], [b["n"] for b in bad]
        which = f"every n in {ns.start}..{ns.stop - 1}" if len(fails) == len(ns) else f"n = {fails}"
        return Decision(False, f"for {which} the certified lambda_min(B) = (k/m) lambda_1(P P^T) is "
                        f"below the bound (n = {c['n']}: lambda_1 = {c['lambda_min_PPT']['mid']:.15g}, bound m/k = "
                        f"{c['bound_over_k_m']['mid']:.15g}; {c['why']})", scope, Strength.PROOF,
                        {**c, "fails_for_n": fails})
    if unknown:
        return Decision(None, f"the bound could not be compared with the certified lambda_min(B) for n = "
                        f"{sorted(set(unknown))}", scope, strength)
    eq = found.equality_note(ns, "with equality")
    return Decision(True, f"for each n = {ns.start}..{ns.stop - 1}, 0 < bound <= the certified lambda_min(B) = (k/m) "
                    f"lambda_1(P P^T){eq}", scope,
                    strength)


def check_lambda_min_B_certified(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:lambda-min-B: lambda_min(B) >= the judged lower_bound(k, m, n) > 0, B = (k/m) P P^T (A_sh = k I).

    Paper: stmt:lambda-min-B.
    """
    lhs = sp.Symbol(r"\lambda_{\min}")
    return judge(statement, ("lower_bound",),
                 lambda v: decide_lambda_bound_certified(spectral_n_range(cfg), v["lower_bound"]),
                 latex=lambda v: sp.latex(sp.Ge(lhs, v["lower_bound"])), tolerance=SPECTRUM_TOLERANCE,
                 consequences="eq:Vcoerc and eq:dotV need only lambda_min(B) > 0 from this bound, which the "
                              "corrected bound gives (their gap, B not symmetric, is separate); hyp:stiffbody's "
                              "threshold must use the corrected value")


# ---------------------------------------------------------------------- eq:delta_cond
#: constant sets at which eq:delta_cond is certified besides ex:linear's: powers of 4 (exact in binary),
#: chosen so that each of the three bounds is the smallest somewhere, with n from 2 to 50
DELTA_GRID = {"n": (2, 3, 5, 12, 50), "k": (sp.Rational(1, 4), 1, 4),
              "m": (sp.Rational(1, 16), sp.Rational(1, 4), 1, 4, 16), "mu_hat": (sp.Rational(1, 16), 1, 16),
              "C_f": (0, 3)}


def delta_grid() -> tuple[dict[str, sp.Expr], ...]:
    """Every constant set of DELTA_GRID, as exact sympy numbers."""
    keys = tuple(DELTA_GRID)
    return tuple({key: (v if key == "n" else sp.sympify(v)) for key, v in zip(keys, vals)}
                 for vals in itertools.product(*(DELTA_GRID[key] for key in keys)))


def _delta_instance(bounds: tuple[sp.Expr, ...], c: Mapping[str, sp.Expr], first) -> tuple[bool | None, dict]:
    """eq:delta_cond's conclusions at one constant set: (decided, facts).

    With M = min(bounds): M > 0 (an admissible delta exists); some b_i with b_i^2 <= k^2 lambda_min(B)
    (so delta^2/k^2 < lambda_min(B): V > 0 by Schur); some b_i with eq:dotV's first coefficient <= 0
    at delta = b_i (it is increasing in delta, so negative for every delta < M).
    """
    syms = {s: SYMBOLS[s] for s in ("k", "m", "mu_hat", "C_f", "n")}
    at = {syms[key]: v for key, v in c.items()}
    cert = certify_spectrum(int(c["n"]))
    if cert is None:
        return None, {}
    bs = [b.subs(at) for b in bounds]
    k3_over_m = c["k"] ** 3 / c["m"]
    signs = [ball_sign(b) for b in bs]
    # V: b^2 <= k^2 lambda_min(B) = (k^3/m) lambda_1  <=>  b^2 m/k^3 <= lambda_1
    v_ok = [compare_with_lambda_min(b ** 2 / k3_over_m, cert) for b in bs]
    f_ok = [ball_sign(-first.subs(at).subs(SYMBOLS["delta"], b)) for b in bs]
    facts = {"bounds": [ball_dict(eval_constant(b)) for b in bs], "lambda_min_B": ball_dict(cert.lambda_min * eval_constant(c["k"] / c["m"])),
             "dotV_z_coeff": ball_dict(eval_constant(c["C_f"] / (2 * c["m"])) - cert.lambda_min * eval_constant(c["k"] / c["m"]))}
    with working_precision():
        facts["delta_sup"] = ball_dict(min((eval_constant(b) for b in bs), key=lambda x: float(x.mid())))
    if any(s is not None and s <= 0 for s in signs):
        return False, {**facts, "why": "no admissible delta: a bound is <= 0"}
    if all(v is not None and v < 0 for v in v_ok):
        return False, {**facts, "why": "every bound b has (b/k)^2 > lambda_min(B): V is not positive definite near "
                                       "delta = min of the bounds"}
    if all(f is not None and f < 0 for f in f_ok):
        return False, {**facts, "why": "eq:dotV's first coefficient is > 0 at every bound, so near delta = min"}
    if all(s == 1 for s in signs) and any(v is not None and v >= 0 for v in v_ok) and any(f is not None and f >= 0 for f in f_ok):
        return True, facts
    return None, facts


def decide_delta_certified(bounds: tuple[sp.Expr, ...], instances: tuple[Mapping[str, sp.Expr], ...],
                           label: str) -> tuple[Decision, dict]:
    """eq:delta_cond's conclusions at each constant set of ``instances`` (certified); also the facts of
    the first set, for the report.

    Paper: eq:delta_cond, eq:Vcoerc, eq:dotV.
    """
    first = first_coefficient(delta=SYMBOLS["delta"]).xreplace({MU: SYMBOLS["mu_hat"], CF: SYMBOLS["C_f"]})
    scope = f"A_sh = k I; {label}"
    bad, unknown, facts0 = [], [], {}
    with working_precision():
        for i, c in enumerate(instances):
            ok, facts = _delta_instance(bounds, c, first)
            if i == 0:
                facts0 = facts
            if ok is False:
                bad.append({**{key: v for key, v in c.items()}, **facts})
                break                       # one certified counterexample settles it
            if ok is None:
                unknown.append(dict(c))
    if bad:
        c = bad[0]
        return Decision(False, f"at n = {c['n']}, k = {c['k']}, m = {c['m']}, mu_hat = {c['mu_hat']}, C_f = {c['C_f']}: "
                        f"{c['why']}", scope, Strength.PROOF, c), facts0
    if unknown:
        return Decision(None, f"{len(unknown)} constant sets could not be decided (e.g. {unknown[0]})", scope,
                        Strength.INSTANCE), facts0
    d = facts0.get("delta_sup", {}).get("mid", float("nan"))
    return Decision(True, f"certified at every constant set: the bounds are > 0; one bound b has (b/k)^2 <= lambda_min(B) "
                    "(V positive definite for delta below it, Schur) and one makes eq:dotV's first coefficient <= 0 "
                    f"(< 0 for every smaller delta); at the first set delta_sup = {d:.6g}", scope,
                    Strength.INSTANCE), facts0


def delta_verdict(statement: Judged, instances: tuple[Mapping[str, sp.Expr], ...], label: str) -> Verdict:
    """eq:delta_cond judged at the constant sets ``instances`` (the first is reported in ``details``)."""
    statement = delta_statement(statement)
    parts = ("bound1", "bound2", "bound3")
    facts: dict = {}

    def decide(v: Mapping[str, sp.Expr]) -> Decision:
        try:
            d, f = decide_delta_certified(tuple(v[p] for p in parts), instances, label)
        except ExpressionError as exc:  # a judged bound outside the certified whitelist: not decided here
            return Decision(None, f"the bounds cannot be evaluated in ball arithmetic ({exc})", f"A_sh = k I; {label}",
                            Strength.INSTANCE)
        facts.setdefault("first_instance", {**{key: val for key, val in instances[0].items()}, **f})
        return d

    verdict = judge(statement, parts, decide,
                    latex=lambda v: sp.latex(sp.And(sp.Lt(0, sp.Symbol(r"\delta")), sp.Lt(sp.Symbol(r"\delta"), sp.Min(
                        *(v[p] for p in parts), evaluate=False)))), tolerance=TOLERANCE)
    return dataclasses.replace(verdict, details={**verdict.details, **facts})


def check_delta_cond_certified(cfg: RunConfig, statement: Judged) -> Verdict:
    """eq:delta_cond certified at ex:linear's constants (n = 2, k = m = mu_hat = 1, C_f = 3) and DELTA_GRID.

    ex:linear is used for its constants only: its two friction laws differ, so it is not an (A6) model.

    Paper: eq:delta_cond.
    """
    instances = (EX_LINEAR_CONSTANTS,) + delta_grid()
    label = (f"ex:linear's constants (not an (A6) model: F_1 != F_2) and {len(instances) - 1} constant sets "
             f"(n in {DELTA_GRID['n']}, k, m, mu_hat powers of 4, C_f in {DELTA_GRID['C_f']})")
    return delta_verdict(statement, instances, label)
