"""V' and eq:dotV: the derivative of V along solutions, the term estimates, and eq:Vsteep.

The three printed lines of V' (chain rule, substitution of z'', the <Psi, z'> identity), the majorant
assembled from the term estimates and its coefficients of ||z'||^2 and ||z||^2 (which eq:delta_cond's
first bound and eq:bound use), eq:dotV's judged coefficients, and eq:Vsteep / K_1 = {V' >= -1}.

Paper: eq:dotV, eq:Vsteep, eq:Vcoerc, lemma:stiff_dissip.
"""

from __future__ import annotations

import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.judge import Decision, judge
from proofs_check.checks.symbolic.algebra import functions_of_t, is_zero, n_range, n_scope, symmetric_symbols
from proofs_check.checks.symbolic.inequalities import ball_sign, nonnegative_or_witness
from proofs_check.checks.symbolic.s7_stiff.shape import C1, CF, DELTA, LAM, MBAR, MU, K, f_of
from proofs_check.checks.symbolic.s7_stiff.spectra import PPT
from proofs_check.checks.symbolic.witness_export import (
    record_counterexample,
    record_equal,
    record_nonnegative,
    record_sign,
    record_zero,
)
from proofs_check.config import RunConfig
from proofs_check.model import projection_matrix
from proofs_check.paper import statement as paper_statement
from proofs_check.paper.statement import SYMBOLS, Judged
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T

X, Y = sp.symbols("X Y", nonnegative=True)      # ||z||, ||z'||


#: the chain rule of eq:dotV's first line is checked on generic functions up to this n (same product rule
#: for every n; undefined-function derivatives are slow in sympy)
CHAIN_RULE_MAX_N = 4


def first_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """The coefficient of ||z'||^2 that the term estimates of eq:dotV give (Young weight eps; the paper's eps = 1)."""
    return sp.expand(dotV_majorant(eps)).coeff(Y, 2).subs(DELTA, delta)


def second_coefficient(delta: sp.Expr = DELTA, eps: sp.Expr = sp.Integer(1), lam: sp.Expr = LAM) -> sp.Expr:
    """The coefficient of ||z||^2 that the term estimates of eq:dotV give (Young weight eps; the paper's eps = 1)."""
    return sp.expand(dotV_majorant(eps)).coeff(X, 2).subs({DELTA: delta, LAM: lam})


# ---------------------------------------------------------------------- V' and eq:dotV
def _expanded(residual: sp.Expr, note: str) -> sp.Expr:
    """``residual`` expanded; when that is 0, the residual itself is recorded as an ``identity`` witness."""
    e = sp.expand(residual)
    if e == 0 and residual != 0:
        record_zero(residual, note=note)
    return e


def _record_nonzero(residual: sp.Expr, note: str) -> None:
    """A ``counterexample`` of a residual that is not 0: its unknowns (symbols, generic functions and their
    derivatives) at the points 1, 2, 3, ... in turn, where the exact value is nonzero."""
    unknowns = sorted(residual.atoms(sp.Derivative) | residual.atoms(sp.core.function.AppliedUndef)
                      | (residual.free_symbols - {T}), key=sp.default_sort_key)
    point = {u: sp.Integer(i + 1) for i, u in enumerate(unknowns)}
    value = sp.nsimplify(residual.xreplace(point))
    if value.is_Rational and value != 0:
        record_counterexample(residual, point, value, note=note)


def V_expr(z: sp.Matrix, th: sp.Matrix, B: sp.Matrix, delta: sp.Expr = DELTA, k: sp.Expr = K) -> sp.Expr:
    """V(z, theta) = ||theta||^2/2 + <B z, z>/2 + (delta/k) <z, theta>."""
    return (th.T * th)[0, 0] / 2 + (z.T * B * z)[0, 0] / 2 + delta / k * (z.T * th)[0, 0]


def vdot_first_line_residual(n: int, B: sp.Matrix) -> sp.Expr:
    """d/dt V(z, z') minus the printed first line <z'',z'> + <Bz,z'> + (delta/k)||z'||^2 + (delta/k)<z,z''>."""
    z = functions_of_t("z", n - 1)
    zd, zdd = z.diff(T), z.diff(T, 2)
    printed = (zdd.T * zd)[0, 0] + ((B * z).T * zd)[0, 0] + DELTA / K * (zd.T * zd)[0, 0] + DELTA / K * (z.T * zdd)[0, 0]
    return _expanded(sp.diff(V_expr(z, zd, B), T) - printed, f"eq:dotV's first line, n = {n}")


def vdot_last_lines_residual(n: int, B: sp.Matrix) -> sp.Expr:
    """Printed line 1 with z'' = Psi - B(z - L) minus the printed last line (Psi, z, z', L free symbols)."""
    q = n - 1
    z = sp.Matrix(sp.symbols(f"z1:{n}", real=True))
    zd = sp.Matrix(sp.symbols(f"zd1:{n}", real=True))
    Psi = sp.Matrix(sp.symbols(f"Psi1:{n}", real=True))
    L = sp.Matrix(sp.symbols(f"L1:{n}", real=True))
    zdd = Psi - B * (z - L)
    ip = lambda a, b: (a.T * b)[0, 0]
    line1 = ip(zdd, zd) + ip(B * z, zd) + DELTA / K * ip(zd, zd) + DELTA / K * ip(z, zdd)
    last = (ip(Psi, zd) + ip(B * L, zd) + DELTA / K * ip(B * L, z) + DELTA / K * ip(zd, zd)
            + DELTA / K * ip(z, Psi) - DELTA / K * ip(B * z, z))
    assert q == len(z)
    return _expanded(line1 - last, f"eq:dotV's last lines (z'' = Psi - B(z - L)), n = {n}")


def psi_dot_identity_residual(n: int) -> sp.Expr:
    """<Psi, z'> + (1/m) sum (f(x'_{i+1}) - f(x'_i))(x'_{i+1} - x'_i) with z' = P x' (first estimate's identity)."""
    xd = sp.Matrix(sp.symbols(f"xd1:{n + 1}", real=True))
    zd = projection_matrix(n) * xd
    Psi = sp.Matrix([(f_of(xd[i]) - f_of(xd[i + 1])) / MBAR for i in range(n - 1)])
    rhs = -sum((f_of(xd[i + 1]) - f_of(xd[i])) * (xd[i + 1] - xd[i]) for i in range(n - 1)) / MBAR
    return _expanded((Psi.T * zd)[0, 0] - rhs, f"<Psi, z'> with z' = P x', n = {n}")


def dotV_majorant(eps: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """The bound on V' assembled from the term estimates (Young weight eps; the paper's eps = 1):

    <Psi,z'> <= -(mu/m) Y^2; <BL,z'> + (delta/k)<BL,z> <= c_1 (X + Y); (delta/k)||z'||^2 = (delta/k) Y^2;
    (delta/k)<z,Psi> <= (delta/k)(C_f/m) X Y <= (delta/k)(C_f/(2m))(eps X^2 + Y^2/eps);
    -(delta/k)<Bz,z> <= -(delta/k) lambda X^2 (B symmetric).
    """
    return (-MU / MBAR * Y ** 2 + C1 * (X + Y) + DELTA / K * Y ** 2
            + DELTA / K * CF / (2 * MBAR) * (eps * X ** 2 + Y ** 2 / eps) - DELTA / K * LAM * X ** 2)


def _norms(expr: sp.Expr) -> sp.Expr:
    """X, Y renamed ||z||, ||z'|| for printing."""
    return expr.xreplace({X: sp.Symbol(r"\|z\|"), Y: sp.Symbol(r"\|\dot z\|")})


#: the paper's symbols of eq:dotV's parts -> this module's
_DOTV_NAMES = {SYMBOLS["mu_hat"]: MU, SYMBOLS["m"]: MBAR, SYMBOLS["delta"]: DELTA, SYMBOLS["k"]: K, SYMBOLS["C_f"]: CF,
               SYMBOLS["lambda_min"]: LAM}


def dotV_coefficients(statement: Judged | None = None) -> tuple[sp.Expr, sp.Expr]:
    """eq:dotV's judged coefficients of ||z'||^2 and ||z||^2 (default: as printed), in this module's symbols."""
    j = statement if statement is not None else Judged(paper_statement("eq:dotV"))
    return tuple(j.value(p).xreplace(_DOTV_NAMES) for p in ("coef_dz", "coef_z"))


def printed_dotV() -> sp.Expr:
    """The right-hand side of eq:dotV as printed (its coefficients from the registry)."""
    a, b = dotV_coefficients()
    return a * Y ** 2 + b * X ** 2 + C1 * (Y + X)


def dotV_attained() -> tuple[sp.Expr, sp.Expr]:
    """Coefficients V' attains, for n = 2, L = 0 and f = mu u (which satisfies (A3), (A4) with equality):
    at z = 0 (the ||z'||^2 coefficient) and at z' = 0, x' = 0 (the ||z||^2 one), from the printed last
    line of V' (vdot_last_lines_residual verifies it). No bound of eq:dotV's form can have smaller ones."""
    zs, zds = sp.symbols("zs zds", real=True)
    lam = LAM                                      # n = 2: B = 2k/m is its own smallest eigenvalue
    psi = -MU / MBAR * zds                         # (f(x_1') - f(x_2'))/m with f = mu u and z' = x_1' - x_2'
    vdot = lambda z, zd, ps: ps * zd + DELTA / K * zd ** 2 + DELTA / K * z * ps - DELTA / K * lam * z ** 2
    return (sp.expand(vdot(0, zds, psi) / zds ** 2), sp.expand(vdot(zs, 0, 0) / zs ** 2))


def dotV_derivation_failures(cfg: RunConfig) -> list[str]:
    """The steps of V''s computation and term estimates that fail (none: the derivation is right)."""
    return list(_dotV_derivation_failures(n_range(cfg).stop - 1))


@witnesses.cached(maxsize=4)
def _dotV_derivation_failures(n_top: int) -> tuple[str, ...]:
    bad = []
    for n in range(2, n_top + 1):
        B = K * PPT(n) / MBAR                    # A_sh = k I: B symmetric
        if vdot_last_lines_residual(n, symmetric_symbols(n - 1, "b") if n <= 5 else B) != 0:
            bad.append(f"last lines n={n}")
        if psi_dot_identity_residual(n) != 0:
            bad.append(f"<Psi,z'> identity n={n}")
        if n <= CHAIN_RULE_MAX_N and vdot_first_line_residual(n, B) != 0:
            bad.append(f"first line n={n}")
    # (A4) restricted to one coordinate: <F(v) - F(w), v - w> with v = w + h e_i is (f(w_i + h) - f(w_i)) h
    w, h = sp.symbols("w h", real=True)
    scalar_A4 = _expanded((f_of(w + h) - f_of(w)) * h - (f_of(w + h) - f_of(w)) * ((w + h) - w), "(A4) in one "
                          "coordinate") == 0
    # Young: (C_f/m) X Y <= (C_f/(2m))(X^2 + Y^2) since the difference is (C_f/(2m))(X - Y)^2
    young_gap = CF / (2 * MBAR) * (X ** 2 + Y ** 2) - CF / MBAR * X * Y
    young = sp.factor(young_gap) == CF * (X - Y) ** 2 / (2 * MBAR)
    if young:
        record_equal(young_gap, CF * (X - Y) ** 2 / (2 * MBAR), note="Young: the difference is (C_f/(2m))(X - Y)^2")
    # the first line needs B symmetric: with the non-commuting SPD A_sh of stmt:lambda-min-B it fails
    Bns = PPT(3) * sp.Matrix([[10, 3], [3, 1]]) / MBAR
    with witnesses.suspended():  # a control, not a step: its residual is nonzero (recorded below)
        nonsym_residual = vdot_first_line_residual(3, Bns)
    nonsym = nonsym_residual != 0
    if nonsym:
        _record_nonzero(nonsym_residual, "eq:dotV's first line for a non-symmetric B (n = 3): nonzero")
    return tuple(bad + [name for name, ok in (("scalar (A4)", scalar_A4), ("Young", young),
                                              ("non-symmetric B detected", nonsym)) if not ok])


def _record_at_least(judged: sp.Expr, derived: sp.Expr, name: str) -> None:
    """The witnesses of judged >= derived (shown by :func:`nonnegative_or_witness`): judged - derived equals its
    factored form (``identity``), which is >= 0 (``nonnegative``; ``sign`` for a constant)."""
    slack = sp.factor(sp.cancel(sp.sympify(judged - derived)))
    record_equal(sp.Add(judged, sp.Mul(-1, derived, evaluate=False), evaluate=False), slack,
                 note=f"{name} minus what the term estimates give")
    if slack.free_symbols:
        record_nonnegative(slack, note=f"{name} is at least what the term estimates give")
    elif slack.is_Rational:
        record_sign(slack, int(sp.sign(slack)), note=f"{name} minus what the term estimates give")


def decide_dotV(cfg: RunConfig, coef_dz: sp.Expr, coef_z: sp.Expr) -> Decision:
    """Is each judged coefficient at least what the term estimates give (then the bound holds), and is
    neither below what V' attains (then it is false)?  Between the two: undetermined.

    Paper: eq:dotV.
    """
    scope = (f"{n_scope(cfg)} for the substitution of z'' (symbolic symmetric B for n <= 5, B = k P P^T/m above) "
             f"and the <Psi,z'> identity; the chain rule (first line) on generic functions for n <= {CHAIN_RULE_MAX_N}; "
             "symbolic constants for the assembly; A_sh = k I")
    bad = dotV_derivation_failures(cfg)
    if bad:
        return Decision(None, f"the derivation of V' did not verify: {bad}", scope, Strength.FINITE)
    derived = (first_coefficient(), second_coefficient())
    attained = dotV_attained()
    for name, judged, d, att in zip(("coef_dz", "coef_z"), (coef_dz, coef_z), derived, attained):
        ok, w = nonnegative_or_witness(judged - att)
        if ok is False:
            return Decision(False, f"{name} is below {att}, the coefficient V' attains for n = 2, f = mu u, L = 0 (at "
                            f"z = 0, resp. z' = 0), at {w}", scope, Strength.FINITE, {"part": name, "attained": str(att), **w})
        ok, w = nonnegative_or_witness(judged - d)
        if ok is not True:
            return Decision(None, f"{name} is not shown >= {d}, what the term estimates give", scope, Strength.FINITE)
        _record_at_least(judged, d, name)
    return Decision(True, "the three printed lines agree exactly; <Psi,z'> = -(1/m) sum (f(x'_{i+1})-f(x'_i))(x'_{i+1}-x'_i) "
                    "<= -(mu/m)||z'||^2 by (A4) in one coordinate; Cauchy-Schwarz with |f(a)-f(b)| <= C_f|a-b| and "
                    "Young (difference (C_f/2m)(X-Y)^2) give <Psi,z> <= (C_f/2m)(X^2+Y^2); collecting gives "
                    f"coefficients {derived[0]} and {derived[1]}, at most the judged ones. The first line uses "
                    "d/dt <Bz,z>/2 = <Bz,z'>, false for non-symmetric B (residual nonzero for a non-commuting SPD "
                    "A_sh: see stmt:lambda-min-B)", scope, Strength.FINITE)


def check_dotV(cfg: RunConfig, statement: Judged | None = None) -> Verdict:
    """The computation of V' (the three printed lines), the term estimates and eq:dotV's two coefficients.

    Paper: eq:dotV and the align* before it (lemma:stiff_dissip's proof).
    """
    j = statement if statement is not None else Judged(paper_statement("eq:dotV"))
    return judge(j, ("coef_dz", "coef_z"),
                 lambda v: decide_dotV(cfg, v["coef_dz"].xreplace(_DOTV_NAMES), v["coef_z"].xreplace(_DOTV_NAMES)),
                 latex=lambda v: sp.latex(sp.LessThan(sp.Symbol(r"\dot{\mathcal V}"), _norms(
                     v["coef_dz"] * Y ** 2 + v["coef_z"] * X ** 2 + C1 * (Y + X)))),
                 tolerance="none: exact (sympy)",
                 consequences="eq:Vsteep, hyp:stiffbody's threshold and lemma:stiff_dissip rest on it.")


def check_vsteep(cfg: RunConfig) -> Verdict:
    """eq:Vsteep and K_1 = {V' >= -1}: V' depends on the full velocity x', not only on (z, z').

    Paper: eq:Vsteep, eq:Vcoerc and the definition of K_1 (lemma:stiff_dissip's proof).
    """
    # V' = <Psi(t,x'), z' + (delta/k) z> + (terms in z, z', L): two velocities with the same z' = P x'
    # but different Psi give different V' at the same (z, z')
    f = lambda u: u + sp.sin(u) / 2            # strongly monotone (mu = 1/2), Lipschitz (C_f = 3/2)
    psi_a = (f(sp.Integer(0)) - f(sp.Integer(1)))   # x' = (0, 1), m = 1
    psi_b = (f(sp.Integer(1)) - f(sp.Integer(2)))   # x' = (1, 2): same z' = 1
    # exact: a certified ball of Psi_a - Psi_b excludes 0 (recorded as a counterexample of the formula
    # Psi(x_1', x_2') - Psi(y_1', y_2') at the two velocities)
    depends = ball_sign(psi_a - psi_b) in (-1, 1)
    if depends:
        x1, x2, y1, y2 = sp.symbols("x1 x2 y1 y2", real=True)
        psi_difference = (f(x1) - f(x2)) - (f(y1) - f(y2))
        record_counterexample(psi_difference, {x1: 0, x2: 1, y1: 1, y2: 2}, psi_a - psi_b,
                              note="Psi at x' = (0, 1) and (1, 2), f(u) = u + sin(u)/2: the same z' = 1, different Psi")
    # the majorant W(X, Y) of eq:dotV with negative quadratic coefficients a, b -> -infinity; on the circle
    # X^2 + Y^2 = r^2, W <= -gamma r^2 + c_1 sqrt(2) r with gamma = min(-a, -b) > 0
    gamma, r = sp.symbols("gamma r", positive=True)
    W_radial = -gamma * r ** 2 + C1 * sp.sqrt(2) * r
    # a polynomial in r of degree 2 whose leading coefficient -gamma is < 0 tends to -infinity
    radial = sp.Poly(W_radial, r)
    to_minus_inf = radial.degree() == 2 and bool((-radial.LC()).is_positive)
    if to_minus_inf:
        record_nonnegative(-radial.LC(), strict=True, note="minus the r^2 coefficient of W on the circle of radius r")
    R = max(sp.solve(sp.Eq(W_radial, -1), r), key=lambda e: sp.N(e.subs({gamma: 1, C1: 1})))
    ok_fix = to_minus_inf and is_zero(W_radial.subs(r, R) + 1)
    status = Status.GAP if depends and ok_fix else (Status.HOLDS if not depends else Status.FAILS)
    return Verdict(
        status=status,
        scope=("refuted by an exact counterexample (n = 2): f(u) = u + sin(u)/2 (satisfies (A1)-(A4) and (A6)'s "
               "Lipschitz bound), a certified nonzero difference; symbolic majorant" if depends else
               "n = 2, f(u) = u + sin(u)/2: the difference of Psi was not certified nonzero; symbolic majorant"),
        evidence=(f"Psi at x' = (0,1) and (1,2) (same z' = 1) differ by {tex(sp.simplify(psi_a - psi_b))} != 0, so "
                  "V'(z, theta) is not a function of (z, theta) and K_1 = {V' >= -1} is not defined as written; "
                  "replacing V' by the majorant W of eq:dotV (a function of ||z||, ||theta|| only) repairs it: "
                  f"W -> -infinity, {{W >= -1}} lies in the ball of radius {tex(R)}, and V' <= W gives forward invariance "
                  "of {V <= M_1} and the entry time t~0"),
        printed=r"K_1=\{(z,\theta)\colon \dot{\mathcal V}(z,\theta)\ge -1\}",
        corrected=r"K_1=\{(z,\theta)\colon W(\|z\|,\|\theta\|)\ge -1\},\ " + sp.latex(
            sp.Eq(sp.Symbol("W"), _norms(printed_dotV()))),
        consequences=("this step of lemma:stiff_dissip is repaired by defining K_1 through the majorant of eq:dotV; "
                      "the lemma's other gap (A_sh must commute with P P^T, eq:Vcoerc) remains."),
        # one certified pair of velocities refutes "V' is a function of (z, theta)" for certain
        strength=Strength.PROOF if depends else Strength.FINITE,
    )
