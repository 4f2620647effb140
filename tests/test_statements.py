"""Printed statements are data: their parts parse, revisions load (or fail with one line), and every
check that judges a statement says ``holds`` on the corrected paper and ``misprint`` on the printed one.

The per-claim mutants and weaker variants are in tests/test_two_sided_*.py; this file runs the
two-sided rule over every claim the registry gives parts to, so a claim converted later is covered.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from proofs_check import claims, paper
from proofs_check.claims.registry import judges_statement
from proofs_check.config import RunConfig
from proofs_check.errors import MasseraCheckError
from proofs_check.paper.revision import corrected_revision, load_revision, revision_toml
from proofs_check.paper.statement import Judged
from proofs_check.results import Status

#: small finite ranges keep the symbolic loops quick; the general-n arguments do not depend on it
CFG = RunConfig(n_max=6)

WITH_PARTS = [s for s in paper.statements() if s.parts]
MISPRINTS = [s for s in WITH_PARTS if any(p.corrected for p in s.parts)]


def _judging_checks(claim_id: str):
    return [c for c in claims.get(claim_id).checks if judges_statement(c.fn)]


def test_some_claims_have_parts() -> None:
    assert "stmt:eig-PPT" in {s.id for s in WITH_PARTS}


@pytest.mark.parametrize("st", WITH_PARTS, ids=[s.id for s in WITH_PARTS])
def test_every_part_parses_and_names_a_line(st) -> None:
    for part in st.parts:
        assert part.line > 0, f"{st.id}.{part.name}: no paper line"
        part.parse(part.printed)
        if part.corrected:
            assert part.corrected != part.printed


@pytest.mark.parametrize("st", MISPRINTS, ids=[s.id for s in MISPRINTS])
def test_the_corrected_statement_holds_and_the_printed_is_a_misprint(st) -> None:
    checks = _judging_checks(st.id)
    if not checks:
        pytest.skip(f"{st.id}: no check of it judges its parts yet")
    corrected = corrected_revision()[st.id]
    for check in checks:
        assert check.run(CFG, judged=corrected).status is Status.HOLDS, check.name
        assert check.run(CFG, judged=Judged(st)).status is Status.MISPRINT, check.name


def test_a_claim_run_on_a_revision_says_which_statement_it_judged() -> None:
    result = claims.run_claims([claims.get("stmt:eig-PPT")], CFG, revision=corrected_revision())[0]
    assert result.statement == "corrected"
    assert result.to_dict()["statement"] == "corrected"
    assert claims.run_claims([claims.get("stmt:eig-PPT")], CFG)[0].statement == "paper"


def test_the_corrected_revision_round_trips_through_toml(tmp_path: Path) -> None:
    path = tmp_path / "corrected.toml"
    path.write_text(revision_toml(corrected_revision()), encoding="utf-8")
    loaded = load_revision(path)
    assert {k: dict(v.texts) for k, v in loaded.items()} == {k: dict(v.texts) for k, v in corrected_revision().items()}


@pytest.mark.parametrize(("text", "message"), [
    ('["stmt:eig-PTT"]\neigenvalue = "2"\n', "did you mean stmt:eig-PPT"),
    ('["stmt:eig-PPT"]\neigenvector = "2"\n', "has no part 'eigenvector'"),
    ('["stmt:eig-PPT"]\neigenvalue = "2 - 2*cos(j*pi/q)"\n', "the name 'q' is not allowed"),
    ('["stmt:eig-PPT"]\neigenvalue = "__import__(\'os\').system(\'echo x\')"\n', "is not allowed"),
    ('["stmt:eig-PPT"]\neigenvalue = 2\n', "must be a string"),
    ('["eq:massmatrix"]\nx = "1"\n', "has no parts"),
    ("not = [toml", "not valid TOML"),
])
def test_a_bad_revision_is_a_one_line_error(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "rev.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(MasseraCheckError) as info:
        load_revision(path)
    assert message in info.value.one_line()
    assert "\n" not in info.value.one_line()


def _verify(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "verify", *args], capture_output=True, text=True, timeout=300)


def test_verify_statements_lists_the_parts() -> None:
    proc = _verify("statements", "stmt:eig-PPT", "--json")
    assert proc.returncode == 0, proc.stderr
    (entry,) = json.loads(proc.stdout)
    (part,) = entry["parts"]
    assert (part["name"], part["symbols"], part["corrected"]) == ("eigenvalue", ["j", "n"], "2 - 2*cos(j*pi/n)")


def test_verify_claims_with_a_revision_file_judges_that_file(tmp_path: Path) -> None:
    path = tmp_path / "fix.toml"
    path.write_text('["stmt:eig-PPT"]\neigenvalue = "2 - 2*cos(j*pi/n)"\n', encoding="utf-8")
    proc = _verify("claims", "stmt:eig-PPT", "--with", str(path), "--json", "--quiet")
    assert proc.returncode == 0, proc.stderr
    (result,) = json.loads(proc.stdout)
    assert result["statement"] == str(path)
    symbolic = next(c for c in result["checks"] if c["method"] == "symbolic")
    assert symbolic["status"] == "holds" and symbolic["strength"] == "proof"


def test_verify_claims_with_a_bad_file_exits_2_with_one_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text('["stmt:eig-PPT"]\neigenvalue = "2 -"\n', encoding="utf-8")
    proc = _verify("claims", "--with", str(path))
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
