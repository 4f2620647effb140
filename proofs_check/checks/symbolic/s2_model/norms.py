"""Section 2's norms: ||.||_M := g(<M., .>) (stmt:norm-M) and ||.||_{A_sh} (hyp:A5) as norms for
every SPD weight, and the reading of E they give.

Paper: stmt:norm-M, hyp:A5, eq:massmatrix, eq:Aenergy.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping
from dataclasses import replace

import sympy as sp

from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import (
    is_zero,
    latex_eq,
    masses,
    n_range,
    n_scope,
    paper_A,
    paper_l,
    spd_integer_matrix,
    symmetric_symbols,
)
from proofs_check.checks.symbolic.general_n import negative_beyond
from proofs_check.checks.symbolic.matrix_n import Facts, is_zero_given
from proofs_check.checks.symbolic.matrix_n import N as MATRIX_N
from proofs_check.checks.symbolic.s2_model.equations import gradient_matches
from proofs_check.checks.symbolic.s2_model.witness import WITNESS_TOL, _numeric, zero_or_witness
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import said, tex
from proofs_check.results import Strength, Verdict


# ---------------------------------------------------------------------- stmt:norm-M, hyp:A5
def quadratic_form(Mm: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """<M x, x>: the printed definition of ||x||_M (eq:massmatrix)."""
    return (x.T * Mm * x)[0, 0]


def norm_from_form(g: sp.Expr) -> Callable[[sp.Matrix, sp.Matrix], sp.Expr]:
    """The norm ||x||_W = g(<W x, x>) that a judged part ``g`` (in q = <W x, x>) defines."""
    q = SYMBOLS["q"]
    return lambda W, x: g.subs(q, quadratic_form(W, x))


def norm_axioms_counterexample(norm: Callable[[sp.Matrix, sp.Matrix], sp.Expr], n: int = 2,
                               weight: sp.Matrix | None = None) -> str:
    """A violated norm axiom for ``norm`` with the weight W (default M = diag(m_i)), or '' if homogeneity
    and the triangle inequality hold on the exact test vectors (homogeneity with symbolic c, triangle
    with x = y = e_1).
    """
    Mm = sp.diag(*masses(n)) if weight is None else weight
    n = Mm.shape[0]
    x = sp.Matrix(sp.symbols(f"y1:{n + 1}", real=True))
    c = sp.Symbol("c", real=True)
    if not is_zero(norm(Mm, c * x) - sp.Abs(c) * norm(Mm, x)):
        return f"homogeneity: ||c x|| - |c| ||x|| = {tex(sp.factor(norm(Mm, c * x) - sp.Abs(c) * norm(Mm, x)))}"
    e1 = sp.Matrix([1] + [0] * (n - 1))
    gap = sp.simplify(norm(Mm, 2 * e1) - 2 * norm(Mm, e1))
    if gap.is_positive:
        return f"triangle: ||e1 + e1|| - 2||e1|| = {gap} > 0"
    return ""


def weighted_lagrange_identity(n: int, weights: tuple | None = None) -> bool:
    """(sum m x^2)(sum m y^2) - (sum m x y)^2 = sum_{i<j} m_i m_j (x_i y_j - x_j y_i)^2: Cauchy-Schwarz,
    hence the triangle inequality, for <M., .>^{1/2} (``weights`` default: symbolic masses)."""
    m = masses(n) if weights is None else weights
    x = sp.symbols(f"x1:{n + 1}", real=True)
    y = sp.symbols(f"y1:{n + 1}", real=True)
    lhs = sum(m[i] * x[i] ** 2 for i in range(n)) * sum(m[i] * y[i] ** 2 for i in range(n)) \
        - sum(m[i] * x[i] * y[i] for i in range(n)) ** 2
    rhs = sum(m[i] * m[j] * (x[i] * y[j] - x[j] * y[i]) ** 2 for i in range(n) for j in range(i + 1, n))
    return sp.expand(lhs - rhs) == 0


def root_norm(Mm: sp.Matrix, x: sp.Matrix) -> sp.Expr:
    """The corrected ||x||_M = <M x, x>^{1/2}."""
    return sp.sqrt(quadratic_form(Mm, x))


def cauchy_schwarz_spd(cfg: RunConfig, weight: str) -> tuple[bool, str]:
    """Cauchy-Schwarz for <W., .> (so the triangle inequality for <W., .>^{1/2}), for every dimension of
    the n-range: W = diag(m_i) by the weighted Lagrange identity (symbolic masses); W = A_sh SPD by
    W = R^T R (exact Cholesky of seeded SPD integer matrices), so <Wx, y> = <Rx, Ry>, and the
    Euclidean Lagrange identity in Rx, Ry. Returns (verified, scope text)."""
    if weight == "mass":
        return all(weighted_lagrange_identity(n) for n in n_range(cfg)), \
            f"weighted Lagrange identity with symbolic masses for {n_scope(cfg)}"
    rng = random.Random(cfg.seed)
    ok = True
    for n in n_range(cfg):
        d = n - 1
        W = spd_integer_matrix(d, rng)
        R = W.cholesky(hermitian=False)            # W = R R^T, R lower triangular, exact
        ok = ok and is_zero(R * R.T - W) and weighted_lagrange_identity(d, (1,) * d)
    return ok, f"A_sh = R R^T (exact Cholesky of seeded SPD integer A_sh) and the Lagrange identity, {n_scope(cfg)}"


def general_n_cauchy_schwarz(weight: str) -> str | None:
    """The triangle inequality for <W., .>^{1/2}, W symmetric positive semi-definite of symbolic size d (n for
    the masses, n - 1 for A_sh), or None when a step does not close:

    1. <W(x + t y), x + t y> = a + 2 b t + c t^2 with a = <Wx, x>, b = <Wx, y>, c = <Wy, y>: a matrix identity
       of symbolic size, by W^T = W (:func:`matrix_n.is_zero_given`);
    2. it is >= 0 for every t; at t = -b/c (c > 0) it is (ac - b^2)/c, so b^2 <= ac (Cauchy-Schwarz; c = 0
       forces b = 0 the same way, t -> -infinity sign(b));
    3. at t = 1, ||x + y||^2 = a + 2b + c = (sqrt(a) + sqrt(c))^2 - 2(sqrt(ac) - b) <= (||x|| + ||y||)^2.

    Paper: stmt:norm-M (W = M, diagonal so symmetric), hyp:A5 (W = A_sh, symmetric).
    """
    d = MATRIX_N if weight == "mass" else MATRIX_N - 1
    W = sp.MatrixSymbol("M" if weight == "mass" else "A_sh", d, d)
    x, y = sp.MatrixSymbol("x", d, 1), sp.MatrixSymbol("y", d, 1)
    t = sp.Symbol("t", real=True)
    a, b, c = sp.Symbol("a", nonnegative=True), sp.Symbol("b", real=True), sp.Symbol("c", positive=True)
    expansion = (x + t * y).T * W * (x + t * y) - (x.T * W * x + 2 * t * x.T * W * y + t ** 2 * y.T * W * y)
    if not is_zero_given(expansion, Facts((W,))):
        return None
    quadratic = a + 2 * b * t + c * t ** 2
    if sp.expand(quadratic.subs(t, -b / c) * c - (a * c - b ** 2)) != 0:
        return None
    if sp.expand((sp.sqrt(a) + sp.sqrt(c)) ** 2 - quadratic.subs(t, 1) - 2 * (sp.sqrt(a) * sp.sqrt(c) - b)) != 0:
        return None
    size = "n" if weight == "mass" else "n - 1"
    return (f"<W(x + t y), x + t y> = a + 2bt + ct^2 for W = {W.name} of symbolic size {size} (W^T = W), >= 0 at "
            "t = -b/c gives b^2 <= ac, and t = 1 gives ||x + y|| <= ||x|| + ||y||")


def _axiom_points(with_n: bool = False) -> list[dict]:
    """Points (c, q) where a homogeneity residual is evaluated when sympy cannot simplify it (and n = 2, 3, 13,
    51 when the judged g uses n)."""
    c, q = sp.Symbol("c", real=True), SYMBOLS["q"]
    ns = (2, 3, 13, 51) if with_n else (None,)
    return [{c: cv, q: qv, **({SYMBOLS["n"]: nv} if nv else {})}
            for nv in ns for cv in (2, -3, sp.Rational(1, 2)) for qv in (1, 2, sp.Rational(7, 3))]


#: how far below the n0 that general_n.negative_beyond returns the first n with g(1) <= 0 is looked for
MAX_SCAN = 64


def _definiteness(g1: sp.Expr, scope: str) -> Decision | None:
    """None when g(1) > 0 (for every n >= 2 when it uses n); else the Decision (fails with the n where
    g(1) <= 0, or undetermined)."""
    n = SYMBOLS["n"]
    if n in g1.free_symbols:
        p = sp.Symbol("p", integer=True, nonnegative=True)
        if sp.simplify(g1.subs(n, p + 2)).is_positive:
            return None
        n0 = negative_beyond(g1, n, strict=True)
        if n0 is not None:
            # negative_beyond finds where to look (past a root); the first such n below it, if any, is the one named
            n0 = next((k for k in range(max(2, n0 - MAX_SCAN), n0) if not sp.simplify(g1.subs(n, k)).is_positive), n0)
        if n0 is not None and not sp.simplify(g1.subs(n, n0)).is_positive:
            value = g1.subs(n, n0)
            return Decision(False, f"not a norm for n = {n0}: g(1) = {tex(value)} is not > 0, so ||x|| <= 0 for x != 0",
                            scope, Strength.PROOF, {"axiom": "definiteness", "n": n0, "q": "1", "value": str(value)})
        return Decision(None, f"the sign of g(1) = {g1} for every n >= 2", scope, Strength.FINITE)
    val = _numeric(g1, {})
    if is_zero(g1) or (val is not None and val < -WITNESS_TOL):
        return Decision(False, f"not a norm: g(1) = {g1} is not > 0, so ||x|| <= 0 for x != 0", scope,
                        Strength.PROOF, {"axiom": "definiteness", "q": "1", "value": float(val or 0)})
    if val is None or val <= WITNESS_TOL:
        return Decision(None, f"the sign of g(1) = {g1} (its floating-point value is within {WITNESS_TOL:g} of 0: not signed)", scope, Strength.PROOF)
    return None


def decide_norm(cfg: RunConfig, g: sp.Expr, weight: str) -> Decision:
    """Is ||x||_W := g(<W x, x>) a norm for every SPD weight W (the masses, or A_sh)?

    Homogeneity g(c^2 q) = |c| g(q) for symbolic c, q forces g(q) = g(1) q^{1/2} (q > 0) and g(0) = 0;
    then definiteness is g(1) > 0 (for every n when g uses n), and the triangle inequality is Cauchy-Schwarz
    for <W., .>, proved for W of symbolic size (:func:`general_n_cauchy_schwarz`) and verified for every
    dimension of the n-range as a cross-check (:func:`cauchy_schwarz_spd`).

    Paper: stmt:norm-M (W = M), hyp:A5 (W = A_sh).
    """
    q, c = SYMBOLS["q"], sp.Symbol("c", real=True)
    Wn = sp.diag(*masses(2)) if weight == "mass" else symmetric_symbols(2)
    scope_hom = "homogeneity for symbolic c, q (every dimension)"
    hom = g.subs(q, c ** 2 * q) - sp.Abs(c) * g
    ok, wit = zero_or_witness(hom, _axiom_points(SYMBOLS["n"] in g.free_symbols))
    if ok is False:
        shown = "" if SYMBOLS["n"] in g.free_symbols else norm_axioms_counterexample(norm_from_form(g), weight=Wn)
        if "n" in wit:
            wit = {**wit, "n": int(wit["n"])}
        return Decision(False, f"not a norm: {shown or 'homogeneity fails'} (W = {Wn.tolist()})", scope_hom,
                        Strength.PROOF, {"axiom": "homogeneity", **wit})
    if ok is None:
        return Decision(None, f"sympy cannot simplify g(c^2 q) - |c| g(q) = {hom}, only its floating-point samples are 0", scope_hom,
                        Strength.PROOF)
    g1 = g.subs(q, 1)
    bad = _definiteness(g1, scope_hom)
    if bad is not None:
        return bad
    cs, cs_scope = cauchy_schwarz_spd(cfg, weight)
    general = general_n_cauchy_schwarz(weight)
    if not cs:
        scope = f"{scope_hom}; triangle inequality: {cs_scope}"
        if general is not None:
            return Decision(None, f"the general-n Cauchy-Schwarz argument ({general}) and the exact identity for "
                            f"{n_scope(cfg)} disagree: one of them is wrong", scope, Strength.FINITE)
        return Decision(False, "Cauchy-Schwarz identity failed", scope, Strength.FINITE)
    evidence = (f"g(c^2 q) = |c| g(q) exactly, so ||x|| = g(1) <W x, x>^(1/2) with g(1) = {g1} > 0; "
                "the triangle inequality is Cauchy-Schwarz for <W., .>")
    if general is None:
        return Decision(True, f"{evidence} (no general-n argument: the symbolic-size expansion did not close)",
                        f"{scope_hom}; triangle inequality: {cs_scope}", Strength.FINITE)
    return Decision(True, f"{evidence}: {general}", f"{scope_hom}; triangle inequality for symbolic n: the "
                    f"expansion of <W(x + t y), x + t y> with W^T = W (matrix of symbolic size) and the discriminant; "
                    f"{cs_scope} as a cross-check", Strength.PROOF)


def energy_reading(g: sp.Expr) -> bool:
    """Does E = 1/2 ||P x - L||^2_{A_sh}, with the judged norm, have eq:Aenergy's gradient A x - l (n = 2)?"""
    norm = norm_from_form(g)
    return gradient_matches(2, paper_A, paper_l,
                            energy_fn=lambda x, Ash, L: sp.Rational(1, 2) * norm(Ash, projection_matrix(len(x)) * x - L) ** 2)


def _judge_norm(cfg: RunConfig, statement: Judged, weight: str, name: str, consequences: str) -> Verdict:
    """The verdict of decide_norm on the part ``norm``, with the reading of E in the evidence."""
    def decide(v: Mapping) -> Decision:
        d = decide_norm(cfg, v["norm"], weight)
        usage = energy_reading(v["norm"])
        return replace(d, evidence=f"{d.evidence}; with this norm E = 1/2||Px-L||^2_{{A_sh}} has eq:Aenergy's "
                       f"gradient A x - l: {said(usage)}")
    form = sp.Symbol(rf"\langle {name} x, x\rangle")
    lhs = sp.Symbol(rf"\|x\|_{{{name}}}")
    return judge(statement, ("norm",), decide,
                 latex=lambda v: latex_eq(lhs, v["norm"].subs(SYMBOLS["q"], form)),
                 tolerance="none: exact (sympy); a numeric witness at 40 digits only to exhibit a failure",
                 consequences=consequences)


def check_norm_M(cfg: RunConfig, statement: Judged) -> Verdict:
    """stmt:norm-M: ||.||_M := g(<M., .>), printed g(q) = q (no square root), is a norm; the paper uses it as one.

    Paper: eq:massmatrix, stmt:norm-M (and the same definition of ||.||_{A_sh} in hyp:A5).
    """
    return _judge_norm(cfg, statement, "mass", r"\mathbb{M}", (
        "hyp:A5 has the same slip for ||.||_{A_sh}. eq:defE, eq:dotE, eq:dotEb, stmt:psi-bound and the appendix "
        "(th:glob_existence) are correct with the square-root reading; none survives the literal reading, all "
        "survive the corrected one."))


def check_norm_Ash(cfg: RunConfig, statement: Judged) -> Verdict:
    """hyp:A5: ||.||_{A_sh} := g(<A_sh ., .>), printed g(q) = q (no square root), is a norm on R^{n-1}.

    Read literally, E = 1/2 ||z - L||^2_{A_sh} would be 1/2 <A_sh(z-L), z-L>^2, a quartic whose gradient is
    not eq:Aenergy's A x - l (reported in the evidence); the norm axioms are tested with A_sh weights.

    Paper: hyp:A5, eq:Aenergy, stmt:norm-M.
    """
    return _judge_norm(cfg, statement, "A_sh", r"\mathbb{A}_{sh}", (
        "eq:Aenergy, eq:defE and eq:Vcoerc use the square-root reading and hold with it; (A5) itself is "
        "otherwise as printed (A_sh SPD, L T-periodic and bounded)."))
