"""Symbolic checks of Section 7 (sec:stiff), the barycentre part: u' for equal masses, the decay of |u|,
the times beta and t0 after which |u| <= c2 + 1.

Paper: eq:1card_bis, eq:baric_dissip, stmt:stiff-beta, eq:baric_bound, lemma:stiff_dissip.
"""

from __future__ import annotations

import itertools
import random

import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    functions_of_t,
    latex_eq,
    n_range,
    n_scope,
    paper_A,
    paper_l,
    spd_integer_matrix,
)
from proofs_check.checks.symbolic.inequalities import (
    SAMPLES,
    constant_sign,
    nonnegative_or_witness,
    proved_nonnegative,
    zero_or_term,
)
from proofs_check.checks.symbolic.s7_stiff import MBAR, MU, f_of
from proofs_check.checks.symbolic.witness_export import (
    record_counterexample,
    record_equal,
    record_matrix_zero,
    record_nonnegative,
    record_sign,
    record_zero,
)
from proofs_check.config import RunConfig
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Strength, Verdict


def one_card_bis_residual(n: int, rhs: sp.Expr | None = None, *, expand: bool = True) -> sp.Expr:
    """u' - rhs with u' = (1/M) sum m x_i'' (eq:1card), x' = u 1 + alpha', equal masses; rhs eq:1card_bis's
    judged right-hand side in sum_f = sum f(t, u + alpha_i'), n, m (default: as printed). ``expand`` = False:
    the difference as computed (the witness of a zero test on the expanded one)."""
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    a = sp.Matrix(sp.symbols(f"ad1:{n + 1}", real=True))
    u = sp.Symbol("u", real=True)
    xd = u * sp.ones(n, 1) + a
    Ash = spd_integer_matrix(n - 1, random.Random(n))
    L = functions_of_t("L", n - 1)
    xdd = (-sp.Matrix([f_of(v) for v in xd]) - paper_A(Ash) * x + paper_l(Ash, L)) / MBAR
    udot = sum(MBAR * xdd[i] for i in range(n)) / (n * MBAR)
    rhs = Judged(paper_statement("eq:1card_bis")).printed("rhs") if rhs is None else rhs
    judged = rhs.xreplace({SYMBOLS["sum_f"]: sum(f_of(u + a[i]) for i in range(n)), SYMBOLS["n"]: n, SYMBOLS["m"]: MBAR})
    return sp.expand(udot - judged) if expand else udot - judged


def baric_dissip_margin(rate: sp.Expr | None = None, threshold: sp.Expr | None = None, n: int = 3) -> sp.Expr:
    """The slack of eq:baric_dissip at one n (rate minus the bound the derivation gives); it must be positive.

    Write sigma = sign(u), |u| = threshold + p (p >= 0) and sigma alpha_i' = -c2 + q_i (q_i > 0, from
    |alpha_i'| < c2). Then sigma (u + alpha_i') = |u| + sigma alpha_i', and f(s) >= mu s for s >= 0,
    f(s) <= mu s for s <= 0 ((A3) + (A4)) give d|u|/dt = sigma u' <= -(mu/(n m)) sum (|u| + sigma alpha_i'),
    with equality for f = mu u. Both signs of u are the same algebra in these variables. ``rate`` and
    ``threshold`` in the paper's symbols (default: as printed; a judged n is put to n).
    """
    j = Judged(paper_statement("eq:baric_dissip"))
    at = {SYMBOLS["n"]: sp.Integer(n)}
    rate = (j.printed("rate") if rate is None else rate).xreplace(at)
    threshold = (j.printed("threshold") if threshold is None else threshold).xreplace(at)
    c2, p = SYMBOLS["c2"], sp.Symbol("p", nonnegative=True)
    q = sp.symbols(f"q1:{n + 1}", positive=True)          # sign alpha_i' = -c2 + q_i, q_i in (0, 2 c2)
    absu = threshold + p
    s_terms = [absu + (-c2 + qi) for qi in q]    # |u| + sign alpha_i' = sign (u + alpha_i')
    bound = -MU / (n * MBAR) * sum(s_terms)      # an upper bound of d|u|/dt
    slack = sp.cancel(rate.xreplace({SYMBOLS["mu_hat"]: MU}) - bound)    # must be > 0: bound < rate
    # factored for reading at the paper's n = 3; for a large n (a test at n0) factoring n q_i is slow
    out = sp.factor(slack) if n <= 3 else slack
    record_equal(rate.xreplace({SYMBOLS["mu_hat"]: MU}) - bound, out, note=f"rate - bound at n = {n}, cancelled")
    return out


#: the mean of the q_i of baric_dissip_margin, in (0, 2 c2): the symbolic-n sum is n times it
QBAR = sp.Symbol("qbar", positive=True)


def baric_dissip_margin_every_n(rate: sp.Expr, threshold: sp.Expr) -> sp.Expr:
    """The slack of eq:baric_dissip for symbolic n: the same bound with the sum over i = 1..n a Sum over a
    symbolic range, sum_i (|u| - c2 + q_i) = n (|u| - c2) + sum_i q_i, and sum_i q_i = n qbar (qbar the mean).

    Paper: eq:baric_dissip.
    """
    n, c2, p = SYMBOLS["n"], SYMBOLS["c2"], sp.Symbol("p", nonnegative=True)
    i, q = sp.Symbol("i", integer=True, positive=True), sp.IndexedBase("q")
    total = sp.expand(sp.Sum(threshold + p - c2 + q[i], (i, 1, n)).expand().doit())   # linearity, then each sum
    total = total.subs(sp.Sum(q[i], (i, 1, n)), n * QBAR)
    assert not total.has(sp.Sum, sp.Indexed), total
    return sp.cancel(rate.xreplace({SYMBOLS["mu_hat"]: MU}) + MU / (n * MBAR) * total)


#: the values of q_i = c2 + sign(u) alpha_i' > 0 tried for a counterexample, ever closer to the boundary q = 0
#: where the derivation's bound is attained: a rate too large by e^-60 (or 2^-1000) fails only for q below it
SMALL_Q = (sp.Rational(1, 64), sp.Rational(1, 2 ** 64), sp.Rational(1, 2 ** 256), sp.Rational(1, 2 ** 1024))


def decide_baric_dissip(rate: sp.Expr, threshold: sp.Expr) -> Decision:
    """Is d|u|/dt < rate whenever |u| >= threshold (|alpha_i'| < c2)?  The derivation's bound is attained
    by f = mu u, so a nonpositive slack at an admissible point is a counterexample. For symbolic n
    (:func:`baric_dissip_margin_every_n`), and exactly at n = 3 as a cross-check.

    Paper: eq:baric_dissip.
    """
    from proofs_check.checks.symbolic.general_n import negative_beyond

    n = SYMBOLS["n"]
    scope = "symbolic c2, p = |u| - threshold >= 0, q_i = c2 + sign(u) alpha_i' > 0; both signs of u"
    # f(s) >= mu s for s > 0: (A4) with w = 0 and (A3) f(0) = 0 give f(s) s >= mu s^2
    s = sp.Symbol("s", positive=True)
    if sp.simplify((MU * s ** 2) / s - MU * s) != 0:
        return Decision(None, "f(s) >= mu s did not follow from (A3), (A4)", scope, Strength.FINITE)
    general = baric_dissip_margin_every_n(rate, threshold)
    at3 = baric_dissip_margin(rate, threshold, 3)
    if general.is_positive:
        record_nonnegative(general, strict=True, note="the slack for symbolic n")
        if not at3.is_positive:
            return Decision(None, f"the symbolic-n slack {general} is positive but the exact one at n = 3, {at3}, is "
                            "not shown so", scope, Strength.FINITE, {"disagree_at_n": [3]})
        record_nonnegative(at3, strict=True, note="the slack at n = 3")
        return Decision(True, f"d|u|/dt <= -(mu/(n m)) sum_i sign(u)(u + alpha_i'), and rate minus it is {general} > 0 "
                        "for every n (the sum over i = 1..n at symbolic n, q_i summed to n qbar)",
                        f"symbolic n: the sum over i = 1..n with a symbolic bound (qbar = mean q_i > 0); {scope}; and n = 3 "
                        "exactly", Strength.PROOF)
    # a counterexample: n where the slack can be <= 0 (p = 0, every q_i = qbar small, the constants sampled)
    small = sp.Rational(1, 64)
    n_candidates = [3]
    if n in general.free_symbols:
        corner = general.subs({sp.Symbol("p", nonnegative=True): 0, QBAR: small})
        n0 = negative_beyond(corner, n, strict=True)
        if n0 is not None:
            # negative_beyond looks past each root; the first n where the corner is <= 0 at a grid point of the
            # other symbols may come earlier (the exact test below decides; this only chooses where)
            others = sorted(corner.free_symbols - {n}, key=str)
            grid = list(itertools.product(SAMPLES[1::2], repeat=len(others)))
            early = [k for k in range(2, n0) if any(
                corner.xreplace({n: sp.Integer(k), **dict(zip(others, pt))}) <= 0 for pt in grid)]
            n_candidates = early[:1] + [n0] + n_candidates
    for n0 in n_candidates:
        margin = baric_dissip_margin(rate, threshold, n0)
        syms = sorted(margin.free_symbols, key=str)
        # q_i ever closer to the boundary q = 0 (SMALL_Q): a rate too large by e^-60 fails only for q below it
        for q in SMALL_Q:
            pts = [dict(zip(syms, vals)) for vals in itertools.product(
                *[(0,) if x.name == "p" else (q,) if x.name.startswith("q") else SAMPLES[1::2] for x in syms])]
            for pt in pts:
                sign = constant_sign(margin.subs(pt))
                if sign is not None and sign <= 0:
                    _record_at_point(margin, pt, note=f"the slack at n = {n0}, every q_i = {q}")
                    w = {str(k): v for k, v in pt.items() if not str(k).startswith("q")}
                    shown = margin if n0 <= 3 else f"(the slack with {n0} q_i)"
                    return Decision(False, f"at n = {n0}, rate - bound = {shown} is {margin.subs(pt)} <= 0 at {w}, "
                                    f"every q_i = {q} (f = mu u attains the bound)", f"n = {n0} (exact); {scope}",
                                    Strength.FINITE, {"n": n0, **w, "q_i": str(q), "slack": margin.subs(pt)})
    return Decision(None, f"sympy cannot sign rate - bound = {general} for symbolic n", scope, Strength.FINITE)


def general_n_barycentre_rhs() -> sp.Expr | None:
    """u' for every n, derived with matrices of symbolic size n: eqcrawl with M = m I reads
    x'' = (-F - P^T A_sh P x + P^T A_sh L)/m, and u' = 1^T M x'' / (n m); P 1 = 0 removes both elastic
    terms (1^T P^T = (P 1)^T), leaving -1^T F/(n m), where 1^T F = sum_i f(t, u + alpha_i') = sum_f.
    None when the derivation does not end in a scalar of n, m and sum_f alone.

    Paper: eq:1card_bis, eq:1card.
    """
    n, m = SYMBOLS["n"], SYMBOLS["m"]
    P, Ash = sp.MatrixSymbol("P", n - 1, n), sp.MatrixSymbol("A_sh", n - 1, n - 1)
    x, F, one = sp.MatrixSymbol("x", n, 1), sp.MatrixSymbol("F", n, 1), sp.MatrixSymbol("1", n, 1)
    L = sp.MatrixSymbol("L", n - 1, 1)
    xdd = (-F - P.T * Ash * P * x + P.T * Ash * L) / m
    udot = sp.expand(one.T * (m * sp.Identity(n)) * xdd / (n * m))
    reduced = udot.subs((P * one).T, sp.ZeroMatrix(1, n - 1)).doit()   # the one fact used: P 1 = 0
    total = sp.MatrixSymbol("sum_f", 1, 1)
    scalar = sp.Matrix(reduced.subs(one.T * F, total).as_explicit())[0, 0].subs(total[0, 0], SYMBOLS["sum_f"])
    if not scalar.free_symbols <= {n, m, SYMBOLS["sum_f"]}:
        return None
    if sp.expand(scalar + SYMBOLS["sum_f"] / (n * m)) == 0:  # the derivation, as one identity with P 1 = 0
        record_matrix_zero(one.T * (m * sp.Identity(n)) * xdd / (n * m) + one.T * F / (n * m),
                           annihilates=(("P", "1"),), note="1^T M x''/(n m) = -1^T F/(n m) by P 1 = 0")
    return scalar


def decide_1card_bis(cfg: RunConfig, rhs: sp.Expr) -> Decision:
    """Is u' = rhs?  Exact for every n of the range (generic f), then for every n against the
    right-hand side derived with matrices of symbolic size (:func:`general_n_barycentre_rhs`).

    Paper: eq:1card_bis.
    """
    from proofs_check.checks.symbolic.general_n import cross_check, decide_against_reference

    scope = f"{n_scope(cfg)}, generic f(t, u), seeded SPD integer A_sh, symbolic m"
    for n in n_range(cfg):
        ok, w = zero_or_term(one_card_bis_residual(n, rhs))
        if ok is True:
            record_zero(one_card_bis_residual(n, rhs, expand=False), note=f"u' - rhs at n = {n}")
        if ok is not True:
            return Decision(False if ok is False else None,
                            f"u' - rhs is not 0 for n = {n} ({w})" if ok is False else
                            f"sympy cannot decide whether u' - rhs is 0 for n = {n}", scope, Strength.FINITE,
                            {"n": n, **w})
    finite = ("summing eqcrawl (internal forces cancel) with x_i' = u + alpha_i' gives the judged right-hand side "
              f"exactly for {n_scope(cfg)}")
    reference = general_n_barycentre_rhs()
    if reference is None:
        return Decision(True, f"{finite}; no general-n argument: the symbolic-size derivation did not close",
                        scope, Strength.FINITE)
    general = decide_against_reference(
        rhs, reference, SYMBOLS["n"], finite_scope=scope,
        reference_argument=f"symbolic size n: 1^T M x'' with M = m I and P 1 = 0 gives u' = {tex(reference)}",
        exact_at=lambda n0: zero_or_term(one_card_bis_residual(n0, rhs))[0])
    if general.holds is None:
        return Decision(True, f"{finite}; {general.evidence}", scope, Strength.FINITE)
    return cross_check(general, [], True, tested=list(n_range(cfg)))


def check_1card_bis(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:1card_bis: u' = -(1/(n m)) sum f(t, u + alpha_i') for equal masses.

    Paper: eq:1card_bis.
    """
    j = statement if statement is not None else Judged(paper_statement("eq:1card_bis"))
    return judge(j, ("rhs",), lambda v: decide_1card_bis(cfg, v["rhs"]),
                 latex=lambda v: latex_eq(sp.Symbol(r"\dot u"), v["rhs"]), tolerance="none: exact (sympy)",
                 consequences="eq:baric_dissip uses it.")


def check_baric_dissip(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:baric_dissip: d|u|/dt < -mu/m when |u| >= c2 + 1 (|alpha_i'| < c2), from f(s) >= mu s for s >= 0.

    Paper: eq:baric_dissip.
    """
    j = statement if statement is not None else Judged(paper_statement("eq:baric_dissip"))
    return judge(j, ("rate", "threshold"), lambda v: decide_baric_dissip(v["rate"], v["threshold"]),
                 latex=lambda v: sp.latex(sp.StrictLessThan(sp.Symbol(r"\frac{d|u|}{dt}"), v["rate"])) + r"\ \text{when } "
                 + sp.latex(sp.GreaterThan(sp.Symbol("|u|"), v["threshold"])),
                 tolerance="none: exact (sympy)", consequences="stmt:stiff-beta and eq:baric_bound use it.")


def needed_time() -> sp.Expr:
    """The time after which decay at the rate of eq:baric_dissip (mu_hat/m) has brought |u| = u down to
    c2 + 1: the least beta with u - (mu_hat/m) beta <= c2 + 1."""
    s = sp.Symbol("s", real=True)
    u, m, mu, c2 = (SYMBOLS[x] for x in ("u", "m", "mu_hat", "c2"))
    (sol,) = sp.solve(sp.Eq(u - mu / m * s, c2 + 1), s)
    with sp.evaluate(False):  # the solution put in, not evaluated (sympy cancels it to c2 + 1 on construction)
        at = (u - mu / m * s).xreplace({s: sol})
    record_equal(at, c2 + 1, note="u - (mu_hat/m) s = c2 + 1 at the needed time")
    return sol


def _time_gap(name: str, gap: sp.Expr) -> tuple[bool | None, dict]:
    """Is ``gap`` (the judged time minus the needed one, with u = c2 + 1 + p) >= 0 for all constants?"""
    ok = proved_nonnegative(gap)
    if ok:
        if gap != 0:  # (a gap that cancelled to 0 is recorded as the equality of the two times)
            record_nonnegative(gap, note=f"{name} - the needed time")
        return True, {}
    syms = sorted(gap.free_symbols, key=str)
    first = {s: (3 if s.name == "p" else 1) for s in syms}     # m = mu_hat = c2 = 1, |u| = 5 (t~0 = 1)
    points = [first] + ([dict(zip(syms, vals)) for vals in itertools.product(SAMPLES[1::2], repeat=len(syms))]
                        if len(syms) <= 5 else [])
    for pt in points:
        s = constant_sign(gap.subs(pt))
        if s is not None and s < 0:
            _record_at_point(gap, pt, note=f"{name} - the needed time")
            return False, {"part": name, **{str(k): v for k, v in pt.items()}, "gap": gap.subs(pt)}
    return (False, {"part": name}) if ok is False else (None, {})


def decide_stiff_times(beta: sp.Expr, t0: sp.Expr) -> Decision:
    """Is |u(t + beta)| <= c2 + 1 with beta > 0, and |u(t)| <= c2 + 1 from t0 > t~0 on, for every
    |u| > c2 + 1 and m, mu_hat, c2 > 0, t~0 >= 0?

    By eq:baric_dissip |u| decreases at a rate > mu_hat/m while above c2 + 1 and cannot cross c2 + 1
    upwards, so a time works iff it is >= needed_time() (sharp for rates close to mu_hat/m), which
    is > 0. The parts are compared with it symbolically, with |u| = c2 + 1 + p, p > 0.

    Paper: stmt:stiff-beta, eq:baric_bound.
    """
    p = sp.Symbol("p", positive=True)
    at = {SYMBOLS["u"]: SYMBOLS["c2"] + 1 + p}
    need = needed_time().subs(at)
    gaps = {"beta": sp.expand(beta.subs(at) - need), "t0": sp.expand((t0 - SYMBOLS["t0_tilde"]).subs(at) - need)}
    results = {name: _time_gap(name, g) for name, g in gaps.items()}
    for name, side in (("beta", beta.subs(at)), ("t0", (t0 - SYMBOLS["t0_tilde"]).subs(at))):
        if gaps[name] == 0:
            record_equal(side, need, note=f"{name} is the needed time")
    scope = "symbolic m, mu_hat, c2 > 0, |u| = c2 + 1 + p (p > 0), t~0 >= 0"
    failed = [cex for ok, cex in results.values() if ok is False]
    if failed:
        c = failed[0]
        return Decision(False, f"{c['part']} is shorter than the m(|u| - c2 - 1)/mu_hat that decay at rate mu_hat/m "
                        f"needs to reach c2 + 1 (|u| = c2 + 1 + p; at {', '.join(f'{k} = {v}' for k, v in c.items() if k not in ('part', 'gap'))}: "
                        f"short by {-c['gap'] if 'gap' in c else '?'}); a negative beta contradicts 'beta > 0', a t0 < t~0 "
                        "'t0 > t~0'", scope, Strength.PROOF, c)
    if any(ok is None for ok, _ in results.values()):
        undecided = [name for name, (ok, _) in results.items() if ok is None]
        return Decision(None, f"sympy cannot compare {undecided} with m(|u| - c2 - 1)/mu_hat", scope, Strength.PROOF)
    return Decision(True, f"beta - m(|u| - c2 - 1)/mu_hat = {sp.factor(gaps['beta'])} >= 0 and (t0 - t~0) - "
                    f"m(|u(t~0)| - c2 - 1)/mu_hat = {sp.factor(gaps['t0'])} >= 0: decay at rate mu_hat/m "
                    "(eq:baric_dissip) brings |u| to c2 + 1 within beta, and beta > 0", scope, Strength.PROOF)


def check_stiff_beta(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:stiff-beta: |u(t + beta)| <= c2 + 1 with the judged beta > 0, and the judged t0.

    The paper prints beta = m(c2 + 1 - |u(t)|)/mu_hat, negative where |u(t)| > c2 + 1 (same slip in t0).

    Paper: stmt:stiff-beta (end of lemma:stiff_dissip's proof).
    """
    beta, t0 = sp.Symbol(r"\beta"), sp.Symbol("t_0")
    return judge(statement, ("beta", "t0"), lambda v: decide_stiff_times(v["beta"], v["t0"]),
                 latex=lambda v: latex_eq(beta, v["beta"]) + r",\ " + latex_eq(t0, v["t0"]),
                 tolerance="none: exact (sympy)",
                 consequences=("eq:baric_bound holds with the corrected t0: this step of lemma:stiff_dissip is "
                               "repaired (the lemma's gap, A_sh commuting with P P^T, is separate)."))


def _record_at_point(expr: sp.Expr, point: dict, note: str) -> None:
    """The value of ``expr`` at ``point`` that refuted it: a counterexample (nonzero) or, for 0, the expression
    with the point substituted but not evaluated (an identity)."""
    value = expr.subs(point)
    if value != 0:
        record_counterexample(expr, point, value, note=note)
        return
    with sp.evaluate(False):
        at = expr.xreplace(point)
    record_zero(at, note=f"{note}: 0 at the point")


def _nonnegative(lhs: sp.Expr, rhs: sp.Expr = sp.Integer(0)) -> tuple[bool | None, dict]:
    """:func:`nonnegative_or_witness` of lhs - rhs, with the witness of its answer: a nonnegative witness (the
    sides' equality when they cancel, a rational's sign) when it holds, the point where it is negative when not."""
    expr = lhs - rhs
    ok, w = nonnegative_or_witness(expr)
    if ok is True and expr == 0:
        record_equal(lhs, rhs, note="the two sides are equal")
    elif ok is True and expr.free_symbols:
        record_nonnegative(expr)
    elif ok is True and expr.is_Rational:
        record_sign(expr, int(sp.sign(expr)))
    elif ok is False and "value" in w and expr.free_symbols:
        point = {s: w[str(s)] for s in expr.free_symbols if str(s) in w}
        if len(point) == len(expr.free_symbols):
            _record_at_point(expr, point, note="negative at the point")
    return ok, w


def decide_baric_bound(bound: sp.Expr) -> Decision:
    """Is |u(t)| <= bound for t >= t0?  By the comparison argument (eq:baric_dissip, stmt:stiff-beta's
    corrected t0) |u| <= c2 + 1 from t0 on, so a bound >= c2 + 1 holds; a bound < 0 somewhere is false
    (|u| >= 0); in between the argument does not decide.

    Paper: eq:baric_bound.
    """
    scope = "symbolic constants (comparison argument with rate mu/m)"
    times = Judged(paper_statement("stmt:stiff-beta"))
    if decide_stiff_times(times.corrected("beta"), times.corrected("t0")).holds is not True \
            or not baric_dissip_margin().is_positive:
        return Decision(None, "stmt:stiff-beta's corrected t0 or eq:baric_dissip did not verify", scope, Strength.PROOF)
    record_nonnegative(baric_dissip_margin(), strict=True, note="eq:baric_dissip's slack at n = 3")
    ok, w = _nonnegative(bound)
    if ok is False:
        return Decision(False, f"the bound is negative at {w}, but |u| >= 0", scope, Strength.PROOF, w)
    ok, w = _nonnegative(bound, SYMBOLS["c2"] + 1)
    if ok is True:
        return Decision(True, "by eq:baric_dissip |u| decreases at rate > mu/m while above c2 + 1 and cannot cross "
                        "c2 + 1 upwards; so |u| <= c2 + 1 <= bound from t~0 + m(|u(t~0)| - c2 - 1)/mu on "
                        "(stmt:stiff-beta's corrected t0)", scope, Strength.PROOF)
    return Decision(None, f"the comparison argument gives |u| <= c2 + 1, not the smaller bound {tex(bound)}", scope,
                    Strength.PROOF)


def check_baric_bound(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """eq:baric_bound: |u(t)| <= c2 + 1 for t >= t0, with stmt:stiff-beta's recorded (verified) correction of t0.

    Paper: eq:baric_bound.
    """
    j = statement if statement is not None else Judged(paper_statement("eq:baric_bound"))
    return judge(j, ("bound",), lambda v: decide_baric_bound(v["bound"]),
                 latex=lambda v: sp.latex(sp.LessThan(sp.Symbol("|u(t)|"), v["bound"])),
                 tolerance="none: exact (sympy)",
                 consequences="the compact set K~ x [-c2-1, c2+1] of lemma:stiff_dissip.")
