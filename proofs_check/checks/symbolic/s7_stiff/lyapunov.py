"""The Lyapunov function V(z, theta) of Section 7: when it is positive definite, and eq:delta_cond.

V = 1/2 (z, theta)^T G (z, theta) is positive definite iff B - (delta/k)^2 I > 0 (Schur); every delta
below eq:delta_cond's bounds must make V positive definite (A_sh = k I) and eq:dotV's first
coefficient negative.

Paper: eq:delta_cond, eq:Vcoerc, lemma:stiff_dissip.
"""

from __future__ import annotations

import dataclasses

import mpmath
import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import is_zero, n_range, n_scope, symmetric_symbols
from proofs_check.checks.symbolic.inequalities import SAMPLES, at_most_one, constant_sign, within_factor_budget
from proofs_check.checks.symbolic.s7_stiff.dotv import first_coefficient
from proofs_check.checks.symbolic.s7_stiff.shape import CF, DELTA, MU, K
from proofs_check.checks.symbolic.s7_stiff.spectra import lambda_min_kI
from proofs_check.checks.symbolic.witness_export import (
    record_equal,
    record_matrix_zero,
    record_nonnegative,
    record_sign,
    record_zero,
)
from proofs_check.config import RunConfig
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.results import Status, Strength, Verdict


# ---------------------------------------------------------------------- V and eq:delta_cond
def V_blocks(B: sp.MatrixBase | sp.MatrixExpr, delta: sp.Expr, k: sp.Expr, eye: sp.MatrixBase | sp.MatrixExpr
             ) -> sp.BlockMatrix:
    """G with V(z, theta) = 1/2 (z, theta)^T G (z, theta), in blocks: [[B_sym, (delta/k) I], [(delta/k) I, I]].
    ``eye`` is the identity of B's size: explicit (sp.eye(q)) or symbolic (sp.Identity(q))."""
    Bs = (B + B.T) / 2
    return sp.BlockMatrix([[Bs, delta / k * eye], [delta / k * eye, eye]])


def V_matrix(B: sp.Matrix, delta: sp.Expr, k: sp.Expr) -> sp.Matrix:
    """G of :func:`V_blocks` as an explicit matrix."""
    return V_blocks(B, delta, k, sp.eye(B.shape[0])).as_explicit()


def schur_identity_holds(q: int = 2) -> bool:
    """E^T G E = diag(B - (delta/k)^2 I, I) with E = [[I, 0], [-(delta/k) I, I]]: G > 0 iff B - (delta/k)^2 I > 0."""
    B = symmetric_symbols(q, "b")
    c = DELTA / K
    G = V_matrix(B, DELTA, K)
    E = sp.BlockMatrix([[sp.eye(q), sp.zeros(q)], [-c * sp.eye(q), sp.eye(q)]]).as_explicit()
    target = sp.diag(B - c ** 2 * sp.eye(q), sp.eye(q))
    return is_zero(E.T * G * E - target)


def schur_identity_general(blocks=V_blocks) -> bool:
    """The Schur identity for every size q (symbolic): E^T G E = diag(B_sym - (delta/k)^2 I, I), with B a
    q x q MatrixSymbol, I = Identity(q), G from ``blocks`` (:func:`V_blocks`), multiplied blockwise
    (sympy's block_collapse) and each block reduced to the zero matrix. B_sym = (B + B^T)/2 is what G holds,
    so the identity needs no symmetry of B; for P P^T A_sh/m, B_sym is B when A_sh commutes with P P^T."""
    q = sp.Symbol("q", integer=True, positive=True)
    B, eye, zero = sp.MatrixSymbol("B", q, q), sp.Identity(q), sp.ZeroMatrix(q, q)
    c = DELTA / K
    G = blocks(B, DELTA, K, eye)
    E = sp.BlockMatrix([[eye, zero], [-c * eye, eye]])
    target = sp.BlockMatrix([[(B + B.T) / 2 - c ** 2 * eye, zero], [zero, eye]])
    product = sp.block_collapse(E.T * G * E)
    if not isinstance(product, sp.BlockMatrix) or product.blockshape != (2, 2):
        return False
    for r in range(2):
        for col in range(2):
            d = sp.simplify(product.blocks[r, col] - target.blocks[r, col])
            if not (d == 0 or isinstance(d, sp.ZeroMatrix)):
                return False
    # the witnesses: each block of E^T G E - target as the block-product rule writes it (sum over k, l of
    # (E^T)_rk G_kl E_lc, unevaluated: sympy's collapsed blocks are literal zeros that say nothing)
    ET = sp.block_collapse(E.T)
    if isinstance(ET, sp.BlockMatrix) and isinstance(G, sp.BlockMatrix):
        for r in range(2):
            for col in range(2):
                terms = [sp.MatMul(ET.blocks[r, k], G.blocks[k, m], E.blocks[m, col]) for k in range(2) for m in range(2)]
                record_matrix_zero(sp.MatAdd(*terms, sp.MatMul(-1, target.blocks[r, col])),
                                   note=f"block ({r + 1}, {col + 1}) of E^T G E - diag(B_sym - (delta/k)^2 I, I)")
    return True


def pair_bounds_positivity(bounds: tuple[sp.Expr, ...], k2lam: sp.Expr) -> tuple[int, int] | None:
    """A pair (i, j) of bounds with b_i b_j <= k^2 lambda_min(B) proved by sympy, or None.

    delta < b_i and delta < b_j give delta^2 < b_i b_j, so such a pair makes V positive definite
    (Schur: G > 0 iff lambda_min(B) > (delta/k)^2). For symbolic n, cos(pi/n) = 1 - e with e > 0.
    """
    for i in range(len(bounds)):
        for j in range(i, len(bounds)):
            if _at_most_one(bounds[i] * bounds[j] / k2lam, "b_i b_j / (k^2 lambda_min(B))"):
                return i, j
    return None


#: e = 1 - cos(pi/n), positive for n >= 2 (0 < pi/n <= pi/2: a cited fact, named in the witnesses' notes)
E_COS = sp.Symbol("e", positive=True)
COS_N = sp.cos(sp.pi / SYMBOLS["n"])
CITED_E = "with e = 1 - cos(pi/n) > 0 for n >= 2 (cited: 0 < pi/n <= pi/2)"


def _at_most_one(ratio: sp.Expr, what: str) -> bool:
    """at_most_one of ``ratio`` with cos(pi/n) = 1 - e (e > 0), and when it holds its witnesses: the ratio
    equals its form in e (``identity``), and 1 - that form is >= 0 (``nonnegative`` or ``sign``)."""
    in_e = sp.cancel(ratio.subs(COS_N, 1 - E_COS))
    if not at_most_one(in_e):
        return False
    record_equal(ratio, in_e.subs(E_COS, 1 - COS_N), note=f"{what}, written in e = 1 - cos(pi/n)")
    slack = sp.factor(sp.cancel(1 - in_e))
    if slack.free_symbols:
        record_nonnegative(slack, note=f"1 - {what} >= 0, {CITED_E}")
    else:
        record_sign(slack, int(sp.sign(slack)), note=f"1 - {what}")
    return True


def first_bound(bounds: tuple[sp.Expr, ...], root: sp.Expr) -> int | None:
    """The index of a bound proved <= the root of eq:dotV's first coefficient (so delta below it makes
    the coefficient negative), or None."""
    for i, b in enumerate(bounds):
        if _at_most_one(b / root, "bound / root"):
            return i
    return None


def _positive(b: sp.Expr) -> bool:
    """True when the bound b is proved > 0 for every value of its symbols (cos(pi/n) = 1 - e, e > 0);
    not attempted past :func:`~proofs_check.checks.symbolic.inequalities.within_factor_budget`."""
    original, b = b, b.subs(COS_N, 1 - E_COS)
    if not b.free_symbols:
        return constant_sign(b) == 1
    if not within_factor_budget(b):
        return False
    b = sp.factor(sp.cancel(b))
    if b.is_positive:
        record_equal(original, b.subs(E_COS, 1 - COS_N), note="a bound, written in e = 1 - cos(pi/n)")
        record_nonnegative(b, strict=True, note=f"the bound is > 0, {CITED_E}")
        return True
    return not b.free_symbols and constant_sign(b) == 1


def delta_lemmas() -> tuple[bool, sp.Expr]:
    """The method's two lemmas, and the root of eq:dotV's first coefficient in the paper's symbols.

    Schur: V > 0 iff B - (delta/k)^2 I > 0 (for every size q: :func:`schur_identity_general`, and explicitly
    for q = 2 as a cross-check); the first coefficient is increasing in delta with one root.
    """
    thr = sp.solve(sp.Eq(first_coefficient(), 0), DELTA)
    slope = sp.diff(first_coefficient(), DELTA)
    ok = schur_identity_general() and schur_identity_holds(2) and len(thr) == 1 \
        and bool(slope.is_positive) and sp.diff(first_coefficient(), DELTA, 2) == 0
    if ok:  # linear in delta with a positive slope: one root, and negative below it
        record_zero(first_coefficient().subs(DELTA, thr[0]), note="the root of eq:dotV's first coefficient")
        record_zero(first_coefficient() - first_coefficient().subs(DELTA, 0) - slope * DELTA,
                    note="the first coefficient is linear in delta")
        record_nonnegative(slope, strict=True, note="its slope in delta is > 0")
    root = thr[0].xreplace({MU: SYMBOLS["mu_hat"], CF: SYMBOLS["C_f"]}) if thr else sp.nan
    return ok, root


def _delta_counterexample(bounds: tuple[sp.Expr, ...], n: int, k2lam: sp.Expr, root: sp.Expr) -> dict | None:
    """A point (k, m, mu_hat, C_f) where delta just below min(bounds) breaks a conclusion (exact), or None.

    Searched on a grid in mpmath at 30 digits; a hit is confirmed exactly (constant_sign).
    """
    k, m, mu, cf = (SYMBOLS[s] for s in ("k", "m", "mu_hat", "C_f"))
    syms = (k, m, mu, cf)
    exprs = [b.subs(SYMBOLS["n"], n) for b in bounds] + [k2lam.subs(SYMBOLS["n"], n), root]
    f = sp.lambdify(syms, exprs, "mpmath")
    grid = [(kk, mm, uu, cc) for kk in SAMPLES[2:5] for mm in SAMPLES for uu in SAMPLES[1::2] for cc in (0, 1, 16)]
    with mpmath.workdps(30):
        for pt in grid:
            *bs, k2l, r = f(*(mpmath.mpf(sp.Rational(x).p) / sp.Rational(x).q for x in pt))
            M = min(bs)
            if not (M <= 0 or M * M > k2l or M > r):
                continue
            at = dict(zip(syms, pt))
            Me = sp.Min(*(b.subs(at) for b in exprs[:3]))
            checks = {"no admissible delta (min of the bounds <= 0)": constant_sign(Me),
                      "V not positive definite: (delta/k)^2 > lambda_min(B) near delta = min": constant_sign(exprs[3].subs(at) - Me ** 2),
                      "eq:dotV's first coefficient > 0 near delta = min": constant_sign(exprs[4].subs(at) - Me)}
            why = [w for w, s in checks.items() if s is not None and (s < 0 or (s == 0 and w.startswith("no")))]
            if why:
                return {"n": n, "k": pt[0], "m": pt[1], "mu_hat": pt[2], "C_f": pt[3], "min_bound": Me,
                        "lambda_min_B_k2": exprs[3].subs(at), "first_root": exprs[4].subs(at), "why": why[0]}
    return None


def decide_delta_bounds(cfg: RunConfig, bounds: tuple[sp.Expr, ...]) -> Decision:
    """Does every delta with 0 < delta < min(bounds) make V positive definite (A_sh = k I) and eq:dotV's
    first coefficient -mu/m + (delta/k)(1 + C_f/(2m)) negative, for all k, m, mu_hat > 0, C_f >= 0, n >= 2?

    Sufficient tests (sympy): every bound > 0; a pair with b_i b_j <= k^2 lambda_min(B); a bound <= the
    first coefficient's root. For symbolic n first, then for each n = 2..N; where they do not decide,
    a grid of constants is searched for a counterexample; none found means undetermined, never fails.

    Paper: eq:delta_cond, eq:Vcoerc.
    """
    ok, root = delta_lemmas()
    scope_g = ("general n (Schur complement for a symbolic size q, block matrices; bound algebra with c = cos(pi/n)); "
               "A_sh = k I")
    if not ok:
        return Decision(None, "the Schur-complement or first-coefficient lemma did not verify", scope_g, Strength.PROOF)
    n = SYMBOLS["n"]
    k2lam = SYMBOLS["k"] ** 2 * lambda_min_kI(n)
    pair, first = pair_bounds_positivity(bounds, k2lam), first_bound(bounds, root)
    names = ("bound1", "bound2", "bound3")
    if all(_positive(b) for b in bounds) and pair is not None and first is not None:
        return Decision(True, f"V > 0 iff (delta/k)^2 < lambda_min(B) (Schur); {names[pair[0]]} * {names[pair[1]]} <= "
                        f"k^2 lambda_min(B) = (k^3/m)(2 - 2cos(pi/n)) for every n, so delta^2/k^2 < lambda_min(B); "
                        f"{names[first]} <= {root}, the root of eq:dotV's first coefficient, which is increasing "
                        "in delta. (For non-scalar A_sh, V can fail to be positive definite: see stmt:lambda-min-B.)",
                        scope_g, Strength.PROOF)
    bad, unknown = [], []
    for nn in n_range(cfg):
        bs = tuple(b.subs(n, nn) for b in bounds)
        kl = k2lam.subs(n, nn)
        if all(_positive(b) for b in bs) and pair_bounds_positivity(bs, kl) is not None \
                and first_bound(bs, root) is not None:
            continue
        cex = _delta_counterexample(bounds, nn, k2lam, root)
        (bad if cex else unknown).append(cex or nn)
        if cex:
            break                       # one exact counterexample settles it
    scope = f"{n_scope(cfg)} exactly, all k, m, mu_hat > 0, C_f >= 0; A_sh = k I"
    if bad:
        c = bad[0]
        return Decision(False, f"at n = {c['n']}, k = {c['k']}, m = {c['m']}, "
                        f"mu_hat = {c['mu_hat']}, C_f = {c['C_f']} (min of the bounds {sp.N(c['min_bound'], 6)}): "
                        f"{c['why']}", scope, Strength.PROOF, c)
    if unknown:
        return Decision(None, f"the sufficient tests do not decide n = {unknown}, and no counterexample was found on "
                        "the grid of constants", scope, Strength.FINITE)
    return Decision(True, f"for each n = 2..{n_range(cfg).stop - 1}: every bound > 0, a pair of bounds with b_i b_j <= "
                    "k^2 lambda_min(B) (so V > 0 by Schur), and a bound <= the root of eq:dotV's first coefficient; "
                    "no general-n argument for this form", scope, Strength.FINITE)


def delta_statement(statement: Judged) -> Judged:
    """The statement of eq:delta_cond that check_delta_cond judges: its own, or (when the check runs for
    eq:Vcoerc, which rests on it) the paper's eq:delta_cond."""
    if statement.statement.id == "eq:delta_cond":
        return statement
    return Judged(paper_statement("eq:delta_cond"))


def check_delta_cond(cfg: RunConfig, statement: Judged) -> Verdict:
    """eq:delta_cond: every delta below the judged bound1, bound2, bound3 makes V positive definite
    (A_sh = k I) and eq:dotV's first coefficient negative.

    Paper: eq:delta_cond, eq:Vcoerc.
    """
    statement = delta_statement(statement)
    parts = ("bound1", "bound2", "bound3")
    return judge(statement, parts, lambda v: decide_delta_bounds(cfg, tuple(v[p] for p in parts)),
                 latex=lambda v: sp.latex(sp.StrictLessThan(sp.Symbol(r"\delta"), sp.Min(*(v[p] for p in parts),
                                                                                    evaluate=False), evaluate=False)),
                 tolerance="none: exact (sympy) for the sufficient tests; counterexamples are confirmed exactly",
                 consequences="eq:Vcoerc holds for A_sh = k I (and A_sh commuting with P P^T).")


#: the parameter of the ray t z along which V is evaluated (eq:Vcoerc)
RAY = sp.Symbol("t", positive=True)


def V_along_ray(B: sp.Matrix, z: sp.Matrix) -> sp.Expr:
    """V(t z, 0) for V of :func:`V_matrix` with this B (= P P^T A_sh / m), a polynomial in t = RAY (the
    expansion recorded as an ``identity`` witness)."""
    G = V_matrix(B, DELTA, K)
    w = sp.Matrix([*(RAY * z), *([0] * z.shape[0])])     # (t z, theta = 0)
    form = (w.T * G * w)[0, 0] / 2
    expanded = sp.expand(form)
    record_equal(form, expanded, note="V(t z, 0) = (t z, 0)^T G (t z, 0)/2, expanded")
    return expanded


def V_tends_to_minus_infinity(v_ray: sp.Expr) -> bool:
    """True when the polynomial V(t z, 0) in t has degree 2 and a negative leading coefficient."""
    if not v_ray.is_polynomial(RAY):
        return False
    poly = sp.Poly(v_ray, RAY)
    if poly.degree() != 2 or not poly.LC().is_negative:
        return False
    record_sign(poly.LC(), -1, note="the coefficient of t^2 in V(t z, 0): V -> -infinity along the ray")
    return True


def check_Vcoerc(cfg: RunConfig) -> Verdict:
    """eq:Vcoerc as a statement: lim V(z, theta) = +infinity, for every SPD A_sh that hyp:stiffbody allows.

    It is false: with the SPD A_sh of :func:`~.spectra.quadratic_form_counterexample` (n = 3, m = 1) and
    z = e_2, theta = 0, V(t z, 0) = t^2 <Bz,z>/2 with <Bz,z> < 0 (V from :func:`V_matrix`, which holds
    B's symmetric part), so V -> -infinity along that ray. By the README's definitions the statement is
    ``fails`` (false, with a counterexample); the lemma whose proof uses it (lemma:stiff_dissip) and
    eq:dotV, whose derivation assumes B symmetric, are the ``gap`` (check_B_symmetry). The verdict is the
    computed sign; strength ``proof`` when the counterexample was verified exactly (one n where the
    statement fails refutes it for certain), ``finite`` otherwise.

    Paper: eq:Vcoerc, hyp:stiffbody, stmt:lambda-min-B.
    """
    from proofs_check.checks.symbolic.s7_stiff.spectra import check_B_symmetry, quadratic_form_counterexample

    gap = check_B_symmetry(cfg)
    return refute_Vcoerc(gap, *quadratic_form_counterexample())


def refute_Vcoerc(gap: Verdict, Ash: sp.Matrix, z: sp.Matrix, _q: sp.Expr, lam_min: sp.Expr) -> Verdict:
    """eq:Vcoerc's verdict from a candidate counterexample (A_sh SPD, z) at n = 3, m = 1: ``fails`` with
    strength ``proof`` when V(t z, 0) -> -infinity is verified exactly (and lambda_min(B) > 0, so it is
    no degenerate case); otherwise ``gap``'s verdict (check_B_symmetry), strength ``finite``."""
    from proofs_check.checks.symbolic.s7_stiff.spectra import PPT, record_quadratic_form_counterexample

    spd = all(e.is_positive for e in Ash.eigenvals())
    v_ray = V_along_ray(PPT(3) * Ash, z)                  # m = 1
    refuted = bool(spd and V_tends_to_minus_infinity(v_ray) and lam_min > 0)
    if refuted:
        record_quadratic_form_counterexample(Ash, z, lam_min)
    ray = str(v_ray).replace("**", "^")
    why = (f"V(t e_2, 0) = {ray} -> -infinity as t -> infinity, for A_sh = {Ash.tolist()} (SPD, min eig > 0, allowed by "
           "hyp:stiffbody), n = 3, m = 1: the statement itself is false, hence 'fails' (README: false, with a "
           "counterexample), while lemma:stiff_dissip, whose proof uses it, and eq:dotV have the gap (B symmetric)")
    return dataclasses.replace(
        gap,
        status=Status.FAILS if refuted else gap.status,
        scope=("refuted by an exact counterexample (n = 3): explicit SPD A_sh, m = 1, V along the ray t e_2" if refuted
               else gap.scope),
        evidence=why if refuted else gap.evidence,
        consequences=gap.consequences,
        details={**gap.details, **({"counterexample": {"n": 3, "A_sh": Ash.tolist(), "z": list(z), "theta": 0,
                                                        "V_along_t_z": ray}} if refuted else {})},
        strength=Strength.PROOF if refuted else Strength.FINITE,
    )
