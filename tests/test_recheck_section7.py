"""Section 7's exact checks leave witnesses the independent re-checker confirms, tampered ones are
rejected, and a printed formula refuted by an exact counterexample is refuted with strength proof."""

from __future__ import annotations

import functools

import pytest
import sympy as sp

from proofs_check import witnesses
from proofs_check.checks.symbolic.s7_stiff import (
    check_B_symmetry,
    check_delta_cond,
    check_dotV,
    check_eig_PPT,
    check_vsteep,
    general_n_eigen,
    quadratic_form_counterexample,
)
from proofs_check.checks.symbolic.s7_stiff.lyapunov import check_Vcoerc, refute_Vcoerc
from proofs_check.checks.symbolic.s7_stiff.witness import pi_times_integer
from proofs_check.claims.registry import Check
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.recheck import NOT_RECHECKED, RECHECKED, REJECTED, recheck_witness
from proofs_check.results import CheckResult, Method, Status, Strength

CFG = RunConfig()

CHECKS = {"check_eig_PPT": (check_eig_PPT, "stmt:eig-PPT"), "check_B_symmetry": (check_B_symmetry, None),
          "check_delta_cond": (check_delta_cond, "eq:delta_cond"), "check_Vcoerc": (check_Vcoerc, None),
          "check_dotV": (check_dotV, "eq:dotV"), "check_vsteep": (check_vsteep, None)}


@functools.cache
def run(name: str) -> CheckResult:
    fn, claim = CHECKS[name]
    return Check(name, Method.SYMBOLIC, fn).run(CFG, judged=Judged(statement(claim)) if claim else None)


def kinds(result: CheckResult) -> set[str]:
    return {w["kind"] for w in result.witnesses}


def first(result: CheckResult, kind: str, **where: object) -> dict:
    return next(w for w in result.witnesses if w["kind"] == kind and all(k in w for k in where))


@pytest.mark.parametrize(("name", "expected"), [
    ("check_eig_PPT", {"identity", "sine-zero", "nonnegative", "counterexample"}),
    ("check_B_symmetry", {"matrix-identity", "counterexample", "sign"}),
    ("check_delta_cond", {"matrix-identity", "identity", "nonnegative"}),
    ("check_Vcoerc", {"matrix-identity", "counterexample", "sign", "identity"}),
    ("check_dotV", {"identity", "counterexample"}),
    ("check_vsteep", {"counterexample", "nonnegative", "identity"}),
])
def test_each_section7_check_is_rechecked(name: str, expected: set[str]) -> None:
    result = run(name)
    assert result.rechecked is True, (name, result.recheck)
    assert expected <= kinds(result), kinds(result)
    assert not any(k.endswith("-unexported") for k in kinds(result))


def test_the_eigenvector_argument_records_its_boundary_row() -> None:
    # the paper's theta = j pi/(n-1): sin(n theta) is not sin of pi times an integer, and nothing is recorded
    j, n = sp.Symbol("j", integer=True, positive=True), sp.Symbol("n", integer=True, positive=True)
    with witnesses.recording() as log:
        bad, last = general_n_eigen(lambda jj, nn: jj * sp.pi / (nn - 1))
    assert not bad and "sin" in last
    assert [w.kind for w in log.witnesses].count("sine-zero") == 0
    with witnesses.recording() as log:
        ok, _ = general_n_eigen(lambda jj, nn: jj * sp.pi / nn)
    assert ok and [w.kind for w in log.witnesses].count("sine-zero") == 1
    assert pi_times_integer(n * j * sp.pi / n, (j, n)) and not pi_times_integer(j * sp.pi / 2, (j, n))
    assert not pi_times_integer(sp.pi * n * j / (n - 1), (j, n))


def sine(angle: str, integer: list[str]) -> dict:
    return {"kind": "sine-zero", "angle": angle, "integer": integer}


@pytest.mark.parametrize(("angle", "integer", "status"), [
    ("pi*j", ["j", "n"], RECHECKED),
    ("n*(pi*j/n)", ["j", "n"], RECHECKED),
    ("pi*(1 + 3*j*n**2)", ["j", "n"], RECHECKED),
    ("pi*j/2", ["j", "n"], REJECTED),                 # a coefficient
    ("pi*j**2/n", ["j", "n"], REJECTED),              # an exponent
    ("n*pi*j/(n - 1)", ["j", "n"], REJECTED),         # the misprinted angle
    ("pi*j", [], REJECTED),                           # j not declared an integer
    ("pi*sqrt(j)", ["j"], REJECTED),                  # sin(pi sqrt(6)) != 0
    ("pi*j*(j + 1)/2", ["j"], NOT_RECHECKED),         # true (j(j+1) is even), but not by the pattern
    ("pi*sqrt(j)", ["j", "sqrt(j)"], REJECTED),       # a call declared an integer is no integer name
])
def test_sine_zero_witnesses(angle: str, integer: list[str], status: str) -> None:
    out = recheck_witness(sine(angle, integer))
    assert out.status == status, out


def test_a_small_n_mutant_angle_is_refused_by_both_engines() -> None:
    # j pi (1 + (n-2)(n-3)/7) is an integer multiple of pi for n = 2, 3 only (and where 7 | (n-2)(n-3))
    j, n = sp.Symbol("j", integer=True, positive=True), sp.Symbol("n", integer=True, positive=True)
    assert not pi_times_integer(j * sp.pi * (1 + (n - 2) * (n - 3) / 7), (j, n))
    assert recheck_witness(sine("pi*j*(1 + (n - 2)*(n - 3)/7)", ["j", "n"])).status == REJECTED


def test_a_tampered_eigenvalue_witness_is_rejected() -> None:
    result = run("check_eig_PPT")
    w = first(result, "sine-zero")
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "angle": w["angle"] + "/2"}).status == REJECTED
    row = next(x for x in result.witnesses if x["kind"] == "identity" and "sin(t*(-2 + n))" in x["expr"])
    assert recheck_witness(row).status == RECHECKED
    assert recheck_witness({**row, "expr": row["expr"].replace("(-2 + n)", "(-3 + n)")}).status == REJECTED
    assert recheck_witness({**row, "expr": row["expr"].replace("-sin(t*n)", "sin(t*n)")}).status == REJECTED
    cex = first(result, "counterexample")
    x, v = next(iter(cex["point"].items()))
    assert recheck_witness({**cex, "point": {x: v + " + 1/1000"}}).status == REJECTED


def test_the_commuting_fact_is_stated_and_a_false_one_rejected() -> None:
    result = run("check_B_symmetry")
    w = first(result, "matrix-identity", commutes=True)
    assert w["commutes"] == [["A_sh", "(P)*(T(P))"]]
    assert recheck_witness(w).status == RECHECKED
    for facts in ([], [["A_sh", "P"]], [["A_sh", "T(P)*P"]], [["P", "(P)*(T(P))"]]):
        out = recheck_witness({**w, "commutes": facts})
        assert out.status == REJECTED, (facts, out)
    assert recheck_witness({**w, "commutes": [["A_sh", "P + T(P)"]]}).status == REJECTED  # not one word


def test_a_moved_counterexample_is_rejected() -> None:
    for name in ("check_B_symmetry", "check_vsteep"):
        cex = first(run(name), "counterexample")
        assert recheck_witness(cex).status == RECHECKED
        moved = {**cex, "point": {k: str(sp.Rational(v) + 1) for k, v in cex["point"].items()}}
        assert recheck_witness(moved).status == REJECTED, name


def test_vsteep_counterexample_is_the_difference_of_psi() -> None:
    cex = first(run("check_vsteep"), "counterexample")
    assert cex["point"] == {"x1": "0", "x2": "1", "y1": "1", "y2": "2"}
    assert abs(float(cex["value"]) - float(-sp.sin(1) + sp.sin(2) / 2)) < 1e-12


def test_a_tampered_schur_block_is_rejected() -> None:
    w = first(run("check_delta_cond"), "matrix-identity")
    assert recheck_witness(w).status == RECHECKED
    assert recheck_witness({**w, "expr": w["expr"].replace("(-delta/k)", "(-delta/(2*k))", 1)}).status == REJECTED


@pytest.mark.parametrize(("expr", "strict", "status"), [
    ("2*k*mu/(C + 2*m)", True, RECHECKED),
    ("C*k/(2*m)", False, RECHECKED),
    ("C*k/(2*m)", True, NOT_RECHECKED),       # C = 0 gives 0: not strictly positive by the pattern
    ("2*k*mu/C", False, NOT_RECHECKED),        # the denominator may vanish
    ("(C - 2*m)/m", False, REJECTED),          # a sign changed
    ("Abs(k - m)*m", False, NOT_RECHECKED),    # a call listed as >= 0 is not a name: undecided
])
def test_nonnegative_names(expr: str, strict: bool, status: str) -> None:
    w = {"kind": "nonnegative", "expr": expr, "strict": strict, "positive": ["k", "m", "mu"],
         "nonnegative": ["C", "Abs(k - m)"]}
    assert recheck_witness(w).status == status


# ---------------------------------------------------------------------- strengths of refutations
def test_Vcoerc_refuted_with_strength_proof_and_not_for_k_I() -> None:
    v = run("check_Vcoerc")
    assert v.status is Status.FAILS and v.strength is Strength.PROOF
    assert "refuted by an exact counterexample (n = 3)" in v.scope
    # the repaired setting: A_sh = 7 I commutes with P P^T, so V(t z, 0) -> +infinity: not fails, finite
    _, z, q, lam_min = quadratic_form_counterexample()
    gap = check_B_symmetry(CFG)
    repaired = refute_Vcoerc(gap, 7 * sp.eye(2), z, q, lam_min)
    assert repaired.status is not Status.FAILS and repaired.strength is Strength.FINITE
    # a non-SPD A_sh (an eigenvalue < 0) is not allowed by hyp:stiffbody: no refutation either
    indefinite = refute_Vcoerc(gap, sp.Matrix([[1, 3], [3, 1]]), z, q, lam_min)
    assert indefinite.status is not Status.FAILS


def test_vsteep_gap_with_strength_proof() -> None:
    v = run("check_vsteep")
    assert v.status is Status.GAP and v.strength is Strength.PROOF
    assert "refuted by an exact counterexample (n = 2)" in v.scope
