"""A revision that parses always ends in a verdict, within budgets that count work: constants within
1e-26 of the truth (exp(-60), log(1 + e^-80)) are refuted exactly, non-algebraic values never escape as
a crash, and the mutants whose general-n rewriting used to run for minutes (exp or a phase with a
product (n-2)...(n-12)) are decided or left undetermined by a stated budget, never hang.

Each case runs through the CLI (``verify claims ID --with FILE``): exit 0 (a verdict, no ``--strict``),
never 3 (a crash), and the verdict read from the JSON.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
#: seconds one revision may take through the CLI: the slowest case below takes ~15 s alone on this
#: machine; the budgets are counts of work, this limit only catches a hang
CLI_SECONDS = 120


def product(last: int) -> str:
    """(n-2)(n-3)...(n-last): zero for n = 2..last, nonzero after."""
    return "*".join(f"(n - {k})" for k in range(2, last + 1))


def run_revision(tmp_path: Path, claim: str, texts: dict[str, str]) -> dict:
    """The claim's JSON result for the revision ``texts``, through the CLI; asserts a verdict's exit code."""
    revision = tmp_path / "revision.toml"
    body = "\n".join(f'{part} = "{text}"' for part, text in texts.items())
    revision.write_text(f'["{claim}"]\n{body}\n', encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "verify", "claims", claim, "--with", str(revision), "--json",
                           "--quiet"], cwd=ROOT, capture_output=True, text=True, timeout=CLI_SECONDS, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    data = json.loads(proc.stdout)
    claims = data["claims"] if isinstance(data, dict) else data
    (result,) = [c for c in claims if c["id"] == claim]
    return result


def judge_revision(claim: str, texts: dict[str, str]) -> dict:
    """The claim's result for the revision ``texts``, in this process and without the claims it rests on
    (their verdicts are about the printed statements): the same dict as the CLI's JSON for what is read."""
    from proofs_check import claims as registry
    from proofs_check.config import RunConfig
    from proofs_check.paper import statement
    from proofs_check.paper.statement import Judged

    r = registry.get(claim).run(RunConfig(), judged=Judged(statement(claim)).with_texts("test", texts))
    return {"status": r.status.value, "reason": r.reason,
            "checks": [{"name": c.name, "status": c.status.value, "details": dict(c.details),
                        "strength": c.strength.value if c.strength is not None else None} for c in r.checks]}


#: (claim, texts, the verdict, the n of the counterexample of the check that judged it, or None)
CASES = [
    # exp(-60) is not algebraic: sympy's minimal_polynomial raised NotAlgebraic out of decide_eigenvalues (exit 3);
    # det(v I - P P^T) = e^-60 at n = 2 is signed in Arb
    ("stmt:eig-PPT", {"eigenvalue": "2 - 2*cos(j*pi/n) + exp(-60)"}, "fails", 2),
    ("stmt:eig-PPT", {"eigenvalue": "2 - 2*cos(j*pi/n) + log(1 + exp(-80))"}, "fails", 2),
    # once > 300 s; the values at n = 13 repeat (theta_j = j pi/13 + 155925 j pi)
    ("stmt:eig-PPT", {"eigenvalue": f"2 - 2*cos(j*pi/n + j*pi*{product(12)}/256)"}, "fails", 13),
    ("stmt:eig-PPT", {"eigenvalue": f"2 - 2*cos(j*pi/n)*exp({product(12)})"}, "fails", 13),
    # true: the values are in a cyclotomic field, where the exact test is a reduction (minimal_polynomial took ~140 s)
    ("stmt:eig-PPT", {"eigenvalue": "(2 - 2*cos(j*pi/n))*(cos(pi/13)**2 + sin(pi/13)**2)"}, "holds", None),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": "n*mu_hat/M*(1 + exp(-60))"}, "fails", 2),
    ("stmt:r-bound", {"relation": ">=", "lower_bound": "n*mu_hat/M + log(1 + exp(-80))"}, "fails", 2),
    # factor(1 - exp((n-2)...(n-12))) ran for minutes; now refuted at n = 13 past the product's roots
    ("stmt:r-bound", {"relation": ">=", "lower_bound": f"n*mu_hat/M*exp({product(12)})"}, "fails", 13),
    ("hyp:stiffbody", {"threshold": "4*k*(1 - cos(pi/n))*(1 + exp(-60))"}, "fails", None),
    ("hyp:stiffbody", {"threshold": f"4*k*(1 - cos(pi/n))*exp({product(12)})"}, "fails", None),
    ("stmt:lambda-min-B", {"lower_bound": "2*k/m*(1 - cos(pi/n))*(1 + exp(-60))"}, "fails", 2),
    ("stmt:lambda-min-B", {"lower_bound": "2*k/m*(1 - cos(pi/n)) + log(1 + exp(-80))"}, "fails", 2),
    ("eq:1card_bis", {"rhs": "-sum_f/(n*m) + log(1 + exp(-80))"}, "fails", 2),
    # the residual b(t) e^-60 at the witness point was below the 1e-12 float threshold: undetermined
    ("eq:linearsol", {"kernel": "exp(-(R_t - R_s))*(1 + exp(-60))"}, "fails", None),
    ("eq:linearsol", {"homogeneous": "exp(-R_t)*(1 + exp(-60))"}, "fails", None),
    # too fast by e^-60: refuted only for q_i below it (q_i = 2^-256), where the derivation's bound is attained
    ("eq:baric_dissip", {"rate": "-mu_hat/m*(1 + exp(-60))"}, "fails", None),
    ("eq:baric_dissip", {"rate": "-mu_hat/m*(1 - exp(-60))"}, "holds", None),
]


#: the cases also run through the CLI (exit 0, never 3): one per way a revision used to crash or hang
THROUGH_THE_CLI = (0, 2, 5)


@pytest.mark.slow
@pytest.mark.parametrize(("claim", "texts", "status", "n0"), CASES,
                         ids=[f"{c}:{list(t.values())[-1][:40]}" for c, t, _, _ in CASES])
def test_a_revision_ends_in_its_verdict(claim: str, texts: dict[str, str], status: str, n0: int | None) -> None:
    result = judge_revision(claim, texts)
    assert result["status"] == status, (result["status"], result.get("reason"))
    if n0 is not None:
        found = [c["details"].get("counterexample", {}).get("n") for c in result["checks"]
                 if c["status"] == "fails"]
        assert n0 in found, found


@pytest.mark.slow
@pytest.mark.parametrize("case", THROUGH_THE_CLI)
def test_a_revision_through_the_cli_exits_with_its_verdict(tmp_path: Path, case: int) -> None:
    claim, texts, status, _ = CASES[case]
    assert run_revision(tmp_path, claim, texts)["status"] == status


@pytest.mark.slow
def test_a_bound_past_the_rewriting_budget_is_not_proved() -> None:
    """eq:delta_cond's bound1 times exp((n-2)...(n-12)) equals the printed bound for n <= 12: the symbolic check's
    factor (minutes) is past the budget, so it proves nothing for every n; the certified check refutes it at n = 50."""
    result = judge_revision("eq:delta_cond", {"bound1": f"2*mu_hat*k/(2*m + C_f)*exp({product(12)})"})
    symbolic = [c for c in result["checks"] if c["name"] == "check_delta_cond"]
    assert symbolic and symbolic[0]["strength"] != "proof", symbolic
    assert result["status"] == "fails", result.get("reason")


def test_the_cyclotomic_test_is_exact_both_ways() -> None:
    """The exact root test: 2 - 2cos(j pi/n) is a root of det(x I - P P^T) for every j, the printed
    2 - 2cos(j pi/(n-1)) is not (n >= 3), and a value off by e^-60 is not in the field (None, not True)."""
    from proofs_check.certified.constants import charpoly_PPT
    from proofs_check.checks.symbolic.cyclotomic import is_root
    from proofs_check.paper.statement import SYMBOLS

    j, n = SYMBOLS["j"], SYMBOLS["n"]
    true, printed = 2 - 2 * sp.cos(j * sp.pi / n), 2 - 2 * sp.cos(j * sp.pi / (n - 1))
    for nn in (3, 8, 13, 24):
        at = [{j: sp.Integer(jj), n: sp.Integer(nn)} for jj in range(1, nn)]
        assert all(is_root(true, a, charpoly_PPT(nn)) is True for a in at)
        assert not all(is_root(printed, a, charpoly_PPT(nn)) for a in at)
        # sin and cos of other angles, reduced in a larger field
        assert all(is_root(4 * sp.sin(j * sp.pi / (2 * n)) ** 2 * (sp.cos(sp.pi / 7) ** 2 + sp.sin(sp.pi / 7) ** 2),
                           a, charpoly_PPT(nn)) is True for a in at)
    assert is_root(true + sp.exp(-60), {j: 1, n: 3}, charpoly_PPT(3)) is None


def test_a_non_algebraic_value_is_refuted_by_its_ball_not_a_crash() -> None:
    from proofs_check.checks.symbolic.s7_stiff.spectra import not_an_eigenvalue, spectrum_mismatch
    from proofs_check.paper.statement import SYMBOLS

    j, n = SYMBOLS["j"], SYMBOLS["n"]
    assert not_an_eigenvalue(2 + sp.exp(-60), 2) is not None
    assert not_an_eigenvalue(sp.Integer(2), 2) is None          # an eigenvalue: every ball holds 0
    ok, why = spectrum_mismatch(2 - 2 * sp.cos(j * sp.pi / n) + sp.exp(-60), 5)
    assert ok is False and "not an eigenvalue" in why
    ok, why = spectrum_mismatch(2 - 2 * sp.cos(j * sp.pi / n), 5)
    assert ok is True, why
