"""Section 2's assumptions on the masses and the friction: M positive definite (eq:massmatrix); (A4) is
the strong monotonicity of each F_i and, with (A3), gives (A4*); hyp:Dfric (A4*) is strictly weaker
(ex:resonance's law).

Paper: eq:massmatrix, hyp:A4, hyp:A3, hyp:Dfric, ex:resonance.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.checks.symbolic.algebra import is_zero, latex_eq, n_range, n_scope
from proofs_check.checks.symbolic.inequalities import constant_sign
from proofs_check.checks.symbolic.matrix_n import positive_square_coefficient, quadratic_form_summand
from proofs_check.checks.symbolic.witness_export import record_equal, record_nonnegative
from proofs_check.config import RunConfig
from proofs_check.prose import tex
from proofs_check.results import Status, Strength, Verdict
from proofs_check.symbols import T


def mass_matrix_positive(n: int, sign: int = 1) -> bool:
    """<M x, x> = sum m_i x_i^2 > 0 for x != 0 when every m_i > 0 (``sign=-1`` tries m_i < 0)."""
    m = [sp.Symbol(f"m{i}", positive=True) * sign for i in range(1, n + 1)]
    x = sp.Matrix(sp.symbols(f"x1:{n + 1}", real=True))
    form = sp.expand((x.T * sp.diag(*m) * x)[0, 0])
    return bool(sp.Eq(form, sum(mi * xi**2 for mi, xi in zip(m, x)))) and all(mi.is_positive for mi in m)


#: the mass matrix's entries M_kj = delta_kj m_k (eq:massmatrix), with the index symbols of the general-n argument
MASS_INDEX = sp.Symbol("k", integer=True, positive=True)
MASSES = sp.IndexedBase("m", positive=True)


def mass_entry(sign: int = 1) -> sp.Lambda:
    """M_kj = delta_kj m_k as a Lambda of (k, j) (``sign=-1``: the control with negative masses)."""
    k, j = sp.symbols("k j", integer=True, positive=True)
    return sp.Lambda((k, j), sign * sp.KroneckerDelta(k, j) * MASSES[k])


def general_n_mass_form(entry: sp.Lambda | None = None) -> str | None:
    """The argument for every n that <M x, x> > 0 for x != 0, M_kj = ``entry``(k, j) (default delta_kj m_k, m_k > 0),
    or None when it does not go through: the Kronecker-delta sum over j gives <M x, x> = sum_k c_k x_k^2 for a
    generic index k (:func:`matrix_n.quadratic_form_summand`), with c_k > 0 by the assumptions on the symbols
    (:func:`matrix_n.positive_square_coefficient`).

    Paper: eq:massmatrix.
    """
    entry = mass_entry() if entry is None else entry
    x = sp.IndexedBase("x", real=True)
    summand = quadratic_form_summand(entry, x, MASS_INDEX)
    if summand is None:
        return None
    c = positive_square_coefficient(summand, x[MASS_INDEX])
    if c is None:
        return None
    record_nonnegative(c, strict=True, note="the coefficient of x_k^2 in <M x, x> = sum_k c_k x_k^2")
    return (f"<M x, x> = sum_k {tex(summand)} (Kronecker-delta sum, generic index k), each term {tex(c)} x_k^2 with "
            f"{tex(c)} > 0, so the form is > 0 unless every x_k = 0")


def check_massmatrix(cfg: RunConfig) -> Verdict:
    """eq:massmatrix: M = diag(m_i) with m_i > 0 is symmetric positive definite.

    For every n by :func:`general_n_mass_form`; the exact loop over the n-range and the control with negative
    masses stay as a cross-check (a disagreement is undetermined, naming the n).

    Paper: eq:massmatrix.
    """
    failing = [n for n in n_range(cfg) if not mass_matrix_positive(n)]
    refuted = not any(mass_matrix_positive(n, sign=-1) for n in (2, 3))
    general = general_n_mass_form()
    control = general_n_mass_form(mass_entry(-1))
    m = sp.Symbol("m_i", positive=True)
    printed = (latex_eq(sp.Symbol(r"\mathbb{M}"), sp.Function("diag")(sp.Symbol("m_1"), sp.Symbol(r"\dots"),
                                                                       sp.Symbol("m_n")))
               + r",\ " + sp.latex(sp.StrictGreaterThan(m, 0, evaluate=False)))
    finite = ("<M x, x> = sum m_i x_i^2 is a positive definite form exactly when all m_i > 0 (the same test rejects "
              "negative masses)")
    if general is not None and control is None and not failing and refuted:
        return Verdict(Status.HOLDS, f"symbolic n: Kronecker-delta sum with a generic index k and m_k > 0; exact for "
                       f"{n_scope(cfg)} as a cross-check", f"{general}; {finite} for {n_scope(cfg)}", printed=printed,
                       strength=Strength.PROOF)
    if general is not None and (failing or not refuted or control is not None):
        why = (f"the exact test fails at n = {failing}" if failing else
               "the argument also accepts negative masses" if control is not None else
               "the exact test accepts negative masses")
        return Verdict(Status.UNDETERMINED, n_scope(cfg), f"could not decide: the general-n argument and the exact "
                       f"test disagree ({why}): one of them is wrong", printed=printed, strength=Strength.FINITE,
                       details={"disagree_at_n": failing})
    status = Status.HOLDS if not failing and refuted else Status.FAILS
    return Verdict(status, f"{n_scope(cfg)} (no general-n argument: the Kronecker-delta sum did not close)",
                   finite, printed=printed, strength=Strength.FINITE)


def monotone_sum_residual(n: int) -> sp.Expr:
    """<F(v) - F(w), v - w> - sum_i (F_i(v_i) - F_i(w_i))(v_i - w_i) for generic F_i (zero: (A4) is componentwise)."""
    v = sp.symbols(f"v1:{n + 1}", real=True)
    w = sp.symbols(f"w1:{n + 1}", real=True)
    F = [sp.Function(f"F{i + 1}") for i in range(n)]
    vec = sp.Matrix([F[i](T, v[i]) - F[i](T, w[i]) for i in range(n)])
    dif = sp.Matrix([v[i] - w[i] for i in range(n)])
    return sp.expand((vec.T * dif)[0, 0] - sum((F[i](T, v[i]) - F[i](T, w[i])) * (v[i] - w[i]) for i in range(n)))


def monotone_sum_sides(component: sp.Lambda | None = None) -> tuple[sp.Expr, sp.Expr]:
    """The generic term of <F(t, v) - F(t, w), v - w> - sum_k (F_k(t, v_k) - F_k(t, w_k))(v_k - w_k), for a
    symbolic n: both sides are sums over k = 1..n, the inner product's k-th term is the product of the k-th
    components, and the k-th component of F(t, v) is ``component(k, v_k)`` (default F_k(t, v_k): friction
    acts block by block, eqcrawl), as the two sides (the inner product's term, the split's term); equal for
    a generic k proves the identity for every n.

    Paper: hyp:A4, eqcrawl.
    """
    k = sp.Symbol("k", integer=True, positive=True)
    v, w = sp.IndexedBase("v", real=True), sp.IndexedBase("w", real=True)
    F = sp.Function("F")
    comp = component if component is not None else sp.Lambda((k, sp.Symbol("u")), F(k, T, sp.Symbol("u")))
    inner_term = (comp(k, v[k]) - comp(k, w[k])) * (v[k] - w[k])
    split_term = (F(k, T, v[k]) - F(k, T, w[k])) * (v[k] - w[k])
    return inner_term, split_term


def monotone_sum_summand(component: sp.Lambda | None = None) -> sp.Expr:
    """The difference of :func:`monotone_sum_sides` (0 for a generic k: the split holds for every n)."""
    inner_term, split_term = monotone_sum_sides(component)
    return inner_term - split_term


def check_A4_consequences(cfg: RunConfig) -> Verdict:
    """hyp:A4: (A4) is the strong monotonicity of each F_i, and with (A3) it makes friction oppose motion.

    Checks the identity <F(v)-F(w), v-w> = sum_i (F_i(v_i)-F_i(w_i))(v_i-w_i) for generic F_i, for every n
    by its generic term (:func:`monotone_sum_summand`; the explicit n = 2..min(n_max, 8) expansion is the
    cross-check), so (A4) restricted to v, w differing in one coordinate is each F_i's strong monotonicity,
    and the sum of those gives (A4); and the chain (A3)+(A4) => F_i(t,v) v >= mu v^2 >= 0, i.e. (A4*).

    Paper: hyp:A4, hyp:A3, hyp:Dfric.
    """
    tested = list(range(2, min(cfg.n_max, 8) + 1))
    failing = [n for n in tested if not is_zero(monotone_sum_residual(n))]
    general = is_zero(monotone_sum_summand())
    if general:
        record_equal(*monotone_sum_sides(), note="the generic term k of <F(v) - F(w), v - w> and of the "
                     "componentwise sum (F_k(t, .) the k-th block's law)")
    # the chain (A3)+(A4) => (A4*): F(v) v = (F(v) - F(0)) (v - 0) >= mu v^2 by (A4) with w = 0
    v, mu = sp.Symbol("v", real=True), sp.Symbol("mu", positive=True)
    F = sp.Function("F")
    chain = sp.expand((F(T, v) - F(T, 0)) * (v - 0)).subs(F(T, 0), 0)
    ok_chain = is_zero(chain - F(T, v) * v)
    if ok_chain:
        record_equal(chain, F(T, v) * v, note="(F(t, v) - F(t, 0)) (v - 0) with F(t, 0) = 0 (hyp:A3)")
    printed = sp.latex(sp.GreaterThan(F(T, v) * v, mu * v**2))
    said = ("(A4) splits into the strong monotonicity of each F_i (sum identity, verified), and with "
            "F_i(t, 0) = 0 (A3) it gives F_i(t, v) v >= mu v^2, so friction opposes motion and (A4*) follows")
    if general and not failing and ok_chain:
        return Verdict(Status.HOLDS, f"symbolic n: the generic term k of the two sums over k = 1..n; exact for "
                       f"n = {tested[0]}..{tested[-1]} as a cross-check", said, printed=printed, strength=Strength.PROOF)
    if general and failing:
        return Verdict(Status.UNDETERMINED, f"n = {tested[0]}..{tested[-1]}", f"could not decide: the generic term "
                       f"is 0 but the explicit sum is not at n = {failing}: one of them is wrong", printed=printed,
                       strength=Strength.FINITE, details={"disagree_at_n": failing})
    status = Status.HOLDS if not failing and ok_chain else Status.FAILS
    return Verdict(status, f"generic friction functions F_i(t, v_i), n = {tested[0]}..{tested[-1]} (no general-n "
                   "argument: the generic term did not reduce to 0)", said, printed=printed, strength=Strength.FINITE)


def check_Dfric_weaker(cfg: RunConfig) -> Verdict:
    """hyp:Dfric: (A4*) is more general than (A4): implied by (A3)+(A4), not conversely.

    The converse fails for the law of ex:resonance, F = atan(v)(5 - atan v)/4: F v >= 0 everywhere,
    but F' -> 0 as |v| -> infinity, so no mu > 0 works.

    Paper: hyp:Dfric, th:glob_existence, ex:resonance.
    """
    v = sp.Symbol("v", real=True)
    F = sp.atan(v) * (5 - sp.atan(v)) / 4
    # F v >= 0: atan(v) v >= 0 and 5 - atan v > 5 - pi/2 > 0 (|atan| < pi/2): the constant signed exactly
    factor_ok = constant_sign(5 - sp.pi / 2) == 1
    dF = sp.diff(F, v)
    # dF/dv = (5 - 2 atan v) / (4 (1 + v^2)): its numerator lies in (5 - pi, 5 + pi), so dF/dv -> 0
    closed = (5 - 2 * sp.atan(v)) / (4 * (1 + v**2))
    closed_ok = is_zero(dF - closed)
    limit = sp.limit(dF, v, sp.oo)
    status = Status.HOLDS if factor_ok and closed_ok and limit == 0 else Status.FAILS
    strength = Strength.PROOF if status is Status.HOLDS else Strength.FINITE
    return Verdict(status, "the friction law of ex:resonance (symbolic, exact: one law, no n)",
                   f"(A3)+(A4) imply (A4*) (see hyp:A4); the converse fails: F = atan(v)(5 - atan v)/4 has "
                   f"F v = atan(v) v (5 - atan v)/4 >= 0 since 5 - atan v > 5 - pi/2 > 0, while dF/dv -> {limit} "
                   "as v -> oo, so (A4*) holds and (A4) does not",
                   printed=sp.latex(sp.GreaterThan(sp.Symbol(r"\langle F(t,v), v\rangle"), 0)), strength=strength)
