"""A revision (``verify claims --with FILE``) is user input: it gets a verdict or a one-line error, by the
same rules as a model file's text (length, nesting, the checked build and its measure), never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from proofs_check.errors import ExpressionError
from proofs_check.expressions import MAX_DEPTH, parse_expression, parse_statement
from proofs_check.paper.statement import SYMBOLS

ROOT = Path(__file__).resolve().parents[1]
#: seconds a refused revision may take through the CLI (start-up ~2 s; the refusal is at parse time)
CLI_SECONDS = 60

NESTED = "(" * (MAX_DEPTH + 40) + "2 - 2*cos(j*pi/n)" + ")" * (MAX_DEPTH + 40)


def test_one_nesting_rule_for_statements_and_model_files() -> None:
    symbols = {x: SYMBOLS[x] for x in ("j", "n")}
    with pytest.raises(ExpressionError, match=f"parentheses nested [0-9]+ deep exceed the limit of {MAX_DEPTH}"):
        parse_statement(NESTED, symbols, where="eigenvalue")
    with pytest.raises(ExpressionError, match=f"parentheses nested [0-9]+ deep exceed the limit of {MAX_DEPTH}"):
        parse_expression(NESTED.replace("j", "v").replace("n", "2"), where="friction[0]")
    shallow = "(" * 10 + "2 - 2*cos(j*pi/n)" + ")" * 10
    assert parse_statement(shallow, symbols, where="eigenvalue") == parse_statement("2 - 2*cos(j*pi/n)", symbols,
                                                                                       where="eigenvalue")


@pytest.mark.parametrize("text, rule", [
    ("2 - 2*cos(j*pi/n) + 1/(n - n)", "division by zero"),
    ("2 - 2*cos(j*pi/n) + sqrt(-1)", "sqrt of a negative number"),
    ("2 - 2*cos(j*pi/n) + (-8)**(1/2)", "complex"),
    ("2 - 2*cos(j*pi/n) + zoo", "not allowed"),
    ("2 - 2*cos(j*pi/n)*j**1000", "exceeds"),
])
def test_a_hostile_statement_is_refused_with_its_rule(text: str, rule: str) -> None:
    with pytest.raises(ExpressionError, match=rule):
        parse_statement(text, {x: SYMBOLS[x] for x in ("j", "n")}, where="eigenvalue")


@pytest.mark.parametrize("claim, part, text", [
    ("stmt:eig-PPT", "eigenvalue", NESTED),
    ("stmt:eig-PPT", "eigenvalue", "2 - 2*cos(j*pi/n) + 1/(n - n)"),
    ("hyp:stiffbody", "threshold", "4*k*(1 - cos(pi/n))*sqrt(-1)"),
])
def test_the_cli_refuses_a_hostile_revision_in_one_line(tmp_path: Path, claim: str, part: str, text: str) -> None:
    revision = tmp_path / "revision.toml"
    revision.write_text(f'["{claim}"]\n{part} = "{text}"\n', encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "verify", "claims", "--with", str(revision), "--quiet"], cwd=ROOT,
                          capture_output=True, text=True, timeout=CLI_SECONDS, check=False)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith("verify: error: ") and proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert f"{claim}.{part}" in proc.stderr


def test_an_oversized_paper_is_refused_before_it_is_read(tmp_path: Path, capsys) -> None:
    from verify.cli import main
    from verify.cli.inputs import MAX_PAPER_BYTES

    big = tmp_path / "paper.tex"
    with big.open("wb") as fh:  # sparse: no disk is used for the bytes that are never read
        fh.truncate(MAX_PAPER_BYTES + 1)
    assert main(["--paper", str(big), "claims", "--list"]) == 2
    err = capsys.readouterr().err
    assert f"exceed the limit of {MAX_PAPER_BYTES} bytes" in err and err.count("\n") == 1


def test_a_revision_is_decided_only_by_the_checks_that_judge_it() -> None:
    """hyp:stiffbody's corrected threshold times 2(cos(pi/7) - cos(2pi/7) + cos(3pi/7)) (= 1, an identity
    sympy does not see) is one its judging checks cannot decide: the claim is undetermined, not the
    verdict of its other checks, which never saw the revision. Times (1 + e^-60) it is false, and the
    certified signs of constants refute it."""
    from proofs_check import claims as registry
    from proofs_check.claims.registry import PRINTED_ONLY, judges_statement
    from proofs_check.config import RunConfig
    from proofs_check.paper import statement
    from proofs_check.paper.statement import Judged
    from proofs_check.results import Status

    claim = registry.get("hyp:stiffbody")
    one = "2*(cos(pi/7) - cos(2*pi/7) + cos(3*pi/7))"
    revision = Judged(statement("hyp:stiffbody")).with_texts("test", {"threshold": f"4*k*(1 - cos(pi/n))*{one}"})
    result = claim.run(RunConfig(), judged=revision)
    assert result.status is Status.UNDETERMINED, (result.status, result.reason)
    judging = {c.name for c in claim.checks if judges_statement(c.fn)}
    others = [r for r in result.checks if r.name not in judging]
    assert others and all(r.evidence.startswith(PRINTED_ONLY) for r in others)
    assert all(r.status is Status.UNDETERMINED for r in result.checks if r.name in judging)
    # control: the recorded correction is decided by the judging checks
    corrected = claim.run(RunConfig(), judged=Judged(statement("hyp:stiffbody")).with_texts(
        "corrected", {"threshold": statement("hyp:stiffbody").part("threshold").corrected}))
    assert corrected.status is Status.HOLDS, corrected.reason
    tiny = claim.run(RunConfig(), judged=Judged(statement("hyp:stiffbody")).with_texts(
        "test", {"threshold": "4*k*(1 - cos(pi/n))*(1 + exp(-60))"}))
    assert tiny.status is Status.FAILS, (tiny.status, tiny.reason)
