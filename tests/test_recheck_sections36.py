"""Witnesses of the exact checks of Sections 3-6, the barycentre, ex:resonance and the (A6) threshold:
each check below records the exact steps its verdict rests on and the independent re-checker confirms them
all (``rechecked`` True); the kinds added for them (``integer-identity``, ``limit``) reject tampered data and
witnesses of false steps."""

from __future__ import annotations

import functools

import pytest

from proofs_check.claims import all_claims, run_claims
from proofs_check.config import RunConfig
from proofs_check.recheck import NOT_RECHECKED, RECHECKED, REJECTED, recheck_witness
from proofs_check.results import Method


@functools.cache
def _checks(claim_id: str) -> dict:
    """The exact (symbolic) checks of a claim by name (a numeric check may share a name)."""
    (result,) = run_claims([c for c in all_claims() if c.id == claim_id], RunConfig(), resolve=False)
    return {k.name: k for k in result.checks if k.method is Method.SYMBOLIC}


@pytest.mark.parametrize(("claim_id", "check"), [
    ("stmt:res-th", "check_res_th"),
    ("stmt:res-alpha", "check_res_alpha"),
])
def test_the_check_is_rechecked(claim_id: str, check: str) -> None:
    k = _checks(claim_id)[check]
    assert k.rechecked is True, (k.recheck, k.witnesses)
    assert all(recheck_witness(w).status == RECHECKED for w in k.witnesses)


def test_res_th_records_the_values_at_integer_h_and_the_limits() -> None:
    kinds = [w["kind"] for w in _checks("stmt:res-th")["check_res_th"].witnesses]
    assert kinds.count("integer-identity") == 4 and kinds.count("limit") == 4, kinds


def integer_identity(expr: str, integer: tuple[str, ...] = ("h",)) -> dict:
    return {"kind": "integer-identity", "expr": expr, "equals": "0", "integer": list(integer), "positive": []}


@pytest.mark.parametrize(("true", "tampered"), [
    ("sin(pi/2 + 2*pi*h) - 1", "sin(pi/2 + pi*h) - 1"),          # a coefficient: false for odd h
    ("sin(3*pi/2 + 2*pi*h) + 1", "sin(3*pi/2 + 2*pi*h) - 1"),    # the value
    ("cos(3*pi/2 + 2*pi*h)", "cos(3*pi/2 + 2*pi*h**2*x)"),       # an exponent, and a name not integer
    ("cos(pi*h)**2 - 1", "cos(pi*h/2)**2 - 1"),                    # the angle moved to pi h/2
])
def test_integer_identities_and_their_tampering(true: str, tampered: str) -> None:
    assert recheck_witness(integer_identity(true)).status == RECHECKED
    assert recheck_witness(integer_identity(tampered)).status == REJECTED


def test_an_integer_identity_needs_its_names_integer() -> None:
    # sin(2 pi h + pi/2) = 1 only for integer h: the same text with h not declared integer is refuted
    assert recheck_witness(integer_identity("sin(pi/2 + 2*pi*h) - 1", integer=())).status == REJECTED


def limit(expr: str, value: str = "oo", positive: tuple[str, ...] = ("k", "gamma")) -> dict:
    return {"kind": "limit", "expr": expr, "variable": "h", "value": value, "positive": list(positive)}


def test_limits_and_their_tampering() -> None:
    t_h = "pi*sqrt(2)*(1/2 + 2*h)/(2*sqrt(k))"
    assert recheck_witness(limit(t_h)).status == RECHECKED
    assert recheck_witness(limit(f"-C2 - gamma*({t_h})", "-oo")).status == RECHECKED
    assert recheck_witness(limit(t_h, "-oo")).status == REJECTED                      # the value
    assert recheck_witness(limit(t_h.replace("+ 2*h", "- 2*h"))).status == REJECTED   # a coefficient's sign
    assert recheck_witness(limit(t_h.replace("2*h", "2*h**0"))).status == REJECTED    # an exponent: constant
    assert recheck_witness(limit(f"({t_h})/(h**2 + 1)")).status == REJECTED          # tends to 0
    # what the sign pattern cannot show is left open, never counted
    assert recheck_witness(limit(t_h, positive=())).status == NOT_RECHECKED          # k's sign unknown
    assert recheck_witness(limit("h*(k - gamma)")).status == NOT_RECHECKED
    assert recheck_witness(limit("h + cos(h)")).status == NOT_RECHECKED


def test_r_bound_is_rechecked_with_its_nonnegative_d_i() -> None:
    k = _checks("stmt:r-bound")["check_r_bound"]
    assert k.rechecked is True, k.recheck
    assert any(w.get("nonnegative") for w in k.witnesses)


def test_nonnegative_names_only_in_a_numerator_and_not_strict() -> None:
    w = {"kind": "nonnegative", "expr": "(d1 + d2)/(m1 + m2)", "strict": False, "positive": ["m1", "m2"],
         "nonnegative": ["d1", "d2"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "nonnegative": []}).status != RECHECKED           # d_i of unknown sign
    assert recheck_witness({**w, "strict": True}).status != RECHECKED              # 0 at d = 0
    assert recheck_witness({**w, "expr": "(m1 + m2)/(d1 + d2)"}).status != RECHECKED  # may divide by 0
    assert recheck_witness({**w, "expr": "(d1 - d2)/(m1 + m2)"}).status == REJECTED   # a coefficient's sign


@pytest.mark.parametrize(("claim_id", "check"), [
    ("eq:integral_est", "check_integral_est"),
    ("eq:initialvalue", "check_initialvalue"),
    ("hyp:stiffbody", "check_weakest_stiff"),
])
def test_more_checks_are_rechecked(claim_id: str, check: str) -> None:
    k = _checks(claim_id)[check]
    assert k.rechecked is True, (k.recheck, k.witnesses)


def test_a_keyword_name_is_renamed_for_the_rechecker() -> None:
    import sympy as sp

    from proofs_check import witnesses
    from proofs_check.checks.symbolic.witness_export import record_nonnegative

    lam, k = sp.Symbol("lambda", positive=True), sp.Symbol("k", positive=True)
    with witnesses.recording() as log:
        record_nonnegative(lam / (2 * k), strict=True)
    (w,) = [w.as_json() for w in log.witnesses]
    assert "lambda" not in w["expr"] and recheck_witness(w).status == RECHECKED, w
    assert recheck_witness({**w, "expr": w["expr"].replace("/", "/-")}).status == REJECTED


def test_liouville_is_rechecked_with_the_ex_linear_integral() -> None:
    k = _checks("eq:linear_homogeneous")["check_liouville"]
    assert k.rechecked is True, k.recheck
    assert any(w["kind"] == "integral" for w in k.witnesses)


@pytest.mark.parametrize(("claim_id", "check"), [
    ("prop:incomp", "check_incomp"),
    ("stmt:ex-linear-half-period", "check_ex_linear_half_period"),
    ("eq:baric_decomp", "check_baric_decomp"),
    ("eq:1card_bis", "check_1card_bis"),
    ("eq:baric_dissip", "check_baric_dissip"),
    ("eq:baric_bound", "check_baric_bound"),
    ("stmt:stiff-beta", "check_stiff_beta"),
])
def test_section6_and_barycentre_checks_are_rechecked(claim_id: str, check: str) -> None:
    k = _checks(claim_id)[check]
    assert k.rechecked is True, (k.recheck, k.witnesses)


def test_the_half_period_shift_is_witnessed_unevaluated_and_the_unshifted_swap_refuted() -> None:
    ws = _checks("stmt:ex-linear-half-period")["check_ex_linear_half_period"].witnesses
    shifted = [w for w in ws if w["kind"] == "integer-identity"]
    assert shifted and all("t + 1/2" in w["expr"] for w in shifted)
    assert any(w["kind"] == "counterexample" for w in ws)       # no shift: not a symmetry
    w = shifted[0]
    assert recheck_witness({**w, "expr": w["expr"].replace("t + 1/2", "t + 1/3")}).status == REJECTED


def test_a_strict_sign_with_names_that_may_be_0_needs_a_term_free_of_them() -> None:
    w = {"kind": "nonnegative", "expr": "(p*mu + mu*qbar)/m", "strict": True, "positive": ["m", "mu", "qbar"],
         "nonnegative": ["p"]}
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "expr": "p*mu/m"}).status != RECHECKED           # 0 at p = 0
    assert recheck_witness({**w, "expr": "(p*mu - 2*mu*qbar)/m - qbar"}).status != RECHECKED
    assert recheck_witness({**w, "expr": "-(p*mu + mu*qbar)/m"}).status == REJECTED


def test_stiff_beta_refutes_the_printed_times_at_a_point() -> None:
    ws = _checks("stmt:stiff-beta")["check_stiff_beta"].witnesses
    (cex, *_) = [w for w in ws if w["kind"] == "counterexample"]
    assert recheck_witness({**cex, "point": {**cex["point"], "p": "4"}}).status == REJECTED   # the point moved


def test_1card_bis_witnesses_its_symbolic_size_derivation_with_p_1_0_only() -> None:
    ws = _checks("eq:1card_bis")["check_1card_bis"].witnesses
    (w,) = [w for w in ws if w["kind"] == "matrix-identity"]
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "annihilates": []}).status == REJECTED             # without P 1 = 0
    assert recheck_witness({**w, "expr": w["expr"] + " + (T(_m0))*(F)"}).status == REJECTED  # a term added
