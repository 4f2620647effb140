"""Tests of proofs_check.checks.symbolic.general_n: deciding a judged formula for every n.

Two-sided: true rewritings of a reference are proved (strength ``proof``); mutants that agree with
the truth for n <= 12 or n <= 50 only are refused, with the exact counterexample n = 13 or 51; forms
the procedure cannot settle are undetermined, never ``holds``.
"""

from __future__ import annotations

import ast
import pathlib
from collections.abc import Callable

import mpmath
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from proofs_check.checks.judge import Decision
from proofs_check.checks.symbolic import general_n as gn
from proofs_check.checks.symbolic.general_n import (
    cauchy_bound,
    cross_check,
    decide_against_reference,
    identically_zero_in_n,
    nonzero_beyond,
    nonzero_point,
)
from proofs_check.checks.symbolic.inequalities import zero_or_term
from proofs_check.checks.symbolic.s7_stiff import eig_formula_holds
from proofs_check.checks.symbolic.s7_stiff_barycentre import one_card_bis_residual
from proofs_check.paper.statement import SYMBOLS
from proofs_check.results import Strength

N, J = SYMBOLS["n"], SYMBOLS["j"]
SUM_F, M_BAR = SYMBOLS["sum_f"], SYMBOLS["m"]
MU_HAT, M_TOT = SYMBOLS["mu_hat"], SYMBOLS["M"]
PI = sp.pi


def prod(lo: int, hi: int) -> sp.Expr:
    """(n - lo)(n - lo - 1)...(n - hi): 0 for n = lo..hi, nonzero past hi."""
    return sp.Mul(*[N - k for k in range(lo, hi + 1)])


# ---------------------------------------------------------------------- the checks' exact tests (test-only)
#: mpmath digits of the eigenvalue test past the exact range: the spectrum lies in (0, 4) with gaps
#: > 1e-3 for n <= 60, so a residual below 1e-20 of the characteristic polynomial is a root
EIG_DIGITS = 40


def charpoly_ppt(lam: mpmath.mpf, size: int) -> mpmath.mpf:
    """det(P P^T - lam I) of the size x size tridiagonal (2, -1), by the three-term recurrence."""
    p_prev, p = mpmath.mpf(1), 2 - lam
    for _ in range(size - 1):
        p_prev, p = p, (2 - lam) * p - p_prev
    return p


def eig_exact_at(formula: sp.Expr) -> Callable[[int], bool | None]:
    """Is {formula(j, k) : j = 1..k-1} the spectrum of P P^T (size k-1)?  Exact (stiff.eig_formula_holds) up
    to k = 12; beyond, each value a root of the characteristic polynomial to EIG_DIGITS digits, all distinct."""
    def at(k: int) -> bool | None:
        if k <= 12:
            return eig_formula_holds(lambda jj, nn: formula.subs({J: jj, N: nn}), k)
        with mpmath.workdps(EIG_DIGITS):
            vals = [mpmath.mpf(str(sp.N(formula.subs({J: i, N: k}), EIG_DIGITS))) for i in range(1, k)]
            roots = all(abs(charpoly_ppt(v, k - 1)) < mpmath.mpf(10) ** -20 for v in vals)
            vals.sort()
            distinct = all(b - a > mpmath.mpf(10) ** -10 for a, b in zip(vals, vals[1:]))
            return roots and distinct
    return at


def card_exact_at(rhs: sp.Expr) -> Callable[[int], bool | None]:
    """Is u' = rhs exactly for this n (stiff_barycentre.one_card_bis_residual, generic f; decided as
    decide_1card_bis does, coefficient by coefficient)?"""
    return lambda k: zero_or_term(one_card_bis_residual(k, rhs))[0]


def r_bound_exact_at(bound: sp.Expr) -> Callable[[int], bool | None]:
    """Is r >= bound at this n for every mu_hat, M > 0?  r = (1/M) sum (mu_hat + d_i) attains its
    infimum n mu_hat / M at d = 0, so the bound holds iff n mu_hat / M - bound >= 0."""
    return lambda k: sp.factor(k * MU_HAT / M_TOT - bound.subs(N, k)).is_nonnegative


def never_called(k: int) -> bool:
    raise AssertionError(f"the exact test was run at n = {k}, but the judged form is the reference")


EIG_REF = 2 - 2 * sp.cos(J * PI / N)
EIG_REVERSED = 2 - 2 * sp.cos((N - J) * PI / N)        # the same spectrum, j -> n - j
EIG_ARGUMENT = "generic row + boundary rows + distinctness, symbolic n"
CARD_REF = -SUM_F / (N * M_BAR)
CARD_ARGUMENT = "summing eqcrawl, internal forces cancel, symbolic n"
R_REF = N * MU_HAT / M_TOT
R_ARGUMENT = "mu_i = mu_hat + d_i, d_i >= 0, infimum at d = 0, symbolic n"


def decide_eig(judged: sp.Expr, *, alternatives=(EIG_REVERSED,), exact_at=None) -> Decision:
    return decide_against_reference(judged, EIG_REF, N, reference_argument=EIG_ARGUMENT,
                                    exact_at=exact_at or eig_exact_at(judged), finite_scope="n = 2..12",
                                    alternatives=alternatives)


def decide_card(judged: sp.Expr, exact_at=None) -> Decision:
    return decide_against_reference(judged, CARD_REF, N, reference_argument=CARD_ARGUMENT,
                                    exact_at=exact_at or card_exact_at(judged), finite_scope="n = 2..12")


def decide_r(judged: sp.Expr, exact_at=None) -> Decision:
    return decide_against_reference(judged, R_REF, N, reference_argument=R_ARGUMENT,
                                    exact_at=exact_at or r_bound_exact_at(judged), finite_scope="n = 2..12")


# ---------------------------------------------------------------------- nonzero_beyond
def test_cauchy_bound_exceeds_every_root() -> None:
    poly = sp.Poly((N - 3) * (N + 5) * (N ** 2 - 2), N)
    bound = cauchy_bound(poly)
    assert all(abs(complex(r)) < bound for r in sp.Poly(poly, N).nroots())


@pytest.mark.parametrize(("expr", "n0", "roots"), [
    (prod(2, 12), 13, tuple(range(2, 13))),
    (prod(2, 50), 51, tuple(range(2, 51))),
    ((N - 3) ** 3 * (N - 7) ** 2, 8, (3, 7)),                        # repeated roots
    ((N + 3) * (N - 1), 2, (-3, 1)),                                 # roots below n_min
    (N ** 2 - 2, 2, ()),                                             # irrational roots: no integer root
    (N ** 2 - N - 1, 2, ()),
    ((N - 5) * (N ** 2 - 3) * (2 * N - 7), 6, (5,)),                 # 7/2 is a root, not an integer one
    ((N - 5) / (N - 9), 10, (5, 9)),                                 # a rational function: both sides count
    (prod(2, 12) * sp.Abs(sp.sin(N)), 13, tuple(range(2, 13))),      # a factor not polynomial in n
    (SUM_F * prod(2, 12), 13, tuple(range(2, 13))),                  # another symbol in the rest
    (sp.together(N * MU_HAT / M_TOT * (1 + prod(2, 12)) - N * MU_HAT / M_TOT), 13, (0,) + tuple(range(2, 13))),
    (sp.expand(SUM_F * prod(2, 12) * (J + 1)), 13, tuple(range(2, 13))),   # expanded: factoring finds them
    (sp.Float(0.5) * (N - 3), 4, (3,)),                              # a float: its exact binary value
], ids=lambda v: sp.sstr(v)[:40] if isinstance(v, sp.Basic) else None)
def test_nonzero_beyond_passes_every_integer_root(expr: sp.Expr, n0: int, roots: tuple[int, ...]) -> None:
    point = nonzero_point(expr, N)
    assert point is not None and point.n0 == n0 and point.roots == roots
    assert nonzero_beyond(expr, N) == n0
    assert gn.exactly_nonzero(expr.subs(N, n0))


def test_nonzero_beyond_respects_n_min() -> None:
    assert nonzero_beyond(prod(2, 12), N, n_min=20) == 20
    assert nonzero_beyond(prod(2, 12), N, n_min=5) == 13


def test_the_rest_is_tested_exactly_at_each_candidate() -> None:
    """(n - 2)(1 + (-1)^n) vanishes at every odd n: past the root 2, n = 3 is skipped, n = 4 found."""
    assert nonzero_beyond((N - 2) * (1 + (-1) ** N), N) == 4
    assert nonzero_beyond((N - 2) * sp.sin(PI * N / 3), N) == 4   # sin(pi) = 0 at n = 3


@pytest.mark.parametrize("expr", [
    sp.Integer(0),
    sp.sin(PI * J * N * (N - 1) / 2),          # 0 at every integer n, j (n(n-1)/2 is an integer)
    sp.sin(PI * N / 2) * sp.cos(PI * N / 2),   # sin(pi n)/2: 0 at every integer n
    (N - 2) ** (gn.MAX_DEGREE + 1),            # past the work bound
], ids=["zero", "sin(pi j n(n-1)/2)", "sin*cos", "degree>MAX_DEGREE"])
def test_nonzero_beyond_finds_nothing(expr: sp.Expr) -> None:
    assert nonzero_beyond(expr, N) is None


@given(roots=st.lists(st.integers(-20, 60), min_size=1, max_size=8),
       powers=st.lists(st.integers(1, 3), min_size=8, max_size=8),
       lead=st.fractions().filter(lambda q: q != 0), irreducible=st.booleans(), n_min=st.integers(2, 30))
def test_nonzero_beyond_of_a_product_is_one_past_its_largest_root(roots, powers, lead, irreducible, n_min) -> None:
    expr = sp.Rational(lead.numerator, lead.denominator) * sp.Mul(*[(N - r) ** p for r, p in zip(roots, powers)])
    if irreducible:
        expr *= N ** 2 + N + 1
    expected = max(n_min, max(roots) + 1)
    assert nonzero_beyond(expr, N, n_min=n_min) == expected
    assert expr.subs(N, expected) != 0


# ---------------------------------------------------------------------- identically_zero_in_n
@pytest.mark.parametrize(("expr", "expected"), [
    (2 - 2 * sp.cos(J * PI / N) - 4 * sp.sin(J * PI / (2 * N)) ** 2, True),
    (-SUM_F / (N * M_BAR) + (SUM_F / N) / M_BAR, True),
    (-SUM_F * (N ** 2 - 1) / (N * M_BAR * (N - 1) * (N + 1)) + SUM_F / (N * M_BAR), True),
    (sp.sin(PI * N / 2) * sp.cos(PI * N / 2), True),      # sin(pi n)/2 with n an integer
    (prod(2, 12), False),
    (prod(2, 50), False),
    (SUM_F * prod(2, 12), False),
    (sp.cos(J * PI / N) - sp.cos(J * PI / (N - 1)), False),
    (sp.sin(PI * J * N * (N - 1) / 2), None),             # true, but sympy cannot show it
], ids=lambda v: sp.sstr(v)[:40] if isinstance(v, sp.Basic) else None)
def test_identically_zero_in_n(expr: sp.Expr, expected: bool | None) -> None:
    assert identically_zero_in_n(expr, N) is expected


def test_witness_points_respect_the_symbols_assumptions() -> None:
    """(k^2 - 1) mod 8 is 0 for every odd k: a point with an even k would be a false witness."""
    odd = sp.Symbol("k", odd=True, positive=True)
    assert identically_zero_in_n(sp.Mod(odd ** 2 - 1, 8), N) is None
    anyint = sp.Symbol("k", integer=True, positive=True)
    assert identically_zero_in_n(sp.Mod(anyint ** 2 - 1, 8), N) is False


# ---------------------------------------------------------------------- decide_against_reference: stmt:eig-PPT
@pytest.mark.parametrize("judged", [
    EIG_REF,
    4 * sp.sin(J * PI / (2 * N)) ** 2,
    EIG_REF + (N - 2) * (N - 3) * sp.sin(J * PI),          # sin(j pi) = 0 for integer j: true
    2 + 2 * sp.cos(J * PI / N),                            # the reversed order, a proved alternative
], ids=["reference", "4sin^2", "+sin(j pi)", "reversed"])
def test_eig_true_forms_are_proved(judged: sp.Expr) -> None:
    d = decide_eig(judged, exact_at=never_called)
    assert d.holds is True and d.strength is Strength.PROOF
    assert d.scope.startswith("symbolic n: " + EIG_ARGUMENT)


@pytest.mark.parametrize(("judged", "n0"), [
    (EIG_REF + prod(2, 50), 51),
    (EIG_REF + J * prod(2, 12), 13),
    (EIG_REF + prod(2, 12) * sp.Abs(sp.sin(N)), 13),       # a factor not polynomial in n
    (EIG_REF + prod(2, 12) / N ** 2, 13),
    (2 - 2 * sp.cos(J * PI / (N - 1)), 2),                 # the paper's misprint
    # theta_j = j pi (1 + (n-1)...(n-12))/n: = j pi/n for n <= 12; at n = 13, 1 + 12! = 0 mod 13 (Wilson), so
    # theta_j is a multiple of pi: sin(i theta_j) = 0 is no eigenvector, yet every row of the eigenvector
    # argument vanishes for symbolic n (stiff.general_n_eigen accepts the n <= 3 version of this mutant)
    (2 - 2 * sp.cos(J * PI * (1 + prod(1, 12)) / N), 13),
    (2 - 2 * sp.cos(J * PI * (1 + prod(1, 2)) / N), 3),
], ids=["+(n-2)..(n-50)", "+j(n-2)..(n-12)", "+..Abs(sin n)", "+../n^2", "printed", "wilson13", "wilson3"])
def test_eig_small_n_mutants_are_refuted(judged: sp.Expr, n0: int) -> None:
    exact = eig_exact_at(judged)
    assert all(exact(k) for k in {2, 5, n0 // 2, n0 - 1} if 2 <= k < n0), "the mutant agrees with the truth below n0"
    d = decide_eig(judged, exact_at=exact)
    assert d.holds is False and d.strength is gn.REFUTATION_STRENGTH
    assert d.counterexample["n"] == n0
    assert exact(n0) is False


def test_eig_reversed_order_without_the_alternative_is_undetermined() -> None:
    """The forms differ as expressions but give the same spectrum: no argument for every n, no counterexample."""
    d = decide_eig(2 + 2 * sp.cos(J * PI / N), alternatives=())
    assert d.holds is None and "no general-n argument" in d.evidence


def test_eig_form_sympy_cannot_settle_is_undetermined() -> None:
    """True for every integer j, n (n(n-1)/2 is an integer), but nothing shows it: undetermined, never holds."""
    judged = EIG_REF + prod(2, 12) * sp.sin(PI * J * N * (N - 1) / 2)
    calls: list[int] = []
    d = decide_eig(judged, alternatives=(), exact_at=lambda k: calls.append(k) or True)
    assert d.holds is None and "no general-n argument" in d.evidence
    assert not calls, "the difference vanishes at every point tried: no n0 to test"
    assert decide_eig(judged).holds is None    # with the reversed order: it differs, but the exact test holds


# ---------------------------------------------------------------------- eq:1card_bis
@pytest.mark.parametrize("judged", [
    CARD_REF,
    -(SUM_F / N) / M_BAR,
    -SUM_F * (N ** 2 - 1) / (N * M_BAR * (N - 1) * (N + 1)),
], ids=["reference", "-(s/n)/m", "cancel"])
def test_card_true_forms_are_proved(judged: sp.Expr) -> None:
    d = decide_card(judged, exact_at=never_called)
    assert d.holds is True and d.strength is Strength.PROOF


@pytest.mark.parametrize(("judged", "n0"), [
    (CARD_REF + SUM_F * prod(2, 12), 13),
    (CARD_REF + M_BAR * prod(2, 12), 13),
    (CARD_REF + SUM_F ** 2 * prod(2, 12) / M_BAR, 13),
    (CARD_REF * (1 + prod(2, 12) * sp.Abs(sp.cos(N))), 13),   # a factor not polynomial in n
], ids=["+s..", "+m..", "+s^2/m..", "*Abs(cos n)"])
def test_card_small_n_mutants_are_refuted(judged: sp.Expr, n0: int) -> None:
    d = decide_card(judged)
    assert d.holds is False and d.counterexample["n"] == n0
    assert set(range(2, 13)) <= set(d.counterexample["roots"]) and max(d.counterexample["roots"]) == 12
    assert "2..12}" in d.evidence and "n = 13" in d.evidence


# ---------------------------------------------------------------------- stmt:r-bound
@pytest.mark.parametrize("judged", [
    R_REF,
    MU_HAT * (N ** 2 - 4) / (M_TOT * (N - 2)) - 2 * MU_HAT / M_TOT,
], ids=["reference", "cancel"])
def test_r_bound_true_forms_are_proved(judged: sp.Expr) -> None:
    d = decide_r(judged, exact_at=never_called)
    assert d.holds is True and d.strength is Strength.PROOF


@pytest.mark.parametrize(("judged", "n0"), [
    (R_REF * (1 + prod(2, 12)), 13),
    (R_REF + MU_HAT / M_TOT * prod(2, 50), 51),
    (R_REF * (1 + prod(2, 12) * sp.Abs(sp.sin(N))), 13),
], ids=["*(1+(n-2)..(n-12))", "+(n-2)..(n-50)", "*Abs(sin n)"])
def test_r_bound_small_n_mutants_are_refuted(judged: sp.Expr, n0: int) -> None:
    exact = r_bound_exact_at(judged)
    assert all(exact(k) for k in range(2, n0))
    d = decide_r(judged, exact_at=exact)
    assert d.holds is False and d.counterexample["n"] == n0


def test_r_bound_true_weaker_bound_is_undetermined_not_holds() -> None:
    """n mu_hat / (2M) is a true (weaker) bound, but not the reference as an expression: equality with a
    proved form is the only general-n argument here, so it is undetermined (an inequality needs a sign
    argument in n, which this module does not give)."""
    d = decide_r(N * MU_HAT / (2 * M_TOT))
    assert d.holds is None


def test_exact_test_runs_at_few_n() -> None:
    """At most one call per distinct candidate n0: the product of the differences, then each difference."""
    calls: list[int] = []
    d = decide_eig(EIG_REF + J * prod(2, 12), exact_at=lambda k: calls.append(k) or True)
    assert d.holds is None and len(calls) == len(set(calls)) <= 3


def test_exact_test_that_cannot_decide_gives_undetermined() -> None:
    d = decide_r(R_REF * (1 + prod(2, 12)), exact_at=lambda k: None)
    assert d.holds is None and "cannot decide n = [13]" in d.evidence


# ---------------------------------------------------------------------- cross_check
PROVED = Decision(True, "judged = reference", "symbolic n: x", Strength.PROOF)
REFUTED = Decision(False, "fails at 13", "n = 13 (exact test)", Strength.FINITE, {"n": 13})
OPEN = Decision(None, "no general-n argument for this form: ...", "n = 2..12", Strength.FINITE)


def test_cross_check_proof_and_finite_failure_disagree() -> None:
    d = cross_check(PROVED, [5, 7], finite_ok=True)
    assert d.holds is None and "n = [5, 7]" in d.evidence


def test_cross_check_refutation_at_a_tested_n_that_passed_disagrees() -> None:
    d = cross_check(REFUTED, [], finite_ok=True, tested=range(2, 14))
    assert d.holds is None and "n = 13" in d.evidence
    assert cross_check(REFUTED, [], finite_ok=True, tested=range(2, 13)) is REFUTED


def test_cross_check_undetermined_stays_undetermined_when_the_loop_agrees() -> None:
    d = cross_check(OPEN, [], finite_ok=True)
    assert d.holds is None and "no argument for every n" in d.evidence


def test_cross_check_finite_failure_refutes_an_open_form() -> None:
    d = cross_check(OPEN, [4], finite_ok=True)
    assert d.holds is False and d.counterexample["n"] == 4


def test_cross_check_agreeing_proof_is_kept() -> None:
    assert cross_check(PROVED, [], finite_ok=True) is PROVED
    assert cross_check(PROVED, [], finite_ok=False) is PROVED


# ---------------------------------------------------------------------- the module's imports
ALLOWED = {"proofs_check.results", "proofs_check.checks.judge", "proofs_check.checks.symbolic.algebra",
           "proofs_check.witnesses"}


def test_general_n_imports_only_sympy_mpmath_stdlib_and_four_project_modules() -> None:
    tree = ast.parse(pathlib.Path(gn.__file__).read_text(encoding="utf-8"))
    names = {a.name for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names}
    names |= {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
    project = {m for m in names if m.split(".")[0] == "proofs_check"}
    third = {m.split(".")[0] for m in names} - {"proofs_check", "__future__"}
    assert project <= ALLOWED
    assert third <= {"sympy", "mpmath", "functools", "random", "collections", "dataclasses", "typing"}


@pytest.mark.parametrize(("gap", "strict", "expected"), [
    ("mu_hat/M - (n - 2)*(n - 3)*(n - 4)*(n - 5)*(n - 6)*(n - 7)*(n - 8)*(n - 9)*(n - 10)*(n - 11)*(n - 12)**2", False, 13),
    ("mu_hat/M*(n - 7)", False, 2),                 # negative from the start
    ("mu_hat/M*(n - 2)**2", False, None),           # never negative
    ("mu_hat/M*(n - 2)**2", True, 2),               # zero at n = 2: refused where the claim is strict
    ("mu_hat*n/M", True, None),                     # positive for every n
])
def test_negative_beyond_finds_where_a_bound_first_fails(gap: str, strict: bool, expected: int | None) -> None:
    from proofs_check.checks.symbolic.general_n import negative_beyond

    expr = sp.sympify(gap, locals={k: SYMBOLS[k] for k in ("n", "mu_hat", "M")})
    assert negative_beyond(expr, SYMBOLS["n"], strict=strict) == expected
