"""The general arguments behind four ``proof`` strengths compute with the formula they speak of, so each
refuses a mutant: eq:baric_decomp's Q P = I - 1 m^T/M for symbolic n (Q's one entry formula, case by
case), eq:delta_cond's Schur identity for a symbolic size q (block matrices), stmt:lambda-min-B's
reduction of a general SPD A_sh to A_sh = k I (the similarity S G S, symbolic size), and
eq:reconstruction's judged phase."""

from __future__ import annotations

import pytest
import sympy as sp

from proofs_check.checks.symbolic.s6_viscous.barycentre import (
    MTOT,
    Q_entry,
    Q_matrix,
    baric_decomp_holds,
    check_baric_decomp,
    general_n_Q,
)
from proofs_check.checks.symbolic.s7_stiff.lyapunov import check_delta_cond, schur_identity_general
from proofs_check.checks.symbolic.s7_stiff.spectra import check_lambda_min_B, reduction_to_kI
from proofs_check.config import RunConfig
from proofs_check.paper import statement
from proofs_check.paper.statement import Judged
from proofs_check.results import Status, Strength

CFG = RunConfig()


def judged(claim: str, texts: dict[str, str] | None = None) -> Judged:
    j = Judged(statement(claim))
    return j.with_texts("test", texts) if texts else j


def late_Q(i, h, tail, M):
    """Q's entry plus (h-1)(h-2)...(h-11)/M: the same Q for n <= 12 (h <= 11), another one after."""
    return Q_entry(i, h, tail, M) + sp.Mul(*[(h - k) for k in range(1, 12)]) / M


def test_Q_for_every_n_is_an_argument_about_its_entry() -> None:
    assert general_n_Q() == (True, "")
    shown, failed = general_n_Q(late_Q)
    assert not shown and "2 <= j <= n-1" in failed
    # the mutant is one the finite loop cannot see: it agrees with Q at n = 12 and differs at n = 13
    assert baric_decomp_holds(12, lambda m, M=MTOT: Q_matrix(m, M, late_Q))
    assert not baric_decomp_holds(13, lambda m, M=MTOT: Q_matrix(m, M, late_Q))
    wrong_tail = lambda i, h, tail, M: sp.Piecewise((1, sp.Lt(h, i)), (0, True)) - tail(h - 1) / M
    assert not general_n_Q(wrong_tail)[0]


def test_baric_decomp_is_proved_and_a_mutant_summand_refused() -> None:
    printed = check_baric_decomp(CFG, judged("eq:baric_decomp"))
    assert printed.status is Status.HOLDS and printed.strength is Strength.PROOF, printed.evidence
    assert "Q P = I - 1 m^T/M from Q's entry" in printed.scope
    for text in ("m_j*(x_i - x_j)/M*(1 + exp(-60))", "m_j*(x_i + x_j)/M", "m_j*(x_i - x_j)"):
        v = check_baric_decomp(CFG, judged("eq:baric_decomp", {"summand": text}))
        assert v.status is Status.FAILS, (text, v.status, v.evidence)


def test_schur_identity_for_a_symbolic_size() -> None:
    assert schur_identity_general()
    twice = lambda B, d, k, eye: sp.BlockMatrix([[(B + B.T) / 2, d / k * eye], [d / k * eye, 2 * eye]])
    half = lambda B, d, k, eye: sp.BlockMatrix([[(B + B.T) / 2, d / (2 * k) * eye], [d / (2 * k) * eye, eye]])
    assert not schur_identity_general(twice) and not schur_identity_general(half)
    v = check_delta_cond(CFG, judged("eq:delta_cond"))
    assert "symbolic size q" in v.scope and "q = 2, 3" not in v.scope, v.scope


def test_lambda_min_reduction_is_computed() -> None:
    ok, argument = reduction_to_kI()
    assert ok and "every size q" in argument
    assert not reduction_to_kI(lambda S: S)[0] and not reduction_to_kI(lambda S: S * S * S)[0]
    corrected = statement("stmt:lambda-min-B").part("lower_bound").corrected
    v = check_lambda_min_B(CFG, judged("stmt:lambda-min-B", {"lower_bound": corrected}))
    assert v.status is Status.HOLDS and v.strength is Strength.PROOF, v.evidence
    assert "every size q (symbolic)" in v.scope


@pytest.mark.parametrize(("phase", "status"), [("V1", Status.HOLDS), ("V2", Status.HOLDS), ("2*V1 - V2", Status.HOLDS),
                                               ("V1 + V2", Status.FAILS), ("2*V1", Status.FAILS),
                                               ("V1*(1 + exp(-60))", Status.FAILS)])
def test_reconstruction_judges_its_phase(phase: str, status: Status) -> None:
    """With z T-periodic every V_i is V_1: a phase equal to V_1 there holds for every n, others are refused."""
    from proofs_check.checks.symbolic.s3_relative import check_reconstruction

    v = check_reconstruction(CFG, judged("eq:reconstruction", {"phase": phase}))
    assert v.status is status, (phase, v.status, v.evidence)
    if status is Status.HOLDS:
        assert v.strength is Strength.PROOF, v.evidence


def test_Vcoerc_is_refuted_for_an_allowed_A_sh_and_not_for_k_I() -> None:
    """eq:Vcoerc as stated (every SPD A_sh of hyp:stiffbody) is false: V(t e_2, 0) -> -infinity for the SPD
    A_sh of the B-symmetry counterexample; for A_sh = k I (B symmetric positive definite) the same ray gives
    +infinity, so the refutation is the A_sh's, not the procedure's."""
    from proofs_check.checks.symbolic.s7_stiff.lyapunov import V_along_ray, V_tends_to_minus_infinity, check_Vcoerc
    from proofs_check.checks.symbolic.s7_stiff.spectra import PPT

    v = check_Vcoerc(CFG)
    # one exact counterexample refutes the statement for certain: strength proof
    assert v.status is Status.FAILS and v.strength is Strength.PROOF, v.evidence
    assert "refuted by an exact counterexample (n = 3)" in v.scope
    assert v.details["counterexample"]["n"] == 3 and "-infinity" in v.evidence and "'fails'" in v.evidence
    z = sp.Matrix([0, 1])
    assert not V_tends_to_minus_infinity(V_along_ray(PPT(3) * 2 * sp.eye(2), z))
    assert V_tends_to_minus_infinity(V_along_ray(PPT(3) * sp.Matrix([[10, 3], [3, 1]]), z))
